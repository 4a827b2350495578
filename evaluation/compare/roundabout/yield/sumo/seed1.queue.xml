<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-20T01:04:45.585605+00:00 by Eclipse SUMO libsumo 1.28.0
<libsumoConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/libsumoConfiguration.xsd">

    <input>
        <net-file value="/work/main/networks/roundabout.net.xml"/>
        <route-files value="/work/main/routes/roundabout.rou.xml,/tmp/mach3-sumo-8o4wk21e/roundabout.background.rou.xml"/>
    </input>

    <output>
        <queue-output value="/work/main/evaluation/compare/roundabout/yield/sumo/seed1.queue.xml"/>
        <queue-output.aggregation value="60"/>
        <queue-output.percentile value="95"/>
        <tripinfo-output value="/work/main/evaluation/compare/roundabout/yield/sumo/seed1.tripinfo.xml"/>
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
        <device.ssm.file value="/work/main/evaluation/compare/roundabout/yield/sumo/seed1.ssm.xml"/>
    </ssm_device>

    <random_number>
        <seed value="1"/>
    </random_number>

</libsumoConfiguration>
-->

<queue-export xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/queue_file.xsd">
    <interval begin="0.00" end="60.00">
        <edge id="E_in" samples="79" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="14.04" medianQueueLengthInMeters="12.63" percentileQueueLengthInMeters="13.59"/>
        <edge id="N_in" samples="43" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.88" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.13"/>
        <edge id="S_in" samples="86" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="13.96" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="13.50"/>
        <edge id="W_in" samples="151" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="29.75" medianQueueLengthInMeters="12.66" percentileQueueLengthInMeters="27.75"/>
        <edge id="ring_NW" samples="15" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="7.45" medianQueueLengthInMeters="6.92" percentileQueueLengthInMeters="7.38"/>
    </interval>
    <interval begin="60.00" end="120.00">
        <edge id=":E_ring_4" samples="27" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="12.89" medianQueueLengthInMeters="12.72" percentileQueueLengthInMeters="12.81"/>
        <edge id="E_in" samples="239" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="29.08" medianQueueLengthInMeters="6.53" percentileQueueLengthInMeters="18.95"/>
        <edge id="N_in" samples="108" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.66" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="19.50"/>
        <edge id="S_in" samples="97" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="15.07" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.11"/>
        <edge id="W_in" samples="55" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="17.58" medianQueueLengthInMeters="12.79" percentileQueueLengthInMeters="17.41"/>
        <edge id="ring_EN" samples="25" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="8.79" medianQueueLengthInMeters="5.12" percentileQueueLengthInMeters="8.68"/>
    </interval>
    <interval begin="120.00" end="180.00">
        <edge id=":E_ring_4" samples="2" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="4.59" medianQueueLengthInMeters="4.56" percentileQueueLengthInMeters="4.59"/>
        <edge id="E_in" samples="501" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="18.42" medianQueueLengthInMeters="5.12" percentileQueueLengthInMeters="16.74"/>
        <edge id="N_in" samples="187" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="14.02" medianQueueLengthInMeters="5.14" percentileQueueLengthInMeters="13.17"/>
        <edge id="S_in" samples="647" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="26.42" medianQueueLengthInMeters="12.60" percentileQueueLengthInMeters="18.95"/>
        <edge id="W_in" samples="416" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="18.48" medianQueueLengthInMeters="9.64" percentileQueueLengthInMeters="13.05"/>
        <edge id="ring_EN" samples="53" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="14.66" medianQueueLengthInMeters="14.23" percentileQueueLengthInMeters="14.60"/>
        <edge id="ring_WS" samples="3" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.12" medianQueueLengthInMeters="5.04" percentileQueueLengthInMeters="5.11"/>
    </interval>
    <interval begin="180.00" end="240.00">
        <edge id=":E_ring_4" samples="13" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.41" medianQueueLengthInMeters="20.40" percentileQueueLengthInMeters="20.41"/>
        <edge id="E_in" samples="280" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="17.89" medianQueueLengthInMeters="5.11" percentileQueueLengthInMeters="15.97"/>
        <edge id="N_in" samples="95" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="13.95" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="13.46"/>
        <edge id="S_in" samples="490" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="30.80" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="12.78"/>
        <edge id="W_in" samples="480" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="44.77" medianQueueLengthInMeters="12.53" percentileQueueLengthInMeters="34.07"/>
        <edge id="ring_NW" samples="8" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="14.69" medianQueueLengthInMeters="14.52" percentileQueueLengthInMeters="14.67"/>
        <edge id="ring_SE" samples="103" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="32.62" medianQueueLengthInMeters="9.50" percentileQueueLengthInMeters="32.29"/>
        <edge id="ring_WS" samples="12" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="14.68" medianQueueLengthInMeters="5.08" percentileQueueLengthInMeters="14.65"/>
    </interval>
    <interval begin="240.00" end="300.00">
        <edge id=":N_ring_4" samples="19" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="17.04" medianQueueLengthInMeters="16.35" percentileQueueLengthInMeters="16.96"/>
        <edge id=":S_ring_0" samples="8" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="6.35" medianQueueLengthInMeters="6.06" percentileQueueLengthInMeters="6.31"/>
        <edge id=":S_ring_4" samples="1" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="13.00" medianQueueLengthInMeters="13.00" percentileQueueLengthInMeters="13.00"/>
        <edge id=":W_ring_0" samples="11" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="9.70" medianQueueLengthInMeters="9.54" percentileQueueLengthInMeters="9.66"/>
        <edge id=":W_ring_2" samples="9" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="7.61" medianQueueLengthInMeters="7.39" percentileQueueLengthInMeters="7.58"/>
        <edge id=":W_ring_4" samples="2" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="6.03" medianQueueLengthInMeters="5.97" percentileQueueLengthInMeters="6.03"/>
        <edge id="E_in" samples="395" maxQueueLengthInVehicles="4.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="40.02" medianQueueLengthInMeters="12.60" percentileQueueLengthInMeters="37.01"/>
        <edge id="N_in" samples="424" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="30.65" medianQueueLengthInMeters="12.63" percentileQueueLengthInMeters="27.56"/>
        <edge id="S_in" samples="274" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.23" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="10.28"/>
        <edge id="W_in" samples="445" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="14.01" medianQueueLengthInMeters="12.58" percentileQueueLengthInMeters="12.75"/>
        <edge id="ring_NW" samples="114" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="34.16" medianQueueLengthInMeters="14.60" percentileQueueLengthInMeters="31.32"/>
    </interval>
    <interval begin="300.00" end="350.00">
        <edge id="N_in" samples="81" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="14.06" medianQueueLengthInMeters="12.63" percentileQueueLengthInMeters="13.60"/>
        <edge id="S_in" samples="265" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="13.96" medianQueueLengthInMeters="12.60" percentileQueueLengthInMeters="12.96"/>
        <edge id="W_in" samples="159" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="13.94" medianQueueLengthInMeters="12.61" percentileQueueLengthInMeters="13.52"/>
        <edge id="ring_SE" samples="4" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.08" medianQueueLengthInMeters="5.02" percentileQueueLengthInMeters="5.08"/>
    </interval>
</queue-export>
