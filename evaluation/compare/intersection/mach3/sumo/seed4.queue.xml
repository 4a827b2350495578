<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-17T09:43:05.026083+00:00 by Eclipse SUMO libsumo 1.28.0
<libsumoConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/libsumoConfiguration.xsd">

    <input>
        <net-file value="/tmp/wtcmp/networks/intersection.net.xml"/>
        <route-files value="/tmp/wtcmp/routes/intersection.rou.xml,/tmp/mach3-sumo-27zuxwhl/intersection.background.rou.xml"/>
    </input>

    <output>
        <queue-output value="/tmp/wtcmp/evaluation/compare/intersection/mach3/sumo/seed4.queue.xml"/>
        <queue-output.aggregation value="60"/>
        <queue-output.percentile value="95"/>
        <tripinfo-output value="/tmp/wtcmp/evaluation/compare/intersection/mach3/sumo/seed4.tripinfo.xml"/>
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
        <device.ssm.file value="/tmp/wtcmp/evaluation/compare/intersection/mach3/sumo/seed4.ssm.xml"/>
    </ssm_device>

    <random_number>
        <seed value="4"/>
    </random_number>

</libsumoConfiguration>
-->

<queue-export xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/queue_file.xsd">
    <interval begin="0.00" end="60.00">
        <edge id=":C_0" samples="4" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.98" medianQueueLengthInMeters="11.83" percentileQueueLengthInMeters="11.97"/>
        <edge id=":C_1" samples="31" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.92" medianQueueLengthInMeters="16.25" percentileQueueLengthInMeters="20.75"/>
        <edge id=":C_7" samples="6" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="18.80" medianQueueLengthInMeters="17.52" percentileQueueLengthInMeters="18.76"/>
        <edge id=":C_9" samples="5" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="17.74" medianQueueLengthInMeters="17.59" percentileQueueLengthInMeters="17.73"/>
        <edge id=":C_12" samples="10" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="6.18" medianQueueLengthInMeters="5.95" percentileQueueLengthInMeters="6.14"/>
        <edge id="E_in" samples="325" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="17.41" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="16.12"/>
        <edge id="N_in" samples="273" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="13.96" medianQueueLengthInMeters="12.52" percentileQueueLengthInMeters="13.32"/>
        <edge id="S_in" samples="374" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="13.88" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="13.00"/>
        <edge id="W_in" samples="289" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="13.96" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="12.93"/>
    </interval>
    <interval begin="60.00" end="120.00">
        <edge id=":C_0" samples="6" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="7.37" medianQueueLengthInMeters="7.37" percentileQueueLengthInMeters="7.37"/>
        <edge id=":C_1" samples="2" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="21.43" medianQueueLengthInMeters="21.36" percentileQueueLengthInMeters="21.42"/>
        <edge id=":C_4" samples="5" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="9.85" medianQueueLengthInMeters="9.73" percentileQueueLengthInMeters="9.83"/>
        <edge id=":C_7" samples="16" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="14.30" medianQueueLengthInMeters="13.85" percentileQueueLengthInMeters="14.26"/>
        <edge id=":C_8" samples="9" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="9.26" medianQueueLengthInMeters="9.15" percentileQueueLengthInMeters="9.24"/>
        <edge id=":C_12" samples="23" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="7.94" medianQueueLengthInMeters="7.37" percentileQueueLengthInMeters="7.86"/>
        <edge id="E_in" samples="637" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="19.28" medianQueueLengthInMeters="10.29" percentileQueueLengthInMeters="15.61"/>
        <edge id="N_in" samples="522" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="27.70" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="24.52"/>
        <edge id="S_in" samples="291" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="13.89" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="12.65"/>
        <edge id="W_in" samples="429" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.60" maxQueueLengthInMeters="29.14" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="25.09"/>
    </interval>
    <interval begin="120.00" end="180.00">
        <edge id=":C_0" samples="8" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="6.22" medianQueueLengthInMeters="6.03" percentileQueueLengthInMeters="6.18"/>
        <edge id=":C_1" samples="20" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="17.89" medianQueueLengthInMeters="16.31" percentileQueueLengthInMeters="17.81"/>
        <edge id=":C_3" samples="30" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="14.15" medianQueueLengthInMeters="12.79" percentileQueueLengthInMeters="13.98"/>
        <edge id=":C_4" samples="12" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="10.80" medianQueueLengthInMeters="10.56" percentileQueueLengthInMeters="10.74"/>
        <edge id=":C_5" samples="59" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.99" medianQueueLengthInMeters="18.78" percentileQueueLengthInMeters="20.94"/>
        <edge id=":C_9" samples="36" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="15.06" medianQueueLengthInMeters="15.00" percentileQueueLengthInMeters="15.00"/>
        <edge id=":C_11" samples="12" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="14.31" medianQueueLengthInMeters="13.87" percentileQueueLengthInMeters="14.29"/>
        <edge id=":C_12" samples="9" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="10.89" medianQueueLengthInMeters="8.07" percentileQueueLengthInMeters="9.81"/>
        <edge id="E_in" samples="513" maxQueueLengthInVehicles="6.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="5.00" maxQueueLengthInMeters="71.97" medianQueueLengthInMeters="12.37" percentileQueueLengthInMeters="69.79"/>
        <edge id="N_in" samples="732" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="35.87" medianQueueLengthInMeters="12.92" percentileQueueLengthInMeters="31.09"/>
        <edge id="S_in" samples="699" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="34.60" medianQueueLengthInMeters="14.10" percentileQueueLengthInMeters="25.96"/>
        <edge id="W_in" samples="750" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="45.46" medianQueueLengthInMeters="14.34" percentileQueueLengthInMeters="27.31"/>
    </interval>
    <interval begin="180.00" end="240.00">
        <edge id=":C_0" samples="36" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.03" medianQueueLengthInMeters="8.48" percentileQueueLengthInMeters="11.01"/>
        <edge id=":C_1" samples="8" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.51" medianQueueLengthInMeters="19.45" percentileQueueLengthInMeters="19.50"/>
        <edge id=":C_4" samples="22" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="9.73" medianQueueLengthInMeters="9.44" percentileQueueLengthInMeters="9.73"/>
        <edge id=":C_5" samples="27" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.99" medianQueueLengthInMeters="18.28" percentileQueueLengthInMeters="19.92"/>
        <edge id=":C_7" samples="117" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.98" medianQueueLengthInMeters="13.92" percentileQueueLengthInMeters="19.10"/>
        <edge id=":C_8" samples="58" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.39" medianQueueLengthInMeters="7.37" percentileQueueLengthInMeters="10.96"/>
        <edge id=":C_9" samples="21" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="18.52" medianQueueLengthInMeters="18.19" percentileQueueLengthInMeters="18.46"/>
        <edge id=":C_11" samples="2" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="16.08" medianQueueLengthInMeters="16.04" percentileQueueLengthInMeters="16.07"/>
        <edge id=":C_12" samples="77" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.40" medianQueueLengthInMeters="9.65" percentileQueueLengthInMeters="10.96"/>
        <edge id=":C_13" samples="86" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.98" medianQueueLengthInMeters="15.84" percentileQueueLengthInMeters="20.58"/>
        <edge id=":C_15" samples="32" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.97" medianQueueLengthInMeters="18.85" percentileQueueLengthInMeters="19.86"/>
        <edge id="E_in" samples="766" maxQueueLengthInVehicles="7.00" medianQueueLengthInVehicles="4.00" percentileQueueLengthInVehicles="6.00" maxQueueLengthInMeters="67.47" medianQueueLengthInMeters="43.81" percentileQueueLengthInMeters="64.19"/>
        <edge id="N_in" samples="784" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="35.00" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="26.05"/>
        <edge id="S_in" samples="732" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="30.10" medianQueueLengthInMeters="19.16" percentileQueueLengthInMeters="28.11"/>
        <edge id="W_in" samples="954" maxQueueLengthInVehicles="4.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="37.56" medianQueueLengthInMeters="20.49" percentileQueueLengthInMeters="29.89"/>
    </interval>
    <interval begin="240.00" end="300.00">
        <edge id=":C_1" samples="17" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.85" medianQueueLengthInMeters="18.61" percentileQueueLengthInMeters="19.80"/>
        <edge id=":C_7" samples="14" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="18.34" medianQueueLengthInMeters="17.82" percentileQueueLengthInMeters="18.31"/>
        <edge id=":C_12" samples="12" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="9.69" medianQueueLengthInMeters="9.55" percentileQueueLengthInMeters="9.65"/>
        <edge id=":C_15" samples="4" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="18.59" medianQueueLengthInMeters="18.47" percentileQueueLengthInMeters="18.58"/>
        <edge id="E_in" samples="697" maxQueueLengthInVehicles="4.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="4.00" maxQueueLengthInMeters="35.92" medianQueueLengthInMeters="13.59" percentileQueueLengthInMeters="32.34"/>
        <edge id="N_in" samples="613" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="38.00" medianQueueLengthInMeters="14.28" percentileQueueLengthInMeters="31.32"/>
        <edge id="S_in" samples="587" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="25.70" medianQueueLengthInMeters="5.22" percentileQueueLengthInMeters="15.82"/>
        <edge id="W_in" samples="950" maxQueueLengthInVehicles="5.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="5.00" maxQueueLengthInMeters="52.76" medianQueueLengthInMeters="21.74" percentileQueueLengthInMeters="47.64"/>
    </interval>
    <interval begin="300.00" end="360.00">
        <edge id=":C_0" samples="18" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="10.57" medianQueueLengthInMeters="7.37" percentileQueueLengthInMeters="10.50"/>
        <edge id=":C_4" samples="46" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="10.53" medianQueueLengthInMeters="6.87" percentileQueueLengthInMeters="10.39"/>
        <edge id=":C_7" samples="34" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.97" medianQueueLengthInMeters="10.21" percentileQueueLengthInMeters="18.75"/>
        <edge id=":C_9" samples="33" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="21.43" medianQueueLengthInMeters="12.95" percentileQueueLengthInMeters="16.34"/>
        <edge id=":C_15" samples="15" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="13.90" medianQueueLengthInMeters="13.58" percentileQueueLengthInMeters="13.85"/>
        <edge id="E_in" samples="901" maxQueueLengthInVehicles="5.00" medianQueueLengthInVehicles="3.00" percentileQueueLengthInVehicles="4.00" maxQueueLengthInMeters="60.16" medianQueueLengthInMeters="22.45" percentileQueueLengthInMeters="35.46"/>
        <edge id="N_in" samples="692" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="59.14" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="28.77"/>
        <edge id="S_in" samples="604" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="14.00" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="12.92"/>
        <edge id="W_in" samples="960" maxQueueLengthInVehicles="5.00" medianQueueLengthInVehicles="3.00" percentileQueueLengthInVehicles="5.00" maxQueueLengthInMeters="51.72" medianQueueLengthInMeters="22.21" percentileQueueLengthInMeters="45.50"/>
    </interval>
    <interval begin="360.00" end="390.90">
        <edge id=":C_7" samples="1" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="16.11" medianQueueLengthInMeters="16.11" percentileQueueLengthInMeters="16.11"/>
        <edge id=":C_11" samples="17" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="17.82" medianQueueLengthInMeters="17.70" percentileQueueLengthInMeters="17.75"/>
        <edge id=":C_15" samples="1" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="15.98" medianQueueLengthInMeters="15.98" percentileQueueLengthInMeters="15.98"/>
        <edge id="E_in" samples="321" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="21.32" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="13.22"/>
        <edge id="N_in" samples="307" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="13.82" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="12.61"/>
        <edge id="S_in" samples="275" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="14.05" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="12.98"/>
        <edge id="W_in" samples="345" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="17.13" medianQueueLengthInMeters="12.61" percentileQueueLengthInMeters="15.36"/>
    </interval>
</queue-export>
