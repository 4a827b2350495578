<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-24T02:15:47.285199+00:00 by Eclipse SUMO libsumo 1.28.0
<libsumoConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/libsumoConfiguration.xsd">

    <input>
        <net-file value="/work/main/networks/intersection.net.xml"/>
        <route-files value="/work/main/routes/intersection.rou.xml,/tmp/mach3-sumo-z7dn44_p/intersection.background.rou.xml"/>
    </input>

    <output>
        <queue-output value="/work/main/evaluation/compare/intersection/yield/sumo/seed2.queue.xml"/>
        <queue-output.aggregation value="60"/>
        <queue-output.percentile value="95"/>
        <tripinfo-output value="/work/main/evaluation/compare/intersection/yield/sumo/seed2.tripinfo.xml"/>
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
        <device.ssm.file value="/work/main/evaluation/compare/intersection/yield/sumo/seed2.ssm.xml"/>
    </ssm_device>

    <random_number>
        <seed value="2"/>
    </random_number>

</libsumoConfiguration>
-->

<SSMLog>
    <conflict begin="19.40" end="28.00" ego="sumo6" foe="av3">
        <minTTC time="26.20" position="-5.25,-0.85" type="12" value="1.06" speed="4.97"/>
        <maxDRAC time="21.10" position="-6.18,-5.25" type="11" value="2.67" speed="12.34"/>
        <PET time="27.16" position="-5.25,-0.85" type="17" value="0.06" speed="8.70"/>
    </conflict>
    <conflict begin="19.40" end="28.00" ego="av3" foe="sumo6">
        <minTTC time="26.20" position="-5.25,-0.85" type="13" value="1.06" speed="6.78"/>
        <maxDRAC time="21.10" position="-6.18,-5.25" type="10" value="2.67" speed="8.30"/>
        <PET time="27.16" position="-5.25,-0.85" type="17" value="0.06" speed="8.30"/>
    </conflict>
    <conflict begin="23.10" end="37.90" ego="sumo6" foe="sumo12">
        <minTTC time="25.70" position="4.35,-1.75" type="11" value="2.76" speed="4.11"/>
        <maxDRAC time="25.80" position="5.25,-2.65" type="10" value="3.01" speed="4.26"/>
        <PET time="31.22" position="5.25,-2.65" type="17" value="2.85" speed="12.76"/>
    </conflict>
    <conflict begin="21.40" end="35.90" ego="sumo4" foe="av5">
        <minTTC time="26.70" position="-0.85,5.25" type="10" value="4.94" speed="2.07"/>
        <maxDRAC time="22.80" position="-1.75,6.18" type="11" value="2.19" speed="9.63"/>
        <PET time="29.60" position="-0.85,5.25" type="17" value="0.53" speed="9.44"/>
    </conflict>
    <conflict begin="28.90" end="42.20" ego="sumo17" foe="av11">
        <minTTC time="30.90" position="-0.10,3.65" type="10" value="3.08" speed="14.02"/>
        <maxDRAC time="31.00" position="3.62,1.75" type="11" value="3.32" speed="13.57"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="28.90" end="39.70" ego="sumo17" foe="sumo12">
        <minTTC time="30.90" position="6.15,1.75" type="11" value="1.88" speed="14.02"/>
        <maxDRAC time="31.50" position="6.15,1.75" type="11" value="3.43" speed="11.38"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="23.10" end="33.40" ego="sumo12" foe="sumo6">
        <minTTC time="25.70" position="4.35,-1.75" type="10" value="2.76" speed="12.31"/>
        <maxDRAC time="25.80" position="5.25,-2.65" type="11" value="3.01" speed="11.96"/>
        <PET time="31.22" position="5.25,-2.65" type="17" value="2.85" speed="3.93"/>
    </conflict>
    <conflict begin="24.20" end="38.60" ego="sumo12" foe="av8">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="25.80" position="5.25,4.32" type="11" value="2.30" speed="11.96"/>
        <PET time="33.43" position="5.25,4.32" type="17" value="1.34" speed="6.58"/>
    </conflict>
    <conflict begin="28.80" end="44.90" ego="sumo12" foe="sumo17">
        <minTTC time="30.90" position="6.15,1.75" type="10" value="1.88" speed="4.99"/>
        <maxDRAC time="31.50" position="6.15,1.75" type="10" value="3.43" speed="4.67"/>
        <PET time="41.78" position="6.15,1.75" type="17" value="7.67" speed="12.42"/>
    </conflict>
    <conflict begin="21.40" end="35.40" ego="av5" foe="sumo4">
        <minTTC time="26.70" position="-0.85,5.25" type="11" value="4.94" speed="4.14"/>
        <maxDRAC time="22.80" position="-1.75,6.18" type="10" value="2.19" speed="8.30"/>
        <PET time="29.60" position="-0.85,5.25" type="17" value="0.53" speed="8.30"/>
    </conflict>
    <conflict begin="24.20" end="38.60" ego="av8" foe="sumo12">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="25.80" position="5.25,4.32" type="10" value="2.30" speed="8.30"/>
        <PET time="33.43" position="5.25,4.32" type="17" value="1.34" speed="8.30"/>
    </conflict>
    <conflict begin="28.90" end="48.80" ego="av11" foe="sumo17">
        <minTTC time="30.90" position="-0.10,3.65" type="11" value="3.08" speed="5.27"/>
        <maxDRAC time="31.00" position="3.62,1.75" type="10" value="3.32" speed="5.29"/>
        <PET time="42.33" position="3.62,1.75" type="17" value="6.03" speed="8.30"/>
    </conflict>
    <conflict begin="38.20" end="49.40" ego="av21" foe="sumo17">
        <minTTC time="42.40" position="-5.25,2.65" type="11" value="2.80" speed="8.30"/>
        <maxDRAC time="41.90" position="-5.25,2.65" type="11" value="0.74" speed="8.30"/>
        <PET time="45.20" position="-5.25,2.65" type="17" value="0.83" speed="8.30"/>
    </conflict>
    <conflict begin="43.10" end="54.20" ego="sumo25" foe="av15">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="46.00" position="-1.75,6.18" type="11" value="3.01" speed="11.61"/>
        <PET time="50.63" position="-1.75,6.17" type="17" value="1.91" speed="2.83"/>
    </conflict>
    <conflict begin="33.80" end="44.00" ego="sumo17" foe="av18">
        <minTTC time="40.50" position="5.25,0.85" type="10" value="2.11" speed="1.50"/>
        <maxDRAC time="40.60" position="5.25,0.85" type="10" value="1.28" speed="1.69"/>
        <PET time="43.20" position="5.25,0.85" type="17" value="0.14" speed="8.60"/>
    </conflict>
    <conflict begin="38.20" end="51.90" ego="sumo17" foe="av21">
        <minTTC time="42.40" position="-5.25,2.65" type="10" value="2.80" speed="5.10"/>
        <maxDRAC time="41.90" position="-5.25,2.65" type="10" value="0.74" speed="4.19"/>
        <PET time="45.20" position="-5.25,2.65" type="17" value="0.83" speed="12.47"/>
    </conflict>
    <conflict begin="33.80" end="44.00" ego="av18" foe="sumo17">
        <minTTC time="40.50" position="5.25,0.85" type="11" value="2.11" speed="6.59"/>
        <maxDRAC time="40.60" position="5.25,0.85" type="11" value="1.28" speed="6.09"/>
        <PET time="43.20" position="5.25,0.85" type="17" value="0.14" speed="8.06"/>
    </conflict>
    <conflict begin="43.80" end="58.20" ego="av24" foe="av20">
        <minTTC time="44.20" position="5.25,-0.21" type="10" value="5.55" speed="8.30"/>
        <maxDRAC time="44.20" position="5.25,-0.21" type="10" value="0.32" speed="8.30"/>
        <PET time="52.26" position="5.25,-0.21" type="17" value="1.06" speed="6.31"/>
    </conflict>
    <conflict begin="43.10" end="60.60" ego="av15" foe="sumo25">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="46.00" position="-1.75,6.18" type="10" value="3.01" speed="2.94"/>
        <PET time="50.63" position="-1.75,6.17" type="17" value="1.91" speed="8.30"/>
    </conflict>
    <conflict begin="45.30" end="58.20" ego="sumo29" foe="av24">
        <minTTC time="48.00" position="3.65,0.10" type="10" value="2.71" speed="12.12"/>
        <maxDRAC time="48.10" position="1.75,-3.62" type="11" value="3.07" speed="11.80"/>
        <PET time="54.00" position="1.75,-3.62" type="17" value="2.24" speed="6.96"/>
    </conflict>
    <conflict begin="45.30" end="58.20" ego="av24" foe="sumo29">
        <minTTC time="48.00" position="3.65,0.10" type="11" value="2.71" speed="8.30"/>
        <maxDRAC time="48.10" position="1.75,-3.62" type="10" value="3.07" speed="8.29"/>
        <PET time="54.00" position="1.75,-3.62" type="17" value="2.24" speed="8.26"/>
    </conflict>
    <conflict begin="43.80" end="58.20" ego="av20" foe="av24">
        <minTTC time="44.20" position="5.25,-0.21" type="11" value="5.55" speed="5.48"/>
        <maxDRAC time="44.20" position="5.25,-0.21" type="11" value="0.32" speed="5.48"/>
        <PET time="52.26" position="5.25,-0.21" type="17" value="1.06" speed="8.28"/>
    </conflict>
    <conflict begin="53.80" end="67.50" ego="av31" foe="sumo33">
        <minTTC time="59.00" position="-0.18,-5.25" type="11" value="2.18" speed="8.02"/>
        <maxDRAC time="59.10" position="1.12,-6.27" type="10" value="2.33" speed="7.95"/>
        <PET time="63.31" position="1.12,-6.27" type="17" value="1.42" speed="8.30"/>
    </conflict>
    <conflict begin="53.80" end="67.50" ego="sumo33" foe="av31">
        <minTTC time="59.00" position="-0.18,-5.25" type="10" value="2.18" speed="7.00"/>
        <maxDRAC time="59.10" position="1.12,-6.27" type="11" value="2.33" speed="6.70"/>
        <PET time="63.31" position="1.12,-6.27" type="17" value="1.42" speed="6.72"/>
    </conflict>
    <conflict begin="66.60" end="79.30" ego="av39" foe="sumo40">
        <minTTC time="71.70" position="-0.81,2.19" type="11" value="2.25" speed="8.30"/>
        <maxDRAC time="67.90" position="-0.73,4.85" type="10" value="1.86" speed="8.30"/>
        <PET time="73.97" position="-0.81,2.19" type="17" value="0.64" speed="8.30"/>
    </conflict>
    <conflict begin="66.60" end="80.10" ego="sumo40" foe="av39">
        <minTTC time="71.70" position="-0.81,2.19" type="10" value="2.25" speed="3.84"/>
        <maxDRAC time="67.90" position="-0.73,4.85" type="11" value="1.86" speed="8.37"/>
        <PET time="73.97" position="-0.81,2.19" type="17" value="0.64" speed="10.17"/>
    </conflict>
    <conflict begin="83.30" end="100.90" ego="sumo53" foe="av49">
        <minTTC time="90.90" position="4.82,0.73" type="10" value="3.43" speed="3.52"/>
        <maxDRAC time="86.00" position="2.17,0.83" type="11" value="2.68" speed="11.99"/>
        <PET time="93.71" position="4.82,0.73" type="17" value="0.42" speed="11.01"/>
    </conflict>
    <conflict begin="88.60" end="102.80" ego="av54" foe="sumo57">
        <minTTC time="94.50" position="5.25,4.32" type="10" value="4.60" speed="6.41"/>
        <maxDRAC time="88.60" position="5.25,4.32" type="10" value="1.53" speed="8.30"/>
        <PET time="97.82" position="6.15,5.25" type="17" value="0.09" speed="6.60"/>
    </conflict>
    <conflict begin="92.70" end="105.50" ego="sumo58" foe="av54">
        <minTTC time="94.20" position="-4.35,5.25" type="10" value="2.30" speed="12.85"/>
        <maxDRAC time="94.20" position="-4.35,5.25" type="10" value="1.59" speed="12.85"/>
        <PET time="101.91" position="-5.25,6.17" type="17" value="1.47" speed="6.53"/>
    </conflict>
    <conflict begin="93.10" end="106.70" ego="sumo59" foe="av56">
        <minTTC time="95.40" position="5.25,-0.18" type="10" value="3.84" speed="12.87"/>
        <maxDRAC time="95.50" position="6.27,1.12" type="11" value="2.93" speed="12.49"/>
        <PET time="102.48" position="6.27,1.12" type="17" value="1.48" speed="6.79"/>
    </conflict>
    <conflict begin="88.60" end="105.50" ego="sumo57" foe="av54">
        <minTTC time="94.50" position="5.25,4.32" type="11" value="4.60" speed="2.85"/>
        <maxDRAC time="88.60" position="5.25,4.32" type="11" value="1.53" speed="9.59"/>
        <PET time="97.82" position="6.15,5.25" type="17" value="0.09" speed="11.63"/>
    </conflict>
    <conflict begin="92.70" end="109.60" ego="av54" foe="sumo58">
        <minTTC time="94.20" position="-4.35,5.25" type="11" value="2.30" speed="8.10"/>
        <maxDRAC time="94.20" position="-4.35,5.25" type="11" value="1.59" speed="8.10"/>
        <PET time="101.91" position="-5.25,6.17" type="17" value="1.47" speed="8.30"/>
    </conflict>
    <conflict begin="83.30" end="98.60" ego="av49" foe="sumo53">
        <minTTC time="90.90" position="4.82,0.73" type="11" value="3.43" speed="1.55"/>
        <maxDRAC time="86.00" position="2.17,0.83" type="10" value="2.68" speed="8.30"/>
        <PET time="93.71" position="4.82,0.73" type="17" value="0.42" speed="7.69"/>
    </conflict>
    <conflict begin="93.10" end="109.90" ego="sumo59" foe="av55">
        <minTTC time="102.40" position="2.19,0.81" type="10" value="1.97" speed="4.14"/>
        <maxDRAC time="95.70" position="4.85,0.73" type="11" value="3.23" speed="11.59"/>
        <PET time="104.10" position="2.19,0.81" type="17" value="0.20" speed="9.52"/>
    </conflict>
    <conflict begin="93.10" end="109.90" ego="av55" foe="sumo59">
        <minTTC time="102.40" position="2.19,0.81" type="11" value="1.97" speed="4.02"/>
        <maxDRAC time="95.70" position="4.85,0.73" type="10" value="3.23" speed="3.94"/>
        <PET time="104.10" position="2.19,0.81" type="17" value="0.20" speed="7.24"/>
    </conflict>
    <conflict begin="93.10" end="106.70" ego="av56" foe="sumo59">
        <minTTC time="95.40" position="5.25,-0.18" type="11" value="3.84" speed="8.00"/>
        <maxDRAC time="95.50" position="6.27,1.12" type="10" value="2.93" speed="7.89"/>
        <PET time="102.48" position="6.27,1.12" type="17" value="1.48" speed="8.29"/>
    </conflict>
    <conflict begin="112.60" end="126.30" ego="av64" foe="av65">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="117.40" position="6.18,5.25" type="11" value="2.22" speed="8.07"/>
        <PET time="122.32" position="6.17,5.25" type="17" value="1.12" speed="7.51"/>
    </conflict>
    <conflict begin="112.60" end="129.70" ego="av65" foe="av64">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="117.40" position="6.18,5.25" type="10" value="2.22" speed="8.30"/>
        <PET time="122.32" position="6.17,5.25" type="17" value="1.12" speed="8.30"/>
    </conflict>
    <conflict begin="117.80" end="133.30" ego="av64" foe="sumo69">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="120.80" position="-1.75,6.18" type="10" value="2.93" speed="4.94"/>
        <PET time="125.66" position="-1.75,6.18" type="17" value="1.47" speed="8.30"/>
    </conflict>
    <conflict begin="117.80" end="129.70" ego="sumo69" foe="av64">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="120.80" position="-1.75,6.18" type="11" value="2.93" speed="9.48"/>
        <PET time="125.66" position="-1.75,6.18" type="17" value="1.47" speed="6.63"/>
    </conflict>
    <conflict begin="120.20" end="135.40" ego="sumo69" foe="av68">
        <minTTC time="125.30" position="-2.65,-5.25" type="10" value="2.35" speed="3.32"/>
        <maxDRAC time="120.20" position="-1.75,-4.32" type="11" value="2.09" speed="12.16"/>
        <PET time="128.54" position="-2.65,-5.25" type="17" value="0.27" speed="11.63"/>
    </conflict>
    <conflict begin="122.90" end="135.40" ego="sumo76" foe="av68">
        <minTTC time="123.30" position="4.35,-5.25" type="10" value="4.74" speed="14.05"/>
        <maxDRAC time="125.00" position="5.25,-6.18" type="11" value="3.70" speed="13.47"/>
        <PET time="131.82" position="5.25,-6.17" type="17" value="1.56" speed="5.02"/>
    </conflict>
    <conflict begin="120.20" end="133.30" ego="av68" foe="sumo69">
        <minTTC time="125.30" position="-2.65,-5.25" type="11" value="2.35" speed="6.92"/>
        <maxDRAC time="120.20" position="-1.75,-4.32" type="10" value="2.09" speed="8.30"/>
        <PET time="128.54" position="-2.65,-5.25" type="17" value="0.27" speed="8.24"/>
    </conflict>
    <conflict begin="120.20" end="129.90" ego="av68" foe="sumo71">
        <minTTC time="127.80" position="0.85,-5.25" type="11" value="1.54" speed="5.04"/>
        <maxDRAC time="123.30" position="1.75,-6.18" type="10" value="2.95" speed="8.30"/>
        <PET time="129.05" position="0.85,-5.25" type="17" value="0.06" speed="8.26"/>
    </conflict>
    <conflict begin="123.80" end="135.30" ego="av72" foe="sumo71">
        <minTTC time="127.50" position="0.25,3.03" type="11" value="3.30" speed="8.30"/>
        <maxDRAC time="123.80" position="1.75,-1.12" type="10" value="1.67" speed="8.30"/>
        <PET time="130.81" position="0.25,3.03" type="17" value="1.15" speed="7.50"/>
    </conflict>
    <conflict begin="120.20" end="129.90" ego="sumo71" foe="av68">
        <minTTC time="127.80" position="0.85,-5.25" type="10" value="1.54" speed="4.47"/>
        <maxDRAC time="123.30" position="1.75,-6.18" type="11" value="2.95" speed="11.06"/>
        <PET time="129.05" position="0.85,-5.25" type="17" value="0.06" speed="8.64"/>
    </conflict>
    <conflict begin="123.80" end="137.30" ego="sumo71" foe="av72">
        <minTTC time="127.50" position="0.25,3.03" type="10" value="3.30" speed="3.82"/>
        <maxDRAC time="123.80" position="1.75,-1.12" type="11" value="1.67" speed="8.83"/>
        <PET time="130.81" position="0.25,3.03" type="17" value="1.15" speed="11.67"/>
    </conflict>
    <conflict begin="125.40" end="141.00" ego="sumo76" foe="av73">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="125.40" position="5.25,-0.21" type="11" value="2.23" speed="11.67"/>
        <PET time="136.44" position="6.24,1.11" type="17" value="1.02" speed="11.01"/>
    </conflict>
    <conflict begin="122.90" end="141.00" ego="av68" foe="sumo76">
        <minTTC time="123.30" position="4.35,-5.25" type="11" value="4.74" speed="8.30"/>
        <maxDRAC time="125.00" position="5.25,-6.18" type="10" value="3.70" speed="7.70"/>
        <PET time="131.82" position="5.25,-6.17" type="17" value="1.56" speed="8.30"/>
    </conflict>
    <conflict begin="129.80" end="142.30" ego="av78" foe="av75">
        <minTTC time="134.10" position="-5.25,1.90" type="11" value="2.80" speed="8.28"/>
        <maxDRAC time="135.70" position="-4.28,0.45" type="10" value="3.78" speed="6.39"/>
        <PET time="139.55" position="-5.25,1.90" type="17" value="2.41" speed="8.00"/>
    </conflict>
    <conflict begin="126.20" end="143.80" ego="av75" foe="av73">
        <minTTC time="135.80" position="0.83,-2.17" type="12" value="1.65" speed="7.30"/>
        <maxDRAC time="134.90" position="0.73,-4.85" type="11" value="2.61" speed="7.57"/>
        <PET time="137.46" position="0.83,-2.17" type="17" value="1.24" speed="8.30"/>
    </conflict>
    <conflict begin="127.50" end="143.80" ego="sumo77" foe="av73">
        <minTTC time="136.70" position="5.25,-0.21" type="13" value="2.24" speed="3.24"/>
        <maxDRAC time="128.30" position="5.25,-0.21" type="11" value="0.97" speed="13.28"/>
        <PET time="138.80" position="5.25,-0.21" type="17" value="1.37" speed="7.09"/>
    </conflict>
    <conflict begin="128.40" end="145.60" ego="sumo77" foe="av74">
        <minTTC time="136.80" position="5.25,-0.21" type="11" value="2.19" speed="3.17"/>
        <maxDRAC time="128.40" position="5.25,-0.21" type="11" value="1.74" speed="12.95"/>
        <PET time="140.31" position="6.24,1.11" type="17" value="0.36" speed="10.26"/>
    </conflict>
    <conflict begin="129.80" end="146.20" ego="av75" foe="av78">
        <minTTC time="134.10" position="-5.25,1.90" type="10" value="2.80" speed="7.26"/>
        <maxDRAC time="135.70" position="-4.28,0.45" type="11" value="3.78" speed="7.57"/>
        <PET time="139.55" position="-5.25,1.90" type="17" value="2.41" speed="8.30"/>
    </conflict>
    <conflict begin="145.80" end="154.90" ego="av82" foe="sumo84">
        <minTTC time="152.70" position="-0.85,5.25" type="13" value="1.32" speed="5.43"/>
        <maxDRAC time="147.90" position="-1.75,6.18" type="10" value="2.78" speed="8.30"/>
        <PET time="153.84" position="-0.85,5.25" type="17" value="0.08" speed="6.97"/>
    </conflict>
    <conflict begin="125.40" end="141.00" ego="av73" foe="sumo76">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="125.40" position="5.25,-0.21" type="10" value="2.23" speed="8.30"/>
        <PET time="136.44" position="6.24,1.11" type="17" value="1.02" speed="6.46"/>
    </conflict>
    <conflict begin="126.20" end="142.30" ego="av73" foe="av75">
        <minTTC time="135.80" position="0.83,-2.17" type="13" value="1.65" speed="6.81"/>
        <maxDRAC time="134.90" position="0.73,-4.85" type="10" value="2.61" speed="4.42"/>
        <PET time="137.46" position="0.83,-2.17" type="17" value="1.24" speed="7.26"/>
    </conflict>
    <conflict begin="127.50" end="143.80" ego="av73" foe="sumo77">
        <minTTC time="136.70" position="5.25,-0.21" type="12" value="2.24" speed="6.56"/>
        <maxDRAC time="128.30" position="5.25,-0.21" type="10" value="0.97" speed="8.30"/>
        <PET time="138.80" position="5.25,-0.21" type="17" value="1.37" speed="8.28"/>
    </conflict>
    <conflict begin="128.40" end="145.60" ego="av74" foe="sumo77">
        <minTTC time="136.80" position="5.25,-0.21" type="10" value="2.19" speed="6.07"/>
        <maxDRAC time="128.40" position="5.25,-0.21" type="10" value="1.74" speed="8.30"/>
        <PET time="140.31" position="6.24,1.11" type="17" value="0.36" speed="6.80"/>
    </conflict>
    <conflict begin="145.80" end="154.90" ego="sumo84" foe="av82">
        <minTTC time="152.70" position="-0.85,5.25" type="12" value="1.32" speed="4.61"/>
        <maxDRAC time="147.90" position="-1.75,6.18" type="11" value="2.78" speed="11.69"/>
        <PET time="153.84" position="-0.85,5.25" type="17" value="0.08" speed="8.62"/>
    </conflict>
    <conflict begin="154.60" end="166.90" ego="av86" foe="av85">
        <minTTC time="158.80" position="5.25,-1.90" type="11" value="2.89" speed="8.30"/>
        <maxDRAC time="160.50" position="4.28,-0.45" type="10" value="3.85" speed="6.39"/>
        <PET time="164.71" position="5.25,-1.90" type="17" value="2.90" speed="7.87"/>
    </conflict>
    <conflict begin="161.20" end="171.40" ego="sumo91" foe="av86">
        <minTTC time="163.50" position="5.25,4.35" type="10" value="2.96" speed="13.11"/>
        <maxDRAC time="163.80" position="6.18,5.25" type="11" value="3.33" speed="11.78"/>
        <PET time="168.53" position="6.18,1.75" type="17" value="2.18" speed="6.96"/>
    </conflict>
    <conflict begin="154.60" end="171.40" ego="av85" foe="av86">
        <minTTC time="158.80" position="5.25,-1.90" type="10" value="2.89" speed="8.30"/>
        <maxDRAC time="160.50" position="4.28,-0.45" type="11" value="3.85" speed="7.47"/>
        <PET time="164.71" position="5.25,-1.90" type="17" value="2.90" speed="8.30"/>
    </conflict>
    <conflict begin="161.20" end="176.00" ego="av86" foe="sumo91">
        <minTTC time="163.50" position="5.25,4.35" type="11" value="2.96" speed="4.02"/>
        <maxDRAC time="163.80" position="6.18,5.25" type="10" value="3.33" speed="3.93"/>
        <PET time="168.53" position="6.18,1.75" type="17" value="2.18" speed="8.30"/>
    </conflict>
    <conflict begin="164.60" end="176.00" ego="av89" foe="sumo91">
        <minTTC time="168.20" position="-3.03,0.25" type="11" value="3.40" speed="8.30"/>
        <maxDRAC time="164.60" position="1.90,5.25" type="10" value="1.49" speed="8.30"/>
        <PET time="171.61" position="-3.03,0.25" type="17" value="1.22" speed="7.50"/>
    </conflict>
    <conflict begin="164.60" end="178.10" ego="sumo91" foe="av89">
        <minTTC time="168.20" position="-3.03,0.25" type="10" value="3.40" speed="3.69"/>
        <maxDRAC time="164.60" position="1.90,5.25" type="11" value="1.49" speed="8.20"/>
        <PET time="171.61" position="-3.03,0.25" type="17" value="1.22" speed="11.85"/>
    </conflict>
    <conflict begin="171.50" end="185.90" ego="sumo101" foe="sumo99">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="173.20" position="2.65,1.75" type="11" value="3.22" speed="13.69"/>
        <PET time="182.14" position="1.75,0.85" type="17" value="2.08" speed="13.87"/>
    </conflict>
    <conflict begin="174.10" end="191.50" ego="sumo105" foe="av96">
        <minTTC time="174.80" position="-4.33,5.25" type="11" value="4.23" speed="13.15"/>
        <maxDRAC time="176.50" position="-4.33,5.25" type="11" value="2.35" speed="12.82"/>
        <PET time="186.47" position="-4.32,5.25" type="17" value="1.48" speed="8.93"/>
    </conflict>
    <conflict begin="171.50" end="190.20" ego="sumo99" foe="av93">
        <minTTC time="180.10" position="0.25,3.03" type="10" value="4.04" speed="2.68"/>
        <maxDRAC time="174.90" position="1.75,-1.12" type="11" value="1.65" speed="8.71"/>
        <PET time="183.23" position="0.25,3.03" type="17" value="0.43" speed="11.13"/>
    </conflict>
    <conflict begin="171.50" end="184.90" ego="sumo99" foe="av94">
        <minTTC time="174.10" position="1.75,-6.18" type="11" value="1.73" speed="12.26"/>
        <maxDRAC time="174.20" position="1.75,-6.18" type="11" value="3.46" speed="11.86"/>
        <PET time="180.85" position="1.75,-6.17" type="17" value="1.47" speed="6.71"/>
    </conflict>
    <conflict begin="171.50" end="185.90" ego="sumo99" foe="sumo101">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="173.20" position="2.65,1.75" type="10" value="3.22" speed="12.67"/>
        <PET time="182.14" position="1.75,0.85" type="17" value="2.08" speed="8.58"/>
    </conflict>
    <conflict begin="177.20" end="191.50" ego="sumo110" foe="av96">
        <minTTC time="179.20" position="-5.25,-0.85" type="10" value="2.80" speed="13.12"/>
        <maxDRAC time="179.90" position="-6.18,-1.75" type="11" value="3.12" speed="11.54"/>
        <PET time="187.47" position="-6.17,-1.75" type="17" value="1.46" speed="6.70"/>
    </conflict>
    <conflict begin="171.50" end="188.50" ego="av94" foe="sumo99">
        <minTTC time="174.10" position="1.75,-6.18" type="10" value="1.73" speed="8.29"/>
        <maxDRAC time="174.20" position="1.75,-6.18" type="10" value="3.46" speed="8.23"/>
        <PET time="180.85" position="1.75,-6.17" type="17" value="1.47" speed="8.30"/>
    </conflict>
    <conflict begin="174.10" end="192.40" ego="av96" foe="sumo105">
        <minTTC time="174.80" position="-4.33,5.25" type="10" value="4.23" speed="8.30"/>
        <maxDRAC time="176.50" position="-4.33,5.25" type="10" value="2.35" speed="8.30"/>
        <PET time="186.47" position="-4.32,5.25" type="17" value="1.48" speed="8.30"/>
    </conflict>
    <conflict begin="177.20" end="195.10" ego="av96" foe="sumo110">
        <minTTC time="179.20" position="-5.25,-0.85" type="11" value="2.80" speed="6.29"/>
        <maxDRAC time="179.90" position="-6.18,-1.75" type="10" value="3.12" speed="4.18"/>
        <PET time="187.47" position="-6.17,-1.75" type="17" value="1.46" speed="8.30"/>
    </conflict>
    <conflict begin="175.80" end="197.60" ego="av102" foe="sumo103">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="180.20" position="-0.18,-5.25" type="11" value="1.18" speed="8.10"/>
        <PET time="192.21" position="-0.18,-5.25" type="17" value="0.78" speed="7.87"/>
    </conflict>
    <conflict begin="175.80" end="198.80" ego="sumo103" foe="av102">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="180.20" position="-0.18,-5.25" type="10" value="1.18" speed="1.97"/>
        <PET time="192.21" position="-0.18,-5.25" type="17" value="0.78" speed="9.96"/>
    </conflict>
    <conflict begin="188.10" end="197.60" ego="sumo119" foe="sumo103">
        <minTTC time="189.70" position="-2.19,-0.81" type="10" value="2.66" speed="15.08"/>
        <maxDRAC time="189.80" position="-4.82,-0.73" type="11" value="3.60" speed="14.68"/>
        <PET time="195.47" position="-4.82,-0.73" type="17" value="3.18" speed="7.06"/>
    </conflict>
    <conflict begin="187.80" end="202.10" ego="sumo103" foe="sumo119">
        <minTTC time="189.70" position="-2.19,-0.81" type="11" value="2.66" speed="3.10"/>
        <maxDRAC time="189.80" position="-4.82,-0.73" type="10" value="3.60" speed="3.31"/>
        <PET time="195.47" position="-4.82,-0.73" type="17" value="3.18" speed="14.04"/>
    </conflict>
    <conflict begin="189.80" end="202.60" ego="av117" foe="sumo119">
        <minTTC time="195.80" position="1.87,5.25" type="11" value="2.22" speed="5.29"/>
        <maxDRAC time="189.80" position="0.45,4.28" type="10" value="2.53" speed="8.30"/>
        <PET time="197.69" position="1.87,5.25" type="17" value="0.18" speed="6.58"/>
    </conflict>
    <conflict begin="171.50" end="188.50" ego="av93" foe="sumo99">
        <minTTC time="180.10" position="0.25,3.03" type="11" value="4.04" speed="1.12"/>
        <maxDRAC time="174.90" position="1.75,-1.12" type="10" value="1.65" speed="4.04"/>
        <PET time="183.23" position="0.25,3.03" type="17" value="0.43" speed="6.18"/>
    </conflict>
    <conflict begin="177.60" end="198.60" ego="av98" foe="sumo100">
        <minTTC time="179.00" position="5.25,-1.87" type="11" value="8.93" speed="5.45"/>
        <maxDRAC time="178.10" position="5.25,-1.87" type="11" value="0.54" speed="7.69"/>
        <PET time="192.43" position="4.28,-0.45" type="17" value="1.23" speed="8.30"/>
    </conflict>
    <conflict begin="177.60" end="195.10" ego="av98" foe="sumo110">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="180.20" position="4.32,-1.75" type="10" value="1.42" speed="4.39"/>
        <PET time="190.35" position="5.25,-2.65" type="17" value="0.29" speed="8.30"/>
    </conflict>
    <conflict begin="177.60" end="197.00" ego="sumo110" foe="av98">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="180.20" position="4.32,-1.75" type="11" value="1.42" speed="10.19"/>
        <PET time="190.35" position="5.25,-2.65" type="17" value="0.29" speed="11.54"/>
    </conflict>
    <conflict begin="191.00" end="204.70" ego="sumo121" foe="av117">
        <minTTC time="193.70" position="-0.85,5.25" type="10" value="3.52" speed="9.83"/>
        <maxDRAC time="194.60" position="-1.75,6.18" type="11" value="3.13" speed="9.62"/>
        <PET time="200.66" position="-1.75,6.18" type="17" value="1.60" speed="1.70"/>
    </conflict>
    <conflict begin="191.00" end="205.30" ego="sumo121" foe="sumo120">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="192.70" position="-0.25,-3.03" type="10" value="3.15" speed="10.49"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="177.60" end="197.00" ego="sumo100" foe="av98">
        <minTTC time="179.00" position="5.25,-1.87" type="10" value="8.93" speed="3.89"/>
        <maxDRAC time="178.10" position="5.25,-1.87" type="10" value="0.54" speed="4.04"/>
        <PET time="192.43" position="4.28,-0.45" type="17" value="1.23" speed="7.16"/>
    </conflict>
    <conflict begin="189.80" end="204.70" ego="sumo119" foe="av117">
        <minTTC time="195.80" position="1.87,5.25" type="10" value="2.22" speed="5.48"/>
        <maxDRAC time="189.80" position="0.45,4.28" type="11" value="2.53" speed="14.68"/>
        <PET time="197.69" position="1.87,5.25" type="17" value="0.18" speed="11.32"/>
    </conflict>
    <conflict begin="190.80" end="209.60" ego="sumo120" foe="av113">
        <minTTC time="196.10" position="1.12,-6.27" type="11" value="6.00" speed="0.79"/>
        <maxDRAC time="193.10" position="1.12,-6.27" type="11" value="3.55" speed="12.06"/>
        <PET time="203.73" position="-0.18,-5.25" type="17" value="4.59" speed="14.90"/>
    </conflict>
    <conflict begin="191.00" end="209.60" ego="sumo120" foe="sumo121">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="192.70" position="-0.25,-3.03" type="11" value="3.15" speed="13.85"/>
        <PET time="201.70" position="-1.75,1.10" type="17" value="2.08" speed="14.86"/>
    </conflict>
    <conflict begin="191.00" end="211.50" ego="av117" foe="sumo121">
        <minTTC time="193.70" position="-0.85,5.25" type="11" value="3.52" speed="8.30"/>
        <maxDRAC time="194.60" position="-1.75,6.18" type="10" value="3.13" speed="7.70"/>
        <PET time="200.66" position="-1.75,6.18" type="17" value="1.60" speed="8.30"/>
    </conflict>
    <conflict begin="191.40" end="214.70" ego="sumo121" foe="av115">
        <minTTC time="206.00" position="-2.65,-5.25" type="10" value="2.04" speed="2.86"/>
        <maxDRAC time="194.40" position="-1.75,-4.32" type="11" value="1.38" speed="10.47"/>
        <PET time="207.78" position="-2.65,-5.25" type="17" value="0.11" speed="8.42"/>
    </conflict>
    <conflict begin="195.70" end="214.70" ego="sumo122" foe="av115">
        <minTTC time="204.30" position="-6.15,-5.25" type="10" value="2.44" speed="5.19"/>
        <maxDRAC time="198.80" position="-5.25,-4.32" type="11" value="2.16" speed="11.20"/>
        <PET time="206.78" position="-6.15,-5.25" type="17" value="0.60" speed="11.49"/>
    </conflict>
    <conflict begin="190.80" end="205.30" ego="av113" foe="sumo120">
        <minTTC time="196.10" position="1.12,-6.27" type="10" value="6.00" speed="3.33"/>
        <maxDRAC time="193.10" position="1.12,-6.27" type="10" value="3.55" speed="3.81"/>
        <PET time="203.73" position="-0.18,-5.25" type="17" value="4.59" speed="7.26"/>
    </conflict>
    <conflict begin="191.40" end="212.70" ego="av115" foe="sumo121">
        <minTTC time="206.00" position="-2.65,-5.25" type="11" value="2.04" speed="2.61"/>
        <maxDRAC time="194.40" position="-1.75,-4.32" type="10" value="1.38" speed="3.43"/>
        <PET time="207.78" position="-2.65,-5.25" type="17" value="0.11" speed="7.57"/>
    </conflict>
    <conflict begin="195.70" end="211.20" ego="av115" foe="sumo122">
        <minTTC time="204.30" position="-6.15,-5.25" type="11" value="2.44" speed="2.65"/>
        <maxDRAC time="198.80" position="-5.25,-4.32" type="10" value="2.16" speed="4.94"/>
        <PET time="206.78" position="-6.15,-5.25" type="17" value="0.60" speed="6.24"/>
    </conflict>
    <conflict begin="211.00" end="227.00" ego="av118" foe="av128">
        <minTTC time="216.90" position="-5.25,-4.33" type="12" value="2.40" speed="0.00"/>
        <maxDRAC time="216.50" position="-5.25,-4.33" type="12" value="1.60" speed="0.00"/>
        <PET time="221.14" position="-5.25,-4.33" type="17" value="1.26" speed="7.99"/>
    </conflict>
    <conflict begin="211.00" end="227.00" ego="av128" foe="av118">
        <minTTC time="216.90" position="-5.25,-4.33" type="13" value="2.40" speed="6.92"/>
        <maxDRAC time="216.50" position="-5.25,-4.33" type="13" value="1.60" speed="7.89"/>
        <PET time="221.14" position="-5.25,-4.33" type="17" value="1.26" speed="7.88"/>
    </conflict>
    <conflict begin="216.80" end="230.40" ego="av131" foe="sumo127">
        <minTTC time="224.30" position="-5.25,6.15" type="13" value="1.35" speed="5.82"/>
        <maxDRAC time="222.60" position="-5.25,6.15" type="11" value="0.96" speed="5.99"/>
        <PET time="225.48" position="-5.25,6.15" type="17" value="0.09" speed="3.15"/>
    </conflict>
    <conflict begin="216.80" end="230.70" ego="av131" foe="sumo133">
        <minTTC time="223.40" position="-5.25,2.65" type="11" value="3.65" speed="4.35"/>
        <maxDRAC time="222.60" position="-5.25,2.65" type="11" value="0.90" speed="5.99"/>
        <PET time="226.11" position="-5.25,2.65" type="17" value="0.45" speed="5.52"/>
    </conflict>
    <conflict begin="216.80" end="234.80" ego="av131" foe="av132">
        <minTTC time="225.70" position="-5.25,-4.32" type="13" value="1.40" speed="6.46"/>
        <maxDRAC time="225.50" position="-5.25,-4.32" type="13" value="2.42" speed="7.08"/>
        <PET time="230.25" position="-5.25,-4.32" type="17" value="2.23" speed="7.82"/>
    </conflict>
    <conflict begin="212.80" end="230.70" ego="sumo133" foe="av114">
        <minTTC time="221.30" position="5.25,0.85" type="10" value="5.52" speed="1.03"/>
        <maxDRAC time="215.00" position="6.18,1.75" type="11" value="2.82" speed="13.27"/>
        <PET time="225.62" position="5.25,0.85" type="17" value="1.49" speed="10.17"/>
    </conflict>
    <conflict begin="216.80" end="235.20" ego="sumo133" foe="av131">
        <minTTC time="223.40" position="-5.25,2.65" type="10" value="3.65" speed="3.70"/>
        <maxDRAC time="222.60" position="-5.25,2.65" type="10" value="0.90" speed="2.09"/>
        <PET time="226.11" position="-5.25,2.65" type="17" value="0.45" speed="13.83"/>
    </conflict>
    <conflict begin="215.80" end="232.60" ego="sumo135" foe="av132">
        <minTTC time="225.30" position="0.85,-5.25" type="12" value="1.16" speed="4.70"/>
        <maxDRAC time="218.50" position="1.75,-6.18" type="11" value="2.82" speed="11.00"/>
        <PET time="228.18" position="0.85,-5.25" type="17" value="1.90" speed="11.58"/>
    </conflict>
    <conflict begin="212.80" end="230.70" ego="av114" foe="sumo133">
        <minTTC time="221.30" position="5.25,0.85" type="11" value="5.52" speed="2.84"/>
        <maxDRAC time="215.00" position="6.18,1.75" type="10" value="2.82" speed="4.45"/>
        <PET time="225.62" position="5.25,0.85" type="17" value="1.49" speed="8.23"/>
    </conflict>
    <conflict begin="216.20" end="236.30" ego="sumo127" foe="av131">
        <minTTC time="224.30" position="-5.25,6.15" type="12" value="1.35" speed="4.70"/>
        <maxDRAC time="222.60" position="-5.25,6.15" type="10" value="0.96" speed="1.36"/>
        <PET time="225.48" position="-5.25,6.15" type="17" value="0.09" speed="8.26"/>
    </conflict>
    <conflict begin="219.90" end="240.00" ego="sumo138" foe="sumo137">
        <minTTC time="221.10" position="1.75,-2.65" type="11" value="4.84" speed="9.56"/>
        <maxDRAC time="219.90" position="5.25,-2.65" type="11" value="0.75" speed="11.76"/>
        <PET time="235.75" position="1.75,-2.65" type="17" value="1.23" speed="7.59"/>
    </conflict>
    <conflict begin="215.80" end="232.60" ego="av132" foe="sumo135">
        <minTTC time="225.30" position="0.85,-5.25" type="13" value="1.16" speed="5.45"/>
        <maxDRAC time="218.50" position="1.75,-6.18" type="10" value="2.82" speed="8.30"/>
        <PET time="228.18" position="0.85,-5.25" type="17" value="1.90" speed="7.20"/>
    </conflict>
    <conflict begin="216.80" end="234.80" ego="av132" foe="av131">
        <minTTC time="225.70" position="-5.25,-4.32" type="12" value="1.40" speed="3.52"/>
        <maxDRAC time="225.50" position="-5.25,-4.32" type="12" value="2.42" speed="4.83"/>
        <PET time="230.25" position="-5.25,-4.32" type="17" value="2.23" speed="8.30"/>
    </conflict>
    <conflict begin="219.90" end="242.60" ego="sumo137" foe="sumo138">
        <minTTC time="221.10" position="1.75,-2.65" type="10" value="4.84" speed="11.58"/>
        <maxDRAC time="219.90" position="5.25,-2.65" type="10" value="0.75" speed="11.58"/>
        <PET time="235.75" position="1.75,-2.65" type="17" value="1.23" speed="11.61"/>
    </conflict>
    <conflict begin="225.80" end="242.60" ego="av140" foe="sumo138">
        <minTTC time="235.20" position="0.25,3.03" type="11" value="2.37" speed="2.09"/>
        <maxDRAC time="226.10" position="1.75,-1.12" type="10" value="0.93" speed="8.30"/>
        <PET time="237.43" position="0.25,3.03" type="17" value="0.46" speed="4.02"/>
    </conflict>
    <conflict begin="225.80" end="246.30" ego="sumo138" foe="av140">
        <minTTC time="235.20" position="0.25,3.03" type="10" value="2.37" speed="4.46"/>
        <maxDRAC time="226.10" position="1.75,-1.12" type="11" value="0.93" speed="5.18"/>
        <PET time="237.43" position="0.25,3.03" type="17" value="0.46" speed="12.72"/>
    </conflict>
    <conflict begin="219.40" end="250.00" ego="sumo139" foe="av126">
        <minTTC time="237.70" position="5.25,0.85" type="10" value="902.34" speed="0.01"/>
        <maxDRAC time="219.70" position="6.17,5.25" type="11" value="0.77" speed="12.16"/>
        <PET time="245.97" position="6.18,1.75" type="17" value="1.46" speed="6.58"/>
    </conflict>
    <conflict begin="228.80" end="250.00" ego="sumo146" foe="av126">
        <minTTC time="231.80" position="5.25,4.35" type="10" value="5.33" speed="9.04"/>
        <maxDRAC time="232.20" position="6.18,5.25" type="11" value="2.83" speed="8.33"/>
        <PET time="246.36" position="6.17,5.25" type="17" value="1.42" speed="6.74"/>
    </conflict>
    <conflict begin="219.40" end="253.60" ego="av126" foe="sumo139">
        <minTTC time="237.70" position="5.25,0.85" type="11" value="902.34" speed="0.01"/>
        <maxDRAC time="219.70" position="6.17,5.25" type="10" value="0.77" speed="1.47"/>
        <PET time="245.97" position="6.18,1.75" type="17" value="1.46" speed="8.30"/>
    </conflict>
    <conflict begin="228.80" end="254.00" ego="av126" foe="sumo146">
        <minTTC time="231.80" position="5.25,4.35" type="11" value="5.33" speed="2.75"/>
        <maxDRAC time="232.20" position="6.18,5.25" type="10" value="2.83" speed="2.65"/>
        <PET time="246.36" position="6.17,5.25" type="17" value="1.42" speed="8.30"/>
    </conflict>
    <conflict begin="230.60" end="251.80" ego="av145" foe="av136">
        <minTTC time="233.60" position="-0.45,-4.28" type="11" value="4.81" speed="8.04"/>
        <maxDRAC time="233.70" position="-1.90,-5.25" type="10" value="3.57" speed="7.89"/>
        <PET time="250.13" position="-0.45,-4.28" type="17" value="4.38" speed="8.25"/>
    </conflict>
    <conflict begin="228.80" end="258.00" ego="sumo146" foe="sumo143">
        <minTTC time="229.10" position="-4.35,5.25" type="11" value="3.61" speed="16.29"/>
        <maxDRAC time="229.20" position="-4.35,5.25" type="11" value="2.21" speed="15.91"/>
        <PET time="250.38" position="-5.25,6.15" type="17" value="1.45" speed="14.78"/>
    </conflict>
    <conflict begin="228.80" end="254.00" ego="sumo143" foe="sumo146">
        <minTTC time="229.10" position="-4.35,5.25" type="10" value="3.61" speed="6.14"/>
        <maxDRAC time="229.20" position="-4.35,5.25" type="10" value="2.21" speed="6.04"/>
        <PET time="250.38" position="-5.25,6.15" type="17" value="1.45" speed="6.72"/>
    </conflict>
    <conflict begin="235.40" end="261.40" ego="av147" foe="sumo141">
        <minTTC time="253.50" position="-5.25,0.18" type="11" value="2.19" speed="4.03"/>
        <maxDRAC time="253.20" position="-5.25,0.18" type="11" value="0.84" speed="4.26"/>
        <PET time="255.57" position="-5.25,0.18" type="17" value="0.34" speed="8.02"/>
    </conflict>
    <conflict begin="230.60" end="256.00" ego="av136" foe="av145">
        <minTTC time="233.60" position="-0.45,-4.28" type="10" value="4.81" speed="4.72"/>
        <maxDRAC time="233.70" position="-1.90,-5.25" type="11" value="3.57" speed="3.90"/>
        <PET time="250.13" position="-0.45,-4.28" type="17" value="4.38" speed="8.30"/>
    </conflict>
    <conflict begin="234.40" end="263.90" ego="sumo149" foe="sumo144">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="235.30" position="2.65,5.25" type="11" value="1.80" speed="12.97"/>
        <PET time="260.14" position="2.65,5.25" type="17" value="1.24" speed="7.37"/>
    </conflict>
    <conflict begin="246.20" end="263.90" ego="sumo153" foe="sumo144">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <PET time="259.79" position="2.65,1.75" type="17" value="1.29" speed="7.72"/>
    </conflict>
    <conflict begin="235.40" end="262.10" ego="sumo141" foe="av147">
        <minTTC time="253.50" position="-5.25,0.18" type="10" value="2.19" speed="3.11"/>
        <maxDRAC time="253.20" position="-5.25,0.18" type="10" value="0.84" speed="2.52"/>
        <PET time="255.57" position="-5.25,0.18" type="17" value="0.34" speed="8.41"/>
    </conflict>
    <conflict begin="234.40" end="267.10" ego="sumo144" foe="sumo149">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="235.30" position="2.65,5.25" type="10" value="1.80" speed="3.20"/>
        <PET time="260.14" position="2.65,5.25" type="17" value="1.24" speed="13.48"/>
    </conflict>
    <conflict begin="246.20" end="266.70" ego="sumo144" foe="sumo153">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <PET time="259.79" position="2.65,1.75" type="17" value="1.29" speed="13.16"/>
    </conflict>
    <conflict begin="256.60" end="267.10" ego="sumo161" foe="sumo149">
        <minTTC time="259.20" position="-4.35,5.25" type="10" value="3.11" speed="12.35"/>
        <maxDRAC time="259.30" position="-5.25,6.15" type="11" value="3.26" speed="11.99"/>
        <PET time="264.05" position="-5.25,6.15" type="17" value="2.01" speed="2.24"/>
    </conflict>
    <conflict begin="256.30" end="271.50" ego="sumo149" foe="sumo161">
        <minTTC time="259.20" position="-4.35,5.25" type="11" value="3.11" speed="3.62"/>
        <maxDRAC time="259.30" position="-5.25,6.15" type="10" value="3.26" speed="3.78"/>
        <PET time="264.05" position="-5.25,6.15" type="17" value="2.01" speed="13.83"/>
    </conflict>
    <conflict begin="250.20" end="273.20" ego="av152" foe="av151">
        <minTTC time="266.50" position="5.25,-6.17" type="11" value="2.83" speed="2.82"/>
        <maxDRAC time="252.20" position="5.25,-6.17" type="11" value="0.46" speed="8.26"/>
        <PET time="268.37" position="5.25,-6.17" type="17" value="0.31" speed="6.70"/>
    </conflict>
    <conflict begin="256.20" end="270.80" ego="sumo154" foe="av156">
        <minTTC time="260.90" position="0.25,3.03" type="10" value="2.31" speed="3.72"/>
        <maxDRAC time="261.00" position="0.25,3.03" type="10" value="1.38" speed="3.98"/>
        <PET time="264.30" position="0.25,3.03" type="17" value="1.23" speed="11.38"/>
    </conflict>
    <conflict begin="250.20" end="276.10" ego="av151" foe="av152">
        <minTTC time="266.50" position="5.25,-6.17" type="10" value="2.83" speed="2.88"/>
        <maxDRAC time="252.20" position="5.25,-6.17" type="10" value="0.46" speed="8.30"/>
        <PET time="268.37" position="5.25,-6.17" type="17" value="0.31" speed="8.30"/>
    </conflict>
    <conflict begin="256.20" end="268.70" ego="av156" foe="sumo154">
        <minTTC time="260.90" position="0.25,3.03" type="11" value="2.31" speed="8.27"/>
        <maxDRAC time="261.00" position="0.25,3.03" type="11" value="1.38" speed="7.98"/>
        <PET time="264.30" position="0.25,3.03" type="17" value="1.23" speed="7.48"/>
    </conflict>
    <conflict begin="258.60" end="278.30" ego="sumo161" foe="av158">
        <minTTC time="267.00" position="-6.15,-5.25" type="10" value="1.52" speed="4.19"/>
        <maxDRAC time="259.30" position="-5.25,-4.32" type="11" value="2.21" speed="11.99"/>
        <PET time="268.56" position="-6.15,-5.25" type="17" value="0.31" speed="12.63"/>
    </conflict>
    <conflict begin="261.80" end="278.60" ego="sumo163" foe="av158">
        <minTTC time="262.30" position="0.85,-5.25" type="10" value="3.75" speed="13.31"/>
        <maxDRAC time="262.70" position="1.75,-6.17" type="11" value="1.35" speed="12.79"/>
        <PET time="274.49" position="1.75,-6.17" type="17" value="1.45" speed="6.88"/>
    </conflict>
    <conflict begin="261.80" end="276.60" ego="sumo163" foe="av159">
        <minTTC time="274.40" position="0.85,-5.25" type="10" value="1.77" speed="3.99"/>
        <maxDRAC time="262.70" position="1.75,-6.17" type="11" value="1.95" speed="12.79"/>
        <PET time="275.80" position="0.85,-5.25" type="17" value="0.09" speed="8.38"/>
    </conflict>
    <conflict begin="261.80" end="284.60" ego="sumo163" foe="av160">
        <minTTC time="274.50" position="0.25,3.03" type="10" value="2.62" speed="4.21"/>
        <maxDRAC time="263.60" position="1.75,-1.12" type="11" value="1.32" speed="9.86"/>
        <PET time="277.57" position="0.25,3.03" type="17" value="1.18" speed="12.69"/>
    </conflict>
    <conflict begin="261.00" end="282.40" ego="sumo157" foe="sumo162">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="262.00" position="5.25,-1.87" type="10" value="1.37" speed="6.62"/>
        <PET time="275.73" position="5.25,-1.87" type="17" value="1.33" speed="13.61"/>
    </conflict>
    <conflict begin="261.00" end="278.60" ego="sumo162" foe="av158">
        <minTTC time="268.60" position="4.35,-5.25" type="10" value="3.23" speed="3.79"/>
        <maxDRAC time="261.20" position="5.25,-6.17" type="11" value="1.61" speed="13.50"/>
        <PET time="274.89" position="5.25,-6.17" type="17" value="1.41" speed="6.97"/>
    </conflict>
    <conflict begin="261.00" end="279.50" ego="sumo162" foe="sumo157">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="262.00" position="5.25,-1.87" type="11" value="1.37" speed="11.29"/>
        <PET time="275.73" position="5.25,-1.87" type="17" value="1.33" speed="7.93"/>
    </conflict>
    <conflict begin="261.60" end="282.10" ego="sumo162" foe="av159">
        <minTTC time="274.50" position="4.35,-5.25" type="10" value="2.42" speed="3.37"/>
        <maxDRAC time="261.60" position="5.25,-6.17" type="11" value="1.60" speed="12.32"/>
        <PET time="276.25" position="4.35,-5.25" type="17" value="0.12" speed="8.72"/>
    </conflict>
    <conflict begin="279.00" end="288.30" ego="sumo170" foe="sumo164">
        <minTTC time="280.70" position="4.31,-0.46" type="10" value="2.44" speed="14.74"/>
        <maxDRAC time="280.80" position="5.25,-1.87" type="11" value="3.20" speed="14.29"/>
        <PET time="286.92" position="1.75,-1.10" type="17" value="4.37" speed="8.29"/>
    </conflict>
    <conflict begin="273.40" end="288.30" ego="av166" foe="sumo164">
        <minTTC time="276.20" position="2.17,0.83" type="10" value="4.67" speed="8.30"/>
        <maxDRAC time="277.50" position="4.82,0.73" type="11" value="1.30" speed="7.68"/>
        <PET time="283.58" position="4.82,0.73" type="17" value="0.66" speed="8.17"/>
    </conflict>
    <conflict begin="258.60" end="273.30" ego="av158" foe="sumo161">
        <minTTC time="267.00" position="-6.15,-5.25" type="11" value="1.52" speed="3.32"/>
        <maxDRAC time="259.30" position="-5.25,-4.32" type="10" value="2.21" speed="8.30"/>
        <PET time="268.56" position="-6.15,-5.25" type="17" value="0.31" speed="4.89"/>
    </conflict>
    <conflict begin="261.00" end="282.40" ego="av158" foe="sumo162">
        <minTTC time="268.60" position="4.35,-5.25" type="11" value="3.23" speed="3.21"/>
        <maxDRAC time="261.20" position="5.25,-6.17" type="10" value="1.61" speed="8.30"/>
        <PET time="274.89" position="5.25,-6.17" type="17" value="1.41" speed="8.30"/>
    </conflict>
    <conflict begin="261.80" end="282.00" ego="av158" foe="sumo163">
        <minTTC time="262.30" position="0.85,-5.25" type="11" value="3.75" speed="8.23"/>
        <maxDRAC time="262.70" position="1.75,-6.17" type="10" value="1.35" speed="8.12"/>
        <PET time="274.49" position="1.75,-6.17" type="17" value="1.45" speed="8.30"/>
    </conflict>
    <conflict begin="261.60" end="282.40" ego="av159" foe="sumo162">
        <minTTC time="274.50" position="4.35,-5.25" type="11" value="2.42" speed="4.48"/>
        <maxDRAC time="261.60" position="5.25,-6.17" type="10" value="1.60" speed="8.30"/>
        <PET time="276.25" position="4.35,-5.25" type="17" value="0.12" speed="7.87"/>
    </conflict>
    <conflict begin="261.80" end="276.60" ego="av159" foe="sumo163">
        <minTTC time="274.40" position="0.85,-5.25" type="11" value="1.77" speed="4.40"/>
        <maxDRAC time="262.70" position="1.75,-6.17" type="10" value="1.95" speed="8.30"/>
        <PET time="275.80" position="0.85,-5.25" type="17" value="0.09" speed="8.27"/>
    </conflict>
    <conflict begin="261.80" end="282.00" ego="av160" foe="sumo163">
        <minTTC time="274.50" position="0.25,3.03" type="11" value="2.62" speed="3.79"/>
        <maxDRAC time="263.60" position="1.75,-1.12" type="10" value="1.32" speed="5.26"/>
        <PET time="277.57" position="0.25,3.03" type="17" value="1.18" speed="6.92"/>
    </conflict>
    <conflict begin="273.40" end="290.40" ego="sumo164" foe="av166">
        <minTTC time="276.20" position="2.17,0.83" type="11" value="4.67" speed="3.81"/>
        <maxDRAC time="277.50" position="4.82,0.73" type="10" value="1.30" speed="2.99"/>
        <PET time="283.58" position="4.82,0.73" type="17" value="0.66" speed="9.99"/>
    </conflict>
    <conflict begin="279.00" end="293.50" ego="sumo164" foe="sumo170">
        <minTTC time="280.70" position="4.31,-0.46" type="11" value="2.44" speed="3.88"/>
        <maxDRAC time="280.80" position="5.25,-1.87" type="10" value="3.20" speed="4.13"/>
        <PET time="286.92" position="1.75,-1.10" type="17" value="4.37" speed="8.80"/>
    </conflict>
    <conflict begin="287.40" end="298.50" ego="av171" foe="sumo174">
        <minTTC time="291.20" position="-5.25,1.87" type="11" value="3.29" speed="8.30"/>
        <maxDRAC time="287.40" position="-4.28,0.45" type="10" value="1.22" speed="8.30"/>
        <PET time="294.49" position="-5.25,1.87" type="17" value="1.06" speed="4.08"/>
    </conflict>
    <conflict begin="287.40" end="300.60" ego="av172" foe="sumo175">
        <minTTC time="292.40" position="4.35,-5.25" type="11" value="2.84" speed="8.30"/>
        <maxDRAC time="288.40" position="5.25,-6.18" type="10" value="2.40" speed="8.30"/>
        <PET time="295.50" position="4.35,-5.25" type="17" value="1.25" speed="8.30"/>
    </conflict>
    <conflict begin="287.40" end="301.30" ego="av171" foe="av172">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <PET time="295.58" position="-5.25,-4.32" type="17" value="0.59" speed="6.72"/>
    </conflict>
    <conflict begin="287.40" end="301.30" ego="av172" foe="av171">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <PET time="295.58" position="-5.25,-4.32" type="17" value="0.59" speed="8.30"/>
    </conflict>
    <conflict begin="287.40" end="301.90" ego="sumo174" foe="av171">
        <minTTC time="291.20" position="-5.25,1.87" type="10" value="3.29" speed="4.66"/>
        <maxDRAC time="287.40" position="-4.28,0.45" type="11" value="1.22" speed="7.24"/>
        <PET time="294.49" position="-5.25,1.87" type="17" value="1.06" speed="13.22"/>
    </conflict>
    <conflict begin="287.40" end="300.60" ego="sumo175" foe="av172">
        <minTTC time="292.40" position="4.35,-5.25" type="10" value="2.84" speed="3.09"/>
        <maxDRAC time="288.40" position="5.25,-6.18" type="11" value="2.40" speed="11.73"/>
        <PET time="295.50" position="4.35,-5.25" type="17" value="1.25" speed="10.66"/>
    </conflict>
    <conflict begin="291.40" end="305.10" ego="av177" foe="sumo180">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="292.30" position="1.75,4.33" type="10" value="2.75" speed="8.30"/>
        <PET time="300.33" position="1.75,4.33" type="17" value="1.18" speed="8.30"/>
    </conflict>
    <conflict begin="290.80" end="301.30" ego="sumo180" foe="av172">
        <minTTC time="292.10" position="0.85,-5.25" type="10" value="2.72" speed="15.81"/>
        <maxDRAC time="292.30" position="1.75,-6.18" type="11" value="3.69" speed="15.48"/>
        <PET time="297.87" position="1.75,-6.18" type="17" value="2.04" speed="3.17"/>
    </conflict>
    <conflict begin="291.40" end="305.10" ego="sumo180" foe="av177">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="292.30" position="1.75,4.33" type="11" value="2.75" speed="15.48"/>
        <PET time="300.33" position="1.75,4.33" type="17" value="1.18" speed="7.20"/>
    </conflict>
    <conflict begin="295.40" end="311.30" ego="av179" foe="sumo183">
        <minTTC time="299.60" position="1.75,-3.62" type="10" value="1.91" speed="8.30"/>
        <maxDRAC time="299.00" position="1.75,-3.62" type="10" value="1.85" speed="8.30"/>
        <PET time="306.19" position="3.65,0.10" type="17" value="0.87" speed="7.31"/>
    </conflict>
    <conflict begin="290.80" end="306.50" ego="av172" foe="sumo180">
        <minTTC time="292.10" position="0.85,-5.25" type="11" value="2.72" speed="8.30"/>
        <maxDRAC time="292.30" position="1.75,-6.18" type="10" value="3.69" speed="8.30"/>
        <PET time="297.87" position="1.75,-6.18" type="17" value="2.04" speed="8.30"/>
    </conflict>
    <conflict begin="295.20" end="311.30" ego="sumo181" foe="sumo183">
        <minTTC time="299.60" position="0.85,-1.75" type="11" value="6.60" speed="1.70"/>
        <maxDRAC time="295.80" position="0.85,-1.75" type="11" value="2.86" speed="13.63"/>
        <PET time="304.44" position="1.75,-2.65" type="17" value="1.33" speed="13.28"/>
    </conflict>
    <conflict begin="295.20" end="308.50" ego="sumo183" foe="sumo181">
        <minTTC time="299.60" position="0.85,-1.75" type="10" value="6.60" speed="6.39"/>
        <maxDRAC time="295.80" position="0.85,-1.75" type="10" value="2.86" speed="12.85"/>
        <PET time="304.44" position="1.75,-2.65" type="17" value="1.33" speed="7.84"/>
    </conflict>
    <conflict begin="295.40" end="311.30" ego="sumo183" foe="av179">
        <minTTC time="299.60" position="1.75,-3.62" type="11" value="1.91" speed="6.39"/>
        <maxDRAC time="299.00" position="1.75,-3.62" type="11" value="1.85" speed="7.78"/>
        <PET time="306.19" position="3.65,0.10" type="17" value="0.87" speed="11.24"/>
    </conflict>
    <conflict begin="305.80" end="318.60" ego="av189" foe="av186">
        <minTTC time="310.90" position="5.25,-6.18" type="11" value="2.76" speed="5.38"/>
        <maxDRAC time="309.50" position="4.32,-5.25" type="10" value="1.27" speed="8.30"/>
        <PET time="313.79" position="5.25,-6.17" type="17" value="0.27" speed="6.91"/>
    </conflict>
    <conflict begin="300.60" end="314.80" ego="sumo182" foe="av184">
        <minTTC time="305.80" position="-5.25,0.18" type="10" value="3.58" speed="2.62"/>
        <maxDRAC time="305.10" position="-5.25,0.18" type="10" value="1.13" speed="1.26"/>
        <PET time="308.43" position="-5.25,0.18" type="17" value="0.55" speed="9.00"/>
    </conflict>
    <conflict begin="305.80" end="321.30" ego="av186" foe="av189">
        <minTTC time="310.90" position="5.25,-6.18" type="10" value="2.76" speed="4.41"/>
        <maxDRAC time="309.50" position="4.32,-5.25" type="11" value="1.27" speed="7.51"/>
        <PET time="313.79" position="5.25,-6.17" type="17" value="0.27" speed="8.30"/>
    </conflict>
    <conflict begin="300.60" end="314.10" ego="av184" foe="sumo182">
        <minTTC time="305.80" position="-5.25,0.18" type="11" value="3.58" speed="5.36"/>
        <maxDRAC time="305.10" position="-5.25,0.18" type="11" value="1.13" speed="7.68"/>
        <PET time="308.43" position="-5.25,0.18" type="17" value="0.55" speed="8.27"/>
    </conflict>
    <conflict begin="309.40" end="322.50" ego="sumo191" foe="av187">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="312.00" position="-4.28,0.45" type="11" value="2.41" speed="11.75"/>
        <PET time="318.17" position="-4.28,0.45" type="17" value="1.48" speed="9.14"/>
    </conflict>
    <conflict begin="309.40" end="324.10" ego="av187" foe="sumo191">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="312.00" position="-4.28,0.45" type="10" value="2.41" speed="3.26"/>
        <PET time="318.17" position="-4.28,0.45" type="17" value="1.48" speed="8.30"/>
    </conflict>
    <conflict begin="311.00" end="324.50" ego="sumo193" foe="av190">
        <minTTC time="318.80" position="5.25,-1.90" type="13" value="3.03" speed="2.30"/>
        <maxDRAC time="315.20" position="5.25,-1.90" type="11" value="1.90" speed="7.67"/>
        <PET time="320.60" position="5.25,-1.90" type="17" value="1.19" speed="7.48"/>
    </conflict>
    <conflict begin="315.00" end="328.50" ego="sumo193" foe="av192">
        <minTTC time="319.80" position="4.31,-0.46" type="10" value="2.85" speed="3.70"/>
        <maxDRAC time="315.20" position="5.25,-1.90" type="11" value="1.41" speed="7.67"/>
        <PET time="322.67" position="4.31,-0.46" type="17" value="1.02" speed="10.93"/>
    </conflict>
    <conflict begin="311.00" end="327.40" ego="av190" foe="sumo193">
        <minTTC time="318.80" position="5.25,-1.90" type="12" value="3.03" speed="7.50"/>
        <maxDRAC time="315.20" position="5.25,-1.90" type="10" value="1.90" speed="8.30"/>
        <PET time="320.60" position="5.25,-1.90" type="17" value="1.19" speed="8.30"/>
    </conflict>
    <conflict begin="315.00" end="327.40" ego="av192" foe="sumo193">
        <minTTC time="319.80" position="4.31,-0.46" type="11" value="2.85" speed="8.30"/>
        <maxDRAC time="315.20" position="5.25,-1.90" type="10" value="1.41" speed="8.30"/>
        <PET time="322.67" position="4.31,-0.46" type="17" value="1.02" speed="8.26"/>
    </conflict>
    <conflict begin="327.40" end="341.10" ego="sumo202" foe="av201">
        <minTTC time="331.30" position="2.65,5.25" type="10" value="3.10" speed="4.92"/>
        <maxDRAC time="327.40" position="1.75,4.32" type="11" value="1.03" speed="6.57"/>
        <PET time="334.40" position="2.65,5.25" type="17" value="0.87" speed="12.52"/>
    </conflict>
    <conflict begin="329.80" end="345.50" ego="av204" foe="sumo206">
        <minTTC time="329.90" position="5.25,-2.65" type="11" value="6.90" speed="8.30"/>
        <maxDRAC time="332.00" position="4.33,-1.75" type="10" value="2.49" speed="8.30"/>
        <PET time="340.76" position="5.25,-2.65" type="17" value="0.25" speed="6.33"/>
    </conflict>
    <conflict begin="327.40" end="341.10" ego="av200" foe="av201">
        <minTTC time="331.80" position="-1.12,6.27" type="11" value="2.23" speed="8.10"/>
        <maxDRAC time="331.90" position="-1.12,6.27" type="11" value="1.59" speed="7.68"/>
        <PET time="335.61" position="-1.12,6.27" type="17" value="0.15" speed="6.54"/>
    </conflict>
    <conflict begin="327.40" end="341.10" ego="av201" foe="av200">
        <minTTC time="331.80" position="-1.12,6.27" type="10" value="2.23" speed="8.30"/>
        <maxDRAC time="331.90" position="-1.12,6.27" type="10" value="1.59" speed="8.30"/>
        <PET time="335.61" position="-1.12,6.27" type="17" value="0.15" speed="8.30"/>
    </conflict>
    <conflict begin="327.40" end="338.60" ego="av201" foe="sumo202">
        <minTTC time="331.30" position="2.65,5.25" type="11" value="3.10" speed="8.30"/>
        <maxDRAC time="327.40" position="1.75,4.32" type="10" value="1.03" speed="8.30"/>
        <PET time="334.40" position="2.65,5.25" type="17" value="0.87" speed="8.30"/>
    </conflict>
    <conflict begin="339.50" end="353.80" ego="sumo215" foe="av209">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="341.70" position="4.33,-5.25" type="11" value="2.54" speed="13.34"/>
        <PET time="348.60" position="4.32,-5.25" type="17" value="1.18" speed="8.82"/>
    </conflict>
    <conflict begin="329.80" end="348.20" ego="sumo206" foe="av204">
        <minTTC time="329.90" position="5.25,-2.65" type="10" value="6.90" speed="13.27"/>
        <maxDRAC time="332.00" position="4.33,-1.75" type="11" value="2.49" speed="12.93"/>
        <PET time="340.76" position="5.25,-2.65" type="17" value="0.25" speed="8.12"/>
    </conflict>
    <conflict begin="342.60" end="356.40" ego="av214" foe="av213">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <PET time="351.61" position="-4.28,0.45" type="17" value="1.07" speed="8.30"/>
    </conflict>
    <conflict begin="339.00" end="353.80" ego="av205" foe="av209">
        <minTTC time="342.90" position="5.25,-1.90" type="10" value="3.19" speed="5.73"/>
        <maxDRAC time="343.80" position="4.28,-0.45" type="11" value="6.32" speed="7.11"/>
        <PET time="347.16" position="5.25,-1.90" type="17" value="2.09" speed="8.30"/>
    </conflict>
    <conflict begin="342.60" end="357.50" ego="av213" foe="av214">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <PET time="351.61" position="-4.28,0.45" type="17" value="1.07" speed="8.30"/>
    </conflict>
    <conflict begin="352.60" end="361.30" ego="sumo223" foe="av207">
        <minTTC time="354.50" position="0.21,5.25" type="13" value="2.32" speed="14.15"/>
        <maxDRAC time="354.50" position="0.21,5.25" type="13" value="3.05" speed="14.15"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="339.00" end="350.20" ego="av209" foe="av205">
        <minTTC time="342.90" position="5.25,-1.90" type="11" value="3.19" speed="8.30"/>
        <maxDRAC time="343.80" position="4.28,-0.45" type="10" value="6.32" speed="8.10"/>
        <PET time="347.16" position="5.25,-1.90" type="17" value="2.09" speed="8.30"/>
    </conflict>
    <conflict begin="339.50" end="353.80" ego="av209" foe="sumo215">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="341.70" position="4.33,-5.25" type="10" value="2.54" speed="8.30"/>
        <PET time="348.60" position="4.32,-5.25" type="17" value="1.18" speed="8.30"/>
    </conflict>
    <conflict begin="350.10" end="366.50" ego="sumo222" foe="av210">
        <minTTC time="357.00" position="0.25,3.03" type="10" value="2.36" speed="3.36"/>
        <maxDRAC time="353.70" position="1.75,-1.12" type="11" value="1.40" speed="7.54"/>
        <PET time="359.76" position="0.25,3.03" type="17" value="0.40" speed="10.97"/>
    </conflict>
    <conflict begin="352.60" end="368.90" ego="sumo223" foe="av217">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="355.10" position="1.90,5.25" type="11" value="2.42" speed="11.57"/>
        <PET time="363.05" position="0.46,4.31" type="17" value="0.41" speed="10.24"/>
    </conflict>
    <conflict begin="352.60" end="368.40" ego="av217" foe="sumo223">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="355.10" position="1.90,5.25" type="10" value="2.42" speed="5.82"/>
        <PET time="363.05" position="0.46,4.31" type="17" value="0.41" speed="8.04"/>
    </conflict>
    <conflict begin="352.60" end="367.90" ego="av207" foe="sumo223">
        <minTTC time="354.50" position="0.21,5.25" type="12" value="2.32" speed="6.01"/>
        <maxDRAC time="354.50" position="0.21,5.25" type="12" value="3.05" speed="6.01"/>
        <PET time="361.93" position="0.21,5.25" type="17" value="6.85" speed="8.30"/>
    </conflict>
    <conflict begin="350.10" end="365.00" ego="av210" foe="sumo222">
        <minTTC time="357.00" position="0.25,3.03" type="11" value="2.36" speed="4.11"/>
        <maxDRAC time="353.70" position="1.75,-1.12" type="10" value="1.40" speed="3.53"/>
        <PET time="359.76" position="0.25,3.03" type="17" value="0.40" speed="6.87"/>
    </conflict>
    <conflict begin="365.40" end="376.50" ego="av227" foe="sumo228">
        <minTTC time="369.20" position="5.25,-1.87" type="11" value="3.29" speed="8.30"/>
        <maxDRAC time="365.40" position="4.28,-0.45" type="10" value="1.15" speed="8.30"/>
        <PET time="372.49" position="5.25,-1.87" type="17" value="1.08" speed="8.30"/>
    </conflict>
    <conflict begin="365.40" end="379.10" ego="sumo228" foe="av227">
        <minTTC time="369.20" position="5.25,-1.87" type="10" value="3.29" speed="4.47"/>
        <maxDRAC time="365.40" position="4.28,-0.45" type="11" value="1.15" speed="6.93"/>
        <PET time="372.49" position="5.25,-1.87" type="17" value="1.08" speed="12.29"/>
    </conflict>
    <conflict begin="371.30" end="385.50" ego="sumo234" foe="av231">
        <minTTC time="377.80" position="-1.75,-4.32" type="11" value="4.74" speed="2.85"/>
        <maxDRAC time="373.80" position="-1.75,-4.33" type="11" value="2.37" speed="12.45"/>
        <PET time="380.67" position="-1.75,-4.33" type="17" value="1.09" speed="8.44"/>
    </conflict>
    <conflict begin="375.40" end="393.80" ego="av236" foe="av232">
        <minTTC time="381.90" position="-5.25,1.90" type="10" value="2.61" speed="8.01"/>
        <maxDRAC time="382.50" position="-4.28,0.45" type="11" value="3.75" speed="7.47"/>
        <PET time="387.04" position="-5.25,1.90" type="17" value="2.41" speed="8.29"/>
    </conflict>
    <conflict begin="371.30" end="385.50" ego="av231" foe="sumo234">
        <minTTC time="377.80" position="-1.75,-4.32" type="10" value="4.74" speed="5.96"/>
        <maxDRAC time="373.80" position="-1.75,-4.33" type="10" value="2.37" speed="6.18"/>
        <PET time="380.67" position="-1.75,-4.33" type="17" value="1.09" speed="8.27"/>
    </conflict>
    <conflict begin="381.80" end="396.00" ego="av235" foe="av240">
        <minTTC time="388.20" position="0.21,5.25" type="12" value="1.57" speed="7.52"/>
        <maxDRAC time="388.20" position="0.21,5.25" type="12" value="2.35" speed="7.52"/>
        <PET time="389.63" position="0.21,5.25" type="17" value="0.93" speed="8.30"/>
    </conflict>
    <conflict begin="386.90" end="399.10" ego="sumo244" foe="av238">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="390.20" position="-6.18,-5.25" type="11" value="2.39" speed="8.49"/>
        <PET time="395.43" position="-6.18,-5.25" type="17" value="1.38" speed="6.90"/>
    </conflict>
    <conflict begin="375.40" end="389.80" ego="av232" foe="av236">
        <minTTC time="381.90" position="-5.25,1.90" type="11" value="2.61" speed="3.82"/>
        <maxDRAC time="382.50" position="-4.28,0.45" type="10" value="3.75" speed="4.33"/>
        <PET time="387.04" position="-5.25,1.90" type="17" value="2.41" speed="7.82"/>
    </conflict>
    <conflict begin="387.70" end="400.80" ego="sumo246" foe="av241">
        <minTTC time="393.00" position="-1.75,6.17" type="11" value="794.48" speed="0.01"/>
        <maxDRAC time="389.60" position="-1.75,6.18" type="11" value="3.68" speed="13.98"/>
        <PET time="397.07" position="-1.75,6.18" type="17" value="1.79" speed="6.75"/>
    </conflict>
    <conflict begin="385.90" end="401.50" ego="av235" foe="sumo243">
        <minTTC time="387.80" position="5.25,-1.90" type="10" value="2.73" speed="8.03"/>
        <maxDRAC time="388.20" position="4.31,-0.46" type="11" value="3.60" speed="7.52"/>
        <PET time="394.56" position="5.25,-1.90" type="17" value="4.77" speed="8.30"/>
    </conflict>
    <conflict begin="386.90" end="401.60" ego="sumo244" foe="sumo243">
        <minTTC time="388.50" position="4.35,-5.25" type="11" value="3.12" speed="13.79"/>
        <maxDRAC time="388.60" position="5.25,-6.15" type="10" value="3.45" speed="13.76"/>
        <PET time="397.16" position="4.35,-5.25" type="17" value="2.11" speed="9.62"/>
    </conflict>
    <conflict begin="387.70" end="403.00" ego="sumo244" foe="sumo246">
        <minTTC time="388.80" position="-1.75,-4.35" type="10" value="3.24" speed="13.73"/>
        <maxDRAC time="389.10" position="-2.65,-5.25" type="11" value="3.09" speed="13.42"/>
        <PET time="398.80" position="-1.75,-4.35" type="17" value="1.67" speed="12.89"/>
    </conflict>
    <conflict begin="387.70" end="403.00" ego="sumo245" foe="sumo244">
        <minTTC time="388.80" position="0.85,-5.25" type="10" value="2.58" speed="14.03"/>
        <maxDRAC time="389.80" position="0.85,-5.25" type="10" value="2.27" speed="13.68"/>
        <PET time="399.04" position="1.75,-6.15" type="17" value="1.48" speed="6.56"/>
    </conflict>
    <conflict begin="387.70" end="403.00" ego="sumo246" foe="sumo244">
        <minTTC time="388.80" position="-1.75,-4.35" type="11" value="3.24" speed="14.88"/>
        <maxDRAC time="389.10" position="-2.65,-5.25" type="10" value="3.09" speed="14.89"/>
        <PET time="398.80" position="-1.75,-4.35" type="17" value="1.67" speed="9.21"/>
    </conflict>
    <conflict begin="387.70" end="406.70" ego="sumo244" foe="sumo245">
        <minTTC time="388.80" position="0.85,-5.25" type="11" value="2.58" speed="13.73"/>
        <maxDRAC time="389.80" position="0.85,-5.25" type="11" value="2.27" speed="10.27"/>
        <PET time="399.04" position="1.75,-6.15" type="17" value="1.48" speed="13.77"/>
    </conflict>
    <conflict begin="390.20" end="405.30" ego="sumo244" foe="av242">
        <minTTC time="396.90" position="5.25,-6.15" type="10" value="1.22" speed="7.18"/>
        <maxDRAC time="390.20" position="4.32,-5.25" type="11" value="1.46" speed="8.49"/>
        <PET time="398.03" position="5.25,-6.15" type="17" value="0.09" speed="11.49"/>
    </conflict>
    <conflict begin="381.80" end="394.90" ego="av240" foe="av235">
        <minTTC time="388.20" position="0.21,5.25" type="13" value="1.57" speed="7.37"/>
        <maxDRAC time="388.20" position="0.21,5.25" type="13" value="2.35" speed="7.37"/>
        <PET time="389.63" position="0.21,5.25" type="17" value="0.93" speed="8.30"/>
    </conflict>
    <conflict begin="381.80" end="399.10" ego="av240" foe="av238">
        <minTTC time="384.40" position="-4.33,5.25" type="11" value="5.24" speed="8.30"/>
        <maxDRAC time="382.60" position="-5.25,6.18" type="10" value="1.26" speed="8.30"/>
        <PET time="391.66" position="-5.25,6.17" type="17" value="0.72" speed="8.30"/>
    </conflict>
    <conflict begin="387.70" end="404.60" ego="av241" foe="sumo246">
        <minTTC time="393.00" position="-1.75,6.17" type="10" value="794.48" speed="1.87"/>
        <maxDRAC time="389.60" position="-1.75,6.18" type="10" value="3.68" speed="6.96"/>
        <PET time="397.07" position="-1.75,6.18" type="17" value="1.79" speed="8.30"/>
    </conflict>
    <conflict begin="385.90" end="394.90" ego="sumo243" foe="av235">
        <minTTC time="387.80" position="5.25,-1.90" type="11" value="2.73" speed="12.51"/>
        <maxDRAC time="388.20" position="4.31,-0.46" type="10" value="3.60" speed="12.52"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="386.90" end="401.60" ego="sumo243" foe="sumo244">
        <minTTC time="388.50" position="4.35,-5.25" type="10" value="3.12" speed="12.24"/>
        <maxDRAC time="388.60" position="5.25,-6.15" type="11" value="3.45" speed="11.79"/>
        <PET time="397.16" position="4.35,-5.25" type="17" value="2.11" speed="11.14"/>
    </conflict>
    <conflict begin="390.20" end="403.00" ego="av242" foe="sumo244">
        <minTTC time="396.90" position="5.25,-6.15" type="11" value="1.22" speed="5.11"/>
        <maxDRAC time="390.20" position="4.32,-5.25" type="10" value="1.46" speed="8.30"/>
        <PET time="398.03" position="5.25,-6.15" type="17" value="0.09" speed="8.13"/>
    </conflict>
    <conflict begin="381.80" end="396.00" ego="av238" foe="av240">
        <minTTC time="384.40" position="-4.33,5.25" type="10" value="5.24" speed="3.75"/>
        <maxDRAC time="382.60" position="-5.25,6.18" type="11" value="1.26" speed="8.10"/>
        <PET time="391.66" position="-5.25,6.17" type="17" value="0.72" speed="7.20"/>
    </conflict>
    <conflict begin="386.90" end="403.00" ego="av238" foe="sumo244">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="390.20" position="-6.18,-5.25" type="10" value="2.39" speed="4.64"/>
        <PET time="395.43" position="-6.18,-5.25" type="17" value="1.38" speed="8.30"/>
    </conflict>
    <conflict begin="399.80" end="412.10" ego="av250" foe="av248">
        <minTTC time="404.00" position="-1.90,-5.25" type="11" value="2.89" speed="8.30"/>
        <maxDRAC time="405.70" position="-0.45,-4.28" type="10" value="3.85" speed="6.39"/>
        <PET time="409.55" position="-1.90,-5.25" type="17" value="2.53" speed="8.00"/>
    </conflict>
    <conflict begin="401.60" end="417.20" ego="av250" foe="av249">
        <minTTC time="408.50" position="-0.45,-4.28" type="10" value="2.88" speed="4.41"/>
        <maxDRAC time="404.20" position="-1.90,-5.25" type="11" value="1.46" speed="8.10"/>
        <PET time="411.34" position="-0.45,-4.28" type="17" value="1.01" speed="8.28"/>
    </conflict>
    <conflict begin="401.60" end="414.40" ego="av251" foe="av249">
        <minTTC time="406.80" position="6.27,1.12" type="10" value="2.59" speed="5.51"/>
        <maxDRAC time="406.00" position="5.25,-0.21" type="11" value="1.71" speed="7.08"/>
        <PET time="410.06" position="6.27,1.12" type="17" value="1.28" speed="8.30"/>
    </conflict>
    <conflict begin="399.80" end="416.20" ego="av248" foe="av250">
        <minTTC time="404.00" position="-1.90,-5.25" type="10" value="2.89" speed="8.30"/>
        <maxDRAC time="405.70" position="-0.45,-4.28" type="11" value="3.85" speed="7.47"/>
        <PET time="409.55" position="-1.90,-5.25" type="17" value="2.53" speed="8.30"/>
    </conflict>
    <conflict begin="411.90" end="427.50" ego="sumo260" foe="av259">
        <minTTC time="418.10" position="-0.10,3.65" type="10" value="2.72" speed="2.57"/>
        <maxDRAC time="413.90" position="3.62,1.75" type="11" value="3.16" speed="13.89"/>
        <PET time="422.70" position="-0.10,3.65" type="17" value="1.37" speed="7.50"/>
    </conflict>
    <conflict begin="411.90" end="427.50" ego="av259" foe="sumo260">
        <minTTC time="418.10" position="-0.10,3.65" type="11" value="2.72" speed="4.80"/>
        <maxDRAC time="413.90" position="3.62,1.75" type="10" value="3.16" speed="8.30"/>
        <PET time="422.70" position="-0.10,3.65" type="17" value="1.37" speed="8.30"/>
    </conflict>
    <conflict begin="401.60" end="416.20" ego="av249" foe="av250">
        <minTTC time="408.50" position="-0.45,-4.28" type="11" value="2.88" speed="5.49"/>
        <maxDRAC time="404.20" position="-1.90,-5.25" type="10" value="1.46" speed="8.30"/>
        <PET time="411.34" position="-0.45,-4.28" type="17" value="1.01" speed="7.90"/>
    </conflict>
    <conflict begin="401.60" end="414.40" ego="av249" foe="av251">
        <minTTC time="406.80" position="6.27,1.12" type="11" value="2.59" speed="5.61"/>
        <maxDRAC time="406.00" position="5.25,-0.21" type="10" value="1.71" speed="5.45"/>
        <PET time="410.06" position="6.27,1.12" type="17" value="1.28" speed="6.60"/>
    </conflict>
    <conflict begin="411.90" end="430.30" ego="sumo260" foe="av257">
        <minTTC time="413.10" position="-4.33,1.75" type="11" value="3.55" speed="13.33"/>
        <maxDRAC time="413.90" position="-4.33,1.75" type="11" value="2.58" speed="13.89"/>
        <PET time="423.62" position="-5.25,2.65" type="17" value="1.10" speed="7.79"/>
    </conflict>
    <conflict begin="417.00" end="433.90" ego="sumo263" foe="av261">
        <minTTC time="425.70" position="-5.25,2.65" type="10" value="1.68" speed="6.45"/>
        <maxDRAC time="419.80" position="-4.32,5.25" type="11" value="1.85" speed="11.00"/>
        <PET time="427.14" position="-5.25,2.65" type="17" value="0.05" speed="10.74"/>
    </conflict>
    <conflict begin="411.90" end="427.50" ego="av257" foe="sumo260">
        <minTTC time="413.10" position="-4.33,1.75" type="10" value="3.55" speed="8.30"/>
        <maxDRAC time="413.90" position="-4.33,1.75" type="10" value="2.58" speed="8.17"/>
        <PET time="423.62" position="-5.25,2.65" type="17" value="1.10" speed="8.30"/>
    </conflict>
    <conflict begin="417.00" end="432.10" ego="av261" foe="sumo263">
        <minTTC time="425.70" position="-5.25,2.65" type="11" value="1.68" speed="5.75"/>
        <maxDRAC time="419.80" position="-4.32,5.25" type="10" value="1.85" speed="4.75"/>
        <PET time="427.14" position="-5.25,2.65" type="17" value="0.05" speed="8.30"/>
    </conflict>
    <conflict begin="431.80" end="446.50" ego="sumo278" foe="av273">
        <minTTC time="433.60" position="-0.85,5.25" type="10" value="5.62" speed="13.49"/>
        <maxDRAC time="433.70" position="-1.75,6.18" type="11" value="2.98" speed="13.08"/>
        <PET time="442.42" position="-1.75,6.17" type="17" value="1.48" speed="6.33"/>
    </conflict>
    <conflict begin="435.00" end="447.80" ego="sumo282" foe="av272">
        <minTTC time="436.60" position="5.25,-0.18" type="10" value="4.26" speed="11.94"/>
        <maxDRAC time="437.50" position="6.27,1.12" type="11" value="3.49" speed="12.36"/>
        <PET time="446.42" position="6.27,1.12" type="17" value="4.28" speed="6.80"/>
    </conflict>
    <conflict begin="431.80" end="450.10" ego="av273" foe="sumo278">
        <minTTC time="433.60" position="-0.85,5.25" type="11" value="5.62" speed="8.30"/>
        <maxDRAC time="433.70" position="-1.75,6.18" type="10" value="2.98" speed="8.30"/>
        <PET time="442.42" position="-1.75,6.17" type="17" value="1.48" speed="8.30"/>
    </conflict>
    <conflict begin="435.60" end="453.90" ego="sumo279" foe="sumo282">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="438.00" position="0.81,-2.19" type="10" value="1.24" speed="1.60"/>
        <PET time="449.92" position="0.73,-4.82" type="17" value="1.42" speed="7.08"/>
    </conflict>
    <conflict begin="435.60" end="457.10" ego="sumo282" foe="sumo279">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="438.00" position="0.81,-2.19" type="11" value="1.24" speed="10.12"/>
        <PET time="449.92" position="0.73,-4.82" type="17" value="1.42" speed="13.39"/>
    </conflict>
    <conflict begin="436.40" end="450.60" ego="sumo282" foe="av277">
        <minTTC time="436.60" position="5.25,-0.18" type="10" value="7.04" speed="11.94"/>
        <maxDRAC time="437.50" position="6.27,1.12" type="11" value="2.69" speed="12.36"/>
        <PET time="446.42" position="6.27,1.12" type="17" value="1.48" speed="6.80"/>
    </conflict>
    <conflict begin="440.70" end="458.90" ego="sumo287" foe="sumo285">
        <minTTC time="441.40" position="-1.75,-4.35" type="11" value="4.10" speed="13.48"/>
        <maxDRAC time="441.50" position="-2.65,-5.25" type="10" value="3.21" speed="13.45"/>
        <PET time="454.68" position="-1.75,-4.35" type="17" value="1.65" speed="9.24"/>
    </conflict>
    <conflict begin="445.80" end="458.90" ego="av289" foe="sumo285">
        <minTTC time="452.90" position="5.25,-6.15" type="11" value="1.09" speed="5.55"/>
        <maxDRAC time="450.20" position="5.25,-6.15" type="11" value="1.19" speed="7.98"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="435.00" end="448.90" ego="av272" foe="sumo282">
        <minTTC time="436.60" position="5.25,-0.18" type="11" value="4.26" speed="8.30"/>
        <maxDRAC time="437.50" position="6.27,1.12" type="10" value="3.49" speed="8.30"/>
        <PET time="446.42" position="6.27,1.12" type="17" value="4.28" speed="8.30"/>
    </conflict>
    <conflict begin="436.40" end="450.60" ego="av277" foe="sumo282">
        <minTTC time="436.60" position="5.25,-0.18" type="11" value="7.04" speed="8.30"/>
        <maxDRAC time="437.50" position="6.27,1.12" type="10" value="2.69" speed="8.30"/>
        <PET time="446.42" position="6.27,1.12" type="17" value="1.48" speed="8.30"/>
    </conflict>
    <conflict begin="445.80" end="462.30" ego="av289" foe="av288">
        <minTTC time="454.50" position="5.25,-6.17" type="11" value="2.71" speed="0.70"/>
        <maxDRAC time="453.50" position="5.25,-6.17" type="11" value="1.31" speed="4.16"/>
        <PET time="458.44" position="5.25,-6.17" type="17" value="1.20" speed="6.65"/>
    </conflict>
    <conflict begin="445.40" end="462.30" ego="sumo287" foe="av288">
        <minTTC time="454.10" position="-2.65,-5.25" type="10" value="1.63" speed="6.47"/>
        <maxDRAC time="452.00" position="-2.65,-5.25" type="10" value="0.42" speed="2.35"/>
        <PET time="455.56" position="-2.65,-5.25" type="17" value="0.07" speed="11.05"/>
    </conflict>
    <conflict begin="440.70" end="458.90" ego="sumo285" foe="sumo287">
        <minTTC time="441.40" position="-1.75,-4.35" type="10" value="4.10" speed="14.03"/>
        <maxDRAC time="441.50" position="-2.65,-5.25" type="11" value="3.21" speed="13.58"/>
        <PET time="454.68" position="-1.75,-4.35" type="17" value="1.65" speed="12.54"/>
    </conflict>
    <conflict begin="445.80" end="463.10" ego="sumo285" foe="av289">
        <minTTC time="452.90" position="5.25,-6.15" type="10" value="1.09" speed="7.29"/>
        <maxDRAC time="450.20" position="5.25,-6.15" type="10" value="1.19" speed="1.98"/>
        <PET time="458.45" position="5.25,-6.15" type="17" value="4.59" speed="14.65"/>
    </conflict>
    <conflict begin="445.40" end="460.50" ego="av288" foe="sumo287">
        <minTTC time="454.10" position="-2.65,-5.25" type="11" value="1.63" speed="5.10"/>
        <maxDRAC time="452.00" position="-2.65,-5.25" type="11" value="0.42" speed="3.76"/>
        <PET time="455.56" position="-2.65,-5.25" type="17" value="0.07" speed="8.28"/>
    </conflict>
    <conflict begin="449.40" end="462.50" ego="av291" foe="sumo286">
        <minTTC time="454.50" position="-5.25,2.65" type="11" value="2.35" speed="6.92"/>
        <maxDRAC time="454.60" position="-5.25,2.65" type="11" value="1.40" speed="6.62"/>
        <PET time="458.93" position="-5.25,2.65" type="17" value="1.45" speed="5.42"/>
    </conflict>
    <conflict begin="445.80" end="466.20" ego="av288" foe="av289">
        <minTTC time="454.50" position="5.25,-6.17" type="10" value="2.71" speed="5.10"/>
        <maxDRAC time="453.50" position="5.25,-6.17" type="10" value="1.31" speed="4.45"/>
        <PET time="458.44" position="5.25,-6.17" type="17" value="1.20" speed="8.30"/>
    </conflict>
    <conflict begin="449.40" end="467.10" ego="sumo286" foe="av291">
        <minTTC time="454.50" position="-5.25,2.65" type="10" value="2.35" speed="3.39"/>
        <maxDRAC time="454.60" position="-5.25,2.65" type="10" value="1.40" speed="3.62"/>
        <PET time="458.93" position="-5.25,2.65" type="17" value="1.45" speed="12.74"/>
    </conflict>
    <conflict begin="454.60" end="470.10" ego="av296" foe="sumo294">
        <minTTC time="462.70" position="4.82,0.73" type="11" value="2.67" speed="2.04"/>
        <maxDRAC time="458.60" position="4.82,0.73" type="11" value="1.41" speed="8.10"/>
        <PET time="465.37" position="4.82,0.73" type="17" value="0.58" speed="7.27"/>
    </conflict>
    <conflict begin="454.60" end="472.70" ego="sumo294" foe="av296">
        <minTTC time="462.70" position="4.82,0.73" type="10" value="2.67" speed="4.09"/>
        <maxDRAC time="458.60" position="4.82,0.73" type="10" value="1.41" speed="3.83"/>
        <PET time="465.37" position="4.82,0.73" type="17" value="0.58" speed="12.19"/>
    </conflict>
    <conflict begin="463.90" end="472.70" ego="sumo302" foe="av296">
        <minTTC time="465.30" position="1.75,-3.62" type="11" value="2.26" speed="15.57"/>
        <maxDRAC time="466.00" position="1.75,-3.62" type="13" value="3.27" speed="12.86"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="463.60" end="474.40" ego="av296" foe="sumo302">
        <minTTC time="465.30" position="1.75,-3.62" type="10" value="2.26" speed="3.24"/>
        <maxDRAC time="466.00" position="1.75,-3.62" type="12" value="3.27" speed="4.58"/>
        <PET time="471.68" position="1.75,-3.62" type="17" value="4.93" speed="8.30"/>
    </conflict>
    <conflict begin="478.00" end="490.90" ego="sumo311" foe="sumo306">
        <minTTC time="480.20" position="2.19,0.81" type="10" value="87.54" speed="13.20"/>
        <maxDRAC time="478.20" position="2.19,0.81" type="10" value="1.74" speed="13.56"/>
        <PET time="486.94" position="4.82,0.73" type="17" value="1.42" speed="6.90"/>
    </conflict>
    <conflict begin="481.80" end="494.10" ego="av310" foe="sumo311">
        <minTTC time="486.50" position="-1.87,-5.25" type="11" value="2.47" speed="8.06"/>
        <maxDRAC time="486.60" position="-1.87,-5.25" type="11" value="1.43" speed="7.72"/>
        <PET time="489.42" position="-1.87,-5.25" type="17" value="0.39" speed="8.30"/>
    </conflict>
    <conflict begin="480.60" end="494.10" ego="av308" foe="sumo311">
        <minTTC time="486.80" position="5.25,-0.18" type="13" value="1.24" speed="7.74"/>
        <maxDRAC time="480.60" position="6.27,1.12" type="10" value="2.25" speed="8.30"/>
        <PET time="488.31" position="5.25,-0.18" type="17" value="0.44" speed="6.69"/>
    </conflict>
    <conflict begin="478.00" end="494.10" ego="sumo306" foe="sumo311">
        <minTTC time="480.20" position="2.19,0.81" type="11" value="87.54" speed="0.13"/>
        <maxDRAC time="478.20" position="2.19,0.81" type="11" value="1.74" speed="7.91"/>
        <PET time="486.94" position="4.82,0.73" type="17" value="1.42" speed="12.18"/>
    </conflict>
    <conflict begin="480.60" end="494.10" ego="sumo311" foe="av308">
        <minTTC time="486.80" position="5.25,-0.18" type="12" value="1.24" speed="4.57"/>
        <maxDRAC time="480.60" position="6.27,1.12" type="11" value="2.25" speed="11.41"/>
        <PET time="488.31" position="5.25,-0.18" type="17" value="0.44" speed="9.77"/>
    </conflict>
    <conflict begin="481.80" end="496.00" ego="sumo311" foe="av310">
        <minTTC time="486.50" position="-1.87,-5.25" type="10" value="2.47" speed="3.89"/>
        <maxDRAC time="486.60" position="-1.87,-5.25" type="10" value="1.43" speed="4.14"/>
        <PET time="489.42" position="-1.87,-5.25" type="17" value="0.39" speed="10.81"/>
    </conflict>
    <conflict begin="498.20" end="513.00" ego="sumo317" foe="av316">
        <minTTC time="504.10" position="5.25,-1.87" type="10" value="2.21" speed="5.34"/>
        <maxDRAC time="503.60" position="5.25,-1.87" type="10" value="1.04" speed="4.37"/>
        <PET time="506.28" position="5.25,-1.87" type="17" value="0.44" speed="11.59"/>
    </conflict>
    <conflict begin="498.20" end="513.00" ego="sumo318" foe="av316">
        <minTTC time="503.50" position="4.32,-5.25" type="11" value="19.48" speed="0.78"/>
        <maxDRAC time="500.30" position="4.33,-5.25" type="11" value="2.47" speed="12.90"/>
        <PET time="507.86" position="4.32,-5.25" type="17" value="1.26" speed="7.00"/>
    </conflict>
    <conflict begin="498.20" end="510.90" ego="av316" foe="sumo317">
        <minTTC time="504.10" position="5.25,-1.87" type="11" value="2.21" speed="5.55"/>
        <maxDRAC time="503.60" position="5.25,-1.87" type="11" value="1.04" speed="6.16"/>
        <PET time="506.28" position="5.25,-1.87" type="17" value="0.44" speed="7.77"/>
    </conflict>
    <conflict begin="498.20" end="513.00" ego="av316" foe="sumo318">
        <minTTC time="503.50" position="4.32,-5.25" type="10" value="19.48" speed="6.39"/>
        <maxDRAC time="500.30" position="4.33,-5.25" type="10" value="2.47" speed="8.30"/>
        <PET time="507.86" position="4.32,-5.25" type="17" value="1.26" speed="8.25"/>
    </conflict>
    <conflict begin="520.80" end="535.90" ego="sumo334" foe="av331">
        <minTTC time="521.30" position="4.33,-1.75" type="11" value="4.89" speed="11.98"/>
        <maxDRAC time="520.80" position="5.25,-2.65" type="10" value="0.58" speed="11.96"/>
        <PET time="531.05" position="4.32,-1.75" type="17" value="1.21" speed="7.14"/>
    </conflict>
    <conflict begin="521.60" end="535.90" ego="sumo335" foe="av331">
        <minTTC time="529.10" position="5.25,4.35" type="12" value="0.87" speed="5.26"/>
        <maxDRAC time="528.30" position="5.25,4.35" type="10" value="1.11" speed="3.73"/>
        <PET time="529.95" position="5.25,4.35" type="17" value="0.10" speed="8.48"/>
    </conflict>
    <conflict begin="520.80" end="535.90" ego="av331" foe="sumo334">
        <minTTC time="521.30" position="4.33,-1.75" type="10" value="4.89" speed="4.18"/>
        <maxDRAC time="520.80" position="5.25,-2.65" type="11" value="0.58" speed="4.69"/>
        <PET time="531.05" position="4.32,-1.75" type="17" value="1.21" speed="8.30"/>
    </conflict>
    <conflict begin="521.60" end="536.20" ego="av331" foe="sumo335">
        <minTTC time="529.10" position="5.25,4.35" type="13" value="0.87" speed="6.49"/>
        <maxDRAC time="528.30" position="5.25,4.35" type="11" value="1.11" speed="6.05"/>
        <PET time="529.95" position="5.25,4.35" type="17" value="0.10" speed="8.30"/>
    </conflict>
    <conflict begin="525.10" end="536.20" ego="sumo338" foe="sumo335">
        <minTTC time="528.00" position="-4.35,5.25" type="10" value="4.13" speed="9.42"/>
        <maxDRAC time="528.70" position="-5.25,6.15" type="11" value="3.08" speed="9.96"/>
        <PET time="533.08" position="-5.25,6.15" type="17" value="1.93" speed="6.73"/>
    </conflict>
    <conflict begin="523.00" end="536.20" ego="sumo336" foe="sumo335">
        <minTTC time="523.30" position="-1.75,6.15" type="11" value="3.45" speed="14.39"/>
        <maxDRAC time="523.40" position="-0.85,5.25" type="10" value="2.91" speed="14.33"/>
        <PET time="532.23" position="-1.75,6.15" type="17" value="1.47" speed="6.59"/>
    </conflict>
    <conflict begin="533.80" end="543.30" ego="sumo340" foe="sumo337">
        <minTTC time="535.90" position="4.82,0.73" type="11" value="1.95" speed="13.62"/>
        <maxDRAC time="536.00" position="4.82,0.73" type="11" value="3.21" speed="13.17"/>
        <PET time="541.38" position="4.82,0.73" type="17" value="3.38" speed="7.28"/>
    </conflict>
    <conflict begin="523.00" end="539.90" ego="sumo335" foe="sumo336">
        <minTTC time="523.30" position="-1.75,6.15" type="10" value="3.45" speed="14.62"/>
        <maxDRAC time="523.40" position="-0.85,5.25" type="11" value="2.91" speed="14.19"/>
        <PET time="532.23" position="-1.75,6.15" type="17" value="1.47" speed="8.75"/>
    </conflict>
    <conflict begin="525.10" end="540.70" ego="sumo335" foe="sumo338">
        <minTTC time="528.00" position="-4.35,5.25" type="11" value="4.13" speed="3.14"/>
        <maxDRAC time="528.70" position="-5.25,6.15" type="10" value="3.08" speed="4.41"/>
        <PET time="533.08" position="-5.25,6.15" type="17" value="1.93" speed="8.62"/>
    </conflict>
    <conflict begin="533.80" end="547.60" ego="sumo337" foe="sumo340">
        <minTTC time="535.90" position="4.82,0.73" type="10" value="1.95" speed="4.16"/>
        <maxDRAC time="536.00" position="4.82,0.73" type="10" value="3.21" speed="4.39"/>
        <PET time="541.38" position="4.82,0.73" type="17" value="3.38" speed="14.95"/>
    </conflict>
    <conflict begin="535.20" end="548.50" ego="sumo343" foe="sumo340">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="536.00" position="6.24,1.11" type="10" value="3.54" speed="12.89"/>
        <PET time="543.98" position="5.25,-0.18" type="17" value="1.69" speed="8.57"/>
    </conflict>
    <conflict begin="538.60" end="551.10" ego="av342" foe="sumo341">
        <minTTC time="543.80" position="-0.25,-3.03" type="11" value="2.05" speed="7.48"/>
        <maxDRAC time="543.30" position="-0.25,-3.03" type="11" value="1.22" speed="7.90"/>
        <PET time="545.87" position="-0.25,-3.03" type="17" value="0.45" speed="7.28"/>
    </conflict>
    <conflict begin="535.20" end="548.50" ego="sumo340" foe="sumo343">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="536.00" position="6.24,1.11" type="11" value="3.54" speed="13.17"/>
        <PET time="543.98" position="5.25,-0.18" type="17" value="1.69" speed="11.70"/>
    </conflict>
    <conflict begin="538.60" end="552.40" ego="sumo341" foe="av342">
        <minTTC time="543.80" position="-0.25,-3.03" type="10" value="2.05" speed="4.80"/>
        <maxDRAC time="543.30" position="-0.25,-3.03" type="10" value="1.22" speed="3.93"/>
        <PET time="545.87" position="-0.25,-3.03" type="17" value="0.45" speed="10.73"/>
    </conflict>
    <conflict begin="546.00" end="556.60" ego="sumo345" foe="sumo348">
        <minTTC time="547.80" position="5.25,-0.18" type="11" value="4.88" speed="2.02"/>
        <maxDRAC time="548.50" position="6.24,1.11" type="10" value="3.20" speed="3.39"/>
        <PET time="553.68" position="6.24,1.11" type="17" value="2.67" speed="16.02"/>
    </conflict>
    <conflict begin="546.00" end="556.60" ego="sumo348" foe="sumo345">
        <minTTC time="547.80" position="5.25,-0.18" type="10" value="4.88" speed="14.29"/>
        <maxDRAC time="548.50" position="6.24,1.11" type="11" value="3.20" speed="11.14"/>
        <PET time="553.68" position="6.24,1.11" type="17" value="2.67" speed="6.59"/>
    </conflict>
    <conflict begin="546.00" end="558.50" ego="sumo347" foe="sumo348">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="546.10" position="1.75,-3.60" type="11" value="3.20" speed="12.70"/>
        <PET time="554.28" position="3.65,0.10" type="17" value="1.70" speed="13.09"/>
    </conflict>
    <conflict begin="546.00" end="558.50" ego="sumo348" foe="sumo347">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="546.10" position="1.75,-3.60" type="10" value="3.20" speed="15.13"/>
        <PET time="554.28" position="3.65,0.10" type="17" value="1.70" speed="7.39"/>
    </conflict>
    <conflict begin="547.90" end="561.20" ego="sumo349" foe="sumo348">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="547.90" position="3.03,-0.25" type="10" value="3.27" speed="14.43"/>
        <PET time="557.24" position="-1.10,-1.75" type="17" value="1.79" speed="8.01"/>
    </conflict>
    <conflict begin="547.90" end="563.90" ego="sumo348" foe="sumo349">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="547.90" position="3.03,-0.25" type="11" value="3.27" speed="13.84"/>
        <PET time="557.24" position="-1.10,-1.75" type="17" value="1.79" speed="12.99"/>
    </conflict>
    <conflict begin="558.20" end="570.00" ego="av351" foe="sumo352">
        <minTTC time="562.50" position="-0.25,-3.03" type="11" value="2.70" speed="8.30"/>
        <maxDRAC time="558.20" position="-1.75,1.12" type="10" value="1.84" speed="8.30"/>
        <PET time="565.30" position="-0.25,-3.03" type="17" value="0.93" speed="7.50"/>
    </conflict>
    <conflict begin="558.20" end="571.80" ego="sumo352" foe="av351">
        <minTTC time="562.50" position="-0.25,-3.03" type="10" value="2.70" speed="4.33"/>
        <maxDRAC time="558.20" position="-1.75,1.12" type="11" value="1.84" speed="9.71"/>
        <PET time="565.30" position="-0.25,-3.03" type="17" value="0.93" speed="11.47"/>
    </conflict>
    <conflict begin="561.30" end="571.80" ego="sumo356" foe="av351">
        <minTTC time="563.10" position="-2.19,-0.81" type="10" value="2.50" speed="13.52"/>
        <maxDRAC time="563.70" position="-4.85,-0.73" type="11" value="3.36" speed="12.67"/>
        <PET time="569.17" position="-4.85,-0.73" type="17" value="2.76" speed="7.25"/>
    </conflict>
    <conflict begin="562.20" end="574.30" ego="av354" foe="sumo353">
        <minTTC time="567.20" position="4.82,0.73" type="11" value="1.93" speed="7.62"/>
        <maxDRAC time="567.00" position="4.82,0.73" type="11" value="1.55" speed="7.98"/>
        <PET time="569.29" position="4.82,0.73" type="17" value="0.36" speed="8.30"/>
    </conflict>
    <conflict begin="561.30" end="576.20" ego="av351" foe="sumo356">
        <minTTC time="563.10" position="-2.19,-0.81" type="11" value="2.50" speed="8.17"/>
        <maxDRAC time="563.70" position="-4.85,-0.73" type="10" value="3.36" speed="7.15"/>
        <PET time="569.17" position="-4.85,-0.73" type="17" value="2.76" speed="8.30"/>
    </conflict>
    <conflict begin="563.40" end="578.60" ego="sumo356" foe="av355">
        <minTTC time="569.20" position="-0.73,4.82" type="10" value="2.23" speed="5.01"/>
        <maxDRAC time="563.60" position="-0.83,2.17" type="11" value="2.46" speed="13.09"/>
        <PET time="571.61" position="-0.73,4.82" type="17" value="0.71" speed="11.97"/>
    </conflict>
    <conflict begin="562.20" end="576.10" ego="sumo353" foe="av354">
        <minTTC time="567.20" position="4.82,0.73" type="10" value="1.93" speed="4.91"/>
        <maxDRAC time="567.00" position="4.82,0.73" type="10" value="1.55" speed="4.51"/>
        <PET time="569.29" position="4.82,0.73" type="17" value="0.36" speed="10.10"/>
    </conflict>
    <conflict begin="563.40" end="576.20" ego="av355" foe="sumo356">
        <minTTC time="569.20" position="-0.73,4.82" type="11" value="2.23" speed="5.46"/>
        <maxDRAC time="563.60" position="-0.83,2.17" type="10" value="2.46" speed="8.30"/>
        <PET time="571.61" position="-0.73,4.82" type="17" value="0.71" speed="8.30"/>
    </conflict>
    <conflict begin="569.00" end="581.50" ego="av359" foe="av357">
        <minTTC time="572.90" position="-6.27,-1.12" type="11" value="2.68" speed="8.28"/>
        <maxDRAC time="572.90" position="-6.27,-1.12" type="11" value="0.53" speed="8.28"/>
        <PET time="576.16" position="-6.27,-1.12" type="17" value="0.30" speed="6.80"/>
    </conflict>
    <conflict begin="577.90" end="592.00" ego="sumo370" foe="av363">
        <minTTC time="579.30" position="5.25,-0.18" type="10" value="2.74" speed="14.51"/>
        <maxDRAC time="579.20" position="5.25,-0.18" type="10" value="0.57" speed="14.42"/>
        <PET time="587.82" position="6.27,1.12" type="17" value="1.46" speed="6.67"/>
    </conflict>
    <conflict begin="569.00" end="583.60" ego="av357" foe="av359">
        <minTTC time="572.90" position="-6.27,-1.12" type="10" value="2.68" speed="8.30"/>
        <maxDRAC time="572.90" position="-6.27,-1.12" type="10" value="0.53" speed="8.30"/>
        <PET time="576.16" position="-6.27,-1.12" type="17" value="0.30" speed="8.30"/>
    </conflict>
    <conflict begin="582.30" end="594.70" ego="sumo374" foe="av365">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="584.60" position="-6.18,-1.75" type="11" value="3.19" speed="12.65"/>
        <PET time="590.62" position="-6.17,-1.75" type="17" value="1.41" speed="6.78"/>
    </conflict>
    <conflict begin="577.90" end="592.00" ego="av363" foe="sumo370">
        <minTTC time="579.30" position="5.25,-0.18" type="11" value="2.74" speed="6.91"/>
        <maxDRAC time="579.20" position="5.25,-0.18" type="11" value="0.57" speed="6.88"/>
        <PET time="587.82" position="6.27,1.12" type="17" value="1.46" speed="8.30"/>
    </conflict>
    <conflict begin="581.00" end="595.90" ego="av363" foe="av369">
        <minTTC time="584.40" position="6.18,5.25" type="10" value="3.17" speed="6.11"/>
        <maxDRAC time="584.10" position="6.18,5.25" type="10" value="0.64" speed="5.23"/>
        <PET time="588.11" position="6.18,5.25" type="17" value="1.19" speed="8.30"/>
    </conflict>
    <conflict begin="581.00" end="592.00" ego="av369" foe="av363">
        <minTTC time="584.40" position="6.18,5.25" type="11" value="3.17" speed="8.30"/>
        <maxDRAC time="584.10" position="6.18,5.25" type="11" value="0.64" speed="8.30"/>
        <PET time="588.11" position="6.18,5.25" type="17" value="1.19" speed="6.42"/>
    </conflict>
    <conflict begin="582.30" end="598.20" ego="sumo374" foe="av358">
        <minTTC time="590.20" position="0.10,-3.65" type="10" value="2.38" speed="3.44"/>
        <maxDRAC time="586.20" position="-3.62,-1.75" type="11" value="0.94" speed="5.45"/>
        <PET time="592.54" position="0.10,-3.65" type="17" value="0.33" speed="13.59"/>
    </conflict>
    <conflict begin="582.30" end="598.20" ego="av365" foe="sumo374">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="584.60" position="-6.18,-1.75" type="10" value="3.19" speed="3.58"/>
        <PET time="590.62" position="-6.17,-1.75" type="17" value="1.41" speed="8.30"/>
    </conflict>
    <conflict begin="582.90" end="601.40" ego="sumo374" foe="sumo373">
        <minTTC time="583.70" position="5.25,-2.65" type="10" value="3.82" speed="14.06"/>
        <maxDRAC time="584.50" position="4.35,-1.75" type="11" value="2.45" speed="13.10"/>
        <PET time="594.41" position="5.25,-2.65" type="17" value="1.25" speed="13.73"/>
    </conflict>
    <conflict begin="582.70" end="605.10" ego="sumo368" foe="sumo375">
        <minTTC time="587.20" position="5.25,0.85" type="11" value="10.74" speed="2.20"/>
        <maxDRAC time="587.40" position="6.15,1.75" type="10" value="0.50" speed="2.58"/>
        <PET time="600.68" position="1.75,0.85" type="17" value="1.48" speed="8.40"/>
    </conflict>
    <conflict begin="582.70" end="605.10" ego="sumo375" foe="sumo368">
        <minTTC time="587.20" position="5.25,0.85" type="10" value="10.74" speed="4.21"/>
        <maxDRAC time="587.40" position="6.15,1.75" type="11" value="0.50" speed="4.09"/>
        <PET time="600.68" position="1.75,0.85" type="17" value="1.48" speed="10.07"/>
    </conflict>
    <conflict begin="592.20" end="607.00" ego="av376" foe="sumo368">
        <minTTC time="598.80" position="0.25,3.03" type="11" value="2.09" speed="4.31"/>
        <maxDRAC time="598.90" position="0.25,3.03" type="11" value="0.98" speed="4.10"/>
        <PET time="601.75" position="0.25,3.03" type="17" value="0.41" speed="6.77"/>
    </conflict>
    <conflict begin="582.30" end="598.20" ego="av358" foe="sumo374">
        <minTTC time="590.20" position="0.10,-3.65" type="11" value="2.38" speed="2.18"/>
        <maxDRAC time="586.20" position="-3.62,-1.75" type="10" value="0.94" speed="2.10"/>
        <PET time="592.54" position="0.10,-3.65" type="17" value="0.33" speed="3.62"/>
    </conflict>
    <conflict begin="582.90" end="598.20" ego="sumo373" foe="sumo374">
        <minTTC time="583.70" position="5.25,-2.65" type="11" value="3.82" speed="12.56"/>
        <maxDRAC time="584.50" position="4.35,-1.75" type="10" value="2.45" speed="11.93"/>
        <PET time="594.41" position="5.25,-2.65" type="17" value="1.25" speed="7.24"/>
    </conflict>
    <conflict begin="582.90" end="605.10" ego="sumo373" foe="sumo375">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="583.20" position="6.15,1.75" type="10" value="2.08" speed="12.53"/>
        <PET time="597.42" position="6.15,1.75" type="17" value="1.48" speed="12.62"/>
    </conflict>
    <conflict begin="587.40" end="599.70" ego="av372" foe="sumo375">
        <minTTC time="597.10" position="5.25,0.85" type="11" value="2.17" speed="4.24"/>
        <maxDRAC time="588.70" position="6.17,1.75" type="10" value="1.20" speed="8.30"/>
        <PET time="598.86" position="5.25,0.85" type="17" value="0.16" speed="8.30"/>
    </conflict>
    <conflict begin="592.20" end="608.50" ego="sumo368" foe="av376">
        <minTTC time="598.80" position="0.25,3.03" type="10" value="2.09" speed="2.99"/>
        <maxDRAC time="598.90" position="0.25,3.03" type="10" value="0.98" speed="3.15"/>
        <PET time="601.75" position="0.25,3.03" type="17" value="0.41" speed="10.74"/>
    </conflict>
    <conflict begin="582.90" end="601.40" ego="sumo375" foe="sumo373">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="583.20" position="6.15,1.75" type="11" value="2.08" speed="14.03"/>
        <PET time="597.42" position="6.15,1.75" type="17" value="1.48" speed="6.44"/>
    </conflict>
    <conflict begin="587.40" end="599.70" ego="sumo375" foe="av372">
        <minTTC time="597.10" position="5.25,0.85" type="10" value="2.17" speed="3.35"/>
        <maxDRAC time="588.70" position="6.17,1.75" type="11" value="1.20" speed="5.26"/>
        <PET time="598.86" position="5.25,0.85" type="17" value="0.16" speed="8.44"/>
    </conflict>
    <conflict begin="594.90" end="614.90" ego="sumo381" foe="sumo380">
        <minTTC time="598.70" position="-4.35,1.75" type="11" value="2.76" speed="8.46"/>
        <maxDRAC time="595.10" position="-0.85,1.75" type="11" value="1.97" speed="15.17"/>
        <PET time="607.94" position="-5.25,2.65" type="17" value="1.49" speed="13.96"/>
    </conflict>
    <conflict begin="596.60" end="614.90" ego="av378" foe="sumo380">
        <minTTC time="597.10" position="-1.75,6.17" type="10" value="4.10" speed="8.30"/>
        <maxDRAC time="599.50" position="-5.25,6.18" type="10" value="2.42" speed="8.30"/>
        <PET time="607.20" position="-5.25,6.17" type="17" value="1.46" speed="8.30"/>
    </conflict>
    <conflict begin="605.00" end="617.10" ego="av384" foe="av383">
        <minTTC time="609.30" position="5.25,-6.18" type="11" value="2.41" speed="7.86"/>
        <maxDRAC time="609.30" position="5.25,-6.18" type="11" value="1.24" speed="7.86"/>
        <PET time="612.12" position="5.25,-6.17" type="17" value="0.14" speed="6.43"/>
    </conflict>
    <conflict begin="607.40" end="618.20" ego="sumo387" foe="av379">
        <minTTC time="609.60" position="-5.25,-0.85" type="10" value="2.89" speed="13.10"/>
        <maxDRAC time="609.70" position="-6.18,-1.75" type="11" value="3.37" speed="12.65"/>
        <PET time="614.62" position="-6.18,-1.75" type="17" value="1.94" speed="6.72"/>
    </conflict>
    <conflict begin="594.90" end="611.50" ego="sumo380" foe="sumo381">
        <minTTC time="598.70" position="-4.35,1.75" type="10" value="2.76" speed="8.51"/>
        <maxDRAC time="595.10" position="-0.85,1.75" type="10" value="1.97" speed="8.88"/>
        <PET time="607.94" position="-5.25,2.65" type="17" value="1.49" speed="7.34"/>
    </conflict>
    <conflict begin="596.60" end="610.80" ego="sumo380" foe="av378">
        <minTTC time="597.10" position="-1.75,6.17" type="11" value="4.10" speed="8.40"/>
        <maxDRAC time="599.50" position="-5.25,6.18" type="11" value="2.42" speed="9.46"/>
        <PET time="607.20" position="-5.25,6.17" type="17" value="1.46" speed="6.40"/>
    </conflict>
    <conflict begin="602.60" end="617.10" ego="sumo380" foe="av383">
        <minTTC time="607.60" position="-6.15,-5.25" type="10" value="2.29" speed="4.74"/>
        <maxDRAC time="607.60" position="-6.15,-5.25" type="10" value="1.13" speed="4.74"/>
        <PET time="609.93" position="-6.15,-5.25" type="17" value="0.08" speed="10.44"/>
    </conflict>
    <conflict begin="602.60" end="614.90" ego="av383" foe="sumo380">
        <minTTC time="607.60" position="-6.15,-5.25" type="11" value="2.29" speed="6.16"/>
        <maxDRAC time="607.60" position="-6.15,-5.25" type="11" value="1.13" speed="6.16"/>
        <PET time="609.93" position="-6.15,-5.25" type="17" value="0.08" speed="8.30"/>
    </conflict>
    <conflict begin="605.00" end="619.70" ego="av383" foe="av384">
        <minTTC time="609.30" position="5.25,-6.18" type="10" value="2.41" speed="6.58"/>
        <maxDRAC time="609.30" position="5.25,-6.18" type="10" value="1.24" speed="6.58"/>
        <PET time="612.12" position="5.25,-6.17" type="17" value="0.14" speed="8.30"/>
    </conflict>
    <conflict begin="607.40" end="622.20" ego="av379" foe="sumo387">
        <minTTC time="609.60" position="-5.25,-0.85" type="11" value="2.89" speed="4.56"/>
        <maxDRAC time="609.70" position="-6.18,-1.75" type="10" value="3.37" speed="4.52"/>
        <PET time="614.62" position="-6.18,-1.75" type="17" value="1.94" speed="8.30"/>
    </conflict>
    <conflict begin="617.40" end="630.50" ego="av391" foe="sumo392">
        <minTTC time="623.00" position="0.18,5.25" type="11" value="1.70" speed="8.30"/>
        <maxDRAC time="618.50" position="-1.12,6.27" type="10" value="2.45" speed="8.30"/>
        <PET time="625.50" position="0.18,5.25" type="17" value="1.17" speed="8.28"/>
    </conflict>
    <conflict begin="617.40" end="632.00" ego="sumo392" foe="av391">
        <minTTC time="623.00" position="0.18,5.25" type="10" value="1.70" speed="4.19"/>
        <maxDRAC time="618.50" position="-1.12,6.27" type="11" value="2.45" speed="11.19"/>
        <PET time="625.50" position="0.18,5.25" type="17" value="1.17" speed="9.67"/>
    </conflict>
    <conflict begin="619.00" end="632.90" ego="sumo394" foe="av393">
        <minTTC time="619.00" position="0.10,-3.65" type="10" value="6.91" speed="11.65"/>
        <maxDRAC time="619.10" position="-3.62,-1.75" type="11" value="2.23" speed="11.25"/>
        <PET time="628.07" position="0.10,-3.65" type="17" value="1.11" speed="11.58"/>
    </conflict>
    <conflict begin="619.00" end="632.90" ego="av393" foe="sumo394">
        <minTTC time="619.00" position="0.10,-3.65" type="11" value="6.91" speed="8.30"/>
        <maxDRAC time="619.10" position="-3.62,-1.75" type="10" value="2.23" speed="8.30"/>
        <PET time="628.07" position="0.10,-3.65" type="17" value="1.11" speed="7.15"/>
    </conflict>
    <conflict begin="619.00" end="638.00" ego="av393" foe="sumo396">
        <minTTC time="628.90" position="-4.85,-0.73" type="12" value="3.92" speed="7.15"/>
        <maxDRAC time="619.10" position="-4.85,-0.73" type="10" value="1.65" speed="8.30"/>
        <PET time="630.76" position="-4.85,-0.73" type="17" value="1.45" speed="8.30"/>
    </conflict>
    <conflict begin="619.00" end="634.70" ego="sumo396" foe="av393">
        <minTTC time="628.90" position="-4.85,-0.73" type="13" value="3.92" speed="1.35"/>
        <maxDRAC time="619.10" position="-4.85,-0.73" type="11" value="1.65" speed="11.46"/>
        <PET time="630.76" position="-4.85,-0.73" type="17" value="1.45" speed="6.91"/>
    </conflict>
    <conflict begin="625.80" end="641.70" ego="sumo395" foe="av401">
        <minTTC time="628.40" position="5.25,-6.15" type="10" value="3.98" speed="5.84"/>
        <maxDRAC time="631.20" position="5.25,-6.15" type="10" value="1.73" speed="3.09"/>
        <PET time="634.36" position="5.25,-6.15" type="17" value="0.01" speed="11.47"/>
    </conflict>
    <conflict begin="625.80" end="640.60" ego="sumo402" foe="av401">
        <minTTC time="631.00" position="6.17,1.75" type="11" value="6.53" speed="0.68"/>
        <maxDRAC time="625.80" position="6.18,1.75" type="11" value="1.48" speed="7.33"/>
        <PET time="635.42" position="5.25,0.85" type="17" value="1.22" speed="10.61"/>
    </conflict>
    <conflict begin="624.20" end="647.70" ego="sumo400" foe="av399">
        <minTTC time="636.00" position="-4.82,-0.73" type="10" value="2.38" speed="4.68"/>
        <maxDRAC time="624.20" position="-2.17,-0.83" type="11" value="0.76" speed="8.11"/>
        <PET time="638.58" position="-4.82,-0.73" type="17" value="0.61" speed="12.10"/>
    </conflict>
    <conflict begin="639.10" end="649.90" ego="sumo414" foe="sumo404">
        <minTTC time="641.30" position="-0.81,2.19" type="10" value="3.33" speed="13.50"/>
        <maxDRAC time="641.60" position="-0.73,4.82" type="11" value="3.22" speed="12.15"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="636.20" end="652.30" ego="sumo408" foe="sumo411">
        <minTTC time="640.80" position="4.35,-5.25" type="11" value="2.45" speed="4.36"/>
        <maxDRAC time="640.90" position="5.25,-6.15" type="10" value="2.20" speed="4.59"/>
        <PET time="644.70" position="5.25,-6.15" type="17" value="1.37" speed="12.88"/>
    </conflict>
    <conflict begin="625.80" end="639.40" ego="av401" foe="sumo395">
        <minTTC time="628.40" position="5.25,-6.15" type="11" value="3.98" speed="8.30"/>
        <maxDRAC time="631.20" position="5.25,-6.15" type="11" value="1.73" speed="7.08"/>
        <PET time="634.36" position="5.25,-6.15" type="17" value="0.01" speed="7.52"/>
    </conflict>
    <conflict begin="625.80" end="640.60" ego="av401" foe="sumo402">
        <minTTC time="631.00" position="6.17,1.75" type="10" value="6.53" speed="8.10"/>
        <maxDRAC time="625.80" position="6.18,1.75" type="10" value="1.48" speed="8.30"/>
        <PET time="635.42" position="5.25,0.85" type="17" value="1.22" speed="8.29"/>
    </conflict>
    <conflict begin="635.80" end="655.20" ego="sumo409" foe="av406">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="637.60" position="1.75,4.33" type="11" value="2.67" speed="14.26"/>
        <PET time="648.26" position="2.65,5.25" type="17" value="1.18" speed="8.14"/>
    </conflict>
    <conflict begin="639.10" end="655.20" ego="sumo414" foe="av406">
        <minTTC time="639.30" position="0.18,5.25" type="10" value="3.81" speed="13.81"/>
        <maxDRAC time="641.80" position="-1.12,6.27" type="11" value="3.44" speed="11.25"/>
        <PET time="650.98" position="-1.12,6.27" type="17" value="1.47" speed="6.74"/>
    </conflict>
    <conflict begin="635.80" end="652.10" ego="av406" foe="sumo409">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="637.60" position="1.75,4.33" type="10" value="2.67" speed="8.30"/>
        <PET time="648.26" position="2.65,5.25" type="17" value="1.18" speed="7.91"/>
    </conflict>
    <conflict begin="636.20" end="652.30" ego="av406" foe="sumo411">
        <minTTC time="640.80" position="5.25,4.32" type="10" value="2.91" speed="6.05"/>
        <maxDRAC time="636.30" position="5.25,4.33" type="10" value="1.64" speed="8.30"/>
        <PET time="647.43" position="6.15,5.25" type="17" value="0.17" speed="6.75"/>
    </conflict>
    <conflict begin="636.20" end="655.20" ego="sumo411" foe="av406">
        <minTTC time="640.80" position="5.25,4.32" type="11" value="2.91" speed="7.11"/>
        <maxDRAC time="636.30" position="5.25,4.33" type="11" value="1.64" speed="14.84"/>
        <PET time="647.43" position="6.15,5.25" type="17" value="0.17" speed="12.07"/>
    </conflict>
    <conflict begin="636.20" end="648.40" ego="sumo411" foe="sumo408">
        <minTTC time="640.80" position="4.35,-5.25" type="10" value="2.45" speed="7.11"/>
        <maxDRAC time="640.90" position="5.25,-6.15" type="11" value="2.20" speed="6.66"/>
        <PET time="644.70" position="5.25,-6.15" type="17" value="1.37" speed="6.73"/>
    </conflict>
    <conflict begin="624.20" end="643.30" ego="av399" foe="sumo400">
        <minTTC time="636.00" position="-4.82,-0.73" type="11" value="2.38" speed="1.65"/>
        <maxDRAC time="624.20" position="-2.17,-0.83" type="10" value="0.76" speed="8.30"/>
        <PET time="638.58" position="-4.82,-0.73" type="17" value="0.61" speed="6.72"/>
    </conflict>
    <conflict begin="639.10" end="655.20" ego="av406" foe="sumo414">
        <minTTC time="639.30" position="0.18,5.25" type="11" value="3.81" speed="8.28"/>
        <maxDRAC time="641.80" position="-1.12,6.27" type="10" value="3.44" speed="5.67"/>
        <PET time="650.98" position="-1.12,6.27" type="17" value="1.47" speed="8.30"/>
    </conflict>
    <conflict begin="639.10" end="656.90" ego="sumo404" foe="sumo414">
        <minTTC time="641.30" position="-0.81,2.19" type="11" value="3.33" speed="2.79"/>
        <maxDRAC time="641.60" position="-0.73,4.82" type="10" value="3.22" speed="3.39"/>
        <PET time="651.30" position="-0.73,4.82" type="17" value="6.83" speed="8.28"/>
    </conflict>
    <conflict begin="644.40" end="662.40" ego="av412" foe="sumo417">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="644.50" position="-1.75,6.17" type="10" value="1.91" speed="8.30"/>
        <PET time="657.25" position="-0.85,5.25" type="17" value="1.16" speed="8.29"/>
    </conflict>
    <conflict begin="644.40" end="663.50" ego="sumo417" foe="av412">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="644.50" position="-1.75,6.17" type="11" value="1.91" speed="12.92"/>
        <PET time="657.25" position="-0.85,5.25" type="17" value="1.16" speed="10.57"/>
    </conflict>
    <conflict begin="667.40" end="677.40" ego="sumo428" foe="sumo422">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="669.20" position="-2.65,-1.75" type="11" value="3.25" speed="14.12"/>
        <PET time="675.10" position="-2.65,-1.75" type="17" value="3.17" speed="7.89"/>
    </conflict>
    <conflict begin="667.40" end="677.90" ego="sumo428" foe="sumo423">
        <minTTC time="669.00" position="-5.25,-0.85" type="10" value="7.55" speed="15.02"/>
        <maxDRAC time="670.10" position="-6.15,-1.75" type="11" value="3.06" speed="10.07"/>
        <PET time="674.42" position="-6.15,-1.75" type="17" value="1.91" speed="6.95"/>
    </conflict>
    <conflict begin="666.40" end="679.10" ego="sumo425" foe="av421">
        <minTTC time="668.90" position="5.25,4.35" type="10" value="4.34" speed="12.54"/>
        <maxDRAC time="669.00" position="6.18,5.25" type="11" value="3.19" speed="12.11"/>
        <PET time="675.51" position="6.18,5.25" type="17" value="1.51" speed="6.49"/>
    </conflict>
    <conflict begin="667.40" end="681.90" ego="sumo422" foe="sumo428">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="669.20" position="-2.65,-1.75" type="10" value="3.25" speed="3.22"/>
        <PET time="675.10" position="-2.65,-1.75" type="17" value="3.17" speed="12.58"/>
    </conflict>
    <conflict begin="667.40" end="681.90" ego="sumo423" foe="sumo428">
        <minTTC time="669.00" position="-5.25,-0.85" type="11" value="7.55" speed="1.51"/>
        <maxDRAC time="670.10" position="-6.15,-1.75" type="10" value="3.06" speed="3.76"/>
        <PET time="674.42" position="-6.15,-1.75" type="17" value="1.91" speed="13.51"/>
    </conflict>
    <conflict begin="666.40" end="683.10" ego="av421" foe="sumo425">
        <minTTC time="668.90" position="5.25,4.35" type="11" value="4.34" speed="8.30"/>
        <maxDRAC time="669.00" position="6.18,5.25" type="10" value="3.19" speed="8.30"/>
        <PET time="675.51" position="6.18,5.25" type="17" value="1.51" speed="8.30"/>
    </conflict>
    <conflict begin="674.20" end="687.90" ego="av430" foe="av429">
        <minTTC time="678.90" position="-4.28,0.45" type="11" value="2.96" speed="8.28"/>
        <maxDRAC time="678.90" position="-4.28,0.45" type="11" value="0.33" speed="8.28"/>
        <PET time="682.63" position="-4.28,0.45" type="17" value="0.58" speed="8.30"/>
    </conflict>
    <conflict begin="674.20" end="688.50" ego="av429" foe="av430">
        <minTTC time="678.90" position="-4.28,0.45" type="10" value="2.96" speed="8.30"/>
        <maxDRAC time="678.90" position="-4.28,0.45" type="10" value="0.33" speed="8.30"/>
        <PET time="682.63" position="-4.28,0.45" type="17" value="0.58" speed="8.30"/>
    </conflict>
    <conflict begin="680.30" end="688.50" ego="sumo437" foe="av430">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="681.80" position="-1.75,1.12" type="11" value="3.30" speed="15.16"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="680.30" end="693.60" ego="sumo437" foe="av432">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="681.70" position="-1.75,6.18" type="11" value="3.62" speed="15.61"/>
        <PET time="689.56" position="-1.75,6.17" type="17" value="1.45" speed="6.89"/>
    </conflict>
    <conflict begin="685.40" end="698.30" ego="av436" foe="av435">
        <minTTC time="689.80" position="-6.18,-5.25" type="11" value="2.23" speed="8.10"/>
        <maxDRAC time="689.80" position="-6.18,-5.25" type="11" value="1.57" speed="8.10"/>
        <PET time="693.37" position="-6.17,-5.25" type="17" value="0.16" speed="5.63"/>
    </conflict>
    <conflict begin="686.20" end="699.40" ego="av438" foe="sumo434">
        <minTTC time="691.00" position="5.25,0.85" type="11" value="2.62" speed="8.30"/>
        <maxDRAC time="690.70" position="5.25,0.85" type="11" value="0.97" speed="8.30"/>
        <PET time="693.62" position="5.25,0.85" type="17" value="0.76" speed="8.30"/>
    </conflict>
    <conflict begin="684.60" end="699.40" ego="av435" foe="sumo434">
        <minTTC time="684.80" position="-5.25,2.65" type="11" value="6.80" speed="8.30"/>
        <maxDRAC time="685.60" position="-4.32,1.75" type="10" value="0.66" speed="8.30"/>
        <PET time="693.47" position="-4.33,1.75" type="17" value="1.11" speed="8.30"/>
    </conflict>
    <conflict begin="680.30" end="695.10" ego="av430" foe="sumo437">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="681.80" position="-1.75,1.12" type="10" value="3.30" speed="7.32"/>
        <PET time="690.53" position="-1.75,1.12" type="17" value="7.79" speed="8.30"/>
    </conflict>
    <conflict begin="683.60" end="702.10" ego="sumo434" foe="sumo439">
        <minTTC time="692.50" position="-1.75,2.65" type="10" value="9.04" speed="4.62"/>
        <maxDRAC time="683.80" position="-1.75,2.65" type="10" value="2.10" speed="3.62"/>
        <PET time="695.21" position="-1.75,2.65" type="17" value="1.27" speed="11.52"/>
    </conflict>
    <conflict begin="684.60" end="698.30" ego="sumo434" foe="av435">
        <minTTC time="684.80" position="-5.25,2.65" type="10" value="6.80" speed="4.09"/>
        <maxDRAC time="685.60" position="-4.32,1.75" type="11" value="0.66" speed="4.87"/>
        <PET time="693.47" position="-4.33,1.75" type="17" value="1.11" speed="8.15"/>
    </conflict>
    <conflict begin="686.20" end="699.40" ego="sumo434" foe="av438">
        <minTTC time="691.00" position="5.25,0.85" type="10" value="2.62" speed="3.17"/>
        <maxDRAC time="690.70" position="5.25,0.85" type="10" value="0.97" speed="2.57"/>
        <PET time="693.62" position="5.25,0.85" type="17" value="0.76" speed="8.15"/>
    </conflict>
    <conflict begin="685.40" end="702.10" ego="av436" foe="sumo439">
        <minTTC time="693.10" position="-1.75,-4.32" type="10" value="10.58" speed="6.03"/>
        <maxDRAC time="689.80" position="-2.65,-5.25" type="11" value="1.44" speed="8.10"/>
        <PET time="697.20" position="-2.65,-5.25" type="17" value="0.12" speed="6.92"/>
    </conflict>
    <conflict begin="685.40" end="704.40" ego="av435" foe="av436">
        <minTTC time="689.80" position="-6.18,-5.25" type="10" value="2.23" speed="8.30"/>
        <maxDRAC time="689.80" position="-6.18,-5.25" type="10" value="1.57" speed="8.30"/>
        <PET time="693.37" position="-6.17,-5.25" type="17" value="0.16" speed="8.30"/>
    </conflict>
    <conflict begin="680.30" end="697.10" ego="av432" foe="sumo437">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="681.70" position="-1.75,6.18" type="10" value="3.62" speed="8.30"/>
        <PET time="689.56" position="-1.75,6.17" type="17" value="1.45" speed="8.30"/>
    </conflict>
    <conflict begin="683.60" end="699.40" ego="sumo439" foe="sumo434">
        <minTTC time="692.50" position="-1.75,2.65" type="11" value="9.04" speed="0.88"/>
        <maxDRAC time="683.80" position="-1.75,2.65" type="11" value="2.10" speed="15.30"/>
        <PET time="695.21" position="-1.75,2.65" type="17" value="1.27" speed="7.62"/>
    </conflict>
    <conflict begin="685.40" end="704.40" ego="sumo439" foe="av436">
        <minTTC time="693.10" position="-1.75,-4.32" type="11" value="10.58" speed="1.35"/>
        <maxDRAC time="689.80" position="-2.65,-5.25" type="10" value="1.44" speed="3.96"/>
        <PET time="697.20" position="-2.65,-5.25" type="17" value="0.12" speed="11.62"/>
    </conflict>
    <conflict begin="693.40" end="708.10" ego="sumo440" foe="av441">
        <minTTC time="697.90" position="-3.65,-0.10" type="10" value="2.58" speed="3.40"/>
        <maxDRAC time="697.90" position="-3.65,-0.10" type="10" value="1.01" speed="3.40"/>
        <PET time="701.46" position="-3.65,-0.10" type="17" value="1.44" speed="11.83"/>
    </conflict>
    <conflict begin="695.90" end="710.40" ego="sumo440" foe="sumo447">
        <minTTC time="697.90" position="-0.25,-3.03" type="10" value="2.11" speed="3.40"/>
        <maxDRAC time="698.00" position="-0.25,-3.03" type="10" value="3.21" speed="3.54"/>
        <PET time="706.72" position="-0.25,-3.03" type="17" value="6.38" speed="13.77"/>
    </conflict>
    <conflict begin="693.40" end="706.00" ego="av441" foe="sumo440">
        <minTTC time="697.90" position="-3.65,-0.10" type="11" value="2.58" speed="7.81"/>
        <maxDRAC time="697.90" position="-3.65,-0.10" type="11" value="1.01" speed="7.81"/>
        <PET time="701.46" position="-3.65,-0.10" type="17" value="1.44" speed="7.45"/>
    </conflict>
    <conflict begin="699.00" end="716.80" ego="sumo444" foe="av445">
        <minTTC time="699.40" position="4.28,-0.45" type="11" value="5.45" speed="5.52"/>
        <maxDRAC time="703.80" position="5.25,-1.87" type="10" value="1.55" speed="4.26"/>
        <PET time="710.17" position="5.25,-1.87" type="17" value="0.78" speed="12.65"/>
    </conflict>
    <conflict begin="695.90" end="706.00" ego="sumo447" foe="sumo440">
        <minTTC time="697.90" position="-0.25,-3.03" type="11" value="2.11" speed="13.85"/>
        <maxDRAC time="698.00" position="-0.25,-3.03" type="11" value="3.21" speed="13.40"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="699.00" end="714.40" ego="av445" foe="sumo444">
        <minTTC time="699.40" position="4.28,-0.45" type="10" value="5.45" speed="8.30"/>
        <maxDRAC time="703.80" position="5.25,-1.87" type="11" value="1.55" speed="7.75"/>
        <PET time="710.17" position="5.25,-1.87" type="17" value="0.78" speed="8.22"/>
    </conflict>
    <conflict begin="709.40" end="721.00" ego="av452" foe="sumo448">
        <minTTC time="714.30" position="-5.25,1.87" type="11" value="2.19" speed="8.30"/>
        <maxDRAC time="713.70" position="-5.25,1.87" type="11" value="1.03" speed="8.30"/>
        <PET time="716.49" position="-5.25,1.87" type="17" value="0.50" speed="8.30"/>
    </conflict>
    <conflict begin="709.40" end="723.10" ego="sumo448" foe="av452">
        <minTTC time="714.30" position="-5.25,1.87" type="10" value="2.19" speed="5.40"/>
        <maxDRAC time="713.70" position="-5.25,1.87" type="10" value="1.03" speed="4.12"/>
        <PET time="716.49" position="-5.25,1.87" type="17" value="0.50" speed="11.06"/>
    </conflict>
    <conflict begin="711.00" end="724.70" ego="sumo451" foe="av456">
        <minTTC time="713.60" position="6.15,5.25" type="10" value="3.98" speed="4.39"/>
        <maxDRAC time="713.30" position="6.15,5.25" type="10" value="0.50" speed="3.72"/>
        <PET time="717.58" position="6.15,5.25" type="17" value="1.46" speed="11.44"/>
    </conflict>
    <conflict begin="711.00" end="724.70" ego="sumo455" foe="av456">
        <minTTC time="714.40" position="5.25,4.32" type="11" value="3.69" speed="4.89"/>
        <maxDRAC time="711.00" position="5.25,4.32" type="11" value="0.21" speed="4.86"/>
        <PET time="719.50" position="5.25,4.32" type="17" value="1.16" speed="8.46"/>
    </conflict>
    <conflict begin="711.00" end="724.70" ego="sumo450" foe="av456">
        <minTTC time="714.30" position="1.75,4.32" type="11" value="4.21" speed="4.13"/>
        <maxDRAC time="714.30" position="1.75,4.32" type="11" value="0.10" speed="4.13"/>
        <PET time="719.93" position="1.75,4.33" type="17" value="1.18" speed="6.84"/>
    </conflict>
    <conflict begin="715.40" end="729.10" ego="sumo450" foe="av457">
        <minTTC time="719.10" position="2.65,5.25" type="10" value="3.30" speed="2.81"/>
        <maxDRAC time="718.20" position="1.75,4.32" type="11" value="1.55" speed="5.05"/>
        <PET time="722.40" position="2.65,5.25" type="17" value="1.26" speed="10.84"/>
    </conflict>
    <conflict begin="721.80" end="734.00" ego="av462" foe="av461">
        <minTTC time="726.50" position="-1.90,-5.25" type="11" value="2.47" speed="8.06"/>
        <maxDRAC time="727.50" position="-0.45,-4.28" type="10" value="3.30" speed="5.78"/>
        <PET time="731.03" position="-1.90,-5.25" type="17" value="2.15" speed="8.21"/>
    </conflict>
    <conflict begin="711.00" end="724.70" ego="av456" foe="sumo450">
        <minTTC time="714.30" position="1.75,4.32" type="10" value="4.21" speed="8.30"/>
        <maxDRAC time="714.30" position="1.75,4.32" type="10" value="0.10" speed="8.30"/>
        <PET time="719.93" position="1.75,4.33" type="17" value="1.18" speed="8.30"/>
    </conflict>
    <conflict begin="711.00" end="721.20" ego="av456" foe="sumo451">
        <minTTC time="713.60" position="6.15,5.25" type="11" value="3.98" speed="8.30"/>
        <maxDRAC time="713.30" position="6.15,5.25" type="11" value="0.50" speed="8.30"/>
        <PET time="717.58" position="6.15,5.25" type="17" value="1.46" speed="8.30"/>
    </conflict>
    <conflict begin="711.00" end="724.70" ego="av456" foe="sumo455">
        <minTTC time="714.40" position="5.25,4.32" type="10" value="3.69" speed="8.30"/>
        <maxDRAC time="711.00" position="5.25,4.32" type="10" value="0.21" speed="8.30"/>
        <PET time="719.50" position="5.25,4.32" type="17" value="1.16" speed="8.30"/>
    </conflict>
    <conflict begin="715.40" end="726.20" ego="av457" foe="sumo450">
        <minTTC time="719.10" position="2.65,5.25" type="11" value="3.30" speed="8.30"/>
        <maxDRAC time="718.20" position="1.75,4.32" type="10" value="1.55" speed="8.30"/>
        <PET time="722.40" position="2.65,5.25" type="17" value="1.26" speed="8.30"/>
    </conflict>
    <conflict begin="721.80" end="737.70" ego="av461" foe="av462">
        <minTTC time="726.50" position="-1.90,-5.25" type="10" value="2.47" speed="5.75"/>
        <maxDRAC time="727.50" position="-0.45,-4.28" type="11" value="3.30" speed="7.14"/>
        <PET time="731.03" position="-1.90,-5.25" type="17" value="2.15" speed="8.30"/>
    </conflict>
    <conflict begin="722.60" end="738.50" ego="sumo464" foe="av463">
        <minTTC time="728.80" position="0.18,5.25" type="12" value="1.41" speed="4.37"/>
        <maxDRAC time="723.60" position="-1.12,6.27" type="11" value="2.92" speed="13.99"/>
        <PET time="731.97" position="0.18,5.25" type="17" value="2.00" speed="12.42"/>
    </conflict>
    <conflict begin="723.70" end="738.50" ego="sumo466" foe="av463">
        <minTTC time="729.00" position="-1.12,6.27" type="11" value="2.38" speed="4.78"/>
        <maxDRAC time="724.20" position="-1.12,6.27" type="11" value="2.15" speed="14.27"/>
        <PET time="734.35" position="-1.12,6.27" type="17" value="1.46" speed="6.55"/>
    </conflict>
    <conflict begin="727.00" end="742.60" ego="sumo466" foe="av465">
        <minTTC time="733.70" position="0.18,5.25" type="10" value="2.98" speed="2.88"/>
        <maxDRAC time="729.80" position="-1.12,6.27" type="11" value="1.31" speed="4.83"/>
        <PET time="735.90" position="0.18,5.25" type="17" value="0.27" speed="9.55"/>
    </conflict>
    <conflict begin="722.60" end="736.20" ego="av463" foe="sumo464">
        <minTTC time="728.80" position="0.18,5.25" type="13" value="1.41" speed="7.12"/>
        <maxDRAC time="723.60" position="-1.12,6.27" type="10" value="2.92" speed="8.30"/>
        <PET time="731.97" position="0.18,5.25" type="17" value="2.00" speed="7.89"/>
    </conflict>
    <conflict begin="723.70" end="738.50" ego="av463" foe="sumo466">
        <minTTC time="729.00" position="-1.12,6.27" type="10" value="2.38" speed="6.69"/>
        <maxDRAC time="724.20" position="-1.12,6.27" type="10" value="2.15" speed="8.30"/>
        <PET time="734.35" position="-1.12,6.27" type="17" value="1.46" speed="8.30"/>
    </conflict>
    <conflict begin="727.00" end="741.80" ego="av465" foe="sumo466">
        <minTTC time="733.70" position="0.18,5.25" type="11" value="2.98" speed="3.44"/>
        <maxDRAC time="729.80" position="-1.12,6.27" type="10" value="1.31" speed="8.30"/>
        <PET time="735.90" position="0.18,5.25" type="17" value="0.27" speed="7.24"/>
    </conflict>
    <conflict begin="740.90" end="752.90" ego="sumo474" foe="sumo472">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="740.90" position="-5.25,-0.85" type="10" value="2.48" speed="13.80"/>
        <PET time="748.89" position="-6.15,-1.75" type="17" value="1.41" speed="6.63"/>
    </conflict>
    <conflict begin="741.40" end="752.90" ego="av470" foe="sumo472">
        <minTTC time="746.80" position="-6.15,-5.25" type="11" value="1.20" speed="8.15"/>
        <maxDRAC time="741.40" position="-5.25,-4.32" type="10" value="1.57" speed="8.30"/>
        <PET time="747.99" position="-6.15,-5.25" type="17" value="0.12" speed="8.16"/>
    </conflict>
    <conflict begin="742.10" end="755.10" ego="sumo475" foe="av470">
        <minTTC time="744.10" position="1.12,-6.27" type="11" value="2.96" speed="10.22"/>
        <maxDRAC time="745.70" position="1.12,-6.27" type="11" value="3.02" speed="9.63"/>
        <PET time="751.54" position="1.12,-6.27" type="17" value="2.06" speed="6.62"/>
    </conflict>
    <conflict begin="742.10" end="756.50" ego="sumo475" foe="sumo474">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="743.00" position="-3.60,-1.75" type="10" value="3.32" speed="12.36"/>
        <PET time="752.13" position="0.10,-3.65" type="17" value="1.63" speed="7.45"/>
    </conflict>
    <conflict begin="746.00" end="756.50" ego="sumo477" foe="sumo474">
        <minTTC time="748.20" position="-1.10,-1.75" type="10" value="2.72" speed="13.49"/>
        <maxDRAC time="748.30" position="3.03,-0.25" type="11" value="3.13" speed="13.13"/>
        <PET time="754.33" position="3.03,-0.25" type="17" value="3.50" speed="7.55"/>
    </conflict>
    <conflict begin="740.90" end="756.50" ego="sumo472" foe="sumo474">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="740.90" position="-5.25,-0.85" type="11" value="2.48" speed="11.27"/>
        <PET time="748.89" position="-6.15,-1.75" type="17" value="1.41" speed="13.55"/>
    </conflict>
    <conflict begin="741.40" end="755.10" ego="sumo472" foe="av470">
        <minTTC time="746.80" position="-6.15,-5.25" type="10" value="1.20" speed="7.16"/>
        <maxDRAC time="741.40" position="-5.25,-4.32" type="11" value="1.57" speed="9.04"/>
        <PET time="747.99" position="-6.15,-5.25" type="17" value="0.12" speed="11.10"/>
    </conflict>
    <conflict begin="743.00" end="751.20" ego="av473" foe="sumo474">
        <minTTC time="749.00" position="-5.25,-0.85" type="13" value="1.42" speed="8.30"/>
        <maxDRAC time="743.10" position="-6.18,-1.75" type="10" value="2.50" speed="8.30"/>
        <PET time="750.42" position="-5.25,-0.85" type="17" value="0.29" speed="8.30"/>
    </conflict>
    <conflict begin="742.10" end="756.50" ego="sumo474" foe="sumo475">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="743.00" position="-3.60,-1.75" type="11" value="3.32" speed="13.44"/>
        <PET time="752.13" position="0.10,-3.65" type="17" value="1.63" speed="12.55"/>
    </conflict>
    <conflict begin="743.00" end="751.20" ego="sumo474" foe="av473">
        <minTTC time="749.00" position="-5.25,-0.85" type="12" value="1.42" speed="4.46"/>
        <maxDRAC time="743.10" position="-6.18,-1.75" type="11" value="2.50" speed="12.99"/>
        <PET time="750.42" position="-5.25,-0.85" type="17" value="0.29" speed="8.46"/>
    </conflict>
    <conflict begin="746.00" end="760.90" ego="sumo474" foe="sumo477">
        <minTTC time="748.20" position="-1.10,-1.75" type="11" value="2.72" speed="2.78"/>
        <maxDRAC time="748.30" position="3.03,-0.25" type="10" value="3.13" speed="2.97"/>
        <PET time="754.33" position="3.03,-0.25" type="17" value="3.50" speed="13.72"/>
    </conflict>
    <conflict begin="742.10" end="755.10" ego="av470" foe="sumo475">
        <minTTC time="744.10" position="1.12,-6.27" type="10" value="2.96" speed="8.30"/>
        <maxDRAC time="745.70" position="1.12,-6.27" type="10" value="3.02" speed="8.30"/>
        <PET time="751.54" position="1.12,-6.27" type="17" value="2.06" speed="8.30"/>
    </conflict>
    <conflict begin="752.20" end="764.10" ego="av479" foe="sumo478">
        <minTTC time="757.80" position="2.65,5.25" type="11" value="1.42" speed="8.26"/>
        <maxDRAC time="756.80" position="2.65,5.25" type="11" value="1.23" speed="8.17"/>
        <PET time="759.23" position="2.65,5.25" type="17" value="0.20" speed="8.29"/>
    </conflict>
    <conflict begin="752.20" end="765.90" ego="sumo478" foe="av479">
        <minTTC time="757.80" position="2.65,5.25" type="10" value="1.42" speed="6.68"/>
        <maxDRAC time="756.80" position="2.65,5.25" type="10" value="1.23" speed="4.85"/>
        <PET time="759.23" position="2.65,5.25" type="17" value="0.20" speed="10.77"/>
    </conflict>
    <conflict begin="752.60" end="765.90" ego="av479" foe="av480">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <PET time="760.85" position="5.25,4.32" type="17" value="1.28" speed="8.30"/>
    </conflict>
    <conflict begin="752.60" end="765.90" ego="av480" foe="av479">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <PET time="760.85" position="5.25,4.32" type="17" value="1.28" speed="8.13"/>
    </conflict>
    <conflict begin="752.60" end="766.80" ego="av480" foe="av481">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <PET time="761.18" position="4.32,-5.25" type="17" value="1.05" speed="8.28"/>
    </conflict>
    <conflict begin="752.60" end="766.80" ego="av481" foe="av480">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <PET time="761.18" position="4.32,-5.25" type="17" value="1.05" speed="8.04"/>
    </conflict>
    <conflict begin="765.80" end="778.30" ego="sumo487" foe="sumo485">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="766.20" position="4.35,-1.75" type="10" value="2.13" speed="14.70"/>
        <PET time="774.60" position="5.25,-2.65" type="17" value="1.30" speed="7.37"/>
    </conflict>
    <conflict begin="765.80" end="782.00" ego="sumo487" foe="av483">
        <minTTC time="773.60" position="4.31,-0.46" type="10" value="2.37" speed="3.55"/>
        <maxDRAC time="767.60" position="5.25,-1.90" type="11" value="2.97" speed="14.27"/>
        <PET time="775.94" position="4.31,-0.46" type="17" value="0.16" speed="9.53"/>
    </conflict>
    <conflict begin="767.00" end="781.60" ego="sumo487" foe="sumo486">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="767.60" position="5.25,-2.65" type="11" value="3.21" speed="14.27"/>
        <PET time="777.99" position="4.35,-1.75" type="17" value="2.32" speed="13.68"/>
    </conflict>
    <conflict begin="767.00" end="781.60" ego="sumo486" foe="sumo487">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="767.60" position="5.25,-2.65" type="10" value="3.21" speed="12.01"/>
        <PET time="777.99" position="4.35,-1.75" type="17" value="2.32" speed="7.26"/>
    </conflict>
    <conflict begin="765.80" end="781.60" ego="sumo485" foe="sumo487">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="766.20" position="4.35,-1.75" type="11" value="2.13" speed="12.13"/>
        <PET time="774.60" position="5.25,-2.65" type="17" value="1.30" speed="12.61"/>
    </conflict>
    <conflict begin="768.30" end="782.90" ego="sumo485" foe="sumo488">
        <minTTC time="770.60" position="1.75,-2.65" type="10" value="2.08" speed="3.95"/>
        <maxDRAC time="770.70" position="1.75,-2.65" type="10" value="3.03" speed="4.18"/>
        <PET time="779.73" position="1.75,-2.65" type="17" value="6.82" speed="12.50"/>
    </conflict>
    <conflict begin="765.80" end="781.60" ego="av483" foe="sumo487">
        <minTTC time="773.60" position="4.31,-0.46" type="11" value="2.37" speed="3.24"/>
        <maxDRAC time="767.60" position="5.25,-1.90" type="10" value="2.97" speed="8.30"/>
        <PET time="775.94" position="4.31,-0.46" type="17" value="0.16" speed="8.10"/>
    </conflict>
    <conflict begin="768.30" end="778.30" ego="sumo488" foe="sumo485">
        <minTTC time="770.60" position="1.75,-2.65" type="11" value="2.08" speed="13.15"/>
        <maxDRAC time="770.70" position="1.75,-2.65" type="11" value="3.03" speed="12.75"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="768.30" end="784.00" ego="sumo488" foe="sumo486">
        <minTTC time="768.30" position="0.85,-1.75" type="10" value="3.82" speed="13.37"/>
        <maxDRAC time="770.80" position="1.75,-2.65" type="11" value="3.07" speed="12.34"/>
        <PET time="779.73" position="1.75,-2.65" type="17" value="1.26" speed="7.32"/>
    </conflict>
    <conflict begin="768.30" end="786.70" ego="sumo486" foe="sumo488">
        <minTTC time="768.30" position="0.85,-1.75" type="11" value="3.82" speed="11.85"/>
        <maxDRAC time="770.80" position="1.75,-2.65" type="10" value="3.07" speed="6.61"/>
        <PET time="779.73" position="1.75,-2.65" type="17" value="1.26" speed="7.76"/>
    </conflict>
    <conflict begin="776.20" end="792.20" ego="av492" foe="sumo490">
        <minTTC time="783.00" position="-0.18,-5.25" type="11" value="2.20" speed="4.38"/>
        <maxDRAC time="781.40" position="-0.18,-5.25" type="11" value="1.00" speed="7.98"/>
        <PET time="788.02" position="1.12,-6.27" type="17" value="1.48" speed="8.30"/>
    </conflict>
    <conflict begin="783.70" end="799.10" ego="sumo500" foe="av497">
        <minTTC time="789.30" position="1.90,5.25" type="11" value="8.71" speed="1.03"/>
        <maxDRAC time="785.90" position="1.90,5.25" type="11" value="2.95" speed="13.22"/>
        <PET time="793.20" position="0.46,4.31" type="17" value="0.39" speed="10.06"/>
    </conflict>
    <conflict begin="776.20" end="792.20" ego="sumo490" foe="av492">
        <minTTC time="783.00" position="-0.18,-5.25" type="10" value="2.20" speed="3.42"/>
        <maxDRAC time="781.40" position="-0.18,-5.25" type="10" value="1.00" speed="1.52"/>
        <PET time="788.02" position="1.12,-6.27" type="17" value="1.48" speed="6.54"/>
    </conflict>
    <conflict begin="785.50" end="799.30" ego="sumo490" foe="sumo501">
        <minTTC time="787.30" position="-1.75,1.10" type="10" value="2.26" speed="2.68"/>
        <maxDRAC time="787.40" position="-1.75,1.10" type="10" value="3.16" speed="2.84"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="783.70" end="798.60" ego="av497" foe="sumo500">
        <minTTC time="789.30" position="1.90,5.25" type="10" value="8.71" speed="4.36"/>
        <maxDRAC time="785.90" position="1.90,5.25" type="10" value="2.95" speed="8.30"/>
        <PET time="793.20" position="0.46,4.31" type="17" value="0.39" speed="8.24"/>
    </conflict>
    <conflict begin="787.90" end="807.20" ego="sumo503" foe="sumo501">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="787.90" position="-1.75,-4.35" type="10" value="2.27" speed="13.00"/>
        <PET time="803.32" position="-2.65,-5.25" type="17" value="1.20" speed="7.59"/>
    </conflict>
    <conflict begin="792.20" end="810.20" ego="sumo507" foe="sumo503">
        <minTTC time="796.90" position="0.85,-5.25" type="10" value="67755.95" speed="4.57"/>
        <maxDRAC time="792.60" position="1.75,-6.15" type="11" value="1.94" speed="14.35"/>
        <PET time="806.24" position="1.75,-6.15" type="17" value="1.46" speed="6.64"/>
    </conflict>
    <conflict begin="789.30" end="810.20" ego="sumo504" foe="sumo503">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="792.30" position="5.25,-6.15" type="11" value="0.80" speed="6.51"/>
        <PET time="806.62" position="5.25,-6.15" type="17" value="1.44" speed="4.23"/>
    </conflict>
    <conflict begin="785.50" end="795.50" ego="sumo501" foe="sumo490">
        <minTTC time="787.30" position="-1.75,1.10" type="11" value="2.26" speed="14.54"/>
        <maxDRAC time="787.40" position="-1.75,1.10" type="11" value="3.16" speed="14.09"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="787.90" end="810.20" ego="sumo501" foe="sumo503">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="787.90" position="-1.75,-4.35" type="11" value="2.27" speed="11.84"/>
        <PET time="803.32" position="-2.65,-5.25" type="17" value="1.20" speed="13.64"/>
    </conflict>
    <conflict begin="790.00" end="809.90" ego="sumo501" foe="sumo505">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="795.00" position="-2.65,-1.75" type="10" value="0.00" speed="0.01"/>
        <PET time="803.01" position="-2.65,-1.75" type="17" value="1.30" speed="13.00"/>
    </conflict>
    <conflict begin="790.00" end="807.20" ego="sumo505" foe="sumo501">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="795.00" position="-2.65,-1.75" type="11" value="0.00" speed="2.07"/>
        <PET time="803.01" position="-2.65,-1.75" type="17" value="1.30" speed="7.39"/>
    </conflict>
    <conflict begin="789.30" end="814.70" ego="sumo503" foe="sumo504">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="792.30" position="5.25,-6.15" type="10" value="0.80" speed="3.28"/>
        <PET time="806.62" position="5.25,-6.15" type="17" value="1.44" speed="13.05"/>
    </conflict>
    <conflict begin="792.20" end="813.90" ego="sumo503" foe="sumo507">
        <minTTC time="796.90" position="0.85,-5.25" type="11" value="67755.95" speed="0.00"/>
        <maxDRAC time="792.60" position="1.75,-6.15" type="10" value="1.94" speed="3.24"/>
        <PET time="806.24" position="1.75,-6.15" type="17" value="1.46" speed="12.96"/>
    </conflict>
    <conflict begin="792.90" end="815.00" ego="sumo504" foe="sumo508">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="795.70" position="4.35,-5.25" type="10" value="0.63" speed="1.13"/>
        <PET time="809.59" position="4.35,-5.25" type="17" value="1.49" speed="7.02"/>
    </conflict>
    <conflict begin="792.90" end="815.00" ego="sumo508" foe="sumo504">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="795.70" position="4.35,-5.25" type="11" value="0.63" speed="7.51"/>
        <PET time="809.59" position="4.35,-5.25" type="17" value="1.49" speed="9.06"/>
    </conflict>
    <conflict begin="797.00" end="806.60" ego="sumo502" foe="av509">
        <minTTC time="799.90" position="-0.85,5.25" type="10" value="4.52" speed="3.39"/>
        <maxDRAC time="802.80" position="-0.85,5.25" type="10" value="1.08" speed="1.12"/>
        <PET time="805.71" position="-0.85,5.25" type="17" value="0.09" speed="8.44"/>
    </conflict>
    <conflict begin="797.00" end="806.60" ego="av509" foe="sumo502">
        <minTTC time="799.90" position="-0.85,5.25" type="11" value="4.52" speed="8.30"/>
        <maxDRAC time="802.80" position="-0.85,5.25" type="11" value="1.08" speed="6.75"/>
        <PET time="805.71" position="-0.85,5.25" type="17" value="0.09" speed="8.29"/>
    </conflict>
    <conflict begin="799.80" end="814.70" ego="av509" foe="av511">
        <minTTC time="802.70" position="5.25,4.33" type="10" value="5.02" speed="7.46"/>
        <maxDRAC time="802.80" position="6.17,5.25" type="11" value="3.41" speed="6.75"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="799.80" end="819.90" ego="sumo508" foe="av511">
        <minTTC time="807.70" position="5.25,-6.15" type="10" value="4.42" speed="3.96"/>
        <maxDRAC time="803.00" position="5.25,-6.15" type="10" value="1.05" speed="3.39"/>
        <PET time="810.56" position="5.25,-6.15" type="17" value="0.15" speed="13.31"/>
    </conflict>
    <conflict begin="802.80" end="818.60" ego="av512" foe="av513">
        <minTTC time="809.10" position="-4.32,5.25" type="10" value="4.88" speed="2.37"/>
        <maxDRAC time="805.00" position="-5.25,6.18" type="11" value="0.92" speed="5.91"/>
        <PET time="812.73" position="-4.32,5.25" type="17" value="1.43" speed="8.30"/>
    </conflict>
    <conflict begin="803.60" end="818.60" ego="av516" foe="av513">
        <minTTC time="812.60" position="-5.25,6.17" type="11" value="1.07" speed="6.98"/>
        <maxDRAC time="811.20" position="-4.32,5.25" type="10" value="1.70" speed="3.12"/>
        <PET time="813.61" position="-5.25,6.17" type="17" value="0.06" speed="3.44"/>
    </conflict>
    <conflict begin="802.80" end="818.60" ego="sumo504" foe="av513">
        <minTTC time="807.90" position="6.15,5.25" type="10" value="3.20" speed="3.73"/>
        <maxDRAC time="807.50" position="5.25,4.32" type="11" value="1.44" speed="5.16"/>
        <PET time="811.01" position="6.15,5.25" type="17" value="1.07" speed="7.67"/>
    </conflict>
    <conflict begin="799.80" end="812.00" ego="av511" foe="av509">
        <minTTC time="802.70" position="5.25,4.33" type="11" value="5.02" speed="8.17"/>
        <maxDRAC time="802.80" position="6.17,5.25" type="10" value="3.41" speed="8.04"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="799.80" end="815.40" ego="av511" foe="sumo508">
        <minTTC time="807.70" position="5.25,-6.15" type="11" value="4.42" speed="2.52"/>
        <maxDRAC time="803.00" position="5.25,-6.15" type="11" value="1.05" speed="7.70"/>
        <PET time="810.56" position="5.25,-6.15" type="17" value="0.15" speed="3.16"/>
    </conflict>
    <conflict begin="802.80" end="817.70" ego="av513" foe="av512">
        <minTTC time="809.10" position="-4.32,5.25" type="11" value="4.88" speed="4.87"/>
        <maxDRAC time="805.00" position="-5.25,6.18" type="10" value="0.92" speed="7.38"/>
        <PET time="812.73" position="-4.32,5.25" type="17" value="1.43" speed="8.29"/>
    </conflict>
    <conflict begin="802.80" end="815.00" ego="av513" foe="sumo504">
        <minTTC time="807.90" position="6.15,5.25" type="11" value="3.20" speed="6.11"/>
        <maxDRAC time="807.50" position="5.25,4.32" type="10" value="1.44" speed="4.95"/>
        <PET time="811.01" position="6.15,5.25" type="17" value="1.07" speed="5.64"/>
    </conflict>
    <conflict begin="803.60" end="824.30" ego="av513" foe="av516">
        <minTTC time="812.60" position="-5.25,6.17" type="10" value="1.07" speed="6.64"/>
        <maxDRAC time="811.20" position="-4.32,5.25" type="11" value="1.70" speed="7.13"/>
        <PET time="813.61" position="-5.25,6.17" type="17" value="0.06" speed="8.30"/>
    </conflict>
    <conflict begin="821.00" end="836.80" ego="sumo525" foe="av528">
        <minTTC time="827.60" position="0.85,-5.25" type="10" value="2.41" speed="4.56"/>
        <maxDRAC time="827.40" position="0.85,-5.25" type="10" value="0.95" speed="4.14"/>
        <PET time="832.73" position="1.75,-6.17" type="17" value="1.42" speed="6.55"/>
    </conflict>
    <conflict begin="824.60" end="835.00" ego="sumo525" foe="av530">
        <minTTC time="833.20" position="0.85,-5.25" type="12" value="0.92" speed="4.97"/>
        <maxDRAC time="827.90" position="1.75,-6.17" type="11" value="1.28" speed="4.13"/>
        <PET time="834.06" position="0.85,-5.25" type="17" value="0.07" speed="8.44"/>
    </conflict>
    <conflict begin="821.00" end="840.40" ego="av528" foe="sumo525">
        <minTTC time="827.60" position="0.85,-5.25" type="11" value="2.41" speed="5.20"/>
        <maxDRAC time="827.40" position="0.85,-5.25" type="11" value="0.95" speed="5.38"/>
        <PET time="832.73" position="1.75,-6.17" type="17" value="1.42" speed="8.30"/>
    </conflict>
    <conflict begin="824.60" end="835.00" ego="av530" foe="sumo525">
        <minTTC time="833.20" position="0.85,-5.25" type="13" value="0.92" speed="5.61"/>
        <maxDRAC time="827.90" position="1.75,-6.17" type="10" value="1.28" speed="7.57"/>
        <PET time="834.06" position="0.85,-5.25" type="17" value="0.07" speed="8.15"/>
    </conflict>
    <conflict begin="830.90" end="844.50" ego="av532" foe="sumo536">
        <minTTC time="832.00" position="6.27,1.12" type="10" value="3.29" speed="8.30"/>
        <maxDRAC time="834.10" position="6.27,1.12" type="10" value="2.85" speed="5.25"/>
        <PET time="840.35" position="6.27,1.12" type="17" value="1.49" speed="8.30"/>
    </conflict>
    <conflict begin="830.90" end="844.50" ego="sumo536" foe="av532">
        <minTTC time="832.00" position="6.27,1.12" type="11" value="3.29" speed="12.29"/>
        <maxDRAC time="834.10" position="6.27,1.12" type="11" value="2.85" speed="9.95"/>
        <PET time="840.35" position="6.27,1.12" type="17" value="1.49" speed="6.48"/>
    </conflict>
    <conflict begin="833.80" end="850.30" ego="sumo536" foe="av535">
        <minTTC time="839.50" position="0.83,-2.17" type="11" value="3.99" speed="2.33"/>
        <maxDRAC time="833.80" position="0.83,-2.17" type="11" value="2.10" speed="11.21"/>
        <PET time="843.18" position="0.73,-4.82" type="17" value="0.67" speed="11.20"/>
    </conflict>
    <conflict begin="839.80" end="854.00" ego="sumo537" foe="av540">
        <minTTC time="844.70" position="-1.87,-5.25" type="10" value="2.47" speed="3.84"/>
        <maxDRAC time="845.00" position="-1.87,-5.25" type="10" value="1.10" speed="4.51"/>
        <PET time="847.39" position="-1.87,-5.25" type="17" value="0.11" speed="10.87"/>
    </conflict>
    <conflict begin="833.80" end="847.90" ego="av535" foe="sumo536">
        <minTTC time="839.50" position="0.83,-2.17" type="10" value="3.99" speed="7.68"/>
        <maxDRAC time="833.80" position="0.83,-2.17" type="10" value="2.10" speed="8.30"/>
        <PET time="843.18" position="0.73,-4.82" type="17" value="0.67" speed="7.85"/>
    </conflict>
    <conflict begin="849.70" end="858.00" ego="sumo545" foe="av538">
        <minTTC time="851.90" position="-5.25,1.90" type="11" value="2.28" speed="13.06"/>
        <maxDRAC time="851.50" position="-4.31,0.46" type="10" value="3.19" speed="13.07"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="843.10" end="860.40" ego="sumo544" foe="sumo543">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="844.80" position="-1.75,-4.35" type="10" value="2.35" speed="9.41"/>
        <PET time="856.55" position="-2.65,-5.25" type="17" value="1.19" speed="7.44"/>
    </conflict>
    <conflict begin="839.80" end="852.30" ego="av540" foe="sumo537">
        <minTTC time="844.70" position="-1.87,-5.25" type="11" value="2.47" speed="7.47"/>
        <maxDRAC time="845.00" position="-1.87,-5.25" type="11" value="1.10" speed="6.65"/>
        <PET time="847.39" position="-1.87,-5.25" type="17" value="0.11" speed="8.30"/>
    </conflict>
    <conflict begin="843.10" end="863.50" ego="sumo543" foe="sumo544">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="844.80" position="-1.75,-4.35" type="11" value="2.35" speed="12.18"/>
        <PET time="856.55" position="-2.65,-5.25" type="17" value="1.19" speed="12.91"/>
    </conflict>
    <conflict begin="849.70" end="864.50" ego="av538" foe="sumo545">
        <minTTC time="851.90" position="-5.25,1.90" type="10" value="2.28" speed="7.18"/>
        <maxDRAC time="851.50" position="-4.31,0.46" type="11" value="3.19" speed="6.59"/>
        <PET time="859.07" position="-1.75,1.90" type="17" value="6.23" speed="8.30"/>
    </conflict>
    <conflict begin="851.10" end="865.90" ego="sumo547" foe="sumo545">
        <minTTC time="851.10" position="-5.25,-4.35" type="10" value="3.59" speed="15.65"/>
        <maxDRAC time="851.60" position="-6.15,-5.25" type="11" value="1.27" speed="14.12"/>
        <PET time="862.05" position="-2.65,-5.25" type="17" value="1.22" speed="7.68"/>
    </conflict>
    <conflict begin="851.10" end="868.90" ego="sumo545" foe="sumo547">
        <minTTC time="851.10" position="-5.25,-4.35" type="11" value="3.59" speed="12.94"/>
        <maxDRAC time="851.60" position="-6.15,-5.25" type="10" value="1.27" speed="13.00"/>
        <PET time="862.05" position="-2.65,-5.25" type="17" value="1.22" speed="13.07"/>
    </conflict>
    <conflict begin="861.30" end="877.70" ego="sumo552" foe="sumo551">
        <minTTC time="863.40" position="-0.85,5.25" type="10" value="2.45" speed="13.46"/>
        <maxDRAC time="863.60" position="-1.75,6.15" type="11" value="3.61" speed="12.65"/>
        <PET time="874.46" position="-1.75,6.15" type="17" value="2.37" speed="5.80"/>
    </conflict>
    <conflict begin="862.60" end="877.70" ego="av549" foe="sumo551">
        <minTTC time="863.60" position="-5.25,6.15" type="11" value="5.58" speed="8.30"/>
        <maxDRAC time="863.70" position="-4.32,5.25" type="10" value="2.21" speed="8.30"/>
        <PET time="871.38" position="-4.32,5.25" type="17" value="1.44" speed="8.30"/>
    </conflict>
    <conflict begin="871.10" end="879.30" ego="sumo559" foe="av550">
        <minTTC time="872.90" position="1.12,1.75" type="13" value="2.32" speed="14.31"/>
        <maxDRAC time="872.90" position="1.12,1.75" type="13" value="3.08" speed="14.31"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="863.80" end="879.30" ego="av549" foe="av550">
        <minTTC time="867.70" position="-6.27,-1.12" type="10" value="2.68" speed="8.30"/>
        <maxDRAC time="867.70" position="-6.27,-1.12" type="10" value="0.53" speed="8.30"/>
        <PET time="872.00" position="-6.27,-1.12" type="17" value="1.34" speed="8.30"/>
    </conflict>
    <conflict begin="871.10" end="881.20" ego="sumo559" foe="av554">
        <minTTC time="872.70" position="5.25,0.85" type="10" value="1.44" speed="14.40"/>
        <maxDRAC time="873.40" position="6.18,1.75" type="11" value="3.57" speed="12.43"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="861.30" end="882.50" ego="sumo551" foe="sumo552">
        <minTTC time="863.40" position="-0.85,5.25" type="11" value="2.45" speed="12.54"/>
        <maxDRAC time="863.60" position="-1.75,6.15" type="10" value="3.61" speed="12.23"/>
        <PET time="874.46" position="-1.75,6.15" type="17" value="2.37" speed="12.47"/>
    </conflict>
    <conflict begin="862.60" end="876.30" ego="sumo551" foe="av549">
        <minTTC time="863.60" position="-5.25,6.15" type="10" value="5.58" speed="12.23"/>
        <maxDRAC time="863.70" position="-4.32,5.25" type="11" value="2.21" speed="11.80"/>
        <PET time="871.38" position="-4.32,5.25" type="17" value="1.44" speed="6.42"/>
    </conflict>
    <conflict begin="866.60" end="885.10" ego="av553" foe="sumo555">
        <minTTC time="868.80" position="0.45,4.28" type="10" value="5.64" speed="8.30"/>
        <maxDRAC time="871.50" position="1.87,5.25" type="11" value="1.21" speed="7.04"/>
        <PET time="881.05" position="1.87,5.25" type="17" value="0.96" speed="7.24"/>
    </conflict>
    <conflict begin="872.20" end="885.10" ego="av558" foe="sumo555">
        <minTTC time="877.30" position="-5.25,0.18" type="11" value="2.20" speed="8.30"/>
        <maxDRAC time="876.90" position="-5.25,0.18" type="11" value="1.17" speed="8.30"/>
        <PET time="879.50" position="-5.25,0.18" type="17" value="0.59" speed="8.30"/>
    </conflict>
    <conflict begin="863.80" end="876.30" ego="av550" foe="av549">
        <minTTC time="867.70" position="-6.27,-1.12" type="11" value="2.68" speed="8.28"/>
        <maxDRAC time="867.70" position="-6.27,-1.12" type="11" value="0.53" speed="8.28"/>
        <PET time="872.00" position="-6.27,-1.12" type="17" value="1.34" speed="6.42"/>
    </conflict>
    <conflict begin="870.80" end="885.90" ego="av550" foe="sumo559">
        <minTTC time="872.90" position="1.12,1.75" type="12" value="2.32" speed="6.08"/>
        <maxDRAC time="872.90" position="1.12,1.75" type="12" value="3.08" speed="6.08"/>
        <PET time="881.12" position="1.12,1.75" type="17" value="7.58" speed="8.30"/>
    </conflict>
    <conflict begin="866.60" end="888.00" ego="sumo555" foe="av553">
        <minTTC time="868.80" position="0.45,4.28" type="11" value="5.64" speed="7.83"/>
        <maxDRAC time="871.50" position="1.87,5.25" type="10" value="1.21" speed="5.35"/>
        <PET time="881.05" position="1.87,5.25" type="17" value="0.96" speed="10.94"/>
    </conflict>
    <conflict begin="871.10" end="887.80" ego="av554" foe="sumo559">
        <minTTC time="872.70" position="5.25,0.85" type="11" value="1.44" speed="7.68"/>
        <maxDRAC time="873.40" position="6.18,1.75" type="10" value="3.57" speed="3.64"/>
        <PET time="880.11" position="6.17,1.75" type="17" value="4.41" speed="8.30"/>
    </conflict>
    <conflict begin="872.20" end="885.90" ego="sumo555" foe="av558">
        <minTTC time="877.30" position="-5.25,0.18" type="10" value="2.20" speed="3.50"/>
        <maxDRAC time="876.90" position="-5.25,0.18" type="10" value="1.17" speed="2.75"/>
        <PET time="879.50" position="-5.25,0.18" type="17" value="0.59" speed="9.02"/>
    </conflict>
    <conflict begin="875.60" end="893.30" ego="sumo561" foe="sumo564">
        <minTTC time="881.40" position="5.25,4.35" type="11" value="3.50" speed="3.51"/>
        <maxDRAC time="877.60" position="5.25,4.35" type="11" value="1.78" speed="9.40"/>
        <PET time="885.75" position="6.15,5.25" type="17" value="1.40" speed="12.88"/>
    </conflict>
    <conflict begin="879.80" end="893.60" ego="av563" foe="sumo560">
        <minTTC time="883.00" position="-5.25,1.87" type="11" value="3.89" speed="8.30"/>
        <maxDRAC time="885.10" position="-5.25,1.87" type="11" value="1.32" speed="7.05"/>
        <PET time="889.06" position="-5.25,1.87" type="17" value="0.56" speed="8.17"/>
    </conflict>
    <conflict begin="879.80" end="893.30" ego="av563" foe="sumo564">
        <minTTC time="885.10" position="-4.32,5.25" type="10" value="4.56" speed="7.05"/>
        <maxDRAC time="885.20" position="-5.25,6.15" type="11" value="1.57" speed="6.64"/>
        <PET time="888.39" position="-5.25,6.15" type="17" value="0.08" speed="8.04"/>
    </conflict>
    <conflict begin="879.80" end="895.70" ego="sumo560" foe="av563">
        <minTTC time="883.00" position="-5.25,1.87" type="10" value="3.89" speed="4.31"/>
        <maxDRAC time="885.10" position="-5.25,1.87" type="10" value="1.32" speed="2.50"/>
        <PET time="889.06" position="-5.25,1.87" type="17" value="0.56" speed="11.70"/>
    </conflict>
    <conflict begin="875.60" end="889.40" ego="sumo564" foe="sumo561">
        <minTTC time="881.40" position="5.25,4.35" type="10" value="3.50" speed="4.60"/>
        <maxDRAC time="877.60" position="5.25,4.35" type="10" value="1.78" speed="9.34"/>
        <PET time="885.75" position="6.15,5.25" type="17" value="1.40" speed="6.56"/>
    </conflict>
    <conflict begin="879.80" end="895.70" ego="sumo564" foe="av563">
        <minTTC time="885.10" position="-4.32,5.25" type="11" value="4.56" speed="2.81"/>
        <maxDRAC time="885.20" position="-5.25,6.15" type="10" value="1.57" speed="3.01"/>
        <PET time="888.39" position="-5.25,6.15" type="17" value="0.08" speed="11.30"/>
    </conflict>
    <conflict begin="880.10" end="897.00" ego="sumo564" foe="sumo568">
        <minTTC time="881.30" position="-1.75,6.15" type="10" value="2.97" speed="4.66"/>
        <maxDRAC time="884.50" position="-1.75,6.15" type="10" value="0.64" speed="1.66"/>
        <PET time="889.35" position="-1.75,6.15" type="17" value="1.44" speed="13.38"/>
    </conflict>
    <conflict begin="882.70" end="899.60" ego="sumo571" foe="sumo567">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="885.40" position="6.24,1.11" type="11" value="3.39" speed="11.05"/>
        <PET time="895.06" position="5.25,-0.18" type="17" value="1.61" speed="11.85"/>
    </conflict>
    <conflict begin="880.10" end="893.30" ego="sumo568" foe="sumo564">
        <minTTC time="881.30" position="-1.75,6.15" type="11" value="2.97" speed="13.10"/>
        <maxDRAC time="884.50" position="-1.75,6.15" type="11" value="0.64" speed="4.01"/>
        <PET time="889.35" position="-1.75,6.15" type="17" value="1.44" speed="6.71"/>
    </conflict>
    <conflict begin="895.40" end="906.20" ego="av579" foe="sumo570">
        <minTTC time="898.70" position="-5.25,1.87" type="11" value="3.79" speed="8.30"/>
        <maxDRAC time="898.40" position="-5.25,1.87" type="11" value="0.54" speed="8.30"/>
        <PET time="902.49" position="-5.25,1.87" type="17" value="1.34" speed="8.30"/>
    </conflict>
    <conflict begin="895.40" end="909.10" ego="sumo570" foe="av579">
        <minTTC time="898.70" position="-5.25,1.87" type="10" value="3.79" speed="4.08"/>
        <maxDRAC time="898.40" position="-5.25,1.87" type="10" value="0.54" speed="3.51"/>
        <PET time="902.49" position="-5.25,1.87" type="17" value="1.34" speed="12.94"/>
    </conflict>
    <conflict begin="882.70" end="899.60" ego="sumo567" foe="sumo571">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="885.40" position="6.24,1.11" type="10" value="3.39" speed="2.26"/>
        <PET time="895.06" position="5.25,-0.18" type="17" value="1.61" speed="8.13"/>
    </conflict>
    <conflict begin="910.70" end="922.10" ego="sumo586" foe="av582">
        <minTTC time="912.20" position="0.10,-3.65" type="10" value="3.31" speed="15.26"/>
        <maxDRAC time="912.30" position="-3.62,-1.75" type="11" value="3.51" speed="14.81"/>
        <PET time="918.64" position="-3.62,-1.75" type="17" value="2.36" speed="7.40"/>
    </conflict>
    <conflict begin="910.20" end="924.00" ego="sumo585" foe="av584">
        <minTTC time="915.70" position="4.35,-5.25" type="10" value="2.35" speed="2.87"/>
        <maxDRAC time="911.00" position="5.25,-6.18" type="11" value="2.94" speed="15.40"/>
        <PET time="918.56" position="4.35,-5.25" type="17" value="0.90" speed="10.42"/>
    </conflict>
    <conflict begin="910.70" end="924.00" ego="sumo585" foe="sumo586">
        <minTTC time="910.90" position="4.35,-1.75" type="10" value="3.91" speed="15.85"/>
        <maxDRAC time="911.00" position="5.25,-2.65" type="11" value="3.45" speed="15.40"/>
        <PET time="919.88" position="4.35,-1.75" type="17" value="1.75" speed="12.96"/>
    </conflict>
    <conflict begin="910.70" end="924.00" ego="sumo586" foe="sumo585">
        <minTTC time="910.90" position="4.35,-1.75" type="11" value="3.91" speed="15.54"/>
        <maxDRAC time="911.00" position="5.25,-2.65" type="10" value="3.45" speed="15.57"/>
        <PET time="919.88" position="4.35,-1.75" type="17" value="1.75" speed="9.14"/>
    </conflict>
    <conflict begin="912.00" end="924.00" ego="sumo587" foe="sumo585">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="912.00" position="5.25,4.35" type="10" value="2.12" speed="12.83"/>
        <PET time="920.32" position="6.15,5.25" type="17" value="1.39" speed="6.54"/>
    </conflict>
    <conflict begin="910.70" end="925.70" ego="av582" foe="sumo586">
        <minTTC time="912.20" position="0.10,-3.65" type="11" value="3.31" speed="8.30"/>
        <maxDRAC time="912.30" position="-3.62,-1.75" type="10" value="3.51" speed="8.30"/>
        <PET time="918.64" position="-3.62,-1.75" type="17" value="2.36" speed="8.30"/>
    </conflict>
    <conflict begin="912.00" end="928.00" ego="sumo585" foe="sumo587">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="912.00" position="5.25,4.35" type="11" value="2.12" speed="10.96"/>
        <PET time="920.32" position="6.15,5.25" type="17" value="1.39" speed="14.61"/>
    </conflict>
    <conflict begin="910.20" end="924.00" ego="av584" foe="sumo585">
        <minTTC time="915.70" position="4.35,-5.25" type="11" value="2.35" speed="8.28"/>
        <maxDRAC time="911.00" position="5.25,-6.18" type="10" value="2.94" speed="8.30"/>
        <PET time="918.56" position="4.35,-5.25" type="17" value="0.90" speed="8.30"/>
    </conflict>
    <conflict begin="930.60" end="947.00" ego="sumo600" foe="av596">
        <minTTC time="937.30" position="-5.25,2.65" type="10" value="2.47" speed="3.70"/>
        <maxDRAC time="932.80" position="-4.32,1.75" type="11" value="2.37" speed="12.31"/>
        <PET time="940.17" position="-5.25,2.65" type="17" value="0.03" speed="11.20"/>
    </conflict>
    <conflict begin="930.60" end="947.00" ego="av595" foe="av596">
        <minTTC time="935.10" position="-4.32,5.25" type="11" value="1.46" speed="7.68"/>
        <maxDRAC time="935.20" position="-4.32,5.25" type="11" value="2.38" speed="7.08"/>
        <PET time="939.55" position="-5.25,6.17" type="17" value="1.83" speed="8.30"/>
    </conflict>
    <conflict begin="938.60" end="950.20" ego="av604" foe="sumo601">
        <minTTC time="943.20" position="-0.73,4.82" type="11" value="2.15" speed="8.30"/>
        <maxDRAC time="942.60" position="-0.73,4.82" type="11" value="1.04" speed="8.30"/>
        <PET time="946.29" position="-0.73,4.82" type="17" value="1.43" speed="8.30"/>
    </conflict>
    <conflict begin="940.00" end="950.80" ego="sumo606" foe="av602">
        <minTTC time="941.70" position="5.25,-6.17" type="11" value="2.87" speed="11.90"/>
        <maxDRAC time="943.00" position="5.25,-6.18" type="11" value="3.41" speed="11.33"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="932.60" end="947.00" ego="sumo601" foe="av596">
        <minTTC time="937.20" position="-6.27,-1.12" type="11" value="3.38" speed="4.36"/>
        <maxDRAC time="934.20" position="-6.27,-1.12" type="11" value="1.42" speed="11.18"/>
        <PET time="942.74" position="-6.27,-1.12" type="17" value="1.42" speed="6.55"/>
    </conflict>
    <conflict begin="934.50" end="952.50" ego="sumo605" foe="av597">
        <minTTC time="943.60" position="-5.25,-0.85" type="10" value="4.42" speed="4.30"/>
        <maxDRAC time="943.00" position="-5.25,-0.85" type="10" value="1.67" speed="3.58"/>
        <PET time="948.32" position="-6.18,-1.75" type="17" value="1.38" speed="6.54"/>
    </conflict>
    <conflict begin="938.60" end="953.10" ego="sumo601" foe="av604">
        <minTTC time="943.20" position="-0.73,4.82" type="10" value="2.15" speed="5.10"/>
        <maxDRAC time="942.60" position="-0.73,4.82" type="10" value="1.04" speed="3.93"/>
        <PET time="946.29" position="-0.73,4.82" type="17" value="1.43" speed="11.42"/>
    </conflict>
    <conflict begin="930.60" end="945.20" ego="av593" foe="av598">
        <minTTC time="934.00" position="-6.18,-5.25" type="10" value="3.17" speed="6.20"/>
        <maxDRAC time="932.60" position="-5.25,-4.32" type="11" value="1.48" speed="8.07"/>
        <PET time="937.87" position="-6.18,-5.25" type="17" value="1.32" speed="8.30"/>
    </conflict>
    <conflict begin="940.00" end="956.00" ego="sumo606" foe="sumo605">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="943.10" position="5.25,-2.65" type="11" value="2.25" speed="10.88"/>
        <PET time="952.11" position="5.25,-2.65" type="17" value="1.17" speed="7.73"/>
    </conflict>
    <conflict begin="942.20" end="956.00" ego="sumo607" foe="sumo605">
        <minTTC time="943.30" position="0.85,-1.75" type="10" value="3.74" speed="14.47"/>
        <maxDRAC time="946.70" position="1.75,-2.65" type="11" value="0.22" speed="2.56"/>
        <PET time="951.88" position="1.75,-2.65" type="17" value="1.37" speed="7.53"/>
    </conflict>
    <conflict begin="930.60" end="941.60" ego="av598" foe="av593">
        <minTTC time="934.00" position="-6.18,-5.25" type="11" value="3.17" speed="8.30"/>
        <maxDRAC time="932.60" position="-5.25,-4.32" type="10" value="1.48" speed="8.30"/>
        <PET time="937.87" position="-6.18,-5.25" type="17" value="1.32" speed="7.82"/>
    </conflict>
    <conflict begin="930.60" end="942.80" ego="av596" foe="av595">
        <minTTC time="935.10" position="-4.32,5.25" type="10" value="1.46" speed="8.12"/>
        <maxDRAC time="935.20" position="-4.32,5.25" type="10" value="2.38" speed="8.19"/>
        <PET time="939.55" position="-5.25,6.17" type="17" value="1.83" speed="7.36"/>
    </conflict>
    <conflict begin="930.60" end="945.20" ego="av596" foe="sumo600">
        <minTTC time="937.30" position="-5.25,2.65" type="11" value="2.47" speed="3.85"/>
        <maxDRAC time="932.80" position="-4.32,1.75" type="10" value="2.37" speed="8.30"/>
        <PET time="940.17" position="-5.25,2.65" type="17" value="0.03" speed="8.21"/>
    </conflict>
    <conflict begin="932.60" end="950.20" ego="av596" foe="sumo601">
        <minTTC time="937.20" position="-6.27,-1.12" type="10" value="3.38" speed="3.95"/>
        <maxDRAC time="934.20" position="-6.27,-1.12" type="10" value="1.42" speed="8.30"/>
        <PET time="942.74" position="-6.27,-1.12" type="17" value="1.42" speed="8.30"/>
    </conflict>
    <conflict begin="934.50" end="956.00" ego="av597" foe="sumo605">
        <minTTC time="943.60" position="-5.25,-0.85" type="11" value="4.42" speed="1.85"/>
        <maxDRAC time="943.00" position="-5.25,-0.85" type="11" value="1.67" speed="5.99"/>
        <PET time="948.32" position="-6.18,-1.75" type="17" value="1.38" speed="8.30"/>
    </conflict>
    <conflict begin="942.80" end="958.00" ego="av603" foe="sumo608">
        <minTTC time="943.50" position="-6.15,-5.25" type="11" value="4.18" speed="5.11"/>
        <maxDRAC time="944.60" position="-5.25,-4.33" type="10" value="1.24" speed="4.25"/>
        <PET time="953.13" position="-6.15,-5.25" type="17" value="0.16" speed="3.35"/>
    </conflict>
    <conflict begin="940.00" end="957.40" ego="av602" foe="sumo606">
        <minTTC time="941.70" position="5.25,-6.17" type="10" value="2.87" speed="7.14"/>
        <maxDRAC time="943.00" position="5.25,-6.18" type="10" value="3.41" speed="5.45"/>
        <PET time="951.40" position="5.25,-6.17" type="17" value="5.69" speed="8.30"/>
    </conflict>
    <conflict begin="942.80" end="962.10" ego="sumo608" foe="av603">
        <minTTC time="943.50" position="-6.15,-5.25" type="10" value="4.18" speed="14.23"/>
        <maxDRAC time="944.60" position="-5.25,-4.33" type="11" value="1.24" speed="11.16"/>
        <PET time="953.13" position="-6.15,-5.25" type="17" value="0.16" speed="13.82"/>
    </conflict>
    <conflict begin="950.40" end="964.40" ego="sumo613" foe="av610">
        <minTTC time="956.90" position="-1.75,6.17" type="11" value="10.25" speed="0.45"/>
        <maxDRAC time="953.20" position="-1.75,6.18" type="11" value="3.19" speed="11.75"/>
        <PET time="960.51" position="-1.75,6.17" type="17" value="1.66" speed="6.59"/>
    </conflict>
    <conflict begin="940.00" end="959.00" ego="sumo605" foe="sumo606">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="943.10" position="5.25,-2.65" type="10" value="2.25" speed="3.76"/>
        <PET time="952.11" position="5.25,-2.65" type="17" value="1.17" speed="8.22"/>
    </conflict>
    <conflict begin="942.20" end="958.80" ego="sumo605" foe="sumo607">
        <minTTC time="943.30" position="0.85,-1.75" type="11" value="3.74" speed="4.05"/>
        <maxDRAC time="946.70" position="1.75,-2.65" type="10" value="0.22" speed="0.97"/>
        <PET time="951.88" position="1.75,-2.65" type="17" value="1.37" speed="8.27"/>
    </conflict>
    <conflict begin="953.60" end="968.20" ego="sumo617" foe="sumo613">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="953.60" position="-1.75,-0.85" type="10" value="2.17" speed="12.85"/>
        <PET time="964.00" position="-2.65,-1.75" type="17" value="1.24" speed="7.92"/>
    </conflict>
    <conflict begin="953.60" end="970.80" ego="sumo613" foe="sumo617">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="953.60" position="-1.75,-0.85" type="11" value="2.17" speed="9.95"/>
        <PET time="964.00" position="-2.65,-1.75" type="17" value="1.24" speed="12.10"/>
    </conflict>
    <conflict begin="950.40" end="968.20" ego="av610" foe="sumo613">
        <minTTC time="956.90" position="-1.75,6.17" type="10" value="10.25" speed="6.41"/>
        <maxDRAC time="953.20" position="-1.75,6.18" type="10" value="3.19" speed="8.30"/>
        <PET time="960.51" position="-1.75,6.17" type="17" value="1.66" speed="8.29"/>
    </conflict>
    <conflict begin="961.80" end="976.10" ego="sumo620" foe="sumo623">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="962.50" position="0.25,3.03" type="10" value="3.50" speed="12.03"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="961.30" end="980.00" ego="sumo623" foe="av615">
        <minTTC time="961.80" position="5.25,-1.87" type="10" value="2.35" speed="16.60"/>
        <maxDRAC time="961.80" position="5.25,-1.87" type="10" value="1.65" speed="16.60"/>
        <PET time="971.19" position="5.25,-1.87" type="17" value="0.13" speed="14.75"/>
    </conflict>
    <conflict begin="960.50" end="980.00" ego="av615" foe="sumo619">
        <minTTC time="972.80" position="4.32,-1.75" type="12" value="1.44" speed="1.73"/>
        <maxDRAC time="961.90" position="5.25,-2.65" type="11" value="1.66" speed="7.68"/>
        <PET time="975.71" position="4.32,-1.75" type="17" value="1.95" speed="8.30"/>
    </conflict>
    <conflict begin="961.30" end="976.10" ego="av615" foe="sumo623">
        <minTTC time="961.80" position="5.25,-1.87" type="11" value="2.35" speed="8.10"/>
        <maxDRAC time="961.80" position="5.25,-1.87" type="11" value="1.65" speed="8.10"/>
        <PET time="971.19" position="5.25,-1.87" type="17" value="0.13" speed="5.32"/>
    </conflict>
    <conflict begin="961.80" end="980.20" ego="sumo623" foe="sumo620">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="962.50" position="0.25,3.03" type="11" value="3.50" speed="16.28"/>
        <PET time="978.44" position="1.75,-1.10" type="17" value="8.03" speed="16.58"/>
    </conflict>
    <conflict begin="966.20" end="984.30" ego="av622" foe="sumo620">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="966.20" position="1.75,4.32" type="10" value="0.68" speed="8.30"/>
        <PET time="979.49" position="1.75,4.32" type="17" value="1.12" speed="8.30"/>
    </conflict>
    <conflict begin="961.80" end="985.50" ego="sumo620" foe="sumo621">
        <minTTC time="961.90" position="0.85,-5.25" type="10" value="3.71" speed="12.00"/>
        <maxDRAC time="965.90" position="1.75,-6.15" type="11" value="2.19" speed="6.29"/>
        <PET time="980.86" position="0.85,-1.75" type="17" value="1.40" speed="10.68"/>
    </conflict>
    <conflict begin="966.20" end="984.30" ego="sumo620" foe="av622">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="966.20" position="1.75,4.32" type="11" value="0.68" speed="4.94"/>
        <PET time="979.49" position="1.75,4.32" type="17" value="1.12" speed="8.06"/>
    </conflict>
    <conflict begin="961.80" end="985.50" ego="sumo621" foe="sumo620">
        <minTTC time="961.90" position="0.85,-5.25" type="11" value="3.71" speed="14.33"/>
        <maxDRAC time="965.90" position="1.75,-6.15" type="10" value="2.19" speed="4.90"/>
        <PET time="980.86" position="0.85,-1.75" type="17" value="1.40" speed="8.63"/>
    </conflict>
    <conflict begin="960.50" end="980.00" ego="sumo619" foe="av615">
        <minTTC time="972.80" position="4.32,-1.75" type="13" value="1.44" speed="2.97"/>
        <maxDRAC time="961.90" position="5.25,-2.65" type="10" value="1.66" speed="10.89"/>
        <PET time="975.71" position="4.32,-1.75" type="17" value="1.95" speed="6.19"/>
    </conflict>
    <conflict begin="976.20" end="991.50" ego="av627" foe="av628">
        <minTTC time="980.60" position="5.25,4.32" type="10" value="3.44" speed="6.65"/>
        <maxDRAC time="982.40" position="5.25,4.32" type="12" value="1.16" speed="5.50"/>
        <PET time="986.15" position="5.25,4.32" type="17" value="1.48" speed="8.29"/>
    </conflict>
    <conflict begin="976.20" end="991.50" ego="av628" foe="av627">
        <minTTC time="980.60" position="5.25,4.32" type="11" value="3.44" speed="8.30"/>
        <maxDRAC time="982.40" position="5.25,4.32" type="13" value="1.16" speed="5.74"/>
        <PET time="986.15" position="5.25,4.32" type="17" value="1.48" speed="7.77"/>
    </conflict>
    <conflict begin="979.20" end="998.30" ego="av631" foe="av633">
        <minTTC time="982.80" position="5.25,-1.90" type="11" value="3.63" speed="7.91"/>
        <maxDRAC time="991.20" position="4.28,-0.45" type="10" value="3.88" speed="4.82"/>
        <PET time="995.49" position="5.25,-1.90" type="17" value="2.32" speed="7.82"/>
    </conflict>
    <conflict begin="986.40" end="1002.90" ego="sumo641" foe="av635">
        <minTTC time="993.40" position="-5.25,0.18" type="10" value="1.63" speed="4.22"/>
        <maxDRAC time="988.50" position="-6.27,-1.12" type="11" value="3.22" speed="13.56"/>
        <PET time="995.04" position="-5.25,0.18" type="17" value="0.34" speed="11.46"/>
    </conflict>
    <conflict begin="986.40" end="1003.70" ego="sumo641" foe="av634">
        <minTTC time="988.40" position="-2.19,-0.81" type="10" value="5.15" speed="14.00"/>
        <maxDRAC time="988.50" position="-4.85,-0.73" type="11" value="3.12" speed="13.56"/>
        <PET time="997.28" position="-2.19,-0.81" type="17" value="2.36" speed="13.85"/>
    </conflict>
    <conflict begin="986.20" end="1003.70" ego="av635" foe="av634">
        <minTTC time="995.30" position="-4.28,0.45" type="12" value="2.40" speed="1.50"/>
        <maxDRAC time="995.10" position="-4.28,0.45" type="12" value="0.94" speed="3.06"/>
        <PET time="997.74" position="-4.28,0.45" type="17" value="0.93" speed="8.19"/>
    </conflict>
    <conflict begin="986.40" end="1000.90" ego="av635" foe="sumo641">
        <minTTC time="993.40" position="-5.25,0.18" type="11" value="1.63" speed="3.89"/>
        <maxDRAC time="988.50" position="-6.27,-1.12" type="10" value="3.22" speed="8.30"/>
        <PET time="995.04" position="-5.25,0.18" type="17" value="0.34" speed="5.70"/>
    </conflict>
    <conflict begin="979.20" end="1002.20" ego="av633" foe="av631">
        <minTTC time="982.80" position="5.25,-1.90" type="10" value="3.63" speed="5.27"/>
        <maxDRAC time="991.20" position="4.28,-0.45" type="11" value="3.88" speed="7.28"/>
        <PET time="995.49" position="5.25,-1.90" type="17" value="2.32" speed="8.29"/>
    </conflict>
    <conflict begin="999.60" end="1012.30" ego="sumo649" foe="av639">
        <minTTC time="999.70" position="5.25,4.35" type="10" value="4.26" speed="13.18"/>
        <maxDRAC time="1002.40" position="6.18,5.25" type="11" value="3.35" speed="10.89"/>
        <PET time="1011.03" position="6.17,5.25" type="17" value="3.86" speed="6.92"/>
    </conflict>
    <conflict begin="986.20" end="1002.90" ego="av634" foe="av635">
        <minTTC time="995.30" position="-4.28,0.45" type="13" value="2.40" speed="4.47"/>
        <maxDRAC time="995.10" position="-4.28,0.45" type="13" value="0.94" speed="4.68"/>
        <PET time="997.74" position="-4.28,0.45" type="17" value="0.93" speed="8.16"/>
    </conflict>
    <conflict begin="986.40" end="1000.90" ego="av634" foe="sumo641">
        <minTTC time="988.40" position="-2.19,-0.81" type="11" value="5.15" speed="8.30"/>
        <maxDRAC time="988.50" position="-4.85,-0.73" type="10" value="3.12" speed="8.30"/>
        <PET time="997.28" position="-2.19,-0.81" type="17" value="2.36" speed="7.92"/>
    </conflict>
    <conflict begin="996.20" end="1013.30" ego="sumo637" foe="av645">
        <minTTC time="1001.70" position="-5.25,1.87" type="10" value="1.65" speed="6.39"/>
        <maxDRAC time="1000.90" position="-5.25,1.87" type="10" value="1.31" speed="4.70"/>
        <PET time="1004.02" position="-5.25,1.87" type="17" value="0.96" speed="9.26"/>
    </conflict>
    <conflict begin="1009.10" end="1018.20" ego="sumo661" foe="av638">
        <minTTC time="1011.20" position="-1.12,-1.75" type="13" value="2.21" speed="13.83"/>
        <maxDRAC time="1011.20" position="-1.12,-1.75" type="13" value="3.13" speed="13.83"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="999.60" end="1018.60" ego="av639" foe="sumo649">
        <minTTC time="999.70" position="5.25,4.35" type="11" value="4.26" speed="4.62"/>
        <maxDRAC time="1002.40" position="6.18,5.25" type="10" value="3.35" speed="1.02"/>
        <PET time="1011.03" position="6.17,5.25" type="17" value="3.86" speed="8.30"/>
    </conflict>
    <conflict begin="996.20" end="1014.30" ego="av645" foe="av643">
        <minTTC time="1003.60" position="-5.25,-4.32" type="13" value="1.35" speed="5.92"/>
        <maxDRAC time="1003.60" position="-5.25,-4.32" type="13" value="2.20" speed="5.92"/>
        <PET time="1009.43" position="-5.25,-4.32" type="17" value="2.06" speed="7.82"/>
    </conflict>
    <conflict begin="1000.20" end="1021.50" ego="av647" foe="sumo646">
        <minTTC time="1009.10" position="1.12,-6.27" type="10" value="15.87" speed="1.27"/>
        <maxDRAC time="1001.60" position="1.12,-6.27" type="10" value="1.03" speed="8.30"/>
        <PET time="1016.56" position="-0.18,-5.25" type="17" value="1.32" speed="8.20"/>
    </conflict>
    <conflict begin="1000.20" end="1023.10" ego="sumo646" foe="av647">
        <minTTC time="1009.10" position="1.12,-6.27" type="11" value="15.87" speed="0.30"/>
        <maxDRAC time="1001.60" position="1.12,-6.27" type="11" value="1.03" speed="4.48"/>
        <PET time="1016.56" position="-0.18,-5.25" type="17" value="1.32" speed="10.53"/>
    </conflict>
    <conflict begin="1009.10" end="1024.50" ego="sumo661" foe="sumo655">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="1013.70" position="-2.65,-1.75" type="11" value="0.05" speed="2.59"/>
        <PET time="1020.37" position="-2.65,-1.75" type="17" value="1.31" speed="7.56"/>
    </conflict>
    <conflict begin="996.20" end="1014.30" ego="av643" foe="av645">
        <minTTC time="1003.60" position="-5.25,-4.32" type="12" value="1.35" speed="4.33"/>
        <maxDRAC time="1003.60" position="-5.25,-4.32" type="12" value="2.20" speed="4.33"/>
        <PET time="1009.43" position="-5.25,-4.32" type="17" value="2.06" speed="8.29"/>
    </conflict>
    <conflict begin="1008.80" end="1024.80" ego="av638" foe="sumo661">
        <minTTC time="1011.20" position="-1.12,-1.75" type="12" value="2.21" speed="2.73"/>
        <maxDRAC time="1011.20" position="-1.12,-1.75" type="12" value="3.13" speed="2.73"/>
        <PET time="1020.63" position="-1.12,-1.75" type="17" value="8.28" speed="8.30"/>
    </conflict>
    <conflict begin="1009.10" end="1027.20" ego="sumo655" foe="sumo661">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="1013.70" position="-2.65,-1.75" type="10" value="0.05" speed="0.20"/>
        <PET time="1020.37" position="-2.65,-1.75" type="17" value="1.31" speed="13.06"/>
    </conflict>
    <conflict begin="1009.10" end="1030.10" ego="sumo661" foe="sumo657">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="1012.80" position="0.85,-1.75" type="11" value="0.70" speed="6.64"/>
        <PET time="1023.18" position="1.75,-2.65" type="17" value="1.36" speed="13.75"/>
    </conflict>
    <conflict begin="1017.00" end="1030.10" ego="av663" foe="sumo657">
        <minTTC time="1022.00" position="3.65,0.10" type="11" value="2.25" speed="7.20"/>
        <maxDRAC time="1022.10" position="3.65,0.10" type="11" value="1.28" speed="6.90"/>
        <PET time="1025.39" position="3.65,0.10" type="17" value="1.28" speed="7.39"/>
    </conflict>
    <conflict begin="1017.00" end="1032.10" ego="sumo656" foe="av663">
        <minTTC time="1024.70" position="2.17,0.83" type="11" value="3.22" speed="2.70"/>
        <maxDRAC time="1025.20" position="2.17,0.83" type="13" value="0.76" speed="3.28"/>
        <PET time="1027.43" position="2.17,0.83" type="17" value="1.36" speed="7.24"/>
    </conflict>
    <conflict begin="1017.00" end="1032.10" ego="av663" foe="sumo656">
        <minTTC time="1024.70" position="2.17,0.83" type="10" value="3.22" speed="4.41"/>
        <maxDRAC time="1025.20" position="2.17,0.83" type="12" value="0.76" speed="5.56"/>
        <PET time="1027.43" position="2.17,0.83" type="17" value="1.36" speed="7.50"/>
    </conflict>
    <conflict begin="1019.80" end="1034.00" ego="av665" foe="sumo656">
        <minTTC time="1026.10" position="0.18,5.25" type="13" value="2.59" speed="4.76"/>
        <maxDRAC time="1024.60" position="0.18,5.25" type="11" value="1.26" speed="8.10"/>
        <PET time="1028.26" position="0.18,5.25" type="17" value="0.75" speed="7.88"/>
    </conflict>
    <conflict begin="1009.10" end="1027.20" ego="sumo657" foe="sumo661">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="1012.80" position="0.85,-1.75" type="10" value="0.70" speed="1.40"/>
        <PET time="1023.18" position="1.75,-2.65" type="17" value="1.36" speed="7.44"/>
    </conflict>
    <conflict begin="1017.00" end="1030.10" ego="sumo657" foe="av663">
        <minTTC time="1022.00" position="3.65,0.10" type="10" value="2.25" speed="3.14"/>
        <maxDRAC time="1022.10" position="3.65,0.10" type="10" value="1.28" speed="3.29"/>
        <PET time="1025.39" position="3.65,0.10" type="17" value="1.28" speed="11.48"/>
    </conflict>
    <conflict begin="1019.80" end="1034.70" ego="sumo656" foe="av665">
        <minTTC time="1026.10" position="0.18,5.25" type="12" value="2.59" speed="2.61"/>
        <maxDRAC time="1024.60" position="0.18,5.25" type="10" value="1.26" speed="2.50"/>
        <PET time="1028.26" position="0.18,5.25" type="17" value="0.75" speed="8.07"/>
    </conflict>
    <conflict begin="1027.40" end="1046.80" ego="sumo669" foe="av659">
        <minTTC time="1028.60" position="-3.62,-1.75" type="11" value="2.42" speed="15.45"/>
        <maxDRAC time="1029.10" position="-3.62,-1.75" type="11" value="3.45" speed="14.37"/>
        <PET time="1042.60" position="-3.62,-1.75" type="17" value="1.66" speed="7.42"/>
    </conflict>
    <conflict begin="1025.40" end="1043.50" ego="av659" foe="av667">
        <minTTC time="1029.30" position="-0.21,-5.25" type="10" value="3.39" speed="2.30"/>
        <maxDRAC time="1028.80" position="-0.21,-5.25" type="10" value="0.89" speed="2.88"/>
        <PET time="1039.17" position="1.12,-6.27" type="17" value="1.34" speed="7.02"/>
    </conflict>
    <conflict begin="1027.40" end="1049.60" ego="av659" foe="sumo669">
        <minTTC time="1028.60" position="-3.62,-1.75" type="10" value="2.42" speed="2.99"/>
        <maxDRAC time="1029.10" position="-3.62,-1.75" type="10" value="3.45" speed="2.50"/>
        <PET time="1042.60" position="-3.62,-1.75" type="17" value="1.66" speed="8.30"/>
    </conflict>
    <conflict begin="1035.90" end="1052.70" ego="sumo674" foe="sumo668">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="1040.60" position="6.15,1.75" type="11" value="0.00" speed="1.17"/>
        <PET time="1048.77" position="6.15,1.75" type="17" value="1.46" speed="6.86"/>
    </conflict>
    <conflict begin="1027.90" end="1052.70" ego="sumo669" foe="sumo668">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="1029.00" position="4.35,-1.75" type="11" value="2.65" speed="14.82"/>
        <PET time="1045.83" position="5.25,-2.65" type="17" value="1.23" speed="13.54"/>
    </conflict>
    <conflict begin="1025.40" end="1043.50" ego="av667" foe="av659">
        <minTTC time="1029.30" position="-0.21,-5.25" type="11" value="3.39" speed="8.30"/>
        <maxDRAC time="1028.80" position="-0.21,-5.25" type="11" value="0.89" speed="8.30"/>
        <PET time="1039.17" position="1.12,-6.27" type="17" value="1.34" speed="8.30"/>
    </conflict>
    <conflict begin="1047.50" end="1059.10" ego="sumo679" foe="sumo660">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="1050.60" position="-5.25,1.87" type="11" value="1.53" speed="8.52"/>
        <PET time="1055.45" position="-5.25,1.87" type="17" value="1.43" speed="8.03"/>
    </conflict>
    <conflict begin="1052.20" end="1061.60" ego="av680" foe="sumo676">
        <minTTC time="1058.90" position="0.85,-5.25" type="11" value="2.57" speed="3.82"/>
        <maxDRAC time="1056.40" position="0.85,-5.25" type="11" value="1.29" speed="8.30"/>
        <PET time="1060.75" position="0.85,-5.25" type="17" value="0.13" speed="8.29"/>
    </conflict>
    <conflict begin="1047.50" end="1062.20" ego="sumo660" foe="sumo679">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="1050.60" position="-5.25,1.87" type="10" value="1.53" speed="2.26"/>
        <PET time="1055.45" position="-5.25,1.87" type="17" value="1.43" speed="13.48"/>
    </conflict>
    <conflict begin="1027.90" end="1049.60" ego="sumo668" foe="sumo669">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="1029.00" position="4.35,-1.75" type="10" value="2.65" speed="11.42"/>
        <PET time="1045.83" position="5.25,-2.65" type="17" value="1.23" speed="7.48"/>
    </conflict>
    <conflict begin="1035.90" end="1056.30" ego="sumo668" foe="sumo674">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="1040.60" position="6.15,1.75" type="10" value="0.00" speed="0.01"/>
        <PET time="1048.77" position="6.15,1.75" type="17" value="1.46" speed="9.46"/>
    </conflict>
    <conflict begin="1054.20" end="1067.10" ego="av681" foe="av680">
        <minTTC time="1057.70" position="5.25,-6.18" type="11" value="3.07" speed="8.30"/>
        <maxDRAC time="1057.80" position="4.32,-5.25" type="10" value="1.60" speed="8.30"/>
        <PET time="1062.15" position="5.25,-6.17" type="17" value="0.17" speed="6.80"/>
    </conflict>
    <conflict begin="1052.20" end="1061.60" ego="sumo676" foe="av680">
        <minTTC time="1058.90" position="0.85,-5.25" type="10" value="2.57" speed="3.42"/>
        <maxDRAC time="1056.40" position="0.85,-5.25" type="10" value="1.29" speed="4.35"/>
        <PET time="1060.75" position="0.85,-5.25" type="17" value="0.13" speed="8.65"/>
    </conflict>
    <conflict begin="1065.50" end="1074.50" ego="sumo689" foe="av683">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="1067.80" position="-1.75,3.62" type="11" value="3.23" speed="12.59"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="1054.20" end="1069.70" ego="av680" foe="av681">
        <minTTC time="1057.70" position="5.25,-6.18" type="10" value="3.07" speed="8.27"/>
        <maxDRAC time="1057.80" position="4.32,-5.25" type="11" value="1.60" speed="7.98"/>
        <PET time="1062.15" position="5.25,-6.17" type="17" value="0.17" speed="8.29"/>
    </conflict>
    <conflict begin="1065.50" end="1081.00" ego="av683" foe="sumo689">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="1067.80" position="-1.75,3.62" type="10" value="3.23" speed="7.53"/>
        <PET time="1073.39" position="-1.75,3.62" type="17" value="4.71" speed="8.30"/>
    </conflict>
    <conflict begin="1073.60" end="1084.40" ego="sumo697" foe="av690">
        <minTTC time="1075.90" position="-0.85,5.25" type="10" value="2.34" speed="13.07"/>
        <maxDRAC time="1076.10" position="-1.75,6.18" type="11" value="3.59" speed="12.60"/>
        <PET time="1081.08" position="-1.75,6.18" type="17" value="2.15" speed="6.93"/>
    </conflict>
    <conflict begin="1074.10" end="1088.60" ego="sumo698" foe="sumo697">
        <minTTC time="1075.50" position="-1.75,-0.85" type="10" value="2.80" speed="15.21"/>
        <maxDRAC time="1075.90" position="-2.65,-1.75" type="11" value="3.14" speed="14.40"/>
        <PET time="1084.47" position="-2.65,-1.75" type="17" value="1.26" speed="7.46"/>
    </conflict>
    <conflict begin="1073.60" end="1088.60" ego="av690" foe="sumo697">
        <minTTC time="1075.90" position="-0.85,5.25" type="11" value="2.34" speed="7.60"/>
        <maxDRAC time="1076.10" position="-1.75,6.18" type="10" value="3.59" speed="7.33"/>
        <PET time="1081.08" position="-1.75,6.18" type="17" value="2.15" speed="8.30"/>
    </conflict>
    <conflict begin="1066.30" end="1081.00" ego="sumo688" foe="sumo689">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="1067.50" position="-1.75,-4.35" type="10" value="2.63" speed="10.74"/>
        <PET time="1077.22" position="-2.65,-5.25" type="17" value="1.28" speed="7.16"/>
    </conflict>
    <conflict begin="1073.00" end="1088.90" ego="sumo688" foe="av694">
        <minTTC time="1077.60" position="5.25,-6.15" type="10" value="1.98" speed="5.89"/>
        <maxDRAC time="1076.90" position="5.25,-6.15" type="10" value="1.06" speed="4.50"/>
        <PET time="1079.58" position="5.25,-6.15" type="17" value="0.41" speed="10.67"/>
    </conflict>
    <conflict begin="1074.70" end="1091.20" ego="sumo696" foe="av691">
        <minTTC time="1080.20" position="1.75,-6.18" type="11" value="5.20" speed="5.61"/>
        <maxDRAC time="1083.50" position="5.25,-6.18" type="11" value="1.66" speed="6.63"/>
        <PET time="1087.45" position="5.25,-6.17" type="17" value="1.37" speed="6.65"/>
    </conflict>
    <conflict begin="1073.60" end="1091.20" ego="sumo697" foe="av691">
        <minTTC time="1074.70" position="-1.75,-4.33" type="11" value="3.89" speed="13.06"/>
        <maxDRAC time="1076.40" position="-1.75,-4.32" type="11" value="2.19" speed="11.27"/>
        <PET time="1083.78" position="-2.65,-5.25" type="17" value="0.18" speed="12.51"/>
    </conflict>
    <conflict begin="1074.60" end="1091.40" ego="av695" foe="sumo698">
        <minTTC time="1082.60" position="-5.25,-0.85" type="11" value="2.19" speed="4.46"/>
        <maxDRAC time="1075.80" position="-6.18,-1.75" type="10" value="3.07" speed="8.30"/>
        <PET time="1085.73" position="-5.25,-0.85" type="17" value="0.72" speed="8.20"/>
    </conflict>
    <conflict begin="1074.60" end="1091.40" ego="sumo698" foe="av695">
        <minTTC time="1082.60" position="-5.25,-0.85" type="10" value="2.19" speed="1.72"/>
        <maxDRAC time="1075.80" position="-6.18,-1.75" type="11" value="3.07" speed="14.85"/>
        <PET time="1085.73" position="-5.25,-0.85" type="17" value="0.72" speed="9.41"/>
    </conflict>
    <conflict begin="1073.60" end="1088.60" ego="av691" foe="sumo697">
        <minTTC time="1074.70" position="-1.75,-4.33" type="10" value="3.89" speed="8.23"/>
        <maxDRAC time="1076.40" position="-1.75,-4.32" type="10" value="2.19" speed="4.82"/>
        <PET time="1083.78" position="-2.65,-5.25" type="17" value="0.18" speed="6.44"/>
    </conflict>
    <conflict begin="1066.30" end="1084.20" ego="sumo689" foe="sumo688">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="1067.50" position="-1.75,-4.35" type="11" value="2.63" speed="13.89"/>
        <PET time="1077.22" position="-2.65,-5.25" type="17" value="1.28" speed="7.70"/>
    </conflict>
    <conflict begin="1073.00" end="1085.90" ego="sumo687" foe="av694">
        <minTTC time="1078.20" position="5.25,-0.18" type="10" value="2.10" speed="3.70"/>
        <maxDRAC time="1073.00" position="6.27,1.12" type="11" value="1.21" speed="5.96"/>
        <PET time="1080.30" position="5.25,-0.18" type="17" value="0.60" speed="9.83"/>
    </conflict>
    <conflict begin="1074.10" end="1091.40" ego="sumo697" foe="sumo698">
        <minTTC time="1075.50" position="-1.75,-0.85" type="11" value="2.80" speed="13.15"/>
        <maxDRAC time="1075.90" position="-2.65,-1.75" type="10" value="3.14" speed="13.07"/>
        <PET time="1084.47" position="-2.65,-1.75" type="17" value="1.26" speed="13.16"/>
    </conflict>
    <conflict begin="1074.70" end="1095.10" ego="av691" foe="sumo696">
        <minTTC time="1080.20" position="1.75,-6.18" type="10" value="5.20" speed="5.88"/>
        <maxDRAC time="1083.50" position="5.25,-6.18" type="10" value="1.66" speed="2.29"/>
        <PET time="1087.45" position="5.25,-6.17" type="17" value="1.37" speed="8.30"/>
    </conflict>
    <conflict begin="1086.60" end="1095.40" ego="sumo709" foe="av692">
        <minTTC time="1088.50" position="-3.62,-1.75" type="11" value="2.16" speed="14.03"/>
        <maxDRAC time="1088.50" position="-3.62,-1.75" type="11" value="3.25" speed="14.03"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="1078.30" end="1095.40" ego="sumo700" foe="av692">
        <minTTC time="1079.80" position="-1.75,1.12" type="11" value="3.58" speed="11.89"/>
        <maxDRAC time="1080.50" position="-1.75,1.12" type="11" value="1.50" speed="10.25"/>
        <PET time="1088.76" position="-0.25,-3.03" type="17" value="0.57" speed="10.55"/>
    </conflict>
    <conflict begin="1078.30" end="1093.90" ego="av692" foe="sumo700">
        <minTTC time="1079.80" position="-1.75,1.12" type="10" value="3.58" speed="4.91"/>
        <maxDRAC time="1080.50" position="-1.75,1.12" type="10" value="1.50" speed="5.22"/>
        <PET time="1088.76" position="-0.25,-3.03" type="17" value="0.57" speed="7.45"/>
    </conflict>
    <conflict begin="1073.60" end="1097.30" ego="av693" foe="av694">
        <minTTC time="1080.40" position="5.25,11.00" type="7" value="1.24" speed="5.82"/>
        <maxDRAC time="1080.40" position="5.25,11.00" type="7" value="3.34" speed="5.82"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="1073.00" end="1085.90" ego="av694" foe="sumo687">
        <minTTC time="1078.20" position="5.25,-0.18" type="11" value="2.10" speed="8.30"/>
        <maxDRAC time="1073.00" position="6.27,1.12" type="10" value="1.21" speed="8.30"/>
        <PET time="1080.30" position="5.25,-0.18" type="17" value="0.60" speed="3.71"/>
    </conflict>
    <conflict begin="1073.00" end="1084.20" ego="av694" foe="sumo688">
        <minTTC time="1077.60" position="5.25,-6.15" type="11" value="1.98" speed="8.30"/>
        <maxDRAC time="1076.90" position="5.25,-6.15" type="11" value="1.06" speed="8.30"/>
        <PET time="1079.58" position="5.25,-6.15" type="17" value="0.41" speed="8.30"/>
    </conflict>
    <conflict begin="1073.60" end="1097.30" ego="av694" foe="av693">
        <minTTC time="1080.40" position="5.25,11.00" type="6" value="1.24" speed="8.30"/>
        <maxDRAC time="1080.40" position="5.25,11.00" type="6" value="3.34" speed="8.30"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="1086.60" end="1101.90" ego="av692" foe="sumo709">
        <minTTC time="1088.50" position="-3.62,-1.75" type="10" value="2.16" speed="5.31"/>
        <maxDRAC time="1088.50" position="-3.62,-1.75" type="10" value="3.25" speed="5.31"/>
        <PET time="1097.27" position="-3.62,-1.75" type="17" value="7.78" speed="8.30"/>
    </conflict>
    <conflict begin="1086.60" end="1102.40" ego="sumo709" foe="sumo702">
        <minTTC time="1088.40" position="1.75,-2.65" type="10" value="3.57" speed="13.99"/>
        <maxDRAC time="1088.70" position="0.85,-1.75" type="11" value="2.88" speed="13.62"/>
        <PET time="1098.02" position="0.85,-1.75" type="17" value="1.49" speed="8.57"/>
    </conflict>
    <conflict begin="1080.20" end="1102.40" ego="av699" foe="sumo702">
        <minTTC time="1088.50" position="0.85,-5.25" type="11" value="3.32" speed="3.26"/>
        <maxDRAC time="1082.20" position="1.75,-6.17" type="10" value="1.19" speed="8.30"/>
        <PET time="1094.78" position="1.75,-6.18" type="17" value="1.50" speed="8.30"/>
    </conflict>
    <conflict begin="1091.80" end="1104.30" ego="av710" foe="sumo709">
        <minTTC time="1096.10" position="-5.25,-0.85" type="11" value="3.12" speed="8.30"/>
        <maxDRAC time="1095.80" position="-5.25,-0.85" type="11" value="0.73" speed="8.30"/>
        <PET time="1099.22" position="-5.25,-0.85" type="17" value="1.23" speed="8.30"/>
    </conflict>
    <conflict begin="1080.20" end="1098.80" ego="sumo702" foe="av699">
        <minTTC time="1088.50" position="0.85,-5.25" type="10" value="3.32" speed="3.98"/>
        <maxDRAC time="1082.20" position="1.75,-6.17" type="11" value="1.19" speed="9.42"/>
        <PET time="1094.78" position="1.75,-6.18" type="17" value="1.50" speed="6.67"/>
    </conflict>
    <conflict begin="1086.60" end="1102.40" ego="sumo702" foe="sumo709">
        <minTTC time="1088.40" position="1.75,-2.65" type="11" value="3.57" speed="3.79"/>
        <maxDRAC time="1088.70" position="0.85,-1.75" type="10" value="2.88" speed="4.40"/>
        <PET time="1098.02" position="0.85,-1.75" type="17" value="1.49" speed="12.00"/>
    </conflict>
    <conflict begin="1086.60" end="1107.10" ego="sumo709" foe="sumo703">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="1088.80" position="0.85,-1.75" type="11" value="2.43" speed="13.17"/>
        <PET time="1100.25" position="1.75,-2.65" type="17" value="1.36" speed="13.42"/>
    </conflict>
    <conflict begin="1086.60" end="1107.50" ego="sumo709" foe="sumo704">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="1088.90" position="4.35,-1.75" type="11" value="2.39" speed="12.72"/>
        <PET time="1100.54" position="5.25,-2.65" type="17" value="1.26" speed="14.04"/>
    </conflict>
    <conflict begin="1091.80" end="1104.30" ego="sumo709" foe="av710">
        <minTTC time="1096.10" position="-5.25,-0.85" type="10" value="3.12" speed="2.88"/>
        <maxDRAC time="1095.80" position="-5.25,-0.85" type="10" value="0.73" speed="2.28"/>
        <PET time="1099.22" position="-5.25,-0.85" type="17" value="1.23" speed="10.80"/>
    </conflict>
    <conflict begin="1091.60" end="1111.10" ego="sumo712" foe="av705">
        <minTTC time="1102.30" position="5.25,-2.65" type="10" value="2.62" speed="5.29"/>
        <maxDRAC time="1093.60" position="4.33,-5.25" type="11" value="2.50" speed="13.85"/>
        <PET time="1104.35" position="5.25,-2.65" type="17" value="0.04" speed="10.53"/>
    </conflict>
    <conflict begin="1086.60" end="1104.30" ego="sumo703" foe="sumo709">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="1088.80" position="0.85,-1.75" type="10" value="2.43" speed="4.01"/>
        <PET time="1100.25" position="1.75,-2.65" type="17" value="1.36" speed="7.56"/>
    </conflict>
    <conflict begin="1091.60" end="1112.10" ego="sumo712" foe="sumo707">
        <minTTC time="1100.40" position="0.85,-1.75" type="11" value="6.69" speed="1.66"/>
        <maxDRAC time="1095.10" position="0.85,-5.25" type="11" value="1.01" speed="7.12"/>
        <PET time="1105.16" position="1.75,-2.65" type="17" value="1.24" speed="12.64"/>
    </conflict>
    <conflict begin="1086.60" end="1104.30" ego="sumo704" foe="sumo709">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="1088.90" position="4.35,-1.75" type="10" value="2.39" speed="5.97"/>
        <PET time="1100.54" position="5.25,-2.65" type="17" value="1.26" speed="7.47"/>
    </conflict>
    <conflict begin="1091.60" end="1109.30" ego="sumo707" foe="sumo712">
        <minTTC time="1100.40" position="0.85,-1.75" type="10" value="6.69" speed="4.11"/>
        <maxDRAC time="1095.10" position="0.85,-5.25" type="10" value="1.01" speed="2.27"/>
        <PET time="1105.16" position="1.75,-2.65" type="17" value="1.24" speed="7.48"/>
    </conflict>
    <conflict begin="1091.60" end="1109.30" ego="av705" foe="sumo712">
        <minTTC time="1102.30" position="5.25,-2.65" type="11" value="2.62" speed="3.72"/>
        <maxDRAC time="1093.60" position="4.33,-5.25" type="10" value="2.50" speed="3.92"/>
        <PET time="1104.35" position="5.25,-2.65" type="17" value="0.04" speed="8.29"/>
    </conflict>
    <conflict begin="1119.40" end="1133.50" ego="av719" foe="sumo721">
        <minTTC time="1124.50" position="-0.18,-5.25" type="11" value="3.12" speed="7.14"/>
        <maxDRAC time="1121.60" position="1.12,-6.27" type="10" value="2.52" speed="8.30"/>
        <PET time="1127.77" position="-0.18,-5.25" type="17" value="0.60" speed="8.30"/>
    </conflict>
    <conflict begin="1119.40" end="1134.20" ego="sumo721" foe="av719">
        <minTTC time="1124.50" position="-0.18,-5.25" type="10" value="3.12" speed="1.47"/>
        <maxDRAC time="1121.60" position="1.12,-6.27" type="11" value="2.52" speed="10.09"/>
        <PET time="1127.77" position="-0.18,-5.25" type="17" value="0.60" speed="7.55"/>
    </conflict>
    <conflict begin="1119.40" end="1136.40" ego="sumo721" foe="av720">
        <minTTC time="1126.10" position="-5.25,1.87" type="10" value="2.46" speed="4.68"/>
        <maxDRAC time="1121.60" position="-4.28,0.45" type="11" value="2.02" speed="10.09"/>
        <PET time="1129.35" position="-5.25,1.87" type="17" value="0.95" speed="10.71"/>
    </conflict>
    <conflict begin="1121.40" end="1136.40" ego="av723" foe="av720">
        <minTTC time="1127.90" position="-4.32,5.25" type="13" value="1.46" speed="7.68"/>
        <maxDRAC time="1127.80" position="-4.32,5.25" type="13" value="2.74" speed="8.10"/>
        <PET time="1132.02" position="-4.32,5.25" type="17" value="2.21" speed="7.99"/>
    </conflict>
    <conflict begin="1119.40" end="1133.50" ego="av720" foe="sumo721">
        <minTTC time="1126.10" position="-5.25,1.87" type="11" value="2.46" speed="3.63"/>
        <maxDRAC time="1121.60" position="-4.28,0.45" type="10" value="2.02" speed="8.30"/>
        <PET time="1129.35" position="-5.25,1.87" type="17" value="0.95" speed="6.87"/>
    </conflict>
    <conflict begin="1121.40" end="1138.00" ego="av720" foe="av723">
        <minTTC time="1127.90" position="-4.32,5.25" type="12" value="1.46" speed="2.95"/>
        <maxDRAC time="1127.80" position="-4.32,5.25" type="12" value="2.74" speed="3.56"/>
        <PET time="1132.02" position="-4.32,5.25" type="17" value="2.21" speed="8.29"/>
    </conflict>
    <conflict begin="1135.90" end="1149.60" ego="sumo730" foe="sumo729">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="1136.90" position="1.75,-6.15" type="10" value="3.70" speed="13.01"/>
        <PET time="1144.96" position="4.35,-5.25" type="17" value="1.72" speed="9.42"/>
    </conflict>
    <conflict begin="1137.10" end="1150.80" ego="sumo730" foe="sumo733">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="1138.30" position="-2.65,-5.25" type="11" value="3.10" speed="12.76"/>
        <PET time="1146.60" position="-1.75,-4.35" type="17" value="1.67" speed="12.91"/>
    </conflict>
    <conflict begin="1137.10" end="1150.80" ego="sumo733" foe="sumo730">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="1138.30" position="-2.65,-5.25" type="10" value="3.10" speed="14.10"/>
        <PET time="1146.60" position="-1.75,-4.35" type="17" value="1.67" speed="9.22"/>
    </conflict>
    <conflict begin="1137.20" end="1150.80" ego="sumo734" foe="sumo730">
        <minTTC time="1137.50" position="0.85,-5.25" type="10" value="3.09" speed="14.14"/>
        <maxDRAC time="1139.20" position="0.85,-5.25" type="10" value="1.83" speed="9.63"/>
        <PET time="1146.81" position="1.75,-6.15" type="17" value="1.46" speed="6.59"/>
    </conflict>
    <conflict begin="1135.90" end="1149.60" ego="sumo729" foe="sumo730">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="1136.90" position="1.75,-6.15" type="11" value="3.70" speed="13.99"/>
        <PET time="1144.96" position="4.35,-5.25" type="17" value="1.72" speed="11.68"/>
    </conflict>
    <conflict begin="1137.20" end="1154.40" ego="sumo730" foe="sumo734">
        <minTTC time="1137.50" position="0.85,-5.25" type="11" value="3.09" speed="13.00"/>
        <maxDRAC time="1139.20" position="0.85,-5.25" type="11" value="1.83" speed="8.81"/>
        <PET time="1146.81" position="1.75,-6.15" type="17" value="1.46" speed="13.01"/>
    </conflict>
    <conflict begin="1163.10" end="1176.50" ego="sumo746" foe="av742">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="1164.70" position="1.75,-6.18" type="11" value="3.43" speed="14.85"/>
        <PET time="1172.61" position="1.75,-6.17" type="17" value="1.63" speed="6.10"/>
    </conflict>
    <conflict begin="1162.20" end="1173.90" ego="av742" foe="av739">
        <minTTC time="1166.10" position="-6.18,-5.25" type="11" value="2.67" speed="8.30"/>
        <maxDRAC time="1166.10" position="-6.18,-5.25" type="11" value="0.07" speed="8.30"/>
        <PET time="1168.90" position="-6.17,-5.25" type="17" value="0.10" speed="6.43"/>
    </conflict>
    <conflict begin="1166.20" end="1180.40" ego="sumo746" foe="av745">
        <minTTC time="1171.40" position="1.75,-3.62" type="11" value="4.07" speed="1.41"/>
        <maxDRAC time="1166.20" position="1.75,-3.62" type="11" value="1.64" speed="8.17"/>
        <PET time="1174.80" position="3.65,0.10" type="17" value="0.42" speed="9.48"/>
    </conflict>
    <conflict begin="1163.10" end="1180.40" ego="av742" foe="sumo746">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="1164.70" position="1.75,-6.18" type="10" value="3.43" speed="8.30"/>
        <PET time="1172.61" position="1.75,-6.17" type="17" value="1.63" speed="8.30"/>
    </conflict>
    <conflict begin="1166.20" end="1180.40" ego="av745" foe="sumo746">
        <minTTC time="1171.40" position="1.75,-3.62" type="10" value="4.07" speed="8.05"/>
        <maxDRAC time="1166.20" position="1.75,-3.62" type="10" value="1.64" speed="8.30"/>
        <PET time="1174.80" position="3.65,0.10" type="17" value="0.42" speed="7.48"/>
    </conflict>
    <conflict begin="1162.20" end="1176.50" ego="av739" foe="av742">
        <minTTC time="1166.10" position="-6.18,-5.25" type="10" value="2.67" speed="8.30"/>
        <maxDRAC time="1166.10" position="-6.18,-5.25" type="10" value="0.07" speed="8.30"/>
        <PET time="1168.90" position="-6.17,-5.25" type="17" value="0.10" speed="8.30"/>
    </conflict>
    <conflict begin="1171.90" end="1186.90" ego="sumo753" foe="sumo748">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="1171.90" position="0.85,-1.75" type="10" value="1.84" speed="14.15"/>
        <PET time="1182.77" position="1.75,-2.65" type="17" value="1.28" speed="7.48"/>
    </conflict>
    <conflict begin="1168.60" end="1185.80" ego="av740" foe="sumo748">
        <minTTC time="1169.50" position="-6.17,-1.75" type="10" value="3.08" speed="7.81"/>
        <maxDRAC time="1170.90" position="-6.18,-1.75" type="10" value="3.65" speed="1.13"/>
        <PET time="1179.28" position="-6.18,-1.75" type="17" value="5.56" speed="8.30"/>
    </conflict>
    <conflict begin="1168.60" end="1179.30" ego="sumo748" foe="av740">
        <minTTC time="1169.50" position="-6.17,-1.75" type="11" value="3.08" speed="13.63"/>
        <maxDRAC time="1170.90" position="-6.18,-1.75" type="11" value="3.65" speed="12.97"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="1168.60" end="1184.30" ego="sumo748" foe="sumo749">
        <minTTC time="1169.90" position="-2.65,-1.75" type="11" value="2.94" speed="13.64"/>
        <maxDRAC time="1170.00" position="-1.75,-0.85" type="10" value="2.81" speed="13.56"/>
        <PET time="1180.01" position="-2.65,-1.75" type="17" value="1.23" speed="7.55"/>
    </conflict>
    <conflict begin="1171.90" end="1189.70" ego="sumo748" foe="sumo753">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="1171.90" position="0.85,-1.75" type="11" value="1.84" speed="8.49"/>
        <PET time="1182.77" position="1.75,-2.65" type="17" value="1.28" speed="13.05"/>
    </conflict>
    <conflict begin="1171.70" end="1189.00" ego="sumo750" foe="sumo751">
        <minTTC time="1172.00" position="-5.25,-0.85" type="10" value="4.84" speed="8.90"/>
        <maxDRAC time="1172.10" position="-6.15,-1.75" type="11" value="1.31" speed="8.59"/>
        <PET time="1184.81" position="-2.65,-1.75" type="17" value="1.29" speed="7.96"/>
    </conflict>
    <conflict begin="1171.70" end="1191.70" ego="sumo751" foe="sumo750">
        <minTTC time="1172.00" position="-5.25,-0.85" type="11" value="4.84" speed="12.02"/>
        <maxDRAC time="1172.10" position="-6.15,-1.75" type="10" value="1.31" speed="11.97"/>
        <PET time="1184.81" position="-2.65,-1.75" type="17" value="1.29" speed="12.03"/>
    </conflict>
    <conflict begin="1176.60" end="1189.70" ego="sumo753" foe="av754">
        <minTTC time="1181.30" position="0.85,-5.25" type="10" value="2.87" speed="2.55"/>
        <maxDRAC time="1181.30" position="0.85,-5.25" type="10" value="0.85" speed="2.55"/>
        <PET time="1184.37" position="0.85,-5.25" type="17" value="1.06" speed="9.87"/>
    </conflict>
    <conflict begin="1176.60" end="1190.60" ego="sumo751" foe="av754">
        <minTTC time="1183.40" position="-2.65,-5.25" type="12" value="0.57" speed="8.02"/>
        <maxDRAC time="1181.70" position="-2.65,-5.25" type="10" value="1.19" speed="4.81"/>
        <PET time="1183.95" position="-2.65,-5.25" type="17" value="0.02" speed="10.85"/>
    </conflict>
    <conflict begin="1168.60" end="1186.90" ego="sumo749" foe="sumo748">
        <minTTC time="1169.90" position="-2.65,-1.75" type="10" value="2.94" speed="14.99"/>
        <maxDRAC time="1170.00" position="-1.75,-0.85" type="11" value="2.81" speed="14.54"/>
        <PET time="1180.01" position="-2.65,-1.75" type="17" value="1.23" speed="8.12"/>
    </conflict>
    <conflict begin="1182.50" end="1195.60" ego="sumo761" foe="av755">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="1184.60" position="1.75,-6.18" type="11" value="3.43" speed="13.51"/>
        <PET time="1191.66" position="1.75,-6.17" type="17" value="1.54" speed="6.29"/>
    </conflict>
    <conflict begin="1183.40" end="1199.40" ego="sumo761" foe="sumo762">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="1184.60" position="1.75,-2.65" type="11" value="3.16" speed="13.51"/>
        <PET time="1195.01" position="0.85,-1.75" type="17" value="1.51" speed="12.11"/>
    </conflict>
    <conflict begin="1183.40" end="1199.40" ego="sumo762" foe="sumo761">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="1184.60" position="1.75,-2.65" type="10" value="3.16" speed="13.71"/>
        <PET time="1195.01" position="0.85,-1.75" type="17" value="1.51" speed="8.53"/>
    </conflict>
    <conflict begin="1176.60" end="1189.00" ego="av754" foe="sumo751">
        <minTTC time="1183.40" position="-2.65,-5.25" type="13" value="0.57" speed="8.05"/>
        <maxDRAC time="1181.70" position="-2.65,-5.25" type="11" value="1.19" speed="6.92"/>
        <PET time="1183.95" position="-2.65,-5.25" type="17" value="0.02" speed="8.30"/>
    </conflict>
    <conflict begin="1176.60" end="1189.70" ego="av754" foe="sumo753">
        <minTTC time="1181.30" position="0.85,-5.25" type="11" value="2.87" speed="7.89"/>
        <maxDRAC time="1181.30" position="0.85,-5.25" type="11" value="0.85" speed="7.89"/>
        <PET time="1184.37" position="0.85,-5.25" type="17" value="1.06" speed="8.30"/>
    </conflict>
    <conflict begin="1188.10" end="1203.00" ego="sumo765" foe="av760">
        <minTTC time="1195.00" position="-0.10,3.65" type="10" value="2.38" speed="3.27"/>
        <maxDRAC time="1190.10" position="3.62,1.75" type="11" value="3.39" speed="13.71"/>
        <PET time="1197.37" position="-0.10,3.65" type="17" value="0.33" speed="10.38"/>
    </conflict>
    <conflict begin="1189.80" end="1204.80" ego="sumo765" foe="av763">
        <minTTC time="1196.00" position="-5.25,2.65" type="10" value="2.83" speed="5.12"/>
        <maxDRAC time="1190.10" position="-4.33,1.75" type="11" value="2.39" speed="13.71"/>
        <PET time="1198.05" position="-5.25,2.65" type="17" value="0.05" speed="10.96"/>
    </conflict>
    <conflict begin="1182.50" end="1199.40" ego="av755" foe="sumo761">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="1184.60" position="1.75,-6.18" type="10" value="3.43" speed="8.30"/>
        <PET time="1191.66" position="1.75,-6.17" type="17" value="1.54" speed="8.30"/>
    </conflict>
    <conflict begin="1185.00" end="1201.30" ego="sumo762" foe="av759">
        <minTTC time="1192.20" position="-6.17,-1.75" type="11" value="3.72" speed="1.12"/>
        <maxDRAC time="1185.80" position="-6.18,-1.75" type="11" value="2.51" speed="12.02"/>
        <PET time="1195.25" position="-5.25,-0.85" type="17" value="0.27" speed="8.90"/>
    </conflict>
    <conflict begin="1196.00" end="1208.50" ego="sumo770" foe="av766">
        <minTTC time="1202.40" position="-4.85,-0.73" type="13" value="5.14" speed="1.10"/>
        <maxDRAC time="1198.60" position="-4.85,-0.73" type="11" value="2.76" speed="11.13"/>
        <PET time="1204.62" position="-4.85,-0.73" type="17" value="1.49" speed="6.98"/>
    </conflict>
    <conflict begin="1188.10" end="1203.00" ego="av760" foe="sumo765">
        <minTTC time="1195.00" position="-0.10,3.65" type="11" value="2.38" speed="1.78"/>
        <maxDRAC time="1190.10" position="3.62,1.75" type="10" value="3.39" speed="8.30"/>
        <PET time="1197.37" position="-0.10,3.65" type="17" value="0.33" speed="7.23"/>
    </conflict>
    <conflict begin="1200.30" end="1208.50" ego="sumo775" foe="av766">
        <minTTC time="1200.30" position="-1.75,1.12" type="11" value="3.60" speed="16.33"/>
        <maxDRAC time="1201.80" position="-1.75,1.12" type="11" value="3.29" speed="15.08"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="1185.00" end="1201.30" ego="av759" foe="sumo762">
        <minTTC time="1192.20" position="-6.17,-1.75" type="10" value="3.72" speed="6.62"/>
        <maxDRAC time="1185.80" position="-6.18,-1.75" type="10" value="2.51" speed="8.30"/>
        <PET time="1195.25" position="-5.25,-0.85" type="17" value="0.27" speed="8.09"/>
    </conflict>
    <conflict begin="1189.80" end="1203.00" ego="av763" foe="sumo765">
        <minTTC time="1196.00" position="-5.25,2.65" type="11" value="2.83" speed="4.06"/>
        <maxDRAC time="1190.10" position="-4.33,1.75" type="10" value="2.39" speed="8.30"/>
        <PET time="1198.05" position="-5.25,2.65" type="17" value="0.05" speed="8.30"/>
    </conflict>
    <conflict begin="1200.30" end="1213.80" ego="sumo775" foe="sumo768">
        <minTTC time="1201.60" position="-1.75,1.10" type="11" value="2.36" speed="15.98"/>
        <maxDRAC time="1201.70" position="-1.75,1.10" type="11" value="3.12" speed="15.53"/>
        <PET time="1209.78" position="-1.75,1.10" type="17" value="1.70" speed="8.00"/>
    </conflict>
    <conflict begin="1199.40" end="1213.80" ego="av769" foe="sumo768">
        <minTTC time="1205.50" position="-4.28,0.45" type="10" value="4.67" speed="7.36"/>
        <maxDRAC time="1205.60" position="-5.25,1.87" type="11" value="1.53" speed="6.91"/>
        <PET time="1208.88" position="-5.25,1.87" type="17" value="0.13" speed="7.51"/>
    </conflict>
    <conflict begin="1196.00" end="1211.80" ego="av766" foe="sumo770">
        <minTTC time="1202.40" position="-4.85,-0.73" type="12" value="5.14" speed="7.20"/>
        <maxDRAC time="1198.60" position="-4.85,-0.73" type="10" value="2.76" speed="5.36"/>
        <PET time="1204.62" position="-4.85,-0.73" type="17" value="1.49" speed="8.30"/>
    </conflict>
    <conflict begin="1200.30" end="1215.10" ego="av766" foe="sumo775">
        <minTTC time="1200.30" position="-1.75,1.12" type="10" value="3.60" speed="4.72"/>
        <maxDRAC time="1201.80" position="-1.75,1.12" type="10" value="3.29" speed="7.31"/>
        <PET time="1209.78" position="-1.75,1.12" type="17" value="7.03" speed="8.30"/>
    </conflict>
    <conflict begin="1199.40" end="1215.70" ego="sumo768" foe="av769">
        <minTTC time="1205.50" position="-4.28,0.45" type="11" value="4.67" speed="2.59"/>
        <maxDRAC time="1205.60" position="-5.25,1.87" type="10" value="1.53" speed="2.79"/>
        <PET time="1208.88" position="-5.25,1.87" type="17" value="0.13" speed="10.94"/>
    </conflict>
    <conflict begin="1200.30" end="1216.40" ego="sumo768" foe="sumo775">
        <minTTC time="1201.60" position="-1.75,1.10" type="10" value="2.36" speed="6.74"/>
        <maxDRAC time="1201.70" position="-1.75,1.10" type="10" value="3.12" speed="6.81"/>
        <PET time="1209.78" position="-1.75,1.10" type="17" value="1.70" speed="12.75"/>
    </conflict>
</SSMLog>
