"""The co-simulation's compiled passes over every slot: our vehicle model with moveToXY's inputs
(`drive_kernel`), and our collision, off-road, success and timeout checks (`check_kernel`,
`outcome_codes`). At tens of AVs numpy's per-call overhead, not arithmetic, would dominate a step."""

from __future__ import annotations

from typing import NamedTuple

import numba
import numpy as np

from ..config import VehicleConfig
from ..geometry.collision import corner, sweep
from .road import ROAD_BORDER, ROAD_INSIDE, road_kind
from .vehicle import advance

CHECK_OUTCOMES = {1: "collision", 2: "offroad", 3: "success", 4: "timeout"}
"""Outcome of each nonzero code of `outcome_codes`."""


class DriveLimits(NamedTuple):
    """The drive kernel's constants."""

    dt: float
    """Our step [s]."""
    wheelbase: float
    """[m]"""
    max_speed: float
    """[m/s]"""
    max_accel: float
    """[m/s^2]"""
    max_decel: float
    """[m/s^2], positive."""
    max_steer: float
    """[rad]"""
    rear_to_front: float
    """Rear axle to front bumper [m]."""

    @staticmethod
    def of(vehicle: VehicleConfig, dt: float) -> DriveLimits:
        """Our AV's limits for a step of `dt` [s] (float64 throughout, as the kernel is compiled for)."""
        values = (dt, vehicle.wheelbase, vehicle.max_speed, vehicle.max_accel, vehicle.max_decel, vehicle.max_steer)
        return DriveLimits(*map(float, values), float(vehicle.rear_to_front))


class CheckLimits(NamedTuple):
    """The check kernel's constants: the AV's body box, its step limit and the road grid's origin."""

    rear_to_centre: float
    """Rear axle to box centre [m]."""
    half_length: float
    """[m]"""
    half_width: float
    """[m]"""
    max_steps: float
    """Per-AV step limit [steps]."""
    x0: float
    """Road-grid origin x [m]."""
    y0: float
    """Road-grid origin y [m]."""


@numba.njit(cache=True)
def drive_kernel(
    pose, steer, accel, active, limits, controls, steps, s, route, lane_start, hint_lane, hint_lanes, hint_width, d
):
    """One step of every slot's kinematic bicycle (inputs clipped; inactive slots get no acceleration), in
    place; for the active slots, the applied controls and the comfort KPI sums (`SlotTable.record_controls`),
    the route lane under the front bumper (from `s` before the step), its SUMO lane index, and the
    front-bumper position and SUMO angle after the step (`vehicle.to_sumo_angle`). `limits` is a
    `DriveLimits`. Returns (active slots, their lane on the route, SUMO lane index, (M, 2) front bumpers [m],
    SUMO angles [deg])."""
    x, y, heading, speed = pose[0], pose[1], pose[2], pose[3]
    steer_state, accel_state = controls[0], controls[1]
    sum_steer_rate, sum_accel, sum_jerk = controls[2], controls[3], controls[4]
    dt, wheelbase, max_speed, max_accel = limits.dt, limits.wheelbase, limits.max_speed, limits.max_accel
    max_decel, max_steer, rear_to_front = limits.max_decel, limits.max_steer, limits.rear_to_front
    n = len(x)
    count = 0
    for i in range(n):
        count += active[i]
    idx = np.empty(count, dtype=np.int64)
    lane = np.empty(count, dtype=np.int64)
    sumo_lane = np.empty(count, dtype=np.int64)
    front = np.empty((count, 2))
    angle = np.empty(count)
    j = 0
    for i in range(n):
        delta = min(max(steer[i], -max_steer), max_steer)
        a = min(max(accel[i] if active[i] else 0.0, -max_decel), max_accel)
        nx, ny, nh, nv = advance(x[i], y[i], heading[i], speed[i], delta, a, dt, wheelbase, max_speed)
        realised = (nv - speed[i]) / dt
        x[i], y[i], heading[i], speed[i] = nx, ny, (nh + np.pi) % (2.0 * np.pi) - np.pi, nv
        if not active[i]:
            continue
        previous_steer, previous_accel = steer_state[i], accel_state[i]
        steer_state[i], accel_state[i] = delta, realised
        steps[i] += 1
        sum_accel[i] += abs(realised)
        if steps[i] >= 2:
            sum_steer_rate[i] += abs(delta - previous_steer) / dt
            sum_jerk[i] += abs(realised - previous_accel) / dt
        ahead = s[i] + rear_to_front
        k = -1
        for start in lane_start[route[i]]:
            k += start <= ahead
        beside = int(np.round(d[i] / hint_width[route[i], k]))  # lanes left of the path's (d before the step)
        sumo_lane[j] = min(max(hint_lane[route[i], k] + beside, 0), hint_lanes[route[i], k] - 1)
        idx[j], lane[j] = i, k
        front[j, 0] = x[i] + rear_to_front * np.cos(heading[i])
        front[j, 1] = y[i] + rear_to_front * np.sin(heading[i])
        angle[j] = (90.0 - heading[i] * (180.0 / np.pi)) % 360.0
        j += 1
    return idx, lane, sumo_lane, front, angle


