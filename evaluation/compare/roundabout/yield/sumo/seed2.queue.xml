<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-17T09:43:49.037064+00:00 by Eclipse SUMO libsumo 1.28.0
<libsumoConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/libsumoConfiguration.xsd">

    <input>
        <net-file value="/tmp/wtcmp/networks/roundabout.net.xml"/>
        <route-files value="/tmp/wtcmp/routes/roundabout.rou.xml,/tmp/mach3-sumo-145wdibl/roundabout.background.rou.xml"/>
    </input>

    <output>
        <queue-output value="/tmp/wtcmp/evaluation/compare/roundabout/yield/sumo/seed2.queue.xml"/>
        <queue-output.aggregation value="60"/>
        <queue-output.percentile value="95"/>
        <tripinfo-output value="/tmp/wtcmp/evaluation/compare/roundabout/yield/sumo/seed2.tripinfo.xml"/>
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
        <device.ssm.file value="/tmp/wtcmp/evaluation/compare/roundabout/yield/sumo/seed2.ssm.xml"/>
    </ssm_device>

    <random_number>
        <seed value="2"/>
    </random_number>

</libsumoConfiguration>
-->

<queue-export xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/queue_file.xsd">
    <interval begin="0.00" end="60.00">
        <edge id=":E_ring_0" samples="12" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.14" medianQueueLengthInMeters="4.89" percentileQueueLengthInMeters="5.09"/>
        <edge id=":S_ring_0" samples="34" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="6.75" medianQueueLengthInMeters="6.16" percentileQueueLengthInMeters="6.60"/>
        <edge id="E_in" samples="221" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="14.01" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="13.07"/>
        <edge id="N_in" samples="244" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="56.78" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="56.45"/>
        <edge id="S_in" samples="524" maxQueueLengthInVehicles="5.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="99.84" medianQueueLengthInMeters="22.44" percentileQueueLengthInMeters="93.86"/>
        <edge id="W_in" samples="49" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="91.17" medianQueueLengthInMeters="83.18" percentileQueueLengthInMeters="90.88"/>
        <edge id="ring_WS" samples="32" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="33.71" medianQueueLengthInMeters="33.22" percentileQueueLengthInMeters="33.63"/>
    </interval>
    <interval begin="60.00" end="120.00">
        <edge id=":E_ring_2" samples="9" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="7.40" medianQueueLengthInMeters="7.15" percentileQueueLengthInMeters="7.37"/>
        <edge id=":N_ring_0" samples="44" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.21" medianQueueLengthInMeters="10.97" percentileQueueLengthInMeters="11.13"/>
        <edge id=":W_ring_2" samples="10" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="7.37" medianQueueLengthInMeters="7.05" percentileQueueLengthInMeters="7.33"/>
        <edge id="E_in" samples="574" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="58.85" medianQueueLengthInMeters="13.00" percentileQueueLengthInMeters="49.98"/>
        <edge id="N_in" samples="625" maxQueueLengthInVehicles="4.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="4.00" maxQueueLengthInMeters="43.50" medianQueueLengthInMeters="21.95" percentileQueueLengthInMeters="40.95"/>
        <edge id="S_in" samples="667" maxQueueLengthInVehicles="8.00" medianQueueLengthInVehicles="4.00" percentileQueueLengthInVehicles="6.00" maxQueueLengthInMeters="109.75" medianQueueLengthInMeters="70.54" percentileQueueLengthInMeters="107.24"/>
        <edge id="W_in" samples="201" maxQueueLengthInVehicles="4.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="46.72" medianQueueLengthInMeters="14.00" percentileQueueLengthInMeters="43.37"/>
        <edge id="ring_NW" samples="46" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="30.55" medianQueueLengthInMeters="18.33" percentileQueueLengthInMeters="30.38"/>
        <edge id="ring_SE" samples="35" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="32.26" medianQueueLengthInMeters="32.11" percentileQueueLengthInMeters="32.15"/>
        <edge id="ring_WS" samples="50" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="29.95" medianQueueLengthInMeters="29.80" percentileQueueLengthInMeters="29.81"/>
    </interval>
    <interval begin="120.00" end="180.00">
        <edge id=":N_ring_0" samples="34" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="8.20" medianQueueLengthInMeters="7.64" percentileQueueLengthInMeters="8.08"/>
        <edge id=":S_ring_0" samples="12" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="10.14" medianQueueLengthInMeters="10.05" percentileQueueLengthInMeters="10.11"/>
        <edge id=":S_ring_4" samples="22" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.50" medianQueueLengthInMeters="11.29" percentileQueueLengthInMeters="11.43"/>
        <edge id="E_in" samples="576" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="32.51" medianQueueLengthInMeters="12.60" percentileQueueLengthInMeters="19.02"/>
        <edge id="N_in" samples="330" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="41.40" medianQueueLengthInMeters="16.33" percentileQueueLengthInMeters="39.63"/>
        <edge id="S_in" samples="906" maxQueueLengthInVehicles="8.00" medianQueueLengthInVehicles="3.00" percentileQueueLengthInVehicles="6.00" maxQueueLengthInMeters="109.32" medianQueueLengthInMeters="77.15" percentileQueueLengthInMeters="107.37"/>
        <edge id="W_in" samples="500" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="90.75" medianQueueLengthInMeters="15.29" percentileQueueLengthInMeters="81.96"/>
        <edge id="ring_WS" samples="24" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="17.74" medianQueueLengthInMeters="17.48" percentileQueueLengthInMeters="17.65"/>
    </interval>
    <interval begin="180.00" end="240.00">
        <edge id=":E_ring_4" samples="10" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.35" medianQueueLengthInMeters="20.06" percentileQueueLengthInMeters="20.30"/>
        <edge id=":N_ring_0" samples="3" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.23" medianQueueLengthInMeters="11.12" percentileQueueLengthInMeters="11.22"/>
        <edge id=":N_ring_2" samples="9" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="7.07" medianQueueLengthInMeters="7.00" percentileQueueLengthInMeters="7.04"/>
        <edge id=":S_ring_2" samples="2" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.79" medianQueueLengthInMeters="5.74" percentileQueueLengthInMeters="5.79"/>
        <edge id=":W_ring_4" samples="28" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.18" medianQueueLengthInMeters="10.96" percentileQueueLengthInMeters="11.12"/>
        <edge id="E_in" samples="871" maxQueueLengthInVehicles="7.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="6.00" maxQueueLengthInMeters="67.81" medianQueueLengthInMeters="13.85" percentileQueueLengthInMeters="63.79"/>
        <edge id="N_in" samples="433" maxQueueLengthInVehicles="4.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="107.68" medianQueueLengthInMeters="13.02" percentileQueueLengthInMeters="82.78"/>
        <edge id="S_in" samples="652" maxQueueLengthInVehicles="9.00" medianQueueLengthInVehicles="4.00" percentileQueueLengthInVehicles="7.00" maxQueueLengthInMeters="109.78" medianQueueLengthInMeters="95.79" percentileQueueLengthInMeters="107.75"/>
        <edge id="W_in" samples="1166" maxQueueLengthInVehicles="9.00" medianQueueLengthInVehicles="3.00" percentileQueueLengthInVehicles="9.00" maxQueueLengthInMeters="86.66" medianQueueLengthInMeters="27.58" percentileQueueLengthInMeters="78.97"/>
        <edge id="ring_EN" samples="4" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.11" medianQueueLengthInMeters="5.02" percentileQueueLengthInMeters="5.10"/>
        <edge id="ring_NW" samples="24" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="33.77" medianQueueLengthInMeters="31.99" percentileQueueLengthInMeters="33.75"/>
        <edge id="ring_WS" samples="11" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="16.76" medianQueueLengthInMeters="16.43" percentileQueueLengthInMeters="16.71"/>
    </interval>
    <interval begin="240.00" end="300.00">
        <edge id=":N_ring_0" samples="29" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.25" medianQueueLengthInMeters="11.10" percentileQueueLengthInMeters="11.15"/>
        <edge id=":N_ring_4" samples="1" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.54" medianQueueLengthInMeters="5.54" percentileQueueLengthInMeters="5.54"/>
        <edge id=":S_ring_2" samples="5" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="8.16" medianQueueLengthInMeters="5.85" percentileQueueLengthInMeters="7.72"/>
        <edge id=":W_ring_2" samples="35" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="10.79" medianQueueLengthInMeters="10.62" percentileQueueLengthInMeters="10.70"/>
        <edge id=":W_ring_4" samples="4" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="9.90" medianQueueLengthInMeters="9.88" percentileQueueLengthInMeters="9.90"/>
        <edge id="E_in" samples="872" maxQueueLengthInVehicles="7.00" medianQueueLengthInVehicles="5.00" percentileQueueLengthInVehicles="7.00" maxQueueLengthInMeters="89.44" medianQueueLengthInMeters="62.53" percentileQueueLengthInMeters="77.09"/>
        <edge id="N_in" samples="107" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="99.84" medianQueueLengthInMeters="32.78" percentileQueueLengthInMeters="99.52"/>
        <edge id="S_in" samples="755" maxQueueLengthInVehicles="10.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="9.00" maxQueueLengthInMeters="109.73" medianQueueLengthInMeters="66.01" percentileQueueLengthInMeters="108.52"/>
        <edge id="W_in" samples="633" maxQueueLengthInVehicles="9.00" medianQueueLengthInVehicles="4.00" percentileQueueLengthInVehicles="8.00" maxQueueLengthInMeters="92.08" medianQueueLengthInMeters="46.66" percentileQueueLengthInMeters="89.49"/>
        <edge id="ring_EN" samples="10" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="32.10" medianQueueLengthInMeters="31.82" percentileQueueLengthInMeters="32.06"/>
        <edge id="ring_NW" samples="109" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="28.81" medianQueueLengthInMeters="27.43" percentileQueueLengthInMeters="28.27"/>
        <edge id="ring_SE" samples="74" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="28.71" medianQueueLengthInMeters="27.54" percentileQueueLengthInMeters="28.62"/>
        <edge id="ring_WS" samples="87" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="32.11" medianQueueLengthInMeters="25.81" percentileQueueLengthInMeters="31.96"/>
    </interval>
    <interval begin="300.00" end="360.00">
        <edge id=":E_ring_0" samples="1" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.02" medianQueueLengthInMeters="11.02" percentileQueueLengthInMeters="11.02"/>
        <edge id=":S_ring_4" samples="9" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="7.34" medianQueueLengthInMeters="7.12" percentileQueueLengthInMeters="7.31"/>
        <edge id=":W_ring_2" samples="19" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="18.68" medianQueueLengthInMeters="17.96" percentileQueueLengthInMeters="18.60"/>
        <edge id="E_in" samples="626" maxQueueLengthInVehicles="6.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="5.00" maxQueueLengthInMeters="87.76" medianQueueLengthInMeters="36.99" percentileQueueLengthInMeters="85.45"/>
        <edge id="N_in" samples="41" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="22.58" medianQueueLengthInMeters="14.66" percentileQueueLengthInMeters="22.49"/>
        <edge id="S_in" samples="677" maxQueueLengthInVehicles="9.00" medianQueueLengthInVehicles="6.00" percentileQueueLengthInVehicles="8.00" maxQueueLengthInMeters="107.26" medianQueueLengthInMeters="74.88" percentileQueueLengthInMeters="104.41"/>
        <edge id="W_in" samples="369" maxQueueLengthInVehicles="7.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="6.00" maxQueueLengthInMeters="67.68" medianQueueLengthInMeters="33.60" percentileQueueLengthInMeters="62.17"/>
        <edge id="ring_SE" samples="17" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="33.76" medianQueueLengthInMeters="33.52" percentileQueueLengthInMeters="33.75"/>
        <edge id="ring_WS" samples="348" maxQueueLengthInVehicles="4.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="33.77" medianQueueLengthInMeters="21.51" percentileQueueLengthInMeters="32.56"/>
    </interval>
    <interval begin="360.00" end="397.30">
        <edge id=":E_ring_2" samples="8" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="10.01" medianQueueLengthInMeters="9.78" percentileQueueLengthInMeters="9.98"/>
        <edge id="E_in" samples="318" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="13.96" medianQueueLengthInMeters="12.60" percentileQueueLengthInMeters="12.87"/>
        <edge id="S_in" samples="224" maxQueueLengthInVehicles="7.00" medianQueueLengthInVehicles="3.00" percentileQueueLengthInVehicles="5.00" maxQueueLengthInMeters="75.08" medianQueueLengthInMeters="66.24" percentileQueueLengthInMeters="74.16"/>
        <edge id="W_in" samples="96" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="13.92" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="13.43"/>
    </interval>
</queue-export>
