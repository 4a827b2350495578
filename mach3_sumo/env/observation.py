"""The 93-dimensional local observation of paper §3.1: ego 9 + navigation 12 + LiDAR 72, batched.

Every entry is scaled to about [-1, 1] (float32). Frenet quantities refer to the AV's rear axle on its
route's reference path; "lane" means the lane the AV is in, counted from the reference lane
(lambda_c = round(d / w)). Entries, in order:

ego (9)
  0  distance from the body's left side to the left edge of the lanes beside the path / (2 w)
  1  distance from the body's right side to the right edge / (2 w)
  2  heading relative to the path / pi
  3  speed / v_max
  4  steering angle / max_steer
  5  yaw rate v tan(delta) / L, / (v_max tan(max_steer) / L)
  6  last macro-action u_lambda (or, end to end, last steering command); a newcomer: 0.5 (end to end 0)
  7  last macro-action u_nu (or, end to end, last throttle command); a newcomer: speed / v_max (0)
  8  lateral offset from the centre of the current lane / (w / 2)
navigation (12)
  9  lanes to the left of the current lane / 2
  10 lanes to the right of the current lane / 2
  11 path curvature here / kappa_max (kappa_max = tan(max_steer) / L)
  12 path curvature 10 m ahead / kappa_max
  13 path heading 5 m ahead relative to the AV's heading / pi
  14 path heading 15 m ahead relative to the AV's heading / pi
  15, 16  checkpoint 10 m ahead on the current lane, in the AV's frame: forward, left / 20 m
  17, 18  checkpoint 20 m ahead on the current lane, in the AV's frame: forward, left / 20 m
  19 remaining distance to the end of the route / route length
  20 distance to the next junction on the route / 50 m (0 inside one, 1 past the last or farther)
lidar (72)
  21..92 distance to the nearest vehicle box (AVs and background alike) along 72 rays, every 5 deg
         counter-clockwise from straight ahead, from the body centre, / 50 m (1 = nothing within 50 m)
"""

from __future__ import annotations

import numpy as np

from ..geometry.lidar import lidar_scan
from ..sim.cosim import CoSimulation
from ..sim.vehicle import wrap_angle

OBSERVATION_SIZE = 93
EGO, NAVIGATION, LIDAR = slice(0, 9), slice(9, 21), slice(21, 93)
N_RAYS = 72
LIDAR_RANGE = 50.0
"""[m]"""


