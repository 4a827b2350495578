<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-17T09:44:35.993628+00:00 by Eclipse SUMO libsumo 1.28.0
<libsumoConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/libsumoConfiguration.xsd">

    <input>
        <net-file value="/tmp/wtcmp/networks/roundabout.net.xml"/>
        <route-files value="/tmp/wtcmp/routes/roundabout.rou.xml,/tmp/mach3-sumo-40n5tgem/roundabout.background.rou.xml"/>
    </input>

    <output>
        <queue-output value="/tmp/wtcmp/evaluation/compare/roundabout/mach3/sumo/seed1.queue.xml"/>
        <queue-output.aggregation value="60"/>
        <queue-output.percentile value="95"/>
        <tripinfo-output value="/tmp/wtcmp/evaluation/compare/roundabout/mach3/sumo/seed1.tripinfo.xml"/>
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
        <device.ssm.file value="/tmp/wtcmp/evaluation/compare/roundabout/mach3/sumo/seed1.ssm.xml"/>
    </ssm_device>

    <random_number>
        <seed value="1"/>
    </random_number>

</libsumoConfiguration>
-->

<SSMLog>
    <conflict begin="95.30" end="117.70" ego="bg_r_S_in_E_out.2" foe="bg_r_W_in_E_out.2">
        <minTTC time="98.50" position="33.07,-22.95" type="3" value="1.75" speed="0.20"/>
        <maxDRAC time="97.40" position="32.83,-23.29" type="3" value="3.12" speed="0.60"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="95.30" end="117.70" ego="bg_r_W_in_E_out.2" foe="bg_r_S_in_E_out.2">
        <minTTC time="98.50" position="33.07,-22.95" type="2" value="1.75" speed="8.04"/>
        <maxDRAC time="97.40" position="32.83,-23.29" type="2" value="3.12" speed="13.00"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="137.00" end="159.20" ego="av39" foe="av34">
        <minTTC time="150.20" position="35.44,-19.01" type="2" value="1.48" speed="6.95"/>
        <maxDRAC time="150.20" position="35.44,-19.01" type="2" value="2.28" speed="6.95"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="137.00" end="159.20" ego="av34" foe="av39">
        <minTTC time="150.20" position="35.44,-19.01" type="3" value="1.48" speed="0.17"/>
        <maxDRAC time="150.20" position="35.44,-19.01" type="3" value="2.28" speed="0.17"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="168.10" end="181.80" ego="bg_r_N_in_S_out.3" foe="bg_r_N_in_E_out.3">
        <minTTC time="172.50" position="-15.68,-37.03" type="3" value="1.41" speed="0.00"/>
        <maxDRAC time="172.50" position="-15.68,-37.03" type="3" value="2.29" speed="0.00"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="168.10" end="177.60" ego="bg_r_N_in_E_out.3" foe="bg_r_N_in_S_out.3">
        <minTTC time="172.50" position="-15.68,-37.03" type="2" value="1.41" speed="6.45"/>
        <maxDRAC time="172.50" position="-15.68,-37.03" type="2" value="2.29" speed="6.45"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="202.40" end="213.00" ego="av55" foe="av52">
        <minTTC time="213.00" position="10.66,-38.81" type="7" value="0.97" speed="7.05"/>
        <maxDRAC time="213.00" position="10.66,-38.81" type="7" value="2.93" speed="7.05"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="202.40" end="213.00" ego="av52" foe="av55">
        <minTTC time="213.00" position="10.66,-38.81" type="6" value="0.97" speed="5.69"/>
        <maxDRAC time="213.00" position="10.66,-38.81" type="6" value="2.93" speed="5.69"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="221.50" end="251.30" ego="av56" foe="av48">
        <minTTC time="237.30" position="6.39,40.06" type="2" value="1.44" speed="7.07"/>
        <maxDRAC time="237.30" position="6.39,40.06" type="2" value="1.94" speed="7.07"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="221.50" end="258.20" ego="av48" foe="av56">
        <minTTC time="237.30" position="6.39,40.06" type="3" value="1.44" speed="1.51"/>
        <maxDRAC time="237.30" position="6.39,40.06" type="3" value="1.94" speed="1.51"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="226.30" end="261.90" ego="av58" foe="av49">
        <minTTC time="249.30" position="17.94,35.99" type="3" value="1.25" speed="2.85"/>
        <maxDRAC time="249.30" position="17.94,35.99" type="3" value="1.21" speed="2.85"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="226.30" end="255.30" ego="av49" foe="av58">
        <minTTC time="249.30" position="17.94,35.99" type="2" value="1.25" speed="5.86"/>
        <maxDRAC time="249.30" position="17.94,35.99" type="2" value="1.21" speed="5.86"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="224.30" end="270.30" ego="av60" foe="av57">
        <minTTC time="262.20" position="17.79,36.07" type="2" value="1.04" speed="3.28"/>
        <maxDRAC time="262.10" position="17.82,36.06" type="2" value="1.52" speed="3.41"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="224.30" end="277.30" ego="av57" foe="av60">
        <minTTC time="262.20" position="17.79,36.07" type="3" value="1.04" speed="0.32"/>
        <maxDRAC time="262.10" position="17.82,36.06" type="3" value="1.52" speed="0.21"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="246.20" end="282.20" ego="av67" foe="av63">
        <minTTC time="263.90" position="39.63,-8.74" type="3" value="0.98" speed="0.40"/>
        <maxDRAC time="263.90" position="39.63,-8.74" type="3" value="3.08" speed="0.40"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="246.20" end="282.20" ego="av63" foe="av67">
        <minTTC time="263.90" position="39.63,-8.74" type="2" value="0.98" speed="6.44"/>
        <maxDRAC time="263.90" position="39.63,-8.74" type="2" value="3.08" speed="6.44"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="280.80" end="316.60" ego="bg_r_S_in_W_out.7" foe="av62">
        <minTTC time="297.40" position="-37.09,15.54" type="3" value="1.09" speed="0.76"/>
        <maxDRAC time="297.30" position="-37.06,15.61" type="3" value="2.61" speed="0.50"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="272.90" end="316.80" ego="av64" foe="av75">
        <minTTC time="299.40" position="8.66,39.41" type="2" value="1.10" speed="4.18"/>
        <maxDRAC time="299.30" position="8.68,39.41" type="2" value="1.87" speed="4.67"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="288.30" end="316.60" ego="av62" foe="bg_r_S_in_W_out.7">
        <minTTC time="297.40" position="-37.09,15.54" type="2" value="1.09" speed="6.09"/>
        <maxDRAC time="297.30" position="-37.06,15.61" type="2" value="2.61" speed="6.26"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="272.90" end="320.10" ego="av75" foe="av64">
        <minTTC time="299.40" position="8.66,39.41" type="3" value="1.10" speed="0.22"/>
        <maxDRAC time="299.30" position="8.68,39.41" type="3" value="1.87" speed="0.45"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="287.20" end="326.80" ego="av80" foe="av70">
        <minTTC time="312.60" position="17.25,36.35" type="3" value="0.99" speed="0.49"/>
        <maxDRAC time="312.60" position="17.25,36.35" type="3" value="1.78" speed="0.49"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="287.20" end="321.10" ego="av70" foe="av80">
        <minTTC time="312.60" position="17.25,36.35" type="2" value="0.99" speed="4.01"/>
        <maxDRAC time="312.60" position="17.25,36.35" type="2" value="1.78" speed="4.01"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="324.00" end="337.90" ego="bg_r_N_in_E_out.6" foe="av72">
        <minTTC time="329.50" position="37.03,-15.68" type="3" value="1.30" speed="0.00"/>
        <maxDRAC time="329.50" position="37.03,-15.68" type="3" value="1.59" speed="0.00"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="324.00" end="337.90" ego="av72" foe="bg_r_N_in_E_out.6">
        <minTTC time="329.50" position="37.03,-15.68" type="2" value="1.30" speed="4.14"/>
        <maxDRAC time="329.50" position="37.03,-15.68" type="2" value="1.59" speed="4.14"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="358.30" end="378.70" ego="bg_r_E_in_W_out.9" foe="bg_r_N_in_W_out.7">
        <minTTC time="363.90" position="-37.03,15.68" type="3" value="1.28" speed="0.00"/>
        <maxDRAC time="363.90" position="-37.03,15.68" type="3" value="2.31" speed="0.00"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="358.30" end="378.70" ego="bg_r_N_in_W_out.7" foe="bg_r_E_in_W_out.9">
        <minTTC time="363.90" position="-37.03,15.68" type="2" value="1.28" speed="5.90"/>
        <maxDRAC time="363.90" position="-37.03,15.68" type="2" value="2.31" speed="5.90"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
</SSMLog>
