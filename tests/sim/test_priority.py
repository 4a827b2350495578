"""Priority at an unsignalised junction in mixed traffic: an AV on the minor road gives way to SUMO's cars
on the priority road (a planner constraint, for every HLL), and one that does not is counted (PV)."""

from __future__ import annotations

import shutil

import pandas as pd
import pytest

from mach3_sumo.config import Config, SimConfig
from mach3_sumo.env.arrays import Mach3ArrayEnv
from mach3_sumo.episodes import run_episode, run_hll_episode
from mach3_sumo.policy.scripted import TrackPolicy, YieldHLL
from mach3_sumo.results.kpi import episode_kpis
from mach3_sumo.sim import simulation

DEMAND = """<routes>
  <vType id="car" vClass="passenger"/>
  <vType id="av" vClass="passenger"/>
  <flow id="major_ns" type="car" begin="0" end="100" vehsPerHour="450" from="N_in" to="S_out" departSpeed="max"/>
  <flow id="avs_ew" type="av" begin="0" end="100" vehsPerHour="240" from="E_in" to="W_out"/>
  <flow id="major_sn" type="car" begin="3" end="100" vehsPerHour="450" from="S_in" to="N_out" departSpeed="max"/>
</routes>"""
"""SUMO's cars on the major road both ways every 8 s; AVs crossing on the minor road every 15 s."""


@pytest.fixture
def crossing(priority_net, tmp_path) -> SimConfig:
    shutil.copy(priority_net, tmp_path / "priority.net.xml")
    (tmp_path / "demand.rou.xml").write_text(DEMAND)
    cfg = tmp_path / "scenario.sumocfg"
    cfg.write_text(
        '<configuration><input><net-file value="priority.net.xml"/><route-files value="demand.rou.xml"/></input>'
        '<time><begin value="0"/><end value="250"/><step-length value="0.1"/></time></configuration>'
    )
    return SimConfig(
        net=str(tmp_path / "priority.net.xml"), sumocfg=str(cfg), av_type="av", av_max_steps=10**6,
        max_episode_steps=10**7,
    )  # fmt: skip


@pytest.mark.parametrize("seed", [0, 1])
def test_avs_on_the_minor_road_give_way_to_sumo_cars_on_the_major_road(crossing, seed):
    env = Mach3ArrayEnv(Config(sim=crossing))
    try:
        records = pd.DataFrame([r.__dict__ for r in run_hll_episode(env, YieldHLL(), seed)])
    finally:
        env.close()
    assert len(records) == 7 and (records["outcome"] == "success").all()
    assert (records["priority_violations"] == 0).all()
    assert episode_kpis(records, 2000)["PV"] == 0.0


def test_an_av_that_ignores_the_major_road_is_counted(crossing):
    """`track` drives its path at v_max with neither planner nor rules: SUMO's major-road cars brake for it
    (no collision), and PV counts the AVs that took their right of way."""
    sim = simulation(crossing)
    try:
        records = pd.DataFrame([r.__dict__ for r in run_episode(sim, TrackPolicy(), 0)])
    finally:
        sim.close()
    violators = int((records["priority_violations"] > 0).sum())
    assert violators >= 2 and episode_kpis(records, 2000)["PV"] == violators
