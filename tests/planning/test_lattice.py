"""MLL: the lattice's argmin, boundary conditions, infeasible waypoints, closed forms."""

from __future__ import annotations

import numpy as np
import pytest

from mach3_sumo.planning.lattice import D_DOT, S_DOT, SPEED, D, FrenetState, LatticePlanner, S


@pytest.fixture(scope="module")
def planner(network):
    return LatticePlanner(network.paths, network.corridor, network.CORRIDOR_SPACING)


def states(n, rng, s=(10.0, 120.0), v=(0.0, 8.3), d=(-0.5, 0.5)):
    return FrenetState(
        rng.uniform(*s, n),
        rng.uniform(*v, n),
        rng.uniform(-1, 1, n),
        rng.uniform(*d, n),
        rng.uniform(-0.5, 0.5, n),
        np.zeros(n),
    )


def test_chosen_trajectory_is_the_brute_force_argmin_over_the_feasible_lattice(planner, network):
    rng = np.random.default_rng(0)
    n = 60
    path = rng.integers(0, len(network.routes), n)
    state = states(n, rng)
    d_target = rng.choice([0.0, 3.5, -3.5], n)
    v_target = rng.uniform(0.0, 8.3, n)
    plan = planner.plan(path, state, d_target, v_target)
    costs, feasible = planner.evaluate_all(path, state, d_target, v_target)
    assert costs.shape == (n, 17 * 17)
    for i in range(n):
        if feasible[i].any():
            expected = int(np.argmin(np.where(feasible[i], costs[i], np.inf)))
            assert plan.valid[i] and plan.candidate[i] == expected
            assert plan.cost[i] == pytest.approx(costs[i, expected])
        else:
            assert not plan.valid[i] and plan.candidate[i] == -1
    assert 0 < plan.valid.sum() < n  # both kinds of case occur


