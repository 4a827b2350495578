<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-17T09:43:49.044768+00:00 by Eclipse SUMO libsumo 1.28.0
<libsumoConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/libsumoConfiguration.xsd">

    <input>
        <net-file value="/tmp/wtcmp/networks/roundabout.net.xml"/>
        <route-files value="/tmp/wtcmp/routes/roundabout.rou.xml,/tmp/mach3-sumo-145wdibl/roundabout.background.rou.xml"/>
    </input>

    <output>
        <queue-output value="/tmp/wtcmp/evaluation/compare/roundabout/yield/sumo/seed2.queue.xml"/>
        <queue-output.aggregation value="60"/>
        <queue-output.percentile value="95"/>
        <tripinfo-output value="/tmp/wtcmp/evaluation/compare/roundabout/yield/sumo/seed2.tripinfo.xml"/>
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
        <device.ssm.file value="/tmp/wtcmp/evaluation/compare/roundabout/yield/sumo/seed2.ssm.xml"/>
    </ssm_device>

    <random_number>
        <seed value="2"/>
    </random_number>

</libsumoConfiguration>
-->

<SSMLog>
    <conflict begin="39.20" end="47.70" ego="av5" foe="av12">
        <minTTC time="47.70" position="38.81,10.66" type="7" value="0.67" speed="6.42"/>
        <maxDRAC time="47.60" position="38.81,10.66" type="7" value="5.13" speed="7.11"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="39.20" end="47.70" ego="av12" foe="av5">
        <minTTC time="47.70" position="38.81,10.66" type="6" value="0.67" speed="0.73"/>
        <maxDRAC time="47.60" position="38.81,10.66" type="6" value="5.13" speed="0.49"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="44.40" end="100.00" ego="av17" foe="bg_r_S_in_E_out.1">
        <minTTC time="100.00" position="10.98,-38.71" type="111" value="0.00" speed="4.47"/>
        <maxDRAC time="99.90" position="10.79,-38.77" type="2" value="410.13" speed="5.10"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="44.40" end="100.00" ego="bg_r_S_in_E_out.1" foe="av17">
        <minTTC time="100.00" position="10.98,-38.71" type="111" value="0.00" speed="1.81"/>
        <maxDRAC time="99.90" position="10.79,-38.77" type="3" value="410.13" speed="1.71"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="91.40" end="117.80" ego="av31" foe="bg_r_E_in_N_out.2">
        <minTTC time="96.30" position="57.77,5.25" type="2" value="1.39" speed="7.68"/>
        <maxDRAC time="96.20" position="57.77,5.25" type="2" value="2.86" speed="8.10"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="91.40" end="123.20" ego="bg_r_E_in_N_out.2" foe="av31">
        <minTTC time="96.30" position="57.77,5.25" type="3" value="1.39" speed="0.02"/>
        <maxDRAC time="96.20" position="57.77,5.25" type="3" value="2.86" speed="0.01"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="157.20" end="197.90" ego="av58" foe="av57">
        <minTTC time="169.40" position="-5.25,75.29" type="2" value="1.48" speed="8.10"/>
        <maxDRAC time="169.40" position="-5.25,75.29" type="2" value="2.70" speed="8.10"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="178.30" end="198.30" ego="av58" foe="av56">
        <minTTC time="187.10" position="-10.66,38.81" type="7" value="1.46" speed="7.72"/>
        <maxDRAC time="187.00" position="-10.66,38.81" type="7" value="2.74" speed="8.13"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="178.30" end="204.70" ego="av56" foe="av58">
        <minTTC time="187.10" position="-10.66,38.81" type="6" value="1.46" speed="3.93"/>
        <maxDRAC time="187.00" position="-10.66,38.81" type="6" value="2.74" speed="3.66"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="155.20" end="210.10" ego="av55" foe="av57">
        <minTTC time="168.00" position="-5.25,63.91" type="3" value="1.49" speed="0.07"/>
        <maxDRAC time="168.00" position="-5.25,63.91" type="3" value="2.35" speed="0.07"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="155.20" end="210.10" ego="av57" foe="av55">
        <minTTC time="168.00" position="-5.25,63.91" type="2" value="1.49" speed="7.08"/>
        <maxDRAC time="168.00" position="-5.25,63.91" type="2" value="2.35" speed="7.08"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="157.20" end="198.40" ego="av57" foe="av58">
        <minTTC time="169.40" position="-5.25,75.29" type="3" value="1.48" speed="0.10"/>
        <maxDRAC time="169.40" position="-5.25,75.29" type="3" value="2.70" speed="0.10"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="184.00" end="259.10" ego="av68" foe="av62">
        <minTTC time="258.60" position="21.84,-33.77" type="2" value="1.44" speed="8.13"/>
        <maxDRAC time="258.50" position="21.75,-33.83" type="2" value="2.61" speed="8.30"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="184.00" end="259.10" ego="av68" foe="bg_r_S_in_E_out.5">
        <minTTC time="259.10" position="14.56,-37.50" type="111" value="0.00" speed="4.68"/>
        <maxDRAC time="259.00" position="14.47,-37.54" type="2" value="359.63" speed="5.30"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="205.80" end="259.80" ego="av71" foe="av73">
        <minTTC time="210.80" position="60.99,5.25" type="3" value="1.43" speed="0.04"/>
        <maxDRAC time="210.70" position="60.99,5.25" type="3" value="2.54" speed="0.28"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="205.80" end="258.60" ego="av73" foe="av71">
        <minTTC time="210.80" position="60.99,5.25" type="2" value="1.43" speed="7.08"/>
        <maxDRAC time="210.70" position="60.99,5.25" type="2" value="2.54" speed="7.68"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="184.00" end="259.10" ego="bg_r_S_in_E_out.5" foe="av68">
        <minTTC time="259.10" position="14.56,-37.50" type="111" value="0.00" speed="0.98"/>
        <maxDRAC time="259.00" position="14.47,-37.54" type="3" value="359.63" speed="0.82"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="184.00" end="259.10" ego="av62" foe="av68">
        <minTTC time="258.60" position="21.84,-33.77" type="3" value="1.44" speed="0.94"/>
        <maxDRAC time="258.50" position="21.75,-33.83" type="3" value="2.61" speed="0.69"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="239.00" end="278.50" ego="bg_r_N_in_W_out.6" foe="av83">
        <minTTC time="254.90" position="-21.98,33.69" type="3" value="0.92" speed="0.48"/>
        <maxDRAC time="254.20" position="-21.85,33.76" type="3" value="3.04" speed="0.02"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="239.00" end="278.50" ego="av83" foe="bg_r_N_in_W_out.6">
        <minTTC time="254.90" position="-21.98,33.69" type="2" value="0.92" speed="4.71"/>
        <maxDRAC time="254.20" position="-21.85,33.76" type="2" value="3.04" speed="6.61"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="204.30" end="288.70" ego="av76" foe="av72">
        <minTTC time="278.00" position="-37.44,-14.71" type="2" value="0.62" speed="7.59"/>
        <maxDRAC time="278.00" position="-37.44,-14.71" type="2" value="5.80" speed="7.59"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="204.30" end="291.40" ego="av72" foe="av76">
        <minTTC time="278.00" position="-37.44,-14.71" type="3" value="0.62" speed="0.42"/>
        <maxDRAC time="278.00" position="-37.44,-14.71" type="3" value="5.80" speed="0.42"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="240.00" end="321.70" ego="av86" foe="av85">
        <minTTC time="311.40" position="16.20,-36.82" type="2" value="0.94" speed="6.19"/>
        <maxDRAC time="311.40" position="16.20,-36.82" type="2" value="3.26" speed="6.19"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="240.00" end="324.60" ego="av85" foe="av86">
        <minTTC time="311.40" position="16.20,-36.82" type="3" value="0.94" speed="0.05"/>
        <maxDRAC time="311.40" position="16.20,-36.82" type="3" value="3.26" speed="0.05"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="313.20" end="329.60" ego="av87" foe="av89">
        <minTTC time="329.60" position="39.78,8.47" type="111" value="0.00" speed="0.38"/>
        <maxDRAC time="329.50" position="39.79,8.44" type="3" value="127.13" speed="0.18"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="313.20" end="329.60" ego="av89" foe="av87">
        <minTTC time="329.60" position="39.78,8.47" type="111" value="0.00" speed="7.05"/>
        <maxDRAC time="329.50" position="39.79,8.44" type="2" value="127.13" speed="7.65"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="246.40" end="335.10" ego="bg_r_W_in_S_out.6" foe="av88">
        <minTTC time="316.20" position="-32.63,-23.55" type="3" value="1.12" speed="1.02"/>
        <maxDRAC time="251.00" position="-122.81,-5.25" type="3" value="2.38" speed="0.30"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="246.40" end="335.10" ego="av88" foe="bg_r_W_in_S_out.6">
        <minTTC time="316.20" position="-32.63,-23.55" type="2" value="1.12" speed="5.15"/>
        <maxDRAC time="251.00" position="-122.81,-5.25" type="2" value="2.38" speed="8.10"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="288.70" end="335.60" ego="av101" foe="av98">
        <minTTC time="317.80" position="-60.23,-5.25" type="2" value="1.47" speed="5.66"/>
        <maxDRAC time="294.00" position="-79.32,-5.25" type="2" value="2.09" speed="7.08"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="260.40" end="337.30" ego="bg_r_S_in_E_out.7" foe="av93">
        <minTTC time="319.00" position="5.25,-50.34" type="3" value="1.42" speed="0.00"/>
        <maxDRAC time="260.90" position="5.25,-164.05" type="3" value="2.25" speed="0.86"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="260.40" end="337.30" ego="av93" foe="bg_r_S_in_E_out.7">
        <minTTC time="319.00" position="5.25,-50.34" type="2" value="1.42" speed="5.89"/>
        <maxDRAC time="260.90" position="5.25,-164.05" type="2" value="2.25" speed="8.28"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="288.70" end="341.60" ego="av98" foe="av101">
        <minTTC time="317.80" position="-60.23,-5.25" type="3" value="1.47" speed="0.00"/>
        <maxDRAC time="294.00" position="-79.32,-5.25" type="3" value="2.09" speed="0.10"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="290.40" end="357.40" ego="av104" foe="bg_r_W_in_S_out.8">
        <minTTC time="345.50" position="-27.58,-29.28" type="2" value="0.77" speed="4.50"/>
        <maxDRAC time="345.40" position="-27.59,-29.27" type="2" value="2.95" speed="4.87"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="290.40" end="362.00" ego="bg_r_W_in_S_out.8" foe="av104">
        <minTTC time="345.50" position="-27.58,-29.28" type="3" value="0.77" speed="0.09"/>
        <maxDRAC time="345.40" position="-27.59,-29.27" type="3" value="2.95" speed="0.10"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
</SSMLog>
