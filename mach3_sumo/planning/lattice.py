"""MLL: a Frenet lattice planner in the manner of FRENETIX (paper §2.2, §3.2), batched over AVs.

For each AV due a decision, with Frenet start state (s0, v0, a0, d0, dd0, ddd0) of its rear axle on its
reference path and a waypoint (target lateral offset d_f, target speed v_f):

  * lattice: N^t terminal times T in [t_min, t_max] x N^nu terminal positions Delta s in
    [min(v_f, v0) t_min, max(v_f, v0) t_max] ahead of s0;
  * longitudinal quintic s(t): s(0) = s0, s'(0) = v0, s''(0) = a0, s(T) = s0 + Delta s, s'(T) = v_f,
    s''(T) = 0; lateral quintic d(t): d(0) = d0, d'(0) = dd0, d''(0) = ddd0, d(T) = d_f, d'(T) = 0,
    d''(T) = 0; sampled every step over H steps and held after T (speed v_f, offset d_f);
  * cost J = sum_t (s'(t) - v_f)^2 + sum_t (d(t) - d_f)^2 over the H + 1 samples (Frenet frame only);
  * feasibility, after the start sample: s' >= 0, speed <= v_max, -decel_max <= s'' <= accel_max,
    |curvature| <= tan(delta_max) / L
    (checked above 0.5 m/s, where the heading is defined); the rear axle inside the corridor of lanes
    beside the path (`Network.corridor`), so a target lane that does not exist admits no trajectory; and
    the body's four corners, placed in Cartesian coordinates at each sample (rear axle at (s, d), heading
    along the sampled velocity), at least `footprint_clearance` inside the drivable area, lanes and junction
    areas alike (`Network.clearance`): where a lane bends tighter than the car can follow, the car may use
    the junction's area beside it, and nowhere does the body leave the road between lanes.

The cost needs no Cartesian conversion, so candidates are ranked by cost first and checked for
feasibility in that order, stopping at the first feasible one: the argmin over the feasible set, usually
after one or two checks. No feasible candidate means the waypoint has no valid trajectory (outcome WR).

The per-AV loops are compiled with numba (no Python loop per AV or per candidate).
"""

from __future__ import annotations

from typing import NamedTuple

import numba
import numpy as np

from ..config import PlannerConfig, VehicleConfig
from ..geometry.collision import corner
from ..geometry.frenet import PathSet
from ..sim.road import ROAD_INSIDE, ROAD_SUBCELLS, RoadClearance, road_clearance

# Columns of a planned trajectory, (N, H + 1, TRAJECTORY_FIELDS).
X, Y, HEADING, SPEED, ACCEL, CURVATURE, S, D, S_DOT, D_DOT, S_DDOT, D_DDOT = range(12)
TRAJECTORY_FIELDS = 12
LOW_SPEED = 0.5
"""Below this speed [m/s] the curvature limit is not checked (the path's heading is undefined at rest)."""
HEADING_SPEED = 0.1
"""Below this speed [m/s] a sample's heading is not the direction of its (s', d'), which turns at random
as both vanish (a stopping plan's last samples pointed 83 degrees off, and the tracker steered to full
lock after them), but the last faster sample's (the path's at the start)."""


STOP_POSITION_WEIGHT = 100.0
"""Cost [1/m^2] of each metre a stop candidate ends short of its stop line, so that an AV stopping for a
light draws up to the line rather than braking as early as it can."""
CLEARANCE_SLACK = 0.03
"""[m] An AV that starts nearer the road's edge than `footprint_clearance` may come this much nearer still:
the signed-distance table is bilinear (off by up to 6 cm at the edge's vertices), so "no nearer" is only
as exact as that."""


class Plan(NamedTuple):
    """Planned trajectories of a batch of AVs."""

    valid: np.ndarray
    """(N,) a feasible trajectory was found."""
    trajectory: np.ndarray
    """(N, H + 1, TRAJECTORY_FIELDS): x, y [m], heading [rad], speed [m/s], acceleration [m/s^2],
    curvature [1/m], s, d [m], s', d' [m/s], s'', d'' [m/s^2] of the rear axle at t = 0, dt, ..., H dt
    (NaN where invalid)."""
    cost: np.ndarray
    """(N,) J of the chosen candidate (inf where invalid)."""
    candidate: np.ndarray
    """(N,) index of the chosen candidate, terminal-time major (-1 where invalid)."""


