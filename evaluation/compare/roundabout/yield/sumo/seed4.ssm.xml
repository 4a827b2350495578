<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-17T09:44:08.692133+00:00 by Eclipse SUMO libsumo 1.28.0
<libsumoConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/libsumoConfiguration.xsd">

    <input>
        <net-file value="/tmp/wtcmp/networks/roundabout.net.xml"/>
        <route-files value="/tmp/wtcmp/routes/roundabout.rou.xml,/tmp/mach3-sumo-s9rs354y/roundabout.background.rou.xml"/>
    </input>

    <output>
        <queue-output value="/tmp/wtcmp/evaluation/compare/roundabout/yield/sumo/seed4.queue.xml"/>
        <queue-output.aggregation value="60"/>
        <queue-output.percentile value="95"/>
        <tripinfo-output value="/tmp/wtcmp/evaluation/compare/roundabout/yield/sumo/seed4.tripinfo.xml"/>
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
        <device.ssm.file value="/tmp/wtcmp/evaluation/compare/roundabout/yield/sumo/seed4.ssm.xml"/>
    </ssm_device>

    <random_number>
        <seed value="4"/>
    </random_number>

</libsumoConfiguration>
-->

<SSMLog>
    <conflict begin="55.20" end="95.90" ego="bg_r_W_in_S_out.1" foe="av7">
        <minTTC time="72.20" position="-39.35,-9.25" type="3" value="0.66" speed="1.64"/>
        <maxDRAC time="71.00" position="-39.93,-8.19" type="3" value="3.09" speed="0.83"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="55.20" end="95.90" ego="av7" foe="bg_r_W_in_S_out.1">
        <minTTC time="72.20" position="-39.35,-9.25" type="2" value="0.66" speed="5.48"/>
        <maxDRAC time="71.00" position="-39.93,-8.19" type="2" value="3.09" speed="8.04"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="131.70" end="141.00" ego="av25" foe="av31">
        <minTTC time="139.80" position="-14.78,37.41" type="2" value="1.41" speed="8.18"/>
        <maxDRAC time="139.80" position="-14.78,37.41" type="2" value="2.88" speed="8.18"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="131.70" end="141.00" ego="av25" foe="av32">
        <minTTC time="140.40" position="-10.66,38.81" type="7" value="1.16" speed="4.29"/>
        <maxDRAC time="140.40" position="-10.66,38.81" type="7" value="3.56" speed="4.29"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="131.70" end="141.00" ego="av32" foe="av25">
        <minTTC time="140.40" position="-10.66,38.81" type="6" value="1.16" speed="8.27"/>
        <maxDRAC time="140.40" position="-10.66,38.81" type="6" value="3.56" speed="8.27"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="119.20" end="147.50" ego="av31" foe="bg_r_N_in_W_out.3">
        <minTTC time="137.90" position="-16.50,36.69" type="2" value="1.28" speed="8.27"/>
        <maxDRAC time="136.60" position="-11.66,38.49" type="2" value="1.73" speed="8.30"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="119.20" end="150.60" ego="bg_r_N_in_W_out.3" foe="av31">
        <minTTC time="137.90" position="-16.50,36.69" type="3" value="1.28" speed="4.81"/>
        <maxDRAC time="136.60" position="-11.66,38.49" type="3" value="1.73" speed="2.36"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="131.70" end="141.00" ego="av31" foe="av25">
        <minTTC time="139.80" position="-14.78,37.41" type="3" value="1.41" speed="0.06"/>
        <maxDRAC time="139.80" position="-14.78,37.41" type="3" value="2.88" speed="0.06"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="179.60" end="190.40" ego="av35" foe="av51">
        <minTTC time="190.40" position="-40.10,-7.92" type="111" value="0.00" speed="6.94"/>
        <maxDRAC time="190.30" position="-40.19,-7.81" type="2" value="37.16" speed="7.42"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="179.60" end="190.40" ego="av51" foe="av35">
        <minTTC time="190.40" position="-40.10,-7.92" type="111" value="0.00" speed="1.42"/>
        <maxDRAC time="190.30" position="-40.19,-7.81" type="3" value="37.16" speed="1.27"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="148.40" end="193.40" ego="bg_r_E_in_N_out.4" foe="av39">
        <minTTC time="177.40" position="37.30,15.03" type="3" value="0.56" speed="5.38"/>
        <maxDRAC time="175.30" position="40.15,7.86" type="3" value="2.43" speed="1.51"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="148.40" end="193.40" ego="av39" foe="bg_r_E_in_N_out.4">
        <minTTC time="177.40" position="37.30,15.03" type="2" value="0.56" speed="7.45"/>
        <maxDRAC time="175.30" position="40.15,7.86" type="2" value="2.43" speed="7.03"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="171.10" end="202.40" ego="av49" foe="av33">
        <minTTC time="182.30" position="-39.07,-9.98" type="3" value="0.90" speed="0.79"/>
        <maxDRAC time="182.10" position="-39.13,-9.84" type="3" value="3.48" speed="0.60"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="172.00" end="208.80" ego="bg_r_N_in_S_out.4" foe="av33">
        <minTTC time="191.00" position="-14.38,-37.58" type="3" value="1.26" speed="2.25"/>
        <maxDRAC time="190.40" position="-15.44,-37.13" type="3" value="2.23" speed="0.99"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="171.10" end="202.40" ego="av33" foe="av49">
        <minTTC time="182.30" position="-39.07,-9.98" type="2" value="0.90" speed="6.47"/>
        <maxDRAC time="182.10" position="-39.13,-9.84" type="2" value="3.48" speed="7.21"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="176.80" end="208.80" ego="av33" foe="bg_r_N_in_S_out.4">
        <minTTC time="191.00" position="-14.38,-37.58" type="2" value="1.26" speed="7.63"/>
        <maxDRAC time="190.40" position="-15.44,-37.13" type="2" value="2.23" speed="7.78"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="152.00" end="216.80" ego="av42" foe="av46">
        <minTTC time="164.80" position="-5.25,71.81" type="3" value="1.49" speed="0.03"/>
        <maxDRAC time="164.70" position="-5.25,71.81" type="3" value="2.50" speed="0.18"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="152.00" end="216.80" ego="av46" foe="av42">
        <minTTC time="164.80" position="-5.25,71.81" type="2" value="1.49" speed="7.08"/>
        <maxDRAC time="164.70" position="-5.25,71.81" type="2" value="2.50" speed="7.68"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="219.80" end="239.90" ego="av54" foe="av50">
        <minTTC time="232.70" position="19.31,35.28" type="2" value="1.36" speed="7.22"/>
        <maxDRAC time="232.50" position="19.32,35.28" type="2" value="2.66" speed="7.78"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="219.80" end="245.50" ego="av50" foe="av54">
        <minTTC time="232.70" position="19.31,35.28" type="3" value="1.36" speed="0.01"/>
        <maxDRAC time="232.50" position="19.32,35.28" type="3" value="2.66" speed="0.04"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="158.40" end="248.10" ego="av41" foe="av43">
        <minTTC time="161.10" position="152.49,5.25" type="3" value="1.44" speed="0.69"/>
        <maxDRAC time="161.00" position="152.56,5.25" type="3" value="2.56" speed="0.55"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="158.40" end="248.10" ego="av43" foe="av41">
        <minTTC time="161.10" position="152.49,5.25" type="2" value="1.44" speed="7.58"/>
        <maxDRAC time="161.00" position="152.56,5.25" type="2" value="2.56" speed="7.92"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="292.00" end="328.50" ego="av95" foe="bg_r_N_in_W_out.8">
        <minTTC time="318.90" position="-17.35,36.30" type="2" value="1.05" speed="8.26"/>
        <maxDRAC time="318.90" position="-17.35,36.30" type="2" value="2.52" speed="8.26"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="292.00" end="331.20" ego="bg_r_N_in_W_out.8" foe="av95">
        <minTTC time="318.90" position="-17.35,36.30" type="3" value="1.05" speed="2.98"/>
        <maxDRAC time="318.90" position="-17.35,36.30" type="3" value="2.52" speed="2.98"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="271.20" end="369.20" ego="av79" foe="av80">
        <minTTC time="281.40" position="-91.89,-5.25" type="3" value="1.48" speed="0.10"/>
        <maxDRAC time="281.40" position="-91.89,-5.25" type="3" value="2.70" speed="0.10"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="271.20" end="369.20" ego="av80" foe="av79">
        <minTTC time="281.40" position="-91.89,-5.25" type="2" value="1.48" speed="8.10"/>
        <maxDRAC time="281.40" position="-91.89,-5.25" type="2" value="2.70" speed="8.10"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
</SSMLog>
