"""The hierarchical stack in SUMO: the planner keeps AVs on the road; yielding collides less."""

from __future__ import annotations

import collections

import numpy as np
import pytest
from conftest import lone_av_up_its_approach

from mach3_sumo.config import Config, PlannerConfig, SimConfig
from mach3_sumo.env.arrays import Mach3ArrayEnv
from mach3_sumo.env.driver import holds_at_red, waypoint
from mach3_sumo.episodes import hll_step, run_hll_episode
from mach3_sumo.policy.registry import make_policy

PAPER_MLL = PlannerConfig(interaction="off")


def outcomes(net, policy, horizon=1000, seed=0, interaction="predicted"):
    hll = make_policy(policy)
    env = Mach3ArrayEnv(Config(sim=SimConfig(net=net, horizon=horizon), planner=PlannerConfig(interaction=interaction)))
    try:
        return collections.Counter(r.outcome for r in run_hll_episode(env, hll, seed)), hll
    finally:
        env.close()


def test_waypoint_follows_the_paper_lane_formula():
    u = np.array([[0.1, 0.0], [0.5, 0.5], [0.9, 1.0], [0.2, 0.25]])
    d = np.array([0.2, 3.4, 0.0, 3.6])  # lanes 0, 1, 0, 1 from the reference lane
    d_f, v_f = waypoint(u, d, 3.5, 8.3)
    np.testing.assert_allclose(d_f, [-3.5, 3.5, 3.5, 0.0])
    np.testing.assert_allclose(v_f, [0.0, 4.15, 8.3, 2.075])


@pytest.mark.parametrize("net", ["roundabout", "intersection"])
def test_cruise_stays_on_the_road_and_collides_at_conflict_points_with_the_papers_mll(net):
    counts, _ = outcomes(net, "cruise", interaction="off")
    assert counts["offroad"] == 0
    assert counts["no_trajectory"] == 0
    assert counts["success"] > 0
    assert counts["collision"] > 0


@pytest.mark.parametrize("net", ["roundabout", "intersection"])
def test_a_planner_that_sees_the_others_keeps_even_cruise_from_colliding(net):
    """`cruise` gives way to nobody; its AVs cross each other's paths at the junction all the time. Seeing
    the others, each keeps clear of the plans of those that planned before it, or brakes: no collision,
    and braking instead of WR leaves at most one AV without any plan."""
    counts, _ = outcomes(net, "cruise")
    assert counts["collision"] == 0 and counts["offroad"] == 0
    assert counts["no_trajectory"] <= 1 and counts["success"] > 60


def test_yield_stays_on_the_road_at_the_intersection():
    counts, _ = outcomes("intersection", "yield")
    assert counts["offroad"] == 0 and counts["success"] > 0


def test_yield_does_not_lock_the_intersection():
    """Seed 3 once locked 25 of the intersection's AVs for good: one queued behind an AV inside the junction
    that gave way to a later one, which gave way to the first queue's member. With the queue's order
    inherited by its leader every wait points to an earlier AV, so the junction always clears."""
    counts, _ = outcomes("intersection", "yield", seed=3)
    assert counts["timeout"] <= 2 and counts["success"] > 0


def test_yield_collides_less_than_cruise():
    cruise, _ = outcomes("roundabout", "cruise", interaction="off")
    yielding, _ = outcomes("roundabout", "yield", interaction="off")
    assert yielding["collision"] < cruise["collision"] / 2
    assert yielding["success"] > 0


def test_sumo_drivers_never_run_into_an_av_from_behind():
    """With background traffic, the AV-background collisions are the AVs' own (the SUMO car ahead or
    crossing), never a SUMO car running into an AV from behind: SUMO's drivers see the AVs where they are.
    The episode table counts them in `rear_ended_by_sumo`. `cruise` gives way to no one, so it meets SUMO's
    cars often (`yield` no longer collides with them at all here)."""
    sim = SimConfig(net="roundabout", agents=20, horizon=400, background=900.0)
    env = Mach3ArrayEnv(Config(sim=sim, planner=PAPER_MLL))  # seeing the others, cruise does not meet them
    try:
        records = [r for seed in (0, 1) for r in run_hll_episode(env, make_policy("cruise"), seed, drain=True)]
    finally:
        env.close()
    with_background = [r for r in records if r.collided_with_kind == "background"]
    assert with_background  # the check below is not vacuous
    assert not any(r.rear_ended for r in with_background)


