"""`mach3-sumo compare`: junction layouts side by side under the same demand, in the measures traffic
engineers judge junctions by, computed from SUMO's own outputs of every episode.

Every (layout, policy) runs the same seeds under the same demand: one seeded stream of arrivals, vehicle
for vehicle the same on every layout (`sim.arrivals`), AVs a share of it, the rest SUMO's drivers. As HCM
works, a warm-up (not measured) precedes the analysis period (`trips.Period`); the measures cover the
vehicles that arrived in the period, finished or not (`trips.period_trips`), and the run goes on after it
until they have left or the cap. Per layout and policy:

* the AVs' KPIs (as `evaluate`, over the period's AVs; UR those still driving at the cap), the AVs' mean
  delay against free flow (travel time minus route length / v_max) [s];
* per junction, approach (entry edge) and turning movement: the demand and the flow served [veh/h], the
  vehicles unserved (not out of the network at the run's end) per period, the mean control delay [s] and
  its level of service, the 95th-percentile queue [m] (approaches);
* SUMO's trip statistics of its own drivers (travel time, time loss, waiting time) [s];
* SSM conflicts per hour of the period: vehicle pairs with TTC < 1.5 s, PET < 1.5 s or DRAC > 3 m/s^2.

Levels of service by the Highway Capacity Manual's thresholds (`LOS_UNSIGNALISED`, `LOS_SIGNALISED`; a
layout is signalised when its network has a traffic-light program).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd

from ..results.kpi import KPIS, episode_kpis
from ..results.replications import half_width
from .trips import CONFLICT_TYPES, Period, period_trips, read_conflicts, read_queues

SSM_KINDS = (*dict.fromkeys(CONFLICT_TYPES.values()), "other")
"""The kinds of SSM conflicts counted apart."""

LOS_UNSIGNALISED = ((10.0, "A"), (15.0, "B"), (25.0, "C"), (35.0, "D"), (50.0, "E"))
"""HCM level of service by mean control delay [s] at unsignalised junctions and roundabouts (F above 50 s)."""
JAM_SPACING = 7.5
"""Road a standing car takes in a queue [m]: SUMO's default car, 5 m long with a 2.5 m gap (queues in
vehicles = queues in m / JAM_SPACING)."""
LOS_SIGNALISED = ((10.0, "A"), (20.0, "B"), (35.0, "C"), (55.0, "D"), (80.0, "E"))
"""HCM level of service by mean control delay [s] at signalised junctions (F above 80 s)."""


def level_of_service(delay: float, signalised: bool = False) -> str:
    """HCM level of service (A-F) for a mean control delay [s]; '' for NaN (no vehicle)."""
    if not np.isfinite(delay):
        return ""
    for limit, grade in LOS_SIGNALISED if signalised else LOS_UNSIGNALISED:
        if delay <= limit:
            return grade
    return "F"


def layout_report(
    run_dir: Path, sumo_dir: Path, network, period: Period, max_speed: float, step_length: float
) -> tuple[dict[str, float], pd.DataFrame, pd.DataFrame, pd.DataFrame]:
    """The engineering measures of one (layout, policy) run from its tables (`run_dir`) and SUMO's outputs
    (`sumo_dir`), over the vehicles that arrived in `period`: (summary measures, per-approach table,
    per-movement table, every AV collision and SSM conflict with its position)."""
    episodes = pd.read_csv(run_dir / "episodes.csv")
    trips = period_trips(run_dir, sumo_dir, period, step_length)
    n, hours = len(episodes), len(episodes) * period.length / 3600.0
    queues = pd.concat([read_queues(sumo_dir / f"seed{s}.queue.xml").assign(seed=s) for s in episodes["seed"]])
    queues = queues[period.holds(queues["begin"])]
    conflicts = pd.concat([read_conflicts(sumo_dir / f"seed{s}.ssm.xml").assign(seed=s) for s in episodes["seed"]])
    conflicts = conflicts[period.holds(conflicts["begin"])]
    approaches = flow_table(trips, ["approach", "direction"], n, hours, network.signalised)
    approaches["queue_p95_m"] = [
        float(queues.loc[queues["edge"] == edge, "percentile_m"].max()) if (queues["edge"] == edge).any() else 0.0
        for edge in approaches["approach"]
    ]
    approaches["queue_p95_veh"] = approaches["queue_p95_m"] / JAM_SPACING
    movements = flow_table(trips, ["approach", "direction", "movement"], n, hours, network.signalised)
    vehicles = _period_avs(run_dir, trips)
    succeeded = vehicles[vehicles["outcome"] == "success"]
    length = network.paths.length[[network.route_index[r] for r in succeeded["route"]]]
    av_delay = succeeded["steps"].to_numpy() * step_length - length / max_speed
    humans = trips[(trips["kind"] == "sumo") & trips["finished"]]
    worst = approaches["control_delay_s"].max() if len(approaches) else np.nan
    period_steps = round(period.length / step_length)
    kpis = pd.DataFrame([episode_kpis(vehicles[vehicles["seed"] == s], period_steps) for s in episodes["seed"]])
    summary = {
        **{kpi: float(kpis[kpi].mean()) for kpi in KPIS},
        "demand [veh/h]": len(trips) / hours,
        "served [veh/h]": float(trips["finished"].sum() / hours),
        "unserved [veh/period]": float((~trips["finished"]).sum() / n),
        "AV delay [s]": float(np.mean(av_delay)) if len(av_delay) else float("nan"),
        "control delay [s]": float(trips["control_delay_s"].mean()) if len(trips) else float("nan"),
        "control delay +- [s]": half_width(trips.groupby("seed")["control_delay_s"].mean()),
        "worst approach LOS": level_of_service(worst, network.signalised),
        "human travel time [s]": float(humans["duration"].mean()) if len(humans) else float("nan"),
        "human time loss [s]": float(humans["time_loss"].mean()) if len(humans) else float("nan"),
        "human waiting time [s]": float(humans["waiting_time"].mean()) if len(humans) else float("nan"),
        "SSM conflicts [1/h]": float(len(conflicts) / hours),
        **{f"SSM {kind} [1/h]": float((conflicts["type"] == kind).sum() / hours) for kind in SSM_KINDS},
    }
    collisions = vehicles.loc[vehicles["outcome"] == "collision", ["end_x", "end_y"]]
    events = pd.concat(
        [
            pd.DataFrame({"kind": "collision", "x": collisions["end_x"], "y": collisions["end_y"]}),
            pd.DataFrame({"kind": conflicts["measure"], "x": conflicts["x"], "y": conflicts["y"]}),
        ],
        ignore_index=True,
    )
    return summary, approaches, movements, events


def with_references(
    approaches: pd.DataFrame,
    movements: pd.DataFrame,
    free_flow: Path,
    saturated: Path,
    period: Period,
    step_length: float,
    signalised: bool,
    roundabout: bool,
) -> tuple[pd.DataFrame, pd.DataFrame, float]:
    """The approach and movement tables of a layout and policy with its reference runs' measures joined
    (`runs.reference`; each folder holds a run's tables and `sumo/`): geometric delay from the free-flow
    run, capacity (approaches) and v/c from the saturated one, then graded again (`hcm_grades`); and the
    junction's geometric delay [s]."""
    from .reference import capacities, geometric_delays

    capacity = capacities(saturated, saturated / "sumo", period)
    approaches = approaches.join(geometric_delays(free_flow, free_flow / "sumo", period, step_length, ["approach"]),
                                 on="approach").join(capacity, on="approach")  # fmt: skip
    approaches["v_c"] = approaches["demand_veh_h"] / approaches["capacity_veh_h"]
    keys = ["approach", "movement"]
    movements = movements.join(geometric_delays(free_flow, free_flow / "sumo", period, step_length, keys), on=keys)
    movements = movements.merge(approaches[["approach", "v_c"]], on="approach", how="left")
    junction = float(geometric_delays(free_flow, free_flow / "sumo", period, step_length, []).iloc[0])
    return hcm_grades(approaches, signalised, roundabout), hcm_grades(movements, signalised, roundabout), junction


def hcm_grades(table: pd.DataFrame, signalised: bool, roundabout: bool) -> pd.DataFrame:
    """A flow table (`flow_table`) with `geometric_delay_s` and `v_c` (volume to capacity) joined: its LOS
    graded again, as HCM does, from the control delay less the geometric delay on a roundabout, and F
    wherever the demand exceeds the capacity (v/c > 1); `control_less_geometric_s` beside it."""
    table = table.copy()
    table["control_less_geometric_s"] = table["control_delay_s"] - table["geometric_delay_s"]
    graded = table["control_delay_s"]
    if roundabout:
        graded = table["control_less_geometric_s"].fillna(graded)
    table["LOS"] = [
        "F" if v_c > 1 else level_of_service(delay, signalised)
        for delay, v_c in zip(graded, table["v_c"].fillna(0.0), strict=True)
    ]
    return table


def flow_table(trips: pd.DataFrame, keys: list[str], episodes: int, hours: float, signalised: bool) -> pd.DataFrame:
    """Per group of `keys` of a period's trips (`trips.period_trips`, over `episodes` episodes, `hours` of
    analysis period in all): vehicles, demand and served flow [veh/h], unserved vehicles per period, mean
    control delay [s] (unfinished trips with their delay so far) with the half-width of its 95 % interval
    over the episodes, its level of service, and the mean control delay of the AVs and of SUMO's drivers
    apart [s]."""
    rows = []
    for group, rows_of in trips.groupby(keys, sort=True):
        delay = float(rows_of["control_delay_s"].mean())
        by_kind = rows_of.groupby("kind")["control_delay_s"].mean()
        rows.append(
            {
                **dict(zip(keys, group, strict=True)),
                "vehicles": len(rows_of),
                "demand_veh_h": len(rows_of) / hours,
                "served_veh_h": float(rows_of["finished"].sum() / hours),
                "unserved": float((~rows_of["finished"]).sum() / episodes),
                "control_delay_s": delay,
                "control_delay_pm_s": half_width(rows_of.groupby("seed")["control_delay_s"].mean()),
                "LOS": level_of_service(delay, signalised),
                "av_delay_s": float(by_kind.get("av", np.nan)),
                "sumo_delay_s": float(by_kind.get("sumo", np.nan)),
            }
        )
    return pd.DataFrame(rows, columns=[*keys, *FLOW_COLUMNS])


FLOW_COLUMNS = ["vehicles", "demand_veh_h", "served_veh_h", "unserved", "control_delay_s", "control_delay_pm_s",
                "LOS", "av_delay_s", "sumo_delay_s"]  # fmt: skip
"""The columns of `flow_table` after its keys."""
REFERENCE_COLUMNS = ["geometric_delay_s", "control_less_geometric_s"]
"""The columns `with_references` adds to both tables (approaches also get capacity_veh_h, both v_c)."""


def _period_avs(run_dir: Path, trips: pd.DataFrame) -> pd.DataFrame:
    """The records (vehicles.csv, with each episode's seed) of the AVs that arrived in the period."""
    episodes = pd.read_csv(run_dir / "episodes.csv")
    vehicles = pd.read_csv(run_dir / "vehicles.csv")
    vehicles["seed"] = vehicles["episode"].map(dict(zip(episodes["episode"], episodes["seed"], strict=True)))
    avs = trips.loc[trips["kind"] == "av", ["seed", "id"]].rename(columns={"id": "vehicle_id"})
    return vehicles.merge(avs, on=["seed", "vehicle_id"])


def delay_per_episode(run_dir: Path, sumo_dir: Path, period: Period, step_length: float) -> pd.Series:
    """Mean control delay [s] of the vehicles that arrived in `period`, per seed's episode (indexed by
    seed): the measure `--episodes auto` and the layouts' paired differences go by."""
    trips = period_trips(Path(run_dir), Path(sumo_dir), period, step_length)
    return trips.groupby("seed")["control_delay_s"].mean().astype(float)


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


SUMMARY_COLUMNS = ["network", "policy", "SR", "CR", "TR", "UR", "demand [veh/h]", "served [veh/h]",
                   "unserved [veh/period]", "AV delay [s]", "control delay [s]", "control delay +- [s]",
                   "geometric delay [s]", "worst approach LOS", "max v/c", "human time loss [s]",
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
                "Per approach, vehicles that arrived in the analysis period (control delay = time lost against "
                "the ideal speed + time from arrival to entry, unfinished trips with their delay so far; HCM "
                "level of service; unserved: not out of the network at the run's end, per period; "
                "95th-percentile queue from SUMO's queue output):",
                markdown_table(per_approach),
                "Per approach and turning movement:",
                markdown_table(per_movement),
            ]
        )
        + "\n"
    )
