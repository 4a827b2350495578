"""`mach3-sumo compare`: junction layouts side by side under the same demand, in the measures traffic
engineers judge junctions by, computed from SUMO's own outputs of every episode.

Every (layout, policy) runs the same seeds under the same demand (vehicles per hour per approach, AVs a
share of it, the rest SUMO's drivers; `SimConfig.demand`), with SUMO writing its trip information, queue
and surrogate-safety (SSM) outputs. From them, per layout and policy:

* the ten KPIs of the AVs (as `evaluate`), AV throughput [AVs/h] and the AVs' mean delay against free flow
  (travel time minus route length / v_max) [s];
* per approach (entry edge): vehicles, throughput [veh/h], mean control delay [s] and its level of service,
  the 95th-percentile queue [m];
* SUMO's trip statistics of its own drivers (travel time, time loss, waiting time) [s];
* SSM conflicts per hour: vehicle pairs with TTC < 1.5 s, PET < 1.5 s or DRAC > 3 m/s^2, AVs included.

Control delay of a vehicle = SUMO's timeLoss (time lost against driving at its ideal speed) + its
departDelay (time it waited to enter), over the vehicles that finished their trip; levels of service by the
Highway Capacity Manual's thresholds (`LOS_UNSIGNALISED`, `LOS_SIGNALISED`; a layout is signalised when its
network has a traffic-light program).
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pandas as pd

from ..results.replications import half_width
from ..sim.movements import approach_direction, movement

LOS_UNSIGNALISED = ((10.0, "A"), (15.0, "B"), (25.0, "C"), (35.0, "D"), (50.0, "E"))
"""HCM level of service by mean control delay [s] at unsignalised junctions and roundabouts (F above 50 s)."""
LOS_SIGNALISED = ((10.0, "A"), (20.0, "B"), (35.0, "C"), (55.0, "D"), (80.0, "E"))
"""HCM level of service by mean control delay [s] at signalised junctions (F above 80 s)."""
TTC_LIMIT, PET_LIMIT, DRAC_LIMIT = 1.5, 1.5, 3.0
"""SSM conflict thresholds: time to collision [s], post-encroachment time [s], deceleration rate to avoid
a crash [m/s^2]."""


def level_of_service(delay: float, signalised: bool = False) -> str:
    """HCM level of service (A-F) for a mean control delay [s]; '' for NaN (no vehicle)."""
    if not np.isfinite(delay):
        return ""
    for limit, grade in LOS_SIGNALISED if signalised else LOS_UNSIGNALISED:
        if delay <= limit:
            return grade
    return "F"


def read_tripinfo(path: str | Path) -> pd.DataFrame:
    """SUMO's tripinfo file -> one row per vehicle: id, vtype, approach (the edge it departed on), exit (the
    edge it arrived on, '' unfinished), depart, arrival (-1 unfinished), duration, time_loss, waiting_time,
    depart_delay [s], finished."""
    rows = []
    for trip in ET.parse(path).getroot().iter("tripinfo"):
        arrival = float(trip.get("arrival"))
        rows.append(
            {
                "id": trip.get("id"),
                "vtype": trip.get("vType"),
                "approach": trip.get("departLane").rsplit("_", 1)[0],
                "exit": (trip.get("arrivalLane") or "").rsplit("_", 1)[0],
                "depart": float(trip.get("depart")),
                "arrival": arrival,
                "duration": float(trip.get("duration")),
                "time_loss": float(trip.get("timeLoss")),
                "waiting_time": float(trip.get("waitingTime")),
                "depart_delay": float(trip.get("departDelay")),
                "finished": arrival >= 0,
            }
        )
    return pd.DataFrame(rows, columns=_TRIP_COLUMNS)


_TRIP_COLUMNS = [
    "id", "vtype", "approach", "exit", "depart", "arrival", "duration", "time_loss", "waiting_time", "depart_delay",
    "finished",
]  # fmt: skip


def read_queues(path: str | Path) -> pd.DataFrame:
    """SUMO's aggregated queue output -> one row per interval and edge: begin [s], edge, the interval's
    95th-percentile and maximum queue lengths [m]."""
    rows = [
        {
            "begin": float(interval.get("begin")),
            "edge": edge.get("id"),
            "percentile_m": float(edge.get("percentileQueueLengthInMeters")),
            "max_m": float(edge.get("maxQueueLengthInMeters")),
        }
        for interval in ET.parse(path).getroot().iter("interval")
        for edge in interval.iter("edge")
    ]
    return pd.DataFrame(rows, columns=["begin", "edge", "percentile_m", "max_m"])


def read_conflicts(path: str | Path) -> pd.DataFrame:
    """SUMO's SSM file -> one row per conflicting pair of vehicles (each pair once, whichever was ego) that
    breached a threshold: the pair, the measure (TTC, PET or DRAC, the first breached in that order), its
    value, and where [m]."""
    rows, seen = [], set()
    for conflict in ET.parse(path).getroot().iter("conflict"):
        pair = tuple(sorted((conflict.get("ego"), conflict.get("foe"))))
        for tag, measure, breached in (
            ("minTTC", "TTC", lambda v: v < TTC_LIMIT),
            ("PET", "PET", lambda v: v < PET_LIMIT),
            ("maxDRAC", "DRAC", lambda v: v > DRAC_LIMIT),
        ):
            element = conflict.find(tag)
            if element is None or element.get("value") in (None, "NA"):
                continue
            value = float(element.get("value"))
            if breached(value) and (pair, conflict.get("begin")) not in seen:
                seen.add((pair, conflict.get("begin")))
                x, y = (float(c) for c in element.get("position").split(","))
                rows.append({"a": pair[0], "b": pair[1], "measure": measure, "value": value, "x": x, "y": y})
                break
    return pd.DataFrame(rows, columns=["a", "b", "measure", "value", "x", "y"])


def layout_report(
    run_dir: Path, sumo_dir: Path, network, av_type: str, max_speed: float, step_length: float
) -> tuple[dict[str, float], pd.DataFrame, pd.DataFrame]:
    """The engineering measures of one (layout, policy) run from its tables (`run_dir`) and SUMO's outputs
    (`sumo_dir`): (summary measures, per-approach table, per-movement table, every AV end and SSM conflict
    with position)."""
    episodes = pd.read_csv(run_dir / "episodes.csv")
    vehicles = pd.read_csv(run_dir / "vehicles.csv")
    hours = episodes["steps"].sum() * step_length / 3600.0
    seeds = episodes["seed"].tolist() if "seed" in episodes else list(range(len(episodes)))
    trips = pd.concat([read_tripinfo(sumo_dir / f"seed{s}.tripinfo.xml").assign(seed=s) for s in seeds])
    queues = pd.concat([read_queues(sumo_dir / f"seed{s}.queue.xml").assign(seed=s) for s in seeds])
    conflicts = pd.concat([read_conflicts(sumo_dir / f"seed{s}.ssm.xml").assign(seed=s) for s in seeds])
    signalised = network.signalised
    finished = trips[trips["finished"]]
    control_delay = finished["time_loss"] + finished["depart_delay"]
    per_episode = control_delay.groupby(finished["seed"]).mean()
    approaches = []
    for approach in sorted(set(trips["approach"])):
        rows = finished["approach"] == approach
        delay = float(control_delay[rows].mean()) if rows.any() else float("nan")
        queue = queues.loc[queues["edge"] == approach, "percentile_m"]
        approaches.append(
            {
                "approach": approach,
                "direction": _direction(network, approach),
                "vehicles": int((trips["approach"] == approach).sum()),
                "throughput_veh_h": float(rows.sum() / hours),
                "control_delay_s": delay,
                "LOS": level_of_service(delay, signalised),
                "queue_p95_m": float(queue.max()) if len(queue) else 0.0,
            }
        )
    movements = movement_table(finished, control_delay, network)
    succeeded = vehicles[vehicles["outcome"] == "success"]
    length = network.paths.length[[network.route_index[r] for r in succeeded["route"]]]
    av_delay = succeeded["steps"].to_numpy() * step_length - length / max_speed
    humans = finished[finished["vtype"] != av_type]
    worst = max((a["control_delay_s"] for a in approaches if np.isfinite(a["control_delay_s"])), default=np.nan)
    summary = {
        "AV throughput [AV/h]": float(len(succeeded) / hours),
        "AV delay [s]": float(np.mean(av_delay)) if len(av_delay) else float("nan"),
        "control delay [s]": float(control_delay.mean()) if len(control_delay) else float("nan"),
        "control delay +- [s]": half_width(per_episode),
        "worst approach LOS": level_of_service(worst, signalised),
        "human travel time [s]": float(humans["duration"].mean()) if len(humans) else float("nan"),
        "human time loss [s]": float(humans["time_loss"].mean()) if len(humans) else float("nan"),
        "human waiting time [s]": float(humans["waiting_time"].mean()) if len(humans) else float("nan"),
        "SSM conflicts [1/h]": float(len(conflicts) / hours),
    }
    collisions = vehicles.loc[vehicles["outcome"] == "collision", ["end_x", "end_y"]]
    events = pd.concat(
        [
            pd.DataFrame({"kind": "collision", "x": collisions["end_x"], "y": collisions["end_y"]}),
            pd.DataFrame({"kind": conflicts["measure"], "x": conflicts["x"], "y": conflicts["y"]}),
        ],
        ignore_index=True,
    )
    return summary, pd.DataFrame(approaches), movements, events


def movement_table(finished: pd.DataFrame, control_delay: pd.Series, network) -> pd.DataFrame:
    """Per approach and turning movement (`sim.movements`) of the finished trips: vehicles, mean control
    delay [s] and its level of service."""
    turns = [_movement(network, a, e) for a, e in zip(finished["approach"], finished["exit"], strict=True)]
    rows = []
    for (approach, turn), delays in control_delay.groupby([finished["approach"].to_numpy(), np.array(turns)]):
        delay = float(delays.mean())
        rows.append(
            {
                "approach": approach,
                "direction": _direction(network, approach),
                "movement": turn,
                "vehicles": len(delays),
                "control_delay_s": delay,
                "LOS": level_of_service(delay, network.signalised),
            }
        )
    return pd.DataFrame(rows, columns=["approach", "direction", "movement", "vehicles", "control_delay_s", "LOS"])


def _direction(network, edge: str) -> str:
    """The compass point an entry edge comes from, '' for an edge the network does not have."""
    try:
        return approach_direction(network.net, edge)
    except KeyError:
        return ""


def _movement(network, entry: str, exit_edge: str) -> str:
    """The turning movement of a trip, '' where an edge is unknown."""
    try:
        return movement(network.net, entry, exit_edge)
    except KeyError:
        return ""


def delay_per_episode(sumo_dir: Path, seeds) -> pd.Series:
    """Mean control delay [s] of the trips finished in each seed's episode (indexed by seed): the measure
    `--episodes auto` and the layouts' paired differences go by."""
    delays = {}
    for seed in seeds:
        trips = read_tripinfo(Path(sumo_dir) / f"seed{seed}.tripinfo.xml")
        finished = trips[trips["finished"]]
        delays[seed] = float((finished["time_loss"] + finished["depart_delay"]).mean())
    return pd.Series(delays, dtype=float)


