<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-17T09:45:11.098118+00:00 by Eclipse SUMO libsumo 1.28.0
<libsumoConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/libsumoConfiguration.xsd">

    <input>
        <net-file value="/tmp/wtcmp/networks/roundabout.net.xml"/>
        <route-files value="/tmp/wtcmp/routes/roundabout.rou.xml,/tmp/mach3-sumo-3kg6wgx9/roundabout.background.rou.xml"/>
    </input>

    <output>
        <queue-output value="/tmp/wtcmp/evaluation/compare/roundabout/mach3/sumo/seed4.queue.xml"/>
        <queue-output.aggregation value="60"/>
        <queue-output.percentile value="95"/>
        <tripinfo-output value="/tmp/wtcmp/evaluation/compare/roundabout/mach3/sumo/seed4.tripinfo.xml"/>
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
        <device.ssm.file value="/tmp/wtcmp/evaluation/compare/roundabout/mach3/sumo/seed4.ssm.xml"/>
    </ssm_device>

    <random_number>
        <seed value="4"/>
    </random_number>

</libsumoConfiguration>
-->

<SSMLog>
    <conflict begin="157.10" end="166.30" ego="bg_r_W_in_N_out.2" foe="bg_r_E_in_W_out.4">
        <minTTC time="159.90" position="35.19,10.49" type="6" value="2.51" speed="15.70"/>
        <maxDRAC time="159.80" position="35.19,10.49" type="6" value="3.09" speed="15.76"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="139.00" end="191.90" ego="av30" foe="av34">
        <minTTC time="168.60" position="-35.70,18.51" type="3" value="0.73" speed="0.33"/>
        <maxDRAC time="168.50" position="-35.68,18.54" type="3" value="2.68" speed="0.32"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="139.60" end="191.90" ego="av34" foe="av30">
        <minTTC time="168.60" position="-35.70,18.51" type="2" value="0.73" speed="4.05"/>
        <maxDRAC time="168.50" position="-35.68,18.54" type="2" value="2.68" speed="4.38"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="157.10" end="165.40" ego="bg_r_E_in_W_out.4" foe="bg_r_W_in_N_out.2">
        <minTTC time="159.90" position="35.19,10.49" type="7" value="2.51" speed="10.07"/>
        <maxDRAC time="159.80" position="35.19,10.49" type="7" value="3.09" speed="10.52"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="177.40" end="189.70" ego="bg_r_W_in_E_out.3" foe="av44">
        <minTTC time="183.50" position="36.13,-17.67" type="2" value="1.27" speed="4.78"/>
        <maxDRAC time="183.50" position="36.13,-17.67" type="2" value="1.52" speed="4.78"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="177.40" end="193.00" ego="av44" foe="bg_r_W_in_E_out.3">
        <minTTC time="183.50" position="36.13,-17.67" type="3" value="1.27" speed="0.94"/>
        <maxDRAC time="183.50" position="36.13,-17.67" type="3" value="1.52" speed="0.94"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="200.50" end="229.70" ego="bg_r_E_in_W_out.4" foe="av44">
        <minTTC time="212.60" position="-32.61,23.57" type="3" value="0.82" speed="0.94"/>
        <maxDRAC time="212.50" position="-32.55,23.65" type="3" value="2.08" speed="1.02"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="200.50" end="229.70" ego="av44" foe="bg_r_E_in_W_out.4">
        <minTTC time="212.60" position="-32.61,23.57" type="2" value="0.82" speed="4.27"/>
        <maxDRAC time="212.50" position="-32.55,23.65" type="2" value="2.08" speed="4.60"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="183.20" end="256.10" ego="av56" foe="bg_r_E_in_N_out.5">
        <minTTC time="256.10" position="22.94,33.08" type="111" value="0.00" speed="4.41"/>
        <maxDRAC time="256.00" position="22.95,33.07" type="2" value="149.63" speed="5.18"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="183.20" end="256.10" ego="bg_r_E_in_N_out.5" foe="av56">
        <minTTC time="256.10" position="22.94,33.08" type="111" value="0.00" speed="0.18"/>
        <maxDRAC time="256.00" position="22.95,33.07" type="3" value="149.63" speed="0.20"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="280.40" end="325.30" ego="av84" foe="av81">
        <minTTC time="310.50" position="7.92,39.64" type="2" value="1.20" speed="6.93"/>
        <maxDRAC time="303.40" position="31.62,24.86" type="2" value="2.50" speed="7.51"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="280.40" end="330.20" ego="av81" foe="av84">
        <minTTC time="310.50" position="7.92,39.64" type="3" value="1.20" speed="1.56"/>
        <maxDRAC time="303.40" position="31.62,24.86" type="3" value="2.50" speed="0.56"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="293.20" end="372.20" ego="av83" foe="av90">
        <minTTC time="298.30" position="-5.25,77.15" type="3" value="1.36" speed="0.13"/>
        <maxDRAC time="298.20" position="-5.25,77.16" type="3" value="2.71" speed="0.09"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="293.20" end="372.20" ego="av90" foe="av83">
        <minTTC time="298.30" position="-5.25,77.15" type="2" value="1.36" speed="7.38"/>
        <maxDRAC time="298.20" position="-5.25,77.16" type="2" value="2.71" speed="7.67"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
</SSMLog>
