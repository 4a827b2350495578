<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-20T01:01:00.255286+00:00 by Eclipse SUMO libsumo 1.28.0
<libsumoConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/libsumoConfiguration.xsd">

    <input>
        <net-file value="/work/main/networks/intersection.net.xml"/>
        <route-files value="/work/main/routes/intersection.rou.xml,/tmp/mach3-sumo-fvem473f/intersection.background.rou.xml"/>
    </input>

    <output>
        <queue-output value="/work/main/evaluation/compare/intersection/yield/sumo/seed1.queue.xml"/>
        <queue-output.aggregation value="60"/>
        <queue-output.percentile value="95"/>
        <tripinfo-output value="/work/main/evaluation/compare/intersection/yield/sumo/seed1.tripinfo.xml"/>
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
        <device.ssm.file value="/work/main/evaluation/compare/intersection/yield/sumo/seed1.ssm.xml"/>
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
        <minTTC time="23.00" position="6.18,5.25" type="11" value="2.23" speed="8.10"/>
        <maxDRAC time="23.00" position="6.18,5.25" type="11" value="1.57" speed="8.10"/>
        <PET time="26.55" position="6.17,5.25" type="17" value="0.15" speed="4.35"/>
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
    <conflict begin="18.60" end="36.10" ego="av1" foe="av2">
        <minTTC time="23.00" position="6.18,5.25" type="10" value="2.23" speed="8.30"/>
        <maxDRAC time="23.00" position="6.18,5.25" type="10" value="1.57" speed="8.30"/>
        <PET time="26.55" position="6.17,5.25" type="17" value="0.15" speed="8.30"/>
    </conflict>
    <conflict begin="43.30" end="56.10" ego="bg_r_E_in_W_out.1" foe="bg_r_N_in_S_out.1">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="43.40" position="-5.25,6.15" type="10" value="3.50" speed="13.62"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="42.20" end="56.40" ego="bg_r_N_in_S_out.1" foe="av5">
        <minTTC time="48.40" position="-4.31,0.46" type="10" value="2.71" speed="4.18"/>
        <maxDRAC time="43.40" position="-5.25,1.90" type="11" value="2.77" speed="14.37"/>
        <PET time="50.50" position="-4.31,0.46" type="17" value="0.17" speed="9.67"/>
    </conflict>
    <conflict begin="44.20" end="57.30" ego="bg_r_W_in_N_out.1" foe="bg_r_N_in_E_out.1">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="45.10" position="-0.73,4.82" type="10" value="3.21" speed="12.39"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="43.30" end="58.90" ego="bg_r_N_in_S_out.1" foe="bg_r_E_in_W_out.1">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="43.40" position="-5.25,6.15" type="11" value="3.50" speed="14.37"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="42.70" end="56.40" ego="bg_r_W_in_E_out.1" foe="av5">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="45.30" position="-3.62,-1.75" type="11" value="3.07" speed="12.14"/>
        <PET time="52.74" position="-3.62,-1.75" type="17" value="2.22" speed="7.39"/>
    </conflict>
    <conflict begin="42.20" end="56.10" ego="av5" foe="bg_r_N_in_S_out.1">
        <minTTC time="48.40" position="-4.31,0.46" type="11" value="2.71" speed="5.49"/>
        <maxDRAC time="43.40" position="-5.25,1.90" type="10" value="2.77" speed="8.30"/>
        <PET time="50.50" position="-4.31,0.46" type="17" value="0.17" speed="8.30"/>
    </conflict>
    <conflict begin="42.70" end="59.80" ego="av5" foe="bg_r_W_in_E_out.1">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="45.30" position="-3.62,-1.75" type="10" value="3.07" speed="8.30"/>
        <PET time="52.74" position="-3.62,-1.75" type="17" value="2.22" speed="8.30"/>
    </conflict>
    <conflict begin="44.20" end="60.20" ego="bg_r_N_in_E_out.1" foe="bg_r_W_in_N_out.1">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="45.10" position="-0.73,4.82" type="11" value="3.21" speed="12.27"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="44.70" end="68.50" ego="bg_r_S_in_N_out.1" foe="bg_r_E_in_W_out.1">
        <minTTC time="48.20" position="5.25,4.35" type="11" value="3.78" speed="7.91"/>
        <maxDRAC time="44.70" position="6.15,5.25" type="10" value="1.70" speed="9.15"/>
        <PET time="60.74" position="6.15,5.25" type="17" value="1.48" speed="14.87"/>
    </conflict>
    <conflict begin="44.70" end="64.30" ego="bg_r_E_in_W_out.1" foe="bg_r_S_in_N_out.1">
        <minTTC time="48.20" position="5.25,4.35" type="10" value="3.78" speed="3.25"/>
        <maxDRAC time="44.70" position="6.15,5.25" type="11" value="1.70" speed="11.32"/>
        <PET time="60.74" position="6.15,5.25" type="17" value="1.48" speed="5.98"/>
    </conflict>
    <conflict begin="78.40" end="92.00" ego="bg_r_E_in_S_out.2" foe="bg_r_N_in_E_out.2">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="79.10" position="2.19,0.81" type="10" value="3.12" speed="13.20"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="78.90" end="92.00" ego="bg_r_E_in_W_out.2" foe="bg_r_N_in_E_out.2">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="79.70" position="-1.11,6.24" type="10" value="3.40" speed="12.79"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="79.70" end="92.00" ego="bg_r_W_in_N_out.2" foe="bg_r_N_in_E_out.2">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="79.70" position="-0.73,4.82" type="10" value="3.01" speed="12.87"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="78.90" end="92.10" ego="bg_r_E_in_W_out.2" foe="bg_r_N_in_S_out.2">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="79.50" position="-5.25,6.15" type="10" value="3.61" speed="12.73"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="77.50" end="94.60" ego="bg_r_N_in_E_out.2" foe="av18">
        <minTTC time="84.10" position="5.25,-1.87" type="10" value="2.26" speed="3.25"/>
        <maxDRAC time="79.10" position="4.28,-0.45" type="11" value="2.91" speed="14.89"/>
        <PET time="87.03" position="5.25,-1.87" type="17" value="0.13" speed="11.09"/>
    </conflict>
    <conflict begin="78.40" end="94.70" ego="bg_r_E_in_S_out.2" foe="bg_r_S_in_N_out.2">
        <minTTC time="79.50" position="3.65,0.10" type="11" value="3.19" speed="13.25"/>
        <maxDRAC time="79.60" position="1.75,-3.60" type="10" value="3.42" speed="13.21"/>
        <PET time="92.59" position="3.65,0.10" type="17" value="3.83" speed="7.43"/>
    </conflict>
    <conflict begin="77.70" end="94.70" ego="bg_r_N_in_E_out.2" foe="bg_r_S_in_N_out.2">
        <minTTC time="79.00" position="1.75,-1.10" type="10" value="2.73" speed="15.33"/>
        <maxDRAC time="79.20" position="0.25,3.03" type="11" value="3.21" speed="14.48"/>
        <PET time="88.14" position="1.75,-1.10" type="17" value="1.89" speed="13.31"/>
    </conflict>
    <conflict begin="78.40" end="96.20" ego="bg_r_N_in_E_out.2" foe="bg_r_E_in_S_out.2">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="79.10" position="2.19,0.81" type="11" value="3.12" speed="14.89"/>
        <PET time="92.33" position="4.82,0.73" type="17" value="5.71" speed="15.43"/>
    </conflict>
    <conflict begin="78.90" end="96.20" ego="bg_r_N_in_E_out.2" foe="bg_r_E_in_W_out.2">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="79.70" position="-1.11,6.24" type="11" value="3.40" speed="12.25"/>
        <PET time="92.33" position="0.18,5.25" type="17" value="6.55" speed="15.52"/>
    </conflict>
    <conflict begin="79.70" end="94.40" ego="bg_r_N_in_E_out.2" foe="bg_r_W_in_N_out.2">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="79.70" position="-0.73,4.82" type="11" value="3.01" speed="12.25"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="78.90" end="96.50" ego="bg_r_N_in_S_out.2" foe="bg_r_E_in_W_out.2">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="79.50" position="-5.25,6.15" type="11" value="3.61" speed="12.63"/>
        <PET time="92.97" position="-4.35,5.25" type="17" value="7.27" speed="10.76"/>
    </conflict>
    <conflict begin="77.70" end="92.00" ego="bg_r_S_in_N_out.2" foe="bg_r_N_in_E_out.2">
        <minTTC time="79.00" position="1.75,-1.10" type="11" value="2.73" speed="14.80"/>
        <maxDRAC time="79.20" position="0.25,3.03" type="10" value="3.21" speed="14.70"/>
        <PET time="88.14" position="1.75,-1.10" type="17" value="1.89" speed="8.40"/>
    </conflict>
    <conflict begin="78.30" end="94.70" ego="bg_r_S_in_N_out.2" foe="bg_r_W_in_E_out.2">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="79.60" position="1.75,-2.65" type="11" value="3.29" speed="14.17"/>
        <PET time="90.41" position="0.85,-1.75" type="17" value="1.53" speed="12.61"/>
    </conflict>
    <conflict begin="78.40" end="94.70" ego="bg_r_S_in_N_out.2" foe="bg_r_E_in_S_out.2">
        <minTTC time="79.50" position="3.65,0.10" type="10" value="3.19" speed="14.53"/>
        <maxDRAC time="79.60" position="1.75,-3.60" type="11" value="3.42" speed="14.17"/>
        <PET time="92.59" position="3.65,0.10" type="17" value="3.83" speed="14.80"/>
    </conflict>
    <conflict begin="80.80" end="99.50" ego="bg_r_S_in_W_out.2" foe="bg_r_E_in_S_out.2">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="80.80" position="0.81,-2.19" type="10" value="2.64" speed="10.41"/>
        <PET time="95.58" position="0.73,-4.82" type="17" value="1.47" speed="7.06"/>
    </conflict>
    <conflict begin="78.30" end="94.70" ego="bg_r_W_in_E_out.2" foe="bg_r_S_in_N_out.2">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="79.60" position="1.75,-2.65" type="10" value="3.29" speed="13.41"/>
        <PET time="90.41" position="0.85,-1.75" type="17" value="1.53" speed="8.67"/>
    </conflict>
    <conflict begin="77.50" end="92.00" ego="av18" foe="bg_r_N_in_E_out.2">
        <minTTC time="84.10" position="5.25,-1.87" type="11" value="2.26" speed="6.16"/>
        <maxDRAC time="79.10" position="4.28,-0.45" type="10" value="2.91" speed="8.30"/>
        <PET time="87.03" position="5.25,-1.87" type="17" value="0.13" speed="7.58"/>
    </conflict>
    <conflict begin="80.80" end="102.90" ego="bg_r_E_in_S_out.2" foe="bg_r_S_in_W_out.2">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="80.80" position="0.81,-2.19" type="11" value="2.64" speed="12.72"/>
        <PET time="95.58" position="0.73,-4.82" type="17" value="1.47" speed="13.20"/>
    </conflict>
    <conflict begin="113.40" end="122.50" ego="bg_r_N_in_S_out.3" foe="av27">
        <minTTC time="114.30" position="-5.25,0.21" type="11" value="3.01" speed="15.53"/>
        <maxDRAC time="115.00" position="-5.25,0.21" type="11" value="3.20" speed="15.15"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="113.40" end="126.20" ego="bg_r_N_in_S_out.3" foe="av29">
        <minTTC time="114.50" position="-5.25,1.90" type="11" value="2.70" speed="15.53"/>
        <maxDRAC time="116.80" position="-5.25,1.90" type="11" value="1.54" speed="7.12"/>
        <PET time="122.50" position="-5.25,1.90" type="17" value="1.38" speed="7.76"/>
    </conflict>
    <conflict begin="113.40" end="129.10" ego="av27" foe="bg_r_N_in_S_out.3">
        <minTTC time="114.30" position="-5.25,0.21" type="10" value="3.01" speed="5.79"/>
        <maxDRAC time="115.00" position="-5.25,0.21" type="10" value="3.20" speed="4.35"/>
        <PET time="122.77" position="-5.25,0.21" type="17" value="6.50" speed="8.30"/>
    </conflict>
    <conflict begin="113.40" end="129.20" ego="av29" foe="bg_r_N_in_S_out.3">
        <minTTC time="114.50" position="-5.25,1.90" type="10" value="2.70" speed="7.21"/>
        <maxDRAC time="116.80" position="-5.25,1.90" type="10" value="1.54" speed="2.62"/>
        <PET time="122.50" position="-5.25,1.90" type="17" value="1.38" speed="8.30"/>
    </conflict>
    <conflict begin="113.40" end="132.90" ego="bg_r_N_in_S_out.3" foe="bg_r_W_in_E_out.3">
        <minTTC time="114.20" position="-6.15,-1.75" type="10" value="3.12" speed="15.59"/>
        <maxDRAC time="115.10" position="-5.25,-0.85" type="11" value="2.96" speed="14.70"/>
        <PET time="125.27" position="-6.15,-1.75" type="17" value="1.45" speed="13.89"/>
    </conflict>
    <conflict begin="115.70" end="132.10" ego="bg_r_N_in_S_out.3" foe="bg_r_E_in_W_out.3">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="115.70" position="-5.25,6.15" type="11" value="3.55" speed="12.07"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="115.50" end="135.70" ego="bg_r_E_in_W_out.3" foe="bg_r_N_in_E_out.3">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="117.00" position="-1.11,6.24" type="10" value="3.58" speed="9.83"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="113.40" end="129.20" ego="bg_r_W_in_E_out.3" foe="bg_r_N_in_S_out.3">
        <minTTC time="114.20" position="-6.15,-1.75" type="11" value="3.12" speed="12.84"/>
        <maxDRAC time="115.10" position="-5.25,-0.85" type="10" value="2.96" speed="10.76"/>
        <PET time="125.27" position="-6.15,-1.75" type="17" value="1.45" speed="6.62"/>
    </conflict>
    <conflict begin="114.80" end="135.70" ego="bg_r_E_in_S_out.3" foe="bg_r_N_in_E_out.3">
        <minTTC time="116.80" position="2.19,0.81" type="10" value="2.42" speed="12.40"/>
        <maxDRAC time="117.00" position="2.19,0.81" type="10" value="2.07" speed="12.36"/>
        <PET time="131.70" position="4.82,0.73" type="17" value="1.39" speed="7.14"/>
    </conflict>
    <conflict begin="114.80" end="138.80" ego="bg_r_N_in_E_out.3" foe="bg_r_E_in_S_out.3">
        <minTTC time="116.80" position="2.19,0.81" type="11" value="2.42" speed="12.88"/>
        <maxDRAC time="117.00" position="2.19,0.81" type="11" value="2.07" speed="12.59"/>
        <PET time="131.70" position="4.82,0.73" type="17" value="1.39" speed="12.94"/>
    </conflict>
    <conflict begin="115.50" end="140.20" ego="bg_r_N_in_E_out.3" foe="bg_r_E_in_W_out.3">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="117.00" position="-1.11,6.24" type="11" value="3.58" speed="12.59"/>
        <PET time="138.42" position="0.18,5.25" type="17" value="8.97" speed="12.98"/>
    </conflict>
    <conflict begin="115.50" end="141.80" ego="bg_r_E_in_W_out.3" foe="bg_r_S_in_N_out.3">
        <minTTC time="117.90" position="1.75,4.35" type="10" value="2.60" speed="8.76"/>
        <maxDRAC time="118.10" position="1.75,4.35" type="10" value="1.92" speed="8.58"/>
        <PET time="137.99" position="2.65,5.25" type="17" value="1.21" speed="7.29"/>
    </conflict>
    <conflict begin="115.70" end="129.20" ego="bg_r_E_in_W_out.3" foe="bg_r_N_in_S_out.3">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="115.70" position="-5.25,6.15" type="10" value="3.55" speed="10.87"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="115.50" end="145.00" ego="bg_r_S_in_N_out.3" foe="bg_r_E_in_W_out.3">
        <minTTC time="117.90" position="1.75,4.35" type="11" value="2.60" speed="10.98"/>
        <maxDRAC time="118.10" position="1.75,4.35" type="11" value="1.92" speed="10.08"/>
        <PET time="137.99" position="2.65,5.25" type="17" value="1.21" speed="12.54"/>
    </conflict>
    <conflict begin="134.40" end="150.00" ego="bg_r_S_in_W_out.3" foe="av37">
        <minTTC time="140.80" position="0.81,-2.19" type="10" value="2.26" speed="1.60"/>
        <maxDRAC time="140.90" position="0.81,-2.19" type="10" value="1.34" speed="1.72"/>
        <PET time="143.76" position="0.81,-2.19" type="17" value="0.33" speed="9.21"/>
    </conflict>
    <conflict begin="134.40" end="149.40" ego="av37" foe="bg_r_S_in_W_out.3">
        <minTTC time="140.80" position="0.81,-2.19" type="11" value="2.26" speed="7.01"/>
        <maxDRAC time="140.90" position="0.81,-2.19" type="11" value="1.34" speed="6.66"/>
        <PET time="143.76" position="0.81,-2.19" type="17" value="0.33" speed="8.24"/>
    </conflict>
    <conflict begin="149.60" end="170.60" ego="bg_r_N_in_E_out.4" foe="av41">
        <minTTC time="155.30" position="-0.81,2.19" type="10" value="2657.64" speed="0.00"/>
        <maxDRAC time="152.60" position="-0.73,4.85" type="11" value="1.34" speed="8.98"/>
        <PET time="164.40" position="-0.81,2.19" type="17" value="0.96" speed="10.48"/>
    </conflict>
    <conflict begin="150.20" end="173.70" ego="bg_r_N_in_E_out.4" foe="bg_r_E_in_S_out.4">
        <minTTC time="157.90" position="2.19,0.81" type="11" value="769.30" speed="0.01"/>
        <maxDRAC time="151.40" position="2.19,0.81" type="11" value="3.05" speed="14.32"/>
        <PET time="167.83" position="4.82,0.73" type="17" value="3.75" speed="15.15"/>
    </conflict>
    <conflict begin="150.80" end="172.60" ego="bg_r_N_in_E_out.4" foe="bg_r_S_in_N_out.4">
        <minTTC time="151.30" position="1.75,-1.10" type="10" value="4.27" speed="14.72"/>
        <maxDRAC time="151.40" position="0.25,3.03" type="11" value="3.27" speed="14.32"/>
        <PET time="165.60" position="1.75,-1.10" type="17" value="1.89" speed="13.51"/>
    </conflict>
    <conflict begin="151.20" end="173.70" ego="bg_r_N_in_E_out.4" foe="bg_r_E_in_W_out.4">
        <minTTC time="151.30" position="0.18,5.25" type="10" value="4.31" speed="14.72"/>
        <maxDRAC time="151.50" position="-1.11,6.24" type="11" value="3.60" speed="13.87"/>
        <PET time="169.19" position="0.18,5.25" type="17" value="5.97" speed="15.06"/>
    </conflict>
    <conflict begin="150.80" end="169.60" ego="av43" foe="bg_r_S_in_N_out.4">
        <minTTC time="153.10" position="0.85,-5.25" type="11" value="1.44" speed="7.68"/>
        <maxDRAC time="154.20" position="1.75,-6.18" type="10" value="3.01" speed="2.33"/>
        <PET time="164.41" position="1.75,-6.18" type="17" value="6.97" speed="8.30"/>
    </conflict>
    <conflict begin="149.60" end="169.40" ego="av41" foe="bg_r_N_in_E_out.4">
        <minTTC time="155.30" position="-0.81,2.19" type="11" value="2657.64" speed="0.01"/>
        <maxDRAC time="152.60" position="-0.73,4.85" type="10" value="1.34" speed="3.15"/>
        <PET time="164.40" position="-0.81,2.19" type="17" value="0.96" speed="7.68"/>
    </conflict>
    <conflict begin="163.80" end="175.70" ego="av47" foe="bg_r_E_in_W_out.4">
        <minTTC time="168.20" position="-1.11,6.24" type="11" value="2.70" speed="8.28"/>
        <maxDRAC time="167.90" position="-1.11,6.24" type="11" value="0.91" speed="8.23"/>
        <PET time="171.27" position="-1.11,6.24" type="17" value="1.12" speed="6.53"/>
    </conflict>
    <conflict begin="150.80" end="167.40" ego="av42" foe="bg_r_S_in_N_out.4">
        <minTTC time="153.40" position="3.65,0.10" type="11" value="2.68" speed="4.69"/>
        <maxDRAC time="153.50" position="1.75,-3.62" type="10" value="3.10" speed="4.68"/>
        <PET time="165.08" position="1.75,-3.62" type="17" value="3.56" speed="8.30"/>
    </conflict>
    <conflict begin="150.20" end="169.40" ego="bg_r_E_in_S_out.4" foe="bg_r_N_in_E_out.4">
        <minTTC time="157.90" position="2.19,0.81" type="10" value="769.30" speed="0.84"/>
        <maxDRAC time="151.40" position="2.19,0.81" type="10" value="3.05" speed="9.74"/>
        <PET time="167.83" position="4.82,0.73" type="17" value="3.75" speed="6.84"/>
    </conflict>
    <conflict begin="150.80" end="172.60" ego="bg_r_E_in_S_out.4" foe="bg_r_S_in_N_out.4">
        <minTTC time="164.70" position="3.65,0.10" type="11" value="22.40" speed="0.33"/>
        <maxDRAC time="153.50" position="1.75,-3.60" type="10" value="3.11" speed="6.38"/>
        <PET time="168.10" position="3.65,0.10" type="17" value="1.77" speed="7.17"/>
    </conflict>
    <conflict begin="150.80" end="167.40" ego="bg_r_S_in_N_out.4" foe="av42">
        <minTTC time="153.40" position="3.65,0.10" type="10" value="2.68" speed="12.40"/>
        <maxDRAC time="153.50" position="1.75,-3.62" type="11" value="3.10" speed="12.04"/>
        <PET time="165.08" position="1.75,-3.62" type="17" value="3.56" speed="6.21"/>
    </conflict>
    <conflict begin="150.80" end="163.00" ego="bg_r_S_in_N_out.4" foe="av43">
        <minTTC time="153.10" position="0.85,-5.25" type="10" value="1.44" speed="12.46"/>
        <maxDRAC time="154.20" position="1.75,-6.18" type="11" value="3.01" speed="9.02"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="150.80" end="172.60" ego="bg_r_S_in_N_out.4" foe="bg_r_E_in_S_out.4">
        <minTTC time="164.70" position="3.65,0.10" type="10" value="22.40" speed="3.41"/>
        <maxDRAC time="153.50" position="1.75,-3.60" type="11" value="3.11" speed="12.04"/>
        <PET time="168.10" position="3.65,0.10" type="17" value="1.77" speed="7.64"/>
    </conflict>
    <conflict begin="150.80" end="169.40" ego="bg_r_S_in_N_out.4" foe="bg_r_N_in_E_out.4">
        <minTTC time="151.30" position="1.75,-1.10" type="11" value="4.27" speed="12.43"/>
        <maxDRAC time="151.40" position="0.25,3.03" type="10" value="3.27" speed="12.41"/>
        <PET time="165.60" position="1.75,-1.10" type="17" value="1.89" speed="6.62"/>
    </conflict>
    <conflict begin="151.20" end="169.40" ego="bg_r_E_in_W_out.4" foe="bg_r_N_in_E_out.4">
        <minTTC time="151.30" position="0.18,5.25" type="11" value="4.31" speed="13.79"/>
        <maxDRAC time="151.50" position="-1.11,6.24" type="10" value="3.60" speed="13.84"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="151.20" end="172.60" ego="bg_r_E_in_W_out.4" foe="bg_r_S_in_N_out.4">
        <minTTC time="151.20" position="2.65,5.25" type="11" value="4.25" speed="13.73"/>
        <maxDRAC time="152.10" position="2.65,5.25" type="11" value="1.42" speed="12.99"/>
        <PET time="168.77" position="2.65,5.25" type="17" value="1.25" speed="7.48"/>
    </conflict>
    <conflict begin="163.80" end="175.70" ego="bg_r_E_in_W_out.4" foe="av47">
        <minTTC time="168.20" position="-1.11,6.24" type="10" value="2.70" speed="4.10"/>
        <maxDRAC time="167.90" position="-1.11,6.24" type="10" value="0.91" speed="3.41"/>
        <PET time="171.27" position="-1.11,6.24" type="17" value="1.12" speed="12.34"/>
    </conflict>
    <conflict begin="153.50" end="180.20" ego="bg_r_W_in_N_out.4" foe="bg_r_S_in_W_out.4">
        <minTTC time="164.30" position="-2.19,-0.81" type="10" value="6.81" speed="3.61"/>
        <maxDRAC time="155.10" position="-2.19,-0.81" type="10" value="0.81" speed="5.60"/>
        <PET time="176.29" position="-4.82,-0.73" type="17" value="1.48" speed="6.88"/>
    </conflict>
    <conflict begin="151.20" end="175.70" ego="bg_r_S_in_N_out.4" foe="bg_r_E_in_W_out.4">
        <minTTC time="151.20" position="2.65,5.25" type="10" value="4.25" speed="12.47"/>
        <maxDRAC time="152.10" position="2.65,5.25" type="10" value="1.42" speed="12.37"/>
        <PET time="168.77" position="2.65,5.25" type="17" value="1.25" speed="7.78"/>
    </conflict>
    <conflict begin="157.00" end="184.00" ego="bg_r_W_in_N_out.4" foe="av44">
        <minTTC time="176.10" position="-2.19,-0.81" type="10" value="1.71" speed="4.21"/>
        <maxDRAC time="175.30" position="-2.19,-0.81" type="10" value="0.89" speed="2.85"/>
        <PET time="177.69" position="-2.19,-0.81" type="17" value="0.22" speed="9.16"/>
    </conflict>
    <conflict begin="153.50" end="183.50" ego="bg_r_S_in_W_out.4" foe="bg_r_W_in_N_out.4">
        <minTTC time="164.30" position="-2.19,-0.81" type="11" value="6.81" speed="2.42"/>
        <maxDRAC time="155.10" position="-2.19,-0.81" type="11" value="0.81" speed="7.29"/>
        <PET time="176.29" position="-4.82,-0.73" type="17" value="1.48" speed="13.57"/>
    </conflict>
    <conflict begin="157.00" end="183.50" ego="av44" foe="bg_r_W_in_N_out.4">
        <minTTC time="176.10" position="-2.19,-0.81" type="11" value="1.71" speed="4.68"/>
        <maxDRAC time="175.30" position="-2.19,-0.81" type="11" value="0.89" speed="4.82"/>
        <PET time="177.69" position="-2.19,-0.81" type="17" value="0.22" speed="7.86"/>
    </conflict>
    <conflict begin="186.70" end="201.90" ego="bg_r_E_in_W_out.5" foe="bg_r_S_in_N_out.5">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="186.70" position="1.75,0.85" type="10" value="3.01" speed="14.76"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="185.10" end="201.90" ego="av51" foe="bg_r_S_in_N_out.5">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="186.30" position="1.75,-6.17" type="10" value="3.72" speed="8.30"/>
        <PET time="193.09" position="1.75,-6.17" type="17" value="1.51" speed="8.30"/>
    </conflict>
    <conflict begin="186.60" end="204.50" ego="bg_r_S_in_W_out.5" foe="bg_r_E_in_S_out.5">
        <minTTC time="192.00" position="0.81,-2.19" type="10" value="321.92" speed="2.27"/>
        <maxDRAC time="187.00" position="0.81,-2.19" type="10" value="3.11" speed="14.06"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="185.40" end="201.90" ego="bg_r_E_in_S_out.5" foe="bg_r_S_in_N_out.5">
        <minTTC time="186.20" position="1.75,-3.60" type="10" value="2.26" speed="15.62"/>
        <maxDRAC time="186.30" position="1.75,-3.60" type="10" value="3.47" speed="15.52"/>
        <PET time="197.59" position="3.65,0.10" type="17" value="2.00" speed="7.14"/>
    </conflict>
    <conflict begin="186.60" end="204.50" ego="bg_r_E_in_S_out.5" foe="bg_r_N_in_E_out.5">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="187.00" position="4.82,0.73" type="11" value="3.58" speed="15.12"/>
        <PET time="200.27" position="2.19,0.81" type="17" value="1.77" speed="12.18"/>
    </conflict>
    <conflict begin="186.60" end="207.50" ego="bg_r_E_in_S_out.5" foe="bg_r_W_in_E_out.5">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="187.00" position="-0.46,-4.31" type="11" value="2.86" speed="15.12"/>
        <PET time="200.75" position="-1.87,-5.25" type="17" value="1.30" speed="13.35"/>
    </conflict>
    <conflict begin="185.10" end="197.10" ego="bg_r_S_in_N_out.5" foe="av51">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="186.30" position="1.75,-6.17" type="11" value="3.72" speed="16.10"/>
        <PET time="193.09" position="1.75,-6.17" type="17" value="1.51" speed="4.21"/>
    </conflict>
    <conflict begin="185.40" end="201.90" ego="bg_r_S_in_N_out.5" foe="bg_r_E_in_S_out.5">
        <minTTC time="186.20" position="1.75,-3.60" type="11" value="2.26" speed="16.50"/>
        <maxDRAC time="186.30" position="1.75,-3.60" type="11" value="3.47" speed="16.10"/>
        <PET time="197.59" position="3.65,0.10" type="17" value="2.00" speed="7.92"/>
    </conflict>
    <conflict begin="186.60" end="208.80" ego="bg_r_E_in_S_out.5" foe="bg_r_S_in_W_out.5">
        <minTTC time="192.00" position="0.81,-2.19" type="11" value="321.92" speed="0.04"/>
        <maxDRAC time="187.00" position="0.81,-2.19" type="11" value="3.11" speed="15.12"/>
        <PET time="203.77" position="0.73,-4.82" type="17" value="4.61" speed="15.57"/>
    </conflict>
    <conflict begin="186.60" end="199.70" ego="bg_r_N_in_E_out.5" foe="av52">
        <minTTC time="193.70" position="-0.73,4.85" type="13" value="1494.33" speed="0.00"/>
        <maxDRAC time="189.10" position="-0.73,4.85" type="11" value="3.07" speed="12.47"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="186.60" end="204.50" ego="bg_r_N_in_E_out.5" foe="bg_r_E_in_S_out.5">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="187.00" position="4.82,0.73" type="10" value="3.58" speed="12.83"/>
        <PET time="200.27" position="2.19,0.81" type="17" value="1.77" speed="8.07"/>
    </conflict>
    <conflict begin="186.60" end="201.90" ego="bg_r_N_in_E_out.5" foe="bg_r_S_in_N_out.5">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="186.60" position="1.75,-1.10" type="10" value="3.22" speed="12.85"/>
        <PET time="199.78" position="0.25,3.03" type="17" value="3.74" speed="7.65"/>
    </conflict>
    <conflict begin="186.60" end="204.50" ego="bg_r_W_in_E_out.5" foe="bg_r_E_in_S_out.5">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="187.00" position="-0.46,-4.31" type="10" value="2.86" speed="10.40"/>
        <PET time="200.75" position="-1.87,-5.25" type="17" value="1.30" speed="7.97"/>
    </conflict>
    <conflict begin="188.70" end="210.90" ego="bg_r_W_in_N_out.5" foe="bg_r_S_in_W_out.5">
        <minTTC time="193.70" position="-2.19,-0.81" type="10" value="3.49" speed="8.20"/>
        <maxDRAC time="193.80" position="-4.82,-0.73" type="11" value="2.11" speed="7.77"/>
        <PET time="206.99" position="-4.82,-0.73" type="17" value="1.43" speed="7.26"/>
    </conflict>
    <conflict begin="186.60" end="206.30" ego="av52" foe="bg_r_N_in_E_out.5">
        <minTTC time="193.70" position="-0.73,4.85" type="12" value="1494.33" speed="7.39"/>
        <maxDRAC time="189.10" position="-0.73,4.85" type="10" value="3.07" speed="8.30"/>
        <PET time="199.38" position="-0.73,4.85" type="17" value="5.06" speed="8.30"/>
    </conflict>
    <conflict begin="186.60" end="206.60" ego="bg_r_S_in_N_out.5" foe="bg_r_N_in_E_out.5">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="186.60" position="1.75,-1.10" type="11" value="3.22" speed="14.79"/>
        <PET time="199.78" position="0.25,3.03" type="17" value="3.74" speed="8.11"/>
    </conflict>
    <conflict begin="186.70" end="207.60" ego="bg_r_S_in_N_out.5" foe="bg_r_E_in_W_out.5">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="186.70" position="1.75,0.85" type="11" value="3.01" speed="14.35"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="188.70" end="214.10" ego="bg_r_S_in_W_out.5" foe="bg_r_W_in_N_out.5">
        <minTTC time="193.70" position="-2.19,-0.81" type="11" value="3.49" speed="4.20"/>
        <maxDRAC time="193.80" position="-4.82,-0.73" type="10" value="2.11" speed="4.35"/>
        <PET time="206.99" position="-4.82,-0.73" type="17" value="1.43" speed="13.98"/>
    </conflict>
    <conflict begin="188.20" end="217.10" ego="bg_r_N_in_S_out.5" foe="bg_r_E_in_W_out.5">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="188.30" position="-0.85,1.75" type="10" value="1.23" speed="11.95"/>
        <PET time="213.05" position="-1.75,6.15" type="17" value="1.42" speed="6.73"/>
    </conflict>
    <conflict begin="188.70" end="217.10" ego="bg_r_W_in_N_out.5" foe="bg_r_E_in_W_out.5">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="188.70" position="1.10,1.75" type="10" value="1.21" speed="8.60"/>
        <PET time="210.31" position="1.87,5.25" type="17" value="1.27" speed="12.82"/>
    </conflict>
    <conflict begin="202.20" end="217.10" ego="av55" foe="bg_r_E_in_W_out.5">
        <minTTC time="208.90" position="5.25,4.35" type="11" value="2.92" speed="4.48"/>
        <maxDRAC time="207.90" position="5.25,4.35" type="11" value="1.11" speed="7.36"/>
        <PET time="210.89" position="5.25,4.35" type="17" value="0.17" speed="8.30"/>
    </conflict>
    <conflict begin="188.20" end="220.70" ego="bg_r_E_in_W_out.5" foe="bg_r_N_in_S_out.5">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="188.30" position="-0.85,1.75" type="11" value="1.23" speed="10.50"/>
        <PET time="213.05" position="-1.75,6.15" type="17" value="1.42" speed="13.38"/>
    </conflict>
    <conflict begin="188.70" end="214.10" ego="bg_r_E_in_W_out.5" foe="bg_r_W_in_N_out.5">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="188.70" position="1.10,1.75" type="11" value="1.21" speed="9.20"/>
        <PET time="210.31" position="1.87,5.25" type="17" value="1.27" speed="7.85"/>
    </conflict>
    <conflict begin="202.20" end="216.70" ego="bg_r_E_in_W_out.5" foe="av55">
        <minTTC time="208.90" position="5.25,4.35" type="10" value="2.92" speed="2.92"/>
        <maxDRAC time="207.90" position="5.25,4.35" type="10" value="1.11" speed="1.09"/>
        <PET time="210.89" position="5.25,4.35" type="17" value="0.17" speed="8.54"/>
    </conflict>
    <conflict begin="208.60" end="220.70" ego="av56" foe="bg_r_N_in_S_out.5">
        <minTTC time="213.30" position="-0.25,-3.03" type="11" value="2.30" speed="8.30"/>
        <maxDRAC time="212.80" position="-0.25,-3.03" type="11" value="0.98" speed="8.30"/>
        <PET time="215.61" position="-0.25,-3.03" type="17" value="0.61" speed="7.49"/>
    </conflict>
    <conflict begin="209.80" end="222.10" ego="av57" foe="av56">
        <minTTC time="213.70" position="-4.85,-0.73" type="11" value="2.86" speed="8.28"/>
        <maxDRAC time="214.90" position="-2.17,-0.83" type="10" value="3.21" speed="3.99"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="208.60" end="222.10" ego="bg_r_N_in_S_out.5" foe="av56">
        <minTTC time="213.30" position="-0.25,-3.03" type="10" value="2.30" speed="4.58"/>
        <maxDRAC time="212.80" position="-0.25,-3.03" type="10" value="0.98" speed="3.64"/>
        <PET time="215.61" position="-0.25,-3.03" type="17" value="0.61" speed="10.63"/>
    </conflict>
    <conflict begin="209.80" end="228.20" ego="av56" foe="av57">
        <minTTC time="213.70" position="-4.85,-0.73" type="10" value="2.86" speed="8.30"/>
        <maxDRAC time="214.90" position="-2.17,-0.83" type="11" value="3.21" speed="7.49"/>
        <PET time="221.19" position="-4.85,-0.73" type="17" value="4.46" speed="8.30"/>
    </conflict>
    <conflict begin="215.40" end="228.20" ego="av59" foe="av57">
        <minTTC time="221.30" position="-5.25,0.21" type="13" value="1.40" speed="8.28"/>
        <maxDRAC time="221.30" position="-5.25,0.21" type="13" value="2.96" speed="8.28"/>
        <PET time="223.54" position="-5.25,0.21" type="17" value="1.60" speed="8.27"/>
    </conflict>
    <conflict begin="215.40" end="230.00" ego="av57" foe="av59">
        <minTTC time="221.30" position="-5.25,0.21" type="12" value="1.40" speed="5.03"/>
        <maxDRAC time="221.30" position="-5.25,0.21" type="12" value="2.96" speed="5.03"/>
        <PET time="223.54" position="-5.25,0.21" type="17" value="1.60" speed="2.58"/>
    </conflict>
    <conflict begin="222.00" end="238.80" ego="av60" foe="bg_r_W_in_E_out.6">
        <minTTC time="223.90" position="-3.62,-1.75" type="10" value="2.05" speed="7.75"/>
        <maxDRAC time="223.90" position="-3.62,-1.75" type="10" value="3.44" speed="7.75"/>
        <PET time="231.73" position="-3.62,-1.75" type="17" value="5.35" speed="8.30"/>
    </conflict>
    <conflict begin="223.30" end="236.20" ego="bg_r_W_in_N_out.6" foe="bg_r_N_in_E_out.6">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="223.70" position="-0.73,4.82" type="10" value="3.43" speed="13.59"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="222.00" end="238.80" ego="bg_r_N_in_S_out.6" foe="bg_r_W_in_E_out.6">
        <minTTC time="222.90" position="-5.25,-0.85" type="11" value="3.27" speed="14.35"/>
        <maxDRAC time="224.10" position="-6.15,-1.75" type="10" value="3.68" speed="12.63"/>
        <PET time="233.94" position="-5.25,-0.85" type="17" value="1.53" speed="8.79"/>
    </conflict>
    <conflict begin="221.90" end="240.50" ego="bg_r_N_in_E_out.6" foe="bg_r_S_in_N_out.6">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="223.70" position="0.25,3.03" type="11" value="3.27" speed="13.78"/>
        <PET time="234.82" position="1.75,-1.10" type="17" value="4.29" speed="14.76"/>
    </conflict>
    <conflict begin="223.30" end="240.50" ego="bg_r_N_in_E_out.6" foe="bg_r_W_in_N_out.6">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="223.70" position="-0.73,4.82" type="11" value="3.43" speed="13.78"/>
        <PET time="238.39" position="-0.81,2.19" type="17" value="8.12" speed="14.68"/>
    </conflict>
    <conflict begin="228.20" end="242.20" ego="av63" foe="bg_r_S_in_W_out.6">
        <minTTC time="239.70" position="-0.18,-5.25" type="11" value="1.89" speed="5.38"/>
        <maxDRAC time="239.40" position="-0.18,-5.25" type="11" value="0.82" speed="5.43"/>
        <PET time="241.41" position="-0.18,-5.25" type="17" value="0.27" speed="8.29"/>
    </conflict>
    <conflict begin="222.00" end="232.30" ego="bg_r_W_in_E_out.6" foe="av60">
        <minTTC time="223.90" position="-3.62,-1.75" type="11" value="2.05" speed="14.15"/>
        <maxDRAC time="223.90" position="-3.62,-1.75" type="11" value="3.44" speed="14.15"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="222.00" end="238.80" ego="bg_r_W_in_E_out.6" foe="bg_r_N_in_S_out.6">
        <minTTC time="222.90" position="-5.25,-0.85" type="10" value="3.27" speed="14.16"/>
        <maxDRAC time="224.10" position="-6.15,-1.75" type="11" value="3.68" speed="13.25"/>
        <PET time="233.94" position="-5.25,-0.85" type="17" value="1.53" speed="11.64"/>
    </conflict>
    <conflict begin="222.00" end="241.40" ego="bg_r_W_in_E_out.6" foe="bg_r_S_in_N_out.6">
        <minTTC time="222.60" position="1.75,-2.65" type="10" value="4.12" speed="14.17"/>
        <maxDRAC time="224.80" position="0.85,-1.75" type="11" value="2.10" speed="10.10"/>
        <PET time="234.56" position="1.75,-2.65" type="17" value="1.23" speed="13.07"/>
    </conflict>
    <conflict begin="222.60" end="243.00" ego="bg_r_W_in_E_out.6" foe="bg_r_E_in_S_out.6">
        <minTTC time="223.50" position="3.03,-0.25" type="10" value="3.65" speed="14.15"/>
        <maxDRAC time="224.00" position="-1.10,-1.75" type="11" value="3.02" speed="13.70"/>
        <PET time="237.27" position="3.03,-0.25" type="17" value="4.17" speed="14.27"/>
    </conflict>
    <conflict begin="224.40" end="244.00" ego="bg_r_S_in_W_out.6" foe="bg_r_E_in_S_out.6">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="225.20" position="0.81,-2.19" type="10" value="2.72" speed="10.80"/>
        <PET time="240.18" position="0.73,-4.82" type="17" value="1.50" speed="7.02"/>
    </conflict>
    <conflict begin="221.90" end="236.20" ego="bg_r_S_in_N_out.6" foe="bg_r_N_in_E_out.6">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="223.70" position="0.25,3.03" type="10" value="3.27" speed="10.84"/>
        <PET time="234.82" position="1.75,-1.10" type="17" value="4.29" speed="8.09"/>
    </conflict>
    <conflict begin="222.00" end="238.80" ego="bg_r_S_in_N_out.6" foe="bg_r_W_in_E_out.6">
        <minTTC time="222.60" position="1.75,-2.65" type="11" value="4.12" speed="11.86"/>
        <maxDRAC time="224.80" position="0.85,-1.75" type="10" value="2.10" speed="9.03"/>
        <PET time="234.56" position="1.75,-2.65" type="17" value="1.23" speed="7.68"/>
    </conflict>
    <conflict begin="227.80" end="244.90" ego="bg_r_S_in_N_out.6" foe="av62">
        <minTTC time="233.20" position="2.65,5.25" type="10" value="6.38" speed="2.91"/>
        <maxDRAC time="232.50" position="2.65,5.25" type="10" value="0.28" speed="1.39"/>
        <PET time="236.70" position="2.65,5.25" type="17" value="0.31" speed="11.67"/>
    </conflict>
    <conflict begin="222.60" end="238.80" ego="bg_r_E_in_S_out.6" foe="bg_r_W_in_E_out.6">
        <minTTC time="223.50" position="3.03,-0.25" type="11" value="3.65" speed="12.74"/>
        <maxDRAC time="224.00" position="-1.10,-1.75" type="10" value="3.02" speed="12.75"/>
        <PET time="237.27" position="3.03,-0.25" type="17" value="4.17" speed="7.64"/>
    </conflict>
    <conflict begin="224.40" end="247.40" ego="bg_r_E_in_S_out.6" foe="bg_r_S_in_W_out.6">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="225.20" position="0.81,-2.19" type="11" value="2.72" speed="12.38"/>
        <PET time="240.18" position="0.73,-4.82" type="17" value="1.50" speed="12.73"/>
    </conflict>
    <conflict begin="227.80" end="244.90" ego="bg_r_W_in_N_out.6" foe="av62">
        <minTTC time="232.00" position="1.87,5.25" type="10" value="6.78" speed="4.47"/>
        <maxDRAC time="231.00" position="1.87,5.25" type="10" value="0.90" speed="2.74"/>
        <PET time="238.91" position="0.45,4.28" type="17" value="1.32" speed="7.35"/>
    </conflict>
    <conflict begin="236.20" end="249.60" ego="av65" foe="bg_r_E_in_W_out.6">
        <minTTC time="236.60" position="-0.10,3.65" type="11" value="6.51" speed="8.30"/>
        <maxDRAC time="240.70" position="-1.11,6.24" type="11" value="1.07" speed="7.36"/>
        <PET time="244.15" position="-1.11,6.24" type="17" value="0.12" speed="8.27"/>
    </conflict>
    <conflict begin="227.80" end="250.40" ego="bg_r_N_in_W_out.6" foe="av62">
        <minTTC time="237.40" position="-6.51,6.93" type="3" value="1.13" speed="5.44"/>
        <maxDRAC time="236.80" position="-11.00,5.25" type="6" value="2.60" speed="4.95"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="228.20" end="242.20" ego="bg_r_S_in_W_out.6" foe="av63">
        <minTTC time="239.70" position="-0.18,-5.25" type="10" value="1.89" speed="3.58"/>
        <maxDRAC time="239.40" position="-0.18,-5.25" type="10" value="0.82" speed="3.06"/>
        <PET time="241.41" position="-0.18,-5.25" type="17" value="0.27" speed="7.47"/>
    </conflict>
    <conflict begin="236.20" end="249.60" ego="bg_r_E_in_W_out.6" foe="av65">
        <minTTC time="236.60" position="-0.10,3.65" type="10" value="6.51" speed="2.85"/>
        <maxDRAC time="240.70" position="-1.11,6.24" type="10" value="1.07" speed="1.58"/>
        <PET time="244.15" position="-1.11,6.24" type="17" value="0.12" speed="10.05"/>
    </conflict>
    <conflict begin="227.80" end="250.40" ego="av62" foe="bg_r_N_in_W_out.6">
        <minTTC time="237.40" position="-6.51,6.93" type="2" value="1.13" speed="8.11"/>
        <maxDRAC time="236.80" position="-11.00,5.25" type="7" value="2.60" speed="8.17"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="227.80" end="241.40" ego="av62" foe="bg_r_S_in_N_out.6">
        <minTTC time="233.20" position="2.65,5.25" type="11" value="6.38" speed="3.45"/>
        <maxDRAC time="232.50" position="2.65,5.25" type="11" value="0.28" speed="3.71"/>
        <PET time="236.70" position="2.65,5.25" type="17" value="0.31" speed="7.73"/>
    </conflict>
    <conflict begin="227.80" end="245.10" ego="av62" foe="bg_r_W_in_N_out.6">
        <minTTC time="232.00" position="1.87,5.25" type="11" value="6.78" speed="4.01"/>
        <maxDRAC time="231.00" position="1.87,5.25" type="11" value="0.90" speed="7.70"/>
        <PET time="238.91" position="0.45,4.28" type="17" value="1.32" speed="4.05"/>
    </conflict>
    <conflict begin="258.60" end="274.70" ego="bg_r_N_in_E_out.7" foe="av77">
        <minTTC time="264.40" position="4.82,0.73" type="10" value="2.49" speed="4.17"/>
        <maxDRAC time="259.60" position="2.17,0.83" type="11" value="2.45" speed="12.21"/>
        <PET time="267.79" position="4.82,0.73" type="17" value="1.23" speed="12.49"/>
    </conflict>
    <conflict begin="258.60" end="274.70" ego="bg_r_W_in_E_out.7" foe="av77">
        <minTTC time="264.40" position="-0.46,-4.31" type="10" value="3.60" speed="2.18"/>
        <maxDRAC time="260.70" position="-1.90,-5.25" type="11" value="1.51" speed="12.48"/>
        <PET time="268.81" position="-0.46,-4.31" type="17" value="1.37" speed="7.70"/>
    </conflict>
    <conflict begin="262.20" end="281.70" ego="bg_r_W_in_S_out.7" foe="av79">
        <minTTC time="270.50" position="-5.25,-11.00" type="6" value="1.35" speed="5.42"/>
        <maxDRAC time="270.30" position="-5.25,-11.00" type="6" value="2.75" speed="5.14"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="262.20" end="281.70" ego="av79" foe="bg_r_W_in_S_out.7">
        <minTTC time="270.50" position="-5.25,-11.00" type="7" value="1.35" speed="8.30"/>
        <maxDRAC time="270.30" position="-5.25,-11.00" type="7" value="2.75" speed="8.19"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="262.20" end="280.90" ego="bg_r_E_in_W_out.7" foe="av80">
        <minTTC time="265.70" position="1.90,5.25" type="11" value="5.57" speed="3.32"/>
        <maxDRAC time="262.20" position="1.90,5.25" type="11" value="1.47" speed="10.85"/>
        <PET time="275.02" position="0.46,4.31" type="17" value="0.85" speed="10.98"/>
    </conflict>
    <conflict begin="258.60" end="271.90" ego="av77" foe="bg_r_N_in_E_out.7">
        <minTTC time="264.40" position="4.82,0.73" type="11" value="2.49" speed="6.77"/>
        <maxDRAC time="259.60" position="2.17,0.83" type="10" value="2.45" speed="8.30"/>
        <PET time="267.79" position="4.82,0.73" type="17" value="1.23" speed="8.30"/>
    </conflict>
    <conflict begin="258.60" end="273.30" ego="av77" foe="bg_r_W_in_E_out.7">
        <minTTC time="264.40" position="-0.46,-4.31" type="11" value="3.60" speed="6.77"/>
        <maxDRAC time="260.70" position="-1.90,-5.25" type="10" value="1.51" speed="3.92"/>
        <PET time="268.81" position="-0.46,-4.31" type="17" value="1.37" speed="7.79"/>
    </conflict>
    <conflict begin="262.20" end="279.90" ego="av80" foe="bg_r_E_in_W_out.7">
        <minTTC time="265.70" position="1.90,5.25" type="10" value="5.57" speed="7.14"/>
        <maxDRAC time="262.20" position="1.90,5.25" type="10" value="1.47" speed="8.30"/>
        <PET time="275.02" position="0.46,4.31" type="17" value="0.85" speed="7.73"/>
    </conflict>
    <conflict begin="293.50" end="307.70" ego="bg_r_W_in_E_out.8" foe="bg_r_N_in_S_out.8">
        <minTTC time="294.30" position="-6.15,-5.25" type="11" value="2.65" speed="15.46"/>
        <maxDRAC time="295.00" position="-5.25,-4.35" type="10" value="2.60" speed="15.19"/>
        <PET time="304.06" position="-6.15,-5.25" type="17" value="1.44" speed="6.74"/>
    </conflict>
    <conflict begin="293.50" end="311.70" ego="bg_r_N_in_S_out.8" foe="bg_r_W_in_E_out.8">
        <minTTC time="294.30" position="-6.15,-5.25" type="10" value="2.65" speed="16.53"/>
        <maxDRAC time="295.00" position="-5.25,-4.35" type="11" value="2.60" speed="13.52"/>
        <PET time="304.06" position="-6.15,-5.25" type="17" value="1.44" speed="14.72"/>
    </conflict>
    <conflict begin="294.30" end="315.30" ego="bg_r_N_in_E_out.8" foe="bg_r_S_in_N_out.8">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="295.30" position="1.75,-1.10" type="10" value="3.07" speed="13.51"/>
        <PET time="313.64" position="0.25,3.03" type="17" value="4.04" speed="7.52"/>
    </conflict>
    <conflict begin="293.60" end="315.30" ego="bg_r_W_in_E_out.8" foe="bg_r_S_in_N_out.8">
        <minTTC time="294.90" position="0.85,-5.25" type="11" value="2.49" speed="15.52"/>
        <maxDRAC time="295.30" position="0.85,-5.25" type="11" value="2.94" speed="13.89"/>
        <PET time="307.67" position="1.75,-6.15" type="17" value="1.43" speed="13.49"/>
    </conflict>
    <conflict begin="299.00" end="315.30" ego="av85" foe="bg_r_S_in_N_out.8">
        <minTTC time="308.60" position="2.65,5.25" type="11" value="2.10" speed="5.64"/>
        <maxDRAC time="305.50" position="2.65,5.25" type="11" value="0.04" speed="1.40"/>
        <PET time="310.30" position="2.65,5.25" type="17" value="0.07" speed="8.15"/>
    </conflict>
    <conflict begin="294.30" end="317.90" ego="bg_r_N_in_E_out.8" foe="bg_r_E_in_S_out.8">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="295.50" position="4.82,0.73" type="10" value="3.60" speed="13.47"/>
        <PET time="314.14" position="2.19,0.81" type="17" value="2.29" speed="8.29"/>
    </conflict>
    <conflict begin="295.30" end="317.90" ego="bg_r_S_in_W_out.8" foe="bg_r_E_in_S_out.8">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="295.50" position="0.81,-2.19" type="10" value="3.06" speed="12.50"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="301.80" end="317.90" ego="av87" foe="bg_r_E_in_S_out.8">
        <minTTC time="310.70" position="-1.87,-5.25" type="11" value="2.37" speed="3.97"/>
        <maxDRAC time="310.30" position="-1.87,-5.25" type="11" value="0.74" speed="4.18"/>
        <PET time="312.87" position="-1.87,-5.25" type="17" value="0.07" speed="6.61"/>
    </conflict>
    <conflict begin="293.60" end="311.70" ego="bg_r_S_in_N_out.8" foe="bg_r_W_in_E_out.8">
        <minTTC time="294.90" position="0.85,-5.25" type="10" value="2.49" speed="15.03"/>
        <maxDRAC time="295.30" position="0.85,-5.25" type="10" value="2.94" speed="14.73"/>
        <PET time="307.67" position="1.75,-6.15" type="17" value="1.43" speed="6.73"/>
    </conflict>
    <conflict begin="294.30" end="319.50" ego="bg_r_S_in_N_out.8" foe="bg_r_N_in_E_out.8">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="295.30" position="1.75,-1.10" type="11" value="3.07" speed="14.73"/>
        <PET time="313.64" position="0.25,3.03" type="17" value="4.04" speed="15.08"/>
    </conflict>
    <conflict begin="299.00" end="317.00" ego="bg_r_S_in_N_out.8" foe="av85">
        <minTTC time="308.60" position="2.65,5.25" type="10" value="2.10" speed="5.93"/>
        <maxDRAC time="305.50" position="2.65,5.25" type="10" value="0.04" speed="0.47"/>
        <PET time="310.30" position="2.65,5.25" type="17" value="0.07" speed="10.98"/>
    </conflict>
    <conflict begin="295.60" end="320.40" ego="bg_r_W_in_N_out.8" foe="bg_r_N_in_E_out.8">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="296.70" position="-0.73,4.82" type="10" value="3.14" speed="11.18"/>
        <PET time="316.17" position="-0.81,2.19" type="17" value="1.77" speed="7.62"/>
    </conflict>
    <conflict begin="294.30" end="317.90" ego="bg_r_E_in_S_out.8" foe="bg_r_N_in_E_out.8">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="295.50" position="4.82,0.73" type="11" value="3.60" speed="14.37"/>
        <PET time="314.14" position="2.19,0.81" type="17" value="2.29" speed="13.00"/>
    </conflict>
    <conflict begin="295.30" end="322.20" ego="bg_r_E_in_S_out.8" foe="bg_r_S_in_W_out.8">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="295.50" position="0.81,-2.19" type="11" value="3.06" speed="14.37"/>
        <PET time="317.25" position="0.73,-4.82" type="17" value="4.74" speed="14.89"/>
    </conflict>
    <conflict begin="301.80" end="319.80" ego="bg_r_E_in_S_out.8" foe="av87">
        <minTTC time="310.70" position="-1.87,-5.25" type="10" value="2.37" speed="4.73"/>
        <maxDRAC time="310.30" position="-1.87,-5.25" type="10" value="0.74" speed="3.86"/>
        <PET time="312.87" position="-1.87,-5.25" type="17" value="0.07" speed="10.73"/>
    </conflict>
    <conflict begin="295.60" end="322.50" ego="bg_r_N_in_E_out.8" foe="bg_r_W_in_N_out.8">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="296.70" position="-0.73,4.82" type="11" value="3.14" speed="12.45"/>
        <PET time="316.17" position="-0.81,2.19" type="17" value="1.77" speed="11.72"/>
    </conflict>
    <conflict begin="329.90" end="340.90" ego="bg_r_E_in_S_out.9" foe="bg_r_S_in_N_out.9">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="330.80" position="3.65,0.10" type="11" value="3.47" speed="15.13"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="330.30" end="340.90" ego="bg_r_E_in_S_out.9" foe="bg_r_N_in_E_out.9">
        <minTTC time="330.70" position="2.19,0.81" type="10" value="4.11" speed="15.58"/>
        <maxDRAC time="330.80" position="4.82,0.73" type="11" value="3.65" speed="15.13"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="330.40" end="340.90" ego="bg_r_E_in_S_out.9" foe="bg_r_W_in_E_out.9">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="330.70" position="-0.46,-4.31" type="11" value="3.02" speed="15.58"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="331.30" end="340.90" ego="bg_r_E_in_W_out.9" foe="bg_r_W_in_N_out.9">
        <minTTC time="336.90" position="1.10,1.75" type="11" value="2.41" speed="5.97"/>
        <maxDRAC time="331.80" position="-3.03,0.25" type="10" value="3.22" speed="12.49"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="330.30" end="340.90" ego="bg_r_N_in_E_out.9" foe="bg_r_E_in_S_out.9">
        <minTTC time="330.70" position="2.19,0.81" type="11" value="4.11" speed="13.46"/>
        <maxDRAC time="330.80" position="4.82,0.73" type="10" value="3.65" speed="13.47"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="331.10" end="340.90" ego="bg_r_N_in_S_out.9" foe="bg_r_W_in_E_out.9">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="332.80" position="-6.15,-5.25" type="10" value="3.50" speed="12.05"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="331.10" end="340.90" ego="bg_r_N_in_S_out.9" foe="bg_r_W_in_N_out.9">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="331.80" position="-6.24,-1.11" type="10" value="3.52" speed="12.04"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="329.90" end="340.90" ego="bg_r_S_in_N_out.9" foe="bg_r_E_in_S_out.9">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="330.80" position="3.65,0.10" type="10" value="3.47" speed="14.20"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="330.40" end="340.90" ego="bg_r_S_in_N_out.9" foe="bg_r_W_in_E_out.9">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="332.00" position="1.75,-6.15" type="11" value="3.72" speed="13.61"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="331.30" end="340.90" ego="bg_r_S_in_W_out.9" foe="bg_r_W_in_N_out.9">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="331.90" position="-4.82,-0.73" type="10" value="3.45" speed="13.70"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="330.40" end="340.90" ego="bg_r_W_in_E_out.9" foe="bg_r_E_in_S_out.9">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="330.70" position="-0.46,-4.31" type="10" value="3.02" speed="13.13"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="330.40" end="340.90" ego="bg_r_W_in_E_out.9" foe="bg_r_S_in_N_out.9">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="332.00" position="1.75,-6.15" type="10" value="3.72" speed="13.16"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="331.10" end="340.90" ego="bg_r_W_in_E_out.9" foe="bg_r_N_in_S_out.9">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="332.80" position="-6.15,-5.25" type="11" value="3.50" speed="12.78"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="331.10" end="340.90" ego="bg_r_W_in_N_out.9" foe="bg_r_N_in_S_out.9">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="331.80" position="-6.24,-1.11" type="11" value="3.52" speed="13.81"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="331.30" end="340.90" ego="bg_r_W_in_N_out.9" foe="bg_r_E_in_W_out.9">
        <minTTC time="336.90" position="1.10,1.75" type="10" value="2.41" speed="4.26"/>
        <maxDRAC time="331.80" position="-3.03,0.25" type="11" value="3.22" speed="13.81"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="331.30" end="340.90" ego="bg_r_W_in_N_out.9" foe="bg_r_S_in_W_out.9">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="331.90" position="-4.82,-0.73" type="11" value="3.45" speed="13.41"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
</SSMLog>
