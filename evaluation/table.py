"""Print the Markdown KPI table of the folders given (each holding a summary.csv and an episodes.csv):
one row per folder, avg (std) per KPI in the paper's Table 1 order."""

import sys
from pathlib import Path

import pandas as pd

from mach3_sumo.results.kpi import KPIS

print("| network | policy | " + " | ".join(KPIS) + " |")
print("|---|---|" + "---|" * len(KPIS))
for folder in map(Path, sys.argv[1:]):
    summary = pd.read_csv(folder / "summary.csv").set_index("kpi")
    episode = pd.read_csv(folder / "episodes.csv").iloc[0]
    # a KPI added after the folder was made (UR) is not in its summary
    cells = [f"{summary.loc[k, 'avg']:.2f} ({summary.loc[k, 'std']:.2f})" if k in summary.index else "-" for k in KPIS]
    print(f"| {episode['network']} | {episode['policy']} | " + " | ".join(cells) + " |")
