<?xml version="1.0" encoding="UTF-8"?>
<!-- Roundabout: 4 ring nodes on the island border (radius 35 m), 4 arms of 150 m. Coordinates in metres; netconvert keeps them as given (offset normalisation off). -->
<nodes>
    <node id="E_ring" x="35.00" y="0.00" type="priority"/>
    <node id="E_far" x="185.00" y="0.00" type="dead_end"/>
    <node id="N_ring" x="0.00" y="35.00" type="priority"/>
    <node id="N_far" x="0.00" y="185.00" type="dead_end"/>
    <node id="W_ring" x="-35.00" y="0.00" type="priority"/>
    <node id="W_far" x="-185.00" y="0.00" type="dead_end"/>
    <node id="S_ring" x="-0.00" y="-35.00" type="priority"/>
    <node id="S_far" x="-0.00" y="-185.00" type="dead_end"/>
</nodes>
