"""The ten KPIs of an episode against values worked out by hand."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest

from mach3_sumo.results.kpi import episode_kpis


def test_kpis_of_a_hand_built_episode():
    """Five AVs in an episode of 1600 steps: 2 successes (300 and 500 steps), a collision, a timeout and a
    WR at the decision (0 steps: no rates, so it is left out of the comfort means)."""
    records = pd.DataFrame(
        {
            "outcome": ["success", "success", "collision", "timeout", "no_trajectory"],
            "steps": [300, 500, 120, 1000, 0],
            "mean_abs_steer_rate": [0.02, 0.04, 0.06, 0.08, np.nan],
            "mean_abs_accel": [0.5, 1.0, 1.5, 2.0, np.nan],
            "mean_abs_jerk": [1.0, 2.0, 3.0, 6.0, np.nan],
        }
    )
    kpis = episode_kpis(records, episode_steps=1600)
    assert (kpis["SR"], kpis["OR"], kpis["WR"], kpis["TR"], kpis["CR"]) == (40.0, 0.0, 20.0, 20.0, 20.0)
    assert kpis["EFF"] == pytest.approx((2 - 3) * 1000 / 1600)  # -0.625 per 1000 steps
    assert kpis["ATS"] == pytest.approx(400.0)
    assert kpis["Avg SCR"] == pytest.approx(0.05)  # (0.02 + 0.04 + 0.06 + 0.08) / 4, not / 5
    assert kpis["Avg Acc"] == pytest.approx(1.25)
    assert kpis["Avg ACR"] == pytest.approx(3.0)


def test_unfinished_avs_share_the_denominator_but_are_no_failures():
    """Four AVs of a scenario run cut at 2000 steps: 2 successes, a collision, one still driving. UR = 1/4;
    the six rates sum to 100 %; EFF counts the collision as the one failure: (2 - 1) * 1000 / 2000 = 0.5."""
    records = pd.DataFrame(
        {
            "outcome": ["success", "success", "collision", "unfinished"],
            "steps": [400, 600, 200, 900],
            "mean_abs_steer_rate": [0.1] * 4,
            "mean_abs_accel": [1.0] * 4,
            "mean_abs_jerk": [2.0] * 4,
        }
    )
    kpis = episode_kpis(records, episode_steps=2000)
    assert (kpis["SR"], kpis["CR"], kpis["TR"], kpis["UR"]) == (50.0, 25.0, 0.0, 25.0)
    assert sum(kpis[k] for k in ("SR", "OR", "WR", "TR", "CR", "UR")) == 100.0
    assert kpis["EFF"] == pytest.approx(0.5)
    assert kpis["ATS"] == pytest.approx(500.0)  # successes only
    assert list(kpis)[-1] == "UR"  # a later column: appended after the others in episodes.csv
