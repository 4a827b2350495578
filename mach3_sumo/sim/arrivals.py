"""The arrivals of a demand: one seeded stream of vehicles, each with its arrival time, approach, turning
movement and whether it is an AV, drawn without reference to a layout's edge ids, so that two layouts of one
junction (their approaches named by compass point, `sim.movements`) get the same vehicles, vehicle for
vehicle (common random numbers); then placed on each layout's routes."""

from __future__ import annotations

import zlib
from collections import Counter
from dataclasses import dataclass

import numpy as np
import pandas as pd

from .movements import approach_direction, movement
from .network import Network
from .traffic import approach_rates, approaches

MOVEMENTS = ("left", "through", "right", "u")
"""Turning movements, in the order an approach's routes are numbered (so a draw picks alike in two layouts)."""
ANY_MOVEMENT = ""
"""The movement of a rate given per approach only: any route of the approach, drawn uniformly."""
ARRIVAL_COLUMNS = ["id", "time_s", "kind", "approach", "direction", "movement", "route"]
"""The columns of an episode's arrivals table (`arrivals_table`)."""


@dataclass(frozen=True)
class Arrival:
    """One vehicle of a demand, before a layout is chosen."""

    time: float
    """Arrival time [s from the episode start], to the millisecond."""
    approach: str
    """Approach key: the compass point of the entry (`approach_keys`)."""
    movement: str
    """Turning movement (MOVEMENTS), or ANY_MOVEMENT."""
    pick: float
    """Uniform in [0, 1): which of the approach's routes of that movement."""
    draw: float
    """Uniform in [0, 1): the vehicle is an AV when this is below the AV share."""


def draw_arrivals(rates: dict[tuple[str, str], float], duration: float, seed: int) -> list[Arrival]:
    """Poisson streams of `rates` {(approach key, movement): veh/h} over `duration` [s], in time order. Each
    stream draws from a generator of its own (seeded by `seed`, the approach and the movement), so one
    stream is the same whichever others a layout has."""
    arrivals = []
    for (approach, turn), rate in sorted(rates.items()):
        if rate <= 0:
            continue
        rng = np.random.default_rng([seed, zlib.crc32(approach.encode()), zlib.crc32(turn.encode())])
        count = rng.poisson(rate / 3600.0 * duration)
        times = np.round(np.sort(rng.uniform(0.0, duration, count)), 3)  # a Poisson process, given its count
        picks, draws = rng.uniform(size=count), rng.uniform(size=count)
        for t, p, d in zip(times, picks, draws, strict=True):
            arrivals.append(Arrival(float(t), approach, turn, float(p), float(d)))
    arrivals.sort(key=lambda a: (a.time, a.approach, a.movement))
    return arrivals


def approach_keys(network: Network) -> dict[str, str]:
    """{entry edge: approach key}: the compass point its traffic comes from, numbered from the second entry
    (in id order) that shares one (`N`, `N2`)."""
    keys, seen = {}, Counter()
    for edge in approaches(network):
        direction = approach_direction(network.net, edge)
        seen[direction] += 1
        keys[edge] = direction if seen[direction] == 1 else f"{direction}{seen[direction]}"
    return keys


def route_movements(network: Network) -> list[tuple[str, str]]:
    """(approach key, movement) of each of the network's routes, in `network.routes` order."""
    keys = approach_keys(network)
    return [(keys[route.entry], movement(network.net, route.entry, route.exit)) for route in network.routes]


def demand_rates(
    network: Network, demand: tuple[float, ...], counts: tuple[tuple[str, str, float], ...] = ()
) -> dict[tuple[str, str], float]:
    """{(approach key, movement): veh/h} of a demand: per approach (`demand`, as `approach_rates` reads it)
    with ANY_MOVEMENT, or a turning-count table `counts` of (approach, movement, veh/h) rows. ValueError
    naming the first row the layout lacks (its line in a CSV file with a header: row index + 2)."""
    if not counts:
        keys = approach_keys(network)
        return {(keys[edge], ANY_MOVEMENT): rate for edge, rate in approach_rates(network, demand).items()}
    present = set(route_movements(network))
    rates: dict[tuple[str, str], float] = {}
    for row, (approach, turn, rate) in enumerate(counts):
        if (approach, turn) not in present:
            has = ", ".join(sorted(t for a, t in present if a == approach)) or "none: its approaches are " + ", ".join(
                sorted({a for a, _ in present})
            )
            raise ValueError(
                f"line {row + 2} ({approach},{turn},{rate:g}): {network.name} has no {turn} movement from the "
                f"{approach} approach (it has {has})"
            )
        rates[(approach, turn)] = rates.get((approach, turn), 0.0) + rate
    return rates


def place(arrivals: list[Arrival], network: Network, av_share: float) -> pd.DataFrame:
    """The arrivals on `network`'s routes: one row per vehicle (ARRIVAL_COLUMNS): its id (`av<k>` or
    `sumo<k>`, k its place in the stream), arrival time [s], kind (`av` when its draw is below `av_share`,
    else `sumo`), entry edge, approach key, the movement of its route, and the route's index."""
    movements = route_movements(network)
    order = sorted(range(len(movements)), key=lambda i: (MOVEMENTS.index(movements[i][1]), network.routes[i].id))
    choices: dict[tuple[str, str], list[int]] = {}
    for i in order:
        approach, turn = movements[i]
        choices.setdefault((approach, turn), []).append(i)
        choices.setdefault((approach, ANY_MOVEMENT), []).append(i)
    rows = []
    for k, arrival in enumerate(arrivals):
        routes = choices[(arrival.approach, arrival.movement)]
        route = routes[min(int(arrival.pick * len(routes)), len(routes) - 1)]
        kind = "av" if arrival.draw < av_share else "sumo"
        entry = network.routes[route].entry
        rows.append((f"{kind}{k}", arrival.time, kind, entry, arrival.approach, movements[route][1], route))
    return pd.DataFrame(rows, columns=ARRIVAL_COLUMNS)