def take(plan: "Plan", rows: np.ndarray, other: "Plan") -> None:
    """Put `other` (plans for `rows` of `plan`'s AVs) into `plan`, in place."""
    for field in Plan._fields:
        getattr(plan, field)[rows] = getattr(other, field)


class FrenetState(NamedTuple):
    """Frenet state of a batch of AVs' rear axles, each (N,)."""

    s: np.ndarray
    s_dot: np.ndarray
    s_ddot: np.ndarray
    d: np.ndarray
    d_dot: np.ndarray
    d_ddot: np.ndarray


def frenet_state(
    paths: PathSet,
    path: np.ndarray,
    s: np.ndarray,
    d: np.ndarray,
    heading: np.ndarray,
    speed: np.ndarray,
    accel: np.ndarray,
    curvature: np.ndarray | None = None,
) -> FrenetState:
    """Frenet state from the Cartesian state of the rear axle: with dtheta the heading relative to the
    path and kappa_r the path's curvature,
        s' = v cos(dtheta) / (1 - kappa_r d),  d' = v sin(dtheta),  s'' = a cos(dtheta),
        d'' = a sin(dtheta) [+ v^2 cos(dtheta) (kappa - kappa_r / (1 - kappa_r d)) given the AV's own
        curvature kappa = tan(delta) / L: a car going straight where the path bends drifts off it].
    Without `curvature` the AV is taken to turn with the path (the drift term is left out), which makes
    plans that start from a lagging steering angle calmer.
    Below LOW_SPEED a braking AV counts as stopping (no deceleration left): the model clamps speed at 0,
    and a start that keeps braking at standstill would leave every candidate reversing."""
    _, path_heading = paths.to_cartesian(path, s, np.zeros_like(s))
    relative = heading - path_heading
    kappa_r = paths.curvature_at(path, s)
    scale = np.maximum(1.0 - kappa_r * d, 0.1)
    cos, sin = np.cos(relative), np.sin(relative)
    accel = np.where(speed < LOW_SPEED, np.maximum(accel, 0.0), accel)
    d_ddot = accel * sin
    if curvature is not None:
        d_ddot = d_ddot + speed**2 * cos * (curvature - kappa_r / scale)
    return FrenetState(s, speed * cos / scale, accel * cos, d, speed * sin, d_ddot)


