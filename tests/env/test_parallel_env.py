"""The PettingZoo environment: API and seed tests on both networks, end-to-end mode, rewards, state."""

from __future__ import annotations

import numpy as np
import pytest
from pettingzoo.test import parallel_api_test, parallel_seed_test

from mach3_sumo.config import SimConfig
from mach3_sumo.env.observation import OBSERVATION_SIZE
from mach3_sumo.env.parallel import TERMINAL_REWARD, Mach3ParallelEnv


@pytest.mark.parametrize("net", ["roundabout", "intersection"])
def test_parallel_api(net):
    env = Mach3ParallelEnv(SimConfig(net=net, horizon=240, agents=12))
    try:
        parallel_api_test(env, num_cycles=100)
    finally:
        env.close()


@pytest.mark.parametrize("net", ["roundabout", "intersection"])
def test_parallel_seed(net):
    # two environments at once: libsumo allows one simulation per process, so these use TraCI
    parallel_seed_test(lambda: Mach3ParallelEnv(SimConfig(net=net, horizon=120, agents=8, backend="traci")),
                       num_cycles=20)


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


def test_episode_rewards_outcomes_and_state():
    env = Mach3ParallelEnv(SimConfig(net="roundabout", horizon=600, agents=10))
    try:
        obs, infos = env.reset(seed=3)
        assert len(env.agents) == 10 and all(o.shape == (OBSERVATION_SIZE,) for o in obs.values())
        state = env.state()
        assert state.shape == (10, 10) and state[:, 9].sum() == 10
        seen, returns, ended = set(env.agents), {}, {}
        while env.agents:
            actions = {a: np.array([0.5, min(1.0, obs[a][3] + 0.35)]) for a in env.agents}
            obs, rewards, terminations, truncations, infos = env.step(actions)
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
        assert successes and all(returns[a] > TERMINAL_REWARD["success"] for a in successes)
        assert len(seen) > 10  # re-inserted AVs joined as new agents
    finally:
        env.close()
