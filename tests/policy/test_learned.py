"""The learned HLL: its fallbacks, worked by hand, and its shield."""

from __future__ import annotations

import numpy as np
import pytest
import torch

from mach3_sumo.config import Config, ConfigError, LearnerConfig, SimConfig
from mach3_sumo.env.arrays import Mach3ArrayEnv
from mach3_sumo.episodes import hll_step
from mach3_sumo.policy.actor import Actor
from mach3_sumo.policy.learned import ActorHLL, with_fallbacks
from mach3_sumo.policy.scripted import YieldHLL


def test_fallbacks_bring_the_target_speed_within_three_metres_per_second():
    u = np.array([[0.9, 1.0], [0.5, 0.2], [0.1, 0.6]])
    speed = np.array([0.0, 8.0, 6.0])  # max speed 10 m/s: reachable bands [0, 3], [5, 11], [3, 9] m/s
    alternatives = with_fallbacks(u, speed, 10.0)
    np.testing.assert_allclose(
        alternatives,
        [
            [[0.9, 1.0], [0.9, 0.3], [0.5, 0.3], [0.5, 0.0]],
            [[0.5, 0.2], [0.5, 0.5], [0.5, 0.5], [0.5, 0.8]],
            [[0.1, 0.6], [0.1, 0.6], [0.5, 0.6], [0.5, 0.6]],
        ],
    )


def test_the_shield_takes_yields_macro_actions_where_it_holds_an_av_back():
    """12 AVs on the intersection for 300 steps: at every decision the shielded actor's rows are yield's
    where yield holds the AV back (queueing, giving way) and the actor's own elsewhere; both happen."""
    torch.manual_seed(0)
    actor = Actor(32)
    plain, shielded = ActorHLL(actor), ActorHLL(actor, shield=True)
    env = Mach3ArrayEnv(Config(sim=SimConfig(net="intersection", agents=12, horizon=300)))
    held = free = 0
    try:
        decision = env.reset(0)
        while not decision.done and env.sim.step_count < 300:
            slots = np.flatnonzero(decision.mask)
            world = env.sim.view(slots)
            observation, previous = decision.observation[slots], decision.previous_macro_action[slots]
            holds, ruled = YieldHLL().decide(world)
            chosen = shielded.macro_actions(observation, previous, world)
            np.testing.assert_array_equal(chosen[holds], ruled[holds])
            np.testing.assert_array_equal(chosen[~holds], plain.macro_actions(observation, previous, world)[~holds])
            held, free = held + int(holds.sum()), free + int((~holds).sum())
            _, decision = hll_step(env, shielded, decision)
    finally:
        env.close()
    assert held > 0 and free > 0


def test_a_shield_needs_the_yield_guide():
    with pytest.raises(ConfigError, match='learner.shield needs learner.guide = "yield"'):
        LearnerConfig(shield=True, guide="cruise").validate()
    assert LearnerConfig(shield=True, guide="yield").validate().shield
