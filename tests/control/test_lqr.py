"""LLL: Riccati gains against python-control's dlqr; closed-loop tracking of planned trajectories."""

from __future__ import annotations

import control
import numpy as np
import pytest

from mach3_sumo.config import PlannerConfig, TrackerConfig, VehicleConfig
from mach3_sumo.control.lqr import LqrTracker, linearise, riccati_gains
from mach3_sumo.env.driver import REPLAN_TOLERANCE
from mach3_sumo.planning.lattice import D_DDOT, D_DOT, LatticePlanner, frenet_state
from mach3_sumo.sim.vehicle import bicycle_step

CAR = VehicleConfig()


def test_time_invariant_gains_converge_to_dlqr():
    """Straight line at 8 m/s: the linearised model is time-invariant and the finite-horizon Riccati
    recursion must converge to the infinite-horizon solution, u = -K z with cross weight N = C'QD."""
    tracker = LqrTracker()
    A, B, C, D = linearise(np.array([0.0, 0.0, 0.3, 8.0]), np.array([0.0, 0.0]), tracker._params)
    Q, R = tracker.Q, tracker.R
    gains = riccati_gains(A, B, C, D, Q, R, horizon=400)

    def sym(m):  # products like C'QC are symmetric up to rounding; dlqr insists on exactly
        return 0.5 * (m + m.T)

    K, _, _ = control.dlqr(A, B, sym(C.T @ Q @ C), sym(R + D.T @ Q @ D), C.T @ Q @ D)
    np.testing.assert_allclose(gains[0], -K, rtol=1e-6, atol=1e-8)


def test_short_horizon_gain_is_the_one_step_closed_form():
    """With one step the gain is -(R' + B'P B)^-1 (B'P A + N'), P = C'QC (terminal), R' = R + D'QD."""
    tracker = LqrTracker()
    A, B, C, D = linearise(np.array([1.0, 2.0, -0.5, 5.0]), np.array([0.1, 0.5]), tracker._params)
    Q, R = tracker.Q, tracker.R
    P = C.T @ Q @ C
    expected = -np.linalg.solve(R + D.T @ Q @ D + B.T @ P @ B, B.T @ P @ A + D.T @ Q @ C)
    np.testing.assert_allclose(riccati_gains(A, B, C, D, Q, R, horizon=1)[0], expected, rtol=1e-9)


def closed_loop(
    network, route_id, s_start, d_target, v_target, speed=8.0, steps=400, d_start=0.0, planner_config=PlannerConfig()
):
    """Plan every 4 steps and track every step on our bicycle model; errors to the plan [m], the final
    Frenet point and the applied steering angles [rad]."""
    planner = LatticePlanner(network.paths, network.corridor, network.CORRIDOR_SPACING, planner_config)
    tracker = LqrTracker(TrackerConfig())
    path = np.array([network.route_index[route_id]])
    xy, heading = network.paths.to_cartesian(path, np.array([s_start]), np.array([d_start]))
    x, y, th, v, a = xy[0, 0], xy[0, 1], heading[0], speed, 0.0
    errors, segment, plan, m, steers = [], None, None, 0, []
    for k in range(steps):
        f = network.paths.to_frenet(path, np.array([[x, y]]), segment)
        segment = f.segment
        if f.s[0] > network.paths.length[path[0]] - 12:
            break
        if k % 4 == 0:
            state = frenet_state(network.paths, path, f.s, f.d, np.array([th]), np.array([v]), np.array([a]))
            if plan is not None and np.hypot(*(plan.trajectory[0, m, :2] - [x, y])) < REPLAN_TOLERANCE:
                # as the driver does (`HierarchicalDriver.start_state`): keep the plan's lateral rates
                state = state._replace(d_dot=plan.trajectory[:, m, D_DOT], d_ddot=plan.trajectory[:, m, D_DDOT])
            plan = planner.plan(path, state, np.array([d_target]), np.array([v_target]))
            assert plan.valid[0]
            m = 0
        controls = tracker.track(np.array([[x, y, th, v]]), plan.trajectory[:, m : m + 5])
        assert abs(controls.steer[0]) <= CAR.max_steer + 1e-12
        assert -CAR.max_decel - 1e-12 <= controls.accel[0] <= CAR.max_accel + 1e-12
        assert -1 <= controls.throttle[0] <= 1
        out = bicycle_step(*(np.array([q]) for q in (x, y, th, v)), controls.steer, controls.accel, 0.1, CAR)
        steers.append(out.steer[0])
        x, y, th, v, a = out.x[0], out.y[0], out.heading[0], out.speed[0], out.accel[0]
        m += 1
        target = plan.trajectory[0, m]
        errors.append(np.hypot(x - target[0], y - target[1]))
    final = network.paths.to_frenet(path, np.array([[x, y]]))
    return np.array(errors), final, np.array(steers)


