"""The hierarchical driver: MLL and LLL for every AV (paper §3), below an HLL that gives macro-actions.

At each decision step of the shared clock (every D primitive steps; `env.arrays` runs the clock) the HLL
gives every active AV a macro-action u = (u_lambda, u_nu) in [0, 1]^2, which becomes a waypoint

    lambda_f = lambda_c - 1, lambda_c, lambda_c + 1   for u_lambda < 1/3, in between, > 2/3
    d_f = (lambda_f - lambda_ref) w,   v_f = min(v_max u_nu, speed cap)

(lambda_c the lane the AV is in, counted from the reference lane; lanes are w apart; the speed cap is the
lane's posted speed limit, lowered ahead of a lower one, and of bends if `max_lateral_accel` is set,
`Network.speed_limits`). The MLL plans a
trajectory to it (`decide`); the AVs for which none is feasible are returned, to end with outcome WR.
With the planner seeing the others (`[planner] interaction = "predicted"`, `planning.interaction`) the AVs
plan one after another in `priority_order`, each keeping clear of the plans before it, and an AV without a
safe plan brakes (`_brake`) rather than ending WR.
Every primitive step the LLL tracks the current plan (`act`). A scripted HLL may give (M, K, 2)
alternatives, tried in order until one has a valid trajectory.
"""

from __future__ import annotations

import numpy as np

from ..config import PlannerConfig, TrackerConfig
from ..control.lqr import LqrTracker
from ..planning.interaction import BRAKE_DECEL_SHARE, Others, put_along, put_straight
from ..planning.lattice import D_DDOT, D_DOT, TRAJECTORY_FIELDS, FrenetState, LatticePlanner, X, Y, frenet_state, take
from ..sim.cosim import CoSimulation
from ..sim.signals import COMFORT_DECEL, STOP_MARGIN

REPLAN_TOLERANCE = 0.3
"""Largest distance from the current plan [m] at which a new plan continues its lateral motion."""
CREEP_SPEED = 1.0
"""[m/s] An AV slower than this that finds no plan behind a red line holds where it is, however close to the
line (or just past it) it stands: only a moving AV is in the dilemma zone."""
HOLD_TIME = 0.5
"""[s] A holding AV stops within the distance it covers in this time at its speed (or its braking distance
at COMFORT_DECEL if longer): room for a smooth stop, and none for an AV that stands (no creeping on)."""

LEADER_BRAKE = 4.5
"""[m/s^2] A SUMO car an AV follows may brake this hard (SUMO's default deceleration of a passenger car):
the AV keeps a gap it can stop in (rows `leader_only`)."""
BRAKE_STRETCH_MAX = 4.0
"""Longest braking distance a fallback stop tries, in multiples of the predicted one (`_brake`)."""


def holds_at_red(gap: np.ndarray, speed: np.ndarray) -> np.ndarray:
    """Which AVs without a plan behind their stop line (a red or yellow light's, or a give-way line) hold
    rather than go on, from the gap of their front to the line [m] (negative: past it) and their speed
    [m/s]: all but those in the dilemma zone, which move at CREEP_SPEED or faster and cannot stop before
    the line at COMFORT_DECEL (speed^2 / (2 COMFORT_DECEL) > gap)."""
    return (speed < CREEP_SPEED) | (speed**2 / (2.0 * COMFORT_DECEL) <= gap)


def waypoint(u: np.ndarray, d: np.ndarray, lane_width, max_speed: float) -> tuple[np.ndarray, np.ndarray]:
    """Macro-actions (M, 2), current lateral offsets d (M,) [m] and lane widths (scalar or (M,)) [m] ->
    target offset d_f [m], speed v_f [m/s]."""
    u = np.clip(u, 0.0, 1.0)
    current = np.round(d / lane_width)
    change = np.where(u[:, 0] < 1 / 3, -1.0, np.where(u[:, 0] > 2 / 3, 1.0, 0.0))
    return (current + change) * lane_width, max_speed * u[:, 1]


def _rows(seen: dict, rows: np.ndarray) -> dict:
    """`seen` (`HierarchicalDriver.others`) for `rows` of the batch it was made for."""
    return {"others": seen["others"], "rows": seen["rows"][rows]} if seen else {}


