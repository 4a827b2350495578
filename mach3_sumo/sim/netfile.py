"""Reading a SUMO `.net.xml` with sumolib: the file's checks (`read_net`, `NetworkError`), the fringe
entry->exit pairs, and the lane sequence a route's reference path follows (`route_lanes`, `Route`)."""

from __future__ import annotations

import xml.etree.ElementTree as ElementTree
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import sumolib


class NetworkError(ValueError):
    """A network file is missing, malformed or unusable; the message names the file and the problem."""


@dataclass(frozen=True)
class Route:
    """One entry->exit route and the continuous lane sequence its reference path follows."""

    id: str
    """SUMO route id, `r_<entry>_<exit>`."""
    edges: tuple[str, ...]
    """Normal edges from entry to exit (the SUMO route)."""
    lanes: tuple[str, ...]
    """Lane ids the reference path runs on, internal junction lanes included."""
    lane_start: tuple[float, ...]
    """Arc length at which each of `lanes` begins on the reference path [m]."""
    entry_lane: int
    """Index of the reference lane on the entry edge (where AVs on this route are inserted)."""
    turn: str
    """Movement at the junction(s): SUMO connection directions joined, e.g. `s`, `l`, `r`, `rssr`."""
    link_states: tuple[str, ...] = ()
    """Per lane of `lanes`: SUMO's state of the connection an internal lane belongs to (`M` major, `m`
    minor: give way, `=`, `s` stop, `w` all-way stop, ...); '' for normal lanes."""

    @property
    def entry(self) -> str:
        return self.edges[0]

    @property
    def exit(self) -> str:
        return self.edges[-1]


def internal_lane_node(lane_id: str) -> str:
    """The junction (node) id of a SUMO internal lane, `:<node>_<link>_<lane>`."""
    return lane_id[1:].rsplit("_", 2)[0]


def read_net(path: Path) -> sumolib.net.Net:
    """The network in `path`, internal lanes included; NetworkError when it is missing or not a SUMO network."""
    if not path.exists():
        raise NetworkError(f"{path}: no such network file")
    try:
        root = ElementTree.parse(path).getroot()
    except ElementTree.ParseError as error:
        raise NetworkError(f"{path}: not valid XML ({error})") from None
    if root.tag != "net":
        raise NetworkError(f"{path}: not a SUMO network (root element <{root.tag}>, expected <net>)")
    try:
        return sumolib.net.readNet(str(path), withInternal=True)
    except Exception as error:  # sumolib raises assorted errors on broken content
        raise NetworkError(f"{path}: unreadable SUMO network ({type(error).__name__}: {error})") from None


def poly_length(shape: np.ndarray) -> float:
    """Length [m] of an (N, 2) polyline."""
    return float(np.sum(np.linalg.norm(np.diff(shape, axis=0), axis=1)))


def _connections(edge, to_edge=None) -> list:
    """Connections out of `edge` (optionally only those to `to_edge`), turnarounds excluded."""
    outgoing = edge.getOutgoing()
    targets = [to_edge] if to_edge is not None else list(outgoing)
    return [c for t in targets for c in outgoing.get(t, []) if c.getDirection() != "t"]


def _drives_passenger(edge) -> bool:
    return edge.getFunction() != "internal" and any(lane.allows("passenger") for lane in edge.getLanes())


def entry_exit_pairs(net) -> list[tuple]:
    """Fringe entries (no way in but a U-turn) x fringe exits (no way on), not back to the same node."""
    edges = [e for e in net.getEdges(withInternal=False) if _drives_passenger(e)]
    has_in = {c.getTo() for e in edges for c in _connections(e)}
    entries = [e for e in edges if e not in has_in and _connections(e)]
    exits = [e for e in edges if not _connections(e) and e in has_in]
    return [(a, b) for a in entries for b in exits if b.getToNode() is not a.getFromNode()]


def route_lanes(net, edges):
    """Along an edge path, the lane sequence with the rightmost lanes that is connected end to end
    (internal lanes included), the turns and the link states; None when no such sequence exists."""
    # Lanes reachable backwards from the exit, per edge: best[edge_k][lane] = (cost, connection to next).
    best: list[dict] = [dict() for _ in edges]
    best[-1] = {lane: (lane.getIndex(), None) for lane in edges[-1].getLanes() if lane.allows("passenger")}
    for k in range(len(edges) - 2, -1, -1):
        for conn in _connections(edges[k], edges[k + 1]):
            to_lane = conn.getToLane()
            if to_lane not in best[k + 1] or not conn.getFromLane().allows("passenger"):
                continue
            cost = conn.getFromLane().getIndex() + best[k + 1][to_lane][0]
            from_lane = conn.getFromLane()
            if from_lane not in best[k] or cost < best[k][from_lane][0]:
                best[k][from_lane] = (cost, conn)
        if not best[k]:
            return None
    lane = min(best[0], key=lambda la: best[0][la][0])
    lanes, turn, states = [], [], []
    for k in range(len(edges)):
        lanes.append(lane.getID())
        states.append("")
        conn = best[k][lane][1]
        if conn is None:
            break
        turn.append(conn.getDirection())
        via = conn.getViaLaneID()
        while via:  # a connection can cross several internal lanes
            lanes.append(via)
            states.append(conn.getState())
            outs = net.getLane(via).getOutgoing()
            via = outs[0].getViaLaneID() if outs else ""
        lane = conn.getToLane()
    return lanes, "".join(turn), tuple(states)
