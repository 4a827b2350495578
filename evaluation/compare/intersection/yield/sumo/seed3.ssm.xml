<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-17T09:41:52.909037+00:00 by Eclipse SUMO libsumo 1.28.0
<libsumoConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/libsumoConfiguration.xsd">

    <input>
        <net-file value="/tmp/wtcmp/networks/intersection.net.xml"/>
        <route-files value="/tmp/wtcmp/routes/intersection.rou.xml,/tmp/mach3-sumo-7w2ca2oa/intersection.background.rou.xml"/>
    </input>

    <output>
        <queue-output value="/tmp/wtcmp/evaluation/compare/intersection/yield/sumo/seed3.queue.xml"/>
        <queue-output.aggregation value="60"/>
        <queue-output.percentile value="95"/>
        <tripinfo-output value="/tmp/wtcmp/evaluation/compare/intersection/yield/sumo/seed3.tripinfo.xml"/>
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
        <device.ssm.file value="/tmp/wtcmp/evaluation/compare/intersection/yield/sumo/seed3.ssm.xml"/>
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
    <conflict begin="42.70" end="56.70" ego="bg_r_W_in_E_out.1" foe="bg_r_S_in_N_out.1">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="44.10" position="1.75,-6.15" type="10" value="3.65" speed="12.66"/>
        <PET time="52.01" position="0.85,-5.25" type="17" value="1.65" speed="8.59"/>
    </conflict>
    <conflict begin="38.40" end="58.40" ego="av7" foe="bg_r_S_in_E_out.1">
        <minTTC time="52.70" position="5.25,-16.10" type="2" value="1.39" speed="7.68"/>
        <maxDRAC time="52.60" position="5.25,-16.10" type="2" value="2.86" speed="8.10"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="42.70" end="56.70" ego="bg_r_S_in_N_out.1" foe="bg_r_W_in_E_out.1">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="44.10" position="1.75,-6.15" type="11" value="3.65" speed="13.24"/>
        <PET time="52.01" position="0.85,-5.25" type="17" value="1.65" speed="11.76"/>
    </conflict>
    <conflict begin="42.90" end="59.50" ego="bg_r_S_in_N_out.1" foe="bg_r_N_in_E_out.1">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="44.00" position="1.75,-1.10" type="11" value="3.10" speed="13.69"/>
        <PET time="52.71" position="0.25,3.03" type="17" value="1.68" speed="13.40"/>
    </conflict>
    <conflict begin="43.20" end="57.10" ego="bg_r_S_in_N_out.1" foe="bg_r_E_in_S_out.1">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="44.10" position="1.75,-3.60" type="11" value="3.27" speed="13.24"/>
        <PET time="55.88" position="3.65,0.10" type="17" value="5.16" speed="14.20"/>
    </conflict>
    <conflict begin="42.90" end="56.70" ego="bg_r_N_in_E_out.1" foe="bg_r_S_in_N_out.1">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="44.00" position="1.75,-1.10" type="10" value="3.10" speed="12.25"/>
        <PET time="52.71" position="0.25,3.03" type="17" value="1.68" speed="7.24"/>
    </conflict>
    <conflict begin="43.20" end="59.50" ego="bg_r_E_in_S_out.1" foe="bg_r_N_in_E_out.1">
        <minTTC time="45.50" position="4.82,0.73" type="11" value="2.45" speed="11.71"/>
        <maxDRAC time="46.20" position="2.19,0.81" type="10" value="2.13" speed="11.47"/>
        <PET time="55.61" position="4.82,0.73" type="17" value="1.45" speed="6.99"/>
    </conflict>
    <conflict begin="43.20" end="56.70" ego="bg_r_E_in_S_out.1" foe="bg_r_S_in_N_out.1">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="44.10" position="1.75,-3.60" type="10" value="3.27" speed="11.72"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="43.30" end="62.80" ego="bg_r_S_in_W_out.1" foe="bg_r_E_in_S_out.1">
        <minTTC time="44.00" position="0.73,-4.82" type="11" value="3.42" speed="13.60"/>
        <maxDRAC time="44.10" position="0.73,-4.82" type="11" value="1.64" speed="13.29"/>
        <PET time="58.86" position="0.73,-4.82" type="17" value="1.45" speed="7.16"/>
    </conflict>
    <conflict begin="43.20" end="62.80" ego="bg_r_N_in_E_out.1" foe="bg_r_E_in_S_out.1">
        <minTTC time="45.50" position="4.82,0.73" type="10" value="2.45" speed="12.32"/>
        <maxDRAC time="46.20" position="2.19,0.81" type="11" value="2.13" speed="9.42"/>
        <PET time="55.61" position="4.82,0.73" type="17" value="1.45" speed="12.32"/>
    </conflict>
    <conflict begin="43.30" end="66.00" ego="bg_r_E_in_S_out.1" foe="bg_r_S_in_W_out.1">
        <minTTC time="44.00" position="0.73,-4.82" type="10" value="3.42" speed="11.72"/>
        <maxDRAC time="44.10" position="0.73,-4.82" type="10" value="1.64" speed="11.72"/>
        <PET time="58.86" position="0.73,-4.82" type="17" value="1.45" speed="11.70"/>
    </conflict>
    <conflict begin="38.40" end="66.30" ego="bg_r_S_in_E_out.1" foe="av7">
        <minTTC time="52.70" position="5.25,-16.10" type="3" value="1.39" speed="0.00"/>
        <maxDRAC time="52.60" position="5.25,-16.10" type="3" value="2.86" speed="0.00"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="48.60" end="70.10" ego="av7" foe="bg_r_E_in_W_out.1">
        <minTTC time="52.00" position="5.25,4.35" type="11" value="4.44" speed="8.30"/>
        <maxDRAC time="48.60" position="6.18,1.75" type="10" value="0.69" speed="8.30"/>
        <PET time="62.56" position="6.17,5.25" type="17" value="1.38" speed="8.30"/>
    </conflict>
    <conflict begin="48.60" end="66.30" ego="bg_r_E_in_W_out.1" foe="av7">
        <minTTC time="52.00" position="5.25,4.35" type="10" value="4.44" speed="3.77"/>
        <maxDRAC time="48.60" position="6.18,1.75" type="11" value="0.69" speed="5.25"/>
        <PET time="62.56" position="6.17,5.25" type="17" value="1.38" speed="6.85"/>
    </conflict>
    <conflict begin="78.20" end="95.60" ego="bg_r_E_in_S_out.2" foe="bg_r_W_in_E_out.2">
        <minTTC time="79.10" position="-1.87,-5.25" type="10" value="3.45" speed="15.10"/>
        <maxDRAC time="79.20" position="-0.46,-4.31" type="11" value="2.87" speed="14.72"/>
        <PET time="88.86" position="-1.87,-5.25" type="17" value="1.39" speed="13.87"/>
    </conflict>
    <conflict begin="78.70" end="92.50" ego="bg_r_E_in_S_out.2" foe="bg_r_N_in_E_out.2">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="79.20" position="4.82,0.73" type="11" value="3.55" speed="14.72"/>
        <PET time="88.36" position="2.19,0.81" type="17" value="1.79" speed="12.79"/>
    </conflict>
    <conflict begin="80.10" end="96.60" ego="bg_r_E_in_W_out.2" foe="bg_r_W_in_N_out.2">
        <minTTC time="81.40" position="1.87,5.25" type="11" value="3.89" speed="11.18"/>
        <maxDRAC time="80.50" position="1.87,5.25" type="11" value="0.88" speed="11.16"/>
        <PET time="92.93" position="1.87,5.25" type="17" value="1.37" speed="7.35"/>
    </conflict>
    <conflict begin="78.20" end="92.50" ego="bg_r_W_in_E_out.2" foe="bg_r_E_in_S_out.2">
        <minTTC time="79.10" position="-1.87,-5.25" type="11" value="3.45" speed="13.58"/>
        <maxDRAC time="79.20" position="-0.46,-4.31" type="10" value="2.87" speed="13.49"/>
        <PET time="88.86" position="-1.87,-5.25" type="17" value="1.39" speed="7.74"/>
    </conflict>
    <conflict begin="80.10" end="99.00" ego="bg_r_E_in_W_out.2" foe="av15">
        <minTTC time="88.60" position="-4.32,5.25" type="11" value="153.68" speed="0.10"/>
        <maxDRAC time="80.20" position="-5.25,6.15" type="10" value="1.50" speed="11.24"/>
        <PET time="93.91" position="-4.33,5.25" type="17" value="1.24" speed="8.91"/>
    </conflict>
    <conflict begin="84.00" end="99.80" ego="bg_r_S_in_N_out.2" foe="bg_r_E_in_W_out.2">
        <minTTC time="84.30" position="5.25,4.35" type="11" value="4.94" speed="12.33"/>
        <maxDRAC time="85.40" position="6.15,5.25" type="10" value="1.96" speed="12.40"/>
        <PET time="94.62" position="5.25,4.35" type="17" value="1.26" speed="9.03"/>
    </conflict>
    <conflict begin="78.70" end="92.50" ego="bg_r_N_in_E_out.2" foe="bg_r_E_in_S_out.2">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="79.20" position="4.82,0.73" type="10" value="3.55" speed="12.69"/>
        <PET time="88.36" position="2.19,0.81" type="17" value="1.79" speed="8.46"/>
    </conflict>
    <conflict begin="80.10" end="99.80" ego="bg_r_W_in_N_out.2" foe="bg_r_E_in_W_out.2">
        <minTTC time="81.40" position="1.87,5.25" type="10" value="3.89" speed="11.75"/>
        <maxDRAC time="80.50" position="1.87,5.25" type="10" value="0.88" speed="11.72"/>
        <PET time="92.93" position="1.87,5.25" type="17" value="1.37" speed="11.81"/>
    </conflict>
    <conflict begin="89.60" end="106.10" ego="av13" foe="av17">
        <minTTC time="105.90" position="-2.17,-0.83" type="13" value="0.07" speed="6.87"/>
        <maxDRAC time="105.60" position="-2.17,-0.83" type="13" value="10.76" speed="7.41"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="89.60" end="106.10" ego="av17" foe="av13">
        <minTTC time="105.90" position="-2.17,-0.83" type="12" value="0.07" speed="0.43"/>
        <maxDRAC time="105.60" position="-2.17,-0.83" type="12" value="10.76" speed="0.35"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="84.00" end="99.80" ego="bg_r_E_in_W_out.2" foe="bg_r_S_in_N_out.2">
        <minTTC time="84.30" position="5.25,4.35" type="10" value="4.94" speed="5.72"/>
        <maxDRAC time="85.40" position="6.15,5.25" type="11" value="1.96" speed="6.41"/>
        <PET time="94.62" position="5.25,4.35" type="17" value="1.26" speed="10.36"/>
    </conflict>
    <conflict begin="80.10" end="99.80" ego="av15" foe="bg_r_E_in_W_out.2">
        <minTTC time="88.60" position="-4.32,5.25" type="10" value="153.68" speed="5.18"/>
        <maxDRAC time="80.20" position="-5.25,6.15" type="11" value="1.50" speed="8.10"/>
        <PET time="93.91" position="-4.33,5.25" type="17" value="1.24" speed="8.30"/>
    </conflict>
    <conflict begin="79.60" end="112.40" ego="av14" foe="bg_r_S_in_W_out.2">
        <minTTC time="112.40" position="0.27,-3.97" type="2" value="0.06" speed="6.28"/>
        <maxDRAC time="112.40" position="0.27,-3.97" type="2" value="53.32" speed="6.28"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="97.80" end="112.40" ego="av14" foe="av19">
        <minTTC time="112.30" position="-4.28,0.45" type="13" value="0.98" speed="7.59"/>
        <maxDRAC time="112.30" position="-4.28,0.45" type="13" value="3.86" speed="7.59"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="79.60" end="112.40" ego="bg_r_S_in_W_out.2" foe="av14">
        <minTTC time="112.40" position="0.27,-3.97" type="3" value="0.06" speed="0.00"/>
        <maxDRAC time="112.40" position="0.27,-3.97" type="3" value="53.32" speed="0.00"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="114.50" end="145.70" ego="bg_r_N_in_E_out.3" foe="bg_r_E_in_S_out.3">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="115.40" position="4.82,0.73" type="10" value="3.60" speed="13.03"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="89.60" end="187.60" ego="av19" foe="av21">
        <minTTC time="103.90" position="-5.25,23.70" type="3" value="1.44" speed="0.01"/>
        <maxDRAC time="103.80" position="-5.25,23.70" type="3" value="2.76" speed="0.02"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="97.80" end="112.40" ego="av19" foe="av14">
        <minTTC time="112.30" position="-4.28,0.45" type="12" value="0.98" speed="0.00"/>
        <maxDRAC time="112.30" position="-4.28,0.45" type="12" value="3.86" speed="0.00"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="97.80" end="187.60" ego="av19" foe="bg_r_S_in_W_out.2">
        <minTTC time="110.00" position="-4.28,0.45" type="10" value="0.54" speed="8.27"/>
        <maxDRAC time="110.00" position="-4.28,0.45" type="10" value="5.46" speed="8.27"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="97.80" end="187.60" ego="bg_r_S_in_W_out.2" foe="av19">
        <minTTC time="110.00" position="-4.28,0.45" type="11" value="0.54" speed="6.51"/>
        <maxDRAC time="110.00" position="-4.28,0.45" type="11" value="5.46" speed="6.51"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="89.60" end="187.60" ego="av21" foe="av19">
        <minTTC time="103.90" position="-5.25,23.70" type="2" value="1.44" speed="7.68"/>
        <maxDRAC time="103.80" position="-5.25,23.70" type="2" value="2.76" speed="8.10"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="126.80" end="198.20" ego="av27" foe="bg_r_N_in_W_out.3">
        <minTTC time="131.50" position="-5.25,26.01" type="2" value="1.40" speed="7.68"/>
        <maxDRAC time="131.40" position="-5.25,26.01" type="2" value="2.85" speed="8.10"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="113.30" end="199.10" ego="bg_r_S_in_W_out.2" foe="bg_r_E_in_S_out.3">
        <minTTC time="115.30" position="0.81,-2.19" type="12" value="2.37" speed="0.00"/>
        <maxDRAC time="115.30" position="0.81,-2.19" type="12" value="3.14" speed="0.00"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="126.80" end="204.40" ego="bg_r_N_in_W_out.3" foe="av27">
        <minTTC time="131.50" position="-5.25,26.01" type="3" value="1.40" speed="0.00"/>
        <maxDRAC time="131.40" position="-5.25,26.01" type="3" value="2.85" speed="0.00"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="115.50" end="207.70" ego="bg_r_S_in_W_out.3" foe="bg_r_E_in_S_out.3">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="115.50" position="0.81,-2.19" type="10" value="3.01" speed="13.03"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="113.60" end="195.40" ego="bg_r_E_in_S_out.3" foe="bg_r_S_in_W_out.2">
        <minTTC time="115.30" position="0.81,-2.19" type="13" value="2.37" speed="14.90"/>
        <maxDRAC time="115.30" position="0.81,-2.19" type="13" value="3.14" speed="14.90"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="114.10" end="207.70" ego="bg_r_E_in_S_out.3" foe="bg_r_S_in_N_out.3">
        <minTTC time="115.30" position="1.75,-3.60" type="10" value="2.88" speed="14.90"/>
        <maxDRAC time="115.40" position="3.65,0.10" type="11" value="3.18" speed="14.45"/>
        <PET time="204.10" position="1.75,-3.60" type="17" value="2.21" speed="15.06"/>
    </conflict>
    <conflict begin="114.50" end="141.10" ego="bg_r_E_in_S_out.3" foe="bg_r_N_in_E_out.3">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="115.40" position="4.82,0.73" type="11" value="3.60" speed="14.45"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="115.50" end="211.90" ego="bg_r_E_in_S_out.3" foe="bg_r_S_in_W_out.3">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="115.50" position="0.81,-2.19" type="11" value="3.01" speed="14.00"/>
        <PET time="209.64" position="0.73,-4.82" type="17" value="7.31" speed="15.08"/>
    </conflict>
    <conflict begin="114.70" end="212.10" ego="bg_r_W_in_E_out.3" foe="bg_r_S_in_N_out.3">
        <minTTC time="202.10" position="0.85,-5.25" type="13" value="7.13" speed="1.50"/>
        <maxDRAC time="116.20" position="1.75,-6.15" type="10" value="3.66" speed="12.65"/>
        <PET time="206.90" position="0.85,-5.25" type="17" value="1.51" speed="7.80"/>
    </conflict>
    <conflict begin="114.10" end="207.70" ego="bg_r_S_in_N_out.3" foe="bg_r_E_in_S_out.3">
        <minTTC time="115.30" position="1.75,-3.60" type="11" value="2.88" speed="13.86"/>
        <maxDRAC time="115.40" position="3.65,0.10" type="10" value="3.18" speed="13.91"/>
        <PET time="204.10" position="1.75,-3.60" type="17" value="2.21" speed="5.51"/>
    </conflict>
    <conflict begin="114.70" end="212.10" ego="bg_r_S_in_N_out.3" foe="bg_r_W_in_E_out.3">
        <minTTC time="202.10" position="0.85,-5.25" type="12" value="7.13" speed="0.00"/>
        <maxDRAC time="116.20" position="1.75,-6.15" type="11" value="3.66" speed="13.51"/>
        <PET time="206.90" position="0.85,-5.25" type="17" value="1.51" speed="9.45"/>
    </conflict>
    <conflict begin="151.70" end="213.40" ego="bg_r_S_in_N_out.4" foe="bg_r_W_in_E_out.3">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <PET time="209.75" position="5.25,-6.15" type="17" value="1.39" speed="4.00"/>
    </conflict>
    <conflict begin="151.70" end="218.10" ego="bg_r_W_in_E_out.3" foe="bg_r_S_in_N_out.4">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <PET time="209.75" position="5.25,-6.15" type="17" value="1.39" speed="12.63"/>
    </conflict>
    <conflict begin="138.40" end="219.00" ego="av28" foe="bg_r_N_in_S_out.3">
        <minTTC time="143.10" position="-1.75,16.10" type="2" value="1.39" speed="7.68"/>
        <maxDRAC time="143.00" position="-1.75,16.10" type="2" value="2.86" speed="8.10"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="138.40" end="212.90" ego="bg_r_N_in_S_out.3" foe="av28">
        <minTTC time="143.10" position="-1.75,16.10" type="3" value="1.39" speed="0.00"/>
        <maxDRAC time="143.00" position="-1.75,16.10" type="3" value="2.86" speed="0.00"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="161.20" end="239.40" ego="bg_r_N_in_E_out.4" foe="av35">
        <minTTC time="231.00" position="4.28,-0.45" type="11" value="26.79" speed="0.51"/>
        <maxDRAC time="212.20" position="5.25,-1.87" type="10" value="0.47" speed="2.15"/>
        <PET time="234.78" position="4.28,-0.45" type="17" value="1.27" speed="9.04"/>
    </conflict>
    <conflict begin="161.20" end="240.70" ego="av35" foe="bg_r_N_in_E_out.4">
        <minTTC time="231.00" position="4.28,-0.45" type="10" value="26.79" speed="5.18"/>
        <maxDRAC time="212.20" position="5.25,-1.87" type="11" value="0.47" speed="5.18"/>
        <PET time="234.78" position="4.28,-0.45" type="17" value="1.27" speed="8.30"/>
    </conflict>
    <conflict begin="174.90" end="246.00" ego="av33" foe="av40">
        <minTTC time="179.50" position="-48.75,-5.25" type="3" value="1.46" speed="0.00"/>
        <maxDRAC time="179.40" position="-48.75,-5.25" type="3" value="2.73" speed="0.00"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="150.30" end="249.10" ego="bg_r_N_in_S_out.3" foe="bg_r_W_in_E_out.4">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="239.80" position="-5.25,-4.35" type="11" value="0.30" speed="2.71"/>
        <PET time="244.05" position="-5.25,-4.35" type="17" value="1.25" speed="5.74"/>
    </conflict>
    <conflict begin="150.30" end="249.10" ego="bg_r_W_in_E_out.4" foe="bg_r_N_in_S_out.3">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="239.80" position="-5.25,-4.35" type="10" value="0.30" speed="0.66"/>
        <PET time="244.05" position="-5.25,-4.35" type="17" value="1.25" speed="12.38"/>
    </conflict>
    <conflict begin="167.40" end="253.60" ego="av37" foe="bg_r_E_in_W_out.4">
        <minTTC time="237.40" position="5.25,0.85" type="11" value="1.41" speed="6.30"/>
        <maxDRAC time="237.40" position="5.25,0.85" type="11" value="1.15" speed="6.30"/>
        <PET time="250.33" position="6.17,1.75" type="17" value="8.88" speed="8.30"/>
    </conflict>
    <conflict begin="201.00" end="252.80" ego="bg_r_W_in_E_out.4" foe="bg_r_S_in_N_out.5">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="222.80" position="0.85,-5.25" type="11" value="0.51" speed="4.15"/>
        <PET time="245.19" position="1.75,-6.15" type="17" value="1.47" speed="13.37"/>
    </conflict>
    <conflict begin="155.20" end="255.20" ego="av36" foe="bg_r_E_in_N_out.4">
        <minTTC time="164.70" position="55.34,5.25" type="2" value="1.49" speed="7.68"/>
        <maxDRAC time="164.60" position="55.35,5.25" type="2" value="2.65" speed="8.10"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="155.20" end="255.20" ego="bg_r_E_in_N_out.4" foe="av36">
        <minTTC time="164.70" position="55.34,5.25" type="3" value="1.49" speed="0.10"/>
        <maxDRAC time="164.60" position="55.35,5.25" type="3" value="2.65" speed="0.11"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="201.00" end="249.10" ego="bg_r_S_in_N_out.5" foe="bg_r_W_in_E_out.4">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="222.80" position="0.85,-5.25" type="10" value="0.51" speed="1.58"/>
        <PET time="245.19" position="1.75,-6.15" type="17" value="1.47" speed="6.41"/>
    </conflict>
    <conflict begin="167.40" end="247.00" ego="bg_r_E_in_W_out.4" foe="av37">
        <minTTC time="237.40" position="5.25,0.85" type="10" value="1.41" speed="3.86"/>
        <maxDRAC time="237.40" position="5.25,0.85" type="10" value="1.15" speed="3.86"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="182.40" end="263.30" ego="bg_r_S_in_W_out.5" foe="av46">
        <minTTC time="195.50" position="1.75,-50.31" type="3" value="1.38" speed="0.19"/>
        <maxDRAC time="195.40" position="1.75,-50.33" type="3" value="2.80" speed="0.21"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="182.40" end="263.30" ego="av46" foe="bg_r_S_in_W_out.5">
        <minTTC time="195.50" position="1.75,-50.31" type="2" value="1.38" speed="7.68"/>
        <maxDRAC time="195.40" position="1.75,-50.33" type="2" value="2.80" speed="8.10"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="202.40" end="264.50" ego="av51" foe="bg_r_N_in_S_out.5">
        <minTTC time="221.80" position="-1.75,38.81" type="2" value="1.48" speed="6.30"/>
        <maxDRAC time="207.00" position="-1.75,55.59" type="2" value="2.30" speed="8.10"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="171.60" end="269.20" ego="av40" foe="av41">
        <minTTC time="181.00" position="-60.21,-5.25" type="3" value="1.46" speed="0.10"/>
        <maxDRAC time="181.00" position="-60.21,-5.25" type="3" value="2.74" speed="0.10"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="174.90" end="246.00" ego="av40" foe="av33">
        <minTTC time="179.50" position="-48.75,-5.25" type="2" value="1.46" speed="7.68"/>
        <maxDRAC time="179.40" position="-48.75,-5.25" type="2" value="2.73" speed="8.10"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="171.60" end="269.20" ego="av41" foe="av40">
        <minTTC time="181.00" position="-60.21,-5.25" type="2" value="1.46" speed="8.10"/>
        <maxDRAC time="181.00" position="-60.21,-5.25" type="2" value="2.74" speed="8.10"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="234.10" end="270.60" ego="bg_r_E_in_S_out.5" foe="av43">
        <minTTC time="259.70" position="-0.45,-4.28" type="11" value="0.87" speed="5.59"/>
        <maxDRAC time="258.80" position="-1.87,-5.25" type="10" value="2.38" speed="3.88"/>
        <PET time="262.26" position="-1.87,-5.25" type="17" value="0.96" speed="16.30"/>
    </conflict>
    <conflict begin="234.10" end="266.40" ego="av43" foe="bg_r_E_in_S_out.5">
        <minTTC time="259.70" position="-0.45,-4.28" type="10" value="0.87" speed="2.10"/>
        <maxDRAC time="258.80" position="-1.87,-5.25" type="11" value="2.38" speed="5.85"/>
        <PET time="262.26" position="-1.87,-5.25" type="17" value="0.96" speed="5.23"/>
    </conflict>
    <conflict begin="202.30" end="276.90" ego="av49" foe="av52">
        <minTTC time="207.10" position="-5.25,62.89" type="3" value="1.35" speed="0.00"/>
        <maxDRAC time="207.00" position="-5.25,62.89" type="3" value="2.94" speed="0.00"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="202.30" end="276.90" ego="av52" foe="av49">
        <minTTC time="207.10" position="-5.25,62.89" type="2" value="1.35" speed="7.68"/>
        <maxDRAC time="207.00" position="-5.25,62.89" type="2" value="2.94" speed="8.10"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="202.40" end="275.80" ego="bg_r_N_in_S_out.5" foe="av51">
        <minTTC time="221.80" position="-1.75,38.81" type="3" value="1.48" speed="0.17"/>
        <maxDRAC time="207.00" position="-1.75,55.59" type="3" value="2.30" speed="0.72"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="257.50" end="275.60" ego="bg_r_N_in_S_out.5" foe="av47">
        <minTTC time="267.30" position="-2.65,-5.25" type="12" value="0.66" speed="5.90"/>
        <maxDRAC time="267.20" position="-2.65,-5.25" type="12" value="0.63" speed="5.67"/>
        <PET time="268.25" position="-2.65,-5.25" type="17" value="0.34" speed="10.32"/>
    </conflict>
    <conflict begin="257.50" end="272.90" ego="av47" foe="bg_r_N_in_S_out.5">
        <minTTC time="267.30" position="-2.65,-5.25" type="13" value="0.66" speed="7.96"/>
        <maxDRAC time="267.20" position="-2.65,-5.25" type="13" value="0.63" speed="7.82"/>
        <PET time="268.25" position="-2.65,-5.25" type="17" value="0.34" speed="6.34"/>
    </conflict>
    <conflict begin="202.00" end="280.00" ego="av53" foe="bg_r_S_in_E_out.5">
        <minTTC time="206.70" position="5.25,-85.57" type="2" value="1.43" speed="7.68"/>
        <maxDRAC time="206.60" position="5.25,-85.57" type="2" value="2.80" speed="8.10"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="259.30" end="285.00" ego="av55" foe="bg_r_E_in_N_out.6">
        <minTTC time="284.40" position="5.25,11.00" type="7" value="0.99" speed="7.06"/>
        <maxDRAC time="284.30" position="5.25,11.00" type="7" value="3.80" speed="7.66"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="202.00" end="287.50" ego="bg_r_S_in_E_out.5" foe="av53">
        <minTTC time="206.70" position="5.25,-85.57" type="3" value="1.43" speed="0.00"/>
        <maxDRAC time="206.60" position="5.25,-85.57" type="3" value="2.80" speed="0.00"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="215.30" end="288.90" ego="av57" foe="bg_r_E_in_W_out.5">
        <minTTC time="220.30" position="42.35,1.75" type="2" value="1.48" speed="7.68"/>
        <maxDRAC time="220.20" position="42.38,1.75" type="2" value="2.61" speed="8.10"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="215.30" end="296.80" ego="bg_r_E_in_W_out.5" foe="av57">
        <minTTC time="220.30" position="42.35,1.75" type="3" value="1.48" speed="0.26"/>
        <maxDRAC time="220.20" position="42.38,1.75" type="3" value="2.61" speed="0.27"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="259.30" end="285.00" ego="bg_r_E_in_N_out.6" foe="av55">
        <minTTC time="284.40" position="5.25,11.00" type="6" value="0.99" speed="4.74"/>
        <maxDRAC time="284.30" position="5.25,11.00" type="6" value="3.80" speed="4.48"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="225.80" end="302.40" ego="av56" foe="bg_r_W_in_N_out.6">
        <minTTC time="296.10" position="-0.73,4.82" type="11" value="0.76" speed="4.21"/>
        <maxDRAC time="296.10" position="-0.73,4.82" type="11" value="2.24" speed="4.21"/>
        <PET time="298.98" position="-0.73,4.82" type="17" value="1.97" speed="7.33"/>
    </conflict>
    <conflict begin="225.80" end="305.20" ego="bg_r_W_in_N_out.6" foe="av56">
        <minTTC time="296.10" position="-0.73,4.82" type="10" value="0.76" speed="6.51"/>
        <maxDRAC time="296.10" position="-0.73,4.82" type="10" value="2.24" speed="6.51"/>
        <PET time="298.98" position="-0.73,4.82" type="17" value="1.97" speed="14.79"/>
    </conflict>
    <conflict begin="228.60" end="304.70" ego="bg_r_W_in_N_out.6" foe="av66">
        <minTTC time="264.30" position="-31.13,-1.75" type="3" value="1.29" speed="0.02"/>
        <maxDRAC time="264.20" position="-31.13,-1.75" type="3" value="2.97" speed="0.03"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="250.10" end="308.20" ego="av74" foe="av67">
        <minTTC time="255.10" position="-5.25,85.97" type="2" value="1.37" speed="7.68"/>
        <maxDRAC time="255.00" position="-5.25,85.97" type="2" value="2.90" speed="8.10"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="228.60" end="304.70" ego="av66" foe="bg_r_W_in_N_out.6">
        <minTTC time="264.30" position="-31.13,-1.75" type="2" value="1.29" speed="7.57"/>
        <maxDRAC time="264.20" position="-31.13,-1.75" type="2" value="2.97" speed="7.91"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="228.00" end="318.00" ego="av61" foe="av67">
        <minTTC time="233.40" position="-5.25,88.87" type="3" value="1.46" speed="0.08"/>
        <maxDRAC time="233.40" position="-5.25,88.87" type="3" value="2.74" speed="0.08"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="228.00" end="318.00" ego="av67" foe="av61">
        <minTTC time="233.40" position="-5.25,88.87" type="2" value="1.46" speed="8.10"/>
        <maxDRAC time="233.40" position="-5.25,88.87" type="2" value="2.74" speed="8.10"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="250.10" end="314.60" ego="av67" foe="av74">
        <minTTC time="255.10" position="-5.25,85.97" type="3" value="1.37" speed="0.00"/>
        <maxDRAC time="255.00" position="-5.25,85.97" type="3" value="2.90" speed="0.00"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="249.60" end="320.40" ego="av62" foe="av70">
        <minTTC time="254.20" position="66.21,1.75" type="3" value="1.49" speed="0.08"/>
        <maxDRAC time="254.20" position="66.21,1.75" type="3" value="2.69" speed="0.08"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="249.60" end="320.40" ego="av70" foe="av62">
        <minTTC time="254.20" position="66.21,1.75" type="2" value="1.49" speed="8.10"/>
        <maxDRAC time="254.20" position="66.21,1.75" type="2" value="2.69" speed="8.10"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="268.80" end="323.00" ego="av65" foe="bg_r_S_in_N_out.6">
        <minTTC time="315.10" position="4.35,-5.25" type="11" value="2.12" speed="6.88"/>
        <maxDRAC time="314.30" position="4.35,-5.25" type="11" value="0.34" speed="4.65"/>
        <PET time="317.19" position="4.35,-5.25" type="17" value="0.57" speed="7.36"/>
    </conflict>
    <conflict begin="286.80" end="323.20" ego="av65" foe="bg_r_S_in_W_out.6">
        <minTTC time="315.20" position="1.12,-6.27" type="10" value="1.48" speed="7.07"/>
        <maxDRAC time="315.20" position="1.12,-6.27" type="10" value="1.49" speed="7.07"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="262.20" end="323.00" ego="bg_r_W_in_E_out.6" foe="bg_r_S_in_N_out.6">
        <minTTC time="293.90" position="4.35,-5.25" type="11" value="12.56" speed="1.74"/>
        <maxDRAC time="295.80" position="4.35,-5.25" type="11" value="0.11" speed="2.21"/>
        <PET time="315.33" position="5.25,-6.15" type="17" value="1.43" speed="13.37"/>
    </conflict>
    <conflict begin="244.80" end="323.60" ego="av66" foe="av71">
        <minTTC time="249.40" position="-89.33,-1.75" type="3" value="1.41" speed="0.08"/>
        <maxDRAC time="249.40" position="-89.33,-1.75" type="3" value="2.85" speed="0.08"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="244.80" end="323.60" ego="av71" foe="av66">
        <minTTC time="249.40" position="-89.33,-1.75" type="2" value="1.41" speed="8.10"/>
        <maxDRAC time="249.40" position="-89.33,-1.75" type="2" value="2.85" speed="8.10"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="262.20" end="318.90" ego="bg_r_S_in_N_out.6" foe="bg_r_W_in_E_out.6">
        <minTTC time="293.90" position="4.35,-5.25" type="10" value="12.56" speed="2.39"/>
        <maxDRAC time="295.80" position="4.35,-5.25" type="10" value="0.11" speed="0.92"/>
        <PET time="315.33" position="5.25,-6.15" type="17" value="1.43" speed="6.58"/>
    </conflict>
    <conflict begin="268.80" end="323.00" ego="bg_r_S_in_N_out.6" foe="av65">
        <minTTC time="315.10" position="4.35,-5.25" type="10" value="2.12" speed="3.61"/>
        <maxDRAC time="314.30" position="4.35,-5.25" type="10" value="0.34" speed="1.96"/>
        <PET time="317.19" position="4.35,-5.25" type="17" value="0.57" speed="9.57"/>
    </conflict>
    <conflict begin="257.30" end="336.60" ego="bg_r_N_in_E_out.6" foe="bg_r_E_in_S_out.6">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="266.20" position="4.82,0.73" type="10" value="0.09" speed="1.45"/>
        <PET time="329.41" position="4.82,0.73" type="17" value="1.43" speed="13.95"/>
    </conflict>
    <conflict begin="257.30" end="333.30" ego="bg_r_E_in_S_out.6" foe="bg_r_N_in_E_out.6">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="266.20" position="4.82,0.73" type="11" value="0.09" speed="2.50"/>
        <PET time="329.41" position="4.82,0.73" type="17" value="1.43" speed="6.94"/>
    </conflict>
    <conflict begin="252.00" end="340.30" ego="av72" foe="bg_r_N_in_S_out.7">
        <minTTC time="269.90" position="-1.75,75.05" type="2" value="1.39" speed="7.68"/>
        <maxDRAC time="269.80" position="-1.75,75.07" type="2" value="2.80" speed="8.10"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="250.90" end="340.40" ego="av70" foe="bg_r_E_in_W_out.6">
        <minTTC time="322.60" position="23.60,1.75" type="2" value="1.37" speed="6.30"/>
        <maxDRAC time="322.60" position="23.60,1.75" type="2" value="2.31" speed="6.30"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="250.90" end="340.40" ego="bg_r_E_in_W_out.6" foe="av70">
        <minTTC time="322.60" position="23.60,1.75" type="3" value="1.37" speed="0.00"/>
        <maxDRAC time="322.60" position="23.60,1.75" type="3" value="2.31" speed="0.00"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="246.40" end="342.50" ego="av71" foe="av73">
        <minTTC time="251.00" position="-100.05,-1.75" type="3" value="1.46" speed="0.10"/>
        <maxDRAC time="251.00" position="-100.05,-1.75" type="3" value="2.75" speed="0.10"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="246.40" end="342.50" ego="av73" foe="av71">
        <minTTC time="251.00" position="-100.05,-1.75" type="2" value="1.46" speed="8.11"/>
        <maxDRAC time="251.00" position="-100.05,-1.75" type="2" value="2.75" speed="8.11"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="286.80" end="323.20" ego="bg_r_S_in_W_out.6" foe="av65">
        <minTTC time="315.20" position="1.12,-6.27" type="11" value="1.48" speed="5.00"/>
        <maxDRAC time="315.20" position="1.12,-6.27" type="11" value="1.49" speed="5.00"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="314.30" end="342.30" ego="bg_r_N_in_S_out.8" foe="bg_r_E_in_W_out.7">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="320.70" position="-4.35,5.25" type="10" value="0.44" speed="3.83"/>
        <PET time="338.72" position="-5.25,6.15" type="17" value="1.46" speed="6.43"/>
    </conflict>
    <conflict begin="282.30" end="345.90" ego="bg_r_E_in_W_out.7" foe="bg_r_N_in_S_out.7">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="313.20" position="-0.85,5.25" type="11" value="0.15" speed="3.75"/>
        <PET time="338.29" position="-1.75,6.15" type="17" value="1.42" speed="13.99"/>
    </conflict>
    <conflict begin="297.30" end="342.70" ego="bg_r_E_in_W_out.7" foe="av84">
        <minTTC time="301.90" position="36.35,5.25" type="3" value="1.45" speed="0.00"/>
        <maxDRAC time="301.80" position="36.35,5.25" type="3" value="2.75" speed="0.00"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="314.30" end="346.40" ego="bg_r_E_in_W_out.7" foe="bg_r_N_in_S_out.8">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="320.70" position="-4.35,5.25" type="11" value="0.44" speed="4.04"/>
        <PET time="338.72" position="-5.25,6.15" type="17" value="1.46" speed="14.39"/>
    </conflict>
    <conflict begin="252.00" end="346.40" ego="bg_r_N_in_S_out.7" foe="av72">
        <minTTC time="269.90" position="-1.75,75.05" type="3" value="1.39" speed="0.21"/>
        <maxDRAC time="269.80" position="-1.75,75.07" type="3" value="2.80" speed="0.21"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="282.30" end="342.30" ego="bg_r_N_in_S_out.7" foe="bg_r_E_in_W_out.7">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="313.20" position="-0.85,5.25" type="10" value="0.15" speed="0.73"/>
        <PET time="338.29" position="-1.75,6.15" type="17" value="1.42" speed="6.44"/>
    </conflict>
    <conflict begin="253.60" end="353.60" ego="av75" foe="bg_r_W_in_N_out.7">
        <minTTC time="352.20" position="-16.10,-1.75" type="2" value="1.40" speed="6.30"/>
        <maxDRAC time="352.20" position="-16.10,-1.75" type="2" value="2.24" speed="6.30"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="287.20" end="353.60" ego="av75" foe="av83">
        <minTTC time="291.90" position="-72.03,-1.75" type="3" value="1.46" speed="0.00"/>
        <maxDRAC time="291.80" position="-72.03,-1.75" type="3" value="2.74" speed="0.00"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="253.60" end="353.60" ego="bg_r_W_in_N_out.7" foe="av75">
        <minTTC time="352.20" position="-16.10,-1.75" type="3" value="1.40" speed="0.01"/>
        <maxDRAC time="352.20" position="-16.10,-1.75" type="3" value="2.24" speed="0.01"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="287.20" end="353.60" ego="av83" foe="av75">
        <minTTC time="291.90" position="-72.03,-1.75" type="2" value="1.46" speed="7.68"/>
        <maxDRAC time="291.80" position="-72.03,-1.75" type="2" value="2.74" speed="8.10"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="306.00" end="353.30" ego="bg_r_E_in_W_out.8" foe="av78">
        <minTTC time="343.30" position="5.25,4.35" type="10" value="4.37" speed="3.22"/>
        <maxDRAC time="344.20" position="6.17,5.25" type="11" value="0.96" speed="4.16"/>
        <PET time="349.62" position="6.17,5.25" type="17" value="1.44" speed="6.48"/>
    </conflict>
    <conflict begin="282.50" end="356.00" ego="bg_r_W_in_S_out.7" foe="av81">
        <minTTC time="287.10" position="-48.73,-5.25" type="3" value="1.47" speed="0.00"/>
        <maxDRAC time="287.00" position="-48.73,-5.25" type="3" value="2.72" speed="0.00"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="282.50" end="356.00" ego="av81" foe="bg_r_W_in_S_out.7">
        <minTTC time="287.10" position="-48.73,-5.25" type="2" value="1.47" speed="7.68"/>
        <maxDRAC time="287.00" position="-48.73,-5.25" type="2" value="2.72" speed="8.10"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="297.30" end="337.40" ego="av84" foe="bg_r_E_in_W_out.7">
        <minTTC time="301.90" position="36.35,5.25" type="2" value="1.45" speed="7.68"/>
        <maxDRAC time="301.80" position="36.35,5.25" type="2" value="2.75" speed="8.10"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="306.00" end="357.30" ego="av78" foe="bg_r_E_in_W_out.8">
        <minTTC time="343.30" position="5.25,4.35" type="11" value="4.37" speed="6.35"/>
        <maxDRAC time="344.20" position="6.17,5.25" type="10" value="0.96" speed="4.59"/>
        <PET time="349.62" position="6.17,5.25" type="17" value="1.44" speed="8.30"/>
    </conflict>
    <conflict begin="330.40" end="364.20" ego="bg_r_N_in_S_out.9" foe="bg_r_W_in_E_out.8">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="339.80" position="-5.25,-4.35" type="11" value="0.11" speed="2.76"/>
        <PET time="357.30" position="-2.65,-5.25" type="17" value="1.18" speed="13.24"/>
    </conflict>
    <conflict begin="336.10" end="367.00" ego="av87" foe="bg_r_E_in_W_out.9">
        <minTTC time="365.90" position="5.25,4.35" type="11" value="1.33" speed="7.78"/>
        <maxDRAC time="366.00" position="5.25,4.35" type="11" value="2.58" speed="7.20"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="336.10" end="367.00" ego="av87" foe="bg_r_N_in_E_out.7">
        <minTTC time="366.80" position="5.25,-1.87" type="13" value="0.05" speed="1.94"/>
        <maxDRAC time="366.80" position="5.25,-1.87" type="13" value="9.46" speed="1.94"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="298.80" end="367.70" ego="bg_r_W_in_E_out.8" foe="bg_r_S_in_N_out.8">
        <minTTC time="342.70" position="0.85,-5.25" type="11" value="36.62" speed="0.80"/>
        <maxDRAC time="348.00" position="0.85,-5.25" type="11" value="0.27" speed="3.49"/>
        <PET time="360.18" position="1.75,-6.15" type="17" value="1.41" speed="10.76"/>
    </conflict>
    <conflict begin="330.40" end="361.20" ego="bg_r_W_in_E_out.8" foe="bg_r_N_in_S_out.9">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="339.80" position="-5.25,-4.35" type="10" value="0.11" speed="0.86"/>
        <PET time="357.30" position="-2.65,-5.25" type="17" value="1.18" speed="7.66"/>
    </conflict>
    <conflict begin="298.80" end="364.20" ego="bg_r_S_in_N_out.8" foe="bg_r_W_in_E_out.8">
        <minTTC time="342.70" position="0.85,-5.25" type="10" value="36.62" speed="0.67"/>
        <maxDRAC time="348.00" position="0.85,-5.25" type="10" value="0.27" speed="0.89"/>
        <PET time="360.18" position="1.75,-6.15" type="17" value="1.41" speed="6.80"/>
    </conflict>
    <conflict begin="336.10" end="367.00" ego="bg_r_N_in_E_out.7" foe="av87">
        <minTTC time="366.80" position="5.25,-1.87" type="12" value="0.05" speed="8.13"/>
        <maxDRAC time="366.80" position="5.25,-1.87" type="12" value="9.46" speed="8.13"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="336.10" end="367.00" ego="bg_r_E_in_W_out.9" foe="av87">
        <minTTC time="365.90" position="5.25,4.35" type="10" value="1.33" speed="2.69"/>
        <maxDRAC time="366.00" position="5.25,4.35" type="10" value="2.58" speed="2.90"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="330.40" end="383.80" ego="bg_r_E_in_S_out.9" foe="av85">
        <minTTC time="373.50" position="0.73,-4.82" type="12" value="0.75" speed="6.52"/>
        <maxDRAC time="373.40" position="0.73,-4.82" type="10" value="4.13" speed="6.31"/>
        <PET time="376.41" position="0.73,-4.82" type="17" value="2.01" speed="14.70"/>
    </conflict>
    <conflict begin="330.40" end="379.70" ego="av85" foe="bg_r_E_in_S_out.9">
        <minTTC time="373.50" position="0.73,-4.82" type="13" value="0.75" speed="7.54"/>
        <maxDRAC time="373.40" position="0.73,-4.82" type="11" value="4.13" speed="7.91"/>
        <PET time="376.41" position="0.73,-4.82" type="17" value="2.01" speed="7.08"/>
    </conflict>
    <conflict begin="367.00" end="389.20" ego="bg_r_N_in_S_out.10" foe="bg_r_W_in_E_out.10">
        <minTTC time="369.00" position="-5.25,-4.35" type="11" value="3.28" speed="12.18"/>
        <maxDRAC time="369.10" position="-6.15,-5.25" type="10" value="3.43" speed="12.14"/>
        <PET time="384.22" position="-5.25,-4.35" type="17" value="1.30" speed="9.62"/>
    </conflict>
    <conflict begin="367.00" end="389.20" ego="bg_r_W_in_E_out.10" foe="bg_r_N_in_S_out.10">
        <minTTC time="369.00" position="-5.25,-4.35" type="10" value="3.28" speed="12.37"/>
        <maxDRAC time="369.10" position="-6.15,-5.25" type="11" value="3.43" speed="11.92"/>
        <PET time="384.22" position="-5.25,-4.35" type="17" value="1.30" speed="11.30"/>
    </conflict>
</SSMLog>
