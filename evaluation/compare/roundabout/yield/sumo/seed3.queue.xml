<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-20T01:05:07.782407+00:00 by Eclipse SUMO libsumo 1.28.0
<libsumoConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/libsumoConfiguration.xsd">

    <input>
        <net-file value="/work/main/networks/roundabout.net.xml"/>
        <route-files value="/work/main/routes/roundabout.rou.xml,/tmp/mach3-sumo-1_1xdyg_/roundabout.background.rou.xml"/>
    </input>

    <output>
        <queue-output value="/work/main/evaluation/compare/roundabout/yield/sumo/seed3.queue.xml"/>
        <queue-output.aggregation value="60"/>
        <queue-output.percentile value="95"/>
        <tripinfo-output value="/work/main/evaluation/compare/roundabout/yield/sumo/seed3.tripinfo.xml"/>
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
        <device.ssm.file value="/work/main/evaluation/compare/roundabout/yield/sumo/seed3.ssm.xml"/>
    </ssm_device>

    <random_number>
        <seed value="3"/>
    </random_number>

</libsumoConfiguration>
-->

<queue-export xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/queue_file.xsd">
    <interval begin="0.00" end="60.00">
        <edge id=":S_ring_0" samples="9" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.14" medianQueueLengthInMeters="4.91" percentileQueueLengthInMeters="5.11"/>
        <edge id="E_in" samples="87" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="13.98" medianQueueLengthInMeters="12.62" percentileQueueLengthInMeters="13.51"/>
        <edge id="N_in" samples="159" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="10.20" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="9.58"/>
        <edge id="S_in" samples="198" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.21" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.10"/>
        <edge id="W_in" samples="42" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.16" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.10"/>
        <edge id="ring_EN" samples="9" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.12" medianQueueLengthInMeters="5.00" percentileQueueLengthInMeters="5.09"/>
    </interval>
    <interval begin="60.00" end="120.00">
        <edge id="E_in" samples="390" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.50" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="13.99" medianQueueLengthInMeters="12.60" percentileQueueLengthInMeters="12.80"/>
        <edge id="N_in" samples="219" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="43.31" medianQueueLengthInMeters="24.35" percentileQueueLengthInMeters="34.09"/>
        <edge id="S_in" samples="10" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="33.35" medianQueueLengthInMeters="14.64" percentileQueueLengthInMeters="25.02"/>
        <edge id="W_in" samples="156" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="28.86" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="13.73"/>
    </interval>
    <interval begin="120.00" end="180.00">
        <edge id=":N_ring_0" samples="8" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="6.55" medianQueueLengthInMeters="6.24" percentileQueueLengthInMeters="6.51"/>
        <edge id=":N_ring_4" samples="10" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="6.86" medianQueueLengthInMeters="6.75" percentileQueueLengthInMeters="6.84"/>
        <edge id="E_in" samples="434" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="37.31" medianQueueLengthInMeters="11.92" percentileQueueLengthInMeters="25.65"/>
        <edge id="N_in" samples="127" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="14.02" medianQueueLengthInMeters="12.59" percentileQueueLengthInMeters="13.38"/>
        <edge id="S_in" samples="221" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="14.06" medianQueueLengthInMeters="12.60" percentileQueueLengthInMeters="13.10"/>
        <edge id="W_in" samples="154" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="13.91" medianQueueLengthInMeters="12.11" percentileQueueLengthInMeters="13.52"/>
        <edge id="ring_EN" samples="13" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.12" medianQueueLengthInMeters="5.00" percentileQueueLengthInMeters="5.07"/>
        <edge id="ring_SE" samples="21" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="8.73" medianQueueLengthInMeters="8.26" percentileQueueLengthInMeters="8.64"/>
    </interval>
    <interval begin="180.00" end="240.00">
        <edge id=":E_ring_0" samples="10" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="8.80" medianQueueLengthInMeters="8.70" percentileQueueLengthInMeters="8.77"/>
        <edge id=":E_ring_4" samples="11" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.48" medianQueueLengthInMeters="19.39" percentileQueueLengthInMeters="19.45"/>
        <edge id=":N_ring_4" samples="5" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.08" medianQueueLengthInMeters="18.82" percentileQueueLengthInMeters="19.05"/>
        <edge id="E_in" samples="186" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="29.37" medianQueueLengthInMeters="12.61" percentileQueueLengthInMeters="18.01"/>
        <edge id="N_in" samples="265" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="35.15" medianQueueLengthInMeters="10.50" percentileQueueLengthInMeters="17.32"/>
        <edge id="S_in" samples="328" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="39.40" medianQueueLengthInMeters="12.62" percentileQueueLengthInMeters="38.15"/>
        <edge id="W_in" samples="213" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.18" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.10"/>
        <edge id="ring_EN" samples="15" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.06" medianQueueLengthInMeters="5.00" percentileQueueLengthInMeters="5.03"/>
        <edge id="ring_SE" samples="12" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="10.85" medianQueueLengthInMeters="7.77" percentileQueueLengthInMeters="9.20"/>
    </interval>
    <interval begin="240.00" end="300.00">
        <edge id=":N_ring_4" samples="1" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="14.26" medianQueueLengthInMeters="14.26" percentileQueueLengthInMeters="14.26"/>
        <edge id=":W_ring_2" samples="9" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="9.47" medianQueueLengthInMeters="9.24" percentileQueueLengthInMeters="9.44"/>
        <edge id="E_in" samples="405" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="26.49" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="19.88"/>
        <edge id="N_in" samples="387" maxQueueLengthInVehicles="4.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="41.81" medianQueueLengthInMeters="12.47" percentileQueueLengthInMeters="37.73"/>
        <edge id="S_in" samples="706" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="35.78" medianQueueLengthInMeters="12.58" percentileQueueLengthInMeters="32.90"/>
        <edge id="W_in" samples="518" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="25.71" medianQueueLengthInMeters="12.60" percentileQueueLengthInMeters="24.52"/>
        <edge id="ring_EN" samples="15" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="9.38" medianQueueLengthInMeters="9.23" percentileQueueLengthInMeters="9.33"/>
        <edge id="ring_WS" samples="70" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="33.13" medianQueueLengthInMeters="14.60" percentileQueueLengthInMeters="32.94"/>
    </interval>
    <interval begin="300.00" end="360.00">
        <edge id="E_in" samples="436" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="21.52" medianQueueLengthInMeters="12.60" percentileQueueLengthInMeters="14.34"/>
        <edge id="N_in" samples="192" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="14.01" medianQueueLengthInMeters="5.11" percentileQueueLengthInMeters="13.15"/>
        <edge id="S_in" samples="408" maxQueueLengthInVehicles="4.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="41.46" medianQueueLengthInMeters="12.60" percentileQueueLengthInMeters="37.03"/>
        <edge id="W_in" samples="83" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="13.95" medianQueueLengthInMeters="12.56" percentileQueueLengthInMeters="13.51"/>
        <edge id="ring_EN" samples="40" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="7.90" medianQueueLengthInMeters="5.00" percentileQueueLengthInMeters="7.75"/>
        <edge id="ring_SE" samples="31" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="22.42" medianQueueLengthInMeters="10.34" percentileQueueLengthInMeters="13.83"/>
    </interval>
</queue-export>
