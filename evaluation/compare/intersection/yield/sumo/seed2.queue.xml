<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-24T02:15:47.274019+00:00 by Eclipse SUMO libsumo 1.28.0
<libsumoConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/libsumoConfiguration.xsd">

    <input>
        <net-file value="/work/main/networks/intersection.net.xml"/>
        <route-files value="/work/main/routes/intersection.rou.xml,/tmp/mach3-sumo-z7dn44_p/intersection.background.rou.xml"/>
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
        <edge id=":C_1" samples="11" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="17.20" medianQueueLengthInMeters="17.14" percentileQueueLengthInMeters="17.18"/>
        <edge id="E_in" samples="237" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="21.03" medianQueueLengthInMeters="14.12" percentileQueueLengthInMeters="20.12"/>
        <edge id="N_in" samples="69" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.93" medianQueueLengthInMeters="8.42" percentileQueueLengthInMeters="20.88"/>
        <edge id="S_in" samples="55" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="23.58" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="23.26"/>
        <edge id="W_in" samples="12" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.21" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.19"/>
    </interval>
    <interval begin="60.00" end="120.00">
        <edge id=":C_9" samples="9" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="14.84" medianQueueLengthInMeters="14.61" percentileQueueLengthInMeters="14.81"/>
        <edge id="E_in" samples="43" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="10.62" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="10.59"/>
        <edge id="N_in" samples="101" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="10.02" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="9.97"/>
        <edge id="S_in" samples="47" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.23" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.19"/>
        <edge id="W_in" samples="17" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.24" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.20"/>
    </interval>
    <interval begin="120.00" end="180.00">
        <edge id=":C_8" samples="1" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="7.37" medianQueueLengthInMeters="7.37" percentileQueueLengthInMeters="7.37"/>
        <edge id=":C_9" samples="5" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="21.30" medianQueueLengthInMeters="21.16" percentileQueueLengthInMeters="21.29"/>
        <edge id="E_in" samples="59" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="29.74" medianQueueLengthInMeters="16.02" percentileQueueLengthInMeters="29.68"/>
        <edge id="N_in" samples="51" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="24.33" medianQueueLengthInMeters="5.46" percentileQueueLengthInMeters="24.28"/>
        <edge id="S_in" samples="108" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="23.14" medianQueueLengthInMeters="5.28" percentileQueueLengthInMeters="19.34"/>
    </interval>
    <interval begin="180.00" end="240.00">
        <edge id=":C_1" samples="101" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.98" medianQueueLengthInMeters="15.96" percentileQueueLengthInMeters="20.96"/>
        <edge id=":C_3" samples="17" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.94" medianQueueLengthInMeters="13.41" percentileQueueLengthInMeters="19.88"/>
        <edge id=":C_5" samples="9" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="18.26" medianQueueLengthInMeters="17.91" percentileQueueLengthInMeters="18.22"/>
        <edge id=":C_9" samples="12" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="18.95" medianQueueLengthInMeters="18.85" percentileQueueLengthInMeters="18.92"/>
        <edge id=":C_13" samples="144" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.10" medianQueueLengthInMeters="17.57" percentileQueueLengthInMeters="19.02"/>
        <edge id="E_in" samples="270" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="17.90" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="16.38"/>
        <edge id="N_in" samples="232" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="18.11" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="16.20"/>
        <edge id="S_in" samples="519" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="77.32" medianQueueLengthInMeters="11.99" percentileQueueLengthInMeters="35.92"/>
        <edge id="W_in" samples="338" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="39.78" medianQueueLengthInMeters="8.34" percentileQueueLengthInMeters="20.15"/>
    </interval>
    <interval begin="240.00" end="300.00">
        <edge id=":C_3" samples="1" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="18.74" medianQueueLengthInMeters="18.74" percentileQueueLengthInMeters="18.74"/>
        <edge id=":C_13" samples="82" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.88" medianQueueLengthInMeters="16.59" percentileQueueLengthInMeters="19.76"/>
        <edge id="E_in" samples="270" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="16.20" medianQueueLengthInMeters="5.20" percentileQueueLengthInMeters="16.20"/>
        <edge id="N_in" samples="193" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="24.63" medianQueueLengthInMeters="15.26" percentileQueueLengthInMeters="23.18"/>
        <edge id="S_in" samples="422" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="16.86" medianQueueLengthInMeters="10.48" percentileQueueLengthInMeters="15.82"/>
        <edge id="W_in" samples="144" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.70" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="10.13"/>
    </interval>
    <interval begin="300.00" end="360.00">
        <edge id="E_in" samples="37" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.24" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.16"/>
        <edge id="N_in" samples="109" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="34.72" medianQueueLengthInMeters="22.12" percentileQueueLengthInMeters="25.85"/>
        <edge id="S_in" samples="77" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="8.21" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="7.56"/>
        <edge id="W_in" samples="85" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="29.46" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="29.30"/>
    </interval>
    <interval begin="360.00" end="420.00">
        <edge id=":C_1" samples="11" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="18.70" medianQueueLengthInMeters="18.62" percentileQueueLengthInMeters="18.67"/>
        <edge id="E_in" samples="12" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.23" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.23"/>
        <edge id="N_in" samples="203" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="25.80" medianQueueLengthInMeters="12.73" percentileQueueLengthInMeters="23.98"/>
        <edge id="S_in" samples="181" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="27.65" medianQueueLengthInMeters="5.92" percentileQueueLengthInMeters="27.21"/>
        <edge id="W_in" samples="61" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.65" medianQueueLengthInMeters="5.59" percentileQueueLengthInMeters="5.59"/>
    </interval>
    <interval begin="420.00" end="480.00">
        <edge id=":C_1" samples="9" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="17.12" medianQueueLengthInMeters="16.89" percentileQueueLengthInMeters="17.09"/>
        <edge id="E_in" samples="169" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="9.24" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="8.89"/>
        <edge id="N_in" samples="126" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="15.34" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="8.25"/>
        <edge id="S_in" samples="95" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.24" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.16"/>
        <edge id="W_in" samples="82" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="7.73" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="7.67"/>
    </interval>
    <interval begin="480.00" end="540.00">
        <edge id=":C_5" samples="10" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="18.81" medianQueueLengthInMeters="18.70" percentileQueueLengthInMeters="18.79"/>
        <edge id=":C_7" samples="33" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="15.24" medianQueueLengthInMeters="15.17" percentileQueueLengthInMeters="15.20"/>
        <edge id=":C_8" samples="10" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="6.61" medianQueueLengthInMeters="6.38" percentileQueueLengthInMeters="6.58"/>
        <edge id=":C_12" samples="39" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="10.30" medianQueueLengthInMeters="10.14" percentileQueueLengthInMeters="10.17"/>
        <edge id="E_in" samples="53" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.50" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="19.35"/>
        <edge id="N_in" samples="78" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="13.62" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="13.15"/>
        <edge id="S_in" samples="54" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="10.66" medianQueueLengthInMeters="10.61" percentileQueueLengthInMeters="10.61"/>
        <edge id="W_in" samples="70" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="14.15" medianQueueLengthInMeters="12.77" percentileQueueLengthInMeters="12.77"/>
    </interval>
    <interval begin="540.00" end="600.00">
        <edge id=":C_11" samples="11" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="13.54" medianQueueLengthInMeters="13.45" percentileQueueLengthInMeters="13.54"/>
        <edge id=":C_13" samples="3" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="17.08" medianQueueLengthInMeters="16.99" percentileQueueLengthInMeters="17.07"/>
        <edge id="E_in" samples="85" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.25" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.14"/>
        <edge id="N_in" samples="73" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.40" maxQueueLengthInMeters="17.94" medianQueueLengthInMeters="5.11" percentileQueueLengthInMeters="17.49"/>
        <edge id="S_in" samples="229" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="32.68" medianQueueLengthInMeters="10.82" percentileQueueLengthInMeters="32.45"/>
        <edge id="W_in" samples="32" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.18" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.17"/>
    </interval>
    <interval begin="600.00" end="660.00">
        <edge id=":C_15" samples="8" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="9.75" medianQueueLengthInMeters="9.45" percentileQueueLengthInMeters="9.72"/>
        <edge id="E_in" samples="84" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="21.98" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="20.29"/>
        <edge id="N_in" samples="198" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="29.87" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="26.55"/>
        <edge id="S_in" samples="98" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="13.95" medianQueueLengthInMeters="5.13" percentileQueueLengthInMeters="13.45"/>
        <edge id="W_in" samples="95" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="24.14" medianQueueLengthInMeters="5.17" percentileQueueLengthInMeters="24.06"/>
    </interval>
    <interval begin="660.00" end="720.00">
        <edge id=":C_13" samples="27" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.79" medianQueueLengthInMeters="20.70" percentileQueueLengthInMeters="20.73"/>
        <edge id=":C_15" samples="2" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="17.14" medianQueueLengthInMeters="16.63" percentileQueueLengthInMeters="17.09"/>
        <edge id="E_in" samples="49" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.24" medianQueueLengthInMeters="5.09" percentileQueueLengthInMeters="5.21"/>
        <edge id="N_in" samples="60" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.25" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.19"/>
        <edge id="S_in" samples="160" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="21.62" medianQueueLengthInMeters="5.23" percentileQueueLengthInMeters="20.74"/>
        <edge id="W_in" samples="24" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.25" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.18"/>
    </interval>
    <interval begin="720.00" end="780.00">
        <edge id=":C_5" samples="1" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.98" medianQueueLengthInMeters="20.98" percentileQueueLengthInMeters="20.98"/>
        <edge id="E_in" samples="7" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.18" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.16"/>
        <edge id="N_in" samples="34" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.22" medianQueueLengthInMeters="5.09" percentileQueueLengthInMeters="5.17"/>
        <edge id="S_in" samples="119" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="21.24" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="20.50"/>
        <edge id="W_in" samples="20" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.25" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.18"/>
    </interval>
    <interval begin="780.00" end="840.00">
        <edge id=":C_1" samples="21" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="17.88" medianQueueLengthInMeters="17.62" percentileQueueLengthInMeters="17.86"/>
        <edge id=":C_9" samples="11" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="17.25" medianQueueLengthInMeters="17.13" percentileQueueLengthInMeters="17.22"/>
        <edge id=":C_11" samples="46" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="18.22" medianQueueLengthInMeters="17.79" percentileQueueLengthInMeters="18.06"/>
        <edge id="E_in" samples="84" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="30.13" medianQueueLengthInMeters="5.14" percentileQueueLengthInMeters="29.67"/>
        <edge id="N_in" samples="236" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="20.32" medianQueueLengthInMeters="9.96" percentileQueueLengthInMeters="13.28"/>
        <edge id="S_in" samples="358" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="24.75" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="17.65"/>
        <edge id="W_in" samples="217" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="13.91" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="13.00"/>
    </interval>
    <interval begin="840.00" end="900.00">
        <edge id=":C_5" samples="2" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.72" medianQueueLengthInMeters="17.93" percentileQueueLengthInMeters="20.44"/>
        <edge id="E_in" samples="105" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.34" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="11.20"/>
        <edge id="N_in" samples="113" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.23" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.17"/>
        <edge id="S_in" samples="239" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="21.70" medianQueueLengthInMeters="5.26" percentileQueueLengthInMeters="20.66"/>
        <edge id="W_in" samples="146" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="32.68" medianQueueLengthInMeters="5.14" percentileQueueLengthInMeters="32.15"/>
    </interval>
    <interval begin="900.00" end="960.00">
        <edge id="E_in" samples="15" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.21" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.20"/>
        <edge id="N_in" samples="29" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="14.27" medianQueueLengthInMeters="5.11" percentileQueueLengthInMeters="14.17"/>
        <edge id="S_in" samples="73" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.24" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.20"/>
        <edge id="W_in" samples="93" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.98" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="11.90"/>
    </interval>
    <interval begin="960.00" end="1020.00">
        <edge id=":C_0" samples="10" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="9.18" medianQueueLengthInMeters="8.89" percentileQueueLengthInMeters="9.15"/>
        <edge id=":C_1" samples="39" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="17.08" medianQueueLengthInMeters="16.97" percentileQueueLengthInMeters="16.99"/>
        <edge id=":C_5" samples="14" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.99" medianQueueLengthInMeters="17.54" percentileQueueLengthInMeters="20.93"/>
        <edge id=":C_7" samples="9" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="18.30" medianQueueLengthInMeters="18.01" percentileQueueLengthInMeters="18.26"/>
        <edge id=":C_8" samples="3" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.41" medianQueueLengthInMeters="11.29" percentileQueueLengthInMeters="11.40"/>
        <edge id=":C_9" samples="9" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="15.90" medianQueueLengthInMeters="15.68" percentileQueueLengthInMeters="15.87"/>
        <edge id=":C_13" samples="81" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.60" medianQueueLengthInMeters="17.49" percentileQueueLengthInMeters="19.39"/>
        <edge id="E_in" samples="213" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="22.33" medianQueueLengthInMeters="8.55" percentileQueueLengthInMeters="9.77"/>
        <edge id="N_in" samples="383" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="39.28" medianQueueLengthInMeters="12.35" percentileQueueLengthInMeters="36.39"/>
        <edge id="S_in" samples="390" maxQueueLengthInVehicles="4.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="34.54" medianQueueLengthInMeters="9.38" percentileQueueLengthInMeters="33.71"/>
        <edge id="W_in" samples="190" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="10.20" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="10.15"/>
    </interval>
    <interval begin="1020.00" end="1080.00">
        <edge id="E_in" samples="78" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="16.18" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="16.02"/>
        <edge id="N_in" samples="217" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="33.43" medianQueueLengthInMeters="5.17" percentileQueueLengthInMeters="33.27"/>
        <edge id="S_in" samples="473" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="36.10" medianQueueLengthInMeters="13.20" percentileQueueLengthInMeters="32.53"/>
        <edge id="W_in" samples="132" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="6.22" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="6.06"/>
    </interval>
    <interval begin="1080.00" end="1140.00">
        <edge id=":C_1" samples="4" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.90" medianQueueLengthInMeters="20.46" percentileQueueLengthInMeters="20.88"/>
        <edge id=":C_5" samples="15" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="18.26" medianQueueLengthInMeters="18.10" percentileQueueLengthInMeters="18.19"/>
        <edge id=":C_9" samples="11" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="8.30" medianQueueLengthInMeters="8.13" percentileQueueLengthInMeters="8.25"/>
        <edge id=":C_13" samples="22" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.42" medianQueueLengthInMeters="20.32" percentileQueueLengthInMeters="20.36"/>
        <edge id="E_in" samples="17" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.20" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.20"/>
        <edge id="N_in" samples="41" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.24" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.15"/>
        <edge id="S_in" samples="270" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="43.02" medianQueueLengthInMeters="12.90" percentileQueueLengthInMeters="36.15"/>
        <edge id="W_in" samples="74" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.23" medianQueueLengthInMeters="5.09" percentileQueueLengthInMeters="5.13"/>
    </interval>
    <interval begin="1140.00" end="1200.00">
        <edge id=":C_1" samples="16" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.99" medianQueueLengthInMeters="19.68" percentileQueueLengthInMeters="20.92"/>
        <edge id=":C_3" samples="1" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.94" medianQueueLengthInMeters="19.94" percentileQueueLengthInMeters="19.94"/>
        <edge id="E_in" samples="6" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.19" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.18"/>
        <edge id="N_in" samples="51" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.19" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.18"/>
        <edge id="S_in" samples="102" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="27.48" medianQueueLengthInMeters="5.14" percentileQueueLengthInMeters="24.64"/>
        <edge id="W_in" samples="134" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="13.88" medianQueueLengthInMeters="7.50" percentileQueueLengthInMeters="13.26"/>
    </interval>
    <interval begin="1200.00" end="1236.10">
        <edge id="N_in" samples="22" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="15.54" medianQueueLengthInMeters="5.12" percentileQueueLengthInMeters="15.45"/>
        <edge id="S_in" samples="34" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.35" maxQueueLengthInMeters="24.02" medianQueueLengthInMeters="5.16" percentileQueueLengthInMeters="23.88"/>
        <edge id="W_in" samples="8" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.22" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.20"/>
    </interval>
</queue-export>
