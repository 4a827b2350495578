"""Paired differences of two runs on the same seeds: mean of (A - B) per KPI over the seeds both ran, with its
95 % t-interval (`mach3_sumo.results.paired`). Each argument is a run folder of `mach3-sumo evaluate` (holding
episodes.csv).

    .venv/bin/python evaluation/paired.py evaluation/table1-product/roundabout/yield evaluation/table1/roundabout/yield
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from mach3_sumo.results.paired import paired_difference, per_seed


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("a", type=Path, help="run folder A")
    parser.add_argument("b", type=Path, help="run folder B (the difference is A - B)")
    args = parser.parse_args(argv)
    for folder in (args.a, args.b):
        if not (folder / "episodes.csv").is_file():
            print(f"paired.py: {folder}: no episodes.csv (not a run folder)", file=sys.stderr)
            return 2
    table = paired_difference(per_seed([args.a]), per_seed([args.b]))
    if table.empty or table["seeds"].iloc[0] < 2:
        print(f"paired.py: {args.a} and {args.b} share fewer than 2 seeds", file=sys.stderr)
        return 2
    for row in table.itertuples():
        print(f"{row.kpi:>4} {row.mean:+8.2f} +- {row.half_width:5.2f}  ({row.seeds} seeds)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
