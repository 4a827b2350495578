<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-17T09:42:48.786662+00:00 by Eclipse SUMO libsumo 1.28.0
<libsumoConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/libsumoConfiguration.xsd">

    <input>
        <net-file value="/tmp/wtcmp/networks/intersection.net.xml"/>
        <route-files value="/tmp/wtcmp/routes/intersection.rou.xml,/tmp/mach3-sumo-qfv0r8mk/intersection.background.rou.xml"/>
    </input>

    <output>
        <queue-output value="/tmp/wtcmp/evaluation/compare/intersection/mach3/sumo/seed2.queue.xml"/>
        <queue-output.aggregation value="60"/>
        <queue-output.percentile value="95"/>
        <tripinfo-output value="/tmp/wtcmp/evaluation/compare/intersection/mach3/sumo/seed2.tripinfo.xml"/>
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
        <device.ssm.file value="/tmp/wtcmp/evaluation/compare/intersection/mach3/sumo/seed2.ssm.xml"/>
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
    <conflict begin="43.60" end="60.90" ego="bg_r_E_in_W_out.1" foe="bg_r_N_in_S_out.1">
        <minTTC time="50.90" position="-4.35,1.75" type="11" value="3.54" speed="5.15"/>
        <maxDRAC time="44.70" position="-5.25,6.15" type="10" value="3.55" speed="9.48"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="42.20" end="59.50" ego="av12" foe="bg_r_N_in_S_out.1">
        <minTTC time="44.40" position="-4.35,5.25" type="11" value="2.34" speed="6.73"/>
        <maxDRAC time="44.50" position="-5.25,6.18" type="10" value="3.59" speed="6.89"/>
        <PET time="51.07" position="-5.25,6.18" type="17" value="3.28" speed="8.30"/>
    </conflict>
    <conflict begin="42.20" end="52.90" ego="bg_r_N_in_S_out.1" foe="av12">
        <minTTC time="44.40" position="-4.35,5.25" type="10" value="2.34" speed="13.42"/>
        <maxDRAC time="44.50" position="-5.25,6.18" type="11" value="3.59" speed="13.03"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="43.60" end="66.40" ego="bg_r_N_in_S_out.1" foe="bg_r_E_in_W_out.1">
        <minTTC time="50.90" position="-4.35,1.75" type="10" value="3.54" speed="2.20"/>
        <maxDRAC time="44.70" position="-5.25,6.15" type="11" value="3.55" speed="12.13"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="69.60" end="85.50" ego="av23" foe="bg_r_W_in_N_out.1">
        <minTTC time="85.30" position="1.87,5.25" type="13" value="0.08" speed="3.09"/>
        <maxDRAC time="85.30" position="1.87,5.25" type="13" value="11.67" speed="3.09"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="66.60" end="92.30" ego="bg_r_S_in_N_out.1" foe="av22">
        <minTTC time="76.00" position="5.25,11.00" type="6" value="1.47" speed="6.71"/>
        <maxDRAC time="76.00" position="5.25,11.00" type="6" value="2.28" speed="6.71"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="66.60" end="92.30" ego="av22" foe="bg_r_S_in_N_out.1">
        <minTTC time="76.00" position="5.25,11.00" type="7" value="1.47" speed="3.95"/>
        <maxDRAC time="76.00" position="5.25,11.00" type="7" value="2.28" speed="3.95"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="69.60" end="85.50" ego="bg_r_W_in_N_out.1" foe="av23">
        <minTTC time="85.30" position="1.87,5.25" type="12" value="0.08" speed="7.68"/>
        <maxDRAC time="85.30" position="1.87,5.25" type="12" value="11.67" speed="7.68"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="78.10" end="107.80" ego="bg_r_W_in_E_out.2" foe="bg_r_S_in_N_out.2">
        <minTTC time="78.60" position="0.85,-1.75" type="11" value="3.74" speed="14.06"/>
        <maxDRAC time="78.60" position="0.85,-1.75" type="11" value="0.92" speed="14.06"/>
        <PET time="100.88" position="1.75,-2.65" type="17" value="1.34" speed="12.90"/>
    </conflict>
    <conflict begin="78.10" end="105.00" ego="bg_r_S_in_N_out.2" foe="bg_r_W_in_E_out.2">
        <minTTC time="78.60" position="0.85,-1.75" type="10" value="3.74" speed="13.93"/>
        <maxDRAC time="78.60" position="0.85,-1.75" type="10" value="0.92" speed="13.93"/>
        <PET time="100.88" position="1.75,-2.65" type="17" value="1.34" speed="7.64"/>
    </conflict>
    <conflict begin="99.50" end="111.80" ego="av34" foe="av30">
        <minTTC time="111.70" position="5.25,-6.17" type="13" value="0.07" speed="3.85"/>
        <maxDRAC time="111.70" position="5.25,-6.17" type="13" value="16.04" speed="3.85"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="99.50" end="111.80" ego="av30" foe="av34">
        <minTTC time="111.70" position="5.25,-6.17" type="12" value="0.07" speed="6.47"/>
        <maxDRAC time="111.70" position="5.25,-6.17" type="12" value="16.04" speed="6.47"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="81.00" end="110.60" ego="bg_r_S_in_N_out.2" foe="bg_r_E_in_W_out.2">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="81.00" position="1.75,4.35" type="11" value="0.63" speed="6.50"/>
        <PET time="103.69" position="2.65,1.75" type="17" value="1.32" speed="13.25"/>
    </conflict>
    <conflict begin="81.00" end="107.80" ego="bg_r_E_in_W_out.2" foe="bg_r_S_in_N_out.2">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="81.00" position="1.75,4.35" type="10" value="0.63" speed="8.40"/>
        <PET time="103.69" position="2.65,1.75" type="17" value="1.32" speed="7.63"/>
    </conflict>
    <conflict begin="101.90" end="116.80" ego="av19" foe="av35">
        <minTTC time="116.80" position="5.25,-1.90" type="12" value="0.03" speed="3.00"/>
        <maxDRAC time="116.40" position="5.25,-1.90" type="12" value="7.47" speed="1.69"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="113.80" end="116.80" ego="av19" foe="bg_r_E_in_S_out.3">
        <minTTC time="115.30" position="4.85,0.73" type="12" value="2.85" speed="1.24"/>
        <maxDRAC time="116.40" position="4.85,0.73" type="12" value="3.42" speed="1.69"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="102.40" end="116.80" ego="av35" foe="av19">
        <minTTC time="116.80" position="5.25,-1.90" type="13" value="0.03" speed="4.50"/>
        <maxDRAC time="116.40" position="5.25,-1.90" type="13" value="7.47" speed="5.79"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="114.10" end="116.80" ego="av35" foe="bg_r_E_in_S_out.3">
        <minTTC time="116.10" position="6.27,1.12" type="10" value="1.93" speed="5.51"/>
        <maxDRAC time="116.60" position="6.27,1.12" type="10" value="3.53" speed="5.65"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="120.40" end="133.90" ego="av40" foe="bg_r_N_in_S_out.3">
        <minTTC time="133.80" position="-5.25,-4.32" type="12" value="0.01" speed="2.31"/>
        <maxDRAC time="133.40" position="-5.25,-4.32" type="10" value="8.50" speed="2.40"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="114.10" end="116.80" ego="bg_r_E_in_S_out.3" foe="av19">
        <minTTC time="115.30" position="4.85,0.73" type="13" value="2.85" speed="13.78"/>
        <maxDRAC time="116.40" position="4.85,0.73" type="13" value="3.42" speed="12.86"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="114.10" end="131.70" ego="bg_r_E_in_S_out.3" foe="av20">
        <minTTC time="125.60" position="4.85,0.73" type="13" value="9.08" speed="0.60"/>
        <maxDRAC time="116.90" position="4.85,0.73" type="11" value="3.06" speed="10.61"/>
        <PET time="127.83" position="4.85,0.73" type="17" value="1.68" speed="6.78"/>
    </conflict>
    <conflict begin="114.10" end="116.80" ego="bg_r_E_in_S_out.3" foe="av35">
        <minTTC time="116.10" position="6.27,1.12" type="11" value="1.93" speed="13.79"/>
        <maxDRAC time="116.60" position="6.27,1.12" type="11" value="3.53" speed="11.96"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="114.10" end="135.10" ego="av20" foe="bg_r_E_in_S_out.3">
        <minTTC time="125.60" position="4.85,0.73" type="12" value="9.08" speed="3.60"/>
        <maxDRAC time="116.90" position="4.85,0.73" type="10" value="3.06" speed="1.38"/>
        <PET time="127.83" position="4.85,0.73" type="17" value="1.68" speed="8.23"/>
    </conflict>
    <conflict begin="114.40" end="137.70" ego="bg_r_E_in_S_out.3" foe="bg_r_W_in_E_out.3">
        <minTTC time="115.30" position="-1.10,-1.75" type="10" value="3.61" speed="13.78"/>
        <maxDRAC time="116.40" position="3.03,-0.25" type="11" value="3.10" speed="12.86"/>
        <PET time="131.07" position="-1.10,-1.75" type="17" value="1.74" speed="12.43"/>
    </conflict>
    <conflict begin="114.40" end="135.10" ego="bg_r_W_in_E_out.3" foe="bg_r_E_in_S_out.3">
        <minTTC time="115.30" position="-1.10,-1.75" type="11" value="3.61" speed="13.17"/>
        <maxDRAC time="116.40" position="3.03,-0.25" type="10" value="3.10" speed="11.32"/>
        <PET time="131.07" position="-1.10,-1.75" type="17" value="1.74" speed="7.79"/>
    </conflict>
    <conflict begin="120.40" end="133.90" ego="bg_r_N_in_S_out.3" foe="av40">
        <minTTC time="133.80" position="-5.25,-4.32" type="13" value="0.01" speed="3.44"/>
        <maxDRAC time="133.40" position="-5.25,-4.32" type="11" value="8.50" speed="4.93"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="147.50" end="161.40" ego="av52" foe="av44">
        <minTTC time="161.00" position="5.25,-0.21" type="11" value="0.74" speed="3.42"/>
        <maxDRAC time="160.60" position="6.27,1.12" type="10" value="3.19" speed="3.65"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="147.50" end="161.40" ego="av52" foe="bg_r_N_in_E_out.2">
        <minTTC time="161.30" position="5.25,-1.87" type="13" value="0.06" speed="2.14"/>
        <maxDRAC time="161.30" position="5.25,-1.87" type="13" value="5.67" speed="2.14"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="127.80" end="167.00" ego="av44" foe="bg_r_N_in_E_out.2">
        <minTTC time="160.50" position="4.82,0.73" type="11" value="0.98" speed="2.48"/>
        <maxDRAC time="160.50" position="4.82,0.73" type="11" value="1.01" speed="2.48"/>
        <PET time="163.22" position="4.82,0.73" type="17" value="1.59" speed="4.67"/>
    </conflict>
    <conflict begin="147.50" end="169.80" ego="av47" foe="av51">
        <minTTC time="157.40" position="-5.25,6.17" type="12" value="0.46" speed="6.73"/>
        <maxDRAC time="157.40" position="-5.25,6.17" type="12" value="4.12" speed="6.73"/>
        <PET time="159.31" position="-5.25,6.17" type="17" value="1.07" speed="8.30"/>
    </conflict>
    <conflict begin="127.80" end="171.60" ego="bg_r_N_in_E_out.2" foe="av44">
        <minTTC time="160.50" position="4.82,0.73" type="10" value="0.98" speed="5.81"/>
        <maxDRAC time="160.50" position="4.82,0.73" type="10" value="1.01" speed="5.81"/>
        <PET time="163.22" position="4.82,0.73" type="17" value="1.59" speed="13.02"/>
    </conflict>
    <conflict begin="147.50" end="161.40" ego="bg_r_N_in_E_out.2" foe="av52">
        <minTTC time="161.30" position="5.25,-1.87" type="12" value="0.06" speed="7.28"/>
        <maxDRAC time="161.30" position="5.25,-1.87" type="12" value="5.67" speed="7.28"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="147.50" end="163.30" ego="av51" foe="av47">
        <minTTC time="157.40" position="-5.25,6.17" type="13" value="0.46" speed="3.77"/>
        <maxDRAC time="157.40" position="-5.25,6.17" type="13" value="4.12" speed="3.77"/>
        <PET time="159.31" position="-5.25,6.17" type="17" value="1.07" speed="2.39"/>
    </conflict>
    <conflict begin="147.50" end="161.40" ego="av44" foe="av52">
        <minTTC time="161.00" position="5.25,-0.21" type="10" value="0.74" speed="1.49"/>
        <maxDRAC time="160.60" position="6.27,1.12" type="11" value="3.19" speed="2.15"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="137.40" end="184.80" ego="av46" foe="av41">
        <minTTC time="184.00" position="0.83,-2.17" type="13" value="0.08" speed="2.26"/>
        <maxDRAC time="183.90" position="0.83,-2.17" type="13" value="6.39" speed="2.27"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="137.40" end="184.80" ego="av41" foe="av46">
        <minTTC time="184.00" position="0.83,-2.17" type="12" value="0.08" speed="1.07"/>
        <maxDRAC time="183.90" position="0.83,-2.17" type="12" value="6.39" speed="1.06"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="152.80" end="194.10" ego="bg_r_W_in_E_out.4" foe="bg_r_N_in_S_out.4">
        <minTTC time="157.40" position="-5.25,-4.35" type="10" value="6.13" speed="5.08"/>
        <maxDRAC time="155.10" position="-6.15,-5.25" type="11" value="0.72" speed="7.18"/>
        <PET time="188.96" position="-5.25,-4.35" type="17" value="1.25" speed="10.52"/>
    </conflict>
    <conflict begin="152.00" end="194.80" ego="bg_r_E_in_W_out.4" foe="bg_r_N_in_S_out.4">
        <minTTC time="159.40" position="-4.35,5.25" type="11" value="5.23" speed="6.34"/>
        <maxDRAC time="159.50" position="-4.35,5.25" type="11" value="0.57" speed="6.22"/>
        <PET time="189.67" position="-4.35,5.25" type="17" value="1.24" speed="9.45"/>
    </conflict>
    <conflict begin="152.10" end="195.50" ego="bg_r_E_in_W_out.4" foe="av45">
        <minTTC time="188.50" position="-1.11,6.24" type="10" value="1.41" speed="5.26"/>
        <maxDRAC time="188.50" position="-1.11,6.24" type="10" value="0.62" speed="5.26"/>
        <PET time="191.58" position="-1.11,6.24" type="17" value="1.63" speed="15.19"/>
    </conflict>
    <conflict begin="152.00" end="195.50" ego="bg_r_N_in_S_out.4" foe="bg_r_E_in_W_out.4">
        <minTTC time="159.40" position="-4.35,5.25" type="10" value="5.23" speed="1.74"/>
        <maxDRAC time="159.50" position="-4.35,5.25" type="10" value="0.57" speed="1.79"/>
        <PET time="189.67" position="-4.35,5.25" type="17" value="1.24" speed="10.68"/>
    </conflict>
    <conflict begin="152.80" end="194.10" ego="bg_r_N_in_S_out.4" foe="bg_r_W_in_E_out.4">
        <minTTC time="157.40" position="-5.25,-4.35" type="11" value="6.13" speed="3.93"/>
        <maxDRAC time="155.10" position="-6.15,-5.25" type="10" value="0.72" speed="3.64"/>
        <PET time="188.96" position="-5.25,-4.35" type="17" value="1.25" speed="9.37"/>
    </conflict>
    <conflict begin="152.10" end="195.50" ego="av45" foe="bg_r_E_in_W_out.4">
        <minTTC time="188.50" position="-1.11,6.24" type="11" value="1.41" speed="2.27"/>
        <maxDRAC time="188.50" position="-1.11,6.24" type="11" value="0.62" speed="2.27"/>
        <PET time="191.58" position="-1.11,6.24" type="17" value="1.63" speed="4.14"/>
    </conflict>
    <conflict begin="163.80" end="208.60" ego="av56" foe="av55">
        <minTTC time="196.40" position="-5.25,6.17" type="10" value="1.46" speed="5.41"/>
        <maxDRAC time="196.30" position="-5.25,6.17" type="10" value="0.56" speed="5.29"/>
        <PET time="199.96" position="-5.25,6.17" type="17" value="2.10" speed="8.30"/>
    </conflict>
    <conflict begin="159.80" end="208.60" ego="av43" foe="av55">
        <minTTC time="196.50" position="-4.28,0.45" type="11" value="6.14" speed="1.91"/>
        <maxDRAC time="198.60" position="-4.28,0.45" type="11" value="0.48" speed="3.21"/>
        <PET time="202.94" position="-4.28,0.45" type="17" value="0.42" speed="6.59"/>
    </conflict>
    <conflict begin="159.80" end="209.30" ego="av55" foe="av43">
        <minTTC time="196.50" position="-4.28,0.45" type="10" value="6.14" speed="3.84"/>
        <maxDRAC time="198.60" position="-4.28,0.45" type="10" value="0.48" speed="1.28"/>
        <PET time="202.94" position="-4.28,0.45" type="17" value="0.42" speed="8.22"/>
    </conflict>
    <conflict begin="163.80" end="202.90" ego="av55" foe="av56">
        <minTTC time="196.40" position="-5.25,6.17" type="11" value="1.46" speed="3.90"/>
        <maxDRAC time="196.30" position="-5.25,6.17" type="11" value="0.56" speed="3.91"/>
        <PET time="199.96" position="-5.25,6.17" type="17" value="2.10" speed="4.44"/>
    </conflict>
    <conflict begin="188.10" end="223.00" ego="av62" foe="bg_r_E_in_W_out.5">
        <minTTC time="222.90" position="5.25,0.85" type="13" value="0.04" speed="2.82"/>
        <maxDRAC time="222.90" position="5.25,0.85" type="13" value="35.16" speed="2.82"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="177.00" end="223.30" ego="av60" foe="av48">
        <minTTC time="215.40" position="4.28,-0.45" type="12" value="1.71" speed="3.51"/>
        <maxDRAC time="215.40" position="4.28,-0.45" type="12" value="0.48" speed="3.51"/>
        <PET time="216.51" position="4.28,-0.45" type="17" value="0.30" speed="0.00"/>
    </conflict>
    <conflict begin="177.00" end="226.10" ego="av48" foe="av60">
        <minTTC time="215.40" position="4.28,-0.45" type="13" value="1.71" speed="1.65"/>
        <maxDRAC time="215.40" position="4.28,-0.45" type="13" value="0.48" speed="1.65"/>
        <PET time="216.51" position="4.28,-0.45" type="17" value="0.30" speed="5.87"/>
    </conflict>
    <conflict begin="207.80" end="233.10" ego="av73" foe="av58">
        <minTTC time="233.00" position="-4.33,5.25" type="13" value="0.08" speed="3.33"/>
        <maxDRAC time="232.80" position="-4.33,5.25" type="13" value="5.13" speed="3.09"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="207.80" end="233.10" ego="av58" foe="av73">
        <minTTC time="233.00" position="-4.33,5.25" type="12" value="0.08" speed="0.03"/>
        <maxDRAC time="232.80" position="-4.33,5.25" type="12" value="5.13" speed="0.02"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="188.10" end="223.00" ego="bg_r_E_in_W_out.5" foe="av62">
        <minTTC time="222.90" position="5.25,0.85" type="12" value="0.04" speed="0.87"/>
        <maxDRAC time="222.90" position="5.25,0.85" type="12" value="35.16" speed="0.87"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="229.10" end="290.50" ego="av82" foe="av78">
        <minTTC time="285.10" position="6.17,5.25" type="13" value="0.23" speed="2.87"/>
        <maxDRAC time="285.00" position="6.17,5.25" type="13" value="6.00" speed="3.47"/>
        <PET time="286.17" position="6.17,5.25" type="17" value="0.74" speed="5.03"/>
    </conflict>
    <conflict begin="190.10" end="298.90" ego="bg_r_W_in_N_out.5" foe="bg_r_S_in_W_out.4">
        <minTTC time="210.90" position="-4.82,-0.73" type="11" value="26.52" speed="0.76"/>
        <maxDRAC time="192.20" position="-4.82,-0.73" type="11" value="0.35" speed="6.80"/>
        <PET time="291.65" position="-2.19,-0.81" type="17" value="1.38" speed="11.31"/>
    </conflict>
    <conflict begin="228.90" end="294.70" ego="av78" foe="av82">
        <minTTC time="285.10" position="6.17,5.25" type="12" value="0.23" speed="6.98"/>
        <maxDRAC time="285.00" position="6.17,5.25" type="12" value="6.00" speed="6.81"/>
        <PET time="286.17" position="6.17,5.25" type="17" value="0.74" speed="8.29"/>
    </conflict>
    <conflict begin="190.10" end="296.40" ego="bg_r_S_in_W_out.4" foe="bg_r_W_in_N_out.5">
        <minTTC time="210.90" position="-4.82,-0.73" type="10" value="26.52" speed="2.09"/>
        <maxDRAC time="192.20" position="-4.82,-0.73" type="10" value="0.35" speed="1.23"/>
        <PET time="291.65" position="-2.19,-0.81" type="17" value="1.38" speed="5.31"/>
    </conflict>
    <conflict begin="261.20" end="313.80" ego="bg_r_E_in_W_out.7" foe="bg_r_N_in_E_out.5">
        <minTTC time="299.20" position="0.18,5.25" type="11" value="77.74" speed="0.13"/>
        <maxDRAC time="297.90" position="-1.11,6.24" type="10" value="0.01" speed="0.11"/>
        <PET time="308.77" position="0.18,5.25" type="17" value="1.49" speed="8.11"/>
    </conflict>
    <conflict begin="226.50" end="315.40" ego="bg_r_S_in_N_out.6" foe="bg_r_W_in_E_out.6">
        <minTTC time="245.90" position="5.25,-2.65" type="11" value="104.61" speed="0.15"/>
        <maxDRAC time="231.50" position="5.25,-2.65" type="11" value="0.03" speed="3.99"/>
        <PET time="311.54" position="5.25,-2.65" type="17" value="1.19" speed="7.56"/>
    </conflict>
    <conflict begin="261.20" end="315.30" ego="bg_r_N_in_E_out.5" foe="bg_r_E_in_W_out.7">
        <minTTC time="299.20" position="0.18,5.25" type="10" value="77.74" speed="0.60"/>
        <maxDRAC time="297.90" position="-1.11,6.24" type="11" value="0.01" speed="0.81"/>
        <PET time="308.77" position="0.18,5.25" type="17" value="1.49" speed="9.60"/>
    </conflict>
    <conflict begin="223.10" end="318.20" ego="bg_r_W_in_E_out.6" foe="bg_r_S_in_N_out.5">
        <minTTC time="241.10" position="1.75,-2.65" type="10" value="163.92" speed="0.21"/>
        <maxDRAC time="223.50" position="0.85,-1.75" type="11" value="0.09" speed="9.95"/>
        <PET time="311.25" position="1.75,-2.65" type="17" value="1.30" speed="11.21"/>
    </conflict>
    <conflict begin="226.50" end="318.40" ego="bg_r_W_in_E_out.6" foe="bg_r_S_in_N_out.6">
        <minTTC time="245.90" position="5.25,-2.65" type="10" value="104.61" speed="0.40"/>
        <maxDRAC time="231.50" position="5.25,-2.65" type="10" value="0.03" speed="0.17"/>
        <PET time="311.54" position="5.25,-2.65" type="17" value="1.19" speed="11.32"/>
    </conflict>
    <conflict begin="223.10" end="315.40" ego="bg_r_S_in_N_out.5" foe="bg_r_W_in_E_out.6">
        <minTTC time="241.10" position="1.75,-2.65" type="11" value="163.92" speed="0.12"/>
        <maxDRAC time="223.50" position="0.85,-1.75" type="10" value="0.09" speed="0.15"/>
        <PET time="311.25" position="1.75,-2.65" type="17" value="1.30" speed="7.39"/>
    </conflict>
    <conflict begin="277.80" end="318.40" ego="av94" foe="bg_r_S_in_N_out.6">
        <minTTC time="312.90" position="6.15,5.25" type="13" value="0.43" speed="1.81"/>
        <maxDRAC time="312.90" position="6.15,5.25" type="13" value="1.23" speed="1.81"/>
        <PET time="314.36" position="6.15,5.25" type="17" value="0.97" speed="3.43"/>
    </conflict>
    <conflict begin="277.80" end="322.60" ego="bg_r_S_in_N_out.6" foe="av94">
        <minTTC time="312.90" position="6.15,5.25" type="12" value="0.43" speed="8.29"/>
        <maxDRAC time="312.90" position="6.15,5.25" type="12" value="1.23" speed="8.29"/>
        <PET time="314.36" position="6.15,5.25" type="17" value="0.97" speed="16.06"/>
    </conflict>
    <conflict begin="277.80" end="327.90" ego="av94" foe="bg_r_N_in_S_out.6">
        <minTTC time="297.10" position="-4.35,5.25" type="11" value="69.60" speed="0.36"/>
        <maxDRAC time="294.10" position="-5.25,6.18" type="10" value="0.28" speed="1.44"/>
        <PET time="320.21" position="-5.25,6.17" type="17" value="1.46" speed="8.30"/>
    </conflict>
    <conflict begin="227.30" end="331.30" ego="bg_r_N_in_E_out.6" foe="bg_r_W_in_N_out.6">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="227.30" position="-0.81,2.19" type="10" value="0.13" speed="1.35"/>
        <PET time="327.36" position="-0.73,4.82" type="17" value="1.44" speed="7.13"/>
    </conflict>
    <conflict begin="228.30" end="331.30" ego="bg_r_N_in_S_out.6" foe="bg_r_W_in_N_out.6">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="292.30" position="-6.24,-1.11" type="10" value="0.24" speed="2.13"/>
        <PET time="323.77" position="-6.24,-1.11" type="17" value="1.48" speed="13.28"/>
    </conflict>
    <conflict begin="277.80" end="323.80" ego="bg_r_N_in_S_out.6" foe="av94">
        <minTTC time="297.10" position="-4.35,5.25" type="10" value="69.60" speed="2.41"/>
        <maxDRAC time="294.10" position="-5.25,6.18" type="11" value="0.28" speed="4.04"/>
        <PET time="320.21" position="-5.25,6.17" type="17" value="1.46" speed="6.53"/>
    </conflict>
    <conflict begin="227.30" end="334.50" ego="bg_r_W_in_N_out.6" foe="bg_r_N_in_E_out.6">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="227.30" position="-0.81,2.19" type="11" value="0.13" speed="3.50"/>
        <PET time="327.36" position="-0.73,4.82" type="17" value="1.44" speed="13.46"/>
    </conflict>
    <conflict begin="228.30" end="327.90" ego="bg_r_W_in_N_out.6" foe="bg_r_N_in_S_out.6">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="292.30" position="-6.24,-1.11" type="11" value="0.24" speed="3.09"/>
        <PET time="323.77" position="-6.24,-1.11" type="17" value="1.48" speed="6.53"/>
    </conflict>
    <conflict begin="333.80" end="362.50" ego="bg_r_S_in_N_out.7" foe="bg_r_E_in_W_out.9">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="336.40" position="5.25,4.35" type="11" value="0.50" speed="4.37"/>
        <PET time="354.83" position="6.15,5.25" type="17" value="1.46" speed="13.47"/>
    </conflict>
    <conflict begin="265.40" end="365.10" ego="bg_r_N_in_E_out.7" foe="bg_r_W_in_N_out.7">
        <minTTC time="340.20" position="-0.73,4.82" type="11" value="35.90" speed="0.38"/>
        <maxDRAC time="342.20" position="-0.81,2.19" type="10" value="0.22" speed="0.69"/>
        <PET time="361.22" position="-0.73,4.82" type="17" value="1.45" speed="6.80"/>
    </conflict>
    <conflict begin="333.40" end="361.80" ego="bg_r_E_in_W_out.9" foe="av95">
        <minTTC time="336.90" position="-5.25,6.15" type="10" value="10.79" speed="5.21"/>
        <maxDRAC time="340.60" position="-4.32,5.25" type="11" value="0.84" speed="6.87"/>
        <PET time="356.62" position="-4.32,5.25" type="17" value="1.49" speed="9.16"/>
    </conflict>
    <conflict begin="333.80" end="358.40" ego="bg_r_E_in_W_out.9" foe="bg_r_S_in_N_out.7">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="336.40" position="5.25,4.35" type="10" value="0.50" speed="4.33"/>
        <PET time="354.83" position="6.15,5.25" type="17" value="1.46" speed="6.66"/>
    </conflict>
    <conflict begin="333.40" end="362.50" ego="av95" foe="bg_r_E_in_W_out.9">
        <minTTC time="336.90" position="-5.25,6.15" type="11" value="10.79" speed="3.62"/>
        <maxDRAC time="340.60" position="-4.32,5.25" type="10" value="0.84" speed="2.79"/>
        <PET time="356.62" position="-4.32,5.25" type="17" value="1.49" speed="8.30"/>
    </conflict>
    <conflict begin="265.40" end="368.40" ego="bg_r_W_in_N_out.7" foe="bg_r_N_in_E_out.7">
        <minTTC time="340.20" position="-0.73,4.82" type="10" value="35.90" speed="0.62"/>
        <maxDRAC time="342.20" position="-0.81,2.19" type="11" value="0.22" speed="3.45"/>
        <PET time="361.22" position="-0.73,4.82" type="17" value="1.45" speed="13.43"/>
    </conflict>
    <conflict begin="328.30" end="370.50" ego="av100" foe="bg_r_W_in_E_out.8">
        <minTTC time="370.40" position="5.25,-2.65" type="13" value="0.01" speed="4.53"/>
        <maxDRAC time="370.40" position="5.25,-2.65" type="13" value="49.92" speed="4.53"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="295.30" end="371.70" ego="bg_r_N_in_E_out.7" foe="bg_r_E_in_S_out.8">
        <minTTC time="322.50" position="4.82,0.73" type="10" value="25.96" speed="1.30"/>
        <maxDRAC time="295.40" position="4.82,0.73" type="10" value="0.23" speed="1.05"/>
        <PET time="364.54" position="4.82,0.73" type="17" value="1.49" speed="13.78"/>
    </conflict>
    <conflict begin="295.30" end="368.40" ego="bg_r_E_in_S_out.8" foe="bg_r_N_in_E_out.7">
        <minTTC time="322.50" position="4.82,0.73" type="11" value="25.96" speed="0.91"/>
        <maxDRAC time="295.40" position="4.82,0.73" type="11" value="0.23" speed="6.85"/>
        <PET time="364.54" position="4.82,0.73" type="17" value="1.49" speed="7.10"/>
    </conflict>
    <conflict begin="294.80" end="375.60" ego="bg_r_N_in_S_out.7" foe="bg_r_W_in_E_out.8">
        <minTTC time="358.50" position="-5.25,-0.85" type="11" value="13.56" speed="1.38"/>
        <maxDRAC time="358.60" position="-6.15,-1.75" type="10" value="0.42" speed="1.59"/>
        <PET time="370.43" position="-5.25,-0.85" type="17" value="1.32" speed="8.55"/>
    </conflict>
    <conflict begin="294.80" end="375.60" ego="bg_r_W_in_E_out.8" foe="bg_r_N_in_S_out.7">
        <minTTC time="358.50" position="-5.25,-0.85" type="10" value="13.56" speed="4.19"/>
        <maxDRAC time="358.60" position="-6.15,-1.75" type="11" value="0.42" speed="3.76"/>
        <PET time="370.43" position="-5.25,-0.85" type="17" value="1.32" speed="9.92"/>
    </conflict>
    <conflict begin="328.30" end="370.50" ego="bg_r_W_in_E_out.8" foe="av100">
        <minTTC time="370.40" position="5.25,-2.65" type="12" value="0.01" speed="8.17"/>
        <maxDRAC time="370.40" position="5.25,-2.65" type="12" value="49.92" speed="8.17"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="348.10" end="389.20" ego="av102" foe="bg_r_N_in_E_out.8">
        <minTTC time="387.70" position="5.25,-1.87" type="13" value="0.60" speed="2.40"/>
        <maxDRAC time="387.70" position="5.25,-1.87" type="13" value="1.25" speed="2.40"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="368.80" end="394.80" ego="bg_r_E_in_W_out.10" foe="bg_r_S_in_N_out.8">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="370.60" position="2.65,5.25" type="11" value="0.69" speed="10.39"/>
        <PET time="392.33" position="2.65,5.25" type="17" value="1.29" speed="7.84"/>
    </conflict>
    <conflict begin="348.10" end="389.20" ego="bg_r_N_in_E_out.8" foe="av102">
        <minTTC time="387.70" position="5.25,-1.87" type="12" value="0.60" speed="7.17"/>
        <maxDRAC time="387.70" position="5.25,-1.87" type="12" value="1.25" speed="7.17"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="368.80" end="394.80" ego="bg_r_S_in_N_out.8" foe="bg_r_E_in_W_out.10">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="370.60" position="2.65,5.25" type="10" value="0.69" speed="1.03"/>
        <PET time="392.33" position="2.65,5.25" type="17" value="1.29" speed="12.92"/>
    </conflict>
</SSMLog>
