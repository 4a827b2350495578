<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-17T09:42:12.350549+00:00 by Eclipse SUMO libsumo 1.28.0
<libsumoConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/libsumoConfiguration.xsd">

    <input>
        <net-file value="/tmp/wtcmp/networks/intersection.net.xml"/>
        <route-files value="/tmp/wtcmp/routes/intersection.rou.xml,/tmp/mach3-sumo-2s4o4chd/intersection.background.rou.xml"/>
    </input>

    <output>
        <queue-output value="/tmp/wtcmp/evaluation/compare/intersection/yield/sumo/seed4.queue.xml"/>
        <queue-output.aggregation value="60"/>
        <queue-output.percentile value="95"/>
        <tripinfo-output value="/tmp/wtcmp/evaluation/compare/intersection/yield/sumo/seed4.tripinfo.xml"/>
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
        <device.ssm.file value="/tmp/wtcmp/evaluation/compare/intersection/yield/sumo/seed4.ssm.xml"/>
    </ssm_device>

    <random_number>
        <seed value="4"/>
    </random_number>

</libsumoConfiguration>
-->

<queue-export xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/queue_file.xsd">
    <interval begin="0.00" end="60.00">
        <edge id=":C_12" samples="10" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="6.39" medianQueueLengthInMeters="6.30" percentileQueueLengthInMeters="6.37"/>
        <edge id="E_in" samples="347" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="105.82" medianQueueLengthInMeters="11.87" percentileQueueLengthInMeters="105.66"/>
        <edge id="N_in" samples="302" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="65.98" medianQueueLengthInMeters="8.53" percentileQueueLengthInMeters="65.82"/>
        <edge id="S_in" samples="397" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="16.08" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="13.06"/>
        <edge id="W_in" samples="241" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="13.96" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="13.02"/>
    </interval>
    <interval begin="60.00" end="120.00">
        <edge id=":C_0" samples="42" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="6.16" medianQueueLengthInMeters="5.07" percentileQueueLengthInMeters="6.07"/>
        <edge id=":C_1" samples="24" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="14.45" medianQueueLengthInMeters="11.25" percentileQueueLengthInMeters="14.34"/>
        <edge id=":C_11" samples="13" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="15.31" medianQueueLengthInMeters="15.22" percentileQueueLengthInMeters="15.27"/>
        <edge id="E_in" samples="287" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="105.66" medianQueueLengthInMeters="31.27" percentileQueueLengthInMeters="105.64"/>
        <edge id="N_in" samples="125" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="18.00" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="17.55"/>
        <edge id="S_in" samples="137" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="15.70" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="13.47"/>
        <edge id="W_in" samples="188" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="59.34" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="59.18"/>
    </interval>
    <interval begin="120.00" end="180.00">
        <edge id=":C_1" samples="18" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="18.53" medianQueueLengthInMeters="17.37" percentileQueueLengthInMeters="18.46"/>
        <edge id=":C_3" samples="25" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="9.49" medianQueueLengthInMeters="9.19" percentileQueueLengthInMeters="9.46"/>
        <edge id=":C_5" samples="1" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.58" medianQueueLengthInMeters="19.58" percentileQueueLengthInMeters="19.58"/>
        <edge id=":C_11" samples="11" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="15.31" medianQueueLengthInMeters="15.22" percentileQueueLengthInMeters="15.28"/>
        <edge id=":C_12" samples="20" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.34" medianQueueLengthInMeters="10.32" percentileQueueLengthInMeters="11.26"/>
        <edge id=":C_13" samples="9" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="18.01" medianQueueLengthInMeters="17.55" percentileQueueLengthInMeters="17.96"/>
        <edge id="E_in" samples="421" maxQueueLengthInVehicles="6.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="6.00" maxQueueLengthInMeters="106.91" medianQueueLengthInMeters="44.20" percentileQueueLengthInMeters="106.84"/>
        <edge id="N_in" samples="395" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="42.74" medianQueueLengthInMeters="9.26" percentileQueueLengthInMeters="42.58"/>
        <edge id="S_in" samples="346" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="76.71" medianQueueLengthInMeters="13.11" percentileQueueLengthInMeters="76.56"/>
        <edge id="W_in" samples="450" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="44.55" medianQueueLengthInMeters="9.59" percentileQueueLengthInMeters="21.30"/>
    </interval>
    <interval begin="180.00" end="240.00">
        <edge id=":C_1" samples="39" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="8.81" medianQueueLengthInMeters="7.20" percentileQueueLengthInMeters="8.69"/>
        <edge id=":C_5" samples="20" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.95" medianQueueLengthInMeters="17.87" percentileQueueLengthInMeters="20.87"/>
        <edge id=":C_7" samples="48" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.97" medianQueueLengthInMeters="13.74" percentileQueueLengthInMeters="19.95"/>
        <edge id=":C_8" samples="4" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="6.02" medianQueueLengthInMeters="5.52" percentileQueueLengthInMeters="5.96"/>
        <edge id=":C_9" samples="32" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.95" medianQueueLengthInMeters="20.52" percentileQueueLengthInMeters="20.84"/>
        <edge id=":C_12" samples="2" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="4.61" medianQueueLengthInMeters="4.56" percentileQueueLengthInMeters="4.61"/>
        <edge id="E_in" samples="766" maxQueueLengthInVehicles="5.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="4.00" maxQueueLengthInMeters="109.24" medianQueueLengthInMeters="25.71" percentileQueueLengthInMeters="106.91"/>
        <edge id="N_in" samples="228" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="36.10" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="35.94"/>
        <edge id="S_in" samples="994" maxQueueLengthInVehicles="6.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="5.00" maxQueueLengthInMeters="92.54" medianQueueLengthInMeters="17.22" percentileQueueLengthInMeters="55.05"/>
        <edge id="W_in" samples="496" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="24.42" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="19.43"/>
    </interval>
    <interval begin="240.00" end="300.00">
        <edge id=":C_5" samples="521" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.59" medianQueueLengthInMeters="20.45" percentileQueueLengthInMeters="20.45"/>
        <edge id=":C_8" samples="482" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.89" medianQueueLengthInMeters="9.42" percentileQueueLengthInMeters="9.42"/>
        <edge id=":C_9" samples="27" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.77" medianQueueLengthInMeters="17.24" percentileQueueLengthInMeters="19.77"/>
        <edge id=":C_13" samples="443" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="13.91" medianQueueLengthInMeters="13.76" percentileQueueLengthInMeters="13.76"/>
        <edge id=":C_15" samples="522" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.47" medianQueueLengthInMeters="11.31" percentileQueueLengthInMeters="11.31"/>
        <edge id="E_in" samples="1008" maxQueueLengthInVehicles="11.00" medianQueueLengthInVehicles="4.00" percentileQueueLengthInVehicles="9.00" maxQueueLengthInMeters="103.21" medianQueueLengthInMeters="36.01" percentileQueueLengthInMeters="86.62"/>
        <edge id="N_in" samples="836" maxQueueLengthInVehicles="6.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="6.00" maxQueueLengthInMeters="56.02" medianQueueLengthInMeters="13.95" percentileQueueLengthInMeters="54.42"/>
        <edge id="S_in" samples="1154" maxQueueLengthInVehicles="6.00" medianQueueLengthInVehicles="3.00" percentileQueueLengthInVehicles="5.00" maxQueueLengthInMeters="57.70" medianQueueLengthInMeters="20.21" percentileQueueLengthInMeters="45.90"/>
        <edge id="W_in" samples="732" maxQueueLengthInVehicles="4.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="4.00" maxQueueLengthInMeters="39.32" medianQueueLengthInMeters="23.23" percentileQueueLengthInMeters="33.31"/>
    </interval>
    <interval begin="300.00" end="360.00">
        <edge id=":C_5" samples="297" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.45" medianQueueLengthInMeters="20.45" percentileQueueLengthInMeters="20.45"/>
        <edge id=":C_8" samples="18" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.47" medianQueueLengthInMeters="10.30" percentileQueueLengthInMeters="11.42"/>
        <edge id=":C_12" samples="27" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.02" medianQueueLengthInMeters="8.82" percentileQueueLengthInMeters="11.01"/>
        <edge id=":C_13" samples="22" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="17.45" medianQueueLengthInMeters="17.24" percentileQueueLengthInMeters="17.39"/>
        <edge id=":C_15" samples="249" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.31" medianQueueLengthInMeters="11.31" percentileQueueLengthInMeters="11.31"/>
        <edge id="E_in" samples="1155" maxQueueLengthInVehicles="11.00" medianQueueLengthInVehicles="7.00" percentileQueueLengthInVehicles="10.00" maxQueueLengthInMeters="109.24" medianQueueLengthInMeters="94.56" percentileQueueLengthInMeters="107.94"/>
        <edge id="N_in" samples="1191" maxQueueLengthInVehicles="10.00" medianQueueLengthInVehicles="5.00" percentileQueueLengthInVehicles="9.00" maxQueueLengthInMeters="91.54" medianQueueLengthInMeters="37.36" percentileQueueLengthInMeters="89.94"/>
        <edge id="S_in" samples="1034" maxQueueLengthInVehicles="6.00" medianQueueLengthInVehicles="4.00" percentileQueueLengthInVehicles="5.00" maxQueueLengthInMeters="53.12" medianQueueLengthInMeters="29.39" percentileQueueLengthInMeters="52.68"/>
        <edge id="W_in" samples="1092" maxQueueLengthInVehicles="6.00" medianQueueLengthInVehicles="4.00" percentileQueueLengthInVehicles="6.00" maxQueueLengthInMeters="56.67" medianQueueLengthInMeters="40.58" percentileQueueLengthInMeters="50.45"/>
    </interval>
    <interval begin="360.00" end="398.10">
        <edge id=":C_7" samples="280" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="18.78" medianQueueLengthInMeters="17.38" percentileQueueLengthInMeters="17.74"/>
        <edge id=":C_9" samples="105" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="21.43" medianQueueLengthInMeters="19.54" percentileQueueLengthInMeters="20.94"/>
        <edge id="E_in" samples="617" maxQueueLengthInVehicles="9.00" medianQueueLengthInVehicles="3.00" percentileQueueLengthInVehicles="8.00" maxQueueLengthInMeters="105.53" medianQueueLengthInMeters="27.90" percentileQueueLengthInMeters="103.08"/>
        <edge id="N_in" samples="637" maxQueueLengthInVehicles="7.00" medianQueueLengthInVehicles="3.00" percentileQueueLengthInVehicles="7.00" maxQueueLengthInMeters="76.95" medianQueueLengthInMeters="26.62" percentileQueueLengthInMeters="71.17"/>
        <edge id="S_in" samples="487" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="3.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="25.71" medianQueueLengthInMeters="24.22" percentileQueueLengthInMeters="24.40"/>
        <edge id="W_in" samples="671" maxQueueLengthInVehicles="5.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="4.00" maxQueueLengthInMeters="39.56" medianQueueLengthInMeters="12.73" percentileQueueLengthInMeters="37.85"/>
    </interval>
</queue-export>
