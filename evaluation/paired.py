"""Paired differences of two runs on the same seeds: mean of (A - B) per KPI over the seeds both ran, with its
95 % t-interval. Each argument is a run folder of `mach3-sumo evaluate` (holding episodes.csv).

    .venv/bin/python evaluation/paired.py evaluation/table1-product/roundabout/yield evaluation/table1/roundabout/yield
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import pandas as pd
from scipy import stats

KPIS = ("SR", "OR", "WR", "TR", "CR", "EFF", "RLV", "PV")


def paired(a: Path, b: Path, kpis=KPIS) -> pd.DataFrame:
    """Per KPI: seeds, mean of A - B and the half width of its 95 % t-interval."""
    first, second = (pd.read_csv(folder / "episodes.csv").set_index("seed") for folder in (a, b))
    seeds = first.index.intersection(second.index)
    if len(seeds) < 2:
        raise SystemExit(f"paired.py: {a} and {b} share {len(seeds)} seed(s); need at least 2")
    rows = []
    for kpi in kpis:
        if kpi not in first or kpi not in second:
            continue
        difference = first.loc[seeds, kpi] - second.loc[seeds, kpi]
        half = stats.t.ppf(0.975, len(seeds) - 1) * difference.std(ddof=1) / len(seeds) ** 0.5
        rows.append({"kpi": kpi, "seeds": len(seeds), "mean": difference.mean(), "half_width": half})
    return pd.DataFrame(rows)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("a", type=Path, help="run folder A")
    parser.add_argument("b", type=Path, help="run folder B (the difference is A - B)")
    args = parser.parse_args(argv)
    for folder in (args.a, args.b):
        if not (folder / "episodes.csv").is_file():
            print(f"paired.py: {folder}: no episodes.csv (not a run folder)", file=sys.stderr)
            return 2
    table = paired(args.a, args.b)
    for row in table.itertuples():
        print(f"{row.kpi:>4} {row.mean:+8.2f} +- {row.half_width:5.2f}  ({row.seeds} seeds)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
