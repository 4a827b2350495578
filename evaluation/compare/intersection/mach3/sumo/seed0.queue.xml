<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-20T01:02:27.381581+00:00 by Eclipse SUMO libsumo 1.28.0
<libsumoConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/libsumoConfiguration.xsd">

    <input>
        <net-file value="/work/main/networks/intersection.net.xml"/>
        <route-files value="/work/main/routes/intersection.rou.xml,/tmp/mach3-sumo-fae6v55q/intersection.background.rou.xml"/>
    </input>

    <output>
        <queue-output value="/work/main/evaluation/compare/intersection/mach3/sumo/seed0.queue.xml"/>
        <queue-output.aggregation value="60"/>
        <queue-output.percentile value="95"/>
        <tripinfo-output value="/work/main/evaluation/compare/intersection/mach3/sumo/seed0.tripinfo.xml"/>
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
        <device.ssm.file value="/work/main/evaluation/compare/intersection/mach3/sumo/seed0.ssm.xml"/>
    </ssm_device>

    <random_number>
        <seed value="0"/>
    </random_number>

</libsumoConfiguration>
-->

<queue-export xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/queue_file.xsd">
    <interval begin="0.00" end="60.00">
        <edge id=":C_0" samples="43" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.44" medianQueueLengthInMeters="10.94" percentileQueueLengthInMeters="11.33"/>
        <edge id=":C_1" samples="127" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.72" medianQueueLengthInMeters="16.20" percentileQueueLengthInMeters="18.96"/>
        <edge id=":C_5" samples="83" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="18.38" medianQueueLengthInMeters="17.19" percentileQueueLengthInMeters="18.28"/>
        <edge id=":C_7" samples="228" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="18.69" medianQueueLengthInMeters="16.11" percentileQueueLengthInMeters="17.18"/>
        <edge id=":C_8" samples="33" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="10.94" medianQueueLengthInMeters="9.37" percentileQueueLengthInMeters="10.65"/>
        <edge id=":C_11" samples="210" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.41" medianQueueLengthInMeters="13.04" percentileQueueLengthInMeters="19.00"/>
        <edge id=":C_12" samples="13" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="7.37" medianQueueLengthInMeters="6.57" percentileQueueLengthInMeters="7.37"/>
        <edge id=":C_13" samples="47" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.98" medianQueueLengthInMeters="16.97" percentileQueueLengthInMeters="17.13"/>
        <edge id=":C_15" samples="24" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.26" medianQueueLengthInMeters="14.21" percentileQueueLengthInMeters="19.11"/>
        <edge id="E_in" samples="297" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="50.77" medianQueueLengthInMeters="8.67" percentileQueueLengthInMeters="30.93"/>
        <edge id="N_in" samples="470" maxQueueLengthInVehicles="4.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="38.36" medianQueueLengthInMeters="13.67" percentileQueueLengthInMeters="29.44"/>
        <edge id="S_in" samples="461" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="50.01" medianQueueLengthInMeters="16.41" percentileQueueLengthInMeters="30.81"/>
        <edge id="W_in" samples="278" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="26.32" medianQueueLengthInMeters="6.59" percentileQueueLengthInMeters="24.07"/>
    </interval>
    <interval begin="60.00" end="120.00">
        <edge id=":C_3" samples="41" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="16.78" medianQueueLengthInMeters="15.43" percentileQueueLengthInMeters="16.76"/>
        <edge id=":C_4" samples="20" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.38" medianQueueLengthInMeters="11.25" percentileQueueLengthInMeters="11.34"/>
        <edge id=":C_7" samples="51" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="18.80" medianQueueLengthInMeters="15.48" percentileQueueLengthInMeters="16.96"/>
        <edge id=":C_8" samples="17" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="7.37" medianQueueLengthInMeters="6.85" percentileQueueLengthInMeters="7.37"/>
        <edge id=":C_9" samples="64" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.52" medianQueueLengthInMeters="20.13" percentileQueueLengthInMeters="20.24"/>
        <edge id=":C_11" samples="17" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="15.16" medianQueueLengthInMeters="9.30" percentileQueueLengthInMeters="15.10"/>
        <edge id=":C_13" samples="8" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="17.43" medianQueueLengthInMeters="17.19" percentileQueueLengthInMeters="17.40"/>
        <edge id=":C_15" samples="9" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.94" medianQueueLengthInMeters="19.43" percentileQueueLengthInMeters="19.89"/>
        <edge id="E_in" samples="358" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="15.37" medianQueueLengthInMeters="5.40" percentileQueueLengthInMeters="13.44"/>
        <edge id="N_in" samples="806" maxQueueLengthInVehicles="7.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="5.00" maxQueueLengthInMeters="77.53" medianQueueLengthInMeters="26.05" percentileQueueLengthInMeters="68.69"/>
        <edge id="S_in" samples="935" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="26.11" medianQueueLengthInMeters="14.22" percentileQueueLengthInMeters="23.50"/>
        <edge id="W_in" samples="727" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="33.68" medianQueueLengthInMeters="20.21" percentileQueueLengthInMeters="25.79"/>
    </interval>
    <interval begin="120.00" end="180.00">
        <edge id=":C_0" samples="5" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.48" medianQueueLengthInMeters="11.30" percentileQueueLengthInMeters="11.46"/>
        <edge id=":C_1" samples="319" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.97" medianQueueLengthInMeters="14.58" percentileQueueLengthInMeters="19.52"/>
        <edge id=":C_5" samples="46" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="13.94" medianQueueLengthInMeters="13.75" percentileQueueLengthInMeters="13.84"/>
        <edge id=":C_7" samples="57" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.44" medianQueueLengthInMeters="19.43" percentileQueueLengthInMeters="20.26"/>
        <edge id=":C_8" samples="12" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="8.58" medianQueueLengthInMeters="8.42" percentileQueueLengthInMeters="8.58"/>
        <edge id=":C_9" samples="59" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.97" medianQueueLengthInMeters="18.20" percentileQueueLengthInMeters="20.59"/>
        <edge id=":C_11" samples="304" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.40" medianQueueLengthInMeters="15.50" percentileQueueLengthInMeters="18.86"/>
        <edge id=":C_13" samples="284" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.64" medianQueueLengthInMeters="18.95" percentileQueueLengthInMeters="18.96"/>
        <edge id="E_in" samples="495" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="18.15" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="13.01"/>
        <edge id="N_in" samples="800" maxQueueLengthInVehicles="4.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="50.50" medianQueueLengthInMeters="15.85" percentileQueueLengthInMeters="33.15"/>
        <edge id="S_in" samples="676" maxQueueLengthInVehicles="4.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="4.00" maxQueueLengthInMeters="44.89" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="41.62"/>
        <edge id="W_in" samples="896" maxQueueLengthInVehicles="5.00" medianQueueLengthInVehicles="3.00" percentileQueueLengthInVehicles="4.00" maxQueueLengthInMeters="57.15" medianQueueLengthInMeters="36.28" percentileQueueLengthInMeters="50.86"/>
    </interval>
    <interval begin="180.00" end="240.00">
        <edge id=":C_1" samples="389" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.77" medianQueueLengthInMeters="14.56" percentileQueueLengthInMeters="17.50"/>
        <edge id=":C_7" samples="596" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="18.69" medianQueueLengthInMeters="17.86" percentileQueueLengthInMeters="18.26"/>
        <edge id=":C_9" samples="600" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="18.20" medianQueueLengthInMeters="18.19" percentileQueueLengthInMeters="18.20"/>
        <edge id=":C_11" samples="555" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="15.35" medianQueueLengthInMeters="15.34" percentileQueueLengthInMeters="15.35"/>
        <edge id=":C_13" samples="536" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="21.43" medianQueueLengthInMeters="18.92" percentileQueueLengthInMeters="19.54"/>
        <edge id=":C_15" samples="7" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.35" medianQueueLengthInMeters="19.94" percentileQueueLengthInMeters="20.31"/>
        <edge id="E_in" samples="1170" maxQueueLengthInVehicles="7.00" medianQueueLengthInVehicles="4.00" percentileQueueLengthInVehicles="7.00" maxQueueLengthInMeters="77.47" medianQueueLengthInMeters="32.75" percentileQueueLengthInMeters="65.48"/>
        <edge id="N_in" samples="1200" maxQueueLengthInVehicles="6.00" medianQueueLengthInVehicles="4.00" percentileQueueLengthInVehicles="6.00" maxQueueLengthInMeters="46.39" medianQueueLengthInMeters="30.40" percentileQueueLengthInMeters="42.38"/>
        <edge id="S_in" samples="1200" maxQueueLengthInVehicles="11.00" medianQueueLengthInVehicles="5.00" percentileQueueLengthInVehicles="8.00" maxQueueLengthInMeters="108.71" medianQueueLengthInMeters="37.85" percentileQueueLengthInMeters="73.76"/>
        <edge id="W_in" samples="1200" maxQueueLengthInVehicles="7.00" medianQueueLengthInVehicles="5.00" percentileQueueLengthInVehicles="7.00" maxQueueLengthInMeters="69.49" medianQueueLengthInMeters="51.46" percentileQueueLengthInMeters="64.82"/>
    </interval>
    <interval begin="240.00" end="300.00">
        <edge id=":C_0" samples="11" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.34" medianQueueLengthInMeters="10.94" percentileQueueLengthInMeters="11.31"/>
        <edge id=":C_1" samples="121" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.51" medianQueueLengthInMeters="18.90" percentileQueueLengthInMeters="19.07"/>
        <edge id=":C_4" samples="14" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="6.87" medianQueueLengthInMeters="6.26" percentileQueueLengthInMeters="6.83"/>
        <edge id=":C_5" samples="54" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="15.08" medianQueueLengthInMeters="15.00" percentileQueueLengthInMeters="15.00"/>
        <edge id=":C_7" samples="130" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="12.74" medianQueueLengthInMeters="11.96" percentileQueueLengthInMeters="12.57"/>
        <edge id=":C_8" samples="5" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.93" medianQueueLengthInMeters="11.77" percentileQueueLengthInMeters="11.91"/>
        <edge id=":C_9" samples="36" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="18.19" medianQueueLengthInMeters="17.18" percentileQueueLengthInMeters="18.19"/>
        <edge id=":C_13" samples="357" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="21.50" medianQueueLengthInMeters="19.54" percentileQueueLengthInMeters="21.06"/>
        <edge id="E_in" samples="1056" maxQueueLengthInVehicles="8.00" medianQueueLengthInVehicles="5.00" percentileQueueLengthInVehicles="8.00" maxQueueLengthInMeters="81.65" medianQueueLengthInMeters="53.63" percentileQueueLengthInMeters="75.80"/>
        <edge id="N_in" samples="1078" maxQueueLengthInVehicles="8.00" medianQueueLengthInVehicles="5.00" percentileQueueLengthInVehicles="7.00" maxQueueLengthInMeters="68.51" medianQueueLengthInMeters="46.14" percentileQueueLengthInMeters="59.40"/>
        <edge id="S_in" samples="1175" maxQueueLengthInVehicles="11.00" medianQueueLengthInVehicles="6.00" percentileQueueLengthInVehicles="10.00" maxQueueLengthInMeters="108.74" medianQueueLengthInMeters="70.36" percentileQueueLengthInMeters="107.28"/>
        <edge id="W_in" samples="1187" maxQueueLengthInVehicles="11.00" medianQueueLengthInVehicles="6.00" percentileQueueLengthInVehicles="10.00" maxQueueLengthInMeters="107.78" medianQueueLengthInMeters="56.63" percentileQueueLengthInMeters="99.71"/>
    </interval>
    <interval begin="300.00" end="360.00">
        <edge id=":C_0" samples="2" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="8.58" medianQueueLengthInMeters="8.51" percentileQueueLengthInMeters="8.57"/>
        <edge id=":C_1" samples="31" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.11" medianQueueLengthInMeters="18.47" percentileQueueLengthInMeters="18.95"/>
        <edge id=":C_5" samples="11" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="16.87" medianQueueLengthInMeters="16.74" percentileQueueLengthInMeters="16.84"/>
        <edge id=":C_7" samples="4" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="13.68" medianQueueLengthInMeters="13.56" percentileQueueLengthInMeters="13.66"/>
        <edge id=":C_8" samples="83" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.46" medianQueueLengthInMeters="6.05" percentileQueueLengthInMeters="11.36"/>
        <edge id=":C_12" samples="18" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="9.93" medianQueueLengthInMeters="9.50" percentileQueueLengthInMeters="9.86"/>
        <edge id=":C_13" samples="51" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="18.28" medianQueueLengthInMeters="16.57" percentileQueueLengthInMeters="18.02"/>
        <edge id="E_in" samples="974" maxQueueLengthInVehicles="6.00" medianQueueLengthInVehicles="4.00" percentileQueueLengthInVehicles="6.00" maxQueueLengthInMeters="73.11" medianQueueLengthInMeters="42.99" percentileQueueLengthInMeters="68.21"/>
        <edge id="N_in" samples="1042" maxQueueLengthInVehicles="5.00" medianQueueLengthInVehicles="4.00" percentileQueueLengthInVehicles="5.00" maxQueueLengthInMeters="54.51" medianQueueLengthInMeters="32.37" percentileQueueLengthInMeters="44.45"/>
        <edge id="S_in" samples="1078" maxQueueLengthInVehicles="11.00" medianQueueLengthInVehicles="7.00" percentileQueueLengthInVehicles="10.00" maxQueueLengthInMeters="109.22" medianQueueLengthInMeters="85.67" percentileQueueLengthInMeters="105.78"/>
        <edge id="W_in" samples="1030" maxQueueLengthInVehicles="8.00" medianQueueLengthInVehicles="4.00" percentileQueueLengthInVehicles="7.00" maxQueueLengthInMeters="104.69" medianQueueLengthInMeters="50.05" percentileQueueLengthInMeters="68.27"/>
    </interval>
    <interval begin="360.00" end="396.90">
        <edge id=":C_15" samples="6" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="15.17" medianQueueLengthInMeters="14.96" percentileQueueLengthInMeters="15.15"/>
        <edge id="E_in" samples="449" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="29.32" medianQueueLengthInMeters="20.10" percentileQueueLengthInMeters="27.52"/>
        <edge id="N_in" samples="326" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="21.26" medianQueueLengthInMeters="12.58" percentileQueueLengthInMeters="20.29"/>
        <edge id="S_in" samples="504" maxQueueLengthInVehicles="8.00" medianQueueLengthInVehicles="3.00" percentileQueueLengthInVehicles="8.00" maxQueueLengthInMeters="85.20" medianQueueLengthInMeters="27.41" percentileQueueLengthInMeters="80.83"/>
        <edge id="W_in" samples="503" maxQueueLengthInVehicles="4.00" medianQueueLengthInVehicles="3.00" percentileQueueLengthInVehicles="4.00" maxQueueLengthInMeters="36.88" medianQueueLengthInMeters="26.83" percentileQueueLengthInMeters="35.66"/>
    </interval>
</queue-export>
