"""Running episodes: one episode of a primitive policy or an HLL, one HLL step, and `EpisodeRunner`, the
SUMO and policy that run episodes by seed in any process (`workers` spreads them over processes).

An HLL runs through the array interface (`env.arrays`), the same decision clock, planner and tracker the
environment and training use; a primitive policy (`sumo`, `track`) drives the co-simulation directly.
Episodes follow the co-simulation's protocol: AVs enter during the first `horizon` steps, then the
episode drains until every AV has ended (or the hard cap).
"""

from __future__ import annotations

import math
import sys
import time
from pathlib import Path
from typing import NamedTuple

import numpy as np
from tqdm import tqdm

from .config import Config
from .env.arrays import Decision, Interval, Mach3ArrayEnv
from .policy.registry import is_hierarchical
from .sim import simulation
from .sim.cosim import CoSimulation
from .sim.records import VehicleRecord


class Progress:
    """A run's bar, counted in episodes: an episode's length is known only once it has ended (an evaluation
    drains past the horizon until its AVs are done, a user's scenario runs to its own end), so the bar
    promises no total of steps; beside the label, the running episode's step and, while it drains, the AVs
    still driving (refreshed at most every `bar.mininterval` seconds)."""

    def __init__(self, bar: tqdm | None, label: str):
        self.bar, self.label = bar, label
        self._shown_at = -math.inf

    def update(self, sim: CoSimulation) -> None:
        if self.bar is None:
            return
        now = time.monotonic()
        if now - self._shown_at < self.bar.mininterval:
            return
        self._shown_at = now
        state = f"step {sim.step_count}"
        if sim.draining:
            state += f", draining, {int(sim.active.sum())} AVs still driving"
        self.bar.set_description(f"{self.label}: {state}")

    def episode_done(self) -> None:
        if self.bar is not None:
            self.bar.update(1)
            self.bar.set_description(self.label)


def run_episode(sim: CoSimulation, policy, seed: int, progress: Progress | None = None) -> list[VehicleRecord]:
    """Reset `sim` with `seed` and drive it with the primitive policy `policy` until the episode is over;
    return every AV's record."""
    sim.reset(seed)
    records: list[VehicleRecord] = []
    while not sim.done:
        steer, accel = policy.act(sim)
        records += sim.step(steer, accel)
        if progress is not None:
            progress.update(sim)
    return records


def run_hll_episode(
    env: Mach3ArrayEnv, hll, seed: int, progress: Progress | None = None, drain: bool | None = None
) -> list[VehicleRecord]:
    """Reset `env` with `seed` (and `drain`, see `Mach3ArrayEnv.reset`) and let the HLL `hll` decide at every
    decision step until the episode is over; return every AV's record."""
    decision = env.reset(seed, drain)
    records: list[VehicleRecord] = []
    while not decision.done:
        interval, decision = hll_step(env, hll, decision)
        records += interval.records
        if progress is not None:
            progress.update(env.sim)
    return records


def hll_choice(env: Mach3ArrayEnv, hll, decision: Decision) -> tuple[np.ndarray, np.ndarray]:
    """The slots (M,) of the AVs deciding at `decision` and the HLL `hll`'s macro-actions for them, (M, 2),
    or (M, K, 2) alternatives in order of preference."""
    slots = np.flatnonzero(decision.mask)
    choice = hll.macro_actions(decision.observation[slots], decision.previous_macro_action[slots], env.sim.view(slots))
    return slots, choice


def hll_step(env: Mach3ArrayEnv, hll, decision: Decision) -> tuple[Interval, Decision]:
    """One planning interval of `env` driven by the HLL `hll` from `decision`: the interval that followed
    and the next decision (`Mach3ArrayEnv.step`)."""
    slots, choice = hll_choice(env, hll, decision)
    return env.step(scatter(choice, env.n_slots, slots))


def scatter(choice: np.ndarray, n: int, slots: np.ndarray) -> np.ndarray:
    """Scatter the deciding AVs' macro-actions (M, 2) or (M, K, 2) into slot rows."""
    full = np.zeros((n, *np.shape(choice)[1:]))
    full[slots] = choice
    return full


def kernels_compiled() -> bool:
    """numba has cached the compiled kernels of this installation (the first run compiles them)."""
    return any(Path(__file__).parent.rglob("*.nbi"))


class EpisodeResult(NamedTuple):
    """What one episode gives the tables."""

    records: list[VehicleRecord]
    steps: int
    """The episode's real length [primitive steps]."""
    extra: dict[str, object]
    """Extra columns of its episodes.csv row."""


class EpisodeRunner:
    """One SUMO and one policy that run episodes by seed: in this process, or in a worker of `run_episodes`.
    An episode depends on its seed only (the co-simulation is reset), so any process gives the same one. A
    learned policy runs torch on one thread in every process, so that its sums are the same everywhere."""

    def __init__(self, config: Config, policy):
        self.policy = policy
        self.hierarchical = is_hierarchical(policy)
        if "torch" in sys.modules:
            import torch

            torch.set_num_threads(1)
        self.env = Mach3ArrayEnv(config) if self.hierarchical else None
        self.sim = self.env.sim if self.hierarchical else simulation(config.sim, sumo_driven=policy.sumo_driven)

    def run(self, seed: int, progress: Progress | None = None) -> EpisodeResult:
        if self.hierarchical:
            records = run_hll_episode(self.env, self.policy, seed, progress)
        else:
            records = run_episode(self.sim, self.policy, seed, progress)
        extra = {
            "sumo_collision_reports": self.sim.sumo_collision_reports,
            "rear_ended_by_sumo": sum(r.rear_ended for r in records),
        }
        if hasattr(self.sim, "takeover_counts"):  # a user's scenario: which of its vehicles we drove
            extra.update(self.sim.takeover_counts())
        return EpisodeResult(records, self.sim.step_count, extra)

    def close(self) -> None:
        self.sim.close()


MAX_ATTEMPTS = 3
"""Times an episode is started before a run gives up on it (its worker process died each time)."""


class EvaluationError(RuntimeError):
    """An evaluation could not finish (a worker process kept dying)."""
