<?xml version="1.0" encoding="UTF-8"?>
<!-- Ring edges are drawn counter-clockwise (19 shape points each); with spreadType "right" the shape is the inner border of the ring, so the island radius is 35 m and the lane centres lie at 36.75 m (lane 1) and 40.25 m (lane 0). -->
<edges>
    <edge id="E_in" from="E_far" to="E_ring" numLanes="2" speed="13.89"/>
    <edge id="E_out" from="E_ring" to="E_far" numLanes="2" speed="13.89"/>
    <edge id="N_in" from="N_far" to="N_ring" numLanes="2" speed="13.89"/>
    <edge id="N_out" from="N_ring" to="N_far" numLanes="2" speed="13.89"/>
    <edge id="W_in" from="W_far" to="W_ring" numLanes="2" speed="13.89"/>
    <edge id="W_out" from="W_ring" to="W_far" numLanes="2" speed="13.89"/>
    <edge id="S_in" from="S_far" to="S_ring" numLanes="2" speed="13.89"/>
    <edge id="S_out" from="S_ring" to="S_far" numLanes="2" speed="13.89"/>
    <edge id="ring_EN" from="E_ring" to="N_ring" numLanes="2" speed="13.89" priority="2" shape="35.00,0.00 34.87,3.05 34.47,6.08 33.81,9.06 32.89,11.97 31.72,14.79 30.31,17.50 28.67,20.08 26.81,22.50 24.75,24.75 22.50,26.81 20.08,28.67 17.50,30.31 14.79,31.72 11.97,32.89 9.06,33.81 6.08,34.47 3.05,34.87 0.00,35.00"/>
    <edge id="ring_NW" from="N_ring" to="W_ring" numLanes="2" speed="13.89" priority="2" shape="0.00,35.00 -3.05,34.87 -6.08,34.47 -9.06,33.81 -11.97,32.89 -14.79,31.72 -17.50,30.31 -20.08,28.67 -22.50,26.81 -24.75,24.75 -26.81,22.50 -28.67,20.08 -30.31,17.50 -31.72,14.79 -32.89,11.97 -33.81,9.06 -34.47,6.08 -34.87,3.05 -35.00,0.00"/>
    <edge id="ring_WS" from="W_ring" to="S_ring" numLanes="2" speed="13.89" priority="2" shape="-35.00,0.00 -34.87,-3.05 -34.47,-6.08 -33.81,-9.06 -32.89,-11.97 -31.72,-14.79 -30.31,-17.50 -28.67,-20.08 -26.81,-22.50 -24.75,-24.75 -22.50,-26.81 -20.08,-28.67 -17.50,-30.31 -14.79,-31.72 -11.97,-32.89 -9.06,-33.81 -6.08,-34.47 -3.05,-34.87 -0.00,-35.00"/>
    <edge id="ring_SE" from="S_ring" to="E_ring" numLanes="2" speed="13.89" priority="2" shape="-0.00,-35.00 3.05,-34.87 6.08,-34.47 9.06,-33.81 11.97,-32.89 14.79,-31.72 17.50,-30.31 20.08,-28.67 22.50,-26.81 24.75,-24.75 26.81,-22.50 28.67,-20.08 30.31,-17.50 31.72,-14.79 32.89,-11.97 33.81,-9.06 34.47,-6.08 34.87,-3.05 35.00,-0.00"/>
</edges>
