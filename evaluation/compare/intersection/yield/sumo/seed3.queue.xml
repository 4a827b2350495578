<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-20T01:01:25.077628+00:00 by Eclipse SUMO libsumo 1.28.0
<libsumoConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/libsumoConfiguration.xsd">

    <input>
        <net-file value="/work/main/networks/intersection.net.xml"/>
        <route-files value="/work/main/routes/intersection.rou.xml,/tmp/mach3-sumo-8xeqmoiw/intersection.background.rou.xml"/>
    </input>

    <output>
        <queue-output value="/work/main/evaluation/compare/intersection/yield/sumo/seed3.queue.xml"/>
        <queue-output.aggregation value="60"/>
        <queue-output.percentile value="95"/>
        <tripinfo-output value="/work/main/evaluation/compare/intersection/yield/sumo/seed3.tripinfo.xml"/>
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
        <device.ssm.file value="/work/main/evaluation/compare/intersection/yield/sumo/seed3.ssm.xml"/>
    </ssm_device>

    <random_number>
        <seed value="3"/>
    </random_number>

</libsumoConfiguration>
-->

<queue-export xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/queue_file.xsd">
    <interval begin="0.00" end="60.00">
        <edge id=":C_15" samples="8" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="4.78" medianQueueLengthInMeters="4.69" percentileQueueLengthInMeters="4.76"/>
        <edge id="E_in" samples="176" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="14.02" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="13.21"/>
        <edge id="N_in" samples="245" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.80" maxQueueLengthInMeters="17.90" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="15.15"/>
        <edge id="S_in" samples="232" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="14.03" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="13.06"/>
        <edge id="W_in" samples="151" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="13.87" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="13.13"/>
    </interval>
    <interval begin="60.00" end="120.00">
        <edge id=":C_11" samples="1" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="18.78" medianQueueLengthInMeters="18.78" percentileQueueLengthInMeters="18.78"/>
        <edge id="E_in" samples="160" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.22" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.11"/>
        <edge id="N_in" samples="211" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="16.63" medianQueueLengthInMeters="12.55" percentileQueueLengthInMeters="16.14"/>
        <edge id="S_in" samples="119" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="10.75" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="8.37"/>
        <edge id="W_in" samples="193" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="37.10" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="25.80"/>
    </interval>
    <interval begin="120.00" end="180.00">
        <edge id=":C_4" samples="15" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="10.07" medianQueueLengthInMeters="9.73" percentileQueueLengthInMeters="10.00"/>
        <edge id="E_in" samples="204" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="24.83" medianQueueLengthInMeters="10.89" percentileQueueLengthInMeters="23.76"/>
        <edge id="N_in" samples="273" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="24.84" medianQueueLengthInMeters="15.93" percentileQueueLengthInMeters="23.54"/>
        <edge id="S_in" samples="222" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="17.48" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="16.30"/>
        <edge id="W_in" samples="326" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="16.98" medianQueueLengthInMeters="7.07" percentileQueueLengthInMeters="16.10"/>
    </interval>
    <interval begin="180.00" end="240.00">
        <edge id=":C_3" samples="23" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="16.41" medianQueueLengthInMeters="16.18" percentileQueueLengthInMeters="16.36"/>
        <edge id=":C_8" samples="10" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="6.03" medianQueueLengthInMeters="5.62" percentileQueueLengthInMeters="6.00"/>
        <edge id=":C_11" samples="68" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="18.96" medianQueueLengthInMeters="18.58" percentileQueueLengthInMeters="18.91"/>
        <edge id=":C_13" samples="12" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.10" medianQueueLengthInMeters="19.59" percentileQueueLengthInMeters="20.05"/>
        <edge id="E_in" samples="320" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="33.86" medianQueueLengthInMeters="12.67" percentileQueueLengthInMeters="33.57"/>
        <edge id="N_in" samples="327" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="25.00" medianQueueLengthInMeters="12.66" percentileQueueLengthInMeters="23.56"/>
        <edge id="S_in" samples="466" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="36.51" medianQueueLengthInMeters="15.96" percentileQueueLengthInMeters="28.32"/>
        <edge id="W_in" samples="362" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="27.28" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="13.90"/>
    </interval>
    <interval begin="240.00" end="300.00">
        <edge id=":C_9" samples="31" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.50" medianQueueLengthInMeters="14.87" percentileQueueLengthInMeters="19.35"/>
        <edge id="E_in" samples="485" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="30.45" medianQueueLengthInMeters="15.45" percentileQueueLengthInMeters="28.83"/>
        <edge id="N_in" samples="454" maxQueueLengthInVehicles="4.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="36.99" medianQueueLengthInMeters="15.31" percentileQueueLengthInMeters="33.93"/>
        <edge id="S_in" samples="419" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="36.53" medianQueueLengthInMeters="12.60" percentileQueueLengthInMeters="27.31"/>
        <edge id="W_in" samples="346" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="24.31" medianQueueLengthInMeters="11.44" percentileQueueLengthInMeters="23.44"/>
    </interval>
    <interval begin="300.00" end="340.10">
        <edge id="E_in" samples="132" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.24" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.15"/>
        <edge id="N_in" samples="128" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="13.99" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="13.36"/>
        <edge id="S_in" samples="241" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="22.32" medianQueueLengthInMeters="12.75" percentileQueueLengthInMeters="22.02"/>
        <edge id="W_in" samples="218" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="14.07" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="13.21"/>
    </interval>
</queue-export>
