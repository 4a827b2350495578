<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-20T01:07:17.614384+00:00 by Eclipse SUMO libsumo 1.28.0
<libsumoConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/libsumoConfiguration.xsd">

    <input>
        <net-file value="/work/main/networks/roundabout.net.xml"/>
        <route-files value="/work/main/routes/roundabout.rou.xml,/tmp/mach3-sumo-qlffqhks/roundabout.background.rou.xml"/>
    </input>

    <output>
        <queue-output value="/work/main/evaluation/compare/roundabout/mach3/sumo/seed4.queue.xml"/>
        <queue-output.aggregation value="60"/>
        <queue-output.percentile value="95"/>
        <tripinfo-output value="/work/main/evaluation/compare/roundabout/mach3/sumo/seed4.tripinfo.xml"/>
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
        <device.ssm.file value="/work/main/evaluation/compare/roundabout/mach3/sumo/seed4.ssm.xml"/>
    </ssm_device>

    <random_number>
        <seed value="4"/>
    </random_number>

</libsumoConfiguration>
-->

<queue-export xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/queue_file.xsd">
    <interval begin="0.00" end="60.00">
        <edge id=":W_ring_2" samples="2" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="14.59" medianQueueLengthInMeters="14.52" percentileQueueLengthInMeters="14.58"/>
        <edge id="E_in" samples="188" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="10.14" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="6.52"/>
        <edge id="N_in" samples="184" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="16.43" medianQueueLengthInMeters="11.86" percentileQueueLengthInMeters="15.50"/>
        <edge id="S_in" samples="93" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="8.05" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="7.83"/>
        <edge id="W_in" samples="178" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="21.05" medianQueueLengthInMeters="12.61" percentileQueueLengthInMeters="14.71"/>
    </interval>
    <interval begin="60.00" end="120.00">
        <edge id=":E_ring_0" samples="3" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.27" medianQueueLengthInMeters="11.15" percentileQueueLengthInMeters="11.26"/>
        <edge id=":W_ring_0" samples="7" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="8.18" medianQueueLengthInMeters="7.92" percentileQueueLengthInMeters="8.15"/>
        <edge id=":W_ring_4" samples="16" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.26" medianQueueLengthInMeters="9.07" percentileQueueLengthInMeters="11.18"/>
        <edge id="E_in" samples="295" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="26.12" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="20.05"/>
        <edge id="N_in" samples="262" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="16.66" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="15.82"/>
        <edge id="S_in" samples="169" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.20" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.10"/>
        <edge id="W_in" samples="521" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="35.23" medianQueueLengthInMeters="12.60" percentileQueueLengthInMeters="27.10"/>
        <edge id="ring_EN" samples="21" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.08" medianQueueLengthInMeters="5.00" percentileQueueLengthInMeters="5.06"/>
        <edge id="ring_NW" samples="23" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="12.91" medianQueueLengthInMeters="5.00" percentileQueueLengthInMeters="12.83"/>
        <edge id="ring_WS" samples="15" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="33.73" medianQueueLengthInMeters="5.00" percentileQueueLengthInMeters="33.67"/>
    </interval>
    <interval begin="120.00" end="180.00">
        <edge id=":E_ring_0" samples="2" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.08" medianQueueLengthInMeters="11.08" percentileQueueLengthInMeters="11.08"/>
        <edge id=":E_ring_2" samples="2" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="7.00" medianQueueLengthInMeters="6.94" percentileQueueLengthInMeters="6.99"/>
        <edge id=":N_ring_4" samples="36" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.19" medianQueueLengthInMeters="19.04" percentileQueueLengthInMeters="20.05"/>
        <edge id=":S_ring_2" samples="1" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.68" medianQueueLengthInMeters="5.68" percentileQueueLengthInMeters="5.68"/>
        <edge id=":W_ring_0" samples="46" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.28" medianQueueLengthInMeters="7.61" percentileQueueLengthInMeters="11.05"/>
        <edge id=":W_ring_2" samples="24" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="15.17" medianQueueLengthInMeters="14.61" percentileQueueLengthInMeters="15.02"/>
        <edge id=":W_ring_4" samples="4" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.28" medianQueueLengthInMeters="11.12" percentileQueueLengthInMeters="11.26"/>
        <edge id="E_in" samples="383" maxQueueLengthInVehicles="4.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="83.65" medianQueueLengthInMeters="24.78" percentileQueueLengthInMeters="47.25"/>
        <edge id="N_in" samples="488" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="29.43" medianQueueLengthInMeters="12.60" percentileQueueLengthInMeters="26.36"/>
        <edge id="S_in" samples="227" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="33.49" medianQueueLengthInMeters="10.93" percentileQueueLengthInMeters="30.38"/>
        <edge id="W_in" samples="1051" maxQueueLengthInVehicles="5.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="4.00" maxQueueLengthInMeters="77.01" medianQueueLengthInMeters="20.12" percentileQueueLengthInMeters="61.61"/>
        <edge id="ring_EN" samples="35" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="13.82" medianQueueLengthInMeters="5.00" percentileQueueLengthInMeters="13.62"/>
        <edge id="ring_NW" samples="113" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="30.14" medianQueueLengthInMeters="7.58" percentileQueueLengthInMeters="28.83"/>
        <edge id="ring_WS" samples="14" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.13" medianQueueLengthInMeters="5.00" percentileQueueLengthInMeters="5.07"/>
    </interval>
    <interval begin="180.00" end="240.00">
        <edge id=":E_ring_0" samples="12" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.08" medianQueueLengthInMeters="9.36" percentileQueueLengthInMeters="10.18"/>
        <edge id=":E_ring_2" samples="13" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="6.10" medianQueueLengthInMeters="5.79" percentileQueueLengthInMeters="6.04"/>
        <edge id=":E_ring_4" samples="64" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.86" medianQueueLengthInMeters="17.24" percentileQueueLengthInMeters="19.54"/>
        <edge id=":N_ring_2" samples="20" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="10.57" medianQueueLengthInMeters="8.04" percentileQueueLengthInMeters="10.48"/>
        <edge id=":S_ring_0" samples="10" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.08" medianQueueLengthInMeters="11.06" percentileQueueLengthInMeters="11.08"/>
        <edge id=":S_ring_2" samples="7" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="7.48" medianQueueLengthInMeters="7.19" percentileQueueLengthInMeters="7.45"/>
        <edge id=":S_ring_4" samples="18" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.27" medianQueueLengthInMeters="19.48" percentileQueueLengthInMeters="20.22"/>
        <edge id=":W_ring_2" samples="32" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.09" medianQueueLengthInMeters="17.26" percentileQueueLengthInMeters="18.96"/>
        <edge id="E_in" samples="1046" maxQueueLengthInVehicles="9.00" medianQueueLengthInVehicles="3.00" percentileQueueLengthInVehicles="9.00" maxQueueLengthInMeters="88.61" medianQueueLengthInMeters="27.64" percentileQueueLengthInMeters="85.07"/>
        <edge id="N_in" samples="1148" maxQueueLengthInVehicles="7.00" medianQueueLengthInVehicles="4.00" percentileQueueLengthInVehicles="6.00" maxQueueLengthInMeters="58.88" medianQueueLengthInMeters="27.63" percentileQueueLengthInMeters="56.77"/>
        <edge id="S_in" samples="253" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="16.62" medianQueueLengthInMeters="12.60" percentileQueueLengthInMeters="15.09"/>
        <edge id="W_in" samples="585" maxQueueLengthInVehicles="4.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="4.00" maxQueueLengthInMeters="69.88" medianQueueLengthInMeters="24.80" percentileQueueLengthInMeters="60.03"/>
        <edge id="ring_EN" samples="914" maxQueueLengthInVehicles="4.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="31.97" medianQueueLengthInMeters="13.56" percentileQueueLengthInMeters="29.59"/>
        <edge id="ring_SE" samples="62" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="19.76" medianQueueLengthInMeters="8.97" percentileQueueLengthInMeters="19.15"/>
        <edge id="ring_WS" samples="9" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="7.83" medianQueueLengthInMeters="7.65" percentileQueueLengthInMeters="7.80"/>
    </interval>
    <interval begin="240.00" end="300.00">
        <edge id=":E_ring_2" samples="10" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="6.95" medianQueueLengthInMeters="5.29" percentileQueueLengthInMeters="6.27"/>
        <edge id=":E_ring_4" samples="21" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.75" medianQueueLengthInMeters="19.72" percentileQueueLengthInMeters="20.65"/>
        <edge id=":N_ring_0" samples="6" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="7.76" medianQueueLengthInMeters="7.48" percentileQueueLengthInMeters="7.73"/>
        <edge id=":N_ring_2" samples="43" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="10.15" medianQueueLengthInMeters="9.23" percentileQueueLengthInMeters="10.10"/>
        <edge id=":W_ring_2" samples="26" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="16.62" medianQueueLengthInMeters="15.61" percentileQueueLengthInMeters="16.48"/>
        <edge id=":W_ring_4" samples="22" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.30" medianQueueLengthInMeters="11.08" percentileQueueLengthInMeters="11.29"/>
        <edge id="E_in" samples="990" maxQueueLengthInVehicles="10.00" medianQueueLengthInVehicles="5.00" percentileQueueLengthInVehicles="10.00" maxQueueLengthInMeters="109.29" medianQueueLengthInMeters="88.93" percentileQueueLengthInMeters="106.41"/>
        <edge id="N_in" samples="625" maxQueueLengthInVehicles="6.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="6.00" maxQueueLengthInMeters="75.53" medianQueueLengthInMeters="47.97" percentileQueueLengthInMeters="65.12"/>
        <edge id="S_in" samples="55" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.24" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.10"/>
        <edge id="W_in" samples="1153" maxQueueLengthInVehicles="9.00" medianQueueLengthInVehicles="3.00" percentileQueueLengthInVehicles="7.00" maxQueueLengthInMeters="102.58" medianQueueLengthInMeters="34.24" percentileQueueLengthInMeters="85.27"/>
        <edge id="ring_EN" samples="198" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="32.57" medianQueueLengthInMeters="20.01" percentileQueueLengthInMeters="29.68"/>
        <edge id="ring_NW" samples="181" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="29.80" medianQueueLengthInMeters="12.55" percentileQueueLengthInMeters="21.61"/>
        <edge id="ring_SE" samples="142" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="13.25" medianQueueLengthInMeters="5.00" percentileQueueLengthInMeters="12.95"/>
        <edge id="ring_WS" samples="3" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.14" medianQueueLengthInMeters="5.09" percentileQueueLengthInMeters="5.14"/>
    </interval>
    <interval begin="300.00" end="360.00">
        <edge id=":E_ring_0" samples="21" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.23" medianQueueLengthInMeters="10.88" percentileQueueLengthInMeters="11.16"/>
        <edge id=":E_ring_4" samples="22" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="18.80" medianQueueLengthInMeters="17.12" percentileQueueLengthInMeters="18.04"/>
        <edge id=":N_ring_0" samples="10" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.13" medianQueueLengthInMeters="11.08" percentileQueueLengthInMeters="11.10"/>
        <edge id=":N_ring_2" samples="2" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="10.57" medianQueueLengthInMeters="8.18" percentileQueueLengthInMeters="10.33"/>
        <edge id=":N_ring_4" samples="9" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="16.18" medianQueueLengthInMeters="4.99" percentileQueueLengthInMeters="11.72"/>
        <edge id=":S_ring_2" samples="3" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.91" medianQueueLengthInMeters="5.79" percentileQueueLengthInMeters="5.90"/>
        <edge id=":W_ring_0" samples="8" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="6.94" medianQueueLengthInMeters="6.65" percentileQueueLengthInMeters="6.94"/>
        <edge id=":W_ring_2" samples="56" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.33" medianQueueLengthInMeters="18.70" percentileQueueLengthInMeters="19.90"/>
        <edge id=":W_ring_4" samples="17" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.05" medianQueueLengthInMeters="10.86" percentileQueueLengthInMeters="11.00"/>
        <edge id="E_in" samples="631" maxQueueLengthInVehicles="8.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="6.00" maxQueueLengthInMeters="108.07" medianQueueLengthInMeters="19.82" percentileQueueLengthInMeters="81.13"/>
        <edge id="N_in" samples="453" maxQueueLengthInVehicles="4.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="43.06" medianQueueLengthInMeters="12.60" percentileQueueLengthInMeters="33.17"/>
        <edge id="W_in" samples="1185" maxQueueLengthInVehicles="10.00" medianQueueLengthInVehicles="5.00" percentileQueueLengthInVehicles="9.00" maxQueueLengthInMeters="109.30" medianQueueLengthInMeters="42.54" percentileQueueLengthInMeters="101.35"/>
        <edge id="ring_EN" samples="40" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="13.81" medianQueueLengthInMeters="5.02" percentileQueueLengthInMeters="13.59"/>
        <edge id="ring_NW" samples="218" maxQueueLengthInVehicles="4.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="29.61" medianQueueLengthInMeters="14.60" percentileQueueLengthInMeters="28.79"/>
    </interval>
    <interval begin="360.00" end="394.50">
        <edge id=":W_ring_4" samples="6" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.26" medianQueueLengthInMeters="11.10" percentileQueueLengthInMeters="11.24"/>
        <edge id="N_in" samples="75" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.23" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.10"/>
        <edge id="S_in" samples="86" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="14.02" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="13.54"/>
        <edge id="W_in" samples="633" maxQueueLengthInVehicles="6.00" medianQueueLengthInVehicles="4.00" percentileQueueLengthInVehicles="6.00" maxQueueLengthInMeters="53.95" medianQueueLengthInMeters="43.07" percentileQueueLengthInMeters="52.01"/>
        <edge id="ring_SE" samples="5" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.07" medianQueueLengthInMeters="5.00" percentileQueueLengthInMeters="5.06"/>
    </interval>
</queue-export>