class LatticePlanner:
    """Batched Frenet lattice planner on a network's reference paths.

    Args:
        paths: the reference paths (with curvature).
        corridor: (lo, hi) lateral lane bounds per path, sampled every `corridor_spacing` m.
        corridor_spacing: [m].
        config, vehicle, step_length: lattice, limits and sampling step [s].
        clearance: the drivable area's signed distance (`Network.clearance`) on which the body's corners
            must stay; None leaves only the corridor check.
    """

    def __init__(
        self,
        paths: PathSet,
        corridor: tuple[np.ndarray, np.ndarray],
        corridor_spacing: float,
        config: PlannerConfig = PlannerConfig(),
        vehicle: VehicleConfig = VehicleConfig(),
        step_length: float = 0.1,
        clearance: RoadClearance | None = None,
    ):
        self.paths = paths
        if clearance is None:  # no drivable area given: a placeholder table, and no corner check (below)
            self.road = (
                np.full((1, 1), ROAD_INSIDE, dtype=np.int8),
                np.full((1, 1), -1, dtype=np.int64),
                np.zeros((0, ROAD_SUBCELLS + 1, ROAD_SUBCELLS + 1)),
                0.0,
                0.0,
            )
        else:
            grid = clearance.grid
            self.road = (grid.kinds, grid.fine_index, clearance.distance, grid.x0, grid.y0)
        self.config = config
        self.vehicle = vehicle
        self.step_length = step_length
        self.corridor_lo = np.ascontiguousarray(corridor[0])
        self.corridor_hi = np.ascontiguousarray(corridor[1])
        self.corridor_spacing = corridor_spacing
        self.times = np.linspace(config.t_min, config.t_max, config.n_terminal_times)
        self._limits = np.array(
            [
                vehicle.max_speed,
                vehicle.max_accel,
                vehicle.max_decel,
                np.tan(vehicle.max_steer) / vehicle.wheelbase,
                0.5 * vehicle.width,
                0.5 * vehicle.length,
                step_length,
                vehicle.rear_to_centre,
                config.footprint_clearance if clearance is not None else -np.inf,
            ]
        )

    @property
    def n_candidates(self) -> int:
        return self.config.n_terminal_times * self.config.n_terminal_positions

    def plan(
        self,
        path: np.ndarray,
        state: FrenetState,
        d_target: np.ndarray,
        v_target: np.ndarray,
        s_stop: np.ndarray | None = None,
    ) -> Plan:
        """Plan for each AV; see the module docstring. `s_stop` (N,) [m]: arc length of the rear axle that no
        sample may pass (a red light's stop line; inf or None: none). An AV with a stop line whose waypoint
        has no trajectory that keeps behind it gets stop candidates: end speed 0, end positions up to the
        line."""
        n = len(path)
        s_stop = np.full(n, np.inf) if s_stop is None else _f64(s_stop)
        plan = self._plan(path, state, _f64(d_target), _f64(v_target), s_stop, False)
        retry = ~plan.valid & np.isfinite(s_stop)
        if retry.any():
            rows = np.flatnonzero(retry)
            stop = self._plan(
                np.asarray(path)[rows],
                FrenetState(*(np.asarray(a)[rows] for a in state)),
                _f64(d_target)[rows],
                np.zeros(len(rows)),
                s_stop[rows],
                True,
            )
            take(plan, rows, stop)
        return plan

    def _plan(self, path, state, d_target, v_target, s_stop, stop_candidates: bool) -> Plan:
        valid, traj, cost, candidate = _plan_batch(
            *self._geometry(),
            self.corridor_lo,
            self.corridor_hi,
            self.corridor_spacing,
            self.road,
            np.ascontiguousarray(path, dtype=np.int64),
            *(_f64(a) for a in state),
            _f64(d_target),
            _f64(v_target),
            self.times,
            self.config.n_terminal_positions,
            self.config.horizon_steps,
            self._limits,
            self.config.lateral_t_min,
            s_stop,
            stop_candidates,
        )
        return Plan(valid, traj, cost, candidate)

    def evaluate_all(
        self, path: np.ndarray, state: FrenetState, d_target: np.ndarray, v_target: np.ndarray
    ) -> tuple[np.ndarray, np.ndarray]:
        """Cost and feasibility of every candidate of every AV, (N, candidates) each: the exhaustive
        version of what `plan` does lazily (for tests and benchmarks)."""
        costs, feasible = _evaluate_all(
            *self._geometry(),
            self.corridor_lo,
            self.corridor_hi,
            self.corridor_spacing,
            self.road,
            np.ascontiguousarray(path, dtype=np.int64),
            *(_f64(a) for a in state),
            _f64(d_target),
            _f64(v_target),
            self.times,
            self.config.n_terminal_positions,
            self.config.horizon_steps,
            self._limits,
            self.config.lateral_t_min,
        )
        return costs, feasible

    def _geometry(self):
        p = self.paths
        return p.points, p.tangent, p.seg_start, p.n_segments, p.curvature, p.seg_len


def _f64(a) -> np.ndarray:
    return np.ascontiguousarray(a, dtype=np.float64)


# -- compiled kernels ------------------------------------------------------------------------------------
@numba.njit(cache=True)
def _quintic(p0, v0, a0, p1, v1, a1, T):
    """Coefficients c0..c5 of the quintic with the given position, velocity, acceleration at 0 and T."""
    T2 = T * T
    T3 = T2 * T
    T4 = T3 * T
    T5 = T4 * T
    h = p1 - p0 - v0 * T - 0.5 * a0 * T2
    hv = v1 - v0 - a0 * T
    ha = a1 - a0
    c3 = (10.0 * h - 4.0 * hv * T + 0.5 * ha * T2) / T3
    c4 = (-15.0 * h + 7.0 * hv * T - ha * T2) / T4
    c5 = (6.0 * h - 3.0 * hv * T + 0.5 * ha * T2) / T5
    return p0, v0, 0.5 * a0, c3, c4, c5


