"""PettingZoo ParallelEnv over the array interface (`env.arrays`): one step is one planning interval.

Two ways to name agents:

* `agent_ids="av"` (default): agents are AV ids (`av0`, `av1`, ...). An AV joins `agents` at the decision
  step it enters (with its first observation, reward 0) and leaves when it ends: terminated by success,
  collision, off-road or no valid trajectory, truncated by a timeout or an episode cut; it receives its
  final observation then.
* `agent_ids="slot"`: N agents `slot0 .. slot{N-1}` that live for the whole episode, as SuperSuit's vector
  wrappers and padding-free learners need. A slot holds one AV at a time. When the slot's AV ends, the
  slot's reward is that AV's last reward and its info carries `av_ended=True`, the AV's `outcome`,
  `av_terminated` / `av_truncated` and `final_observation`; the slot carries on with the next AV (its
  observation is the new AV's) or stays empty (zero observation, `empty=True`, actions ignored) until one
  enters. PettingZoo removes terminated agents, so an AV boundary travels only in the info: a learner must
  treat `av_ended` as the end of an episode for that slot, never bootstrapping across two AVs. All slots end
  together when the episode does (terminated when it drained, truncated when it was cut or capped).

Rewards (paper §3.1, `env.reward`): the individual reward summed over the interval; infos carry the global
reward R^G as "global_reward", and "slot". `state()` is the joint state (N slots x 10: the 9-dim state
of `observation.agent_states` and an active flag).

Actions outside the action space are clipped to it (Gaussian policies produce them routinely); a NaN or
infinite action raises ValueError naming the agent. `reset(seed)` seeds the env's generator once;
`reset()` then draws each episode's seed from it.
"""

from __future__ import annotations

import functools

import numpy as np
from gymnasium import spaces
from pettingzoo import ParallelEnv

from ..config import Config, SimConfig
from .arrays import Decision, Interval, Mach3ArrayEnv
from .observation import OBSERVATION_SIZE, STATE_SIZE
from .reward import OUTCOME_NAMES


