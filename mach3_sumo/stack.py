"""The hierarchical driver: HLL -> MLL -> LLL for every AV (paper §3), as a co-simulation policy.

Every D = 4 primitive steps of its own (counted from its entry, as t_{i,k} = k D + t_i^s), an AV asks its
HLL for a macro-action u = (u_lambda, u_nu) in [0, 1]^2, which becomes a waypoint

    lambda_f = lambda_c - 1, lambda_c, lambda_c + 1   for u_lambda < 1/3, in between, > 2/3
    d_f = (lambda_f - lambda_ref) w,   v_f = v_max u_nu

(lambda_c the lane the AV is in, counted from the reference lane; lanes are w apart). The MLL plans a
trajectory to it; when none is feasible the AV ends with outcome WR. Every primitive step the LLL tracks
the current plan. The HLL is a plug-in: `macro_actions(sim, slots)` returns (len(slots), 2) macro-actions,
or (len(slots), K, 2) alternatives tried in order until one has a valid trajectory.
"""

from __future__ import annotations

import numpy as np

from .config import PlannerConfig, TrackerConfig
from .control.lqr import LqrTracker
from .cosim import CoSimulation
from .planning.lattice import D_DDOT, D_DOT, TRAJECTORY_FIELDS, X, Y, FrenetState, LatticePlanner, frenet_state

DECISION_INTERVAL = 4
"""D: primitive steps per planning interval."""
REPLAN_TOLERANCE = 0.3
"""Largest distance from the current plan [m] at which a new plan continues its lateral motion."""


def waypoint(u: np.ndarray, d: np.ndarray, lane_width: float, max_speed: float) -> tuple[np.ndarray, np.ndarray]:
    """Macro-actions (M, 2) and current lateral offsets d (M,) [m] -> target offset d_f [m], speed v_f [m/s]."""
    u = np.clip(u, 0.0, 1.0)
    current = np.round(d / lane_width)
    change = np.where(u[:, 0] < 1 / 3, -1.0, np.where(u[:, 0] > 2 / 3, 1.0, 0.0))
    return (current + change) * lane_width, max_speed * u[:, 1]


