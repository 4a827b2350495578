"""The mixed-traffic experiment (issue 10): the total number of vehicles held at the paper's count (40 on
the roundabout, 30 on the intersection) with SUMO's drivers making 0, 25 and 50 % of it, every policy on
the same seeds; the AVs' KPIs and SUMO's trip statistics of its own drivers.

    .venv/bin/python evaluation/mixed.py [--episodes 10] [--workers 2] [--policy mach3 hrl-itd3 ...]

runs `mach3-sumo evaluate --agents A --background-count H --sumo-output ...` for every network, share and
policy into evaluation/mixed/NETWORK/share-P/ (P = % of SUMO's drivers) and writes evaluation/mixed/table.csv
and table.md. PV is the AVs per episode that took a junction against a SUMO car's priority. SUMO's
drivers' figures are over their finished trips (travel time, time loss against their ideal speed, waiting
time, from SUMO's tripinfo).
"""

from __future__ import annotations

import argparse
import subprocess
import sys
from pathlib import Path

import pandas as pd

from mach3_sumo.runs.compare import markdown_table
from mach3_sumo.runs.trips import read_tripinfo

HERE = Path(__file__).resolve().parent / "mixed"
TOTALS = {"roundabout": 40, "intersection": 30}
SHARES = (0, 25, 50)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--episodes", type=int, default=10)
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--policy", nargs="+", default=["mach3", "hrl-itd3", "cruise", "yield", "sumo"])
    parser.add_argument("--config", help="a TOML config for every run (evaluation/paper-mll.toml: the paper's MLL)")
    args = parser.parse_args()
    rows = []
    for net, total in TOTALS.items():
        for share in SHARES:
            humans = round(total * share / 100)
            out = HERE / net / f"share-{share}"
            command = [
                sys.executable,
                "-m",
                "mach3_sumo.cli",
                "evaluate",
                "--net",
                net,
                "--agents",
                str(total - humans),
            ]
            command += ["--background-count", str(humans), "--policy", *args.policy, "--episodes", str(args.episodes)]
            command += ["--workers", str(args.workers), "--quiet", "--overwrite", "--out", str(out)]
            command += ["--sumo-output", str(out / "sumo")]
            command += ["--config", args.config] if args.config else []
            subprocess.run(command, check=True, stdout=subprocess.DEVNULL)
            for policy in args.policy:
                run = out / net / policy if len(args.policy) > 1 else out
                summary = pd.read_csv(run / "summary.csv").set_index("kpi")["avg"]
                sumo = out / "sumo" / net / policy if len(args.policy) > 1 else out / "sumo"
                trips = pd.concat([read_tripinfo(f) for f in sorted(sumo.glob("seed*.tripinfo.xml"))])
                people = trips[(trips["vtype"] != "av") & trips["finished"]]
                rows.append(
                    {
                        "network": net,
                        "SUMO drivers [%]": share,
                        "AVs": total - humans,
                        "SUMO cars": humans,
                        "policy": policy,
                        **{k: summary[k] for k in ("SR", "CR", "TR", "EFF", "Avg ACR", "PV")},
                        "SUMO trips": len(people),
                        "SUMO travel time [s]": people["duration"].mean() if len(people) else float("nan"),
                        "SUMO time loss [s]": people["time_loss"].mean() if len(people) else float("nan"),
                        "SUMO waiting [s]": people["waiting_time"].mean() if len(people) else float("nan"),
                    }
                )
    table = pd.DataFrame(rows)
    table.to_csv(HERE / "table.csv", index=False)
    (HERE / "table.md").write_text(
        f"Mixed traffic, {args.episodes} episodes per row (seeds 0-{args.episodes - 1}); made by "
        f"`.venv/bin/python evaluation/mixed.py --episodes {args.episodes} --policy {' '.join(args.policy)}`.\n\n"
        + markdown_table(table)
        + "\n"
    )
    print(markdown_table(table))


if __name__ == "__main__":
    main()
