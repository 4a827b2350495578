<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-17T09:45:11.091397+00:00 by Eclipse SUMO libsumo 1.28.0
<libsumoConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/libsumoConfiguration.xsd">

    <input>
        <net-file value="/tmp/wtcmp/networks/roundabout.net.xml"/>
        <route-files value="/tmp/wtcmp/routes/roundabout.rou.xml,/tmp/mach3-sumo-3kg6wgx9/roundabout.background.rou.xml"/>
    </input>

    <output>
        <queue-output value="/tmp/wtcmp/evaluation/compare/roundabout/mach3/sumo/seed4.queue.xml"/>
        <queue-output.aggregation value="60"/>
        <queue-output.percentile value="95"/>
        <tripinfo-output value="/tmp/wtcmp/evaluation/compare/roundabout/mach3/sumo/seed4.tripinfo.xml"/>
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
        <device.ssm.file value="/tmp/wtcmp/evaluation/compare/roundabout/mach3/sumo/seed4.ssm.xml"/>
    </ssm_device>

    <random_number>
        <seed value="4"/>
    </random_number>

</libsumoConfiguration>
-->

<queue-export xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/queue_file.xsd">
    <interval begin="0.00" end="60.00">
        <edge id=":W_ring_2" samples="2" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="14.54" medianQueueLengthInMeters="14.48" percentileQueueLengthInMeters="14.54"/>
        <edge id="E_in" samples="188" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="10.14" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="6.52"/>
        <edge id="N_in" samples="128" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="13.93" medianQueueLengthInMeters="5.29" percentileQueueLengthInMeters="13.41"/>
        <edge id="S_in" samples="93" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="8.05" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="7.83"/>
        <edge id="W_in" samples="176" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="21.05" medianQueueLengthInMeters="12.60" percentileQueueLengthInMeters="14.72"/>
    </interval>
    <interval begin="60.00" end="120.00">
        <edge id=":E_ring_4" samples="9" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="16.82" medianQueueLengthInMeters="16.72" percentileQueueLengthInMeters="16.79"/>
        <edge id=":N_ring_2" samples="1" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="6.87" medianQueueLengthInMeters="6.87" percentileQueueLengthInMeters="6.87"/>
        <edge id=":N_ring_4" samples="12" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="17.16" medianQueueLengthInMeters="16.99" percentileQueueLengthInMeters="17.12"/>
        <edge id=":W_ring_2" samples="21" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="18.49" medianQueueLengthInMeters="16.14" percentileQueueLengthInMeters="18.35"/>
        <edge id=":W_ring_4" samples="23" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="10.97" medianQueueLengthInMeters="9.90" percentileQueueLengthInMeters="10.87"/>
        <edge id="E_in" samples="293" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="20.38" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="18.00"/>
        <edge id="N_in" samples="365" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="33.52" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="24.81"/>
        <edge id="S_in" samples="54" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.20" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.10"/>
        <edge id="W_in" samples="813" maxQueueLengthInVehicles="4.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="46.65" medianQueueLengthInMeters="5.16" percentileQueueLengthInMeters="26.41"/>
        <edge id="ring_EN" samples="4" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="14.70" medianQueueLengthInMeters="5.04" percentileQueueLengthInMeters="13.26"/>
        <edge id="ring_NW" samples="64" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="21.55" medianQueueLengthInMeters="14.60" percentileQueueLengthInMeters="21.43"/>
        <edge id="ring_WS" samples="11" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.05" medianQueueLengthInMeters="18.75" percentileQueueLengthInMeters="19.01"/>
    </interval>
    <interval begin="120.00" end="180.00">
        <edge id=":E_ring_0" samples="35" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.03" medianQueueLengthInMeters="9.99" percentileQueueLengthInMeters="10.67"/>
        <edge id=":E_ring_4" samples="23" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="17.36" medianQueueLengthInMeters="15.64" percentileQueueLengthInMeters="17.21"/>
        <edge id=":N_ring_0" samples="8" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="6.73" medianQueueLengthInMeters="6.45" percentileQueueLengthInMeters="6.70"/>
        <edge id=":N_ring_4" samples="13" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="16.55" medianQueueLengthInMeters="15.92" percentileQueueLengthInMeters="16.55"/>
        <edge id=":S_ring_2" samples="5" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="7.73" medianQueueLengthInMeters="7.56" percentileQueueLengthInMeters="7.72"/>
        <edge id=":W_ring_0" samples="19" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="8.18" medianQueueLengthInMeters="7.09" percentileQueueLengthInMeters="8.09"/>
        <edge id=":W_ring_2" samples="23" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="18.03" medianQueueLengthInMeters="17.10" percentileQueueLengthInMeters="17.90"/>
        <edge id="E_in" samples="499" maxQueueLengthInVehicles="7.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="6.00" maxQueueLengthInMeters="81.87" medianQueueLengthInMeters="6.66" percentileQueueLengthInMeters="71.09"/>
        <edge id="N_in" samples="456" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="28.82" medianQueueLengthInMeters="12.60" percentileQueueLengthInMeters="19.71"/>
        <edge id="S_in" samples="101" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="21.50" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="21.19"/>
        <edge id="W_in" samples="1123" maxQueueLengthInVehicles="7.00" medianQueueLengthInVehicles="3.00" percentileQueueLengthInVehicles="5.00" maxQueueLengthInMeters="80.20" medianQueueLengthInMeters="28.07" percentileQueueLengthInMeters="67.76"/>
        <edge id="ring_NW" samples="562" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="26.42" medianQueueLengthInMeters="5.03" percentileQueueLengthInMeters="21.95"/>
        <edge id="ring_WS" samples="4" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.99" medianQueueLengthInMeters="20.81" percentileQueueLengthInMeters="20.97"/>
    </interval>
    <interval begin="180.00" end="240.00">
        <edge id=":E_ring_2" samples="5" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="4.95" medianQueueLengthInMeters="4.79" percentileQueueLengthInMeters="4.93"/>
        <edge id=":E_ring_4" samples="2" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="17.97" medianQueueLengthInMeters="17.91" percentileQueueLengthInMeters="17.97"/>
        <edge id=":N_ring_0" samples="52" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="13.07" medianQueueLengthInMeters="11.28" percentileQueueLengthInMeters="12.74"/>
        <edge id=":N_ring_2" samples="14" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.81" medianQueueLengthInMeters="10.68" percentileQueueLengthInMeters="11.73"/>
        <edge id=":N_ring_4" samples="49" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.71" medianQueueLengthInMeters="18.01" percentileQueueLengthInMeters="20.28"/>
        <edge id=":W_ring_0" samples="27" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="8.15" medianQueueLengthInMeters="6.07" percentileQueueLengthInMeters="8.00"/>
        <edge id=":W_ring_4" samples="36" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.28" medianQueueLengthInMeters="9.52" percentileQueueLengthInMeters="10.86"/>
        <edge id="E_in" samples="850" maxQueueLengthInVehicles="11.00" medianQueueLengthInVehicles="5.00" percentileQueueLengthInVehicles="10.00" maxQueueLengthInMeters="109.30" medianQueueLengthInMeters="84.94" percentileQueueLengthInMeters="107.97"/>
        <edge id="N_in" samples="794" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="23.26" medianQueueLengthInMeters="12.60" percentileQueueLengthInMeters="15.67"/>
        <edge id="S_in" samples="140" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="14.06" medianQueueLengthInMeters="12.60" percentileQueueLengthInMeters="13.35"/>
        <edge id="W_in" samples="1008" maxQueueLengthInVehicles="8.00" medianQueueLengthInVehicles="3.00" percentileQueueLengthInVehicles="7.00" maxQueueLengthInMeters="105.00" medianQueueLengthInMeters="57.98" percentileQueueLengthInMeters="83.72"/>
        <edge id="ring_EN" samples="18" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="30.73" medianQueueLengthInMeters="6.53" percentileQueueLengthInMeters="30.64"/>
        <edge id="ring_NW" samples="613" maxQueueLengthInVehicles="4.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="4.00" maxQueueLengthInMeters="33.22" medianQueueLengthInMeters="19.78" percentileQueueLengthInMeters="29.21"/>
        <edge id="ring_SE" samples="9" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="7.25" medianQueueLengthInMeters="6.83" percentileQueueLengthInMeters="7.20"/>
        <edge id="ring_WS" samples="44" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.07" medianQueueLengthInMeters="5.00" percentileQueueLengthInMeters="5.00"/>
    </interval>
    <interval begin="240.00" end="300.00">
        <edge id=":E_ring_0" samples="8" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.02" medianQueueLengthInMeters="5.74" percentileQueueLengthInMeters="9.27"/>
        <edge id=":N_ring_0" samples="16" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.00" medianQueueLengthInMeters="10.08" percentileQueueLengthInMeters="10.47"/>
        <edge id=":N_ring_2" samples="24" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.13" medianQueueLengthInMeters="10.15" percentileQueueLengthInMeters="11.03"/>
        <edge id=":N_ring_4" samples="15" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="18.95" medianQueueLengthInMeters="18.61" percentileQueueLengthInMeters="18.93"/>
        <edge id=":S_ring_2" samples="17" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="9.74" medianQueueLengthInMeters="9.43" percentileQueueLengthInMeters="9.68"/>
        <edge id=":W_ring_0" samples="7" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="10.64" medianQueueLengthInMeters="6.89" percentileQueueLengthInMeters="10.26"/>
        <edge id=":W_ring_2" samples="37" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.53" medianQueueLengthInMeters="18.80" percentileQueueLengthInMeters="20.43"/>
        <edge id="E_in" samples="463" maxQueueLengthInVehicles="6.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="4.00" maxQueueLengthInMeters="109.28" medianQueueLengthInMeters="56.23" percentileQueueLengthInMeters="99.76"/>
        <edge id="N_in" samples="763" maxQueueLengthInVehicles="5.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="4.00" maxQueueLengthInMeters="43.17" medianQueueLengthInMeters="12.68" percentileQueueLengthInMeters="33.34"/>
        <edge id="S_in" samples="150" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="12.60" medianQueueLengthInMeters="5.16" percentileQueueLengthInMeters="12.60"/>
        <edge id="W_in" samples="1125" maxQueueLengthInVehicles="9.00" medianQueueLengthInVehicles="3.00" percentileQueueLengthInVehicles="8.00" maxQueueLengthInMeters="109.19" medianQueueLengthInMeters="64.33" percentileQueueLengthInMeters="104.81"/>
        <edge id="ring_EN" samples="285" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="30.16" medianQueueLengthInMeters="13.01" percentileQueueLengthInMeters="22.07"/>
        <edge id="ring_NW" samples="61" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="33.70" medianQueueLengthInMeters="6.64" percentileQueueLengthInMeters="28.83"/>
        <edge id="ring_WS" samples="189" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="21.52" medianQueueLengthInMeters="5.00" percentileQueueLengthInMeters="20.68"/>
    </interval>
    <interval begin="300.00" end="360.00">
        <edge id=":E_ring_0" samples="1" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.05" medianQueueLengthInMeters="11.05" percentileQueueLengthInMeters="11.05"/>
        <edge id=":E_ring_2" samples="10" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="10.26" medianQueueLengthInMeters="9.86" percentileQueueLengthInMeters="10.22"/>
        <edge id=":E_ring_4" samples="7" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.06" medianQueueLengthInMeters="19.73" percentileQueueLengthInMeters="20.03"/>
        <edge id=":N_ring_0" samples="4" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.29" medianQueueLengthInMeters="11.14" percentileQueueLengthInMeters="11.27"/>
        <edge id=":N_ring_2" samples="7" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="6.04" medianQueueLengthInMeters="5.87" percentileQueueLengthInMeters="6.02"/>
        <edge id=":N_ring_4" samples="8" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.53" medianQueueLengthInMeters="17.23" percentileQueueLengthInMeters="20.49"/>
        <edge id=":S_ring_4" samples="17" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.67" medianQueueLengthInMeters="19.67" percentileQueueLengthInMeters="20.57"/>
        <edge id=":W_ring_0" samples="6" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="8.20" medianQueueLengthInMeters="8.14" percentileQueueLengthInMeters="8.19"/>
        <edge id="E_in" samples="939" maxQueueLengthInVehicles="5.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="5.00" maxQueueLengthInMeters="75.62" medianQueueLengthInMeters="18.69" percentileQueueLengthInMeters="54.09"/>
        <edge id="N_in" samples="1004" maxQueueLengthInVehicles="7.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="7.00" maxQueueLengthInMeters="63.60" medianQueueLengthInMeters="33.19" percentileQueueLengthInMeters="57.55"/>
        <edge id="S_in" samples="391" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="13.99" medianQueueLengthInMeters="12.60" percentileQueueLengthInMeters="12.79"/>
        <edge id="W_in" samples="853" maxQueueLengthInVehicles="7.00" medianQueueLengthInVehicles="3.00" percentileQueueLengthInVehicles="6.00" maxQueueLengthInMeters="108.85" medianQueueLengthInMeters="54.15" percentileQueueLengthInMeters="104.32"/>
        <edge id="ring_EN" samples="286" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="33.10" medianQueueLengthInMeters="6.16" percentileQueueLengthInMeters="22.15"/>
        <edge id="ring_NW" samples="8" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.31" medianQueueLengthInMeters="5.15" percentileQueueLengthInMeters="5.29"/>
        <edge id="ring_SE" samples="4" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="14.72" medianQueueLengthInMeters="6.90" percentileQueueLengthInMeters="13.55"/>
        <edge id="ring_WS" samples="19" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="31.05" medianQueueLengthInMeters="17.76" percentileQueueLengthInMeters="30.98"/>
    </interval>
    <interval begin="360.00" end="398.90">
        <edge id=":N_ring_0" samples="3" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.22" medianQueueLengthInMeters="11.09" percentileQueueLengthInMeters="11.21"/>
        <edge id=":W_ring_0" samples="10" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.45" medianQueueLengthInMeters="10.95" percentileQueueLengthInMeters="11.39"/>
        <edge id=":W_ring_2" samples="29" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="17.29" medianQueueLengthInMeters="15.25" percentileQueueLengthInMeters="17.25"/>
        <edge id=":W_ring_4" samples="4" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.08" medianQueueLengthInMeters="10.99" percentileQueueLengthInMeters="11.07"/>
        <edge id="N_in" samples="229" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="15.10" medianQueueLengthInMeters="10.95" percentileQueueLengthInMeters="13.91"/>
        <edge id="S_in" samples="76" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="13.92" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="13.52"/>
        <edge id="W_in" samples="579" maxQueueLengthInVehicles="5.00" medianQueueLengthInVehicles="3.00" percentileQueueLengthInVehicles="4.10" maxQueueLengthInMeters="47.95" medianQueueLengthInMeters="27.58" percentileQueueLengthInMeters="45.21"/>
        <edge id="ring_NW" samples="41" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="14.20" medianQueueLengthInMeters="13.97" percentileQueueLengthInMeters="14.12"/>
    </interval>
</queue-export>
