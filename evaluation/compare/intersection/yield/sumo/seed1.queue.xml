<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-24T02:15:11.669993+00:00 by Eclipse SUMO libsumo 1.28.0
<libsumoConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/libsumoConfiguration.xsd">

    <input>
        <net-file value="/work/main/networks/intersection.net.xml"/>
        <route-files value="/work/main/routes/intersection.rou.xml,/tmp/mach3-sumo-z7dn44_p/intersection.background.rou.xml"/>
    </input>

    <output>
        <queue-output value="/work/main/evaluation/compare/intersection/yield/sumo/seed1.queue.xml"/>
        <queue-output.aggregation value="60"/>
        <queue-output.percentile value="95"/>
        <tripinfo-output value="/work/main/evaluation/compare/intersection/yield/sumo/seed1.tripinfo.xml"/>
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
        <device.ssm.file value="/work/main/evaluation/compare/intersection/yield/sumo/seed1.ssm.xml"/>
    </ssm_device>

    <random_number>
        <seed value="1"/>
    </random_number>

</libsumoConfiguration>
-->

<queue-export xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/queue_file.xsd">
    <interval begin="0.00" end="60.00">
        <edge id="N_in" samples="37" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="22.82" medianQueueLengthInMeters="22.28" percentileQueueLengthInMeters="22.69"/>
        <edge id="S_in" samples="27" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.24" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.23"/>
        <edge id="W_in" samples="6" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.21" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.19"/>
    </interval>
    <interval begin="60.00" end="120.00">
        <edge id=":C_5" samples="10" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="9.02" medianQueueLengthInMeters="8.67" percentileQueueLengthInMeters="8.98"/>
        <edge id=":C_8" samples="1" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="4.50" medianQueueLengthInMeters="4.50" percentileQueueLengthInMeters="4.50"/>
        <edge id=":C_13" samples="5" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.57" medianQueueLengthInMeters="20.39" percentileQueueLengthInMeters="20.55"/>
        <edge id="E_in" samples="61" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.23" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.17"/>
        <edge id="N_in" samples="71" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.26" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.21"/>
        <edge id="S_in" samples="85" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="13.84" medianQueueLengthInMeters="5.16" percentileQueueLengthInMeters="13.58"/>
        <edge id="W_in" samples="253" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="44.42" medianQueueLengthInMeters="12.69" percentileQueueLengthInMeters="39.73"/>
    </interval>
    <interval begin="120.00" end="180.00">
        <edge id="E_in" samples="145" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="14.66" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="14.56"/>
        <edge id="N_in" samples="183" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="36.51" medianQueueLengthInMeters="5.14" percentileQueueLengthInMeters="33.58"/>
        <edge id="S_in" samples="16" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.24" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.20"/>
        <edge id="W_in" samples="57" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="7.53" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="7.43"/>
    </interval>
    <interval begin="180.00" end="240.00">
        <edge id=":C_1" samples="9" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="15.08" medianQueueLengthInMeters="14.87" percentileQueueLengthInMeters="15.06"/>
        <edge id="E_in" samples="88" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="14.01" medianQueueLengthInMeters="5.96" percentileQueueLengthInMeters="13.50"/>
        <edge id="N_in" samples="104" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.71" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="18.38"/>
        <edge id="S_in" samples="24" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.24" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.23"/>
        <edge id="W_in" samples="23" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.23" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.16"/>
    </interval>
    <interval begin="240.00" end="300.00">
        <edge id=":C_0" samples="15" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="9.14" medianQueueLengthInMeters="8.87" percentileQueueLengthInMeters="9.08"/>
        <edge id=":C_4" samples="15" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.07" medianQueueLengthInMeters="10.94" percentileQueueLengthInMeters="11.02"/>
        <edge id=":C_9" samples="61" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.30" medianQueueLengthInMeters="15.94" percentileQueueLengthInMeters="19.96"/>
        <edge id="E_in" samples="364" maxQueueLengthInVehicles="4.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="3.85" maxQueueLengthInMeters="38.51" medianQueueLengthInMeters="16.18" percentileQueueLengthInMeters="37.27"/>
        <edge id="N_in" samples="211" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="27.85" medianQueueLengthInMeters="13.26" percentileQueueLengthInMeters="26.37"/>
        <edge id="S_in" samples="206" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="47.08" medianQueueLengthInMeters="5.24" percentileQueueLengthInMeters="29.33"/>
        <edge id="W_in" samples="48" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.24" medianQueueLengthInMeters="5.11" percentileQueueLengthInMeters="11.19"/>
    </interval>
    <interval begin="300.00" end="360.00">
        <edge id=":C_3" samples="3" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="18.79" medianQueueLengthInMeters="17.38" percentileQueueLengthInMeters="18.65"/>
        <edge id=":C_12" samples="10" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="8.58" medianQueueLengthInMeters="8.58" percentileQueueLengthInMeters="8.58"/>
        <edge id="E_in" samples="119" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.23" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.14"/>
        <edge id="N_in" samples="81" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="9.37" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.18"/>
        <edge id="S_in" samples="192" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="37.36" medianQueueLengthInMeters="6.67" percentileQueueLengthInMeters="28.45"/>
        <edge id="W_in" samples="23" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="8.40" medianQueueLengthInMeters="7.22" percentileQueueLengthInMeters="8.30"/>
    </interval>
    <interval begin="360.00" end="420.00">
        <edge id=":C_9" samples="12" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="15.12" medianQueueLengthInMeters="14.99" percentileQueueLengthInMeters="15.08"/>
        <edge id=":C_13" samples="16" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="15.12" medianQueueLengthInMeters="14.46" percentileQueueLengthInMeters="15.03"/>
        <edge id="E_in" samples="170" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="13.99" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="13.22"/>
        <edge id="N_in" samples="225" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="25.96" medianQueueLengthInMeters="12.64" percentileQueueLengthInMeters="21.17"/>
        <edge id="S_in" samples="446" maxQueueLengthInVehicles="4.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="4.00" maxQueueLengthInMeters="34.46" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="34.31"/>
        <edge id="W_in" samples="116" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="18.57" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="18.41"/>
    </interval>
    <interval begin="420.00" end="480.00">
        <edge id=":C_1" samples="9" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="14.84" medianQueueLengthInMeters="14.61" percentileQueueLengthInMeters="14.81"/>
        <edge id=":C_12" samples="8" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.33" medianQueueLengthInMeters="5.17" percentileQueueLengthInMeters="5.31"/>
        <edge id="E_in" samples="6" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.19" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.17"/>
        <edge id="N_in" samples="189" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="13.89" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="12.99"/>
        <edge id="S_in" samples="65" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.20" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.13"/>
        <edge id="W_in" samples="71" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.24" medianQueueLengthInMeters="5.08" percentileQueueLengthInMeters="5.16"/>
    </interval>
    <interval begin="480.00" end="540.00">
        <edge id=":C_1" samples="14" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="18.92" medianQueueLengthInMeters="18.86" percentileQueueLengthInMeters="18.89"/>
        <edge id="E_in" samples="120" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="13.80" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="13.13"/>
        <edge id="N_in" samples="173" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="25.21" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="13.31"/>
        <edge id="S_in" samples="97" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="13.92" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="13.41"/>
        <edge id="W_in" samples="234" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="17.90" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="13.90"/>
    </interval>
    <interval begin="540.00" end="600.00">
        <edge id=":C_9" samples="9" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.60" medianQueueLengthInMeters="20.42" percentileQueueLengthInMeters="20.56"/>
        <edge id=":C_13" samples="2" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.91" medianQueueLengthInMeters="20.84" percentileQueueLengthInMeters="20.90"/>
        <edge id="E_in" samples="268" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="24.85" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="24.10"/>
        <edge id="N_in" samples="221" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.62" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="13.43"/>
        <edge id="S_in" samples="134" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="32.59" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.13"/>
        <edge id="W_in" samples="108" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.22" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.11"/>
    </interval>
    <interval begin="600.00" end="660.00">
        <edge id=":C_0" samples="4" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.47" medianQueueLengthInMeters="11.31" percentileQueueLengthInMeters="11.46"/>
        <edge id=":C_3" samples="9" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.76" medianQueueLengthInMeters="19.72" percentileQueueLengthInMeters="19.76"/>
        <edge id=":C_7" samples="6" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="13.67" medianQueueLengthInMeters="13.54" percentileQueueLengthInMeters="13.65"/>
        <edge id=":C_9" samples="9" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.86" medianQueueLengthInMeters="20.63" percentileQueueLengthInMeters="20.83"/>
        <edge id=":C_15" samples="41" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="9.24" medianQueueLengthInMeters="9.16" percentileQueueLengthInMeters="9.20"/>
        <edge id="E_in" samples="255" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="29.59" medianQueueLengthInMeters="10.45" percentileQueueLengthInMeters="18.74"/>
        <edge id="N_in" samples="565" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="33.11" medianQueueLengthInMeters="15.11" percentileQueueLengthInMeters="22.72"/>
        <edge id="S_in" samples="839" maxQueueLengthInVehicles="4.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="4.00" maxQueueLengthInMeters="42.03" medianQueueLengthInMeters="16.66" percentileQueueLengthInMeters="38.15"/>
        <edge id="W_in" samples="383" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="17.90" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="16.38"/>
    </interval>
    <interval begin="660.00" end="720.00">
        <edge id=":C_0" samples="10" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="9.28" medianQueueLengthInMeters="9.02" percentileQueueLengthInMeters="9.25"/>
        <edge id=":C_1" samples="10" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="10.13" medianQueueLengthInMeters="10.03" percentileQueueLengthInMeters="10.10"/>
        <edge id=":C_5" samples="10" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="14.13" medianQueueLengthInMeters="14.04" percentileQueueLengthInMeters="14.11"/>
        <edge id=":C_7" samples="9" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.42" medianQueueLengthInMeters="20.05" percentileQueueLengthInMeters="20.39"/>
        <edge id=":C_9" samples="3" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="18.75" medianQueueLengthInMeters="18.65" percentileQueueLengthInMeters="18.74"/>
        <edge id=":C_11" samples="19" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="15.36" medianQueueLengthInMeters="15.22" percentileQueueLengthInMeters="15.28"/>
        <edge id=":C_12" samples="14" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="11.48" medianQueueLengthInMeters="9.59" percentileQueueLengthInMeters="11.43"/>
        <edge id=":C_13" samples="9" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.69" medianQueueLengthInMeters="20.64" percentileQueueLengthInMeters="20.68"/>
        <edge id="E_in" samples="185" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.21" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.12"/>
        <edge id="N_in" samples="427" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="37.92" medianQueueLengthInMeters="12.62" percentileQueueLengthInMeters="36.09"/>
        <edge id="S_in" samples="626" maxQueueLengthInVehicles="4.00" medianQueueLengthInVehicles="2.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="35.25" medianQueueLengthInMeters="16.11" percentileQueueLengthInMeters="32.58"/>
        <edge id="W_in" samples="55" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.25" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.14"/>
    </interval>
    <interval begin="720.00" end="780.00">
        <edge id=":C_1" samples="3" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.79" medianQueueLengthInMeters="20.66" percentileQueueLengthInMeters="20.77"/>
        <edge id=":C_3" samples="23" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="17.67" medianQueueLengthInMeters="17.54" percentileQueueLengthInMeters="17.66"/>
        <edge id=":C_4" samples="10" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="7.90" medianQueueLengthInMeters="7.68" percentileQueueLengthInMeters="7.87"/>
        <edge id=":C_9" samples="21" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="21.42" medianQueueLengthInMeters="20.56" percentileQueueLengthInMeters="21.32"/>
        <edge id=":C_11" samples="2" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.03" medianQueueLengthInMeters="18.89" percentileQueueLengthInMeters="19.01"/>
        <edge id="E_in" samples="198" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="17.68" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="16.60"/>
        <edge id="N_in" samples="170" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="22.82" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="22.66"/>
        <edge id="S_in" samples="125" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="9.54" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="9.38"/>
        <edge id="W_in" samples="229" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.22" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.12"/>
    </interval>
    <interval begin="780.00" end="840.00">
        <edge id="E_in" samples="61" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="7.51" medianQueueLengthInMeters="6.80" percentileQueueLengthInMeters="6.86"/>
        <edge id="N_in" samples="48" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="9.15" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.22"/>
        <edge id="S_in" samples="22" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.37" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.29"/>
        <edge id="W_in" samples="68" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="7.95" medianQueueLengthInMeters="5.11" percentileQueueLengthInMeters="7.88"/>
    </interval>
    <interval begin="840.00" end="900.00">
        <edge id=":C_5" samples="9" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="12.55" medianQueueLengthInMeters="12.32" percentileQueueLengthInMeters="12.52"/>
        <edge id=":C_7" samples="2" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="13.54" medianQueueLengthInMeters="13.50" percentileQueueLengthInMeters="13.53"/>
        <edge id="E_in" samples="328" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="17.90" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="15.54"/>
        <edge id="N_in" samples="573" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="24.57" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="19.49"/>
        <edge id="S_in" samples="287" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="17.49" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="13.56"/>
        <edge id="W_in" samples="303" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.90" maxQueueLengthInMeters="17.90" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="15.93"/>
    </interval>
    <interval begin="900.00" end="960.00">
        <edge id=":C_0" samples="1" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="10.85" medianQueueLengthInMeters="10.85" percentileQueueLengthInMeters="10.85"/>
        <edge id="E_in" samples="40" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.22" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.19"/>
        <edge id="N_in" samples="166" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="39.12" medianQueueLengthInMeters="7.07" percentileQueueLengthInMeters="38.46"/>
        <edge id="S_in" samples="189" maxQueueLengthInVehicles="3.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="3.00" maxQueueLengthInMeters="38.09" medianQueueLengthInMeters="22.34" percentileQueueLengthInMeters="37.94"/>
        <edge id="W_in" samples="61" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="18.73" medianQueueLengthInMeters="5.26" percentileQueueLengthInMeters="18.37"/>
    </interval>
    <interval begin="960.00" end="1020.00">
        <edge id=":C_9" samples="1" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="20.92" medianQueueLengthInMeters="20.92" percentileQueueLengthInMeters="20.92"/>
        <edge id=":C_13" samples="11" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="15.29" medianQueueLengthInMeters="15.19" percentileQueueLengthInMeters="15.26"/>
        <edge id=":C_15" samples="10" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="16.11" medianQueueLengthInMeters="15.76" percentileQueueLengthInMeters="16.08"/>
        <edge id="E_in" samples="32" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="10.52" medianQueueLengthInMeters="10.36" percentileQueueLengthInMeters="10.40"/>
        <edge id="N_in" samples="97" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="24.49" medianQueueLengthInMeters="6.85" percentileQueueLengthInMeters="24.41"/>
        <edge id="S_in" samples="21" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="10.86" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="10.75"/>
        <edge id="W_in" samples="19" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.23" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.20"/>
    </interval>
    <interval begin="1020.00" end="1080.00">
        <edge id=":C_1" samples="10" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.39" medianQueueLengthInMeters="19.08" percentileQueueLengthInMeters="19.35"/>
        <edge id=":C_11" samples="6" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="4.64" medianQueueLengthInMeters="4.56" percentileQueueLengthInMeters="4.63"/>
        <edge id=":C_15" samples="18" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="6.74" medianQueueLengthInMeters="6.15" percentileQueueLengthInMeters="6.67"/>
        <edge id="E_in" samples="86" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="8.20" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="8.09"/>
        <edge id="N_in" samples="60" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="10.27" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="10.10"/>
        <edge id="S_in" samples="60" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="13.90" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="13.53"/>
        <edge id="W_in" samples="45" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="13.20" medianQueueLengthInMeters="9.58" percentileQueueLengthInMeters="13.07"/>
    </interval>
    <interval begin="1080.00" end="1140.00">
        <edge id=":C_5" samples="8" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="19.15" medianQueueLengthInMeters="18.71" percentileQueueLengthInMeters="19.10"/>
        <edge id="E_in" samples="12" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.19" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.18"/>
        <edge id="N_in" samples="53" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="13.58" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="13.25"/>
        <edge id="S_in" samples="48" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.23" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.22"/>
        <edge id="W_in" samples="9" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.17" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.15"/>
    </interval>
    <interval begin="1140.00" end="1200.00">
        <edge id="E_in" samples="6" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.23" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.21"/>
        <edge id="N_in" samples="81" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="6.58" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="6.43"/>
        <edge id="S_in" samples="94" maxQueueLengthInVehicles="2.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="2.00" maxQueueLengthInMeters="27.64" medianQueueLengthInMeters="8.65" percentileQueueLengthInMeters="27.12"/>
        <edge id="W_in" samples="88" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.25" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.18"/>
    </interval>
    <interval begin="1200.00" end="1236.10">
        <edge id=":C_15" samples="1" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="17.84" medianQueueLengthInMeters="17.84" percentileQueueLengthInMeters="17.84"/>
        <edge id="N_in" samples="12" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.22" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.20"/>
        <edge id="W_in" samples="6" maxQueueLengthInVehicles="1.00" medianQueueLengthInVehicles="1.00" percentileQueueLengthInVehicles="1.00" maxQueueLengthInMeters="5.25" medianQueueLengthInMeters="5.10" percentileQueueLengthInMeters="5.22"/>
    </interval>
</queue-export>
