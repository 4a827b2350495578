<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-20T01:06:39.060221+00:00 by Eclipse SUMO libsumo 1.28.0
<libsumoConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/libsumoConfiguration.xsd">

    <input>
        <net-file value="/work/main/networks/roundabout.net.xml"/>
        <route-files value="/work/main/routes/roundabout.rou.xml,/tmp/mach3-sumo-qlffqhks/roundabout.background.rou.xml"/>
    </input>

    <output>
        <queue-output value="/work/main/evaluation/compare/roundabout/mach3/sumo/seed3.queue.xml"/>
        <queue-output.aggregation value="60"/>
        <queue-output.percentile value="95"/>
        <tripinfo-output value="/work/main/evaluation/compare/roundabout/mach3/sumo/seed3.tripinfo.xml"/>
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
        <device.ssm.file value="/work/main/evaluation/compare/roundabout/mach3/sumo/seed3.ssm.xml"/>
    </ssm_device>

    <random_number>
        <seed value="3"/>
    </random_number>

</libsumoConfiguration>
-->

<queue-export xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/queue_file.xsd">
    <interval begin="0.00" end="60.00">
        <edge id="E_in" samples="90" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="14.05" medianQueueLengthInMeters="12.62" percentileQueueLengthInMeters="13.55"/>
        <edge id="N_in" samples="192" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.18" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.10"/>
        <edge id="S_in" samples="238" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="9.21" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="6.70"/>
        <edge id="W_in" samples="42" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.16" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.10"/>
        <edge id="ring_EN" samples="13" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="14.70" medianQueueLengthInMeters="14.60" percentileQueueLengthInMeters="14.66"/>
    </interval>
    <interval begin="60.00" end="120.00">
        <edge id=":E_ring_2" samples="17" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="9.77" medianQueueLengthInMeters="9.38" percentileQueueLengthInMeters="9.73"/>
        <edge id=":E_ring_4" samples="46" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.74" medianQueueLengthInMeters="17.45" percentileQueueLengthInMeters="20.49"/>
        <edge id=":N_ring_0" samples="12" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.08" medianQueueLengthInMeters="10.89" percentileQueueLengthInMeters="11.06"/>
        <edge id=":N_ring_2" samples="16" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="9.37" medianQueueLengthInMeters="6.35" percentileQueueLengthInMeters="9.28"/>
        <edge id=":N_ring_4" samples="22" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="18.60" medianQueueLengthInMeters="17.43" percentileQueueLengthInMeters="18.48"/>
        <edge id=":S_ring_0" samples="4" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.22" medianQueueLengthInMeters="11.07" percentileQueueLengthInMeters="11.20"/>
        <edge id=":S_ring_4" samples="73" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="16.02" medianQueueLengthInMeters="13.63" percentileQueueLengthInMeters="15.82"/>
        <edge id=":W_ring_4" samples="1" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.03" medianQueueLengthInMeters="11.03" percentileQueueLengthInMeters="11.03"/>
        <edge id="E_in" samples="950" maxQueueLengthInVehicles="4.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="28.99" medianQueueLengthInMeters="9.17" percentileQueueLengthInMeters="20.13"/>
        <edge id="N_in" samples="582" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="21.22" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="16.14"/>
        <edge id="S_in" samples="350" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="22.95" medianQueueLengthInMeters="6.83" percentileQueueLengthInMeters="12.89"/>
        <edge id="W_in" samples="155" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="21.66" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="16.21"/>
        <edge id="ring_EN" samples="39" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="13.93" medianQueueLengthInMeters="5.11" percentileQueueLengthInMeters="13.71"/>
        <edge id="ring_SE" samples="85" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="15.58" medianQueueLengthInMeters="5.04" percentileQueueLengthInMeters="14.92"/>
    </interval>
    <interval begin="120.00" end="180.00">
        <edge id=":E_ring_0" samples="20" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.21" medianQueueLengthInMeters="9.64" percentileQueueLengthInMeters="11.09"/>
        <edge id=":E_ring_2" samples="13" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.77" medianQueueLengthInMeters="11.33" percentileQueueLengthInMeters="11.73"/>
        <edge id=":E_ring_4" samples="25" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="17.23" medianQueueLengthInMeters="16.01" percentileQueueLengthInMeters="16.29"/>
        <edge id=":S_ring_0" samples="51" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="9.90" medianQueueLengthInMeters="8.33" percentileQueueLengthInMeters="8.84"/>
        <edge id=":S_ring_4" samples="44" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.57" medianQueueLengthInMeters="15.44" percentileQueueLengthInMeters="19.37"/>
        <edge id=":W_ring_0" samples="10" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="9.66" medianQueueLengthInMeters="7.72" percentileQueueLengthInMeters="9.61"/>
        <edge id=":W_ring_4" samples="7" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="8.65" medianQueueLengthInMeters="4.57" percentileQueueLengthInMeters="7.44"/>
        <edge id="E_in" samples="1061" maxQueueLengthInVehicles="7.00" medianQueueLengthInVehicles="3.00" percentileQueueLengthInVehicles="7.00" maxQueueLengthInMeters="51.52" medianQueueLengthInMeters="35.08" percentileQueueLengthInMeters="50.09"/>
        <edge id="N_in" samples="93" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="18.83" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="18.69"/>
        <edge id="S_in" samples="391" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="54.70" medianQueueLengthInMeters="12.60" percentileQueueLengthInMeters="36.76"/>
        <edge id="W_in" samples="106" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.21" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.10"/>
        <edge id="ring_EN" samples="14" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="13.33" medianQueueLengthInMeters="5.00" percentileQueueLengthInMeters="13.25"/>
        <edge id="ring_SE" samples="511" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="21.65" medianQueueLengthInMeters="12.74" percentileQueueLengthInMeters="20.55"/>
        <edge id="ring_WS" samples="60" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="20.44" medianQueueLengthInMeters="11.80" percentileQueueLengthInMeters="20.08"/>
    </interval>
    <interval begin="180.00" end="240.00">
        <edge id=":E_ring_0" samples="1" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="7.05" medianQueueLengthInMeters="7.05" percentileQueueLengthInMeters="7.05"/>
        <edge id=":E_ring_2" samples="13" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="10.62" medianQueueLengthInMeters="6.30" percentileQueueLengthInMeters="8.45"/>
        <edge id=":E_ring_4" samples="3" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="18.52" medianQueueLengthInMeters="18.41" percentileQueueLengthInMeters="18.51"/>
        <edge id=":S_ring_0" samples="7" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.31" medianQueueLengthInMeters="11.17" percentileQueueLengthInMeters="11.30"/>
        <edge id=":S_ring_2" samples="11" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="8.14" medianQueueLengthInMeters="7.88" percentileQueueLengthInMeters="8.10"/>
        <edge id=":S_ring_4" samples="4" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.69" medianQueueLengthInMeters="18.59" percentileQueueLengthInMeters="20.67"/>
        <edge id="E_in" samples="768" maxQueueLengthInVehicles="4.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="50.98" medianQueueLengthInMeters="20.26" percentileQueueLengthInMeters="36.41"/>
        <edge id="N_in" samples="61" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="29.32" medianQueueLengthInMeters="12.72" percentileQueueLengthInMeters="23.71"/>
        <edge id="S_in" samples="578" maxQueueLengthInVehicles="9.00" medianQueueLengthInVehicles="3.00" percentileQueueLengthInVehicles="9.00" maxQueueLengthInMeters="90.73" medianQueueLengthInMeters="44.96" percentileQueueLengthInMeters="85.88"/>
        <edge id="W_in" samples="461" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="33.87" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="24.55"/>
        <edge id="ring_SE" samples="27" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="7.71" medianQueueLengthInMeters="5.56" percentileQueueLengthInMeters="7.62"/>
        <edge id="ring_WS" samples="51" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="31.80" medianQueueLengthInMeters="5.04" percentileQueueLengthInMeters="31.57"/>
    </interval>
    <interval begin="240.00" end="300.00">
        <edge id=":E_ring_2" samples="10" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.29" medianQueueLengthInMeters="11.06" percentileQueueLengthInMeters="11.27"/>
        <edge id=":E_ring_4" samples="1" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="17.21" medianQueueLengthInMeters="17.21" percentileQueueLengthInMeters="17.21"/>
        <edge id=":N_ring_0" samples="2" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.23" medianQueueLengthInMeters="11.13" percentileQueueLengthInMeters="11.22"/>
        <edge id=":N_ring_2" samples="10" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.74" medianQueueLengthInMeters="11.38" percentileQueueLengthInMeters="11.70"/>
        <edge id=":N_ring_4" samples="36" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.69" medianQueueLengthInMeters="17.12" percentileQueueLengthInMeters="18.43"/>
        <edge id=":S_ring_0" samples="4" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="10.97" medianQueueLengthInMeters="10.43" percentileQueueLengthInMeters="10.96"/>
        <edge id=":W_ring_0" samples="10" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="8.82" medianQueueLengthInMeters="8.49" percentileQueueLengthInMeters="8.78"/>
        <edge id=":W_ring_2" samples="52" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="18.50" medianQueueLengthInMeters="16.91" percentileQueueLengthInMeters="18.22"/>
        <edge id="E_in" samples="393" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="45.39" medianQueueLengthInMeters="12.60" percentileQueueLengthInMeters="39.93"/>
        <edge id="N_in" samples="744" maxQueueLengthInVehicles="5.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="4.00" maxQueueLengthInMeters="54.62" medianQueueLengthInMeters="12.61" percentileQueueLengthInMeters="49.27"/>
        <edge id="S_in" samples="645" maxQueueLengthInVehicles="10.00" medianQueueLengthInVehicles="6.00" percentileQueueLengthInVehicles="9.00" maxQueueLengthInMeters="109.02" medianQueueLengthInMeters="92.56" percentileQueueLengthInMeters="107.29"/>
        <edge id="W_in" samples="960" maxQueueLengthInVehicles="9.00" medianQueueLengthInVehicles="3.00" percentileQueueLengthInVehicles="8.00" maxQueueLengthInMeters="83.07" medianQueueLengthInMeters="23.65" percentileQueueLengthInMeters="74.76"/>
        <edge id="ring_EN" samples="95" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="28.06" medianQueueLengthInMeters="7.87" percentileQueueLengthInMeters="15.55"/>
        <edge id="ring_NW" samples="125" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="13.73" medianQueueLengthInMeters="5.00" percentileQueueLengthInMeters="13.20"/>
        <edge id="ring_SE" samples="17" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="7.14" medianQueueLengthInMeters="6.85" percentileQueueLengthInMeters="7.07"/>
    </interval>
    <interval begin="300.00" end="360.00">
        <edge id=":E_ring_2" samples="1" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="10.63" medianQueueLengthInMeters="10.63" percentileQueueLengthInMeters="10.63"/>
        <edge id=":E_ring_4" samples="3" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="17.25" medianQueueLengthInMeters="17.11" percentileQueueLengthInMeters="17.23"/>
        <edge id=":N_ring_0" samples="1" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="10.95" medianQueueLengthInMeters="10.95" percentileQueueLengthInMeters="10.95"/>
        <edge id=":N_ring_2" samples="11" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="7.00" medianQueueLengthInMeters="5.83" percentileQueueLengthInMeters="6.97"/>
        <edge id=":S_ring_0" samples="31" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.30" medianQueueLengthInMeters="10.65" percentileQueueLengthInMeters="11.20"/>
        <edge id=":S_ring_4" samples="5" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.69" medianQueueLengthInMeters="19.52" percentileQueueLengthInMeters="20.66"/>
        <edge id=":W_ring_0" samples="1" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="7.00" medianQueueLengthInMeters="7.00" percentileQueueLengthInMeters="7.00"/>
        <edge id=":W_ring_4" samples="15" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="9.60" medianQueueLengthInMeters="8.72" percentileQueueLengthInMeters="9.53"/>
        <edge id="E_in" samples="836" maxQueueLengthInVehicles="4.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="4.00" maxQueueLengthInMeters="29.05" medianQueueLengthInMeters="12.60" percentileQueueLengthInMeters="27.55"/>
        <edge id="N_in" samples="258" maxQueueLengthInVehicles="4.00" medianQueueLengthInVehicles="3.00" percentileQueueLengthInVehicles="4.00" maxQueueLengthInMeters="47.66" medianQueueLengthInMeters="27.58" percentileQueueLengthInMeters="46.24"/>
        <edge id="S_in" samples="718" maxQueueLengthInVehicles="4.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="4.00" maxQueueLengthInMeters="85.26" medianQueueLengthInMeters="27.82" percentileQueueLengthInMeters="49.36"/>
        <edge id="W_in" samples="442" maxQueueLengthInVehicles="9.00" medianQueueLengthInVehicles="3.00" percentileQueueLengthInVehicles="8.00" maxQueueLengthInMeters="81.37" medianQueueLengthInMeters="58.49" percentileQueueLengthInMeters="80.73"/>
        <edge id="ring_EN" samples="7" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="12.53" medianQueueLengthInMeters="12.17" percentileQueueLengthInMeters="12.50"/>
        <edge id="ring_SE" samples="31" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.10" medianQueueLengthInMeters="5.00" percentileQueueLengthInMeters="5.01"/>
        <edge id="ring_WS" samples="201" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="28.25" medianQueueLengthInMeters="19.21" percentileQueueLengthInMeters="27.70"/>
    </interval>
    <interval begin="360.00" end="396.10">
        <edge id=":E_ring_4" samples="12" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="15.98" medianQueueLengthInMeters="15.39" percentileQueueLengthInMeters="15.92"/>
        <edge id=":W_ring_0" samples="3" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="6.46" medianQueueLengthInMeters="5.79" percentileQueueLengthInMeters="6.40"/>
        <edge id="E_in" samples="494" maxQueueLengthInVehicles="4.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="4.00" maxQueueLengthInMeters="29.28" medianQueueLengthInMeters="12.58" percentileQueueLengthInMeters="27.78"/>
        <edge id="S_in" samples="153" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="22.54" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="22.02"/>
        <edge id="ring_SE" samples="88" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="14.14" medianQueueLengthInMeters="12.40" percentileQueueLengthInMeters="13.78"/>
    </interval>
</queue-export>
