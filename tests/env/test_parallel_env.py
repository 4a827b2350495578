"""The PettingZoo environment: API and seed tests (per-AV and fixed-slot agents, end to end), the same
numbers as the array interface, SuperSuit's vector wrappers on the slot mode, bad actions."""

from __future__ import annotations

import numpy as np
import pytest
from pettingzoo.test import parallel_api_test, parallel_seed_test

from mach3_sumo.config import Config, SimConfig
from mach3_sumo.env.arrays import Mach3ArrayEnv
from mach3_sumo.env.observation import OBSERVATION_SIZE
from mach3_sumo.env.parallel import Mach3ParallelEnv


@pytest.mark.parametrize("net", ["roundabout", "intersection"])
@pytest.mark.parametrize("agent_ids", ["av", "slot"])
def test_parallel_api(net, agent_ids):
    env = Mach3ParallelEnv(SimConfig(net=net, horizon=240, agents=12), agent_ids=agent_ids)
    try:
        parallel_api_test(env, num_cycles=100)
    finally:
        env.close()


@pytest.mark.parametrize("net", ["roundabout", "intersection"])
def test_parallel_seed(net):
    # two environments at once: libsumo allows one simulation per process, so these use TraCI
    parallel_seed_test(
        lambda: Mach3ParallelEnv(SimConfig(net=net, horizon=120, agents=8, backend="traci")), num_cycles=20
    )


def test_end_to_end_mode_passes_the_api_test():
    env = Mach3ParallelEnv(SimConfig(net="intersection", horizon=150, agents=6), end_to_end=True)
    try:
        assert env.action_space("av0").low.tolist() == [-1.0, -1.0]
        parallel_api_test(env, num_cycles=200)
    finally:
        env.close()


def test_a_second_libsumo_simulation_in_one_process_is_refused():
    from mach3_sumo.sim.bridge import BridgeError

    first = Mach3ParallelEnv(SimConfig(net="intersection", horizon=50, agents=2))
    first.reset(seed=0)
    second = Mach3ParallelEnv(SimConfig(net="intersection", horizon=50, agents=2))
    try:
        with pytest.raises(BridgeError, match="one simulation per process"):
            second.reset(seed=0)
    finally:
        first.close()
        second.close()


def speed_up(observation: np.ndarray) -> np.ndarray:
    """Keep the lane, ask for 35 % of v_max more than now (a feasible ramp)."""
    return np.array([0.5, min(1.0, float(observation[3]) + 0.35)])


def test_episode_rewards_outcomes_and_state():
    env = Mach3ParallelEnv(SimConfig(net="roundabout", horizon=600, agents=10))
    try:
        obs, infos = env.reset(seed=3)
        assert len(env.agents) == 10 and all(o.shape == (OBSERVATION_SIZE,) for o in obs.values())
        state = env.state()
        assert state.shape == (10, 10) and state[:, 9].sum() == 10
        seen, returns, ended = set(env.agents), {}, {}
        while env.agents:
            obs, rewards, terminations, truncations, infos = env.step({a: speed_up(obs[a]) for a in env.agents})
            for agent, reward in rewards.items():
                returns[agent] = returns.get(agent, 0.0) + reward
            for agent, info in infos.items():
                assert "global_reward" in info
                if "outcome" in info:
                    ended[agent] = info["outcome"]
                    assert terminations[agent] != truncations[agent]
                    assert truncations[agent] == (info["outcome"] == "timeout")
            seen |= set(env.agents)
            assert all(np.all(np.isfinite(o)) for o in obs.values())
        assert set(ended) == seen  # every agent ends exactly once
        successes = [a for a, o in ended.items() if o == "success"]
        assert successes and all(returns[a] > 10.0 for a in successes)
        assert len(seen) > 10  # re-inserted AVs joined as new agents
    finally:
        env.close()


