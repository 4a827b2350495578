<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-13T03:14:01.269999+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="intersection.nod.xml"/>
        <edge-files value="intersection.edg.xml"/>
    </input>

    <output>
        <output-file value="intersection.net.xml"/>
    </output>

    <processing>
        <offset.disable-normalization value="true"/>
        <roundabouts.guess value="true"/>
    </processing>

    <building_defaults>
        <default.lanewidth value="3.5"/>
    </building_defaults>

    <junctions>
        <no-turnarounds value="true"/>
        <junctions.corner-detail value="5"/>
        <junctions.internal-link-detail value="8"/>
    </junctions>

    <report>
        <no-warnings value="true"/>
    </report>

</netconvertConfiguration>
-->

<net version="1.20" junctionCornerDetail="5" junctionLinkDetail="8" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="-150.00,-150.00,150.00,150.00" origBoundary="-150.00,-150.00,150.00,150.00" projParameter="!"/>

    <edge id=":C_0" function="internal">
        <lane id=":C_0_0" index="0" speed="6.63" length="9.31" width="3.50" shape="-5.25,11.00 -5.37,9.47 -5.72,8.18 -6.31,7.13 -7.13,6.31 -8.18,5.72 -9.47,5.37 -11.00,5.25"/>
    </edge>
    <edge id=":C_1" function="internal">
        <lane id=":C_1_0" index="0" speed="13.89" length="22.00" width="3.50" shape="-5.25,11.00 -5.25,-11.00"/>
        <lane id=":C_1_1" index="1" speed="13.89" length="22.00" width="3.50" shape="-1.75,11.00 -1.75,-11.00"/>
    </edge>
    <edge id=":C_3" function="internal">
        <lane id=":C_3_0" index="0" speed="9.57" length="20.65" width="3.50" shape="-1.75,11.00 -1.49,7.62 -0.71,4.76 0.59,2.41 2.41,0.59 4.76,-0.71 7.62,-1.49 11.00,-1.75"/>
    </edge>
    <edge id=":C_4" function="internal">
        <lane id=":C_4_0" index="0" speed="6.63" length="9.31" width="3.50" shape="11.00,5.25 9.47,5.37 8.18,5.72 7.13,6.31 6.31,7.13 5.72,8.18 5.37,9.47 5.25,11.00"/>
    </edge>
    <edge id=":C_5" function="internal">
        <lane id=":C_5_0" index="0" speed="13.89" length="22.00" width="3.50" shape="11.00,5.25 -11.00,5.25"/>
        <lane id=":C_5_1" index="1" speed="13.89" length="22.00" width="3.50" shape="11.00,1.75 -11.00,1.75"/>
    </edge>
    <edge id=":C_7" function="internal">
        <lane id=":C_7_0" index="0" speed="9.57" length="20.65" width="3.50" shape="11.00,1.75 7.62,1.49 4.76,0.71 2.41,-0.59 0.59,-2.41 -0.71,-4.76 -1.49,-7.62 -1.75,-11.00"/>
    </edge>
    <edge id=":C_8" function="internal">
        <lane id=":C_8_0" index="0" speed="6.63" length="9.31" width="3.50" shape="5.25,-11.00 5.37,-9.47 5.72,-8.18 6.31,-7.13 7.13,-6.31 8.18,-5.72 9.47,-5.37 11.00,-5.25"/>
    </edge>
    <edge id=":C_9" function="internal">
        <lane id=":C_9_0" index="0" speed="13.89" length="22.00" width="3.50" shape="5.25,-11.00 5.25,11.00"/>
        <lane id=":C_9_1" index="1" speed="13.89" length="22.00" width="3.50" shape="1.75,-11.00 1.75,11.00"/>
    </edge>
    <edge id=":C_11" function="internal">
        <lane id=":C_11_0" index="0" speed="9.57" length="20.65" width="3.50" shape="1.75,-11.00 1.49,-7.62 0.71,-4.76 -0.59,-2.41 -2.41,-0.59 -4.76,0.71 -7.62,1.49 -11.00,1.75"/>
    </edge>
    <edge id=":C_12" function="internal">
        <lane id=":C_12_0" index="0" speed="6.63" length="9.31" width="3.50" shape="-11.00,-5.25 -9.47,-5.37 -8.18,-5.72 -7.13,-6.31 -6.31,-7.13 -5.72,-8.18 -5.37,-9.47 -5.25,-11.00"/>
    </edge>
    <edge id=":C_13" function="internal">
        <lane id=":C_13_0" index="0" speed="13.89" length="22.00" width="3.50" shape="-11.00,-5.25 11.00,-5.25"/>
        <lane id=":C_13_1" index="1" speed="13.89" length="22.00" width="3.50" shape="-11.00,-1.75 11.00,-1.75"/>
    </edge>
    <edge id=":C_15" function="internal">
        <lane id=":C_15_0" index="0" speed="9.57" length="20.65" width="3.50" shape="-11.00,-1.75 -7.62,-1.49 -4.76,-0.71 -2.41,0.59 -0.59,2.41 0.71,4.76 1.49,7.62 1.75,11.00"/>
    </edge>

    <edge id="E_in" from="E" to="C" priority="-1">
        <lane id="E_in_0" index="0" speed="13.89" length="139.00" width="3.50" shape="150.00,5.25 11.00,5.25"/>
        <lane id="E_in_1" index="1" speed="13.89" length="139.00" width="3.50" shape="150.00,1.75 11.00,1.75"/>
    </edge>
    <edge id="E_out" from="C" to="E" priority="-1">
        <lane id="E_out_0" index="0" speed="13.89" length="139.00" width="3.50" shape="11.00,-5.25 150.00,-5.25"/>
        <lane id="E_out_1" index="1" speed="13.89" length="139.00" width="3.50" shape="11.00,-1.75 150.00,-1.75"/>
    </edge>
    <edge id="N_in" from="N" to="C" priority="-1">
        <lane id="N_in_0" index="0" speed="13.89" length="139.00" width="3.50" shape="-5.25,150.00 -5.25,11.00"/>
        <lane id="N_in_1" index="1" speed="13.89" length="139.00" width="3.50" shape="-1.75,150.00 -1.75,11.00"/>
    </edge>
    <edge id="N_out" from="C" to="N" priority="-1">
        <lane id="N_out_0" index="0" speed="13.89" length="139.00" width="3.50" shape="5.25,11.00 5.25,150.00"/>
        <lane id="N_out_1" index="1" speed="13.89" length="139.00" width="3.50" shape="1.75,11.00 1.75,150.00"/>
    </edge>
    <edge id="S_in" from="S" to="C" priority="-1">
        <lane id="S_in_0" index="0" speed="13.89" length="139.00" width="3.50" shape="5.25,-150.00 5.25,-11.00"/>
        <lane id="S_in_1" index="1" speed="13.89" length="139.00" width="3.50" shape="1.75,-150.00 1.75,-11.00"/>
    </edge>
    <edge id="S_out" from="C" to="S" priority="-1">
        <lane id="S_out_0" index="0" speed="13.89" length="139.00" width="3.50" shape="-5.25,-11.00 -5.25,-150.00"/>
        <lane id="S_out_1" index="1" speed="13.89" length="139.00" width="3.50" shape="-1.75,-11.00 -1.75,-150.00"/>
    </edge>
    <edge id="W_in" from="W" to="C" priority="-1">
        <lane id="W_in_0" index="0" speed="13.89" length="139.00" width="3.50" shape="-150.00,-5.25 -11.00,-5.25"/>
        <lane id="W_in_1" index="1" speed="13.89" length="139.00" width="3.50" shape="-150.00,-1.75 -11.00,-1.75"/>
    </edge>
    <edge id="W_out" from="C" to="W" priority="-1">
        <lane id="W_out_0" index="0" speed="13.89" length="139.00" width="3.50" shape="-11.00,5.25 -150.00,5.25"/>
        <lane id="W_out_1" index="1" speed="13.89" length="139.00" width="3.50" shape="-11.00,1.75 -150.00,1.75"/>
    </edge>

    <junction id="C" type="allway_stop" x="0.00" y="0.00" incLanes="N_in_0 N_in_1 E_in_0 E_in_1 S_in_0 S_in_1 W_in_0 W_in_1" intLanes=":C_0_0 :C_1_0 :C_1_1 :C_3_0 :C_4_0 :C_5_0 :C_5_1 :C_7_0 :C_8_0 :C_9_0 :C_9_1 :C_11_0 :C_12_0 :C_13_0 :C_13_1 :C_15_0" shape="-7.00,11.00 7.00,11.00 7.44,8.78 8.00,8.00 8.78,7.44 9.78,7.11 11.00,7.00 11.00,-7.00 8.78,-7.44 8.00,-8.00 7.44,-8.78 7.11,-9.78 7.00,-11.00 -7.00,-11.00 -7.44,-8.78 -8.00,-8.00 -8.78,-7.44 -9.78,-7.11 -11.00,-7.00 -11.00,7.00 -8.78,7.44 -8.00,8.00 -7.44,8.78 -7.11,9.78">
        <request index="0"  response="0000000001100000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1111100011100000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1111100011100000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1110011011100000" foes="1110011011100000" cont="0"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="1000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="1000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="0"/>
        <request index="8"  response="0110000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="1110000011111000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1110000011111000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1110000011100110" foes="1110000011100110" cont="0"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111110001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111110001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="0"/>
    </junction>
    <junction id="E" type="dead_end" x="150.00" y="0.00" incLanes="E_out_0 E_out_1" intLanes="" shape="150.00,0.00 150.00,-7.00 150.00,0.00"/>
    <junction id="N" type="dead_end" x="0.00" y="150.00" incLanes="N_out_0 N_out_1" intLanes="" shape="0.00,150.00 7.00,150.00 0.00,150.00"/>
    <junction id="S" type="dead_end" x="0.00" y="-150.00" incLanes="S_out_0 S_out_1" intLanes="" shape="0.00,-150.00 -7.00,-150.00 0.00,-150.00"/>
    <junction id="W" type="dead_end" x="-150.00" y="0.00" incLanes="W_out_0 W_out_1" intLanes="" shape="-150.00,0.00 -150.00,7.00 -150.00,0.00"/>

    <connection from="E_in" to="N_out" fromLane="0" toLane="0" via=":C_4_0" dir="r" state="w"/>
    <connection from="E_in" to="W_out" fromLane="0" toLane="0" via=":C_5_0" dir="s" state="w"/>
    <connection from="E_in" to="W_out" fromLane="1" toLane="1" via=":C_5_1" dir="s" state="w"/>
    <connection from="E_in" to="S_out" fromLane="1" toLane="1" via=":C_7_0" dir="l" state="w"/>
    <connection from="N_in" to="W_out" fromLane="0" toLane="0" via=":C_0_0" dir="r" state="w"/>
    <connection from="N_in" to="S_out" fromLane="0" toLane="0" via=":C_1_0" dir="s" state="w"/>
    <connection from="N_in" to="S_out" fromLane="1" toLane="1" via=":C_1_1" dir="s" state="w"/>
    <connection from="N_in" to="E_out" fromLane="1" toLane="1" via=":C_3_0" dir="l" state="w"/>
    <connection from="S_in" to="E_out" fromLane="0" toLane="0" via=":C_8_0" dir="r" state="w"/>
    <connection from="S_in" to="N_out" fromLane="0" toLane="0" via=":C_9_0" dir="s" state="w"/>
    <connection from="S_in" to="N_out" fromLane="1" toLane="1" via=":C_9_1" dir="s" state="w"/>
    <connection from="S_in" to="W_out" fromLane="1" toLane="1" via=":C_11_0" dir="l" state="w"/>
    <connection from="W_in" to="S_out" fromLane="0" toLane="0" via=":C_12_0" dir="r" state="w"/>
    <connection from="W_in" to="E_out" fromLane="0" toLane="0" via=":C_13_0" dir="s" state="w"/>
    <connection from="W_in" to="E_out" fromLane="1" toLane="1" via=":C_13_1" dir="s" state="w"/>
    <connection from="W_in" to="N_out" fromLane="1" toLane="1" via=":C_15_0" dir="l" state="w"/>

    <connection from=":C_0" to="W_out" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C_1" to="S_out" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C_1" to="S_out" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C_3" to="E_out" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C_4" to="N_out" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C_5" to="W_out" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C_5" to="W_out" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C_7" to="S_out" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C_8" to="E_out" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C_9" to="N_out" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C_9" to="N_out" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C_11" to="W_out" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C_12" to="S_out" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C_13" to="E_out" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C_13" to="E_out" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C_15" to="N_out" fromLane="0" toLane="1" dir="l" state="M"/>

</net>
