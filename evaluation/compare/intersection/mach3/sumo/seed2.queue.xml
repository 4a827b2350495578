<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-20T01:03:12.432966+00:00 by Eclipse SUMO libsumo 1.28.0
<libsumoConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/libsumoConfiguration.xsd">

    <input>
        <net-file value="/work/main/networks/intersection.net.xml"/>
        <route-files value="/work/main/routes/intersection.rou.xml,/tmp/mach3-sumo-l1_u653x/intersection.background.rou.xml"/>
    </input>

    <output>
        <queue-output value="/work/main/evaluation/compare/intersection/mach3/sumo/seed2.queue.xml"/>
        <queue-output.aggregation value="60"/>
        <queue-output.percentile value="95"/>
        <tripinfo-output value="/work/main/evaluation/compare/intersection/mach3/sumo/seed2.tripinfo.xml"/>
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
        <device.ssm.file value="/work/main/evaluation/compare/intersection/mach3/sumo/seed2.ssm.xml"/>
    </ssm_device>

    <random_number>
        <seed value="2"/>
    </random_number>

</libsumoConfiguration>
-->

<queue-export xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/queue_file.xsd">
    <interval begin="0.00" end="60.00">
        <edge id=":C_8" samples="2" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="10.88" medianQueueLengthInMeters="10.31" percentileQueueLengthInMeters="10.82"/>
        <edge id=":C_11" samples="37" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="18.74" medianQueueLengthInMeters="17.83" percentileQueueLengthInMeters="18.56"/>
        <edge id=":C_12" samples="26" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="10.94" medianQueueLengthInMeters="10.18" percentileQueueLengthInMeters="10.94"/>
        <edge id=":C_15" samples="19" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="18.73" medianQueueLengthInMeters="12.60" percentileQueueLengthInMeters="14.06"/>
        <edge id="E_in" samples="148" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="14.00" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="13.26"/>
        <edge id="N_in" samples="253" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="15.18" medianQueueLengthInMeters="12.04" percentileQueueLengthInMeters="14.22"/>
        <edge id="S_in" samples="418" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="46.40" medianQueueLengthInMeters="21.39" percentileQueueLengthInMeters="36.34"/>
        <edge id="W_in" samples="196" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="21.66" medianQueueLengthInMeters="12.60" percentileQueueLengthInMeters="20.86"/>
    </interval>
    <interval begin="60.00" end="120.00">
        <edge id=":C_3" samples="41" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="18.67" medianQueueLengthInMeters="14.12" percentileQueueLengthInMeters="16.11"/>
        <edge id=":C_5" samples="44" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.99" medianQueueLengthInMeters="19.96" percentileQueueLengthInMeters="20.99"/>
        <edge id=":C_8" samples="13" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.14" medianQueueLengthInMeters="9.92" percentileQueueLengthInMeters="11.08"/>
        <edge id=":C_9" samples="4" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.48" medianQueueLengthInMeters="20.31" percentileQueueLengthInMeters="20.47"/>
        <edge id=":C_12" samples="24" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="10.94" medianQueueLengthInMeters="5.72" percentileQueueLengthInMeters="10.64"/>
        <edge id=":C_13" samples="19" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="15.96" medianQueueLengthInMeters="15.83" percentileQueueLengthInMeters="15.90"/>
        <edge id=":C_15" samples="16" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.43" medianQueueLengthInMeters="19.86" percentileQueueLengthInMeters="20.38"/>
        <edge id="E_in" samples="424" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="19.22" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="13.82"/>
        <edge id="N_in" samples="733" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="36.08" medianQueueLengthInMeters="19.52" percentileQueueLengthInMeters="32.26"/>
        <edge id="S_in" samples="836" maxQueueLengthInVehicles="4.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="35.88" medianQueueLengthInMeters="19.18" percentileQueueLengthInMeters="27.96"/>
        <edge id="W_in" samples="482" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="18.72" medianQueueLengthInMeters="5.50" percentileQueueLengthInMeters="13.87"/>
    </interval>
    <interval begin="120.00" end="180.00">
        <edge id=":C_0" samples="12" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="9.73" medianQueueLengthInMeters="5.94" percentileQueueLengthInMeters="8.43"/>
        <edge id=":C_1" samples="24" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.98" medianQueueLengthInMeters="19.51" percentileQueueLengthInMeters="20.90"/>
        <edge id=":C_3" samples="30" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="18.76" medianQueueLengthInMeters="17.88" percentileQueueLengthInMeters="18.30"/>
        <edge id=":C_5" samples="10" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="16.81" medianQueueLengthInMeters="16.69" percentileQueueLengthInMeters="16.78"/>
        <edge id=":C_7" samples="23" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="18.80" medianQueueLengthInMeters="18.39" percentileQueueLengthInMeters="18.80"/>
        <edge id=":C_9" samples="28" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.99" medianQueueLengthInMeters="20.52" percentileQueueLengthInMeters="20.94"/>
        <edge id=":C_11" samples="1" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="18.76" medianQueueLengthInMeters="18.76" percentileQueueLengthInMeters="18.76"/>
        <edge id=":C_12" samples="20" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="7.57" medianQueueLengthInMeters="7.37" percentileQueueLengthInMeters="7.51"/>
        <edge id=":C_13" samples="17" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.97" medianQueueLengthInMeters="20.43" percentileQueueLengthInMeters="20.93"/>
        <edge id=":C_15" samples="24" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.22" medianQueueLengthInMeters="7.58" percentileQueueLengthInMeters="19.13"/>
        <edge id="E_in" samples="894" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="33.19" medianQueueLengthInMeters="13.65" percentileQueueLengthInMeters="25.07"/>
        <edge id="N_in" samples="829" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="33.94" medianQueueLengthInMeters="18.79" percentileQueueLengthInMeters="28.03"/>
        <edge id="S_in" samples="1043" maxQueueLengthInVehicles="6.00" medianQueueLengthInVehicles="3.00" percentileQueueLengthInVehicles="6.00" maxQueueLengthInMeters="61.56" medianQueueLengthInMeters="36.59" percentileQueueLengthInMeters="56.40"/>
        <edge id="W_in" samples="539" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="14.81" medianQueueLengthInMeters="11.91" percentileQueueLengthInMeters="13.53"/>
    </interval>
    <interval begin="180.00" end="240.00">
        <edge id=":C_0" samples="28" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="10.00" medianQueueLengthInMeters="8.76" percentileQueueLengthInMeters="9.83"/>
        <edge id=":C_1" samples="35" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.40" medianQueueLengthInMeters="18.19" percentileQueueLengthInMeters="20.38"/>
        <edge id=":C_3" samples="47" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.41" medianQueueLengthInMeters="17.58" percentileQueueLengthInMeters="19.35"/>
        <edge id=":C_4" samples="1" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="10.84" medianQueueLengthInMeters="10.84" percentileQueueLengthInMeters="10.84"/>
        <edge id=":C_5" samples="2" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="21.50" medianQueueLengthInMeters="21.43" percentileQueueLengthInMeters="21.49"/>
        <edge id=":C_7" samples="20" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.89" medianQueueLengthInMeters="18.98" percentileQueueLengthInMeters="19.83"/>
        <edge id=":C_9" samples="15" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.33" medianQueueLengthInMeters="17.70" percentileQueueLengthInMeters="20.29"/>
        <edge id=":C_11" samples="72" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.94" medianQueueLengthInMeters="17.09" percentileQueueLengthInMeters="19.67"/>
        <edge id=":C_12" samples="14" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="10.94" medianQueueLengthInMeters="8.84" percentileQueueLengthInMeters="10.85"/>
        <edge id=":C_13" samples="8" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.87" medianQueueLengthInMeters="19.41" percentileQueueLengthInMeters="19.83"/>
        <edge id="E_in" samples="947" maxQueueLengthInVehicles="4.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="4.00" maxQueueLengthInMeters="38.12" medianQueueLengthInMeters="21.55" percentileQueueLengthInMeters="32.08"/>
        <edge id="N_in" samples="776" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="49.97" medianQueueLengthInMeters="13.00" percentileQueueLengthInMeters="28.86"/>
        <edge id="S_in" samples="930" maxQueueLengthInVehicles="7.00" medianQueueLengthInVehicles="4.00" percentileQueueLengthInVehicles="6.00" maxQueueLengthInMeters="68.82" medianQueueLengthInMeters="43.79" percentileQueueLengthInMeters="57.08"/>
        <edge id="W_in" samples="676" maxQueueLengthInVehicles="4.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="4.00" maxQueueLengthInMeters="37.64" medianQueueLengthInMeters="22.33" percentileQueueLengthInMeters="34.87"/>
    </interval>
    <interval begin="240.00" end="300.00">
        <edge id=":C_0" samples="4" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.41" medianQueueLengthInMeters="11.09" percentileQueueLengthInMeters="11.39"/>
        <edge id=":C_5" samples="40" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.05" medianQueueLengthInMeters="16.98" percentileQueueLengthInMeters="20.00"/>
        <edge id=":C_7" samples="3" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="16.11" medianQueueLengthInMeters="15.99" percentileQueueLengthInMeters="16.10"/>
        <edge id=":C_8" samples="32" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="9.09" medianQueueLengthInMeters="5.30" percentileQueueLengthInMeters="8.99"/>
        <edge id=":C_9" samples="31" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.89" medianQueueLengthInMeters="19.40" percentileQueueLengthInMeters="20.71"/>
        <edge id=":C_12" samples="29" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="10.94" medianQueueLengthInMeters="9.55" percentileQueueLengthInMeters="9.69"/>
        <edge id=":C_15" samples="19" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="18.75" medianQueueLengthInMeters="18.09" percentileQueueLengthInMeters="18.66"/>
        <edge id="E_in" samples="990" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="31.11" medianQueueLengthInMeters="20.62" percentileQueueLengthInMeters="28.84"/>
        <edge id="N_in" samples="712" maxQueueLengthInVehicles="4.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="35.23" medianQueueLengthInMeters="13.14" percentileQueueLengthInMeters="32.22"/>
        <edge id="S_in" samples="812" maxQueueLengthInVehicles="8.00" medianQueueLengthInVehicles="5.00" percentileQueueLengthInVehicles="6.00" maxQueueLengthInMeters="71.30" medianQueueLengthInMeters="53.38" percentileQueueLengthInMeters="65.27"/>
        <edge id="W_in" samples="692" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="23.01" medianQueueLengthInMeters="12.61" percentileQueueLengthInMeters="21.91"/>
    </interval>
    <interval begin="300.00" end="360.00">
        <edge id=":C_3" samples="23" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="15.37" medianQueueLengthInMeters="14.59" percentileQueueLengthInMeters="15.24"/>
        <edge id=":C_7" samples="12" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="17.79" medianQueueLengthInMeters="17.49" percentileQueueLengthInMeters="17.74"/>
        <edge id=":C_8" samples="1" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="4.50" medianQueueLengthInMeters="4.50" percentileQueueLengthInMeters="4.50"/>
        <edge id=":C_15" samples="19" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.81" medianQueueLengthInMeters="19.35" percentileQueueLengthInMeters="19.78"/>
        <edge id="E_in" samples="658" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="24.12" medianQueueLengthInMeters="12.56" percentileQueueLengthInMeters="22.12"/>
        <edge id="N_in" samples="575" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="24.69" medianQueueLengthInMeters="9.22" percentileQueueLengthInMeters="22.61"/>
        <edge id="S_in" samples="880" maxQueueLengthInVehicles="8.00" medianQueueLengthInVehicles="4.00" percentileQueueLengthInVehicles="6.00" maxQueueLengthInMeters="69.76" medianQueueLengthInMeters="37.59" percentileQueueLengthInMeters="56.85"/>
        <edge id="W_in" samples="515" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="24.91" medianQueueLengthInMeters="11.32" percentileQueueLengthInMeters="22.79"/>
    </interval>
    <interval begin="360.00" end="373.30">
        <edge id="E_in" samples="13" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.24" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.23"/>
        <edge id="N_in" samples="36" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="13.89" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.17"/>
        <edge id="S_in" samples="24" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.25" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.23"/>
        <edge id="W_in" samples="31" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.22" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.16"/>
    </interval>
</queue-export>
