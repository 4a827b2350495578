"""The priority rule for our AVs: an AV that enters a junction on a minor link gives way to SUMO's vehicles
on the links SUMO's right-of-way table puts before its own, read every SUMO step; the junctions it entered
while it had to give way are counted. AV-AV negotiation stays the HLL's."""

from __future__ import annotations

import numpy as np

from ..config import VehicleConfig
from .bridge import SumoBridge
from .netfile import internal_lane_node
from .network import Network
from .signals import COMFORT_DECEL, STOP_MARGIN

PRIORITY_GAP = 4.0
"""An AV on a minor link gives way while a SUMO vehicle on the priority road reaches the junction within
this time [s] (at its present speed), or is in it."""
PRIORITY_CONFLICT = 2.0
"""An AV that enters a junction from a minor link while a SUMO vehicle on the priority road is less than this
from it [s] counts a priority violation (that vehicle must brake for it)."""
PRIORITY_LOOKAHEAD = 15.0
"""An AV starts to look for priority traffic this far [m] beyond its comfortable stopping distance."""
PRIORITY_RADIUS = 80.0
"""SUMO vehicles within this distance [m] of the junction are asked which link they approach."""
SAME_JUNCTION = 2.0
"""A light's stop line this close [m] to the next junction's entry is that junction's."""


