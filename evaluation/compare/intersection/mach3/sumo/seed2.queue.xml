<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-17T09:42:48.781577+00:00 by Eclipse SUMO libsumo 1.28.0
<libsumoConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/libsumoConfiguration.xsd">

    <input>
        <net-file value="/tmp/wtcmp/networks/intersection.net.xml"/>
        <route-files value="/tmp/wtcmp/routes/intersection.rou.xml,/tmp/mach3-sumo-qfv0r8mk/intersection.background.rou.xml"/>
    </input>

    <output>
        <queue-output value="/tmp/wtcmp/evaluation/compare/intersection/mach3/sumo/seed2.queue.xml"/>
        <queue-output.aggregation value="60"/>
        <queue-output.percentile value="95"/>
        <tripinfo-output value="/tmp/wtcmp/evaluation/compare/intersection/mach3/sumo/seed2.tripinfo.xml"/>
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
        <device.ssm.file value="/tmp/wtcmp/evaluation/compare/intersection/mach3/sumo/seed2.ssm.xml"/>
    </ssm_device>

    <random_number>
        <seed value="2"/>
    </random_number>

</libsumoConfiguration>
-->

<queue-export xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/queue_file.xsd">
    <interval begin="0.00" end="60.00">
        <edge id=":C_8" samples="10" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="9.22" medianQueueLengthInMeters="8.94" percentileQueueLengthInMeters="9.19"/>
        <edge id=":C_11" samples="3" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="13.88" medianQueueLengthInMeters="13.54" percentileQueueLengthInMeters="13.84"/>
        <edge id=":C_12" samples="20" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.22" medianQueueLengthInMeters="10.34" percentileQueueLengthInMeters="11.17"/>
        <edge id=":C_15" samples="6" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="13.73" medianQueueLengthInMeters="13.58" percentileQueueLengthInMeters="13.72"/>
        <edge id="E_in" samples="114" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.23" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.15"/>
        <edge id="N_in" samples="216" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="17.62" medianQueueLengthInMeters="8.94" percentileQueueLengthInMeters="16.27"/>
        <edge id="S_in" samples="437" maxQueueLengthInVehicles="4.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="49.92" medianQueueLengthInMeters="20.11" percentileQueueLengthInMeters="38.51"/>
        <edge id="W_in" samples="164" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="15.69" medianQueueLengthInMeters="12.34" percentileQueueLengthInMeters="13.99"/>
    </interval>
    <interval begin="60.00" end="120.00">
        <edge id=":C_3" samples="4" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="18.80" medianQueueLengthInMeters="16.06" percentileQueueLengthInMeters="18.39"/>
        <edge id=":C_5" samples="35" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="21.31" medianQueueLengthInMeters="19.37" percentileQueueLengthInMeters="21.08"/>
        <edge id=":C_8" samples="24" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="10.92" medianQueueLengthInMeters="8.72" percentileQueueLengthInMeters="9.73"/>
        <edge id=":C_9" samples="40" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.87" medianQueueLengthInMeters="12.71" percentileQueueLengthInMeters="20.73"/>
        <edge id=":C_11" samples="10" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="12.73" medianQueueLengthInMeters="12.34" percentileQueueLengthInMeters="12.68"/>
        <edge id=":C_12" samples="55" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.45" medianQueueLengthInMeters="7.72" percentileQueueLengthInMeters="11.10"/>
        <edge id=":C_13" samples="24" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="15.31" medianQueueLengthInMeters="15.25" percentileQueueLengthInMeters="15.30"/>
        <edge id="E_in" samples="266" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.75" maxQueueLengthInMeters="23.40" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="13.52"/>
        <edge id="N_in" samples="627" maxQueueLengthInVehicles="5.00" medianQueueLengthInVehicles="3.00" percentileQueueLengthInVehicles="4.00" maxQueueLengthInMeters="43.39" medianQueueLengthInMeters="32.47" percentileQueueLengthInMeters="41.35"/>
        <edge id="S_in" samples="709" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="30.97" medianQueueLengthInMeters="12.59" percentileQueueLengthInMeters="24.81"/>
        <edge id="W_in" samples="398" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="18.28" medianQueueLengthInMeters="5.39" percentileQueueLengthInMeters="13.83"/>
    </interval>
    <interval begin="120.00" end="180.00">
        <edge id=":C_0" samples="31" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.32" medianQueueLengthInMeters="10.33" percentileQueueLengthInMeters="11.30"/>
        <edge id=":C_1" samples="23" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.95" medianQueueLengthInMeters="20.61" percentileQueueLengthInMeters="20.94"/>
        <edge id=":C_4" samples="6" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.06" medianQueueLengthInMeters="4.83" percentileQueueLengthInMeters="5.04"/>
        <edge id=":C_5" samples="8" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="21.44" medianQueueLengthInMeters="21.09" percentileQueueLengthInMeters="21.40"/>
        <edge id=":C_7" samples="16" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.86" medianQueueLengthInMeters="18.93" percentileQueueLengthInMeters="19.77"/>
        <edge id=":C_9" samples="15" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.93" medianQueueLengthInMeters="18.66" percentileQueueLengthInMeters="19.86"/>
        <edge id=":C_11" samples="24" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="14.49" medianQueueLengthInMeters="13.45" percentileQueueLengthInMeters="14.40"/>
        <edge id=":C_12" samples="3" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="6.03" medianQueueLengthInMeters="4.57" percentileQueueLengthInMeters="5.89"/>
        <edge id="E_in" samples="822" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="27.49" medianQueueLengthInMeters="14.42" percentileQueueLengthInMeters="24.31"/>
        <edge id="N_in" samples="965" maxQueueLengthInVehicles="5.00" medianQueueLengthInVehicles="3.00" percentileQueueLengthInVehicles="5.00" maxQueueLengthInMeters="51.53" medianQueueLengthInMeters="27.59" percentileQueueLengthInMeters="41.01"/>
        <edge id="S_in" samples="944" maxQueueLengthInVehicles="5.00" medianQueueLengthInVehicles="3.00" percentileQueueLengthInVehicles="5.00" maxQueueLengthInMeters="50.24" medianQueueLengthInMeters="30.41" percentileQueueLengthInMeters="43.87"/>
        <edge id="W_in" samples="599" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="15.66" medianQueueLengthInMeters="12.60" percentileQueueLengthInMeters="14.16"/>
    </interval>
    <interval begin="180.00" end="240.00">
        <edge id=":C_1" samples="218" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.82" medianQueueLengthInMeters="16.05" percentileQueueLengthInMeters="18.96"/>
        <edge id=":C_3" samples="36" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="17.37" medianQueueLengthInMeters="16.46" percentileQueueLengthInMeters="17.27"/>
        <edge id=":C_4" samples="12" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="10.89" medianQueueLengthInMeters="5.97" percentileQueueLengthInMeters="10.87"/>
        <edge id=":C_5" samples="191" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="21.46" medianQueueLengthInMeters="20.63" percentileQueueLengthInMeters="21.09"/>
        <edge id=":C_9" samples="86" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.97" medianQueueLengthInMeters="19.99" percentileQueueLengthInMeters="20.77"/>
        <edge id=":C_11" samples="228" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="18.73" medianQueueLengthInMeters="13.40" percentileQueueLengthInMeters="18.04"/>
        <edge id=":C_13" samples="257" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="21.40" medianQueueLengthInMeters="19.54" percentileQueueLengthInMeters="20.25"/>
        <edge id=":C_15" samples="11" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="15.32" medianQueueLengthInMeters="15.22" percentileQueueLengthInMeters="15.28"/>
        <edge id="E_in" samples="873" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="33.39" medianQueueLengthInMeters="17.05" percentileQueueLengthInMeters="27.86"/>
        <edge id="N_in" samples="1161" maxQueueLengthInVehicles="8.00" medianQueueLengthInVehicles="3.00" percentileQueueLengthInVehicles="7.00" maxQueueLengthInMeters="89.47" medianQueueLengthInMeters="31.11" percentileQueueLengthInMeters="77.65"/>
        <edge id="S_in" samples="1025" maxQueueLengthInVehicles="7.00" medianQueueLengthInVehicles="4.00" percentileQueueLengthInVehicles="6.00" maxQueueLengthInMeters="66.26" medianQueueLengthInMeters="40.53" percentileQueueLengthInMeters="59.77"/>
        <edge id="W_in" samples="1072" maxQueueLengthInVehicles="5.00" medianQueueLengthInVehicles="3.00" percentileQueueLengthInVehicles="5.00" maxQueueLengthInMeters="43.01" medianQueueLengthInMeters="23.07" percentileQueueLengthInMeters="39.97"/>
    </interval>
    <interval begin="240.00" end="300.00">
        <edge id=":C_0" samples="6" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="10.88" medianQueueLengthInMeters="5.11" percentileQueueLengthInMeters="9.47"/>
        <edge id=":C_1" samples="381" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="17.61" medianQueueLengthInMeters="15.92" percentileQueueLengthInMeters="16.93"/>
        <edge id=":C_5" samples="406" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.45" medianQueueLengthInMeters="20.45" percentileQueueLengthInMeters="20.45"/>
        <edge id=":C_7" samples="21" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="16.09" medianQueueLengthInMeters="14.27" percentileQueueLengthInMeters="14.53"/>
        <edge id=":C_9" samples="428" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.78" medianQueueLengthInMeters="18.45" percentileQueueLengthInMeters="19.50"/>
        <edge id=":C_11" samples="69" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.45" medianQueueLengthInMeters="15.53" percentileQueueLengthInMeters="18.31"/>
        <edge id=":C_13" samples="600" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.54" medianQueueLengthInMeters="19.54" percentileQueueLengthInMeters="19.54"/>
        <edge id=":C_15" samples="39" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.84" medianQueueLengthInMeters="16.54" percentileQueueLengthInMeters="19.67"/>
        <edge id="E_in" samples="1143" maxQueueLengthInVehicles="5.00" medianQueueLengthInVehicles="3.00" percentileQueueLengthInVehicles="5.00" maxQueueLengthInMeters="41.73" medianQueueLengthInMeters="25.24" percentileQueueLengthInMeters="39.70"/>
        <edge id="N_in" samples="1200" maxQueueLengthInVehicles="11.00" medianQueueLengthInVehicles="7.00" percentileQueueLengthInVehicles="11.00" maxQueueLengthInMeters="106.98" medianQueueLengthInMeters="67.07" percentileQueueLengthInMeters="104.34"/>
        <edge id="S_in" samples="1200" maxQueueLengthInVehicles="10.00" medianQueueLengthInVehicles="6.00" percentileQueueLengthInVehicles="9.00" maxQueueLengthInMeters="94.27" medianQueueLengthInMeters="64.07" percentileQueueLengthInMeters="82.14"/>
        <edge id="W_in" samples="1181" maxQueueLengthInVehicles="9.00" medianQueueLengthInVehicles="6.00" percentileQueueLengthInVehicles="8.00" maxQueueLengthInMeters="81.88" medianQueueLengthInMeters="44.31" percentileQueueLengthInMeters="74.02"/>
    </interval>
    <interval begin="300.00" end="360.00">
        <edge id=":C_0" samples="6" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.99" medianQueueLengthInMeters="5.81" percentileQueueLengthInMeters="5.96"/>
        <edge id=":C_3" samples="58" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.47" medianQueueLengthInMeters="19.59" percentileQueueLengthInMeters="20.35"/>
        <edge id=":C_7" samples="67" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="14.22" medianQueueLengthInMeters="14.02" percentileQueueLengthInMeters="14.21"/>
        <edge id=":C_8" samples="25" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="10.86" medianQueueLengthInMeters="8.42" percentileQueueLengthInMeters="10.80"/>
        <edge id=":C_13" samples="58" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.54" medianQueueLengthInMeters="19.54" percentileQueueLengthInMeters="19.54"/>
        <edge id="E_in" samples="886" maxQueueLengthInVehicles="5.00" medianQueueLengthInVehicles="3.00" percentileQueueLengthInVehicles="5.00" maxQueueLengthInMeters="43.05" medianQueueLengthInMeters="29.35" percentileQueueLengthInMeters="39.70"/>
        <edge id="N_in" samples="1090" maxQueueLengthInVehicles="8.00" medianQueueLengthInVehicles="6.00" percentileQueueLengthInVehicles="8.00" maxQueueLengthInMeters="108.47" medianQueueLengthInMeters="62.16" percentileQueueLengthInMeters="99.55"/>
        <edge id="S_in" samples="1194" maxQueueLengthInVehicles="11.00" medianQueueLengthInVehicles="7.00" percentileQueueLengthInVehicles="10.00" maxQueueLengthInMeters="103.76" medianQueueLengthInMeters="75.21" percentileQueueLengthInMeters="97.60"/>
        <edge id="W_in" samples="1077" maxQueueLengthInVehicles="9.00" medianQueueLengthInVehicles="4.00" percentileQueueLengthInVehicles="7.00" maxQueueLengthInMeters="79.56" medianQueueLengthInMeters="45.69" percentileQueueLengthInMeters="78.65"/>
    </interval>
    <interval begin="360.00" end="394.90">
        <edge id=":C_1" samples="12" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="15.79" medianQueueLengthInMeters="15.78" percentileQueueLengthInMeters="15.78"/>
        <edge id=":C_9" samples="26" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.93" medianQueueLengthInMeters="19.07" percentileQueueLengthInMeters="19.42"/>
        <edge id="E_in" samples="443" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="23.45" medianQueueLengthInMeters="13.35" percentileQueueLengthInMeters="22.57"/>
        <edge id="N_in" samples="595" maxQueueLengthInVehicles="4.00" medianQueueLengthInVehicles="3.00" percentileQueueLengthInVehicles="4.00" maxQueueLengthInMeters="40.97" medianQueueLengthInMeters="27.48" percentileQueueLengthInMeters="37.29"/>
        <edge id="S_in" samples="608" maxQueueLengthInVehicles="6.00" medianQueueLengthInVehicles="3.00" percentileQueueLengthInVehicles="6.00" maxQueueLengthInMeters="65.73" medianQueueLengthInMeters="40.68" percentileQueueLengthInMeters="52.48"/>
        <edge id="W_in" samples="572" maxQueueLengthInVehicles="4.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="4.00" maxQueueLengthInMeters="35.12" medianQueueLengthInMeters="27.53" percentileQueueLengthInMeters="33.02"/>
    </interval>
</queue-export>
