<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-17T09:43:28.942635+00:00 by Eclipse SUMO libsumo 1.28.0
<libsumoConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/libsumoConfiguration.xsd">

    <input>
        <net-file value="/tmp/wtcmp/networks/roundabout.net.xml"/>
        <route-files value="/tmp/wtcmp/routes/roundabout.rou.xml,/tmp/mach3-sumo-s9rs354y/roundabout.background.rou.xml"/>
    </input>

    <output>
        <queue-output value="/tmp/wtcmp/evaluation/compare/roundabout/yield/sumo/seed1.queue.xml"/>
        <queue-output.aggregation value="60"/>
        <queue-output.percentile value="95"/>
        <tripinfo-output value="/tmp/wtcmp/evaluation/compare/roundabout/yield/sumo/seed1.tripinfo.xml"/>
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
        <device.ssm.file value="/tmp/wtcmp/evaluation/compare/roundabout/yield/sumo/seed1.ssm.xml"/>
    </ssm_device>

    <random_number>
        <seed value="1"/>
    </random_number>

</libsumoConfiguration>
-->

<queue-export xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/queue_file.xsd">
    <interval begin="0.00" end="60.00">
        <edge id=":W_ring_4" samples="19" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="10.66" medianQueueLengthInMeters="10.50" percentileQueueLengthInMeters="10.58"/>
        <edge id="E_in" samples="111" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="14.04" medianQueueLengthInMeters="12.61" percentileQueueLengthInMeters="13.44"/>
        <edge id="N_in" samples="42" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.20" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.10"/>
        <edge id="S_in" samples="209" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="65.44" medianQueueLengthInMeters="7.63" percentileQueueLengthInMeters="64.53"/>
        <edge id="W_in" samples="127" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="86.66" medianQueueLengthInMeters="12.64" percentileQueueLengthInMeters="86.50"/>
    </interval>
    <interval begin="60.00" end="120.00">
        <edge id=":E_ring_2" samples="1" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="6.97" medianQueueLengthInMeters="6.97" percentileQueueLengthInMeters="6.97"/>
        <edge id=":E_ring_4" samples="11" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.89" medianQueueLengthInMeters="19.16" percentileQueueLengthInMeters="19.57"/>
        <edge id=":S_ring_0" samples="39" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.08" medianQueueLengthInMeters="10.83" percentileQueueLengthInMeters="11.06"/>
        <edge id=":W_ring_4" samples="13" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="10.50" medianQueueLengthInMeters="10.49" percentileQueueLengthInMeters="10.50"/>
        <edge id="E_in" samples="874" maxQueueLengthInVehicles="5.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="4.00" maxQueueLengthInMeters="69.96" medianQueueLengthInMeters="12.65" percentileQueueLengthInMeters="62.33"/>
        <edge id="N_in" samples="55" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="14.01" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="13.69"/>
        <edge id="S_in" samples="583" maxQueueLengthInVehicles="5.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="5.00" maxQueueLengthInMeters="59.79" medianQueueLengthInMeters="31.86" percentileQueueLengthInMeters="52.98"/>
        <edge id="W_in" samples="133" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="39.63" medianQueueLengthInMeters="26.58" percentileQueueLengthInMeters="33.79"/>
        <edge id="ring_EN" samples="20" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="26.59" medianQueueLengthInMeters="26.13" percentileQueueLengthInMeters="26.51"/>
    </interval>
    <interval begin="120.00" end="180.00">
        <edge id=":E_ring_4" samples="10" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="10.29" medianQueueLengthInMeters="10.16" percentileQueueLengthInMeters="10.26"/>
        <edge id=":S_ring_0" samples="1" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.91" medianQueueLengthInMeters="5.91" percentileQueueLengthInMeters="5.91"/>
        <edge id=":W_ring_2" samples="19" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.36" medianQueueLengthInMeters="4.99" percentileQueueLengthInMeters="5.28"/>
        <edge id="E_in" samples="718" maxQueueLengthInVehicles="8.00" medianQueueLengthInVehicles="4.00" percentileQueueLengthInVehicles="7.00" maxQueueLengthInMeters="97.70" medianQueueLengthInMeters="50.63" percentileQueueLengthInMeters="91.80"/>
        <edge id="N_in" samples="57" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="37.80" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.13"/>
        <edge id="S_in" samples="588" maxQueueLengthInVehicles="5.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="4.00" maxQueueLengthInMeters="64.64" medianQueueLengthInMeters="33.62" percentileQueueLengthInMeters="56.39"/>
        <edge id="W_in" samples="745" maxQueueLengthInVehicles="6.00" medianQueueLengthInVehicles="3.00" percentileQueueLengthInVehicles="5.00" maxQueueLengthInMeters="80.01" medianQueueLengthInMeters="51.50" percentileQueueLengthInMeters="77.34"/>
        <edge id="ring_NW" samples="56" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="32.41" medianQueueLengthInMeters="30.49" percentileQueueLengthInMeters="32.24"/>
        <edge id="ring_SE" samples="86" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="26.80" medianQueueLengthInMeters="25.18" percentileQueueLengthInMeters="26.73"/>
        <edge id="ring_WS" samples="20" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="31.42" medianQueueLengthInMeters="9.58" percentileQueueLengthInMeters="31.35"/>
    </interval>
    <interval begin="180.00" end="240.00">
        <edge id=":E_ring_4" samples="1" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.41" medianQueueLengthInMeters="11.41" percentileQueueLengthInMeters="11.41"/>
        <edge id=":N_ring_0" samples="8" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="10.76" medianQueueLengthInMeters="10.37" percentileQueueLengthInMeters="10.73"/>
        <edge id=":N_ring_2" samples="21" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="10.65" medianQueueLengthInMeters="9.33" percentileQueueLengthInMeters="10.56"/>
        <edge id=":S_ring_0" samples="43" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.08" medianQueueLengthInMeters="10.65" percentileQueueLengthInMeters="10.90"/>
        <edge id=":S_ring_2" samples="11" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="8.15" medianQueueLengthInMeters="7.99" percentileQueueLengthInMeters="8.11"/>
        <edge id=":W_ring_2" samples="1" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="9.64" medianQueueLengthInMeters="9.64" percentileQueueLengthInMeters="9.64"/>
        <edge id=":W_ring_4" samples="34" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="8.56" medianQueueLengthInMeters="7.65" percentileQueueLengthInMeters="8.40"/>
        <edge id="E_in" samples="874" maxQueueLengthInVehicles="7.00" medianQueueLengthInVehicles="3.00" percentileQueueLengthInVehicles="5.00" maxQueueLengthInMeters="98.21" medianQueueLengthInMeters="45.49" percentileQueueLengthInMeters="90.66"/>
        <edge id="N_in" samples="379" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="93.30" medianQueueLengthInMeters="14.02" percentileQueueLengthInMeters="92.90"/>
        <edge id="S_in" samples="390" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="68.77" medianQueueLengthInMeters="13.04" percentileQueueLengthInMeters="60.06"/>
        <edge id="W_in" samples="877" maxQueueLengthInVehicles="8.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="7.00" maxQueueLengthInMeters="86.66" medianQueueLengthInMeters="42.70" percentileQueueLengthInMeters="79.29"/>
        <edge id="ring_EN" samples="149" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="31.25" medianQueueLengthInMeters="22.39" percentileQueueLengthInMeters="30.55"/>
        <edge id="ring_WS" samples="17" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="31.28" medianQueueLengthInMeters="31.03" percentileQueueLengthInMeters="31.27"/>
    </interval>
    <interval begin="240.00" end="300.00">
        <edge id=":E_ring_4" samples="9" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="12.99" medianQueueLengthInMeters="12.76" percentileQueueLengthInMeters="12.96"/>
        <edge id=":N_ring_0" samples="15" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="7.58" medianQueueLengthInMeters="7.34" percentileQueueLengthInMeters="7.52"/>
        <edge id=":N_ring_4" samples="36" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="13.05" medianQueueLengthInMeters="12.86" percentileQueueLengthInMeters="12.92"/>
        <edge id=":S_ring_0" samples="39" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="7.74" medianQueueLengthInMeters="7.42" percentileQueueLengthInMeters="7.66"/>
        <edge id=":S_ring_4" samples="1" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="10.13" medianQueueLengthInMeters="10.13" percentileQueueLengthInMeters="10.13"/>
        <edge id=":W_ring_2" samples="22" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="6.63" medianQueueLengthInMeters="6.55" percentileQueueLengthInMeters="6.58"/>
        <edge id=":W_ring_4" samples="15" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="8.70" medianQueueLengthInMeters="8.45" percentileQueueLengthInMeters="8.67"/>
        <edge id="E_in" samples="721" maxQueueLengthInVehicles="7.00" medianQueueLengthInVehicles="3.00" percentileQueueLengthInVehicles="6.00" maxQueueLengthInMeters="95.21" medianQueueLengthInMeters="54.39" percentileQueueLengthInMeters="91.94"/>
        <edge id="N_in" samples="420" maxQueueLengthInVehicles="4.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="106.85" medianQueueLengthInMeters="17.88" percentileQueueLengthInMeters="86.35"/>
        <edge id="S_in" samples="757" maxQueueLengthInVehicles="8.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="7.00" maxQueueLengthInMeters="74.60" medianQueueLengthInMeters="11.66" percentileQueueLengthInMeters="62.98"/>
        <edge id="W_in" samples="671" maxQueueLengthInVehicles="8.00" medianQueueLengthInVehicles="4.00" percentileQueueLengthInVehicles="8.00" maxQueueLengthInMeters="92.92" medianQueueLengthInMeters="68.42" percentileQueueLengthInMeters="86.24"/>
        <edge id="ring_EN" samples="25" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="25.33" medianQueueLengthInMeters="25.05" percentileQueueLengthInMeters="25.24"/>
        <edge id="ring_NW" samples="119" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="33.70" medianQueueLengthInMeters="11.25" percentileQueueLengthInMeters="33.34"/>
        <edge id="ring_WS" samples="26" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="23.27" medianQueueLengthInMeters="23.18" percentileQueueLengthInMeters="23.22"/>
    </interval>
    <interval begin="300.00" end="360.00">
        <edge id=":E_ring_0" samples="43" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="9.52" medianQueueLengthInMeters="9.20" percentileQueueLengthInMeters="9.50"/>
        <edge id=":E_ring_2" samples="10" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="7.92" medianQueueLengthInMeters="7.80" percentileQueueLengthInMeters="7.90"/>
        <edge id=":N_ring_0" samples="45" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="8.15" medianQueueLengthInMeters="7.42" percentileQueueLengthInMeters="8.01"/>
        <edge id=":S_ring_0" samples="4" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.30" medianQueueLengthInMeters="11.14" percentileQueueLengthInMeters="11.28"/>
        <edge id=":S_ring_2" samples="2" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="6.92" medianQueueLengthInMeters="6.35" percentileQueueLengthInMeters="6.87"/>
        <edge id=":W_ring_2" samples="3" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="9.93" medianQueueLengthInMeters="9.90" percentileQueueLengthInMeters="9.93"/>
        <edge id=":W_ring_4" samples="54" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.30" medianQueueLengthInMeters="7.65" percentileQueueLengthInMeters="11.10"/>
        <edge id="E_in" samples="216" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="40.08" medianQueueLengthInMeters="14.47" percentileQueueLengthInMeters="36.63"/>
        <edge id="N_in" samples="883" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="23.96" medianQueueLengthInMeters="13.90" percentileQueueLengthInMeters="21.81"/>
        <edge id="S_in" samples="714" maxQueueLengthInVehicles="8.00" medianQueueLengthInVehicles="4.00" percentileQueueLengthInVehicles="8.00" maxQueueLengthInMeters="74.62" medianQueueLengthInMeters="65.77" percentileQueueLengthInMeters="72.73"/>
        <edge id="W_in" samples="494" maxQueueLengthInVehicles="6.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="4.00" maxQueueLengthInMeters="82.80" medianQueueLengthInMeters="19.43" percentileQueueLengthInMeters="63.62"/>
        <edge id="ring_EN" samples="46" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="32.36" medianQueueLengthInMeters="32.21" percentileQueueLengthInMeters="32.25"/>
        <edge id="ring_NW" samples="109" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.10" medianQueueLengthInMeters="8.41" percentileQueueLengthInMeters="10.93"/>
        <edge id="ring_SE" samples="40" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="31.68" medianQueueLengthInMeters="31.46" percentileQueueLengthInMeters="31.53"/>
        <edge id="ring_WS" samples="8" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="33.77" medianQueueLengthInMeters="33.59" percentileQueueLengthInMeters="33.76"/>
    </interval>
    <interval begin="360.00" end="390.10">
        <edge id="E_in" samples="28" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="13.89" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="13.73"/>
        <edge id="S_in" samples="115" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="25.36" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="24.77"/>
        <edge id="W_in" samples="142" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.17" medianQueueLengthInMeters="5.02" percentileQueueLengthInMeters="5.10"/>
    </interval>
</queue-export>