@numba.njit(cache=True)
def _eval(c, t):
    """Position, velocity, acceleration of quintic coefficients c at time t."""
    p = c[0] + t * (c[1] + t * (c[2] + t * (c[3] + t * (c[4] + t * c[5]))))
    v = c[1] + t * (2.0 * c[2] + t * (3.0 * c[3] + t * (4.0 * c[4] + t * 5.0 * c[5])))
    a = 2.0 * c[2] + t * (6.0 * c[3] + t * (12.0 * c[4] + t * 20.0 * c[5]))
    return p, v, a


@numba.njit(cache=True)
def _sample(lon, lat, T, T_lat, t, s_end, v_f, d_f):
    """Frenet sample at t of a candidate: its speed profile held after T, its lateral move after T_lat."""
    if t <= T:
        s, sd, sdd = _eval(lon, t)
    else:
        s, sd, sdd = s_end + v_f * (t - T), v_f, 0.0
    if t <= T_lat:
        d, dd, ddd = _eval(lat, t)
    else:
        d, dd, ddd = d_f, 0.0, 0.0
    return s, sd, sdd, d, dd, ddd


@numba.njit(cache=True)
def _segment(seg_start, n_seg, s):
    lo, hi = 0, n_seg - 1
    while lo < hi:
        mid = (lo + hi + 1) // 2
        if seg_start[mid] <= s:
            lo = mid
        else:
            hi = mid - 1
    return lo


@numba.njit(cache=True)
def _path_curvature(seg_start, seg_len, curvature, n_seg, s):
    j = _segment(seg_start, n_seg, s)
    frac = min(max((s - seg_start[j]) / max(seg_len[j], 1e-12), 0.0), 1.0)
    return (1.0 - frac) * curvature[j] + frac * curvature[j + 1], j


@numba.njit(cache=True)
def _corridor(lo_row, hi_row, spacing, s):
    """Conservative corridor at s: the narrower of the two neighbouring samples."""
    k = int(np.floor(s / spacing))
    k0 = min(max(k, 0), len(lo_row) - 1)
    k1 = min(max(k + 1, 0), len(lo_row) - 1)
    return max(lo_row[k0], lo_row[k1]), min(hi_row[k0], hi_row[k1])


@numba.njit(cache=True)
def _feasible(
    lon,
    lat,
    T,
    T_lat,
    s0,
    s_end,
    v_f,
    d_f,
    H,
    limits,
    points,
    tangent,
    seg_start,
    seg_len,
    curvature,
    n_seg,
    lo_row,
    hi_row,
    spacing,
    road,
    floor,
    s_stop,
):
    """Is the candidate feasible? `floor` [m] is the least corner clearance allowed (`_floor`); the rear
    axle may not pass arc length `s_stop` [m] (a stop line ahead; inf without one)."""
    v_max, a_max, decel_max, kappa_max = limits[0], limits[1], limits[2], limits[3]
    dt = limits[6]
    eps = 1e-6
    path_end = seg_start[n_seg - 1] + seg_len[n_seg - 1]
    candidate = (lon, lat, T, T_lat, s0, s_end, v_f, d_f)
    geometry = (points, tangent, seg_start, seg_len, curvature, n_seg)
    for n in range(1, H + 1):  # the start sample is the AV's current state
        s, sd, sdd, d, dd, ddd = _sample(lon, lat, T, T_lat, n * dt, s_end, v_f, d_f)
        kappa_ref, _ = _path_curvature(seg_start, seg_len, curvature, n_seg, s0 + s)
        scale = max(1.0 - kappa_ref * d, 0.1)
        speed = np.sqrt((sd * scale) ** 2 + dd * dd)  # Cartesian speed of the rear axle
        if sd < -eps or speed > v_max + 1e-3 or sdd < -decel_max - eps or sdd > a_max + eps:
            return False
        if s0 + s > s_stop + 1e-3:
            return False
        speed2 = sd * sd + dd * dd
        if speed2 > LOW_SPEED * LOW_SPEED:
            # curvature of the (s, d) curve plus the path's own, to first order in kappa_ref d
            kappa = (sd * ddd - dd * sdd) / speed2**1.5 + kappa_ref / max(1.0 - kappa_ref * d, 0.1)
            if abs(kappa) > kappa_max:
                return False
        # the rear axle stays on the lanes beside the path, so a lane that is not there cannot be a target and
        # the car keeps to its side of the road ...
        lo, hi = _corridor(lo_row, hi_row, spacing, s0 + s)
        if d < lo - eps or d > hi + eps:
            return False
        # ... and the body's four corners, where they really are, on the drivable area (lanes and junctions),
        # until the front bumper reaches the path's end (the exit lane ends there; the AV has arrived)
        ahead = s0 + s + limits[7] + limits[5]
        if ahead < path_end and _clearance(candidate, n, limits, geometry, road) < floor:
            return False
    return True


