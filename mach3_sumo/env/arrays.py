"""The array interface: MACH3 on SUMO one planning interval at a time, slot-indexed arrays throughout.

This is the one implementation of the decision clock, the rewards and the observations; the PettingZoo
environment (`env.parallel`), `evaluate` and training all run on it, so a policy is evaluated under the
timing it was trained on.

Shared decision clock (a documented deviation from the paper's per-AV clock t_{i,k} = k D + t_i^s): every
AV decides at the same steps, the multiples of D, which the interval replay buffer and the global critic's
joint graph need. AVs enter only at those steps (`cosim`), so an AV decides at once when it enters and
every interval lasts D primitive steps, except the one in which an AV ends. There is no made-up default
action: each AV's first macro-action comes from the HLL.

Per interval, `step(u)` takes one macro-action per slot (rows outside the decision mask are ignored),
plans (an AV with no valid trajectory ends at once with WR and its -10), runs D primitive steps and
returns an `Interval` (what happened) and the next `Decision` (who decides next, and on what).
Macro-actions outside [0, 1]^2 are clipped to it (Gaussian exploration produces them routinely); NaN or
infinite ones raise ValueError naming the slot. End to end (`end_to_end=True`) an action is (steering /
max_steer, throttle) in [-1, 1]^2 for one primitive step, and an interval is one step.
"""

from __future__ import annotations

import dataclasses
from typing import NamedTuple

import numpy as np

from ..config import Config, ConfigError
from ..sim import simulation
from ..sim.records import VehicleRecord
from .driver import HierarchicalDriver
from .observation import OBSERVATION_SIZE, STATE_SIZE, Observer, agent_states
from .reward import OUTCOME_CODES, TERMINAL_OUTCOMES, global_step_reward, lane_progress, step_rewards

SEED_LIMIT = 2**31
"""SUMO's seeds are 0 <= seed < 2^31."""
VALIDATION_SEED_START = 900_000
"""SUMO seed of the first validation episode (training's periodic evaluation, which selects the checkpoint
that ships): 900,000 .. TRAIN_SEED_START - 1. Evaluation seeds are 0 .. 899,999: the three never meet."""
TRAIN_SEED_START = 1_000_000
"""SUMO seed of the first training episode."""
_TERMINAL_CODES = np.array([OUTCOME_CODES[name] for name in TERMINAL_OUTCOMES])
_TRUNCATION_CODES = np.array([OUTCOME_CODES[name] for name in ("timeout", "cut", "unfinished")])


class Decision(NamedTuple):
    """The AVs that decide now and what they decide on; N rows, one per slot (zeros outside `mask`)."""

    observation: np.ndarray
    """(N, 93) float32 local observations (`env.observation`)."""
    mask: np.ndarray
    """(N,) bool: slots whose AV decides now."""
    state: np.ndarray
    """(N, 9) float32 joint state S: each AV's state s (`observation.agent_states`)."""
    previous_macro_action: np.ndarray
    """(N, 2) each AV's last macro-action (a newcomer's: keep the lane and hold its speed)."""
    vehicle: np.ndarray
    """(N,) AV ids ('' outside the mask)."""
    done: bool
    """The episode is over: nobody decides any more."""


class Interval(NamedTuple):
    """What the planning interval after a decision brought; N rows, one per slot (zeros outside `acted`)."""

    acted: np.ndarray
    """(N,) bool: slots whose AV decided at the interval's start (the mask of that Decision)."""
    vehicle: np.ndarray
    """(N,) ids of the AVs that acted."""
    macro_action: np.ndarray
    """(N, 2) joint macro-actions U as applied (clipped; a scripted HLL's chosen alternative)."""
    reward: np.ndarray
    """(N,) R^I: each AV's individual reward summed over the steps of the interval it was active in."""
    global_reward: np.ndarray
    """(N,) R^G: the sum, over those steps, of the mean individual reward of the AVs active in each."""
    steps: np.ndarray
    """(N,) primitive steps each AV drove in the interval (0 for WR at the decision)."""
    outcome: np.ndarray
    """(N,) outcome code (`reward.OUTCOME_CODES`) of the AVs that ended, 0 for those driving on."""
    terminated: np.ndarray
    """(N,) bool: ended by success, collision, off-road or WR (no bootstrap)."""
    truncated: np.ndarray
    """(N,) bool: ended by a timeout or an episode cut (bootstrap from the final observation)."""
    final_observation: np.ndarray
    """(N, 93) each acting AV's observation at the end of the interval, or at its end if it ended."""
    final_state: np.ndarray
    """(N, 9) joint state at the end of the interval over the same AVs (those that ended at their final
    pose), with `macro_action` what the global critic's bootstrap target needs."""
    records: list[VehicleRecord]
    """KPI records of the AVs that ended."""


