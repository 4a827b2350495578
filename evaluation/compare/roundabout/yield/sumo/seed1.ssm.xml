<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-20T01:04:45.593586+00:00 by Eclipse SUMO libsumo 1.28.0
<libsumoConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/libsumoConfiguration.xsd">

    <input>
        <net-file value="/work/main/networks/roundabout.net.xml"/>
        <route-files value="/work/main/routes/roundabout.rou.xml,/tmp/mach3-sumo-8o4wk21e/roundabout.background.rou.xml"/>
    </input>

    <output>
        <queue-output value="/work/main/evaluation/compare/roundabout/yield/sumo/seed1.queue.xml"/>
        <queue-output.aggregation value="60"/>
        <queue-output.percentile value="95"/>
        <tripinfo-output value="/work/main/evaluation/compare/roundabout/yield/sumo/seed1.tripinfo.xml"/>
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
        <device.ssm.file value="/work/main/evaluation/compare/roundabout/yield/sumo/seed1.ssm.xml"/>
    </ssm_device>

    <random_number>
        <seed value="1"/>
    </random_number>

</libsumoConfiguration>
-->

<SSMLog>
    <conflict begin="35.10" end="58.20" ego="bg_r_S_in_W_out.0" foe="av0">
        <minTTC time="40.70" position="-37.86,13.69" type="3" value="1.13" speed="2.71"/>
        <maxDRAC time="39.40" position="-37.03,15.68" type="3" value="2.50" speed="0.00"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="35.10" end="58.20" ego="av0" foe="bg_r_S_in_W_out.0">
        <minTTC time="40.70" position="-37.86,13.69" type="2" value="1.13" speed="6.75"/>
        <maxDRAC time="39.40" position="-37.03,15.68" type="2" value="2.50" speed="7.81"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="89.40" end="113.40" ego="bg_r_S_in_N_out.2" foe="av18">
        <minTTC time="95.60" position="14.38,37.58" type="3" value="1.05" speed="2.30"/>
        <maxDRAC time="94.90" position="15.54,37.09" type="3" value="2.96" speed="0.74"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="89.40" end="113.40" ego="av18" foe="bg_r_S_in_N_out.2">
        <minTTC time="95.60" position="14.38,37.58" type="2" value="1.05" speed="6.62"/>
        <maxDRAC time="94.90" position="15.54,37.09" type="2" value="2.96" speed="7.80"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="124.50" end="139.40" ego="bg_r_N_in_S_out.3" foe="av24">
        <minTTC time="129.00" position="-15.54,-37.09" type="3" value="1.21" speed="0.88"/>
        <maxDRAC time="128.90" position="-15.62,-37.06" type="3" value="2.91" speed="0.63"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="124.50" end="139.40" ego="av24" foe="bg_r_N_in_S_out.3">
        <minTTC time="129.00" position="-15.54,-37.09" type="2" value="1.21" speed="7.61"/>
        <maxDRAC time="128.90" position="-15.62,-37.06" type="2" value="2.91" speed="7.79"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="141.40" end="157.40" ego="bg_r_W_in_N_out.3" foe="av37">
        <minTTC time="148.10" position="15.68,37.03" type="3" value="1.26" speed="0.00"/>
        <maxDRAC time="148.10" position="15.68,37.03" type="3" value="3.09" speed="0.00"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="146.70" end="167.70" ego="av42" foe="av34">
        <minTTC time="153.90" position="38.81,10.66" type="7" value="1.29" speed="6.44"/>
        <maxDRAC time="153.80" position="38.81,10.66" type="7" value="3.05" speed="6.44"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="146.70" end="164.40" ego="av34" foe="av42">
        <minTTC time="153.90" position="38.81,10.66" type="6" value="1.29" speed="7.70"/>
        <maxDRAC time="153.80" position="38.81,10.66" type="6" value="3.05" speed="8.09"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="141.40" end="153.20" ego="av37" foe="bg_r_W_in_N_out.3">
        <minTTC time="148.10" position="15.68,37.03" type="2" value="1.26" speed="7.81"/>
        <maxDRAC time="148.10" position="15.68,37.03" type="2" value="3.09" speed="7.81"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="200.00" end="221.00" ego="bg_r_E_in_S_out.5" foe="av49">
        <minTTC time="204.20" position="-24.12,-32.19" type="3" value="1.10" speed="1.54"/>
        <maxDRAC time="204.10" position="-24.25,-32.09" type="3" value="2.93" speed="1.28"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="200.00" end="221.00" ego="av49" foe="bg_r_E_in_S_out.5">
        <minTTC time="204.20" position="-24.12,-32.19" type="2" value="1.10" speed="7.50"/>
        <maxDRAC time="204.10" position="-24.25,-32.09" type="2" value="2.93" speed="7.78"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="222.40" end="243.90" ego="bg_r_W_in_E_out.5" foe="av60">
        <minTTC time="234.50" position="37.03,-15.68" type="3" value="1.15" speed="0.00"/>
        <maxDRAC time="234.50" position="37.03,-15.68" type="3" value="3.40" speed="0.00"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="222.40" end="239.60" ego="av60" foe="bg_r_W_in_E_out.5">
        <minTTC time="234.50" position="37.03,-15.68" type="2" value="1.15" speed="7.81"/>
        <maxDRAC time="234.50" position="37.03,-15.68" type="2" value="3.40" speed="7.81"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="278.80" end="290.50" ego="av79" foe="bg_r_S_in_W_out.6">
        <minTTC time="285.40" position="-37.03,15.68" type="2" value="1.24" speed="6.15"/>
        <maxDRAC time="285.40" position="-37.03,15.68" type="2" value="2.47" speed="6.15"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="278.80" end="294.70" ego="bg_r_S_in_W_out.6" foe="av79">
        <minTTC time="285.40" position="-37.03,15.68" type="3" value="1.24" speed="0.00"/>
        <maxDRAC time="285.40" position="-37.03,15.68" type="3" value="2.47" speed="0.00"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
</SSMLog>
