<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-17T09:42:12.356500+00:00 by Eclipse SUMO libsumo 1.28.0
<libsumoConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/libsumoConfiguration.xsd">

    <input>
        <net-file value="/tmp/wtcmp/networks/intersection.net.xml"/>
        <route-files value="/tmp/wtcmp/routes/intersection.rou.xml,/tmp/mach3-sumo-2s4o4chd/intersection.background.rou.xml"/>
    </input>

    <output>
        <queue-output value="/tmp/wtcmp/evaluation/compare/intersection/yield/sumo/seed4.queue.xml"/>
        <queue-output.aggregation value="60"/>
        <queue-output.percentile value="95"/>
        <tripinfo-output value="/tmp/wtcmp/evaluation/compare/intersection/yield/sumo/seed4.tripinfo.xml"/>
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
        <device.ssm.file value="/tmp/wtcmp/evaluation/compare/intersection/yield/sumo/seed4.ssm.xml"/>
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
    <conflict begin="43.60" end="57.50" ego="bg_r_S_in_W_out.1" foe="bg_r_W_in_E_out.1">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="44.20" position="-3.60,-1.75" type="10" value="3.26" speed="13.24"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="42.00" end="56.30" ego="av6" foe="bg_r_W_in_E_out.1">
        <minTTC time="43.70" position="5.25,-2.65" type="11" value="3.28" speed="5.60"/>
        <maxDRAC time="42.60" position="5.25,-2.65" type="11" value="1.14" speed="8.10"/>
        <PET time="51.47" position="4.32,-1.75" type="17" value="1.14" speed="8.30"/>
    </conflict>
    <conflict begin="42.00" end="62.20" ego="bg_r_W_in_E_out.1" foe="av4">
        <minTTC time="48.20" position="-1.12,-1.75" type="11" value="3.66" speed="2.36"/>
        <maxDRAC time="44.10" position="-1.12,-1.75" type="11" value="3.05" speed="13.58"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="42.00" end="56.30" ego="bg_r_W_in_E_out.1" foe="av6">
        <minTTC time="43.70" position="5.25,-2.65" type="10" value="3.28" speed="14.02"/>
        <maxDRAC time="42.60" position="5.25,-2.65" type="10" value="1.14" speed="14.10"/>
        <PET time="51.47" position="4.32,-1.75" type="17" value="1.14" speed="7.61"/>
    </conflict>
    <conflict begin="42.20" end="60.30" ego="bg_r_W_in_E_out.1" foe="bg_r_S_in_N_out.1">
        <minTTC time="44.00" position="1.75,-2.65" type="10" value="2.46" speed="13.99"/>
        <maxDRAC time="44.40" position="0.85,-1.75" type="11" value="2.57" speed="12.32"/>
        <PET time="53.36" position="1.75,-2.65" type="17" value="1.36" speed="11.48"/>
    </conflict>
    <conflict begin="43.60" end="61.50" ego="bg_r_W_in_E_out.1" foe="bg_r_S_in_W_out.1">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="44.20" position="-3.60,-1.75" type="11" value="3.26" speed="13.13"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="42.20" end="57.50" ego="bg_r_S_in_N_out.1" foe="bg_r_W_in_E_out.1">
        <minTTC time="44.00" position="1.75,-2.65" type="11" value="2.46" speed="13.56"/>
        <maxDRAC time="44.40" position="0.85,-1.75" type="10" value="2.57" speed="13.43"/>
        <PET time="53.36" position="1.75,-2.65" type="17" value="1.36" speed="7.46"/>
    </conflict>
    <conflict begin="48.30" end="62.00" ego="bg_r_N_in_E_out.1" foe="av8">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <PET time="57.38" position="4.28,-0.45" type="17" value="1.24" speed="7.96"/>
    </conflict>
    <conflict begin="48.30" end="63.40" ego="av8" foe="bg_r_N_in_E_out.1">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <PET time="57.38" position="4.28,-0.45" type="17" value="1.24" speed="8.30"/>
    </conflict>
    <conflict begin="43.60" end="68.70" ego="bg_r_S_in_W_out.1" foe="av4">
        <minTTC time="44.00" position="0.73,-4.85" type="11" value="3.86" speed="13.17"/>
        <maxDRAC time="44.30" position="0.81,-2.19" type="10" value="1.06" speed="13.06"/>
        <PET time="64.71" position="0.73,-4.85" type="17" value="1.47" speed="3.25"/>
    </conflict>
    <conflict begin="47.10" end="71.10" ego="av7" foe="bg_r_E_in_W_out.1">
        <minTTC time="48.10" position="-5.25,6.15" type="11" value="5.57" speed="8.30"/>
        <maxDRAC time="48.40" position="-4.33,5.25" type="10" value="0.78" speed="8.29"/>
        <PET time="65.23" position="-4.33,5.25" type="17" value="1.30" speed="0.72"/>
    </conflict>
    <conflict begin="47.10" end="74.90" ego="av7" foe="bg_r_S_in_W_out.1">
        <minTTC time="65.60" position="-4.28,0.45" type="12" value="1.33" speed="0.00"/>
        <maxDRAC time="65.60" position="-4.28,0.45" type="12" value="1.25" speed="0.00"/>
        <PET time="68.46" position="-4.28,0.45" type="17" value="2.34" speed="8.29"/>
    </conflict>
    <conflict begin="47.10" end="73.00" ego="bg_r_E_in_W_out.1" foe="av7">
        <minTTC time="48.10" position="-5.25,6.15" type="10" value="5.57" speed="8.82"/>
        <maxDRAC time="48.40" position="-4.33,5.25" type="11" value="0.78" speed="8.95"/>
        <PET time="65.23" position="-4.33,5.25" type="17" value="1.30" speed="9.35"/>
    </conflict>
    <conflict begin="50.60" end="76.10" ego="bg_r_W_in_S_out.1" foe="av7">
        <minTTC time="63.90" position="-5.25,-11.00" type="6" value="1.43" speed="4.60"/>
        <maxDRAC time="63.80" position="-5.25,-11.00" type="6" value="2.81" speed="4.34"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="47.10" end="73.00" ego="bg_r_S_in_W_out.1" foe="av7">
        <minTTC time="65.60" position="-4.28,0.45" type="13" value="1.33" speed="3.31"/>
        <maxDRAC time="65.60" position="-4.28,0.45" type="13" value="1.25" speed="3.31"/>
        <PET time="68.46" position="-4.28,0.45" type="17" value="2.34" speed="6.46"/>
    </conflict>
    <conflict begin="42.00" end="57.50" ego="av4" foe="bg_r_W_in_E_out.1">
        <minTTC time="48.20" position="-1.12,-1.75" type="10" value="3.66" speed="6.30"/>
        <maxDRAC time="44.10" position="-1.12,-1.75" type="10" value="3.05" speed="8.28"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="43.60" end="74.90" ego="av4" foe="bg_r_S_in_W_out.1">
        <minTTC time="44.00" position="0.73,-4.85" type="10" value="3.86" speed="8.30"/>
        <maxDRAC time="44.30" position="0.81,-2.19" type="11" value="1.06" speed="7.68"/>
        <PET time="64.71" position="0.73,-4.85" type="17" value="1.47" speed="8.29"/>
    </conflict>
    <conflict begin="50.60" end="76.10" ego="av7" foe="bg_r_W_in_S_out.1">
        <minTTC time="63.90" position="-5.25,-11.00" type="7" value="1.43" speed="7.74"/>
        <maxDRAC time="63.80" position="-5.25,-11.00" type="7" value="2.81" speed="8.15"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="79.30" end="91.80" ego="bg_r_W_in_N_out.2" foe="bg_r_N_in_E_out.2">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="79.40" position="-0.73,4.82" type="10" value="3.22" speed="13.63"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="79.00" end="96.00" ego="bg_r_N_in_E_out.2" foe="bg_r_S_in_N_out.2">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="79.10" position="0.25,3.03" type="11" value="3.18" speed="14.10"/>
        <PET time="90.46" position="1.75,-1.10" type="17" value="4.35" speed="15.95"/>
    </conflict>
    <conflict begin="79.30" end="94.60" ego="bg_r_N_in_E_out.2" foe="bg_r_W_in_N_out.2">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="79.40" position="-0.73,4.82" type="11" value="3.22" speed="12.75"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="79.50" end="96.00" ego="bg_r_N_in_E_out.2" foe="bg_r_E_in_W_out.2">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="79.50" position="-1.11,6.24" type="11" value="3.21" speed="12.30"/>
        <PET time="92.73" position="3.60,1.75" type="17" value="6.71" speed="15.88"/>
    </conflict>
    <conflict begin="79.00" end="97.10" ego="bg_r_W_in_E_out.2" foe="bg_r_S_in_N_out.2">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="80.00" position="0.85,-1.75" type="11" value="2.89" speed="13.72"/>
        <PET time="90.20" position="1.75,-2.65" type="17" value="1.26" speed="12.89"/>
    </conflict>
    <conflict begin="80.40" end="99.80" ego="bg_r_N_in_S_out.2" foe="bg_r_E_in_W_out.2">
        <minTTC time="81.30" position="-1.75,2.65" type="11" value="3.92" speed="12.07"/>
        <maxDRAC time="80.80" position="-0.85,5.25" type="10" value="1.45" speed="12.00"/>
        <PET time="95.72" position="-1.75,2.65" type="17" value="1.33" speed="7.40"/>
    </conflict>
    <conflict begin="79.00" end="91.80" ego="bg_r_S_in_N_out.2" foe="bg_r_N_in_E_out.2">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="79.10" position="0.25,3.03" type="10" value="3.18" speed="12.05"/>
        <PET time="90.46" position="1.75,-1.10" type="17" value="4.35" speed="8.25"/>
    </conflict>
    <conflict begin="79.00" end="94.40" ego="bg_r_S_in_N_out.2" foe="bg_r_W_in_E_out.2">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="80.00" position="0.85,-1.75" type="10" value="2.89" speed="12.08"/>
        <PET time="90.20" position="1.75,-2.65" type="17" value="1.26" speed="7.79"/>
    </conflict>
    <conflict begin="79.50" end="91.80" ego="bg_r_E_in_W_out.2" foe="bg_r_N_in_E_out.2">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="79.50" position="-1.11,6.24" type="10" value="3.21" speed="13.12"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="79.50" end="97.10" ego="bg_r_E_in_W_out.2" foe="bg_r_S_in_N_out.2">
        <minTTC time="81.80" position="1.75,0.85" type="10" value="2.29" speed="11.90"/>
        <maxDRAC time="81.80" position="1.75,0.85" type="10" value="1.96" speed="11.90"/>
        <PET time="92.91" position="2.65,1.75" type="17" value="1.26" speed="7.47"/>
    </conflict>
    <conflict begin="79.50" end="99.80" ego="bg_r_S_in_N_out.2" foe="bg_r_E_in_W_out.2">
        <minTTC time="81.80" position="1.75,0.85" type="11" value="2.29" speed="11.94"/>
        <maxDRAC time="81.80" position="1.75,0.85" type="11" value="1.96" speed="11.94"/>
        <PET time="92.91" position="2.65,1.75" type="17" value="1.26" speed="12.07"/>
    </conflict>
    <conflict begin="80.40" end="102.70" ego="bg_r_E_in_W_out.2" foe="bg_r_N_in_S_out.2">
        <minTTC time="81.30" position="-1.75,2.65" type="10" value="3.92" speed="11.02"/>
        <maxDRAC time="80.80" position="-0.85,5.25" type="11" value="1.45" speed="11.50"/>
        <PET time="95.72" position="-1.75,2.65" type="17" value="1.33" speed="13.04"/>
    </conflict>
    <conflict begin="84.60" end="109.00" ego="bg_r_S_in_W_out.2" foe="av14">
        <minTTC time="98.40" position="0.81,-2.19" type="10" value="4.72" speed="1.34"/>
        <maxDRAC time="97.70" position="0.81,-2.19" type="10" value="0.42" speed="0.49"/>
        <PET time="102.51" position="0.81,-2.19" type="17" value="1.24" speed="10.86"/>
    </conflict>
    <conflict begin="84.60" end="107.30" ego="av14" foe="bg_r_S_in_W_out.2">
        <minTTC time="98.40" position="0.81,-2.19" type="11" value="4.72" speed="3.99"/>
        <maxDRAC time="97.70" position="0.81,-2.19" type="11" value="0.42" speed="6.33"/>
        <PET time="102.51" position="0.81,-2.19" type="17" value="1.24" speed="7.09"/>
    </conflict>
    <conflict begin="114.30" end="128.20" ego="bg_r_N_in_S_out.3" foe="bg_r_W_in_E_out.3">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="115.50" position="-6.15,-1.75" type="10" value="3.77" speed="13.55"/>
        <PET time="123.84" position="-5.25,-0.85" type="17" value="1.99" speed="8.85"/>
    </conflict>
    <conflict begin="114.30" end="128.20" ego="bg_r_W_in_E_out.3" foe="bg_r_N_in_S_out.3">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="115.50" position="-6.15,-1.75" type="11" value="3.77" speed="14.40"/>
        <PET time="123.84" position="-5.25,-0.85" type="17" value="1.99" speed="12.39"/>
    </conflict>
    <conflict begin="114.60" end="130.80" ego="bg_r_E_in_S_out.3" foe="bg_r_S_in_N_out.3">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="116.10" position="3.65,0.10" type="11" value="3.24" speed="13.66"/>
        <PET time="126.72" position="1.75,-3.60" type="17" value="1.71" speed="12.52"/>
    </conflict>
    <conflict begin="114.60" end="130.80" ego="bg_r_S_in_N_out.3" foe="bg_r_E_in_S_out.3">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="116.10" position="3.65,0.10" type="10" value="3.24" speed="12.89"/>
        <PET time="126.72" position="1.75,-3.60" type="17" value="1.71" speed="7.45"/>
    </conflict>
    <conflict begin="115.50" end="139.40" ego="bg_r_W_in_N_out.3" foe="bg_r_E_in_W_out.3">
        <minTTC time="115.70" position="1.10,1.75" type="10" value="4.36" speed="13.51"/>
        <maxDRAC time="115.90" position="-3.03,0.25" type="11" value="1.66" speed="13.25"/>
        <PET time="132.72" position="1.87,5.25" type="17" value="1.26" speed="13.03"/>
    </conflict>
    <conflict begin="129.00" end="142.20" ego="av32" foe="av25">
        <minTTC time="134.10" position="-4.32,5.25" type="10" value="2.76" speed="7.14"/>
        <maxDRAC time="134.20" position="-5.25,6.18" type="11" value="1.44" speed="6.98"/>
        <PET time="138.15" position="-5.25,6.18" type="17" value="1.06" speed="2.47"/>
    </conflict>
    <conflict begin="115.50" end="136.50" ego="bg_r_E_in_W_out.3" foe="bg_r_W_in_N_out.3">
        <minTTC time="115.70" position="1.10,1.75" type="11" value="4.36" speed="12.96"/>
        <maxDRAC time="115.90" position="-3.03,0.25" type="10" value="1.66" speed="12.87"/>
        <PET time="132.72" position="1.87,5.25" type="17" value="1.26" speed="7.89"/>
    </conflict>
    <conflict begin="115.20" end="147.40" ego="av29" foe="av28">
        <minTTC time="138.20" position="28.47,5.25" type="2" value="1.44" speed="7.06"/>
        <maxDRAC time="138.20" position="28.47,5.25" type="2" value="2.38" speed="7.06"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="129.00" end="147.60" ego="av25" foe="av32">
        <minTTC time="134.10" position="-4.32,5.25" type="11" value="2.76" speed="6.39"/>
        <maxDRAC time="134.20" position="-5.25,6.18" type="10" value="1.44" speed="6.65"/>
        <PET time="138.15" position="-5.25,6.18" type="17" value="1.06" speed="8.30"/>
    </conflict>
    <conflict begin="115.20" end="150.80" ego="av28" foe="av29">
        <minTTC time="138.20" position="28.47,5.25" type="3" value="1.44" speed="0.17"/>
        <maxDRAC time="138.20" position="28.47,5.25" type="3" value="2.38" speed="0.17"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="151.50" end="167.80" ego="bg_r_S_in_W_out.4" foe="bg_r_W_in_E_out.4">
        <minTTC time="158.50" position="0.10,-3.65" type="13" value="22.14" speed="0.69"/>
        <maxDRAC time="152.10" position="-3.60,-1.75" type="10" value="3.34" speed="13.44"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="150.10" end="167.80" ego="bg_r_N_in_S_out.4" foe="bg_r_W_in_E_out.4">
        <minTTC time="151.80" position="-5.25,-0.85" type="11" value="2.62" speed="14.02"/>
        <maxDRAC time="152.10" position="-6.15,-1.75" type="10" value="3.68" speed="13.82"/>
        <PET time="162.37" position="-5.25,-0.85" type="17" value="1.72" speed="7.05"/>
    </conflict>
    <conflict begin="150.90" end="169.00" ego="bg_r_E_in_W_out.4" foe="bg_r_N_in_S_out.4">
        <minTTC time="151.30" position="-4.35,1.75" type="11" value="3.94" speed="14.94"/>
        <maxDRAC time="152.20" position="-5.25,2.65" type="10" value="3.12" speed="14.90"/>
        <PET time="167.56" position="-4.35,1.75" type="17" value="4.60" speed="9.31"/>
    </conflict>
    <conflict begin="151.50" end="169.00" ego="bg_r_S_in_W_out.4" foe="bg_r_N_in_S_out.4">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="152.20" position="-5.25,1.87" type="10" value="3.11" speed="13.42"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="150.90" end="170.80" ego="bg_r_E_in_W_out.4" foe="bg_r_S_in_N_out.4">
        <minTTC time="152.10" position="1.75,0.85" type="10" value="2.41" speed="14.86"/>
        <maxDRAC time="152.20" position="1.75,0.85" type="10" value="1.99" speed="14.90"/>
        <PET time="166.54" position="2.65,1.75" type="17" value="1.22" speed="7.81"/>
    </conflict>
    <conflict begin="151.60" end="173.40" ego="bg_r_W_in_N_out.4" foe="bg_r_E_in_W_out.4">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="152.70" position="1.10,1.75" type="10" value="3.15" speed="12.43"/>
        <PET time="171.17" position="-3.03,0.25" type="17" value="3.44" speed="7.75"/>
    </conflict>
    <conflict begin="150.90" end="173.40" ego="bg_r_N_in_S_out.4" foe="bg_r_E_in_W_out.4">
        <minTTC time="151.30" position="-4.35,1.75" type="10" value="3.94" speed="13.94"/>
        <maxDRAC time="152.20" position="-5.25,2.65" type="11" value="3.12" speed="13.37"/>
        <PET time="167.56" position="-4.35,1.75" type="17" value="4.60" speed="13.98"/>
    </conflict>
    <conflict begin="151.50" end="173.50" ego="bg_r_N_in_S_out.4" foe="bg_r_S_in_W_out.4">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="152.20" position="-5.25,1.87" type="11" value="3.11" speed="13.37"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="150.90" end="173.40" ego="bg_r_S_in_N_out.4" foe="bg_r_E_in_W_out.4">
        <minTTC time="152.10" position="1.75,0.85" type="11" value="2.41" speed="13.81"/>
        <maxDRAC time="152.20" position="1.75,0.85" type="11" value="1.99" speed="13.56"/>
        <PET time="166.54" position="2.65,1.75" type="17" value="1.22" speed="12.93"/>
    </conflict>
    <conflict begin="151.60" end="177.60" ego="bg_r_E_in_W_out.4" foe="bg_r_W_in_N_out.4">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="152.70" position="1.10,1.75" type="11" value="3.15" speed="14.39"/>
        <PET time="171.17" position="-3.03,0.25" type="17" value="3.44" speed="14.92"/>
    </conflict>
    <conflict begin="145.60" end="177.70" ego="bg_r_W_in_S_out.4" foe="av37">
        <minTTC time="159.90" position="-16.10,-5.25" type="3" value="1.39" speed="0.00"/>
        <maxDRAC time="159.80" position="-16.10,-5.25" type="3" value="2.86" speed="0.00"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="145.60" end="177.70" ego="av37" foe="bg_r_W_in_S_out.4">
        <minTTC time="159.90" position="-16.10,-5.25" type="2" value="1.39" speed="7.68"/>
        <maxDRAC time="159.80" position="-16.10,-5.25" type="2" value="2.86" speed="8.10"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="150.10" end="167.80" ego="bg_r_W_in_E_out.4" foe="bg_r_N_in_S_out.4">
        <minTTC time="151.80" position="-5.25,-0.85" type="10" value="2.62" speed="13.98"/>
        <maxDRAC time="152.10" position="-6.15,-1.75" type="11" value="3.68" speed="13.61"/>
        <PET time="162.37" position="-5.25,-0.85" type="17" value="1.72" speed="6.92"/>
    </conflict>
    <conflict begin="151.50" end="173.80" ego="bg_r_W_in_E_out.4" foe="bg_r_S_in_W_out.4">
        <minTTC time="158.50" position="0.10,-3.65" type="12" value="22.14" speed="1.88"/>
        <maxDRAC time="152.10" position="-3.60,-1.75" type="11" value="3.34" speed="13.61"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="160.20" end="180.30" ego="bg_r_W_in_N_out.4" foe="av42">
        <minTTC time="170.90" position="-5.25,0.18" type="12" value="0.95" speed="4.83"/>
        <maxDRAC time="170.90" position="-5.25,0.18" type="12" value="0.33" speed="4.83"/>
        <PET time="173.48" position="-5.25,0.18" type="17" value="1.77" speed="12.19"/>
    </conflict>
    <conflict begin="167.80" end="180.30" ego="av48" foe="av42">
        <minTTC time="173.90" position="-6.18,-5.25" type="11" value="1.77" speed="6.12"/>
        <maxDRAC time="171.10" position="-5.25,-4.32" type="10" value="1.73" speed="8.30"/>
        <PET time="175.80" position="-6.17,-5.25" type="17" value="0.61" speed="6.82"/>
    </conflict>
    <conflict begin="167.80" end="182.70" ego="av48" foe="bg_r_S_in_W_out.4">
        <minTTC time="174.70" position="-0.18,-5.25" type="13" value="1.47" speed="7.51"/>
        <maxDRAC time="174.60" position="-0.18,-5.25" type="13" value="2.58" speed="7.82"/>
        <PET time="176.93" position="-0.18,-5.25" type="17" value="1.36" speed="8.15"/>
    </conflict>
    <conflict begin="160.20" end="177.90" ego="av42" foe="bg_r_W_in_N_out.4">
        <minTTC time="170.90" position="-5.25,0.18" type="13" value="0.95" speed="6.35"/>
        <maxDRAC time="170.90" position="-5.25,0.18" type="13" value="0.33" speed="6.35"/>
        <PET time="173.48" position="-5.25,0.18" type="17" value="1.77" speed="7.27"/>
    </conflict>
    <conflict begin="167.80" end="183.40" ego="av42" foe="av48">
        <minTTC time="173.90" position="-6.18,-5.25" type="10" value="1.77" speed="5.02"/>
        <maxDRAC time="171.10" position="-5.25,-4.32" type="11" value="1.73" speed="5.82"/>
        <PET time="175.80" position="-6.17,-5.25" type="17" value="0.61" speed="8.30"/>
    </conflict>
    <conflict begin="167.80" end="183.40" ego="bg_r_S_in_W_out.4" foe="av48">
        <minTTC time="174.70" position="-0.18,-5.25" type="12" value="1.47" speed="0.25"/>
        <maxDRAC time="174.60" position="-0.18,-5.25" type="12" value="2.58" speed="0.00"/>
        <PET time="176.93" position="-0.18,-5.25" type="17" value="1.36" speed="6.29"/>
    </conflict>
    <conflict begin="185.80" end="193.40" ego="bg_r_N_in_E_out.5" foe="av45">
        <minTTC time="187.40" position="-0.73,4.85" type="13" value="2.25" speed="14.52"/>
        <maxDRAC time="187.40" position="-0.73,4.85" type="13" value="3.23" speed="14.52"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="185.50" end="200.10" ego="av45" foe="bg_r_N_in_E_out.5">
        <minTTC time="187.40" position="-0.73,4.85" type="12" value="2.25" speed="4.39"/>
        <maxDRAC time="187.40" position="-0.73,4.85" type="12" value="3.23" speed="4.39"/>
        <PET time="195.05" position="-0.73,4.85" type="17" value="7.13" speed="8.30"/>
    </conflict>
    <conflict begin="186.10" end="195.80" ego="bg_r_N_in_S_out.5" foe="av36">
        <minTTC time="188.20" position="-5.25,1.90" type="11" value="2.15" speed="13.65"/>
        <maxDRAC time="188.30" position="-5.25,1.90" type="11" value="3.09" speed="13.20"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="186.10" end="202.20" ego="av36" foe="bg_r_N_in_S_out.5">
        <minTTC time="188.20" position="-5.25,1.90" type="10" value="2.15" speed="3.35"/>
        <maxDRAC time="188.30" position="-5.25,1.90" type="10" value="3.09" speed="3.67"/>
        <PET time="195.53" position="-5.25,1.90" type="17" value="4.80" speed="8.30"/>
    </conflict>
    <conflict begin="186.10" end="205.80" ego="bg_r_N_in_S_out.5" foe="bg_r_W_in_E_out.5">
        <minTTC time="188.10" position="-5.25,-4.35" type="11" value="2.67" speed="13.86"/>
        <maxDRAC time="186.80" position="-6.15,-5.25" type="10" value="1.88" speed="13.82"/>
        <PET time="198.23" position="-6.15,-1.75" type="17" value="1.41" speed="13.87"/>
    </conflict>
    <conflict begin="197.00" end="208.20" ego="av58" foe="av56">
        <minTTC time="200.80" position="-5.25,6.18" type="11" value="2.77" speed="8.30"/>
        <maxDRAC time="198.60" position="-4.32,5.25" type="10" value="1.41" speed="8.30"/>
        <PET time="203.78" position="-5.25,6.18" type="17" value="0.66" speed="7.18"/>
    </conflict>
    <conflict begin="186.10" end="202.20" ego="bg_r_W_in_E_out.5" foe="bg_r_N_in_S_out.5">
        <minTTC time="188.10" position="-5.25,-4.35" type="10" value="2.67" speed="11.18"/>
        <maxDRAC time="186.80" position="-6.15,-5.25" type="11" value="1.88" speed="13.29"/>
        <PET time="198.23" position="-6.15,-1.75" type="17" value="1.41" speed="6.59"/>
    </conflict>
    <conflict begin="197.00" end="211.20" ego="av56" foe="av58">
        <minTTC time="200.80" position="-5.25,6.18" type="10" value="2.77" speed="6.39"/>
        <maxDRAC time="198.60" position="-4.32,5.25" type="11" value="1.41" speed="8.10"/>
        <PET time="203.78" position="-5.25,6.18" type="17" value="0.66" speed="8.30"/>
    </conflict>
    <conflict begin="180.00" end="218.70" ego="bg_r_S_in_N_out.5" foe="av53">
        <minTTC time="195.80" position="5.25,-16.10" type="3" value="1.47" speed="0.00"/>
        <maxDRAC time="195.80" position="5.25,-16.10" type="3" value="2.14" speed="0.00"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="179.60" end="232.60" ego="av55" foe="av53">
        <minTTC time="197.00" position="5.25,-27.20" type="2" value="1.44" speed="6.98"/>
        <maxDRAC time="197.00" position="5.25,-27.20" type="2" value="2.39" speed="6.98"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="199.60" end="234.20" ego="bg_r_W_in_N_out.5" foe="av44">
        <minTTC time="228.10" position="-4.85,-0.73" type="13" value="7.62" speed="0.78"/>
        <maxDRAC time="227.40" position="-2.19,-0.81" type="10" value="0.22" speed="0.25"/>
        <PET time="230.19" position="-4.85,-0.73" type="17" value="1.41" speed="7.39"/>
    </conflict>
    <conflict begin="222.20" end="236.60" ego="bg_r_W_in_E_out.6" foe="bg_r_E_in_S_out.5">
        <minTTC time="223.40" position="-1.87,-5.25" type="11" value="3.10" speed="13.61"/>
        <maxDRAC time="223.40" position="-1.87,-5.25" type="11" value="0.88" speed="13.61"/>
        <PET time="232.79" position="-1.87,-5.25" type="17" value="1.29" speed="7.64"/>
    </conflict>
    <conflict begin="222.20" end="239.60" ego="bg_r_E_in_S_out.5" foe="bg_r_W_in_E_out.6">
        <minTTC time="223.40" position="-1.87,-5.25" type="10" value="3.10" speed="6.43"/>
        <maxDRAC time="223.40" position="-1.87,-5.25" type="10" value="0.88" speed="6.43"/>
        <PET time="232.79" position="-1.87,-5.25" type="17" value="1.29" speed="12.83"/>
    </conflict>
    <conflict begin="199.60" end="237.30" ego="av44" foe="bg_r_W_in_N_out.5">
        <minTTC time="228.10" position="-4.85,-0.73" type="12" value="7.62" speed="6.90"/>
        <maxDRAC time="227.40" position="-2.19,-0.81" type="11" value="0.22" speed="5.86"/>
        <PET time="230.19" position="-4.85,-0.73" type="17" value="1.41" speed="8.30"/>
    </conflict>
    <conflict begin="222.30" end="240.50" ego="bg_r_W_in_N_out.5" foe="bg_r_N_in_E_out.6">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="227.10" position="-0.73,4.82" type="10" value="0.03" speed="0.13"/>
        <PET time="233.35" position="-0.73,4.82" type="17" value="1.42" speed="13.53"/>
    </conflict>
    <conflict begin="179.60" end="242.80" ego="av53" foe="av55">
        <minTTC time="197.00" position="5.25,-27.20" type="3" value="1.44" speed="0.10"/>
        <maxDRAC time="197.00" position="5.25,-27.20" type="3" value="2.39" speed="0.10"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="180.00" end="206.80" ego="av53" foe="bg_r_S_in_N_out.5">
        <minTTC time="195.80" position="5.25,-16.10" type="2" value="1.47" speed="6.30"/>
        <maxDRAC time="195.80" position="5.25,-16.10" type="2" value="2.14" speed="6.30"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="222.30" end="237.30" ego="bg_r_N_in_E_out.6" foe="bg_r_W_in_N_out.5">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="227.10" position="-0.73,4.82" type="11" value="0.03" speed="1.94"/>
        <PET time="233.35" position="-0.73,4.82" type="17" value="1.42" speed="7.05"/>
    </conflict>
    <conflict begin="223.50" end="245.20" ego="bg_r_N_in_S_out.6" foe="av61">
        <minTTC time="233.80" position="-0.85,5.25" type="10" value="1.41" speed="4.31"/>
        <maxDRAC time="233.80" position="-0.85,5.25" type="10" value="1.34" speed="4.31"/>
        <PET time="241.99" position="-1.75,6.18" type="17" value="2.40" speed="6.53"/>
    </conflict>
    <conflict begin="208.20" end="248.50" ego="av61" foe="av62">
        <minTTC time="213.20" position="26.23,5.25" type="3" value="1.39" speed="0.04"/>
        <maxDRAC time="213.10" position="26.24,5.25" type="3" value="2.60" speed="0.28"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="208.20" end="248.50" ego="av62" foe="av61">
        <minTTC time="213.20" position="26.23,5.25" type="2" value="1.39" speed="7.08"/>
        <maxDRAC time="213.10" position="26.24,5.25" type="2" value="2.60" speed="7.68"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="222.40" end="244.90" ego="bg_r_E_in_S_out.6" foe="av55">
        <minTTC time="237.00" position="5.25,-0.18" type="10" value="1.25" speed="3.14"/>
        <maxDRAC time="237.00" position="5.25,-0.18" type="10" value="2.50" speed="3.14"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="223.50" end="249.70" ego="av61" foe="bg_r_N_in_S_out.6">
        <minTTC time="233.80" position="-0.85,5.25" type="11" value="1.41" speed="6.30"/>
        <maxDRAC time="233.80" position="-0.85,5.25" type="11" value="1.34" speed="6.30"/>
        <PET time="241.99" position="-1.75,6.18" type="17" value="2.40" speed="8.30"/>
    </conflict>
    <conflict begin="222.40" end="244.90" ego="av55" foe="bg_r_E_in_S_out.6">
        <minTTC time="237.00" position="5.25,-0.18" type="11" value="1.25" speed="6.30"/>
        <maxDRAC time="237.00" position="5.25,-0.18" type="11" value="2.50" speed="6.30"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="218.70" end="300.00" ego="av62" foe="av66">
        <minTTC time="227.90" position="36.49,5.25" type="3" value="1.43" speed="0.00"/>
        <maxDRAC time="227.80" position="36.49,5.25" type="3" value="2.78" speed="0.00"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="271.20" end="302.30" ego="av80" foe="av79">
        <minTTC time="285.00" position="-27.01,-5.25" type="2" value="1.48" speed="8.10"/>
        <maxDRAC time="285.00" position="-27.01,-5.25" type="2" value="2.70" speed="8.10"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="278.80" end="304.10" ego="bg_r_W_in_S_out.7" foe="av79">
        <minTTC time="283.50" position="-16.10,-5.25" type="3" value="1.39" speed="0.00"/>
        <maxDRAC time="283.40" position="-16.10,-5.25" type="3" value="2.86" speed="0.00"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="263.30" end="305.90" ego="bg_r_W_in_E_out.7" foe="av75">
        <minTTC time="267.90" position="-16.10,-1.75" type="3" value="1.49" speed="0.00"/>
        <maxDRAC time="267.80" position="-16.10,-1.75" type="3" value="2.68" speed="0.00"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="218.70" end="300.00" ego="av66" foe="av62">
        <minTTC time="227.90" position="36.49,5.25" type="2" value="1.43" speed="7.68"/>
        <maxDRAC time="227.80" position="36.49,5.25" type="2" value="2.78" speed="8.09"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="257.10" end="314.40" ego="av72" foe="bg_r_E_in_S_out.7">
        <minTTC time="258.90" position="-0.45,-4.28" type="12" value="2.57" speed="0.00"/>
        <maxDRAC time="258.90" position="-0.45,-4.28" type="12" value="3.02" speed="0.00"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="271.20" end="316.70" ego="av79" foe="av80">
        <minTTC time="285.00" position="-27.01,-5.25" type="3" value="1.48" speed="0.10"/>
        <maxDRAC time="285.00" position="-27.01,-5.25" type="3" value="2.70" speed="0.10"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="278.80" end="304.10" ego="av79" foe="bg_r_W_in_S_out.7">
        <minTTC time="283.50" position="-16.10,-5.25" type="2" value="1.39" speed="7.68"/>
        <maxDRAC time="283.40" position="-16.10,-5.25" type="2" value="2.86" speed="8.10"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="257.60" end="324.80" ego="av67" foe="bg_r_N_in_E_out.7">
        <minTTC time="259.80" position="-0.73,4.85" type="12" value="2.01" speed="0.00"/>
        <maxDRAC time="259.80" position="-0.73,4.85" type="12" value="3.55" speed="0.00"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="286.80" end="332.10" ego="av86" foe="bg_r_S_in_E_out.7">
        <minTTC time="291.50" position="5.25,-46.02" type="2" value="1.39" speed="7.68"/>
        <maxDRAC time="291.40" position="5.25,-46.02" type="2" value="2.87" speed="8.10"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="286.80" end="339.00" ego="bg_r_S_in_E_out.7" foe="av86">
        <minTTC time="291.50" position="5.25,-46.02" type="3" value="1.39" speed="0.00"/>
        <maxDRAC time="291.40" position="5.25,-46.02" type="3" value="2.87" speed="0.00"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="291.00" end="338.60" ego="av86" foe="bg_r_E_in_W_out.6">
        <minTTC time="330.40" position="5.25,0.85" type="13" value="3.48" speed="4.94"/>
        <maxDRAC time="330.40" position="5.25,0.85" type="13" value="0.68" speed="4.94"/>
        <PET time="332.72" position="5.25,0.85" type="17" value="1.33" speed="8.30"/>
    </conflict>
    <conflict begin="257.40" end="307.70" ego="bg_r_E_in_S_out.7" foe="av72">
        <minTTC time="258.90" position="-0.45,-4.28" type="13" value="2.57" speed="15.50"/>
        <maxDRAC time="258.90" position="-0.45,-4.28" type="13" value="3.02" speed="15.50"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="257.90" end="341.40" ego="bg_r_E_in_S_out.7" foe="bg_r_N_in_E_out.7">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="259.00" position="4.82,0.73" type="11" value="3.61" speed="15.05"/>
        <PET time="337.48" position="4.82,0.73" type="17" value="1.47" speed="7.11"/>
    </conflict>
    <conflict begin="290.40" end="338.60" ego="bg_r_E_in_W_out.6" foe="av86">
        <minTTC time="330.40" position="5.25,0.85" type="12" value="3.48" speed="0.26"/>
        <maxDRAC time="330.40" position="5.25,0.85" type="12" value="0.68" speed="0.26"/>
        <PET time="332.72" position="5.25,0.85" type="17" value="1.33" speed="6.79"/>
    </conflict>
    <conflict begin="257.90" end="324.80" ego="bg_r_N_in_E_out.7" foe="av67">
        <minTTC time="259.80" position="-0.73,4.85" type="13" value="2.01" speed="14.29"/>
        <maxDRAC time="259.80" position="-0.73,4.85" type="13" value="3.55" speed="14.29"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="257.90" end="344.60" ego="bg_r_N_in_E_out.7" foe="bg_r_E_in_S_out.7">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="259.00" position="4.82,0.73" type="10" value="3.61" speed="14.27"/>
        <PET time="337.48" position="4.82,0.73" type="17" value="1.47" speed="13.23"/>
    </conflict>
    <conflict begin="259.10" end="345.80" ego="bg_r_N_in_E_out.7" foe="bg_r_E_in_W_out.7">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="259.90" position="-0.10,3.65" type="11" value="3.38" speed="13.93"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="263.30" end="299.00" ego="av75" foe="bg_r_W_in_E_out.7">
        <minTTC time="267.90" position="-16.10,-1.75" type="2" value="1.49" speed="7.68"/>
        <maxDRAC time="267.80" position="-16.10,-1.75" type="2" value="2.68" speed="8.10"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="259.10" end="356.90" ego="bg_r_N_in_S_out.7" foe="bg_r_E_in_W_out.7">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="260.20" position="-0.85,1.75" type="10" value="1.42" speed="8.70"/>
        <PET time="352.95" position="-1.75,6.15" type="17" value="1.44" speed="6.74"/>
    </conflict>
    <conflict begin="259.10" end="341.40" ego="bg_r_E_in_W_out.7" foe="bg_r_N_in_E_out.7">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="259.90" position="-0.10,3.65" type="10" value="3.38" speed="12.84"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="259.10" end="360.60" ego="bg_r_E_in_W_out.7" foe="bg_r_N_in_S_out.7">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="260.20" position="-0.85,1.75" type="11" value="1.42" speed="12.48"/>
        <PET time="352.95" position="-1.75,6.15" type="17" value="1.44" speed="12.88"/>
    </conflict>
    <conflict begin="333.70" end="361.90" ego="av78" foe="bg_r_W_in_E_out.9">
        <minTTC time="361.80" position="-5.25,-4.35" type="13" value="0.08" speed="5.75"/>
        <maxDRAC time="361.80" position="-5.25,-4.35" type="13" value="7.34" speed="5.75"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="282.80" end="365.90" ego="bg_r_E_in_N_out.7" foe="av84">
        <minTTC time="287.50" position="62.34,5.25" type="3" value="1.42" speed="0.00"/>
        <maxDRAC time="287.40" position="62.34,5.25" type="3" value="2.80" speed="0.00"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="297.40" end="360.60" ego="bg_r_W_in_E_out.8" foe="bg_r_N_in_S_out.7">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="335.10" position="-1.75,-4.35" type="10" value="0.00" speed="0.00"/>
        <PET time="356.47" position="-2.65,-1.75" type="17" value="1.33" speed="7.30"/>
    </conflict>
    <conflict begin="297.40" end="363.40" ego="bg_r_N_in_S_out.7" foe="bg_r_W_in_E_out.8">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="335.10" position="-1.75,-4.35" type="11" value="0.00" speed="1.71"/>
        <PET time="356.47" position="-2.65,-1.75" type="17" value="1.33" speed="12.76"/>
    </conflict>
    <conflict begin="280.80" end="369.40" ego="av85" foe="av84">
        <minTTC time="289.00" position="73.49,5.25" type="2" value="1.48" speed="8.10"/>
        <maxDRAC time="289.00" position="73.49,5.25" type="2" value="2.70" speed="8.10"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="335.70" end="369.30" ego="bg_r_E_in_S_out.8" foe="bg_r_W_in_E_out.9">
        <minTTC time="344.70" position="-1.87,-5.25" type="10" value="9.88" speed="4.05"/>
        <maxDRAC time="345.90" position="-1.87,-5.25" type="10" value="0.36" speed="4.37"/>
        <PET time="362.54" position="-1.87,-5.25" type="17" value="1.37" speed="13.68"/>
    </conflict>
    <conflict begin="280.80" end="372.60" ego="av84" foe="av85">
        <minTTC time="289.00" position="73.49,5.25" type="3" value="1.48" speed="0.10"/>
        <maxDRAC time="289.00" position="73.49,5.25" type="3" value="2.70" speed="0.10"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="282.80" end="359.80" ego="av84" foe="bg_r_E_in_N_out.7">
        <minTTC time="287.50" position="62.34,5.25" type="2" value="1.42" speed="7.68"/>
        <maxDRAC time="287.40" position="62.34,5.25" type="2" value="2.80" speed="8.10"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="330.00" end="373.30" ego="bg_r_W_in_E_out.9" foe="bg_r_S_in_N_out.8">
        <minTTC time="352.30" position="4.35,-5.25" type="11" value="4.03" speed="4.38"/>
        <maxDRAC time="330.00" position="0.85,-5.25" type="11" value="0.86" speed="10.44"/>
        <PET time="365.69" position="5.25,-6.15" type="17" value="1.42" speed="14.34"/>
    </conflict>
    <conflict begin="333.70" end="361.90" ego="bg_r_W_in_E_out.9" foe="av78">
        <minTTC time="361.80" position="-5.25,-4.35" type="12" value="0.08" speed="4.20"/>
        <maxDRAC time="361.80" position="-5.25,-4.35" type="12" value="7.34" speed="4.20"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="335.70" end="366.20" ego="bg_r_W_in_E_out.9" foe="bg_r_E_in_S_out.8">
        <minTTC time="344.70" position="-1.87,-5.25" type="11" value="9.88" speed="2.68"/>
        <maxDRAC time="345.90" position="-1.87,-5.25" type="11" value="0.36" speed="4.07"/>
        <PET time="362.54" position="-1.87,-5.25" type="17" value="1.37" speed="7.75"/>
    </conflict>
    <conflict begin="294.80" end="375.60" ego="av83" foe="av90">
        <minTTC time="299.50" position="-5.25,65.42" type="3" value="1.43" speed="0.00"/>
        <maxDRAC time="299.40" position="-5.25,65.42" type="3" value="2.79" speed="0.00"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="330.00" end="369.30" ego="bg_r_S_in_N_out.8" foe="bg_r_W_in_E_out.9">
        <minTTC time="352.30" position="4.35,-5.25" type="10" value="4.03" speed="3.27"/>
        <maxDRAC time="330.00" position="0.85,-5.25" type="10" value="0.86" speed="1.99"/>
        <PET time="365.69" position="5.25,-6.15" type="17" value="1.42" speed="6.64"/>
    </conflict>
    <conflict begin="286.80" end="384.00" ego="av87" foe="av89">
        <minTTC time="384.00" position="16.20,5.25" type="3" value="1.49" speed="0.15"/>
        <maxDRAC time="383.90" position="16.21,5.25" type="3" value="2.31" speed="0.47"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="286.80" end="384.00" ego="av89" foe="av87">
        <minTTC time="384.00" position="16.20,5.25" type="2" value="1.49" speed="7.00"/>
        <maxDRAC time="383.90" position="16.21,5.25" type="2" value="2.31" speed="7.57"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="297.70" end="380.60" ego="bg_r_E_in_W_out.8" foe="bg_r_W_in_N_out.7">
        <minTTC time="350.10" position="1.87,5.25" type="11" value="120.94" speed="0.30"/>
        <maxDRAC time="297.70" position="1.10,1.75" type="11" value="0.08" speed="3.08"/>
        <PET time="376.89" position="1.87,5.25" type="17" value="1.30" speed="7.94"/>
    </conflict>
    <conflict begin="297.70" end="383.60" ego="bg_r_W_in_N_out.7" foe="bg_r_E_in_W_out.8">
        <minTTC time="350.10" position="1.87,5.25" type="10" value="120.94" speed="0.25"/>
        <maxDRAC time="297.70" position="1.10,1.75" type="10" value="0.08" speed="2.63"/>
        <PET time="376.89" position="1.87,5.25" type="17" value="1.30" speed="13.36"/>
    </conflict>
    <conflict begin="294.80" end="375.60" ego="av90" foe="av83">
        <minTTC time="299.50" position="-5.25,65.42" type="2" value="1.43" speed="7.68"/>
        <maxDRAC time="299.40" position="-5.25,65.42" type="2" value="2.79" speed="8.10"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="325.60" end="393.20" ego="av96" foe="bg_r_S_in_W_out.7">
        <minTTC time="364.50" position="0.73,-4.85" type="10" value="1.48" speed="7.28"/>
        <maxDRAC time="364.20" position="0.81,-2.19" type="11" value="2.38" speed="7.52"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="325.60" end="393.20" ego="bg_r_S_in_W_out.7" foe="av96">
        <minTTC time="364.50" position="0.73,-4.85" type="11" value="1.48" speed="2.70"/>
        <maxDRAC time="364.20" position="0.81,-2.19" type="10" value="2.38" speed="2.05"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
</SSMLog>
