<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-20T01:04:05.541583+00:00 by Eclipse SUMO libsumo 1.28.0
<libsumoConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/libsumoConfiguration.xsd">

    <input>
        <net-file value="/work/main/networks/intersection.net.xml"/>
        <route-files value="/work/main/routes/intersection.rou.xml,/tmp/mach3-sumo-l1_u653x/intersection.background.rou.xml"/>
    </input>

    <output>
        <queue-output value="/work/main/evaluation/compare/intersection/mach3/sumo/seed4.queue.xml"/>
        <queue-output.aggregation value="60"/>
        <queue-output.percentile value="95"/>
        <tripinfo-output value="/work/main/evaluation/compare/intersection/mach3/sumo/seed4.tripinfo.xml"/>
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
        <device.ssm.file value="/work/main/evaluation/compare/intersection/mach3/sumo/seed4.ssm.xml"/>
    </ssm_device>

    <random_number>
        <seed value="4"/>
    </random_number>

</libsumoConfiguration>
-->

<queue-export xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/queue_file.xsd">
    <interval begin="0.00" end="60.00">
        <edge id=":C_0" samples="10" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.91" medianQueueLengthInMeters="11.62" percentileQueueLengthInMeters="11.88"/>
        <edge id=":C_1" samples="39" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="17.09" medianQueueLengthInMeters="16.32" percentileQueueLengthInMeters="17.07"/>
        <edge id=":C_7" samples="22" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.89" medianQueueLengthInMeters="18.82" percentileQueueLengthInMeters="19.76"/>
        <edge id=":C_9" samples="7" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="17.91" medianQueueLengthInMeters="17.76" percentileQueueLengthInMeters="17.89"/>
        <edge id=":C_12" samples="14" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="8.58" medianQueueLengthInMeters="8.39" percentileQueueLengthInMeters="8.58"/>
        <edge id="E_in" samples="332" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="18.17" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="16.40"/>
        <edge id="N_in" samples="250" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="13.96" medianQueueLengthInMeters="5.23" percentileQueueLengthInMeters="13.36"/>
        <edge id="S_in" samples="378" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="15.48" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="13.25"/>
        <edge id="W_in" samples="268" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="13.96" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="12.97"/>
    </interval>
    <interval begin="60.00" end="120.00">
        <edge id=":C_0" samples="18" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="9.06" medianQueueLengthInMeters="6.40" percentileQueueLengthInMeters="8.95"/>
        <edge id=":C_1" samples="1" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="21.37" medianQueueLengthInMeters="21.37" percentileQueueLengthInMeters="21.37"/>
        <edge id=":C_4" samples="24" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.42" medianQueueLengthInMeters="10.55" percentileQueueLengthInMeters="11.36"/>
        <edge id=":C_5" samples="6" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.95" medianQueueLengthInMeters="20.76" percentileQueueLengthInMeters="20.93"/>
        <edge id=":C_7" samples="16" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="14.30" medianQueueLengthInMeters="13.83" percentileQueueLengthInMeters="14.24"/>
        <edge id=":C_9" samples="25" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.95" medianQueueLengthInMeters="18.21" percentileQueueLengthInMeters="19.21"/>
        <edge id=":C_12" samples="16" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="6.10" medianQueueLengthInMeters="6.03" percentileQueueLengthInMeters="6.06"/>
        <edge id="E_in" samples="620" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="18.23" medianQueueLengthInMeters="11.30" percentileQueueLengthInMeters="15.82"/>
        <edge id="N_in" samples="439" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="25.90" medianQueueLengthInMeters="5.12" percentileQueueLengthInMeters="24.32"/>
        <edge id="S_in" samples="270" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="14.02" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="12.80"/>
        <edge id="W_in" samples="391" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="27.39" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="25.21"/>
    </interval>
    <interval begin="120.00" end="180.00">
        <edge id=":C_0" samples="4" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="6.03" medianQueueLengthInMeters="5.93" percentileQueueLengthInMeters="6.03"/>
        <edge id=":C_1" samples="103" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.97" medianQueueLengthInMeters="18.75" percentileQueueLengthInMeters="20.43"/>
        <edge id=":C_3" samples="37" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="17.57" medianQueueLengthInMeters="16.46" percentileQueueLengthInMeters="17.49"/>
        <edge id=":C_4" samples="65" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.97" medianQueueLengthInMeters="7.40" percentileQueueLengthInMeters="11.91"/>
        <edge id=":C_5" samples="103" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.97" medianQueueLengthInMeters="17.13" percentileQueueLengthInMeters="20.39"/>
        <edge id=":C_9" samples="30" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="15.08" medianQueueLengthInMeters="15.00" percentileQueueLengthInMeters="15.01"/>
        <edge id=":C_11" samples="61" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.92" medianQueueLengthInMeters="15.39" percentileQueueLengthInMeters="18.02"/>
        <edge id=":C_12" samples="63" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="10.95" medianQueueLengthInMeters="6.74" percentileQueueLengthInMeters="10.90"/>
        <edge id="E_in" samples="493" maxQueueLengthInVehicles="6.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="6.00" maxQueueLengthInMeters="68.24" medianQueueLengthInMeters="13.37" percentileQueueLengthInMeters="67.33"/>
        <edge id="N_in" samples="854" maxQueueLengthInVehicles="4.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="43.46" medianQueueLengthInMeters="13.97" percentileQueueLengthInMeters="32.73"/>
        <edge id="S_in" samples="508" maxQueueLengthInVehicles="4.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="4.00" maxQueueLengthInMeters="35.22" medianQueueLengthInMeters="13.73" percentileQueueLengthInMeters="33.21"/>
        <edge id="W_in" samples="623" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="33.48" medianQueueLengthInMeters="13.98" percentileQueueLengthInMeters="21.59"/>
    </interval>
    <interval begin="180.00" end="240.00">
        <edge id=":C_0" samples="26" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.43" medianQueueLengthInMeters="7.40" percentileQueueLengthInMeters="11.41"/>
        <edge id=":C_1" samples="60" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.97" medianQueueLengthInMeters="20.19" percentileQueueLengthInMeters="20.63"/>
        <edge id=":C_4" samples="20" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="10.09" medianQueueLengthInMeters="9.76" percentileQueueLengthInMeters="10.06"/>
        <edge id=":C_5" samples="72" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.93" medianQueueLengthInMeters="19.43" percentileQueueLengthInMeters="20.59"/>
        <edge id=":C_7" samples="58" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.96" medianQueueLengthInMeters="16.74" percentileQueueLengthInMeters="19.62"/>
        <edge id=":C_8" samples="18" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="10.87" medianQueueLengthInMeters="6.17" percentileQueueLengthInMeters="10.82"/>
        <edge id=":C_9" samples="8" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.93" medianQueueLengthInMeters="20.48" percentileQueueLengthInMeters="20.88"/>
        <edge id=":C_11" samples="62" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.91" medianQueueLengthInMeters="18.42" percentileQueueLengthInMeters="19.64"/>
        <edge id=":C_12" samples="4" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.41" medianQueueLengthInMeters="10.85" percentileQueueLengthInMeters="11.34"/>
        <edge id=":C_15" samples="45" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="18.80" medianQueueLengthInMeters="17.88" percentileQueueLengthInMeters="18.70"/>
        <edge id="E_in" samples="902" maxQueueLengthInVehicles="7.00" medianQueueLengthInVehicles="4.00" percentileQueueLengthInVehicles="6.00" maxQueueLengthInMeters="67.73" medianQueueLengthInMeters="45.30" percentileQueueLengthInMeters="63.85"/>
        <edge id="N_in" samples="590" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="24.58" medianQueueLengthInMeters="12.47" percentileQueueLengthInMeters="15.72"/>
        <edge id="S_in" samples="770" maxQueueLengthInVehicles="5.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="4.00" maxQueueLengthInMeters="39.67" medianQueueLengthInMeters="20.11" percentileQueueLengthInMeters="37.64"/>
        <edge id="W_in" samples="867" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="30.33" medianQueueLengthInMeters="12.60" percentileQueueLengthInMeters="24.32"/>
    </interval>
    <interval begin="240.00" end="300.00">
        <edge id=":C_0" samples="10" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="10.89" medianQueueLengthInMeters="7.37" percentileQueueLengthInMeters="10.37"/>
        <edge id=":C_4" samples="8" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="6.50" medianQueueLengthInMeters="6.23" percentileQueueLengthInMeters="6.47"/>
        <edge id=":C_5" samples="35" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.05" medianQueueLengthInMeters="19.77" percentileQueueLengthInMeters="19.99"/>
        <edge id=":C_7" samples="8" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="18.64" medianQueueLengthInMeters="18.54" percentileQueueLengthInMeters="18.62"/>
        <edge id=":C_12" samples="21" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.07" medianQueueLengthInMeters="10.73" percentileQueueLengthInMeters="11.02"/>
        <edge id="E_in" samples="914" maxQueueLengthInVehicles="5.00" medianQueueLengthInVehicles="3.00" percentileQueueLengthInVehicles="5.00" maxQueueLengthInMeters="49.64" medianQueueLengthInMeters="31.00" percentileQueueLengthInMeters="42.86"/>
        <edge id="N_in" samples="488" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="33.40" medianQueueLengthInMeters="5.11" percentileQueueLengthInMeters="22.90"/>
        <edge id="S_in" samples="615" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="21.58" medianQueueLengthInMeters="12.60" percentileQueueLengthInMeters="20.10"/>
        <edge id="W_in" samples="798" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="34.89" medianQueueLengthInMeters="15.50" percentileQueueLengthInMeters="31.76"/>
    </interval>
    <interval begin="300.00" end="360.00">
        <edge id=":C_0" samples="1" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="4.50" medianQueueLengthInMeters="4.50" percentileQueueLengthInMeters="4.50"/>
        <edge id=":C_1" samples="48" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="18.84" medianQueueLengthInMeters="12.96" percentileQueueLengthInMeters="18.77"/>
        <edge id=":C_4" samples="60" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.46" medianQueueLengthInMeters="6.35" percentileQueueLengthInMeters="9.62"/>
        <edge id=":C_5" samples="16" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="18.26" medianQueueLengthInMeters="18.26" percentileQueueLengthInMeters="18.26"/>
        <edge id=":C_7" samples="329" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="19.93" medianQueueLengthInMeters="13.23" percentileQueueLengthInMeters="18.90"/>
        <edge id=":C_9" samples="473" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.90" medianQueueLengthInMeters="20.45" percentileQueueLengthInMeters="20.45"/>
        <edge id=":C_12" samples="19" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.44" medianQueueLengthInMeters="9.47" percentileQueueLengthInMeters="10.89"/>
        <edge id=":C_13" samples="11" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.19" medianQueueLengthInMeters="18.67" percentileQueueLengthInMeters="19.14"/>
        <edge id=":C_15" samples="28" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="14.52" medianQueueLengthInMeters="14.28" percentileQueueLengthInMeters="14.51"/>
        <edge id="E_in" samples="1012" maxQueueLengthInVehicles="6.00" medianQueueLengthInVehicles="4.00" percentileQueueLengthInVehicles="5.00" maxQueueLengthInMeters="69.88" medianQueueLengthInMeters="35.96" percentileQueueLengthInMeters="56.93"/>
        <edge id="N_in" samples="581" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="21.82" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="13.97"/>
        <edge id="S_in" samples="789" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="21.67" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="13.07"/>
        <edge id="W_in" samples="1001" maxQueueLengthInVehicles="5.00" medianQueueLengthInVehicles="3.00" percentileQueueLengthInVehicles="5.00" maxQueueLengthInMeters="43.60" medianQueueLengthInMeters="30.28" percentileQueueLengthInMeters="38.91"/>
    </interval>
    <interval begin="360.00" end="393.30">
        <edge id=":C_3" samples="27" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.06" medianQueueLengthInMeters="17.70" percentileQueueLengthInMeters="18.89"/>
        <edge id=":C_7" samples="96" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="16.25" medianQueueLengthInMeters="12.65" percentileQueueLengthInMeters="16.24"/>
        <edge id=":C_9" samples="219" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="21.49" medianQueueLengthInMeters="20.45" percentileQueueLengthInMeters="21.27"/>
        <edge id="E_in" samples="643" maxQueueLengthInVehicles="5.00" medianQueueLengthInVehicles="3.00" percentileQueueLengthInVehicles="5.00" maxQueueLengthInMeters="38.17" medianQueueLengthInMeters="29.34" percentileQueueLengthInMeters="36.71"/>
        <edge id="N_in" samples="421" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="13.99" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="12.77"/>
        <edge id="S_in" samples="501" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="21.57" medianQueueLengthInMeters="12.60" percentileQueueLengthInMeters="20.37"/>
        <edge id="W_in" samples="640" maxQueueLengthInVehicles="5.00" medianQueueLengthInVehicles="3.00" percentileQueueLengthInVehicles="5.00" maxQueueLengthInMeters="36.68" medianQueueLengthInMeters="23.05" percentileQueueLengthInMeters="35.20"/>
    </interval>
</queue-export>
