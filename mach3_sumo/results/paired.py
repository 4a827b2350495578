"""Paired differences on the same seeds: a policy's per-episode KPIs minus a reference's, episode by
episode (same seed, same demand), with the 95 % t-interval of their mean; a policy with several training
runs counts, per seed, the mean over its runs."""

from __future__ import annotations

from pathlib import Path

import pandas as pd

from .replications import half_width

PAIRED_KPIS = ("SR", "OR", "WR", "TR", "CR", "EFF", "RLV", "PV", "UR")
"""The KPIs differences are taken of (rates in %, EFF, and the per-episode counts RLV and PV)."""


def per_seed(folders: list[Path]) -> pd.DataFrame:
    """Per seed, the mean over the runs in `folders` (each holding an `evaluate` episodes.csv) of each KPI,
    over the seeds every run has."""
    frames = [pd.read_csv(Path(folder) / "episodes.csv").set_index("seed") for folder in folders]
    seeds = frames[0].index
    for frame in frames[1:]:
        seeds = seeds.intersection(frame.index)
    columns = [kpi for kpi in PAIRED_KPIS if all(kpi in frame for frame in frames)]
    return sum(frame.loc[seeds, columns] for frame in frames) / len(frames)


def paired_difference(first: pd.DataFrame, second: pd.DataFrame) -> pd.DataFrame:
    """Per KPI both frames hold (indexed by seed): the seeds both have, the mean of first - second over
    them and the half width of its 95 % t-interval (NaN with fewer than 2 seeds)."""
    seeds = first.index.intersection(second.index)
    rows = []
    for kpi in (k for k in PAIRED_KPIS if k in first and k in second):
        difference = first.loc[seeds, kpi] - second.loc[seeds, kpi]
        rows.append(
            {"kpi": kpi, "seeds": len(seeds), "mean": float(difference.mean()), "half_width": half_width(difference)}
        )
    return pd.DataFrame(rows, columns=["kpi", "seeds", "mean", "half_width"])


def paired_table(reference: str, runs: dict[str, dict[str, list[Path]]]) -> pd.DataFrame:
    """Per network of `runs` ({network: {policy: [run folders]}}) that holds `reference`, per other policy
    and KPI: `paired_difference` of the policy (mean over its runs per seed) minus the reference; columns
    network, policy, reference, kpi, seeds, mean, half_width."""
    frames = []
    for network, policies in runs.items():
        if reference not in policies:
            continue
        base = per_seed(policies[reference])
        for policy, folders in policies.items():
            if policy != reference:
                frame = paired_difference(per_seed(folders), base)
                frames.append(frame.assign(network=network, policy=policy, reference=reference))
    columns = ["network", "policy", "reference", "kpi", "seeds", "mean", "half_width"]
    return pd.concat(frames)[columns] if frames else pd.DataFrame(columns=columns)


def paired_markdown(table: pd.DataFrame) -> str:
    """`paired_table` in Markdown: per network, a row per policy, mean +- half width per KPI."""
    lines = []
    for network, group in table.groupby("network", sort=False):
        kpis = list(dict.fromkeys(group["kpi"]))
        reference, seeds = group["reference"].iloc[0], int(group["seeds"].max())
        lines += [
            f"### {network}: paired differences to {reference} (policy minus {reference} on the same {seeds} "
            "seeds, per seed the mean over a policy's runs; mean +- half width of the 95 % t-interval)",
            "",
            "| policy | " + " | ".join(kpis) + " |",
            "|---|" + "---|" * len(kpis),
        ]
        for policy, rows in group.groupby("policy", sort=False):
            cells = {row.kpi: f"{row.mean:+.2f} +- {row.half_width:.2f}" for row in rows.itertuples()}
            lines.append(f"| {policy} | " + " | ".join(cells.get(kpi, "–") for kpi in kpis) + " |")
        lines.append("")
    return "\n".join(lines)
