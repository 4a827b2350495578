<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-17T09:43:28.781750+00:00 by Eclipse SUMO libsumo 1.28.0
<libsumoConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/libsumoConfiguration.xsd">

    <input>
        <net-file value="/tmp/wtcmp/networks/roundabout.net.xml"/>
        <route-files value="/tmp/wtcmp/routes/roundabout.rou.xml,/tmp/mach3-sumo-145wdibl/roundabout.background.rou.xml"/>
    </input>

    <output>
        <queue-output value="/tmp/wtcmp/evaluation/compare/roundabout/yield/sumo/seed0.queue.xml"/>
        <queue-output.aggregation value="60"/>
        <queue-output.percentile value="95"/>
        <tripinfo-output value="/tmp/wtcmp/evaluation/compare/roundabout/yield/sumo/seed0.tripinfo.xml"/>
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
        <device.ssm.file value="/tmp/wtcmp/evaluation/compare/roundabout/yield/sumo/seed0.ssm.xml"/>
    </ssm_device>

    <random_number>
        <seed value="0"/>
    </random_number>

</libsumoConfiguration>
-->

<SSMLog>
    <conflict begin="33.90" end="63.90" ego="av13" foe="av11">
        <minTTC time="40.60" position="-38.81,-10.66" type="6" value="1.13" speed="7.50"/>
        <maxDRAC time="40.40" position="-38.81,-10.66" type="7" value="3.34" speed="7.29"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="33.90" end="63.90" ego="av11" foe="av13">
        <minTTC time="40.60" position="-38.81,-10.66" type="7" value="1.13" speed="8.14"/>
        <maxDRAC time="40.40" position="-38.81,-10.66" type="6" value="3.34" speed="8.30"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="59.80" end="93.20" ego="av22" foe="av17">
        <minTTC time="65.10" position="68.13,5.25" type="2" value="1.34" speed="7.68"/>
        <maxDRAC time="65.00" position="68.13,5.25" type="2" value="2.97" speed="8.10"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="59.80" end="97.80" ego="av17" foe="av22">
        <minTTC time="65.10" position="68.13,5.25" type="3" value="1.34" speed="0.00"/>
        <maxDRAC time="65.00" position="68.13,5.25" type="3" value="2.97" speed="0.00"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="113.90" end="141.30" ego="av29" foe="bg_r_E_in_N_out.3">
        <minTTC time="116.40" position="38.81,10.66" type="6" value="2.02" speed="8.25"/>
        <maxDRAC time="115.80" position="38.81,10.66" type="6" value="3.22" speed="8.22"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="113.90" end="141.30" ego="bg_r_E_in_N_out.3" foe="av29">
        <minTTC time="116.40" position="38.81,10.66" type="7" value="2.02" speed="11.39"/>
        <maxDRAC time="115.80" position="38.81,10.66" type="7" value="3.22" speed="14.02"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="68.40" end="153.00" ego="av24" foe="av25">
        <minTTC time="75.40" position="-5.25,110.54" type="3" value="1.47" speed="0.08"/>
        <maxDRAC time="75.40" position="-5.25,110.54" type="3" value="2.73" speed="0.08"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="68.40" end="153.00" ego="av25" foe="av24">
        <minTTC time="75.40" position="-5.25,110.54" type="2" value="1.47" speed="8.10"/>
        <maxDRAC time="75.40" position="-5.25,110.54" type="2" value="2.73" speed="8.10"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="143.30" end="162.30" ego="av41" foe="av26">
        <minTTC time="151.40" position="-10.41,38.90" type="2" value="0.95" speed="8.18"/>
        <maxDRAC time="151.40" position="-10.41,38.90" type="2" value="3.86" speed="8.18"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="70.40" end="168.40" ego="av25" foe="av26">
        <minTTC time="77.00" position="-5.25,121.77" type="3" value="1.48" speed="0.10"/>
        <maxDRAC time="77.00" position="-5.25,121.77" type="3" value="2.70" speed="0.10"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="70.40" end="168.40" ego="av26" foe="av25">
        <minTTC time="77.00" position="-5.25,121.77" type="2" value="1.48" speed="8.10"/>
        <maxDRAC time="77.00" position="-5.25,121.77" type="2" value="2.70" speed="8.10"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="143.30" end="165.20" ego="av26" foe="av41">
        <minTTC time="151.40" position="-10.41,38.90" type="3" value="0.95" speed="0.86"/>
        <maxDRAC time="151.40" position="-10.41,38.90" type="3" value="3.86" speed="0.86"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="128.80" end="187.10" ego="av38" foe="av35">
        <minTTC time="133.90" position="-70.94,-5.25" type="2" value="1.40" speed="7.68"/>
        <maxDRAC time="133.80" position="-70.94,-5.25" type="2" value="2.84" speed="8.10"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="135.20" end="208.00" ego="av37" foe="av43">
        <minTTC time="168.60" position="-5.25,68.04" type="3" value="1.41" speed="0.16"/>
        <maxDRAC time="168.60" position="-5.25,68.04" type="3" value="2.83" speed="0.16"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="135.20" end="208.00" ego="av43" foe="av37">
        <minTTC time="168.60" position="-5.25,68.04" type="2" value="1.41" speed="8.13"/>
        <maxDRAC time="168.60" position="-5.25,68.04" type="2" value="2.83" speed="8.13"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="128.80" end="189.80" ego="av35" foe="av38">
        <minTTC time="133.90" position="-70.94,-5.25" type="3" value="1.40" speed="0.00"/>
        <maxDRAC time="133.80" position="-70.94,-5.25" type="3" value="2.84" speed="0.00"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="215.20" end="240.90" ego="av62" foe="av48">
        <minTTC time="231.40" position="-21.56,33.95" type="2" value="1.26" speed="8.17"/>
        <maxDRAC time="231.40" position="-21.56,33.95" type="2" value="3.21" speed="8.17"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="215.20" end="244.10" ego="av48" foe="av62">
        <minTTC time="231.40" position="-21.56,33.95" type="3" value="1.26" speed="0.07"/>
        <maxDRAC time="231.40" position="-21.56,33.95" type="3" value="3.21" speed="0.07"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="206.00" end="292.40" ego="av63" foe="av61">
        <minTTC time="212.20" position="117.25,5.25" type="2" value="1.46" speed="8.10"/>
        <maxDRAC time="212.20" position="117.25,5.25" type="2" value="2.75" speed="8.10"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="206.00" end="300.00" ego="av61" foe="av63">
        <minTTC time="212.20" position="117.25,5.25" type="3" value="1.46" speed="0.08"/>
        <maxDRAC time="212.20" position="117.25,5.25" type="3" value="2.75" speed="0.08"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="240.40" end="300.50" ego="av74" foe="av73">
        <minTTC time="255.10" position="5.25,-110.32" type="2" value="1.50" speed="7.53"/>
        <maxDRAC time="255.00" position="5.25,-110.34" type="2" value="2.58" speed="7.84"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="240.40" end="303.10" ego="av73" foe="av74">
        <minTTC time="255.10" position="5.25,-110.32" type="3" value="1.50" speed="0.25"/>
        <maxDRAC time="255.00" position="5.25,-110.34" type="3" value="2.58" speed="0.10"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="259.20" end="341.60" ego="bg_r_S_in_E_out.7" foe="av88">
        <minTTC time="306.80" position="5.25,-65.63" type="3" value="1.23" speed="0.06"/>
        <maxDRAC time="306.60" position="5.25,-65.64" type="3" value="3.08" speed="0.08"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="259.20" end="341.60" ego="av88" foe="bg_r_S_in_E_out.7">
        <minTTC time="306.80" position="5.25,-65.63" type="2" value="1.23" speed="7.00"/>
        <maxDRAC time="306.60" position="5.25,-65.64" type="2" value="3.08" speed="7.91"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="279.40" end="356.00" ego="av85" foe="av92">
        <minTTC time="284.30" position="-77.77,-5.25" type="3" value="1.38" speed="0.00"/>
        <maxDRAC time="284.20" position="-77.77,-5.25" type="3" value="2.89" speed="0.00"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="279.40" end="356.00" ego="av92" foe="av85">
        <minTTC time="284.30" position="-77.77,-5.25" type="2" value="1.38" speed="7.68"/>
        <maxDRAC time="284.20" position="-77.77,-5.25" type="2" value="2.89" speed="8.10"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="295.20" end="395.20" ego="av98" foe="bg_r_E_in_N_out.8">
        <minTTC time="391.80" position="50.34,5.25" type="2" value="1.44" speed="6.22"/>
        <maxDRAC time="391.80" position="50.34,5.25" type="2" value="2.16" speed="6.22"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="295.20" end="395.20" ego="bg_r_E_in_N_out.8" foe="av98">
        <minTTC time="391.80" position="50.34,5.25" type="3" value="1.44" speed="0.00"/>
        <maxDRAC time="391.80" position="50.34,5.25" type="3" value="2.16" speed="0.00"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
</SSMLog>