@numba.njit(cache=True)
def _floor(candidate, limits, geometry, road):
    """Least corner clearance [m] a plan from this start may reach: `footprint_clearance`, or, for an AV
    already nearer the edge (in a tight spot), its clearance now less CLEARANCE_SLACK, so that it is never
    trapped where it stands. Sample 0 of every candidate is the start state, so one candidate serves all."""
    return min(limits[8], _clearance(candidate, 0, limits, geometry, road) - CLEARANCE_SLACK)


@numba.njit(cache=True)
def _clearance(candidate, n, limits, geometry, road):
    """Least signed distance [m] from the body's corners to the drivable area's edge at sample n of a
    candidate (rear axle at (s, d), heading along the sampled velocity; the path's heading at rest)."""
    lon, lat, T, T_lat, s0, s_end, v_f, d_f = candidate
    half_width, half_length, dt, rear_to_centre = limits[4], limits[5], limits[6], limits[7]
    s, sd, _, d, dd, _ = _sample(lon, lat, T, T_lat, n * dt, s_end, v_f, d_f)
    x, y, path_heading, _, scale = _pose(*geometry, s0 + s, d)
    heading = path_heading + (np.arctan2(dd, sd * scale) if sd * sd + dd * dd > HEADING_SPEED**2 else 0.0)
    cos_h, sin_h = np.cos(heading), np.sin(heading)
    cx, cy = x + rear_to_centre * cos_h, y + rear_to_centre * sin_h
    least = np.inf
    for c in range(4):
        px, py = corner(cx, cy, cos_h, sin_h, half_length, half_width, c)
        least = min(least, road_clearance(road[0], road[1], road[2], road[3], road[4], px, py))
    return least


@numba.njit(cache=True)
def _candidates(s0, v0, a0, d0, dd0, ddd0, d_f, v_f, times, n_pos, H, dt, lateral_t_min, ds_max):
    """Coefficients (lon, lat), terminal times (of the speed profile per candidate, of the lateral move per
    terminal time: at least `lateral_t_min`) and costs of every candidate, terminal-time major. Terminal
    positions reach at most `ds_max` [m] ahead (inf: no limit; a stop line's distance for stop candidates)."""
    n_t = len(times)
    count = n_t * n_pos
    lon = np.empty((count, 6))
    lat = np.empty((n_t, 6))
    T_lat = np.empty(n_t)
    T_of = np.empty(count)
    s_end = np.empty(count)
    cost = np.empty(count)
    lo = min(v_f, v0) * times[0]
    hi = max(v_f, v0) * times[-1]
    stop = ds_max < np.inf
    if stop:  # stop candidates: end positions from here to the line, the line preferred
        lo, hi = 0.0, max(ds_max, 0.0)
    for j in range(n_t):
        T = times[j]
        T_lat[j] = max(T, lateral_t_min)
        lat[j] = _quintic(d0, dd0, ddd0, d_f, 0.0, 0.0, T_lat[j])
        lat_cost = 0.0
        for n in range(H + 1):
            t = n * dt
            if t <= T_lat[j]:
                d, _, _ = _eval(lat[j], t)
                lat_cost += (d - d_f) ** 2
        for k in range(n_pos):
            ds = lo + (hi - lo) * k / max(n_pos - 1, 1)
            c = j * n_pos + k
            lon[c] = _quintic(0.0, v0, a0, ds, v_f, 0.0, T)
            T_of[c] = T
            s_end[c] = ds
            lon_cost = 0.0
            for n in range(H + 1):
                t = n * dt
                if t <= T:
                    _, sd, _ = _eval(lon[c], t)
                    lon_cost += (sd - v_f) ** 2
            cost[c] = lon_cost + lat_cost + (STOP_POSITION_WEIGHT * (hi - ds) ** 2 if stop else 0.0)
    return lon, lat, T_of, T_lat, s_end, cost


