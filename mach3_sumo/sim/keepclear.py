"""Keep the junction clear: an AV does not enter a junction (signalised or not) while the lane beyond it on
its route has no room for it, as SUMO's drivers do not; read every SUMO step into each AV's stop line."""

from __future__ import annotations

import numpy as np

from ..config import VehicleConfig
from .bridge import SumoBridge
from .network import Network
from .signals import COMFORT_DECEL, STOP_MARGIN

KEEP_CLEAR_GAP = 2.5
"""Room beyond its own length [m] an AV needs on the lane past a junction (SUMO's default minGap)."""
KEEP_CLEAR_TIME = 2.0
"""The last vehicle on that lane counts as this much [s] farther on at its present speed: a lane whose
traffic moves makes room before the AV gets there."""
KEEP_CLEAR_LOOKAHEAD = 15.0
"""An AV starts to look at the lane past the next junction this far [m] beyond its comfortable stopping
distance."""


def exit_lanes(network: Network) -> np.ndarray:
    """(routes, lanes) per route lane: the first lane that is not a junction's (internal) lane after the
    next junction from that lane on, the junction it is in for an internal lane; '' past the last junction
    and where the route enters that junction from a roundabout's ring (the ring's traffic goes on: on a
    circuit, waiting for room on the lane ahead waits on itself, and a full ring locked for good)."""
    ring = {edge for roundabout in network.net.getRoundabouts() for edge in roundabout.getEdges()}
    table = np.full(network.route_lane_ids.shape, "", dtype=object)
    for i, route in enumerate(network.routes):
        internal = [lane.startswith(":") for lane in route.lanes]
        for k in range(len(route.lanes)):
            junction = next((j for j in range(k, len(internal)) if internal[j]), None)
            if (
                junction is None
                or junction == 0
                or network.net.getLane(route.lanes[junction - 1]).getEdge().getID() in ring
            ):
                continue
            after = next((j for j in range(junction, len(internal)) if not internal[j]), None)
            if after is not None:
                table[i, k] = route.lanes[after]
    return table


class KeepClear:
    """Per slot, the last reading of whether the lane past the AV's next junction is full.

    Args:
        n: slots.
        network: the network (its routes' lanes).
        vehicle: our AV (its length and rear axle to front bumper [m]).
        bridge: the SUMO bridge the lanes' vehicles are read through.
    """

    def __init__(self, n: int, network: Network, vehicle: VehicleConfig, bridge: SumoBridge):
        self.network, self.vehicle, self.bridge = network, vehicle, bridge
        self.exit_lane = exit_lanes(network)
        self.feeders = feeder_lanes(network)
        self._must_wait = np.zeros(n, dtype=bool)
        self._waiting = np.zeros(n, dtype=bool)
        """Last reading per slot: the lane past its next junction was full, and it was stopping for that."""

    def enter(self, k: int) -> None:
        """A new AV in slot k: no reading yet."""
        self._must_wait[k] = self._waiting[k] = False

    def read(self, slots, route, s, speed, stop_line, distance: np.ndarray) -> None:
        """Each active AV (`slots`, with their routes, rear-axle arc lengths [m], speeds [m/s] and the
        distances from their front bumpers to their next junction [m], `Network.next_junction`) that
        approaches a junction (its front within its comfortable stopping distance + KEEP_CLEAR_LOOKAHEAD)
        whose lane beyond has less room than its length + KEEP_CLEAR_GAP stops at the junction's entry (the
        nearer of it and the line already in `stop_line`). Room: from the lane's start to the rear of its
        last vehicle (the whole lane when empty), less the length + KEEP_CLEAR_GAP of every vehicle on the
        junction's lanes that lead into it, each vehicle KEEP_CLEAR_TIME farther on at its speed. An AV that
        finds the lane full too close to stop comfortably, or that went on at the last reading and is within
        its braking distance plus a car's length, goes on (it is already committed)."""
        if not len(slots):
            return
        length = self.vehicle.length
        braking = speed**2 / (2.0 * COMFORT_DECEL)
        watch = (distance > 0.0) & (distance < braking + KEEP_CLEAR_LOOKAHEAD)
        room = np.full(len(slots), np.inf)
        rows = np.flatnonzero(watch)
        if len(rows):
            on = self.network.lane_on_path(route[rows], s[rows] + self.vehicle.rear_to_front)
            exits = self.exit_lane[route[rows], on].tolist()
            lanes = set(exits) - {""}
            asked = lanes | {feeder for lane in lanes for feeder in self.feeders.get(lane, ())}
            vehicles = self.bridge.lane_vehicles(sorted(asked)) if lanes else {}
            free = {lane: self._room(lane, vehicles) for lane in lanes}
            room[rows] = [free.get(lane, np.inf) for lane in exits]
        must = watch & (room < length + KEEP_CLEAR_GAP)
        must &= ~(~self._must_wait[slots] & (distance < braking + length))
        obey = must & ((distance >= braking) | self._waiting[slots])
        self._must_wait[slots], self._waiting[slots] = must, obey
        line = np.where(obey, s + distance - STOP_MARGIN, np.inf)
        stop_line[slots] = np.minimum(stop_line[slots], line)

    def _room(self, lane: str, vehicles: dict[str, list[tuple[float, float, float]]]) -> float:
        """Free length [m] at the start of `lane` (see `read`), from each lane's (front position [m],
        length [m], speed [m/s]) of its vehicles."""
        on_lane = vehicles.get(lane, [])
        if on_lane:
            front, size, speed = min(on_lane)
            free = front - size + KEEP_CLEAR_TIME * speed
        else:
            free = self.network.net.getLane(lane).getLength()
        feeding = [row for feeder in self.feeders.get(lane, ()) for row in vehicles.get(feeder, [])]
        return free - sum(max(size + KEEP_CLEAR_GAP - KEEP_CLEAR_TIME * speed, 0.0) for _, size, speed in feeding)


def feeder_lanes(network: Network) -> dict[str, tuple[str, ...]]:
    """Lane id -> the junction (internal) lanes that lead into it, over every link of every junction (a link
    split at an internal junction gives each of its lanes)."""
    feeders: dict[str, list[str]] = {}
    for node in network.net.getNodes():
        for connection in node.getConnections():
            lane = connection.getViaLaneID()
            into = feeders.setdefault(connection.getToLane().getID(), [])
            while lane and lane not in into:
                into.append(lane)
                after = network.net.getLane(lane).getOutgoing()
                lane = after[0].getViaLaneID() if after else ""
    return {lane: tuple(lanes) for lane, lanes in feeders.items()}
