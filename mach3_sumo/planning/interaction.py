"""The planner sees the others (issue 20; FRENETIX checks its candidates against predicted obstacles, the
paper's MLL does not): each candidate is checked over the horizon against the predicted boxes of the other
vehicles, and its cost gets a clearance term.

The others are rows of `Others`, one predicted box per row and sample (t = 0, dt, ..., H dt):
  * AVs that have planned in this decision step: their new plans, shared as cooperating AVs would over
    V2V (`share`, called as each plan is committed, in the priority order the driver chooses);
  * AVs not yet planned in this step: braking at BRAKE_DECEL_SHARE of their max_decel along their path
    (`predict_braking`), which is what their fallback does if they find no safe plan (so an AV that plans
    first never counts on another one going on);
  * AVs not replanning: the rest of their current plans (`share_plans`);
  * SUMO's vehicles: along their route (when it is one of the network's routes: the bundled scenarios'
    traffic) at their present speed and acceleration, else straight on at their speed (`put_along`).

A candidate collides when, at some sample after the start, the body's box and a row's box inflated by
`interaction_margin` overlap (separating-axis test, `geometry.collision.separation`). A row behind the AV,
going the same way, is left out: a follower is the follower's to avoid (SUMO's drivers and our later
planners both keep their distance), and counting it would forbid every braking plan. Rows are first
narrowed to those whose sweep over the horizon can meet the AV's (a broad phase by distance), so an AV alone
pays nothing.
"""

from __future__ import annotations

from typing import NamedTuple

import numba
import numpy as np

from ..geometry.collision import REAR_END_HEADING, separation
from ..geometry.frenet import PathSet
from .candidates import HEADING, X, Y
from .feasibility import body
from .paths import path_of, pose

BRAKE_DECEL_SHARE = 0.5
"""An AV not yet planned is predicted to brake at this share of its max_decel, the deceleration its
fallback's stopping line allows on average (`env.driver`)."""


class Others(NamedTuple):
    """Predicted boxes of the other vehicles, K rows of H + 1 samples each."""

    x: np.ndarray
    """(K, H + 1) centre x [m]."""
    y: np.ndarray
    """(K, H + 1) centre y [m]."""
    cos: np.ndarray
    """(K, H + 1) cosine of the heading."""
    sin: np.ndarray
    """(K, H + 1) sine of the heading."""
    half_length: np.ndarray
    """(K,) [m]."""
    half_width: np.ndarray
    """(K,) [m]."""
    live: np.ndarray
    """(K,) the row holds a vehicle."""
    hub: np.ndarray
    """(K, 3) a circle (x, y, radius [m]) holding the row's box at every sample: the broad phase's."""
    leader_only: np.ndarray
    """(K,) the row counts only for an AV it leads (ahead of it in its lane, the same way): a leader's
    hard-braking hypothesis, which the AV behind must be able to stop for."""

    @staticmethod
    def empty(rows: int, horizon: int) -> "Others":
        """`rows` empty rows over `horizon` + 1 samples."""
        shape = (rows, horizon + 1)
        return Others(
            np.zeros(shape),
            np.zeros(shape),
            np.ones(shape),
            np.zeros(shape),
            np.zeros(rows),
            np.zeros(rows),
            np.zeros(rows, dtype=np.bool_),
            np.zeros((rows, 3)),
            np.zeros(rows, dtype=np.bool_),
        )


class Avoid(NamedTuple):
    """How candidates keep clear of the others."""

    on: bool
    """Check candidates against the others at all (False: the paper's MLL)."""
    margin: float
    """[m] added to each half size of the others' boxes."""
    clearance_distance: float
    """[m] separation below which the clearance term costs."""
    clearance_weight: float
    """Cost per m^2 of shortfall below `clearance_distance`, per sample."""
    reach: float
    """[m] farthest the AV's centre can move over the horizon (max speed x horizon)."""
    checks: int
    """Most candidates of one AV considered per plan while others are near (`[planner] interaction_checks`)."""
    alternatives: int
    """Clear candidates checked after the first one (the clearance term's search)."""
    order: np.ndarray
    """(H,) the samples 1..H in the order they are checked (`visiting_order`)."""


