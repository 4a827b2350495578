<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-17T09:44:35.964281+00:00 by Eclipse SUMO libsumo 1.28.0
<libsumoConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/libsumoConfiguration.xsd">

    <input>
        <net-file value="/tmp/wtcmp/networks/roundabout.net.xml"/>
        <route-files value="/tmp/wtcmp/routes/roundabout.rou.xml,/tmp/mach3-sumo-3kg6wgx9/roundabout.background.rou.xml"/>
    </input>

    <output>
        <queue-output value="/tmp/wtcmp/evaluation/compare/roundabout/mach3/sumo/seed0.queue.xml"/>
        <queue-output.aggregation value="60"/>
        <queue-output.percentile value="95"/>
        <tripinfo-output value="/tmp/wtcmp/evaluation/compare/roundabout/mach3/sumo/seed0.tripinfo.xml"/>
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
        <device.ssm.file value="/tmp/wtcmp/evaluation/compare/roundabout/mach3/sumo/seed0.ssm.xml"/>
    </ssm_device>

    <random_number>
        <seed value="0"/>
    </random_number>

</libsumoConfiguration>
-->

<queue-export xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/queue_file.xsd">
    <interval begin="0.00" end="60.00">
        <edge id=":E_ring_0" samples="8" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="7.75" medianQueueLengthInMeters="7.60" percentileQueueLengthInMeters="7.74"/>
        <edge id=":N_ring_0" samples="4" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="10.60" medianQueueLengthInMeters="9.84" percentileQueueLengthInMeters="10.50"/>
        <edge id=":N_ring_4" samples="22" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.02" medianQueueLengthInMeters="15.33" percentileQueueLengthInMeters="18.95"/>
        <edge id=":S_ring_0" samples="1" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="10.94" medianQueueLengthInMeters="10.94" percentileQueueLengthInMeters="10.94"/>
        <edge id=":W_ring_4" samples="11" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.28" medianQueueLengthInMeters="11.13" percentileQueueLengthInMeters="11.24"/>
        <edge id="E_in" samples="166" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="45.97" medianQueueLengthInMeters="15.78" percentileQueueLengthInMeters="34.29"/>
        <edge id="N_in" samples="311" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="33.10" medianQueueLengthInMeters="13.30" percentileQueueLengthInMeters="26.44"/>
        <edge id="S_in" samples="63" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="33.04" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="22.82"/>
        <edge id="ring_EN" samples="32" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="31.84" medianQueueLengthInMeters="24.31" percentileQueueLengthInMeters="31.76"/>
    </interval>
    <interval begin="60.00" end="120.00">
        <edge id=":E_ring_4" samples="4" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.31" medianQueueLengthInMeters="20.14" percentileQueueLengthInMeters="20.30"/>
        <edge id=":N_ring_2" samples="12" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.12" medianQueueLengthInMeters="10.70" percentileQueueLengthInMeters="11.07"/>
        <edge id=":S_ring_0" samples="21" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.27" medianQueueLengthInMeters="10.91" percentileQueueLengthInMeters="11.17"/>
        <edge id=":S_ring_4" samples="50" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="14.84" medianQueueLengthInMeters="12.99" percentileQueueLengthInMeters="14.63"/>
        <edge id=":W_ring_0" samples="7" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="7.68" medianQueueLengthInMeters="7.38" percentileQueueLengthInMeters="7.65"/>
        <edge id="E_in" samples="13" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.18" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.14"/>
        <edge id="N_in" samples="897" maxQueueLengthInVehicles="8.00" medianQueueLengthInVehicles="3.00" percentileQueueLengthInVehicles="7.00" maxQueueLengthInMeters="86.11" medianQueueLengthInMeters="27.89" percentileQueueLengthInMeters="79.00"/>
        <edge id="S_in" samples="357" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="13.91" medianQueueLengthInMeters="12.58" percentileQueueLengthInMeters="12.81"/>
        <edge id="W_in" samples="71" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="14.63" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.13"/>
        <edge id="ring_EN" samples="615" maxQueueLengthInVehicles="4.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="4.00" maxQueueLengthInMeters="29.10" medianQueueLengthInMeters="20.32" percentileQueueLengthInMeters="27.60"/>
        <edge id="ring_NW" samples="9" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="8.92" medianQueueLengthInMeters="8.68" percentileQueueLengthInMeters="8.89"/>
        <edge id="ring_SE" samples="28" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="22.71" medianQueueLengthInMeters="5.00" percentileQueueLengthInMeters="22.59"/>
        <edge id="ring_WS" samples="5" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.06" medianQueueLengthInMeters="5.00" percentileQueueLengthInMeters="5.05"/>
    </interval>
    <interval begin="120.00" end="180.00">
        <edge id=":N_ring_0" samples="1" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.90" medianQueueLengthInMeters="5.90" percentileQueueLengthInMeters="5.90"/>
        <edge id=":S_ring_2" samples="1" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="7.00" medianQueueLengthInMeters="7.00" percentileQueueLengthInMeters="7.00"/>
        <edge id=":S_ring_4" samples="39" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="18.87" medianQueueLengthInMeters="17.02" percentileQueueLengthInMeters="18.67"/>
        <edge id=":W_ring_0" samples="21" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="9.95" medianQueueLengthInMeters="6.11" percentileQueueLengthInMeters="9.84"/>
        <edge id=":W_ring_2" samples="42" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="18.37" medianQueueLengthInMeters="16.81" percentileQueueLengthInMeters="18.19"/>
        <edge id="E_in" samples="362" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="18.18" medianQueueLengthInMeters="12.60" percentileQueueLengthInMeters="13.40"/>
        <edge id="N_in" samples="301" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="67.99" medianQueueLengthInMeters="27.05" percentileQueueLengthInMeters="55.14"/>
        <edge id="S_in" samples="325" maxQueueLengthInVehicles="4.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="54.04" medianQueueLengthInMeters="12.59" percentileQueueLengthInMeters="46.60"/>
        <edge id="W_in" samples="868" maxQueueLengthInVehicles="5.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="4.00" maxQueueLengthInMeters="47.65" medianQueueLengthInMeters="12.68" percentileQueueLengthInMeters="43.54"/>
        <edge id="ring_NW" samples="135" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="31.92" medianQueueLengthInMeters="12.62" percentileQueueLengthInMeters="30.83"/>
        <edge id="ring_SE" samples="11" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="25.45" medianQueueLengthInMeters="25.20" percentileQueueLengthInMeters="25.42"/>
        <edge id="ring_WS" samples="40" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="8.16" medianQueueLengthInMeters="5.19" percentileQueueLengthInMeters="7.99"/>
    </interval>
    <interval begin="180.00" end="240.00">
        <edge id=":E_ring_0" samples="60" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.30" medianQueueLengthInMeters="10.74" percentileQueueLengthInMeters="11.16"/>
        <edge id=":E_ring_2" samples="6" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="8.59" medianQueueLengthInMeters="8.26" percentileQueueLengthInMeters="8.56"/>
        <edge id=":E_ring_4" samples="19" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.25" medianQueueLengthInMeters="19.78" percentileQueueLengthInMeters="20.21"/>
        <edge id=":N_ring_2" samples="26" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.26" medianQueueLengthInMeters="9.90" percentileQueueLengthInMeters="11.17"/>
        <edge id=":N_ring_4" samples="3" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.72" medianQueueLengthInMeters="20.62" percentileQueueLengthInMeters="20.71"/>
        <edge id=":S_ring_0" samples="12" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="10.73" medianQueueLengthInMeters="10.64" percentileQueueLengthInMeters="10.70"/>
        <edge id=":S_ring_2" samples="30" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.62" medianQueueLengthInMeters="7.28" percentileQueueLengthInMeters="11.44"/>
        <edge id=":S_ring_4" samples="28" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.67" medianQueueLengthInMeters="15.58" percentileQueueLengthInMeters="18.62"/>
        <edge id=":W_ring_2" samples="39" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.44" medianQueueLengthInMeters="17.39" percentileQueueLengthInMeters="20.26"/>
        <edge id=":W_ring_4" samples="11" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="9.62" medianQueueLengthInMeters="9.41" percentileQueueLengthInMeters="9.58"/>
        <edge id="E_in" samples="893" maxQueueLengthInVehicles="6.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="5.00" maxQueueLengthInMeters="68.23" medianQueueLengthInMeters="13.96" percentileQueueLengthInMeters="58.69"/>
        <edge id="N_in" samples="427" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="19.96" medianQueueLengthInMeters="12.60" percentileQueueLengthInMeters="16.04"/>
        <edge id="S_in" samples="926" maxQueueLengthInVehicles="5.00" medianQueueLengthInVehicles="3.00" percentileQueueLengthInVehicles="4.00" maxQueueLengthInMeters="67.31" medianQueueLengthInMeters="20.78" percentileQueueLengthInMeters="47.05"/>
        <edge id="W_in" samples="284" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="29.34" medianQueueLengthInMeters="7.11" percentileQueueLengthInMeters="15.84"/>
        <edge id="ring_EN" samples="57" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.20" maxQueueLengthInMeters="23.42" medianQueueLengthInMeters="8.56" percentileQueueLengthInMeters="23.12"/>
        <edge id="ring_SE" samples="41" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="23.27" medianQueueLengthInMeters="14.34" percentileQueueLengthInMeters="23.00"/>
        <edge id="ring_WS" samples="324" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="33.50" medianQueueLengthInMeters="6.19" percentileQueueLengthInMeters="16.80"/>
    </interval>
    <interval begin="240.00" end="300.00">
        <edge id=":E_ring_0" samples="14" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.26" medianQueueLengthInMeters="10.97" percentileQueueLengthInMeters="11.20"/>
        <edge id=":E_ring_2" samples="16" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="7.87" medianQueueLengthInMeters="6.74" percentileQueueLengthInMeters="7.86"/>
        <edge id=":N_ring_0" samples="12" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="10.94" medianQueueLengthInMeters="10.81" percentileQueueLengthInMeters="10.93"/>
        <edge id=":N_ring_2" samples="33" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.27" medianQueueLengthInMeters="10.26" percentileQueueLengthInMeters="11.20"/>
        <edge id=":N_ring_4" samples="61" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.09" medianQueueLengthInMeters="17.23" percentileQueueLengthInMeters="19.97"/>
        <edge id=":S_ring_0" samples="19" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.08" medianQueueLengthInMeters="10.65" percentileQueueLengthInMeters="11.08"/>
        <edge id=":S_ring_2" samples="6" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="6.21" medianQueueLengthInMeters="5.96" percentileQueueLengthInMeters="6.19"/>
        <edge id=":S_ring_4" samples="33" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="18.30" medianQueueLengthInMeters="17.55" percentileQueueLengthInMeters="18.18"/>
        <edge id=":W_ring_0" samples="8" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="6.04" medianQueueLengthInMeters="5.81" percentileQueueLengthInMeters="6.01"/>
        <edge id="E_in" samples="727" maxQueueLengthInVehicles="6.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="5.00" maxQueueLengthInMeters="86.05" medianQueueLengthInMeters="49.75" percentileQueueLengthInMeters="82.09"/>
        <edge id="N_in" samples="990" maxQueueLengthInVehicles="6.00" medianQueueLengthInVehicles="3.00" percentileQueueLengthInVehicles="4.00" maxQueueLengthInMeters="44.19" medianQueueLengthInMeters="26.05" percentileQueueLengthInMeters="33.43"/>
        <edge id="S_in" samples="860" maxQueueLengthInVehicles="10.00" medianQueueLengthInVehicles="3.00" percentileQueueLengthInVehicles="8.00" maxQueueLengthInMeters="109.30" medianQueueLengthInMeters="75.95" percentileQueueLengthInMeters="105.58"/>
        <edge id="W_in" samples="422" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="28.49" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="25.34"/>
        <edge id="ring_EN" samples="35" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="23.48" medianQueueLengthInMeters="14.60" percentileQueueLengthInMeters="23.29"/>
        <edge id="ring_NW" samples="61" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="21.14" medianQueueLengthInMeters="14.60" percentileQueueLengthInMeters="20.82"/>
        <edge id="ring_SE" samples="3" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.08" medianQueueLengthInMeters="5.02" percentileQueueLengthInMeters="5.08"/>
        <edge id="ring_WS" samples="434" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="33.29" medianQueueLengthInMeters="16.97" percentileQueueLengthInMeters="22.55"/>
    </interval>
    <interval begin="300.00" end="360.00">
        <edge id=":E_ring_0" samples="3" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.20" medianQueueLengthInMeters="11.08" percentileQueueLengthInMeters="11.19"/>
        <edge id=":E_ring_2" samples="36" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.75" medianQueueLengthInMeters="7.75" percentileQueueLengthInMeters="11.53"/>
        <edge id=":E_ring_4" samples="18" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="18.05" medianQueueLengthInMeters="15.47" percentileQueueLengthInMeters="17.94"/>
        <edge id=":N_ring_0" samples="3" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.24" medianQueueLengthInMeters="11.11" percentileQueueLengthInMeters="11.22"/>
        <edge id=":N_ring_2" samples="4" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.20" medianQueueLengthInMeters="8.21" percentileQueueLengthInMeters="11.11"/>
        <edge id=":N_ring_4" samples="19" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.70" medianQueueLengthInMeters="19.03" percentileQueueLengthInMeters="20.61"/>
        <edge id=":S_ring_2" samples="23" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="9.29" medianQueueLengthInMeters="5.91" percentileQueueLengthInMeters="8.01"/>
        <edge id=":S_ring_4" samples="14" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="18.75" medianQueueLengthInMeters="17.82" percentileQueueLengthInMeters="18.68"/>
        <edge id=":W_ring_0" samples="4" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.95" medianQueueLengthInMeters="5.81" percentileQueueLengthInMeters="5.93"/>
        <edge id="E_in" samples="1122" maxQueueLengthInVehicles="5.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="5.00" maxQueueLengthInMeters="58.28" medianQueueLengthInMeters="21.84" percentileQueueLengthInMeters="50.97"/>
        <edge id="N_in" samples="957" maxQueueLengthInVehicles="7.00" medianQueueLengthInVehicles="5.00" percentileQueueLengthInVehicles="7.00" maxQueueLengthInMeters="51.83" medianQueueLengthInMeters="35.11" percentileQueueLengthInMeters="50.13"/>
        <edge id="S_in" samples="721" maxQueueLengthInVehicles="9.00" medianQueueLengthInVehicles="3.00" percentileQueueLengthInVehicles="8.00" maxQueueLengthInMeters="109.22" medianQueueLengthInMeters="75.90" percentileQueueLengthInMeters="105.34"/>
        <edge id="W_in" samples="184" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="23.52" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="15.92"/>
        <edge id="ring_EN" samples="384" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="31.53" medianQueueLengthInMeters="5.41" percentileQueueLengthInMeters="21.53"/>
        <edge id="ring_SE" samples="198" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="13.89" medianQueueLengthInMeters="8.80" percentileQueueLengthInMeters="13.37"/>
        <edge id="ring_WS" samples="5" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.54" medianQueueLengthInMeters="5.33" percentileQueueLengthInMeters="5.52"/>
    </interval>
    <interval begin="360.00" end="399.30">
        <edge id=":E_ring_4" samples="8" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.10" medianQueueLengthInMeters="18.87" percentileQueueLengthInMeters="19.07"/>
        <edge id=":S_ring_4" samples="155" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="16.98" medianQueueLengthInMeters="7.99" percentileQueueLengthInMeters="16.22"/>
        <edge id="E_in" samples="664" maxQueueLengthInVehicles="4.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="4.00" maxQueueLengthInMeters="29.07" medianQueueLengthInMeters="13.55" percentileQueueLengthInMeters="27.64"/>
        <edge id="N_in" samples="114" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="29.56" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="28.67"/>
        <edge id="S_in" samples="138" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="10.10" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.10"/>
        <edge id="W_in" samples="111" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.24" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.10"/>
        <edge id="ring_SE" samples="393" maxQueueLengthInVehicles="4.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="32.25" medianQueueLengthInMeters="21.52" percentileQueueLengthInMeters="31.86"/>
    </interval>
</queue-export>