class Observer:
    """Builds observations for slots of one co-simulation."""

    def __init__(self, sim: CoSimulation, lane_width: float | None = None):
        self.sim = sim
        self.lane_width = lane_width
        network = sim.network
        self.corridor_lo, self.corridor_hi = network.corridor
        self.spacing = network.CORRIDOR_SPACING
        v = sim.vehicle
        self.kappa_max = np.tan(v.max_steer) / v.wheelbase

    def __call__(self, slots: np.ndarray, last_action: np.ndarray, present: np.ndarray | None = None) -> np.ndarray:
        """(len(slots), 93) float32 observations; `last_action` (len(slots), 2) in [0, 1] or [-1, 1].
        `present` (N,) says which slots' boxes the LiDAR sees (default: the active ones); a slot whose AV
        ended in the last step still holds its box there, for the final observations of that step."""
        sim = self.sim
        v = sim.vehicle
        slots = np.asarray(slots, dtype=np.int64)
        m = len(slots)
        out = np.zeros((m, OBSERVATION_SIZE))
        if not m:
            return out.astype(np.float32)
        paths = sim.network.paths
        route, s, d = sim.route[slots], sim.s[slots], sim.d[slots]
        w = sim.network.lane_width_at(route, s, self.lane_width)
        heading, speed, steer = sim.heading[slots], sim.speed[slots], sim.steer[slots]
        lane = np.round(d / w)
        k = np.clip(np.floor(np.maximum(s, 0.0) / self.spacing).astype(np.int64), 0, self.corridor_lo.shape[1] - 1)
        lo, hi = self.corridor_lo[route, k], self.corridor_hi[route, k]
        _, path_heading = paths.to_cartesian(route, s, np.zeros(m))
        relative = wrap_angle(heading - path_heading)
        half = 0.5 * v.width
        out[:, 0] = (hi - (d + half)) / (2 * w)
        out[:, 1] = ((d - half) - lo) / (2 * w)
        out[:, 2] = relative / np.pi
        out[:, 3] = speed / v.max_speed
        out[:, 4] = steer / v.max_steer
        out[:, 5] = speed * np.tan(steer) / v.wheelbase / (v.max_speed * self.kappa_max)
        out[:, 6:8] = last_action
        out[:, 8] = (d - lane * w) / (w / 2)
        out[:, 9] = np.maximum(np.round((hi - (lane * w + w / 2)) / w), 0) / 2
        out[:, 10] = np.maximum(np.round(((lane * w - w / 2) - lo) / w), 0) / 2
        out[:, 11] = paths.curvature_at(route, s) / self.kappa_max
        out[:, 12] = paths.curvature_at(route, s + 10.0) / self.kappa_max
        for column, ahead in ((13, 5.0), (14, 15.0)):
            _, h = paths.to_cartesian(route, s + ahead, np.zeros(m))
            out[:, column] = wrap_angle(h - heading) / np.pi
        cos, sin = np.cos(heading), np.sin(heading)
        for column, ahead in ((15, 10.0), (17, 20.0)):
            point, _ = paths.to_cartesian(route, s + ahead, lane * w)
            rel_x, rel_y = point[:, 0] - sim.x[slots], point[:, 1] - sim.y[slots]
            out[:, column] = (rel_x * cos + rel_y * sin) / 20.0
            out[:, column + 1] = (-rel_x * sin + rel_y * cos) / 20.0
        length = paths.length[route]
        out[:, 19] = np.clip((length - s) / length, 0.0, 1.0)
        out[:, 20] = np.minimum(sim.network.distance_to_junction(route, s + v.rear_to_front) / 50.0, 1.0)
        out[:, LIDAR] = self._lidar(slots, sim.active if present is None else present) / LIDAR_RANGE
        return out.astype(np.float32)

    def _lidar(self, slots: np.ndarray, present: np.ndarray) -> np.ndarray:
        sim = self.sim
        v = sim.vehicle
        others = np.flatnonzero(present)
        centres = sim.box_centres()
        centre = np.concatenate([centres[others], sim.background_pose[:, :2]])
        heading = np.concatenate([sim.heading[others], sim.background_pose[:, 2]])
        half = np.array(list(sim.background.values())).reshape(-1, 2)
        half_length = np.concatenate([np.full(len(others), 0.5 * v.length), half[:, 0]])
        half_width = np.concatenate([np.full(len(others), 0.5 * v.width), half[:, 1]])
        own = np.full(len(slots), -1)  # each ego's row among the boxes, skipped by its own rays
        if len(others):
            where = np.minimum(np.searchsorted(others, slots), len(others) - 1)  # others is sorted
            own = np.where(others[where] == slots, where, -1)
        return lidar_scan(
            centres[slots], sim.heading[slots], own, centre, heading, half_length, half_width, N_RAYS, LIDAR_RANGE
        )


STATE_SIZE = 9
"""Entries of one agent's state s in the joint state."""


def agent_states(sim: CoSimulation) -> np.ndarray:
    """(N, 9) float32: every slot's state s = (x, y, theta, x', y', theta', x'', y'', theta'') of the rear
    axle in the global frame [m, rad, /s, /s^2], whether active or not (a slot keeps the pose of an AV that
    ended in the last step until the next one)."""
    v = sim.vehicle
    cos, sin = np.cos(sim.heading), np.sin(sim.heading)
    tan = np.tan(sim.steer)
    omega = sim.speed * tan / v.wheelbase
    state = np.stack(
        [
            sim.x,
            sim.y,
            sim.heading,
            sim.speed * cos,
            sim.speed * sin,
            omega,
            sim.accel * cos - sim.speed * omega * sin,
            sim.accel * sin + sim.speed * omega * cos,
            sim.accel * tan / v.wheelbase,
        ],
        axis=1,
    )
    return state.astype(np.float32)
