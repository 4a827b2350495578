<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-20T01:05:03.593692+00:00 by Eclipse SUMO libsumo 1.28.0
<libsumoConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/libsumoConfiguration.xsd">

    <input>
        <net-file value="/work/main/networks/roundabout.net.xml"/>
        <route-files value="/work/main/routes/roundabout.rou.xml,/tmp/mach3-sumo-8o4wk21e/roundabout.background.rou.xml"/>
    </input>

    <output>
        <queue-output value="/work/main/evaluation/compare/roundabout/yield/sumo/seed2.queue.xml"/>
        <queue-output.aggregation value="60"/>
        <queue-output.percentile value="95"/>
        <tripinfo-output value="/work/main/evaluation/compare/roundabout/yield/sumo/seed2.tripinfo.xml"/>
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
        <device.ssm.file value="/work/main/evaluation/compare/roundabout/yield/sumo/seed2.ssm.xml"/>
    </ssm_device>

    <random_number>
        <seed value="2"/>
    </random_number>

</libsumoConfiguration>
-->

<queue-export xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/queue_file.xsd">
    <interval begin="0.00" end="60.00">
        <edge id="E_in" samples="167" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="26.68" medianQueueLengthInMeters="13.53" percentileQueueLengthInMeters="25.89"/>
        <edge id="N_in" samples="272" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="13.97" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="12.96"/>
        <edge id="S_in" samples="201" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="14.01" medianQueueLengthInMeters="12.61" percentileQueueLengthInMeters="13.48"/>
        <edge id="W_in" samples="58" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="19.58" medianQueueLengthInMeters="16.07" percentileQueueLengthInMeters="19.40"/>
        <edge id="ring_SE" samples="8" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.22" medianQueueLengthInMeters="4.93" percentileQueueLengthInMeters="5.19"/>
    </interval>
    <interval begin="60.00" end="120.00">
        <edge id="E_in" samples="73" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="13.96" medianQueueLengthInMeters="12.61" percentileQueueLengthInMeters="13.57"/>
        <edge id="N_in" samples="153" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="22.51" medianQueueLengthInMeters="10.39" percentileQueueLengthInMeters="21.93"/>
        <edge id="S_in" samples="703" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="32.46" medianQueueLengthInMeters="12.79" percentileQueueLengthInMeters="20.24"/>
        <edge id="W_in" samples="331" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="27.27" medianQueueLengthInMeters="12.60" percentileQueueLengthInMeters="15.44"/>
        <edge id="ring_EN" samples="1" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="14.71" medianQueueLengthInMeters="14.71" percentileQueueLengthInMeters="14.71"/>
        <edge id="ring_NW" samples="23" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="8.89" medianQueueLengthInMeters="8.33" percentileQueueLengthInMeters="8.79"/>
        <edge id="ring_SE" samples="36" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.99" medianQueueLengthInMeters="5.01" percentileQueueLengthInMeters="20.84"/>
        <edge id="ring_WS" samples="5" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.10" medianQueueLengthInMeters="5.00" percentileQueueLengthInMeters="5.08"/>
    </interval>
    <interval begin="120.00" end="180.00">
        <edge id=":E_ring_4" samples="9" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.38" medianQueueLengthInMeters="20.16" percentileQueueLengthInMeters="20.35"/>
        <edge id=":W_ring_4" samples="4" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="4.75" medianQueueLengthInMeters="4.62" percentileQueueLengthInMeters="4.73"/>
        <edge id="E_in" samples="704" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="21.59" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="20.16"/>
        <edge id="N_in" samples="429" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="50.13" medianQueueLengthInMeters="11.57" percentileQueueLengthInMeters="37.82"/>
        <edge id="S_in" samples="212" maxQueueLengthInVehicles="4.00" medianQueueLengthInVehicles="4.00" percentileQueueLengthInVehicles="4.00" maxQueueLengthInMeters="29.39" medianQueueLengthInMeters="27.60" percentileQueueLengthInMeters="28.42"/>
        <edge id="W_in" samples="340" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="18.03" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="16.89"/>
        <edge id="ring_EN" samples="33" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="21.07" medianQueueLengthInMeters="8.62" percentileQueueLengthInMeters="18.75"/>
        <edge id="ring_NW" samples="45" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="28.18" medianQueueLengthInMeters="14.60" percentileQueueLengthInMeters="17.59"/>
        <edge id="ring_SE" samples="31" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="21.34" medianQueueLengthInMeters="9.39" percentileQueueLengthInMeters="19.66"/>
    </interval>
    <interval begin="180.00" end="240.00">
        <edge id="E_in" samples="568" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="21.74" medianQueueLengthInMeters="12.60" percentileQueueLengthInMeters="20.23"/>
        <edge id="N_in" samples="498" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="33.34" medianQueueLengthInMeters="12.60" percentileQueueLengthInMeters="27.27"/>
        <edge id="S_in" samples="147" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.25" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.10"/>
        <edge id="W_in" samples="899" maxQueueLengthInVehicles="5.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="4.00" maxQueueLengthInMeters="55.61" medianQueueLengthInMeters="12.61" percentileQueueLengthInMeters="51.69"/>
        <edge id="ring_EN" samples="124" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="22.78" medianQueueLengthInMeters="5.03" percentileQueueLengthInMeters="20.77"/>
        <edge id="ring_NW" samples="111" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="25.67" medianQueueLengthInMeters="14.56" percentileQueueLengthInMeters="25.54"/>
        <edge id="ring_SE" samples="8" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.13" medianQueueLengthInMeters="5.00" percentileQueueLengthInMeters="5.10"/>
        <edge id="ring_WS" samples="7" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.05" medianQueueLengthInMeters="5.00" percentileQueueLengthInMeters="5.04"/>
    </interval>
    <interval begin="240.00" end="300.00">
        <edge id="E_in" samples="278" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="18.82" medianQueueLengthInMeters="7.41" percentileQueueLengthInMeters="13.06"/>
        <edge id="N_in" samples="543" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="33.65" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="16.69"/>
        <edge id="S_in" samples="151" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.21" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.10"/>
        <edge id="W_in" samples="601" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="21.58" medianQueueLengthInMeters="12.60" percentileQueueLengthInMeters="20.13"/>
        <edge id="ring_NW" samples="59" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="13.92" medianQueueLengthInMeters="5.00" percentileQueueLengthInMeters="9.02"/>
        <edge id="ring_WS" samples="12" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.11" medianQueueLengthInMeters="5.00" percentileQueueLengthInMeters="5.07"/>
    </interval>
    <interval begin="300.00" end="354.80">
        <edge id="E_in" samples="176" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="14.07" medianQueueLengthInMeters="12.60" percentileQueueLengthInMeters="13.22"/>
        <edge id="S_in" samples="161" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="29.95" medianQueueLengthInMeters="12.62" percentileQueueLengthInMeters="29.55"/>
        <edge id="W_in" samples="312" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="41.53" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="39.90"/>
        <edge id="ring_EN" samples="31" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="14.66" medianQueueLengthInMeters="5.00" percentileQueueLengthInMeters="14.60"/>
        <edge id="ring_NW" samples="22" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.07" medianQueueLengthInMeters="5.00" percentileQueueLengthInMeters="5.01"/>
        <edge id="ring_SE" samples="26" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="9.95" medianQueueLengthInMeters="5.02" percentileQueueLengthInMeters="9.91"/>
    </interval>
</queue-export>
