"""Is a candidate feasible? (numba kernels): the vehicle's limits along its samples, the corridor of lanes
beside the path, a stop line, and the body's four corners on the drivable area (`feasible`)."""

from __future__ import annotations

from typing import NamedTuple

import numba
import numpy as np

from ..geometry.collision import corner
from ..sim.road import ROAD_INSIDE, ROAD_SUBCELLS, RoadClearance, road_clearance
from .candidates import HEADING_SPEED, LOW_SPEED, sample
from .paths import corridor_at, path_curvature, path_end, pose

CLEARANCE_SLACK = 0.03
"""[m] An AV that starts nearer the road's edge than `footprint_clearance` may come this much nearer still:
the signed-distance table is bilinear (off by up to 6 cm at the edge's vertices), so "no nearer" is only
as exact as that."""


class Limits(NamedTuple):
    """What a candidate must keep to, and the body it is checked with."""

    max_speed: float
    """[m/s]"""
    max_accel: float
    """[m/s^2]"""
    max_decel: float
    """[m/s^2], positive."""
    max_curvature: float
    """tan(delta_max) / L [1/m]."""
    half_width: float
    """[m] of the body."""
    half_length: float
    """[m] of the body."""
    rear_to_centre: float
    """[m] from the rear axle to the body's centre."""
    footprint_clearance: float
    """[m] the body's corners keep inside the drivable area (-inf: not checked)."""


class Road(NamedTuple):
    """The drivable area's grid and signed distance (`RoadClearance`) as `road_clearance` reads them."""

    kinds: np.ndarray
    fine_index: np.ndarray
    distance: np.ndarray
    x0: float
    y0: float

    @staticmethod
    def of(clearance: RoadClearance | None) -> "Road":
        """The road of `clearance`; for None a placeholder (every cell inside, no border cells)."""
        if clearance is None:
            return Road(
                np.full((1, 1), ROAD_INSIDE, dtype=np.int8),
                np.full((1, 1), -1, dtype=np.int64),
                np.zeros((0, ROAD_SUBCELLS + 1, ROAD_SUBCELLS + 1)),
                0.0,
                0.0,
            )
        grid = clearance.grid
        return Road(grid.kinds, grid.fine_index, clearance.distance, grid.x0, grid.y0)


@numba.njit(cache=True)
def feasible(cand, lattice, limits, path, corridor, road, floor, s_stop):
    """Is the candidate feasible? `floor` [m] is the least corner clearance allowed (`clearance_floor`); the
    rear axle may not pass arc length `s_stop` [m] (a stop line ahead; inf without one)."""
    return within_limits(cand, lattice, limits, path, corridor, s_stop) and on_road(
        cand, lattice, limits, path, road, floor
    )


@numba.njit(cache=True)
def within_limits(cand, lattice, limits, path, corridor, s_stop):
    """The Frenet part of `feasible`: speed, acceleration and curvature within `limits`, the rear axle
    behind `s_stop` [m] and inside the corridor at every sample after the start (no Cartesian point
    needed: the cheap refusals, checked before the others and the road edge)."""
    eps = 1e-6
    for n in range(1, lattice.horizon + 1):  # the start sample is the AV's current state
        s, sd, sdd, d, dd, ddd = sample(cand, n * lattice.step)
        kappa_ref, _ = path_curvature(path, cand.s0 + s)
        scale = max(1.0 - kappa_ref * d, 0.1)
        speed = np.sqrt((sd * scale) ** 2 + dd * dd)  # Cartesian speed of the rear axle
        if sd < -eps or speed > limits.max_speed + 1e-3:
            return False
        if sdd < -limits.max_decel - eps or sdd > limits.max_accel + eps:
            return False
        if cand.s0 + s > s_stop + 1e-3:
            return False
        speed2 = sd * sd + dd * dd
        if speed2 > LOW_SPEED * LOW_SPEED:
            # curvature of the (s, d) curve plus the path's own, to first order in kappa_ref d
            kappa = (sd * ddd - dd * sdd) / speed2**1.5 + kappa_ref / scale
            if abs(kappa) > limits.max_curvature:
                return False
        # the rear axle stays on the lanes beside the path, so a lane that is not there cannot be a target and
        # the car keeps to its side of the road
        lo, hi = corridor_at(corridor, cand.s0 + s)
        if d < lo - eps or d > hi + eps:
            return False
    return True


@numba.njit(cache=True)
def on_road(cand, lattice, limits, path, road, floor):
    """The Cartesian part of `feasible`: the body's four corners, where they really are, at least `floor`
    [m] inside the drivable area (lanes and junctions) at every sample after the start, until the front
    bumper reaches the path's end (the exit lane ends there; the AV has arrived)."""
    end = path_end(path)
    for n in range(1, lattice.horizon + 1):
        t = n * lattice.step
        ahead = cand.s0 + sample(cand, t)[0] + limits.rear_to_centre + limits.half_length
        if ahead < end and clearance(cand, t, limits, path, road) < floor:
            return False
    return True


@numba.njit(cache=True)
def clearance_floor(start, limits, path, road):
    """Least corner clearance [m] a plan from this start may reach: `footprint_clearance`, or, for an AV
    already nearer the edge (in a tight spot), its clearance now less CLEARANCE_SLACK, so that it is never
    trapped where it stands. Sample 0 of every candidate is the start state, so any one (`start`) serves."""
    return min(limits.footprint_clearance, clearance(start, 0.0, limits, path, road) - CLEARANCE_SLACK)


@numba.njit(cache=True)
def clearance(cand, t, limits, path, road):
    """Least signed distance [m] from the body's corners (`body`) to the drivable area's edge at time t [s]
    of a candidate."""
    cx, cy, cos_h, sin_h = body(cand, t, limits, path)
    least = np.inf
    for c in range(4):
        px, py = corner(cx, cy, cos_h, sin_h, limits.half_length, limits.half_width, c)
        least = min(least, road_clearance(road.kinds, road.fine_index, road.distance, road.x0, road.y0, px, py))
    return least


@numba.njit(cache=True)
def body(cand, t, limits, path):
    """Centre (x, y) [m] and heading cosine, sine of the body at time t [s] of a candidate (rear axle at
    (s, d), heading along the sampled velocity; the path's heading below HEADING_SPEED)."""
    s, sd, _, d, dd, _ = sample(cand, t)
    x, y, path_heading, _, scale = pose(path, cand.s0 + s, d)
    heading = path_heading + (np.arctan2(dd, sd * scale) if sd * sd + dd * dd > HEADING_SPEED**2 else 0.0)
    cos_h, sin_h = np.cos(heading), np.sin(heading)
    return x + limits.rear_to_centre * cos_h, y + limits.rear_to_centre * sin_h, cos_h, sin_h
