<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-17T09:44:55.402401+00:00 by Eclipse SUMO libsumo 1.28.0
<libsumoConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/libsumoConfiguration.xsd">

    <input>
        <net-file value="/tmp/wtcmp/networks/roundabout.net.xml"/>
        <route-files value="/tmp/wtcmp/routes/roundabout.rou.xml,/tmp/mach3-sumo-3kg6wgx9/roundabout.background.rou.xml"/>
    </input>

    <output>
        <queue-output value="/tmp/wtcmp/evaluation/compare/roundabout/mach3/sumo/seed3.queue.xml"/>
        <queue-output.aggregation value="60"/>
        <queue-output.percentile value="95"/>
        <tripinfo-output value="/tmp/wtcmp/evaluation/compare/roundabout/mach3/sumo/seed3.tripinfo.xml"/>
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
        <device.ssm.file value="/tmp/wtcmp/evaluation/compare/roundabout/mach3/sumo/seed3.ssm.xml"/>
    </ssm_device>

    <random_number>
        <seed value="3"/>
    </random_number>

</libsumoConfiguration>
-->

<queue-export xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/queue_file.xsd">
    <interval begin="0.00" end="60.00">
        <edge id="E_in" samples="87" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="14.05" medianQueueLengthInMeters="12.62" percentileQueueLengthInMeters="13.56"/>
        <edge id="N_in" samples="192" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="17.64" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.10"/>
        <edge id="S_in" samples="229" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="9.21" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="6.76"/>
        <edge id="W_in" samples="42" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.16" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.10"/>
        <edge id="ring_EN" samples="4" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="27.32" medianQueueLengthInMeters="27.15" percentileQueueLengthInMeters="27.31"/>
    </interval>
    <interval begin="60.00" end="120.00">
        <edge id=":E_ring_2" samples="13" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.10" medianQueueLengthInMeters="10.91" percentileQueueLengthInMeters="11.07"/>
        <edge id=":E_ring_4" samples="17" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.19" medianQueueLengthInMeters="19.14" percentileQueueLengthInMeters="19.95"/>
        <edge id=":N_ring_2" samples="3" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.25" medianQueueLengthInMeters="11.15" percentileQueueLengthInMeters="11.24"/>
        <edge id=":S_ring_0" samples="9" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.29" medianQueueLengthInMeters="11.04" percentileQueueLengthInMeters="11.25"/>
        <edge id=":S_ring_2" samples="6" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.21" medianQueueLengthInMeters="10.94" percentileQueueLengthInMeters="11.18"/>
        <edge id=":W_ring_0" samples="10" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="8.10" medianQueueLengthInMeters="6.72" percentileQueueLengthInMeters="7.61"/>
        <edge id=":W_ring_2" samples="55" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.33" medianQueueLengthInMeters="16.83" percentileQueueLengthInMeters="18.86"/>
        <edge id="E_in" samples="723" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="21.48" medianQueueLengthInMeters="12.60" percentileQueueLengthInMeters="15.59"/>
        <edge id="N_in" samples="94" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="41.12" medianQueueLengthInMeters="32.52" percentileQueueLengthInMeters="40.61"/>
        <edge id="S_in" samples="387" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="13.98" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="12.80"/>
        <edge id="W_in" samples="431" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="32.25" medianQueueLengthInMeters="12.61" percentileQueueLengthInMeters="26.68"/>
        <edge id="ring_EN" samples="28" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="13.57" medianQueueLengthInMeters="12.82" percentileQueueLengthInMeters="13.45"/>
        <edge id="ring_NW" samples="4" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="7.13" medianQueueLengthInMeters="6.96" percentileQueueLengthInMeters="7.12"/>
        <edge id="ring_SE" samples="59" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="18.19" medianQueueLengthInMeters="13.16" percentileQueueLengthInMeters="17.97"/>
        <edge id="ring_WS" samples="10" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="32.67" medianQueueLengthInMeters="32.34" percentileQueueLengthInMeters="32.63"/>
    </interval>
    <interval begin="120.00" end="180.00">
        <edge id=":E_ring_0" samples="12" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.26" medianQueueLengthInMeters="10.59" percentileQueueLengthInMeters="11.20"/>
        <edge id=":E_ring_2" samples="12" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="10.60" medianQueueLengthInMeters="7.18" percentileQueueLengthInMeters="9.93"/>
        <edge id=":E_ring_4" samples="68" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.71" medianQueueLengthInMeters="18.20" percentileQueueLengthInMeters="20.39"/>
        <edge id=":N_ring_2" samples="6" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="6.03" medianQueueLengthInMeters="5.82" percentileQueueLengthInMeters="6.00"/>
        <edge id=":S_ring_0" samples="19" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.29" medianQueueLengthInMeters="11.03" percentileQueueLengthInMeters="11.28"/>
        <edge id=":S_ring_2" samples="51" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.20" medianQueueLengthInMeters="9.26" percentileQueueLengthInMeters="10.72"/>
        <edge id=":S_ring_4" samples="4" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="18.11" medianQueueLengthInMeters="15.98" percentileQueueLengthInMeters="18.09"/>
        <edge id=":W_ring_0" samples="5" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="7.07" medianQueueLengthInMeters="6.95" percentileQueueLengthInMeters="7.06"/>
        <edge id="E_in" samples="1102" maxQueueLengthInVehicles="6.00" medianQueueLengthInVehicles="4.00" percentileQueueLengthInVehicles="6.00" maxQueueLengthInMeters="50.92" medianQueueLengthInMeters="27.60" percentileQueueLengthInMeters="44.08"/>
        <edge id="N_in" samples="74" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="15.86" medianQueueLengthInMeters="9.07" percentileQueueLengthInMeters="15.44"/>
        <edge id="S_in" samples="745" maxQueueLengthInVehicles="4.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="50.69" medianQueueLengthInMeters="12.60" percentileQueueLengthInMeters="27.42"/>
        <edge id="W_in" samples="214" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="19.02" medianQueueLengthInMeters="13.21" percentileQueueLengthInMeters="17.68"/>
        <edge id="ring_EN" samples="29" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="25.67" medianQueueLengthInMeters="7.70" percentileQueueLengthInMeters="25.50"/>
        <edge id="ring_SE" samples="61" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="17.09" medianQueueLengthInMeters="5.00" percentileQueueLengthInMeters="16.80"/>
        <edge id="ring_WS" samples="52" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="8.34" medianQueueLengthInMeters="7.96" percentileQueueLengthInMeters="8.16"/>
    </interval>
    <interval begin="180.00" end="240.00">
        <edge id=":E_ring_0" samples="2" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="7.42" medianQueueLengthInMeters="7.38" percentileQueueLengthInMeters="7.42"/>
        <edge id=":E_ring_2" samples="10" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="10.61" medianQueueLengthInMeters="6.02" percentileQueueLengthInMeters="8.98"/>
        <edge id=":E_ring_4" samples="5" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.49" medianQueueLengthInMeters="19.99" percentileQueueLengthInMeters="20.41"/>
        <edge id=":N_ring_0" samples="11" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.27" medianQueueLengthInMeters="11.15" percentileQueueLengthInMeters="11.25"/>
        <edge id=":N_ring_2" samples="8" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="7.24" medianQueueLengthInMeters="7.03" percentileQueueLengthInMeters="7.21"/>
        <edge id=":S_ring_0" samples="3" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.21" medianQueueLengthInMeters="11.08" percentileQueueLengthInMeters="11.20"/>
        <edge id=":S_ring_4" samples="23" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="18.49" medianQueueLengthInMeters="17.29" percentileQueueLengthInMeters="18.38"/>
        <edge id="E_in" samples="732" maxQueueLengthInVehicles="5.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="5.00" maxQueueLengthInMeters="54.00" medianQueueLengthInMeters="26.56" percentileQueueLengthInMeters="50.48"/>
        <edge id="N_in" samples="64" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="34.23" medianQueueLengthInMeters="16.25" percentileQueueLengthInMeters="29.72"/>
        <edge id="S_in" samples="873" maxQueueLengthInVehicles="8.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="6.00" maxQueueLengthInMeters="88.30" medianQueueLengthInMeters="25.68" percentileQueueLengthInMeters="84.16"/>
        <edge id="W_in" samples="39" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="24.71" medianQueueLengthInMeters="14.16" percentileQueueLengthInMeters="20.93"/>
        <edge id="ring_NW" samples="12" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="16.03" medianQueueLengthInMeters="5.00" percentileQueueLengthInMeters="15.97"/>
        <edge id="ring_SE" samples="156" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="15.23" medianQueueLengthInMeters="7.99" percentileQueueLengthInMeters="14.41"/>
        <edge id="ring_WS" samples="14" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.10" medianQueueLengthInMeters="5.00" percentileQueueLengthInMeters="5.08"/>
    </interval>
    <interval begin="240.00" end="300.00">
        <edge id=":E_ring_0" samples="2" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.05" medianQueueLengthInMeters="11.05" percentileQueueLengthInMeters="11.05"/>
        <edge id=":E_ring_2" samples="40" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="9.85" medianQueueLengthInMeters="6.82" percentileQueueLengthInMeters="9.75"/>
        <edge id=":E_ring_4" samples="17" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.30" medianQueueLengthInMeters="13.12" percentileQueueLengthInMeters="19.20"/>
        <edge id=":N_ring_0" samples="4" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.31" medianQueueLengthInMeters="11.13" percentileQueueLengthInMeters="11.29"/>
        <edge id=":S_ring_0" samples="21" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.27" medianQueueLengthInMeters="10.16" percentileQueueLengthInMeters="11.26"/>
        <edge id=":S_ring_2" samples="16" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="10.66" medianQueueLengthInMeters="10.24" percentileQueueLengthInMeters="10.59"/>
        <edge id=":S_ring_4" samples="46" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="16.50" medianQueueLengthInMeters="10.50" percentileQueueLengthInMeters="16.36"/>
        <edge id=":W_ring_0" samples="34" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="9.47" medianQueueLengthInMeters="6.60" percentileQueueLengthInMeters="9.39"/>
        <edge id=":W_ring_2" samples="11" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="18.73" medianQueueLengthInMeters="15.03" percentileQueueLengthInMeters="18.66"/>
        <edge id="E_in" samples="1121" maxQueueLengthInVehicles="5.00" medianQueueLengthInVehicles="4.00" percentileQueueLengthInVehicles="5.00" maxQueueLengthInMeters="46.60" medianQueueLengthInMeters="27.55" percentileQueueLengthInMeters="42.10"/>
        <edge id="N_in" samples="201" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="57.95" medianQueueLengthInMeters="13.20" percentileQueueLengthInMeters="44.02"/>
        <edge id="S_in" samples="784" maxQueueLengthInVehicles="9.00" medianQueueLengthInVehicles="5.00" percentileQueueLengthInVehicles="9.00" maxQueueLengthInMeters="99.63" medianQueueLengthInMeters="76.65" percentileQueueLengthInMeters="94.65"/>
        <edge id="W_in" samples="554" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="35.69" medianQueueLengthInMeters="12.83" percentileQueueLengthInMeters="24.90"/>
        <edge id="ring_EN" samples="8" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.13" medianQueueLengthInMeters="5.04" percentileQueueLengthInMeters="5.11"/>
        <edge id="ring_NW" samples="68" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="32.46" medianQueueLengthInMeters="8.23" percentileQueueLengthInMeters="32.07"/>
        <edge id="ring_SE" samples="356" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="33.71" medianQueueLengthInMeters="12.04" percentileQueueLengthInMeters="25.49"/>
        <edge id="ring_WS" samples="24" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="6.34" medianQueueLengthInMeters="6.16" percentileQueueLengthInMeters="6.25"/>
    </interval>
    <interval begin="300.00" end="360.00">
        <edge id=":E_ring_2" samples="10" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="9.26" medianQueueLengthInMeters="7.85" percentileQueueLengthInMeters="8.74"/>
        <edge id=":S_ring_0" samples="9" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="6.55" medianQueueLengthInMeters="6.33" percentileQueueLengthInMeters="6.52"/>
        <edge id=":S_ring_4" samples="66" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.13" medianQueueLengthInMeters="17.48" percentileQueueLengthInMeters="19.75"/>
        <edge id=":W_ring_0" samples="9" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="6.87" medianQueueLengthInMeters="5.25" percentileQueueLengthInMeters="6.27"/>
        <edge id=":W_ring_2" samples="40" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.87" medianQueueLengthInMeters="18.03" percentileQueueLengthInMeters="19.32"/>
        <edge id=":W_ring_4" samples="14" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.29" medianQueueLengthInMeters="6.53" percentileQueueLengthInMeters="11.21"/>
        <edge id="E_in" samples="263" maxQueueLengthInVehicles="6.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="5.00" maxQueueLengthInMeters="44.02" medianQueueLengthInMeters="23.07" percentileQueueLengthInMeters="42.99"/>
        <edge id="N_in" samples="94" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.23" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.10"/>
        <edge id="S_in" samples="913" maxQueueLengthInVehicles="10.00" medianQueueLengthInVehicles="3.00" percentileQueueLengthInVehicles="8.40" maxQueueLengthInMeters="109.25" medianQueueLengthInMeters="62.78" percentileQueueLengthInMeters="101.22"/>
        <edge id="W_in" samples="562" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="30.27" medianQueueLengthInMeters="12.62" percentileQueueLengthInMeters="24.08"/>
        <edge id="ring_NW" samples="52" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="14.27" medianQueueLengthInMeters="7.61" percentileQueueLengthInMeters="14.18"/>
        <edge id="ring_SE" samples="328" maxQueueLengthInVehicles="4.00" medianQueueLengthInVehicles="3.00" percentileQueueLengthInVehicles="4.00" maxQueueLengthInMeters="29.41" medianQueueLengthInMeters="20.00" percentileQueueLengthInMeters="28.58"/>
        <edge id="ring_WS" samples="94" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="21.91" medianQueueLengthInMeters="12.32" percentileQueueLengthInMeters="21.56"/>
    </interval>
    <interval begin="360.00" end="398.50">
        <edge id=":E_ring_4" samples="3" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="17.48" medianQueueLengthInMeters="17.35" percentileQueueLengthInMeters="17.47"/>
        <edge id="E_in" samples="243" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="13.97" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="13.00"/>
        <edge id="S_in" samples="102" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="58.18" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="57.80"/>
        <edge id="ring_EN" samples="17" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.11" medianQueueLengthInMeters="5.00" percentileQueueLengthInMeters="5.10"/>
        <edge id="ring_SE" samples="58" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="10.98" medianQueueLengthInMeters="5.00" percentileQueueLengthInMeters="10.85"/>
    </interval>
</queue-export>
