<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-17T09:44:53.666784+00:00 by Eclipse SUMO libsumo 1.28.0
<libsumoConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/libsumoConfiguration.xsd">

    <input>
        <net-file value="/tmp/wtcmp/networks/roundabout.net.xml"/>
        <route-files value="/tmp/wtcmp/routes/roundabout.rou.xml,/tmp/mach3-sumo-40n5tgem/roundabout.background.rou.xml"/>
    </input>

    <output>
        <queue-output value="/tmp/wtcmp/evaluation/compare/roundabout/mach3/sumo/seed2.queue.xml"/>
        <queue-output.aggregation value="60"/>
        <queue-output.percentile value="95"/>
        <tripinfo-output value="/tmp/wtcmp/evaluation/compare/roundabout/mach3/sumo/seed2.tripinfo.xml"/>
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
        <device.ssm.file value="/tmp/wtcmp/evaluation/compare/roundabout/mach3/sumo/seed2.ssm.xml"/>
    </ssm_device>

    <random_number>
        <seed value="2"/>
    </random_number>

</libsumoConfiguration>
-->

<SSMLog>
    <conflict begin="42.90" end="78.20" ego="av11" foe="av9">
        <minTTC time="59.80" position="38.02,-13.15" type="2" value="1.19" speed="6.18"/>
        <maxDRAC time="59.80" position="38.02,-13.15" type="2" value="2.25" speed="6.18"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="55.10" end="83.70" ego="bg_r_N_in_E_out.1" foe="av10">
        <minTTC time="64.30" position="32.05,-24.30" type="3" value="1.42" speed="0.25"/>
        <maxDRAC time="64.30" position="32.05,-24.30" type="3" value="2.18" speed="0.25"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="42.90" end="84.40" ego="av9" foe="av11">
        <minTTC time="59.80" position="38.02,-13.15" type="3" value="1.19" speed="0.83"/>
        <maxDRAC time="59.80" position="38.02,-13.15" type="3" value="2.25" speed="0.83"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="14.80" end="86.70" ego="av5" foe="av6">
        <minTTC time="48.90" position="40.44,-4.85" type="3" value="1.29" speed="0.93"/>
        <maxDRAC time="48.90" position="40.44,-4.85" type="3" value="2.06" speed="0.93"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="14.80" end="86.70" ego="av6" foe="av5">
        <minTTC time="48.90" position="40.44,-4.85" type="2" value="1.29" speed="6.25"/>
        <maxDRAC time="48.90" position="40.44,-4.85" type="2" value="2.06" speed="6.25"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="55.10" end="83.70" ego="av10" foe="bg_r_N_in_E_out.1">
        <minTTC time="64.30" position="32.05,-24.30" type="2" value="1.42" speed="6.45"/>
        <maxDRAC time="64.30" position="32.05,-24.30" type="2" value="2.18" speed="6.45"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="47.70" end="99.50" ego="av13" foe="av16">
        <minTTC time="79.70" position="35.49,-18.91" type="2" value="1.03" speed="3.63"/>
        <maxDRAC time="79.60" position="35.47,-18.95" type="2" value="1.59" speed="3.73"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="47.70" end="99.50" ego="av16" foe="av13">
        <minTTC time="79.70" position="35.49,-18.91" type="3" value="1.03" speed="0.45"/>
        <maxDRAC time="79.60" position="35.47,-18.95" type="3" value="1.59" speed="0.35"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="54.50" end="106.10" ego="av13" foe="av15">
        <minTTC time="81.80" position="31.61,-24.87" type="3" value="0.72" speed="0.07"/>
        <maxDRAC time="76.80" position="26.65,-30.13" type="3" value="3.36" speed="0.07"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="54.50" end="106.10" ego="av15" foe="av13">
        <minTTC time="81.80" position="31.61,-24.87" type="2" value="0.72" speed="3.29"/>
        <maxDRAC time="76.80" position="26.65,-30.13" type="2" value="3.36" speed="5.73"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="64.80" end="121.10" ego="av27" foe="av26">
        <minTTC time="101.80" position="10.19,-38.99" type="2" value="0.84" speed="4.88"/>
        <maxDRAC time="101.80" position="10.19,-38.99" type="2" value="2.74" speed="4.88"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="64.80" end="126.30" ego="av26" foe="av27">
        <minTTC time="101.80" position="10.19,-38.99" type="3" value="0.84" speed="0.30"/>
        <maxDRAC time="101.80" position="10.19,-38.99" type="3" value="2.74" speed="0.30"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="135.90" end="156.50" ego="bg_r_E_in_S_out.3" foe="bg_r_N_in_S_out.2">
        <minTTC time="140.80" position="-15.68,-37.03" type="3" value="1.04" speed="0.00"/>
        <maxDRAC time="140.80" position="-15.68,-37.03" type="3" value="2.74" speed="0.00"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="150.40" end="157.00" ego="av45" foe="av53">
        <minTTC time="157.00" position="-38.81,-10.66" type="6" value="0.78" speed="7.88"/>
        <maxDRAC time="157.00" position="-38.81,-10.66" type="6" value="4.42" speed="7.88"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="150.40" end="157.00" ego="av53" foe="av45">
        <minTTC time="157.00" position="-38.81,-10.66" type="7" value="0.78" speed="6.91"/>
        <maxDRAC time="157.00" position="-38.81,-10.66" type="7" value="4.42" speed="6.91"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="135.90" end="156.50" ego="bg_r_N_in_S_out.2" foe="bg_r_E_in_S_out.3">
        <minTTC time="140.80" position="-15.68,-37.03" type="2" value="1.04" speed="5.68"/>
        <maxDRAC time="140.80" position="-15.68,-37.03" type="2" value="2.74" speed="5.68"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="158.30" end="179.00" ego="bg_r_S_in_W_out.3" foe="av47">
        <minTTC time="162.60" position="-32.13,24.20" type="3" value="1.05" speed="1.20"/>
        <maxDRAC time="162.50" position="-32.05,24.30" type="3" value="3.20" speed="0.94"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="158.30" end="179.00" ego="av47" foe="bg_r_S_in_W_out.3">
        <minTTC time="162.60" position="-32.13,24.20" type="2" value="1.05" speed="7.43"/>
        <maxDRAC time="162.50" position="-32.05,24.30" type="2" value="3.20" speed="7.71"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="134.40" end="221.80" ego="av50" foe="av49">
        <minTTC time="208.50" position="40.22,-5.73" type="2" value="1.17" speed="6.36"/>
        <maxDRAC time="208.50" position="40.22,-5.73" type="2" value="2.07" speed="6.36"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="134.40" end="227.00" ego="av49" foe="av50">
        <minTTC time="208.50" position="40.22,-5.73" type="3" value="1.17" speed="1.51"/>
        <maxDRAC time="208.50" position="40.22,-5.73" type="3" value="2.07" speed="1.51"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="157.20" end="232.60" ego="av59" foe="bg_r_S_in_E_out.4">
        <minTTC time="219.00" position="26.43,-30.33" type="2" value="1.43" speed="5.73"/>
        <maxDRAC time="218.90" position="26.43,-30.33" type="2" value="2.07" speed="6.01"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="157.20" end="235.80" ego="bg_r_S_in_E_out.4" foe="av59">
        <minTTC time="219.00" position="26.43,-30.33" type="3" value="1.43" speed="0.00"/>
        <maxDRAC time="218.90" position="26.43,-30.33" type="3" value="2.07" speed="0.00"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="197.00" end="237.20" ego="av52" foe="av63">
        <minTTC time="215.20" position="37.52,-14.52" type="3" value="0.45" speed="0.36"/>
        <maxDRAC time="214.60" position="37.08,-15.58" type="3" value="3.82" speed="2.09"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="197.00" end="237.20" ego="av63" foe="av52">
        <minTTC time="215.20" position="37.52,-14.52" type="2" value="0.45" speed="3.05"/>
        <maxDRAC time="214.60" position="37.08,-15.58" type="2" value="3.82" speed="7.01"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="215.50" end="243.10" ego="av79" foe="av69">
        <minTTC time="220.30" position="-5.25,68.38" type="2" value="1.49" speed="7.49"/>
        <maxDRAC time="220.20" position="-5.25,68.39" type="2" value="2.57" speed="7.84"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="215.50" end="247.10" ego="av69" foe="av79">
        <minTTC time="220.30" position="-5.25,68.38" type="3" value="1.49" speed="0.10"/>
        <maxDRAC time="220.20" position="-5.25,68.39" type="3" value="2.57" speed="0.07"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="170.00" end="266.80" ego="av60" foe="av62">
        <minTTC time="235.50" position="36.90,-15.99" type="3" value="0.72" speed="2.15"/>
        <maxDRAC time="225.70" position="14.47,-37.54" type="3" value="3.81" speed="1.19"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="170.00" end="266.80" ego="av62" foe="av60">
        <minTTC time="235.50" position="36.90,-15.99" type="2" value="0.72" speed="6.13"/>
        <maxDRAC time="225.70" position="14.47,-37.54" type="2" value="3.81" speed="7.61"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="215.10" end="279.70" ego="av76" foe="av80">
        <minTTC time="261.10" position="-7.97,-40.07" type="3" value="1.19" speed="0.52"/>
        <maxDRAC time="261.00" position="-8.01,-40.03" type="3" value="2.36" speed="0.76"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="215.10" end="279.70" ego="av80" foe="av76">
        <minTTC time="261.10" position="-7.97,-40.07" type="2" value="1.19" speed="6.07"/>
        <maxDRAC time="261.00" position="-8.01,-40.03" type="2" value="2.36" speed="6.57"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="242.20" end="307.30" ego="bg_r_W_in_N_out.6" foe="bg_r_S_in_N_out.6">
        <minTTC time="294.10" position="15.68,37.03" type="3" value="1.38" speed="0.00"/>
        <maxDRAC time="264.80" position="30.18,-20.97" type="3" value="2.10" speed="0.00"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="242.00" end="307.30" ego="bg_r_S_in_N_out.6" foe="bg_r_W_in_N_out.6">
        <minTTC time="294.10" position="15.68,37.03" type="2" value="1.38" speed="3.71"/>
        <maxDRAC time="264.80" position="30.18,-20.97" type="2" value="2.10" speed="8.99"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="246.80" end="318.80" ego="av82" foe="av87">
        <minTTC time="251.50" position="111.22,5.25" type="3" value="1.45" speed="0.03"/>
        <maxDRAC time="251.40" position="111.22,5.25" type="3" value="2.64" speed="0.03"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="246.80" end="318.80" ego="av87" foe="av82">
        <minTTC time="251.50" position="111.22,5.25" type="2" value="1.45" speed="7.49"/>
        <maxDRAC time="251.40" position="111.22,5.25" type="2" value="2.64" speed="7.84"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="257.00" end="341.10" ego="bg_r_E_in_S_out.6" foe="bg_r_E_in_S_out.7">
        <minTTC time="326.30" position="-15.68,-37.03" type="3" value="1.17" speed="0.00"/>
        <maxDRAC time="257.00" position="65.30,1.75" type="3" value="2.35" speed="0.01"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="257.00" end="341.10" ego="bg_r_E_in_S_out.7" foe="bg_r_E_in_S_out.6">
        <minTTC time="326.30" position="-15.68,-37.03" type="2" value="1.17" speed="4.51"/>
        <maxDRAC time="257.00" position="65.30,1.75" type="2" value="2.35" speed="15.14"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
</SSMLog>
