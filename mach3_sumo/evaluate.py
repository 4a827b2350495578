"""Batch KPI evaluation: episodes of a policy on a network -> vehicles.csv, episodes.csv, summary.csv."""

from __future__ import annotations

from pathlib import Path

import pandas as pd
from tqdm import tqdm

from .config import SimConfig
from .cosim import CoSimulation
from .kpi import ResultWriter, VehicleRecord

PROGRESS_EVERY = 50
"""Steps between progress-bar updates."""


def run_episode(sim: CoSimulation, policy, seed: int, progress: tqdm | None = None) -> list[VehicleRecord]:
    """Reset `sim` with `seed`, drive it to the horizon with `policy`, return every AV's record."""
    sim.reset(seed)
    records: list[VehicleRecord] = []
    while not sim.done:
        steer, accel = policy.act(sim)
        records += sim.step(steer, accel)
        if progress is not None and sim.step_count % PROGRESS_EVERY == 0:
            progress.update(PROGRESS_EVERY)
    if progress is not None:
        progress.update(sim.step_count % PROGRESS_EVERY)
    return records


def evaluate(config: SimConfig, policy, episodes: int, seed: int, out_dir: str | Path,
             progress: bool = True) -> pd.DataFrame:
    """Run `episodes` episodes (episode k with seed + k); the tables in `out_dir` are rewritten after
    every episode. Returns the summary table."""
    sim = CoSimulation(config, sumo_driven=policy.sumo_driven)
    writer = ResultWriter(out_dir, {"network": sim.network.name, "policy": policy.name,
                                    "agents": sim.n_agents, "background": config.background})
    bar = tqdm(total=episodes * config.horizon, unit="step", desc=f"{policy.name} on {sim.network.name}",
               disable=not progress, leave=False)
    try:
        for episode in range(episodes):
            records = run_episode(sim, policy, seed + episode, bar)
            kpis = writer.add_episode(episode, seed + episode, records, config.horizon,
                                      {"sumo_collision_reports": sim.sumo_collision_reports})
            bar.set_postfix(episode=episode, SR=f"{kpis['SR']:.1f}%", CR=f"{kpis['CR']:.1f}%")
    finally:
        bar.close()
        sim.close()
    return writer.summary()
