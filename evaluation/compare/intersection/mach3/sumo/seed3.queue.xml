<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-20T01:03:46.289594+00:00 by Eclipse SUMO libsumo 1.28.0
<libsumoConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/libsumoConfiguration.xsd">

    <input>
        <net-file value="/work/main/networks/intersection.net.xml"/>
        <route-files value="/work/main/routes/intersection.rou.xml,/tmp/mach3-sumo-fae6v55q/intersection.background.rou.xml"/>
    </input>

    <output>
        <queue-output value="/work/main/evaluation/compare/intersection/mach3/sumo/seed3.queue.xml"/>
        <queue-output.aggregation value="60"/>
        <queue-output.percentile value="95"/>
        <tripinfo-output value="/work/main/evaluation/compare/intersection/mach3/sumo/seed3.tripinfo.xml"/>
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
        <device.ssm.file value="/work/main/evaluation/compare/intersection/mach3/sumo/seed3.ssm.xml"/>
    </ssm_device>

    <random_number>
        <seed value="3"/>
    </random_number>

</libsumoConfiguration>
-->

<queue-export xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/queue_file.xsd">
    <interval begin="0.00" end="60.00">
        <edge id="E_in" samples="178" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="14.02" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="13.20"/>
        <edge id="N_in" samples="188" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="13.82" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="12.74"/>
        <edge id="S_in" samples="213" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="14.03" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="13.11"/>
        <edge id="W_in" samples="182" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="17.75" medianQueueLengthInMeters="12.84" percentileQueueLengthInMeters="16.89"/>
    </interval>
    <interval begin="60.00" end="120.00">
        <edge id=":C_1" samples="47" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.98" medianQueueLengthInMeters="20.14" percentileQueueLengthInMeters="20.87"/>
        <edge id=":C_3" samples="2" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="18.70" medianQueueLengthInMeters="17.35" percentileQueueLengthInMeters="18.56"/>
        <edge id=":C_4" samples="2" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="7.30" medianQueueLengthInMeters="6.67" percentileQueueLengthInMeters="7.24"/>
        <edge id=":C_9" samples="9" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="17.25" medianQueueLengthInMeters="16.96" percentileQueueLengthInMeters="17.22"/>
        <edge id=":C_11" samples="25" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="18.67" medianQueueLengthInMeters="14.20" percentileQueueLengthInMeters="16.09"/>
        <edge id=":C_15" samples="38" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.97" medianQueueLengthInMeters="17.77" percentileQueueLengthInMeters="19.88"/>
        <edge id="E_in" samples="196" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="7.63" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="6.29"/>
        <edge id="N_in" samples="385" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="29.45" medianQueueLengthInMeters="9.63" percentileQueueLengthInMeters="17.25"/>
        <edge id="S_in" samples="496" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="32.29" medianQueueLengthInMeters="18.55" percentileQueueLengthInMeters="26.19"/>
        <edge id="W_in" samples="639" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="27.62" medianQueueLengthInMeters="10.96" percentileQueueLengthInMeters="23.04"/>
    </interval>
    <interval begin="120.00" end="180.00">
        <edge id=":C_3" samples="2" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.89" medianQueueLengthInMeters="19.82" percentileQueueLengthInMeters="19.88"/>
        <edge id=":C_4" samples="12" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="9.73" medianQueueLengthInMeters="8.40" percentileQueueLengthInMeters="9.10"/>
        <edge id=":C_5" samples="46" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.49" medianQueueLengthInMeters="19.37" percentileQueueLengthInMeters="20.28"/>
        <edge id=":C_7" samples="39" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.48" medianQueueLengthInMeters="19.04" percentileQueueLengthInMeters="20.32"/>
        <edge id=":C_9" samples="64" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.39" medianQueueLengthInMeters="13.83" percentileQueueLengthInMeters="20.30"/>
        <edge id=":C_11" samples="84" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.15" medianQueueLengthInMeters="14.51" percentileQueueLengthInMeters="19.61"/>
        <edge id=":C_15" samples="23" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="18.77" medianQueueLengthInMeters="12.70" percentileQueueLengthInMeters="14.45"/>
        <edge id="E_in" samples="637" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="27.93" medianQueueLengthInMeters="12.60" percentileQueueLengthInMeters="24.70"/>
        <edge id="N_in" samples="715" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="24.88" medianQueueLengthInMeters="12.62" percentileQueueLengthInMeters="22.61"/>
        <edge id="S_in" samples="823" maxQueueLengthInVehicles="5.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="4.00" maxQueueLengthInMeters="55.51" medianQueueLengthInMeters="14.12" percentileQueueLengthInMeters="35.70"/>
        <edge id="W_in" samples="1110" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="27.02" medianQueueLengthInMeters="12.97" percentileQueueLengthInMeters="23.76"/>
    </interval>
    <interval begin="180.00" end="240.00">
        <edge id=":C_0" samples="1" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="7.37" medianQueueLengthInMeters="7.37" percentileQueueLengthInMeters="7.37"/>
        <edge id=":C_1" samples="50" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="18.91" medianQueueLengthInMeters="15.65" percentileQueueLengthInMeters="18.89"/>
        <edge id=":C_4" samples="26" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="10.01" medianQueueLengthInMeters="9.73" percentileQueueLengthInMeters="9.90"/>
        <edge id=":C_5" samples="36" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.02" medianQueueLengthInMeters="18.12" percentileQueueLengthInMeters="19.79"/>
        <edge id=":C_8" samples="81" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.31" medianQueueLengthInMeters="8.92" percentileQueueLengthInMeters="11.25"/>
        <edge id=":C_9" samples="13" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.51" medianQueueLengthInMeters="19.49" percentileQueueLengthInMeters="19.50"/>
        <edge id=":C_12" samples="39" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="10.09" medianQueueLengthInMeters="6.34" percentileQueueLengthInMeters="9.94"/>
        <edge id=":C_13" samples="15" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="18.86" medianQueueLengthInMeters="18.76" percentileQueueLengthInMeters="18.83"/>
        <edge id="E_in" samples="540" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="30.26" medianQueueLengthInMeters="12.55" percentileQueueLengthInMeters="24.46"/>
        <edge id="N_in" samples="474" maxQueueLengthInVehicles="4.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="35.23" medianQueueLengthInMeters="12.99" percentileQueueLengthInMeters="31.85"/>
        <edge id="S_in" samples="926" maxQueueLengthInVehicles="5.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="4.00" maxQueueLengthInMeters="66.23" medianQueueLengthInMeters="32.03" percentileQueueLengthInMeters="55.01"/>
        <edge id="W_in" samples="712" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="49.98" medianQueueLengthInMeters="12.60" percentileQueueLengthInMeters="32.77"/>
    </interval>
    <interval begin="240.00" end="300.00">
        <edge id=":C_0" samples="45" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="10.54" medianQueueLengthInMeters="6.92" percentileQueueLengthInMeters="10.53"/>
        <edge id=":C_1" samples="49" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.70" medianQueueLengthInMeters="18.55" percentileQueueLengthInMeters="19.40"/>
        <edge id=":C_3" samples="197" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.89" medianQueueLengthInMeters="15.25" percentileQueueLengthInMeters="19.43"/>
        <edge id=":C_4" samples="30" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.44" medianQueueLengthInMeters="10.14" percentileQueueLengthInMeters="11.29"/>
        <edge id=":C_7" samples="108" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="17.91" medianQueueLengthInMeters="15.60" percentileQueueLengthInMeters="17.72"/>
        <edge id=":C_8" samples="70" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="10.59" medianQueueLengthInMeters="9.65" percentileQueueLengthInMeters="10.45"/>
        <edge id=":C_9" samples="7" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.14" medianQueueLengthInMeters="19.95" percentileQueueLengthInMeters="20.12"/>
        <edge id=":C_11" samples="28" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.90" medianQueueLengthInMeters="16.06" percentileQueueLengthInMeters="19.74"/>
        <edge id=":C_13" samples="20" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="21.44" medianQueueLengthInMeters="20.72" percentileQueueLengthInMeters="21.37"/>
        <edge id=":C_15" samples="39" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.41" medianQueueLengthInMeters="18.79" percentileQueueLengthInMeters="20.24"/>
        <edge id="E_in" samples="721" maxQueueLengthInVehicles="4.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="4.00" maxQueueLengthInMeters="32.10" medianQueueLengthInMeters="22.64" percentileQueueLengthInMeters="30.49"/>
        <edge id="N_in" samples="924" maxQueueLengthInVehicles="5.00" medianQueueLengthInVehicles="3.00" percentileQueueLengthInVehicles="4.00" maxQueueLengthInMeters="51.76" medianQueueLengthInMeters="30.11" percentileQueueLengthInMeters="44.79"/>
        <edge id="S_in" samples="1000" maxQueueLengthInVehicles="5.00" medianQueueLengthInVehicles="3.00" percentileQueueLengthInVehicles="5.00" maxQueueLengthInMeters="46.94" medianQueueLengthInMeters="28.00" percentileQueueLengthInMeters="44.47"/>
        <edge id="W_in" samples="819" maxQueueLengthInVehicles="6.00" medianQueueLengthInVehicles="3.00" percentileQueueLengthInVehicles="5.00" maxQueueLengthInMeters="65.81" medianQueueLengthInMeters="28.53" percentileQueueLengthInMeters="58.21"/>
    </interval>
    <interval begin="300.00" end="360.00">
        <edge id=":C_3" samples="59" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="18.92" medianQueueLengthInMeters="17.44" percentileQueueLengthInMeters="18.80"/>
        <edge id=":C_4" samples="28" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="10.87" medianQueueLengthInMeters="9.23" percentileQueueLengthInMeters="9.73"/>
        <edge id=":C_7" samples="24" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="16.78" medianQueueLengthInMeters="10.77" percentileQueueLengthInMeters="16.67"/>
        <edge id=":C_8" samples="12" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="9.44" medianQueueLengthInMeters="9.42" percentileQueueLengthInMeters="9.44"/>
        <edge id=":C_9" samples="51" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="21.43" medianQueueLengthInMeters="12.89" percentileQueueLengthInMeters="21.18"/>
        <edge id=":C_12" samples="8" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="6.03" medianQueueLengthInMeters="5.82" percentileQueueLengthInMeters="5.97"/>
        <edge id=":C_15" samples="17" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="18.70" medianQueueLengthInMeters="13.33" percentileQueueLengthInMeters="14.58"/>
        <edge id="E_in" samples="988" maxQueueLengthInVehicles="4.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="4.00" maxQueueLengthInMeters="32.15" medianQueueLengthInMeters="12.61" percentileQueueLengthInMeters="28.20"/>
        <edge id="N_in" samples="1058" maxQueueLengthInVehicles="5.00" medianQueueLengthInVehicles="3.00" percentileQueueLengthInVehicles="5.00" maxQueueLengthInMeters="42.38" medianQueueLengthInMeters="21.39" percentileQueueLengthInMeters="39.43"/>
        <edge id="S_in" samples="1043" maxQueueLengthInVehicles="5.00" medianQueueLengthInVehicles="3.00" percentileQueueLengthInVehicles="5.00" maxQueueLengthInMeters="50.36" medianQueueLengthInMeters="31.79" percentileQueueLengthInMeters="43.66"/>
        <edge id="W_in" samples="1058" maxQueueLengthInVehicles="6.00" medianQueueLengthInVehicles="3.00" percentileQueueLengthInVehicles="6.00" maxQueueLengthInMeters="63.27" medianQueueLengthInMeters="44.10" percentileQueueLengthInMeters="57.51"/>
    </interval>
    <interval begin="360.00" end="390.10">
        <edge id="E_in" samples="238" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="14.03" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.12"/>
        <edge id="N_in" samples="442" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="13.94" medianQueueLengthInMeters="12.53" percentileQueueLengthInMeters="13.06"/>
        <edge id="S_in" samples="474" maxQueueLengthInVehicles="4.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="36.09" medianQueueLengthInMeters="19.96" percentileQueueLengthInMeters="28.35"/>
        <edge id="W_in" samples="509" maxQueueLengthInVehicles="4.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="4.00" maxQueueLengthInMeters="31.72" medianQueueLengthInMeters="13.42" percentileQueueLengthInMeters="29.85"/>
    </interval>
</queue-export>
