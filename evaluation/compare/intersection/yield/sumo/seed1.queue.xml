<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-20T01:01:00.246411+00:00 by Eclipse SUMO libsumo 1.28.0
<libsumoConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/libsumoConfiguration.xsd">

    <input>
        <net-file value="/work/main/networks/intersection.net.xml"/>
        <route-files value="/work/main/routes/intersection.rou.xml,/tmp/mach3-sumo-fvem473f/intersection.background.rou.xml"/>
    </input>

    <output>
        <queue-output value="/work/main/evaluation/compare/intersection/yield/sumo/seed1.queue.xml"/>
        <queue-output.aggregation value="60"/>
        <queue-output.percentile value="95"/>
        <tripinfo-output value="/work/main/evaluation/compare/intersection/yield/sumo/seed1.tripinfo.xml"/>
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
        <device.ssm.file value="/work/main/evaluation/compare/intersection/yield/sumo/seed1.ssm.xml"/>
    </ssm_device>

    <random_number>
        <seed value="1"/>
    </random_number>

</libsumoConfiguration>
-->

<queue-export xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/queue_file.xsd">
    <interval begin="0.00" end="60.00">
        <edge id=":C_5" samples="10" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="18.77" medianQueueLengthInMeters="18.70" percentileQueueLengthInMeters="18.75"/>
        <edge id="E_in" samples="173" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="17.90" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="16.38"/>
        <edge id="N_in" samples="143" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.24" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.13"/>
        <edge id="S_in" samples="197" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="16.72" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="16.18"/>
        <edge id="W_in" samples="168" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="13.99" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="13.55"/>
    </interval>
    <interval begin="60.00" end="120.00">
        <edge id=":C_9" samples="9" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="16.68" medianQueueLengthInMeters="16.46" percentileQueueLengthInMeters="16.65"/>
        <edge id=":C_11" samples="1" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.87" medianQueueLengthInMeters="19.87" percentileQueueLengthInMeters="19.87"/>
        <edge id="E_in" samples="142" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="15.78" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="15.26"/>
        <edge id="N_in" samples="34" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.22" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.17"/>
        <edge id="S_in" samples="108" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="16.18" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="16.02"/>
        <edge id="W_in" samples="219" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="13.88" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="13.03"/>
    </interval>
    <interval begin="120.00" end="180.00">
        <edge id=":C_9" samples="11" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="15.36" medianQueueLengthInMeters="15.20" percentileQueueLengthInMeters="15.32"/>
        <edge id="E_in" samples="345" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="17.90" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="15.93"/>
        <edge id="N_in" samples="316" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="22.86" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="17.42"/>
        <edge id="S_in" samples="450" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="24.98" medianQueueLengthInMeters="14.42" percentileQueueLengthInMeters="24.17"/>
        <edge id="W_in" samples="454" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="26.53" medianQueueLengthInMeters="12.52" percentileQueueLengthInMeters="24.85"/>
    </interval>
    <interval begin="180.00" end="240.00">
        <edge id=":C_5" samples="4" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="7.18" medianQueueLengthInMeters="6.99" percentileQueueLengthInMeters="7.16"/>
        <edge id="E_in" samples="282" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="22.86" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="13.46"/>
        <edge id="N_in" samples="228" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="14.02" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="13.44"/>
        <edge id="S_in" samples="221" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="13.94" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="13.00"/>
        <edge id="W_in" samples="386" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="17.90" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="14.32"/>
    </interval>
    <interval begin="240.00" end="300.00">
        <edge id=":C_0" samples="1" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="7.37" medianQueueLengthInMeters="7.37" percentileQueueLengthInMeters="7.37"/>
        <edge id=":C_1" samples="7" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="7.86" medianQueueLengthInMeters="7.59" percentileQueueLengthInMeters="7.83"/>
        <edge id=":C_11" samples="8" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="6.48" medianQueueLengthInMeters="6.38" percentileQueueLengthInMeters="6.47"/>
        <edge id="E_in" samples="131" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="22.71" medianQueueLengthInMeters="5.18" percentileQueueLengthInMeters="22.70"/>
        <edge id="N_in" samples="132" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="9.54" medianQueueLengthInMeters="5.19" percentileQueueLengthInMeters="9.38"/>
        <edge id="S_in" samples="223" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="27.35" medianQueueLengthInMeters="12.72" percentileQueueLengthInMeters="26.35"/>
        <edge id="W_in" samples="77" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.25" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.17"/>
    </interval>
    <interval begin="300.00" end="341.00">
        <edge id="E_in" samples="265" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="17.90" medianQueueLengthInMeters="12.60" percentileQueueLengthInMeters="16.26"/>
        <edge id="N_in" samples="190" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="14.00" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="13.16"/>
        <edge id="S_in" samples="252" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="17.90" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="16.02"/>
        <edge id="W_in" samples="208" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="13.97" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="13.42"/>
    </interval>
</queue-export>
