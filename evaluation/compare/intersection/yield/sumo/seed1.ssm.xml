<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-24T02:15:11.685223+00:00 by Eclipse SUMO libsumo 1.28.0
<libsumoConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/libsumoConfiguration.xsd">

    <input>
        <net-file value="/work/main/networks/intersection.net.xml"/>
        <route-files value="/work/main/routes/intersection.rou.xml,/tmp/mach3-sumo-z7dn44_p/intersection.background.rou.xml"/>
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
    <conflict begin="27.40" end="38.90" ego="sumo9" foe="av5">
        <minTTC time="28.60" position="-0.85,5.25" type="10" value="2.28" speed="12.70"/>
        <maxDRAC time="30.00" position="-1.75,6.18" type="11" value="3.26" speed="12.08"/>
        <PET time="34.80" position="-1.75,6.18" type="17" value="1.41" speed="7.07"/>
    </conflict>
    <conflict begin="27.40" end="42.30" ego="av5" foe="sumo9">
        <minTTC time="28.60" position="-0.85,5.25" type="11" value="2.28" speed="8.10"/>
        <maxDRAC time="30.00" position="-1.75,6.18" type="10" value="3.26" speed="3.78"/>
        <PET time="34.80" position="-1.75,6.18" type="17" value="1.41" speed="8.29"/>
    </conflict>
    <conflict begin="36.70" end="49.00" ego="sumo15" foe="av11">
        <minTTC time="39.10" position="0.85,-5.25" type="10" value="1.44" speed="12.12"/>
        <maxDRAC time="40.10" position="1.75,-6.18" type="11" value="3.08" speed="9.40"/>
        <PET time="45.04" position="1.75,-6.18" type="17" value="1.60" speed="4.86"/>
    </conflict>
    <conflict begin="39.20" end="49.00" ego="sumo16" foe="av11">
        <minTTC time="41.40" position="5.25,-6.18" type="11" value="1.82" speed="13.37"/>
        <maxDRAC time="41.50" position="5.25,-6.18" type="11" value="3.37" speed="12.92"/>
        <PET time="46.44" position="5.25,-6.17" type="17" value="2.55" speed="6.99"/>
    </conflict>
    <conflict begin="39.20" end="51.00" ego="sumo16" foe="av12">
        <minTTC time="45.30" position="5.25,-1.90" type="13" value="3.84" speed="2.11"/>
        <maxDRAC time="41.80" position="5.25,-1.90" type="11" value="2.56" speed="11.58"/>
        <PET time="47.24" position="5.25,-1.90" type="17" value="1.33" speed="7.90"/>
    </conflict>
    <conflict begin="38.60" end="52.80" ego="sumo15" foe="av13">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="39.60" position="1.75,4.32" type="11" value="2.13" speed="11.62"/>
        <PET time="48.07" position="1.75,4.32" type="17" value="1.20" speed="8.08"/>
    </conflict>
    <conflict begin="38.60" end="52.80" ego="av13" foe="sumo15">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="39.60" position="1.75,4.32" type="10" value="2.13" speed="8.30"/>
        <PET time="48.07" position="1.75,4.32" type="17" value="1.20" speed="8.30"/>
    </conflict>
    <conflict begin="36.70" end="54.10" ego="av11" foe="sumo15">
        <minTTC time="39.10" position="0.85,-5.25" type="11" value="1.44" speed="7.68"/>
        <maxDRAC time="40.10" position="1.75,-6.18" type="10" value="3.08" speed="2.52"/>
        <PET time="45.04" position="1.75,-6.18" type="17" value="1.60" speed="8.30"/>
    </conflict>
    <conflict begin="39.00" end="54.00" ego="av11" foe="sumo16">
        <minTTC time="41.40" position="5.25,-6.18" type="10" value="1.82" speed="2.90"/>
        <maxDRAC time="41.50" position="5.25,-6.18" type="10" value="3.37" speed="2.88"/>
        <PET time="46.44" position="5.25,-6.17" type="17" value="2.55" speed="8.30"/>
    </conflict>
    <conflict begin="39.20" end="54.00" ego="av12" foe="sumo16">
        <minTTC time="45.30" position="5.25,-1.90" type="12" value="3.84" speed="7.49"/>
        <maxDRAC time="41.80" position="5.25,-1.90" type="10" value="2.56" speed="5.52"/>
        <PET time="47.24" position="5.25,-1.90" type="17" value="1.33" speed="7.37"/>
    </conflict>
    <conflict begin="49.80" end="63.50" ego="sumo18" foe="av19">
        <minTTC time="54.60" position="-6.15,-5.25" type="10" value="1.78" speed="6.38"/>
        <maxDRAC time="49.80" position="-5.25,-4.32" type="11" value="1.13" speed="6.93"/>
        <PET time="56.38" position="-6.15,-5.25" type="17" value="0.34" speed="11.55"/>
    </conflict>
    <conflict begin="57.00" end="69.10" ego="av21" foe="av20">
        <minTTC time="60.90" position="5.25,-6.18" type="11" value="2.68" speed="8.28"/>
        <maxDRAC time="60.90" position="5.25,-6.18" type="11" value="0.73" speed="8.28"/>
        <PET time="64.23" position="5.25,-6.17" type="17" value="0.23" speed="6.64"/>
    </conflict>
    <conflict begin="49.80" end="61.10" ego="av19" foe="sumo18">
        <minTTC time="54.60" position="-6.15,-5.25" type="11" value="1.78" speed="8.30"/>
        <maxDRAC time="49.80" position="-5.25,-4.32" type="10" value="1.13" speed="8.30"/>
        <PET time="56.38" position="-6.15,-5.25" type="17" value="0.34" speed="8.30"/>
    </conflict>
    <conflict begin="57.00" end="71.80" ego="av20" foe="av21">
        <minTTC time="60.90" position="5.25,-6.18" type="10" value="2.68" speed="8.30"/>
        <maxDRAC time="60.90" position="5.25,-6.18" type="10" value="0.73" speed="8.30"/>
        <PET time="64.23" position="5.25,-6.17" type="17" value="0.23" speed="8.30"/>
    </conflict>
    <conflict begin="60.20" end="75.90" ego="av23" foe="sumo28">
        <minTTC time="67.20" position="-5.25,1.90" type="12" value="3.12" speed="7.50"/>
        <maxDRAC time="62.10" position="-5.25,1.90" type="10" value="3.03" speed="8.30"/>
        <PET time="69.03" position="-5.25,1.90" type="17" value="1.22" speed="8.30"/>
    </conflict>
    <conflict begin="60.20" end="72.90" ego="sumo28" foe="av23">
        <minTTC time="67.20" position="-5.25,1.90" type="13" value="3.12" speed="2.19"/>
        <maxDRAC time="62.10" position="-5.25,1.90" type="11" value="3.03" speed="13.99"/>
        <PET time="69.03" position="-5.25,1.90" type="17" value="1.22" speed="7.28"/>
    </conflict>
    <conflict begin="64.20" end="83.00" ego="sumo36" foe="av25">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="65.40" position="1.12,1.75" type="11" value="3.07" speed="15.73"/>
        <PET time="80.68" position="-3.03,0.25" type="17" value="7.76" speed="9.28"/>
    </conflict>
    <conflict begin="65.40" end="81.60" ego="sumo36" foe="av26">
        <minTTC time="72.00" position="-5.25,2.65" type="10" value="1.87" speed="6.36"/>
        <maxDRAC time="65.40" position="-4.33,1.75" type="11" value="2.64" speed="15.73"/>
        <PET time="74.28" position="-5.25,2.65" type="17" value="0.74" speed="13.32"/>
    </conflict>
    <conflict begin="65.40" end="81.60" ego="av24" foe="av26">
        <minTTC time="68.80" position="-4.32,5.25" type="11" value="2.80" speed="7.33"/>
        <maxDRAC time="69.40" position="-5.25,6.18" type="10" value="1.43" speed="6.10"/>
        <PET time="73.66" position="-5.25,6.18" type="17" value="1.30" speed="8.30"/>
    </conflict>
    <conflict begin="65.50" end="81.50" ego="av24" foe="sumo34">
        <minTTC time="69.10" position="-0.85,5.25" type="11" value="2.25" speed="6.68"/>
        <maxDRAC time="69.20" position="-1.75,6.18" type="10" value="3.17" speed="6.45"/>
        <PET time="73.96" position="-1.75,6.17" type="17" value="2.03" speed="8.30"/>
    </conflict>
    <conflict begin="64.20" end="78.60" ego="av25" foe="sumo36">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="65.40" position="1.12,1.75" type="10" value="3.07" speed="8.30"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="68.30" end="86.20" ego="av25" foe="sumo39">
        <minTTC time="74.80" position="-3.65,-0.10" type="11" value="2.54" speed="7.48"/>
        <maxDRAC time="74.90" position="-1.75,3.62" type="10" value="1.13" speed="7.47"/>
        <PET time="80.55" position="-3.65,-0.10" type="17" value="0.34" speed="6.89"/>
    </conflict>
    <conflict begin="65.50" end="77.40" ego="sumo34" foe="av24">
        <minTTC time="69.10" position="-0.85,5.25" type="10" value="2.25" speed="10.34"/>
        <maxDRAC time="69.20" position="-1.75,6.18" type="11" value="3.17" speed="9.91"/>
        <PET time="73.96" position="-1.75,6.17" type="17" value="2.03" speed="6.67"/>
    </conflict>
    <conflict begin="68.30" end="87.40" ego="sumo39" foe="av25">
        <minTTC time="74.80" position="-3.65,-0.10" type="10" value="2.54" speed="5.05"/>
        <maxDRAC time="74.90" position="-1.75,3.62" type="11" value="1.13" speed="4.82"/>
        <PET time="80.55" position="-3.65,-0.10" type="17" value="0.34" speed="10.10"/>
    </conflict>
    <conflict begin="68.30" end="88.50" ego="sumo39" foe="av31">
        <minTTC time="68.80" position="-2.65,-5.25" type="10" value="5.57" speed="12.87"/>
        <maxDRAC time="69.30" position="-1.75,-4.33" type="11" value="1.52" speed="12.71"/>
        <PET time="81.85" position="-2.65,-5.25" type="17" value="0.69" speed="12.36"/>
    </conflict>
    <conflict begin="65.40" end="77.40" ego="av26" foe="av24">
        <minTTC time="68.80" position="-4.32,5.25" type="10" value="2.80" speed="8.30"/>
        <maxDRAC time="69.40" position="-5.25,6.18" type="11" value="1.43" speed="8.10"/>
        <PET time="73.66" position="-5.25,6.18" type="17" value="1.30" speed="5.00"/>
    </conflict>
    <conflict begin="65.40" end="78.60" ego="av26" foe="sumo36">
        <minTTC time="72.00" position="-5.25,2.65" type="11" value="1.87" speed="6.09"/>
        <maxDRAC time="65.40" position="-4.33,1.75" type="10" value="2.64" speed="8.30"/>
        <PET time="74.28" position="-5.25,2.65" type="17" value="0.74" speed="5.63"/>
    </conflict>
    <conflict begin="72.40" end="90.30" ego="sumo41" foe="av38">
        <minTTC time="80.50" position="-5.25,-0.85" type="10" value="2.21" speed="4.56"/>
        <maxDRAC time="80.50" position="-5.25,-0.85" type="10" value="1.06" speed="4.56"/>
        <PET time="86.23" position="-6.17,-1.75" type="17" value="1.45" speed="6.67"/>
    </conflict>
    <conflict begin="71.00" end="94.60" ego="av38" foe="av32">
        <minTTC time="82.90" position="-6.18,-5.25" type="10" value="2.51" speed="4.28"/>
        <maxDRAC time="82.90" position="-6.18,-5.25" type="10" value="0.92" speed="4.28"/>
        <PET time="85.95" position="-6.17,-5.25" type="17" value="0.74" speed="8.30"/>
    </conflict>
    <conflict begin="72.40" end="93.90" ego="av38" foe="sumo41">
        <minTTC time="80.50" position="-5.25,-0.85" type="11" value="2.21" speed="5.15"/>
        <maxDRAC time="80.50" position="-5.25,-0.85" type="11" value="1.06" speed="5.15"/>
        <PET time="86.23" position="-6.17,-1.75" type="17" value="1.45" speed="8.30"/>
    </conflict>
    <conflict begin="77.60" end="98.30" ego="sumo44" foe="av35">
        <minTTC time="89.40" position="-1.87,-5.25" type="10" value="2.54" speed="4.55"/>
        <maxDRAC time="80.10" position="-0.45,-4.28" type="11" value="0.98" speed="10.73"/>
        <PET time="91.66" position="-1.87,-5.25" type="17" value="0.13" speed="10.85"/>
    </conflict>
    <conflict begin="84.20" end="98.30" ego="sumo47" foe="av35">
        <minTTC time="84.90" position="-1.75,-4.33" type="11" value="3.61" speed="14.89"/>
        <maxDRAC time="87.40" position="-1.75,-4.32" type="11" value="1.06" speed="7.99"/>
        <PET time="93.09" position="-5.25,-4.33" type="17" value="1.16" speed="8.88"/>
    </conflict>
    <conflict begin="85.80" end="99.00" ego="av46" foe="sumo47">
        <minTTC time="90.50" position="-4.35,5.25" type="11" value="3.14" speed="8.30"/>
        <maxDRAC time="86.10" position="-1.75,6.18" type="10" value="2.69" speed="8.30"/>
        <PET time="93.64" position="-4.35,5.25" type="17" value="1.09" speed="8.30"/>
    </conflict>
    <conflict begin="85.90" end="99.50" ego="sumo49" foe="av46">
        <minTTC time="90.50" position="0.18,5.25" type="10" value="2.60" speed="7.98"/>
        <maxDRAC time="90.60" position="-1.12,6.27" type="11" value="2.62" speed="7.65"/>
        <PET time="95.35" position="-1.12,6.27" type="17" value="1.50" speed="6.52"/>
    </conflict>
    <conflict begin="85.90" end="99.50" ego="av46" foe="sumo49">
        <minTTC time="90.50" position="0.18,5.25" type="11" value="2.60" speed="8.30"/>
        <maxDRAC time="90.60" position="-1.12,6.27" type="10" value="2.62" speed="8.30"/>
        <PET time="95.35" position="-1.12,6.27" type="17" value="1.50" speed="8.30"/>
    </conflict>
    <conflict begin="68.30" end="86.20" ego="av31" foe="sumo39">
        <minTTC time="68.80" position="-2.65,-5.25" type="11" value="5.57" speed="8.30"/>
        <maxDRAC time="69.30" position="-1.75,-4.33" type="10" value="1.52" speed="8.09"/>
        <PET time="81.85" position="-2.65,-5.25" type="17" value="0.69" speed="8.30"/>
    </conflict>
    <conflict begin="93.00" end="102.80" ego="sumo50" foe="sumo49">
        <minTTC time="94.80" position="1.75,-1.10" type="11" value="2.28" speed="14.59"/>
        <maxDRAC time="94.90" position="1.75,-1.10" type="11" value="3.08" speed="14.24"/>
        <PET time="101.10" position="1.75,-1.10" type="17" value="3.97" speed="8.19"/>
    </conflict>
    <conflict begin="85.80" end="99.50" ego="sumo47" foe="av46">
        <minTTC time="90.50" position="-4.35,5.25" type="10" value="3.14" speed="2.95"/>
        <maxDRAC time="86.10" position="-1.75,6.18" type="11" value="2.69" speed="13.84"/>
        <PET time="93.64" position="-4.35,5.25" type="17" value="1.09" speed="9.95"/>
    </conflict>
    <conflict begin="71.00" end="90.30" ego="av32" foe="av38">
        <minTTC time="82.90" position="-6.18,-5.25" type="11" value="2.51" speed="5.44"/>
        <maxDRAC time="82.90" position="-6.18,-5.25" type="11" value="0.92" speed="5.44"/>
        <PET time="85.95" position="-6.17,-5.25" type="17" value="0.74" speed="4.02"/>
    </conflict>
    <conflict begin="77.60" end="96.60" ego="av35" foe="sumo44">
        <minTTC time="89.40" position="-1.87,-5.25" type="11" value="2.54" speed="4.15"/>
        <maxDRAC time="80.10" position="-0.45,-4.28" type="10" value="0.98" speed="2.57"/>
        <PET time="91.66" position="-1.87,-5.25" type="17" value="0.13" speed="8.30"/>
    </conflict>
    <conflict begin="95.10" end="107.70" ego="sumo50" foe="sumo53">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="95.10" position="1.75,-2.65" type="11" value="3.21" speed="13.35"/>
        <PET time="106.09" position="0.85,-1.75" type="17" value="4.27" speed="14.53"/>
    </conflict>
    <conflict begin="95.10" end="107.70" ego="sumo53" foe="sumo50">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="95.10" position="1.75,-2.65" type="10" value="3.21" speed="15.19"/>
        <PET time="106.09" position="0.85,-1.75" type="17" value="4.27" speed="8.63"/>
    </conflict>
    <conflict begin="95.10" end="108.80" ego="sumo53" foe="sumo52">
        <minTTC time="96.00" position="-6.15,-1.75" type="11" value="2.61" speed="15.23"/>
        <maxDRAC time="96.70" position="-5.25,-0.85" type="10" value="2.42" speed="14.87"/>
        <PET time="104.83" position="-6.15,-1.75" type="17" value="1.45" speed="6.81"/>
    </conflict>
    <conflict begin="92.90" end="107.50" ego="sumo49" foe="sumo50">
        <minTTC time="94.80" position="1.75,-1.10" type="10" value="2.28" speed="3.00"/>
        <maxDRAC time="94.90" position="1.75,-1.10" type="10" value="3.08" speed="3.15"/>
        <PET time="101.10" position="1.75,-1.10" type="17" value="3.97" speed="12.69"/>
    </conflict>
    <conflict begin="84.20" end="98.30" ego="av35" foe="sumo47">
        <minTTC time="84.90" position="-1.75,-4.33" type="10" value="3.61" speed="7.11"/>
        <maxDRAC time="87.40" position="-1.75,-4.32" type="10" value="1.06" speed="2.08"/>
        <PET time="93.09" position="-5.25,-4.33" type="17" value="1.16" speed="8.27"/>
    </conflict>
    <conflict begin="95.50" end="110.50" ego="sumo50" foe="sumo55">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="95.50" position="1.75,0.85" type="11" value="2.54" speed="11.55"/>
        <PET time="103.62" position="2.65,1.75" type="17" value="1.37" speed="13.42"/>
    </conflict>
    <conflict begin="95.50" end="107.70" ego="sumo55" foe="sumo50">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="95.50" position="1.75,0.85" type="10" value="2.54" speed="14.83"/>
        <PET time="103.62" position="2.65,1.75" type="17" value="1.37" speed="7.90"/>
    </conflict>
    <conflict begin="95.50" end="108.80" ego="sumo55" foe="sumo52">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="96.10" position="-5.25,2.65" type="10" value="3.23" speed="14.72"/>
        <PET time="104.65" position="-4.35,1.75" type="17" value="1.70" speed="9.48"/>
    </conflict>
    <conflict begin="104.50" end="115.20" ego="sumo63" foe="av56">
        <minTTC time="106.00" position="3.65,0.10" type="10" value="2.39" speed="15.26"/>
        <maxDRAC time="106.20" position="1.75,-3.62" type="11" value="3.51" speed="14.87"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="95.10" end="112.40" ego="sumo52" foe="sumo53">
        <minTTC time="96.00" position="-6.15,-1.75" type="10" value="2.61" speed="14.09"/>
        <maxDRAC time="96.70" position="-5.25,-0.85" type="11" value="2.42" speed="10.95"/>
        <PET time="104.83" position="-6.15,-1.75" type="17" value="1.45" speed="11.48"/>
    </conflict>
    <conflict begin="95.50" end="110.50" ego="sumo52" foe="sumo55">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="96.10" position="-5.25,2.65" type="11" value="3.23" speed="13.64"/>
        <PET time="104.65" position="-4.35,1.75" type="17" value="1.70" speed="12.08"/>
    </conflict>
    <conflict begin="104.20" end="117.90" ego="av58" foe="sumo59">
        <minTTC time="108.60" position="4.32,-1.75" type="10" value="3.41" speed="8.28"/>
        <maxDRAC time="105.80" position="4.32,-1.75" type="10" value="0.68" speed="8.30"/>
        <PET time="113.36" position="4.32,-1.75" type="17" value="1.39" speed="8.30"/>
    </conflict>
    <conflict begin="105.80" end="117.90" ego="av61" foe="av58">
        <minTTC time="109.40" position="6.18,5.25" type="11" value="3.00" speed="8.23"/>
        <maxDRAC time="108.80" position="5.25,4.32" type="10" value="0.77" speed="8.30"/>
        <PET time="112.99" position="6.17,5.25" type="17" value="0.17" speed="6.43"/>
    </conflict>
    <conflict begin="105.80" end="120.60" ego="av58" foe="av61">
        <minTTC time="109.40" position="6.18,5.25" type="10" value="3.00" speed="8.30"/>
        <maxDRAC time="108.80" position="5.25,4.32" type="11" value="0.77" speed="8.17"/>
        <PET time="112.99" position="6.17,5.25" type="17" value="0.17" speed="8.30"/>
    </conflict>
    <conflict begin="104.50" end="115.30" ego="av56" foe="sumo63">
        <minTTC time="106.00" position="3.65,0.10" type="11" value="2.39" speed="8.04"/>
        <maxDRAC time="106.20" position="1.75,-3.62" type="10" value="3.51" speed="7.70"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="104.20" end="117.90" ego="sumo59" foe="av58">
        <minTTC time="108.60" position="4.32,-1.75" type="11" value="3.41" speed="3.59"/>
        <maxDRAC time="105.80" position="4.32,-1.75" type="11" value="0.68" speed="5.04"/>
        <PET time="113.36" position="4.32,-1.75" type="17" value="1.39" speed="6.66"/>
    </conflict>
    <conflict begin="118.20" end="130.90" ego="av69" foe="sumo67">
        <minTTC time="123.70" position="0.10,-3.65" type="11" value="1.52" speed="8.05"/>
        <maxDRAC time="119.00" position="-3.62,-1.75" type="10" value="2.14" speed="8.30"/>
        <PET time="126.15" position="0.10,-3.65" type="17" value="1.20" speed="8.21"/>
    </conflict>
    <conflict begin="116.90" end="133.60" ego="sumo68" foe="sumo71">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="118.50" position="-0.73,4.82" type="10" value="3.21" speed="10.26"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="119.40" end="133.60" ego="av70" foe="sumo71">
        <minTTC time="125.30" position="0.18,5.25" type="11" value="2.90" speed="5.46"/>
        <maxDRAC time="119.40" position="-1.12,6.27" type="10" value="1.80" speed="8.30"/>
        <PET time="128.76" position="0.18,5.25" type="17" value="1.34" speed="7.93"/>
    </conflict>
    <conflict begin="119.40" end="135.70" ego="av70" foe="sumo72">
        <minTTC time="128.40" position="-4.35,5.25" type="13" value="1.15" speed="5.86"/>
        <maxDRAC time="122.00" position="-5.25,6.18" type="10" value="2.77" speed="8.30"/>
        <PET time="129.43" position="-4.35,5.25" type="17" value="0.09" speed="8.29"/>
    </conflict>
    <conflict begin="119.20" end="132.80" ego="sumo72" foe="av69">
        <minTTC time="127.10" position="-5.25,1.90" type="13" value="3.27" speed="2.24"/>
        <maxDRAC time="121.90" position="-5.25,1.90" type="11" value="2.84" speed="11.97"/>
        <PET time="128.93" position="-5.25,1.90" type="17" value="1.20" speed="7.89"/>
    </conflict>
    <conflict begin="118.20" end="130.90" ego="sumo67" foe="av69">
        <minTTC time="123.70" position="0.10,-3.65" type="10" value="1.52" speed="4.89"/>
        <maxDRAC time="119.00" position="-3.62,-1.75" type="11" value="2.14" speed="10.01"/>
        <PET time="126.15" position="0.10,-3.65" type="17" value="1.20" speed="10.34"/>
    </conflict>
    <conflict begin="116.90" end="138.30" ego="sumo71" foe="sumo68">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="118.50" position="-0.73,4.82" type="11" value="3.21" speed="12.92"/>
        <PET time="132.97" position="-0.81,2.19" type="17" value="5.35" speed="11.18"/>
    </conflict>
    <conflict begin="119.40" end="135.30" ego="sumo71" foe="av70">
        <minTTC time="125.30" position="0.18,5.25" type="10" value="2.90" speed="2.52"/>
        <maxDRAC time="119.40" position="-1.12,6.27" type="11" value="1.80" speed="8.88"/>
        <PET time="128.76" position="0.18,5.25" type="17" value="1.34" speed="11.23"/>
    </conflict>
    <conflict begin="119.40" end="135.30" ego="sumo72" foe="av70">
        <minTTC time="128.40" position="-4.35,5.25" type="12" value="1.15" speed="4.51"/>
        <maxDRAC time="122.00" position="-5.25,6.18" type="11" value="2.77" speed="11.55"/>
        <PET time="129.43" position="-4.35,5.25" type="17" value="0.09" speed="8.56"/>
    </conflict>
    <conflict begin="120.80" end="139.30" ego="sumo74" foe="sumo68">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="122.80" position="1.10,1.75" type="11" value="3.09" speed="13.73"/>
        <PET time="137.89" position="1.10,1.75" type="17" value="4.35" speed="7.99"/>
    </conflict>
    <conflict begin="119.20" end="135.70" ego="av69" foe="sumo72">
        <minTTC time="127.10" position="-5.25,1.90" type="12" value="3.27" speed="7.41"/>
        <maxDRAC time="121.90" position="-5.25,1.90" type="10" value="2.84" speed="8.30"/>
        <PET time="128.93" position="-5.25,1.90" type="17" value="1.20" speed="8.30"/>
    </conflict>
    <conflict begin="124.20" end="139.30" ego="av73" foe="sumo68">
        <minTTC time="131.30" position="-0.73,4.82" type="11" value="4.45" speed="1.31"/>
        <maxDRAC time="124.20" position="-0.83,2.17" type="10" value="0.78" speed="8.30"/>
        <PET time="134.45" position="-0.73,4.82" type="17" value="0.52" speed="7.65"/>
    </conflict>
    <conflict begin="120.80" end="143.80" ego="sumo68" foe="sumo74">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="122.80" position="1.10,1.75" type="10" value="3.09" speed="3.01"/>
        <PET time="137.89" position="1.10,1.75" type="17" value="4.35" speed="13.38"/>
    </conflict>
    <conflict begin="124.20" end="141.60" ego="sumo68" foe="av73">
        <minTTC time="131.30" position="-0.73,4.82" type="10" value="4.45" speed="3.22"/>
        <maxDRAC time="124.20" position="-0.83,2.17" type="11" value="0.78" speed="4.78"/>
        <PET time="134.45" position="-0.73,4.82" type="17" value="0.52" speed="11.18"/>
    </conflict>
    <conflict begin="123.40" end="144.50" ego="sumo75" foe="sumo74">
        <minTTC time="129.10" position="-4.35,1.75" type="10" value="18671.79" speed="5.63"/>
        <maxDRAC time="123.40" position="-4.35,1.75" type="10" value="2.07" speed="12.35"/>
        <PET time="140.69" position="-5.25,2.65" type="17" value="1.20" speed="7.73"/>
    </conflict>
    <conflict begin="123.40" end="147.60" ego="sumo74" foe="sumo75">
        <minTTC time="129.10" position="-4.35,1.75" type="11" value="18671.79" speed="0.00"/>
        <maxDRAC time="123.40" position="-4.35,1.75" type="11" value="2.07" speed="11.10"/>
        <PET time="140.69" position="-5.25,2.65" type="17" value="1.20" speed="13.80"/>
    </conflict>
    <conflict begin="129.10" end="147.20" ego="sumo74" foe="sumo79">
        <minTTC time="133.50" position="-0.85,1.75" type="11" value="106.30" speed="0.11"/>
        <maxDRAC time="135.40" position="-1.75,2.65" type="10" value="0.37" speed="1.17"/>
        <PET time="140.36" position="-1.75,2.65" type="17" value="1.27" speed="12.97"/>
    </conflict>
    <conflict begin="138.40" end="151.50" ego="sumo83" foe="sumo76">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="140.40" position="-0.25,-3.03" type="11" value="3.06" speed="13.55"/>
        <PET time="147.44" position="-0.25,-3.03" type="17" value="1.58" speed="7.46"/>
    </conflict>
    <conflict begin="129.10" end="144.50" ego="sumo79" foe="sumo74">
        <minTTC time="133.50" position="-0.85,1.75" type="10" value="106.30" speed="4.73"/>
        <maxDRAC time="135.40" position="-1.75,2.65" type="11" value="0.37" speed="3.46"/>
        <PET time="140.36" position="-1.75,2.65" type="17" value="1.27" speed="7.70"/>
    </conflict>
    <conflict begin="138.40" end="154.20" ego="sumo76" foe="sumo83">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="140.40" position="-0.25,-3.03" type="10" value="3.06" speed="3.71"/>
        <PET time="147.44" position="-0.25,-3.03" type="17" value="1.58" speed="13.10"/>
    </conflict>
    <conflict begin="165.80" end="178.40" ego="av95" foe="av94">
        <minTTC time="169.20" position="4.28,-0.45" type="11" value="4.25" speed="8.30"/>
        <maxDRAC time="167.80" position="5.25,-1.90" type="10" value="1.12" speed="8.30"/>
        <PET time="174.01" position="4.28,-0.45" type="17" value="1.41" speed="8.30"/>
    </conflict>
    <conflict begin="165.80" end="179.90" ego="av94" foe="av95">
        <minTTC time="169.20" position="4.28,-0.45" type="10" value="4.25" speed="6.20"/>
        <maxDRAC time="167.80" position="5.25,-1.90" type="11" value="1.12" speed="8.10"/>
        <PET time="174.01" position="4.28,-0.45" type="17" value="1.41" speed="8.30"/>
    </conflict>
    <conflict begin="172.20" end="187.70" ego="av99" foe="sumo102">
        <minTTC time="179.00" position="-5.25,0.21" type="12" value="1.46" speed="7.53"/>
        <maxDRAC time="173.30" position="-5.25,0.21" type="10" value="3.15" speed="8.30"/>
        <PET time="180.86" position="-5.25,0.21" type="17" value="1.32" speed="8.30"/>
    </conflict>
    <conflict begin="174.60" end="187.70" ego="av100" foe="sumo102">
        <minTTC time="180.60" position="-4.31,0.46" type="13" value="1.67" speed="8.28"/>
        <maxDRAC time="174.60" position="-5.25,1.90" type="10" value="1.87" speed="8.30"/>
        <PET time="182.28" position="-4.31,0.46" type="17" value="0.44" speed="8.26"/>
    </conflict>
    <conflict begin="172.20" end="185.70" ego="sumo102" foe="av99">
        <minTTC time="179.00" position="-5.25,0.21" type="13" value="1.46" speed="3.86"/>
        <maxDRAC time="173.30" position="-5.25,0.21" type="11" value="3.15" speed="16.07"/>
        <PET time="180.86" position="-5.25,0.21" type="17" value="1.32" speed="6.74"/>
    </conflict>
    <conflict begin="174.60" end="188.10" ego="sumo102" foe="av100">
        <minTTC time="180.60" position="-4.31,0.46" type="12" value="1.67" speed="3.66"/>
        <maxDRAC time="174.60" position="-5.25,1.90" type="11" value="1.87" speed="10.28"/>
        <PET time="182.28" position="-4.31,0.46" type="17" value="0.44" speed="8.65"/>
    </conflict>
    <conflict begin="180.60" end="193.90" ego="av104" foe="av103">
        <minTTC time="185.90" position="6.18,5.25" type="11" value="1.40" speed="7.68"/>
        <maxDRAC time="186.00" position="6.18,5.25" type="11" value="2.49" speed="7.08"/>
        <PET time="190.57" position="6.17,5.25" type="17" value="1.77" speed="7.56"/>
    </conflict>
    <conflict begin="180.60" end="198.00" ego="av103" foe="av104">
        <minTTC time="185.90" position="6.18,5.25" type="10" value="1.40" speed="8.30"/>
        <maxDRAC time="186.00" position="6.18,5.25" type="10" value="2.49" speed="8.30"/>
        <PET time="190.57" position="6.17,5.25" type="17" value="1.77" speed="8.30"/>
    </conflict>
    <conflict begin="183.50" end="202.00" ego="av104" foe="sumo105">
        <minTTC time="185.80" position="-0.85,5.25" type="11" value="2.29" speed="8.10"/>
        <maxDRAC time="185.80" position="-0.85,5.25" type="11" value="1.69" speed="8.10"/>
        <PET time="194.37" position="-5.25,6.17" type="17" value="1.49" speed="8.30"/>
    </conflict>
    <conflict begin="183.50" end="198.00" ego="sumo105" foe="av104">
        <minTTC time="185.80" position="-0.85,5.25" type="10" value="2.29" speed="10.52"/>
        <maxDRAC time="185.80" position="-0.85,5.25" type="10" value="1.69" speed="10.52"/>
        <PET time="194.37" position="-5.25,6.17" type="17" value="1.49" speed="6.81"/>
    </conflict>
    <conflict begin="190.60" end="209.00" ego="av107" foe="av106">
        <minTTC time="197.10" position="-5.25,1.90" type="10" value="2.84" speed="8.01"/>
        <maxDRAC time="197.70" position="-4.28,0.45" type="11" value="3.71" speed="7.47"/>
        <PET time="202.28" position="-5.25,1.90" type="17" value="2.45" speed="8.29"/>
    </conflict>
    <conflict begin="190.60" end="205.00" ego="av106" foe="av107">
        <minTTC time="197.10" position="-5.25,1.90" type="11" value="2.84" speed="3.67"/>
        <maxDRAC time="197.70" position="-4.28,0.45" type="10" value="3.71" speed="4.42"/>
        <PET time="202.28" position="-5.25,1.90" type="17" value="2.45" speed="7.82"/>
    </conflict>
    <conflict begin="201.00" end="213.40" ego="sumo112" foe="av113">
        <minTTC time="205.60" position="2.19,0.81" type="10" value="2.75" speed="3.53"/>
        <maxDRAC time="202.90" position="4.85,0.73" type="11" value="1.09" speed="4.81"/>
        <PET time="208.89" position="2.19,0.81" type="17" value="1.49" speed="12.01"/>
    </conflict>
    <conflict begin="208.70" end="221.40" ego="sumo120" foe="av117">
        <minTTC time="210.30" position="-5.25,-0.85" type="10" value="3.07" speed="14.90"/>
        <maxDRAC time="210.40" position="-6.18,-1.75" type="11" value="3.81" speed="14.45"/>
        <PET time="217.38" position="-6.18,-1.75" type="17" value="1.56" speed="5.99"/>
    </conflict>
    <conflict begin="209.40" end="220.20" ego="av119" foe="av114">
        <minTTC time="213.10" position="5.25,-1.90" type="11" value="3.39" speed="8.30"/>
        <maxDRAC time="213.50" position="4.28,-0.45" type="10" value="3.02" speed="8.30"/>
        <PET time="217.44" position="5.25,-1.90" type="17" value="2.35" speed="8.23"/>
    </conflict>
    <conflict begin="209.40" end="224.10" ego="av119" foe="sumo120">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="210.30" position="4.33,-1.75" type="10" value="2.67" speed="8.30"/>
        <PET time="219.28" position="4.32,-1.75" type="17" value="1.17" speed="8.30"/>
    </conflict>
    <conflict begin="208.70" end="225.20" ego="sumo120" foe="sumo118">
        <minTTC time="210.30" position="-5.25,-0.85" type="10" value="5.48" speed="14.90"/>
        <maxDRAC time="210.40" position="-6.15,-1.75" type="11" value="3.19" speed="14.45"/>
        <PET time="220.21" position="-5.25,-0.85" type="17" value="1.51" speed="10.09"/>
    </conflict>
    <conflict begin="214.70" end="225.20" ego="sumo126" foe="sumo120">
        <minTTC time="216.40" position="-3.60,-1.75" type="10" value="2.41" speed="14.73"/>
        <maxDRAC time="216.50" position="0.10,-3.65" type="11" value="3.37" speed="14.36"/>
        <PET time="222.30" position="0.10,-3.65" type="17" value="3.19" speed="7.78"/>
    </conflict>
    <conflict begin="201.00" end="213.40" ego="av113" foe="sumo112">
        <minTTC time="205.60" position="2.19,0.81" type="11" value="2.75" speed="8.30"/>
        <maxDRAC time="202.90" position="4.85,0.73" type="10" value="1.09" speed="8.30"/>
        <PET time="208.89" position="2.19,0.81" type="17" value="1.49" speed="7.13"/>
    </conflict>
    <conflict begin="209.40" end="224.10" ego="av114" foe="av119">
        <minTTC time="213.10" position="5.25,-1.90" type="10" value="3.39" speed="8.06"/>
        <maxDRAC time="213.50" position="4.28,-0.45" type="11" value="3.02" speed="7.52"/>
        <PET time="217.44" position="5.25,-1.90" type="17" value="2.35" speed="8.30"/>
    </conflict>
    <conflict begin="209.40" end="224.10" ego="sumo120" foe="av119">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="210.30" position="4.33,-1.75" type="11" value="2.67" speed="14.90"/>
        <PET time="219.28" position="4.32,-1.75" type="17" value="1.17" speed="8.46"/>
    </conflict>
    <conflict begin="214.70" end="232.20" ego="sumo126" foe="av121">
        <minTTC time="221.90" position="-5.25,1.87" type="10" value="2.41" speed="4.66"/>
        <maxDRAC time="216.50" position="-4.28,0.45" type="11" value="2.85" speed="14.36"/>
        <PET time="224.19" position="-5.25,1.87" type="17" value="0.15" speed="13.23"/>
    </conflict>
    <conflict begin="208.70" end="225.20" ego="av117" foe="sumo120">
        <minTTC time="210.30" position="-5.25,-0.85" type="11" value="3.07" speed="6.63"/>
        <maxDRAC time="210.40" position="-6.18,-1.75" type="10" value="3.81" speed="6.84"/>
        <PET time="217.38" position="-6.18,-1.75" type="17" value="1.56" speed="8.29"/>
    </conflict>
    <conflict begin="208.70" end="225.20" ego="sumo118" foe="sumo120">
        <minTTC time="210.30" position="-5.25,-0.85" type="11" value="5.48" speed="6.81"/>
        <maxDRAC time="210.40" position="-6.15,-1.75" type="10" value="3.19" speed="6.84"/>
        <PET time="220.21" position="-5.25,-0.85" type="17" value="1.51" speed="8.50"/>
    </conflict>
    <conflict begin="214.70" end="225.20" ego="sumo120" foe="sumo126">
        <minTTC time="216.40" position="-3.60,-1.75" type="11" value="2.41" speed="2.41"/>
        <maxDRAC time="216.50" position="0.10,-3.65" type="10" value="3.37" speed="2.54"/>
        <PET time="222.30" position="0.10,-3.65" type="17" value="3.19" speed="12.25"/>
    </conflict>
    <conflict begin="214.70" end="229.10" ego="av121" foe="sumo126">
        <minTTC time="221.90" position="-5.25,1.87" type="11" value="2.41" speed="3.92"/>
        <maxDRAC time="216.50" position="-4.28,0.45" type="10" value="2.85" speed="8.29"/>
        <PET time="224.19" position="-5.25,1.87" type="17" value="0.15" speed="5.59"/>
    </conflict>
    <conflict begin="226.70" end="242.50" ego="av128" foe="sumo130">
        <minTTC time="229.30" position="5.25,0.85" type="11" value="2.46" speed="7.87"/>
        <maxDRAC time="230.60" position="6.18,1.75" type="10" value="2.24" speed="3.57"/>
        <PET time="234.88" position="6.18,1.75" type="17" value="1.39" speed="8.30"/>
    </conflict>
    <conflict begin="226.70" end="239.00" ego="sumo130" foe="av128">
        <minTTC time="229.30" position="5.25,0.85" type="10" value="2.46" speed="11.16"/>
        <maxDRAC time="230.60" position="6.18,1.75" type="11" value="2.24" speed="8.30"/>
        <PET time="234.88" position="6.18,1.75" type="17" value="1.39" speed="6.77"/>
    </conflict>
    <conflict begin="228.40" end="248.40" ego="sumo134" foe="sumo132">
        <minTTC time="229.30" position="4.82,0.73" type="10" value="4.09" speed="14.14"/>
        <maxDRAC time="229.40" position="2.19,0.81" type="11" value="2.96" speed="13.74"/>
        <PET time="241.20" position="4.82,0.73" type="17" value="1.48" speed="13.50"/>
    </conflict>
    <conflict begin="235.00" end="248.40" ego="av140" foe="sumo132">
        <minTTC time="241.30" position="-1.87,-5.25" type="11" value="2.66" speed="4.01"/>
        <maxDRAC time="240.20" position="-1.87,-5.25" type="11" value="1.53" speed="7.52"/>
        <PET time="243.42" position="-1.87,-5.25" type="17" value="0.10" speed="8.16"/>
    </conflict>
    <conflict begin="235.60" end="250.10" ego="sumo145" foe="av140">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="238.50" position="1.75,-6.18" type="11" value="3.15" speed="11.43"/>
        <PET time="246.39" position="1.75,-6.17" type="17" value="1.84" speed="5.12"/>
    </conflict>
    <conflict begin="228.40" end="245.10" ego="sumo132" foe="sumo134">
        <minTTC time="229.30" position="4.82,0.73" type="11" value="4.09" speed="11.14"/>
        <maxDRAC time="229.40" position="2.19,0.81" type="10" value="2.96" speed="11.00"/>
        <PET time="241.20" position="4.82,0.73" type="17" value="1.48" speed="6.92"/>
    </conflict>
    <conflict begin="235.00" end="250.10" ego="sumo132" foe="av140">
        <minTTC time="241.30" position="-1.87,-5.25" type="10" value="2.66" speed="4.90"/>
        <maxDRAC time="240.20" position="-1.87,-5.25" type="10" value="1.53" speed="2.68"/>
        <PET time="243.42" position="-1.87,-5.25" type="17" value="0.10" speed="10.43"/>
    </conflict>
    <conflict begin="235.60" end="257.90" ego="sumo145" foe="sumo137">
        <minTTC time="235.80" position="1.75,0.85" type="11" value="4.85" speed="12.03"/>
        <maxDRAC time="239.00" position="1.75,0.85" type="11" value="0.58" speed="9.23"/>
        <PET time="250.92" position="2.65,1.75" type="17" value="1.34" speed="12.03"/>
    </conflict>
    <conflict begin="235.60" end="255.10" ego="av140" foe="sumo145">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="238.50" position="1.75,-6.18" type="10" value="3.15" speed="8.30"/>
        <PET time="246.39" position="1.75,-6.17" type="17" value="1.84" speed="8.30"/>
    </conflict>
    <conflict begin="235.60" end="255.10" ego="sumo137" foe="sumo145">
        <minTTC time="235.80" position="1.75,0.85" type="10" value="4.85" speed="4.75"/>
        <maxDRAC time="239.00" position="1.75,0.85" type="10" value="0.58" speed="0.79"/>
        <PET time="250.92" position="2.65,1.75" type="17" value="1.34" speed="7.15"/>
    </conflict>
    <conflict begin="237.00" end="257.90" ego="sumo137" foe="av142">
        <minTTC time="249.10" position="6.17,1.75" type="11" value="1.82" speed="1.74"/>
        <maxDRAC time="249.20" position="5.25,0.85" type="10" value="1.80" speed="1.98"/>
        <PET time="251.74" position="5.25,0.85" type="17" value="0.25" speed="9.31"/>
    </conflict>
    <conflict begin="237.00" end="257.90" ego="av142" foe="sumo137">
        <minTTC time="249.10" position="6.17,1.75" type="10" value="1.82" speed="5.83"/>
        <maxDRAC time="249.20" position="5.25,0.85" type="11" value="1.80" speed="5.06"/>
        <PET time="251.74" position="5.25,0.85" type="17" value="0.25" speed="6.50"/>
    </conflict>
    <conflict begin="257.60" end="271.10" ego="sumo165" foe="av150">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="262.20" position="-1.75,6.17" type="11" value="0.63" speed="3.82"/>
        <PET time="267.09" position="-1.75,6.18" type="17" value="1.49" speed="6.46"/>
    </conflict>
    <conflict begin="257.60" end="276.70" ego="sumo165" foe="sumo161">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="261.70" position="-1.75,2.65" type="11" value="0.74" speed="6.04"/>
        <PET time="270.37" position="-0.85,1.75" type="17" value="1.49" speed="12.03"/>
    </conflict>
    <conflict begin="255.00" end="271.40" ego="sumo161" foe="av159">
        <minTTC time="261.80" position="5.25,0.85" type="10" value="9.59" speed="2.13"/>
        <maxDRAC time="267.30" position="5.25,0.85" type="10" value="0.68" speed="0.73"/>
        <PET time="270.41" position="5.25,0.85" type="17" value="0.06" speed="8.90"/>
    </conflict>
    <conflict begin="257.60" end="274.80" ego="sumo161" foe="sumo165">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="261.70" position="-1.75,2.65" type="10" value="0.74" speed="2.00"/>
        <PET time="270.37" position="-0.85,1.75" type="17" value="1.49" speed="8.65"/>
    </conflict>
    <conflict begin="257.60" end="274.80" ego="av150" foe="sumo165">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="262.20" position="-1.75,6.17" type="10" value="0.63" speed="2.12"/>
        <PET time="267.09" position="-1.75,6.18" type="17" value="1.49" speed="8.30"/>
    </conflict>
    <conflict begin="268.10" end="282.90" ego="sumo168" foe="av160">
        <minTTC time="275.40" position="4.33,-1.75" type="13" value="3.48" speed="3.02"/>
        <maxDRAC time="270.50" position="4.32,-1.75" type="11" value="2.24" speed="11.90"/>
        <PET time="278.16" position="4.33,-1.75" type="17" value="1.45" speed="7.87"/>
    </conflict>
    <conflict begin="271.80" end="283.50" ego="sumo169" foe="sumo167">
        <minTTC time="273.70" position="1.11,-6.24" type="11" value="1.88" speed="14.28"/>
        <maxDRAC time="273.80" position="1.11,-6.24" type="11" value="3.74" speed="13.83"/>
        <PET time="280.02" position="1.11,-6.24" type="17" value="2.31" speed="7.05"/>
    </conflict>
    <conflict begin="255.00" end="276.30" ego="sumo155" foe="av159">
        <minTTC time="267.00" position="6.17,5.25" type="11" value="6.48" speed="0.71"/>
        <maxDRAC time="267.20" position="5.25,4.35" type="10" value="1.09" speed="1.16"/>
        <PET time="270.97" position="5.25,4.35" type="17" value="0.96" speed="10.38"/>
    </conflict>
    <conflict begin="255.00" end="276.30" ego="av159" foe="sumo155">
        <minTTC time="267.00" position="6.17,5.25" type="10" value="6.48" speed="7.78"/>
        <maxDRAC time="267.20" position="5.25,4.35" type="11" value="1.09" speed="6.58"/>
        <PET time="270.97" position="5.25,4.35" type="17" value="0.96" speed="8.27"/>
    </conflict>
    <conflict begin="255.00" end="271.40" ego="av159" foe="sumo161">
        <minTTC time="261.80" position="5.25,0.85" type="11" value="9.59" speed="3.36"/>
        <maxDRAC time="267.30" position="5.25,0.85" type="11" value="0.68" speed="5.81"/>
        <PET time="270.41" position="5.25,0.85" type="17" value="0.06" speed="8.04"/>
    </conflict>
    <conflict begin="266.60" end="288.50" ego="sumo167" foe="av164">
        <minTTC time="274.20" position="5.25,-6.15" type="10" value="2.41" speed="3.99"/>
        <maxDRAC time="269.20" position="4.32,-5.25" type="11" value="2.30" speed="12.35"/>
        <PET time="278.60" position="5.25,-6.15" type="17" value="0.15" speed="12.80"/>
    </conflict>
    <conflict begin="271.80" end="283.50" ego="sumo167" foe="sumo169">
        <minTTC time="273.70" position="1.11,-6.24" type="10" value="1.88" speed="3.76"/>
        <maxDRAC time="273.80" position="1.11,-6.24" type="10" value="3.74" speed="3.91"/>
        <PET time="280.02" position="1.11,-6.24" type="17" value="2.31" speed="12.43"/>
    </conflict>
    <conflict begin="268.10" end="288.80" ego="sumo168" foe="av164">
        <minTTC time="274.10" position="4.32,-1.75" type="11" value="6.83" speed="2.10"/>
        <maxDRAC time="271.80" position="4.32,-1.75" type="11" value="0.69" speed="6.06"/>
        <PET time="279.37" position="5.25,-2.65" type="17" value="0.23" speed="14.18"/>
    </conflict>
    <conflict begin="268.10" end="282.90" ego="av160" foe="sumo168">
        <minTTC time="275.40" position="4.33,-1.75" type="12" value="3.48" speed="0.99"/>
        <maxDRAC time="270.50" position="4.32,-1.75" type="10" value="2.24" speed="3.21"/>
        <PET time="278.16" position="4.33,-1.75" type="17" value="1.45" speed="8.29"/>
    </conflict>
    <conflict begin="266.60" end="283.50" ego="av164" foe="sumo167">
        <minTTC time="274.20" position="5.25,-6.15" type="11" value="2.41" speed="4.82"/>
        <maxDRAC time="269.20" position="4.32,-5.25" type="10" value="2.30" speed="5.77"/>
        <PET time="278.60" position="5.25,-6.15" type="17" value="0.15" speed="0.99"/>
    </conflict>
    <conflict begin="268.10" end="284.20" ego="av164" foe="sumo168">
        <minTTC time="274.10" position="4.32,-1.75" type="10" value="6.83" speed="4.99"/>
        <maxDRAC time="271.80" position="4.32,-1.75" type="10" value="0.69" speed="2.47"/>
        <PET time="279.37" position="5.25,-2.65" type="17" value="0.23" speed="4.65"/>
    </conflict>
    <conflict begin="291.00" end="303.10" ego="av171" foe="av173">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <PET time="297.60" position="6.27,1.12" type="17" value="0.14" speed="8.30"/>
    </conflict>
    <conflict begin="291.00" end="303.10" ego="av173" foe="av171">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <PET time="297.60" position="6.27,1.12" type="17" value="0.14" speed="6.08"/>
    </conflict>
    <conflict begin="302.60" end="316.30" ego="av179" foe="av178">
        <minTTC time="303.30" position="4.33,-5.25" type="10" value="6.12" speed="8.30"/>
        <maxDRAC time="302.60" position="4.33,-5.25" type="10" value="0.21" speed="8.30"/>
        <PET time="311.14" position="4.32,-5.25" type="17" value="1.20" speed="8.30"/>
    </conflict>
    <conflict begin="304.60" end="316.30" ego="av180" foe="av179">
        <minTTC time="308.50" position="6.18,5.25" type="11" value="2.67" speed="8.30"/>
        <maxDRAC time="308.50" position="6.18,5.25" type="11" value="0.07" speed="8.30"/>
        <PET time="311.30" position="6.17,5.25" type="17" value="0.10" speed="6.43"/>
    </conflict>
    <conflict begin="304.60" end="318.90" ego="av179" foe="av180">
        <minTTC time="308.50" position="6.18,5.25" type="10" value="2.67" speed="8.30"/>
        <maxDRAC time="308.50" position="6.18,5.25" type="10" value="0.07" speed="8.30"/>
        <PET time="311.30" position="6.17,5.25" type="17" value="0.10" speed="8.30"/>
    </conflict>
    <conflict begin="302.60" end="316.30" ego="av178" foe="av179">
        <minTTC time="303.30" position="4.33,-5.25" type="11" value="6.12" speed="6.73"/>
        <maxDRAC time="302.60" position="4.33,-5.25" type="11" value="0.21" speed="7.03"/>
        <PET time="311.14" position="4.32,-5.25" type="17" value="1.20" speed="7.97"/>
    </conflict>
    <conflict begin="323.80" end="337.80" ego="av192" foe="sumo197">
        <minTTC time="325.70" position="-3.65,-0.10" type="11" value="5.01" speed="8.30"/>
        <maxDRAC time="326.70" position="-1.75,3.62" type="10" value="1.87" speed="8.30"/>
        <PET time="332.61" position="-3.65,-0.10" type="17" value="0.75" speed="7.40"/>
    </conflict>
    <conflict begin="324.90" end="339.30" ego="sumo198" foe="av192">
        <minTTC time="330.70" position="-0.81,2.19" type="10" value="3.37" speed="5.19"/>
        <maxDRAC time="331.10" position="-0.73,4.85" type="11" value="1.39" speed="5.52"/>
        <PET time="335.24" position="-0.73,4.85" type="17" value="1.37" speed="6.61"/>
    </conflict>
    <conflict begin="324.90" end="341.20" ego="sumo198" foe="av193">
        <minTTC time="326.40" position="4.28,-0.45" type="11" value="4.33" speed="10.67"/>
        <maxDRAC time="325.50" position="4.28,-0.45" type="11" value="1.10" speed="11.89"/>
        <PET time="336.56" position="4.28,-0.45" type="17" value="1.24" speed="8.24"/>
    </conflict>
    <conflict begin="323.80" end="339.30" ego="sumo197" foe="av192">
        <minTTC time="325.70" position="-3.65,-0.10" type="10" value="5.01" speed="7.23"/>
        <maxDRAC time="326.70" position="-1.75,3.62" type="11" value="1.87" speed="7.15"/>
        <PET time="332.61" position="-3.65,-0.10" type="17" value="0.75" speed="11.07"/>
    </conflict>
    <conflict begin="336.20" end="346.90" ego="av204" foe="av196">
        <minTTC time="337.30" position="6.17,5.25" type="11" value="5.47" speed="8.30"/>
        <maxDRAC time="336.70" position="5.25,4.32" type="10" value="1.17" speed="8.30"/>
        <PET time="343.25" position="6.18,5.25" type="17" value="1.47" speed="8.30"/>
    </conflict>
    <conflict begin="324.90" end="342.50" ego="av192" foe="sumo198">
        <minTTC time="330.70" position="-0.81,2.19" type="11" value="3.37" speed="3.71"/>
        <maxDRAC time="331.10" position="-0.73,4.85" type="10" value="1.39" speed="3.60"/>
        <PET time="335.24" position="-0.73,4.85" type="17" value="1.37" speed="8.30"/>
    </conflict>
    <conflict begin="324.90" end="342.50" ego="av193" foe="sumo198">
        <minTTC time="326.40" position="4.28,-0.45" type="10" value="4.33" speed="8.30"/>
        <maxDRAC time="325.50" position="4.28,-0.45" type="10" value="1.10" speed="8.30"/>
        <PET time="336.56" position="4.28,-0.45" type="17" value="1.24" speed="8.30"/>
    </conflict>
    <conflict begin="334.60" end="350.30" ego="av203" foe="sumo205">
        <minTTC time="337.00" position="-0.18,-5.25" type="11" value="4.90" speed="8.30"/>
        <maxDRAC time="334.60" position="1.12,-6.27" type="10" value="1.12" speed="8.30"/>
        <PET time="344.80" position="-0.18,-5.25" type="17" value="0.75" speed="5.65"/>
    </conflict>
    <conflict begin="344.80" end="355.60" ego="sumo216" foe="av208">
        <minTTC time="347.20" position="4.85,0.73" type="11" value="1.90" speed="12.86"/>
        <maxDRAC time="347.50" position="4.85,0.73" type="11" value="3.24" speed="11.61"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="336.20" end="350.40" ego="av196" foe="av204">
        <minTTC time="337.30" position="6.17,5.25" type="10" value="5.47" speed="5.35"/>
        <maxDRAC time="336.70" position="5.25,4.32" type="11" value="1.17" speed="7.57"/>
        <PET time="343.25" position="6.18,5.25" type="17" value="1.47" speed="8.30"/>
    </conflict>
    <conflict begin="334.60" end="352.10" ego="sumo205" foe="av203">
        <minTTC time="337.00" position="-0.18,-5.25" type="10" value="4.90" speed="5.80"/>
        <maxDRAC time="334.60" position="1.12,-6.27" type="11" value="1.12" speed="8.87"/>
        <PET time="344.80" position="-0.18,-5.25" type="17" value="0.75" speed="10.80"/>
    </conflict>
    <conflict begin="339.00" end="350.40" ego="av204" foe="av208">
        <minTTC time="342.40" position="-1.12,6.27" type="10" value="3.17" speed="5.51"/>
        <maxDRAC time="341.50" position="0.21,5.25" type="11" value="1.75" speed="7.68"/>
        <PET time="346.02" position="-1.12,6.27" type="17" value="1.23" speed="8.30"/>
    </conflict>
    <conflict begin="339.00" end="350.40" ego="av208" foe="av204">
        <minTTC time="342.40" position="-1.12,6.27" type="11" value="3.17" speed="8.30"/>
        <maxDRAC time="341.50" position="0.21,5.25" type="10" value="1.75" speed="8.30"/>
        <PET time="346.02" position="-1.12,6.27" type="17" value="1.23" speed="4.55"/>
    </conflict>
    <conflict begin="344.80" end="362.20" ego="av208" foe="sumo216">
        <minTTC time="347.20" position="4.85,0.73" type="10" value="1.90" speed="1.64"/>
        <maxDRAC time="347.50" position="4.85,0.73" type="10" value="3.24" speed="1.51"/>
        <PET time="356.79" position="4.85,0.73" type="17" value="6.65" speed="8.30"/>
    </conflict>
    <conflict begin="347.80" end="367.00" ego="sumo215" foe="av214">
        <minTTC time="351.60" position="-2.65,-5.25" type="10" value="3.20" speed="6.89"/>
        <maxDRAC time="351.60" position="-2.65,-5.25" type="10" value="0.80" speed="6.89"/>
        <PET time="362.31" position="-1.75,-4.32" type="17" value="1.47" speed="8.20"/>
    </conflict>
    <conflict begin="347.80" end="367.00" ego="sumo216" foe="av214">
        <minTTC time="356.60" position="-1.87,-5.25" type="10" value="2.67" speed="4.40"/>
        <maxDRAC time="347.80" position="-0.45,-4.28" type="11" value="1.80" speed="10.26"/>
        <PET time="358.98" position="-1.87,-5.25" type="17" value="0.08" speed="12.47"/>
    </conflict>
    <conflict begin="349.10" end="371.30" ego="sumo218" foe="sumo212">
        <minTTC time="349.50" position="5.25,4.35" type="10" value="3.89" speed="13.44"/>
        <maxDRAC time="349.50" position="5.25,4.35" type="10" value="0.22" speed="13.44"/>
        <PET time="367.73" position="6.15,5.25" type="17" value="1.44" speed="6.49"/>
    </conflict>
    <conflict begin="350.80" end="372.60" ego="sumo215" foe="av217">
        <minTTC time="362.10" position="-2.65,-5.25" type="10" value="1.32" speed="6.11"/>
        <maxDRAC time="351.70" position="-1.75,-4.32" type="11" value="1.04" speed="6.44"/>
        <PET time="363.55" position="-2.65,-5.25" type="17" value="0.32" speed="13.51"/>
    </conflict>
    <conflict begin="363.00" end="374.90" ego="av228" foe="av223">
        <minTTC time="367.90" position="-1.90,-5.25" type="11" value="3.21" speed="6.84"/>
        <maxDRAC time="368.50" position="-0.45,-4.28" type="10" value="3.93" speed="7.95"/>
        <PET time="372.61" position="-1.90,-5.25" type="17" value="2.80" speed="8.19"/>
    </conflict>
    <conflict begin="349.10" end="375.30" ego="sumo212" foe="sumo218">
        <minTTC time="349.50" position="5.25,4.35" type="11" value="3.89" speed="4.58"/>
        <maxDRAC time="349.50" position="5.25,4.35" type="11" value="0.22" speed="4.58"/>
        <PET time="367.73" position="6.15,5.25" type="17" value="1.44" speed="14.04"/>
    </conflict>
    <conflict begin="350.80" end="371.30" ego="sumo212" foe="av217">
        <minTTC time="363.30" position="4.35,-5.25" type="10" value="2.00" speed="3.14"/>
        <maxDRAC time="362.90" position="4.35,-5.25" type="10" value="0.93" speed="2.49"/>
        <PET time="366.41" position="4.35,-5.25" type="17" value="1.50" speed="11.21"/>
    </conflict>
    <conflict begin="358.80" end="378.00" ego="sumo227" foe="sumo220">
        <minTTC time="369.10" position="0.85,-1.75" type="11" value="48.54" speed="0.24"/>
        <maxDRAC time="358.80" position="1.75,-2.65" type="10" value="0.54" speed="13.17"/>
        <PET time="373.58" position="0.85,-1.75" type="17" value="1.49" speed="8.37"/>
    </conflict>
    <conflict begin="363.00" end="378.00" ego="av228" foe="sumo220">
        <minTTC time="368.60" position="0.85,-5.25" type="11" value="2.46" speed="7.92"/>
        <maxDRAC time="368.80" position="0.85,-5.25" type="11" value="1.36" speed="7.01"/>
        <PET time="372.96" position="0.85,-5.25" type="17" value="1.41" speed="7.87"/>
    </conflict>
    <conflict begin="347.80" end="367.00" ego="av214" foe="sumo215">
        <minTTC time="351.60" position="-2.65,-5.25" type="11" value="3.20" speed="8.30"/>
        <maxDRAC time="351.60" position="-2.65,-5.25" type="11" value="0.80" speed="8.30"/>
        <PET time="362.31" position="-1.75,-4.32" type="17" value="1.47" speed="8.30"/>
    </conflict>
    <conflict begin="347.80" end="364.00" ego="av214" foe="sumo216">
        <minTTC time="356.60" position="-1.87,-5.25" type="11" value="2.67" speed="2.48"/>
        <maxDRAC time="347.80" position="-0.45,-4.28" type="10" value="1.80" speed="8.30"/>
        <PET time="358.98" position="-1.87,-5.25" type="17" value="0.08" speed="5.37"/>
    </conflict>
    <conflict begin="354.50" end="373.60" ego="av214" foe="sumo220">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="356.60" position="1.75,-6.18" type="10" value="3.65" speed="2.48"/>
        <PET time="369.99" position="1.75,-6.18" type="17" value="8.56" speed="8.30"/>
    </conflict>
    <conflict begin="350.80" end="371.30" ego="av217" foe="sumo212">
        <minTTC time="363.30" position="4.35,-5.25" type="11" value="2.00" speed="3.97"/>
        <maxDRAC time="362.90" position="4.35,-5.25" type="11" value="0.93" speed="4.38"/>
        <PET time="366.41" position="4.35,-5.25" type="17" value="1.50" speed="7.37"/>
    </conflict>
    <conflict begin="350.80" end="368.30" ego="av217" foe="sumo215">
        <minTTC time="362.10" position="-2.65,-5.25" type="11" value="1.32" speed="4.78"/>
        <maxDRAC time="351.70" position="-1.75,-4.32" type="10" value="1.04" speed="8.30"/>
        <PET time="363.55" position="-2.65,-5.25" type="17" value="0.32" speed="4.08"/>
    </conflict>
    <conflict begin="352.30" end="380.70" ego="av225" foe="sumo226">
        <minTTC time="371.80" position="1.75,-16.06" type="2" value="1.28" speed="3.84"/>
        <maxDRAC time="371.70" position="1.75,-16.07" type="2" value="1.48" speed="3.99"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="354.50" end="367.00" ego="sumo220" foe="av214">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="356.60" position="1.75,-6.18" type="11" value="3.65" speed="13.06"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="371.40" end="382.60" ego="av237" foe="sumo226">
        <minTTC time="379.30" position="0.85,-5.25" type="13" value="0.48" speed="6.88"/>
        <maxDRAC time="377.40" position="0.85,-5.25" type="11" value="0.84" speed="5.77"/>
        <PET time="380.11" position="0.85,-5.25" type="17" value="0.26" speed="6.00"/>
    </conflict>
    <conflict begin="358.80" end="378.00" ego="sumo220" foe="sumo227">
        <minTTC time="369.10" position="0.85,-1.75" type="10" value="48.54" speed="1.88"/>
        <maxDRAC time="358.80" position="1.75,-2.65" type="11" value="0.54" speed="3.23"/>
        <PET time="373.58" position="0.85,-1.75" type="17" value="1.49" speed="11.50"/>
    </conflict>
    <conflict begin="363.00" end="378.00" ego="sumo220" foe="av228">
        <minTTC time="368.60" position="0.85,-5.25" type="10" value="2.46" speed="2.07"/>
        <maxDRAC time="368.80" position="0.85,-5.25" type="10" value="1.36" speed="1.97"/>
        <PET time="372.96" position="0.85,-5.25" type="17" value="1.41" speed="10.15"/>
    </conflict>
    <conflict begin="362.20" end="386.20" ego="sumo231" foe="av225">
        <minTTC time="370.10" position="-0.25,-3.03" type="10" value="2425.17" speed="0.00"/>
        <maxDRAC time="363.50" position="-1.75,1.12" type="11" value="3.15" speed="16.14"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="363.00" end="379.30" ego="av223" foe="av228">
        <minTTC time="367.90" position="-1.90,-5.25" type="10" value="3.21" speed="8.01"/>
        <maxDRAC time="368.50" position="-0.45,-4.28" type="11" value="3.93" speed="7.47"/>
        <PET time="372.61" position="-1.90,-5.25" type="17" value="2.80" speed="8.30"/>
    </conflict>
    <conflict begin="367.30" end="383.80" ego="sumo231" foe="sumo232">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="370.40" position="-0.85,1.75" type="10" value="0.00" speed="0.01"/>
        <PET time="377.52" position="-0.85,1.75" type="17" value="1.48" speed="12.20"/>
    </conflict>
    <conflict begin="372.20" end="386.60" ego="av239" foe="av238">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <PET time="380.26" position="5.25,4.32" type="17" value="0.93" speed="8.30"/>
    </conflict>
    <conflict begin="371.40" end="387.10" ego="av237" foe="av230">
        <minTTC time="375.80" position="-5.25,-4.32" type="10" value="3.83" speed="8.10"/>
        <maxDRAC time="375.90" position="-6.18,-5.25" type="11" value="1.70" speed="7.68"/>
        <PET time="380.98" position="-5.25,-4.32" type="17" value="1.18" speed="4.52"/>
    </conflict>
    <conflict begin="371.80" end="387.10" ego="av238" foe="av230">
        <minTTC time="377.00" position="-4.32,5.25" type="11" value="2.64" speed="8.30"/>
        <maxDRAC time="376.50" position="-4.32,5.25" type="11" value="0.61" speed="8.30"/>
        <PET time="380.37" position="-4.32,5.25" type="17" value="0.80" speed="7.17"/>
    </conflict>
    <conflict begin="367.20" end="387.10" ego="sumo232" foe="av230">
        <minTTC time="377.50" position="-5.25,2.65" type="10" value="1.55" speed="6.67"/>
        <maxDRAC time="376.60" position="-5.25,2.65" type="10" value="1.16" speed="4.90"/>
        <PET time="378.97" position="-5.25,2.65" type="17" value="0.16" speed="13.32"/>
    </conflict>
    <conflict begin="367.30" end="381.90" ego="sumo232" foe="sumo231">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="370.40" position="-0.85,1.75" type="11" value="0.00" speed="2.45"/>
        <PET time="377.52" position="-0.85,1.75" type="17" value="1.48" speed="8.58"/>
    </conflict>
    <conflict begin="371.80" end="390.50" ego="av238" foe="sumo235">
        <minTTC time="379.40" position="-5.25,6.18" type="10" value="1.61" speed="5.19"/>
        <maxDRAC time="379.40" position="-5.25,6.18" type="10" value="1.73" speed="5.19"/>
        <PET time="382.99" position="-5.25,6.17" type="17" value="1.49" speed="8.30"/>
    </conflict>
    <conflict begin="352.30" end="392.00" ego="sumo226" foe="av225">
        <minTTC time="371.80" position="1.75,-16.06" type="3" value="1.28" speed="0.09"/>
        <maxDRAC time="371.70" position="1.75,-16.07" type="3" value="1.48" speed="0.07"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="371.40" end="382.60" ego="sumo226" foe="av237">
        <minTTC time="379.30" position="0.85,-5.25" type="12" value="0.48" speed="4.32"/>
        <maxDRAC time="377.40" position="0.85,-5.25" type="10" value="0.84" speed="2.59"/>
        <PET time="380.11" position="0.85,-5.25" type="17" value="0.26" speed="4.43"/>
    </conflict>
    <conflict begin="365.20" end="392.00" ego="sumo234" foe="av225">
        <minTTC time="381.60" position="-1.75,1.12" type="11" value="4.53" speed="1.79"/>
        <maxDRAC time="366.20" position="-1.75,1.12" type="11" value="1.62" speed="12.38"/>
        <PET time="385.33" position="-0.25,-3.03" type="17" value="0.62" speed="10.90"/>
    </conflict>
    <conflict begin="381.80" end="394.70" ego="av243" foe="av242">
        <minTTC time="386.20" position="6.18,5.25" type="11" value="2.23" speed="8.10"/>
        <maxDRAC time="386.20" position="6.18,5.25" type="11" value="1.57" speed="8.10"/>
        <PET time="389.75" position="6.17,5.25" type="17" value="0.15" speed="6.47"/>
    </conflict>
    <conflict begin="381.80" end="397.40" ego="av242" foe="av243">
        <minTTC time="386.20" position="6.18,5.25" type="10" value="2.23" speed="8.30"/>
        <maxDRAC time="386.20" position="6.18,5.25" type="10" value="1.57" speed="8.30"/>
        <PET time="389.75" position="6.17,5.25" type="17" value="0.15" speed="8.30"/>
    </conflict>
    <conflict begin="372.20" end="386.10" ego="av238" foe="av239">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <PET time="380.26" position="5.25,4.32" type="17" value="0.93" speed="5.95"/>
    </conflict>
    <conflict begin="367.20" end="383.80" ego="av230" foe="sumo232">
        <minTTC time="377.50" position="-5.25,2.65" type="11" value="1.55" speed="5.86"/>
        <maxDRAC time="376.60" position="-5.25,2.65" type="11" value="1.16" speed="6.37"/>
        <PET time="378.97" position="-5.25,2.65" type="17" value="0.16" speed="4.20"/>
    </conflict>
    <conflict begin="371.40" end="388.20" ego="av230" foe="av237">
        <minTTC time="375.80" position="-5.25,-4.32" type="11" value="3.83" speed="7.03"/>
        <maxDRAC time="375.90" position="-6.18,-5.25" type="10" value="1.70" speed="7.10"/>
        <PET time="380.98" position="-5.25,-4.32" type="17" value="1.18" speed="7.36"/>
    </conflict>
    <conflict begin="371.80" end="386.60" ego="av230" foe="av238">
        <minTTC time="377.00" position="-4.32,5.25" type="10" value="2.64" speed="5.99"/>
        <maxDRAC time="376.50" position="-4.32,5.25" type="10" value="0.61" speed="6.52"/>
        <PET time="380.37" position="-4.32,5.25" type="17" value="0.80" speed="6.27"/>
    </conflict>
    <conflict begin="370.00" end="392.00" ego="sumo235" foe="av225">
        <minTTC time="381.60" position="-4.31,0.46" type="10" value="5.03" speed="1.53"/>
        <maxDRAC time="379.50" position="-5.25,1.90" type="11" value="1.14" speed="5.40"/>
        <PET time="386.11" position="-4.31,0.46" type="17" value="1.32" speed="10.13"/>
    </conflict>
    <conflict begin="371.80" end="386.60" ego="sumo235" foe="av238">
        <minTTC time="379.40" position="-5.25,6.18" type="11" value="1.61" speed="5.58"/>
        <maxDRAC time="379.40" position="-5.25,6.18" type="11" value="1.73" speed="5.58"/>
        <PET time="382.99" position="-5.25,6.17" type="17" value="1.49" speed="6.89"/>
    </conflict>
    <conflict begin="381.80" end="401.00" ego="av243" foe="sumo241">
        <minTTC time="387.10" position="-0.85,5.25" type="11" value="5.19" speed="3.92"/>
        <maxDRAC time="386.20" position="-0.85,5.25" type="11" value="1.12" speed="8.10"/>
        <PET time="393.37" position="-1.75,6.18" type="17" value="1.47" speed="8.30"/>
    </conflict>
    <conflict begin="374.10" end="401.00" ego="av233" foe="sumo241">
        <minTTC time="392.60" position="-1.75,1.12" type="10" value="3.10" speed="6.60"/>
        <maxDRAC time="392.70" position="-0.25,-3.03" type="11" value="1.75" speed="6.09"/>
        <PET time="395.71" position="-0.25,-3.03" type="17" value="0.38" speed="6.70"/>
    </conflict>
    <conflict begin="374.10" end="402.50" ego="sumo241" foe="av233">
        <minTTC time="392.60" position="-1.75,1.12" type="11" value="3.10" speed="2.47"/>
        <maxDRAC time="392.70" position="-0.25,-3.03" type="10" value="1.75" speed="2.69"/>
        <PET time="395.71" position="-0.25,-3.03" type="17" value="0.38" speed="10.59"/>
    </conflict>
    <conflict begin="381.80" end="397.40" ego="sumo241" foe="av243">
        <minTTC time="387.10" position="-0.85,5.25" type="10" value="5.19" speed="3.12"/>
        <maxDRAC time="386.20" position="-0.85,5.25" type="10" value="1.12" speed="1.87"/>
        <PET time="393.37" position="-1.75,6.18" type="17" value="1.47" speed="6.59"/>
    </conflict>
    <conflict begin="362.20" end="381.90" ego="av225" foe="sumo231">
        <minTTC time="370.10" position="-0.25,-3.03" type="11" value="2425.17" speed="0.01"/>
        <maxDRAC time="363.50" position="-1.75,1.12" type="10" value="3.15" speed="8.30"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="365.20" end="390.40" ego="av225" foe="sumo234">
        <minTTC time="381.60" position="-1.75,1.12" type="10" value="4.53" speed="2.60"/>
        <maxDRAC time="366.20" position="-1.75,1.12" type="10" value="1.62" speed="3.60"/>
        <PET time="385.33" position="-0.25,-3.03" type="17" value="0.62" speed="8.30"/>
    </conflict>
    <conflict begin="370.00" end="390.50" ego="av225" foe="sumo235">
        <minTTC time="381.60" position="-4.31,0.46" type="11" value="5.03" speed="2.60"/>
        <maxDRAC time="379.50" position="-5.25,1.90" type="10" value="1.14" speed="3.20"/>
        <PET time="386.11" position="-4.31,0.46" type="17" value="1.32" speed="8.02"/>
    </conflict>
    <conflict begin="392.90" end="404.70" ego="sumo253" foe="av246">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="395.30" position="6.18,5.25" type="11" value="3.49" speed="12.65"/>
        <PET time="401.51" position="6.17,5.25" type="17" value="1.86" speed="5.68"/>
    </conflict>
    <conflict begin="391.00" end="399.30" ego="av246" foe="sumo250">
        <minTTC time="397.50" position="5.25,0.85" type="13" value="1.01" speed="7.86"/>
        <maxDRAC time="391.40" position="6.18,1.75" type="10" value="2.93" speed="8.30"/>
        <PET time="398.46" position="5.25,0.85" type="17" value="0.11" speed="8.27"/>
    </conflict>
    <conflict begin="392.90" end="409.70" ego="av246" foe="sumo253">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="395.30" position="6.18,5.25" type="10" value="3.49" speed="8.30"/>
        <PET time="401.51" position="6.17,5.25" type="17" value="1.86" speed="8.30"/>
    </conflict>
    <conflict begin="399.70" end="415.60" ego="sumo259" foe="sumo258">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="402.80" position="4.35,-1.75" type="10" value="2.13" speed="7.08"/>
        <PET time="411.82" position="5.25,-2.65" type="17" value="1.24" speed="5.59"/>
    </conflict>
    <conflict begin="391.00" end="399.30" ego="sumo250" foe="av246">
        <minTTC time="397.50" position="5.25,0.85" type="12" value="1.01" speed="5.06"/>
        <maxDRAC time="391.40" position="6.18,1.75" type="11" value="2.93" speed="15.26"/>
        <PET time="398.46" position="5.25,0.85" type="17" value="0.11" speed="8.02"/>
    </conflict>
    <conflict begin="400.60" end="418.10" ego="av255" foe="sumo251">
        <minTTC time="410.90" position="-4.82,-0.73" type="11" value="2.46" speed="4.64"/>
        <maxDRAC time="404.80" position="-4.82,-0.73" type="11" value="0.90" speed="7.09"/>
        <PET time="413.14" position="-4.82,-0.73" type="17" value="0.36" speed="8.22"/>
    </conflict>
    <conflict begin="399.70" end="419.50" ego="sumo258" foe="sumo259">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="402.80" position="4.35,-1.75" type="11" value="2.13" speed="11.04"/>
        <PET time="411.82" position="5.25,-2.65" type="17" value="1.24" speed="13.29"/>
    </conflict>
    <conflict begin="409.00" end="424.70" ego="sumo267" foe="av263">
        <minTTC time="411.60" position="4.35,-5.25" type="10" value="3.64" speed="9.69"/>
        <maxDRAC time="409.20" position="5.25,-6.17" type="11" value="2.27" speed="15.20"/>
        <PET time="421.05" position="5.25,-6.18" type="17" value="1.48" speed="6.44"/>
    </conflict>
    <conflict begin="408.10" end="422.80" ego="av263" foe="sumo265">
        <minTTC time="410.00" position="-2.65,-5.25" type="11" value="4.40" speed="8.30"/>
        <maxDRAC time="410.10" position="-1.75,-4.33" type="10" value="2.64" speed="8.30"/>
        <PET time="417.76" position="-2.65,-5.25" type="17" value="0.01" speed="7.76"/>
    </conflict>
    <conflict begin="400.60" end="420.00" ego="sumo251" foe="av255">
        <minTTC time="410.90" position="-4.82,-0.73" type="10" value="2.46" speed="4.67"/>
        <maxDRAC time="404.80" position="-4.82,-0.73" type="10" value="0.90" speed="4.03"/>
        <PET time="413.14" position="-4.82,-0.73" type="17" value="0.36" speed="10.87"/>
    </conflict>
    <conflict begin="408.10" end="420.00" ego="sumo265" foe="av255">
        <minTTC time="410.00" position="-3.65,-0.10" type="10" value="3.62" speed="14.28"/>
        <maxDRAC time="410.10" position="-1.75,3.62" type="11" value="3.33" speed="13.83"/>
        <PET time="415.76" position="-1.75,3.62" type="17" value="1.64" speed="7.73"/>
    </conflict>
    <conflict begin="408.10" end="424.70" ego="sumo265" foe="av263">
        <minTTC time="410.00" position="-2.65,-5.25" type="10" value="4.40" speed="14.28"/>
        <maxDRAC time="410.10" position="-1.75,-4.33" type="11" value="2.64" speed="13.83"/>
        <PET time="417.76" position="-2.65,-5.25" type="17" value="0.01" speed="11.44"/>
    </conflict>
    <conflict begin="408.10" end="418.10" ego="sumo265" foe="sumo251">
        <minTTC time="410.00" position="-1.75,1.10" type="11" value="2.25" speed="14.28"/>
        <maxDRAC time="410.10" position="-1.75,1.10" type="11" value="3.11" speed="13.83"/>
        <PET time="416.19" position="-1.75,1.10" type="17" value="3.78" speed="8.26"/>
    </conflict>
    <conflict begin="408.10" end="422.80" ego="sumo251" foe="sumo265">
        <minTTC time="410.00" position="-1.75,1.10" type="10" value="2.25" speed="2.81"/>
        <maxDRAC time="410.10" position="-1.75,1.10" type="10" value="3.11" speed="3.04"/>
        <PET time="416.19" position="-1.75,1.10" type="17" value="3.78" speed="10.25"/>
    </conflict>
    <conflict begin="413.50" end="428.10" ego="sumo268" foe="sumo264">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="415.60" position="-3.60,-1.75" type="11" value="3.21" speed="13.26"/>
        <PET time="424.29" position="-3.60,-1.75" type="17" value="2.06" speed="7.55"/>
    </conflict>
    <conflict begin="409.00" end="428.70" ego="av263" foe="sumo267">
        <minTTC time="411.60" position="4.35,-5.25" type="11" value="3.64" speed="8.30"/>
        <maxDRAC time="409.20" position="5.25,-6.17" type="10" value="2.27" speed="8.30"/>
        <PET time="421.05" position="5.25,-6.18" type="17" value="1.48" speed="8.30"/>
    </conflict>
    <conflict begin="413.40" end="428.70" ego="av266" foe="sumo267">
        <minTTC time="418.00" position="5.25,-1.90" type="10" value="47.25" speed="8.00"/>
        <maxDRAC time="420.20" position="4.31,-0.46" type="11" value="1.81" speed="7.98"/>
        <PET time="423.12" position="4.31,-0.46" type="17" value="0.16" speed="8.25"/>
    </conflict>
    <conflict begin="413.40" end="429.00" ego="sumo267" foe="av266">
        <minTTC time="418.00" position="5.25,-1.90" type="11" value="47.25" speed="0.19"/>
        <maxDRAC time="420.20" position="4.31,-0.46" type="10" value="1.81" speed="2.29"/>
        <PET time="423.12" position="4.31,-0.46" type="17" value="0.16" speed="9.71"/>
    </conflict>
    <conflict begin="413.50" end="431.40" ego="sumo264" foe="sumo268">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="415.60" position="-3.60,-1.75" type="10" value="3.21" speed="3.72"/>
        <PET time="424.29" position="-3.60,-1.75" type="17" value="2.06" speed="12.97"/>
    </conflict>
    <conflict begin="418.60" end="431.40" ego="av269" foe="sumo268">
        <minTTC time="423.10" position="-5.25,-0.85" type="11" value="2.92" speed="8.30"/>
        <maxDRAC time="422.90" position="-5.25,-0.85" type="11" value="0.83" speed="8.30"/>
        <PET time="426.02" position="-5.25,-0.85" type="17" value="1.02" speed="8.30"/>
    </conflict>
    <conflict begin="408.10" end="422.80" ego="av255" foe="sumo265">
        <minTTC time="410.00" position="-3.65,-0.10" type="11" value="3.62" speed="4.71"/>
        <maxDRAC time="410.10" position="-1.75,3.62" type="10" value="3.33" speed="4.86"/>
        <PET time="415.76" position="-1.75,3.62" type="17" value="1.64" speed="8.30"/>
    </conflict>
    <conflict begin="423.30" end="433.90" ego="sumo274" foe="sumo271">
        <minTTC time="425.50" position="-3.60,-1.75" type="11" value="2.01" speed="13.43"/>
        <maxDRAC time="425.60" position="-3.60,-1.75" type="11" value="3.17" speed="12.98"/>
        <PET time="431.12" position="-3.60,-1.75" type="17" value="3.04" speed="7.44"/>
    </conflict>
    <conflict begin="420.20" end="435.00" ego="sumo271" foe="av270">
        <minTTC time="426.10" position="-0.18,-5.25" type="10" value="2.26" speed="3.54"/>
        <maxDRAC time="422.00" position="1.12,-6.27" type="11" value="2.16" speed="8.94"/>
        <PET time="428.49" position="-0.18,-5.25" type="17" value="0.81" speed="9.30"/>
    </conflict>
    <conflict begin="420.20" end="435.00" ego="av269" foe="av270">
        <minTTC time="424.10" position="-6.18,-5.25" type="10" value="2.68" speed="8.30"/>
        <maxDRAC time="424.10" position="-6.18,-5.25" type="10" value="0.73" speed="8.30"/>
        <PET time="427.44" position="-6.17,-5.25" type="17" value="0.23" speed="8.30"/>
    </conflict>
    <conflict begin="423.30" end="438.20" ego="sumo271" foe="sumo274">
        <minTTC time="425.50" position="-3.60,-1.75" type="10" value="2.01" speed="2.35"/>
        <maxDRAC time="425.60" position="-3.60,-1.75" type="10" value="3.17" speed="2.58"/>
        <PET time="431.12" position="-3.60,-1.75" type="17" value="3.04" speed="12.46"/>
    </conflict>
    <conflict begin="420.20" end="432.30" ego="av270" foe="av269">
        <minTTC time="424.10" position="-6.18,-5.25" type="11" value="2.68" speed="8.28"/>
        <maxDRAC time="424.10" position="-6.18,-5.25" type="11" value="0.73" speed="8.28"/>
        <PET time="427.44" position="-6.17,-5.25" type="17" value="0.23" speed="6.64"/>
    </conflict>
    <conflict begin="420.20" end="433.90" ego="av270" foe="sumo271">
        <minTTC time="426.10" position="-0.18,-5.25" type="11" value="2.26" speed="7.09"/>
        <maxDRAC time="422.00" position="1.12,-6.27" type="10" value="2.16" speed="8.30"/>
        <PET time="428.49" position="-0.18,-5.25" type="17" value="0.81" speed="8.13"/>
    </conflict>
    <conflict begin="425.40" end="438.20" ego="av272" foe="sumo274">
        <minTTC time="430.00" position="-5.25,-0.85" type="11" value="2.82" speed="8.30"/>
        <maxDRAC time="425.60" position="-6.18,-1.75" type="10" value="2.53" speed="8.30"/>
        <PET time="432.82" position="-5.25,-0.85" type="17" value="1.00" speed="8.30"/>
    </conflict>
    <conflict begin="418.60" end="431.40" ego="sumo268" foe="av269">
        <minTTC time="423.10" position="-5.25,-0.85" type="10" value="2.92" speed="2.96"/>
        <maxDRAC time="422.90" position="-5.25,-0.85" type="10" value="0.83" speed="2.56"/>
        <PET time="426.02" position="-5.25,-0.85" type="17" value="1.02" speed="8.20"/>
    </conflict>
    <conflict begin="425.40" end="438.20" ego="sumo274" foe="av272">
        <minTTC time="430.00" position="-5.25,-0.85" type="10" value="2.82" speed="3.15"/>
        <maxDRAC time="425.60" position="-6.18,-1.75" type="11" value="2.53" speed="12.98"/>
        <PET time="432.82" position="-5.25,-0.85" type="17" value="1.00" speed="10.00"/>
    </conflict>
    <conflict begin="442.30" end="457.90" ego="sumo280" foe="sumo284">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="442.50" position="-1.75,-4.35" type="11" value="2.54" speed="13.59"/>
        <PET time="451.03" position="-2.65,-1.75" type="17" value="1.28" speed="12.97"/>
    </conflict>
    <conflict begin="445.00" end="460.50" ego="av281" foe="sumo285">
        <minTTC time="453.00" position="-0.81,2.19" type="11" value="2.09" speed="5.63"/>
        <maxDRAC time="445.00" position="-0.73,4.85" type="10" value="2.00" speed="8.30"/>
        <PET time="455.30" position="-0.81,2.19" type="17" value="0.76" speed="7.60"/>
    </conflict>
    <conflict begin="442.30" end="455.20" ego="sumo284" foe="sumo280">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="442.50" position="-1.75,-4.35" type="10" value="2.54" speed="14.62"/>
        <PET time="451.03" position="-2.65,-1.75" type="17" value="1.28" speed="7.78"/>
    </conflict>
    <conflict begin="445.00" end="461.60" ego="sumo285" foe="av281">
        <minTTC time="453.00" position="-0.81,2.19" type="10" value="2.09" speed="4.09"/>
        <maxDRAC time="445.00" position="-0.73,4.85" type="11" value="2.00" speed="14.04"/>
        <PET time="455.30" position="-0.81,2.19" type="17" value="0.76" speed="10.34"/>
    </conflict>
    <conflict begin="450.40" end="465.50" ego="sumo287" foe="sumo291">
        <minTTC time="453.70" position="-1.75,-4.35" type="10" value="2.93" speed="10.89"/>
        <maxDRAC time="453.80" position="-2.65,-5.25" type="11" value="2.67" speed="10.45"/>
        <PET time="461.67" position="-2.65,-5.25" type="17" value="1.18" speed="7.64"/>
    </conflict>
    <conflict begin="450.40" end="468.50" ego="sumo291" foe="sumo287">
        <minTTC time="453.70" position="-1.75,-4.35" type="11" value="2.93" speed="8.92"/>
        <maxDRAC time="453.80" position="-2.65,-5.25" type="10" value="2.67" speed="9.13"/>
        <PET time="461.67" position="-2.65,-5.25" type="17" value="1.18" speed="13.76"/>
    </conflict>
    <conflict begin="458.60" end="472.80" ego="av292" foe="sumo295">
        <minTTC time="460.00" position="-6.15,-5.25" type="11" value="5.18" speed="8.30"/>
        <maxDRAC time="459.50" position="-5.25,-4.33" type="10" value="1.66" speed="8.30"/>
        <PET time="467.67" position="-5.25,-4.32" type="17" value="1.21" speed="8.30"/>
    </conflict>
    <conflict begin="452.60" end="468.50" ego="sumo287" foe="av286">
        <minTTC time="459.60" position="-6.17,-5.25" type="11" value="2.84" speed="1.33"/>
        <maxDRAC time="453.80" position="-6.18,-5.25" type="11" value="2.22" speed="10.45"/>
        <PET time="462.43" position="-5.25,-4.35" type="17" value="0.23" speed="9.24"/>
    </conflict>
    <conflict begin="452.60" end="468.60" ego="sumo288" foe="av286">
        <minTTC time="460.30" position="-6.17,-1.75" type="11" value="0.42" speed="3.30"/>
        <maxDRAC time="460.40" position="-6.17,-1.75" type="11" value="2.51" speed="2.40"/>
        <PET time="464.05" position="-6.17,-1.75" type="17" value="1.09" speed="5.68"/>
    </conflict>
    <conflict begin="457.10" end="472.30" ego="sumo288" foe="sumo295">
        <minTTC time="459.70" position="-5.25,-0.85" type="10" value="2.86" speed="2.09"/>
        <maxDRAC time="459.50" position="-5.25,-0.85" type="10" value="1.84" speed="1.73"/>
        <PET time="467.20" position="-5.25,-0.85" type="17" value="1.34" speed="10.23"/>
    </conflict>
    <conflict begin="462.60" end="476.90" ego="av296" foe="sumo289">
        <minTTC time="468.80" position="1.75,4.32" type="10" value="3.99" speed="4.29"/>
        <maxDRAC time="468.30" position="2.65,5.25" type="11" value="1.04" speed="6.55"/>
        <PET time="472.02" position="2.65,5.25" type="17" value="0.14" speed="7.18"/>
    </conflict>
    <conflict begin="462.50" end="479.10" ego="sumo289" foe="av296">
        <minTTC time="468.80" position="1.75,4.32" type="11" value="3.99" speed="2.87"/>
        <maxDRAC time="468.30" position="2.65,5.25" type="10" value="1.04" speed="1.86"/>
        <PET time="472.02" position="2.65,5.25" type="17" value="0.14" speed="10.48"/>
    </conflict>
    <conflict begin="452.60" end="468.50" ego="av286" foe="sumo287">
        <minTTC time="459.60" position="-6.17,-5.25" type="10" value="2.84" speed="7.08"/>
        <maxDRAC time="453.80" position="-6.18,-5.25" type="10" value="2.22" speed="8.30"/>
        <PET time="462.43" position="-5.25,-4.35" type="17" value="0.23" speed="7.30"/>
    </conflict>
    <conflict begin="452.60" end="472.30" ego="av286" foe="sumo288">
        <minTTC time="460.30" position="-6.17,-1.75" type="10" value="0.42" speed="2.46"/>
        <maxDRAC time="460.40" position="-6.17,-1.75" type="10" value="2.51" speed="1.91"/>
        <PET time="464.05" position="-6.17,-1.75" type="17" value="1.09" speed="8.30"/>
    </conflict>
    <conflict begin="457.10" end="472.30" ego="sumo295" foe="sumo288">
        <minTTC time="459.70" position="-5.25,-0.85" type="11" value="2.86" speed="10.49"/>
        <maxDRAC time="459.50" position="-5.25,-0.85" type="11" value="1.84" speed="10.87"/>
        <PET time="467.20" position="-5.25,-0.85" type="17" value="1.34" speed="8.62"/>
    </conflict>
    <conflict begin="458.60" end="472.80" ego="sumo295" foe="av292">
        <minTTC time="460.00" position="-6.15,-5.25" type="10" value="5.18" speed="9.75"/>
        <maxDRAC time="459.50" position="-5.25,-4.33" type="11" value="1.66" speed="10.87"/>
        <PET time="467.67" position="-5.25,-4.32" type="17" value="1.21" speed="9.38"/>
    </conflict>
    <conflict begin="479.40" end="493.30" ego="sumo301" foe="sumo305">
        <minTTC time="481.40" position="-1.75,6.15" type="10" value="1.85" speed="4.30"/>
        <maxDRAC time="481.50" position="-1.75,6.15" type="10" value="3.56" speed="4.48"/>
        <PET time="486.59" position="-1.75,6.15" type="17" value="3.02" speed="13.69"/>
    </conflict>
    <conflict begin="479.40" end="489.00" ego="sumo305" foe="sumo301">
        <minTTC time="481.40" position="-1.75,6.15" type="11" value="1.85" speed="13.86"/>
        <maxDRAC time="481.50" position="-1.75,6.15" type="11" value="3.56" speed="13.42"/>
        <PET time="486.59" position="-1.75,6.15" type="17" value="3.02" speed="6.70"/>
    </conflict>
    <conflict begin="479.80" end="495.50" ego="sumo305" foe="av302">
        <minTTC time="485.00" position="-1.75,3.62" type="11" value="5.57" speed="1.27"/>
        <maxDRAC time="481.30" position="-1.75,3.62" type="11" value="3.06" speed="14.22"/>
        <PET time="488.56" position="-3.65,-0.10" type="17" value="0.37" speed="9.91"/>
    </conflict>
    <conflict begin="480.60" end="496.00" ego="sumo305" foe="av303">
        <minTTC time="487.20" position="-2.65,-5.25" type="10" value="2.54" speed="5.45"/>
        <maxDRAC time="481.30" position="-1.75,-4.33" type="11" value="2.52" speed="14.22"/>
        <PET time="489.19" position="-2.65,-5.25" type="17" value="0.04" speed="10.80"/>
    </conflict>
    <conflict begin="487.00" end="502.20" ego="av308" foe="sumo307">
        <minTTC time="493.70" position="-0.21,-5.25" type="10" value="3.99" speed="4.76"/>
        <maxDRAC time="489.60" position="-0.21,-5.25" type="10" value="1.23" speed="8.30"/>
        <PET time="497.38" position="1.11,-6.24" type="17" value="0.69" speed="6.71"/>
    </conflict>
    <conflict begin="483.40" end="502.20" ego="av304" foe="sumo307">
        <minTTC time="488.50" position="-6.18,-5.25" type="10" value="2.79" speed="8.27"/>
        <maxDRAC time="489.70" position="-6.18,-5.25" type="10" value="1.35" speed="3.61"/>
        <PET time="494.58" position="-6.17,-5.25" type="17" value="1.47" speed="8.30"/>
    </conflict>
    <conflict begin="488.70" end="505.10" ego="sumo310" foe="av308">
        <minTTC time="489.00" position="-0.25,-3.03" type="10" value="5.00" speed="14.23"/>
        <maxDRAC time="490.70" position="-1.75,1.12" type="11" value="3.07" speed="13.86"/>
        <PET time="501.09" position="-1.75,1.12" type="17" value="1.78" speed="7.84"/>
    </conflict>
    <conflict begin="495.40" end="505.10" ego="sumo313" foe="av308">
        <minTTC time="496.10" position="0.10,-3.65" type="10" value="3.44" speed="16.38"/>
        <maxDRAC time="496.70" position="-3.62,-1.75" type="11" value="3.61" speed="15.79"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="479.80" end="494.20" ego="av302" foe="sumo305">
        <minTTC time="485.00" position="-1.75,3.62" type="10" value="5.57" speed="8.07"/>
        <maxDRAC time="481.30" position="-1.75,3.62" type="10" value="3.06" speed="8.30"/>
        <PET time="488.56" position="-3.65,-0.10" type="17" value="0.37" speed="7.54"/>
    </conflict>
    <conflict begin="480.60" end="494.20" ego="av303" foe="sumo305">
        <minTTC time="487.20" position="-2.65,-5.25" type="11" value="2.54" speed="3.92"/>
        <maxDRAC time="481.30" position="-1.75,-4.33" type="10" value="2.52" speed="8.30"/>
        <PET time="489.19" position="-2.65,-5.25" type="17" value="0.04" speed="8.30"/>
    </conflict>
    <conflict begin="483.40" end="498.20" ego="sumo307" foe="av304">
        <minTTC time="488.50" position="-6.18,-5.25" type="11" value="2.79" speed="5.45"/>
        <maxDRAC time="489.70" position="-6.18,-5.25" type="11" value="1.35" speed="5.59"/>
        <PET time="494.58" position="-6.17,-5.25" type="17" value="1.47" speed="6.59"/>
    </conflict>
    <conflict begin="487.00" end="502.20" ego="sumo307" foe="av308">
        <minTTC time="493.70" position="-0.21,-5.25" type="11" value="3.99" speed="2.20"/>
        <maxDRAC time="489.60" position="-0.21,-5.25" type="11" value="1.23" speed="6.04"/>
        <PET time="497.38" position="1.11,-6.24" type="17" value="0.69" speed="11.66"/>
    </conflict>
    <conflict begin="494.60" end="507.70" ego="av311" foe="sumo310">
        <minTTC time="499.70" position="-2.65,-5.25" type="11" value="2.35" speed="6.92"/>
        <maxDRAC time="499.80" position="-2.65,-5.25" type="11" value="1.40" speed="6.62"/>
        <PET time="502.74" position="-2.65,-5.25" type="17" value="0.03" speed="8.30"/>
    </conflict>
    <conflict begin="494.60" end="509.50" ego="sumo310" foe="av311">
        <minTTC time="499.70" position="-2.65,-5.25" type="10" value="2.35" speed="3.35"/>
        <maxDRAC time="499.80" position="-2.65,-5.25" type="10" value="1.40" speed="3.53"/>
        <PET time="502.74" position="-2.65,-5.25" type="17" value="0.03" speed="10.63"/>
    </conflict>
    <conflict begin="494.10" end="509.50" ego="av309" foe="av311">
        <minTTC time="500.90" position="-5.25,-4.32" type="11" value="7.11" speed="1.72"/>
        <maxDRAC time="500.20" position="-5.25,-4.32" type="11" value="0.13" speed="1.89"/>
        <PET time="504.10" position="-5.25,-4.32" type="17" value="0.97" speed="7.09"/>
    </conflict>
    <conflict begin="494.60" end="509.50" ego="av311" foe="av309">
        <minTTC time="500.90" position="-5.25,-4.32" type="10" value="7.11" speed="3.83"/>
        <maxDRAC time="500.20" position="-5.25,-4.32" type="10" value="0.13" speed="5.44"/>
        <PET time="504.10" position="-5.25,-4.32" type="17" value="0.97" speed="8.30"/>
    </conflict>
    <conflict begin="488.70" end="507.70" ego="av308" foe="sumo310">
        <minTTC time="489.00" position="-0.25,-3.03" type="11" value="5.00" speed="8.30"/>
        <maxDRAC time="490.70" position="-1.75,1.12" type="10" value="3.07" speed="8.30"/>
        <PET time="501.09" position="-1.75,1.12" type="17" value="1.78" speed="8.29"/>
    </conflict>
    <conflict begin="495.10" end="511.70" ego="av308" foe="sumo313">
        <minTTC time="496.10" position="0.10,-3.65" type="11" value="3.44" speed="1.35"/>
        <maxDRAC time="496.70" position="-3.62,-1.75" type="10" value="3.61" speed="1.27"/>
        <PET time="506.85" position="-3.62,-1.75" type="17" value="7.65" speed="8.30"/>
    </conflict>
    <conflict begin="502.40" end="514.00" ego="sumo319" foe="sumo313">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="505.70" position="5.25,-2.65" type="11" value="1.76" speed="8.43"/>
        <PET time="510.40" position="5.25,-2.65" type="17" value="1.46" speed="5.68"/>
    </conflict>
    <conflict begin="503.40" end="517.30" ego="sumo319" foe="av315">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="504.70" position="5.25,4.33" type="11" value="2.44" speed="12.90"/>
        <PET time="511.88" position="5.25,4.32" type="17" value="1.14" speed="7.70"/>
    </conflict>
    <conflict begin="502.30" end="517.90" ego="sumo313" foe="sumo319">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="505.70" position="5.25,-2.65" type="10" value="1.76" speed="2.78"/>
        <PET time="510.40" position="5.25,-2.65" type="17" value="1.46" speed="14.97"/>
    </conflict>
    <conflict begin="504.60" end="517.30" ego="av317" foe="av315">
        <minTTC time="508.50" position="-1.12,6.27" type="11" value="2.68" speed="8.28"/>
        <maxDRAC time="508.50" position="-1.12,6.27" type="11" value="0.53" speed="8.28"/>
        <PET time="512.64" position="-1.12,6.27" type="17" value="1.17" speed="6.79"/>
    </conflict>
    <conflict begin="511.00" end="524.90" ego="sumo324" foe="av322">
        <minTTC time="512.80" position="-2.65,-5.25" type="10" value="5.20" speed="6.05"/>
        <maxDRAC time="513.50" position="-1.75,-4.32" type="11" value="1.11" speed="6.77"/>
        <PET time="520.20" position="-1.75,-4.32" type="17" value="1.19" speed="8.80"/>
    </conflict>
    <conflict begin="511.10" end="524.90" ego="sumo326" foe="av322">
        <minTTC time="516.70" position="0.85,-5.25" type="10" value="2.27" speed="5.96"/>
        <maxDRAC time="511.60" position="1.75,-6.17" type="11" value="2.09" speed="14.02"/>
        <PET time="520.83" position="1.75,-6.18" type="17" value="1.41" speed="6.47"/>
    </conflict>
    <conflict begin="501.20" end="520.10" ego="av312" foe="sumo318">
        <minTTC time="504.10" position="-4.35,5.25" type="11" value="3.54" speed="8.30"/>
        <maxDRAC time="504.40" position="-5.25,6.18" type="10" value="3.10" speed="8.30"/>
        <PET time="513.77" position="-5.25,6.18" type="17" value="5.37" speed="8.30"/>
    </conflict>
    <conflict begin="503.40" end="517.30" ego="av315" foe="sumo319">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="504.70" position="5.25,4.33" type="10" value="2.44" speed="8.30"/>
        <PET time="511.88" position="5.25,4.32" type="17" value="1.14" speed="6.43"/>
    </conflict>
    <conflict begin="501.20" end="513.50" ego="sumo318" foe="av312">
        <minTTC time="504.10" position="-4.35,5.25" type="10" value="3.54" speed="11.02"/>
        <maxDRAC time="504.40" position="-5.25,6.18" type="11" value="3.10" speed="10.28"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="510.40" end="524.90" ego="sumo318" foe="av322">
        <minTTC time="514.70" position="-6.15,-5.25" type="10" value="2.88" speed="4.71"/>
        <maxDRAC time="514.20" position="-6.15,-5.25" type="10" value="0.77" speed="3.77"/>
        <PET time="517.82" position="-6.15,-5.25" type="17" value="1.08" speed="12.19"/>
    </conflict>
    <conflict begin="511.00" end="523.40" ego="av322" foe="sumo316">
        <minTTC time="515.40" position="-0.18,-5.25" type="11" value="2.90" speed="8.30"/>
        <maxDRAC time="515.10" position="-0.18,-5.25" type="11" value="0.81" speed="8.30"/>
        <PET time="518.54" position="-0.18,-5.25" type="17" value="1.35" speed="8.30"/>
    </conflict>
    <conflict begin="511.00" end="521.80" ego="av322" foe="sumo318">
        <minTTC time="514.70" position="-6.15,-5.25" type="11" value="2.88" speed="8.30"/>
        <maxDRAC time="514.20" position="-6.15,-5.25" type="11" value="0.77" speed="8.30"/>
        <PET time="517.82" position="-6.15,-5.25" type="17" value="1.08" speed="8.30"/>
    </conflict>
    <conflict begin="511.00" end="524.90" ego="av322" foe="sumo324">
        <minTTC time="512.80" position="-2.65,-5.25" type="11" value="5.20" speed="8.30"/>
        <maxDRAC time="513.50" position="-1.75,-4.32" type="10" value="1.11" speed="8.30"/>
        <PET time="520.20" position="-1.75,-4.32" type="17" value="1.19" speed="8.30"/>
    </conflict>
    <conflict begin="511.00" end="524.90" ego="sumo316" foe="av322">
        <minTTC time="515.40" position="-0.18,-5.25" type="10" value="2.90" speed="2.96"/>
        <maxDRAC time="515.10" position="-0.18,-5.25" type="10" value="0.81" speed="2.30"/>
        <PET time="518.54" position="-0.18,-5.25" type="17" value="1.35" speed="11.06"/>
    </conflict>
    <conflict begin="504.60" end="517.30" ego="av315" foe="av317">
        <minTTC time="508.50" position="-1.12,6.27" type="10" value="2.68" speed="8.30"/>
        <maxDRAC time="508.50" position="-1.12,6.27" type="10" value="0.53" speed="8.30"/>
        <PET time="512.64" position="-1.12,6.27" type="17" value="1.17" speed="8.23"/>
    </conflict>
    <conflict begin="516.80" end="529.80" ego="sumo324" foe="sumo331">
        <minTTC time="518.00" position="-3.65,-0.10" type="10" value="2.99" speed="3.38"/>
        <maxDRAC time="519.20" position="-3.65,-0.10" type="12" value="3.28" speed="5.29"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="511.10" end="528.50" ego="av322" foe="sumo326">
        <minTTC time="516.70" position="0.85,-5.25" type="11" value="2.27" speed="6.63"/>
        <maxDRAC time="511.60" position="1.75,-6.17" type="10" value="2.09" speed="8.30"/>
        <PET time="520.83" position="1.75,-6.18" type="17" value="1.41" speed="8.30"/>
    </conflict>
    <conflict begin="519.80" end="535.80" ego="sumo333" foe="av327">
        <minTTC time="521.80" position="4.35,-5.25" type="10" value="8.18" speed="13.83"/>
        <maxDRAC time="521.90" position="5.25,-6.18" type="11" value="2.26" speed="13.43"/>
        <PET time="529.92" position="4.35,-5.25" type="17" value="0.13" speed="8.40"/>
    </conflict>
    <conflict begin="517.40" end="532.30" ego="av327" foe="sumo328">
        <minTTC time="519.00" position="-2.65,-5.25" type="11" value="5.40" speed="8.30"/>
        <maxDRAC time="519.70" position="-1.75,-4.32" type="10" value="1.35" speed="8.30"/>
        <PET time="528.73" position="-2.65,-5.25" type="17" value="1.49" speed="7.30"/>
    </conflict>
    <conflict begin="519.80" end="536.10" ego="av327" foe="sumo333">
        <minTTC time="521.80" position="4.35,-5.25" type="11" value="8.18" speed="3.99"/>
        <maxDRAC time="521.90" position="5.25,-6.18" type="10" value="2.26" speed="4.00"/>
        <PET time="529.92" position="4.35,-5.25" type="17" value="0.13" speed="8.16"/>
    </conflict>
    <conflict begin="517.10" end="536.70" ego="sumo328" foe="sumo331">
        <minTTC time="518.90" position="-1.75,3.60" type="11" value="2.44" speed="8.18"/>
        <maxDRAC time="519.00" position="-3.65,-0.10" type="10" value="3.40" speed="8.09"/>
        <PET time="530.11" position="-3.65,-0.10" type="17" value="3.82" speed="13.50"/>
    </conflict>
    <conflict begin="517.40" end="535.80" ego="sumo328" foe="av327">
        <minTTC time="519.00" position="-2.65,-5.25" type="10" value="5.40" speed="8.09"/>
        <maxDRAC time="519.70" position="-1.75,-4.32" type="11" value="1.35" speed="7.64"/>
        <PET time="528.73" position="-2.65,-5.25" type="17" value="1.49" speed="13.40"/>
    </conflict>
    <conflict begin="517.10" end="526.10" ego="sumo331" foe="sumo324">
        <minTTC time="518.00" position="-3.65,-0.10" type="11" value="2.99" speed="14.64"/>
        <maxDRAC time="519.20" position="-3.65,-0.10" type="13" value="3.28" speed="13.18"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="517.10" end="532.30" ego="sumo331" foe="sumo328">
        <minTTC time="518.90" position="-1.75,3.60" type="10" value="2.44" speed="14.50"/>
        <maxDRAC time="519.00" position="-3.65,-0.10" type="11" value="3.40" speed="14.08"/>
        <PET time="530.11" position="-3.65,-0.10" type="17" value="3.82" speed="7.24"/>
    </conflict>
    <conflict begin="527.50" end="540.70" ego="sumo331" foe="sumo339">
        <minTTC time="529.00" position="1.87,5.25" type="10" value="2.34" speed="2.98"/>
        <maxDRAC time="529.20" position="1.87,5.25" type="10" value="3.38" speed="3.36"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="523.50" end="543.40" ego="sumo329" foe="sumo335">
        <minTTC time="525.50" position="-2.65,-5.25" type="10" value="4.69" speed="4.69"/>
        <maxDRAC time="523.90" position="-2.65,-5.25" type="10" value="1.08" speed="2.11"/>
        <PET time="536.24" position="-2.65,-5.25" type="17" value="1.25" speed="12.59"/>
    </conflict>
    <conflict begin="529.00" end="542.70" ego="sumo340" foe="av336">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="530.70" position="6.18,1.75" type="11" value="3.09" speed="14.11"/>
        <PET time="539.90" position="6.17,1.75" type="17" value="2.72" speed="6.67"/>
    </conflict>
    <conflict begin="535.50" end="545.50" ego="sumo344" foe="sumo334">
        <minTTC time="537.60" position="-2.65,-1.75" type="11" value="2.11" speed="13.65"/>
        <maxDRAC time="537.70" position="-2.65,-1.75" type="11" value="3.16" speed="13.22"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="523.50" end="540.00" ego="sumo335" foe="sumo329">
        <minTTC time="525.50" position="-2.65,-5.25" type="11" value="4.69" speed="8.02"/>
        <maxDRAC time="523.90" position="-2.65,-5.25" type="11" value="1.08" speed="11.34"/>
        <PET time="536.24" position="-2.65,-5.25" type="17" value="1.25" speed="6.80"/>
    </conflict>
    <conflict begin="529.00" end="542.70" ego="sumo335" foe="av336">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="529.40" position="4.32,-5.25" type="11" value="0.74" speed="5.17"/>
        <PET time="537.46" position="4.32,-5.25" type="17" value="1.12" speed="8.57"/>
    </conflict>
    <conflict begin="527.80" end="537.00" ego="sumo339" foe="sumo331">
        <minTTC time="529.00" position="1.87,5.25" type="11" value="2.34" speed="16.35"/>
        <maxDRAC time="529.20" position="1.87,5.25" type="11" value="3.38" speed="15.47"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="535.20" end="550.10" ego="sumo334" foe="sumo344">
        <minTTC time="537.60" position="-2.65,-1.75" type="10" value="2.11" speed="3.44"/>
        <maxDRAC time="537.70" position="-2.65,-1.75" type="10" value="3.16" speed="3.69"/>
        <PET time="547.76" position="-2.65,-1.75" type="17" value="7.69" speed="12.69"/>
    </conflict>
    <conflict begin="530.90" end="547.10" ego="sumo341" foe="sumo339">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="530.90" position="-4.35,5.25" type="10" value="1.40" speed="11.71"/>
        <PET time="543.48" position="-5.25,6.15" type="17" value="1.43" speed="7.00"/>
    </conflict>
    <conflict begin="530.90" end="551.00" ego="sumo339" foe="sumo341">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="530.90" position="-4.35,5.25" type="11" value="1.40" speed="7.83"/>
        <PET time="543.48" position="-5.25,6.15" type="17" value="1.43" speed="14.55"/>
    </conflict>
    <conflict begin="533.00" end="547.50" ego="sumo340" foe="av338">
        <minTTC time="539.10" position="5.25,0.85" type="10" value="3.55" speed="2.58"/>
        <maxDRAC time="538.30" position="5.25,0.85" type="10" value="1.08" speed="1.05"/>
        <PET time="542.59" position="5.25,0.85" type="17" value="1.44" speed="10.97"/>
    </conflict>
    <conflict begin="535.50" end="551.00" ego="sumo344" foe="sumo341">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="535.50" position="-5.25,-0.85" type="10" value="1.25" speed="13.81"/>
        <PET time="547.03" position="-6.15,-1.75" type="17" value="1.43" speed="6.59"/>
    </conflict>
    <conflict begin="529.00" end="542.70" ego="av336" foe="sumo335">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="529.40" position="4.32,-5.25" type="10" value="0.74" speed="8.30"/>
        <PET time="537.46" position="4.32,-5.25" type="17" value="1.12" speed="8.30"/>
    </conflict>
    <conflict begin="529.00" end="547.50" ego="av336" foe="sumo340">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="530.70" position="6.18,1.75" type="10" value="3.09" speed="8.30"/>
        <PET time="539.90" position="6.17,1.75" type="17" value="2.72" speed="8.30"/>
    </conflict>
    <conflict begin="533.00" end="547.50" ego="av338" foe="sumo340">
        <minTTC time="539.10" position="5.25,0.85" type="11" value="3.55" speed="3.96"/>
        <maxDRAC time="538.30" position="5.25,0.85" type="11" value="1.08" speed="7.38"/>
        <PET time="542.59" position="5.25,0.85" type="17" value="1.44" speed="8.19"/>
    </conflict>
    <conflict begin="535.50" end="554.70" ego="sumo344" foe="sumo343">
        <minTTC time="535.60" position="-2.65,-1.75" type="11" value="4.08" speed="13.83"/>
        <maxDRAC time="537.70" position="-2.65,-1.75" type="11" value="3.13" speed="13.22"/>
        <PET time="550.35" position="-1.75,-0.85" type="17" value="1.52" speed="12.11"/>
    </conflict>
    <conflict begin="538.60" end="554.40" ego="av338" foe="sumo348">
        <minTTC time="540.50" position="6.27,1.12" type="10" value="2.08" speed="5.04"/>
        <maxDRAC time="541.20" position="6.27,1.12" type="10" value="3.31" speed="2.63"/>
        <PET time="551.93" position="6.27,1.12" type="17" value="8.59" speed="8.30"/>
    </conflict>
    <conflict begin="538.60" end="549.00" ego="sumo348" foe="av338">
        <minTTC time="540.50" position="6.27,1.12" type="11" value="2.08" speed="13.23"/>
        <maxDRAC time="541.20" position="6.27,1.12" type="11" value="3.31" speed="11.39"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="535.50" end="554.70" ego="sumo341" foe="sumo344">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="535.50" position="-5.25,-0.85" type="11" value="1.25" speed="6.38"/>
        <PET time="547.03" position="-6.15,-1.75" type="17" value="1.43" speed="11.67"/>
    </conflict>
    <conflict begin="547.40" end="558.20" ego="av351" foe="sumo342">
        <minTTC time="550.30" position="-1.11,6.24" type="11" value="3.67" speed="8.30"/>
        <maxDRAC time="550.10" position="-1.11,6.24" type="11" value="0.57" speed="8.30"/>
        <PET time="553.98" position="-1.11,6.24" type="17" value="1.36" speed="8.30"/>
    </conflict>
    <conflict begin="547.40" end="559.30" ego="av351" foe="sumo348">
        <minTTC time="551.30" position="2.19,0.81" type="11" value="3.45" speed="8.30"/>
        <maxDRAC time="551.00" position="2.19,0.81" type="11" value="0.61" speed="8.30"/>
        <PET time="554.77" position="2.19,0.81" type="17" value="1.42" speed="8.30"/>
    </conflict>
    <conflict begin="535.50" end="554.70" ego="sumo343" foe="sumo344">
        <minTTC time="535.60" position="-2.65,-1.75" type="10" value="4.08" speed="12.80"/>
        <maxDRAC time="537.70" position="-2.65,-1.75" type="10" value="3.13" speed="7.86"/>
        <PET time="550.35" position="-1.75,-0.85" type="17" value="1.52" speed="8.51"/>
    </conflict>
    <conflict begin="546.60" end="560.40" ego="sumo342" foe="av350">
        <minTTC time="551.90" position="-5.25,6.15" type="10" value="1.42" speed="6.78"/>
        <maxDRAC time="551.10" position="-5.25,6.15" type="10" value="1.52" speed="5.25"/>
        <PET time="553.25" position="-5.25,6.15" type="17" value="0.12" speed="11.25"/>
    </conflict>
    <conflict begin="547.40" end="558.40" ego="sumo342" foe="av351">
        <minTTC time="550.30" position="-1.11,6.24" type="10" value="3.67" speed="3.68"/>
        <maxDRAC time="550.10" position="-1.11,6.24" type="10" value="0.57" speed="3.22"/>
        <PET time="553.98" position="-1.11,6.24" type="17" value="1.36" speed="12.39"/>
    </conflict>
    <conflict begin="547.40" end="559.30" ego="sumo348" foe="av351">
        <minTTC time="551.30" position="2.19,0.81" type="10" value="3.45" speed="3.07"/>
        <maxDRAC time="551.00" position="2.19,0.81" type="10" value="0.61" speed="2.58"/>
        <PET time="554.77" position="2.19,0.81" type="17" value="1.42" speed="11.48"/>
    </conflict>
    <conflict begin="546.60" end="558.20" ego="av350" foe="sumo342">
        <minTTC time="551.90" position="-5.25,6.15" type="11" value="1.42" speed="7.70"/>
        <maxDRAC time="551.10" position="-5.25,6.15" type="11" value="1.52" speed="8.23"/>
        <PET time="553.25" position="-5.25,6.15" type="17" value="0.12" speed="8.30"/>
    </conflict>
    <conflict begin="555.80" end="569.50" ego="av352" foe="sumo354">
        <minTTC time="562.60" position="5.25,-1.87" type="11" value="2.23" speed="3.89"/>
        <maxDRAC time="557.60" position="4.28,-0.45" type="10" value="2.05" speed="8.30"/>
        <PET time="564.59" position="5.25,-1.87" type="17" value="0.11" speed="5.53"/>
    </conflict>
    <conflict begin="555.80" end="572.60" ego="sumo354" foe="av352">
        <minTTC time="562.60" position="5.25,-1.87" type="10" value="2.23" speed="5.52"/>
        <maxDRAC time="557.60" position="4.28,-0.45" type="11" value="2.05" speed="10.41"/>
        <PET time="564.59" position="5.25,-1.87" type="17" value="0.11" speed="10.92"/>
    </conflict>
    <conflict begin="560.20" end="580.30" ego="sumo359" foe="sumo357">
        <minTTC time="561.20" position="-0.85,1.75" type="11" value="3.84" speed="12.74"/>
        <maxDRAC time="561.50" position="-0.85,1.75" type="11" value="1.53" speed="11.83"/>
        <PET time="575.91" position="-0.85,1.75" type="17" value="1.49" speed="8.42"/>
    </conflict>
    <conflict begin="566.20" end="580.30" ego="av360" foe="sumo357">
        <minTTC time="572.40" position="-1.75,-4.32" type="10" value="3.21" speed="7.08"/>
        <maxDRAC time="572.50" position="-2.65,-5.25" type="11" value="2.18" speed="6.41"/>
        <PET time="575.32" position="-2.65,-5.25" type="17" value="0.08" speed="6.93"/>
    </conflict>
    <conflict begin="558.60" end="576.80" ego="sumo357" foe="av355">
        <minTTC time="562.20" position="-0.85,5.25" type="10" value="3.82" speed="4.70"/>
        <maxDRAC time="563.00" position="-1.75,6.17" type="11" value="1.62" speed="4.89"/>
        <PET time="572.67" position="-1.75,6.18" type="17" value="1.43" speed="6.73"/>
    </conflict>
    <conflict begin="560.20" end="582.20" ego="sumo357" foe="sumo359">
        <minTTC time="561.20" position="-0.85,1.75" type="10" value="3.84" speed="4.27"/>
        <maxDRAC time="561.50" position="-0.85,1.75" type="10" value="1.53" speed="4.16"/>
        <PET time="575.91" position="-0.85,1.75" type="17" value="1.49" speed="12.51"/>
    </conflict>
    <conflict begin="566.20" end="582.50" ego="sumo357" foe="av360">
        <minTTC time="572.40" position="-1.75,-4.32" type="11" value="3.21" speed="3.61"/>
        <maxDRAC time="572.50" position="-2.65,-5.25" type="10" value="2.18" speed="3.86"/>
        <PET time="575.32" position="-2.65,-5.25" type="17" value="0.08" speed="11.94"/>
    </conflict>
    <conflict begin="564.90" end="582.20" ego="sumo361" foe="sumo359">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="567.80" position="-1.75,2.65" type="11" value="0.67" speed="6.61"/>
        <PET time="578.10" position="-1.75,2.65" type="17" value="1.31" speed="7.67"/>
    </conflict>
    <conflict begin="564.90" end="585.00" ego="sumo359" foe="sumo361">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="567.80" position="-1.75,2.65" type="10" value="0.67" speed="1.76"/>
        <PET time="578.10" position="-1.75,2.65" type="17" value="1.31" speed="13.40"/>
    </conflict>
    <conflict begin="570.20" end="586.40" ego="av360" foe="sumo364">
        <minTTC time="572.20" position="4.35,-5.25" type="11" value="1.89" speed="8.10"/>
        <maxDRAC time="573.70" position="5.25,-6.18" type="10" value="2.96" speed="1.05"/>
        <PET time="578.79" position="5.25,-6.17" type="17" value="1.43" speed="8.30"/>
    </conflict>
    <conflict begin="558.60" end="580.30" ego="av355" foe="sumo357">
        <minTTC time="562.20" position="-0.85,5.25" type="11" value="3.82" speed="8.30"/>
        <maxDRAC time="563.00" position="-1.75,6.17" type="10" value="1.62" speed="7.70"/>
        <PET time="572.67" position="-1.75,6.18" type="17" value="1.43" speed="8.30"/>
    </conflict>
    <conflict begin="570.20" end="582.50" ego="sumo364" foe="av360">
        <minTTC time="572.20" position="4.35,-5.25" type="10" value="1.89" speed="11.99"/>
        <maxDRAC time="573.70" position="5.25,-6.18" type="11" value="2.96" speed="8.85"/>
        <PET time="578.79" position="5.25,-6.17" type="17" value="1.43" speed="6.70"/>
    </conflict>
    <conflict begin="577.50" end="592.10" ego="av365" foe="sumo369">
        <minTTC time="585.70" position="5.25,-1.87" type="11" value="1.54" speed="5.02"/>
        <maxDRAC time="579.80" position="4.28,-0.45" type="10" value="2.43" speed="5.55"/>
        <PET time="587.07" position="5.25,-1.87" type="17" value="0.08" speed="5.61"/>
    </conflict>
    <conflict begin="577.50" end="594.60" ego="sumo369" foe="av365">
        <minTTC time="585.70" position="5.25,-1.87" type="10" value="1.54" speed="6.50"/>
        <maxDRAC time="579.80" position="4.28,-0.45" type="11" value="2.43" speed="12.91"/>
        <PET time="587.07" position="5.25,-1.87" type="17" value="0.08" speed="12.33"/>
    </conflict>
    <conflict begin="583.20" end="598.90" ego="sumo376" foe="sumo375">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="585.10" position="1.75,-1.10" type="11" value="3.09" speed="14.00"/>
        <PET time="594.89" position="1.75,-1.10" type="17" value="1.68" speed="7.94"/>
    </conflict>
    <conflict begin="583.20" end="601.50" ego="sumo375" foe="sumo376">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="585.10" position="1.75,-1.10" type="10" value="3.09" speed="9.71"/>
        <PET time="594.89" position="1.75,-1.10" type="17" value="1.68" speed="12.69"/>
    </conflict>
    <conflict begin="584.20" end="599.90" ego="sumo375" foe="av370">
        <minTTC time="590.70" position="0.18,5.25" type="10" value="3.32" speed="2.56"/>
        <maxDRAC time="586.00" position="-1.12,6.27" type="11" value="2.19" speed="9.04"/>
        <PET time="592.97" position="0.18,5.25" type="17" value="0.24" speed="9.37"/>
    </conflict>
    <conflict begin="587.00" end="601.20" ego="sumo375" foe="av374">
        <minTTC time="592.40" position="5.25,-1.87" type="10" value="1.72" speed="6.23"/>
        <maxDRAC time="591.60" position="5.25,-1.87" type="10" value="1.16" speed="4.55"/>
        <PET time="594.55" position="5.25,-1.87" type="17" value="0.69" speed="11.85"/>
    </conflict>
    <conflict begin="587.00" end="598.90" ego="av374" foe="sumo375">
        <minTTC time="592.40" position="5.25,-1.87" type="11" value="1.72" speed="8.29"/>
        <maxDRAC time="591.60" position="5.25,-1.87" type="11" value="1.16" speed="8.04"/>
        <PET time="594.55" position="5.25,-1.87" type="17" value="0.69" speed="8.13"/>
    </conflict>
    <conflict begin="584.20" end="598.90" ego="av370" foe="sumo375">
        <minTTC time="590.70" position="0.18,5.25" type="11" value="3.32" speed="3.85"/>
        <maxDRAC time="586.00" position="-1.12,6.27" type="10" value="2.19" speed="8.30"/>
        <PET time="592.97" position="0.18,5.25" type="17" value="0.24" speed="5.62"/>
    </conflict>
    <conflict begin="594.70" end="606.10" ego="sumo384" foe="av372">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="598.00" position="-1.12,6.27" type="11" value="2.50" speed="8.28"/>
        <PET time="601.91" position="-1.12,6.27" type="17" value="1.47" speed="6.73"/>
    </conflict>
    <conflict begin="594.70" end="612.00" ego="sumo384" foe="av380">
        <minTTC time="600.90" position="0.18,5.25" type="10" value="2.40" speed="2.34"/>
        <maxDRAC time="596.80" position="-1.12,6.27" type="11" value="3.11" speed="13.60"/>
        <PET time="605.17" position="0.18,5.25" type="17" value="2.03" speed="12.76"/>
    </conflict>
    <conflict begin="595.80" end="613.40" ego="sumo384" foe="sumo386">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="596.90" position="0.25,3.03" type="11" value="3.21" speed="13.21"/>
        <PET time="605.47" position="1.75,-1.10" type="17" value="1.84" speed="14.16"/>
    </conflict>
    <conflict begin="595.80" end="612.00" ego="sumo386" foe="av380">
        <minTTC time="596.80" position="1.75,4.33" type="11" value="4.10" speed="12.72"/>
        <maxDRAC time="599.10" position="1.75,4.32" type="11" value="1.47" speed="9.19"/>
        <PET time="607.14" position="1.75,4.32" type="17" value="1.32" speed="6.67"/>
    </conflict>
    <conflict begin="595.80" end="609.30" ego="sumo386" foe="sumo384">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="596.90" position="0.25,3.03" type="10" value="3.21" speed="12.75"/>
        <PET time="605.47" position="1.75,-1.10" type="17" value="1.84" speed="4.87"/>
    </conflict>
    <conflict begin="594.70" end="606.10" ego="av372" foe="sumo384">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="598.00" position="-1.12,6.27" type="10" value="2.50" speed="3.74"/>
        <PET time="601.91" position="-1.12,6.27" type="17" value="1.47" speed="8.30"/>
    </conflict>
    <conflict begin="599.80" end="618.40" ego="sumo386" foe="av387">
        <minTTC time="607.90" position="1.75,11.00" type="6" value="1.35" speed="5.70"/>
        <maxDRAC time="607.90" position="1.75,11.00" type="6" value="2.92" speed="5.70"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="599.80" end="618.40" ego="av387" foe="sumo386">
        <minTTC time="607.90" position="1.75,11.00" type="7" value="1.35" speed="7.89"/>
        <maxDRAC time="607.90" position="1.75,11.00" type="7" value="2.92" speed="7.89"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="594.70" end="609.30" ego="av380" foe="sumo384">
        <minTTC time="600.90" position="0.18,5.25" type="11" value="2.40" speed="5.75"/>
        <maxDRAC time="596.80" position="-1.12,6.27" type="10" value="3.11" speed="6.19"/>
        <PET time="605.17" position="0.18,5.25" type="17" value="2.03" speed="6.47"/>
    </conflict>
    <conflict begin="595.80" end="612.00" ego="av380" foe="sumo386">
        <minTTC time="596.80" position="1.75,4.33" type="10" value="4.10" speed="6.19"/>
        <maxDRAC time="599.10" position="1.75,4.32" type="10" value="1.47" speed="3.13"/>
        <PET time="607.14" position="1.75,4.32" type="17" value="1.32" speed="8.30"/>
    </conflict>
    <conflict begin="599.40" end="623.60" ego="av385" foe="sumo388">
        <minTTC time="600.90" position="-1.12,6.27" type="10" value="4.35" speed="8.30"/>
        <maxDRAC time="602.90" position="-1.12,6.27" type="10" value="1.35" speed="8.30"/>
        <PET time="617.61" position="0.18,5.25" type="17" value="0.31" speed="7.98"/>
    </conflict>
    <conflict begin="599.40" end="624.10" ego="sumo388" foe="av385">
        <minTTC time="600.90" position="-1.12,6.27" type="11" value="4.35" speed="3.56"/>
        <maxDRAC time="602.90" position="-1.12,6.27" type="11" value="1.35" speed="4.63"/>
        <PET time="617.61" position="0.18,5.25" type="17" value="0.31" speed="8.13"/>
    </conflict>
    <conflict begin="603.40" end="626.30" ego="sumo392" foe="sumo393">
        <minTTC time="606.60" position="2.65,1.75" type="11" value="10.65" speed="2.43"/>
        <maxDRAC time="607.00" position="1.75,0.85" type="10" value="1.14" speed="2.83"/>
        <PET time="622.16" position="2.65,1.75" type="17" value="1.26" speed="7.62"/>
    </conflict>
    <conflict begin="605.90" end="621.60" ego="av390" foe="sumo397">
        <minTTC time="606.40" position="-6.17,-5.25" type="10" value="3.10" speed="8.30"/>
        <maxDRAC time="607.70" position="-6.18,-5.25" type="10" value="3.65" speed="5.62"/>
        <PET time="620.27" position="-6.17,-5.25" type="17" value="9.18" speed="8.30"/>
    </conflict>
    <conflict begin="603.40" end="629.00" ego="sumo393" foe="sumo392">
        <minTTC time="606.60" position="2.65,1.75" type="10" value="10.65" speed="8.97"/>
        <maxDRAC time="607.00" position="1.75,0.85" type="11" value="1.14" speed="8.06"/>
        <PET time="622.16" position="2.65,1.75" type="17" value="1.26" speed="12.98"/>
    </conflict>
    <conflict begin="613.40" end="624.10" ego="av401" foe="av385">
        <minTTC time="616.90" position="-5.25,6.18" type="11" value="3.07" speed="8.30"/>
        <maxDRAC time="616.60" position="-5.25,6.18" type="11" value="0.71" speed="8.30"/>
        <PET time="620.41" position="-5.25,6.18" type="17" value="1.38" speed="8.28"/>
    </conflict>
    <conflict begin="613.40" end="627.80" ego="av401" foe="sumo397">
        <minTTC time="618.90" position="-5.25,-4.35" type="11" value="2.48" speed="7.86"/>
        <maxDRAC time="619.00" position="-5.25,-4.35" type="11" value="1.43" speed="7.49"/>
        <PET time="621.73" position="-5.25,-4.35" type="17" value="0.25" speed="8.30"/>
    </conflict>
    <conflict begin="605.90" end="616.20" ego="sumo397" foe="av390">
        <minTTC time="606.40" position="-6.17,-5.25" type="11" value="3.10" speed="14.93"/>
        <maxDRAC time="607.70" position="-6.18,-5.25" type="11" value="3.65" speed="14.18"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="609.40" end="627.80" ego="sumo397" foe="av395">
        <minTTC time="620.00" position="1.11,-6.24" type="10" value="3.76" speed="3.67"/>
        <maxDRAC time="609.40" position="-0.21,-5.25" type="11" value="1.23" speed="6.63"/>
        <PET time="622.52" position="1.11,-6.24" type="17" value="0.27" speed="11.14"/>
    </conflict>
    <conflict begin="613.40" end="627.60" ego="sumo397" foe="av401">
        <minTTC time="618.90" position="-5.25,-4.35" type="10" value="2.48" speed="1.49"/>
        <maxDRAC time="619.00" position="-5.25,-4.35" type="10" value="1.43" speed="1.71"/>
        <PET time="621.73" position="-5.25,-4.35" type="17" value="0.25" speed="8.93"/>
    </conflict>
    <conflict begin="613.80" end="632.60" ego="av401" foe="sumo407">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="615.40" position="-6.18,-1.75" type="10" value="3.35" speed="8.30"/>
        <PET time="625.12" position="-6.17,-1.75" type="17" value="3.04" speed="8.30"/>
    </conflict>
    <conflict begin="609.40" end="627.80" ego="av395" foe="sumo397">
        <minTTC time="620.00" position="1.11,-6.24" type="11" value="3.76" speed="2.87"/>
        <maxDRAC time="609.40" position="-0.21,-5.25" type="10" value="1.23" speed="8.30"/>
        <PET time="622.52" position="1.11,-6.24" type="17" value="0.27" speed="7.31"/>
    </conflict>
    <conflict begin="613.80" end="627.60" ego="sumo407" foe="av401">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="615.40" position="-6.18,-1.75" type="11" value="3.35" speed="15.19"/>
        <PET time="625.12" position="-6.17,-1.75" type="17" value="3.04" speed="7.10"/>
    </conflict>
    <conflict begin="613.40" end="627.60" ego="av385" foe="av401">
        <minTTC time="616.90" position="-5.25,6.18" type="10" value="3.07" speed="4.60"/>
        <maxDRAC time="616.60" position="-5.25,6.18" type="10" value="0.71" speed="3.90"/>
        <PET time="620.41" position="-5.25,6.18" type="17" value="1.38" speed="8.30"/>
    </conflict>
    <conflict begin="611.40" end="648.60" ego="sumo400" foe="av398">
        <minTTC time="642.80" position="5.25,-1.90" type="13" value="4.65" speed="1.65"/>
        <maxDRAC time="611.40" position="5.25,-1.90" type="11" value="1.38" speed="10.24"/>
        <PET time="644.81" position="5.25,-1.90" type="17" value="1.35" speed="7.54"/>
    </conflict>
    <conflict begin="636.40" end="648.60" ego="sumo425" foe="av398">
        <minTTC time="638.50" position="3.62,1.75" type="11" value="2.41" speed="12.55"/>
        <maxDRAC time="639.00" position="3.62,1.75" type="11" value="3.16" speed="12.33"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="618.10" end="651.30" ego="sumo410" foe="sumo406">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="619.60" position="0.85,-1.75" type="11" value="1.17" speed="11.29"/>
        <PET time="646.88" position="0.85,-1.75" type="17" value="1.49" speed="8.71"/>
    </conflict>
    <conflict begin="611.40" end="651.70" ego="av398" foe="sumo400">
        <minTTC time="642.80" position="5.25,-1.90" type="12" value="4.65" speed="6.19"/>
        <maxDRAC time="611.40" position="5.25,-1.90" type="10" value="1.38" speed="8.30"/>
        <PET time="644.81" position="5.25,-1.90" type="17" value="1.35" speed="8.30"/>
    </conflict>
    <conflict begin="618.10" end="651.30" ego="sumo406" foe="sumo410">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="619.60" position="0.85,-1.75" type="10" value="1.17" speed="2.30"/>
        <PET time="646.88" position="0.85,-1.75" type="17" value="1.49" speed="12.05"/>
    </conflict>
    <conflict begin="623.80" end="657.80" ego="av412" foe="sumo403">
        <minTTC time="650.30" position="5.25,-1.87" type="11" value="4.13" speed="2.05"/>
        <maxDRAC time="648.60" position="5.25,-1.87" type="11" value="0.25" speed="3.84"/>
        <PET time="652.89" position="5.25,-1.87" type="17" value="0.13" speed="7.43"/>
    </conflict>
    <conflict begin="636.00" end="655.10" ego="av398" foe="sumo425">
        <minTTC time="638.50" position="3.62,1.75" type="10" value="2.41" speed="1.72"/>
        <maxDRAC time="639.00" position="3.62,1.75" type="10" value="3.16" speed="1.65"/>
        <PET time="648.27" position="3.62,1.75" type="17" value="5.61" speed="8.30"/>
    </conflict>
    <conflict begin="638.60" end="661.30" ego="sumo427" foe="av421">
        <minTTC time="647.40" position="-6.24,-1.11" type="10" value="2.97" speed="4.72"/>
        <maxDRAC time="639.00" position="-5.25,0.21" type="11" value="1.33" speed="12.46"/>
        <PET time="653.67" position="-6.24,-1.11" type="17" value="0.26" speed="11.44"/>
    </conflict>
    <conflict begin="653.10" end="661.30" ego="sumo437" foe="av421">
        <minTTC time="655.10" position="1.90,5.25" type="11" value="2.31" speed="13.48"/>
        <maxDRAC time="655.50" position="1.90,5.25" type="13" value="3.01" speed="12.51"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="623.80" end="659.70" ego="sumo403" foe="av412">
        <minTTC time="650.30" position="5.25,-1.87" type="10" value="4.13" speed="3.95"/>
        <maxDRAC time="648.60" position="5.25,-1.87" type="10" value="0.25" speed="0.73"/>
        <PET time="652.89" position="5.25,-1.87" type="17" value="0.13" speed="11.44"/>
    </conflict>
    <conflict begin="651.40" end="671.10" ego="av430" foe="sumo419">
        <minTTC time="659.00" position="0.73,-4.85" type="10" value="0.90" speed="3.25"/>
        <maxDRAC time="658.60" position="0.81,-2.19" type="11" value="2.07" speed="5.04"/>
        <PET time="663.53" position="0.73,-4.85" type="17" value="1.84" speed="8.28"/>
    </conflict>
    <conflict begin="638.60" end="658.90" ego="av421" foe="sumo427">
        <minTTC time="647.40" position="-6.24,-1.11" type="11" value="2.97" speed="4.08"/>
        <maxDRAC time="639.00" position="-5.25,0.21" type="10" value="1.33" speed="3.99"/>
        <PET time="653.67" position="-6.24,-1.11" type="17" value="0.26" speed="6.29"/>
    </conflict>
    <conflict begin="652.70" end="668.60" ego="av421" foe="sumo437">
        <minTTC time="655.10" position="1.90,5.25" type="10" value="2.31" speed="6.29"/>
        <maxDRAC time="655.50" position="1.90,5.25" type="12" value="3.01" speed="6.70"/>
        <PET time="665.53" position="1.90,5.25" type="17" value="9.36" speed="8.30"/>
    </conflict>
    <conflict begin="653.10" end="675.00" ego="sumo437" foe="av424">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="655.40" position="6.18,5.25" type="11" value="3.66" speed="12.96"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="651.40" end="667.20" ego="sumo419" foe="av430">
        <minTTC time="659.00" position="0.73,-4.85" type="11" value="0.90" speed="3.20"/>
        <maxDRAC time="658.60" position="0.81,-2.19" type="10" value="2.07" speed="2.49"/>
        <PET time="663.53" position="0.73,-4.85" type="17" value="1.84" speed="6.04"/>
    </conflict>
    <conflict begin="656.50" end="671.60" ego="sumo419" foe="av435">
        <minTTC time="663.70" position="-0.18,-5.25" type="12" value="1.34" speed="3.51"/>
        <maxDRAC time="663.10" position="-0.18,-5.25" type="12" value="1.86" speed="2.22"/>
        <PET time="665.09" position="-0.18,-5.25" type="17" value="0.35" speed="8.06"/>
    </conflict>
    <conflict begin="653.70" end="679.10" ego="sumo439" foe="av422">
        <minTTC time="668.30" position="-0.25,-3.03" type="10" value="3.38" speed="3.64"/>
        <maxDRAC time="654.10" position="-1.75,1.12" type="11" value="0.82" speed="9.59"/>
        <PET time="671.85" position="-0.25,-3.03" type="17" value="1.39" speed="13.53"/>
    </conflict>
    <conflict begin="661.80" end="681.00" ego="sumo443" foe="av424">
        <minTTC time="672.20" position="5.25,4.35" type="10" value="151.77" speed="0.07"/>
        <maxDRAC time="665.50" position="6.18,1.75" type="11" value="1.96" speed="7.38"/>
        <PET time="677.32" position="6.18,5.25" type="17" value="1.44" speed="6.53"/>
    </conflict>
    <conflict begin="653.70" end="676.10" ego="av422" foe="sumo439">
        <minTTC time="668.30" position="-0.25,-3.03" type="11" value="3.38" speed="2.85"/>
        <maxDRAC time="654.10" position="-1.75,1.12" type="10" value="0.82" speed="2.25"/>
        <PET time="671.85" position="-0.25,-3.03" type="17" value="1.39" speed="5.35"/>
    </conflict>
    <conflict begin="657.00" end="671.10" ego="av435" foe="sumo419">
        <minTTC time="663.70" position="-0.18,-5.25" type="13" value="1.34" speed="7.42"/>
        <maxDRAC time="663.10" position="-0.18,-5.25" type="13" value="1.86" speed="7.63"/>
        <PET time="665.09" position="-0.18,-5.25" type="17" value="0.35" speed="8.25"/>
    </conflict>
    <conflict begin="661.80" end="685.00" ego="sumo440" foe="sumo443">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="670.70" position="-5.25,6.15" type="11" value="0.00" speed="1.11"/>
        <PET time="681.40" position="-5.25,6.15" type="17" value="1.44" speed="6.59"/>
    </conflict>
    <conflict begin="677.10" end="688.00" ego="sumo453" foe="av442">
        <minTTC time="685.60" position="5.25,0.85" type="10" value="1.78" speed="3.96"/>
        <maxDRAC time="680.50" position="6.18,1.75" type="11" value="1.69" speed="9.17"/>
        <PET time="687.11" position="5.25,0.85" type="17" value="0.07" speed="6.93"/>
    </conflict>
    <conflict begin="677.10" end="688.10" ego="sumo453" foe="av433">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="679.90" position="6.18,1.75" type="11" value="3.50" speed="11.83"/>
        <PET time="685.80" position="6.17,1.75" type="17" value="3.18" speed="6.57"/>
    </conflict>
    <conflict begin="667.70" end="685.00" ego="sumo449" foe="sumo443">
        <minTTC time="671.10" position="-0.85,5.25" type="10" value="179.33" speed="7.18"/>
        <maxDRAC time="676.10" position="-1.75,6.15" type="11" value="0.51" speed="3.44"/>
        <PET time="681.01" position="-1.75,6.15" type="17" value="1.46" speed="6.42"/>
    </conflict>
    <conflict begin="661.80" end="689.00" ego="sumo443" foe="sumo440">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="670.70" position="-5.25,6.15" type="10" value="0.00" speed="0.04"/>
        <PET time="681.40" position="-5.25,6.15" type="17" value="1.44" speed="12.65"/>
    </conflict>
    <conflict begin="653.10" end="672.30" ego="av424" foe="sumo437">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="655.40" position="6.18,5.25" type="10" value="3.66" speed="1.73"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="661.80" end="685.00" ego="av424" foe="sumo443">
        <minTTC time="672.20" position="5.25,4.35" type="11" value="151.77" speed="0.08"/>
        <maxDRAC time="665.50" position="6.18,1.75" type="10" value="1.96" speed="4.65"/>
        <PET time="677.32" position="6.18,5.25" type="17" value="1.44" speed="8.30"/>
    </conflict>
    <conflict begin="667.70" end="688.70" ego="sumo443" foe="sumo449">
        <minTTC time="671.10" position="-0.85,5.25" type="11" value="179.33" speed="0.07"/>
        <maxDRAC time="676.10" position="-1.75,6.15" type="10" value="0.51" speed="1.54"/>
        <PET time="681.01" position="-1.75,6.15" type="17" value="1.46" speed="12.62"/>
    </conflict>
    <conflict begin="667.80" end="691.40" ego="sumo449" foe="av447">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="668.00" position="-1.75,1.12" type="11" value="1.37" speed="12.56"/>
        <PET time="684.03" position="-0.25,-3.03" type="17" value="1.04" speed="11.85"/>
    </conflict>
    <conflict begin="677.10" end="695.60" ego="sumo453" foe="av444">
        <minTTC time="684.20" position="-4.32,1.75" type="11" value="15.39" speed="0.98"/>
        <maxDRAC time="680.30" position="-4.32,1.75" type="11" value="0.63" speed="10.07"/>
        <PET time="688.57" position="-5.25,2.65" type="17" value="0.02" speed="7.64"/>
    </conflict>
    <conflict begin="677.10" end="696.30" ego="sumo453" foe="sumo452">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="680.50" position="-0.85,1.75" type="11" value="1.38" speed="9.17"/>
        <PET time="689.36" position="-1.75,2.65" type="17" value="1.29" speed="7.87"/>
    </conflict>
    <conflict begin="667.80" end="688.70" ego="av447" foe="sumo449">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="668.00" position="-1.75,1.12" type="10" value="1.37" speed="8.30"/>
        <PET time="684.03" position="-0.25,-3.03" type="17" value="1.04" speed="3.73"/>
    </conflict>
    <conflict begin="676.80" end="693.60" ego="av433" foe="sumo453">
        <minTTC time="676.80" position="5.25,0.85" type="11" value="5.83" speed="1.80"/>
        <maxDRAC time="679.90" position="6.18,1.75" type="10" value="3.50" speed="1.91"/>
        <PET time="685.80" position="6.17,1.75" type="17" value="3.18" speed="8.30"/>
    </conflict>
    <conflict begin="677.10" end="693.60" ego="sumo452" foe="sumo453">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="680.50" position="-0.85,1.75" type="10" value="1.38" speed="2.06"/>
        <PET time="689.36" position="-1.75,2.65" type="17" value="1.29" speed="7.58"/>
    </conflict>
    <conflict begin="677.10" end="688.00" ego="av442" foe="sumo453">
        <minTTC time="685.60" position="5.25,0.85" type="11" value="1.78" speed="4.17"/>
        <maxDRAC time="680.50" position="6.18,1.75" type="10" value="1.69" speed="2.84"/>
        <PET time="687.11" position="5.25,0.85" type="17" value="0.07" speed="8.27"/>
    </conflict>
    <conflict begin="677.10" end="693.60" ego="av444" foe="sumo453">
        <minTTC time="684.20" position="-4.32,1.75" type="10" value="15.39" speed="3.91"/>
        <maxDRAC time="680.30" position="-4.32,1.75" type="10" value="0.63" speed="0.86"/>
        <PET time="688.57" position="-5.25,2.65" type="17" value="0.02" speed="7.35"/>
    </conflict>
    <conflict begin="693.00" end="708.80" ego="av464" foe="sumo454">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="700.20" position="-2.65,-5.25" type="11" value="0.38" speed="3.54"/>
        <PET time="704.06" position="-1.75,-4.33" type="17" value="1.21" speed="8.30"/>
    </conflict>
    <conflict begin="693.00" end="708.80" ego="av464" foe="sumo458">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="698.40" position="5.25,-6.17" type="10" value="1.03" speed="6.05"/>
        <PET time="702.94" position="4.35,-5.25" type="17" value="0.41" speed="8.30"/>
    </conflict>
    <conflict begin="689.00" end="699.10" ego="sumo459" foe="av461">
        <minTTC time="695.70" position="5.25,-0.18" type="12" value="2.31" speed="0.92"/>
        <maxDRAC time="695.30" position="5.25,-0.18" type="12" value="1.33" speed="0.89"/>
        <PET time="698.26" position="5.25,-0.18" type="17" value="0.47" speed="7.52"/>
    </conflict>
    <conflict begin="693.00" end="712.40" ego="av464" foe="sumo462">
        <minTTC time="697.80" position="0.85,-5.25" type="11" value="6.17" speed="4.44"/>
        <maxDRAC time="699.40" position="0.85,-5.25" type="11" value="1.71" speed="7.76"/>
        <PET time="704.76" position="1.75,-6.17" type="17" value="1.48" speed="8.30"/>
    </conflict>
    <conflict begin="700.00" end="712.30" ego="sumo472" foe="av465">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="702.90" position="6.18,5.25" type="11" value="2.52" speed="9.71"/>
        <PET time="708.67" position="6.17,5.25" type="17" value="1.44" speed="6.52"/>
    </conflict>
    <conflict begin="693.40" end="712.30" ego="av464" foe="av465">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="697.00" position="5.25,-6.18" type="10" value="0.63" speed="3.64"/>
        <PET time="705.08" position="5.25,-6.18" type="17" value="1.38" speed="8.30"/>
    </conflict>
    <conflict begin="693.00" end="708.80" ego="sumo462" foe="av464">
        <minTTC time="697.80" position="0.85,-5.25" type="10" value="6.17" speed="3.62"/>
        <maxDRAC time="699.40" position="0.85,-5.25" type="10" value="1.71" speed="3.41"/>
        <PET time="704.76" position="1.75,-6.17" type="17" value="1.48" speed="6.83"/>
    </conflict>
    <conflict begin="693.00" end="708.80" ego="sumo454" foe="av464">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="700.20" position="-2.65,-5.25" type="10" value="0.38" speed="1.37"/>
        <PET time="704.06" position="-1.75,-4.33" type="17" value="1.21" speed="6.65"/>
    </conflict>
    <conflict begin="700.60" end="715.10" ego="sumo454" foe="sumo473">
        <minTTC time="700.80" position="-3.65,-0.10" type="10" value="3.77" speed="2.61"/>
        <maxDRAC time="702.60" position="-3.65,-0.10" type="12" value="3.46" speed="4.19"/>
        <PET time="711.94" position="-3.65,-0.10" type="17" value="8.13" speed="15.37"/>
    </conflict>
    <conflict begin="689.00" end="699.10" ego="av461" foe="sumo459">
        <minTTC time="695.70" position="5.25,-0.18" type="13" value="2.31" speed="5.78"/>
        <maxDRAC time="695.30" position="5.25,-0.18" type="13" value="1.33" speed="6.49"/>
        <PET time="698.26" position="5.25,-0.18" type="17" value="0.47" speed="8.28"/>
    </conflict>
    <conflict begin="700.90" end="717.80" ego="sumo468" foe="sumo473">
        <minTTC time="702.40" position="-3.65,-0.10" type="10" value="2.18" speed="4.65"/>
        <maxDRAC time="702.50" position="-3.65,-0.10" type="10" value="3.51" speed="4.55"/>
        <PET time="711.94" position="-3.65,-0.10" type="17" value="4.72" speed="12.60"/>
    </conflict>
    <conflict begin="693.00" end="708.80" ego="sumo458" foe="av464">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="698.40" position="5.25,-6.17" type="11" value="1.03" speed="4.05"/>
        <PET time="702.94" position="4.35,-5.25" type="17" value="0.41" speed="9.42"/>
    </conflict>
    <conflict begin="698.60" end="714.00" ego="sumo458" foe="sumo470">
        <minTTC time="701.10" position="5.25,0.85" type="11" value="2.06" speed="3.88"/>
        <maxDRAC time="701.20" position="6.15,1.75" type="10" value="3.56" speed="4.05"/>
        <PET time="708.32" position="6.15,1.75" type="17" value="4.92" speed="9.08"/>
    </conflict>
    <conflict begin="698.60" end="716.10" ego="sumo470" foe="av466">
        <minTTC time="708.50" position="5.25,0.85" type="12" value="1.27" speed="4.11"/>
        <maxDRAC time="701.70" position="6.18,1.75" type="11" value="1.72" speed="9.99"/>
        <PET time="710.93" position="5.25,0.85" type="17" value="1.26" speed="10.25"/>
    </conflict>
    <conflict begin="698.60" end="708.80" ego="sumo470" foe="sumo458">
        <minTTC time="701.10" position="5.25,0.85" type="10" value="2.06" speed="12.69"/>
        <maxDRAC time="701.20" position="6.15,1.75" type="11" value="3.56" speed="12.24"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="700.90" end="710.30" ego="sumo473" foe="sumo454">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="702.60" position="-3.65,-0.10" type="13" value="3.46" speed="14.65"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="700.90" end="713.20" ego="sumo473" foe="sumo468">
        <minTTC time="702.40" position="-3.65,-0.10" type="11" value="2.18" speed="15.55"/>
        <maxDRAC time="702.50" position="-3.65,-0.10" type="11" value="3.51" speed="15.10"/>
        <PET time="711.94" position="-3.65,-0.10" type="17" value="4.72" speed="7.45"/>
    </conflict>
    <conflict begin="693.40" end="708.80" ego="av465" foe="av464">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="697.00" position="5.25,-6.18" type="11" value="0.63" speed="5.78"/>
        <PET time="705.08" position="5.25,-6.18" type="17" value="1.38" speed="8.27"/>
    </conflict>
    <conflict begin="700.00" end="716.30" ego="av465" foe="sumo472">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="702.90" position="6.18,5.25" type="10" value="2.52" speed="4.92"/>
        <PET time="708.67" position="6.17,5.25" type="17" value="1.44" speed="8.30"/>
    </conflict>
    <conflict begin="701.90" end="723.90" ego="sumo474" foe="sumo463">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="704.30" position="2.65,1.75" type="11" value="0.94" speed="8.09"/>
        <PET time="719.76" position="2.65,1.75" type="17" value="1.27" speed="7.59"/>
    </conflict>
    <conflict begin="704.10" end="725.90" ego="sumo469" foe="sumo475">
        <minTTC time="712.20" position="4.35,-1.75" type="10" value="4.03" speed="5.45"/>
        <maxDRAC time="705.60" position="0.85,-1.75" type="10" value="1.19" speed="2.68"/>
        <PET time="722.34" position="5.25,-2.65" type="17" value="1.49" speed="4.70"/>
    </conflict>
    <conflict begin="701.90" end="726.60" ego="sumo463" foe="sumo474">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="704.30" position="2.65,1.75" type="10" value="0.94" speed="2.12"/>
        <PET time="719.76" position="2.65,1.75" type="17" value="1.27" speed="12.63"/>
    </conflict>
    <conflict begin="698.60" end="716.10" ego="av466" foe="sumo470">
        <minTTC time="708.50" position="5.25,0.85" type="13" value="1.27" speed="5.43"/>
        <maxDRAC time="701.70" position="6.18,1.75" type="10" value="1.72" speed="4.36"/>
        <PET time="710.93" position="5.25,0.85" type="17" value="1.26" speed="7.54"/>
    </conflict>
    <conflict begin="704.10" end="730.60" ego="sumo475" foe="sumo469">
        <minTTC time="712.20" position="4.35,-1.75" type="11" value="4.03" speed="4.32"/>
        <maxDRAC time="705.60" position="0.85,-1.75" type="11" value="1.19" speed="11.41"/>
        <PET time="722.34" position="5.25,-2.65" type="17" value="1.49" speed="12.13"/>
    </conflict>
    <conflict begin="711.80" end="730.80" ego="av477" foe="sumo469">
        <minTTC time="721.20" position="4.31,-0.46" type="11" value="2.60" speed="2.64"/>
        <maxDRAC time="712.80" position="5.25,-1.90" type="10" value="1.13" speed="8.30"/>
        <PET time="725.18" position="4.31,-0.46" type="17" value="0.51" speed="8.09"/>
    </conflict>
    <conflict begin="711.80" end="731.20" ego="sumo469" foe="av477">
        <minTTC time="721.20" position="4.31,-0.46" type="10" value="2.60" speed="3.75"/>
        <maxDRAC time="712.80" position="5.25,-1.90" type="11" value="1.13" speed="5.93"/>
        <PET time="725.18" position="4.31,-0.46" type="17" value="0.51" speed="6.80"/>
    </conflict>
    <conflict begin="719.00" end="734.80" ego="av481" foe="sumo467">
        <minTTC time="721.40" position="2.65,5.25" type="11" value="6.13" speed="6.53"/>
        <maxDRAC time="721.50" position="2.65,5.25" type="11" value="0.52" speed="6.42"/>
        <PET time="731.05" position="2.65,5.25" type="17" value="1.30" speed="8.30"/>
    </conflict>
    <conflict begin="719.70" end="737.40" ego="sumo484" foe="sumo483">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="719.90" position="3.03,-0.25" type="10" value="2.69" speed="14.25"/>
        <PET time="733.60" position="-1.87,-5.25" type="17" value="1.28" speed="7.85"/>
    </conflict>
    <conflict begin="719.70" end="740.40" ego="sumo483" foe="sumo484">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="719.90" position="3.03,-0.25" type="11" value="2.69" speed="10.58"/>
        <PET time="733.60" position="-1.87,-5.25" type="17" value="1.28" speed="13.19"/>
    </conflict>
    <conflict begin="718.80" end="737.70" ego="sumo467" foe="av481">
        <minTTC time="721.40" position="2.65,5.25" type="10" value="6.13" speed="1.50"/>
        <maxDRAC time="721.50" position="2.65,5.25" type="10" value="0.52" speed="1.73"/>
        <PET time="731.05" position="2.65,5.25" type="17" value="1.30" speed="11.82"/>
    </conflict>
    <conflict begin="730.60" end="745.10" ego="av485" foe="sumo486">
        <minTTC time="736.10" position="-5.25,1.90" type="10" value="4.91" speed="7.67"/>
        <maxDRAC time="732.50" position="-5.25,1.90" type="10" value="2.65" speed="8.30"/>
        <PET time="739.47" position="-4.31,0.46" type="17" value="0.16" speed="8.04"/>
    </conflict>
    <conflict begin="730.60" end="745.40" ego="sumo486" foe="av485">
        <minTTC time="736.10" position="-5.25,1.90" type="11" value="4.91" speed="1.73"/>
        <maxDRAC time="732.50" position="-5.25,1.90" type="11" value="2.65" speed="12.71"/>
        <PET time="739.47" position="-4.31,0.46" type="17" value="0.16" speed="9.65"/>
    </conflict>
    <conflict begin="732.60" end="745.40" ego="sumo488" foe="av485">
        <minTTC time="732.60" position="-0.25,-3.03" type="10" value="5.00" speed="14.93"/>
        <maxDRAC time="734.40" position="-1.75,1.12" type="11" value="3.16" speed="14.55"/>
        <PET time="741.33" position="-1.75,1.12" type="17" value="1.75" speed="8.08"/>
    </conflict>
    <conflict begin="732.60" end="747.90" ego="av485" foe="sumo488">
        <minTTC time="732.60" position="-0.25,-3.03" type="11" value="5.00" speed="8.30"/>
        <maxDRAC time="734.40" position="-1.75,1.12" type="10" value="3.16" speed="8.30"/>
        <PET time="741.33" position="-1.75,1.12" type="17" value="1.75" speed="8.30"/>
    </conflict>
    <conflict begin="737.40" end="747.90" ego="av489" foe="sumo488">
        <minTTC time="740.40" position="-2.65,-5.25" type="11" value="4.00" speed="8.30"/>
        <maxDRAC time="740.00" position="-2.65,-5.25" type="11" value="0.47" speed="8.30"/>
        <PET time="744.40" position="-2.65,-5.25" type="17" value="1.49" speed="8.30"/>
    </conflict>
    <conflict begin="737.40" end="751.10" ego="sumo488" foe="av489">
        <minTTC time="740.40" position="-2.65,-5.25" type="10" value="4.00" speed="4.26"/>
        <maxDRAC time="740.00" position="-2.65,-5.25" type="10" value="0.47" speed="3.52"/>
        <PET time="744.40" position="-2.65,-5.25" type="17" value="1.49" speed="14.05"/>
    </conflict>
    <conflict begin="737.40" end="751.10" ego="sumo491" foe="av489">
        <minTTC time="738.40" position="-6.15,-5.25" type="10" value="5.58" speed="11.61"/>
        <maxDRAC time="739.10" position="-5.25,-4.32" type="11" value="2.05" speed="10.70"/>
        <PET time="745.91" position="-5.25,-4.33" type="17" value="1.17" speed="7.53"/>
    </conflict>
    <conflict begin="737.40" end="751.10" ego="av489" foe="sumo491">
        <minTTC time="738.40" position="-6.15,-5.25" type="11" value="5.58" speed="8.30"/>
        <maxDRAC time="739.10" position="-5.25,-4.32" type="10" value="2.05" speed="8.30"/>
        <PET time="745.91" position="-5.25,-4.33" type="17" value="1.17" speed="8.30"/>
    </conflict>
    <conflict begin="739.20" end="753.90" ego="av489" foe="av490">
        <minTTC time="742.90" position="5.25,-6.18" type="10" value="2.84" speed="8.30"/>
        <maxDRAC time="742.90" position="5.25,-6.18" type="10" value="0.45" speed="8.30"/>
        <PET time="746.39" position="5.25,-6.17" type="17" value="0.39" speed="8.30"/>
    </conflict>
    <conflict begin="739.20" end="751.10" ego="av490" foe="av489">
        <minTTC time="742.90" position="5.25,-6.18" type="11" value="2.84" speed="8.28"/>
        <maxDRAC time="742.90" position="5.25,-6.18" type="11" value="0.45" speed="8.28"/>
        <PET time="746.39" position="5.25,-6.17" type="17" value="0.39" speed="6.83"/>
    </conflict>
    <conflict begin="749.00" end="762.70" ego="av495" foe="av497">
        <minTTC time="754.10" position="4.28,-0.45" type="11" value="2.68" speed="8.27"/>
        <maxDRAC time="751.30" position="4.28,-0.45" type="11" value="0.32" speed="8.28"/>
        <PET time="757.30" position="4.28,-0.45" type="17" value="0.45" speed="8.01"/>
    </conflict>
    <conflict begin="749.00" end="763.20" ego="av497" foe="av495">
        <minTTC time="754.10" position="4.28,-0.45" type="10" value="2.68" speed="8.30"/>
        <maxDRAC time="751.30" position="4.28,-0.45" type="10" value="0.32" speed="8.30"/>
        <PET time="757.30" position="4.28,-0.45" type="17" value="0.45" speed="8.30"/>
    </conflict>
    <conflict begin="750.20" end="769.00" ego="av494" foe="av499">
        <minTTC time="759.30" position="-5.25,1.90" type="11" value="2.51" speed="1.30"/>
        <maxDRAC time="755.00" position="-4.28,0.45" type="10" value="1.35" speed="4.34"/>
        <PET time="763.02" position="-4.28,0.45" type="17" value="1.34" speed="8.30"/>
    </conflict>
    <conflict begin="754.90" end="763.20" ego="sumo506" foe="av495">
        <minTTC time="756.00" position="5.25,-1.90" type="11" value="3.05" speed="13.97"/>
        <maxDRAC time="756.80" position="4.31,-0.46" type="10" value="3.26" speed="13.61"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="754.90" end="769.60" ego="av495" foe="sumo506">
        <minTTC time="756.00" position="5.25,-1.90" type="10" value="3.05" speed="6.79"/>
        <maxDRAC time="756.80" position="4.31,-0.46" type="11" value="3.26" speed="7.24"/>
        <PET time="762.88" position="5.25,-1.90" type="17" value="4.81" speed="8.30"/>
    </conflict>
    <conflict begin="764.30" end="775.10" ego="sumo514" foe="av507">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="766.90" position="6.18,1.75" type="11" value="3.34" speed="11.39"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="750.20" end="767.60" ego="av499" foe="av494">
        <minTTC time="759.30" position="-5.25,1.90" type="10" value="2.51" speed="4.17"/>
        <maxDRAC time="755.00" position="-4.28,0.45" type="11" value="1.35" speed="8.10"/>
        <PET time="763.02" position="-4.28,0.45" type="17" value="1.34" speed="8.30"/>
    </conflict>
    <conflict begin="762.20" end="779.60" ego="sumo500" foe="av508">
        <minTTC time="770.70" position="-5.25,1.87" type="10" value="3.11" speed="4.67"/>
        <maxDRAC time="769.90" position="-5.25,1.87" type="10" value="0.34" speed="2.97"/>
        <PET time="772.97" position="-5.25,1.87" type="17" value="0.12" speed="10.53"/>
    </conflict>
    <conflict begin="764.30" end="781.70" ego="av507" foe="sumo514">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="766.90" position="6.18,1.75" type="10" value="3.34" speed="3.73"/>
        <PET time="778.11" position="6.17,1.75" type="17" value="8.52" speed="8.30"/>
    </conflict>
    <conflict begin="763.40" end="779.30" ego="sumo500" foe="av510">
        <minTTC time="770.10" position="-0.18,-5.25" type="10" value="2.38" speed="3.38"/>
        <maxDRAC time="768.50" position="-0.18,-5.25" type="10" value="0.32" speed="0.62"/>
        <PET time="772.00" position="-0.18,-5.25" type="17" value="0.29" speed="10.03"/>
    </conflict>
    <conflict begin="763.40" end="779.30" ego="sumo498" foe="av510">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="767.80" position="-6.15,-5.25" type="10" value="1.49" speed="2.69"/>
        <PET time="771.23" position="-6.15,-5.25" type="17" value="0.08" speed="11.07"/>
    </conflict>
    <conflict begin="762.20" end="777.90" ego="av508" foe="sumo500">
        <minTTC time="770.70" position="-5.25,1.87" type="11" value="3.11" speed="3.78"/>
        <maxDRAC time="769.90" position="-5.25,1.87" type="11" value="0.34" speed="3.44"/>
        <PET time="772.97" position="-5.25,1.87" type="17" value="0.12" speed="8.29"/>
    </conflict>
    <conflict begin="764.30" end="783.10" ego="sumo514" foe="sumo511">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="766.40" position="1.10,1.75" type="11" value="3.08" speed="13.64"/>
        <PET time="779.09" position="1.10,1.75" type="17" value="1.72" speed="8.04"/>
    </conflict>
    <conflict begin="773.00" end="784.50" ego="av515" foe="av512">
        <minTTC time="778.20" position="5.25,-6.18" type="13" value="1.47" speed="7.91"/>
        <maxDRAC time="777.20" position="4.32,-5.25" type="10" value="2.40" speed="8.04"/>
        <PET time="781.77" position="5.25,-6.18" type="17" value="2.32" speed="7.69"/>
    </conflict>
    <conflict begin="767.00" end="784.50" ego="sumo509" foe="av512">
        <minTTC time="773.50" position="-2.65,-5.25" type="10" value="2.58" speed="5.04"/>
        <maxDRAC time="772.90" position="-2.65,-5.25" type="10" value="0.63" speed="3.97"/>
        <PET time="776.66" position="-2.65,-5.25" type="17" value="1.16" speed="13.71"/>
    </conflict>
    <conflict begin="764.30" end="785.70" ego="sumo511" foe="sumo514">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="766.40" position="1.10,1.75" type="10" value="3.08" speed="5.75"/>
        <PET time="779.09" position="1.10,1.75" type="17" value="1.72" speed="12.83"/>
    </conflict>
    <conflict begin="772.40" end="788.20" ego="sumo521" foe="sumo520">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="774.20" position="1.75,-6.15" type="11" value="3.76" speed="14.27"/>
        <PET time="783.41" position="0.85,-5.25" type="17" value="1.62" speed="11.07"/>
    </conflict>
    <conflict begin="773.00" end="789.10" ego="av515" foe="sumo520">
        <minTTC time="777.00" position="4.32,-5.25" type="10" value="3.21" speed="8.26"/>
        <maxDRAC time="773.00" position="4.33,-5.25" type="10" value="0.71" speed="8.30"/>
        <PET time="783.89" position="4.32,-5.25" type="17" value="1.20" speed="8.30"/>
    </conflict>
    <conflict begin="763.40" end="776.20" ego="av510" foe="sumo498">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="767.80" position="-6.15,-5.25" type="11" value="1.49" speed="7.98"/>
        <PET time="771.23" position="-6.15,-5.25" type="17" value="0.08" speed="5.82"/>
    </conflict>
    <conflict begin="763.40" end="777.90" ego="av510" foe="sumo500">
        <minTTC time="770.10" position="-0.18,-5.25" type="11" value="2.38" speed="5.73"/>
        <maxDRAC time="768.50" position="-0.18,-5.25" type="11" value="0.32" speed="4.07"/>
        <PET time="772.00" position="-0.18,-5.25" type="17" value="0.29" speed="5.06"/>
    </conflict>
    <conflict begin="779.40" end="790.90" ego="av522" foe="sumo518">
        <minTTC time="783.90" position="1.87,5.25" type="11" value="2.59" speed="8.30"/>
        <maxDRAC time="783.40" position="1.87,5.25" type="11" value="0.84" speed="8.30"/>
        <PET time="786.49" position="1.87,5.25" type="17" value="0.69" speed="8.30"/>
    </conflict>
    <conflict begin="780.40" end="793.10" ego="sumo524" foe="av522">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="783.50" position="-1.75,6.18" type="11" value="3.26" speed="11.10"/>
        <PET time="789.04" position="-1.75,6.17" type="17" value="1.46" speed="6.60"/>
    </conflict>
    <conflict begin="781.40" end="793.10" ego="av523" foe="av522">
        <minTTC time="785.30" position="-5.25,6.18" type="11" value="2.67" speed="8.30"/>
        <maxDRAC time="785.30" position="-5.25,6.18" type="11" value="0.07" speed="8.30"/>
        <PET time="788.10" position="-5.25,6.17" type="17" value="0.10" speed="6.43"/>
    </conflict>
    <conflict begin="779.40" end="793.10" ego="sumo518" foe="av522">
        <minTTC time="783.90" position="1.87,5.25" type="10" value="2.59" speed="5.19"/>
        <maxDRAC time="783.40" position="1.87,5.25" type="10" value="0.84" speed="4.19"/>
        <PET time="786.49" position="1.87,5.25" type="17" value="0.69" speed="11.79"/>
    </conflict>
    <conflict begin="767.00" end="780.50" ego="av512" foe="sumo509">
        <minTTC time="773.50" position="-2.65,-5.25" type="11" value="2.58" speed="4.80"/>
        <maxDRAC time="772.90" position="-2.65,-5.25" type="11" value="0.63" speed="4.88"/>
        <PET time="776.66" position="-2.65,-5.25" type="17" value="1.16" speed="3.22"/>
    </conflict>
    <conflict begin="773.00" end="789.10" ego="av512" foe="av515">
        <minTTC time="778.20" position="5.25,-6.18" type="12" value="1.47" speed="3.35"/>
        <maxDRAC time="777.20" position="4.32,-5.25" type="11" value="2.40" speed="5.60"/>
        <PET time="781.77" position="5.25,-6.18" type="17" value="2.32" speed="8.30"/>
    </conflict>
    <conflict begin="772.40" end="788.20" ego="sumo520" foe="sumo521">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="774.20" position="1.75,-6.15" type="10" value="3.76" speed="7.15"/>
        <PET time="783.41" position="0.85,-5.25" type="17" value="1.62" speed="8.47"/>
    </conflict>
    <conflict begin="773.00" end="789.10" ego="sumo520" foe="av515">
        <minTTC time="777.00" position="4.32,-5.25" type="11" value="3.21" speed="5.97"/>
        <maxDRAC time="773.00" position="4.33,-5.25" type="11" value="0.71" speed="8.58"/>
        <PET time="783.89" position="4.32,-5.25" type="17" value="1.20" speed="9.23"/>
    </conflict>
    <conflict begin="788.40" end="800.10" ego="sumo531" foe="av526">
        <minTTC time="790.00" position="0.10,-3.65" type="10" value="3.51" speed="15.04"/>
        <maxDRAC time="790.10" position="-3.62,-1.75" type="11" value="3.50" speed="14.65"/>
        <PET time="795.96" position="-3.62,-1.75" type="17" value="1.68" speed="7.76"/>
    </conflict>
    <conflict begin="780.40" end="796.60" ego="av522" foe="sumo524">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="783.50" position="-1.75,6.18" type="10" value="3.26" speed="8.30"/>
        <PET time="789.04" position="-1.75,6.17" type="17" value="1.46" speed="8.30"/>
    </conflict>
    <conflict begin="781.40" end="795.70" ego="av522" foe="av523">
        <minTTC time="785.30" position="-5.25,6.18" type="10" value="2.67" speed="8.30"/>
        <maxDRAC time="785.30" position="-5.25,6.18" type="10" value="0.07" speed="8.30"/>
        <PET time="788.10" position="-5.25,6.17" type="17" value="0.10" speed="8.30"/>
    </conflict>
    <conflict begin="789.40" end="803.00" ego="sumo531" foe="av529">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="790.10" position="-6.18,-1.75" type="11" value="2.91" speed="14.65"/>
        <PET time="797.78" position="-5.25,-0.85" type="17" value="1.13" speed="10.60"/>
    </conflict>
    <conflict begin="788.40" end="803.00" ego="av526" foe="sumo531">
        <minTTC time="790.00" position="0.10,-3.65" type="11" value="3.51" speed="8.30"/>
        <maxDRAC time="790.10" position="-3.62,-1.75" type="10" value="3.50" speed="8.30"/>
        <PET time="795.96" position="-3.62,-1.75" type="17" value="1.68" speed="8.30"/>
    </conflict>
    <conflict begin="795.60" end="807.50" ego="sumo537" foe="av533">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="797.40" position="-6.27,-1.12" type="11" value="3.73" speed="14.49"/>
        <PET time="803.32" position="-6.27,-1.12" type="17" value="1.47" speed="6.63"/>
    </conflict>
    <conflict begin="797.40" end="807.50" ego="sumo538" foe="av533">
        <minTTC time="799.10" position="-5.25,-4.35" type="10" value="2.54" speed="14.82"/>
        <maxDRAC time="799.20" position="-6.18,-5.25" type="11" value="3.62" speed="14.37"/>
        <PET time="804.57" position="-6.17,-5.25" type="17" value="2.16" speed="6.80"/>
    </conflict>
    <conflict begin="804.50" end="812.60" ego="sumo541" foe="av536">
        <minTTC time="805.50" position="4.85,0.73" type="11" value="2.46" speed="16.20"/>
        <maxDRAC time="806.20" position="4.85,0.73" type="11" value="3.61" speed="14.45"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="801.00" end="812.60" ego="sumo540" foe="av536">
        <minTTC time="801.50" position="0.25,3.03" type="10" value="4.50" speed="14.87"/>
        <maxDRAC time="802.70" position="1.75,-1.12" type="11" value="3.15" speed="14.60"/>
        <PET time="809.05" position="1.75,-1.12" type="17" value="2.21" speed="8.20"/>
    </conflict>
    <conflict begin="801.00" end="812.10" ego="sumo540" foe="sumo538">
        <minTTC time="802.80" position="0.85,-5.25" type="10" value="15.11" speed="14.24"/>
        <maxDRAC time="804.10" position="1.75,-6.15" type="11" value="2.51" speed="8.41"/>
        <PET time="808.11" position="1.75,-6.15" type="17" value="1.44" speed="6.92"/>
    </conflict>
    <conflict begin="789.40" end="803.00" ego="av529" foe="sumo531">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="790.10" position="-6.18,-1.75" type="10" value="2.91" speed="8.30"/>
        <PET time="797.78" position="-5.25,-0.85" type="17" value="1.13" speed="8.15"/>
    </conflict>
    <conflict begin="799.00" end="812.60" ego="sumo537" foe="av536">
        <minTTC time="803.90" position="-0.73,4.82" type="10" value="1.87" speed="5.29"/>
        <maxDRAC time="799.00" position="-0.83,2.17" type="11" value="1.34" speed="7.30"/>
        <PET time="805.82" position="-0.73,4.82" type="17" value="0.39" speed="10.26"/>
    </conflict>
    <conflict begin="795.60" end="810.80" ego="av533" foe="sumo537">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="797.40" position="-6.27,-1.12" type="10" value="3.73" speed="8.30"/>
        <PET time="803.32" position="-6.27,-1.12" type="17" value="1.47" speed="8.30"/>
    </conflict>
    <conflict begin="797.40" end="812.10" ego="av533" foe="sumo538">
        <minTTC time="799.10" position="-5.25,-4.35" type="11" value="2.54" speed="8.30"/>
        <maxDRAC time="799.20" position="-6.18,-5.25" type="10" value="3.62" speed="8.30"/>
        <PET time="804.57" position="-6.17,-5.25" type="17" value="2.16" speed="8.30"/>
    </conflict>
    <conflict begin="801.00" end="815.70" ego="sumo538" foe="sumo540">
        <minTTC time="802.80" position="0.85,-5.25" type="11" value="15.11" speed="0.78"/>
        <maxDRAC time="804.10" position="1.75,-6.15" type="10" value="2.51" speed="3.46"/>
        <PET time="808.11" position="1.75,-6.15" type="17" value="1.44" speed="13.98"/>
    </conflict>
    <conflict begin="799.00" end="810.80" ego="av536" foe="sumo537">
        <minTTC time="803.90" position="-0.73,4.82" type="11" value="1.87" speed="8.29"/>
        <maxDRAC time="799.00" position="-0.83,2.17" type="10" value="1.34" speed="8.30"/>
        <PET time="805.82" position="-0.73,4.82" type="17" value="0.39" speed="8.30"/>
    </conflict>
    <conflict begin="801.00" end="815.70" ego="av536" foe="sumo540">
        <minTTC time="801.50" position="0.25,3.03" type="11" value="4.50" speed="8.30"/>
        <maxDRAC time="802.70" position="1.75,-1.12" type="10" value="3.15" speed="8.30"/>
        <PET time="809.05" position="1.75,-1.12" type="17" value="2.21" speed="8.30"/>
    </conflict>
    <conflict begin="804.50" end="819.00" ego="sumo541" foe="av539">
        <minTTC time="811.70" position="5.25,-0.18" type="12" value="1.37" speed="4.56"/>
        <maxDRAC time="805.90" position="6.27,1.12" type="11" value="3.59" speed="15.73"/>
        <PET time="813.11" position="5.25,-0.18" type="17" value="0.31" speed="9.26"/>
    </conflict>
    <conflict begin="804.50" end="819.00" ego="av539" foe="sumo541">
        <minTTC time="811.70" position="5.25,-0.18" type="13" value="1.37" speed="7.29"/>
        <maxDRAC time="805.90" position="6.27,1.12" type="10" value="3.59" speed="8.30"/>
        <PET time="813.11" position="5.25,-0.18" type="17" value="0.31" speed="7.97"/>
    </conflict>
    <conflict begin="804.50" end="819.00" ego="av536" foe="sumo541">
        <minTTC time="805.50" position="4.85,0.73" type="10" value="2.46" speed="8.00"/>
        <maxDRAC time="806.20" position="4.85,0.73" type="10" value="3.61" speed="7.30"/>
        <PET time="811.89" position="4.85,0.73" type="17" value="4.68" speed="8.30"/>
    </conflict>
    <conflict begin="810.20" end="821.60" ego="av542" foe="sumo543">
        <minTTC time="815.30" position="-6.15,-5.25" type="11" value="1.48" speed="8.30"/>
        <maxDRAC time="810.20" position="-5.25,-4.32" type="10" value="1.36" speed="8.30"/>
        <PET time="816.78" position="-6.15,-5.25" type="17" value="0.21" speed="8.30"/>
    </conflict>
    <conflict begin="810.20" end="823.90" ego="sumo543" foe="av542">
        <minTTC time="815.30" position="-6.15,-5.25" type="10" value="1.48" speed="6.78"/>
        <maxDRAC time="810.20" position="-5.25,-4.32" type="11" value="1.36" speed="7.99"/>
        <PET time="816.78" position="-6.15,-5.25" type="17" value="0.21" speed="11.18"/>
    </conflict>
    <conflict begin="832.00" end="846.40" ego="sumo558" foe="av555">
        <minTTC time="838.70" position="5.25,4.35" type="10" value="1.80" speed="3.56"/>
        <maxDRAC time="833.70" position="6.18,5.25" type="11" value="3.13" speed="14.67"/>
        <PET time="840.46" position="5.25,4.35" type="17" value="0.17" speed="8.42"/>
    </conflict>
    <conflict begin="832.00" end="848.50" ego="sumo558" foe="av553">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="833.70" position="1.90,5.25" type="11" value="3.29" speed="14.67"/>
        <PET time="842.58" position="0.46,4.31" type="17" value="1.69" speed="12.54"/>
    </conflict>
    <conflict begin="837.10" end="850.30" ego="sumo558" foe="sumo561">
        <minTTC time="838.50" position="-0.85,5.25" type="11" value="2.92" speed="3.16"/>
        <maxDRAC time="838.70" position="-1.75,6.15" type="10" value="3.75" speed="3.56"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="837.10" end="846.60" ego="sumo561" foe="sumo558">
        <minTTC time="838.50" position="-0.85,5.25" type="10" value="2.92" speed="15.52"/>
        <maxDRAC time="838.70" position="-1.75,6.15" type="11" value="3.75" speed="14.62"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="837.10" end="857.10" ego="sumo560" foe="sumo561">
        <minTTC time="838.40" position="-2.65,-5.25" type="11" value="3.09" speed="12.97"/>
        <maxDRAC time="838.50" position="-1.75,-4.35" type="10" value="2.26" speed="12.95"/>
        <PET time="853.34" position="-2.65,-5.25" type="17" value="1.24" speed="7.68"/>
    </conflict>
    <conflict begin="832.00" end="846.60" ego="av555" foe="sumo558">
        <minTTC time="838.70" position="5.25,4.35" type="11" value="1.80" speed="5.45"/>
        <maxDRAC time="833.70" position="6.18,5.25" type="10" value="3.13" speed="8.30"/>
        <PET time="840.46" position="5.25,4.35" type="17" value="0.17" speed="8.30"/>
    </conflict>
    <conflict begin="832.00" end="846.60" ego="av553" foe="sumo558">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="833.70" position="1.90,5.25" type="10" value="3.29" speed="8.30"/>
        <PET time="842.58" position="0.46,4.31" type="17" value="1.69" speed="7.64"/>
    </conflict>
    <conflict begin="838.20" end="859.80" ego="sumo560" foe="av559">
        <minTTC time="853.20" position="-5.25,-4.35" type="12" value="0.79" speed="5.11"/>
        <maxDRAC time="839.60" position="-6.18,-5.25" type="11" value="2.57" speed="12.21"/>
        <PET time="853.95" position="-5.25,-4.35" type="17" value="0.06" speed="8.44"/>
    </conflict>
    <conflict begin="837.10" end="860.20" ego="sumo561" foe="sumo560">
        <minTTC time="838.40" position="-2.65,-5.25" type="10" value="3.09" speed="15.82"/>
        <maxDRAC time="838.50" position="-1.75,-4.35" type="11" value="2.26" speed="15.52"/>
        <PET time="853.34" position="-2.65,-5.25" type="17" value="1.24" speed="8.48"/>
    </conflict>
    <conflict begin="838.20" end="860.20" ego="av559" foe="sumo560">
        <minTTC time="853.20" position="-5.25,-4.35" type="13" value="0.79" speed="7.52"/>
        <maxDRAC time="839.60" position="-6.18,-5.25" type="10" value="2.57" speed="8.30"/>
        <PET time="853.95" position="-5.25,-4.35" type="17" value="0.06" speed="8.30"/>
    </conflict>
    <conflict begin="845.40" end="862.80" ego="sumo560" foe="av565">
        <minTTC time="851.10" position="4.32,-5.25" type="11" value="12.24" speed="1.18"/>
        <maxDRAC time="852.20" position="5.25,-6.15" type="10" value="0.97" speed="3.20"/>
        <PET time="855.28" position="5.25,-6.15" type="17" value="0.08" speed="11.76"/>
    </conflict>
    <conflict begin="845.40" end="862.80" ego="sumo566" foe="av565">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="850.20" position="5.25,-1.87" type="10" value="1.61" speed="4.06"/>
        <PET time="856.10" position="5.25,-1.87" type="17" value="0.22" speed="10.95"/>
    </conflict>
    <conflict begin="848.90" end="862.80" ego="sumo570" foe="av565">
        <minTTC time="849.90" position="6.17,5.25" type="11" value="2.83" speed="14.00"/>
        <maxDRAC time="851.40" position="6.18,5.25" type="11" value="3.46" speed="11.49"/>
        <PET time="859.17" position="6.17,5.25" type="17" value="1.46" speed="6.48"/>
    </conflict>
    <conflict begin="848.90" end="866.80" ego="sumo570" foe="av568">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="851.00" position="6.18,5.25" type="11" value="3.01" speed="13.29"/>
        <PET time="863.64" position="5.25,4.35" type="17" value="3.17" speed="14.49"/>
    </conflict>
    <conflict begin="845.40" end="860.20" ego="av565" foe="sumo560">
        <minTTC time="851.10" position="4.32,-5.25" type="10" value="12.24" speed="3.98"/>
        <maxDRAC time="852.20" position="5.25,-6.15" type="11" value="0.97" speed="3.86"/>
        <PET time="855.28" position="5.25,-6.15" type="17" value="0.08" speed="7.00"/>
    </conflict>
    <conflict begin="845.40" end="860.90" ego="av565" foe="sumo566">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="850.20" position="5.25,-1.87" type="11" value="1.61" speed="7.98"/>
        <PET time="856.10" position="5.25,-1.87" type="17" value="0.22" speed="8.12"/>
    </conflict>
    <conflict begin="848.90" end="866.80" ego="av565" foe="sumo570">
        <minTTC time="849.90" position="6.17,5.25" type="10" value="2.83" speed="8.30"/>
        <maxDRAC time="851.40" position="6.18,5.25" type="10" value="3.46" speed="3.74"/>
        <PET time="859.17" position="6.17,5.25" type="17" value="1.46" speed="8.30"/>
    </conflict>
    <conflict begin="848.90" end="866.80" ego="av568" foe="sumo570">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="851.00" position="6.18,5.25" type="10" value="3.01" speed="7.87"/>
        <PET time="863.64" position="5.25,4.35" type="17" value="3.17" speed="8.30"/>
    </conflict>
    <conflict begin="850.20" end="869.50" ego="sumo572" foe="av568">
        <minTTC time="851.70" position="6.17,1.75" type="11" value="3.66" speed="10.36"/>
        <maxDRAC time="850.70" position="6.17,1.75" type="11" value="1.25" speed="11.05"/>
        <PET time="865.43" position="6.17,1.75" type="17" value="1.45" speed="6.55"/>
    </conflict>
    <conflict begin="848.90" end="870.50" ego="sumo570" foe="sumo569">
        <minTTC time="849.90" position="-0.85,5.25" type="11" value="3.33" speed="14.00"/>
        <maxDRAC time="852.20" position="-0.85,5.25" type="11" value="1.37" speed="7.91"/>
        <PET time="862.87" position="-1.75,6.15" type="17" value="1.46" speed="13.88"/>
    </conflict>
    <conflict begin="850.20" end="873.10" ego="av568" foe="sumo572">
        <minTTC time="851.70" position="6.17,1.75" type="10" value="3.66" speed="8.24"/>
        <maxDRAC time="850.70" position="6.17,1.75" type="10" value="1.25" speed="8.17"/>
        <PET time="865.43" position="6.17,1.75" type="17" value="1.45" speed="8.30"/>
    </conflict>
    <conflict begin="850.20" end="875.90" ego="sumo572" foe="sumo571">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="850.40" position="-0.85,1.75" type="11" value="1.00" speed="11.26"/>
        <PET time="869.00" position="-1.75,2.65" type="17" value="1.32" speed="12.93"/>
    </conflict>
    <conflict begin="858.60" end="867.70" ego="sumo572" foe="av575">
        <minTTC time="864.80" position="5.25,0.85" type="10" value="3.13" speed="2.84"/>
        <maxDRAC time="863.90" position="5.25,0.85" type="10" value="1.14" speed="1.13"/>
        <PET time="866.85" position="5.25,0.85" type="17" value="0.11" speed="8.31"/>
    </conflict>
    <conflict begin="864.40" end="879.30" ego="sumo585" foe="av576">
        <minTTC time="870.30" position="5.25,0.85" type="10" value="7.08" speed="1.48"/>
        <maxDRAC time="867.20" position="6.18,1.75" type="11" value="2.58" speed="11.16"/>
        <PET time="874.39" position="5.25,0.85" type="17" value="1.44" speed="11.38"/>
    </conflict>
    <conflict begin="848.90" end="866.80" ego="sumo569" foe="sumo570">
        <minTTC time="849.90" position="-0.85,5.25" type="10" value="3.33" speed="5.58"/>
        <maxDRAC time="852.20" position="-0.85,5.25" type="10" value="1.37" speed="2.61"/>
        <PET time="862.87" position="-1.75,6.15" type="17" value="1.46" speed="6.63"/>
    </conflict>
    <conflict begin="850.20" end="873.10" ego="sumo571" foe="sumo572">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="850.40" position="-0.85,1.75" type="10" value="1.00" speed="9.34"/>
        <PET time="869.00" position="-1.75,2.65" type="17" value="1.32" speed="7.55"/>
    </conflict>
    <conflict begin="858.60" end="867.70" ego="av575" foe="sumo572">
        <minTTC time="864.80" position="5.25,0.85" type="11" value="3.13" speed="4.26"/>
        <maxDRAC time="863.90" position="5.25,0.85" type="11" value="1.14" speed="7.36"/>
        <PET time="866.85" position="5.25,0.85" type="17" value="0.11" speed="8.30"/>
    </conflict>
    <conflict begin="873.30" end="884.10" ego="sumo590" foe="av580">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="876.30" position="-6.18,-5.25" type="11" value="3.06" speed="10.37"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="866.80" end="884.40" ego="sumo584" foe="av581">
        <minTTC time="876.00" position="5.25,-1.87" type="10" value="2.16" speed="5.39"/>
        <maxDRAC time="869.20" position="4.28,-0.45" type="11" value="0.70" speed="5.29"/>
        <PET time="877.78" position="5.25,-1.87" type="17" value="0.06" speed="10.12"/>
    </conflict>
    <conflict begin="872.60" end="887.60" ego="sumo584" foe="sumo591">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="874.90" position="4.82,0.73" type="10" value="3.45" speed="3.19"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="871.60" end="889.40" ego="sumo589" foe="av583">
        <minTTC time="872.10" position="-1.75,6.17" type="11" value="3.34" speed="14.13"/>
        <maxDRAC time="876.60" position="-1.75,6.18" type="11" value="1.90" speed="5.56"/>
        <PET time="885.33" position="-1.75,6.17" type="17" value="1.46" speed="6.63"/>
    </conflict>
    <conflict begin="873.30" end="889.50" ego="av580" foe="sumo590">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="876.30" position="-6.18,-5.25" type="10" value="3.06" speed="4.65"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="864.40" end="879.30" ego="av576" foe="sumo585">
        <minTTC time="870.30" position="5.25,0.85" type="11" value="7.08" speed="3.23"/>
        <maxDRAC time="867.20" position="6.18,1.75" type="10" value="2.58" speed="6.80"/>
        <PET time="874.39" position="5.25,0.85" type="17" value="1.44" speed="8.27"/>
    </conflict>
    <conflict begin="866.80" end="882.80" ego="av581" foe="sumo584">
        <minTTC time="876.00" position="5.25,-1.87" type="11" value="2.16" speed="4.71"/>
        <maxDRAC time="869.20" position="4.28,-0.45" type="10" value="0.70" speed="4.78"/>
        <PET time="877.78" position="5.25,-1.87" type="17" value="0.06" speed="8.29"/>
    </conflict>
    <conflict begin="872.90" end="889.80" ego="av581" foe="sumo591">
        <minTTC time="873.70" position="5.25,-0.18" type="11" value="3.38" speed="6.86"/>
        <maxDRAC time="875.00" position="6.27,1.12" type="10" value="3.46" speed="4.73"/>
        <PET time="888.23" position="6.27,1.12" type="17" value="9.47" speed="8.30"/>
    </conflict>
    <conflict begin="873.30" end="893.00" ego="sumo590" foe="sumo589">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="875.90" position="-2.65,-5.25" type="11" value="3.02" speed="12.13"/>
        <PET time="891.71" position="-2.65,-5.25" type="17" value="3.77" speed="7.58"/>
    </conflict>
    <conflict begin="871.60" end="893.00" ego="av583" foe="sumo589">
        <minTTC time="872.10" position="-1.75,6.17" type="10" value="3.34" speed="5.66"/>
        <maxDRAC time="876.60" position="-1.75,6.18" type="10" value="1.90" speed="0.60"/>
        <PET time="885.33" position="-1.75,6.17" type="17" value="1.46" speed="8.30"/>
    </conflict>
    <conflict begin="873.30" end="895.70" ego="sumo590" foe="sumo591">
        <minTTC time="874.60" position="-1.87,-5.25" type="11" value="3.26" speed="12.75"/>
        <maxDRAC time="875.10" position="-0.46,-4.31" type="10" value="2.51" speed="12.63"/>
        <PET time="891.85" position="-1.87,-5.25" type="17" value="1.25" speed="7.80"/>
    </conflict>
    <conflict begin="873.30" end="897.30" ego="sumo589" foe="sumo590">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="875.90" position="-2.65,-5.25" type="10" value="3.02" speed="7.42"/>
        <PET time="891.71" position="-2.65,-5.25" type="17" value="3.77" speed="14.05"/>
    </conflict>
    <conflict begin="872.90" end="884.40" ego="sumo591" foe="av581">
        <minTTC time="873.70" position="5.25,-0.18" type="10" value="3.38" speed="14.32"/>
        <maxDRAC time="875.00" position="6.27,1.12" type="11" value="3.46" speed="13.40"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="872.90" end="882.80" ego="sumo591" foe="sumo584">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="874.90" position="4.82,0.73" type="11" value="3.45" speed="13.85"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="873.30" end="898.60" ego="sumo591" foe="sumo590">
        <minTTC time="874.60" position="-1.87,-5.25" type="10" value="3.26" speed="14.26"/>
        <maxDRAC time="875.10" position="-0.46,-4.31" type="11" value="2.51" speed="12.95"/>
        <PET time="891.85" position="-1.87,-5.25" type="17" value="1.25" speed="13.46"/>
    </conflict>
    <conflict begin="880.50" end="900.60" ego="sumo596" foe="av592">
        <minTTC time="893.50" position="-1.12,-1.75" type="13" value="449.00" speed="0.02"/>
        <maxDRAC time="881.80" position="-1.12,-1.75" type="11" value="3.30" speed="16.04"/>
        <PET time="899.19" position="-1.12,-1.75" type="17" value="4.63" speed="7.70"/>
    </conflict>
    <conflict begin="879.00" end="900.60" ego="sumo590" foe="av592">
        <minTTC time="891.40" position="-0.46,-4.31" type="10" value="1.88" speed="4.92"/>
        <maxDRAC time="890.60" position="-0.46,-4.31" type="10" value="0.83" speed="3.17"/>
        <PET time="894.32" position="-0.46,-4.31" type="17" value="1.47" speed="12.65"/>
    </conflict>
    <conflict begin="883.80" end="898.30" ego="sumo590" foe="av593">
        <minTTC time="890.40" position="-5.25,-4.35" type="10" value="3.13" speed="2.84"/>
        <maxDRAC time="889.40" position="-5.25,-4.35" type="10" value="1.19" speed="1.05"/>
        <PET time="892.41" position="-5.25,-4.35" type="17" value="0.16" speed="8.40"/>
    </conflict>
    <conflict begin="883.80" end="898.60" ego="av593" foe="sumo590">
        <minTTC time="890.40" position="-5.25,-4.35" type="11" value="3.13" speed="4.32"/>
        <maxDRAC time="889.40" position="-5.25,-4.35" type="11" value="1.19" speed="7.98"/>
        <PET time="892.41" position="-5.25,-4.35" type="17" value="0.16" speed="8.30"/>
    </conflict>
    <conflict begin="879.00" end="898.60" ego="av592" foe="sumo590">
        <minTTC time="891.40" position="-0.46,-4.31" type="11" value="1.88" speed="5.60"/>
        <maxDRAC time="890.60" position="-0.46,-4.31" type="11" value="0.83" speed="5.38"/>
        <PET time="894.32" position="-0.46,-4.31" type="17" value="1.47" speed="6.85"/>
    </conflict>
    <conflict begin="880.50" end="905.90" ego="av592" foe="sumo596">
        <minTTC time="893.50" position="-1.12,-1.75" type="12" value="449.00" speed="0.71"/>
        <maxDRAC time="881.80" position="-1.12,-1.75" type="10" value="3.30" speed="8.26"/>
        <PET time="899.19" position="-1.12,-1.75" type="17" value="4.63" speed="8.30"/>
    </conflict>
    <conflict begin="890.70" end="907.60" ego="av603" foe="sumo594">
        <minTTC time="891.10" position="5.25,-0.18" type="11" value="6.89" speed="8.30"/>
        <maxDRAC time="892.50" position="6.27,1.12" type="10" value="1.09" speed="8.30"/>
        <PET time="903.41" position="6.27,1.12" type="17" value="1.44" speed="8.30"/>
    </conflict>
    <conflict begin="890.70" end="905.90" ego="av603" foe="sumo596">
        <minTTC time="897.30" position="5.25,-2.65" type="11" value="6.42" speed="2.82"/>
        <maxDRAC time="896.40" position="5.25,-2.65" type="11" value="0.16" speed="2.84"/>
        <PET time="900.92" position="5.25,-2.65" type="17" value="0.08" speed="8.30"/>
    </conflict>
    <conflict begin="890.70" end="907.60" ego="sumo596" foe="av603">
        <minTTC time="897.30" position="5.25,-2.65" type="10" value="6.42" speed="2.45"/>
        <maxDRAC time="896.40" position="5.25,-2.65" type="10" value="0.16" speed="0.85"/>
        <PET time="900.92" position="5.25,-2.65" type="17" value="0.08" speed="10.89"/>
    </conflict>
    <conflict begin="889.60" end="912.20" ego="av597" foe="av600">
        <minTTC time="892.30" position="-6.27,-1.12" type="10" value="5.10" speed="6.00"/>
        <maxDRAC time="890.60" position="-6.27,-1.12" type="10" value="1.05" speed="8.30"/>
        <PET time="904.90" position="-6.27,-1.12" type="17" value="1.05" speed="8.30"/>
    </conflict>
    <conflict begin="890.70" end="907.60" ego="sumo594" foe="av603">
        <minTTC time="891.10" position="5.25,-0.18" type="10" value="6.89" speed="4.14"/>
        <maxDRAC time="892.50" position="6.27,1.12" type="11" value="1.09" speed="4.76"/>
        <PET time="903.41" position="6.27,1.12" type="17" value="1.44" speed="6.56"/>
    </conflict>
    <conflict begin="903.40" end="918.90" ego="sumo608" foe="av615">
        <minTTC time="909.40" position="5.25,-1.87" type="10" value="4.20" speed="3.62"/>
        <maxDRAC time="907.90" position="5.25,-1.87" type="10" value="0.36" speed="1.21"/>
        <PET time="912.27" position="5.25,-1.87" type="17" value="0.32" speed="10.70"/>
    </conflict>
    <conflict begin="903.40" end="917.00" ego="av615" foe="sumo608">
        <minTTC time="909.40" position="5.25,-1.87" type="11" value="4.20" speed="4.37"/>
        <maxDRAC time="907.90" position="5.25,-1.87" type="11" value="0.36" speed="4.48"/>
        <PET time="912.27" position="5.25,-1.87" type="17" value="0.32" speed="8.29"/>
    </conflict>
    <conflict begin="903.70" end="919.00" ego="sumo617" foe="sumo606">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="904.40" position="-0.73,4.82" type="11" value="1.95" speed="13.64"/>
        <PET time="915.07" position="-0.73,4.82" type="17" value="1.44" speed="7.14"/>
    </conflict>
    <conflict begin="913.40" end="923.30" ego="av620" foe="sumo622">
        <minTTC time="921.50" position="5.25,0.85" type="13" value="0.77" speed="5.56"/>
        <maxDRAC time="915.10" position="6.18,1.75" type="10" value="3.10" speed="8.30"/>
        <PET time="922.25" position="5.25,0.85" type="17" value="0.08" speed="7.11"/>
    </conflict>
    <conflict begin="889.60" end="909.50" ego="av600" foe="av597">
        <minTTC time="892.30" position="-6.27,-1.12" type="11" value="5.10" speed="3.94"/>
        <maxDRAC time="890.60" position="-6.27,-1.12" type="11" value="1.05" speed="7.70"/>
        <PET time="904.90" position="-6.27,-1.12" type="17" value="1.05" speed="7.57"/>
    </conflict>
    <conflict begin="905.60" end="919.80" ego="sumo605" foe="av614">
        <minTTC time="906.70" position="-5.25,1.87" type="10" value="5.98" speed="3.36"/>
        <maxDRAC time="907.20" position="-4.28,0.45" type="11" value="0.39" speed="3.64"/>
        <PET time="915.18" position="-4.28,0.45" type="17" value="1.23" speed="8.27"/>
    </conflict>
    <conflict begin="908.40" end="922.80" ego="sumo605" foe="av616">
        <minTTC time="915.20" position="-5.25,1.87" type="12" value="1.00" speed="6.62"/>
        <maxDRAC time="914.20" position="-4.28,0.45" type="11" value="1.88" speed="4.67"/>
        <PET time="916.18" position="-5.25,1.87" type="17" value="0.08" speed="9.91"/>
    </conflict>
    <conflict begin="913.30" end="926.50" ego="sumo622" foe="sumo621">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="915.00" position="-0.85,1.75" type="11" value="3.03" speed="14.65"/>
        <PET time="922.20" position="-0.85,1.75" type="17" value="1.51" speed="8.45"/>
    </conflict>
    <conflict begin="903.70" end="922.20" ego="sumo606" foe="sumo617">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="904.40" position="-0.73,4.82" type="10" value="1.95" speed="3.15"/>
        <PET time="915.07" position="-0.73,4.82" type="17" value="1.44" speed="12.61"/>
    </conflict>
    <conflict begin="905.60" end="919.80" ego="sumo606" foe="av614">
        <minTTC time="911.10" position="-5.25,0.18" type="10" value="2.30" speed="3.34"/>
        <maxDRAC time="910.80" position="-5.25,0.18" type="10" value="1.16" speed="2.69"/>
        <PET time="913.39" position="-5.25,0.18" type="17" value="0.61" speed="9.09"/>
    </conflict>
    <conflict begin="918.60" end="928.80" ego="sumo626" foe="av620">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="920.90" position="6.18,5.25" type="11" value="3.40" speed="11.95"/>
        <PET time="925.64" position="6.18,1.75" type="17" value="2.37" speed="7.10"/>
    </conflict>
    <conflict begin="913.30" end="928.50" ego="sumo621" foe="sumo622">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="915.00" position="-0.85,1.75" type="10" value="3.03" speed="4.58"/>
        <PET time="922.20" position="-0.85,1.75" type="17" value="1.51" speed="12.48"/>
    </conflict>
    <conflict begin="905.60" end="921.10" ego="av614" foe="sumo605">
        <minTTC time="906.70" position="-5.25,1.87" type="11" value="5.98" speed="8.23"/>
        <maxDRAC time="907.20" position="-4.28,0.45" type="10" value="0.39" speed="8.19"/>
        <PET time="915.18" position="-4.28,0.45" type="17" value="1.23" speed="8.30"/>
    </conflict>
    <conflict begin="905.60" end="919.00" ego="av614" foe="sumo606">
        <minTTC time="911.10" position="-5.25,0.18" type="11" value="2.30" speed="8.21"/>
        <maxDRAC time="910.80" position="-5.25,0.18" type="11" value="1.16" speed="8.29"/>
        <PET time="913.39" position="-5.25,0.18" type="17" value="0.61" speed="8.30"/>
    </conflict>
    <conflict begin="908.40" end="924.10" ego="av616" foe="av609">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="909.80" position="-5.25,1.90" type="11" value="0.70" speed="8.10"/>
        <PET time="918.18" position="-4.28,0.45" type="17" value="1.24" speed="8.30"/>
    </conflict>
    <conflict begin="908.40" end="921.10" ego="av616" foe="sumo605">
        <minTTC time="915.20" position="-5.25,1.87" type="13" value="1.00" speed="7.49"/>
        <maxDRAC time="914.20" position="-4.28,0.45" type="10" value="1.88" speed="7.75"/>
        <PET time="916.18" position="-5.25,1.87" type="17" value="0.08" speed="8.30"/>
    </conflict>
    <conflict begin="908.40" end="922.80" ego="av609" foe="av616">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="909.80" position="-5.25,1.90" type="10" value="0.70" speed="3.33"/>
        <PET time="918.18" position="-4.28,0.45" type="17" value="1.24" speed="8.30"/>
    </conflict>
    <conflict begin="918.60" end="933.10" ego="av620" foe="sumo626">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="920.90" position="6.18,5.25" type="10" value="3.40" speed="4.07"/>
        <PET time="925.64" position="6.18,1.75" type="17" value="2.37" speed="8.30"/>
    </conflict>
    <conflict begin="913.40" end="923.30" ego="sumo622" foe="av620">
        <minTTC time="921.50" position="5.25,0.85" type="12" value="0.77" speed="5.28"/>
        <maxDRAC time="915.10" position="6.18,1.75" type="11" value="3.10" speed="14.20"/>
        <PET time="922.25" position="5.25,0.85" type="17" value="0.08" speed="8.69"/>
    </conflict>
    <conflict begin="928.60" end="940.90" ego="sumo632" foe="av628">
        <minTTC time="931.90" position="-5.25,-0.85" type="10" value="2.40" speed="11.00"/>
        <maxDRAC time="932.00" position="-6.18,-1.75" type="11" value="3.31" speed="10.55"/>
        <PET time="936.74" position="-6.18,-1.75" type="17" value="1.51" speed="6.68"/>
    </conflict>
    <conflict begin="927.70" end="938.30" ego="sumo633" foe="av627">
        <minTTC time="929.80" position="5.25,0.85" type="10" value="2.37" speed="13.56"/>
        <maxDRAC time="929.90" position="6.18,1.75" type="11" value="3.68" speed="13.12"/>
        <PET time="934.95" position="6.18,1.75" type="17" value="2.17" speed="6.60"/>
    </conflict>
    <conflict begin="927.70" end="937.30" ego="sumo633" foe="av629">
        <minTTC time="933.50" position="6.17,1.75" type="11" value="2.97" speed="1.48"/>
        <maxDRAC time="929.90" position="6.18,1.75" type="11" value="3.17" speed="13.12"/>
        <PET time="936.33" position="5.25,0.85" type="17" value="0.14" speed="8.80"/>
    </conflict>
    <conflict begin="927.70" end="942.50" ego="av627" foe="sumo633">
        <minTTC time="929.80" position="5.25,0.85" type="11" value="2.37" speed="6.65"/>
        <maxDRAC time="929.90" position="6.18,1.75" type="10" value="3.68" speed="6.39"/>
        <PET time="934.95" position="6.18,1.75" type="17" value="2.17" speed="8.30"/>
    </conflict>
    <conflict begin="927.70" end="937.30" ego="av629" foe="sumo633">
        <minTTC time="933.50" position="6.17,1.75" type="10" value="2.97" speed="7.70"/>
        <maxDRAC time="929.90" position="6.18,1.75" type="10" value="3.17" speed="8.30"/>
        <PET time="936.33" position="5.25,0.85" type="17" value="0.14" speed="8.02"/>
    </conflict>
    <conflict begin="930.60" end="946.40" ego="av629" foe="av631">
        <minTTC time="933.40" position="6.18,5.25" type="10" value="3.77" speed="8.11"/>
        <maxDRAC time="933.50" position="5.25,4.32" type="11" value="1.97" speed="7.70"/>
        <PET time="938.75" position="6.18,5.25" type="17" value="1.12" speed="8.30"/>
    </conflict>
    <conflict begin="930.70" end="941.00" ego="sumo638" foe="av631">
        <minTTC time="938.70" position="-0.85,5.25" type="10" value="1.58" speed="4.30"/>
        <maxDRAC time="932.80" position="-1.75,6.18" type="11" value="3.17" speed="13.65"/>
        <PET time="940.06" position="-0.85,5.25" type="17" value="0.13" speed="8.57"/>
    </conflict>
    <conflict begin="928.60" end="944.30" ego="av628" foe="sumo632">
        <minTTC time="931.90" position="-5.25,-0.85" type="11" value="2.40" speed="8.30"/>
        <maxDRAC time="932.00" position="-6.18,-1.75" type="10" value="3.31" speed="8.29"/>
        <PET time="936.74" position="-6.18,-1.75" type="17" value="1.51" speed="8.30"/>
    </conflict>
    <conflict begin="934.80" end="952.20" ego="sumo639" foe="av634">
        <minTTC time="942.50" position="-0.85,5.25" type="10" value="2.45" speed="2.71"/>
        <maxDRAC time="939.90" position="-1.75,6.18" type="11" value="1.64" speed="6.64"/>
        <PET time="945.62" position="-0.85,5.25" type="17" value="1.00" speed="10.55"/>
    </conflict>
    <conflict begin="937.10" end="952.20" ego="sumo642" foe="av634">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="938.90" position="1.75,4.33" type="11" value="2.74" speed="14.54"/>
        <PET time="947.58" position="1.75,4.33" type="17" value="1.50" speed="9.03"/>
    </conflict>
    <conflict begin="934.20" end="952.20" ego="av636" foe="av634">
        <minTTC time="939.30" position="5.25,4.32" type="11" value="2.74" speed="8.30"/>
        <maxDRAC time="937.10" position="6.18,5.25" type="10" value="1.00" speed="8.30"/>
        <PET time="943.67" position="6.17,5.25" type="17" value="0.87" speed="8.30"/>
    </conflict>
    <conflict begin="941.80" end="953.50" ego="sumo643" foe="sumo642">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="944.90" position="2.65,1.75" type="11" value="1.89" speed="9.20"/>
        <PET time="949.83" position="2.65,5.25" type="17" value="1.42" speed="7.65"/>
    </conflict>
    <conflict begin="941.80" end="956.70" ego="sumo642" foe="sumo643">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="944.90" position="2.65,1.75" type="10" value="1.89" speed="2.24"/>
        <PET time="949.83" position="2.65,5.25" type="17" value="1.42" speed="13.61"/>
    </conflict>
    <conflict begin="930.60" end="942.70" ego="av631" foe="av629">
        <minTTC time="933.40" position="6.18,5.25" type="11" value="3.77" speed="8.30"/>
        <maxDRAC time="933.50" position="5.25,4.32" type="10" value="1.97" speed="8.30"/>
        <PET time="938.75" position="6.18,5.25" type="17" value="1.12" speed="6.21"/>
    </conflict>
    <conflict begin="930.70" end="941.00" ego="av631" foe="sumo638">
        <minTTC time="938.70" position="-0.85,5.25" type="11" value="1.58" speed="4.61"/>
        <maxDRAC time="932.80" position="-1.75,6.18" type="10" value="3.17" speed="8.30"/>
        <PET time="940.06" position="-0.85,5.25" type="17" value="0.13" speed="8.13"/>
    </conflict>
    <conflict begin="941.80" end="959.40" ego="sumo643" foe="av637">
        <minTTC time="949.70" position="-5.25,6.15" type="10" value="2.42" speed="5.25"/>
        <maxDRAC time="944.70" position="-4.32,1.75" type="11" value="1.68" speed="10.10"/>
        <PET time="951.79" position="-5.25,6.15" type="17" value="0.09" speed="11.78"/>
    </conflict>
    <conflict begin="934.20" end="947.90" ego="av634" foe="av636">
        <minTTC time="939.30" position="5.25,4.32" type="10" value="2.74" speed="6.29"/>
        <maxDRAC time="937.10" position="6.18,5.25" type="11" value="1.00" speed="7.62"/>
        <PET time="943.67" position="6.17,5.25" type="17" value="0.87" speed="5.50"/>
    </conflict>
    <conflict begin="934.80" end="950.90" ego="av634" foe="sumo639">
        <minTTC time="942.50" position="-0.85,5.25" type="11" value="2.45" speed="3.82"/>
        <maxDRAC time="939.90" position="-1.75,6.18" type="10" value="1.64" speed="4.30"/>
        <PET time="945.62" position="-0.85,5.25" type="17" value="1.00" speed="6.85"/>
    </conflict>
    <conflict begin="937.10" end="952.20" ego="av634" foe="sumo642">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="938.90" position="1.75,4.33" type="10" value="2.74" speed="5.16"/>
        <PET time="947.58" position="1.75,4.33" type="17" value="1.50" speed="8.29"/>
    </conflict>
    <conflict begin="941.80" end="956.70" ego="av637" foe="sumo643">
        <minTTC time="949.70" position="-5.25,6.15" type="11" value="2.42" speed="1.71"/>
        <maxDRAC time="944.70" position="-4.32,1.75" type="10" value="1.68" speed="2.68"/>
        <PET time="951.79" position="-5.25,6.15" type="17" value="0.09" speed="6.84"/>
    </conflict>
    <conflict begin="956.20" end="973.70" ego="sumo653" foe="av647">
        <minTTC time="963.50" position="-5.25,2.65" type="10" value="3.93" speed="4.42"/>
        <maxDRAC time="958.70" position="-4.33,1.75" type="11" value="2.20" speed="12.57"/>
        <PET time="966.93" position="-5.25,2.65" type="17" value="0.94" speed="12.79"/>
    </conflict>
    <conflict begin="961.20" end="973.70" ego="sumo654" foe="av647">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="965.30" position="-6.27,-1.12" type="11" value="1.85" speed="6.68"/>
        <PET time="969.48" position="-6.27,-1.12" type="17" value="1.47" speed="6.82"/>
    </conflict>
    <conflict begin="961.20" end="977.50" ego="sumo654" foe="av650">
        <minTTC time="968.10" position="-5.25,0.18" type="10" value="2.32" speed="1.35"/>
        <maxDRAC time="968.30" position="-5.25,0.18" type="10" value="1.19" speed="1.81"/>
        <PET time="971.05" position="-5.25,0.18" type="17" value="0.31" speed="8.04"/>
    </conflict>
    <conflict begin="967.80" end="979.90" ego="av657" foe="sumo655">
        <minTTC time="972.10" position="-3.65,-0.10" type="11" value="2.61" speed="8.30"/>
        <maxDRAC time="971.70" position="-3.65,-0.10" type="11" value="0.91" speed="8.30"/>
        <PET time="975.12" position="-3.65,-0.10" type="17" value="1.25" speed="4.22"/>
    </conflict>
    <conflict begin="967.80" end="983.90" ego="sumo655" foe="av657">
        <minTTC time="972.10" position="-3.65,-0.10" type="10" value="2.61" speed="3.75"/>
        <maxDRAC time="971.70" position="-3.65,-0.10" type="10" value="0.91" speed="2.98"/>
        <PET time="975.12" position="-3.65,-0.10" type="17" value="1.25" speed="12.36"/>
    </conflict>
    <conflict begin="956.20" end="971.00" ego="av647" foe="sumo653">
        <minTTC time="963.50" position="-5.25,2.65" type="11" value="3.93" speed="3.62"/>
        <maxDRAC time="958.70" position="-4.33,1.75" type="10" value="2.20" speed="5.30"/>
        <PET time="966.93" position="-5.25,2.65" type="17" value="0.94" speed="7.88"/>
    </conflict>
    <conflict begin="961.20" end="977.00" ego="av647" foe="sumo654">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="965.30" position="-6.27,-1.12" type="10" value="1.85" speed="3.53"/>
        <PET time="969.48" position="-6.27,-1.12" type="17" value="1.47" speed="8.30"/>
    </conflict>
    <conflict begin="961.20" end="977.00" ego="av650" foe="sumo654">
        <minTTC time="968.10" position="-5.25,0.18" type="11" value="2.32" speed="6.42"/>
        <maxDRAC time="968.30" position="-5.25,0.18" type="11" value="1.19" speed="5.81"/>
        <PET time="971.05" position="-5.25,0.18" type="17" value="0.31" speed="8.16"/>
    </conflict>
    <conflict begin="980.20" end="993.10" ego="av664" foe="av663">
        <minTTC time="984.10" position="-6.27,-1.12" type="11" value="2.68" speed="8.28"/>
        <maxDRAC time="984.10" position="-6.27,-1.12" type="11" value="1.00" speed="8.28"/>
        <PET time="987.77" position="-6.27,-1.12" type="17" value="0.31" speed="6.80"/>
    </conflict>
    <conflict begin="980.20" end="995.20" ego="av663" foe="av664">
        <minTTC time="984.10" position="-6.27,-1.12" type="10" value="2.68" speed="8.30"/>
        <maxDRAC time="984.10" position="-6.27,-1.12" type="10" value="1.00" speed="8.30"/>
        <PET time="987.77" position="-6.27,-1.12" type="17" value="0.31" speed="8.30"/>
    </conflict>
    <conflict begin="983.30" end="998.50" ego="av665" foe="sumo667">
        <minTTC time="990.40" position="5.25,-1.87" type="11" value="5.11" speed="3.26"/>
        <maxDRAC time="984.30" position="4.28,-0.45" type="10" value="2.25" speed="8.30"/>
        <PET time="994.65" position="5.25,-1.87" type="17" value="1.19" speed="7.76"/>
    </conflict>
    <conflict begin="983.30" end="1001.40" ego="sumo667" foe="av665">
        <minTTC time="990.40" position="5.25,-1.87" type="10" value="5.11" speed="2.57"/>
        <maxDRAC time="984.30" position="4.28,-0.45" type="11" value="2.25" speed="11.98"/>
        <PET time="994.65" position="5.25,-1.87" type="17" value="1.19" speed="12.44"/>
    </conflict>
    <conflict begin="985.00" end="1001.40" ego="av666" foe="av665">
        <minTTC time="986.40" position="5.25,-6.18" type="10" value="3.92" speed="8.30"/>
        <maxDRAC time="986.50" position="5.25,-6.18" type="10" value="0.91" speed="8.30"/>
        <PET time="993.78" position="5.25,-6.17" type="17" value="0.17" speed="8.30"/>
    </conflict>
    <conflict begin="985.00" end="998.70" ego="av665" foe="av666">
        <minTTC time="986.40" position="5.25,-6.18" type="11" value="3.92" speed="7.39"/>
        <maxDRAC time="986.50" position="5.25,-6.18" type="11" value="0.91" speed="7.20"/>
        <PET time="993.78" position="5.25,-6.17" type="17" value="0.17" speed="6.48"/>
    </conflict>
    <conflict begin="998.60" end="1012.00" ego="sumo673" foe="av669">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="999.90" position="0.45,4.28" type="11" value="2.97" speed="15.78"/>
        <PET time="1007.37" position="0.45,4.28" type="17" value="1.23" speed="7.93"/>
    </conflict>
    <conflict begin="1002.20" end="1012.00" ego="sumo676" foe="av669">
        <minTTC time="1003.40" position="-4.35,5.25" type="10" value="2.66" speed="15.03"/>
        <maxDRAC time="1004.10" position="-5.25,6.18" type="11" value="3.72" speed="14.03"/>
        <PET time="1009.33" position="-5.25,6.18" type="17" value="2.43" speed="6.72"/>
    </conflict>
    <conflict begin="998.60" end="1013.40" ego="av669" foe="sumo673">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="999.90" position="0.45,4.28" type="10" value="2.97" speed="8.30"/>
        <PET time="1007.37" position="0.45,4.28" type="17" value="1.23" speed="8.30"/>
    </conflict>
    <conflict begin="1002.20" end="1017.40" ego="sumo676" foe="av672">
        <minTTC time="1009.20" position="-4.31,0.46" type="10" value="2.23" speed="4.11"/>
        <maxDRAC time="1004.00" position="-5.25,1.90" type="11" value="3.01" speed="14.48"/>
        <PET time="1011.33" position="-4.31,0.46" type="17" value="0.19" speed="10.08"/>
    </conflict>
    <conflict begin="1008.00" end="1020.70" ego="av677" foe="av671">
        <minTTC time="1014.60" position="5.25,-1.90" type="11" value="1.15" speed="7.93"/>
        <maxDRAC time="1014.30" position="4.28,-0.45" type="10" value="3.84" speed="7.33"/>
        <PET time="1017.73" position="5.25,-1.90" type="17" value="2.11" speed="7.58"/>
    </conflict>
    <conflict begin="1002.20" end="1016.90" ego="av669" foe="sumo676">
        <minTTC time="1003.40" position="-4.35,5.25" type="11" value="2.66" speed="8.26"/>
        <maxDRAC time="1004.10" position="-5.25,6.18" type="10" value="3.72" speed="7.15"/>
        <PET time="1009.33" position="-5.25,6.18" type="17" value="2.43" speed="8.30"/>
    </conflict>
    <conflict begin="1002.20" end="1016.90" ego="av672" foe="sumo676">
        <minTTC time="1009.20" position="-4.31,0.46" type="11" value="2.23" speed="2.97"/>
        <maxDRAC time="1004.00" position="-5.25,1.90" type="10" value="3.01" speed="8.30"/>
        <PET time="1011.33" position="-4.31,0.46" type="17" value="0.19" speed="7.70"/>
    </conflict>
    <conflict begin="1008.00" end="1024.60" ego="av671" foe="av677">
        <minTTC time="1014.60" position="5.25,-1.90" type="10" value="1.15" speed="7.62"/>
        <maxDRAC time="1014.30" position="4.28,-0.45" type="11" value="3.84" speed="6.53"/>
        <PET time="1017.73" position="5.25,-1.90" type="17" value="2.11" speed="8.30"/>
    </conflict>
    <conflict begin="1020.20" end="1035.60" ego="sumo682" foe="av681">
        <minTTC time="1026.50" position="5.25,-1.87" type="10" value="1.33" speed="6.52"/>
        <maxDRAC time="1025.50" position="5.25,-1.87" type="10" value="1.39" speed="4.59"/>
        <PET time="1028.19" position="5.25,-1.87" type="17" value="0.55" speed="12.46"/>
    </conflict>
    <conflict begin="1020.20" end="1032.70" ego="av681" foe="sumo682">
        <minTTC time="1026.50" position="5.25,-1.87" type="11" value="1.33" speed="6.60"/>
        <maxDRAC time="1025.50" position="5.25,-1.87" type="11" value="1.39" speed="7.18"/>
        <PET time="1028.19" position="5.25,-1.87" type="17" value="0.55" speed="5.83"/>
    </conflict>
    <conflict begin="1043.40" end="1053.60" ego="av696" foe="sumo698">
        <minTTC time="1049.50" position="6.17,1.75" type="10" value="1.52" speed="6.84"/>
        <maxDRAC time="1045.00" position="6.18,1.75" type="10" value="2.57" speed="8.30"/>
        <PET time="1052.77" position="5.25,0.85" type="17" value="0.26" speed="8.27"/>
    </conflict>
    <conflict begin="1037.40" end="1051.10" ego="sumo695" foe="av693">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="1039.10" position="-4.32,5.25" type="11" value="2.34" speed="12.19"/>
        <PET time="1045.89" position="-4.33,5.25" type="17" value="1.15" speed="8.27"/>
    </conflict>
    <conflict begin="1040.40" end="1056.60" ego="sumo695" foe="av694">
        <minTTC time="1044.70" position="-5.25,6.15" type="10" value="2.24" speed="5.63"/>
        <maxDRAC time="1044.80" position="-4.32,5.25" type="11" value="2.16" speed="5.24"/>
        <PET time="1048.17" position="-5.25,6.15" type="17" value="1.36" speed="12.69"/>
    </conflict>
    <conflict begin="1043.40" end="1053.60" ego="sumo698" foe="av696">
        <minTTC time="1049.50" position="6.17,1.75" type="11" value="1.52" speed="1.66"/>
        <maxDRAC time="1045.00" position="6.18,1.75" type="11" value="2.57" speed="11.29"/>
        <PET time="1052.77" position="5.25,0.85" type="17" value="0.26" speed="8.01"/>
    </conflict>
    <conflict begin="1040.40" end="1057.50" ego="av691" foe="av694">
        <minTTC time="1048.00" position="-5.25,0.21" type="12" value="1.34" speed="4.73"/>
        <maxDRAC time="1048.40" position="-5.25,0.21" type="12" value="1.91" speed="5.17"/>
        <PET time="1050.80" position="-5.25,0.21" type="17" value="2.12" speed="8.29"/>
    </conflict>
    <conflict begin="1044.60" end="1060.80" ego="sumo698" foe="av697">
        <minTTC time="1048.70" position="-4.32,1.75" type="11" value="8.11" speed="1.79"/>
        <maxDRAC time="1045.00" position="-4.32,1.75" type="11" value="1.99" speed="11.29"/>
        <PET time="1054.08" position="-5.25,2.65" type="17" value="0.13" speed="10.43"/>
    </conflict>
    <conflict begin="1037.40" end="1051.80" ego="av693" foe="sumo695">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="1039.10" position="-4.32,5.25" type="10" value="2.34" speed="8.30"/>
        <PET time="1045.89" position="-4.33,5.25" type="17" value="1.15" speed="8.30"/>
    </conflict>
    <conflict begin="1053.40" end="1066.70" ego="av701" foe="sumo704">
        <minTTC time="1058.50" position="-3.03,0.25" type="11" value="2.34" speed="6.92"/>
        <maxDRAC time="1054.20" position="1.12,1.75" type="10" value="2.57" speed="8.30"/>
        <PET time="1062.13" position="-3.03,0.25" type="17" value="1.12" speed="8.27"/>
    </conflict>
    <conflict begin="1058.00" end="1068.80" ego="sumo710" foe="av701">
        <minTTC time="1060.10" position="-3.65,-0.10" type="10" value="2.55" speed="13.41"/>
        <maxDRAC time="1060.20" position="-1.75,3.62" type="11" value="3.28" speed="13.03"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="1040.40" end="1054.90" ego="av694" foe="av691">
        <minTTC time="1048.00" position="-5.25,0.21" type="13" value="1.34" speed="5.12"/>
        <maxDRAC time="1048.40" position="-5.25,0.21" type="13" value="1.91" speed="4.30"/>
        <PET time="1050.80" position="-5.25,0.21" type="17" value="2.12" speed="7.33"/>
    </conflict>
    <conflict begin="1040.40" end="1051.80" ego="av694" foe="sumo695">
        <minTTC time="1044.70" position="-5.25,6.15" type="11" value="2.24" speed="8.30"/>
        <maxDRAC time="1044.80" position="-4.32,5.25" type="10" value="2.16" speed="8.30"/>
        <PET time="1048.17" position="-5.25,6.15" type="17" value="1.36" speed="4.55"/>
    </conflict>
    <conflict begin="1044.60" end="1059.00" ego="av697" foe="sumo698">
        <minTTC time="1048.70" position="-4.32,1.75" type="10" value="8.11" speed="7.75"/>
        <maxDRAC time="1045.00" position="-4.32,1.75" type="10" value="1.99" speed="8.30"/>
        <PET time="1054.08" position="-5.25,2.65" type="17" value="0.13" speed="7.99"/>
    </conflict>
    <conflict begin="1053.40" end="1068.80" ego="sumo704" foe="av701">
        <minTTC time="1058.50" position="-3.03,0.25" type="10" value="2.34" speed="3.09"/>
        <maxDRAC time="1054.20" position="1.12,1.75" type="11" value="2.57" speed="12.99"/>
        <PET time="1062.13" position="-3.03,0.25" type="17" value="1.12" speed="12.50"/>
    </conflict>
    <conflict begin="1058.00" end="1072.70" ego="sumo710" foe="sumo708">
        <minTTC time="1060.10" position="-1.75,2.65" type="11" value="2.10" speed="13.41"/>
        <maxDRAC time="1060.10" position="-1.75,2.65" type="11" value="1.16" speed="13.41"/>
        <PET time="1068.47" position="-1.75,2.65" type="17" value="1.24" speed="7.70"/>
    </conflict>
    <conflict begin="1058.20" end="1070.00" ego="av707" foe="sumo706">
        <minTTC time="1063.70" position="5.25,-6.15" type="11" value="1.37" speed="7.21"/>
        <maxDRAC time="1062.90" position="5.25,-6.15" type="11" value="1.54" speed="7.70"/>
        <PET time="1065.32" position="5.25,-6.15" type="17" value="0.37" speed="4.82"/>
    </conflict>
    <conflict begin="1058.20" end="1072.70" ego="av707" foe="sumo708">
        <minTTC time="1065.30" position="5.25,0.85" type="13" value="1.17" speed="6.06"/>
        <maxDRAC time="1064.30" position="5.25,0.85" type="11" value="1.41" speed="6.10"/>
        <PET time="1066.61" position="5.25,0.85" type="17" value="0.33" speed="7.18"/>
    </conflict>
    <conflict begin="1057.20" end="1074.40" ego="sumo708" foe="av705">
        <minTTC time="1066.30" position="-5.25,2.65" type="10" value="1.66" speed="6.26"/>
        <maxDRAC time="1057.20" position="-4.33,1.75" type="11" value="0.78" speed="7.73"/>
        <PET time="1067.66" position="-5.25,2.65" type="17" value="0.01" speed="10.39"/>
    </conflict>
    <conflict begin="1058.00" end="1075.30" ego="sumo708" foe="sumo710">
        <minTTC time="1060.10" position="-1.75,2.65" type="10" value="2.10" speed="6.06"/>
        <maxDRAC time="1060.10" position="-1.75,2.65" type="10" value="1.16" speed="6.06"/>
        <PET time="1068.47" position="-1.75,2.65" type="17" value="1.24" speed="12.22"/>
    </conflict>
    <conflict begin="1058.20" end="1072.70" ego="sumo708" foe="av707">
        <minTTC time="1065.30" position="5.25,0.85" type="12" value="1.17" speed="4.46"/>
        <maxDRAC time="1064.30" position="5.25,0.85" type="10" value="1.41" speed="2.45"/>
        <PET time="1066.61" position="5.25,0.85" type="17" value="0.33" speed="9.13"/>
    </conflict>
    <conflict begin="1058.00" end="1075.30" ego="av701" foe="sumo710">
        <minTTC time="1060.10" position="-3.65,-0.10" type="11" value="2.55" speed="3.17"/>
        <maxDRAC time="1060.20" position="-1.75,3.62" type="10" value="3.28" speed="3.07"/>
        <PET time="1068.30" position="-1.75,3.62" type="17" value="5.45" speed="8.30"/>
    </conflict>
    <conflict begin="1058.20" end="1073.30" ego="sumo706" foe="av707">
        <minTTC time="1063.70" position="5.25,-6.15" type="10" value="1.37" speed="6.88"/>
        <maxDRAC time="1062.90" position="5.25,-6.15" type="10" value="1.54" speed="5.29"/>
        <PET time="1065.32" position="5.25,-6.15" type="17" value="0.37" speed="12.06"/>
    </conflict>
    <conflict begin="1062.60" end="1077.80" ego="sumo710" foe="av711">
        <minTTC time="1067.80" position="-0.25,-3.03" type="10" value="2.24" speed="4.19"/>
        <maxDRAC time="1067.70" position="-0.25,-3.03" type="10" value="1.19" speed="4.01"/>
        <PET time="1070.11" position="-0.25,-3.03" type="17" value="0.44" speed="10.52"/>
    </conflict>
    <conflict begin="1057.20" end="1072.70" ego="av705" foe="sumo708">
        <minTTC time="1066.30" position="-5.25,2.65" type="11" value="1.66" speed="4.55"/>
        <maxDRAC time="1057.20" position="-4.33,1.75" type="10" value="0.78" speed="8.30"/>
        <PET time="1067.66" position="-5.25,2.65" type="17" value="0.01" speed="8.30"/>
    </conflict>
    <conflict begin="1073.00" end="1085.10" ego="av719" foe="sumo718">
        <minTTC time="1078.90" position="5.25,-1.87" type="11" value="1.23" speed="8.06"/>
        <maxDRAC time="1078.10" position="5.25,-1.87" type="11" value="1.53" speed="8.30"/>
        <PET time="1080.18" position="5.25,-1.87" type="17" value="0.15" speed="8.30"/>
    </conflict>
    <conflict begin="1073.00" end="1086.80" ego="sumo718" foe="av719">
        <minTTC time="1078.90" position="5.25,-1.87" type="10" value="1.23" speed="6.82"/>
        <maxDRAC time="1078.10" position="5.25,-1.87" type="10" value="1.53" speed="5.25"/>
        <PET time="1080.18" position="5.25,-1.87" type="17" value="0.15" speed="10.93"/>
    </conflict>
    <conflict begin="1062.60" end="1075.30" ego="av711" foe="sumo710">
        <minTTC time="1067.80" position="-0.25,-3.03" type="11" value="2.24" speed="6.92"/>
        <maxDRAC time="1067.70" position="-0.25,-3.03" type="11" value="1.19" speed="7.12"/>
        <PET time="1070.11" position="-0.25,-3.03" type="17" value="0.44" speed="7.26"/>
    </conflict>
    <conflict begin="1070.40" end="1087.00" ego="sumo715" foe="sumo720">
        <minTTC time="1072.50" position="-4.31,0.46" type="11" value="867.05" speed="0.02"/>
        <maxDRAC time="1075.30" position="-5.25,1.87" type="10" value="0.97" speed="1.82"/>
        <PET time="1080.22" position="-5.25,1.87" type="17" value="1.33" speed="12.73"/>
    </conflict>
    <conflict begin="1070.40" end="1083.90" ego="sumo720" foe="sumo715">
        <minTTC time="1072.50" position="-4.31,0.46" type="10" value="867.05" speed="8.85"/>
        <maxDRAC time="1075.30" position="-5.25,1.87" type="11" value="0.97" speed="6.34"/>
        <PET time="1080.22" position="-5.25,1.87" type="17" value="1.33" speed="7.88"/>
    </conflict>
    <conflict begin="1084.60" end="1096.30" ego="av725" foe="av722">
        <minTTC time="1088.50" position="-6.18,-5.25" type="11" value="2.67" speed="8.30"/>
        <maxDRAC time="1088.50" position="-6.18,-5.25" type="11" value="0.07" speed="8.30"/>
        <PET time="1091.30" position="-6.17,-5.25" type="17" value="0.10" speed="6.43"/>
    </conflict>
    <conflict begin="1084.60" end="1098.90" ego="av722" foe="av725">
        <minTTC time="1088.50" position="-6.18,-5.25" type="10" value="2.67" speed="8.30"/>
        <maxDRAC time="1088.50" position="-6.18,-5.25" type="10" value="0.07" speed="8.30"/>
        <PET time="1091.30" position="-6.17,-5.25" type="17" value="0.10" speed="8.30"/>
    </conflict>
    <conflict begin="1119.60" end="1129.20" ego="sumo745" foe="av740">
        <minTTC time="1121.20" position="5.25,-6.18" type="11" value="1.97" speed="15.18"/>
        <maxDRAC time="1121.30" position="5.25,-6.18" type="11" value="3.82" speed="14.73"/>
        <PET time="1126.65" position="1.75,-6.17" type="17" value="3.01" speed="6.64"/>
    </conflict>
    <conflict begin="1119.60" end="1134.30" ego="av740" foe="sumo745">
        <minTTC time="1121.20" position="5.25,-6.18" type="10" value="1.97" speed="7.62"/>
        <maxDRAC time="1121.30" position="5.25,-6.18" type="10" value="3.82" speed="7.43"/>
        <PET time="1126.65" position="1.75,-6.17" type="17" value="3.01" speed="8.30"/>
    </conflict>
    <conflict begin="1122.20" end="1134.30" ego="av743" foe="sumo745">
        <minTTC time="1128.10" position="2.65,5.25" type="11" value="1.26" speed="7.60"/>
        <maxDRAC time="1122.20" position="1.75,4.32" type="10" value="1.84" speed="8.30"/>
        <PET time="1131.68" position="2.65,5.25" type="17" value="2.46" speed="6.30"/>
    </conflict>
    <conflict begin="1122.20" end="1135.90" ego="av743" foe="av744">
        <minTTC time="1128.30" position="-4.32,5.25" type="11" value="2.09" speed="7.22"/>
        <maxDRAC time="1127.70" position="-5.25,6.18" type="10" value="3.01" speed="7.81"/>
        <PET time="1133.43" position="-4.32,5.25" type="17" value="3.87" speed="8.21"/>
    </conflict>
    <conflict begin="1122.50" end="1137.30" ego="av743" foe="sumo746">
        <minTTC time="1128.50" position="-1.12,6.27" type="10" value="2.83" speed="6.46"/>
        <maxDRAC time="1125.20" position="-1.12,6.27" type="10" value="3.13" speed="8.30"/>
        <PET time="1132.57" position="0.18,5.25" type="17" value="1.45" speed="6.99"/>
    </conflict>
    <conflict begin="1122.20" end="1138.50" ego="sumo745" foe="av743">
        <minTTC time="1128.10" position="2.65,5.25" type="10" value="1.26" speed="6.94"/>
        <maxDRAC time="1122.20" position="1.75,4.32" type="11" value="1.84" speed="10.70"/>
        <PET time="1131.68" position="2.65,5.25" type="17" value="2.46" speed="15.55"/>
    </conflict>
    <conflict begin="1122.20" end="1139.40" ego="av744" foe="av743">
        <minTTC time="1128.30" position="-4.32,5.25" type="10" value="2.09" speed="7.93"/>
        <maxDRAC time="1127.70" position="-5.25,6.18" type="11" value="3.01" speed="7.93"/>
        <PET time="1133.43" position="-4.32,5.25" type="17" value="3.87" speed="7.93"/>
    </conflict>
    <conflict begin="1122.50" end="1139.40" ego="sumo746" foe="av743">
        <minTTC time="1128.50" position="-1.12,6.27" type="11" value="2.83" speed="1.54"/>
        <maxDRAC time="1125.20" position="-1.12,6.27" type="11" value="3.13" speed="11.90"/>
        <PET time="1132.57" position="0.18,5.25" type="17" value="1.45" speed="11.28"/>
    </conflict>
    <conflict begin="1133.40" end="1144.00" ego="sumo752" foe="av749">
        <minTTC time="1135.40" position="-5.25,-0.85" type="10" value="2.53" speed="12.77"/>
        <maxDRAC time="1136.00" position="-6.18,-1.75" type="11" value="3.53" speed="12.14"/>
        <PET time="1141.76" position="-6.18,-1.75" type="17" value="3.28" speed="6.77"/>
    </conflict>
    <conflict begin="1133.40" end="1146.60" ego="sumo752" foe="sumo750">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="1136.00" position="-2.65,-1.75" type="11" value="2.94" speed="12.14"/>
        <PET time="1142.47" position="-2.65,-1.75" type="17" value="1.26" speed="7.56"/>
    </conflict>
    <conflict begin="1133.40" end="1149.40" ego="sumo750" foe="sumo752">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="1136.00" position="-2.65,-1.75" type="10" value="2.94" speed="4.37"/>
        <PET time="1142.47" position="-2.65,-1.75" type="17" value="1.26" speed="12.76"/>
    </conflict>
    <conflict begin="1133.40" end="1149.40" ego="av749" foe="sumo752">
        <minTTC time="1135.40" position="-5.25,-0.85" type="11" value="2.53" speed="4.71"/>
        <maxDRAC time="1136.00" position="-6.18,-1.75" type="10" value="3.53" speed="4.15"/>
        <PET time="1141.76" position="-6.18,-1.75" type="17" value="3.28" speed="8.30"/>
    </conflict>
    <conflict begin="1138.20" end="1151.90" ego="av754" foe="av753">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <PET time="1146.90" position="-5.25,-4.32" type="17" value="1.36" speed="8.30"/>
    </conflict>
    <conflict begin="1137.80" end="1152.90" ego="sumo756" foe="av753">
        <minTTC time="1142.00" position="-5.25,2.65" type="10" value="2.80" speed="5.36"/>
        <maxDRAC time="1137.80" position="-4.32,1.75" type="11" value="1.20" speed="7.39"/>
        <PET time="1145.40" position="-5.25,2.65" type="17" value="1.40" speed="13.50"/>
    </conflict>
    <conflict begin="1137.80" end="1148.70" ego="av753" foe="av751">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <PET time="1144.80" position="-5.25,6.18" type="17" value="1.19" speed="4.13"/>
    </conflict>
    <conflict begin="1137.80" end="1149.00" ego="av753" foe="sumo756">
        <minTTC time="1142.00" position="-5.25,2.65" type="11" value="2.80" speed="8.30"/>
        <maxDRAC time="1137.80" position="-4.32,1.75" type="10" value="1.20" speed="8.30"/>
        <PET time="1145.40" position="-5.25,2.65" type="17" value="1.40" speed="5.16"/>
    </conflict>
    <conflict begin="1138.20" end="1151.90" ego="av753" foe="av754">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <PET time="1146.90" position="-5.25,-4.32" type="17" value="1.36" speed="7.69"/>
    </conflict>
    <conflict begin="1138.20" end="1152.60" ego="av753" foe="av755">
        <minTTC time="1144.10" position="-4.32,5.25" type="10" value="1.94" speed="5.38"/>
        <maxDRAC time="1143.80" position="-4.32,5.25" type="10" value="1.85" speed="5.91"/>
        <PET time="1146.44" position="-4.32,5.25" type="17" value="0.46" speed="7.19"/>
    </conflict>
    <conflict begin="1137.80" end="1152.90" ego="av751" foe="av753">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <PET time="1144.80" position="-5.25,6.18" type="17" value="1.19" speed="8.30"/>
    </conflict>
    <conflict begin="1138.20" end="1152.90" ego="av755" foe="av753">
        <minTTC time="1144.10" position="-4.32,5.25" type="11" value="1.94" speed="8.30"/>
        <maxDRAC time="1143.80" position="-4.32,5.25" type="11" value="1.85" speed="8.30"/>
        <PET time="1146.44" position="-4.32,5.25" type="17" value="0.46" speed="7.20"/>
    </conflict>
    <conflict begin="1154.70" end="1164.20" ego="sumo763" foe="sumo760">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="1156.20" position="-2.65,-5.25" type="11" value="3.34" speed="15.04"/>
        <PET time="1162.30" position="-2.65,-1.75" type="17" value="3.55" speed="7.68"/>
    </conflict>
    <conflict begin="1154.70" end="1168.60" ego="sumo760" foe="sumo763">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="1156.20" position="-2.65,-5.25" type="10" value="3.34" speed="3.61"/>
        <PET time="1162.30" position="-2.65,-1.75" type="17" value="3.55" speed="13.95"/>
    </conflict>
    <conflict begin="1159.80" end="1172.90" ego="av762" foe="av761">
        <minTTC time="1166.50" position="0.83,-2.17" type="13" value="1.91" speed="6.66"/>
        <maxDRAC time="1166.50" position="0.83,-2.17" type="13" value="1.75" speed="6.66"/>
        <PET time="1168.34" position="0.83,-2.17" type="17" value="1.41" speed="7.71"/>
    </conflict>
    <conflict begin="1159.80" end="1174.80" ego="av761" foe="av762">
        <minTTC time="1166.50" position="0.83,-2.17" type="12" value="1.91" speed="7.47"/>
        <maxDRAC time="1166.50" position="0.83,-2.17" type="12" value="1.75" speed="7.47"/>
        <PET time="1168.34" position="0.83,-2.17" type="17" value="1.41" speed="8.30"/>
    </conflict>
    <conflict begin="1168.50" end="1181.90" ego="sumo771" foe="sumo772">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="1168.50" position="-1.75,-0.85" type="10" value="3.17" speed="13.39"/>
        <PET time="1177.76" position="-2.65,-1.75" type="17" value="1.30" speed="7.65"/>
    </conflict>
    <conflict begin="1167.20" end="1181.90" ego="sumo767" foe="sumo772">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="1170.00" position="-1.75,6.15" type="10" value="2.27" speed="2.87"/>
        <PET time="1174.30" position="-1.75,6.15" type="17" value="1.42" speed="13.77"/>
    </conflict>
    <conflict begin="1169.80" end="1184.70" ego="av769" foe="sumo771">
        <minTTC time="1177.70" position="5.25,-2.65" type="11" value="2.22" speed="1.91"/>
        <maxDRAC time="1170.90" position="4.33,-1.75" type="10" value="2.35" speed="8.30"/>
        <PET time="1179.68" position="5.25,-2.65" type="17" value="0.04" speed="7.11"/>
    </conflict>
    <conflict begin="1167.20" end="1178.30" ego="sumo772" foe="sumo767">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="1170.00" position="-1.75,6.15" type="11" value="2.27" speed="8.85"/>
        <PET time="1174.30" position="-1.75,6.15" type="17" value="1.42" speed="6.71"/>
    </conflict>
    <conflict begin="1170.00" end="1184.20" ego="sumo774" foe="av768">
        <minTTC time="1174.50" position="-0.85,5.25" type="10" value="2.14" speed="5.60"/>
        <maxDRAC time="1170.40" position="-1.75,6.17" type="11" value="2.16" speed="14.48"/>
        <PET time="1180.12" position="-1.75,6.17" type="17" value="1.41" speed="6.77"/>
    </conflict>
    <conflict begin="1169.80" end="1186.80" ego="sumo771" foe="av769">
        <minTTC time="1177.70" position="5.25,-2.65" type="10" value="2.22" speed="5.35"/>
        <maxDRAC time="1170.90" position="4.33,-1.75" type="11" value="2.35" speed="12.76"/>
        <PET time="1179.68" position="5.25,-2.65" type="17" value="0.04" speed="11.67"/>
    </conflict>
    <conflict begin="1170.00" end="1187.70" ego="av768" foe="sumo774">
        <minTTC time="1174.50" position="-0.85,5.25" type="11" value="2.14" speed="7.94"/>
        <maxDRAC time="1170.40" position="-1.75,6.17" type="10" value="2.16" speed="8.30"/>
        <PET time="1180.12" position="-1.75,6.17" type="17" value="1.41" speed="8.30"/>
    </conflict>
    <conflict begin="1168.50" end="1184.70" ego="sumo772" foe="sumo771">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="1168.50" position="-1.75,-0.85" type="11" value="3.17" speed="15.60"/>
        <PET time="1177.76" position="-2.65,-1.75" type="17" value="1.30" speed="13.35"/>
    </conflict>
    <conflict begin="1185.70" end="1203.20" ego="sumo782" foe="av779">
        <minTTC time="1193.00" position="-1.75,1.12" type="11" value="3.54" speed="2.33"/>
        <maxDRAC time="1193.10" position="-0.25,-3.03" type="10" value="1.51" speed="2.49"/>
        <PET time="1196.28" position="-0.25,-3.03" type="17" value="0.38" speed="11.04"/>
    </conflict>
    <conflict begin="1191.40" end="1206.70" ego="av784" foe="sumo780">
        <minTTC time="1198.10" position="-0.18,-5.25" type="11" value="1.29" speed="5.98"/>
        <maxDRAC time="1198.20" position="-0.18,-5.25" type="11" value="1.77" speed="5.51"/>
        <PET time="1200.78" position="-0.18,-5.25" type="17" value="0.31" speed="7.51"/>
    </conflict>
    <conflict begin="1195.00" end="1207.50" ego="av785" foe="av784">
        <minTTC time="1200.10" position="-0.45,-4.28" type="11" value="2.55" speed="8.30"/>
        <maxDRAC time="1198.30" position="-1.90,-5.25" type="10" value="1.55" speed="8.30"/>
        <PET time="1202.66" position="-0.45,-4.28" type="17" value="1.09" speed="8.26"/>
    </conflict>
    <conflict begin="1195.90" end="1208.50" ego="sumo789" foe="av785">
        <minTTC time="1202.10" position="2.17,0.83" type="13" value="3.84" speed="2.54"/>
        <maxDRAC time="1197.80" position="2.17,0.83" type="11" value="3.04" speed="14.17"/>
        <PET time="1204.18" position="2.17,0.83" type="17" value="1.66" speed="8.48"/>
    </conflict>
    <conflict begin="1195.00" end="1208.50" ego="av784" foe="av785">
        <minTTC time="1200.10" position="-0.45,-4.28" type="10" value="2.55" speed="2.66"/>
        <maxDRAC time="1198.30" position="-1.90,-5.25" type="11" value="1.55" speed="4.93"/>
        <PET time="1202.66" position="-0.45,-4.28" type="17" value="1.09" speed="8.30"/>
    </conflict>
    <conflict begin="1195.90" end="1208.50" ego="av785" foe="sumo789">
        <minTTC time="1202.10" position="2.17,0.83" type="12" value="3.84" speed="7.47"/>
        <maxDRAC time="1197.80" position="2.17,0.83" type="10" value="3.04" speed="8.30"/>
        <PET time="1204.18" position="2.17,0.83" type="17" value="1.66" speed="8.30"/>
    </conflict>
    <conflict begin="1204.40" end="1214.70" ego="sumo794" foe="av788">
        <minTTC time="1205.30" position="-6.27,-1.12" type="11" value="2.66" speed="15.34"/>
        <maxDRAC time="1206.20" position="-6.27,-1.12" type="11" value="3.69" speed="14.29"/>
        <PET time="1211.41" position="-6.27,-1.12" type="17" value="2.30" speed="4.34"/>
    </conflict>
    <conflict begin="1185.70" end="1201.60" ego="av779" foe="sumo782">
        <minTTC time="1193.00" position="-1.75,1.12" type="10" value="3.54" speed="6.02"/>
        <maxDRAC time="1193.10" position="-0.25,-3.03" type="11" value="1.51" speed="5.55"/>
        <PET time="1196.28" position="-0.25,-3.03" type="17" value="0.38" speed="6.17"/>
    </conflict>
    <conflict begin="1191.40" end="1207.50" ego="sumo780" foe="av784">
        <minTTC time="1198.10" position="-0.18,-5.25" type="10" value="1.29" speed="2.18"/>
        <maxDRAC time="1198.20" position="-0.18,-5.25" type="10" value="1.77" speed="2.38"/>
        <PET time="1200.78" position="-0.18,-5.25" type="17" value="0.31" speed="9.31"/>
    </conflict>
    <conflict begin="1204.40" end="1220.40" ego="av788" foe="sumo794">
        <minTTC time="1205.30" position="-6.27,-1.12" type="10" value="2.66" speed="7.87"/>
        <maxDRAC time="1206.20" position="-6.27,-1.12" type="10" value="3.69" speed="4.42"/>
        <PET time="1211.41" position="-6.27,-1.12" type="17" value="2.30" speed="8.30"/>
    </conflict>
    <conflict begin="1204.60" end="1220.40" ego="av791" foe="sumo794">
        <minTTC time="1211.70" position="-0.83,2.17" type="12" value="1.35" speed="7.47"/>
        <maxDRAC time="1206.10" position="-0.83,2.17" type="10" value="2.96" speed="8.30"/>
        <PET time="1213.64" position="-0.83,2.17" type="17" value="1.52" speed="8.30"/>
    </conflict>
    <conflict begin="1207.80" end="1220.40" ego="av793" foe="sumo794">
        <minTTC time="1214.20" position="1.87,5.25" type="13" value="1.20" speed="6.10"/>
        <maxDRAC time="1213.70" position="1.87,5.25" type="11" value="1.92" speed="6.84"/>
        <PET time="1215.38" position="1.87,5.25" type="17" value="0.08" speed="8.28"/>
    </conflict>
    <conflict begin="1204.60" end="1218.10" ego="sumo794" foe="av791">
        <minTTC time="1211.70" position="-0.83,2.17" type="13" value="1.35" speed="3.94"/>
        <maxDRAC time="1206.10" position="-0.83,2.17" type="11" value="2.96" speed="14.74"/>
        <PET time="1213.64" position="-0.83,2.17" type="17" value="1.52" speed="6.58"/>
    </conflict>
    <conflict begin="1207.80" end="1222.00" ego="sumo794" foe="av793">
        <minTTC time="1214.20" position="1.87,5.25" type="12" value="1.20" speed="5.03"/>
        <maxDRAC time="1213.70" position="1.87,5.25" type="10" value="1.92" speed="4.08"/>
        <PET time="1215.38" position="1.87,5.25" type="17" value="0.08" speed="9.07"/>
    </conflict>
</SSMLog>
