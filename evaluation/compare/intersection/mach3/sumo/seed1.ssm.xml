<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-17T09:42:37.691677+00:00 by Eclipse SUMO libsumo 1.28.0
<libsumoConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/libsumoConfiguration.xsd">

    <input>
        <net-file value="/tmp/wtcmp/networks/intersection.net.xml"/>
        <route-files value="/tmp/wtcmp/routes/intersection.rou.xml,/tmp/mach3-sumo-qfv0r8mk/intersection.background.rou.xml"/>
    </input>

    <output>
        <queue-output value="/tmp/wtcmp/evaluation/compare/intersection/mach3/sumo/seed1.queue.xml"/>
        <queue-output.aggregation value="60"/>
        <queue-output.percentile value="95"/>
        <tripinfo-output value="/tmp/wtcmp/evaluation/compare/intersection/mach3/sumo/seed1.tripinfo.xml"/>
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
        <device.ssm.file value="/tmp/wtcmp/evaluation/compare/intersection/mach3/sumo/seed1.ssm.xml"/>
    </ssm_device>

    <random_number>
        <seed value="1"/>
    </random_number>

</libsumoConfiguration>
-->

<SSMLog>
    <conflict begin="7.00" end="21.30" ego="bg_r_N_in_E_out.0" foe="bg_r_E_in_S_out.0">
        <minTTC time="8.90" position="2.19,0.81" type="11" value="3.03" speed="12.21"/>
        <maxDRAC time="9.00" position="4.82,0.73" type="10" value="3.31" speed="12.20"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="6.90" end="20.40" ego="bg_r_N_in_S_out.0" foe="bg_r_W_in_N_out.0">
        <minTTC time="7.90" position="-5.25,0.18" type="11" value="3.98" speed="12.21"/>
        <maxDRAC time="7.80" position="-6.24,-1.11" type="10" value="3.59" speed="12.23"/>
        <PET time="15.81" position="-5.25,0.18" type="17" value="1.62" speed="8.35"/>
    </conflict>
    <conflict begin="6.90" end="22.30" ego="bg_r_W_in_N_out.0" foe="bg_r_N_in_S_out.0">
        <minTTC time="7.90" position="-5.25,0.18" type="10" value="3.98" speed="13.60"/>
        <maxDRAC time="7.80" position="-6.24,-1.11" type="11" value="3.59" speed="13.97"/>
        <PET time="15.81" position="-5.25,0.18" type="17" value="1.62" speed="11.86"/>
    </conflict>
    <conflict begin="8.10" end="24.70" ego="bg_r_W_in_N_out.0" foe="bg_r_S_in_W_out.0">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="8.20" position="-4.82,-0.73" type="11" value="3.01" speed="12.25"/>
        <PET time="23.24" position="-2.19,-0.81" type="17" value="8.84" speed="14.43"/>
    </conflict>
    <conflict begin="7.10" end="22.30" ego="bg_r_W_in_E_out.0" foe="bg_r_N_in_S_out.0">
        <minTTC time="9.60" position="-5.25,-4.35" type="10" value="2.66" speed="11.83"/>
        <maxDRAC time="8.90" position="-5.25,-4.35" type="10" value="1.20" speed="11.82"/>
        <PET time="18.60" position="-6.15,-5.25" type="17" value="1.36" speed="6.86"/>
    </conflict>
    <conflict begin="7.10" end="24.30" ego="bg_r_W_in_E_out.0" foe="bg_r_S_in_N_out.0">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="9.20" position="1.75,-6.15" type="10" value="3.54" speed="11.92"/>
        <PET time="19.82" position="0.85,-5.25" type="17" value="1.91" speed="8.57"/>
    </conflict>
    <conflict begin="7.00" end="21.50" ego="bg_r_E_in_S_out.0" foe="bg_r_N_in_E_out.0">
        <minTTC time="8.90" position="2.19,0.81" type="10" value="3.03" speed="12.81"/>
        <maxDRAC time="9.00" position="4.82,0.73" type="11" value="3.31" speed="12.36"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="7.10" end="26.10" ego="bg_r_N_in_S_out.0" foe="bg_r_W_in_E_out.0">
        <minTTC time="9.60" position="-5.25,-4.35" type="11" value="2.66" speed="12.19"/>
        <maxDRAC time="8.90" position="-5.25,-4.35" type="11" value="1.20" speed="12.11"/>
        <PET time="18.60" position="-6.15,-5.25" type="17" value="1.36" speed="12.14"/>
    </conflict>
    <conflict begin="7.10" end="24.30" ego="bg_r_S_in_N_out.0" foe="bg_r_W_in_E_out.0">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="9.20" position="1.75,-6.15" type="11" value="3.54" speed="12.30"/>
        <PET time="19.82" position="0.85,-5.25" type="17" value="1.91" speed="11.68"/>
    </conflict>
    <conflict begin="8.10" end="26.10" ego="bg_r_S_in_W_out.0" foe="bg_r_W_in_E_out.0">
        <minTTC time="9.20" position="1.11,-6.24" type="11" value="3.25" speed="12.43"/>
        <maxDRAC time="8.90" position="1.11,-6.24" type="11" value="1.53" speed="12.42"/>
        <PET time="22.02" position="1.11,-6.24" type="17" value="1.45" speed="6.42"/>
    </conflict>
    <conflict begin="8.10" end="20.40" ego="bg_r_S_in_W_out.0" foe="bg_r_W_in_N_out.0">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="8.20" position="-4.82,-0.73" type="10" value="3.01" speed="12.36"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="8.10" end="26.10" ego="bg_r_W_in_E_out.0" foe="bg_r_S_in_W_out.0">
        <minTTC time="9.20" position="1.11,-6.24" type="10" value="3.25" speed="11.92"/>
        <maxDRAC time="8.90" position="1.11,-6.24" type="10" value="1.53" speed="11.82"/>
        <PET time="22.02" position="1.11,-6.24" type="17" value="1.45" speed="11.88"/>
    </conflict>
    <conflict begin="43.30" end="56.10" ego="bg_r_E_in_W_out.1" foe="bg_r_N_in_S_out.1">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="43.40" position="-5.25,6.15" type="10" value="3.49" speed="13.60"/>
        <PET time="54.85" position="-4.35,5.25" type="17" value="5.10" speed="9.19"/>
    </conflict>
    <conflict begin="50.60" end="58.70" ego="av8" foe="bg_r_S_in_N_out.1">
        <minTTC time="58.50" position="5.25,11.00" type="6" value="1.00" speed="6.12"/>
        <maxDRAC time="58.50" position="5.25,11.00" type="6" value="3.39" speed="6.12"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="43.30" end="60.30" ego="bg_r_N_in_S_out.1" foe="bg_r_E_in_W_out.1">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="43.40" position="-5.25,6.15" type="11" value="3.49" speed="14.37"/>
        <PET time="54.85" position="-4.35,5.25" type="17" value="5.10" speed="15.03"/>
    </conflict>
    <conflict begin="44.20" end="57.30" ego="bg_r_W_in_N_out.1" foe="bg_r_N_in_E_out.1">
        <minTTC time="45.10" position="-0.81,2.19" type="11" value="3.96" speed="12.39"/>
        <maxDRAC time="45.20" position="-0.73,4.82" type="10" value="3.18" speed="12.40"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="45.10" end="62.50" ego="bg_r_S_in_N_out.1" foe="bg_r_E_in_S_out.1">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="47.70" position="6.24,1.11" type="10" value="3.11" speed="9.63"/>
        <PET time="57.88" position="5.25,-0.18" type="17" value="1.66" speed="5.69"/>
    </conflict>
    <conflict begin="50.60" end="58.70" ego="bg_r_S_in_N_out.1" foe="av8">
        <minTTC time="58.50" position="5.25,11.00" type="7" value="1.00" speed="6.77"/>
        <maxDRAC time="58.50" position="5.25,11.00" type="7" value="3.39" speed="6.77"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="44.20" end="60.20" ego="bg_r_N_in_E_out.1" foe="bg_r_W_in_N_out.1">
        <minTTC time="45.10" position="-0.81,2.19" type="10" value="3.96" speed="12.34"/>
        <maxDRAC time="45.20" position="-0.73,4.82" type="11" value="3.18" speed="11.89"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="45.10" end="62.50" ego="bg_r_E_in_S_out.1" foe="bg_r_S_in_N_out.1">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="47.70" position="6.24,1.11" type="11" value="3.11" speed="9.52"/>
        <PET time="57.88" position="5.25,-0.18" type="17" value="1.66" speed="10.33"/>
    </conflict>
    <conflict begin="78.40" end="89.00" ego="bg_r_E_in_S_out.2" foe="av17">
        <minTTC time="80.50" position="6.27,1.12" type="11" value="1.98" speed="13.26"/>
        <maxDRAC time="80.80" position="6.27,1.12" type="11" value="3.55" speed="12.72"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="78.40" end="91.90" ego="bg_r_E_in_S_out.2" foe="bg_r_N_in_E_out.2">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="79.10" position="2.19,0.81" type="10" value="3.13" speed="13.20"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="79.00" end="91.90" ego="bg_r_E_in_W_out.2" foe="bg_r_N_in_E_out.2">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="79.30" position="-1.11,6.24" type="10" value="3.75" speed="11.78"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="79.70" end="91.90" ego="bg_r_W_in_N_out.2" foe="bg_r_N_in_E_out.2">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="79.70" position="-0.73,4.82" type="10" value="3.01" speed="12.87"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="78.40" end="94.50" ego="bg_r_E_in_S_out.2" foe="bg_r_S_in_N_out.2">
        <minTTC time="79.50" position="3.65,0.10" type="11" value="3.19" speed="13.25"/>
        <maxDRAC time="79.60" position="1.75,-3.60" type="10" value="3.40" speed="13.21"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="77.70" end="94.50" ego="bg_r_N_in_E_out.2" foe="bg_r_S_in_N_out.2">
        <minTTC time="78.30" position="1.75,-1.10" type="10" value="3.44" speed="15.40"/>
        <maxDRAC time="79.50" position="0.25,3.03" type="11" value="3.18" speed="13.12"/>
        <PET time="87.86" position="1.75,-1.10" type="17" value="1.70" speed="12.80"/>
    </conflict>
    <conflict begin="78.40" end="96.10" ego="bg_r_N_in_E_out.2" foe="bg_r_E_in_S_out.2">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="79.10" position="2.19,0.81" type="11" value="3.13" speed="14.91"/>
        <PET time="93.28" position="4.82,0.73" type="17" value="6.75" speed="15.52"/>
    </conflict>
    <conflict begin="79.00" end="96.10" ego="bg_r_N_in_E_out.2" foe="bg_r_E_in_W_out.2">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="79.30" position="-1.11,6.24" type="11" value="3.75" speed="14.01"/>
        <PET time="93.93" position="0.18,5.25" type="17" value="8.24" speed="15.48"/>
    </conflict>
    <conflict begin="79.70" end="94.20" ego="bg_r_N_in_E_out.2" foe="bg_r_W_in_N_out.2">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="79.70" position="-0.73,4.82" type="11" value="3.01" speed="12.25"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="78.40" end="96.40" ego="bg_r_E_in_S_out.2" foe="av18">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="80.80" position="6.27,1.12" type="11" value="3.18" speed="12.72"/>
        <PET time="92.93" position="6.27,1.12" type="17" value="2.18" speed="6.78"/>
    </conflict>
    <conflict begin="79.00" end="96.40" ego="bg_r_E_in_W_out.2" foe="av18">
        <minTTC time="79.90" position="6.17,5.25" type="11" value="4.04" speed="10.77"/>
        <maxDRAC time="79.80" position="6.17,5.25" type="11" value="1.33" speed="10.90"/>
        <PET time="92.81" position="6.17,5.25" type="17" value="1.46" speed="6.67"/>
    </conflict>
    <conflict begin="77.70" end="91.90" ego="bg_r_S_in_N_out.2" foe="bg_r_N_in_E_out.2">
        <minTTC time="78.30" position="1.75,-1.10" type="11" value="3.44" speed="14.78"/>
        <maxDRAC time="79.50" position="0.25,3.03" type="10" value="3.18" speed="14.51"/>
        <PET time="87.86" position="1.75,-1.10" type="17" value="1.70" speed="8.10"/>
    </conflict>
    <conflict begin="78.30" end="94.50" ego="bg_r_S_in_N_out.2" foe="bg_r_W_in_E_out.2">
        <minTTC time="79.50" position="0.85,-1.75" type="10" value="3.36" speed="14.51"/>
        <maxDRAC time="79.60" position="1.75,-2.65" type="11" value="3.27" speed="14.13"/>
        <PET time="91.38" position="0.85,-1.75" type="17" value="2.77" speed="14.68"/>
    </conflict>
    <conflict begin="78.40" end="95.00" ego="bg_r_S_in_N_out.2" foe="bg_r_E_in_S_out.2">
        <minTTC time="79.50" position="3.65,0.10" type="10" value="3.19" speed="14.51"/>
        <maxDRAC time="79.60" position="1.75,-3.60" type="11" value="3.40" speed="14.13"/>
        <PET time="93.54" position="3.65,0.10" type="17" value="5.06" speed="14.72"/>
    </conflict>
    <conflict begin="80.80" end="100.40" ego="bg_r_S_in_W_out.2" foe="bg_r_E_in_S_out.2">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="80.80" position="0.81,-2.19" type="10" value="2.64" speed="10.34"/>
        <PET time="96.48" position="0.73,-4.82" type="17" value="1.42" speed="7.00"/>
    </conflict>
    <conflict begin="78.40" end="94.40" ego="av17" foe="bg_r_E_in_S_out.2">
        <minTTC time="80.50" position="6.27,1.12" type="10" value="1.98" speed="5.71"/>
        <maxDRAC time="80.80" position="6.27,1.12" type="10" value="3.55" speed="5.15"/>
        <PET time="92.93" position="6.27,1.12" type="17" value="9.67" speed="8.29"/>
    </conflict>
    <conflict begin="78.30" end="96.40" ego="bg_r_W_in_E_out.2" foe="av18">
        <minTTC time="79.20" position="5.25,-2.65" type="10" value="5.00" speed="13.38"/>
        <maxDRAC time="80.80" position="4.32,-1.75" type="11" value="2.36" speed="12.15"/>
        <PET time="91.85" position="4.33,-1.75" type="17" value="1.46" speed="9.49"/>
    </conflict>
    <conflict begin="78.30" end="94.50" ego="bg_r_W_in_E_out.2" foe="bg_r_S_in_N_out.2">
        <minTTC time="79.50" position="0.85,-1.75" type="11" value="3.36" speed="13.42"/>
        <maxDRAC time="79.60" position="1.75,-2.65" type="10" value="3.27" speed="13.41"/>
        <PET time="91.38" position="0.85,-1.75" type="17" value="2.77" speed="8.69"/>
    </conflict>
    <conflict begin="78.30" end="96.40" ego="av18" foe="bg_r_W_in_E_out.2">
        <minTTC time="79.20" position="5.25,-2.65" type="11" value="5.00" speed="7.61"/>
        <maxDRAC time="80.80" position="4.32,-1.75" type="10" value="2.36" speed="6.53"/>
        <PET time="91.85" position="4.33,-1.75" type="17" value="1.46" speed="8.30"/>
    </conflict>
    <conflict begin="78.40" end="96.40" ego="av18" foe="bg_r_E_in_S_out.2">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="80.80" position="6.27,1.12" type="10" value="3.18" speed="6.53"/>
        <PET time="92.93" position="6.27,1.12" type="17" value="2.18" speed="8.30"/>
    </conflict>
    <conflict begin="79.00" end="100.40" ego="av18" foe="bg_r_E_in_W_out.2">
        <minTTC time="79.90" position="6.17,5.25" type="10" value="4.04" speed="7.30"/>
        <maxDRAC time="79.80" position="6.17,5.25" type="10" value="1.33" speed="7.40"/>
        <PET time="92.81" position="6.17,5.25" type="17" value="1.46" speed="8.30"/>
    </conflict>
    <conflict begin="80.80" end="103.70" ego="bg_r_E_in_S_out.2" foe="bg_r_S_in_W_out.2">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="80.80" position="0.81,-2.19" type="11" value="2.64" speed="12.72"/>
        <PET time="96.48" position="0.73,-4.82" type="17" value="1.42" speed="13.20"/>
    </conflict>
    <conflict begin="112.90" end="129.00" ego="av23" foe="bg_r_W_in_E_out.3">
        <minTTC time="114.30" position="-1.90,-5.25" type="12" value="2.36" speed="0.56"/>
        <maxDRAC time="114.40" position="-1.90,-5.25" type="12" value="3.48" speed="0.61"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="114.80" end="135.80" ego="bg_r_E_in_S_out.3" foe="bg_r_W_in_E_out.3">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="114.90" position="-1.87,-5.25" type="10" value="3.04" speed="12.31"/>
        <PET time="131.55" position="-0.46,-4.31" type="17" value="1.53" speed="8.54"/>
    </conflict>
    <conflict begin="113.10" end="121.60" ego="bg_r_W_in_E_out.3" foe="av23">
        <minTTC time="114.30" position="-1.90,-5.25" type="13" value="2.36" speed="16.48"/>
        <maxDRAC time="114.40" position="-1.90,-5.25" type="13" value="3.48" speed="16.11"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="113.40" end="135.80" ego="bg_r_W_in_E_out.3" foe="bg_r_N_in_S_out.3">
        <minTTC time="114.40" position="-5.25,-4.35" type="10" value="3.20" speed="16.11"/>
        <maxDRAC time="114.50" position="-6.15,-5.25" type="11" value="3.82" speed="15.66"/>
        <PET time="132.41" position="-5.25,-4.35" type="17" value="3.07" speed="13.62"/>
    </conflict>
    <conflict begin="114.80" end="137.50" ego="bg_r_W_in_E_out.3" foe="bg_r_E_in_S_out.3">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="114.90" position="-1.87,-5.25" type="11" value="3.04" speed="13.86"/>
        <PET time="131.55" position="-0.46,-4.31" type="17" value="1.53" speed="11.90"/>
    </conflict>
    <conflict begin="114.80" end="139.60" ego="bg_r_W_in_E_out.3" foe="bg_r_S_in_N_out.3">
        <minTTC time="118.90" position="0.85,-5.25" type="11" value="72.94" speed="0.16"/>
        <maxDRAC time="114.80" position="0.85,-5.25" type="11" value="3.01" speed="14.31"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="113.40" end="135.80" ego="bg_r_N_in_S_out.3" foe="bg_r_W_in_E_out.3">
        <minTTC time="114.40" position="-5.25,-4.35" type="11" value="3.20" speed="15.55"/>
        <maxDRAC time="114.50" position="-6.15,-5.25" type="10" value="3.82" speed="15.62"/>
        <PET time="132.41" position="-5.25,-4.35" type="17" value="3.07" speed="8.45"/>
    </conflict>
    <conflict begin="116.00" end="144.80" ego="bg_r_W_in_N_out.3" foe="bg_r_E_in_W_out.3">
        <minTTC time="118.30" position="1.87,5.25" type="10" value="4.14" speed="10.58"/>
        <maxDRAC time="116.60" position="1.87,5.25" type="10" value="0.87" speed="10.54"/>
        <PET time="137.99" position="1.87,5.25" type="17" value="1.17" speed="10.54"/>
    </conflict>
    <conflict begin="116.00" end="141.90" ego="bg_r_E_in_W_out.3" foe="bg_r_W_in_N_out.3">
        <minTTC time="118.30" position="1.87,5.25" type="11" value="4.14" speed="8.27"/>
        <maxDRAC time="116.60" position="1.87,5.25" type="11" value="0.87" speed="9.35"/>
        <PET time="137.99" position="1.87,5.25" type="17" value="1.17" speed="7.64"/>
    </conflict>
    <conflict begin="114.80" end="135.80" ego="bg_r_S_in_N_out.3" foe="bg_r_W_in_E_out.3">
        <minTTC time="118.90" position="0.85,-5.25" type="10" value="72.94" speed="4.75"/>
        <maxDRAC time="114.80" position="0.85,-5.25" type="10" value="3.01" speed="12.56"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="150.80" end="172.50" ego="bg_r_N_in_E_out.4" foe="bg_r_S_in_N_out.4">
        <minTTC time="151.30" position="1.75,-1.10" type="10" value="4.30" speed="14.76"/>
        <maxDRAC time="151.40" position="0.25,3.03" type="11" value="3.31" speed="14.31"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="151.20" end="173.10" ego="bg_r_N_in_E_out.4" foe="bg_r_E_in_W_out.4">
        <minTTC time="151.50" position="0.18,5.25" type="10" value="4.11" speed="13.94"/>
        <maxDRAC time="151.40" position="-1.11,6.24" type="11" value="3.63" speed="14.31"/>
        <PET time="171.12" position="0.18,5.25" type="17" value="8.58" speed="15.09"/>
    </conflict>
    <conflict begin="150.90" end="173.90" ego="bg_r_N_in_S_out.4" foe="av33">
        <minTTC time="168.30" position="-5.25,1.90" type="13" value="3.01" speed="2.24"/>
        <maxDRAC time="153.70" position="-5.25,1.90" type="11" value="0.66" speed="11.59"/>
        <PET time="170.06" position="-5.25,1.90" type="17" value="1.36" speed="7.53"/>
    </conflict>
    <conflict begin="150.80" end="168.80" ego="bg_r_S_in_N_out.4" foe="bg_r_N_in_E_out.4">
        <minTTC time="151.30" position="1.75,-1.10" type="11" value="4.30" speed="12.37"/>
        <maxDRAC time="151.40" position="0.25,3.03" type="10" value="3.31" speed="12.48"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="150.90" end="176.90" ego="av33" foe="bg_r_N_in_S_out.4">
        <minTTC time="168.30" position="-5.25,1.90" type="12" value="3.01" speed="5.55"/>
        <maxDRAC time="153.70" position="-5.25,1.90" type="10" value="0.66" speed="0.64"/>
        <PET time="170.06" position="-5.25,1.90" type="17" value="1.36" speed="8.29"/>
    </conflict>
    <conflict begin="151.20" end="168.80" ego="bg_r_E_in_W_out.4" foe="bg_r_N_in_E_out.4">
        <minTTC time="151.50" position="0.18,5.25" type="11" value="4.11" speed="13.79"/>
        <maxDRAC time="151.40" position="-1.11,6.24" type="10" value="3.63" speed="13.83"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="151.20" end="176.90" ego="bg_r_E_in_W_out.4" foe="bg_r_N_in_S_out.4">
        <minTTC time="151.60" position="-4.35,5.25" type="11" value="4.32" speed="13.83"/>
        <maxDRAC time="151.50" position="-4.35,5.25" type="11" value="0.95" speed="13.79"/>
        <PET time="171.79" position="-4.35,5.25" type="17" value="1.29" speed="9.22"/>
    </conflict>
    <conflict begin="151.20" end="177.60" ego="bg_r_N_in_S_out.4" foe="bg_r_E_in_W_out.4">
        <minTTC time="151.60" position="-4.35,5.25" type="10" value="4.32" speed="12.23"/>
        <maxDRAC time="151.50" position="-4.35,5.25" type="10" value="0.95" speed="12.26"/>
        <PET time="171.79" position="-4.35,5.25" type="17" value="1.29" speed="10.56"/>
    </conflict>
    <conflict begin="157.30" end="189.70" ego="av45" foe="av41">
        <minTTC time="178.60" position="1.90,5.25" type="11" value="2.65" speed="1.89"/>
        <maxDRAC time="178.70" position="0.45,4.28" type="10" value="0.97" speed="1.95"/>
        <PET time="183.21" position="0.45,4.28" type="17" value="0.77" speed="7.95"/>
    </conflict>
    <conflict begin="175.40" end="190.30" ego="av50" foe="av47">
        <minTTC time="190.20" position="-1.12,6.27" type="12" value="0.01" speed="2.05"/>
        <maxDRAC time="190.20" position="-1.12,6.27" type="12" value="1.05" speed="2.05"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="175.40" end="190.30" ego="av47" foe="av50">
        <minTTC time="190.20" position="-1.12,6.27" type="13" value="0.01" speed="1.45"/>
        <maxDRAC time="190.20" position="-1.12,6.27" type="13" value="1.05" speed="1.45"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="157.30" end="188.50" ego="av41" foe="av45">
        <minTTC time="178.60" position="1.90,5.25" type="10" value="2.65" speed="3.91"/>
        <maxDRAC time="178.70" position="0.45,4.28" type="11" value="0.97" speed="3.26"/>
        <PET time="183.21" position="0.45,4.28" type="17" value="0.77" speed="5.07"/>
    </conflict>
    <conflict begin="183.50" end="202.90" ego="av51" foe="av44">
        <minTTC time="199.30" position="-0.21,-5.25" type="11" value="0.72" speed="1.60"/>
        <maxDRAC time="186.20" position="-0.21,-5.25" type="11" value="0.55" speed="7.95"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="188.20" end="202.90" ego="av51" foe="av54">
        <minTTC time="202.80" position="-5.25,-4.32" type="12" value="0.01" speed="0.00"/>
        <maxDRAC time="202.70" position="-5.25,-4.32" type="12" value="18.79" speed="0.00"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="188.20" end="202.90" ego="av54" foe="av51">
        <minTTC time="202.80" position="-5.25,-4.32" type="13" value="0.01" speed="4.52"/>
        <maxDRAC time="202.70" position="-5.25,-4.32" type="13" value="18.79" speed="4.33"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="183.50" end="202.90" ego="av44" foe="av51">
        <minTTC time="199.30" position="-0.21,-5.25" type="10" value="0.72" speed="1.06"/>
        <maxDRAC time="186.20" position="-0.21,-5.25" type="10" value="0.55" speed="0.61"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="185.10" end="220.30" ego="bg_r_S_in_N_out.5" foe="av48">
        <minTTC time="212.90" position="3.65,0.10" type="10" value="1.18" speed="4.55"/>
        <maxDRAC time="185.30" position="1.75,-3.62" type="11" value="1.40" speed="14.36"/>
        <PET time="215.96" position="3.65,0.10" type="17" value="1.63" speed="14.85"/>
    </conflict>
    <conflict begin="185.10" end="220.30" ego="av48" foe="bg_r_S_in_N_out.5">
        <minTTC time="212.90" position="3.65,0.10" type="11" value="1.18" speed="1.58"/>
        <maxDRAC time="185.30" position="1.75,-3.62" type="10" value="1.40" speed="1.93"/>
        <PET time="215.96" position="3.65,0.10" type="17" value="1.63" speed="4.05"/>
    </conflict>
    <conflict begin="192.00" end="234.00" ego="bg_r_S_in_W_out.5" foe="bg_r_W_in_N_out.5">
        <minTTC time="212.90" position="-4.82,-0.73" type="10" value="6.93" speed="3.09"/>
        <maxDRAC time="195.50" position="-4.82,-0.73" type="10" value="0.12" speed="0.54"/>
        <PET time="226.91" position="-4.82,-0.73" type="17" value="1.49" speed="12.95"/>
    </conflict>
    <conflict begin="221.40" end="235.70" ego="av52" foe="bg_r_N_in_E_out.6">
        <minTTC time="223.10" position="-0.73,4.85" type="12" value="2.43" speed="4.09"/>
        <maxDRAC time="223.10" position="-0.73,4.85" type="12" value="3.03" speed="4.09"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="192.00" end="230.80" ego="bg_r_W_in_N_out.5" foe="bg_r_S_in_W_out.5">
        <minTTC time="212.90" position="-4.82,-0.73" type="11" value="6.93" speed="2.22"/>
        <maxDRAC time="195.50" position="-4.82,-0.73" type="11" value="0.12" speed="4.19"/>
        <PET time="226.91" position="-4.82,-0.73" type="17" value="1.49" speed="7.20"/>
    </conflict>
    <conflict begin="221.70" end="229.10" ego="bg_r_N_in_E_out.6" foe="av52">
        <minTTC time="223.10" position="-0.73,4.85" type="13" value="2.43" speed="14.68"/>
        <maxDRAC time="223.10" position="-0.73,4.85" type="13" value="3.03" speed="14.68"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="219.90" end="238.60" ego="av61" foe="av59">
        <minTTC time="230.10" position="-5.25,-4.32" type="12" value="1.10" speed="2.44"/>
        <maxDRAC time="230.10" position="-5.25,-4.32" type="12" value="2.21" speed="2.44"/>
        <PET time="233.21" position="-5.25,-4.32" type="17" value="1.52" speed="8.30"/>
    </conflict>
    <conflict begin="219.90" end="238.60" ego="av59" foe="av61">
        <minTTC time="230.10" position="-5.25,-4.32" type="13" value="1.10" speed="4.87"/>
        <maxDRAC time="230.10" position="-5.25,-4.32" type="13" value="2.21" speed="4.87"/>
        <PET time="233.21" position="-5.25,-4.32" type="17" value="1.52" speed="6.91"/>
    </conflict>
    <conflict begin="221.90" end="248.20" ego="bg_r_N_in_S_out.6" foe="av56">
        <minTTC time="242.20" position="-5.25,1.90" type="13" value="4.81" speed="1.57"/>
        <maxDRAC time="223.80" position="-5.25,1.90" type="11" value="1.20" speed="9.77"/>
        <PET time="244.45" position="-5.25,1.90" type="17" value="1.41" speed="7.42"/>
    </conflict>
    <conflict begin="221.90" end="251.30" ego="av56" foe="bg_r_N_in_S_out.6">
        <minTTC time="242.20" position="-5.25,1.90" type="12" value="4.81" speed="5.41"/>
        <maxDRAC time="223.80" position="-5.25,1.90" type="10" value="1.20" speed="2.56"/>
        <PET time="244.45" position="-5.25,1.90" type="17" value="1.41" speed="7.82"/>
    </conflict>
    <conflict begin="221.90" end="255.70" ego="bg_r_N_in_S_out.6" foe="av57">
        <minTTC time="243.70" position="-6.24,-1.11" type="10" value="2.53" speed="3.75"/>
        <maxDRAC time="222.50" position="-5.25,0.21" type="11" value="1.44" speed="13.15"/>
        <PET time="247.14" position="-6.24,-1.11" type="17" value="1.37" speed="14.26"/>
    </conflict>
    <conflict begin="236.20" end="262.70" ego="av62" foe="av65">
        <minTTC time="262.30" position="0.21,5.25" type="13" value="0.09" speed="1.68"/>
        <maxDRAC time="261.80" position="0.21,5.25" type="11" value="1.47" speed="1.61"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="236.20" end="262.70" ego="av65" foe="av62">
        <minTTC time="262.30" position="0.21,5.25" type="12" value="0.09" speed="1.04"/>
        <maxDRAC time="261.80" position="0.21,5.25" type="10" value="1.47" speed="0.94"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="221.90" end="251.30" ego="av57" foe="bg_r_N_in_S_out.6">
        <minTTC time="243.70" position="-6.24,-1.11" type="11" value="2.53" speed="1.18"/>
        <maxDRAC time="222.50" position="-5.25,0.21" type="10" value="1.44" speed="1.81"/>
        <PET time="247.14" position="-6.24,-1.11" type="17" value="1.37" speed="3.38"/>
    </conflict>
    <conflict begin="225.70" end="260.60" ego="bg_r_E_in_W_out.6" foe="bg_r_S_in_N_out.6">
        <minTTC time="229.90" position="5.25,4.35" type="10" value="5.67" speed="5.02"/>
        <maxDRAC time="225.70" position="2.65,1.75" type="11" value="0.47" speed="6.74"/>
        <PET time="255.46" position="5.25,4.35" type="17" value="1.28" speed="10.13"/>
    </conflict>
    <conflict begin="225.70" end="260.60" ego="bg_r_S_in_N_out.6" foe="bg_r_E_in_W_out.6">
        <minTTC time="229.90" position="5.25,4.35" type="11" value="5.67" speed="5.51"/>
        <maxDRAC time="225.70" position="2.65,1.75" type="10" value="0.47" speed="2.76"/>
        <PET time="255.46" position="5.25,4.35" type="17" value="1.28" speed="8.81"/>
    </conflict>
    <conflict begin="251.00" end="276.80" ego="av72" foe="av64">
        <minTTC time="270.40" position="2.17,0.83" type="13" value="1.35" speed="3.26"/>
        <maxDRAC time="270.40" position="2.17,0.83" type="13" value="1.20" speed="3.26"/>
        <PET time="273.37" position="2.17,0.83" type="17" value="2.81" speed="4.13"/>
    </conflict>
    <conflict begin="262.20" end="279.80" ego="av79" foe="av70">
        <minTTC time="279.70" position="-4.32,5.25" type="12" value="0.05" speed="2.17"/>
        <maxDRAC time="279.60" position="-4.32,5.25" type="12" value="2.04" speed="2.19"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="262.20" end="279.80" ego="av70" foe="av79">
        <minTTC time="279.70" position="-4.32,5.25" type="13" value="0.05" speed="3.09"/>
        <maxDRAC time="279.60" position="-4.32,5.25" type="13" value="2.04" speed="3.09"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="251.00" end="276.80" ego="av64" foe="av72">
        <minTTC time="270.40" position="2.17,0.83" type="12" value="1.35" speed="4.27"/>
        <maxDRAC time="270.40" position="2.17,0.83" type="12" value="1.20" speed="4.27"/>
        <PET time="273.37" position="2.17,0.83" type="17" value="2.81" speed="8.30"/>
    </conflict>
    <conflict begin="258.60" end="283.70" ego="av73" foe="av77">
        <minTTC time="283.50" position="0.83,-2.17" type="12" value="0.06" speed="1.38"/>
        <maxDRAC time="283.10" position="0.83,-2.17" type="12" value="2.47" speed="1.27"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="258.60" end="283.70" ego="av77" foe="av73">
        <minTTC time="283.50" position="0.83,-2.17" type="13" value="0.06" speed="2.96"/>
        <maxDRAC time="283.10" position="0.83,-2.17" type="13" value="2.47" speed="2.50"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="261.20" end="292.10" ego="bg_r_E_in_S_out.7" foe="bg_r_N_in_E_out.7">
        <minTTC time="269.40" position="4.82,0.73" type="11" value="8.76" speed="2.60"/>
        <maxDRAC time="263.30" position="4.82,0.73" type="11" value="0.37" speed="5.80"/>
        <PET time="288.18" position="4.82,0.73" type="17" value="1.43" speed="7.35"/>
    </conflict>
    <conflict begin="261.20" end="295.30" ego="bg_r_N_in_E_out.7" foe="bg_r_E_in_S_out.7">
        <minTTC time="269.40" position="4.82,0.73" type="10" value="8.76" speed="2.34"/>
        <maxDRAC time="263.30" position="4.82,0.73" type="10" value="0.37" speed="1.51"/>
        <PET time="288.18" position="4.82,0.73" type="17" value="1.43" speed="13.43"/>
    </conflict>
    <conflict begin="259.10" end="297.80" ego="bg_r_W_in_E_out.7" foe="bg_r_N_in_S_out.7">
        <minTTC time="271.50" position="-2.65,-1.75" type="11" value="3019.74" speed="0.01"/>
        <maxDRAC time="259.10" position="-2.65,-1.75" type="11" value="0.82" speed="9.47"/>
        <PET time="294.02" position="-2.65,-5.25" type="17" value="1.29" speed="7.33"/>
    </conflict>
    <conflict begin="259.10" end="301.00" ego="bg_r_N_in_S_out.7" foe="bg_r_W_in_E_out.7">
        <minTTC time="271.50" position="-2.65,-1.75" type="10" value="3019.74" speed="2.20"/>
        <maxDRAC time="259.10" position="-2.65,-1.75" type="10" value="0.82" speed="9.11"/>
        <PET time="294.02" position="-2.65,-5.25" type="17" value="1.29" speed="13.76"/>
    </conflict>
    <conflict begin="266.00" end="301.00" ego="bg_r_W_in_E_out.7" foe="av75">
        <minTTC time="294.50" position="1.11,-6.24" type="12" value="0.93" speed="6.32"/>
        <maxDRAC time="293.70" position="1.11,-6.24" type="10" value="0.81" speed="4.58"/>
        <PET time="296.62" position="1.11,-6.24" type="17" value="1.22" speed="13.40"/>
    </conflict>
    <conflict begin="266.00" end="301.20" ego="av80" foe="av75">
        <minTTC time="300.70" position="-2.17,-0.83" type="12" value="0.06" speed="0.74"/>
        <maxDRAC time="300.70" position="-2.17,-0.83" type="12" value="11.79" speed="0.74"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="266.00" end="301.20" ego="av75" foe="av80">
        <minTTC time="300.70" position="-2.17,-0.83" type="13" value="0.06" speed="1.48"/>
        <maxDRAC time="300.70" position="-2.17,-0.83" type="13" value="11.79" speed="1.48"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="266.00" end="301.00" ego="av75" foe="bg_r_W_in_E_out.7">
        <minTTC time="294.50" position="1.11,-6.24" type="13" value="0.93" speed="1.59"/>
        <maxDRAC time="293.70" position="1.11,-6.24" type="11" value="0.81" speed="2.16"/>
        <PET time="296.62" position="1.11,-6.24" type="17" value="1.22" speed="1.48"/>
    </conflict>
    <conflict begin="293.50" end="314.80" ego="bg_r_N_in_S_out.8" foe="bg_r_W_in_E_out.8">
        <minTTC time="294.30" position="-5.25,-4.35" type="11" value="2.78" speed="16.41"/>
        <maxDRAC time="294.60" position="-5.25,-4.35" type="11" value="1.97" speed="15.31"/>
        <PET time="307.07" position="-6.15,-5.25" type="17" value="1.45" speed="14.52"/>
    </conflict>
    <conflict begin="293.50" end="310.60" ego="bg_r_W_in_E_out.8" foe="bg_r_N_in_S_out.8">
        <minTTC time="294.30" position="-5.25,-4.35" type="10" value="2.78" speed="15.55"/>
        <maxDRAC time="294.60" position="-5.25,-4.35" type="10" value="1.97" speed="15.28"/>
        <PET time="307.07" position="-6.15,-5.25" type="17" value="1.45" speed="6.59"/>
    </conflict>
    <conflict begin="271.00" end="324.30" ego="bg_r_W_in_N_out.7" foe="bg_r_S_in_W_out.7">
        <minTTC time="298.60" position="-2.19,-0.81" type="10" value="9.24" speed="1.40"/>
        <maxDRAC time="297.90" position="-2.19,-0.81" type="10" value="0.10" speed="0.95"/>
        <PET time="320.42" position="-4.82,-0.73" type="17" value="1.45" speed="7.18"/>
    </conflict>
    <conflict begin="271.00" end="327.50" ego="bg_r_S_in_W_out.7" foe="bg_r_W_in_N_out.7">
        <minTTC time="298.60" position="-2.19,-0.81" type="11" value="9.24" speed="1.26"/>
        <maxDRAC time="297.90" position="-2.19,-0.81" type="11" value="0.10" speed="1.66"/>
        <PET time="320.42" position="-4.82,-0.73" type="17" value="1.45" speed="13.14"/>
    </conflict>
    <conflict begin="295.20" end="327.50" ego="bg_r_E_in_W_out.8" foe="bg_r_W_in_N_out.7">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="296.10" position="1.10,1.75" type="11" value="0.59" speed="12.85"/>
        <PET time="323.77" position="1.87,5.25" type="17" value="1.29" speed="7.36"/>
    </conflict>
    <conflict begin="300.10" end="325.30" ego="bg_r_N_in_E_out.8" foe="av85">
        <minTTC time="314.00" position="0.18,5.25" type="12" value="2.14" speed="0.67"/>
        <maxDRAC time="300.10" position="-1.12,6.27" type="11" value="0.35" speed="2.07"/>
        <PET time="317.76" position="0.18,5.25" type="17" value="1.45" speed="10.04"/>
    </conflict>
    <conflict begin="293.50" end="328.90" ego="av84" foe="bg_r_W_in_E_out.8">
        <minTTC time="309.00" position="11.00,-5.25" type="6" value="1.42" speed="3.51"/>
        <maxDRAC time="309.00" position="11.00,-5.25" type="6" value="1.56" speed="3.51"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="293.50" end="328.90" ego="bg_r_W_in_E_out.8" foe="av84">
        <minTTC time="309.00" position="11.00,-5.25" type="7" value="1.42" speed="4.44"/>
        <maxDRAC time="309.00" position="11.00,-5.25" type="7" value="1.56" speed="4.44"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="295.20" end="330.60" ego="bg_r_W_in_N_out.7" foe="bg_r_E_in_W_out.8">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="296.10" position="1.10,1.75" type="10" value="0.59" speed="0.55"/>
        <PET time="323.77" position="1.87,5.25" type="17" value="1.29" speed="13.57"/>
    </conflict>
    <conflict begin="300.10" end="322.90" ego="av85" foe="bg_r_N_in_E_out.8">
        <minTTC time="314.00" position="0.18,5.25" type="13" value="2.14" speed="1.17"/>
        <maxDRAC time="300.10" position="-1.12,6.27" type="10" value="0.35" speed="8.29"/>
        <PET time="317.76" position="0.18,5.25" type="17" value="1.45" speed="4.83"/>
    </conflict>
    <conflict begin="329.80" end="343.20" ego="bg_r_W_in_N_out.9" foe="bg_r_S_in_W_out.8">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="333.70" position="-4.82,-0.73" type="11" value="0.58" speed="5.31"/>
        <PET time="339.30" position="-4.82,-0.73" type="17" value="1.46" speed="7.08"/>
    </conflict>
    <conflict begin="329.60" end="346.40" ego="bg_r_S_in_W_out.8" foe="bg_r_W_in_N_out.9">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="333.70" position="-4.82,-0.73" type="10" value="0.58" speed="1.05"/>
        <PET time="339.30" position="-4.82,-0.73" type="17" value="1.46" speed="12.48"/>
    </conflict>
    <conflict begin="330.30" end="346.40" ego="bg_r_N_in_E_out.9" foe="bg_r_W_in_N_out.9">
        <minTTC time="331.70" position="-0.81,2.19" type="10" value="2.34" speed="13.39"/>
        <maxDRAC time="331.80" position="-0.81,2.19" type="10" value="2.42" speed="13.38"/>
        <PET time="342.54" position="-0.73,4.82" type="17" value="1.46" speed="7.06"/>
    </conflict>
    <conflict begin="331.10" end="348.70" ego="bg_r_N_in_S_out.9" foe="bg_r_W_in_E_out.9">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="332.80" position="-6.15,-5.25" type="10" value="3.51" speed="12.04"/>
        <PET time="343.66" position="-5.25,-4.35" type="17" value="1.31" speed="9.15"/>
    </conflict>
    <conflict begin="331.10" end="346.40" ego="bg_r_N_in_S_out.9" foe="bg_r_W_in_N_out.9">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="332.00" position="-6.24,-1.11" type="10" value="3.46" speed="12.05"/>
        <PET time="343.01" position="-5.25,0.18" type="17" value="2.79" speed="8.15"/>
    </conflict>
    <conflict begin="330.30" end="349.70" ego="bg_r_W_in_N_out.9" foe="bg_r_N_in_E_out.9">
        <minTTC time="331.70" position="-0.81,2.19" type="11" value="2.34" speed="14.31"/>
        <maxDRAC time="331.80" position="-0.81,2.19" type="11" value="2.42" speed="13.86"/>
        <PET time="342.54" position="-0.73,4.82" type="17" value="1.46" speed="13.60"/>
    </conflict>
    <conflict begin="331.10" end="349.50" ego="bg_r_W_in_N_out.9" foe="bg_r_N_in_S_out.9">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="332.00" position="-6.24,-1.11" type="11" value="3.46" speed="12.96"/>
        <PET time="343.01" position="-5.25,0.18" type="17" value="2.79" speed="14.12"/>
    </conflict>
    <conflict begin="331.30" end="351.60" ego="bg_r_E_in_W_out.9" foe="bg_r_S_in_N_out.9">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="331.70" position="1.75,0.85" type="10" value="1.23" speed="12.39"/>
        <PET time="348.19" position="2.65,1.75" type="17" value="1.28" speed="7.57"/>
    </conflict>
    <conflict begin="330.40" end="348.70" ego="bg_r_S_in_N_out.9" foe="bg_r_W_in_E_out.9">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="330.50" position="1.75,-6.15" type="11" value="2.06" speed="13.96"/>
        <PET time="344.72" position="1.75,-6.15" type="17" value="1.48" speed="6.53"/>
    </conflict>
    <conflict begin="331.30" end="351.60" ego="bg_r_S_in_N_out.9" foe="bg_r_E_in_W_out.9">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="331.70" position="1.75,0.85" type="11" value="1.23" speed="10.00"/>
        <PET time="348.19" position="2.65,1.75" type="17" value="1.28" speed="13.27"/>
    </conflict>
    <conflict begin="330.40" end="351.60" ego="bg_r_W_in_E_out.9" foe="bg_r_S_in_N_out.9">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="330.50" position="1.75,-6.15" type="10" value="2.06" speed="13.16"/>
        <PET time="344.72" position="1.75,-6.15" type="17" value="1.48" speed="13.17"/>
    </conflict>
    <conflict begin="331.10" end="348.70" ego="bg_r_W_in_E_out.9" foe="bg_r_N_in_S_out.9">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="332.80" position="-6.15,-5.25" type="11" value="3.51" speed="12.79"/>
        <PET time="343.66" position="-5.25,-4.35" type="17" value="1.31" speed="10.95"/>
    </conflict>
</SSMLog>
