<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-17T09:42:50.041979+00:00 by Eclipse SUMO libsumo 1.28.0
<libsumoConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/libsumoConfiguration.xsd">

    <input>
        <net-file value="/tmp/wtcmp/networks/intersection.net.xml"/>
        <route-files value="/tmp/wtcmp/routes/intersection.rou.xml,/tmp/mach3-sumo-27zuxwhl/intersection.background.rou.xml"/>
    </input>

    <output>
        <queue-output value="/tmp/wtcmp/evaluation/compare/intersection/mach3/sumo/seed3.queue.xml"/>
        <queue-output.aggregation value="60"/>
        <queue-output.percentile value="95"/>
        <tripinfo-output value="/tmp/wtcmp/evaluation/compare/intersection/mach3/sumo/seed3.tripinfo.xml"/>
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
        <device.ssm.file value="/tmp/wtcmp/evaluation/compare/intersection/mach3/sumo/seed3.ssm.xml"/>
    </ssm_device>

    <random_number>
        <seed value="3"/>
    </random_number>

</libsumoConfiguration>
-->

<SSMLog>
    <conflict begin="5.90" end="19.50" ego="bg_r_N_in_E_out.0" foe="bg_r_W_in_N_out.0">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="6.30" position="-0.81,2.19" type="10" value="3.14" speed="14.40"/>
        <PET time="15.63" position="-0.73,4.82" type="17" value="1.51" speed="6.73"/>
    </conflict>
    <conflict begin="5.90" end="20.80" ego="bg_r_N_in_E_out.0" foe="bg_r_E_in_S_out.0">
        <minTTC time="7.60" position="2.19,0.81" type="11" value="2.47" speed="14.42"/>
        <maxDRAC time="7.70" position="4.82,0.73" type="10" value="3.03" speed="14.38"/>
        <PET time="16.52" position="2.19,0.81" type="17" value="1.68" speed="8.13"/>
    </conflict>
    <conflict begin="7.20" end="21.30" ego="bg_r_E_in_W_out.0" foe="bg_r_N_in_S_out.0">
        <minTTC time="12.40" position="-4.35,1.75" type="11" value="9.15" speed="2.70"/>
        <maxDRAC time="7.40" position="-5.25,2.65" type="10" value="3.24" speed="13.36"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="5.60" end="21.30" ego="bg_r_W_in_N_out.0" foe="bg_r_N_in_S_out.0">
        <minTTC time="6.30" position="-5.25,0.18" type="10" value="3.27" speed="16.28"/>
        <maxDRAC time="6.60" position="-6.24,-1.11" type="11" value="3.83" speed="14.97"/>
        <PET time="14.87" position="-5.25,0.18" type="17" value="1.59" speed="11.67"/>
    </conflict>
    <conflict begin="7.20" end="22.80" ego="bg_r_E_in_W_out.0" foe="bg_r_N_in_E_out.0">
        <minTTC time="14.20" position="-0.10,3.65" type="10" value="3.13" speed="5.01"/>
        <maxDRAC time="7.90" position="-0.10,3.65" type="10" value="3.34" speed="13.31"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="5.90" end="22.80" ego="bg_r_W_in_N_out.0" foe="bg_r_N_in_E_out.0">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="6.30" position="-0.81,2.19" type="11" value="3.14" speed="16.28"/>
        <PET time="15.63" position="-0.73,4.82" type="17" value="1.51" speed="13.58"/>
    </conflict>
    <conflict begin="5.60" end="19.50" ego="bg_r_N_in_S_out.0" foe="bg_r_W_in_N_out.0">
        <minTTC time="6.30" position="-5.25,0.18" type="11" value="3.27" speed="15.12"/>
        <maxDRAC time="6.60" position="-6.24,-1.11" type="10" value="3.83" speed="15.09"/>
        <PET time="14.87" position="-5.25,0.18" type="17" value="1.59" speed="8.25"/>
    </conflict>
    <conflict begin="7.00" end="21.30" ego="bg_r_W_in_E_out.0" foe="bg_r_N_in_S_out.0">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="7.30" position="-5.25,-4.35" type="10" value="2.76" speed="11.99"/>
        <PET time="17.76" position="-6.15,-5.25" type="17" value="1.45" speed="6.83"/>
    </conflict>
    <conflict begin="5.90" end="20.80" ego="bg_r_E_in_S_out.0" foe="bg_r_N_in_E_out.0">
        <minTTC time="7.60" position="2.19,0.81" type="10" value="2.47" speed="14.55"/>
        <maxDRAC time="7.70" position="4.82,0.73" type="11" value="3.03" speed="14.22"/>
        <PET time="16.52" position="2.19,0.81" type="17" value="1.68" speed="12.07"/>
    </conflict>
    <conflict begin="7.60" end="23.30" ego="bg_r_E_in_S_out.0" foe="bg_r_S_in_N_out.0">
        <minTTC time="7.70" position="1.75,-3.60" type="10" value="5.02" speed="14.22"/>
        <maxDRAC time="7.80" position="3.65,0.10" type="11" value="3.12" speed="13.77"/>
        <PET time="21.91" position="1.75,-3.60" type="17" value="6.89" speed="14.57"/>
    </conflict>
    <conflict begin="7.00" end="25.30" ego="bg_r_N_in_S_out.0" foe="bg_r_W_in_E_out.0">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="7.30" position="-5.25,-4.35" type="11" value="2.76" speed="14.71"/>
        <PET time="17.76" position="-6.15,-5.25" type="17" value="1.45" speed="14.44"/>
    </conflict>
    <conflict begin="7.20" end="24.20" ego="bg_r_N_in_S_out.0" foe="bg_r_E_in_W_out.0">
        <minTTC time="12.40" position="-4.35,1.75" type="10" value="9.15" speed="1.45"/>
        <maxDRAC time="7.40" position="-5.25,2.65" type="11" value="3.24" speed="14.26"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="7.20" end="27.20" ego="bg_r_N_in_E_out.0" foe="bg_r_E_in_W_out.0">
        <minTTC time="14.20" position="-0.10,3.65" type="11" value="3.13" speed="2.01"/>
        <maxDRAC time="7.90" position="-0.10,3.65" type="11" value="3.34" speed="13.61"/>
        <PET time="24.63" position="3.60,1.75" type="17" value="7.65" speed="14.40"/>
    </conflict>
    <conflict begin="7.60" end="27.20" ego="bg_r_N_in_E_out.0" foe="bg_r_S_in_N_out.0">
        <minTTC time="7.80" position="1.75,-1.10" type="10" value="5.14" speed="14.06"/>
        <maxDRAC time="7.90" position="0.25,3.03" type="11" value="3.01" speed="13.61"/>
        <PET time="22.34" position="1.75,-1.10" type="17" value="5.27" speed="14.39"/>
    </conflict>
    <conflict begin="7.60" end="29.00" ego="bg_r_W_in_E_out.0" foe="bg_r_S_in_N_out.0">
        <minTTC time="9.90" position="0.85,-5.25" type="11" value="2.29" speed="11.84"/>
        <maxDRAC time="9.90" position="0.85,-5.25" type="11" value="1.97" speed="11.84"/>
        <PET time="21.36" position="1.75,-6.15" type="17" value="1.45" speed="11.95"/>
    </conflict>
    <conflict begin="7.60" end="20.80" ego="bg_r_S_in_N_out.0" foe="bg_r_E_in_S_out.0">
        <minTTC time="7.70" position="1.75,-3.60" type="11" value="5.02" speed="11.08"/>
        <maxDRAC time="7.80" position="3.65,0.10" type="10" value="3.12" speed="11.10"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="7.60" end="31.80" ego="bg_r_S_in_N_out.0" foe="bg_r_E_in_W_out.0">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="8.10" position="2.65,1.75" type="10" value="1.80" speed="11.08"/>
        <PET time="24.82" position="2.65,1.75" type="17" value="1.26" speed="11.08"/>
    </conflict>
    <conflict begin="7.60" end="22.80" ego="bg_r_S_in_N_out.0" foe="bg_r_N_in_E_out.0">
        <minTTC time="7.80" position="1.75,-1.10" type="11" value="5.14" speed="11.10"/>
        <maxDRAC time="7.90" position="0.25,3.03" type="10" value="3.01" speed="11.09"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="7.60" end="25.30" ego="bg_r_S_in_N_out.0" foe="bg_r_W_in_E_out.0">
        <minTTC time="9.90" position="0.85,-5.25" type="10" value="2.29" speed="11.08"/>
        <maxDRAC time="9.90" position="0.85,-5.25" type="10" value="1.97" speed="11.08"/>
        <PET time="21.36" position="1.75,-6.15" type="17" value="1.45" speed="6.65"/>
    </conflict>
    <conflict begin="7.60" end="29.00" ego="bg_r_E_in_W_out.0" foe="bg_r_S_in_N_out.0">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="8.10" position="2.65,1.75" type="11" value="1.80" speed="13.00"/>
        <PET time="24.82" position="2.65,1.75" type="17" value="1.26" speed="7.24"/>
    </conflict>
    <conflict begin="42.70" end="57.00" ego="bg_r_W_in_E_out.1" foe="bg_r_S_in_N_out.1">
        <minTTC time="43.80" position="0.85,-5.25" type="11" value="3.74" speed="12.64"/>
        <maxDRAC time="44.70" position="1.75,-6.15" type="10" value="3.46" speed="12.68"/>
        <PET time="52.29" position="0.85,-5.25" type="17" value="1.64" speed="8.59"/>
    </conflict>
    <conflict begin="42.70" end="57.00" ego="bg_r_S_in_N_out.1" foe="bg_r_W_in_E_out.1">
        <minTTC time="43.80" position="0.85,-5.25" type="10" value="3.74" speed="11.05"/>
        <maxDRAC time="44.70" position="1.75,-6.15" type="11" value="3.46" speed="11.72"/>
        <PET time="52.29" position="0.85,-5.25" type="17" value="1.64" speed="11.76"/>
    </conflict>
    <conflict begin="43.20" end="57.40" ego="bg_r_S_in_N_out.1" foe="bg_r_E_in_S_out.1">
        <minTTC time="43.80" position="1.75,-3.60" type="11" value="2.97" speed="11.05"/>
        <maxDRAC time="44.80" position="1.75,-3.60" type="11" value="3.01" speed="11.32"/>
        <PET time="56.17" position="3.65,0.10" type="17" value="5.16" speed="14.20"/>
    </conflict>
    <conflict begin="42.90" end="53.70" ego="bg_r_N_in_E_out.1" foe="av3">
        <minTTC time="45.50" position="0.18,5.25" type="10" value="1.44" speed="12.30"/>
        <maxDRAC time="45.70" position="-1.12,6.27" type="11" value="3.50" speed="11.68"/>
        <PET time="52.25" position="-1.12,6.27" type="17" value="4.32" speed="6.37"/>
    </conflict>
    <conflict begin="43.40" end="63.10" ego="bg_r_S_in_W_out.1" foe="bg_r_E_in_S_out.1">
        <minTTC time="44.60" position="0.81,-2.19" type="10" value="3.75" speed="11.91"/>
        <maxDRAC time="45.00" position="0.73,-4.82" type="11" value="1.29" speed="10.97"/>
        <PET time="59.15" position="0.73,-4.82" type="17" value="1.44" speed="7.09"/>
    </conflict>
    <conflict begin="42.90" end="54.60" ego="av3" foe="bg_r_N_in_E_out.1">
        <minTTC time="45.50" position="0.18,5.25" type="11" value="1.44" speed="6.03"/>
        <maxDRAC time="45.70" position="-1.12,6.27" type="10" value="3.50" speed="5.59"/>
        <PET time="52.25" position="-1.12,6.27" type="17" value="4.32" speed="8.29"/>
    </conflict>
    <conflict begin="43.20" end="63.10" ego="bg_r_N_in_E_out.1" foe="bg_r_E_in_S_out.1">
        <minTTC time="45.60" position="2.19,0.81" type="11" value="2.24" speed="12.13"/>
        <maxDRAC time="46.20" position="2.19,0.81" type="11" value="2.13" speed="9.43"/>
        <PET time="55.91" position="4.82,0.73" type="17" value="1.45" speed="12.32"/>
    </conflict>
    <conflict begin="43.20" end="59.80" ego="bg_r_E_in_S_out.1" foe="bg_r_N_in_E_out.1">
        <minTTC time="45.60" position="2.19,0.81" type="10" value="2.24" speed="11.74"/>
        <maxDRAC time="46.20" position="2.19,0.81" type="10" value="2.13" speed="11.47"/>
        <PET time="55.91" position="4.82,0.73" type="17" value="1.45" speed="7.00"/>
    </conflict>
    <conflict begin="43.20" end="57.00" ego="bg_r_E_in_S_out.1" foe="bg_r_S_in_N_out.1">
        <minTTC time="43.80" position="1.75,-3.60" type="10" value="2.97" speed="11.77"/>
        <maxDRAC time="44.80" position="1.75,-3.60" type="10" value="3.01" speed="11.76"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="43.40" end="66.30" ego="bg_r_E_in_S_out.1" foe="bg_r_S_in_W_out.1">
        <minTTC time="44.60" position="0.81,-2.19" type="11" value="3.75" speed="11.80"/>
        <maxDRAC time="45.00" position="0.73,-4.82" type="10" value="1.29" speed="11.68"/>
        <PET time="59.15" position="0.73,-4.82" type="17" value="1.44" speed="11.70"/>
    </conflict>
    <conflict begin="58.30" end="80.60" ego="av9" foe="av5">
        <minTTC time="69.30" position="1.90,5.25" type="11" value="5.81" speed="1.43"/>
        <maxDRAC time="62.60" position="1.90,5.25" type="11" value="0.76" speed="6.93"/>
        <PET time="74.18" position="0.45,4.28" type="17" value="0.86" speed="4.06"/>
    </conflict>
    <conflict begin="58.30" end="80.20" ego="av5" foe="av9">
        <minTTC time="69.30" position="1.90,5.25" type="10" value="5.81" speed="2.09"/>
        <maxDRAC time="62.60" position="1.90,5.25" type="10" value="0.76" speed="1.42"/>
        <PET time="74.18" position="0.45,4.28" type="17" value="0.86" speed="6.45"/>
    </conflict>
    <conflict begin="77.40" end="98.20" ego="av11" foe="bg_r_E_in_N_out.2">
        <minTTC time="80.00" position="5.25,11.00" type="6" value="2.03" speed="6.49"/>
        <maxDRAC time="79.50" position="5.25,11.00" type="6" value="3.08" speed="5.77"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="77.50" end="98.20" ego="bg_r_E_in_N_out.2" foe="av11">
        <minTTC time="80.00" position="5.25,11.00" type="7" value="2.03" speed="10.88"/>
        <maxDRAC time="79.50" position="5.25,11.00" type="7" value="3.08" speed="13.13"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="76.20" end="96.30" ego="av15" foe="av10">
        <minTTC time="85.30" position="-4.28,0.45" type="10" value="2.23" speed="3.06"/>
        <maxDRAC time="82.60" position="-5.25,1.90" type="11" value="0.64" speed="4.24"/>
        <PET time="89.79" position="-4.28,0.45" type="17" value="0.90" speed="8.19"/>
    </conflict>
    <conflict begin="76.20" end="94.90" ego="av10" foe="av15">
        <minTTC time="85.30" position="-4.28,0.45" type="11" value="2.23" speed="1.72"/>
        <maxDRAC time="82.60" position="-5.25,1.90" type="10" value="0.64" speed="2.09"/>
        <PET time="89.79" position="-4.28,0.45" type="17" value="0.90" speed="5.53"/>
    </conflict>
    <conflict begin="78.20" end="101.20" ego="bg_r_E_in_S_out.2" foe="bg_r_W_in_E_out.2">
        <minTTC time="86.80" position="-1.87,-5.25" type="10" value="134.26" speed="0.99"/>
        <maxDRAC time="79.10" position="-0.46,-4.31" type="11" value="2.68" speed="15.04"/>
        <PET time="94.36" position="-1.87,-5.25" type="17" value="1.39" speed="12.44"/>
    </conflict>
    <conflict begin="78.70" end="101.10" ego="bg_r_E_in_S_out.2" foe="bg_r_N_in_E_out.2">
        <minTTC time="79.30" position="2.19,0.81" type="10" value="4.20" speed="14.25"/>
        <maxDRAC time="79.20" position="4.82,0.73" type="11" value="3.43" speed="14.59"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="78.20" end="101.20" ego="av15" foe="bg_r_W_in_E_out.2">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="80.50" position="-6.18,-5.25" type="10" value="3.29" speed="7.15"/>
        <PET time="93.47" position="-6.18,-5.25" type="17" value="3.63" speed="8.30"/>
    </conflict>
    <conflict begin="80.10" end="104.00" ego="bg_r_E_in_W_out.2" foe="bg_r_W_in_N_out.2">
        <minTTC time="81.60" position="1.87,5.25" type="11" value="3.69" speed="11.18"/>
        <maxDRAC time="81.40" position="1.87,5.25" type="11" value="0.72" speed="11.20"/>
        <PET time="100.25" position="1.87,5.25" type="17" value="1.29" speed="7.70"/>
    </conflict>
    <conflict begin="78.20" end="94.90" ego="bg_r_W_in_E_out.2" foe="av15">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="80.50" position="-6.18,-5.25" type="11" value="3.29" speed="13.13"/>
        <PET time="93.47" position="-6.18,-5.25" type="17" value="3.63" speed="6.45"/>
    </conflict>
    <conflict begin="78.20" end="98.00" ego="bg_r_W_in_E_out.2" foe="bg_r_E_in_S_out.2">
        <minTTC time="86.80" position="-1.87,-5.25" type="11" value="134.26" speed="0.07"/>
        <maxDRAC time="79.10" position="-0.46,-4.31" type="10" value="2.68" speed="13.49"/>
        <PET time="94.36" position="-1.87,-5.25" type="17" value="1.39" speed="7.66"/>
    </conflict>
    <conflict begin="80.10" end="107.00" ego="bg_r_E_in_W_out.2" foe="bg_r_N_in_E_out.2">
        <minTTC time="92.30" position="0.18,5.25" type="11" value="12404.27" speed="0.00"/>
        <maxDRAC time="80.10" position="-1.11,6.24" type="10" value="1.44" speed="11.16"/>
        <PET time="102.97" position="-1.11,6.24" type="17" value="1.50" speed="11.18"/>
    </conflict>
    <conflict begin="80.20" end="107.00" ego="bg_r_S_in_N_out.2" foe="bg_r_E_in_W_out.2">
        <minTTC time="84.50" position="5.25,4.35" type="11" value="9.40" speed="4.70"/>
        <maxDRAC time="85.50" position="6.15,5.25" type="10" value="1.40" speed="6.47"/>
        <PET time="101.94" position="5.25,4.35" type="17" value="1.28" speed="9.23"/>
    </conflict>
    <conflict begin="80.10" end="107.00" ego="bg_r_W_in_N_out.2" foe="bg_r_E_in_W_out.2">
        <minTTC time="81.60" position="1.87,5.25" type="10" value="3.69" speed="11.76"/>
        <maxDRAC time="81.40" position="1.87,5.25" type="10" value="0.72" speed="11.72"/>
        <PET time="100.25" position="1.87,5.25" type="17" value="1.29" speed="11.76"/>
    </conflict>
    <conflict begin="80.10" end="111.10" ego="bg_r_E_in_W_out.2" foe="bg_r_N_in_S_out.2">
        <minTTC time="85.40" position="-4.35,5.25" type="11" value="3.02" speed="6.63"/>
        <maxDRAC time="82.00" position="-4.35,5.25" type="11" value="1.09" speed="10.11"/>
        <PET time="103.47" position="-5.25,6.15" type="17" value="1.47" speed="11.13"/>
    </conflict>
    <conflict begin="80.20" end="107.00" ego="bg_r_E_in_W_out.2" foe="bg_r_S_in_N_out.2">
        <minTTC time="84.50" position="5.25,4.35" type="10" value="9.40" speed="5.55"/>
        <maxDRAC time="85.50" position="6.15,5.25" type="11" value="1.40" speed="6.18"/>
        <PET time="101.94" position="5.25,4.35" type="17" value="1.28" speed="10.51"/>
    </conflict>
    <conflict begin="80.10" end="107.00" ego="bg_r_N_in_S_out.2" foe="bg_r_E_in_W_out.2">
        <minTTC time="85.40" position="-4.35,5.25" type="10" value="3.02" speed="3.69"/>
        <maxDRAC time="82.00" position="-4.35,5.25" type="10" value="1.09" speed="6.89"/>
        <PET time="103.47" position="-5.25,6.15" type="17" value="1.47" speed="6.80"/>
    </conflict>
    <conflict begin="78.70" end="98.00" ego="bg_r_N_in_E_out.2" foe="bg_r_E_in_S_out.2">
        <minTTC time="79.30" position="2.19,0.81" type="11" value="4.20" speed="12.57"/>
        <maxDRAC time="79.20" position="4.82,0.73" type="10" value="3.43" speed="12.65"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="80.10" end="107.00" ego="bg_r_N_in_E_out.2" foe="bg_r_E_in_W_out.2">
        <minTTC time="92.30" position="0.18,5.25" type="10" value="12404.27" speed="1.58"/>
        <maxDRAC time="80.10" position="-1.11,6.24" type="11" value="1.44" speed="10.41"/>
        <PET time="102.97" position="-1.11,6.24" type="17" value="1.50" speed="6.74"/>
    </conflict>
    <conflict begin="86.60" end="123.60" ego="av16" foe="av13">
        <minTTC time="112.10" position="-2.17,-0.83" type="12" value="0.78" speed="2.85"/>
        <maxDRAC time="111.70" position="-2.17,-0.83" type="12" value="1.05" speed="1.84"/>
        <PET time="115.89" position="-2.17,-0.83" type="17" value="3.13" speed="8.30"/>
    </conflict>
    <conflict begin="97.80" end="123.60" ego="av19" foe="av13">
        <minTTC time="111.30" position="-4.28,0.45" type="10" value="3.36" speed="3.83"/>
        <maxDRAC time="111.40" position="-5.25,1.90" type="11" value="0.66" speed="3.42"/>
        <PET time="117.04" position="-4.28,0.45" type="17" value="0.87" speed="8.25"/>
    </conflict>
    <conflict begin="86.60" end="119.10" ego="av13" foe="av16">
        <minTTC time="112.10" position="-2.17,-0.83" type="13" value="0.78" speed="3.16"/>
        <maxDRAC time="111.70" position="-2.17,-0.83" type="13" value="1.05" speed="2.77"/>
        <PET time="115.89" position="-2.17,-0.83" type="17" value="3.13" speed="5.33"/>
    </conflict>
    <conflict begin="97.80" end="122.20" ego="av13" foe="av19">
        <minTTC time="111.30" position="-4.28,0.45" type="11" value="3.36" speed="2.13"/>
        <maxDRAC time="111.40" position="-5.25,1.90" type="10" value="0.66" speed="2.26"/>
        <PET time="117.04" position="-4.28,0.45" type="17" value="0.87" speed="6.30"/>
    </conflict>
    <conflict begin="113.30" end="130.50" ego="av13" foe="bg_r_E_in_S_out.3">
        <minTTC time="115.30" position="0.83,-2.17" type="12" value="2.38" speed="0.27"/>
        <maxDRAC time="115.40" position="0.83,-2.17" type="12" value="3.08" speed="0.39"/>
        <PET time="126.32" position="0.83,-2.17" type="17" value="9.68" speed="8.30"/>
    </conflict>
    <conflict begin="100.80" end="131.20" ego="av21" foe="av14">
        <minTTC time="121.80" position="-4.28,0.45" type="12" value="0.91" speed="2.38"/>
        <maxDRAC time="120.70" position="-5.25,1.90" type="11" value="1.51" speed="3.59"/>
        <PET time="124.44" position="-4.28,0.45" type="17" value="0.60" speed="8.24"/>
    </conflict>
    <conflict begin="113.60" end="123.60" ego="bg_r_E_in_S_out.3" foe="av13">
        <minTTC time="115.30" position="0.83,-2.17" type="13" value="2.38" speed="14.81"/>
        <maxDRAC time="115.40" position="0.83,-2.17" type="13" value="3.08" speed="14.44"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="114.50" end="135.60" ego="bg_r_E_in_S_out.3" foe="bg_r_N_in_E_out.3">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="115.40" position="4.82,0.73" type="11" value="3.60" speed="14.44"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="100.80" end="130.10" ego="av14" foe="av21">
        <minTTC time="121.80" position="-4.28,0.45" type="13" value="0.91" speed="2.91"/>
        <maxDRAC time="120.70" position="-5.25,1.90" type="10" value="1.51" speed="2.89"/>
        <PET time="124.44" position="-4.28,0.45" type="17" value="0.60" speed="4.18"/>
    </conflict>
    <conflict begin="114.50" end="138.70" ego="bg_r_N_in_E_out.3" foe="av17">
        <minTTC time="132.80" position="-0.73,4.85" type="13" value="6.31" speed="0.86"/>
        <maxDRAC time="117.30" position="-0.73,4.85" type="11" value="0.52" speed="11.21"/>
        <PET time="134.75" position="-0.73,4.85" type="17" value="1.49" speed="6.96"/>
    </conflict>
    <conflict begin="114.50" end="133.00" ego="bg_r_N_in_E_out.3" foe="bg_r_E_in_S_out.3">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="115.40" position="4.82,0.73" type="10" value="3.60" speed="13.03"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="114.50" end="141.90" ego="av17" foe="bg_r_N_in_E_out.3">
        <minTTC time="132.80" position="-0.73,4.85" type="12" value="6.31" speed="5.48"/>
        <maxDRAC time="117.30" position="-0.73,4.85" type="10" value="0.52" speed="0.48"/>
        <PET time="134.75" position="-0.73,4.85" type="17" value="1.49" speed="8.30"/>
    </conflict>
    <conflict begin="114.90" end="147.60" ego="bg_r_E_in_W_out.3" foe="bg_r_S_in_N_out.3">
        <minTTC time="124.30" position="5.25,4.35" type="10" value="3.78" speed="3.40"/>
        <maxDRAC time="115.50" position="1.75,0.85" type="10" value="0.92" speed="13.91"/>
        <PET time="142.44" position="5.25,4.35" type="17" value="1.22" speed="10.43"/>
    </conflict>
    <conflict begin="114.90" end="147.60" ego="bg_r_S_in_N_out.3" foe="bg_r_E_in_W_out.3">
        <minTTC time="124.30" position="5.25,4.35" type="11" value="3.78" speed="4.81"/>
        <maxDRAC time="115.50" position="1.75,0.85" type="11" value="0.92" speed="9.18"/>
        <PET time="142.44" position="5.25,4.35" type="17" value="1.22" speed="9.36"/>
    </conflict>
    <conflict begin="115.10" end="147.60" ego="bg_r_N_in_S_out.3" foe="bg_r_E_in_W_out.3">
        <minTTC time="115.40" position="-5.25,2.65" type="11" value="4.60" speed="11.87"/>
        <maxDRAC time="115.70" position="-4.35,1.75" type="10" value="1.38" speed="11.82"/>
        <PET time="141.73" position="-4.35,5.25" type="17" value="1.26" speed="10.68"/>
    </conflict>
    <conflict begin="115.10" end="143.80" ego="bg_r_N_in_S_out.3" foe="bg_r_S_in_W_out.2">
        <minTTC time="120.00" position="-4.31,0.46" type="10" value="8.87" speed="4.23"/>
        <maxDRAC time="117.00" position="-5.25,1.87" type="11" value="0.72" speed="10.18"/>
        <PET time="140.05" position="-5.25,1.87" type="17" value="1.29" speed="7.53"/>
    </conflict>
    <conflict begin="115.10" end="146.90" ego="bg_r_S_in_W_out.2" foe="bg_r_N_in_S_out.3">
        <minTTC time="120.00" position="-4.31,0.46" type="11" value="8.87" speed="1.91"/>
        <maxDRAC time="117.00" position="-5.25,1.87" type="10" value="0.72" speed="1.15"/>
        <PET time="140.05" position="-5.25,1.87" type="17" value="1.29" speed="11.05"/>
    </conflict>
    <conflict begin="115.10" end="146.90" ego="bg_r_E_in_W_out.3" foe="bg_r_N_in_S_out.3">
        <minTTC time="115.40" position="-5.25,2.65" type="10" value="4.60" speed="14.10"/>
        <maxDRAC time="115.70" position="-4.35,1.75" type="11" value="1.38" speed="13.29"/>
        <PET time="141.73" position="-4.35,5.25" type="17" value="1.26" speed="9.06"/>
    </conflict>
    <conflict begin="139.40" end="162.80" ego="av24" foe="av29">
        <minTTC time="150.20" position="6.17,5.25" type="12" value="0.66" speed="4.42"/>
        <maxDRAC time="150.10" position="6.17,5.25" type="12" value="1.94" speed="4.27"/>
        <PET time="152.36" position="6.17,5.25" type="17" value="1.35" speed="8.29"/>
    </conflict>
    <conflict begin="142.40" end="165.00" ego="av28" foe="av30">
        <minTTC time="164.60" position="0.21,5.25" type="12" value="0.01" speed="1.02"/>
        <maxDRAC time="164.10" position="0.21,5.25" type="12" value="1.41" speed="0.68"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="142.40" end="165.00" ego="av30" foe="av28">
        <minTTC time="164.60" position="0.21,5.25" type="13" value="0.01" speed="1.35"/>
        <maxDRAC time="164.10" position="0.21,5.25" type="13" value="1.41" speed="1.41"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="139.40" end="156.10" ego="av29" foe="av24">
        <minTTC time="150.20" position="6.17,5.25" type="13" value="0.66" speed="2.70"/>
        <maxDRAC time="150.10" position="6.17,5.25" type="13" value="1.94" speed="2.90"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="139.40" end="165.40" ego="av29" foe="av23">
        <minTTC time="152.50" position="1.90,5.25" type="11" value="2.15" speed="1.86"/>
        <maxDRAC time="150.20" position="1.90,5.25" type="11" value="0.44" speed="2.70"/>
        <PET time="158.89" position="0.45,4.28" type="17" value="0.79" speed="8.15"/>
    </conflict>
    <conflict begin="139.40" end="164.10" ego="av23" foe="av29">
        <minTTC time="152.50" position="1.90,5.25" type="10" value="2.15" speed="1.52"/>
        <maxDRAC time="150.20" position="1.90,5.25" type="10" value="0.44" speed="1.41"/>
        <PET time="158.89" position="0.45,4.28" type="17" value="0.79" speed="5.26"/>
    </conflict>
    <conflict begin="151.70" end="178.20" ego="bg_r_E_in_S_out.4" foe="bg_r_S_in_N_out.4">
        <minTTC time="156.00" position="3.65,0.10" type="11" value="3880.23" speed="0.00"/>
        <maxDRAC time="152.10" position="3.65,0.10" type="11" value="3.14" speed="12.20"/>
        <PET time="176.91" position="1.75,-3.60" type="17" value="8.29" speed="14.61"/>
    </conflict>
    <conflict begin="151.80" end="180.40" ego="bg_r_N_in_S_out.4" foe="bg_r_W_in_E_out.4">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="154.60" position="-6.15,-5.25" type="10" value="0.89" speed="6.15"/>
        <PET time="172.72" position="-6.15,-5.25" type="17" value="1.43" speed="14.92"/>
    </conflict>
    <conflict begin="151.70" end="184.00" ego="bg_r_W_in_E_out.4" foe="bg_r_S_in_N_out.4">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="152.70" position="0.85,-5.25" type="11" value="2.79" speed="12.90"/>
        <PET time="176.38" position="1.75,-6.15" type="17" value="1.43" speed="8.65"/>
    </conflict>
    <conflict begin="151.80" end="176.30" ego="bg_r_W_in_E_out.4" foe="bg_r_N_in_S_out.4">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="154.60" position="-6.15,-5.25" type="11" value="0.89" speed="4.37"/>
        <PET time="172.72" position="-6.15,-5.25" type="17" value="1.43" speed="6.67"/>
    </conflict>
    <conflict begin="151.70" end="174.40" ego="bg_r_S_in_N_out.4" foe="bg_r_E_in_S_out.4">
        <minTTC time="156.00" position="3.65,0.10" type="10" value="3880.23" speed="5.10"/>
        <maxDRAC time="152.10" position="3.65,0.10" type="10" value="3.14" speed="10.96"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="151.70" end="180.40" ego="bg_r_S_in_N_out.4" foe="bg_r_W_in_E_out.4">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="152.70" position="0.85,-5.25" type="10" value="2.79" speed="10.94"/>
        <PET time="176.38" position="1.75,-6.15" type="17" value="1.43" speed="6.66"/>
    </conflict>
    <conflict begin="173.80" end="189.10" ego="av33" foe="av38">
        <minTTC time="188.90" position="11.00,-5.25" type="6" value="1.20" speed="6.53"/>
        <maxDRAC time="188.90" position="11.00,-5.25" type="6" value="1.87" speed="6.53"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="173.80" end="189.10" ego="av38" foe="av33">
        <minTTC time="188.90" position="11.00,-5.25" type="7" value="1.20" speed="4.50"/>
        <maxDRAC time="188.90" position="11.00,-5.25" type="7" value="1.87" speed="4.50"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="185.90" end="196.20" ego="bg_r_N_in_E_out.5" foe="bg_r_E_in_W_out.4">
        <minTTC time="187.70" position="3.60,1.75" type="10" value="2.35" speed="14.48"/>
        <maxDRAC time="187.90" position="-0.10,3.65" type="11" value="3.33" speed="13.60"/>
        <PET time="193.92" position="-0.10,3.65" type="17" value="3.70" speed="7.41"/>
    </conflict>
    <conflict begin="185.50" end="196.60" ego="bg_r_E_in_W_out.4" foe="bg_r_N_in_E_out.5">
        <minTTC time="187.70" position="3.60,1.75" type="11" value="2.35" speed="2.31"/>
        <maxDRAC time="187.90" position="-0.10,3.65" type="10" value="3.33" speed="2.67"/>
        <PET time="193.92" position="-0.10,3.65" type="17" value="3.70" speed="15.45"/>
    </conflict>
    <conflict begin="186.00" end="199.80" ego="bg_r_E_in_W_out.4" foe="bg_r_N_in_S_out.5">
        <minTTC time="188.60" position="-4.35,1.75" type="11" value="2.59" speed="4.04"/>
        <maxDRAC time="188.70" position="-5.25,2.65" type="10" value="3.11" speed="4.27"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="186.80" end="200.80" ego="bg_r_E_in_W_out.5" foe="bg_r_N_in_E_out.5">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="187.90" position="-0.10,3.65" type="10" value="3.35" speed="9.43"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="186.30" end="196.20" ego="bg_r_N_in_S_out.5" foe="bg_r_E_in_W_out.4">
        <minTTC time="188.60" position="-4.35,1.75" type="10" value="2.59" speed="13.22"/>
        <maxDRAC time="188.70" position="-5.25,2.65" type="11" value="3.11" speed="12.77"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="186.30" end="203.30" ego="bg_r_N_in_S_out.5" foe="bg_r_W_in_E_out.5">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="187.90" position="-6.15,-1.75" type="10" value="3.71" speed="13.33"/>
        <PET time="199.32" position="-5.25,-0.85" type="17" value="2.36" speed="5.39"/>
    </conflict>
    <conflict begin="186.80" end="205.20" ego="bg_r_N_in_E_out.5" foe="bg_r_E_in_W_out.5">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="187.90" position="-0.10,3.65" type="11" value="3.35" speed="13.60"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="187.30" end="203.60" ego="bg_r_N_in_E_out.5" foe="bg_r_W_in_N_out.5">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="187.80" position="-0.73,4.82" type="11" value="3.54" speed="14.05"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="187.30" end="200.80" ego="bg_r_W_in_N_out.5" foe="bg_r_N_in_E_out.5">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="187.80" position="-0.73,4.82" type="10" value="3.54" speed="13.84"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="186.30" end="203.30" ego="bg_r_W_in_E_out.5" foe="bg_r_N_in_S_out.5">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="187.90" position="-6.15,-1.75" type="11" value="3.71" speed="13.81"/>
        <PET time="199.32" position="-5.25,-0.85" type="17" value="2.36" speed="14.27"/>
    </conflict>
    <conflict begin="221.00" end="228.10" ego="bg_r_W_in_N_out.6" foe="av46">
        <minTTC time="222.00" position="-4.85,-0.73" type="13" value="2.35" speed="16.78"/>
        <maxDRAC time="222.00" position="-4.85,-0.73" type="13" value="3.57" speed="16.78"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="220.80" end="234.70" ego="av46" foe="bg_r_W_in_N_out.6">
        <minTTC time="222.00" position="-4.85,-0.73" type="12" value="2.35" speed="3.81"/>
        <maxDRAC time="222.00" position="-4.85,-0.73" type="12" value="3.57" speed="3.81"/>
        <PET time="228.28" position="-4.85,-0.73" type="17" value="5.73" speed="8.30"/>
    </conflict>
    <conflict begin="214.30" end="231.40" ego="av51" foe="av55">
        <minTTC time="214.40" position="5.25,-1.90" type="10" value="6.95" speed="3.88"/>
        <maxDRAC time="222.00" position="5.25,-1.90" type="10" value="0.46" speed="0.93"/>
        <PET time="226.49" position="4.28,-0.45" type="17" value="1.09" speed="6.35"/>
    </conflict>
    <conflict begin="222.20" end="237.30" ego="bg_r_W_in_N_out.6" foe="bg_r_N_in_S_out.6">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="222.40" position="-6.24,-1.11" type="11" value="3.83" speed="15.68"/>
        <PET time="230.85" position="-5.25,0.18" type="17" value="1.66" speed="11.74"/>
    </conflict>
    <conflict begin="214.30" end="232.70" ego="av55" foe="av51">
        <minTTC time="214.40" position="5.25,-1.90" type="11" value="6.95" speed="8.29"/>
        <maxDRAC time="222.00" position="5.25,-1.90" type="11" value="0.46" speed="5.14"/>
        <PET time="226.49" position="4.28,-0.45" type="17" value="1.09" speed="8.30"/>
    </conflict>
    <conflict begin="222.20" end="235.40" ego="bg_r_N_in_S_out.6" foe="bg_r_W_in_N_out.6">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="222.40" position="-6.24,-1.11" type="10" value="3.83" speed="13.68"/>
        <PET time="230.85" position="-5.25,0.18" type="17" value="1.66" speed="8.37"/>
    </conflict>
    <conflict begin="260.90" end="301.40" ego="bg_r_W_in_E_out.7" foe="av62">
        <minTTC time="295.80" position="-1.90,-5.25" type="13" value="3.34" speed="2.07"/>
        <maxDRAC time="265.30" position="-1.90,-5.25" type="11" value="0.39" speed="8.38"/>
        <PET time="297.54" position="-1.90,-5.25" type="17" value="1.33" speed="7.97"/>
    </conflict>
    <conflict begin="260.90" end="304.30" ego="av62" foe="bg_r_W_in_E_out.7">
        <minTTC time="295.80" position="-1.90,-5.25" type="12" value="3.34" speed="5.79"/>
        <maxDRAC time="265.30" position="-1.90,-5.25" type="10" value="0.39" speed="0.52"/>
        <PET time="297.54" position="-1.90,-5.25" type="17" value="1.33" speed="8.05"/>
    </conflict>
    <conflict begin="261.60" end="331.40" ego="bg_r_S_in_W_out.7" foe="bg_r_E_in_S_out.7">
        <minTTC time="310.30" position="0.73,-4.82" type="11" value="141.18" speed="0.10"/>
        <maxDRAC time="261.80" position="0.73,-4.82" type="11" value="0.34" speed="5.09"/>
        <PET time="327.48" position="0.73,-4.82" type="17" value="1.41" speed="6.79"/>
    </conflict>
    <conflict begin="261.60" end="334.70" ego="bg_r_E_in_S_out.7" foe="bg_r_S_in_W_out.7">
        <minTTC time="310.30" position="0.73,-4.82" type="10" value="141.18" speed="1.69"/>
        <maxDRAC time="261.80" position="0.73,-4.82" type="10" value="0.34" speed="2.85"/>
        <PET time="327.48" position="0.73,-4.82" type="17" value="1.41" speed="13.11"/>
    </conflict>
    <conflict begin="295.20" end="337.70" ego="bg_r_S_in_W_out.7" foe="bg_r_N_in_S_out.8">
        <minTTC time="315.60" position="-5.25,1.87" type="10" value="19.03" speed="1.34"/>
        <maxDRAC time="317.30" position="-4.31,0.46" type="11" value="0.30" speed="3.15"/>
        <PET time="330.95" position="-5.25,1.87" type="17" value="1.33" speed="12.90"/>
    </conflict>
    <conflict begin="300.40" end="337.70" ego="bg_r_E_in_W_out.8" foe="bg_r_N_in_S_out.8">
        <minTTC time="321.10" position="-5.25,6.15" type="10" value="4.20" speed="4.42"/>
        <maxDRAC time="321.20" position="-4.35,5.25" type="11" value="0.46" speed="4.16"/>
        <PET time="330.08" position="-5.25,6.15" type="17" value="1.45" speed="13.06"/>
    </conflict>
    <conflict begin="295.20" end="334.70" ego="bg_r_N_in_S_out.8" foe="bg_r_S_in_W_out.7">
        <minTTC time="315.60" position="-5.25,1.87" type="11" value="19.03" speed="1.58"/>
        <maxDRAC time="317.30" position="-4.31,0.46" type="10" value="0.30" speed="2.46"/>
        <PET time="330.95" position="-5.25,1.87" type="17" value="1.33" speed="7.86"/>
    </conflict>
    <conflict begin="300.40" end="333.70" ego="bg_r_N_in_S_out.8" foe="bg_r_E_in_W_out.8">
        <minTTC time="321.10" position="-5.25,6.15" type="11" value="4.20" speed="2.84"/>
        <maxDRAC time="321.20" position="-4.35,5.25" type="10" value="0.46" speed="2.85"/>
        <PET time="330.08" position="-5.25,6.15" type="17" value="1.45" speed="6.59"/>
    </conflict>
    <conflict begin="330.40" end="349.80" ego="bg_r_W_in_E_out.9" foe="bg_r_N_in_S_out.9">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="331.10" position="-6.15,-5.25" type="11" value="3.65" speed="14.87"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="330.40" end="349.80" ego="bg_r_N_in_S_out.9" foe="bg_r_W_in_E_out.9">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="331.10" position="-6.15,-5.25" type="10" value="3.65" speed="13.25"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="294.60" end="372.60" ego="av83" foe="av82">
        <minTTC time="360.90" position="-0.73,4.85" type="10" value="0.72" speed="3.52"/>
        <maxDRAC time="360.30" position="-0.83,2.17" type="11" value="0.84" speed="1.89"/>
        <PET time="363.65" position="-0.73,4.85" type="17" value="0.77" speed="6.54"/>
    </conflict>
    <conflict begin="294.60" end="368.70" ego="av82" foe="av83">
        <minTTC time="360.90" position="-0.73,4.85" type="11" value="0.72" speed="1.13"/>
        <maxDRAC time="360.30" position="-0.83,2.17" type="10" value="0.84" speed="1.39"/>
        <PET time="363.65" position="-0.73,4.85" type="17" value="0.77" speed="3.80"/>
    </conflict>
    <conflict begin="366.90" end="382.80" ego="bg_r_E_in_S_out.10" foe="bg_r_N_in_E_out.8">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="371.70" position="4.82,0.73" type="11" value="0.03" speed="2.84"/>
        <PET time="378.90" position="4.82,0.73" type="17" value="1.48" speed="7.04"/>
    </conflict>
    <conflict begin="366.90" end="383.20" ego="bg_r_E_in_S_out.10" foe="bg_r_W_in_E_out.10">
        <minTTC time="367.10" position="-0.46,-4.31" type="11" value="4.95" speed="12.25"/>
        <maxDRAC time="368.90" position="-1.87,-5.25" type="10" value="3.03" speed="12.23"/>
        <PET time="380.15" position="-0.46,-4.31" type="17" value="2.66" speed="8.44"/>
    </conflict>
    <conflict begin="367.60" end="388.00" ego="bg_r_E_in_W_out.10" foe="bg_r_W_in_N_out.9">
        <minTTC time="372.30" position="0.46,4.31" type="10" value="5.40" speed="5.17"/>
        <maxDRAC time="371.80" position="1.87,5.25" type="11" value="0.60" speed="5.13"/>
        <PET time="384.86" position="1.87,5.25" type="17" value="1.29" speed="7.64"/>
    </conflict>
    <conflict begin="366.90" end="386.10" ego="bg_r_N_in_E_out.8" foe="bg_r_E_in_S_out.10">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="371.70" position="4.82,0.73" type="10" value="0.03" speed="0.09"/>
        <PET time="378.90" position="4.82,0.73" type="17" value="1.48" speed="12.62"/>
    </conflict>
    <conflict begin="367.00" end="383.20" ego="bg_r_N_in_S_out.10" foe="bg_r_W_in_E_out.10">
        <minTTC time="368.90" position="-5.25,-4.35" type="11" value="3.38" speed="12.19"/>
        <maxDRAC time="369.00" position="-6.15,-5.25" type="10" value="3.51" speed="12.18"/>
        <PET time="379.37" position="-5.25,-4.35" type="17" value="2.45" speed="9.04"/>
    </conflict>
    <conflict begin="367.00" end="388.00" ego="bg_r_N_in_S_out.10" foe="bg_r_W_in_N_out.9">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="371.00" position="-5.25,0.18" type="11" value="0.68" speed="6.37"/>
        <PET time="381.14" position="-6.24,-1.11" type="17" value="1.48" speed="12.18"/>
    </conflict>
    <conflict begin="366.90" end="386.10" ego="bg_r_W_in_E_out.10" foe="bg_r_E_in_S_out.10">
        <minTTC time="367.10" position="-0.46,-4.31" type="10" value="4.95" speed="13.04"/>
        <maxDRAC time="368.90" position="-1.87,-5.25" type="11" value="3.03" speed="12.75"/>
        <PET time="380.15" position="-0.46,-4.31" type="17" value="2.66" speed="13.01"/>
    </conflict>
    <conflict begin="367.00" end="383.20" ego="bg_r_W_in_E_out.10" foe="bg_r_N_in_S_out.10">
        <minTTC time="368.90" position="-5.25,-4.35" type="10" value="3.38" speed="12.75"/>
        <maxDRAC time="369.00" position="-6.15,-5.25" type="11" value="3.51" speed="12.30"/>
        <PET time="379.37" position="-5.25,-4.35" type="17" value="2.45" speed="13.09"/>
    </conflict>
    <conflict begin="367.00" end="385.20" ego="bg_r_W_in_N_out.9" foe="bg_r_N_in_S_out.10">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="371.00" position="-5.25,0.18" type="10" value="0.68" speed="1.13"/>
        <PET time="381.14" position="-6.24,-1.11" type="17" value="1.48" speed="6.52"/>
    </conflict>
    <conflict begin="367.60" end="388.00" ego="bg_r_W_in_N_out.9" foe="bg_r_E_in_W_out.10">
        <minTTC time="372.30" position="0.46,4.31" type="11" value="5.40" speed="3.21"/>
        <maxDRAC time="371.80" position="1.87,5.25" type="10" value="0.60" speed="2.36"/>
        <PET time="384.86" position="1.87,5.25" type="17" value="1.29" speed="13.08"/>
    </conflict>
</SSMLog>
