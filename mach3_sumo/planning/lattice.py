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
With `[planner] interaction = "predicted"` a candidate must also keep clear of the others' predicted boxes,
and the cost gains a clearance term (`interaction`); the AVs of one call plan in turn, each seeing the plans
of those before it.

The per-AV loops are compiled with numba (no Python loop per AV or per candidate): the candidates in
`candidates.py`, the feasibility check in `feasibility.py`, the path geometry in `paths.py`; this module holds
the planner and the batch loop.
"""

from __future__ import annotations

from typing import NamedTuple

import numba
import numpy as np

from ..config import PlannerConfig, VehicleConfig
from ..geometry.frenet import PathSet
from ..sim.road import RoadClearance
from .candidates import (
    ACCEL,
    CURVATURE,
    D_DDOT,
    D_DOT,
    HEADING,
    HEADING_SPEED,
    LOW_SPEED,
    S_DDOT,
    S_DOT,
    SPEED,
    TRAJECTORY_FIELDS,
    D,
    Lattice,
    S,
    X,
    Y,
    candidate,
    candidates,
    fill,
)
from .feasibility import Limits, Road, body, clearance_floor, feasible, on_road, within_limits
from .interaction import (
    Avoid,
    Others,
    conflict,
    meets_again,
    nearby,
    predict_braking,
    share,
    share_plans,
    visiting_order,
    within_reach,
)
from .paths import Paths, corridor_of, path_of

INTERACTION_ALTERNATIVES = 1
"""Clear candidates checked after the first one, for a lower J plus clearance term (`_cheapest`)."""

__all__ = [
    "ACCEL",
    "CURVATURE",
    "D",
    "D_DDOT",
    "D_DOT",
    "HEADING",
    "HEADING_SPEED",
    "LOW_SPEED",
    "S",
    "S_DDOT",
    "S_DOT",
    "SPEED",
    "TRAJECTORY_FIELDS",
    "X",
    "Y",
    "FrenetState",
    "LatticePlanner",
    "Plan",
    "frenet_state",
    "take",
]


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
        self.config = config
        self.vehicle = vehicle
        self.step_length = step_length
        self.corridor_spacing = corridor_spacing
        self.times = np.linspace(config.t_min, config.t_max, config.n_terminal_times)
        self._paths = Paths.of(paths, corridor, corridor_spacing)
        self._road = Road.of(clearance)  # None: a placeholder, and footprint_clearance -inf skips the check
        # typed as numba will see them: floats where a config could hold an int
        self._lattice = Lattice(
            self.times,
            int(config.n_terminal_positions),
            int(config.horizon_steps),
            float(step_length),
            float(config.lateral_t_min),
        )
        self._limits = Limits(
            *(
                float(value)
                for value in (
                    vehicle.max_speed,
                    vehicle.max_accel,
                    vehicle.max_decel,
                    np.tan(vehicle.max_steer) / vehicle.wheelbase,
                    0.5 * vehicle.width,
                    0.5 * vehicle.length,
                    vehicle.rear_to_centre,
                    config.footprint_clearance if clearance is not None else -np.inf,
                )
            )
        )
        self._avoid = Avoid(
            config.interaction == "predicted",
            float(config.interaction_margin),
            float(config.clearance_distance),
            float(config.clearance_weight),
            float(vehicle.max_speed * config.horizon_steps * step_length),
            int(config.interaction_checks),
            INTERACTION_ALTERNATIVES,
            visiting_order(int(config.horizon_steps)),
        )
        self._nobody = Others.empty(0, int(config.horizon_steps))

    @property
    def sees_others(self) -> bool:
        """Whether candidates are checked against the others (`[planner] interaction = "predicted"`)."""
        return self._avoid.on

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
        others: Others | None = None,
        rows: np.ndarray | None = None,
        avoid: bool = True,
    ) -> Plan:
        """Plan for each AV, in the order given; see the module docstring. `s_stop` (N,) [m]: arc length of
        the rear axle that no sample may pass (a red light's stop line; inf or None: none). An AV with a stop
        line whose waypoint has no trajectory that keeps behind it gets stop candidates: end speed 0, end
        positions up to the line. `others`: the predicted vehicles candidates must keep clear of (with
        interaction "predicted" and `avoid`), each AV's plan going into its row `rows` (N,) as it is
        chosen (-1: none), so the AVs after it keep clear of it (`interaction`)."""
        n = len(path)
        s_stop = np.full(n, np.inf) if s_stop is None else _f64(s_stop)
        if others is None:
            others, rows = self._nobody, np.full(n, -1, dtype=np.int64)
        seen = (others, np.ascontiguousarray(rows, dtype=np.int64), self._avoid._replace(on=self._avoid.on and avoid))
        plan = self._plan(path, state, _f64(d_target), _f64(v_target), s_stop, False, seen)
        retry = ~plan.valid & np.isfinite(s_stop)
        if retry.any():
            again = np.flatnonzero(retry)
            stop = self._plan(
                np.asarray(path)[again],
                FrenetState(*(np.asarray(a)[again] for a in state)),
                _f64(d_target)[again],
                np.zeros(len(again)),
                s_stop[again],
                True,
                (seen[0], seen[1][again], seen[2]),
            )
            take(plan, again, stop)
        return plan

    def predict_braking(self, path, state: FrenetState, decel: float, others: Others, rows: np.ndarray) -> None:
        """Rows `rows` of `others` (in place): the AVs on `path` from `state` braking at `decel` [m/s^2] to a
        stop at their offsets (`interaction.predict_braking`)."""
        predict_braking(
            self._paths,
            np.ascontiguousarray(path, dtype=np.int64),
            _f64(state.s),
            _f64(state.d),
            _f64(state.s_dot),
            float(decel),
            self.step_length,
            self._limits,
            others,
            np.ascontiguousarray(rows, dtype=np.int64),
        )

    def share_plans(self, others: Others, rows: np.ndarray, plans: np.ndarray, start: np.ndarray) -> None:
        """Rows `rows` of `others` (in place): AVs following `plans` (M, H + 1, fields) from their samples
        `start` (M,) on, with this planner's body (`interaction.share_plans`)."""
        share_plans(
            others,
            np.ascontiguousarray(rows, dtype=np.int64),
            np.ascontiguousarray(plans, dtype=np.float64),
            np.ascontiguousarray(start, dtype=np.int64),
            self._limits,
        )

    def _plan(self, path, state, d_target, v_target, s_stop, stop_candidates: bool, seen) -> Plan:
        """One pass of `_plan_batch`; `seen`: (others, their rows for the AVs, Avoid)."""
        return Plan(*_plan_batch(*self._inputs(path, state, d_target, v_target), s_stop, stop_candidates, *seen))

    def evaluate_all(
        self, path: np.ndarray, state: FrenetState, d_target: np.ndarray, v_target: np.ndarray
    ) -> tuple[np.ndarray, np.ndarray]:
        """Cost and feasibility of every candidate of every AV, (N, candidates) each: the exhaustive
        version of what `plan` does lazily (for tests and benchmarks)."""
        return _evaluate_all(*self._inputs(path, state, d_target, v_target))

    def _inputs(self, path, state, d_target, v_target) -> tuple:
        """The kernels' first arguments: geometry, the batch typed as numba sees it, lattice and limits."""
        return (
            self._paths,
            self._road,
            np.ascontiguousarray(path, dtype=np.int64),
            FrenetState(*(_f64(a) for a in state)),
            _f64(d_target),
            _f64(v_target),
            self._lattice,
            self._limits,
        )


def _f64(a) -> np.ndarray:
    return np.ascontiguousarray(a, dtype=np.float64)


# -- compiled kernels (the candidates' own in candidates.py, feasibility.py, paths.py) ---------------------
@numba.njit(cache=True)
def _plan_batch(paths, road, path, state, d_f, v_f, lattice, limits, s_stop, stop_candidates, others, rows, avoid):
    """For AV i = 0, 1, ... in turn, on path[i] from `state` row i: its cheapest feasible candidate towards
    (d_f[i], v_f[i]) that collides with none of `others` (`interaction`), none passing s_stop[i] (stop
    candidates: ending at it at the latest); its plan then goes into row rows[i] of `others` (-1: none),
    where the AVs after it see it. Returns `Plan`'s fields."""
    n = len(path)
    valid = np.zeros(n, dtype=np.bool_)
    traj = np.full((n, lattice.horizon + 1, TRAJECTORY_FIELDS), np.nan)
    best_cost = np.full(n, np.inf)
    best = np.full(n, -1, dtype=np.int64)
    for i in range(n):
        ds_max = s_stop[i] - state.s[i] if stop_candidates else np.inf  # stops at the line at the latest
        cands = candidates(state, i, d_f[i], v_f[i], lattice, ds_max)
        geometry = path_of(paths, path[i])
        x, y, cos_h, sin_h = body(candidate(cands, 0), 0.0, limits, geometry)
        near = nearby(others, rows[i], x, y, cos_h, sin_h, limits, avoid)
        reach = within_reach(others, near, x, y, limits, avoid, lattice.step)
        c, cost = _cheapest(
            cands, lattice, limits, geometry, corridor_of(paths, path[i]), road, s_stop[i], others, near, reach, avoid
        )
        if c >= 0:
            valid[i] = True
            best[i] = c
            best_cost[i] = cost
            fill(traj[i], candidate(cands, c), lattice, geometry)
            if rows[i] >= 0:
                share(others, rows[i], traj[i], limits)
    return valid, traj, best_cost, best


@numba.njit(cache=True)
def _cheapest(cands, lattice, limits, geometry, corridor, road, s_stop, others, near, reach, avoid):
    """The feasible candidate clear of rows `near` of `others` with the least J plus clearance term, and that
    cost (-1, inf: none). Checked in order of J, stopping once J alone reaches the best total so far: with
    nobody near, the first feasible one. With others near, at most `avoid.checks` candidates are
    considered, and at most `avoid.alternatives` after the first clear one (bounded work per AV: one
    whose cheapest candidates all meet the others brakes). Each candidate meets the vehicle's limits first,
    then the others, then the road edge: cheapest refusal first (the verdict is the same in any order),
    after one sample where the last one collided (`meets_again`)."""
    floor = clearance_floor(candidate(cands, 0), limits, geometry, road)
    best, best_total = -1, np.inf
    checks = clear = 0
    memo = np.full(2, -1, dtype=np.int64)
    for c in np.argsort(cands.cost, kind="mergesort"):  # stable: ties go to the lower index, as argmin
        if cands.cost[c] >= best_total:
            break
        if len(near):
            if checks == avoid.checks or clear > avoid.alternatives:
                break
            checks += 1
        cand = candidate(cands, c)
        if len(near) and meets_again(cand, lattice, limits, geometry, others, near, avoid, memo):
            continue
        if not within_limits(cand, lattice, limits, geometry, corridor, s_stop):
            continue
        extra = 0.0
        if len(near):
            hit, extra = conflict(cand, lattice, limits, geometry, others, near, reach, avoid, memo)
            if hit:
                continue
        if not on_road(cand, lattice, limits, geometry, road, floor):
            continue
        clear += len(near) > 0
        if cands.cost[c] + extra < best_total:
            best, best_total = c, cands.cost[c] + extra
    return best, best_total


@numba.njit(cache=True)
def _evaluate_all(paths, road, path, state, d_f, v_f, lattice, limits):
    """Cost and feasibility of every candidate of every AV (no stop line), (N, candidates) each."""
    n = len(path)
    count = len(lattice.times) * lattice.n_positions
    costs = np.empty((n, count))
    ok = np.zeros((n, count), dtype=np.bool_)
    for i in range(n):
        cands = candidates(state, i, d_f[i], v_f[i], lattice, np.inf)
        costs[i] = cands.cost
        geometry, corridor = path_of(paths, path[i]), corridor_of(paths, path[i])
        floor = clearance_floor(candidate(cands, 0), limits, geometry, road)
        for c in range(count):
            ok[i, c] = feasible(candidate(cands, c), lattice, limits, geometry, corridor, road, floor, np.inf)
    return costs, ok
