<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-20T01:02:27.406761+00:00 by Eclipse SUMO libsumo 1.28.0
<libsumoConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/libsumoConfiguration.xsd">

    <input>
        <net-file value="/work/main/networks/intersection.net.xml"/>
        <route-files value="/work/main/routes/intersection.rou.xml,/tmp/mach3-sumo-l1_u653x/intersection.background.rou.xml"/>
    </input>

    <output>
        <queue-output value="/work/main/evaluation/compare/intersection/mach3/sumo/seed1.queue.xml"/>
        <queue-output.aggregation value="60"/>
        <queue-output.percentile value="95"/>
        <tripinfo-output value="/work/main/evaluation/compare/intersection/mach3/sumo/seed1.tripinfo.xml"/>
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
        <device.ssm.file value="/work/main/evaluation/compare/intersection/mach3/sumo/seed1.ssm.xml"/>
    </ssm_device>

    <random_number>
        <seed value="1"/>
    </random_number>

</libsumoConfiguration>
-->

<queue-export xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/queue_file.xsd">
    <interval begin="0.00" end="60.00">
        <edge id=":C_4" samples="3" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="10.84" medianQueueLengthInMeters="10.74" percentileQueueLengthInMeters="10.83"/>
        <edge id="E_in" samples="87" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.21" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.17"/>
        <edge id="N_in" samples="143" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.24" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.12"/>
        <edge id="S_in" samples="248" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="16.73" medianQueueLengthInMeters="10.54" percentileQueueLengthInMeters="15.45"/>
        <edge id="W_in" samples="193" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="18.22" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="13.69"/>
    </interval>
    <interval begin="60.00" end="120.00">
        <edge id=":C_4" samples="2" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="10.94" medianQueueLengthInMeters="9.74" percentileQueueLengthInMeters="10.82"/>
        <edge id=":C_8" samples="9" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="6.30" medianQueueLengthInMeters="6.05" percentileQueueLengthInMeters="6.28"/>
        <edge id=":C_11" samples="39" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="16.09" medianQueueLengthInMeters="13.42" percentileQueueLengthInMeters="13.60"/>
        <edge id=":C_15" samples="8" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="15.99" medianQueueLengthInMeters="14.43" percentileQueueLengthInMeters="15.51"/>
        <edge id="E_in" samples="408" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="31.07" medianQueueLengthInMeters="10.32" percentileQueueLengthInMeters="26.23"/>
        <edge id="N_in" samples="40" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.23" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.18"/>
        <edge id="S_in" samples="187" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="22.91" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="19.60"/>
        <edge id="W_in" samples="223" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.90" maxQueueLengthInMeters="14.01" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="13.06"/>
    </interval>
    <interval begin="120.00" end="180.00">
        <edge id=":C_7" samples="64" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="17.11" medianQueueLengthInMeters="15.22" percentileQueueLengthInMeters="17.02"/>
        <edge id=":C_8" samples="1" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="10.84" medianQueueLengthInMeters="10.84" percentileQueueLengthInMeters="10.84"/>
        <edge id=":C_9" samples="4" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.89" medianQueueLengthInMeters="19.70" percentileQueueLengthInMeters="19.87"/>
        <edge id=":C_11" samples="22" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="18.72" medianQueueLengthInMeters="16.06" percentileQueueLengthInMeters="17.16"/>
        <edge id=":C_12" samples="8" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="10.87" medianQueueLengthInMeters="10.45" percentileQueueLengthInMeters="10.83"/>
        <edge id=":C_15" samples="34" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.94" medianQueueLengthInMeters="17.85" percentileQueueLengthInMeters="18.35"/>
        <edge id="E_in" samples="917" maxQueueLengthInVehicles="4.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="4.00" maxQueueLengthInMeters="48.05" medianQueueLengthInMeters="14.42" percentileQueueLengthInMeters="34.79"/>
        <edge id="N_in" samples="703" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="17.73" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="15.85"/>
        <edge id="S_in" samples="794" maxQueueLengthInVehicles="4.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="33.77" medianQueueLengthInMeters="14.20" percentileQueueLengthInMeters="30.44"/>
        <edge id="W_in" samples="651" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="30.06" medianQueueLengthInMeters="10.44" percentileQueueLengthInMeters="26.97"/>
    </interval>
    <interval begin="180.00" end="240.00">
        <edge id=":C_0" samples="11" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.05" medianQueueLengthInMeters="10.99" percentileQueueLengthInMeters="11.03"/>
        <edge id=":C_1" samples="24" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.37" medianQueueLengthInMeters="18.25" percentileQueueLengthInMeters="19.23"/>
        <edge id=":C_3" samples="42" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.62" medianQueueLengthInMeters="18.06" percentileQueueLengthInMeters="19.61"/>
        <edge id=":C_5" samples="4" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.94" medianQueueLengthInMeters="20.78" percentileQueueLengthInMeters="20.93"/>
        <edge id=":C_7" samples="20" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="16.11" medianQueueLengthInMeters="14.53" percentileQueueLengthInMeters="16.08"/>
        <edge id=":C_11" samples="30" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.44" medianQueueLengthInMeters="17.53" percentileQueueLengthInMeters="19.80"/>
        <edge id=":C_13" samples="41" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.88" medianQueueLengthInMeters="19.57" percentileQueueLengthInMeters="19.69"/>
        <edge id=":C_15" samples="45" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.81" medianQueueLengthInMeters="14.11" percentileQueueLengthInMeters="14.72"/>
        <edge id="E_in" samples="710" maxQueueLengthInVehicles="5.00" medianQueueLengthInVehicles="4.00" percentileQueueLengthInVehicles="5.00" maxQueueLengthInMeters="48.77" medianQueueLengthInMeters="38.52" percentileQueueLengthInMeters="47.29"/>
        <edge id="N_in" samples="457" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="15.41" medianQueueLengthInMeters="11.58" percentileQueueLengthInMeters="13.51"/>
        <edge id="S_in" samples="890" maxQueueLengthInVehicles="4.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="44.14" medianQueueLengthInMeters="16.23" percentileQueueLengthInMeters="39.80"/>
        <edge id="W_in" samples="814" maxQueueLengthInVehicles="4.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="4.00" maxQueueLengthInMeters="38.48" medianQueueLengthInMeters="20.09" percentileQueueLengthInMeters="33.96"/>
    </interval>
    <interval begin="240.00" end="300.00">
        <edge id=":C_0" samples="30" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.38" medianQueueLengthInMeters="7.34" percentileQueueLengthInMeters="10.92"/>
        <edge id=":C_3" samples="310" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.98" medianQueueLengthInMeters="15.20" percentileQueueLengthInMeters="16.75"/>
        <edge id=":C_4" samples="326" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.96" medianQueueLengthInMeters="11.28" percentileQueueLengthInMeters="11.46"/>
        <edge id=":C_5" samples="357" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="18.18" medianQueueLengthInMeters="16.47" percentileQueueLengthInMeters="16.81"/>
        <edge id=":C_7" samples="16" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.96" medianQueueLengthInMeters="15.31" percentileQueueLengthInMeters="19.88"/>
        <edge id=":C_8" samples="63" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.43" medianQueueLengthInMeters="7.17" percentileQueueLengthInMeters="11.36"/>
        <edge id=":C_11" samples="53" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.95" medianQueueLengthInMeters="17.91" percentileQueueLengthInMeters="19.65"/>
        <edge id=":C_13" samples="81" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.48" medianQueueLengthInMeters="11.89" percentileQueueLengthInMeters="19.18"/>
        <edge id="E_in" samples="1024" maxQueueLengthInVehicles="5.00" medianQueueLengthInVehicles="3.00" percentileQueueLengthInVehicles="5.00" maxQueueLengthInMeters="46.40" medianQueueLengthInMeters="28.86" percentileQueueLengthInMeters="43.84"/>
        <edge id="N_in" samples="817" maxQueueLengthInVehicles="4.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="4.00" maxQueueLengthInMeters="37.99" medianQueueLengthInMeters="13.36" percentileQueueLengthInMeters="30.15"/>
        <edge id="S_in" samples="860" maxQueueLengthInVehicles="6.00" medianQueueLengthInVehicles="3.00" percentileQueueLengthInVehicles="6.00" maxQueueLengthInMeters="53.94" medianQueueLengthInMeters="30.54" percentileQueueLengthInMeters="50.40"/>
        <edge id="W_in" samples="1057" maxQueueLengthInVehicles="4.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="33.13" medianQueueLengthInMeters="17.64" percentileQueueLengthInMeters="29.70"/>
    </interval>
    <interval begin="300.00" end="360.00">
        <edge id=":C_1" samples="36" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="17.56" medianQueueLengthInMeters="17.52" percentileQueueLengthInMeters="17.52"/>
        <edge id=":C_3" samples="261" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="15.20" medianQueueLengthInMeters="15.20" percentileQueueLengthInMeters="15.20"/>
        <edge id=":C_4" samples="272" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.28" medianQueueLengthInMeters="11.28" percentileQueueLengthInMeters="11.28"/>
        <edge id=":C_5" samples="267" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="16.47" medianQueueLengthInMeters="16.47" percentileQueueLengthInMeters="16.47"/>
        <edge id=":C_8" samples="10" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="7.37" medianQueueLengthInMeters="6.29" percentileQueueLengthInMeters="7.37"/>
        <edge id=":C_11" samples="12" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="16.98" medianQueueLengthInMeters="14.85" percentileQueueLengthInMeters="16.92"/>
        <edge id="E_in" samples="1088" maxQueueLengthInVehicles="6.00" medianQueueLengthInVehicles="4.00" percentileQueueLengthInVehicles="6.00" maxQueueLengthInMeters="57.25" medianQueueLengthInMeters="36.37" percentileQueueLengthInMeters="54.37"/>
        <edge id="N_in" samples="1149" maxQueueLengthInVehicles="5.00" medianQueueLengthInVehicles="3.00" percentileQueueLengthInVehicles="4.00" maxQueueLengthInMeters="37.65" medianQueueLengthInMeters="28.81" percentileQueueLengthInMeters="35.29"/>
        <edge id="S_in" samples="1094" maxQueueLengthInVehicles="6.00" medianQueueLengthInVehicles="5.00" percentileQueueLengthInVehicles="6.00" maxQueueLengthInMeters="56.17" medianQueueLengthInMeters="45.44" percentileQueueLengthInMeters="54.63"/>
        <edge id="W_in" samples="1101" maxQueueLengthInVehicles="5.00" medianQueueLengthInVehicles="4.00" percentileQueueLengthInVehicles="5.00" maxQueueLengthInMeters="40.66" medianQueueLengthInMeters="30.58" percentileQueueLengthInMeters="36.62"/>
    </interval>
    <interval begin="360.00" end="394.50">
        <edge id=":C_7" samples="15" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="14.11" medianQueueLengthInMeters="13.95" percentileQueueLengthInMeters="14.07"/>
        <edge id=":C_13" samples="17" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="21.00" medianQueueLengthInMeters="20.16" percentileQueueLengthInMeters="20.93"/>
        <edge id="E_in" samples="589" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="25.61" medianQueueLengthInMeters="12.61" percentileQueueLengthInMeters="22.42"/>
        <edge id="N_in" samples="359" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="21.19" medianQueueLengthInMeters="12.30" percentileQueueLengthInMeters="13.91"/>
        <edge id="S_in" samples="558" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="28.42" medianQueueLengthInMeters="12.67" percentileQueueLengthInMeters="20.84"/>
        <edge id="W_in" samples="485" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="21.56" medianQueueLengthInMeters="12.68" percentileQueueLengthInMeters="20.58"/>
    </interval>
</queue-export>