@pytest.mark.parametrize("route_id,turn", [("r_E_in_N_out", "right turn"), ("r_E_in_S_out", "left turn")])
def test_tracking_error_through_a_junction_turn_stays_under_15_cm(route_id, turn):
    from mach3_sumo.sim.network import Network, resolve_net

    errors, final, _ = closed_loop(Network(resolve_net("intersection")), route_id, 60.0, 0.0, 6.0)
    assert len(errors) > 200
    assert errors.max() < 0.15, turn  # [m]
    assert errors.mean() < 0.02
    assert abs(final.d[0]) < 0.05


def test_tracking_error_during_a_lane_change_stays_under_30_cm():
    from mach3_sumo.sim.network import Network, resolve_net

    errors, final, _ = closed_loop(Network(resolve_net("intersection")), "r_E_in_W_out", 30.0, 3.5, 8.3, speed=8.3)
    assert errors.max() < 0.30  # [m], the lattice's fastest lane change is abrupt
    assert errors.mean() < 0.02
    assert final.d[0] == pytest.approx(3.5, abs=0.05)


def test_tracker_equals_a_textbook_numpy_solve_of_the_same_problem():
    """The benchmark's baseline (one AV, numpy matrices, np.linalg.solve per stage) and the batched
    compiled tracker solve the same finite-horizon problem: same controls."""
    from mach3_sumo.bench.stack import numpy_track, straight_reference

    tracker = LqrTracker()
    state, reference = straight_reference(tracker)
    for offset in (0.0, 0.2, -0.5):
        start = state + np.array([0.0, offset, 0.0, 0.0])
        ours = tracker.track(start[None], reference[None])
        np.testing.assert_allclose(numpy_track(tracker, start, reference), [ours.steer[0], ours.accel[0]], atol=1e-10)


@pytest.mark.parametrize("lateral_t_min,bound", [(1.0, 0.5), (0.4, None)])
def test_an_offset_is_corrected_without_a_steering_pulse(lateral_t_min, bound):
    """0.15 m beside a straight lane at 8 m/s, keep the lane. Worked by hand: a quintic lateral move of
    h = 0.15 m over T = 1 s has its largest lateral jerk 60 h / T^3 = 9 m/s^3 at the start, so the
    steering rate peaks near L jerk / v^2 = 2.5 * 9 / 64 = 0.35 rad/s; we allow 0.5 rad/s for tracking.
    Over the paper's shortest 0.4 s the same formula gives 5.5 rad/s: the pulse the lateral minimum
    duration removes."""
    from mach3_sumo.sim.network import Network, resolve_net

    _, final, steers = closed_loop(
        Network(resolve_net("intersection")),
        "r_E_in_W_out",
        20.0,
        0.0,
        8.0,
        steps=60,
        d_start=0.15,
        planner_config=PlannerConfig(lateral_t_min=lateral_t_min),
    )
    rate = np.abs(np.diff(steers)) / 0.1
    assert abs(final.d[0]) < 0.02  # corrected
    if bound is not None:
        assert rate.max() < bound
    else:
        assert rate.max() > 1.0
