<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-20T01:06:37.730126+00:00 by Eclipse SUMO libsumo 1.28.0
<libsumoConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/libsumoConfiguration.xsd">

    <input>
        <net-file value="/work/main/networks/roundabout.net.xml"/>
        <route-files value="/work/main/routes/roundabout.rou.xml,/tmp/mach3-sumo-qwl_4ot3/roundabout.background.rou.xml"/>
    </input>

    <output>
        <queue-output value="/work/main/evaluation/compare/roundabout/mach3/sumo/seed2.queue.xml"/>
        <queue-output.aggregation value="60"/>
        <queue-output.percentile value="95"/>
        <tripinfo-output value="/work/main/evaluation/compare/roundabout/mach3/sumo/seed2.tripinfo.xml"/>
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
        <device.ssm.file value="/work/main/evaluation/compare/roundabout/mach3/sumo/seed2.ssm.xml"/>
    </ssm_device>

    <random_number>
        <seed value="2"/>
    </random_number>

</libsumoConfiguration>
-->

<queue-export xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/queue_file.xsd">
    <interval begin="0.00" end="60.00">
        <edge id=":E_ring_0" samples="1" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="6.03" medianQueueLengthInMeters="6.03" percentileQueueLengthInMeters="6.03"/>
        <edge id=":S_ring_2" samples="2" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="7.00" medianQueueLengthInMeters="6.99" percentileQueueLengthInMeters="7.00"/>
        <edge id="E_in" samples="227" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="13.99" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="13.06"/>
        <edge id="N_in" samples="238" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.26" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.10"/>
        <edge id="S_in" samples="342" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="103.02" medianQueueLengthInMeters="14.75" percentileQueueLengthInMeters="74.79"/>
        <edge id="W_in" samples="120" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="13.92" medianQueueLengthInMeters="12.60" percentileQueueLengthInMeters="13.34"/>
        <edge id="ring_SE" samples="36" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="14.71" medianQueueLengthInMeters="5.88" percentileQueueLengthInMeters="14.61"/>
        <edge id="ring_WS" samples="20" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.10" medianQueueLengthInMeters="5.00" percentileQueueLengthInMeters="5.03"/>
    </interval>
    <interval begin="60.00" end="120.00">
        <edge id=":E_ring_2" samples="6" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="10.83" medianQueueLengthInMeters="10.66" percentileQueueLengthInMeters="10.81"/>
        <edge id=":E_ring_4" samples="14" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.57" medianQueueLengthInMeters="18.96" percentileQueueLengthInMeters="19.51"/>
        <edge id=":N_ring_4" samples="27" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.72" medianQueueLengthInMeters="18.89" percentileQueueLengthInMeters="20.56"/>
        <edge id=":S_ring_0" samples="22" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="8.27" medianQueueLengthInMeters="7.52" percentileQueueLengthInMeters="8.20"/>
        <edge id=":S_ring_2" samples="12" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.74" medianQueueLengthInMeters="11.32" percentileQueueLengthInMeters="11.70"/>
        <edge id=":S_ring_4" samples="38" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.51" medianQueueLengthInMeters="16.15" percentileQueueLengthInMeters="18.85"/>
        <edge id=":W_ring_0" samples="15" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.21" medianQueueLengthInMeters="7.67" percentileQueueLengthInMeters="9.04"/>
        <edge id=":W_ring_4" samples="1" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="10.97" medianQueueLengthInMeters="10.97" percentileQueueLengthInMeters="10.97"/>
        <edge id="E_in" samples="467" maxQueueLengthInVehicles="4.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="42.06" medianQueueLengthInMeters="15.20" percentileQueueLengthInMeters="38.88"/>
        <edge id="N_in" samples="813" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="37.93" medianQueueLengthInMeters="12.60" percentileQueueLengthInMeters="26.99"/>
        <edge id="S_in" samples="574" maxQueueLengthInVehicles="7.00" medianQueueLengthInVehicles="3.00" percentileQueueLengthInVehicles="6.00" maxQueueLengthInMeters="96.96" medianQueueLengthInMeters="46.36" percentileQueueLengthInMeters="84.94"/>
        <edge id="W_in" samples="388" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="26.95" medianQueueLengthInMeters="12.60" percentileQueueLengthInMeters="20.03"/>
        <edge id="ring_NW" samples="8" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="9.77" medianQueueLengthInMeters="9.52" percentileQueueLengthInMeters="9.74"/>
        <edge id="ring_SE" samples="702" maxQueueLengthInVehicles="4.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="4.00" maxQueueLengthInMeters="34.05" medianQueueLengthInMeters="15.57" percentileQueueLengthInMeters="31.01"/>
        <edge id="ring_WS" samples="6" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="9.48" medianQueueLengthInMeters="9.22" percentileQueueLengthInMeters="9.46"/>
    </interval>
    <interval begin="120.00" end="180.00">
        <edge id=":E_ring_0" samples="12" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.07" medianQueueLengthInMeters="9.90" percentileQueueLengthInMeters="10.99"/>
        <edge id=":E_ring_2" samples="41" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.29" medianQueueLengthInMeters="8.00" percentileQueueLengthInMeters="11.03"/>
        <edge id=":E_ring_4" samples="2" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="18.54" medianQueueLengthInMeters="18.47" percentileQueueLengthInMeters="18.53"/>
        <edge id=":N_ring_2" samples="1" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="8.18" medianQueueLengthInMeters="8.18" percentileQueueLengthInMeters="8.18"/>
        <edge id=":N_ring_4" samples="24" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="17.66" medianQueueLengthInMeters="16.45" percentileQueueLengthInMeters="17.55"/>
        <edge id=":S_ring_0" samples="31" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.20" medianQueueLengthInMeters="10.19" percentileQueueLengthInMeters="11.08"/>
        <edge id=":S_ring_2" samples="25" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="9.79" medianQueueLengthInMeters="9.00" percentileQueueLengthInMeters="9.78"/>
        <edge id=":S_ring_4" samples="8" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="18.73" medianQueueLengthInMeters="10.28" percentileQueueLengthInMeters="18.70"/>
        <edge id=":W_ring_2" samples="12" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.86" medianQueueLengthInMeters="19.29" percentileQueueLengthInMeters="19.80"/>
        <edge id=":W_ring_4" samples="3" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.22" medianQueueLengthInMeters="11.08" percentileQueueLengthInMeters="11.20"/>
        <edge id="E_in" samples="534" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="23.83" medianQueueLengthInMeters="12.60" percentileQueueLengthInMeters="15.99"/>
        <edge id="N_in" samples="436" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="43.19" medianQueueLengthInMeters="12.60" percentileQueueLengthInMeters="30.35"/>
        <edge id="S_in" samples="941" maxQueueLengthInVehicles="11.00" medianQueueLengthInVehicles="6.00" percentileQueueLengthInVehicles="10.00" maxQueueLengthInMeters="109.77" medianQueueLengthInMeters="86.51" percentileQueueLengthInMeters="108.00"/>
        <edge id="W_in" samples="453" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="25.86" medianQueueLengthInMeters="12.74" percentileQueueLengthInMeters="23.53"/>
        <edge id="ring_NW" samples="42" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.12" medianQueueLengthInMeters="5.00" percentileQueueLengthInMeters="5.00"/>
        <edge id="ring_SE" samples="328" maxQueueLengthInVehicles="4.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="31.48" medianQueueLengthInMeters="19.64" percentileQueueLengthInMeters="30.95"/>
        <edge id="ring_WS" samples="8" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="24.79" medianQueueLengthInMeters="7.01" percentileQueueLengthInMeters="24.75"/>
    </interval>
    <interval begin="180.00" end="240.00">
        <edge id=":E_ring_4" samples="53" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.32" medianQueueLengthInMeters="18.12" percentileQueueLengthInMeters="20.19"/>
        <edge id=":W_ring_0" samples="6" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="7.01" medianQueueLengthInMeters="7.00" percentileQueueLengthInMeters="7.00"/>
        <edge id=":W_ring_2" samples="6" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="17.59" medianQueueLengthInMeters="16.84" percentileQueueLengthInMeters="17.56"/>
        <edge id="E_in" samples="1200" maxQueueLengthInVehicles="11.00" medianQueueLengthInVehicles="4.00" percentileQueueLengthInVehicles="11.00" maxQueueLengthInMeters="95.17" medianQueueLengthInMeters="31.84" percentileQueueLengthInMeters="91.76"/>
        <edge id="N_in" samples="56" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="38.34" medianQueueLengthInMeters="7.61" percentileQueueLengthInMeters="38.23"/>
        <edge id="S_in" samples="458" maxQueueLengthInVehicles="7.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="5.00" maxQueueLengthInMeters="109.27" medianQueueLengthInMeters="83.30" percentileQueueLengthInMeters="107.51"/>
        <edge id="W_in" samples="1177" maxQueueLengthInVehicles="8.00" medianQueueLengthInVehicles="4.00" percentileQueueLengthInVehicles="7.00" maxQueueLengthInMeters="68.59" medianQueueLengthInMeters="27.60" percentileQueueLengthInMeters="66.64"/>
        <edge id="ring_NW" samples="16" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="9.18" medianQueueLengthInMeters="6.96" percentileQueueLengthInMeters="9.12"/>
        <edge id="ring_SE" samples="17" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="18.46" medianQueueLengthInMeters="16.39" percentileQueueLengthInMeters="18.40"/>
        <edge id="ring_WS" samples="7" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.09" medianQueueLengthInMeters="5.00" percentileQueueLengthInMeters="5.07"/>
    </interval>
    <interval begin="240.00" end="300.00">
        <edge id=":S_ring_0" samples="44" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.22" medianQueueLengthInMeters="10.24" percentileQueueLengthInMeters="11.01"/>
        <edge id=":S_ring_2" samples="25" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="10.57" medianQueueLengthInMeters="9.29" percentileQueueLengthInMeters="10.07"/>
        <edge id=":S_ring_4" samples="29" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.15" medianQueueLengthInMeters="8.19" percentileQueueLengthInMeters="19.14"/>
        <edge id=":W_ring_0" samples="8" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="6.17" medianQueueLengthInMeters="5.99" percentileQueueLengthInMeters="6.15"/>
        <edge id=":W_ring_4" samples="19" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="7.72" medianQueueLengthInMeters="6.83" percentileQueueLengthInMeters="7.60"/>
        <edge id="E_in" samples="1181" maxQueueLengthInVehicles="12.00" medianQueueLengthInVehicles="8.00" percentileQueueLengthInVehicles="12.00" maxQueueLengthInMeters="109.25" medianQueueLengthInMeters="59.12" percentileQueueLengthInMeters="106.55"/>
        <edge id="N_in" samples="142" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="37.78" medianQueueLengthInMeters="15.03" percentileQueueLengthInMeters="25.14"/>
        <edge id="S_in" samples="715" maxQueueLengthInVehicles="11.00" medianQueueLengthInVehicles="6.00" percentileQueueLengthInVehicles="11.00" maxQueueLengthInMeters="105.77" medianQueueLengthInMeters="68.82" percentileQueueLengthInMeters="103.38"/>
        <edge id="W_in" samples="327" maxQueueLengthInVehicles="7.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="6.00" maxQueueLengthInMeters="65.93" medianQueueLengthInMeters="42.47" percentileQueueLengthInMeters="65.77"/>
        <edge id="ring_SE" samples="474" maxQueueLengthInVehicles="4.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="4.00" maxQueueLengthInMeters="34.24" medianQueueLengthInMeters="21.47" percentileQueueLengthInMeters="34.12"/>
        <edge id="ring_WS" samples="158" maxQueueLengthInVehicles="4.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="33.76" medianQueueLengthInMeters="15.81" percentileQueueLengthInMeters="29.17"/>
    </interval>
    <interval begin="300.00" end="360.00">
        <edge id=":E_ring_2" samples="11" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="8.27" medianQueueLengthInMeters="6.04" percentileQueueLengthInMeters="8.22"/>
        <edge id=":E_ring_4" samples="37" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="18.22" medianQueueLengthInMeters="17.09" percentileQueueLengthInMeters="18.01"/>
        <edge id=":N_ring_0" samples="5" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.31" medianQueueLengthInMeters="11.15" percentileQueueLengthInMeters="11.29"/>
        <edge id=":S_ring_4" samples="26" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.32" medianQueueLengthInMeters="17.93" percentileQueueLengthInMeters="19.16"/>
        <edge id=":W_ring_2" samples="10" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="15.74" medianQueueLengthInMeters="15.52" percentileQueueLengthInMeters="15.70"/>
        <edge id=":W_ring_4" samples="2" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.30" medianQueueLengthInMeters="11.19" percentileQueueLengthInMeters="11.29"/>
        <edge id="E_in" samples="529" maxQueueLengthInVehicles="10.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="9.60" maxQueueLengthInMeters="98.95" medianQueueLengthInMeters="22.54" percentileQueueLengthInMeters="73.41"/>
        <edge id="N_in" samples="117" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="14.04" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="13.43"/>
        <edge id="S_in" samples="1061" maxQueueLengthInVehicles="12.00" medianQueueLengthInVehicles="3.00" percentileQueueLengthInVehicles="12.00" maxQueueLengthInMeters="109.78" medianQueueLengthInMeters="88.68" percentileQueueLengthInMeters="108.89"/>
        <edge id="W_in" samples="462" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="13.99" medianQueueLengthInMeters="7.69" percentileQueueLengthInMeters="12.73"/>
        <edge id="ring_EN" samples="1" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.14" medianQueueLengthInMeters="5.14" percentileQueueLengthInMeters="5.14"/>
        <edge id="ring_NW" samples="74" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="13.84" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="13.45"/>
        <edge id="ring_WS" samples="16" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="9.95" medianQueueLengthInMeters="9.53" percentileQueueLengthInMeters="9.86"/>
    </interval>
    <interval begin="360.00" end="394.90">
        <edge id=":E_ring_2" samples="5" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="6.44" medianQueueLengthInMeters="6.26" percentileQueueLengthInMeters="6.42"/>
        <edge id="E_in" samples="353" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="13.97" medianQueueLengthInMeters="5.12" percentileQueueLengthInMeters="12.84"/>
        <edge id="S_in" samples="30" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="85.51" medianQueueLengthInMeters="76.90" percentileQueueLengthInMeters="80.81"/>
        <edge id="W_in" samples="109" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="13.93" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="13.38"/>
        <edge id="ring_SE" samples="15" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.19" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.15"/>
    </interval>
</queue-export>
