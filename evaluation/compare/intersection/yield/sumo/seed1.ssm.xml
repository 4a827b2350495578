<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-17T09:40:46.063426+00:00 by Eclipse SUMO libsumo 1.28.0
<libsumoConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/libsumoConfiguration.xsd">

    <input>
        <net-file value="/tmp/wtcmp/networks/intersection.net.xml"/>
        <route-files value="/tmp/wtcmp/routes/intersection.rou.xml,/tmp/mach3-sumo-2s4o4chd/intersection.background.rou.xml"/>
    </input>

    <output>
        <queue-output value="/tmp/wtcmp/evaluation/compare/intersection/yield/sumo/seed1.queue.xml"/>
        <queue-output.aggregation value="60"/>
        <queue-output.percentile value="95"/>
        <tripinfo-output value="/tmp/wtcmp/evaluation/compare/intersection/yield/sumo/seed1.tripinfo.xml"/>
        <tripinfo-output.write-unfinished value="true"/>
    </output>

    <time>
        <step-length value="0.1"/>
    </time>

    <processing>
        <collision.action value="warn"/>
        <collision.check-junctions value="true"/>
        <collision.mingap-factor value="0"/>
        <time-to-teleport value="-1"/>
    </processing>

    <report>
        <no-warnings value="true"/>
        <duration-log.disable value="true"/>
        <no-step-log value="true"/>
    </report>

    <ssm_device>
        <device.ssm.probability value="1"/>
        <device.ssm.measures value="TTC DRAC PET"/>
        <device.ssm.thresholds value="1.5 3.0 1.5"/>
        <device.ssm.file value="/tmp/wtcmp/evaluation/compare/intersection/yield/sumo/seed1.ssm.xml"/>
    </ssm_device>

    <random_number>
        <seed value="1"/>
    </random_number>

</libsumoConfiguration>
-->

