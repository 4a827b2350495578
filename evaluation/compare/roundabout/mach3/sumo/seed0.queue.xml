<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-20T01:05:46.097915+00:00 by Eclipse SUMO libsumo 1.28.0
<libsumoConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/libsumoConfiguration.xsd">

    <input>
        <net-file value="/work/main/networks/roundabout.net.xml"/>
        <route-files value="/work/main/routes/roundabout.rou.xml,/tmp/mach3-sumo-qlffqhks/roundabout.background.rou.xml"/>
    </input>

    <output>
        <queue-output value="/work/main/evaluation/compare/roundabout/mach3/sumo/seed0.queue.xml"/>
        <queue-output.aggregation value="60"/>
        <queue-output.percentile value="95"/>
        <tripinfo-output value="/work/main/evaluation/compare/roundabout/mach3/sumo/seed0.tripinfo.xml"/>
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
        <device.ssm.file value="/work/main/evaluation/compare/roundabout/mach3/sumo/seed0.ssm.xml"/>
    </ssm_device>

    <random_number>
        <seed value="0"/>
    </random_number>

</libsumoConfiguration>
-->

<queue-export xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/queue_file.xsd">
    <interval begin="0.00" end="60.00">
        <edge id=":E_ring_0" samples="28" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.31" medianQueueLengthInMeters="11.09" percentileQueueLengthInMeters="11.27"/>
        <edge id=":E_ring_2" samples="9" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="7.59" medianQueueLengthInMeters="7.38" percentileQueueLengthInMeters="7.56"/>
        <edge id=":E_ring_4" samples="12" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.27" medianQueueLengthInMeters="17.62" percentileQueueLengthInMeters="19.21"/>
        <edge id=":N_ring_0" samples="18" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.29" medianQueueLengthInMeters="11.17" percentileQueueLengthInMeters="11.23"/>
        <edge id=":N_ring_2" samples="2" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.68" medianQueueLengthInMeters="5.53" percentileQueueLengthInMeters="5.66"/>
        <edge id=":N_ring_4" samples="13" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.76" medianQueueLengthInMeters="18.71" percentileQueueLengthInMeters="20.70"/>
        <edge id=":S_ring_0" samples="1" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.08" medianQueueLengthInMeters="11.08" percentileQueueLengthInMeters="11.08"/>
        <edge id=":W_ring_0" samples="8" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="8.83" medianQueueLengthInMeters="8.48" percentileQueueLengthInMeters="8.79"/>
        <edge id=":W_ring_4" samples="11" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.28" medianQueueLengthInMeters="11.13" percentileQueueLengthInMeters="11.24"/>
        <edge id="E_in" samples="255" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="43.60" medianQueueLengthInMeters="25.27" percentileQueueLengthInMeters="37.35"/>
        <edge id="N_in" samples="328" maxQueueLengthInVehicles="4.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="35.51" medianQueueLengthInMeters="13.40" percentileQueueLengthInMeters="27.17"/>
        <edge id="S_in" samples="95" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="17.95" medianQueueLengthInMeters="5.32" percentileQueueLengthInMeters="16.25"/>
        <edge id="W_in" samples="62" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="25.02" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="24.93"/>
        <edge id="ring_EN" samples="3" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="14.38" medianQueueLengthInMeters="14.24" percentileQueueLengthInMeters="14.37"/>
        <edge id="ring_NW" samples="24" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="32.37" medianQueueLengthInMeters="31.76" percentileQueueLengthInMeters="32.29"/>
        <edge id="ring_SE" samples="4" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="6.19" medianQueueLengthInMeters="6.03" percentileQueueLengthInMeters="6.17"/>
    </interval>
    <interval begin="60.00" end="120.00">
        <edge id=":E_ring_0" samples="20" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.22" medianQueueLengthInMeters="8.70" percentileQueueLengthInMeters="11.17"/>
        <edge id=":E_ring_2" samples="3" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.79" medianQueueLengthInMeters="5.78" percentileQueueLengthInMeters="5.79"/>
        <edge id=":E_ring_4" samples="12" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="15.28" medianQueueLengthInMeters="15.20" percentileQueueLengthInMeters="15.25"/>
        <edge id=":N_ring_0" samples="16" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.28" medianQueueLengthInMeters="11.14" percentileQueueLengthInMeters="11.25"/>
        <edge id=":N_ring_2" samples="42" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.26" medianQueueLengthInMeters="9.11" percentileQueueLengthInMeters="11.11"/>
        <edge id=":N_ring_4" samples="41" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.25" medianQueueLengthInMeters="17.41" percentileQueueLengthInMeters="20.10"/>
        <edge id=":W_ring_2" samples="19" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="17.58" medianQueueLengthInMeters="16.23" percentileQueueLengthInMeters="17.48"/>
        <edge id="E_in" samples="192" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="14.04" medianQueueLengthInMeters="12.60" percentileQueueLengthInMeters="13.16"/>
        <edge id="N_in" samples="1157" maxQueueLengthInVehicles="8.00" medianQueueLengthInVehicles="4.00" percentileQueueLengthInVehicles="8.00" maxQueueLengthInMeters="92.33" medianQueueLengthInMeters="27.59" percentileQueueLengthInMeters="86.35"/>
        <edge id="S_in" samples="1" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="8.76" medianQueueLengthInMeters="8.76" percentileQueueLengthInMeters="8.76"/>
        <edge id="W_in" samples="368" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="24.79" medianQueueLengthInMeters="7.86" percentileQueueLengthInMeters="13.90"/>
        <edge id="ring_EN" samples="303" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="32.45" medianQueueLengthInMeters="14.60" percentileQueueLengthInMeters="31.61"/>
        <edge id="ring_NW" samples="38" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="14.72" medianQueueLengthInMeters="5.00" percentileQueueLengthInMeters="14.61"/>
    </interval>
    <interval begin="120.00" end="180.00">
        <edge id=":E_ring_4" samples="24" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.17" medianQueueLengthInMeters="17.98" percentileQueueLengthInMeters="19.03"/>
        <edge id=":N_ring_0" samples="20" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.16" medianQueueLengthInMeters="9.86" percentileQueueLengthInMeters="11.11"/>
        <edge id=":N_ring_2" samples="6" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="7.00" medianQueueLengthInMeters="6.89" percentileQueueLengthInMeters="7.00"/>
        <edge id=":S_ring_2" samples="10" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="6.09" medianQueueLengthInMeters="5.97" percentileQueueLengthInMeters="6.07"/>
        <edge id=":W_ring_0" samples="23" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.21" medianQueueLengthInMeters="7.26" percentileQueueLengthInMeters="9.27"/>
        <edge id=":W_ring_2" samples="22" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="17.36" medianQueueLengthInMeters="16.70" percentileQueueLengthInMeters="17.24"/>
        <edge id=":W_ring_4" samples="44" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.30" medianQueueLengthInMeters="10.04" percentileQueueLengthInMeters="11.10"/>
        <edge id="E_in" samples="580" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="17.56" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="12.74"/>
        <edge id="N_in" samples="436" maxQueueLengthInVehicles="8.00" medianQueueLengthInVehicles="4.00" percentileQueueLengthInVehicles="7.00" maxQueueLengthInMeters="96.51" medianQueueLengthInMeters="73.62" percentileQueueLengthInMeters="91.37"/>
        <edge id="S_in" samples="344" maxQueueLengthInVehicles="4.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="57.01" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="51.69"/>
        <edge id="W_in" samples="888" maxQueueLengthInVehicles="4.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="4.00" maxQueueLengthInMeters="45.33" medianQueueLengthInMeters="17.83" percentileQueueLengthInMeters="35.39"/>
        <edge id="ring_EN" samples="11" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.01" medianQueueLengthInMeters="5.01" percentileQueueLengthInMeters="5.01"/>
        <edge id="ring_NW" samples="43" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="30.16" medianQueueLengthInMeters="9.16" percentileQueueLengthInMeters="29.98"/>
        <edge id="ring_WS" samples="26" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.21" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.13"/>
    </interval>
    <interval begin="180.00" end="240.00">
        <edge id=":E_ring_2" samples="13" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="7.63" medianQueueLengthInMeters="5.89" percentileQueueLengthInMeters="7.56"/>
        <edge id=":E_ring_4" samples="69" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.77" medianQueueLengthInMeters="17.75" percentileQueueLengthInMeters="20.68"/>
        <edge id=":N_ring_0" samples="11" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="10.08" medianQueueLengthInMeters="9.72" percentileQueueLengthInMeters="10.04"/>
        <edge id=":S_ring_0" samples="18" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.08" medianQueueLengthInMeters="10.90" percentileQueueLengthInMeters="11.08"/>
        <edge id=":S_ring_2" samples="19" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="8.30" medianQueueLengthInMeters="7.13" percentileQueueLengthInMeters="8.26"/>
        <edge id=":S_ring_4" samples="18" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.13" medianQueueLengthInMeters="18.12" percentileQueueLengthInMeters="19.03"/>
        <edge id=":W_ring_0" samples="6" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="8.82" medianQueueLengthInMeters="8.12" percentileQueueLengthInMeters="8.79"/>
        <edge id=":W_ring_2" samples="5" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.41" medianQueueLengthInMeters="19.27" percentileQueueLengthInMeters="19.40"/>
        <edge id=":W_ring_4" samples="22" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.29" medianQueueLengthInMeters="11.04" percentileQueueLengthInMeters="11.25"/>
        <edge id="E_in" samples="1184" maxQueueLengthInVehicles="9.00" medianQueueLengthInVehicles="3.00" percentileQueueLengthInVehicles="9.00" maxQueueLengthInMeters="92.00" medianQueueLengthInMeters="27.96" percentileQueueLengthInMeters="80.73"/>
        <edge id="S_in" samples="977" maxQueueLengthInVehicles="6.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="4.00" maxQueueLengthInMeters="102.23" medianQueueLengthInMeters="24.77" percentileQueueLengthInMeters="48.61"/>
        <edge id="W_in" samples="482" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="42.19" medianQueueLengthInMeters="12.80" percentileQueueLengthInMeters="30.42"/>
        <edge id="ring_NW" samples="4" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.06" medianQueueLengthInMeters="5.00" percentileQueueLengthInMeters="5.05"/>
        <edge id="ring_SE" samples="164" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="16.09" medianQueueLengthInMeters="5.19" percentileQueueLengthInMeters="13.73"/>
        <edge id="ring_WS" samples="64" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="27.27" medianQueueLengthInMeters="6.41" percentileQueueLengthInMeters="24.87"/>
    </interval>
    <interval begin="240.00" end="300.00">
        <edge id=":E_ring_0" samples="18" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.31" medianQueueLengthInMeters="10.42" percentileQueueLengthInMeters="11.24"/>
        <edge id=":E_ring_2" samples="22" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.10" medianQueueLengthInMeters="7.00" percentileQueueLengthInMeters="11.00"/>
        <edge id=":N_ring_0" samples="12" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.30" medianQueueLengthInMeters="11.07" percentileQueueLengthInMeters="11.22"/>
        <edge id=":N_ring_2" samples="10" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="6.59" medianQueueLengthInMeters="5.46" percentileQueueLengthInMeters="6.53"/>
        <edge id=":N_ring_4" samples="16" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.77" medianQueueLengthInMeters="13.26" percentileQueueLengthInMeters="20.47"/>
        <edge id=":S_ring_0" samples="24" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.10" medianQueueLengthInMeters="8.25" percentileQueueLengthInMeters="11.08"/>
        <edge id=":S_ring_2" samples="19" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="8.19" medianQueueLengthInMeters="7.91" percentileQueueLengthInMeters="8.18"/>
        <edge id=":S_ring_4" samples="9" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.65" medianQueueLengthInMeters="19.30" percentileQueueLengthInMeters="20.60"/>
        <edge id=":W_ring_0" samples="12" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="9.31" medianQueueLengthInMeters="7.02" percentileQueueLengthInMeters="8.20"/>
        <edge id="E_in" samples="848" maxQueueLengthInVehicles="11.00" medianQueueLengthInVehicles="6.00" percentileQueueLengthInVehicles="10.00" maxQueueLengthInMeters="109.26" medianQueueLengthInMeters="87.05" percentileQueueLengthInMeters="108.15"/>
        <edge id="N_in" samples="417" maxQueueLengthInVehicles="4.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="34.44" medianQueueLengthInMeters="13.45" percentileQueueLengthInMeters="26.23"/>
        <edge id="S_in" samples="868" maxQueueLengthInVehicles="10.00" medianQueueLengthInVehicles="3.00" percentileQueueLengthInVehicles="9.00" maxQueueLengthInMeters="109.75" medianQueueLengthInMeters="75.50" percentileQueueLengthInMeters="107.78"/>
        <edge id="W_in" samples="531" maxQueueLengthInVehicles="4.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="4.00" maxQueueLengthInMeters="52.20" medianQueueLengthInMeters="15.46" percentileQueueLengthInMeters="37.65"/>
        <edge id="ring_EN" samples="6" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="7.20" medianQueueLengthInMeters="6.95" percentileQueueLengthInMeters="7.17"/>
        <edge id="ring_NW" samples="15" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.00" medianQueueLengthInMeters="5.00" percentileQueueLengthInMeters="5.00"/>
        <edge id="ring_SE" samples="362" maxQueueLengthInVehicles="4.00" medianQueueLengthInVehicles="3.00" percentileQueueLengthInVehicles="4.00" maxQueueLengthInMeters="33.72" medianQueueLengthInMeters="26.93" percentileQueueLengthInMeters="30.71"/>
        <edge id="ring_WS" samples="172" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="21.83" medianQueueLengthInMeters="10.77" percentileQueueLengthInMeters="21.52"/>
    </interval>
    <interval begin="300.00" end="360.00">
        <edge id=":E_ring_0" samples="22" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="8.20" medianQueueLengthInMeters="7.62" percentileQueueLengthInMeters="8.10"/>
        <edge id=":N_ring_0" samples="15" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.31" medianQueueLengthInMeters="11.29" percentileQueueLengthInMeters="11.31"/>
        <edge id=":N_ring_2" samples="26" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.28" medianQueueLengthInMeters="7.59" percentileQueueLengthInMeters="8.85"/>
        <edge id=":N_ring_4" samples="8" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.57" medianQueueLengthInMeters="20.42" percentileQueueLengthInMeters="20.55"/>
        <edge id=":S_ring_0" samples="16" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.24" medianQueueLengthInMeters="11.16" percentileQueueLengthInMeters="11.19"/>
        <edge id=":S_ring_4" samples="24" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="18.29" medianQueueLengthInMeters="17.60" percentileQueueLengthInMeters="18.15"/>
        <edge id=":W_ring_2" samples="13" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="15.15" medianQueueLengthInMeters="14.49" percentileQueueLengthInMeters="15.11"/>
        <edge id="E_in" samples="512" maxQueueLengthInVehicles="7.00" medianQueueLengthInVehicles="3.00" percentileQueueLengthInVehicles="6.00" maxQueueLengthInMeters="105.03" medianQueueLengthInMeters="52.76" percentileQueueLengthInMeters="92.61"/>
        <edge id="N_in" samples="850" maxQueueLengthInVehicles="4.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="4.00" maxQueueLengthInMeters="31.31" medianQueueLengthInMeters="20.13" percentileQueueLengthInMeters="30.25"/>
        <edge id="S_in" samples="755" maxQueueLengthInVehicles="10.00" medianQueueLengthInVehicles="4.00" percentileQueueLengthInVehicles="9.00" maxQueueLengthInMeters="109.76" medianQueueLengthInMeters="94.65" percentileQueueLengthInMeters="107.38"/>
        <edge id="W_in" samples="371" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="51.52" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="24.86"/>
        <edge id="ring_EN" samples="455" maxQueueLengthInVehicles="4.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="4.00" maxQueueLengthInMeters="34.25" medianQueueLengthInMeters="12.91" percentileQueueLengthInMeters="27.81"/>
        <edge id="ring_SE" samples="11" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.00" medianQueueLengthInMeters="5.00" percentileQueueLengthInMeters="5.00"/>
    </interval>
    <interval begin="360.00" end="387.30">
        <edge id=":N_ring_2" samples="5" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="10.35" medianQueueLengthInMeters="10.10" percentileQueueLengthInMeters="10.32"/>
        <edge id=":N_ring_4" samples="14" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="16.17" medianQueueLengthInMeters="16.08" percentileQueueLengthInMeters="16.13"/>
        <edge id="E_in" samples="246" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="13.99" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="13.37"/>
        <edge id="N_in" samples="105" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="14.03" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="13.47"/>
        <edge id="S_in" samples="144" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="30.49" medianQueueLengthInMeters="12.61" percentileQueueLengthInMeters="30.01"/>
        <edge id="W_in" samples="37" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.08" medianQueueLengthInMeters="5.08" percentileQueueLengthInMeters="5.08"/>
    </interval>
</queue-export>
