<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-17T09:40:45.763940+00:00 by Eclipse SUMO libsumo 1.28.0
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

<queue-export xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/queue_file.xsd">
    <interval begin="0.00" end="60.00">
        <edge id=":C_11" samples="9" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="17.48" medianQueueLengthInMeters="17.25" percentileQueueLengthInMeters="17.45"/>
        <edge id=":C_15" samples="19" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="14.62" medianQueueLengthInMeters="14.45" percentileQueueLengthInMeters="14.55"/>
        <edge id="E_in" samples="425" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="50.45" medianQueueLengthInMeters="14.75" percentileQueueLengthInMeters="45.71"/>
        <edge id="N_in" samples="407" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="98.72" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="89.84"/>
        <edge id="S_in" samples="479" maxQueueLengthInVehicles="4.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="4.00" maxQueueLengthInMeters="70.47" medianQueueLengthInMeters="14.73" percentileQueueLengthInMeters="70.32"/>
        <edge id="W_in" samples="265" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="24.14" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="23.02"/>
    </interval>
    <interval begin="60.00" end="120.00">
        <edge id=":C_0" samples="1" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="6.03" medianQueueLengthInMeters="6.03" percentileQueueLengthInMeters="6.03"/>
        <edge id=":C_1" samples="21" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="17.12" medianQueueLengthInMeters="16.59" percentileQueueLengthInMeters="17.04"/>
        <edge id=":C_5" samples="19" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="17.41" medianQueueLengthInMeters="17.26" percentileQueueLengthInMeters="17.33"/>
        <edge id=":C_15" samples="2" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="14.30" medianQueueLengthInMeters="14.26" percentileQueueLengthInMeters="14.29"/>
        <edge id="E_in" samples="906" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="24.31" medianQueueLengthInMeters="15.22" percentileQueueLengthInMeters="22.81"/>
        <edge id="N_in" samples="843" maxQueueLengthInVehicles="4.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="4.00" maxQueueLengthInMeters="85.90" medianQueueLengthInMeters="21.79" percentileQueueLengthInMeters="35.77"/>
        <edge id="S_in" samples="1153" maxQueueLengthInVehicles="5.00" medianQueueLengthInVehicles="3.00" percentileQueueLengthInVehicles="5.00" maxQueueLengthInMeters="68.73" medianQueueLengthInMeters="32.63" percentileQueueLengthInMeters="59.94"/>
        <edge id="W_in" samples="1142" maxQueueLengthInVehicles="4.00" medianQueueLengthInVehicles="3.00" percentileQueueLengthInVehicles="4.00" maxQueueLengthInMeters="38.93" medianQueueLengthInMeters="22.78" percentileQueueLengthInMeters="32.87"/>
    </interval>
    <interval begin="120.00" end="180.00">
        <edge id=":C_1" samples="11" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="17.94" medianQueueLengthInMeters="17.79" percentileQueueLengthInMeters="17.90"/>
        <edge id=":C_3" samples="32" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.47" medianQueueLengthInMeters="19.94" percentileQueueLengthInMeters="20.41"/>
        <edge id=":C_7" samples="71" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="17.86" medianQueueLengthInMeters="17.64" percentileQueueLengthInMeters="17.68"/>
        <edge id=":C_9" samples="10" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="14.07" medianQueueLengthInMeters="13.75" percentileQueueLengthInMeters="14.03"/>
        <edge id=":C_11" samples="23" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="17.77" medianQueueLengthInMeters="17.70" percentileQueueLengthInMeters="17.72"/>
        <edge id=":C_13" samples="376" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.61" medianQueueLengthInMeters="19.54" percentileQueueLengthInMeters="19.54"/>
        <edge id=":C_15" samples="266" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="16.11" medianQueueLengthInMeters="15.72" percentileQueueLengthInMeters="16.02"/>
        <edge id="E_in" samples="817" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="79.26" medianQueueLengthInMeters="11.50" percentileQueueLengthInMeters="26.42"/>
        <edge id="N_in" samples="920" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="24.94" medianQueueLengthInMeters="15.29" percentileQueueLengthInMeters="23.59"/>
        <edge id="S_in" samples="1035" maxQueueLengthInVehicles="6.00" medianQueueLengthInVehicles="3.00" percentileQueueLengthInVehicles="6.00" maxQueueLengthInMeters="65.98" medianQueueLengthInMeters="29.49" percentileQueueLengthInMeters="61.56"/>
        <edge id="W_in" samples="1170" maxQueueLengthInVehicles="5.00" medianQueueLengthInVehicles="3.00" percentileQueueLengthInVehicles="4.00" maxQueueLengthInMeters="75.94" medianQueueLengthInMeters="30.27" percentileQueueLengthInMeters="50.20"/>
    </interval>
    <interval begin="180.00" end="240.00">
        <edge id=":C_1" samples="27" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.12" medianQueueLengthInMeters="18.98" percentileQueueLengthInMeters="19.03"/>
        <edge id=":C_3" samples="358" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.57" medianQueueLengthInMeters="18.76" percentileQueueLengthInMeters="19.30"/>
        <edge id=":C_5" samples="25" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.71" medianQueueLengthInMeters="18.37" percentileQueueLengthInMeters="19.62"/>
        <edge id=":C_7" samples="353" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="17.64" medianQueueLengthInMeters="17.64" percentileQueueLengthInMeters="17.64"/>
        <edge id=":C_9" samples="10" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.84" medianQueueLengthInMeters="20.55" percentileQueueLengthInMeters="20.80"/>
        <edge id=":C_13" samples="396" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="18.96" medianQueueLengthInMeters="18.96" percentileQueueLengthInMeters="18.96"/>
        <edge id="E_in" samples="1200" maxQueueLengthInVehicles="7.00" medianQueueLengthInVehicles="4.00" percentileQueueLengthInVehicles="7.00" maxQueueLengthInMeters="83.80" medianQueueLengthInMeters="36.49" percentileQueueLengthInMeters="68.75"/>
        <edge id="N_in" samples="1184" maxQueueLengthInVehicles="6.00" medianQueueLengthInVehicles="4.00" percentileQueueLengthInVehicles="5.00" maxQueueLengthInMeters="58.25" medianQueueLengthInMeters="34.25" percentileQueueLengthInMeters="50.90"/>
        <edge id="S_in" samples="1200" maxQueueLengthInVehicles="10.00" medianQueueLengthInVehicles="8.00" percentileQueueLengthInVehicles="8.00" maxQueueLengthInMeters="108.75" medianQueueLengthInMeters="65.56" percentileQueueLengthInMeters="104.54"/>
        <edge id="W_in" samples="1192" maxQueueLengthInVehicles="8.00" medianQueueLengthInVehicles="5.00" percentileQueueLengthInVehicles="8.00" maxQueueLengthInMeters="87.90" medianQueueLengthInMeters="63.46" percentileQueueLengthInMeters="78.93"/>
    </interval>
    <interval begin="240.00" end="300.00">
        <edge id=":C_7" samples="15" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="13.53" medianQueueLengthInMeters="13.04" percentileQueueLengthInMeters="13.34"/>
        <edge id=":C_9" samples="12" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.67" medianQueueLengthInMeters="19.54" percentileQueueLengthInMeters="19.62"/>
        <edge id=":C_12" samples="17" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="7.37" medianQueueLengthInMeters="7.11" percentileQueueLengthInMeters="7.37"/>
        <edge id="E_in" samples="1170" maxQueueLengthInVehicles="8.00" medianQueueLengthInVehicles="4.00" percentileQueueLengthInVehicles="7.00" maxQueueLengthInMeters="106.01" medianQueueLengthInMeters="56.57" percentileQueueLengthInMeters="89.21"/>
        <edge id="N_in" samples="1161" maxQueueLengthInVehicles="7.00" medianQueueLengthInVehicles="4.00" percentileQueueLengthInVehicles="7.00" maxQueueLengthInMeters="102.50" medianQueueLengthInMeters="47.40" percentileQueueLengthInMeters="95.46"/>
        <edge id="S_in" samples="1193" maxQueueLengthInVehicles="11.00" medianQueueLengthInVehicles="7.00" percentileQueueLengthInVehicles="10.00" maxQueueLengthInMeters="108.66" medianQueueLengthInMeters="88.73" percentileQueueLengthInMeters="106.39"/>
        <edge id="W_in" samples="1089" maxQueueLengthInVehicles="7.00" medianQueueLengthInVehicles="4.00" percentileQueueLengthInVehicles="6.00" maxQueueLengthInMeters="93.85" medianQueueLengthInMeters="37.42" percentileQueueLengthInMeters="62.50"/>
    </interval>
    <interval begin="300.00" end="360.00">
        <edge id=":C_0" samples="15" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="9.02" medianQueueLengthInMeters="8.95" percentileQueueLengthInMeters="9.00"/>
        <edge id=":C_1" samples="343" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="15.65" medianQueueLengthInMeters="15.50" percentileQueueLengthInMeters="15.50"/>
        <edge id=":C_5" samples="262" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="18.36" medianQueueLengthInMeters="18.31" percentileQueueLengthInMeters="18.31"/>
        <edge id=":C_7" samples="174" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.75" medianQueueLengthInMeters="16.30" percentileQueueLengthInMeters="18.85"/>
        <edge id=":C_8" samples="85" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.39" medianQueueLengthInMeters="10.56" percentileQueueLengthInMeters="11.33"/>
        <edge id=":C_9" samples="34" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="15.06" medianQueueLengthInMeters="15.00" percentileQueueLengthInMeters="15.00"/>
        <edge id=":C_11" samples="346" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="15.30" medianQueueLengthInMeters="13.22" percentileQueueLengthInMeters="13.22"/>
        <edge id=":C_13" samples="22" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="21.45" medianQueueLengthInMeters="20.90" percentileQueueLengthInMeters="21.33"/>
        <edge id="E_in" samples="992" maxQueueLengthInVehicles="7.00" medianQueueLengthInVehicles="4.00" percentileQueueLengthInVehicles="6.00" maxQueueLengthInMeters="99.08" medianQueueLengthInMeters="40.45" percentileQueueLengthInMeters="74.28"/>
        <edge id="N_in" samples="1120" maxQueueLengthInVehicles="6.00" medianQueueLengthInVehicles="4.00" percentileQueueLengthInVehicles="6.00" maxQueueLengthInMeters="68.75" medianQueueLengthInMeters="35.11" percentileQueueLengthInMeters="51.90"/>
        <edge id="S_in" samples="1176" maxQueueLengthInVehicles="11.00" medianQueueLengthInVehicles="6.00" percentileQueueLengthInVehicles="10.00" maxQueueLengthInMeters="106.27" medianQueueLengthInMeters="93.04" percentileQueueLengthInMeters="102.43"/>
        <edge id="W_in" samples="1164" maxQueueLengthInVehicles="6.00" medianQueueLengthInVehicles="5.00" percentileQueueLengthInVehicles="5.00" maxQueueLengthInMeters="67.18" medianQueueLengthInMeters="40.97" percentileQueueLengthInMeters="60.34"/>
    </interval>
    <interval begin="360.00" end="390.90">
        <edge id=":C_1" samples="33" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="15.50" medianQueueLengthInMeters="15.50" percentileQueueLengthInMeters="15.50"/>
        <edge id=":C_5" samples="48" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="18.31" medianQueueLengthInMeters="18.31" percentileQueueLengthInMeters="18.31"/>
        <edge id=":C_7" samples="21" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.95" medianQueueLengthInMeters="19.89" percentileQueueLengthInMeters="19.93"/>
        <edge id=":C_8" samples="1" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="4.50" medianQueueLengthInMeters="4.50" percentileQueueLengthInMeters="4.50"/>
        <edge id=":C_11" samples="38" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="13.22" medianQueueLengthInMeters="13.22" percentileQueueLengthInMeters="13.22"/>
        <edge id="E_in" samples="507" maxQueueLengthInVehicles="4.00" medianQueueLengthInVehicles="3.00" percentileQueueLengthInVehicles="4.00" maxQueueLengthInMeters="34.32" medianQueueLengthInMeters="20.10" percentileQueueLengthInMeters="31.59"/>
        <edge id="N_in" samples="594" maxQueueLengthInVehicles="6.00" medianQueueLengthInVehicles="4.00" percentileQueueLengthInVehicles="6.00" maxQueueLengthInMeters="43.98" medianQueueLengthInMeters="35.11" percentileQueueLengthInMeters="42.68"/>
        <edge id="S_in" samples="485" maxQueueLengthInVehicles="10.00" medianQueueLengthInVehicles="4.00" percentileQueueLengthInVehicles="9.00" maxQueueLengthInMeters="92.75" medianQueueLengthInMeters="74.21" percentileQueueLengthInMeters="91.26"/>
        <edge id="W_in" samples="474" maxQueueLengthInVehicles="7.00" medianQueueLengthInVehicles="3.00" percentileQueueLengthInVehicles="6.00" maxQueueLengthInMeters="57.39" medianQueueLengthInMeters="38.80" percentileQueueLengthInMeters="49.23"/>
    </interval>
</queue-export>
