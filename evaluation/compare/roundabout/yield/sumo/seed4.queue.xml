<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-20T01:05:25.186176+00:00 by Eclipse SUMO libsumo 1.28.0
<libsumoConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/libsumoConfiguration.xsd">

    <input>
        <net-file value="/work/main/networks/roundabout.net.xml"/>
        <route-files value="/work/main/routes/roundabout.rou.xml,/tmp/mach3-sumo-8o4wk21e/roundabout.background.rou.xml"/>
    </input>

    <output>
        <queue-output value="/work/main/evaluation/compare/roundabout/yield/sumo/seed4.queue.xml"/>
        <queue-output.aggregation value="60"/>
        <queue-output.percentile value="95"/>
        <tripinfo-output value="/work/main/evaluation/compare/roundabout/yield/sumo/seed4.tripinfo.xml"/>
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
        <device.ssm.file value="/work/main/evaluation/compare/roundabout/yield/sumo/seed4.ssm.xml"/>
    </ssm_device>

    <random_number>
        <seed value="4"/>
    </random_number>

</libsumoConfiguration>
-->

<queue-export xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/queue_file.xsd">
    <interval begin="0.00" end="60.00">
        <edge id=":N_ring_0" samples="8" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="6.55" medianQueueLengthInMeters="6.24" percentileQueueLengthInMeters="6.51"/>
        <edge id="E_in" samples="172" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.25" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.10"/>
        <edge id="N_in" samples="86" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="14.06" medianQueueLengthInMeters="5.19" percentileQueueLengthInMeters="13.57"/>
        <edge id="S_in" samples="75" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.19" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.10"/>
        <edge id="W_in" samples="182" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="13.99" medianQueueLengthInMeters="12.60" percentileQueueLengthInMeters="13.18"/>
    </interval>
    <interval begin="60.00" end="120.00">
        <edge id="E_in" samples="20" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="13.52" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="13.45"/>
        <edge id="N_in" samples="121" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="13.97" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="13.36"/>
        <edge id="S_in" samples="84" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.20" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.10"/>
        <edge id="W_in" samples="214" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="26.78" medianQueueLengthInMeters="12.60" percentileQueueLengthInMeters="25.39"/>
        <edge id="ring_WS" samples="19" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.08" medianQueueLengthInMeters="5.00" percentileQueueLengthInMeters="5.08"/>
    </interval>
    <interval begin="120.00" end="180.00">
        <edge id=":E_ring_4" samples="13" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="12.09" medianQueueLengthInMeters="12.07" percentileQueueLengthInMeters="12.08"/>
        <edge id="E_in" samples="238" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="34.64" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="13.80"/>
        <edge id="N_in" samples="48" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="7.39" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="7.24"/>
        <edge id="S_in" samples="174" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.22" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.10"/>
        <edge id="W_in" samples="413" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="35.53" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="23.25"/>
        <edge id="ring_SE" samples="9" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="12.45" medianQueueLengthInMeters="11.03" percentileQueueLengthInMeters="12.02"/>
        <edge id="ring_WS" samples="9" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="14.71" medianQueueLengthInMeters="14.58" percentileQueueLengthInMeters="14.68"/>
    </interval>
    <interval begin="180.00" end="240.00">
        <edge id=":W_ring_2" samples="9" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="9.59" medianQueueLengthInMeters="9.36" percentileQueueLengthInMeters="9.56"/>
        <edge id="E_in" samples="184" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="24.68" medianQueueLengthInMeters="10.21" percentileQueueLengthInMeters="22.36"/>
        <edge id="N_in" samples="633" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="21.79" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="20.18"/>
        <edge id="S_in" samples="182" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="20.53" medianQueueLengthInMeters="11.70" percentileQueueLengthInMeters="19.42"/>
        <edge id="W_in" samples="509" maxQueueLengthInVehicles="4.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="62.02" medianQueueLengthInMeters="20.11" percentileQueueLengthInMeters="44.58"/>
        <edge id="ring_NW" samples="10" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="14.66" medianQueueLengthInMeters="5.00" percentileQueueLengthInMeters="14.61"/>
        <edge id="ring_WS" samples="41" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="32.82" medianQueueLengthInMeters="8.09" percentileQueueLengthInMeters="32.60"/>
    </interval>
    <interval begin="240.00" end="300.00">
        <edge id="E_in" samples="12" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="13.22" medianQueueLengthInMeters="12.90" percentileQueueLengthInMeters="13.18"/>
        <edge id="N_in" samples="137" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="15.07" medianQueueLengthInMeters="12.18" percentileQueueLengthInMeters="13.37"/>
        <edge id="S_in" samples="96" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.23" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.10"/>
        <edge id="W_in" samples="9" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="16.69" medianQueueLengthInMeters="16.47" percentileQueueLengthInMeters="16.66"/>
        <edge id="ring_NW" samples="7" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.12" medianQueueLengthInMeters="5.01" percentileQueueLengthInMeters="5.09"/>
    </interval>
    <interval begin="300.00" end="360.00">
        <edge id=":N_ring_0" samples="2" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="4.55" medianQueueLengthInMeters="4.53" percentileQueueLengthInMeters="4.55"/>
        <edge id="E_in" samples="104" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="40.15" medianQueueLengthInMeters="12.40" percentileQueueLengthInMeters="18.83"/>
        <edge id="N_in" samples="139" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="16.61" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="14.96"/>
        <edge id="S_in" samples="430" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="13.99" medianQueueLengthInMeters="12.52" percentileQueueLengthInMeters="13.09"/>
        <edge id="W_in" samples="542" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="24.52" medianQueueLengthInMeters="12.60" percentileQueueLengthInMeters="20.49"/>
        <edge id="ring_WS" samples="19" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="6.34" medianQueueLengthInMeters="5.90" percentileQueueLengthInMeters="6.29"/>
    </interval>
    <interval begin="360.00" end="360.40"/>
</queue-export>
