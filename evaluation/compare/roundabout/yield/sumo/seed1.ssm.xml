<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-17T09:43:28.948092+00:00 by Eclipse SUMO libsumo 1.28.0
<libsumoConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/libsumoConfiguration.xsd">

    <input>
        <net-file value="/tmp/wtcmp/networks/roundabout.net.xml"/>
        <route-files value="/tmp/wtcmp/routes/roundabout.rou.xml,/tmp/mach3-sumo-s9rs354y/roundabout.background.rou.xml"/>
    </input>

    <output>
        <queue-output value="/tmp/wtcmp/evaluation/compare/roundabout/yield/sumo/seed1.queue.xml"/>
        <queue-output.aggregation value="60"/>
        <queue-output.percentile value="95"/>
        <tripinfo-output value="/tmp/wtcmp/evaluation/compare/roundabout/yield/sumo/seed1.tripinfo.xml"/>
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
        <device.ssm.file value="/tmp/wtcmp/evaluation/compare/roundabout/yield/sumo/seed1.ssm.xml"/>
    </ssm_device>

    <random_number>
        <seed value="1"/>
    </random_number>

</libsumoConfiguration>
-->

<SSMLog>
    <conflict begin="49.60" end="78.10" ego="av11" foe="av10">
        <minTTC time="65.00" position="5.25,-47.21" type="2" value="1.38" speed="6.98"/>
        <maxDRAC time="65.00" position="5.25,-47.21" type="2" value="2.50" speed="6.98"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="49.60" end="84.80" ego="av10" foe="av11">
        <minTTC time="65.00" position="5.25,-47.21" type="3" value="1.38" speed="0.07"/>
        <maxDRAC time="65.00" position="5.25,-47.21" type="3" value="2.50" speed="0.07"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="83.20" end="123.60" ego="av21" foe="av23">
        <minTTC time="94.40" position="77.42,5.25" type="3" value="1.45" speed="0.04"/>
        <maxDRAC time="94.30" position="77.43,5.25" type="3" value="2.50" speed="0.28"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="86.50" end="116.40" ego="av21" foe="bg_r_E_in_N_out.2">
        <minTTC time="91.10" position="66.93,5.25" type="2" value="1.49" speed="7.68"/>
        <maxDRAC time="91.00" position="66.93,5.25" type="2" value="2.68" speed="8.10"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="83.20" end="123.60" ego="av23" foe="av21">
        <minTTC time="94.40" position="77.42,5.25" type="2" value="1.45" speed="7.08"/>
        <maxDRAC time="94.30" position="77.43,5.25" type="2" value="2.50" speed="7.68"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="86.50" end="120.90" ego="bg_r_E_in_N_out.2" foe="av21">
        <minTTC time="91.10" position="66.93,5.25" type="3" value="1.49" speed="0.00"/>
        <maxDRAC time="91.00" position="66.93,5.25" type="3" value="2.68" speed="0.00"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="85.20" end="129.60" ego="av23" foe="av24">
        <minTTC time="95.80" position="88.57,5.25" type="3" value="1.48" speed="0.10"/>
        <maxDRAC time="95.80" position="88.57,5.25" type="3" value="2.70" speed="0.10"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="85.20" end="129.60" ego="av24" foe="av23">
        <minTTC time="95.80" position="88.57,5.25" type="2" value="1.48" speed="8.10"/>
        <maxDRAC time="95.80" position="88.57,5.25" type="2" value="2.70" speed="8.10"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="101.60" end="154.80" ego="av30" foe="av26">
        <minTTC time="107.00" position="103.75,5.25" type="2" value="1.49" speed="8.10"/>
        <maxDRAC time="107.00" position="103.75,5.25" type="2" value="2.69" speed="8.10"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="101.60" end="156.00" ego="av26" foe="av30">
        <minTTC time="107.00" position="103.75,5.25" type="3" value="1.49" speed="0.08"/>
        <maxDRAC time="107.00" position="103.75,5.25" type="3" value="2.69" speed="0.08"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="131.00" end="186.10" ego="av35" foe="av39">
        <minTTC time="166.50" position="23.52,-32.65" type="3" value="1.47" speed="0.01"/>
        <maxDRAC time="166.40" position="23.52,-32.65" type="3" value="2.71" speed="0.00"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="155.20" end="188.00" ego="av47" foe="av46">
        <minTTC time="177.00" position="-17.44,36.26" type="2" value="1.37" speed="6.59"/>
        <maxDRAC time="177.00" position="-17.44,36.26" type="2" value="2.38" speed="6.59"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="131.00" end="183.10" ego="av39" foe="av35">
        <minTTC time="166.50" position="23.52,-32.65" type="2" value="1.47" speed="7.86"/>
        <maxDRAC time="166.40" position="23.52,-32.65" type="2" value="2.71" speed="8.18"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="155.20" end="191.20" ego="av46" foe="av47">
        <minTTC time="177.00" position="-17.44,36.26" type="3" value="1.37" speed="0.06"/>
        <maxDRAC time="177.00" position="-17.44,36.26" type="3" value="2.38" speed="0.06"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="146.40" end="225.20" ego="av45" foe="bg_r_E_in_N_out.4">
        <minTTC time="218.30" position="23.54,32.63" type="2" value="0.71" speed="7.23"/>
        <maxDRAC time="218.10" position="23.93,32.34" type="2" value="3.75" speed="7.79"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="146.40" end="228.40" ego="bg_r_E_in_N_out.4" foe="av45">
        <minTTC time="218.30" position="23.54,32.63" type="3" value="0.71" speed="2.38"/>
        <maxDRAC time="218.10" position="23.93,32.34" type="3" value="3.75" speed="1.98"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="163.60" end="234.60" ego="av48" foe="av49">
        <minTTC time="170.60" position="118.45,5.25" type="3" value="1.48" speed="0.10"/>
        <maxDRAC time="170.60" position="118.45,5.25" type="3" value="2.70" speed="0.10"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="163.60" end="234.60" ego="av49" foe="av48">
        <minTTC time="170.60" position="118.45,5.25" type="2" value="1.48" speed="8.10"/>
        <maxDRAC time="170.60" position="118.45,5.25" type="2" value="2.70" speed="8.10"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="164.10" end="236.10" ego="av48" foe="av45">
        <minTTC time="169.10" position="106.79,5.25" type="2" value="1.49" speed="7.68"/>
        <maxDRAC time="195.80" position="60.96,5.25" type="2" value="2.69" speed="8.16"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="164.10" end="240.50" ego="av45" foe="av48">
        <minTTC time="169.10" position="106.79,5.25" type="3" value="1.49" speed="0.00"/>
        <maxDRAC time="195.80" position="60.96,5.25" type="3" value="2.69" speed="0.09"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="240.20" end="273.50" ego="bg_r_S_in_E_out.6" foe="av67">
        <minTTC time="245.80" position="5.25,-50.34" type="3" value="1.47" speed="0.00"/>
        <maxDRAC time="245.80" position="5.25,-50.34" type="3" value="2.15" speed="0.00"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="240.20" end="273.50" ego="av67" foe="bg_r_S_in_E_out.6">
        <minTTC time="245.80" position="5.25,-50.34" type="2" value="1.47" speed="6.30"/>
        <maxDRAC time="245.80" position="5.25,-50.34" type="2" value="2.15" speed="6.30"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="213.70" end="299.60" ego="av57" foe="av61">
        <minTTC time="218.30" position="-96.86,-5.25" type="3" value="1.49" speed="0.00"/>
        <maxDRAC time="218.20" position="-96.86,-5.25" type="3" value="2.69" speed="0.00"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="213.70" end="299.60" ego="av61" foe="av57">
        <minTTC time="218.30" position="-96.86,-5.25" type="2" value="1.49" speed="7.68"/>
        <maxDRAC time="218.20" position="-96.86,-5.25" type="2" value="2.69" speed="8.10"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="267.70" end="295.10" ego="av79" foe="av73">
        <minTTC time="287.80" position="-33.94,21.57" type="2" value="1.35" speed="7.59"/>
        <maxDRAC time="287.80" position="-33.94,21.57" type="2" value="2.78" speed="7.59"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="267.70" end="300.60" ego="av73" foe="av79">
        <minTTC time="287.80" position="-33.94,21.57" type="3" value="1.35" speed="0.07"/>
        <maxDRAC time="287.80" position="-33.94,21.57" type="3" value="2.78" speed="0.07"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="237.80" end="304.90" ego="av70" foe="av66">
        <minTTC time="295.00" position="37.69,14.09" type="111" value="0.00" speed="2.83"/>
        <maxDRAC time="294.90" position="37.78,13.90" type="2" value="45.09" speed="3.62"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="237.80" end="308.00" ego="av66" foe="av70">
        <minTTC time="295.00" position="37.69,14.09" type="111" value="0.00" speed="1.98"/>
        <maxDRAC time="294.90" position="37.78,13.90" type="3" value="45.09" speed="1.73"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="272.60" end="316.00" ego="av62" foe="av75">
        <minTTC time="294.60" position="-26.45,30.31" type="3" value="1.49" speed="0.48"/>
        <maxDRAC time="294.60" position="-26.45,30.31" type="3" value="1.98" speed="0.48"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="272.60" end="316.00" ego="av75" foe="av62">
        <minTTC time="294.60" position="-26.45,30.31" type="2" value="1.49" speed="6.39"/>
        <maxDRAC time="294.60" position="-26.45,30.31" type="2" value="1.98" speed="6.39"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="237.60" end="325.70" ego="av71" foe="av68">
        <minTTC time="301.00" position="-63.04,-5.25" type="2" value="1.43" speed="6.30"/>
        <maxDRAC time="301.00" position="-63.04,-5.25" type="2" value="2.17" speed="6.30"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="237.60" end="328.60" ego="av68" foe="av71">
        <minTTC time="301.00" position="-63.04,-5.25" type="3" value="1.43" speed="0.08"/>
        <maxDRAC time="301.00" position="-63.04,-5.25" type="3" value="2.17" speed="0.08"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="294.40" end="341.20" ego="av88" foe="av85">
        <minTTC time="324.00" position="36.00,17.93" type="2" value="1.17" speed="8.28"/>
        <maxDRAC time="324.00" position="36.00,17.93" type="2" value="2.90" speed="8.28"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="256.40" end="342.10" ego="bg_r_S_in_E_out.7" foe="av78">
        <minTTC time="265.50" position="5.25,-107.53" type="3" value="1.46" speed="0.45"/>
        <maxDRAC time="265.40" position="5.25,-107.57" type="3" value="2.57" speed="0.47"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="256.40" end="342.10" ego="av78" foe="bg_r_S_in_E_out.7">
        <minTTC time="265.50" position="5.25,-107.53" type="2" value="1.46" speed="7.68"/>
        <maxDRAC time="265.40" position="5.25,-107.57" type="2" value="2.57" speed="8.10"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="294.40" end="344.60" ego="av85" foe="av88">
        <minTTC time="324.00" position="36.00,17.93" type="3" value="1.17" speed="1.47"/>
        <maxDRAC time="324.00" position="36.00,17.93" type="3" value="2.90" speed="1.47"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="340.30" end="356.80" ego="av81" foe="bg_r_W_in_S_out.9">
        <minTTC time="355.10" position="-41.39,-6.55" type="2" value="1.24" speed="7.61"/>
        <maxDRAC time="354.90" position="-38.81,-10.66" type="7" value="2.62" speed="8.21"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="268.80" end="361.00" ego="av82" foe="av83">
        <minTTC time="337.00" position="5.25,-57.48" type="3" value="1.46" speed="0.00"/>
        <maxDRAC time="337.00" position="5.25,-57.48" type="3" value="2.15" speed="0.00"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="268.80" end="361.00" ego="av83" foe="av82">
        <minTTC time="337.00" position="5.25,-57.48" type="2" value="1.46" speed="6.30"/>
        <maxDRAC time="337.00" position="5.25,-57.48" type="2" value="2.15" speed="6.30"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="340.30" end="356.80" ego="bg_r_W_in_S_out.9" foe="av81">
        <minTTC time="355.10" position="-41.39,-6.55" type="3" value="1.24" speed="2.46"/>
        <maxDRAC time="354.90" position="-38.81,-10.66" type="6" value="2.62" speed="2.08"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="278.30" end="368.80" ego="av83" foe="av84">
        <minTTC time="356.70" position="18.40,-35.76" type="3" value="1.21" speed="0.19"/>
        <maxDRAC time="356.70" position="18.40,-35.76" type="3" value="3.34" speed="0.19"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="278.30" end="368.80" ego="av84" foe="av83">
        <minTTC time="356.70" position="18.40,-35.76" type="2" value="1.21" speed="8.30"/>
        <maxDRAC time="356.70" position="18.40,-35.76" type="2" value="3.34" speed="8.30"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
</SSMLog>
