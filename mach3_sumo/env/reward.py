"""The rewards of paper §3.1, per primitive step, for arrays of AVs.

Individual reward of AV i in step t:

    r^I = c1 r^d + c2 r^s + c3 r^l + r^t
    r^d = nu_t - nu_{t-1}        progress along the AV's current lane [m]
    r^s = |v_t| / v_max
    r^l = -|d_t - d_{t-1}|       lateral move [m]
    r^t = +10 success, -10 off-road, no valid trajectory or collision, 0 otherwise (in the step it ends)

The co-simulation measures progress s along the route's reference path. A lane whose centre lies d_lane to
the left of the path runs parallel to it, so its arc length grows by ds (1 - kappa d_lane) for a step ds
along a path of curvature kappa: on the roundabout the inner ring lane (3.5 m inside the outer one, radii
36.75 and 40.25 m) would otherwise earn 9.5 % more per second than the outer lane at the same speed.

Global reward of the interval (paper eq. for R^G): the sum over its steps of the mean individual reward
over the AVs active in that step (an AV ending with WR at the decision counts in the interval's first step).
"""

from __future__ import annotations

import numpy as np

from ..config import RewardConfig

OUTCOME_CODES = {
    "success": 1,
    "offroad": 2,
    "no_trajectory": 3,
    "timeout": 4,
    "collision": 5,
    "cut": 6,
    "unfinished": 7,
}
"""Outcome name -> integer code of the array interface (0: still driving)."""
OUTCOME_NAMES = {code: name for name, code in OUTCOME_CODES.items()}
TERMINAL_OUTCOMES = ("success", "offroad", "no_trajectory", "collision")
"""Outcomes that terminate an AV (no bootstrap); a timeout, an episode cut or a scenario's end truncates it."""


def terminal_rewards(config: RewardConfig) -> np.ndarray:
    """r^t indexed by outcome code (0 and the truncations pay nothing)."""
    table = np.zeros(max(OUTCOME_CODES.values()) + 1)
    for name in TERMINAL_OUTCOMES:
        table[OUTCOME_CODES[name]] = getattr(config, name)
    return table


def lane_progress(ds: np.ndarray, d: np.ndarray, curvature: np.ndarray, lane_width) -> np.ndarray:
    """Progress [m] along the current lane for a step ds [m] along the reference path: ds (1 - kappa d_lane),
    with d_lane = round(d / w) w the offset of the lane the AV is in [m] and kappa the path's signed
    curvature [1/m] (left turns positive, d positive to the left)."""
    lane_offset = np.round(d / lane_width) * lane_width
    return ds * (1.0 - curvature * lane_offset)


def step_rewards(
    config: RewardConfig,
    progress: np.ndarray,
    speed: np.ndarray,
    lateral_move: np.ndarray,
    outcome: np.ndarray,
    max_speed: float,
) -> np.ndarray:
    """Individual rewards r^I of one primitive step.

    Args:
        progress: r^d, progress along the current lane [m] (see `lane_progress`).
        speed: speed at the end of the step [m/s].
        lateral_move: d_t - d_{t-1} [m].
        outcome: outcome code of the AVs that ended in the step, 0 for the others.
        max_speed: v_max [m/s].
    """
    return (
        config.drive_weight * progress
        + config.speed_weight * np.abs(speed) / max_speed
        - config.lateral_weight * np.abs(lateral_move)
        + terminal_rewards(config)[outcome]
    )


def global_step_reward(rewards: np.ndarray, counted: np.ndarray) -> float:
    """Mean individual reward over the AVs counted in the step (0 when there are none)."""
    return float(rewards[counted].mean()) if counted.any() else 0.0
