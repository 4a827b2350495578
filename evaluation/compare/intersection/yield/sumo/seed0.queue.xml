<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-24T02:31:14.943881+00:00 by Eclipse SUMO libsumo 1.28.0
<libsumoConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/libsumoConfiguration.xsd">

    <input>
        <net-file value="/work/main/networks/intersection.net.xml"/>
        <route-files value="/work/main/routes/intersection.rou.xml,/tmp/mach3-sumo-y33zvxxq/intersection.background.rou.xml"/>
    </input>

    <output>
        <queue-output value="/work/main/evaluation/compare/intersection/yield/sumo/seed0.queue.xml"/>
        <queue-output.aggregation value="60"/>
        <queue-output.percentile value="95"/>
        <tripinfo-output value="/work/main/evaluation/compare/intersection/yield/sumo/seed0.tripinfo.xml"/>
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
        <device.ssm.file value="/work/main/evaluation/compare/intersection/yield/sumo/seed0.ssm.xml"/>
    </ssm_device>

    <random_number>
        <seed value="0"/>
    </random_number>

</libsumoConfiguration>
-->

<queue-export xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/queue_file.xsd">
    <interval begin="0.00" end="60.00">
        <edge id=":C_9" samples="9" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.92" medianQueueLengthInMeters="20.67" percentileQueueLengthInMeters="20.89"/>
        <edge id="E_in" samples="51" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.23" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.22"/>
        <edge id="N_in" samples="62" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="13.94" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="13.60"/>
        <edge id="S_in" samples="29" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="25.81" medianQueueLengthInMeters="5.15" percentileQueueLengthInMeters="12.79"/>
        <edge id="W_in" samples="19" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.19" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.18"/>
    </interval>
    <interval begin="60.00" end="120.00">
        <edge id=":C_9" samples="2" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="18.66" medianQueueLengthInMeters="18.60" percentileQueueLengthInMeters="18.66"/>
        <edge id=":C_12" samples="1" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="6.03" medianQueueLengthInMeters="6.03" percentileQueueLengthInMeters="6.03"/>
        <edge id="E_in" samples="33" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.20" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.20"/>
        <edge id="N_in" samples="104" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="17.69" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="13.15"/>
        <edge id="S_in" samples="90" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="13.92" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="13.45"/>
        <edge id="W_in" samples="22" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.60" medianQueueLengthInMeters="5.15" percentileQueueLengthInMeters="20.52"/>
    </interval>
    <interval begin="120.00" end="180.00">
        <edge id="E_in" samples="172" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="14.00" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="13.12"/>
        <edge id="N_in" samples="83" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="6.20" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="6.16"/>
        <edge id="S_in" samples="233" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="21.50" medianQueueLengthInMeters="12.66" percentileQueueLengthInMeters="20.83"/>
        <edge id="W_in" samples="14" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.20" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.19"/>
    </interval>
    <interval begin="180.00" end="240.00">
        <edge id=":C_7" samples="12" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="18.77" medianQueueLengthInMeters="18.61" percentileQueueLengthInMeters="18.71"/>
        <edge id="E_in" samples="86" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.23" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.16"/>
        <edge id="N_in" samples="95" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.25" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.21"/>
        <edge id="S_in" samples="166" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="24.23" medianQueueLengthInMeters="15.02" percentileQueueLengthInMeters="23.92"/>
        <edge id="W_in" samples="18" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.24" medianQueueLengthInMeters="5.09" percentileQueueLengthInMeters="5.16"/>
    </interval>
    <interval begin="240.00" end="300.00">
        <edge id=":C_1" samples="6" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.95" medianQueueLengthInMeters="20.74" percentileQueueLengthInMeters="20.93"/>
        <edge id=":C_9" samples="10" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.07" medianQueueLengthInMeters="19.00" percentileQueueLengthInMeters="19.05"/>
        <edge id="E_in" samples="199" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="9.22" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="6.27"/>
        <edge id="N_in" samples="220" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="14.01" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="12.82"/>
        <edge id="S_in" samples="331" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="35.29" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="13.66"/>
        <edge id="W_in" samples="198" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="28.31" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="27.36"/>
    </interval>
    <interval begin="300.00" end="360.00">
        <edge id=":C_9" samples="42" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="15.32" medianQueueLengthInMeters="15.24" percentileQueueLengthInMeters="15.25"/>
        <edge id=":C_11" samples="9" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="18.78" medianQueueLengthInMeters="18.48" percentileQueueLengthInMeters="18.74"/>
        <edge id=":C_13" samples="49" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="15.07" medianQueueLengthInMeters="15.00" percentileQueueLengthInMeters="15.00"/>
        <edge id="E_in" samples="23" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.23" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.23"/>
        <edge id="N_in" samples="107" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="13.82" medianQueueLengthInMeters="5.14" percentileQueueLengthInMeters="13.24"/>
        <edge id="S_in" samples="255" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="25.27" medianQueueLengthInMeters="13.11" percentileQueueLengthInMeters="25.13"/>
        <edge id="W_in" samples="54" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.39" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.35"/>
    </interval>
    <interval begin="360.00" end="420.00">
        <edge id=":C_13" samples="27" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="14.77" medianQueueLengthInMeters="14.62" percentileQueueLengthInMeters="14.67"/>
        <edge id="E_in" samples="81" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="14.03" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="13.58"/>
        <edge id="N_in" samples="75" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="22.71" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="22.46"/>
        <edge id="S_in" samples="28" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="12.71" medianQueueLengthInMeters="5.13" percentileQueueLengthInMeters="12.59"/>
        <edge id="W_in" samples="57" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.21" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.14"/>
    </interval>
    <interval begin="420.00" end="480.00">
        <edge id="E_in" samples="6" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.21" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.19"/>
        <edge id="N_in" samples="34" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.23" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.21"/>
        <edge id="S_in" samples="48" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.24" medianQueueLengthInMeters="5.02" percentileQueueLengthInMeters="5.20"/>
        <edge id="W_in" samples="43" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.25" medianQueueLengthInMeters="5.09" percentileQueueLengthInMeters="5.23"/>
    </interval>
    <interval begin="480.00" end="540.00">
        <edge id=":C_7" samples="3" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.30" medianQueueLengthInMeters="19.19" percentileQueueLengthInMeters="19.29"/>
        <edge id="E_in" samples="73" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.82" medianQueueLengthInMeters="5.13" percentileQueueLengthInMeters="11.78"/>
        <edge id="N_in" samples="72" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="18.26" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="15.97"/>
        <edge id="S_in" samples="45" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="7.73" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="7.68"/>
        <edge id="W_in" samples="55" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.44" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.37"/>
    </interval>
    <interval begin="540.00" end="600.00">
        <edge id=":C_5" samples="9" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.45" medianQueueLengthInMeters="20.40" percentileQueueLengthInMeters="20.44"/>
        <edge id=":C_15" samples="1" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="15.99" medianQueueLengthInMeters="15.99" percentileQueueLengthInMeters="15.99"/>
        <edge id="E_in" samples="373" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="25.16" medianQueueLengthInMeters="8.47" percentileQueueLengthInMeters="20.95"/>
        <edge id="N_in" samples="304" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="17.90" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="16.50"/>
        <edge id="S_in" samples="80" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="16.73" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="16.51"/>
        <edge id="W_in" samples="155" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="9.16" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.34"/>
    </interval>
    <interval begin="600.00" end="660.00">
        <edge id=":C_4" samples="10" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="8.58" medianQueueLengthInMeters="8.02" percentileQueueLengthInMeters="8.46"/>
        <edge id=":C_8" samples="7" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.47" medianQueueLengthInMeters="11.25" percentileQueueLengthInMeters="11.45"/>
        <edge id=":C_9" samples="14" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.61" medianQueueLengthInMeters="19.54" percentileQueueLengthInMeters="19.58"/>
        <edge id=":C_13" samples="7" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="16.08" medianQueueLengthInMeters="15.78" percentileQueueLengthInMeters="16.04"/>
        <edge id="E_in" samples="128" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="13.17" medianQueueLengthInMeters="5.26" percentileQueueLengthInMeters="12.54"/>
        <edge id="N_in" samples="63" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="12.77" medianQueueLengthInMeters="11.62" percentileQueueLengthInMeters="12.00"/>
        <edge id="S_in" samples="29" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="18.47" medianQueueLengthInMeters="18.32" percentileQueueLengthInMeters="18.36"/>
        <edge id="W_in" samples="36" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="9.22" medianQueueLengthInMeters="6.30" percentileQueueLengthInMeters="9.11"/>
    </interval>
    <interval begin="660.00" end="720.00">
        <edge id=":C_15" samples="18" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="16.50" medianQueueLengthInMeters="16.26" percentileQueueLengthInMeters="16.43"/>
        <edge id="E_in" samples="71" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.24" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.22"/>
        <edge id="N_in" samples="61" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="14.60" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="14.42"/>
        <edge id="S_in" samples="29" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="13.67" medianQueueLengthInMeters="5.14" percentileQueueLengthInMeters="13.55"/>
        <edge id="W_in" samples="45" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="16.41" medianQueueLengthInMeters="10.37" percentileQueueLengthInMeters="14.24"/>
    </interval>
    <interval begin="720.00" end="780.00">
        <edge id=":C_5" samples="9" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="17.58" medianQueueLengthInMeters="17.35" percentileQueueLengthInMeters="17.55"/>
        <edge id=":C_9" samples="19" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="14.94" medianQueueLengthInMeters="14.78" percentileQueueLengthInMeters="14.86"/>
        <edge id=":C_15" samples="27" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="18.83" medianQueueLengthInMeters="18.78" percentileQueueLengthInMeters="18.80"/>
        <edge id="E_in" samples="250" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="21.58" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="20.43"/>
        <edge id="N_in" samples="395" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="33.33" medianQueueLengthInMeters="12.87" percentileQueueLengthInMeters="30.86"/>
        <edge id="S_in" samples="175" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.41" medianQueueLengthInMeters="7.45" percentileQueueLengthInMeters="11.40"/>
        <edge id="W_in" samples="171" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="21.02" medianQueueLengthInMeters="7.92" percentileQueueLengthInMeters="20.63"/>
    </interval>
    <interval begin="780.00" end="840.00">
        <edge id=":C_9" samples="17" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.89" medianQueueLengthInMeters="20.27" percentileQueueLengthInMeters="20.82"/>
        <edge id="E_in" samples="119" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="12.81" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="12.71"/>
        <edge id="N_in" samples="255" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="22.88" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="22.75"/>
        <edge id="S_in" samples="117" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="6.50" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="6.38"/>
        <edge id="W_in" samples="455" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="28.24" medianQueueLengthInMeters="12.50" percentileQueueLengthInMeters="26.53"/>
    </interval>
    <interval begin="840.00" end="900.00">
        <edge id=":C_1" samples="9" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.08" medianQueueLengthInMeters="20.04" percentileQueueLengthInMeters="20.07"/>
        <edge id=":C_3" samples="9" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="7.09" medianQueueLengthInMeters="6.95" percentileQueueLengthInMeters="7.06"/>
        <edge id=":C_5" samples="10" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="7.06" medianQueueLengthInMeters="6.95" percentileQueueLengthInMeters="7.03"/>
        <edge id=":C_9" samples="14" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.58" medianQueueLengthInMeters="20.44" percentileQueueLengthInMeters="20.53"/>
        <edge id=":C_13" samples="26" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.95" medianQueueLengthInMeters="19.52" percentileQueueLengthInMeters="19.87"/>
        <edge id="E_in" samples="107" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.84" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.18"/>
        <edge id="N_in" samples="103" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="13.86" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="13.27"/>
        <edge id="S_in" samples="186" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="18.36" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="18.28"/>
        <edge id="W_in" samples="119" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="17.90" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="15.72"/>
    </interval>
    <interval begin="900.00" end="960.00">
        <edge id="E_in" samples="64" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="8.21" medianQueueLengthInMeters="5.11" percentileQueueLengthInMeters="8.18"/>
        <edge id="N_in" samples="68" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="10.02" medianQueueLengthInMeters="5.14" percentileQueueLengthInMeters="9.97"/>
        <edge id="S_in" samples="76" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.23" medianQueueLengthInMeters="5.09" percentileQueueLengthInMeters="5.14"/>
        <edge id="W_in" samples="128" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="13.43" medianQueueLengthInMeters="5.64" percentileQueueLengthInMeters="12.68"/>
    </interval>
    <interval begin="960.00" end="1020.00">
        <edge id=":C_4" samples="12" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="8.58" medianQueueLengthInMeters="8.52" percentileQueueLengthInMeters="8.58"/>
        <edge id=":C_5" samples="9" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="9.52" medianQueueLengthInMeters="9.30" percentileQueueLengthInMeters="9.49"/>
        <edge id=":C_7" samples="4" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="15.36" medianQueueLengthInMeters="15.21" percentileQueueLengthInMeters="15.35"/>
        <edge id=":C_9" samples="6" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.11" medianQueueLengthInMeters="18.82" percentileQueueLengthInMeters="19.08"/>
        <edge id="E_in" samples="53" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.23" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.22"/>
        <edge id="N_in" samples="92" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="17.63" medianQueueLengthInMeters="5.13" percentileQueueLengthInMeters="5.54"/>
        <edge id="S_in" samples="56" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="13.77" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="13.43"/>
        <edge id="W_in" samples="13" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.23" medianQueueLengthInMeters="5.09" percentileQueueLengthInMeters="5.18"/>
    </interval>
    <interval begin="1020.00" end="1080.00">
        <edge id=":C_11" samples="3" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.89" medianQueueLengthInMeters="19.77" percentileQueueLengthInMeters="19.88"/>
        <edge id="E_in" samples="104" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="22.82" medianQueueLengthInMeters="11.41" percentileQueueLengthInMeters="22.66"/>
        <edge id="N_in" samples="142" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.24" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.17"/>
        <edge id="S_in" samples="294" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="60.80" medianQueueLengthInMeters="12.67" percentileQueueLengthInMeters="50.76"/>
        <edge id="W_in" samples="152" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="19.00" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="18.49"/>
    </interval>
    <interval begin="1080.00" end="1140.00">
        <edge id=":C_13" samples="10" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="15.07" medianQueueLengthInMeters="14.99" percentileQueueLengthInMeters="15.04"/>
        <edge id="E_in" samples="49" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.24" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.10"/>
        <edge id="N_in" samples="174" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="13.79" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="12.92"/>
        <edge id="S_in" samples="204" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="46.12" medianQueueLengthInMeters="17.82" percentileQueueLengthInMeters="31.15"/>
        <edge id="W_in" samples="65" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.24" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.12"/>
    </interval>
    <interval begin="1140.00" end="1200.00">
        <edge id=":C_1" samples="29" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.92" medianQueueLengthInMeters="18.22" percentileQueueLengthInMeters="19.73"/>
        <edge id=":C_8" samples="1" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="4.54" medianQueueLengthInMeters="4.54" percentileQueueLengthInMeters="4.54"/>
        <edge id=":C_13" samples="28" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.13" medianQueueLengthInMeters="18.76" percentileQueueLengthInMeters="19.08"/>
        <edge id="E_in" samples="61" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="7.73" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="7.42"/>
        <edge id="N_in" samples="101" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="18.41" medianQueueLengthInMeters="5.12" percentileQueueLengthInMeters="9.84"/>
        <edge id="S_in" samples="154" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.22" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.13"/>
        <edge id="W_in" samples="136" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="13.97" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.19"/>
    </interval>
    <interval begin="1200.00" end="1242.30">
        <edge id="E_in" samples="131" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="21.76" medianQueueLengthInMeters="12.84" percentileQueueLengthInMeters="21.12"/>
        <edge id="N_in" samples="15" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="15.16" medianQueueLengthInMeters="14.94" percentileQueueLengthInMeters="15.13"/>
        <edge id="W_in" samples="84" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="25.65" medianQueueLengthInMeters="16.80" percentileQueueLengthInMeters="25.21"/>
    </interval>
</queue-export>
