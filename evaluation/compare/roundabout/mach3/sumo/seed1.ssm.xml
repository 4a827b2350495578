<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-20T01:05:46.390873+00:00 by Eclipse SUMO libsumo 1.28.0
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

<SSMLog>
    <conflict begin="95.40" end="117.50" ego="bg_r_S_in_E_out.2" foe="bg_r_W_in_E_out.2">
        <minTTC time="98.50" position="33.11,-22.89" type="3" value="1.73" speed="0.11"/>
        <maxDRAC time="97.40" position="32.98,-23.09" type="3" value="3.23" speed="0.36"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="95.40" end="117.50" ego="bg_r_W_in_E_out.2" foe="bg_r_S_in_E_out.2">
        <minTTC time="98.50" position="33.11,-22.89" type="2" value="1.73" speed="8.14"/>
        <maxDRAC time="97.40" position="32.98,-23.09" type="2" value="3.23" speed="13.09"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="211.50" end="223.20" ego="av37" foe="bg_r_S_in_W_out.4">
        <minTTC time="215.30" position="-31.95,24.43" type="2" value="1.32" speed="5.54"/>
        <maxDRAC time="215.30" position="-31.95,24.43" type="2" value="1.89" speed="5.54"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="211.50" end="223.20" ego="bg_r_S_in_W_out.4" foe="av37">
        <minTTC time="215.30" position="-31.95,24.43" type="3" value="1.32" speed="0.56"/>
        <maxDRAC time="215.30" position="-31.95,24.43" type="3" value="1.89" speed="0.56"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
</SSMLog>