def put_straight(others: Others, rows: np.ndarray, pose: np.ndarray, half_size: np.ndarray, step: float) -> None:
    """Rows `rows` of `others` (in place): vehicles going straight on at constant speed from `pose` (M, 4):
    centre x, y [m], heading [rad], speed [m/s]; half sizes (M, 2) [m]; samples `step` [s] apart."""
    t = step * np.arange(others.x.shape[1])
    cos, sin = np.cos(pose[:, 2]), np.sin(pose[:, 2])
    travel = pose[:, 3:4] * t
    others.x[rows] = pose[:, :1] + travel * cos[:, None]
    others.y[rows] = pose[:, 1:2] + travel * sin[:, None]
    others.cos[rows], others.sin[rows] = cos[:, None], sin[:, None]
    others.half_length[rows], others.half_width[rows] = half_size[:, 0], half_size[:, 1]
    others.live[rows] = True
    hubs(others, np.ascontiguousarray(rows, dtype=np.int64))


ALONG_OFFSET = 4.5
"""[m] A SUMO vehicle farther than this from the centreline of its route, or heading more than 45 degrees
off it, is predicted straight on instead (off our reference path); one a lane beside it follows it at its
offset (at 2 m, cars on a two-lane ring's inner lane were predicted straight on, across the outer one)."""


def put_along(others: Others, rows: np.ndarray, paths: PathSet, path: np.ndarray, pose, accel, half_size, step):
    """Rows `rows` of `others` (in place): SUMO vehicles following the network route `path` (M,) of their
    SUMO route at their offset from it, from `pose` (M, 4: centre x, y [m], heading [rad], speed [m/s]) at
    constant acceleration `accel` (M,) [m/s^2] until they stop; half sizes (M, 2) [m]; `step` [s] apart.
    Those off their route's centreline (ALONG_OFFSET) go straight on (`put_straight`)."""
    foot = paths.to_frenet(path, pose[:, :2])
    _, path_heading = paths.to_cartesian(path, foot.s, np.zeros(len(path)))
    on = (np.abs(foot.d) <= ALONG_OFFSET) & (np.cos(pose[:, 2] - path_heading) > np.cos(np.radians(45.0)))
    if not on.all():
        put_straight(others, rows[~on], pose[~on], half_size[~on], step)
    rows, path, pose, accel, half_size = rows[on], path[on], pose[on], accel[on], half_size[on]
    s0, d0 = foot.s[on], foot.d[on]
    t = step * np.arange(others.x.shape[1])
    speed = pose[:, 3:4]
    a = accel[:, None]
    stop = np.where(a < 0.0, speed / np.maximum(-a, 1e-9), np.inf)  # when a braking vehicle stands
    held = np.minimum(t[None, :], stop)
    s = s0[:, None] + speed * held + 0.5 * a * held**2
    samples = s.shape[1]
    xy, heading = paths.to_cartesian(np.repeat(path, samples), s.ravel(), np.repeat(d0, samples))
    others.x[rows], others.y[rows] = xy[:, 0].reshape(s.shape), xy[:, 1].reshape(s.shape)
    others.cos[rows], others.sin[rows] = np.cos(heading).reshape(s.shape), np.sin(heading).reshape(s.shape)
    others.half_length[rows], others.half_width[rows] = half_size[:, 0], half_size[:, 1]
    others.live[rows] = True
    hubs(others, np.ascontiguousarray(rows, dtype=np.int64))


