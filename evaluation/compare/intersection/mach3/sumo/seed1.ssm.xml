<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-20T01:02:27.412940+00:00 by Eclipse SUMO libsumo 1.28.0
<libsumoConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/libsumoConfiguration.xsd">

    <input>
        <net-file value="/work/main/networks/intersection.net.xml"/>
        <route-files value="/work/main/routes/intersection.rou.xml,/tmp/mach3-sumo-l1_u653x/intersection.background.rou.xml"/>
    </input>

    <output>
        <queue-output value="/work/main/evaluation/compare/intersection/mach3/sumo/seed1.queue.xml"/>
        <queue-output.aggregation value="60"/>
        <queue-output.percentile value="95"/>
        <tripinfo-output value="/work/main/evaluation/compare/intersection/mach3/sumo/seed1.tripinfo.xml"/>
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
        <device.ssm.file value="/work/main/evaluation/compare/intersection/mach3/sumo/seed1.ssm.xml"/>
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
    <conflict begin="8.10" end="26.10" ego="bg_r_W_in_E_out.0" foe="bg_r_S_in_W_out.0">
        <minTTC time="9.20" position="1.11,-6.24" type="10" value="3.25" speed="11.92"/>
        <maxDRAC time="8.90" position="1.11,-6.24" type="10" value="1.53" speed="11.82"/>
        <PET time="22.02" position="1.11,-6.24" type="17" value="1.45" speed="11.88"/>
    </conflict>
    <conflict begin="43.30" end="56.10" ego="bg_r_E_in_W_out.1" foe="bg_r_N_in_S_out.1">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="43.40" position="-5.25,6.15" type="10" value="3.49" speed="13.60"/>
        <PET time="54.85" position="-4.35,5.25" type="17" value="5.10" speed="9.19"/>
    </conflict>
    <conflict begin="43.30" end="60.30" ego="bg_r_N_in_S_out.1" foe="bg_r_E_in_W_out.1">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="43.40" position="-5.25,6.15" type="11" value="3.49" speed="14.37"/>
        <PET time="54.85" position="-4.35,5.25" type="17" value="5.10" speed="15.02"/>
    </conflict>
    <conflict begin="44.20" end="57.30" ego="bg_r_W_in_N_out.1" foe="bg_r_N_in_E_out.1">
        <minTTC time="45.10" position="-0.81,2.19" type="11" value="3.96" speed="12.39"/>
        <maxDRAC time="45.20" position="-0.73,4.82" type="10" value="3.18" speed="12.40"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="44.20" end="60.20" ego="bg_r_N_in_E_out.1" foe="bg_r_W_in_N_out.1">
        <minTTC time="45.10" position="-0.81,2.19" type="10" value="3.96" speed="12.34"/>
        <maxDRAC time="45.20" position="-0.73,4.82" type="11" value="3.18" speed="11.89"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="79.70" end="92.10" ego="bg_r_W_in_N_out.2" foe="bg_r_N_in_E_out.2">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="79.70" position="-0.73,4.82" type="10" value="3.03" speed="12.90"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="79.00" end="92.10" ego="bg_r_E_in_W_out.2" foe="bg_r_N_in_E_out.2">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="79.30" position="-1.11,6.24" type="10" value="3.75" speed="11.50"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="78.00" end="95.40" ego="av12" foe="bg_r_W_in_E_out.2">
        <minTTC time="80.50" position="-3.62,-1.75" type="12" value="2.03" speed="0.00"/>
        <maxDRAC time="80.50" position="-3.62,-1.75" type="12" value="3.30" speed="0.00"/>
        <PET time="91.11" position="-3.62,-1.75" type="17" value="8.91" speed="8.30"/>
    </conflict>
    <conflict begin="77.70" end="94.60" ego="bg_r_N_in_E_out.2" foe="bg_r_S_in_N_out.2">
        <minTTC time="79.00" position="1.75,-1.10" type="10" value="2.73" speed="15.36"/>
        <maxDRAC time="79.10" position="0.25,3.03" type="11" value="3.09" speed="14.91"/>
        <PET time="88.04" position="1.75,-1.10" type="17" value="1.69" speed="12.50"/>
    </conflict>
    <conflict begin="78.40" end="96.40" ego="bg_r_N_in_E_out.2" foe="bg_r_E_in_S_out.2">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="79.10" position="2.19,0.81" type="11" value="3.13" speed="14.91"/>
        <PET time="93.91" position="4.82,0.73" type="17" value="7.20" speed="15.41"/>
    </conflict>
    <conflict begin="79.00" end="95.90" ego="bg_r_N_in_E_out.2" foe="bg_r_E_in_W_out.2">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="79.30" position="-1.11,6.24" type="11" value="3.75" speed="14.01"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="79.70" end="94.40" ego="bg_r_N_in_E_out.2" foe="bg_r_W_in_N_out.2">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="79.70" position="-0.73,4.82" type="11" value="3.03" speed="12.25"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="77.70" end="92.10" ego="bg_r_S_in_N_out.2" foe="bg_r_N_in_E_out.2">
        <minTTC time="79.00" position="1.75,-1.10" type="11" value="2.73" speed="14.83"/>
        <maxDRAC time="79.10" position="0.25,3.03" type="10" value="3.09" speed="14.77"/>
        <PET time="88.04" position="1.75,-1.10" type="17" value="1.69" speed="7.89"/>
    </conflict>
    <conflict begin="78.30" end="94.60" ego="bg_r_S_in_N_out.2" foe="bg_r_W_in_E_out.2">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="79.60" position="1.75,-2.65" type="11" value="3.26" speed="14.15"/>
        <PET time="91.93" position="0.85,-1.75" type="17" value="3.15" speed="14.72"/>
    </conflict>
    <conflict begin="78.40" end="95.30" ego="bg_r_S_in_N_out.2" foe="bg_r_E_in_S_out.2">
        <minTTC time="79.50" position="3.65,0.10" type="10" value="3.19" speed="14.56"/>
        <maxDRAC time="79.60" position="1.75,-3.60" type="11" value="3.41" speed="14.15"/>
        <PET time="94.17" position="3.65,0.10" type="17" value="5.51" speed="14.81"/>
    </conflict>
    <conflict begin="80.80" end="101.00" ego="bg_r_S_in_W_out.2" foe="bg_r_E_in_S_out.2">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="81.00" position="0.81,-2.19" type="10" value="2.50" speed="10.31"/>
        <PET time="97.12" position="0.73,-4.82" type="17" value="1.42" speed="6.94"/>
    </conflict>
    <conflict begin="78.40" end="95.30" ego="av17" foe="bg_r_E_in_S_out.2">
        <minTTC time="80.10" position="6.27,1.12" type="10" value="2.38" speed="5.77"/>
        <maxDRAC time="81.40" position="6.27,1.12" type="10" value="3.03" speed="3.66"/>
        <PET time="93.57" position="6.27,1.12" type="17" value="8.68" speed="8.30"/>
    </conflict>
    <conflict begin="78.30" end="88.70" ego="bg_r_W_in_E_out.2" foe="av12">
        <minTTC time="80.50" position="-3.62,-1.75" type="13" value="2.03" speed="13.37"/>
        <maxDRAC time="80.50" position="-3.62,-1.75" type="13" value="3.30" speed="13.37"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="78.30" end="97.10" ego="bg_r_W_in_E_out.2" foe="av18">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="80.60" position="4.33,-1.75" type="11" value="2.48" speed="12.95"/>
        <PET time="92.44" position="4.32,-1.75" type="17" value="1.43" speed="8.86"/>
    </conflict>
    <conflict begin="78.30" end="94.60" ego="bg_r_W_in_E_out.2" foe="bg_r_S_in_N_out.2">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="79.60" position="1.75,-2.65" type="10" value="3.26" speed="13.43"/>
        <PET time="91.93" position="0.85,-1.75" type="17" value="3.15" speed="8.14"/>
    </conflict>
    <conflict begin="78.40" end="90.60" ego="bg_r_E_in_S_out.2" foe="av17">
        <minTTC time="80.10" position="6.27,1.12" type="11" value="2.38" speed="13.22"/>
        <maxDRAC time="81.40" position="6.27,1.12" type="11" value="3.03" speed="10.03"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="78.40" end="97.10" ego="bg_r_E_in_S_out.2" foe="av18">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="80.80" position="6.27,1.12" type="11" value="3.07" speed="12.72"/>
        <PET time="93.57" position="6.27,1.12" type="17" value="2.17" speed="6.72"/>
    </conflict>
    <conflict begin="78.40" end="92.10" ego="bg_r_E_in_S_out.2" foe="bg_r_N_in_E_out.2">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="79.10" position="2.19,0.81" type="10" value="3.13" speed="13.20"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="78.40" end="94.60" ego="bg_r_E_in_S_out.2" foe="bg_r_S_in_N_out.2">
        <minTTC time="79.50" position="3.65,0.10" type="11" value="3.19" speed="13.25"/>
        <maxDRAC time="79.60" position="1.75,-3.60" type="10" value="3.41" speed="13.21"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="80.80" end="104.40" ego="bg_r_E_in_S_out.2" foe="bg_r_S_in_W_out.2">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="81.00" position="0.81,-2.19" type="11" value="2.50" speed="11.82"/>
        <PET time="97.12" position="0.73,-4.82" type="17" value="1.42" speed="13.20"/>
    </conflict>
    <conflict begin="78.30" end="97.10" ego="av18" foe="bg_r_W_in_E_out.2">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="80.60" position="4.33,-1.75" type="10" value="2.48" speed="7.02"/>
        <PET time="92.44" position="4.32,-1.75" type="17" value="1.43" speed="8.29"/>
    </conflict>
    <conflict begin="78.40" end="97.10" ego="av18" foe="bg_r_E_in_S_out.2">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="80.80" position="6.27,1.12" type="10" value="3.07" speed="6.86"/>
        <PET time="93.57" position="6.27,1.12" type="17" value="2.17" speed="8.30"/>
    </conflict>
    <conflict begin="113.40" end="133.90" ego="bg_r_N_in_S_out.3" foe="bg_r_W_in_E_out.3">
        <minTTC time="125.10" position="-5.25,-4.35" type="13" value="85.31" speed="0.17"/>
        <maxDRAC time="114.50" position="-6.15,-5.25" type="10" value="3.88" speed="15.51"/>
        <PET time="129.55" position="-5.25,-4.35" type="17" value="2.20" speed="8.95"/>
    </conflict>
    <conflict begin="113.40" end="133.90" ego="bg_r_W_in_E_out.3" foe="bg_r_N_in_S_out.3">
        <minTTC time="125.10" position="-5.25,-4.35" type="12" value="85.31" speed="0.83"/>
        <maxDRAC time="114.50" position="-6.15,-5.25" type="11" value="3.88" speed="15.63"/>
        <PET time="129.55" position="-5.25,-4.35" type="17" value="2.20" speed="11.03"/>
    </conflict>
    <conflict begin="114.80" end="138.00" ego="bg_r_W_in_E_out.3" foe="bg_r_E_in_S_out.3">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="114.90" position="-1.87,-5.25" type="11" value="3.04" speed="13.86"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="114.80" end="137.80" ego="bg_r_W_in_E_out.3" foe="bg_r_S_in_N_out.3">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="114.80" position="0.85,-5.25" type="11" value="3.00" speed="14.30"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="114.80" end="133.90" ego="bg_r_S_in_N_out.3" foe="bg_r_W_in_E_out.3">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="114.80" position="0.85,-5.25" type="10" value="3.00" speed="12.57"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="116.30" end="153.80" ego="bg_r_S_in_W_out.3" foe="bg_r_E_in_S_out.3">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="116.80" position="0.73,-4.82" type="11" value="0.96" speed="10.42"/>
        <PET time="149.90" position="0.73,-4.82" type="17" value="1.41" speed="7.16"/>
    </conflict>
    <conflict begin="114.80" end="133.90" ego="bg_r_E_in_S_out.3" foe="bg_r_W_in_E_out.3">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="114.90" position="-1.87,-5.25" type="10" value="3.04" speed="12.39"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="116.30" end="157.00" ego="bg_r_E_in_S_out.3" foe="bg_r_S_in_W_out.3">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="116.80" position="0.73,-4.82" type="10" value="0.96" speed="8.47"/>
        <PET time="149.90" position="0.73,-4.82" type="17" value="1.41" speed="12.35"/>
    </conflict>
    <conflict begin="131.40" end="179.00" ego="av33" foe="av36">
        <minTTC time="166.70" position="0.73,-4.85" type="11" value="1.31" speed="1.91"/>
        <maxDRAC time="167.00" position="0.83,-2.17" type="10" value="0.78" speed="1.62"/>
        <PET time="171.90" position="0.83,-2.17" type="17" value="1.90" speed="8.30"/>
    </conflict>
    <conflict begin="151.50" end="179.00" ego="bg_r_W_in_E_out.4" foe="av36">
        <minTTC time="173.40" position="-1.90,-5.25" type="13" value="4.12" speed="1.92"/>
        <maxDRAC time="168.10" position="-1.90,-5.25" type="11" value="0.60" speed="4.15"/>
        <PET time="175.32" position="-1.90,-5.25" type="17" value="1.48" speed="7.93"/>
    </conflict>
    <conflict begin="151.30" end="182.50" ego="bg_r_N_in_E_out.4" foe="bg_r_E_in_W_out.4">
        <minTTC time="151.50" position="0.18,5.25" type="10" value="4.13" speed="13.94"/>
        <maxDRAC time="151.40" position="-1.11,6.24" type="11" value="3.62" speed="14.31"/>
        <PET time="175.99" position="0.18,5.25" type="17" value="1.53" speed="10.53"/>
    </conflict>
    <conflict begin="151.50" end="185.90" ego="bg_r_W_in_E_out.4" foe="bg_r_S_in_N_out.4">
        <minTTC time="165.00" position="0.85,-5.25" type="11" value="10.22" speed="2.14"/>
        <maxDRAC time="151.70" position="1.75,-2.65" type="10" value="1.17" speed="11.14"/>
        <PET time="178.36" position="5.25,-6.15" type="17" value="1.36" speed="11.21"/>
    </conflict>
    <conflict begin="131.40" end="176.50" ego="av36" foe="av33">
        <minTTC time="166.70" position="0.73,-4.85" type="10" value="1.31" speed="2.54"/>
        <maxDRAC time="167.00" position="0.83,-2.17" type="11" value="0.78" speed="2.74"/>
        <PET time="171.90" position="0.83,-2.17" type="17" value="1.90" speed="6.08"/>
    </conflict>
    <conflict begin="151.50" end="182.00" ego="av36" foe="bg_r_W_in_E_out.4">
        <minTTC time="173.40" position="-1.90,-5.25" type="12" value="4.12" speed="5.20"/>
        <maxDRAC time="168.10" position="-1.90,-5.25" type="10" value="0.60" speed="1.13"/>
        <PET time="175.32" position="-1.90,-5.25" type="17" value="1.48" speed="8.28"/>
    </conflict>
    <conflict begin="151.30" end="180.80" ego="bg_r_E_in_W_out.4" foe="bg_r_N_in_E_out.4">
        <minTTC time="151.50" position="0.18,5.25" type="11" value="4.13" speed="13.76"/>
        <maxDRAC time="151.40" position="-1.11,6.24" type="10" value="3.62" speed="13.77"/>
        <PET time="175.99" position="0.18,5.25" type="17" value="1.53" speed="8.40"/>
    </conflict>
    <conflict begin="151.50" end="182.00" ego="bg_r_S_in_N_out.4" foe="bg_r_W_in_E_out.4">
        <minTTC time="165.00" position="0.85,-5.25" type="10" value="10.22" speed="1.52"/>
        <maxDRAC time="151.70" position="1.75,-2.65" type="11" value="1.17" speed="10.95"/>
        <PET time="178.36" position="5.25,-6.15" type="17" value="1.36" speed="6.75"/>
    </conflict>
    <conflict begin="157.30" end="185.90" ego="av45" foe="bg_r_S_in_N_out.4">
        <minTTC time="177.50" position="5.25,4.32" type="10" value="5.39" speed="3.07"/>
        <maxDRAC time="177.60" position="6.15,5.25" type="11" value="0.57" speed="2.93"/>
        <PET time="181.89" position="6.15,5.25" type="17" value="1.00" speed="4.42"/>
    </conflict>
    <conflict begin="157.30" end="190.50" ego="bg_r_S_in_N_out.4" foe="av45">
        <minTTC time="177.50" position="5.25,4.32" type="11" value="5.39" speed="2.50"/>
        <maxDRAC time="177.60" position="6.15,5.25" type="10" value="0.57" speed="2.71"/>
        <PET time="181.89" position="6.15,5.25" type="17" value="1.00" speed="12.42"/>
    </conflict>
    <conflict begin="157.30" end="193.00" ego="av45" foe="av41">
        <minTTC time="181.90" position="1.90,5.25" type="11" value="2.53" speed="1.67"/>
        <maxDRAC time="160.50" position="1.90,5.25" type="11" value="0.65" speed="7.72"/>
        <PET time="186.31" position="0.45,4.28" type="17" value="0.97" speed="8.30"/>
    </conflict>
    <conflict begin="157.30" end="191.40" ego="av41" foe="av45">
        <minTTC time="181.90" position="1.90,5.25" type="10" value="2.53" speed="2.65"/>
        <maxDRAC time="160.50" position="1.90,5.25" type="10" value="0.65" speed="1.48"/>
        <PET time="186.31" position="0.45,4.28" type="17" value="0.97" speed="5.51"/>
    </conflict>
    <conflict begin="183.40" end="203.30" ego="av51" foe="av37">
        <minTTC time="193.60" position="-0.45,-4.28" type="10" value="2.16" speed="2.55"/>
        <maxDRAC time="193.30" position="-1.90,-5.25" type="11" value="0.48" speed="2.22"/>
        <PET time="196.89" position="-0.45,-4.28" type="17" value="1.02" speed="8.26"/>
    </conflict>
    <conflict begin="182.90" end="201.80" ego="av37" foe="av51">
        <minTTC time="193.60" position="-0.45,-4.28" type="11" value="2.16" speed="1.98"/>
        <maxDRAC time="193.30" position="-1.90,-5.25" type="10" value="0.48" speed="2.15"/>
        <PET time="196.89" position="-0.45,-4.28" type="17" value="1.02" speed="5.64"/>
    </conflict>
    <conflict begin="190.00" end="209.00" ego="bg_r_E_in_W_out.5" foe="bg_r_W_in_N_out.4">
        <minTTC time="193.30" position="0.46,4.31" type="10" value="140.28" speed="9.21"/>
        <maxDRAC time="194.90" position="1.87,5.25" type="11" value="0.17" speed="7.50"/>
        <PET time="205.27" position="1.87,5.25" type="17" value="1.30" speed="7.72"/>
    </conflict>
    <conflict begin="189.10" end="212.00" ego="bg_r_W_in_N_out.4" foe="bg_r_E_in_W_out.5">
        <minTTC time="193.30" position="0.46,4.31" type="11" value="140.28" speed="0.10"/>
        <maxDRAC time="194.90" position="1.87,5.25" type="10" value="0.17" speed="0.23"/>
        <PET time="205.27" position="1.87,5.25" type="17" value="1.30" speed="12.85"/>
    </conflict>
    <conflict begin="188.30" end="225.70" ego="bg_r_N_in_S_out.5" foe="bg_r_W_in_E_out.5">
        <minTTC time="214.30" position="-5.25,-4.35" type="11" value="159.46" speed="0.10"/>
        <maxDRAC time="188.70" position="-1.75,-4.35" type="11" value="0.95" speed="10.59"/>
        <PET time="220.59" position="-5.25,-4.35" type="17" value="1.29" speed="9.00"/>
    </conflict>
    <conflict begin="188.30" end="225.70" ego="bg_r_W_in_E_out.5" foe="bg_r_N_in_S_out.5">
        <minTTC time="214.30" position="-5.25,-4.35" type="10" value="159.46" speed="0.29"/>
        <maxDRAC time="188.70" position="-1.75,-4.35" type="10" value="0.95" speed="8.18"/>
        <PET time="220.59" position="-5.25,-4.35" type="17" value="1.29" speed="10.33"/>
    </conflict>
    <conflict begin="215.40" end="241.40" ego="av59" foe="av52">
        <minTTC time="226.40" position="-6.27,-1.12" type="10" value="2.83" speed="3.41"/>
        <maxDRAC time="219.40" position="-5.25,0.21" type="11" value="0.86" speed="7.05"/>
        <PET time="230.38" position="-6.27,-1.12" type="17" value="1.43" speed="8.30"/>
    </conflict>
    <conflict begin="221.90" end="246.70" ego="bg_r_S_in_W_out.5" foe="bg_r_N_in_S_out.6">
        <minTTC time="227.00" position="-4.31,0.46" type="11" value="88.36" speed="0.15"/>
        <maxDRAC time="222.20" position="-5.25,1.87" type="10" value="1.82" speed="3.40"/>
        <PET time="239.93" position="-5.25,1.87" type="17" value="1.40" speed="11.41"/>
    </conflict>
    <conflict begin="221.90" end="243.60" ego="bg_r_N_in_S_out.6" foe="bg_r_S_in_W_out.5">
        <minTTC time="227.00" position="-4.31,0.46" type="10" value="88.36" speed="4.82"/>
        <maxDRAC time="222.20" position="-5.25,1.87" type="11" value="1.82" speed="14.11"/>
        <PET time="239.93" position="-5.25,1.87" type="17" value="1.40" speed="7.70"/>
    </conflict>
    <conflict begin="215.40" end="234.70" ego="av52" foe="av59">
        <minTTC time="226.40" position="-6.27,-1.12" type="11" value="2.83" speed="1.04"/>
        <maxDRAC time="219.40" position="-5.25,0.21" type="10" value="0.86" speed="2.19"/>
        <PET time="230.38" position="-6.27,-1.12" type="17" value="1.43" speed="3.99"/>
    </conflict>
    <conflict begin="228.20" end="250.30" ego="bg_r_W_in_N_out.5" foe="av62">
        <minTTC time="242.20" position="0.45,4.28" type="13" value="8.10" speed="1.50"/>
        <maxDRAC time="230.60" position="1.87,5.25" type="10" value="0.51" speed="1.38"/>
        <PET time="245.44" position="0.45,4.28" type="17" value="1.49" speed="8.46"/>
    </conflict>
    <conflict begin="226.00" end="254.90" ego="bg_r_S_in_N_out.6" foe="bg_r_E_in_W_out.6">
        <minTTC time="242.20" position="5.25,4.35" type="11" value="11.22" speed="1.95"/>
        <maxDRAC time="236.00" position="6.15,5.25" type="10" value="0.37" speed="4.31"/>
        <PET time="249.79" position="5.25,4.35" type="17" value="1.27" speed="9.23"/>
    </conflict>
    <conflict begin="228.20" end="251.40" ego="av62" foe="bg_r_W_in_N_out.5">
        <minTTC time="242.20" position="0.45,4.28" type="12" value="8.10" speed="2.80"/>
        <maxDRAC time="230.60" position="1.87,5.25" type="11" value="0.51" speed="6.68"/>
        <PET time="245.44" position="0.45,4.28" type="17" value="1.49" speed="8.30"/>
    </conflict>
    <conflict begin="226.00" end="254.90" ego="bg_r_E_in_W_out.6" foe="bg_r_S_in_N_out.6">
        <minTTC time="242.20" position="5.25,4.35" type="10" value="11.22" speed="2.56"/>
        <maxDRAC time="236.00" position="6.15,5.25" type="11" value="0.37" speed="3.85"/>
        <PET time="249.79" position="5.25,4.35" type="17" value="1.27" speed="8.54"/>
    </conflict>
    <conflict begin="228.20" end="266.90" ego="av63" foe="av56">
        <minTTC time="252.00" position="1.12,-6.27" type="10" value="2.34" speed="2.00"/>
        <maxDRAC time="250.50" position="-0.21,-5.25" type="11" value="0.40" speed="2.21"/>
        <PET time="261.96" position="1.12,-6.27" type="17" value="1.10" speed="8.28"/>
    </conflict>
    <conflict begin="228.20" end="266.90" ego="av56" foe="av63">
        <minTTC time="252.00" position="1.12,-6.27" type="11" value="2.34" speed="0.52"/>
        <maxDRAC time="250.50" position="-0.21,-5.25" type="10" value="0.40" speed="1.42"/>
        <PET time="261.96" position="1.12,-6.27" type="17" value="1.10" speed="2.00"/>
    </conflict>
    <conflict begin="259.60" end="355.60" ego="bg_r_W_in_N_out.6" foe="bg_r_N_in_S_out.7">
        <minTTC time="274.20" position="-6.24,-1.11" type="11" value="22.44" speed="0.41"/>
        <maxDRAC time="344.00" position="-5.25,0.18" type="10" value="0.36" speed="0.69"/>
        <PET time="348.21" position="-5.25,0.18" type="17" value="1.22" speed="12.66"/>
    </conflict>
    <conflict begin="297.90" end="356.20" ego="bg_r_W_in_N_out.6" foe="bg_r_E_in_W_out.8">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="328.00" position="0.46,4.31" type="11" value="0.03" speed="2.32"/>
        <PET time="349.41" position="1.87,5.25" type="17" value="1.30" speed="14.01"/>
    </conflict>
    <conflict begin="297.90" end="360.10" ego="bg_r_E_in_W_out.8" foe="bg_r_N_in_S_out.8">
        <minTTC time="336.90" position="-5.25,6.15" type="10" value="259.09" speed="0.11"/>
        <maxDRAC time="297.90" position="-5.25,6.15" type="10" value="0.17" speed="4.56"/>
        <PET time="352.57" position="-5.25,6.15" type="17" value="1.41" speed="13.11"/>
    </conflict>
    <conflict begin="297.90" end="353.20" ego="bg_r_E_in_W_out.8" foe="bg_r_W_in_N_out.6">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="328.00" position="0.46,4.31" type="10" value="0.03" speed="0.21"/>
        <PET time="349.41" position="1.87,5.25" type="17" value="1.30" speed="7.73"/>
    </conflict>
    <conflict begin="259.60" end="353.20" ego="bg_r_N_in_S_out.7" foe="bg_r_W_in_N_out.6">
        <minTTC time="274.20" position="-6.24,-1.11" type="10" value="22.44" speed="1.32"/>
        <maxDRAC time="344.00" position="-5.25,0.18" type="11" value="0.36" speed="3.07"/>
        <PET time="348.21" position="-5.25,0.18" type="17" value="1.22" speed="5.54"/>
    </conflict>
    <conflict begin="297.90" end="356.20" ego="bg_r_N_in_S_out.8" foe="bg_r_E_in_W_out.8">
        <minTTC time="336.90" position="-5.25,6.15" type="11" value="259.09" speed="0.04"/>
        <maxDRAC time="297.90" position="-5.25,6.15" type="11" value="0.17" speed="2.32"/>
        <PET time="352.57" position="-5.25,6.15" type="17" value="1.41" speed="6.80"/>
    </conflict>
    <conflict begin="301.80" end="370.30" ego="av87" foe="bg_r_E_in_S_out.8">
        <minTTC time="345.70" position="-0.45,-4.28" type="10" value="222.25" speed="0.12"/>
        <maxDRAC time="357.40" position="-0.45,-4.28" type="10" value="0.36" speed="1.37"/>
        <PET time="366.23" position="-1.87,-5.25" type="17" value="0.98" speed="5.95"/>
    </conflict>
    <conflict begin="301.80" end="373.80" ego="bg_r_E_in_S_out.8" foe="av87">
        <minTTC time="345.70" position="-0.45,-4.28" type="11" value="222.25" speed="0.17"/>
        <maxDRAC time="357.40" position="-0.45,-4.28" type="11" value="0.36" speed="4.08"/>
        <PET time="366.23" position="-1.87,-5.25" type="17" value="0.98" speed="13.62"/>
    </conflict>
    <conflict begin="334.90" end="377.10" ego="bg_r_W_in_N_out.8" foe="bg_r_E_in_W_out.9">
        <minTTC time="358.70" position="0.46,4.31" type="11" value="3.57" speed="4.46"/>
        <maxDRAC time="358.70" position="0.46,4.31" type="11" value="0.48" speed="4.46"/>
        <PET time="370.34" position="1.87,5.25" type="17" value="1.22" speed="11.20"/>
    </conflict>
    <conflict begin="334.90" end="374.20" ego="bg_r_E_in_W_out.9" foe="bg_r_W_in_N_out.8">
        <minTTC time="358.70" position="0.46,4.31" type="10" value="3.57" speed="4.00"/>
        <maxDRAC time="358.70" position="0.46,4.31" type="10" value="0.48" speed="4.00"/>
        <PET time="370.34" position="1.87,5.25" type="17" value="1.22" speed="7.95"/>
    </conflict>
    <conflict begin="339.00" end="381.10" ego="bg_r_E_in_W_out.9" foe="bg_r_N_in_S_out.9">
        <minTTC time="352.80" position="-4.35,5.25" type="11" value="11.94" speed="2.76"/>
        <maxDRAC time="359.10" position="-4.35,5.25" type="11" value="0.31" speed="4.00"/>
        <PET time="373.46" position="-5.25,6.15" type="17" value="1.41" speed="12.56"/>
    </conflict>
    <conflict begin="331.10" end="385.10" ego="bg_r_N_in_S_out.9" foe="bg_r_W_in_E_out.9">
        <minTTC time="361.10" position="-6.15,-5.25" type="10" value="4.26" speed="4.28"/>
        <maxDRAC time="331.10" position="-6.15,-5.25" type="10" value="0.78" speed="11.94"/>
        <PET time="377.46" position="-6.15,-5.25" type="17" value="1.44" speed="11.99"/>
    </conflict>
    <conflict begin="339.00" end="377.10" ego="bg_r_N_in_S_out.9" foe="bg_r_E_in_W_out.9">
        <minTTC time="352.80" position="-4.35,5.25" type="10" value="11.94" speed="2.04"/>
        <maxDRAC time="359.10" position="-4.35,5.25" type="10" value="0.31" speed="0.92"/>
        <PET time="373.46" position="-5.25,6.15" type="17" value="1.41" speed="6.76"/>
    </conflict>
    <conflict begin="331.10" end="381.10" ego="bg_r_W_in_E_out.9" foe="bg_r_N_in_S_out.9">
        <minTTC time="361.10" position="-6.15,-5.25" type="11" value="4.26" speed="2.94"/>
        <maxDRAC time="331.10" position="-6.15,-5.25" type="11" value="0.78" speed="9.58"/>
        <PET time="377.46" position="-6.15,-5.25" type="17" value="1.44" speed="6.76"/>
    </conflict>
</SSMLog>
