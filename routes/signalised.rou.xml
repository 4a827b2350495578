<?xml version="1.0" encoding="UTF-8"?>
<!-- AV demand for signalised.net.xml: every connected entry->exit route (no U-turns). -->
<!-- Written by `mach3-sumo net build`; do not edit by hand. -->
<routes>
    <vType id="av" vClass="passenger" length="4.5" width="1.85" maxSpeed="8.3" accel="3.06" decel="10.0" emergencyDecel="10.0" minGap="2.5" color="0,160,255"/>
    <route id="r_E_in_N_out" edges="E_in N_out"/>
    <route id="r_E_in_S_out" edges="E_in S_out"/>
    <route id="r_E_in_W_out" edges="E_in W_out"/>
    <route id="r_N_in_E_out" edges="N_in E_out"/>
    <route id="r_N_in_S_out" edges="N_in S_out"/>
    <route id="r_N_in_W_out" edges="N_in W_out"/>
    <route id="r_S_in_E_out" edges="S_in E_out"/>
    <route id="r_S_in_N_out" edges="S_in N_out"/>
    <route id="r_S_in_W_out" edges="S_in W_out"/>
    <route id="r_W_in_E_out" edges="W_in E_out"/>
    <route id="r_W_in_N_out" edges="W_in N_out"/>
    <route id="r_W_in_S_out" edges="W_in S_out"/>
</routes>
