<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-17T09:42:50.034766+00:00 by Eclipse SUMO libsumo 1.28.0
<libsumoConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/libsumoConfiguration.xsd">

    <input>
        <net-file value="/tmp/wtcmp/networks/intersection.net.xml"/>
        <route-files value="/tmp/wtcmp/routes/intersection.rou.xml,/tmp/mach3-sumo-27zuxwhl/intersection.background.rou.xml"/>
    </input>

    <output>
        <queue-output value="/tmp/wtcmp/evaluation/compare/intersection/mach3/sumo/seed3.queue.xml"/>
        <queue-output.aggregation value="60"/>
        <queue-output.percentile value="95"/>
        <tripinfo-output value="/tmp/wtcmp/evaluation/compare/intersection/mach3/sumo/seed3.tripinfo.xml"/>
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
        <device.ssm.file value="/tmp/wtcmp/evaluation/compare/intersection/mach3/sumo/seed3.ssm.xml"/>
    </ssm_device>

    <random_number>
        <seed value="3"/>
    </random_number>

</libsumoConfiguration>
-->

<queue-export xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/queue_file.xsd">
    <interval begin="0.00" end="60.00">
        <edge id=":C_0" samples="16" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="10.02" medianQueueLengthInMeters="9.73" percentileQueueLengthInMeters="9.96"/>
        <edge id="E_in" samples="176" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="14.02" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="13.21"/>
        <edge id="N_in" samples="201" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="18.98" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="12.78"/>
        <edge id="S_in" samples="213" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="19.44" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="13.22"/>
        <edge id="W_in" samples="189" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="17.31" medianQueueLengthInMeters="12.81" percentileQueueLengthInMeters="16.45"/>
    </interval>
    <interval begin="60.00" end="120.00">
        <edge id=":C_3" samples="24" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="18.67" medianQueueLengthInMeters="12.93" percentileQueueLengthInMeters="18.35"/>
        <edge id=":C_7" samples="11" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.45" medianQueueLengthInMeters="20.14" percentileQueueLengthInMeters="20.42"/>
        <edge id=":C_11" samples="71" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="18.77" medianQueueLengthInMeters="14.52" percentileQueueLengthInMeters="15.47"/>
        <edge id=":C_12" samples="13" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="10.65" medianQueueLengthInMeters="10.55" percentileQueueLengthInMeters="10.62"/>
        <edge id=":C_15" samples="31" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.97" medianQueueLengthInMeters="17.73" percentileQueueLengthInMeters="19.84"/>
        <edge id="E_in" samples="178" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="6.43" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="6.23"/>
        <edge id="N_in" samples="381" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="41.84" medianQueueLengthInMeters="12.49" percentileQueueLengthInMeters="25.11"/>
        <edge id="S_in" samples="474" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="31.57" medianQueueLengthInMeters="20.17" percentileQueueLengthInMeters="26.46"/>
        <edge id="W_in" samples="623" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="27.42" medianQueueLengthInMeters="9.79" percentileQueueLengthInMeters="21.55"/>
    </interval>
    <interval begin="120.00" end="180.00">
        <edge id=":C_3" samples="7" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.92" medianQueueLengthInMeters="19.62" percentileQueueLengthInMeters="19.89"/>
        <edge id=":C_4" samples="32" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="10.94" medianQueueLengthInMeters="6.20" percentileQueueLengthInMeters="10.84"/>
        <edge id=":C_5" samples="30" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.71" medianQueueLengthInMeters="17.33" percentileQueueLengthInMeters="18.85"/>
        <edge id=":C_7" samples="10" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.93" medianQueueLengthInMeters="19.33" percentileQueueLengthInMeters="19.87"/>
        <edge id=":C_9" samples="3" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="18.16" medianQueueLengthInMeters="18.04" percentileQueueLengthInMeters="18.15"/>
        <edge id=":C_11" samples="52" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="18.80" medianQueueLengthInMeters="17.93" percentileQueueLengthInMeters="18.78"/>
        <edge id=":C_12" samples="9" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.21" medianQueueLengthInMeters="4.98" percentileQueueLengthInMeters="5.18"/>
        <edge id=":C_15" samples="74" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.84" medianQueueLengthInMeters="13.37" percentileQueueLengthInMeters="19.44"/>
        <edge id="E_in" samples="517" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="23.99" medianQueueLengthInMeters="9.59" percentileQueueLengthInMeters="17.32"/>
        <edge id="N_in" samples="734" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="24.98" medianQueueLengthInMeters="7.52" percentileQueueLengthInMeters="23.15"/>
        <edge id="S_in" samples="678" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="41.42" medianQueueLengthInMeters="12.76" percentileQueueLengthInMeters="23.65"/>
        <edge id="W_in" samples="949" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="27.98" medianQueueLengthInMeters="12.76" percentileQueueLengthInMeters="23.63"/>
    </interval>
    <interval begin="180.00" end="240.00">
        <edge id=":C_0" samples="11" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="10.26" medianQueueLengthInMeters="10.18" percentileQueueLengthInMeters="10.25"/>
        <edge id=":C_4" samples="15" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.36" medianQueueLengthInMeters="10.89" percentileQueueLengthInMeters="11.31"/>
        <edge id=":C_8" samples="33" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.45" medianQueueLengthInMeters="5.43" percentileQueueLengthInMeters="11.04"/>
        <edge id=":C_11" samples="16" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="14.23" medianQueueLengthInMeters="13.54" percentileQueueLengthInMeters="14.14"/>
        <edge id=":C_13" samples="7" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.93" medianQueueLengthInMeters="19.55" percentileQueueLengthInMeters="20.56"/>
        <edge id="E_in" samples="263" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="28.64" medianQueueLengthInMeters="11.57" percentileQueueLengthInMeters="27.82"/>
        <edge id="N_in" samples="369" maxQueueLengthInVehicles="4.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="38.94" medianQueueLengthInMeters="12.91" percentileQueueLengthInMeters="34.49"/>
        <edge id="S_in" samples="630" maxQueueLengthInVehicles="4.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="42.70" medianQueueLengthInMeters="18.94" percentileQueueLengthInMeters="34.27"/>
        <edge id="W_in" samples="265" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="48.21" medianQueueLengthInMeters="11.72" percentileQueueLengthInMeters="37.30"/>
    </interval>
    <interval begin="240.00" end="300.00">
        <edge id=":C_3" samples="66" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.28" medianQueueLengthInMeters="17.17" percentileQueueLengthInMeters="19.06"/>
        <edge id=":C_4" samples="8" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="6.80" medianQueueLengthInMeters="6.62" percentileQueueLengthInMeters="6.78"/>
        <edge id=":C_8" samples="7" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="10.85" medianQueueLengthInMeters="6.20" percentileQueueLengthInMeters="10.51"/>
        <edge id=":C_11" samples="15" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="17.26" medianQueueLengthInMeters="16.67" percentileQueueLengthInMeters="17.22"/>
        <edge id=":C_15" samples="15" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.14" medianQueueLengthInMeters="16.08" percentileQueueLengthInMeters="19.04"/>
        <edge id="E_in" samples="905" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="26.67" medianQueueLengthInMeters="15.05" percentileQueueLengthInMeters="23.88"/>
        <edge id="N_in" samples="895" maxQueueLengthInVehicles="6.00" medianQueueLengthInVehicles="4.00" percentileQueueLengthInVehicles="5.00" maxQueueLengthInMeters="56.68" medianQueueLengthInMeters="33.47" percentileQueueLengthInMeters="48.32"/>
        <edge id="S_in" samples="1110" maxQueueLengthInVehicles="4.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="43.65" medianQueueLengthInMeters="20.10" percentileQueueLengthInMeters="30.34"/>
        <edge id="W_in" samples="775" maxQueueLengthInVehicles="4.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="4.00" maxQueueLengthInMeters="42.86" medianQueueLengthInMeters="21.63" percentileQueueLengthInMeters="37.59"/>
    </interval>
    <interval begin="300.00" end="360.00">
        <edge id=":C_1" samples="17" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.43" medianQueueLengthInMeters="19.42" percentileQueueLengthInMeters="19.42"/>
        <edge id=":C_3" samples="4" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.97" medianQueueLengthInMeters="19.29" percentileQueueLengthInMeters="19.95"/>
        <edge id=":C_4" samples="24" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="10.93" medianQueueLengthInMeters="8.80" percentileQueueLengthInMeters="9.71"/>
        <edge id=":C_7" samples="15" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.25" medianQueueLengthInMeters="18.25" percentileQueueLengthInMeters="19.18"/>
        <edge id=":C_8" samples="10" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.19" medianQueueLengthInMeters="11.06" percentileQueueLengthInMeters="11.17"/>
        <edge id=":C_9" samples="14" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.39" medianQueueLengthInMeters="20.33" percentileQueueLengthInMeters="20.36"/>
        <edge id=":C_15" samples="14" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="18.79" medianQueueLengthInMeters="17.51" percentileQueueLengthInMeters="18.47"/>
        <edge id="E_in" samples="549" maxQueueLengthInVehicles="4.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="4.00" maxQueueLengthInMeters="30.95" medianQueueLengthInMeters="12.59" percentileQueueLengthInMeters="29.23"/>
        <edge id="N_in" samples="935" maxQueueLengthInVehicles="5.00" medianQueueLengthInVehicles="3.00" percentileQueueLengthInVehicles="5.00" maxQueueLengthInMeters="55.53" medianQueueLengthInMeters="31.41" percentileQueueLengthInMeters="49.59"/>
        <edge id="S_in" samples="924" maxQueueLengthInVehicles="5.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="4.00" maxQueueLengthInMeters="53.47" medianQueueLengthInMeters="24.64" percentileQueueLengthInMeters="45.11"/>
        <edge id="W_in" samples="835" maxQueueLengthInVehicles="5.00" medianQueueLengthInVehicles="3.00" percentileQueueLengthInVehicles="4.00" maxQueueLengthInMeters="49.46" medianQueueLengthInMeters="25.49" percentileQueueLengthInMeters="46.20"/>
    </interval>
    <interval begin="360.00" end="388.10">
        <edge id=":C_3" samples="30" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.92" medianQueueLengthInMeters="19.55" percentileQueueLengthInMeters="19.76"/>
        <edge id=":C_11" samples="21" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.84" medianQueueLengthInMeters="19.39" percentileQueueLengthInMeters="19.79"/>
        <edge id="E_in" samples="108" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.25" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.11"/>
        <edge id="N_in" samples="381" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="21.38" medianQueueLengthInMeters="12.61" percentileQueueLengthInMeters="20.14"/>
        <edge id="S_in" samples="227" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="13.96" medianQueueLengthInMeters="11.71" percentileQueueLengthInMeters="13.31"/>
        <edge id="W_in" samples="289" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="14.00" medianQueueLengthInMeters="12.29" percentileQueueLengthInMeters="13.47"/>
    </interval>
</queue-export>
