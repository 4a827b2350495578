"""The two reference runs of a layout and policy that HCM's measures need beside the comparison itself: a
free-flow run (the same demand's movements at FREE_FLOW veh/h in all: each vehicle nearly alone) whose
control delay per movement is the geometric delay (slowing down for the junction's shape, a roundabout's
ring), and a saturated run (every approach with demand at SATURATED veh/h, the same movements) whose flow
out of each approach during the period is its capacity."""

from __future__ import annotations

import dataclasses
from pathlib import Path

import pandas as pd

from ..config import Config
from .trips import Period, period_trips, read_tripinfo

FREE_FLOW = 120.0
"""Demand of the free-flow run, in all [veh/h]: one vehicle every 30 s on the junction."""
SATURATED = 3000.0
"""Demand of the saturated run on every approach with demand [veh/h]: above what two lanes discharge."""


def free_flow_config(config: Config) -> Config:
    """`config` with its demand scaled to FREE_FLOW veh/h in all (its movements' shares kept)."""
    sim = config.sim
    if sim.turning_counts:
        total = sum(rate for *_, rate in sim.turning_counts)
        counts = tuple((a, m, rate * FREE_FLOW / total) for a, m, rate in sim.turning_counts)
        return _with_sim(config, turning_counts=counts)
    total = sum(sim.demand) if len(sim.demand) > 1 else sim.demand[0] * len(_approaches(config))
    return _with_sim(config, demand=tuple(rate * FREE_FLOW / total if total > 0 else 0.0 for rate in sim.demand))


def saturated_config(config: Config) -> Config:
    """`config` with every approach that has demand at SATURATED veh/h (its movements' shares kept)."""
    sim = config.sim
    if sim.turning_counts:
        totals: dict[str, float] = {}
        for approach, _, rate in sim.turning_counts:
            totals[approach] = totals.get(approach, 0.0) + rate
        counts = tuple(
            (a, m, rate * SATURATED / totals[a] if totals[a] > 0 else 0.0) for a, m, rate in sim.turning_counts
        )
        return _with_sim(config, turning_counts=counts)
    return _with_sim(config, demand=tuple(SATURATED if rate > 0 else 0.0 for rate in sim.demand))


def _with_sim(config: Config, **changes) -> Config:
    return dataclasses.replace(config, sim=dataclasses.replace(config.sim, **changes)).validate()


def _approaches(config: Config) -> list[str]:
    from ..sim.network import Network, resolve_net
    from ..sim.traffic import approaches

    return approaches(Network(resolve_net(config.sim.net)))


def geometric_delays(run_dir: Path, sumo_dir: Path, period: Period, step_length: float, keys: list[str]) -> pd.Series:
    """Per group of `keys` (`approach`, `movement`; none: the junction, one value) of the free-flow run in
    `run_dir`: the mean control delay [s] of its period's vehicles, the geometric delay (named
    `geometric_delay_s`)."""
    trips = period_trips(run_dir, sumo_dir, period, step_length)
    if not keys:
        return pd.Series([trips["control_delay_s"].mean()], name="geometric_delay_s")
    return trips.groupby(keys)["control_delay_s"].mean().rename("geometric_delay_s")


def capacities(run_dir: Path, sumo_dir: Path, period: Period) -> pd.Series:
    """Per approach (entry edge) of the saturated run in `run_dir`: the vehicles that left the network in
    `period` per hour of it, its capacity (named `capacity_veh_h`)."""
    episodes = pd.read_csv(run_dir / "episodes.csv")
    trips = pd.concat([read_tripinfo(sumo_dir / f"seed{seed}.tripinfo.xml") for seed in episodes["seed"]])
    out = trips[trips["finished"] & period.holds(trips["arrival"])]
    hours = len(episodes) * period.length / 3600.0
    return (out.groupby("approach").size() / hours).rename("capacity_veh_h")
