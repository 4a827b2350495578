<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-20T01:00:59.730261+00:00 by Eclipse SUMO libsumo 1.28.0
<libsumoConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/libsumoConfiguration.xsd">

    <input>
        <net-file value="/work/main/networks/intersection.net.xml"/>
        <route-files value="/work/main/routes/intersection.rou.xml,/tmp/mach3-sumo-8xeqmoiw/intersection.background.rou.xml"/>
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
        <edge id=":C_0" samples="8" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="6.98" medianQueueLengthInMeters="6.80" percentileQueueLengthInMeters="6.97"/>
        <edge id=":C_5" samples="17" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.19" medianQueueLengthInMeters="19.05" percentileQueueLengthInMeters="19.13"/>
        <edge id=":C_11" samples="41" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="18.82" medianQueueLengthInMeters="16.94" percentileQueueLengthInMeters="18.80"/>
        <edge id=":C_12" samples="22" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="9.73" medianQueueLengthInMeters="9.67" percentileQueueLengthInMeters="9.73"/>
        <edge id="E_in" samples="302" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="39.11" medianQueueLengthInMeters="8.29" percentileQueueLengthInMeters="21.66"/>
        <edge id="N_in" samples="355" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="19.66" medianQueueLengthInMeters="11.39" percentileQueueLengthInMeters="18.33"/>
        <edge id="S_in" samples="352" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="53.87" medianQueueLengthInMeters="13.00" percentileQueueLengthInMeters="53.72"/>
        <edge id="W_in" samples="143" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="17.14" medianQueueLengthInMeters="5.15" percentileQueueLengthInMeters="17.13"/>
    </interval>
    <interval begin="60.00" end="120.00">
        <edge id=":C_1" samples="11" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="16.13" medianQueueLengthInMeters="15.46" percentileQueueLengthInMeters="16.06"/>
        <edge id="E_in" samples="90" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="15.34" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.23"/>
        <edge id="N_in" samples="199" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="24.87" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="23.65"/>
        <edge id="S_in" samples="233" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="15.88" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="15.46"/>
        <edge id="W_in" samples="189" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="32.68" medianQueueLengthInMeters="5.51" percentileQueueLengthInMeters="15.96"/>
    </interval>
    <interval begin="120.00" end="180.00">
        <edge id=":C_7" samples="17" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.96" medianQueueLengthInMeters="19.96" percentileQueueLengthInMeters="19.96"/>
        <edge id=":C_11" samples="31" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="17.85" medianQueueLengthInMeters="17.70" percentileQueueLengthInMeters="17.73"/>
        <edge id=":C_15" samples="16" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.60" medianQueueLengthInMeters="19.44" percentileQueueLengthInMeters="19.54"/>
        <edge id="E_in" samples="292" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="13.91" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="12.91"/>
        <edge id="N_in" samples="292" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="13.93" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="12.91"/>
        <edge id="S_in" samples="195" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="13.90" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="13.00"/>
        <edge id="W_in" samples="394" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="25.96" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="18.55"/>
    </interval>
    <interval begin="180.00" end="240.00">
        <edge id="E_in" samples="223" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="26.04" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="25.34"/>
        <edge id="N_in" samples="170" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="16.99" medianQueueLengthInMeters="12.49" percentileQueueLengthInMeters="16.62"/>
        <edge id="S_in" samples="162" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="74.99" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="62.04"/>
        <edge id="W_in" samples="95" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="29.01" medianQueueLengthInMeters="5.11" percentileQueueLengthInMeters="28.93"/>
    </interval>
    <interval begin="240.00" end="300.00">
        <edge id=":C_0" samples="1" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="7.37" medianQueueLengthInMeters="7.37" percentileQueueLengthInMeters="7.37"/>
        <edge id=":C_7" samples="12" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="18.70" medianQueueLengthInMeters="18.40" percentileQueueLengthInMeters="18.63"/>
        <edge id=":C_8" samples="15" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="10.48" medianQueueLengthInMeters="10.25" percentileQueueLengthInMeters="10.43"/>
        <edge id=":C_13" samples="9" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.51" medianQueueLengthInMeters="19.06" percentileQueueLengthInMeters="19.46"/>
        <edge id="E_in" samples="189" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="27.28" medianQueueLengthInMeters="12.52" percentileQueueLengthInMeters="27.20"/>
        <edge id="N_in" samples="117" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="14.00" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="13.39"/>
        <edge id="S_in" samples="230" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="52.76" medianQueueLengthInMeters="6.36" percentileQueueLengthInMeters="31.63"/>
        <edge id="W_in" samples="157" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.20" maxQueueLengthInMeters="18.73" medianQueueLengthInMeters="7.59" percentileQueueLengthInMeters="18.17"/>
    </interval>
    <interval begin="300.00" end="353.30">
        <edge id=":C_9" samples="10" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="8.04" medianQueueLengthInMeters="7.79" percentileQueueLengthInMeters="8.00"/>
        <edge id=":C_11" samples="9" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="17.13" medianQueueLengthInMeters="16.89" percentileQueueLengthInMeters="17.10"/>
        <edge id=":C_12" samples="3" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="10.54" medianQueueLengthInMeters="9.73" percentileQueueLengthInMeters="10.46"/>
        <edge id="E_in" samples="325" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="20.54" medianQueueLengthInMeters="8.71" percentileQueueLengthInMeters="13.32"/>
        <edge id="N_in" samples="178" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="14.07" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="13.53"/>
        <edge id="S_in" samples="415" maxQueueLengthInVehicles="4.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="4.00" maxQueueLengthInMeters="58.05" medianQueueLengthInMeters="23.33" percentileQueueLengthInMeters="45.55"/>
        <edge id="W_in" samples="313" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="25.56" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="24.39"/>
    </interval>
</queue-export>
