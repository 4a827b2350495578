<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-17T09:41:43.658181+00:00 by Eclipse SUMO libsumo 1.28.0
<libsumoConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/libsumoConfiguration.xsd">

    <input>
        <net-file value="/tmp/wtcmp/networks/intersection.net.xml"/>
        <route-files value="/tmp/wtcmp/routes/intersection.rou.xml,/tmp/mach3-sumo-2s4o4chd/intersection.background.rou.xml"/>
    </input>

    <output>
        <queue-output value="/tmp/wtcmp/evaluation/compare/intersection/yield/sumo/seed2.queue.xml"/>
        <queue-output.aggregation value="60"/>
        <queue-output.percentile value="95"/>
        <tripinfo-output value="/tmp/wtcmp/evaluation/compare/intersection/yield/sumo/seed2.tripinfo.xml"/>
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
        <device.ssm.file value="/tmp/wtcmp/evaluation/compare/intersection/yield/sumo/seed2.ssm.xml"/>
    </ssm_device>

    <random_number>
        <seed value="2"/>
    </random_number>

</libsumoConfiguration>
-->

<queue-export xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/queue_file.xsd">
    <interval begin="0.00" end="60.00">
        <edge id=":C_0" samples="11" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="9.19" medianQueueLengthInMeters="9.05" percentileQueueLengthInMeters="9.16"/>
        <edge id=":C_8" samples="2" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="6.03" medianQueueLengthInMeters="6.00" percentileQueueLengthInMeters="6.03"/>
        <edge id=":C_11" samples="8" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="13.54" medianQueueLengthInMeters="13.45" percentileQueueLengthInMeters="13.54"/>
        <edge id="E_in" samples="119" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.23" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.15"/>
        <edge id="N_in" samples="101" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="14.74" medianQueueLengthInMeters="5.13" percentileQueueLengthInMeters="14.20"/>
        <edge id="S_in" samples="376" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="106.80" medianQueueLengthInMeters="12.85" percentileQueueLengthInMeters="106.73"/>
        <edge id="W_in" samples="215" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="102.50" medianQueueLengthInMeters="16.24" percentileQueueLengthInMeters="102.34"/>
    </interval>
    <interval begin="60.00" end="120.00">
        <edge id=":C_11" samples="581" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="17.81" medianQueueLengthInMeters="17.70" percentileQueueLengthInMeters="17.70"/>
        <edge id=":C_13" samples="583" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="18.54" medianQueueLengthInMeters="18.39" percentileQueueLengthInMeters="18.39"/>
        <edge id=":C_15" samples="595" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="18.10" medianQueueLengthInMeters="18.04" percentileQueueLengthInMeters="18.04"/>
        <edge id="E_in" samples="928" maxQueueLengthInVehicles="6.00" medianQueueLengthInVehicles="3.00" percentileQueueLengthInVehicles="5.00" maxQueueLengthInMeters="75.94" medianQueueLengthInMeters="21.46" percentileQueueLengthInMeters="45.90"/>
        <edge id="N_in" samples="979" maxQueueLengthInVehicles="7.00" medianQueueLengthInVehicles="4.00" percentileQueueLengthInVehicles="6.00" maxQueueLengthInMeters="99.18" medianQueueLengthInMeters="47.02" percentileQueueLengthInMeters="85.74"/>
        <edge id="S_in" samples="957" maxQueueLengthInVehicles="10.00" medianQueueLengthInVehicles="3.00" percentileQueueLengthInVehicles="10.00" maxQueueLengthInMeters="100.53" medianQueueLengthInMeters="23.63" percentileQueueLengthInMeters="99.18"/>
        <edge id="W_in" samples="1024" maxQueueLengthInVehicles="7.00" medianQueueLengthInVehicles="3.00" percentileQueueLengthInVehicles="5.00" maxQueueLengthInMeters="73.84" medianQueueLengthInMeters="20.10" percentileQueueLengthInMeters="52.29"/>
    </interval>
    <interval begin="120.00" end="180.00">
        <edge id=":C_0" samples="4" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="4.98" medianQueueLengthInMeters="4.79" percentileQueueLengthInMeters="4.96"/>
        <edge id=":C_5" samples="290" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.94" medianQueueLengthInMeters="17.60" percentileQueueLengthInMeters="19.35"/>
        <edge id=":C_7" samples="9" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="15.29" medianQueueLengthInMeters="15.20" percentileQueueLengthInMeters="15.27"/>
        <edge id=":C_9" samples="15" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="12.17" medianQueueLengthInMeters="12.02" percentileQueueLengthInMeters="12.11"/>
        <edge id=":C_11" samples="308" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="17.70" medianQueueLengthInMeters="10.71" percentileQueueLengthInMeters="17.70"/>
        <edge id=":C_13" samples="132" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="18.39" medianQueueLengthInMeters="18.39" percentileQueueLengthInMeters="18.39"/>
        <edge id=":C_15" samples="65" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="18.04" medianQueueLengthInMeters="18.04" percentileQueueLengthInMeters="18.04"/>
        <edge id="E_in" samples="1082" maxQueueLengthInVehicles="7.00" medianQueueLengthInVehicles="3.00" percentileQueueLengthInVehicles="7.00" maxQueueLengthInMeters="72.52" medianQueueLengthInMeters="36.70" percentileQueueLengthInMeters="63.09"/>
        <edge id="N_in" samples="1169" maxQueueLengthInVehicles="10.00" medianQueueLengthInVehicles="6.00" percentileQueueLengthInVehicles="8.00" maxQueueLengthInMeters="106.90" medianQueueLengthInMeters="60.62" percentileQueueLengthInMeters="101.90"/>
        <edge id="S_in" samples="1199" maxQueueLengthInVehicles="10.00" medianQueueLengthInVehicles="6.00" percentileQueueLengthInVehicles="10.00" maxQueueLengthInMeters="108.75" medianQueueLengthInMeters="66.63" percentileQueueLengthInMeters="108.51"/>
        <edge id="W_in" samples="1170" maxQueueLengthInVehicles="8.00" medianQueueLengthInVehicles="4.00" percentileQueueLengthInVehicles="7.00" maxQueueLengthInMeters="108.70" medianQueueLengthInMeters="62.04" percentileQueueLengthInMeters="99.80"/>
    </interval>
    <interval begin="180.00" end="240.00">
        <edge id=":C_1" samples="1" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="14.57" medianQueueLengthInMeters="14.57" percentileQueueLengthInMeters="14.57"/>
        <edge id=":C_4" samples="118" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.95" medianQueueLengthInMeters="11.46" percentileQueueLengthInMeters="11.73"/>
        <edge id=":C_5" samples="388" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="16.65" medianQueueLengthInMeters="16.45" percentileQueueLengthInMeters="16.65"/>
        <edge id=":C_7" samples="20" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.94" medianQueueLengthInMeters="19.86" percentileQueueLengthInMeters="19.88"/>
        <edge id=":C_9" samples="43" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.51" medianQueueLengthInMeters="20.21" percentileQueueLengthInMeters="20.46"/>
        <edge id=":C_11" samples="162" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="16.74" medianQueueLengthInMeters="15.30" percentileQueueLengthInMeters="15.96"/>
        <edge id=":C_12" samples="11" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="9.12" medianQueueLengthInMeters="9.01" percentileQueueLengthInMeters="9.10"/>
        <edge id=":C_15" samples="2" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="12.63" medianQueueLengthInMeters="12.57" percentileQueueLengthInMeters="12.63"/>
        <edge id="E_in" samples="1195" maxQueueLengthInVehicles="7.00" medianQueueLengthInVehicles="4.00" percentileQueueLengthInVehicles="6.00" maxQueueLengthInMeters="108.73" medianQueueLengthInMeters="51.13" percentileQueueLengthInMeters="96.45"/>
        <edge id="N_in" samples="1190" maxQueueLengthInVehicles="11.00" medianQueueLengthInVehicles="7.00" percentileQueueLengthInVehicles="11.00" maxQueueLengthInMeters="109.19" medianQueueLengthInMeters="63.39" percentileQueueLengthInMeters="106.42"/>
        <edge id="S_in" samples="1189" maxQueueLengthInVehicles="10.00" medianQueueLengthInVehicles="6.00" percentileQueueLengthInVehicles="9.00" maxQueueLengthInMeters="109.15" medianQueueLengthInMeters="77.66" percentileQueueLengthInMeters="104.70"/>
        <edge id="W_in" samples="1152" maxQueueLengthInVehicles="7.00" medianQueueLengthInVehicles="4.00" percentileQueueLengthInVehicles="6.00" maxQueueLengthInMeters="97.97" medianQueueLengthInMeters="44.31" percentileQueueLengthInMeters="73.33"/>
    </interval>
    <interval begin="240.00" end="300.00">
        <edge id=":C_3" samples="2" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.41" medianQueueLengthInMeters="20.34" percentileQueueLengthInMeters="20.40"/>
        <edge id=":C_4" samples="26" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="9.36" medianQueueLengthInMeters="7.50" percentileQueueLengthInMeters="9.25"/>
        <edge id=":C_5" samples="71" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="15.10" medianQueueLengthInMeters="15.00" percentileQueueLengthInMeters="15.00"/>
        <edge id=":C_7" samples="14" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="15.37" medianQueueLengthInMeters="15.20" percentileQueueLengthInMeters="15.31"/>
        <edge id=":C_8" samples="86" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.36" medianQueueLengthInMeters="9.12" percentileQueueLengthInMeters="10.91"/>
        <edge id=":C_9" samples="128" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="18.75" medianQueueLengthInMeters="11.49" percentileQueueLengthInMeters="18.67"/>
        <edge id=":C_12" samples="37" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.15" medianQueueLengthInMeters="11.10" percentileQueueLengthInMeters="11.10"/>
        <edge id=":C_13" samples="10" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="9.62" medianQueueLengthInMeters="9.33" percentileQueueLengthInMeters="9.58"/>
        <edge id=":C_15" samples="123" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="8.47" medianQueueLengthInMeters="8.31" percentileQueueLengthInMeters="8.31"/>
        <edge id="E_in" samples="1086" maxQueueLengthInVehicles="7.00" medianQueueLengthInVehicles="3.00" percentileQueueLengthInVehicles="5.00" maxQueueLengthInMeters="106.43" medianQueueLengthInMeters="39.22" percentileQueueLengthInMeters="72.46"/>
        <edge id="N_in" samples="1153" maxQueueLengthInVehicles="8.00" medianQueueLengthInVehicles="4.00" percentileQueueLengthInVehicles="6.00" maxQueueLengthInMeters="106.28" medianQueueLengthInMeters="53.66" percentileQueueLengthInMeters="102.12"/>
        <edge id="S_in" samples="1070" maxQueueLengthInVehicles="11.00" medianQueueLengthInVehicles="5.00" percentileQueueLengthInVehicles="9.00" maxQueueLengthInMeters="93.95" medianQueueLengthInMeters="70.51" percentileQueueLengthInMeters="85.45"/>
        <edge id="W_in" samples="1010" maxQueueLengthInVehicles="5.00" medianQueueLengthInVehicles="3.00" percentileQueueLengthInVehicles="5.00" maxQueueLengthInMeters="58.08" medianQueueLengthInMeters="20.12" percentileQueueLengthInMeters="38.62"/>
    </interval>
    <interval begin="300.00" end="360.00">
        <edge id=":C_0" samples="40" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="9.22" medianQueueLengthInMeters="6.67" percentileQueueLengthInMeters="9.07"/>
        <edge id=":C_1" samples="60" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.82" medianQueueLengthInMeters="19.80" percentileQueueLengthInMeters="19.80"/>
        <edge id=":C_3" samples="8" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="15.28" medianQueueLengthInMeters="15.17" percentileQueueLengthInMeters="15.26"/>
        <edge id=":C_5" samples="357" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="17.61" medianQueueLengthInMeters="17.54" percentileQueueLengthInMeters="17.54"/>
        <edge id=":C_8" samples="13" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="6.03" medianQueueLengthInMeters="5.54" percentileQueueLengthInMeters="6.03"/>
        <edge id=":C_12" samples="1" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="6.03" medianQueueLengthInMeters="6.03" percentileQueueLengthInMeters="6.03"/>
        <edge id="E_in" samples="1102" maxQueueLengthInVehicles="7.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="6.00" maxQueueLengthInMeters="72.46" medianQueueLengthInMeters="23.38" percentileQueueLengthInMeters="55.78"/>
        <edge id="N_in" samples="1146" maxQueueLengthInVehicles="10.00" medianQueueLengthInVehicles="7.00" percentileQueueLengthInVehicles="10.00" maxQueueLengthInMeters="108.47" medianQueueLengthInMeters="69.20" percentileQueueLengthInMeters="105.34"/>
        <edge id="S_in" samples="1018" maxQueueLengthInVehicles="9.00" medianQueueLengthInVehicles="3.00" percentileQueueLengthInVehicles="7.00" maxQueueLengthInMeters="92.16" medianQueueLengthInMeters="32.83" percentileQueueLengthInMeters="83.18"/>
        <edge id="W_in" samples="1086" maxQueueLengthInVehicles="6.00" medianQueueLengthInVehicles="3.00" percentileQueueLengthInVehicles="6.00" maxQueueLengthInMeters="50.55" medianQueueLengthInMeters="33.26" percentileQueueLengthInMeters="46.07"/>
    </interval>
    <interval begin="360.00" end="392.90">
        <edge id=":C_11" samples="1" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.93" medianQueueLengthInMeters="19.93" percentileQueueLengthInMeters="19.93"/>
        <edge id="E_in" samples="505" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="27.28" medianQueueLengthInMeters="13.07" percentileQueueLengthInMeters="25.91"/>
        <edge id="N_in" samples="586" maxQueueLengthInVehicles="6.00" medianQueueLengthInVehicles="3.00" percentileQueueLengthInVehicles="6.00" maxQueueLengthInMeters="58.24" medianQueueLengthInMeters="35.10" percentileQueueLengthInMeters="52.93"/>
        <edge id="S_in" samples="422" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="22.12" medianQueueLengthInMeters="12.61" percentileQueueLengthInMeters="20.81"/>
        <edge id="W_in" samples="399" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="31.24" medianQueueLengthInMeters="18.94" percentileQueueLengthInMeters="29.70"/>
    </interval>
</queue-export>