def test_pettingzoo_and_the_array_interface_give_the_same_numbers():
    config = Config(sim=SimConfig(net="intersection", horizon=160, agents=6))
    arrays = Mach3ArrayEnv(config)
    try:
        decision = arrays.reset(seed=5)
        expected = []
        while not decision.done:
            u = np.zeros((6, 2))
            for k in decision.mask.nonzero()[0]:
                u[k] = speed_up(decision.observation[k])
            interval, decision = arrays.step(u)
            expected.append(
                {
                    str(interval.vehicle[k]): (
                        interval.reward[k],
                        interval.global_reward[k],
                        interval.final_observation[k],
                    )
                    for k in interval.acted.nonzero()[0]
                }
            )
    finally:
        arrays.close()
    env = Mach3ParallelEnv(config)
    try:
        obs, _ = env.reset(seed=5)
        for want in expected:
            acting = list(env.agents)
            obs, rewards, _, _, infos = env.step({a: speed_up(obs[a]) for a in acting})
            assert set(acting) == set(want)
            for agent in acting:
                reward, global_reward, final = want[agent]
                assert rewards[agent] == reward and infos[agent]["global_reward"] == global_reward
                np.testing.assert_array_equal(obs[agent], final)
        assert not env.agents
    finally:
        env.close()


def test_a_nan_action_names_the_agent():
    env = Mach3ParallelEnv(SimConfig(net="intersection", horizon=40, agents=3))
    try:
        env.reset(seed=0)
        actions = {a: np.array([0.5, 0.5]) for a in env.agents}
        actions[env.agents[1]] = np.array([np.nan, 0.5])
        with pytest.raises(ValueError, match=env.agents[1]):
            env.step(actions)
    finally:
        env.close()


def test_slot_mode_carries_each_avs_end_in_the_info():
    env = Mach3ParallelEnv(SimConfig(net="intersection", horizon=300, agents=4), agent_ids="slot")
    try:
        obs, infos = env.reset(seed=1)
        assert env.agents == ["slot0", "slot1", "slot2", "slot3"]
        ended, empty_seen = [], False
        while env.agents:
            obs, rewards, terminations, truncations, infos = env.step({a: speed_up(obs[a]) for a in env.agents})
            assert set(obs) == {"slot0", "slot1", "slot2", "slot3"}
            for agent, info in infos.items():
                if info["av_ended"]:
                    ended.append(info["outcome"])
                    assert info["final_observation"].shape == (OBSERVATION_SIZE,)
                    assert info["av_terminated"] != info["av_truncated"]
                if info["empty"]:
                    empty_seen = True
                    assert not obs[agent].any()
        assert all(terminations.values())  # the episode drained: every slot ends together
        assert "success" in ended and len(ended) > 4 and empty_seen
    finally:
        env.close()


def test_slot_mode_through_supersuits_vector_wrapper():
    """SuperSuit's vector env (the CleanRL PPO route) runs the slot mode to the end of an episode; the
    last AVs' `av_ended` survives the automatic reset that SuperSuit merges into the last step's infos."""
    supersuit = pytest.importorskip("supersuit")
    env = Mach3ParallelEnv(
        SimConfig(net="intersection", horizon=40, agents=4, max_episode_steps=1500), agent_ids="slot"
    )
    vec = supersuit.concat_vec_envs_v1(
        supersuit.pettingzoo_env_to_vec_env_v1(env), 1, num_cpus=0, base_class="gymnasium"
    )
    try:
        obs, infos = vec.reset(seed=0)
        assert obs.shape == (4, OBSERVATION_SIZE)
        av_ends = 0
        for _ in range(400):
            obs, rewards, terminations, truncations, infos = vec.step(np.tile([0.5, 0.6], (4, 1)).astype(np.float32))
            assert obs.shape == (4, OBSERVATION_SIZE) and rewards.shape == (4,)
            av_ends += sum(bool(info.get("av_ended")) for info in infos)
            if np.all(terminations | truncations):
                break
        assert np.all(terminations)  # drained
        assert any(info.get("av_ended") for info in infos)  # the last AV's end, in the step it happened
        assert av_ends >= 4
        assert all(not info["empty"] for info in infos)  # the automatic reset's new episode has its AVs
    finally:
        vec.close()