class Mach3ArrayEnv:
    """MACH3 on SUMO, one planning interval per `step`, slot-indexed arrays.

    Args:
        config: scenario, planner, tracker and reward.
        end_to_end: steering and throttle every primitive step instead of macro-actions every D steps.
        bridge, network: passed to the co-simulation (a recording bridge for benchmarks, a loaded network).
        sim: the co-simulation itself, made by the caller (`attach`: a SUMO someone else runs).
    """

    def __init__(self, config: Config = Config(), end_to_end: bool = False, bridge=None, network=None, sim=None):
        config.validate()
        sim_config = config.sim
        if end_to_end:
            sim_config = dataclasses.replace(sim_config, decision_interval=1)
        spare = config.planner.horizon_steps - config.tracker.horizon_steps
        if not end_to_end and sim_config.decision_interval > spare:
            raise ConfigError(
                f"[sim] decision_interval = {sim_config.decision_interval} steps is longer than a plan "
                f"can be tracked ({config.planner.horizon_steps} planned - "
                f"{config.tracker.horizon_steps} tracker steps)"
            )
        self._arguments = (config, end_to_end)
        self.config = dataclasses.replace(config, sim=sim_config)
        self.end_to_end = end_to_end
        self.sim = sim if sim is not None else simulation(sim_config, network=network, bridge=bridge)
        self.driver = HierarchicalDriver(self.sim, config.planner, config.tracker)
        self.observer = Observer(self.sim, config.planner.lane_width)
        self.n_slots = n = self.sim.n_agents
        self.action_low = -1.0 if end_to_end else 0.0
        self._previous = np.zeros((n, 2))
        self._seen = np.full(n, "", dtype=object)
        self._decision: Decision | None = None
        self._seeds: np.random.Generator | None = None
        self._closed = False
        self._carried: list[VehicleRecord] = []
        """Records of AVs that ended while the simulation ran on with nobody to decide; they go with the
        next interval."""
        self.episode_seed: int | None = None
        """Seed of the running episode."""

    def __reduce__(self):
        # A pickled env (for a worker process) is a fresh one of the same configuration.
        return type(self), self._arguments

    # -- episode ------------------------------------------------------------------------------------------
    def reset(self, seed: int | None = None, drain: bool | None = None) -> Decision:
        """Start an episode. A seed seeds the env's generator and is the episode's SUMO seed (so seed s is
        the episode `evaluate` runs with seed s); None draws the next seed from that generator (seeded from
        the OS when no seed was ever given). `drain` overrides the configuration's for this episode (a
        training run evaluates under the evaluation protocol in the same process)."""
        self._check_open()
        if seed is not None:
            if not 0 <= int(seed) < SEED_LIMIT:
                raise ConfigError(f"seed must be in 0 .. {SEED_LIMIT - 1} (SUMO's range), not {seed}")
            self._seeds = np.random.default_rng(int(seed))
            self.episode_seed = int(seed)
        else:
            if self._seeds is None:
                self._seeds = np.random.default_rng()
            self.episode_seed = int(self._seeds.integers(SEED_LIMIT))
        self.sim.reset(self.episode_seed, drain)
        self.driver.forget(np.arange(self.n_slots))
        self._seen[:] = ""
        self._carried = []
        self._decision = self._next_decision([])
        return self._decision

    @property
    def decision(self) -> Decision:
        """The pending decision (after `reset` or `step`)."""
        if self._decision is None:
            raise RuntimeError("call reset() first")
        return self._decision

    def step(self, u: np.ndarray) -> tuple[Interval, Decision]:
        """Run one planning interval.

        Args:
            u: (N, 2) macro-actions in [0, 1]^2, one row per slot (only the decision mask's rows are read);
                or (N, K, 2) alternatives tried in order until one has a valid trajectory (scripted HLLs);
                end to end, (N, 2) (steering, throttle) in [-1, 1]^2.
        """
        self._check_open()
        decision = self.decision
        if decision.done:
            raise RuntimeError("the episode is over: call reset()")
        sim, n = self.sim, self.n_slots
        acted = decision.mask.copy()
        slots = np.flatnonzero(acted)
        u = self._checked(u, slots, decision.vehicle)
        interval = _IntervalSums(n)
        macro_action = np.zeros((n, 2))
        records, self._carried = self._carried, []
        counted = acted.copy()  # AVs in N_t of the step now running
        code_now = np.zeros(n, dtype=np.int64)
        captured = np.zeros(n, dtype=bool)  # final observation and state taken
        if self.end_to_end:
            macro_action[slots] = u[slots]
        elif len(slots):
            failed = self.driver.decide(slots, u[slots])
            macro_action[slots] = self.driver.macro_action[slots]
            if len(failed):
                macro_action[failed] = u[failed, 0] if u.ndim == 3 else u[failed]
                # observed before the slot is parked: their last observation and state
                interval.final_observation[failed] = self.observer(failed, macro_action[failed])
                interval.final_state[failed] = agent_states(sim)[failed]
                captured[failed] = True
                sim.terminate(failed, "no_trajectory")
                code_now[failed] = OUTCOME_CODES["no_trajectory"]
        self._previous[slots] = macro_action[slots]
        for _ in range(sim.config.decision_interval):
            drove = sim.active.copy()
            prev_s, prev_d = sim.s.copy(), sim.d.copy()
            controls = self._end_to_end_controls(macro_action) if self.end_to_end else self.driver.act()
            ended = sim.step(*controls)
            records += ended
            for record in ended:
                k = sim.finished_slots[record.vehicle_id]
                # an AV that entered at this interval's last step and ended in that same step (a collision at
                # insertion) never acted: its record counts for the KPIs, it has no row here
                if counted[k] and record.vehicle_id == decision.vehicle[k]:
                    code_now[k] = OUTCOME_CODES[record.outcome]
            rewards = self._step_rewards(drove, prev_s, prev_d, code_now)
            interval.add(counted, drove, rewards)
            just_ended = np.flatnonzero(code_now)
            interval.outcome[just_ended] = code_now[just_ended]
            fresh = just_ended[~captured[just_ended]]  # the slot holds the final pose until the next step
            if len(fresh):  # every AV of the step stays visible to the LiDAR, also those that ended with it
                interval.final_observation[fresh] = self.observer(fresh, macro_action[fresh], drove | sim.active)
                interval.final_state[fresh] = agent_states(sim)[fresh]
            counted[just_ended] = False
            self.driver.forget(just_ended)
            code_now[:] = 0
            if sim.done:
                break
        continuing = np.flatnonzero(counted)
        self._decision = self._next_decision(continuing)
        records += self._carried  # AVs that ended while nobody could decide
        self._carried = []
        interval.final_observation[continuing] = self._decision.observation[continuing]
        interval.final_state[continuing] = self._decision.state[continuing]
        outcome = interval.outcome
        vehicle = np.where(acted, decision.vehicle, "")
        result = Interval(
            acted=acted,
            vehicle=vehicle,
            macro_action=macro_action.astype(np.float32),
            reward=interval.reward,
            global_reward=interval.global_reward,
            steps=interval.steps,
            outcome=outcome,
            terminated=np.isin(outcome, _TERMINAL_CODES),
            truncated=np.isin(outcome, _TRUNCATION_CODES),
            final_observation=interval.final_observation,
            final_state=interval.final_state,
            records=records,
        )
        return result, self._decision

    def close(self) -> None:
        """Stop SUMO (safe to call twice); the env cannot be used afterwards."""
        self.sim.close()
        self._closed = True

    # -- internals ----------------------------------------------------------------------------------------
    def _check_open(self) -> None:
        if self._closed:
            raise RuntimeError("the environment is closed: make a new one")

    def _checked(self, u, slots: np.ndarray, vehicle: np.ndarray) -> np.ndarray:
        u = np.asarray(u, dtype=np.float64)
        n = self.n_slots
        if not (u.shape == (n, 2) or (not self.end_to_end and u.ndim == 3 and u.shape[0] == n and u.shape[2] == 2)):
            raise ValueError(f"actions must have shape ({n}, 2), one row per slot, not {u.shape}")
        rows = u[slots].reshape(len(slots), -1)
        bad = ~np.isfinite(rows).all(axis=1)
        if bad.any():
            k = int(slots[np.argmax(bad)])
            raise ValueError(f"action of slot {k} (agent {vehicle[k]}) is not finite: {u[k].tolist()}")
        return np.clip(u, self.action_low, 1.0)

    def _step_rewards(self, drove: np.ndarray, prev_s: np.ndarray, prev_d: np.ndarray, code: np.ndarray) -> np.ndarray:
        """Individual rewards of one primitive step for every slot (dense terms only where the AV drove)."""
        sim = self.sim
        ds = np.where(drove, sim.s - prev_s, 0.0)
        kappa = sim.network.paths.curvature_at(sim.route, np.where(drove, 0.5 * (sim.s + prev_s), 0.0))
        width = sim.network.lane_width_at(sim.route, sim.s, self.config.planner.lane_width)
        progress = lane_progress(ds, sim.d, kappa, width)
        return step_rewards(
            self.config.reward,
            progress,
            np.where(drove, sim.speed, 0.0),
            np.where(drove, sim.d - prev_d, 0.0),
            code,
            sim.vehicle.max_speed,
        )

    def _next_decision(self, continuing) -> Decision:
        """Observe the AVs that decide now. With nobody to decide (every AV ended and the next are still
        waiting for room) the simulation runs on to the next decision step that has someone."""
        sim = self.sim
        while not sim.done and not sim.active.any():
            for _ in range(sim.config.decision_interval):
                self._carried += sim.step(*(np.zeros(self.n_slots),) * 2)
                if sim.done:
                    break
        mask = sim.active.copy() if not sim.done else np.zeros(self.n_slots, dtype=bool)
        new = mask & (sim.vehicle_id != self._seen)
        new[np.asarray(continuing, dtype=np.int64)] = False
        if self.end_to_end:
            self._previous[new] = 0.0
        else:  # a newcomer's "last macro-action": keep the lane, hold its speed
            self._previous[new, 0] = 0.5
            self._previous[new, 1] = np.clip(sim.speed[new] / sim.vehicle.max_speed, 0.0, 1.0)
        self._seen = np.where(mask, sim.vehicle_id, "")
        slots = np.flatnonzero(mask)
        observation = np.zeros((self.n_slots, OBSERVATION_SIZE), np.float32)
        observation[slots] = self.observer(slots, self._previous[slots])
        state = np.where(mask[:, None], agent_states(sim), 0.0).astype(np.float32)
        previous = np.where(mask[:, None], self._previous, 0.0)
        return Decision(observation, mask, state, previous, np.where(mask, sim.vehicle_id, ""), bool(sim.done))

    def _end_to_end_controls(self, action: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        v = self.sim.vehicle
        steer = action[:, 0] * v.max_steer
        accel = np.where(action[:, 1] >= 0, action[:, 1] * v.max_accel, action[:, 1] * v.max_decel)
        return steer, accel


class _IntervalSums:
    """Per-slot sums over the steps of one interval."""

    def __init__(self, n: int):
        self.reward = np.zeros(n)
        self.global_reward = np.zeros(n)
        self.steps = np.zeros(n, dtype=np.int64)
        self.outcome = np.zeros(n, dtype=np.int64)
        self.final_observation = np.zeros((n, OBSERVATION_SIZE), np.float32)
        self.final_state = np.zeros((n, STATE_SIZE), np.float32)

    def add(self, counted: np.ndarray, drove: np.ndarray, rewards: np.ndarray) -> None:
        """One primitive step: the counted AVs' rewards, and their mean as the global reward's term."""
        self.reward[counted] += rewards[counted]
        self.global_reward[counted] += global_step_reward(rewards, counted)
        self.steps[drove & counted] += 1
