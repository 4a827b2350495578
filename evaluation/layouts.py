"""Real-world-style junction layouts and how `yield` drives on them (issue 7, "Real-world networks").

Builds each layout with netgenerate / netconvert into evaluation/layouts/NAME.net.xml (3.2 m lanes, as
many real networks have), then runs `mach3-sumo evaluate --policy yield --agents 10` on each over seeds
0-19 and writes evaluation/layouts/summary.csv and table.md (OR, WR, CR, SR, Avg SCR per layout).

    .venv/bin/python evaluation/layouts.py            # build and measure every layout (~4 min)
    .venv/bin/python evaluation/layouts.py --build    # only (re)build the networks
    .venv/bin/python evaluation/layouts.py --only roundabout-1lane-r20 --episodes 2

Layouts (all lanes 3.2 m wide, priority junctions, none with traffic lights):
  roundabout-1lane-r20   one-lane ring of 20 m radius found by `--roundabouts.guess`, four 90-degree entries
                         drawn with few points
  roundabout-3lane-r40   three-lane ring of 40 m radius, two-lane arms
  cross-1to2-turnlanes   a 2-lane main road crossed by 1-lane side roads; the main road widens to 3 lanes
                         40 m before the junction (a turn lane that begins before it)
  t-skewed-1to3          a 3-lane road met by a 1-lane road at 60 degrees (3-arm junction)
  star-5arm              five arms (2 lanes) meeting at one junction, unevenly spaced
  lane-drop-3to2         a 3-lane approach whose right lane ends 60 m before a junction with a 2-lane road
  grid-netgenerate       netgenerate's 2x2 grid, 2-lane roads, turn lanes, 3.2 m lanes
"""

from __future__ import annotations

import argparse
import math
import re
import subprocess
import sys
import tempfile
from pathlib import Path

import pandas as pd

ROOT = Path(__file__).resolve().parents[1]
OUT = ROOT / "evaluation" / "layouts"
sys.path.insert(0, str(ROOT))
from mach3_sumo.sim.bridge import sumo_binary  # noqa: E402

LANE_WIDTH = 3.2
"""Lane width of every layout [m]."""
COMMON = ["--default.lanewidth", str(LANE_WIDTH), "--no-turnarounds", "true", "--offset.disable-normalization"]


def _polar(radius: float, degrees: float) -> tuple[float, float]:
    return round(radius * math.cos(math.radians(degrees)), 2), round(radius * math.sin(math.radians(degrees)), 2)


def _plain(nodes: dict[str, tuple[float, float]], edges: list[tuple], extra_nodes: str = "") -> tuple[str, str]:
    """nod.xml and edg.xml text: edges as (id, from, to, lanes[, shape points])."""
    node_xml = "".join(f'  <node id="{n}" x="{x}" y="{y}" type="priority"/>\n' for n, (x, y) in nodes.items())
    edge_xml = ""
    for edge in edges:
        eid, a, b, lanes = edge[:4]
        shape = f' shape="{" ".join(f"{x},{y}" for x, y in edge[4])}"' if len(edge) > 4 else ""
        edge_xml += f'  <edge id="{eid}" from="{a}" to="{b}" numLanes="{lanes}" speed="13.89"{shape}/>\n'
    return f"<nodes>\n{node_xml}{extra_nodes}</nodes>\n", f"<edges>\n{edge_xml}</edges>\n"


def _both_ways(a: str, b: str, lanes: int, lanes_back: int | None = None) -> list[tuple]:
    return [(f"{a}_{b}", a, b, lanes), (f"{b}_{a}", b, a, lanes if lanes_back is None else lanes_back)]