def test_boundary_conditions_hold(planner):
    state = FrenetState(*(np.array([x]) for x in (30.0, 6.0, 0.5, 0.2, 0.3, 0.0)))
    plan = planner.plan(np.array([2]), state, np.array([3.5]), np.array([8.0]))
    assert plan.valid[0]
    traj = plan.trajectory[0]
    np.testing.assert_allclose(traj[0, [S, S_DOT, D, D_DOT]], [30.0, 6.0, 0.2, 0.3], atol=1e-12)
    terminal = int(np.ceil(planner.times[plan.candidate[0] // 17] / 0.1 - 1e-9))  # first sample at or after T
    np.testing.assert_allclose(traj[terminal:, D], 3.5, atol=1e-9)  # reached and held
    np.testing.assert_allclose(traj[terminal:, D_DOT], 0.0, atol=1e-9)
    np.testing.assert_allclose(traj[terminal:, S_DOT], 8.0, atol=1e-9)
    np.testing.assert_allclose(np.diff(traj[terminal:, S]), 0.8, atol=1e-9)  # 8 m/s held after T


def test_a_lane_beyond_the_road_edge_has_no_valid_trajectory(planner, network):
    # every bundled route's entry edge has its reference lane plus one more lane on one side only
    for i, route in enumerate(network.routes):
        missing = -3.5 if route.entry_lane == 0 else 3.5
        plan = planner.plan(
            np.array([i, i]),
            FrenetState(*(np.array([x, x]) for x in (20.0, 8.0, 0.0, 0.0, 0.0, 0.0))),
            np.array([missing, -missing]),
            np.array([8.0, 8.0]),
        )
        assert not plan.valid[0], route.id
        assert plan.valid[1], route.id  # the lane that exists is reachable


def test_an_impossible_speed_change_has_no_valid_trajectory(planner):
    # 0 -> 8.3 m/s: a quintic speed ramp over at most 3 s peaks at 1.875 * 8.3 / 3 = 5.2 m/s^2 > 3.06
    still = FrenetState(*(np.array([x]) for x in (20.0, 0.0, 0.0, 0.0, 0.0, 0.0)))
    assert not planner.plan(np.array([0]), still, np.array([0.0]), np.array([8.3])).valid[0]
    assert planner.plan(np.array([0]), still, np.array([0.0]), np.array([4.0])).valid[0]


def test_straight_road_closed_forms():
    """A straight reference path: cruising at v_f is the zero-cost candidate; a lane change follows the
    quintic d(t) = d0 + (d_f - d0)(10 tau^3 - 15 tau^4 + 6 tau^5), tau = t / T."""
    from mach3_sumo.geometry.frenet import PathSet

    paths = PathSet([np.array([[0.0, 0.0], [500.0, 0.0]])])
    corridor = (np.full((1, 1001), -5.25), np.full((1, 1001), 5.25))
    planner = LatticePlanner(paths, corridor, 0.5)
    start = FrenetState(*(np.array([x]) for x in (10.0, 8.0, 0.0, 0.0, 0.0, 0.0)))
    cruise = planner.plan(np.array([0]), start, np.array([0.0]), np.array([8.0]))
    assert cruise.cost[0] == pytest.approx(0.0, abs=1e-12)
    np.testing.assert_allclose(cruise.trajectory[0, :, SPEED], 8.0)
    np.testing.assert_allclose(cruise.trajectory[0, :, S], 10.0 + 0.8 * np.arange(31))
    change = planner.plan(np.array([0]), start, np.array([3.5]), np.array([8.0]))
    T = planner.times[change.candidate[0] // 17]
    t = np.arange(31) * 0.1
    tau = np.minimum(t / T, 1.0)
    np.testing.assert_allclose(change.trajectory[0, :, D], 3.5 * (10 * tau**3 - 15 * tau**4 + 6 * tau**5), atol=1e-9)


def test_frenet_state_of_a_car_on_a_circular_path():
    """On a circle of radius R, a car at the centreline heading along it at v has s' = v, d' = 0; one
    driving straight on (curvature 0) drifts outward: d'' = -v^2 / R."""
    from mach3_sumo.geometry.frenet import PathSet, smooth_polyline
    from mach3_sumo.planning.lattice import frenet_state

    radius, v = 20.0, 6.0
    angle = np.linspace(0.0, np.pi, 200)
    points, curvature = smooth_polyline(np.column_stack([radius * np.cos(angle), radius * np.sin(angle)]))
    paths = PathSet([points], [curvature])
    s = np.array([paths.length[0] / 2])
    _, heading = paths.to_cartesian(np.array([0]), s, np.zeros(1))
    along = frenet_state(paths, np.array([0]), s, np.zeros(1), heading, np.array([v]), np.zeros(1))
    assert along.s_dot[0] == pytest.approx(v, rel=1e-3) and abs(along.d_dot[0]) < 1e-2
    straight = frenet_state(
        paths, np.array([0]), s, np.zeros(1), heading, np.array([v]), np.zeros(1), curvature=np.zeros(1)
    )
    assert straight.d_ddot[0] == pytest.approx(-(v**2) / radius, rel=0.02)


def test_the_body_corners_must_stay_on_the_drivable_area():
    """A straight road 3.2 m wide (y in [-1.6, 1.6]) under a corridor that would allow anything: with the
    rear axle at offset d and the car heading along the road, the corners are at d +- 0.925 m (half the
    1.85 m width), so a car keeping to d = 0.674 m keeps them on and moving to 0.70 m puts the left
    corners 0.025 m off. A car already that near the edge may stay there, no nearer (it is never trapped).
    Without the drivable area every one is feasible."""
    import shapely

    from mach3_sumo.geometry.frenet import PathSet
    from mach3_sumo.sim.road import RoadClearance, RoadGrid

    road = shapely.box(-20.0, -1.6, 520.0, 1.6)
    shapely.prepare(road)
    clearance = RoadClearance.of(road, RoadGrid.of(road))
    paths = PathSet([np.array([[0.0, 0.0], [500.0, 0.0]])])
    corridor = (np.full((1, 1001), -10.0), np.full((1, 1001), 10.0))
    free = LatticePlanner(paths, corridor, 0.5)
    kerbed = LatticePlanner(paths, corridor, 0.5, clearance=clearance)
    cases = [(0.0, 0.0, True), (0.674, 0.674, True), (0.0, 0.70, False), (0.0, -0.70, False)]
    cases += [(0.70, 0.70, True), (0.70, 0.80, False)]
    for d0, d_f, on_road in cases:
        start = FrenetState(*(np.array([x]) for x in (50.0, 5.0, 0.0, d0, 0.0, 0.0)))
        assert free.plan(np.array([0]), start, np.array([d_f]), np.array([5.0])).valid[0]
        assert kerbed.plan(np.array([0]), start, np.array([d_f]), np.array([5.0])).valid[0] == on_road, (d0, d_f)


def test_a_stopping_plan_keeps_its_heading_as_it_comes_to_rest(planner, network):
    """A car at 2 m/s, 0.3 m beside the path and moving back to it, stops: near rest s' and d' both vanish
    and the direction of (s', d') turns at random (a stopping plan's last samples pointed 83 degrees off,
    and the tracker steered to full lock). The heading turns smoothly (a 0.1 s sample apart, by less than
    3 degrees) and holds once the car is at rest."""
    from mach3_sumo.planning.lattice import HEADING

    state = FrenetState(*(np.array([x]) for x in (40.0, 2.0, -1.0, 0.3, -0.3, 0.0)))
    plan = planner.plan(np.array([0]), state, np.array([0.0]), np.array([0.0]))
    assert plan.valid[0]
    traj = plan.trajectory[0]
    assert traj[-1, SPEED] < 0.05  # at rest by the end
    _, path_heading = network.paths.to_cartesian(np.zeros(len(traj), dtype=np.int64), traj[:, S], np.zeros(len(traj)))
    relative = (traj[:, HEADING] - path_heading + np.pi) % (2 * np.pi) - np.pi
    assert np.abs(np.diff(relative)).max() < np.radians(3)
    at_rest = traj[:, SPEED] < 0.1
    assert at_rest.any() and np.ptp(relative[at_rest]) < 1e-3


def test_a_stop_line_ahead_is_never_passed_and_stop_candidates_end_at_it():
    """A straight road, 8 m/s, a stop line 20 m ahead of the rear axle. Cruising on at 8 m/s would pass it
    within the 3 s horizon (24 m): with the line, the planner falls back to its stop candidates (end speed
    0, end position at most the line) and the plan stops behind it; braking from 8 m/s over 20 m needs
    8^2 / (2 * 20) = 1.6 m/s^2 on average, within reach. Without the line the plan cruises through."""
    from mach3_sumo.geometry.frenet import PathSet

    paths = PathSet([np.array([[0.0, 0.0], [500.0, 0.0]])])
    corridor = (np.full((1, 1001), -5.25), np.full((1, 1001), 5.25))
    planner = LatticePlanner(paths, corridor, 0.5)
    start = FrenetState(*(np.array([x]) for x in (10.0, 8.0, 0.0, 0.0, 0.0, 0.0)))
    free = planner.plan(np.array([0]), start, np.array([0.0]), np.array([8.0]))
    assert free.trajectory[0, -1, S] == pytest.approx(34.0)
    line = np.array([30.0])
    stopped = planner.plan(np.array([0]), start, np.array([0.0]), np.array([8.0]), s_stop=line)
    assert stopped.valid[0]
    assert stopped.trajectory[0, :, S].max() <= 30.0 + 1e-3
    assert stopped.trajectory[0, -1, S_DOT] == pytest.approx(0.0, abs=1e-6)  # standing at the end ...
    # ... drawn up towards the line: a smooth stop in the 3 s horizon covers at most about 16 m here (a
    # quintic from 8 m/s to rest in 3 s with the accelerations in bounds), where the earliest stop is 12 m
    assert 25.0 <= stopped.trajectory[0, -1, S] <= 30.0
    # a stop line already too close to stop for (2 m at 8 m/s: 16 m/s^2) leaves no valid trajectory
    assert not planner.plan(np.array([0]), start, np.array([0.0]), np.array([8.0]), s_stop=np.array([12.0])).valid[0]
    # a line far beyond the horizon changes nothing
    far = planner.plan(np.array([0]), start, np.array([0.0]), np.array([8.0]), s_stop=np.array([200.0]))
    np.testing.assert_array_equal(far.trajectory, free.trajectory)
