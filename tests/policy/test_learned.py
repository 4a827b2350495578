"""The learned HLL: its fallbacks, worked by hand, and its shield."""

from __future__ import annotations

import numpy as np
import pytest
import torch

from mach3_sumo.config import Config, ConfigError, LearnerConfig, SimConfig
from mach3_sumo.env.arrays import Mach3ArrayEnv
from mach3_sumo.episodes import hll_step
from mach3_sumo.policy.actor import Actor
from mach3_sumo.policy.learned import ActorHLL, Shield, with_fallbacks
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


def _shielded_decisions(shield: Shield):
    """12 AVs on the intersection for 300 steps, driven by a small untrained actor behind `shield`: at every
    decision yield's holds, the AVs' times to the next junction [s], yield's, the shielded and the plain actor's
    macro-actions."""
    torch.manual_seed(0)
    actor = Actor(32)
    plain, shielded = ActorHLL(actor), ActorHLL(actor, shield)
    env = Mach3ArrayEnv(Config(sim=SimConfig(net="intersection", agents=12, horizon=300)))
    try:
        decision = env.reset(0)
        while not decision.done and env.sim.step_count < 300:
            slots = np.flatnonzero(decision.mask)
            world = env.sim.view(slots)
            observation, previous = decision.observation[slots], decision.previous_macro_action[slots]
            holds, ruled = YieldHLL().decide(world)
            time = YieldHLL.time_to_junction(world, slots)[0]
            chosen = shielded.macro_actions(observation, previous, world)
            yield holds, time, ruled, chosen, plain.macro_actions(observation, previous, world)
            _, decision = hll_step(env, shielded, decision)
    finally:
        env.close()


def test_the_shield_takes_yields_macro_actions_where_it_holds_an_av_back():
    """Yield's rows where it holds the AV back (queueing, giving way), the actor's own elsewhere, inside a
    junction area too; all three happen."""
    held = free = free_inside = 0
    for holds, time, ruled, chosen, plain in _shielded_decisions(Shield()):
        inside = time == 0
        np.testing.assert_array_equal(chosen[holds], ruled[holds])
        np.testing.assert_array_equal(chosen[~holds], plain[~holds])
        held, free, free_inside = held + holds.sum(), free + (~holds).sum(), free_inside + (~holds & inside).sum()
    assert held > 0 and free > 0 and free_inside > 0


def test_the_approach_shield_also_drives_every_av_near_or_inside_a_junction():
    """`shield_approach` 2 s: yield's rows where it holds an AV back or the AV is at most 2 s from the next
    junction's entry or inside one, the actor's elsewhere; AVs near that yield lets go happen."""
    taken = free = near_free = 0
    for holds, time, ruled, chosen, plain in _shielded_decisions(Shield(approach=2.0)):
        over = holds | (time <= 2.0)
        np.testing.assert_array_equal(chosen[over], ruled[over])
        np.testing.assert_array_equal(chosen[~over], plain[~over])
        taken, free, near_free = taken + over.sum(), free + (~over).sum(), near_free + (over & ~holds).sum()
    assert taken > 0 and free > 0 and near_free > 0


def test_a_shield_needs_the_yield_guide():
    with pytest.raises(ConfigError, match='learner.shield needs learner.guide = "yield"'):
        LearnerConfig(shield=True, guide="cruise").validate()
    assert LearnerConfig(shield=True, guide="yield").validate().shield
    with pytest.raises(ConfigError, match="learner.shield_approach must be a number and needs learner.shield"):
        LearnerConfig(shield_approach=3.0, guide="yield").validate()


def test_a_shield_is_read_from_a_recipes_learner_table():
    """`Shield.of`: none without `shield`; `shield_approach` negative or missing (an older checkpoint) is
    none."""
    assert Shield.of({"shield": False, "shield_approach": 3.0}) is None
    assert Shield.of({}) is None
    assert Shield.of({"shield": True}).approach is None
    assert Shield.of({"shield": True, "shield_approach": -1.0}).approach is None
    assert Shield.of({"shield": True, "shield_approach": 0.0}).approach == 0.0
