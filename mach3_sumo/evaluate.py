"""Batch KPI evaluation: episodes of a policy on a network -> vehicles.csv, episodes.csv, summary.csv.

An HLL runs through the array interface (`env.arrays`), the same decision clock, planner and tracker the
environment and training use; a primitive policy (`sumo`, `track`) drives the co-simulation directly.
Episodes follow the co-simulation's protocol: AVs enter during the first `horizon` steps, then the
episode drains until every AV has ended (or the hard cap).
"""

from __future__ import annotations

import dataclasses
import sys
from pathlib import Path

import numpy as np
import pandas as pd
from tqdm import tqdm

from . import __version__
from .config import Config, ConfigError
from .cosim import CoSimulation
from .env.arrays import Mach3ArrayEnv
from .kpi import VehicleRecord
from .policy.registry import is_hierarchical
from .results import ResultWriter


class _Progress:
    """Steps of the insertion phase on a bar; while an episode drains, the bar says so and counts the AVs
    still driving instead of pretending to know how long it takes."""

    def __init__(self, bar: tqdm | None, horizon: int, label: str):
        self.bar, self.horizon, self.label = bar, horizon, label
        self.shown = 0

    def update(self, sim: CoSimulation) -> None:
        if self.bar is None:
            return
        done = min(sim.step_count, self.horizon)
        if done > self.shown:
            self.bar.update(done - self.shown)
            self.shown = done
        if sim.draining and sim.step_count % 50 == 0:
            self.bar.set_description(f"{self.label}: draining, {int(sim.active.sum())} AVs still driving")

    def episode_done(self) -> None:
        if self.bar is not None:
            self.bar.update(self.horizon - self.shown)
            self.bar.set_description(self.label)
        self.shown = 0


def run_episode(sim: CoSimulation, policy, seed: int, progress: _Progress | None = None) -> list[VehicleRecord]:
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
    env: Mach3ArrayEnv, hll, seed: int, progress: _Progress | None = None, drain: bool | None = None
) -> list[VehicleRecord]:
    """Reset `env` with `seed` (and `drain`, see `Mach3ArrayEnv.reset`) and let the HLL `hll` decide at every
    decision step until the episode is over; return every AV's record."""
    decision = env.reset(seed, drain)
    records: list[VehicleRecord] = []
    while not decision.done:
        slots = decision.mask.nonzero()[0]
        choice = hll.macro_actions(
            decision.observation[slots], decision.previous_macro_action[slots], env.sim.view(slots)
        )
        u = scatter(choice, env.n_slots, slots)
        interval, decision = env.step(u)
        records += interval.records
        if progress is not None:
            progress.update(env.sim)
    return records


def scatter(choice: np.ndarray, n: int, slots: np.ndarray) -> np.ndarray:
    """Scatter the deciding AVs' macro-actions (M, 2) or (M, K, 2) into slot rows."""
    full = np.zeros((n, *np.shape(choice)[1:]))
    full[slots] = choice
    return full


def kernels_compiled() -> bool:
    """numba has cached the compiled kernels of this installation (the first run compiles them)."""
    return any(Path(__file__).parent.rglob("*.nbi"))


def evaluate(
    config: Config,
    policy,
    episodes: int,
    seed: int,
    out_dir: str | Path,
    progress: bool = True,
    mode: str = "new",
    policy_file: str | None = None,
) -> pd.DataFrame:
    """Run `episodes` episodes (episode k with seed + k) of `policy` (an object from `policy.registry`); the
    tables in `out_dir` are rewritten after every episode (`results`). `mode` is `new`, `overwrite` or
    `resume` (go on after the last finished episode of the same run). Returns the summary table, whose
    `attrs["title"]` says what made it."""
    config = dataclasses.replace(config, sim=dataclasses.replace(config.sim, drain=True))
    hierarchical = is_hierarchical(policy)
    env = Mach3ArrayEnv(config) if hierarchical else None
    sim = env.sim if hierarchical else CoSimulation(config.sim, sumo_driven=policy.sumo_driven)
    try:
        identity = {
            "package_version": __version__,
            "policy": policy.name,
            "checkpoint": policy_file,
            "network": str(sim.network.path.resolve()),
            "seed": seed,
            "agents": sim.n_agents,
            "config": dataclasses.asdict(config),
        }
        writer = ResultWriter(
            out_dir,
            {
                "network": sim.network.name,
                "policy": policy.name,
                "agents": sim.n_agents,
                "background": config.sim.background,
            },
            identity,
            mode,
        )
    except BaseException:
        sim.close()
        raise
    label = f"{policy.name} on {sim.network.name}"
    title = (
        f"{policy.name} on {sim.network.name}, {sim.n_agents} AVs: {episodes} episodes, "
        f"seeds {seed}-{seed + episodes - 1}"
    )
    if progress and not kernels_compiled():
        print("compiling kernels (once, about a minute)", file=sys.stderr, flush=True)
    if writer.finished > episodes:
        sim.close()
        raise ConfigError(
            f"--resume: {out_dir} holds {writer.finished} finished episodes, more than --episodes {episodes}"
        )
    start = writer.finished
    bar = tqdm(
        total=episodes * config.sim.horizon,
        initial=start * config.sim.horizon,
        unit="step",
        desc=label,
        disable=not progress,
        leave=False,
    )
    tracker = _Progress(bar if progress else None, config.sim.horizon, label)
    try:
        for episode in range(start, episodes):
            if hierarchical:
                records = run_hll_episode(env, policy, seed + episode, tracker)
            else:
                records = run_episode(sim, policy, seed + episode, tracker)
            tracker.episode_done()
            extra = {
                "sumo_collision_reports": sim.sumo_collision_reports,
                "rear_ended_by_sumo": sum(r.rear_ended for r in records),
            }
            kpis = writer.add_episode(episode, seed + episode, records, sim.step_count, extra)
            bar.set_postfix(episode=episode, SR=f"{kpis['SR']:.1f}%", CR=f"{kpis['CR']:.1f}%")
    finally:
        bar.close()
        sim.close()
    summary = writer.summary()
    summary.attrs["title"] = title
    return summary
