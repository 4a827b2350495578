"""The planner that sees the others, on a bundled network's real paths: a car standing in the lane is not
driven into, a follower is no reason to race, and an AV's committed plan is what the AVs after it avoid."""

from __future__ import annotations

import numpy as np
import pytest

from mach3_sumo.config import PlannerConfig, VehicleConfig
from mach3_sumo.planning.interaction import Others, put_straight
from mach3_sumo.planning.lattice import S_DOT, FrenetState, LatticePlanner, S
from mach3_sumo.sim.network import Network, resolve_net

VEHICLE = VehicleConfig()


@pytest.fixture(scope="module")
def network():
    return Network(resolve_net("intersection"))


def make_planner(network, interaction="predicted"):
    config = PlannerConfig(interaction=interaction)
    return LatticePlanner(network.paths, network.corridor, network.CORRIDOR_SPACING, config, VEHICLE, 0.1)


def start(s, v, n=1):
    return FrenetState(*(np.full(n, value) for value in (s, v, 0.0, 0.0, 0.0, 0.0)))


def car_at(network, s, speed, path=0):
    """A SUMO car's box (centre x, y, heading, speed) on path `path` at arc length s [m] of its centre."""
    xy, heading = network.paths.to_cartesian(np.array([path]), np.array([s]), np.zeros(1))
    return np.array([[xy[0, 0], xy[0, 1], heading[0], speed]])


def one_car(network, s, speed, horizon=30):
    others = Others.empty(1, horizon)
    put_straight(others, np.array([0]), car_at(network, s, speed), np.array([[2.25, 0.925]]), 0.1)
    return others


def test_a_car_standing_in_the_lane_is_not_driven_into(network):
    """An AV at 8 m/s 20 m behind a standing car's centre (15.5 m between bumpers, rear axle 1 m behind
    our body's rear bumper): towards 8.3 m/s every candidate meets it within 3 s, so none is valid (the
    driver then brakes); a stop is valid and ends behind it; without the check the AV drives on."""
    path, state = np.zeros(1, dtype=np.int64), start(20.0, 8.0)
    car = one_car(network, 20.0 + VEHICLE.rear_to_centre + 20.0, 0.0)
    seeing, blind = make_planner(network), make_planner(network, "off")
    assert not seeing.plan(path, state, np.zeros(1), np.array([8.3]), None, car, np.array([-1])).valid[0]
    assert blind.plan(path, state, np.zeros(1), np.array([8.3])).valid[0]
    stop = seeing.plan(path, state, np.zeros(1), np.zeros(1), np.array([60.0]), car, np.array([-1]))
    assert stop.valid[0]
    front = stop.trajectory[0, :, S] + VEHICLE.rear_to_centre + 0.5 * VEHICLE.length
    assert front.max() < 20.0 + VEHICLE.rear_to_centre + 20.0 - 0.5 * VEHICLE.length  # behind its rear bumper


def test_a_follower_is_left_to_keep_its_distance(network):
    """A car 8 m behind, faster (10 m/s) and the same way: slowing down would meet it, yet it is left out."""
    path, state = np.zeros(1, dtype=np.int64), start(30.0, 6.0)
    car = one_car(network, 30.0 + VEHICLE.rear_to_centre - 8.0, 10.0)
    plan = make_planner(network).plan(path, state, np.zeros(1), np.array([4.0]), None, car, np.array([-1]))
    assert plan.valid[0] and plan.trajectory[0, -1, S_DOT] == pytest.approx(4.0, abs=0.1)