@numba.njit(cache=True)
def _plan_batch(
    points,
    tangent,
    seg_start,
    n_segments,
    curvature,
    seg_len,
    corridor_lo,
    corridor_hi,
    spacing,
    road,
    path,
    s0,
    v0,
    a0,
    d0,
    dd0,
    ddd0,
    d_f,
    v_f,
    times,
    n_pos,
    H,
    limits,
    lateral_t_min,
    s_stop,
    stop_candidates,
):
    n = len(path)
    dt = limits[6]
    valid = np.zeros(n, dtype=np.bool_)
    traj = np.full((n, H + 1, 12), np.nan)
    best_cost = np.full(n, np.inf)
    best = np.full(n, -1, dtype=np.int64)
    for i in range(n):
        p = path[i]
        lon, lat, T_of, T_lat, s_end, cost = _candidates(
            s0[i],
            v0[i],
            a0[i],
            d0[i],
            dd0[i],
            ddd0[i],
            d_f[i],
            v_f[i],
            times,
            n_pos,
            H,
            dt,
            lateral_t_min,
            s_stop[i] - s0[i] if stop_candidates else np.inf,  # stops at the line at the latest
        )
        order = np.argsort(cost, kind="mergesort")  # stable: ties go to the lower index, as argmin
        geometry = (points[p], tangent[p], seg_start[p], seg_len[p], curvature[p], n_segments[p])
        start = (lon[0], lat[0], T_of[0], T_lat[0], s0[i], s_end[0], v_f[i], d_f[i])
        floor = _floor(start, limits, geometry, road)
        for c in order:
            j = c // n_pos
            if _feasible(
                lon[c],
                lat[j],
                T_of[c],
                T_lat[j],
                s0[i],
                s_end[c],
                v_f[i],
                d_f[i],
                H,
                limits,
                points[p],
                tangent[p],
                seg_start[p],
                seg_len[p],
                curvature[p],
                n_segments[p],
                corridor_lo[p],
                corridor_hi[p],
                spacing,
                road,
                floor,
                s_stop[i],
            ):
                valid[i] = True
                best[i] = c
                best_cost[i] = cost[c]
                _fill(
                    traj[i],
                    lon[c],
                    lat[j],
                    T_of[c],
                    T_lat[j],
                    s0[i],
                    s_end[c],
                    v_f[i],
                    d_f[i],
                    H,
                    dt,
                    points[p],
                    tangent[p],
                    seg_start[p],
                    seg_len[p],
                    curvature[p],
                    n_segments[p],
                )
                break
    return valid, traj, best_cost, best