class Mach3ParallelEnv(ParallelEnv):
    """MACH3 on SUMO as a PettingZoo parallel environment.

    Args:
        config: the run (a SimConfig alone takes the default planner, tracker and reward).
        end_to_end: steering and throttle every primitive step instead of macro-actions every D steps.
        agent_ids: `av` (one agent per AV) or `slot` (N agents that live for the whole episode).
    """

    metadata = {"name": "mach3_sumo_v0", "render_modes": [], "is_parallelizable": True}
    render_mode = None

    def __init__(self, config: Config | SimConfig = Config(), end_to_end: bool = False, agent_ids: str = "av"):
        if agent_ids not in ("av", "slot"):
            raise ValueError(f"agent_ids must be 'av' or 'slot', not {agent_ids!r}")
        if isinstance(config, SimConfig):
            config = Config(sim=config)
        self._arguments = (config, end_to_end, agent_ids)
        self.core = Mach3ArrayEnv(config, end_to_end=end_to_end)
        self.config = self.core.config
        self.end_to_end = end_to_end
        self.slot_mode = agent_ids == "slot"
        self.sim = self.core.sim
        n = self.core.n_slots
        sim_config = self.config.sim
        if self.slot_mode:
            self.possible_agents = [f"slot{k}" for k in range(n)]
        else:
            # at most one new AV per slot per decision step of the insertion horizon, plus the first N
            entries = -(-sim_config.horizon // sim_config.decision_interval)
            self.possible_agents = [f"av{k}" for k in range(n * (entries + 1))]
        self.agents: list[str] = []
        self._slot: dict[str, int] = {}
        self._action_space = spaces.Box(self.core.action_low, 1.0, (2,), np.float32)
        self._observation_space = spaces.Box(-np.inf, np.inf, (OBSERVATION_SIZE,), np.float32)
        self.state_space = spaces.Box(-np.inf, np.inf, (n, STATE_SIZE + 1), np.float32)

    def __reduce__(self):
        # A copy (SuperSuit's vector wrappers pickle the env they wrap) is a fresh env of the same arguments:
        # a running SUMO cannot travel, and libsumo runs one simulation per process anyway.
        return type(self), self._arguments

    @functools.lru_cache(maxsize=None)
    def observation_space(self, agent: str) -> spaces.Space:
        return self._observation_space

    @functools.lru_cache(maxsize=None)
    def action_space(self, agent: str) -> spaces.Space:
        return self._action_space

    def reset(self, seed: int | None = None, options: dict | None = None):
        decision = self.core.reset(seed)
        if self.slot_mode:
            self.agents = list(self.possible_agents)
            self._slot = {agent: k for k, agent in enumerate(self.agents)}
            return (
                {a: decision.observation[k] for a, k in self._slot.items()},
                {a: self._slot_info(decision, k) for a, k in self._slot.items()},
            )
        self._slot = self._av_slots(decision)
        self.agents = list(self._slot)
        return (
            {a: decision.observation[k] for a, k in self._slot.items()},
            {a: {"slot": k} for a, k in self._slot.items()},
        )

    def step(self, actions: dict):
        u = np.zeros((self.core.n_slots, 2))
        decision = self.core.decision
        for agent in self.agents:
            k = self._slot[agent]
            if not decision.mask[k]:
                continue  # an empty slot: nothing to act for
            if agent not in actions:
                raise ValueError(f"no action for agent {agent}")
            action = np.asarray(actions[agent], dtype=np.float64).reshape(-1)
            if action.shape != (2,) or not np.isfinite(action).all():
                raise ValueError(f"action of agent {agent} must be 2 finite numbers, not {action.tolist()}")
            u[k] = action
        interval, decision = self.core.step(u)
        return self._slot_step(interval, decision) if self.slot_mode else self._av_step(interval, decision)

    def state(self) -> np.ndarray:
        decision = self.core.decision
        return np.concatenate([decision.state, decision.mask[:, None].astype(np.float32)], axis=1)

    def close(self) -> None:
        self.core.close()

    # -- agents named by AV -------------------------------------------------------------------------------
    @staticmethod
    def _av_slots(decision: Decision) -> dict[str, int]:
        slots = np.flatnonzero(decision.mask)
        order = sorted(slots.tolist(), key=lambda k: int(decision.vehicle[k][2:]))
        return {str(decision.vehicle[k]): k for k in order}

    def _av_step(self, interval: Interval, decision: Decision):
        observations, rewards, terminations, truncations, infos = {}, {}, {}, {}, {}
        continuing = []
        for agent in self.agents:
            k = self._slot[agent]
            observations[agent] = interval.final_observation[k]
            rewards[agent] = float(interval.reward[k])
            terminations[agent] = bool(interval.terminated[k])
            truncations[agent] = bool(interval.truncated[k])
            infos[agent] = {"global_reward": float(interval.global_reward[k]), "slot": k}
            if interval.outcome[k]:
                infos[agent]["outcome"] = OUTCOME_NAMES[int(interval.outcome[k])]
            else:
                continuing.append(agent)
        slots = self._av_slots(decision)
        for agent, k in slots.items():
            if agent not in self._slot:  # a newcomer
                observations[agent] = decision.observation[k]
                rewards[agent] = 0.0
                terminations[agent] = truncations[agent] = False
                infos[agent] = {"global_reward": 0.0, "slot": k}
        self.agents = continuing + [a for a in slots if a not in self._slot]
        self._slot = slots
        return observations, rewards, terminations, truncations, infos

    # -- agents named by slot -----------------------------------------------------------------------------
    @staticmethod
    def _slot_info(decision: Decision, k: int) -> dict:
        # no `av_ended` here: SuperSuit merges the reset infos of its automatic reset over the last step's
        return {"av": str(decision.vehicle[k]), "empty": not bool(decision.mask[k])}

    def _slot_step(self, interval: Interval, decision: Decision):
        observations, rewards, terminations, truncations, infos = {}, {}, {}, {}, {}
        over = decision.done
        drained = over and self.config.sim.drain and self.sim.step_count < self.config.sim.episode_cap
        for agent, k in self._slot.items():
            observations[agent] = decision.observation[k]
            rewards[agent] = float(interval.reward[k])
            terminations[agent] = over and drained
            truncations[agent] = over and not drained
            info = {
                **self._slot_info(decision, k),
                "av_ended": False,
                "global_reward": float(interval.global_reward[k]),
            }
            if interval.outcome[k]:
                info.update(
                    av_ended=True,
                    ended_av=str(interval.vehicle[k]),
                    outcome=OUTCOME_NAMES[int(interval.outcome[k])],
                    av_terminated=bool(interval.terminated[k]),
                    av_truncated=bool(interval.truncated[k]),
                    final_observation=interval.final_observation[k],
                )
            infos[agent] = info
        if over:
            self.agents = []
        return observations, rewards, terminations, truncations, infos