# -- compiled kernels ---------------------------------------------------------------------------------------
@numba.njit(cache=True)
def predict_braking(paths, path, s0, d0, v0, decel, step, limits, others, rows):
    """Rows `rows` of `others` (in place): AVs on `path` from rear-axle (s0, d0) [m] at speed v0 [m/s],
    braking at `decel` [m/s^2] to a stop, at their offset; boxes of `limits`' body."""
    samples = others.x.shape[1]
    for i in range(len(path)):
        geometry, k = path_of(paths, path[i]), rows[i]
        stop = v0[i] / decel if v0[i] > 0.0 else 0.0
        for n in range(samples):
            t = min(n * step, stop)
            x, y, heading, _, _ = pose(geometry, s0[i] + max(v0[i], 0.0) * t - 0.5 * decel * t * t, d0[i])
            c, s = np.cos(heading), np.sin(heading)
            others.x[k, n], others.y[k, n] = x + limits.rear_to_centre * c, y + limits.rear_to_centre * s
            others.cos[k, n], others.sin[k, n] = c, s
        others.half_length[k], others.half_width[k] = limits.half_length, limits.half_width
        others.live[k] = True
        _hub(others, k)


@numba.njit(cache=True)
def share(others, k, trajectory, limits, start=0):
    """Row k of `others` (in place): the AV following `trajectory` (H + 1, fields) from sample `start` on
    (its newly committed plan: 0), holding the last sample past the end; `limits`' body."""
    last = trajectory.shape[0] - 1
    for n in range(others.x.shape[1]):
        m = min(start + n, last)
        c, s = np.cos(trajectory[m, HEADING]), np.sin(trajectory[m, HEADING])
        others.x[k, n] = trajectory[m, X] + limits.rear_to_centre * c
        others.y[k, n] = trajectory[m, Y] + limits.rear_to_centre * s
        others.cos[k, n], others.sin[k, n] = c, s
    others.half_length[k], others.half_width[k] = limits.half_length, limits.half_width
    others.live[k] = True
    _hub(others, k)


@numba.njit(cache=True)
def share_plans(others, rows, plans, start, limits):
    """Rows `rows` of `others` (in place): AVs following `plans` (M, H + 1, fields) from samples `start` (M,)."""
    for i in range(len(rows)):
        share(others, rows[i], plans[i], limits, start[i])


@numba.njit(cache=True)
def hubs(others, rows):
    """The broad-phase circles of rows `rows` of `others` (in place), once their samples are in."""
    for k in rows:
        _hub(others, k)


@numba.njit(cache=True)
def _hub(others, k):
    lo_x, hi_x = others.x[k].min(), others.x[k].max()
    lo_y, hi_y = others.y[k].min(), others.y[k].max()
    cx, cy = 0.5 * (lo_x + hi_x), 0.5 * (lo_y + hi_y)
    spread = 0.0
    for n in range(others.x.shape[1]):
        spread = max(spread, np.hypot(others.x[k, n] - cx, others.y[k, n] - cy))
    others.hub[k, 0], others.hub[k, 1] = cx, cy
    others.hub[k, 2] = spread + np.hypot(others.half_length[k], others.half_width[k])


@numba.njit(cache=True)
def nearby(others, own, x, y, cos, sin, limits, avoid):
    """Rows of `others` that an AV whose body is at centre (x, y) [m], heading (cos, sin), now, can meet over
    the horizon: live, not its own row `own`, within reach, and not a follower (behind it, the same way)."""
    found = np.empty(len(others.live), dtype=np.int64)
    count = 0
    if not avoid.on:
        return found[:0]
    reach = avoid.reach + np.hypot(limits.half_length, limits.half_width) + avoid.margin + avoid.clearance_distance
    for k in range(len(others.live)):
        if k == own or not others.live[k]:
            continue
        if np.hypot(others.hub[k, 0] - x, others.hub[k, 1] - y) > reach + others.hub[k, 2]:
            continue
        rel_x, rel_y = others.x[k, 0] - x, others.y[k, 0] - y
        behind = rel_x * cos + rel_y * sin < 0.0
        beside = abs(-rel_x * sin + rel_y * cos) < 2.0 * limits.half_width
        same_way = others.cos[k, 0] * cos + others.sin[k, 0] * sin > np.cos(REAR_END_HEADING)
        if behind and beside and same_way:
            continue
        if others.leader_only[k] and not (beside and same_way):
            continue
        found[count] = k
        count += 1
    return found[:count]


