<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-17T09:41:43.665073+00:00 by Eclipse SUMO libsumo 1.28.0
<libsumoConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/libsumoConfiguration.xsd">

    <input>
        <net-file value="/tmp/wtcmp/networks/intersection.net.xml"/>
        <route-files value="/tmp/wtcmp/routes/intersection.rou.xml,/tmp/mach3-sumo-2s4o4chd/intersection.background.rou.xml"/>
    </input>

    <output>
        <queue-output value="/tmp/wtcmp/evaluation/compare/intersection/yield/sumo/seed2.queue.xml"/>
        <queue-output.aggregation value="60"/>
        <queue-output.percentile value="95"/>
        <tripinfo-output value="/tmp/wtcmp/evaluation/compare/intersection/yield/sumo/seed2.tripinfo.xml"/>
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
        <device.ssm.file value="/tmp/wtcmp/evaluation/compare/intersection/yield/sumo/seed2.ssm.xml"/>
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
    <conflict begin="43.50" end="57.10" ego="bg_r_E_in_W_out.1" foe="bg_r_N_in_S_out.1">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="44.60" position="-5.25,6.15" type="10" value="3.10" speed="10.71"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="42.70" end="59.80" ego="bg_r_E_in_S_out.1" foe="bg_r_S_in_N_out.1">
        <minTTC time="44.50" position="1.75,-3.60" type="10" value="3.26" speed="12.63"/>
        <maxDRAC time="45.30" position="3.65,0.10" type="11" value="3.00" speed="12.25"/>
        <PET time="55.68" position="1.75,-3.60" type="17" value="1.69" speed="12.49"/>
    </conflict>
    <conflict begin="43.50" end="61.50" ego="bg_r_N_in_S_out.1" foe="bg_r_E_in_W_out.1">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="44.60" position="-5.25,6.15" type="11" value="3.10" speed="12.59"/>
        <PET time="59.60" position="-0.85,5.25" type="17" value="8.85" speed="13.60"/>
    </conflict>
    <conflict begin="43.60" end="62.80" ego="bg_r_E_in_W_out.1" foe="bg_r_S_in_N_out.1">
        <minTTC time="45.00" position="1.75,4.35" type="10" value="3.65" speed="11.37"/>
        <maxDRAC time="45.20" position="2.65,5.25" type="11" value="1.44" speed="11.05"/>
        <PET time="59.03" position="2.65,5.25" type="17" value="1.28" speed="7.53"/>
    </conflict>
    <conflict begin="42.70" end="59.80" ego="bg_r_S_in_N_out.1" foe="bg_r_E_in_S_out.1">
        <minTTC time="44.50" position="1.75,-3.60" type="11" value="3.26" speed="10.31"/>
        <maxDRAC time="45.30" position="3.65,0.10" type="10" value="3.00" speed="10.07"/>
        <PET time="55.68" position="1.75,-3.60" type="17" value="1.69" speed="7.24"/>
    </conflict>
    <conflict begin="43.60" end="65.90" ego="bg_r_S_in_N_out.1" foe="bg_r_E_in_W_out.1">
        <minTTC time="45.00" position="1.75,4.35" type="11" value="3.65" speed="10.02"/>
        <maxDRAC time="45.20" position="2.65,5.25" type="10" value="1.44" speed="9.82"/>
        <PET time="59.03" position="2.65,5.25" type="17" value="1.28" speed="13.43"/>
    </conflict>
    <conflict begin="44.40" end="71.60" ego="av17" foe="bg_r_S_in_E_out.1">
        <minTTC time="58.70" position="5.25,-16.10" type="2" value="1.39" speed="7.68"/>
        <maxDRAC time="58.60" position="5.25,-16.10" type="2" value="2.86" speed="8.10"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="44.40" end="71.60" ego="bg_r_S_in_E_out.1" foe="av17">
        <minTTC time="58.70" position="5.25,-16.10" type="3" value="1.39" speed="0.00"/>
        <maxDRAC time="58.60" position="5.25,-16.10" type="3" value="2.86" speed="0.00"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="49.50" end="135.60" ego="av16" foe="bg_r_S_in_W_out.1">
        <minTTC time="61.10" position="-0.18,-5.25" type="13" value="0.86" speed="5.30"/>
        <maxDRAC time="61.10" position="-0.18,-5.25" type="13" value="3.07" speed="5.30"/>
        <PET time="133.99" position="-0.18,-5.25" type="17" value="1.69" speed="7.07"/>
    </conflict>
    <conflict begin="49.50" end="135.60" ego="bg_r_S_in_W_out.1" foe="av16">
        <minTTC time="61.10" position="-0.18,-5.25" type="12" value="0.86" speed="2.40"/>
        <maxDRAC time="61.10" position="-0.18,-5.25" type="12" value="3.07" speed="2.40"/>
        <PET time="133.99" position="-0.18,-5.25" type="17" value="1.69" speed="9.32"/>
    </conflict>
    <conflict begin="64.40" end="144.40" ego="av17" foe="av21">
        <minTTC time="69.10" position="5.25,-22.71" type="3" value="1.40" speed="0.00"/>
        <maxDRAC time="69.00" position="5.25,-22.71" type="3" value="2.85" speed="0.00"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="64.40" end="144.40" ego="av21" foe="av17">
        <minTTC time="69.10" position="5.25,-22.71" type="2" value="1.40" speed="7.68"/>
        <maxDRAC time="69.00" position="5.25,-22.71" type="2" value="2.85" speed="8.10"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="79.10" end="143.10" ego="bg_r_E_in_S_out.2" foe="bg_r_S_in_N_out.2">
        <minTTC time="134.70" position="1.75,-3.60" type="12" value="21.06" speed="1.43"/>
        <maxDRAC time="80.20" position="1.75,-3.60" type="10" value="3.27" speed="11.85"/>
        <PET time="139.09" position="1.75,-3.60" type="17" value="2.18" speed="10.59"/>
    </conflict>
    <conflict begin="79.10" end="143.10" ego="bg_r_S_in_N_out.2" foe="bg_r_E_in_S_out.2">
        <minTTC time="134.70" position="1.75,-3.60" type="13" value="21.06" speed="0.34"/>
        <maxDRAC time="80.20" position="1.75,-3.60" type="11" value="3.27" speed="13.43"/>
        <PET time="139.09" position="1.75,-3.60" type="17" value="2.18" speed="7.27"/>
    </conflict>
    <conflict begin="88.80" end="151.80" ego="av31" foe="bg_r_E_in_N_out.2">
        <minTTC time="93.50" position="46.05,5.25" type="2" value="1.38" speed="7.68"/>
        <maxDRAC time="93.40" position="46.05,5.25" type="2" value="2.88" speed="8.10"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="79.90" end="160.50" ego="bg_r_S_in_W_out.2" foe="bg_r_N_in_S_out.2">
        <minTTC time="81.20" position="-5.25,1.87" type="10" value="4.60" speed="11.78"/>
        <maxDRAC time="81.40" position="-4.31,0.46" type="11" value="1.05" speed="11.39"/>
        <PET time="153.69" position="-5.25,1.87" type="17" value="1.28" speed="11.78"/>
    </conflict>
    <conflict begin="88.80" end="159.70" ego="bg_r_E_in_N_out.2" foe="av31">
        <minTTC time="93.50" position="46.05,5.25" type="3" value="1.38" speed="0.00"/>
        <maxDRAC time="93.40" position="46.05,5.25" type="3" value="2.88" speed="0.00"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="124.50" end="163.10" ego="av44" foe="bg_r_E_in_W_out.3">
        <minTTC time="129.10" position="38.60,1.75" type="2" value="1.49" speed="7.68"/>
        <maxDRAC time="129.00" position="38.60,1.75" type="2" value="2.69" speed="8.10"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="79.90" end="157.50" ego="bg_r_N_in_S_out.2" foe="bg_r_S_in_W_out.2">
        <minTTC time="81.20" position="-5.25,1.87" type="11" value="4.60" speed="8.30"/>
        <maxDRAC time="81.40" position="-4.31,0.46" type="10" value="1.05" speed="8.16"/>
        <PET time="153.69" position="-5.25,1.87" type="17" value="1.28" speed="7.69"/>
    </conflict>
    <conflict begin="73.60" end="168.20" ego="bg_r_W_in_S_out.2" foe="av29">
        <minTTC time="85.90" position="-32.70,-5.25" type="3" value="1.41" speed="0.07"/>
        <maxDRAC time="85.80" position="-32.71,-5.25" type="3" value="2.81" speed="0.08"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="73.60" end="168.20" ego="av29" foe="bg_r_W_in_S_out.2">
        <minTTC time="85.90" position="-32.70,-5.25" type="2" value="1.41" speed="7.68"/>
        <maxDRAC time="85.80" position="-32.71,-5.25" type="2" value="2.81" speed="8.10"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="108.80" end="165.10" ego="av31" foe="av39">
        <minTTC time="117.90" position="56.17,5.25" type="3" value="1.48" speed="0.00"/>
        <maxDRAC time="117.80" position="56.17,5.25" type="3" value="2.61" speed="0.00"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="91.90" end="177.60" ego="av30" foe="av33">
        <minTTC time="96.70" position="-52.93,-5.25" type="3" value="1.35" speed="0.00"/>
        <maxDRAC time="96.60" position="-52.93,-5.25" type="3" value="2.94" speed="0.00"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="91.90" end="177.60" ego="av33" foe="av30">
        <minTTC time="96.70" position="-52.93,-5.25" type="2" value="1.35" speed="7.68"/>
        <maxDRAC time="96.60" position="-52.93,-5.25" type="2" value="2.94" speed="8.10"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="108.80" end="157.40" ego="av39" foe="av31">
        <minTTC time="117.90" position="56.17,5.25" type="2" value="1.48" speed="7.57"/>
        <maxDRAC time="117.80" position="56.17,5.25" type="2" value="2.61" speed="7.91"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="163.80" end="206.90" ego="av56" foe="bg_r_W_in_N_out.3">
        <minTTC time="206.90" position="0.45,4.28" type="12" value="0.07" speed="0.02"/>
        <maxDRAC time="206.90" position="0.45,4.28" type="12" value="13.40" speed="0.02"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="141.90" end="208.80" ego="av40" foe="av53">
        <minTTC time="146.60" position="-79.36,-5.25" type="3" value="1.41" speed="0.08"/>
        <maxDRAC time="146.60" position="-79.36,-5.25" type="3" value="2.85" speed="0.08"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="145.40" end="208.80" ego="av40" foe="bg_r_W_in_E_out.4">
        <minTTC time="182.90" position="-26.70,-5.25" type="2" value="1.42" speed="4.36"/>
        <maxDRAC time="145.60" position="-79.61,-5.25" type="3" value="1.28" speed="0.00"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="141.90" end="208.80" ego="av53" foe="av40">
        <minTTC time="146.60" position="-79.36,-5.25" type="2" value="1.41" speed="8.10"/>
        <maxDRAC time="146.60" position="-79.36,-5.25" type="2" value="2.85" speed="8.10"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="124.50" end="209.50" ego="bg_r_E_in_W_out.3" foe="av44">
        <minTTC time="129.10" position="38.60,1.75" type="3" value="1.49" speed="0.00"/>
        <maxDRAC time="129.00" position="38.60,1.75" type="3" value="2.69" speed="0.00"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="163.80" end="206.90" ego="bg_r_W_in_N_out.3" foe="av56">
        <minTTC time="206.90" position="0.45,4.28" type="13" value="0.07" speed="1.84"/>
        <maxDRAC time="206.90" position="0.45,4.28" type="13" value="13.40" speed="1.84"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="166.10" end="219.40" ego="bg_r_W_in_N_out.3" foe="av54">
        <minTTC time="185.40" position="-19.45,-1.75" type="3" value="1.47" speed="0.00"/>
        <maxDRAC time="169.70" position="-19.45,-1.75" type="3" value="1.77" speed="0.00"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="165.10" end="215.50" ego="av54" foe="bg_r_W_in_E_out.4">
        <minTTC time="169.90" position="-26.96,-1.75" type="2" value="1.34" speed="7.68"/>
        <maxDRAC time="169.80" position="-26.96,-1.75" type="2" value="2.97" speed="8.10"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="166.10" end="219.40" ego="av54" foe="bg_r_W_in_N_out.3">
        <minTTC time="185.40" position="-19.45,-1.75" type="2" value="1.47" speed="5.18"/>
        <maxDRAC time="169.70" position="-19.45,-1.75" type="2" value="1.77" speed="8.28"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="133.30" end="222.40" ego="av45" foe="av48">
        <minTTC time="142.60" position="-1.75,75.95" type="3" value="1.48" speed="0.08"/>
        <maxDRAC time="142.60" position="-1.75,75.95" type="3" value="2.71" speed="0.08"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="133.30" end="222.40" ego="av48" foe="av45">
        <minTTC time="142.60" position="-1.75,75.95" type="2" value="1.48" speed="8.11"/>
        <maxDRAC time="142.60" position="-1.75,75.95" type="2" value="2.71" speed="8.11"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="155.70" end="227.60" ego="av49" foe="bg_r_N_in_S_out.3">
        <minTTC time="218.50" position="-5.25,1.90" type="12" value="6.20" speed="4.44"/>
        <maxDRAC time="218.00" position="-4.31,0.46" type="11" value="0.21" speed="6.46"/>
        <PET time="220.84" position="-5.25,1.90" type="17" value="1.44" speed="8.25"/>
    </conflict>
    <conflict begin="155.70" end="226.30" ego="av49" foe="bg_r_W_in_E_out.4">
        <minTTC time="217.40" position="-0.21,-5.25" type="12" value="1.48" speed="7.34"/>
        <maxDRAC time="217.40" position="-0.21,-5.25" type="12" value="1.26" speed="7.34"/>
        <PET time="219.31" position="-0.21,-5.25" type="17" value="1.40" speed="8.28"/>
    </conflict>
    <conflict begin="145.40" end="208.80" ego="bg_r_W_in_E_out.4" foe="av40">
        <minTTC time="182.90" position="-26.70,-5.25" type="3" value="1.42" speed="0.99"/>
        <maxDRAC time="145.60" position="-79.61,-5.25" type="2" value="1.28" speed="10.94"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="155.70" end="224.50" ego="bg_r_N_in_S_out.3" foe="av49">
        <minTTC time="218.50" position="-5.25,1.90" type="13" value="6.20" speed="1.40"/>
        <maxDRAC time="218.00" position="-4.31,0.46" type="10" value="0.21" speed="0.26"/>
        <PET time="220.84" position="-5.25,1.90" type="17" value="1.44" speed="7.93"/>
    </conflict>
    <conflict begin="155.70" end="224.50" ego="bg_r_W_in_E_out.4" foe="av49">
        <minTTC time="217.40" position="-0.21,-5.25" type="13" value="1.48" speed="3.72"/>
        <maxDRAC time="217.40" position="-0.21,-5.25" type="13" value="1.26" speed="3.72"/>
        <PET time="219.31" position="-0.21,-5.25" type="17" value="1.40" speed="6.50"/>
    </conflict>
    <conflict begin="165.10" end="207.50" ego="bg_r_W_in_E_out.4" foe="av54">
        <minTTC time="169.90" position="-26.96,-1.75" type="3" value="1.34" speed="0.00"/>
        <maxDRAC time="169.80" position="-26.96,-1.75" type="3" value="2.97" speed="0.01"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="202.80" end="234.50" ego="av51" foe="bg_r_W_in_E_out.5">
        <minTTC time="234.40" position="-5.25,-0.85" type="13" value="0.03" speed="1.88"/>
        <maxDRAC time="234.40" position="-5.25,-0.85" type="13" value="7.19" speed="1.88"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="202.80" end="234.50" ego="bg_r_W_in_E_out.5" foe="av51">
        <minTTC time="234.40" position="-5.25,-0.85" type="12" value="0.03" speed="5.99"/>
        <maxDRAC time="234.40" position="-5.25,-0.85" type="12" value="7.19" speed="5.99"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="155.20" end="249.60" ego="av55" foe="av57">
        <minTTC time="159.80" position="-5.25,95.72" type="3" value="1.44" speed="0.08"/>
        <maxDRAC time="159.80" position="-5.25,95.72" type="3" value="2.79" speed="0.08"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="211.90" end="249.60" ego="av55" foe="bg_r_S_in_W_out.4">
        <minTTC time="243.50" position="-4.28,0.45" type="10" value="27.18" speed="0.24"/>
        <maxDRAC time="219.00" position="-4.28,0.45" type="10" value="0.22" speed="2.12"/>
        <PET time="247.46" position="-4.28,0.45" type="17" value="1.25" speed="8.30"/>
    </conflict>
    <conflict begin="155.20" end="249.60" ego="av57" foe="av55">
        <minTTC time="159.80" position="-5.25,95.72" type="2" value="1.44" speed="8.10"/>
        <maxDRAC time="159.80" position="-5.25,95.72" type="2" value="2.79" speed="8.10"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="195.70" end="250.70" ego="bg_r_E_in_N_out.5" foe="av71">
        <minTTC time="200.30" position="48.50,5.25" type="3" value="1.50" speed="0.00"/>
        <maxDRAC time="200.20" position="48.50,5.25" type="3" value="2.67" speed="0.00"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="195.70" end="250.70" ego="av71" foe="bg_r_E_in_N_out.5">
        <minTTC time="200.30" position="48.50,5.25" type="2" value="1.50" speed="7.68"/>
        <maxDRAC time="200.20" position="48.50,5.25" type="2" value="2.67" speed="8.10"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="157.20" end="255.20" ego="av57" foe="av58">
        <minTTC time="161.50" position="-5.25,106.67" type="3" value="1.46" speed="0.25"/>
        <maxDRAC time="161.40" position="-5.25,106.69" type="3" value="2.76" speed="0.10"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="157.20" end="255.20" ego="av58" foe="av57">
        <minTTC time="161.50" position="-5.25,106.67" type="2" value="1.46" speed="7.80"/>
        <maxDRAC time="161.40" position="-5.25,106.69" type="2" value="2.76" speed="8.16"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="160.30" end="257.10" ego="bg_r_S_in_W_out.4" foe="av59">
        <minTTC time="172.30" position="1.75,-62.05" type="3" value="1.34" speed="0.09"/>
        <maxDRAC time="172.20" position="1.75,-62.06" type="3" value="2.93" speed="0.09"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="160.30" end="257.10" ego="av59" foe="bg_r_S_in_W_out.4">
        <minTTC time="172.30" position="1.75,-62.05" type="2" value="1.34" speed="7.68"/>
        <maxDRAC time="172.20" position="1.75,-62.06" type="2" value="2.93" speed="8.10"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="209.20" end="257.30" ego="av73" foe="bg_r_W_in_N_out.5">
        <minTTC time="209.90" position="0.45,4.28" type="10" value="13.42" speed="4.31"/>
        <maxDRAC time="247.50" position="1.87,5.25" type="11" value="0.39" speed="5.16"/>
        <PET time="251.29" position="0.45,4.28" type="17" value="1.20" speed="8.29"/>
    </conflict>
    <conflict begin="211.90" end="249.60" ego="bg_r_S_in_W_out.4" foe="av55">
        <minTTC time="243.50" position="-4.28,0.45" type="11" value="27.18" speed="0.46"/>
        <maxDRAC time="219.00" position="-4.28,0.45" type="11" value="0.22" speed="3.98"/>
        <PET time="247.46" position="-4.28,0.45" type="17" value="1.25" speed="6.87"/>
    </conflict>
    <conflict begin="209.20" end="255.90" ego="bg_r_W_in_N_out.5" foe="av73">
        <minTTC time="209.90" position="0.45,4.28" type="11" value="13.42" speed="4.08"/>
        <maxDRAC time="247.50" position="1.87,5.25" type="10" value="0.39" speed="0.82"/>
        <PET time="251.29" position="0.45,4.28" type="17" value="1.20" speed="7.64"/>
    </conflict>
    <conflict begin="203.00" end="263.10" ego="av60" foe="bg_r_E_in_W_out.5">
        <minTTC time="248.50" position="6.17,1.75" type="10" value="2.01" speed="4.99"/>
        <maxDRAC time="247.90" position="5.25,0.85" type="11" value="1.51" speed="6.49"/>
        <PET time="255.53" position="6.18,1.75" type="17" value="1.46" speed="8.30"/>
    </conflict>
    <conflict begin="203.00" end="259.60" ego="bg_r_E_in_W_out.5" foe="av60">
        <minTTC time="248.50" position="6.17,1.75" type="11" value="2.01" speed="3.85"/>
        <maxDRAC time="247.90" position="5.25,0.85" type="10" value="1.51" speed="2.72"/>
        <PET time="255.53" position="6.18,1.75" type="17" value="1.46" speed="6.77"/>
    </conflict>
    <conflict begin="223.80" end="263.10" ego="bg_r_E_in_W_out.5" foe="av62">
        <minTTC time="255.40" position="5.25,0.85" type="10" value="0.99" speed="3.98"/>
        <maxDRAC time="255.40" position="5.25,0.85" type="10" value="3.56" speed="3.98"/>
        <PET time="258.69" position="5.25,0.85" type="17" value="1.94" speed="12.68"/>
    </conflict>
    <conflict begin="223.80" end="263.10" ego="av62" foe="bg_r_E_in_W_out.5">
        <minTTC time="255.40" position="5.25,0.85" type="11" value="0.99" speed="7.06"/>
        <maxDRAC time="255.40" position="5.25,0.85" type="11" value="3.56" speed="7.06"/>
        <PET time="258.69" position="5.25,0.85" type="17" value="1.94" speed="7.44"/>
    </conflict>
    <conflict begin="218.80" end="278.40" ego="av82" foe="bg_r_E_in_N_out.6">
        <minTTC time="226.30" position="72.25,5.25" type="2" value="1.49" speed="7.68"/>
        <maxDRAC time="226.20" position="72.28,5.25" type="2" value="2.56" speed="8.10"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="238.90" end="273.60" ego="av66" foe="av78">
        <minTTC time="265.80" position="5.25,-0.21" type="12" value="1.49" speed="2.13"/>
        <maxDRAC time="265.80" position="5.25,-0.21" type="12" value="2.11" speed="2.13"/>
        <PET time="271.52" position="5.25,-0.21" type="17" value="4.25" speed="8.27"/>
    </conflict>
    <conflict begin="201.20" end="284.00" ego="av68" foe="av74">
        <minTTC time="205.90" position="1.75,-92.04" type="3" value="1.45" speed="0.00"/>
        <maxDRAC time="205.80" position="1.75,-92.04" type="3" value="2.76" speed="0.00"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="201.20" end="284.00" ego="av74" foe="av68">
        <minTTC time="205.90" position="1.75,-92.04" type="2" value="1.45" speed="7.68"/>
        <maxDRAC time="205.80" position="1.75,-92.04" type="2" value="2.76" speed="8.10"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="238.90" end="273.60" ego="av78" foe="av66">
        <minTTC time="265.80" position="5.25,-0.21" type="13" value="1.49" speed="6.30"/>
        <maxDRAC time="265.80" position="5.25,-0.21" type="13" value="2.11" speed="6.30"/>
        <PET time="271.52" position="5.25,-0.21" type="17" value="4.25" speed="7.07"/>
    </conflict>
    <conflict begin="218.80" end="287.50" ego="bg_r_E_in_N_out.6" foe="av82">
        <minTTC time="226.30" position="72.25,5.25" type="3" value="1.49" speed="0.32"/>
        <maxDRAC time="226.20" position="72.28,5.25" type="3" value="2.56" speed="0.35"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="212.00" end="288.40" ego="av67" foe="av69">
        <minTTC time="275.40" position="-5.25,26.44" type="3" value="1.48" speed="0.00"/>
        <maxDRAC time="212.20" position="-5.25,131.43" type="3" value="2.61" speed="0.08"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="212.00" end="288.40" ego="av69" foe="av67">
        <minTTC time="275.40" position="-5.25,26.44" type="2" value="1.48" speed="7.06"/>
        <maxDRAC time="212.20" position="-5.25,131.43" type="2" value="2.61" speed="8.10"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="253.70" end="289.20" ego="av82" foe="av84">
        <minTTC time="289.10" position="6.17,5.25" type="13" value="0.02" speed="3.44"/>
        <maxDRAC time="289.10" position="6.17,5.25" type="13" value="88.99" speed="3.44"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="253.70" end="289.20" ego="av84" foe="av82">
        <minTTC time="289.10" position="6.17,5.25" type="12" value="0.02" speed="0.00"/>
        <maxDRAC time="289.10" position="6.17,5.25" type="12" value="88.99" speed="0.00"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="260.10" end="332.80" ego="bg_r_E_in_W_out.7" foe="bg_r_N_in_S_out.5">
        <minTTC time="293.50" position="-1.75,6.15" type="10" value="4.38" speed="4.00"/>
        <maxDRAC time="294.00" position="-0.85,5.25" type="11" value="0.46" speed="3.50"/>
        <PET time="325.02" position="-1.75,2.65" type="17" value="1.05" speed="14.05"/>
    </conflict>
    <conflict begin="261.20" end="334.20" ego="bg_r_W_in_E_out.7" foe="bg_r_S_in_N_out.6">
        <minTTC time="272.10" position="1.75,-6.15" type="10" value="31.56" speed="1.24"/>
        <maxDRAC time="275.80" position="0.85,-5.25" type="11" value="0.13" speed="3.09"/>
        <PET time="326.39" position="5.25,-6.15" type="17" value="1.44" speed="13.96"/>
    </conflict>
    <conflict begin="282.00" end="334.20" ego="bg_r_W_in_E_out.7" foe="av98">
        <minTTC time="286.70" position="-16.10,-5.25" type="3" value="1.39" speed="0.00"/>
        <maxDRAC time="286.60" position="-16.10,-5.25" type="3" value="2.86" speed="0.00"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="261.20" end="330.00" ego="bg_r_S_in_N_out.6" foe="bg_r_W_in_E_out.7">
        <minTTC time="272.10" position="1.75,-6.15" type="11" value="31.56" speed="1.26"/>
        <maxDRAC time="275.80" position="0.85,-5.25" type="10" value="0.13" speed="1.05"/>
        <PET time="326.39" position="5.25,-6.15" type="17" value="1.44" speed="4.69"/>
    </conflict>
    <conflict begin="260.10" end="329.40" ego="bg_r_N_in_S_out.5" foe="bg_r_E_in_W_out.7">
        <minTTC time="293.50" position="-1.75,6.15" type="11" value="4.38" speed="0.11"/>
        <maxDRAC time="294.00" position="-0.85,5.25" type="10" value="0.46" speed="0.10"/>
        <PET time="325.02" position="-1.75,2.65" type="17" value="1.05" speed="5.66"/>
    </conflict>
    <conflict begin="282.00" end="334.20" ego="av98" foe="bg_r_W_in_E_out.7">
        <minTTC time="286.70" position="-16.10,-5.25" type="2" value="1.39" speed="7.68"/>
        <maxDRAC time="286.60" position="-16.10,-5.25" type="2" value="2.86" speed="8.10"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="282.60" end="335.80" ego="av98" foe="bg_r_S_in_N_out.7">
        <minTTC time="324.50" position="1.75,-6.17" type="10" value="3.45" speed="5.19"/>
        <maxDRAC time="324.60" position="0.85,-5.25" type="11" value="0.81" speed="5.18"/>
        <PET time="330.51" position="0.85,-5.25" type="17" value="1.44" speed="8.30"/>
    </conflict>
    <conflict begin="282.60" end="335.80" ego="bg_r_S_in_N_out.7" foe="av98">
        <minTTC time="324.50" position="1.75,-6.17" type="11" value="3.45" speed="1.21"/>
        <maxDRAC time="324.60" position="0.85,-5.25" type="10" value="0.81" speed="1.42"/>
        <PET time="330.51" position="0.85,-5.25" type="17" value="1.44" speed="8.83"/>
    </conflict>
    <conflict begin="264.90" end="341.70" ego="bg_r_E_in_S_out.6" foe="bg_r_S_in_W_out.6">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="305.60" position="0.73,-4.82" type="10" value="0.10" speed="1.01"/>
        <PET time="334.60" position="0.73,-4.82" type="17" value="1.43" speed="12.58"/>
    </conflict>
    <conflict begin="229.40" end="342.20" ego="bg_r_W_in_N_out.6" foe="bg_r_N_in_E_out.6">
        <minTTC time="244.20" position="-0.73,4.82" type="10" value="23.67" speed="1.80"/>
        <maxDRAC time="274.60" position="-0.81,2.19" type="11" value="0.21" speed="3.69"/>
        <PET time="333.90" position="-0.73,4.82" type="17" value="1.46" speed="13.80"/>
    </conflict>
    <conflict begin="291.60" end="340.10" ego="av98" foe="av101">
        <minTTC time="301.50" position="-26.29,-5.25" type="3" value="1.45" speed="0.00"/>
        <maxDRAC time="301.40" position="-26.29,-5.25" type="3" value="2.75" speed="0.00"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="264.90" end="338.50" ego="bg_r_S_in_W_out.6" foe="bg_r_E_in_S_out.6">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="305.60" position="0.73,-4.82" type="11" value="0.10" speed="2.31"/>
        <PET time="334.60" position="0.73,-4.82" type="17" value="1.43" speed="7.12"/>
    </conflict>
    <conflict begin="229.40" end="337.80" ego="bg_r_N_in_E_out.6" foe="bg_r_W_in_N_out.6">
        <minTTC time="244.20" position="-0.73,4.82" type="11" value="23.67" speed="1.43"/>
        <maxDRAC time="274.60" position="-0.81,2.19" type="10" value="0.21" speed="0.78"/>
        <PET time="333.90" position="-0.73,4.82" type="17" value="1.46" speed="3.51"/>
    </conflict>
    <conflict begin="255.70" end="349.20" ego="av90" foe="bg_r_N_in_S_out.6">
        <minTTC time="269.10" position="-1.75,31.17" type="2" value="1.32" speed="7.68"/>
        <maxDRAC time="269.00" position="-1.75,31.18" type="2" value="2.98" speed="8.10"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="255.70" end="349.20" ego="bg_r_N_in_S_out.6" foe="av90">
        <minTTC time="269.10" position="-1.75,31.17" type="3" value="1.32" speed="0.06"/>
        <maxDRAC time="269.00" position="-1.75,31.18" type="3" value="2.98" speed="0.07"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="297.40" end="349.50" ego="bg_r_W_in_N_out.7" foe="bg_r_E_in_W_out.8">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="331.30" position="0.46,4.31" type="11" value="0.45" speed="3.94"/>
        <PET time="341.50" position="1.87,5.25" type="17" value="1.46" speed="13.91"/>
    </conflict>
    <conflict begin="291.60" end="332.40" ego="av101" foe="av98">
        <minTTC time="301.50" position="-26.29,-5.25" type="2" value="1.45" speed="7.72"/>
        <maxDRAC time="301.40" position="-26.29,-5.25" type="2" value="2.75" speed="8.13"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="297.40" end="345.10" ego="bg_r_E_in_W_out.8" foe="bg_r_W_in_N_out.7">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="331.30" position="0.46,4.31" type="10" value="0.45" speed="1.88"/>
        <PET time="341.50" position="1.87,5.25" type="17" value="1.46" speed="3.71"/>
    </conflict>
    <conflict begin="304.40" end="356.80" ego="bg_r_S_in_N_out.8" foe="bg_r_E_in_S_out.7">
        <minTTC time="347.10" position="6.24,1.11" type="10" value="1.46" speed="5.80"/>
        <maxDRAC time="347.10" position="6.24,1.11" type="10" value="0.58" speed="5.80"/>
        <PET time="354.32" position="6.24,1.11" type="17" value="5.93" speed="12.92"/>
    </conflict>
    <conflict begin="294.50" end="357.20" ego="bg_r_N_in_S_out.6" foe="bg_r_W_in_E_out.8">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="294.50" position="-2.65,-1.75" type="10" value="0.08" speed="0.10"/>
        <PET time="350.35" position="-2.65,-1.75" type="17" value="1.28" speed="12.78"/>
    </conflict>
    <conflict begin="294.50" end="354.50" ego="bg_r_W_in_E_out.8" foe="bg_r_N_in_S_out.6">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="294.50" position="-2.65,-1.75" type="11" value="0.08" speed="12.10"/>
        <PET time="350.35" position="-2.65,-1.75" type="17" value="1.28" speed="7.63"/>
    </conflict>
    <conflict begin="333.60" end="364.80" ego="av91" foe="bg_r_W_in_E_out.9">
        <minTTC time="357.00" position="-5.25,-4.35" type="11" value="1.16" speed="6.53"/>
        <maxDRAC time="357.00" position="-5.25,-4.35" type="11" value="2.77" speed="6.53"/>
        <PET time="360.45" position="-5.25,-4.35" type="17" value="2.00" speed="7.63"/>
    </conflict>
    <conflict begin="304.40" end="353.90" ego="bg_r_E_in_S_out.7" foe="bg_r_S_in_N_out.8">
        <minTTC time="347.10" position="6.24,1.11" type="11" value="1.46" speed="5.60"/>
        <maxDRAC time="347.10" position="6.24,1.11" type="11" value="0.58" speed="5.60"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="331.00" end="364.80" ego="bg_r_E_in_S_out.7" foe="bg_r_W_in_E_out.9">
        <minTTC time="347.10" position="-1.87,-5.25" type="10" value="3.86" speed="5.60"/>
        <maxDRAC time="347.20" position="-0.46,-4.31" type="11" value="0.77" speed="5.15"/>
        <PET time="358.04" position="-1.87,-5.25" type="17" value="1.28" speed="13.37"/>
    </conflict>
    <conflict begin="331.00" end="361.80" ego="bg_r_W_in_E_out.9" foe="bg_r_E_in_S_out.7">
        <minTTC time="347.10" position="-1.87,-5.25" type="11" value="3.86" speed="3.43"/>
        <maxDRAC time="347.20" position="-0.46,-4.31" type="10" value="0.77" speed="3.58"/>
        <PET time="358.04" position="-1.87,-5.25" type="17" value="1.28" speed="7.72"/>
    </conflict>
    <conflict begin="333.60" end="364.80" ego="bg_r_W_in_E_out.9" foe="av91">
        <minTTC time="357.00" position="-5.25,-4.35" type="10" value="1.16" speed="3.66"/>
        <maxDRAC time="357.00" position="-5.25,-4.35" type="10" value="2.77" speed="3.66"/>
        <PET time="360.45" position="-5.25,-4.35" type="17" value="2.00" speed="8.66"/>
    </conflict>
    <conflict begin="336.30" end="377.90" ego="bg_r_E_in_W_out.9" foe="bg_r_W_in_N_out.8">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="338.40" position="1.87,5.25" type="11" value="1.00" speed="9.34"/>
        <PET time="374.15" position="1.87,5.25" type="17" value="1.29" speed="7.68"/>
    </conflict>
    <conflict begin="352.30" end="377.90" ego="av95" foe="bg_r_W_in_N_out.8">
        <minTTC time="367.20" position="-6.27,-1.12" type="10" value="0.62" speed="7.82"/>
        <maxDRAC time="367.20" position="-6.27,-1.12" type="10" value="1.93" speed="7.82"/>
        <PET time="369.90" position="-6.27,-1.12" type="17" value="1.49" speed="8.29"/>
    </conflict>
    <conflict begin="365.50" end="378.80" ego="av95" foe="bg_r_W_in_E_out.10">
        <minTTC time="367.60" position="-6.18,-5.25" type="10" value="1.90" speed="7.00"/>
        <maxDRAC time="367.60" position="-6.18,-5.25" type="10" value="3.80" speed="7.00"/>
        <PET time="376.70" position="-6.18,-5.25" type="17" value="7.32" speed="8.30"/>
    </conflict>
    <conflict begin="365.80" end="379.00" ego="bg_r_E_in_S_out.8" foe="bg_r_W_in_E_out.10">
        <minTTC time="367.60" position="-0.46,-4.31" type="11" value="2.72" speed="3.71"/>
        <maxDRAC time="367.70" position="-1.87,-5.25" type="10" value="3.23" speed="3.91"/>
        <PET time="377.53" position="-1.87,-5.25" type="17" value="7.30" speed="13.34"/>
    </conflict>
    <conflict begin="290.40" end="380.90" ego="bg_r_W_in_N_out.8" foe="av104">
        <minTTC time="342.60" position="-23.68,-1.75" type="3" value="1.39" speed="0.08"/>
        <maxDRAC time="301.40" position="-47.05,-1.75" type="3" value="2.29" speed="0.82"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="290.40" end="380.90" ego="av104" foe="bg_r_W_in_N_out.8">
        <minTTC time="342.60" position="-23.68,-1.75" type="2" value="1.39" speed="6.30"/>
        <maxDRAC time="301.40" position="-47.05,-1.75" type="2" value="2.29" speed="8.10"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="336.30" end="380.90" ego="bg_r_E_in_W_out.9" foe="bg_r_N_in_E_out.7">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="349.90" position="-1.11,6.24" type="10" value="0.22" speed="1.44"/>
        <PET time="376.85" position="-1.11,6.24" type="17" value="1.48" speed="13.23"/>
    </conflict>
    <conflict begin="336.30" end="380.90" ego="bg_r_E_in_W_out.9" foe="bg_r_S_in_N_out.9">
        <minTTC time="349.50" position="5.25,4.35" type="10" value="25.29" speed="0.74"/>
        <maxDRAC time="351.90" position="6.15,5.25" type="11" value="0.25" speed="2.94"/>
        <PET time="375.82" position="5.25,4.35" type="17" value="1.27" speed="10.58"/>
    </conflict>
    <conflict begin="336.30" end="380.90" ego="bg_r_W_in_N_out.8" foe="bg_r_E_in_W_out.9">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="338.40" position="1.87,5.25" type="10" value="1.00" speed="2.96"/>
        <PET time="374.15" position="1.87,5.25" type="17" value="1.29" speed="11.97"/>
    </conflict>
    <conflict begin="352.30" end="374.50" ego="bg_r_W_in_N_out.8" foe="av95">
        <minTTC time="367.20" position="-6.27,-1.12" type="11" value="0.62" speed="3.01"/>
        <maxDRAC time="367.20" position="-6.27,-1.12" type="11" value="1.93" speed="3.01"/>
        <PET time="369.90" position="-6.27,-1.12" type="17" value="1.49" speed="5.63"/>
    </conflict>
    <conflict begin="365.80" end="374.50" ego="bg_r_W_in_E_out.10" foe="av95">
        <minTTC time="367.60" position="-6.18,-5.25" type="11" value="1.90" speed="14.46"/>
        <maxDRAC time="367.60" position="-6.18,-5.25" type="11" value="3.80" speed="14.46"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="365.80" end="375.30" ego="bg_r_W_in_E_out.10" foe="bg_r_E_in_S_out.8">
        <minTTC time="367.60" position="-0.46,-4.31" type="10" value="2.72" speed="14.46"/>
        <maxDRAC time="367.70" position="-1.87,-5.25" type="11" value="3.23" speed="14.01"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="336.30" end="380.90" ego="bg_r_S_in_N_out.9" foe="bg_r_E_in_W_out.9">
        <minTTC time="349.50" position="5.25,4.35" type="11" value="25.29" speed="1.50"/>
        <maxDRAC time="351.90" position="6.15,5.25" type="10" value="0.25" speed="1.87"/>
        <PET time="375.82" position="5.25,4.35" type="17" value="1.27" speed="9.17"/>
    </conflict>
    <conflict begin="336.30" end="380.90" ego="bg_r_N_in_E_out.7" foe="bg_r_E_in_W_out.9">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="349.90" position="-1.11,6.24" type="11" value="0.22" speed="2.81"/>
        <PET time="376.85" position="-1.11,6.24" type="17" value="1.48" speed="6.57"/>
    </conflict>
</SSMLog>
