<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-20T01:04:45.461576+00:00 by Eclipse SUMO libsumo 1.28.0
<libsumoConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/libsumoConfiguration.xsd">

    <input>
        <net-file value="/work/main/networks/roundabout.net.xml"/>
        <route-files value="/work/main/routes/roundabout.rou.xml,/tmp/mach3-sumo-1_1xdyg_/roundabout.background.rou.xml"/>
    </input>

    <output>
        <queue-output value="/work/main/evaluation/compare/roundabout/yield/sumo/seed0.queue.xml"/>
        <queue-output.aggregation value="60"/>
        <queue-output.percentile value="95"/>
        <tripinfo-output value="/work/main/evaluation/compare/roundabout/yield/sumo/seed0.tripinfo.xml"/>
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
        <device.ssm.file value="/work/main/evaluation/compare/roundabout/yield/sumo/seed0.ssm.xml"/>
    </ssm_device>

    <random_number>
        <seed value="0"/>
    </random_number>

</libsumoConfiguration>
-->

<SSMLog>
    <conflict begin="58.80" end="82.90" ego="bg_r_E_in_W_out.1" foe="av14">
        <minTTC time="64.20" position="-37.13,15.44" type="3" value="0.76" speed="0.96"/>
        <maxDRAC time="64.10" position="-37.09,15.54" type="3" value="4.39" speed="0.73"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="58.80" end="82.90" ego="av14" foe="bg_r_E_in_W_out.1">
        <minTTC time="64.20" position="-37.13,15.44" type="2" value="0.76" speed="7.47"/>
        <maxDRAC time="64.10" position="-37.09,15.54" type="2" value="4.39" speed="7.75"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="80.40" end="95.20" ego="av21" foe="bg_r_W_in_S_out.2">
        <minTTC time="82.90" position="-38.81,-10.66" type="6" value="2.01" speed="5.78"/>
        <maxDRAC time="81.90" position="-38.81,-10.66" type="7" value="3.41" speed="6.29"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="88.50" end="107.60" ego="bg_r_N_in_E_out.1" foe="bg_r_S_in_E_out.2">
        <minTTC time="93.90" position="37.03,-15.68" type="3" value="1.28" speed="0.00"/>
        <maxDRAC time="93.90" position="37.03,-15.68" type="3" value="2.17" speed="0.00"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="88.50" end="107.60" ego="bg_r_S_in_E_out.2" foe="bg_r_N_in_E_out.1">
        <minTTC time="93.90" position="37.03,-15.68" type="2" value="1.28" speed="5.56"/>
        <maxDRAC time="93.90" position="37.03,-15.68" type="2" value="2.17" speed="5.56"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="80.40" end="95.20" ego="bg_r_W_in_S_out.2" foe="av21">
        <minTTC time="82.90" position="-38.81,-10.66" type="7" value="2.01" speed="11.06"/>
        <maxDRAC time="81.90" position="-38.81,-10.66" type="6" value="3.41" speed="15.50"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="102.20" end="126.00" ego="bg_r_N_in_S_out.2" foe="bg_r_W_in_S_out.2">
        <minTTC time="107.30" position="-15.68,-37.03" type="3" value="1.39" speed="0.00"/>
        <maxDRAC time="107.30" position="-15.68,-37.03" type="3" value="2.07" speed="0.00"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="102.20" end="126.00" ego="bg_r_W_in_S_out.2" foe="bg_r_N_in_S_out.2">
        <minTTC time="107.30" position="-15.68,-37.03" type="2" value="1.39" speed="5.76"/>
        <maxDRAC time="107.30" position="-15.68,-37.03" type="2" value="2.07" speed="5.76"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="147.30" end="177.10" ego="bg_r_E_in_S_out.3" foe="av36">
        <minTTC time="159.30" position="-14.39,-37.57" type="3" value="1.19" speed="2.34"/>
        <maxDRAC time="158.70" position="-15.44,-37.13" type="3" value="1.77" speed="0.97"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="147.30" end="177.10" ego="av36" foe="bg_r_E_in_S_out.3">
        <minTTC time="159.30" position="-14.39,-37.57" type="2" value="1.19" speed="5.73"/>
        <maxDRAC time="158.70" position="-15.44,-37.13" type="2" value="1.77" speed="5.75"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="152.80" end="182.70" ego="bg_r_W_in_E_out.4" foe="bg_r_N_in_E_out.4">
        <minTTC time="168.40" position="37.03,-15.68" type="3" value="1.16" speed="0.00"/>
        <maxDRAC time="168.40" position="37.03,-15.68" type="3" value="1.92" speed="0.00"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="153.40" end="182.70" ego="bg_r_N_in_E_out.4" foe="bg_r_W_in_E_out.4">
        <minTTC time="168.40" position="37.03,-15.68" type="2" value="1.16" speed="4.46"/>
        <maxDRAC time="168.40" position="37.03,-15.68" type="2" value="1.92" speed="4.46"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="198.10" end="215.90" ego="bg_r_S_in_N_out.5" foe="av51">
        <minTTC time="201.40" position="24.71,31.73" type="3" value="0.95" speed="2.57"/>
        <maxDRAC time="201.30" position="24.93,31.56" type="3" value="2.72" speed="2.38"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="198.10" end="215.90" ego="av51" foe="bg_r_S_in_N_out.5">
        <minTTC time="201.40" position="24.71,31.73" type="2" value="0.95" speed="7.63"/>
        <maxDRAC time="201.30" position="24.93,31.56" type="2" value="2.72" speed="7.76"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="190.80" end="226.20" ego="bg_r_E_in_W_out.4" foe="av49">
        <minTTC time="207.00" position="-37.06,15.61" type="3" value="1.21" speed="0.49"/>
        <maxDRAC time="206.80" position="-37.03,15.68" type="3" value="2.09" speed="0.00"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="198.30" end="226.20" ego="av49" foe="bg_r_E_in_W_out.4">
        <minTTC time="207.00" position="-37.06,15.61" type="2" value="1.21" speed="5.12"/>
        <maxDRAC time="206.80" position="-37.03,15.68" type="2" value="2.09" speed="5.23"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="217.60" end="232.70" ego="bg_r_S_in_W_out.5" foe="av62">
        <minTTC time="223.40" position="-37.03,15.68" type="3" value="0.95" speed="0.00"/>
        <maxDRAC time="223.40" position="-37.03,15.68" type="3" value="4.05" speed="0.00"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="192.30" end="238.30" ego="bg_r_N_in_S_out.5" foe="av50">
        <minTTC time="221.20" position="-11.71,-38.48" type="3" value="1.42" speed="4.03"/>
        <maxDRAC time="219.40" position="-15.68,-37.03" type="3" value="1.98" speed="0.00"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="214.20" end="238.30" ego="av50" foe="bg_r_N_in_S_out.5">
        <minTTC time="221.20" position="-11.71,-38.48" type="2" value="1.42" speed="7.81"/>
        <maxDRAC time="219.40" position="-15.68,-37.03" type="2" value="1.98" speed="7.81"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="218.00" end="241.50" ego="bg_r_E_in_W_out.5" foe="av61">
        <minTTC time="232.00" position="-37.03,15.68" type="3" value="1.38" speed="0.00"/>
        <maxDRAC time="232.00" position="-37.03,15.68" type="3" value="1.82" speed="0.00"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="217.60" end="228.50" ego="av62" foe="bg_r_S_in_W_out.5">
        <minTTC time="223.40" position="-37.03,15.68" type="2" value="0.95" speed="7.71"/>
        <maxDRAC time="223.40" position="-37.03,15.68" type="2" value="4.05" speed="7.71"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="223.40" end="237.10" ego="av61" foe="bg_r_E_in_W_out.5">
        <minTTC time="232.00" position="-37.03,15.68" type="2" value="1.38" speed="5.05"/>
        <maxDRAC time="232.00" position="-37.03,15.68" type="2" value="1.82" speed="5.05"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="250.80" end="277.90" ego="bg_r_N_in_E_out.6" foe="av71">
        <minTTC time="259.40" position="37.09,-15.54" type="3" value="0.77" speed="0.74"/>
        <maxDRAC time="259.30" position="37.06,-15.61" type="3" value="4.49" speed="0.50"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="250.80" end="277.90" ego="av71" foe="bg_r_N_in_E_out.6">
        <minTTC time="259.40" position="37.09,-15.54" type="2" value="0.77" speed="7.50"/>
        <maxDRAC time="259.30" position="37.06,-15.61" type="2" value="4.49" speed="7.77"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="273.90" end="285.30" ego="bg_r_E_in_S_out.7" foe="av82">
        <minTTC time="279.10" position="-17.69,-36.13" type="2" value="1.39" speed="9.86"/>
        <maxDRAC time="279.10" position="-17.69,-36.13" type="2" value="3.31" speed="9.86"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="289.00" end="302.20" ego="bg_r_N_in_S_out.7" foe="av85">
        <minTTC time="293.30" position="-15.79,-36.99" type="3" value="1.32" speed="1.23"/>
        <maxDRAC time="293.30" position="-15.79,-36.99" type="3" value="2.50" speed="1.23"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="273.90" end="288.10" ego="av82" foe="bg_r_E_in_S_out.7">
        <minTTC time="279.10" position="-17.69,-36.13" type="3" value="1.39" speed="0.63"/>
        <maxDRAC time="279.10" position="-17.69,-36.13" type="3" value="3.31" speed="0.63"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="305.10" end="319.50" ego="bg_r_W_in_E_out.7" foe="av95">
        <minTTC time="310.80" position="34.97,-19.91" type="3" value="1.32" speed="4.55"/>
        <maxDRAC time="309.40" position="32.33,-23.93" type="3" value="1.81" speed="1.59"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="289.00" end="298.40" ego="av85" foe="bg_r_N_in_S_out.7">
        <minTTC time="293.30" position="-15.79,-36.99" type="2" value="1.32" speed="7.80"/>
        <maxDRAC time="293.30" position="-15.79,-36.99" type="2" value="2.50" speed="7.80"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="305.10" end="316.70" ego="av95" foe="bg_r_W_in_E_out.7">
        <minTTC time="310.80" position="34.97,-19.91" type="2" value="1.32" speed="7.79"/>
        <maxDRAC time="309.40" position="32.33,-23.93" type="2" value="1.81" speed="7.77"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="316.80" end="346.50" ego="bg_r_S_in_N_out.8" foe="av96">
        <minTTC time="329.30" position="12.68,38.17" type="3" value="1.21" speed="3.35"/>
        <maxDRAC time="327.70" position="15.68,37.03" type="3" value="2.06" speed="0.00"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="322.30" end="346.50" ego="av96" foe="bg_r_S_in_N_out.8">
        <minTTC time="329.30" position="12.68,38.17" type="2" value="1.21" speed="7.78"/>
        <maxDRAC time="327.70" position="15.68,37.03" type="2" value="2.06" speed="7.81"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="338.50" end="363.10" ego="bg_r_W_in_E_out.9" foe="bg_r_S_in_E_out.9">
        <minTTC time="344.30" position="37.03,-15.68" type="3" value="1.21" speed="0.00"/>
        <maxDRAC time="344.30" position="37.03,-15.68" type="3" value="2.17" speed="0.00"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="338.50" end="363.10" ego="bg_r_S_in_E_out.9" foe="bg_r_W_in_E_out.9">
        <minTTC time="344.30" position="37.03,-15.68" type="2" value="1.21" speed="5.26"/>
        <maxDRAC time="344.30" position="37.03,-15.68" type="2" value="2.17" speed="5.26"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
</SSMLog>
