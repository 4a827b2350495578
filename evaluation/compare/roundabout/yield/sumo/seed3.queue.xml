<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-17T09:43:49.384690+00:00 by Eclipse SUMO libsumo 1.28.0
<libsumoConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/libsumoConfiguration.xsd">

    <input>
        <net-file value="/tmp/wtcmp/networks/roundabout.net.xml"/>
        <route-files value="/tmp/wtcmp/routes/roundabout.rou.xml,/tmp/mach3-sumo-s9rs354y/roundabout.background.rou.xml"/>
    </input>

    <output>
        <queue-output value="/tmp/wtcmp/evaluation/compare/roundabout/yield/sumo/seed3.queue.xml"/>
        <queue-output.aggregation value="60"/>
        <queue-output.percentile value="95"/>
        <tripinfo-output value="/tmp/wtcmp/evaluation/compare/roundabout/yield/sumo/seed3.tripinfo.xml"/>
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
        <device.ssm.file value="/tmp/wtcmp/evaluation/compare/roundabout/yield/sumo/seed3.ssm.xml"/>
    </ssm_device>

    <random_number>
        <seed value="3"/>
    </random_number>

</libsumoConfiguration>
-->

<queue-export xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/queue_file.xsd">
    <interval begin="0.00" end="60.00">
        <edge id="E_in" samples="137" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="47.98" medianQueueLengthInMeters="12.82" percentileQueueLengthInMeters="47.31"/>
        <edge id="N_in" samples="198" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="26.90" medianQueueLengthInMeters="7.64" percentileQueueLengthInMeters="26.74"/>
        <edge id="S_in" samples="241" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.58" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.48"/>
        <edge id="W_in" samples="69" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="53.46" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="53.30"/>
        <edge id="ring_WS" samples="15" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="30.22" medianQueueLengthInMeters="30.06" percentileQueueLengthInMeters="30.16"/>
    </interval>
    <interval begin="60.00" end="120.00">
        <edge id=":N_ring_0" samples="15" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="8.68" medianQueueLengthInMeters="8.18" percentileQueueLengthInMeters="8.51"/>
        <edge id=":S_ring_0" samples="37" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.02" medianQueueLengthInMeters="9.90" percentileQueueLengthInMeters="10.39"/>
        <edge id=":S_ring_2" samples="12" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="9.38" medianQueueLengthInMeters="8.94" percentileQueueLengthInMeters="9.32"/>
        <edge id="E_in" samples="228" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="16.62" medianQueueLengthInMeters="12.60" percentileQueueLengthInMeters="13.85"/>
        <edge id="N_in" samples="371" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="37.00" medianQueueLengthInMeters="19.87" percentileQueueLengthInMeters="34.50"/>
        <edge id="S_in" samples="747" maxQueueLengthInVehicles="4.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="43.57" medianQueueLengthInMeters="13.58" percentileQueueLengthInMeters="36.24"/>
        <edge id="ring_EN" samples="35" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="31.73" medianQueueLengthInMeters="31.21" percentileQueueLengthInMeters="31.61"/>
        <edge id="ring_WS" samples="21" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="28.49" medianQueueLengthInMeters="27.98" percentileQueueLengthInMeters="28.41"/>
    </interval>
    <interval begin="120.00" end="180.00">
        <edge id=":E_ring_0" samples="18" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.31" medianQueueLengthInMeters="11.12" percentileQueueLengthInMeters="11.28"/>
        <edge id=":E_ring_2" samples="10" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="7.00" medianQueueLengthInMeters="6.66" percentileQueueLengthInMeters="6.97"/>
        <edge id=":E_ring_4" samples="26" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="17.63" medianQueueLengthInMeters="13.70" percentileQueueLengthInMeters="17.53"/>
        <edge id=":N_ring_2" samples="9" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="7.23" medianQueueLengthInMeters="7.00" percentileQueueLengthInMeters="7.20"/>
        <edge id=":S_ring_4" samples="34" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="10.39" medianQueueLengthInMeters="10.11" percentileQueueLengthInMeters="10.35"/>
        <edge id=":W_ring_2" samples="37" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="12.56" medianQueueLengthInMeters="12.47" percentileQueueLengthInMeters="12.49"/>
        <edge id="E_in" samples="536" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="67.85" medianQueueLengthInMeters="12.69" percentileQueueLengthInMeters="59.97"/>
        <edge id="N_in" samples="715" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="94.48" medianQueueLengthInMeters="12.60" percentileQueueLengthInMeters="85.55"/>
        <edge id="S_in" samples="184" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="50.28" medianQueueLengthInMeters="22.60" percentileQueueLengthInMeters="47.70"/>
        <edge id="W_in" samples="212" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="16.39" medianQueueLengthInMeters="5.11" percentileQueueLengthInMeters="13.46"/>
        <edge id="ring_EN" samples="80" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="18.82" medianQueueLengthInMeters="18.44" percentileQueueLengthInMeters="18.67"/>
        <edge id="ring_NW" samples="17" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="33.76" medianQueueLengthInMeters="8.43" percentileQueueLengthInMeters="33.68"/>
        <edge id="ring_SE" samples="220" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="30.78" medianQueueLengthInMeters="24.39" percentileQueueLengthInMeters="30.52"/>
        <edge id="ring_WS" samples="17" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="15.91" medianQueueLengthInMeters="15.77" percentileQueueLengthInMeters="15.85"/>
    </interval>
    <interval begin="180.00" end="240.00">
        <edge id=":E_ring_0" samples="11" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.25" medianQueueLengthInMeters="11.16" percentileQueueLengthInMeters="11.22"/>
        <edge id=":N_ring_0" samples="31" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.21" medianQueueLengthInMeters="11.13" percentileQueueLengthInMeters="11.14"/>
        <edge id=":W_ring_4" samples="1" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.01" medianQueueLengthInMeters="5.01" percentileQueueLengthInMeters="5.01"/>
        <edge id="E_in" samples="453" maxQueueLengthInVehicles="4.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="4.00" maxQueueLengthInMeters="72.55" medianQueueLengthInMeters="15.24" percentileQueueLengthInMeters="64.62"/>
        <edge id="N_in" samples="425" maxQueueLengthInVehicles="7.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="5.00" maxQueueLengthInMeters="78.15" medianQueueLengthInMeters="18.53" percentileQueueLengthInMeters="71.20"/>
        <edge id="S_in" samples="443" maxQueueLengthInVehicles="6.00" medianQueueLengthInVehicles="3.00" percentileQueueLengthInVehicles="6.00" maxQueueLengthInMeters="75.79" medianQueueLengthInMeters="48.26" percentileQueueLengthInMeters="74.38"/>
        <edge id="W_in" samples="339" maxQueueLengthInVehicles="4.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="4.00" maxQueueLengthInMeters="46.82" medianQueueLengthInMeters="17.96" percentileQueueLengthInMeters="46.66"/>
        <edge id="ring_EN" samples="15" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="30.00" medianQueueLengthInMeters="29.85" percentileQueueLengthInMeters="29.94"/>
        <edge id="ring_NW" samples="17" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="31.94" medianQueueLengthInMeters="31.52" percentileQueueLengthInMeters="31.86"/>
        <edge id="ring_SE" samples="92" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="32.37" medianQueueLengthInMeters="30.92" percentileQueueLengthInMeters="32.21"/>
        <edge id="ring_WS" samples="72" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="33.76" medianQueueLengthInMeters="14.11" percentileQueueLengthInMeters="33.71"/>
    </interval>
    <interval begin="240.00" end="300.00">
        <edge id=":E_ring_2" samples="228" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="7.02" medianQueueLengthInMeters="6.62" percentileQueueLengthInMeters="6.85"/>
        <edge id=":E_ring_4" samples="22" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="10.20" medianQueueLengthInMeters="5.40" percentileQueueLengthInMeters="10.12"/>
        <edge id=":N_ring_2" samples="30" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.13" medianQueueLengthInMeters="5.87" percentileQueueLengthInMeters="11.00"/>
        <edge id=":N_ring_4" samples="6" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.75" medianQueueLengthInMeters="20.58" percentileQueueLengthInMeters="20.74"/>
        <edge id=":S_ring_4" samples="12" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="15.29" medianQueueLengthInMeters="14.95" percentileQueueLengthInMeters="15.26"/>
        <edge id=":W_ring_4" samples="39" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="10.96" medianQueueLengthInMeters="10.88" percentileQueueLengthInMeters="10.89"/>
        <edge id="E_in" samples="1010" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="56.78" medianQueueLengthInMeters="12.58" percentileQueueLengthInMeters="23.27"/>
        <edge id="N_in" samples="1067" maxQueueLengthInVehicles="11.00" medianQueueLengthInVehicles="4.00" percentileQueueLengthInVehicles="10.00" maxQueueLengthInMeters="109.29" medianQueueLengthInMeters="62.66" percentileQueueLengthInMeters="107.05"/>
        <edge id="S_in" samples="535" maxQueueLengthInVehicles="8.00" medianQueueLengthInVehicles="3.00" percentileQueueLengthInVehicles="6.00" maxQueueLengthInMeters="99.22" medianQueueLengthInMeters="63.19" percentileQueueLengthInMeters="86.59"/>
        <edge id="W_in" samples="478" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="44.14" medianQueueLengthInMeters="14.41" percentileQueueLengthInMeters="36.34"/>
        <edge id="ring_EN" samples="590" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="32.23" medianQueueLengthInMeters="12.51" percentileQueueLengthInMeters="29.14"/>
        <edge id="ring_SE" samples="475" maxQueueLengthInVehicles="4.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="4.00" maxQueueLengthInMeters="32.14" medianQueueLengthInMeters="19.04" percentileQueueLengthInMeters="29.71"/>
        <edge id="ring_WS" samples="19" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="32.31" medianQueueLengthInMeters="31.94" percentileQueueLengthInMeters="32.23"/>
    </interval>
    <interval begin="300.00" end="360.00">
        <edge id=":E_ring_2" samples="121" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="6.36" medianQueueLengthInMeters="6.21" percentileQueueLengthInMeters="6.34"/>
        <edge id=":S_ring_2" samples="203" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="10.83" medianQueueLengthInMeters="10.16" percentileQueueLengthInMeters="10.63"/>
        <edge id=":S_ring_4" samples="341" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="20.30" medianQueueLengthInMeters="12.34" percentileQueueLengthInMeters="20.29"/>
        <edge id=":W_ring_2" samples="30" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="10.07" medianQueueLengthInMeters="10.01" percentileQueueLengthInMeters="10.02"/>
        <edge id=":W_ring_4" samples="2" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.23" medianQueueLengthInMeters="5.17" percentileQueueLengthInMeters="5.23"/>
        <edge id="E_in" samples="778" maxQueueLengthInVehicles="4.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="4.00" maxQueueLengthInMeters="64.57" medianQueueLengthInMeters="13.18" percentileQueueLengthInMeters="28.32"/>
        <edge id="N_in" samples="886" maxQueueLengthInVehicles="11.00" medianQueueLengthInVehicles="3.00" percentileQueueLengthInVehicles="10.00" maxQueueLengthInMeters="109.82" medianQueueLengthInMeters="57.15" percentileQueueLengthInMeters="106.22"/>
        <edge id="S_in" samples="1184" maxQueueLengthInVehicles="8.00" medianQueueLengthInVehicles="4.00" percentileQueueLengthInVehicles="8.00" maxQueueLengthInMeters="72.83" medianQueueLengthInMeters="33.17" percentileQueueLengthInMeters="71.42"/>
        <edge id="W_in" samples="204" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="13.99" medianQueueLengthInMeters="12.60" percentileQueueLengthInMeters="13.11"/>
        <edge id="ring_EN" samples="109" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="31.53" medianQueueLengthInMeters="27.28" percentileQueueLengthInMeters="31.38"/>
        <edge id="ring_SE" samples="411" maxQueueLengthInVehicles="4.00" medianQueueLengthInVehicles="3.00" percentileQueueLengthInVehicles="4.00" maxQueueLengthInMeters="34.25" medianQueueLengthInMeters="28.82" percentileQueueLengthInMeters="28.82"/>
        <edge id="ring_WS" samples="603" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="31.36" medianQueueLengthInMeters="22.54" percentileQueueLengthInMeters="30.10"/>
    </interval>
    <interval begin="360.00" end="396.50">
        <edge id=":W_ring_2" samples="9" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="7.59" medianQueueLengthInMeters="7.36" percentileQueueLengthInMeters="7.56"/>
        <edge id="E_in" samples="85" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="13.97" medianQueueLengthInMeters="12.62" percentileQueueLengthInMeters="13.52"/>
        <edge id="N_in" samples="74" maxQueueLengthInVehicles="4.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="46.88" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="46.45"/>
        <edge id="S_in" samples="460" maxQueueLengthInVehicles="5.00" medianQueueLengthInVehicles="3.00" percentileQueueLengthInVehicles="5.00" maxQueueLengthInMeters="69.91" medianQueueLengthInMeters="40.49" percentileQueueLengthInMeters="67.50"/>
        <edge id="W_in" samples="55" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.18" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.10"/>
        <edge id="ring_NW" samples="1" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.14" medianQueueLengthInMeters="5.14" percentileQueueLengthInMeters="5.14"/>
    </interval>
</queue-export>
