<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-20T01:04:45.456890+00:00 by Eclipse SUMO libsumo 1.28.0
<libsumoConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/libsumoConfiguration.xsd">

    <input>
        <net-file value="/work/main/networks/roundabout.net.xml"/>
        <route-files value="/work/main/routes/roundabout.rou.xml,/tmp/mach3-sumo-1_1xdyg_/roundabout.background.rou.xml"/>
    </input>

    <output>
        <queue-output value="/work/main/evaluation/compare/roundabout/yield/sumo/seed0.queue.xml"/>
        <queue-output.aggregation value="60"/>
        <queue-output.percentile value="95"/>
        <tripinfo-output value="/work/main/evaluation/compare/roundabout/yield/sumo/seed0.tripinfo.xml"/>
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
        <device.ssm.file value="/work/main/evaluation/compare/roundabout/yield/sumo/seed0.ssm.xml"/>
    </ssm_device>

    <random_number>
        <seed value="0"/>
    </random_number>

</libsumoConfiguration>
-->

<queue-export xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/queue_file.xsd">
    <interval begin="0.00" end="60.00">
        <edge id=":E_ring_2" samples="2" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.21" medianQueueLengthInMeters="11.15" percentileQueueLengthInMeters="11.20"/>
        <edge id=":E_ring_4" samples="23" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="16.79" medianQueueLengthInMeters="16.57" percentileQueueLengthInMeters="16.73"/>
        <edge id=":N_ring_4" samples="9" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="12.15" medianQueueLengthInMeters="12.05" percentileQueueLengthInMeters="12.14"/>
        <edge id=":S_ring_4" samples="1" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="9.53" medianQueueLengthInMeters="9.53" percentileQueueLengthInMeters="9.53"/>
        <edge id="E_in" samples="75" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="12.85" medianQueueLengthInMeters="9.08" percentileQueueLengthInMeters="12.64"/>
        <edge id="N_in" samples="334" maxQueueLengthInVehicles="4.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="4.00" maxQueueLengthInMeters="44.20" medianQueueLengthInMeters="16.07" percentileQueueLengthInMeters="34.09"/>
        <edge id="S_in" samples="69" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="14.01" medianQueueLengthInMeters="9.02" percentileQueueLengthInMeters="13.62"/>
        <edge id="W_in" samples="56" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="23.66" medianQueueLengthInMeters="10.82" percentileQueueLengthInMeters="13.52"/>
        <edge id="ring_EN" samples="34" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="28.41" medianQueueLengthInMeters="15.33" percentileQueueLengthInMeters="16.25"/>
        <edge id="ring_SE" samples="57" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="32.71" medianQueueLengthInMeters="15.27" percentileQueueLengthInMeters="27.93"/>
        <edge id="ring_WS" samples="15" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.09" medianQueueLengthInMeters="5.00" percentileQueueLengthInMeters="5.04"/>
    </interval>
    <interval begin="60.00" end="120.00">
        <edge id=":E_ring_0" samples="8" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="6.55" medianQueueLengthInMeters="6.24" percentileQueueLengthInMeters="6.51"/>
        <edge id="E_in" samples="10" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="9.30" medianQueueLengthInMeters="9.17" percentileQueueLengthInMeters="9.27"/>
        <edge id="N_in" samples="273" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="41.79" medianQueueLengthInMeters="12.60" percentileQueueLengthInMeters="28.21"/>
        <edge id="S_in" samples="40" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.24" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.10"/>
        <edge id="W_in" samples="433" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="19.13" medianQueueLengthInMeters="12.60" percentileQueueLengthInMeters="17.21"/>
        <edge id="ring_NW" samples="39" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="31.18" medianQueueLengthInMeters="20.83" percentileQueueLengthInMeters="31.04"/>
        <edge id="ring_SE" samples="10" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.14" medianQueueLengthInMeters="5.00" percentileQueueLengthInMeters="5.10"/>
        <edge id="ring_WS" samples="28" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.14" medianQueueLengthInMeters="5.00" percentileQueueLengthInMeters="5.11"/>
    </interval>
    <interval begin="120.00" end="180.00">
        <edge id=":N_ring_0" samples="1" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.91" medianQueueLengthInMeters="5.91" percentileQueueLengthInMeters="5.91"/>
        <edge id=":S_ring_4" samples="19" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.40" medianQueueLengthInMeters="19.24" percentileQueueLengthInMeters="19.38"/>
        <edge id="E_in" samples="506" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="16.55" medianQueueLengthInMeters="12.60" percentileQueueLengthInMeters="13.31"/>
        <edge id="S_in" samples="523" maxQueueLengthInVehicles="4.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="29.02" medianQueueLengthInMeters="12.58" percentileQueueLengthInMeters="27.60"/>
        <edge id="W_in" samples="132" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="28.94" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="16.35"/>
        <edge id="ring_SE" samples="11" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.13" medianQueueLengthInMeters="5.00" percentileQueueLengthInMeters="5.09"/>
        <edge id="ring_WS" samples="90" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="30.11" medianQueueLengthInMeters="14.60" percentileQueueLengthInMeters="18.75"/>
    </interval>
    <interval begin="180.00" end="240.00">
        <edge id=":N_ring_4" samples="14" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="12.48" medianQueueLengthInMeters="12.32" percentileQueueLengthInMeters="12.43"/>
        <edge id="E_in" samples="445" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="25.95" medianQueueLengthInMeters="12.60" percentileQueueLengthInMeters="19.41"/>
        <edge id="N_in" samples="484" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="18.02" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="15.79"/>
        <edge id="S_in" samples="115" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="16.82" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="16.60"/>
        <edge id="W_in" samples="218" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="14.02" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="13.09"/>
        <edge id="ring_EN" samples="15" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.55" medianQueueLengthInMeters="19.41" percentileQueueLengthInMeters="19.49"/>
        <edge id="ring_NW" samples="117" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="24.22" medianQueueLengthInMeters="9.78" percentileQueueLengthInMeters="19.09"/>
        <edge id="ring_WS" samples="13" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.10" medianQueueLengthInMeters="5.00" percentileQueueLengthInMeters="5.06"/>
    </interval>
    <interval begin="240.00" end="300.00">
        <edge id=":S_ring_2" samples="9" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="7.19" medianQueueLengthInMeters="7.00" percentileQueueLengthInMeters="7.15"/>
        <edge id=":W_ring_2" samples="10" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="12.31" medianQueueLengthInMeters="12.23" percentileQueueLengthInMeters="12.29"/>
        <edge id="E_in" samples="122" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="31.97" medianQueueLengthInMeters="11.32" percentileQueueLengthInMeters="31.54"/>
        <edge id="N_in" samples="545" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="29.20" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="25.93"/>
        <edge id="S_in" samples="487" maxQueueLengthInVehicles="4.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="93.30" medianQueueLengthInMeters="16.90" percentileQueueLengthInMeters="74.95"/>
        <edge id="W_in" samples="528" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="34.07" medianQueueLengthInMeters="12.60" percentileQueueLengthInMeters="30.04"/>
        <edge id="ring_EN" samples="16" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="16.64" medianQueueLengthInMeters="16.12" percentileQueueLengthInMeters="16.58"/>
        <edge id="ring_SE" samples="78" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="33.63" medianQueueLengthInMeters="10.91" percentileQueueLengthInMeters="33.36"/>
        <edge id="ring_WS" samples="41" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.20" medianQueueLengthInMeters="7.22" percentileQueueLengthInMeters="19.98"/>
    </interval>
    <interval begin="300.00" end="360.00">
        <edge id="E_in" samples="921" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="23.77" medianQueueLengthInMeters="12.60" percentileQueueLengthInMeters="22.11"/>
        <edge id="N_in" samples="485" maxQueueLengthInVehicles="4.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="34.63" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="33.25"/>
        <edge id="S_in" samples="383" maxQueueLengthInVehicles="6.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="5.00" maxQueueLengthInMeters="85.44" medianQueueLengthInMeters="13.39" percentileQueueLengthInMeters="78.43"/>
        <edge id="W_in" samples="358" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="13.93" medianQueueLengthInMeters="5.14" percentileQueueLengthInMeters="12.81"/>
        <edge id="ring_EN" samples="27" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="29.08" medianQueueLengthInMeters="6.39" percentileQueueLengthInMeters="17.73"/>
        <edge id="ring_SE" samples="32" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="14.66" medianQueueLengthInMeters="5.00" percentileQueueLengthInMeters="14.60"/>
    </interval>
    <interval begin="360.00" end="374.20">
        <edge id="N_in" samples="52" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.10" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.10"/>
        <edge id="S_in" samples="14" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.24" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.18"/>
        <edge id="W_in" samples="22" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.21" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.13"/>
    </interval>
</queue-export>
