<?xml version="1.0" encoding="UTF-8"?>
<!-- Unsignalised 4-way cross: an all-way-stop centre node and 4 arms of 150 m. -->
<nodes>
    <node id="C" x="0.00" y="0.00" type="allway_stop"/>
    <node id="E" x="150.00" y="0.00" type="dead_end"/>
    <node id="N" x="0.00" y="150.00" type="dead_end"/>
    <node id="W" x="-150.00" y="0.00" type="dead_end"/>
    <node id="S" x="-0.00" y="-150.00" type="dead_end"/>
</nodes>
