"""Real-world-style layouts (evaluation/layouts.py, 3.2 m lanes): `yield` keeps every AV on the road and
finds trajectories on a guessed three-lane roundabout, a one-lane 20 m ring drawn as chords and a skewed
junction of a 1-lane and a 3-lane road.
The full table over every layout is evaluation/layouts/table.md."""

from __future__ import annotations

import collections
from pathlib import Path

import pytest

from mach3_sumo.config import Config, SimConfig
from mach3_sumo.env.arrays import Mach3ArrayEnv
from mach3_sumo.episodes import run_hll_episode
from mach3_sumo.policy.registry import make_policy

LAYOUTS = Path(__file__).resolve().parents[1] / "evaluation" / "layouts"


@pytest.mark.parametrize("layout", ["roundabout-3lane-r40", "roundabout-1lane-r20", "t-skewed-1to3"])
def test_yield_stays_on_the_road_on_a_real_world_layout(layout):
    env = Mach3ArrayEnv(Config(sim=SimConfig(net=str(LAYOUTS / f"{layout}.net.xml"), agents=10, horizon=400)))
    try:
        counts = collections.Counter(r.outcome for r in run_hll_episode(env, make_policy("yield"), 0, drain=True))
    finally:
        env.close()
    assert counts["success"] > 0
    assert counts["offroad"] == 0
    assert counts["no_trajectory"] == 0