def layout_differences(delays: dict[tuple[str, str], pd.Series]) -> pd.DataFrame:
    """Per policy, each layout's control delay minus the first layout's, seed by seed over the seeds both
    ran ({(layout, policy): `delay_per_episode`}): mean and 95 % half-width of the paired difference [s]."""
    rows = []
    layouts = list(dict.fromkeys(layout for layout, _ in delays))
    for policy in dict.fromkeys(policy for _, policy in delays):
        first = delays[(layouts[0], policy)]
        for layout in layouts[1:]:
            other = delays[(layout, policy)]
            seeds = first.index.intersection(other.index)
            difference = (other[seeds] - first[seeds]).dropna()
            rows.append(
                {
                    "policy": policy,
                    "layout": layout,
                    "minus": layouts[0],
                    "seeds": len(difference),
                    "control delay difference [s]": float(difference.mean()),
                    "+- [s]": half_width(difference),
                }
            )
    return pd.DataFrame(rows, columns=["policy", "layout", "minus", "seeds", "control delay difference [s]", "+- [s]"])


def markdown_table(table: pd.DataFrame) -> str:
    """A table as Markdown, numbers with two decimals."""

    def cell(value) -> str:
        return f"{value:.2f}" if isinstance(value, float) else str(value)

    lines = ["| " + " | ".join(map(str, table.columns)) + " |", "|" + "---|" * len(table.columns)]
    lines += ["| " + " | ".join(cell(v) for v in row) + " |" for row in table.itertuples(index=False)]
    return "\n".join(lines)