def test_the_av_that_plans_first_shares_its_plan_and_the_next_keeps_clear(network):
    """Two AVs on the same path, the first 12 m ahead, both at 6 m/s: the leader asks for a stop, the
    follower for 8.3 m/s. Planned in one call, leader first, the leader's plan goes into its row and the
    follower, seeing it, has no valid plan towards 8.3 m/s (it would run into the stopping leader); without
    the shared row it has one."""
    planner = make_planner(network)
    path = np.zeros(2, dtype=np.int64)
    state = FrenetState(np.array([42.0, 30.0]), np.full(2, 6.0), *(np.zeros(2) for _ in range(4)))
    others = Others.empty(2, 30)
    plan = planner.plan(path, state, np.zeros(2), np.array([0.0, 8.3]), np.array([60.0, np.inf]), others, np.arange(2))
    assert plan.valid[0] and not plan.valid[1] and others.live[0] and not others.live[1]
    alone = planner.plan(path[1:], FrenetState(*(a[1:] for a in state)), np.zeros(1), np.array([8.3]))
    assert alone.valid[0]


def exhaustive_choice(planner, path, state, d_f, v_f, others):
    """The candidate `plan` should choose for AV 0, every candidate checked in full: feasibility by
    `evaluate_all`, collisions by `conflict` over the whole horizon, the same search rule as `_cheapest`
    (cost order, the J bound, at most INTERACTION_ALTERNATIVES clear ones after the first)."""
    from mach3_sumo.planning.candidates import candidate, candidates
    from mach3_sumo.planning.feasibility import body
    from mach3_sumo.planning.interaction import conflict, nearby, within_reach
    from mach3_sumo.planning.lattice import INTERACTION_ALTERNATIVES
    from mach3_sumo.planning.paths import path_of

    costs, feasible = planner.evaluate_all(path, state, d_f, v_f)
    lattice, limits, avoid = planner._lattice, planner._limits, planner._avoid
    cands = candidates(FrenetState(*(np.asarray(a, dtype=float) for a in state)), 0, d_f[0], v_f[0], lattice, np.inf)
    geometry = path_of(planner._paths, path[0])
    x, y, cos_h, sin_h = body(candidate(cands, 0), 0.0, limits, geometry)
    near = nearby(others, -1, x, y, cos_h, sin_h, limits, avoid)
    reach = within_reach(others, near, x, y, limits, avoid, lattice.step)
    best, best_total, clear = -1, np.inf, 0
    for c in np.argsort(costs[0], kind="stable"):
        if costs[0, c] >= best_total or clear > INTERACTION_ALTERNATIVES:
            break
        if not feasible[0, c]:
            continue
        fresh = np.full(2, -1)  # no sample remembered: the whole horizon
        hit, extra = conflict(candidate(cands, c), lattice, limits, geometry, others, near, reach, avoid, fresh)
        if not hit:
            clear += 1
            if costs[0, c] + extra < best_total:
                best, best_total = int(c), costs[0, c] + extra
    return best


def test_the_early_refusals_choose_what_checking_every_candidate_in_full_chooses(network):
    """`plan` refuses a candidate at the first limit it breaks, and first tries the sample and vehicle the
    previous candidate collided with: over 200 random scenes (an AV at 2-8 m/s towards 0-8.3 m/s, a car on
    any of the junction's paths at 0-6 m/s, the same way or across) it picks the same candidate as the
    exhaustive check, valid in some scenes and blocked in others."""
    rng = np.random.default_rng(1)
    planner, routes = make_planner(network), len(network.routes)
    chosen = []
    for _ in range(200):
        path, state = rng.integers(0, routes, 1), start(rng.uniform(10.0, 40.0), rng.uniform(2.0, 8.0))
        others = Others.empty(1, 30)
        car = car_at(network, rng.uniform(10.0, 60.0), rng.uniform(0.0, 6.0), int(rng.integers(0, routes)))
        put_straight(others, np.array([0]), car, np.array([[2.25, 0.925]]), 0.1)
        d_f, v_f = np.zeros(1), np.array([rng.uniform(0.0, 8.3)])
        plan = planner.plan(path, state, d_f, v_f, None, others, np.array([-1]))
        assert plan.candidate[0] == exhaustive_choice(planner, path, state, d_f, v_f, others)
        chosen.append(plan.candidate[0])
    assert -1 in chosen and max(chosen) >= 0
