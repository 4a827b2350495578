<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-17T09:44:08.687434+00:00 by Eclipse SUMO libsumo 1.28.0
<libsumoConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/libsumoConfiguration.xsd">

    <input>
        <net-file value="/tmp/wtcmp/networks/roundabout.net.xml"/>
        <route-files value="/tmp/wtcmp/routes/roundabout.rou.xml,/tmp/mach3-sumo-s9rs354y/roundabout.background.rou.xml"/>
    </input>

    <output>
        <queue-output value="/tmp/wtcmp/evaluation/compare/roundabout/yield/sumo/seed4.queue.xml"/>
        <queue-output.aggregation value="60"/>
        <queue-output.percentile value="95"/>
        <tripinfo-output value="/tmp/wtcmp/evaluation/compare/roundabout/yield/sumo/seed4.tripinfo.xml"/>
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
        <device.ssm.file value="/tmp/wtcmp/evaluation/compare/roundabout/yield/sumo/seed4.ssm.xml"/>
    </ssm_device>

    <random_number>
        <seed value="4"/>
    </random_number>

</libsumoConfiguration>
-->

<queue-export xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/queue_file.xsd">
    <interval begin="0.00" end="60.00">
        <edge id=":N_ring_0" samples="28" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="9.90" medianQueueLengthInMeters="9.61" percentileQueueLengthInMeters="9.77"/>
        <edge id="E_in" samples="172" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.25" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.10"/>
        <edge id="N_in" samples="146" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="66.74" medianQueueLengthInMeters="10.92" percentileQueueLengthInMeters="66.58"/>
        <edge id="S_in" samples="124" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="65.22" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="64.63"/>
        <edge id="W_in" samples="179" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="89.98" medianQueueLengthInMeters="12.61" percentileQueueLengthInMeters="89.61"/>
        <edge id="ring_EN" samples="35" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="33.10" medianQueueLengthInMeters="32.51" percentileQueueLengthInMeters="32.98"/>
        <edge id="ring_WS" samples="11" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="33.69" medianQueueLengthInMeters="33.52" percentileQueueLengthInMeters="33.64"/>
    </interval>
    <interval begin="60.00" end="120.00">
        <edge id=":W_ring_2" samples="19" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="6.41" medianQueueLengthInMeters="6.26" percentileQueueLengthInMeters="6.33"/>
        <edge id=":W_ring_4" samples="20" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.13" medianQueueLengthInMeters="4.72" percentileQueueLengthInMeters="5.05"/>
        <edge id="E_in" samples="439" maxQueueLengthInVehicles="4.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="81.24" medianQueueLengthInMeters="22.98" percentileQueueLengthInMeters="60.02"/>
        <edge id="N_in" samples="84" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="93.30" medianQueueLengthInMeters="89.82" percentileQueueLengthInMeters="93.14"/>
        <edge id="W_in" samples="364" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="93.30" medianQueueLengthInMeters="12.64" percentileQueueLengthInMeters="92.89"/>
        <edge id="ring_NW" samples="32" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="28.98" medianQueueLengthInMeters="20.36" percentileQueueLengthInMeters="28.80"/>
        <edge id="ring_WS" samples="73" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="33.53" medianQueueLengthInMeters="26.03" percentileQueueLengthInMeters="33.44"/>
    </interval>
    <interval begin="120.00" end="180.00">
        <edge id=":E_ring_0" samples="8" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.13" medianQueueLengthInMeters="4.85" percentileQueueLengthInMeters="5.10"/>
        <edge id=":E_ring_4" samples="10" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="18.97" medianQueueLengthInMeters="18.68" percentileQueueLengthInMeters="18.93"/>
        <edge id=":N_ring_0" samples="36" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="9.90" medianQueueLengthInMeters="7.44" percentileQueueLengthInMeters="8.46"/>
        <edge id=":N_ring_4" samples="1" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="6.91" medianQueueLengthInMeters="6.91" percentileQueueLengthInMeters="6.91"/>
        <edge id=":S_ring_0" samples="26" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="8.27" medianQueueLengthInMeters="8.16" percentileQueueLengthInMeters="8.18"/>
        <edge id=":W_ring_4" samples="31" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.26" medianQueueLengthInMeters="10.48" percentileQueueLengthInMeters="11.12"/>
        <edge id="E_in" samples="223" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="107.55" medianQueueLengthInMeters="63.33" percentileQueueLengthInMeters="96.20"/>
        <edge id="N_in" samples="471" maxQueueLengthInVehicles="4.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="38.18" medianQueueLengthInMeters="13.04" percentileQueueLengthInMeters="37.04"/>
        <edge id="S_in" samples="204" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="32.85" medianQueueLengthInMeters="13.24" percentileQueueLengthInMeters="28.64"/>
        <edge id="W_in" samples="392" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="38.47" medianQueueLengthInMeters="13.85" percentileQueueLengthInMeters="29.50"/>
        <edge id="ring_EN" samples="11" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="32.59" medianQueueLengthInMeters="32.36" percentileQueueLengthInMeters="32.54"/>
        <edge id="ring_NW" samples="19" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="31.89" medianQueueLengthInMeters="31.80" percentileQueueLengthInMeters="31.83"/>
        <edge id="ring_WS" samples="194" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="32.57" medianQueueLengthInMeters="16.58" percentileQueueLengthInMeters="31.97"/>
    </interval>
    <interval begin="180.00" end="240.00">
        <edge id=":E_ring_2" samples="9" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="7.27" medianQueueLengthInMeters="7.02" percentileQueueLengthInMeters="7.24"/>
        <edge id=":E_ring_4" samples="10" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="6.92" medianQueueLengthInMeters="6.82" percentileQueueLengthInMeters="6.90"/>
        <edge id=":N_ring_0" samples="16" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="10.16" medianQueueLengthInMeters="9.58" percentileQueueLengthInMeters="10.08"/>
        <edge id=":N_ring_4" samples="1" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="14.03" medianQueueLengthInMeters="14.03" percentileQueueLengthInMeters="14.03"/>
        <edge id=":W_ring_2" samples="14" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="8.13" medianQueueLengthInMeters="8.02" percentileQueueLengthInMeters="8.08"/>
        <edge id=":W_ring_4" samples="45" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="10.76" medianQueueLengthInMeters="10.36" percentileQueueLengthInMeters="10.64"/>
        <edge id="E_in" samples="773" maxQueueLengthInVehicles="10.00" medianQueueLengthInVehicles="4.00" percentileQueueLengthInVehicles="8.00" maxQueueLengthInMeters="109.31" medianQueueLengthInMeters="79.20" percentileQueueLengthInMeters="106.45"/>
        <edge id="N_in" samples="822" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="36.86" medianQueueLengthInMeters="12.60" percentileQueueLengthInMeters="24.36"/>
        <edge id="S_in" samples="224" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="65.32" medianQueueLengthInMeters="19.08" percentileQueueLengthInMeters="64.36"/>
        <edge id="W_in" samples="570" maxQueueLengthInVehicles="4.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="92.77" medianQueueLengthInMeters="21.38" percentileQueueLengthInMeters="83.94"/>
        <edge id="ring_EN" samples="139" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.24" medianQueueLengthInMeters="15.06" percentileQueueLengthInMeters="19.02"/>
        <edge id="ring_WS" samples="84" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="14.85" medianQueueLengthInMeters="5.00" percentileQueueLengthInMeters="14.76"/>
    </interval>
    <interval begin="240.00" end="300.00">
        <edge id=":E_ring_0" samples="18" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="6.01" medianQueueLengthInMeters="5.55" percentileQueueLengthInMeters="5.92"/>
        <edge id=":W_ring_4" samples="23" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="8.70" medianQueueLengthInMeters="7.95" percentileQueueLengthInMeters="8.70"/>
        <edge id="E_in" samples="783" maxQueueLengthInVehicles="9.00" medianQueueLengthInVehicles="3.00" percentileQueueLengthInVehicles="8.00" maxQueueLengthInMeters="109.30" medianQueueLengthInMeters="76.55" percentileQueueLengthInMeters="103.60"/>
        <edge id="N_in" samples="397" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="105.86" medianQueueLengthInMeters="12.84" percentileQueueLengthInMeters="86.47"/>
        <edge id="S_in" samples="176" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="32.27" medianQueueLengthInMeters="11.32" percentileQueueLengthInMeters="31.50"/>
        <edge id="W_in" samples="785" maxQueueLengthInVehicles="6.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="5.00" maxQueueLengthInMeters="93.30" medianQueueLengthInMeters="20.14" percentileQueueLengthInMeters="84.18"/>
        <edge id="ring_EN" samples="46" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="33.04" medianQueueLengthInMeters="24.13" percentileQueueLengthInMeters="32.77"/>
        <edge id="ring_NW" samples="38" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="28.81" medianQueueLengthInMeters="28.72" percentileQueueLengthInMeters="28.73"/>
        <edge id="ring_SE" samples="64" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="29.33" medianQueueLengthInMeters="28.07" percentileQueueLengthInMeters="29.18"/>
        <edge id="ring_WS" samples="64" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="33.42" medianQueueLengthInMeters="28.05" percentileQueueLengthInMeters="31.52"/>
    </interval>
    <interval begin="300.00" end="360.00">
        <edge id=":E_ring_0" samples="12" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.27" medianQueueLengthInMeters="6.04" percentileQueueLengthInMeters="11.22"/>
        <edge id=":N_ring_2" samples="19" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="10.79" medianQueueLengthInMeters="10.12" percentileQueueLengthInMeters="10.70"/>
        <edge id=":S_ring_2" samples="8" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.47" medianQueueLengthInMeters="5.36" percentileQueueLengthInMeters="5.45"/>
        <edge id=":W_ring_2" samples="10" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.51" medianQueueLengthInMeters="20.22" percentileQueueLengthInMeters="20.46"/>
        <edge id="E_in" samples="602" maxQueueLengthInVehicles="6.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="5.00" maxQueueLengthInMeters="108.70" medianQueueLengthInMeters="60.38" percentileQueueLengthInMeters="106.00"/>
        <edge id="N_in" samples="396" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="32.02" medianQueueLengthInMeters="10.72" percentileQueueLengthInMeters="12.88"/>
        <edge id="S_in" samples="301" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="31.22" medianQueueLengthInMeters="12.27" percentileQueueLengthInMeters="23.65"/>
        <edge id="W_in" samples="1075" maxQueueLengthInVehicles="8.00" medianQueueLengthInVehicles="5.00" percentileQueueLengthInVehicles="8.00" maxQueueLengthInMeters="97.70" medianQueueLengthInMeters="71.12" percentileQueueLengthInMeters="80.61"/>
        <edge id="ring_EN" samples="73" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="33.54" medianQueueLengthInMeters="32.31" percentileQueueLengthInMeters="33.15"/>
        <edge id="ring_NW" samples="11" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="24.42" medianQueueLengthInMeters="24.26" percentileQueueLengthInMeters="24.37"/>
        <edge id="ring_WS" samples="7" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="33.21" medianQueueLengthInMeters="33.05" percentileQueueLengthInMeters="33.19"/>
    </interval>
    <interval begin="360.00" end="394.50">
        <edge id="S_in" samples="175" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.17" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.10"/>
        <edge id="W_in" samples="336" maxQueueLengthInVehicles="7.00" medianQueueLengthInVehicles="3.00" percentileQueueLengthInVehicles="7.00" maxQueueLengthInMeters="78.12" medianQueueLengthInMeters="49.49" percentileQueueLengthInMeters="76.61"/>
        <edge id="ring_EN" samples="11" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="24.50" medianQueueLengthInMeters="24.18" percentileQueueLengthInMeters="24.46"/>
    </interval>
</queue-export>
