"""The lattice's candidate trajectories (numba kernels): quintic polynomials in the Frenet frame, their
samples and costs (`candidates`), and the Cartesian trajectory of the chosen one (`fill`)."""

from __future__ import annotations

from typing import NamedTuple

import numba
import numpy as np

from .paths import pose

# Columns of a planned trajectory, (N, H + 1, TRAJECTORY_FIELDS).
X, Y, HEADING, SPEED, ACCEL, CURVATURE, S, D, S_DOT, D_DOT, S_DDOT, D_DDOT = range(12)
TRAJECTORY_FIELDS = 12
LOW_SPEED = 0.5
"""Below this speed [m/s] the curvature limit is not checked (the path's heading is undefined at rest)."""
HEADING_SPEED = 0.1
"""Below this speed [m/s] a sample keeps the heading of the last faster one (README, Deviations from the paper)."""
STOP_POSITION_WEIGHT = 100.0
"""Cost [1/m^2] of each metre a stop candidate ends short of its stop line, so that an AV stopping for a
light draws up to the line rather than braking as early as it can."""


class Lattice(NamedTuple):
    """How candidates are spread and sampled."""

    times: np.ndarray
    """(N^t,) terminal times [s] of the speed profile."""
    n_positions: int
    """N^nu terminal positions per terminal time."""
    horizon: int
    """H: samples after the start one."""
    step: float
    """[s] between samples."""
    lateral_t_min: float
    """[s] least duration of the lateral move."""


class Candidates(NamedTuple):
    """Every candidate of one AV, terminal-time major: candidate c has terminal time c // n_positions."""

    lon: np.ndarray
    """(count, 6) coefficients of s(t) - s0 [m]."""
    lat: np.ndarray
    """(N^t, 6) coefficients of d(t) [m], one per terminal time."""
    T: np.ndarray
    """(count,) terminal time [s] of the speed profile."""
    T_lat: np.ndarray
    """(N^t,) terminal time [s] of the lateral move."""
    s_end: np.ndarray
    """(count,) s(T) - s0 [m]."""
    cost: np.ndarray
    """(count,) J."""
    n_positions: int
    s0: float
    """[m] arc length at the start."""
    v_f: float
    """[m/s] target speed."""
    d_f: float
    """[m] target offset."""


class Candidate(NamedTuple):
    """One candidate: `Candidates`' fields for its terminal time and position."""

    lon: np.ndarray
    lat: np.ndarray
    T: float
    T_lat: float
    s0: float
    s_end: float
    v_f: float
    d_f: float


@numba.njit(cache=True)
def candidate(cands, c):
    """Candidate c of `Candidates`."""
    j = c // cands.n_positions
    return Candidate(
        cands.lon[c], cands.lat[j], cands.T[c], cands.T_lat[j], cands.s0, cands.s_end[c], cands.v_f, cands.d_f
    )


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
def sample(cand, t):
    """Frenet sample (s - s0, s', s'', d, d', d'') at t [s] of a candidate: its speed profile held after T,
    its lateral move after T_lat."""
    if t <= cand.T:
        s, sd, sdd = _eval(cand.lon, t)
    else:
        s, sd, sdd = cand.s_end + cand.v_f * (t - cand.T), cand.v_f, 0.0
    if t <= cand.T_lat:
        d, dd, ddd = _eval(cand.lat, t)
    else:
        d, dd, ddd = cand.d_f, 0.0, 0.0
    return s, sd, sdd, d, dd, ddd


@numba.njit(cache=True)
def candidates(state, i, d_f, v_f, lattice, ds_max):
    """Every candidate of AV i of the batch `state` (a FrenetState) towards offset d_f [m] and speed v_f
    [m/s], with its cost; the lateral move lasts at least `lateral_t_min`. Terminal positions reach at
    most `ds_max` [m] ahead (inf: no limit; a stop line's distance for stop candidates)."""
    times, n_pos, H, dt = lattice.times, lattice.n_positions, lattice.horizon, lattice.step
    v0, a0 = state.s_dot[i], state.s_ddot[i]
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
        T_lat[j] = max(T, lattice.lateral_t_min)
        lat[j] = _quintic(state.d[i], state.d_dot[i], state.d_ddot[i], d_f, 0.0, 0.0, T_lat[j])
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
    return Candidates(lon, lat, T_of, T_lat, s_end, cost, n_pos, state.s[i], v_f, d_f)


@numba.njit(cache=True)
def fill(out, cand, lattice, path):
    """Cartesian trajectory (H + 1, TRAJECTORY_FIELDS) of one candidate into `out`: rear-axle position,
    heading, speed, acceleration, curvature, then its Frenet samples."""
    relative = 0.0
    for n in range(lattice.horizon + 1):
        s, sd, sdd, d, dd, ddd = sample(cand, n * lattice.step)
        x, y, path_heading, kappa_ref, scale = pose(path, cand.s0 + s, d)
        speed2 = sd * sd + dd * dd
        if speed2 > HEADING_SPEED**2:  # else the heading of the last sample that moved
            relative = np.arctan2(dd, sd * scale)
        out[n, X] = x
        out[n, Y] = y
        out[n, HEADING] = (path_heading + relative + np.pi) % (2.0 * np.pi) - np.pi
        out[n, SPEED] = np.sqrt((sd * scale) ** 2 + dd * dd)
        out[n, ACCEL] = sdd * np.cos(relative) + ddd * np.sin(relative)
        turn = (sd * ddd - dd * sdd) / speed2**1.5 if speed2 > LOW_SPEED * LOW_SPEED else 0.0
        out[n, CURVATURE] = turn + kappa_ref / scale
        out[n, S] = cand.s0 + s
        out[n, D] = d
        out[n, S_DOT] = sd
        out[n, D_DOT] = dd
        out[n, S_DDOT] = sdd
        out[n, D_DDOT] = ddd
