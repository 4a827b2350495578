<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-17T09:40:46.056878+00:00 by Eclipse SUMO libsumo 1.28.0
<libsumoConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/libsumoConfiguration.xsd">

    <input>
        <net-file value="/tmp/wtcmp/networks/intersection.net.xml"/>
        <route-files value="/tmp/wtcmp/routes/intersection.rou.xml,/tmp/mach3-sumo-2s4o4chd/intersection.background.rou.xml"/>
    </input>

    <output>
        <queue-output value="/tmp/wtcmp/evaluation/compare/intersection/yield/sumo/seed1.queue.xml"/>
        <queue-output.aggregation value="60"/>
        <queue-output.percentile value="95"/>
        <tripinfo-output value="/tmp/wtcmp/evaluation/compare/intersection/yield/sumo/seed1.tripinfo.xml"/>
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
        <device.ssm.file value="/tmp/wtcmp/evaluation/compare/intersection/yield/sumo/seed1.ssm.xml"/>
    </ssm_device>

    <random_number>
        <seed value="1"/>
    </random_number>

</libsumoConfiguration>
-->

<queue-export xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/queue_file.xsd">
    <interval begin="0.00" end="60.00">
        <edge id=":C_4" samples="4" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.44" medianQueueLengthInMeters="11.32" percentileQueueLengthInMeters="11.43"/>
        <edge id=":C_5" samples="19" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.23" medianQueueLengthInMeters="20.18" percentileQueueLengthInMeters="20.20"/>
        <edge id="E_in" samples="86" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.22" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.17"/>
        <edge id="N_in" samples="220" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="58.41" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="58.25"/>
        <edge id="S_in" samples="184" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="92.54" medianQueueLengthInMeters="13.05" percentileQueueLengthInMeters="92.38"/>
        <edge id="W_in" samples="143" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="92.54" medianQueueLengthInMeters="12.66" percentileQueueLengthInMeters="92.38"/>
    </interval>
    <interval begin="60.00" end="120.00">
        <edge id=":C_0" samples="16" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="8.60" medianQueueLengthInMeters="8.58" percentileQueueLengthInMeters="8.58"/>
        <edge id=":C_3" samples="2" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="12.69" medianQueueLengthInMeters="12.62" percentileQueueLengthInMeters="12.68"/>
        <edge id=":C_4" samples="16" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="10.92" medianQueueLengthInMeters="7.37" percentileQueueLengthInMeters="8.42"/>
        <edge id="E_in" samples="275" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="95.63" medianQueueLengthInMeters="14.71" percentileQueueLengthInMeters="95.53"/>
        <edge id="N_in" samples="158" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="12.30" medianQueueLengthInMeters="8.30" percentileQueueLengthInMeters="12.26"/>
        <edge id="S_in" samples="349" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="95.86" medianQueueLengthInMeters="15.04" percentileQueueLengthInMeters="95.70"/>
        <edge id="W_in" samples="247" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="65.98" medianQueueLengthInMeters="5.14" percentileQueueLengthInMeters="65.82"/>
    </interval>
    <interval begin="120.00" end="180.00">
        <edge id=":C_0" samples="62" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="8.79" medianQueueLengthInMeters="5.91" percentileQueueLengthInMeters="8.64"/>
        <edge id=":C_5" samples="25" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="14.67" medianQueueLengthInMeters="13.68" percentileQueueLengthInMeters="14.52"/>
        <edge id=":C_7" samples="90" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.96" medianQueueLengthInMeters="13.35" percentileQueueLengthInMeters="19.58"/>
        <edge id=":C_8" samples="12" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.48" medianQueueLengthInMeters="5.99" percentileQueueLengthInMeters="11.41"/>
        <edge id=":C_12" samples="9" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="7.37" medianQueueLengthInMeters="7.15" percentileQueueLengthInMeters="7.37"/>
        <edge id=":C_15" samples="8" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="15.55" medianQueueLengthInMeters="15.31" percentileQueueLengthInMeters="15.53"/>
        <edge id="E_in" samples="599" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="97.19" medianQueueLengthInMeters="14.39" percentileQueueLengthInMeters="97.03"/>
        <edge id="N_in" samples="364" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="14.05" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="13.17"/>
        <edge id="S_in" samples="843" maxQueueLengthInVehicles="4.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="4.00" maxQueueLengthInMeters="36.70" medianQueueLengthInMeters="15.46" percentileQueueLengthInMeters="34.86"/>
        <edge id="W_in" samples="696" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="56.02" medianQueueLengthInMeters="5.58" percentileQueueLengthInMeters="55.62"/>
    </interval>
    <interval begin="180.00" end="240.00">
        <edge id=":C_3" samples="10" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="17.01" medianQueueLengthInMeters="16.74" percentileQueueLengthInMeters="16.97"/>
        <edge id=":C_5" samples="41" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.68" medianQueueLengthInMeters="18.38" percentileQueueLengthInMeters="20.23"/>
        <edge id=":C_11" samples="20" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.51" medianQueueLengthInMeters="11.32" percentileQueueLengthInMeters="11.43"/>
        <edge id=":C_13" samples="25" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="16.34" medianQueueLengthInMeters="16.01" percentileQueueLengthInMeters="16.28"/>
        <edge id=":C_15" samples="78" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.97" medianQueueLengthInMeters="5.83" percentileQueueLengthInMeters="5.86"/>
        <edge id="E_in" samples="520" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="24.48" medianQueueLengthInMeters="5.92" percentileQueueLengthInMeters="15.63"/>
        <edge id="N_in" samples="538" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="24.42" medianQueueLengthInMeters="10.03" percentileQueueLengthInMeters="22.76"/>
        <edge id="S_in" samples="1053" maxQueueLengthInVehicles="4.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="4.00" maxQueueLengthInMeters="108.73" medianQueueLengthInMeters="27.49" percentileQueueLengthInMeters="88.11"/>
        <edge id="W_in" samples="870" maxQueueLengthInVehicles="4.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="81.40" medianQueueLengthInMeters="22.09" percentileQueueLengthInMeters="72.46"/>
    </interval>
    <interval begin="240.00" end="300.00">
        <edge id=":C_5" samples="600" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.22" medianQueueLengthInMeters="20.22" percentileQueueLengthInMeters="20.22"/>
        <edge id=":C_15" samples="367" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="14.71" medianQueueLengthInMeters="13.33" percentileQueueLengthInMeters="13.55"/>
        <edge id="E_in" samples="1200" maxQueueLengthInVehicles="7.00" medianQueueLengthInVehicles="3.00" percentileQueueLengthInVehicles="5.00" maxQueueLengthInMeters="71.37" medianQueueLengthInMeters="34.26" percentileQueueLengthInMeters="49.36"/>
        <edge id="N_in" samples="1187" maxQueueLengthInVehicles="7.00" medianQueueLengthInVehicles="4.00" percentileQueueLengthInVehicles="6.00" maxQueueLengthInMeters="59.93" medianQueueLengthInMeters="43.32" percentileQueueLengthInMeters="57.71"/>
        <edge id="S_in" samples="1200" maxQueueLengthInVehicles="11.00" medianQueueLengthInVehicles="6.00" percentileQueueLengthInVehicles="9.05" maxQueueLengthInMeters="105.00" medianQueueLengthInMeters="53.54" percentileQueueLengthInMeters="86.02"/>
        <edge id="W_in" samples="1184" maxQueueLengthInVehicles="6.00" medianQueueLengthInVehicles="4.00" percentileQueueLengthInVehicles="5.00" maxQueueLengthInMeters="56.05" medianQueueLengthInMeters="39.39" percentileQueueLengthInMeters="41.76"/>
    </interval>
    <interval begin="300.00" end="360.00">
        <edge id=":C_0" samples="18" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="9.13" medianQueueLengthInMeters="8.66" percentileQueueLengthInMeters="9.09"/>
        <edge id=":C_5" samples="177" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.22" medianQueueLengthInMeters="20.22" percentileQueueLengthInMeters="20.22"/>
        <edge id=":C_7" samples="124" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.74" medianQueueLengthInMeters="19.74" percentileQueueLengthInMeters="19.74"/>
        <edge id=":C_8" samples="17" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.48" medianQueueLengthInMeters="11.11" percentileQueueLengthInMeters="11.48"/>
        <edge id="E_in" samples="1115" maxQueueLengthInVehicles="7.00" medianQueueLengthInVehicles="5.00" percentileQueueLengthInVehicles="7.00" maxQueueLengthInMeters="71.01" medianQueueLengthInMeters="59.06" percentileQueueLengthInMeters="62.28"/>
        <edge id="N_in" samples="1141" maxQueueLengthInVehicles="7.00" medianQueueLengthInVehicles="5.00" percentileQueueLengthInVehicles="7.00" maxQueueLengthInMeters="58.63" medianQueueLengthInMeters="54.99" percentileQueueLengthInMeters="58.32"/>
        <edge id="S_in" samples="1143" maxQueueLengthInVehicles="11.00" medianQueueLengthInVehicles="6.00" percentileQueueLengthInVehicles="11.00" maxQueueLengthInMeters="108.76" medianQueueLengthInMeters="69.16" percentileQueueLengthInMeters="106.61"/>
        <edge id="W_in" samples="1058" maxQueueLengthInVehicles="7.00" medianQueueLengthInVehicles="5.00" percentileQueueLengthInVehicles="7.00" maxQueueLengthInMeters="69.96" medianQueueLengthInMeters="48.66" percentileQueueLengthInMeters="66.15"/>
    </interval>
    <interval begin="360.00" end="394.50">
        <edge id=":C_7" samples="3" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.98" medianQueueLengthInMeters="11.90" percentileQueueLengthInMeters="11.97"/>
        <edge id="E_in" samples="493" maxQueueLengthInVehicles="4.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="37.93" medianQueueLengthInMeters="24.92" percentileQueueLengthInMeters="37.63"/>
        <edge id="N_in" samples="499" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="30.35" medianQueueLengthInMeters="12.61" percentileQueueLengthInMeters="28.43"/>
        <edge id="S_in" samples="533" maxQueueLengthInVehicles="6.00" medianQueueLengthInVehicles="3.00" percentileQueueLengthInVehicles="5.00" maxQueueLengthInMeters="80.44" medianQueueLengthInMeters="27.61" percentileQueueLengthInMeters="76.73"/>
        <edge id="W_in" samples="403" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="22.08" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="20.53"/>
    </interval>
</queue-export>
