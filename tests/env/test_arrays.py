"""The array interface on real SUMO: the shared decision clock, WR inside the reward, truncation targets,
bad actions, and the scripted HLLs' read-only world."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from mach3_sumo.config import Config, PlannerConfig, SimConfig
from mach3_sumo.env.arrays import Mach3ArrayEnv
from mach3_sumo.env.observation import LIDAR
from mach3_sumo.env.reward import OUTCOME_CODES
from mach3_sumo.episodes import run_hll_episode
from mach3_sumo.policy.scripted import CruiseHLL

KEEP_LANE_STAND_STILL = (0.5, 0.0)


def off_the_road(env) -> np.ndarray:
    """Per slot, a macro-action for a lane that does not exist: right of the rightmost entry lane, or left
    of the leftmost into oncoming traffic (no valid trajectory)."""
    entry_lane = [env.sim.network.routes[r].entry_lane for r in env.sim.route]
    return np.array([[0.0 if lane == 0 else 1.0, 0.5] for lane in entry_lane])


def make_env(net="intersection", interaction="predicted", **sim):
    return Mach3ArrayEnv(Config(sim=SimConfig(net=net, **sim), planner=PlannerConfig(interaction=interaction)))


def test_no_valid_trajectory_gets_its_penalty_and_counts_in_the_global_mean():
    """Hand-built WR: slot 0 asks for a lane that does not exist (right of the rightmost lane, or left of
    the leftmost into oncoming traffic); slot 1 stands still. Worked by hand: R^I = -10 for the WR AV; the
    standing AV earns 0; in the interval's first step the mean over both is -5, later steps hold only the
    standing AV (0): R^G = -5 for both. The paper's MLL (seeing the others, an AV without a plan brakes)."""
    env = make_env(agents=2, horizon=200, interaction="off")
    try:
        decision = env.reset(seed=1)
        assert decision.mask.all()
        u = np.array([off_the_road(env)[0], KEEP_LANE_STAND_STILL])
        interval, _ = env.step(u)
        assert interval.outcome[0] == OUTCOME_CODES["no_trajectory"] and interval.terminated[0]
        assert interval.steps[0] == 0 and interval.reward[0] == pytest.approx(-10.0)
        assert interval.outcome[1] == 0 and interval.steps[1] == 4
        assert interval.reward[1] == pytest.approx(0.0, abs=1e-3)  # SUMO's insertion pose settles by microns
        np.testing.assert_allclose(interval.global_reward, [-5.0, -5.0], atol=1e-3)
        assert [r.outcome for r in interval.records] == ["no_trajectory"]
        # its final observation and state are its pose at the decision, not the parked slot
        assert np.abs(interval.final_state[0, :2]).max() < 1e4 and interval.final_observation[0].any()
    finally:
        env.close()


def test_every_hll_decision_is_on_the_shared_clock_and_newcomers_decide_at_entry():
    calls = []

    class Recording(CruiseHLL):
        def macro_actions(self, observation, previous, world):
            calls.append((world.step_count, set(world.slots.tolist())))
            return super().macro_actions(observation, previous, world)

    env = make_env(agents=8, horizon=300)
    try:
        records = run_hll_episode(env, Recording(), seed=2)
    finally:
        env.close()
    assert all(step % 4 == 0 for step, _ in calls)
    decided_at = {step for step, _ in calls}
    entered = [r for r in records if r.outcome != "no_trajectory" or r.steps]
    assert len(records) > 8
    assert all(r.entry_step in decided_at for r in entered)  # the first decision is at the entry step


def test_truncation_keeps_the_final_joint_state_and_macro_actions():
    """A training cut: every AV still driving is truncated, and the interval still carries its final
    observation, joint state and macro-action (the next decision's joint state is empty)."""
    env = make_env(agents=6, horizon=40, drain=False)
    try:
        decision = env.reset(seed=0)
        while True:
            slots = decision.mask.nonzero()[0]
            u = np.zeros((6, 2))
            u[slots] = CruiseHLL().macro_actions(None, None, env.sim.view(slots))[:, 0]
            interval, decision = env.step(u)
            if decision.done:
                break
        cut = interval.outcome == OUTCOME_CODES["cut"]
        assert cut.any() and (interval.truncated == cut | (interval.outcome == OUTCOME_CODES["timeout"])).all()
        assert not interval.terminated[cut].any()
        assert not decision.state.any() and not decision.mask.any()
        assert np.all(np.abs(interval.final_state[cut, 3:5]).sum(axis=1) > 0)  # moving: velocities
        assert np.all(interval.macro_action[cut, 1] > 0)
        assert np.all(np.abs(interval.final_observation[cut]).sum(axis=1) > 0)
        # the LiDAR of a final observation still sees the AVs that were cut in the same step
        sees_someone = (interval.final_observation[cut][:, LIDAR] < 1.0).any(axis=1)
        assert sees_someone.mean() > 0.5
    finally:
        env.close()


def test_nan_actions_are_refused_and_out_of_range_ones_clipped():
    env = make_env(agents=3, horizon=100)
    try:
        env.reset(seed=4)
        bad = np.full((3, 2), 0.5)
        bad[2, 1] = np.nan
        with pytest.raises(ValueError, match="slot 2"):
            env.step(bad)
        clipped, _ = env.step(np.array([[0.5, 7.0], [0.5, -3.0], [0.5, 0.4]]))
        env.reset(seed=4)
        inside, _ = env.step(np.array([[0.5, 1.0], [0.5, 0.0], [0.5, 0.4]]))
        np.testing.assert_array_equal(clipped.reward, inside.reward)
        np.testing.assert_array_equal(clipped.macro_action, inside.macro_action)
    finally:
        env.close()


def test_reset_without_a_seed_draws_one_from_the_seeded_generator():
    env = make_env(agents=2, horizon=20)
    try:
        env.reset(seed=7)
        assert env.episode_seed == 7
        drawn = [env.reset().observation.copy() for _ in range(2)]
        seeds = []
        env.reset(seed=7)
        for _ in range(2):
            env.reset()
            seeds.append(env.episode_seed)
        assert len(set(seeds)) == 2 and 0 not in seeds  # not "None means 0"
        env.reset(seed=7)
        again = [env.reset().observation for _ in range(2)]
        np.testing.assert_array_equal(drawn[0], again[0])
        with pytest.raises(ValueError, match="seed"):
            env.reset(seed=-1)
    finally:
        env.close()


def test_the_world_view_of_an_hll_is_read_only():
    env = make_env(agents=2, horizon=20)
    try:
        decision = env.reset(seed=0)
        world = env.sim.view(decision.mask.nonzero()[0])
        with pytest.raises(ValueError):
            world.speed[0] = 99.0
        with pytest.raises(ValueError):
            world.x[:] = 0.0
        assert world.speed.shape == (2,) and world.network is env.sim.network
    finally:
        env.close()


def test_planner_and_reward_settings_reach_the_env():
    config = Config(sim=SimConfig(net="intersection", agents=2, horizon=40), planner=PlannerConfig(interaction="off"))
    env = Mach3ArrayEnv(dataclasses.replace(config, reward=dataclasses.replace(config.reward, no_trajectory=-3.0)))
    try:
        env.reset(seed=1)
        u = off_the_road(env)
        interval, decision = env.step(u)
        np.testing.assert_allclose(interval.reward, [-3.0, -3.0])
    finally:
        env.close()