COARSE = 5
"""`conflict` visits every COARSE-th sample first (`visiting_order`)."""


def visiting_order(horizon: int) -> np.ndarray:
    """Samples 1..horizon in the order `conflict` checks them: the last, every COARSE-th before it, then
    the rest in order (a meeting of two cars lasts several samples, so it is found sooner)."""
    coarse = list(range(horizon, 0, -COARSE))
    return np.array(coarse + [n for n in range(1, horizon + 1) if n not in coarse], dtype=np.int64)


@numba.njit(cache=True)
def within_reach(others, near, x, y, limits, avoid, step):
    """(H + 1, len(near)) which rows `near` of `others` an AV whose body is at centre (x, y) [m] now can meet
    at each sample: within max_speed t of it (plus both boxes, the margin and the clearance distance)."""
    samples = others.x.shape[1]
    mask = np.zeros((samples, len(near)), dtype=np.bool_)
    radius = np.hypot(limits.half_length, limits.half_width) + avoid.margin + avoid.clearance_distance
    for j in range(len(near)):
        k = near[j]
        size = radius + np.hypot(others.half_length[k], others.half_width[k])
        for n in range(1, samples):
            reach = limits.max_speed * n * step + size
            mask[n, j] = np.hypot(others.x[k, n] - x, others.y[k, n] - y) <= reach
    return mask


@numba.njit(cache=True)
def conflict(cand, lattice, limits, path, others, near, reach, avoid, memo):
    """(collides, clearance cost) of a candidate against rows `near` of `others` over the horizon's samples,
    in `avoid.order`, where `within_reach` (`reach`) lets them meet. A collision's sample and index into
    `near` go into `memo` (2,), for `meets_again`."""
    cost = 0.0
    for n in avoid.order:
        if not reach[n].any():
            continue
        x, y, cos_h, sin_h = body(cand, n * lattice.step, limits, path)
        for j in range(len(near)):
            if not reach[n, j]:
                continue
            gap = _gap(x, y, cos_h, sin_h, limits, others, near[j], n, avoid)
            if gap <= 0.0:
                memo[0], memo[1] = n, j
                return True, np.inf
            if gap < avoid.clearance_distance:
                cost += avoid.clearance_weight * (avoid.clearance_distance - gap) ** 2
    return False, cost


@numba.njit(cache=True)
def meets_again(cand, lattice, limits, path, others, near, avoid, memo):
    """Does the candidate collide where the last colliding one did (`memo`: sample, index into `near`; -1:
    none yet)? Neighbouring candidates mostly meet the same vehicle at the same sample, so this one sample
    refuses most of them before the whole horizon is checked; a collision here is one `conflict` finds."""
    n, j = memo[0], memo[1]
    if n < 0:
        return False
    x, y, cos_h, sin_h = body(cand, n * lattice.step, limits, path)
    return _gap(x, y, cos_h, sin_h, limits, others, near[j], n, avoid) <= 0.0


@numba.njit(cache=True)
def _gap(x, y, cos_h, sin_h, limits, others, k, n, avoid):
    """Separation [m] of the body at centre (x, y), heading (cos_h, sin_h), from row k's box at sample n
    inflated by the margin (`separation`); inf where their circles are more than the clearance distance
    apart (too far to collide or cost)."""
    far = np.hypot(limits.half_length, limits.half_width) + np.hypot(others.half_length[k], others.half_width[k])
    if np.hypot(others.x[k, n] - x, others.y[k, n] - y) > far + avoid.margin + avoid.clearance_distance:
        return np.inf
    return separation(
        x,
        y,
        cos_h,
        sin_h,
        limits.half_length,
        limits.half_width,
        others.x[k, n],
        others.y[k, n],
        others.cos[k, n],
        others.sin[k, n],
        others.half_length[k] + avoid.margin,
        others.half_width[k] + avoid.margin,
    )
