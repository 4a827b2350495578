"""Our own checks of the AVs after each step: box collisions (with each other and with SUMO's vehicles),
off-road (a body corner off the drivable area grown by the tolerance), success (near the route's end) and
timeout (the per-AV step limit); each AV gets the first that applies."""

from __future__ import annotations

import numpy as np
import shapely

from ..config import SimConfig
from .kernels import CheckLimits, check_kernel, outcome_codes
from .network import Network
from .road import ROAD_BORDER, ROAD_INSIDE

NO_BACKGROUND = np.zeros((0, 5))
"""The background rows when SUMO drives nobody."""


class Checks:
    """The checks of one scenario: its drivable area and road grid, our AV's body box, the success arc
    lengths and the step limit.

    Args:
        network: the network (its drivable area and reference paths).
        config: the scenario (vehicle, off-road tolerance, success distance, per-AV step limit).
    """

    def __init__(self, network: Network, config: SimConfig):
        v = config.vehicle
        self.area, self.grid = network.road_area(config.offroad_tolerance)
        """Drivable area grown by the off-road tolerance (prepared), and its road grid."""
        values = (v.rear_to_centre, 0.5 * v.length, 0.5 * v.width, config.av_max_steps, self.grid.x0, self.grid.y0)
        self.limits = CheckLimits(*map(float, values))
        self.success_s = network.paths.length - config.success_distance
        """Arc length at which an AV on each route succeeds [m]."""
        self.max_steps = config.av_max_steps

    def outcomes(
        self,
        pose: np.ndarray,
        active: np.ndarray,
        background: np.ndarray,
        s: np.ndarray,
        route: np.ndarray,
        steps: np.ndarray,
    ) -> tuple[np.ndarray, np.ndarray]:
        """Per slot (rear-axle `pose` rows x, y [m], heading [rad], speed; `active` mask; arc length `s` [m]
        on `route`; `steps` driven) the outcome code (`kernels.outcome_codes`), and per box (the slots', then
        the `background` rows: centre x, y [m], heading [rad], half length, half width [m]) the index of a
        box it overlaps (-1 if none)."""
        grid = self.grid
        partner, corners, kinds, code, border_corners = check_kernel(
            pose,
            active,
            self.limits,
            background,
            grid.kinds,
            grid.fine_index,
            grid.fine,
            s,
            self.success_s,
            route,
            steps,
        )
        if border_corners:  # the few corners near the road's edge get shapely's exact answer
            border = kinds == ROAD_BORDER
            on_road = kinds == ROAD_INSIDE
            points = corners[border]
            on_road[border] = shapely.contains_xy(self.area, points[:, 0], points[:, 1])
            code = outcome_codes(
                partner >= 0, on_road.all(axis=1), active, s, self.success_s, route, steps, self.max_steps
            )
        return code, partner