SUMMARY_COLUMNS = ["network", "policy", "SR", "CR", "TR", "AV throughput [AV/h]", "AV delay [s]",
                   "control delay [s]", "control delay +- [s]", "worst approach LOS", "human time loss [s]",
                   "SSM conflicts [1/h]"]  # fmt: skip
"""The columns of the comparison's Markdown summary."""


def compare_markdown(
    table: pd.DataFrame,
    per_approach: pd.DataFrame,
    per_movement: pd.DataFrame,
    header: str,
    differences: pd.DataFrame | None = None,
) -> str:
    """The comparison as Markdown: what was run, the summary per layout and policy (control delay with the
    half-width of its 95 % interval over the episodes), the layouts' paired differences, the approaches and
    their turning movements."""
    paired = []
    if differences is not None and len(differences):
        paired = [
            "Control delay, each layout minus the first on the same seeds (mean of the per-episode differences, "
            "+- the half-width of its 95 % t-interval):",
            markdown_table(differences),
        ]
    return (
        "\n\n".join(
            [
                header,
                markdown_table(table[SUMMARY_COLUMNS]),
                *paired,
                "Per approach (control delay = SUMO's timeLoss + departDelay of finished trips; HCM level of service; "
                "95th-percentile queue from SUMO's queue output):",
                markdown_table(per_approach),
                "Per approach and turning movement (finished trips):",
                markdown_table(per_movement),
            ]
        )
        + "\n"
    )


