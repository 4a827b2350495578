<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-24T02:16:36.881158+00:00 by Eclipse SUMO libsumo 1.28.0
<libsumoConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/libsumoConfiguration.xsd">

    <input>
        <net-file value="/work/main/networks/intersection.net.xml"/>
        <route-files value="/work/main/routes/intersection.rou.xml,/tmp/mach3-sumo-z7dn44_p/intersection.background.rou.xml"/>
    </input>

    <output>
        <queue-output value="/work/main/evaluation/compare/intersection/yield/sumo/seed3.queue.xml"/>
        <queue-output.aggregation value="60"/>
        <queue-output.percentile value="95"/>
        <tripinfo-output value="/work/main/evaluation/compare/intersection/yield/sumo/seed3.tripinfo.xml"/>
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
        <device.ssm.file value="/work/main/evaluation/compare/intersection/yield/sumo/seed3.ssm.xml"/>
    </ssm_device>

    <random_number>
        <seed value="3"/>
    </random_number>

</libsumoConfiguration>
-->

<SSMLog>
    <conflict begin="11.30" end="23.30" ego="sumo4" foe="sumo2">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="11.30" position="-4.35,1.75" type="10" value="2.16" speed="13.27"/>
        <PET time="19.52" position="-5.25,2.65" type="17" value="1.30" speed="7.84"/>
    </conflict>
    <conflict begin="11.30" end="26.40" ego="sumo2" foe="sumo4">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="11.30" position="-4.35,1.75" type="11" value="2.16" speed="11.17"/>
        <PET time="19.52" position="-5.25,2.65" type="17" value="1.30" speed="14.05"/>
    </conflict>
    <conflict begin="13.00" end="26.40" ego="av0" foe="sumo4">
        <minTTC time="18.30" position="-4.35,5.25" type="11" value="2.68" speed="7.95"/>
        <maxDRAC time="13.70" position="-5.25,6.18" type="10" value="2.46" speed="8.30"/>
        <PET time="20.87" position="-4.35,5.25" type="17" value="0.81" speed="8.30"/>
    </conflict>
    <conflict begin="15.00" end="26.40" ego="av3" foe="sumo4">
        <minTTC time="20.10" position="-6.15,-5.25" type="11" value="1.48" speed="8.30"/>
        <maxDRAC time="19.20" position="-6.15,-5.25" type="11" value="1.23" speed="8.30"/>
        <PET time="21.58" position="-6.15,-5.25" type="17" value="0.22" speed="8.30"/>
    </conflict>
    <conflict begin="13.00" end="26.70" ego="sumo4" foe="av0">
        <minTTC time="18.30" position="-4.35,5.25" type="10" value="2.68" speed="3.23"/>
        <maxDRAC time="13.70" position="-5.25,6.18" type="11" value="2.46" speed="12.48"/>
        <PET time="20.87" position="-4.35,5.25" type="17" value="0.81" speed="9.84"/>
    </conflict>
    <conflict begin="13.30" end="26.70" ego="av0" foe="sumo7">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="15.00" position="1.75,4.33" type="10" value="2.76" speed="8.30"/>
        <PET time="22.17" position="1.75,4.33" type="17" value="1.39" speed="8.30"/>
    </conflict>
    <conflict begin="13.30" end="23.60" ego="sumo2" foe="sumo7">
        <minTTC time="14.90" position="1.75,0.85" type="10" value="2.44" speed="2.66"/>
        <maxDRAC time="15.00" position="1.75,0.85" type="10" value="3.04" speed="2.90"/>
        <PET time="21.69" position="1.75,0.85" type="17" value="4.29" speed="14.52"/>
    </conflict>
    <conflict begin="13.30" end="27.70" ego="sumo1" foe="sumo7">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="15.50" position="1.75,-6.15" type="10" value="3.48" speed="3.69"/>
        <PET time="20.42" position="1.75,-6.15" type="17" value="2.43" speed="13.92"/>
    </conflict>
    <conflict begin="13.30" end="28.00" ego="sumo5" foe="sumo7">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="15.10" position="1.75,0.85" type="10" value="2.98" speed="9.62"/>
        <PET time="23.93" position="2.65,1.75" type="17" value="1.34" speed="7.36"/>
    </conflict>
    <conflict begin="13.30" end="26.70" ego="sumo7" foe="av0">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="15.00" position="1.75,4.33" type="11" value="2.76" speed="14.68"/>
        <PET time="22.17" position="1.75,4.33" type="17" value="1.39" speed="9.17"/>
    </conflict>
    <conflict begin="13.30" end="23.40" ego="sumo7" foe="sumo1">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="15.50" position="1.75,-6.15" type="11" value="3.48" speed="12.47"/>
        <PET time="20.42" position="1.75,-6.15" type="17" value="2.43" speed="6.64"/>
    </conflict>
    <conflict begin="13.30" end="23.30" ego="sumo7" foe="sumo2">
        <minTTC time="14.90" position="1.75,0.85" type="11" value="2.44" speed="15.09"/>
        <maxDRAC time="15.00" position="1.75,0.85" type="11" value="3.04" speed="14.68"/>
        <PET time="21.69" position="1.75,0.85" type="17" value="4.29" speed="8.49"/>
    </conflict>
    <conflict begin="15.00" end="28.00" ego="av3" foe="sumo7">
        <minTTC time="20.00" position="0.85,-5.25" type="11" value="2.42" speed="8.30"/>
        <maxDRAC time="15.00" position="1.75,-6.18" type="10" value="2.74" speed="8.30"/>
        <PET time="22.42" position="0.85,-5.25" type="17" value="0.76" speed="8.30"/>
    </conflict>
    <conflict begin="17.40" end="28.70" ego="av6" foe="av3">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <PET time="24.18" position="5.25,-6.18" type="17" value="0.58" speed="7.18"/>
    </conflict>
    <conflict begin="15.00" end="28.70" ego="sumo4" foe="av3">
        <minTTC time="20.10" position="-6.15,-5.25" type="10" value="1.48" speed="6.71"/>
        <maxDRAC time="19.20" position="-6.15,-5.25" type="10" value="1.23" speed="5.06"/>
        <PET time="21.58" position="-6.15,-5.25" type="17" value="0.22" speed="11.21"/>
    </conflict>
    <conflict begin="13.30" end="30.90" ego="sumo7" foe="sumo5">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="15.10" position="1.75,0.85" type="11" value="2.98" speed="14.23"/>
        <PET time="23.93" position="2.65,1.75" type="17" value="1.34" speed="13.10"/>
    </conflict>
    <conflict begin="15.00" end="28.00" ego="sumo7" foe="av3">
        <minTTC time="20.00" position="0.85,-5.25" type="10" value="2.42" speed="3.42"/>
        <maxDRAC time="15.00" position="1.75,-6.18" type="11" value="2.74" speed="14.68"/>
        <PET time="22.42" position="0.85,-5.25" type="17" value="0.76" speed="9.55"/>
    </conflict>
    <conflict begin="17.40" end="30.90" ego="av6" foe="sumo5">
        <minTTC time="23.30" position="5.25,0.85" type="13" value="1.53" speed="8.28"/>
        <maxDRAC time="22.70" position="5.25,0.85" type="11" value="1.48" speed="8.30"/>
        <PET time="25.31" position="5.25,0.85" type="17" value="0.83" speed="8.30"/>
    </conflict>
    <conflict begin="17.40" end="31.60" ego="av3" foe="av6">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <PET time="24.18" position="5.25,-6.18" type="17" value="0.58" speed="8.30"/>
    </conflict>
    <conflict begin="15.60" end="33.30" ego="av0" foe="sumo8">
        <minTTC time="17.70" position="-0.85,5.25" type="11" value="2.72" speed="8.29"/>
        <maxDRAC time="18.20" position="-1.75,6.18" type="10" value="3.51" speed="7.87"/>
        <PET time="25.98" position="-1.75,6.18" type="17" value="4.77" speed="8.30"/>
    </conflict>
    <conflict begin="15.60" end="33.60" ego="sumo5" foe="sumo8">
        <minTTC time="16.00" position="-0.85,1.75" type="11" value="3.16" speed="8.61"/>
        <maxDRAC time="17.00" position="-0.85,1.75" type="11" value="1.60" speed="8.05"/>
        <PET time="26.70" position="-1.75,2.65" type="17" value="1.28" speed="12.90"/>
    </conflict>
    <conflict begin="17.40" end="30.90" ego="sumo5" foe="av6">
        <minTTC time="23.30" position="5.25,0.85" type="12" value="1.53" speed="4.03"/>
        <maxDRAC time="22.70" position="5.25,0.85" type="10" value="1.48" speed="3.00"/>
        <PET time="25.31" position="5.25,0.85" type="17" value="0.83" speed="9.43"/>
    </conflict>
    <conflict begin="15.60" end="26.70" ego="sumo8" foe="av0">
        <minTTC time="17.70" position="-0.85,5.25" type="10" value="2.72" speed="12.70"/>
        <maxDRAC time="18.20" position="-1.75,6.18" type="11" value="3.51" speed="12.35"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="15.60" end="30.90" ego="sumo8" foe="sumo5">
        <minTTC time="16.00" position="-0.85,1.75" type="10" value="3.16" speed="12.71"/>
        <maxDRAC time="17.00" position="-0.85,1.75" type="10" value="1.60" speed="12.78"/>
        <PET time="26.70" position="-1.75,2.65" type="17" value="1.28" speed="7.76"/>
    </conflict>
    <conflict begin="28.60" end="44.60" ego="av12" foe="sumo13">
        <minTTC time="36.00" position="6.27,1.12" type="10" value="0.54" speed="4.38"/>
        <maxDRAC time="36.00" position="6.27,1.12" type="10" value="2.93" speed="4.38"/>
        <PET time="40.09" position="6.27,1.12" type="17" value="1.30" speed="8.30"/>
    </conflict>
    <conflict begin="28.60" end="44.60" ego="sumo13" foe="av12">
        <minTTC time="36.00" position="6.27,1.12" type="11" value="0.54" speed="3.14"/>
        <maxDRAC time="36.00" position="6.27,1.12" type="11" value="2.93" speed="3.14"/>
        <PET time="40.09" position="6.27,1.12" type="17" value="1.30" speed="5.80"/>
    </conflict>
    <conflict begin="34.60" end="48.10" ego="av18" foe="sumo13">
        <minTTC time="35.90" position="-1.87,-5.25" type="11" value="5.79" speed="8.30"/>
        <maxDRAC time="39.60" position="-1.87,-5.25" type="11" value="0.78" speed="6.62"/>
        <PET time="44.13" position="-1.87,-5.25" type="17" value="1.08" speed="8.27"/>
    </conflict>
    <conflict begin="34.60" end="48.50" ego="av18" foe="sumo19">
        <minTTC time="41.40" position="-6.15,-5.25" type="11" value="2.46" speed="2.93"/>
        <maxDRAC time="36.30" position="-5.25,-4.32" type="10" value="2.18" speed="8.30"/>
        <PET time="43.46" position="-6.15,-5.25" type="17" value="0.02" speed="7.71"/>
    </conflict>
    <conflict begin="42.30" end="54.50" ego="sumo28" foe="sumo15">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="46.00" position="2.65,1.75" type="11" value="1.53" speed="7.64"/>
        <PET time="50.92" position="2.65,5.25" type="17" value="1.45" speed="6.26"/>
    </conflict>
    <conflict begin="34.00" end="50.80" ego="sumo13" foe="av18">
        <minTTC time="35.90" position="-1.87,-5.25" type="10" value="5.79" speed="3.01"/>
        <maxDRAC time="39.60" position="-1.87,-5.25" type="10" value="0.78" speed="1.23"/>
        <PET time="44.13" position="-1.87,-5.25" type="17" value="1.08" speed="11.74"/>
    </conflict>
    <conflict begin="34.60" end="50.80" ego="sumo19" foe="av18">
        <minTTC time="41.40" position="-6.15,-5.25" type="10" value="2.46" speed="5.15"/>
        <maxDRAC time="36.30" position="-5.25,-4.32" type="11" value="2.18" speed="11.38"/>
        <PET time="43.46" position="-6.15,-5.25" type="17" value="0.02" speed="11.26"/>
    </conflict>
    <conflict begin="38.60" end="52.30" ego="av22" foe="av21">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <PET time="46.08" position="-4.32,5.25" type="17" value="0.14" speed="8.30"/>
    </conflict>
    <conflict begin="32.20" end="56.00" ego="sumo15" foe="av16">
        <minTTC time="46.10" position="0.25,3.03" type="10" value="4.06" speed="2.42"/>
        <maxDRAC time="34.70" position="1.75,-1.12" type="11" value="0.89" speed="4.64"/>
        <PET time="49.38" position="0.25,3.03" type="17" value="0.55" speed="10.27"/>
    </conflict>
    <conflict begin="42.30" end="58.30" ego="sumo28" foe="av20">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="50.80" position="0.21,5.25" type="11" value="2.29" speed="4.94"/>
        <PET time="52.99" position="-1.11,6.24" type="17" value="0.38" speed="7.18"/>
    </conflict>
    <conflict begin="42.30" end="58.30" ego="sumo15" foe="sumo28">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="46.00" position="2.65,1.75" type="10" value="1.53" speed="2.22"/>
        <PET time="50.92" position="2.65,5.25" type="17" value="1.45" speed="14.05"/>
    </conflict>
    <conflict begin="38.60" end="52.30" ego="av21" foe="av22">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <PET time="46.08" position="-4.32,5.25" type="17" value="0.14" speed="6.43"/>
    </conflict>
    <conflict begin="53.40" end="63.20" ego="sumo36" foe="sumo23">
        <minTTC time="55.30" position="-5.25,-0.85" type="10" value="2.40" speed="14.16"/>
        <maxDRAC time="55.40" position="-6.15,-1.75" type="11" value="3.70" speed="13.71"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="48.20" end="59.90" ego="av31" foe="av20">
        <minTTC time="52.90" position="5.25,-1.90" type="11" value="3.63" speed="6.43"/>
        <maxDRAC time="53.60" position="4.28,-0.45" type="10" value="3.81" speed="7.78"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="32.20" end="54.50" ego="av16" foe="sumo15">
        <minTTC time="46.10" position="0.25,3.03" type="11" value="4.06" speed="3.21"/>
        <maxDRAC time="34.70" position="1.75,-1.12" type="10" value="0.89" speed="8.30"/>
        <PET time="49.38" position="0.25,3.03" type="17" value="0.55" speed="6.93"/>
    </conflict>
    <conflict begin="42.30" end="58.30" ego="av20" foe="sumo28">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="50.80" position="0.21,5.25" type="10" value="2.29" speed="6.11"/>
        <PET time="52.99" position="-1.11,6.24" type="17" value="0.38" speed="8.30"/>
    </conflict>
    <conflict begin="48.20" end="66.50" ego="av20" foe="av31">
        <minTTC time="52.90" position="5.25,-1.90" type="10" value="3.63" speed="8.01"/>
        <maxDRAC time="53.60" position="4.28,-0.45" type="11" value="3.81" speed="7.29"/>
        <PET time="60.22" position="5.25,-1.90" type="17" value="5.40" speed="8.30"/>
    </conflict>
    <conflict begin="53.40" end="67.50" ego="sumo23" foe="sumo36">
        <minTTC time="55.30" position="-5.25,-0.85" type="11" value="2.40" speed="3.54"/>
        <maxDRAC time="55.40" position="-6.15,-1.75" type="10" value="3.70" speed="3.70"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="53.40" end="70.40" ego="sumo36" foe="sumo29">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="55.50" position="-6.15,-1.75" type="11" value="3.11" speed="13.26"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="48.40" end="67.30" ego="sumo29" foe="av25">
        <minTTC time="52.50" position="-5.25,1.90" type="11" value="4.25" speed="8.68"/>
        <maxDRAC time="56.70" position="-5.25,1.90" type="11" value="0.83" speed="5.11"/>
        <PET time="63.60" position="-5.25,1.90" type="17" value="1.40" speed="7.63"/>
    </conflict>
    <conflict begin="53.40" end="74.00" ego="sumo29" foe="sumo36">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="55.50" position="-6.15,-1.75" type="10" value="3.11" speed="4.64"/>
        <PET time="72.04" position="-6.15,-1.75" type="17" value="7.07" speed="16.21"/>
    </conflict>
    <conflict begin="56.20" end="73.30" ego="sumo29" foe="av34">
        <minTTC time="61.00" position="-5.25,-4.32" type="11" value="22.26" speed="0.64"/>
        <maxDRAC time="56.70" position="-5.25,-4.32" type="11" value="0.72" speed="5.11"/>
        <PET time="66.07" position="-6.15,-5.25" type="17" value="0.71" speed="12.28"/>
    </conflict>
    <conflict begin="52.80" end="68.50" ego="av30" foe="sumo35">
        <minTTC time="53.40" position="5.25,4.33" type="10" value="4.83" speed="7.49"/>
        <maxDRAC time="53.50" position="6.15,5.25" type="11" value="3.05" speed="6.81"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="48.40" end="70.40" ego="av25" foe="sumo29">
        <minTTC time="52.50" position="-5.25,1.90" type="10" value="4.25" speed="5.24"/>
        <maxDRAC time="56.70" position="-5.25,1.90" type="10" value="0.83" speed="2.37"/>
        <PET time="63.60" position="-5.25,1.90" type="17" value="1.40" speed="8.29"/>
    </conflict>
    <conflict begin="53.40" end="82.70" ego="sumo36" foe="sumo35">
        <minTTC time="53.80" position="4.35,-1.75" type="11" value="4.12" speed="14.16"/>
        <maxDRAC time="56.40" position="4.35,-1.75" type="11" value="1.65" speed="9.23"/>
        <PET time="75.76" position="5.25,-2.65" type="17" value="1.23" speed="14.10"/>
    </conflict>
    <conflict begin="68.10" end="82.70" ego="sumo45" foe="sumo35">
        <minTTC time="71.30" position="5.25,4.35" type="10" value="294.90" speed="10.95"/>
        <maxDRAC time="72.90" position="6.15,5.25" type="11" value="0.20" speed="3.86"/>
        <PET time="79.12" position="6.15,5.25" type="17" value="1.47" speed="6.57"/>
    </conflict>
    <conflict begin="56.20" end="73.30" ego="av34" foe="av27">
        <minTTC time="60.90" position="-0.21,-5.25" type="11" value="2.60" speed="8.28"/>
        <maxDRAC time="61.00" position="1.12,-6.27" type="10" value="0.81" speed="8.10"/>
        <PET time="68.90" position="1.12,-6.27" type="17" value="1.25" speed="8.30"/>
    </conflict>
    <conflict begin="56.20" end="70.40" ego="av34" foe="sumo29">
        <minTTC time="61.00" position="-5.25,-4.32" type="10" value="22.26" speed="8.10"/>
        <maxDRAC time="56.70" position="-5.25,-4.32" type="10" value="0.72" speed="8.30"/>
        <PET time="66.07" position="-6.15,-5.25" type="17" value="0.71" speed="8.13"/>
    </conflict>
    <conflict begin="52.80" end="64.40" ego="sumo35" foe="av30">
        <minTTC time="53.40" position="5.25,4.33" type="11" value="4.83" speed="11.79"/>
        <maxDRAC time="53.50" position="6.15,5.25" type="10" value="3.05" speed="11.67"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="53.40" end="79.60" ego="sumo35" foe="sumo36">
        <minTTC time="53.80" position="4.35,-1.75" type="10" value="4.12" speed="11.44"/>
        <maxDRAC time="56.40" position="4.35,-1.75" type="10" value="1.65" speed="6.31"/>
        <PET time="75.76" position="5.25,-2.65" type="17" value="1.23" speed="7.64"/>
    </conflict>
    <conflict begin="68.10" end="86.80" ego="sumo45" foe="sumo38">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="72.90" position="0.18,5.25" type="11" value="0.34" speed="3.86"/>
        <PET time="82.61" position="-1.11,6.24" type="17" value="1.41" speed="11.13"/>
    </conflict>
    <conflict begin="68.10" end="86.80" ego="sumo35" foe="sumo45">
        <minTTC time="71.30" position="5.25,4.35" type="11" value="294.90" speed="0.05"/>
        <maxDRAC time="72.90" position="6.15,5.25" type="10" value="0.20" speed="0.58"/>
        <PET time="79.12" position="6.15,5.25" type="17" value="1.47" speed="12.09"/>
    </conflict>
    <conflict begin="56.20" end="73.30" ego="av27" foe="av34">
        <minTTC time="60.90" position="-0.21,-5.25" type="10" value="2.60" speed="3.56"/>
        <maxDRAC time="61.00" position="1.12,-6.27" type="11" value="0.81" speed="3.41"/>
        <PET time="68.90" position="1.12,-6.27" type="17" value="1.25" speed="6.75"/>
    </conflict>
    <conflict begin="58.90" end="90.00" ego="sumo40" foe="sumo38">
        <minTTC time="62.50" position="4.31,-0.46" type="10" value="24.43" speed="5.96"/>
        <maxDRAC time="74.90" position="4.31,-0.46" type="10" value="0.46" speed="2.41"/>
        <PET time="86.13" position="5.25,-1.87" type="17" value="1.22" speed="8.06"/>
    </conflict>
    <conflict begin="58.90" end="92.90" ego="sumo38" foe="sumo40">
        <minTTC time="62.50" position="4.31,-0.46" type="11" value="24.43" speed="1.35"/>
        <maxDRAC time="74.90" position="4.31,-0.46" type="11" value="0.46" speed="3.76"/>
        <PET time="86.13" position="5.25,-1.87" type="17" value="1.22" speed="12.60"/>
    </conflict>
    <conflict begin="68.10" end="86.80" ego="sumo38" foe="sumo45">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="72.90" position="0.18,5.25" type="10" value="0.34" speed="0.97"/>
        <PET time="82.61" position="-1.11,6.24" type="17" value="1.41" speed="6.94"/>
    </conflict>
    <conflict begin="70.20" end="89.70" ego="sumo45" foe="av44">
        <minTTC time="78.10" position="-4.32,5.25" type="11" value="6.71" speed="2.03"/>
        <maxDRAC time="71.30" position="-4.32,5.25" type="11" value="2.05" speed="10.95"/>
        <PET time="81.86" position="-5.25,6.15" type="17" value="0.13" speed="11.14"/>
    </conflict>
    <conflict begin="69.00" end="94.50" ego="sumo43" foe="sumo47">
        <minTTC time="76.00" position="-1.75,1.10" type="10" value="14.94" speed="1.26"/>
        <maxDRAC time="77.70" position="-4.31,0.46" type="11" value="0.49" speed="3.94"/>
        <PET time="87.77" position="-5.25,1.87" type="17" value="1.27" speed="13.26"/>
    </conflict>
    <conflict begin="90.20" end="99.90" ego="sumo64" foe="sumo51">
        <minTTC time="92.70" position="6.15,5.25" type="11" value="1.76" speed="12.66"/>
        <maxDRAC time="92.80" position="6.15,5.25" type="11" value="3.44" speed="12.21"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="70.20" end="86.80" ego="av44" foe="sumo45">
        <minTTC time="78.10" position="-4.32,5.25" type="10" value="6.71" speed="2.72"/>
        <maxDRAC time="71.30" position="-4.32,5.25" type="10" value="2.05" speed="8.30"/>
        <PET time="81.86" position="-5.25,6.15" type="17" value="0.13" speed="6.58"/>
    </conflict>
    <conflict begin="69.00" end="91.60" ego="sumo47" foe="sumo43">
        <minTTC time="76.00" position="-1.75,1.10" type="11" value="14.94" speed="1.91"/>
        <maxDRAC time="77.70" position="-4.31,0.46" type="10" value="0.49" speed="4.24"/>
        <PET time="87.77" position="-5.25,1.87" type="17" value="1.27" speed="8.12"/>
    </conflict>
    <conflict begin="89.90" end="104.60" ego="sumo51" foe="sumo64">
        <minTTC time="92.70" position="6.15,5.25" type="10" value="1.76" speed="4.91"/>
        <maxDRAC time="92.80" position="6.15,5.25" type="10" value="3.44" speed="5.09"/>
        <PET time="101.16" position="6.15,1.75" type="17" value="6.67" speed="12.40"/>
    </conflict>
    <conflict begin="85.00" end="103.30" ego="sumo49" foe="sumo57">
        <minTTC time="87.40" position="-1.75,-0.85" type="11" value="3.35" speed="4.31"/>
        <maxDRAC time="87.50" position="-2.65,-1.75" type="10" value="3.01" speed="4.41"/>
        <PET time="96.39" position="-2.65,-1.75" type="17" value="1.27" speed="13.35"/>
    </conflict>
    <conflict begin="85.80" end="102.30" ego="sumo49" foe="av55">
        <minTTC time="93.30" position="-2.65,-5.25" type="10" value="2.77" speed="4.85"/>
        <maxDRAC time="92.90" position="-2.65,-5.25" type="10" value="0.62" speed="4.08"/>
        <PET time="95.55" position="-2.65,-5.25" type="17" value="0.04" speed="11.05"/>
    </conflict>
    <conflict begin="94.60" end="104.90" ego="sumo69" foe="sumo60">
        <minTTC time="97.50" position="-5.25,-4.35" type="10" value="2.14" speed="11.70"/>
        <maxDRAC time="97.60" position="-6.15,-5.25" type="11" value="3.42" speed="11.26"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="90.20" end="106.10" ego="sumo64" foe="sumo58">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="95.10" position="2.65,1.75" type="11" value="0.02" speed="1.95"/>
        <PET time="101.88" position="2.65,1.75" type="17" value="1.26" speed="7.84"/>
    </conflict>
    <conflict begin="85.00" end="100.50" ego="sumo57" foe="sumo49">
        <minTTC time="87.40" position="-1.75,-0.85" type="10" value="3.35" speed="12.75"/>
        <maxDRAC time="87.50" position="-2.65,-1.75" type="11" value="3.01" speed="12.40"/>
        <PET time="96.39" position="-2.65,-1.75" type="17" value="1.27" speed="7.52"/>
    </conflict>
    <conflict begin="85.00" end="106.10" ego="sumo57" foe="sumo58">
        <minTTC time="87.40" position="1.75,-2.65" type="10" value="3.45" speed="12.75"/>
        <maxDRAC time="87.60" position="0.85,-1.75" type="11" value="2.60" speed="11.96"/>
        <PET time="99.15" position="1.75,-2.65" type="17" value="1.27" speed="12.68"/>
    </conflict>
    <conflict begin="86.60" end="104.90" ego="sumo59" foe="sumo60">
        <minTTC time="87.10" position="-5.25,-0.85" type="10" value="4.11" speed="13.16"/>
        <maxDRAC time="87.60" position="-6.15,-1.75" type="11" value="1.87" speed="12.65"/>
        <PET time="100.86" position="-6.15,-1.75" type="17" value="1.42" speed="6.60"/>
    </conflict>
    <conflict begin="86.60" end="108.50" ego="sumo60" foe="sumo59">
        <minTTC time="87.10" position="-5.25,-0.85" type="11" value="4.11" speed="13.02"/>
        <maxDRAC time="87.60" position="-6.15,-1.75" type="10" value="1.87" speed="12.08"/>
        <PET time="100.86" position="-6.15,-1.75" type="17" value="1.42" speed="13.01"/>
    </conflict>
    <conflict begin="94.60" end="108.60" ego="sumo60" foe="sumo69">
        <minTTC time="97.50" position="-5.25,-4.35" type="11" value="2.14" speed="4.48"/>
        <maxDRAC time="97.60" position="-6.15,-5.25" type="10" value="3.42" speed="4.70"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="90.30" end="108.80" ego="sumo65" foe="sumo64">
        <minTTC time="96.40" position="-0.85,1.75" type="10" value="1088.30" speed="1.93"/>
        <maxDRAC time="93.20" position="-0.85,5.25" type="10" value="2.30" speed="6.53"/>
        <PET time="104.58" position="-1.75,2.65" type="17" value="1.25" speed="7.50"/>
    </conflict>
    <conflict begin="85.00" end="103.30" ego="sumo58" foe="sumo57">
        <minTTC time="87.40" position="1.75,-2.65" type="11" value="3.45" speed="7.36"/>
        <maxDRAC time="87.60" position="0.85,-1.75" type="10" value="2.60" speed="7.21"/>
        <PET time="99.15" position="1.75,-2.65" type="17" value="1.27" speed="7.58"/>
    </conflict>
    <conflict begin="90.20" end="108.80" ego="sumo58" foe="sumo64">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="95.10" position="2.65,1.75" type="10" value="0.02" speed="0.10"/>
        <PET time="101.88" position="2.65,1.75" type="17" value="1.26" speed="12.91"/>
    </conflict>
    <conflict begin="91.00" end="110.80" ego="sumo59" foe="av61">
        <minTTC time="96.30" position="4.32,-1.75" type="11" value="4.69" speed="3.85"/>
        <maxDRAC time="100.00" position="5.25,-2.65" type="10" value="0.83" speed="2.52"/>
        <PET time="103.58" position="5.25,-2.65" type="17" value="0.12" speed="11.75"/>
    </conflict>
    <conflict begin="85.80" end="100.50" ego="av55" foe="sumo49">
        <minTTC time="93.30" position="-2.65,-5.25" type="11" value="2.77" speed="4.23"/>
        <maxDRAC time="92.90" position="-2.65,-5.25" type="11" value="0.62" speed="4.43"/>
        <PET time="95.55" position="-2.65,-5.25" type="17" value="0.04" speed="8.14"/>
    </conflict>
    <conflict begin="91.00" end="108.50" ego="av61" foe="sumo59">
        <minTTC time="96.30" position="4.32,-1.75" type="10" value="4.69" speed="5.60"/>
        <maxDRAC time="100.00" position="5.25,-2.65" type="11" value="0.83" speed="3.78"/>
        <PET time="103.58" position="5.25,-2.65" type="17" value="0.12" speed="6.75"/>
    </conflict>
    <conflict begin="90.30" end="111.50" ego="sumo64" foe="sumo65">
        <minTTC time="96.40" position="-0.85,1.75" type="11" value="1088.30" speed="0.01"/>
        <maxDRAC time="93.20" position="-0.85,5.25" type="11" value="2.30" speed="10.42"/>
        <PET time="104.58" position="-1.75,2.65" type="17" value="1.25" speed="12.81"/>
    </conflict>
    <conflict begin="103.00" end="120.10" ego="av75" foe="sumo68">
        <minTTC time="111.60" position="1.75,-1.12" type="12" value="3.21" speed="6.45"/>
        <maxDRAC time="106.30" position="1.75,-1.12" type="10" value="0.64" speed="8.30"/>
        <PET time="113.38" position="1.75,-1.12" type="17" value="1.45" speed="5.57"/>
    </conflict>
    <conflict begin="103.00" end="117.70" ego="sumo68" foe="av75">
        <minTTC time="111.60" position="1.75,-1.12" type="13" value="3.21" speed="2.20"/>
        <maxDRAC time="106.30" position="1.75,-1.12" type="11" value="0.64" speed="4.05"/>
        <PET time="113.38" position="1.75,-1.12" type="17" value="1.45" speed="7.78"/>
    </conflict>
    <conflict begin="112.50" end="131.60" ego="sumo88" foe="sumo84">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="114.80" position="1.87,5.25" type="11" value="3.09" speed="13.08"/>
        <PET time="127.85" position="1.87,5.25" type="17" value="1.31" speed="7.90"/>
    </conflict>
    <conflict begin="105.90" end="129.10" ego="av74" foe="sumo80">
        <minTTC time="107.20" position="-1.75,-4.33" type="10" value="5.63" speed="8.04"/>
        <maxDRAC time="107.40" position="-2.65,-5.25" type="11" value="0.94" speed="7.70"/>
        <PET time="124.42" position="-2.65,-5.25" type="17" value="0.36" speed="8.29"/>
    </conflict>
    <conflict begin="105.90" end="131.10" ego="sumo80" foe="av74">
        <minTTC time="107.20" position="-1.75,-4.33" type="11" value="5.63" speed="9.39"/>
        <maxDRAC time="107.40" position="-2.65,-5.25" type="10" value="0.94" speed="9.25"/>
        <PET time="124.42" position="-2.65,-5.25" type="17" value="0.36" speed="7.67"/>
    </conflict>
    <conflict begin="112.50" end="134.60" ego="sumo84" foe="sumo88">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="114.80" position="1.87,5.25" type="10" value="3.09" speed="5.83"/>
        <PET time="127.85" position="1.87,5.25" type="17" value="1.31" speed="13.13"/>
    </conflict>
    <conflict begin="112.50" end="138.20" ego="sumo88" foe="sumo81">
        <minTTC time="122.10" position="-0.85,5.25" type="11" value="3993.09" speed="0.00"/>
        <maxDRAC time="112.70" position="-1.75,6.15" type="10" value="0.44" speed="13.53"/>
        <PET time="130.64" position="-1.75,6.15" type="17" value="1.47" speed="13.58"/>
    </conflict>
    <conflict begin="111.40" end="138.20" ego="av82" foe="sumo81">
        <minTTC time="132.20" position="-2.65,-5.25" type="11" value="1.11" speed="6.37"/>
        <maxDRAC time="111.40" position="-1.75,-4.33" type="10" value="0.84" speed="8.28"/>
        <PET time="133.24" position="-2.65,-5.25" type="17" value="0.06" speed="8.30"/>
    </conflict>
    <conflict begin="126.80" end="140.00" ego="sumo94" foe="av82">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="129.40" position="1.75,-6.18" type="11" value="1.51" speed="12.04"/>
        <PET time="135.95" position="1.75,-6.17" type="17" value="1.49" speed="6.62"/>
    </conflict>
    <conflict begin="111.40" end="140.00" ego="sumo81" foe="av82">
        <minTTC time="132.20" position="-2.65,-5.25" type="10" value="1.11" speed="7.34"/>
        <maxDRAC time="111.40" position="-1.75,-4.33" type="11" value="0.84" speed="7.88"/>
        <PET time="133.24" position="-2.65,-5.25" type="17" value="0.06" speed="11.05"/>
    </conflict>
    <conflict begin="112.50" end="134.60" ego="sumo81" foe="sumo88">
        <minTTC time="122.10" position="-0.85,5.25" type="10" value="3993.09" speed="3.67"/>
        <maxDRAC time="112.70" position="-1.75,6.15" type="11" value="0.44" speed="4.45"/>
        <PET time="130.64" position="-1.75,6.15" type="17" value="1.47" speed="6.70"/>
    </conflict>
    <conflict begin="123.80" end="145.50" ego="sumo83" foe="av89">
        <minTTC time="134.60" position="-5.25,-4.32" type="11" value="4.37" speed="3.03"/>
        <maxDRAC time="134.70" position="-6.15,-5.25" type="10" value="1.62" speed="3.18"/>
        <PET time="137.87" position="-6.15,-5.25" type="17" value="0.06" speed="10.95"/>
    </conflict>
    <conflict begin="133.40" end="146.30" ego="av95" foe="sumo91">
        <minTTC time="137.80" position="2.17,0.83" type="10" value="4.80" speed="8.10"/>
        <maxDRAC time="137.90" position="4.82,0.73" type="11" value="1.38" speed="7.68"/>
        <PET time="142.25" position="4.82,0.73" type="17" value="1.31" speed="8.14"/>
    </conflict>
    <conflict begin="139.50" end="149.20" ego="sumo100" foe="av95">
        <minTTC time="140.50" position="0.81,-2.19" type="10" value="2.08" speed="16.36"/>
        <maxDRAC time="141.20" position="0.73,-4.85" type="11" value="3.42" speed="14.22"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="134.60" end="148.60" ego="av96" foe="sumo98">
        <minTTC time="140.80" position="-0.73,4.82" type="11" value="2.55" speed="4.72"/>
        <maxDRAC time="135.60" position="-0.83,2.17" type="10" value="3.09" speed="8.30"/>
        <PET time="146.20" position="-0.73,4.82" type="17" value="2.90" speed="8.30"/>
    </conflict>
    <conflict begin="126.80" end="143.60" ego="av82" foe="sumo94">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="129.40" position="1.75,-6.18" type="10" value="1.51" speed="2.03"/>
        <PET time="135.95" position="1.75,-6.17" type="17" value="1.49" speed="8.30"/>
    </conflict>
    <conflict begin="123.80" end="142.80" ego="av89" foe="sumo83">
        <minTTC time="134.60" position="-5.25,-4.32" type="10" value="4.37" speed="6.72"/>
        <maxDRAC time="134.70" position="-6.15,-5.25" type="11" value="1.62" speed="6.11"/>
        <PET time="137.87" position="-6.15,-5.25" type="17" value="0.06" speed="6.58"/>
    </conflict>
    <conflict begin="133.40" end="149.20" ego="sumo91" foe="av95">
        <minTTC time="137.80" position="2.17,0.83" type="11" value="4.80" speed="2.00"/>
        <maxDRAC time="137.90" position="4.82,0.73" type="10" value="1.38" speed="2.17"/>
        <PET time="142.25" position="4.82,0.73" type="17" value="1.31" speed="12.84"/>
    </conflict>
    <conflict begin="134.60" end="152.80" ego="sumo98" foe="av96">
        <minTTC time="140.80" position="-0.73,4.82" type="10" value="2.55" speed="3.57"/>
        <maxDRAC time="135.60" position="-0.83,2.17" type="11" value="3.09" speed="16.11"/>
        <PET time="146.20" position="-0.73,4.82" type="17" value="2.90" speed="15.68"/>
    </conflict>
    <conflict begin="139.50" end="155.70" ego="sumo100" foe="av97">
        <minTTC time="140.80" position="1.12,-6.27" type="11" value="2.05" speed="15.94"/>
        <maxDRAC time="140.90" position="1.12,-6.27" type="11" value="3.87" speed="15.53"/>
        <PET time="151.50" position="1.12,-6.27" type="17" value="1.47" speed="6.64"/>
    </conflict>
    <conflict begin="139.50" end="155.80" ego="av95" foe="sumo100">
        <minTTC time="140.50" position="0.81,-2.19" type="11" value="2.08" speed="5.51"/>
        <maxDRAC time="141.20" position="0.73,-4.85" type="10" value="3.42" speed="3.02"/>
        <PET time="151.83" position="0.73,-4.85" type="17" value="8.02" speed="8.30"/>
    </conflict>
    <conflict begin="147.40" end="156.00" ego="av102" foe="sumo101">
        <minTTC time="154.20" position="5.25,0.85" type="13" value="0.94" speed="7.05"/>
        <maxDRAC time="153.40" position="5.25,0.85" type="11" value="1.81" speed="7.33"/>
        <PET time="155.14" position="5.25,0.85" type="17" value="0.11" speed="8.30"/>
    </conflict>
    <conflict begin="147.40" end="156.00" ego="sumo101" foe="av102">
        <minTTC time="154.20" position="5.25,0.85" type="12" value="0.94" speed="5.11"/>
        <maxDRAC time="153.40" position="5.25,0.85" type="10" value="1.81" speed="3.58"/>
        <PET time="155.14" position="5.25,0.85" type="17" value="0.11" speed="8.81"/>
    </conflict>
    <conflict begin="139.50" end="155.70" ego="av97" foe="sumo100">
        <minTTC time="140.80" position="1.12,-6.27" type="10" value="2.05" speed="7.62"/>
        <maxDRAC time="140.90" position="1.12,-6.27" type="10" value="3.87" speed="7.85"/>
        <PET time="151.50" position="1.12,-6.27" type="17" value="1.47" speed="8.30"/>
    </conflict>
    <conflict begin="148.20" end="165.30" ego="sumo101" foe="av103">
        <minTTC time="155.00" position="-5.25,2.65" type="10" value="1.58" speed="6.77"/>
        <maxDRAC time="153.40" position="-5.25,2.65" type="10" value="1.39" speed="3.58"/>
        <PET time="156.38" position="-5.25,2.65" type="17" value="0.07" speed="11.65"/>
    </conflict>
    <conflict begin="156.20" end="165.30" ego="sumo109" foe="av103">
        <minTTC time="158.30" position="-6.17,-1.75" type="13" value="2.05" speed="13.10"/>
        <maxDRAC time="158.30" position="-6.17,-1.75" type="13" value="3.20" speed="13.10"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="156.20" end="168.40" ego="sumo109" foe="av107">
        <minTTC time="158.60" position="-5.25,-0.85" type="10" value="2.26" speed="12.95"/>
        <maxDRAC time="158.70" position="-6.18,-1.75" type="11" value="3.59" speed="12.50"/>
        <PET time="164.25" position="-6.17,-1.75" type="17" value="1.44" speed="6.71"/>
    </conflict>
    <conflict begin="148.20" end="161.30" ego="av103" foe="sumo101">
        <minTTC time="155.00" position="-5.25,2.65" type="11" value="1.58" speed="4.69"/>
        <maxDRAC time="153.40" position="-5.25,2.65" type="11" value="1.39" speed="6.62"/>
        <PET time="156.38" position="-5.25,2.65" type="17" value="0.07" speed="5.02"/>
    </conflict>
    <conflict begin="155.90" end="171.80" ego="av103" foe="sumo109">
        <minTTC time="158.30" position="-6.17,-1.75" type="12" value="2.05" speed="1.38"/>
        <maxDRAC time="158.30" position="-6.17,-1.75" type="12" value="3.20" speed="1.38"/>
        <PET time="164.25" position="-6.18,-1.75" type="17" value="5.03" speed="8.30"/>
    </conflict>
    <conflict begin="156.20" end="171.80" ego="av107" foe="sumo109">
        <minTTC time="158.60" position="-5.25,-0.85" type="11" value="2.26" speed="6.95"/>
        <maxDRAC time="158.70" position="-6.18,-1.75" type="10" value="3.59" speed="6.81"/>
        <PET time="164.25" position="-6.17,-1.75" type="17" value="1.44" speed="8.30"/>
    </conflict>
    <conflict begin="165.00" end="180.10" ego="sumo121" foe="sumo115">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="169.80" position="4.82,0.73" type="11" value="0.10" speed="3.44"/>
        <PET time="176.20" position="4.82,0.73" type="17" value="1.47" speed="7.04"/>
    </conflict>
    <conflict begin="165.90" end="183.40" ego="sumo123" foe="sumo121">
        <minTTC time="166.30" position="5.25,-0.18" type="11" value="3.82" speed="14.29"/>
        <maxDRAC time="168.40" position="6.24,1.11" type="10" value="3.09" speed="10.07"/>
        <PET time="178.78" position="5.25,-0.18" type="17" value="1.66" speed="8.21"/>
    </conflict>
    <conflict begin="165.00" end="183.40" ego="sumo115" foe="sumo121">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="169.80" position="4.82,0.73" type="10" value="0.10" speed="0.28"/>
        <PET time="176.20" position="4.82,0.73" type="17" value="1.47" speed="13.08"/>
    </conflict>
    <conflict begin="163.00" end="177.20" ego="av110" foe="av112">
        <minTTC time="169.50" position="-5.25,-4.32" type="10" value="2.37" speed="2.38"/>
        <maxDRAC time="164.70" position="-6.18,-5.25" type="11" value="1.50" speed="7.68"/>
        <PET time="172.75" position="-6.17,-5.25" type="17" value="0.63" speed="6.11"/>
    </conflict>
    <conflict begin="166.00" end="180.90" ego="av110" foe="av113">
        <minTTC time="173.50" position="-5.25,-4.32" type="12" value="1.28" speed="3.44"/>
        <maxDRAC time="172.80" position="-5.25,-4.32" type="12" value="1.50" speed="1.56"/>
        <PET time="176.46" position="-5.25,-4.32" type="17" value="2.06" speed="8.30"/>
    </conflict>
    <conflict begin="176.40" end="186.30" ego="sumo131" foe="av124">
        <minTTC time="178.40" position="-5.25,-4.35" type="10" value="2.50" speed="13.67"/>
        <maxDRAC time="178.60" position="-6.18,-5.25" type="11" value="3.66" speed="13.19"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="163.00" end="180.90" ego="av112" foe="av110">
        <minTTC time="169.50" position="-5.25,-4.32" type="11" value="2.37" speed="5.99"/>
        <maxDRAC time="164.70" position="-6.18,-5.25" type="10" value="1.50" speed="8.30"/>
        <PET time="172.75" position="-6.17,-5.25" type="17" value="0.63" speed="8.30"/>
    </conflict>
    <conflict begin="176.40" end="189.10" ego="sumo131" foe="av125">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="178.60" position="-6.18,-5.25" type="11" value="3.13" speed="13.19"/>
        <PET time="186.16" position="-6.18,-5.25" type="17" value="2.16" speed="6.46"/>
    </conflict>
    <conflict begin="165.90" end="183.40" ego="sumo121" foe="sumo123">
        <minTTC time="166.30" position="5.25,-0.18" type="10" value="3.82" speed="11.57"/>
        <maxDRAC time="168.40" position="6.24,1.11" type="11" value="3.09" speed="9.74"/>
        <PET time="178.78" position="5.25,-0.18" type="17" value="1.66" speed="10.57"/>
    </conflict>
    <conflict begin="176.40" end="191.00" ego="sumo131" foe="av126">
        <minTTC time="185.20" position="-1.90,-5.25" type="13" value="3.45" speed="2.10"/>
        <maxDRAC time="178.60" position="-1.90,-5.25" type="11" value="3.00" speed="13.19"/>
        <PET time="187.05" position="-1.90,-5.25" type="17" value="1.23" speed="7.54"/>
    </conflict>
    <conflict begin="166.00" end="180.90" ego="av113" foe="av110">
        <minTTC time="173.50" position="-5.25,-4.32" type="13" value="1.28" speed="6.71"/>
        <maxDRAC time="172.80" position="-5.25,-4.32" type="13" value="1.50" speed="6.26"/>
        <PET time="176.46" position="-5.25,-4.32" type="17" value="2.06" speed="7.58"/>
    </conflict>
    <conflict begin="179.40" end="191.00" ego="av129" foe="av126">
        <minTTC time="183.30" position="0.73,-4.85" type="11" value="2.86" speed="8.28"/>
        <maxDRAC time="184.50" position="0.83,-2.17" type="10" value="9.40" speed="3.99"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="176.40" end="192.90" ego="av124" foe="sumo131">
        <minTTC time="178.40" position="-5.25,-4.35" type="11" value="2.50" speed="4.96"/>
        <maxDRAC time="178.60" position="-6.18,-5.25" type="10" value="3.66" speed="4.94"/>
        <PET time="186.16" position="-6.17,-5.25" type="17" value="4.91" speed="8.30"/>
    </conflict>
    <conflict begin="176.40" end="193.90" ego="av125" foe="sumo131">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="178.60" position="-6.18,-5.25" type="10" value="3.13" speed="6.20"/>
        <PET time="186.16" position="-6.18,-5.25" type="17" value="2.16" speed="8.30"/>
    </conflict>
    <conflict begin="176.40" end="193.90" ego="av126" foe="sumo131">
        <minTTC time="185.20" position="-1.90,-5.25" type="12" value="3.45" speed="7.46"/>
        <maxDRAC time="178.60" position="-1.90,-5.25" type="10" value="3.00" speed="8.30"/>
        <PET time="187.05" position="-1.90,-5.25" type="17" value="1.23" speed="5.13"/>
    </conflict>
    <conflict begin="179.40" end="199.00" ego="av126" foe="av129">
        <minTTC time="183.30" position="0.73,-4.85" type="10" value="2.86" speed="3.58"/>
        <maxDRAC time="184.50" position="0.83,-2.17" type="11" value="9.40" speed="5.83"/>
        <PET time="191.62" position="0.73,-4.85" type="17" value="6.11" speed="8.30"/>
    </conflict>
    <conflict begin="183.50" end="202.40" ego="sumo134" foe="av128">
        <minTTC time="193.00" position="5.25,-1.87" type="10" value="2.32" speed="4.50"/>
        <maxDRAC time="185.30" position="4.28,-0.45" type="11" value="1.23" speed="10.39"/>
        <PET time="195.19" position="5.25,-1.87" type="17" value="0.10" speed="11.76"/>
    </conflict>
    <conflict begin="183.50" end="196.90" ego="sumo134" foe="av132">
        <minTTC time="187.50" position="-0.73,4.85" type="11" value="1.87" speed="8.21"/>
        <maxDRAC time="186.80" position="-0.73,4.85" type="11" value="2.00" speed="9.38"/>
        <PET time="192.96" position="-0.73,4.85" type="17" value="1.45" speed="7.02"/>
    </conflict>
    <conflict begin="190.20" end="206.40" ego="av137" foe="sumo143">
        <minTTC time="196.40" position="1.75,4.32" type="10" value="3.57" speed="5.62"/>
        <maxDRAC time="194.40" position="2.65,5.25" type="11" value="0.98" speed="7.08"/>
        <PET time="201.56" position="1.75,4.32" type="17" value="1.09" speed="8.30"/>
    </conflict>
    <conflict begin="183.50" end="200.10" ego="av132" foe="sumo134">
        <minTTC time="187.50" position="-0.73,4.85" type="10" value="1.87" speed="8.30"/>
        <maxDRAC time="186.80" position="-0.73,4.85" type="10" value="2.00" speed="8.30"/>
        <PET time="192.96" position="-0.73,4.85" type="17" value="1.45" speed="8.30"/>
    </conflict>
    <conflict begin="183.50" end="200.10" ego="av128" foe="sumo134">
        <minTTC time="193.00" position="5.25,-1.87" type="11" value="2.32" speed="2.68"/>
        <maxDRAC time="185.30" position="4.28,-0.45" type="10" value="1.23" speed="5.38"/>
        <PET time="195.19" position="5.25,-1.87" type="17" value="0.10" speed="6.59"/>
    </conflict>
    <conflict begin="200.70" end="211.90" ego="sumo149" foe="av145">
        <minTTC time="201.60" position="-5.25,-0.85" type="10" value="3.68" speed="12.89"/>
        <maxDRAC time="203.30" position="-6.18,-1.75" type="11" value="3.34" speed="12.02"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="190.20" end="206.40" ego="sumo143" foe="av137">
        <minTTC time="196.40" position="1.75,4.32" type="11" value="3.57" speed="5.10"/>
        <maxDRAC time="194.40" position="2.65,5.25" type="10" value="0.98" speed="3.57"/>
        <PET time="201.56" position="1.75,4.32" type="17" value="1.09" speed="8.62"/>
    </conflict>
    <conflict begin="200.70" end="215.00" ego="sumo149" foe="sumo150">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="201.80" position="1.75,-2.65" type="10" value="3.31" speed="12.94"/>
        <PET time="212.27" position="0.85,-1.75" type="17" value="3.16" speed="7.08"/>
    </conflict>
    <conflict begin="199.90" end="215.00" ego="av136" foe="sumo150">
        <minTTC time="207.10" position="0.25,3.03" type="11" value="1.62" speed="3.28"/>
        <maxDRAC time="202.40" position="1.75,-1.12" type="10" value="2.53" speed="6.11"/>
        <PET time="209.72" position="0.25,3.03" type="17" value="0.40" speed="7.46"/>
    </conflict>
    <conflict begin="199.90" end="216.70" ego="sumo150" foe="av136">
        <minTTC time="207.10" position="0.25,3.03" type="10" value="1.62" speed="3.25"/>
        <maxDRAC time="202.40" position="1.75,-1.12" type="11" value="2.53" speed="11.54"/>
        <PET time="209.72" position="0.25,3.03" type="17" value="0.40" speed="11.01"/>
    </conflict>
    <conflict begin="200.70" end="215.00" ego="sumo150" foe="sumo149">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="201.80" position="1.75,-2.65" type="11" value="3.31" speed="14.18"/>
        <PET time="212.27" position="0.85,-1.75" type="17" value="3.16" speed="14.70"/>
    </conflict>
    <conflict begin="200.70" end="218.50" ego="av145" foe="sumo149">
        <minTTC time="201.60" position="-5.25,-0.85" type="11" value="3.68" speed="7.19"/>
        <maxDRAC time="203.30" position="-6.18,-1.75" type="10" value="3.34" speed="5.36"/>
        <PET time="210.99" position="-6.18,-1.75" type="17" value="4.61" speed="8.30"/>
    </conflict>
    <conflict begin="227.00" end="236.20" ego="av167" foe="sumo168">
        <minTTC time="230.60" position="-0.85,5.25" type="11" value="3.82" speed="8.30"/>
        <maxDRAC time="232.70" position="-0.85,5.25" type="11" value="1.48" speed="7.36"/>
        <PET time="235.40" position="-0.85,5.25" type="17" value="0.20" speed="8.30"/>
    </conflict>
    <conflict begin="220.20" end="231.70" ego="av157" foe="av156">
        <minTTC time="224.70" position="5.25,-1.90" type="11" value="2.59" speed="8.30"/>
        <maxDRAC time="225.30" position="4.28,-0.45" type="10" value="4.05" speed="8.28"/>
        <PET time="229.25" position="5.25,-1.90" type="17" value="2.64" speed="8.30"/>
    </conflict>
    <conflict begin="227.00" end="236.20" ego="sumo168" foe="av167">
        <minTTC time="230.60" position="-0.85,5.25" type="10" value="3.82" speed="4.21"/>
        <maxDRAC time="232.70" position="-0.85,5.25" type="10" value="1.48" speed="1.55"/>
        <PET time="235.40" position="-0.85,5.25" type="17" value="0.20" speed="9.10"/>
    </conflict>
    <conflict begin="228.40" end="238.20" ego="sumo172" foe="sumo166">
        <minTTC time="230.40" position="1.11,-6.24" type="11" value="1.86" speed="13.71"/>
        <maxDRAC time="230.50" position="1.11,-6.24" type="11" value="3.67" speed="13.33"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="228.40" end="241.50" ego="sumo172" foe="sumo168">
        <minTTC time="230.40" position="-1.75,1.10" type="10" value="3.94" speed="13.71"/>
        <maxDRAC time="230.70" position="-0.25,-3.03" type="11" value="3.05" speed="12.49"/>
        <PET time="237.90" position="-0.25,-3.03" type="17" value="2.06" speed="6.89"/>
    </conflict>
    <conflict begin="227.40" end="243.20" ego="sumo168" foe="av169">
        <minTTC time="234.00" position="-3.65,-0.10" type="10" value="1.82" speed="4.51"/>
        <maxDRAC time="231.10" position="-1.75,3.62" type="11" value="1.03" speed="4.43"/>
        <PET time="236.47" position="-3.65,-0.10" type="17" value="0.92" speed="11.48"/>
    </conflict>
    <conflict begin="228.40" end="243.20" ego="sumo172" foe="av169">
        <minTTC time="230.40" position="-2.17,-0.83" type="11" value="2.33" speed="13.71"/>
        <maxDRAC time="230.50" position="-2.17,-0.83" type="11" value="2.89" speed="13.33"/>
        <PET time="238.50" position="-2.17,-0.83" type="17" value="1.33" speed="7.68"/>
    </conflict>
    <conflict begin="220.20" end="235.90" ego="av156" foe="av157">
        <minTTC time="224.70" position="5.25,-1.90" type="10" value="2.59" speed="8.01"/>
        <maxDRAC time="225.30" position="4.28,-0.45" type="11" value="4.05" speed="7.47"/>
        <PET time="229.25" position="5.25,-1.90" type="17" value="2.64" speed="8.30"/>
    </conflict>
    <conflict begin="223.50" end="238.20" ego="sumo166" foe="sumo161">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="226.30" position="-6.15,-5.25" type="11" value="3.28" speed="10.46"/>
        <PET time="234.10" position="-5.25,-4.35" type="17" value="2.18" speed="12.36"/>
    </conflict>
    <conflict begin="228.40" end="239.20" ego="sumo166" foe="sumo172">
        <minTTC time="230.40" position="1.11,-6.24" type="10" value="1.86" speed="3.75"/>
        <maxDRAC time="230.50" position="1.11,-6.24" type="10" value="3.67" speed="3.91"/>
        <PET time="236.86" position="1.11,-6.24" type="17" value="4.16" speed="12.39"/>
    </conflict>
    <conflict begin="228.40" end="244.90" ego="sumo168" foe="sumo172">
        <minTTC time="230.40" position="-1.75,1.10" type="11" value="3.94" speed="3.85"/>
        <maxDRAC time="230.70" position="-0.25,-3.03" type="10" value="3.05" speed="4.46"/>
        <PET time="237.90" position="-0.25,-3.03" type="17" value="2.06" speed="12.84"/>
    </conflict>
    <conflict begin="223.50" end="238.20" ego="sumo161" foe="sumo166">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="226.30" position="-6.15,-5.25" type="10" value="3.28" speed="8.36"/>
        <PET time="234.10" position="-5.25,-4.35" type="17" value="2.18" speed="9.43"/>
    </conflict>
    <conflict begin="228.40" end="246.60" ego="sumo172" foe="av162">
        <minTTC time="236.10" position="-5.25,1.87" type="10" value="4.59" speed="3.04"/>
        <maxDRAC time="231.40" position="-4.28,0.45" type="11" value="1.89" speed="9.34"/>
        <PET time="239.96" position="-5.25,1.87" type="17" value="0.11" speed="9.91"/>
    </conflict>
    <conflict begin="227.40" end="243.20" ego="av167" foe="av169">
        <minTTC time="233.70" position="0.45,4.28" type="10" value="3.29" speed="3.84"/>
        <maxDRAC time="232.70" position="1.90,5.25" type="11" value="2.32" speed="7.36"/>
        <PET time="237.32" position="0.45,4.28" type="17" value="1.46" speed="8.30"/>
    </conflict>
    <conflict begin="227.40" end="241.70" ego="av169" foe="av167">
        <minTTC time="233.70" position="0.45,4.28" type="11" value="3.29" speed="4.96"/>
        <maxDRAC time="232.70" position="1.90,5.25" type="10" value="2.32" speed="5.53"/>
        <PET time="237.32" position="0.45,4.28" type="17" value="1.46" speed="8.19"/>
    </conflict>
    <conflict begin="227.40" end="241.50" ego="av169" foe="sumo168">
        <minTTC time="234.00" position="-3.65,-0.10" type="11" value="1.82" speed="4.77"/>
        <maxDRAC time="231.10" position="-1.75,3.62" type="10" value="1.03" speed="8.30"/>
        <PET time="236.47" position="-3.65,-0.10" type="17" value="0.92" speed="7.28"/>
    </conflict>
    <conflict begin="228.40" end="244.90" ego="av169" foe="sumo172">
        <minTTC time="230.40" position="-2.17,-0.83" type="10" value="2.33" speed="8.30"/>
        <maxDRAC time="230.50" position="-2.17,-0.83" type="10" value="2.89" speed="8.30"/>
        <PET time="238.50" position="-2.17,-0.83" type="17" value="1.33" speed="8.30"/>
    </conflict>
    <conflict begin="247.50" end="256.50" ego="sumo189" foe="av171">
        <minTTC time="249.00" position="1.12,1.75" type="11" value="2.60" speed="14.38"/>
        <maxDRAC time="249.50" position="1.12,1.75" type="11" value="3.10" speed="13.70"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="228.40" end="244.90" ego="av162" foe="sumo172">
        <minTTC time="236.10" position="-5.25,1.87" type="11" value="4.59" speed="2.85"/>
        <maxDRAC time="231.40" position="-4.28,0.45" type="10" value="1.89" speed="3.90"/>
        <PET time="239.96" position="-5.25,1.87" type="17" value="0.11" speed="8.29"/>
    </conflict>
    <conflict begin="243.00" end="259.90" ego="av181" foe="sumo178">
        <minTTC time="252.40" position="-5.25,1.87" type="11" value="2.65" speed="1.65"/>
        <maxDRAC time="252.10" position="-4.28,0.45" type="10" value="0.30" speed="1.73"/>
        <PET time="254.95" position="-5.25,1.87" type="17" value="0.14" speed="7.11"/>
    </conflict>
    <conflict begin="237.80" end="255.00" ego="av174" foe="av175">
        <minTTC time="244.50" position="5.25,-1.90" type="10" value="2.49" speed="7.46"/>
        <maxDRAC time="244.40" position="4.28,-0.45" type="11" value="3.12" speed="7.26"/>
        <PET time="247.82" position="5.25,-1.90" type="17" value="2.13" speed="8.30"/>
    </conflict>
    <conflict begin="236.70" end="256.60" ego="av173" foe="sumo178">
        <minTTC time="238.60" position="1.12,-6.27" type="10" value="2.15" speed="8.10"/>
        <maxDRAC time="237.60" position="1.12,-6.27" type="10" value="2.05" speed="8.30"/>
        <PET time="252.39" position="1.12,-6.27" type="17" value="1.48" speed="8.30"/>
    </conflict>
    <conflict begin="240.70" end="260.50" ego="av173" foe="sumo183">
        <minTTC time="247.70" position="4.35,-5.25" type="11" value="3.22" speed="3.46"/>
        <maxDRAC time="247.10" position="5.25,-6.18" type="10" value="1.05" speed="3.28"/>
        <PET time="252.88" position="5.25,-6.17" type="17" value="1.42" speed="8.30"/>
    </conflict>
    <conflict begin="245.00" end="262.00" ego="sumo185" foe="av181">
        <minTTC time="249.30" position="-6.18,-5.25" type="11" value="2.24" speed="5.62"/>
        <maxDRAC time="246.00" position="-6.17,-5.25" type="11" value="1.93" speed="12.77"/>
        <PET time="258.34" position="-6.17,-5.25" type="17" value="1.45" speed="6.80"/>
    </conflict>
    <conflict begin="236.70" end="256.60" ego="sumo178" foe="av173">
        <minTTC time="238.60" position="1.12,-6.27" type="11" value="2.15" speed="12.82"/>
        <maxDRAC time="237.60" position="1.12,-6.27" type="11" value="2.05" speed="14.64"/>
        <PET time="252.39" position="1.12,-6.27" type="17" value="1.48" speed="6.60"/>
    </conflict>
    <conflict begin="243.00" end="262.00" ego="sumo178" foe="av181">
        <minTTC time="252.40" position="-5.25,1.87" type="10" value="2.65" speed="4.16"/>
        <maxDRAC time="252.10" position="-4.28,0.45" type="11" value="0.30" speed="3.49"/>
        <PET time="254.95" position="-5.25,1.87" type="17" value="0.14" speed="11.37"/>
    </conflict>
    <conflict begin="242.20" end="265.90" ego="sumo176" foe="av179">
        <minTTC time="254.60" position="-0.25,-3.03" type="10" value="2.80" speed="3.78"/>
        <maxDRAC time="244.50" position="-1.75,1.12" type="11" value="1.57" speed="7.06"/>
        <PET time="257.12" position="-0.25,-3.03" type="17" value="0.38" speed="10.71"/>
    </conflict>
    <conflict begin="245.00" end="265.90" ego="av181" foe="sumo185">
        <minTTC time="249.30" position="-6.18,-5.25" type="10" value="2.24" speed="7.14"/>
        <maxDRAC time="246.00" position="-6.17,-5.25" type="10" value="1.93" speed="8.30"/>
        <PET time="258.34" position="-6.17,-5.25" type="17" value="1.45" speed="8.30"/>
    </conflict>
    <conflict begin="237.80" end="250.80" ego="av175" foe="av174">
        <minTTC time="244.50" position="5.25,-1.90" type="11" value="2.49" speed="4.80"/>
        <maxDRAC time="244.40" position="4.28,-0.45" type="10" value="3.12" speed="4.68"/>
        <PET time="247.82" position="5.25,-1.90" type="17" value="2.13" speed="6.72"/>
    </conflict>
    <conflict begin="240.70" end="256.60" ego="sumo183" foe="av173">
        <minTTC time="247.70" position="4.35,-5.25" type="10" value="3.22" speed="4.11"/>
        <maxDRAC time="247.10" position="5.25,-6.18" type="11" value="1.05" speed="5.00"/>
        <PET time="252.88" position="5.25,-6.17" type="17" value="1.42" speed="6.52"/>
    </conflict>
    <conflict begin="250.10" end="265.90" ego="sumo190" foe="sumo185">
        <minTTC time="250.10" position="4.35,-5.25" type="10" value="3.39" speed="10.83"/>
        <maxDRAC time="250.10" position="4.35,-5.25" type="10" value="0.78" speed="10.83"/>
        <PET time="262.27" position="5.25,-6.15" type="17" value="1.43" speed="6.83"/>
    </conflict>
    <conflict begin="250.10" end="268.10" ego="sumo190" foe="sumo189">
        <minTTC time="259.60" position="5.25,0.85" type="13" value="40.71" speed="0.29"/>
        <maxDRAC time="250.30" position="6.15,1.75" type="10" value="3.24" speed="10.73"/>
        <PET time="263.54" position="5.25,0.85" type="17" value="3.27" speed="8.49"/>
    </conflict>
    <conflict begin="247.50" end="263.90" ego="av171" foe="sumo189">
        <minTTC time="249.00" position="1.12,1.75" type="10" value="2.60" speed="4.34"/>
        <maxDRAC time="249.50" position="1.12,1.75" type="10" value="3.10" speed="5.32"/>
        <PET time="257.88" position="1.12,1.75" type="17" value="7.26" speed="8.30"/>
    </conflict>
    <conflict begin="250.10" end="269.90" ego="sumo185" foe="sumo190">
        <minTTC time="250.10" position="4.35,-5.25" type="11" value="3.39" speed="5.52"/>
        <maxDRAC time="250.10" position="4.35,-5.25" type="11" value="0.78" speed="5.52"/>
        <PET time="262.27" position="5.25,-6.15" type="17" value="1.43" speed="13.20"/>
    </conflict>
    <conflict begin="242.20" end="262.40" ego="av179" foe="sumo176">
        <minTTC time="254.60" position="-0.25,-3.03" type="11" value="2.80" speed="3.88"/>
        <maxDRAC time="244.50" position="-1.75,1.12" type="10" value="1.57" speed="8.30"/>
        <PET time="257.12" position="-0.25,-3.03" type="17" value="0.38" speed="6.44"/>
    </conflict>
    <conflict begin="250.10" end="268.10" ego="sumo189" foe="sumo190">
        <minTTC time="259.60" position="5.25,0.85" type="12" value="40.71" speed="0.56"/>
        <maxDRAC time="250.30" position="6.15,1.75" type="11" value="3.24" speed="10.14"/>
        <PET time="263.54" position="5.25,0.85" type="17" value="3.27" speed="7.27"/>
    </conflict>
    <conflict begin="258.80" end="277.50" ego="av186" foe="av195">
        <minTTC time="269.40" position="0.21,5.25" type="12" value="1.26" speed="4.76"/>
        <maxDRAC time="269.40" position="0.21,5.25" type="12" value="2.12" speed="4.76"/>
        <PET time="270.76" position="0.21,5.25" type="17" value="0.65" speed="8.30"/>
    </conflict>
    <conflict begin="258.80" end="276.30" ego="av195" foe="av186">
        <minTTC time="269.40" position="0.21,5.25" type="13" value="1.26" speed="5.36"/>
        <maxDRAC time="269.40" position="0.21,5.25" type="13" value="2.12" speed="5.36"/>
        <PET time="270.76" position="0.21,5.25" type="17" value="0.65" speed="7.41"/>
    </conflict>
    <conflict begin="273.80" end="289.70" ego="av199" foe="sumo204">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="273.80" position="1.75,4.32" type="10" value="2.06" speed="8.30"/>
        <PET time="285.55" position="2.65,5.25" type="17" value="0.85" speed="8.21"/>
    </conflict>
    <conflict begin="271.60" end="287.80" ego="sumo202" foe="sumo198">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="276.70" position="-1.75,2.65" type="11" value="0.06" speed="1.67"/>
        <PET time="283.65" position="-1.75,2.65" type="17" value="1.37" speed="7.40"/>
    </conflict>
    <conflict begin="271.40" end="292.60" ego="sumo204" foe="sumo200">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="274.30" position="1.75,0.85" type="11" value="1.51" speed="9.72"/>
        <PET time="285.71" position="2.65,1.75" type="17" value="1.41" speed="13.27"/>
    </conflict>
    <conflict begin="273.80" end="292.30" ego="sumo204" foe="av199">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="273.80" position="1.75,4.32" type="11" value="2.06" speed="11.97"/>
        <PET time="285.55" position="2.65,5.25" type="17" value="0.85" speed="12.47"/>
    </conflict>
    <conflict begin="279.80" end="294.40" ego="sumo208" foe="av201">
        <minTTC time="285.20" position="-5.25,-0.85" type="10" value="9.52" speed="1.05"/>
        <maxDRAC time="282.10" position="-6.18,-5.25" type="11" value="2.23" speed="12.00"/>
        <PET time="289.15" position="-5.25,-0.85" type="17" value="1.08" speed="10.16"/>
    </conflict>
    <conflict begin="279.80" end="294.40" ego="sumo208" foe="sumo206">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="281.70" position="-2.65,-5.25" type="11" value="3.29" speed="13.80"/>
        <PET time="290.13" position="-1.75,-0.85" type="17" value="1.57" speed="12.54"/>
    </conflict>
    <conflict begin="279.80" end="294.40" ego="sumo206" foe="sumo208">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="281.70" position="-2.65,-5.25" type="10" value="3.29" speed="2.75"/>
        <PET time="290.13" position="-1.75,-0.85" type="17" value="1.57" speed="8.43"/>
    </conflict>
    <conflict begin="271.60" end="290.60" ego="sumo198" foe="sumo202">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="276.70" position="-1.75,2.65" type="10" value="0.06" speed="0.30"/>
        <PET time="283.65" position="-1.75,2.65" type="17" value="1.37" speed="7.79"/>
    </conflict>
    <conflict begin="271.40" end="289.70" ego="sumo200" foe="sumo204">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="274.30" position="1.75,0.85" type="10" value="1.51" speed="2.71"/>
        <PET time="285.71" position="2.65,1.75" type="17" value="1.41" speed="7.85"/>
    </conflict>
    <conflict begin="274.60" end="295.50" ego="sumo200" foe="av201">
        <minTTC time="284.50" position="-5.25,2.65" type="10" value="3.67" speed="3.20"/>
        <maxDRAC time="284.20" position="-5.25,2.65" type="10" value="0.66" speed="2.61"/>
        <PET time="288.66" position="-5.25,2.65" type="17" value="1.13" speed="12.79"/>
    </conflict>
    <conflict begin="274.60" end="295.50" ego="av199" foe="av201">
        <minTTC time="284.40" position="-5.25,6.18" type="10" value="3.01" speed="6.23"/>
        <maxDRAC time="277.00" position="-4.33,5.25" type="11" value="0.77" speed="8.10"/>
        <PET time="288.04" position="-5.25,6.17" type="17" value="0.87" speed="8.30"/>
    </conflict>
    <conflict begin="291.80" end="303.90" ego="sumo215" foe="sumo212">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="291.80" position="-0.73,4.82" type="10" value="3.19" speed="16.04"/>
        <PET time="299.93" position="-0.81,2.19" type="17" value="2.05" speed="8.52"/>
    </conflict>
    <conflict begin="291.80" end="306.20" ego="av209" foe="sumo215">
        <minTTC time="298.60" position="-5.25,0.18" type="11" value="1.85" speed="4.50"/>
        <maxDRAC time="294.60" position="-6.27,-1.12" type="10" value="1.62" speed="3.07"/>
        <PET time="300.95" position="-5.25,0.18" type="17" value="0.97" speed="6.87"/>
    </conflict>
    <conflict begin="274.60" end="292.30" ego="av201" foe="av199">
        <minTTC time="284.40" position="-5.25,6.18" type="11" value="3.01" speed="4.81"/>
        <maxDRAC time="277.00" position="-4.33,5.25" type="10" value="0.77" speed="5.88"/>
        <PET time="288.04" position="-5.25,6.17" type="17" value="0.87" speed="7.41"/>
    </conflict>
    <conflict begin="274.60" end="292.60" ego="av201" foe="sumo200">
        <minTTC time="284.50" position="-5.25,2.65" type="11" value="3.67" speed="4.77"/>
        <maxDRAC time="284.20" position="-5.25,2.65" type="11" value="0.66" speed="4.99"/>
        <PET time="288.66" position="-5.25,2.65" type="17" value="1.13" speed="8.27"/>
    </conflict>
    <conflict begin="279.80" end="294.40" ego="av201" foe="sumo208">
        <minTTC time="285.20" position="-5.25,-0.85" type="11" value="9.52" speed="2.02"/>
        <maxDRAC time="282.10" position="-6.18,-5.25" type="10" value="2.23" speed="4.48"/>
        <PET time="289.15" position="-5.25,-0.85" type="17" value="1.08" speed="8.06"/>
    </conflict>
    <conflict begin="291.80" end="307.90" ego="sumo215" foe="av209">
        <minTTC time="298.60" position="-5.25,0.18" type="10" value="1.85" speed="4.00"/>
        <maxDRAC time="294.60" position="-6.27,-1.12" type="11" value="1.62" speed="9.42"/>
        <PET time="300.95" position="-5.25,0.18" type="17" value="0.97" speed="11.29"/>
    </conflict>
    <conflict begin="291.80" end="306.20" ego="sumo212" foe="sumo215">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="291.80" position="-0.73,4.82" type="11" value="3.19" speed="11.72"/>
        <PET time="299.93" position="-0.81,2.19" type="17" value="2.05" speed="12.92"/>
    </conflict>
    <conflict begin="291.80" end="306.20" ego="sumo213" foe="sumo215">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="295.20" position="-0.81,2.19" type="10" value="1.40" speed="3.59"/>
        <PET time="302.27" position="-0.73,4.82" type="17" value="1.44" speed="7.09"/>
    </conflict>
    <conflict begin="291.80" end="309.40" ego="sumo215" foe="sumo213">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="295.20" position="-0.81,2.19" type="11" value="1.40" speed="6.73"/>
        <PET time="302.27" position="-0.73,4.82" type="17" value="1.44" speed="13.64"/>
    </conflict>
    <conflict begin="297.20" end="312.00" ego="sumo218" foe="av214">
        <minTTC time="304.00" position="-4.35,5.25" type="10" value="2.73" speed="5.27"/>
        <maxDRAC time="304.10" position="-5.25,6.17" type="11" value="1.51" speed="4.83"/>
        <PET time="308.41" position="-5.25,6.17" type="17" value="1.49" speed="6.57"/>
    </conflict>
    <conflict begin="302.60" end="315.40" ego="av219" foe="sumo217">
        <minTTC time="307.60" position="5.25,-1.87" type="11" value="2.46" speed="7.20"/>
        <maxDRAC time="308.00" position="5.25,-1.87" type="11" value="1.06" speed="6.16"/>
        <PET time="310.45" position="5.25,-1.87" type="17" value="0.14" speed="8.04"/>
    </conflict>
    <conflict begin="304.60" end="316.10" ego="sumo221" foe="sumo218">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="308.00" position="-6.15,-1.75" type="11" value="2.48" speed="8.64"/>
        <PET time="312.04" position="-6.15,-1.75" type="17" value="1.43" speed="6.86"/>
    </conflict>
    <conflict begin="299.60" end="317.20" ego="sumo217" foe="av216">
        <minTTC time="307.80" position="0.18,5.25" type="10" value="1.69" speed="3.81"/>
        <maxDRAC time="302.90" position="-1.12,6.27" type="11" value="1.19" speed="4.26"/>
        <PET time="309.46" position="0.18,5.25" type="17" value="0.31" speed="10.37"/>
    </conflict>
    <conflict begin="302.60" end="317.10" ego="sumo217" foe="av219">
        <minTTC time="307.60" position="5.25,-1.87" type="10" value="2.46" speed="3.47"/>
        <maxDRAC time="308.00" position="5.25,-1.87" type="10" value="1.06" speed="4.23"/>
        <PET time="310.45" position="5.25,-1.87" type="17" value="0.14" speed="10.12"/>
    </conflict>
    <conflict begin="299.60" end="317.20" ego="sumo218" foe="av216">
        <minTTC time="307.80" position="-4.35,5.25" type="10" value="2.73" speed="2.80"/>
        <maxDRAC time="300.10" position="-5.25,6.18" type="11" value="1.13" speed="7.83"/>
        <PET time="311.04" position="-4.35,5.25" type="17" value="1.36" speed="11.10"/>
    </conflict>
    <conflict begin="304.60" end="319.60" ego="sumo218" foe="sumo221">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="308.00" position="-6.15,-1.75" type="10" value="2.48" speed="3.18"/>
        <PET time="312.04" position="-6.15,-1.75" type="17" value="1.43" speed="12.00"/>
    </conflict>
    <conflict begin="297.20" end="316.10" ego="av214" foe="sumo218">
        <minTTC time="304.00" position="-4.35,5.25" type="11" value="2.73" speed="4.61"/>
        <maxDRAC time="304.10" position="-5.25,6.17" type="10" value="1.51" speed="4.72"/>
        <PET time="308.41" position="-5.25,6.17" type="17" value="1.49" speed="8.30"/>
    </conflict>
    <conflict begin="299.60" end="315.40" ego="av216" foe="sumo217">
        <minTTC time="307.80" position="0.18,5.25" type="11" value="1.69" speed="4.33"/>
        <maxDRAC time="302.90" position="-1.12,6.27" type="10" value="1.19" speed="8.24"/>
        <PET time="309.46" position="0.18,5.25" type="17" value="0.31" speed="5.58"/>
    </conflict>
    <conflict begin="299.60" end="316.10" ego="av216" foe="sumo218">
        <minTTC time="307.80" position="-4.35,5.25" type="11" value="2.73" speed="4.33"/>
        <maxDRAC time="300.10" position="-5.25,6.18" type="10" value="1.13" speed="8.30"/>
        <PET time="311.04" position="-4.35,5.25" type="17" value="1.36" speed="7.29"/>
    </conflict>
    <conflict begin="327.80" end="339.50" ego="av234" foe="sumo235">
        <minTTC time="332.10" position="6.24,1.11" type="11" value="2.28" speed="8.28"/>
        <maxDRAC time="327.90" position="5.25,-0.21" type="10" value="1.67" speed="8.30"/>
        <PET time="335.06" position="6.24,1.11" type="17" value="1.13" speed="8.10"/>
    </conflict>
    <conflict begin="323.80" end="339.70" ego="sumo233" foe="av231">
        <minTTC time="330.60" position="-0.25,-3.03" type="10" value="2.62" speed="4.18"/>
        <maxDRAC time="325.80" position="-1.75,1.12" type="11" value="2.75" speed="12.72"/>
        <PET time="333.01" position="-0.25,-3.03" type="17" value="0.40" speed="10.44"/>
    </conflict>
    <conflict begin="327.80" end="345.30" ego="av234" foe="sumo232">
        <minTTC time="333.40" position="0.81,-2.19" type="11" value="3.21" speed="5.45"/>
        <maxDRAC time="332.20" position="0.81,-2.19" type="11" value="1.34" speed="8.10"/>
        <PET time="338.10" position="0.73,-4.85" type="17" value="1.43" speed="8.30"/>
    </conflict>
    <conflict begin="327.80" end="339.50" ego="sumo235" foe="av234">
        <minTTC time="332.10" position="6.24,1.11" type="10" value="2.28" speed="4.78"/>
        <maxDRAC time="327.90" position="5.25,-0.21" type="11" value="1.67" speed="8.64"/>
        <PET time="335.06" position="6.24,1.11" type="17" value="1.13" speed="11.70"/>
    </conflict>
    <conflict begin="323.80" end="338.30" ego="av231" foe="sumo233">
        <minTTC time="330.60" position="-0.25,-3.03" type="11" value="2.62" speed="3.85"/>
        <maxDRAC time="325.80" position="-1.75,1.12" type="10" value="2.75" speed="8.30"/>
        <PET time="333.01" position="-0.25,-3.03" type="17" value="0.40" speed="7.38"/>
    </conflict>
    <conflict begin="327.80" end="342.10" ego="sumo232" foe="av234">
        <minTTC time="333.40" position="0.81,-2.19" type="10" value="3.21" speed="5.35"/>
        <maxDRAC time="332.20" position="0.81,-2.19" type="10" value="1.34" speed="4.60"/>
        <PET time="338.10" position="0.73,-4.85" type="17" value="1.43" speed="6.77"/>
    </conflict>
    <conflict begin="339.80" end="352.50" ego="av241" foe="sumo243">
        <minTTC time="344.40" position="5.25,0.85" type="11" value="2.82" speed="8.30"/>
        <maxDRAC time="339.80" position="6.18,1.75" type="10" value="2.65" speed="8.30"/>
        <PET time="347.33" position="5.25,0.85" type="17" value="1.12" speed="8.30"/>
    </conflict>
    <conflict begin="339.80" end="352.50" ego="sumo243" foe="av241">
        <minTTC time="344.40" position="5.25,0.85" type="10" value="2.82" speed="3.23"/>
        <maxDRAC time="339.80" position="6.18,1.75" type="11" value="2.65" speed="14.02"/>
        <PET time="347.33" position="5.25,0.85" type="17" value="1.12" speed="10.60"/>
    </conflict>
    <conflict begin="344.80" end="359.30" ego="sumo245" foe="sumo246">
        <minTTC time="346.60" position="-0.81,2.19" type="11" value="3.17" speed="12.13"/>
        <maxDRAC time="346.70" position="-0.73,4.82" type="10" value="3.51" speed="12.17"/>
        <PET time="355.05" position="-0.81,2.19" type="17" value="1.69" speed="8.27"/>
    </conflict>
    <conflict begin="344.80" end="361.30" ego="sumo246" foe="sumo245">
        <minTTC time="346.60" position="-0.81,2.19" type="10" value="3.17" speed="14.27"/>
        <maxDRAC time="346.70" position="-0.73,4.82" type="11" value="3.51" speed="13.82"/>
        <PET time="355.05" position="-0.81,2.19" type="17" value="1.69" speed="12.77"/>
    </conflict>
    <conflict begin="356.10" end="368.10" ego="sumo249" foe="sumo248">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="356.10" position="1.75,4.35" type="10" value="1.98" speed="11.55"/>
        <PET time="364.46" position="2.65,5.25" type="17" value="1.42" speed="7.67"/>
    </conflict>
    <conflict begin="356.10" end="371.30" ego="sumo248" foe="sumo249">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="356.10" position="1.75,4.35" type="11" value="1.98" speed="10.35"/>
        <PET time="364.46" position="2.65,5.25" type="17" value="1.42" speed="13.67"/>
    </conflict>
    <conflict begin="368.50" end="382.50" ego="sumo253" foe="av252">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="370.40" position="-6.18,-1.75" type="11" value="3.46" speed="14.01"/>
        <PET time="377.97" position="-6.17,-1.75" type="17" value="1.96" speed="6.41"/>
    </conflict>
    <conflict begin="369.20" end="385.70" ego="sumo254" foe="sumo253">
        <minTTC time="370.30" position="4.35,-1.75" type="10" value="2.63" speed="13.53"/>
        <maxDRAC time="370.40" position="4.35,-1.75" type="10" value="2.27" speed="13.50"/>
        <PET time="381.56" position="1.75,-2.65" type="17" value="1.27" speed="7.45"/>
    </conflict>
    <conflict begin="370.30" end="385.70" ego="sumo256" foe="sumo253">
        <minTTC time="376.10" position="-1.75,-0.85" type="11" value="453.39" speed="0.03"/>
        <maxDRAC time="370.40" position="-2.65,-1.75" type="10" value="3.26" speed="14.52"/>
        <PET time="381.33" position="-1.75,-0.85" type="17" value="1.50" speed="8.61"/>
    </conflict>
    <conflict begin="369.20" end="388.50" ego="sumo253" foe="sumo254">
        <minTTC time="370.30" position="4.35,-1.75" type="11" value="2.63" speed="14.46"/>
        <maxDRAC time="370.40" position="4.35,-1.75" type="11" value="2.27" speed="14.01"/>
        <PET time="381.56" position="1.75,-2.65" type="17" value="1.27" speed="12.78"/>
    </conflict>
    <conflict begin="370.30" end="385.70" ego="sumo253" foe="sumo256">
        <minTTC time="376.10" position="-1.75,-0.85" type="10" value="453.39" speed="0.66"/>
        <maxDRAC time="370.40" position="-2.65,-1.75" type="11" value="3.26" speed="14.01"/>
        <PET time="381.33" position="-1.75,-0.85" type="17" value="1.50" speed="11.97"/>
    </conflict>
    <conflict begin="372.90" end="390.60" ego="sumo256" foe="sumo258">
        <minTTC time="378.20" position="-1.75,-0.85" type="11" value="17.47" speed="0.66"/>
        <maxDRAC time="372.90" position="-1.75,-0.85" type="11" value="2.42" speed="11.15"/>
        <PET time="383.65" position="-2.65,-1.75" type="17" value="1.44" speed="13.41"/>
    </conflict>
    <conflict begin="373.40" end="390.70" ego="sumo256" foe="av255">
        <minTTC time="379.00" position="-1.75,-4.32" type="11" value="6.95" speed="2.00"/>
        <maxDRAC time="373.40" position="-1.75,-4.32" type="11" value="1.50" speed="8.90"/>
        <PET time="383.48" position="-2.65,-5.25" type="17" value="0.87" speed="13.67"/>
    </conflict>
    <conflict begin="379.40" end="390.70" ego="sumo262" foe="av255">
        <minTTC time="381.30" position="1.75,-6.18" type="11" value="2.49" speed="11.70"/>
        <maxDRAC time="382.50" position="1.75,-6.18" type="11" value="3.25" speed="10.17"/>
        <PET time="386.82" position="1.75,-6.17" type="17" value="1.60" speed="6.78"/>
    </conflict>
    <conflict begin="368.50" end="385.70" ego="av252" foe="sumo253">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="370.40" position="-6.18,-1.75" type="10" value="3.46" speed="8.30"/>
        <PET time="377.97" position="-6.17,-1.75" type="17" value="1.96" speed="8.27"/>
    </conflict>
    <conflict begin="372.90" end="387.60" ego="sumo258" foe="sumo256">
        <minTTC time="378.20" position="-1.75,-0.85" type="10" value="17.47" speed="4.17"/>
        <maxDRAC time="372.90" position="-1.75,-0.85" type="10" value="2.42" speed="14.70"/>
        <PET time="383.65" position="-2.65,-1.75" type="17" value="1.44" speed="7.47"/>
    </conflict>
    <conflict begin="385.00" end="400.70" ego="sumo264" foe="av263">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="390.20" position="0.18,5.25" type="10" value="1.48" speed="1.45"/>
        <PET time="394.23" position="0.18,5.25" type="17" value="1.41" speed="11.29"/>
    </conflict>
    <conflict begin="373.40" end="387.60" ego="av255" foe="sumo256">
        <minTTC time="379.00" position="-1.75,-4.32" type="10" value="6.95" speed="7.78"/>
        <maxDRAC time="373.40" position="-1.75,-4.32" type="10" value="1.50" speed="8.30"/>
        <PET time="383.48" position="-2.65,-5.25" type="17" value="0.87" speed="6.78"/>
    </conflict>
    <conflict begin="379.40" end="394.40" ego="av255" foe="sumo262">
        <minTTC time="381.30" position="1.75,-6.18" type="10" value="2.49" speed="2.55"/>
        <maxDRAC time="382.50" position="1.75,-6.18" type="10" value="3.25" speed="2.35"/>
        <PET time="386.82" position="1.75,-6.17" type="17" value="1.60" speed="8.30"/>
    </conflict>
    <conflict begin="389.50" end="404.20" ego="sumo271" foe="sumo268">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="391.70" position="3.60,1.75" type="11" value="3.26" speed="13.10"/>
        <PET time="400.08" position="3.60,1.75" type="17" value="1.71" speed="7.03"/>
    </conflict>
    <conflict begin="390.30" end="400.70" ego="sumo272" foe="av263">
        <minTTC time="391.60" position="-4.35,5.25" type="10" value="4.09" speed="15.84"/>
        <maxDRAC time="392.40" position="-5.25,6.18" type="11" value="3.56" speed="12.29"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="389.50" end="407.20" ego="sumo268" foe="sumo271">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="391.70" position="3.60,1.75" type="10" value="3.26" speed="5.13"/>
        <PET time="400.08" position="3.60,1.75" type="17" value="1.71" speed="12.40"/>
    </conflict>
    <conflict begin="385.00" end="399.00" ego="av263" foe="sumo264">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="390.20" position="0.18,5.25" type="11" value="1.48" speed="7.98"/>
        <PET time="394.23" position="0.18,5.25" type="17" value="1.41" speed="8.21"/>
    </conflict>
    <conflict begin="390.30" end="407.30" ego="av263" foe="sumo272">
        <minTTC time="391.60" position="-4.35,5.25" type="11" value="4.09" speed="3.79"/>
        <maxDRAC time="392.40" position="-5.25,6.18" type="10" value="3.56" speed="3.59"/>
        <PET time="403.72" position="-5.25,6.18" type="17" value="8.09" speed="8.30"/>
    </conflict>
    <conflict begin="401.70" end="422.80" ego="sumo272" foe="sumo281">
        <minTTC time="403.50" position="-5.25,-0.85" type="11" value="3.01" speed="2.51"/>
        <maxDRAC time="404.10" position="-6.15,-1.75" type="10" value="3.52" speed="2.99"/>
        <PET time="420.51" position="-6.15,-1.75" type="17" value="8.29" speed="16.16"/>
    </conflict>
    <conflict begin="402.80" end="420.20" ego="sumo272" foe="av278">
        <minTTC time="411.50" position="-6.15,-5.25" type="12" value="1.82" speed="3.69"/>
        <maxDRAC time="405.70" position="-6.15,-5.25" type="10" value="0.72" speed="2.71"/>
        <PET time="412.90" position="-6.15,-5.25" type="17" value="0.07" speed="8.22"/>
    </conflict>
    <conflict begin="403.40" end="417.80" ego="av278" foe="sumo272">
        <minTTC time="411.50" position="-6.15,-5.25" type="13" value="1.82" speed="3.08"/>
        <maxDRAC time="405.70" position="-6.15,-5.25" type="11" value="0.72" speed="8.30"/>
        <PET time="412.90" position="-6.15,-5.25" type="17" value="0.07" speed="7.69"/>
    </conflict>
    <conflict begin="403.40" end="420.30" ego="av278" foe="sumo276">
        <minTTC time="411.70" position="4.35,-5.25" type="11" value="4.75" speed="3.25"/>
        <maxDRAC time="411.30" position="4.35,-5.25" type="11" value="0.19" speed="2.82"/>
        <PET time="414.35" position="4.35,-5.25" type="17" value="0.38" speed="8.30"/>
    </conflict>
    <conflict begin="396.60" end="414.00" ego="av274" foe="av270">
        <minTTC time="400.50" position="5.25,-1.90" type="11" value="3.19" speed="8.30"/>
        <maxDRAC time="400.60" position="4.28,-0.45" type="10" value="0.95" speed="8.30"/>
        <PET time="408.10" position="4.28,-0.45" type="17" value="0.99" speed="8.30"/>
    </conflict>
    <conflict begin="396.00" end="416.40" ego="sumo276" foe="av273">
        <minTTC time="400.90" position="1.75,-6.18" type="11" value="2.56" speed="6.48"/>
        <maxDRAC time="401.70" position="1.75,-6.18" type="11" value="2.48" speed="7.50"/>
        <PET time="412.71" position="5.25,-6.18" type="17" value="1.45" speed="6.50"/>
    </conflict>
    <conflict begin="403.40" end="420.20" ego="sumo276" foe="av278">
        <minTTC time="411.70" position="4.35,-5.25" type="10" value="4.75" speed="2.07"/>
        <maxDRAC time="411.30" position="4.35,-5.25" type="10" value="0.19" speed="1.28"/>
        <PET time="414.35" position="4.35,-5.25" type="17" value="0.38" speed="8.91"/>
    </conflict>
    <conflict begin="407.00" end="420.30" ego="sumo276" foe="av280">
        <minTTC time="413.50" position="6.24,1.11" type="10" value="1.50" speed="5.62"/>
        <maxDRAC time="412.60" position="6.24,1.11" type="10" value="1.12" speed="3.97"/>
        <PET time="414.97" position="6.24,1.11" type="17" value="0.18" speed="10.03"/>
    </conflict>
    <conflict begin="396.60" end="413.00" ego="av270" foe="av274">
        <minTTC time="400.50" position="5.25,-1.90" type="10" value="3.19" speed="6.35"/>
        <maxDRAC time="400.60" position="4.28,-0.45" type="11" value="0.95" speed="6.30"/>
        <PET time="408.10" position="4.28,-0.45" type="17" value="0.99" speed="8.30"/>
    </conflict>
    <conflict begin="396.00" end="420.30" ego="av273" foe="sumo276">
        <minTTC time="400.90" position="1.75,-6.18" type="10" value="2.56" speed="8.27"/>
        <maxDRAC time="401.70" position="1.75,-6.18" type="10" value="2.48" speed="6.16"/>
        <PET time="412.71" position="5.25,-6.18" type="17" value="1.45" speed="8.30"/>
    </conflict>
    <conflict begin="407.00" end="420.30" ego="av280" foe="sumo276">
        <minTTC time="413.50" position="6.24,1.11" type="11" value="1.50" speed="6.88"/>
        <maxDRAC time="412.60" position="6.24,1.11" type="11" value="1.12" speed="6.78"/>
        <PET time="414.97" position="6.24,1.11" type="17" value="0.18" speed="8.25"/>
    </conflict>
    <conflict begin="404.30" end="428.20" ego="sumo282" foe="sumo281">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="404.40" position="-2.65,-1.75" type="10" value="2.75" speed="12.90"/>
        <PET time="423.84" position="-1.75,-0.85" type="17" value="1.49" speed="8.76"/>
    </conflict>
    <conflict begin="408.50" end="428.20" ego="sumo290" foe="sumo281">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="411.70" position="1.75,-2.65" type="11" value="0.10" speed="8.13"/>
        <PET time="424.06" position="1.75,-2.65" type="17" value="1.27" speed="7.57"/>
    </conflict>
    <conflict begin="402.00" end="417.80" ego="sumo281" foe="sumo272">
        <minTTC time="403.50" position="-5.25,-0.85" type="10" value="3.01" speed="15.43"/>
        <maxDRAC time="404.10" position="-6.15,-1.75" type="11" value="3.52" speed="12.81"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="404.30" end="428.20" ego="sumo281" foe="sumo282">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="404.40" position="-2.65,-1.75" type="11" value="2.75" speed="11.46"/>
        <PET time="423.84" position="-1.75,-0.85" type="17" value="1.49" speed="12.29"/>
    </conflict>
    <conflict begin="408.50" end="430.90" ego="sumo281" foe="sumo290">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="411.70" position="1.75,-2.65" type="10" value="0.10" speed="0.12"/>
        <PET time="424.06" position="1.75,-2.65" type="17" value="1.27" speed="12.80"/>
    </conflict>
    <conflict begin="409.80" end="431.00" ego="sumo281" foe="av284">
        <minTTC time="421.00" position="5.25,-2.65" type="10" value="2.49" speed="4.65"/>
        <maxDRAC time="420.60" position="5.25,-2.65" type="10" value="0.68" speed="3.84"/>
        <PET time="423.28" position="5.25,-2.65" type="17" value="0.09" speed="12.13"/>
    </conflict>
    <conflict begin="423.80" end="437.50" ego="av296" foe="av288">
        <minTTC time="425.70" position="5.25,4.32" type="10" value="3.95" speed="8.30"/>
        <maxDRAC time="425.00" position="5.25,4.32" type="10" value="0.85" speed="8.30"/>
        <PET time="432.56" position="5.25,4.32" type="17" value="1.42" speed="8.30"/>
    </conflict>
    <conflict begin="409.80" end="428.20" ego="av284" foe="sumo281">
        <minTTC time="421.00" position="5.25,-2.65" type="11" value="2.49" speed="3.54"/>
        <maxDRAC time="420.60" position="5.25,-2.65" type="11" value="0.68" speed="3.83"/>
        <PET time="423.28" position="5.25,-2.65" type="17" value="0.09" speed="4.41"/>
    </conflict>
    <conflict begin="419.40" end="441.40" ego="av294" foe="sumo289">
        <minTTC time="431.00" position="-0.73,4.85" type="10" value="3.16" speed="5.29"/>
        <maxDRAC time="422.60" position="-0.81,2.19" type="11" value="0.71" speed="7.70"/>
        <PET time="436.74" position="-0.81,2.19" type="17" value="1.41" speed="7.35"/>
    </conflict>
    <conflict begin="419.40" end="443.10" ego="sumo289" foe="av294">
        <minTTC time="431.00" position="-0.73,4.85" type="11" value="3.16" speed="1.45"/>
        <maxDRAC time="422.60" position="-0.81,2.19" type="10" value="0.71" speed="2.82"/>
        <PET time="436.74" position="-0.81,2.19" type="17" value="1.41" speed="11.26"/>
    </conflict>
    <conflict begin="433.40" end="448.20" ego="av302" foe="sumo292">
        <minTTC time="434.60" position="5.25,-1.87" type="11" value="5.89" speed="8.30"/>
        <maxDRAC time="439.50" position="5.25,-1.87" type="11" value="0.86" speed="5.82"/>
        <PET time="443.27" position="5.25,-1.87" type="17" value="0.14" speed="7.61"/>
    </conflict>
    <conflict begin="423.80" end="437.50" ego="av288" foe="av296">
        <minTTC time="425.70" position="5.25,4.32" type="11" value="3.95" speed="4.11"/>
        <maxDRAC time="425.00" position="5.25,4.32" type="11" value="0.85" speed="5.75"/>
        <PET time="432.56" position="5.25,4.32" type="17" value="1.42" speed="7.68"/>
    </conflict>
    <conflict begin="428.20" end="452.60" ego="sumo301" foe="av299">
        <minTTC time="444.40" position="-2.19,-0.81" type="10" value="2.20" speed="3.73"/>
        <maxDRAC time="428.40" position="-4.85,-0.73" type="11" value="1.64" speed="12.95"/>
        <PET time="446.29" position="-2.19,-0.81" type="17" value="0.19" speed="9.19"/>
    </conflict>
    <conflict begin="433.40" end="450.10" ego="sumo292" foe="av302">
        <minTTC time="434.60" position="5.25,-1.87" type="10" value="5.89" speed="3.69"/>
        <maxDRAC time="439.50" position="5.25,-1.87" type="10" value="0.86" speed="1.80"/>
        <PET time="443.27" position="5.25,-1.87" type="17" value="0.14" speed="10.92"/>
    </conflict>
    <conflict begin="438.70" end="457.80" ego="sumo309" foe="av297">
        <minTTC time="448.10" position="4.82,0.73" type="10" value="2.76" speed="4.19"/>
        <maxDRAC time="440.50" position="2.17,0.83" type="11" value="1.62" speed="11.00"/>
        <PET time="450.59" position="4.82,0.73" type="17" value="0.47" speed="11.20"/>
    </conflict>
    <conflict begin="431.00" end="461.00" ego="av297" foe="sumo303">
        <minTTC time="444.10" position="0.73,-4.85" type="10" value="5.24" speed="2.84"/>
        <maxDRAC time="431.80" position="0.81,-2.19" type="11" value="0.98" speed="8.02"/>
        <PET time="453.83" position="0.73,-4.85" type="17" value="1.46" speed="8.30"/>
    </conflict>
    <conflict begin="452.60" end="461.70" ego="sumo320" foe="sumo314">
        <minTTC time="454.10" position="-1.75,6.15" type="11" value="2.00" speed="15.41"/>
        <maxDRAC time="454.20" position="-1.75,6.15" type="11" value="3.50" speed="14.96"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="438.70" end="455.50" ego="av297" foe="sumo309">
        <minTTC time="448.10" position="4.82,0.73" type="11" value="2.76" speed="1.71"/>
        <maxDRAC time="440.50" position="2.17,0.83" type="10" value="1.62" speed="3.19"/>
        <PET time="450.59" position="4.82,0.73" type="17" value="0.47" speed="7.58"/>
    </conflict>
    <conflict begin="428.20" end="452.10" ego="av299" foe="sumo301">
        <minTTC time="444.40" position="-2.19,-0.81" type="11" value="2.20" speed="3.77"/>
        <maxDRAC time="428.40" position="-4.85,-0.73" type="10" value="1.64" speed="8.30"/>
        <PET time="446.29" position="-2.19,-0.81" type="17" value="0.19" speed="7.36"/>
    </conflict>
    <conflict begin="431.00" end="457.80" ego="sumo303" foe="av297">
        <minTTC time="444.10" position="0.73,-4.85" type="11" value="5.24" speed="2.79"/>
        <maxDRAC time="431.80" position="0.81,-2.19" type="10" value="0.98" speed="8.08"/>
        <PET time="453.83" position="0.73,-4.85" type="17" value="1.46" speed="6.87"/>
    </conflict>
    <conflict begin="450.60" end="461.70" ego="av312" foe="sumo314">
        <minTTC time="454.80" position="-5.25,6.15" type="11" value="2.38" speed="8.30"/>
        <maxDRAC time="450.60" position="-4.32,5.25" type="10" value="1.10" speed="8.30"/>
        <PET time="457.18" position="-5.25,6.15" type="17" value="0.55" speed="8.30"/>
    </conflict>
    <conflict begin="450.60" end="464.30" ego="sumo306" foe="av312">
        <minTTC time="454.30" position="-4.28,0.45" type="11" value="3.93" speed="4.04"/>
        <maxDRAC time="454.30" position="-4.28,0.45" type="11" value="0.11" speed="4.04"/>
        <PET time="459.66" position="-4.28,0.45" type="17" value="1.20" speed="7.07"/>
    </conflict>
    <conflict begin="452.60" end="465.90" ego="sumo320" foe="sumo306">
        <minTTC time="454.10" position="-0.25,-3.03" type="10" value="3.07" speed="15.41"/>
        <maxDRAC time="454.20" position="-1.75,1.10" type="11" value="3.26" speed="14.96"/>
        <PET time="461.95" position="-1.75,1.10" type="17" value="2.03" speed="5.39"/>
    </conflict>
    <conflict begin="450.60" end="465.90" ego="av312" foe="sumo306">
        <minTTC time="454.30" position="-4.28,0.45" type="10" value="3.93" speed="8.30"/>
        <maxDRAC time="454.30" position="-4.28,0.45" type="10" value="0.11" speed="8.30"/>
        <PET time="459.66" position="-4.28,0.45" type="17" value="1.20" speed="8.30"/>
    </conflict>
    <conflict begin="450.60" end="464.30" ego="sumo314" foe="av312">
        <minTTC time="454.80" position="-5.25,6.15" type="10" value="2.38" speed="5.72"/>
        <maxDRAC time="450.60" position="-4.32,5.25" type="11" value="1.10" speed="6.77"/>
        <PET time="457.18" position="-5.25,6.15" type="17" value="0.55" speed="11.94"/>
    </conflict>
    <conflict begin="452.40" end="466.10" ego="sumo314" foe="sumo320">
        <minTTC time="454.10" position="-1.75,6.15" type="10" value="2.00" speed="4.24"/>
        <maxDRAC time="454.20" position="-1.75,6.15" type="10" value="3.50" speed="4.44"/>
        <PET time="460.81" position="-1.75,6.15" type="17" value="4.58" speed="13.12"/>
    </conflict>
    <conflict begin="453.80" end="468.10" ego="sumo320" foe="av316">
        <minTTC time="458.90" position="-1.75,-4.32" type="11" value="17.37" speed="0.84"/>
        <maxDRAC time="454.20" position="-1.75,-4.33" type="11" value="2.60" speed="14.96"/>
        <PET time="463.33" position="-1.75,-4.32" type="17" value="1.21" speed="7.15"/>
    </conflict>
    <conflict begin="453.80" end="468.10" ego="av316" foe="sumo320">
        <minTTC time="458.90" position="-1.75,-4.32" type="10" value="17.37" speed="7.67"/>
        <maxDRAC time="454.20" position="-1.75,-4.33" type="10" value="2.60" speed="8.30"/>
        <PET time="463.33" position="-1.75,-4.32" type="17" value="1.21" speed="8.30"/>
    </conflict>
    <conflict begin="452.60" end="469.50" ego="sumo306" foe="sumo320">
        <minTTC time="454.10" position="-0.25,-3.03" type="11" value="3.07" speed="3.66"/>
        <maxDRAC time="454.20" position="-1.75,1.10" type="10" value="3.26" speed="3.85"/>
        <PET time="461.95" position="-1.75,1.10" type="17" value="2.03" speed="12.51"/>
    </conflict>
    <conflict begin="460.80" end="469.50" ego="sumo326" foe="sumo320">
        <minTTC time="462.30" position="-3.65,-0.10" type="13" value="2.26" speed="15.15"/>
        <maxDRAC time="462.30" position="-3.65,-0.10" type="13" value="3.35" speed="15.15"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="460.80" end="472.50" ego="sumo326" foe="av317">
        <minTTC time="461.70" position="-4.85,-0.73" type="11" value="2.79" speed="15.05"/>
        <maxDRAC time="464.10" position="-4.85,-0.73" type="11" value="1.90" speed="7.58"/>
        <PET time="468.45" position="-4.85,-0.73" type="17" value="1.42" speed="7.09"/>
    </conflict>
    <conflict begin="463.10" end="472.50" ego="sumo327" foe="av317">
        <minTTC time="464.40" position="-1.75,1.12" type="11" value="2.37" speed="16.08"/>
        <maxDRAC time="464.50" position="-1.75,1.12" type="11" value="3.32" speed="15.63"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="463.10" end="473.20" ego="sumo327" foe="sumo323">
        <minTTC time="464.60" position="-0.85,5.25" type="10" value="4.53" speed="15.25"/>
        <maxDRAC time="465.40" position="-1.75,6.15" type="11" value="3.42" speed="11.65"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="460.50" end="474.20" ego="sumo320" foe="sumo326">
        <minTTC time="462.30" position="-3.65,-0.10" type="12" value="2.26" speed="3.07"/>
        <maxDRAC time="462.30" position="-3.65,-0.10" type="12" value="3.35" speed="3.07"/>
        <PET time="468.70" position="-3.65,-0.10" type="17" value="5.61" speed="15.61"/>
    </conflict>
    <conflict begin="463.10" end="475.60" ego="sumo327" foe="sumo326">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="463.10" position="-3.65,-0.10" type="10" value="3.12" speed="16.32"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="463.10" end="476.90" ego="sumo323" foe="sumo327">
        <minTTC time="464.60" position="-0.85,5.25" type="11" value="4.53" speed="2.34"/>
        <maxDRAC time="465.40" position="-1.75,6.15" type="10" value="3.42" speed="3.85"/>
        <PET time="474.67" position="-1.75,6.15" type="17" value="6.88" speed="13.85"/>
    </conflict>
    <conflict begin="460.80" end="475.60" ego="av317" foe="sumo326">
        <minTTC time="461.70" position="-4.85,-0.73" type="10" value="2.79" speed="5.00"/>
        <maxDRAC time="464.10" position="-4.85,-0.73" type="10" value="1.90" speed="2.86"/>
        <PET time="468.45" position="-4.85,-0.73" type="17" value="1.42" speed="8.30"/>
    </conflict>
    <conflict begin="463.10" end="479.00" ego="av317" foe="sumo327">
        <minTTC time="464.40" position="-1.75,1.12" type="10" value="2.37" speed="3.11"/>
        <maxDRAC time="464.50" position="-1.75,1.12" type="10" value="3.32" speed="3.07"/>
        <PET time="475.61" position="-1.75,1.12" type="17" value="8.94" speed="8.30"/>
    </conflict>
    <conflict begin="466.10" end="479.10" ego="sumo329" foe="av325">
        <minTTC time="469.00" position="-5.25,0.18" type="10" value="3.70" speed="10.23"/>
        <maxDRAC time="469.60" position="-6.27,-1.12" type="11" value="3.02" speed="9.67"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="463.10" end="479.80" ego="sumo326" foe="sumo327">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="463.10" position="-3.65,-0.10" type="11" value="3.12" speed="12.08"/>
        <PET time="475.19" position="-1.75,3.60" type="17" value="5.43" speed="15.07"/>
    </conflict>
    <conflict begin="469.80" end="483.70" ego="av331" foe="sumo328">
        <minTTC time="475.80" position="5.25,4.35" type="11" value="1.89" speed="8.10"/>
        <maxDRAC time="475.70" position="5.25,4.35" type="11" value="1.74" speed="8.28"/>
        <PET time="478.86" position="5.25,4.35" type="17" value="1.42" speed="8.30"/>
    </conflict>
    <conflict begin="466.10" end="485.60" ego="sumo324" foe="sumo329">
        <minTTC time="467.40" position="0.46,4.31" type="10" value="4.03" speed="7.79"/>
        <maxDRAC time="467.60" position="1.87,5.25" type="11" value="0.73" speed="7.22"/>
        <PET time="481.94" position="1.87,5.25" type="17" value="1.42" speed="7.87"/>
    </conflict>
    <conflict begin="469.80" end="484.70" ego="sumo324" foe="av331">
        <minTTC time="477.00" position="5.25,4.35" type="10" value="2.56" speed="4.40"/>
        <maxDRAC time="475.90" position="5.25,4.35" type="10" value="1.51" speed="2.28"/>
        <PET time="481.09" position="6.17,5.25" type="17" value="1.43" speed="6.63"/>
    </conflict>
    <conflict begin="464.00" end="482.50" ego="sumo328" foe="sumo327">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="464.80" position="-1.75,6.15" type="10" value="3.80" speed="13.65"/>
        <PET time="477.47" position="-0.85,5.25" type="17" value="1.56" speed="8.80"/>
    </conflict>
    <conflict begin="469.80" end="483.70" ego="sumo328" foe="av331">
        <minTTC time="475.80" position="5.25,4.35" type="10" value="1.89" speed="3.35"/>
        <maxDRAC time="475.70" position="5.25,4.35" type="10" value="1.74" speed="3.17"/>
        <PET time="478.86" position="5.25,4.35" type="17" value="1.42" speed="11.45"/>
    </conflict>
    <conflict begin="466.10" end="488.70" ego="sumo329" foe="sumo324">
        <minTTC time="467.40" position="0.46,4.31" type="11" value="4.03" speed="11.80"/>
        <maxDRAC time="467.60" position="1.87,5.25" type="10" value="0.73" speed="11.75"/>
        <PET time="481.94" position="1.87,5.25" type="17" value="1.42" speed="11.72"/>
    </conflict>
    <conflict begin="469.80" end="488.70" ego="av331" foe="sumo324">
        <minTTC time="477.00" position="5.25,4.35" type="11" value="2.56" speed="3.73"/>
        <maxDRAC time="475.90" position="5.25,4.35" type="11" value="1.51" speed="7.68"/>
        <PET time="481.09" position="6.17,5.25" type="17" value="1.43" speed="8.30"/>
    </conflict>
    <conflict begin="466.10" end="485.60" ego="av325" foe="sumo329">
        <minTTC time="469.00" position="-5.25,0.18" type="11" value="3.70" speed="8.30"/>
        <maxDRAC time="469.60" position="-6.27,-1.12" type="10" value="3.02" speed="8.30"/>
        <PET time="478.08" position="-6.27,-1.12" type="17" value="4.63" speed="8.30"/>
    </conflict>
    <conflict begin="475.30" end="488.60" ego="sumo334" foe="sumo322">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="477.50" position="-1.87,-5.25" type="11" value="0.46" speed="13.00"/>
        <PET time="484.85" position="-1.87,-5.25" type="17" value="1.29" speed="7.70"/>
    </conflict>
    <conflict begin="481.20" end="491.60" ego="sumo336" foe="sumo334">
        <minTTC time="484.10" position="1.75,-6.15" type="11" value="1.67" speed="11.64"/>
        <maxDRAC time="484.20" position="1.75,-6.15" type="11" value="3.33" speed="11.19"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="477.40" end="493.30" ego="sumo330" foe="av332">
        <minTTC time="485.80" position="-0.10,3.65" type="10" value="1.69" speed="4.28"/>
        <maxDRAC time="481.90" position="-0.10,3.65" type="10" value="0.73" speed="3.77"/>
        <PET time="487.66" position="-0.10,3.65" type="17" value="0.34" speed="10.31"/>
    </conflict>
    <conflict begin="477.40" end="493.30" ego="av332" foe="sumo330">
        <minTTC time="485.80" position="-0.10,3.65" type="11" value="1.69" speed="2.62"/>
        <maxDRAC time="481.90" position="-0.10,3.65" type="11" value="0.73" speed="8.17"/>
        <PET time="487.66" position="-0.10,3.65" type="17" value="0.34" speed="6.11"/>
    </conflict>
    <conflict begin="464.00" end="483.70" ego="sumo327" foe="sumo328">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="464.80" position="-1.75,6.15" type="11" value="3.80" speed="14.35"/>
        <PET time="477.47" position="-0.85,5.25" type="17" value="1.56" speed="7.58"/>
    </conflict>
    <conflict begin="475.30" end="491.60" ego="sumo322" foe="sumo334">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="477.50" position="-1.87,-5.25" type="10" value="0.46" speed="0.50"/>
        <PET time="484.85" position="-1.87,-5.25" type="17" value="1.29" speed="12.77"/>
    </conflict>
    <conflict begin="481.20" end="495.90" ego="sumo334" foe="sumo336">
        <minTTC time="484.10" position="1.75,-6.15" type="10" value="1.67" speed="4.33"/>
        <maxDRAC time="484.20" position="1.75,-6.15" type="10" value="3.33" speed="4.55"/>
        <PET time="491.82" position="1.75,-6.15" type="17" value="5.62" speed="14.45"/>
    </conflict>
    <conflict begin="483.00" end="495.90" ego="sumo334" foe="sumo338">
        <minTTC time="485.40" position="11.00,-5.25" type="6" value="2.14" speed="6.64"/>
        <maxDRAC time="485.10" position="11.00,-5.25" type="6" value="3.28" speed="6.03"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="483.30" end="495.90" ego="sumo338" foe="sumo334">
        <minTTC time="485.40" position="11.00,-5.25" type="7" value="2.14" speed="13.20"/>
        <maxDRAC time="485.10" position="11.00,-5.25" type="7" value="3.28" speed="14.55"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="481.20" end="496.80" ego="sumo336" foe="sumo335">
        <minTTC time="483.90" position="0.85,-1.75" type="10" value="2.67" speed="12.00"/>
        <maxDRAC time="481.20" position="0.85,-1.75" type="10" value="0.43" speed="12.06"/>
        <PET time="492.57" position="1.75,-2.65" type="17" value="1.25" speed="7.55"/>
    </conflict>
    <conflict begin="481.20" end="499.50" ego="sumo335" foe="sumo336">
        <minTTC time="483.90" position="0.85,-1.75" type="11" value="2.67" speed="6.11"/>
        <maxDRAC time="481.20" position="0.85,-1.75" type="11" value="0.43" speed="6.88"/>
        <PET time="492.57" position="1.75,-2.65" type="17" value="1.25" speed="7.84"/>
    </conflict>
    <conflict begin="491.40" end="506.70" ego="sumo339" foe="av340">
        <minTTC time="498.40" position="2.65,5.25" type="12" value="0.66" speed="7.94"/>
        <maxDRAC time="496.90" position="2.65,5.25" type="10" value="1.50" speed="5.05"/>
        <PET time="499.08" position="2.65,5.25" type="17" value="0.07" speed="8.72"/>
    </conflict>
    <conflict begin="499.40" end="512.50" ego="av345" foe="sumo347">
        <minTTC time="505.50" position="-0.46,-4.31" type="11" value="1.58" speed="8.24"/>
        <maxDRAC time="500.00" position="-1.90,-5.25" type="10" value="2.43" speed="8.30"/>
        <PET time="507.08" position="-0.46,-4.31" type="17" value="0.30" speed="8.11"/>
    </conflict>
    <conflict begin="491.40" end="506.70" ego="sumo344" foe="av340">
        <minTTC time="492.60" position="6.15,5.25" type="10" value="5.38" speed="11.34"/>
        <maxDRAC time="494.60" position="5.25,4.32" type="11" value="1.49" speed="8.44"/>
        <PET time="500.92" position="5.25,4.32" type="17" value="1.34" speed="7.31"/>
    </conflict>
    <conflict begin="499.40" end="513.00" ego="sumo347" foe="av345">
        <minTTC time="505.50" position="-0.46,-4.31" type="10" value="1.58" speed="5.39"/>
        <maxDRAC time="500.00" position="-1.90,-5.25" type="11" value="2.43" speed="13.04"/>
        <PET time="507.08" position="-0.46,-4.31" type="17" value="0.30" speed="10.25"/>
    </conflict>
    <conflict begin="500.60" end="513.00" ego="av346" foe="av345">
        <minTTC time="506.60" position="2.17,0.83" type="13" value="1.35" speed="8.29"/>
        <maxDRAC time="506.60" position="2.17,0.83" type="13" value="3.06" speed="8.29"/>
        <PET time="508.16" position="2.17,0.83" type="17" value="1.21" speed="6.49"/>
    </conflict>
    <conflict begin="491.40" end="504.00" ego="av340" foe="sumo339">
        <minTTC time="498.40" position="2.65,5.25" type="13" value="0.66" speed="8.29"/>
        <maxDRAC time="496.90" position="2.65,5.25" type="11" value="1.50" speed="7.86"/>
        <PET time="499.08" position="2.65,5.25" type="17" value="0.07" speed="4.37"/>
    </conflict>
    <conflict begin="491.40" end="506.70" ego="av340" foe="sumo344">
        <minTTC time="492.60" position="6.15,5.25" type="11" value="5.38" speed="8.30"/>
        <maxDRAC time="494.60" position="5.25,4.32" type="10" value="1.49" speed="5.36"/>
        <PET time="500.92" position="5.25,4.32" type="17" value="1.34" speed="8.03"/>
    </conflict>
    <conflict begin="500.60" end="516.00" ego="av346" foe="av342">
        <minTTC time="507.40" position="0.21,5.25" type="12" value="1.29" speed="7.31"/>
        <maxDRAC time="507.40" position="0.21,5.25" type="12" value="3.08" speed="7.31"/>
        <PET time="509.46" position="0.21,5.25" type="17" value="1.33" speed="8.14"/>
    </conflict>
    <conflict begin="500.20" end="516.10" ego="av345" foe="sumo348">
        <minTTC time="506.90" position="0.73,-4.85" type="12" value="5.49" speed="7.30"/>
        <maxDRAC time="502.00" position="0.73,-4.85" type="10" value="3.30" speed="8.30"/>
        <PET time="508.96" position="0.73,-4.85" type="17" value="1.42" speed="8.30"/>
    </conflict>
    <conflict begin="500.60" end="513.00" ego="av345" foe="av346">
        <minTTC time="506.60" position="2.17,0.83" type="12" value="1.35" speed="7.29"/>
        <maxDRAC time="506.60" position="2.17,0.83" type="12" value="3.06" speed="7.29"/>
        <PET time="508.16" position="2.17,0.83" type="17" value="1.21" speed="8.30"/>
    </conflict>
    <conflict begin="500.20" end="513.00" ego="sumo348" foe="av345">
        <minTTC time="506.90" position="0.73,-4.85" type="13" value="5.49" speed="1.02"/>
        <maxDRAC time="502.00" position="0.73,-4.85" type="11" value="3.30" speed="14.30"/>
        <PET time="508.96" position="0.73,-4.85" type="17" value="1.42" speed="7.16"/>
    </conflict>
    <conflict begin="500.60" end="514.60" ego="av342" foe="av346">
        <minTTC time="507.40" position="0.21,5.25" type="13" value="1.29" speed="7.91"/>
        <maxDRAC time="507.40" position="0.21,5.25" type="13" value="3.08" speed="7.91"/>
        <PET time="509.46" position="0.21,5.25" type="17" value="1.33" speed="7.86"/>
    </conflict>
    <conflict begin="509.40" end="522.90" ego="av352" foe="av351">
        <minTTC time="516.20" position="5.25,-0.21" type="12" value="0.77" speed="7.53"/>
        <maxDRAC time="516.20" position="5.25,-0.21" type="12" value="4.18" speed="7.53"/>
        <PET time="517.14" position="5.25,-0.21" type="17" value="0.39" speed="8.30"/>
    </conflict>
    <conflict begin="509.40" end="522.90" ego="av351" foe="av352">
        <minTTC time="516.20" position="5.25,-0.21" type="13" value="0.77" speed="6.44"/>
        <maxDRAC time="516.20" position="5.25,-0.21" type="13" value="4.18" speed="6.44"/>
        <PET time="517.14" position="5.25,-0.21" type="17" value="0.39" speed="6.67"/>
    </conflict>
    <conflict begin="518.20" end="533.50" ego="sumo355" foe="av357">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="523.00" position="5.25,-2.65" type="10" value="1.45" speed="2.57"/>
        <PET time="526.67" position="5.25,-2.65" type="17" value="0.38" speed="11.48"/>
    </conflict>
    <conflict begin="519.30" end="534.10" ego="av358" foe="sumo359">
        <minTTC time="526.50" position="-0.25,-3.03" type="11" value="2.20" speed="3.49"/>
        <maxDRAC time="521.80" position="-1.75,1.12" type="10" value="2.87" speed="8.30"/>
        <PET time="528.86" position="-0.25,-3.03" type="17" value="0.42" speed="7.56"/>
    </conflict>
    <conflict begin="519.30" end="535.80" ego="sumo359" foe="av358">
        <minTTC time="526.50" position="-0.25,-3.03" type="10" value="2.20" speed="4.32"/>
        <maxDRAC time="521.80" position="-1.75,1.12" type="11" value="2.87" speed="12.54"/>
        <PET time="528.86" position="-0.25,-3.03" type="17" value="0.42" speed="11.15"/>
    </conflict>
    <conflict begin="528.20" end="539.40" ego="sumo364" foe="av360">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="531.50" position="6.18,5.25" type="11" value="3.21" speed="10.12"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="518.20" end="531.30" ego="av357" foe="sumo355">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="523.00" position="5.25,-2.65" type="11" value="1.45" speed="7.98"/>
        <PET time="526.67" position="5.25,-2.65" type="17" value="0.38" speed="8.28"/>
    </conflict>
    <conflict begin="528.20" end="545.10" ego="sumo364" foe="sumo363">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="528.60" position="1.75,4.35" type="10" value="2.12" speed="13.85"/>
        <PET time="541.30" position="2.65,5.25" type="17" value="1.23" speed="7.54"/>
    </conflict>
    <conflict begin="524.90" end="543.10" ego="av360" foe="sumo362">
        <minTTC time="531.90" position="6.17,1.75" type="12" value="6.35" speed="2.61"/>
        <maxDRAC time="526.90" position="6.18,1.75" type="10" value="3.58" speed="8.30"/>
        <PET time="535.36" position="6.17,1.75" type="17" value="1.99" speed="8.26"/>
    </conflict>
    <conflict begin="528.20" end="546.20" ego="av360" foe="sumo364">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="531.50" position="6.18,5.25" type="10" value="3.21" speed="5.91"/>
        <PET time="540.56" position="6.17,5.25" type="17" value="6.28" speed="8.30"/>
    </conflict>
    <conflict begin="534.30" end="547.90" ego="sumo370" foe="sumo365">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="536.30" position="-5.25,2.65" type="11" value="3.18" speed="13.10"/>
        <PET time="545.63" position="-1.75,2.65" type="17" value="3.19" speed="7.13"/>
    </conflict>
    <conflict begin="528.20" end="548.20" ego="sumo363" foe="sumo364">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="528.60" position="1.75,4.35" type="11" value="2.12" speed="11.55"/>
        <PET time="541.30" position="2.65,5.25" type="17" value="1.23" speed="13.84"/>
    </conflict>
    <conflict begin="528.40" end="547.90" ego="sumo363" foe="sumo365">
        <minTTC time="528.60" position="2.65,1.75" type="10" value="3.66" speed="11.55"/>
        <maxDRAC time="528.70" position="1.75,0.85" type="11" value="2.47" speed="11.20"/>
        <PET time="540.98" position="2.65,1.75" type="17" value="1.30" speed="13.33"/>
    </conflict>
    <conflict begin="533.80" end="547.90" ego="sumo364" foe="av366">
        <minTTC time="540.50" position="5.25,4.35" type="10" value="1.79" speed="3.94"/>
        <maxDRAC time="539.20" position="5.25,4.35" type="10" value="1.17" speed="1.36"/>
        <PET time="542.07" position="5.25,4.35" type="17" value="0.21" speed="8.50"/>
    </conflict>
    <conflict begin="524.90" end="539.40" ego="sumo362" foe="av360">
        <minTTC time="531.90" position="6.17,1.75" type="13" value="6.35" speed="0.64"/>
        <maxDRAC time="526.90" position="6.18,1.75" type="11" value="3.58" speed="13.88"/>
        <PET time="535.36" position="6.17,1.75" type="17" value="1.99" speed="6.48"/>
    </conflict>
    <conflict begin="528.40" end="545.10" ego="sumo365" foe="sumo363">
        <minTTC time="528.60" position="2.65,1.75" type="11" value="3.66" speed="15.00"/>
        <maxDRAC time="528.70" position="1.75,0.85" type="10" value="2.47" speed="14.91"/>
        <PET time="540.98" position="2.65,1.75" type="17" value="1.30" speed="7.64"/>
    </conflict>
    <conflict begin="533.80" end="542.50" ego="sumo365" foe="av366">
        <minTTC time="540.30" position="5.25,0.85" type="12" value="1.55" speed="4.29"/>
        <maxDRAC time="539.50" position="5.25,0.85" type="10" value="1.22" speed="2.65"/>
        <PET time="541.64" position="5.25,0.85" type="17" value="0.13" speed="8.40"/>
    </conflict>
    <conflict begin="534.60" end="549.90" ego="av367" foe="sumo368">
        <minTTC time="537.50" position="0.85,-5.25" type="11" value="4.52" speed="8.30"/>
        <maxDRAC time="538.60" position="1.75,-6.18" type="10" value="1.97" speed="8.30"/>
        <PET time="544.83" position="0.85,-5.25" type="17" value="1.24" speed="7.48"/>
    </conflict>
    <conflict begin="534.60" end="551.40" ego="sumo370" foe="av367">
        <minTTC time="543.30" position="-1.75,-4.32" type="11" value="6.43" speed="2.12"/>
        <maxDRAC time="535.90" position="-5.25,-4.33" type="11" value="2.77" speed="14.90"/>
        <PET time="546.79" position="-1.75,-4.32" type="17" value="1.46" speed="8.84"/>
    </conflict>
    <conflict begin="534.60" end="551.40" ego="av367" foe="sumo370">
        <minTTC time="543.30" position="-1.75,-4.32" type="10" value="6.43" speed="1.16"/>
        <maxDRAC time="535.90" position="-5.25,-4.33" type="10" value="2.77" speed="8.30"/>
        <PET time="546.79" position="-1.75,-4.32" type="17" value="1.46" speed="8.23"/>
    </conflict>
    <conflict begin="534.30" end="552.10" ego="sumo365" foe="sumo370">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="536.30" position="-5.25,2.65" type="10" value="3.18" speed="4.02"/>
        <PET time="545.63" position="-1.75,2.65" type="17" value="3.19" speed="15.00"/>
    </conflict>
    <conflict begin="536.60" end="552.70" ego="sumo374" foe="sumo370">
        <minTTC time="541.70" position="-1.75,2.65" type="10" value="25.87" speed="6.18"/>
        <maxDRAC time="536.70" position="-1.75,6.15" type="10" value="3.12" speed="14.28"/>
        <PET time="548.79" position="-0.85,1.75" type="17" value="2.02" speed="7.39"/>
    </conflict>
    <conflict begin="534.60" end="549.90" ego="sumo368" foe="av367">
        <minTTC time="537.50" position="0.85,-5.25" type="10" value="4.52" speed="6.10"/>
        <maxDRAC time="538.60" position="1.75,-6.18" type="11" value="1.97" speed="6.27"/>
        <PET time="544.83" position="0.85,-5.25" type="17" value="1.24" speed="11.17"/>
    </conflict>
    <conflict begin="533.80" end="548.20" ego="av366" foe="sumo364">
        <minTTC time="540.50" position="5.25,4.35" type="11" value="1.79" speed="6.91"/>
        <maxDRAC time="539.20" position="5.25,4.35" type="11" value="1.17" speed="7.20"/>
        <PET time="542.07" position="5.25,4.35" type="17" value="0.21" speed="8.27"/>
    </conflict>
    <conflict begin="533.80" end="542.50" ego="av366" foe="sumo365">
        <minTTC time="540.30" position="5.25,0.85" type="13" value="1.55" speed="6.57"/>
        <maxDRAC time="539.50" position="5.25,0.85" type="11" value="1.22" speed="6.39"/>
        <PET time="541.64" position="5.25,0.85" type="17" value="0.13" speed="8.27"/>
    </conflict>
    <conflict begin="536.60" end="555.30" ego="sumo370" foe="sumo374">
        <minTTC time="541.70" position="-1.75,2.65" type="11" value="25.87" speed="0.32"/>
        <maxDRAC time="536.70" position="-1.75,6.15" type="11" value="3.12" speed="11.30"/>
        <PET time="548.79" position="-0.85,1.75" type="17" value="2.02" speed="12.91"/>
    </conflict>
    <conflict begin="544.40" end="558.00" ego="sumo381" foe="sumo378">
        <minTTC time="545.60" position="0.18,5.25" type="11" value="3.23" speed="13.63"/>
        <maxDRAC time="545.70" position="-1.11,6.24" type="10" value="3.50" speed="13.62"/>
        <PET time="554.47" position="0.18,5.25" type="17" value="2.64" speed="6.25"/>
    </conflict>
    <conflict begin="543.60" end="556.20" ego="sumo380" foe="av371">
        <minTTC time="548.60" position="6.18,1.75" type="11" value="1.47" speed="5.83"/>
        <maxDRAC time="544.20" position="6.17,1.75" type="11" value="2.01" speed="13.79"/>
        <PET time="553.67" position="6.17,1.75" type="17" value="3.01" speed="5.42"/>
    </conflict>
    <conflict begin="539.40" end="555.30" ego="sumo374" foe="av371">
        <minTTC time="546.00" position="5.25,0.85" type="10" value="2.91" speed="2.02"/>
        <maxDRAC time="541.80" position="6.18,1.75" type="11" value="1.48" speed="5.73"/>
        <PET time="549.66" position="5.25,0.85" type="17" value="0.91" speed="9.04"/>
    </conflict>
    <conflict begin="539.80" end="554.20" ego="sumo374" foe="av369">
        <minTTC time="546.50" position="-4.32,1.75" type="11" value="4.19" speed="2.97"/>
        <maxDRAC time="541.80" position="-4.32,1.75" type="11" value="0.85" speed="5.73"/>
        <PET time="549.37" position="-4.32,1.75" type="17" value="1.19" speed="8.18"/>
    </conflict>
    <conflict begin="542.80" end="560.80" ego="sumo372" foe="av375">
        <minTTC time="550.70" position="-5.25,1.87" type="10" value="2.39" speed="5.40"/>
        <maxDRAC time="549.40" position="-5.25,1.87" type="10" value="0.94" speed="2.62"/>
        <PET time="552.75" position="-5.25,1.87" type="17" value="0.19" speed="13.29"/>
    </conflict>
    <conflict begin="539.80" end="555.30" ego="av369" foe="sumo374">
        <minTTC time="546.50" position="-4.32,1.75" type="10" value="4.19" speed="6.44"/>
        <maxDRAC time="541.80" position="-4.32,1.75" type="10" value="0.85" speed="8.30"/>
        <PET time="549.37" position="-4.32,1.75" type="17" value="1.19" speed="8.30"/>
    </conflict>
    <conflict begin="543.60" end="562.10" ego="sumo380" foe="av373">
        <minTTC time="553.10" position="5.25,0.85" type="10" value="2.20" speed="2.56"/>
        <maxDRAC time="543.80" position="6.17,1.75" type="11" value="2.18" speed="15.11"/>
        <PET time="556.68" position="5.25,0.85" type="17" value="1.13" speed="9.99"/>
    </conflict>
    <conflict begin="544.40" end="561.50" ego="sumo378" foe="sumo381">
        <minTTC time="545.60" position="0.18,5.25" type="10" value="3.23" speed="12.49"/>
        <maxDRAC time="545.70" position="-1.11,6.24" type="11" value="3.50" speed="12.04"/>
        <PET time="554.47" position="0.18,5.25" type="17" value="2.64" speed="14.43"/>
    </conflict>
    <conflict begin="539.40" end="555.30" ego="av371" foe="sumo374">
        <minTTC time="546.00" position="5.25,0.85" type="11" value="2.91" speed="5.26"/>
        <maxDRAC time="541.80" position="6.18,1.75" type="10" value="1.48" speed="8.30"/>
        <PET time="549.66" position="5.25,0.85" type="17" value="0.91" speed="7.48"/>
    </conflict>
    <conflict begin="543.60" end="562.10" ego="av371" foe="sumo380">
        <minTTC time="548.60" position="6.18,1.75" type="10" value="1.47" speed="6.39"/>
        <maxDRAC time="544.20" position="6.17,1.75" type="10" value="2.01" speed="3.64"/>
        <PET time="553.67" position="6.17,1.75" type="17" value="3.01" speed="8.30"/>
    </conflict>
    <conflict begin="543.60" end="562.10" ego="av373" foe="sumo380">
        <minTTC time="553.10" position="5.25,0.85" type="11" value="2.20" speed="2.59"/>
        <maxDRAC time="543.80" position="6.17,1.75" type="10" value="2.18" speed="8.26"/>
        <PET time="556.68" position="5.25,0.85" type="17" value="1.13" speed="6.86"/>
    </conflict>
    <conflict begin="546.20" end="564.10" ego="sumo380" foe="av376">
        <minTTC time="554.50" position="-5.25,2.65" type="10" value="2.64" speed="3.27"/>
        <maxDRAC time="546.20" position="-4.33,1.75" type="11" value="0.89" speed="7.94"/>
        <PET time="557.25" position="-5.25,2.65" type="17" value="0.16" speed="10.59"/>
    </conflict>
    <conflict begin="546.20" end="564.10" ego="sumo381" foe="av376">
        <minTTC time="554.70" position="-5.25,6.15" type="10" value="1.63" speed="3.95"/>
        <maxDRAC time="546.70" position="-4.33,5.25" type="11" value="2.37" speed="13.03"/>
        <PET time="556.59" position="-5.25,6.15" type="17" value="0.10" speed="10.04"/>
    </conflict>
    <conflict begin="542.80" end="557.60" ego="av375" foe="sumo372">
        <minTTC time="550.70" position="-5.25,1.87" type="11" value="2.39" speed="2.55"/>
        <maxDRAC time="549.40" position="-5.25,1.87" type="11" value="0.94" speed="4.70"/>
        <PET time="552.75" position="-5.25,1.87" type="17" value="0.19" speed="5.72"/>
    </conflict>
    <conflict begin="546.20" end="562.10" ego="av376" foe="sumo380">
        <minTTC time="554.50" position="-5.25,2.65" type="11" value="2.64" speed="3.69"/>
        <maxDRAC time="546.20" position="-4.33,1.75" type="10" value="0.89" speed="8.30"/>
        <PET time="557.25" position="-5.25,2.65" type="17" value="0.16" speed="8.12"/>
    </conflict>
    <conflict begin="546.20" end="561.50" ego="av376" foe="sumo381">
        <minTTC time="554.70" position="-5.25,6.15" type="11" value="1.63" speed="3.40"/>
        <maxDRAC time="546.70" position="-4.33,5.25" type="10" value="2.37" speed="8.30"/>
        <PET time="556.59" position="-5.25,6.15" type="17" value="0.10" speed="7.20"/>
    </conflict>
    <conflict begin="560.60" end="571.40" ego="av387" foe="sumo384">
        <minTTC time="563.80" position="0.73,-4.82" type="11" value="3.55" speed="8.30"/>
        <maxDRAC time="563.50" position="0.73,-4.82" type="11" value="0.59" speed="8.30"/>
        <PET time="567.36" position="0.73,-4.82" type="17" value="1.26" speed="8.30"/>
    </conflict>
    <conflict begin="560.60" end="574.10" ego="sumo384" foe="av387">
        <minTTC time="563.80" position="0.73,-4.82" type="10" value="3.55" speed="3.90"/>
        <maxDRAC time="563.50" position="0.73,-4.82" type="10" value="0.59" speed="3.23"/>
        <PET time="567.36" position="0.73,-4.82" type="17" value="1.26" speed="12.21"/>
    </conflict>
    <conflict begin="562.20" end="575.40" ego="av390" foe="sumo388">
        <minTTC time="568.20" position="5.25,-1.87" type="11" value="3.26" speed="4.04"/>
        <maxDRAC time="567.00" position="5.25,-1.87" type="11" value="1.28" speed="7.98"/>
        <PET time="570.53" position="5.25,-1.87" type="17" value="0.16" speed="7.88"/>
    </conflict>
    <conflict begin="562.20" end="577.20" ego="sumo388" foe="av390">
        <minTTC time="568.20" position="5.25,-1.87" type="10" value="3.26" speed="4.51"/>
        <maxDRAC time="567.00" position="5.25,-1.87" type="10" value="1.28" speed="2.02"/>
        <PET time="570.53" position="5.25,-1.87" type="17" value="0.16" speed="10.62"/>
    </conflict>
    <conflict begin="564.20" end="579.40" ego="sumo394" foe="av391">
        <minTTC time="566.10" position="0.85,-5.25" type="10" value="5.52" speed="8.65"/>
        <maxDRAC time="567.90" position="1.75,-6.18" type="11" value="2.70" speed="9.11"/>
        <PET time="575.31" position="1.75,-6.18" type="17" value="1.47" speed="6.50"/>
    </conflict>
    <conflict begin="564.20" end="583.00" ego="av391" foe="sumo394">
        <minTTC time="566.10" position="0.85,-5.25" type="11" value="5.52" speed="8.30"/>
        <maxDRAC time="567.90" position="1.75,-6.18" type="10" value="2.70" speed="8.30"/>
        <PET time="575.31" position="1.75,-6.18" type="17" value="1.47" speed="8.30"/>
    </conflict>
    <conflict begin="575.30" end="585.70" ego="sumo409" foe="sumo397">
        <minTTC time="577.40" position="3.60,1.75" type="11" value="2.04" speed="13.95"/>
        <maxDRAC time="577.50" position="3.60,1.75" type="11" value="3.32" speed="13.50"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="571.90" end="588.10" ego="sumo399" foe="sumo404">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="574.30" position="0.85,-1.75" type="10" value="2.70" speed="4.44"/>
        <PET time="583.88" position="1.75,-2.65" type="17" value="1.22" speed="7.75"/>
    </conflict>
    <conflict begin="571.40" end="585.10" ego="av395" foe="av398">
        <minTTC time="572.10" position="4.33,-5.25" type="10" value="7.14" speed="5.90"/>
        <maxDRAC time="572.20" position="5.25,-6.18" type="11" value="0.69" speed="5.74"/>
        <PET time="581.44" position="5.25,-6.17" type="17" value="1.39" speed="5.72"/>
    </conflict>
    <conflict begin="571.90" end="588.10" ego="av395" foe="sumo404">
        <minTTC time="579.80" position="4.32,-1.75" type="10" value="4.49" speed="5.04"/>
        <maxDRAC time="579.90" position="5.25,-2.65" type="11" value="1.22" speed="4.65"/>
        <PET time="583.14" position="5.25,-2.65" type="17" value="0.09" speed="7.03"/>
    </conflict>
    <conflict begin="571.90" end="590.30" ego="sumo404" foe="av395">
        <minTTC time="579.80" position="4.32,-1.75" type="11" value="4.49" speed="2.95"/>
        <maxDRAC time="579.90" position="5.25,-2.65" type="10" value="1.22" speed="3.16"/>
        <PET time="583.14" position="5.25,-2.65" type="17" value="0.09" speed="11.68"/>
    </conflict>
    <conflict begin="575.30" end="590.30" ego="sumo409" foe="av395">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="577.50" position="6.18,1.75" type="11" value="2.69" speed="13.50"/>
        <PET time="586.21" position="6.17,1.75" type="17" value="1.46" speed="6.82"/>
    </conflict>
    <conflict begin="571.40" end="590.30" ego="av398" foe="av395">
        <minTTC time="572.10" position="4.33,-5.25" type="11" value="7.14" speed="8.30"/>
        <maxDRAC time="572.20" position="5.25,-6.18" type="10" value="0.69" speed="8.30"/>
        <PET time="581.44" position="5.25,-6.17" type="17" value="1.39" speed="8.30"/>
    </conflict>
    <conflict begin="571.90" end="590.80" ego="sumo404" foe="sumo399">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="574.30" position="0.85,-1.75" type="11" value="2.70" speed="12.42"/>
        <PET time="583.88" position="1.75,-2.65" type="17" value="1.22" speed="13.10"/>
    </conflict>
    <conflict begin="575.30" end="590.10" ego="sumo397" foe="sumo409">
        <minTTC time="577.40" position="3.60,1.75" type="10" value="2.04" speed="2.47"/>
        <maxDRAC time="577.50" position="3.60,1.75" type="10" value="3.32" speed="2.63"/>
        <PET time="586.75" position="3.60,1.75" type="17" value="6.88" speed="13.77"/>
    </conflict>
    <conflict begin="581.60" end="593.30" ego="sumo413" foe="av407">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="584.00" position="-1.75,6.18" type="11" value="3.44" speed="12.37"/>
        <PET time="589.14" position="-1.75,6.17" type="17" value="1.36" speed="7.13"/>
    </conflict>
    <conflict begin="577.40" end="593.30" ego="sumo399" foe="av407">
        <minTTC time="583.10" position="2.65,5.25" type="10" value="4.34" speed="4.01"/>
        <maxDRAC time="581.60" position="2.65,5.25" type="10" value="0.60" speed="1.09"/>
        <PET time="586.28" position="2.65,5.25" type="17" value="0.55" speed="12.72"/>
    </conflict>
    <conflict begin="581.60" end="593.80" ego="sumo413" foe="sumo409">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="585.30" position="-1.75,2.65" type="11" value="1.33" speed="6.56"/>
        <PET time="589.81" position="-1.75,2.65" type="17" value="1.44" speed="8.05"/>
    </conflict>
    <conflict begin="575.30" end="593.80" ego="av395" foe="sumo409">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="577.50" position="6.18,1.75" type="10" value="2.69" speed="3.21"/>
        <PET time="586.21" position="6.17,1.75" type="17" value="1.46" speed="8.30"/>
    </conflict>
    <conflict begin="577.40" end="593.30" ego="av395" foe="av407">
        <minTTC time="583.20" position="6.18,5.25" type="10" value="3.31" speed="3.92"/>
        <maxDRAC time="579.80" position="5.25,4.32" type="11" value="1.01" speed="5.04"/>
        <PET time="585.57" position="6.17,5.25" type="17" value="0.40" speed="8.30"/>
    </conflict>
    <conflict begin="585.00" end="594.80" ego="sumo415" foe="av408">
        <minTTC time="585.70" position="0.85,-5.25" type="10" value="2.53" speed="17.03"/>
        <maxDRAC time="586.20" position="1.75,-6.17" type="11" value="3.92" speed="16.07"/>
        <PET time="591.88" position="1.75,-6.18" type="17" value="2.64" speed="6.87"/>
    </conflict>
    <conflict begin="581.60" end="596.60" ego="sumo409" foe="sumo413">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="585.30" position="-1.75,2.65" type="10" value="1.33" speed="2.37"/>
        <PET time="589.81" position="-1.75,2.65" type="17" value="1.44" speed="12.85"/>
    </conflict>
    <conflict begin="582.20" end="591.20" ego="sumo413" foe="av410">
        <minTTC time="589.20" position="-0.85,5.25" type="12" value="1.42" speed="4.62"/>
        <maxDRAC time="583.80" position="-1.75,6.18" type="11" value="2.92" speed="13.24"/>
        <PET time="590.39" position="-0.85,5.25" type="17" value="0.07" speed="8.87"/>
    </conflict>
    <conflict begin="577.40" end="590.30" ego="av407" foe="av395">
        <minTTC time="583.20" position="6.18,5.25" type="11" value="3.31" speed="3.94"/>
        <maxDRAC time="579.80" position="5.25,4.32" type="10" value="1.01" speed="8.30"/>
        <PET time="585.57" position="6.17,5.25" type="17" value="0.40" speed="6.06"/>
    </conflict>
    <conflict begin="577.40" end="590.80" ego="av407" foe="sumo399">
        <minTTC time="583.10" position="2.65,5.25" type="11" value="4.34" speed="3.91"/>
        <maxDRAC time="581.60" position="2.65,5.25" type="11" value="0.60" speed="7.08"/>
        <PET time="586.28" position="2.65,5.25" type="17" value="0.55" speed="7.21"/>
    </conflict>
    <conflict begin="581.60" end="596.60" ego="av407" foe="sumo413">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="584.00" position="-1.75,6.18" type="10" value="3.44" speed="5.32"/>
        <PET time="589.14" position="-1.75,6.17" type="17" value="1.36" speed="8.29"/>
    </conflict>
    <conflict begin="582.20" end="591.20" ego="av410" foe="sumo413">
        <minTTC time="589.20" position="-0.85,5.25" type="13" value="1.42" speed="6.36"/>
        <maxDRAC time="583.80" position="-1.75,6.18" type="10" value="2.92" speed="8.30"/>
        <PET time="590.39" position="-0.85,5.25" type="17" value="0.07" speed="8.30"/>
    </conflict>
    <conflict begin="585.00" end="599.40" ego="av408" foe="sumo415">
        <minTTC time="585.70" position="0.85,-5.25" type="11" value="2.53" speed="8.09"/>
        <maxDRAC time="586.20" position="1.75,-6.17" type="10" value="3.92" speed="7.18"/>
        <PET time="591.88" position="1.75,-6.18" type="17" value="2.64" speed="8.30"/>
    </conflict>
    <conflict begin="593.40" end="605.80" ego="av417" foe="sumo421">
        <minTTC time="598.80" position="2.65,5.25" type="11" value="2.28" speed="6.27"/>
        <maxDRAC time="593.40" position="1.75,4.32" type="10" value="1.71" speed="8.30"/>
        <PET time="601.02" position="2.65,5.25" type="17" value="0.23" speed="4.35"/>
    </conflict>
    <conflict begin="593.40" end="609.90" ego="sumo421" foe="av417">
        <minTTC time="598.80" position="2.65,5.25" type="10" value="2.28" speed="5.32"/>
        <maxDRAC time="593.40" position="1.75,4.32" type="11" value="1.71" speed="9.97"/>
        <PET time="601.02" position="2.65,5.25" type="17" value="0.23" speed="11.96"/>
    </conflict>
    <conflict begin="595.80" end="609.90" ego="sumo424" foe="av417">
        <minTTC time="597.40" position="-0.85,5.25" type="10" value="3.42" speed="14.80"/>
        <maxDRAC time="597.50" position="-1.75,6.18" type="11" value="3.78" speed="14.35"/>
        <PET time="605.97" position="-1.75,6.18" type="17" value="1.93" speed="6.32"/>
    </conflict>
    <conflict begin="597.50" end="611.20" ego="sumo426" foe="sumo423">
        <minTTC time="599.40" position="3.65,0.10" type="11" value="2.10" speed="14.13"/>
        <maxDRAC time="599.50" position="3.65,0.10" type="11" value="3.08" speed="13.70"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="593.40" end="615.50" ego="sumo416" foe="av417">
        <minTTC time="601.70" position="-11.00,5.25" type="6" value="1.37" speed="5.29"/>
        <maxDRAC time="601.70" position="-11.00,5.25" type="6" value="2.46" speed="5.29"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="593.40" end="615.50" ego="av417" foe="sumo416">
        <minTTC time="601.70" position="-11.00,5.25" type="7" value="1.37" speed="6.72"/>
        <maxDRAC time="601.70" position="-11.00,5.25" type="7" value="2.46" speed="6.72"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="597.50" end="612.50" ego="sumo423" foe="sumo426">
        <minTTC time="599.40" position="3.65,0.10" type="10" value="2.10" speed="8.73"/>
        <maxDRAC time="599.50" position="3.65,0.10" type="10" value="3.08" speed="8.62"/>
        <PET time="610.82" position="3.65,0.10" type="17" value="5.61" speed="15.06"/>
    </conflict>
    <conflict begin="603.80" end="617.50" ego="sumo430" foe="av428">
        <minTTC time="605.00" position="-5.25,-0.85" type="10" value="6.22" speed="14.57"/>
        <maxDRAC time="604.70" position="-6.17,-1.75" type="11" value="3.13" speed="15.82"/>
        <PET time="613.54" position="-6.17,-1.75" type="17" value="1.56" speed="6.42"/>
    </conflict>
    <conflict begin="595.80" end="613.70" ego="av417" foe="sumo424">
        <minTTC time="597.40" position="-0.85,5.25" type="11" value="3.42" speed="8.30"/>
        <maxDRAC time="597.50" position="-1.75,6.18" type="10" value="3.78" speed="8.30"/>
        <PET time="605.97" position="-1.75,6.18" type="17" value="1.93" speed="8.22"/>
    </conflict>
    <conflict begin="609.80" end="623.50" ego="sumo427" foe="av431">
        <minTTC time="612.50" position="-5.25,6.15" type="10" value="3.88" speed="4.35"/>
        <maxDRAC time="612.10" position="-5.25,6.15" type="10" value="0.52" speed="3.68"/>
        <PET time="616.38" position="-5.25,6.15" type="17" value="1.38" speed="13.23"/>
    </conflict>
    <conflict begin="603.80" end="621.30" ego="av428" foe="sumo430">
        <minTTC time="605.00" position="-5.25,-0.85" type="11" value="6.22" speed="8.30"/>
        <maxDRAC time="604.70" position="-6.17,-1.75" type="10" value="3.13" speed="8.30"/>
        <PET time="613.54" position="-6.17,-1.75" type="17" value="1.56" speed="8.30"/>
    </conflict>
    <conflict begin="609.80" end="620.00" ego="av431" foe="sumo427">
        <minTTC time="612.50" position="-5.25,6.15" type="11" value="3.88" speed="8.30"/>
        <maxDRAC time="612.10" position="-5.25,6.15" type="11" value="0.52" speed="8.30"/>
        <PET time="616.38" position="-5.25,6.15" type="17" value="1.38" speed="8.30"/>
    </conflict>
    <conflict begin="618.20" end="629.50" ego="av432" foe="sumo434">
        <minTTC time="619.90" position="0.18,5.25" type="11" value="3.20" speed="8.30"/>
        <maxDRAC time="620.00" position="-1.12,6.27" type="10" value="3.78" speed="8.30"/>
        <PET time="625.41" position="-1.12,6.27" type="17" value="1.55" speed="8.30"/>
    </conflict>
    <conflict begin="618.20" end="629.50" ego="sumo434" foe="av432">
        <minTTC time="619.90" position="0.18,5.25" type="10" value="3.20" speed="14.69"/>
        <maxDRAC time="620.00" position="-1.12,6.27" type="11" value="3.78" speed="14.24"/>
        <PET time="625.41" position="-1.12,6.27" type="17" value="1.55" speed="6.90"/>
    </conflict>
    <conflict begin="623.40" end="636.00" ego="av435" foe="sumo439">
        <minTTC time="628.70" position="-5.25,1.87" type="11" value="2.34" speed="6.68"/>
        <maxDRAC time="623.40" position="-4.28,0.45" type="10" value="2.49" speed="8.30"/>
        <PET time="631.20" position="-5.25,1.87" type="17" value="0.22" speed="8.16"/>
    </conflict>
    <conflict begin="623.40" end="637.80" ego="sumo439" foe="av435">
        <minTTC time="628.70" position="-5.25,1.87" type="10" value="2.34" speed="4.61"/>
        <maxDRAC time="623.40" position="-4.28,0.45" type="11" value="2.49" speed="14.38"/>
        <PET time="631.20" position="-5.25,1.87" type="17" value="0.22" speed="10.93"/>
    </conflict>
    <conflict begin="630.60" end="646.20" ego="av441" foe="av442">
        <minTTC time="635.00" position="-5.25,6.18" type="10" value="2.23" speed="8.30"/>
        <maxDRAC time="635.00" position="-5.25,6.18" type="10" value="1.57" speed="8.30"/>
        <PET time="638.55" position="-5.25,6.17" type="17" value="0.15" speed="8.30"/>
    </conflict>
    <conflict begin="641.00" end="651.90" ego="sumo451" foe="av445">
        <minTTC time="643.50" position="5.25,0.85" type="10" value="2.26" speed="12.51"/>
        <maxDRAC time="643.60" position="6.18,1.75" type="11" value="3.51" speed="12.09"/>
        <PET time="648.35" position="6.17,1.75" type="17" value="1.99" speed="6.71"/>
    </conflict>
    <conflict begin="641.30" end="651.90" ego="sumo452" foe="av445">
        <minTTC time="642.70" position="5.25,4.35" type="10" value="3.11" speed="13.70"/>
        <maxDRAC time="643.80" position="6.18,5.25" type="11" value="3.48" speed="11.80"/>
        <PET time="648.52" position="6.18,5.25" type="17" value="1.74" speed="6.76"/>
    </conflict>
    <conflict begin="641.80" end="655.90" ego="sumo451" foe="av450">
        <minTTC time="647.10" position="5.25,0.85" type="10" value="5.19" speed="1.85"/>
        <maxDRAC time="643.60" position="6.18,1.75" type="11" value="2.77" speed="12.09"/>
        <PET time="650.17" position="5.25,0.85" type="17" value="0.61" speed="9.84"/>
    </conflict>
    <conflict begin="641.80" end="656.10" ego="sumo452" foe="av450">
        <minTTC time="647.20" position="5.25,4.35" type="10" value="5.80" speed="1.70"/>
        <maxDRAC time="643.50" position="6.18,5.25" type="11" value="2.81" speed="13.09"/>
        <PET time="650.60" position="5.25,4.35" type="17" value="0.86" speed="9.91"/>
    </conflict>
    <conflict begin="630.60" end="643.50" ego="av442" foe="av441">
        <minTTC time="635.00" position="-5.25,6.18" type="11" value="2.23" speed="8.10"/>
        <maxDRAC time="635.00" position="-5.25,6.18" type="11" value="1.57" speed="8.10"/>
        <PET time="638.55" position="-5.25,6.17" type="17" value="0.15" speed="6.47"/>
    </conflict>
    <conflict begin="641.00" end="655.90" ego="av445" foe="sumo451">
        <minTTC time="643.50" position="5.25,0.85" type="11" value="2.26" speed="7.07"/>
        <maxDRAC time="643.60" position="6.18,1.75" type="10" value="3.51" speed="6.95"/>
        <PET time="648.35" position="6.17,1.75" type="17" value="1.99" speed="8.30"/>
    </conflict>
    <conflict begin="641.30" end="656.10" ego="av445" foe="sumo452">
        <minTTC time="642.70" position="5.25,4.35" type="11" value="3.11" speed="8.23"/>
        <maxDRAC time="643.80" position="6.18,5.25" type="10" value="3.48" speed="6.78"/>
        <PET time="648.52" position="6.18,5.25" type="17" value="1.74" speed="8.30"/>
    </conflict>
    <conflict begin="649.90" end="665.00" ego="av455" foe="sumo459">
        <minTTC time="650.80" position="3.03,-0.25" type="11" value="5.20" speed="8.30"/>
        <maxDRAC time="652.80" position="-1.12,-1.75" type="10" value="2.73" speed="8.30"/>
        <PET time="659.69" position="3.03,-0.25" type="17" value="0.38" speed="6.58"/>
    </conflict>
    <conflict begin="651.40" end="665.60" ego="av455" foe="av458">
        <minTTC time="655.90" position="-0.45,-4.28" type="11" value="3.18" speed="4.87"/>
        <maxDRAC time="653.40" position="-0.45,-4.28" type="11" value="1.19" speed="8.10"/>
        <PET time="660.57" position="-0.45,-4.28" type="17" value="0.78" speed="8.30"/>
    </conflict>
    <conflict begin="649.90" end="666.50" ego="sumo459" foe="av455">
        <minTTC time="650.80" position="3.03,-0.25" type="10" value="5.20" speed="11.91"/>
        <maxDRAC time="652.80" position="-1.12,-1.75" type="11" value="2.73" speed="11.52"/>
        <PET time="659.69" position="3.03,-0.25" type="17" value="0.38" speed="10.68"/>
    </conflict>
    <conflict begin="641.80" end="655.90" ego="av450" foe="sumo451">
        <minTTC time="647.10" position="5.25,0.85" type="11" value="5.19" speed="3.92"/>
        <maxDRAC time="643.60" position="6.18,1.75" type="10" value="2.77" speed="8.30"/>
        <PET time="650.17" position="5.25,0.85" type="17" value="0.61" speed="8.30"/>
    </conflict>
    <conflict begin="641.80" end="656.10" ego="av450" foe="sumo452">
        <minTTC time="647.20" position="5.25,4.35" type="11" value="5.80" speed="4.04"/>
        <maxDRAC time="643.50" position="6.18,5.25" type="10" value="2.81" speed="8.30"/>
        <PET time="650.60" position="5.25,4.35" type="17" value="0.86" speed="8.28"/>
    </conflict>
    <conflict begin="651.40" end="666.50" ego="av458" foe="av455">
        <minTTC time="655.90" position="-0.45,-4.28" type="10" value="3.18" speed="8.30"/>
        <maxDRAC time="653.40" position="-0.45,-4.28" type="10" value="1.19" speed="8.30"/>
        <PET time="660.57" position="-0.45,-4.28" type="17" value="0.78" speed="8.30"/>
    </conflict>
    <conflict begin="663.50" end="672.90" ego="sumo476" foe="av465">
        <minTTC time="669.30" position="-5.25,-0.85" type="10" value="1.73" speed="1.89"/>
        <maxDRAC time="665.10" position="-6.18,-1.75" type="11" value="3.68" speed="14.93"/>
        <PET time="671.93" position="-5.25,-0.85" type="17" value="0.16" speed="9.16"/>
    </conflict>
    <conflict begin="663.50" end="678.10" ego="sumo476" foe="av462">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="666.40" position="-3.62,-1.75" type="11" value="2.08" speed="9.11"/>
        <PET time="672.46" position="0.10,-3.65" type="17" value="0.33" speed="10.35"/>
    </conflict>
    <conflict begin="663.50" end="680.40" ego="sumo476" foe="av460">
        <minTTC time="671.30" position="5.25,-2.65" type="10" value="2.13" speed="5.84"/>
        <maxDRAC time="666.40" position="4.32,-1.75" type="11" value="1.39" speed="9.11"/>
        <PET time="673.67" position="5.25,-2.65" type="17" value="0.62" speed="12.65"/>
    </conflict>
    <conflict begin="661.00" end="674.70" ego="av464" foe="av456">
        <minTTC time="664.10" position="5.25,4.32" type="10" value="3.60" speed="8.30"/>
        <maxDRAC time="664.20" position="5.25,4.32" type="10" value="0.40" speed="8.30"/>
        <PET time="669.44" position="5.25,4.32" type="17" value="1.10" speed="8.30"/>
    </conflict>
    <conflict begin="663.50" end="682.20" ego="sumo476" foe="av466">
        <minTTC time="669.30" position="-1.12,-1.75" type="11" value="4.81" speed="1.89"/>
        <maxDRAC time="665.10" position="-1.12,-1.75" type="11" value="3.25" speed="14.93"/>
        <PET time="678.83" position="3.03,-0.25" type="17" value="6.39" speed="15.50"/>
    </conflict>
    <conflict begin="661.80" end="679.70" ego="av465" foe="av462">
        <minTTC time="670.50" position="-4.28,0.45" type="10" value="4.13" speed="2.30"/>
        <maxDRAC time="666.20" position="-5.25,1.90" type="11" value="1.27" speed="8.10"/>
        <PET time="673.45" position="-4.28,0.45" type="17" value="0.99" speed="8.30"/>
    </conflict>
    <conflict begin="661.80" end="674.70" ego="av465" foe="av464">
        <minTTC time="666.20" position="-5.25,6.18" type="11" value="2.23" speed="8.10"/>
        <maxDRAC time="666.20" position="-5.25,6.18" type="11" value="1.57" speed="8.10"/>
        <PET time="670.04" position="-5.25,6.17" type="17" value="0.44" speed="6.04"/>
    </conflict>
    <conflict begin="663.50" end="672.90" ego="av465" foe="sumo476">
        <minTTC time="669.30" position="-5.25,-0.85" type="11" value="1.73" speed="5.60"/>
        <maxDRAC time="665.10" position="-6.18,-1.75" type="10" value="3.68" speed="8.30"/>
        <PET time="671.93" position="-5.25,-0.85" type="17" value="0.16" speed="8.02"/>
    </conflict>
    <conflict begin="661.80" end="678.30" ego="av464" foe="av465">
        <minTTC time="666.20" position="-5.25,6.18" type="10" value="2.23" speed="8.30"/>
        <maxDRAC time="666.20" position="-5.25,6.18" type="10" value="1.57" speed="8.30"/>
        <PET time="670.04" position="-5.25,6.17" type="17" value="0.44" speed="8.30"/>
    </conflict>
    <conflict begin="661.80" end="678.30" ego="av462" foe="av465">
        <minTTC time="670.50" position="-4.28,0.45" type="11" value="4.13" speed="3.86"/>
        <maxDRAC time="666.20" position="-5.25,1.90" type="10" value="1.27" speed="4.34"/>
        <PET time="673.45" position="-4.28,0.45" type="17" value="0.99" speed="7.14"/>
    </conflict>
    <conflict begin="663.50" end="678.10" ego="av462" foe="sumo476">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="666.40" position="-3.62,-1.75" type="10" value="2.08" speed="4.94"/>
        <PET time="672.46" position="0.10,-3.65" type="17" value="0.33" speed="5.16"/>
    </conflict>
    <conflict begin="661.00" end="674.70" ego="av456" foe="av464">
        <minTTC time="664.10" position="5.25,4.32" type="11" value="3.60" speed="5.39"/>
        <maxDRAC time="664.20" position="5.25,4.32" type="11" value="0.40" speed="5.38"/>
        <PET time="669.44" position="5.25,4.32" type="17" value="1.10" speed="7.69"/>
    </conflict>
    <conflict begin="663.50" end="678.10" ego="av460" foe="sumo476">
        <minTTC time="671.30" position="5.25,-2.65" type="11" value="2.13" speed="6.27"/>
        <maxDRAC time="666.40" position="4.32,-1.75" type="10" value="1.39" speed="3.13"/>
        <PET time="673.67" position="5.25,-2.65" type="17" value="0.62" speed="7.92"/>
    </conflict>
    <conflict begin="674.60" end="687.40" ego="sumo482" foe="av467">
        <minTTC time="674.80" position="-1.75,6.17" type="11" value="3.70" speed="14.04"/>
        <maxDRAC time="677.50" position="-1.75,6.18" type="11" value="3.25" speed="10.19"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="674.60" end="693.60" ego="sumo482" foe="sumo479">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="675.10" position="-3.65,-0.10" type="10" value="3.01" speed="14.03"/>
        <PET time="689.48" position="-1.75,3.60" type="17" value="1.68" speed="7.18"/>
    </conflict>
    <conflict begin="663.50" end="678.10" ego="av466" foe="sumo476">
        <minTTC time="669.30" position="-1.12,-1.75" type="10" value="4.81" speed="2.97"/>
        <maxDRAC time="665.10" position="-1.12,-1.75" type="10" value="3.25" speed="8.30"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="671.20" end="697.70" ego="sumo473" foe="av474">
        <minTTC time="690.20" position="5.25,4.35" type="10" value="2.25" speed="3.59"/>
        <maxDRAC time="680.20" position="6.18,5.25" type="11" value="0.80" speed="7.66"/>
        <PET time="691.79" position="5.25,4.35" type="17" value="0.05" speed="8.46"/>
    </conflict>
    <conflict begin="674.60" end="694.00" ego="av467" foe="sumo482">
        <minTTC time="674.80" position="-1.75,6.17" type="10" value="3.70" speed="4.41"/>
        <maxDRAC time="677.50" position="-1.75,6.18" type="10" value="3.25" speed="2.46"/>
        <PET time="688.91" position="-1.75,6.18" type="17" value="7.04" speed="8.30"/>
    </conflict>
    <conflict begin="674.60" end="696.60" ego="sumo479" foe="sumo482">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="675.10" position="-3.65,-0.10" type="11" value="3.01" speed="11.56"/>
        <PET time="689.48" position="-1.75,3.60" type="17" value="1.68" speed="11.91"/>
    </conflict>
    <conflict begin="679.00" end="702.60" ego="av481" foe="sumo480">
        <minTTC time="683.80" position="2.65,5.25" type="11" value="8.21" speed="2.86"/>
        <maxDRAC time="683.00" position="2.65,5.25" type="11" value="0.56" speed="6.39"/>
        <PET time="697.80" position="1.75,4.32" type="17" value="1.11" speed="8.30"/>
    </conflict>
    <conflict begin="693.20" end="705.20" ego="sumo491" foe="sumo487">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="697.00" position="5.25,-6.15" type="11" value="1.60" speed="6.89"/>
        <PET time="701.57" position="5.25,-6.15" type="17" value="1.40" speed="6.73"/>
    </conflict>
    <conflict begin="679.00" end="702.60" ego="sumo480" foe="av481">
        <minTTC time="683.80" position="2.65,5.25" type="10" value="8.21" speed="2.97"/>
        <maxDRAC time="683.00" position="2.65,5.25" type="10" value="0.56" speed="1.54"/>
        <PET time="697.80" position="1.75,4.32" type="17" value="1.11" speed="9.43"/>
    </conflict>
    <conflict begin="671.20" end="697.70" ego="av474" foe="av470">
        <minTTC time="686.10" position="6.27,1.12" type="10" value="3.17" speed="7.21"/>
        <maxDRAC time="686.20" position="5.25,-0.21" type="11" value="1.34" speed="7.06"/>
        <PET time="693.14" position="6.27,1.12" type="17" value="1.13" speed="8.30"/>
    </conflict>
    <conflict begin="671.20" end="698.10" ego="av474" foe="sumo473">
        <minTTC time="690.20" position="5.25,4.35" type="11" value="2.25" speed="4.29"/>
        <maxDRAC time="680.20" position="6.18,5.25" type="10" value="0.80" speed="2.69"/>
        <PET time="691.79" position="5.25,4.35" type="17" value="0.05" speed="7.77"/>
    </conflict>
    <conflict begin="693.20" end="709.20" ego="sumo487" foe="sumo491">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="697.00" position="5.25,-6.15" type="10" value="1.60" speed="2.91"/>
        <PET time="701.57" position="5.25,-6.15" type="17" value="1.40" speed="14.47"/>
    </conflict>
    <conflict begin="687.00" end="709.90" ego="sumo484" foe="sumo488">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="687.60" position="1.75,0.85" type="10" value="1.05" speed="1.51"/>
        <PET time="705.95" position="2.65,1.75" type="17" value="1.48" speed="7.45"/>
    </conflict>
    <conflict begin="671.20" end="697.70" ego="av470" foe="av474">
        <minTTC time="686.10" position="6.27,1.12" type="11" value="3.17" speed="2.20"/>
        <maxDRAC time="686.20" position="5.25,-0.21" type="10" value="1.34" speed="2.26"/>
        <PET time="693.14" position="6.27,1.12" type="17" value="1.13" speed="6.77"/>
    </conflict>
    <conflict begin="687.00" end="712.90" ego="sumo488" foe="sumo484">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="687.60" position="1.75,0.85" type="11" value="1.05" speed="13.74"/>
        <PET time="705.95" position="2.65,1.75" type="17" value="1.48" speed="12.96"/>
    </conflict>
    <conflict begin="693.20" end="712.90" ego="sumo491" foe="sumo484">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="700.40" position="6.15,1.75" type="10" value="0.70" speed="1.83"/>
        <PET time="705.23" position="6.15,1.75" type="17" value="1.49" speed="12.98"/>
    </conflict>
    <conflict begin="697.80" end="712.90" ego="av492" foe="sumo484">
        <minTTC time="700.20" position="-3.03,0.25" type="11" value="4.60" speed="8.30"/>
        <maxDRAC time="704.00" position="-3.03,0.25" type="11" value="0.72" speed="4.26"/>
        <PET time="707.62" position="-3.03,0.25" type="17" value="0.43" speed="5.35"/>
    </conflict>
    <conflict begin="699.80" end="712.90" ego="av493" foe="sumo484">
        <minTTC time="704.90" position="5.25,0.85" type="11" value="2.32" speed="8.30"/>
        <maxDRAC time="704.50" position="5.25,0.85" type="11" value="1.04" speed="8.30"/>
        <PET time="707.22" position="5.25,0.85" type="17" value="0.72" speed="8.30"/>
    </conflict>
    <conflict begin="698.80" end="716.30" ego="sumo495" foe="av492">
        <minTTC time="699.40" position="0.46,4.31" type="10" value="6.05" speed="14.90"/>
        <maxDRAC time="700.40" position="1.90,5.25" type="11" value="3.18" speed="15.05"/>
        <PET time="712.67" position="1.90,5.25" type="17" value="1.48" speed="7.48"/>
    </conflict>
    <conflict begin="693.20" end="709.20" ego="sumo484" foe="sumo491">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="700.40" position="6.15,1.75" type="11" value="0.70" speed="4.03"/>
        <PET time="705.23" position="6.15,1.75" type="17" value="1.49" speed="6.43"/>
    </conflict>
    <conflict begin="697.80" end="716.30" ego="sumo484" foe="av492">
        <minTTC time="700.20" position="-3.03,0.25" type="10" value="4.60" speed="4.09"/>
        <maxDRAC time="704.00" position="-3.03,0.25" type="10" value="0.72" speed="1.65"/>
        <PET time="707.62" position="-3.03,0.25" type="17" value="0.43" speed="14.36"/>
    </conflict>
    <conflict begin="699.80" end="712.90" ego="sumo484" foe="av493">
        <minTTC time="704.90" position="5.25,0.85" type="10" value="2.32" speed="3.34"/>
        <maxDRAC time="704.50" position="5.25,0.85" type="10" value="1.04" speed="2.52"/>
        <PET time="707.22" position="5.25,0.85" type="17" value="0.72" speed="9.45"/>
    </conflict>
    <conflict begin="698.80" end="719.50" ego="sumo495" foe="sumo494">
        <minTTC time="699.10" position="2.65,5.25" type="11" value="3.36" speed="15.65"/>
        <maxDRAC time="699.20" position="2.65,5.25" type="11" value="1.92" speed="15.36"/>
        <PET time="715.11" position="1.75,4.35" type="17" value="1.46" speed="11.76"/>
    </conflict>
    <conflict begin="697.90" end="721.00" ego="sumo494" foe="av489">
        <minTTC time="712.10" position="1.75,-3.62" type="11" value="3.79" speed="1.73"/>
        <maxDRAC time="712.20" position="3.65,0.10" type="10" value="1.03" speed="1.97"/>
        <PET time="715.32" position="3.65,0.10" type="17" value="0.36" speed="10.33"/>
    </conflict>
    <conflict begin="710.80" end="721.00" ego="sumo500" foe="sumo494">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="712.80" position="0.25,3.03" type="11" value="3.26" speed="13.62"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="697.90" end="721.00" ego="av489" foe="sumo494">
        <minTTC time="712.10" position="1.75,-3.62" type="10" value="3.79" speed="4.47"/>
        <maxDRAC time="712.20" position="3.65,0.10" type="11" value="1.03" speed="3.95"/>
        <PET time="715.32" position="3.65,0.10" type="17" value="0.36" speed="7.23"/>
    </conflict>
    <conflict begin="701.40" end="722.50" ego="sumo496" foe="av489">
        <minTTC time="716.70" position="-1.90,-5.25" type="13" value="4.75" speed="1.63"/>
        <maxDRAC time="703.50" position="-1.90,-5.25" type="11" value="1.21" speed="12.83"/>
        <PET time="718.73" position="-1.90,-5.25" type="17" value="1.37" speed="7.74"/>
    </conflict>
    <conflict begin="702.80" end="725.50" ego="sumo496" foe="sumo497">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="703.20" position="-0.18,-5.25" type="11" value="3.06" speed="14.18"/>
        <PET time="721.49" position="1.11,-6.24" type="17" value="1.54" speed="13.79"/>
    </conflict>
    <conflict begin="702.80" end="725.50" ego="sumo497" foe="sumo496">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="703.20" position="-0.18,-5.25" type="10" value="3.06" speed="14.00"/>
        <PET time="721.49" position="1.11,-6.24" type="17" value="1.54" speed="6.63"/>
    </conflict>
    <conflict begin="708.50" end="725.50" ego="sumo499" foe="sumo496">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="712.40" position="5.25,-6.15" type="11" value="0.05" speed="3.88"/>
        <PET time="721.97" position="5.25,-6.15" type="17" value="1.50" speed="6.71"/>
    </conflict>
    <conflict begin="701.40" end="725.50" ego="av489" foe="sumo496">
        <minTTC time="716.70" position="-1.90,-5.25" type="12" value="4.75" speed="6.13"/>
        <maxDRAC time="703.50" position="-1.90,-5.25" type="10" value="1.21" speed="1.69"/>
        <PET time="718.73" position="-1.90,-5.25" type="17" value="1.37" speed="8.30"/>
    </conflict>
    <conflict begin="698.80" end="719.50" ego="av492" foe="sumo495">
        <minTTC time="699.40" position="0.46,4.31" type="11" value="6.05" speed="8.30"/>
        <maxDRAC time="700.40" position="1.90,5.25" type="10" value="3.18" speed="8.30"/>
        <PET time="712.67" position="1.90,5.25" type="17" value="1.48" speed="8.30"/>
    </conflict>
    <conflict begin="698.80" end="719.50" ego="sumo494" foe="sumo495">
        <minTTC time="699.10" position="2.65,5.25" type="10" value="3.36" speed="11.89"/>
        <maxDRAC time="699.20" position="2.65,5.25" type="10" value="1.92" speed="11.95"/>
        <PET time="715.11" position="1.75,4.35" type="17" value="1.46" speed="9.19"/>
    </conflict>
    <conflict begin="710.80" end="726.00" ego="sumo494" foe="sumo500">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="712.80" position="0.25,3.03" type="10" value="3.26" speed="3.22"/>
        <PET time="724.65" position="0.25,3.03" type="17" value="9.36" speed="8.65"/>
    </conflict>
    <conflict begin="708.50" end="729.60" ego="sumo496" foe="sumo499">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="712.40" position="5.25,-6.15" type="10" value="0.05" speed="0.13"/>
        <PET time="721.97" position="5.25,-6.15" type="17" value="1.50" speed="14.75"/>
    </conflict>
    <conflict begin="721.60" end="731.40" ego="sumo504" foe="sumo500">
        <minTTC time="723.70" position="4.31,-0.46" type="10" value="2.73" speed="13.20"/>
        <maxDRAC time="723.80" position="5.25,-1.87" type="11" value="3.05" speed="12.76"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="721.40" end="735.60" ego="sumo500" foe="sumo504">
        <minTTC time="723.70" position="4.31,-0.46" type="11" value="2.73" speed="3.64"/>
        <maxDRAC time="723.80" position="5.25,-1.87" type="10" value="3.05" speed="3.83"/>
        <PET time="732.94" position="5.25,-1.87" type="17" value="6.65" speed="14.78"/>
    </conflict>
    <conflict begin="721.60" end="736.60" ego="sumo504" foe="sumo503">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="723.80" position="5.25,-1.87" type="11" value="2.36" speed="12.76"/>
        <PET time="732.94" position="5.25,-1.87" type="17" value="1.35" speed="7.38"/>
    </conflict>
    <conflict begin="729.20" end="738.20" ego="sumo510" foe="sumo505">
        <minTTC time="730.70" position="-6.24,-1.11" type="11" value="2.01" speed="15.53"/>
        <maxDRAC time="730.80" position="-6.24,-1.11" type="11" value="3.02" speed="15.08"/>
        <PET time="736.26" position="-6.24,-1.11" type="17" value="3.56" speed="6.91"/>
    </conflict>
    <conflict begin="721.60" end="739.80" ego="sumo503" foe="sumo504">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="723.80" position="5.25,-1.87" type="10" value="2.36" speed="3.39"/>
        <PET time="732.94" position="5.25,-1.87" type="17" value="1.35" speed="12.97"/>
    </conflict>
    <conflict begin="728.90" end="742.60" ego="sumo505" foe="sumo510">
        <minTTC time="730.70" position="-6.24,-1.11" type="10" value="2.01" speed="4.35"/>
        <maxDRAC time="730.80" position="-6.24,-1.11" type="10" value="3.02" speed="4.50"/>
        <PET time="736.26" position="-6.24,-1.11" type="17" value="3.56" speed="13.77"/>
    </conflict>
    <conflict begin="733.50" end="743.60" ego="sumo513" foe="sumo510">
        <minTTC time="735.50" position="1.10,1.75" type="11" value="2.25" speed="13.88"/>
        <maxDRAC time="735.60" position="1.10,1.75" type="11" value="3.04" speed="13.51"/>
        <PET time="741.68" position="1.10,1.75" type="17" value="3.75" speed="8.31"/>
    </conflict>
    <conflict begin="729.80" end="743.60" ego="av507" foe="sumo510">
        <minTTC time="737.00" position="1.87,5.25" type="11" value="2.01" speed="3.61"/>
        <maxDRAC time="730.80" position="0.45,4.28" type="10" value="2.76" speed="8.30"/>
        <PET time="738.68" position="1.87,5.25" type="17" value="0.11" speed="5.63"/>
    </conflict>
    <conflict begin="729.80" end="746.20" ego="sumo510" foe="av507">
        <minTTC time="737.00" position="1.87,5.25" type="10" value="2.01" speed="5.85"/>
        <maxDRAC time="730.80" position="0.45,4.28" type="11" value="2.76" speed="15.08"/>
        <PET time="738.68" position="1.87,5.25" type="17" value="0.11" speed="12.61"/>
    </conflict>
    <conflict begin="733.50" end="747.80" ego="sumo510" foe="sumo513">
        <minTTC time="735.50" position="1.10,1.75" type="10" value="2.25" speed="2.88"/>
        <maxDRAC time="735.60" position="1.10,1.75" type="10" value="3.04" speed="3.10"/>
        <PET time="741.68" position="1.10,1.75" type="17" value="3.75" speed="15.61"/>
    </conflict>
    <conflict begin="743.80" end="755.10" ego="av515" foe="sumo514">
        <minTTC time="747.90" position="-5.25,1.87" type="11" value="2.99" speed="8.30"/>
        <maxDRAC time="743.80" position="-4.28,0.45" type="10" value="1.34" speed="8.30"/>
        <PET time="750.89" position="-5.25,1.87" type="17" value="0.90" speed="8.30"/>
    </conflict>
    <conflict begin="749.20" end="759.00" ego="sumo520" foe="av519">
        <minTTC time="755.10" position="1.75,-6.17" type="11" value="3.72" speed="1.22"/>
        <maxDRAC time="751.90" position="1.75,-6.18" type="11" value="3.05" speed="11.83"/>
        <PET time="758.04" position="0.85,-5.25" type="17" value="0.12" speed="8.78"/>
    </conflict>
    <conflict begin="743.80" end="757.50" ego="sumo514" foe="av515">
        <minTTC time="747.90" position="-5.25,1.87" type="10" value="2.99" speed="4.82"/>
        <maxDRAC time="743.80" position="-4.28,0.45" type="11" value="1.34" speed="7.86"/>
        <PET time="750.89" position="-5.25,1.87" type="17" value="0.90" speed="12.18"/>
    </conflict>
    <conflict begin="749.20" end="759.00" ego="av519" foe="sumo520">
        <minTTC time="755.10" position="1.75,-6.17" type="10" value="3.72" speed="7.77"/>
        <maxDRAC time="751.90" position="1.75,-6.18" type="10" value="3.05" speed="8.30"/>
        <PET time="758.04" position="0.85,-5.25" type="17" value="0.12" speed="7.52"/>
    </conflict>
    <conflict begin="751.60" end="768.50" ego="av519" foe="sumo521">
        <minTTC time="754.50" position="5.25,-6.18" type="10" value="1.63" speed="7.91"/>
        <maxDRAC time="754.60" position="5.25,-6.18" type="10" value="3.31" speed="7.87"/>
        <PET time="760.86" position="5.25,-6.17" type="17" value="1.44" speed="8.30"/>
    </conflict>
    <conflict begin="751.60" end="764.50" ego="sumo521" foe="av519">
        <minTTC time="754.50" position="5.25,-6.18" type="11" value="1.63" speed="11.04"/>
        <maxDRAC time="754.60" position="5.25,-6.18" type="11" value="3.31" speed="10.59"/>
        <PET time="760.86" position="5.25,-6.17" type="17" value="1.44" speed="6.63"/>
    </conflict>
    <conflict begin="758.00" end="772.30" ego="av522" foe="sumo526">
        <minTTC time="763.40" position="1.12,-6.27" type="10" value="3.00" speed="8.07"/>
        <maxDRAC time="759.10" position="1.12,-6.27" type="10" value="3.38" speed="8.30"/>
        <PET time="766.43" position="-0.18,-5.25" type="17" value="0.32" speed="8.01"/>
    </conflict>
    <conflict begin="758.00" end="772.90" ego="sumo526" foe="av522">
        <minTTC time="763.40" position="1.12,-6.27" type="11" value="3.00" speed="1.45"/>
        <maxDRAC time="759.10" position="1.12,-6.27" type="11" value="3.38" speed="16.51"/>
        <PET time="766.43" position="-0.18,-5.25" type="17" value="0.32" speed="8.92"/>
    </conflict>
    <conflict begin="768.30" end="780.80" ego="sumo531" foe="sumo529">
        <minTTC time="768.50" position="-1.75,-0.85" type="10" value="2.31" speed="13.64"/>
        <maxDRAC time="768.60" position="-1.75,-0.85" type="10" value="2.58" speed="13.55"/>
        <PET time="776.63" position="-2.65,-1.75" type="17" value="1.28" speed="7.79"/>
    </conflict>
    <conflict begin="768.30" end="783.50" ego="sumo529" foe="sumo531">
        <minTTC time="768.50" position="-1.75,-0.85" type="11" value="2.31" speed="12.58"/>
        <maxDRAC time="768.60" position="-1.75,-0.85" type="11" value="2.58" speed="12.18"/>
        <PET time="776.63" position="-2.65,-1.75" type="17" value="1.28" speed="12.77"/>
    </conflict>
    <conflict begin="770.00" end="783.50" ego="sumo533" foe="sumo531">
        <minTTC time="773.70" position="-2.65,-1.75" type="10" value="73.49" speed="7.46"/>
        <maxDRAC time="770.60" position="-2.65,-1.75" type="10" value="3.11" speed="13.35"/>
        <PET time="779.44" position="-1.75,-0.85" type="17" value="1.81" speed="8.71"/>
    </conflict>
    <conflict begin="771.00" end="785.70" ego="sumo534" foe="sumo533">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="773.10" position="-0.25,-3.03" type="11" value="3.23" speed="13.41"/>
        <PET time="781.71" position="-0.25,-3.03" type="17" value="1.63" speed="7.21"/>
    </conflict>
    <conflict begin="776.30" end="787.60" ego="sumo538" foe="av532">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="777.70" position="6.27,1.12" type="11" value="3.51" speed="15.72"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="771.00" end="788.50" ego="sumo533" foe="sumo534">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="773.10" position="-0.25,-3.03" type="10" value="3.23" speed="7.68"/>
        <PET time="781.71" position="-0.25,-3.03" type="17" value="1.63" speed="13.31"/>
    </conflict>
    <conflict begin="770.00" end="783.50" ego="sumo531" foe="sumo533">
        <minTTC time="773.70" position="-2.65,-1.75" type="11" value="73.49" speed="0.11"/>
        <maxDRAC time="770.60" position="-2.65,-1.75" type="11" value="3.11" speed="13.03"/>
        <PET time="779.44" position="-1.75,-0.85" type="17" value="1.81" speed="13.03"/>
    </conflict>
    <conflict begin="776.30" end="789.70" ego="av532" foe="sumo538">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="777.70" position="6.27,1.12" type="10" value="3.51" speed="5.39"/>
        <PET time="786.45" position="6.27,1.12" type="17" value="4.45" speed="8.30"/>
    </conflict>
    <conflict begin="776.30" end="793.80" ego="sumo537" foe="sumo538">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="776.30" position="0.73,-4.82" type="11" value="1.12" speed="10.24"/>
        <PET time="789.94" position="0.73,-4.82" type="17" value="1.46" speed="6.92"/>
    </conflict>
    <conflict begin="783.80" end="796.70" ego="av541" foe="av539">
        <minTTC time="788.20" position="6.18,5.25" type="11" value="2.23" speed="8.10"/>
        <maxDRAC time="788.20" position="6.18,5.25" type="11" value="1.57" speed="8.10"/>
        <PET time="793.01" position="6.17,5.25" type="17" value="1.40" speed="6.78"/>
    </conflict>
    <conflict begin="776.30" end="797.10" ego="sumo538" foe="sumo537">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="776.30" position="0.73,-4.82" type="10" value="1.12" speed="16.23"/>
        <PET time="789.94" position="0.73,-4.82" type="17" value="1.46" speed="13.69"/>
    </conflict>
    <conflict begin="783.40" end="799.80" ego="sumo537" foe="av540">
        <minTTC time="790.60" position="-5.25,1.87" type="10" value="1.78" speed="5.96"/>
        <maxDRAC time="788.60" position="-5.25,1.87" type="10" value="1.37" speed="2.06"/>
        <PET time="792.19" position="-5.25,1.87" type="17" value="0.14" speed="11.85"/>
    </conflict>
    <conflict begin="788.20" end="800.70" ego="sumo546" foe="av541">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="791.10" position="-1.75,6.18" type="11" value="3.10" speed="11.11"/>
        <PET time="796.59" position="-1.75,6.17" type="17" value="1.42" speed="6.58"/>
    </conflict>
    <conflict begin="790.40" end="803.10" ego="sumo547" foe="av543">
        <minTTC time="791.40" position="5.25,0.85" type="10" value="2.03" speed="14.62"/>
        <maxDRAC time="793.20" position="6.18,1.75" type="11" value="3.07" speed="10.13"/>
        <PET time="800.76" position="6.18,5.25" type="17" value="2.78" speed="5.94"/>
    </conflict>
    <conflict begin="788.20" end="805.40" ego="sumo546" foe="av544">
        <minTTC time="789.00" position="-3.65,-0.10" type="10" value="5.31" speed="12.55"/>
        <maxDRAC time="790.90" position="-1.75,3.62" type="11" value="3.12" speed="12.01"/>
        <PET time="798.55" position="-3.65,-0.10" type="17" value="0.31" speed="9.87"/>
    </conflict>
    <conflict begin="790.40" end="805.40" ego="sumo547" foe="av544">
        <minTTC time="791.30" position="-3.03,0.25" type="10" value="3.11" speed="14.58"/>
        <maxDRAC time="792.30" position="1.12,1.75" type="11" value="3.06" speed="14.18"/>
        <PET time="801.83" position="1.90,5.25" type="17" value="1.56" speed="7.21"/>
    </conflict>
    <conflict begin="788.20" end="804.20" ego="av541" foe="sumo546">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="791.10" position="-1.75,6.18" type="10" value="3.10" speed="3.93"/>
        <PET time="796.59" position="-1.75,6.17" type="17" value="1.42" speed="8.30"/>
    </conflict>
    <conflict begin="783.40" end="797.10" ego="av540" foe="sumo537">
        <minTTC time="790.60" position="-5.25,1.87" type="11" value="1.78" speed="3.87"/>
        <maxDRAC time="788.60" position="-5.25,1.87" type="11" value="1.37" speed="7.98"/>
        <PET time="792.19" position="-5.25,1.87" type="17" value="0.14" speed="5.56"/>
    </conflict>
    <conflict begin="783.80" end="800.70" ego="av539" foe="av541">
        <minTTC time="788.20" position="6.18,5.25" type="10" value="2.23" speed="8.30"/>
        <maxDRAC time="788.20" position="6.18,5.25" type="10" value="1.57" speed="8.30"/>
        <PET time="793.01" position="6.17,5.25" type="17" value="1.40" speed="8.30"/>
    </conflict>
    <conflict begin="795.00" end="811.40" ego="sumo547" foe="av548">
        <minTTC time="800.90" position="-4.32,5.25" type="11" value="3.05" speed="3.30"/>
        <maxDRAC time="800.20" position="-5.25,6.15" type="10" value="1.19" speed="3.08"/>
        <PET time="804.06" position="-5.25,6.15" type="17" value="0.32" speed="11.58"/>
    </conflict>
    <conflict begin="800.60" end="811.40" ego="sumo559" foe="av548">
        <minTTC time="802.80" position="-5.25,-0.85" type="10" value="3.23" speed="13.38"/>
        <maxDRAC time="802.90" position="-6.18,-1.75" type="11" value="3.43" speed="12.94"/>
        <PET time="808.79" position="-6.17,-1.75" type="17" value="2.92" speed="6.11"/>
    </conflict>
    <conflict begin="798.60" end="813.10" ego="sumo547" foe="sumo554">
        <minTTC time="800.60" position="-0.85,5.25" type="11" value="2.26" speed="3.34"/>
        <maxDRAC time="800.80" position="-1.75,6.15" type="10" value="3.71" speed="3.21"/>
        <PET time="806.07" position="-1.75,6.15" type="17" value="2.75" speed="14.53"/>
    </conflict>
    <conflict begin="800.60" end="813.70" ego="sumo559" foe="sumo554">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="800.80" position="-1.75,-0.85" type="10" value="2.93" speed="13.66"/>
        <PET time="809.52" position="-2.65,-1.75" type="17" value="1.30" speed="7.07"/>
    </conflict>
    <conflict begin="790.40" end="808.80" ego="av543" foe="sumo547">
        <minTTC time="791.40" position="5.25,0.85" type="11" value="2.03" speed="8.10"/>
        <maxDRAC time="793.20" position="6.18,1.75" type="10" value="3.07" speed="3.85"/>
        <PET time="800.76" position="6.18,5.25" type="17" value="2.78" speed="8.30"/>
    </conflict>
    <conflict begin="788.20" end="804.20" ego="av544" foe="sumo546">
        <minTTC time="789.00" position="-3.65,-0.10" type="11" value="5.31" speed="8.30"/>
        <maxDRAC time="790.90" position="-1.75,3.62" type="10" value="3.12" speed="8.30"/>
        <PET time="798.55" position="-3.65,-0.10" type="17" value="0.31" speed="6.85"/>
    </conflict>
    <conflict begin="790.40" end="808.80" ego="av544" foe="sumo547">
        <minTTC time="791.30" position="-3.03,0.25" type="11" value="3.11" speed="8.28"/>
        <maxDRAC time="792.30" position="1.12,1.75" type="10" value="3.06" speed="5.27"/>
        <PET time="801.83" position="1.90,5.25" type="17" value="1.56" speed="8.27"/>
    </conflict>
    <conflict begin="800.60" end="816.60" ego="sumo558" foe="sumo559">
        <minTTC time="809.70" position="1.75,-2.65" type="11" value="10.17" speed="0.77"/>
        <maxDRAC time="803.10" position="0.85,-1.75" type="10" value="2.64" speed="6.39"/>
        <PET time="812.36" position="1.75,-2.65" type="17" value="1.25" speed="7.49"/>
    </conflict>
    <conflict begin="798.90" end="808.80" ego="sumo554" foe="sumo547">
        <minTTC time="800.60" position="-0.85,5.25" type="10" value="2.26" speed="14.50"/>
        <maxDRAC time="800.80" position="-1.75,6.15" type="11" value="3.71" speed="14.08"/>
        <PET time="806.07" position="-1.75,6.15" type="17" value="2.75" speed="6.56"/>
    </conflict>
    <conflict begin="800.60" end="816.60" ego="sumo554" foe="sumo559">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="800.80" position="-1.75,-0.85" type="11" value="2.93" speed="14.08"/>
        <PET time="809.52" position="-2.65,-1.75" type="17" value="1.30" speed="13.15"/>
    </conflict>
    <conflict begin="800.60" end="819.30" ego="sumo559" foe="sumo558">
        <minTTC time="809.70" position="1.75,-2.65" type="10" value="10.17" speed="5.09"/>
        <maxDRAC time="803.10" position="0.85,-1.75" type="11" value="2.64" speed="12.10"/>
        <PET time="812.36" position="1.75,-2.65" type="17" value="1.25" speed="12.53"/>
    </conflict>
    <conflict begin="801.00" end="811.20" ego="sumo559" foe="av551">
        <minTTC time="809.70" position="-5.25,-0.85" type="12" value="0.53" speed="5.09"/>
        <maxDRAC time="802.90" position="-6.18,-1.75" type="11" value="2.95" speed="12.94"/>
        <PET time="810.16" position="-5.25,-0.85" type="17" value="0.04" speed="8.09"/>
    </conflict>
    <conflict begin="801.80" end="815.50" ego="sumo559" foe="av552">
        <minTTC time="802.80" position="5.25,-2.65" type="10" value="6.00" speed="13.38"/>
        <maxDRAC time="802.90" position="4.33,-1.75" type="11" value="2.37" speed="12.94"/>
        <PET time="810.67" position="4.33,-1.75" type="17" value="1.11" speed="8.88"/>
    </conflict>
    <conflict begin="801.80" end="815.50" ego="av552" foe="sumo559">
        <minTTC time="802.80" position="5.25,-2.65" type="11" value="6.00" speed="8.30"/>
        <maxDRAC time="802.90" position="4.33,-1.75" type="10" value="2.37" speed="8.30"/>
        <PET time="810.67" position="4.33,-1.75" type="17" value="1.11" speed="8.30"/>
    </conflict>
    <conflict begin="795.00" end="808.80" ego="av548" foe="sumo547">
        <minTTC time="800.90" position="-4.32,5.25" type="10" value="3.05" speed="4.22"/>
        <maxDRAC time="800.20" position="-5.25,6.15" type="11" value="1.19" speed="5.88"/>
        <PET time="804.06" position="-5.25,6.15" type="17" value="0.32" speed="7.69"/>
    </conflict>
    <conflict begin="800.60" end="816.60" ego="av548" foe="sumo559">
        <minTTC time="802.80" position="-5.25,-0.85" type="11" value="3.23" speed="3.85"/>
        <maxDRAC time="802.90" position="-6.18,-1.75" type="10" value="3.43" speed="3.95"/>
        <PET time="808.79" position="-6.17,-1.75" type="17" value="2.92" speed="8.30"/>
    </conflict>
    <conflict begin="808.60" end="823.70" ego="sumo566" foe="av553">
        <minTTC time="816.90" position="-6.18,-1.75" type="13" value="10.49" speed="0.42"/>
        <maxDRAC time="810.90" position="-6.18,-1.75" type="11" value="3.63" speed="13.06"/>
        <PET time="819.61" position="-6.18,-1.75" type="17" value="1.89" speed="6.39"/>
    </conflict>
    <conflict begin="809.00" end="825.40" ego="sumo563" foe="av561">
        <minTTC time="811.60" position="0.25,3.03" type="10" value="4.71" speed="2.76"/>
        <maxDRAC time="811.80" position="0.25,3.03" type="10" value="0.64" speed="3.24"/>
        <PET time="818.91" position="0.25,3.03" type="17" value="1.41" speed="12.27"/>
    </conflict>
    <conflict begin="801.00" end="811.20" ego="av551" foe="sumo559">
        <minTTC time="809.70" position="-5.25,-0.85" type="13" value="0.53" speed="3.97"/>
        <maxDRAC time="802.90" position="-6.18,-1.75" type="10" value="2.95" speed="8.30"/>
        <PET time="810.16" position="-5.25,-0.85" type="17" value="0.04" speed="7.64"/>
    </conflict>
    <conflict begin="808.60" end="827.50" ego="av553" foe="sumo566">
        <minTTC time="816.90" position="-6.18,-1.75" type="12" value="10.49" speed="1.37"/>
        <maxDRAC time="810.90" position="-6.18,-1.75" type="10" value="3.63" speed="4.70"/>
        <PET time="819.61" position="-6.18,-1.75" type="17" value="1.89" speed="8.30"/>
    </conflict>
    <conflict begin="814.10" end="835.50" ego="av553" foe="sumo571">
        <minTTC time="817.60" position="-5.25,-11.00" type="6" value="2.00" speed="2.15"/>
        <maxDRAC time="816.50" position="-5.25,-11.00" type="6" value="3.15" speed="3.90"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="814.40" end="835.50" ego="sumo571" foe="av553">
        <minTTC time="817.60" position="-5.25,-11.00" type="7" value="2.00" speed="8.89"/>
        <maxDRAC time="816.50" position="-5.25,-11.00" type="7" value="3.15" speed="13.75"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="809.00" end="823.20" ego="av561" foe="sumo563">
        <minTTC time="811.60" position="0.25,3.03" type="11" value="4.71" speed="7.75"/>
        <maxDRAC time="811.80" position="0.25,3.03" type="11" value="0.64" speed="7.43"/>
        <PET time="818.91" position="0.25,3.03" type="17" value="1.41" speed="7.47"/>
    </conflict>
    <conflict begin="812.00" end="838.90" ego="sumo566" foe="av564">
        <minTTC time="821.80" position="11.00,-1.75" type="6" value="1.44" speed="6.96"/>
        <maxDRAC time="821.50" position="11.00,-1.75" type="6" value="2.39" speed="6.74"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="812.00" end="838.90" ego="av564" foe="sumo566">
        <minTTC time="821.80" position="11.00,-1.75" type="7" value="1.44" speed="7.53"/>
        <maxDRAC time="821.50" position="11.00,-1.75" type="7" value="2.39" speed="7.69"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="833.90" end="844.50" ego="sumo582" foe="av577">
        <minTTC time="834.90" position="-6.27,-1.12" type="11" value="2.78" speed="14.14"/>
        <maxDRAC time="836.10" position="-6.27,-1.12" type="11" value="3.30" speed="12.84"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="833.90" end="847.50" ego="sumo582" foe="av578">
        <minTTC time="835.90" position="-5.25,0.18" type="10" value="4.36" speed="13.70"/>
        <maxDRAC time="836.00" position="-6.27,-1.12" type="11" value="3.40" speed="13.25"/>
        <PET time="843.28" position="-6.27,-1.12" type="17" value="1.46" speed="6.56"/>
    </conflict>
    <conflict begin="833.90" end="848.20" ego="av577" foe="sumo582">
        <minTTC time="834.90" position="-6.27,-1.12" type="10" value="2.78" speed="8.27"/>
        <maxDRAC time="836.10" position="-6.27,-1.12" type="10" value="3.30" speed="3.65"/>
        <PET time="843.28" position="-6.27,-1.12" type="17" value="4.37" speed="8.30"/>
    </conflict>
    <conflict begin="833.90" end="848.20" ego="av578" foe="sumo582">
        <minTTC time="835.90" position="-5.25,0.18" type="11" value="4.36" speed="7.95"/>
        <maxDRAC time="836.00" position="-6.27,-1.12" type="10" value="3.40" speed="8.08"/>
        <PET time="843.28" position="-6.27,-1.12" type="17" value="1.46" speed="8.30"/>
    </conflict>
    <conflict begin="842.10" end="848.20" ego="av579" foe="sumo587">
        <minTTC time="843.70" position="1.75,-3.62" type="12" value="2.34" speed="7.47"/>
        <maxDRAC time="843.70" position="1.75,-3.62" type="12" value="3.10" speed="7.47"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="833.90" end="848.20" ego="sumo580" foe="sumo582">
        <minTTC time="835.40" position="-3.65,-0.10" type="10" value="2.47" speed="14.29"/>
        <maxDRAC time="835.80" position="-1.75,3.60" type="11" value="3.12" speed="12.56"/>
        <PET time="843.88" position="-3.65,-0.10" type="17" value="1.66" speed="13.00"/>
    </conflict>
    <conflict begin="833.90" end="848.20" ego="sumo582" foe="sumo580">
        <minTTC time="835.40" position="-3.65,-0.10" type="11" value="2.47" speed="14.22"/>
        <maxDRAC time="835.80" position="-1.75,3.60" type="10" value="3.12" speed="14.07"/>
        <PET time="843.88" position="-3.65,-0.10" type="17" value="1.66" speed="7.42"/>
    </conflict>
    <conflict begin="842.10" end="848.20" ego="sumo587" foe="av579">
        <minTTC time="843.70" position="1.75,-3.62" type="13" value="2.34" speed="14.52"/>
        <maxDRAC time="843.70" position="1.75,-3.62" type="13" value="3.10" speed="14.52"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
</SSMLog>