@numba.njit(cache=True)
def _evaluate_all(
    points,
    tangent,
    seg_start,
    n_segments,
    curvature,
    seg_len,
    corridor_lo,
    corridor_hi,
    spacing,
    road,
    path,
    s0,
    v0,
    a0,
    d0,
    dd0,
    ddd0,
    d_f,
    v_f,
    times,
    n_pos,
    H,
    limits,
    lateral_t_min,
):
    n = len(path)
    dt = limits[6]
    count = len(times) * n_pos
    costs = np.empty((n, count))
    feasible = np.zeros((n, count), dtype=np.bool_)
    for i in range(n):
        p = path[i]
        lon, lat, T_of, T_lat, s_end, cost = _candidates(
            s0[i], v0[i], a0[i], d0[i], dd0[i], ddd0[i], d_f[i], v_f[i], times, n_pos, H, dt, lateral_t_min, np.inf
        )
        costs[i] = cost
        geometry = (points[p], tangent[p], seg_start[p], seg_len[p], curvature[p], n_segments[p])
        start = (lon[0], lat[0], T_of[0], T_lat[0], s0[i], s_end[0], v_f[i], d_f[i])
        floor = _floor(start, limits, geometry, road)
        for c in range(count):
            feasible[i, c] = _feasible(
                lon[c],
                lat[c // n_pos],
                T_of[c],
                T_lat[c // n_pos],
                s0[i],
                s_end[c],
                v_f[i],
                d_f[i],
                H,
                limits,
                points[p],
                tangent[p],
                seg_start[p],
                seg_len[p],
                curvature[p],
                n_segments[p],
                corridor_lo[p],
                corridor_hi[p],
                spacing,
                road,
                floor,
                np.inf,
            )
    return costs, feasible


@numba.njit(cache=True)
def _pose(points, tangent, seg_start, seg_len, curvature, n_seg, s, d):
    """Cartesian point at (s, d) [m] on a path, the path's heading there [rad], its curvature and the
    scale 1 - kappa_ref d. The normal turns smoothly along each segment (from the mean of the neighbouring
    segments' tangents at each vertex), so offset points and headings do not jump at the vertices."""
    kappa_ref, j = _path_curvature(seg_start, seg_len, curvature, n_seg, s)
    along = s - seg_start[j]
    frac = min(max(along / max(seg_len[j], 1e-12), 0.0), 1.0)
    ax, ay = tangent[j, 0] + tangent[max(j - 1, 0), 0], tangent[j, 1] + tangent[max(j - 1, 0), 1]
    bx, by = tangent[j, 0] + tangent[min(j + 1, n_seg - 1), 0], tangent[j, 1] + tangent[min(j + 1, n_seg - 1), 1]
    tx, ty = (1.0 - frac) * ax + frac * bx, (1.0 - frac) * ay + frac * by
    norm = np.hypot(tx, ty)
    tx, ty = tx / norm, ty / norm
    x = points[j, 0] + along * tangent[j, 0] - d * ty
    y = points[j, 1] + along * tangent[j, 1] + d * tx
    return x, y, np.arctan2(ty, tx), kappa_ref, max(1.0 - kappa_ref * d, 0.1)


@numba.njit(cache=True)
def _fill(out, lon, lat, T, T_lat, s0, s_end, v_f, d_f, H, dt, points, tangent, seg_start, seg_len, curvature, n_seg):
    """Cartesian trajectory of one candidate: rear-axle position, heading, speed, acceleration, curvature."""
    relative = 0.0
    for n in range(H + 1):
        s, sd, sdd, d, dd, ddd = _sample(lon, lat, T, T_lat, n * dt, s_end, v_f, d_f)
        x, y, path_heading, kappa_ref, scale = _pose(points, tangent, seg_start, seg_len, curvature, n_seg, s0 + s, d)
        speed2 = sd * sd + dd * dd
        if speed2 > HEADING_SPEED**2:  # else the heading of the last sample that moved
            relative = np.arctan2(dd, sd * scale)
        out[n, 0] = x
        out[n, 1] = y
        out[n, 2] = (path_heading + relative + np.pi) % (2.0 * np.pi) - np.pi
        out[n, 3] = np.sqrt((sd * scale) ** 2 + dd * dd)
        out[n, 4] = sdd * np.cos(relative) + ddd * np.sin(relative)
        out[n, 5] = ((sd * ddd - dd * sdd) / speed2**1.5 if speed2 > LOW_SPEED * LOW_SPEED else 0.0) + kappa_ref / scale
        out[n, 6] = s0 + s
        out[n, 7] = d
        out[n, 8] = sd
        out[n, 9] = dd
        out[n, 10] = sdd
        out[n, 11] = ddd