def test_yield_does_not_wait_for_every_background_car():
    """Background cars (route unknown) once counted as inside a junction, first in every order: among
    600 veh/h of them `yield`'s AVs waited until they timed out (TR 72 %). They now get the time to the
    nearest junction area, like an AV's key."""
    sim = SimConfig(net="intersection", agents=10, horizon=400, background=600.0)
    env = Mach3ArrayEnv(Config(sim=sim, planner=PAPER_MLL))  # yield's own keys, not the planner's caution
    try:
        counts = collections.Counter(r.outcome for r in run_hll_episode(env, make_policy("yield"), 0, drain=True))
    finally:
        env.close()
    assert counts["success"] > 2 * counts["timeout"]


def test_a_new_episode_plans_afresh():
    """AV ids restart at av0 after a reset: the driver must not reuse the last episode's plans."""
    hll = make_policy("cruise")
    env = Mach3ArrayEnv(Config(sim=SimConfig(net="intersection", horizon=62, agents=4, drain=False)))
    try:
        first = run_hll_episode(env, hll, 0)  # cut mid-interval
        second = run_hll_episode(env, hll, 0)
        assert first == second  # same seed, same episode, whatever came before
    finally:
        env.close()


def test_first_valid_names_the_alternative_decide_takes_and_changes_nothing():
    """v_max from standstill is out of the planner's reach; 3 m/s (a scripted HLL's step) is not (the paper's
    MLL: seeing the others, an AV without a plan brakes instead)."""
    env = Mach3ArrayEnv(Config(sim=SimConfig(net="intersection", agents=4, drain=False), planner=PAPER_MLL))
    try:
        decision = env.reset(0)
        slots = np.flatnonzero(decision.mask)
        assert len(slots) and (env.sim.speed[slots] == 0).all()
        step = 3.0 / env.sim.vehicle.max_speed
        alternatives = np.array([[[0.5, 1.0], [0.5, step]]] * len(slots))
        plans = env.driver.plan.copy()
        chosen = env.driver.first_valid(slots, alternatives)
        np.testing.assert_array_equal(env.driver.plan, plans)  # a dry run
        np.testing.assert_allclose(chosen, alternatives[:, 1])
        assert not len(env.driver.decide(slots, alternatives))
        np.testing.assert_allclose(env.driver.macro_action[slots], chosen)
        assert len(env.driver.decide(slots, alternatives[:, 0])) == len(slots)  # v_max alone: WR for all
    finally:
        env.close()


def test_only_a_moving_av_that_cannot_stop_before_the_line_goes_on_at_red():
    """COMFORT_DECEL 3 m/s^2, CREEP_SPEED 1 m/s. Braking distances v^2 / 6: 10 m/s 16.7 m, 6 m/s 6 m."""
    gap = np.array([0.5, -0.5, 5.0, 20.0, 6.0, 0.0, 0.0])  # front bumper to the line [m]
    speed = np.array([0.4, 0.3, 10.0, 10.0, 6.0, 0.99, 1.0])  # [m/s]
    np.testing.assert_array_equal(
        holds_at_red(gap, speed),
        # creeping at the line, creeping just past it: hold; 16.7 m > 5 m: the dilemma zone, go on;
        # 16.7 m <= 20 m and 6 m <= 6 m: stop; below the creep speed: hold; moving at it, 1/6 m > 0: go on
        [True, True, False, True, True, True, False],
    )


def test_an_av_behind_a_braking_sumo_car_stops_behind_it():
    """A SUMO car 20 m ahead in the AV's lane at 8 m/s brakes to a stop and stays (setSpeed 0: at SUMO's
    own 4.5 m/s^2); the AV (`cruise`: up to v_max, giving way to nobody) keeps a gap it can stop in and
    stops behind it."""
    env, decision = lone_av_up_its_approach()
    sim = env.sim
    try:
        api, av = sim.bridge.api, str(sim.vehicle_id[0])
        route = sim.network.routes[sim.route[0]]
        position, lane = api.vehicle.getLanePosition(av), api.vehicle.getLaneIndex(av)
        api.vehicle.add("car", route.id, departLane=str(lane), departPos=str(position + 20.0), departSpeed="8")
        api.vehicle.setLaneChangeMode("car", 0)
        records, cruise = [], make_policy("cruise")
        for interval in range(40):
            if interval == 8:
                api.vehicle.setSpeed("car", 0.0)
            step, decision = hll_step(env, cruise, decision)
            records += step.records
        assert "car" in sim.background and not records  # the AV neither collided nor ended otherwise
        assert sim.speed[0] < 0.5 and api.vehicle.getSpeed("car") < 0.1
        moved, gap = api.vehicle.getLanePosition(av) - position, api.vehicle.getLanePosition("car") - position
        assert moved > 5.0 and gap - moved > sim.vehicle.length  # it drove up, and stands behind the car
    finally:
        env.close()
