<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-24T02:16:36.865963+00:00 by Eclipse SUMO libsumo 1.28.0
<libsumoConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/libsumoConfiguration.xsd">

    <input>
        <net-file value="/work/main/networks/intersection.net.xml"/>
        <route-files value="/work/main/routes/intersection.rou.xml,/tmp/mach3-sumo-z7dn44_p/intersection.background.rou.xml"/>
    </input>

    <output>
        <queue-output value="/work/main/evaluation/compare/intersection/yield/sumo/seed3.queue.xml"/>
        <queue-output.aggregation value="60"/>
        <queue-output.percentile value="95"/>
        <tripinfo-output value="/work/main/evaluation/compare/intersection/yield/sumo/seed3.tripinfo.xml"/>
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
        <device.ssm.file value="/work/main/evaluation/compare/intersection/yield/sumo/seed3.ssm.xml"/>
    </ssm_device>

    <random_number>
        <seed value="3"/>
    </random_number>

</libsumoConfiguration>
-->

<queue-export xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/queue_file.xsd">
    <interval begin="0.00" end="60.00">
        <edge id=":C_9" samples="27" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.53" medianQueueLengthInMeters="19.47" percentileQueueLengthInMeters="19.51"/>
        <edge id=":C_11" samples="9" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="17.34" medianQueueLengthInMeters="17.09" percentileQueueLengthInMeters="17.31"/>
        <edge id="E_in" samples="67" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.24" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.19"/>
        <edge id="N_in" samples="278" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="55.54" medianQueueLengthInMeters="12.51" percentileQueueLengthInMeters="55.45"/>
        <edge id="S_in" samples="197" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="36.42" medianQueueLengthInMeters="12.48" percentileQueueLengthInMeters="36.24"/>
        <edge id="W_in" samples="24" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.23" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.19"/>
    </interval>
    <interval begin="60.00" end="120.00">
        <edge id=":C_1" samples="9" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.90" medianQueueLengthInMeters="20.67" percentileQueueLengthInMeters="20.87"/>
        <edge id=":C_7" samples="10" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="17.51" medianQueueLengthInMeters="17.36" percentileQueueLengthInMeters="17.48"/>
        <edge id=":C_9" samples="27" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.85" medianQueueLengthInMeters="20.28" percentileQueueLengthInMeters="20.82"/>
        <edge id=":C_11" samples="1" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="16.09" medianQueueLengthInMeters="16.09" percentileQueueLengthInMeters="16.09"/>
        <edge id="E_in" samples="171" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="16.55" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="15.78"/>
        <edge id="N_in" samples="489" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="29.02" medianQueueLengthInMeters="12.87" percentileQueueLengthInMeters="26.54"/>
        <edge id="S_in" samples="593" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="17.12" medianQueueLengthInMeters="12.04" percentileQueueLengthInMeters="15.55"/>
        <edge id="W_in" samples="478" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="28.47" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="27.96"/>
    </interval>
    <interval begin="120.00" end="180.00">
        <edge id=":C_1" samples="15" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="14.94" medianQueueLengthInMeters="14.45" percentileQueueLengthInMeters="14.89"/>
        <edge id="E_in" samples="172" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.25" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.11"/>
        <edge id="N_in" samples="457" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="36.04" medianQueueLengthInMeters="12.25" percentileQueueLengthInMeters="27.35"/>
        <edge id="S_in" samples="222" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="13.73" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="12.88"/>
        <edge id="W_in" samples="108" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="37.25" medianQueueLengthInMeters="16.83" percentileQueueLengthInMeters="27.67"/>
    </interval>
    <interval begin="180.00" end="240.00">
        <edge id=":C_0" samples="1" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="4.50" medianQueueLengthInMeters="4.50" percentileQueueLengthInMeters="4.50"/>
        <edge id=":C_3" samples="1" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="18.79" medianQueueLengthInMeters="18.79" percentileQueueLengthInMeters="18.79"/>
        <edge id=":C_8" samples="15" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.27" medianQueueLengthInMeters="10.99" percentileQueueLengthInMeters="11.22"/>
        <edge id=":C_11" samples="9" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="17.51" medianQueueLengthInMeters="17.26" percentileQueueLengthInMeters="17.47"/>
        <edge id="E_in" samples="43" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="7.27" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="7.21"/>
        <edge id="N_in" samples="210" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.55" maxQueueLengthInMeters="49.68" medianQueueLengthInMeters="25.99" percentileQueueLengthInMeters="49.53"/>
        <edge id="S_in" samples="155" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="24.75" medianQueueLengthInMeters="10.13" percentileQueueLengthInMeters="24.47"/>
        <edge id="W_in" samples="138" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="16.26" medianQueueLengthInMeters="6.67" percentileQueueLengthInMeters="16.03"/>
    </interval>
    <interval begin="240.00" end="300.00">
        <edge id=":C_0" samples="1" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="10.90" medianQueueLengthInMeters="10.90" percentileQueueLengthInMeters="10.90"/>
        <edge id=":C_1" samples="9" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.90" medianQueueLengthInMeters="20.50" percentileQueueLengthInMeters="20.86"/>
        <edge id=":C_5" samples="24" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="16.78" medianQueueLengthInMeters="16.08" percentileQueueLengthInMeters="16.76"/>
        <edge id=":C_11" samples="96" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="17.19" medianQueueLengthInMeters="15.51" percentileQueueLengthInMeters="17.18"/>
        <edge id=":C_13" samples="29" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.46" medianQueueLengthInMeters="19.54" percentileQueueLengthInMeters="20.28"/>
        <edge id="E_in" samples="250" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="21.59" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="16.85"/>
        <edge id="N_in" samples="353" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="36.10" medianQueueLengthInMeters="10.28" percentileQueueLengthInMeters="29.99"/>
        <edge id="S_in" samples="264" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="31.29" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="24.88"/>
        <edge id="W_in" samples="213" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="13.86" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="12.73"/>
    </interval>
    <interval begin="300.00" end="360.00">
        <edge id="E_in" samples="18" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.22" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.18"/>
        <edge id="N_in" samples="91" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.22" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.19"/>
        <edge id="S_in" samples="28" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.18" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.17"/>
        <edge id="W_in" samples="67" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.50" medianQueueLengthInMeters="18.15" percentileQueueLengthInMeters="19.34"/>
    </interval>
    <interval begin="360.00" end="420.00">
        <edge id=":C_1" samples="70" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.19" medianQueueLengthInMeters="15.00" percentileQueueLengthInMeters="19.07"/>
        <edge id=":C_13" samples="33" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="18.39" medianQueueLengthInMeters="17.90" percentileQueueLengthInMeters="18.25"/>
        <edge id="E_in" samples="144" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="10.99" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="10.93"/>
        <edge id="N_in" samples="268" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="21.50" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="20.49"/>
        <edge id="S_in" samples="267" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="38.79" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="26.30"/>
        <edge id="W_in" samples="243" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="20.88" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="19.84"/>
    </interval>
    <interval begin="420.00" end="480.00">
        <edge id=":C_1" samples="19" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.60" medianQueueLengthInMeters="17.93" percentileQueueLengthInMeters="19.50"/>
        <edge id=":C_15" samples="21" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.97" medianQueueLengthInMeters="18.66" percentileQueueLengthInMeters="19.93"/>
        <edge id="E_in" samples="399" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="20.42" medianQueueLengthInMeters="12.54" percentileQueueLengthInMeters="17.73"/>
        <edge id="N_in" samples="235" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="20.24" medianQueueLengthInMeters="5.20" percentileQueueLengthInMeters="20.05"/>
        <edge id="S_in" samples="247" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="37.30" medianQueueLengthInMeters="16.56" percentileQueueLengthInMeters="25.45"/>
        <edge id="W_in" samples="218" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="22.86" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="22.70"/>
    </interval>
    <interval begin="480.00" end="540.00">
        <edge id=":C_9" samples="9" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="9.79" medianQueueLengthInMeters="9.50" percentileQueueLengthInMeters="9.76"/>
        <edge id="E_in" samples="116" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="18.08" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="18.00"/>
        <edge id="N_in" samples="29" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.24" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.20"/>
        <edge id="S_in" samples="111" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.25" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.21"/>
        <edge id="W_in" samples="103" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.24" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.17"/>
    </interval>
    <interval begin="540.00" end="600.00">
        <edge id=":C_1" samples="1" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="16.97" medianQueueLengthInMeters="16.97" percentileQueueLengthInMeters="16.97"/>
        <edge id=":C_8" samples="10" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="7.96" medianQueueLengthInMeters="7.78" percentileQueueLengthInMeters="7.93"/>
        <edge id=":C_9" samples="16" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="18.49" medianQueueLengthInMeters="17.79" percentileQueueLengthInMeters="18.40"/>
        <edge id=":C_13" samples="7" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.32" medianQueueLengthInMeters="18.95" percentileQueueLengthInMeters="19.28"/>
        <edge id="E_in" samples="146" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.27" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.16"/>
        <edge id="N_in" samples="212" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="13.46" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="12.40"/>
        <edge id="S_in" samples="180" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.81" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="16.06"/>
        <edge id="W_in" samples="134" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.21" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.12"/>
    </interval>
    <interval begin="600.00" end="660.00">
        <edge id=":C_5" samples="9" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="10.35" medianQueueLengthInMeters="10.16" percentileQueueLengthInMeters="10.32"/>
        <edge id="E_in" samples="82" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="13.97" medianQueueLengthInMeters="5.14" percentileQueueLengthInMeters="13.54"/>
        <edge id="N_in" samples="44" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.23" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.22"/>
        <edge id="S_in" samples="57" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="33.59" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="18.00"/>
        <edge id="W_in" samples="49" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="6.22" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="6.07"/>
    </interval>
    <interval begin="660.00" end="720.00">
        <edge id=":C_1" samples="1" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="18.84" medianQueueLengthInMeters="18.84" percentileQueueLengthInMeters="18.84"/>
        <edge id=":C_5" samples="17" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.15" medianQueueLengthInMeters="19.89" percentileQueueLengthInMeters="20.13"/>
        <edge id=":C_7" samples="34" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.97" medianQueueLengthInMeters="19.35" percentileQueueLengthInMeters="19.96"/>
        <edge id=":C_15" samples="9" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="15.23" medianQueueLengthInMeters="15.15" percentileQueueLengthInMeters="15.21"/>
        <edge id="E_in" samples="426" maxQueueLengthInVehicles="4.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="34.45" medianQueueLengthInMeters="16.01" percentileQueueLengthInMeters="27.55"/>
        <edge id="N_in" samples="183" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.20" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.11"/>
        <edge id="S_in" samples="551" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="49.86" medianQueueLengthInMeters="5.21" percentileQueueLengthInMeters="33.50"/>
        <edge id="W_in" samples="261" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.73" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.58"/>
    </interval>
    <interval begin="720.00" end="780.00">
        <edge id=":C_0" samples="1" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="4.50" medianQueueLengthInMeters="4.50" percentileQueueLengthInMeters="4.50"/>
        <edge id="E_in" samples="6" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.17" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.16"/>
        <edge id="N_in" samples="48" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.21" medianQueueLengthInMeters="5.09" percentileQueueLengthInMeters="5.19"/>
        <edge id="S_in" samples="152" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="21.54" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="17.90"/>
        <edge id="W_in" samples="13" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.22" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.19"/>
    </interval>
    <interval begin="780.00" end="840.00">
        <edge id=":C_1" samples="12" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.62" medianQueueLengthInMeters="19.24" percentileQueueLengthInMeters="19.57"/>
        <edge id=":C_9" samples="10" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="18.97" medianQueueLengthInMeters="18.67" percentileQueueLengthInMeters="18.93"/>
        <edge id="E_in" samples="118" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.95" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.87"/>
        <edge id="N_in" samples="65" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="8.90" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.95"/>
        <edge id="S_in" samples="222" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="20.94" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="15.95"/>
        <edge id="W_in" samples="57" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.48" medianQueueLengthInMeters="5.09" percentileQueueLengthInMeters="5.26"/>
    </interval>
    <interval begin="840.00" end="848.30">
        <edge id="E_in" samples="7" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.21" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.18"/>
        <edge id="S_in" samples="14" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.24" medianQueueLengthInMeters="5.09" percentileQueueLengthInMeters="5.18"/>
        <edge id="W_in" samples="4" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.06" medianQueueLengthInMeters="5.04" percentileQueueLengthInMeters="5.06"/>
    </interval>
</queue-export>
