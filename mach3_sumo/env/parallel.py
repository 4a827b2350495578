"""PettingZoo ParallelEnv over the co-simulation: one step is one planning interval (D = 4 primitive steps).

Agents are AV ids (`av0`, `av1`, ...). An AV that SUMO inserts during an interval is driven by a default
macro-action (keep the lane, hold the speed) until the interval ends, then joins `agents` with its first
observation. An AV that ends (success, collision, off-road, no valid trajectory) is terminated, one that
times out or is still driving at the horizon is truncated; it receives its observation at that moment.

Rewards (paper §3.1), summed over the primitive steps of the interval:
    r^I = 0.2 (s_t - s_{t-1}) + 0.2 |v_t| / v_max - 0.2 |d_t - d_{t-1}| + r^t,
    r^t = +10 success, -10 off-road, no valid trajectory or collision, 0 otherwise;
and infos[agent]["global_reward"] = R^G, the interval sum of the mean r^I over the AVs active in each step.
infos also carry "outcome" (once an AV ends) and "slot". `state()` is the joint state (N slots x 10:
the 9-dim state of `observation.joint_state` and an active flag).

End to end (`end_to_end=True`): no HLL/MLL/LLL; an action (steering / max_steer, throttle chi) in
[-1, 1]^2 is applied for one primitive step, which is one env step; observations, rewards and
terminations are the same.
"""

from __future__ import annotations

import functools

import numpy as np
from gymnasium import spaces
from pettingzoo import ParallelEnv

from ..config import SimConfig
from ..cosim import CoSimulation
from ..stack import DECISION_INTERVAL, HierarchicalDriver
from .observation import OBSERVATION_SIZE, Observer, joint_state

DRIVE_WEIGHT = SPEED_WEIGHT = LATERAL_WEIGHT = 0.2
"""c1, c2, c3 of the individual reward."""
TERMINAL_REWARD = {"success": 10.0, "offroad": -10.0, "no_trajectory": -10.0, "collision": -10.0, "timeout": 0.0}
TERMINATED = {"success", "offroad", "no_trajectory", "collision"}
"""Outcomes that terminate an agent; a timeout truncates it."""


class _DefaultHLL:
    """Keep the lane and hold the speed: the macro-action of AVs that have not acted yet."""

    name = "default"

    def macro_actions(self, sim, slots):
        u = np.column_stack([np.full(len(slots), 0.5), sim.speed[slots] / sim.vehicle.max_speed])
        return np.clip(u, 0.0, 1.0)