class HierarchicalDriver:
    """MLL + LLL for the AVs of one co-simulation.

    Args:
        sim: the co-simulation whose AVs it drives.
        planner, tracker: configurations of the MLL and the LLL.
    """

    def __init__(
        self, sim: CoSimulation, planner: PlannerConfig = PlannerConfig(), tracker: TrackerConfig = TrackerConfig()
    ):
        network = sim.network
        self.sim = sim
        self.planner_config = planner
        self.tracker_config = tracker
        self.planner = LatticePlanner(
            network.paths,
            network.corridor,
            network.CORRIDOR_SPACING,
            planner,
            sim.vehicle,
            sim.config.step_length,
            network.clearance,
        )
        self.tracker = LqrTracker(tracker, sim.vehicle, sim.config.step_length)
        sim.planner_sees_others = self.planner.sees_others
        self.speed_limit = network.speed_limits(planner.max_lateral_accel, planner.curve_decel)
        """(paths, samples) cap on target speeds [m/s] every CORRIDOR_SPACING m along each path."""
        n, h = sim.n_agents, planner.horizon_steps
        self.plan = np.full((n, h + 1, TRAJECTORY_FIELDS), np.nan)
        """Current plan per slot."""
        self.plan_step = np.zeros(n, dtype=np.int64)
        """Primitive steps since the current plan started."""
        self.macro_action = np.zeros((n, 2))
        """Macro-action of the current plan per slot."""
        self.target = np.zeros((n, 2))
        """Waypoint of the current plan per slot: d_f [m], v_f [m/s]."""

    def decide(self, slots: np.ndarray, u: np.ndarray) -> np.ndarray:
        """Plan for `slots` with macro-actions u, (M, 2), or (M, K, 2) alternatives in order of preference
        (a scripted HLL's fallbacks; the learned HLL gives one). Returns the slots for which no alternative
        has a valid trajectory (WR); the caller ends them."""
        return slots[self._plan_first_valid(slots, u, commit=True)[1]]

    def first_valid(self, slots: np.ndarray, u: np.ndarray) -> np.ndarray:
        """The macro-action (M, 2) that `decide` would take for `slots` from alternatives u (M, K, 2): the
        first with a valid trajectory (the first of all where none has one). Plans only; nothing changes."""
        return self._plan_first_valid(slots, u, commit=False)[0]

    def _plan_first_valid(self, slots: np.ndarray, u: np.ndarray, commit: bool) -> tuple[np.ndarray, np.ndarray]:
        """(chosen macro-actions (M, 2), rows of `slots` without a valid trajectory); with `commit` the
        plans become the slots' current plans. Seeing the others, the AVs plan in `priority_order`, each
        keeping clear of the plans of those before it, and one that finds no safe plan brakes."""
        sim = self.sim
        slots = np.asarray(slots, dtype=np.int64)
        order = self.priority_order(slots) if self.planner.sees_others else np.arange(len(slots))
        slots = slots[order]
        u = u[:, None, :] if u.ndim == 2 else u
        u = u[order]
        chosen = u[:, 0].copy()
        state = self.start_state(sim, slots)
        seen = self.others(slots, state) if self.planner.sees_others else {}
        pending = np.arange(len(slots))
        for option in range(u.shape[1]):
            if not len(pending):
                break
            rows = slots[pending]
            choice = u[pending, option]
            width = sim.network.lane_width_at(sim.route[rows], sim.s[rows], self.planner_config.lane_width)
            d_f, v_f = waypoint(choice, sim.d[rows], width, sim.vehicle.max_speed)
            v_f = np.minimum(v_f, self.speed_cap(rows))
            start = type(state)(*(a[pending] for a in state))
            stop = sim.stop_line[rows]
            these = _rows(seen, pending)
            plan = self.planner.plan(sim.route[rows], start, d_f, v_f, stop, **these)
            unstoppable = ~plan.valid & np.isfinite(stop)
            if unstoppable.any():
                self._hold_or_go(plan, np.flatnonzero(unstoppable), sim.route[rows], start, d_f, v_f, stop, these)
            ok = plan.valid
            chosen[pending[ok]] = choice[ok]
            if commit:
                self._commit(rows[ok], plan.trajectory[ok], choice[ok], d_f[ok], v_f[ok])
            pending = pending[~plan.valid]
        if seen and len(pending):
            pending = self._brake(slots, pending, state, u[:, 0], seen, commit)
        restored = np.empty_like(chosen)
        restored[order] = chosen
        return restored, np.sort(order[pending])

    def _commit(self, slots, trajectory, choice, d_f, v_f) -> None:
        """`slots` follow `trajectory` from now, made for macro-actions `choice` and waypoints (d_f, v_f)."""
        self.plan[slots] = trajectory
        self.plan_step[slots] = 0
        self.macro_action[slots] = choice
        self.target[slots, 0], self.target[slots, 1] = d_f, v_f

    def _brake(self, slots, pending, state: FrenetState, first_choice, seen: dict, commit: bool, stretch=0.0):
        """Rows `pending` of `slots` found no safe plan towards any waypoint: they brake to a stop in their lane
        within their predicted braking distance (BRAKE_DECEL_SHARE of max_decel), the others left unchecked
        since a stop is all they can do (the lattice's hardest-braking candidates). First (`stretch` 0) no
        farther than their stop line (a red light's, a give-way's); one that cannot tries its braking
        distance, then twice and four times it (BRAKE_STRETCH_MAX; accelerating hard as it starts). Returns
        the rows that cannot stop at all (WR)."""
        sim = self.sim
        rows = slots[pending]
        start = type(state)(*(a[pending] for a in state))
        width = sim.network.lane_width_at(sim.route[rows], sim.s[rows], self.planner_config.lane_width)
        d_f, _ = waypoint(np.full((len(rows), 2), 0.5), sim.d[rows], width, sim.vehicle.max_speed)
        v = np.maximum(start.s_dot, 0.0)
        room = max(stretch, 1.0) * v**2 / (2.0 * BRAKE_DECEL_SHARE * sim.vehicle.max_decel) + STOP_MARGIN
        line = start.s + room
        if stretch == 0.0:
            line = np.minimum(line, np.where(sim.stop_line[rows] > start.s, sim.stop_line[rows], np.inf))
        v_f = np.zeros(len(rows))
        plan = self.planner.plan(sim.route[rows], start, d_f, v_f, line, seen["others"], seen["rows"][pending], False)
        ok = plan.valid
        if commit:
            self._commit(rows[ok], plan.trajectory[ok], first_choice[pending][ok], d_f[ok], v_f[ok])
        if not ok.all() and stretch < BRAKE_STRETCH_MAX:
            return self._brake(slots, pending[~ok], state, first_choice, seen, commit, max(2.0 * stretch, 1.0))
        return pending[~ok]

    def priority_order(self, slots: np.ndarray) -> np.ndarray:
        """The order in which `slots` plan when seeing the others: by time to their next junction's entry
        at their speed (at least 1 m/s; 0 inside one, inf past the last), ties by slot; an AV on its way out
        first, then the next one to arrive."""
        sim = self.sim
        time = sim.network.distance_to_junction(sim.route[slots], sim.s[slots]) / np.maximum(sim.speed[slots], 1.0)
        return np.lexsort((slots, time))

    def others(self, slots: np.ndarray, state: FrenetState) -> dict:
        """What `slots` (about to plan from `state`) keep clear of, as `planner.plan`'s keywords: one row per
        AV slot (the AVs not replanning follow their plans, those replanning brake until they commit) and
        one per SUMO vehicle (along its route if it is one of the network's, else straight on); `rows` the
        slots' own."""
        sim, horizon = self.sim, self.planner_config.horizon_steps
        background = sim.background_pose
        others = Others.empty(sim.n_agents + 2 * len(background), horizon)
        replanning = np.zeros(sim.n_agents, dtype=bool)
        replanning[slots] = True
        keep = np.flatnonzero(sim.active & ~replanning & np.isfinite(self.plan[:, 0, X]))
        vehicle = sim.vehicle
        if len(keep):
            self.planner.share_plans(others, keep, self.plan[keep], self.plan_step[keep])
        self.planner.predict_braking(sim.route[slots], state, BRAKE_DECEL_SHARE * vehicle.max_decel, others, slots)
        if len(background):
            half_sizes = np.array(list(sim.background.values()), dtype=np.float64).reshape(-1, 2)
            route = np.array([sim.background_route.get(vid, -1) for vid in sim.background], dtype=np.int64)
            rows, step = sim.n_agents + np.arange(len(background)), sim.config.step_length
            known = route >= 0
            put_straight(others, rows[~known], background[~known], half_sizes[~known], step)
            if known.any():
                paths, accel = sim.network.paths, sim.background_accel[known]
                put_along(others, rows[known], paths, route[known], background[known], accel, half_sizes[known], step)
                # ... and, for the AVs behind them, braking hard: a gap the follower can stop in
                braking = rows[known] + len(background)
                hard = np.full(int(known.sum()), -LEADER_BRAKE)
                put_along(others, braking, paths, route[known], background[known], hard, half_sizes[known], step)
                others.leader_only[braking] = True
        return {"others": others, "rows": slots}

    def _hold_or_go(self, plan, again: np.ndarray, route, start: FrenetState, d_f, v_f, stop, seen: dict) -> None:
        """Rows `again` found no plan behind their stop line: those in the dilemma zone (`holds_at_red` false)
        plan without the line and go on; the others hold: the line moves to where they can stop smoothly
        from where they are (HOLD_TIME; an AV creeping at the line stops there, where it used to drive
        through the red). A hold that still finds no plan goes on too (an AV never ends WR for a line),
        unless the planner sees the others: then the others block it, and it brakes."""
        sub = type(start)(*(a[again] for a in start))
        gap = stop[again] - sub.s + STOP_MARGIN
        hold = holds_at_red(gap, sub.s_dot)
        v = np.maximum(sub.s_dot, 0.0)
        room = np.maximum(v * HOLD_TIME, v**2 / (2.0 * COMFORT_DECEL))
        line = np.where(hold, np.maximum(stop[again], sub.s + room), np.inf)
        v_hold = np.where(hold, 0.0, v_f[again])
        take(plan, again, self.planner.plan(route[again], sub, d_f[again], v_hold, line, **_rows(seen, again)))
        # seeing the others, a holding AV that finds no plan is blocked by them: it brakes (`_brake`), never on
        stuck = again[~plan.valid[again] & ~(hold & bool(seen))]
        if len(stuck):
            sub = type(start)(*(a[stuck] for a in start))
            take(plan, stuck, self.planner.plan(route[stuck], sub, d_f[stuck], v_f[stuck], **_rows(seen, stuck)))

    def speed_cap(self, slots: np.ndarray) -> np.ndarray:
        """Cap on the target speed of `slots` [m/s]: the path's speed limit where each AV is (lane limits,
        bends; `Network.speed_limits`)."""
        sim = self.sim
        spacing = sim.network.CORRIDOR_SPACING
        k = np.clip(np.round(sim.s[slots] / spacing).astype(np.int64), 0, self.speed_limit.shape[1] - 1)
        return self.speed_limit[sim.route[slots], k]

    def forget(self, slots: np.ndarray) -> None:
        """Drop the plans of `slots` (their AVs ended): a new AV there starts from its measured state."""
        self.plan[slots] = np.nan
        self.plan_step[slots] = 0

    def start_state(self, sim: CoSimulation, slots: np.ndarray) -> FrenetState:
        """Where a new plan starts: the measured state, except that an AV within REPLAN_TOLERANCE of its
        current plan keeps that plan's lateral velocity and acceleration (as FRENETIX continues its
        previous trajectory). Measured lateral rates lag in curves whose bend reverses, and a plan that
        starts from them drifts; the longitudinal ones stay measured, since starting from the plan's speed
        left cruise without feasible waypoints at roundabout entries."""
        measured = frenet_state(
            sim.network.paths,
            sim.route[slots],
            sim.s[slots],
            sim.d[slots],
            sim.heading[slots],
            sim.speed[slots],
            sim.accel[slots],
        )
        step = np.minimum(self.plan_step[slots], self.planner_config.horizon_steps)
        planned = self.plan[slots, step]
        near = np.hypot(planned[:, X] - sim.x[slots], planned[:, Y] - sim.y[slots]) < REPLAN_TOLERANCE
        return measured._replace(
            d_dot=np.where(near, planned[:, D_DOT], measured.d_dot),
            d_ddot=np.where(near, planned[:, D_DDOT], measured.d_ddot),
        )

    def act(self) -> tuple[np.ndarray, np.ndarray]:
        """Steering [rad] and acceleration [m/s^2] for every slot tracking its plan (zero where inactive)."""
        sim = self.sim
        steer, accel = np.zeros(sim.n_agents), np.zeros(sim.n_agents)
        driving = np.flatnonzero(sim.active)
        if len(driving):
            # a plan followed past its end holds its last sample (the env replans every D steps)
            window = np.minimum(
                self.plan_step[driving, None] + np.arange(self.tracker_config.horizon_steps + 1),
                self.planner_config.horizon_steps,
            )
            reference = self.plan[driving[:, None], window]
            state = np.column_stack([sim.x[driving], sim.y[driving], sim.heading[driving], sim.speed[driving]])
            controls = self.tracker.track(state, reference)
            steer[driving], accel[driving] = controls.steer, controls.accel
            self.plan_step[driving] += 1
        return steer, accel
