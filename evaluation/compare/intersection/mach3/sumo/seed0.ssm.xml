<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-17T09:42:36.417097+00:00 by Eclipse SUMO libsumo 1.28.0
<libsumoConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/libsumoConfiguration.xsd">

    <input>
        <net-file value="/tmp/wtcmp/networks/intersection.net.xml"/>
        <route-files value="/tmp/wtcmp/routes/intersection.rou.xml,/tmp/mach3-sumo-27zuxwhl/intersection.background.rou.xml"/>
    </input>

    <output>
        <queue-output value="/tmp/wtcmp/evaluation/compare/intersection/mach3/sumo/seed0.queue.xml"/>
        <queue-output.aggregation value="60"/>
        <queue-output.percentile value="95"/>
        <tripinfo-output value="/tmp/wtcmp/evaluation/compare/intersection/mach3/sumo/seed0.tripinfo.xml"/>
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
        <device.ssm.file value="/tmp/wtcmp/evaluation/compare/intersection/mach3/sumo/seed0.ssm.xml"/>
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
    <conflict begin="26.20" end="47.90" ego="av11" foe="av5">
        <minTTC time="36.50" position="-4.32,5.25" type="12" value="0.34" speed="2.51"/>
        <maxDRAC time="35.80" position="-4.32,5.25" type="10" value="2.57" speed="2.45"/>
        <PET time="41.09" position="-4.32,5.25" type="17" value="0.26" speed="6.59"/>
    </conflict>
    <conflict begin="19.00" end="47.90" ego="av1" foe="av5">
        <minTTC time="32.20" position="1.90,5.25" type="12" value="0.60" speed="3.75"/>
        <maxDRAC time="32.20" position="1.90,5.25" type="12" value="3.77" speed="3.75"/>
        <PET time="34.57" position="1.90,5.25" type="17" value="1.21" speed="8.30"/>
    </conflict>
    <conflict begin="19.00" end="38.70" ego="av5" foe="av1">
        <minTTC time="32.20" position="1.90,5.25" type="13" value="0.60" speed="4.53"/>
        <maxDRAC time="32.20" position="1.90,5.25" type="13" value="3.77" speed="4.53"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="26.20" end="48.20" ego="av5" foe="av11">
        <minTTC time="36.50" position="-4.32,5.25" type="13" value="0.34" speed="1.79"/>
        <maxDRAC time="35.80" position="-4.32,5.25" type="11" value="2.57" speed="3.24"/>
        <PET time="41.09" position="-4.32,5.25" type="17" value="0.26" speed="5.83"/>
    </conflict>
    <conflict begin="43.60" end="71.80" ego="bg_r_E_in_W_out.1" foe="bg_r_N_in_S_out.1">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="43.60" position="-5.25,2.65" type="10" value="0.60" speed="13.04"/>
        <PET time="66.76" position="-4.35,5.25" type="17" value="1.29" speed="8.93"/>
    </conflict>
    <conflict begin="42.90" end="70.90" ego="bg_r_W_in_E_out.1" foe="bg_r_N_in_S_out.1">
        <minTTC time="60.90" position="-5.25,-0.85" type="10" value="84.04" speed="1.25"/>
        <maxDRAC time="42.90" position="-5.25,-0.85" type="10" value="0.28" speed="12.24"/>
        <PET time="65.50" position="-5.25,-0.85" type="17" value="1.36" speed="7.21"/>
    </conflict>
    <conflict begin="42.90" end="70.90" ego="bg_r_N_in_S_out.1" foe="bg_r_W_in_E_out.1">
        <minTTC time="60.90" position="-5.25,-0.85" type="11" value="84.04" speed="0.14"/>
        <maxDRAC time="42.90" position="-5.25,-0.85" type="11" value="0.28" speed="9.62"/>
        <PET time="65.50" position="-5.25,-0.85" type="17" value="1.36" speed="8.38"/>
    </conflict>
    <conflict begin="43.60" end="72.60" ego="bg_r_N_in_S_out.1" foe="bg_r_E_in_W_out.1">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="43.60" position="-5.25,2.65" type="11" value="0.60" speed="7.66"/>
        <PET time="66.76" position="-4.35,5.25" type="17" value="1.29" speed="10.62"/>
    </conflict>
    <conflict begin="54.20" end="79.30" ego="av19" foe="av6">
        <minTTC time="72.50" position="1.12,-6.27" type="12" value="0.62" speed="4.01"/>
        <maxDRAC time="72.60" position="1.12,-6.27" type="12" value="2.01" speed="4.21"/>
        <PET time="74.36" position="1.12,-6.27" type="17" value="0.86" speed="8.30"/>
    </conflict>
    <conflict begin="63.10" end="87.50" ego="av22" foe="av21">
        <minTTC time="77.50" position="-5.25,6.17" type="12" value="0.08" speed="3.91"/>
        <maxDRAC time="77.30" position="-5.25,6.17" type="12" value="2.08" speed="3.66"/>
        <PET time="78.69" position="-5.25,6.17" type="17" value="0.41" speed="8.30"/>
    </conflict>
    <conflict begin="55.40" end="89.20" ego="av21" foe="av6">
        <minTTC time="79.10" position="-5.25,1.90" type="11" value="2.76" speed="1.41"/>
        <maxDRAC time="75.40" position="-4.28,0.45" type="10" value="0.61" speed="1.99"/>
        <PET time="82.75" position="-4.28,0.45" type="17" value="1.11" speed="8.30"/>
    </conflict>
    <conflict begin="69.80" end="97.50" ego="av23" foe="bg_r_S_in_W_out.1">
        <minTTC time="72.20" position="-4.28,0.45" type="10" value="16.00" speed="8.03"/>
        <maxDRAC time="74.60" position="-5.25,1.87" type="11" value="0.26" speed="4.07"/>
        <PET time="91.51" position="-4.28,0.45" type="17" value="1.48" speed="8.30"/>
    </conflict>
    <conflict begin="63.10" end="83.40" ego="av21" foe="av22">
        <minTTC time="77.50" position="-5.25,6.17" type="13" value="0.08" speed="0.59"/>
        <maxDRAC time="77.30" position="-5.25,6.17" type="13" value="2.08" speed="1.49"/>
        <PET time="78.69" position="-5.25,6.17" type="17" value="0.41" speed="5.18"/>
    </conflict>
    <conflict begin="77.90" end="93.00" ego="av21" foe="bg_r_W_in_E_out.2">
        <minTTC time="80.40" position="-6.18,-5.25" type="10" value="1.82" speed="3.58"/>
        <maxDRAC time="80.50" position="-6.18,-5.25" type="10" value="3.61" speed="3.78"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="54.20" end="79.30" ego="av6" foe="av19">
        <minTTC time="72.50" position="1.12,-6.27" type="13" value="0.62" speed="2.27"/>
        <maxDRAC time="72.60" position="1.12,-6.27" type="13" value="2.01" speed="2.18"/>
        <PET time="74.36" position="1.12,-6.27" type="17" value="0.86" speed="0.04"/>
    </conflict>
    <conflict begin="55.40" end="87.50" ego="av6" foe="av21">
        <minTTC time="79.10" position="-5.25,1.90" type="10" value="2.76" speed="0.81"/>
        <maxDRAC time="75.40" position="-4.28,0.45" type="11" value="0.61" speed="3.06"/>
        <PET time="82.75" position="-4.28,0.45" type="17" value="1.11" speed="6.49"/>
    </conflict>
    <conflict begin="69.80" end="96.10" ego="bg_r_S_in_W_out.1" foe="av23">
        <minTTC time="72.20" position="-4.28,0.45" type="11" value="16.00" speed="1.21"/>
        <maxDRAC time="74.60" position="-5.25,1.87" type="10" value="0.26" speed="1.01"/>
        <PET time="91.51" position="-4.28,0.45" type="17" value="1.48" speed="8.51"/>
    </conflict>
    <conflict begin="78.20" end="87.50" ego="bg_r_W_in_E_out.2" foe="av21">
        <minTTC time="80.40" position="-6.18,-5.25" type="11" value="1.82" speed="13.37"/>
        <maxDRAC time="80.50" position="-6.18,-5.25" type="11" value="3.61" speed="12.92"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="78.20" end="96.10" ego="bg_r_W_in_E_out.2" foe="av23">
        <minTTC time="88.00" position="-6.17,-5.25" type="11" value="177.05" speed="0.03"/>
        <maxDRAC time="81.70" position="-6.18,-5.25" type="11" value="1.84" speed="7.57"/>
        <PET time="92.49" position="-6.17,-5.25" type="17" value="1.47" speed="6.62"/>
    </conflict>
    <conflict begin="78.20" end="100.10" ego="av23" foe="bg_r_W_in_E_out.2">
        <minTTC time="88.00" position="-6.17,-5.25" type="10" value="177.05" speed="2.51"/>
        <maxDRAC time="81.70" position="-6.18,-5.25" type="10" value="1.84" speed="3.71"/>
        <PET time="92.49" position="-6.17,-5.25" type="17" value="1.47" speed="8.30"/>
    </conflict>
    <conflict begin="82.00" end="112.40" ego="bg_r_S_in_N_out.2" foe="bg_r_E_in_W_out.2">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="82.30" position="5.25,0.85" type="11" value="1.94" speed="14.81"/>
        <PET time="104.73" position="6.15,5.25" type="17" value="1.42" speed="14.31"/>
    </conflict>
    <conflict begin="82.00" end="108.30" ego="bg_r_E_in_W_out.2" foe="bg_r_S_in_N_out.2">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="82.30" position="5.25,0.85" type="10" value="1.94" speed="5.89"/>
        <PET time="104.73" position="6.15,5.25" type="17" value="1.42" speed="6.57"/>
    </conflict>
    <conflict begin="113.20" end="125.50" ego="bg_r_W_in_E_out.3" foe="av27">
        <minTTC time="114.40" position="-0.21,-5.25" type="13" value="2.46" speed="16.33"/>
        <maxDRAC time="114.60" position="-0.21,-5.25" type="13" value="3.22" speed="15.43"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="112.90" end="132.60" ego="av27" foe="bg_r_W_in_E_out.3">
        <minTTC time="114.40" position="-0.21,-5.25" type="12" value="2.46" speed="0.05"/>
        <maxDRAC time="114.60" position="-0.21,-5.25" type="12" value="3.22" speed="0.04"/>
        <PET time="128.45" position="-0.21,-5.25" type="17" value="10.52" speed="8.30"/>
    </conflict>
    <conflict begin="114.60" end="139.20" ego="bg_r_W_in_E_out.3" foe="bg_r_S_in_N_out.3">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="114.60" position="0.85,-5.25" type="11" value="3.11" speed="15.43"/>
        <PET time="134.37" position="1.75,-6.15" type="17" value="4.82" speed="16.40"/>
    </conflict>
    <conflict begin="115.30" end="144.00" ego="bg_r_E_in_W_out.3" foe="bg_r_N_in_S_out.3">
        <minTTC time="121.50" position="-1.75,6.15" type="10" value="4.05" speed="5.00"/>
        <maxDRAC time="116.90" position="-4.35,5.25" type="11" value="1.23" speed="10.60"/>
        <PET time="136.39" position="-1.75,6.15" type="17" value="1.46" speed="13.09"/>
    </conflict>
    <conflict begin="114.60" end="135.00" ego="bg_r_S_in_N_out.3" foe="bg_r_W_in_E_out.3">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="114.60" position="0.85,-5.25" type="10" value="3.11" speed="12.73"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="115.30" end="140.40" ego="bg_r_N_in_S_out.3" foe="bg_r_E_in_W_out.3">
        <minTTC time="121.50" position="-1.75,6.15" type="11" value="4.05" speed="4.82"/>
        <maxDRAC time="116.90" position="-4.35,5.25" type="10" value="1.23" speed="6.47"/>
        <PET time="136.39" position="-1.75,6.15" type="17" value="1.46" speed="6.51"/>
    </conflict>
    <conflict begin="135.00" end="156.90" ego="av40" foe="av36">
        <minTTC time="148.80" position="-0.45,-4.28" type="12" value="1.02" speed="2.99"/>
        <maxDRAC time="141.00" position="-1.90,-5.25" type="11" value="0.65" speed="5.68"/>
        <PET time="150.38" position="-0.45,-4.28" type="17" value="0.68" speed="8.30"/>
    </conflict>
    <conflict begin="135.00" end="155.90" ego="av36" foe="av40">
        <minTTC time="148.80" position="-0.45,-4.28" type="13" value="1.02" speed="2.13"/>
        <maxDRAC time="141.00" position="-1.90,-5.25" type="10" value="0.65" speed="1.51"/>
        <PET time="150.38" position="-0.45,-4.28" type="17" value="0.68" speed="5.61"/>
    </conflict>
    <conflict begin="148.80" end="164.50" ego="av36" foe="bg_r_W_in_E_out.4">
        <minTTC time="150.00" position="-1.90,-5.25" type="10" value="2.58" speed="2.01"/>
        <maxDRAC time="150.60" position="-1.90,-5.25" type="12" value="3.30" speed="2.50"/>
        <PET time="163.11" position="-1.90,-5.25" type="17" value="11.42" speed="8.29"/>
    </conflict>
    <conflict begin="150.80" end="171.50" ego="bg_r_N_in_E_out.4" foe="bg_r_E_in_S_out.4">
        <minTTC time="151.10" position="4.82,0.73" type="10" value="4.10" speed="15.12"/>
        <maxDRAC time="151.20" position="2.19,0.81" type="11" value="3.11" speed="14.67"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="149.00" end="156.90" ego="bg_r_W_in_E_out.4" foe="av36">
        <minTTC time="150.00" position="-1.90,-5.25" type="11" value="2.58" speed="16.28"/>
        <maxDRAC time="150.60" position="-1.90,-5.25" type="13" value="3.30" speed="14.68"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="149.00" end="165.90" ego="bg_r_W_in_E_out.4" foe="av43">
        <minTTC time="150.50" position="-5.25,-4.35" type="10" value="4.00" speed="15.13"/>
        <maxDRAC time="151.00" position="-6.18,-5.25" type="11" value="2.77" speed="12.94"/>
        <PET time="162.25" position="-6.18,-5.25" type="17" value="1.49" speed="6.76"/>
    </conflict>
    <conflict begin="149.00" end="169.90" ego="av43" foe="bg_r_W_in_E_out.4">
        <minTTC time="150.50" position="-5.25,-4.35" type="11" value="4.00" speed="6.46"/>
        <maxDRAC time="151.00" position="-6.18,-5.25" type="10" value="2.77" speed="4.26"/>
        <PET time="162.25" position="-6.18,-5.25" type="17" value="1.49" speed="8.30"/>
    </conflict>
    <conflict begin="149.60" end="173.40" ego="bg_r_W_in_E_out.4" foe="bg_r_S_in_N_out.4">
        <minTTC time="150.20" position="0.85,-5.25" type="11" value="2.62" speed="15.85"/>
        <maxDRAC time="150.50" position="0.85,-5.25" type="11" value="2.35" speed="15.13"/>
        <PET time="165.88" position="1.75,-6.15" type="17" value="1.43" speed="13.77"/>
    </conflict>
    <conflict begin="150.80" end="173.90" ego="bg_r_W_in_E_out.4" foe="bg_r_E_in_S_out.4">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="150.80" position="-1.87,-5.25" type="11" value="3.01" speed="13.84"/>
        <PET time="172.34" position="-0.46,-4.31" type="17" value="8.23" speed="16.84"/>
    </conflict>
    <conflict begin="149.60" end="169.90" ego="bg_r_S_in_N_out.4" foe="bg_r_W_in_E_out.4">
        <minTTC time="150.20" position="0.85,-5.25" type="10" value="2.62" speed="15.07"/>
        <maxDRAC time="150.50" position="0.85,-5.25" type="10" value="2.35" speed="15.06"/>
        <PET time="165.88" position="1.75,-6.15" type="17" value="1.43" speed="6.91"/>
    </conflict>
    <conflict begin="150.80" end="173.40" ego="bg_r_S_in_N_out.4" foe="bg_r_E_in_S_out.4">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="151.30" position="1.75,-3.60" type="11" value="3.45" speed="14.67"/>
        <PET time="171.32" position="3.65,0.10" type="17" value="3.89" speed="15.17"/>
    </conflict>
    <conflict begin="150.80" end="167.30" ego="bg_r_E_in_S_out.4" foe="bg_r_N_in_E_out.4">
        <minTTC time="151.10" position="4.82,0.73" type="11" value="4.10" speed="12.56"/>
        <maxDRAC time="151.20" position="2.19,0.81" type="10" value="3.11" speed="12.53"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="150.80" end="173.40" ego="bg_r_E_in_S_out.4" foe="bg_r_S_in_N_out.4">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="151.30" position="1.75,-3.60" type="10" value="3.45" speed="12.52"/>
        <PET time="171.32" position="3.65,0.10" type="17" value="3.89" speed="7.24"/>
    </conflict>
    <conflict begin="150.80" end="169.90" ego="bg_r_E_in_S_out.4" foe="bg_r_W_in_E_out.4">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="150.80" position="-1.87,-5.25" type="10" value="3.01" speed="12.45"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="173.50" end="196.20" ego="av47" foe="av50">
        <minTTC time="196.00" position="0.83,-2.17" type="12" value="0.02" speed="1.88"/>
        <maxDRAC time="195.70" position="0.83,-2.17" type="12" value="1.57" speed="1.84"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="173.50" end="196.20" ego="av50" foe="av47">
        <minTTC time="196.00" position="0.83,-2.17" type="13" value="0.02" speed="1.71"/>
        <maxDRAC time="195.70" position="0.83,-2.17" type="13" value="1.57" speed="2.40"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="187.30" end="205.60" ego="bg_r_N_in_S_out.5" foe="bg_r_W_in_E_out.5">
        <minTTC time="196.50" position="-1.75,-4.35" type="11" value="12.80" speed="1.63"/>
        <maxDRAC time="188.00" position="-2.65,-5.25" type="10" value="3.05" speed="11.60"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="172.30" end="209.30" ego="av38" foe="av48">
        <minTTC time="209.20" position="-2.17,-0.83" type="12" value="0.09" speed="1.36"/>
        <maxDRAC time="209.10" position="-2.17,-0.83" type="12" value="5.69" speed="0.43"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="172.30" end="209.30" ego="av48" foe="av38">
        <minTTC time="209.20" position="-2.17,-0.83" type="13" value="0.09" speed="2.05"/>
        <maxDRAC time="209.10" position="-2.17,-0.83" type="13" value="5.69" speed="2.11"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="186.60" end="208.00" ego="bg_r_N_in_E_out.5" foe="bg_r_E_in_S_out.5">
        <minTTC time="187.60" position="4.82,0.73" type="10" value="3.34" speed="13.58"/>
        <maxDRAC time="187.30" position="2.19,0.81" type="11" value="1.08" speed="13.56"/>
        <PET time="200.79" position="4.82,0.73" type="17" value="1.48" speed="12.72"/>
    </conflict>
    <conflict begin="187.30" end="208.40" ego="bg_r_W_in_E_out.5" foe="bg_r_N_in_S_out.5">
        <minTTC time="196.50" position="-1.75,-4.35" type="10" value="12.80" speed="1.06"/>
        <maxDRAC time="188.00" position="-2.65,-5.25" type="11" value="3.05" speed="13.52"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="186.60" end="204.70" ego="bg_r_E_in_S_out.5" foe="bg_r_N_in_E_out.5">
        <minTTC time="187.60" position="4.82,0.73" type="11" value="3.34" speed="12.79"/>
        <maxDRAC time="187.30" position="2.19,0.81" type="10" value="1.08" speed="12.84"/>
        <PET time="200.79" position="4.82,0.73" type="17" value="1.48" speed="6.93"/>
    </conflict>
    <conflict begin="221.00" end="235.40" ego="bg_r_N_in_E_out.6" foe="av63">
        <minTTC time="222.50" position="0.18,5.25" type="10" value="2.97" speed="14.80"/>
        <maxDRAC time="221.80" position="-1.12,6.27" type="11" value="3.29" speed="16.49"/>
        <PET time="231.32" position="-1.12,6.27" type="17" value="1.66" speed="6.51"/>
    </conflict>
    <conflict begin="221.00" end="235.40" ego="av63" foe="bg_r_N_in_E_out.6">
        <minTTC time="222.50" position="0.18,5.25" type="11" value="2.97" speed="5.63"/>
        <maxDRAC time="221.80" position="-1.12,6.27" type="10" value="3.29" speed="5.01"/>
        <PET time="231.32" position="-1.12,6.27" type="17" value="1.66" speed="8.26"/>
    </conflict>
    <conflict begin="229.30" end="250.90" ego="av66" foe="bg_r_W_in_E_out.6">
        <minTTC time="250.80" position="1.11,-6.24" type="13" value="0.03" speed="2.23"/>
        <maxDRAC time="250.80" position="1.11,-6.24" type="13" value="4.34" speed="2.23"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="229.30" end="250.90" ego="bg_r_W_in_E_out.6" foe="av66">
        <minTTC time="250.80" position="1.11,-6.24" type="12" value="0.03" speed="5.57"/>
        <maxDRAC time="250.80" position="1.11,-6.24" type="12" value="4.34" speed="5.57"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="249.40" end="271.40" ego="av76" foe="bg_r_S_in_W_out.6">
        <minTTC time="251.70" position="-5.25,1.87" type="11" value="4.90" speed="8.17"/>
        <maxDRAC time="251.80" position="-5.25,1.87" type="11" value="0.54" speed="8.07"/>
        <PET time="265.47" position="-4.28,0.45" type="17" value="1.41" speed="8.30"/>
    </conflict>
    <conflict begin="249.40" end="270.00" ego="bg_r_S_in_W_out.6" foe="av76">
        <minTTC time="251.70" position="-5.25,1.87" type="10" value="4.90" speed="3.49"/>
        <maxDRAC time="251.80" position="-5.25,1.87" type="10" value="0.54" speed="3.63"/>
        <PET time="265.47" position="-4.28,0.45" type="17" value="1.41" speed="9.03"/>
    </conflict>
    <conflict begin="259.60" end="283.50" ego="bg_r_E_in_W_out.7" foe="bg_r_W_in_N_out.5">
        <minTTC time="264.30" position="0.46,4.31" type="10" value="473.62" speed="3.61"/>
        <maxDRAC time="270.70" position="1.87,5.25" type="11" value="0.03" speed="2.54"/>
        <PET time="279.80" position="1.87,5.25" type="17" value="1.35" speed="7.73"/>
    </conflict>
    <conflict begin="259.60" end="286.60" ego="bg_r_E_in_W_out.7" foe="bg_r_N_in_E_out.7">
        <minTTC time="265.00" position="0.18,5.25" type="11" value="8.87" speed="3.20"/>
        <maxDRAC time="262.60" position="-1.11,6.24" type="10" value="0.95" speed="5.58"/>
        <PET time="282.49" position="-1.11,6.24" type="17" value="1.49" speed="12.77"/>
    </conflict>
    <conflict begin="259.60" end="286.60" ego="bg_r_W_in_N_out.5" foe="bg_r_E_in_W_out.7">
        <minTTC time="264.30" position="0.46,4.31" type="11" value="473.62" speed="0.03"/>
        <maxDRAC time="270.70" position="1.87,5.25" type="10" value="0.03" speed="0.14"/>
        <PET time="279.80" position="1.87,5.25" type="17" value="1.35" speed="12.39"/>
    </conflict>
    <conflict begin="259.60" end="286.60" ego="bg_r_N_in_E_out.7" foe="bg_r_E_in_W_out.7">
        <minTTC time="265.00" position="0.18,5.25" type="10" value="8.87" speed="2.49"/>
        <maxDRAC time="262.60" position="-1.11,6.24" type="11" value="0.95" speed="7.37"/>
        <PET time="282.49" position="-1.11,6.24" type="17" value="1.49" speed="6.72"/>
    </conflict>
    <conflict begin="258.80" end="307.50" ego="bg_r_S_in_N_out.7" foe="av79">
        <minTTC time="301.60" position="1.75,3.95" type="111" value="0.00" speed="7.39"/>
        <maxDRAC time="301.00" position="3.65,0.10" type="12" value="10.53" speed="6.32"/>
        <PET time="300.42" position="1.75,10.61" type="111" value="0.00" speed="12.43"/>
    </conflict>
    <conflict begin="292.90" end="316.00" ego="bg_r_N_in_E_out.8" foe="av92">
        <minTTC time="301.20" position="-0.81,2.19" type="10" value="38.52" speed="0.79"/>
        <maxDRAC time="294.10" position="-0.73,4.85" type="11" value="3.75" speed="16.40"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="258.80" end="307.50" ego="av79" foe="bg_r_S_in_N_out.7">
        <minTTC time="301.60" position="3.33,-0.08" type="111" value="0.00" speed="0.00"/>
        <maxDRAC time="301.00" position="3.65,0.10" type="13" value="10.53" speed="3.12"/>
        <PET time="301.06" position="3.23,-0.14" type="111" value="0.00" speed="3.18"/>
    </conflict>
    <conflict begin="265.20" end="317.20" ego="bg_r_W_in_E_out.7" foe="bg_r_S_in_W_out.7">
        <minTTC time="282.90" position="-3.60,-1.75" type="11" value="1113.76" speed="0.01"/>
        <maxDRAC time="276.90" position="-3.60,-1.75" type="11" value="0.04" speed="1.55"/>
        <PET time="313.06" position="1.11,-6.24" type="17" value="1.47" speed="13.30"/>
    </conflict>
    <conflict begin="265.20" end="317.20" ego="bg_r_S_in_W_out.7" foe="bg_r_W_in_E_out.7">
        <minTTC time="282.90" position="-3.60,-1.75" type="10" value="1113.76" speed="0.60"/>
        <maxDRAC time="276.90" position="-3.60,-1.75" type="10" value="0.04" speed="0.49"/>
        <PET time="313.06" position="1.11,-6.24" type="17" value="1.47" speed="6.77"/>
    </conflict>
    <conflict begin="283.40" end="331.20" ego="av92" foe="av90">
        <minTTC time="324.50" position="-4.85,-0.73" type="13" value="0.56" speed="1.37"/>
        <maxDRAC time="324.50" position="-4.85,-0.73" type="13" value="1.17" speed="1.37"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="294.60" end="335.30" ego="av95" foe="bg_r_W_in_E_out.8">
        <minTTC time="335.10" position="-0.21,-5.25" type="12" value="0.07" speed="3.13"/>
        <maxDRAC time="335.10" position="-0.21,-5.25" type="12" value="26.63" speed="3.13"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="283.40" end="338.10" ego="av90" foe="av92">
        <minTTC time="324.50" position="-4.85,-0.73" type="12" value="0.56" speed="4.33"/>
        <maxDRAC time="324.50" position="-4.85,-0.73" type="12" value="1.17" speed="4.33"/>
        <PET time="326.48" position="-4.85,-0.73" type="17" value="0.83" speed="8.30"/>
    </conflict>
    <conflict begin="309.50" end="338.50" ego="av106" foe="av92">
        <minTTC time="326.90" position="0.45,4.28" type="10" value="2.66" speed="3.87"/>
        <maxDRAC time="311.40" position="1.90,5.25" type="11" value="0.51" speed="8.09"/>
        <PET time="332.27" position="0.45,4.28" type="17" value="1.40" speed="4.85"/>
    </conflict>
    <conflict begin="294.60" end="335.30" ego="bg_r_W_in_E_out.8" foe="av95">
        <minTTC time="335.10" position="-0.21,-5.25" type="13" value="0.07" speed="3.86"/>
        <maxDRAC time="335.10" position="-0.21,-5.25" type="13" value="26.63" speed="3.86"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="292.90" end="313.60" ego="av92" foe="bg_r_N_in_E_out.8">
        <minTTC time="301.20" position="-0.81,2.19" type="11" value="38.52" speed="0.62"/>
        <maxDRAC time="294.10" position="-0.73,4.85" type="10" value="3.75" speed="1.76"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="309.50" end="337.40" ego="av92" foe="av106">
        <minTTC time="326.90" position="0.45,4.28" type="11" value="2.66" speed="2.52"/>
        <maxDRAC time="311.40" position="1.90,5.25" type="10" value="0.51" speed="3.90"/>
        <PET time="332.27" position="0.45,4.28" type="17" value="1.40" speed="7.11"/>
    </conflict>
    <conflict begin="329.20" end="345.10" ego="av92" foe="bg_r_N_in_E_out.9">
        <minTTC time="331.20" position="-0.73,4.85" type="10" value="2.02" speed="1.61"/>
        <maxDRAC time="331.30" position="-0.73,4.85" type="10" value="3.55" speed="1.86"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="295.20" end="346.30" ego="bg_r_W_in_E_out.8" foe="av96">
        <minTTC time="336.60" position="5.25,-6.15" type="12" value="0.13" speed="6.53"/>
        <maxDRAC time="336.60" position="5.25,-6.15" type="12" value="3.44" speed="6.53"/>
        <PET time="337.59" position="5.25,-6.15" type="17" value="0.46" speed="12.27"/>
    </conflict>
    <conflict begin="329.50" end="338.50" ego="bg_r_N_in_E_out.9" foe="av92">
        <minTTC time="331.20" position="-0.73,4.85" type="11" value="2.02" speed="14.64"/>
        <maxDRAC time="331.30" position="-0.73,4.85" type="11" value="3.55" speed="14.19"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="295.20" end="342.20" ego="av96" foe="bg_r_W_in_E_out.8">
        <minTTC time="336.60" position="5.25,-6.15" type="13" value="0.13" speed="1.29"/>
        <maxDRAC time="336.60" position="5.25,-6.15" type="13" value="3.44" speed="1.29"/>
        <PET time="337.59" position="5.25,-6.15" type="17" value="0.46" speed="4.78"/>
    </conflict>
    <conflict begin="330.60" end="363.20" ego="bg_r_E_in_W_out.9" foe="bg_r_N_in_E_out.9">
        <minTTC time="331.20" position="0.18,5.25" type="11" value="3.74" speed="13.87"/>
        <maxDRAC time="331.10" position="-1.11,6.24" type="10" value="3.74" speed="13.87"/>
        <PET time="358.40" position="0.18,5.25" type="17" value="1.50" speed="8.31"/>
    </conflict>
    <conflict begin="329.30" end="361.50" ego="bg_r_W_in_E_out.9" foe="av93">
        <minTTC time="355.90" position="-1.90,-5.25" type="13" value="3.89" speed="1.85"/>
        <maxDRAC time="329.50" position="-1.90,-5.25" type="11" value="0.47" speed="14.86"/>
        <PET time="357.81" position="-1.90,-5.25" type="17" value="1.42" speed="7.64"/>
    </conflict>
    <conflict begin="330.60" end="364.90" ego="bg_r_N_in_E_out.9" foe="bg_r_E_in_W_out.9">
        <minTTC time="331.20" position="0.18,5.25" type="10" value="3.74" speed="14.64"/>
        <maxDRAC time="331.10" position="-1.11,6.24" type="11" value="3.74" speed="14.99"/>
        <PET time="358.40" position="0.18,5.25" type="17" value="1.50" speed="10.82"/>
    </conflict>
    <conflict begin="329.30" end="364.60" ego="av93" foe="bg_r_W_in_E_out.9">
        <minTTC time="355.90" position="-1.90,-5.25" type="12" value="3.89" speed="4.80"/>
        <maxDRAC time="329.50" position="-1.90,-5.25" type="10" value="0.47" speed="0.39"/>
        <PET time="357.81" position="-1.90,-5.25" type="17" value="1.42" speed="8.30"/>
    </conflict>
    <conflict begin="304.00" end="375.00" ego="bg_r_E_in_S_out.8" foe="bg_r_S_in_W_out.8">
        <minTTC time="326.40" position="0.73,-4.82" type="10" value="22.10" speed="1.52"/>
        <maxDRAC time="362.40" position="0.73,-4.82" type="10" value="0.36" speed="0.83"/>
        <PET time="367.85" position="0.73,-4.82" type="17" value="1.48" speed="13.38"/>
    </conflict>
    <conflict begin="304.00" end="371.70" ego="bg_r_S_in_W_out.8" foe="bg_r_E_in_S_out.8">
        <minTTC time="326.40" position="0.73,-4.82" type="11" value="22.10" speed="1.78"/>
        <maxDRAC time="362.40" position="0.73,-4.82" type="11" value="0.36" speed="4.16"/>
        <PET time="367.85" position="0.73,-4.82" type="17" value="1.48" speed="7.05"/>
    </conflict>
    <conflict begin="366.20" end="379.80" ego="bg_r_W_in_N_out.10" foe="bg_r_N_in_E_out.10">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="367.10" position="-0.73,4.82" type="10" value="3.63" speed="13.66"/>
        <PET time="378.55" position="-0.81,2.19" type="17" value="4.74" speed="7.93"/>
    </conflict>
    <conflict begin="366.00" end="380.50" ego="bg_r_N_in_S_out.10" foe="bg_r_W_in_E_out.10">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="367.70" position="-6.15,-5.25" type="10" value="3.73" speed="14.13"/>
        <PET time="375.48" position="-5.25,-4.35" type="17" value="1.31" speed="9.06"/>
    </conflict>
    <conflict begin="365.90" end="383.00" ego="bg_r_N_in_E_out.10" foe="bg_r_E_in_S_out.10">
        <minTTC time="366.30" position="4.82,0.73" type="10" value="3.44" speed="15.59"/>
        <maxDRAC time="369.00" position="2.19,0.81" type="11" value="1.16" speed="6.11"/>
        <PET time="375.89" position="4.82,0.73" type="17" value="1.44" speed="13.59"/>
    </conflict>
    <conflict begin="366.20" end="384.00" ego="bg_r_N_in_E_out.10" foe="bg_r_W_in_N_out.10">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="367.10" position="-0.73,4.82" type="11" value="3.63" speed="14.64"/>
        <PET time="378.55" position="-0.81,2.19" type="17" value="4.74" speed="15.61"/>
    </conflict>
    <conflict begin="365.90" end="379.80" ego="bg_r_E_in_S_out.10" foe="bg_r_N_in_E_out.10">
        <minTTC time="366.30" position="4.82,0.73" type="11" value="3.44" speed="14.40"/>
        <maxDRAC time="369.00" position="2.19,0.81" type="10" value="1.16" speed="7.16"/>
        <PET time="375.89" position="4.82,0.73" type="17" value="1.44" speed="7.03"/>
    </conflict>
    <conflict begin="366.00" end="380.50" ego="bg_r_W_in_E_out.10" foe="bg_r_N_in_S_out.10">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="367.70" position="-6.15,-5.25" type="11" value="3.73" speed="14.13"/>
        <PET time="375.48" position="-5.25,-4.35" type="17" value="1.31" speed="10.99"/>
    </conflict>
</SSMLog>
