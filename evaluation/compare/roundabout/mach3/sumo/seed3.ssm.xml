<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-20T01:06:39.069631+00:00 by Eclipse SUMO libsumo 1.28.0
<libsumoConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/libsumoConfiguration.xsd">

    <input>
        <net-file value="/work/main/networks/roundabout.net.xml"/>
        <route-files value="/work/main/routes/roundabout.rou.xml,/tmp/mach3-sumo-qlffqhks/roundabout.background.rou.xml"/>
    </input>

    <output>
        <queue-output value="/work/main/evaluation/compare/roundabout/mach3/sumo/seed3.queue.xml"/>
        <queue-output.aggregation value="60"/>
        <queue-output.percentile value="95"/>
        <tripinfo-output value="/work/main/evaluation/compare/roundabout/mach3/sumo/seed3.tripinfo.xml"/>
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
        <device.ssm.file value="/work/main/evaluation/compare/roundabout/mach3/sumo/seed3.ssm.xml"/>
    </ssm_device>

    <random_number>
        <seed value="3"/>
    </random_number>

</libsumoConfiguration>
-->

<SSMLog>
    <conflict begin="161.60" end="188.60" ego="bg_r_W_in_N_out.3" foe="bg_r_W_in_N_out.4">
        <minTTC time="173.30" position="15.68,37.03" type="3" value="1.24" speed="0.00"/>
        <maxDRAC time="161.60" position="30.18,-20.97" type="3" value="1.69" speed="0.00"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="161.60" end="188.60" ego="bg_r_W_in_N_out.4" foe="bg_r_W_in_N_out.3">
        <minTTC time="173.30" position="15.68,37.03" type="2" value="1.24" speed="3.78"/>
        <maxDRAC time="161.60" position="30.18,-20.97" type="2" value="1.69" speed="12.98"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="188.60" end="202.50" ego="bg_r_S_in_W_out.4" foe="bg_r_E_in_S_out.5">
        <minTTC time="190.20" position="35.19,10.49" type="6" value="2.57" speed="10.58"/>
        <maxDRAC time="189.90" position="35.19,10.49" type="6" value="3.06" speed="10.55"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="153.00" end="208.70" ego="bg_r_E_in_S_out.3" foe="bg_r_E_in_S_out.4">
        <minTTC time="195.50" position="-15.68,-37.03" type="3" value="1.13" speed="0.00"/>
        <maxDRAC time="153.20" position="72.82,1.75" type="3" value="2.31" speed="0.00"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="153.00" end="208.70" ego="bg_r_E_in_S_out.4" foe="bg_r_E_in_S_out.3">
        <minTTC time="195.50" position="-15.68,-37.03" type="2" value="1.13" speed="3.77"/>
        <maxDRAC time="153.20" position="72.82,1.75" type="2" value="2.31" speed="14.69"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="188.60" end="200.90" ego="bg_r_E_in_S_out.5" foe="bg_r_S_in_W_out.4">
        <minTTC time="190.20" position="35.19,10.49" type="7" value="2.57" speed="14.82"/>
        <maxDRAC time="189.90" position="35.19,10.49" type="7" value="3.06" speed="16.16"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="248.90" end="267.70" ego="bg_r_E_in_W_out.6" foe="av57">
        <minTTC time="257.10" position="-37.03,15.68" type="3" value="1.16" speed="0.00"/>
        <maxDRAC time="257.10" position="-37.03,15.68" type="3" value="2.62" speed="0.00"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="248.90" end="262.20" ego="av57" foe="bg_r_E_in_W_out.6">
        <minTTC time="257.10" position="-37.03,15.68" type="2" value="1.16" speed="6.06"/>
        <maxDRAC time="257.10" position="-37.03,15.68" type="2" value="2.62" speed="6.06"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
</SSMLog>
