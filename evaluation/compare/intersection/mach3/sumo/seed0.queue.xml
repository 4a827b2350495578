<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-17T09:42:36.411440+00:00 by Eclipse SUMO libsumo 1.28.0
<libsumoConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/libsumoConfiguration.xsd">

    <input>
        <net-file value="/tmp/wtcmp/networks/intersection.net.xml"/>
        <route-files value="/tmp/wtcmp/routes/intersection.rou.xml,/tmp/mach3-sumo-27zuxwhl/intersection.background.rou.xml"/>
    </input>

    <output>
        <queue-output value="/tmp/wtcmp/evaluation/compare/intersection/mach3/sumo/seed0.queue.xml"/>
        <queue-output.aggregation value="60"/>
        <queue-output.percentile value="95"/>
        <tripinfo-output value="/tmp/wtcmp/evaluation/compare/intersection/mach3/sumo/seed0.tripinfo.xml"/>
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
        <device.ssm.file value="/tmp/wtcmp/evaluation/compare/intersection/mach3/sumo/seed0.ssm.xml"/>
    </ssm_device>

    <random_number>
        <seed value="0"/>
    </random_number>

</libsumoConfiguration>
-->

<queue-export xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/queue_file.xsd">
    <interval begin="0.00" end="60.00">
        <edge id=":C_0" samples="31" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.47" medianQueueLengthInMeters="10.94" percentileQueueLengthInMeters="11.36"/>
        <edge id=":C_1" samples="27" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="17.10" medianQueueLengthInMeters="16.60" percentileQueueLengthInMeters="17.08"/>
        <edge id=":C_3" samples="18" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.94" medianQueueLengthInMeters="17.93" percentileQueueLengthInMeters="19.82"/>
        <edge id=":C_5" samples="67" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.16" medianQueueLengthInMeters="11.55" percentileQueueLengthInMeters="19.10"/>
        <edge id=":C_7" samples="109" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.94" medianQueueLengthInMeters="16.65" percentileQueueLengthInMeters="19.32"/>
        <edge id=":C_8" samples="39" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="9.73" medianQueueLengthInMeters="8.45" percentileQueueLengthInMeters="9.73"/>
        <edge id=":C_11" samples="90" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.94" medianQueueLengthInMeters="13.46" percentileQueueLengthInMeters="19.37"/>
        <edge id=":C_12" samples="9" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.41" medianQueueLengthInMeters="5.65" percentileQueueLengthInMeters="11.36"/>
        <edge id=":C_13" samples="5" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="17.96" medianQueueLengthInMeters="17.74" percentileQueueLengthInMeters="17.93"/>
        <edge id="E_in" samples="289" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="49.30" medianQueueLengthInMeters="12.02" percentileQueueLengthInMeters="29.74"/>
        <edge id="N_in" samples="351" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="22.17" medianQueueLengthInMeters="8.28" percentileQueueLengthInMeters="16.59"/>
        <edge id="S_in" samples="473" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="52.15" medianQueueLengthInMeters="16.35" percentileQueueLengthInMeters="37.05"/>
        <edge id="W_in" samples="233" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="24.87" medianQueueLengthInMeters="8.40" percentileQueueLengthInMeters="23.76"/>
    </interval>
    <interval begin="60.00" end="120.00">
        <edge id=":C_1" samples="19" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.87" medianQueueLengthInMeters="20.41" percentileQueueLengthInMeters="20.76"/>
        <edge id=":C_3" samples="40" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.56" medianQueueLengthInMeters="16.49" percentileQueueLengthInMeters="19.43"/>
        <edge id=":C_4" samples="5" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.38" medianQueueLengthInMeters="11.12" percentileQueueLengthInMeters="11.36"/>
        <edge id=":C_7" samples="28" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.87" medianQueueLengthInMeters="19.01" percentileQueueLengthInMeters="19.74"/>
        <edge id=":C_9" samples="46" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="18.18" medianQueueLengthInMeters="18.10" percentileQueueLengthInMeters="18.11"/>
        <edge id=":C_11" samples="126" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.96" medianQueueLengthInMeters="17.01" percentileQueueLengthInMeters="19.54"/>
        <edge id=":C_15" samples="27" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="18.78" medianQueueLengthInMeters="10.85" percentileQueueLengthInMeters="15.45"/>
        <edge id="E_in" samples="319" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="14.02" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="12.97"/>
        <edge id="N_in" samples="595" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="48.93" medianQueueLengthInMeters="14.31" percentileQueueLengthInMeters="28.29"/>
        <edge id="S_in" samples="786" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="23.93" medianQueueLengthInMeters="11.40" percentileQueueLengthInMeters="16.57"/>
        <edge id="W_in" samples="772" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="26.66" medianQueueLengthInMeters="14.82" percentileQueueLengthInMeters="23.94"/>
    </interval>
    <interval begin="120.00" end="180.00">
        <edge id=":C_0" samples="1" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="10.92" medianQueueLengthInMeters="10.92" percentileQueueLengthInMeters="10.92"/>
        <edge id=":C_1" samples="19" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.40" medianQueueLengthInMeters="19.91" percentileQueueLengthInMeters="20.34"/>
        <edge id=":C_5" samples="21" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.94" medianQueueLengthInMeters="19.98" percentileQueueLengthInMeters="20.80"/>
        <edge id=":C_7" samples="44" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="18.68" medianQueueLengthInMeters="17.29" percentileQueueLengthInMeters="17.89"/>
        <edge id=":C_8" samples="19" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="8.65" medianQueueLengthInMeters="6.27" percentileQueueLengthInMeters="8.59"/>
        <edge id=":C_13" samples="6" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="16.58" medianQueueLengthInMeters="16.38" percentileQueueLengthInMeters="16.56"/>
        <edge id=":C_15" samples="17" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="16.74" medianQueueLengthInMeters="16.37" percentileQueueLengthInMeters="16.68"/>
        <edge id="E_in" samples="487" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="19.25" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="13.08"/>
        <edge id="N_in" samples="388" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="14.42" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="13.37"/>
        <edge id="S_in" samples="523" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="38.23" medianQueueLengthInMeters="7.88" percentileQueueLengthInMeters="32.78"/>
        <edge id="W_in" samples="810" maxQueueLengthInVehicles="5.00" medianQueueLengthInVehicles="3.00" percentileQueueLengthInVehicles="4.00" maxQueueLengthInMeters="51.12" medianQueueLengthInMeters="31.91" percentileQueueLengthInMeters="47.05"/>
    </interval>
    <interval begin="180.00" end="240.00">
        <edge id=":C_0" samples="7" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="6.03" medianQueueLengthInMeters="5.93" percentileQueueLengthInMeters="6.03"/>
        <edge id=":C_1" samples="32" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.64" medianQueueLengthInMeters="19.54" percentileQueueLengthInMeters="19.55"/>
        <edge id=":C_3" samples="14" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.91" medianQueueLengthInMeters="19.41" percentileQueueLengthInMeters="19.88"/>
        <edge id=":C_7" samples="20" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.93" medianQueueLengthInMeters="16.75" percentileQueueLengthInMeters="19.87"/>
        <edge id=":C_8" samples="10" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="9.79" medianQueueLengthInMeters="9.73" percentileQueueLengthInMeters="9.76"/>
        <edge id=":C_9" samples="13" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="16.38" medianQueueLengthInMeters="16.36" percentileQueueLengthInMeters="16.37"/>
        <edge id=":C_11" samples="1" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="18.72" medianQueueLengthInMeters="18.72" percentileQueueLengthInMeters="18.72"/>
        <edge id=":C_12" samples="17" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.42" medianQueueLengthInMeters="7.49" percentileQueueLengthInMeters="11.32"/>
        <edge id=":C_15" samples="18" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="18.68" medianQueueLengthInMeters="16.49" percentileQueueLengthInMeters="17.00"/>
        <edge id="E_in" samples="590" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="36.57" medianQueueLengthInMeters="22.12" percentileQueueLengthInMeters="29.13"/>
        <edge id="N_in" samples="296" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="18.70" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="15.71"/>
        <edge id="S_in" samples="472" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="37.82" medianQueueLengthInMeters="13.93" percentileQueueLengthInMeters="26.07"/>
        <edge id="W_in" samples="833" maxQueueLengthInVehicles="5.00" medianQueueLengthInVehicles="3.00" percentileQueueLengthInVehicles="5.00" maxQueueLengthInMeters="46.37" medianQueueLengthInMeters="30.75" percentileQueueLengthInMeters="42.40"/>
    </interval>
    <interval begin="240.00" end="300.00">
        <edge id=":C_0" samples="19" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="8.58" medianQueueLengthInMeters="7.25" percentileQueueLengthInMeters="8.53"/>
        <edge id=":C_1" samples="22" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="16.83" medianQueueLengthInMeters="15.68" percentileQueueLengthInMeters="16.69"/>
        <edge id=":C_3" samples="12" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="13.54" medianQueueLengthInMeters="13.34" percentileQueueLengthInMeters="13.50"/>
        <edge id=":C_4" samples="11" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="10.90" medianQueueLengthInMeters="10.79" percentileQueueLengthInMeters="10.87"/>
        <edge id=":C_7" samples="4" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="17.47" medianQueueLengthInMeters="16.73" percentileQueueLengthInMeters="17.45"/>
        <edge id=":C_8" samples="33" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="10.94" medianQueueLengthInMeters="9.08" percentileQueueLengthInMeters="10.84"/>
        <edge id=":C_11" samples="8" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="18.87" medianQueueLengthInMeters="18.73" percentileQueueLengthInMeters="18.84"/>
        <edge id=":C_13" samples="45" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="17.37" medianQueueLengthInMeters="13.31" percentileQueueLengthInMeters="17.29"/>
        <edge id=":C_15" samples="4" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.43" medianQueueLengthInMeters="20.25" percentileQueueLengthInMeters="20.41"/>
        <edge id="E_in" samples="675" maxQueueLengthInVehicles="4.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="4.00" maxQueueLengthInMeters="41.99" medianQueueLengthInMeters="22.15" percentileQueueLengthInMeters="38.47"/>
        <edge id="N_in" samples="630" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="26.72" medianQueueLengthInMeters="7.29" percentileQueueLengthInMeters="20.04"/>
        <edge id="S_in" samples="1071" maxQueueLengthInVehicles="5.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="4.00" maxQueueLengthInMeters="78.87" medianQueueLengthInMeters="23.68" percentileQueueLengthInMeters="65.97"/>
        <edge id="W_in" samples="699" maxQueueLengthInVehicles="4.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="55.23" medianQueueLengthInMeters="20.24" percentileQueueLengthInMeters="30.88"/>
    </interval>
    <interval begin="300.00" end="360.00">
        <edge id=":C_4" samples="21" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="7.43" medianQueueLengthInMeters="7.09" percentileQueueLengthInMeters="7.38"/>
        <edge id=":C_7" samples="60" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.86" medianQueueLengthInMeters="17.10" percentileQueueLengthInMeters="18.73"/>
        <edge id=":C_8" samples="30" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="10.89" medianQueueLengthInMeters="9.30" percentileQueueLengthInMeters="10.28"/>
        <edge id=":C_11" samples="1" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="18.80" medianQueueLengthInMeters="18.80" percentileQueueLengthInMeters="18.80"/>
        <edge id=":C_12" samples="5" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="8.77" medianQueueLengthInMeters="8.58" percentileQueueLengthInMeters="8.75"/>
        <edge id=":C_15" samples="67" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.92" medianQueueLengthInMeters="17.10" percentileQueueLengthInMeters="19.72"/>
        <edge id="E_in" samples="891" maxQueueLengthInVehicles="4.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="4.00" maxQueueLengthInMeters="39.48" medianQueueLengthInMeters="18.10" percentileQueueLengthInMeters="36.43"/>
        <edge id="N_in" samples="403" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="13.96" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="13.10"/>
        <edge id="S_in" samples="1143" maxQueueLengthInVehicles="8.00" medianQueueLengthInVehicles="4.00" percentileQueueLengthInVehicles="7.00" maxQueueLengthInMeters="82.11" medianQueueLengthInMeters="49.97" percentileQueueLengthInMeters="72.86"/>
        <edge id="W_in" samples="892" maxQueueLengthInVehicles="4.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="4.00" maxQueueLengthInMeters="43.11" medianQueueLengthInMeters="13.78" percentileQueueLengthInMeters="40.26"/>
    </interval>
    <interval begin="360.00" end="393.70">
        <edge id=":C_8" samples="6" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.42" medianQueueLengthInMeters="5.29" percentileQueueLengthInMeters="5.41"/>
        <edge id="E_in" samples="120" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="12.60" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="12.60"/>
        <edge id="N_in" samples="22" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.24" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.22"/>
        <edge id="S_in" samples="375" maxQueueLengthInVehicles="4.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="38.72" medianQueueLengthInMeters="28.11" percentileQueueLengthInMeters="38.41"/>
        <edge id="W_in" samples="74" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.25" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.17"/>
    </interval>
</queue-export>
