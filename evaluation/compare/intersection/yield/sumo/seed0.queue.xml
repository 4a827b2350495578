<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-24T02:31:14.943881+00:00 by Eclipse SUMO libsumo 1.28.0
<libsumoConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/libsumoConfiguration.xsd">

    <input>
        <net-file value="/work/main/networks/intersection.net.xml"/>
        <route-files value="/work/main/routes/intersection.rou.xml,/tmp/mach3-sumo-y33zvxxq/intersection.background.rou.xml"/>
    </input>

    <output>
        <queue-output value="/work/main/evaluation/compare/intersection/yield/sumo/seed0.queue.xml"/>
        <queue-output.aggregation value="60"/>
        <queue-output.percentile value="95"/>
        <tripinfo-output value="/work/main/evaluation/compare/intersection/yield/sumo/seed0.tripinfo.xml"/>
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
        <device.ssm.file value="/work/main/evaluation/compare/intersection/yield/sumo/seed0.ssm.xml"/>
    </ssm_device>

    <random_number>
        <seed value="0"/>
    </random_number>

</libsumoConfiguration>
-->

<queue-export xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/queue_file.xsd">
    <interval begin="0.00" end="60.00">
        <edge id=":C_9" samples="9" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.92" medianQueueLengthInMeters="20.67" percentileQueueLengthInMeters="20.89"/>
        <edge id="E_in" samples="51" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.23" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.22"/>
        <edge id="N_in" samples="62" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="13.94" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="13.60"/>
        <edge id="S_in" samples="29" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="25.81" medianQueueLengthInMeters="5.15" percentileQueueLengthInMeters="12.79"/>
        <edge id="W_in" samples="19" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.19" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.18"/>
    </interval>
    <interval begin="60.00" end="120.00">
        <edge id=":C_9" samples="2" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="18.66" medianQueueLengthInMeters="18.60" percentileQueueLengthInMeters="18.66"/>
        <edge id=":C_12" samples="1" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="6.03" medianQueueLengthInMeters="6.03" percentileQueueLengthInMeters="6.03"/>
        <edge id="E_in" samples="33" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.20" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.20"/>
        <edge id="N_in" samples="104" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="17.69" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="13.15"/>
        <edge id="S_in" samples="90" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="13.92" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="13.45"/>
        <edge id="W_in" samples="22" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.60" medianQueueLengthInMeters="5.15" percentileQueueLengthInMeters="20.52"/>
    </interval>
    <interval begin="120.00" end="180.00">
        <edge id="E_in" samples="172" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="14.00" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="13.12"/>
        <edge id="N_in" samples="83" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="6.20" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="6.16"/>
        <edge id="S_in" samples="233" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="21.50" medianQueueLengthInMeters="12.66" percentileQueueLengthInMeters="20.83"/>
        <edge id="W_in" samples="14" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.20" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.19"/>
    </interval>
    <interval begin="180.00" end="240.00">
        <edge id=":C_7" samples="12" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="18.77" medianQueueLengthInMeters="18.61" percentileQueueLengthInMeters="18.71"/>
        <edge id="E_in" samples="86" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.23" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.16"/>
        <edge id="N_in" samples="95" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.25" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.21"/>
        <edge id="S_in" samples="166" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="24.23" medianQueueLengthInMeters="15.02" percentileQueueLengthInMeters="23.92"/>
        <edge id="W_in" samples="18" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.24" medianQueueLengthInMeters="5.09" percentileQueueLengthInMeters="5.16"/>
    </interval>
    <interval begin="240.00" end="300.00">
        <edge id=":C_1" samples="6" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.95" medianQueueLengthInMeters="20.74" percentileQueueLengthInMeters="20.93"/>
        <edge id=":C_9" samples="10" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.07" medianQueueLengthInMeters="19.00" percentileQueueLengthInMeters="19.05"/>
        <edge id="E_in" samples="199" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="9.22" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="6.27"/>
        <edge id="N_in" samples="220" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="14.01" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="12.82"/>
        <edge id="S_in" samples="331" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="35.29" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="13.66"/>
        <edge id="W_in" samples="198" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="28.31" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="27.36"/>
    </interval>
    <interval begin="300.00" end="360.00">
        <edge id=":C_9" samples="42" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="15.32" medianQueueLengthInMeters="15.24" percentileQueueLengthInMeters="15.25"/>
        <edge id=":C_11" samples="9" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="18.78" medianQueueLengthInMeters="18.48" percentileQueueLengthInMeters="18.74"/>
        <edge id=":C_13" samples="49" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="15.07" medianQueueLengthInMeters="15.00" percentileQueueLengthInMeters="15.00"/>
        <edge id="E_in" samples="23" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.23" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.23"/>
        <edge id="N_in" samples="107" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="13.82" medianQueueLengthInMeters="5.14" percentileQueueLengthInMeters="13.24"/>
        <edge id="S_in" samples="255" maxQueueLengthInVehicles