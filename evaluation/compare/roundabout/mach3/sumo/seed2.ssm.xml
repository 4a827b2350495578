<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-20T01:06:37.732923+00:00 by Eclipse SUMO libsumo 1.28.0
<libsumoConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/libsumoConfiguration.xsd">

    <input>
        <net-file value="/work/main/networks/roundabout.net.xml"/>
        <route-files value="/work/main/routes/roundabout.rou.xml,/tmp/mach3-sumo-qwl_4ot3/roundabout.background.rou.xml"/>
    </input>

    <output>
        <queue-output value="/work/main/evaluation/compare/roundabout/mach3/sumo/seed2.queue.xml"/>
        <queue-output.aggregation value="60"/>
        <queue-output.percentile value="95"/>
        <tripinfo-output value="/work/main/evaluation/compare/roundabout/mach3/sumo/seed2.tripinfo.xml"/>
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
        <device.ssm.file value="/work/main/evaluation/compare/roundabout/mach3/sumo/seed2.ssm.xml"/>
    </ssm_device>

    <random_number>
        <seed value="2"/>
    </random_number>

</libsumoConfiguration>
-->

<SSMLog>
    <conflict begin="218.90" end="228.70" ego="bg_r_S_in_W_out.5" foe="av69">
        <minTTC time="222.90" position="-36.93,15.92" type="2" value="1.43" speed="6.63"/>
        <maxDRAC time="222.00" position="-36.35,17.25" type="2" value="2.50" speed="10.90"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="218.90" end="232.80" ego="av69" foe="bg_r_S_in_W_out.5">
        <minTTC time="222.90" position="-36.93,15.92" type="3" value="1.43" speed="0.05"/>
        <maxDRAC time="222.00" position="-36.35,17.25" type="3" value="2.50" speed="2.05"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
</SSMLog>