class Priority:
    """Per slot, the last reading of the AV's give-way obligation, and the junctions it entered against it.

    Args:
        n: slots.
        network: the network (its junctions' right-of-way tables).
        vehicle: our AV (its length and rear axle to front bumper [m]).
        bridge: the SUMO bridge SUMO's vehicles' next links are read through.
    """

    def __init__(self, n: int, network: Network, vehicle: VehicleConfig, bridge: SumoBridge):
        self.network, self.vehicle, self.bridge = network, vehicle, bridge
        self.runs = np.zeros(n, dtype=np.int64)
        """Junctions each AV entered from a minor link while it had to give way (to a SUMO vehicle on the
        priority road arriving within PRIORITY_GAP, or in the junction)."""
        self._must_yield = np.zeros(n, dtype=bool)
        self._yielding = np.zeros(n, dtype=bool)
        self._junction_distance = np.full(n, np.inf)
        """Last reading per slot: it had to give way, it was stopping for that, and its front bumper's
        distance to the next junction [m]."""

    def enter(self, k: int) -> None:
        """A new AV in slot k: no junction ahead read yet, no obligation, no violation."""
        self.runs[k], self._junction_distance[k] = 0, np.inf
        self._must_yield[k] = self._yielding[k] = False

    def read(
        self,
        slots: np.ndarray,
        route: np.ndarray,
        s: np.ndarray,
        speed: np.ndarray,
        background: dict[str, tuple[float, float]],
        background_pose: np.ndarray,
        stop_line: np.ndarray,
        junction: tuple[np.ndarray, np.ndarray],
        minor_green: tuple[np.ndarray, np.ndarray] | None = None,
    ) -> None:
        """Each active AV (`slots`, with their routes, rear-axle arc lengths [m] and speeds [m/s])
        approaching a junction on a minor link gives way to SUMO's vehicles (`background`, with their
        `background_pose` rows) on the links that SUMO's right-of-way table puts before its own (the
        priority road, a roundabout's ring going past the entry): while one of them reaches the junction
        within PRIORITY_GAP, or a SUMO vehicle is in it on a crossing link, the junction's entry is the AV's
        stop line (the nearer of it and the one already in `stop_line`). An AV that meets the obligation
        too close to stop comfortably, or that has taken a gap and is moving into the junction, goes on. An
        AV that enters while such a vehicle is less than PRIORITY_CONFLICT from the junction counts a
        priority violation. `junction`: per slot of `slots`, the distance from its front bumper to its next
        junction [m] and whether it enters it on a minor link (`Network.next_junction`). `minor_green`: per
        slot of `slots`, whether its next light shows a minor green (SUMO's g) and the distance from its
        front bumper to that light's line [m]: a link entered on a minor green is a minor link, as at a
        junction without lights."""
        if not background:  # nobody to give way to (our own protocol without SUMO's drivers): no cost
            self._must_yield[:] = self._yielding[:] = False
            self._junction_distance[:] = 0.0  # no entry counts until a reading with SUMO's drivers
            return
        if not len(slots):
            return
        s_front = s + self.vehicle.rear_to_front
        distance, minor = junction
        if minor_green is not None:
            green, light = minor_green
            both = np.isfinite(light) & np.isfinite(distance)  # (no light or no junction ahead: inf)
            apart = np.subtract(light, distance, out=np.full(len(light), np.inf), where=both)
            minor = minor | (green & (np.abs(apart) < SAME_JUNCTION))
        braking = speed**2 / (2.0 * COMFORT_DECEL)
        entered = minor & (distance <= 0.0) & (self._junction_distance[slots] > 0.0)
        watch = minor & (distance > 0.0) & (distance < braking + PRIORITY_LOOKAHEAD)
        self._junction_distance[slots] = distance
        approach, inside = np.full(len(slots), np.inf), np.zeros(len(slots), dtype=bool)
        asked = watch | entered
        if asked.any():
            lanes = self.network.next_junction_lane(route[asked], s_front[asked])
            arrival = self._arrivals(set(lanes.tolist()), background, background_pose)
            approach[asked] = [arrival.get(lane, (np.inf, False))[0] for lane in lanes]
            inside[asked] = [arrival.get(lane, (np.inf, False))[1] for lane in lanes]
        self.runs[slots] += entered & (approach < PRIORITY_CONFLICT)
        # one that took a gap (no obligation at the last reading) and is within its braking distance plus a
        # car's length goes on, as does one that meets the obligation too close to stop comfortably; one
        # already stopping for it keeps stopping (its plan may brake harder than COMFORT_DECEL near the line)
        taken = ~self._must_yield[slots] & (distance < braking + self.vehicle.length)
        must = watch & ((approach < PRIORITY_GAP) | inside) & ~taken
        obey = must & ((distance >= braking) | self._yielding[slots])
        self._must_yield[slots], self._yielding[slots] = must, obey
        line = np.where(obey, s + distance - STOP_MARGIN, np.inf)
        stop_line[slots] = np.minimum(stop_line[slots], line)

    def _arrivals(
        self, lanes: set[str], background: dict[str, tuple[float, float]], background_pose: np.ndarray
    ) -> dict[str, tuple[float, bool]]:
        """Per AV link into a junction (its internal lane, of `lanes`): the soonest a SUMO vehicle on a link
        it must give way to reaches the junction [s] (at its speed; SUMO's right-of-way table, so a car
        leaving a roundabout at this entry does not count), and whether a SUMO vehicle is in the junction
        on a link that crosses it; from SUMO's next links of the vehicles within PRIORITY_RADIUS of it."""
        network = self.network
        nodes = {internal_lane_node(lane) for lane in lanes}
        centres = np.array([network.net.getNode(node).getCoord()[:2] for node in nodes])
        gap = np.linalg.norm(background_pose[:, None, :2] - centres[None, :, :], axis=2).min(axis=1)
        ids = [vid for vid, near in zip(background, gap < PRIORITY_RADIUS, strict=True) if near]
        speeds = {vid: float(background_pose[k, 3]) for k, vid in enumerate(background)}
        arrival = dict.fromkeys(lanes, (np.inf, False))
        for vid, (lane, position, internal) in zip(ids, self.bridge.approaches(ids), strict=True):
            if lane.startswith(":"):
                for mine in lanes:
                    if network.crosses(mine, lane):
                        arrival[mine] = (arrival[mine][0], True)
            elif internal:
                time = (network.net.getLane(lane).getLength() - position) / max(speeds[vid], 0.1)
                for mine in lanes:
                    if time < arrival[mine][0] and network.gives_way(mine, internal):
                        arrival[mine] = (time, arrival[mine][1])
        return arrival
