<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-17T09:44:53.660021+00:00 by Eclipse SUMO libsumo 1.28.0
<libsumoConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/libsumoConfiguration.xsd">

    <input>
        <net-file value="/tmp/wtcmp/networks/roundabout.net.xml"/>
        <route-files value="/tmp/wtcmp/routes/roundabout.rou.xml,/tmp/mach3-sumo-40n5tgem/roundabout.background.rou.xml"/>
    </input>

    <output>
        <queue-output value="/tmp/wtcmp/evaluation/compare/roundabout/mach3/sumo/seed2.queue.xml"/>
        <queue-output.aggregation value="60"/>
        <queue-output.percentile value="95"/>
        <tripinfo-output value="/tmp/wtcmp/evaluation/compare/roundabout/mach3/sumo/seed2.tripinfo.xml"/>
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
        <device.ssm.file value="/tmp/wtcmp/evaluation/compare/roundabout/mach3/sumo/seed2.ssm.xml"/>
    </ssm_device>

    <random_number>
        <seed value="2"/>
    </random_number>

</libsumoConfiguration>
-->

<queue-export xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/queue_file.xsd">
    <interval begin="0.00" end="60.00">
        <edge id=":E_ring_4" samples="14" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="16.07" medianQueueLengthInMeters="15.94" percentileQueueLengthInMeters="16.03"/>
        <edge id=":S_ring_2" samples="9" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.79" medianQueueLengthInMeters="5.58" percentileQueueLengthInMeters="5.78"/>
        <edge id=":W_ring_2" samples="21" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="14.62" medianQueueLengthInMeters="14.19" percentileQueueLengthInMeters="14.50"/>
        <edge id="E_in" samples="221" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="13.99" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="13.08"/>
        <edge id="N_in" samples="238" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.23" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.10"/>
        <edge id="S_in" samples="409" maxQueueLengthInVehicles="4.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="91.33" medianQueueLengthInMeters="18.94" percentileQueueLengthInMeters="78.20"/>
        <edge id="W_in" samples="105" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="13.92" medianQueueLengthInMeters="12.61" percentileQueueLengthInMeters="13.39"/>
        <edge id="ring_SE" samples="28" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="25.64" medianQueueLengthInMeters="14.44" percentileQueueLengthInMeters="21.73"/>
        <edge id="ring_WS" samples="11" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.10" medianQueueLengthInMeters="5.00" percentileQueueLengthInMeters="5.06"/>
    </interval>
    <interval begin="60.00" end="120.00">
        <edge id=":E_ring_0" samples="10" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="8.21" medianQueueLengthInMeters="8.11" percentileQueueLengthInMeters="8.19"/>
        <edge id=":E_ring_2" samples="16" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="6.88" medianQueueLengthInMeters="6.52" percentileQueueLengthInMeters="6.69"/>
        <edge id=":N_ring_0" samples="12" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.07" medianQueueLengthInMeters="10.71" percentileQueueLengthInMeters="10.93"/>
        <edge id=":N_ring_2" samples="11" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="10.70" medianQueueLengthInMeters="10.35" percentileQueueLengthInMeters="10.68"/>
        <edge id=":N_ring_4" samples="2" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="12.61" medianQueueLengthInMeters="11.98" percentileQueueLengthInMeters="12.55"/>
        <edge id=":S_ring_0" samples="99" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.29" medianQueueLengthInMeters="7.12" percentileQueueLengthInMeters="7.89"/>
        <edge id=":S_ring_2" samples="10" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="7.00" medianQueueLengthInMeters="6.94" percentileQueueLengthInMeters="7.00"/>
        <edge id=":S_ring_4" samples="15" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="17.55" medianQueueLengthInMeters="9.23" percentileQueueLengthInMeters="17.48"/>
        <edge id=":W_ring_2" samples="10" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="17.48" medianQueueLengthInMeters="17.38" percentileQueueLengthInMeters="17.46"/>
        <edge id=":W_ring_4" samples="1" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="7.42" medianQueueLengthInMeters="7.42" percentileQueueLengthInMeters="7.42"/>
        <edge id="E_in" samples="483" maxQueueLengthInVehicles="4.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="38.33" medianQueueLengthInMeters="15.15" percentileQueueLengthInMeters="36.09"/>
        <edge id="N_in" samples="1119" maxQueueLengthInVehicles="5.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="4.00" maxQueueLengthInMeters="50.96" medianQueueLengthInMeters="12.62" percentileQueueLengthInMeters="45.76"/>
        <edge id="S_in" samples="580" maxQueueLengthInVehicles="7.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="6.00" maxQueueLengthInMeters="71.63" medianQueueLengthInMeters="27.81" percentileQueueLengthInMeters="61.60"/>
        <edge id="W_in" samples="315" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="28.92" medianQueueLengthInMeters="9.32" percentileQueueLengthInMeters="26.47"/>
        <edge id="ring_SE" samples="699" maxQueueLengthInVehicles="4.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="4.00" maxQueueLengthInMeters="34.25" medianQueueLengthInMeters="21.84" percentileQueueLengthInMeters="32.77"/>
        <edge id="ring_WS" samples="6" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="16.03" medianQueueLengthInMeters="4.79" percentileQueueLengthInMeters="16.00"/>
    </interval>
    <interval begin="120.00" end="180.00">
        <edge id=":E_ring_4" samples="10" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.61" medianQueueLengthInMeters="20.40" percentileQueueLengthInMeters="20.58"/>
        <edge id=":N_ring_0" samples="29" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.28" medianQueueLengthInMeters="11.01" percentileQueueLengthInMeters="11.25"/>
        <edge id=":N_ring_2" samples="11" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="9.95" medianQueueLengthInMeters="9.75" percentileQueueLengthInMeters="9.93"/>
        <edge id=":N_ring_4" samples="6" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="14.86" medianQueueLengthInMeters="11.48" percentileQueueLengthInMeters="14.83"/>
        <edge id=":S_ring_2" samples="3" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="6.05" medianQueueLengthInMeters="5.79" percentileQueueLengthInMeters="6.03"/>
        <edge id=":S_ring_4" samples="31" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.77" medianQueueLengthInMeters="18.94" percentileQueueLengthInMeters="20.58"/>
        <edge id=":W_ring_0" samples="16" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="8.10" medianQueueLengthInMeters="7.58" percentileQueueLengthInMeters="8.01"/>
        <edge id=":W_ring_2" samples="2" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.75" medianQueueLengthInMeters="20.68" percentileQueueLengthInMeters="20.74"/>
        <edge id=":W_ring_4" samples="1" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.08" medianQueueLengthInMeters="11.08" percentileQueueLengthInMeters="11.08"/>
        <edge id="E_in" samples="299" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="15.48" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="9.28"/>
        <edge id="N_in" samples="499" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="46.89" medianQueueLengthInMeters="15.66" percentileQueueLengthInMeters="35.42"/>
        <edge id="S_in" samples="879" maxQueueLengthInVehicles="11.00" medianQueueLengthInVehicles="5.00" percentileQueueLengthInVehicles="9.00" maxQueueLengthInMeters="109.79" medianQueueLengthInMeters="74.79" percentileQueueLengthInMeters="108.10"/>
        <edge id="W_in" samples="377" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="14.03" medianQueueLengthInMeters="5.18" percentileQueueLengthInMeters="12.82"/>
        <edge id="ring_EN" samples="3" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="23.59" medianQueueLengthInMeters="23.48" percentileQueueLengthInMeters="23.57"/>
        <edge id="ring_NW" samples="30" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="22.20" medianQueueLengthInMeters="8.24" percentileQueueLengthInMeters="22.03"/>
        <edge id="ring_SE" samples="20" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="16.94" medianQueueLengthInMeters="5.14" percentileQueueLengthInMeters="16.82"/>
        <edge id="ring_WS" samples="156" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="26.25" medianQueueLengthInMeters="7.45" percentileQueueLengthInMeters="25.57"/>
    </interval>
    <interval begin="180.00" end="240.00">
        <edge id=":E_ring_4" samples="18" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="18.20" medianQueueLengthInMeters="15.65" percentileQueueLengthInMeters="17.12"/>
        <edge id=":N_ring_0" samples="18" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.08" medianQueueLengthInMeters="10.24" percentileQueueLengthInMeters="11.04"/>
        <edge id=":N_ring_2" samples="10" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="7.37" medianQueueLengthInMeters="7.19" percentileQueueLengthInMeters="7.35"/>
        <edge id=":N_ring_4" samples="6" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="18.31" medianQueueLengthInMeters="18.06" percentileQueueLengthInMeters="18.28"/>
        <edge id=":S_ring_2" samples="3" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="7.00" medianQueueLengthInMeters="6.97" percentileQueueLengthInMeters="7.00"/>
        <edge id=":W_ring_2" samples="26" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="17.41" medianQueueLengthInMeters="14.90" percentileQueueLengthInMeters="16.86"/>
        <edge id="E_in" samples="1039" maxQueueLengthInVehicles="8.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="8.00" maxQueueLengthInMeters="71.22" medianQueueLengthInMeters="13.55" percentileQueueLengthInMeters="67.31"/>
        <edge id="N_in" samples="305" maxQueueLengthInVehicles="4.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="51.04" medianQueueLengthInMeters="24.34" percentileQueueLengthInMeters="49.02"/>
        <edge id="S_in" samples="604" maxQueueLengthInVehicles="4.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="4.00" maxQueueLengthInMeters="107.81" medianQueueLengthInMeters="42.78" percentileQueueLengthInMeters="96.21"/>
        <edge id="W_in" samples="927" maxQueueLengthInVehicles="5.00" medianQueueLengthInVehicles="3.00" percentileQueueLengthInVehicles="4.00" maxQueueLengthInMeters="51.34" medianQueueLengthInMeters="20.10" percentileQueueLengthInMeters="47.13"/>
        <edge id="ring_EN" samples="42" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="9.48" medianQueueLengthInMeters="5.01" percentileQueueLengthInMeters="9.32"/>
        <edge id="ring_SE" samples="252" maxQueueLengthInVehicles="4.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="32.58" medianQueueLengthInMeters="20.19" percentileQueueLengthInMeters="30.42"/>
        <edge id="ring_WS" samples="13" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="14.69" medianQueueLengthInMeters="14.60" percentileQueueLengthInMeters="14.65"/>
    </interval>
    <interval begin="240.00" end="300.00">
        <edge id=":E_ring_0" samples="12" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.23" medianQueueLengthInMeters="11.15" percentileQueueLengthInMeters="11.21"/>
        <edge id=":E_ring_2" samples="11" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="9.31" medianQueueLengthInMeters="6.58" percentileQueueLengthInMeters="8.74"/>
        <edge id=":E_ring_4" samples="47" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.73" medianQueueLengthInMeters="17.70" percentileQueueLengthInMeters="20.23"/>
        <edge id=":N_ring_4" samples="17" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="14.68" medianQueueLengthInMeters="14.52" percentileQueueLengthInMeters="14.62"/>
        <edge id=":S_ring_0" samples="16" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="6.02" medianQueueLengthInMeters="5.28" percentileQueueLengthInMeters="5.69"/>
        <edge id=":S_ring_2" samples="72" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="10.56" medianQueueLengthInMeters="6.88" percentileQueueLengthInMeters="9.27"/>
        <edge id=":S_ring_4" samples="40" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.72" medianQueueLengthInMeters="19.33" percentileQueueLengthInMeters="20.58"/>
        <edge id=":W_ring_4" samples="1" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="7.42" medianQueueLengthInMeters="7.42" percentileQueueLengthInMeters="7.42"/>
        <edge id="E_in" samples="1200" maxQueueLengthInVehicles="9.00" medianQueueLengthInVehicles="6.00" percentileQueueLengthInVehicles="8.00" maxQueueLengthInMeters="91.89" medianQueueLengthInMeters="50.46" percentileQueueLengthInMeters="84.42"/>
        <edge id="N_in" samples="365" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="42.23" medianQueueLengthInMeters="6.03" percentileQueueLengthInMeters="33.04"/>
        <edge id="S_in" samples="1135" maxQueueLengthInVehicles="11.00" medianQueueLengthInVehicles="4.00" percentileQueueLengthInVehicles="10.00" maxQueueLengthInMeters="108.42" medianQueueLengthInMeters="36.55" percentileQueueLengthInMeters="105.15"/>
        <edge id="W_in" samples="131" maxQueueLengthInVehicles="4.00" medianQueueLengthInVehicles="3.00" percentileQueueLengthInVehicles="4.00" maxQueueLengthInMeters="37.80" medianQueueLengthInMeters="32.35" percentileQueueLengthInMeters="37.06"/>
        <edge id="ring_EN" samples="12" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="30.54" medianQueueLengthInMeters="5.00" percentileQueueLengthInMeters="16.56"/>
        <edge id="ring_SE" samples="623" maxQueueLengthInVehicles="4.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="4.00" maxQueueLengthInMeters="34.14" medianQueueLengthInMeters="14.47" percentileQueueLengthInMeters="31.28"/>
        <edge id="ring_WS" samples="67" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.73" medianQueueLengthInMeters="7.38" percentileQueueLengthInMeters="19.54"/>
    </interval>
    <interval begin="300.00" end="360.00">
        <edge id=":E_ring_2" samples="24" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.26" medianQueueLengthInMeters="8.34" percentileQueueLengthInMeters="11.16"/>
        <edge id=":N_ring_0" samples="12" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.08" medianQueueLengthInMeters="9.28" percentileQueueLengthInMeters="11.08"/>
        <edge id=":S_ring_0" samples="2" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="7.42" medianQueueLengthInMeters="7.38" percentileQueueLengthInMeters="7.42"/>
        <edge id=":S_ring_2" samples="22" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="10.17" medianQueueLengthInMeters="6.15" percentileQueueLengthInMeters="10.06"/>
        <edge id=":S_ring_4" samples="34" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.24" medianQueueLengthInMeters="17.35" percentileQueueLengthInMeters="19.03"/>
        <edge id=":W_ring_2" samples="1" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="7.84" medianQueueLengthInMeters="7.84" percentileQueueLengthInMeters="7.84"/>
        <edge id="E_in" samples="318" maxQueueLengthInVehicles="8.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="8.00" maxQueueLengthInMeters="84.08" medianQueueLengthInMeters="57.98" percentileQueueLengthInMeters="81.34"/>
        <edge id="N_in" samples="410" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="14.00" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="12.78"/>
        <edge id="S_in" samples="859" maxQueueLengthInVehicles="12.00" medianQueueLengthInVehicles="5.00" percentileQueueLengthInVehicles="11.00" maxQueueLengthInMeters="109.77" medianQueueLengthInMeters="99.79" percentileQueueLengthInMeters="108.65"/>
        <edge id="W_in" samples="550" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="18.62" medianQueueLengthInMeters="12.60" percentileQueueLengthInMeters="15.89"/>
        <edge id="ring_EN" samples="2" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="30.42" medianQueueLengthInMeters="30.36" percentileQueueLengthInMeters="30.41"/>
        <edge id="ring_NW" samples="6" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.80" medianQueueLengthInMeters="20.53" percentileQueueLengthInMeters="20.77"/>
        <edge id="ring_SE" samples="65" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.54" medianQueueLengthInMeters="5.00" percentileQueueLengthInMeters="11.46"/>
        <edge id="ring_WS" samples="38" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="14.94" medianQueueLengthInMeters="5.00" percentileQueueLengthInMeters="14.73"/>
    </interval>
    <interval begin="360.00" end="395.70">
        <edge id=":E_ring_2" samples="2" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="7.00" medianQueueLengthInMeters="6.40" percentileQueueLengthInMeters="6.94"/>
        <edge id=":E_ring_4" samples="3" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="16.16" medianQueueLengthInMeters="16.03" percentileQueueLengthInMeters="16.14"/>
        <edge id="E_in" samples="352" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="13.99" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="12.84"/>
        <edge id="N_in" samples="58" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.10" medianQueueLengthInMeters="5.08" percentileQueueLengthInMeters="5.10"/>
        <edge id="S_in" samples="82" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="77.76" medianQueueLengthInMeters="13.44" percentileQueueLengthInMeters="68.83"/>
        <edge id="W_in" samples="79" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="13.93" medianQueueLengthInMeters="12.63" percentileQueueLengthInMeters="13.52"/>
        <edge id="ring_EN" samples="10" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.08" medianQueueLengthInMeters="5.00" percentileQueueLengthInMeters="5.05"/>
        <edge id="ring_SE" samples="6" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.14" medianQueueLengthInMeters="5.00" percentileQueueLengthInMeters="5.12"/>
        <edge id="ring_WS" samples="2" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.06" medianQueueLengthInMeters="5.04" percentileQueueLengthInMeters="5.06"/>
    </interval>
</queue-export>