def _roundabout(radius: float, ring_lanes: int, arm_lanes: int, arm_length: float = 120.0):
    """Four arms meeting a ring of `radius` [m] at four nodes; netconvert's --roundabouts.guess finds it."""
    nodes, edges = {}, []
    ring = [f"r{k}" for k in range(4)]
    for k, name in enumerate(ring):
        nodes[name] = _polar(radius, 90 * k)
        nodes[f"a{k}"] = _polar(radius + arm_length, 90 * k)
        edges += _both_ways(f"a{k}", name, arm_lanes)
    for k in range(4):  # counter-clockwise ring, one straight-ish arc drawn with a single midpoint
        a, b = ring[k], ring[(k + 1) % 4]
        edges.append((f"{a}_{b}", a, b, ring_lanes, [nodes[a], _polar(radius, 90 * k + 45), nodes[b]]))
    return (*_plain(nodes, edges), ["--roundabouts.guess", "true"])


def _cross_turn_lanes():
    """The main road's approaches widen from 2 to 3 lanes 40 m before the junction (a left-turn lane)."""
    nodes = {"c": (0.0, 0.0), "w": (-150.0, 0.0), "e": (150.0, 0.0), "n": (0.0, 120.0), "s": (0.0, -120.0)}
    nodes |= {"wm": (-40.0, 0.0), "em": (40.0, 0.0)}
    edges = [("w_wm", "w", "wm", 2), ("wm_c", "wm", "c", 3), ("c_wm", "c", "wm", 2), ("wm_w", "wm", "w", 2)]
    edges += [("e_em", "e", "em", 2), ("em_c", "em", "c", 3), ("c_em", "c", "em", 2), ("em_e", "em", "e", 2)]
    edges += _both_ways("n", "c", 1) + _both_ways("c", "s", 1)
    return (*_plain(nodes, edges), [])


def _t_skewed():
    nodes = {"c": (0.0, 0.0), "w": (-150.0, 0.0), "e": (150.0, 0.0), "s": _polar(130.0, -60.0)}
    edges = _both_ways("w", "c", 3) + _both_ways("c", "e", 3) + _both_ways("s", "c", 1)
    return (*_plain(nodes, edges), [])


def _star():
    angles = [0, 65, 150, 215, 290]  # five arms, unevenly spaced
    nodes = {"c": (0.0, 0.0)} | {f"a{k}": _polar(130.0, angle) for k, angle in enumerate(angles)}
    edges = [e for k in range(5) for e in _both_ways(f"a{k}", "c", 2)]
    return (*_plain(nodes, edges), [])


def _lane_drop():
    nodes = {"c": (0.0, 0.0), "w": (-200.0, 0.0), "m": (-60.0, 0.0), "e": (150.0, 0.0)}
    nodes |= {"n": (0.0, 120.0), "s": (0.0, -120.0)}
    edges = [("w_m", "w", "m", 3), ("m_c", "m", "c", 2), ("c_m", "c", "m", 2), ("m_w", "m", "w", 2)]
    edges += _both_ways("c", "e", 2) + _both_ways("n", "c", 2) + _both_ways("c", "s", 2)
    return (*_plain(nodes, edges), [])


PLAIN_LAYOUTS = {
    "roundabout-1lane-r20": lambda: _roundabout(20.0, 1, 1),
    "roundabout-3lane-r40": lambda: _roundabout(40.0, 3, 2),
    "cross-1to2-turnlanes": _cross_turn_lanes,
    "t-skewed-1to3": _t_skewed,
    "star-5arm": _star,
    "lane-drop-3to2": _lane_drop,
}
NETGENERATE_LAYOUTS = {
    "grid-netgenerate": [
        "--grid",
        "--grid.number",
        "2",
        "--grid.length",
        "150",
        "--grid.attach-length",
        "120",
        "--default.lanenumber",
        "2",
        "--turn-lanes",
        "1",
        "--turn-lanes.length",
        "40",
        "--default.junctions.radius",
        "6",
    ],
}
LAYOUTS = [*PLAIN_LAYOUTS, *NETGENERATE_LAYOUTS]


