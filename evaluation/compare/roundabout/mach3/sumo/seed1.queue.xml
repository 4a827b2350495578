<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-20T01:05:46.386285+00:00 by Eclipse SUMO libsumo 1.28.0
<libsumoConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/libsumoConfiguration.xsd">

    <input>
        <net-file value="/work/main/networks/roundabout.net.xml"/>
        <route-files value="/work/main/routes/roundabout.rou.xml,/tmp/mach3-sumo-qwl_4ot3/roundabout.background.rou.xml"/>
    </input>

    <output>
        <queue-output value="/work/main/evaluation/compare/roundabout/mach3/sumo/seed1.queue.xml"/>
        <queue-output.aggregation value="60"/>
        <queue-output.percentile value="95"/>
        <tripinfo-output value="/work/main/evaluation/compare/roundabout/mach3/sumo/seed1.tripinfo.xml"/>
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
        <device.ssm.file value="/work/main/evaluation/compare/roundabout/mach3/sumo/seed1.ssm.xml"/>
    </ssm_device>

    <random_number>
        <seed value="1"/>
    </random_number>

</libsumoConfiguration>
-->

<queue-export xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/queue_file.xsd">
    <interval begin="0.00" end="60.00">
        <edge id=":N_ring_2" samples="1" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.79" medianQueueLengthInMeters="5.79" percentileQueueLengthInMeters="5.79"/>
        <edge id="E_in" samples="120" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="14.03" medianQueueLengthInMeters="12.60" percentileQueueLengthInMeters="13.40"/>
        <edge id="N_in" samples="42" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.20" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.10"/>
        <edge id="S_in" samples="197" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="22.04" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="18.19"/>
        <edge id="W_in" samples="136" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="24.90" medianQueueLengthInMeters="12.68" percentileQueueLengthInMeters="24.64"/>
    </interval>
    <interval begin="60.00" end="120.00">
        <edge id=":E_ring_4" samples="17" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.54" medianQueueLengthInMeters="18.29" percentileQueueLengthInMeters="20.46"/>
        <edge id=":N_ring_0" samples="10" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="10.02" medianQueueLengthInMeters="9.94" percentileQueueLengthInMeters="10.00"/>
        <edge id="E_in" samples="999" maxQueueLengthInVehicles="5.00" medianQueueLengthInVehicles="3.00" percentileQueueLengthInVehicles="4.00" maxQueueLengthInMeters="59.45" medianQueueLengthInMeters="27.55" percentileQueueLengthInMeters="52.53"/>
        <edge id="N_in" samples="3" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.17" medianQueueLengthInMeters="5.11" percentileQueueLengthInMeters="5.16"/>
        <edge id="S_in" samples="265" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="32.24" medianQueueLengthInMeters="5.22" percentileQueueLengthInMeters="21.00"/>
        <edge id="W_in" samples="85" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="23.30" medianQueueLengthInMeters="12.77" percentileQueueLengthInMeters="22.99"/>
        <edge id="ring_SE" samples="101" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="13.95" medianQueueLengthInMeters="11.48" percentileQueueLengthInMeters="13.43"/>
    </interval>
    <interval begin="120.00" end="180.00">
        <edge id=":E_ring_0" samples="8" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.31" medianQueueLengthInMeters="11.09" percentileQueueLengthInMeters="11.28"/>
        <edge id=":E_ring_2" samples="7" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="9.33" medianQueueLengthInMeters="8.76" percentileQueueLengthInMeters="9.20"/>
        <edge id=":E_ring_4" samples="51" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.32" medianQueueLengthInMeters="17.67" percentileQueueLengthInMeters="20.02"/>
        <edge id=":S_ring_0" samples="3" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.19" medianQueueLengthInMeters="11.08" percentileQueueLengthInMeters="11.17"/>
        <edge id=":S_ring_2" samples="27" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="10.90" medianQueueLengthInMeters="6.65" percentileQueueLengthInMeters="10.75"/>
        <edge id=":S_ring_4" samples="18" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.75" medianQueueLengthInMeters="18.51" percentileQueueLengthInMeters="19.39"/>
        <edge id=":W_ring_4" samples="11" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="10.41" medianQueueLengthInMeters="10.17" percentileQueueLengthInMeters="10.37"/>
        <edge id="E_in" samples="1198" maxQueueLengthInVehicles="8.00" medianQueueLengthInVehicles="6.00" percentileQueueLengthInVehicles="8.00" maxQueueLengthInMeters="98.43" medianQueueLengthInMeters="51.42" percentileQueueLengthInMeters="76.23"/>
        <edge id="N_in" samples="210" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.20" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.10"/>
        <edge id="S_in" samples="729" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="38.53" medianQueueLengthInMeters="12.60" percentileQueueLengthInMeters="20.25"/>
        <edge id="W_in" samples="106" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="31.79" medianQueueLengthInMeters="5.85" percentileQueueLengthInMeters="27.97"/>
        <edge id="ring_SE" samples="206" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="23.16" medianQueueLengthInMeters="14.44" percentileQueueLengthInMeters="22.10"/>
        <edge id="ring_WS" samples="53" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="17.38" medianQueueLengthInMeters="8.46" percentileQueueLengthInMeters="17.06"/>
    </interval>
    <interval begin="180.00" end="240.00">
        <edge id=":E_ring_0" samples="37" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.29" medianQueueLengthInMeters="10.11" percentileQueueLengthInMeters="11.11"/>
        <edge id=":E_ring_2" samples="33" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="10.85" medianQueueLengthInMeters="7.15" percentileQueueLengthInMeters="10.71"/>
        <edge id=":E_ring_4" samples="29" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="18.61" medianQueueLengthInMeters="15.78" percentileQueueLengthInMeters="18.38"/>
        <edge id=":S_ring_0" samples="23" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.27" medianQueueLengthInMeters="6.86" percentileQueueLengthInMeters="10.72"/>
        <edge id=":S_ring_2" samples="1" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.76" medianQueueLengthInMeters="5.76" percentileQueueLengthInMeters="5.76"/>
        <edge id=":S_ring_4" samples="49" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.41" medianQueueLengthInMeters="13.47" percentileQueueLengthInMeters="19.26"/>
        <edge id=":W_ring_0" samples="9" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.71" medianQueueLengthInMeters="5.79" percentileQueueLengthInMeters="9.40"/>
        <edge id=":W_ring_2" samples="23" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.62" medianQueueLengthInMeters="17.41" percentileQueueLengthInMeters="20.59"/>
        <edge id=":W_ring_4" samples="9" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.12" medianQueueLengthInMeters="11.08" percentileQueueLengthInMeters="11.10"/>
        <edge id="E_in" samples="1054" maxQueueLengthInVehicles="9.00" medianQueueLengthInVehicles="5.00" percentileQueueLengthInVehicles="8.00" maxQueueLengthInMeters="101.46" medianQueueLengthInMeters="63.85" percentileQueueLengthInMeters="88.05"/>
        <edge id="N_in" samples="805" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="24.92" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="20.48"/>
        <edge id="S_in" samples="642" maxQueueLengthInVehicles="4.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="53.03" medianQueueLengthInMeters="14.70" percentileQueueLengthInMeters="42.15"/>
        <edge id="W_in" samples="884" maxQueueLengthInVehicles="4.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="3.85" maxQueueLengthInMeters="38.43" medianQueueLengthInMeters="12.60" percentileQueueLengthInMeters="28.22"/>
        <edge id="ring_NW" samples="34" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="23.40" medianQueueLengthInMeters="8.45" percentileQueueLengthInMeters="23.26"/>
        <edge id="ring_SE" samples="774" maxQueueLengthInVehicles="4.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="4.00" maxQueueLengthInMeters="33.22" medianQueueLengthInMeters="20.01" percentileQueueLengthInMeters="28.61"/>
    </interval>
    <interval begin="240.00" end="300.00">
        <edge id=":E_ring_0" samples="1" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.06" medianQueueLengthInMeters="11.06" percentileQueueLengthInMeters="11.06"/>
        <edge id=":E_ring_2" samples="9" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="10.06" medianQueueLengthInMeters="9.68" percentileQueueLengthInMeters="10.02"/>
        <edge id=":E_ring_4" samples="17" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="17.08" medianQueueLengthInMeters="16.86" percentileQueueLengthInMeters="17.05"/>
        <edge id=":N_ring_0" samples="9" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.30" medianQueueLengthInMeters="11.16" percentileQueueLengthInMeters="11.27"/>
        <edge id=":N_ring_2" samples="23" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.09" medianQueueLengthInMeters="7.00" percentileQueueLengthInMeters="11.00"/>
        <edge id=":N_ring_4" samples="8" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="18.87" medianQueueLengthInMeters="18.77" percentileQueueLengthInMeters="18.86"/>
        <edge id=":S_ring_2" samples="10" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="6.48" medianQueueLengthInMeters="6.00" percentileQueueLengthInMeters="6.44"/>
        <edge id=":S_ring_4" samples="3" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.20" medianQueueLengthInMeters="19.07" percentileQueueLengthInMeters="19.19"/>
        <edge id=":W_ring_0" samples="7" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="6.54" medianQueueLengthInMeters="6.28" percentileQueueLengthInMeters="6.52"/>
        <edge id="E_in" samples="926" maxQueueLengthInVehicles="10.00" medianQueueLengthInVehicles="3.00" percentileQueueLengthInVehicles="9.00" maxQueueLengthInMeters="100.09" medianQueueLengthInMeters="39.15" percentileQueueLengthInMeters="96.56"/>
        <edge id="N_in" samples="1082" maxQueueLengthInVehicles="5.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="4.00" maxQueueLengthInMeters="59.25" medianQueueLengthInMeters="12.83" percentileQueueLengthInMeters="51.57"/>
        <edge id="S_in" samples="802" maxQueueLengthInVehicles="8.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="7.00" maxQueueLengthInMeters="79.36" medianQueueLengthInMeters="13.03" percentileQueueLengthInMeters="67.39"/>
        <edge id="W_in" samples="638" maxQueueLengthInVehicles="5.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="4.00" maxQueueLengthInMeters="51.50" medianQueueLengthInMeters="18.80" percentileQueueLengthInMeters="44.27"/>
        <edge id="ring_EN" samples="73" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="17.57" medianQueueLengthInMeters="7.32" percentileQueueLengthInMeters="14.68"/>
        <edge id="ring_SE" samples="637" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="29.10" medianQueueLengthInMeters="13.01" percentileQueueLengthInMeters="27.14"/>
        <edge id="ring_WS" samples="61" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="23.13" medianQueueLengthInMeters="22.02" percentileQueueLengthInMeters="22.74"/>
    </interval>
    <interval begin="300.00" end="360.00">
        <edge id=":E_ring_0" samples="48" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.04" medianQueueLengthInMeters="9.78" percentileQueueLengthInMeters="10.85"/>
        <edge id=":E_ring_2" samples="16" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="8.42" medianQueueLengthInMeters="7.00" percentileQueueLengthInMeters="8.36"/>
        <edge id=":E_ring_4" samples="6" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.38" medianQueueLengthInMeters="19.26" percentileQueueLengthInMeters="19.37"/>
        <edge id=":N_ring_2" samples="36" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.27" medianQueueLengthInMeters="6.95" percentileQueueLengthInMeters="11.05"/>
        <edge id=":N_ring_4" samples="15" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="18.51" medianQueueLengthInMeters="18.17" percentileQueueLengthInMeters="18.49"/>
        <edge id=":S_ring_0" samples="2" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.02" medianQueueLengthInMeters="10.98" percentileQueueLengthInMeters="11.02"/>
        <edge id=":S_ring_2" samples="10" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.29" medianQueueLengthInMeters="6.05" percentileQueueLengthInMeters="11.23"/>
        <edge id=":S_ring_4" samples="34" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.77" medianQueueLengthInMeters="19.17" percentileQueueLengthInMeters="20.60"/>
        <edge id=":W_ring_2" samples="1" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.37" medianQueueLengthInMeters="11.37" percentileQueueLengthInMeters="11.37"/>
        <edge id="E_in" samples="471" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="66.79" medianQueueLengthInMeters="14.91" percentileQueueLengthInMeters="51.21"/>
        <edge id="N_in" samples="974" maxQueueLengthInVehicles="4.00" medianQueueLengthInVehicles="3.00" percentileQueueLengthInVehicles="4.00" maxQueueLengthInMeters="42.63" medianQueueLengthInMeters="24.13" percentileQueueLengthInMeters="33.03"/>
        <edge id="S_in" samples="1025" maxQueueLengthInVehicles="8.00" medianQueueLengthInVehicles="4.00" percentileQueueLengthInVehicles="8.00" maxQueueLengthInMeters="79.20" medianQueueLengthInMeters="32.33" percentileQueueLengthInMeters="74.60"/>
        <edge id="W_in" samples="165" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.19" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.10"/>
        <edge id="ring_EN" samples="105" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="34.23" medianQueueLengthInMeters="25.40" percentileQueueLengthInMeters="30.31"/>
        <edge id="ring_NW" samples="16" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="25.78" medianQueueLengthInMeters="10.06" percentileQueueLengthInMeters="25.70"/>
        <edge id="ring_SE" samples="438" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="32.46" medianQueueLengthInMeters="20.01" percentileQueueLengthInMeters="28.78"/>
        <edge id="ring_WS" samples="31" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="25.45" medianQueueLengthInMeters="24.66" percentileQueueLengthInMeters="25.33"/>
    </interval>
    <interval begin="360.00" end="393.70">
        <edge id=":S_ring_0" samples="1" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="10.95" medianQueueLengthInMeters="10.95" percentileQueueLengthInMeters="10.95"/>
        <edge id="E_in" samples="26" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.25" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.15"/>
        <edge id="N_in" samples="67" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="12.60" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="12.60"/>
        <edge id="S_in" samples="76" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.23" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.10"/>
        <edge id="W_in" samples="142" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.18" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.10"/>
    </interval>
</queue-export>
