<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-20T01:03:46.301611+00:00 by Eclipse SUMO libsumo 1.28.0
<libsumoConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/libsumoConfiguration.xsd">

    <input>
        <net-file value="/work/main/networks/intersection.net.xml"/>
        <route-files value="/work/main/routes/intersection.rou.xml,/tmp/mach3-sumo-fae6v55q/intersection.background.rou.xml"/>
    </input>

    <output>
        <queue-output value="/work/main/evaluation/compare/intersection/mach3/sumo/seed3.queue.xml"/>
        <queue-output.aggregation value="60"/>
        <queue-output.percentile value="95"/>
        <tripinfo-output value="/work/main/evaluation/compare/intersection/mach3/sumo/seed3.tripinfo.xml"/>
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
        <device.ssm.file value="/work/main/evaluation/compare/intersection/mach3/sumo/seed3.ssm.xml"/>
    </ssm_device>

    <random_number>
        <seed value="3"/>
    </random_number>

</libsumoConfiguration>
-->

<SSMLog>
    <conflict begin="5.90" end="19.50" ego="bg_r_N_in_E_out.0" foe="bg_r_W_in_N_out.0">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="6.30" position="-0.81,2.19" type="10" value="3.14" speed="14.40"/>
        <PET time="15.63" position="-0.73,4.82" type="17" value="1.51" speed="6.73"/>
    </conflict>
    <conflict begin="5.90" end="20.80" ego="bg_r_N_in_E_out.0" foe="bg_r_E_in_S_out.0">
        <minTTC time="7.60" position="2.19,0.81" type="11" value="2.47" speed="14.42"/>
        <maxDRAC time="7.70" position="4.82,0.73" type="10" value="3.03" speed="14.38"/>
        <PET time="16.52" position="2.19,0.81" type="17" value="1.68" speed="8.13"/>
    </conflict>
    <conflict begin="7.20" end="21.30" ego="bg_r_E_in_W_out.0" foe="bg_r_N_in_S_out.0">
        <minTTC time="12.40" position="-4.35,1.75" type="11" value="9.15" speed="2.70"/>
        <maxDRAC time="7.40" position="-5.25,2.65" type="10" value="3.24" speed="13.36"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="5.60" end="21.30" ego="bg_r_W_in_N_out.0" foe="bg_r_N_in_S_out.0">
        <minTTC time="6.30" position="-5.25,0.18" type="10" value="3.27" speed="16.28"/>
        <maxDRAC time="6.60" position="-6.24,-1.11" type="11" value="3.83" speed="14.97"/>
        <PET time="14.87" position="-5.25,0.18" type="17" value="1.59" speed="11.67"/>
    </conflict>
    <conflict begin="7.20" end="22.80" ego="bg_r_E_in_W_out.0" foe="bg_r_N_in_E_out.0">
        <minTTC time="14.20" position="-0.10,3.65" type="10" value="3.13" speed="5.01"/>
        <maxDRAC time="7.90" position="-0.10,3.65" type="10" value="3.34" speed="13.31"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="5.90" end="22.80" ego="bg_r_W_in_N_out.0" foe="bg_r_N_in_E_out.0">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="6.30" position="-0.81,2.19" type="11" value="3.14" speed="16.28"/>
        <PET time="15.63" position="-0.73,4.82" type="17" value="1.51" speed="13.58"/>
    </conflict>
    <conflict begin="5.60" end="19.50" ego="bg_r_N_in_S_out.0" foe="bg_r_W_in_N_out.0">
        <minTTC time="6.30" position="-5.25,0.18" type="11" value="3.27" speed="15.12"/>
        <maxDRAC time="6.60" position="-6.24,-1.11" type="10" value="3.83" speed="15.09"/>
        <PET time="14.87" position="-5.25,0.18" type="17" value="1.59" speed="8.25"/>
    </conflict>
    <conflict begin="7.00" end="21.30" ego="bg_r_W_in_E_out.0" foe="bg_r_N_in_S_out.0">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="7.30" position="-5.25,-4.35" type="10" value="2.76" speed="11.99"/>
        <PET time="17.76" position="-6.15,-5.25" type="17" value="1.45" speed="6.83"/>
    </conflict>
    <conflict begin="5.90" end="20.80" ego="bg_r_E_in_S_out.0" foe="bg_r_N_in_E_out.0">
        <minTTC time="7.60" position="2.19,0.81" type="10" value="2.47" speed="14.55"/>
        <maxDRAC time="7.70" position="4.82,0.73" type="11" value="3.03" speed="14.22"/>
        <PET time="16.52" position="2.19,0.81" type="17" value="1.68" speed="12.07"/>
    </conflict>
    <conflict begin="7.60" end="23.30" ego="bg_r_E_in_S_out.0" foe="bg_r_S_in_N_out.0">
        <minTTC time="7.70" position="1.75,-3.60" type="10" value="5.02" speed="14.22"/>
        <maxDRAC time="7.80" position="3.65,0.10" type="11" value="3.12" speed="13.77"/>
        <PET time="21.91" position="1.75,-3.60" type="17" value="6.89" speed="14.57"/>
    </conflict>
    <conflict begin="7.00" end="25.30" ego="bg_r_N_in_S_out.0" foe="bg_r_W_in_E_out.0">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="7.30" position="-5.25,-4.35" type="11" value="2.76" speed="14.71"/>
        <PET time="17.76" position="-6.15,-5.25" type="17" value="1.45" speed="14.44"/>
    </conflict>
    <conflict begin="7.20" end="24.20" ego="bg_r_N_in_S_out.0" foe="bg_r_E_in_W_out.0">
        <minTTC time="12.40" position="-4.35,1.75" type="10" value="9.15" speed="1.45"/>
        <maxDRAC time="7.40" position="-5.25,2.65" type="11" value="3.24" speed="14.26"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="7.20" end="27.20" ego="bg_r_N_in_E_out.0" foe="bg_r_E_in_W_out.0">
        <minTTC time="14.20" position="-0.10,3.65" type="11" value="3.13" speed="2.01"/>
        <maxDRAC time="7.90" position="-0.10,3.65" type="11" value="3.34" speed="13.61"/>
        <PET time="24.63" position="3.60,1.75" type="17" value="7.65" speed="14.40"/>
    </conflict>
    <conflict begin="7.60" end="27.20" ego="bg_r_N_in_E_out.0" foe="bg_r_S_in_N_out.0">
        <minTTC time="7.80" position="1.75,-1.10" type="10" value="5.14" speed="14.06"/>
        <maxDRAC time="7.90" position="0.25,3.03" type="11" value="3.01" speed="13.61"/>
        <PET time="22.34" position="1.75,-1.10" type="17" value="5.27" speed="14.39"/>
    </conflict>
    <conflict begin="7.60" end="29.00" ego="bg_r_W_in_E_out.0" foe="bg_r_S_in_N_out.0">
        <minTTC time="9.90" position="0.85,-5.25" type="11" value="2.29" speed="11.84"/>
        <maxDRAC time="9.90" position="0.85,-5.25" type="11" value="1.97" speed="11.84"/>
        <PET time="21.36" position="1.75,-6.15" type="17" value="1.45" speed="11.95"/>
    </conflict>
    <conflict begin="7.60" end="20.80" ego="bg_r_S_in_N_out.0" foe="bg_r_E_in_S_out.0">
        <minTTC time="7.70" position="1.75,-3.60" type="11" value="5.02" speed="11.08"/>
        <maxDRAC time="7.80" position="3.65,0.10" type="10" value="3.12" speed="11.10"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="7.60" end="31.80" ego="bg_r_S_in_N_out.0" foe="bg_r_E_in_W_out.0">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="8.10" position="2.65,1.75" type="10" value="1.80" speed="11.08"/>
        <PET time="24.82" position="2.65,1.75" type="17" value="1.26" speed="11.08"/>
    </conflict>
    <conflict begin="7.60" end="22.80" ego="bg_r_S_in_N_out.0" foe="bg_r_N_in_E_out.0">
        <minTTC time="7.80" position="1.75,-1.10" type="11" value="5.14" speed="11.10"/>
        <maxDRAC time="7.90" position="0.25,3.03" type="10" value="3.01" speed="11.09"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="7.60" end="25.30" ego="bg_r_S_in_N_out.0" foe="bg_r_W_in_E_out.0">
        <minTTC time="9.90" position="0.85,-5.25" type="10" value="2.29" speed="11.08"/>
        <maxDRAC time="9.90" position="0.85,-5.25" type="10" value="1.97" speed="11.08"/>
        <PET time="21.36" position="1.75,-6.15" type="17" value="1.45" speed="6.65"/>
    </conflict>
    <conflict begin="7.60" end="29.00" ego="bg_r_E_in_W_out.0" foe="bg_r_S_in_N_out.0">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="8.10" position="2.65,1.75" type="11" value="1.80" speed="13.00"/>
        <PET time="24.82" position="2.65,1.75" type="17" value="1.26" speed="7.24"/>
    </conflict>
    <conflict begin="42.70" end="57.00" ego="bg_r_W_in_E_out.1" foe="bg_r_S_in_N_out.1">
        <minTTC time="43.80" position="0.85,-5.25" type="11" value="3.74" speed="12.64"/>
        <maxDRAC time="44.70" position="1.75,-6.15" type="10" value="3.46" speed="12.68"/>
        <PET time="52.29" position="0.85,-5.25" type="17" value="1.64" speed="8.59"/>
    </conflict>
    <conflict begin="42.70" end="57.00" ego="bg_r_S_in_N_out.1" foe="bg_r_W_in_E_out.1">
        <minTTC time="43.80" position="0.85,-5.25" type="10" value="3.74" speed="11.05"/>
        <maxDRAC time="44.70" position="1.75,-6.15" type="11" value="3.46" speed="11.72"/>
        <PET time="52.29" position="0.85,-5.25" type="17" value="1.64" speed="11.76"/>
    </conflict>
    <conflict begin="43.20" end="57.40" ego="bg_r_S_in_N_out.1" foe="bg_r_E_in_S_out.1">
        <minTTC time="43.80" position="1.75,-3.60" type="11" value="2.97" speed="11.05"/>
        <maxDRAC time="44.80" position="1.75,-3.60" type="11" value="3.01" speed="11.32"/>
        <PET time="56.17" position="3.65,0.10" type="17" value="5.16" speed="14.20"/>
    </conflict>
    <conflict begin="42.90" end="54.80" ego="bg_r_N_in_E_out.1" foe="av3">
        <minTTC time="43.80" position="0.18,5.25" type="10" value="2.80" speed="12.35"/>
        <maxDRAC time="45.80" position="-1.12,6.27" type="11" value="3.11" speed="11.23"/>
        <PET time="52.25" position="-1.12,6.27" type="17" value="3.11" speed="6.37"/>
    </conflict>
    <conflict begin="43.40" end="63.10" ego="bg_r_S_in_W_out.1" foe="bg_r_E_in_S_out.1">
        <minTTC time="44.60" position="0.81,-2.19" type="10" value="3.75" speed="11.91"/>
        <maxDRAC time="45.00" position="0.73,-4.82" type="11" value="1.29" speed="10.97"/>
        <PET time="59.15" position="0.73,-4.82" type="17" value="1.44" speed="7.04"/>
    </conflict>
    <conflict begin="43.20" end="63.10" ego="bg_r_N_in_E_out.1" foe="bg_r_E_in_S_out.1">
        <minTTC time="45.60" position="2.19,0.81" type="11" value="2.24" speed="12.13"/>
        <maxDRAC time="46.20" position="2.19,0.81" type="11" value="2.13" speed="9.43"/>
        <PET time="55.91" position="4.82,0.73" type="17" value="1.45" speed="12.32"/>
    </conflict>
    <conflict begin="42.90" end="54.80" ego="av3" foe="bg_r_N_in_E_out.1">
        <minTTC time="43.80" position="0.18,5.25" type="11" value="2.80" speed="7.10"/>
        <maxDRAC time="45.80" position="-1.12,6.27" type="10" value="3.11" speed="3.77"/>
        <PET time="52.25" position="-1.12,6.27" type="17" value="3.11" speed="8.30"/>
    </conflict>
    <conflict begin="43.20" end="59.80" ego="bg_r_E_in_S_out.1" foe="bg_r_N_in_E_out.1">
        <minTTC time="45.60" position="2.19,0.81" type="10" value="2.24" speed="11.74"/>
        <maxDRAC time="46.20" position="2.19,0.81" type="10" value="2.13" speed="11.47"/>
        <PET time="55.91" position="4.82,0.73" type="17" value="1.45" speed="7.00"/>
    </conflict>
    <conflict begin="43.20" end="57.00" ego="bg_r_E_in_S_out.1" foe="bg_r_S_in_N_out.1">
        <minTTC time="43.80" position="1.75,-3.60" type="10" value="2.97" speed="11.77"/>
        <maxDRAC time="44.80" position="1.75,-3.60" type="10" value="3.01" speed="11.76"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="43.40" end="66.30" ego="bg_r_E_in_S_out.1" foe="bg_r_S_in_W_out.1">
        <minTTC time="44.60" position="0.81,-2.19" type="11" value="3.75" speed="11.80"/>
        <maxDRAC time="45.00" position="0.73,-4.82" type="10" value="1.29" speed="11.68"/>
        <PET time="59.15" position="0.73,-4.82" type="17" value="1.44" speed="11.70"/>
    </conflict>
    <conflict begin="77.30" end="91.00" ego="av11" foe="bg_r_E_in_S_out.2">
        <minTTC time="78.70" position="6.27,1.12" type="10" value="2.32" speed="4.62"/>
        <maxDRAC time="80.30" position="6.27,1.12" type="10" value="3.08" speed="1.84"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="77.50" end="87.70" ego="bg_r_E_in_S_out.2" foe="av11">
        <minTTC time="78.70" position="6.27,1.12" type="11" value="2.32" speed="15.40"/>
        <maxDRAC time="80.30" position="6.27,1.12" type="11" value="3.08" speed="9.76"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="80.00" end="102.70" ego="bg_r_E_in_W_out.2" foe="bg_r_W_in_N_out.2">
        <minTTC time="81.60" position="1.87,5.25" type="11" value="3.69" speed="11.18"/>
        <maxDRAC time="83.40" position="0.46,4.31" type="10" value="1.01" speed="6.52"/>
        <PET time="98.88" position="1.87,5.25" type="17" value="1.27" speed="7.72"/>
    </conflict>
    <conflict begin="78.70" end="102.20" ego="bg_r_N_in_E_out.2" foe="bg_r_E_in_S_out.2">
        <minTTC time="79.10" position="2.19,0.81" type="11" value="4.37" speed="12.63"/>
        <maxDRAC time="79.20" position="4.82,0.73" type="10" value="3.53" speed="12.63"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="80.30" end="105.30" ego="bg_r_S_in_N_out.2" foe="bg_r_W_in_E_out.2">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="80.60" position="0.85,-5.25" type="10" value="2.10" speed="6.61"/>
        <PET time="101.78" position="5.25,-6.15" type="17" value="1.46" speed="6.53"/>
    </conflict>
    <conflict begin="78.20" end="105.30" ego="bg_r_E_in_S_out.2" foe="bg_r_W_in_E_out.2">
        <minTTC time="78.30" position="-1.87,-5.25" type="10" value="4.25" speed="15.30"/>
        <maxDRAC time="79.10" position="-0.46,-4.31" type="11" value="2.71" speed="15.10"/>
        <PET time="98.57" position="-1.87,-5.25" type="17" value="1.39" speed="13.26"/>
    </conflict>
    <conflict begin="78.70" end="105.10" ego="bg_r_E_in_S_out.2" foe="bg_r_N_in_E_out.2">
        <minTTC time="79.10" position="2.19,0.81" type="10" value="4.37" speed="15.10"/>
        <maxDRAC time="79.20" position="4.82,0.73" type="11" value="3.53" speed="14.68"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="78.20" end="105.30" ego="av15" foe="bg_r_W_in_E_out.2">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="80.50" position="-6.18,-5.25" type="10" value="3.36" speed="7.64"/>
        <PET time="97.67" position="-6.17,-5.25" type="17" value="3.54" speed="8.30"/>
    </conflict>
    <conflict begin="80.00" end="105.60" ego="bg_r_W_in_N_out.2" foe="bg_r_E_in_W_out.2">
        <minTTC time="81.60" position="1.87,5.25" type="10" value="3.69" speed="11.72"/>
        <maxDRAC time="83.40" position="0.46,4.31" type="11" value="1.01" speed="5.95"/>
        <PET time="98.88" position="1.87,5.25" type="17" value="1.27" speed="11.76"/>
    </conflict>
    <conflict begin="78.20" end="99.20" ego="bg_r_W_in_E_out.2" foe="av15">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="80.50" position="-6.18,-5.25" type="11" value="3.36" speed="13.13"/>
        <PET time="97.67" position="-6.17,-5.25" type="17" value="3.54" speed="6.48"/>
    </conflict>
    <conflict begin="78.20" end="102.20" ego="bg_r_W_in_E_out.2" foe="bg_r_E_in_S_out.2">
        <minTTC time="78.30" position="-1.87,-5.25" type="11" value="4.25" speed="13.59"/>
        <maxDRAC time="79.10" position="-0.46,-4.31" type="10" value="2.71" speed="13.49"/>
        <PET time="98.57" position="-1.87,-5.25" type="17" value="1.39" speed="7.76"/>
    </conflict>
    <conflict begin="80.30" end="109.40" ego="bg_r_W_in_E_out.2" foe="bg_r_S_in_N_out.2">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="80.60" position="0.85,-5.25" type="11" value="2.10" speed="12.68"/>
        <PET time="101.78" position="5.25,-6.15" type="17" value="1.46" speed="13.54"/>
    </conflict>
    <conflict begin="114.20" end="129.90" ego="av16" foe="bg_r_N_in_E_out.3">
        <minTTC time="116.90" position="-0.73,4.85" type="12" value="1.90" speed="4.81"/>
        <maxDRAC time="116.90" position="-0.73,4.85" type="12" value="3.39" speed="4.81"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="100.70" end="136.50" ego="av21" foe="av14">
        <minTTC time="121.70" position="-5.25,1.90" type="11" value="2.26" speed="2.53"/>
        <maxDRAC time="121.70" position="-5.25,1.90" type="11" value="0.54" speed="2.53"/>
        <PET time="127.05" position="-4.28,0.45" type="17" value="1.33" speed="8.30"/>
    </conflict>
    <conflict begin="114.50" end="123.20" ego="bg_r_N_in_E_out.3" foe="av16">
        <minTTC time="116.90" position="-0.73,4.85" type="13" value="1.90" speed="12.89"/>
        <maxDRAC time="116.90" position="-0.73,4.85" type="13" value="3.39" speed="12.89"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="114.50" end="137.20" ego="bg_r_N_in_E_out.3" foe="bg_r_E_in_S_out.3">
        <minTTC time="124.80" position="2.19,0.81" type="11" value="47.35" speed="0.23"/>
        <maxDRAC time="115.40" position="4.82,0.73" type="10" value="3.58" speed="12.99"/>
        <PET time="132.57" position="2.19,0.81" type="17" value="1.71" speed="8.34"/>
    </conflict>
    <conflict begin="114.50" end="137.20" ego="bg_r_E_in_S_out.3" foe="bg_r_N_in_E_out.3">
        <minTTC time="124.80" position="2.19,0.81" type="10" value="47.35" speed="1.02"/>
        <maxDRAC time="115.40" position="4.82,0.73" type="11" value="3.58" speed="14.41"/>
        <PET time="132.57" position="2.19,0.81" type="17" value="1.71" speed="9.99"/>
    </conflict>
    <conflict begin="114.70" end="140.30" ego="bg_r_E_in_S_out.3" foe="bg_r_W_in_E_out.3">
        <minTTC time="115.30" position="-1.87,-5.25" type="10" value="4.00" speed="14.86"/>
        <maxDRAC time="115.40" position="-0.46,-4.31" type="11" value="2.84" speed="14.41"/>
        <PET time="133.55" position="-1.87,-5.25" type="17" value="1.42" speed="11.94"/>
    </conflict>
    <conflict begin="114.70" end="137.20" ego="bg_r_W_in_E_out.3" foe="bg_r_E_in_S_out.3">
        <minTTC time="115.30" position="-1.87,-5.25" type="11" value="4.00" speed="12.68"/>
        <maxDRAC time="115.40" position="-0.46,-4.31" type="10" value="2.84" speed="12.60"/>
        <PET time="133.55" position="-1.87,-5.25" type="17" value="1.42" speed="7.76"/>
    </conflict>
    <conflict begin="100.70" end="131.70" ego="av14" foe="av21">
        <minTTC time="121.70" position="-5.25,1.90" type="10" value="2.26" speed="2.34"/>
        <maxDRAC time="121.70" position="-5.25,1.90" type="10" value="0.54" speed="2.34"/>
        <PET time="127.05" position="-4.28,0.45" type="17" value="1.33" speed="3.98"/>
    </conflict>
    <conflict begin="114.70" end="144.30" ego="bg_r_W_in_E_out.3" foe="bg_r_S_in_N_out.3">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="114.70" position="1.75,-6.15" type="10" value="1.24" speed="12.60"/>
        <PET time="136.70" position="5.25,-6.15" type="17" value="1.40" speed="12.62"/>
    </conflict>
    <conflict begin="114.70" end="140.30" ego="bg_r_S_in_N_out.3" foe="bg_r_W_in_E_out.3">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="114.70" position="1.75,-6.15" type="11" value="1.24" speed="11.66"/>
        <PET time="136.70" position="5.25,-6.15" type="17" value="1.40" speed="6.52"/>
    </conflict>
    <conflict begin="115.10" end="150.50" ego="bg_r_N_in_S_out.3" foe="bg_r_E_in_W_out.3">
        <minTTC time="115.40" position="-4.35,1.75" type="10" value="4.11" speed="11.91"/>
        <maxDRAC time="115.50" position="-4.35,1.75" type="10" value="1.65" speed="11.82"/>
        <PET time="146.87" position="-5.25,6.15" type="17" value="1.42" speed="6.84"/>
    </conflict>
    <conflict begin="115.10" end="154.40" ego="bg_r_E_in_W_out.3" foe="bg_r_N_in_S_out.3">
        <minTTC time="115.40" position="-4.35,1.75" type="11" value="4.11" speed="14.11"/>
        <maxDRAC time="115.50" position="-4.35,1.75" type="11" value="1.65" speed="13.89"/>
        <PET time="146.87" position="-5.25,6.15" type="17" value="1.42" speed="13.90"/>
    </conflict>
    <conflict begin="149.50" end="165.00" ego="av24" foe="bg_r_E_in_S_out.4">
        <minTTC time="151.60" position="6.27,1.12" type="12" value="1.91" speed="0.00"/>
        <maxDRAC time="151.60" position="6.27,1.12" type="12" value="3.76" speed="0.00"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="128.70" end="170.80" ego="av27" foe="av23">
        <minTTC time="157.40" position="-6.27,-1.12" type="12" value="1.98" speed="3.90"/>
        <maxDRAC time="157.40" position="-6.27,-1.12" type="12" value="0.20" speed="3.90"/>
        <PET time="159.65" position="-6.27,-1.12" type="17" value="1.25" speed="8.30"/>
    </conflict>
    <conflict begin="128.70" end="164.20" ego="av23" foe="av27">
        <minTTC time="157.40" position="-6.27,-1.12" type="13" value="1.98" speed="0.81"/>
        <maxDRAC time="157.40" position="-6.27,-1.12" type="13" value="0.20" speed="0.81"/>
        <PET time="159.65" position="-6.27,-1.12" type="17" value="1.25" speed="1.30"/>
    </conflict>
    <conflict begin="151.70" end="181.30" ego="bg_r_S_in_N_out.4" foe="bg_r_E_in_S_out.4">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="151.70" position="3.65,0.10" type="10" value="3.10" speed="11.06"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="149.80" end="159.50" ego="bg_r_E_in_S_out.4" foe="av24">
        <minTTC time="151.60" position="6.27,1.12" type="13" value="1.91" speed="14.34"/>
        <maxDRAC time="151.60" position="6.27,1.12" type="13" value="3.76" speed="14.34"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="150.30" end="184.30" ego="bg_r_E_in_S_out.4" foe="bg_r_W_in_E_out.4">
        <minTTC time="151.40" position="-1.87,-5.25" type="10" value="3.33" speed="14.63"/>
        <maxDRAC time="151.60" position="-0.46,-4.31" type="11" value="2.64" speed="14.34"/>
        <PET time="177.55" position="-1.87,-5.25" type="17" value="1.31" speed="12.92"/>
    </conflict>
    <conflict begin="151.70" end="183.40" ego="bg_r_E_in_S_out.4" foe="bg_r_S_in_N_out.4">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="151.70" position="3.65,0.10" type="11" value="3.10" speed="13.89"/>
        <PET time="181.70" position="5.25,-0.18" type="17" value="6.70" speed="14.60"/>
    </conflict>
    <conflict begin="151.70" end="184.30" ego="bg_r_S_in_N_out.4" foe="bg_r_W_in_E_out.4">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="152.70" position="0.85,-5.25" type="10" value="2.77" speed="10.96"/>
        <PET time="180.61" position="5.25,-6.15" type="17" value="1.36" speed="6.97"/>
    </conflict>
    <conflict begin="150.30" end="181.30" ego="bg_r_W_in_E_out.4" foe="bg_r_E_in_S_out.4">
        <minTTC time="151.40" position="-1.87,-5.25" type="11" value="3.33" speed="13.33"/>
        <maxDRAC time="151.60" position="-0.46,-4.31" type="10" value="2.64" speed="13.31"/>
        <PET time="177.55" position="-1.87,-5.25" type="17" value="1.31" speed="7.93"/>
    </conflict>
    <conflict begin="151.70" end="188.20" ego="bg_r_W_in_E_out.4" foe="bg_r_S_in_N_out.4">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="152.70" position="0.85,-5.25" type="11" value="2.77" speed="12.86"/>
        <PET time="180.61" position="5.25,-6.15" type="17" value="1.36" speed="13.35"/>
    </conflict>
    <conflict begin="151.90" end="184.30" ego="bg_r_W_in_E_out.4" foe="bg_r_N_in_S_out.4">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="155.00" position="-6.15,-5.25" type="11" value="0.46" speed="2.58"/>
        <PET time="179.22" position="-5.25,-4.35" type="17" value="1.28" speed="10.86"/>
    </conflict>
    <conflict begin="150.40" end="188.60" ego="bg_r_N_in_E_out.4" foe="bg_r_W_in_N_out.3">
        <minTTC time="153.70" position="-0.81,2.19" type="10" value="25.84" speed="6.07"/>
        <maxDRAC time="154.10" position="-0.73,4.82" type="11" value="0.31" speed="5.23"/>
        <PET time="184.66" position="-0.73,4.82" type="17" value="1.45" speed="6.77"/>
    </conflict>
    <conflict begin="151.90" end="184.30" ego="bg_r_N_in_S_out.4" foe="bg_r_W_in_E_out.4">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="155.00" position="-6.15,-5.25" type="10" value="0.46" speed="5.78"/>
        <PET time="179.22" position="-5.25,-4.35" type="17" value="1.28" speed="9.24"/>
    </conflict>
    <conflict begin="150.40" end="191.90" ego="bg_r_W_in_N_out.3" foe="bg_r_N_in_E_out.4">
        <minTTC time="153.70" position="-0.81,2.19" type="11" value="25.84" speed="0.70"/>
        <maxDRAC time="154.10" position="-0.73,4.82" type="10" value="0.31" speed="0.85"/>
        <PET time="184.66" position="-0.73,4.82" type="17" value="1.45" speed="11.93"/>
    </conflict>
    <conflict begin="154.30" end="194.90" ego="bg_r_S_in_W_out.4" foe="av32">
        <minTTC time="183.30" position="-5.25,1.87" type="10" value="2.66" speed="4.63"/>
        <maxDRAC time="154.30" position="-4.28,0.45" type="11" value="0.47" speed="8.71"/>
        <PET time="186.85" position="-5.25,1.87" type="17" value="1.43" speed="13.59"/>
    </conflict>
    <conflict begin="185.90" end="200.40" ego="bg_r_N_in_E_out.5" foe="bg_r_E_in_W_out.4">
        <minTTC time="187.70" position="-0.10,3.65" type="11" value="2.11" speed="14.43"/>
        <maxDRAC time="187.90" position="-0.10,3.65" type="11" value="3.35" speed="13.61"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="185.90" end="203.10" ego="bg_r_N_in_E_out.5" foe="bg_r_W_in_N_out.4">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="187.80" position="-0.73,4.82" type="11" value="0.16" speed="14.01"/>
        <PET time="199.26" position="-0.73,4.82" type="17" value="1.47" speed="6.97"/>
    </conflict>
    <conflict begin="185.50" end="200.80" ego="bg_r_E_in_W_out.4" foe="bg_r_N_in_E_out.5">
        <minTTC time="187.70" position="-0.10,3.65" type="10" value="2.11" speed="1.93"/>
        <maxDRAC time="187.90" position="-0.10,3.65" type="10" value="3.35" speed="1.91"/>
        <PET time="199.53" position="-0.10,3.65" type="17" value="5.60" speed="15.43"/>
    </conflict>
    <conflict begin="161.20" end="203.00" ego="av33" foe="av35">
        <minTTC time="192.00" position="5.25,-6.17" type="12" value="1.34" speed="3.35"/>
        <maxDRAC time="191.70" position="5.25,-6.17" type="12" value="0.58" speed="3.81"/>
        <PET time="194.53" position="5.25,-6.17" type="17" value="1.48" speed="8.30"/>
    </conflict>
    <conflict begin="186.80" end="206.40" ego="bg_r_E_in_W_out.5" foe="bg_r_N_in_E_out.5">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="188.00" position="-0.10,3.65" type="10" value="3.14" speed="9.93"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="185.90" end="206.40" ego="bg_r_W_in_N_out.4" foe="bg_r_N_in_E_out.5">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="187.80" position="-0.73,4.82" type="10" value="0.16" speed="0.10"/>
        <PET time="199.26" position="-0.73,4.82" type="17" value="1.47" speed="13.04"/>
    </conflict>
    <conflict begin="161.20" end="198.20" ego="av35" foe="av33">
        <minTTC time="192.00" position="5.25,-6.17" type="13" value="1.34" speed="1.75"/>
        <maxDRAC time="191.70" position="5.25,-6.17" type="13" value="0.58" speed="1.83"/>
        <PET time="194.53" position="5.25,-6.17" type="17" value="1.48" speed="4.26"/>
    </conflict>
    <conflict begin="186.50" end="210.20" ego="bg_r_N_in_E_out.5" foe="bg_r_S_in_N_out.5">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="187.80" position="0.25,3.03" type="11" value="3.25" speed="14.01"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="186.80" end="210.40" ego="bg_r_N_in_E_out.5" foe="bg_r_E_in_W_out.5">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="188.00" position="-0.10,3.65" type="11" value="3.14" speed="13.16"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="186.80" end="216.60" ego="bg_r_E_in_W_out.5" foe="bg_r_S_in_N_out.5">
        <minTTC time="188.60" position="2.65,1.75" type="11" value="3.60" speed="10.63"/>
        <maxDRAC time="186.80" position="2.65,1.75" type="11" value="0.78" speed="11.99"/>
        <PET time="212.44" position="2.65,1.75" type="17" value="1.30" speed="7.44"/>
    </conflict>
    <conflict begin="186.50" end="206.40" ego="bg_r_S_in_N_out.5" foe="bg_r_N_in_E_out.5">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="187.80" position="0.25,3.03" type="10" value="3.25" speed="13.03"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="186.50" end="216.60" ego="bg_r_S_in_N_out.5" foe="bg_r_W_in_E_out.5">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="186.50" position="0.85,-1.75" type="10" value="1.82" speed="13.01"/>
        <PET time="212.20" position="0.85,-1.75" type="17" value="1.49" speed="12.57"/>
    </conflict>
    <conflict begin="186.80" end="219.40" ego="bg_r_S_in_N_out.5" foe="bg_r_E_in_W_out.5">
        <minTTC time="188.60" position="2.65,1.75" type="10" value="3.60" speed="13.01"/>
        <maxDRAC time="186.80" position="2.65,1.75" type="10" value="0.78" speed="13.03"/>
        <PET time="212.44" position="2.65,1.75" type="17" value="1.30" speed="13.07"/>
    </conflict>
    <conflict begin="186.50" end="216.60" ego="bg_r_W_in_E_out.5" foe="bg_r_S_in_N_out.5">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="186.50" position="0.85,-1.75" type="11" value="1.82" speed="13.88"/>
        <PET time="212.20" position="0.85,-1.75" type="17" value="1.49" speed="8.73"/>
    </conflict>
    <conflict begin="187.90" end="224.20" ego="bg_r_W_in_N_out.5" foe="bg_r_S_in_W_out.5">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="188.20" position="-4.82,-0.73" type="11" value="0.51" speed="9.32"/>
        <PET time="220.29" position="-4.82,-0.73" type="17" value="1.42" speed="7.00"/>
    </conflict>
    <conflict begin="187.90" end="227.50" ego="bg_r_S_in_W_out.5" foe="bg_r_W_in_N_out.5">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="188.20" position="-4.82,-0.73" type="10" value="0.51" speed="12.63"/>
        <PET time="220.29" position="-4.82,-0.73" type="17" value="1.42" speed="13.48"/>
    </conflict>
    <conflict begin="233.40" end="264.10" ego="av65" foe="av57">
        <minTTC time="253.50" position="-1.90,-5.25" type="11" value="2.39" speed="1.28"/>
        <maxDRAC time="247.40" position="-0.45,-4.28" type="10" value="0.46" speed="2.01"/>
        <PET time="257.51" position="-0.45,-4.28" type="17" value="0.60" speed="8.28"/>
    </conflict>
    <conflict begin="233.40" end="263.10" ego="av57" foe="av65">
        <minTTC time="253.50" position="-1.90,-5.25" type="10" value="2.39" speed="0.81"/>
        <maxDRAC time="247.40" position="-0.45,-4.28" type="11" value="0.46" speed="2.63"/>
        <PET time="257.51" position="-0.45,-4.28" type="17" value="0.60" speed="5.40"/>
    </conflict>
    <conflict begin="249.60" end="282.60" ego="av69" foe="av58">
        <minTTC time="271.40" position="5.25,-1.90" type="11" value="2.61" speed="2.73"/>
        <maxDRAC time="271.80" position="4.28,-0.45" type="10" value="1.32" speed="2.39"/>
        <PET time="276.23" position="4.28,-0.45" type="17" value="1.02" speed="8.30"/>
    </conflict>
    <conflict begin="260.00" end="287.80" ego="bg_r_E_in_W_out.7" foe="bg_r_N_in_E_out.6">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="268.10" position="0.18,5.25" type="11" value="0.35" speed="4.26"/>
        <PET time="283.70" position="-1.11,6.24" type="17" value="1.46" speed="13.80"/>
    </conflict>
    <conflict begin="260.10" end="287.80" ego="bg_r_W_in_N_out.6" foe="bg_r_E_in_W_out.7">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="260.10" position="1.10,1.75" type="10" value="0.36" speed="1.02"/>
        <PET time="281.01" position="1.87,5.25" type="17" value="1.43" speed="12.40"/>
    </conflict>
    <conflict begin="249.60" end="281.10" ego="av58" foe="av69">
        <minTTC time="271.40" position="5.25,-1.90" type="10" value="2.61" speed="3.11"/>
        <maxDRAC time="271.80" position="4.28,-0.45" type="11" value="1.32" speed="3.08"/>
        <PET time="276.23" position="4.28,-0.45" type="17" value="1.02" speed="6.88"/>
    </conflict>
    <conflict begin="260.10" end="284.60" ego="bg_r_E_in_W_out.7" foe="bg_r_W_in_N_out.6">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="260.10" position="1.10,1.75" type="11" value="0.36" speed="6.55"/>
        <PET time="281.01" position="1.87,5.25" type="17" value="1.43" speed="7.61"/>
    </conflict>
    <conflict begin="260.00" end="287.80" ego="bg_r_N_in_E_out.6" foe="bg_r_E_in_W_out.7">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="268.10" position="0.18,5.25" type="10" value="0.35" speed="0.73"/>
        <PET time="283.70" position="-1.11,6.24" type="17" value="1.46" speed="6.93"/>
    </conflict>
    <conflict begin="233.00" end="297.80" ego="av64" foe="bg_r_S_in_N_out.6">
        <minTTC time="289.80" position="0.25,3.03" type="11" value="2.85" speed="1.76"/>
        <maxDRAC time="289.50" position="0.25,3.03" type="11" value="0.31" speed="1.85"/>
        <PET time="292.89" position="0.25,3.03" type="17" value="0.72" speed="5.38"/>
    </conflict>
    <conflict begin="260.90" end="297.80" ego="bg_r_W_in_E_out.7" foe="bg_r_S_in_N_out.6">
        <minTTC time="262.90" position="1.75,-6.15" type="10" value="35.08" speed="9.46"/>
        <maxDRAC time="265.50" position="0.85,-5.25" type="11" value="1.57" speed="7.47"/>
        <PET time="290.25" position="1.75,-6.15" type="17" value="1.49" speed="9.53"/>
    </conflict>
    <conflict begin="233.00" end="300.80" ego="bg_r_S_in_N_out.6" foe="av64">
        <minTTC time="289.80" position="0.25,3.03" type="10" value="2.85" speed="3.29"/>
        <maxDRAC time="289.50" position="0.25,3.03" type="10" value="0.31" speed="2.67"/>
        <PET time="292.89" position="0.25,3.03" type="17" value="0.72" speed="12.50"/>
    </conflict>
    <conflict begin="260.90" end="294.30" ego="bg_r_S_in_N_out.6" foe="bg_r_W_in_E_out.7">
        <minTTC time="262.90" position="1.75,-6.15" type="11" value="35.08" speed="0.63"/>
        <maxDRAC time="265.50" position="0.85,-5.25" type="10" value="1.57" speed="1.15"/>
        <PET time="290.25" position="1.75,-6.15" type="17" value="1.49" speed="6.70"/>
    </conflict>
    <conflict begin="262.50" end="315.50" ego="bg_r_N_in_S_out.7" foe="bg_r_S_in_W_out.6">
        <minTTC time="290.50" position="-5.25,1.87" type="11" value="7.53" speed="2.10"/>
        <maxDRAC time="291.10" position="-4.31,0.46" type="10" value="0.47" speed="2.57"/>
        <PET time="311.84" position="-5.25,1.87" type="17" value="1.39" speed="7.55"/>
    </conflict>
    <conflict begin="262.50" end="318.60" ego="bg_r_S_in_W_out.6" foe="bg_r_N_in_S_out.7">
        <minTTC time="290.50" position="-5.25,1.87" type="10" value="7.53" speed="3.24"/>
        <maxDRAC time="291.10" position="-4.31,0.46" type="11" value="0.47" speed="4.00"/>
        <PET time="311.84" position="-5.25,1.87" type="17" value="1.39" speed="13.34"/>
    </conflict>
    <conflict begin="268.60" end="321.90" ego="av78" foe="av72">
        <minTTC time="311.90" position="4.28,-0.45" type="12" value="1.99" speed="0.47"/>
        <maxDRAC time="311.80" position="4.28,-0.45" type="12" value="0.53" speed="0.96"/>
        <PET time="315.29" position="4.28,-0.45" type="17" value="0.63" speed="8.20"/>
    </conflict>
    <conflict begin="268.60" end="321.10" ego="av72" foe="av78">
        <minTTC time="311.90" position="4.28,-0.45" type="13" value="1.99" speed="2.00"/>
        <maxDRAC time="311.80" position="4.28,-0.45" type="13" value="0.53" speed="2.10"/>
        <PET time="315.29" position="4.28,-0.45" type="17" value="0.63" speed="4.03"/>
    </conflict>
    <conflict begin="295.80" end="326.30" ego="bg_r_W_in_E_out.8" foe="av70">
        <minTTC time="320.30" position="-1.90,-5.25" type="13" value="5.98" speed="1.32"/>
        <maxDRAC time="298.50" position="-1.90,-5.25" type="11" value="1.12" speed="8.86"/>
        <PET time="322.50" position="-1.90,-5.25" type="17" value="1.37" speed="7.79"/>
    </conflict>
    <conflict begin="295.80" end="329.30" ego="av70" foe="bg_r_W_in_E_out.8">
        <minTTC time="320.30" position="-1.90,-5.25" type="12" value="5.98" speed="4.85"/>
        <maxDRAC time="298.50" position="-1.90,-5.25" type="10" value="1.12" speed="2.34"/>
        <PET time="322.50" position="-1.90,-5.25" type="17" value="1.37" speed="8.30"/>
    </conflict>
    <conflict begin="303.10" end="348.10" ego="bg_r_N_in_E_out.7" foe="av87">
        <minTTC time="337.40" position="5.25,-1.87" type="10" value="2.39" speed="3.38"/>
        <maxDRAC time="337.40" position="5.25,-1.87" type="10" value="0.61" speed="3.38"/>
        <PET time="340.59" position="5.25,-1.87" type="17" value="0.53" speed="12.76"/>
    </conflict>
    <conflict begin="329.10" end="347.00" ego="bg_r_S_in_N_out.7" foe="bg_r_W_in_E_out.9">
        <minTTC time="331.00" position="0.85,-5.25" type="10" value="2.44" speed="2.08"/>
        <maxDRAC time="331.10" position="0.85,-5.25" type="10" value="3.07" speed="1.99"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="303.10" end="352.20" ego="av87" foe="bg_r_E_in_W_out.8">
        <minTTC time="308.60" position="5.25,4.35" type="11" value="11.05" speed="4.22"/>
        <maxDRAC time="331.90" position="6.17,5.25" type="10" value="0.32" speed="1.43"/>
        <PET time="344.50" position="6.17,5.25" type="17" value="1.49" speed="8.30"/>
    </conflict>
    <conflict begin="303.10" end="345.10" ego="av87" foe="bg_r_N_in_E_out.7">
        <minTTC time="337.40" position="5.25,-1.87" type="11" value="2.39" speed="2.91"/>
        <maxDRAC time="337.40" position="5.25,-1.87" type="11" value="0.61" speed="2.91"/>
        <PET time="340.59" position="5.25,-1.87" type="17" value="0.53" speed="6.13"/>
    </conflict>
    <conflict begin="264.60" end="354.80" ego="bg_r_E_in_S_out.7" foe="bg_r_S_in_W_out.7">
        <minTTC time="307.50" position="0.73,-4.82" type="10" value="25.91" speed="1.54"/>
        <maxDRAC time="291.50" position="0.73,-4.82" type="10" value="0.07" speed="0.75"/>
        <PET time="347.64" position="0.73,-4.82" type="17" value="1.47" speed="13.24"/>
    </conflict>
    <conflict begin="303.10" end="348.10" ego="bg_r_E_in_W_out.8" foe="av87">
        <minTTC time="308.60" position="5.25,4.35" type="10" value="11.05" speed="2.57"/>
        <maxDRAC time="331.90" position="6.17,5.25" type="11" value="0.32" speed="3.82"/>
        <PET time="344.50" position="6.17,5.25" type="17" value="1.49" speed="6.50"/>
    </conflict>
    <conflict begin="264.60" end="351.50" ego="bg_r_S_in_W_out.7" foe="bg_r_E_in_S_out.7">
        <minTTC time="307.50" position="0.73,-4.82" type="11" value="25.91" speed="0.75"/>
        <maxDRAC time="291.50" position="0.73,-4.82" type="11" value="0.07" speed="2.10"/>
        <PET time="347.64" position="0.73,-4.82" type="17" value="1.47" speed="6.98"/>
    </conflict>
    <conflict begin="329.50" end="342.30" ego="bg_r_W_in_E_out.9" foe="bg_r_S_in_N_out.7">
        <minTTC time="331.00" position="0.85,-5.25" type="11" value="2.44" speed="15.29"/>
        <maxDRAC time="331.10" position="0.85,-5.25" type="11" value="3.07" speed="14.84"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="330.90" end="371.00" ego="bg_r_W_in_N_out.7" foe="bg_r_E_in_W_out.9">
        <minTTC time="348.50" position="1.87,5.25" type="10" value="4.18" speed="4.58"/>
        <maxDRAC time="348.60" position="0.46,4.31" type="11" value="0.49" speed="4.15"/>
        <PET time="364.19" position="1.87,5.25" type="17" value="1.26" speed="11.83"/>
    </conflict>
    <conflict begin="330.90" end="375.10" ego="bg_r_E_in_W_out.9" foe="bg_r_N_in_S_out.9">
        <minTTC time="349.10" position="-4.35,5.25" type="11" value="3.94" speed="4.54"/>
        <maxDRAC time="330.90" position="-5.25,2.65" type="10" value="1.48" speed="9.46"/>
        <PET time="367.44" position="-5.25,6.15" type="17" value="1.48" speed="14.34"/>
    </conflict>
    <conflict begin="330.90" end="368.00" ego="bg_r_E_in_W_out.9" foe="bg_r_W_in_N_out.7">
        <minTTC time="348.50" position="1.87,5.25" type="11" value="4.18" speed="3.37"/>
        <maxDRAC time="348.60" position="0.46,4.31" type="10" value="0.49" speed="3.63"/>
        <PET time="364.19" position="1.87,5.25" type="17" value="1.26" speed="7.67"/>
    </conflict>
    <conflict begin="330.90" end="375.40" ego="bg_r_S_in_N_out.9" foe="bg_r_N_in_E_out.8">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="352.60" position="4.31,-0.46" type="10" value="0.13" speed="1.23"/>
        <PET time="371.55" position="5.25,-1.87" type="17" value="1.25" speed="7.80"/>
    </conflict>
    <conflict begin="330.90" end="371.00" ego="bg_r_N_in_S_out.9" foe="bg_r_E_in_W_out.9">
        <minTTC time="349.10" position="-4.35,5.25" type="10" value="3.94" speed="2.98"/>
        <maxDRAC time="330.90" position="-5.25,2.65" type="11" value="1.48" speed="12.27"/>
        <PET time="367.44" position="-5.25,6.15" type="17" value="1.48" speed="6.57"/>
    </conflict>
    <conflict begin="330.90" end="378.30" ego="bg_r_N_in_E_out.8" foe="bg_r_S_in_N_out.9">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="352.60" position="4.31,-0.46" type="11" value="0.13" speed="2.12"/>
        <PET time="371.55" position="5.25,-1.87" type="17" value="1.25" speed="12.64"/>
    </conflict>
    <conflict begin="366.90" end="388.80" ego="bg_r_E_in_S_out.10" foe="bg_r_N_in_E_out.9">
        <minTTC time="368.70" position="2.19,0.81" type="10" value="3.11" speed="12.20"/>
        <maxDRAC time="368.70" position="2.19,0.81" type="10" value="0.37" speed="12.20"/>
        <PET time="384.95" position="4.82,0.73" type="17" value="1.49" speed="6.96"/>
    </conflict>
    <conflict begin="366.90" end="390.00" ego="bg_r_E_in_S_out.10" foe="bg_r_W_in_E_out.10">
        <minTTC time="367.40" position="-0.46,-4.31" type="11" value="4.62" speed="12.32"/>
        <maxDRAC time="367.50" position="-1.87,-5.25" type="10" value="1.65" speed="12.26"/>
        <PET time="388.34" position="-1.87,-5.25" type="17" value="1.25" speed="12.26"/>
    </conflict>
    <conflict begin="367.60" end="390.00" ego="bg_r_E_in_W_out.10" foe="bg_r_N_in_S_out.10">
        <minTTC time="368.20" position="-4.35,5.25" type="11" value="4.80" speed="11.91"/>
        <maxDRAC time="368.40" position="-5.25,6.15" type="10" value="1.76" speed="11.95"/>
        <PET time="386.03" position="-4.35,5.25" type="17" value="1.28" speed="9.31"/>
    </conflict>
    <conflict begin="366.90" end="390.00" ego="bg_r_N_in_E_out.9" foe="bg_r_E_in_S_out.10">
        <minTTC time="368.70" position="2.19,0.81" type="11" value="3.11" speed="4.29"/>
        <maxDRAC time="368.70" position="2.19,0.81" type="11" value="0.37" speed="4.29"/>
        <PET time="384.95" position="4.82,0.73" type="17" value="1.49" speed="12.09"/>
    </conflict>
    <conflict begin="367.00" end="390.00" ego="bg_r_N_in_S_out.10" foe="bg_r_W_in_E_out.10">
        <minTTC time="372.00" position="-5.25,-4.35" type="11" value="3.03" speed="6.98"/>
        <maxDRAC time="367.60" position="-6.15,-5.25" type="10" value="1.87" speed="12.12"/>
        <PET time="387.47" position="-6.15,-5.25" type="17" value="1.45" speed="12.10"/>
    </conflict>
    <conflict begin="367.00" end="390.00" ego="bg_r_N_in_S_out.10" foe="bg_r_W_in_N_out.8">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="372.30" position="-5.25,0.18" type="11" value="0.19" speed="6.01"/>
        <PET time="386.99" position="-6.24,-1.11" type="17" value="1.47" speed="12.16"/>
    </conflict>
    <conflict begin="367.60" end="390.00" ego="bg_r_N_in_S_out.10" foe="bg_r_E_in_W_out.10">
        <minTTC time="368.20" position="-4.35,5.25" type="10" value="4.80" speed="11.81"/>
        <maxDRAC time="368.40" position="-5.25,6.15" type="11" value="1.76" speed="11.43"/>
        <PET time="386.03" position="-4.35,5.25" type="17" value="1.28" speed="11.22"/>
    </conflict>
    <conflict begin="366.90" end="390.00" ego="bg_r_W_in_E_out.10" foe="bg_r_E_in_S_out.10">
        <minTTC time="367.40" position="-0.46,-4.31" type="10" value="4.62" speed="12.92"/>
        <maxDRAC time="367.50" position="-1.87,-5.25" type="11" value="1.65" speed="12.51"/>
        <PET time="388.34" position="-1.87,-5.25" type="17" value="1.25" speed="7.83"/>
    </conflict>
    <conflict begin="367.00" end="390.00" ego="bg_r_W_in_E_out.10" foe="bg_r_N_in_S_out.10">
        <minTTC time="372.00" position="-5.25,-4.35" type="10" value="3.03" speed="4.32"/>
        <maxDRAC time="367.60" position="-6.15,-5.25" type="11" value="1.87" speed="12.27"/>
        <PET time="387.47" position="-6.15,-5.25" type="17" value="1.45" speed="6.57"/>
    </conflict>
    <conflict begin="367.00" end="390.00" ego="bg_r_W_in_N_out.8" foe="bg_r_N_in_S_out.10">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="372.30" position="-5.25,0.18" type="10" value="0.19" speed="0.34"/>
        <PET time="386.99" position="-6.24,-1.11" type="17" value="1.47" speed="6.55"/>
    </conflict>
</SSMLog>
