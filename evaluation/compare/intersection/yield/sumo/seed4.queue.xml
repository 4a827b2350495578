<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-20T01:01:45.986600+00:00 by Eclipse SUMO libsumo 1.28.0
<libsumoConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/libsumoConfiguration.xsd">

    <input>
        <net-file value="/work/main/networks/intersection.net.xml"/>
        <route-files value="/work/main/routes/intersection.rou.xml,/tmp/mach3-sumo-fvem473f/intersection.background.rou.xml"/>
    </input>

    <output>
        <queue-output value="/work/main/evaluation/compare/intersection/yield/sumo/seed4.queue.xml"/>
        <queue-output.aggregation value="60"/>
        <queue-output.percentile value="95"/>
        <tripinfo-output value="/work/main/evaluation/compare/intersection/yield/sumo/seed4.tripinfo.xml"/>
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
        <device.ssm.file value="/work/main/evaluation/compare/intersection/yield/sumo/seed4.ssm.xml"/>
    </ssm_device>

    <random_number>
        <seed value="4"/>
    </random_number>

</libsumoConfiguration>
-->

<queue-export xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/queue_file.xsd">
    <interval begin="0.00" end="60.00">
        <edge id=":C_1" samples="8" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="17.80" medianQueueLengthInMeters="17.49" percentileQueueLengthInMeters="17.77"/>
        <edge id=":C_7" samples="8" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="6.81" medianQueueLengthInMeters="6.58" percentileQueueLengthInMeters="6.78"/>
        <edge id="E_in" samples="274" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="17.90" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="12.63"/>
        <edge id="N_in" samples="250" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="13.96" medianQueueLengthInMeters="5.19" percentileQueueLengthInMeters="13.36"/>
        <edge id="S_in" samples="371" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="13.88" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="13.01"/>
        <edge id="W_in" samples="289" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="16.88" medianQueueLengthInMeters="5.12" percentileQueueLengthInMeters="13.69"/>
    </interval>
    <interval begin="60.00" end="120.00">
        <edge id=":C_9" samples="10" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="17.73" medianQueueLengthInMeters="17.66" percentileQueueLengthInMeters="17.71"/>
        <edge id="E_in" samples="117" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.23" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.14"/>
        <edge id="N_in" samples="235" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="17.76" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="16.46"/>
        <edge id="S_in" samples="156" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="13.90" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="13.16"/>
        <edge id="W_in" samples="136" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="17.76" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="13.39"/>
    </interval>
    <interval begin="120.00" end="180.00">
        <edge id=":C_1" samples="54" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="18.66" medianQueueLengthInMeters="16.55" percentileQueueLengthInMeters="18.32"/>
        <edge id=":C_3" samples="66" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.40" medianQueueLengthInMeters="18.22" percentileQueueLengthInMeters="19.37"/>
        <edge id=":C_5" samples="11" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.08" medianQueueLengthInMeters="19.79" percentileQueueLengthInMeters="20.03"/>
        <edge id=":C_11" samples="27" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="16.11" medianQueueLengthInMeters="15.88" percentileQueueLengthInMeters="16.02"/>
        <edge id=":C_13" samples="25" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.95" medianQueueLengthInMeters="19.39" percentileQueueLengthInMeters="20.86"/>
        <edge id="E_in" samples="388" maxQueueLengthInVehicles="6.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="6.00" maxQueueLengthInMeters="70.26" medianQueueLengthInMeters="16.55" percentileQueueLengthInMeters="67.36"/>
        <edge id="N_in" samples="529" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="27.64" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="16.56"/>
        <edge id="S_in" samples="422" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="38.03" medianQueueLengthInMeters="15.34" percentileQueueLengthInMeters="31.42"/>
        <edge id="W_in" samples="377" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="32.17" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="30.73"/>
    </interval>
    <interval begin="180.00" end="240.00">
        <edge id=":C_1" samples="600" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="15.64" medianQueueLengthInMeters="15.36" percentileQueueLengthInMeters="15.36"/>
        <edge id="E_in" samples="1195" maxQueueLengthInVehicles="10.00" medianQueueLengthInVehicles="7.00" percentileQueueLengthInVehicles="10.00" maxQueueLengthInMeters="94.67" medianQueueLengthInMeters="64.41" percentileQueueLengthInMeters="93.13"/>
        <edge id="N_in" samples="987" maxQueueLengthInVehicles="5.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="5.00" maxQueueLengthInMeters="48.38" medianQueueLengthInMeters="20.10" percentileQueueLengthInMeters="46.95"/>
        <edge id="S_in" samples="1058" maxQueueLengthInVehicles="8.00" medianQueueLengthInVehicles="4.00" percentileQueueLengthInVehicles="7.00" maxQueueLengthInMeters="72.84" medianQueueLengthInMeters="32.94" percentileQueueLengthInMeters="59.99"/>
        <edge id="W_in" samples="1087" maxQueueLengthInVehicles="9.00" medianQueueLengthInVehicles="5.00" percentileQueueLengthInVehicles="8.00" maxQueueLengthInMeters="87.73" medianQueueLengthInMeters="39.92" percentileQueueLengthInMeters="75.14"/>
    </interval>
    <interval begin="240.00" end="300.00">
        <edge id=":C_1" samples="110" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="15.36" medianQueueLengthInMeters="15.36" percentileQueueLengthInMeters="15.36"/>
        <edge id=":C_9" samples="13" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.65" medianQueueLengthInMeters="20.07" percentileQueueLengthInMeters="20.60"/>
        <edge id=":C_13" samples="20" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="18.90" medianQueueLengthInMeters="18.50" percentileQueueLengthInMeters="18.85"/>
        <edge id="E_in" samples="1104" maxQueueLengthInVehicles="11.00" medianQueueLengthInVehicles="4.00" percentileQueueLengthInVehicles="11.00" maxQueueLengthInMeters="109.21" medianQueueLengthInMeters="78.68" percentileQueueLengthInMeters="105.05"/>
        <edge id="N_in" samples="843" maxQueueLengthInVehicles="7.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="6.00" maxQueueLengthInMeters="71.34" medianQueueLengthInMeters="20.10" percentileQueueLengthInMeters="68.25"/>
        <edge id="S_in" samples="727" maxQueueLengthInVehicles="8.00" medianQueueLengthInVehicles="3.00" percentileQueueLengthInVehicles="8.00" maxQueueLengthInMeters="70.00" medianQueueLengthInMeters="21.11" percentileQueueLengthInMeters="69.94"/>
        <edge id="W_in" samples="1068" maxQueueLengthInVehicles="10.00" medianQueueLengthInVehicles="5.00" percentileQueueLengthInVehicles="9.00" maxQueueLengthInMeters="109.18" medianQueueLengthInMeters="57.52" percentileQueueLengthInMeters="96.56"/>
    </interval>
    <interval begin="300.00" end="360.00">
        <edge id=":C_1" samples="15" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="18.52" medianQueueLengthInMeters="18.41" percentileQueueLengthInMeters="18.47"/>
        <edge id=":C_5" samples="2" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.44" medianQueueLengthInMeters="20.39" percentileQueueLengthInMeters="20.44"/>
        <edge id=":C_9" samples="2" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="16.86" medianQueueLengthInMeters="16.80" percentileQueueLengthInMeters="16.85"/>
        <edge id="E_in" samples="688" maxQueueLengthInVehicles="6.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="5.00" maxQueueLengthInMeters="106.67" medianQueueLengthInMeters="35.80" percentileQueueLengthInMeters="80.39"/>
        <edge id="N_in" samples="481" maxQueueLengthInVehicles="4.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="54.54" medianQueueLengthInMeters="15.25" percentileQueueLengthInMeters="48.59"/>
        <edge id="S_in" samples="349" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="13.98" medianQueueLengthInMeters="12.34" percentileQueueLengthInMeters="13.30"/>
        <edge id="W_in" samples="933" maxQueueLengthInVehicles="6.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="5.00" maxQueueLengthInMeters="69.31" medianQueueLengthInMeters="32.10" percentileQueueLengthInMeters="61.29"/>
    </interval>
    <interval begin="360.00" end="382.60">
        <edge id="E_in" samples="95" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.22" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.12"/>
        <edge id="N_in" samples="140" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.23" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.10"/>
        <edge id="S_in" samples="160" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="13.87" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="12.98"/>
        <edge id="W_in" samples="116" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="23.60" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="22.95"/>
    </interval>
</queue-export>
