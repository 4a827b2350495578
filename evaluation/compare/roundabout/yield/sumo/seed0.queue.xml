<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-17T09:43:28.773496+00:00 by Eclipse SUMO libsumo 1.28.0
<libsumoConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/libsumoConfiguration.xsd">

    <input>
        <net-file value="/tmp/wtcmp/networks/roundabout.net.xml"/>
        <route-files value="/tmp/wtcmp/routes/roundabout.rou.xml,/tmp/mach3-sumo-145wdibl/roundabout.background.rou.xml"/>
    </input>

    <output>
        <queue-output value="/tmp/wtcmp/evaluation/compare/roundabout/yield/sumo/seed0.queue.xml"/>
        <queue-output.aggregation value="60"/>
        <queue-output.percentile value="95"/>
        <tripinfo-output value="/tmp/wtcmp/evaluation/compare/roundabout/yield/sumo/seed0.tripinfo.xml"/>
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
        <device.ssm.file value="/tmp/wtcmp/evaluation/compare/roundabout/yield/sumo/seed0.ssm.xml"/>
    </ssm_device>

    <random_number>
        <seed value="0"/>
    </random_number>

</libsumoConfiguration>
-->

<queue-export xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/queue_file.xsd">
    <interval begin="0.00" end="60.00">
        <edge id=":E_ring_0" samples="3" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.21" medianQueueLengthInMeters="11.08" percentileQueueLengthInMeters="11.20"/>
        <edge id=":W_ring_2" samples="11" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="8.30" medianQueueLengthInMeters="8.11" percentileQueueLengthInMeters="8.26"/>
        <edge id=":W_ring_4" samples="2" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.09" medianQueueLengthInMeters="11.05" percentileQueueLengthInMeters="11.09"/>
        <edge id="E_in" samples="421" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="71.13" medianQueueLengthInMeters="21.41" percentileQueueLengthInMeters="57.88"/>
        <edge id="N_in" samples="354" maxQueueLengthInVehicles="5.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="5.00" maxQueueLengthInMeters="46.72" medianQueueLengthInMeters="19.53" percentileQueueLengthInMeters="44.52"/>
        <edge id="S_in" samples="200" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="61.87" medianQueueLengthInMeters="27.01" percentileQueueLengthInMeters="61.05"/>
        <edge id="W_in" samples="70" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="25.87" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="25.61"/>
        <edge id="ring_EN" samples="18" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="24.92" medianQueueLengthInMeters="24.83" percentileQueueLengthInMeters="24.87"/>
        <edge id="ring_NW" samples="11" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="30.77" medianQueueLengthInMeters="30.61" percentileQueueLengthInMeters="30.73"/>
    </interval>
    <interval begin="60.00" end="120.00">
        <edge id=":N_ring_0" samples="29" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.17" medianQueueLengthInMeters="11.01" percentileQueueLengthInMeters="11.16"/>
        <edge id=":S_ring_0" samples="8" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="7.50" medianQueueLengthInMeters="7.44" percentileQueueLengthInMeters="7.49"/>
        <edge id=":W_ring_0" samples="8" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.16" medianQueueLengthInMeters="5.09" percentileQueueLengthInMeters="5.15"/>
        <edge id="E_in" samples="168" maxQueueLengthInVehicles="4.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="33.54" medianQueueLengthInMeters="22.89" percentileQueueLengthInMeters="33.38"/>
        <edge id="N_in" samples="935" maxQueueLengthInVehicles="11.00" medianQueueLengthInVehicles="5.00" percentileQueueLengthInVehicles="11.00" maxQueueLengthInMeters="109.31" medianQueueLengthInMeters="65.07" percentileQueueLengthInMeters="104.41"/>
        <edge id="S_in" samples="333" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="66.25" medianQueueLengthInMeters="15.24" percentileQueueLengthInMeters="65.09"/>
        <edge id="W_in" samples="61" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="24.26" medianQueueLengthInMeters="14.97" percentileQueueLengthInMeters="24.23"/>
        <edge id="ring_EN" samples="83" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="24.83" medianQueueLengthInMeters="21.09" percentileQueueLengthInMeters="24.83"/>
        <edge id="ring_NW" samples="10" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="6.03" medianQueueLengthInMeters="5.90" percentileQueueLengthInMeters="6.00"/>
        <edge id="ring_WS" samples="85" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="22.02" medianQueueLengthInMeters="15.55" percentileQueueLengthInMeters="21.88"/>
    </interval>
    <interval begin="120.00" end="180.00">
        <edge id=":N_ring_4" samples="14" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="6.75" medianQueueLengthInMeters="6.66" percentileQueueLengthInMeters="6.71"/>
        <edge id=":W_ring_0" samples="32" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="8.90" medianQueueLengthInMeters="7.29" percentileQueueLengthInMeters="8.80"/>
        <edge id=":W_ring_2" samples="39" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="7.82" medianQueueLengthInMeters="6.71" percentileQueueLengthInMeters="7.72"/>
        <edge id="E_in" samples="341" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="14.00" medianQueueLengthInMeters="12.60" percentileQueueLengthInMeters="13.23"/>
        <edge id="N_in" samples="379" maxQueueLengthInVehicles="7.00" medianQueueLengthInVehicles="3.00" percentileQueueLengthInVehicles="5.10" maxQueueLengthInMeters="108.66" medianQueueLengthInMeters="83.25" percentileQueueLengthInMeters="107.90"/>
        <edge id="S_in" samples="338" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="60.10" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="39.96"/>
        <edge id="W_in" samples="1007" maxQueueLengthInVehicles="5.00" medianQueueLengthInVehicles="3.00" percentileQueueLengthInVehicles="4.00" maxQueueLengthInMeters="52.64" medianQueueLengthInMeters="20.46" percentileQueueLengthInMeters="48.96"/>
        <edge id="ring_NW" samples="53" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="31.70" medianQueueLengthInMeters="20.02" percentileQueueLengthInMeters="31.53"/>
        <edge id="ring_SE" samples="23" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="21.19" medianQueueLengthInMeters="20.96" percentileQueueLengthInMeters="21.10"/>
        <edge id="ring_WS" samples="120" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="30.74" medianQueueLengthInMeters="20.22" percentileQueueLengthInMeters="30.39"/>
    </interval>
    <interval begin="180.00" end="240.00">
        <edge id=":E_ring_0" samples="7" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="9.69" medianQueueLengthInMeters="9.57" percentileQueueLengthInMeters="9.67"/>
        <edge id=":E_ring_4" samples="18" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="8.52" medianQueueLengthInMeters="8.48" percentileQueueLengthInMeters="8.50"/>
        <edge id=":S_ring_0" samples="23" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.18" medianQueueLengthInMeters="10.99" percentileQueueLengthInMeters="11.14"/>
        <edge id=":S_ring_4" samples="11" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.16" medianQueueLengthInMeters="4.99" percentileQueueLengthInMeters="5.11"/>
        <edge id=":W_ring_4" samples="27" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="9.87" medianQueueLengthInMeters="9.51" percentileQueueLengthInMeters="9.60"/>
        <edge id="E_in" samples="1179" maxQueueLengthInVehicles="10.00" medianQueueLengthInVehicles="4.00" percentileQueueLengthInVehicles="10.00" maxQueueLengthInMeters="109.32" medianQueueLengthInMeters="27.72" percentileQueueLengthInMeters="102.99"/>
        <edge id="N_in" samples="129" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="40.18" medianQueueLengthInMeters="16.22" percentileQueueLengthInMeters="40.02"/>
        <edge id="S_in" samples="627" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="97.70" medianQueueLengthInMeters="24.90" percentileQueueLengthInMeters="62.27"/>
        <edge id="W_in" samples="623" maxQueueLengthInVehicles="5.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="4.00" maxQueueLengthInMeters="73.38" medianQueueLengthInMeters="18.10" percentileQueueLengthInMeters="72.49"/>
        <edge id="ring_EN" samples="19" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="29.68" medianQueueLengthInMeters="29.32" percentileQueueLengthInMeters="29.61"/>
        <edge id="ring_NW" samples="53" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="29.61" medianQueueLengthInMeters="27.80" percentileQueueLengthInMeters="29.42"/>
    </interval>
    <interval begin="240.00" end="300.00">
        <edge id=":E_ring_0" samples="53" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="9.56" medianQueueLengthInMeters="9.50" percentileQueueLengthInMeters="9.55"/>
        <edge id=":N_ring_0" samples="14" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="9.23" medianQueueLengthInMeters="9.16" percentileQueueLengthInMeters="9.20"/>
        <edge id=":N_ring_4" samples="9" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="7.83" medianQueueLengthInMeters="7.60" percentileQueueLengthInMeters="7.80"/>
        <edge id=":S_ring_0" samples="9" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="8.14" medianQueueLengthInMeters="7.89" percentileQueueLengthInMeters="8.10"/>
        <edge id=":W_ring_2" samples="7" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.76" medianQueueLengthInMeters="20.59" percentileQueueLengthInMeters="20.74"/>
        <edge id=":W_ring_4" samples="13" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.02" medianQueueLengthInMeters="10.85" percentileQueueLengthInMeters="10.96"/>
        <edge id="E_in" samples="707" maxQueueLengthInVehicles="10.00" medianQueueLengthInVehicles="4.00" percentileQueueLengthInVehicles="9.00" maxQueueLengthInMeters="109.73" medianQueueLengthInMeters="97.70" percentileQueueLengthInMeters="107.62"/>
        <edge id="N_in" samples="572" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="83.34" medianQueueLengthInMeters="12.61" percentileQueueLengthInMeters="82.97"/>
        <edge id="S_in" samples="642" maxQueueLengthInVehicles="9.00" medianQueueLengthInVehicles="3.00" percentileQueueLengthInVehicles="7.00" maxQueueLengthInMeters="109.18" medianQueueLengthInMeters="81.64" percentileQueueLengthInMeters="107.27"/>
        <edge id="W_in" samples="579" maxQueueLengthInVehicles="5.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="4.00" maxQueueLengthInMeters="99.36" medianQueueLengthInMeters="17.27" percentileQueueLengthInMeters="86.25"/>
        <edge id="ring_EN" samples="93" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="34.26" medianQueueLengthInMeters="26.96" percentileQueueLengthInMeters="33.75"/>
        <edge id="ring_WS" samples="45" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="31.48" medianQueueLengthInMeters="28.59" percentileQueueLengthInMeters="31.33"/>
    </interval>
    <interval begin="300.00" end="360.00">
        <edge id=":N_ring_4" samples="10" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.54" medianQueueLengthInMeters="5.25" percentileQueueLengthInMeters="5.50"/>
        <edge id=":S_ring_0" samples="25" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="10.25" medianQueueLengthInMeters="8.66" percentileQueueLengthInMeters="10.19"/>
        <edge id=":W_ring_4" samples="19" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.27" medianQueueLengthInMeters="11.17" percentileQueueLengthInMeters="11.21"/>
        <edge id="E_in" samples="902" maxQueueLengthInVehicles="9.00" medianQueueLengthInVehicles="4.00" percentileQueueLengthInVehicles="8.00" maxQueueLengthInMeters="108.92" medianQueueLengthInMeters="52.93" percentileQueueLengthInMeters="97.95"/>
        <edge id="N_in" samples="562" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="34.31" medianQueueLengthInMeters="12.61" percentileQueueLengthInMeters="32.54"/>
        <edge id="S_in" samples="572" maxQueueLengthInVehicles="6.00" medianQueueLengthInVehicles="3.00" percentileQueueLengthInVehicles="5.00" maxQueueLengthInMeters="108.29" medianQueueLengthInMeters="49.48" percentileQueueLengthInMeters="103.03"/>
        <edge id="W_in" samples="842" maxQueueLengthInVehicles="6.00" medianQueueLengthInVehicles="3.00" percentileQueueLengthInVehicles="5.00" maxQueueLengthInMeters="52.83" medianQueueLengthInMeters="38.07" percentileQueueLengthInMeters="51.41"/>
        <edge id="ring_EN" samples="56" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="13.82" medianQueueLengthInMeters="10.67" percentileQueueLengthInMeters="13.52"/>
    </interval>
    <interval begin="360.00" end="395.30">
        <edge id=":S_ring_0" samples="8" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="8.41" medianQueueLengthInMeters="8.33" percentileQueueLengthInMeters="8.41"/>
        <edge id="E_in" samples="543" maxQueueLengthInVehicles="6.00" medianQueueLengthInVehicles="4.00" percentileQueueLengthInVehicles="6.00" maxQueueLengthInMeters="57.02" medianQueueLengthInMeters="48.28" percentileQueueLengthInMeters="55.68"/>
        <edge id="S_in" samples="219" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="26.21" medianQueueLengthInMeters="12.64" percentileQueueLengthInMeters="25.01"/>
        <edge id="W_in" samples="49" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.21" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.10"/>
        <edge id="ring_SE" samples="10" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="14.03" medianQueueLengthInMeters="13.53" percentileQueueLengthInMeters="13.97"/>
        <edge id="ring_WS" samples="1" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.06" medianQueueLengthInMeters="5.06" percentileQueueLengthInMeters="5.06"/>
    </interval>
</queue-export>
