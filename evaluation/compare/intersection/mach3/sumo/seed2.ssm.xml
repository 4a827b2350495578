<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-20T01:03:12.440519+00:00 by Eclipse SUMO libsumo 1.28.0
<libsumoConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/libsumoConfiguration.xsd">

    <input>
        <net-file value="/work/main/networks/intersection.net.xml"/>
        <route-files value="/work/main/routes/intersection.rou.xml,/tmp/mach3-sumo-l1_u653x/intersection.background.rou.xml"/>
    </input>

    <output>
        <queue-output value="/work/main/evaluation/compare/intersection/mach3/sumo/seed2.queue.xml"/>
        <queue-output.aggregation value="60"/>
        <queue-output.percentile value="95"/>
        <tripinfo-output value="/work/main/evaluation/compare/intersection/mach3/sumo/seed2.tripinfo.xml"/>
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
        <device.ssm.file value="/work/main/evaluation/compare/intersection/mach3/sumo/seed2.ssm.xml"/>
    </ssm_device>

    <random_number>
        <seed value="2"/>
    </random_number>

</libsumoConfiguration>
-->

<SSMLog>
    <conflict begin="6.40" end="20.60" ego="bg_r_N_in_S_out.0" foe="bg_r_W_in_E_out.0">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="7.80" position="-6.15,-5.25" type="10" value="3.75" speed="13.24"/>
        <PET time="16.53" position="-5.25,-4.35" type="17" value="2.30" speed="9.50"/>
    </conflict>
    <conflict begin="6.40" end="20.50" ego="bg_r_N_in_S_out.0" foe="bg_r_W_in_N_out.0">
        <minTTC time="7.90" position="-5.25,0.18" type="11" value="3.05" speed="13.26"/>
        <maxDRAC time="8.00" position="-6.24,-1.11" type="10" value="3.70" speed="13.25"/>
        <PET time="15.91" position="-5.25,0.18" type="17" value="1.57" speed="8.54"/>
    </conflict>
    <conflict begin="6.60" end="22.30" ego="bg_r_N_in_E_out.0" foe="bg_r_E_in_S_out.0">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="8.20" position="4.82,0.73" type="10" value="3.48" speed="12.76"/>
        <PET time="17.94" position="2.19,0.81" type="17" value="1.68" speed="8.53"/>
    </conflict>
    <conflict begin="6.40" end="22.30" ego="bg_r_W_in_N_out.0" foe="bg_r_N_in_S_out.0">
        <minTTC time="7.90" position="-5.25,0.18" type="10" value="3.05" speed="13.99"/>
        <maxDRAC time="8.00" position="-6.24,-1.11" type="11" value="3.70" speed="13.54"/>
        <PET time="15.91" position="-5.25,0.18" type="17" value="1.57" speed="12.16"/>
    </conflict>
    <conflict begin="6.40" end="20.60" ego="bg_r_W_in_E_out.0" foe="bg_r_N_in_S_out.0">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="7.80" position="-6.15,-5.25" type="11" value="3.75" speed="14.03"/>
        <PET time="16.53" position="-5.25,-4.35" type="17" value="2.30" speed="12.53"/>
    </conflict>
    <conflict begin="9.10" end="26.80" ego="bg_r_E_in_W_out.0" foe="bg_r_S_in_N_out.0">
        <minTTC time="10.80" position="2.65,1.75" type="11" value="4.04" speed="9.99"/>
        <maxDRAC time="10.90" position="1.75,0.85" type="10" value="2.34" speed="9.98"/>
        <PET time="23.05" position="2.65,5.25" type="17" value="1.24" speed="7.44"/>
    </conflict>
    <conflict begin="7.60" end="26.80" ego="bg_r_N_in_E_out.0" foe="bg_r_S_in_N_out.0">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="9.20" position="0.25,3.03" type="11" value="3.04" speed="12.38"/>
        <PET time="20.19" position="1.75,-1.10" type="17" value="1.71" speed="12.78"/>
    </conflict>
    <conflict begin="6.60" end="22.30" ego="bg_r_E_in_S_out.0" foe="bg_r_N_in_E_out.0">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="8.20" position="4.82,0.73" type="11" value="3.48" speed="13.48"/>
        <PET time="17.94" position="2.19,0.81" type="17" value="1.68" speed="11.61"/>
    </conflict>
    <conflict begin="7.60" end="22.30" ego="bg_r_E_in_S_out.0" foe="bg_r_S_in_N_out.0">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="8.20" position="3.65,0.10" type="11" value="3.19" speed="13.48"/>
        <PET time="19.74" position="1.75,-3.60" type="17" value="3.29" speed="13.86"/>
    </conflict>
    <conflict begin="7.60" end="22.30" ego="bg_r_S_in_N_out.0" foe="bg_r_E_in_S_out.0">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="8.20" position="3.65,0.10" type="10" value="3.19" speed="11.22"/>
        <PET time="19.74" position="1.75,-3.60" type="17" value="3.29" speed="7.28"/>
    </conflict>
    <conflict begin="7.60" end="24.20" ego="bg_r_S_in_N_out.0" foe="bg_r_N_in_E_out.0">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="9.20" position="0.25,3.03" type="10" value="3.04" speed="11.20"/>
        <PET time="20.19" position="1.75,-1.10" type="17" value="1.71" speed="7.90"/>
    </conflict>
    <conflict begin="9.10" end="30.00" ego="bg_r_S_in_N_out.0" foe="bg_r_E_in_W_out.0">
        <minTTC time="10.80" position="2.65,1.75" type="10" value="4.04" speed="11.07"/>
        <maxDRAC time="10.90" position="1.75,0.85" type="11" value="2.34" speed="10.62"/>
        <PET time="23.05" position="2.65,5.25" type="17" value="1.24" speed="11.18"/>
    </conflict>
    <conflict begin="42.20" end="59.30" ego="av12" foe="bg_r_N_in_S_out.1">
        <minTTC time="44.00" position="-4.35,5.25" type="11" value="2.48" speed="7.19"/>
        <maxDRAC time="44.50" position="-5.25,6.18" type="10" value="3.66" speed="6.20"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="42.20" end="65.80" ego="av6" foe="bg_r_N_in_S_out.1">
        <minTTC time="57.00" position="-5.25,1.90" type="12" value="3.76" speed="5.25"/>
        <maxDRAC time="44.50" position="-5.25,1.90" type="10" value="1.41" speed="1.26"/>
        <PET time="58.92" position="-5.25,1.90" type="17" value="1.45" speed="8.29"/>
    </conflict>
    <conflict begin="42.20" end="52.70" ego="bg_r_N_in_S_out.1" foe="av12">
        <minTTC time="44.00" position="-4.35,5.25" type="10" value="2.48" speed="13.56"/>
        <maxDRAC time="44.50" position="-5.25,6.18" type="11" value="3.66" speed="13.03"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="42.20" end="62.60" ego="bg_r_N_in_S_out.1" foe="av6">
        <minTTC time="57.00" position="-5.25,1.90" type="13" value="3.76" speed="1.89"/>
        <maxDRAC time="44.50" position="-5.25,1.90" type="11" value="1.41" speed="13.03"/>
        <PET time="58.92" position="-5.25,1.90" type="17" value="1.45" speed="7.03"/>
    </conflict>
    <conflict begin="43.60" end="71.80" ego="bg_r_E_in_W_out.1" foe="bg_r_N_in_E_out.1">
        <minTTC time="44.50" position="-1.11,6.24" type="10" value="5.11" speed="9.72"/>
        <maxDRAC time="47.10" position="3.60,1.75" type="11" value="0.81" speed="6.42"/>
        <PET time="67.72" position="-1.11,6.24" type="17" value="1.47" speed="12.88"/>
    </conflict>
    <conflict begin="43.60" end="71.80" ego="bg_r_N_in_E_out.1" foe="bg_r_E_in_W_out.1">
        <minTTC time="44.50" position="-1.11,6.24" type="11" value="5.11" speed="8.57"/>
        <maxDRAC time="47.10" position="3.60,1.75" type="10" value="0.81" speed="4.50"/>
        <PET time="67.72" position="-1.11,6.24" type="17" value="1.47" speed="6.85"/>
    </conflict>
    <conflict begin="69.60" end="96.90" ego="av23" foe="bg_r_S_in_N_out.1">
        <minTTC time="88.30" position="1.75,4.32" type="10" value="17.33" speed="0.32"/>
        <maxDRAC time="74.60" position="2.65,5.25" type="11" value="0.58" speed="5.52"/>
        <PET time="92.24" position="1.75,4.33" type="17" value="1.49" speed="7.57"/>
    </conflict>
    <conflict begin="69.60" end="96.90" ego="bg_r_S_in_N_out.1" foe="av23">
        <minTTC time="88.30" position="1.75,4.32" type="11" value="17.33" speed="0.80"/>
        <maxDRAC time="74.60" position="2.65,5.25" type="10" value="0.58" speed="2.24"/>
        <PET time="92.24" position="1.75,4.33" type="17" value="1.49" speed="8.74"/>
    </conflict>
    <conflict begin="78.00" end="99.70" ego="bg_r_W_in_E_out.2" foe="av26">
        <minTTC time="91.10" position="4.32,-1.75" type="11" value="11.61" speed="1.24"/>
        <maxDRAC time="80.20" position="4.33,-1.75" type="11" value="1.27" speed="9.83"/>
        <PET time="95.10" position="4.33,-1.75" type="17" value="1.46" speed="8.32"/>
    </conflict>
    <conflict begin="78.00" end="99.70" ego="av26" foe="bg_r_W_in_E_out.2">
        <minTTC time="91.10" position="4.32,-1.75" type="10" value="11.61" speed="1.39"/>
        <maxDRAC time="80.20" position="4.33,-1.75" type="10" value="1.27" speed="3.26"/>
        <PET time="95.10" position="4.33,-1.75" type="17" value="1.46" speed="7.69"/>
    </conflict>
    <conflict begin="102.30" end="137.80" ego="av35" foe="av24">
        <minTTC time="129.00" position="4.28,-0.45" type="12" value="2.16" speed="2.05"/>
        <maxDRAC time="128.70" position="4.28,-0.45" type="12" value="0.56" speed="1.28"/>
        <PET time="131.64" position="4.28,-0.45" type="17" value="1.37" speed="7.66"/>
    </conflict>
    <conflict begin="102.30" end="136.30" ego="av24" foe="av35">
        <minTTC time="129.00" position="4.28,-0.45" type="13" value="2.16" speed="2.67"/>
        <maxDRAC time="128.70" position="4.28,-0.45" type="13" value="0.56" speed="2.74"/>
        <PET time="131.64" position="4.28,-0.45" type="17" value="1.37" speed="6.91"/>
    </conflict>
    <conflict begin="115.10" end="144.40" ego="bg_r_N_in_S_out.3" foe="bg_r_W_in_E_out.3">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="115.80" position="-6.15,-1.75" type="10" value="2.01" speed="9.29"/>
        <PET time="139.42" position="-5.25,-0.85" type="17" value="1.46" speed="8.36"/>
    </conflict>
    <conflict begin="114.40" end="143.10" ego="bg_r_W_in_E_out.3" foe="av36">
        <minTTC time="135.40" position="4.32,-1.75" type="11" value="6.34" speed="2.10"/>
        <maxDRAC time="116.40" position="4.33,-1.75" type="11" value="1.28" speed="10.30"/>
        <PET time="138.52" position="4.32,-1.75" type="17" value="1.47" speed="8.76"/>
    </conflict>
    <conflict begin="114.40" end="143.10" ego="av36" foe="bg_r_W_in_E_out.3">
        <minTTC time="135.40" position="4.32,-1.75" type="10" value="6.34" speed="3.21"/>
        <maxDRAC time="116.40" position="4.33,-1.75" type="10" value="1.28" speed="3.77"/>
        <PET time="138.52" position="4.32,-1.75" type="17" value="1.47" speed="8.28"/>
    </conflict>
    <conflict begin="115.10" end="144.40" ego="bg_r_W_in_E_out.3" foe="bg_r_N_in_S_out.3">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="115.80" position="-6.15,-1.75" type="11" value="2.01" speed="12.11"/>
        <PET time="139.42" position="-5.25,-0.85" type="17" value="1.46" speed="10.53"/>
    </conflict>
    <conflict begin="114.10" end="150.50" ego="bg_r_E_in_S_out.3" foe="bg_r_S_in_W_out.2">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="125.20" position="0.81,-2.19" type="11" value="0.00" speed="1.43"/>
        <PET time="143.34" position="0.73,-4.82" type="17" value="1.49" speed="13.36"/>
    </conflict>
    <conflict begin="114.10" end="147.20" ego="bg_r_S_in_W_out.2" foe="bg_r_E_in_S_out.3">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="125.20" position="0.81,-2.19" type="10" value="0.00" speed="0.01"/>
        <PET time="143.34" position="0.73,-4.82" type="17" value="1.49" speed="7.11"/>
    </conflict>
    <conflict begin="116.70" end="153.80" ego="bg_r_S_in_W_out.2" foe="bg_r_W_in_N_out.3">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="133.80" position="-2.19,-0.81" type="11" value="0.04" speed="3.57"/>
        <PET time="146.59" position="-4.82,-0.73" type="17" value="1.45" speed="11.73"/>
    </conflict>
    <conflict begin="125.80" end="156.40" ego="av42" foe="bg_r_E_in_W_out.3">
        <minTTC time="148.60" position="-4.32,1.75" type="10" value="3.10" speed="2.70"/>
        <maxDRAC time="148.70" position="-5.25,2.65" type="11" value="0.60" speed="2.58"/>
        <PET time="152.74" position="-5.25,2.65" type="17" value="1.36" speed="6.09"/>
    </conflict>
    <conflict begin="116.70" end="150.50" ego="bg_r_W_in_N_out.3" foe="bg_r_S_in_W_out.2">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="133.80" position="-2.19,-0.81" type="10" value="0.04" speed="0.13"/>
        <PET time="146.59" position="-4.82,-0.73" type="17" value="1.45" speed="6.94"/>
    </conflict>
    <conflict begin="125.80" end="160.40" ego="bg_r_E_in_W_out.3" foe="av42">
        <minTTC time="148.60" position="-4.32,1.75" type="11" value="3.10" speed="3.59"/>
        <maxDRAC time="148.70" position="-5.25,2.65" type="10" value="0.60" speed="3.77"/>
        <PET time="152.74" position="-5.25,2.65" type="17" value="1.36" speed="12.32"/>
    </conflict>
    <conflict begin="127.80" end="165.90" ego="bg_r_S_in_N_out.3" foe="av44">
        <minTTC time="156.80" position="5.25,-0.21" type="11" value="1.48" speed="2.02"/>
        <maxDRAC time="156.90" position="5.25,-0.21" type="11" value="0.49" speed="1.93"/>
        <PET time="161.37" position="6.24,1.11" type="17" value="1.19" speed="14.23"/>
    </conflict>
    <conflict begin="127.80" end="165.90" ego="av44" foe="bg_r_S_in_N_out.3">
        <minTTC time="156.80" position="5.25,-0.21" type="10" value="1.48" speed="1.03"/>
        <maxDRAC time="156.90" position="5.25,-0.21" type="10" value="0.49" speed="1.28"/>
        <PET time="161.37" position="6.24,1.11" type="17" value="1.19" speed="2.07"/>
    </conflict>
    <conflict begin="151.40" end="182.40" ego="bg_r_S_in_W_out.3" foe="av54">
        <minTTC time="169.80" position="-2.17,-0.83" type="11" value="3.67" speed="2.21"/>
        <maxDRAC time="155.00" position="-4.82,-0.73" type="10" value="0.41" speed="0.71"/>
        <PET time="174.09" position="-4.82,-0.73" type="17" value="1.46" speed="14.08"/>
    </conflict>
    <conflict begin="151.40" end="178.00" ego="av54" foe="bg_r_S_in_W_out.3">
        <minTTC time="169.80" position="-2.17,-0.83" type="10" value="3.67" speed="1.49"/>
        <maxDRAC time="155.00" position="-4.82,-0.73" type="11" value="0.41" speed="7.93"/>
        <PET time="174.09" position="-4.82,-0.73" type="17" value="1.46" speed="4.15"/>
    </conflict>
    <conflict begin="163.90" end="202.30" ego="av56" foe="bg_r_S_in_N_out.4">
        <minTTC time="195.30" position="6.15,5.25" type="11" value="2.09" speed="2.81"/>
        <maxDRAC time="195.20" position="6.15,5.25" type="11" value="0.45" speed="2.81"/>
        <PET time="198.00" position="6.15,5.25" type="17" value="0.77" speed="3.81"/>
    </conflict>
    <conflict begin="163.90" end="206.80" ego="bg_r_S_in_N_out.4" foe="av56">
        <minTTC time="195.30" position="6.15,5.25" type="10" value="2.09" speed="5.29"/>
        <maxDRAC time="195.20" position="6.15,5.25" type="10" value="0.45" speed="5.12"/>
        <PET time="198.00" position="6.15,5.25" type="17" value="0.77" speed="12.83"/>
    </conflict>
    <conflict begin="188.20" end="212.00" ego="av56" foe="av64">
        <minTTC time="199.50" position="-5.25,6.17" type="10" value="3.37" speed="3.32"/>
        <maxDRAC time="195.00" position="-5.25,6.18" type="10" value="0.81" speed="2.76"/>
        <PET time="203.36" position="-5.25,6.17" type="17" value="1.37" speed="8.30"/>
    </conflict>
    <conflict begin="188.20" end="207.10" ego="av64" foe="av56">
        <minTTC time="199.50" position="-5.25,6.17" type="11" value="3.37" speed="1.19"/>
        <maxDRAC time="195.00" position="-5.25,6.18" type="11" value="0.81" speed="4.45"/>
        <PET time="203.36" position="-5.25,6.17" type="17" value="1.37" speed="4.69"/>
    </conflict>
    <conflict begin="187.80" end="229.10" ego="bg_r_S_in_N_out.5" foe="bg_r_N_in_E_out.5">
        <minTTC time="202.60" position="5.25,-1.87" type="11" value="16.36" speed="2.00"/>
        <maxDRAC time="188.60" position="0.25,3.03" type="10" value="0.79" speed="2.71"/>
        <PET time="225.37" position="5.25,-1.87" type="17" value="1.28" speed="7.89"/>
    </conflict>
    <conflict begin="187.80" end="232.10" ego="bg_r_N_in_E_out.5" foe="bg_r_S_in_N_out.5">
        <minTTC time="202.60" position="5.25,-1.87" type="10" value="16.36" speed="1.47"/>
        <maxDRAC time="188.60" position="0.25,3.03" type="11" value="0.79" speed="11.02"/>
        <PET time="225.37" position="5.25,-1.87" type="17" value="1.28" speed="11.94"/>
    </conflict>
    <conflict begin="192.60" end="248.50" ego="bg_r_E_in_W_out.5" foe="bg_r_N_in_S_out.5">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="220.50" position="-0.85,1.75" type="11" value="0.25" speed="3.63"/>
        <PET time="241.55" position="-1.75,2.65" type="17" value="1.31" speed="12.32"/>
    </conflict>
    <conflict begin="192.60" end="245.70" ego="bg_r_N_in_S_out.5" foe="bg_r_E_in_W_out.5">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="220.50" position="-0.85,1.75" type="10" value="0.25" speed="0.91"/>
        <PET time="241.55" position="-1.75,2.65" type="17" value="1.31" speed="7.54"/>
    </conflict>
    <conflict begin="226.40" end="253.40" ego="bg_r_S_in_N_out.6" foe="bg_r_W_in_E_out.6">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="230.30" position="5.25,-2.65" type="11" value="0.18" speed="6.85"/>
        <PET time="248.41" position="4.35,-5.25" type="17" value="1.37" speed="11.37"/>
    </conflict>
    <conflict begin="226.40" end="253.40" ego="bg_r_W_in_E_out.6" foe="bg_r_S_in_N_out.6">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="230.30" position="5.25,-2.65" type="10" value="0.18" speed="0.65"/>
        <PET time="248.41" position="4.35,-5.25" type="17" value="1.37" speed="9.06"/>
    </conflict>
    <conflict begin="241.50" end="265.00" ego="bg_r_N_in_E_out.6" foe="av84">
        <minTTC time="253.80" position="5.25,-1.87" type="10" value="2.76" speed="3.99"/>
        <maxDRAC time="241.80" position="4.28,-0.45" type="11" value="0.44" speed="3.68"/>
        <PET time="257.61" position="5.25,-1.87" type="17" value="1.31" speed="13.33"/>
    </conflict>
    <conflict begin="241.50" end="261.30" ego="av84" foe="bg_r_N_in_E_out.6">
        <minTTC time="253.80" position="5.25,-1.87" type="11" value="2.76" speed="1.37"/>
        <maxDRAC time="241.80" position="4.28,-0.45" type="10" value="0.44" speed="8.30"/>
        <PET time="257.61" position="5.25,-1.87" type="17" value="1.31" speed="6.20"/>
    </conflict>
    <conflict begin="224.20" end="277.30" ego="av70" foe="bg_r_E_in_W_out.6">
        <minTTC time="268.10" position="1.90,5.25" type="12" value="8.55" speed="3.74"/>
        <maxDRAC time="224.70" position="1.90,5.25" type="10" value="0.33" speed="1.41"/>
        <PET time="270.46" position="1.90,5.25" type="17" value="1.49" speed="8.27"/>
    </conflict>
    <conflict begin="224.20" end="274.10" ego="bg_r_E_in_W_out.6" foe="av70">
        <minTTC time="268.10" position="1.90,5.25" type="13" value="8.55" speed="0.90"/>
        <maxDRAC time="224.70" position="1.90,5.25" type="11" value="0.33" speed="6.53"/>
        <PET time="270.46" position="1.90,5.25" type="17" value="1.49" speed="7.45"/>
    </conflict>
    <conflict begin="224.20" end="280.90" ego="bg_r_E_in_W_out.6" foe="bg_r_N_in_S_out.6">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="224.90" position="-1.75,6.15" type="10" value="0.80" speed="6.30"/>
        <PET time="273.30" position="-1.75,6.15" type="17" value="1.46" speed="13.74"/>
    </conflict>
    <conflict begin="224.20" end="277.30" ego="bg_r_N_in_S_out.6" foe="bg_r_E_in_W_out.6">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="224.90" position="-1.75,6.15" type="11" value="0.80" speed="8.37"/>
        <PET time="273.30" position="-1.75,6.15" type="17" value="1.46" speed="6.74"/>
    </conflict>
    <conflict begin="259.40" end="291.80" ego="bg_r_W_in_N_out.6" foe="av90">
        <minTTC time="263.90" position="-0.83,2.17" type="11" value="8.46" speed="1.60"/>
        <maxDRAC time="262.60" position="-0.73,4.82" type="10" value="0.62" speed="1.11"/>
        <PET time="283.53" position="-0.73,4.82" type="17" value="1.40" speed="13.74"/>
    </conflict>
    <conflict begin="263.40" end="294.30" ego="bg_r_N_in_S_out.7" foe="bg_r_E_in_W_out.7">
        <minTTC time="271.90" position="-4.35,5.25" type="10" value="16.29" speed="1.66"/>
        <maxDRAC time="263.60" position="-5.25,6.15" type="11" value="0.55" speed="8.10"/>
        <PET time="288.53" position="-4.35,5.25" type="17" value="1.24" speed="10.99"/>
    </conflict>
    <conflict begin="263.40" end="297.30" ego="bg_r_N_in_S_out.7" foe="bg_r_W_in_E_out.7">
        <minTTC time="264.30" position="-5.25,-0.85" type="11" value="6.72" speed="8.04"/>
        <maxDRAC time="264.70" position="-5.25,-0.85" type="11" value="0.64" speed="8.05"/>
        <PET time="289.65" position="-6.15,-1.75" type="17" value="1.46" speed="12.88"/>
    </conflict>
    <conflict begin="263.40" end="293.60" ego="bg_r_E_in_W_out.7" foe="bg_r_N_in_S_out.7">
        <minTTC time="271.90" position="-4.35,5.25" type="11" value="16.29" speed="2.24"/>
        <maxDRAC time="263.60" position="-5.25,6.15" type="10" value="0.55" speed="5.83"/>
        <PET time="288.53" position="-4.35,5.25" type="17" value="1.24" speed="9.50"/>
    </conflict>
    <conflict begin="259.40" end="287.50" ego="av90" foe="bg_r_W_in_N_out.6">
        <minTTC time="263.90" position="-0.83,2.17" type="10" value="8.46" speed="4.51"/>
        <maxDRAC time="262.60" position="-0.73,4.82" type="11" value="0.62" speed="7.71"/>
        <PET time="283.53" position="-0.73,4.82" type="17" value="1.40" speed="3.48"/>
    </conflict>
    <conflict begin="263.40" end="293.60" ego="bg_r_W_in_E_out.7" foe="bg_r_N_in_S_out.7">
        <minTTC time="264.30" position="-5.25,-0.85" type="10" value="6.72" speed="1.92"/>
        <maxDRAC time="264.70" position="-5.25,-0.85" type="10" value="0.64" speed="1.71"/>
        <PET time="289.65" position="-6.15,-1.75" type="17" value="1.46" speed="6.58"/>
    </conflict>
    <conflict begin="282.60" end="306.30" ego="av98" foe="av87">
        <minTTC time="297.90" position="-0.45,-4.28" type="12" value="3.24" speed="1.54"/>
        <maxDRAC time="297.80" position="-0.45,-4.28" type="12" value="0.34" speed="1.86"/>
        <PET time="300.08" position="-0.45,-4.28" type="17" value="0.93" speed="4.41"/>
    </conflict>
    <conflict begin="282.60" end="310.80" ego="av98" foe="av97">
        <minTTC time="295.80" position="4.32,-5.25" type="11" value="2.47" speed="2.43"/>
        <maxDRAC time="284.60" position="5.25,-6.18" type="10" value="1.04" speed="8.19"/>
        <PET time="301.99" position="5.25,-6.17" type="17" value="0.70" speed="8.22"/>
    </conflict>
    <conflict begin="282.60" end="306.40" ego="av87" foe="av98">
        <minTTC time="297.90" position="-0.45,-4.28" type="13" value="3.24" speed="1.67"/>
        <maxDRAC time="297.80" position="-0.45,-4.28" type="13" value="0.34" speed="1.95"/>
        <PET time="300.08" position="-0.45,-4.28" type="17" value="0.93" speed="6.94"/>
    </conflict>
    <conflict begin="282.60" end="306.40" ego="av97" foe="av98">
        <minTTC time="295.80" position="4.32,-5.25" type="10" value="2.47" speed="0.81"/>
        <maxDRAC time="284.60" position="5.25,-6.18" type="11" value="1.04" speed="7.77"/>
        <PET time="301.99" position="5.25,-6.17" type="17" value="0.70" speed="4.50"/>
    </conflict>
    <conflict begin="288.60" end="315.80" ego="av96" foe="av100">
        <minTTC time="307.20" position="4.28,-0.45" type="11" value="1.71" speed="3.11"/>
        <maxDRAC time="307.30" position="4.28,-0.45" type="11" value="0.78" speed="2.88"/>
        <PET time="311.07" position="4.28,-0.45" type="17" value="1.22" speed="6.97"/>
    </conflict>
    <conflict begin="288.60" end="317.40" ego="av100" foe="av96">
        <minTTC time="307.20" position="4.28,-0.45" type="10" value="1.71" speed="2.28"/>
        <maxDRAC time="307.30" position="4.28,-0.45" type="10" value="0.78" speed="2.50"/>
        <PET time="311.07" position="4.28,-0.45" type="17" value="1.22" speed="8.29"/>
    </conflict>
    <conflict begin="258.50" end="324.10" ego="bg_r_E_in_S_out.7" foe="bg_r_S_in_W_out.6">
        <minTTC time="286.30" position="0.73,-4.82" type="10" value="14.67" speed="1.60"/>
        <maxDRAC time="258.60" position="0.81,-2.19" type="11" value="0.20" speed="8.39"/>
        <PET time="316.90" position="0.73,-4.82" type="17" value="1.46" speed="13.19"/>
    </conflict>
    <conflict begin="258.50" end="320.80" ego="bg_r_S_in_W_out.6" foe="bg_r_E_in_S_out.7">
        <minTTC time="286.30" position="0.73,-4.82" type="11" value="14.67" speed="1.43"/>
        <maxDRAC time="258.60" position="0.81,-2.19" type="10" value="0.20" speed="0.65"/>
        <PET time="316.90" position="0.73,-4.82" type="17" value="1.46" speed="7.03"/>
    </conflict>
    <conflict begin="294.30" end="332.90" ego="bg_r_N_in_E_out.8" foe="bg_r_E_in_S_out.8">
        <minTTC time="294.30" position="2.19,0.81" type="11" value="4.33" speed="13.67"/>
        <maxDRAC time="294.80" position="2.19,0.81" type="11" value="0.94" speed="12.50"/>
        <PET time="325.76" position="4.82,0.73" type="17" value="1.41" speed="13.27"/>
    </conflict>
    <conflict begin="294.30" end="329.70" ego="bg_r_E_in_S_out.8" foe="bg_r_N_in_E_out.8">
        <minTTC time="294.30" position="2.19,0.81" type="10" value="4.33" speed="13.35"/>
        <maxDRAC time="294.80" position="2.19,0.81" type="10" value="0.94" speed="13.28"/>
        <PET time="325.76" position="4.82,0.73" type="17" value="1.41" speed="7.13"/>
    </conflict>
    <conflict begin="330.70" end="348.10" ego="bg_r_W_in_E_out.9" foe="av103">
        <minTTC time="342.40" position="-1.90,-5.25" type="13" value="4.05" speed="1.94"/>
        <maxDRAC time="334.20" position="-1.90,-5.25" type="11" value="0.65" speed="8.54"/>
        <PET time="344.34" position="-1.90,-5.25" type="17" value="1.45" speed="7.95"/>
    </conflict>
    <conflict begin="330.70" end="351.10" ego="av103" foe="bg_r_W_in_E_out.9">
        <minTTC time="342.40" position="-1.90,-5.25" type="12" value="4.05" speed="4.97"/>
        <maxDRAC time="334.20" position="-1.90,-5.25" type="10" value="0.65" speed="0.84"/>
        <PET time="344.34" position="-1.90,-5.25" type="17" value="1.45" speed="7.88"/>
    </conflict>
    <conflict begin="330.80" end="360.90" ego="bg_r_E_in_S_out.9" foe="bg_r_S_in_W_out.7">
        <minTTC time="350.20" position="0.73,-4.82" type="10" value="2.05" speed="3.92"/>
        <maxDRAC time="350.20" position="0.73,-4.82" type="10" value="0.99" speed="3.92"/>
        <PET time="353.83" position="0.73,-4.82" type="17" value="1.37" speed="12.56"/>
    </conflict>
    <conflict begin="330.80" end="357.80" ego="bg_r_S_in_W_out.7" foe="bg_r_E_in_S_out.9">
        <minTTC time="350.20" position="0.73,-4.82" type="11" value="2.05" speed="4.13"/>
        <maxDRAC time="350.20" position="0.73,-4.82" type="11" value="0.99" speed="4.13"/>
        <PET time="353.83" position="0.73,-4.82" type="17" value="1.37" speed="7.18"/>
    </conflict>
    <conflict begin="367.30" end="373.20" ego="bg_r_E_in_S_out.10" foe="bg_r_W_in_E_out.10">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="367.70" position="-1.87,-5.25" type="10" value="3.05" speed="11.54"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="366.60" end="373.20" ego="bg_r_N_in_E_out.10" foe="bg_r_W_in_N_out.10">
        <minTTC time="368.70" position="-0.81,2.19" type="10" value="2.70" speed="13.05"/>
        <maxDRAC time="368.80" position="-0.73,4.82" type="11" value="3.35" speed="12.65"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="366.20" end="373.20" ego="bg_r_N_in_S_out.10" foe="bg_r_W_in_E_out.10">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="367.70" position="-6.15,-5.25" type="10" value="3.74" speed="13.76"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="367.80" end="373.20" ego="bg_r_S_in_W_out.10" foe="bg_r_W_in_N_out.10">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="369.20" position="-4.82,-0.73" type="10" value="3.19" speed="11.50"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="366.20" end="373.20" ego="bg_r_W_in_E_out.10" foe="bg_r_N_in_S_out.10">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="367.70" position="-6.15,-5.25" type="11" value="3.74" speed="13.99"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="367.30" end="373.20" ego="bg_r_W_in_E_out.10" foe="bg_r_E_in_S_out.10">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="367.70" position="-1.87,-5.25" type="11" value="3.05" speed="13.99"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="366.60" end="373.20" ego="bg_r_W_in_N_out.10" foe="bg_r_N_in_E_out.10">
        <minTTC time="368.70" position="-0.81,2.19" type="11" value="2.70" speed="12.74"/>
        <maxDRAC time="368.80" position="-0.73,4.82" type="10" value="3.35" speed="12.70"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="367.80" end="373.20" ego="bg_r_W_in_N_out.10" foe="bg_r_S_in_W_out.10">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="369.20" position="-4.82,-0.73" type="11" value="3.19" speed="12.34"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
</SSMLog>
