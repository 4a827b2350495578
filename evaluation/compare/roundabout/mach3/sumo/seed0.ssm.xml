<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-17T09:44:35.971414+00:00 by Eclipse SUMO libsumo 1.28.0
<libsumoConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/libsumoConfiguration.xsd">

    <input>
        <net-file value="/tmp/wtcmp/networks/roundabout.net.xml"/>
        <route-files value="/tmp/wtcmp/routes/roundabout.rou.xml,/tmp/mach3-sumo-3kg6wgx9/roundabout.background.rou.xml"/>
    </input>

    <output>
        <queue-output value="/tmp/wtcmp/evaluation/compare/roundabout/mach3/sumo/seed0.queue.xml"/>
        <queue-output.aggregation value="60"/>
        <queue-output.percentile value="95"/>
        <tripinfo-output value="/tmp/wtcmp/evaluation/compare/roundabout/mach3/sumo/seed0.tripinfo.xml"/>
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
        <device.ssm.file value="/tmp/wtcmp/evaluation/compare/roundabout/mach3/sumo/seed0.ssm.xml"/>
    </ssm_device>

    <random_number>
        <seed value="0"/>
    </random_number>

</libsumoConfiguration>
-->

<SSMLog>
    <conflict begin="26.50" end="73.40" ego="av5" foe="av3">
        <minTTC time="45.00" position="4.45,40.53" type="3" value="1.19" speed="0.09"/>
        <maxDRAC time="45.00" position="4.45,40.53" type="3" value="2.71" speed="0.09"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="26.50" end="73.40" ego="av3" foe="av5">
        <minTTC time="45.00" position="4.45,40.53" type="2" value="1.19" speed="6.55"/>
        <maxDRAC time="45.00" position="4.45,40.53" type="2" value="2.71" speed="6.55"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="55.70" end="80.50" ego="bg_r_W_in_E_out.1" foe="bg_r_S_in_E_out.1">
        <minTTC time="61.70" position="37.03,-15.68" type="3" value="1.25" speed="0.00"/>
        <maxDRAC time="61.70" position="37.03,-15.68" type="3" value="1.87" speed="0.00"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="55.70" end="80.50" ego="bg_r_S_in_E_out.1" foe="bg_r_W_in_E_out.1">
        <minTTC time="61.70" position="37.03,-15.68" type="2" value="1.25" speed="4.66"/>
        <maxDRAC time="61.70" position="37.03,-15.68" type="2" value="1.87" speed="4.66"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="57.60" end="110.30" ego="av18" foe="av20">
        <minTTC time="85.10" position="18.33,35.79" type="2" value="0.78" speed="3.11"/>
        <maxDRAC time="85.00" position="18.35,35.78" type="2" value="1.99" speed="3.76"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="57.60" end="110.30" ego="av20" foe="av18">
        <minTTC time="85.10" position="18.33,35.79" type="3" value="0.78" speed="0.20"/>
        <maxDRAC time="85.00" position="18.35,35.78" type="3" value="1.99" speed="0.56"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="134.40" end="170.00" ego="av36" foe="av33">
        <minTTC time="156.60" position="-35.61,18.67" type="3" value="1.36" speed="0.08"/>
        <maxDRAC time="156.50" position="-35.61,18.68" type="3" value="1.80" speed="0.01"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="134.40" end="170.00" ego="av33" foe="av36">
        <minTTC time="156.60" position="-35.61,18.67" type="2" value="1.36" speed="4.72"/>
        <maxDRAC time="156.50" position="-35.61,18.68" type="2" value="1.80" speed="4.96"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="140.60" end="199.20" ego="av37" foe="av43">
        <minTTC time="166.30" position="-18.45,35.73" type="3" value="1.41" speed="0.91"/>
        <maxDRAC time="166.30" position="-18.45,35.73" type="3" value="2.05" speed="0.91"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="140.60" end="199.20" ego="av43" foe="av37">
        <minTTC time="166.30" position="-18.45,35.73" type="2" value="1.41" speed="6.71"/>
        <maxDRAC time="166.30" position="-18.45,35.73" type="2" value="2.05" speed="6.71"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="198.40" end="243.00" ego="av58" foe="av50">
        <minTTC time="219.40" position="-17.71,-36.11" type="3" value="0.89" speed="3.37"/>
        <maxDRAC time="219.30" position="-18.03,-35.95" type="3" value="2.54" speed="2.99"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="198.40" end="243.00" ego="av50" foe="av58">
        <minTTC time="219.40" position="-17.71,-36.11" type="2" value="0.89" speed="7.44"/>
        <maxDRAC time="219.30" position="-18.03,-35.95" type="2" value="2.54" speed="7.52"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="206.40" end="246.10" ego="av50" foe="av60">
        <minTTC time="225.30" position="-17.19,-36.38" type="3" value="1.11" speed="0.98"/>
        <maxDRAC time="221.30" position="-20.94,-34.34" type="3" value="1.99" speed="0.00"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="206.40" end="246.10" ego="av60" foe="av50">
        <minTTC time="225.30" position="-17.19,-36.38" type="2" value="1.11" speed="3.76"/>
        <maxDRAC time="221.30" position="-20.94,-34.34" type="2" value="1.99" speed="7.63"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="226.80" end="250.20" ego="bg_r_N_in_W_out.6" foe="av47">
        <minTTC time="229.40" position="-10.66,38.81" type="7" value="1.98" speed="10.10"/>
        <maxDRAC time="228.00" position="-10.66,38.81" type="7" value="3.46" speed="16.27"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="226.80" end="250.20" ego="av47" foe="bg_r_N_in_W_out.6">
        <minTTC time="229.40" position="-10.66,38.81" type="6" value="1.98" speed="4.76"/>
        <maxDRAC time="228.00" position="-10.66,38.81" type="6" value="3.46" speed="7.57"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="221.20" end="264.00" ego="av54" foe="av64">
        <minTTC time="246.60" position="-18.34,-35.79" type="2" value="0.77" speed="4.33"/>
        <maxDRAC time="246.60" position="-18.34,-35.79" type="2" value="2.63" speed="4.33"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="221.20" end="264.00" ego="av64" foe="av54">
        <minTTC time="246.60" position="-18.34,-35.79" type="3" value="0.77" speed="0.30"/>
        <maxDRAC time="246.60" position="-18.34,-35.79" type="3" value="2.63" speed="0.30"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="258.90" end="306.10" ego="av82" foe="av75">
        <minTTC time="278.90" position="-6.07,-40.14" type="3" value="1.21" speed="0.12"/>
        <maxDRAC time="278.90" position="-6.07,-40.14" type="3" value="1.92" speed="0.12"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="258.90" end="306.10" ego="av75" foe="av82">
        <minTTC time="278.90" position="-6.07,-40.14" type="2" value="1.21" speed="4.76"/>
        <maxDRAC time="278.90" position="-6.07,-40.14" type="2" value="1.92" speed="4.76"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="278.60" end="307.90" ego="bg_r_E_in_W_out.7" foe="av84">
        <minTTC time="288.50" position="-35.90,18.12" type="3" value="1.43" speed="1.47"/>
        <maxDRAC time="288.50" position="-35.90,18.12" type="3" value="1.26" speed="1.47"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="278.60" end="307.90" ego="av84" foe="bg_r_E_in_W_out.7">
        <minTTC time="288.50" position="-35.90,18.12" type="2" value="1.43" speed="5.08"/>
        <maxDRAC time="288.50" position="-35.90,18.12" type="2" value="1.26" speed="5.08"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="317.40" end="339.60" ego="bg_r_N_in_E_out.6" foe="av77">
        <minTTC time="324.60" position="37.14,-15.42" type="3" value="1.45" speed="1.24"/>
        <maxDRAC time="324.50" position="37.09,-15.54" type="3" value="0.94" speed="1.22"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="317.40" end="339.60" ego="av77" foe="bg_r_N_in_E_out.6">
        <minTTC time="324.60" position="37.14,-15.42" type="2" value="1.45" speed="3.81"/>
        <maxDRAC time="324.50" position="37.09,-15.54" type="2" value="0.94" speed="3.96"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="296.80" end="386.10" ego="av97" foe="bg_r_S_in_E_out.8">
        <minTTC time="374.10" position="33.01,-23.04" type="2" value="1.43" speed="2.86"/>
        <maxDRAC time="297.00" position="5.25,-166.36" type="2" value="2.02" speed="8.10"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="296.80" end="389.30" ego="bg_r_S_in_E_out.8" foe="av97">
        <minTTC time="374.10" position="33.01,-23.04" type="3" value="1.43" speed="0.30"/>
        <maxDRAC time="297.00" position="5.25,-166.36" type="3" value="2.02" speed="1.02"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
</SSMLog>