@numba.njit(cache=True)
def outcome_codes(collided, on_road, active, s, success_s, route, steps, max_steps):
    """Per slot, the first outcome that applies: 1 collision, 2 off-road, 3 success (s past the route's
    success arc length), 4 timeout (past `max_steps`); 0 still driving or inactive."""
    code = np.zeros(len(active), dtype=np.int64)
    for i in range(len(active)):
        if not active[i]:
            continue
        if collided[i]:
            code[i] = 1
        elif not on_road[i]:
            code[i] = 2
        elif s[i] >= success_s[route[i]]:
            code[i] = 3
        elif steps[i] >= max_steps:
            code[i] = 4
    return code


@numba.njit(cache=True)
def check_kernel(pose, active, limits, background, kinds, fine_index, fine, s, success_s, route, steps):
    """Our collision and off-road checks in one compiled pass (`limits` a `CheckLimits`). Boxes: every slot's
    body (centre `rear_to_centre` ahead of the rear axle; parked slots are far away), then the background
    vehicles. Returns, per box, the index of a box it overlaps (-1 if none; `geometry.collision` sort and
    sweep); for the active slots the four corners (`geometry.collision.corner`) with the kind of road-grid
    cell under each (`sim.road`; 0 for inactive slots); the outcome codes (`outcome_codes`) if the corners in
    border cells were off the road, and the number of such corners (then the caller decides them exactly)."""
    x, y, heading = pose[0], pose[1], pose[2]
    rear_to_centre, half_length, half_width = limits.rear_to_centre, limits.half_length, limits.half_width
    max_steps, x0, y0 = limits.max_steps, limits.x0, limits.y0
    bg_x, bg_y, bg_heading = background[:, 0], background[:, 1], background[:, 2]
    bg_half_length, bg_half_width = background[:, 3], background[:, 4]
    n, m = len(x), len(bg_x)
    cx, cy = np.empty(n + m), np.empty(n + m)
    box_heading, box_length, box_width = np.empty(n + m), np.empty(n + m), np.empty(n + m)
    for i in range(n):
        cx[i] = x[i] + rear_to_centre * np.cos(heading[i])
        cy[i] = y[i] + rear_to_centre * np.sin(heading[i])
        box_heading[i], box_length[i], box_width[i] = heading[i], half_length, half_width
    for j in range(m):
        cx[n + j], cy[n + j] = bg_x[j], bg_y[j]
        box_heading[n + j], box_length[n + j], box_width[n + j] = bg_heading[j], bg_half_length[j], bg_half_width[j]
    partner = np.full(n + m, -1, dtype=np.int64)
    pairs = sweep(cx, cy, box_heading, box_length, box_width)
    for k in range(len(pairs)):  # as numpy's partner[a] = b, then partner[b] = a: the last pair wins
        partner[pairs[k, 0]] = pairs[k, 1]
    for k in range(len(pairs)):
        partner[pairs[k, 1]] = pairs[k, 0]
    corners = np.zeros((n, 4, 2))
    cell = np.zeros((n, 4), dtype=np.int8)
    for i in range(n):
        if not active[i]:
            continue
        cos, sin = np.cos(heading[i]), np.sin(heading[i])
        for c in range(4):
            px, py = corner(cx[i], cy[i], cos, sin, half_length, half_width, c)
            corners[i, c, 0], corners[i, c, 1] = px, py
            cell[i, c] = road_kind(kinds, fine_index, fine, x0, y0, px, py)
    on_road = np.ones(n, dtype=np.bool_)
    border_corners = 0
    for i in range(n):
        for c in range(4):
            on_road[i] &= cell[i, c] == ROAD_INSIDE
            border_corners += cell[i, c] == ROAD_BORDER
    code = outcome_codes(partner >= 0, on_road, active, s, success_s, route, steps, max_steps)
    return partner, corners, cell, code, border_corners
