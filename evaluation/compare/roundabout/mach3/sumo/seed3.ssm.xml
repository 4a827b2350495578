<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-17T09:44:55.406581+00:00 by Eclipse SUMO libsumo 1.28.0
<libsumoConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/libsumoConfiguration.xsd">

    <input>
        <net-file value="/tmp/wtcmp/networks/roundabout.net.xml"/>
        <route-files value="/tmp/wtcmp/routes/roundabout.rou.xml,/tmp/mach3-sumo-3kg6wgx9/roundabout.background.rou.xml"/>
    </input>

    <output>
        <queue-output value="/tmp/wtcmp/evaluation/compare/roundabout/mach3/sumo/seed3.queue.xml"/>
        <queue-output.aggregation value="60"/>
        <queue-output.percentile value="95"/>
        <tripinfo-output value="/tmp/wtcmp/evaluation/compare/roundabout/mach3/sumo/seed3.tripinfo.xml"/>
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
        <device.ssm.file value="/tmp/wtcmp/evaluation/compare/roundabout/mach3/sumo/seed3.ssm.xml"/>
    </ssm_device>

    <random_number>
        <seed value="3"/>
    </random_number>

</libsumoConfiguration>
-->

<SSMLog>
    <conflict begin="114.70" end="131.00" ego="bg_r_S_in_E_out.3" foe="av16">
        <minTTC time="117.60" position="10.66,-38.81" type="7" value="2.00" speed="10.70"/>
        <maxDRAC time="117.20" position="10.66,-38.81" type="7" value="3.01" speed="12.50"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="89.60" end="145.40" ego="av19" foe="av21">
        <minTTC time="126.90" position="-8.13,-39.96" type="3" value="0.37" speed="1.59"/>
        <maxDRAC time="126.80" position="-8.27,-39.89" type="3" value="6.79" speed="1.30"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="89.60" end="145.40" ego="av21" foe="av19">
        <minTTC time="126.90" position="-8.13,-39.96" type="2" value="0.37" speed="5.85"/>
        <maxDRAC time="126.80" position="-8.27,-39.89" type="2" value="6.79" speed="6.53"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="78.80" end="156.60" ego="av16" foe="av17">
        <minTTC time="131.80" position="40.72,-3.52" type="3" value="1.41" speed="2.59"/>
        <maxDRAC time="93.00" position="-61.88,-5.25" type="3" value="2.38" speed="0.09"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="114.70" end="142.50" ego="av16" foe="bg_r_S_in_E_out.3">
        <minTTC time="117.60" position="10.66,-38.81" type="6" value="2.00" speed="7.66"/>
        <maxDRAC time="117.20" position="10.66,-38.81" type="6" value="3.01" speed="7.49"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="78.80" end="156.60" ego="av17" foe="av16">
        <minTTC time="131.80" position="40.72,-3.52" type="2" value="1.41" speed="6.91"/>
        <maxDRAC time="93.00" position="-61.88,-5.25" type="2" value="2.38" speed="7.93"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="142.90" end="185.10" ego="av26" foe="av23">
        <minTTC time="163.80" position="18.29,35.81" type="3" value="1.40" speed="0.37"/>
        <maxDRAC time="163.80" position="18.29,35.81" type="3" value="2.37" speed="0.37"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="142.90" end="185.10" ego="av23" foe="av26">
        <minTTC time="163.80" position="18.29,35.81" type="2" value="1.40" speed="7.00"/>
        <maxDRAC time="163.80" position="18.29,35.81" type="2" value="2.37" speed="7.00"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="255.80" end="289.00" ego="av54" foe="av64">
        <minTTC time="269.30" position="15.83,-36.97" type="3" value="1.08" speed="1.90"/>
        <maxDRAC time="269.10" position="15.47,-37.12" type="3" value="2.21" speed="1.48"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="255.80" end="285.70" ego="av64" foe="av54">
        <minTTC time="269.30" position="15.83,-36.97" type="2" value="1.08" speed="6.53"/>
        <maxDRAC time="269.10" position="15.47,-37.12" type="2" value="2.21" speed="6.60"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="280.70" end="302.80" ego="av54" foe="av80">
        <minTTC time="301.70" position="-36.32,17.33" type="2" value="1.27" speed="3.11"/>
        <maxDRAC time="293.40" position="-19.76,35.05" type="2" value="1.66" speed="7.53"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="290.00" end="302.80" ego="av54" foe="av82">
        <minTTC time="302.80" position="-32.17,24.14" type="3" value="0.92" speed="0.02"/>
        <maxDRAC time="302.80" position="-32.17,24.14" type="3" value="3.19" speed="0.02"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="263.60" end="302.80" ego="av80" foe="av79">
        <minTTC time="288.30" position="-17.80,36.07" type="2" value="1.37" speed="7.76"/>
        <maxDRAC time="288.30" position="-17.80,36.07" type="2" value="2.32" speed="7.76"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="280.70" end="302.80" ego="av80" foe="av54">
        <minTTC time="301.70" position="-36.32,17.33" type="3" value="1.27" speed="0.03"/>
        <maxDRAC time="293.40" position="-19.76,35.05" type="3" value="1.66" speed="0.91"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="290.00" end="302.80" ego="av82" foe="av54">
        <minTTC time="302.80" position="-32.17,24.14" type="2" value="0.92" speed="5.87"/>
        <maxDRAC time="302.80" position="-32.17,24.14" type="2" value="3.19" speed="5.87"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="261.60" end="314.10" ego="av77" foe="av79">
        <minTTC time="295.00" position="-39.40,9.16" type="3" value="1.25" speed="1.78"/>
        <maxDRAC time="294.90" position="-39.32,9.33" type="3" value="1.69" speed="1.68"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="261.60" end="314.10" ego="av79" foe="av77">
        <minTTC time="295.00" position="-39.40,9.16" type="2" value="1.25" speed="5.82"/>
        <maxDRAC time="294.90" position="-39.32,9.33" type="2" value="1.69" speed="5.97"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="263.60" end="308.10" ego="av79" foe="av80">
        <minTTC time="288.30" position="-17.80,36.07" type="3" value="1.37" speed="1.39"/>
        <maxDRAC time="288.30" position="-17.80,36.07" type="3" value="2.32" speed="1.39"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="246.40" end="324.00" ego="av71" foe="av73">
        <minTTC time="289.80" position="36.33,-17.30" type="3" value="0.66" speed="0.44"/>
        <maxDRAC time="289.80" position="36.33,-17.30" type="3" value="3.58" speed="0.44"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="246.40" end="324.00" ego="av73" foe="av71">
        <minTTC time="289.80" position="36.33,-17.30" type="2" value="0.66" speed="5.13"/>
        <maxDRAC time="289.80" position="36.33,-17.30" type="2" value="3.58" speed="5.13"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="369.50" end="398.40" ego="bg_r_S_in_N_out.10" foe="bg_r_W_in_N_out.10">
        <minTTC time="382.10" position="15.68,37.03" type="3" value="1.42" speed="0.00"/>
        <maxDRAC time="382.10" position="15.68,37.03" type="3" value="2.56" speed="0.00"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="369.80" end="398.40" ego="bg_r_W_in_N_out.10" foe="bg_r_S_in_N_out.10">
        <minTTC time="382.10" position="15.68,37.03" type="2" value="1.42" speed="7.27"/>
        <maxDRAC time="382.10" position="15.68,37.03" type="2" value="2.56" speed="7.27"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
</SSMLog>
