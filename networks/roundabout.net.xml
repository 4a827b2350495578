<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-13T03:14:01.040162+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="roundabout.nod.xml"/>
        <edge-files value="roundabout.edg.xml"/>
    </input>

    <output>
        <output-file value="roundabout.net.xml"/>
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

    <location netOffset="0.00,0.00" convBoundary="-185.00,-185.00,185.00,185.00" origBoundary="-185.00,-185.00,185.00,185.00" projParameter="!"/>

    <edge id=":E_ring_0" function="internal">
        <lane id=":E_ring_0_0" index="0" speed="7.39" length="9.08" width="3.50" shape="45.24,5.25 43.95,5.36 42.79,5.69 41.75,6.24 40.83,7.02 40.03,8.01 39.36,9.23 38.81,10.66"/>
        <lane id=":E_ring_0_1" index="1" speed="9.15" length="14.38" width="3.50" shape="45.24,1.75 43.25,1.93 41.45,2.46 39.83,3.35 38.39,4.60 37.14,6.21 36.08,8.17 35.19,10.49"/>
    </edge>
    <edge id=":E_ring_2" function="internal">
        <lane id=":E_ring_2_0" index="0" speed="7.39" length="9.08" width="3.50" shape="38.81,-10.66 39.36,-9.23 40.03,-8.01 40.83,-7.02 41.75,-6.24 42.79,-5.69 43.95,-5.36 45.24,-5.25"/>
        <lane id=":E_ring_2_1" index="1" speed="8.27" length="11.58" width="3.50" shape="38.81,-10.66 39.63,-8.30 40.48,-6.30 41.37,-4.66 42.29,-3.39 43.24,-2.48 44.23,-1.93 45.24,-1.75"/>
    </edge>
    <edge id=":E_ring_4" function="internal">
        <lane id=":E_ring_4_0" index="0" speed="13.89" length="21.70" width="3.50" shape="38.81,-10.66 39.92,-6.98 40.66,-3.93 41.02,-1.27 41.02,1.27 40.66,3.93 39.92,6.98 38.81,10.66"/>
        <lane id=":E_ring_4_1" index="1" speed="13.89" length="21.70" width="3.50" shape="35.19,-10.49 36.30,-6.82 37.04,-3.83 37.41,-1.23 37.41,1.23 37.04,3.83 36.30,6.82 35.19,10.49"/>
    </edge>
    <edge id=":N_ring_0" function="internal">
        <lane id=":N_ring_0_0" index="0" speed="7.39" length="9.08" width="3.50" shape="-5.25,45.24 -5.36,43.95 -5.69,42.79 -6.24,41.75 -7.02,40.83 -8.01,40.03 -9.23,39.36 -10.66,38.81"/>
        <lane id=":N_ring_0_1" index="1" speed="9.15" length="14.38" width="3.50" shape="-1.75,45.24 -1.93,43.25 -2.46,41.45 -3.35,39.83 -4.60,38.39 -6.21,37.14 -8.17,36.08 -10.49,35.19"/>
    </edge>
    <edge id=":N_ring_2" function="internal">
        <lane id=":N_ring_2_0" index="0" speed="7.39" length="9.08" width="3.50" shape="10.66,38.81 9.23,39.36 8.01,40.03 7.02,40.83 6.24,41.75 5.69,42.79 5.36,43.95 5.25,45.24"/>
        <lane id=":N_ring_2_1" index="1" speed="8.27" length="11.58" width="3.50" shape="10.66,38.81 8.30,39.63 6.30,40.48 4.66,41.37 3.39,42.29 2.48,43.24 1.93,44.23 1.75,45.24"/>
    </edge>
    <edge id=":N_ring_4" function="internal">
        <lane id=":N_ring_4_0" index="0" speed="13.89" length="21.70" width="3.50" shape="10.66,38.81 6.98,39.92 3.93,40.66 1.27,41.02 -1.27,41.02 -3.93,40.66 -6.98,39.92 -10.66,38.81"/>
        <lane id=":N_ring_4_1" index="1" speed="13.89" length="21.70" width="3.50" shape="10.49,35.19 6.82,36.30 3.83,37.04 1.23,37.41 -1.23,37.41 -3.83,37.04 -6.82,36.30 -10.49,35.19"/>
    </edge>
    <edge id=":S_ring_0" function="internal">
        <lane id=":S_ring_0_0" index="0" speed="7.39" length="9.08" width="3.50" shape="5.25,-45.24 5.36,-43.95 5.69,-42.79 6.24,-41.75 7.02,-40.83 8.01,-40.03 9.23,-39.36 10.66,-38.81"/>
        <lane id=":S_ring_0_1" index="1" speed="9.15" length="14.38" width="3.50" shape="1.75,-45.24 1.93,-43.25 2.46,-41.45 3.35,-39.83 4.60,-38.39 6.21,-37.14 8.17,-36.08 10.49,-35.19"/>
    </edge>
    <edge id=":S_ring_2" function="internal">
        <lane id=":S_ring_2_0" index="0" speed="7.39" length="9.08" width="3.50" shape="-10.66,-38.81 -9.23,-39.36 -8.01,-40.03 -7.02,-40.83 -6.24,-41.75 -5.69,-42.79 -5.36,-43.95 -5.25,-45.24"/>
        <lane id=":S_ring_2_1" index="1" speed="8.27" length="11.58" width="3.50" shape="-10.66,-38.81 -8.30,-39.63 -6.30,-40.48 -4.66,-41.37 -3.39,-42.29 -2.48,-43.24 -1.93,-44.23 -1.75,-45.24"/>
    </edge>
    <edge id=":S_ring_4" function="internal">
        <lane id=":S_ring_4_0" index="0" speed="13.89" length="21.70" width="3.50" shape="-10.66,-38.81 -6.98,-39.92 -3.93,-40.66 -1.27,-41.02 1.27,-41.02 3.93,-40.66 6.98,-39.92 10.66,-38.81"/>
        <lane id=":S_ring_4_1" index="1" speed="13.89" length="21.70" width="3.50" shape="-10.49,-35.19 -6.82,-36.30 -3.83,-37.04 -1.23,-37.41 1.23,-37.41 3.83,-37.04 6.82,-36.30 10.49,-35.19"/>
    </edge>
    <edge id=":W_ring_0" function="internal">
        <lane id=":W_ring_0_0" index="0" speed="7.39" length="9.08" width="3.50" shape="-38.81,10.66 -39.36,9.23 -40.03,8.01 -40.83,7.02 -41.75,6.24 -42.79,5.69 -43.95,5.36 -45.24,5.25"/>
        <lane id=":W_ring_0_1" index="1" speed="8.27" length="11.58" width="3.50" shape="-38.81,10.66 -39.63,8.30 -40.48,6.30 -41.37,4.66 -42.29,3.39 -43.24,2.48 -44.23,1.93 -45.24,1.75"/>
    </edge>
    <edge id=":W_ring_2" function="internal">
        <lane id=":W_ring_2_0" index="0" speed="13.89" length="21.70" width="3.50" shape="-38.81,10.66 -39.92,6.98 -40.66,3.93 -41.02,1.27 -41.02,-1.27 -40.66,-3.93 -39.92,-6.98 -38.81,-10.66"/>
        <lane id=":W_ring_2_1" index="1" speed="13.89" length="21.70" width="3.50" shape="-35.19,10.49 -36.30,6.82 -37.04,3.83 -37.41,1.23 -37.41,-1.23 -37.04,-3.83 -36.30,-6.82 -35.19,-10.49"/>
    </edge>
    <edge id=":W_ring_4" function="internal">
        <lane id=":W_ring_4_0" index="0" speed="7.39" length="9.08" width="3.50" shape="-45.24,-5.25 -43.95,-5.36 -42.79,-5.69 -41.75,-6.24 -40.83,-7.02 -40.03,-8.01 -39.36,-9.23 -38.81,-10.66"/>
        <lane id=":W_ring_4_1" index="1" speed="9.15" length="14.38" width="3.50" shape="-45.24,-1.75 -43.25,-1.93 -41.45,-2.46 -39.83,-3.35 -38.39,-4.60 -37.14,-6.21 -36.08,-8.17 -35.19,-10.49"/>
    </edge>

    <edge id="E_in" from="E_far" to="E_ring" priority="-1">
        <lane id="E_in_0" index="0" speed="13.89" length="139.76" width="3.50" shape="185.00,5.25 45.24,5.25"/>
        <lane id="E_in_1" index="1" speed="13.89" length="139.76" width="3.50" shape="185.00,1.75 45.24,1.75"/>
    </edge>
    <edge id="E_out" from="E_ring" to="E_far" priority="-1">
        <lane id="E_out_0" index="0" speed="13.89" length="139.76" width="3.50" shape="45.24,-5.25 185.00,-5.25"/>
        <lane id="E_out_1" index="1" speed="13.89" length="139.76" width="3.50" shape="45.24,-1.75 185.00,-1.75"/>
    </edge>
    <edge id="N_in" from="N_far" to="N_ring" priority="-1">
        <lane id="N_in_0" index="0" speed="13.89" length="139.76" width="3.50" shape="-5.25,185.00 -5.25,45.24"/>
        <lane id="N_in_1" index="1" speed="13.89" length="139.76" width="3.50" shape="-1.75,185.00 -1.75,45.24"/>
    </edge>
    <edge id="N_out" from="N_ring" to="N_far" priority="-1">
        <lane id="N_out_0" index="0" speed="13.89" length="139.76" width="3.50" shape="5.25,45.24 5.25,185.00"/>
        <lane id="N_out_1" index="1" speed="13.89" length="139.76" width="3.50" shape="1.75,45.24 1.75,185.00"/>
    </edge>
    <edge id="S_in" from="S_far" to="S_ring" priority="-1">
        <lane id="S_in_0" index="0" speed="13.89" length="139.76" width="3.50" shape="5.25,-185.00 5.25,-45.24"/>
        <lane id="S_in_1" index="1" speed="13.89" length="139.76" width="3.50" shape="1.75,-185.00 1.75,-45.24"/>
    </edge>
    <edge id="S_out" from="S_ring" to="S_far" priority="-1">
        <lane id="S_out_0" index="0" speed="13.89" length="139.76" width="3.50" shape="-5.25,-45.24 -5.25,-185.00"/>
        <lane id="S_out_1" index="1" speed="13.89" length="139.76" width="3.50" shape="-1.75,-45.24 -1.75,-185.00"/>
    </edge>
    <edge id="W_in" from="W_far" to="W_ring" priority="-1">
        <lane id="W_in_0" index="0" speed="13.89" length="139.76" width="3.50" shape="-185.00,-5.25 -45.24,-5.25"/>
        <lane id="W_in_1" index="1" speed="13.89" length="139.76" width="3.50" shape="-185.00,-1.75 -45.24,-1.75"/>
    </edge>
    <edge id="W_out" from="W_ring" to="W_far" priority="-1">
        <lane id="W_out_0" index="0" speed="13.89" length="139.76" width="3.50" shape="-45.24,5.25 -185.00,5.25"/>
        <lane id="W_out_1" index="1" speed="13.89" length="139.76" width="3.50" shape="-45.24,1.75 -185.00,1.75"/>
    </edge>
    <edge id="ring_EN" from="E_ring" to="N_ring" priority="2" shape="35.00,0.00 34.87,3.05 34.47,6.08 33.81,9.06 32.89,11.97 31.72,14.79 30.31,17.50 28.67,20.08 26.81,22.50 24.75,24.75 22.50,26.81 20.08,28.67 17.50,30.31 14.79,31.72 11.97,32.89 9.06,33.81 6.08,34.47 3.05,34.87 0.00,35.00">
        <lane id="ring_EN_0" index="0" speed="13.89" length="39.03" width="3.50" shape="38.81,10.66 37.83,13.77 36.48,17.01 34.86,20.12 32.98,23.09 30.83,25.88 28.47,28.47 25.88,30.83 23.09,32.98 20.12,34.86 17.01,36.48 13.77,37.83 10.66,38.81"/>
        <lane id="ring_EN_1" index="1" speed="13.89" length="39.03" width="3.50" shape="35.19,10.49 34.54,12.57 33.31,15.53 31.83,18.37 30.11,21.08 28.15,23.63 25.99,25.99 23.63,28.15 21.08,30.11 18.37,31.83 15.53,33.31 12.57,34.54 10.49,35.19"/>
    </edge>
    <edge id="ring_NW" from="N_ring" to="W_ring" priority="2" shape="0.00,35.00 -3.05,34.87 -6.08,34.47 -9.06,33.81 -11.97,32.89 -14.79,31.72 -17.50,30.31 -20.08,28.67 -22.50,26.81 -24.75,24.75 -26.81,22.50 -28.67,20.08 -30.31,17.50 -31.72,14.79 -32.89,11.97 -33.81,9.06 -34.47,6.08 -34.87,3.05 -35.00,0.00">
        <lane id="ring_NW_0" index="0" speed="13.89" length="39.03" width="3.50" shape="-10.66,38.81 -13.77,37.83 -17.01,36.48 -20.12,34.86 -23.09,32.98 -25.88,30.83 -28.47,28.47 -30.83,25.88 -32.98,23.09 -34.86,20.12 -36.48,17.01 -37.83,13.77 -38.81,10.66"/>
        <lane id="ring_NW_1" index="1" speed="13.89" length="39.03" width="3.50" shape="-10.49,35.19 -12.57,34.54 -15.53,33.31 -18.37,31.83 -21.08,30.11 -23.63,28.15 -25.99,25.99 -28.15,23.63 -30.11,21.08 -31.83,18.37 -33.31,15.53 -34.54,12.57 -35.19,10.49"/>
    </edge>
    <edge id="ring_SE" from="S_ring" to="E_ring" priority="2" shape="0.00,-35.00 3.05,-34.87 6.08,-34.47 9.06,-33.81 11.97,-32.89 14.79,-31.72 17.50,-30.31 20.08,-28.67 22.50,-26.81 24.75,-24.75 26.81,-22.50 28.67,-20.08 30.31,-17.50 31.72,-14.79 32.89,-11.97 33.81,-9.06 34.47,-6.08 34.87,-3.05 35.00,0.00">
        <lane id="ring_SE_0" index="0" speed="13.89" length="39.03" width="3.50" shape="10.66,-38.81 13.77,-37.83 17.01,-36.48 20.12,-34.86 23.09,-32.98 25.88,-30.83 28.47,-28.47 30.83,-25.88 32.98,-23.09 34.86,-20.12 36.48,-17.01 37.83,-13.77 38.81,-10.66"/>
        <lane id="ring_SE_1" index="1" speed="13.89" length="39.03" width="3.50" shape="10.49,-35.19 12.57,-34.54 15.53,-33.31 18.37,-31.83 21.08,-30.11 23.63,-28.15 25.99,-25.99 28.15,-23.63 30.11,-21.08 31.83,-18.37 33.31,-15.53 34.54,-12.57 35.19,-10.49"/>
    </edge>
    <edge id="ring_WS" from="W_ring" to="S_ring" priority="2" shape="-35.00,0.00 -34.87,-3.05 -34.47,-6.08 -33.81,-9.06 -32.89,-11.97 -31.72,-14.79 -30.31,-17.50 -28.67,-20.08 -26.81,-22.50 -24.75,-24.75 -22.50,-26.81 -20.08,-28.67 -17.50,-30.31 -14.79,-31.72 -11.97,-32.89 -9.06,-33.81 -6.08,-34.47 -3.05,-34.87 0.00,-35.00">
        <lane id="ring_WS_0" index="0" speed="13.89" length="39.03" width="3.50" shape="-38.81,-10.66 -37.83,-13.77 -36.48,-17.01 -34.86,-20.12 -32.98,-23.09 -30.83,-25.88 -28.47,-28.47 -25.88,-30.83 -23.09,-32.98 -20.12,-34.86 -17.01,-36.48 -13.77,-37.83 -10.66,-38.81"/>
        <lane id="ring_WS_1" index="1" speed="13.89" length="39.03" width="3.50" shape="-35.19,-10.49 -34.54,-12.57 -33.31,-15.53 -31.83,-18.37 -30.11,-21.08 -28.15,-23.63 -25.99,-25.99 -23.63,-28.15 -21.08,-30.11 -18.37,-31.83 -15.53,-33.31 -12.57,-34.54 -10.49,-35.19"/>
    </edge>

    <junction id="E_far" type="dead_end" x="185.00" y="0.00" incLanes="E_out_0 E_out_1" intLanes="" shape="185.00,0.00 185.00,-7.00 185.00,0.00"/>
    <junction id="E_ring" type="priority" x="35.00" y="0.00" incLanes="E_in_0 E_in_1 ring_SE_0 ring_SE_1" intLanes=":E_ring_0_0 :E_ring_0_1 :E_ring_2_0 :E_ring_2_1 :E_ring_4_0 :E_ring_4_1" shape="45.24,7.00 45.24,-7.00 43.04,-7.42 42.18,-7.94 41.49,-8.67 40.97,-9.60 40.61,-10.75 33.39,-10.40 34.69,-6.11 35.48,-2.80 35.74,-0.00 35.48,2.80 34.69,6.11 33.39,10.40 40.61,10.75 41.49,8.67 42.18,7.94 43.04,7.42 44.06,7.10">
        <request index="0" response="010000" foes="010000" cont="0"/>
        <request index="1" response="110000" foes="110000" cont="0"/>
        <request index="2" response="000000" foes="000000" cont="0"/>
        <request index="3" response="000000" foes="000000" cont="0"/>
        <request index="4" response="000000" foes="000011" cont="0"/>
        <request index="5" response="000000" foes="000010" cont="0"/>
    </junction>
    <junction id="N_far" type="dead_end" x="0.00" y="185.00" incLanes="N_out_0 N_out_1" intLanes="" shape="0.00,185.00 7.00,185.00 0.00,185.00"/>
    <junction id="N_ring" type="priority" x="0.00" y="35.00" incLanes="N_in_0 N_in_1 ring_EN_0 ring_EN_1" intLanes=":N_ring_0_0 :N_ring_0_1 :N_ring_2_0 :N_ring_2_1 :N_ring_4_0 :N_ring_4_1" shape="-7.00,45.24 7.00,45.24 7.42,43.04 7.94,42.18 8.67,41.49 9.60,40.97 10.75,40.61 10.40,33.39 6.11,34.69 2.80,35.48 0.00,35.74 -2.80,35.48 -6.11,34.69 -10.40,33.39 -10.75,40.61 -8.67,41.49 -7.94,42.18 -7.42,43.04 -7.10,44.06">
        <request index="0" response="010000" foes="010000" cont="0"/>
        <request index="1" response="110000" foes="110000" cont="0"/>
        <request index="2" response="000000" foes="000000" cont="0"/>
        <request index="3" response="000000" foes="000000" cont="0"/>
        <request index="4" response="000000" foes="000011" cont="0"/>
        <request index="5" response="000000" foes="000010" cont="0"/>
    </junction>
    <junction id="S_far" type="dead_end" x="0.00" y="-185.00" incLanes="S_out_0 S_out_1" intLanes="" shape="0.00,-185.00 -7.00,-185.00 0.00,-185.00"/>
    <junction id="S_ring" type="priority" x="0.00" y="-35.00" incLanes="S_in_0 S_in_1 ring_WS_0 ring_WS_1" intLanes=":S_ring_0_0 :S_ring_0_1 :S_ring_2_0 :S_ring_2_1 :S_ring_4_0 :S_ring_4_1" shape="10.40,-33.39 10.75,-40.61 8.67,-41.49 7.94,-42.18 7.42,-43.04 7.10,-44.06 7.00,-45.24 -7.00,-45.24 -7.42,-43.04 -7.94,-42.18 -8.67,-41.49 -9.60,-40.97 -10.75,-40.61 -10.40,-33.39 -6.11,-34.69 -2.80,-35.48 -0.00,-35.74 2.80,-35.48 6.11,-34.69">
        <request index="0" response="010000" foes="010000" cont="0"/>
        <request index="1" response="110000" foes="110000" cont="0"/>
        <request index="2" response="000000" foes="000000" cont="0"/>
        <request index="3" response="000000" foes="000000" cont="0"/>
        <request index="4" response="000000" foes="000011" cont="0"/>
        <request index="5" response="000000" foes="000010" cont="0"/>
    </junction>
    <junction id="W_far" type="dead_end" x="-185.00" y="0.00" incLanes="W_out_0 W_out_1" intLanes="" shape="-185.00,0.00 -185.00,7.00 -185.00,0.00"/>
    <junction id="W_ring" type="priority" x="-35.00" y="0.00" incLanes="ring_NW_0 ring_NW_1 W_in_0 W_in_1" intLanes=":W_ring_0_0 :W_ring_0_1 :W_ring_2_0 :W_ring_2_1 :W_ring_4_0 :W_ring_4_1" shape="-40.61,10.75 -33.39,10.40 -34.69,6.11 -35.48,2.80 -35.74,0.00 -35.48,-2.80 -34.69,-6.11 -33.39,-10.40 -40.61,-10.75 -41.49,-8.67 -42.18,-7.94 -43.04,-7.42 -44.06,-7.10 -45.24,-7.00 -45.24,7.00 -43.04,7.42 -42.18,7.94 -41.49,8.67 -40.97,9.60">
        <request index="0" response="000000" foes="000000" cont="0"/>
        <request index="1" response="000000" foes="000000" cont="0"/>
        <request index="2" response="000000" foes="110000" cont="0"/>
        <request index="3" response="000000" foes="100000" cont="0"/>
        <request index="4" response="000100" foes="000100" cont="0"/>
        <request index="5" response="001100" foes="001100" cont="0"/>
    </junction>

    <connection from="E_in" to="ring_EN" fromLane="0" toLane="0" via=":E_ring_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="E_in" to="ring_EN" fromLane="1" toLane="1" via=":E_ring_0_1" dir="r" state="m" visibility="9.00"/>
    <connection from="N_in" to="ring_NW" fromLane="0" toLane="0" via=":N_ring_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="N_in" to="ring_NW" fromLane="1" toLane="1" via=":N_ring_0_1" dir="r" state="m" visibility="9.00"/>
    <connection from="S_in" to="ring_SE" fromLane="0" toLane="0" via=":S_ring_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="S_in" to="ring_SE" fromLane="1" toLane="1" via=":S_ring_0_1" dir="r" state="m" visibility="9.00"/>
    <connection from="W_in" to="ring_WS" fromLane="0" toLane="0" via=":W_ring_4_0" dir="r" state="m" visibility="9.00"/>
    <connection from="W_in" to="ring_WS" fromLane="1" toLane="1" via=":W_ring_4_1" dir="r" state="m" visibility="9.00"/>
    <connection from="ring_EN" to="N_out" fromLane="0" toLane="0" via=":N_ring_2_0" dir="r" state="M"/>
    <connection from="ring_EN" to="N_out" fromLane="0" toLane="1" via=":N_ring_2_1" dir="r" state="M"/>
    <connection from="ring_EN" to="ring_NW" fromLane="0" toLane="0" via=":N_ring_4_0" dir="s" state="M"/>
    <connection from="ring_EN" to="ring_NW" fromLane="1" toLane="1" via=":N_ring_4_1" dir="s" state="M"/>
    <connection from="ring_NW" to="W_out" fromLane="0" toLane="0" via=":W_ring_0_0" dir="r" state="M"/>
    <connection from="ring_NW" to="W_out" fromLane="0" toLane="1" via=":W_ring_0_1" dir="r" state="M"/>
    <connection from="ring_NW" to="ring_WS" fromLane="0" toLane="0" via=":W_ring_2_0" dir="s" state="M"/>
    <connection from="ring_NW" to="ring_WS" fromLane="1" toLane="1" via=":W_ring_2_1" dir="s" state="M"/>
    <connection from="ring_SE" to="E_out" fromLane="0" toLane="0" via=":E_ring_2_0" dir="r" state="M"/>
    <connection from="ring_SE" to="E_out" fromLane="0" toLane="1" via=":E_ring_2_1" dir="r" state="M"/>
    <connection from="ring_SE" to="ring_EN" fromLane="0" toLane="0" via=":E_ring_4_0" dir="s" state="M"/>
    <connection from="ring_SE" to="ring_EN" fromLane="1" toLane="1" via=":E_ring_4_1" dir="s" state="M"/>
    <connection from="ring_WS" to="S_out" fromLane="0" toLane="0" via=":S_ring_2_0" dir="r" state="M"/>
    <connection from="ring_WS" to="S_out" fromLane="0" toLane="1" via=":S_ring_2_1" dir="r" state="M"/>
    <connection from="ring_WS" to="ring_SE" fromLane="0" toLane="0" via=":S_ring_4_0" dir="s" state="M"/>
    <connection from="ring_WS" to="ring_SE" fromLane="1" toLane="1" via=":S_ring_4_1" dir="s" state="M"/>

    <connection from=":E_ring_0" to="ring_EN" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E_ring_0" to="ring_EN" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":E_ring_2" to="E_out" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E_ring_2" to="E_out" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":E_ring_4" to="ring_EN" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E_ring_4" to="ring_EN" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":N_ring_0" to="ring_NW" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":N_ring_0" to="ring_NW" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":N_ring_2" to="N_out" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":N_ring_2" to="N_out" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":N_ring_4" to="ring_NW" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":N_ring_4" to="ring_NW" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":S_ring_0" to="ring_SE" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":S_ring_0" to="ring_SE" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":S_ring_2" to="S_out" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":S_ring_2" to="S_out" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":S_ring_4" to="ring_SE" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":S_ring_4" to="ring_SE" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":W_ring_0" to="W_out" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":W_ring_0" to="W_out" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":W_ring_2" to="ring_WS" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":W_ring_2" to="ring_WS" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":W_ring_4" to="ring_WS" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":W_ring_4" to="ring_WS" fromLane="1" toLane="1" dir="r" state="M"/>

    <roundabout nodes="E_ring N_ring S_ring W_ring" edges="ring_EN ring_NW ring_SE ring_WS"/>

</net>
