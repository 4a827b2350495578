"""Zero-shot scalability (the paper's Fig. 2): the KPIs of each policy against the number of active AVs.

`sweep` evaluates every policy at every agent count (same seeds, no retraining) into
`out/POLICY/agents-N/`, then writes `out/sweep.csv` (one row per policy and count, `<KPI> avg` and
`<KPI> std` for each KPI) and `out/sweep.png` (SR against AVs with one standard deviation as error bars).
"""

from __future__ import annotations

import dataclasses
import re
from pathlib import Path

import pandas as pd

from ..config import Config, ConfigError
from ..io import atomic_write_bytes, atomic_write_text, figure_png
from ..results.folder import check_out_dir
from ..results.tables import comparison
from ..sim.network import network_name
from .evaluate import evaluate


def parse_agents(text: str) -> list[int]:
    """`START:STOP:STEP` (both ends included, e.g. 6:36:6) or a comma list (6,12,18) -> agent counts;
    ConfigError naming --agents otherwise."""
    text = text.strip()
    if re.fullmatch(r"\d+:\d+:\d+", text):
        start, stop, step = (int(x) for x in text.split(":"))
        if start < 1 or step < 1 or stop < start:
            raise ConfigError(f"--agents {text}: START:STOP:STEP needs 1 <= START <= STOP and STEP >= 1")
        return list(range(start, stop + 1, step))
    if re.fullmatch(r"\d+(,\d+)*", text):
        counts = [int(x) for x in text.split(",")]
        if min(counts) < 1 or len(set(counts)) != len(counts):
            raise ConfigError(f"--agents {text}: counts must be distinct and at least 1")
        return counts
    raise ConfigError(f"--agents {text}: give START:STOP:STEP (6:36:6) or a list (6,12,18)")


def sweep(
    config: Config,
    policies: list[tuple[str, object, str | None]],
    agents: list[int],
    episodes: int,
    seed: int,
    out_dir: Path,
    progress: bool = True,
    mode: str = "new",
    workers: int = 1,
) -> pd.DataFrame:
    """Evaluate each (name, policy object, checkpoint file) at each agent count; write and return the
    sweep table (columns network, policy, agents, then the KPIs' avg and std)."""
    check_out_dir(out_dir)  # the sweep's own folder is this run's too
    runs, counts = [], []
    for name, policy, checkpoint in policies:
        for n in agents:
            scenario = dataclasses.replace(config, sim=dataclasses.replace(config.sim, agents=n)).validate()
            summary = evaluate(
                scenario,
                policy,
                episodes,
                seed,
                out_dir / name / f"agents-{n}",
                progress=progress,
                mode=mode,
                policy_file=checkpoint,
                workers=workers,
            )
            runs.append((network_name(config.sim.net), name, summary))
            counts.append(n)
    table = comparison(runs)
    table.insert(2, "agents", counts)
    atomic_write_text(out_dir / "sweep.csv", table.to_csv(index=False))
    atomic_write_bytes(out_dir / "sweep.png", plot(table, episodes))
    return table


def plot(table: pd.DataFrame, episodes: int) -> bytes:
    """PNG of SR [%] against active AVs, a line with error bars (one standard deviation over episodes) per
    policy."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    figure, axes = plt.subplots(figsize=(6.4, 4.0), dpi=120)
    for policy, rows in table.groupby("policy", sort=False):
        axes.errorbar(rows["agents"], rows["SR avg"], yerr=rows["SR std"], marker="o", capsize=3, label=policy)
    network = ", ".join(dict.fromkeys(table["network"]))
    axes.set_xlabel("active AVs [vehicles]")
    axes.set_ylabel("SR [%]")
    axes.set_title(f"{network}, zero-shot: {episodes} episodes per point, bars ±1 std", fontsize=10)
    axes.set_xticks(sorted(set(table["agents"])))
    axes.set_ylim(0, 105)
    axes.grid(alpha=0.3)
    axes.legend(title="policy")
    figure.tight_layout()
    return figure_png(figure)
