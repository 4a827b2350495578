<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-17T09:41:52.905748+00:00 by Eclipse SUMO libsumo 1.28.0
<libsumoConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/libsumoConfiguration.xsd">

    <input>
        <net-file value="/tmp/wtcmp/networks/intersection.net.xml"/>
        <route-files value="/tmp/wtcmp/routes/intersection.rou.xml,/tmp/mach3-sumo-7w2ca2oa/intersection.background.rou.xml"/>
    </input>

    <output>
        <queue-output value="/tmp/wtcmp/evaluation/compare/intersection/yield/sumo/seed3.queue.xml"/>
        <queue-output.aggregation value="60"/>
        <queue-output.percentile value="95"/>
        <tripinfo-output value="/tmp/wtcmp/evaluation/compare/intersection/yield/sumo/seed3.tripinfo.xml"/>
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
        <device.ssm.file value="/tmp/wtcmp/evaluation/compare/intersection/yield/sumo/seed3.ssm.xml"/>
    </ssm_device>

    <random_number>
        <seed value="3"/>
    </random_number>

</libsumoConfiguration>
-->

<queue-export xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/queue_file.xsd">
    <interval begin="0.00" end="60.00">
        <edge id="E_in" samples="179" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="24.71" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="23.84"/>
        <edge id="N_in" samples="241" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="56.02" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="55.86"/>
        <edge id="S_in" samples="235" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="16.18" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="15.07"/>
        <edge id="W_in" samples="120" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="18.81" medianQueueLengthInMeters="9.96" percentileQueueLengthInMeters="18.22"/>
    </interval>
    <interval begin="60.00" end="120.00">
        <edge id=":C_1" samples="86" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.32" medianQueueLengthInMeters="11.25" percentileQueueLengthInMeters="11.25"/>
        <edge id=":C_4" samples="11" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="9.19" medianQueueLengthInMeters="9.05" percentileQueueLengthInMeters="9.16"/>
        <edge id=":C_11" samples="106" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.42" medianQueueLengthInMeters="13.39" percentileQueueLengthInMeters="19.24"/>
        <edge id=":C_15" samples="8" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="13.93" medianQueueLengthInMeters="13.78" percentileQueueLengthInMeters="13.90"/>
        <edge id="E_in" samples="135" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="36.00" medianQueueLengthInMeters="5.22" percentileQueueLengthInMeters="35.54"/>
        <edge id="N_in" samples="334" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="24.14" medianQueueLengthInMeters="7.50" percentileQueueLengthInMeters="23.30"/>
        <edge id="S_in" samples="291" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="99.18" medianQueueLengthInMeters="37.28" percentileQueueLengthInMeters="99.02"/>
        <edge id="W_in" samples="316" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="51.36" medianQueueLengthInMeters="17.46" percentileQueueLengthInMeters="42.58"/>
    </interval>
    <interval begin="120.00" end="180.00">
        <edge id=":C_1" samples="600" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.25" medianQueueLengthInMeters="11.25" percentileQueueLengthInMeters="11.25"/>
        <edge id=":C_11" samples="600" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="13.39" medianQueueLengthInMeters="13.39" percentileQueueLengthInMeters="13.39"/>
        <edge id="E_in" samples="1148" maxQueueLengthInVehicles="6.00" medianQueueLengthInVehicles="3.00" percentileQueueLengthInVehicles="6.00" maxQueueLengthInMeters="56.02" medianQueueLengthInMeters="20.58" percentileQueueLengthInMeters="54.42"/>
        <edge id="N_in" samples="1178" maxQueueLengthInVehicles="5.00" medianQueueLengthInVehicles="3.00" percentileQueueLengthInVehicles="5.00" maxQueueLengthInMeters="45.08" medianQueueLengthInMeters="25.25" percentileQueueLengthInMeters="43.07"/>
        <edge id="S_in" samples="772" maxQueueLengthInVehicles="6.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="5.00" maxQueueLengthInMeters="60.79" medianQueueLengthInMeters="18.42" percentileQueueLengthInMeters="46.87"/>
        <edge id="W_in" samples="1155" maxQueueLengthInVehicles="5.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="5.00" maxQueueLengthInMeters="40.64" medianQueueLengthInMeters="14.78" percentileQueueLengthInMeters="37.75"/>
    </interval>
    <interval begin="180.00" end="240.00">
        <edge id=":C_1" samples="113" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.23" medianQueueLengthInMeters="11.25" percentileQueueLengthInMeters="19.21"/>
        <edge id=":C_3" samples="139" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="12.47" medianQueueLengthInMeters="12.26" percentileQueueLengthInMeters="12.26"/>
        <edge id=":C_4" samples="2" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="8.53" medianQueueLengthInMeters="6.51" percentileQueueLengthInMeters="8.33"/>
        <edge id=":C_9" samples="154" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.94" medianQueueLengthInMeters="20.65" percentileQueueLengthInMeters="20.65"/>
        <edge id=":C_11" samples="82" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="13.39" medianQueueLengthInMeters="13.39" percentileQueueLengthInMeters="13.39"/>
        <edge id="E_in" samples="1200" maxQueueLengthInVehicles="10.00" medianQueueLengthInVehicles="6.00" percentileQueueLengthInVehicles="10.00" maxQueueLengthInMeters="108.75" medianQueueLengthInMeters="65.27" percentileQueueLengthInMeters="100.35"/>
        <edge id="N_in" samples="1194" maxQueueLengthInVehicles="9.00" medianQueueLengthInVehicles="5.00" percentileQueueLengthInVehicles="8.00" maxQueueLengthInMeters="90.15" medianQueueLengthInMeters="51.89" percentileQueueLengthInMeters="81.36"/>
        <edge id="S_in" samples="1197" maxQueueLengthInVehicles="9.00" medianQueueLengthInVehicles="6.00" percentileQueueLengthInVehicles="8.00" maxQueueLengthInMeters="108.74" medianQueueLengthInMeters="73.32" percentileQueueLengthInMeters="104.81"/>
        <edge id="W_in" samples="1200" maxQueueLengthInVehicles="10.00" medianQueueLengthInVehicles="6.00" percentileQueueLengthInVehicles="10.00" maxQueueLengthInMeters="99.18" medianQueueLengthInMeters="72.46" percentileQueueLengthInMeters="91.74"/>
    </interval>
    <interval begin="240.00" end="300.00">
        <edge id=":C_0" samples="19" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="9.74" medianQueueLengthInMeters="9.73" percentileQueueLengthInMeters="9.74"/>
        <edge id=":C_1" samples="53" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.06" medianQueueLengthInMeters="13.06" percentileQueueLengthInMeters="19.72"/>
        <edge id=":C_3" samples="1" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.90" medianQueueLengthInMeters="19.90" percentileQueueLengthInMeters="19.90"/>
        <edge id=":C_4" samples="24" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.38" medianQueueLengthInMeters="9.73" percentileQueueLengthInMeters="10.79"/>
        <edge id=":C_8" samples="109" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="7.37" medianQueueLengthInMeters="6.59" percentileQueueLengthInMeters="7.32"/>
        <edge id=":C_13" samples="32" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="18.46" medianQueueLengthInMeters="18.42" percentileQueueLengthInMeters="18.45"/>
        <edge id="E_in" samples="1134" maxQueueLengthInVehicles="8.00" medianQueueLengthInVehicles="5.00" percentileQueueLengthInVehicles="8.00" maxQueueLengthInMeters="97.15" medianQueueLengthInMeters="58.23" percentileQueueLengthInMeters="80.31"/>
        <edge id="N_in" samples="1200" maxQueueLengthInVehicles="9.00" medianQueueLengthInVehicles="6.00" percentileQueueLengthInVehicles="8.00" maxQueueLengthInMeters="105.06" medianQueueLengthInMeters="75.93" percentileQueueLengthInMeters="101.46"/>
        <edge id="S_in" samples="1159" maxQueueLengthInVehicles="9.00" medianQueueLengthInVehicles="6.00" percentileQueueLengthInVehicles="8.00" maxQueueLengthInMeters="108.75" medianQueueLengthInMeters="72.88" percentileQueueLengthInMeters="103.62"/>
        <edge id="W_in" samples="1163" maxQueueLengthInVehicles="9.00" medianQueueLengthInVehicles="5.00" percentileQueueLengthInVehicles="7.00" maxQueueLengthInMeters="100.23" medianQueueLengthInMeters="65.67" percentileQueueLengthInMeters="98.12"/>
    </interval>
    <interval begin="300.00" end="360.00">
        <edge id=":C_4" samples="4" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="7.37" medianQueueLengthInMeters="5.95" percentileQueueLengthInMeters="7.37"/>
        <edge id=":C_15" samples="26" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="18.08" medianQueueLengthInMeters="17.97" percentileQueueLengthInMeters="18.01"/>
        <edge id="E_in" samples="1052" maxQueueLengthInVehicles="8.00" medianQueueLengthInVehicles="3.00" percentileQueueLengthInVehicles="7.00" maxQueueLengthInMeters="67.55" medianQueueLengthInMeters="36.46" percentileQueueLengthInMeters="59.00"/>
        <edge id="N_in" samples="944" maxQueueLengthInVehicles="8.00" medianQueueLengthInVehicles="3.00" percentileQueueLengthInVehicles="7.00" maxQueueLengthInMeters="94.81" medianQueueLengthInMeters="43.07" percentileQueueLengthInMeters="84.53"/>
        <edge id="S_in" samples="1168" maxQueueLengthInVehicles="8.00" medianQueueLengthInVehicles="5.00" percentileQueueLengthInVehicles="7.00" maxQueueLengthInMeters="103.30" medianQueueLengthInMeters="55.16" percentileQueueLengthInMeters="72.31"/>
        <edge id="W_in" samples="1127" maxQueueLengthInVehicles="7.00" medianQueueLengthInVehicles="5.00" percentileQueueLengthInVehicles="7.00" maxQueueLengthInMeters="79.15" medianQueueLengthInMeters="53.43" percentileQueueLengthInMeters="73.76"/>
    </interval>
    <interval begin="360.00" end="390.10">
        <edge id=":C_9" samples="1" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="17.24" medianQueueLengthInMeters="17.24" percentileQueueLengthInMeters="17.24"/>
        <edge id=":C_11" samples="1" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.95" medianQueueLengthInMeters="19.95" percentileQueueLengthInMeters="19.95"/>
        <edge id="E_in" samples="285" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="12.60" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="12.32"/>
        <edge id="N_in" samples="413" maxQueueLengthInVehicles="4.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="4.00" maxQueueLengthInMeters="31.79" medianQueueLengthInMeters="20.67" percentileQueueLengthInMeters="30.74"/>
        <edge id="S_in" samples="412" maxQueueLengthInVehicles="4.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="4.00" maxQueueLengthInMeters="42.64" medianQueueLengthInMeters="19.92" percentileQueueLengthInMeters="37.69"/>
        <edge id="W_in" samples="402" maxQueueLengthInVehicles="4.00" medianQueueLengthInVehicles="3.00" percentileQueueLengthInVehicles="4.00" maxQueueLengthInMeters="37.69" medianQueueLengthInMeters="30.35" percentileQueueLengthInMeters="36.27"/>
    </interval>
</queue-export>
