"""Where an approach comes from and which way a trip turns, from a network's edge shapes: the compass
direction of an entry (the side of the junction its traffic arrives from, so that two layouts of one
junction name their approaches alike) and the turning movement from an entry edge to an exit edge."""

from __future__ import annotations

import numpy as np

COMPASS = ("N", "NE", "E", "SE", "S", "SW", "W", "NW")
"""Eight compass points, 45 degrees apart, clockwise from north (+y in SUMO's coordinates)."""
THROUGH_WITHIN, U_TURN_BEYOND = 45.0, 135.0
"""A turn of less than THROUGH_WITHIN degrees either way is `through`, of more than U_TURN_BEYOND a `u`
turn; between them `left` (counter-clockwise) or `right` (clockwise) [deg]."""


def edge_heading(net, edge_id: str, at_end: bool = True) -> float:
    """Heading [rad, counter-clockwise from +x] of the sumolib network `net`'s edge `edge_id` along its last
    shape segment (`at_end`) or its first."""
    shape = np.asarray(net.getEdge(edge_id).getShape(), dtype=float)
    a, b = (shape[-2], shape[-1]) if at_end else (shape[0], shape[1])
    return float(np.arctan2(b[1] - a[1], b[0] - a[0]))


def approach_direction(net, edge_id: str) -> str:
    """The compass point an entry edge's traffic comes from: opposite to the way it heads at its end
    (an edge heading south into the junction is its north approach)."""
    travel = 90.0 - np.degrees(edge_heading(net, edge_id))  # compass bearing of travel, clockwise from north
    arrives_from = (travel + 180.0) % 360.0
    return COMPASS[int((arrives_from + 22.5) // 45.0) % 8]


def movement(net, entry_edge: str, exit_edge: str) -> str:
    """`left`, `through`, `right` or `u`: the turn from the heading at the end of `entry_edge` to the heading
    at the start of `exit_edge` (left counter-clockwise, whichever side the network drives on)."""
    turn = np.degrees(edge_heading(net, exit_edge, at_end=False) - edge_heading(net, entry_edge))
    turn = (turn + 180.0) % 360.0 - 180.0  # in [-180, 180)
    if abs(turn) < THROUGH_WITHIN:
        return "through"
    if abs(turn) > U_TURN_BEYOND:
        return "u"
    return "left" if turn > 0 else "right"
