"""The reference runs of `compare` (free flow, saturation) and HCM's grading with them, by hand."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest

from mach3_sumo.config import Config, SimConfig
from mach3_sumo.runs.compare import hcm_grades
from mach3_sumo.runs.reference import FREE_FLOW, SATURATED, capacities, free_flow_config, saturated_config
from mach3_sumo.runs.trips import Period

COUNTS = (("N", "left", 100.0), ("N", "through", 300.0), ("E", "right", 200.0), ("S", "through", 0.0))


def _config(**sim) -> Config:
    return Config(sim=SimConfig(net="intersection", av_share=0.5, **sim)).validate()


def test_the_free_flow_run_keeps_the_movements_shares_at_its_low_demand():
    """600 veh/h in all -> FREE_FLOW (120): every count times 1/5; 600 veh/h on each of the 4 approaches
    -> 30 veh/h on each; 1200/600/0/0 -> 80/40/0/0."""
    counts = free_flow_config(_config(turning_counts=COUNTS)).sim.turning_counts
    assert [rate for *_, rate in counts] == pytest.approx([20.0, 60.0, 40.0, 0.0]) and FREE_FLOW == 120.0
    assert free_flow_config(_config(demand=(600.0,))).sim.demand == pytest.approx((30.0,))
    assert free_flow_config(_config(demand=(1200.0, 600.0, 0.0, 0.0))).sim.demand == pytest.approx((80, 40, 0, 0))


def test_the_saturated_run_puts_every_approach_with_demand_at_saturation():
    """N (400 veh/h: 1/4 left, 3/4 through) -> 750 + 2250; E (200, all right) -> 3000; S stays 0."""
    counts = saturated_config(_config(turning_counts=COUNTS)).sim.turning_counts
    assert [rate for *_, rate in counts] == pytest.approx([750.0, 2250.0, 3000.0, 0.0]) and SATURATED == 3000.0
    assert saturated_config(_config(demand=(1200.0, 600.0, 0.0, 0.0))).sim.demand == (3000.0, 3000.0, 0.0, 0.0)


def test_capacity_is_the_flow_out_of_each_approach_during_the_period(tmp_path):
    """A 60 s warm-up and a 360 s period (0.1 h): from N_in three trips end inside it (one at 59 s before
    it, one unfinished): 30 veh/h; from E_in one: 10 veh/h."""
    trip = '<tripinfo id="{}" depart="1" departLane="{}_0" arrivalLane="" arrival="{}" duration="1" timeLoss="0" ' \
           'waitingTime="0" departDelay="0" vType="human"/>'  # fmt: skip
    ends = [("a", "N_in", 59), ("b", "N_in", 61), ("c", "N_in", 200), ("d", "N_in", 419), ("e", "N_in", -1),
            ("f", "E_in", 100), ("g", "E_in", 420)]  # fmt: skip
    (tmp_path / "sumo").mkdir()
    xml = "<tripinfos>" + "".join(trip.format(*end) for end in ends) + "</tripinfos>"
    (tmp_path / "sumo" / "seed4.tripinfo.xml").write_text(xml)
    pd.DataFrame({"episode": [0], "seed": [4], "steps": [6000]}).to_csv(tmp_path / "episodes.csv", index=False)
    capacity = capacities(tmp_path, tmp_path / "sumo", Period(60.0, 360.0))
    assert capacity.to_dict() == pytest.approx({"E_in": 10.0, "N_in": 30.0})


def test_hcm_grades_a_roundabout_without_its_geometric_delay_and_f_above_capacity():
    """Control delay 18 s with 6 s geometric: 12 s on a roundabout (B), 18 s elsewhere (C); 9 s at v/c
    1.1: F; no geometric delay measured: the control delay itself."""
    table = pd.DataFrame({"control_delay_s": [18.0, 9.0, 30.0], "geometric_delay_s": [6.0, 1.0, np.nan],
                          "v_c": [0.5, 1.1, np.nan], "LOS": ["", "", ""]})  # fmt: skip
    assert hcm_grades(table, signalised=False, roundabout=True)["LOS"].tolist() == ["B", "F", "D"]
    graded = hcm_grades(table, signalised=False, roundabout=False)
    assert graded["LOS"].tolist() == ["C", "F", "D"]
    assert graded["control_less_geometric_s"].tolist()[:2] == [12.0, 8.0]
