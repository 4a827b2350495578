<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-20T01:05:03.602088+00:00 by Eclipse SUMO libsumo 1.28.0
<libsumoConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/libsumoConfiguration.xsd">

    <input>
        <net-file value="/work/main/networks/roundabout.net.xml"/>
        <route-files value="/work/main/routes/roundabout.rou.xml,/tmp/mach3-sumo-8o4wk21e/roundabout.background.rou.xml"/>
    </input>

    <output>
        <queue-output value="/work/main/evaluation/compare/roundabout/yield/sumo/seed2.queue.xml"/>
        <queue-output.aggregation value="60"/>
        <queue-output.percentile value="95"/>
        <tripinfo-output value="/work/main/evaluation/compare/roundabout/yield/sumo/seed2.tripinfo.xml"/>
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
        <device.ssm.file value="/work/main/evaluation/compare/roundabout/yield/sumo/seed2.ssm.xml"/>
    </ssm_device>

    <random_number>
        <seed value="2"/>
    </random_number>

</libsumoConfiguration>
-->

<SSMLog>
    <conflict begin="51.80" end="81.50" ego="bg_r_E_in_W_out.1" foe="av7">
        <minTTC time="63.60" position="-37.48,14.61" type="3" value="0.94" speed="2.07"/>
        <maxDRAC time="62.90" position="-37.06,15.61" type="3" value="3.23" speed="0.50"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="56.80" end="81.50" ego="av7" foe="bg_r_E_in_W_out.1">
        <minTTC time="63.60" position="-37.48,14.61" type="2" value="0.94" speed="6.58"/>
        <maxDRAC time="62.90" position="-37.06,15.61" type="2" value="3.23" speed="7.80"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="78.20" end="92.60" ego="bg_r_N_in_E_out.1" foe="av26">
        <minTTC time="83.20" position="37.03,-15.68" type="3" value="1.42" speed="0.05"/>
        <maxDRAC time="83.20" position="37.03,-15.68" type="3" value="2.71" speed="0.05"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="78.20" end="88.30" ego="av26" foe="bg_r_N_in_E_out.1">
        <minTTC time="83.20" position="37.03,-15.68" type="2" value="1.42" speed="7.71"/>
        <maxDRAC time="83.20" position="37.03,-15.68" type="2" value="2.71" speed="7.71"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="149.50" end="177.40" ego="bg_r_S_in_W_out.3" foe="av43">
        <minTTC time="162.80" position="-32.96,23.12" type="3" value="0.96" speed="2.44"/>
        <maxDRAC time="162.20" position="-32.22,24.08" type="3" value="2.68" speed="1.13"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="155.60" end="177.40" ego="av43" foe="bg_r_S_in_W_out.3">
        <minTTC time="162.80" position="-32.96,23.12" type="2" value="0.96" speed="7.01"/>
        <maxDRAC time="162.20" position="-32.22,24.08" type="2" value="2.68" speed="7.53"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="168.40" end="200.90" ego="bg_r_S_in_W_out.4" foe="av56">
        <minTTC time="184.00" position="-37.13,15.44" type="3" value="0.97" speed="0.95"/>
        <maxDRAC time="183.80" position="-37.06,15.61" type="3" value="3.60" speed="0.50"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="174.50" end="200.90" ego="av56" foe="bg_r_S_in_W_out.4">
        <minTTC time="184.00" position="-37.13,15.44" type="2" value="0.97" speed="7.03"/>
        <maxDRAC time="183.80" position="-37.06,15.61" type="2" value="3.60" speed="7.68"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="152.80" end="207.90" ego="bg_r_E_in_W_out.3" foe="bg_r_E_in_W_out.4">
        <minTTC time="191.80" position="-37.03,15.68" type="3" value="1.41" speed="0.00"/>
        <maxDRAC time="152.80" position="50.34,1.75" type="3" value="1.64" speed="0.00"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="152.80" end="207.90" ego="bg_r_E_in_W_out.4" foe="bg_r_E_in_W_out.3">
        <minTTC time="191.80" position="-37.03,15.68" type="2" value="1.41" speed="3.17"/>
        <maxDRAC time="152.80" position="50.34,1.75" type="2" value="1.64" speed="12.66"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="183.50" end="203.20" ego="bg_r_E_in_W_out.4" foe="av58">
        <minTTC time="187.00" position="-17.01,36.48" type="3" value="1.16" speed="2.41"/>
        <maxDRAC time="187.00" position="-17.01,36.48" type="3" value="1.15" speed="2.41"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="183.50" end="200.20" ego="av58" foe="bg_r_E_in_W_out.4">
        <minTTC time="187.00" position="-17.01,36.48" type="2" value="1.16" speed="5.08"/>
        <maxDRAC time="187.00" position="-17.01,36.48" type="2" value="1.15" speed="5.08"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="198.00" end="223.10" ego="bg_r_S_in_N_out.5" foe="bg_r_E_in_N_out.5">
        <minTTC time="204.30" position="15.68,37.03" type="3" value="1.38" speed="0.00"/>
        <maxDRAC time="204.30" position="15.68,37.03" type="3" value="1.41" speed="0.00"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="198.00" end="223.10" ego="bg_r_E_in_N_out.5" foe="bg_r_S_in_N_out.5">
        <minTTC time="204.30" position="15.68,37.03" type="2" value="1.38" speed="3.88"/>
        <maxDRAC time="204.30" position="15.68,37.03" type="2" value="1.41" speed="3.88"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="243.70" end="268.90" ego="bg_r_E_in_W_out.5" foe="av82">
        <minTTC time="250.80" position="-37.31,15.02" type="3" value="0.57" speed="1.66"/>
        <maxDRAC time="250.60" position="-37.18,15.33" type="3" value="5.19" speed="1.21"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="243.70" end="268.90" ego="av82" foe="bg_r_E_in_W_out.5">
        <minTTC time="250.80" position="-37.31,15.02" type="2" value="0.57" speed="6.66"/>
        <maxDRAC time="250.60" position="-37.18,15.33" type="2" value="5.19" speed="7.61"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="264.60" end="288.70" ego="bg_r_N_in_S_out.6" foe="bg_r_W_in_S_out.7">
        <minTTC time="269.90" position="-15.68,-37.03" type="3" value="1.28" speed="0.00"/>
        <maxDRAC time="269.90" position="-15.68,-37.03" type="3" value="2.25" speed="0.00"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="264.60" end="288.70" ego="bg_r_W_in_S_out.7" foe="bg_r_N_in_S_out.6">
        <minTTC time="269.90" position="-15.68,-37.03" type="2" value="1.28" speed="5.76"/>
        <maxDRAC time="269.90" position="-15.68,-37.03" type="2" value="2.25" speed="5.76"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="296.00" end="312.10" ego="bg_r_S_in_W_out.7" foe="bg_r_N_in_S_out.8">
        <minTTC time="302.60" position="-37.03,15.68" type="3" value="1.38" speed="0.00"/>
        <maxDRAC time="302.60" position="-37.03,15.68" type="3" value="1.98" speed="0.00"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="296.00" end="307.70" ego="bg_r_N_in_S_out.8" foe="bg_r_S_in_W_out.7">
        <minTTC time="302.60" position="-37.03,15.68" type="2" value="1.38" speed="5.49"/>
        <maxDRAC time="302.60" position="-37.03,15.68" type="2" value="1.98" speed="5.49"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="315.20" end="337.70" ego="bg_r_N_in_E_out.8" foe="av106">
        <minTTC time="321.80" position="37.06,-15.61" type="3" value="1.17" speed="0.50"/>
        <maxDRAC time="321.70" position="37.04,-15.66" type="3" value="3.13" speed="0.25"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="315.20" end="337.70" ego="av106" foe="bg_r_N_in_E_out.8">
        <minTTC time="321.80" position="37.06,-15.61" type="2" value="1.17" speed="7.61"/>
        <maxDRAC time="321.70" position="37.04,-15.66" type="2" value="3.13" speed="7.79"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
</SSMLog>