EVENT_STYLE = {"collision": ("X", "#d62728", 60), "TTC": ("o", "#ff7f0e", 18), "PET": ("s", "#9467bd", 18),
               "DRAC": ("^", "#1f77b4", 18)}  # fmt: skip
"""Marker, colour and size of each kind of event on a conflict map."""


def conflict_map(events: pd.DataFrame, network, out: Path, title: str) -> None:
    """Draw where collisions and SSM conflicts happened on the network's lanes into the PNG `out`."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from ..io import atomic_write_bytes, figure_png
    from .render import draw_network

    figure, axis = plt.subplots(figsize=(7, 7))
    draw_network(axis, network)
    for kind, (marker, colour, size) in EVENT_STYLE.items():
        rows = events[events["kind"] == kind]
        label = "collision (ours)" if kind == "collision" else f"SSM {kind}"
        axis.scatter(rows["x"], rows["y"], marker=marker, c=colour, s=size, label=f"{label}: {len(rows)}", zorder=6)
    if len(events):  # zoom to where things happened, with the junction in view
        x, y = events["x"], events["y"]
        pad = 30.0
        axis.set_xlim(x.min() - pad, x.max() + pad)
        axis.set_ylim(y.min() - pad, y.max() + pad)
    axis.set_aspect("equal")
    axis.set_xlabel("x [m]")
    axis.set_ylabel("y [m]")
    axis.set_title(title, fontsize=10)
    axis.legend(loc="lower right", fontsize=8)
    atomic_write_bytes(out, figure_png(figure, dpi=100))


def comparison_plot(table: pd.DataFrame, out: Path) -> None:
    """Bars per measure (SR, CR, AV throughput, AV delay, control delay with its 95 % interval as error
    bars, human time loss, SSM conflicts), one group per layout and one bar per policy, into the PNG
    `out`."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from ..io import atomic_write_bytes, figure_png

    measures = [
        ("SR", "SR [%]"),
        ("CR", "CR [%]"),
        ("AV throughput [AV/h]", "AV throughput [AV/h]"),
        ("AV delay [s]", "AV delay vs free flow [s]"),
        ("control delay [s]", "control delay [s] (95 % interval)"),
        ("human time loss [s]", "SUMO drivers' time loss [s]"),
        ("SSM conflicts [1/h]", "SSM conflicts [1/h]"),
    ]
    layouts, policies = list(dict.fromkeys(table["network"])), list(dict.fromkeys(table["policy"]))
    figure, axes = plt.subplots(2, 4, figsize=(17, 7))
    axes[-1, -1].set_visible(False)
    width = 0.8 / len(policies)
    for axis, (column, label) in zip(axes.ravel(), measures, strict=False):
        named = column.replace(" [", " +- [")  # the column of its interval's half-width, where one exists
        interval = named if named != column and named in table else None
        for j, policy in enumerate(policies):
            rows = table[table["policy"] == policy].set_index("network").reindex(layouts)
            error = rows[interval] if interval else None
            axis.bar(np.arange(len(layouts)) + j * width, rows[column], width, yerr=error, capsize=3, label=policy)
        axis.set_xticks(np.arange(len(layouts)) + width * (len(policies) - 1) / 2, layouts, fontsize=8)
        axis.set_ylabel(label)
        axis.set_ylim(bottom=0)
        axis.grid(axis="y", alpha=0.3)
    axes[0, 0].legend(fontsize=8)
    figure.suptitle("layouts under the same demand (bars: mean over the episodes)")
    figure.tight_layout()
    atomic_write_bytes(out, figure_png(figure, dpi=100))


