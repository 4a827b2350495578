<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-20T01:01:45.993629+00:00 by Eclipse SUMO libsumo 1.28.0
<libsumoConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/libsumoConfiguration.xsd">

    <input>
        <net-file value="/work/main/networks/intersection.net.xml"/>
        <route-files value="/work/main/routes/intersection.rou.xml,/tmp/mach3-sumo-fvem473f/intersection.background.rou.xml"/>
    </input>

    <output>
        <queue-output value="/work/main/evaluation/compare/intersection/yield/sumo/seed4.queue.xml"/>
        <queue-output.aggregation value="60"/>
        <queue-output.percentile value="95"/>
        <tripinfo-output value="/work/main/evaluation/compare/intersection/yield/sumo/seed4.tripinfo.xml"/>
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
        <device.ssm.file value="/work/main/evaluation/compare/intersection/yield/sumo/seed4.ssm.xml"/>
    </ssm_device>

    <random_number>
        <seed value="4"/>
    </random_number>

</libsumoConfiguration>
-->

<SSMLog>
    <conflict begin="6.40" end="19.80" ego="bg_r_N_in_E_out.0" foe="bg_r_E_in_S_out.0">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="6.80" position="4.82,0.73" type="10" value="3.65" speed="13.29"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="6.40" end="22.60" ego="bg_r_E_in_S_out.0" foe="bg_r_N_in_E_out.0">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="6.80" position="4.82,0.73" type="11" value="3.65" speed="15.34"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="6.40" end="22.70" ego="bg_r_N_in_E_out.0" foe="bg_r_S_in_N_out.0">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="7.30" position="1.75,-1.10" type="10" value="3.24" speed="13.28"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="6.90" end="24.00" ego="bg_r_E_in_S_out.0" foe="bg_r_S_in_W_out.0">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="6.90" position="0.81,-2.19" type="11" value="3.11" speed="14.89"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="6.40" end="25.30" ego="bg_r_N_in_E_out.0" foe="bg_r_W_in_N_out.0">
        <minTTC time="7.80" position="-0.81,2.19" type="10" value="2.35" speed="13.34"/>
        <maxDRAC time="7.90" position="-0.81,2.19" type="10" value="2.28" speed="13.33"/>
        <PET time="21.39" position="-0.73,4.82" type="17" value="1.44" speed="6.95"/>
    </conflict>
    <conflict begin="6.90" end="19.80" ego="bg_r_S_in_W_out.0" foe="bg_r_E_in_S_out.0">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="6.90" position="0.81,-2.19" type="10" value="3.11" speed="14.08"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="6.30" end="25.30" ego="bg_r_N_in_S_out.0" foe="bg_r_W_in_N_out.0">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="7.90" position="-6.24,-1.11" type="10" value="3.69" speed="13.44"/>
        <PET time="20.71" position="-5.25,0.18" type="17" value="1.60" speed="8.39"/>
    </conflict>
    <conflict begin="6.40" end="27.00" ego="bg_r_S_in_N_out.0" foe="bg_r_N_in_E_out.0">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="7.30" position="1.75,-1.10" type="11" value="3.24" speed="14.71"/>
        <PET time="21.79" position="0.25,3.03" type="17" value="4.77" speed="15.18"/>
    </conflict>
    <conflict begin="6.90" end="25.30" ego="bg_r_S_in_N_out.0" foe="bg_r_W_in_E_out.0">
        <minTTC time="7.30" position="0.85,-5.25" type="10" value="4.59" speed="14.71"/>
        <maxDRAC time="7.40" position="1.75,-6.15" type="11" value="3.55" speed="14.28"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="6.30" end="27.20" ego="bg_r_W_in_N_out.0" foe="bg_r_N_in_S_out.0">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="7.90" position="-6.24,-1.11" type="11" value="3.69" speed="13.68"/>
        <PET time="20.71" position="-5.25,0.18" type="17" value="1.60" speed="12.10"/>
    </conflict>
    <conflict begin="6.40" end="28.60" ego="bg_r_W_in_N_out.0" foe="bg_r_N_in_E_out.0">
        <minTTC time="7.80" position="-0.81,2.19" type="11" value="2.35" speed="14.13"/>
        <maxDRAC time="7.90" position="-0.81,2.19" type="11" value="2.28" speed="13.68"/>
        <PET time="21.39" position="-0.73,4.82" type="17" value="1.44" speed="13.81"/>
    </conflict>
    <conflict begin="6.90" end="27.20" ego="bg_r_W_in_E_out.0" foe="bg_r_N_in_S_out.0">
        <minTTC time="8.50" position="-5.25,-4.35" type="10" value="2.59" speed="12.25"/>
        <maxDRAC time="8.50" position="-5.25,-4.35" type="10" value="2.01" speed="12.25"/>
        <PET time="23.57" position="-6.15,-5.25" type="17" value="1.43" speed="6.70"/>
    </conflict>
    <conflict begin="6.90" end="22.70" ego="bg_r_W_in_E_out.0" foe="bg_r_S_in_N_out.0">
        <minTTC time="7.30" position="0.85,-5.25" type="11" value="4.59" speed="12.25"/>
        <maxDRAC time="7.40" position="1.75,-6.15" type="10" value="3.55" speed="12.27"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="6.90" end="31.10" ego="bg_r_S_in_W_out.0" foe="bg_r_W_in_E_out.0">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="7.60" position="1.11,-6.24" type="11" value="1.95" speed="13.54"/>
        <PET time="26.99" position="1.11,-6.24" type="17" value="1.41" speed="6.78"/>
    </conflict>
    <conflict begin="6.90" end="31.10" ego="bg_r_W_in_E_out.0" foe="bg_r_S_in_W_out.0">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="7.60" position="1.11,-6.24" type="10" value="1.95" speed="12.28"/>
        <PET time="26.99" position="1.11,-6.24" type="17" value="1.41" speed="12.31"/>
    </conflict>
    <conflict begin="6.90" end="31.10" ego="bg_r_N_in_S_out.0" foe="bg_r_W_in_E_out.0">
        <minTTC time="8.50" position="-5.25,-4.35" type="11" value="2.59" speed="13.35"/>
        <maxDRAC time="8.50" position="-5.25,-4.35" type="11" value="2.01" speed="13.35"/>
        <PET time="23.57" position="-6.15,-5.25" type="17" value="1.43" speed="13.42"/>
    </conflict>
    <conflict begin="43.60" end="56.80" ego="bg_r_S_in_W_out.1" foe="bg_r_W_in_E_out.1">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="44.20" position="-3.60,-1.75" type="10" value="3.26" speed="13.24"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="44.20" end="59.60" ego="av8" foe="bg_r_E_in_S_out.1">
        <minTTC time="44.40" position="5.25,-0.18" type="11" value="7.10" speed="8.30"/>
        <maxDRAC time="44.30" position="6.27,1.12" type="10" value="2.56" speed="8.30"/>
        <PET time="54.32" position="5.25,-0.18" type="17" value="0.98" speed="7.86"/>
    </conflict>
    <conflict begin="43.60" end="60.20" ego="bg_r_W_in_E_out.1" foe="bg_r_S_in_W_out.1">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="44.20" position="-3.60,-1.75" type="11" value="3.26" speed="13.13"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="42.20" end="59.60" ego="bg_r_E_in_S_out.1" foe="bg_r_S_in_N_out.1">
        <minTTC time="44.40" position="3.65,0.10" type="11" value="2.01" speed="12.97"/>
        <maxDRAC time="44.40" position="3.65,0.10" type="11" value="3.19" speed="12.97"/>
        <PET time="55.44" position="1.75,-3.60" type="17" value="1.71" speed="12.98"/>
    </conflict>
    <conflict begin="43.00" end="59.80" ego="bg_r_E_in_S_out.1" foe="bg_r_N_in_E_out.1">
        <minTTC time="44.40" position="2.19,0.81" type="10" value="3.62" speed="12.97"/>
        <maxDRAC time="44.30" position="4.82,0.73" type="11" value="3.31" speed="13.26"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="44.20" end="59.60" ego="bg_r_E_in_S_out.1" foe="av8">
        <minTTC time="44.40" position="5.25,-0.18" type="10" value="7.10" speed="12.97"/>
        <maxDRAC time="44.30" position="6.27,1.12" type="11" value="2.56" speed="13.26"/>
        <PET time="54.32" position="5.25,-0.18" type="17" value="0.98" speed="10.30"/>
    </conflict>
    <conflict begin="42.20" end="59.60" ego="bg_r_S_in_N_out.1" foe="bg_r_E_in_S_out.1">
        <minTTC time="44.40" position="3.65,0.10" type="10" value="2.01" speed="13.43"/>
        <maxDRAC time="44.40" position="3.65,0.10" type="10" value="3.19" speed="13.43"/>
        <PET time="55.44" position="1.75,-3.60" type="17" value="1.71" speed="7.31"/>
    </conflict>
    <conflict begin="50.60" end="67.20" ego="av10" foe="bg_r_W_in_N_out.1">
        <minTTC time="60.10" position="1.87,5.25" type="11" value="2.19" speed="4.73"/>
        <maxDRAC time="59.90" position="1.87,5.25" type="11" value="0.93" speed="4.86"/>
        <PET time="62.73" position="1.87,5.25" type="17" value="0.61" speed="8.27"/>
    </conflict>
    <conflict begin="43.00" end="59.60" ego="bg_r_N_in_E_out.1" foe="bg_r_E_in_S_out.1">
        <minTTC time="44.40" position="2.19,0.81" type="11" value="3.62" speed="12.11"/>
        <maxDRAC time="44.30" position="4.82,0.73" type="10" value="3.31" speed="12.08"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="54.20" end="69.80" ego="av11" foe="bg_r_E_in_W_out.1">
        <minTTC time="62.40" position="5.25,0.85" type="13" value="1.18" speed="3.86"/>
        <maxDRAC time="60.80" position="5.25,0.85" type="11" value="1.46" speed="7.18"/>
        <PET time="64.86" position="5.25,0.85" type="17" value="1.43" speed="7.08"/>
    </conflict>
    <conflict begin="50.60" end="69.40" ego="bg_r_W_in_N_out.1" foe="av10">
        <minTTC time="60.10" position="1.87,5.25" type="10" value="2.19" speed="4.76"/>
        <maxDRAC time="59.90" position="1.87,5.25" type="10" value="0.93" speed="4.33"/>
        <PET time="62.73" position="1.87,5.25" type="17" value="0.61" speed="11.74"/>
    </conflict>
    <conflict begin="54.20" end="69.80" ego="bg_r_E_in_W_out.1" foe="av11">
        <minTTC time="62.40" position="5.25,0.85" type="12" value="1.18" speed="4.63"/>
        <maxDRAC time="60.80" position="5.25,0.85" type="10" value="1.46" speed="1.37"/>
        <PET time="64.86" position="5.25,0.85" type="17" value="1.43" speed="11.59"/>
    </conflict>
    <conflict begin="79.50" end="92.80" ego="bg_r_E_in_W_out.2" foe="bg_r_N_in_E_out.2">
        <minTTC time="85.20" position="0.18,5.25" type="13" value="4.43" speed="3.96"/>
        <maxDRAC time="79.50" position="-1.11,6.24" type="10" value="3.20" speed="13.09"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="79.30" end="92.80" ego="bg_r_W_in_N_out.2" foe="bg_r_N_in_E_out.2">
        <minTTC time="85.20" position="-0.81,2.19" type="13" value="16.58" speed="1.20"/>
        <maxDRAC time="79.40" position="-0.73,4.82" type="10" value="3.22" speed="13.64"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="77.40" end="91.00" ego="bg_r_N_in_E_out.2" foe="av14">
        <minTTC time="84.60" position="2.17,0.83" type="13" value="1.70" speed="3.41"/>
        <maxDRAC time="78.80" position="2.17,0.83" type="11" value="3.05" speed="15.40"/>
        <PET time="86.29" position="2.17,0.83" type="17" value="1.34" speed="7.11"/>
    </conflict>
    <conflict begin="78.00" end="91.00" ego="bg_r_W_in_E_out.2" foe="av14">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="80.00" position="-1.12,-1.75" type="11" value="3.05" speed="13.73"/>
        <PET time="87.85" position="-1.12,-1.75" type="17" value="2.65" speed="8.00"/>
    </conflict>
    <conflict begin="79.00" end="97.20" ego="bg_r_N_in_E_out.2" foe="bg_r_S_in_N_out.2">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="79.10" position="0.25,3.03" type="11" value="3.17" speed="14.05"/>
        <PET time="90.58" position="1.75,-1.10" type="17" value="3.58" speed="15.18"/>
    </conflict>
    <conflict begin="79.30" end="95.90" ego="bg_r_N_in_E_out.2" foe="bg_r_W_in_N_out.2">
        <minTTC time="85.20" position="-0.81,2.19" type="12" value="16.58" speed="2.56"/>
        <maxDRAC time="79.40" position="-0.73,4.82" type="11" value="3.22" speed="12.74"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="79.50" end="97.40" ego="bg_r_N_in_E_out.2" foe="bg_r_E_in_W_out.2">
        <minTTC time="85.20" position="0.18,5.25" type="12" value="4.43" speed="2.56"/>
        <maxDRAC time="79.50" position="-1.11,6.24" type="11" value="3.20" speed="12.29"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="77.40" end="91.00" ego="av14" foe="bg_r_N_in_E_out.2">
        <minTTC time="84.60" position="2.17,0.83" type="12" value="1.70" speed="7.29"/>
        <maxDRAC time="78.80" position="2.17,0.83" type="10" value="3.05" speed="8.30"/>
        <PET time="86.29" position="2.17,0.83" type="17" value="1.34" speed="8.30"/>
    </conflict>
    <conflict begin="78.00" end="94.50" ego="av14" foe="bg_r_W_in_E_out.2">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="80.00" position="-1.12,-1.75" type="10" value="3.05" speed="8.30"/>
        <PET time="87.85" position="-1.12,-1.75" type="17" value="2.65" speed="8.30"/>
    </conflict>
    <conflict begin="79.00" end="91.70" ego="av14" foe="bg_r_S_in_N_out.2">
        <minTTC time="81.80" position="3.65,0.10" type="11" value="2.52" speed="8.26"/>
        <maxDRAC time="81.90" position="1.75,-3.62" type="10" value="3.06" speed="8.17"/>
        <PET time="90.13" position="1.75,-3.62" type="17" value="5.02" speed="8.30"/>
    </conflict>
    <conflict begin="79.00" end="97.20" ego="bg_r_W_in_E_out.2" foe="bg_r_S_in_N_out.2">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="80.00" position="0.85,-1.75" type="11" value="2.88" speed="13.73"/>
        <PET time="90.31" position="1.75,-2.65" type="17" value="1.25" speed="12.78"/>
    </conflict>
    <conflict begin="79.00" end="91.00" ego="bg_r_S_in_N_out.2" foe="av14">
        <minTTC time="81.80" position="3.65,0.10" type="10" value="2.52" speed="11.99"/>
        <maxDRAC time="81.90" position="1.75,-3.62" type="11" value="3.06" speed="11.54"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="79.00" end="92.80" ego="bg_r_S_in_N_out.2" foe="bg_r_N_in_E_out.2">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="79.10" position="0.25,3.03" type="10" value="3.17" speed="12.12"/>
        <PET time="90.58" position="1.75,-1.10" type="17" value="3.58" speed="8.15"/>
    </conflict>
    <conflict begin="79.00" end="94.50" ego="bg_r_S_in_N_out.2" foe="bg_r_W_in_E_out.2">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="80.00" position="0.85,-1.75" type="10" value="2.88" speed="12.04"/>
        <PET time="90.31" position="1.75,-2.65" type="17" value="1.25" speed="7.67"/>
    </conflict>
    <conflict begin="80.20" end="97.20" ego="bg_r_S_in_N_out.2" foe="av15">
        <minTTC time="87.30" position="0.85,-5.25" type="10" value="23.89" speed="0.48"/>
        <maxDRAC time="81.90" position="1.75,-6.18" type="11" value="2.65" speed="11.54"/>
        <PET time="92.31" position="0.85,-5.25" type="17" value="1.45" speed="11.46"/>
    </conflict>
    <conflict begin="80.20" end="100.00" ego="av15" foe="bg_r_E_in_S_out.2">
        <minTTC time="84.50" position="-0.45,-4.28" type="10" value="2.97" speed="8.28"/>
        <maxDRAC time="84.60" position="-1.87,-5.25" type="11" value="1.09" speed="8.10"/>
        <PET time="94.00" position="-0.45,-4.28" type="17" value="1.21" speed="8.30"/>
    </conflict>
    <conflict begin="80.20" end="97.20" ego="av15" foe="bg_r_S_in_N_out.2">
        <minTTC time="87.30" position="0.85,-5.25" type="11" value="23.89" speed="0.69"/>
        <maxDRAC time="81.90" position="1.75,-6.18" type="10" value="2.65" speed="8.30"/>
        <PET time="92.31" position="0.85,-5.25" type="17" value="1.45" speed="8.27"/>
    </conflict>
    <conflict begin="80.20" end="98.60" ego="bg_r_E_in_S_out.2" foe="av15">
        <minTTC time="84.50" position="-0.45,-4.28" type="11" value="2.97" speed="8.30"/>
        <maxDRAC time="84.60" position="-1.87,-5.25" type="10" value="1.09" speed="8.36"/>
        <PET time="94.00" position="-0.45,-4.28" type="17" value="1.21" speed="8.44"/>
    </conflict>
    <conflict begin="114.30" end="128.30" ego="bg_r_W_in_E_out.3" foe="bg_r_N_in_S_out.3">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="115.50" position="-6.15,-1.75" type="11" value="3.80" speed="14.46"/>
        <PET time="123.95" position="-5.25,-0.85" type="17" value="1.95" speed="12.42"/>
    </conflict>
    <conflict begin="114.30" end="128.30" ego="bg_r_N_in_S_out.3" foe="bg_r_W_in_E_out.3">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="115.50" position="-6.15,-1.75" type="10" value="3.80" speed="13.49"/>
        <PET time="123.95" position="-5.25,-0.85" type="17" value="1.95" speed="8.60"/>
    </conflict>
    <conflict begin="114.60" end="131.00" ego="bg_r_E_in_S_out.3" foe="bg_r_S_in_N_out.3">
        <minTTC time="116.10" position="1.75,-3.60" type="10" value="2.85" speed="13.73"/>
        <maxDRAC time="116.20" position="3.65,0.10" type="11" value="3.29" speed="13.28"/>
        <PET time="128.40" position="1.75,-3.60" type="17" value="3.19" speed="14.06"/>
    </conflict>
    <conflict begin="115.00" end="131.00" ego="bg_r_E_in_S_out.3" foe="av24">
        <minTTC time="122.60" position="4.85,0.73" type="11" value="2.08" speed="2.13"/>
        <maxDRAC time="116.20" position="4.85,0.73" type="11" value="2.78" speed="13.28"/>
        <PET time="125.64" position="2.19,0.81" type="17" value="0.61" speed="10.83"/>
    </conflict>
    <conflict begin="116.60" end="135.00" ego="bg_r_N_in_S_out.3" foe="av26">
        <minTTC time="123.30" position="-6.15,-5.25" type="10" value="2.12" speed="5.47"/>
        <maxDRAC time="116.60" position="-5.25,-4.33" type="11" value="2.27" speed="12.83"/>
        <PET time="125.55" position="-6.15,-5.25" type="17" value="0.34" speed="10.45"/>
    </conflict>
    <conflict begin="114.60" end="131.00" ego="bg_r_S_in_N_out.3" foe="bg_r_E_in_S_out.3">
        <minTTC time="116.10" position="1.75,-3.60" type="11" value="2.85" speed="12.94"/>
        <maxDRAC time="116.20" position="3.65,0.10" type="10" value="3.29" speed="12.84"/>
        <PET time="128.40" position="1.75,-3.60" type="17" value="3.19" speed="7.51"/>
    </conflict>
    <conflict begin="116.60" end="135.40" ego="av26" foe="bg_r_S_in_N_out.3">
        <minTTC time="123.40" position="1.75,-6.17" type="10" value="61.93" speed="3.59"/>
        <maxDRAC time="117.10" position="1.75,-6.18" type="10" value="2.49" speed="8.30"/>
        <PET time="130.37" position="0.85,-5.25" type="17" value="1.27" speed="7.43"/>
    </conflict>
    <conflict begin="115.00" end="131.00" ego="av24" foe="bg_r_E_in_S_out.3">
        <minTTC time="122.60" position="4.85,0.73" type="10" value="2.08" speed="3.53"/>
        <maxDRAC time="116.20" position="4.85,0.73" type="10" value="2.78" speed="8.30"/>
        <PET time="125.64" position="2.19,0.81" type="17" value="0.61" speed="6.57"/>
    </conflict>
    <conflict begin="117.40" end="138.20" ego="bg_r_N_in_E_out.3" foe="bg_r_W_in_N_out.3">
        <minTTC time="121.50" position="-0.73,4.82" type="11" value="3.00" speed="7.48"/>
        <maxDRAC time="117.40" position="-0.81,2.19" type="10" value="1.03" speed="8.43"/>
        <PET time="134.28" position="-0.73,4.82" type="17" value="1.44" speed="6.83"/>
    </conflict>
    <conflict begin="115.40" end="134.10" ego="av25" foe="bg_r_S_in_N_out.3">
        <minTTC time="125.40" position="1.75,4.32" type="10" value="96.68" speed="0.08"/>
        <maxDRAC time="117.10" position="1.75,4.32" type="10" value="2.34" speed="8.30"/>
        <PET time="129.60" position="1.75,4.32" type="17" value="1.49" speed="8.30"/>
    </conflict>
    <conflict begin="115.40" end="134.10" ego="bg_r_S_in_N_out.3" foe="av25">
        <minTTC time="125.40" position="1.75,4.32" type="11" value="96.68" speed="0.16"/>
        <maxDRAC time="117.10" position="1.75,4.32" type="11" value="2.34" speed="12.37"/>
        <PET time="129.60" position="1.75,4.32" type="17" value="1.49" speed="9.23"/>
    </conflict>
    <conflict begin="116.60" end="135.40" ego="bg_r_S_in_N_out.3" foe="av26">
        <minTTC time="123.40" position="1.75,-6.17" type="11" value="61.93" speed="0.08"/>
        <maxDRAC time="117.10" position="1.75,-6.18" type="11" value="2.49" speed="12.37"/>
        <PET time="130.37" position="0.85,-5.25" type="17" value="1.27" speed="11.30"/>
    </conflict>
    <conflict begin="121.40" end="141.50" ego="av28" foe="bg_r_N_in_E_out.3">
        <minTTC time="132.60" position="-1.12,6.27" type="10" value="2.77" speed="6.25"/>
        <maxDRAC time="132.70" position="0.18,5.25" type="11" value="1.38" speed="5.72"/>
        <PET time="135.56" position="0.18,5.25" type="17" value="0.33" speed="7.38"/>
    </conflict>
    <conflict begin="117.40" end="141.50" ego="bg_r_W_in_N_out.3" foe="bg_r_N_in_E_out.3">
        <minTTC time="121.50" position="-0.73,4.82" type="10" value="3.00" speed="5.34"/>
        <maxDRAC time="117.40" position="-0.81,2.19" type="11" value="1.03" speed="8.39"/>
        <PET time="134.28" position="-0.73,4.82" type="17" value="1.44" speed="13.05"/>
    </conflict>
    <conflict begin="121.40" end="142.20" ego="bg_r_N_in_E_out.3" foe="av28">
        <minTTC time="132.60" position="-1.12,6.27" type="11" value="2.77" speed="1.34"/>
        <maxDRAC time="132.70" position="0.18,5.25" type="10" value="1.38" speed="1.50"/>
        <PET time="135.56" position="0.18,5.25" type="17" value="0.33" speed="8.83"/>
    </conflict>
    <conflict begin="129.00" end="147.00" ego="av32" foe="bg_r_S_in_W_out.3">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="129.00" position="-4.28,0.45" type="10" value="0.27" speed="8.30"/>
        <PET time="142.15" position="-5.25,1.87" type="17" value="0.25" speed="8.30"/>
    </conflict>
    <conflict begin="129.00" end="148.80" ego="bg_r_S_in_W_out.3" foe="av32">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="129.00" position="-4.28,0.45" type="11" value="0.27" speed="2.94"/>
        <PET time="142.15" position="-5.25,1.87" type="17" value="0.25" speed="10.61"/>
    </conflict>
    <conflict begin="149.30" end="159.90" ego="av34" foe="bg_r_N_in_E_out.4">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="152.20" position="-1.12,6.27" type="10" value="3.28" speed="2.70"/>
        <PET time="156.66" position="-1.12,6.27" type="17" value="2.65" speed="8.30"/>
    </conflict>
    <conflict begin="149.60" end="159.70" ego="bg_r_N_in_E_out.4" foe="av34">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="152.20" position="-1.12,6.27" type="11" value="3.28" speed="10.62"/>
        <PET time="156.66" position="-1.12,6.27" type="17" value="2.65" speed="6.82"/>
    </conflict>
    <conflict begin="150.10" end="168.30" ego="bg_r_N_in_E_out.4" foe="bg_r_S_in_N_out.4">
        <minTTC time="150.30" position="1.75,-1.10" type="10" value="4.06" speed="15.11"/>
        <maxDRAC time="151.30" position="0.25,3.03" type="11" value="3.37" speed="14.61"/>
        <PET time="165.26" position="1.75,-1.10" type="17" value="6.91" speed="11.99"/>
    </conflict>
    <conflict begin="150.80" end="166.90" ego="bg_r_N_in_E_out.4" foe="bg_r_W_in_N_out.4">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="151.30" position="-0.73,4.82" type="11" value="3.49" speed="14.61"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="151.30" end="168.30" ego="bg_r_N_in_E_out.4" foe="bg_r_E_in_W_out.4">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="151.30" position="-0.10,3.65" type="11" value="3.44" speed="14.61"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="150.80" end="164.10" ego="bg_r_W_in_N_out.4" foe="bg_r_N_in_E_out.4">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="151.30" position="-0.73,4.82" type="10" value="3.49" speed="12.47"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="150.10" end="171.90" ego="bg_r_W_in_E_out.4" foe="bg_r_S_in_N_out.4">
        <minTTC time="152.00" position="0.85,-5.25" type="11" value="2.40" speed="13.98"/>
        <maxDRAC time="152.20" position="0.85,-5.25" type="11" value="2.83" speed="13.22"/>
        <PET time="164.29" position="1.75,-6.15" type="17" value="1.48" speed="13.29"/>
    </conflict>
    <conflict begin="156.60" end="173.60" ego="bg_r_W_in_E_out.4" foe="av38">
        <minTTC time="162.50" position="11.00,-5.25" type="6" value="1.40" speed="7.60"/>
        <maxDRAC time="162.50" position="11.00,-5.25" type="6" value="2.76" speed="7.60"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="156.60" end="173.60" ego="av38" foe="bg_r_W_in_E_out.4">
        <minTTC time="162.50" position="11.00,-5.25" type="7" value="1.40" speed="7.72"/>
        <maxDRAC time="162.50" position="11.00,-5.25" type="7" value="2.76" speed="7.72"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="150.10" end="164.10" ego="bg_r_S_in_N_out.4" foe="bg_r_N_in_E_out.4">
        <minTTC time="150.30" position="1.75,-1.10" type="11" value="4.06" speed="13.90"/>
        <maxDRAC time="151.30" position="0.25,3.03" type="10" value="3.37" speed="13.83"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="150.10" end="168.30" ego="bg_r_S_in_N_out.4" foe="bg_r_W_in_E_out.4">
        <minTTC time="152.00" position="0.85,-5.25" type="10" value="2.40" speed="13.86"/>
        <maxDRAC time="152.20" position="0.85,-5.25" type="10" value="2.83" speed="13.56"/>
        <PET time="164.29" position="1.75,-6.15" type="17" value="1.48" speed="6.74"/>
    </conflict>
    <conflict begin="151.30" end="177.10" ego="bg_r_N_in_S_out.4" foe="bg_r_E_in_W_out.4">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="153.10" position="-0.85,1.75" type="10" value="2.91" speed="5.97"/>
        <PET time="173.06" position="-1.75,2.65" type="17" value="1.34" speed="7.52"/>
    </conflict>
    <conflict begin="151.30" end="164.10" ego="bg_r_E_in_W_out.4" foe="bg_r_N_in_E_out.4">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="151.30" position="-0.10,3.65" type="10" value="3.44" speed="14.92"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="151.30" end="180.00" ego="bg_r_E_in_W_out.4" foe="bg_r_N_in_S_out.4">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="153.10" position="-0.85,1.75" type="11" value="2.91" speed="14.26"/>
        <PET time="173.06" position="-1.75,2.65" type="17" value="1.34" speed="13.03"/>
    </conflict>
    <conflict begin="185.80" end="262.10" ego="bg_r_N_in_E_out.5" foe="av50">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <PET time="255.44" position="0.18,5.25" type="17" value="1.41" speed="11.73"/>
    </conflict>
    <conflict begin="185.80" end="260.20" ego="av50" foe="bg_r_N_in_E_out.5">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <PET time="255.44" position="0.18,5.25" type="17" value="1.41" speed="7.36"/>
    </conflict>
    <conflict begin="186.10" end="263.20" ego="av50" foe="bg_r_N_in_S_out.5">
        <minTTC time="252.10" position="-4.35,5.25" type="11" value="5.01" speed="2.93"/>
        <maxDRAC time="252.90" position="-5.25,6.17" type="10" value="0.91" speed="3.43"/>
        <PET time="258.46" position="-5.25,6.17" type="17" value="1.42" speed="8.30"/>
    </conflict>
    <conflict begin="189.80" end="263.30" ego="bg_r_N_in_E_out.5" foe="av55">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="189.80" position="4.28,-0.45" type="11" value="0.71" speed="4.86"/>
        <PET time="256.49" position="5.25,-1.87" type="17" value="1.35" speed="13.55"/>
    </conflict>
    <conflict begin="186.10" end="262.10" ego="bg_r_N_in_S_out.5" foe="av50">
        <minTTC time="252.10" position="-4.35,5.25" type="10" value="5.01" speed="2.62"/>
        <maxDRAC time="252.90" position="-5.25,6.17" type="11" value="0.91" speed="3.62"/>
        <PET time="258.46" position="-5.25,6.17" type="17" value="1.42" speed="6.76"/>
    </conflict>
    <conflict begin="189.80" end="263.30" ego="bg_r_W_in_E_out.5" foe="av55">
        <minTTC time="255.80" position="4.32,-1.75" type="11" value="6.87" speed="1.93"/>
        <maxDRAC time="189.80" position="4.32,-1.75" type="11" value="1.34" speed="8.07"/>
        <PET time="258.66" position="4.32,-1.75" type="17" value="1.32" speed="8.97"/>
    </conflict>
    <conflict begin="189.00" end="269.80" ego="bg_r_S_in_W_out.5" foe="av54">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="259.40" position="-4.82,-0.73" type="10" value="0.90" speed="2.16"/>
        <PET time="262.89" position="-4.82,-0.73" type="17" value="0.37" speed="11.19"/>
    </conflict>
    <conflict begin="189.80" end="260.20" ego="av55" foe="bg_r_N_in_E_out.5">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="189.80" position="4.28,-0.45" type="10" value="0.71" speed="8.30"/>
        <PET time="256.49" position="5.25,-1.87" type="17" value="1.35" speed="7.58"/>
    </conflict>
    <conflict begin="189.80" end="263.30" ego="av55" foe="bg_r_W_in_E_out.5">
        <minTTC time="255.80" position="4.32,-1.75" type="10" value="6.87" speed="5.79"/>
        <maxDRAC time="189.80" position="4.32,-1.75" type="10" value="1.34" speed="8.30"/>
        <PET time="258.66" position="4.32,-1.75" type="17" value="1.32" speed="8.25"/>
    </conflict>
    <conflict begin="255.20" end="271.60" ego="bg_r_N_in_E_out.6" foe="bg_r_E_in_S_out.5">
        <minTTC time="259.30" position="2.19,0.81" type="11" value="2.47" speed="3.37"/>
        <maxDRAC time="259.40" position="4.82,0.73" type="10" value="3.10" speed="3.53"/>
        <PET time="268.14" position="4.82,0.73" type="17" value="6.30" speed="13.44"/>
    </conflict>
    <conflict begin="189.00" end="267.90" ego="av54" foe="bg_r_S_in_W_out.5">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="259.40" position="-4.82,-0.73" type="11" value="0.90" speed="4.75"/>
        <PET time="262.89" position="-4.82,-0.73" type="17" value="0.37" speed="8.30"/>
    </conflict>
    <conflict begin="255.20" end="267.20" ego="bg_r_E_in_S_out.5" foe="bg_r_N_in_E_out.6">
        <minTTC time="259.30" position="2.19,0.81" type="10" value="2.47" speed="11.66"/>
        <maxDRAC time="259.40" position="4.82,0.73" type="11" value="3.10" speed="11.29"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="192.60" end="280.90" ego="av56" foe="bg_r_W_in_N_out.5">
        <minTTC time="273.10" position="1.87,5.25" type="11" value="2.26" speed="4.37"/>
        <maxDRAC time="273.20" position="1.87,5.25" type="11" value="0.92" speed="4.17"/>
        <PET time="275.95" position="1.87,5.25" type="17" value="0.12" speed="7.88"/>
    </conflict>
    <conflict begin="192.60" end="282.40" ego="bg_r_W_in_N_out.5" foe="av56">
        <minTTC time="273.10" position="1.87,5.25" type="10" value="2.26" speed="3.58"/>
        <maxDRAC time="273.20" position="1.87,5.25" type="10" value="0.92" speed="3.77"/>
        <PET time="275.95" position="1.87,5.25" type="17" value="0.12" speed="11.06"/>
    </conflict>
    <conflict begin="258.60" end="289.00" ego="bg_r_S_in_E_out.6" foe="av59">
        <minTTC time="274.80" position="11.00,-5.25" type="6" value="1.25" speed="5.62"/>
        <maxDRAC time="274.60" position="11.00,-5.25" type="6" value="2.21" speed="5.25"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="258.60" end="289.00" ego="av59" foe="bg_r_S_in_E_out.6">
        <minTTC time="274.80" position="11.00,-5.25" type="7" value="1.25" speed="6.57"/>
        <maxDRAC time="274.60" position="11.00,-5.25" type="7" value="2.21" speed="6.30"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="257.90" end="289.40" ego="bg_r_N_in_E_out.7" foe="bg_r_E_in_S_out.6">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="257.90" position="2.19,0.81" type="11" value="1.55" speed="14.11"/>
        <PET time="282.26" position="4.82,0.73" type="17" value="1.46" speed="13.64"/>
    </conflict>
    <conflict begin="264.70" end="289.40" ego="av68" foe="bg_r_E_in_S_out.6">
        <minTTC time="266.80" position="5.25,-0.18" type="11" value="17.10" speed="3.20"/>
        <maxDRAC time="280.60" position="5.25,-0.18" type="11" value="0.96" speed="4.35"/>
        <PET time="284.02" position="5.25,-0.18" type="17" value="0.82" speed="7.00"/>
    </conflict>
    <conflict begin="257.10" end="293.80" ego="bg_r_E_in_S_out.6" foe="bg_r_S_in_W_out.6">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="260.60" position="0.81,-2.19" type="11" value="0.73" speed="7.08"/>
        <PET time="285.54" position="0.73,-4.82" type="17" value="1.47" speed="14.17"/>
    </conflict>
    <conflict begin="257.90" end="286.20" ego="bg_r_E_in_S_out.6" foe="bg_r_N_in_E_out.7">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="257.90" position="2.19,0.81" type="10" value="1.55" speed="8.01"/>
        <PET time="282.26" position="4.82,0.73" type="17" value="1.46" speed="7.10"/>
    </conflict>
    <conflict begin="264.70" end="289.40" ego="bg_r_E_in_S_out.6" foe="av68">
        <minTTC time="266.80" position="5.25,-0.18" type="10" value="17.10" speed="1.10"/>
        <maxDRAC time="280.60" position="5.25,-0.18" type="10" value="0.96" speed="1.41"/>
        <PET time="284.02" position="5.25,-0.18" type="17" value="0.82" speed="10.72"/>
    </conflict>
    <conflict begin="257.10" end="289.40" ego="bg_r_S_in_W_out.6" foe="bg_r_E_in_S_out.6">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="260.60" position="0.81,-2.19" type="10" value="0.73" speed="2.06"/>
        <PET time="285.54" position="0.73,-4.82" type="17" value="1.47" speed="4.29"/>
    </conflict>
    <conflict begin="267.50" end="294.00" ego="bg_r_S_in_W_out.6" foe="av74">
        <minTTC time="270.70" position="-5.25,1.87" type="10" value="7.89" speed="2.96"/>
        <maxDRAC time="271.40" position="-4.28,0.45" type="11" value="0.43" speed="4.05"/>
        <PET time="287.75" position="-4.28,0.45" type="17" value="1.39" speed="6.75"/>
    </conflict>
    <conflict begin="294.80" end="300.00" ego="av62" foe="bg_r_N_in_E_out.8">
        <minTTC time="296.50" position="-1.12,6.27" type="10" value="2.73" speed="6.71"/>
        <maxDRAC time="298.00" position="-1.12,6.27" type="10" value="3.25" speed="2.44"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="267.50" end="294.00" ego="av74" foe="bg_r_S_in_W_out.6">
        <minTTC time="270.70" position="-5.25,1.87" type="11" value="7.89" speed="5.92"/>
        <maxDRAC time="271.40" position="-4.28,0.45" type="10" value="0.43" speed="3.68"/>
        <PET time="287.75" position="-4.28,0.45" type="17" value="1.39" speed="3.57"/>
    </conflict>
    <conflict begin="267.50" end="302.50" ego="bg_r_W_in_S_out.6" foe="av74">
        <minTTC time="286.30" position="-5.25,-11.00" type="6" value="1.14" speed="5.71"/>
        <maxDRAC time="286.20" position="-5.25,-11.00" type="6" value="2.88" speed="5.47"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="267.50" end="302.50" ego="av74" foe="bg_r_W_in_S_out.6">
        <minTTC time="286.30" position="-5.25,-11.00" type="7" value="1.14" speed="6.65"/>
        <maxDRAC time="286.20" position="-5.25,-11.00" type="7" value="2.88" speed="6.65"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="260.10" end="301.00" ego="bg_r_N_in_S_out.7" foe="bg_r_E_in_W_out.6">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="260.30" position="-0.85,1.75" type="10" value="0.65" speed="9.54"/>
        <PET time="294.69" position="-0.85,1.75" type="17" value="1.45" speed="12.34"/>
    </conflict>
    <conflict begin="260.10" end="299.10" ego="bg_r_E_in_W_out.6" foe="bg_r_N_in_S_out.7">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="260.30" position="-0.85,1.75" type="11" value="0.65" speed="7.93"/>
        <PET time="294.69" position="-0.85,1.75" type="17" value="1.45" speed="8.45"/>
    </conflict>
    <conflict begin="260.70" end="306.60" ego="bg_r_S_in_W_out.7" foe="bg_r_E_in_S_out.7">
        <minTTC time="299.60" position="0.73,-4.82" type="11" value="17.99" speed="0.34"/>
        <maxDRAC time="260.70" position="0.73,-4.82" type="11" value="0.47" speed="7.27"/>
        <PET time="302.75" position="0.73,-4.82" type="17" value="1.50" speed="7.17"/>
    </conflict>
    <conflict begin="260.70" end="309.90" ego="bg_r_E_in_S_out.7" foe="bg_r_S_in_W_out.7">
        <minTTC time="299.60" position="0.73,-4.82" type="10" value="17.99" speed="4.38"/>
        <maxDRAC time="260.70" position="0.73,-4.82" type="10" value="0.47" speed="7.84"/>
        <PET time="302.75" position="0.73,-4.82" type="17" value="1.50" speed="12.70"/>
    </conflict>
    <conflict begin="294.80" end="310.00" ego="bg_r_W_in_N_out.6" foe="bg_r_N_in_E_out.8">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="297.70" position="-0.73,4.82" type="10" value="3.06" speed="3.37"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="277.20" end="311.80" ego="bg_r_S_in_W_out.7" foe="av78">
        <minTTC time="302.30" position="-5.25,1.87" type="10" value="1.93" speed="3.78"/>
        <maxDRAC time="302.40" position="-5.25,1.87" type="10" value="0.98" speed="4.01"/>
        <PET time="304.89" position="-5.25,1.87" type="17" value="0.07" speed="10.40"/>
    </conflict>
    <conflict begin="277.20" end="315.20" ego="av78" foe="av67">
        <minTTC time="302.20" position="-6.27,-1.12" type="10" value="4.35" speed="4.18"/>
        <maxDRAC time="301.20" position="-6.27,-1.12" type="10" value="1.07" speed="2.62"/>
        <PET time="307.62" position="-6.27,-1.12" type="17" value="1.48" speed="8.30"/>
    </conflict>
    <conflict begin="277.20" end="309.90" ego="av78" foe="bg_r_S_in_W_out.7">
        <minTTC time="302.30" position="-5.25,1.87" type="11" value="1.93" speed="4.01"/>
        <maxDRAC time="302.40" position="-5.25,1.87" type="11" value="0.98" speed="3.80"/>
        <PET time="304.89" position="-5.25,1.87" type="17" value="0.07" speed="7.56"/>
    </conflict>
    <conflict begin="294.80" end="300.00" ego="bg_r_N_in_E_out.8" foe="av62">
        <minTTC time="296.50" position="-1.12,6.27" type="11" value="2.73" speed="12.35"/>
        <maxDRAC time="298.00" position="-1.12,6.27" type="11" value="3.25" speed="10.13"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="294.80" end="315.20" ego="bg_r_N_in_E_out.8" foe="av67">
        <minTTC time="309.10" position="-0.73,4.85" type="13" value="8.19" speed="0.70"/>
        <maxDRAC time="298.80" position="-0.73,4.85" type="11" value="0.99" speed="6.53"/>
        <PET time="311.23" position="-0.73,4.85" type="17" value="1.41" speed="7.12"/>
    </conflict>
    <conflict begin="294.80" end="319.90" ego="bg_r_N_in_E_out.8" foe="av71">
        <minTTC time="308.50" position="-1.12,6.27" type="11" value="16.85" speed="0.27"/>
        <maxDRAC time="297.60" position="-1.12,6.27" type="11" value="1.08" speed="11.92"/>
        <PET time="313.48" position="0.18,5.25" type="17" value="1.32" speed="10.24"/>
    </conflict>
    <conflict begin="294.80" end="305.70" ego="bg_r_N_in_E_out.8" foe="bg_r_W_in_N_out.6">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="297.70" position="-0.73,4.82" type="11" value="3.06" speed="11.47"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="277.20" end="311.80" ego="av67" foe="av78">
        <minTTC time="302.20" position="-6.27,-1.12" type="11" value="4.35" speed="0.37"/>
        <maxDRAC time="301.20" position="-6.27,-1.12" type="11" value="1.07" speed="4.50"/>
        <PET time="307.62" position="-6.27,-1.12" type="17" value="1.48" speed="7.03"/>
    </conflict>
    <conflict begin="264.10" end="324.10" ego="bg_r_E_in_W_out.7" foe="av75">
        <minTTC time="311.70" position="1.12,1.75" type="11" value="13.81" speed="0.69"/>
        <maxDRAC time="299.70" position="1.12,1.75" type="11" value="0.37" speed="4.12"/>
        <PET time="316.79" position="-3.03,0.25" type="17" value="1.17" speed="12.85"/>
    </conflict>
    <conflict begin="294.80" end="318.40" ego="av67" foe="bg_r_N_in_E_out.8">
        <minTTC time="309.10" position="-0.73,4.85" type="12" value="8.19" speed="5.77"/>
        <maxDRAC time="298.80" position="-0.73,4.85" type="10" value="0.99" speed="2.31"/>
        <PET time="311.23" position="-0.73,4.85" type="17" value="1.41" speed="8.30"/>
    </conflict>
    <conflict begin="294.80" end="318.40" ego="av71" foe="bg_r_N_in_E_out.8">
        <minTTC time="308.50" position="-1.12,6.27" type="10" value="16.85" speed="1.61"/>
        <maxDRAC time="297.60" position="-1.12,6.27" type="10" value="1.08" speed="3.07"/>
        <PET time="313.48" position="0.18,5.25" type="17" value="1.32" speed="8.30"/>
    </conflict>
    <conflict begin="295.80" end="331.00" ego="bg_r_S_in_W_out.8" foe="av81">
        <minTTC time="323.30" position="0.81,-2.19" type="10" value="1.73" speed="4.30"/>
        <maxDRAC time="322.40" position="0.81,-2.19" type="10" value="0.74" speed="2.48"/>
        <PET time="324.82" position="0.81,-2.19" type="17" value="0.20" speed="9.01"/>
    </conflict>
    <conflict begin="264.10" end="321.30" ego="av75" foe="bg_r_E_in_W_out.7">
        <minTTC time="311.70" position="1.12,1.75" type="10" value="13.81" speed="2.67"/>
        <maxDRAC time="299.70" position="1.12,1.75" type="10" value="0.37" speed="1.85"/>
        <PET time="316.79" position="-3.03,0.25" type="17" value="1.17" speed="5.39"/>
    </conflict>
    <conflict begin="296.40" end="326.00" ego="bg_r_N_in_S_out.8" foe="av80">
        <minTTC time="316.00" position="-5.25,-4.32" type="11" value="12.37" speed="1.20"/>
        <maxDRAC time="297.90" position="-1.75,-4.33" type="11" value="1.11" speed="11.26"/>
        <PET time="320.82" position="-5.25,-4.32" type="17" value="1.20" speed="6.71"/>
    </conflict>
    <conflict begin="290.60" end="327.50" ego="av80" foe="av77">
        <minTTC time="300.60" position="-1.90,-5.25" type="11" value="9.98" speed="3.89"/>
        <maxDRAC time="315.80" position="-0.45,-4.28" type="10" value="0.24" speed="0.99"/>
        <PET time="321.59" position="-0.45,-4.28" type="17" value="1.45" speed="8.30"/>
    </conflict>
    <conflict begin="296.40" end="326.00" ego="av80" foe="bg_r_N_in_S_out.8">
        <minTTC time="316.00" position="-5.25,-4.32" type="10" value="12.37" speed="1.56"/>
        <maxDRAC time="297.90" position="-1.75,-4.33" type="10" value="1.11" speed="3.63"/>
        <PET time="320.82" position="-5.25,-4.32" type="17" value="1.20" speed="8.30"/>
    </conflict>
    <conflict begin="295.80" end="334.00" ego="bg_r_S_in_W_out.8" foe="bg_r_W_in_N_out.7">
        <minTTC time="316.30" position="-4.82,-0.73" type="10" value="3.80" speed="4.05"/>
        <maxDRAC time="316.50" position="-2.19,-0.81" type="11" value="0.64" speed="4.10"/>
        <PET time="326.75" position="-4.82,-0.73" type="17" value="1.49" speed="13.63"/>
    </conflict>
    <conflict begin="295.90" end="327.50" ego="bg_r_S_in_W_out.8" foe="av77">
        <minTTC time="315.70" position="0.73,-4.85" type="11" value="3.92" speed="2.81"/>
        <maxDRAC time="297.90" position="0.73,-4.85" type="11" value="0.52" speed="6.85"/>
        <PET time="323.45" position="0.73,-4.85" type="17" value="1.39" speed="7.15"/>
    </conflict>
    <conflict begin="295.80" end="330.60" ego="bg_r_W_in_N_out.7" foe="bg_r_S_in_W_out.8">
        <minTTC time="316.30" position="-4.82,-0.73" type="11" value="3.80" speed="2.34"/>
        <maxDRAC time="316.50" position="-2.19,-0.81" type="10" value="0.64" speed="2.30"/>
        <PET time="326.75" position="-4.82,-0.73" type="17" value="1.49" speed="6.92"/>
    </conflict>
    <conflict begin="290.60" end="326.00" ego="av77" foe="av80">
        <minTTC time="300.60" position="-1.90,-5.25" type="10" value="9.98" speed="2.90"/>
        <maxDRAC time="315.80" position="-0.45,-4.28" type="11" value="0.24" speed="3.81"/>
        <PET time="321.59" position="-0.45,-4.28" type="17" value="1.45" speed="8.30"/>
    </conflict>
    <conflict begin="295.90" end="330.60" ego="av77" foe="bg_r_S_in_W_out.8">
        <minTTC time="315.70" position="0.73,-4.85" type="10" value="3.92" speed="4.07"/>
        <maxDRAC time="297.90" position="0.73,-4.85" type="10" value="0.52" speed="2.08"/>
        <PET time="323.45" position="0.73,-4.85" type="17" value="1.39" speed="8.30"/>
    </conflict>
    <conflict begin="295.80" end="330.60" ego="av81" foe="bg_r_S_in_W_out.8">
        <minTTC time="323.30" position="0.81,-2.19" type="11" value="1.73" speed="6.06"/>
        <maxDRAC time="322.40" position="0.81,-2.19" type="11" value="0.74" speed="5.27"/>
        <PET time="324.82" position="0.81,-2.19" type="17" value="0.20" speed="7.82"/>
    </conflict>
    <conflict begin="309.00" end="345.70" ego="bg_r_E_in_W_out.8" foe="av95">
        <minTTC time="337.00" position="-5.25,2.65" type="10" value="2.03" speed="5.85"/>
        <maxDRAC time="336.80" position="-5.25,2.65" type="10" value="0.53" speed="5.38"/>
        <PET time="338.94" position="-5.25,2.65" type="17" value="0.28" speed="11.35"/>
    </conflict>
    <conflict begin="330.00" end="348.40" ego="bg_r_N_in_E_out.9" foe="av96">
        <minTTC time="338.30" position="4.82,0.73" type="10" value="2.28" speed="3.07"/>
        <maxDRAC time="332.40" position="2.17,0.83" type="11" value="1.77" speed="12.44"/>
        <PET time="341.42" position="4.82,0.73" type="17" value="0.43" speed="11.10"/>
    </conflict>
    <conflict begin="330.00" end="348.10" ego="bg_r_N_in_E_out.9" foe="bg_r_W_in_N_out.8">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="332.30" position="-0.73,4.82" type="11" value="3.41" speed="12.86"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="330.40" end="350.80" ego="bg_r_N_in_E_out.9" foe="bg_r_S_in_N_out.9">
        <minTTC time="332.10" position="0.25,3.03" type="11" value="2.10" speed="13.76"/>
        <maxDRAC time="332.30" position="0.25,3.03" type="11" value="3.15" speed="12.86"/>
        <PET time="347.17" position="1.75,-1.10" type="17" value="6.56" speed="14.06"/>
    </conflict>
    <conflict begin="330.40" end="353.80" ego="bg_r_W_in_E_out.7" foe="bg_r_S_in_N_out.9">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="333.10" position="1.75,-2.65" type="10" value="1.58" speed="1.95"/>
        <PET time="346.91" position="1.75,-2.65" type="17" value="1.23" speed="12.68"/>
    </conflict>
    <conflict begin="330.40" end="346.30" ego="bg_r_S_in_N_out.9" foe="bg_r_N_in_E_out.9">
        <minTTC time="332.10" position="0.25,3.03" type="10" value="2.10" speed="13.17"/>
        <maxDRAC time="332.30" position="0.25,3.03" type="10" value="3.15" speed="13.07"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="330.40" end="351.10" ego="bg_r_S_in_N_out.9" foe="bg_r_W_in_E_out.7">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="333.10" position="1.75,-2.65" type="11" value="1.58" speed="11.68"/>
        <PET time="346.91" position="1.75,-2.65" type="17" value="1.23" speed="7.84"/>
    </conflict>
    <conflict begin="309.00" end="343.70" ego="av95" foe="bg_r_E_in_W_out.8">
        <minTTC time="337.00" position="-5.25,2.65" type="11" value="2.03" speed="5.33"/>
        <maxDRAC time="336.80" position="-5.25,2.65" type="11" value="0.53" speed="5.28"/>
        <PET time="338.94" position="-5.25,2.65" type="17" value="0.28" speed="8.29"/>
    </conflict>
    <conflict begin="330.00" end="346.30" ego="av96" foe="bg_r_N_in_E_out.9">
        <minTTC time="338.30" position="4.82,0.73" type="11" value="2.28" speed="4.05"/>
        <maxDRAC time="332.40" position="2.17,0.83" type="10" value="1.77" speed="2.36"/>
        <PET time="341.42" position="4.82,0.73" type="17" value="0.43" speed="8.30"/>
    </conflict>
    <conflict begin="331.90" end="368.30" ego="bg_r_S_in_W_out.9" foe="bg_r_W_in_N_out.8">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="333.00" position="-2.19,-0.81" type="11" value="0.79" speed="12.29"/>
        <PET time="361.03" position="-4.82,-0.73" type="17" value="1.45" speed="13.01"/>
    </conflict>
    <conflict begin="330.00" end="346.30" ego="bg_r_W_in_N_out.8" foe="bg_r_N_in_E_out.9">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="332.30" position="-0.73,4.82" type="10" value="3.41" speed="1.43"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="331.90" end="364.90" ego="bg_r_W_in_N_out.8" foe="bg_r_S_in_W_out.9">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="333.00" position="-2.19,-0.81" type="10" value="0.79" speed="1.38"/>
        <PET time="361.03" position="-4.82,-0.73" type="17" value="1.45" speed="6.84"/>
    </conflict>
    <conflict begin="367.00" end="379.90" ego="bg_r_S_in_W_out.10" foe="bg_r_E_in_S_out.10">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="367.00" position="0.81,-2.19" type="10" value="3.11" speed="14.27"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="367.40" end="380.40" ego="bg_r_E_in_W_out.10" foe="bg_r_N_in_S_out.10">
        <minTTC time="371.60" position="-4.35,1.75" type="11" value="5.99" speed="4.52"/>
        <maxDRAC time="367.40" position="-5.25,2.65" type="10" value="3.11" speed="12.39"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="367.00" end="380.40" ego="bg_r_S_in_W_out.10" foe="bg_r_N_in_S_out.10">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="367.30" position="-5.25,1.87" type="10" value="3.30" speed="14.28"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="366.50" end="380.40" ego="bg_r_W_in_N_out.10" foe="bg_r_N_in_S_out.10">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="367.30" position="-5.25,0.18" type="10" value="3.12" speed="13.00"/>
        <PET time="378.15" position="-6.24,-1.11" type="17" value="3.32" speed="6.62"/>
    </conflict>
    <conflict begin="366.70" end="379.90" ego="bg_r_N_in_E_out.10" foe="bg_r_E_in_S_out.10">
        <minTTC time="366.90" position="2.19,0.81" type="11" value="4.69" speed="12.50"/>
        <maxDRAC time="367.00" position="4.82,0.73" type="10" value="3.49" speed="12.53"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="365.70" end="379.90" ego="bg_r_E_in_S_out.10" foe="bg_r_S_in_N_out.10">
        <minTTC time="366.40" position="1.75,-3.60" type="10" value="3.09" speed="15.68"/>
        <maxDRAC time="367.10" position="3.65,0.10" type="11" value="3.07" speed="14.47"/>
        <PET time="375.81" position="1.75,-3.60" type="17" value="1.75" speed="13.00"/>
    </conflict>
    <conflict begin="366.70" end="382.50" ego="bg_r_E_in_S_out.10" foe="bg_r_N_in_E_out.10">
        <minTTC time="366.90" position="2.19,0.81" type="10" value="4.69" speed="15.34"/>
        <maxDRAC time="367.00" position="4.82,0.73" type="11" value="3.49" speed="14.92"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="367.00" end="382.50" ego="bg_r_E_in_S_out.10" foe="bg_r_S_in_W_out.10">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="367.00" position="0.81,-2.19" type="11" value="3.11" speed="14.92"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="367.40" end="382.50" ego="bg_r_E_in_W_out.10" foe="bg_r_S_in_N_out.10">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="367.50" position="1.75,0.85" type="10" value="3.01" speed="12.39"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="366.70" end="382.50" ego="bg_r_N_in_E_out.10" foe="bg_r_S_in_N_out.10">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="367.50" position="1.75,-1.10" type="10" value="3.20" speed="12.51"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="366.70" end="382.50" ego="bg_r_N_in_E_out.10" foe="bg_r_W_in_N_out.10">
        <minTTC time="369.40" position="-0.73,4.82" type="11" value="1.83" speed="12.20"/>
        <maxDRAC time="369.60" position="-0.73,4.82" type="11" value="3.18" speed="11.30"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="366.50" end="382.50" ego="bg_r_N_in_S_out.10" foe="bg_r_W_in_N_out.10">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="367.30" position="-5.25,0.18" type="11" value="3.12" speed="14.68"/>
        <PET time="378.15" position="-6.24,-1.11" type="17" value="3.32" speed="15.19"/>
    </conflict>
    <conflict begin="367.00" end="382.50" ego="bg_r_N_in_S_out.10" foe="bg_r_S_in_W_out.10">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="367.30" position="-5.25,1.87" type="11" value="3.30" speed="14.68"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="367.40" end="382.50" ego="bg_r_N_in_S_out.10" foe="bg_r_E_in_W_out.10">
        <minTTC time="371.60" position="-4.35,1.75" type="10" value="5.99" speed="2.12"/>
        <maxDRAC time="367.40" position="-5.25,2.65" type="11" value="3.11" speed="14.23"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="365.70" end="379.90" ego="bg_r_S_in_N_out.10" foe="bg_r_E_in_S_out.10">
        <minTTC time="366.40" position="1.75,-3.60" type="11" value="3.09" speed="14.93"/>
        <maxDRAC time="367.10" position="3.65,0.10" type="10" value="3.07" speed="14.81"/>
        <PET time="375.81" position="1.75,-3.60" type="17" value="1.75" speed="7.29"/>
    </conflict>
    <conflict begin="366.40" end="382.50" ego="bg_r_S_in_N_out.10" foe="bg_r_W_in_E_out.10">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="367.50" position="1.75,-6.15" type="11" value="3.76" speed="14.40"/>
        <PET time="378.16" position="0.85,-5.25" type="17" value="1.62" speed="11.47"/>
    </conflict>
    <conflict begin="366.70" end="382.50" ego="bg_r_S_in_N_out.10" foe="bg_r_N_in_E_out.10">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="367.50" position="1.75,-1.10" type="11" value="3.20" speed="14.40"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="367.40" end="382.50" ego="bg_r_S_in_N_out.10" foe="bg_r_E_in_W_out.10">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="367.50" position="1.75,0.85" type="11" value="3.01" speed="14.40"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="366.40" end="382.50" ego="bg_r_W_in_E_out.10" foe="bg_r_S_in_N_out.10">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="367.50" position="1.75,-6.15" type="10" value="3.76" speed="13.26"/>
        <PET time="378.16" position="0.85,-5.25" type="17" value="1.62" speed="8.30"/>
    </conflict>
    <conflict begin="366.70" end="382.50" ego="bg_r_W_in_N_out.10" foe="bg_r_N_in_E_out.10">
        <minTTC time="369.40" position="-0.73,4.82" type="10" value="1.83" speed="10.63"/>
        <maxDRAC time="369.60" position="-0.73,4.82" type="10" value="3.18" speed="10.47"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
</SSMLog>
