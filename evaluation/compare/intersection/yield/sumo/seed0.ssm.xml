<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-17T09:40:45.775526+00:00 by Eclipse SUMO libsumo 1.28.0
<libsumoConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/libsumoConfiguration.xsd">

    <input>
        <net-file value="/tmp/wtcmp/networks/intersection.net.xml"/>
        <route-files value="/tmp/wtcmp/routes/intersection.rou.xml,/tmp/mach3-sumo-7w2ca2oa/intersection.background.rou.xml"/>
    </input>

    <output>
        <queue-output value="/tmp/wtcmp/evaluation/compare/intersection/yield/sumo/seed0.queue.xml"/>
        <queue-output.aggregation value="60"/>
        <queue-output.percentile value="95"/>
        <tripinfo-output value="/tmp/wtcmp/evaluation/compare/intersection/yield/sumo/seed0.tripinfo.xml"/>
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
        <device.ssm.file value="/tmp/wtcmp/evaluation/compare/intersection/yield/sumo/seed0.ssm.xml"/>
    </ssm_device>

    <random_number>
        <seed value="0"/>
    </random_number>

</libsumoConfiguration>
-->

<SSMLog>
    <conflict begin="5.80" end="19.40" ego="bg_r_E_in_S_out.0" foe="bg_r_W_in_E_out.0">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="5.80" position="-1.87,-5.25" type="10" value="3.56" speed="14.55"/>
        <PET time="15.24" position="-0.46,-4.31" type="17" value="1.59" speed="8.86"/>
    </conflict>
    <conflict begin="6.00" end="19.80" ego="bg_r_N_in_E_out.0" foe="bg_r_W_in_N_out.0">
        <minTTC time="6.20" position="-0.73,4.82" type="11" value="3.78" speed="14.06"/>
        <maxDRAC time="7.00" position="-0.81,2.19" type="10" value="3.08" speed="13.98"/>
        <PET time="15.87" position="-0.73,4.82" type="17" value="1.39" speed="7.16"/>
    </conflict>
    <conflict begin="6.00" end="21.10" ego="bg_r_E_in_S_out.0" foe="bg_r_N_in_E_out.0">
        <minTTC time="7.70" position="2.19,0.81" type="10" value="2.64" speed="14.30"/>
        <maxDRAC time="7.90" position="4.82,0.73" type="11" value="3.28" speed="13.41"/>
        <PET time="16.72" position="2.19,0.81" type="17" value="1.57" speed="11.70"/>
    </conflict>
    <conflict begin="6.00" end="21.10" ego="bg_r_N_in_E_out.0" foe="bg_r_E_in_S_out.0">
        <minTTC time="7.70" position="2.19,0.81" type="11" value="2.64" speed="14.06"/>
        <maxDRAC time="7.90" position="4.82,0.73" type="10" value="3.28" speed="14.05"/>
        <PET time="16.72" position="2.19,0.81" type="17" value="1.57" speed="8.55"/>
    </conflict>
    <conflict begin="5.80" end="21.10" ego="bg_r_W_in_E_out.0" foe="bg_r_E_in_S_out.0">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="5.80" position="-1.87,-5.25" type="11" value="3.56" speed="17.15"/>
        <PET time="15.24" position="-0.46,-4.31" type="17" value="1.59" speed="12.46"/>
    </conflict>
    <conflict begin="6.00" end="23.00" ego="bg_r_W_in_N_out.0" foe="bg_r_N_in_E_out.0">
        <minTTC time="6.20" position="-0.73,4.82" type="10" value="3.78" speed="15.55"/>
        <maxDRAC time="7.00" position="-0.81,2.19" type="11" value="3.08" speed="15.12"/>
        <PET time="15.87" position="-0.73,4.82" type="17" value="1.39" speed="13.45"/>
    </conflict>
    <conflict begin="8.00" end="23.30" ego="bg_r_W_in_E_out.0" foe="bg_r_S_in_N_out.0">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="11.70" position="1.75,-6.15" type="10" value="3.11" speed="3.90"/>
        <PET time="17.93" position="1.75,-6.15" type="17" value="3.94" speed="17.54"/>
    </conflict>
    <conflict begin="6.90" end="22.00" ego="bg_r_W_in_N_out.0" foe="bg_r_N_in_S_out.0">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="7.00" position="-6.24,-1.11" type="11" value="3.53" speed="15.12"/>
        <PET time="15.50" position="-5.25,0.18" type="17" value="1.88" speed="12.46"/>
    </conflict>
    <conflict begin="6.90" end="19.80" ego="bg_r_N_in_S_out.0" foe="bg_r_W_in_N_out.0">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="7.00" position="-6.24,-1.11" type="10" value="3.53" speed="12.17"/>
        <PET time="15.50" position="-5.25,0.18" type="17" value="1.88" speed="8.45"/>
    </conflict>
    <conflict begin="13.40" end="28.70" ego="av1" foe="bg_r_E_in_W_out.0">
        <minTTC time="21.10" position="0.46,4.31" type="11" value="0.96" speed="5.18"/>
        <maxDRAC time="20.80" position="0.46,4.31" type="11" value="2.82" speed="6.89"/>
        <PET time="24.50" position="0.46,4.31" type="17" value="1.59" speed="7.21"/>
    </conflict>
    <conflict begin="8.00" end="28.70" ego="bg_r_S_in_N_out.0" foe="bg_r_E_in_W_out.0">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="11.70" position="1.75,4.35" type="11" value="1.70" speed="9.90"/>
        <PET time="21.77" position="2.65,5.25" type="17" value="1.23" speed="10.60"/>
    </conflict>
    <conflict begin="8.00" end="19.40" ego="bg_r_S_in_N_out.0" foe="bg_r_W_in_E_out.0">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="11.70" position="1.75,-6.15" type="11" value="3.11" speed="9.90"/>
        <PET time="17.93" position="1.75,-6.15" type="17" value="3.94" speed="6.61"/>
    </conflict>
    <conflict begin="8.00" end="25.60" ego="bg_r_E_in_W_out.0" foe="bg_r_S_in_N_out.0">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="11.70" position="1.75,4.35" type="10" value="1.70" speed="3.21"/>
        <PET time="21.77" position="2.65,5.25" type="17" value="1.23" speed="7.74"/>
    </conflict>
    <conflict begin="13.40" end="30.70" ego="bg_r_E_in_W_out.0" foe="av1">
        <minTTC time="21.10" position="0.46,4.31" type="10" value="0.96" speed="4.12"/>
        <maxDRAC time="20.80" position="0.46,4.31" type="10" value="2.82" speed="3.41"/>
        <PET time="24.50" position="0.46,4.31" type="17" value="1.59" speed="12.77"/>
    </conflict>
    <conflict begin="23.40" end="38.00" ego="av10" foe="av4">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="27.40" position="-0.45,-4.28" type="10" value="0.93" speed="5.79"/>
        <PET time="32.13" position="-0.45,-4.28" type="17" value="0.33" speed="5.79"/>
    </conflict>
    <conflict begin="8.80" end="41.20" ego="av0" foe="av5">
        <minTTC time="22.00" position="25.51,5.25" type="3" value="1.49" speed="0.04"/>
        <maxDRAC time="21.90" position="25.52,5.25" type="3" value="2.44" speed="0.28"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="8.80" end="41.20" ego="av5" foe="av0">
        <minTTC time="22.00" position="25.51,5.25" type="2" value="1.49" speed="7.08"/>
        <maxDRAC time="21.90" position="25.52,5.25" type="2" value="2.44" speed="7.68"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="26.20" end="41.30" ego="av11" foe="av5">
        <minTTC time="30.60" position="-4.32,5.25" type="10" value="53.48" speed="8.10"/>
        <maxDRAC time="31.10" position="-5.25,6.18" type="11" value="0.47" speed="5.59"/>
        <PET time="35.34" position="-4.32,5.25" type="17" value="1.26" speed="8.30"/>
    </conflict>
    <conflict begin="23.40" end="37.90" ego="av4" foe="av10">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="27.40" position="-0.45,-4.28" type="11" value="0.93" speed="7.06"/>
        <PET time="32.13" position="-0.45,-4.28" type="17" value="0.33" speed="8.25"/>
    </conflict>
    <conflict begin="10.80" end="52.90" ego="av5" foe="av7">
        <minTTC time="23.40" position="36.97,5.25" type="3" value="1.48" speed="0.10"/>
        <maxDRAC time="23.40" position="36.97,5.25" type="3" value="2.70" speed="0.10"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="26.20" end="40.40" ego="av5" foe="av11">
        <minTTC time="30.60" position="-4.32,5.25" type="11" value="53.48" speed="0.46"/>
        <maxDRAC time="31.10" position="-5.25,6.18" type="10" value="0.47" speed="1.46"/>
        <PET time="35.34" position="-4.32,5.25" type="17" value="1.26" speed="8.13"/>
    </conflict>
    <conflict begin="10.80" end="52.90" ego="av7" foe="av5">
        <minTTC time="23.40" position="36.97,5.25" type="2" value="1.48" speed="8.10"/>
        <maxDRAC time="23.40" position="36.97,5.25" type="2" value="2.70" speed="8.10"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="6.80" end="54.60" ego="av2" foe="av3">
        <minTTC time="27.90" position="1.75,-24.03" type="3" value="1.47" speed="0.00"/>
        <maxDRAC time="27.80" position="1.75,-24.03" type="3" value="2.73" speed="0.00"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="6.80" end="54.60" ego="av3" foe="av2">
        <minTTC time="27.90" position="1.75,-24.03" type="2" value="1.47" speed="7.69"/>
        <maxDRAC time="27.80" position="1.75,-24.03" type="2" value="2.73" speed="8.10"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="33.40" end="63.30" ego="av12" foe="av14">
        <minTTC time="39.90" position="-5.25,15.63" type="3" value="1.45" speed="0.00"/>
        <maxDRAC time="39.80" position="-5.25,15.63" type="3" value="2.75" speed="0.00"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="33.40" end="63.30" ego="av14" foe="av12">
        <minTTC time="39.90" position="-5.25,15.63" type="2" value="1.45" speed="7.68"/>
        <maxDRAC time="39.80" position="-5.25,15.63" type="2" value="2.75" speed="8.10"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="68.00" end="89.20" ego="av23" foe="av21">
        <minTTC time="72.70" position="-5.25,26.30" type="2" value="1.36" speed="7.68"/>
        <maxDRAC time="72.60" position="-5.25,26.30" type="2" value="2.92" speed="8.10"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="69.80" end="89.20" ego="av23" foe="bg_r_W_in_E_out.1">
        <minTTC time="89.10" position="-5.25,-0.85" type="13" value="0.08" speed="2.46"/>
        <maxDRAC time="89.10" position="-5.25,-0.85" type="13" value="7.23" speed="2.46"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="44.40" end="87.80" ego="bg_r_N_in_S_out.1" foe="bg_r_W_in_N_out.1">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="44.40" position="-1.75,3.60" type="11" value="3.03" speed="12.85"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="54.80" end="88.90" ego="bg_r_N_in_S_out.1" foe="av21">
        <minTTC time="59.50" position="-5.25,16.10" type="3" value="1.39" speed="0.00"/>
        <maxDRAC time="59.40" position="-5.25,16.10" type="3" value="2.86" speed="0.00"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="54.80" end="88.90" ego="av21" foe="bg_r_N_in_S_out.1">
        <minTTC time="59.50" position="-5.25,16.10" type="2" value="1.39" speed="7.68"/>
        <maxDRAC time="59.40" position="-5.25,16.10" type="2" value="2.86" speed="8.10"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="42.90" end="90.40" ego="bg_r_E_in_S_out.1" foe="bg_r_W_in_E_out.1">
        <minTTC time="44.40" position="-1.10,-1.75" type="10" value="3.34" speed="13.39"/>
        <maxDRAC time="44.50" position="3.03,-0.25" type="11" value="3.16" speed="12.94"/>
        <PET time="89.37" position="-1.10,-1.75" type="17" value="8.36" speed="13.62"/>
    </conflict>
    <conflict begin="42.90" end="96.00" ego="bg_r_S_in_N_out.1" foe="bg_r_W_in_E_out.1">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="43.20" position="1.75,-2.65" type="11" value="1.44" speed="12.74"/>
        <PET time="92.41" position="5.25,-2.65" type="17" value="1.50" speed="6.65"/>
    </conflict>
    <conflict begin="42.90" end="86.70" ego="bg_r_W_in_E_out.1" foe="bg_r_E_in_S_out.1">
        <minTTC time="44.40" position="-1.10,-1.75" type="11" value="3.34" speed="12.29"/>
        <maxDRAC time="44.50" position="3.03,-0.25" type="10" value="3.16" speed="12.23"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="42.90" end="99.50" ego="bg_r_W_in_E_out.1" foe="bg_r_S_in_N_out.1">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="43.20" position="1.75,-2.65" type="10" value="1.44" speed="12.23"/>
        <PET time="92.41" position="5.25,-2.65" type="17" value="1.50" speed="12.23"/>
    </conflict>
    <conflict begin="69.80" end="89.20" ego="bg_r_W_in_E_out.1" foe="av23">
        <minTTC time="89.10" position="-5.25,-0.85" type="12" value="0.08" speed="5.76"/>
        <maxDRAC time="89.10" position="-5.25,-0.85" type="12" value="7.23" speed="5.76"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="53.60" end="102.10" ego="bg_r_W_in_S_out.1" foe="av19">
        <minTTC time="58.30" position="-16.10,-5.25" type="3" value="1.39" speed="0.00"/>
        <maxDRAC time="58.20" position="-16.10,-5.25" type="3" value="2.86" speed="0.00"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="68.00" end="89.20" ego="av21" foe="av23">
        <minTTC time="72.70" position="-5.25,26.30" type="3" value="1.36" speed="0.00"/>
        <maxDRAC time="72.60" position="-5.25,26.30" type="3" value="2.92" speed="0.00"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="46.00" end="99.50" ego="bg_r_S_in_N_out.1" foe="av16">
        <minTTC time="52.70" position="5.25,-16.10" type="3" value="1.49" speed="0.00"/>
        <maxDRAC time="52.60" position="5.25,-16.10" type="3" value="2.68" speed="0.00"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="50.30" end="104.60" ego="bg_r_N_in_E_out.1" foe="bg_r_E_in_W_out.1">
        <minTTC time="53.10" position="-1.11,6.24" type="11" value="5.65" speed="6.27"/>
        <maxDRAC time="52.30" position="-1.11,6.24" type="11" value="0.42" speed="5.90"/>
        <PET time="100.51" position="-1.11,6.24" type="17" value="1.48" speed="6.49"/>
    </conflict>
    <conflict begin="50.30" end="104.60" ego="bg_r_E_in_W_out.1" foe="bg_r_N_in_E_out.1">
        <minTTC time="53.10" position="-1.11,6.24" type="10" value="5.65" speed="3.08"/>
        <maxDRAC time="52.30" position="-1.11,6.24" type="10" value="0.42" speed="1.51"/>
        <PET time="100.51" position="-1.11,6.24" type="17" value="1.48" speed="13.14"/>
    </conflict>
    <conflict begin="62.40" end="109.00" ego="bg_r_E_in_W_out.1" foe="av22">
        <minTTC time="67.10" position="16.10,5.25" type="3" value="1.39" speed="0.00"/>
        <maxDRAC time="67.00" position="16.10,5.25" type="3" value="2.86" speed="0.00"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="87.50" end="104.00" ego="bg_r_E_in_W_out.1" foe="av26">
        <minTTC time="96.50" position="-4.32,5.25" type="13" value="3.42" speed="3.56"/>
        <maxDRAC time="96.50" position="-4.32,5.25" type="13" value="0.52" speed="3.56"/>
        <PET time="98.73" position="-4.32,5.25" type="17" value="1.38" speed="9.02"/>
    </conflict>
    <conflict begin="62.40" end="109.00" ego="av22" foe="bg_r_E_in_W_out.1">
        <minTTC time="67.10" position="16.10,5.25" type="2" value="1.39" speed="7.68"/>
        <maxDRAC time="67.00" position="16.10,5.25" type="2" value="2.86" speed="8.10"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="63.00" end="108.00" ego="av22" foe="bg_r_N_in_E_out.1">
        <minTTC time="100.30" position="0.18,5.25" type="11" value="0.68" speed="4.99"/>
        <maxDRAC time="100.20" position="0.18,5.25" type="11" value="3.46" speed="5.66"/>
        <PET time="103.25" position="0.18,5.25" type="17" value="1.47" speed="6.65"/>
    </conflict>
    <conflict begin="53.60" end="84.80" ego="av19" foe="bg_r_W_in_S_out.1">
        <minTTC time="58.30" position="-16.10,-5.25" type="2" value="1.39" speed="7.68"/>
        <maxDRAC time="58.20" position="-16.10,-5.25" type="2" value="2.86" speed="8.10"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="63.00" end="110.30" ego="bg_r_N_in_E_out.1" foe="av22">
        <minTTC time="100.30" position="0.18,5.25" type="10" value="0.68" speed="3.69"/>
        <maxDRAC time="100.20" position="0.18,5.25" type="10" value="3.46" speed="3.52"/>
        <PET time="103.25" position="0.18,5.25" type="17" value="1.47" speed="12.01"/>
    </conflict>
    <conflict begin="69.60" end="112.30" ego="bg_r_N_in_E_out.1" foe="av24">
        <minTTC time="74.30" position="-1.75,16.10" type="3" value="1.39" speed="0.00"/>
        <maxDRAC time="74.20" position="-1.75,16.10" type="3" value="2.86" speed="0.00"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="69.60" end="112.30" ego="av24" foe="bg_r_N_in_E_out.1">
        <minTTC time="74.30" position="-1.75,16.10" type="2" value="1.39" speed="7.68"/>
        <maxDRAC time="74.20" position="-1.75,16.10" type="2" value="2.86" speed="8.10"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="87.50" end="104.60" ego="av26" foe="bg_r_E_in_W_out.1">
        <minTTC time="96.50" position="-4.32,5.25" type="12" value="3.42" speed="4.06"/>
        <maxDRAC time="96.50" position="-4.32,5.25" type="12" value="0.52" speed="4.06"/>
        <PET time="98.73" position="-4.32,5.25" type="17" value="1.38" speed="8.04"/>
    </conflict>
    <conflict begin="46.00" end="93.40" ego="av16" foe="bg_r_S_in_N_out.1">
        <minTTC time="52.70" position="5.25,-16.10" type="2" value="1.49" speed="7.68"/>
        <maxDRAC time="52.60" position="5.25,-16.10" type="2" value="2.68" speed="8.10"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="38.40" end="123.90" ego="bg_r_W_in_N_out.1" foe="av18">
        <minTTC time="52.70" position="-23.70,-1.75" type="3" value="1.46" speed="0.11"/>
        <maxDRAC time="52.60" position="-23.72,-1.75" type="3" value="2.69" speed="0.12"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="44.40" end="84.70" ego="bg_r_W_in_N_out.1" foe="bg_r_N_in_S_out.1">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="44.40" position="-1.75,3.60" type="10" value="3.03" speed="11.96"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="38.40" end="123.90" ego="av18" foe="bg_r_W_in_N_out.1">
        <minTTC time="52.70" position="-23.70,-1.75" type="2" value="1.46" speed="7.68"/>
        <maxDRAC time="52.60" position="-23.72,-1.75" type="2" value="2.69" speed="8.10"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="80.20" end="126.60" ego="av20" foe="bg_r_E_in_W_out.2">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="110.20" position="6.17,5.25" type="10" value="0.00" speed="0.08"/>
        <PET time="118.96" position="6.18,5.25" type="17" value="1.47" speed="8.30"/>
    </conflict>
    <conflict begin="87.10" end="122.60" ego="bg_r_W_in_E_out.2" foe="av20">
        <minTTC time="114.40" position="4.32,-5.25" type="11" value="3.94" speed="3.10"/>
        <maxDRAC time="100.60" position="5.25,-6.15" type="10" value="0.43" speed="2.21"/>
        <PET time="117.49" position="4.33,-5.25" type="17" value="1.36" speed="8.40"/>
    </conflict>
    <conflict begin="87.10" end="122.60" ego="av20" foe="bg_r_W_in_E_out.2">
        <minTTC time="114.40" position="4.32,-5.25" type="10" value="3.94" speed="1.56"/>
        <maxDRAC time="100.60" position="5.25,-6.15" type="11" value="0.43" speed="3.85"/>
        <PET time="117.49" position="4.33,-5.25" type="17" value="1.36" speed="8.30"/>
    </conflict>
    <conflict begin="79.60" end="131.10" ego="bg_r_E_in_W_out.2" foe="av18">
        <minTTC time="119.00" position="1.90,5.25" type="11" value="1.01" speed="4.08"/>
        <maxDRAC time="118.70" position="0.46,4.31" type="10" value="2.75" speed="3.54"/>
        <PET time="122.43" position="0.46,4.31" type="17" value="1.58" speed="11.58"/>
    </conflict>
    <conflict begin="80.20" end="122.60" ego="bg_r_E_in_W_out.2" foe="av20">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="110.20" position="6.17,5.25" type="11" value="0.00" speed="0.45"/>
        <PET time="118.96" position="6.18,5.25" type="17" value="1.47" speed="6.58"/>
    </conflict>
    <conflict begin="115.30" end="130.40" ego="bg_r_E_in_W_out.2" foe="bg_r_N_in_E_out.3">
        <minTTC time="118.40" position="0.18,5.25" type="11" value="2.75" speed="2.91"/>
        <maxDRAC time="118.60" position="-1.11,6.24" type="10" value="3.04" speed="3.33"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="81.70" end="134.20" ego="bg_r_S_in_W_out.1" foe="bg_r_N_in_S_out.2">
        <minTTC time="119.20" position="-5.25,1.87" type="10" value="130.54" speed="2.71"/>
        <maxDRAC time="120.70" position="-4.31,0.46" type="11" value="0.06" speed="2.07"/>
        <PET time="127.48" position="-5.25,1.87" type="17" value="1.40" speed="11.98"/>
    </conflict>
    <conflict begin="79.60" end="126.60" ego="av18" foe="bg_r_E_in_W_out.2">
        <minTTC time="119.00" position="1.90,5.25" type="10" value="1.01" speed="5.86"/>
        <maxDRAC time="118.70" position="0.46,4.31" type="11" value="2.75" speed="6.80"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="81.70" end="131.10" ego="bg_r_N_in_S_out.2" foe="bg_r_S_in_W_out.1">
        <minTTC time="119.20" position="-5.25,1.87" type="11" value="130.54" speed="0.07"/>
        <maxDRAC time="120.70" position="-4.31,0.46" type="10" value="0.06" speed="0.24"/>
        <PET time="127.48" position="-5.25,1.87" type="17" value="1.40" speed="7.75"/>
    </conflict>
    <conflict begin="114.90" end="132.90" ego="bg_r_E_in_S_out.3" foe="av29">
        <minTTC time="124.20" position="6.27,1.12" type="11" value="1.45" speed="1.83"/>
        <maxDRAC time="119.30" position="6.27,1.12" type="11" value="0.57" speed="4.94"/>
        <PET time="128.87" position="6.27,1.12" type="17" value="1.85" speed="5.90"/>
    </conflict>
    <conflict begin="115.30" end="136.70" ego="bg_r_E_in_S_out.3" foe="bg_r_N_in_E_out.3">
        <minTTC time="116.60" position="2.19,0.81" type="10" value="3.92" speed="12.11"/>
        <maxDRAC time="117.80" position="4.82,0.73" type="11" value="3.22" speed="11.63"/>
        <PET time="134.65" position="2.19,0.81" type="17" value="4.03" speed="12.22"/>
    </conflict>
    <conflict begin="89.00" end="142.40" ego="bg_r_W_in_N_out.2" foe="av30">
        <minTTC time="123.00" position="-16.10,-1.75" type="3" value="1.35" speed="0.00"/>
        <maxDRAC time="123.00" position="-16.10,-1.75" type="3" value="2.61" speed="0.00"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="89.00" end="142.40" ego="av30" foe="bg_r_W_in_N_out.2">
        <minTTC time="123.00" position="-16.10,-1.75" type="2" value="1.35" speed="7.06"/>
        <maxDRAC time="123.00" position="-16.10,-1.75" type="2" value="2.61" speed="7.06"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="115.30" end="141.00" ego="bg_r_W_in_N_out.2" foe="bg_r_N_in_E_out.3">
        <minTTC time="115.70" position="-0.81,2.19" type="11" value="157.47" speed="0.17"/>
        <maxDRAC time="118.60" position="-0.73,4.82" type="10" value="2.76" speed="5.41"/>
        <PET time="133.74" position="-0.73,4.82" type="17" value="1.43" speed="13.17"/>
    </conflict>
    <conflict begin="114.90" end="132.90" ego="av29" foe="bg_r_E_in_S_out.3">
        <minTTC time="124.20" position="6.27,1.12" type="10" value="1.45" speed="5.47"/>
        <maxDRAC time="119.30" position="6.27,1.12" type="10" value="0.57" speed="1.79"/>
        <PET time="128.87" position="6.27,1.12" type="17" value="1.85" speed="8.29"/>
    </conflict>
    <conflict begin="115.30" end="136.70" ego="bg_r_N_in_E_out.3" foe="bg_r_E_in_S_out.3">
        <minTTC time="116.60" position="2.19,0.81" type="11" value="3.92" speed="11.56"/>
        <maxDRAC time="117.80" position="4.82,0.73" type="10" value="3.22" speed="11.26"/>
        <PET time="134.65" position="2.19,0.81" type="17" value="4.03" speed="8.04"/>
    </conflict>
    <conflict begin="115.30" end="126.60" ego="bg_r_N_in_E_out.3" foe="bg_r_E_in_W_out.2">
        <minTTC time="118.40" position="0.18,5.25" type="10" value="2.75" speed="10.72"/>
        <maxDRAC time="118.60" position="-1.11,6.24" type="11" value="3.04" speed="10.31"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="115.30" end="137.70" ego="bg_r_N_in_E_out.3" foe="bg_r_W_in_N_out.2">
        <minTTC time="115.70" position="-0.81,2.19" type="10" value="157.47" speed="11.56"/>
        <maxDRAC time="118.60" position="-0.73,4.82" type="11" value="2.76" speed="10.31"/>
        <PET time="133.74" position="-0.73,4.82" type="17" value="1.43" speed="6.97"/>
    </conflict>
    <conflict begin="130.10" end="146.70" ego="av37" foe="bg_r_N_in_W_out.3">
        <minTTC time="135.90" position="-5.25,16.10" type="2" value="1.39" speed="7.68"/>
        <maxDRAC time="135.80" position="-5.25,16.10" type="2" value="2.86" speed="8.10"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="117.80" end="146.60" ego="bg_r_S_in_N_out.3" foe="bg_r_E_in_W_out.3">
        <minTTC time="127.20" position="5.25,4.35" type="11" value="4.30" speed="6.81"/>
        <maxDRAC time="127.70" position="6.15,5.25" type="10" value="0.85" speed="6.82"/>
        <PET time="141.51" position="5.25,4.35" type="17" value="1.25" speed="9.23"/>
    </conflict>
    <conflict begin="116.90" end="146.60" ego="bg_r_S_in_N_out.2" foe="bg_r_E_in_W_out.3">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="118.80" position="2.65,1.75" type="10" value="0.82" speed="1.89"/>
        <PET time="139.71" position="2.65,5.25" type="17" value="1.19" speed="13.58"/>
    </conflict>
    <conflict begin="115.30" end="151.10" ego="bg_r_E_in_W_out.3" foe="av30">
        <minTTC time="138.60" position="0.46,4.31" type="10" value="1.31" speed="3.36"/>
        <maxDRAC time="138.70" position="0.46,4.31" type="10" value="1.13" speed="3.54"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="116.90" end="143.50" ego="bg_r_E_in_W_out.3" foe="bg_r_S_in_N_out.2">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="118.80" position="2.65,1.75" type="11" value="0.82" speed="7.62"/>
        <PET time="139.71" position="2.65,5.25" type="17" value="1.19" speed="7.50"/>
    </conflict>
    <conflict begin="117.80" end="146.60" ego="bg_r_E_in_W_out.3" foe="bg_r_S_in_N_out.3">
        <minTTC time="127.20" position="5.25,4.35" type="10" value="4.30" speed="3.07"/>
        <maxDRAC time="127.70" position="6.15,5.25" type="11" value="0.85" speed="3.31"/>
        <PET time="141.51" position="5.25,4.35" type="17" value="1.25" speed="10.71"/>
    </conflict>
    <conflict begin="130.10" end="153.60" ego="bg_r_N_in_W_out.3" foe="av37">
        <minTTC time="135.90" position="-5.25,16.10" type="3" value="1.39" speed="0.00"/>
        <maxDRAC time="135.80" position="-5.25,16.10" type="3" value="2.86" speed="0.00"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="115.30" end="146.60" ego="av30" foe="bg_r_E_in_W_out.3">
        <minTTC time="138.60" position="0.46,4.31" type="11" value="1.31" speed="4.10"/>
        <maxDRAC time="138.70" position="0.46,4.31" type="11" value="1.13" speed="3.39"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="125.60" end="212.40" ego="av35" foe="av38">
        <minTTC time="137.10" position="-49.32,-1.75" type="3" value="1.49" speed="0.00"/>
        <maxDRAC time="137.00" position="-49.32,-1.75" type="3" value="2.69" speed="0.00"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="125.60" end="212.40" ego="av38" foe="av35">
        <minTTC time="137.10" position="-49.32,-1.75" type="2" value="1.49" speed="7.70"/>
        <maxDRAC time="137.00" position="-49.32,-1.75" type="2" value="2.69" speed="8.11"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="154.10" end="229.60" ego="av42" foe="av44">
        <minTTC time="158.70" position="5.25,-31.53" type="3" value="1.46" speed="0.00"/>
        <maxDRAC time="158.60" position="5.25,-31.53" type="3" value="2.73" speed="0.00"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="173.00" end="229.60" ego="av42" foe="av49">
        <minTTC time="229.60" position="5.25,4.32" type="13" value="0.48" speed="6.99"/>
        <maxDRAC time="229.60" position="5.25,4.32" type="13" value="7.29" speed="6.99"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="173.40" end="229.60" ego="av42" foe="av50">
        <minTTC time="229.40" position="5.25,-0.21" type="13" value="0.03" speed="7.89"/>
        <maxDRAC time="229.20" position="5.25,-0.21" type="13" value="16.22" speed="7.74"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="172.20" end="229.60" ego="av50" foe="bg_r_E_in_S_out.4">
        <minTTC time="177.50" position="16.10,1.75" type="2" value="1.39" speed="7.68"/>
        <maxDRAC time="177.40" position="16.10,1.75" type="2" value="2.86" speed="8.10"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="173.40" end="229.60" ego="av50" foe="av42">
        <minTTC time="229.40" position="5.25,-0.21" type="12" value="0.03" speed="0.00"/>
        <maxDRAC time="229.20" position="5.25,-0.21" type="12" value="16.22" speed="0.00"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="153.70" end="234.30" ego="bg_r_E_in_W_out.4" foe="av43">
        <minTTC time="222.60" position="-5.25,6.15" type="10" value="1.31" speed="3.56"/>
        <maxDRAC time="222.60" position="-5.25,6.15" type="10" value="1.96" speed="3.56"/>
        <PET time="227.27" position="-5.25,6.15" type="17" value="3.04" speed="12.81"/>
    </conflict>
    <conflict begin="173.00" end="229.60" ego="av49" foe="av42">
        <minTTC time="229.60" position="5.25,4.32" type="12" value="0.48" speed="0.57"/>
        <maxDRAC time="229.60" position="5.25,4.32" type="12" value="7.29" speed="0.57"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="153.70" end="229.30" ego="av43" foe="bg_r_E_in_W_out.4">
        <minTTC time="222.60" position="-5.25,6.15" type="11" value="1.31" speed="5.18"/>
        <maxDRAC time="222.60" position="-5.25,6.15" type="11" value="1.96" speed="5.18"/>
        <PET time="227.27" position="-5.25,6.15" type="17" value="3.04" speed="6.11"/>
    </conflict>
    <conflict begin="172.20" end="229.60" ego="bg_r_E_in_S_out.4" foe="av50">
        <minTTC time="177.50" position="16.10,1.75" type="3" value="1.39" speed="0.00"/>
        <maxDRAC time="177.40" position="16.10,1.75" type="3" value="2.86" speed="0.00"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="154.10" end="229.60" ego="av44" foe="av42">
        <minTTC time="158.70" position="5.25,-31.53" type="2" value="1.46" speed="7.68"/>
        <maxDRAC time="158.60" position="5.25,-31.53" type="2" value="2.73" speed="8.10"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="186.20" end="244.50" ego="bg_r_W_in_N_out.4" foe="bg_r_N_in_E_out.5">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="225.00" position="-0.81,2.19" type="11" value="0.14" speed="2.42"/>
        <PET time="237.29" position="-0.73,4.82" type="17" value="1.44" speed="13.13"/>
    </conflict>
    <conflict begin="186.20" end="241.20" ego="bg_r_N_in_E_out.5" foe="bg_r_W_in_N_out.4">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="225.00" position="-0.81,2.19" type="10" value="0.14" speed="0.73"/>
        <PET time="237.29" position="-0.73,4.82" type="17" value="1.44" speed="6.86"/>
    </conflict>
    <conflict begin="207.00" end="250.70" ego="av62" foe="bg_r_N_in_W_out.5">
        <minTTC time="245.00" position="-5.25,16.10" type="2" value="1.39" speed="6.30"/>
        <maxDRAC time="211.40" position="-5.25,51.32" type="2" value="2.57" speed="8.10"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="192.70" end="256.70" ego="av58" foe="bg_r_W_in_S_out.5">
        <minTTC time="197.50" position="-56.26,-5.25" type="2" value="1.35" speed="7.68"/>
        <maxDRAC time="197.40" position="-56.26,-5.25" type="2" value="2.94" speed="8.10"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="186.80" end="254.00" ego="av51" foe="av53">
        <minTTC time="191.50" position="-56.69,-1.75" type="3" value="1.40" speed="0.00"/>
        <maxDRAC time="191.40" position="-56.69,-1.75" type="3" value="2.85" speed="0.00"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="192.70" end="256.70" ego="bg_r_W_in_S_out.5" foe="av58">
        <minTTC time="197.50" position="-56.26,-5.25" type="3" value="1.35" speed="0.01"/>
        <maxDRAC time="197.40" position="-56.26,-5.25" type="3" value="2.94" speed="0.01"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="165.50" end="258.80" ego="av47" foe="bg_r_S_in_W_out.4">
        <minTTC time="178.60" position="1.75,-38.63" type="2" value="1.44" speed="6.30"/>
        <maxDRAC time="178.60" position="1.75,-38.63" type="2" value="2.18" speed="6.30"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="165.50" end="258.80" ego="bg_r_S_in_W_out.4" foe="av47">
        <minTTC time="178.60" position="1.75,-38.63" type="3" value="1.44" speed="0.02"/>
        <maxDRAC time="178.60" position="1.75,-38.63" type="3" value="2.18" speed="0.02"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="207.00" end="257.50" ego="bg_r_N_in_W_out.5" foe="av62">
        <minTTC time="245.00" position="-5.25,16.10" type="3" value="1.39" speed="0.00"/>
        <maxDRAC time="211.40" position="-5.25,51.32" type="3" value="2.57" speed="0.00"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="186.80" end="254.00" ego="av53" foe="av51">
        <minTTC time="191.50" position="-56.69,-1.75" type="2" value="1.40" speed="7.68"/>
        <maxDRAC time="191.40" position="-56.69,-1.75" type="2" value="2.85" speed="8.10"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="250.60" end="293.90" ego="bg_r_W_in_S_out.6" foe="av80">
        <minTTC time="261.00" position="-16.10,-5.25" type="3" value="1.37" speed="0.00"/>
        <maxDRAC time="261.00" position="-16.10,-5.25" type="3" value="2.39" speed="0.00"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="205.00" end="294.40" ego="av59" foe="av61">
        <minTTC time="209.90" position="61.86,1.75" type="3" value="1.49" speed="0.00"/>
        <maxDRAC time="209.80" position="61.86,1.75" type="3" value="2.69" speed="0.00"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="205.00" end="294.40" ego="av61" foe="av59">
        <minTTC time="209.90" position="61.86,1.75" type="2" value="1.49" speed="7.68"/>
        <maxDRAC time="209.80" position="61.86,1.75" type="2" value="2.69" speed="8.10"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="250.60" end="287.40" ego="av80" foe="bg_r_W_in_S_out.6">
        <minTTC time="261.00" position="-16.10,-5.25" type="2" value="1.37" speed="6.54"/>
        <maxDRAC time="261.00" position="-16.10,-5.25" type="2" value="2.39" speed="6.54"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="237.80" end="300.10" ego="av62" foe="av68">
        <minTTC time="291.30" position="-4.32,5.25" type="10" value="1.92" speed="4.04"/>
        <maxDRAC time="291.10" position="-4.32,5.25" type="10" value="1.04" speed="3.44"/>
        <PET time="294.09" position="-4.33,5.25" type="17" value="1.34" speed="8.30"/>
    </conflict>
    <conflict begin="237.80" end="299.10" ego="av68" foe="av62">
        <minTTC time="291.30" position="-4.32,5.25" type="11" value="1.92" speed="7.21"/>
        <maxDRAC time="291.10" position="-4.32,5.25" type="11" value="1.04" speed="6.88"/>
        <PET time="294.09" position="-4.33,5.25" type="17" value="1.34" speed="8.06"/>
    </conflict>
    <conflict begin="249.40" end="308.90" ego="av76" foe="bg_r_S_in_W_out.5">
        <minTTC time="255.20" position="-5.25,1.87" type="11" value="71.85" speed="0.46"/>
        <maxDRAC time="256.20" position="-5.25,1.87" type="11" value="0.12" speed="2.77"/>
        <PET time="302.52" position="-4.28,0.45" type="17" value="1.50" speed="8.30"/>
    </conflict>
    <conflict begin="216.90" end="310.80" ego="bg_r_S_in_N_out.5" foe="av65">
        <minTTC time="266.30" position="5.25,-16.10" type="3" value="1.47" speed="0.00"/>
        <maxDRAC time="266.20" position="5.25,-16.10" type="3" value="2.72" speed="0.00"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="249.40" end="311.20" ego="av76" foe="bg_r_W_in_E_out.6">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="288.90" position="-6.17,-5.25" type="10" value="0.05" speed="0.69"/>
        <PET time="303.11" position="-6.18,-5.25" type="17" value="1.34" speed="8.30"/>
    </conflict>
    <conflict begin="216.90" end="310.80" ego="av65" foe="bg_r_S_in_N_out.5">
        <minTTC time="266.30" position="5.25,-16.10" type="2" value="1.47" speed="7.69"/>
        <maxDRAC time="266.20" position="5.25,-16.10" type="2" value="2.72" speed="8.10"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="246.40" end="309.60" ego="av65" foe="bg_r_N_in_E_out.6">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="248.90" position="4.28,-0.45" type="10" value="0.05" speed="0.69"/>
        <PET time="303.32" position="4.28,-0.45" type="17" value="1.20" speed="8.30"/>
    </conflict>
    <conflict begin="249.00" end="312.80" ego="av75" foe="bg_r_N_in_S_out.6">
        <minTTC time="254.30" position="-1.75,33.43" type="2" value="1.42" speed="7.68"/>
        <maxDRAC time="254.20" position="-1.75,33.44" type="2" value="2.76" speed="8.10"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="249.40" end="306.90" ego="bg_r_S_in_W_out.5" foe="av76">
        <minTTC time="255.20" position="-5.25,1.87" type="10" value="71.85" speed="0.76"/>
        <maxDRAC time="256.20" position="-5.25,1.87" type="10" value="0.12" speed="2.13"/>
        <PET time="302.52" position="-4.28,0.45" type="17" value="1.50" speed="6.61"/>
    </conflict>
    <conflict begin="246.40" end="308.00" ego="bg_r_N_in_E_out.6" foe="av65">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="248.90" position="4.28,-0.45" type="11" value="0.05" speed="2.58"/>
        <PET time="303.32" position="4.28,-0.45" type="17" value="1.20" speed="6.95"/>
    </conflict>
    <conflict begin="249.40" end="306.90" ego="bg_r_W_in_E_out.6" foe="av76">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="288.90" position="-6.17,-5.25" type="11" value="0.05" speed="1.74"/>
        <PET time="303.11" position="-6.18,-5.25" type="17" value="1.34" speed="5.95"/>
    </conflict>
    <conflict begin="254.50" end="317.10" ego="av78" foe="bg_r_N_in_S_out.6">
        <minTTC time="310.20" position="-0.85,5.25" type="13" value="0.14" speed="0.88"/>
        <maxDRAC time="309.30" position="-0.85,5.25" type="11" value="4.57" speed="6.31"/>
        <PET time="311.16" position="-0.85,5.25" type="17" value="0.34" speed="6.11"/>
    </conflict>
    <conflict begin="261.60" end="309.60" ego="av76" foe="av84">
        <minTTC time="266.30" position="-5.25,36.71" type="3" value="1.37" speed="0.00"/>
        <maxDRAC time="266.20" position="-5.25,36.71" type="3" value="2.90" speed="0.00"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="254.50" end="318.70" ego="av78" foe="bg_r_S_in_N_out.6">
        <minTTC time="309.10" position="1.75,4.32" type="10" value="0.90" speed="7.55"/>
        <maxDRAC time="309.20" position="1.75,4.32" type="10" value="2.33" speed="6.98"/>
        <PET time="314.38" position="1.75,4.32" type="17" value="1.95" speed="8.30"/>
    </conflict>
    <conflict begin="249.00" end="319.10" ego="bg_r_N_in_S_out.6" foe="av75">
        <minTTC time="254.30" position="-1.75,33.43" type="3" value="1.42" speed="0.11"/>
        <maxDRAC time="254.20" position="-1.75,33.44" type="3" value="2.76" speed="0.12"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="254.50" end="318.70" ego="bg_r_N_in_S_out.6" foe="av78">
        <minTTC time="310.20" position="-0.85,5.25" type="12" value="0.14" speed="5.46"/>
        <maxDRAC time="309.30" position="-0.85,5.25" type="10" value="4.57" speed="3.70"/>
        <PET time="311.16" position="-0.85,5.25" type="17" value="0.34" speed="11.12"/>
    </conflict>
    <conflict begin="221.60" end="319.60" ego="av67" foe="av70">
        <minTTC time="269.50" position="5.25,-52.67" type="3" value="1.39" speed="0.26"/>
        <maxDRAC time="269.40" position="5.25,-52.70" type="3" value="2.79" speed="0.10"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="221.60" end="319.60" ego="av70" foe="av67">
        <minTTC time="269.50" position="5.25,-52.67" type="2" value="1.39" speed="7.54"/>
        <maxDRAC time="269.40" position="5.25,-52.70" type="2" value="2.79" speed="7.87"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="261.60" end="304.20" ego="av84" foe="av76">
        <minTTC time="266.30" position="-5.25,36.71" type="2" value="1.37" speed="7.68"/>
        <maxDRAC time="266.20" position="-5.25,36.71" type="2" value="2.90" speed="8.10"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="228.00" end="321.60" ego="av70" foe="av71">
        <minTTC time="319.40" position="5.25,-21.10" type="3" value="1.36" speed="0.00"/>
        <maxDRAC time="275.80" position="5.25,-55.07" type="3" value="2.74" speed="0.08"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="228.00" end="321.60" ego="av71" foe="av70">
        <minTTC time="319.40" position="5.25,-21.10" type="2" value="1.36" speed="7.06"/>
        <maxDRAC time="275.80" position="5.25,-55.07" type="2" value="2.74" speed="7.91"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="254.50" end="318.70" ego="bg_r_S_in_N_out.6" foe="av78">
        <minTTC time="309.10" position="1.75,4.32" type="11" value="0.90" speed="6.28"/>
        <maxDRAC time="309.20" position="1.75,4.32" type="11" value="2.33" speed="5.38"/>
        <PET time="314.38" position="1.75,4.32" type="17" value="1.95" speed="6.31"/>
    </conflict>
    <conflict begin="252.50" end="325.70" ego="bg_r_E_in_W_out.7" foe="av79">
        <minTTC time="271.10" position="53.28,1.75" type="3" value="1.38" speed="0.00"/>
        <maxDRAC time="271.00" position="53.28,1.75" type="3" value="2.89" speed="0.00"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="279.20" end="330.40" ego="bg_r_W_in_N_out.7" foe="av92">
        <minTTC time="283.90" position="-46.11,-1.75" type="3" value="1.38" speed="0.00"/>
        <maxDRAC time="283.80" position="-46.11,-1.75" type="3" value="2.89" speed="0.00"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="245.60" end="339.60" ego="av72" foe="av74">
        <minTTC time="334.20" position="5.25,-12.70" type="3" value="1.46" speed="0.08"/>
        <maxDRAC time="334.20" position="5.25,-12.70" type="3" value="2.74" speed="0.08"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="245.60" end="339.60" ego="av74" foe="av72">
        <minTTC time="334.20" position="5.25,-12.70" type="2" value="1.46" speed="8.09"/>
        <maxDRAC time="334.20" position="5.25,-12.70" type="2" value="2.74" speed="8.09"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="252.50" end="314.00" ego="av79" foe="bg_r_E_in_W_out.7">
        <minTTC time="271.10" position="53.28,1.75" type="2" value="1.38" speed="7.68"/>
        <maxDRAC time="271.00" position="53.28,1.75" type="2" value="2.89" speed="8.10"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="272.30" end="344.80" ego="av79" foe="bg_r_S_in_W_out.6">
        <minTTC time="328.20" position="0.81,-2.19" type="13" value="0.94" speed="3.31"/>
        <maxDRAC time="325.80" position="0.81,-2.19" type="13" value="1.87" speed="5.46"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="279.20" end="330.40" ego="av92" foe="bg_r_W_in_N_out.7">
        <minTTC time="283.90" position="-46.11,-1.75" type="2" value="1.38" speed="7.68"/>
        <maxDRAC time="283.80" position="-46.11,-1.75" type="2" value="2.89" speed="8.10"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="267.20" end="363.20" ego="av89" foe="av91">
        <minTTC time="275.40" position="-5.25,65.45" type="3" value="1.49" speed="0.08"/>
        <maxDRAC time="275.40" position="-5.25,65.45" type="3" value="2.70" speed="0.08"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="275.30" end="363.20" ego="av89" foe="bg_r_S_in_W_out.6">
        <minTTC time="325.00" position="-4.28,0.45" type="10" value="0.51" speed="5.66"/>
        <maxDRAC time="325.00" position="-4.28,0.45" type="10" value="6.21" speed="5.66"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="267.20" end="363.20" ego="av91" foe="av89">
        <minTTC time="275.40" position="-5.25,65.45" type="2" value="1.49" speed="8.10"/>
        <maxDRAC time="275.40" position="-5.25,65.45" type="2" value="2.70" speed="8.10"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="303.90" end="374.00" ego="av93" foe="bg_r_S_in_N_out.7">
        <minTTC time="370.90" position="3.65,0.10" type="11" value="0.83" speed="4.70"/>
        <maxDRAC time="371.00" position="3.65,0.10" type="11" value="2.83" speed="4.64"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="272.30" end="344.80" ego="bg_r_S_in_W_out.6" foe="av79">
        <minTTC time="328.20" position="0.81,-2.19" type="12" value="0.94" speed="0.00"/>
        <maxDRAC time="325.80" position="0.81,-2.19" type="12" value="1.87" speed="0.00"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="275.30" end="363.20" ego="bg_r_S_in_W_out.6" foe="av89">
        <minTTC time="325.00" position="-4.28,0.45" type="11" value="0.51" speed="6.37"/>
        <maxDRAC time="325.00" position="-4.28,0.45" type="11" value="6.21" speed="6.37"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="323.10" end="382.80" ego="bg_r_E_in_W_out.8" foe="bg_r_N_in_E_out.7">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="326.30" position="0.18,5.25" type="11" value="0.05" speed="3.23"/>
        <PET time="378.71" position="-1.11,6.24" type="17" value="1.47" speed="12.16"/>
    </conflict>
    <conflict begin="303.90" end="374.00" ego="bg_r_S_in_N_out.7" foe="av93">
        <minTTC time="370.90" position="3.65,0.10" type="10" value="0.83" speed="4.23"/>
        <maxDRAC time="371.00" position="3.65,0.10" type="10" value="2.83" speed="4.47"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="323.10" end="382.80" ego="bg_r_N_in_E_out.7" foe="bg_r_E_in_W_out.8">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="326.30" position="0.18,5.25" type="10" value="0.05" speed="0.20"/>
        <PET time="378.71" position="-1.11,6.24" type="17" value="1.47" speed="6.73"/>
    </conflict>
</SSMLog>
