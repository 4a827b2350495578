<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-20T01:05:07.786096+00:00 by Eclipse SUMO libsumo 1.28.0
<libsumoConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/libsumoConfiguration.xsd">

    <input>
        <net-file value="/work/main/networks/roundabout.net.xml"/>
        <route-files value="/work/main/routes/roundabout.rou.xml,/tmp/mach3-sumo-1_1xdyg_/roundabout.background.rou.xml"/>
    </input>

    <output>
        <queue-output value="/work/main/evaluation/compare/roundabout/yield/sumo/seed3.queue.xml"/>
        <queue-output.aggregation value="60"/>
        <queue-output.percentile value="95"/>
        <tripinfo-output value="/work/main/evaluation/compare/roundabout/yield/sumo/seed3.tripinfo.xml"/>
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
        <device.ssm.file value="/work/main/evaluation/compare/roundabout/yield/sumo/seed3.ssm.xml"/>
    </ssm_device>

    <random_number>
        <seed value="3"/>
    </random_number>

</libsumoConfiguration>
-->

<SSMLog>
    <conflict begin="53.60" end="78.40" ego="bg_r_S_in_N_out.1" foe="bg_r_E_in_N_out.1">
        <minTTC time="59.50" position="15.68,37.03" type="3" value="1.35" speed="0.00"/>
        <maxDRAC time="59.50" position="15.68,37.03" type="3" value="1.78" speed="0.00"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="53.60" end="78.40" ego="bg_r_E_in_N_out.1" foe="bg_r_S_in_N_out.1">
        <minTTC time="59.50" position="15.68,37.03" type="2" value="1.35" speed="4.80"/>
        <maxDRAC time="59.50" position="15.68,37.03" type="2" value="1.78" speed="4.80"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="144.30" end="159.20" ego="bg_r_W_in_N_out.3" foe="bg_r_E_in_W_out.3">
        <minTTC time="150.00" position="15.68,37.03" type="3" value="1.46" speed="0.00"/>
        <maxDRAC time="150.00" position="15.68,37.03" type="3" value="1.97" speed="0.00"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="144.30" end="155.10" ego="bg_r_E_in_W_out.3" foe="bg_r_W_in_N_out.3">
        <minTTC time="150.00" position="15.68,37.03" type="2" value="1.46" speed="5.72"/>
        <maxDRAC time="150.00" position="15.68,37.03" type="2" value="1.97" speed="5.72"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="166.30" end="180.90" ego="bg_r_W_in_E_out.4" foe="av35">
        <minTTC time="171.40" position="37.03,-15.68" type="3" value="1.31" speed="0.00"/>
        <maxDRAC time="171.40" position="37.03,-15.68" type="3" value="2.98" speed="0.00"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="166.30" end="176.50" ego="av35" foe="bg_r_W_in_E_out.4">
        <minTTC time="171.40" position="37.03,-15.68" type="2" value="1.31" speed="7.81"/>
        <maxDRAC time="171.40" position="37.03,-15.68" type="2" value="2.98" speed="7.81"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="234.00" end="252.50" ego="bg_r_W_in_N_out.6" foe="av55">
        <minTTC time="239.90" position="15.32,37.18" type="3" value="0.65" speed="1.20"/>
        <maxDRAC time="239.70" position="15.54,37.09" type="3" value="4.91" speed="0.75"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="234.00" end="252.50" ego="av55" foe="bg_r_W_in_N_out.6">
        <minTTC time="239.90" position="15.32,37.18" type="2" value="0.65" speed="7.02"/>
        <maxDRAC time="239.70" position="15.54,37.09" type="2" value="4.91" speed="7.78"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="279.80" end="295.50" ego="bg_r_N_in_S_out.7" foe="av73">
        <minTTC time="286.10" position="-15.68,-37.03" type="3" value="1.30" speed="0.00"/>
        <maxDRAC time="286.10" position="-15.68,-37.03" type="3" value="2.99" speed="0.00"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="279.80" end="291.20" ego="av73" foe="bg_r_N_in_S_out.7">
        <minTTC time="286.10" position="-15.68,-37.03" type="2" value="1.30" speed="7.81"/>
        <maxDRAC time="286.10" position="-15.68,-37.03" type="2" value="2.99" speed="7.81"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="303.10" end="330.70" ego="bg_r_W_in_N_out.7" foe="av75">
        <minTTC time="316.90" position="14.13,37.68" type="3" value="0.82" speed="2.56"/>
        <maxDRAC time="316.20" position="15.44,37.13" type="3" value="3.46" speed="0.96"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="316.70" end="334.10" ego="bg_r_W_in_E_out.8" foe="av86">
        <minTTC time="324.70" position="37.03,-15.68" type="3" value="1.11" speed="0.00"/>
        <maxDRAC time="324.70" position="37.03,-15.68" type="3" value="3.50" speed="0.00"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="308.90" end="330.70" ego="av75" foe="bg_r_W_in_N_out.7">
        <minTTC time="316.90" position="14.13,37.68" type="2" value="0.82" speed="6.35"/>
        <maxDRAC time="316.20" position="15.44,37.13" type="2" value="3.46" speed="7.75"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="316.70" end="329.80" ego="av86" foe="bg_r_W_in_E_out.8">
        <minTTC time="324.70" position="37.03,-15.68" type="2" value="1.11" speed="7.81"/>
        <maxDRAC time="324.70" position="37.03,-15.68" type="2" value="3.50" speed="7.81"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="330.50" end="359.90" ego="av87" foe="bg_r_E_in_N_out.9">
        <minTTC time="332.80" position="38.81,10.66" type="7" value="2.13" speed="7.03"/>
        <maxDRAC time="332.80" position="38.81,10.66" type="7" value="3.08" speed="7.03"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="330.50" end="359.90" ego="bg_r_E_in_N_out.9" foe="av87">
        <minTTC time="332.80" position="38.81,10.66" type="6" value="2.13" speed="13.14"/>
        <maxDRAC time="332.80" position="38.81,10.66" type="6" value="3.08" speed="13.14"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
</SSMLog>
