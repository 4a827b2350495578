<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-17T09:43:49.390405+00:00 by Eclipse SUMO libsumo 1.28.0
<libsumoConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/libsumoConfiguration.xsd">

    <input>
        <net-file value="/tmp/wtcmp/networks/roundabout.net.xml"/>
        <route-files value="/tmp/wtcmp/routes/roundabout.rou.xml,/tmp/mach3-sumo-s9rs354y/roundabout.background.rou.xml"/>
    </input>

    <output>
        <queue-output value="/tmp/wtcmp/evaluation/compare/roundabout/yield/sumo/seed3.queue.xml"/>
        <queue-output.aggregation value="60"/>
        <queue-output.percentile value="95"/>
        <tripinfo-output value="/tmp/wtcmp/evaluation/compare/roundabout/yield/sumo/seed3.tripinfo.xml"/>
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
        <device.ssm.file value="/tmp/wtcmp/evaluation/compare/roundabout/yield/sumo/seed3.ssm.xml"/>
    </ssm_device>

    <random_number>
        <seed value="3"/>
    </random_number>

</libsumoConfiguration>
-->

<SSMLog>
    <conflict begin="66.90" end="78.20" ego="av8" foe="av9">
        <minTTC time="78.20" position="-7.11,39.88" type="111" value="0.00" speed="6.28"/>
        <maxDRAC time="78.10" position="-7.11,39.88" type="2" value="38.09" speed="6.28"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="66.90" end="78.20" ego="av9" foe="av8">
        <minTTC time="78.20" position="-7.11,39.88" type="111" value="0.00" speed="0.00"/>
        <maxDRAC time="78.10" position="-7.11,39.88" type="3" value="38.09" speed="0.00"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="114.50" end="129.10" ego="bg_r_E_in_N_out.3" foe="av13">
        <minTTC time="117.10" position="38.81,10.66" type="7" value="2.07" speed="12.15"/>
        <maxDRAC time="116.90" position="38.81,10.66" type="6" value="3.05" speed="12.99"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="114.50" end="131.30" ego="av13" foe="bg_r_E_in_N_out.3">
        <minTTC time="117.10" position="38.81,10.66" type="6" value="2.07" speed="8.24"/>
        <maxDRAC time="116.90" position="38.81,10.66" type="7" value="3.05" speed="8.15"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="110.80" end="153.60" ego="av24" foe="bg_r_S_in_E_out.3">
        <minTTC time="142.80" position="23.96,-32.31" type="2" value="0.58" speed="4.12"/>
        <maxDRAC time="142.60" position="23.91,-32.35" type="2" value="3.86" speed="5.16"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="110.80" end="157.50" ego="bg_r_S_in_E_out.3" foe="av24">
        <minTTC time="142.80" position="23.96,-32.31" type="3" value="0.58" speed="0.29"/>
        <maxDRAC time="142.60" position="23.91,-32.35" type="3" value="3.86" speed="0.31"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="113.60" end="167.40" ego="av25" foe="av24">
        <minTTC time="144.10" position="19.07,-35.41" type="2" value="1.30" speed="6.98"/>
        <maxDRAC time="144.10" position="19.07,-35.41" type="2" value="2.69" speed="6.98"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="152.20" end="167.30" ego="av27" foe="bg_r_W_in_S_out.4">
        <minTTC time="153.70" position="-38.81,-10.66" type="6" value="2.23" speed="8.13"/>
        <maxDRAC time="153.40" position="-38.81,-10.66" type="6" value="3.48" speed="8.24"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="113.60" end="173.30" ego="av24" foe="av25">
        <minTTC time="144.10" position="19.07,-35.41" type="3" value="1.30" speed="0.00"/>
        <maxDRAC time="144.10" position="19.07,-35.41" type="3" value="2.69" speed="0.00"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="152.20" end="167.30" ego="bg_r_W_in_S_out.4" foe="av27">
        <minTTC time="153.70" position="-38.81,-10.66" type="7" value="2.23" speed="14.87"/>
        <maxDRAC time="153.40" position="-38.81,-10.66" type="7" value="3.48" speed="16.20"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="167.50" end="189.70" ego="av37" foe="av33">
        <minTTC time="183.10" position="36.29,-17.37" type="2" value="1.49" speed="7.23"/>
        <maxDRAC time="183.00" position="36.29,-17.37" type="2" value="2.51" speed="7.62"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="167.50" end="193.30" ego="av33" foe="av37">
        <minTTC time="183.10" position="36.29,-17.37" type="3" value="1.49" speed="0.01"/>
        <maxDRAC time="183.00" position="36.29,-17.37" type="3" value="2.51" speed="0.02"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="174.10" end="199.70" ego="bg_r_W_in_E_out.4" foe="av33">
        <minTTC time="181.40" position="37.68,-14.13" type="3" value="0.69" speed="2.52"/>
        <maxDRAC time="181.40" position="37.68,-14.13" type="3" value="3.66" speed="2.52"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="174.10" end="199.70" ego="av33" foe="bg_r_W_in_E_out.4">
        <minTTC time="181.40" position="37.68,-14.13" type="2" value="0.69" speed="7.61"/>
        <maxDRAC time="181.40" position="37.68,-14.13" type="2" value="3.66" speed="7.61"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="174.80" end="217.80" ego="av43" foe="av41">
        <minTTC time="192.70" position="-63.20,-5.25" type="2" value="1.23" speed="7.57"/>
        <maxDRAC time="192.60" position="-63.20,-5.25" type="2" value="3.10" speed="7.91"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="183.20" end="218.30" ego="av46" foe="bg_r_S_in_E_out.5">
        <minTTC time="214.60" position="12.52,-38.22" type="2" value="0.07" speed="3.33"/>
        <maxDRAC time="214.20" position="11.76,-38.46" type="2" value="13.49" speed="7.05"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="208.80" end="218.30" ego="av46" foe="av43">
        <minTTC time="218.30" position="9.37,-39.31" type="111" value="0.00" speed="1.02"/>
        <maxDRAC time="218.20" position="9.27,-39.34" type="3" value="858.59" speed="0.82"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="208.80" end="218.30" ego="av43" foe="av46">
        <minTTC time="218.30" position="9.37,-39.31" type="111" value="0.00" speed="5.02"/>
        <maxDRAC time="218.20" position="9.27,-39.34" type="2" value="858.59" speed="5.70"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="174.80" end="218.30" ego="av41" foe="av43">
        <minTTC time="192.70" position="-63.20,-5.25" type="3" value="1.23" speed="0.00"/>
        <maxDRAC time="192.60" position="-63.20,-5.25" type="3" value="3.10" speed="0.00"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="183.20" end="218.30" ego="bg_r_S_in_E_out.5" foe="av46">
        <minTTC time="214.60" position="12.52,-38.22" type="3" value="0.07" speed="2.15"/>
        <maxDRAC time="214.20" position="11.76,-38.46" type="3" value="13.49" speed="1.47"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="254.30" end="267.10" ego="av56" foe="av71">
        <minTTC time="267.10" position="-41.02,-6.86" type="111" value="0.00" speed="5.05"/>
        <maxDRAC time="267.00" position="-41.02,-6.86" type="2" value="46.76" speed="5.75"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="254.30" end="267.10" ego="av71" foe="av56">
        <minTTC time="267.10" position="-41.02,-6.86" type="111" value="0.00" speed="0.00"/>
        <maxDRAC time="267.00" position="-41.02,-6.86" type="3" value="46.76" speed="0.00"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="254.30" end="267.10" ego="av71" foe="av62">
        <minTTC time="264.30" position="-36.10,-17.74" type="2" value="1.43" speed="7.28"/>
        <maxDRAC time="264.30" position="-36.10,-17.74" type="2" value="2.44" speed="7.28"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="254.30" end="267.10" ego="av62" foe="av71">
        <minTTC time="264.30" position="-36.10,-17.74" type="3" value="1.43" speed="0.27"/>
        <maxDRAC time="264.30" position="-36.10,-17.74" type="3" value="2.44" speed="0.27"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="238.80" end="326.90" ego="bg_r_S_in_E_out.6" foe="av68">
        <minTTC time="287.40" position="31.97,-24.40" type="3" value="0.35" speed="0.75"/>
        <maxDRAC time="286.70" position="31.52,-24.99" type="3" value="5.11" speed="1.35"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="249.10" end="328.00" ego="av67" foe="av72">
        <minTTC time="253.80" position="-5.25,107.20" type="3" value="1.47" speed="0.08"/>
        <maxDRAC time="253.80" position="-5.25,107.20" type="3" value="2.72" speed="0.08"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="249.10" end="328.00" ego="av72" foe="av67">
        <minTTC time="253.80" position="-5.25,107.20" type="2" value="1.47" speed="8.10"/>
        <maxDRAC time="253.80" position="-5.25,107.20" type="2" value="2.72" speed="8.10"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="238.80" end="326.90" ego="av68" foe="bg_r_S_in_E_out.6">
        <minTTC time="287.40" position="31.97,-24.40" type="2" value="0.35" speed="2.89"/>
        <maxDRAC time="286.70" position="31.52,-24.99" type="2" value="5.11" speed="7.22"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="290.70" end="346.30" ego="av81" foe="av83">
        <minTTC time="307.50" position="-17.49,-36.23" type="3" value="1.42" speed="0.00"/>
        <maxDRAC time="307.40" position="-17.49,-36.23" type="3" value="2.64" speed="0.00"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="333.10" end="346.40" ego="av72" foe="bg_r_W_in_S_out.9">
        <minTTC time="340.80" position="-40.63,-7.27" type="2" value="1.06" speed="7.06"/>
        <maxDRAC time="340.60" position="-40.69,-7.19" type="2" value="3.50" speed="8.05"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="290.70" end="320.10" ego="av83" foe="av81">
        <minTTC time="307.50" position="-17.49,-36.23" type="2" value="1.42" speed="7.22"/>
        <maxDRAC time="307.40" position="-17.49,-36.23" type="2" value="2.64" speed="7.62"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="333.10" end="346.40" ego="bg_r_W_in_S_out.9" foe="av72">
        <minTTC time="340.80" position="-40.63,-7.27" type="3" value="1.06" speed="0.54"/>
        <maxDRAC time="340.60" position="-40.69,-7.19" type="3" value="3.50" speed="0.46"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="290.40" end="372.60" ego="av85" foe="bg_r_S_in_E_out.8">
        <minTTC time="302.30" position="5.25,-78.42" type="2" value="1.47" speed="7.68"/>
        <maxDRAC time="302.20" position="5.25,-78.42" type="2" value="2.71" speed="8.10"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="290.40" end="373.80" ego="bg_r_S_in_E_out.8" foe="av85">
        <minTTC time="302.30" position="5.25,-78.42" type="3" value="1.47" speed="0.03"/>
        <maxDRAC time="302.20" position="5.25,-78.42" type="3" value="2.71" speed="0.03"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
</SSMLog>
