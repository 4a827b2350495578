"""Rewards against values worked out by hand, and progress measured along the AV's own lane."""

from __future__ import annotations

import numpy as np
import pytest

from mach3_sumo.config import RewardConfig
from mach3_sumo.env.reward import OUTCOME_CODES, global_step_reward, lane_progress, step_rewards


def test_one_interval_of_each_outcome_by_hand():
    """Four AVs in one primitive step: 0.8 m along the lane at 8.3 m/s with a 0.1 m lateral move, ending
    by success, collision, off-road and a plain step; and a WR at the decision (it did not drive)."""
    config = RewardConfig()
    codes = np.array(
        [OUTCOME_CODES[o] for o in ("success", "collision", "offroad")] + [0, OUTCOME_CODES["no_trajectory"]]
    )
    progress = np.array([0.8, 0.8, 0.8, 0.8, 0.0])
    speed = np.array([8.3, 8.3, 8.3, 8.3, 0.0])
    lateral = np.array([0.1, -0.1, 0.1, 0.0, 0.0])
    rewards = step_rewards(config, progress, speed, lateral, codes, max_speed=8.3)
    dense = 0.2 * 0.8 + 0.2 * 1.0 - 0.2 * 0.1  # 0.34
    np.testing.assert_allclose(rewards, [dense + 10, dense - 10, dense - 10, 0.2 * 0.8 + 0.2, -10.0])
    assert rewards[0] == pytest.approx(10.34) and rewards[4] == -10.0


def test_timeouts_and_cuts_pay_no_terminal_reward():
    config = RewardConfig()
    codes = np.array([OUTCOME_CODES["timeout"], OUTCOME_CODES["cut"]])
    rewards = step_rewards(config, np.zeros(2), np.full(2, 4.15), np.zeros(2), codes, max_speed=8.3)
    np.testing.assert_allclose(rewards, [0.1, 0.1])


def test_reward_weights_come_from_the_config():
    config = RewardConfig(drive_weight=1.0, speed_weight=0.0, lateral_weight=2.0, success=3.0)
    rewards = step_rewards(
        config, np.array([0.5]), np.array([8.3]), np.array([0.25]), np.array([OUTCOME_CODES["success"]]), max_speed=8.3
    )
    assert rewards[0] == pytest.approx(1.0 * 0.5 - 2.0 * 0.25 + 3.0)


def test_global_reward_is_the_mean_over_the_avs_of_the_step():
    rewards = np.array([1.0, 2.0, 6.0, -10.0, 100.0])
    counted = np.array([True, True, True, True, False])  # the last slot holds no AV in this step
    assert global_step_reward(rewards, counted) == pytest.approx((1 + 2 + 6 - 10) / 4)
    assert global_step_reward(rewards, np.zeros(5, dtype=bool)) == 0.0


def test_lane_progress_scales_reference_progress_to_the_current_lane():
    # on a left bend of radius 40 m, a lane 3.5 m to the left runs on radius 36.5 m
    ds = np.array([1.0, 1.0, 1.0])
    d = np.array([0.2, 3.4, -3.6])  # lanes 0, +1, -1
    progress = lane_progress(ds, d, np.full(3, 1 / 40.0), 3.5)
    np.testing.assert_allclose(progress, [1.0, 36.5 / 40.0, 43.5 / 40.0])


def test_same_speed_on_the_inner_and_outer_ring_lane_earns_the_same_drive_reward(roundabout):
    """Points moving at 8 m/s along the centre of each ring lane, projected on a reference path that runs
    on the outer lane: r^d per second equals the speed on both lanes within 1 %."""
    route = roundabout.route_index["r_E_in_S_out"]
    speed, dt = 8.0, 0.1
    per_second = []
    for lane in ("ring_NW_0", "ring_NW_1"):
        shape = np.array(roundabout.net.getLane(lane).getShape())
        arc = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(shape, axis=0), axis=1))])
        s_lane = np.arange(2.0, arc[-1] - 2.0, speed * dt)
        xy = np.column_stack([np.interp(s_lane, arc, shape[:, 0]), np.interp(s_lane, arc, shape[:, 1])])
        frenet = roundabout.paths.to_frenet(np.full(len(xy), route), xy)
        ds = np.diff(frenet.s)
        kappa = roundabout.paths.curvature_at(np.full(len(ds), route), 0.5 * (frenet.s[1:] + frenet.s[:-1]))
        progress = lane_progress(ds, frenet.d[1:], kappa, 3.5)
        per_second.append(progress.sum() / (len(ds) * dt))
    outer, inner = per_second
    assert inner == pytest.approx(outer, rel=0.01)
    assert outer == pytest.approx(speed, rel=0.01)