<SSMLog>
    <conflict begin="7.00" end="21.30" ego="bg_r_N_in_E_out.0" foe="bg_r_E_in_S_out.0">
        <minTTC time="8.90" position="2.19,0.81" type="11" value="3.03" speed="12.21"/>
        <maxDRAC time="9.00" position="4.82,0.73" type="10" value="3.31" speed="12.20"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="6.90" end="20.40" ego="bg_r_N_in_S_out.0" foe="bg_r_W_in_N_out.0">
        <minTTC time="7.90" position="-5.25,0.18" type="11" value="3.98" speed="12.21"/>
        <maxDRAC time="7.80" position="-6.24,-1.11" type="10" value="3.59" speed="12.23"/>
        <PET time="15.81" position="-5.25,0.18" type="17" value="1.62" speed="8.35"/>
    </conflict>
    <conflict begin="6.90" end="22.30" ego="bg_r_W_in_N_out.0" foe="bg_r_N_in_S_out.0">
        <minTTC time="7.90" position="-5.25,0.18" type="10" value="3.98" speed="13.60"/>
        <maxDRAC time="7.80" position="-6.24,-1.11" type="11" value="3.59" speed="13.97"/>
        <PET time="15.81" position="-5.25,0.18" type="17" value="1.62" speed="11.86"/>
    </conflict>
    <conflict begin="8.10" end="24.70" ego="bg_r_W_in_N_out.0" foe="bg_r_S_in_W_out.0">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="8.20" position="-4.82,-0.73" type="11" value="3.01" speed="12.25"/>
        <PET time="23.24" position="-2.19,-0.81" type="17" value="8.84" speed="14.43"/>
    </conflict>
    <conflict begin="7.10" end="22.30" ego="bg_r_W_in_E_out.0" foe="bg_r_N_in_S_out.0">
        <minTTC time="9.60" position="-5.25,-4.35" type="10" value="2.66" speed="11.83"/>
        <maxDRAC time="8.90" position="-5.25,-4.35" type="10" value="1.20" speed="11.82"/>
        <PET time="18.60" position="-6.15,-5.25" type="17" value="1.36" speed="6.86"/>
    </conflict>
    <conflict begin="7.10" end="24.30" ego="bg_r_W_in_E_out.0" foe="bg_r_S_in_N_out.0">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="9.20" position="1.75,-6.15" type="10" value="3.54" speed="11.92"/>
        <PET time="19.82" position="0.85,-5.25" type="17" value="1.91" speed="8.57"/>
    </conflict>
    <conflict begin="7.00" end="21.50" ego="bg_r_E_in_S_out.0" foe="bg_r_N_in_E_out.0">
        <minTTC time="8.90" position="2.19,0.81" type="10" value="3.03" speed="12.81"/>
        <maxDRAC time="9.00" position="4.82,0.73" type="11" value="3.31" speed="12.36"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="7.10" end="26.10" ego="bg_r_N_in_S_out.0" foe="bg_r_W_in_E_out.0">
        <minTTC time="9.60" position="-5.25,-4.35" type="11" value="2.66" speed="12.19"/>
        <maxDRAC time="8.90" position="-5.25,-4.35" type="11" value="1.20" speed="12.11"/>
        <PET time="18.60" position="-6.15,-5.25" type="17" value="1.36" speed="12.14"/>
    </conflict>
    <conflict begin="7.10" end="24.30" ego="bg_r_S_in_N_out.0" foe="bg_r_W_in_E_out.0">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="9.20" position="1.75,-6.15" type="11" value="3.54" speed="12.30"/>
        <PET time="19.82" position="0.85,-5.25" type="17" value="1.91" speed="11.68"/>
    </conflict>
    <conflict begin="8.10" end="26.10" ego="bg_r_W_in_E_out.0" foe="bg_r_S_in_W_out.0">
        <minTTC time="9.20" position="1.11,-6.24" type="10" value="3.25" speed="11.92"/>
        <maxDRAC time="8.90" position="1.11,-6.24" type="10" value="1.53" speed="11.82"/>
        <PET time="22.02" position="1.11,-6.24" type="17" value="1.45" speed="11.88"/>
    </conflict>
    <conflict begin="18.60" end="31.50" ego="av2" foe="av1">
        <minTTC time="25.40" position="6.17,5.25" type="11" value="0.86" speed="6.54"/>
        <maxDRAC time="25.40" position="6.17,5.25" type="11" value="1.92" speed="6.54"/>
        <PET time="27.02" position="6.17,5.25" type="17" value="0.62" speed="5.23"/>
    </conflict>
    <conflict begin="8.10" end="26.10" ego="bg_r_S_in_W_out.0" foe="bg_r_W_in_E_out.0">
        <minTTC time="9.20" position="1.11,-6.24" type="11" value="3.25" speed="12.43"/>
        <maxDRAC time="8.90" position="1.11,-6.24" type="11" value="1.53" speed="12.42"/>
        <PET time="22.02" position="1.11,-6.24" type="17" value="1.45" speed="6.42"/>
    </conflict>
    <conflict begin="8.10" end="20.40" ego="bg_r_S_in_W_out.0" foe="bg_r_W_in_N_out.0">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="8.20" position="-4.82,-0.73" type="10" value="3.01" speed="12.36"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="18.60" end="37.40" ego="av1" foe="av2">
        <minTTC time="25.40" position="6.17,5.25" type="10" value="0.86" speed="8.30"/>
        <maxDRAC time="25.40" position="6.17,5.25" type="10" value="1.92" speed="8.30"/>
        <PET time="27.02" position="6.17,5.25" type="17" value="0.62" speed="8.30"/>
    </conflict>
    <conflict begin="43.30" end="56.10" ego="bg_r_E_in_W_out.1" foe="bg_r_N_in_S_out.1">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="43.40" position="-5.25,6.15" type="10" value="3.50" speed="13.63"/>
        <PET time="54.93" position="-4.35,5.25" type="17" value="5.18" speed="9.51"/>
    </conflict>
    <conflict begin="42.70" end="59.70" ego="bg_r_N_in_S_out.1" foe="bg_r_W_in_E_out.1">
        <minTTC time="43.30" position="-6.15,-1.75" type="10" value="3.64" speed="14.82"/>
        <maxDRAC time="43.40" position="-5.25,-0.85" type="11" value="2.90" speed="14.37"/>
        <PET time="52.11" position="-6.15,-1.75" type="17" value="1.45" speed="14.04"/>
    </conflict>
    <conflict begin="43.30" end="60.30" ego="bg_r_N_in_S_out.1" foe="bg_r_E_in_W_out.1">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="43.40" position="-5.25,6.15" type="11" value="3.50" speed="14.37"/>
        <PET time="54.93" position="-4.35,5.25" type="17" value="5.18" speed="15.00"/>
    </conflict>
    <conflict begin="42.70" end="56.10" ego="bg_r_W_in_E_out.1" foe="bg_r_N_in_S_out.1">
        <minTTC time="43.30" position="-6.15,-1.75" type="11" value="3.64" speed="12.70"/>
        <maxDRAC time="43.40" position="-5.25,-0.85" type="10" value="2.90" speed="12.72"/>
        <PET time="52.11" position="-6.15,-1.75" type="17" value="1.45" speed="6.57"/>
    </conflict>
    <conflict begin="77.50" end="86.40" ego="av17" foe="bg_r_N_in_E_out.2">
        <minTTC time="85.70" position="4.28,-0.45" type="10" value="0.43" speed="8.28"/>
        <maxDRAC time="85.70" position="4.28,-0.45" type="10" value="7.54" speed="8.28"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="77.50" end="86.40" ego="bg_r_N_in_E_out.2" foe="av17">
        <minTTC time="85.70" position="4.28,-0.45" type="11" value="0.43" speed="6.52"/>
        <maxDRAC time="85.70" position="4.28,-0.45" type="11" value="7.54" speed="6.52"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="77.40" end="84.40" ego="bg_r_N_in_S_out.2" foe="av12">
        <minTTC time="78.30" position="-5.25,1.90" type="13" value="3.24" speed="13.86"/>
        <maxDRAC time="77.60" position="-4.31,0.46" type="10" value="6.13" speed="15.23"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="77.10" end="91.10" ego="av12" foe="bg_r_N_in_S_out.2">
        <minTTC time="78.30" position="-5.25,1.90" type="12" value="3.24" speed="4.65"/>
        <maxDRAC time="77.60" position="-4.31,0.46" type="11" value="6.13" speed="7.28"/>
        <PET time="85.50" position="-5.25,1.90" type="17" value="6.21" speed="8.30"/>
    </conflict>
    <conflict begin="78.90" end="92.10" ego="av18" foe="bg_r_E_in_W_out.2">
        <minTTC time="92.00" position="6.17,5.25" type="12" value="0.00" speed="5.85"/>
        <maxDRAC time="92.00" position="6.17,5.25" type="12" value="429.57" speed="5.85"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="78.90" end="92.10" ego="bg_r_E_in_W_out.2" foe="av18">
        <minTTC time="92.00" position="6.17,5.25" type="13" value="0.00" speed="3.09"/>
        <maxDRAC time="92.00" position="6.17,5.25" type="13" value="429.57" speed="3.09"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="78.90" end="92.30" ego="bg_r_E_in_W_out.2" foe="bg_r_N_in_S_out.2">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="79.90" position="-5.25,6.15" type="10" value="3.03" speed="11.39"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="78.40" end="93.60" ego="bg_r_E_in_S_out.2" foe="bg_r_N_in_E_out.2">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="79.20" position="2.19,0.81" type="10" value="3.07" speed="13.20"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="78.90" end="93.60" ego="bg_r_E_in_W_out.2" foe="bg_r_N_in_E_out.2">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="79.30" position="-1.11,6.24" type="10" value="3.75" speed="12.20"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="79.70" end="93.60" ego="bg_r_W_in_N_out.2" foe="bg_r_N_in_E_out.2">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="79.70" position="-0.73,4.82" type="10" value="3.03" speed="12.99"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="78.40" end="96.40" ego="bg_r_E_in_S_out.2" foe="bg_r_S_in_N_out.2">
        <minTTC time="86.70" position="3.65,0.10" type="11" value="128882.87" speed="0.00"/>
        <maxDRAC time="79.70" position="1.75,-3.60" type="10" value="3.36" speed="13.21"/>
        <PET time="94.59" position="3.65,0.10" type="17" value="4.29" speed="7.20"/>
    </conflict>
    <conflict begin="78.90" end="96.40" ego="bg_r_E_in_W_out.2" foe="bg_r_S_in_N_out.2">
        <minTTC time="85.90" position="1.75,4.35" type="10" value="7.70" speed="2.73"/>
        <maxDRAC time="79.70" position="1.75,4.35" type="10" value="2.58" speed="11.54"/>
        <PET time="92.88" position="2.65,5.25" type="17" value="1.50" speed="7.18"/>
    </conflict>
    <conflict begin="78.90" end="96.50" ego="bg_r_N_in_S_out.2" foe="bg_r_E_in_W_out.2">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="79.90" position="-5.25,6.15" type="11" value="3.03" speed="11.75"/>
        <PET time="94.04" position="-4.35,5.25" type="17" value="8.14" speed="10.51"/>
    </conflict>
    <conflict begin="78.40" end="98.80" ego="bg_r_N_in_E_out.2" foe="bg_r_E_in_S_out.2">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="79.20" position="2.19,0.81" type="11" value="3.07" speed="14.48"/>
        <PET time="94.32" position="4.82,0.73" type="17" value="6.28" speed="15.39"/>
    </conflict>
    <conflict begin="78.90" end="98.80" ego="bg_r_N_in_E_out.2" foe="bg_r_E_in_W_out.2">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="79.30" position="-1.11,6.24" type="11" value="3.75" speed="14.03"/>
        <PET time="93.34" position="0.18,5.25" type="17" value="7.51" speed="15.49"/>
    </conflict>
    <conflict begin="79.70" end="97.30" ego="bg_r_N_in_E_out.2" foe="bg_r_W_in_N_out.2">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="79.70" position="-0.73,4.82" type="11" value="3.03" speed="12.23"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="78.30" end="96.40" ego="bg_r_S_in_N_out.2" foe="bg_r_W_in_E_out.2">
        <minTTC time="86.70" position="0.85,-1.75" type="10" value="63.86" speed="1.50"/>
        <maxDRAC time="79.70" position="1.75,-2.65" type="11" value="3.26" speed="13.73"/>
        <PET time="92.16" position="0.85,-1.75" type="17" value="1.71" speed="11.89"/>
    </conflict>
    <conflict begin="78.40" end="96.40" ego="bg_r_S_in_N_out.2" foe="bg_r_E_in_S_out.2">
        <minTTC time="86.70" position="3.65,0.10" type="10" value="128882.87" speed="1.50"/>
        <maxDRAC time="79.70" position="1.75,-3.60" type="11" value="3.36" speed="13.73"/>
        <PET time="94.59" position="3.65,0.10" type="17" value="4.29" speed="14.81"/>
    </conflict>
    <conflict begin="78.90" end="99.90" ego="bg_r_S_in_N_out.2" foe="bg_r_E_in_W_out.2">
        <minTTC time="85.90" position="1.75,4.35" type="11" value="7.70" speed="1.80"/>
        <maxDRAC time="79.70" position="1.75,4.35" type="11" value="2.58" speed="13.73"/>
        <PET time="92.88" position="2.65,5.25" type="17" value="1.50" speed="13.41"/>
    </conflict>
    <conflict begin="80.80" end="101.50" ego="bg_r_S_in_W_out.2" foe="bg_r_E_in_S_out.2">
        <minTTC time="87.60" position="0.81,-2.19" type="10" value="13670.85" speed="2.00"/>
        <maxDRAC time="80.80" position="0.81,-2.19" type="10" value="2.64" speed="10.39"/>
        <PET time="97.57" position="0.73,-4.82" type="17" value="1.42" speed="7.17"/>
    </conflict>
    <conflict begin="78.30" end="96.40" ego="bg_r_W_in_E_out.2" foe="bg_r_S_in_N_out.2">
        <minTTC time="86.70" position="0.85,-1.75" type="11" value="63.86" speed="0.19"/>
        <maxDRAC time="79.70" position="1.75,-2.65" type="10" value="3.26" speed="13.44"/>
        <PET time="92.16" position="0.85,-1.75" type="17" value="1.71" speed="7.23"/>
    </conflict>
    <conflict begin="80.80" end="104.80" ego="bg_r_E_in_S_out.2" foe="bg_r_S_in_W_out.2">
        <minTTC time="87.60" position="0.81,-2.19" type="11" value="13670.85" speed="0.00"/>
        <maxDRAC time="80.80" position="0.81,-2.19" type="11" value="2.64" speed="12.72"/>
        <PET time="97.57" position="0.73,-4.82" type="17" value="1.42" speed="13.18"/>
    </conflict>
    <conflict begin="114.50" end="123.40" ego="bg_r_N_in_E_out.3" foe="av27">
        <minTTC time="116.30" position="-0.73,4.85" type="11" value="2.54" speed="12.89"/>
        <maxDRAC time="116.70" position="-0.81,2.19" type="10" value="4.21" speed="12.93"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="114.50" end="129.70" ego="av27" foe="bg_r_N_in_E_out.3">
        <minTTC time="116.30" position="-0.73,4.85" type="10" value="2.54" speed="8.08"/>
        <maxDRAC time="116.70" position="-0.81,2.19" type="11" value="4.21" speed="7.53"/>
        <PET time="122.58" position="-0.73,4.85" type="17" value="4.57" speed="8.30"/>
    </conflict>
    <conflict begin="113.10" end="128.40" ego="bg_r_W_in_E_out.3" foe="av29">
        <minTTC time="120.80" position="-0.21,-5.25" type="13" value="4.78" speed="2.05"/>
        <maxDRAC time="114.40" position="-0.21,-5.25" type="11" value="3.18" speed="16.08"/>
        <PET time="123.01" position="-0.21,-5.25" type="17" value="1.60" speed="8.35"/>
    </conflict>
    <conflict begin="113.10" end="133.60" ego="bg_r_W_in_E_out.3" foe="av23">
        <minTTC time="120.00" position="-0.46,-4.31" type="10" value="51.62" speed="0.26"/>
        <maxDRAC time="114.40" position="-1.90,-5.25" type="11" value="3.35" speed="16.08"/>
        <PET time="130.35" position="-0.46,-4.31" type="17" value="6.63" speed="16.46"/>
    </conflict>
    <conflict begin="113.40" end="129.50" ego="bg_r_W_in_E_out.3" foe="bg_r_N_in_S_out.3">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="114.40" position="-6.15,-5.25" type="11" value="3.91" speed="16.08"/>
        <PET time="125.66" position="-5.25,-4.35" type="17" value="2.52" speed="13.38"/>
    </conflict>
    <conflict begin="115.50" end="134.20" ego="bg_r_N_in_E_out.3" foe="bg_r_E_in_W_out.3">
        <minTTC time="121.00" position="0.18,5.25" type="10" value="5.73" speed="1.79"/>
        <maxDRAC time="117.40" position="-1.11,6.24" type="11" value="3.09" speed="10.86"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="113.40" end="128.40" ego="bg_r_N_in_S_out.3" foe="av29">
        <minTTC time="122.20" position="-5.25,1.90" type="13" value="5.50" speed="1.33"/>
        <maxDRAC time="115.00" position="-5.25,1.90" type="11" value="3.34" speed="15.10"/>
        <PET time="124.65" position="-5.25,1.90" type="17" value="1.39" speed="7.42"/>
    </conflict>
    <conflict begin="113.40" end="129.50" ego="bg_r_N_in_S_out.3" foe="bg_r_W_in_E_out.3">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="114.40" position="-6.15,-5.25" type="10" value="3.91" speed="15.52"/>
        <PET time="125.66" position="-5.25,-4.35" type="17" value="2.52" speed="8.84"/>
    </conflict>
    <conflict begin="113.10" end="129.50" ego="av29" foe="bg_r_W_in_E_out.3">
        <minTTC time="120.80" position="-0.21,-5.25" type="12" value="4.78" speed="7.49"/>
        <maxDRAC time="114.40" position="-0.21,-5.25" type="10" value="3.18" speed="8.30"/>
        <PET time="123.01" position="-0.21,-5.25" type="17" value="1.60" speed="8.27"/>
    </conflict>
    <conflict begin="113.40" end="131.50" ego="av29" foe="bg_r_N_in_S_out.3">
        <minTTC time="122.20" position="-5.25,1.90" type="12" value="5.50" speed="3.10"/>
        <maxDRAC time="115.00" position="-5.25,1.90" type="10" value="3.34" speed="8.30"/>
        <PET time="124.65" position="-5.25,1.90" type="17" value="1.39" speed="8.30"/>
    </conflict>
    <conflict begin="115.50" end="129.70" ego="bg_r_E_in_W_out.3" foe="bg_r_N_in_E_out.3">
        <minTTC time="121.00" position="0.18,5.25" type="11" value="5.73" speed="3.36"/>
        <maxDRAC time="117.40" position="-1.11,6.24" type="10" value="3.09" speed="10.19"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="115.50" end="140.10" ego="bg_r_E_in_W_out.3" foe="bg_r_S_in_N_out.3">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="121.30" position="1.75,4.35" type="10" value="1.09" speed="3.54"/>
        <PET time="136.25" position="2.65,5.25" type="17" value="1.21" speed="7.36"/>
    </conflict>
    <conflict begin="115.50" end="143.20" ego="bg_r_S_in_N_out.3" foe="bg_r_E_in_W_out.3">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="121.30" position="1.75,4.35" type="11" value="1.09" speed="6.64"/>
        <PET time="136.25" position="2.65,5.25" type="17" value="1.21" speed="12.51"/>
    </conflict>
    <conflict begin="118.40" end="140.10" ego="bg_r_S_in_N_out.3" foe="av24">
        <minTTC time="132.20" position="3.65,0.10" type="10" value="0.77" speed="3.77"/>
        <maxDRAC time="132.20" position="3.65,0.10" type="10" value="1.82" speed="3.77"/>
        <PET time="135.81" position="3.65,0.10" type="17" value="1.72" speed="12.55"/>
    </conflict>
    <conflict begin="113.10" end="129.50" ego="av23" foe="bg_r_W_in_E_out.3">
        <minTTC time="120.00" position="-0.46,-4.31" type="11" value="51.62" speed="0.46"/>
        <maxDRAC time="114.40" position="-1.90,-5.25" type="10" value="3.35" speed="8.30"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="118.40" end="140.10" ego="av24" foe="bg_r_S_in_N_out.3">
        <minTTC time="132.20" position="3.65,0.10" type="11" value="0.77" speed="3.55"/>
        <maxDRAC time="132.20" position="3.65,0.10" type="11" value="1.82" speed="3.55"/>
        <PET time="135.81" position="3.65,0.10" type="17" value="1.72" speed="6.05"/>
    </conflict>
    <conflict begin="128.40" end="155.50" ego="av40" foe="av39">
        <minTTC time="142.30" position="5.25,-27.02" type="2" value="1.44" speed="7.68"/>
        <maxDRAC time="142.20" position="5.25,-27.02" type="2" value="2.76" speed="8.10"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="112.80" end="160.00" ego="av31" foe="av32">
        <minTTC time="128.70" position="-26.94,-5.25" type="3" value="1.38" speed="0.00"/>
        <maxDRAC time="128.60" position="-26.94,-5.25" type="3" value="2.88" speed="0.00"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="112.80" end="160.00" ego="av32" foe="av31">
        <minTTC time="128.70" position="-26.94,-5.25" type="2" value="1.38" speed="7.68"/>
        <maxDRAC time="128.60" position="-26.94,-5.25" type="2" value="2.88" speed="8.10"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="149.60" end="160.60" ego="bg_r_N_in_E_out.4" foe="av38">
        <minTTC time="151.20" position="-0.73,4.85" type="11" value="2.08" speed="15.13"/>
        <maxDRAC time="151.90" position="-0.73,4.85" type="11" value="3.32" speed="12.11"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="128.40" end="168.60" ego="av39" foe="av40">
        <minTTC time="142.30" position="5.25,-27.02" type="3" value="1.44" speed="0.01"/>
        <maxDRAC time="142.20" position="5.25,-27.02" type="3" value="2.76" speed="0.02"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="149.30" end="167.20" ego="av38" foe="bg_r_N_in_E_out.4">
        <minTTC time="151.20" position="-0.73,4.85" type="10" value="2.08" speed="4.10"/>
        <maxDRAC time="151.90" position="-0.73,4.85" type="10" value="3.32" speed="5.25"/>
        <PET time="160.71" position="-0.73,4.85" type="17" value="5.54" speed="8.30"/>
    </conflict>
    <conflict begin="150.80" end="170.70" ego="bg_r_N_in_E_out.4" foe="bg_r_S_in_N_out.4">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="151.40" position="0.25,3.03" type="11" value="3.32" speed="14.33"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="151.20" end="172.20" ego="bg_r_N_in_E_out.4" foe="bg_r_E_in_W_out.4">
        <minTTC time="151.30" position="0.18,5.25" type="10" value="4.33" speed="14.78"/>
        <maxDRAC time="151.40" position="-1.11,6.24" type="11" value="3.64" speed="14.33"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="151.50" end="185.10" ego="av41" foe="bg_r_E_in_W_out.4">
        <minTTC time="172.40" position="1.90,5.25" type="10" value="6.36" speed="5.98"/>
        <maxDRAC time="152.60" position="1.90,5.25" type="10" value="1.34" speed="5.52"/>
        <PET time="174.85" position="1.90,5.25" type="17" value="1.45" speed="8.30"/>
    </conflict>
    <conflict begin="146.00" end="189.20" ego="bg_r_E_in_W_out.4" foe="av45">
        <minTTC time="160.30" position="23.64,5.25" type="3" value="1.46" speed="0.04"/>
        <maxDRAC time="160.20" position="23.65,5.25" type="3" value="2.73" speed="0.05"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="151.20" end="167.80" ego="bg_r_E_in_W_out.4" foe="bg_r_N_in_E_out.4">
        <minTTC time="151.30" position="0.18,5.25" type="11" value="4.33" speed="13.73"/>
        <maxDRAC time="151.40" position="-1.11,6.24" type="10" value="3.64" speed="13.80"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="146.00" end="189.20" ego="av45" foe="bg_r_E_in_W_out.4">
        <minTTC time="160.30" position="23.64,5.25" type="2" value="1.46" speed="7.68"/>
        <maxDRAC time="160.20" position="23.65,5.25" type="2" value="2.73" speed="8.10"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="175.40" end="195.30" ego="av50" foe="av47">
        <minTTC time="186.70" position="0.21,5.25" type="13" value="0.76" speed="6.49"/>
        <maxDRAC time="186.60" position="0.21,5.25" type="13" value="4.44" speed="7.06"/>
        <PET time="190.37" position="0.21,5.25" type="17" value="1.66" speed="7.07"/>
    </conflict>
    <conflict begin="175.40" end="197.20" ego="av47" foe="av50">
        <minTTC time="186.70" position="0.21,5.25" type="12" value="0.76" speed="2.76"/>
        <maxDRAC time="186.60" position="0.21,5.25" type="12" value="4.44" speed="3.46"/>
        <PET time="190.37" position="0.21,5.25" type="17" value="1.66" speed="8.26"/>
    </conflict>
    <conflict begin="186.20" end="202.70" ego="av50" foe="bg_r_N_in_E_out.5">
        <minTTC time="189.60" position="-1.12,6.27" type="10" value="1.62" speed="1.56"/>
        <maxDRAC time="189.80" position="-1.12,6.27" type="10" value="3.05" speed="2.12"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="186.60" end="197.20" ego="bg_r_N_in_E_out.5" foe="av50">
        <minTTC time="189.60" position="-1.12,6.27" type="11" value="1.62" speed="10.56"/>
        <maxDRAC time="189.80" position="-1.12,6.27" type="11" value="3.05" speed="9.75"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="150.80" end="167.80" ego="bg_r_S_in_N_out.4" foe="bg_r_N_in_E_out.4">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="151.40" position="0.25,3.03" type="10" value="3.32" speed="12.38"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="154.10" end="206.10" ego="bg_r_S_in_N_out.4" foe="bg_r_W_in_E_out.4">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="154.10" position="1.75,-2.65" type="11" value="0.37" speed="4.61"/>
        <PET time="202.46" position="5.25,-6.15" type="17" value="1.43" speed="6.59"/>
    </conflict>
    <conflict begin="154.10" end="210.10" ego="bg_r_W_in_E_out.4" foe="bg_r_S_in_N_out.4">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="154.10" position="1.75,-2.65" type="10" value="0.37" speed="6.50"/>
        <PET time="202.46" position="5.25,-6.15" type="17" value="1.43" speed="11.14"/>
    </conflict>
    <conflict begin="183.40" end="210.10" ego="bg_r_S_in_N_out.4" foe="av51">
        <minTTC time="202.20" position="4.35,-5.25" type="10" value="1.14" speed="3.53"/>
        <maxDRAC time="202.20" position="4.35,-5.25" type="10" value="3.14" speed="3.53"/>
        <PET time="205.71" position="4.35,-5.25" type="17" value="1.96" speed="12.41"/>
    </conflict>
    <conflict begin="182.80" end="211.00" ego="bg_r_W_in_E_out.4" foe="av51">
        <minTTC time="187.50" position="-16.10,-5.25" type="3" value="1.39" speed="0.00"/>
        <maxDRAC time="187.40" position="-16.10,-5.25" type="3" value="2.86" speed="0.00"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="182.80" end="211.00" ego="av51" foe="bg_r_W_in_E_out.4">
        <minTTC time="187.50" position="-16.10,-5.25" type="2" value="1.39" speed="7.68"/>
        <maxDRAC time="187.40" position="-16.10,-5.25" type="2" value="2.86" speed="8.10"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="183.40" end="210.10" ego="av51" foe="bg_r_S_in_N_out.4">
        <minTTC time="202.20" position="4.35,-5.25" type="11" value="1.14" speed="7.13"/>
        <maxDRAC time="202.20" position="4.35,-5.25" type="11" value="3.14" speed="7.13"/>
        <PET time="205.71" position="4.35,-5.25" type="17" value="1.96" speed="4.65"/>
    </conflict>
    <conflict begin="186.60" end="215.20" ego="bg_r_N_in_E_out.5" foe="bg_r_E_in_S_out.5">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="186.70" position="4.82,0.73" type="10" value="1.06" speed="12.80"/>
        <PET time="208.02" position="4.82,0.73" type="17" value="1.46" speed="12.86"/>
    </conflict>
    <conflict begin="188.60" end="217.80" ego="bg_r_N_in_S_out.5" foe="bg_r_W_in_E_out.5">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="188.60" position="-2.65,-1.75" type="10" value="1.30" speed="11.98"/>
        <PET time="210.18" position="-6.15,-1.75" type="17" value="1.48" speed="12.02"/>
    </conflict>
    <conflict begin="186.60" end="211.90" ego="bg_r_E_in_S_out.5" foe="bg_r_N_in_E_out.5">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="186.70" position="4.82,0.73" type="11" value="1.06" speed="10.28"/>
        <PET time="208.02" position="4.82,0.73" type="17" value="1.46" speed="7.06"/>
    </conflict>
    <conflict begin="186.60" end="217.80" ego="bg_r_S_in_N_out.5" foe="bg_r_W_in_E_out.5">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="189.60" position="4.35,-1.75" type="10" value="0.53" speed="2.55"/>
        <PET time="213.96" position="5.25,-2.65" type="17" value="1.18" speed="7.65"/>
    </conflict>
    <conflict begin="187.60" end="220.90" ego="bg_r_E_in_W_out.5" foe="bg_r_S_in_N_out.5">
        <minTTC time="191.90" position="5.25,4.35" type="10" value="4.91" speed="6.75"/>
        <maxDRAC time="189.40" position="6.15,1.75" type="11" value="0.32" speed="5.46"/>
        <PET time="217.28" position="6.15,5.25" type="17" value="1.44" speed="6.53"/>
    </conflict>
    <conflict begin="186.60" end="220.90" ego="bg_r_W_in_E_out.5" foe="bg_r_S_in_N_out.5">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="189.60" position="4.35,-1.75" type="11" value="0.53" speed="6.59"/>
        <PET time="213.96" position="5.25,-2.65" type="17" value="1.18" speed="13.43"/>
    </conflict>
    <conflict begin="188.60" end="214.10" ego="bg_r_W_in_E_out.5" foe="bg_r_N_in_S_out.5">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="188.60" position="-2.65,-1.75" type="11" value="1.30" speed="9.50"/>
        <PET time="210.18" position="-6.15,-1.75" type="17" value="1.48" speed="6.65"/>
    </conflict>
    <conflict begin="187.60" end="224.90" ego="bg_r_S_in_N_out.5" foe="bg_r_E_in_W_out.5">
        <minTTC time="191.90" position="5.25,4.35" type="11" value="4.91" speed="7.00"/>
        <maxDRAC time="189.40" position="6.15,1.75" type="10" value="0.32" speed="2.13"/>
        <PET time="217.28" position="6.15,5.25" type="17" value="1.44" speed="14.55"/>
    </conflict>
    <conflict begin="214.20" end="225.00" ego="av59" foe="bg_r_N_in_W_out.5">
        <minTTC time="219.50" position="-5.25,16.10" type="2" value="1.39" speed="7.68"/>
        <maxDRAC time="219.40" position="-5.25,16.10" type="2" value="2.86" speed="8.10"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="160.40" end="229.00" ego="bg_r_S_in_W_out.4" foe="av44">
        <minTTC time="165.10" position="1.75,-35.87" type="3" value="1.50" speed="0.04"/>
        <maxDRAC time="165.00" position="1.75,-35.88" type="3" value="2.65" speed="0.05"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="160.40" end="229.00" ego="av44" foe="bg_r_S_in_W_out.4">
        <minTTC time="165.10" position="1.75,-35.87" type="2" value="1.50" speed="7.68"/>
        <maxDRAC time="165.00" position="1.75,-35.88" type="2" value="2.65" speed="8.10"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="214.20" end="231.20" ego="bg_r_N_in_W_out.5" foe="av59">
        <minTTC time="219.50" position="-5.25,16.10" type="3" value="1.39" speed="0.00"/>
        <maxDRAC time="219.40" position="-5.25,16.10" type="3" value="2.86" speed="0.00"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="215.40" end="233.10" ego="av59" foe="bg_r_S_in_W_out.5">
        <minTTC time="233.10" position="-4.28,0.45" type="12" value="0.15" speed="2.48"/>
        <maxDRAC time="233.10" position="-4.28,0.45" type="12" value="7.88" speed="2.48"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="228.20" end="233.10" ego="av59" foe="av63">
        <minTTC time="232.50" position="-6.18,-5.25" type="10" value="2.28" speed="6.45"/>
        <maxDRAC time="232.60" position="-5.25,-4.32" type="11" value="3.01" speed="5.77"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="219.80" end="234.80" ego="av61" foe="av58">
        <minTTC time="224.90" position="5.25,-6.18" type="10" value="3.51" speed="7.95"/>
        <maxDRAC time="225.00" position="4.32,-5.25" type="11" value="0.81" speed="7.92"/>
        <PET time="229.52" position="4.32,-5.25" type="17" value="1.05" speed="7.97"/>
    </conflict>
    <conflict begin="219.80" end="235.50" ego="av61" foe="bg_r_S_in_W_out.5">
        <minTTC time="221.10" position="-0.18,-5.25" type="11" value="6.00" speed="8.30"/>
        <maxDRAC time="221.50" position="1.12,-6.27" type="10" value="1.18" speed="8.30"/>
        <PET time="231.27" position="1.12,-6.27" type="17" value="1.48" speed="8.30"/>
    </conflict>
    <conflict begin="219.80" end="234.80" ego="av58" foe="av61">
        <minTTC time="224.90" position="5.25,-6.18" type="11" value="3.51" speed="6.39"/>
        <maxDRAC time="225.00" position="4.32,-5.25" type="10" value="0.81" speed="6.65"/>
        <PET time="229.52" position="4.32,-5.25" type="17" value="1.05" speed="8.30"/>
    </conflict>
    <conflict begin="222.60" end="240.30" ego="av58" foe="bg_r_E_in_S_out.6">
        <minTTC time="225.20" position="5.25,-0.18" type="11" value="3.73" speed="7.07"/>
        <maxDRAC time="225.30" position="6.27,1.12" type="10" value="3.32" speed="7.25"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="204.70" end="243.30" ego="av56" foe="bg_r_S_in_W_out.5">
        <minTTC time="223.10" position="1.75,-16.10" type="2" value="1.46" speed="7.72"/>
        <maxDRAC time="223.00" position="1.75,-16.10" type="2" value="2.74" speed="8.13"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="204.70" end="243.30" ego="bg_r_S_in_W_out.5" foe="av56">
        <minTTC time="223.10" position="1.75,-16.10" type="3" value="1.46" speed="0.00"/>
        <maxDRAC time="223.00" position="1.75,-16.10" type="3" value="2.74" speed="0.00"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="215.40" end="233.10" ego="bg_r_S_in_W_out.5" foe="av59">
        <minTTC time="233.10" position="-4.28,0.45" type="13" value="0.15" speed="2.39"/>
        <maxDRAC time="233.10" position="-4.28,0.45" type="13" value="7.88" speed="2.39"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="219.80" end="235.50" ego="bg_r_S_in_W_out.5" foe="av61">
        <minTTC time="221.10" position="-0.18,-5.25" type="10" value="6.00" speed="5.35"/>
        <maxDRAC time="221.50" position="1.12,-6.27" type="11" value="1.18" speed="4.90"/>
        <PET time="231.27" position="1.12,-6.27" type="17" value="1.48" speed="4.72"/>
    </conflict>
    <conflict begin="228.40" end="276.00" ego="av52" foe="av62">
        <minTTC time="237.70" position="1.90,5.25" type="12" value="1.02" speed="0.00"/>
        <maxDRAC time="236.70" position="1.90,5.25" type="12" value="3.26" speed="0.00"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="228.40" end="276.00" ego="av62" foe="av52">
        <minTTC time="237.70" position="1.90,5.25" type="13" value="1.02" speed="3.91"/>
        <maxDRAC time="236.70" position="1.90,5.25" type="13" value="3.26" speed="7.53"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="228.20" end="233.10" ego="av63" foe="av59">
        <minTTC time="232.50" position="-6.18,-5.25" type="11" value="2.28" speed="8.28"/>
        <maxDRAC time="232.60" position="-5.25,-4.32" type="10" value="3.01" speed="8.10"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="234.80" end="325.20" ego="av64" foe="bg_r_E_in_S_out.6">
        <minTTC time="239.50" position="16.10,1.75" type="2" value="1.39" speed="7.68"/>
        <maxDRAC time="239.40" position="16.10,1.75" type="2" value="2.86" speed="8.10"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="256.80" end="325.20" ego="av64" foe="av77">
        <minTTC time="265.90" position="26.05,1.75" type="3" value="1.50" speed="0.00"/>
        <maxDRAC time="265.80" position="26.05,1.75" type="3" value="2.68" speed="0.00"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="222.60" end="234.80" ego="bg_r_E_in_S_out.6" foe="av58">
        <minTTC time="225.20" position="5.25,-0.18" type="10" value="3.73" speed="12.36"/>
        <maxDRAC time="225.30" position="6.27,1.12" type="11" value="3.32" speed="11.91"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="240.40" end="327.00" ego="av67" foe="bg_r_S_in_N_out.6">
        <minTTC time="245.10" position="5.25,-16.10" type="2" value="1.39" speed="7.68"/>
        <maxDRAC time="245.00" position="5.25,-16.10" type="2" value="2.86" speed="8.10"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="224.30" end="327.40" ego="bg_r_W_in_N_out.6" foe="bg_r_N_in_S_out.6">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="236.10" position="-6.24,-1.11" type="11" value="0.14" speed="2.73"/>
        <PET time="323.32" position="-6.24,-1.11" type="17" value="1.47" speed="6.76"/>
    </conflict>
    <conflict begin="256.80" end="330.80" ego="av67" foe="av76">
        <minTTC time="261.50" position="5.25,-26.29" type="3" value="1.36" speed="0.00"/>
        <maxDRAC time="261.40" position="5.25,-26.29" type="3" value="2.92" speed="0.00"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="224.30" end="330.80" ego="bg_r_N_in_S_out.6" foe="bg_r_W_in_N_out.6">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="236.10" position="-6.24,-1.11" type="10" value="0.14" speed="1.00"/>
        <PET time="323.32" position="-6.24,-1.11" type="17" value="1.47" speed="13.44"/>
    </conflict>
    <conflict begin="246.00" end="327.90" ego="bg_r_N_in_S_out.6" foe="av69">
        <minTTC time="250.70" position="-5.25,16.10" type="3" value="1.39" speed="0.00"/>
        <maxDRAC time="250.60" position="-5.25,16.10" type="3" value="2.86" speed="0.00"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="237.60" end="332.40" ego="av68" foe="av71">
        <minTTC time="249.90" position="-32.46,-5.25" type="3" value="1.42" speed="0.00"/>
        <maxDRAC time="249.80" position="-32.46,-5.25" type="3" value="2.80" speed="0.00"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="241.20" end="332.40" ego="av68" foe="bg_r_W_in_E_out.6">
        <minTTC time="245.90" position="-22.37,-5.25" type="2" value="1.44" speed="7.68"/>
        <maxDRAC time="245.80" position="-22.37,-5.25" type="2" value="2.77" speed="8.10"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="227.60" end="332.40" ego="bg_r_E_in_W_out.6" foe="bg_r_S_in_N_out.6">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="227.60" position="6.15,1.75" type="11" value="0.63" speed="5.27"/>
        <PET time="328.75" position="6.15,5.25" type="17" value="1.40" speed="6.57"/>
    </conflict>
    <conflict begin="237.60" end="332.40" ego="av71" foe="av68">
        <minTTC time="249.90" position="-32.46,-5.25" type="2" value="1.42" speed="7.68"/>
        <maxDRAC time="249.80" position="-32.46,-5.25" type="2" value="2.80" speed="8.10"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="246.00" end="322.90" ego="av69" foe="bg_r_N_in_S_out.6">
        <minTTC time="250.70" position="-5.25,16.10" type="2" value="1.39" speed="7.68"/>
        <maxDRAC time="250.60" position="-5.25,16.10" type="2" value="2.86" speed="8.10"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="252.00" end="334.50" ego="av80" foe="bg_r_W_in_E_out.7">
        <minTTC time="325.40" position="-16.10,-1.75" type="2" value="1.49" speed="5.19"/>
        <maxDRAC time="266.20" position="-33.18,-1.75" type="2" value="2.34" speed="8.10"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="227.60" end="336.30" ego="bg_r_S_in_N_out.6" foe="bg_r_E_in_W_out.6">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="227.60" position="6.15,1.75" type="10" value="0.63" speed="11.43"/>
        <PET time="328.75" position="6.15,5.25" type="17" value="1.40" speed="14.02"/>
    </conflict>
    <conflict begin="240.40" end="330.80" ego="bg_r_S_in_N_out.6" foe="av67">
        <minTTC time="245.10" position="5.25,-16.10" type="3" value="1.39" speed="0.00"/>
        <maxDRAC time="245.00" position="5.25,-16.10" type="3" value="2.86" speed="0.00"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="254.40" end="336.40" ego="av69" foe="av74">
        <minTTC time="265.90" position="-5.25,26.29" type="3" value="1.46" speed="0.00"/>
        <maxDRAC time="265.80" position="-5.25,26.29" type="3" value="2.73" speed="0.00"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="234.80" end="325.20" ego="bg_r_E_in_S_out.6" foe="av64">
        <minTTC time="239.50" position="16.10,1.75" type="3" value="1.39" speed="0.00"/>
        <maxDRAC time="239.40" position="16.10,1.75" type="3" value="2.86" speed="0.00"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="252.00" end="341.70" ego="bg_r_W_in_E_out.7" foe="av80">
        <minTTC time="325.40" position="-16.10,-1.75" type="3" value="1.49" speed="0.00"/>
        <maxDRAC time="266.20" position="-33.18,-1.75" type="3" value="2.34" speed="0.10"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="241.20" end="332.40" ego="bg_r_W_in_E_out.6" foe="av68">
        <minTTC time="245.90" position="-22.37,-5.25" type="3" value="1.44" speed="0.00"/>
        <maxDRAC time="245.80" position="-22.37,-5.25" type="3" value="2.77" speed="0.00"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="252.00" end="346.00" ego="av74" foe="av79">
        <minTTC time="267.50" position="-5.25,37.72" type="3" value="1.43" speed="0.25"/>
        <maxDRAC time="267.40" position="-5.25,37.74" type="3" value="2.72" speed="0.10"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="254.40" end="336.40" ego="av74" foe="av69">
        <minTTC time="265.90" position="-5.25,26.29" type="2" value="1.46" speed="7.69"/>
        <maxDRAC time="265.80" position="-5.25,26.29" type="2" value="2.73" speed="8.10"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="252.00" end="346.00" ego="av79" foe="av74">
        <minTTC time="267.50" position="-5.25,37.72" type="2" value="1.43" speed="7.58"/>
        <maxDRAC time="267.40" position="-5.25,37.74" type="2" value="2.72" speed="7.92"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="250.40" end="348.40" ego="av76" foe="av78">
        <minTTC time="266.70" position="5.25,-36.73" type="3" value="1.38" speed="0.00"/>
        <maxDRAC time="266.60" position="5.25,-36.73" type="3" value="2.89" speed="0.00"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="256.80" end="330.80" ego="av76" foe="av67">
        <minTTC time="261.50" position="5.25,-26.29" type="2" value="1.36" speed="7.68"/>
        <maxDRAC time="261.40" position="5.25,-26.29" type="2" value="2.92" speed="8.10"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="256.80" end="325.20" ego="av77" foe="av64">
        <minTTC time="265.90" position="26.05,1.75" type="2" value="1.50" speed="7.68"/>
        <maxDRAC time="265.80" position="26.05,1.75" type="2" value="2.68" speed="8.10"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="250.40" end="348.40" ego="av78" foe="av76">
        <minTTC time="266.70" position="5.25,-36.73" type="2" value="1.38" speed="7.68"/>
        <maxDRAC time="266.60" position="5.25,-36.73" type="2" value="2.89" speed="8.10"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="256.00" end="356.00" ego="av81" foe="bg_r_N_in_S_out.7">
        <minTTC time="267.10" position="-1.75,58.68" type="2" value="1.46" speed="7.77"/>
        <maxDRAC time="267.00" position="-1.75,58.69" type="2" value="2.72" speed="8.14"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="291.60" end="357.30" ego="av87" foe="bg_r_W_in_S_out.8">
        <minTTC time="299.90" position="-65.90,-5.25" type="2" value="1.49" speed="7.68"/>
        <maxDRAC time="299.80" position="-65.95,-5.25" type="2" value="2.52" speed="8.10"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="256.00" end="356.00" ego="bg_r_N_in_S_out.7" foe="av81">
        <minTTC time="267.10" position="-1.75,58.68" type="3" value="1.46" speed="0.04"/>
        <maxDRAC time="267.00" position="-1.75,58.69" type="3" value="2.72" speed="0.04"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="288.80" end="361.10" ego="av85" foe="bg_r_E_in_N_out.8">
        <minTTC time="298.70" position="60.23,5.25" type="2" value="1.49" speed="7.68"/>
        <maxDRAC time="298.60" position="60.26,5.25" type="2" value="2.57" speed="8.10"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="332.80" end="361.30" ego="av85" foe="bg_r_W_in_N_out.7">
        <minTTC time="361.20" position="1.87,5.25" type="13" value="0.06" speed="4.40"/>
        <maxDRAC time="361.20" position="1.87,5.25" type="13" value="10.77" speed="4.40"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="288.80" end="361.30" ego="bg_r_E_in_N_out.8" foe="av85">
        <minTTC time="298.70" position="60.23,5.25" type="3" value="1.49" speed="0.27"/>
        <maxDRAC time="298.60" position="60.26,5.25" type="3" value="2.57" speed="0.31"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="291.60" end="364.70" ego="bg_r_W_in_S_out.8" foe="av87">
        <minTTC time="299.90" position="-65.90,-5.25" type="3" value="1.49" speed="0.48"/>
        <maxDRAC time="299.80" position="-65.95,-5.25" type="3" value="2.52" speed="0.51"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="265.00" end="365.00" ego="bg_r_E_in_S_out.7" foe="bg_r_N_in_E_out.7">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="330.60" position="4.82,0.73" type="11" value="0.09" speed="2.56"/>
        <PET time="361.07" position="4.82,0.73" type="17" value="1.43" speed="6.78"/>
    </conflict>
    <conflict begin="276.60" end="361.60" ego="bg_r_E_in_W_out.7" foe="bg_r_N_in_E_out.7">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="341.10" position="0.18,5.25" type="11" value="0.11" speed="1.82"/>
        <PET time="357.56" position="-1.11,6.24" type="17" value="1.49" speed="13.68"/>
    </conflict>
    <conflict begin="269.70" end="365.00" ego="av82" foe="bg_r_S_in_N_out.7">
        <minTTC time="274.70" position="5.25,-62.62" type="2" value="1.40" speed="7.68"/>
        <maxDRAC time="274.60" position="5.25,-62.63" type="2" value="2.81" speed="8.10"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="265.00" end="368.30" ego="bg_r_N_in_E_out.7" foe="bg_r_E_in_S_out.7">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="330.60" position="4.82,0.73" type="10" value="0.09" speed="0.64"/>
        <PET time="361.07" position="4.82,0.73" type="17" value="1.43" speed="13.22"/>
    </conflict>
    <conflict begin="276.60" end="361.60" ego="bg_r_N_in_E_out.7" foe="bg_r_E_in_W_out.7">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="341.10" position="0.18,5.25" type="10" value="0.11" speed="0.74"/>
        <PET time="357.56" position="-1.11,6.24" type="17" value="1.49" speed="6.72"/>
    </conflict>
    <conflict begin="308.10" end="371.40" ego="bg_r_W_in_N_out.8" foe="bg_r_N_in_S_out.8">
        <minTTC time="359.20" position="-6.24,-1.11" type="11" value="4.49" speed="2.36"/>
        <maxDRAC time="359.30" position="-5.25,0.18" type="10" value="0.67" speed="2.50"/>
        <PET time="367.36" position="-6.24,-1.11" type="17" value="1.49" speed="6.73"/>
    </conflict>
    <conflict begin="332.80" end="361.30" ego="bg_r_W_in_N_out.7" foe="av85">
        <minTTC time="361.20" position="1.87,5.25" type="12" value="0.06" speed="7.61"/>
        <maxDRAC time="361.20" position="1.87,5.25" type="12" value="10.77" speed="7.61"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="269.70" end="366.00" ego="bg_r_S_in_N_out.7" foe="av82">
        <minTTC time="274.70" position="5.25,-62.62" type="3" value="1.40" speed="0.08"/>
        <maxDRAC time="274.60" position="5.25,-62.63" type="3" value="2.81" speed="0.09"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="309.70" end="374.80" ego="bg_r_N_in_E_out.8" foe="bg_r_W_in_N_out.8">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="359.00" position="-0.73,4.82" type="11" value="0.60" speed="5.44"/>
        <PET time="370.94" position="-0.73,4.82" type="17" value="1.48" speed="7.14"/>
    </conflict>
    <conflict begin="308.10" end="374.80" ego="bg_r_N_in_S_out.8" foe="bg_r_W_in_N_out.8">
        <minTTC time="359.20" position="-6.24,-1.11" type="10" value="4.49" speed="4.37"/>
        <maxDRAC time="359.30" position="-5.25,0.18" type="11" value="0.67" speed="4.15"/>
        <PET time="367.36" position="-6.24,-1.11" type="17" value="1.49" speed="12.83"/>
    </conflict>
    <conflict begin="330.80" end="377.10" ego="bg_r_E_in_S_out.8" foe="bg_r_S_in_W_out.8">
        <minTTC time="347.00" position="0.81,-2.19" type="11" value="202.70" speed="0.16"/>
        <maxDRAC time="364.80" position="0.73,-4.82" type="10" value="0.28" speed="1.18"/>
        <PET time="369.90" position="0.73,-4.82" type="17" value="1.45" speed="13.40"/>
    </conflict>
    <conflict begin="309.70" end="378.10" ego="bg_r_W_in_N_out.8" foe="bg_r_N_in_E_out.8">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="359.00" position="-0.73,4.82" type="10" value="0.60" speed="1.98"/>
        <PET time="370.94" position="-0.73,4.82" type="17" value="1.48" speed="11.09"/>
    </conflict>
    <conflict begin="330.80" end="373.80" ego="bg_r_S_in_W_out.8" foe="bg_r_E_in_S_out.8">
        <minTTC time="347.00" position="0.81,-2.19" type="10" value="202.70" speed="2.53"/>
        <maxDRAC time="364.80" position="0.73,-4.82" type="11" value="0.28" speed="2.61"/>
        <PET time="369.90" position="0.73,-4.82" type="17" value="1.45" speed="6.96"/>
    </conflict>
    <conflict begin="333.80" end="381.00" ego="bg_r_N_in_S_out.9" foe="bg_r_E_in_W_out.8">
        <minTTC time="366.10" position="-5.25,2.65" type="11" value="10.80" speed="1.60"/>
        <maxDRAC time="367.20" position="-4.35,1.75" type="10" value="0.51" speed="2.69"/>
        <PET time="377.22" position="-5.25,2.65" type="17" value="1.24" speed="7.68"/>
    </conflict>
    <conflict begin="342.70" end="384.10" ego="bg_r_E_in_W_out.9" foe="bg_r_N_in_S_out.9">
        <minTTC time="367.60" position="-4.35,5.25" type="11" value="3.95" speed="4.52"/>
        <maxDRAC time="367.60" position="-4.35,5.25" type="11" value="0.41" speed="4.52"/>
        <PET time="376.50" position="-5.25,6.15" type="17" value="1.48" speed="12.54"/>
    </conflict>
    <conflict begin="333.80" end="384.10" ego="bg_r_E_in_W_out.8" foe="bg_r_N_in_S_out.9">
        <minTTC time="366.10" position="-5.25,2.65" type="10" value="10.80" speed="2.55"/>
        <maxDRAC time="367.20" position="-4.35,1.75" type="11" value="0.51" speed="4.17"/>
        <PET time="377.22" position="-5.25,2.65" type="17" value="1.24" speed="13.21"/>
    </conflict>
    <conflict begin="342.70" end="380.10" ego="bg_r_N_in_S_out.9" foe="bg_r_E_in_W_out.9">
        <minTTC time="367.60" position="-4.35,5.25" type="10" value="3.95" speed="3.31"/>
        <maxDRAC time="367.60" position="-4.35,5.25" type="10" value="0.41" speed="3.31"/>
        <PET time="376.50" position="-5.25,6.15" type="17" value="1.48" speed="6.77"/>
    </conflict>
    <conflict begin="340.80" end="394.40" ego="av88" foe="bg_r_S_in_W_out.9">
        <minTTC time="393.40" position="0.73,-4.85" type="10" value="0.87" speed="5.99"/>
        <maxDRAC time="392.80" position="0.81,-2.19" type="11" value="2.32" speed="7.05"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="340.80" end="394.40" ego="bg_r_S_in_W_out.9" foe="av88">
        <minTTC time="393.40" position="0.73,-4.85" type="11" value="0.87" speed="3.37"/>
        <maxDRAC time="392.80" position="0.81,-2.19" type="10" value="2.32" speed="2.18"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
</SSMLog>
