<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-20T01:02:27.384568+00:00 by Eclipse SUMO libsumo 1.28.0
<libsumoConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/libsumoConfiguration.xsd">

    <input>
        <net-file value="/work/main/networks/intersection.net.xml"/>
        <route-files value="/work/main/routes/intersection.rou.xml,/tmp/mach3-sumo-fae6v55q/intersection.background.rou.xml"/>
    </input>

    <output>
        <queue-output value="/work/main/evaluation/compare/intersection/mach3/sumo/seed0.queue.xml"/>
        <queue-output.aggregation value="60"/>
        <queue-output.percentile value="95"/>
        <tripinfo-output value="/work/main/evaluation/compare/intersection/mach3/sumo/seed0.tripinfo.xml"/>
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
        <device.ssm.file value="/work/main/evaluation/compare/intersection/mach3/sumo/seed0.ssm.xml"/>
    </ssm_device>

    <random_number>
        <seed value="0"/>
    </random_number>

</libsumoConfiguration>
-->

<SSMLog>
    <conflict begin="5.80" end="19.40" ego="bg_r_E_in_S_out.0" foe="bg_r_W_in_E_out.0">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="5.80" position="-1.87,-5.25" type="10" value="3.56" speed="14.55"/>
        <PET time="15.24" position="-0.46,-4.31" type="17" value="1.59" speed="8.86"/>
    </conflict>
    <conflict begin="6.00" end="19.80" ego="bg_r_N_in_E_out.0" foe="bg_r_W_in_N_out.0">
        <minTTC time="6.20" position="-0.73,4.82" type="11" value="3.78" speed="14.06"/>
        <maxDRAC time="7.00" position="-0.81,2.19" type="10" value="3.08" speed="13.98"/>
        <PET time="15.87" position="-0.73,4.82" type="17" value="1.39" speed="7.16"/>
    </conflict>
    <conflict begin="6.00" end="21.10" ego="bg_r_E_in_S_out.0" foe="bg_r_N_in_E_out.0">
        <minTTC time="7.70" position="2.19,0.81" type="10" value="2.64" speed="14.30"/>
        <maxDRAC time="7.90" position="4.82,0.73" type="11" value="3.28" speed="13.41"/>
        <PET time="16.72" position="2.19,0.81" type="17" value="1.57" speed="11.70"/>
    </conflict>
    <conflict begin="6.00" end="21.10" ego="bg_r_N_in_E_out.0" foe="bg_r_E_in_S_out.0">
        <minTTC time="7.70" position="2.19,0.81" type="11" value="2.64" speed="14.06"/>
        <maxDRAC time="7.90" position="4.82,0.73" type="10" value="3.28" speed="14.05"/>
        <PET time="16.72" position="2.19,0.81" type="17" value="1.57" speed="8.55"/>
    </conflict>
    <conflict begin="5.80" end="21.10" ego="bg_r_W_in_E_out.0" foe="bg_r_E_in_S_out.0">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="5.80" position="-1.87,-5.25" type="11" value="3.56" speed="17.15"/>
        <PET time="15.24" position="-0.46,-4.31" type="17" value="1.59" speed="12.46"/>
    </conflict>
    <conflict begin="6.00" end="23.00" ego="bg_r_W_in_N_out.0" foe="bg_r_N_in_E_out.0">
        <minTTC time="6.20" position="-0.73,4.82" type="10" value="3.78" speed="15.55"/>
        <maxDRAC time="7.00" position="-0.81,2.19" type="11" value="3.08" speed="15.12"/>
        <PET time="15.87" position="-0.73,4.82" type="17" value="1.39" speed="13.45"/>
    </conflict>
    <conflict begin="8.00" end="23.30" ego="bg_r_W_in_E_out.0" foe="bg_r_S_in_N_out.0">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="11.70" position="1.75,-6.15" type="10" value="3.11" speed="3.90"/>
        <PET time="17.93" position="1.75,-6.15" type="17" value="3.94" speed="17.54"/>
    </conflict>
    <conflict begin="6.90" end="22.00" ego="bg_r_W_in_N_out.0" foe="bg_r_N_in_S_out.0">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="7.00" position="-6.24,-1.11" type="11" value="3.53" speed="15.12"/>
        <PET time="15.50" position="-5.25,0.18" type="17" value="1.88" speed="12.46"/>
    </conflict>
    <conflict begin="6.90" end="19.80" ego="bg_r_N_in_S_out.0" foe="bg_r_W_in_N_out.0">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="7.00" position="-6.24,-1.11" type="10" value="3.53" speed="12.17"/>
        <PET time="15.50" position="-5.25,0.18" type="17" value="1.88" speed="8.45"/>
    </conflict>
    <conflict begin="8.00" end="28.70" ego="bg_r_S_in_N_out.0" foe="bg_r_E_in_W_out.0">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="11.70" position="1.75,4.35" type="11" value="1.70" speed="9.90"/>
        <PET time="21.77" position="2.65,5.25" type="17" value="1.23" speed="10.60"/>
    </conflict>
    <conflict begin="8.00" end="19.40" ego="bg_r_S_in_N_out.0" foe="bg_r_W_in_E_out.0">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="11.70" position="1.75,-6.15" type="11" value="3.11" speed="9.90"/>
        <PET time="17.93" position="1.75,-6.15" type="17" value="3.94" speed="6.61"/>
    </conflict>
    <conflict begin="8.00" end="25.60" ego="bg_r_E_in_W_out.0" foe="bg_r_S_in_N_out.0">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="11.70" position="1.75,4.35" type="10" value="1.70" speed="3.21"/>
        <PET time="21.77" position="2.65,5.25" type="17" value="1.23" speed="7.74"/>
    </conflict>
    <conflict begin="26.20" end="59.60" ego="av11" foe="av2">
        <minTTC time="38.00" position="-4.28,0.45" type="10" value="2.05" speed="2.18"/>
        <maxDRAC time="30.60" position="-5.25,1.90" type="11" value="0.91" speed="6.69"/>
        <PET time="52.97" position="-4.28,0.45" type="17" value="0.46" speed="7.33"/>
    </conflict>
    <conflict begin="26.20" end="59.00" ego="av2" foe="av11">
        <minTTC time="38.00" position="-4.28,0.45" type="11" value="2.05" speed="1.09"/>
        <maxDRAC time="30.60" position="-5.25,1.90" type="10" value="0.91" speed="2.05"/>
        <PET time="52.97" position="-4.28,0.45" type="17" value="0.46" speed="6.55"/>
    </conflict>
    <conflict begin="42.50" end="66.20" ego="av2" foe="bg_r_W_in_E_out.1">
        <minTTC time="45.60" position="-3.62,-1.75" type="12" value="1.96" speed="0.00"/>
        <maxDRAC time="45.60" position="-3.62,-1.75" type="12" value="3.11" speed="0.00"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="42.90" end="59.60" ego="bg_r_W_in_E_out.1" foe="av2">
        <minTTC time="45.60" position="-3.62,-1.75" type="13" value="1.96" speed="12.18"/>
        <maxDRAC time="45.60" position="-3.62,-1.75" type="13" value="3.11" speed="12.18"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="41.90" end="93.00" ego="bg_r_N_in_S_out.1" foe="av6">
        <minTTC time="87.00" position="-5.25,1.90" type="13" value="9.50" speed="0.82"/>
        <maxDRAC time="42.10" position="-5.25,1.90" type="11" value="0.67" speed="11.33"/>
        <PET time="89.38" position="-5.25,1.90" type="17" value="1.46" speed="7.77"/>
    </conflict>
    <conflict begin="41.90" end="96.10" ego="av6" foe="bg_r_N_in_S_out.1">
        <minTTC time="87.00" position="-5.25,1.90" type="12" value="9.50" speed="3.57"/>
        <maxDRAC time="42.10" position="-5.25,1.90" type="10" value="0.67" speed="1.12"/>
        <PET time="89.38" position="-5.25,1.90" type="17" value="1.46" speed="8.30"/>
    </conflict>
    <conflict begin="78.20" end="96.10" ego="bg_r_W_in_E_out.2" foe="bg_r_N_in_S_out.1">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="81.80" position="-6.15,-5.25" type="11" value="0.04" speed="7.11"/>
        <PET time="92.52" position="-6.15,-5.25" type="17" value="1.41" speed="6.69"/>
    </conflict>
    <conflict begin="78.20" end="100.10" ego="bg_r_N_in_S_out.1" foe="bg_r_W_in_E_out.2">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="81.80" position="-6.15,-5.25" type="10" value="0.04" speed="0.07"/>
        <PET time="92.52" position="-6.15,-5.25" type="17" value="1.41" speed="14.48"/>
    </conflict>
    <conflict begin="82.20" end="108.90" ego="bg_r_S_in_N_out.2" foe="bg_r_N_in_E_out.2">
        <minTTC time="95.10" position="4.31,-0.46" type="10" value="751.81" speed="0.03"/>
        <maxDRAC time="87.70" position="5.25,-1.87" type="11" value="0.04" speed="1.44"/>
        <PET time="105.19" position="5.25,-1.87" type="17" value="1.33" speed="7.72"/>
    </conflict>
    <conflict begin="81.60" end="114.30" ego="bg_r_E_in_W_out.2" foe="bg_r_N_in_S_out.2">
        <minTTC time="102.30" position="-0.85,5.25" type="11" value="3.85" speed="2.59"/>
        <maxDRAC time="81.60" position="-1.75,2.65" type="10" value="1.18" speed="6.82"/>
        <PET time="106.73" position="-1.75,6.15" type="17" value="1.44" speed="13.47"/>
    </conflict>
    <conflict begin="82.20" end="112.00" ego="bg_r_N_in_E_out.2" foe="bg_r_S_in_N_out.2">
        <minTTC time="95.10" position="4.31,-0.46" type="11" value="751.81" speed="0.02"/>
        <maxDRAC time="87.70" position="5.25,-1.87" type="10" value="0.04" speed="0.58"/>
        <PET time="105.19" position="5.25,-1.87" type="17" value="1.33" speed="12.73"/>
    </conflict>
    <conflict begin="81.60" end="110.70" ego="bg_r_N_in_S_out.2" foe="bg_r_E_in_W_out.2">
        <minTTC time="102.30" position="-0.85,5.25" type="10" value="3.85" speed="4.03"/>
        <maxDRAC time="81.60" position="-1.75,2.65" type="11" value="1.18" speed="11.17"/>
        <PET time="106.73" position="-1.75,6.15" type="17" value="1.44" speed="6.51"/>
    </conflict>
    <conflict begin="113.20" end="123.10" ego="bg_r_W_in_E_out.3" foe="av25">
        <minTTC time="114.50" position="-5.25,-4.35" type="10" value="3.20" speed="15.99"/>
        <maxDRAC time="114.60" position="-6.18,-5.25" type="11" value="3.46" speed="15.54"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="78.80" end="123.10" ego="av18" foe="av25">
        <minTTC time="113.20" position="-5.25,0.21" type="10" value="2.25" speed="1.36"/>
        <maxDRAC time="113.10" position="-5.25,0.21" type="10" value="0.53" speed="1.42"/>
        <PET time="118.24" position="-6.27,-1.12" type="17" value="1.04" speed="4.50"/>
    </conflict>
    <conflict begin="78.80" end="127.30" ego="av25" foe="av18">
        <minTTC time="113.20" position="-5.25,0.21" type="11" value="2.25" speed="2.35"/>
        <maxDRAC time="113.10" position="-5.25,0.21" type="11" value="0.53" speed="2.43"/>
        <PET time="118.24" position="-6.27,-1.12" type="17" value="1.04" speed="8.30"/>
    </conflict>
    <conflict begin="112.90" end="129.80" ego="av25" foe="bg_r_W_in_E_out.3">
        <minTTC time="114.50" position="-5.25,-4.35" type="11" value="3.20" speed="2.17"/>
        <maxDRAC time="114.60" position="-6.18,-5.25" type="10" value="3.46" speed="2.18"/>
        <PET time="125.81" position="-6.18,-5.25" type="17" value="7.84" speed="8.30"/>
    </conflict>
    <conflict begin="114.90" end="133.50" ego="bg_r_E_in_S_out.3" foe="bg_r_W_in_E_out.3">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="114.90" position="-1.87,-5.25" type="10" value="3.06" speed="12.15"/>
        <PET time="129.41" position="-0.46,-4.31" type="17" value="1.71" speed="8.31"/>
    </conflict>
    <conflict begin="114.60" end="137.00" ego="bg_r_W_in_E_out.3" foe="bg_r_S_in_N_out.3">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="114.60" position="0.85,-5.25" type="11" value="3.18" speed="15.54"/>
        <PET time="135.11" position="1.75,-6.15" type="17" value="7.07" speed="16.32"/>
    </conflict>
    <conflict begin="114.90" end="135.40" ego="bg_r_W_in_E_out.3" foe="bg_r_E_in_S_out.3">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="114.90" position="-1.87,-5.25" type="11" value="3.06" speed="14.19"/>
        <PET time="129.41" position="-0.46,-4.31" type="17" value="1.71" speed="12.55"/>
    </conflict>
    <conflict begin="114.90" end="138.70" ego="bg_r_E_in_S_out.3" foe="bg_r_S_in_W_out.2">
        <minTTC time="122.40" position="0.81,-2.19" type="11" value="22979.75" speed="0.00"/>
        <maxDRAC time="118.00" position="0.81,-2.19" type="11" value="0.57" speed="10.77"/>
        <PET time="131.47" position="0.73,-4.82" type="17" value="1.48" speed="12.13"/>
    </conflict>
    <conflict begin="115.30" end="135.40" ego="bg_r_N_in_E_out.3" foe="bg_r_E_in_S_out.3">
        <minTTC time="116.10" position="2.19,0.81" type="11" value="4.39" speed="11.65"/>
        <maxDRAC time="117.80" position="4.82,0.73" type="10" value="3.18" speed="11.63"/>
        <PET time="132.97" position="2.19,0.81" type="17" value="3.65" speed="8.04"/>
    </conflict>
    <conflict begin="115.30" end="136.00" ego="bg_r_N_in_E_out.3" foe="bg_r_W_in_N_out.2">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="119.00" position="-0.73,4.82" type="11" value="1.09" speed="8.39"/>
        <PET time="132.09" position="-0.73,4.82" type="17" value="1.41" speed="7.12"/>
    </conflict>
    <conflict begin="115.30" end="139.30" ego="bg_r_W_in_N_out.2" foe="bg_r_N_in_E_out.3">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="119.00" position="-0.73,4.82" type="10" value="1.09" speed="1.49"/>
        <PET time="132.09" position="-0.73,4.82" type="17" value="1.41" speed="13.33"/>
    </conflict>
    <conflict begin="115.30" end="135.40" ego="bg_r_E_in_S_out.3" foe="bg_r_N_in_E_out.3">
        <minTTC time="116.10" position="2.19,0.81" type="10" value="4.39" speed="12.13"/>
        <maxDRAC time="117.80" position="4.82,0.73" type="11" value="3.18" speed="11.62"/>
        <PET time="132.97" position="2.19,0.81" type="17" value="3.65" speed="12.19"/>
    </conflict>
    <conflict begin="116.70" end="141.00" ego="bg_r_N_in_S_out.3" foe="bg_r_E_in_W_out.3">
        <minTTC time="116.70" position="-0.85,5.25" type="10" value="4.05" speed="10.73"/>
        <maxDRAC time="116.90" position="-0.85,5.25" type="10" value="1.35" speed="10.76"/>
        <PET time="137.09" position="-1.75,6.15" type="17" value="1.48" speed="6.53"/>
    </conflict>
    <conflict begin="114.90" end="135.40" ego="bg_r_S_in_W_out.2" foe="bg_r_E_in_S_out.3">
        <minTTC time="122.40" position="0.81,-2.19" type="10" value="22979.75" speed="1.18"/>
        <maxDRAC time="118.00" position="0.81,-2.19" type="10" value="0.57" speed="0.52"/>
        <PET time="131.47" position="0.73,-4.82" type="17" value="1.48" speed="7.09"/>
    </conflict>
    <conflict begin="114.60" end="133.50" ego="bg_r_S_in_N_out.3" foe="bg_r_W_in_E_out.3">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="114.60" position="0.85,-5.25" type="10" value="3.18" speed="12.83"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="116.70" end="144.80" ego="bg_r_E_in_W_out.3" foe="bg_r_N_in_S_out.3">
        <minTTC time="116.70" position="-0.85,5.25" type="11" value="4.05" speed="11.00"/>
        <maxDRAC time="116.90" position="-0.85,5.25" type="11" value="1.35" speed="10.92"/>
        <PET time="137.09" position="-1.75,6.15" type="17" value="1.48" speed="9.61"/>
    </conflict>
    <conflict begin="150.80" end="167.40" ego="av42" foe="bg_r_E_in_S_out.4">
        <minTTC time="153.40" position="6.27,1.12" type="12" value="1.73" speed="2.75"/>
        <maxDRAC time="153.40" position="6.27,1.12" type="12" value="3.57" speed="2.75"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="149.50" end="163.40" ego="bg_r_N_in_E_out.4" foe="av41">
        <minTTC time="150.90" position="-1.12,6.27" type="11" value="2.12" speed="15.41"/>
        <maxDRAC time="151.40" position="-1.12,6.27" type="13" value="3.74" speed="13.77"/>
        <PET time="159.82" position="-1.12,6.27" type="17" value="2.45" speed="6.88"/>
    </conflict>
    <conflict begin="150.80" end="171.40" ego="bg_r_N_in_E_out.4" foe="bg_r_E_in_S_out.4">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="151.20" position="2.19,0.81" type="11" value="3.10" speed="14.67"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="149.20" end="163.40" ego="av41" foe="bg_r_N_in_E_out.4">
        <minTTC time="150.90" position="-1.12,6.27" type="10" value="2.12" speed="3.25"/>
        <maxDRAC time="151.40" position="-1.12,6.27" type="12" value="3.74" speed="3.57"/>
        <PET time="159.82" position="-1.12,6.27" type="17" value="2.45" speed="8.25"/>
    </conflict>
    <conflict begin="150.80" end="161.80" ego="bg_r_E_in_S_out.4" foe="av42">
        <minTTC time="153.40" position="6.27,1.12" type="13" value="1.73" speed="12.33"/>
        <maxDRAC time="153.40" position="6.27,1.12" type="13" value="3.57" speed="12.33"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="150.80" end="167.20" ego="bg_r_E_in_S_out.4" foe="bg_r_N_in_E_out.4">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="151.20" position="2.19,0.81" type="10" value="3.10" speed="12.50"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="120.50" end="240.60" ego="bg_r_S_in_W_out.3" foe="bg_r_W_in_N_out.3">
        <minTTC time="131.30" position="-4.82,-0.73" type="10" value="16.50" speed="1.84"/>
        <maxDRAC time="136.00" position="-2.19,-0.81" type="11" value="0.35" speed="4.00"/>
        <PET time="235.76" position="-2.19,-0.81" type="17" value="1.42" speed="5.71"/>
    </conflict>
    <conflict begin="120.50" end="243.00" ego="bg_r_W_in_N_out.3" foe="bg_r_S_in_W_out.3">
        <minTTC time="131.30" position="-4.82,-0.73" type="11" value="16.50" speed="1.18"/>
        <maxDRAC time="136.00" position="-2.19,-0.81" type="10" value="0.35" speed="1.17"/>
        <PET time="235.76" position="-2.19,-0.81" type="17" value="1.42" speed="11.62"/>
    </conflict>
    <conflict begin="186.60" end="272.90" ego="bg_r_E_in_S_out.5" foe="bg_r_W_in_E_out.4">
        <minTTC time="231.20" position="-0.46,-4.31" type="11" value="354.48" speed="0.06"/>
        <maxDRAC time="231.10" position="-1.87,-5.25" type="10" value="0.01" speed="0.06"/>
        <PET time="265.34" position="-1.87,-5.25" type="17" value="1.31" speed="12.77"/>
    </conflict>
    <conflict begin="186.20" end="269.10" ego="bg_r_W_in_E_out.4" foe="bg_r_E_in_S_out.5">
        <minTTC time="231.20" position="-0.46,-4.31" type="10" value="354.48" speed="1.37"/>
        <maxDRAC time="231.10" position="-1.87,-5.25" type="11" value="0.01" speed="1.39"/>
        <PET time="265.34" position="-1.87,-5.25" type="17" value="1.31" speed="5.74"/>
    </conflict>
    <conflict begin="222.50" end="289.40" ego="bg_r_N_in_S_out.6" foe="bg_r_E_in_W_out.5">
        <minTTC time="236.70" position="-0.85,1.75" type="10" value="2597.40" speed="0.02"/>
        <maxDRAC time="251.60" position="-5.25,2.65" type="11" value="0.03" speed="5.30"/>
        <PET time="285.57" position="-5.25,2.65" type="17" value="1.24" speed="7.65"/>
    </conflict>
    <conflict begin="222.50" end="292.50" ego="bg_r_E_in_W_out.5" foe="bg_r_N_in_S_out.6">
        <minTTC time="236.70" position="-0.85,1.75" type="11" value="2597.40" speed="0.01"/>
        <maxDRAC time="251.60" position="-5.25,2.65" type="10" value="0.03" speed="0.08"/>
        <PET time="285.57" position="-5.25,2.65" type="17" value="1.24" speed="13.32"/>
    </conflict>
    <conflict begin="254.70" end="302.20" ego="av78" foe="av76">
        <minTTC time="291.70" position="-5.25,6.17" type="12" value="1.31" speed="3.91"/>
        <maxDRAC time="288.70" position="-4.32,5.25" type="11" value="0.52" speed="2.97"/>
        <PET time="293.79" position="-5.25,6.17" type="17" value="1.12" speed="8.30"/>
    </conflict>
    <conflict begin="254.70" end="297.80" ego="av76" foe="av78">
        <minTTC time="291.70" position="-5.25,6.17" type="13" value="1.31" speed="1.16"/>
        <maxDRAC time="288.70" position="-4.32,5.25" type="10" value="0.52" speed="1.89"/>
        <PET time="293.79" position="-5.25,6.17" type="17" value="1.12" speed="4.86"/>
    </conflict>
    <conflict begin="235.10" end="316.50" ego="bg_r_N_in_S_out.5" foe="bg_r_W_in_E_out.6">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="282.90" position="-2.65,-1.75" type="10" value="0.10" speed="0.57"/>
        <PET time="309.60" position="-2.65,-1.75" type="17" value="1.31" speed="12.74"/>
    </conflict>
    <conflict begin="235.10" end="313.70" ego="bg_r_W_in_E_out.6" foe="bg_r_N_in_S_out.5">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="282.90" position="-2.65,-1.75" type="11" value="0.10" speed="2.61"/>
        <PET time="309.60" position="-2.65,-1.75" type="17" value="1.31" speed="7.68"/>
    </conflict>
    <conflict begin="304.40" end="338.90" ego="bg_r_W_in_N_out.6" foe="bg_r_E_in_W_out.8">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="309.90" position="0.46,4.31" type="11" value="0.08" speed="3.34"/>
        <PET time="332.17" position="1.87,5.25" type="17" value="1.37" speed="13.80"/>
    </conflict>
    <conflict begin="299.60" end="343.70" ego="bg_r_E_in_W_out.8" foe="av89">
        <minTTC time="332.10" position="-5.25,6.15" type="10" value="2.35" speed="5.62"/>
        <maxDRAC time="330.90" position="-5.25,6.15" type="10" value="0.39" speed="3.28"/>
        <PET time="335.23" position="-5.25,6.15" type="17" value="1.32" speed="12.09"/>
    </conflict>
    <conflict begin="304.40" end="335.90" ego="bg_r_E_in_W_out.8" foe="bg_r_W_in_N_out.6">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="309.90" position="0.46,4.31" type="10" value="0.08" speed="0.64"/>
        <PET time="332.17" position="1.87,5.25" type="17" value="1.37" speed="7.77"/>
    </conflict>
    <conflict begin="299.60" end="338.90" ego="av89" foe="bg_r_E_in_W_out.8">
        <minTTC time="332.10" position="-5.25,6.15" type="11" value="2.35" speed="3.40"/>
        <maxDRAC time="330.90" position="-5.25,6.15" type="11" value="0.39" speed="3.17"/>
        <PET time="335.23" position="-5.25,6.15" type="17" value="1.32" speed="5.06"/>
    </conflict>
    <conflict begin="331.70" end="367.30" ego="bg_r_E_in_W_out.9" foe="bg_r_N_in_E_out.8">
        <minTTC time="337.20" position="0.18,5.25" type="11" value="23.92" speed="1.72"/>
        <maxDRAC time="331.70" position="0.18,5.25" type="11" value="0.32" speed="6.45"/>
        <PET time="363.27" position="-1.11,6.24" type="17" value="1.49" speed="13.64"/>
    </conflict>
    <conflict begin="331.70" end="367.30" ego="bg_r_N_in_E_out.8" foe="bg_r_E_in_W_out.9">
        <minTTC time="337.20" position="0.18,5.25" type="10" value="23.92" speed="1.01"/>
        <maxDRAC time="331.70" position="0.18,5.25" type="10" value="0.32" speed="1.09"/>
        <PET time="363.27" position="-1.11,6.24" type="17" value="1.49" speed="6.50"/>
    </conflict>
    <conflict begin="322.80" end="382.40" ego="bg_r_W_in_E_out.8" foe="bg_r_N_in_S_out.8">
        <minTTC time="354.40" position="-1.75,-4.35" type="10" value="22.20" speed="1.73"/>
        <maxDRAC time="372.40" position="-2.65,-5.25" type="11" value="0.14" speed="3.99"/>
        <PET time="378.65" position="-2.65,-5.25" type="17" value="1.23" speed="7.49"/>
    </conflict>
    <conflict begin="322.80" end="385.60" ego="bg_r_N_in_S_out.8" foe="bg_r_W_in_E_out.8">
        <minTTC time="354.40" position="-1.75,-4.35" type="11" value="22.20" speed="1.33"/>
        <maxDRAC time="372.40" position="-2.65,-5.25" type="10" value="0.14" speed="0.39"/>
        <PET time="378.65" position="-2.65,-5.25" type="17" value="1.23" speed="13.17"/>
    </conflict>
    <conflict begin="346.90" end="389.50" ego="bg_r_W_in_E_out.8" foe="bg_r_S_in_N_out.9">
        <minTTC time="372.30" position="5.25,-6.15" type="10" value="4.52" speed="4.44"/>
        <maxDRAC time="372.40" position="4.35,-5.25" type="11" value="0.44" speed="3.99"/>
        <PET time="381.93" position="5.25,-6.15" type="17" value="1.41" speed="13.62"/>
    </conflict>
    <conflict begin="346.90" end="385.60" ego="bg_r_S_in_N_out.9" foe="bg_r_W_in_E_out.8">
        <minTTC time="372.30" position="5.25,-6.15" type="11" value="4.52" speed="2.39"/>
        <maxDRAC time="372.40" position="4.35,-5.25" type="10" value="0.44" speed="2.46"/>
        <PET time="381.93" position="5.25,-6.15" type="17" value="1.41" speed="6.67"/>
    </conflict>
    <conflict begin="330.30" end="396.80" ego="bg_r_E_in_S_out.8" foe="bg_r_N_in_E_out.9">
        <minTTC time="375.60" position="2.19,0.81" type="10" value="3.20" speed="3.80"/>
        <maxDRAC time="375.60" position="2.19,0.81" type="10" value="0.45" speed="3.80"/>
        <PET time="393.36" position="4.82,0.73" type="17" value="1.45" speed="6.85"/>
    </conflict>
    <conflict begin="330.30" end="396.80" ego="bg_r_N_in_E_out.9" foe="bg_r_E_in_S_out.8">
        <minTTC time="375.60" position="2.19,0.81" type="11" value="3.20" speed="4.10"/>
        <maxDRAC time="375.60" position="2.19,0.81" type="11" value="0.45" speed="4.10"/>
        <PET time="393.36" position="4.82,0.73" type="17" value="1.45" speed="13.46"/>
    </conflict>
</SSMLog>
