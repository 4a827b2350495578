<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-20T01:01:19.929650+00:00 by Eclipse SUMO libsumo 1.28.0
<libsumoConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/libsumoConfiguration.xsd">

    <input>
        <net-file value="/work/main/networks/intersection.net.xml"/>
        <route-files value="/work/main/routes/intersection.rou.xml,/tmp/mach3-sumo-fvem473f/intersection.background.rou.xml"/>
    </input>

    <output>
        <queue-output value="/work/main/evaluation/compare/intersection/yield/sumo/seed2.queue.xml"/>
        <queue-output.aggregation value="60"/>
        <queue-output.percentile value="95"/>
        <tripinfo-output value="/work/main/evaluation/compare/intersection/yield/sumo/seed2.tripinfo.xml"/>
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
        <device.ssm.file value="/work/main/evaluation/compare/intersection/yield/sumo/seed2.ssm.xml"/>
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
    <conflict begin="37.80" end="52.50" ego="av11" foe="av12">
        <minTTC time="41.30" position="0.45,4.28" type="11" value="3.88" speed="8.30"/>
        <maxDRAC time="41.30" position="0.45,4.28" type="11" value="0.42" speed="8.30"/>
        <PET time="48.08" position="0.45,4.28" type="17" value="1.40" speed="8.26"/>
    </conflict>
    <conflict begin="37.80" end="53.90" ego="av12" foe="av11">
        <minTTC time="41.30" position="0.45,4.28" type="10" value="3.88" speed="8.30"/>
        <maxDRAC time="41.30" position="0.45,4.28" type="10" value="0.42" speed="8.30"/>
        <PET time="48.08" position="0.45,4.28" type="17" value="1.40" speed="8.30"/>
    </conflict>
    <conflict begin="42.20" end="52.50" ego="bg_r_N_in_S_out.1" foe="av12">
        <minTTC time="43.30" position="-5.25,6.17" type="11" value="2.91" speed="13.56"/>
        <maxDRAC time="44.50" position="-5.25,6.18" type="11" value="3.40" speed="13.04"/>
        <PET time="49.44" position="-5.25,6.18" type="17" value="2.01" speed="6.68"/>
    </conflict>
    <conflict begin="43.50" end="57.10" ego="bg_r_E_in_W_out.1" foe="bg_r_N_in_S_out.1">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="44.60" position="-5.25,6.15" type="10" value="3.61" speed="9.46"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="42.20" end="57.10" ego="av12" foe="bg_r_N_in_S_out.1">
        <minTTC time="43.30" position="-5.25,6.17" type="10" value="2.91" speed="8.27"/>
        <maxDRAC time="44.50" position="-5.25,6.18" type="10" value="3.40" speed="4.00"/>
        <PET time="49.44" position="-5.25,6.18" type="17" value="2.01" speed="8.30"/>
    </conflict>
    <conflict begin="43.80" end="57.10" ego="bg_r_S_in_W_out.1" foe="bg_r_N_in_S_out.1">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="44.50" position="-5.25,1.87" type="10" value="3.07" speed="13.03"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="42.70" end="61.70" ego="bg_r_E_in_S_out.1" foe="av13">
        <minTTC time="53.50" position="2.19,0.81" type="10" value="1.99" speed="2.56"/>
        <maxDRAC time="45.50" position="4.85,0.73" type="11" value="2.31" speed="11.35"/>
        <PET time="56.93" position="2.19,0.81" type="17" value="1.20" speed="11.18"/>
    </conflict>
    <conflict begin="42.70" end="59.10" ego="bg_r_E_in_S_out.1" foe="bg_r_S_in_N_out.1">
        <minTTC time="44.60" position="3.65,0.10" type="11" value="2.58" speed="12.68"/>
        <maxDRAC time="44.80" position="1.75,-3.60" type="10" value="3.13" speed="12.59"/>
        <PET time="54.83" position="3.65,0.10" type="17" value="1.71" speed="7.34"/>
    </conflict>
    <conflict begin="42.70" end="59.10" ego="bg_r_S_in_N_out.1" foe="bg_r_E_in_S_out.1">
        <minTTC time="44.60" position="3.65,0.10" type="10" value="2.58" speed="13.19"/>
        <maxDRAC time="44.80" position="1.75,-3.60" type="11" value="3.13" speed="12.29"/>
        <PET time="54.83" position="3.65,0.10" type="17" value="1.71" speed="13.12"/>
    </conflict>
    <conflict begin="45.80" end="65.90" ego="av16" foe="bg_r_S_in_W_out.1">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="51.00" position="-0.18,-5.25" type="11" value="1.43" speed="7.98"/>
        <PET time="61.71" position="1.12,-6.27" type="17" value="1.43" speed="8.30"/>
    </conflict>
    <conflict begin="43.50" end="61.40" ego="bg_r_N_in_S_out.1" foe="bg_r_E_in_W_out.1">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="44.60" position="-5.25,6.15" type="11" value="3.61" speed="12.59"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="43.80" end="63.90" ego="bg_r_N_in_S_out.1" foe="bg_r_S_in_W_out.1">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="44.50" position="-5.25,1.87" type="11" value="3.07" speed="13.04"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="55.40" end="67.90" ego="av18" foe="bg_r_N_in_E_out.1">
        <minTTC time="59.90" position="0.18,5.25" type="11" value="2.80" speed="8.30"/>
        <maxDRAC time="59.50" position="0.18,5.25" type="11" value="0.80" speed="8.30"/>
        <PET time="62.70" position="0.18,5.25" type="17" value="0.99" speed="8.30"/>
    </conflict>
    <conflict begin="45.80" end="65.90" ego="bg_r_S_in_W_out.1" foe="av16">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="51.00" position="-0.18,-5.25" type="10" value="1.43" speed="2.24"/>
        <PET time="61.71" position="1.12,-6.27" type="17" value="1.43" speed="6.59"/>
    </conflict>
    <conflict begin="42.70" end="61.70" ego="av13" foe="bg_r_E_in_S_out.1">
        <minTTC time="53.50" position="2.19,0.81" type="11" value="1.99" speed="2.81"/>
        <maxDRAC time="45.50" position="4.85,0.73" type="10" value="2.31" speed="3.92"/>
        <PET time="56.93" position="2.19,0.81" type="17" value="1.20" speed="7.59"/>
    </conflict>
    <conflict begin="61.80" end="76.20" ego="bg_r_W_in_N_out.1" foe="av19">
        <minTTC time="66.10" position="-0.83,2.17" type="11" value="3.54" speed="2.53"/>
        <maxDRAC time="66.20" position="-0.73,4.82" type="10" value="1.51" speed="2.70"/>
        <PET time="69.39" position="-0.73,4.82" type="17" value="0.36" speed="10.32"/>
    </conflict>
    <conflict begin="55.40" end="69.10" ego="bg_r_N_in_E_out.1" foe="av18">
        <minTTC time="59.90" position="0.18,5.25" type="10" value="2.80" speed="3.16"/>
        <maxDRAC time="59.50" position="0.18,5.25" type="10" value="0.80" speed="2.43"/>
        <PET time="62.70" position="0.18,5.25" type="17" value="0.99" speed="8.69"/>
    </conflict>
    <conflict begin="61.80" end="74.40" ego="av19" foe="bg_r_W_in_N_out.1">
        <minTTC time="66.10" position="-0.83,2.17" type="10" value="3.54" speed="8.07"/>
        <maxDRAC time="66.20" position="-0.73,4.82" type="11" value="1.51" speed="7.75"/>
        <PET time="69.39" position="-0.73,4.82" type="17" value="0.36" speed="8.30"/>
    </conflict>
    <conflict begin="79.90" end="92.70" ego="bg_r_S_in_W_out.2" foe="bg_r_W_in_E_out.2">
        <minTTC time="80.10" position="0.10,-3.65" type="11" value="4.64" speed="11.79"/>
        <maxDRAC time="80.30" position="-3.60,-1.75" type="10" value="3.07" speed="11.70"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="79.80" end="98.10" ego="bg_r_E_in_W_out.2" foe="bg_r_N_in_E_out.2">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="80.90" position="-1.11,6.24" type="10" value="3.47" speed="12.62"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="78.10" end="92.70" ego="bg_r_S_in_N_out.2" foe="bg_r_W_in_E_out.2">
        <minTTC time="79.90" position="0.85,-1.75" type="10" value="2.44" speed="13.98"/>
        <maxDRAC time="80.10" position="0.85,-1.75" type="10" value="1.96" speed="13.85"/>
        <PET time="88.51" position="1.75,-2.65" type="17" value="1.24" speed="7.58"/>
    </conflict>
    <conflict begin="78.10" end="95.40" ego="bg_r_W_in_E_out.2" foe="bg_r_S_in_N_out.2">
        <minTTC time="79.90" position="0.85,-1.75" type="11" value="2.44" speed="14.05"/>
        <maxDRAC time="80.10" position="0.85,-1.75" type="11" value="1.96" speed="13.50"/>
        <PET time="88.51" position="1.75,-2.65" type="17" value="1.24" speed="12.95"/>
    </conflict>
    <conflict begin="79.10" end="97.00" ego="bg_r_W_in_E_out.2" foe="bg_r_E_in_S_out.2">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="80.10" position="-1.10,-1.75" type="11" value="3.08" speed="13.50"/>
        <PET time="94.58" position="3.03,-0.25" type="17" value="7.55" speed="10.52"/>
    </conflict>
    <conflict begin="79.10" end="95.50" ego="bg_r_W_in_E_out.2" foe="bg_r_N_in_S_out.2">
        <minTTC time="83.80" position="-5.25,-0.85" type="10" value="2.32" speed="1.77"/>
        <maxDRAC time="80.40" position="-6.15,-1.75" type="11" value="3.56" speed="12.15"/>
        <PET time="94.08" position="-5.25,-0.85" type="17" value="7.71" speed="11.11"/>
    </conflict>
    <conflict begin="79.90" end="96.30" ego="bg_r_W_in_E_out.2" foe="bg_r_S_in_W_out.2">
        <minTTC time="80.10" position="0.10,-3.65" type="10" value="4.64" speed="13.50"/>
        <maxDRAC time="80.30" position="-3.60,-1.75" type="11" value="3.07" speed="12.60"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="87.80" end="100.40" ego="av30" foe="bg_r_N_in_S_out.2">
        <minTTC time="93.60" position="-6.15,-5.25" type="11" value="2.02" speed="4.89"/>
        <maxDRAC time="93.00" position="-6.15,-5.25" type="11" value="1.14" speed="5.69"/>
        <PET time="95.69" position="-6.15,-5.25" type="17" value="0.33" speed="7.60"/>
    </conflict>
    <conflict begin="79.10" end="95.80" ego="bg_r_S_in_N_out.2" foe="bg_r_E_in_S_out.2">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="80.20" position="1.75,-3.60" type="11" value="3.32" speed="13.48"/>
        <PET time="94.46" position="3.65,0.10" type="17" value="5.03" speed="13.86"/>
    </conflict>
    <conflict begin="79.10" end="98.10" ego="bg_r_E_in_S_out.2" foe="bg_r_N_in_E_out.2">
        <minTTC time="80.50" position="4.82,0.73" type="11" value="3.35" speed="11.79"/>
        <maxDRAC time="80.90" position="2.19,0.81" type="10" value="2.75" speed="11.80"/>
        <PET time="94.19" position="4.82,0.73" type="17" value="1.45" speed="7.28"/>
    </conflict>
    <conflict begin="79.10" end="95.40" ego="bg_r_E_in_S_out.2" foe="bg_r_S_in_N_out.2">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="80.20" position="1.75,-3.60" type="10" value="3.32" speed="11.88"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="79.10" end="92.70" ego="bg_r_E_in_S_out.2" foe="bg_r_W_in_E_out.2">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="80.10" position="-1.10,-1.75" type="10" value="3.08" speed="11.90"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="79.10" end="101.30" ego="bg_r_N_in_E_out.2" foe="bg_r_E_in_S_out.2">
        <minTTC time="80.50" position="4.82,0.73" type="10" value="3.35" speed="13.02"/>
        <maxDRAC time="80.90" position="2.19,0.81" type="11" value="2.75" speed="12.66"/>
        <PET time="94.19" position="4.82,0.73" type="17" value="1.45" speed="13.10"/>
    </conflict>
    <conflict begin="87.80" end="101.30" ego="av30" foe="bg_r_E_in_S_out.2">
        <minTTC time="94.60" position="-1.87,-5.25" type="11" value="2.15" speed="4.46"/>
        <maxDRAC time="93.00" position="-1.87,-5.25" type="11" value="0.87" speed="5.69"/>
        <PET time="96.36" position="-1.87,-5.25" type="17" value="0.08" speed="8.28"/>
    </conflict>
    <conflict begin="79.80" end="102.70" ego="bg_r_N_in_E_out.2" foe="bg_r_E_in_W_out.2">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="80.90" position="-1.11,6.24" type="11" value="3.47" speed="12.66"/>
        <PET time="100.40" position="0.18,5.25" type="17" value="8.52" speed="13.12"/>
    </conflict>
    <conflict begin="87.80" end="103.00" ego="av30" foe="bg_r_S_in_W_out.2">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="88.70" position="1.12,-6.27" type="10" value="0.83" speed="8.30"/>
        <PET time="98.81" position="1.12,-6.27" type="17" value="1.43" speed="8.30"/>
    </conflict>
    <conflict begin="79.10" end="92.70" ego="bg_r_N_in_S_out.2" foe="bg_r_W_in_E_out.2">
        <minTTC time="83.80" position="-5.25,-0.85" type="11" value="2.32" speed="8.22"/>
        <maxDRAC time="80.40" position="-6.15,-1.75" type="10" value="3.56" speed="9.74"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="79.80" end="103.90" ego="bg_r_E_in_W_out.2" foe="bg_r_W_in_N_out.2">
        <minTTC time="79.80" position="1.87,5.25" type="11" value="4.89" speed="12.03"/>
        <maxDRAC time="80.30" position="0.46,4.31" type="10" value="1.62" speed="11.76"/>
        <PET time="100.12" position="1.87,5.25" type="17" value="1.32" speed="7.78"/>
    </conflict>
    <conflict begin="79.80" end="106.90" ego="bg_r_W_in_N_out.2" foe="bg_r_E_in_W_out.2">
        <minTTC time="79.80" position="1.87,5.25" type="10" value="4.89" speed="13.47"/>
        <maxDRAC time="80.30" position="0.46,4.31" type="11" value="1.62" speed="12.81"/>
        <PET time="100.12" position="1.87,5.25" type="17" value="1.32" speed="13.56"/>
    </conflict>
    <conflict begin="87.80" end="103.00" ego="bg_r_E_in_S_out.2" foe="av30">
        <minTTC time="94.60" position="-1.87,-5.25" type="10" value="2.15" speed="5.55"/>
        <maxDRAC time="93.00" position="-1.87,-5.25" type="10" value="0.87" speed="2.22"/>
        <PET time="96.36" position="-1.87,-5.25" type="17" value="0.08" speed="10.09"/>
    </conflict>
    <conflict begin="87.80" end="103.00" ego="bg_r_N_in_S_out.2" foe="av30">
        <minTTC time="93.60" position="-6.15,-5.25" type="10" value="2.02" speed="5.92"/>
        <maxDRAC time="93.00" position="-6.15,-5.25" type="10" value="1.14" speed="4.75"/>
        <PET time="95.69" position="-6.15,-5.25" type="17" value="0.33" speed="11.82"/>
    </conflict>
    <conflict begin="87.80" end="103.00" ego="bg_r_S_in_W_out.2" foe="av30">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="88.70" position="1.12,-6.27" type="11" value="0.83" speed="3.87"/>
        <PET time="98.81" position="1.12,-6.27" type="17" value="1.43" speed="6.74"/>
    </conflict>
    <conflict begin="115.00" end="128.00" ego="bg_r_N_in_S_out.3" foe="bg_r_W_in_N_out.3">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="115.10" position="-3.65,-0.10" type="10" value="3.26" speed="10.92"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="115.70" end="131.30" ego="bg_r_E_in_W_out.3" foe="bg_r_N_in_E_out.3">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="115.90" position="-0.10,3.65" type="10" value="3.22" speed="12.35"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="113.90" end="131.30" ego="bg_r_W_in_N_out.3" foe="bg_r_N_in_E_out.3">
        <minTTC time="115.00" position="-0.73,4.82" type="10" value="2.72" speed="15.35"/>
        <maxDRAC time="115.20" position="-0.81,2.19" type="11" value="2.30" speed="14.45"/>
        <PET time="124.12" position="-0.73,4.82" type="17" value="1.46" speed="13.36"/>
    </conflict>
    <conflict begin="115.00" end="132.30" ego="bg_r_W_in_N_out.3" foe="bg_r_N_in_S_out.3">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="115.10" position="-3.65,-0.10" type="11" value="3.26" speed="14.90"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="115.30" end="130.30" ego="bg_r_W_in_N_out.3" foe="bg_r_S_in_W_out.3">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="115.40" position="-4.82,-0.73" type="11" value="3.36" speed="13.55"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="113.90" end="128.00" ego="bg_r_N_in_E_out.3" foe="bg_r_W_in_N_out.3">
        <minTTC time="115.00" position="-0.73,4.82" type="11" value="2.72" speed="14.39"/>
        <maxDRAC time="115.20" position="-0.81,2.19" type="10" value="2.30" speed="14.45"/>
        <PET time="124.12" position="-0.73,4.82" type="17" value="1.46" speed="6.81"/>
    </conflict>
    <conflict begin="114.00" end="133.90" ego="bg_r_N_in_E_out.3" foe="bg_r_S_in_N_out.3">
        <minTTC time="115.70" position="1.75,-1.10" type="10" value="2.41" speed="14.37"/>
        <maxDRAC time="115.90" position="0.25,3.03" type="11" value="3.06" speed="13.53"/>
        <PET time="127.29" position="1.75,-1.10" type="17" value="1.72" speed="12.74"/>
    </conflict>
    <conflict begin="115.70" end="135.70" ego="bg_r_N_in_E_out.3" foe="bg_r_E_in_W_out.3">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="115.90" position="-0.10,3.65" type="11" value="3.22" speed="13.53"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="114.00" end="131.30" ego="bg_r_S_in_N_out.3" foe="bg_r_N_in_E_out.3">
        <minTTC time="115.70" position="1.75,-1.10" type="11" value="2.41" speed="14.26"/>
        <maxDRAC time="115.90" position="0.25,3.03" type="10" value="3.06" speed="14.06"/>
        <PET time="127.29" position="1.75,-1.10" type="17" value="1.72" speed="7.91"/>
    </conflict>
    <conflict begin="114.40" end="133.90" ego="bg_r_S_in_N_out.3" foe="bg_r_W_in_E_out.3">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="116.00" position="1.75,-6.15" type="11" value="3.70" speed="13.63"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="125.80" end="139.40" ego="av42" foe="bg_r_W_in_E_out.3">
        <minTTC time="131.40" position="-5.25,-4.35" type="11" value="2.28" speed="8.25"/>
        <maxDRAC time="131.10" position="-5.25,-4.35" type="11" value="1.17" speed="8.27"/>
        <PET time="134.54" position="-5.25,-4.35" type="17" value="1.48" speed="8.30"/>
    </conflict>
    <conflict begin="114.40" end="139.40" ego="bg_r_E_in_S_out.3" foe="bg_r_W_in_E_out.3">
        <minTTC time="116.20" position="-1.87,-5.25" type="10" value="2.65" speed="13.74"/>
        <maxDRAC time="116.40" position="-0.46,-4.31" type="11" value="1.80" speed="12.84"/>
        <PET time="132.65" position="-1.87,-5.25" type="17" value="1.25" speed="13.11"/>
    </conflict>
    <conflict begin="114.40" end="136.50" ego="bg_r_W_in_E_out.3" foe="bg_r_E_in_S_out.3">
        <minTTC time="116.20" position="-1.87,-5.25" type="11" value="2.65" speed="13.17"/>
        <maxDRAC time="116.40" position="-0.46,-4.31" type="10" value="1.80" speed="13.16"/>
        <PET time="132.65" position="-1.87,-5.25" type="17" value="1.25" speed="7.70"/>
    </conflict>
    <conflict begin="114.40" end="133.90" ego="bg_r_W_in_E_out.3" foe="bg_r_S_in_N_out.3">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="116.00" position="1.75,-6.15" type="10" value="3.70" speed="13.23"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="125.80" end="139.40" ego="bg_r_W_in_E_out.3" foe="av42">
        <minTTC time="131.40" position="-5.25,-4.35" type="10" value="2.28" speed="3.36"/>
        <maxDRAC time="131.10" position="-5.25,-4.35" type="10" value="1.17" speed="2.67"/>
        <PET time="134.54" position="-5.25,-4.35" type="17" value="1.48" speed="10.92"/>
    </conflict>
    <conflict begin="115.30" end="128.00" ego="bg_r_S_in_W_out.3" foe="bg_r_W_in_N_out.3">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="115.40" position="-4.82,-0.73" type="10" value="3.36" speed="13.72"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="149.80" end="171.50" ego="bg_r_E_in_S_out.4" foe="av49">
        <minTTC time="160.50" position="0.83,-2.17" type="11" value="11.06" speed="0.96"/>
        <maxDRAC time="151.20" position="0.83,-2.17" type="11" value="1.94" speed="12.77"/>
        <PET time="164.60" position="0.73,-4.82" type="17" value="0.39" speed="10.85"/>
    </conflict>
    <conflict begin="149.80" end="166.30" ego="bg_r_E_in_S_out.4" foe="av50">
        <minTTC time="150.30" position="5.25,-0.18" type="10" value="2.59" speed="14.57"/>
        <maxDRAC time="151.20" position="6.27,1.12" type="11" value="2.14" speed="12.77"/>
        <PET time="162.09" position="6.27,1.12" type="17" value="1.47" speed="6.70"/>
    </conflict>
    <conflict begin="149.80" end="166.30" ego="av50" foe="bg_r_E_in_S_out.4">
        <minTTC time="150.30" position="5.25,-0.18" type="11" value="2.59" speed="5.76"/>
        <maxDRAC time="151.20" position="6.27,1.12" type="10" value="2.14" speed="2.33"/>
        <PET time="162.09" position="6.27,1.12" type="17" value="1.47" speed="8.30"/>
    </conflict>
    <conflict begin="152.70" end="169.10" ego="bg_r_W_in_E_out.4" foe="bg_r_N_in_S_out.4">
        <minTTC time="162.00" position="-6.15,-5.25" type="11" value="1.50" speed="5.41"/>
        <maxDRAC time="162.00" position="-6.15,-5.25" type="11" value="1.78" speed="5.41"/>
        <PET time="165.93" position="-6.15,-5.25" type="17" value="1.81" speed="6.83"/>
    </conflict>
    <conflict begin="149.80" end="169.60" ego="av49" foe="bg_r_E_in_S_out.4">
        <minTTC time="160.50" position="0.83,-2.17" type="10" value="11.06" speed="0.67"/>
        <maxDRAC time="151.20" position="0.83,-2.17" type="10" value="1.94" speed="2.62"/>
        <PET time="164.60" position="0.73,-4.82" type="17" value="0.39" speed="8.30"/>
    </conflict>
    <conflict begin="151.20" end="176.40" ego="bg_r_E_in_W_out.4" foe="av52">
        <minTTC time="164.90" position="6.17,1.75" type="11" value="4045.54" speed="0.00"/>
        <maxDRAC time="151.20" position="6.17,1.75" type="11" value="1.28" speed="12.70"/>
        <PET time="172.25" position="6.17,1.75" type="17" value="1.42" speed="6.67"/>
    </conflict>
    <conflict begin="152.70" end="176.40" ego="bg_r_W_in_E_out.4" foe="av52">
        <minTTC time="159.90" position="5.25,-6.15" type="10" value="8.39" speed="3.66"/>
        <maxDRAC time="165.00" position="5.25,-6.15" type="10" value="0.64" speed="2.53"/>
        <PET time="168.55" position="5.25,-6.15" type="17" value="0.11" speed="12.43"/>
    </conflict>
    <conflict begin="163.80" end="176.40" ego="av56" foe="av52">
        <minTTC time="169.00" position="6.18,5.25" type="11" value="3.82" speed="4.04"/>
        <maxDRAC time="168.10" position="6.18,5.25" type="11" value="0.76" speed="6.41"/>
        <PET time="171.50" position="6.17,5.25" type="17" value="0.24" speed="6.65"/>
    </conflict>
    <conflict begin="153.80" end="174.80" ego="av49" foe="bg_r_W_in_N_out.4">
        <minTTC time="157.60" position="-4.85,-0.73" type="10" value="4.02" speed="3.74"/>
        <maxDRAC time="157.20" position="-4.85,-0.73" type="10" value="0.87" speed="2.62"/>
        <PET time="167.54" position="-4.85,-0.73" type="17" value="1.40" speed="8.30"/>
    </conflict>
    <conflict begin="152.70" end="173.50" ego="bg_r_N_in_S_out.4" foe="bg_r_W_in_E_out.4">
        <minTTC time="162.00" position="-6.15,-5.25" type="10" value="1.50" speed="5.44"/>
        <maxDRAC time="162.00" position="-6.15,-5.25" type="10" value="1.78" speed="5.44"/>
        <PET time="165.93" position="-6.15,-5.25" type="17" value="1.81" speed="7.99"/>
    </conflict>
    <conflict begin="152.30" end="179.80" ego="bg_r_E_in_W_out.4" foe="bg_r_S_in_N_out.4">
        <minTTC time="160.60" position="2.65,1.75" type="11" value="28.89" speed="0.54"/>
        <maxDRAC time="152.30" position="1.75,0.85" type="10" value="0.79" speed="10.27"/>
        <PET time="175.45" position="1.75,0.85" type="17" value="1.48" speed="11.92"/>
    </conflict>
    <conflict begin="153.80" end="171.50" ego="bg_r_W_in_N_out.4" foe="av49">
        <minTTC time="157.60" position="-4.85,-0.73" type="11" value="4.02" speed="6.80"/>
        <maxDRAC time="157.20" position="-4.85,-0.73" type="11" value="0.87" speed="7.25"/>
        <PET time="167.54" position="-4.85,-0.73" type="17" value="1.40" speed="7.12"/>
    </conflict>
    <conflict begin="159.80" end="183.50" ego="bg_r_W_in_S_out.4" foe="av55">
        <minTTC time="171.00" position="-6.07,-7.55" type="3" value="0.61" speed="5.97"/>
        <maxDRAC time="170.70" position="-5.25,-11.00" type="6" value="4.00" speed="5.54"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="152.30" end="179.80" ego="bg_r_S_in_N_out.4" foe="bg_r_E_in_W_out.4">
        <minTTC time="160.60" position="2.65,1.75" type="10" value="28.89" speed="0.69"/>
        <maxDRAC time="152.30" position="1.75,0.85" type="11" value="0.79" speed="8.94"/>
        <PET time="175.45" position="1.75,0.85" type="17" value="1.48" speed="8.79"/>
    </conflict>
    <conflict begin="151.20" end="179.80" ego="av52" foe="bg_r_E_in_W_out.4">
        <minTTC time="164.90" position="6.17,1.75" type="10" value="4045.54" speed="3.12"/>
        <maxDRAC time="151.20" position="6.17,1.75" type="10" value="1.28" speed="6.21"/>
        <PET time="172.25" position="6.17,1.75" type="17" value="1.42" speed="8.30"/>
    </conflict>
    <conflict begin="152.70" end="173.50" ego="av52" foe="bg_r_W_in_E_out.4">
        <minTTC time="159.90" position="5.25,-6.15" type="11" value="8.39" speed="1.17"/>
        <maxDRAC time="165.00" position="5.25,-6.15" type="11" value="0.64" speed="2.88"/>
        <PET time="168.55" position="5.25,-6.15" type="17" value="0.11" speed="6.65"/>
    </conflict>
    <conflict begin="163.80" end="179.00" ego="av52" foe="av56">
        <minTTC time="169.00" position="6.18,5.25" type="10" value="3.82" speed="3.79"/>
        <maxDRAC time="168.10" position="6.18,5.25" type="10" value="0.76" speed="1.37"/>
        <PET time="171.50" position="6.17,5.25" type="17" value="0.24" speed="8.30"/>
    </conflict>
    <conflict begin="159.80" end="183.50" ego="av55" foe="bg_r_W_in_S_out.4">
        <minTTC time="171.00" position="-6.07,-7.55" type="2" value="0.61" speed="8.00"/>
        <maxDRAC time="170.70" position="-5.25,-11.00" type="7" value="4.00" speed="7.60"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="168.40" end="189.20" ego="bg_r_S_in_W_out.4" foe="av58">
        <minTTC time="180.00" position="-5.25,1.87" type="12" value="0.64" speed="6.81"/>
        <maxDRAC time="179.90" position="-5.25,1.87" type="12" value="1.16" speed="6.80"/>
        <PET time="181.92" position="-5.25,1.87" type="17" value="1.27" speed="10.01"/>
    </conflict>
    <conflict begin="168.40" end="189.20" ego="av59" foe="av58">
        <minTTC time="180.20" position="-4.28,0.45" type="11" value="3.30" speed="4.88"/>
        <maxDRAC time="180.30" position="-5.25,1.90" type="10" value="1.64" speed="5.05"/>
        <PET time="183.60" position="-4.28,0.45" type="17" value="0.34" speed="8.30"/>
    </conflict>
    <conflict begin="168.40" end="189.50" ego="av58" foe="av59">
        <minTTC time="180.20" position="-4.28,0.45" type="10" value="3.30" speed="4.87"/>
        <maxDRAC time="180.30" position="-5.25,1.90" type="11" value="1.64" speed="4.03"/>
        <PET time="183.60" position="-4.28,0.45" type="17" value="0.34" speed="8.28"/>
    </conflict>
    <conflict begin="168.40" end="185.70" ego="av58" foe="bg_r_S_in_W_out.4">
        <minTTC time="180.00" position="-5.25,1.87" type="13" value="0.64" speed="5.40"/>
        <maxDRAC time="179.90" position="-5.25,1.87" type="13" value="1.16" speed="5.45"/>
        <PET time="181.92" position="-5.25,1.87" type="17" value="1.27" speed="6.57"/>
    </conflict>
    <conflict begin="186.50" end="204.90" ego="bg_r_W_in_E_out.5" foe="bg_r_S_in_N_out.5">
        <minTTC time="188.50" position="0.85,-5.25" type="11" value="2.39" speed="13.37"/>
        <maxDRAC time="188.90" position="0.85,-5.25" type="11" value="2.37" speed="11.82"/>
        <PET time="197.27" position="1.75,-6.15" type="17" value="1.40" speed="13.44"/>
    </conflict>
    <conflict begin="186.60" end="205.80" ego="bg_r_W_in_E_out.5" foe="bg_r_E_in_S_out.5">
        <minTTC time="188.60" position="-0.46,-4.31" type="10" value="2.95" speed="13.14"/>
        <maxDRAC time="188.70" position="-1.87,-5.25" type="11" value="3.04" speed="12.72"/>
        <PET time="201.62" position="-0.46,-4.31" type="17" value="6.09" speed="13.43"/>
    </conflict>
    <conflict begin="186.50" end="201.30" ego="bg_r_S_in_N_out.5" foe="bg_r_W_in_E_out.5">
        <minTTC time="188.50" position="0.85,-5.25" type="10" value="2.39" speed="12.97"/>
        <maxDRAC time="188.90" position="0.85,-5.25" type="10" value="2.37" speed="12.81"/>
        <PET time="197.27" position="1.75,-6.15" type="17" value="1.40" speed="6.60"/>
    </conflict>
    <conflict begin="186.60" end="201.30" ego="bg_r_E_in_S_out.5" foe="bg_r_W_in_E_out.5">
        <minTTC time="188.60" position="-0.46,-4.31" type="11" value="2.95" speed="12.83"/>
        <maxDRAC time="188.70" position="-1.87,-5.25" type="10" value="3.04" speed="12.72"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="187.10" end="207.50" ego="bg_r_E_in_S_out.5" foe="bg_r_N_in_E_out.5">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="189.20" position="4.82,0.73" type="11" value="3.33" speed="12.32"/>
        <PET time="203.26" position="2.19,0.81" type="17" value="1.74" speed="12.36"/>
    </conflict>
    <conflict begin="187.10" end="207.50" ego="bg_r_N_in_E_out.5" foe="bg_r_E_in_S_out.5">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="189.20" position="4.82,0.73" type="10" value="3.33" speed="11.89"/>
        <PET time="203.26" position="2.19,0.81" type="17" value="1.74" speed="8.20"/>
    </conflict>
    <conflict begin="196.40" end="215.20" ego="bg_r_S_in_W_out.5" foe="av67">
        <minTTC time="206.40" position="-5.25,1.87" type="10" value="2.28" speed="5.01"/>
        <maxDRAC time="205.90" position="-5.25,1.87" type="10" value="0.78" speed="3.97"/>
        <PET time="208.47" position="-5.25,1.87" type="17" value="0.11" speed="10.83"/>
    </conflict>
    <conflict begin="202.60" end="220.80" ego="av72" foe="av66">
        <minTTC time="211.10" position="-0.45,-4.28" type="10" value="5.33" speed="2.76"/>
        <maxDRAC time="207.40" position="-1.90,-5.25" type="11" value="0.35" speed="6.40"/>
        <PET time="214.86" position="-0.45,-4.28" type="17" value="0.90" speed="8.30"/>
    </conflict>
    <conflict begin="196.40" end="213.40" ego="av67" foe="bg_r_S_in_W_out.5">
        <minTTC time="206.40" position="-5.25,1.87" type="11" value="2.28" speed="3.72"/>
        <maxDRAC time="205.90" position="-5.25,1.87" type="11" value="0.78" speed="4.13"/>
        <PET time="208.47" position="-5.25,1.87" type="17" value="0.11" speed="8.10"/>
    </conflict>
    <conflict begin="197.60" end="216.50" ego="av67" foe="av68">
        <minTTC time="198.80" position="-4.28,0.45" type="10" value="6.41" speed="6.37"/>
        <maxDRAC time="197.60" position="-4.28,0.45" type="10" value="0.34" speed="5.64"/>
        <PET time="210.23" position="-4.28,0.45" type="17" value="0.88" speed="8.30"/>
    </conflict>
    <conflict begin="197.60" end="215.20" ego="av68" foe="av67">
        <minTTC time="198.80" position="-4.28,0.45" type="11" value="6.41" speed="4.92"/>
        <maxDRAC time="197.60" position="-4.28,0.45" type="11" value="0.34" speed="5.08"/>
        <PET time="210.23" position="-4.28,0.45" type="17" value="0.88" speed="6.30"/>
    </conflict>
    <conflict begin="202.60" end="219.80" ego="av66" foe="av72">
        <minTTC time="211.10" position="-0.45,-4.28" type="11" value="5.33" speed="3.33"/>
        <maxDRAC time="207.40" position="-1.90,-5.25" type="10" value="0.35" speed="0.95"/>
        <PET time="214.86" position="-0.45,-4.28" type="17" value="0.90" speed="7.70"/>
    </conflict>
    <conflict begin="222.70" end="248.50" ego="bg_r_S_in_W_out.6" foe="bg_r_E_in_S_out.6">
        <minTTC time="223.50" position="0.73,-4.82" type="11" value="4.61" speed="10.28"/>
        <maxDRAC time="223.70" position="0.81,-2.19" type="10" value="1.51" speed="10.02"/>
        <PET time="244.65" position="0.73,-4.82" type="17" value="1.48" speed="6.84"/>
    </conflict>
    <conflict begin="222.70" end="251.90" ego="bg_r_E_in_S_out.6" foe="bg_r_S_in_W_out.6">
        <minTTC time="223.50" position="0.73,-4.82" type="10" value="4.61" speed="12.62"/>
        <maxDRAC time="223.70" position="0.81,-2.19" type="11" value="1.51" speed="12.11"/>
        <PET time="244.65" position="0.73,-4.82" type="17" value="1.48" speed="12.64"/>
    </conflict>
    <conflict begin="259.70" end="279.20" ego="bg_r_E_in_W_out.7" foe="bg_r_W_in_N_out.7">
        <minTTC time="266.00" position="0.46,4.31" type="10" value="3.18" speed="6.57"/>
        <maxDRAC time="260.80" position="-3.03,0.25" type="10" value="1.51" speed="8.54"/>
        <PET time="275.49" position="1.87,5.25" type="17" value="1.33" speed="7.80"/>
    </conflict>
    <conflict begin="261.00" end="282.30" ego="bg_r_S_in_N_out.7" foe="bg_r_E_in_W_out.7">
        <minTTC time="262.70" position="2.65,1.75" type="10" value="4.76" speed="8.29"/>
        <maxDRAC time="262.70" position="2.65,1.75" type="10" value="0.72" speed="8.29"/>
        <PET time="277.17" position="5.25,4.35" type="17" value="1.27" speed="9.10"/>
    </conflict>
    <conflict begin="259.40" end="275.50" ego="bg_r_E_in_S_out.7" foe="av90">
        <minTTC time="267.50" position="2.19,0.81" type="10" value="3.23" speed="3.06"/>
        <maxDRAC time="263.50" position="4.85,0.73" type="11" value="1.85" speed="6.36"/>
        <PET time="270.63" position="2.19,0.81" type="17" value="1.10" speed="11.12"/>
    </conflict>
    <conflict begin="259.50" end="282.70" ego="bg_r_W_in_N_out.7" foe="av89">
        <minTTC time="268.10" position="-4.85,-0.73" type="11" value="9.06" speed="0.66"/>
        <maxDRAC time="260.30" position="-4.85,-0.73" type="11" value="1.93" speed="13.11"/>
        <PET time="274.45" position="-2.19,-0.81" type="17" value="1.34" speed="13.86"/>
    </conflict>
    <conflict begin="259.70" end="282.30" ego="bg_r_W_in_N_out.7" foe="bg_r_E_in_W_out.7">
        <minTTC time="266.00" position="0.46,4.31" type="11" value="3.18" speed="5.25"/>
        <maxDRAC time="260.80" position="-3.03,0.25" type="11" value="1.51" speed="11.49"/>
        <PET time="275.49" position="1.87,5.25" type="17" value="1.33" speed="12.81"/>
    </conflict>
    <conflict begin="261.00" end="280.60" ego="bg_r_W_in_N_out.7" foe="av91">
        <minTTC time="270.50" position="-5.25,0.18" type="10" value="1.71" speed="1.46"/>
        <maxDRAC time="261.00" position="-6.27,-1.12" type="11" value="1.62" speed="10.83"/>
        <PET time="273.36" position="-5.25,0.18" type="17" value="0.50" speed="9.62"/>
    </conflict>
    <conflict begin="259.40" end="275.50" ego="av90" foe="bg_r_E_in_S_out.7">
        <minTTC time="267.50" position="2.19,0.81" type="11" value="3.23" speed="3.26"/>
        <maxDRAC time="263.50" position="4.85,0.73" type="10" value="1.85" speed="8.30"/>
        <PET time="270.63" position="2.19,0.81" type="17" value="1.10" speed="6.62"/>
    </conflict>
    <conflict begin="261.00" end="282.30" ego="bg_r_E_in_W_out.7" foe="bg_r_S_in_N_out.7">
        <minTTC time="262.70" position="2.65,1.75" type="11" value="4.76" speed="7.05"/>
        <maxDRAC time="262.70" position="2.65,1.75" type="11" value="0.72" speed="7.05"/>
        <PET time="277.17" position="5.25,4.35" type="17" value="1.27" speed="10.38"/>
    </conflict>
    <conflict begin="263.40" end="286.30" ego="bg_r_E_in_W_out.7" foe="bg_r_N_in_S_out.7">
        <minTTC time="265.40" position="-5.25,6.15" type="10" value="4.53" speed="5.57"/>
        <maxDRAC time="266.30" position="-4.35,5.25" type="11" value="0.90" speed="6.10"/>
        <PET time="278.70" position="-5.25,6.15" type="17" value="1.46" speed="14.04"/>
    </conflict>
    <conflict begin="279.80" end="291.60" ego="av96" foe="av94">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <PET time="286.58" position="-1.12,6.27" type="17" value="0.66" speed="6.19"/>
    </conflict>
    <conflict begin="261.00" end="282.70" ego="av91" foe="av89">
        <minTTC time="273.60" position="-4.28,0.45" type="12" value="1.66" speed="2.45"/>
        <maxDRAC time="273.10" position="-4.28,0.45" type="12" value="1.06" speed="2.03"/>
        <PET time="274.91" position="-4.28,0.45" type="17" value="0.28" speed="8.30"/>
    </conflict>
    <conflict begin="261.00" end="279.20" ego="av91" foe="bg_r_W_in_N_out.7">
        <minTTC time="270.50" position="-5.25,0.18" type="11" value="1.71" speed="2.17"/>
        <maxDRAC time="261.00" position="-6.27,-1.12" type="10" value="1.62" speed="8.30"/>
        <PET time="273.36" position="-5.25,0.18" type="17" value="0.50" speed="6.41"/>
    </conflict>
    <conflict begin="263.40" end="282.30" ego="bg_r_N_in_S_out.7" foe="bg_r_E_in_W_out.7">
        <minTTC time="265.40" position="-5.25,6.15" type="11" value="4.53" speed="8.31"/>
        <maxDRAC time="266.30" position="-4.35,5.25" type="10" value="0.90" speed="6.69"/>
        <PET time="278.70" position="-5.25,6.15" type="17" value="1.46" speed="6.72"/>
    </conflict>
    <conflict begin="259.50" end="279.20" ego="av89" foe="bg_r_W_in_N_out.7">
        <minTTC time="268.10" position="-4.85,-0.73" type="10" value="9.06" speed="2.90"/>
        <maxDRAC time="260.30" position="-4.85,-0.73" type="10" value="1.93" speed="8.30"/>
        <PET time="274.45" position="-2.19,-0.81" type="17" value="1.34" speed="4.01"/>
    </conflict>
    <conflict begin="261.00" end="280.60" ego="av89" foe="av91">
        <minTTC time="273.60" position="-4.28,0.45" type="13" value="1.66" speed="4.21"/>
        <maxDRAC time="273.10" position="-4.28,0.45" type="13" value="1.06" speed="4.37"/>
        <PET time="274.91" position="-4.28,0.45" type="17" value="0.28" speed="5.45"/>
    </conflict>
    <conflict begin="283.40" end="296.30" ego="av99" foe="av98">
        <minTTC time="286.90" position="1.12,-6.27" type="11" value="3.08" speed="8.28"/>
        <maxDRAC time="286.90" position="1.12,-6.27" type="11" value="0.80" speed="8.28"/>
        <PET time="290.97" position="1.12,-6.27" type="17" value="0.31" speed="6.75"/>
    </conflict>
    <conflict begin="279.80" end="291.60" ego="av94" foe="av96">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <PET time="286.58" position="-1.12,6.27" type="17" value="0.66" speed="8.30"/>
    </conflict>
    <conflict begin="283.40" end="296.30" ego="av98" foe="av99">
        <minTTC time="286.90" position="1.12,-6.27" type="10" value="3.08" speed="8.30"/>
        <maxDRAC time="286.90" position="1.12,-6.27" type="10" value="0.80" speed="8.30"/>
        <PET time="290.97" position="1.12,-6.27" type="17" value="0.31" speed="8.30"/>
    </conflict>
    <conflict begin="294.30" end="312.10" ego="bg_r_N_in_E_out.8" foe="bg_r_E_in_S_out.8">
        <minTTC time="296.30" position="2.19,0.81" type="11" value="2.33" speed="13.66"/>
        <maxDRAC time="296.20" position="2.19,0.81" type="11" value="2.01" speed="13.62"/>
        <PET time="304.95" position="4.82,0.73" type="17" value="1.44" speed="13.48"/>
    </conflict>
    <conflict begin="296.00" end="311.20" ego="bg_r_N_in_E_out.8" foe="bg_r_W_in_N_out.8">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="296.40" position="-0.73,4.82" type="11" value="3.18" speed="13.24"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="296.00" end="314.80" ego="bg_r_S_in_W_out.8" foe="bg_r_W_in_E_out.8">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="297.10" position="-3.60,-1.75" type="10" value="3.08" speed="12.50"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="294.30" end="305.20" ego="bg_r_E_in_S_out.8" foe="av100">
        <minTTC time="294.40" position="6.27,1.12" type="11" value="3.99" speed="13.36"/>
        <maxDRAC time="296.70" position="6.27,1.12" type="11" value="3.04" speed="12.89"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="294.30" end="308.90" ego="bg_r_E_in_S_out.8" foe="bg_r_N_in_E_out.8">
        <minTTC time="296.30" position="2.19,0.81" type="10" value="2.33" speed="13.38"/>
        <maxDRAC time="296.20" position="2.19,0.81" type="10" value="2.01" speed="13.27"/>
        <PET time="304.95" position="4.82,0.73" type="17" value="1.44" speed="7.15"/>
    </conflict>
    <conflict begin="294.10" end="311.80" ego="av95" foe="bg_r_W_in_E_out.8">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="297.10" position="-6.18,-1.75" type="10" value="3.48" speed="2.10"/>
        <PET time="307.16" position="-6.18,-1.75" type="17" value="7.42" speed="8.30"/>
    </conflict>
    <conflict begin="294.30" end="306.50" ego="av100" foe="bg_r_E_in_S_out.8">
        <minTTC time="294.40" position="6.27,1.12" type="10" value="3.99" speed="6.33"/>
        <maxDRAC time="296.70" position="6.27,1.12" type="10" value="3.04" speed="2.75"/>
        <PET time="304.61" position="6.27,1.12" type="17" value="5.07" speed="8.30"/>
    </conflict>
    <conflict begin="300.60" end="317.30" ego="av103" foe="av102">
        <minTTC time="302.30" position="5.25,-0.21" type="10" value="4.47" speed="8.30"/>
        <maxDRAC time="308.60" position="5.25,-0.21" type="10" value="1.54" speed="4.60"/>
        <PET time="312.60" position="6.27,1.12" type="17" value="1.00" speed="5.68"/>
    </conflict>
    <conflict begin="299.40" end="314.80" ego="av102" foe="bg_r_W_in_E_out.8">
        <minTTC time="306.10" position="5.25,-2.65" type="11" value="10.12" speed="1.96"/>
        <maxDRAC time="304.60" position="5.25,-2.65" type="11" value="0.09" speed="3.46"/>
        <PET time="310.50" position="5.25,-2.65" type="17" value="0.76" speed="8.30"/>
    </conflict>
    <conflict begin="294.50" end="305.30" ego="bg_r_W_in_E_out.8" foe="av95">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="297.10" position="-6.18,-1.75" type="11" value="3.48" speed="11.82"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="294.60" end="317.60" ego="bg_r_W_in_E_out.8" foe="bg_r_S_in_N_out.8">
        <minTTC time="296.80" position="0.85,-1.75" type="11" value="2.35" speed="13.09"/>
        <maxDRAC time="296.80" position="0.85,-1.75" type="11" value="1.82" speed="13.09"/>
        <PET time="310.65" position="1.75,-2.65" type="17" value="1.31" speed="13.07"/>
    </conflict>
    <conflict begin="296.00" end="318.50" ego="bg_r_W_in_E_out.8" foe="bg_r_S_in_W_out.8">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="297.10" position="-3.60,-1.75" type="11" value="3.08" speed="11.82"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="299.40" end="317.30" ego="bg_r_W_in_E_out.8" foe="av102">
        <minTTC time="306.10" position="5.25,-2.65" type="10" value="10.12" speed="2.02"/>
        <maxDRAC time="304.60" position="5.25,-2.65" type="10" value="0.09" speed="0.31"/>
        <PET time="310.50" position="5.25,-2.65" type="17" value="0.76" speed="12.42"/>
    </conflict>
    <conflict begin="294.60" end="314.80" ego="bg_r_S_in_N_out.8" foe="bg_r_W_in_E_out.8">
        <minTTC time="296.80" position="0.85,-1.75" type="10" value="2.35" speed="12.88"/>
        <maxDRAC time="296.80" position="0.85,-1.75" type="10" value="1.82" speed="12.88"/>
        <PET time="310.65" position="1.75,-2.65" type="17" value="1.31" speed="7.52"/>
    </conflict>
    <conflict begin="300.60" end="327.10" ego="bg_r_S_in_W_out.8" foe="av104">
        <minTTC time="317.40" position="-4.82,-0.73" type="10" value="3.53" speed="3.40"/>
        <maxDRAC time="317.20" position="-4.82,-0.73" type="10" value="0.41" speed="2.91"/>
        <PET time="320.26" position="-4.82,-0.73" type="17" value="0.35" speed="11.18"/>
    </conflict>
    <conflict begin="300.60" end="317.30" ego="av102" foe="av103">
        <minTTC time="302.30" position="5.25,-0.21" type="11" value="4.47" speed="8.17"/>
        <maxDRAC time="308.60" position="5.25,-0.21" type="11" value="1.54" speed="6.17"/>
        <PET time="312.60" position="6.27,1.12" type="17" value="1.00" speed="8.30"/>
    </conflict>
    <conflict begin="296.00" end="308.90" ego="bg_r_W_in_N_out.8" foe="bg_r_N_in_E_out.8">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="296.40" position="-0.73,4.82" type="10" value="3.18" speed="11.95"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="300.60" end="325.20" ego="av104" foe="bg_r_S_in_W_out.8">
        <minTTC time="317.40" position="-4.82,-0.73" type="11" value="3.53" speed="3.33"/>
        <maxDRAC time="317.20" position="-4.82,-0.73" type="11" value="0.41" speed="3.40"/>
        <PET time="320.26" position="-4.82,-0.73" type="17" value="0.35" speed="8.30"/>
    </conflict>
    <conflict begin="330.80" end="340.70" ego="bg_r_E_in_S_out.9" foe="bg_r_S_in_N_out.9">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="331.80" position="1.75,-3.60" type="10" value="3.40" speed="12.57"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="332.30" end="340.70" ego="bg_r_E_in_W_out.9" foe="bg_r_N_in_E_out.9">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="332.30" position="-0.10,3.65" type="10" value="3.03" speed="12.10"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="332.30" end="340.70" ego="bg_r_N_in_E_out.9" foe="bg_r_E_in_W_out.9">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="332.30" position="-0.10,3.65" type="11" value="3.03" speed="12.80"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="329.70" end="340.70" ego="bg_r_N_in_S_out.9" foe="bg_r_W_in_N_out.9">
        <minTTC time="330.70" position="-5.25,0.18" type="11" value="3.04" speed="14.89"/>
        <maxDRAC time="330.80" position="-6.24,-1.11" type="10" value="3.76" speed="14.90"/>
        <PET time="339.16" position="-5.25,0.18" type="17" value="1.63" speed="8.15"/>
    </conflict>
    <conflict begin="331.30" end="340.70" ego="bg_r_N_in_S_out.9" foe="bg_r_S_in_W_out.9">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="331.50" position="-5.25,1.87" type="11" value="3.20" speed="14.40"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="330.70" end="340.70" ego="bg_r_S_in_N_out.9" foe="bg_r_W_in_E_out.9">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="331.80" position="1.75,-6.15" type="11" value="3.66" speed="14.02"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="330.80" end="340.70" ego="bg_r_S_in_N_out.9" foe="bg_r_E_in_S_out.9">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="331.80" position="1.75,-3.60" type="11" value="3.40" speed="14.02"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="331.30" end="340.70" ego="bg_r_S_in_W_out.9" foe="bg_r_N_in_S_out.9">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="331.50" position="-5.25,1.87" type="10" value="3.20" speed="13.09"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="331.30" end="340.70" ego="bg_r_S_in_W_out.9" foe="bg_r_W_in_N_out.9">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="331.30" position="-4.82,-0.73" type="10" value="3.21" speed="13.06"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="330.70" end="340.70" ego="bg_r_W_in_E_out.9" foe="bg_r_S_in_N_out.9">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="331.80" position="1.75,-6.15" type="10" value="3.66" speed="12.54"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="329.70" end="340.70" ego="bg_r_W_in_N_out.9" foe="bg_r_N_in_S_out.9">
        <minTTC time="330.70" position="-5.25,0.18" type="10" value="3.04" speed="15.77"/>
        <maxDRAC time="330.80" position="-6.24,-1.11" type="11" value="3.76" speed="15.37"/>
        <PET time="339.16" position="-5.25,0.18" type="17" value="1.63" speed="11.87"/>
    </conflict>
    <conflict begin="331.30" end="340.70" ego="bg_r_W_in_N_out.9" foe="bg_r_S_in_W_out.9">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="331.30" position="-4.82,-0.73" type="11" value="3.21" speed="13.14"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
</SSMLog>