class HierarchicalDriver:
    """HLL + MLL + LLL for the AVs of one co-simulation.

    Args:
        hll: the macro-action source (a scripted rule or the learned actor).
        planner, tracker: configurations of the MLL and the LLL.
    """

    sumo_driven = False

    def __init__(self, hll, planner: PlannerConfig = PlannerConfig(), tracker: TrackerConfig = TrackerConfig()):
        self.hll = hll
        self.name = hll.name
        self.planner_config = planner
        self.tracker_config = tracker
        self._sim: CoSimulation | None = None

    def bind(self, sim: CoSimulation) -> None:
        """Build the planner and tracker for `sim`'s network (done on first use)."""
        network = sim.network
        self._sim = sim
        self.planner = LatticePlanner(network.paths, network.corridor, network.CORRIDOR_SPACING,
                                      self.planner_config, sim.vehicle, sim.config.step_length)
        self.tracker = LqrTracker(self.tracker_config, sim.vehicle, sim.config.step_length)
        n, h = sim.n_agents, self.planner_config.horizon_steps
        self.plan = np.full((n, h + 1, TRAJECTORY_FIELDS), np.nan)
        """Current plan per slot."""
        self.plan_step = np.zeros(n, dtype=np.int64)
        """Primitive steps since the current plan started."""
        self.macro_action = np.zeros((n, 2))
        """Last macro-action per slot."""
        self.target = np.zeros((n, 2))
        """Last waypoint per slot: d_f [m], v_f [m/s]."""
        self._vehicle = np.full(n, "", dtype=object)
        self._last_step = 0

    def due(self, sim: CoSimulation) -> np.ndarray:
        """Slots whose AV starts a planning interval now (new AVs at once)."""
        if self._sim is not sim:
            self.bind(sim)
        if sim.step_count < self._last_step:  # a new episode: AV ids start again at av0
            self._vehicle[:] = ""
        self._last_step = sim.step_count
        new = sim.active & (sim.vehicle_id != self._vehicle)
        self._vehicle = np.where(sim.active, sim.vehicle_id, "")
        self.plan_step[new] = DECISION_INTERVAL  # no plan yet
        return sim.active & (self.plan_step >= DECISION_INTERVAL)

    def decide(self, sim: CoSimulation, slots: np.ndarray, u: np.ndarray) -> np.ndarray:
        """Plan for `slots` with macro-actions u, (M, 2), or (M, K, 2) alternatives in order of preference
        (a scripted HLL's fallbacks; the learned HLL gives one). AVs whose every alternative has no valid
        trajectory end with WR. Returns the slots that got a plan."""
        u = u[:, None, :] if u.ndim == 2 else u
        state = self.start_state(sim, slots)
        pending = np.arange(len(slots))
        for option in range(u.shape[1]):
            if not len(pending):
                break
            rows = slots[pending]
            choice = u[pending, option]
            d_f, v_f = waypoint(choice, sim.d[rows], self.planner_config.lane_width, sim.vehicle.max_speed)
            plan = self.planner.plan(sim.route[rows], type(state)(*(a[pending] for a in state)), d_f, v_f)
            ok = rows[plan.valid]
            self.plan[ok] = plan.trajectory[plan.valid]
            self.plan_step[ok] = 0
            self.macro_action[ok] = choice[plan.valid]
            self.target[ok, 0], self.target[ok, 1] = d_f[plan.valid], v_f[plan.valid]
            pending = pending[~plan.valid]
        sim.terminate(slots[pending], "no_trajectory")
        return np.setdiff1d(slots, slots[pending])

    def start_state(self, sim: CoSimulation, slots: np.ndarray) -> FrenetState:
        """Where a new plan starts: the measured state, except that an AV within REPLAN_TOLERANCE of its
        current plan keeps that plan's lateral velocity and acceleration (as FRENETIX continues its
        previous trajectory). Measured lateral rates lag in curves whose bend reverses, and a plan that
        starts from them drifts; the longitudinal ones stay measured, since starting from the plan's speed
        left cruise without feasible waypoints at roundabout entries."""
        measured = frenet_state(sim.network.paths, sim.route[slots], sim.s[slots], sim.d[slots],
                                sim.heading[slots], sim.speed[slots], sim.accel[slots])
        step = np.minimum(self.plan_step[slots], self.planner_config.horizon_steps)
        planned = self.plan[slots, step]
        near = np.hypot(planned[:, X] - sim.x[slots], planned[:, Y] - sim.y[slots]) < REPLAN_TOLERANCE
        return measured._replace(d_dot=np.where(near, planned[:, D_DOT], measured.d_dot),
                                 d_ddot=np.where(near, planned[:, D_DDOT], measured.d_ddot))

    def act(self, sim: CoSimulation) -> tuple[np.ndarray, np.ndarray]:
        """Steering [rad] and acceleration [m/s^2] for every slot (zero where inactive)."""
        due = np.flatnonzero(self.due(sim))
        if len(due):
            self.decide(sim, due, self.hll.macro_actions(sim, due))
        steer, accel = np.zeros(sim.n_agents), np.zeros(sim.n_agents)
        driving = np.flatnonzero(sim.active)
        if len(driving):
            window = self.plan_step[driving, None] + np.arange(self.tracker_config.horizon_steps + 1)
            reference = self.plan[driving[:, None], window]
            state = np.column_stack([sim.x[driving], sim.y[driving], sim.heading[driving], sim.speed[driving]])
            controls = self.tracker.track(state, reference)
            steer[driving], accel[driving] = controls.steer, controls.accel
            self.plan_step[driving] += 1
        return steer, accel
