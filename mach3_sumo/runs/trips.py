"""The trips of a demand's episodes: SUMO's outputs read (tripinfo, queues, SSM) and the episode's arrivals
(`sim.arrivals`), joined into one row per vehicle that arrived in the analysis period, finished or not,
with its control delay.

Control delay of a vehicle = the time it lost against driving its route at its ideal speed (SUMO's
timeLoss) + the time from its arrival to its entry into the network (SUMO's departure minus the arrival
time: SUMO's departDelay for its drivers; for an AV also the wait for a decision step and a slot). A vehicle
still in the network when the run ended is unfinished, with its delay so far (a lower bound); one that never
entered waited from its arrival to the run's end.
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from pathlib import Path
from typing import NamedTuple

import numpy as np
import pandas as pd

TTC_LIMIT, PET_LIMIT, DRAC_LIMIT = 1.5, 1.5, 3.0
"""SSM conflict thresholds: time to collision [s], post-encroachment time [s], deceleration rate to avoid
a crash [m/s^2]."""


CONFLICT_TYPES = {
    **dict.fromkeys((1, 2, 3, 18), "rear-end"),
    **dict.fromkeys((4, 5, 6, 7, 8, 19), "merging"),
    **dict.fromkeys(range(9, 18), "crossing"),
}
"""SUMO's SSM encounter type codes (`MSDevice_SSM::EncounterType`) by kind: following (rear-end), on
adjacent lanes or merging paths (merging, lane changes among them), crossing paths or a shared conflict area
(crossing); any other code is `other`."""


class Period(NamedTuple):
    """The analysis period of HCM: a warm-up, not measured, then the period measured."""

    warmup: float
    """Warm-up from the episode start [s]."""
    length: float
    """Analysis period [s]."""

    def holds(self, time: pd.Series) -> pd.Series:
        """Which times [s] lie in the analysis period."""
        return (time >= self.warmup) & (time < self.warmup + self.length)


def read_tripinfo(path: str | Path) -> pd.DataFrame:
    """SUMO's tripinfo file -> one row per vehicle: id, vtype, approach (the edge it departed on), exit (the
    edge it arrived on, '' unfinished), depart, arrival (-1 unfinished), duration, time_loss, waiting_time,
    depart_delay [s], finished. A vehicle SUMO found no room for, taken back and offered again (an AV), is
    its last row."""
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
    return pd.DataFrame(rows, columns=_TRIP_COLUMNS).drop_duplicates("id", keep="last")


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
    breached a threshold: the pair, when the encounter began [s], the measure (TTC, PET or DRAC, the first
    breached in that order), its value, where [m], and the kind of encounter then (`CONFLICT_TYPES`)."""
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
                begin = float(conflict.get("begin"))
                kind = CONFLICT_TYPES.get(int(float(element.get("type", "-1"))), "other")
                rows.append({"a": pair[0], "b": pair[1], "begin": begin, "measure": measure, "value": value,
                             "x": x, "y": y, "type": kind})  # fmt: skip
                break
    return pd.DataFrame(rows, columns=["a", "b", "begin", "measure", "value", "x", "y", "type"])


def period_trips(run_dir: Path, sumo_dir: Path, period: Period, step_length: float) -> pd.DataFrame:
    """Every vehicle that arrived in `period`, over the episodes of the run in `run_dir` (its episodes.csv:
    seeds and lengths) with SUMO's outputs in `sumo_dir`: its arrival (`sim.arrivals` columns), seed, whether
    it entered and finished, its control delay [s] (module docstring), SUMO's duration, time loss and waiting
    time [s] (NaN where it never entered)."""
    episodes = pd.read_csv(run_dir / "episodes.csv")
    tables = []
    for seed, steps in zip(episodes["seed"], episodes["steps"], strict=True):
        arrivals = pd.read_csv(sumo_dir / f"seed{seed}.arrivals.csv")
        arrivals = arrivals[period.holds(arrivals["time_s"])]
        trips = read_tripinfo(sumo_dir / f"seed{seed}.tripinfo.xml").drop(columns=["approach"])
        joined = arrivals.merge(trips, on="id", how="left")
        entered = joined["depart"].fillna(-1.0) >= 0
        finished = entered & joined["finished"].fillna(False).astype(bool)
        delay = joined["time_loss"] + joined["depart"] - joined["time_s"]
        joined["control_delay_s"] = np.where(entered, delay, steps * step_length - joined["time_s"])
        tables.append(joined.assign(seed=seed, entered=entered, finished=finished))
    columns = ["seed", "id", "time_s", "kind", "approach", "direction", "movement", "route", "entered", "finished",
               "control_delay_s", "duration", "time_loss", "waiting_time"]  # fmt: skip
    return pd.concat(tables, ignore_index=True)[columns] if tables else pd.DataFrame(columns=columns)
