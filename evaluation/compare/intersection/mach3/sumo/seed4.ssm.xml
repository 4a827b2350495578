<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-17T09:43:05.032577+00:00 by Eclipse SUMO libsumo 1.28.0
<libsumoConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/libsumoConfiguration.xsd">

    <input>
        <net-file value="/tmp/wtcmp/networks/intersection.net.xml"/>
        <route-files value="/tmp/wtcmp/routes/intersection.rou.xml,/tmp/mach3-sumo-27zuxwhl/intersection.background.rou.xml"/>
    </input>

    <output>
        <queue-output value="/tmp/wtcmp/evaluation/compare/intersection/mach3/sumo/seed4.queue.xml"/>
        <queue-output.aggregation value="60"/>
        <queue-output.percentile value="95"/>
        <tripinfo-output value="/tmp/wtcmp/evaluation/compare/intersection/mach3/sumo/seed4.tripinfo.xml"/>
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
        <device.ssm.file value="/tmp/wtcmp/evaluation/compare/intersection/mach3/sumo/seed4.ssm.xml"/>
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
    <conflict begin="43.60" end="59.80" ego="bg_r_S_in_W_out.1" foe="bg_r_W_in_E_out.1">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="44.20" position="-3.60,-1.75" type="10" value="3.26" speed="13.24"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="42.00" end="51.90" ego="bg_r_W_in_E_out.1" foe="av3">
        <minTTC time="43.80" position="-6.18,-1.75" type="11" value="2.09" speed="13.99"/>
        <maxDRAC time="44.50" position="-6.18,-1.75" type="11" value="3.48" speed="11.87"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="42.00" end="58.50" ego="bg_r_W_in_E_out.1" foe="av6">
        <minTTC time="44.00" position="4.33,-1.75" type="11" value="2.64" speed="13.99"/>
        <maxDRAC time="44.50" position="4.32,-1.75" type="11" value="2.31" speed="11.87"/>
        <PET time="53.89" position="4.32,-1.75" type="17" value="1.50" speed="8.45"/>
    </conflict>
    <conflict begin="41.90" end="58.60" ego="av3" foe="bg_r_W_in_E_out.1">
        <minTTC time="43.80" position="-6.18,-1.75" type="10" value="2.09" speed="2.77"/>
        <maxDRAC time="44.50" position="-6.18,-1.75" type="10" value="3.48" speed="1.85"/>
        <PET time="51.72" position="-6.17,-1.75" type="17" value="5.49" speed="8.29"/>
    </conflict>
    <conflict begin="42.20" end="56.40" ego="av4" foe="bg_r_S_in_N_out.1">
        <minTTC time="44.40" position="1.75,-3.62" type="10" value="2.01" speed="1.94"/>
        <maxDRAC time="44.50" position="1.75,-3.62" type="10" value="3.24" speed="1.92"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="42.20" end="62.60" ego="bg_r_W_in_E_out.1" foe="bg_r_S_in_N_out.1">
        <minTTC time="44.00" position="1.75,-2.65" type="10" value="2.46" speed="13.99"/>
        <maxDRAC time="44.40" position="0.85,-1.75" type="11" value="2.57" speed="12.32"/>
        <PET time="55.68" position="1.75,-2.65" type="17" value="1.33" speed="12.32"/>
    </conflict>
    <conflict begin="43.60" end="63.60" ego="bg_r_W_in_E_out.1" foe="bg_r_S_in_W_out.1">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="44.20" position="-3.60,-1.75" type="11" value="3.26" speed="13.13"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="44.20" end="63.70" ego="bg_r_W_in_E_out.1" foe="av8">
        <minTTC time="53.20" position="5.25,-2.65" type="10" value="2.02" speed="5.47"/>
        <maxDRAC time="44.20" position="4.33,-1.75" type="11" value="2.24" speed="13.13"/>
        <PET time="54.97" position="5.25,-2.65" type="17" value="0.18" speed="13.88"/>
    </conflict>
    <conflict begin="42.20" end="54.70" ego="bg_r_S_in_N_out.1" foe="av4">
        <minTTC time="44.40" position="1.75,-3.62" type="11" value="2.01" speed="13.43"/>
        <maxDRAC time="44.50" position="1.75,-3.62" type="11" value="3.24" speed="12.98"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="42.20" end="62.60" ego="bg_r_S_in_N_out.1" foe="bg_r_E_in_S_out.1">
        <minTTC time="43.00" position="1.75,-3.60" type="11" value="3.38" speed="13.63"/>
        <maxDRAC time="44.90" position="1.75,-3.60" type="11" value="3.00" speed="11.21"/>
        <PET time="60.16" position="3.65,0.10" type="17" value="3.57" speed="13.61"/>
    </conflict>
    <conflict begin="42.20" end="59.80" ego="bg_r_S_in_N_out.1" foe="bg_r_W_in_E_out.1">
        <minTTC time="44.00" position="1.75,-2.65" type="11" value="2.46" speed="13.56"/>
        <maxDRAC time="44.40" position="0.85,-1.75" type="10" value="2.57" speed="13.43"/>
        <PET time="55.68" position="1.75,-2.65" type="17" value="1.33" speed="7.61"/>
    </conflict>
    <conflict begin="42.20" end="62.60" ego="bg_r_E_in_S_out.1" foe="bg_r_S_in_N_out.1">
        <minTTC time="43.00" position="1.75,-3.60" type="10" value="3.38" speed="13.80"/>
        <maxDRAC time="44.90" position="1.75,-3.60" type="10" value="3.00" speed="8.66"/>
        <PET time="60.16" position="3.65,0.10" type="17" value="3.57" speed="7.32"/>
    </conflict>
    <conflict begin="42.00" end="58.50" ego="av6" foe="bg_r_W_in_E_out.1">
        <minTTC time="44.00" position="4.33,-1.75" type="10" value="2.64" speed="6.39"/>
        <maxDRAC time="44.50" position="4.32,-1.75" type="10" value="2.31" speed="5.39"/>
        <PET time="53.89" position="4.32,-1.75" type="17" value="1.50" speed="8.30"/>
    </conflict>
    <conflict begin="44.20" end="59.80" ego="av8" foe="bg_r_W_in_E_out.1">
        <minTTC time="53.20" position="5.25,-2.65" type="11" value="2.02" speed="3.79"/>
        <maxDRAC time="44.20" position="4.33,-1.75" type="10" value="2.24" speed="8.28"/>
        <PET time="54.97" position="5.25,-2.65" type="17" value="0.18" speed="4.92"/>
    </conflict>
    <conflict begin="44.60" end="81.20" ego="bg_r_N_in_S_out.1" foe="bg_r_E_in_W_out.1">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="46.10" position="-1.75,2.65" type="11" value="1.55" speed="11.14"/>
        <PET time="77.09" position="-1.75,2.65" type="17" value="1.31" speed="7.30"/>
    </conflict>
    <conflict begin="44.60" end="84.10" ego="bg_r_E_in_W_out.1" foe="bg_r_N_in_S_out.1">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="46.10" position="-1.75,2.65" type="10" value="1.55" speed="7.50"/>
        <PET time="77.09" position="-1.75,2.65" type="17" value="1.31" speed="13.24"/>
    </conflict>
    <conflict begin="77.20" end="88.30" ego="av13" foe="bg_r_N_in_E_out.2">
        <minTTC time="78.70" position="2.17,0.83" type="10" value="2.43" speed="1.60"/>
        <maxDRAC time="78.80" position="2.17,0.83" type="10" value="3.17" speed="1.78"/>
        <PET time="85.52" position="2.17,0.83" type="17" value="3.59" speed="8.30"/>
    </conflict>
    <conflict begin="78.60" end="91.60" ego="av13" foe="bg_r_S_in_N_out.2">
        <minTTC time="81.80" position="1.75,-3.62" type="12" value="1.93" speed="3.78"/>
        <maxDRAC time="81.80" position="1.75,-3.62" type="12" value="3.08" speed="3.78"/>
        <PET time="89.96" position="1.75,-3.62" type="17" value="7.81" speed="8.30"/>
    </conflict>
    <conflict begin="77.30" end="88.30" ego="bg_r_N_in_E_out.2" foe="av13">
        <minTTC time="78.70" position="2.17,0.83" type="11" value="2.43" speed="15.89"/>
        <maxDRAC time="78.80" position="2.17,0.83" type="11" value="3.17" speed="15.44"/>
        <PET time="85.52" position="2.17,0.83" type="17" value="3.59" speed="8.26"/>
    </conflict>
    <conflict begin="79.00" end="96.00" ego="bg_r_N_in_E_out.2" foe="bg_r_S_in_N_out.2">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="79.10" position="0.25,3.03" type="11" value="3.18" speed="14.09"/>
        <PET time="90.41" position="1.75,-1.10" type="17" value="4.35" speed="15.85"/>
    </conflict>
    <conflict begin="79.30" end="94.60" ego="bg_r_N_in_E_out.2" foe="bg_r_W_in_N_out.2">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="79.30" position="-0.73,4.82" type="11" value="3.27" speed="13.19"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="79.50" end="96.00" ego="bg_r_N_in_E_out.2" foe="bg_r_E_in_W_out.2">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="79.50" position="-1.11,6.24" type="11" value="3.20" speed="12.29"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="79.00" end="97.00" ego="bg_r_W_in_E_out.2" foe="bg_r_S_in_N_out.2">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="80.00" position="0.85,-1.75" type="11" value="2.91" speed="13.72"/>
        <PET time="90.14" position="1.75,-2.65" type="17" value="1.26" speed="13.24"/>
    </conflict>
    <conflict begin="79.00" end="88.30" ego="bg_r_S_in_N_out.2" foe="av13">
        <minTTC time="81.80" position="1.75,-3.62" type="13" value="1.93" speed="11.87"/>
        <maxDRAC time="81.80" position="1.75,-3.62" type="13" value="3.08" speed="11.87"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="79.00" end="91.80" ego="bg_r_S_in_N_out.2" foe="bg_r_N_in_E_out.2">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="79.10" position="0.25,3.03" type="10" value="3.18" speed="12.07"/>
        <PET time="90.41" position="1.75,-1.10" type="17" value="4.35" speed="8.13"/>
    </conflict>
    <conflict begin="79.00" end="94.30" ego="bg_r_S_in_N_out.2" foe="bg_r_W_in_E_out.2">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="80.00" position="0.85,-1.75" type="10" value="2.91" speed="12.10"/>
        <PET time="90.14" position="1.75,-2.65" type="17" value="1.26" speed="7.78"/>
    </conflict>
    <conflict begin="79.30" end="91.80" ego="bg_r_W_in_N_out.2" foe="bg_r_N_in_E_out.2">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="79.30" position="-0.73,4.82" type="10" value="3.27" speed="13.58"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="79.50" end="91.80" ego="bg_r_E_in_W_out.2" foe="bg_r_N_in_E_out.2">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="79.50" position="-1.11,6.24" type="10" value="3.20" speed="13.13"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="114.00" end="131.00" ego="bg_r_W_in_E_out.3" foe="bg_r_E_in_S_out.3">
        <minTTC time="114.60" position="3.03,-0.25" type="10" value="3.53" speed="14.82"/>
        <maxDRAC time="115.70" position="-1.10,-1.75" type="11" value="3.08" speed="13.53"/>
        <PET time="124.25" position="3.03,-0.25" type="17" value="1.61" speed="13.20"/>
    </conflict>
    <conflict begin="114.00" end="128.30" ego="bg_r_E_in_S_out.3" foe="bg_r_W_in_E_out.3">
        <minTTC time="114.60" position="3.03,-0.25" type="11" value="3.53" speed="14.07"/>
        <maxDRAC time="115.70" position="-1.10,-1.75" type="10" value="3.08" speed="12.14"/>
        <PET time="124.25" position="3.03,-0.25" type="17" value="1.61" speed="7.55"/>
    </conflict>
    <conflict begin="114.60" end="135.20" ego="av20" foe="bg_r_S_in_N_out.3">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="117.10" position="1.75,-6.18" type="10" value="3.46" speed="3.89"/>
        <PET time="126.35" position="1.75,-6.17" type="17" value="4.40" speed="8.30"/>
    </conflict>
    <conflict begin="114.60" end="128.10" ego="bg_r_S_in_N_out.3" foe="av20">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="117.10" position="1.75,-6.18" type="11" value="3.46" speed="12.42"/>
        <PET time="126.35" position="1.75,-6.17" type="17" value="4.40" speed="1.85"/>
    </conflict>
    <conflict begin="115.40" end="137.10" ego="av25" foe="av24">
        <minTTC time="130.40" position="-1.12,6.27" type="12" value="1.04" speed="3.85"/>
        <maxDRAC time="120.60" position="-1.12,6.27" type="10" value="1.11" speed="5.08"/>
        <PET time="132.53" position="-1.12,6.27" type="17" value="1.22" speed="8.30"/>
    </conflict>
    <conflict begin="115.40" end="137.10" ego="av25" foe="bg_r_S_in_N_out.3">
        <minTTC time="127.20" position="1.75,4.32" type="10" value="1.17" speed="0.86"/>
        <maxDRAC time="117.10" position="1.75,4.32" type="10" value="2.35" speed="8.26"/>
        <PET time="132.77" position="1.75,4.33" type="17" value="1.92" speed="8.30"/>
    </conflict>
    <conflict begin="115.30" end="141.70" ego="bg_r_S_in_N_out.3" foe="av24">
        <minTTC time="127.30" position="0.25,3.03" type="10" value="3.71" speed="4.98"/>
        <maxDRAC time="117.10" position="1.75,-1.12" type="11" value="2.63" speed="12.42"/>
        <PET time="134.20" position="0.25,3.03" type="17" value="1.09" speed="9.64"/>
    </conflict>
    <conflict begin="115.40" end="137.10" ego="bg_r_S_in_N_out.3" foe="av25">
        <minTTC time="127.20" position="1.75,4.32" type="11" value="1.17" speed="5.43"/>
        <maxDRAC time="117.10" position="1.75,4.32" type="11" value="2.35" speed="12.42"/>
        <PET time="132.77" position="1.75,4.33" type="17" value="1.92" speed="6.51"/>
    </conflict>
    <conflict begin="115.30" end="139.10" ego="av24" foe="bg_r_S_in_N_out.3">
        <minTTC time="127.30" position="0.25,3.03" type="11" value="3.71" speed="1.79"/>
        <maxDRAC time="117.10" position="1.75,-1.12" type="10" value="2.63" speed="8.25"/>
        <PET time="134.20" position="0.25,3.03" type="17" value="1.09" speed="6.74"/>
    </conflict>
    <conflict begin="115.40" end="137.10" ego="av24" foe="av25">
        <minTTC time="130.40" position="-1.12,6.27" type="13" value="1.04" speed="1.01"/>
        <maxDRAC time="120.60" position="-1.12,6.27" type="11" value="1.11" speed="5.99"/>
        <PET time="132.53" position="-1.12,6.27" type="17" value="1.22" speed="4.70"/>
    </conflict>
    <conflict begin="151.10" end="174.50" ego="av31" foe="bg_r_E_in_W_out.4">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="153.20" position="3.62,1.75" type="10" value="3.08" speed="2.04"/>
        <PET time="170.13" position="3.62,1.75" type="17" value="11.01" speed="8.30"/>
    </conflict>
    <conflict begin="150.10" end="182.20" ego="bg_r_S_in_N_out.4" foe="bg_r_N_in_E_out.4">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="150.20" position="0.25,3.03" type="10" value="1.59" speed="13.84"/>
        <PET time="178.46" position="5.25,-1.87" type="17" value="1.31" speed="7.84"/>
    </conflict>
    <conflict begin="150.10" end="185.20" ego="bg_r_N_in_E_out.4" foe="bg_r_S_in_N_out.4">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="150.20" position="0.25,3.03" type="11" value="1.59" speed="13.54"/>
        <PET time="178.46" position="5.25,-1.87" type="17" value="1.31" speed="13.47"/>
    </conflict>
    <conflict begin="151.10" end="179.50" ego="bg_r_N_in_E_out.4" foe="bg_r_E_in_W_out.4">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="153.30" position="3.60,1.75" type="10" value="3.22" speed="5.72"/>
        <PET time="175.39" position="-0.10,3.65" type="17" value="2.62" speed="7.67"/>
    </conflict>
    <conflict begin="151.10" end="167.10" ego="bg_r_E_in_W_out.4" foe="av31">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="153.20" position="3.62,1.75" type="11" value="3.08" speed="13.10"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="151.10" end="179.50" ego="bg_r_E_in_W_out.4" foe="bg_r_N_in_E_out.4">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="153.30" position="3.60,1.75" type="11" value="3.22" speed="12.65"/>
        <PET time="175.39" position="-0.10,3.65" type="17" value="2.62" speed="7.30"/>
    </conflict>
    <conflict begin="151.60" end="187.50" ego="bg_r_W_in_N_out.4" foe="bg_r_S_in_W_out.4">
        <minTTC time="178.20" position="-4.82,-0.73" type="11" value="223.37" speed="0.03"/>
        <maxDRAC time="153.90" position="-4.82,-0.73" type="11" value="1.24" speed="8.57"/>
        <PET time="183.56" position="-4.82,-0.73" type="17" value="1.48" speed="7.13"/>
    </conflict>
    <conflict begin="151.60" end="190.70" ego="bg_r_S_in_W_out.4" foe="bg_r_W_in_N_out.4">
        <minTTC time="178.20" position="-4.82,-0.73" type="10" value="223.37" speed="1.36"/>
        <maxDRAC time="153.90" position="-4.82,-0.73" type="10" value="1.24" speed="6.45"/>
        <PET time="183.56" position="-4.82,-0.73" type="17" value="1.48" speed="12.23"/>
    </conflict>
    <conflict begin="167.80" end="199.90" ego="av48" foe="av35">
        <minTTC time="187.30" position="-0.45,-4.28" type="12" value="1.29" speed="0.07"/>
        <maxDRAC time="186.90" position="-0.45,-4.28" type="12" value="0.83" speed="1.02"/>
        <PET time="192.83" position="-0.45,-4.28" type="17" value="0.61" speed="7.87"/>
    </conflict>
    <conflict begin="167.80" end="195.60" ego="av48" foe="av46">
        <minTTC time="188.70" position="-5.25,-4.32" type="12" value="0.96" speed="0.11"/>
        <maxDRAC time="188.70" position="-5.25,-4.32" type="12" value="1.68" speed="0.11"/>
        <PET time="189.46" position="-5.25,-4.32" type="17" value="0.31" speed="0.88"/>
    </conflict>
    <conflict begin="185.50" end="202.50" ego="av50" foe="bg_r_N_in_E_out.5">
        <minTTC time="187.70" position="-1.12,6.27" type="10" value="1.88" speed="3.14"/>
        <maxDRAC time="187.80" position="-1.12,6.27" type="10" value="3.74" speed="3.35"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="167.80" end="198.50" ego="av46" foe="av48">
        <minTTC time="188.70" position="-5.25,-4.32" type="13" value="0.96" speed="3.22"/>
        <maxDRAC time="188.70" position="-5.25,-4.32" type="13" value="1.68" speed="3.22"/>
        <PET time="189.46" position="-5.25,-4.32" type="17" value="0.31" speed="7.23"/>
    </conflict>
    <conflict begin="167.80" end="198.50" ego="av35" foe="av48">
        <minTTC time="187.30" position="-0.45,-4.28" type="13" value="1.29" speed="2.06"/>
        <maxDRAC time="186.90" position="-0.45,-4.28" type="13" value="0.83" speed="2.41"/>
        <PET time="192.83" position="-0.45,-4.28" type="17" value="0.61" speed="4.13"/>
    </conflict>
    <conflict begin="185.50" end="204.20" ego="av35" foe="bg_r_N_in_E_out.5">
        <minTTC time="187.70" position="2.17,0.83" type="12" value="2.34" speed="0.12"/>
        <maxDRAC time="187.60" position="2.17,0.83" type="12" value="3.03" speed="0.36"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="185.80" end="199.90" ego="bg_r_N_in_E_out.5" foe="av35">
        <minTTC time="187.70" position="2.17,0.83" type="13" value="2.34" speed="14.27"/>
        <maxDRAC time="187.60" position="2.17,0.83" type="13" value="3.03" speed="14.50"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="185.80" end="196.70" ego="bg_r_N_in_E_out.5" foe="av50">
        <minTTC time="187.70" position="-1.12,6.27" type="11" value="1.88" speed="14.27"/>
        <maxDRAC time="187.80" position="-1.12,6.27" type="11" value="3.74" speed="13.82"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="185.80" end="212.80" ego="bg_r_N_in_E_out.5" foe="av45">
        <minTTC time="200.90" position="-0.73,4.85" type="11" value="159.49" speed="0.04"/>
        <maxDRAC time="188.50" position="-0.73,4.85" type="11" value="1.29" speed="10.67"/>
        <PET time="205.47" position="-0.81,2.19" type="17" value="1.04" speed="12.93"/>
    </conflict>
    <conflict begin="185.80" end="210.40" ego="av45" foe="bg_r_N_in_E_out.5">
        <minTTC time="200.90" position="-0.73,4.85" type="10" value="159.49" speed="0.06"/>
        <maxDRAC time="188.50" position="-0.73,4.85" type="10" value="1.29" speed="1.47"/>
        <PET time="205.47" position="-0.81,2.19" type="17" value="1.04" speed="4.81"/>
    </conflict>
    <conflict begin="192.60" end="216.40" ego="av45" foe="av56">
        <minTTC time="206.60" position="1.90,5.25" type="12" value="1.49" speed="2.73"/>
        <maxDRAC time="206.60" position="1.90,5.25" type="12" value="0.96" speed="2.73"/>
        <PET time="209.09" position="1.90,5.25" type="17" value="1.41" speed="8.29"/>
    </conflict>
    <conflict begin="192.60" end="212.80" ego="av56" foe="av45">
        <minTTC time="206.60" position="1.90,5.25" type="13" value="1.49" speed="2.85"/>
        <maxDRAC time="206.60" position="1.90,5.25" type="13" value="0.96" speed="2.85"/>
        <PET time="209.09" position="1.90,5.25" type="17" value="1.41" speed="6.01"/>
    </conflict>
    <conflict begin="210.20" end="241.90" ego="av62" foe="bg_r_N_in_S_out.5">
        <minTTC time="230.80" position="-1.75,6.17" type="10" value="0.87" speed="2.69"/>
        <maxDRAC time="230.80" position="-1.75,6.17" type="10" value="1.31" speed="2.69"/>
        <PET time="233.93" position="-1.75,6.17" type="17" value="1.49" speed="8.30"/>
    </conflict>
    <conflict begin="210.20" end="238.00" ego="bg_r_N_in_S_out.5" foe="av62">
        <minTTC time="230.80" position="-1.75,6.17" type="11" value="0.87" speed="2.75"/>
        <maxDRAC time="230.80" position="-1.75,6.17" type="11" value="1.31" speed="2.75"/>
        <PET time="233.93" position="-1.75,6.17" type="17" value="1.49" speed="5.94"/>
    </conflict>
    <conflict begin="227.00" end="255.10" ego="bg_r_E_in_W_out.6" foe="bg_r_W_in_N_out.5">
        <minTTC time="230.10" position="1.87,5.25" type="11" value="11.06" speed="4.69"/>
        <maxDRAC time="240.90" position="1.87,5.25" type="11" value="0.38" speed="4.29"/>
        <PET time="251.33" position="1.87,5.25" type="17" value="1.31" speed="7.64"/>
    </conflict>
    <conflict begin="227.00" end="258.10" ego="bg_r_W_in_N_out.5" foe="bg_r_E_in_W_out.6">
        <minTTC time="230.10" position="1.87,5.25" type="10" value="11.06" speed="2.47"/>
        <maxDRAC time="240.90" position="1.87,5.25" type="10" value="0.38" speed="1.06"/>
        <PET time="251.33" position="1.87,5.25" type="17" value="1.31" speed="12.56"/>
    </conflict>
    <conflict begin="222.40" end="265.20" ego="bg_r_S_in_N_out.6" foe="bg_r_W_in_E_out.6">
        <minTTC time="241.80" position="4.35,-5.25" type="10" value="3.94" speed="3.80"/>
        <maxDRAC time="241.10" position="4.35,-5.25" type="10" value="0.16" speed="2.48"/>
        <PET time="261.66" position="5.25,-6.15" type="17" value="1.49" speed="6.69"/>
    </conflict>
    <conflict begin="222.40" end="269.50" ego="bg_r_W_in_E_out.6" foe="bg_r_S_in_N_out.6">
        <minTTC time="241.80" position="4.35,-5.25" type="11" value="3.94" speed="4.73"/>
        <maxDRAC time="241.10" position="4.35,-5.25" type="11" value="0.16" speed="3.65"/>
        <PET time="261.66" position="5.25,-6.15" type="17" value="1.49" speed="13.68"/>
    </conflict>
    <conflict begin="224.00" end="272.30" ego="bg_r_S_in_W_out.6" foe="bg_r_N_in_S_out.6">
        <minTTC time="231.50" position="-0.25,-3.03" type="11" value="25.40" speed="1.19"/>
        <maxDRAC time="224.90" position="-0.25,-3.03" type="11" value="0.58" speed="7.69"/>
        <PET time="265.01" position="-5.25,1.87" type="17" value="1.37" speed="13.56"/>
    </conflict>
    <conflict begin="257.60" end="273.20" ego="av71" foe="bg_r_N_in_E_out.7">
        <minTTC time="259.90" position="-1.12,6.27" type="10" value="1.86" speed="2.48"/>
        <maxDRAC time="260.00" position="-1.12,6.27" type="10" value="3.69" speed="2.62"/>
        <PET time="271.71" position="-1.12,6.27" type="17" value="9.72" speed="8.30"/>
    </conflict>
    <conflict begin="224.00" end="268.70" ego="bg_r_N_in_S_out.6" foe="bg_r_S_in_W_out.6">
        <minTTC time="231.50" position="-0.25,-3.03" type="10" value="25.40" speed="1.10"/>
        <maxDRAC time="224.90" position="-0.25,-3.03" type="10" value="0.58" speed="7.88"/>
        <PET time="265.01" position="-5.25,1.87" type="17" value="1.37" speed="5.74"/>
    </conflict>
    <conflict begin="257.90" end="279.30" ego="bg_r_W_in_N_out.6" foe="bg_r_N_in_E_out.7">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="262.60" position="-0.73,4.82" type="10" value="0.00" speed="0.00"/>
        <PET time="272.07" position="-0.73,4.82" type="17" value="1.49" speed="13.31"/>
    </conflict>
    <conflict begin="257.90" end="267.70" ego="bg_r_N_in_E_out.7" foe="av71">
        <minTTC time="259.90" position="-1.12,6.27" type="11" value="1.86" speed="13.95"/>
        <maxDRAC time="260.00" position="-1.12,6.27" type="11" value="3.69" speed="13.50"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="257.90" end="275.90" ego="bg_r_N_in_E_out.7" foe="bg_r_W_in_N_out.6">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="262.60" position="-0.73,4.82" type="11" value="0.00" speed="1.83"/>
        <PET time="272.07" position="-0.73,4.82" type="17" value="1.49" speed="6.85"/>
    </conflict>
    <conflict begin="258.30" end="295.10" ego="bg_r_W_in_E_out.7" foe="bg_r_E_in_S_out.7">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="260.00" position="-1.10,-1.75" type="11" value="0.65" speed="7.10"/>
        <PET time="291.39" position="-1.87,-5.25" type="17" value="1.32" speed="7.67"/>
    </conflict>
    <conflict begin="258.30" end="298.20" ego="bg_r_E_in_S_out.7" foe="bg_r_W_in_E_out.7">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="260.00" position="-1.10,-1.75" type="10" value="0.65" speed="5.18"/>
        <PET time="291.39" position="-1.87,-5.25" type="17" value="1.32" speed="13.44"/>
    </conflict>
    <conflict begin="293.90" end="313.60" ego="av77" foe="bg_r_S_in_N_out.8">
        <minTTC time="296.50" position="1.75,-3.62" type="10" value="1.99" speed="1.84"/>
        <maxDRAC time="296.60" position="1.75,-3.62" type="10" value="3.14" speed="1.90"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="294.80" end="311.50" ego="av84" foe="bg_r_N_in_E_out.8">
        <minTTC time="297.50" position="0.18,5.25" type="11" value="2.16" speed="3.78"/>
        <maxDRAC time="297.60" position="-1.12,6.27" type="10" value="3.48" speed="3.85"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="294.30" end="318.30" ego="av80" foe="bg_r_S_in_N_out.8">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="296.60" position="1.75,-6.18" type="10" value="3.63" speed="2.68"/>
        <PET time="312.78" position="1.75,-6.17" type="17" value="6.67" speed="8.30"/>
    </conflict>
    <conflict begin="294.30" end="320.60" ego="av88" foe="bg_r_S_in_N_out.8">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="296.80" position="1.75,-6.18" type="10" value="2.42" speed="5.19"/>
        <PET time="312.78" position="1.75,-6.17" type="17" value="1.48" speed="8.24"/>
    </conflict>
    <conflict begin="294.80" end="306.00" ego="bg_r_N_in_E_out.8" foe="av84">
        <minTTC time="297.50" position="0.18,5.25" type="10" value="2.16" speed="12.31"/>
        <maxDRAC time="297.60" position="-1.12,6.27" type="11" value="3.48" speed="11.86"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="294.30" end="307.00" ego="bg_r_S_in_N_out.8" foe="av77">
        <minTTC time="296.50" position="1.75,-3.62" type="11" value="1.99" speed="13.25"/>
        <maxDRAC time="296.60" position="1.75,-3.62" type="11" value="3.14" speed="12.80"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="294.30" end="311.70" ego="bg_r_S_in_N_out.8" foe="av80">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="296.60" position="1.75,-6.18" type="11" value="3.63" speed="12.80"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="294.30" end="316.90" ego="bg_r_S_in_N_out.8" foe="av88">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="296.80" position="1.75,-6.18" type="11" value="2.42" speed="11.94"/>
        <PET time="312.78" position="1.75,-6.17" type="17" value="1.48" speed="6.59"/>
    </conflict>
    <conflict begin="294.80" end="328.10" ego="bg_r_N_in_E_out.8" foe="av81">
        <minTTC time="316.90" position="4.82,0.73" type="10" value="0.97" speed="6.18"/>
        <maxDRAC time="297.60" position="2.17,0.83" type="11" value="2.12" speed="11.86"/>
        <PET time="319.93" position="4.82,0.73" type="17" value="2.03" speed="12.37"/>
    </conflict>
    <conflict begin="294.80" end="323.30" ego="av81" foe="bg_r_N_in_E_out.8">
        <minTTC time="316.90" position="4.82,0.73" type="11" value="0.97" speed="2.65"/>
        <maxDRAC time="297.60" position="2.17,0.83" type="10" value="2.12" speed="2.41"/>
        <PET time="319.93" position="4.82,0.73" type="17" value="2.03" speed="2.70"/>
    </conflict>
    <conflict begin="304.30" end="339.30" ego="av95" foe="bg_r_S_in_W_out.8">
        <minTTC time="312.50" position="-5.25,1.87" type="11" value="11.69" speed="3.14"/>
        <maxDRAC time="313.90" position="-4.28,0.45" type="10" value="0.14" speed="1.15"/>
        <PET time="333.05" position="-4.28,0.45" type="17" value="1.45" speed="8.30"/>
    </conflict>
    <conflict begin="304.30" end="337.60" ego="bg_r_S_in_W_out.8" foe="av95">
        <minTTC time="312.50" position="-5.25,1.87" type="10" value="11.69" speed="2.24"/>
        <maxDRAC time="313.90" position="-4.28,0.45" type="11" value="0.14" speed="2.92"/>
        <PET time="333.05" position="-4.28,0.45" type="17" value="1.45" speed="6.62"/>
    </conflict>
    <conflict begin="329.90" end="347.20" ego="av91" foe="bg_r_N_in_S_out.9">
        <minTTC time="330.50" position="-5.25,6.17" type="10" value="3.80" speed="2.75"/>
        <maxDRAC time="333.20" position="-5.25,6.18" type="10" value="3.09" speed="2.82"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="297.60" end="346.70" ego="bg_r_W_in_E_out.8" foe="bg_r_E_in_S_out.8">
        <minTTC time="321.30" position="-1.87,-5.25" type="11" value="15.13" speed="1.67"/>
        <maxDRAC time="298.10" position="3.03,-0.25" type="10" value="0.31" speed="3.66"/>
        <PET time="342.84" position="-1.87,-5.25" type="17" value="1.24" speed="7.94"/>
    </conflict>
    <conflict begin="297.60" end="349.60" ego="bg_r_E_in_S_out.8" foe="bg_r_W_in_E_out.8">
        <minTTC time="321.30" position="-1.87,-5.25" type="10" value="15.13" speed="1.34"/>
        <maxDRAC time="298.10" position="3.03,-0.25" type="11" value="0.31" speed="4.08"/>
        <PET time="342.84" position="-1.87,-5.25" type="17" value="1.24" speed="13.33"/>
    </conflict>
    <conflict begin="330.30" end="340.40" ego="bg_r_N_in_S_out.9" foe="av91">
        <minTTC time="330.50" position="-5.25,6.17" type="11" value="3.80" speed="13.45"/>
        <maxDRAC time="333.20" position="-5.25,6.18" type="11" value="3.09" speed="10.25"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="330.30" end="359.50" ego="bg_r_N_in_S_out.9" foe="bg_r_W_in_E_out.9">
        <minTTC time="346.20" position="-6.15,-5.25" type="10" value="880.87" speed="1.92"/>
        <maxDRAC time="330.30" position="-6.15,-5.25" type="10" value="1.91" speed="13.51"/>
        <PET time="351.90" position="-6.15,-5.25" type="17" value="1.46" speed="13.30"/>
    </conflict>
    <conflict begin="330.30" end="355.50" ego="bg_r_W_in_E_out.9" foe="bg_r_N_in_S_out.9">
        <minTTC time="346.20" position="-6.15,-5.25" type="11" value="880.87" speed="0.01"/>
        <maxDRAC time="330.30" position="-6.15,-5.25" type="11" value="1.91" speed="13.35"/>
        <PET time="351.90" position="-6.15,-5.25" type="17" value="1.46" speed="6.67"/>
    </conflict>
    <conflict begin="332.30" end="369.40" ego="bg_r_W_in_N_out.8" foe="bg_r_E_in_W_out.9">
        <minTTC time="339.30" position="0.46,4.31" type="11" value="30.09" speed="0.68"/>
        <maxDRAC time="339.80" position="1.87,5.25" type="10" value="0.31" speed="0.82"/>
        <PET time="362.64" position="1.87,5.25" type="17" value="1.25" speed="11.54"/>
    </conflict>
    <conflict begin="332.30" end="366.40" ego="bg_r_E_in_W_out.9" foe="bg_r_W_in_N_out.8">
        <minTTC time="339.30" position="0.46,4.31" type="10" value="30.09" speed="6.38"/>
        <maxDRAC time="339.80" position="1.87,5.25" type="11" value="0.31" speed="5.80"/>
        <PET time="362.64" position="1.87,5.25" type="17" value="1.25" speed="7.83"/>
    </conflict>
    <conflict begin="365.30" end="386.50" ego="bg_r_S_in_W_out.9" foe="bg_r_N_in_S_out.10">
        <minTTC time="373.50" position="-5.25,1.87" type="10" value="40.02" speed="1.89"/>
        <maxDRAC time="367.40" position="-5.25,1.87" type="10" value="0.19" speed="0.13"/>
        <PET time="379.65" position="-5.25,1.87" type="17" value="1.46" speed="12.07"/>
    </conflict>
    <conflict begin="365.60" end="383.20" ego="bg_r_N_in_S_out.10" foe="bg_r_S_in_W_out.9">
        <minTTC time="373.50" position="-5.25,1.87" type="11" value="40.02" speed="0.22"/>
        <maxDRAC time="367.40" position="-5.25,1.87" type="11" value="0.19" speed="14.28"/>
        <PET time="379.65" position="-5.25,1.87" type="17" value="1.46" speed="7.59"/>
    </conflict>
    <conflict begin="366.40" end="390.60" ego="bg_r_S_in_N_out.10" foe="bg_r_W_in_E_out.10">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="366.50" position="1.75,-6.15" type="11" value="2.08" speed="13.31"/>
        <PET time="386.56" position="1.75,-6.15" type="17" value="1.43" speed="6.68"/>
    </conflict>
    <conflict begin="366.40" end="390.80" ego="bg_r_W_in_E_out.10" foe="bg_r_S_in_N_out.10">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="366.50" position="1.75,-6.15" type="10" value="2.08" speed="13.19"/>
        <PET time="386.56" position="1.75,-6.15" type="17" value="1.43" speed="13.27"/>
    </conflict>
</SSMLog>