class Mach3ParallelEnv(ParallelEnv):
    """MACH3 on SUMO as a PettingZoo parallel environment.

    Args:
        config: the scenario (network, agents, horizon, background, backend).
        end_to_end: steering and throttle every primitive step instead of macro-actions every D steps.
    """

    metadata = {"name": "mach3_sumo_v0", "render_modes": [], "is_parallelizable": True}

    def __init__(self, config: SimConfig = SimConfig(), end_to_end: bool = False):
        self.config = config
        self.end_to_end = end_to_end
        self.sim = CoSimulation(config)
        self.driver = HierarchicalDriver(_DefaultHLL())
        self.observer = Observer(self.sim)
        self.substeps = 1 if end_to_end else DECISION_INTERVAL
        n = self.sim.n_agents
        # Every AV id an episode can hand out: at most one per slot per primitive step, plus the first N.
        self.possible_agents = [f"av{k}" for k in range(n * (config.horizon + 1))]
        self.agents: list[str] = []
        self._last_action = np.zeros((n, 2))
        self._action_space = spaces.Box(-1.0 if end_to_end else 0.0, 1.0, (2,), np.float32)
        self._observation_space = spaces.Box(-np.inf, np.inf, (OBSERVATION_SIZE,), np.float32)
        self.state_space = spaces.Box(-np.inf, np.inf, (n, 10), np.float32)

    @functools.lru_cache(maxsize=None)
    def observation_space(self, agent: str) -> spaces.Space:
        return self._observation_space

    @functools.lru_cache(maxsize=None)
    def action_space(self, agent: str) -> spaces.Space:
        return self._action_space

    def reset(self, seed: int | None = None, options: dict | None = None):
        self.sim.reset(0 if seed is None else seed)
        self._last_action[:] = 0.0
        self.driver.due(self.sim)  # note the AVs present: the agents' first actions plan for them
        self.agents = [str(self.sim.vehicle_id[k]) for k in np.flatnonzero(self.sim.active)]
        observations = self._observe(self._slots(self.agents))
        return observations, {agent: {"slot": self._slot(agent)} for agent in self.agents}

    def step(self, actions: dict):
        sim = self.sim
        slots = self._slots(self.agents)
        rewards = dict.fromkeys(self.agents, 0.0)
        outcomes, final_obs = {}, {}
        if len(slots):
            # an agent left out of `actions` keeps its lane and speed (end to end: coasts straight)
            default = _DefaultHLL().macro_actions(sim, slots) if not self.end_to_end else np.zeros((len(slots), 2))
            u = np.array([actions.get(a, default[i]) for i, a in enumerate(self.agents)],
                         dtype=np.float64).reshape(len(slots), 2)
            self._last_action[slots] = u
            if not self.end_to_end:
                self.driver.decide(sim, slots, np.clip(u, 0.0, 1.0))
                for agent, k in zip(self.agents, slots.tolist()):
                    if sim.vehicle_id[k] != agent:  # no valid trajectory: observe before the slot is parked
                        final_obs[agent] = self.observer(np.array([k]), self._last_action[[k]])[0]
        global_reward = 0.0
        for _ in range(self.substeps):
            if sim.done:
                break
            drove = np.flatnonzero(sim.active)
            names = sim.vehicle_id[drove].tolist()
            prev_s, prev_d = sim.s.copy(), sim.d.copy()
            controls = self._end_to_end_controls() if self.end_to_end else self.driver.act(sim)
            ended = {r.vehicle_id: r.outcome for r in sim.step(*controls)}
            step = (DRIVE_WEIGHT * (sim.s - prev_s) + SPEED_WEIGHT * np.abs(sim.speed) / sim.vehicle.max_speed
                    - LATERAL_WEIGHT * np.abs(sim.d - prev_d))
            per_av = step[drove] + np.array([TERMINAL_REWARD.get(ended.get(v, ""), 0.0) for v in names])
            global_reward += float(per_av.mean()) if len(drove) else 0.0
            for vid, r in zip(names, per_av.tolist()):
                if vid in rewards:
                    rewards[vid] += r
            for vid, outcome in ended.items():
                if vid in rewards:  # an agent: its observation now, before the slot is reused
                    outcomes[vid] = outcome
                    if vid not in final_obs:
                        k = sim.finished_slots[vid]
                        final_obs[vid] = self.observer(np.array([k]), self._last_action[[k]])[0]
        continuing = [a for a in self.agents if a not in outcomes]
        new_agents = sorted((str(v) for v in sim.vehicle_id[sim.active] if str(v) not in rewards),
                            key=lambda a: int(a[2:]))
        fresh = self._slots(new_agents)  # their "last action" is the default, not the slot's last occupant's
        self._last_action[fresh] = (np.zeros((len(fresh), 2)) if self.end_to_end
                                    else _DefaultHLL().macro_actions(sim, fresh))
        observations = {**self._observe(self._slots(continuing + new_agents)), **final_obs}
        everyone = self.agents + new_agents
        rewards.update(dict.fromkeys(new_agents, 0.0))
        terminations = {a: outcomes.get(a) in TERMINATED for a in everyone}
        truncations = {a: outcomes.get(a) == "timeout" for a in everyone}
        infos = {a: {"global_reward": global_reward, "slot": self._slot(a)} for a in everyone}
        for agent, outcome in outcomes.items():
            infos[agent]["outcome"] = outcome
        self.agents = continuing + new_agents
        return observations, rewards, terminations, truncations, infos

    def state(self) -> np.ndarray:
        return joint_state(self.sim)

    def close(self) -> None:
        self.sim.close()

    # -- helpers -----------------------------------------------------------------------------------------
    def _slot(self, agent: str) -> int:
        k = self.sim.slot_of(agent)
        return -1 if k is None else k

    def _slots(self, agents) -> np.ndarray:
        return np.array([self.sim.slot_of(a) for a in agents], dtype=np.int64)

    def _observe(self, slots: np.ndarray) -> dict:
        obs = self.observer(slots, self._last_action[slots])
        return dict(zip((str(v) for v in self.sim.vehicle_id[slots]), obs))

    def _end_to_end_controls(self) -> tuple[np.ndarray, np.ndarray]:
        v = self.sim.vehicle
        action = np.clip(self._last_action, -1.0, 1.0)
        steer = action[:, 0] * v.max_steer
        accel = np.where(action[:, 1] >= 0, action[:, 1] * v.max_accel, action[:, 1] * v.max_decel)
        return steer, accel
