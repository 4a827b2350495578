<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-20T01:07:17.619558+00:00 by Eclipse SUMO libsumo 1.28.0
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

<SSMLog>
    <conflict begin="101.10" end="121.40" ego="bg_r_E_in_W_out.2" foe="bg_r_N_in_W_out.2">
        <minTTC time="107.00" position="-37.03,15.68" type="3" value="1.24" speed="0.00"/>
        <maxDRAC time="107.00" position="-37.03,15.68" type="3" value="1.18" speed="0.00"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="101.10" end="121.40" ego="bg_r_N_in_W_out.2" foe="bg_r_E_in_W_out.2">
        <minTTC time="107.00" position="-37.03,15.68" type="2" value="1.24" speed="2.92"/>
        <maxDRAC time="107.00" position="-37.03,15.68" type="2" value="1.18" speed="2.92"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="137.00" end="154.60" ego="bg_r_E_in_W_out.3" foe="av32">
        <minTTC time="144.60" position="-37.03,15.68" type="3" value="0.97" speed="0.00"/>
        <maxDRAC time="144.60" position="-37.03,15.68" type="3" value="2.29" speed="0.00"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="137.00" end="149.70" ego="av32" foe="bg_r_E_in_W_out.3">
        <minTTC time="144.60" position="-37.03,15.68" type="2" value="0.97" speed="4.46"/>
        <maxDRAC time="144.60" position="-37.03,15.68" type="2" value="2.29" speed="4.46"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="182.00" end="210.30" ego="bg_r_W_in_N_out.3" foe="av41">
        <minTTC time="188.10" position="29.74,27.07" type="3" value="1.49" speed="0.82"/>
        <maxDRAC time="187.80" position="29.89,26.91" type="3" value="1.10" speed="0.52"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="182.00" end="207.00" ego="av41" foe="bg_r_W_in_N_out.3">
        <minTTC time="188.10" position="29.74,27.07" type="2" value="1.49" speed="3.75"/>
        <maxDRAC time="187.80" position="29.89,26.91" type="2" value="1.10" speed="3.93"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="271.60" end="294.20" ego="bg_r_E_in_W_out.5" foe="av65">
        <minTTC time="280.20" position="-37.03,15.68" type="3" value="1.23" speed="0.00"/>
        <maxDRAC time="280.20" position="-37.03,15.68" type="3" value="1.70" speed="0.00"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="271.60" end="294.20" ego="av65" foe="bg_r_E_in_W_out.5">
        <minTTC time="280.20" position="-37.03,15.68" type="2" value="1.23" speed="4.17"/>
        <maxDRAC time="280.20" position="-37.03,15.68" type="2" value="1.70" speed="4.17"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
</SSMLog>
