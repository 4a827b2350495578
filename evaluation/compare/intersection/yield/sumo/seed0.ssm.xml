<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-24T02:31:14.954314+00:00 by Eclipse SUMO libsumo 1.28.0
<libsumoConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/libsumoConfiguration.xsd">

    <input>
        <net-file value="/work/main/networks/intersection.net.xml"/>
        <route-files value="/work/main/routes/intersection.rou.xml,/tmp/mach3-sumo-y33zvxxq/intersection.background.rou.xml"/>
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
    <conflict begin="12.00" end="26.20" ego="sumo4" foe="sumo3">
        <minTTC time="18.60" position="-0.46,-4.31" type="11" value="7.43" speed="1.67"/>
        <maxDRAC time="12.00" position="-1.87,-5.25" type="10" value="3.34" speed="14.56"/>
        <PET time="21.53" position="-0.46,-4.31" type="17" value="1.36" speed="8.51"/>
    </conflict>
    <conflict begin="14.20" end="26.20" ego="av2" foe="sumo3">
        <minTTC time="18.50" position="5.25,-6.15" type="11" value="2.29" speed="8.27"/>
        <maxDRAC time="18.70" position="5.25,-6.15" type="11" value="1.49" speed="7.36"/>
        <PET time="21.56" position="5.25,-6.15" type="17" value="0.38" speed="8.30"/>
    </conflict>
    <conflict begin="14.20" end="27.50" ego="sumo4" foe="av2">
        <minTTC time="18.40" position="6.27,1.12" type="11" value="2.42" speed="1.55"/>
        <maxDRAC time="14.20" position="6.27,1.12" type="11" value="2.51" speed="12.96"/>
        <PET time="22.28" position="5.25,-0.18" type="17" value="1.07" speed="9.71"/>
    </conflict>
    <conflict begin="14.20" end="27.50" ego="av2" foe="sumo4">
        <minTTC time="18.40" position="6.27,1.12" type="10" value="2.42" speed="8.30"/>
        <maxDRAC time="14.20" position="6.27,1.12" type="10" value="2.51" speed="8.30"/>
        <PET time="22.28" position="5.25,-0.18" type="17" value="1.07" speed="8.30"/>
    </conflict>
    <conflict begin="12.00" end="27.50" ego="sumo3" foe="sumo4">
        <minTTC time="18.60" position="-0.46,-4.31" type="10" value="7.43" speed="3.19"/>
        <maxDRAC time="12.00" position="-1.87,-5.25" type="11" value="3.34" speed="15.00"/>
        <PET time="21.53" position="-0.46,-4.31" type="17" value="1.36" speed="7.26"/>
    </conflict>
    <conflict begin="14.20" end="28.70" ego="sumo3" foe="av2">
        <minTTC time="18.50" position="5.25,-6.15" type="10" value="2.29" speed="3.27"/>
        <maxDRAC time="18.70" position="5.25,-6.15" type="10" value="1.49" speed="3.29"/>
        <PET time="21.56" position="5.25,-6.15" type="17" value="0.38" speed="7.26"/>
    </conflict>
    <conflict begin="28.20" end="40.80" ego="av12" foe="av8">
        <minTTC time="32.10" position="5.25,4.32" type="10" value="2.88" speed="8.28"/>
        <maxDRAC time="32.20" position="6.18,5.25" type="11" value="1.16" speed="8.10"/>
        <PET time="35.85" position="6.17,5.25" type="17" value="0.10" speed="5.77"/>
    </conflict>
    <conflict begin="27.20" end="40.80" ego="sumo13" foe="av8">
        <minTTC time="32.70" position="5.25,-2.65" type="10" value="1.44" speed="6.89"/>
        <maxDRAC time="27.20" position="4.32,-5.25" type="11" value="1.69" speed="9.63"/>
        <PET time="34.14" position="5.25,-2.65" type="17" value="0.20" speed="11.01"/>
    </conflict>
    <conflict begin="41.60" end="51.80" ego="sumo19" foe="av11">
        <minTTC time="43.40" position="5.25,4.35" type="10" value="2.44" speed="14.50"/>
        <maxDRAC time="43.60" position="6.18,5.25" type="11" value="3.54" speed="13.70"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="40.70" end="51.80" ego="sumo20" foe="av11">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="41.80" position="4.28,-0.45" type="11" value="3.11" speed="16.75"/>
        <PET time="50.54" position="4.28,-0.45" type="17" value="4.67" speed="8.95"/>
    </conflict>
    <conflict begin="27.20" end="39.00" ego="av8" foe="sumo13">
        <minTTC time="32.70" position="5.25,-2.65" type="11" value="1.44" speed="8.30"/>
        <maxDRAC time="27.20" position="4.32,-5.25" type="10" value="1.69" speed="8.30"/>
        <PET time="34.14" position="5.25,-2.65" type="17" value="0.20" speed="8.30"/>
    </conflict>
    <conflict begin="28.20" end="43.90" ego="av8" foe="av12">
        <minTTC time="32.10" position="5.25,4.32" type="11" value="2.88" speed="8.30"/>
        <maxDRAC time="32.20" position="6.18,5.25" type="10" value="1.16" speed="8.30"/>
        <PET time="35.85" position="6.17,5.25" type="17" value="0.10" speed="8.30"/>
    </conflict>
    <conflict begin="41.60" end="56.40" ego="sumo19" foe="sumo20">
        <minTTC time="41.70" position="0.18,5.25" type="11" value="4.04" speed="14.54"/>
        <maxDRAC time="41.80" position="-1.11,6.24" type="10" value="3.97" speed="14.62"/>
        <PET time="51.87" position="0.18,5.25" type="17" value="1.63" speed="8.20"/>
    </conflict>
    <conflict begin="43.00" end="56.40" ego="sumo21" foe="sumo20">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="43.00" position="2.19,0.81" type="10" value="2.56" speed="15.53"/>
        <PET time="52.53" position="4.82,0.73" type="17" value="1.44" speed="6.91"/>
    </conflict>
    <conflict begin="41.60" end="58.40" ego="sumo20" foe="sumo19">
        <minTTC time="41.70" position="0.18,5.25" type="10" value="4.04" speed="17.15"/>
        <maxDRAC time="41.80" position="-1.11,6.24" type="11" value="3.97" speed="16.75"/>
        <PET time="51.87" position="0.18,5.25" type="17" value="1.63" speed="11.64"/>
    </conflict>
    <conflict begin="43.00" end="59.70" ego="sumo20" foe="sumo21">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="43.00" position="2.19,0.81" type="11" value="2.56" speed="11.37"/>
        <PET time="52.53" position="4.82,0.73" type="17" value="1.44" speed="13.25"/>
    </conflict>
    <conflict begin="40.70" end="56.40" ego="av11" foe="sumo20">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="41.80" position="4.28,-0.45" type="10" value="3.11" speed="5.17"/>
        <PET time="50.54" position="4.28,-0.45" type="17" value="4.67" speed="8.30"/>
    </conflict>
    <conflict begin="41.60" end="58.40" ego="av11" foe="sumo19">
        <minTTC time="43.40" position="5.25,4.35" type="11" value="2.44" speed="8.26"/>
        <maxDRAC time="43.60" position="6.18,5.25" type="10" value="3.54" speed="8.28"/>
        <PET time="50.74" position="6.17,5.25" type="17" value="4.05" speed="8.30"/>
    </conflict>
    <conflict begin="59.50" end="70.10" ego="sumo33" foe="av27">
        <minTTC time="60.60" position="1.12,-6.27" type="11" value="2.64" speed="14.36"/>
        <maxDRAC time="61.50" position="1.12,-6.27" type="11" value="3.47" speed="13.66"/>
        <PET time="66.61" position="1.12,-6.27" type="17" value="2.17" speed="6.63"/>
    </conflict>
    <conflict begin="54.40" end="70.70" ego="av24" foe="av23">
        <minTTC time="58.90" position="5.25,4.32" type="11" value="2.74" speed="8.30"/>
        <maxDRAC time="59.00" position="6.18,5.25" type="10" value="1.91" speed="8.30"/>
        <PET time="62.63" position="6.17,5.25" type="17" value="0.22" speed="8.30"/>
    </conflict>
    <conflict begin="59.50" end="70.10" ego="av27" foe="sumo33">
        <minTTC time="60.60" position="1.12,-6.27" type="10" value="2.64" speed="7.70"/>
        <maxDRAC time="61.50" position="1.12,-6.27" type="10" value="3.47" speed="3.84"/>
        <PET time="66.61" position="1.12,-6.27" type="17" value="2.17" speed="8.30"/>
    </conflict>
    <conflict begin="54.40" end="67.50" ego="av23" foe="av24">
        <minTTC time="58.90" position="5.25,4.32" type="10" value="2.74" speed="8.27"/>
        <maxDRAC time="59.00" position="6.18,5.25" type="11" value="1.91" speed="7.98"/>
        <PET time="62.63" position="6.17,5.25" type="17" value="0.22" speed="5.41"/>
    </conflict>
    <conflict begin="63.00" end="76.50" ego="sumo40" foe="av26">
        <minTTC time="64.60" position="4.33,-1.75" type="11" value="2.67" speed="15.16"/>
        <maxDRAC time="64.60" position="4.33,-1.75" type="11" value="1.67" speed="15.16"/>
        <PET time="71.89" position="4.32,-1.75" type="17" value="1.41" speed="9.33"/>
    </conflict>
    <conflict begin="74.60" end="83.70" ego="av43" foe="sumo44">
        <minTTC time="80.40" position="5.25,0.85" type="11" value="2.03" speed="6.86"/>
        <maxDRAC time="75.80" position="6.17,1.75" type="10" value="3.23" speed="8.30"/>
        <PET time="82.89" position="5.25,0.85" type="17" value="0.21" speed="7.82"/>
    </conflict>
    <conflict begin="63.00" end="76.50" ego="av26" foe="sumo40">
        <minTTC time="64.60" position="4.33,-1.75" type="10" value="2.67" speed="5.26"/>
        <maxDRAC time="64.60" position="4.33,-1.75" type="10" value="1.67" speed="5.26"/>
        <PET time="71.89" position="4.32,-1.75" type="17" value="1.41" speed="8.30"/>
    </conflict>
    <conflict begin="65.80" end="79.50" ego="sumo42" foe="av34">
        <minTTC time="70.50" position="-6.18,-1.75" type="11" value="2.24" speed="5.65"/>
        <maxDRAC time="66.80" position="-6.17,-1.75" type="11" value="1.90" speed="12.73"/>
        <PET time="75.52" position="-6.18,-1.75" type="17" value="1.49" speed="6.82"/>
    </conflict>
    <conflict begin="74.60" end="86.00" ego="av43" foe="av39">
        <minTTC time="78.50" position="5.25,-6.18" type="11" value="2.67" speed="8.30"/>
        <maxDRAC time="78.40" position="5.25,-6.18" type="11" value="0.62" speed="8.30"/>
        <PET time="81.83" position="5.25,-6.18" type="17" value="0.94" speed="7.88"/>
    </conflict>
    <conflict begin="74.60" end="83.70" ego="sumo44" foe="av43">
        <minTTC time="80.40" position="5.25,0.85" type="10" value="2.03" speed="2.31"/>
        <maxDRAC time="75.80" position="6.17,1.75" type="11" value="3.23" speed="15.89"/>
        <PET time="82.89" position="5.25,0.85" type="17" value="0.21" speed="8.42"/>
    </conflict>
    <conflict begin="66.60" end="82.90" ego="sumo37" foe="av38">
        <minTTC time="72.10" position="-0.45,-4.28" type="11" value="4.95" speed="2.43"/>
        <maxDRAC time="68.20" position="-0.45,-4.28" type="11" value="1.86" speed="9.61"/>
        <PET time="76.26" position="-1.87,-5.25" type="17" value="0.66" speed="9.57"/>
    </conflict>
    <conflict begin="65.80" end="83.10" ego="av34" foe="sumo42">
        <minTTC time="70.50" position="-6.18,-1.75" type="10" value="2.24" speed="7.90"/>
        <maxDRAC time="66.80" position="-6.17,-1.75" type="10" value="1.90" speed="8.30"/>
        <PET time="75.52" position="-6.18,-1.75" type="17" value="1.49" speed="8.30"/>
    </conflict>
    <conflict begin="66.60" end="82.90" ego="av34" foe="av38">
        <minTTC time="72.10" position="-6.18,-5.25" type="10" value="2.44" speed="5.91"/>
        <maxDRAC time="70.50" position="-6.18,-5.25" type="10" value="1.03" speed="7.90"/>
        <PET time="75.55" position="-6.17,-5.25" type="17" value="1.10" speed="8.30"/>
    </conflict>
    <conflict begin="66.60" end="79.50" ego="av38" foe="av34">
        <minTTC time="72.10" position="-6.18,-5.25" type="11" value="2.44" speed="5.23"/>
        <maxDRAC time="70.50" position="-6.18,-5.25" type="11" value="1.03" speed="8.28"/>
        <PET time="75.55" position="-6.17,-5.25" type="17" value="1.10" speed="7.50"/>
    </conflict>
    <conflict begin="66.60" end="80.70" ego="av38" foe="sumo37">
        <minTTC time="72.10" position="-0.45,-4.28" type="10" value="4.95" speed="5.23"/>
        <maxDRAC time="68.20" position="-0.45,-4.28" type="10" value="1.86" speed="8.30"/>
        <PET time="76.26" position="-1.87,-5.25" type="17" value="0.66" speed="8.22"/>
    </conflict>
    <conflict begin="74.60" end="89.20" ego="av39" foe="av43">
        <minTTC time="78.50" position="5.25,-6.18" type="10" value="2.67" speed="7.82"/>
        <maxDRAC time="78.40" position="5.25,-6.18" type="10" value="0.62" speed="7.99"/>
        <PET time="81.83" position="5.25,-6.18" type="17" value="0.94" speed="8.30"/>
    </conflict>
    <conflict begin="85.00" end="96.30" ego="sumo47" foe="av45">
        <minTTC time="85.10" position="5.25,4.35" type="10" value="5.34" speed="12.19"/>
        <maxDRAC time="87.80" position="6.18,5.25" type="11" value="3.50" speed="11.87"/>
        <PET time="92.59" position="6.18,5.25" type="17" value="1.39" speed="6.90"/>
    </conflict>
    <conflict begin="85.00" end="100.10" ego="av45" foe="sumo47">
        <minTTC time="85.10" position="5.25,4.35" type="11" value="5.34" speed="8.30"/>
        <maxDRAC time="87.80" position="6.18,5.25" type="10" value="3.50" speed="8.30"/>
        <PET time="92.59" position="6.18,5.25" type="17" value="1.39" speed="8.30"/>
    </conflict>
    <conflict begin="94.10" end="108.40" ego="sumo53" foe="sumo52">
        <minTTC time="95.80" position="-0.25,-3.03" type="11" value="2.18" speed="14.97"/>
        <maxDRAC time="95.90" position="-0.25,-3.03" type="11" value="3.33" speed="14.52"/>
        <PET time="104.32" position="-0.25,-3.03" type="17" value="1.62" speed="7.79"/>
    </conflict>
    <conflict begin="95.00" end="108.40" ego="av51" foe="sumo52">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="96.00" position="-1.75,-4.33" type="10" value="2.26" speed="8.30"/>
        <PET time="104.67" position="-2.65,-5.25" type="17" value="1.35" speed="7.01"/>
    </conflict>
    <conflict begin="94.90" end="111.10" ego="sumo54" foe="sumo53">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="96.00" position="-4.31,0.46" type="10" value="2.69" speed="13.49"/>
        <PET time="107.29" position="-5.25,1.87" type="17" value="1.29" speed="7.95"/>
    </conflict>
    <conflict begin="95.00" end="111.10" ego="av51" foe="sumo53">
        <minTTC time="102.10" position="-0.18,-5.25" type="11" value="2.49" speed="4.23"/>
        <maxDRAC time="95.90" position="1.12,-6.27" type="10" value="2.98" speed="8.30"/>
        <PET time="105.18" position="-0.18,-5.25" type="17" value="0.31" speed="8.06"/>
    </conflict>
    <conflict begin="94.10" end="111.10" ego="sumo52" foe="sumo53">
        <minTTC time="95.80" position="-0.25,-3.03" type="10" value="2.18" speed="13.06"/>
        <maxDRAC time="95.90" position="-0.25,-3.03" type="10" value="3.33" speed="12.87"/>
        <PET time="104.32" position="-0.25,-3.03" type="17" value="1.62" speed="12.96"/>
    </conflict>
    <conflict begin="95.00" end="111.80" ego="sumo52" foe="av51">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="96.00" position="-1.75,-4.33" type="11" value="2.26" speed="12.42"/>
        <PET time="104.67" position="-2.65,-5.25" type="17" value="1.35" speed="13.06"/>
    </conflict>
    <conflict begin="95.90" end="111.10" ego="sumo55" foe="sumo53">
        <minTTC time="99.50" position="-0.25,-3.03" type="10" value="578.08" speed="5.11"/>
        <maxDRAC time="96.00" position="-0.25,-3.03" type="10" value="3.31" speed="14.10"/>
        <PET time="107.06" position="-1.75,1.10" type="17" value="1.70" speed="7.92"/>
    </conflict>
    <conflict begin="94.90" end="114.00" ego="sumo53" foe="sumo54">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="96.00" position="-4.31,0.46" type="11" value="2.69" speed="14.07"/>
        <PET time="107.29" position="-5.25,1.87" type="17" value="1.29" speed="13.43"/>
    </conflict>
    <conflict begin="95.00" end="111.80" ego="sumo53" foe="av51">
        <minTTC time="102.10" position="-0.18,-5.25" type="10" value="2.49" speed="1.22"/>
        <maxDRAC time="95.90" position="1.12,-6.27" type="11" value="2.98" speed="14.52"/>
        <PET time="105.18" position="-0.18,-5.25" type="17" value="0.31" speed="9.22"/>
    </conflict>
    <conflict begin="95.90" end="113.70" ego="sumo53" foe="sumo55">
        <minTTC time="99.50" position="-0.25,-3.03" type="11" value="578.08" speed="0.01"/>
        <maxDRAC time="96.00" position="-0.25,-3.03" type="11" value="3.31" speed="14.07"/>
        <PET time="107.06" position="-1.75,1.10" type="17" value="1.70" speed="13.08"/>
    </conflict>
    <conflict begin="105.80" end="119.50" ego="av57" foe="sumo58">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="108.10" position="-5.25,-4.32" type="10" value="2.30" speed="8.30"/>
        <PET time="114.57" position="-5.25,-4.32" type="17" value="1.43" speed="8.30"/>
    </conflict>
    <conflict begin="106.40" end="120.40" ego="sumo59" foe="sumo58">
        <minTTC time="108.20" position="-5.25,6.15" type="10" value="1.67" speed="14.57"/>
        <maxDRAC time="108.10" position="-5.25,6.15" type="10" value="3.45" speed="14.62"/>
        <PET time="115.35" position="-4.35,5.25" type="17" value="1.29" speed="8.92"/>
    </conflict>
    <conflict begin="105.80" end="119.50" ego="sumo58" foe="av57">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="108.10" position="-5.25,-4.32" type="11" value="2.30" speed="11.95"/>
        <PET time="114.57" position="-5.25,-4.32" type="17" value="1.43" speed="9.20"/>
    </conflict>
    <conflict begin="106.40" end="121.20" ego="sumo58" foe="sumo59">
        <minTTC time="108.20" position="-5.25,6.15" type="11" value="1.67" speed="11.61"/>
        <maxDRAC time="108.10" position="-5.25,6.15" type="11" value="3.45" speed="11.95"/>
        <PET time="115.35" position="-4.35,5.25" type="17" value="1.29" speed="10.73"/>
    </conflict>
    <conflict begin="123.40" end="134.40" ego="sumo70" foe="av67">
        <minTTC time="124.90" position="-6.18,-1.75" type="11" value="2.01" speed="15.38"/>
        <maxDRAC time="125.00" position="-6.18,-1.75" type="11" value="3.70" speed="14.93"/>
        <PET time="130.48" position="-6.17,-1.75" type="17" value="1.59" speed="7.08"/>
    </conflict>
    <conflict begin="124.70" end="138.00" ego="sumo70" foe="sumo71">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="125.20" position="-6.15,-1.75" type="11" value="3.33" speed="14.11"/>
        <PET time="133.63" position="-5.25,-0.85" type="17" value="1.92" speed="12.32"/>
    </conflict>
    <conflict begin="126.20" end="139.90" ego="av69" foe="sumo71">
        <minTTC time="132.30" position="-4.31,0.46" type="11" value="2.14" speed="6.56"/>
        <maxDRAC time="128.40" position="-5.25,1.90" type="10" value="1.92" speed="8.30"/>
        <PET time="134.37" position="-4.31,0.46" type="17" value="0.21" speed="8.17"/>
    </conflict>
    <conflict begin="123.40" end="138.00" ego="av67" foe="sumo70">
        <minTTC time="124.90" position="-6.18,-1.75" type="10" value="2.01" speed="8.30"/>
        <maxDRAC time="125.00" position="-6.18,-1.75" type="10" value="3.70" speed="8.30"/>
        <PET time="130.48" position="-6.17,-1.75" type="17" value="1.59" speed="8.30"/>
    </conflict>
    <conflict begin="124.70" end="138.00" ego="sumo71" foe="sumo70">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="125.20" position="-6.15,-1.75" type="10" value="3.33" speed="13.07"/>
        <PET time="133.63" position="-5.25,-0.85" type="17" value="1.92" speed="8.83"/>
    </conflict>
    <conflict begin="126.20" end="140.20" ego="sumo71" foe="av69">
        <minTTC time="132.30" position="-4.31,0.46" type="10" value="2.14" speed="4.13"/>
        <maxDRAC time="128.40" position="-5.25,1.90" type="11" value="1.92" speed="8.78"/>
        <PET time="134.37" position="-4.31,0.46" type="17" value="0.21" speed="10.34"/>
    </conflict>
    <conflict begin="141.60" end="155.10" ego="sumo77" foe="av73">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="144.10" position="-6.18,-1.75" type="11" value="3.08" speed="12.32"/>
        <PET time="151.15" position="-6.18,-1.75" type="17" value="1.58" speed="6.62"/>
    </conflict>
    <conflict begin="142.60" end="155.10" ego="av74" foe="av73">
        <minTTC time="146.50" position="-6.18,-5.25" type="11" value="2.68" speed="8.28"/>
        <maxDRAC time="146.50" position="-6.18,-5.25" type="11" value="1.11" speed="8.28"/>
        <PET time="150.43" position="-6.17,-5.25" type="17" value="0.42" speed="6.84"/>
    </conflict>
    <conflict begin="141.60" end="158.80" ego="av73" foe="sumo77">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="144.10" position="-6.18,-1.75" type="10" value="3.08" speed="8.30"/>
        <PET time="151.15" position="-6.18,-1.75" type="17" value="1.58" speed="8.30"/>
    </conflict>
    <conflict begin="142.60" end="157.90" ego="av73" foe="av74">
        <minTTC time="146.50" position="-6.18,-5.25" type="10" value="2.68" speed="8.30"/>
        <maxDRAC time="146.50" position="-6.18,-5.25" type="10" value="1.11" speed="8.30"/>
        <PET time="150.43" position="-6.17,-5.25" type="17" value="0.42" speed="8.30"/>
    </conflict>
    <conflict begin="147.70" end="164.50" ego="sumo85" foe="sumo83">
        <minTTC time="148.10" position="2.65,5.25" type="11" value="3.09" speed="16.40"/>
        <maxDRAC time="148.20" position="1.75,4.35" type="10" value="2.10" speed="16.32"/>
        <PET time="160.62" position="2.65,5.25" type="17" value="1.20" speed="7.46"/>
    </conflict>
    <conflict begin="145.70" end="157.90" ego="sumo83" foe="av74">
        <minTTC time="146.50" position="0.85,-5.25" type="10" value="3.53" speed="12.81"/>
        <maxDRAC time="148.30" position="1.75,-6.18" type="11" value="3.00" speed="12.11"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="147.70" end="167.50" ego="sumo83" foe="sumo85">
        <minTTC time="148.10" position="2.65,5.25" type="10" value="3.09" speed="12.78"/>
        <maxDRAC time="148.20" position="1.75,4.35" type="11" value="2.10" speed="12.56"/>
        <PET time="160.62" position="2.65,5.25" type="17" value="1.20" speed="12.74"/>
    </conflict>
    <conflict begin="147.80" end="169.30" ego="sumo80" foe="av81">
        <minTTC time="158.90" position="0.83,-2.17" type="11" value="3.33" speed="2.66"/>
        <maxDRAC time="159.00" position="0.73,-4.82" type="10" value="1.03" speed="2.86"/>
        <PET time="162.22" position="0.73,-4.82" type="17" value="0.44" speed="11.20"/>
    </conflict>
    <conflict begin="154.30" end="169.30" ego="sumo88" foe="av81">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="158.30" position="-5.25,1.90" type="11" value="1.88" speed="8.73"/>
        <PET time="165.43" position="-5.25,1.90" type="17" value="1.23" speed="7.54"/>
    </conflict>
    <conflict begin="145.70" end="164.50" ego="av74" foe="sumo83">
        <minTTC time="146.50" position="0.85,-5.25" type="11" value="3.53" speed="8.28"/>
        <maxDRAC time="148.30" position="1.75,-6.18" type="10" value="3.00" speed="4.71"/>
        <PET time="156.84" position="1.75,-6.17" type="17" value="4.44" speed="8.30"/>
    </conflict>
    <conflict begin="154.60" end="173.70" ego="av86" foe="sumo87">
        <minTTC time="160.40" position="-0.10,3.65" type="11" value="3.58" speed="4.01"/>
        <maxDRAC time="159.00" position="-0.10,3.65" type="11" value="1.16" speed="7.98"/>
        <PET time="168.17" position="-0.10,3.65" type="17" value="0.42" speed="7.94"/>
    </conflict>
    <conflict begin="159.10" end="175.00" ego="sumo91" foe="av86">
        <minTTC time="169.30" position="5.25,-1.90" type="13" value="3.78" speed="1.99"/>
        <maxDRAC time="159.10" position="4.31,-0.46" type="10" value="0.98" speed="12.49"/>
        <PET time="171.19" position="5.25,-1.90" type="17" value="1.28" speed="7.91"/>
    </conflict>
    <conflict begin="164.50" end="177.90" ego="sumo95" foe="sumo91">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="168.80" position="6.15,1.75" type="11" value="0.31" speed="3.06"/>
        <PET time="173.97" position="6.15,1.75" type="17" value="1.46" speed="6.50"/>
    </conflict>
    <conflict begin="159.10" end="177.90" ego="av86" foe="sumo91">
        <minTTC time="169.30" position="5.25,-1.90" type="12" value="3.78" speed="7.02"/>
        <maxDRAC time="159.10" position="4.31,-0.46" type="11" value="0.98" speed="7.36"/>
        <PET time="171.19" position="5.25,-1.90" type="17" value="1.28" speed="8.30"/>
    </conflict>
    <conflict begin="147.80" end="167.10" ego="av81" foe="sumo80">
        <minTTC time="158.90" position="0.83,-2.17" type="10" value="3.33" speed="4.75"/>
        <maxDRAC time="159.00" position="0.73,-4.82" type="11" value="1.03" speed="4.36"/>
        <PET time="162.22" position="0.73,-4.82" type="17" value="0.44" speed="7.71"/>
    </conflict>
    <conflict begin="154.30" end="172.30" ego="av81" foe="sumo88">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="158.30" position="-5.25,1.90" type="10" value="1.88" speed="3.97"/>
        <PET time="165.43" position="-5.25,1.90" type="17" value="1.23" speed="8.29"/>
    </conflict>
    <conflict begin="164.50" end="181.60" ego="sumo91" foe="sumo95">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="168.80" position="6.15,1.75" type="10" value="0.31" speed="1.01"/>
        <PET time="173.97" position="6.15,1.75" type="17" value="1.46" speed="12.54"/>
    </conflict>
    <conflict begin="154.60" end="173.70" ego="sumo87" foe="av86">
        <minTTC time="160.40" position="-0.10,3.65" type="10" value="3.58" speed="4.36"/>
        <maxDRAC time="159.00" position="-0.10,3.65" type="10" value="1.16" speed="2.04"/>
        <PET time="168.17" position="-0.10,3.65" type="17" value="0.42" speed="10.30"/>
    </conflict>
    <conflict begin="168.80" end="184.20" ego="sumo97" foe="sumo90">
        <minTTC time="169.90" position="-4.31,0.46" type="10" value="3.67" speed="13.18"/>
        <maxDRAC time="169.70" position="-4.31,0.46" type="10" value="0.17" speed="13.10"/>
        <PET time="180.48" position="-5.25,1.87" type="17" value="1.31" speed="7.48"/>
    </conflict>
    <conflict begin="170.20" end="186.60" ego="av96" foe="sumo97">
        <minTTC time="171.20" position="-6.15,-5.25" type="11" value="5.58" speed="8.30"/>
        <maxDRAC time="171.30" position="-5.25,-4.33" type="10" value="2.35" speed="8.30"/>
        <PET time="181.46" position="-5.25,-4.33" type="17" value="1.27" speed="8.30"/>
    </conflict>
    <conflict begin="171.80" end="187.30" ego="sumo100" foe="sumo97">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="171.80" position="-5.25,2.65" type="10" value="2.40" speed="12.75"/>
        <PET time="182.82" position="-4.35,1.75" type="17" value="1.39" speed="9.23"/>
    </conflict>
    <conflict begin="172.70" end="187.30" ego="sumo101" foe="sumo97">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="172.80" position="-5.25,6.15" type="10" value="1.72" speed="15.16"/>
        <PET time="182.20" position="-4.35,5.25" type="17" value="1.29" speed="8.99"/>
    </conflict>
    <conflict begin="168.80" end="187.30" ego="sumo90" foe="sumo97">
        <minTTC time="169.90" position="-4.31,0.46" type="11" value="3.67" speed="4.29"/>
        <maxDRAC time="169.70" position="-4.31,0.46" type="11" value="0.17" speed="4.00"/>
        <PET time="180.48" position="-5.25,1.87" type="17" value="1.31" speed="11.94"/>
    </conflict>
    <conflict begin="170.20" end="186.60" ego="sumo97" foe="av96">
        <minTTC time="171.20" position="-6.15,-5.25" type="10" value="5.58" speed="12.95"/>
        <maxDRAC time="171.30" position="-5.25,-4.33" type="11" value="2.35" speed="12.50"/>
        <PET time="181.46" position="-5.25,-4.33" type="17" value="1.27" speed="8.91"/>
    </conflict>
    <conflict begin="171.80" end="188.70" ego="sumo97" foe="sumo100">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="171.80" position="-5.25,2.65" type="11" value="2.40" speed="10.25"/>
        <PET time="182.82" position="-4.35,1.75" type="17" value="1.39" speed="11.46"/>
    </conflict>
    <conflict begin="172.70" end="188.10" ego="sumo97" foe="sumo101">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="172.80" position="-5.25,6.15" type="11" value="1.72" speed="5.79"/>
        <PET time="182.20" position="-4.35,5.25" type="17" value="1.29" speed="10.34"/>
    </conflict>
    <conflict begin="176.80" end="191.40" ego="sumo103" foe="sumo92">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="176.90" position="-5.25,1.87" type="11" value="2.13" speed="15.68"/>
        <PET time="187.62" position="-5.25,1.87" type="17" value="1.23" speed="7.78"/>
    </conflict>
    <conflict begin="176.80" end="194.40" ego="sumo92" foe="sumo103">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="176.90" position="-5.25,1.87" type="10" value="2.13" speed="3.21"/>
        <PET time="187.62" position="-5.25,1.87" type="17" value="1.23" speed="12.77"/>
    </conflict>
    <conflict begin="179.20" end="199.90" ego="sumo105" foe="sumo98">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="183.30" position="0.81,-2.19" type="11" value="0.79" speed="5.74"/>
        <PET time="192.75" position="0.73,-4.82" type="17" value="1.41" speed="10.74"/>
    </conflict>
    <conflict begin="184.30" end="203.70" ego="sumo107" foe="av99">
        <minTTC time="194.20" position="0.73,-4.82" type="10" value="3.31" speed="3.87"/>
        <maxDRAC time="187.40" position="0.83,-2.17" type="11" value="0.63" speed="6.81"/>
        <PET time="196.84" position="0.73,-4.82" type="17" value="0.35" speed="9.60"/>
    </conflict>
    <conflict begin="196.50" end="203.70" ego="sumo113" foe="av99">
        <minTTC time="197.60" position="-1.75,1.12" type="13" value="2.51" speed="16.33"/>
        <maxDRAC time="197.60" position="-1.75,1.12" type="13" value="3.25" speed="16.33"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="179.20" end="196.70" ego="sumo98" foe="sumo105">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="183.30" position="0.81,-2.19" type="10" value="0.79" speed="1.76"/>
        <PET time="192.75" position="0.73,-4.82" type="17" value="1.41" speed="6.99"/>
    </conflict>
    <conflict begin="184.30" end="201.90" ego="av99" foe="sumo107">
        <minTTC time="194.20" position="0.73,-4.82" type="11" value="3.31" speed="3.25"/>
        <maxDRAC time="187.40" position="0.83,-2.17" type="10" value="0.63" speed="1.59"/>
        <PET time="196.84" position="0.73,-4.82" type="17" value="0.35" speed="8.30"/>
    </conflict>
    <conflict begin="196.60" end="209.10" ego="sumo111" foe="av110">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="198.90" position="-6.18,-5.25" type="11" value="3.31" speed="12.98"/>
        <PET time="206.36" position="-6.18,-5.25" type="17" value="2.35" speed="6.63"/>
    </conflict>
    <conflict begin="196.20" end="210.30" ego="av99" foe="sumo113">
        <minTTC time="197.60" position="-1.75,1.12" type="12" value="2.51" speed="6.77"/>
        <maxDRAC time="197.60" position="-1.75,1.12" type="12" value="3.25" speed="6.77"/>
        <PET time="204.34" position="-1.75,1.12" type="17" value="6.39" speed="8.30"/>
    </conflict>
    <conflict begin="196.60" end="210.90" ego="sumo111" foe="sumo113">
        <minTTC time="197.70" position="-2.65,-5.25" type="11" value="3.15" speed="13.65"/>
        <maxDRAC time="197.80" position="-1.75,-4.35" type="10" value="2.55" speed="13.58"/>
        <PET time="207.09" position="-2.65,-5.25" type="17" value="1.24" speed="7.67"/>
    </conflict>
    <conflict begin="196.60" end="214.00" ego="sumo113" foe="sumo111">
        <minTTC time="197.70" position="-2.65,-5.25" type="10" value="3.15" speed="16.35"/>
        <maxDRAC time="197.80" position="-1.75,-4.35" type="11" value="2.55" speed="15.98"/>
        <PET time="207.09" position="-2.65,-5.25" type="17" value="1.24" speed="14.32"/>
    </conflict>
    <conflict begin="201.40" end="214.00" ego="av112" foe="sumo111">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="205.80" position="5.25,-6.15" type="11" value="1.57" speed="7.98"/>
        <PET time="209.05" position="5.25,-6.15" type="17" value="0.09" speed="8.30"/>
    </conflict>
    <conflict begin="201.40" end="216.20" ego="sumo111" foe="av112">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="205.80" position="5.25,-6.15" type="10" value="1.57" speed="2.87"/>
        <PET time="209.05" position="5.25,-6.15" type="17" value="0.09" speed="11.15"/>
    </conflict>
    <conflict begin="196.60" end="214.00" ego="av110" foe="sumo111">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="198.90" position="-6.18,-5.25" type="10" value="3.31" speed="8.30"/>
        <PET time="206.36" position="-6.18,-5.25" type="17" value="2.35" speed="8.30"/>
    </conflict>
    <conflict begin="208.80" end="223.30" ego="sumo120" foe="sumo117">
        <minTTC time="209.80" position="5.25,4.35" type="10" value="3.96" speed="13.97"/>
        <maxDRAC time="210.90" position="6.15,5.25" type="11" value="3.68" speed="13.63"/>
        <PET time="219.73" position="6.15,5.25" type="17" value="1.45" speed="6.48"/>
    </conflict>
    <conflict begin="213.10" end="224.20" ego="sumo122" foe="av115">
        <minTTC time="214.90" position="-0.25,-3.03" type="10" value="2.70" speed="14.22"/>
        <maxDRAC time="215.20" position="-1.75,1.12" type="11" value="3.03" speed="13.47"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="212.60" end="224.20" ego="av118" foe="av115">
        <minTTC time="217.10" position="-5.25,1.90" type="11" value="2.59" speed="8.30"/>
        <maxDRAC time="217.80" position="-4.28,0.45" type="10" value="6.50" speed="8.10"/>
        <PET time="223.28" position="-5.25,1.90" type="17" value="4.25" speed="8.13"/>
    </conflict>
    <conflict begin="209.80" end="227.40" ego="sumo120" foe="sumo119">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="211.00" position="6.15,5.25" type="11" value="3.36" speed="13.20"/>
        <PET time="222.32" position="5.25,4.35" type="17" value="1.29" speed="10.39"/>
    </conflict>
    <conflict begin="213.10" end="227.40" ego="sumo122" foe="sumo120">
        <minTTC time="215.10" position="-0.85,5.25" type="10" value="656.92" speed="13.88"/>
        <maxDRAC time="213.10" position="-0.85,5.25" type="10" value="0.41" speed="14.23"/>
        <PET time="223.46" position="-1.75,6.15" type="17" value="1.47" speed="6.47"/>
    </conflict>
    <conflict begin="212.60" end="227.40" ego="av118" foe="sumo120">
        <minTTC time="217.90" position="-4.32,5.25" type="10" value="20.01" speed="7.68"/>
        <maxDRAC time="212.60" position="-4.32,5.25" type="10" value="0.94" speed="8.30"/>
        <PET time="222.48" position="-5.25,6.15" type="17" value="0.08" speed="7.08"/>
    </conflict>
    <conflict begin="208.80" end="227.40" ego="sumo117" foe="sumo120">
        <minTTC time="209.80" position="5.25,4.35" type="11" value="3.96" speed="11.48"/>
        <maxDRAC time="210.90" position="6.15,5.25" type="10" value="3.68" speed="11.47"/>
        <PET time="219.73" position="6.15,5.25" type="17" value="1.45" speed="11.44"/>
    </conflict>
    <conflict begin="209.80" end="227.40" ego="sumo119" foe="sumo120">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="211.00" position="6.15,5.25" type="10" value="3.36" speed="11.41"/>
        <PET time="222.32" position="5.25,4.35" type="17" value="1.29" speed="9.01"/>
    </conflict>
    <conflict begin="213.90" end="231.10" ego="sumo123" foe="sumo122">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="215.10" position="-1.75,1.10" type="10" value="3.02" speed="10.07"/>
        <PET time="227.06" position="-0.25,-3.03" type="17" value="1.61" speed="7.69"/>
    </conflict>
    <conflict begin="216.60" end="231.20" ego="sumo119" foe="av121">
        <minTTC time="221.70" position="6.15,5.25" type="10" value="1.74" speed="6.26"/>
        <maxDRAC time="220.90" position="6.15,5.25" type="10" value="1.24" speed="4.69"/>
        <PET time="223.82" position="6.15,5.25" type="17" value="0.68" speed="12.02"/>
    </conflict>
    <conflict begin="212.60" end="230.00" ego="sumo120" foe="av118">
        <minTTC time="217.90" position="-4.32,5.25" type="11" value="20.01" speed="0.74"/>
        <maxDRAC time="212.60" position="-4.32,5.25" type="11" value="0.94" speed="6.06"/>
        <PET time="222.48" position="-5.25,6.15" type="17" value="0.08" speed="11.15"/>
    </conflict>
    <conflict begin="213.10" end="231.10" ego="sumo120" foe="sumo122">
        <minTTC time="215.10" position="-0.85,5.25" type="11" value="656.92" speed="0.02"/>
        <maxDRAC time="213.10" position="-0.85,5.25" type="11" value="0.41" speed="3.81"/>
        <PET time="223.46" position="-1.75,6.15" type="17" value="1.47" speed="13.39"/>
    </conflict>
    <conflict begin="212.60" end="230.00" ego="av115" foe="av118">
        <minTTC time="217.10" position="-5.25,1.90" type="10" value="2.59" speed="8.01"/>
        <maxDRAC time="217.80" position="-4.28,0.45" type="11" value="6.50" speed="7.29"/>
        <PET time="223.28" position="-5.25,1.90" type="17" value="4.25" speed="8.30"/>
    </conflict>
    <conflict begin="213.10" end="230.70" ego="av115" foe="sumo122">
        <minTTC time="214.90" position="-0.25,-3.03" type="11" value="2.70" speed="8.29"/>
        <maxDRAC time="215.20" position="-1.75,1.12" type="10" value="3.03" speed="8.04"/>
        <PET time="224.45" position="-1.75,1.12" type="17" value="6.06" speed="8.30"/>
    </conflict>
    <conflict begin="216.60" end="228.20" ego="av121" foe="sumo119">
        <minTTC time="221.70" position="6.15,5.25" type="11" value="1.74" speed="7.50"/>
        <maxDRAC time="220.90" position="6.15,5.25" type="11" value="1.24" speed="7.81"/>
        <PET time="223.82" position="6.15,5.25" type="17" value="0.68" speed="6.55"/>
    </conflict>
    <conflict begin="216.60" end="225.80" ego="av121" foe="sumo122">
        <minTTC time="224.20" position="-0.85,5.25" type="13" value="0.60" speed="7.22"/>
        <maxDRAC time="216.60" position="-1.75,6.18" type="10" value="1.46" speed="8.30"/>
        <PET time="224.84" position="-0.85,5.25" type="17" value="0.10" speed="8.16"/>
    </conflict>
    <conflict begin="213.90" end="233.80" ego="sumo122" foe="sumo123">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="215.10" position="-1.75,1.10" type="11" value="3.02" speed="13.88"/>
        <PET time="227.06" position="-0.25,-3.03" type="17" value="1.61" speed="12.94"/>
    </conflict>
    <conflict begin="216.60" end="225.80" ego="sumo122" foe="av121">
        <minTTC time="224.20" position="-0.85,5.25" type="12" value="0.60" speed="5.36"/>
        <maxDRAC time="216.60" position="-1.75,6.18" type="11" value="1.46" speed="7.22"/>
        <PET time="224.84" position="-0.85,5.25" type="17" value="0.10" speed="8.43"/>
    </conflict>
    <conflict begin="221.00" end="233.90" ego="av124" foe="av126">
        <minTTC time="224.90" position="6.27,1.12" type="10" value="2.68" speed="8.30"/>
        <maxDRAC time="224.90" position="6.27,1.12" type="10" value="1.00" speed="8.30"/>
        <PET time="229.31" position="6.27,1.12" type="17" value="1.05" speed="8.30"/>
    </conflict>
    <conflict begin="221.00" end="233.90" ego="av126" foe="av124">
        <minTTC time="224.90" position="6.27,1.12" type="11" value="2.68" speed="8.28"/>
        <maxDRAC time="224.90" position="6.27,1.12" type="11" value="1.00" speed="8.28"/>
        <PET time="229.31" position="6.27,1.12" type="17" value="1.05" speed="4.87"/>
    </conflict>
    <conflict begin="220.60" end="235.60" ego="sumo123" foe="av125">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="225.40" position="-5.25,1.87" type="10" value="1.32" speed="2.13"/>
        <PET time="229.04" position="-5.25,1.87" type="17" value="0.28" speed="10.93"/>
    </conflict>
    <conflict begin="229.80" end="242.70" ego="av131" foe="sumo132">
        <minTTC time="234.70" position="5.25,0.85" type="11" value="2.52" speed="8.30"/>
        <maxDRAC time="230.10" position="6.18,1.75" type="10" value="2.08" speed="8.30"/>
        <PET time="237.22" position="5.25,0.85" type="17" value="0.81" speed="8.30"/>
    </conflict>
    <conflict begin="233.00" end="245.70" ego="av133" foe="sumo135">
        <minTTC time="238.20" position="-0.25,-3.03" type="11" value="2.15" speed="7.17"/>
        <maxDRAC time="234.40" position="-1.75,1.12" type="10" value="1.53" speed="8.30"/>
        <PET time="240.69" position="-0.25,-3.03" type="17" value="0.64" speed="7.41"/>
    </conflict>
    <conflict begin="220.60" end="233.80" ego="av125" foe="sumo123">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="225.40" position="-5.25,1.87" type="11" value="1.32" speed="7.98"/>
        <PET time="229.04" position="-5.25,1.87" type="17" value="0.28" speed="8.30"/>
    </conflict>
    <conflict begin="227.00" end="240.90" ego="av130" foe="sumo129">
        <minTTC time="233.00" position="-0.85,5.25" type="11" value="1.52" speed="8.13"/>
        <maxDRAC time="232.90" position="-0.85,5.25" type="11" value="1.67" speed="8.11"/>
        <PET time="234.97" position="-0.85,5.25" type="17" value="0.61" speed="8.28"/>
    </conflict>
    <conflict begin="229.80" end="242.70" ego="sumo132" foe="av131">
        <minTTC time="234.70" position="5.25,0.85" type="10" value="2.52" speed="3.40"/>
        <maxDRAC time="230.10" position="6.18,1.75" type="11" value="2.08" speed="10.25"/>
        <PET time="237.22" position="5.25,0.85" type="17" value="0.81" speed="9.71"/>
    </conflict>
    <conflict begin="237.40" end="249.80" ego="av136" foe="sumo137">
        <minTTC time="242.70" position="-2.65,-5.25" type="11" value="2.12" speed="6.94"/>
        <maxDRAC time="242.60" position="-2.65,-5.25" type="11" value="1.35" speed="7.15"/>
        <PET time="244.86" position="-2.65,-5.25" type="17" value="0.12" speed="8.30"/>
    </conflict>
    <conflict begin="227.00" end="241.30" ego="sumo129" foe="av130">
        <minTTC time="233.00" position="-0.85,5.25" type="10" value="1.52" speed="3.95"/>
        <maxDRAC time="232.90" position="-0.85,5.25" type="10" value="1.67" speed="3.69"/>
        <PET time="234.97" position="-0.85,5.25" type="17" value="0.61" speed="7.30"/>
    </conflict>
    <conflict begin="237.40" end="251.60" ego="sumo137" foe="av136">
        <minTTC time="242.70" position="-2.65,-5.25" type="10" value="2.12" speed="5.34"/>
        <maxDRAC time="242.60" position="-2.65,-5.25" type="10" value="1.35" speed="5.15"/>
        <PET time="244.86" position="-2.65,-5.25" type="17" value="0.12" speed="10.97"/>
    </conflict>
    <conflict begin="230.00" end="245.70" ego="av130" foe="sumo135">
        <minTTC time="234.30" position="-1.75,6.18" type="10" value="1.46" speed="5.97"/>
        <maxDRAC time="233.20" position="-0.85,5.25" type="11" value="2.29" speed="7.23"/>
        <PET time="238.16" position="-1.75,6.18" type="17" value="2.40" speed="8.30"/>
    </conflict>
    <conflict begin="230.00" end="241.30" ego="sumo135" foe="av130">
        <minTTC time="234.30" position="-1.75,6.18" type="11" value="1.46" speed="7.79"/>
        <maxDRAC time="233.20" position="-0.85,5.25" type="10" value="2.29" speed="8.07"/>
        <PET time="238.16" position="-1.75,6.18" type="17" value="2.40" speed="6.78"/>
    </conflict>
    <conflict begin="233.00" end="247.30" ego="sumo135" foe="av133">
        <minTTC time="238.20" position="-0.25,-3.03" type="10" value="2.15" speed="4.42"/>
        <maxDRAC time="234.40" position="-1.75,1.12" type="11" value="1.53" speed="7.34"/>
        <PET time="240.69" position="-0.25,-3.03" type="17" value="0.64" speed="11.05"/>
    </conflict>
    <conflict begin="235.10" end="252.40" ego="sumo138" foe="av134">
        <minTTC time="237.60" position="5.25,4.32" type="11" value="2.64" speed="11.89"/>
        <maxDRAC time="238.20" position="5.25,4.32" type="11" value="1.81" speed="9.51"/>
        <PET time="244.88" position="6.15,5.25" type="17" value="0.03" speed="11.53"/>
    </conflict>
    <conflict begin="242.20" end="257.50" ego="av139" foe="sumo142">
        <minTTC time="249.30" position="-5.25,-0.85" type="11" value="1.78" speed="4.36"/>
        <maxDRAC time="246.20" position="-6.18,-1.75" type="10" value="1.95" speed="5.36"/>
        <PET time="251.60" position="-5.25,-0.85" type="17" value="0.48" speed="7.95"/>
    </conflict>
    <conflict begin="235.10" end="249.90" ego="av134" foe="sumo138">
        <minTTC time="237.60" position="5.25,4.32" type="10" value="2.64" speed="8.29"/>
        <maxDRAC time="238.20" position="5.25,4.32" type="10" value="1.81" speed="8.10"/>
        <PET time="244.88" position="6.15,5.25" type="17" value="0.03" speed="7.08"/>
    </conflict>
    <conflict begin="246.80" end="259.50" ego="sumo145" foe="av143">
        <minTTC time="248.40" position="5.25,0.85" type="10" value="4.82" speed="14.96"/>
        <maxDRAC time="248.50" position="6.18,1.75" type="11" value="3.45" speed="14.51"/>
        <PET time="255.62" position="6.18,1.75" type="17" value="1.64" speed="6.13"/>
    </conflict>
    <conflict begin="242.20" end="257.50" ego="sumo142" foe="av139">
        <minTTC time="249.30" position="-5.25,-0.85" type="10" value="1.78" speed="3.11"/>
        <maxDRAC time="246.20" position="-6.18,-1.75" type="11" value="1.95" speed="7.32"/>
        <PET time="251.60" position="-5.25,-0.85" type="17" value="0.48" speed="9.37"/>
    </conflict>
    <conflict begin="245.80" end="259.50" ego="sumo142" foe="av143">
        <minTTC time="250.80" position="5.25,-2.65" type="10" value="2.00" speed="6.13"/>
        <maxDRAC time="245.80" position="4.32,-1.75" type="11" value="1.54" speed="9.08"/>
        <PET time="252.80" position="5.25,-2.65" type="17" value="0.37" speed="11.61"/>
    </conflict>
    <conflict begin="249.40" end="263.10" ego="av144" foe="sumo146">
        <minTTC time="249.50" position="-0.18,-5.25" type="11" value="7.20" speed="8.30"/>
        <maxDRAC time="249.60" position="1.12,-6.27" type="10" value="2.69" speed="8.30"/>
        <PET time="258.86" position="1.12,-6.27" type="17" value="1.41" speed="8.30"/>
    </conflict>
    <conflict begin="245.80" end="257.50" ego="av143" foe="sumo142">
        <minTTC time="250.80" position="5.25,-2.65" type="11" value="2.00" speed="8.30"/>
        <maxDRAC time="245.80" position="4.32,-1.75" type="10" value="1.54" speed="8.30"/>
        <PET time="252.80" position="5.25,-2.65" type="17" value="0.37" speed="8.30"/>
    </conflict>
    <conflict begin="249.40" end="263.10" ego="sumo146" foe="av144">
        <minTTC time="249.50" position="-0.18,-5.25" type="10" value="7.20" speed="14.23"/>
        <maxDRAC time="249.60" position="1.12,-6.27" type="11" value="2.69" speed="13.79"/>
        <PET time="258.86" position="1.12,-6.27" type="17" value="1.41" speed="6.73"/>
    </conflict>
    <conflict begin="249.30" end="266.10" ego="sumo148" foe="sumo147">
        <minTTC time="250.00" position="5.25,-1.87" type="11" value="4.75" speed="10.65"/>
        <maxDRAC time="251.90" position="4.31,-0.46" type="10" value="2.38" speed="9.60"/>
        <PET time="262.40" position="5.25,-1.87" type="17" value="1.31" speed="7.77"/>
    </conflict>
    <conflict begin="249.20" end="261.10" ego="sumo147" foe="av141">
        <minTTC time="254.90" position="-0.73,4.85" type="13" value="135.16" speed="0.05"/>
        <maxDRAC time="251.80" position="-0.73,4.85" type="11" value="3.20" speed="12.09"/>
        <PET time="258.92" position="-0.73,4.85" type="17" value="3.29" speed="6.85"/>
    </conflict>
    <conflict begin="249.30" end="269.20" ego="sumo147" foe="sumo148">
        <minTTC time="250.00" position="5.25,-1.87" type="10" value="4.75" speed="12.72"/>
        <maxDRAC time="251.90" position="4.31,-0.46" type="11" value="2.38" speed="11.64"/>
        <PET time="262.40" position="5.25,-1.87" type="17" value="1.31" speed="12.71"/>
    </conflict>
    <conflict begin="246.80" end="263.50" ego="av143" foe="sumo145">
        <minTTC time="248.40" position="5.25,0.85" type="11" value="4.82" speed="8.30"/>
        <maxDRAC time="248.50" position="6.18,1.75" type="10" value="3.45" speed="8.30"/>
        <PET time="255.62" position="6.18,1.75" type="17" value="1.64" speed="8.30"/>
    </conflict>
    <conflict begin="249.20" end="266.10" ego="av141" foe="sumo147">
        <minTTC time="254.90" position="-0.73,4.85" type="12" value="135.16" speed="7.29"/>
        <maxDRAC time="251.80" position="-0.73,4.85" type="10" value="3.20" speed="5.23"/>
        <PET time="258.92" position="-0.73,4.85" type="17" value="3.29" speed="8.30"/>
    </conflict>
    <conflict begin="258.20" end="274.10" ego="av152" foe="sumo150">
        <minTTC time="266.20" position="-4.82,-0.73" type="11" value="4.16" speed="1.36"/>
        <maxDRAC time="263.00" position="-4.82,-0.73" type="11" value="1.61" speed="7.52"/>
        <PET time="269.45" position="-4.82,-0.73" type="17" value="0.72" speed="7.19"/>
    </conflict>
    <conflict begin="261.40" end="275.10" ego="av154" foe="av153">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <PET time="268.88" position="5.25,4.32" type="17" value="0.14" speed="8.30"/>
    </conflict>
    <conflict begin="263.80" end="275.10" ego="av156" foe="av154">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <PET time="271.25" position="-5.25,6.18" type="17" value="1.25" speed="4.59"/>
    </conflict>
    <conflict begin="258.20" end="276.80" ego="sumo150" foe="av152">
        <minTTC time="266.20" position="-4.82,-0.73" type="10" value="4.16" speed="3.39"/>
        <maxDRAC time="263.00" position="-4.82,-0.73" type="10" value="1.61" speed="3.83"/>
        <PET time="269.45" position="-4.82,-0.73" type="17" value="0.72" speed="12.30"/>
    </conflict>
    <conflict begin="261.00" end="275.10" ego="sumo151" foe="av153">
        <minTTC time="266.60" position="5.25,-1.87" type="10" value="1.49" speed="6.37"/>
        <maxDRAC time="265.70" position="5.25,-1.87" type="10" value="1.30" speed="4.54"/>
        <PET time="268.09" position="5.25,-1.87" type="17" value="0.25" speed="11.26"/>
    </conflict>
    <conflict begin="268.30" end="276.80" ego="sumo160" foe="av152">
        <minTTC time="270.10" position="-1.75,3.62" type="13" value="2.17" speed="14.33"/>
        <maxDRAC time="270.10" position="-1.75,3.62" type="13" value="3.30" speed="14.33"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="263.80" end="278.80" ego="av156" foe="sumo157">
        <minTTC time="267.50" position="-5.25,1.87" type="11" value="3.39" speed="8.30"/>
        <maxDRAC time="270.10" position="-5.25,1.87" type="11" value="0.95" speed="6.36"/>
        <PET time="274.17" position="-5.25,1.87" type="17" value="0.43" speed="6.84"/>
    </conflict>
    <conflict begin="269.30" end="281.50" ego="sumo159" foe="av158">
        <minTTC time="272.70" position="5.25,-0.18" type="10" value="2.76" speed="10.72"/>
        <maxDRAC time="272.80" position="6.27,1.12" type="11" value="3.25" speed="10.30"/>
        <PET time="278.24" position="6.27,1.12" type="17" value="2.38" speed="6.78"/>
    </conflict>
    <conflict begin="263.80" end="281.30" ego="sumo157" foe="av156">
        <minTTC time="267.50" position="-5.25,1.87" type="10" value="3.39" speed="4.89"/>
        <maxDRAC time="270.10" position="-5.25,1.87" type="10" value="0.95" speed="1.63"/>
        <PET time="274.17" position="-5.25,1.87" type="17" value="0.43" speed="12.36"/>
    </conflict>
    <conflict begin="263.80" end="281.30" ego="av154" foe="av156">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <PET time="271.25" position="-5.25,6.18" type="17" value="1.25" speed="8.30"/>
    </conflict>
    <conflict begin="261.00" end="272.90" ego="av153" foe="sumo151">
        <minTTC time="266.60" position="5.25,-1.87" type="11" value="1.49" speed="8.30"/>
        <maxDRAC time="265.70" position="5.25,-1.87" type="11" value="1.30" speed="8.30"/>
        <PET time="268.09" position="5.25,-1.87" type="17" value="0.25" speed="6.43"/>
    </conflict>
    <conflict begin="261.40" end="275.10" ego="av153" foe="av154">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <PET time="268.88" position="5.25,4.32" type="17" value="0.14" speed="6.43"/>
    </conflict>
    <conflict begin="273.00" end="288.70" ego="sumo162" foe="sumo163">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="273.50" position="-2.65,-5.25" type="10" value="3.31" speed="12.82"/>
        <PET time="284.41" position="-1.75,-4.35" type="17" value="1.63" speed="9.37"/>
    </conflict>
    <conflict begin="268.00" end="282.90" ego="av152" foe="sumo160">
        <minTTC time="270.10" position="-1.75,3.62" type="12" value="2.17" speed="4.28"/>
        <maxDRAC time="270.10" position="-1.75,3.62" type="12" value="3.30" speed="4.28"/>
        <PET time="275.92" position="-1.75,3.62" type="17" value="5.06" speed="8.30"/>
    </conflict>
    <conflict begin="269.30" end="281.50" ego="av158" foe="sumo159">
        <minTTC time="272.70" position="5.25,-0.18" type="11" value="2.76" speed="7.08"/>
        <maxDRAC time="272.80" position="6.27,1.12" type="10" value="3.25" speed="7.25"/>
        <PET time="278.24" position="6.27,1.12" type="17" value="2.38" speed="8.30"/>
    </conflict>
    <conflict begin="274.10" end="290.20" ego="sumo168" foe="sumo162">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="275.80" position="-3.65,-0.10" type="11" value="3.46" speed="14.50"/>
        <PET time="286.52" position="-3.65,-0.10" type="17" value="2.26" speed="7.32"/>
    </conflict>
    <conflict begin="271.80" end="281.30" ego="sumo163" foe="av156">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="274.30" position="-6.18,-5.25" type="11" value="3.38" speed="11.11"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="271.80" end="285.70" ego="sumo163" foe="sumo159">
        <minTTC time="272.60" position="-1.87,-5.25" type="11" value="2.99" speed="15.57"/>
        <maxDRAC time="272.90" position="-0.46,-4.31" type="10" value="1.75" speed="15.51"/>
        <PET time="281.87" position="-1.87,-5.25" type="17" value="1.20" speed="7.62"/>
    </conflict>
    <conflict begin="273.00" end="288.70" ego="sumo163" foe="sumo162">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="273.50" position="-2.65,-5.25" type="11" value="3.31" speed="14.69"/>
        <PET time="284.41" position="-1.75,-4.35" type="17" value="1.63" speed="12.17"/>
    </conflict>
    <conflict begin="271.50" end="287.90" ego="av156" foe="sumo163">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="274.30" position="-6.18,-5.25" type="10" value="3.38" speed="3.38"/>
        <PET time="281.02" position="-6.18,-5.25" type="17" value="4.77" speed="8.30"/>
    </conflict>
    <conflict begin="271.80" end="288.70" ego="sumo159" foe="sumo163">
        <minTTC time="272.60" position="-1.87,-5.25" type="10" value="2.99" speed="11.01"/>
        <maxDRAC time="272.90" position="-0.46,-4.31" type="11" value="1.75" speed="9.85"/>
        <PET time="281.87" position="-1.87,-5.25" type="17" value="1.20" speed="11.06"/>
    </conflict>
    <conflict begin="274.10" end="293.40" ego="sumo162" foe="sumo168">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="275.80" position="-3.65,-0.10" type="10" value="3.46" speed="9.59"/>
        <PET time="286.52" position="-3.65,-0.10" type="17" value="2.26" speed="12.82"/>
    </conflict>
    <conflict begin="275.00" end="301.30" ego="sumo164" foe="sumo169">
        <minTTC time="275.10" position="-0.46,-4.31" type="11" value="4.01" speed="12.53"/>
        <maxDRAC time="275.20" position="-1.87,-5.25" type="10" value="2.07" speed="12.39"/>
        <PET time="294.55" position="-1.87,-5.25" type="17" value="1.23" speed="12.53"/>
    </conflict>
    <conflict begin="285.80" end="301.30" ego="av175" foe="sumo169">
        <minTTC time="292.30" position="-6.17,-5.25" type="10" value="3.06" speed="7.68"/>
        <maxDRAC time="292.40" position="-5.25,-4.35" type="11" value="1.53" speed="7.08"/>
        <PET time="295.06" position="-5.25,-4.35" type="17" value="0.10" speed="8.27"/>
    </conflict>
    <conflict begin="284.60" end="306.10" ego="sumo179" foe="av172">
        <minTTC time="297.70" position="5.25,4.35" type="10" value="389.41" speed="0.02"/>
        <maxDRAC time="284.70" position="6.17,1.75" type="11" value="1.18" speed="12.56"/>
        <PET time="302.50" position="6.18,5.25" type="17" value="1.50" speed="6.44"/>
    </conflict>
    <conflict begin="275.00" end="298.40" ego="sumo169" foe="sumo164">
        <minTTC time="275.10" position="-0.46,-4.31" type="10" value="4.01" speed="15.62"/>
        <maxDRAC time="275.20" position="-1.87,-5.25" type="11" value="2.07" speed="15.19"/>
        <PET time="294.55" position="-1.87,-5.25" type="17" value="1.23" speed="7.74"/>
    </conflict>
    <conflict begin="286.60" end="304.30" ego="sumo174" foe="av176">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="292.70" position="-0.85,5.25" type="10" value="0.07" speed="0.12"/>
        <PET time="297.91" position="-0.85,5.25" type="17" value="1.38" speed="11.01"/>
    </conflict>
    <conflict begin="284.60" end="306.10" ego="sumo169" foe="av172">
        <minTTC time="293.10" position="4.32,-5.25" type="11" value="4.42" speed="2.86"/>
        <maxDRAC time="293.20" position="5.25,-6.15" type="10" value="1.71" speed="3.06"/>
        <PET time="296.51" position="5.25,-6.15" type="17" value="0.21" speed="9.81"/>
    </conflict>
    <conflict begin="285.80" end="301.00" ego="sumo169" foe="av175">
        <minTTC time="292.30" position="-6.17,-5.25" type="11" value="3.06" speed="1.24"/>
        <maxDRAC time="292.40" position="-5.25,-4.35" type="10" value="1.53" speed="1.42"/>
        <PET time="295.06" position="-5.25,-4.35" type="17" value="0.10" speed="8.40"/>
    </conflict>
    <conflict begin="286.60" end="304.30" ego="sumo177" foe="av176">
        <minTTC time="289.10" position="2.65,5.25" type="10" value="4.50" speed="5.38"/>
        <maxDRAC time="289.20" position="1.75,4.32" type="11" value="0.63" speed="5.16"/>
        <PET time="299.58" position="1.75,4.32" type="17" value="1.25" speed="8.80"/>
    </conflict>
    <conflict begin="287.40" end="310.20" ego="sumo181" foe="sumo179">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="289.50" position="-1.75,2.65" type="11" value="0.87" speed="8.96"/>
        <PET time="306.21" position="-1.75,6.15" type="17" value="1.46" speed="6.48"/>
    </conflict>
    <conflict begin="287.40" end="313.80" ego="sumo179" foe="sumo181">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="289.50" position="-1.75,2.65" type="10" value="0.87" speed="1.69"/>
        <PET time="306.21" position="-1.75,6.15" type="17" value="1.46" speed="9.25"/>
    </conflict>
    <conflict begin="286.60" end="302.90" ego="av176" foe="sumo174">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="292.70" position="-0.85,5.25" type="11" value="0.07" speed="3.47"/>
        <PET time="297.91" position="-0.85,5.25" type="17" value="1.38" speed="7.86"/>
    </conflict>
    <conflict begin="286.60" end="304.30" ego="av176" foe="sumo177">
        <minTTC time="289.10" position="2.65,5.25" type="11" value="4.50" speed="8.30"/>
        <maxDRAC time="289.20" position="1.75,4.32" type="10" value="0.63" speed="8.30"/>
        <PET time="299.58" position="1.75,4.32" type="17" value="1.25" speed="8.30"/>
    </conflict>
    <conflict begin="303.00" end="316.40" ego="av184" foe="sumo182">
        <minTTC time="308.50" position="-5.25,0.18" type="11" value="2.19" speed="7.04"/>
        <maxDRAC time="308.40" position="-5.25,0.18" type="11" value="1.12" speed="7.18"/>
        <PET time="310.66" position="-5.25,0.18" type="17" value="0.47" speed="8.30"/>
    </conflict>
    <conflict begin="306.70" end="317.10" ego="sumo192" foe="av184">
        <minTTC time="307.80" position="-5.25,-4.35" type="10" value="3.07" speed="13.55"/>
        <maxDRAC time="309.00" position="-6.18,-5.25" type="11" value="3.63" speed="13.10"/>
        <PET time="314.02" position="-6.17,-5.25" type="17" value="2.06" speed="1.88"/>
    </conflict>
    <conflict begin="284.60" end="301.30" ego="av172" foe="sumo169">
        <minTTC time="293.10" position="4.32,-5.25" type="10" value="4.42" speed="7.78"/>
        <maxDRAC time="293.20" position="5.25,-6.15" type="11" value="1.71" speed="7.20"/>
        <PET time="296.51" position="5.25,-6.15" type="17" value="0.21" speed="4.65"/>
    </conflict>
    <conflict begin="284.60" end="310.20" ego="av172" foe="sumo179">
        <minTTC time="297.70" position="5.25,4.35" type="11" value="389.41" speed="0.02"/>
        <maxDRAC time="284.70" position="6.17,1.75" type="10" value="1.18" speed="3.92"/>
        <PET time="302.50" position="6.18,5.25" type="17" value="1.50" speed="8.30"/>
    </conflict>
    <conflict begin="303.00" end="317.10" ego="sumo182" foe="av184">
        <minTTC time="308.50" position="-5.25,0.18" type="10" value="2.19" speed="3.22"/>
        <maxDRAC time="308.40" position="-5.25,0.18" type="10" value="1.12" speed="3.01"/>
        <PET time="310.66" position="-5.25,0.18" type="17" value="0.47" speed="8.87"/>
    </conflict>
    <conflict begin="306.70" end="323.60" ego="av184" foe="sumo192">
        <minTTC time="307.80" position="-5.25,-4.35" type="11" value="3.07" speed="8.23"/>
        <maxDRAC time="309.00" position="-6.18,-5.25" type="10" value="3.63" speed="6.47"/>
        <PET time="314.02" position="-6.17,-5.25" type="17" value="2.06" speed="8.30"/>
    </conflict>
    <conflict begin="316.40" end="330.70" ego="sumo186" foe="av193">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <PET time="326.10" position="-4.28,0.45" type="17" value="1.25" speed="8.07"/>
    </conflict>
    <conflict begin="319.40" end="334.20" ego="sumo186" foe="av194">
        <minTTC time="326.20" position="-5.25,1.87" type="12" value="0.88" speed="6.36"/>
        <maxDRAC time="326.10" position="-5.25,1.87" type="10" value="2.03" speed="6.13"/>
        <PET time="327.41" position="-5.25,1.87" type="17" value="0.35" speed="10.52"/>
    </conflict>
    <conflict begin="327.10" end="339.50" ego="sumo201" foe="av198">
        <minTTC time="329.70" position="5.25,0.85" type="10" value="3.52" speed="11.49"/>
        <maxDRAC time="329.80" position="6.18,1.75" type="11" value="3.22" speed="11.04"/>
        <PET time="335.74" position="6.17,1.75" type="17" value="1.76" speed="6.25"/>
    </conflict>
    <conflict begin="325.80" end="339.50" ego="av196" foe="av198">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="327.40" position="4.28,-0.45" type="11" value="1.38" speed="8.10"/>
        <PET time="334.75" position="4.28,-0.45" type="17" value="1.10" speed="8.26"/>
    </conflict>
    <conflict begin="320.00" end="334.20" ego="sumo197" foe="av194">
        <minTTC time="326.60" position="-4.32,1.75" type="11" value="2.59" speed="4.19"/>
        <maxDRAC time="321.50" position="-4.33,1.75" type="11" value="2.45" speed="13.01"/>
        <PET time="329.44" position="-4.32,1.75" type="17" value="1.21" speed="6.75"/>
    </conflict>
    <conflict begin="317.00" end="332.10" ego="av193" foe="sumo186">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <PET time="326.10" position="-4.28,0.45" type="17" value="1.25" speed="8.30"/>
    </conflict>
    <conflict begin="320.00" end="334.40" ego="av194" foe="av195">
        <minTTC time="326.60" position="-4.32,5.25" type="10" value="1.45" speed="5.96"/>
        <maxDRAC time="326.40" position="-4.32,5.25" type="10" value="2.39" speed="7.22"/>
        <PET time="328.21" position="-4.32,5.25" type="17" value="0.48" speed="7.99"/>
    </conflict>
    <conflict begin="320.00" end="332.10" ego="av194" foe="sumo186">
        <minTTC time="326.20" position="-5.25,1.87" type="13" value="0.88" speed="8.19"/>
        <maxDRAC time="326.10" position="-5.25,1.87" type="11" value="2.03" speed="8.30"/>
        <PET time="327.41" position="-5.25,1.87" type="17" value="0.35" speed="7.78"/>
    </conflict>
    <conflict begin="320.00" end="335.70" ego="av194" foe="sumo197">
        <minTTC time="326.60" position="-4.32,1.75" type="10" value="2.59" speed="5.96"/>
        <maxDRAC time="321.50" position="-4.33,1.75" type="10" value="2.45" speed="8.30"/>
        <PET time="329.44" position="-4.32,1.75" type="17" value="1.21" speed="8.30"/>
    </conflict>
    <conflict begin="325.80" end="340.60" ego="av198" foe="av196">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="327.40" position="4.28,-0.45" type="10" value="1.38" speed="8.30"/>
        <PET time="334.75" position="4.28,-0.45" type="17" value="1.10" speed="8.30"/>
    </conflict>
    <conflict begin="327.10" end="343.50" ego="av198" foe="sumo201">
        <minTTC time="329.70" position="5.25,0.85" type="11" value="3.52" speed="8.30"/>
        <maxDRAC time="329.80" position="6.18,1.75" type="10" value="3.22" speed="8.30"/>
        <PET time="335.74" position="6.17,1.75" type="17" value="1.76" speed="8.30"/>
    </conflict>
    <conflict begin="320.00" end="334.20" ego="av195" foe="av194">
        <minTTC time="326.60" position="-4.32,5.25" type="11" value="1.45" speed="6.34"/>
        <maxDRAC time="326.40" position="-4.32,5.25" type="11" value="2.39" speed="7.08"/>
        <PET time="328.21" position="-4.32,5.25" type="17" value="0.48" speed="7.06"/>
    </conflict>
    <conflict begin="340.60" end="357.70" ego="sumo208" foe="av207">
        <minTTC time="346.50" position="1.75,-1.12" type="11" value="6.28" speed="1.50"/>
        <maxDRAC time="343.00" position="1.75,-1.12" type="11" value="2.94" speed="12.90"/>
        <PET time="350.84" position="0.25,3.03" type="17" value="1.07" speed="12.41"/>
    </conflict>
    <conflict begin="340.60" end="355.40" ego="av207" foe="sumo208">
        <minTTC time="346.50" position="1.75,-1.12" type="10" value="6.28" speed="5.28"/>
        <maxDRAC time="343.00" position="1.75,-1.12" type="10" value="2.94" speed="8.30"/>
        <PET time="350.84" position="0.25,3.03" type="17" value="1.07" speed="6.55"/>
    </conflict>
    <conflict begin="345.80" end="361.00" ego="sumo214" foe="av211">
        <minTTC time="352.70" position="-5.25,0.18" type="10" value="1.84" speed="4.04"/>
        <maxDRAC time="347.70" position="-6.27,-1.12" type="11" value="3.15" speed="13.86"/>
        <PET time="354.40" position="-5.25,0.18" type="17" value="0.31" speed="9.29"/>
    </conflict>
    <conflict begin="354.30" end="364.70" ego="sumo222" foe="av210">
        <minTTC time="355.70" position="5.25,0.85" type="10" value="3.82" speed="15.51"/>
        <maxDRAC time="355.90" position="6.18,1.75" type="11" value="3.77" speed="14.61"/>
        <PET time="361.48" position="6.17,1.75" type="17" value="2.33" speed="6.84"/>
    </conflict>
    <conflict begin="354.30" end="369.10" ego="sumo222" foe="av218">
        <minTTC time="359.80" position="6.17,1.75" type="11" value="4.80" speed="0.96"/>
        <maxDRAC time="355.60" position="6.17,1.75" type="11" value="3.27" speed="15.90"/>
        <PET time="365.51" position="5.25,0.85" type="17" value="2.78" speed="13.83"/>
    </conflict>
    <conflict begin="354.30" end="369.10" ego="sumo222" foe="sumo217">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="356.10" position="3.60,1.75" type="11" value="3.38" speed="13.71"/>
        <PET time="366.87" position="-0.10,3.65" type="17" value="3.78" speed="16.35"/>
    </conflict>
    <conflict begin="354.60" end="371.10" ego="sumo215" foe="av219">
        <minTTC time="360.80" position="-2.65,-5.25" type="10" value="1.22" speed="7.13"/>
        <maxDRAC time="359.80" position="-2.65,-5.25" type="10" value="1.53" speed="5.23"/>
        <PET time="362.78" position="-2.65,-5.25" type="17" value="0.86" speed="15.74"/>
    </conflict>
    <conflict begin="345.80" end="360.30" ego="av211" foe="sumo214">
        <minTTC time="352.70" position="-5.25,0.18" type="11" value="1.84" speed="4.09"/>
        <maxDRAC time="347.70" position="-6.27,-1.12" type="10" value="3.15" speed="8.30"/>
        <PET time="354.40" position="-5.25,0.18" type="17" value="0.31" speed="8.06"/>
    </conflict>
    <conflict begin="354.30" end="369.10" ego="sumo217" foe="sumo222">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="356.10" position="3.60,1.75" type="10" value="3.38" speed="2.89"/>
        <PET time="366.87" position="-0.10,3.65" type="17" value="3.78" speed="7.54"/>
    </conflict>
    <conflict begin="354.30" end="369.10" ego="av210" foe="sumo222">
        <minTTC time="355.70" position="5.25,0.85" type="11" value="3.82" speed="5.41"/>
        <maxDRAC time="355.90" position="6.18,1.75" type="10" value="3.77" speed="6.00"/>
        <PET time="361.48" position="6.17,1.75" type="17" value="2.33" speed="8.30"/>
    </conflict>
    <conflict begin="360.70" end="373.50" ego="sumo227" foe="sumo225">
        <minTTC time="366.10" position="-4.35,1.75" type="11" value="233.75" speed="0.07"/>
        <maxDRAC time="360.90" position="-5.25,2.65" type="10" value="3.02" speed="14.09"/>
        <PET time="370.77" position="-4.35,1.75" type="17" value="3.16" speed="9.41"/>
    </conflict>
    <conflict begin="354.60" end="366.90" ego="av219" foe="sumo215">
        <minTTC time="360.80" position="-2.65,-5.25" type="11" value="1.22" speed="6.83"/>
        <maxDRAC time="359.80" position="-2.65,-5.25" type="11" value="1.53" speed="7.46"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="360.70" end="376.60" ego="sumo227" foe="av221">
        <minTTC time="368.10" position="5.25,0.85" type="10" value="2.73" speed="2.26"/>
        <maxDRAC time="363.70" position="6.18,1.75" type="11" value="2.64" speed="9.73"/>
        <PET time="371.08" position="5.25,0.85" type="17" value="0.81" speed="10.05"/>
    </conflict>
    <conflict begin="358.20" end="377.50" ego="av219" foe="av221">
        <minTTC time="367.00" position="5.25,-6.17" type="10" value="2.46" speed="3.15"/>
        <maxDRAC time="361.00" position="4.32,-5.25" type="11" value="1.50" speed="6.51"/>
        <PET time="369.67" position="5.25,-6.17" type="17" value="1.23" speed="8.30"/>
    </conflict>
    <conflict begin="360.70" end="376.60" ego="sumo225" foe="sumo227">
        <minTTC time="366.10" position="-4.35,1.75" type="10" value="233.75" speed="4.48"/>
        <maxDRAC time="360.90" position="-5.25,2.65" type="11" value="3.02" speed="12.63"/>
        <PET time="370.77" position="-4.35,1.75" type="17" value="3.16" speed="13.22"/>
    </conflict>
    <conflict begin="354.30" end="369.10" ego="av218" foe="sumo222">
        <minTTC time="359.80" position="6.17,1.75" type="10" value="4.80" speed="8.10"/>
        <maxDRAC time="355.60" position="6.17,1.75" type="10" value="3.27" speed="8.30"/>
        <PET time="365.51" position="5.25,0.85" type="17" value="2.78" speed="8.28"/>
    </conflict>
    <conflict begin="358.20" end="373.50" ego="av221" foe="av219">
        <minTTC time="367.00" position="5.25,-6.17" type="11" value="2.46" speed="3.22"/>
        <maxDRAC time="361.00" position="4.32,-5.25" type="10" value="1.50" speed="8.28"/>
        <PET time="369.67" position="5.25,-6.17" type="17" value="1.23" speed="5.75"/>
    </conflict>
    <conflict begin="360.70" end="376.60" ego="av221" foe="sumo227">
        <minTTC time="368.10" position="5.25,0.85" type="11" value="2.73" speed="3.92"/>
        <maxDRAC time="363.70" position="6.18,1.75" type="10" value="2.64" speed="5.62"/>
        <PET time="371.08" position="5.25,0.85" type="17" value="0.81" speed="7.77"/>
    </conflict>
    <conflict begin="382.60" end="392.80" ego="sumo237" foe="sumo235">
        <minTTC time="384.40" position="-3.65,-0.10" type="11" value="2.10" speed="14.60"/>
        <maxDRAC time="384.50" position="-3.65,-0.10" type="11" value="3.41" speed="14.15"/>
        <PET time="390.31" position="-3.65,-0.10" type="17" value="3.51" speed="7.42"/>
    </conflict>
    <conflict begin="382.60" end="392.90" ego="sumo237" foe="av232">
        <minTTC time="384.30" position="-6.27,-1.12" type="11" value="2.01" speed="14.59"/>
        <maxDRAC time="385.20" position="-6.27,-1.12" type="11" value="3.39" speed="11.00"/>
        <PET time="389.73" position="-6.27,-1.12" type="17" value="2.45" speed="6.57"/>
    </conflict>
    <conflict begin="382.60" end="396.90" ego="sumo235" foe="sumo237">
        <minTTC time="384.40" position="-3.65,-0.10" type="10" value="2.10" speed="2.71"/>
        <maxDRAC time="384.50" position="-3.65,-0.10" type="10" value="3.41" speed="2.95"/>
        <PET time="390.31" position="-3.65,-0.10" type="17" value="3.51" speed="15.18"/>
    </conflict>
    <conflict begin="382.60" end="397.20" ego="av232" foe="sumo237">
        <minTTC time="384.30" position="-6.27,-1.12" type="10" value="2.01" speed="7.75"/>
        <maxDRAC time="385.20" position="-6.27,-1.12" type="10" value="3.39" speed="3.15"/>
        <PET time="389.73" position="-6.27,-1.12" type="17" value="2.45" speed="8.30"/>
    </conflict>
    <conflict begin="385.80" end="399.30" ego="sumo238" foe="av236">
        <minTTC time="392.90" position="2.17,0.83" type="13" value="2.20" speed="3.11"/>
        <maxDRAC time="386.30" position="2.17,0.83" type="11" value="2.51" speed="13.03"/>
        <PET time="394.67" position="2.17,0.83" type="17" value="1.34" speed="7.69"/>
    </conflict>
    <conflict begin="385.80" end="399.30" ego="av236" foe="sumo238">
        <minTTC time="392.90" position="2.17,0.83" type="12" value="2.20" speed="7.47"/>
        <maxDRAC time="386.30" position="2.17,0.83" type="10" value="2.51" speed="8.30"/>
        <PET time="394.67" position="2.17,0.83" type="17" value="1.34" speed="8.30"/>
    </conflict>
    <conflict begin="401.40" end="417.00" ego="sumo246" foe="av242">
        <minTTC time="407.30" position="-6.27,-1.12" type="11" value="3.01" speed="1.45"/>
        <maxDRAC time="403.80" position="-6.27,-1.12" type="11" value="3.12" speed="12.78"/>
        <PET time="410.25" position="-5.25,0.18" type="17" value="0.33" speed="9.67"/>
    </conflict>
    <conflict begin="401.40" end="416.10" ego="av242" foe="sumo246">
        <minTTC time="407.30" position="-6.27,-1.12" type="10" value="3.01" speed="7.13"/>
        <maxDRAC time="403.80" position="-6.27,-1.12" type="10" value="3.12" speed="8.30"/>
        <PET time="410.25" position="-5.25,0.18" type="17" value="0.33" speed="7.14"/>
    </conflict>
    <conflict begin="415.00" end="429.50" ego="sumo251" foe="av248">
        <minTTC time="420.50" position="-1.12,6.27" type="11" value="2.37" speed="4.61"/>
        <maxDRAC time="420.60" position="0.18,5.25" type="10" value="2.12" speed="4.85"/>
        <PET time="425.32" position="-1.12,6.27" type="17" value="1.49" speed="6.68"/>
    </conflict>
    <conflict begin="421.00" end="432.80" ego="av252" foe="sumo251">
        <minTTC time="426.40" position="5.25,-1.87" type="11" value="1.69" speed="8.30"/>
        <maxDRAC time="425.60" position="5.25,-1.87" type="11" value="1.14" speed="8.30"/>
        <PET time="428.09" position="5.25,-1.87" type="17" value="0.32" speed="8.30"/>
    </conflict>
    <conflict begin="417.60" end="433.40" ego="sumo251" foe="av249">
        <minTTC time="424.40" position="0.18,5.25" type="10" value="3.07" speed="2.32"/>
        <maxDRAC time="421.30" position="-1.12,6.27" type="11" value="1.40" speed="4.38"/>
        <PET time="426.89" position="0.18,5.25" type="17" value="0.28" speed="8.83"/>
    </conflict>
    <conflict begin="421.00" end="434.70" ego="sumo251" foe="av252">
        <minTTC time="426.40" position="5.25,-1.87" type="10" value="1.69" speed="6.01"/>
        <maxDRAC time="425.60" position="5.25,-1.87" type="10" value="1.14" speed="4.56"/>
        <PET time="428.09" position="5.25,-1.87" type="17" value="0.32" speed="11.03"/>
    </conflict>
    <conflict begin="415.00" end="429.50" ego="av248" foe="sumo251">
        <minTTC time="420.50" position="-1.12,6.27" type="10" value="2.37" speed="7.30"/>
        <maxDRAC time="420.60" position="0.18,5.25" type="11" value="2.12" speed="6.89"/>
        <PET time="425.32" position="-1.12,6.27" type="17" value="1.49" speed="8.30"/>
    </conflict>
    <conflict begin="417.60" end="432.80" ego="av249" foe="sumo251">
        <minTTC time="424.40" position="0.18,5.25" type="11" value="3.07" speed="4.01"/>
        <maxDRAC time="421.30" position="-1.12,6.27" type="10" value="1.40" speed="7.71"/>
        <PET time="426.89" position="0.18,5.25" type="17" value="0.28" speed="8.14"/>
    </conflict>
    <conflict begin="426.30" end="442.40" ego="sumo256" foe="sumo257">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="427.10" position="-1.75,-0.85" type="11" value="2.71" speed="13.12"/>
        <PET time="435.50" position="-2.65,-1.75" type="17" value="1.24" speed="13.25"/>
    </conflict>
    <conflict begin="426.30" end="439.70" ego="sumo257" foe="sumo256">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="427.10" position="-1.75,-0.85" type="10" value="2.71" speed="13.59"/>
        <PET time="435.50" position="-2.65,-1.75" type="17" value="1.24" speed="7.65"/>
    </conflict>
    <conflict begin="430.60" end="444.30" ego="sumo259" foe="av258">
        <minTTC time="435.60" position="-5.25,-0.85" type="10" value="2.42" speed="4.45"/>
        <maxDRAC time="435.70" position="-6.17,-1.75" type="11" value="1.25" speed="4.11"/>
        <PET time="440.24" position="-6.17,-1.75" type="17" value="1.46" speed="6.61"/>
    </conflict>
    <conflict begin="433.60" end="442.60" ego="sumo259" foe="av260">
        <minTTC time="438.90" position="-6.17,-1.75" type="11" value="3.22" speed="1.14"/>
        <maxDRAC time="439.00" position="-5.25,-0.85" type="10" value="1.35" speed="1.39"/>
        <PET time="441.76" position="-5.25,-0.85" type="17" value="0.24" speed="8.68"/>
    </conflict>
    <conflict begin="440.60" end="451.00" ego="sumo267" foe="av261">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="442.50" position="-6.18,-5.25" type="11" value="3.74" speed="14.20"/>
        <PET time="447.76" position="-6.18,-1.75" type="17" value="2.26" speed="6.97"/>
    </conflict>
    <conflict begin="440.60" end="451.00" ego="sumo267" foe="sumo263">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="442.90" position="-2.65,-1.75" type="11" value="3.01" speed="12.41"/>
        <PET time="448.44" position="-2.65,-1.75" type="17" value="2.85" speed="8.04"/>
    </conflict>
    <conflict begin="440.60" end="455.20" ego="sumo263" foe="sumo267">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="442.90" position="-2.65,-1.75" type="10" value="3.01" speed="3.35"/>
        <PET time="448.44" position="-2.65,-1.75" type="17" value="2.85" speed="16.01"/>
    </conflict>
    <conflict begin="430.60" end="447.90" ego="av258" foe="sumo259">
        <minTTC time="435.60" position="-5.25,-0.85" type="11" value="2.42" speed="8.30"/>
        <maxDRAC time="435.70" position="-6.17,-1.75" type="10" value="1.25" speed="8.30"/>
        <PET time="440.24" position="-6.17,-1.75" type="17" value="1.46" speed="8.30"/>
    </conflict>
    <conflict begin="433.60" end="442.60" ego="av260" foe="sumo259">
        <minTTC time="438.90" position="-6.17,-1.75" type="10" value="3.22" speed="7.67"/>
        <maxDRAC time="439.00" position="-5.25,-0.85" type="11" value="1.35" speed="7.29"/>
        <PET time="441.76" position="-5.25,-0.85" type="17" value="0.24" speed="8.30"/>
    </conflict>
    <conflict begin="440.60" end="455.30" ego="av261" foe="sumo267">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="442.50" position="-6.18,-5.25" type="10" value="3.74" speed="6.65"/>
        <PET time="447.76" position="-6.18,-1.75" type="17" value="2.26" speed="8.30"/>
    </conflict>
    <conflict begin="450.10" end="462.70" ego="sumo273" foe="sumo269">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="450.10" position="-2.65,-1.75" type="10" value="3.20" speed="15.17"/>
        <PET time="458.45" position="-1.75,-0.85" type="17" value="1.61" speed="8.86"/>
    </conflict>
    <conflict begin="454.20" end="468.50" ego="av271" foe="sumo275">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="455.90" position="0.73,-4.85" type="10" value="3.05" speed="8.30"/>
        <PET time="462.85" position="0.81,-2.19" type="17" value="0.29" speed="8.30"/>
    </conflict>
    <conflict begin="454.20" end="469.00" ego="sumo275" foe="av271">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="455.90" position="0.73,-4.85" type="11" value="3.05" speed="14.16"/>
        <PET time="462.85" position="0.81,-2.19" type="17" value="0.29" speed="9.36"/>
    </conflict>
    <conflict begin="454.20" end="469.00" ego="av270" foe="av271">
        <minTTC time="462.30" position="5.25,-0.21" type="13" value="1.11" speed="6.01"/>
        <maxDRAC time="462.30" position="5.25,-0.21" type="13" value="2.71" speed="6.01"/>
        <PET time="463.59" position="5.25,-0.21" type="17" value="0.76" speed="7.51"/>
    </conflict>
    <conflict begin="454.20" end="469.00" ego="av271" foe="av270">
        <minTTC time="462.30" position="5.25,-0.21" type="12" value="1.11" speed="6.46"/>
        <maxDRAC time="462.30" position="5.25,-0.21" type="12" value="2.71" speed="6.46"/>
        <PET time="463.59" position="5.25,-0.21" type="17" value="0.76" speed="8.28"/>
    </conflict>
    <conflict begin="450.10" end="462.70" ego="sumo269" foe="sumo273">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="450.10" position="-2.65,-1.75" type="11" value="3.20" speed="13.43"/>
        <PET time="458.45" position="-1.75,-0.85" type="17" value="1.61" speed="12.25"/>
    </conflict>
    <conflict begin="454.60" end="468.50" ego="av272" foe="sumo275">
        <minTTC time="461.10" position="-5.25,1.87" type="11" value="2.39" speed="4.28"/>
        <maxDRAC time="455.90" position="-4.28,0.45" type="10" value="2.67" speed="8.30"/>
        <PET time="464.77" position="-5.25,1.87" type="17" value="1.29" speed="8.02"/>
    </conflict>
    <conflict begin="454.60" end="471.50" ego="sumo275" foe="av272">
        <minTTC time="461.10" position="-5.25,1.87" type="10" value="2.39" speed="4.25"/>
        <maxDRAC time="455.90" position="-4.28,0.45" type="11" value="2.67" speed="14.16"/>
        <PET time="464.77" position="-5.25,1.87" type="17" value="1.29" speed="13.40"/>
    </conflict>
    <conflict begin="468.20" end="482.50" ego="sumo278" foe="sumo279">
        <minTTC time="469.70" position="-4.82,-0.73" type="11" value="3.48" speed="11.22"/>
        <maxDRAC time="470.10" position="-2.19,-0.81" type="10" value="2.67" speed="11.30"/>
        <PET time="478.57" position="-4.82,-0.73" type="17" value="1.44" speed="6.81"/>
    </conflict>
    <conflict begin="468.20" end="485.80" ego="sumo279" foe="sumo278">
        <minTTC time="469.70" position="-4.82,-0.73" type="10" value="3.48" speed="13.13"/>
        <maxDRAC time="470.10" position="-2.19,-0.81" type="11" value="2.67" speed="12.90"/>
        <PET time="478.57" position="-4.82,-0.73" type="17" value="1.44" speed="13.12"/>
    </conflict>
    <conflict begin="473.80" end="485.80" ego="av281" foe="sumo278">
        <minTTC time="479.30" position="1.87,5.25" type="11" value="1.71" speed="7.82"/>
        <maxDRAC time="478.60" position="1.87,5.25" type="11" value="1.38" speed="8.28"/>
        <PET time="480.94" position="1.87,5.25" type="17" value="0.18" speed="8.26"/>
    </conflict>
    <conflict begin="473.80" end="487.50" ego="sumo278" foe="av281">
        <minTTC time="479.30" position="1.87,5.25" type="10" value="1.71" speed="5.84"/>
        <maxDRAC time="478.60" position="1.87,5.25" type="10" value="1.38" speed="4.57"/>
        <PET time="480.94" position="1.87,5.25" type="17" value="0.18" speed="9.82"/>
    </conflict>
    <conflict begin="476.10" end="490.30" ego="sumo282" foe="sumo285">
        <minTTC time="477.90" position="0.81,-2.19" type="11" value="2.06" speed="3.83"/>
        <maxDRAC time="478.00" position="0.73,-4.82" type="10" value="3.55" speed="3.98"/>
        <PET time="483.53" position="0.73,-4.82" type="17" value="3.19" speed="12.86"/>
    </conflict>
    <conflict begin="477.60" end="487.50" ego="sumo286" foe="av281">
        <minTTC time="478.90" position="-1.75,6.17" type="11" value="2.04" speed="15.84"/>
        <maxDRAC time="479.00" position="-1.75,6.18" type="11" value="3.74" speed="15.44"/>
        <PET time="485.60" position="-1.75,6.17" type="17" value="3.56" speed="6.87"/>
    </conflict>
    <conflict begin="477.60" end="490.60" ego="sumo286" foe="sumo285">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="478.00" position="-0.25,-3.03" type="10" value="3.28" speed="16.16"/>
        <PET time="486.55" position="-1.75,1.10" type="17" value="1.66" speed="7.96"/>
    </conflict>
    <conflict begin="476.10" end="485.70" ego="sumo285" foe="sumo282">
        <minTTC time="477.90" position="0.81,-2.19" type="10" value="2.06" speed="14.72"/>
        <maxDRAC time="478.00" position="0.73,-4.82" type="11" value="3.55" speed="14.27"/>
        <PET time="483.53" position="0.73,-4.82" type="17" value="3.19" speed="7.34"/>
    </conflict>
    <conflict begin="477.60" end="493.20" ego="sumo285" foe="sumo286">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="478.00" position="-0.25,-3.03" type="11" value="3.28" speed="14.27"/>
        <PET time="486.55" position="-1.75,1.10" type="17" value="1.66" speed="12.84"/>
    </conflict>
    <conflict begin="484.70" end="497.90" ego="sumo290" foe="av287">
        <minTTC time="489.10" position="0.25,3.03" type="10" value="1.41" speed="7.94"/>
        <maxDRAC time="489.20" position="0.25,3.03" type="10" value="2.23" speed="7.83"/>
        <PET time="494.01" position="1.75,-1.12" type="17" value="1.83" speed="8.16"/>
    </conflict>
    <conflict begin="477.60" end="493.20" ego="av281" foe="sumo286">
        <minTTC time="478.90" position="-1.75,6.17" type="10" value="2.04" speed="8.10"/>
        <maxDRAC time="479.00" position="-1.75,6.18" type="10" value="3.74" speed="8.02"/>
        <PET time="485.60" position="-1.75,6.17" type="17" value="3.56" speed="8.30"/>
    </conflict>
    <conflict begin="486.60" end="500.60" ego="sumo291" foe="sumo290">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="488.90" position="2.65,5.25" type="11" value="3.19" speed="13.15"/>
        <PET time="496.77" position="2.65,5.25" type="17" value="1.21" speed="7.71"/>
    </conflict>
    <conflict begin="484.70" end="500.60" ego="av287" foe="sumo290">
        <minTTC time="489.10" position="0.25,3.03" type="11" value="1.41" speed="7.68"/>
        <maxDRAC time="489.20" position="0.25,3.03" type="11" value="2.23" speed="7.08"/>
        <PET time="494.01" position="1.75,-1.12" type="17" value="1.83" speed="8.30"/>
    </conflict>
    <conflict begin="486.60" end="503.40" ego="sumo291" foe="av289">
        <minTTC time="492.20" position="5.25,4.35" type="10" value="190.30" speed="0.03"/>
        <maxDRAC time="488.90" position="6.18,5.25" type="11" value="3.34" speed="13.15"/>
        <PET time="497.35" position="5.25,4.35" type="17" value="0.05" speed="8.58"/>
    </conflict>
    <conflict begin="486.60" end="503.60" ego="sumo290" foe="sumo291">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="488.90" position="2.65,5.25" type="10" value="3.19" speed="7.57"/>
        <PET time="496.77" position="2.65,5.25" type="17" value="1.21" speed="12.35"/>
    </conflict>
    <conflict begin="486.60" end="503.60" ego="av289" foe="sumo291">
        <minTTC time="492.20" position="5.25,4.35" type="11" value="190.30" speed="0.10"/>
        <maxDRAC time="488.90" position="6.18,5.25" type="10" value="3.34" speed="8.30"/>
        <PET time="497.35" position="5.25,4.35" type="17" value="0.05" speed="7.62"/>
    </conflict>
    <conflict begin="492.20" end="505.90" ego="sumo291" foe="av292">
        <minTTC time="497.50" position="-5.25,6.15" type="10" value="1.28" speed="7.10"/>
        <maxDRAC time="496.60" position="-5.25,6.15" type="10" value="1.39" speed="5.16"/>
        <PET time="498.78" position="-5.25,6.15" type="17" value="0.17" speed="11.21"/>
    </conflict>
    <conflict begin="492.20" end="503.60" ego="av292" foe="sumo291">
        <minTTC time="497.50" position="-5.25,6.15" type="11" value="1.28" speed="8.30"/>
        <maxDRAC time="496.60" position="-5.25,6.15" type="11" value="1.39" speed="8.30"/>
        <PET time="498.78" position="-5.25,6.15" type="17" value="0.17" speed="8.30"/>
    </conflict>
    <conflict begin="508.20" end="521.70" ego="av300" foe="sumo297">
        <minTTC time="514.30" position="0.18,5.25" type="13" value="1.33" speed="8.08"/>
        <maxDRAC time="514.10" position="0.18,5.25" type="11" value="1.47" speed="7.99"/>
        <PET time="515.69" position="0.18,5.25" type="17" value="0.24" speed="5.49"/>
    </conflict>
    <conflict begin="509.60" end="524.10" ego="sumo305" foe="sumo303">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="509.60" position="4.35,-1.75" type="10" value="2.25" speed="13.14"/>
        <PET time="520.28" position="5.25,-2.65" type="17" value="1.20" speed="7.55"/>
    </conflict>
    <conflict begin="516.50" end="527.20" ego="sumo307" foe="sumo305">
        <minTTC time="517.60" position="5.25,0.85" type="10" value="15.91" speed="14.35"/>
        <maxDRAC time="519.30" position="6.15,1.75" type="11" value="3.04" speed="10.27"/>
        <PET time="523.68" position="6.15,1.75" type="17" value="1.90" speed="6.85"/>
    </conflict>
    <conflict begin="508.20" end="522.60" ego="sumo297" foe="av300">
        <minTTC time="514.30" position="0.18,5.25" type="12" value="1.33" speed="4.38"/>
        <maxDRAC time="514.10" position="0.18,5.25" type="10" value="1.47" speed="3.88"/>
        <PET time="515.69" position="0.18,5.25" type="17" value="0.24" speed="9.06"/>
    </conflict>
    <conflict begin="509.60" end="527.50" ego="sumo305" foe="av298">
        <minTTC time="519.10" position="4.31,-0.46" type="10" value="4.12" speed="3.08"/>
        <maxDRAC time="512.10" position="5.25,-1.90" type="11" value="2.99" speed="12.53"/>
        <PET time="521.62" position="4.31,-0.46" type="17" value="0.17" speed="9.59"/>
    </conflict>
    <conflict begin="516.50" end="527.50" ego="sumo307" foe="av298">
        <minTTC time="518.70" position="-0.10,3.65" type="10" value="2.35" speed="12.97"/>
        <maxDRAC time="519.00" position="3.62,1.75" type="11" value="3.02" speed="11.62"/>
        <PET time="524.20" position="3.62,1.75" type="17" value="2.56" speed="7.53"/>
    </conflict>
    <conflict begin="509.60" end="527.20" ego="sumo303" foe="sumo305">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="509.60" position="4.35,-1.75" type="11" value="2.25" speed="11.61"/>
        <PET time="520.28" position="5.25,-2.65" type="17" value="1.20" speed="13.68"/>
    </conflict>
    <conflict begin="509.60" end="527.20" ego="av298" foe="sumo305">
        <minTTC time="519.10" position="4.31,-0.46" type="11" value="4.12" speed="2.88"/>
        <maxDRAC time="512.10" position="5.25,-1.90" type="10" value="2.99" speed="1.80"/>
        <PET time="521.62" position="4.31,-0.46" type="17" value="0.17" speed="8.26"/>
    </conflict>
    <conflict begin="516.20" end="531.20" ego="sumo305" foe="sumo307">
        <minTTC time="517.60" position="5.25,0.85" type="11" value="15.91" speed="0.71"/>
        <maxDRAC time="519.30" position="6.15,1.75" type="10" value="3.04" speed="3.49"/>
        <PET time="523.68" position="6.15,1.75" type="17" value="1.90" speed="13.14"/>
    </conflict>
    <conflict begin="516.50" end="531.20" ego="av298" foe="sumo307">
        <minTTC time="518.70" position="-0.10,3.65" type="11" value="2.35" speed="2.91"/>
        <maxDRAC time="519.00" position="3.62,1.75" type="10" value="3.02" speed="2.82"/>
        <PET time="524.20" position="3.62,1.75" type="17" value="2.56" speed="8.30"/>
    </conflict>
    <conflict begin="526.80" end="543.30" ego="av311" foe="sumo314">
        <minTTC time="536.30" position="4.82,0.73" type="11" value="2.27" speed="3.24"/>
        <maxDRAC time="529.40" position="4.82,0.73" type="11" value="1.43" speed="8.10"/>
        <PET time="538.82" position="4.82,0.73" type="17" value="0.81" speed="6.56"/>
    </conflict>
    <conflict begin="529.80" end="540.80" ego="sumo317" foe="av312">
        <minTTC time="531.80" position="-5.25,-4.35" type="10" value="3.54" speed="13.70"/>
        <maxDRAC time="531.90" position="-6.18,-5.25" type="11" value="3.62" speed="13.25"/>
        <PET time="537.14" position="-6.18,-5.25" type="17" value="1.39" speed="6.66"/>
    </conflict>
    <conflict begin="529.80" end="544.30" ego="sumo317" foe="av313">
        <minTTC time="537.10" position="-5.25,-4.35" type="10" value="1.69" speed="4.13"/>
        <maxDRAC time="532.80" position="-6.18,-5.25" type="11" value="3.05" speed="9.20"/>
        <PET time="538.47" position="-5.25,-4.35" type="17" value="0.07" speed="8.03"/>
    </conflict>
    <conflict begin="532.60" end="549.20" ego="av315" foe="sumo318">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="536.80" position="-1.75,3.62" type="10" value="2.06" speed="4.36"/>
        <PET time="543.41" position="-3.65,-0.10" type="17" value="0.66" speed="6.01"/>
    </conflict>
    <conflict begin="526.80" end="546.70" ego="sumo314" foe="av311">
        <minTTC time="536.30" position="4.82,0.73" type="10" value="2.27" speed="5.00"/>
        <maxDRAC time="529.40" position="4.82,0.73" type="10" value="1.43" speed="8.61"/>
        <PET time="538.82" position="4.82,0.73" type="17" value="0.81" speed="13.10"/>
    </conflict>
    <conflict begin="532.60" end="551.40" ego="sumo318" foe="av315">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="536.80" position="-1.75,3.62" type="11" value="2.06" speed="8.22"/>
        <PET time="543.41" position="-3.65,-0.10" type="17" value="0.66" speed="7.14"/>
    </conflict>
    <conflict begin="529.80" end="544.80" ego="av312" foe="sumo317">
        <minTTC time="531.80" position="-5.25,-4.35" type="11" value="3.54" speed="7.37"/>
        <maxDRAC time="531.90" position="-6.18,-5.25" type="10" value="3.62" speed="7.57"/>
        <PET time="537.14" position="-6.18,-5.25" type="17" value="1.39" speed="8.30"/>
    </conflict>
    <conflict begin="539.60" end="554.60" ego="sumo328" foe="sumo324">
        <minTTC time="541.30" position="1.75,-1.10" type="11" value="2.29" speed="14.69"/>
        <maxDRAC time="541.40" position="1.75,-1.10" type="11" value="3.04" speed="14.28"/>
        <PET time="550.57" position="1.75,-1.10" type="17" value="1.71" speed="7.98"/>
    </conflict>
    <conflict begin="541.00" end="554.60" ego="av325" foe="sumo324">
        <minTTC time="547.70" position="5.25,-1.87" type="11" value="2.22" speed="3.96"/>
        <maxDRAC time="546.20" position="5.25,-1.87" type="11" value="1.48" speed="8.02"/>
        <PET time="550.12" position="5.25,-1.87" type="17" value="0.61" speed="8.20"/>
    </conflict>
    <conflict begin="529.80" end="544.80" ego="av313" foe="sumo317">
        <minTTC time="537.10" position="-5.25,-4.35" type="11" value="1.69" speed="6.00"/>
        <maxDRAC time="532.80" position="-6.18,-5.25" type="10" value="3.05" speed="5.45"/>
        <PET time="538.47" position="-5.25,-4.35" type="17" value="0.07" speed="8.30"/>
    </conflict>
    <conflict begin="539.60" end="557.20" ego="sumo324" foe="sumo328">
        <minTTC time="541.30" position="1.75,-1.10" type="10" value="2.29" speed="5.59"/>
        <maxDRAC time="541.40" position="1.75,-1.10" type="10" value="3.04" speed="5.76"/>
        <PET time="550.57" position="1.75,-1.10" type="17" value="1.71" speed="13.18"/>
    </conflict>
    <conflict begin="541.00" end="556.90" ego="sumo324" foe="av325">
        <minTTC time="547.70" position="5.25,-1.87" type="10" value="2.22" speed="5.30"/>
        <maxDRAC time="546.20" position="5.25,-1.87" type="10" value="1.48" speed="2.30"/>
        <PET time="550.12" position="5.25,-1.87" type="17" value="0.61" speed="12.19"/>
    </conflict>
    <conflict begin="545.40" end="567.30" ego="av330" foe="sumo329">
        <minTTC time="547.30" position="-0.81,2.19" type="11" value="5.45" speed="8.30"/>
        <maxDRAC time="548.10" position="-0.73,4.85" type="10" value="1.24" speed="8.30"/>
        <PET time="560.16" position="-0.73,4.85" type="17" value="1.43" speed="8.29"/>
    </conflict>
    <conflict begin="543.40" end="567.90" ego="sumo329" foe="av327">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="543.50" position="-1.12,6.27" type="11" value="1.60" speed="10.67"/>
        <PET time="561.50" position="0.18,5.25" type="17" value="0.40" speed="7.92"/>
    </conflict>
    <conflict begin="545.40" end="564.10" ego="sumo329" foe="av330">
        <minTTC time="547.30" position="-0.81,2.19" type="10" value="5.45" speed="4.36"/>
        <maxDRAC time="548.10" position="-0.73,4.85" type="11" value="1.24" speed="5.04"/>
        <PET time="560.16" position="-0.73,4.85" type="17" value="1.43" speed="7.12"/>
    </conflict>
    <conflict begin="557.00" end="574.00" ego="av336" foe="sumo332">
        <minTTC time="563.00" position="3.62,1.75" type="10" value="3.29" speed="7.70"/>
        <maxDRAC time="563.10" position="-0.10,3.65" type="11" value="1.76" speed="7.36"/>
        <PET time="569.31" position="-0.10,3.65" type="17" value="1.33" speed="6.85"/>
    </conflict>
    <conflict begin="557.00" end="574.00" ego="sumo332" foe="av336">
        <minTTC time="563.00" position="3.62,1.75" type="11" value="3.29" speed="3.34"/>
        <maxDRAC time="563.10" position="-0.10,3.65" type="10" value="1.76" speed="3.53"/>
        <PET time="569.31" position="-0.10,3.65" type="17" value="1.33" speed="11.88"/>
    </conflict>
    <conflict begin="543.40" end="567.30" ego="av327" foe="sumo329">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="543.50" position="-1.12,6.27" type="10" value="1.60" speed="8.30"/>
        <PET time="561.50" position="0.18,5.25" type="17" value="0.40" speed="8.28"/>
    </conflict>
    <conflict begin="571.00" end="584.90" ego="av345" foe="av340">
        <minTTC time="576.90" position="-4.28,0.45" type="11" value="2.98" speed="6.52"/>
        <maxDRAC time="576.70" position="-4.28,0.45" type="11" value="0.67" speed="6.32"/>
        <PET time="580.00" position="-4.28,0.45" type="17" value="0.93" speed="8.21"/>
    </conflict>
    <conflict begin="572.90" end="582.80" ego="sumo349" foe="av341">
        <minTTC time="574.00" position="-1.75,3.62" type="11" value="2.38" speed="16.25"/>
        <maxDRAC time="574.80" position="-1.75,3.62" type="11" value="3.23" speed="13.36"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="572.90" end="585.90" ego="sumo349" foe="av345">
        <minTTC time="574.20" position="-0.25,-3.03" type="10" value="3.80" speed="16.00"/>
        <maxDRAC time="574.30" position="-1.75,1.12" type="11" value="3.35" speed="15.61"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="571.00" end="585.90" ego="av340" foe="av345">
        <minTTC time="576.90" position="-4.28,0.45" type="10" value="2.98" speed="4.34"/>
        <maxDRAC time="576.70" position="-4.28,0.45" type="10" value="0.67" speed="3.79"/>
        <PET time="580.00" position="-4.28,0.45" type="17" value="0.93" speed="8.30"/>
    </conflict>
    <conflict begin="572.90" end="592.10" ego="sumo349" foe="av338">
        <minTTC time="582.90" position="-0.85,5.25" type="10" value="1257.82" speed="0.01"/>
        <maxDRAC time="574.30" position="-1.75,6.18" type="11" value="3.35" speed="15.61"/>
        <PET time="588.09" position="-1.75,6.17" type="17" value="1.47" speed="6.64"/>
    </conflict>
    <conflict begin="572.90" end="589.40" ego="av341" foe="sumo349">
        <minTTC time="574.00" position="-1.75,3.62" type="10" value="2.38" speed="3.96"/>
        <maxDRAC time="574.80" position="-1.75,3.62" type="10" value="3.23" speed="1.83"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="572.90" end="595.70" ego="sumo348" foe="sumo349">
        <minTTC time="574.00" position="-2.65,-5.25" type="11" value="3.28" speed="12.30"/>
        <maxDRAC time="574.30" position="-1.75,-4.35" type="10" value="2.66" speed="12.25"/>
        <PET time="591.54" position="-2.65,-1.75" type="17" value="1.25" speed="7.52"/>
    </conflict>
    <conflict begin="572.90" end="592.50" ego="av345" foe="sumo349">
        <minTTC time="574.20" position="-0.25,-3.03" type="11" value="3.80" speed="8.30"/>
        <maxDRAC time="574.30" position="-1.75,1.12" type="10" value="3.35" speed="8.30"/>
        <PET time="589.07" position="-1.75,1.12" type="17" value="8.95" speed="8.30"/>
    </conflict>
    <conflict begin="572.90" end="598.40" ego="sumo349" foe="sumo348">
        <minTTC time="574.00" position="-2.65,-5.25" type="10" value="3.28" speed="16.25"/>
        <maxDRAC time="574.30" position="-1.75,-4.35" type="11" value="2.66" speed="15.61"/>
        <PET time="591.54" position="-2.65,-1.75" type="17" value="1.25" speed="12.82"/>
    </conflict>
    <conflict begin="572.90" end="595.70" ego="av338" foe="sumo349">
        <minTTC time="582.90" position="-0.85,5.25" type="11" value="1257.82" speed="0.01"/>
        <maxDRAC time="574.30" position="-1.75,6.18" type="10" value="3.35" speed="3.15"/>
        <PET time="588.09" position="-1.75,6.17" type="17" value="1.47" speed="8.30"/>
    </conflict>
    <conflict begin="587.70" end="599.50" ego="sumo358" foe="av352">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="590.20" position="1.75,-6.18" type="11" value="3.54" speed="12.44"/>
        <PET time="596.17" position="1.75,-6.18" type="17" value="2.19" speed="6.82"/>
    </conflict>
    <conflict begin="587.40" end="603.50" ego="sumo353" foe="av354">
        <minTTC time="594.00" position="5.25,-1.87" type="10" value="2.36" speed="4.69"/>
        <maxDRAC time="589.00" position="4.28,-0.45" type="11" value="0.93" speed="5.64"/>
        <PET time="596.85" position="5.25,-1.87" type="17" value="0.71" speed="12.15"/>
    </conflict>
    <conflict begin="590.60" end="607.60" ego="sumo355" foe="av357">
        <minTTC time="599.40" position="5.25,-2.65" type="10" value="1.63" speed="6.49"/>
        <maxDRAC time="591.90" position="4.32,-1.75" type="11" value="0.76" speed="5.29"/>
        <PET time="600.86" position="5.25,-2.65" type="17" value="0.09" speed="10.63"/>
    </conflict>
    <conflict begin="592.30" end="608.50" ego="sumo355" foe="sumo360">
        <minTTC time="596.50" position="0.85,-1.75" type="11" value="11.45" speed="0.99"/>
        <maxDRAC time="597.30" position="1.75,-2.65" type="10" value="1.28" speed="2.52"/>
        <PET time="601.69" position="1.75,-2.65" type="17" value="1.33" speed="12.07"/>
    </conflict>
    <conflict begin="592.30" end="605.80" ego="sumo360" foe="sumo355">
        <minTTC time="596.50" position="0.85,-1.75" type="10" value="11.45" speed="6.15"/>
        <maxDRAC time="597.30" position="1.75,-2.65" type="11" value="1.28" speed="6.11"/>
        <PET time="601.69" position="1.75,-2.65" type="17" value="1.33" speed="7.78"/>
    </conflict>
    <conflict begin="587.70" end="603.70" ego="av352" foe="sumo358">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="590.20" position="1.75,-6.18" type="10" value="3.54" speed="8.30"/>
        <PET time="596.17" position="1.75,-6.18" type="17" value="2.19" speed="8.30"/>
    </conflict>
    <conflict begin="599.00" end="611.50" ego="av362" foe="av361">
        <minTTC time="602.90" position="6.27,1.12" type="11" value="2.68" speed="8.28"/>
        <maxDRAC time="602.90" position="6.27,1.12" type="11" value="0.53" speed="8.28"/>
        <PET time="606.16" position="6.27,1.12" type="17" value="0.30" speed="6.80"/>
    </conflict>
    <conflict begin="587.40" end="601.20" ego="av354" foe="sumo353">
        <minTTC time="594.00" position="5.25,-1.87" type="11" value="2.36" speed="4.85"/>
        <maxDRAC time="589.00" position="4.28,-0.45" type="10" value="0.93" speed="8.30"/>
        <PET time="596.85" position="5.25,-1.87" type="17" value="0.71" speed="8.30"/>
    </conflict>
    <conflict begin="590.60" end="605.80" ego="av357" foe="sumo355">
        <minTTC time="599.40" position="5.25,-2.65" type="11" value="1.63" speed="6.01"/>
        <maxDRAC time="591.90" position="4.32,-1.75" type="10" value="0.76" speed="8.30"/>
        <PET time="600.86" position="5.25,-2.65" type="17" value="0.09" speed="8.30"/>
    </conflict>
    <conflict begin="603.80" end="618.50" ego="sumo367" foe="av365">
        <minTTC time="609.10" position="5.25,-1.87" type="10" value="3.09" speed="6.08"/>
        <maxDRAC time="604.30" position="4.28,-0.45" type="11" value="1.62" speed="12.97"/>
        <PET time="614.11" position="4.28,-0.45" type="17" value="1.50" speed="8.88"/>
    </conflict>
    <conflict begin="599.00" end="611.50" ego="av361" foe="av362">
        <minTTC time="602.90" position="6.27,1.12" type="10" value="2.68" speed="8.30"/>
        <maxDRAC time="602.90" position="6.27,1.12" type="10" value="0.53" speed="8.30"/>
        <PET time="606.16" position="6.27,1.12" type="17" value="0.30" speed="8.30"/>
    </conflict>
    <conflict begin="608.20" end="622.40" ego="sumo367" foe="av369">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="611.40" position="5.25,-1.87" type="10" value="0.98" speed="2.00"/>
        <PET time="615.83" position="5.25,-1.87" type="17" value="0.88" speed="12.10"/>
    </conflict>
    <conflict begin="607.80" end="624.80" ego="av364" foe="av368">
        <minTTC time="612.50" position="-5.25,1.90" type="10" value="2.53" speed="7.25"/>
        <maxDRAC time="614.10" position="-4.28,0.45" type="11" value="4.27" speed="7.29"/>
        <PET time="618.07" position="-5.25,1.90" type="17" value="2.68" speed="8.30"/>
    </conflict>
    <conflict begin="617.30" end="629.40" ego="sumo376" foe="av373">
        <minTTC time="620.80" position="5.25,-0.18" type="10" value="2.21" speed="10.53"/>
        <maxDRAC time="620.90" position="6.27,1.12" type="11" value="3.23" speed="10.08"/>
        <PET time="625.57" position="6.27,1.12" type="17" value="1.79" speed="5.95"/>
    </conflict>
    <conflict begin="603.80" end="620.00" ego="av365" foe="sumo367">
        <minTTC time="609.10" position="5.25,-1.87" type="11" value="3.09" speed="7.24"/>
        <maxDRAC time="604.30" position="4.28,-0.45" type="10" value="1.62" speed="8.30"/>
        <PET time="614.11" position="4.28,-0.45" type="17" value="1.50" speed="8.30"/>
    </conflict>
    <conflict begin="608.20" end="620.00" ego="av369" foe="sumo367">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="611.40" position="5.25,-1.87" type="11" value="0.98" speed="8.10"/>
        <PET time="615.83" position="5.25,-1.87" type="17" value="0.88" speed="8.30"/>
    </conflict>
    <conflict begin="607.80" end="620.50" ego="av368" foe="av364">
        <minTTC time="612.50" position="-5.25,1.90" type="11" value="2.53" speed="7.86"/>
        <maxDRAC time="614.10" position="-4.28,0.45" type="10" value="4.27" speed="6.50"/>
        <PET time="618.07" position="-5.25,1.90" type="17" value="2.68" speed="8.13"/>
    </conflict>
    <conflict begin="612.20" end="631.80" ego="av372" foe="av370">
        <minTTC time="623.80" position="-5.25,-4.32" type="12" value="2.60" speed="1.32"/>
        <maxDRAC time="623.40" position="-5.25,-4.32" type="12" value="1.53" speed="3.52"/>
        <PET time="625.92" position="-5.25,-4.32" type="17" value="1.42" speed="7.66"/>
    </conflict>
    <conflict begin="612.20" end="631.90" ego="av370" foe="av372">
        <minTTC time="623.80" position="-5.25,-4.32" type="13" value="2.60" speed="3.96"/>
        <maxDRAC time="623.40" position="-5.25,-4.32" type="13" value="1.53" speed="6.10"/>
        <PET time="625.92" position="-5.25,-4.32" type="17" value="1.42" speed="8.27"/>
    </conflict>
    <conflict begin="617.30" end="629.40" ego="av373" foe="sumo376">
        <minTTC time="620.80" position="5.25,-0.18" type="11" value="2.21" speed="7.31"/>
        <maxDRAC time="620.90" position="6.27,1.12" type="10" value="3.23" speed="7.24"/>
        <PET time="625.57" position="6.27,1.12" type="17" value="1.79" speed="8.30"/>
    </conflict>
    <conflict begin="637.50" end="651.60" ego="sumo387" foe="av384">
        <minTTC time="638.60" position="4.33,-1.75" type="11" value="3.62" speed="13.82"/>
        <maxDRAC time="639.80" position="4.33,-1.75" type="11" value="2.29" speed="12.99"/>
        <PET time="646.84" position="4.32,-1.75" type="17" value="1.49" speed="8.68"/>
    </conflict>
    <conflict begin="651.00" end="661.00" ego="sumo391" foe="sumo389">
        <minTTC time="652.70" position="-5.25,-0.85" type="10" value="3.28" speed="14.57"/>
        <maxDRAC time="653.00" position="-6.15,-1.75" type="11" value="3.58" speed="13.26"/>
        <PET time="658.05" position="-6.15,-1.75" type="17" value="2.52" speed="6.68"/>
    </conflict>
    <conflict begin="637.50" end="651.60" ego="av384" foe="sumo387">
        <minTTC time="638.60" position="4.33,-1.75" type="10" value="3.62" speed="8.12"/>
        <maxDRAC time="639.80" position="4.33,-1.75" type="10" value="2.29" speed="8.10"/>
        <PET time="646.84" position="4.32,-1.75" type="17" value="1.49" speed="8.10"/>
    </conflict>
    <conflict begin="651.00" end="665.50" ego="sumo389" foe="sumo391">
        <minTTC time="652.70" position="-5.25,-0.85" type="11" value="3.28" speed="2.98"/>
        <maxDRAC time="653.00" position="-6.15,-1.75" type="10" value="3.58" speed="3.60"/>
        <PET time="658.05" position="-6.15,-1.75" type="17" value="2.52" speed="12.62"/>
    </conflict>
    <conflict begin="660.50" end="673.10" ego="sumo396" foe="av392">
        <minTTC time="662.50" position="5.25,-0.18" type="10" value="4.20" speed="13.85"/>
        <maxDRAC time="662.60" position="6.27,1.12" type="11" value="3.46" speed="13.40"/>
        <PET time="669.03" position="6.27,1.12" type="17" value="1.58" speed="6.16"/>
    </conflict>
    <conflict begin="666.40" end="682.60" ego="sumo399" foe="av395">
        <minTTC time="669.00" position="5.25,-0.18" type="10" value="4.68" speed="2.99"/>
        <maxDRAC time="673.80" position="5.25,-0.18" type="10" value="1.04" speed="1.46"/>
        <PET time="676.65" position="5.25,-0.18" type="17" value="0.28" speed="9.31"/>
    </conflict>
    <conflict begin="660.50" end="673.10" ego="av392" foe="sumo396">
        <minTTC time="662.50" position="5.25,-0.18" type="11" value="4.20" speed="8.30"/>
        <maxDRAC time="662.60" position="6.27,1.12" type="10" value="3.46" speed="8.30"/>
        <PET time="669.03" position="6.27,1.12" type="17" value="1.58" speed="8.30"/>
    </conflict>
    <conflict begin="677.60" end="687.80" ego="sumo407" foe="av400">
        <minTTC time="678.10" position="6.17,5.25" type="11" value="3.33" speed="13.99"/>
        <maxDRAC time="680.00" position="6.18,5.25" type="11" value="3.55" speed="12.06"/>
        <PET time="684.72" position="6.17,1.75" type="17" value="2.03" speed="7.11"/>
    </conflict>
    <conflict begin="683.80" end="694.70" ego="av409" foe="av405">
        <minTTC time="687.60" position="5.25,-6.18" type="11" value="2.77" speed="8.30"/>
        <maxDRAC time="687.30" position="5.25,-6.18" type="11" value="0.82" speed="8.30"/>
        <PET time="690.77" position="5.25,-6.18" type="17" value="1.18" speed="7.89"/>
    </conflict>
    <conflict begin="666.40" end="682.60" ego="av395" foe="sumo399">
        <minTTC time="669.00" position="5.25,-0.18" type="11" value="4.68" speed="8.26"/>
        <maxDRAC time="673.80" position="5.25,-0.18" type="11" value="1.04" speed="5.21"/>
        <PET time="676.65" position="5.25,-0.18" type="17" value="0.28" speed="7.35"/>
    </conflict>
    <conflict begin="677.60" end="692.20" ego="av400" foe="sumo407">
        <minTTC time="678.10" position="6.17,5.25" type="10" value="3.33" speed="5.70"/>
        <maxDRAC time="680.00" position="6.18,5.25" type="10" value="3.55" speed="3.69"/>
        <PET time="684.72" position="6.17,1.75" type="17" value="2.03" speed="8.30"/>
    </conflict>
    <conflict begin="683.80" end="704.20" ego="sumo411" foe="av409">
        <minTTC time="692.10" position="6.83,6.61" type="3" value="1.08" speed="5.84"/>
        <maxDRAC time="691.60" position="5.25,11.00" type="6" value="2.51" speed="4.97"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="683.80" end="704.20" ego="av409" foe="sumo411">
        <minTTC time="692.10" position="6.83,6.61" type="2" value="1.08" speed="8.28"/>
        <maxDRAC time="691.60" position="5.25,11.00" type="7" value="2.51" speed="7.61"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="683.30" end="699.20" ego="av405" foe="av409">
        <minTTC time="687.60" position="5.25,-6.18" type="10" value="2.77" speed="4.94"/>
        <maxDRAC time="687.30" position="5.25,-6.18" type="10" value="0.82" speed="4.04"/>
        <PET time="690.77" position="5.25,-6.18" type="17" value="1.18" speed="8.30"/>
    </conflict>
    <conflict begin="683.40" end="697.10" ego="av406" foe="av408">
        <minTTC time="687.30" position="-6.18,-5.25" type="11" value="4.53" speed="2.84"/>
        <maxDRAC time="683.40" position="-6.18,-5.25" type="11" value="0.70" speed="5.44"/>
        <PET time="693.08" position="-6.17,-5.25" type="17" value="1.07" speed="7.34"/>
    </conflict>
    <conflict begin="695.10" end="707.10" ego="sumo419" foe="av414">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="697.10" position="6.27,1.12" type="11" value="3.68" speed="13.93"/>
        <PET time="702.93" position="6.27,1.12" type="17" value="1.47" speed="6.75"/>
    </conflict>
    <conflict begin="695.10" end="707.10" ego="av414" foe="sumo419">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="697.10" position="6.27,1.12" type="10" value="3.68" speed="8.30"/>
        <PET time="702.93" position="6.27,1.12" type="17" value="1.47" speed="8.30"/>
    </conflict>
    <conflict begin="683.40" end="700.50" ego="av408" foe="av406">
        <minTTC time="687.30" position="-6.18,-5.25" type="10" value="4.53" speed="8.30"/>
        <maxDRAC time="683.40" position="-6.18,-5.25" type="10" value="0.70" speed="8.30"/>
        <PET time="693.08" position="-6.17,-5.25" type="17" value="1.07" speed="8.30"/>
    </conflict>
    <conflict begin="703.70" end="718.30" ego="sumo425" foe="av421">
        <minTTC time="706.20" position="5.25,-2.65" type="10" value="4.20" speed="12.76"/>
        <maxDRAC time="706.30" position="4.32,-1.75" type="11" value="2.37" speed="12.31"/>
        <PET time="713.50" position="4.32,-1.75" type="17" value="1.17" speed="8.44"/>
    </conflict>
    <conflict begin="704.50" end="718.30" ego="sumo426" foe="av421">
        <minTTC time="708.70" position="5.25,0.85" type="10" value="2.34" speed="7.27"/>
        <maxDRAC time="709.00" position="6.18,1.75" type="11" value="2.36" speed="7.04"/>
        <PET time="714.32" position="6.17,1.75" type="17" value="1.49" speed="6.63"/>
    </conflict>
    <conflict begin="703.40" end="718.30" ego="sumo424" foe="av421">
        <minTTC time="710.80" position="5.25,4.35" type="10" value="1.84" speed="3.78"/>
        <maxDRAC time="706.70" position="6.18,5.25" type="11" value="2.68" speed="10.10"/>
        <PET time="712.44" position="5.25,4.35" type="17" value="0.12" speed="8.52"/>
    </conflict>
    <conflict begin="703.40" end="718.70" ego="av421" foe="sumo424">
        <minTTC time="710.80" position="5.25,4.35" type="11" value="1.84" speed="4.54"/>
        <maxDRAC time="706.70" position="6.18,5.25" type="10" value="2.68" speed="8.30"/>
        <PET time="712.44" position="5.25,4.35" type="17" value="0.12" speed="8.30"/>
    </conflict>
    <conflict begin="703.70" end="718.30" ego="av421" foe="sumo425">
        <minTTC time="706.20" position="5.25,-2.65" type="11" value="4.20" speed="8.30"/>
        <maxDRAC time="706.30" position="4.32,-1.75" type="10" value="2.37" speed="8.30"/>
        <PET time="713.50" position="4.32,-1.75" type="17" value="1.17" speed="8.22"/>
    </conflict>
    <conflict begin="704.50" end="721.90" ego="av421" foe="sumo426">
        <minTTC time="708.70" position="5.25,0.85" type="11" value="2.34" speed="7.60"/>
        <maxDRAC time="709.00" position="6.18,1.75" type="10" value="2.36" speed="7.21"/>
        <PET time="714.32" position="6.17,1.75" type="17" value="1.49" speed="8.29"/>
    </conflict>
    <conflict begin="723.50" end="732.10" ego="sumo440" foe="av432">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="725.30" position="2.17,0.83" type="13" value="3.05" speed="14.30"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="720.50" end="737.10" ego="sumo437" foe="av433">
        <minTTC time="729.40" position="0.10,-3.65" type="10" value="2.24" speed="4.04"/>
        <maxDRAC time="722.30" position="-3.62,-1.75" type="11" value="3.45" speed="14.37"/>
        <PET time="731.48" position="0.10,-3.65" type="17" value="0.37" speed="10.13"/>
    </conflict>
    <conflict begin="720.50" end="737.10" ego="av433" foe="sumo437">
        <minTTC time="729.40" position="0.10,-3.65" type="11" value="2.24" speed="3.44"/>
        <maxDRAC time="722.30" position="-3.62,-1.75" type="10" value="3.45" speed="8.30"/>
        <PET time="731.48" position="0.10,-3.65" type="17" value="0.37" speed="7.09"/>
    </conflict>
    <conflict begin="725.80" end="738.30" ego="av438" foe="av433">
        <minTTC time="731.10" position="-5.25,1.90" type="11" value="3.19" speed="5.14"/>
        <maxDRAC time="731.80" position="-4.28,0.45" type="10" value="3.21" speed="6.07"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="723.50" end="735.60" ego="av432" foe="sumo440">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="725.30" position="2.17,0.83" type="12" value="3.05" speed="7.52"/>
        <PET time="733.48" position="2.17,0.83" type="17" value="7.45" speed="8.30"/>
    </conflict>
    <conflict begin="725.80" end="744.90" ego="av433" foe="av438">
        <minTTC time="731.10" position="-5.25,1.90" type="10" value="3.19" speed="4.34"/>
        <maxDRAC time="731.80" position="-4.28,0.45" type="11" value="3.21" speed="5.23"/>
        <PET time="739.17" position="-5.25,1.90" type="17" value="6.02" speed="8.30"/>
    </conflict>
    <conflict begin="736.60" end="745.90" ego="sumo445" foe="av443">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="738.90" position="-1.75,6.18" type="11" value="2.97" speed="12.43"/>
        <PET time="745.06" position="-0.85,5.25" type="17" value="0.07" speed="8.80"/>
    </conflict>
    <conflict begin="742.20" end="758.00" ego="av444" foe="av450">
        <minTTC time="747.30" position="-6.18,-5.25" type="10" value="2.76" speed="5.77"/>
        <maxDRAC time="746.60" position="-6.18,-5.25" type="10" value="0.90" speed="4.46"/>
        <PET time="750.21" position="-6.17,-5.25" type="17" value="0.33" speed="8.30"/>
    </conflict>
    <conflict begin="741.40" end="757.40" ego="av447" foe="av449">
        <minTTC time="748.40" position="5.25,4.32" type="13" value="1.01" speed="7.08"/>
        <maxDRAC time="748.40" position="5.25,4.32" type="13" value="3.50" speed="7.08"/>
        <PET time="752.20" position="5.25,4.32" type="17" value="1.69" speed="7.26"/>
    </conflict>
    <conflict begin="736.60" end="745.90" ego="av443" foe="sumo445">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="738.90" position="-1.75,6.18" type="10" value="2.97" speed="8.30"/>
        <PET time="745.06" position="-0.85,5.25" type="17" value="0.07" speed="8.28"/>
    </conflict>
    <conflict begin="741.40" end="757.40" ego="av449" foe="av447">
        <minTTC time="748.40" position="5.25,4.32" type="12" value="1.01" speed="5.06"/>
        <maxDRAC time="748.40" position="5.25,4.32" type="12" value="3.50" speed="5.06"/>
        <PET time="752.20" position="5.25,4.32" type="17" value="1.69" speed="8.23"/>
    </conflict>
    <conflict begin="742.20" end="755.00" ego="av450" foe="av444">
        <minTTC time="747.30" position="-6.18,-5.25" type="11" value="2.76" speed="5.38"/>
        <maxDRAC time="746.60" position="-6.18,-5.25" type="11" value="0.90" speed="5.91"/>
        <PET time="750.21" position="-6.17,-5.25" type="17" value="0.33" speed="6.29"/>
    </conflict>
    <conflict begin="748.60" end="763.20" ego="av454" foe="av451">
        <minTTC time="749.50" position="-5.25,-4.32" type="10" value="5.42" speed="8.30"/>
        <maxDRAC time="754.60" position="-6.17,-5.25" type="11" value="1.31" speed="5.73"/>
        <PET time="757.85" position="-5.25,-4.32" type="17" value="0.99" speed="8.26"/>
    </conflict>
    <conflict begin="751.60" end="763.80" ego="av455" foe="av451">
        <minTTC time="756.60" position="-6.18,-5.25" type="11" value="1.86" speed="7.94"/>
        <maxDRAC time="756.60" position="-6.18,-5.25" type="11" value="2.13" speed="7.94"/>
        <PET time="759.80" position="-6.18,-5.25" type="17" value="1.10" speed="7.36"/>
    </conflict>
    <conflict begin="748.60" end="763.20" ego="av451" foe="av454">
        <minTTC time="749.50" position="-5.25,-4.32" type="11" value="5.42" speed="3.92"/>
        <maxDRAC time="754.60" position="-6.17,-5.25" type="10" value="1.31" speed="3.08"/>
        <PET time="757.85" position="-5.25,-4.32" type="17" value="0.99" speed="8.27"/>
    </conflict>
    <conflict begin="751.60" end="767.20" ego="av451" foe="av455">
        <minTTC time="756.60" position="-6.18,-5.25" type="10" value="1.86" speed="7.15"/>
        <maxDRAC time="756.60" position="-6.18,-5.25" type="10" value="2.13" speed="7.15"/>
        <PET time="759.80" position="-6.18,-5.25" type="17" value="1.10" speed="8.29"/>
    </conflict>
    <conflict begin="754.20" end="777.10" ego="av459" foe="av456">
        <minTTC time="762.90" position="-5.25,0.21" type="11" value="3.31" speed="4.64"/>
        <maxDRAC time="755.00" position="-6.27,-1.12" type="10" value="1.69" speed="8.30"/>
        <PET time="768.20" position="-6.27,-1.12" type="17" value="1.01" speed="8.30"/>
    </conflict>
    <conflict begin="754.20" end="776.90" ego="av459" foe="sumo458">
        <minTTC time="763.70" position="-5.25,-4.35" type="11" value="3.04" speed="5.22"/>
        <maxDRAC time="755.10" position="-6.18,-1.75" type="10" value="1.06" speed="8.30"/>
        <PET time="769.22" position="-6.17,-5.25" type="17" value="1.48" speed="8.30"/>
    </conflict>
    <conflict begin="759.80" end="776.90" ego="av463" foe="sumo458">
        <minTTC time="766.20" position="4.32,-5.25" type="10" value="80.19" speed="5.50"/>
        <maxDRAC time="764.20" position="4.32,-5.25" type="10" value="0.47" speed="8.10"/>
        <PET time="771.88" position="5.25,-6.15" type="17" value="0.05" speed="7.46"/>
    </conflict>
    <conflict begin="759.80" end="780.70" ego="av463" foe="sumo461">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="764.60" position="5.25,-1.87" type="11" value="0.02" speed="5.73"/>
        <PET time="774.68" position="4.28,-0.45" type="17" value="1.24" speed="8.30"/>
    </conflict>
    <conflict begin="763.20" end="779.30" ego="sumo468" foe="av463">
        <minTTC time="764.00" position="6.17,5.25" type="11" value="3.55" speed="12.34"/>
        <maxDRAC time="765.00" position="6.17,5.25" type="11" value="1.47" speed="10.04"/>
        <PET time="775.69" position="6.17,5.25" type="17" value="1.49" speed="6.46"/>
    </conflict>
    <conflict begin="754.20" end="772.80" ego="sumo458" foe="av459">
        <minTTC time="763.70" position="-5.25,-4.35" type="10" value="3.04" speed="3.63"/>
        <maxDRAC time="755.10" position="-6.18,-1.75" type="11" value="1.06" speed="8.02"/>
        <PET time="769.22" position="-6.17,-5.25" type="17" value="1.48" speed="6.53"/>
    </conflict>
    <conflict begin="759.80" end="779.30" ego="sumo458" foe="av463">
        <minTTC time="766.20" position="4.32,-5.25" type="11" value="80.19" speed="0.19"/>
        <maxDRAC time="764.20" position="4.32,-5.25" type="11" value="0.47" speed="4.02"/>
        <PET time="771.88" position="5.25,-6.15" type="17" value="0.05" speed="11.19"/>
    </conflict>
    <conflict begin="760.60" end="779.30" ego="av464" foe="av463">
        <minTTC time="770.00" position="4.32,-5.25" type="11" value="8.32" speed="2.83"/>
        <maxDRAC time="764.30" position="5.25,-6.18" type="10" value="1.09" speed="4.05"/>
        <PET time="774.22" position="4.32,-5.25" type="17" value="1.31" speed="8.23"/>
    </conflict>
    <conflict begin="754.20" end="772.80" ego="av456" foe="av459">
        <minTTC time="762.90" position="-5.25,0.21" type="10" value="3.31" speed="2.08"/>
        <maxDRAC time="755.00" position="-6.27,-1.12" type="11" value="1.69" speed="7.72"/>
        <PET time="768.20" position="-6.27,-1.12" type="17" value="1.01" speed="4.23"/>
    </conflict>
    <conflict begin="759.80" end="779.30" ego="sumo461" foe="av463">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="764.60" position="5.25,-1.87" type="10" value="0.02" speed="0.04"/>
        <PET time="774.68" position="4.28,-0.45" type="17" value="1.24" speed="8.49"/>
    </conflict>
    <conflict begin="760.00" end="785.60" ego="sumo466" foe="av457">
        <minTTC time="775.00" position="1.12,1.75" type="11" value="3.87" speed="2.08"/>
        <maxDRAC time="775.10" position="-3.03,0.25" type="10" value="0.83" speed="2.26"/>
        <PET time="778.51" position="-3.03,0.25" type="17" value="0.56" speed="11.10"/>
    </conflict>
    <conflict begin="760.60" end="779.30" ego="av463" foe="av464">
        <minTTC time="770.00" position="4.32,-5.25" type="10" value="8.32" speed="1.40"/>
        <maxDRAC time="764.30" position="5.25,-6.18" type="11" value="1.09" speed="7.68"/>
        <PET time="774.22" position="4.32,-5.25" type="17" value="1.31" speed="8.30"/>
    </conflict>
    <conflict begin="763.20" end="783.40" ego="av463" foe="sumo468">
        <minTTC time="764.00" position="6.17,5.25" type="10" value="3.55" speed="8.30"/>
        <maxDRAC time="765.00" position="6.17,5.25" type="10" value="1.47" speed="3.64"/>
        <PET time="775.69" position="6.17,5.25" type="17" value="1.49" speed="8.30"/>
    </conflict>
    <conflict begin="760.00" end="783.60" ego="av457" foe="sumo466">
        <minTTC time="775.00" position="1.12,1.75" type="10" value="3.87" speed="3.72"/>
        <maxDRAC time="775.10" position="-3.03,0.25" type="11" value="0.83" speed="3.09"/>
        <PET time="778.51" position="-3.03,0.25" type="17" value="0.56" speed="6.25"/>
    </conflict>
    <conflict begin="767.60" end="795.60" ego="sumo470" foe="sumo465">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="782.50" position="2.19,0.81" type="10" value="0.10" speed="0.43"/>
        <PET time="791.74" position="4.82,0.73" type="17" value="1.46" speed="6.98"/>
    </conflict>
    <conflict begin="784.50" end="794.80" ego="sumo483" foe="av477">
        <minTTC time="785.90" position="-0.18,-5.25" type="10" value="2.46" speed="14.93"/>
        <maxDRAC time="786.30" position="1.12,-6.27" type="11" value="3.78" speed="14.52"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="784.50" end="798.90" ego="sumo483" foe="sumo470">
        <minTTC time="784.90" position="0.73,-4.82" type="11" value="3.34" speed="15.04"/>
        <maxDRAC time="784.80" position="0.73,-4.82" type="11" value="0.42" speed="14.96"/>
        <PET time="795.01" position="0.73,-4.82" type="17" value="1.46" speed="6.69"/>
    </conflict>
    <conflict begin="767.60" end="798.90" ego="sumo465" foe="sumo470">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="782.50" position="2.19,0.81" type="11" value="0.10" speed="2.75"/>
        <PET time="791.74" position="4.82,0.73" type="17" value="1.46" speed="13.23"/>
    </conflict>
    <conflict begin="784.20" end="798.80" ego="sumo481" foe="av467">
        <minTTC time="790.30" position="0.21,5.25" type="11" value="3.83" speed="2.48"/>
        <maxDRAC time="787.50" position="0.21,5.25" type="11" value="0.93" speed="7.95"/>
        <PET time="793.47" position="-1.11,6.24" type="17" value="0.21" speed="10.84"/>
    </conflict>
    <conflict begin="784.20" end="794.10" ego="sumo481" foe="av473">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="787.10" position="6.18,5.25" type="11" value="3.11" speed="9.75"/>
        <PET time="791.28" position="6.18,5.25" type="17" value="2.27" speed="6.87"/>
    </conflict>
    <conflict begin="783.80" end="798.80" ego="av473" foe="sumo481">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="787.10" position="6.18,5.25" type="10" value="3.11" speed="3.33"/>
        <PET time="791.28" position="6.18,5.25" type="17" value="2.27" speed="8.30"/>
    </conflict>
    <conflict begin="784.50" end="802.20" ego="sumo470" foe="sumo483">
        <minTTC time="784.90" position="0.73,-4.82" type="10" value="3.34" speed="4.25"/>
        <maxDRAC time="784.80" position="0.73,-4.82" type="10" value="0.42" speed="4.08"/>
        <PET time="795.01" position="0.73,-4.82" type="17" value="1.46" speed="12.07"/>
    </conflict>
    <conflict begin="784.50" end="804.40" ego="sumo483" foe="av474">
        <minTTC time="791.40" position="-2.17,-0.83" type="11" value="79.95" speed="0.14"/>
        <maxDRAC time="786.90" position="-2.17,-0.83" type="11" value="1.98" speed="11.89"/>
        <PET time="797.32" position="-4.82,-0.73" type="17" value="0.45" speed="11.00"/>
    </conflict>
    <conflict begin="784.50" end="796.50" ego="av477" foe="sumo483">
        <minTTC time="785.90" position="-0.18,-5.25" type="11" value="2.46" speed="8.10"/>
        <maxDRAC time="786.30" position="1.12,-6.27" type="10" value="3.78" speed="7.32"/>
        <PET time="794.66" position="1.12,-6.27" type="17" value="5.50" speed="8.30"/>
    </conflict>
    <conflict begin="784.50" end="802.20" ego="av474" foe="sumo483">
        <minTTC time="791.40" position="-2.17,-0.83" type="10" value="79.95" speed="6.30"/>
        <maxDRAC time="786.90" position="-2.17,-0.83" type="10" value="1.98" speed="2.84"/>
        <PET time="797.32" position="-4.82,-0.73" type="17" value="0.45" speed="7.64"/>
    </conflict>
    <conflict begin="784.20" end="798.80" ego="av467" foe="sumo481">
        <minTTC time="790.30" position="0.21,5.25" type="10" value="3.83" speed="3.96"/>
        <maxDRAC time="787.50" position="0.21,5.25" type="10" value="0.93" speed="1.51"/>
        <PET time="793.47" position="-1.11,6.24" type="17" value="0.21" speed="7.49"/>
    </conflict>
    <conflict begin="790.10" end="810.30" ego="sumo486" foe="sumo487">
        <minTTC time="791.90" position="-5.25,-4.35" type="11" value="2.86" speed="13.16"/>
        <maxDRAC time="792.50" position="-5.25,-4.35" type="11" value="1.48" speed="11.70"/>
        <PET time="802.72" position="-6.15,-5.25" type="17" value="1.40" speed="13.08"/>
    </conflict>
    <conflict begin="799.00" end="811.40" ego="av488" foe="sumo476">
        <minTTC time="803.10" position="-5.25,-0.85" type="11" value="3.32" speed="8.30"/>
        <maxDRAC time="802.90" position="-5.25,-0.85" type="11" value="0.66" speed="8.30"/>
        <PET time="806.42" position="-5.25,-0.85" type="17" value="1.32" speed="8.30"/>
    </conflict>
    <conflict begin="800.60" end="813.50" ego="av491" foe="sumo489">
        <minTTC time="805.60" position="-0.25,-3.03" type="11" value="2.35" speed="7.20"/>
        <maxDRAC time="805.70" position="-0.25,-3.03" type="11" value="1.26" speed="6.88"/>
        <PET time="808.58" position="-0.25,-3.03" type="17" value="0.72" speed="7.59"/>
    </conflict>
    <conflict begin="790.10" end="806.40" ego="sumo487" foe="sumo486">
        <minTTC time="791.90" position="-5.25,-4.35" type="10" value="2.86" speed="13.13"/>
        <maxDRAC time="792.50" position="-5.25,-4.35" type="10" value="1.48" speed="12.93"/>
        <PET time="802.72" position="-6.15,-5.25" type="17" value="1.40" speed="6.68"/>
    </conflict>
    <conflict begin="799.00" end="811.40" ego="sumo476" foe="av488">
        <minTTC time="803.10" position="-5.25,-0.85" type="10" value="3.32" speed="2.83"/>
        <maxDRAC time="802.90" position="-5.25,-0.85" type="10" value="0.66" speed="2.41"/>
        <PET time="806.42" position="-5.25,-0.85" type="17" value="1.32" speed="11.00"/>
    </conflict>
    <conflict begin="795.70" end="813.50" ego="sumo484" foe="sumo489">
        <minTTC time="802.30" position="-2.65,-5.25" type="11" value="7.18" speed="1.98"/>
        <maxDRAC time="802.40" position="-1.75,-4.35" type="10" value="0.57" speed="2.11"/>
        <PET time="809.79" position="-2.65,-5.25" type="17" value="1.33" speed="7.72"/>
    </conflict>
    <conflict begin="795.70" end="816.70" ego="sumo489" foe="sumo484">
        <minTTC time="802.30" position="-2.65,-5.25" type="10" value="7.18" speed="5.07"/>
        <maxDRAC time="802.40" position="-1.75,-4.35" type="11" value="0.57" speed="4.62"/>
        <PET time="809.79" position="-2.65,-5.25" type="17" value="1.33" speed="12.68"/>
    </conflict>
    <conflict begin="800.60" end="815.10" ego="sumo489" foe="av491">
        <minTTC time="805.60" position="-0.25,-3.03" type="10" value="2.35" speed="3.48"/>
        <maxDRAC time="805.70" position="-0.25,-3.03" type="10" value="1.26" speed="3.73"/>
        <PET time="808.58" position="-0.25,-3.03" type="17" value="0.72" speed="11.21"/>
    </conflict>
    <conflict begin="799.00" end="816.70" ego="av488" foe="sumo484">
        <minTTC time="803.40" position="-5.25,-4.35" type="11" value="3.44" speed="8.30"/>
        <maxDRAC time="803.60" position="-6.17,-5.25" type="10" value="1.16" speed="8.30"/>
        <PET time="809.07" position="-6.17,-5.25" type="17" value="1.47" speed="8.30"/>
    </conflict>
    <conflict begin="800.60" end="816.70" ego="av491" foe="sumo484">
        <minTTC time="808.40" position="-0.21,-5.25" type="12" value="3.10" speed="7.08"/>
        <maxDRAC time="803.50" position="1.11,-6.24" type="11" value="0.56" speed="8.30"/>
        <PET time="810.20" position="-0.21,-5.25" type="17" value="1.28" speed="8.30"/>
    </conflict>
    <conflict begin="803.80" end="818.00" ego="sumo489" foe="sumo496">
        <minTTC time="805.60" position="-2.65,-1.75" type="10" value="2.15" speed="3.48"/>
        <maxDRAC time="805.70" position="-2.65,-1.75" type="10" value="3.30" speed="3.73"/>
        <PET time="814.53" position="-2.65,-1.75" type="17" value="6.45" speed="12.66"/>
    </conflict>
    <conflict begin="799.00" end="812.70" ego="sumo484" foe="av488">
        <minTTC time="803.40" position="-5.25,-4.35" type="10" value="3.44" speed="3.92"/>
        <maxDRAC time="803.60" position="-6.17,-5.25" type="11" value="1.16" speed="3.97"/>
        <PET time="809.07" position="-6.17,-5.25" type="17" value="1.47" speed="6.76"/>
    </conflict>
    <conflict begin="800.60" end="815.10" ego="sumo484" foe="av491">
        <minTTC time="808.40" position="-0.21,-5.25" type="13" value="3.10" speed="2.67"/>
        <maxDRAC time="803.50" position="1.11,-6.24" type="10" value="0.56" speed="4.16"/>
        <PET time="810.20" position="-0.21,-5.25" type="17" value="1.28" speed="8.26"/>
    </conflict>
    <conflict begin="803.00" end="823.20" ego="sumo493" foe="av494">
        <minTTC time="809.50" position="-2.65,-5.25" type="10" value="10.35" speed="2.76"/>
        <maxDRAC time="805.40" position="-2.65,-5.25" type="10" value="0.55" speed="2.74"/>
        <PET time="818.42" position="-1.75,-4.33" type="17" value="1.21" speed="6.89"/>
    </conflict>
    <conflict begin="803.00" end="823.20" ego="av494" foe="sumo493">
        <minTTC time="809.50" position="-2.65,-5.25" type="11" value="10.35" speed="2.35"/>
        <maxDRAC time="805.40" position="-2.65,-5.25" type="11" value="0.55" speed="6.64"/>
        <PET time="818.42" position="-1.75,-4.33" type="17" value="1.21" speed="8.30"/>
    </conflict>
    <conflict begin="803.80" end="813.50" ego="sumo496" foe="sumo489">
        <minTTC time="805.60" position="-2.65,-1.75" type="11" value="2.15" speed="14.51"/>
        <maxDRAC time="805.70" position="-2.65,-1.75" type="11" value="3.30" speed="14.06"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="811.40" end="826.50" ego="av500" foe="sumo502">
        <minTTC time="817.40" position="-5.25,6.17" type="10" value="3.72" speed="8.10"/>
        <maxDRAC time="811.40" position="-5.25,6.18" type="10" value="1.96" speed="8.30"/>
        <PET time="820.31" position="-4.35,5.25" type="17" value="0.13" speed="8.16"/>
    </conflict>
    <conflict begin="808.60" end="830.10" ego="sumo502" foe="sumo498">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="808.60" position="-6.15,-1.75" type="10" value="1.06" speed="14.12"/>
        <PET time="822.55" position="-6.15,-1.75" type="17" value="1.45" speed="12.80"/>
    </conflict>
    <conflict begin="811.40" end="826.20" ego="sumo502" foe="av500">
        <minTTC time="817.40" position="-5.25,6.17" type="11" value="3.72" speed="1.22"/>
        <maxDRAC time="811.40" position="-5.25,6.18" type="11" value="1.96" speed="10.31"/>
        <PET time="820.31" position="-4.35,5.25" type="17" value="0.13" speed="8.41"/>
    </conflict>
    <conflict begin="808.60" end="826.50" ego="sumo498" foe="sumo502">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="808.60" position="-6.15,-1.75" type="11" value="1.06" speed="8.19"/>
        <PET time="822.55" position="-6.15,-1.75" type="17" value="1.45" speed="6.56"/>
    </conflict>
    <conflict begin="818.50" end="840.00" ego="sumo506" foe="sumo507">
        <minTTC time="824.40" position="-6.24,-1.11" type="10" value="8.22" speed="2.60"/>
        <maxDRAC time="828.40" position="-6.24,-1.11" type="10" value="1.43" speed="3.10"/>
        <PET time="832.52" position="-6.24,-1.11" type="17" value="1.47" speed="13.65"/>
    </conflict>
    <conflict begin="828.60" end="840.30" ego="av508" foe="av509">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <PET time="835.38" position="1.12,-6.27" type="17" value="0.72" speed="8.30"/>
    </conflict>
    <conflict begin="828.60" end="840.30" ego="av509" foe="av508">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <PET time="835.38" position="1.12,-6.27" type="17" value="0.72" speed="6.19"/>
    </conflict>
    <conflict begin="818.50" end="836.60" ego="sumo507" foe="sumo506">
        <minTTC time="824.40" position="-6.24,-1.11" type="11" value="8.22" speed="2.42"/>
        <maxDRAC time="828.40" position="-6.24,-1.11" type="11" value="1.43" speed="5.06"/>
        <PET time="832.52" position="-6.24,-1.11" type="17" value="1.47" speed="6.62"/>
    </conflict>
    <conflict begin="833.80" end="848.60" ego="av510" foe="sumo514">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="836.30" position="1.75,4.32" type="10" value="2.31" speed="8.30"/>
        <PET time="842.73" position="1.75,4.32" type="17" value="1.16" speed="1.58"/>
    </conflict>
    <conflict begin="833.80" end="849.40" ego="sumo514" foe="av510">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="836.30" position="1.75,4.32" type="11" value="2.31" speed="11.89"/>
        <PET time="842.73" position="1.75,4.32" type="17" value="1.16" speed="9.40"/>
    </conflict>
    <conflict begin="837.40" end="850.30" ego="sumo518" foe="av516">
        <minTTC time="845.70" position="0.85,-5.25" type="12" value="1.53" speed="2.69"/>
        <maxDRAC time="837.70" position="1.75,-6.17" type="11" value="1.61" speed="10.79"/>
        <PET time="849.25" position="0.85,-5.25" type="17" value="0.15" speed="6.82"/>
    </conflict>
    <conflict begin="842.30" end="855.80" ego="sumo523" foe="sumo518">
        <minTTC time="843.60" position="1.75,0.85" type="10" value="12.49" speed="10.09"/>
        <maxDRAC time="842.30" position="1.75,0.85" type="10" value="0.59" speed="10.14"/>
        <PET time="852.15" position="2.65,5.25" type="17" value="1.37" speed="7.70"/>
    </conflict>
    <conflict begin="842.30" end="859.00" ego="sumo518" foe="sumo523">
        <minTTC time="843.60" position="1.75,0.85" type="11" value="12.49" speed="0.94"/>
        <maxDRAC time="842.30" position="1.75,0.85" type="11" value="0.59" speed="4.05"/>
        <PET time="852.15" position="2.65,5.25" type="17" value="1.37" speed="11.21"/>
    </conflict>
    <conflict begin="843.00" end="860.80" ego="sumo517" foe="av521">
        <minTTC time="849.00" position="-5.25,-4.32" type="11" value="3.30" speed="1.46"/>
        <maxDRAC time="849.10" position="-6.15,-5.25" type="10" value="1.20" speed="1.48"/>
        <PET time="852.23" position="-6.15,-5.25" type="17" value="0.33" speed="9.06"/>
    </conflict>
    <conflict begin="857.00" end="865.60" ego="sumo529" foe="av524">
        <minTTC time="858.70" position="-1.12,-1.75" type="11" value="2.34" speed="14.51"/>
        <maxDRAC time="858.70" position="-1.12,-1.75" type="11" value="3.10" speed="14.51"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="837.40" end="850.30" ego="av516" foe="sumo518">
        <minTTC time="845.70" position="0.85,-5.25" type="13" value="1.53" speed="4.25"/>
        <maxDRAC time="837.70" position="1.75,-6.17" type="10" value="1.61" speed="8.30"/>
        <PET time="849.25" position="0.85,-5.25" type="17" value="0.15" speed="7.68"/>
    </conflict>
    <conflict begin="843.00" end="856.90" ego="av521" foe="sumo517">
        <minTTC time="849.00" position="-5.25,-4.32" type="10" value="3.30" speed="6.47"/>
        <maxDRAC time="849.10" position="-6.15,-5.25" type="11" value="1.20" speed="5.97"/>
        <PET time="852.23" position="-6.15,-5.25" type="17" value="0.33" speed="8.21"/>
    </conflict>
    <conflict begin="857.00" end="867.60" ego="sumo529" foe="av525">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="858.90" position="-6.18,-1.75" type="11" value="3.72" speed="13.93"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="843.00" end="869.30" ego="sumo519" foe="av521">
        <minTTC time="853.30" position="6.49,-6.95" type="3" value="1.41" speed="5.44"/>
        <maxDRAC time="853.30" position="6.49,-6.95" type="3" value="1.01" speed="5.44"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="843.00" end="869.30" ego="av521" foe="sumo519">
        <minTTC time="853.30" position="6.49,-6.95" type="2" value="1.41" speed="8.29"/>
        <maxDRAC time="853.30" position="6.49,-6.95" type="2" value="1.01" speed="8.29"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="857.00" end="869.70" ego="sumo528" foe="sumo529">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="857.10" position="1.75,-2.65" type="11" value="3.11" speed="12.78"/>
        <PET time="868.09" position="0.85,-1.75" type="17" value="4.26" speed="16.40"/>
    </conflict>
    <conflict begin="857.00" end="869.70" ego="sumo529" foe="sumo528">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="857.10" position="1.75,-2.65" type="10" value="3.11" speed="14.49"/>
        <PET time="868.09" position="0.85,-1.75" type="17" value="4.26" speed="8.27"/>
    </conflict>
    <conflict begin="857.00" end="870.60" ego="sumo529" foe="av526">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="859.30" position="-6.18,-1.75" type="11" value="3.36" speed="12.20"/>
        <PET time="866.72" position="-6.17,-1.75" type="17" value="1.63" speed="6.41"/>
    </conflict>
    <conflict begin="859.80" end="870.60" ego="av527" foe="av526">
        <minTTC time="863.30" position="-6.18,-5.25" type="11" value="3.07" speed="8.30"/>
        <maxDRAC time="862.70" position="-5.25,-4.32" type="10" value="2.13" speed="8.30"/>
        <PET time="866.76" position="-6.18,-5.25" type="17" value="1.25" speed="7.97"/>
    </conflict>
    <conflict begin="860.70" end="876.40" ego="sumo530" foe="sumo531">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="862.30" position="-1.75,6.15" type="10" value="3.50" speed="11.43"/>
        <PET time="872.04" position="-0.85,1.75" type="17" value="1.49" speed="8.29"/>
    </conflict>
    <conflict begin="863.80" end="873.00" ego="sumo530" foe="av532">
        <minTTC time="870.40" position="5.25,0.85" type="10" value="2.48" speed="3.28"/>
        <maxDRAC time="863.90" position="6.18,5.25" type="11" value="2.05" speed="10.76"/>
        <PET time="872.21" position="5.25,0.85" type="17" value="0.19" speed="8.29"/>
    </conflict>
    <conflict begin="857.00" end="872.20" ego="av524" foe="sumo529">
        <minTTC time="858.70" position="-1.12,-1.75" type="10" value="2.34" speed="5.47"/>
        <maxDRAC time="858.70" position="-1.12,-1.75" type="10" value="3.10" speed="5.47"/>
        <PET time="867.76" position="-1.12,-1.75" type="17" value="7.92" speed="8.30"/>
    </conflict>
    <conflict begin="860.70" end="878.40" ego="sumo531" foe="sumo530">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="862.30" position="-1.75,6.15" type="11" value="3.50" speed="12.70"/>
        <PET time="872.04" position="-0.85,1.75" type="17" value="1.49" speed="11.78"/>
    </conflict>
    <conflict begin="863.80" end="873.00" ego="av532" foe="sumo530">
        <minTTC time="870.40" position="5.25,0.85" type="11" value="2.48" speed="5.25"/>
        <maxDRAC time="863.90" position="6.18,5.25" type="10" value="2.05" speed="8.30"/>
        <PET time="872.21" position="5.25,0.85" type="17" value="0.19" speed="8.30"/>
    </conflict>
    <conflict begin="857.00" end="874.20" ego="av525" foe="sumo529">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="858.90" position="-6.18,-1.75" type="10" value="3.72" speed="3.90"/>
        <PET time="866.72" position="-6.17,-1.75" type="17" value="4.64" speed="8.30"/>
    </conflict>
    <conflict begin="857.00" end="874.40" ego="av526" foe="sumo529">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="859.30" position="-6.18,-1.75" type="10" value="3.36" speed="7.92"/>
        <PET time="866.72" position="-6.17,-1.75" type="17" value="1.63" speed="8.30"/>
    </conflict>
    <conflict begin="859.80" end="874.00" ego="av526" foe="av527">
        <minTTC time="863.30" position="-6.18,-5.25" type="10" value="3.07" speed="5.35"/>
        <maxDRAC time="862.70" position="-5.25,-4.32" type="11" value="2.13" speed="7.59"/>
        <PET time="866.76" position="-6.18,-5.25" type="17" value="1.25" speed="8.30"/>
    </conflict>
    <conflict begin="877.40" end="892.30" ego="sumo540" foe="av541">
        <minTTC time="885.80" position="-4.35,5.25" type="12" value="0.56" speed="5.77"/>
        <maxDRAC time="884.50" position="-4.35,5.25" type="10" value="1.40" speed="3.23"/>
        <PET time="886.35" position="-4.35,5.25" type="17" value="0.03" speed="8.35"/>
    </conflict>
    <conflict begin="883.90" end="900.00" ego="av545" foe="sumo548">
        <minTTC time="886.00" position="-4.28,0.45" type="10" value="2.49" speed="6.08"/>
        <maxDRAC time="886.10" position="-4.28,0.45" type="10" value="2.47" speed="6.00"/>
        <PET time="895.99" position="-5.25,1.87" type="17" value="1.05" speed="7.07"/>
    </conflict>
    <conflict begin="883.90" end="903.00" ego="sumo548" foe="av545">
        <minTTC time="886.00" position="-4.28,0.45" type="11" value="2.49" speed="13.63"/>
        <maxDRAC time="886.10" position="-4.28,0.45" type="11" value="2.47" speed="13.18"/>
        <PET time="895.99" position="-5.25,1.87" type="17" value="1.05" speed="12.86"/>
    </conflict>
    <conflict begin="883.90" end="901.60" ego="sumo548" foe="av546">
        <minTTC time="891.30" position="1.12,-6.27" type="11" value="2.07" speed="1.38"/>
        <maxDRAC time="886.10" position="1.12,-6.27" type="11" value="3.15" speed="13.18"/>
        <PET time="894.69" position="-0.18,-5.25" type="17" value="0.94" speed="10.36"/>
    </conflict>
    <conflict begin="883.90" end="900.00" ego="av546" foe="sumo548">
        <minTTC time="891.30" position="1.12,-6.27" type="10" value="2.07" speed="4.09"/>
        <maxDRAC time="886.10" position="1.12,-6.27" type="10" value="3.15" speed="8.30"/>
        <PET time="894.69" position="-0.18,-5.25" type="17" value="0.94" speed="6.97"/>
    </conflict>
    <conflict begin="877.40" end="892.70" ego="av541" foe="sumo540">
        <minTTC time="885.80" position="-4.35,5.25" type="13" value="0.56" speed="6.65"/>
        <maxDRAC time="884.50" position="-4.35,5.25" type="11" value="1.40" speed="6.13"/>
        <PET time="886.35" position="-4.35,5.25" type="17" value="0.03" speed="8.30"/>
    </conflict>
    <conflict begin="885.80" end="907.30" ego="av546" foe="sumo549">
        <minTTC time="892.30" position="5.25,-6.17" type="10" value="71.98" speed="1.93"/>
        <maxDRAC time="888.20" position="5.25,-6.18" type="10" value="3.53" speed="8.30"/>
        <PET time="897.95" position="5.25,-6.18" type="17" value="1.48" speed="8.30"/>
    </conflict>
    <conflict begin="887.70" end="911.00" ego="sumo551" foe="sumo553">
        <minTTC time="888.20" position="2.65,1.75" type="11" value="3.72" speed="12.87"/>
        <maxDRAC time="889.90" position="1.75,0.85" type="10" value="1.07" speed="12.64"/>
        <PET time="906.57" position="1.75,0.85" type="17" value="1.48" speed="12.28"/>
    </conflict>
    <conflict begin="887.70" end="911.00" ego="sumo553" foe="sumo551">
        <minTTC time="888.20" position="2.65,1.75" type="10" value="3.72" speed="13.71"/>
        <maxDRAC time="889.90" position="1.75,0.85" type="11" value="1.07" speed="8.65"/>
        <PET time="906.57" position="1.75,0.85" type="17" value="1.48" speed="8.51"/>
    </conflict>
    <conflict begin="887.00" end="903.00" ego="sumo550" foe="av545">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="889.40" position="-6.18,-1.75" type="11" value="3.54" speed="12.82"/>
        <PET time="899.62" position="-6.18,-1.75" type="17" value="2.12" speed="4.13"/>
    </conflict>
    <conflict begin="887.00" end="907.30" ego="sumo550" foe="sumo549">
        <minTTC time="899.50" position="4.35,-1.75" type="13" value="2.76" speed="3.97"/>
        <maxDRAC time="888.30" position="5.25,-2.65" type="10" value="3.06" speed="13.39"/>
        <PET time="902.32" position="4.35,-1.75" type="17" value="1.55" speed="7.49"/>
    </conflict>
    <conflict begin="904.40" end="914.30" ego="sumo564" foe="av552">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="906.00" position="1.12,1.75" type="11" value="3.23" speed="14.63"/>
        <PET time="912.84" position="1.12,1.75" type="17" value="4.31" speed="7.99"/>
    </conflict>
    <conflict begin="887.00" end="908.40" ego="av545" foe="sumo550">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="889.40" position="-6.18,-1.75" type="10" value="3.54" speed="4.26"/>
        <PET time="899.62" position="-6.18,-1.75" type="17" value="2.12" speed="8.30"/>
    </conflict>
    <conflict begin="885.80" end="901.60" ego="sumo549" foe="av546">
        <minTTC time="892.30" position="5.25,-6.17" type="11" value="71.98" speed="0.07"/>
        <maxDRAC time="888.20" position="5.25,-6.18" type="11" value="3.53" speed="12.74"/>
        <PET time="897.95" position="5.25,-6.18" type="17" value="1.48" speed="4.54"/>
    </conflict>
    <conflict begin="887.00" end="907.30" ego="sumo549" foe="sumo550">
        <minTTC time="899.50" position="4.35,-1.75" type="12" value="2.76" speed="2.74"/>
        <maxDRAC time="888.30" position="5.25,-2.65" type="11" value="3.06" speed="12.29"/>
        <PET time="902.32" position="4.35,-1.75" type="17" value="1.55" speed="7.62"/>
    </conflict>
    <conflict begin="904.40" end="919.40" ego="sumo564" foe="av559">
        <minTTC time="911.50" position="-0.10,3.65" type="10" value="2.64" speed="3.60"/>
        <maxDRAC time="905.80" position="3.62,1.75" type="11" value="3.55" speed="15.50"/>
        <PET time="914.48" position="-0.10,3.65" type="17" value="1.01" speed="11.46"/>
    </conflict>
    <conflict begin="904.40" end="919.40" ego="av559" foe="sumo564">
        <minTTC time="911.50" position="-0.10,3.65" type="11" value="2.64" speed="3.52"/>
        <maxDRAC time="905.80" position="3.62,1.75" type="10" value="3.55" speed="5.36"/>
        <PET time="914.48" position="-0.10,3.65" type="17" value="1.01" speed="7.62"/>
    </conflict>
    <conflict begin="904.10" end="919.40" ego="av552" foe="sumo564">
        <minTTC time="904.10" position="1.12,1.75" type="10" value="3.94" speed="2.92"/>
        <maxDRAC time="906.00" position="1.12,1.75" type="10" value="3.23" speed="1.24"/>
        <PET time="912.84" position="1.12,1.75" type="17" value="4.31" speed="8.30"/>
    </conflict>
    <conflict begin="916.00" end="934.00" ego="sumo571" foe="sumo568">
        <minTTC time="917.30" position="1.75,-6.15" type="10" value="5.06" speed="11.51"/>
        <maxDRAC time="919.40" position="0.85,-1.75" type="11" value="1.83" speed="10.25"/>
        <PET time="927.15" position="1.75,-2.65" type="17" value="1.24" speed="12.88"/>
    </conflict>
    <conflict begin="917.80" end="934.00" ego="av569" foe="sumo568">
        <minTTC time="921.70" position="1.75,4.32" type="10" value="3.38" speed="8.28"/>
        <maxDRAC time="921.80" position="2.65,5.25" type="11" value="1.01" speed="8.10"/>
        <PET time="929.14" position="2.65,5.25" type="17" value="0.18" speed="8.29"/>
    </conflict>
    <conflict begin="927.40" end="935.60" ego="av575" foe="sumo576">
        <minTTC time="933.00" position="5.25,0.85" type="11" value="1.82" speed="8.30"/>
        <maxDRAC time="928.70" position="6.18,1.75" type="10" value="2.37" speed="8.30"/>
        <PET time="934.82" position="5.25,0.85" type="17" value="0.42" speed="8.30"/>
    </conflict>
    <conflict begin="921.80" end="936.30" ego="av573" foe="sumo574">
        <minTTC time="928.70" position="0.10,-3.65" type="11" value="2.31" speed="4.75"/>
        <maxDRAC time="921.80" position="-3.62,-1.75" type="10" value="1.76" speed="8.30"/>
        <PET time="930.68" position="0.10,-3.65" type="17" value="0.34" speed="8.30"/>
    </conflict>
    <conflict begin="916.00" end="931.30" ego="sumo568" foe="sumo571">
        <minTTC time="917.30" position="1.75,-6.15" type="11" value="5.06" speed="8.29"/>
        <maxDRAC time="919.40" position="0.85,-1.75" type="10" value="1.83" speed="6.44"/>
        <PET time="927.15" position="1.75,-2.65" type="17" value="1.24" speed="7.87"/>
    </conflict>
    <conflict begin="917.80" end="935.80" ego="sumo568" foe="av569">
        <minTTC time="921.70" position="1.75,4.32" type="11" value="3.38" speed="6.74"/>
        <maxDRAC time="921.80" position="2.65,5.25" type="10" value="1.01" speed="6.96"/>
        <PET time="929.14" position="2.65,5.25" type="17" value="0.18" speed="10.98"/>
    </conflict>
    <conflict begin="921.80" end="936.30" ego="sumo574" foe="av573">
        <minTTC time="928.70" position="0.10,-3.65" type="10" value="2.31" speed="4.19"/>
        <maxDRAC time="921.80" position="-3.62,-1.75" type="11" value="1.76" speed="12.33"/>
        <PET time="930.68" position="0.10,-3.65" type="17" value="0.34" speed="9.55"/>
    </conflict>
    <conflict begin="927.40" end="935.60" ego="sumo576" foe="av575">
        <minTTC time="933.00" position="5.25,0.85" type="10" value="1.82" speed="3.96"/>
        <maxDRAC time="928.70" position="6.18,1.75" type="11" value="2.37" speed="10.64"/>
        <PET time="934.82" position="5.25,0.85" type="17" value="0.42" speed="6.94"/>
    </conflict>
    <conflict begin="936.60" end="950.60" ego="sumo584" foe="av579">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="938.80" position="-4.33,1.75" type="11" value="2.50" speed="13.09"/>
        <PET time="945.77" position="-4.33,1.75" type="17" value="1.18" speed="8.57"/>
    </conflict>
    <conflict begin="937.80" end="952.00" ego="sumo587" foe="av581">
        <minTTC time="939.90" position="-0.85,5.25" type="10" value="5.32" speed="13.24"/>
        <maxDRAC time="940.00" position="-1.75,6.18" type="11" value="3.02" speed="12.79"/>
        <PET time="948.03" position="-1.75,6.17" type="17" value="1.53" speed="6.82"/>
    </conflict>
    <conflict begin="937.80" end="955.60" ego="av581" foe="sumo587">
        <minTTC time="939.90" position="-0.85,5.25" type="11" value="5.32" speed="8.30"/>
        <maxDRAC time="940.00" position="-1.75,6.18" type="10" value="3.02" speed="8.30"/>
        <PET time="948.03" position="-1.75,6.17" type="17" value="1.53" speed="8.30"/>
    </conflict>
    <conflict begin="936.60" end="951.70" ego="av579" foe="sumo584">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="938.80" position="-4.33,1.75" type="10" value="2.50" speed="8.30"/>
        <PET time="945.77" position="-4.33,1.75" type="17" value="1.18" speed="8.30"/>
    </conflict>
    <conflict begin="944.00" end="957.70" ego="av588" foe="av589">
        <minTTC time="948.20" position="6.27,1.12" type="10" value="2.23" speed="8.30"/>
        <maxDRAC time="948.30" position="6.27,1.12" type="10" value="1.63" speed="8.30"/>
        <PET time="952.98" position="6.27,1.12" type="17" value="0.96" speed="8.30"/>
    </conflict>
    <conflict begin="944.00" end="957.70" ego="av589" foe="av588">
        <minTTC time="948.20" position="6.27,1.12" type="11" value="2.23" speed="8.10"/>
        <maxDRAC time="948.30" position="6.27,1.12" type="11" value="1.63" speed="7.68"/>
        <PET time="952.98" position="6.27,1.12" type="17" value="0.96" speed="7.02"/>
    </conflict>
    <conflict begin="959.40" end="970.50" ego="av595" foe="av593">
        <minTTC time="963.50" position="5.25,-1.90" type="11" value="2.99" speed="8.30"/>
        <maxDRAC time="964.10" position="4.28,-0.45" type="10" value="3.64" speed="8.28"/>
        <PET time="967.48" position="5.25,-1.90" type="17" value="2.07" speed="8.30"/>
    </conflict>
    <conflict begin="959.40" end="974.10" ego="av593" foe="av595">
        <minTTC time="963.50" position="5.25,-1.90" type="10" value="2.99" speed="8.01"/>
        <maxDRAC time="964.10" position="4.28,-0.45" type="11" value="3.64" speed="7.47"/>
        <PET time="967.48" position="5.25,-1.90" type="17" value="2.07" speed="8.30"/>
    </conflict>
    <conflict begin="965.20" end="978.50" ego="sumo602" foe="sumo600">
        <minTTC time="965.90" position="-2.65,-5.25" type="11" value="2.82" speed="16.47"/>
        <maxDRAC time="966.00" position="-1.75,-4.35" type="10" value="1.52" speed="16.45"/>
        <PET time="974.72" position="-2.65,-5.25" type="17" value="1.21" speed="7.51"/>
    </conflict>
    <conflict begin="965.20" end="981.60" ego="sumo600" foe="sumo602">
        <minTTC time="965.90" position="-2.65,-5.25" type="10" value="2.82" speed="13.58"/>
        <maxDRAC time="966.00" position="-1.75,-4.35" type="11" value="1.52" speed="13.16"/>
        <PET time="974.72" position="-2.65,-5.25" type="17" value="1.21" speed="13.60"/>
    </conflict>
    <conflict begin="969.30" end="985.20" ego="sumo602" foe="sumo605">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="973.10" position="1.75,-6.15" type="10" value="1.51" speed="2.23"/>
        <PET time="977.60" position="1.75,-6.15" type="17" value="1.41" speed="13.81"/>
    </conflict>
    <conflict begin="975.10" end="985.20" ego="sumo611" foe="sumo605">
        <minTTC time="977.10" position="3.65,0.10" type="11" value="2.06" speed="13.73"/>
        <maxDRAC time="977.20" position="3.65,0.10" type="11" value="3.02" speed="13.37"/>
        <PET time="984.06" position="3.65,0.10" type="17" value="4.81" speed="7.53"/>
    </conflict>
    <conflict begin="975.10" end="987.30" ego="sumo611" foe="av604">
        <minTTC time="977.20" position="6.27,1.12" type="11" value="1.81" speed="13.37"/>
        <maxDRAC time="977.30" position="6.27,1.12" type="11" value="3.63" speed="12.92"/>
        <PET time="983.48" position="6.27,1.12" type="17" value="2.91" speed="6.97"/>
    </conflict>
    <conflict begin="969.30" end="981.60" ego="sumo605" foe="sumo602">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="973.10" position="1.75,-6.15" type="11" value="1.51" speed="6.96"/>
        <PET time="977.60" position="1.75,-6.15" type="17" value="1.41" speed="6.50"/>
    </conflict>
    <conflict begin="975.10" end="986.00" ego="sumo605" foe="sumo611">
        <minTTC time="977.10" position="3.65,0.10" type="10" value="2.06" speed="3.28"/>
        <maxDRAC time="977.20" position="3.65,0.10" type="10" value="3.02" speed="3.50"/>
        <PET time="984.06" position="3.65,0.10" type="17" value="4.81" speed="12.54"/>
    </conflict>
    <conflict begin="982.20" end="993.10" ego="av613" foe="sumo610">
        <minTTC time="985.90" position="-6.15,-5.25" type="11" value="2.88" speed="8.30"/>
        <maxDRAC time="982.20" position="-5.25,-4.32" type="10" value="0.81" speed="8.30"/>
        <PET time="988.78" position="-6.15,-5.25" type="17" value="0.75" speed="8.08"/>
    </conflict>
    <conflict begin="975.10" end="993.80" ego="sumo611" foe="sumo609">
        <minTTC time="982.40" position="1.75,-3.60" type="10" value="5.08" speed="2.05"/>
        <maxDRAC time="977.40" position="3.65,0.10" type="11" value="3.19" speed="12.49"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="975.10" end="990.90" ego="sumo609" foe="sumo611">
        <minTTC time="982.40" position="1.75,-3.60" type="11" value="5.08" speed="4.03"/>
        <maxDRAC time="977.40" position="3.65,0.10" type="10" value="3.19" speed="4.61"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="975.10" end="987.30" ego="av604" foe="sumo611">
        <minTTC time="977.20" position="6.27,1.12" type="10" value="1.81" speed="8.04"/>
        <maxDRAC time="977.30" position="6.27,1.12" type="10" value="3.63" speed="7.89"/>
        <PET time="983.48" position="6.27,1.12" type="17" value="2.91" speed="8.29"/>
    </conflict>
    <conflict begin="990.00" end="1001.40" ego="av617" foe="sumo609">
        <minTTC time="994.50" position="2.65,5.25" type="11" value="2.46" speed="8.30"/>
        <maxDRAC time="994.00" position="2.65,5.25" type="11" value="0.93" speed="8.30"/>
        <PET time="996.96" position="2.65,5.25" type="17" value="0.59" speed="5.73"/>
    </conflict>
    <conflict begin="982.20" end="996.70" ego="sumo610" foe="av613">
        <minTTC time="985.90" position="-6.15,-5.25" type="10" value="2.88" speed="5.22"/>
        <maxDRAC time="982.20" position="-5.25,-4.32" type="11" value="0.81" speed="5.50"/>
        <PET time="988.78" position="-6.15,-5.25" type="17" value="0.75" speed="9.41"/>
    </conflict>
    <conflict begin="989.40" end="1005.70" ego="sumo609" foe="av617">
        <minTTC time="994.50" position="2.65,5.25" type="10" value="2.46" speed="5.31"/>
        <maxDRAC time="994.00" position="2.65,5.25" type="10" value="0.93" speed="4.18"/>
        <PET time="996.96" position="2.65,5.25" type="17" value="0.59" speed="11.51"/>
    </conflict>
    <conflict begin="998.00" end="1012.20" ego="sumo625" foe="sumo623">
        <minTTC time="998.00" position="-0.85,1.75" type="10" value="3.70" speed="15.80"/>
        <maxDRAC time="998.20" position="-1.75,2.65" type="11" value="1.37" speed="15.22"/>
        <PET time="1008.05" position="-1.75,2.65" type="17" value="1.31" speed="7.57"/>
    </conflict>
    <conflict begin="997.80" end="1014.00" ego="sumo623" foe="av621">
        <minTTC time="1004.50" position="-5.25,2.65" type="10" value="2.41" speed="4.13"/>
        <maxDRAC time="999.40" position="-4.33,1.75" type="11" value="2.59" speed="13.86"/>
        <PET time="1007.15" position="-5.25,2.65" type="17" value="0.01" speed="11.16"/>
    </conflict>
    <conflict begin="998.00" end="1014.90" ego="sumo623" foe="sumo625">
        <minTTC time="998.00" position="-0.85,1.75" type="11" value="3.70" speed="14.26"/>
        <maxDRAC time="998.20" position="-1.75,2.65" type="10" value="1.37" speed="14.29"/>
        <PET time="1008.05" position="-1.75,2.65" type="17" value="1.31" speed="12.88"/>
    </conflict>
    <conflict begin="997.80" end="1012.20" ego="av621" foe="sumo623">
        <minTTC time="1004.50" position="-5.25,2.65" type="11" value="2.41" speed="4.81"/>
        <maxDRAC time="999.40" position="-4.33,1.75" type="10" value="2.59" speed="8.30"/>
        <PET time="1007.15" position="-5.25,2.65" type="17" value="0.01" speed="8.01"/>
    </conflict>
    <conflict begin="1007.50" end="1022.50" ego="av626" foe="sumo632">
        <minTTC time="1009.40" position="4.85,0.73" type="10" value="2.58" speed="8.30"/>
        <maxDRAC time="1010.50" position="4.85,0.73" type="10" value="3.02" speed="8.29"/>
        <PET time="1015.43" position="4.85,0.73" type="17" value="1.48" speed="8.30"/>
    </conflict>
    <conflict begin="1011.40" end="1022.50" ego="av631" foe="sumo627">
        <minTTC time="1014.90" position="-6.24,-1.11" type="11" value="3.07" speed="8.30"/>
        <maxDRAC time="1011.50" position="-5.25,0.21" type="10" value="1.02" speed="8.30"/>
        <PET time="1017.98" position="-6.24,-1.11" type="17" value="1.05" speed="8.30"/>
    </conflict>
    <conflict begin="1011.40" end="1024.90" ego="sumo627" foe="av631">
        <minTTC time="1014.90" position="-6.24,-1.11" type="10" value="3.07" speed="4.12"/>
        <maxDRAC time="1011.50" position="-5.25,0.21" type="11" value="1.02" speed="5.68"/>
        <PET time="1017.98" position="-6.24,-1.11" type="17" value="1.05" speed="11.99"/>
    </conflict>
    <conflict begin="1007.50" end="1019.40" ego="sumo632" foe="av626">
        <minTTC time="1009.40" position="4.85,0.73" type="11" value="2.58" speed="12.04"/>
        <maxDRAC time="1010.50" position="4.85,0.73" type="11" value="3.02" speed="10.59"/>
        <PET time="1015.43" position="4.85,0.73" type="17" value="1.48" speed="7.56"/>
    </conflict>
    <conflict begin="1025.40" end="1037.90" ego="sumo644" foe="av641">
        <minTTC time="1025.40" position="5.25,0.85" type="10" value="6.22" speed="13.27"/>
        <maxDRAC time="1027.80" position="6.18,1.75" type="11" value="3.45" speed="12.87"/>
        <PET time="1034.50" position="6.17,1.75" type="17" value="2.12" speed="6.62"/>
    </conflict>
    <conflict begin="1020.20" end="1036.50" ego="sumo640" foe="av637">
        <minTTC time="1021.30" position="-0.85,5.25" type="10" value="6.32" speed="10.94"/>
        <maxDRAC time="1025.40" position="-0.85,5.25" type="10" value="1.65" speed="3.33"/>
        <PET time="1032.44" position="-1.75,6.17" type="17" value="1.50" speed="6.91"/>
    </conflict>
    <conflict begin="1020.20" end="1040.00" ego="av637" foe="sumo640">
        <minTTC time="1021.30" position="-0.85,5.25" type="11" value="6.32" speed="8.30"/>
        <maxDRAC time="1025.40" position="-0.85,5.25" type="11" value="1.65" speed="7.98"/>
        <PET time="1032.44" position="-1.75,6.17" type="17" value="1.50" speed="8.30"/>
    </conflict>
    <conflict begin="1026.60" end="1042.10" ego="sumo644" foe="av642">
        <minTTC time="1033.90" position="-0.10,3.65" type="10" value="3.91" speed="2.92"/>
        <maxDRAC time="1027.80" position="3.62,1.75" type="11" value="2.77" speed="12.87"/>
        <PET time="1036.95" position="-0.10,3.65" type="17" value="0.82" speed="11.26"/>
    </conflict>
    <conflict begin="1027.80" end="1042.10" ego="sumo644" foe="av643">
        <minTTC time="1033.90" position="5.25,0.85" type="10" value="2.23" speed="2.92"/>
        <maxDRAC time="1027.80" position="6.18,1.75" type="11" value="2.47" speed="12.87"/>
        <PET time="1036.58" position="5.25,0.85" type="17" value="0.81" speed="10.95"/>
    </conflict>
    <conflict begin="1026.60" end="1042.10" ego="av642" foe="sumo644">
        <minTTC time="1033.90" position="-0.10,3.65" type="11" value="3.91" speed="3.50"/>
        <maxDRAC time="1027.80" position="3.62,1.75" type="10" value="2.77" speed="8.30"/>
        <PET time="1036.95" position="-0.10,3.65" type="17" value="0.82" speed="6.81"/>
    </conflict>
    <conflict begin="1027.80" end="1043.40" ego="av642" foe="av643">
        <minTTC time="1035.70" position="4.28,-0.45" type="11" value="2.60" speed="4.69"/>
        <maxDRAC time="1035.70" position="4.28,-0.45" type="11" value="0.90" speed="4.69"/>
        <PET time="1038.07" position="4.28,-0.45" type="17" value="0.67" speed="8.09"/>
    </conflict>
    <conflict begin="1025.40" end="1042.10" ego="av641" foe="sumo644">
        <minTTC time="1025.40" position="5.25,0.85" type="11" value="6.22" speed="8.30"/>
        <maxDRAC time="1027.80" position="6.18,1.75" type="10" value="3.45" speed="8.30"/>
        <PET time="1034.50" position="6.17,1.75" type="17" value="2.12" speed="8.30"/>
    </conflict>
    <conflict begin="1027.80" end="1044.00" ego="av643" foe="av642">
        <minTTC time="1035.70" position="4.28,-0.45" type="10" value="2.60" speed="3.30"/>
        <maxDRAC time="1035.70" position="4.28,-0.45" type="10" value="0.90" speed="3.30"/>
        <PET time="1038.07" position="4.28,-0.45" type="17" value="0.67" speed="8.29"/>
    </conflict>
    <conflict begin="1027.80" end="1042.10" ego="av643" foe="sumo644">
        <minTTC time="1033.90" position="5.25,0.85" type="11" value="2.23" speed="5.70"/>
        <maxDRAC time="1027.80" position="6.18,1.75" type="10" value="2.47" speed="8.30"/>
        <PET time="1036.58" position="5.25,0.85" type="17" value="0.81" speed="6.62"/>
    </conflict>
    <conflict begin="1038.60" end="1050.20" ego="sumo652" foe="av648">
        <minTTC time="1040.10" position="-4.85,-0.73" type="11" value="2.86" speed="12.68"/>
        <maxDRAC time="1041.50" position="-4.85,-0.73" type="11" value="3.12" speed="10.89"/>
        <PET time="1046.30" position="-4.85,-0.73" type="17" value="1.53" speed="7.44"/>
    </conflict>
    <conflict begin="1039.80" end="1056.60" ego="sumo652" foe="av650">
        <minTTC time="1046.70" position="1.87,5.25" type="10" value="2.04" speed="5.83"/>
        <maxDRAC time="1041.20" position="0.45,4.28" type="11" value="2.35" speed="12.20"/>
        <PET time="1049.43" position="1.87,5.25" type="17" value="1.14" speed="12.60"/>
    </conflict>
    <conflict begin="1038.60" end="1053.30" ego="av648" foe="sumo652">
        <minTTC time="1040.10" position="-4.85,-0.73" type="10" value="2.86" speed="8.28"/>
        <maxDRAC time="1041.50" position="-4.85,-0.73" type="10" value="3.12" speed="3.91"/>
        <PET time="1046.30" position="-4.85,-0.73" type="17" value="1.53" speed="8.30"/>
    </conflict>
    <conflict begin="1041.90" end="1057.30" ego="sumo655" foe="av647">
        <minTTC time="1049.30" position="5.25,-0.21" type="11" value="1.87" speed="3.16"/>
        <maxDRAC time="1041.90" position="6.24,1.11" type="10" value="1.18" speed="13.53"/>
        <PET time="1052.02" position="6.24,1.11" type="17" value="0.27" speed="10.36"/>
    </conflict>
    <conflict begin="1039.80" end="1056.60" ego="sumo653" foe="av650">
        <minTTC time="1048.80" position="-0.85,5.25" type="12" value="1.44" speed="4.41"/>
        <maxDRAC time="1041.50" position="-1.75,6.18" type="11" value="2.86" speed="12.71"/>
        <PET time="1050.06" position="-0.85,5.25" type="17" value="0.16" speed="9.14"/>
    </conflict>
    <conflict begin="1052.30" end="1066.00" ego="sumo660" foe="av657">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="1055.60" position="-1.75,-4.32" type="11" value="1.16" speed="7.98"/>
        <PET time="1061.21" position="-1.75,-4.32" type="17" value="1.12" speed="9.43"/>
    </conflict>
    <conflict begin="1052.30" end="1062.70" ego="sumo660" foe="sumo656">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="1054.60" position="-1.75,6.15" type="11" value="3.37" speed="12.47"/>
        <PET time="1059.47" position="-1.75,6.15" type="17" value="2.20" speed="6.68"/>
    </conflict>
    <conflict begin="1041.90" end="1057.30" ego="av647" foe="sumo655">
        <minTTC time="1049.30" position="5.25,-0.21" type="10" value="1.87" speed="2.98"/>
        <maxDRAC time="1041.90" position="6.24,1.11" type="11" value="1.18" speed="5.82"/>
        <PET time="1052.02" position="6.24,1.11" type="17" value="0.27" speed="7.25"/>
    </conflict>
    <conflict begin="1039.80" end="1053.30" ego="av650" foe="sumo652">
        <minTTC time="1046.70" position="1.87,5.25" type="11" value="2.04" speed="5.12"/>
        <maxDRAC time="1041.20" position="0.45,4.28" type="10" value="2.35" speed="8.30"/>
        <PET time="1049.43" position="1.87,5.25" type="17" value="1.14" speed="6.78"/>
    </conflict>
    <conflict begin="1039.80" end="1056.20" ego="av650" foe="sumo653">
        <minTTC time="1048.80" position="-0.85,5.25" type="13" value="1.44" speed="3.38"/>
        <maxDRAC time="1041.50" position="-1.75,6.18" type="10" value="2.86" speed="8.30"/>
        <PET time="1050.06" position="-0.85,5.25" type="17" value="0.16" speed="7.59"/>
    </conflict>
    <conflict begin="1052.30" end="1067.00" ego="sumo656" foe="sumo660">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="1054.60" position="-1.75,6.15" type="10" value="3.37" speed="3.41"/>
        <PET time="1059.47" position="-1.75,6.15" type="17" value="2.20" speed="12.78"/>
    </conflict>
    <conflict begin="1056.00" end="1070.90" ego="sumo664" foe="sumo663">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="1057.90" position="-6.15,-1.75" type="10" value="3.64" speed="12.57"/>
        <PET time="1066.23" position="-5.25,-0.85" type="17" value="1.64" speed="8.33"/>
    </conflict>
    <conflict begin="1057.60" end="1072.60" ego="sumo665" foe="sumo664">
        <minTTC time="1058.50" position="-6.15,-5.25" type="11" value="3.33" speed="12.83"/>
        <maxDRAC time="1058.70" position="-5.25,-4.35" type="10" value="1.95" speed="12.83"/>
        <PET time="1069.00" position="-6.15,-5.25" type="17" value="1.46" speed="6.55"/>
    </conflict>
    <conflict begin="1056.00" end="1073.50" ego="sumo664" foe="av658">
        <minTTC time="1064.40" position="-4.31,0.46" type="10" value="4.07" speed="3.07"/>
        <maxDRAC time="1059.00" position="-5.25,1.90" type="11" value="2.40" speed="10.76"/>
        <PET time="1067.62" position="-4.31,0.46" type="17" value="0.81" speed="11.13"/>
    </conflict>
    <conflict begin="1061.90" end="1072.60" ego="sumo672" foe="sumo664">
        <minTTC time="1064.80" position="-5.25,-0.85" type="10" value="1.98" speed="11.04"/>
        <maxDRAC time="1064.90" position="-6.15,-1.75" type="11" value="3.28" speed="10.66"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="1056.00" end="1072.60" ego="av658" foe="sumo664">
        <minTTC time="1064.40" position="-4.31,0.46" type="11" value="4.07" speed="2.57"/>
        <maxDRAC time="1059.00" position="-5.25,1.90" type="10" value="2.40" speed="5.50"/>
        <PET time="1067.62" position="-4.31,0.46" type="17" value="0.81" speed="8.26"/>
    </conflict>
    <conflict begin="1052.30" end="1066.00" ego="av657" foe="sumo660">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="1055.60" position="-1.75,-4.32" type="10" value="1.16" speed="2.62"/>
        <PET time="1061.21" position="-1.75,-4.32" type="17" value="1.12" speed="8.30"/>
    </conflict>
    <conflict begin="1056.00" end="1070.90" ego="sumo663" foe="sumo664">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="1057.90" position="-6.15,-1.75" type="11" value="3.64" speed="12.89"/>
        <PET time="1066.23" position="-5.25,-0.85" type="17" value="1.64" speed="12.09"/>
    </conflict>
    <conflict begin="1057.60" end="1076.60" ego="sumo664" foe="sumo665">
        <minTTC time="1058.50" position="-6.15,-5.25" type="10" value="3.33" speed="12.56"/>
        <maxDRAC time="1058.70" position="-5.25,-4.35" type="11" value="1.95" speed="12.09"/>
        <PET time="1069.00" position="-6.15,-5.25" type="17" value="1.46" speed="12.57"/>
    </conflict>
    <conflict begin="1061.90" end="1076.40" ego="sumo664" foe="sumo672">
        <minTTC time="1064.80" position="-5.25,-0.85" type="11" value="1.98" speed="3.83"/>
        <maxDRAC time="1064.90" position="-6.15,-1.75" type="10" value="3.28" speed="4.08"/>
        <PET time="1074.64" position="-6.15,-1.75" type="17" value="7.50" speed="12.58"/>
    </conflict>
    <conflict begin="1057.60" end="1076.60" ego="sumo661" foe="sumo665">
        <minTTC time="1059.90" position="1.75,-6.15" type="11" value="5.06" speed="4.82"/>
        <maxDRAC time="1061.40" position="0.85,-5.25" type="10" value="0.94" speed="2.60"/>
        <PET time="1073.03" position="5.25,-6.15" type="17" value="1.42" speed="6.67"/>
    </conflict>
    <conflict begin="1057.60" end="1080.60" ego="sumo665" foe="sumo661">
        <minTTC time="1059.90" position="1.75,-6.15" type="10" value="5.06" speed="12.51"/>
        <maxDRAC time="1061.40" position="0.85,-5.25" type="11" value="0.94" speed="6.93"/>
        <PET time="1073.03" position="5.25,-6.15" type="17" value="1.42" speed="12.84"/>
    </conflict>
    <conflict begin="1080.20" end="1090.80" ego="sumo684" foe="av669">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="1082.50" position="6.18,5.25" type="11" value="3.05" speed="12.96"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="1072.80" end="1090.80" ego="av674" foe="av669">
        <minTTC time="1076.60" position="4.33,-5.25" type="11" value="4.00" speed="8.30"/>
        <maxDRAC time="1077.00" position="5.25,-6.18" type="10" value="1.31" speed="8.30"/>
        <PET time="1083.29" position="5.25,-6.17" type="17" value="1.15" speed="8.30"/>
    </conflict>
    <conflict begin="1080.20" end="1097.90" ego="sumo684" foe="sumo680">
        <minTTC time="1087.50" position="2.65,5.25" type="11" value="823.17" speed="0.01"/>
        <maxDRAC time="1083.60" position="2.65,5.25" type="11" value="1.51" speed="8.09"/>
        <PET time="1094.18" position="2.65,5.25" type="17" value="1.29" speed="7.37"/>
    </conflict>
    <conflict begin="1075.60" end="1093.50" ego="sumo682" foe="av671">
        <minTTC time="1077.20" position="5.25,-1.87" type="10" value="7.90" speed="11.75"/>
        <maxDRAC time="1077.30" position="4.28,-0.45" type="11" value="1.54" speed="11.56"/>
        <PET time="1088.83" position="4.28,-0.45" type="17" value="1.35" speed="6.66"/>
    </conflict>
    <conflict begin="1080.20" end="1101.10" ego="sumo680" foe="sumo684">
        <minTTC time="1087.50" position="2.65,5.25" type="10" value="823.17" speed="0.92"/>
        <maxDRAC time="1083.60" position="2.65,5.25" type="10" value="1.51" speed="3.15"/>
        <PET time="1094.18" position="2.65,5.25" type="17" value="1.29" speed="12.68"/>
    </conflict>
    <conflict begin="1084.60" end="1097.90" ego="sumo680" foe="av685">
        <minTTC time="1090.00" position="0.85,-5.25" type="10" value="2.02" speed="3.31"/>
        <maxDRAC time="1089.60" position="0.85,-5.25" type="10" value="1.29" speed="2.46"/>
        <PET time="1092.02" position="0.85,-5.25" type="17" value="0.53" speed="8.54"/>
    </conflict>
    <conflict begin="1080.20" end="1101.10" ego="sumo683" foe="sumo684">
        <minTTC time="1087.10" position="-0.85,5.25" type="10" value="2416.79" speed="4.07"/>
        <maxDRAC time="1080.20" position="-1.75,6.15" type="11" value="1.18" speed="8.16"/>
        <PET time="1097.20" position="-1.75,6.15" type="17" value="1.50" speed="6.68"/>
    </conflict>
    <conflict begin="1083.30" end="1101.10" ego="sumo687" foe="sumo684">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="1083.30" position="-4.35,5.25" type="10" value="1.76" speed="13.20"/>
        <PET time="1097.56" position="-5.25,6.15" type="17" value="1.45" speed="6.54"/>
    </conflict>
    <conflict begin="1072.80" end="1087.20" ego="av669" foe="av674">
        <minTTC time="1076.60" position="4.33,-5.25" type="10" value="4.00" speed="5.79"/>
        <maxDRAC time="1077.00" position="5.25,-6.18" type="11" value="1.31" speed="6.29"/>
        <PET time="1083.29" position="5.25,-6.17" type="17" value="1.15" speed="7.05"/>
    </conflict>
    <conflict begin="1080.20" end="1097.40" ego="av669" foe="sumo684">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="1082.50" position="6.18,5.25" type="10" value="3.05" speed="3.61"/>
        <PET time="1093.42" position="6.18,5.25" type="17" value="7.72" speed="8.30"/>
    </conflict>
    <conflict begin="1075.60" end="1095.20" ego="av671" foe="sumo682">
        <minTTC time="1077.20" position="5.25,-1.87" type="11" value="7.90" speed="4.54"/>
        <maxDRAC time="1077.30" position="4.28,-0.45" type="10" value="1.54" speed="4.61"/>
        <PET time="1088.83" position="4.28,-0.45" type="17" value="1.35" speed="8.27"/>
    </conflict>
    <conflict begin="1080.20" end="1104.80" ego="sumo684" foe="sumo683">
        <minTTC time="1087.10" position="-0.85,5.25" type="11" value="2416.79" speed="0.00"/>
        <maxDRAC time="1080.20" position="-1.75,6.15" type="10" value="1.18" speed="13.61"/>
        <PET time="1097.20" position="-1.75,6.15" type="17" value="1.50" speed="13.67"/>
    </conflict>
    <conflict begin="1083.30" end="1105.20" ego="sumo684" foe="sumo687">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="1083.30" position="-4.35,5.25" type="11" value="1.76" speed="9.44"/>
        <PET time="1097.56" position="-5.25,6.15" type="17" value="1.45" speed="13.64"/>
    </conflict>
    <conflict begin="1089.30" end="1105.20" ego="sumo689" foe="sumo687">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="1093.80" position="-6.15,-1.75" type="11" value="0.03" speed="3.25"/>
        <PET time="1101.20" position="-6.15,-1.75" type="17" value="1.43" speed="1.92"/>
    </conflict>
    <conflict begin="1089.30" end="1109.70" ego="sumo687" foe="sumo689">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="1093.80" position="-6.15,-1.75" type="10" value="0.03" speed="0.09"/>
        <PET time="1101.20" position="-6.15,-1.75" type="17" value="1.43" speed="13.27"/>
    </conflict>
    <conflict begin="1084.60" end="1097.90" ego="av685" foe="sumo680">
        <minTTC time="1090.00" position="0.85,-5.25" type="11" value="2.02" speed="8.30"/>
        <maxDRAC time="1089.60" position="0.85,-5.25" type="11" value="1.29" speed="8.30"/>
        <PET time="1092.02" position="0.85,-5.25" type="17" value="0.53" speed="8.30"/>
    </conflict>
    <conflict begin="1104.20" end="1119.50" ego="av693" foe="av694">
        <minTTC time="1107.70" position="5.25,-6.18" type="10" value="3.16" speed="8.30"/>
        <maxDRAC time="1107.50" position="5.25,-6.18" type="10" value="0.48" speed="8.30"/>
        <PET time="1111.69" position="5.25,-6.17" type="17" value="0.34" speed="8.30"/>
    </conflict>
    <conflict begin="1104.20" end="1116.40" ego="av694" foe="av693">
        <minTTC time="1107.70" position="5.25,-6.18" type="11" value="3.16" speed="8.09"/>
        <maxDRAC time="1107.50" position="5.25,-6.18" type="11" value="0.48" speed="8.23"/>
        <PET time="1111.69" position="5.25,-6.17" type="17" value="0.34" speed="6.14"/>
    </conflict>
    <conflict begin="1119.00" end="1133.10" ego="sumo700" foe="av697">
        <minTTC time="1120.40" position="-0.85,5.25" type="10" value="5.22" speed="15.67"/>
        <maxDRAC time="1120.50" position="-1.75,6.18" type="11" value="3.45" speed="15.28"/>
        <PET time="1129.20" position="-1.75,6.17" type="17" value="1.89" speed="6.09"/>
    </conflict>
    <conflict begin="1119.00" end="1137.00" ego="av697" foe="sumo700">
        <minTTC time="1120.40" position="-0.85,5.25" type="11" value="5.22" speed="8.30"/>
        <maxDRAC time="1120.50" position="-1.75,6.18" type="10" value="3.45" speed="8.30"/>
        <PET time="1129.20" position="-1.75,6.17" type="17" value="1.89" speed="8.22"/>
    </conflict>
    <conflict begin="1132.20" end="1145.90" ego="av701" foe="sumo705">
        <minTTC time="1138.20" position="-5.25,-4.35" type="11" value="1.93" speed="8.26"/>
        <maxDRAC time="1133.50" position="-6.18,-5.25" type="10" value="2.69" speed="8.30"/>
        <PET time="1140.12" position="-5.25,-4.35" type="17" value="0.49" speed="8.30"/>
    </conflict>
    <conflict begin="1135.20" end="1146.00" ego="sumo708" foe="av701">
        <minTTC time="1136.90" position="-5.25,0.18" type="10" value="2.60" speed="13.90"/>
        <maxDRAC time="1137.30" position="-6.27,-1.12" type="11" value="3.68" speed="13.48"/>
        <PET time="1142.46" position="-6.27,-1.12" type="17" value="2.13" speed="6.89"/>
    </conflict>
    <conflict begin="1135.20" end="1149.80" ego="av701" foe="sumo708">
        <minTTC time="1136.90" position="-5.25,0.18" type="11" value="2.60" speed="8.29"/>
        <maxDRAC time="1137.30" position="-6.27,-1.12" type="10" value="3.68" speed="7.89"/>
        <PET time="1142.46" position="-6.27,-1.12" type="17" value="2.13" speed="8.30"/>
    </conflict>
    <conflict begin="1132.20" end="1145.90" ego="sumo705" foe="av701">
        <minTTC time="1138.20" position="-5.25,-4.35" type="10" value="1.93" speed="4.00"/>
        <maxDRAC time="1133.50" position="-6.18,-5.25" type="11" value="2.69" speed="13.00"/>
        <PET time="1140.12" position="-5.25,-4.35" type="17" value="0.49" speed="9.43"/>
    </conflict>
    <conflict begin="1135.60" end="1151.80" ego="sumo708" foe="av704">
        <minTTC time="1142.70" position="-0.73,4.82" type="10" value="2.43" speed="4.82"/>
        <maxDRAC time="1137.30" position="-0.83,2.17" type="11" value="2.80" speed="13.48"/>
        <PET time="1144.87" position="-0.73,4.82" type="17" value="0.38" speed="11.62"/>
    </conflict>
    <conflict begin="1140.80" end="1151.80" ego="sumo710" foe="av704">
        <minTTC time="1140.90" position="4.85,0.73" type="11" value="3.36" speed="15.98"/>
        <maxDRAC time="1142.20" position="4.85,0.73" type="11" value="3.34" speed="15.67"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="1140.80" end="1155.90" ego="sumo710" foe="av706">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="1142.20" position="6.27,1.12" type="11" value="3.84" speed="15.67"/>
        <PET time="1151.99" position="6.27,1.12" type="17" value="1.78" speed="6.33"/>
    </conflict>
    <conflict begin="1140.80" end="1155.90" ego="av706" foe="sumo710">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="1142.20" position="6.27,1.12" type="10" value="3.84" speed="6.64"/>
        <PET time="1151.99" position="6.27,1.12" type="17" value="1.78" speed="8.30"/>
    </conflict>
    <conflict begin="1135.60" end="1149.80" ego="av704" foe="sumo708">
        <minTTC time="1142.70" position="-0.73,4.82" type="11" value="2.43" speed="3.43"/>
        <maxDRAC time="1137.30" position="-0.83,2.17" type="10" value="2.80" speed="8.30"/>
        <PET time="1144.87" position="-0.73,4.82" type="17" value="0.38" speed="8.21"/>
    </conflict>
    <conflict begin="1143.80" end="1159.20" ego="sumo712" foe="sumo709">
        <minTTC time="1150.60" position="-6.15,-1.75" type="11" value="176.15" speed="0.03"/>
        <maxDRAC time="1146.40" position="-6.15,-1.75" type="11" value="3.49" speed="11.87"/>
        <PET time="1155.69" position="-6.15,-5.25" type="17" value="1.50" speed="6.84"/>
    </conflict>
    <conflict begin="1147.30" end="1163.30" ego="sumo712" foe="sumo715">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="1147.40" position="-6.15,-1.75" type="11" value="2.56" speed="7.42"/>
        <PET time="1158.19" position="-5.25,-4.35" type="17" value="1.26" speed="10.50"/>
    </conflict>
    <conflict begin="1140.80" end="1158.40" ego="av704" foe="sumo710">
        <minTTC time="1140.90" position="4.85,0.73" type="10" value="3.36" speed="7.14"/>
        <maxDRAC time="1142.20" position="4.85,0.73" type="10" value="3.34" speed="3.46"/>
        <PET time="1152.35" position="4.85,0.73" type="17" value="5.92" speed="8.30"/>
    </conflict>
    <conflict begin="1143.80" end="1163.30" ego="sumo709" foe="sumo712">
        <minTTC time="1150.60" position="-6.15,-1.75" type="10" value="176.15" speed="0.93"/>
        <maxDRAC time="1146.40" position="-6.15,-1.75" type="10" value="3.49" speed="2.35"/>
        <PET time="1155.69" position="-6.15,-5.25" type="17" value="1.50" speed="10.01"/>
    </conflict>
    <conflict begin="1147.30" end="1164.00" ego="av711" foe="sumo715">
        <minTTC time="1150.30" position="-5.25,6.18" type="10" value="2.27" speed="8.30"/>
        <maxDRAC time="1150.10" position="-5.25,6.18" type="10" value="2.16" speed="8.30"/>
        <PET time="1156.43" position="-5.25,6.17" type="17" value="1.49" speed="8.30"/>
    </conflict>
    <conflict begin="1147.30" end="1160.00" ego="sumo715" foe="av711">
        <minTTC time="1150.30" position="-5.25,6.18" type="11" value="2.27" speed="9.70"/>
        <maxDRAC time="1150.10" position="-5.25,6.18" type="11" value="2.16" speed="10.22"/>
        <PET time="1156.43" position="-5.25,6.17" type="17" value="1.49" speed="6.67"/>
    </conflict>
    <conflict begin="1147.30" end="1163.30" ego="sumo715" foe="sumo712">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="1147.40" position="-6.15,-1.75" type="10" value="2.56" speed="10.80"/>
        <PET time="1158.19" position="-5.25,-4.35" type="17" value="1.26" speed="9.26"/>
    </conflict>
    <conflict begin="1153.00" end="1169.40" ego="sumo725" foe="sumo721">
        <minTTC time="1155.90" position="-5.25,-4.35" type="10" value="5.90" speed="8.61"/>
        <maxDRAC time="1157.00" position="-6.15,-5.25" type="11" value="2.15" speed="7.96"/>
        <PET time="1165.82" position="-6.15,-5.25" type="17" value="1.46" speed="6.56"/>
    </conflict>
    <conflict begin="1153.00" end="1170.00" ego="sumo725" foe="sumo723">
        <minTTC time="1153.00" position="0.85,-5.25" type="11" value="4.10" speed="14.85"/>
        <maxDRAC time="1153.10" position="1.75,-6.15" type="10" value="3.43" speed="14.84"/>
        <PET time="1167.10" position="0.85,-5.25" type="17" value="3.47" speed="8.13"/>
    </conflict>
    <conflict begin="1153.80" end="1170.00" ego="av719" foe="sumo723">
        <minTTC time="1162.50" position="2.65,5.25" type="11" value="3.69" speed="1.35"/>
        <maxDRAC time="1153.80" position="1.75,4.32" type="10" value="1.62" speed="8.30"/>
        <PET time="1164.98" position="2.65,5.25" type="17" value="0.05" speed="6.99"/>
    </conflict>
    <conflict begin="1153.00" end="1170.40" ego="sumo725" foe="sumo717">
        <minTTC time="1156.80" position="-1.75,-4.35" type="10" value="3.07" speed="8.34"/>
        <maxDRAC time="1153.50" position="-2.65,-5.25" type="11" value="2.01" speed="14.18"/>
        <PET time="1166.53" position="-2.65,-5.25" type="17" value="1.15" speed="7.51"/>
    </conflict>
    <conflict begin="1153.00" end="1170.00" ego="sumo723" foe="sumo725">
        <minTTC time="1153.00" position="0.85,-5.25" type="10" value="4.10" speed="13.10"/>
        <maxDRAC time="1153.10" position="1.75,-6.15" type="11" value="3.43" speed="12.67"/>
        <PET time="1167.10" position="0.85,-5.25" type="17" value="3.47" speed="13.57"/>
    </conflict>
    <conflict begin="1153.80" end="1172.10" ego="sumo723" foe="av719">
        <minTTC time="1162.50" position="2.65,5.25" type="10" value="3.69" speed="4.32"/>
        <maxDRAC time="1153.80" position="1.75,4.32" type="11" value="1.62" speed="9.52"/>
        <PET time="1164.98" position="2.65,5.25" type="17" value="0.05" speed="11.54"/>
    </conflict>
    <conflict begin="1153.00" end="1173.50" ego="sumo717" foe="sumo725">
        <minTTC time="1156.80" position="-1.75,-4.35" type="11" value="3.07" speed="7.24"/>
        <maxDRAC time="1153.50" position="-2.65,-5.25" type="10" value="2.01" speed="6.89"/>
        <PET time="1166.53" position="-2.65,-5.25" type="17" value="1.15" speed="13.00"/>
    </conflict>
    <conflict begin="1163.20" end="1173.50" ego="sumo732" foe="sumo725">
        <minTTC time="1165.80" position="4.35,-5.25" type="10" value="2.59" speed="12.35"/>
        <maxDRAC time="1165.90" position="5.25,-6.15" type="11" value="3.46" speed="11.99"/>
        <PET time="1170.62" position="5.25,-6.15" type="17" value="2.18" speed="6.67"/>
    </conflict>
    <conflict begin="1156.60" end="1173.50" ego="av724" foe="sumo725">
        <minTTC time="1163.20" position="-1.90,-5.25" type="10" value="27.57" speed="2.02"/>
        <maxDRAC time="1157.00" position="-1.90,-5.25" type="10" value="1.49" speed="8.30"/>
        <PET time="1167.86" position="-0.46,-4.31" type="17" value="0.19" speed="8.07"/>
    </conflict>
    <conflict begin="1153.00" end="1173.50" ego="sumo721" foe="sumo725">
        <minTTC time="1155.90" position="-5.25,-4.35" type="11" value="5.90" speed="4.31"/>
        <maxDRAC time="1157.00" position="-6.15,-5.25" type="10" value="2.15" speed="5.03"/>
        <PET time="1165.82" position="-6.15,-5.25" type="17" value="1.46" speed="11.75"/>
    </conflict>
    <conflict begin="1156.40" end="1172.10" ego="sumo726" foe="av719">
        <minTTC time="1162.60" position="-0.85,5.25" type="10" value="6.18" speed="2.98"/>
        <maxDRAC time="1158.60" position="-1.75,6.18" type="11" value="1.31" speed="8.61"/>
        <PET time="1168.05" position="-1.75,6.17" type="17" value="1.50" speed="6.70"/>
    </conflict>
    <conflict begin="1162.40" end="1177.70" ego="sumo731" foe="sumo727">
        <minTTC time="1170.70" position="1.75,4.35" type="13" value="4.37" speed="2.92"/>
        <maxDRAC time="1165.00" position="1.75,4.35" type="11" value="2.38" speed="12.26"/>
        <PET time="1173.05" position="1.75,4.35" type="17" value="1.38" speed="9.03"/>
    </conflict>
    <conflict begin="1163.20" end="1177.70" ego="sumo732" foe="sumo727">
        <minTTC time="1165.30" position="5.25,4.35" type="11" value="3.07" speed="12.48"/>
        <maxDRAC time="1165.30" position="5.25,4.35" type="11" value="1.04" speed="12.48"/>
        <PET time="1172.31" position="5.25,4.35" type="17" value="1.23" speed="9.48"/>
    </conflict>
    <conflict begin="1156.60" end="1173.70" ego="sumo725" foe="av724">
        <minTTC time="1163.20" position="-1.90,-5.25" type="11" value="27.57" speed="0.33"/>
        <maxDRAC time="1157.00" position="-1.90,-5.25" type="11" value="1.49" speed="7.96"/>
        <PET time="1167.86" position="-0.46,-4.31" type="17" value="0.19" speed="8.19"/>
    </conflict>
    <conflict begin="1162.80" end="1178.10" ego="sumo725" foe="sumo732">
        <minTTC time="1165.80" position="4.35,-5.25" type="11" value="2.59" speed="4.10"/>
        <maxDRAC time="1165.90" position="5.25,-6.15" type="10" value="3.46" speed="4.29"/>
        <PET time="1170.62" position="5.25,-6.15" type="17" value="2.18" speed="8.27"/>
    </conflict>
    <conflict begin="1156.40" end="1175.80" ego="av719" foe="sumo726">
        <minTTC time="1162.60" position="-0.85,5.25" type="11" value="6.18" speed="1.35"/>
        <maxDRAC time="1158.60" position="-1.75,6.18" type="10" value="1.31" speed="4.65"/>
        <PET time="1168.05" position="-1.75,6.17" type="17" value="1.50" speed="8.30"/>
    </conflict>
    <conflict begin="1158.80" end="1176.90" ego="sumo727" foe="av720">
        <minTTC time="1160.30" position="-4.33,5.25" type="11" value="4.56" speed="10.10"/>
        <maxDRAC time="1159.40" position="-4.33,5.25" type="11" value="1.17" speed="11.53"/>
        <PET time="1171.70" position="-4.32,5.25" type="17" value="1.13" speed="8.23"/>
    </conflict>
    <conflict begin="1162.40" end="1177.70" ego="sumo727" foe="sumo731">
        <minTTC time="1170.70" position="1.75,4.35" type="12" value="4.37" speed="4.72"/>
        <maxDRAC time="1165.00" position="1.75,4.35" type="10" value="2.38" speed="3.37"/>
        <PET time="1173.05" position="1.75,4.35" type="17" value="1.38" speed="10.69"/>
    </conflict>
    <conflict begin="1163.00" end="1179.80" ego="sumo727" foe="av728">
        <minTTC time="1171.20" position="-5.25,6.15" type="10" value="1.78" speed="5.55"/>
        <maxDRAC time="1170.70" position="-4.32,5.25" type="11" value="1.63" speed="4.72"/>
        <PET time="1172.70" position="-5.25,6.15" type="17" value="0.06" speed="9.89"/>
    </conflict>
    <conflict begin="1163.20" end="1177.70" ego="sumo727" foe="sumo732">
        <minTTC time="1165.30" position="5.25,4.35" type="10" value="3.07" speed="3.68"/>
        <maxDRAC time="1165.30" position="5.25,4.35" type="10" value="1.04" speed="3.68"/>
        <PET time="1172.31" position="5.25,4.35" type="17" value="1.23" speed="9.32"/>
    </conflict>
    <conflict begin="1158.80" end="1177.70" ego="av720" foe="sumo727">
        <minTTC time="1160.30" position="-4.33,5.25" type="10" value="4.56" speed="3.97"/>
        <maxDRAC time="1159.40" position="-4.33,5.25" type="10" value="1.17" speed="3.60"/>
        <PET time="1171.70" position="-4.32,5.25" type="17" value="1.13" speed="8.30"/>
    </conflict>
    <conflict begin="1175.40" end="1187.80" ego="av734" foe="sumo737">
        <minTTC time="1181.20" position="2.65,5.25" type="11" value="1.77" speed="6.37"/>
        <maxDRAC time="1175.40" position="1.75,4.33" type="10" value="2.25" speed="8.30"/>
        <PET time="1182.88" position="2.65,5.25" type="17" value="0.08" speed="8.12"/>
    </conflict>
    <conflict begin="1163.00" end="1177.70" ego="av728" foe="sumo727">
        <minTTC time="1171.20" position="-5.25,6.15" type="11" value="1.78" speed="6.04"/>
        <maxDRAC time="1170.70" position="-4.32,5.25" type="10" value="1.63" speed="4.83"/>
        <PET time="1172.70" position="-5.25,6.15" type="17" value="0.06" speed="8.30"/>
    </conflict>
    <conflict begin="1178.20" end="1189.60" ego="av738" foe="av734">
        <minTTC time="1182.10" position="-5.25,6.18" type="11" value="2.68" speed="8.28"/>
        <maxDRAC time="1181.10" position="-4.32,5.25" type="10" value="1.02" speed="8.30"/>
        <PET time="1185.79" position="-5.25,6.18" type="17" value="1.29" speed="8.27"/>
    </conflict>
    <conflict begin="1175.40" end="1189.60" ego="sumo737" foe="av734">
        <minTTC time="1181.20" position="2.65,5.25" type="10" value="1.77" speed="6.14"/>
        <maxDRAC time="1175.40" position="1.75,4.33" type="11" value="2.25" speed="13.09"/>
        <PET time="1182.88" position="2.65,5.25" type="17" value="0.08" speed="10.98"/>
    </conflict>
    <conflict begin="1178.20" end="1193.00" ego="av734" foe="av738">
        <minTTC time="1182.10" position="-5.25,6.18" type="10" value="2.68" speed="6.59"/>
        <maxDRAC time="1181.10" position="-4.32,5.25" type="11" value="1.02" speed="6.52"/>
        <PET time="1185.79" position="-5.25,6.18" type="17" value="1.29" speed="8.30"/>
    </conflict>
    <conflict begin="1188.20" end="1199.50" ego="av741" foe="av740">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <PET time="1194.98" position="6.18,5.25" type="17" value="0.58" speed="7.18"/>
    </conflict>
    <conflict begin="1194.60" end="1206.70" ego="sumo750" foe="av742">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="1196.20" position="-6.27,-1.12" type="11" value="3.69" speed="15.02"/>
        <PET time="1203.29" position="-6.27,-1.12" type="17" value="2.24" speed="6.62"/>
    </conflict>
    <conflict begin="1188.20" end="1202.40" ego="av740" foe="av741">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <PET time="1194.98" position="6.18,5.25" type="17" value="0.58" speed="8.30"/>
    </conflict>
    <conflict begin="1194.60" end="1210.80" ego="av742" foe="sumo750">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="1196.20" position="-6.27,-1.12" type="10" value="3.69" speed="8.30"/>
        <PET time="1203.29" position="-6.27,-1.12" type="17" value="2.24" speed="8.30"/>
    </conflict>
    <conflict begin="1194.60" end="1210.80" ego="av743" foe="sumo750">
        <minTTC time="1202.30" position="-2.19,-0.81" type="11" value="2.22" speed="3.65"/>
        <maxDRAC time="1196.20" position="-4.85,-0.73" type="10" value="3.16" speed="8.30"/>
        <PET time="1204.98" position="-2.19,-0.81" type="17" value="0.21" speed="7.65"/>
    </conflict>
    <conflict begin="1194.60" end="1211.50" ego="sumo750" foe="av743">
        <minTTC time="1202.30" position="-2.19,-0.81" type="10" value="2.22" speed="2.06"/>
        <maxDRAC time="1196.20" position="-4.85,-0.73" type="11" value="3.16" speed="15.02"/>
        <PET time="1204.98" position="-2.19,-0.81" type="17" value="0.21" speed="9.81"/>
    </conflict>
    <conflict begin="1195.30" end="1214.70" ego="sumo750" foe="sumo748">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="1196.30" position="-3.03,0.25" type="11" value="3.36" speed="14.57"/>
        <PET time="1208.04" position="1.10,1.75" type="17" value="2.99" speed="15.46"/>
    </conflict>
    <conflict begin="1195.80" end="1214.70" ego="av744" foe="sumo748">
        <minTTC time="1198.30" position="5.25,0.85" type="11" value="4.92" speed="8.30"/>
        <maxDRAC time="1198.40" position="6.18,1.75" type="10" value="2.80" speed="8.30"/>
        <PET time="1207.05" position="6.17,1.75" type="17" value="1.49" speed="8.30"/>
    </conflict>
    <conflict begin="1195.30" end="1210.80" ego="sumo748" foe="sumo750">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="1196.30" position="-3.03,0.25" type="10" value="3.36" speed="11.90"/>
        <PET time="1208.04" position="1.10,1.75" type="17" value="2.99" speed="8.03"/>
    </conflict>
    <conflict begin="1195.80" end="1211.10" ego="sumo748" foe="av744">
        <minTTC time="1198.30" position="5.25,0.85" type="10" value="4.92" speed="11.48"/>
        <maxDRAC time="1198.40" position="6.18,1.75" type="11" value="2.80" speed="11.03"/>
        <PET time="1207.05" position="6.17,1.75" type="17" value="1.49" speed="6.67"/>
    </conflict>
    <conflict begin="1201.40" end="1223.30" ego="av752" foe="sumo751">
        <minTTC time="1212.50" position="0.46,4.31" type="11" value="4.21" speed="5.00"/>
        <maxDRAC time="1214.60" position="0.46,4.31" type="11" value="1.09" speed="5.75"/>
        <PET time="1218.42" position="0.46,4.31" type="17" value="0.83" speed="8.26"/>
    </conflict>
    <conflict begin="1207.80" end="1227.00" ego="sumo755" foe="av754">
        <minTTC time="1215.30" position="-5.25,-4.35" type="10" value="3.27" speed="5.18"/>
        <maxDRAC time="1212.60" position="-5.25,-0.85" type="10" value="1.12" speed="3.10"/>
        <PET time="1223.41" position="-6.18,-5.25" type="17" value="1.49" speed="6.61"/>
    </conflict>
    <conflict begin="1201.40" end="1224.30" ego="sumo751" foe="av752">
        <minTTC time="1212.50" position="0.46,4.31" type="10" value="4.21" speed="4.27"/>
        <maxDRAC time="1214.60" position="0.46,4.31" type="10" value="1.09" speed="1.93"/>
        <PET time="1218.42" position="0.46,4.31" type="17" value="0.83" speed="11.27"/>
    </conflict>
    <conflict begin="1207.80" end="1227.00" ego="sumo751" foe="av754">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="1212.60" position="-5.25,6.15" type="10" value="1.75" speed="4.50"/>
        <PET time="1219.27" position="-5.25,6.15" type="17" value="0.97" speed="12.09"/>
    </conflict>
    <conflict begin="1210.80" end="1230.70" ego="sumo755" foe="av756">
        <minTTC time="1223.50" position="-5.25,-4.35" type="12" value="1.46" speed="4.15"/>
        <maxDRAC time="1221.80" position="-5.25,-4.35" type="10" value="0.90" speed="0.98"/>
        <PET time="1224.77" position="-5.25,-4.35" type="17" value="0.09" speed="8.23"/>
    </conflict>
    <conflict begin="1207.80" end="1223.30" ego="av754" foe="sumo751">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="1212.60" position="-5.25,6.15" type="11" value="1.75" speed="7.55"/>
        <PET time="1219.27" position="-5.25,6.15" type="17" value="0.97" speed="6.65"/>
    </conflict>
    <conflict begin="1207.80" end="1231.00" ego="av754" foe="sumo755">
        <minTTC time="1215.30" position="-5.25,-4.35" type="11" value="3.27" speed="4.60"/>
        <maxDRAC time="1212.60" position="-5.25,-0.85" type="11" value="1.12" speed="7.55"/>
        <PET time="1223.41" position="-6.18,-5.25" type="17" value="1.49" speed="8.30"/>
    </conflict>
    <conflict begin="1210.80" end="1231.00" ego="av756" foe="sumo755">
        <minTTC time="1223.50" position="-5.25,-4.35" type="13" value="1.46" speed="4.91"/>
        <maxDRAC time="1221.80" position="-5.25,-4.35" type="11" value="0.90" speed="6.28"/>
        <PET time="1224.77" position="-5.25,-4.35" type="17" value="0.09" speed="8.27"/>
    </conflict>
</SSMLog>
