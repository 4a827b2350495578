<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-20T01:05:25.193614+00:00 by Eclipse SUMO libsumo 1.28.0
<libsumoConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/libsumoConfiguration.xsd">

    <input>
        <net-file value="/work/main/networks/roundabout.net.xml"/>
        <route-files value="/work/main/routes/roundabout.rou.xml,/tmp/mach3-sumo-8o4wk21e/roundabout.background.rou.xml"/>
    </input>

    <output>
        <queue-output value="/work/main/evaluation/compare/roundabout/yield/sumo/seed4.queue.xml"/>
        <queue-output.aggregation value="60"/>
        <queue-output.percentile value="95"/>
        <tripinfo-output value="/work/main/evaluation/compare/roundabout/yield/sumo/seed4.tripinfo.xml"/>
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
        <device.ssm.file value="/work/main/evaluation/compare/roundabout/yield/sumo/seed4.ssm.xml"/>
    </ssm_device>

    <random_number>
        <seed value="4"/>
    </random_number>

</libsumoConfiguration>
-->

<SSMLog>
    <conflict begin="163.90" end="183.90" ego="bg_r_N_in_E_out.4" foe="av44">
        <minTTC time="174.80" position="37.00,-15.75" type="3" value="1.29" speed="1.14"/>
        <maxDRAC time="174.80" position="37.00,-15.75" type="3" value="1.98" speed="1.14"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="176.50" end="192.10" ego="bg_r_E_in_S_out.4" foe="av35">
        <minTTC time="182.50" position="-14.15,-37.67" type="3" value="1.16" speed="2.47"/>
        <maxDRAC time="181.60" position="-15.61,-37.06" type="3" value="2.61" speed="0.51"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="176.50" end="192.10" ego="av35" foe="bg_r_E_in_S_out.4">
        <minTTC time="182.50" position="-14.15,-37.67" type="2" value="1.16" speed="6.84"/>
        <maxDRAC time="181.60" position="-15.61,-37.06" type="2" value="2.61" speed="7.81"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="163.90" end="179.90" ego="av44" foe="bg_r_N_in_E_out.4">
        <minTTC time="174.80" position="37.00,-15.75" type="2" value="1.29" speed="6.23"/>
        <maxDRAC time="174.80" position="37.00,-15.75" type="2" value="1.98" speed="6.23"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
</SSMLog>
