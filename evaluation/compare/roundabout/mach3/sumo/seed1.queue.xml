<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-17T09:44:35.990273+00:00 by Eclipse SUMO libsumo 1.28.0
<libsumoConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/libsumoConfiguration.xsd">

    <input>
        <net-file value="/tmp/wtcmp/networks/roundabout.net.xml"/>
        <route-files value="/tmp/wtcmp/routes/roundabout.rou.xml,/tmp/mach3-sumo-40n5tgem/roundabout.background.rou.xml"/>
    </input>

    <output>
        <queue-output value="/tmp/wtcmp/evaluation/compare/roundabout/mach3/sumo/seed1.queue.xml"/>
        <queue-output.aggregation value="60"/>
        <queue-output.percentile value="95"/>
        <tripinfo-output value="/tmp/wtcmp/evaluation/compare/roundabout/mach3/sumo/seed1.tripinfo.xml"/>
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
        <device.ssm.file value="/tmp/wtcmp/evaluation/compare/roundabout/mach3/sumo/seed1.ssm.xml"/>
    </ssm_device>

    <random_number>
        <seed value="1"/>
    </random_number>

</libsumoConfiguration>
-->

<queue-export xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/queue_file.xsd">
    <interval begin="0.00" end="60.00">
        <edge id="E_in" samples="120" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="14.03" medianQueueLengthInMeters="12.60" percentileQueueLengthInMeters="13.40"/>
        <edge id="N_in" samples="42" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.20" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.10"/>
        <edge id="S_in" samples="214" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="19.72" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="16.60"/>
        <edge id="W_in" samples="137" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="31.87" medianQueueLengthInMeters="12.80" percentileQueueLengthInMeters="31.43"/>
    </interval>
    <interval begin="60.00" end="120.00">
        <edge id=":E_ring_0" samples="5" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.23" medianQueueLengthInMeters="11.04" percentileQueueLengthInMeters="11.20"/>
        <edge id=":E_ring_4" samples="8" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.08" medianQueueLengthInMeters="19.00" percentileQueueLengthInMeters="19.07"/>
        <edge id=":N_ring_0" samples="7" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="9.90" medianQueueLengthInMeters="9.73" percentileQueueLengthInMeters="9.89"/>
        <edge id=":S_ring_2" samples="1" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="10.66" medianQueueLengthInMeters="10.66" percentileQueueLengthInMeters="10.66"/>
        <edge id="E_in" samples="998" maxQueueLengthInVehicles="5.00" medianQueueLengthInVehicles="3.00" percentileQueueLengthInVehicles="4.00" maxQueueLengthInMeters="58.89" medianQueueLengthInMeters="27.55" percentileQueueLengthInMeters="52.77"/>
        <edge id="N_in" samples="6" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.19" medianQueueLengthInMeters="5.12" percentileQueueLengthInMeters="5.19"/>
        <edge id="S_in" samples="281" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="30.48" medianQueueLengthInMeters="6.18" percentileQueueLengthInMeters="22.35"/>
        <edge id="W_in" samples="88" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="23.20" medianQueueLengthInMeters="12.75" percentileQueueLengthInMeters="22.31"/>
        <edge id="ring_SE" samples="90" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="13.97" medianQueueLengthInMeters="11.72" percentileQueueLengthInMeters="13.49"/>
    </interval>
    <interval begin="120.00" end="180.00">
        <edge id=":E_ring_0" samples="25" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.26" medianQueueLengthInMeters="10.64" percentileQueueLengthInMeters="11.17"/>
        <edge id=":E_ring_2" samples="42" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.28" medianQueueLengthInMeters="9.33" percentileQueueLengthInMeters="11.15"/>
        <edge id=":E_ring_4" samples="83" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.71" medianQueueLengthInMeters="18.68" percentileQueueLengthInMeters="20.21"/>
        <edge id=":N_ring_2" samples="22" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="10.13" medianQueueLengthInMeters="9.47" percentileQueueLengthInMeters="10.07"/>
        <edge id=":S_ring_2" samples="5" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="8.11" medianQueueLengthInMeters="6.58" percentileQueueLengthInMeters="7.82"/>
        <edge id=":S_ring_4" samples="29" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.53" medianQueueLengthInMeters="19.04" percentileQueueLengthInMeters="20.40"/>
        <edge id="E_in" samples="1180" maxQueueLengthInVehicles="9.00" medianQueueLengthInVehicles="6.00" percentileQueueLengthInVehicles="8.00" maxQueueLengthInMeters="93.62" medianQueueLengthInMeters="51.26" percentileQueueLengthInMeters="75.48"/>
        <edge id="N_in" samples="825" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="21.65" medianQueueLengthInMeters="12.58" percentileQueueLengthInMeters="20.30"/>
        <edge id="S_in" samples="569" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="18.42" medianQueueLengthInMeters="12.60" percentileQueueLengthInMeters="16.23"/>
        <edge id="W_in" samples="156" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="14.59" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="13.98"/>
        <edge id="ring_EN" samples="12" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="24.57" medianQueueLengthInMeters="24.18" percentileQueueLengthInMeters="24.50"/>
        <edge id="ring_SE" samples="81" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="12.69" medianQueueLengthInMeters="8.04" percentileQueueLengthInMeters="12.51"/>
        <edge id="ring_WS" samples="5" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="12.83" medianQueueLengthInMeters="5.01" percentileQueueLengthInMeters="11.27"/>
    </interval>
    <interval begin="180.00" end="240.00">
        <edge id=":E_ring_2" samples="67" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="10.66" medianQueueLengthInMeters="7.94" percentileQueueLengthInMeters="10.46"/>
        <edge id=":E_ring_4" samples="20" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="17.38" medianQueueLengthInMeters="16.49" percentileQueueLengthInMeters="17.25"/>
        <edge id=":N_ring_4" samples="46" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.36" medianQueueLengthInMeters="16.88" percentileQueueLengthInMeters="19.16"/>
        <edge id=":S_ring_2" samples="4" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.91" medianQueueLengthInMeters="5.81" percentileQueueLengthInMeters="5.90"/>
        <edge id=":S_ring_4" samples="2" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="17.05" medianQueueLengthInMeters="16.99" percentileQueueLengthInMeters="17.05"/>
        <edge id=":W_ring_4" samples="1" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.08" medianQueueLengthInMeters="11.08" percentileQueueLengthInMeters="11.08"/>
        <edge id="E_in" samples="933" maxQueueLengthInVehicles="9.00" medianQueueLengthInVehicles="3.00" percentileQueueLengthInVehicles="7.00" maxQueueLengthInMeters="98.87" medianQueueLengthInMeters="42.99" percentileQueueLengthInMeters="88.59"/>
        <edge id="N_in" samples="891" maxQueueLengthInVehicles="5.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="4.00" maxQueueLengthInMeters="43.30" medianQueueLengthInMeters="12.60" percentileQueueLengthInMeters="30.10"/>
        <edge id="S_in" samples="652" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="34.58" medianQueueLengthInMeters="13.07" percentileQueueLengthInMeters="23.97"/>
        <edge id="W_in" samples="496" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="34.87" medianQueueLengthInMeters="11.42" percentileQueueLengthInMeters="23.76"/>
        <edge id="ring_EN" samples="69" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="14.75" medianQueueLengthInMeters="7.18" percentileQueueLengthInMeters="14.49"/>
        <edge id="ring_SE" samples="180" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="15.71" medianQueueLengthInMeters="12.62" percentileQueueLengthInMeters="14.74"/>
        <edge id="ring_WS" samples="11" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.08" medianQueueLengthInMeters="5.00" percentileQueueLengthInMeters="5.05"/>
    </interval>
    <interval begin="240.00" end="300.00">
        <edge id=":E_ring_0" samples="40" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="10.12" medianQueueLengthInMeters="8.95" percentileQueueLengthInMeters="9.99"/>
        <edge id=":E_ring_2" samples="38" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="10.97" medianQueueLengthInMeters="7.77" percentileQueueLengthInMeters="10.85"/>
        <edge id=":E_ring_4" samples="8" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="9.44" medianQueueLengthInMeters="9.14" percentileQueueLengthInMeters="9.41"/>
        <edge id=":N_ring_0" samples="26" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.30" medianQueueLengthInMeters="9.89" percentileQueueLengthInMeters="10.87"/>
        <edge id=":N_ring_2" samples="16" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="10.56" medianQueueLengthInMeters="5.79" percentileQueueLengthInMeters="9.60"/>
        <edge id=":N_ring_4" samples="29" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.77" medianQueueLengthInMeters="13.11" percentileQueueLengthInMeters="19.67"/>
        <edge id=":W_ring_0" samples="2" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="8.18" medianQueueLengthInMeters="8.12" percentileQueueLengthInMeters="8.17"/>
        <edge id=":W_ring_2" samples="9" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="13.62" medianQueueLengthInMeters="13.52" percentileQueueLengthInMeters="13.60"/>
        <edge id=":W_ring_4" samples="3" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="9.19" medianQueueLengthInMeters="8.68" percentileQueueLengthInMeters="9.14"/>
        <edge id="E_in" samples="736" maxQueueLengthInVehicles="7.00" medianQueueLengthInVehicles="3.00" percentileQueueLengthInVehicles="7.00" maxQueueLengthInMeters="82.40" medianQueueLengthInMeters="49.81" percentileQueueLengthInMeters="78.36"/>
        <edge id="N_in" samples="1158" maxQueueLengthInVehicles="6.00" medianQueueLengthInVehicles="4.00" percentileQueueLengthInVehicles="5.00" maxQueueLengthInMeters="97.80" medianQueueLengthInMeters="34.78" percentileQueueLengthInMeters="78.41"/>
        <edge id="S_in" samples="524" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="52.53" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="39.67"/>
        <edge id="W_in" samples="199" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="21.47" medianQueueLengthInMeters="12.70" percentileQueueLengthInMeters="18.96"/>
        <edge id="ring_EN" samples="521" maxQueueLengthInVehicles="4.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="4.00" maxQueueLengthInMeters="34.27" medianQueueLengthInMeters="12.56" percentileQueueLengthInMeters="27.89"/>
        <edge id="ring_NW" samples="64" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.50" medianQueueLengthInMeters="5.00" percentileQueueLengthInMeters="11.43"/>
        <edge id="ring_SE" samples="73" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="28.52" medianQueueLengthInMeters="5.54" percentileQueueLengthInMeters="28.25"/>
    </interval>
    <interval begin="300.00" end="360.00">
        <edge id=":E_ring_0" samples="2" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="8.06" medianQueueLengthInMeters="7.74" percentileQueueLengthInMeters="8.03"/>
        <edge id=":E_ring_2" samples="7" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="8.40" medianQueueLengthInMeters="8.18" percentileQueueLengthInMeters="8.38"/>
        <edge id=":N_ring_0" samples="21" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.27" medianQueueLengthInMeters="10.68" percentileQueueLengthInMeters="11.07"/>
        <edge id=":N_ring_2" samples="14" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.24" medianQueueLengthInMeters="8.42" percentileQueueLengthInMeters="11.23"/>
        <edge id=":N_ring_4" samples="43" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.36" medianQueueLengthInMeters="18.30" percentileQueueLengthInMeters="19.19"/>
        <edge id=":S_ring_0" samples="3" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="4.62" medianQueueLengthInMeters="4.55" percentileQueueLengthInMeters="4.61"/>
        <edge id=":S_ring_4" samples="13" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="16.84" medianQueueLengthInMeters="16.76" percentileQueueLengthInMeters="16.82"/>
        <edge id="E_in" samples="599" maxQueueLengthInVehicles="5.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="4.00" maxQueueLengthInMeters="64.88" medianQueueLengthInMeters="13.06" percentileQueueLengthInMeters="51.15"/>
        <edge id="N_in" samples="1126" maxQueueLengthInVehicles="6.00" medianQueueLengthInVehicles="4.00" percentileQueueLengthInVehicles="6.00" maxQueueLengthInMeters="54.27" medianQueueLengthInMeters="30.00" percentileQueueLengthInMeters="49.86"/>
        <edge id="S_in" samples="358" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="27.01" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="19.86"/>
        <edge id="W_in" samples="105" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.18" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.10"/>
        <edge id="ring_EN" samples="435" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="31.23" medianQueueLengthInMeters="13.80" percentileQueueLengthInMeters="22.80"/>
        <edge id="ring_SE" samples="91" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="23.02" medianQueueLengthInMeters="14.08" percentileQueueLengthInMeters="22.52"/>
        <edge id="ring_WS" samples="22" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="10.04" medianQueueLengthInMeters="5.09" percentileQueueLengthInMeters="9.99"/>
    </interval>
    <interval begin="360.00" end="389.30">
        <edge id="N_in" samples="4" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="27.04" medianQueueLengthInMeters="26.86" percentileQueueLengthInMeters="27.02"/>
        <edge id="S_in" samples="77" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.20" maxQueueLengthInMeters="13.99" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="13.56"/>
        <edge id="W_in" samples="89" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.20" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.10"/>
        <edge id="ring_NW" samples="13" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.14" medianQueueLengthInMeters="5.00" percentileQueueLengthInMeters="5.09"/>
    </interval>
</queue-export>
