<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-20T01:04:05.544938+00:00 by Eclipse SUMO libsumo 1.28.0
<libsumoConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/libsumoConfiguration.xsd">

    <input>
        <net-file value="/work/main/networks/intersection.net.xml"/>
        <route-files value="/work/main/routes/intersection.rou.xml,/tmp/mach3-sumo-l1_u653x/intersection.background.rou.xml"/>
    </input>

    <output>
        <queue-output value="/work/main/evaluation/compare/intersection/mach3/sumo/seed4.queue.xml"/>
        <queue-output.aggregation value="60"/>
        <queue-output.percentile value="95"/>
        <tripinfo-output value="/work/main/evaluation/compare/intersection/mach3/sumo/seed4.tripinfo.xml"/>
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
        <device.ssm.file value="/work/main/evaluation/compare/intersection/mach3/sumo/seed4.ssm.xml"/>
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
    <conflict begin="43.60" end="59.90" ego="bg_r_S_in_W_out.1" foe="bg_r_W_in_E_out.1">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="44.20" position="-3.60,-1.75" type="10" value="3.26" speed="13.24"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="42.00" end="59.90" ego="av4" foe="bg_r_W_in_E_out.1">
        <minTTC time="43.90" position="3.03,-0.25" type="11" value="2.01" speed="2.04"/>
        <maxDRAC time="44.10" position="-1.12,-1.75" type="10" value="3.06" speed="1.89"/>
        <PET time="53.01" position="-1.12,-1.75" type="17" value="3.77" speed="8.30"/>
    </conflict>
    <conflict begin="42.00" end="55.30" ego="bg_r_W_in_E_out.1" foe="av4">
        <minTTC time="43.90" position="3.03,-0.25" type="10" value="2.01" speed="14.00"/>
        <maxDRAC time="44.10" position="-1.12,-1.75" type="11" value="3.06" speed="13.58"/>
        <PET time="53.01" position="-1.12,-1.75" type="17" value="3.77" speed="7.19"/>
    </conflict>
    <conflict begin="42.20" end="62.60" ego="bg_r_W_in_E_out.1" foe="bg_r_S_in_N_out.1">
        <minTTC time="44.00" position="1.75,-2.65" type="10" value="2.46" speed="13.99"/>
        <maxDRAC time="44.40" position="0.85,-1.75" type="11" value="2.57" speed="12.32"/>
        <PET time="55.73" position="1.75,-2.65" type="17" value="1.34" speed="12.24"/>
    </conflict>
    <conflict begin="43.60" end="63.70" ego="bg_r_W_in_E_out.1" foe="bg_r_S_in_W_out.1">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="44.20" position="-3.60,-1.75" type="11" value="3.26" speed="13.13"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="44.20" end="64.10" ego="bg_r_W_in_E_out.1" foe="av8">
        <minTTC time="53.70" position="5.25,-2.65" type="10" value="1.34" speed="6.21"/>
        <maxDRAC time="44.20" position="4.33,-1.75" type="11" value="2.24" speed="13.13"/>
        <PET time="55.03" position="5.25,-2.65" type="17" value="0.20" speed="13.98"/>
    </conflict>
    <conflict begin="42.20" end="59.90" ego="bg_r_S_in_N_out.1" foe="bg_r_W_in_E_out.1">
        <minTTC time="44.00" position="1.75,-2.65" type="11" value="2.46" speed="13.56"/>
        <maxDRAC time="44.40" position="0.85,-1.75" type="10" value="2.57" speed="13.43"/>
        <PET time="55.73" position="1.75,-2.65" type="17" value="1.34" speed="7.54"/>
    </conflict>
    <conflict begin="43.00" end="68.60" ego="bg_r_N_in_E_out.1" foe="bg_r_E_in_S_out.1">
        <minTTC time="43.60" position="4.82,0.73" type="10" value="3.00" speed="12.07"/>
        <maxDRAC time="43.20" position="4.82,0.73" type="10" value="2.09" speed="12.02"/>
        <PET time="61.52" position="4.82,0.73" type="17" value="1.45" speed="12.14"/>
    </conflict>
    <conflict begin="43.60" end="68.60" ego="bg_r_S_in_W_out.1" foe="bg_r_E_in_S_out.1">
        <minTTC time="55.80" position="0.81,-2.19" type="10" value="7756.09" speed="4.11"/>
        <maxDRAC time="44.10" position="0.81,-2.19" type="10" value="1.60" speed="13.04"/>
        <PET time="64.77" position="0.73,-4.82" type="17" value="1.47" speed="7.10"/>
    </conflict>
    <conflict begin="44.20" end="59.90" ego="av8" foe="bg_r_W_in_E_out.1">
        <minTTC time="53.70" position="5.25,-2.65" type="11" value="1.34" speed="4.37"/>
        <maxDRAC time="44.20" position="4.33,-1.75" type="10" value="2.24" speed="8.28"/>
        <PET time="55.03" position="5.25,-2.65" type="17" value="0.20" speed="4.87"/>
    </conflict>
    <conflict begin="43.00" end="65.40" ego="bg_r_E_in_S_out.1" foe="bg_r_N_in_E_out.1">
        <minTTC time="43.60" position="4.82,0.73" type="11" value="3.00" speed="12.06"/>
        <maxDRAC time="43.20" position="4.82,0.73" type="11" value="2.09" speed="13.15"/>
        <PET time="61.52" position="4.82,0.73" type="17" value="1.45" speed="7.15"/>
    </conflict>
    <conflict begin="43.60" end="71.90" ego="bg_r_E_in_S_out.1" foe="bg_r_S_in_W_out.1">
        <minTTC time="55.80" position="0.81,-2.19" type="11" value="7756.09" speed="0.00"/>
        <maxDRAC time="44.10" position="0.81,-2.19" type="11" value="1.60" speed="10.67"/>
        <PET time="64.77" position="0.73,-4.82" type="17" value="1.47" speed="13.28"/>
    </conflict>
    <conflict begin="77.00" end="87.60" ego="av13" foe="bg_r_N_in_E_out.2">
        <minTTC time="78.30" position="2.17,0.83" type="12" value="2.83" speed="4.16"/>
        <maxDRAC time="78.90" position="2.17,0.83" type="12" value="3.16" speed="4.63"/>
        <PET time="85.57" position="2.17,0.83" type="17" value="6.14" speed="8.30"/>
    </conflict>
    <conflict begin="80.50" end="94.30" ego="bg_r_S_in_W_out.2" foe="bg_r_W_in_E_out.2">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="80.50" position="-3.60,-1.75" type="10" value="3.03" speed="11.68"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="77.30" end="85.70" ego="bg_r_N_in_E_out.2" foe="av13">
        <minTTC time="78.30" position="2.17,0.83" type="13" value="2.83" speed="15.90"/>
        <maxDRAC time="78.90" position="2.17,0.83" type="13" value="3.16" speed="14.99"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="79.00" end="96.10" ego="bg_r_N_in_E_out.2" foe="bg_r_S_in_N_out.2">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="79.10" position="0.25,3.03" type="11" value="3.18" speed="14.09"/>
        <PET time="90.44" position="1.75,-1.10" type="17" value="4.32" speed="15.94"/>
    </conflict>
    <conflict begin="79.30" end="94.60" ego="bg_r_N_in_E_out.2" foe="bg_r_W_in_N_out.2">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="79.30" position="-0.73,4.82" type="11" value="3.25" speed="13.19"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="79.50" end="96.10" ego="bg_r_N_in_E_out.2" foe="bg_r_E_in_W_out.2">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="79.50" position="-1.11,6.24" type="11" value="3.20" speed="12.29"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="79.00" end="97.00" ego="bg_r_W_in_E_out.2" foe="bg_r_S_in_N_out.2">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="80.00" position="0.85,-1.75" type="11" value="2.88" speed="13.72"/>
        <PET time="90.18" position="1.75,-2.65" type="17" value="1.27" speed="13.06"/>
    </conflict>
    <conflict begin="80.50" end="97.90" ego="bg_r_W_in_E_out.2" foe="bg_r_S_in_W_out.2">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="80.50" position="-3.60,-1.75" type="11" value="3.03" speed="11.47"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="79.00" end="91.80" ego="bg_r_S_in_N_out.2" foe="bg_r_N_in_E_out.2">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="79.10" position="0.25,3.03" type="10" value="3.18" speed="12.05"/>
        <PET time="90.44" position="1.75,-1.10" type="17" value="4.32" speed="8.11"/>
    </conflict>
    <conflict begin="79.00" end="94.30" ego="bg_r_S_in_N_out.2" foe="bg_r_W_in_E_out.2">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="80.00" position="0.85,-1.75" type="10" value="2.88" speed="12.14"/>
        <PET time="90.18" position="1.75,-2.65" type="17" value="1.27" speed="7.64"/>
    </conflict>
    <conflict begin="79.30" end="91.80" ego="bg_r_W_in_N_out.2" foe="bg_r_N_in_E_out.2">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="79.30" position="-0.73,4.82" type="10" value="3.25" speed="13.56"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="79.50" end="91.80" ego="bg_r_E_in_W_out.2" foe="bg_r_N_in_E_out.2">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="79.50" position="-1.11,6.24" type="10" value="3.20" speed="13.13"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="114.00" end="131.00" ego="bg_r_W_in_E_out.3" foe="bg_r_E_in_S_out.3">
        <minTTC time="114.70" position="3.03,-0.25" type="10" value="3.46" speed="14.78"/>
        <maxDRAC time="115.50" position="-1.10,-1.75" type="11" value="3.20" speed="14.42"/>
        <PET time="124.23" position="3.03,-0.25" type="17" value="1.61" speed="13.26"/>
    </conflict>
    <conflict begin="114.00" end="128.30" ego="bg_r_E_in_S_out.3" foe="bg_r_W_in_E_out.3">
        <minTTC time="114.70" position="3.03,-0.25" type="11" value="3.46" speed="13.98"/>
        <maxDRAC time="115.50" position="-1.10,-1.75" type="10" value="3.20" speed="12.31"/>
        <PET time="124.23" position="3.03,-0.25" type="17" value="1.61" speed="7.55"/>
    </conflict>
    <conflict begin="114.60" end="133.50" ego="av20" foe="bg_r_S_in_N_out.3">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="117.20" position="1.75,-6.18" type="10" value="3.30" speed="3.22"/>
        <PET time="126.37" position="1.75,-6.18" type="17" value="5.07" speed="8.30"/>
    </conflict>
    <conflict begin="114.60" end="126.90" ego="bg_r_S_in_N_out.3" foe="av20">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="117.20" position="1.75,-6.18" type="11" value="3.30" speed="11.93"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="115.40" end="137.50" ego="av25" foe="av24">
        <minTTC time="128.50" position="0.21,5.25" type="11" value="2.32" speed="0.55"/>
        <maxDRAC time="121.00" position="-1.12,6.27" type="10" value="1.01" speed="5.26"/>
        <PET time="133.07" position="-1.12,6.27" type="17" value="1.35" speed="8.30"/>
    </conflict>
    <conflict begin="115.30" end="143.80" ego="bg_r_S_in_N_out.3" foe="av24">
        <minTTC time="128.00" position="0.25,3.03" type="10" value="3.62" speed="2.56"/>
        <maxDRAC time="117.10" position="1.75,-1.12" type="11" value="2.61" speed="12.36"/>
        <PET time="134.47" position="0.25,3.03" type="17" value="0.98" speed="9.20"/>
    </conflict>
    <conflict begin="115.30" end="139.50" ego="av24" foe="bg_r_S_in_N_out.3">
        <minTTC time="128.00" position="0.25,3.03" type="11" value="3.62" speed="1.98"/>
        <maxDRAC time="117.10" position="1.75,-1.12" type="10" value="2.61" speed="8.25"/>
        <PET time="134.47" position="0.25,3.03" type="17" value="0.98" speed="6.00"/>
    </conflict>
    <conflict begin="115.40" end="137.50" ego="av24" foe="av25">
        <minTTC time="128.50" position="0.21,5.25" type="10" value="2.32" speed="1.76"/>
        <maxDRAC time="121.00" position="-1.12,6.27" type="11" value="1.01" speed="5.60"/>
        <PET time="133.07" position="-1.12,6.27" type="17" value="1.35" speed="4.30"/>
    </conflict>
    <conflict begin="129.10" end="168.10" ego="av32" foe="av30">
        <minTTC time="159.60" position="-5.25,1.90" type="11" value="2.96" speed="1.06"/>
        <maxDRAC time="131.10" position="-5.25,1.90" type="11" value="0.68" speed="7.84"/>
        <PET time="164.45" position="-5.25,1.90" type="17" value="1.48" speed="6.27"/>
    </conflict>
    <conflict begin="129.10" end="171.80" ego="av30" foe="av32">
        <minTTC time="159.60" position="-5.25,1.90" type="10" value="2.96" speed="1.19"/>
        <maxDRAC time="131.10" position="-5.25,1.90" type="10" value="0.68" speed="2.28"/>
        <PET time="164.45" position="-5.25,1.90" type="17" value="1.48" speed="8.29"/>
    </conflict>
    <conflict begin="150.90" end="172.00" ego="av31" foe="bg_r_E_in_W_out.4">
        <minTTC time="152.70" position="-0.10,3.65" type="11" value="2.32" speed="1.83"/>
        <maxDRAC time="153.30" position="3.62,1.75" type="10" value="3.29" speed="1.53"/>
        <PET time="165.66" position="3.62,1.75" type="17" value="6.51" speed="8.30"/>
    </conflict>
    <conflict begin="151.50" end="175.40" ego="bg_r_S_in_W_out.4" foe="bg_r_W_in_E_out.4">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="152.10" position="-3.60,-1.75" type="10" value="3.30" speed="12.19"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="151.20" end="165.40" ego="bg_r_E_in_W_out.4" foe="av31">
        <minTTC time="152.70" position="-0.10,3.65" type="10" value="2.32" speed="14.86"/>
        <maxDRAC time="153.30" position="3.62,1.75" type="11" value="3.29" speed="13.01"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="151.20" end="173.90" ego="bg_r_E_in_W_out.4" foe="bg_r_N_in_E_out.4">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="153.50" position="3.60,1.75" type="11" value="3.15" speed="12.11"/>
        <PET time="171.16" position="-0.10,3.65" type="17" value="4.01" speed="11.18"/>
    </conflict>
    <conflict begin="150.00" end="171.80" ego="bg_r_W_in_E_out.4" foe="av32">
        <minTTC time="161.40" position="-6.17,-1.75" type="11" value="190.73" speed="0.02"/>
        <maxDRAC time="153.00" position="-6.18,-1.75" type="11" value="2.08" speed="9.64"/>
        <PET time="167.77" position="-6.17,-1.75" type="17" value="1.49" speed="6.56"/>
    </conflict>
    <conflict begin="150.00" end="175.40" ego="av32" foe="bg_r_W_in_E_out.4">
        <minTTC time="161.40" position="-6.17,-1.75" type="10" value="190.73" speed="0.56"/>
        <maxDRAC time="153.00" position="-6.18,-1.75" type="10" value="2.08" speed="3.02"/>
        <PET time="167.77" position="-6.17,-1.75" type="17" value="1.49" speed="8.30"/>
    </conflict>
    <conflict begin="151.50" end="179.00" ego="bg_r_W_in_E_out.4" foe="bg_r_S_in_W_out.4">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="152.10" position="-3.60,-1.75" type="11" value="3.30" speed="13.62"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="151.20" end="173.30" ego="bg_r_N_in_E_out.4" foe="bg_r_E_in_W_out.4">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="153.50" position="3.60,1.75" type="10" value="3.15" speed="5.49"/>
        <PET time="171.16" position="-0.10,3.65" type="17" value="4.01" speed="7.62"/>
    </conflict>
    <conflict begin="186.10" end="211.90" ego="bg_r_S_in_W_out.4" foe="bg_r_N_in_S_out.5">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <PET time="205.10" position="-5.25,1.87" type="17" value="1.32" speed="12.63"/>
    </conflict>
    <conflict begin="186.10" end="208.80" ego="bg_r_N_in_S_out.5" foe="bg_r_S_in_W_out.4">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <PET time="205.10" position="-5.25,1.87" type="17" value="1.32" speed="7.80"/>
    </conflict>
    <conflict begin="186.10" end="218.90" ego="bg_r_W_in_E_out.5" foe="av36">
        <minTTC time="210.90" position="0.10,-3.65" type="10" value="1.98" speed="2.96"/>
        <maxDRAC time="209.80" position="0.10,-3.65" type="10" value="0.44" speed="1.23"/>
        <PET time="213.97" position="0.10,-3.65" type="17" value="1.15" speed="12.55"/>
    </conflict>
    <conflict begin="186.10" end="218.90" ego="av36" foe="bg_r_W_in_E_out.5">
        <minTTC time="210.90" position="0.10,-3.65" type="11" value="1.98" speed="0.67"/>
        <maxDRAC time="209.80" position="0.10,-3.65" type="11" value="0.44" speed="2.31"/>
        <PET time="213.97" position="0.10,-3.65" type="17" value="1.15" speed="4.52"/>
    </conflict>
    <conflict begin="197.10" end="240.10" ego="av58" foe="av44">
        <minTTC time="227.70" position="-4.28,0.45" type="10" value="4.16" speed="1.19"/>
        <maxDRAC time="227.70" position="-4.28,0.45" type="10" value="0.24" speed="1.19"/>
        <PET time="231.37" position="-4.28,0.45" type="17" value="1.34" speed="8.27"/>
    </conflict>
    <conflict begin="222.00" end="240.20" ego="av54" foe="bg_r_N_in_E_out.6">
        <minTTC time="224.10" position="-0.81,2.19" type="11" value="2.86" speed="1.27"/>
        <maxDRAC time="224.70" position="-0.73,4.85" type="10" value="3.39" speed="0.84"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="197.10" end="236.10" ego="av44" foe="av58">
        <minTTC time="227.70" position="-4.28,0.45" type="11" value="4.16" speed="2.16"/>
        <maxDRAC time="227.70" position="-4.28,0.45" type="11" value="0.24" speed="2.16"/>
        <PET time="231.37" position="-4.28,0.45" type="17" value="1.34" speed="2.61"/>
    </conflict>
    <conflict begin="203.00" end="248.10" ego="bg_r_W_in_N_out.5" foe="av61">
        <minTTC time="235.30" position="0.45,4.28" type="11" value="6.21" speed="1.74"/>
        <maxDRAC time="235.40" position="1.87,5.25" type="10" value="0.25" speed="1.98"/>
        <PET time="240.15" position="1.87,5.25" type="17" value="1.47" speed="14.88"/>
    </conflict>
    <conflict begin="203.00" end="243.70" ego="av61" foe="bg_r_W_in_N_out.5">
        <minTTC time="235.30" position="0.45,4.28" type="10" value="6.21" speed="1.79"/>
        <maxDRAC time="235.40" position="1.87,5.25" type="11" value="0.25" speed="1.43"/>
        <PET time="240.15" position="1.87,5.25" type="17" value="1.47" speed="5.44"/>
    </conflict>
    <conflict begin="222.20" end="247.70" ego="bg_r_W_in_E_out.6" foe="av41">
        <minTTC time="241.90" position="-1.90,-5.25" type="13" value="4.50" speed="1.70"/>
        <maxDRAC time="241.90" position="-1.90,-5.25" type="13" value="0.19" speed="1.70"/>
        <PET time="243.98" position="-1.90,-5.25" type="17" value="1.50" speed="7.78"/>
    </conflict>
    <conflict begin="222.20" end="250.80" ego="av41" foe="bg_r_W_in_E_out.6">
        <minTTC time="241.90" position="-1.90,-5.25" type="12" value="4.50" speed="3.69"/>
        <maxDRAC time="241.90" position="-1.90,-5.25" type="12" value="0.19" speed="3.69"/>
        <PET time="243.98" position="-1.90,-5.25" type="17" value="1.50" speed="8.28"/>
    </conflict>
    <conflict begin="222.30" end="233.60" ego="bg_r_N_in_E_out.6" foe="av54">
        <minTTC time="224.10" position="-0.81,2.19" type="10" value="2.86" speed="13.43"/>
        <maxDRAC time="224.70" position="-0.73,4.85" type="11" value="3.39" speed="12.69"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="252.70" end="277.00" ego="av74" foe="av72">
        <minTTC time="261.70" position="-5.25,-4.32" type="11" value="2.71" speed="4.54"/>
        <maxDRAC time="253.00" position="-6.18,-5.25" type="10" value="0.98" speed="8.28"/>
        <PET time="267.46" position="-6.17,-5.25" type="17" value="1.03" speed="8.23"/>
    </conflict>
    <conflict begin="252.70" end="271.50" ego="av72" foe="av74">
        <minTTC time="261.70" position="-5.25,-4.32" type="10" value="2.71" speed="0.99"/>
        <maxDRAC time="253.00" position="-6.18,-5.25" type="11" value="0.98" speed="5.96"/>
        <PET time="267.46" position="-6.17,-5.25" type="17" value="1.03" speed="3.34"/>
    </conflict>
    <conflict begin="257.90" end="284.40" ego="bg_r_N_in_E_out.7" foe="bg_r_E_in_S_out.5">
        <minTTC time="259.90" position="4.82,0.73" type="10" value="5.48" speed="13.97"/>
        <maxDRAC time="260.30" position="2.19,0.81" type="11" value="2.56" speed="12.19"/>
        <PET time="277.18" position="4.82,0.73" type="17" value="1.42" speed="13.42"/>
    </conflict>
    <conflict begin="258.60" end="287.00" ego="bg_r_E_in_W_out.6" foe="bg_r_N_in_S_out.7">
        <minTTC time="262.50" position="-4.35,5.25" type="11" value="3.98" speed="4.39"/>
        <maxDRAC time="262.20" position="-5.25,6.15" type="10" value="1.37" speed="3.92"/>
        <PET time="279.36" position="-5.25,6.15" type="17" value="1.41" speed="13.30"/>
    </conflict>
    <conflict begin="257.90" end="281.10" ego="bg_r_E_in_S_out.5" foe="bg_r_N_in_E_out.7">
        <minTTC time="259.90" position="4.82,0.73" type="11" value="5.48" speed="2.53"/>
        <maxDRAC time="260.30" position="2.19,0.81" type="10" value="2.56" speed="3.31"/>
        <PET time="277.18" position="4.82,0.73" type="17" value="1.42" speed="6.93"/>
    </conflict>
    <conflict begin="258.60" end="283.00" ego="bg_r_N_in_S_out.7" foe="bg_r_E_in_W_out.6">
        <minTTC time="262.50" position="-4.35,5.25" type="10" value="3.98" speed="6.96"/>
        <maxDRAC time="262.20" position="-5.25,6.15" type="11" value="1.37" speed="7.28"/>
        <PET time="279.36" position="-5.25,6.15" type="17" value="1.41" speed="6.54"/>
    </conflict>
    <conflict begin="258.60" end="291.20" ego="bg_r_N_in_S_out.7" foe="bg_r_W_in_E_out.7">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="258.60" position="-6.15,-5.25" type="10" value="1.92" speed="12.80"/>
        <PET time="283.49" position="-6.15,-5.25" type="17" value="1.48" speed="12.75"/>
    </conflict>
    <conflict begin="258.20" end="294.80" ego="bg_r_W_in_E_out.7" foe="bg_r_S_in_N_out.7">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="258.40" position="0.85,-5.25" type="11" value="1.05" speed="13.34"/>
        <PET time="287.21" position="1.75,-6.15" type="17" value="1.46" speed="13.32"/>
    </conflict>
    <conflict begin="258.60" end="287.00" ego="bg_r_W_in_E_out.7" foe="bg_r_N_in_S_out.7">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="258.60" position="-6.15,-5.25" type="11" value="1.92" speed="12.65"/>
        <PET time="283.49" position="-6.15,-5.25" type="17" value="1.48" speed="6.34"/>
    </conflict>
    <conflict begin="258.20" end="291.20" ego="bg_r_S_in_N_out.7" foe="bg_r_W_in_E_out.7">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="258.40" position="0.85,-5.25" type="10" value="1.05" speed="13.58"/>
        <PET time="287.21" position="1.75,-6.15" type="17" value="1.46" speed="6.67"/>
    </conflict>
    <conflict begin="273.50" end="300.90" ego="av78" foe="bg_r_S_in_W_out.7">
        <minTTC time="287.30" position="-5.25,1.87" type="11" value="6.63" speed="2.28"/>
        <maxDRAC time="288.10" position="-4.28,0.45" type="10" value="0.49" speed="2.16"/>
        <PET time="294.95" position="-4.28,0.45" type="17" value="1.46" speed="8.29"/>
    </conflict>
    <conflict begin="273.50" end="299.50" ego="bg_r_S_in_W_out.7" foe="av78">
        <minTTC time="287.30" position="-5.25,1.87" type="10" value="6.63" speed="2.88"/>
        <maxDRAC time="288.10" position="-4.28,0.45" type="11" value="0.49" speed="3.91"/>
        <PET time="294.95" position="-4.28,0.45" type="17" value="1.46" speed="8.14"/>
    </conflict>
    <conflict begin="289.00" end="311.00" ego="av84" foe="av75">
        <minTTC time="292.70" position="0.45,4.28" type="10" value="11.43" speed="7.35"/>
        <maxDRAC time="292.60" position="1.90,5.25" type="11" value="0.63" speed="7.58"/>
        <PET time="304.68" position="0.45,4.28" type="17" value="1.35" speed="7.91"/>
    </conflict>
    <conflict begin="289.00" end="315.20" ego="av84" foe="av83">
        <minTTC time="302.10" position="-5.25,6.17" type="10" value="3.04" speed="2.88"/>
        <maxDRAC time="295.00" position="-5.25,6.18" type="10" value="0.60" speed="4.15"/>
        <PET time="305.75" position="-5.25,6.17" type="17" value="1.39" speed="8.28"/>
    </conflict>
    <conflict begin="289.00" end="309.50" ego="av75" foe="av84">
        <minTTC time="292.70" position="0.45,4.28" type="11" value="11.43" speed="1.13"/>
        <maxDRAC time="292.60" position="1.90,5.25" type="10" value="0.63" speed="1.01"/>
        <PET time="304.68" position="0.45,4.28" type="17" value="1.35" speed="7.15"/>
    </conflict>
    <conflict begin="294.80" end="315.00" ego="av84" foe="bg_r_N_in_E_out.8">
        <minTTC time="296.50" position="0.18,5.25" type="11" value="3.04" speed="3.80"/>
        <maxDRAC time="297.60" position="-1.12,6.27" type="10" value="3.27" speed="3.09"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="292.30" end="315.20" ego="av88" foe="av83">
        <minTTC time="307.70" position="-6.17,-5.25" type="11" value="2.27" speed="1.77"/>
        <maxDRAC time="293.90" position="-6.17,-5.25" type="11" value="0.63" speed="7.48"/>
        <PET time="311.18" position="-6.17,-5.25" type="17" value="1.10" speed="4.35"/>
    </conflict>
    <conflict begin="289.00" end="309.50" ego="av83" foe="av84">
        <minTTC time="302.10" position="-5.25,6.17" type="11" value="3.04" speed="1.86"/>
        <maxDRAC time="295.00" position="-5.25,6.18" type="11" value="0.60" speed="4.99"/>
        <PET time="305.75" position="-5.25,6.17" type="17" value="1.39" speed="3.84"/>
    </conflict>
    <conflict begin="292.30" end="319.70" ego="av83" foe="av88">
        <minTTC time="307.70" position="-6.17,-5.25" type="10" value="2.27" speed="3.11"/>
        <maxDRAC time="293.90" position="-6.17,-5.25" type="10" value="0.63" speed="2.71"/>
        <PET time="311.18" position="-6.17,-5.25" type="17" value="1.10" speed="8.30"/>
    </conflict>
    <conflict begin="294.80" end="309.50" ego="bg_r_N_in_E_out.8" foe="av84">
        <minTTC time="296.50" position="0.18,5.25" type="10" value="3.04" speed="12.38"/>
        <maxDRAC time="297.60" position="-1.12,6.27" type="11" value="3.27" speed="11.92"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="330.00" end="342.80" ego="bg_r_N_in_E_out.9" foe="av91">
        <minTTC time="330.10" position="0.18,5.25" type="10" value="4.18" speed="13.99"/>
        <maxDRAC time="332.60" position="-1.12,6.27" type="11" value="3.48" speed="11.56"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="329.80" end="348.50" ego="av91" foe="bg_r_N_in_E_out.9">
        <minTTC time="330.10" position="0.18,5.25" type="11" value="4.18" speed="2.38"/>
        <maxDRAC time="332.60" position="-1.12,6.27" type="10" value="3.48" speed="1.47"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="295.50" end="390.30" ego="bg_r_W_in_E_out.8" foe="bg_r_E_in_S_out.8">
        <minTTC time="300.70" position="3.03,-0.25" type="10" value="24.72" speed="1.81"/>
        <maxDRAC time="297.50" position="-1.10,-1.75" type="11" value="0.36" speed="6.02"/>
        <PET time="386.47" position="-1.87,-5.25" type="17" value="1.25" speed="7.86"/>
    </conflict>
    <conflict begin="295.50" end="393.20" ego="bg_r_E_in_S_out.8" foe="bg_r_W_in_E_out.8">
        <minTTC time="300.70" position="3.03,-0.25" type="11" value="24.72" speed="1.71"/>
        <maxDRAC time="297.50" position="-1.10,-1.75" type="10" value="0.36" speed="2.29"/>
        <PET time="386.47" position="-1.87,-5.25" type="17" value="1.25" speed="12.95"/>
    </conflict>
</SSMLog>
