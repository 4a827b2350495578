<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-20T01:05:46.105590+00:00 by Eclipse SUMO libsumo 1.28.0
<libsumoConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/libsumoConfiguration.xsd">

    <input>
        <net-file value="/work/main/networks/roundabout.net.xml"/>
        <route-files value="/work/main/routes/roundabout.rou.xml,/tmp/mach3-sumo-qlffqhks/roundabout.background.rou.xml"/>
    </input>

    <output>
        <queue-output value="/work/main/evaluation/compare/roundabout/mach3/sumo/seed0.queue.xml"/>
        <queue-output.aggregation value="60"/>
        <queue-output.percentile value="95"/>
        <tripinfo-output value="/work/main/evaluation/compare/roundabout/mach3/sumo/seed0.tripinfo.xml"/>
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
        <device.ssm.file value="/work/main/evaluation/compare/roundabout/mach3/sumo/seed0.ssm.xml"/>
    </ssm_device>

    <random_number>
        <seed value="0"/>
    </random_number>

</libsumoConfiguration>
-->

<SSMLog>
    <conflict begin="64.80" end="85.80" ego="bg_r_S_in_N_out.1" foe="av17">
        <minTTC time="72.20" position="31.09,25.54" type="3" value="1.32" speed="1.00"/>
        <maxDRAC time="72.10" position="31.16,25.45" type="3" value="1.94" speed="0.89"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="64.80" end="81.50" ego="av17" foe="bg_r_S_in_N_out.1">
        <minTTC time="72.20" position="31.09,25.54" type="2" value="1.32" speed="5.84"/>
        <maxDRAC time="72.10" position="31.16,25.45" type="2" value="1.94" speed="6.05"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="232.50" end="258.00" ego="bg_r_N_in_S_out.6" foe="av50">
        <minTTC time="238.30" position="-15.68,-37.03" type="3" value="1.12" speed="0.02"/>
        <maxDRAC time="238.30" position="-15.68,-37.03" type="3" value="1.95" speed="0.02"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="232.50" end="258.00" ego="av50" foe="bg_r_N_in_S_out.6">
        <minTTC time="238.30" position="-15.68,-37.03" type="2" value="1.12" speed="4.39"/>
        <maxDRAC time="238.30" position="-15.68,-37.03" type="2" value="1.95" speed="4.39"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="289.40" end="303.40" ego="bg_r_E_in_W_out.7" foe="av84">
        <minTTC time="289.40" position="-39.86,8.32" type="2" value="1.41" speed="8.40"/>
        <maxDRAC time="289.40" position="-39.86,8.32" type="2" value="2.54" speed="8.40"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="285.20" end="303.40" ego="av84" foe="bg_r_E_in_W_out.7">
        <minTTC time="289.40" position="-39.86,8.32" type="3" value="1.41" speed="1.25"/>
        <maxDRAC time="289.40" position="-39.86,8.32" type="3" value="2.54" speed="1.25"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
</SSMLog>