def build(name: str) -> Path:
    """Build layout `name` into evaluation/layouts/NAME.net.xml."""
    OUT.mkdir(parents=True, exist_ok=True)
    net = OUT / f"{name}.net.xml"
    if name in NETGENERATE_LAYOUTS:
        command = [sumo_binary("netgenerate"), *NETGENERATE_LAYOUTS[name], *COMMON, "-o", str(net)]
        subprocess.run(command, check=True, capture_output=True, text=True)
    else:
        node_xml, edge_xml, options = PLAIN_LAYOUTS[name]()
        with tempfile.TemporaryDirectory() as tmp:
            (Path(tmp) / "n.nod.xml").write_text(node_xml)
            (Path(tmp) / "n.edg.xml").write_text(edge_xml)
            command = [sumo_binary("netconvert"), "-n", "n.nod.xml", "-e", "n.edg.xml", *COMMON, *options]
            subprocess.run([*command, "-o", str(net)], check=True, capture_output=True, text=True, cwd=tmp)
    # drop the date line so that a rebuild gives the same file
    net.write_text(re.sub(r"<!-- generated on \S+ by", "<!-- generated by", net.read_text(), count=1))
    return net


def measure(name: str, episodes: int, agents: int, out: Path, config: str | None = None) -> dict:
    """`yield` on layout `name`: seeds 0 .. episodes - 1; one summary row."""
    run_dir = out / name
    command = [
        sys.executable,  # this interpreter, this checkout's package (cwd below)
        "-m",
        "mach3_sumo.cli",
        "evaluate",
        "--net",
        str(OUT / f"{name}.net.xml"),
        "--policy",
        "yield",
        "--agents",
        str(agents),
        "--episodes",
        str(episodes),
        "--quiet",
        "--overwrite",
        "--out",
        str(run_dir),
        *(["--config", config] if config else []),
    ]
    subprocess.run(command, check=True, capture_output=True, text=True, cwd=ROOT)
    summary = pd.read_csv(run_dir / "summary.csv").set_index("kpi")["avg"]
    return {"layout": name, **{k: round(float(summary[k]), 2) for k in ("SR", "OR", "WR", "TR", "CR", "Avg SCR")}}


def write_table(table: pd.DataFrame, agents: int, episodes: int) -> None:
    """table.md: each KPI now, with the value of before.csv (measured at the start of issue 7's work,
    commit 77a50d2) after an arrow."""
    before = pd.read_csv(OUT / "before.csv").set_index("layout")
    shown = table.set_index("layout").copy()
    for kpi in ("OR", "WR", "CR"):
        shown[kpi] = [f"{before.loc[name, kpi]} -> {value}" for name, value in shown[kpi].items()]
    header = (
        f"`yield`, {agents} AVs, seeds 0-{episodes - 1} (`.venv/bin/python evaluation/layouts.py`); "
        "OR, WR and CR as before -> now (before: commit 77a50d2)"
    )
    (OUT / "table.md").write_text(header + "\n\n" + _markdown(shown.reset_index()) + "\n")


def _markdown(table: pd.DataFrame) -> str:
    lines = ["| " + " | ".join(table.columns) + " |", "|" + "---|" * len(table.columns)]
    lines += ["| " + " | ".join(str(v) for v in row) + " |" for row in table.itertuples(index=False)]
    return "\n".join(lines)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--build", action="store_true", help="only build the networks")
    parser.add_argument("--only", nargs="*", default=LAYOUTS, choices=LAYOUTS, help="layouts to run")
    parser.add_argument("--episodes", type=int, default=20)
    parser.add_argument("--agents", type=int, default=10)
    parser.add_argument("--config", help="a TOML config for every run (e.g. planner or tracker variants)")
    parser.add_argument(
        "--write", action="store_true", help="with --config: still write layouts/summary.csv and table.md"
    )
    parser.add_argument("--runs", default=str(ROOT / "evaluation" / "runs" / "layouts"), help="per-run tables")
    args = parser.parse_args()
    for name in args.only:
        build(name)
    if args.build:
        return
    rows = []
    for name in args.only:
        rows.append(measure(name, args.episodes, args.agents, Path(args.runs), args.config))
        print(rows[-1], flush=True)
    table = pd.DataFrame(rows)
    if set(args.only) == set(LAYOUTS) and (not args.config or args.write):
        table.to_csv(OUT / "summary.csv", index=False)
        write_table(table, args.agents, args.episodes)
    print(table.to_string(index=False))


if __name__ == "__main__":
    main()
