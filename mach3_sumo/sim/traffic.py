"""Demand: the AV vehicle type and routes, background flows, and where AVs are placed and re-inserted."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from xml.sax.saxutils import quoteattr

import numpy as np

from ..config import VehicleConfig
from ..io import atomic_write_text
from .network import Network, data_dir

AV_TYPE = "av"
"""SUMO vehicle type of the autonomous vehicles."""
BACKGROUND_TYPE = "human"
"""SUMO vehicle type of the background traffic (SUMO's default passenger car: 5 m x 1.8 m)."""
FLOW_END = 1e6
"""Background flows run until the simulation stops [s]."""
MIN_GAP = 2.5
"""SUMO's gap between standing vehicles of the AV type [m] (minGap of its vType)."""


def av_routes_xml(network: Network, vehicle: VehicleConfig) -> str:
    """The AV vehicle type and one SUMO route per entry->exit route of the network, as XML text."""
    lines = [
        '<?xml version="1.0" encoding="UTF-8"?>',
        f"<!-- AV demand for {network.path.name}: every connected entry->exit route (no U-turns). -->",
        "<!-- Written by `mach3-sumo net build`; do not edit by hand. -->",
        "<routes>",
        f'    <vType id="{AV_TYPE}" vClass="passenger" length="{vehicle.length}" width="{vehicle.width}" '
        f'maxSpeed="{vehicle.max_speed}" accel="{vehicle.max_accel}" decel="{vehicle.max_decel}" '
        f'emergencyDecel="{vehicle.max_decel}" minGap="{MIN_GAP}" color="0,160,255"/>',
    ]
    for route in network.routes:
        lines.append(f"    <route id={quoteattr(route.id)} edges={quoteattr(' '.join(route.edges))}/>")
    lines.append("</routes>")
    return "\n".join(lines) + "\n"


def approaches(network: Network) -> list[str]:
    """The network's approaches: the entry edges of its routes, in id order (the order of `demand`)."""
    return sorted({route.entry for route in network.routes})


def approach_rates(network: Network, demand: tuple[float, ...]) -> dict[str, float]:
    """{entry edge: veh/h} from one rate for every approach or one per approach; ValueError naming the
    approaches when the count does not fit."""
    entries = approaches(network)
    if len(demand) == 1:
        return dict.fromkeys(entries, float(demand[0]))
    if len(demand) != len(entries):
        raise ValueError(
            f"demand: {len(demand)} rates for the {len(entries)} approaches of {network.name} "
            f"({', '.join(entries)}): give one rate, or one per approach in that order"
        )
    return {entry: float(rate) for entry, rate in zip(entries, demand, strict=True)}


def background_xml(network: Network, veh_per_hour: float | dict[str, float]) -> str:
    """SUMO flows of background cars: `veh_per_hour` per entry (or {entry: veh/h}), split evenly over its
    exits."""
    lines = [
        '<?xml version="1.0" encoding="UTF-8"?>',
        "<routes>",
        f'    <vType id="{BACKGROUND_TYPE}" vClass="passenger" color="200,200,200"/>',
    ]
    per_entry: dict[str, list] = {}
    for route in network.routes:
        per_entry.setdefault(route.entry, []).append(route)
    for entry, routes in per_entry.items():
        total = veh_per_hour.get(entry, 0.0) if isinstance(veh_per_hour, dict) else veh_per_hour
        if total <= 0:
            continue
        rate = total / len(routes)
        for route in routes:
            lines.append(
                f'    <flow id={quoteattr("bg_" + route.id)} type="{BACKGROUND_TYPE}" route={quoteattr(route.id)} '
                f'begin="0" end="{FLOW_END:g}" vehsPerHour="{rate:.6g}" departLane="best" '
                f'departPos="base" departSpeed="max"/>'
            )
    lines.append("</routes>")
    return "\n".join(lines) + "\n"


def route_files(
    network: Network,
    vehicle: VehicleConfig,
    background: float | dict[str, float],
    workdir: Path,
    keep_type: bool = False,
) -> list[Path]:
    """Route files for one run: the shipped AV demand of a bundled network when it is current, else one
    written to `workdir`; plus background flows where `background` > 0 [veh/h per entry, or {entry:
    veh/h}] (with `keep_type`, the background vehicle type even without flows)."""
    demand = av_routes_xml(network, vehicle)
    shipped = data_dir("routes") / f"{network.name}.rou.xml"
    if (
        network.path.resolve() == (data_dir("networks") / f"{network.name}.net.xml").resolve()
        and shipped.exists()
        and shipped.read_text() == demand
    ):
        files = [shipped]
    else:
        files = [workdir / f"{network.name}.rou.xml"]
        atomic_write_text(files[0], demand)
    if (max(background.values(), default=0.0) if isinstance(background, dict) else background) > 0 or keep_type:
        files.append(workdir / f"{network.name}.background.rou.xml")
        atomic_write_text(files[-1], background_xml(network, background))
    return files


@dataclass(frozen=True)
class Placement:
    """Where one AV is queued for insertion."""

    route: int
    """Index into `network.routes`."""
    lane: int
    """Entry-edge lane index."""
    pos: float | str
    """Front-bumper position on the entry lane [m], or `base` (at the lane start)."""
    speed: float | str
    """Insertion speed [m/s], or `desired` (SUMO waits until that speed is safe)."""


class Demand:
    """Draws AV routes and positions, reproducibly for a seed.

    At reset the AVs stand still at distinct slots along the entry lanes (every `spawn_gap` m from
    `spawn_start`, up to 20 m before the junction), each on the entry lane of its route; AVs beyond the
    number of slots, and every re-inserted AV, queue at the start of their entry lane and enter at v_max
    when SUMO finds room, as SUMO's insertion does.
    """

    def __init__(self, network: Network, spawn_start: float, spawn_gap: float, vehicle_length: float = 4.5):
        self.network = network
        self.slots: list[tuple[int, float]] = []  # (entry-lane index, front position [m])
        self.slot_routes: list[np.ndarray] = []
        by_lane: dict[tuple[str, int], list[int]] = {}
        for i, route in enumerate(network.routes):
            by_lane.setdefault((route.entry, route.entry_lane), []).append(i)
        self.capacity = 0
        """AVs the entry lanes of the routes hold bumper to bumper (SUMO's minGap apart): the most AVs a
        run may ask for (more could never all stand ready to enter)."""
        for (entry, lane_index), routes in by_lane.items():
            length = network.net.getEdge(entry).getLength()
            self.capacity += int(length // (vehicle_length + MIN_GAP))
            for pos in np.arange(spawn_start, length - 20.0, spawn_gap):
                self.slots.append((lane_index, float(pos)))
                self.slot_routes.append(np.array(routes))

    def reset_placements(self, count: int, rng: np.random.Generator) -> list[Placement]:
        """`count` placements: distinct slots first, the rest queued at the entries."""
        chosen = rng.permutation(len(self.slots))[: min(count, len(self.slots))]
        placements = [
            Placement(int(rng.choice(self.slot_routes[k])), self.slots[k][0], self.slots[k][1], 0.0) for k in chosen
        ]
        placements += [self.reinsertion(rng) for _ in range(count - len(placements))]
        return placements

    def reinsertion(self, rng: np.random.Generator) -> Placement:
        """A new AV on a uniformly drawn route, queued at the start of its entry lane."""
        route = int(rng.integers(len(self.network.routes)))
        return Placement(route, self.network.routes[route].entry_lane, "base", "desired")