def sweep_heatmaps(sweep: pd.DataFrame, out: Path) -> None:
    """A sweep's heat maps into the PNG `out`: per layout and policy (a column each), the junction's
    control delay [s] and SSM conflicts [1/h] against AV share (x) and demand (y), values written in."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from ..io import atomic_write_bytes, figure_png

    cases = list(dict.fromkeys(zip(sweep["network"], sweep["policy"], strict=True)))
    demands, av_shares = list(dict.fromkeys(sweep["demand"])), sorted(set(sweep["av_share"]))
    measures = [("control delay [s]", "control delay [s]"), ("SSM conflicts [1/h]", "SSM conflicts [1/h]")]
    figure, axes = plt.subplots(2, len(cases), figsize=(4.2 * len(cases), 7), squeeze=False)
    for column, (network, policy) in enumerate(cases):
        rows = sweep[(sweep["network"] == network) & (sweep["policy"] == policy)]
        for row, (measure, label) in enumerate(measures):
            # a point that measured nothing (no trip finished) stays in the grid, blank
            grid = rows.pivot_table(index="demand", columns="av_share", values=measure, dropna=False)
            grid = grid.reindex(index=demands, columns=av_shares)
            axis = axes[row, column]
            image = axis.imshow(grid.to_numpy(dtype=float), cmap="viridis", aspect="auto", origin="lower")
            for (i, j), value in np.ndenumerate(grid.to_numpy(dtype=float)):
                axis.text(j, i, f"{value:.1f}", ha="center", va="center", color="white", fontsize=8)
            axis.set_xticks(range(len(av_shares)), [f"{s:g}" for s in av_shares])
            axis.set_yticks(range(len(demands)), demands)
            axis.set_xlabel("AV share")
            axis.set_ylabel("demand [veh/h per approach]")
            axis.set_title(f"{policy} on {network}: {label}", fontsize=9)
            figure.colorbar(image, ax=axis)
    figure.tight_layout()
    atomic_write_bytes(out, figure_png(figure, dpi=100))
