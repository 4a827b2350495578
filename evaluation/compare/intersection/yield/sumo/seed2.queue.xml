<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-20T01:01:19.917429+00:00 by Eclipse SUMO libsumo 1.28.0
<libsumoConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/libsumoConfiguration.xsd">

    <input>
        <net-file value="/work/main/networks/intersection.net.xml"/>
        <route-files value="/work/main/routes/intersection.rou.xml,/tmp/mach3-sumo-fvem473f/intersection.background.rou.xml"/>
    </input>

    <output>
        <queue-output value="/work/main/evaluation/compare/intersection/yield/sumo/seed2.queue.xml"/>
        <queue-output.aggregation value="60"/>
        <queue-output.percentile value="95"/>
        <tripinfo-output value="/work/main/evaluation/compare/intersection/yield/sumo/seed2.tripinfo.xml"/>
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
        <device.ssm.file value="/work/main/evaluation/compare/intersection/yield/sumo/seed2.ssm.xml"/>
    </ssm_device>

    <random_number>
        <seed value="2"/>
    </random_number>

</libsumoConfiguration>
-->

<queue-export xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/queue_file.xsd">
    <interval begin="0.00" end="60.00">
        <edge id=":C_3" samples="14" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="17.15" medianQueueLengthInMeters="17.14" percentileQueueLengthInMeters="17.15"/>
        <edge id=":C_11" samples="20" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="16.78" medianQueueLengthInMeters="12.19" percentileQueueLengthInMeters="16.66"/>
        <edge id="E_in" samples="171" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="13.98" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="13.21"/>
        <edge id="N_in" samples="135" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="19.72" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="19.05"/>
        <edge id="S_in" samples="305" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="23.64" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="23.43"/>
        <edge id="W_in" samples="170" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="17.90" medianQueueLengthInMeters="10.14" percentileQueueLengthInMeters="17.01"/>
    </interval>
    <interval begin="60.00" end="120.00">
        <edge id=":C_0" samples="13" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="8.58" medianQueueLengthInMeters="8.58" percentileQueueLengthInMeters="8.58"/>
        <edge id=":C_8" samples="14" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="7.47" medianQueueLengthInMeters="7.37" percentileQueueLengthInMeters="7.41"/>
        <edge id="E_in" samples="225" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="17.04" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="16.96"/>
        <edge id="N_in" samples="235" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="16.18" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="13.87"/>
        <edge id="S_in" samples="160" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="17.90" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="15.80"/>
        <edge id="W_in" samples="131" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.24" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.14"/>
    </interval>
    <interval begin="120.00" end="180.00">
        <edge id=":C_7" samples="28" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.77" medianQueueLengthInMeters="19.45" percentileQueueLengthInMeters="19.69"/>
        <edge id=":C_11" samples="14" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.05" medianQueueLengthInMeters="10.85" percentileQueueLengthInMeters="10.99"/>
        <edge id=":C_15" samples="1" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="10.77" medianQueueLengthInMeters="10.77" percentileQueueLengthInMeters="10.77"/>
        <edge id="E_in" samples="322" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="26.14" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="25.73"/>
        <edge id="N_in" samples="231" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="21.71" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="18.32"/>
        <edge id="S_in" samples="542" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="29.87" medianQueueLengthInMeters="13.95" percentileQueueLengthInMeters="26.56"/>
        <edge id="W_in" samples="222" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="25.19" medianQueueLengthInMeters="12.89" percentileQueueLengthInMeters="23.71"/>
    </interval>
    <interval begin="180.00" end="240.00">
        <edge id=":C_0" samples="1" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="10.87" medianQueueLengthInMeters="10.87" percentileQueueLengthInMeters="10.87"/>
        <edge id=":C_1" samples="29" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.48" medianQueueLengthInMeters="18.66" percentileQueueLengthInMeters="20.41"/>
        <edge id=":C_4" samples="2" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="6.03" medianQueueLengthInMeters="6.03" percentileQueueLengthInMeters="6.03"/>
        <edge id=":C_5" samples="11" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.96" medianQueueLengthInMeters="16.92" percentileQueueLengthInMeters="20.91"/>
        <edge id=":C_9" samples="31" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="16.11" medianQueueLengthInMeters="15.96" percentileQueueLengthInMeters="16.00"/>
        <edge id=":C_12" samples="9" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="8.95" medianQueueLengthInMeters="8.69" percentileQueueLengthInMeters="8.92"/>
        <edge id="E_in" samples="392" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="24.98" medianQueueLengthInMeters="8.30" percentileQueueLengthInMeters="19.56"/>
        <edge id="N_in" samples="340" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="16.00" medianQueueLengthInMeters="5.14" percentileQueueLengthInMeters="15.57"/>
        <edge id="S_in" samples="280" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="22.82" medianQueueLengthInMeters="7.89" percentileQueueLengthInMeters="22.29"/>
        <edge id="W_in" samples="329" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="13.93" medianQueueLengthInMeters="7.13" percentileQueueLengthInMeters="12.86"/>
    </interval>
    <interval begin="240.00" end="300.00">
        <edge id=":C_1" samples="16" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="18.53" medianQueueLengthInMeters="17.87" percentileQueueLengthInMeters="18.44"/>
        <edge id=":C_11" samples="19" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="10.85" medianQueueLengthInMeters="10.32" percentileQueueLengthInMeters="10.82"/>
        <edge id="E_in" samples="65" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.22" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.17"/>
        <edge id="N_in" samples="232" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="33.20" medianQueueLengthInMeters="6.10" percentileQueueLengthInMeters="33.12"/>
        <edge id="S_in" samples="169" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="16.18" medianQueueLengthInMeters="5.30" percentileQueueLengthInMeters="16.02"/>
        <edge id="W_in" samples="91" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.24" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.15"/>
    </interval>
    <interval begin="300.00" end="340.80">
        <edge id=":C_7" samples="1" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.89" medianQueueLengthInMeters="19.89" percentileQueueLengthInMeters="19.89"/>
        <edge id="E_in" samples="138" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="13.89" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="13.26"/>
        <edge id="N_in" samples="220" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="24.87" medianQueueLengthInMeters="12.69" percentileQueueLengthInMeters="23.09"/>
        <edge id="S_in" samples="247" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="17.90" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="13.10"/>
        <edge id="W_in" samples="280" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="24.98" medianQueueLengthInMeters="12.50" percentileQueueLengthInMeters="22.75"/>
    </interval>
</queue-export>
