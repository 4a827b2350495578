<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-20T01:01:25.090303+00:00 by Eclipse SUMO libsumo 1.28.0
<libsumoConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/libsumoConfiguration.xsd">

    <input>
        <net-file value="/work/main/networks/intersection.net.xml"/>
        <route-files value="/work/main/routes/intersection.rou.xml,/tmp/mach3-sumo-8xeqmoiw/intersection.background.rou.xml"/>
    </input>

    <output>
        <queue-output value="/work/main/evaluation/compare/intersection/yield/sumo/seed3.queue.xml"/>
        <queue-output.aggregation value="60"/>
        <queue-output.percentile value="95"/>
        <tripinfo-output value="/work/main/evaluation/compare/intersection/yield/sumo/seed3.tripinfo.xml"/>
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
        <device.ssm.file value="/work/main/evaluation/compare/intersection/yield/sumo/seed3.ssm.xml"/>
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
        <PET time="52.01" position="0.85,-5.25" type="17" value="1.66" speed="8.60"/>
    </conflict>
    <conflict begin="42.70" end="56.70" ego="bg_r_S_in_N_out.1" foe="bg_r_W_in_E_out.1">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="44.10" position="1.75,-6.15" type="11" value="3.65" speed="13.25"/>
        <PET time="52.01" position="0.85,-5.25" type="17" value="1.66" speed="11.76"/>
    </conflict>
    <conflict begin="42.90" end="61.00" ego="bg_r_S_in_N_out.1" foe="bg_r_N_in_E_out.1">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="44.00" position="1.75,-1.10" type="11" value="3.09" speed="13.68"/>
        <PET time="54.75" position="0.25,3.03" type="17" value="3.72" speed="14.26"/>
    </conflict>
    <conflict begin="43.20" end="59.10" ego="bg_r_S_in_N_out.1" foe="bg_r_E_in_S_out.1">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="44.10" position="1.75,-3.60" type="11" value="3.27" speed="13.25"/>
        <PET time="57.99" position="3.65,0.10" type="17" value="7.28" speed="14.15"/>
    </conflict>
    <conflict begin="42.90" end="54.50" ego="bg_r_N_in_E_out.1" foe="av3">
        <minTTC time="45.60" position="0.18,5.25" type="10" value="1.65" speed="12.13"/>
        <maxDRAC time="45.70" position="-1.12,6.27" type="11" value="3.50" speed="11.68"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="42.90" end="56.70" ego="bg_r_N_in_E_out.1" foe="bg_r_S_in_N_out.1">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="44.00" position="1.75,-1.10" type="10" value="3.09" speed="12.25"/>
        <PET time="54.75" position="0.25,3.03" type="17" value="3.72" speed="7.09"/>
    </conflict>
    <conflict begin="43.20" end="64.90" ego="bg_r_N_in_E_out.1" foe="bg_r_E_in_S_out.1">
        <minTTC time="45.60" position="2.19,0.81" type="11" value="2.24" speed="12.13"/>
        <maxDRAC time="46.20" position="2.19,0.81" type="11" value="2.13" speed="9.43"/>
        <PET time="57.73" position="4.82,0.73" type="17" value="1.45" speed="12.32"/>
    </conflict>
    <conflict begin="43.30" end="64.90" ego="bg_r_S_in_W_out.1" foe="bg_r_E_in_S_out.1">
        <minTTC time="43.50" position="0.73,-4.82" type="11" value="3.94" speed="13.54"/>
        <maxDRAC time="44.10" position="0.73,-4.82" type="11" value="1.62" speed="13.23"/>
        <PET time="60.98" position="0.73,-4.82" type="17" value="1.45" speed="7.13"/>
    </conflict>
    <conflict begin="48.60" end="64.90" ego="av7" foe="bg_r_E_in_S_out.1">
        <minTTC time="57.00" position="5.25,-0.18" type="11" value="2.39" speed="5.69"/>
        <maxDRAC time="56.80" position="5.25,-0.18" type="11" value="0.44" speed="5.25"/>
        <PET time="59.90" position="5.25,-0.18" type="17" value="1.25" speed="8.27"/>
    </conflict>
    <conflict begin="42.90" end="54.50" ego="av3" foe="bg_r_N_in_E_out.1">
        <minTTC time="45.60" position="0.18,5.25" type="11" value="1.65" speed="4.73"/>
        <maxDRAC time="45.70" position="-1.12,6.27" type="10" value="3.50" speed="4.53"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="43.20" end="61.60" ego="bg_r_E_in_S_out.1" foe="bg_r_N_in_E_out.1">
        <minTTC time="45.60" position="2.19,0.81" type="10" value="2.24" speed="11.74"/>
        <maxDRAC time="46.20" position="2.19,0.81" type="10" value="2.13" speed="11.47"/>
        <PET time="57.73" position="4.82,0.73" type="17" value="1.45" speed="7.00"/>
    </conflict>
    <conflict begin="43.20" end="56.70" ego="bg_r_E_in_S_out.1" foe="bg_r_S_in_N_out.1">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="44.10" position="1.75,-3.60" type="10" value="3.27" speed="11.72"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="43.30" end="68.10" ego="bg_r_E_in_S_out.1" foe="bg_r_S_in_W_out.1">
        <minTTC time="43.50" position="0.73,-4.82" type="10" value="3.94" speed="11.77"/>
        <maxDRAC time="44.10" position="0.73,-4.82" type="10" value="1.62" speed="11.72"/>
        <PET time="60.98" position="0.73,-4.82" type="17" value="1.45" speed="11.70"/>
    </conflict>
    <conflict begin="58.20" end="69.00" ego="av9" foe="bg_r_N_in_S_out.1">
        <minTTC time="65.50" position="-0.85,5.25" type="11" value="2.15" speed="4.66"/>
        <maxDRAC time="65.60" position="-0.85,5.25" type="11" value="0.97" speed="4.46"/>
        <PET time="68.05" position="-0.85,5.25" type="17" value="0.07" speed="8.09"/>
    </conflict>
    <conflict begin="48.60" end="64.90" ego="bg_r_E_in_S_out.1" foe="av7">
        <minTTC time="57.00" position="5.25,-0.18" type="10" value="2.39" speed="3.23"/>
        <maxDRAC time="56.80" position="5.25,-0.18" type="10" value="0.44" speed="2.77"/>
        <PET time="59.90" position="5.25,-0.18" type="17" value="1.25" speed="9.92"/>
    </conflict>
    <conflict begin="58.20" end="71.40" ego="av9" foe="bg_r_W_in_N_out.1">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="63.00" position="1.87,5.25" type="11" value="1.39" speed="7.98"/>
        <PET time="67.54" position="1.87,5.25" type="17" value="1.18" speed="7.19"/>
    </conflict>
    <conflict begin="44.90" end="71.40" ego="bg_r_S_in_W_out.1" foe="bg_r_W_in_N_out.1">
        <minTTC time="49.80" position="-4.82,-0.73" type="10" value="3.12" speed="5.09"/>
        <maxDRAC time="44.90" position="-2.19,-0.81" type="11" value="1.34" speed="10.57"/>
        <PET time="64.23" position="-4.82,-0.73" type="17" value="1.45" speed="13.29"/>
    </conflict>
    <conflict begin="44.90" end="68.10" ego="bg_r_W_in_N_out.1" foe="bg_r_S_in_W_out.1">
        <minTTC time="49.80" position="-4.82,-0.73" type="11" value="3.12" speed="5.95"/>
        <maxDRAC time="44.90" position="-2.19,-0.81" type="10" value="1.34" speed="6.59"/>
        <PET time="64.23" position="-4.82,-0.73" type="17" value="1.45" speed="6.87"/>
    </conflict>
    <conflict begin="58.20" end="69.00" ego="bg_r_N_in_S_out.1" foe="av9">
        <minTTC time="65.50" position="-0.85,5.25" type="10" value="2.15" speed="1.63"/>
        <maxDRAC time="65.60" position="-0.85,5.25" type="10" value="0.97" speed="1.79"/>
        <PET time="68.05" position="-0.85,5.25" type="17" value="0.07" speed="8.63"/>
    </conflict>
    <conflict begin="58.20" end="74.50" ego="bg_r_W_in_N_out.1" foe="av9">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="63.00" position="1.87,5.25" type="10" value="1.39" speed="2.32"/>
        <PET time="67.54" position="1.87,5.25" type="17" value="1.18" speed="12.92"/>
    </conflict>
    <conflict begin="77.50" end="87.90" ego="bg_r_E_in_S_out.2" foe="av12">
        <minTTC time="78.90" position="2.19,0.81" type="10" value="2.09" speed="15.34"/>
        <maxDRAC time="79.90" position="4.85,0.73" type="11" value="3.15" speed="11.56"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="77.50" end="94.40" ego="av12" foe="bg_r_E_in_S_out.2">
        <minTTC time="78.90" position="2.19,0.81" type="11" value="2.09" speed="7.92"/>
        <maxDRAC time="79.90" position="4.85,0.73" type="10" value="3.15" speed="4.12"/>
        <PET time="87.47" position="4.85,0.73" type="17" value="5.01" speed="8.30"/>
    </conflict>
    <conflict begin="78.70" end="94.70" ego="bg_r_N_in_E_out.2" foe="bg_r_E_in_S_out.2">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="79.30" position="4.82,0.73" type="10" value="3.48" speed="12.72"/>
        <PET time="90.50" position="2.19,0.81" type="17" value="1.79" speed="8.59"/>
    </conflict>
    <conflict begin="79.20" end="96.70" ego="bg_r_W_in_N_out.2" foe="av14">
        <minTTC time="79.40" position="-4.85,-0.73" type="11" value="4.52" speed="11.72"/>
        <maxDRAC time="83.40" position="-4.85,-0.73" type="11" value="0.91" speed="5.95"/>
        <PET time="92.75" position="-4.85,-0.73" type="17" value="1.42" speed="6.97"/>
    </conflict>
    <conflict begin="79.20" end="90.80" ego="bg_r_W_in_N_out.2" foe="av15">
        <minTTC time="81.30" position="-5.25,0.18" type="10" value="2.39" speed="11.71"/>
        <maxDRAC time="82.40" position="-6.27,-1.12" type="11" value="3.26" speed="10.39"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="77.60" end="96.70" ego="bg_r_E_in_S_out.2" foe="av14">
        <minTTC time="87.40" position="0.73,-4.82" type="10" value="2.99" speed="3.88"/>
        <maxDRAC time="79.20" position="0.83,-2.17" type="11" value="2.98" speed="14.66"/>
        <PET time="89.79" position="0.73,-4.82" type="17" value="0.40" speed="10.78"/>
    </conflict>
    <conflict begin="78.70" end="94.70" ego="bg_r_E_in_S_out.2" foe="bg_r_N_in_E_out.2">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="79.30" position="4.82,0.73" type="11" value="3.48" speed="14.21"/>
        <PET time="90.50" position="2.19,0.81" type="17" value="1.79" speed="12.18"/>
    </conflict>
    <conflict begin="78.20" end="97.30" ego="av15" foe="bg_r_W_in_E_out.2">
        <minTTC time="80.60" position="-5.25,-4.35" type="11" value="3.44" speed="8.30"/>
        <maxDRAC time="80.50" position="-6.18,-5.25" type="10" value="3.53" speed="8.30"/>
        <PET time="90.42" position="-6.17,-5.25" type="17" value="4.76" speed="8.30"/>
    </conflict>
    <conflict begin="79.20" end="97.30" ego="av15" foe="bg_r_W_in_N_out.2">
        <minTTC time="81.30" position="-5.25,0.18" type="11" value="2.39" speed="7.69"/>
        <maxDRAC time="82.40" position="-6.27,-1.12" type="10" value="3.26" speed="4.59"/>
        <PET time="92.41" position="-6.27,-1.12" type="17" value="7.30" speed="8.30"/>
    </conflict>
    <conflict begin="80.10" end="99.90" ego="bg_r_E_in_W_out.2" foe="bg_r_W_in_N_out.2">
        <minTTC time="81.30" position="0.46,4.31" type="10" value="3.26" speed="11.23"/>
        <maxDRAC time="81.30" position="0.46,4.31" type="10" value="0.97" speed="11.23"/>
        <PET time="96.12" position="1.87,5.25" type="17" value="1.26" speed="7.84"/>
    </conflict>
    <conflict begin="78.20" end="96.70" ego="bg_r_W_in_E_out.2" foe="av14">
        <minTTC time="89.90" position="-0.21,-5.25" type="13" value="3.24" speed="2.27"/>
        <maxDRAC time="81.80" position="-0.21,-5.25" type="11" value="1.43" speed="7.36"/>
        <PET time="91.74" position="-0.21,-5.25" type="17" value="1.22" speed="7.75"/>
    </conflict>
    <conflict begin="78.20" end="90.80" ego="bg_r_W_in_E_out.2" foe="av15">
        <minTTC time="80.60" position="-5.25,-4.35" type="10" value="3.44" speed="12.76"/>
        <maxDRAC time="80.50" position="-6.18,-5.25" type="11" value="3.53" speed="13.11"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="79.20" end="101.80" ego="bg_r_W_in_N_out.2" foe="bg_r_N_in_S_out.2">
        <minTTC time="79.40" position="-5.25,0.18" type="10" value="6.05" speed="11.72"/>
        <maxDRAC time="82.50" position="-6.24,-1.11" type="11" value="3.17" speed="9.94"/>
        <PET time="95.28" position="-5.25,0.18" type="17" value="1.60" speed="10.82"/>
    </conflict>
    <conflict begin="80.10" end="102.90" ego="bg_r_E_in_W_out.2" foe="bg_r_S_in_N_out.2">
        <minTTC time="84.20" position="5.25,4.35" type="10" value="7.07" speed="5.71"/>
        <maxDRAC time="85.40" position="6.15,5.25" type="11" value="1.88" speed="6.48"/>
        <PET time="97.73" position="5.25,4.35" type="17" value="1.21" speed="10.81"/>
    </conflict>
    <conflict begin="80.10" end="102.90" ego="bg_r_S_in_N_out.2" foe="bg_r_E_in_W_out.2">
        <minTTC time="84.20" position="5.25,4.35" type="11" value="7.07" speed="5.57"/>
        <maxDRAC time="85.40" position="6.15,5.25" type="10" value="1.88" speed="7.85"/>
        <PET time="97.73" position="5.25,4.35" type="17" value="1.21" speed="9.42"/>
    </conflict>
    <conflict begin="79.00" end="98.30" ego="bg_r_W_in_E_out.2" foe="bg_r_N_in_S_out.2">
        <minTTC time="89.70" position="-5.25,-4.35" type="10" value="7649.02" speed="2.29"/>
        <maxDRAC time="80.80" position="-6.15,-5.25" type="11" value="3.51" speed="11.86"/>
        <PET time="95.92" position="-5.25,-4.35" type="17" value="4.04" speed="13.48"/>
    </conflict>
    <conflict begin="80.10" end="102.90" ego="bg_r_W_in_N_out.2" foe="bg_r_E_in_W_out.2">
        <minTTC time="81.30" position="0.46,4.31" type="11" value="3.26" speed="11.71"/>
        <maxDRAC time="81.30" position="0.46,4.31" type="11" value="0.97" speed="11.71"/>
        <PET time="96.12" position="1.87,5.25" type="17" value="1.26" speed="11.80"/>
    </conflict>
    <conflict begin="79.00" end="98.30" ego="bg_r_N_in_S_out.2" foe="bg_r_W_in_E_out.2">
        <minTTC time="89.70" position="-5.25,-4.35" type="11" value="7649.02" speed="0.00"/>
        <maxDRAC time="80.80" position="-6.15,-5.25" type="10" value="3.51" speed="8.92"/>
        <PET time="95.92" position="-5.25,-4.35" type="17" value="4.04" speed="9.06"/>
    </conflict>
    <conflict begin="79.20" end="99.90" ego="bg_r_N_in_S_out.2" foe="bg_r_W_in_N_out.2">
        <minTTC time="79.40" position="-5.25,0.18" type="11" value="6.05" speed="9.37"/>
        <maxDRAC time="82.50" position="-6.24,-1.11" type="10" value="3.17" speed="7.20"/>
        <PET time="95.28" position="-5.25,0.18" type="17" value="1.60" speed="8.26"/>
    </conflict>
    <conflict begin="77.60" end="94.70" ego="av14" foe="bg_r_E_in_S_out.2">
        <minTTC time="87.40" position="0.73,-4.82" type="11" value="2.99" speed="2.88"/>
        <maxDRAC time="79.20" position="0.83,-2.17" type="10" value="2.98" speed="8.30"/>
        <PET time="89.79" position="0.73,-4.82" type="17" value="0.40" speed="8.30"/>
    </conflict>
    <conflict begin="78.20" end="98.30" ego="av14" foe="bg_r_W_in_E_out.2">
        <minTTC time="89.90" position="-0.21,-5.25" type="12" value="3.24" speed="5.15"/>
        <maxDRAC time="81.80" position="-0.21,-5.25" type="10" value="1.43" speed="4.33"/>
        <PET time="91.74" position="-0.21,-5.25" type="17" value="1.22" speed="8.28"/>
    </conflict>
    <conflict begin="79.20" end="99.90" ego="av14" foe="bg_r_W_in_N_out.2">
        <minTTC time="79.40" position="-4.85,-0.73" type="10" value="4.52" speed="8.30"/>
        <maxDRAC time="83.40" position="-4.85,-0.73" type="10" value="0.91" speed="2.92"/>
        <PET time="92.75" position="-4.85,-0.73" type="17" value="1.42" speed="8.30"/>
    </conflict>
    <conflict begin="86.60" end="105.40" ego="bg_r_S_in_W_out.2" foe="av16">
        <minTTC time="90.10" position="-4.82,-0.73" type="10" value="4.15" speed="4.91"/>
        <maxDRAC time="95.00" position="-4.82,-0.73" type="10" value="1.20" speed="1.96"/>
        <PET time="98.54" position="-4.82,-0.73" type="17" value="0.36" speed="9.36"/>
    </conflict>
    <conflict begin="86.60" end="103.60" ego="av16" foe="bg_r_S_in_W_out.2">
        <minTTC time="90.10" position="-4.82,-0.73" type="11" value="4.15" speed="7.56"/>
        <maxDRAC time="95.00" position="-4.82,-0.73" type="11" value="1.20" speed="7.07"/>
        <PET time="98.54" position="-4.82,-0.73" type="17" value="0.36" speed="8.30"/>
    </conflict>
    <conflict begin="115.50" end="127.90" ego="bg_r_S_in_W_out.3" foe="bg_r_E_in_S_out.3">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="115.50" position="0.81,-2.19" type="10" value="3.01" speed="13.00"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="114.50" end="127.90" ego="bg_r_N_in_E_out.3" foe="av23">
        <minTTC time="121.80" position="-0.73,4.85" type="13" value="1446.97" speed="0.00"/>
        <maxDRAC time="117.00" position="-0.73,4.85" type="11" value="3.26" speed="12.51"/>
        <PET time="126.35" position="-0.73,4.85" type="17" value="3.85" speed="7.22"/>
    </conflict>
    <conflict begin="114.50" end="127.90" ego="bg_r_N_in_E_out.3" foe="bg_r_E_in_S_out.3">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="115.40" position="4.82,0.73" type="10" value="3.59" speed="13.05"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="114.10" end="127.90" ego="bg_r_E_in_S_out.3" foe="bg_r_S_in_N_out.3">
        <minTTC time="115.30" position="1.75,-3.60" type="10" value="2.87" speed="14.88"/>
        <maxDRAC time="115.50" position="3.65,0.10" type="11" value="3.25" speed="13.98"/>
        <PET time="123.84" position="1.75,-3.60" type="17" value="1.70" speed="13.03"/>
    </conflict>
    <conflict begin="114.50" end="128.20" ego="bg_r_E_in_S_out.3" foe="bg_r_N_in_E_out.3">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="115.40" position="4.82,0.73" type="11" value="3.59" speed="14.43"/>
        <PET time="127.22" position="2.19,0.81" type="17" value="5.25" speed="15.08"/>
    </conflict>
    <conflict begin="115.50" end="132.20" ego="bg_r_E_in_S_out.3" foe="bg_r_S_in_W_out.3">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="115.50" position="0.81,-2.19" type="11" value="3.01" speed="13.98"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="115.10" end="132.90" ego="bg_r_N_in_S_out.3" foe="bg_r_W_in_E_out.3">
        <minTTC time="115.20" position="-5.25,-4.35" type="11" value="5.39" speed="11.88"/>
        <maxDRAC time="117.40" position="-6.15,-5.25" type="10" value="3.46" speed="11.84"/>
        <PET time="127.73" position="-5.25,-4.35" type="17" value="1.23" speed="9.47"/>
    </conflict>
    <conflict begin="114.70" end="130.90" ego="bg_r_W_in_E_out.3" foe="bg_r_S_in_N_out.3">
        <minTTC time="116.20" position="0.85,-5.25" type="11" value="3.34" speed="12.64"/>
        <maxDRAC time="116.30" position="1.75,-6.15" type="10" value="3.62" speed="12.67"/>
        <PET time="126.53" position="0.85,-5.25" type="17" value="2.01" speed="8.40"/>
    </conflict>
    <conflict begin="121.00" end="130.90" ego="av24" foe="bg_r_E_in_W_out.3">
        <minTTC time="128.60" position="5.25,0.85" type="11" value="1.92" speed="3.79"/>
        <maxDRAC time="127.60" position="5.25,0.85" type="11" value="1.08" speed="5.16"/>
        <PET time="130.06" position="5.25,0.85" type="17" value="0.06" speed="8.30"/>
    </conflict>
    <conflict begin="121.00" end="133.40" ego="av24" foe="bg_r_N_in_E_out.3">
        <minTTC time="126.60" position="5.25,-1.87" type="11" value="2.45" speed="5.99"/>
        <maxDRAC time="126.00" position="5.25,-1.87" type="11" value="0.91" speed="6.45"/>
        <PET time="129.61" position="5.25,-1.87" type="17" value="1.22" speed="8.04"/>
    </conflict>
    <conflict begin="121.00" end="132.90" ego="av24" foe="bg_r_W_in_E_out.3">
        <minTTC time="125.70" position="5.25,-6.15" type="11" value="2.25" speed="7.12"/>
        <maxDRAC time="125.60" position="5.25,-6.15" type="11" value="1.28" speed="7.33"/>
        <PET time="128.67" position="5.25,-6.15" type="17" value="0.84" speed="6.39"/>
    </conflict>
    <conflict begin="114.10" end="127.90" ego="bg_r_S_in_N_out.3" foe="bg_r_E_in_S_out.3">
        <minTTC time="115.30" position="1.75,-3.60" type="11" value="2.87" speed="13.87"/>
        <maxDRAC time="115.50" position="3.65,0.10" type="10" value="3.25" speed="13.84"/>
        <PET time="123.84" position="1.75,-3.60" type="17" value="1.70" speed="7.48"/>
    </conflict>
    <conflict begin="115.10" end="132.90" ego="bg_r_W_in_E_out.3" foe="bg_r_N_in_S_out.3">
        <minTTC time="115.20" position="-5.25,-4.35" type="10" value="5.39" speed="12.58"/>
        <maxDRAC time="117.40" position="-6.15,-5.25" type="11" value="3.46" speed="11.86"/>
        <PET time="127.73" position="-5.25,-4.35" type="17" value="1.23" speed="10.59"/>
    </conflict>
    <conflict begin="121.00" end="136.40" ego="bg_r_W_in_E_out.3" foe="av24">
        <minTTC time="125.70" position="5.25,-6.15" type="10" value="2.25" speed="5.17"/>
        <maxDRAC time="125.60" position="5.25,-6.15" type="10" value="1.28" speed="4.93"/>
        <PET time="128.67" position="5.25,-6.15" type="17" value="0.84" speed="12.67"/>
    </conflict>
    <conflict begin="121.00" end="136.40" ego="bg_r_N_in_E_out.3" foe="av24">
        <minTTC time="126.60" position="5.25,-1.87" type="10" value="2.45" speed="5.27"/>
        <maxDRAC time="126.00" position="5.25,-1.87" type="10" value="0.91" speed="4.08"/>
        <PET time="129.61" position="5.25,-1.87" type="17" value="1.22" speed="12.99"/>
    </conflict>
    <conflict begin="114.50" end="133.40" ego="av23" foe="bg_r_N_in_E_out.3">
        <minTTC time="121.80" position="-0.73,4.85" type="12" value="1446.97" speed="7.30"/>
        <maxDRAC time="117.00" position="-0.73,4.85" type="10" value="3.26" speed="8.30"/>
        <PET time="126.35" position="-0.73,4.85" type="17" value="3.85" speed="8.30"/>
    </conflict>
    <conflict begin="114.70" end="130.90" ego="bg_r_S_in_N_out.3" foe="bg_r_W_in_E_out.3">
        <minTTC time="116.20" position="0.85,-5.25" type="10" value="3.34" speed="13.51"/>
        <maxDRAC time="116.30" position="1.75,-6.15" type="11" value="3.62" speed="13.06"/>
        <PET time="126.53" position="0.85,-5.25" type="17" value="2.01" speed="9.32"/>
    </conflict>
    <conflict begin="121.00" end="130.90" ego="bg_r_E_in_W_out.3" foe="av24">
        <minTTC time="128.60" position="5.25,0.85" type="10" value="1.92" speed="3.77"/>
        <maxDRAC time="127.60" position="5.25,0.85" type="10" value="1.08" speed="1.75"/>
        <PET time="130.06" position="5.25,0.85" type="17" value="0.06" speed="8.43"/>
    </conflict>
    <conflict begin="139.40" end="153.60" ego="av28" foe="av29">
        <minTTC time="145.80" position="0.21,5.25" type="12" value="0.89" speed="7.53"/>
        <maxDRAC time="145.80" position="0.21,5.25" type="12" value="4.65" speed="7.53"/>
        <PET time="146.86" position="0.21,5.25" type="17" value="0.51" speed="8.30"/>
    </conflict>
    <conflict begin="150.40" end="164.30" ego="bg_r_E_in_S_out.4" foe="bg_r_N_in_E_out.4">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="151.70" position="4.82,0.73" type="11" value="3.54" speed="13.95"/>
        <PET time="160.05" position="2.19,0.81" type="17" value="1.69" speed="12.64"/>
    </conflict>
    <conflict begin="150.40" end="164.30" ego="bg_r_N_in_E_out.4" foe="bg_r_E_in_S_out.4">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="151.70" position="4.82,0.73" type="10" value="3.54" speed="13.29"/>
        <PET time="160.05" position="2.19,0.81" type="17" value="1.69" speed="8.50"/>
    </conflict>
    <conflict begin="139.40" end="152.50" ego="av29" foe="av28">
        <minTTC time="145.80" position="0.21,5.25" type="13" value="0.89" speed="8.30"/>
        <maxDRAC time="145.80" position="0.21,5.25" type="13" value="4.65" speed="8.30"/>
        <PET time="146.86" position="0.21,5.25" type="17" value="0.51" speed="7.01"/>
    </conflict>
    <conflict begin="150.50" end="166.30" ego="bg_r_W_in_N_out.4" foe="bg_r_N_in_E_out.4">
        <minTTC time="152.00" position="-0.81,2.19" type="11" value="3.17" speed="13.03"/>
        <maxDRAC time="152.80" position="-0.73,4.82" type="10" value="3.14" speed="13.01"/>
        <PET time="162.02" position="-0.81,2.19" type="17" value="1.71" speed="8.41"/>
    </conflict>
    <conflict begin="150.40" end="167.30" ego="bg_r_E_in_S_out.4" foe="bg_r_W_in_E_out.4">
        <minTTC time="151.60" position="-1.87,-5.25" type="10" value="3.15" speed="14.40"/>
        <maxDRAC time="151.80" position="-0.46,-4.31" type="11" value="2.37" speed="13.50"/>
        <PET time="160.53" position="-1.87,-5.25" type="17" value="1.28" speed="13.93"/>
    </conflict>
    <conflict begin="151.70" end="166.40" ego="bg_r_E_in_S_out.4" foe="bg_r_S_in_N_out.4">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="151.80" position="3.65,0.10" type="11" value="3.05" speed="13.50"/>
        <PET time="163.75" position="1.75,-3.60" type="17" value="5.22" speed="14.62"/>
    </conflict>
    <conflict begin="150.40" end="164.30" ego="bg_r_W_in_E_out.4" foe="bg_r_E_in_S_out.4">
        <minTTC time="151.60" position="-1.87,-5.25" type="11" value="3.15" speed="13.27"/>
        <maxDRAC time="151.80" position="-0.46,-4.31" type="10" value="2.37" speed="13.27"/>
        <PET time="160.53" position="-1.87,-5.25" type="17" value="1.28" speed="7.72"/>
    </conflict>
    <conflict begin="150.50" end="168.30" ego="bg_r_N_in_E_out.4" foe="bg_r_W_in_N_out.4">
        <minTTC time="152.00" position="-0.81,2.19" type="10" value="3.17" speed="13.23"/>
        <maxDRAC time="152.80" position="-0.73,4.82" type="11" value="3.14" speed="12.49"/>
        <PET time="162.02" position="-0.81,2.19" type="17" value="1.71" speed="12.39"/>
    </conflict>
    <conflict begin="151.70" end="170.80" ego="bg_r_N_in_E_out.4" foe="bg_r_S_in_N_out.4">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="152.70" position="0.25,3.03" type="11" value="3.04" speed="12.91"/>
        <PET time="164.17" position="1.75,-1.10" type="17" value="3.58" speed="13.30"/>
    </conflict>
    <conflict begin="151.70" end="170.80" ego="bg_r_W_in_E_out.4" foe="bg_r_S_in_N_out.4">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="152.70" position="0.85,-5.25" type="11" value="2.76" speed="12.86"/>
        <PET time="163.23" position="1.75,-6.15" type="17" value="1.37" speed="13.35"/>
    </conflict>
    <conflict begin="151.80" end="170.20" ego="bg_r_W_in_E_out.4" foe="bg_r_N_in_S_out.4">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="152.70" position="-2.65,-5.25" type="11" value="3.05" speed="12.86"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="151.70" end="164.30" ego="bg_r_S_in_N_out.4" foe="bg_r_E_in_S_out.4">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="151.80" position="3.65,0.10" type="10" value="3.05" speed="10.98"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="151.70" end="173.90" ego="bg_r_S_in_N_out.4" foe="bg_r_E_in_W_out.4">
        <minTTC time="155.00" position="2.65,5.25" type="10" value="3.89" speed="10.92"/>
        <maxDRAC time="155.10" position="1.75,4.35" type="11" value="2.01" speed="10.47"/>
        <PET time="166.97" position="2.65,5.25" type="17" value="1.23" speed="11.03"/>
    </conflict>
    <conflict begin="151.70" end="166.30" ego="bg_r_S_in_N_out.4" foe="bg_r_N_in_E_out.4">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="152.70" position="0.25,3.03" type="10" value="3.04" speed="10.98"/>
        <PET time="164.17" position="1.75,-1.10" type="17" value="3.58" speed="8.23"/>
    </conflict>
    <conflict begin="151.70" end="167.30" ego="bg_r_S_in_N_out.4" foe="bg_r_W_in_E_out.4">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="152.70" position="0.85,-5.25" type="10" value="2.76" speed="10.98"/>
        <PET time="163.23" position="1.75,-6.15" type="17" value="1.37" speed="6.74"/>
    </conflict>
    <conflict begin="151.70" end="170.80" ego="bg_r_E_in_W_out.4" foe="bg_r_S_in_N_out.4">
        <minTTC time="155.00" position="2.65,5.25" type="11" value="3.89" speed="5.44"/>
        <maxDRAC time="155.10" position="1.75,4.35" type="10" value="2.01" speed="5.61"/>
        <PET time="166.97" position="2.65,5.25" type="17" value="1.23" speed="7.63"/>
    </conflict>
    <conflict begin="151.80" end="178.00" ego="bg_r_E_in_W_out.4" foe="bg_r_N_in_S_out.4">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="155.80" position="-5.25,6.15" type="10" value="2.72" speed="6.99"/>
        <PET time="170.32" position="-5.25,6.15" type="17" value="1.47" speed="14.73"/>
    </conflict>
    <conflict begin="161.20" end="173.90" ego="bg_r_E_in_W_out.4" foe="av35">
        <minTTC time="165.50" position="5.25,4.35" type="10" value="3.50" speed="2.49"/>
        <maxDRAC time="165.30" position="5.25,4.35" type="10" value="0.63" speed="2.08"/>
        <PET time="169.00" position="5.25,4.35" type="17" value="1.48" speed="10.96"/>
    </conflict>
    <conflict begin="151.80" end="173.90" ego="bg_r_N_in_S_out.4" foe="bg_r_E_in_W_out.4">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="155.80" position="-5.25,6.15" type="11" value="2.72" speed="9.02"/>
        <PET time="170.32" position="-5.25,6.15" type="17" value="1.47" speed="6.53"/>
    </conflict>
    <conflict begin="151.80" end="167.30" ego="bg_r_N_in_S_out.4" foe="bg_r_W_in_E_out.4">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="152.70" position="-2.65,-5.25" type="10" value="3.05" speed="12.83"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="161.20" end="173.90" ego="av35" foe="bg_r_E_in_W_out.4">
        <minTTC time="165.50" position="5.25,4.35" type="11" value="3.50" speed="8.30"/>
        <maxDRAC time="165.30" position="5.25,4.35" type="11" value="0.63" speed="8.30"/>
        <PET time="169.00" position="5.25,4.35" type="17" value="1.48" speed="8.30"/>
    </conflict>
    <conflict begin="185.90" end="200.20" ego="bg_r_N_in_E_out.5" foe="bg_r_E_in_S_out.5">
        <minTTC time="186.50" position="2.19,0.81" type="11" value="3.57" speed="14.42"/>
        <maxDRAC time="186.60" position="4.82,0.73" type="10" value="3.70" speed="14.48"/>
        <PET time="195.53" position="2.19,0.81" type="17" value="1.55" speed="8.44"/>
    </conflict>
    <conflict begin="187.30" end="201.80" ego="bg_r_W_in_N_out.5" foe="bg_r_N_in_E_out.5">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="187.80" position="-0.73,4.82" type="10" value="3.48" speed="13.76"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="185.20" end="198.70" ego="bg_r_E_in_S_out.5" foe="av43">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="186.50" position="-0.45,-4.28" type="11" value="2.97" speed="15.98"/>
        <PET time="194.10" position="-0.45,-4.28" type="17" value="1.24" speed="7.82"/>
    </conflict>
    <conflict begin="185.90" end="200.20" ego="bg_r_E_in_S_out.5" foe="bg_r_N_in_E_out.5">
        <minTTC time="186.50" position="2.19,0.81" type="10" value="3.57" speed="15.98"/>
        <maxDRAC time="186.60" position="4.82,0.73" type="11" value="3.70" speed="15.58"/>
        <PET time="195.53" position="2.19,0.81" type="17" value="1.55" speed="10.41"/>
    </conflict>
    <conflict begin="185.90" end="204.20" ego="bg_r_E_in_S_out.5" foe="bg_r_W_in_E_out.5">
        <minTTC time="186.50" position="3.03,-0.25" type="11" value="2.27" speed="15.98"/>
        <maxDRAC time="186.60" position="3.03,-0.25" type="11" value="3.49" speed="15.58"/>
        <PET time="197.59" position="-1.10,-1.75" type="17" value="3.26" speed="14.36"/>
    </conflict>
    <conflict begin="186.50" end="201.40" ego="bg_r_E_in_S_out.5" foe="bg_r_S_in_N_out.5">
        <minTTC time="186.50" position="1.75,-3.60" type="10" value="4.31" speed="15.98"/>
        <maxDRAC time="186.60" position="3.65,0.10" type="11" value="3.51" speed="15.58"/>
        <PET time="199.84" position="1.75,-3.60" type="17" value="5.63" speed="16.29"/>
    </conflict>
    <conflict begin="186.30" end="204.20" ego="bg_r_N_in_S_out.5" foe="bg_r_W_in_E_out.5">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="187.90" position="-6.15,-1.75" type="10" value="3.74" speed="13.39"/>
        <PET time="199.42" position="-5.25,-0.85" type="17" value="1.56" speed="8.60"/>
    </conflict>
    <conflict begin="186.50" end="206.10" ego="bg_r_N_in_E_out.5" foe="bg_r_S_in_N_out.5">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="187.80" position="0.25,3.03" type="11" value="3.21" speed="13.96"/>
        <PET time="200.27" position="1.75,-1.10" type="17" value="4.21" speed="14.48"/>
    </conflict>
    <conflict begin="187.30" end="204.60" ego="bg_r_N_in_E_out.5" foe="bg_r_W_in_N_out.5">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="187.80" position="-0.73,4.82" type="11" value="3.48" speed="13.96"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="186.70" end="206.90" ego="bg_r_E_in_W_out.5" foe="bg_r_S_in_N_out.5">
        <minTTC time="187.30" position="2.65,1.75" type="11" value="3.63" speed="13.70"/>
        <maxDRAC time="187.30" position="2.65,1.75" type="11" value="1.29" speed="13.70"/>
        <PET time="202.68" position="2.65,1.75" type="17" value="1.25" speed="7.57"/>
    </conflict>
    <conflict begin="185.90" end="200.20" ego="bg_r_W_in_E_out.5" foe="bg_r_E_in_S_out.5">
        <minTTC time="186.50" position="3.03,-0.25" type="10" value="2.27" speed="14.38"/>
        <maxDRAC time="186.60" position="3.03,-0.25" type="10" value="3.49" speed="14.28"/>
        <PET time="197.59" position="-1.10,-1.75" type="17" value="3.26" speed="8.32"/>
    </conflict>
    <conflict begin="186.30" end="204.20" ego="bg_r_W_in_E_out.5" foe="bg_r_N_in_S_out.5">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="187.90" position="-6.15,-1.75" type="11" value="3.74" speed="13.86"/>
        <PET time="199.42" position="-5.25,-0.85" type="17" value="1.56" speed="11.87"/>
    </conflict>
    <conflict begin="186.50" end="206.90" ego="bg_r_W_in_E_out.5" foe="bg_r_S_in_N_out.5">
        <minTTC time="187.60" position="1.75,-2.65" type="10" value="3.27" speed="14.27"/>
        <maxDRAC time="187.90" position="0.85,-1.75" type="11" value="2.60" speed="13.86"/>
        <PET time="200.01" position="1.75,-2.65" type="17" value="1.26" speed="13.41"/>
    </conflict>
    <conflict begin="187.90" end="207.70" ego="bg_r_W_in_E_out.5" foe="bg_r_S_in_W_out.5">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="188.00" position="-3.60,-1.75" type="11" value="3.22" speed="13.41"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="185.20" end="200.20" ego="av43" foe="bg_r_E_in_S_out.5">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="186.50" position="-0.45,-4.28" type="10" value="2.97" speed="8.30"/>
        <PET time="194.10" position="-0.45,-4.28" type="17" value="1.24" speed="8.30"/>
    </conflict>
    <conflict begin="186.50" end="205.30" ego="av43" foe="bg_r_S_in_N_out.5">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="188.90" position="1.75,-6.18" type="10" value="3.48" speed="8.28"/>
        <PET time="199.31" position="1.75,-6.17" type="17" value="6.11" speed="8.30"/>
    </conflict>
    <conflict begin="186.50" end="198.70" ego="bg_r_S_in_N_out.5" foe="av43">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="188.90" position="1.75,-6.18" type="11" value="3.48" speed="12.74"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="186.50" end="200.20" ego="bg_r_S_in_N_out.5" foe="bg_r_E_in_S_out.5">
        <minTTC time="186.50" position="1.75,-3.60" type="11" value="4.31" speed="13.08"/>
        <maxDRAC time="186.60" position="3.65,0.10" type="10" value="3.51" speed="13.05"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="186.50" end="201.80" ego="bg_r_S_in_N_out.5" foe="bg_r_N_in_E_out.5">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="187.80" position="0.25,3.03" type="10" value="3.21" speed="13.07"/>
        <PET time="200.27" position="1.75,-1.10" type="17" value="4.21" speed="8.34"/>
    </conflict>
    <conflict begin="186.50" end="204.20" ego="bg_r_S_in_N_out.5" foe="bg_r_W_in_E_out.5">
        <minTTC time="187.60" position="1.75,-2.65" type="11" value="3.27" speed="13.12"/>
        <maxDRAC time="187.90" position="0.85,-1.75" type="10" value="2.60" speed="13.09"/>
        <PET time="200.01" position="1.75,-2.65" type="17" value="1.26" speed="7.87"/>
    </conflict>
    <conflict begin="186.70" end="209.60" ego="bg_r_S_in_N_out.5" foe="bg_r_E_in_W_out.5">
        <minTTC time="187.30" position="2.65,1.75" type="10" value="3.63" speed="13.04"/>
        <maxDRAC time="187.30" position="2.65,1.75" type="10" value="1.29" speed="13.04"/>
        <PET time="202.68" position="2.65,1.75" type="17" value="1.25" speed="12.73"/>
    </conflict>
    <conflict begin="195.80" end="214.20" ego="av47" foe="bg_r_S_in_W_out.5">
        <minTTC time="205.40" position="1.12,-6.27" type="10" value="2.86" speed="7.13"/>
        <maxDRAC time="205.50" position="-0.18,-5.25" type="11" value="1.67" speed="6.55"/>
        <PET time="208.58" position="-0.18,-5.25" type="17" value="0.53" speed="5.89"/>
    </conflict>
    <conflict begin="187.90" end="204.20" ego="bg_r_S_in_W_out.5" foe="bg_r_W_in_E_out.5">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="188.00" position="-3.60,-1.75" type="10" value="3.22" speed="12.64"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="195.80" end="216.30" ego="bg_r_S_in_W_out.5" foe="av47">
        <minTTC time="205.40" position="1.12,-6.27" type="11" value="2.86" speed="1.37"/>
        <maxDRAC time="205.50" position="-0.18,-5.25" type="10" value="1.67" speed="1.59"/>
        <PET time="208.58" position="-0.18,-5.25" type="17" value="0.53" speed="11.72"/>
    </conflict>
    <conflict begin="221.10" end="239.10" ego="av56" foe="bg_r_W_in_N_out.6">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="222.60" position="-0.83,2.17" type="10" value="3.08" speed="3.46"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="221.10" end="232.50" ego="bg_r_W_in_N_out.6" foe="av56">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="222.60" position="-0.83,2.17" type="11" value="3.08" speed="14.78"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="221.10" end="244.40" ego="bg_r_W_in_N_out.6" foe="av58">
        <minTTC time="235.90" position="-0.83,2.17" type="13" value="48.46" speed="0.23"/>
        <maxDRAC time="222.60" position="-0.83,2.17" type="11" value="3.12" speed="14.78"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="221.10" end="250.20" ego="av58" foe="bg_r_W_in_N_out.6">
        <minTTC time="235.90" position="-0.83,2.17" type="12" value="48.46" speed="0.23"/>
        <maxDRAC time="222.60" position="-0.83,2.17" type="10" value="3.12" speed="6.46"/>
        <PET time="243.93" position="-0.83,2.17" type="17" value="5.89" speed="8.30"/>
    </conflict>
    <conflict begin="222.40" end="253.70" ego="bg_r_E_in_W_out.6" foe="bg_r_N_in_S_out.6">
        <minTTC time="243.10" position="-4.35,5.25" type="11" value="1694.66" speed="0.01"/>
        <maxDRAC time="222.80" position="-4.35,5.25" type="11" value="0.83" speed="14.42"/>
        <PET time="248.73" position="-4.35,5.25" type="17" value="1.33" speed="9.19"/>
    </conflict>
    <conflict begin="222.20" end="253.70" ego="bg_r_W_in_N_out.6" foe="bg_r_N_in_S_out.6">
        <minTTC time="222.40" position="-5.25,0.18" type="10" value="4.16" speed="15.68"/>
        <maxDRAC time="222.50" position="-6.24,-1.11" type="11" value="3.80" speed="15.23"/>
        <PET time="247.27" position="-5.25,0.18" type="17" value="3.29" speed="14.88"/>
    </conflict>
    <conflict begin="223.00" end="250.80" ego="bg_r_W_in_N_out.6" foe="av60">
        <minTTC time="242.60" position="-2.19,-0.81" type="10" value="1.98" speed="3.59"/>
        <maxDRAC time="223.00" position="-4.85,-0.73" type="11" value="2.46" speed="12.98"/>
        <PET time="244.41" position="-2.19,-0.81" type="17" value="0.20" speed="9.09"/>
    </conflict>
    <conflict begin="222.20" end="250.20" ego="bg_r_N_in_S_out.6" foe="bg_r_W_in_N_out.6">
        <minTTC time="222.40" position="-5.25,0.18" type="11" value="4.16" speed="13.72"/>
        <maxDRAC time="222.50" position="-6.24,-1.11" type="10" value="3.80" speed="13.75"/>
        <PET time="247.27" position="-5.25,0.18" type="17" value="3.29" speed="8.19"/>
    </conflict>
    <conflict begin="222.30" end="253.70" ego="bg_r_W_in_E_out.6" foe="bg_r_N_in_S_out.6">
        <minTTC time="224.20" position="-5.25,-4.35" type="10" value="2.69" speed="13.34"/>
        <maxDRAC time="224.60" position="-5.25,-4.35" type="10" value="1.85" speed="13.10"/>
        <PET time="250.14" position="-6.15,-5.25" type="17" value="1.43" speed="6.80"/>
    </conflict>
    <conflict begin="233.80" end="258.00" ego="av66" foe="bg_r_N_in_E_out.6">
        <minTTC time="250.50" position="-0.81,2.19" type="11" value="1.82" speed="4.37"/>
        <maxDRAC time="249.90" position="-0.81,2.19" type="11" value="0.88" speed="4.49"/>
        <PET time="252.19" position="-0.81,2.19" type="17" value="0.20" speed="8.16"/>
    </conflict>
    <conflict begin="223.00" end="253.70" ego="av60" foe="bg_r_N_in_S_out.6">
        <minTTC time="245.00" position="-5.25,1.90" type="12" value="5.10" speed="5.85"/>
        <maxDRAC time="224.40" position="-5.25,1.90" type="10" value="2.27" speed="8.17"/>
        <PET time="246.99" position="-5.25,1.90" type="17" value="1.31" speed="8.30"/>
    </conflict>
    <conflict begin="223.00" end="250.20" ego="av60" foe="bg_r_W_in_N_out.6">
        <minTTC time="242.60" position="-2.19,-0.81" type="11" value="1.98" speed="3.14"/>
        <maxDRAC time="223.00" position="-4.85,-0.73" type="10" value="2.46" speed="8.30"/>
        <PET time="244.41" position="-2.19,-0.81" type="17" value="0.20" speed="7.01"/>
    </conflict>
    <conflict begin="222.30" end="257.70" ego="bg_r_N_in_S_out.6" foe="bg_r_W_in_E_out.6">
        <minTTC time="224.20" position="-5.25,-4.35" type="11" value="2.69" speed="13.69"/>
        <maxDRAC time="224.60" position="-5.25,-4.35" type="11" value="1.85" speed="12.31"/>
        <PET time="250.14" position="-6.15,-5.25" type="17" value="1.43" speed="13.69"/>
    </conflict>
    <conflict begin="222.40" end="254.60" ego="bg_r_N_in_S_out.6" foe="bg_r_E_in_W_out.6">
        <minTTC time="243.10" position="-4.35,5.25" type="10" value="1694.66" speed="0.33"/>
        <maxDRAC time="222.80" position="-4.35,5.25" type="10" value="0.83" speed="13.65"/>
        <PET time="248.73" position="-4.35,5.25" type="17" value="1.33" speed="10.84"/>
    </conflict>
    <conflict begin="223.00" end="250.80" ego="bg_r_N_in_S_out.6" foe="av60">
        <minTTC time="245.00" position="-5.25,1.90" type="13" value="5.10" speed="1.48"/>
        <maxDRAC time="224.40" position="-5.25,1.90" type="11" value="2.27" speed="13.21"/>
        <PET time="246.99" position="-5.25,1.90" type="17" value="1.31" speed="7.73"/>
    </conflict>
    <conflict begin="233.80" end="258.50" ego="bg_r_N_in_E_out.6" foe="av66">
        <minTTC time="250.50" position="-0.81,2.19" type="10" value="1.82" speed="4.07"/>
        <maxDRAC time="249.90" position="-0.81,2.19" type="10" value="0.88" speed="2.79"/>
        <PET time="252.19" position="-0.81,2.19" type="17" value="0.20" speed="9.06"/>
    </conflict>
    <conflict begin="233.00" end="263.20" ego="av64" foe="bg_r_E_in_S_out.6">
        <minTTC time="246.00" position="2.19,0.81" type="11" value="62909008.48" speed="0.00"/>
        <maxDRAC time="241.70" position="4.85,0.73" type="10" value="0.09" speed="0.83"/>
        <PET time="257.71" position="2.19,0.81" type="17" value="0.52" speed="7.31"/>
    </conflict>
    <conflict begin="233.00" end="263.20" ego="bg_r_E_in_S_out.6" foe="av64">
        <minTTC time="246.00" position="2.19,0.81" type="10" value="62909008.48" speed="2.95"/>
        <maxDRAC time="241.70" position="4.85,0.73" type="11" value="0.09" speed="1.97"/>
        <PET time="257.71" position="2.19,0.81" type="17" value="0.52" speed="8.58"/>
    </conflict>
    <conflict begin="233.00" end="266.20" ego="av64" foe="bg_r_S_in_N_out.6">
        <minTTC time="257.80" position="1.75,-1.12" type="12" value="2.84" speed="7.27"/>
        <maxDRAC time="236.20" position="4.31,-0.46" type="11" value="0.80" speed="7.70"/>
        <PET time="259.58" position="1.75,-1.12" type="17" value="1.46" speed="8.30"/>
    </conflict>
    <conflict begin="233.00" end="263.90" ego="bg_r_S_in_N_out.6" foe="av64">
        <minTTC time="257.80" position="1.75,-1.12" type="13" value="2.84" speed="2.72"/>
        <maxDRAC time="236.20" position="4.31,-0.46" type="10" value="0.80" speed="3.47"/>
        <PET time="259.58" position="1.75,-1.12" type="17" value="1.46" speed="7.87"/>
    </conflict>
    <conflict begin="257.60" end="276.40" ego="av65" foe="bg_r_S_in_N_out.7">
        <minTTC time="259.40" position="0.85,-5.25" type="11" value="5.31" speed="2.12"/>
        <maxDRAC time="260.30" position="1.75,-6.18" type="10" value="3.43" speed="2.68"/>
        <PET time="269.14" position="1.75,-6.17" type="17" value="4.93" speed="8.30"/>
    </conflict>
    <conflict begin="260.90" end="274.60" ego="bg_r_W_in_E_out.7" foe="av74">
        <minTTC time="264.10" position="-5.25,-4.35" type="10" value="3.14" speed="9.50"/>
        <maxDRAC time="266.00" position="-6.17,-5.25" type="11" value="1.14" speed="5.23"/>
        <PET time="270.89" position="-6.18,-5.25" type="17" value="1.42" speed="6.99"/>
    </conflict>
    <conflict begin="259.00" end="278.70" ego="bg_r_S_in_W_out.7" foe="av62">
        <minTTC time="272.90" position="0.73,-4.85" type="13" value="5.28" speed="1.05"/>
        <maxDRAC time="270.00" position="0.73,-4.85" type="11" value="0.90" speed="3.94"/>
        <PET time="274.81" position="0.73,-4.85" type="17" value="1.48" speed="6.98"/>
    </conflict>
    <conflict begin="260.90" end="278.70" ego="bg_r_W_in_E_out.7" foe="av62">
        <minTTC time="270.60" position="-0.46,-4.31" type="10" value="2.94" speed="3.50"/>
        <maxDRAC time="270.40" position="-0.46,-4.31" type="10" value="0.39" speed="3.08"/>
        <PET time="272.81" position="-0.46,-4.31" type="17" value="0.12" speed="9.52"/>
    </conflict>
    <conflict begin="257.60" end="276.70" ego="bg_r_S_in_N_out.7" foe="av62">
        <minTTC time="268.50" position="3.65,0.10" type="10" value="2.80" speed="3.12"/>
        <maxDRAC time="261.70" position="1.75,-3.62" type="11" value="0.75" speed="5.07"/>
        <PET time="271.73" position="3.65,0.10" type="17" value="1.02" speed="11.28"/>
    </conflict>
    <conflict begin="257.60" end="269.80" ego="bg_r_S_in_N_out.7" foe="av65">
        <minTTC time="259.40" position="0.85,-5.25" type="10" value="5.31" speed="12.44"/>
        <maxDRAC time="260.30" position="1.75,-6.18" type="11" value="3.43" speed="11.32"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="259.80" end="281.40" ego="bg_r_W_in_N_out.7" foe="av72">
        <minTTC time="261.00" position="-0.83,2.17" type="11" value="6.39" speed="7.92"/>
        <maxDRAC time="261.10" position="-0.73,4.82" type="10" value="1.27" speed="7.89"/>
        <PET time="274.39" position="-0.73,4.82" type="17" value="0.41" speed="10.37"/>
    </conflict>
    <conflict begin="257.60" end="276.70" ego="av62" foe="bg_r_S_in_N_out.7">
        <minTTC time="268.50" position="3.65,0.10" type="11" value="2.80" speed="3.31"/>
        <maxDRAC time="261.70" position="1.75,-3.62" type="10" value="0.75" speed="1.79"/>
        <PET time="271.73" position="3.65,0.10" type="17" value="1.02" speed="5.89"/>
    </conflict>
    <conflict begin="259.00" end="282.00" ego="av62" foe="bg_r_S_in_W_out.7">
        <minTTC time="272.90" position="0.73,-4.85" type="12" value="5.28" speed="5.89"/>
        <maxDRAC time="270.00" position="0.73,-4.85" type="10" value="0.90" speed="2.91"/>
        <PET time="274.81" position="0.73,-4.85" type="17" value="1.48" speed="8.30"/>
    </conflict>
    <conflict begin="260.90" end="278.40" ego="av74" foe="bg_r_W_in_E_out.7">
        <minTTC time="264.10" position="-5.25,-4.35" type="11" value="3.14" speed="8.29"/>
        <maxDRAC time="266.00" position="-6.17,-5.25" type="10" value="1.14" speed="3.07"/>
        <PET time="270.89" position="-6.18,-5.25" type="17" value="1.42" speed="8.30"/>
    </conflict>
    <conflict begin="260.90" end="278.40" ego="av62" foe="bg_r_W_in_E_out.7">
        <minTTC time="270.60" position="-0.46,-4.31" type="11" value="2.94" speed="3.54"/>
        <maxDRAC time="270.40" position="-0.46,-4.31" type="11" value="0.39" speed="3.47"/>
        <PET time="272.81" position="-0.46,-4.31" type="17" value="0.12" speed="8.26"/>
    </conflict>
    <conflict begin="268.40" end="290.90" ego="av78" foe="bg_r_E_in_S_out.7">
        <minTTC time="282.20" position="6.27,1.12" type="10" value="2.33" speed="7.03"/>
        <maxDRAC time="282.30" position="5.25,-0.18" type="11" value="1.91" speed="6.48"/>
        <PET time="285.16" position="5.25,-0.18" type="17" value="0.45" speed="5.52"/>
    </conflict>
    <conflict begin="259.80" end="279.30" ego="av72" foe="bg_r_W_in_N_out.7">
        <minTTC time="261.00" position="-0.83,2.17" type="10" value="6.39" speed="8.10"/>
        <maxDRAC time="261.10" position="-0.73,4.82" type="11" value="1.27" speed="7.68"/>
        <PET time="274.39" position="-0.73,4.82" type="17" value="0.41" speed="8.30"/>
    </conflict>
    <conflict begin="259.30" end="290.90" ego="bg_r_N_in_E_out.7" foe="bg_r_E_in_S_out.7">
        <minTTC time="279.70" position="2.19,0.81" type="11" value="2.87" speed="3.11"/>
        <maxDRAC time="279.80" position="4.82,0.73" type="10" value="1.09" speed="3.37"/>
        <PET time="283.81" position="4.82,0.73" type="17" value="1.44" speed="13.48"/>
    </conflict>
    <conflict begin="259.30" end="287.70" ego="bg_r_E_in_S_out.7" foe="bg_r_N_in_E_out.7">
        <minTTC time="279.70" position="2.19,0.81" type="10" value="2.87" speed="4.74"/>
        <maxDRAC time="279.80" position="4.82,0.73" type="11" value="1.09" speed="4.29"/>
        <PET time="283.81" position="4.82,0.73" type="17" value="1.44" speed="7.43"/>
    </conflict>
    <conflict begin="268.40" end="290.90" ego="bg_r_E_in_S_out.7" foe="av78">
        <minTTC time="282.20" position="6.27,1.12" type="11" value="2.33" speed="1.66"/>
        <maxDRAC time="282.30" position="5.25,-0.18" type="10" value="1.91" speed="1.87"/>
        <PET time="285.16" position="5.25,-0.18" type="17" value="0.45" speed="11.87"/>
    </conflict>
    <conflict begin="295.50" end="308.20" ego="bg_r_E_in_W_out.8" foe="bg_r_N_in_S_out.8">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="295.50" position="-5.25,2.65" type="10" value="3.16" speed="13.05"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="294.10" end="305.10" ego="bg_r_E_in_S_out.8" foe="av82">
        <minTTC time="295.90" position="2.19,0.81" type="10" value="1.37" speed="13.94"/>
        <maxDRAC time="295.80" position="4.85,0.73" type="11" value="2.84" speed="14.01"/>
        <PET time="301.55" position="4.85,0.73" type="17" value="1.86" speed="7.16"/>
    </conflict>
    <conflict begin="294.10" end="308.60" ego="av82" foe="bg_r_E_in_S_out.8">
        <minTTC time="295.90" position="2.19,0.81" type="11" value="1.37" speed="7.66"/>
        <maxDRAC time="295.80" position="4.85,0.73" type="10" value="2.84" speed="8.08"/>
        <PET time="301.55" position="4.85,0.73" type="17" value="1.86" speed="8.30"/>
    </conflict>
    <conflict begin="295.80" end="311.50" ego="bg_r_W_in_E_out.8" foe="bg_r_S_in_N_out.8">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="296.80" position="1.75,-6.15" type="10" value="3.21" speed="10.83"/>
        <PET time="307.15" position="0.85,-5.25" type="17" value="1.94" speed="8.82"/>
    </conflict>
    <conflict begin="294.60" end="312.40" ego="bg_r_N_in_S_out.8" foe="av83">
        <minTTC time="300.30" position="-6.24,-1.11" type="10" value="3.88" speed="3.59"/>
        <maxDRAC time="295.40" position="-5.25,0.21" type="11" value="2.87" speed="14.55"/>
        <PET time="304.14" position="-6.24,-1.11" type="17" value="1.43" speed="14.52"/>
    </conflict>
    <conflict begin="295.50" end="311.10" ego="bg_r_N_in_S_out.8" foe="bg_r_E_in_W_out.8">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="295.50" position="-5.25,2.65" type="11" value="3.16" speed="14.10"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="295.80" end="311.50" ego="bg_r_S_in_N_out.8" foe="bg_r_W_in_E_out.8">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="296.80" position="1.75,-6.15" type="11" value="3.21" speed="12.80"/>
        <PET time="307.15" position="0.85,-5.25" type="17" value="1.94" speed="12.51"/>
    </conflict>
    <conflict begin="294.60" end="308.20" ego="av83" foe="bg_r_N_in_S_out.8">
        <minTTC time="300.30" position="-6.24,-1.11" type="11" value="3.88" speed="3.15"/>
        <maxDRAC time="295.40" position="-5.25,0.21" type="10" value="2.87" speed="8.30"/>
        <PET time="304.14" position="-6.24,-1.11" type="17" value="1.43" speed="5.37"/>
    </conflict>
    <conflict begin="299.80" end="317.60" ego="bg_r_W_in_E_out.8" foe="av86">
        <minTTC time="306.30" position="5.25,-6.15" type="10" value="2.77" speed="5.12"/>
        <maxDRAC time="299.80" position="4.32,-5.25" type="11" value="1.42" speed="8.32"/>
        <PET time="309.28" position="5.25,-6.15" type="17" value="0.88" speed="10.81"/>
    </conflict>
    <conflict begin="299.80" end="317.60" ego="bg_r_N_in_E_out.8" foe="av86">
        <minTTC time="308.60" position="5.25,-1.87" type="10" value="2.29" speed="5.12"/>
        <maxDRAC time="308.00" position="5.25,-1.87" type="10" value="0.48" speed="3.80"/>
        <PET time="310.62" position="5.25,-1.87" type="17" value="0.13" speed="11.03"/>
    </conflict>
    <conflict begin="297.00" end="323.90" ego="bg_r_W_in_N_out.8" foe="bg_r_S_in_W_out.8">
        <minTTC time="304.80" position="-2.19,-0.81" type="10" value="3.17" speed="3.17"/>
        <maxDRAC time="297.00" position="-2.19,-0.81" type="10" value="1.60" speed="8.50"/>
        <PET time="319.95" position="-4.82,-0.73" type="17" value="1.40" speed="7.06"/>
    </conflict>
    <conflict begin="302.80" end="321.20" ego="bg_r_E_in_W_out.8" foe="av87">
        <minTTC time="314.50" position="5.25,0.85" type="12" value="0.36" speed="5.71"/>
        <maxDRAC time="314.50" position="5.25,0.85" type="12" value="1.63" speed="5.71"/>
        <PET time="315.04" position="5.25,0.85" type="17" value="0.18" speed="9.42"/>
    </conflict>
    <conflict begin="297.00" end="327.10" ego="bg_r_S_in_W_out.8" foe="bg_r_W_in_N_out.8">
        <minTTC time="304.80" position="-2.19,-0.81" type="11" value="3.17" speed="4.16"/>
        <maxDRAC time="297.00" position="-2.19,-0.81" type="11" value="1.60" speed="12.13"/>
        <PET time="319.95" position="-4.82,-0.73" type="17" value="1.40" speed="13.17"/>
    </conflict>
    <conflict begin="300.30" end="327.10" ego="av85" foe="bg_r_W_in_N_out.8">
        <minTTC time="319.70" position="-2.19,-0.81" type="11" value="1.74" speed="4.80"/>
        <maxDRAC time="319.00" position="-2.19,-0.81" type="11" value="0.87" speed="4.73"/>
        <PET time="321.28" position="-2.19,-0.81" type="17" value="0.19" speed="4.91"/>
    </conflict>
    <conflict begin="300.30" end="328.30" ego="bg_r_W_in_N_out.8" foe="av85">
        <minTTC time="319.70" position="-2.19,-0.81" type="10" value="1.74" speed="4.20"/>
        <maxDRAC time="319.00" position="-2.19,-0.81" type="10" value="0.87" speed="2.76"/>
        <PET time="321.28" position="-2.19,-0.81" type="17" value="0.19" speed="9.95"/>
    </conflict>
    <conflict begin="299.80" end="315.50" ego="av86" foe="bg_r_N_in_E_out.8">
        <minTTC time="308.60" position="5.25,-1.87" type="11" value="2.29" speed="2.62"/>
        <maxDRAC time="308.00" position="5.25,-1.87" type="11" value="0.48" speed="2.81"/>
        <PET time="310.62" position="5.25,-1.87" type="17" value="0.13" speed="7.04"/>
    </conflict>
    <conflict begin="299.80" end="313.40" ego="av86" foe="bg_r_W_in_E_out.8">
        <minTTC time="306.30" position="5.25,-6.15" type="11" value="2.77" speed="2.98"/>
        <maxDRAC time="299.80" position="4.32,-5.25" type="10" value="1.42" speed="8.30"/>
        <PET time="309.28" position="5.25,-6.15" type="17" value="0.88" speed="5.91"/>
    </conflict>
    <conflict begin="302.80" end="321.20" ego="av87" foe="bg_r_E_in_W_out.8">
        <minTTC time="314.50" position="5.25,0.85" type="13" value="0.36" speed="6.68"/>
        <maxDRAC time="314.50" position="5.25,0.85" type="13" value="1.63" speed="6.68"/>
        <PET time="315.04" position="5.25,0.85" type="17" value="0.18" speed="6.31"/>
    </conflict>
    <conflict begin="329.80" end="340.00" ego="bg_r_E_in_S_out.9" foe="bg_r_S_in_N_out.9">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="330.40" position="3.65,0.10" type="11" value="3.59" speed="16.09"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="331.00" end="340.00" ego="bg_r_E_in_S_out.9" foe="bg_r_N_in_E_out.9">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="331.10" position="4.82,0.73" type="11" value="3.12" speed="13.01"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="331.00" end="340.00" ego="bg_r_N_in_E_out.9" foe="bg_r_E_in_S_out.9">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="331.10" position="4.82,0.73" type="10" value="3.12" speed="12.14"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="331.00" end="340.00" ego="bg_r_N_in_E_out.9" foe="bg_r_S_in_N_out.9">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="331.80" position="1.75,-1.10" type="10" value="3.13" speed="12.03"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="330.40" end="340.00" ego="bg_r_N_in_S_out.9" foe="bg_r_W_in_E_out.9">
        <minTTC time="331.10" position="-5.25,-4.35" type="11" value="4.14" speed="13.24"/>
        <maxDRAC time="331.20" position="-6.15,-5.25" type="10" value="3.69" speed="13.24"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="330.40" end="340.00" ego="bg_r_N_in_S_out.9" foe="bg_r_W_in_N_out.9">
        <minTTC time="332.00" position="-5.25,0.18" type="11" value="2.90" speed="13.23"/>
        <maxDRAC time="332.10" position="-6.24,-1.11" type="10" value="3.66" speed="13.22"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="329.80" end="340.00" ego="bg_r_S_in_N_out.9" foe="bg_r_E_in_S_out.9">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="330.40" position="3.65,0.10" type="10" value="3.59" speed="14.47"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="331.00" end="340.00" ego="bg_r_S_in_N_out.9" foe="bg_r_N_in_E_out.9">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="331.80" position="1.75,-1.10" type="11" value="3.13" speed="13.93"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="331.20" end="340.00" ego="bg_r_S_in_W_out.9" foe="bg_r_W_in_E_out.9">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="331.30" position="-0.18,-5.25" type="10" value="3.05" speed="13.79"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="330.40" end="340.00" ego="bg_r_W_in_E_out.9" foe="bg_r_N_in_S_out.9">
        <minTTC time="331.10" position="-5.25,-4.35" type="10" value="4.14" speed="14.89"/>
        <maxDRAC time="331.20" position="-6.15,-5.25" type="11" value="3.69" speed="14.44"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="331.20" end="340.00" ego="bg_r_W_in_E_out.9" foe="bg_r_S_in_W_out.9">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="331.30" position="-0.18,-5.25" type="11" value="3.05" speed="14.00"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="330.40" end="340.00" ego="bg_r_W_in_N_out.9" foe="bg_r_N_in_S_out.9">
        <minTTC time="332.00" position="-5.25,0.18" type="10" value="2.90" speed="13.85"/>
        <maxDRAC time="332.10" position="-6.24,-1.11" type="11" value="3.66" speed="13.44"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
</SSMLog>
