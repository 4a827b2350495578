<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-20T01:00:59.737562+00:00 by Eclipse SUMO libsumo 1.28.0
<libsumoConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/libsumoConfiguration.xsd">

    <input>
        <net-file value="/work/main/networks/intersection.net.xml"/>
        <route-files value="/work/main/routes/intersection.rou.xml,/tmp/mach3-sumo-8xeqmoiw/intersection.background.rou.xml"/>
    </input>

    <output>
        <queue-output value="/work/main/evaluation/compare/intersection/yield/sumo/seed0.queue.xml"/>
        <queue-output.aggregation value="60"/>
        <queue-output.percentile value="95"/>
        <tripinfo-output value="/work/main/evaluation/compare/intersection/yield/sumo/seed0.tripinfo.xml"/>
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
        <device.ssm.file value="/work/main/evaluation/compare/intersection/yield/sumo/seed0.ssm.xml"/>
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
    <conflict begin="13.40" end="29.30" ego="av1" foe="bg_r_S_in_W_out.0">
        <minTTC time="20.50" position="-2.17,-0.83" type="10" value="6.09" speed="3.99"/>
        <maxDRAC time="18.20" position="-4.82,-0.73" type="11" value="1.62" speed="7.98"/>
        <PET time="24.45" position="-4.82,-0.73" type="17" value="0.52" speed="7.69"/>
    </conflict>
    <conflict begin="8.00" end="25.60" ego="bg_r_E_in_W_out.0" foe="bg_r_S_in_N_out.0">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="11.70" position="1.75,4.35" type="10" value="1.70" speed="3.21"/>
        <PET time="21.77" position="2.65,5.25" type="17" value="1.23" speed="7.74"/>
    </conflict>
    <conflict begin="13.40" end="31.60" ego="bg_r_S_in_W_out.0" foe="av1">
        <minTTC time="20.50" position="-2.17,-0.83" type="11" value="6.09" speed="1.75"/>
        <maxDRAC time="18.20" position="-4.82,-0.73" type="10" value="1.62" speed="3.21"/>
        <PET time="24.45" position="-4.82,-0.73" type="17" value="0.52" speed="11.47"/>
    </conflict>
    <conflict begin="23.40" end="34.70" ego="av10" foe="av4">
        <minTTC time="27.50" position="-1.90,-5.25" type="11" value="2.99" speed="8.30"/>
        <maxDRAC time="28.20" position="-0.45,-4.28" type="10" value="3.46" speed="8.10"/>
        <PET time="31.65" position="-1.90,-5.25" type="17" value="2.09" speed="6.30"/>
    </conflict>
    <conflict begin="22.90" end="38.70" ego="av4" foe="av10">
        <minTTC time="27.50" position="-1.90,-5.25" type="10" value="2.99" speed="4.67"/>
        <maxDRAC time="28.20" position="-0.45,-4.28" type="11" value="3.46" speed="5.52"/>
        <PET time="31.65" position="-1.90,-5.25" type="17" value="2.09" speed="8.30"/>
    </conflict>
    <conflict begin="42.90" end="59.60" ego="bg_r_E_in_S_out.1" foe="bg_r_W_in_E_out.1">
        <minTTC time="44.40" position="-1.10,-1.75" type="10" value="3.37" speed="13.39"/>
        <maxDRAC time="44.50" position="3.03,-0.25" type="11" value="3.16" speed="12.95"/>
        <PET time="52.94" position="-1.10,-1.75" type="17" value="1.67" speed="12.97"/>
    </conflict>
    <conflict begin="42.90" end="52.10" ego="bg_r_W_in_E_out.1" foe="av3">
        <minTTC time="45.30" position="-3.62,-1.75" type="13" value="2.26" speed="12.18"/>
        <maxDRAC time="45.80" position="-3.62,-1.75" type="13" value="3.00" speed="11.37"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="42.90" end="59.60" ego="bg_r_W_in_E_out.1" foe="av6">
        <minTTC time="52.30" position="0.10,-3.65" type="10" value="1.59" speed="4.80"/>
        <maxDRAC time="51.20" position="0.10,-3.65" type="10" value="0.63" speed="2.61"/>
        <PET time="53.92" position="0.10,-3.65" type="17" value="0.33" speed="10.65"/>
    </conflict>
    <conflict begin="42.90" end="57.00" ego="bg_r_W_in_E_out.1" foe="bg_r_E_in_S_out.1">
        <minTTC time="44.40" position="-1.10,-1.75" type="11" value="3.37" speed="12.17"/>
        <maxDRAC time="44.50" position="3.03,-0.25" type="10" value="3.16" speed="12.19"/>
        <PET time="52.94" position="-1.10,-1.75" type="17" value="1.67" speed="8.09"/>
    </conflict>
    <conflict begin="42.50" end="58.60" ego="av3" foe="bg_r_W_in_E_out.1">
        <minTTC time="45.30" position="-3.62,-1.75" type="12" value="2.26" speed="3.47"/>
        <maxDRAC time="45.80" position="-3.62,-1.75" type="12" value="3.00" speed="4.39"/>
        <PET time="52.50" position="-3.62,-1.75" type="17" value="6.38" speed="8.30"/>
    </conflict>
    <conflict begin="42.90" end="59.60" ego="av6" foe="bg_r_W_in_E_out.1">
        <minTTC time="52.30" position="0.10,-3.65" type="11" value="1.59" speed="1.95"/>
        <maxDRAC time="51.20" position="0.10,-3.65" type="11" value="0.63" speed="2.64"/>
        <PET time="53.92" position="0.10,-3.65" type="17" value="0.33" speed="5.74"/>
    </conflict>
    <conflict begin="43.60" end="67.30" ego="bg_r_N_in_S_out.1" foe="bg_r_E_in_W_out.1">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="44.50" position="-4.35,1.75" type="10" value="1.43" speed="6.73"/>
        <PET time="63.50" position="-5.25,2.65" type="17" value="1.18" speed="7.71"/>
    </conflict>
    <conflict begin="43.60" end="70.40" ego="bg_r_E_in_W_out.1" foe="bg_r_N_in_S_out.1">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="44.50" position="-4.35,1.75" type="11" value="1.43" speed="13.06"/>
        <PET time="63.50" position="-5.25,2.65" type="17" value="1.18" speed="13.58"/>
    </conflict>
    <conflict begin="44.40" end="73.80" ego="bg_r_N_in_E_out.1" foe="bg_r_W_in_N_out.1">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="44.50" position="-0.73,4.82" type="11" value="0.68" speed="6.69"/>
        <PET time="69.87" position="-0.73,4.82" type="17" value="1.43" speed="6.90"/>
    </conflict>
    <conflict begin="44.40" end="73.80" ego="bg_r_N_in_S_out.1" foe="bg_r_W_in_N_out.1">
        <minTTC time="52.40" position="-5.25,0.18" type="11" value="3.18" speed="3.96"/>
        <maxDRAC time="52.40" position="-5.25,0.18" type="11" value="0.47" speed="3.96"/>
        <PET time="66.31" position="-6.24,-1.11" type="17" value="1.48" speed="13.50"/>
    </conflict>
    <conflict begin="63.00" end="75.50" ego="av22" foe="av20">
        <minTTC time="67.50" position="6.18,5.25" type="11" value="2.34" speed="7.45"/>
        <maxDRAC time="67.70" position="6.18,5.25" type="11" value="1.28" speed="6.84"/>
        <PET time="70.67" position="6.17,5.25" type="17" value="0.23" speed="5.54"/>
    </conflict>
    <conflict begin="55.40" end="75.70" ego="av21" foe="bg_r_S_in_W_out.1">
        <minTTC time="68.40" position="-5.25,1.87" type="11" value="3.18" speed="4.04"/>
        <maxDRAC time="68.20" position="-5.25,1.87" type="11" value="0.32" speed="3.98"/>
        <PET time="70.75" position="-5.25,1.87" type="17" value="0.07" speed="8.29"/>
    </conflict>
    <conflict begin="44.40" end="77.10" ego="bg_r_W_in_N_out.1" foe="bg_r_N_in_E_out.1">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="44.50" position="-0.73,4.82" type="10" value="0.68" speed="11.78"/>
        <PET time="69.87" position="-0.73,4.82" type="17" value="1.43" speed="13.14"/>
    </conflict>
    <conflict begin="44.40" end="70.40" ego="bg_r_W_in_N_out.1" foe="bg_r_N_in_S_out.1">
        <minTTC time="52.40" position="-5.25,0.18" type="10" value="3.18" speed="3.63"/>
        <maxDRAC time="52.40" position="-5.25,0.18" type="10" value="0.47" speed="3.63"/>
        <PET time="66.31" position="-6.24,-1.11" type="17" value="1.48" speed="6.60"/>
    </conflict>
    <conflict begin="54.40" end="78.60" ego="bg_r_S_in_N_out.1" foe="av20">
        <minTTC time="59.80" position="5.25,-16.10" type="3" value="1.49" speed="0.00"/>
        <maxDRAC time="59.80" position="5.25,-16.10" type="3" value="1.93" speed="0.00"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="54.40" end="78.60" ego="av20" foe="bg_r_S_in_N_out.1">
        <minTTC time="59.80" position="5.25,-16.10" type="2" value="1.49" speed="5.78"/>
        <maxDRAC time="59.80" position="5.25,-16.10" type="2" value="1.93" speed="5.78"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="55.00" end="77.10" ego="av20" foe="bg_r_N_in_E_out.1">
        <minTTC time="58.10" position="5.25,-1.87" type="11" value="4.00" speed="8.28"/>
        <maxDRAC time="58.20" position="5.25,-1.87" type="11" value="0.71" speed="8.10"/>
        <PET time="71.14" position="4.28,-0.45" type="17" value="1.46" speed="8.30"/>
    </conflict>
    <conflict begin="55.40" end="77.40" ego="bg_r_S_in_W_out.1" foe="av21">
        <minTTC time="68.40" position="-5.25,1.87" type="10" value="3.18" speed="4.25"/>
        <maxDRAC time="68.20" position="-5.25,1.87" type="10" value="0.32" speed="3.93"/>
        <PET time="70.75" position="-5.25,1.87" type="17" value="0.07" speed="10.98"/>
    </conflict>
    <conflict begin="55.00" end="75.50" ego="bg_r_N_in_E_out.1" foe="av20">
        <minTTC time="58.10" position="5.25,-1.87" type="10" value="4.00" speed="4.16"/>
        <maxDRAC time="58.20" position="5.25,-1.87" type="10" value="0.71" speed="4.38"/>
        <PET time="71.14" position="4.28,-0.45" type="17" value="1.46" speed="8.78"/>
    </conflict>
    <conflict begin="63.00" end="79.20" ego="av20" foe="av22">
        <minTTC time="67.50" position="6.18,5.25" type="10" value="2.34" speed="5.87"/>
        <maxDRAC time="67.70" position="6.18,5.25" type="10" value="1.28" speed="6.23"/>
        <PET time="70.67" position="6.17,5.25" type="17" value="0.23" speed="8.30"/>
    </conflict>
    <conflict begin="77.60" end="92.20" ego="av24" foe="bg_r_E_in_S_out.2">
        <minTTC time="79.30" position="2.19,0.81" type="11" value="1.99" speed="6.42"/>
        <maxDRAC time="79.40" position="4.85,0.73" type="10" value="3.62" speed="6.27"/>
        <PET time="85.07" position="4.85,0.73" type="17" value="2.98" speed="8.30"/>
    </conflict>
    <conflict begin="77.60" end="87.50" ego="bg_r_E_in_S_out.2" foe="av24">
        <minTTC time="79.30" position="2.19,0.81" type="10" value="1.99" speed="14.97"/>
        <maxDRAC time="79.40" position="4.85,0.73" type="11" value="3.62" speed="14.52"/>
        <PET time="85.07" position="4.85,0.73" type="17" value="2.98" speed="7.34"/>
    </conflict>
    <conflict begin="78.00" end="92.20" ego="bg_r_E_in_S_out.2" foe="bg_r_N_in_E_out.2">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="79.60" position="4.82,0.73" type="11" value="3.52" speed="13.62"/>
        <PET time="89.70" position="2.19,0.81" type="17" value="3.50" speed="14.97"/>
    </conflict>
    <conflict begin="78.20" end="95.10" ego="bg_r_E_in_S_out.2" foe="bg_r_W_in_E_out.2">
        <minTTC time="78.20" position="-1.87,-5.25" type="10" value="4.28" speed="15.03"/>
        <maxDRAC time="79.40" position="-0.46,-4.31" type="11" value="2.82" speed="14.52"/>
        <PET time="88.36" position="-1.87,-5.25" type="17" value="1.24" speed="13.30"/>
    </conflict>
    <conflict begin="78.60" end="95.70" ego="bg_r_W_in_N_out.2" foe="av25">
        <minTTC time="85.10" position="-5.25,0.18" type="10" value="1.78" speed="3.99"/>
        <maxDRAC time="80.00" position="-6.27,-1.12" type="11" value="2.96" speed="13.60"/>
        <PET time="87.53" position="-5.25,0.18" type="17" value="1.10" speed="14.05"/>
    </conflict>
    <conflict begin="78.20" end="92.20" ego="bg_r_W_in_E_out.2" foe="bg_r_E_in_S_out.2">
        <minTTC time="78.20" position="-1.87,-5.25" type="11" value="4.28" speed="13.67"/>
        <maxDRAC time="79.40" position="-0.46,-4.31" type="10" value="2.82" speed="13.58"/>
        <PET time="88.36" position="-1.87,-5.25" type="17" value="1.24" speed="7.89"/>
    </conflict>
    <conflict begin="78.00" end="92.20" ego="bg_r_N_in_E_out.2" foe="bg_r_E_in_S_out.2">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="79.60" position="4.82,0.73" type="10" value="3.52" speed="11.19"/>
        <PET time="89.70" position="2.19,0.81" type="17" value="3.50" speed="8.21"/>
    </conflict>
    <conflict begin="78.60" end="95.10" ego="bg_r_W_in_E_out.2" foe="av25">
        <minTTC time="86.20" position="-6.17,-5.25" type="11" value="2.64" speed="1.41"/>
        <maxDRAC time="80.50" position="-6.18,-5.25" type="11" value="2.84" speed="12.95"/>
        <PET time="89.58" position="-5.25,-4.35" type="17" value="0.80" speed="10.67"/>
    </conflict>
    <conflict begin="80.80" end="102.70" ego="bg_r_N_in_S_out.2" foe="bg_r_E_in_W_out.2">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="81.00" position="-0.85,1.75" type="10" value="1.15" speed="13.54"/>
        <PET time="98.53" position="-1.75,2.65" type="17" value="1.27" speed="7.68"/>
    </conflict>
    <conflict begin="78.60" end="95.10" ego="av25" foe="bg_r_W_in_E_out.2">
        <minTTC time="86.20" position="-6.17,-5.25" type="10" value="2.64" speed="6.03"/>
        <maxDRAC time="80.50" position="-6.18,-5.25" type="10" value="2.84" speed="8.30"/>
        <PET time="89.58" position="-5.25,-4.35" type="17" value="0.80" speed="7.40"/>
    </conflict>
    <conflict begin="78.60" end="92.60" ego="av25" foe="bg_r_W_in_N_out.2">
        <minTTC time="85.10" position="-5.25,0.18" type="11" value="1.78" speed="5.45"/>
        <maxDRAC time="80.00" position="-6.27,-1.12" type="10" value="2.96" speed="8.30"/>
        <PET time="87.53" position="-5.25,0.18" type="17" value="1.10" speed="5.62"/>
    </conflict>
    <conflict begin="92.60" end="108.20" ego="av30" foe="bg_r_S_in_W_out.2">
        <minTTC time="100.80" position="-4.82,-0.73" type="11" value="2.42" speed="4.96"/>
        <maxDRAC time="100.50" position="-4.82,-0.73" type="11" value="0.85" speed="5.20"/>
        <PET time="103.17" position="-4.82,-0.73" type="17" value="0.37" speed="8.30"/>
    </conflict>
    <conflict begin="80.80" end="105.40" ego="bg_r_E_in_W_out.2" foe="bg_r_N_in_S_out.2">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="81.00" position="-0.85,1.75" type="11" value="1.15" speed="9.39"/>
        <PET time="98.53" position="-1.75,2.65" type="17" value="1.27" speed="8.27"/>
    </conflict>
    <conflict begin="92.60" end="110.10" ego="bg_r_S_in_W_out.2" foe="av30">
        <minTTC time="100.80" position="-4.82,-0.73" type="10" value="2.42" speed="4.37"/>
        <maxDRAC time="100.50" position="-4.82,-0.73" type="10" value="0.85" speed="3.70"/>
        <PET time="103.17" position="-4.82,-0.73" type="17" value="0.37" speed="9.54"/>
    </conflict>
    <conflict begin="113.20" end="129.10" ego="av33" foe="bg_r_W_in_E_out.3">
        <minTTC time="114.50" position="-5.25,-4.35" type="11" value="4.74" speed="8.30"/>
        <maxDRAC time="114.60" position="-6.18,-5.25" type="10" value="3.62" speed="8.30"/>
        <PET time="121.49" position="-6.18,-5.25" type="17" value="1.49" speed="8.30"/>
    </conflict>
    <conflict begin="113.20" end="125.10" ego="bg_r_W_in_E_out.3" foe="av33">
        <minTTC time="114.50" position="-5.25,-4.35" type="10" value="4.74" speed="15.97"/>
        <maxDRAC time="114.60" position="-6.18,-5.25" type="11" value="3.62" speed="15.52"/>
        <PET time="121.49" position="-6.18,-5.25" type="17" value="1.49" speed="6.65"/>
    </conflict>
    <conflict begin="114.60" end="132.80" ego="bg_r_W_in_E_out.3" foe="bg_r_S_in_N_out.3">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="114.60" position="0.85,-5.25" type="11" value="3.16" speed="15.52"/>
        <PET time="125.17" position="1.75,-6.15" type="17" value="1.48" speed="13.57"/>
    </conflict>
    <conflict begin="114.90" end="133.30" ego="bg_r_W_in_E_out.3" foe="bg_r_E_in_S_out.3">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="114.90" position="-1.87,-5.25" type="11" value="3.04" speed="14.18"/>
        <PET time="129.55" position="-0.46,-4.31" type="17" value="6.20" speed="16.30"/>
    </conflict>
    <conflict begin="114.90" end="129.10" ego="bg_r_E_in_S_out.3" foe="bg_r_W_in_E_out.3">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="114.90" position="-1.87,-5.25" type="10" value="3.04" speed="12.18"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="115.30" end="135.50" ego="bg_r_N_in_E_out.3" foe="bg_r_E_in_S_out.3">
        <minTTC time="116.60" position="2.19,0.81" type="11" value="3.88" speed="11.66"/>
        <maxDRAC time="117.80" position="4.82,0.73" type="10" value="3.21" speed="11.57"/>
        <PET time="132.43" position="2.19,0.81" type="17" value="2.99" speed="7.95"/>
    </conflict>
    <conflict begin="115.30" end="135.40" ego="bg_r_N_in_E_out.3" foe="bg_r_W_in_N_out.3">
        <minTTC time="118.10" position="-0.81,2.19" type="10" value="2.30" speed="11.59"/>
        <maxDRAC time="118.30" position="-0.81,2.19" type="10" value="2.30" speed="11.46"/>
        <PET time="131.54" position="-0.73,4.82" type="17" value="1.47" speed="6.93"/>
    </conflict>
    <conflict begin="114.60" end="129.10" ego="bg_r_S_in_N_out.3" foe="bg_r_W_in_E_out.3">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="114.60" position="0.85,-5.25" type="10" value="3.16" speed="12.84"/>
        <PET time="125.17" position="1.75,-6.15" type="17" value="1.48" speed="6.48"/>
    </conflict>
    <conflict begin="115.20" end="137.30" ego="bg_r_W_in_N_out.3" foe="bg_r_N_in_S_out.3">
        <minTTC time="116.90" position="-5.25,0.18" type="10" value="3.93" speed="11.66"/>
        <maxDRAC time="118.30" position="-6.24,-1.11" type="11" value="3.38" speed="11.09"/>
        <PET time="130.83" position="-5.25,0.18" type="17" value="1.61" speed="10.54"/>
    </conflict>
    <conflict begin="115.30" end="138.70" ego="bg_r_W_in_N_out.3" foe="bg_r_N_in_E_out.3">
        <minTTC time="118.10" position="-0.81,2.19" type="11" value="2.30" speed="11.72"/>
        <maxDRAC time="118.30" position="-0.81,2.19" type="11" value="2.30" speed="11.09"/>
        <PET time="131.54" position="-0.73,4.82" type="17" value="1.47" speed="11.71"/>
    </conflict>
    <conflict begin="115.30" end="135.50" ego="bg_r_E_in_S_out.3" foe="bg_r_N_in_E_out.3">
        <minTTC time="116.60" position="2.19,0.81" type="10" value="3.88" speed="12.16"/>
        <maxDRAC time="117.80" position="4.82,0.73" type="11" value="3.21" speed="11.65"/>
        <PET time="132.43" position="2.19,0.81" type="17" value="2.99" speed="12.20"/>
    </conflict>
    <conflict begin="115.20" end="135.40" ego="bg_r_N_in_S_out.3" foe="bg_r_W_in_N_out.3">
        <minTTC time="116.90" position="-5.25,0.18" type="11" value="3.93" speed="10.01"/>
        <maxDRAC time="118.30" position="-6.24,-1.11" type="10" value="3.38" speed="9.38"/>
        <PET time="130.83" position="-5.25,0.18" type="17" value="1.61" speed="8.34"/>
    </conflict>
    <conflict begin="119.80" end="141.70" ego="bg_r_N_in_S_out.3" foe="av34">
        <minTTC time="130.10" position="-6.24,-1.11" type="10" value="2.17" speed="4.94"/>
        <maxDRAC time="119.80" position="-5.25,0.21" type="11" value="0.96" speed="5.40"/>
        <PET time="132.13" position="-6.24,-1.11" type="17" value="0.38" speed="12.28"/>
    </conflict>
    <conflict begin="119.80" end="141.70" ego="bg_r_E_in_W_out.3" foe="av34">
        <minTTC time="120.70" position="1.90,5.25" type="11" value="4.49" speed="3.74"/>
        <maxDRAC time="131.90" position="0.46,4.31" type="10" value="0.97" speed="2.03"/>
        <PET time="135.80" position="0.46,4.31" type="17" value="0.92" speed="11.15"/>
    </conflict>
    <conflict begin="122.80" end="147.50" ego="bg_r_S_in_W_out.3" foe="av35">
        <minTTC time="137.00" position="-4.82,-0.73" type="10" value="1.64" speed="2.20"/>
        <maxDRAC time="137.00" position="-4.82,-0.73" type="10" value="1.15" speed="2.20"/>
        <PET time="139.68" position="-4.82,-0.73" type="17" value="0.58" speed="10.11"/>
    </conflict>
    <conflict begin="119.80" end="140.70" ego="av34" foe="bg_r_E_in_W_out.3">
        <minTTC time="120.70" position="1.90,5.25" type="10" value="4.49" speed="8.30"/>
        <maxDRAC time="131.90" position="0.46,4.31" type="11" value="0.97" speed="4.84"/>
        <PET time="135.80" position="0.46,4.31" type="17" value="0.92" speed="8.18"/>
    </conflict>
    <conflict begin="119.80" end="137.30" ego="av34" foe="bg_r_N_in_S_out.3">
        <minTTC time="130.10" position="-6.24,-1.11" type="11" value="2.17" speed="3.88"/>
        <maxDRAC time="119.80" position="-5.25,0.21" type="10" value="0.96" speed="8.30"/>
        <PET time="132.13" position="-6.24,-1.11" type="17" value="0.38" speed="5.84"/>
    </conflict>
    <conflict begin="122.80" end="144.50" ego="av35" foe="bg_r_S_in_W_out.3">
        <minTTC time="137.00" position="-4.82,-0.73" type="11" value="1.64" speed="3.93"/>
        <maxDRAC time="137.00" position="-4.82,-0.73" type="11" value="1.15" speed="3.93"/>
        <PET time="139.68" position="-4.82,-0.73" type="17" value="0.58" speed="4.44"/>
    </conflict>
    <conflict begin="149.50" end="162.50" ego="bg_r_N_in_E_out.4" foe="av38">
        <minTTC time="156.40" position="-0.73,4.85" type="13" value="6.18" speed="0.93"/>
        <maxDRAC time="152.90" position="-0.73,4.85" type="11" value="1.59" speed="7.05"/>
        <PET time="158.45" position="-0.73,4.85" type="17" value="1.40" speed="6.91"/>
    </conflict>
    <conflict begin="149.00" end="159.30" ego="bg_r_W_in_E_out.4" foe="av43">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="150.20" position="-6.17,-5.25" type="11" value="3.90" speed="16.42"/>
        <PET time="155.94" position="-6.18,-5.25" type="17" value="1.72" speed="6.99"/>
    </conflict>
    <conflict begin="150.40" end="163.40" ego="bg_r_W_in_E_out.4" foe="bg_r_N_in_S_out.4">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="150.60" position="-6.15,-5.25" type="11" value="3.53" speed="14.62"/>
        <PET time="159.57" position="-5.25,-4.35" type="17" value="2.44" speed="13.06"/>
    </conflict>
    <conflict begin="150.80" end="167.60" ego="bg_r_W_in_E_out.4" foe="bg_r_E_in_S_out.4">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="150.80" position="-1.87,-5.25" type="11" value="3.04" speed="13.77"/>
        <PET time="166.34" position="-0.46,-4.31" type="17" value="8.64" speed="16.82"/>
    </conflict>
    <conflict begin="149.50" end="165.60" ego="av38" foe="bg_r_N_in_E_out.4">
        <minTTC time="156.40" position="-0.73,4.85" type="12" value="6.18" speed="6.56"/>
        <maxDRAC time="152.90" position="-0.73,4.85" type="10" value="1.59" speed="2.88"/>
        <PET time="158.45" position="-0.73,4.85" type="17" value="1.40" speed="8.30"/>
    </conflict>
    <conflict begin="150.80" end="170.00" ego="bg_r_N_in_E_out.4" foe="bg_r_E_in_S_out.4">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="151.10" position="2.19,0.81" type="11" value="3.12" speed="15.03"/>
        <PET time="165.06" position="4.82,0.73" type="17" value="4.76" speed="15.43"/>
    </conflict>
    <conflict begin="154.20" end="168.70" ego="bg_r_N_in_E_out.4" foe="av44">
        <minTTC time="158.60" position="5.25,-1.87" type="10" value="2.69" speed="4.92"/>
        <maxDRAC time="158.10" position="5.25,-1.87" type="10" value="0.81" speed="4.02"/>
        <PET time="161.33" position="5.25,-1.87" type="17" value="0.74" speed="12.62"/>
    </conflict>
    <conflict begin="149.00" end="163.40" ego="av43" foe="bg_r_W_in_E_out.4">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="150.20" position="-6.17,-5.25" type="10" value="3.90" speed="8.30"/>
        <PET time="155.94" position="-6.18,-5.25" type="17" value="1.72" speed="8.30"/>
    </conflict>
    <conflict begin="150.40" end="163.40" ego="bg_r_N_in_S_out.4" foe="bg_r_W_in_E_out.4">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="150.60" position="-6.15,-5.25" type="10" value="3.53" speed="13.17"/>
        <PET time="159.57" position="-5.25,-4.35" type="17" value="2.44" speed="9.23"/>
    </conflict>
    <conflict begin="154.20" end="165.60" ego="av44" foe="bg_r_N_in_E_out.4">
        <minTTC time="158.60" position="5.25,-1.87" type="11" value="2.69" speed="8.30"/>
        <maxDRAC time="158.10" position="5.25,-1.87" type="11" value="0.81" speed="8.30"/>
        <PET time="161.33" position="5.25,-1.87" type="17" value="0.74" speed="5.20"/>
    </conflict>
    <conflict begin="153.40" end="172.20" ego="bg_r_S_in_W_out.4" foe="bg_r_E_in_S_out.4">
        <minTTC time="161.40" position="0.81,-2.19" type="10" value="23.98" speed="4.55"/>
        <maxDRAC time="153.60" position="0.81,-2.19" type="10" value="2.32" speed="9.43"/>
        <PET time="168.36" position="0.73,-4.82" type="17" value="1.46" speed="6.51"/>
    </conflict>
    <conflict begin="150.80" end="168.10" ego="bg_r_S_in_N_out.4" foe="bg_r_E_in_S_out.4">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="151.30" position="1.75,-3.60" type="11" value="3.42" speed="14.67"/>
        <PET time="165.33" position="3.65,0.10" type="17" value="3.19" speed="12.68"/>
    </conflict>
    <conflict begin="150.80" end="165.60" ego="bg_r_E_in_S_out.4" foe="bg_r_N_in_E_out.4">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="151.10" position="2.19,0.81" type="10" value="3.12" speed="12.53"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="150.80" end="168.10" ego="bg_r_E_in_S_out.4" foe="bg_r_S_in_N_out.4">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="151.30" position="1.75,-3.60" type="10" value="3.42" speed="12.52"/>
        <PET time="165.33" position="3.65,0.10" type="17" value="3.19" speed="7.36"/>
    </conflict>
    <conflict begin="150.80" end="163.40" ego="bg_r_E_in_S_out.4" foe="bg_r_W_in_E_out.4">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="150.80" position="-1.87,-5.25" type="10" value="3.04" speed="12.55"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="153.40" end="175.70" ego="bg_r_E_in_S_out.4" foe="bg_r_S_in_W_out.4">
        <minTTC time="161.40" position="0.81,-2.19" type="11" value="23.98" speed="0.46"/>
        <maxDRAC time="153.60" position="0.81,-2.19" type="11" value="2.32" speed="11.44"/>
        <PET time="168.36" position="0.73,-4.82" type="17" value="1.46" speed="12.51"/>
    </conflict>
    <conflict begin="187.30" end="200.50" ego="bg_r_N_in_S_out.5" foe="bg_r_W_in_E_out.5">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="188.00" position="-2.65,-5.25" type="10" value="3.08" speed="11.73"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="186.10" end="204.30" ego="bg_r_W_in_E_out.5" foe="bg_r_S_in_N_out.5">
        <minTTC time="187.80" position="0.85,-5.25" type="11" value="2.42" speed="14.23"/>
        <maxDRAC time="188.20" position="0.85,-5.25" type="11" value="2.75" speed="12.63"/>
        <PET time="196.60" position="1.75,-6.15" type="17" value="1.49" speed="13.97"/>
    </conflict>
    <conflict begin="186.60" end="204.80" ego="bg_r_W_in_E_out.5" foe="bg_r_E_in_S_out.5">
        <minTTC time="187.90" position="-0.46,-4.31" type="10" value="3.61" speed="13.97"/>
        <maxDRAC time="188.00" position="-1.87,-5.25" type="11" value="3.16" speed="13.53"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="187.30" end="202.90" ego="bg_r_W_in_E_out.5" foe="bg_r_N_in_S_out.5">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="188.00" position="-2.65,-5.25" type="11" value="3.08" speed="13.53"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="188.10" end="207.00" ego="bg_r_E_in_W_out.5" foe="bg_r_N_in_E_out.5">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="188.50" position="-0.10,3.65" type="10" value="3.17" speed="12.53"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="186.60" end="210.30" ego="bg_r_N_in_E_out.5" foe="bg_r_E_in_S_out.5">
        <minTTC time="188.40" position="2.19,0.81" type="11" value="2.31" speed="13.40"/>
        <maxDRAC time="189.10" position="2.19,0.81" type="11" value="2.35" speed="10.35"/>
        <PET time="203.09" position="4.82,0.73" type="17" value="1.45" speed="13.19"/>
    </conflict>
    <conflict begin="187.50" end="210.30" ego="bg_r_S_in_W_out.5" foe="bg_r_E_in_S_out.5">
        <minTTC time="188.20" position="0.73,-4.82" type="11" value="3.44" speed="13.41"/>
        <maxDRAC time="187.80" position="0.81,-2.19" type="10" value="0.97" speed="13.41"/>
        <PET time="206.34" position="0.73,-4.82" type="17" value="1.43" speed="7.04"/>
    </conflict>
    <conflict begin="186.10" end="200.50" ego="bg_r_S_in_N_out.5" foe="bg_r_W_in_E_out.5">
        <minTTC time="187.80" position="0.85,-5.25" type="10" value="2.42" speed="13.94"/>
        <maxDRAC time="188.20" position="0.85,-5.25" type="10" value="2.75" speed="13.58"/>
        <PET time="196.60" position="1.75,-6.15" type="17" value="1.49" speed="6.53"/>
    </conflict>
    <conflict begin="186.60" end="204.60" ego="bg_r_S_in_N_out.5" foe="bg_r_E_in_S_out.5">
        <minTTC time="188.20" position="1.75,-3.60" type="11" value="2.02" speed="13.58"/>
        <maxDRAC time="188.30" position="1.75,-3.60" type="11" value="3.20" speed="13.13"/>
        <PET time="203.36" position="3.65,0.10" type="17" value="5.12" speed="8.28"/>
    </conflict>
    <conflict begin="188.10" end="211.50" ego="bg_r_N_in_E_out.5" foe="bg_r_E_in_W_out.5">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="188.50" position="-0.10,3.65" type="11" value="3.17" speed="12.97"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="192.40" end="214.00" ego="bg_r_S_in_W_out.5" foe="av54">
        <minTTC time="206.00" position="0.81,-2.19" type="10" value="1.89" speed="4.07"/>
        <maxDRAC time="205.50" position="0.81,-2.19" type="10" value="1.07" speed="3.07"/>
        <PET time="207.75" position="0.81,-2.19" type="17" value="0.24" speed="9.08"/>
    </conflict>
    <conflict begin="186.60" end="207.00" ego="bg_r_E_in_S_out.5" foe="bg_r_N_in_E_out.5">
        <minTTC time="188.40" position="2.19,0.81" type="10" value="2.31" speed="12.87"/>
        <maxDRAC time="189.10" position="2.19,0.81" type="10" value="2.35" speed="12.53"/>
        <PET time="203.09" position="4.82,0.73" type="17" value="1.45" speed="6.96"/>
    </conflict>
    <conflict begin="186.60" end="204.30" ego="bg_r_E_in_S_out.5" foe="bg_r_S_in_N_out.5">
        <minTTC time="188.20" position="1.75,-3.60" type="10" value="2.02" speed="12.85"/>
        <maxDRAC time="188.30" position="1.75,-3.60" type="10" value="3.20" speed="12.82"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="186.60" end="200.50" ego="bg_r_E_in_S_out.5" foe="bg_r_W_in_E_out.5">
        <minTTC time="187.90" position="-0.46,-4.31" type="11" value="3.61" speed="12.82"/>
        <maxDRAC time="188.00" position="-1.87,-5.25" type="10" value="3.16" speed="12.76"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="187.50" end="213.50" ego="bg_r_E_in_S_out.5" foe="bg_r_S_in_W_out.5">
        <minTTC time="188.20" position="0.73,-4.82" type="10" value="3.44" speed="12.85"/>
        <maxDRAC time="187.80" position="0.81,-2.19" type="11" value="0.97" speed="12.82"/>
        <PET time="206.34" position="0.73,-4.82" type="17" value="1.43" speed="12.77"/>
    </conflict>
    <conflict begin="192.40" end="213.50" ego="av54" foe="bg_r_S_in_W_out.5">
        <minTTC time="206.00" position="0.81,-2.19" type="11" value="1.89" speed="5.17"/>
        <maxDRAC time="205.50" position="0.81,-2.19" type="11" value="1.07" speed="5.52"/>
        <PET time="207.75" position="0.81,-2.19" type="17" value="0.24" speed="8.30"/>
    </conflict>
    <conflict begin="197.40" end="217.70" ego="bg_r_E_in_W_out.5" foe="av57">
        <minTTC time="210.50" position="-1.11,6.24" type="10" value="2.16" speed="5.07"/>
        <maxDRAC time="201.80" position="-1.11,6.24" type="10" value="0.51" speed="2.20"/>
        <PET time="212.32" position="-1.11,6.24" type="17" value="0.18" speed="10.78"/>
    </conflict>
    <conflict begin="197.40" end="217.70" ego="av57" foe="bg_r_E_in_W_out.5">
        <minTTC time="210.50" position="-1.11,6.24" type="11" value="2.16" speed="3.85"/>
        <maxDRAC time="201.80" position="-1.11,6.24" type="11" value="0.51" speed="4.82"/>
        <PET time="212.32" position="-1.11,6.24" type="17" value="0.18" speed="5.33"/>
    </conflict>
    <conflict begin="204.60" end="218.10" ego="av57" foe="av59">
        <minTTC time="211.70" position="2.17,0.83" type="13" value="2.16" speed="4.58"/>
        <maxDRAC time="211.70" position="2.17,0.83" type="13" value="1.06" speed="4.58"/>
        <PET time="213.56" position="2.17,0.83" type="17" value="1.43" speed="6.84"/>
    </conflict>
    <conflict begin="204.60" end="218.10" ego="av59" foe="av57">
        <minTTC time="211.70" position="2.17,0.83" type="12" value="2.16" speed="7.47"/>
        <maxDRAC time="211.70" position="2.17,0.83" type="12" value="1.06" speed="7.47"/>
        <PET time="213.56" position="2.17,0.83" type="17" value="1.43" speed="4.31"/>
    </conflict>
    <conflict begin="221.00" end="231.40" ego="bg_r_N_in_E_out.6" foe="av63">
        <minTTC time="222.30" position="-1.12,6.27" type="11" value="2.04" speed="16.08"/>
        <maxDRAC time="222.20" position="-1.12,6.27" type="11" value="3.04" speed="16.43"/>
        <PET time="227.89" position="-1.12,6.27" type="17" value="2.12" speed="7.03"/>
    </conflict>
    <conflict begin="221.00" end="231.40" ego="av63" foe="bg_r_N_in_E_out.6">
        <minTTC time="222.30" position="-1.12,6.27" type="10" value="2.04" speed="7.68"/>
        <maxDRAC time="222.20" position="-1.12,6.27" type="10" value="3.04" speed="8.10"/>
        <PET time="227.89" position="-1.12,6.27" type="17" value="2.12" speed="8.30"/>
    </conflict>
    <conflict begin="222.70" end="235.20" ego="bg_r_E_in_S_out.6" foe="bg_r_N_in_E_out.6">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="222.70" position="2.19,0.81" type="10" value="3.05" speed="12.61"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="221.50" end="231.40" ego="bg_r_N_in_S_out.6" foe="av63">
        <minTTC time="222.20" position="-5.25,6.17" type="11" value="2.84" speed="15.32"/>
        <maxDRAC time="223.40" position="-5.25,6.18" type="11" value="3.74" speed="13.83"/>
        <PET time="228.56" position="-5.25,6.17" type="17" value="2.23" speed="6.85"/>
    </conflict>
    <conflict begin="221.50" end="236.10" ego="av63" foe="bg_r_N_in_S_out.6">
        <minTTC time="222.20" position="-5.25,6.17" type="10" value="2.84" speed="8.10"/>
        <maxDRAC time="223.40" position="-5.25,6.18" type="10" value="3.74" speed="2.25"/>
        <PET time="228.56" position="-5.25,6.17" type="17" value="2.23" speed="8.30"/>
    </conflict>
    <conflict begin="222.70" end="239.30" ego="bg_r_N_in_E_out.6" foe="bg_r_E_in_S_out.6">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="222.70" position="2.19,0.81" type="11" value="3.05" speed="14.28"/>
        <PET time="235.49" position="4.82,0.73" type="17" value="5.61" speed="16.77"/>
    </conflict>
    <conflict begin="223.80" end="238.10" ego="bg_r_N_in_E_out.6" foe="av65">
        <minTTC time="228.10" position="5.25,-1.87" type="10" value="2.80" speed="5.04"/>
        <maxDRAC time="223.80" position="4.28,-0.45" type="11" value="1.63" speed="9.33"/>
        <PET time="231.45" position="5.25,-1.87" type="17" value="1.30" speed="13.28"/>
    </conflict>
    <conflict begin="226.20" end="241.20" ego="bg_r_E_in_S_out.6" foe="av66">
        <minTTC time="234.80" position="0.83,-2.17" type="13" value="2.49" speed="3.03"/>
        <maxDRAC time="226.20" position="0.83,-2.17" type="11" value="1.60" speed="8.54"/>
        <PET time="236.57" position="0.83,-2.17" type="17" value="1.37" speed="7.68"/>
    </conflict>
    <conflict begin="222.70" end="236.10" ego="bg_r_W_in_E_out.6" foe="bg_r_N_in_S_out.6">
        <minTTC time="223.10" position="-6.15,-1.75" type="11" value="3.81" speed="12.75"/>
        <maxDRAC time="223.20" position="-5.25,-0.85" type="10" value="3.07" speed="12.69"/>
        <PET time="232.15" position="-6.15,-1.75" type="17" value="1.48" speed="6.61"/>
    </conflict>
    <conflict begin="226.20" end="239.80" ego="bg_r_W_in_E_out.6" foe="av66">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="226.20" position="-3.62,-1.75" type="11" value="1.61" speed="8.03"/>
        <PET time="234.57" position="0.10,-3.65" type="17" value="0.77" speed="10.47"/>
    </conflict>
    <conflict begin="223.80" end="235.20" ego="av65" foe="bg_r_N_in_E_out.6">
        <minTTC time="228.10" position="5.25,-1.87" type="11" value="2.80" speed="8.28"/>
        <maxDRAC time="223.80" position="4.28,-0.45" type="10" value="1.63" speed="8.30"/>
        <PET time="231.45" position="5.25,-1.87" type="17" value="1.30" speed="8.30"/>
    </conflict>
    <conflict begin="222.70" end="239.80" ego="bg_r_N_in_S_out.6" foe="bg_r_W_in_E_out.6">
        <minTTC time="223.10" position="-6.15,-1.75" type="10" value="3.81" speed="15.13"/>
        <maxDRAC time="223.20" position="-5.25,-0.85" type="11" value="3.07" speed="14.73"/>
        <PET time="232.15" position="-6.15,-1.75" type="17" value="1.48" speed="8.98"/>
    </conflict>
    <conflict begin="229.40" end="244.40" ego="av68" foe="bg_r_W_in_N_out.6">
        <minTTC time="237.50" position="1.87,5.25" type="11" value="1.91" speed="3.97"/>
        <maxDRAC time="237.10" position="1.87,5.25" type="11" value="1.00" speed="4.40"/>
        <PET time="239.53" position="1.87,5.25" type="17" value="0.19" speed="5.72"/>
    </conflict>
    <conflict begin="226.20" end="241.20" ego="bg_r_W_in_N_out.6" foe="av66">
        <minTTC time="232.90" position="-2.19,-0.81" type="10" value="3.06" speed="4.39"/>
        <maxDRAC time="226.20" position="-4.85,-0.73" type="11" value="1.34" speed="9.35"/>
        <PET time="237.26" position="-4.85,-0.73" type="17" value="1.45" speed="7.27"/>
    </conflict>
    <conflict begin="229.40" end="247.40" ego="bg_r_W_in_N_out.6" foe="av68">
        <minTTC time="237.50" position="1.87,5.25" type="10" value="1.91" speed="5.24"/>
        <maxDRAC time="237.10" position="1.87,5.25" type="10" value="1.00" speed="4.35"/>
        <PET time="239.53" position="1.87,5.25" type="17" value="0.19" speed="12.76"/>
    </conflict>
    <conflict begin="226.20" end="243.00" ego="av66" foe="bg_r_E_in_S_out.6">
        <minTTC time="234.80" position="0.83,-2.17" type="12" value="2.49" speed="6.66"/>
        <maxDRAC time="226.20" position="0.83,-2.17" type="10" value="1.60" speed="8.30"/>
        <PET time="236.57" position="0.83,-2.17" type="17" value="1.37" speed="8.30"/>
    </conflict>
    <conflict begin="226.20" end="239.80" ego="av66" foe="bg_r_W_in_E_out.6">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="226.20" position="-3.62,-1.75" type="10" value="1.61" speed="8.30"/>
        <PET time="234.57" position="0.10,-3.65" type="17" value="0.77" speed="8.30"/>
    </conflict>
    <conflict begin="226.20" end="244.40" ego="av66" foe="bg_r_W_in_N_out.6">
        <minTTC time="232.90" position="-2.19,-0.81" type="11" value="3.06" speed="4.18"/>
        <maxDRAC time="226.20" position="-4.85,-0.73" type="10" value="1.34" speed="8.30"/>
        <PET time="237.26" position="-4.85,-0.73" type="17" value="1.45" speed="8.30"/>
    </conflict>
    <conflict begin="255.80" end="270.40" ego="av80" foe="av79">
        <minTTC time="260.10" position="-0.45,-4.28" type="10" value="3.20" speed="8.30"/>
        <maxDRAC time="257.70" position="-0.45,-4.28" type="10" value="0.46" speed="8.30"/>
        <PET time="264.43" position="-0.45,-4.28" type="17" value="0.36" speed="7.98"/>
    </conflict>
    <conflict begin="255.80" end="270.10" ego="av79" foe="av80">
        <minTTC time="260.10" position="-0.45,-4.28" type="11" value="3.20" speed="7.95"/>
        <maxDRAC time="257.70" position="-0.45,-4.28" type="11" value="0.46" speed="8.28"/>
        <PET time="264.43" position="-0.45,-4.28" type="17" value="0.36" speed="8.17"/>
    </conflict>
    <conflict begin="257.70" end="272.80" ego="av79" foe="bg_r_W_in_E_out.7">
        <minTTC time="264.20" position="-1.12,-1.75" type="12" value="3.25" speed="5.94"/>
        <maxDRAC time="259.50" position="-1.12,-1.75" type="10" value="3.17" speed="6.84"/>
        <PET time="266.11" position="-1.12,-1.75" type="17" value="1.55" speed="8.30"/>
    </conflict>
    <conflict begin="258.80" end="270.40" ego="av79" foe="bg_r_S_in_N_out.7">
        <minTTC time="260.20" position="1.75,-3.62" type="10" value="3.13" speed="7.92"/>
        <maxDRAC time="261.50" position="1.75,-3.62" type="10" value="3.01" speed="3.98"/>
        <PET time="268.42" position="1.75,-3.62" type="17" value="3.97" speed="8.30"/>
    </conflict>
    <conflict begin="257.70" end="270.40" ego="bg_r_W_in_E_out.7" foe="av79">
        <minTTC time="264.20" position="-1.12,-1.75" type="13" value="3.25" speed="2.43"/>
        <maxDRAC time="259.50" position="-1.12,-1.75" type="11" value="3.17" speed="14.31"/>
        <PET time="266.11" position="-1.12,-1.75" type="17" value="1.55" speed="7.84"/>
    </conflict>
    <conflict begin="258.80" end="275.50" ego="bg_r_W_in_E_out.7" foe="bg_r_S_in_N_out.7">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="259.50" position="0.85,-1.75" type="11" value="2.99" speed="14.31"/>
        <PET time="268.60" position="1.75,-2.65" type="17" value="1.28" speed="12.96"/>
    </conflict>
    <conflict begin="258.80" end="270.40" ego="bg_r_S_in_N_out.7" foe="av79">
        <minTTC time="260.20" position="1.75,-3.62" type="11" value="3.13" speed="12.46"/>
        <maxDRAC time="261.50" position="1.75,-3.62" type="11" value="3.01" speed="11.90"/>
        <PET time="268.42" position="1.75,-3.62" type="17" value="3.97" speed="7.31"/>
    </conflict>
    <conflict begin="258.80" end="270.10" ego="bg_r_S_in_N_out.7" foe="av80">
        <minTTC time="261.40" position="0.85,-5.25" type="10" value="2.25" speed="12.35"/>
        <maxDRAC time="261.50" position="1.75,-6.18" type="11" value="3.49" speed="11.90"/>
        <PET time="267.87" position="1.75,-6.17" type="17" value="3.38" speed="6.56"/>
    </conflict>
    <conflict begin="258.80" end="275.50" ego="bg_r_S_in_N_out.7" foe="av82">
        <minTTC time="267.30" position="0.85,-5.25" type="10" value="2.51" speed="2.94"/>
        <maxDRAC time="261.50" position="1.75,-6.18" type="11" value="3.01" speed="11.90"/>
        <PET time="270.34" position="0.85,-5.25" type="17" value="1.19" speed="10.86"/>
    </conflict>
    <conflict begin="258.80" end="272.80" ego="bg_r_S_in_N_out.7" foe="bg_r_W_in_E_out.7">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="259.50" position="0.85,-1.75" type="10" value="2.99" speed="12.43"/>
        <PET time="268.60" position="1.75,-2.65" type="17" value="1.28" speed="7.50"/>
    </conflict>
    <conflict begin="258.80" end="275.50" ego="av82" foe="bg_r_S_in_N_out.7">
        <minTTC time="267.30" position="0.85,-5.25" type="11" value="2.51" speed="2.79"/>
        <maxDRAC time="261.50" position="1.75,-6.18" type="10" value="3.01" speed="8.30"/>
        <PET time="270.34" position="0.85,-5.25" type="17" value="1.19" speed="7.51"/>
    </conflict>
    <conflict begin="258.80" end="275.50" ego="av80" foe="bg_r_S_in_N_out.7">
        <minTTC time="261.40" position="0.85,-5.25" type="11" value="2.25" speed="6.97"/>
        <maxDRAC time="261.50" position="1.75,-6.18" type="10" value="3.49" speed="6.89"/>
        <PET time="267.87" position="1.75,-6.17" type="17" value="3.38" speed="8.30"/>
    </conflict>
    <conflict begin="260.30" end="281.70" ego="bg_r_S_in_W_out.7" foe="bg_r_E_in_S_out.7">
        <minTTC time="261.10" position="0.73,-4.82" type="11" value="3.78" speed="12.12"/>
        <maxDRAC time="261.80" position="0.73,-4.82" type="11" value="1.65" speed="11.12"/>
        <PET time="277.78" position="0.73,-4.82" type="17" value="1.47" speed="6.99"/>
    </conflict>
    <conflict begin="259.60" end="281.70" ego="bg_r_N_in_E_out.7" foe="bg_r_E_in_S_out.7">
        <minTTC time="261.10" position="4.82,0.73" type="10" value="4.26" speed="10.99"/>
        <maxDRAC time="263.00" position="2.19,0.81" type="11" value="2.38" speed="10.71"/>
        <PET time="274.49" position="4.82,0.73" type="17" value="1.49" speed="10.99"/>
    </conflict>
    <conflict begin="269.40" end="283.10" ego="bg_r_W_in_N_out.7" foe="av87">
        <minTTC time="272.80" position="1.87,5.25" type="10" value="3.69" speed="4.13"/>
        <maxDRAC time="272.50" position="1.87,5.25" type="10" value="0.56" speed="3.56"/>
        <PET time="276.49" position="1.87,5.25" type="17" value="1.25" speed="12.61"/>
    </conflict>
    <conflict begin="259.60" end="278.40" ego="bg_r_E_in_S_out.7" foe="bg_r_N_in_E_out.7">
        <minTTC time="261.10" position="4.82,0.73" type="11" value="4.26" speed="7.54"/>
        <maxDRAC time="263.00" position="2.19,0.81" type="10" value="2.38" speed="6.68"/>
        <PET time="274.49" position="4.82,0.73" type="17" value="1.49" speed="6.97"/>
    </conflict>
    <conflict begin="260.30" end="285.00" ego="bg_r_E_in_S_out.7" foe="bg_r_S_in_W_out.7">
        <minTTC time="261.10" position="0.73,-4.82" type="10" value="3.78" speed="7.54"/>
        <maxDRAC time="261.80" position="0.73,-4.82" type="10" value="1.65" speed="6.66"/>
        <PET time="277.78" position="0.73,-4.82" type="17" value="1.47" speed="13.34"/>
    </conflict>
    <conflict begin="273.40" end="288.00" ego="bg_r_S_in_W_out.7" foe="av89">
        <minTTC time="278.10" position="-5.25,1.87" type="10" value="2.39" speed="5.26"/>
        <maxDRAC time="277.50" position="-5.25,1.87" type="10" value="0.91" speed="4.02"/>
        <PET time="280.56" position="-5.25,1.87" type="17" value="0.66" speed="12.90"/>
    </conflict>
    <conflict begin="269.40" end="280.30" ego="av87" foe="bg_r_W_in_N_out.7">
        <minTTC time="272.80" position="1.87,5.25" type="11" value="3.69" speed="8.30"/>
        <maxDRAC time="272.50" position="1.87,5.25" type="11" value="0.56" speed="8.30"/>
        <PET time="276.49" position="1.87,5.25" type="17" value="1.25" speed="8.30"/>
    </conflict>
    <conflict begin="277.40" end="292.30" ego="bg_r_E_in_W_out.7" foe="av91">
        <minTTC time="282.10" position="-5.25,6.15" type="10" value="2.03" speed="5.19"/>
        <maxDRAC time="282.10" position="-5.25,6.15" type="10" value="1.58" speed="5.19"/>
        <PET time="285.08" position="-5.25,6.15" type="17" value="0.90" speed="12.77"/>
    </conflict>
    <conflict begin="273.40" end="285.00" ego="av89" foe="bg_r_S_in_W_out.7">
        <minTTC time="278.10" position="-5.25,1.87" type="11" value="2.39" speed="8.30"/>
        <maxDRAC time="277.50" position="-5.25,1.87" type="11" value="0.91" speed="8.30"/>
        <PET time="280.56" position="-5.25,1.87" type="17" value="0.66" speed="5.25"/>
    </conflict>
    <conflict begin="277.40" end="289.20" ego="av91" foe="bg_r_E_in_W_out.7">
        <minTTC time="282.10" position="-5.25,6.15" type="11" value="2.03" speed="7.78"/>
        <maxDRAC time="282.10" position="-5.25,6.15" type="11" value="1.58" speed="7.78"/>
        <PET time="285.08" position="-5.25,6.15" type="17" value="0.90" speed="8.28"/>
    </conflict>
    <conflict begin="294.40" end="311.50" ego="bg_r_N_in_S_out.8" foe="av95">
        <minTTC time="305.70" position="-5.25,1.90" type="13" value="3.28" speed="2.23"/>
        <maxDRAC time="295.00" position="-4.31,0.46" type="10" value="1.06" speed="13.31"/>
        <PET time="307.48" position="-5.25,1.90" type="17" value="1.13" speed="7.76"/>
    </conflict>
    <conflict begin="294.40" end="314.30" ego="av95" foe="bg_r_N_in_S_out.8">
        <minTTC time="305.70" position="-5.25,1.90" type="12" value="3.28" speed="7.48"/>
        <maxDRAC time="295.00" position="-4.31,0.46" type="11" value="1.06" speed="6.54"/>
        <PET time="307.48" position="-5.25,1.90" type="17" value="1.13" speed="8.30"/>
    </conflict>
    <conflict begin="297.40" end="326.40" ego="bg_r_E_in_N_out.8" foe="av100">
        <minTTC time="310.10" position="5.25,11.00" type="6" value="1.42" speed="5.11"/>
        <maxDRAC time="310.10" position="5.25,11.00" type="6" value="2.22" speed="5.11"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="297.40" end="326.40" ego="av100" foe="bg_r_E_in_N_out.8">
        <minTTC time="310.10" position="5.25,11.00" type="7" value="1.42" speed="6.30"/>
        <maxDRAC time="310.10" position="5.25,11.00" type="7" value="2.22" speed="6.30"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="297.20" end="327.90" ego="bg_r_E_in_W_out.8" foe="bg_r_S_in_N_out.8">
        <minTTC time="309.20" position="2.65,1.75" type="11" value="2258.21" speed="0.01"/>
        <maxDRAC time="299.30" position="2.65,1.75" type="11" value="0.60" speed="6.26"/>
        <PET time="323.78" position="2.65,1.75" type="17" value="1.31" speed="7.36"/>
    </conflict>
    <conflict begin="309.40" end="327.90" ego="av106" foe="bg_r_S_in_N_out.8">
        <minTTC time="319.20" position="1.75,4.32" type="10" value="7.42" speed="1.89"/>
        <maxDRAC time="310.00" position="1.75,4.32" type="10" value="1.10" speed="8.30"/>
        <PET time="322.98" position="2.65,5.25" type="17" value="0.12" speed="7.36"/>
    </conflict>
    <conflict begin="297.20" end="330.70" ego="bg_r_S_in_N_out.8" foe="bg_r_E_in_W_out.8">
        <minTTC time="309.20" position="2.65,1.75" type="10" value="2258.21" speed="6.14"/>
        <maxDRAC time="299.30" position="2.65,1.75" type="10" value="0.60" speed="2.96"/>
        <PET time="323.78" position="2.65,1.75" type="17" value="1.31" speed="9.52"/>
    </conflict>
    <conflict begin="309.40" end="330.00" ego="bg_r_S_in_N_out.8" foe="av106">
        <minTTC time="319.20" position="1.75,4.32" type="11" value="7.42" speed="1.91"/>
        <maxDRAC time="310.00" position="1.75,4.32" type="11" value="1.10" speed="6.77"/>
        <PET time="322.98" position="2.65,5.25" type="17" value="0.12" speed="9.88"/>
    </conflict>
    <conflict begin="329.70" end="338.00" ego="bg_r_W_in_N_out.9" foe="av102">
        <minTTC time="329.90" position="-4.85,-0.73" type="11" value="3.63" speed="14.67"/>
        <maxDRAC time="331.30" position="-2.19,-0.81" type="10" value="4.43" speed="14.75"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="329.70" end="341.60" ego="bg_r_W_in_N_out.9" foe="av103">
        <minTTC time="335.60" position="-4.85,-0.73" type="13" value="47.97" speed="0.13"/>
        <maxDRAC time="331.60" position="-4.85,-0.73" type="11" value="3.58" speed="14.25"/>
        <PET time="338.78" position="-4.85,-0.73" type="17" value="2.55" speed="7.01"/>
    </conflict>
    <conflict begin="330.60" end="344.00" ego="bg_r_E_in_W_out.9" foe="bg_r_N_in_E_out.9">
        <minTTC time="331.10" position="0.18,5.25" type="11" value="3.82" speed="13.95"/>
        <maxDRAC time="331.20" position="-1.11,6.24" type="10" value="3.75" speed="13.93"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="329.70" end="344.00" ego="bg_r_W_in_N_out.9" foe="bg_r_N_in_E_out.9">
        <minTTC time="331.10" position="-0.73,4.82" type="10" value="2.06" speed="14.69"/>
        <maxDRAC time="331.40" position="-0.73,4.82" type="10" value="3.30" speed="14.69"/>
        <PET time="339.68" position="-0.81,2.19" type="17" value="1.68" speed="8.13"/>
    </conflict>
    <conflict begin="331.80" end="346.00" ego="bg_r_S_in_W_out.9" foe="bg_r_W_in_N_out.9">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="331.90" position="-4.82,-0.73" type="10" value="3.42" speed="9.32"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="329.20" end="341.60" ego="bg_r_W_in_E_out.9" foe="av103">
        <minTTC time="334.90" position="-0.21,-5.25" type="13" value="5.15" speed="1.94"/>
        <maxDRAC time="330.80" position="-0.21,-5.25" type="11" value="3.07" speed="14.64"/>
        <PET time="337.21" position="-0.21,-5.25" type="17" value="1.77" speed="8.32"/>
    </conflict>
    <conflict begin="330.10" end="344.00" ego="bg_r_E_in_S_out.9" foe="bg_r_N_in_E_out.9">
        <minTTC time="330.20" position="4.82,0.73" type="11" value="3.86" speed="13.95"/>
        <maxDRAC time="331.20" position="2.19,0.81" type="10" value="2.67" speed="13.92"/>
        <PET time="340.15" position="4.82,0.73" type="17" value="1.49" speed="6.96"/>
    </conflict>
    <conflict begin="330.10" end="343.70" ego="bg_r_E_in_S_out.9" foe="bg_r_W_in_E_out.9">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="330.50" position="-1.87,-5.25" type="10" value="3.43" speed="13.93"/>
        <PET time="341.43" position="-0.46,-4.31" type="17" value="3.51" speed="8.85"/>
    </conflict>
    <conflict begin="330.00" end="347.80" ego="bg_r_W_in_E_out.9" foe="bg_r_S_in_N_out.9">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="330.80" position="0.85,-5.25" type="11" value="3.05" speed="14.64"/>
        <PET time="342.68" position="1.75,-6.15" type="17" value="4.43" speed="16.31"/>
    </conflict>
    <conflict begin="330.10" end="347.30" ego="bg_r_W_in_E_out.9" foe="bg_r_E_in_S_out.9">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="330.50" position="-1.87,-5.25" type="11" value="3.43" speed="15.94"/>
        <PET time="341.43" position="-0.46,-4.31" type="17" value="3.51" speed="16.28"/>
    </conflict>
    <conflict begin="330.30" end="343.70" ego="bg_r_W_in_E_out.9" foe="bg_r_N_in_S_out.9">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="330.60" position="-6.15,-5.25" type="11" value="3.68" speed="15.49"/>
        <PET time="342.03" position="-5.25,-4.35" type="17" value="4.69" speed="16.38"/>
    </conflict>
    <conflict begin="329.70" end="346.00" ego="bg_r_N_in_E_out.9" foe="bg_r_W_in_N_out.9">
        <minTTC time="331.10" position="-0.73,4.82" type="11" value="2.06" speed="15.04"/>
        <maxDRAC time="331.40" position="-0.73,4.82" type="11" value="3.30" speed="13.71"/>
        <PET time="339.68" position="-0.81,2.19" type="17" value="1.68" speed="12.26"/>
    </conflict>
    <conflict begin="330.00" end="348.20" ego="bg_r_N_in_E_out.9" foe="bg_r_S_in_N_out.9">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="331.30" position="0.25,3.03" type="11" value="3.33" speed="14.16"/>
        <PET time="343.65" position="1.75,-1.10" type="17" value="5.37" speed="15.43"/>
    </conflict>
    <conflict begin="330.10" end="347.30" ego="bg_r_N_in_E_out.9" foe="bg_r_E_in_S_out.9">
        <minTTC time="330.20" position="4.82,0.73" type="10" value="3.86" speed="15.34"/>
        <maxDRAC time="331.20" position="2.19,0.81" type="11" value="2.67" speed="14.59"/>
        <PET time="340.15" position="4.82,0.73" type="17" value="1.49" speed="13.85"/>
    </conflict>
    <conflict begin="330.60" end="348.20" ego="bg_r_N_in_E_out.9" foe="bg_r_E_in_W_out.9">
        <minTTC time="331.10" position="0.18,5.25" type="10" value="3.82" speed="15.04"/>
        <maxDRAC time="331.20" position="-1.11,6.24" type="11" value="3.75" speed="14.59"/>
        <PET time="346.90" position="0.18,5.25" type="17" value="9.11" speed="15.34"/>
    </conflict>
    <conflict begin="329.70" end="344.60" ego="av102" foe="bg_r_W_in_N_out.9">
        <minTTC time="329.90" position="-4.85,-0.73" type="10" value="3.63" speed="5.45"/>
        <maxDRAC time="331.30" position="-2.19,-0.81" type="11" value="4.43" speed="7.52"/>
        <PET time="338.78" position="-4.85,-0.73" type="17" value="6.19" speed="8.30"/>
    </conflict>
    <conflict begin="330.30" end="344.60" ego="av102" foe="bg_r_N_in_S_out.9">
        <minTTC time="332.20" position="-5.25,1.90" type="12" value="2.52" speed="7.21"/>
        <maxDRAC time="331.60" position="-4.31,0.46" type="11" value="3.35" speed="7.27"/>
        <PET time="341.08" position="-5.25,1.90" type="17" value="8.19" speed="8.30"/>
    </conflict>
    <conflict begin="329.20" end="343.70" ego="av103" foe="bg_r_W_in_E_out.9">
        <minTTC time="334.90" position="-0.21,-5.25" type="12" value="5.15" speed="7.23"/>
        <maxDRAC time="330.80" position="-0.21,-5.25" type="10" value="3.07" speed="4.94"/>
        <PET time="337.21" position="-0.21,-5.25" type="17" value="1.77" speed="8.30"/>
    </conflict>
    <conflict begin="329.70" end="346.00" ego="av103" foe="bg_r_W_in_N_out.9">
        <minTTC time="335.60" position="-4.85,-0.73" type="12" value="47.97" speed="7.35"/>
        <maxDRAC time="331.60" position="-4.85,-0.73" type="10" value="3.58" speed="7.07"/>
        <PET time="338.78" position="-4.85,-0.73" type="17" value="2.55" speed="8.30"/>
    </conflict>
    <conflict begin="330.60" end="350.30" ego="bg_r_E_in_W_out.9" foe="bg_r_S_in_N_out.9">
        <minTTC time="334.60" position="2.65,5.25" type="11" value="4.92" speed="4.25"/>
        <maxDRAC time="331.40" position="2.65,5.25" type="11" value="1.77" speed="13.19"/>
        <PET time="346.48" position="2.65,5.25" type="17" value="1.24" speed="7.47"/>
    </conflict>
    <conflict begin="330.30" end="347.90" ego="bg_r_W_in_N_out.9" foe="bg_r_N_in_S_out.9">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="331.60" position="-6.24,-1.11" type="11" value="3.78" speed="14.25"/>
        <PET time="341.37" position="-5.25,0.18" type="17" value="1.64" speed="11.66"/>
    </conflict>
    <conflict begin="331.80" end="350.30" ego="bg_r_W_in_N_out.9" foe="bg_r_S_in_W_out.9">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="331.90" position="-4.82,-0.73" type="11" value="3.42" speed="12.90"/>
        <PET time="347.70" position="-2.19,-0.81" type="17" value="7.75" speed="14.76"/>
    </conflict>
    <conflict begin="330.30" end="338.00" ego="bg_r_N_in_S_out.9" foe="av102">
        <minTTC time="332.20" position="-5.25,1.90" type="13" value="2.52" speed="13.38"/>
        <maxDRAC time="331.60" position="-4.31,0.46" type="10" value="3.35" speed="13.36"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="330.30" end="343.70" ego="bg_r_N_in_S_out.9" foe="bg_r_W_in_E_out.9">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="330.60" position="-6.15,-5.25" type="10" value="3.68" speed="13.37"/>
        <PET time="342.03" position="-5.25,-4.35" type="17" value="4.69" speed="9.10"/>
    </conflict>
    <conflict begin="330.30" end="346.00" ego="bg_r_N_in_S_out.9" foe="bg_r_W_in_N_out.9">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="331.60" position="-6.24,-1.11" type="10" value="3.78" speed="13.36"/>
        <PET time="341.37" position="-5.25,0.18" type="17" value="1.64" speed="8.12"/>
    </conflict>
    <conflict begin="330.00" end="344.00" ego="bg_r_S_in_N_out.9" foe="bg_r_N_in_E_out.9">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="331.30" position="0.25,3.03" type="10" value="3.33" speed="9.16"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="330.00" end="343.70" ego="bg_r_S_in_N_out.9" foe="bg_r_W_in_E_out.9">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="330.80" position="0.85,-5.25" type="10" value="3.05" speed="9.57"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="330.60" end="353.20" ego="bg_r_S_in_N_out.9" foe="bg_r_E_in_W_out.9">
        <minTTC time="334.60" position="2.65,5.25" type="10" value="4.92" speed="6.84"/>
        <maxDRAC time="331.40" position="2.65,5.25" type="10" value="1.77" speed="9.10"/>
        <PET time="346.48" position="2.65,5.25" type="17" value="1.24" speed="13.74"/>
    </conflict>
</SSMLog>
