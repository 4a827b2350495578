<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-17T09:42:37.685645+00:00 by Eclipse SUMO libsumo 1.28.0
<libsumoConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/libsumoConfiguration.xsd">

    <input>
        <net-file value="/tmp/wtcmp/networks/intersection.net.xml"/>
        <route-files value="/tmp/wtcmp/routes/intersection.rou.xml,/tmp/mach3-sumo-qfv0r8mk/intersection.background.rou.xml"/>
    </input>

    <output>
        <queue-output value="/tmp/wtcmp/evaluation/compare/intersection/mach3/sumo/seed1.queue.xml"/>
        <queue-output.aggregation value="60"/>
        <queue-output.percentile value="95"/>
        <tripinfo-output value="/tmp/wtcmp/evaluation/compare/intersection/mach3/sumo/seed1.tripinfo.xml"/>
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
        <device.ssm.file value="/tmp/wtcmp/evaluation/compare/intersection/mach3/sumo/seed1.ssm.xml"/>
    </ssm_device>

    <random_number>
        <seed value="1"/>
    </random_number>

</libsumoConfiguration>
-->

<queue-export xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/queue_file.xsd">
    <interval begin="0.00" end="60.00">
        <edge id="E_in" samples="87" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.21" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.17"/>
        <edge id="N_in" samples="143" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.24" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.12"/>
        <edge id="S_in" samples="255" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="17.56" medianQueueLengthInMeters="11.20" percentileQueueLengthInMeters="15.59"/>
        <edge id="W_in" samples="204" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="31.12" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="30.81"/>
    </interval>
    <interval begin="60.00" end="120.00">
        <edge id=":C_0" samples="35" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="9.90" medianQueueLengthInMeters="9.73" percentileQueueLengthInMeters="9.82"/>
        <edge id=":C_5" samples="10" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.60" medianQueueLengthInMeters="10.61" percentileQueueLengthInMeters="11.55"/>
        <edge id=":C_7" samples="34" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="17.08" medianQueueLengthInMeters="13.48" percentileQueueLengthInMeters="17.00"/>
        <edge id=":C_15" samples="40" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="17.38" medianQueueLengthInMeters="16.47" percentileQueueLengthInMeters="17.27"/>
        <edge id="E_in" samples="171" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.14" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="16.46"/>
        <edge id="N_in" samples="44" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="7.39" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="6.85"/>
        <edge id="S_in" samples="165" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="26.81" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="20.85"/>
        <edge id="W_in" samples="179" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="13.88" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="13.13"/>
    </interval>
    <interval begin="120.00" end="180.00">
        <edge id=":C_7" samples="7" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="15.64" medianQueueLengthInMeters="15.48" percentileQueueLengthInMeters="15.62"/>
        <edge id=":C_8" samples="1" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.90" medianQueueLengthInMeters="5.90" percentileQueueLengthInMeters="5.90"/>
        <edge id=":C_11" samples="18" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="18.80" medianQueueLengthInMeters="17.38" percentileQueueLengthInMeters="18.72"/>
        <edge id=":C_12" samples="2" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="7.37" medianQueueLengthInMeters="7.37" percentileQueueLengthInMeters="7.37"/>
        <edge id=":C_15" samples="28" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.99" medianQueueLengthInMeters="16.30" percentileQueueLengthInMeters="19.94"/>
        <edge id="E_in" samples="681" maxQueueLengthInVehicles="4.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="40.18" medianQueueLengthInMeters="14.97" percentileQueueLengthInMeters="28.23"/>
        <edge id="N_in" samples="448" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="25.08" medianQueueLengthInMeters="10.07" percentileQueueLengthInMeters="16.16"/>
        <edge id="S_in" samples="694" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="31.13" medianQueueLengthInMeters="13.53" percentileQueueLengthInMeters="27.72"/>
        <edge id="W_in" samples="711" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="32.95" medianQueueLengthInMeters="12.46" percentileQueueLengthInMeters="26.22"/>
    </interval>
    <interval begin="180.00" end="240.00">
        <edge id=":C_0" samples="46" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.38" medianQueueLengthInMeters="6.66" percentileQueueLengthInMeters="11.08"/>
        <edge id=":C_1" samples="25" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.84" medianQueueLengthInMeters="14.00" percentileQueueLengthInMeters="19.80"/>
        <edge id=":C_5" samples="27" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="17.71" medianQueueLengthInMeters="15.10" percentileQueueLengthInMeters="17.64"/>
        <edge id=":C_7" samples="60" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.95" medianQueueLengthInMeters="18.80" percentileQueueLengthInMeters="19.80"/>
        <edge id=":C_8" samples="12" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="9.00" medianQueueLengthInMeters="8.89" percentileQueueLengthInMeters="8.97"/>
        <edge id=":C_11" samples="87" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.42" medianQueueLengthInMeters="18.15" percentileQueueLengthInMeters="20.01"/>
        <edge id=":C_13" samples="35" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="16.62" medianQueueLengthInMeters="16.11" percentileQueueLengthInMeters="16.55"/>
        <edge id=":C_15" samples="30" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.12" medianQueueLengthInMeters="13.33" percentileQueueLengthInMeters="18.43"/>
        <edge id="E_in" samples="692" maxQueueLengthInVehicles="4.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="43.50" medianQueueLengthInMeters="19.47" percentileQueueLengthInMeters="36.00"/>
        <edge id="N_in" samples="281" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="14.01" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="12.96"/>
        <edge id="S_in" samples="689" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="29.40" medianQueueLengthInMeters="12.86" percentileQueueLengthInMeters="24.74"/>
        <edge id="W_in" samples="692" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="42.75" medianQueueLengthInMeters="15.79" percentileQueueLengthInMeters="26.54"/>
    </interval>
    <interval begin="240.00" end="300.00">
        <edge id=":C_0" samples="39" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.00" medianQueueLengthInMeters="6.32" percentileQueueLengthInMeters="10.91"/>
        <edge id=":C_3" samples="43" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.97" medianQueueLengthInMeters="16.68" percentileQueueLengthInMeters="19.72"/>
        <edge id=":C_4" samples="5" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.93" medianQueueLengthInMeters="11.77" percentileQueueLengthInMeters="11.92"/>
        <edge id=":C_5" samples="27" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="18.03" medianQueueLengthInMeters="17.02" percentileQueueLengthInMeters="17.98"/>
        <edge id=":C_7" samples="17" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="18.93" medianQueueLengthInMeters="17.84" percentileQueueLengthInMeters="18.83"/>
        <edge id=":C_8" samples="44" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.07" medianQueueLengthInMeters="7.79" percentileQueueLengthInMeters="10.98"/>
        <edge id=":C_11" samples="51" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="18.69" medianQueueLengthInMeters="17.28" percentileQueueLengthInMeters="18.50"/>
        <edge id=":C_12" samples="25" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="9.48" medianQueueLengthInMeters="8.96" percentileQueueLengthInMeters="9.40"/>
        <edge id=":C_13" samples="73" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.44" medianQueueLengthInMeters="16.50" percentileQueueLengthInMeters="20.36"/>
        <edge id=":C_15" samples="12" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.43" medianQueueLengthInMeters="19.18" percentileQueueLengthInMeters="19.41"/>
        <edge id="E_in" samples="651" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="34.61" medianQueueLengthInMeters="16.13" percentileQueueLengthInMeters="32.56"/>
        <edge id="N_in" samples="675" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="33.86" medianQueueLengthInMeters="11.67" percentileQueueLengthInMeters="23.72"/>
        <edge id="S_in" samples="869" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="107.66" medianQueueLengthInMeters="14.92" percentileQueueLengthInMeters="32.08"/>
        <edge id="W_in" samples="872" maxQueueLengthInVehicles="4.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="31.84" medianQueueLengthInMeters="13.86" percentileQueueLengthInMeters="29.69"/>
    </interval>
    <interval begin="300.00" end="351.70">
        <edge id=":C_3" samples="14" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.47" medianQueueLengthInMeters="20.03" percentileQueueLengthInMeters="20.43"/>
        <edge id=":C_5" samples="55" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.95" medianQueueLengthInMeters="17.95" percentileQueueLengthInMeters="20.60"/>
        <edge id=":C_7" samples="27" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="15.31" medianQueueLengthInMeters="15.22" percentileQueueLengthInMeters="15.24"/>
        <edge id=":C_8" samples="28" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.43" medianQueueLengthInMeters="10.09" percentileQueueLengthInMeters="11.16"/>
        <edge id=":C_11" samples="3" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="15.12" medianQueueLengthInMeters="13.54" percentileQueueLengthInMeters="14.96"/>
        <edge id=":C_13" samples="33" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="10.45" medianQueueLengthInMeters="10.45" percentileQueueLengthInMeters="10.45"/>
        <edge id=":C_15" samples="7" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="17.25" medianQueueLengthInMeters="17.16" percentileQueueLengthInMeters="17.23"/>
        <edge id="E_in" samples="343" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="25.35" medianQueueLengthInMeters="5.22" percentileQueueLengthInMeters="16.76"/>
        <edge id="N_in" samples="210" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="14.00" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="13.36"/>
        <edge id="S_in" samples="460" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="37.81" medianQueueLengthInMeters="13.98" percentileQueueLengthInMeters="25.44"/>
        <edge id="W_in" samples="390" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="23.49" medianQueueLengthInMeters="12.60" percentileQueueLengthInMeters="13.78"/>
    </interval>
</queue-export>
