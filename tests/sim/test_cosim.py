"""Episodes on real SUMO: outcomes, SUMO routes of moved AVs, background traffic, determinism."""

from __future__ import annotations

import collections

import numpy as np
import pytest
from conftest import sumo_sees_speeds

from mach3_sumo.config import SimConfig
from mach3_sumo.episodes import run_episode
from mach3_sumo.policy.scripted import SumoPolicy, TrackPolicy
from mach3_sumo.results.kpi import OUTCOMES
from mach3_sumo.sim.cosim import CoSimulation


def episode(net, policy, horizon=500, seed=0, **kwargs):
    sim = CoSimulation(SimConfig(net=net, horizon=horizon, **kwargs), sumo_driven=policy.sumo_driven)
    try:
        return run_episode(sim, policy, seed), sim
    finally:
        sim.close()


@pytest.mark.parametrize("net", ["roundabout", "intersection"])
@pytest.mark.parametrize("policy", [SumoPolicy(), TrackPolicy()], ids=["sumo", "track"])
def test_every_av_that_entered_ends_with_exactly_one_outcome(net, policy):
    records, sim = episode(net, policy)
    ids = [r.vehicle_id for r in records]
    assert len(ids) == len(set(ids))
    assert {r.outcome for r in records} <= set(OUTCOMES)
    # Every AV handed out a slot got an outcome: reset placements and re-insertions alike.
    assert len(records) >= sim.n_agents
    assert all(
        0 <= r.entry_step <= r.end_step <= sim.step_count and r.steps == r.end_step - r.entry_step for r in records
    )
    counts = collections.Counter(r.outcome for r in records)
    assert counts["success"] > 0
    if policy.name == "track":
        assert counts["collision"] > 0  # it ignores everyone: conflict points
        assert counts["offroad"] == 0  # but it stays on its path
    else:
        assert counts["collision"] == 0  # SUMO's drivers keep their gaps
    assert not sim.active.any()


@pytest.mark.parametrize("policy", [SumoPolicy(), TrackPolicy()], ids=["sumo", "track"])
def test_episode_protocol_entries_before_the_horizon_then_drain(policy):
    """MetaDrive's protocol: AVs enter only during the first `horizon` steps, at decision steps; the
    episode then runs until every AV has ended, so nobody is left driving and the timeouts are real."""
    records, sim = episode("roundabout", policy, horizon=300)
    assert all(r.entry_step < 300 and r.entry_step % 4 == 0 for r in records)
    assert sim.step_count > 300  # it drained past the horizon
    assert max(r.end_step for r in records) == sim.step_count
    assert all(r.outcome != "timeout" for r in records)  # 1000 steps are enough for one trip here
    assert sim.done and not sim.active.any()


def test_per_av_step_limit_times_out():
    records, sim = episode("roundabout", SumoPolicy(), horizon=100, av_max_steps=60)
    assert records and all(r.steps <= 60 for r in records)
    assert all(r.outcome == "timeout" and r.steps == 60 for r in records if r.outcome != "success")
    assert sim.step_count <= 100 + 60


def test_hard_cap_ends_an_episode_that_never_drains():
    records, sim = episode("roundabout", SumoPolicy(), horizon=100, max_episode_steps=150)
    assert sim.step_count == 150
    driving_at_cap = [r for r in records if r.end_step == 150]
    assert driving_at_cap and all(r.outcome == "timeout" for r in driving_at_cap)


def test_training_cut_at_the_horizon_is_a_truncation():
    records, sim = episode("intersection", TrackPolicy(), horizon=120, drain=False)
    assert sim.step_count == 120
    cut = [r for r in records if r.end_step == 120 and r.outcome == "cut"]
    assert cut and not any(r.outcome == "timeout" for r in records)


def test_moved_avs_keep_their_sumo_route_and_lane():
    """The SUMO route of a moveToXY AV stays the route it drives, so background cars yield correctly."""
    sim = CoSimulation(SimConfig(net="intersection", horizon=300, agents=10))
    policy = TrackPolicy()
    sim.reset(3)
    checked = 0
    try:
        while not sim.done:
            sim.step(*policy.act(sim))
            for k in np.flatnonzero(sim.active):
                vid = sim.vehicle_id[k]
                route = sim.network.routes[sim.route[k]]
                assert sim.bridge.route_of(vid) == route.edges
                assert sim.bridge.lane_of(vid) in route.lanes
                checked += 1
    finally:
        sim.close()
    assert checked > 1000


def test_background_traffic_is_present_and_moving():
    sim = CoSimulation(SimConfig(net="roundabout", horizon=400, agents=8, background=900.0), sumo_driven=True)
    sim.reset(0)
    seen, moved = set(), 0.0
    try:
        previous = {}
        while not sim.done:
            sim.step()
            for vid, row in zip(sim.background, sim.background_pose, strict=True):
                seen.add(vid)
                if vid in previous:
                    moved += np.hypot(*(row[:2] - previous[vid]))
            previous = {vid: row[:2].copy() for vid, row in zip(sim.background, sim.background_pose, strict=True)}
    finally:
        sim.close()
    assert len(seen) > 20  # 900 veh/h x 4 entries over 40 s: about 40 cars
    assert moved > 1000.0  # [m]


def test_no_background_by_default():
    records, sim = episode("roundabout", SumoPolicy(), horizon=100)
    assert not sim.background


def test_track_avs_still_collide_among_background_traffic():
    records, sim = episode("intersection", TrackPolicy(), horizon=600, background=1200.0, agents=6)
    assert any(r.outcome == "collision" for r in records)


def test_same_seed_same_records_other_seed_other_records():
    first, _ = episode("intersection", TrackPolicy(), horizon=300, seed=5)
    second, _ = episode("intersection", TrackPolicy(), horizon=300, seed=5)
    third, _ = episode("intersection", TrackPolicy(), horizon=300, seed=6)
    assert first == second
    assert first != third


def test_traci_backend_behaves_as_libsumo():
    libsumo_records, _ = episode("roundabout", TrackPolicy(), horizon=200, agents=12)
    traci_records, _ = episode("roundabout", TrackPolicy(), horizon=200, agents=12, backend="traci")
    assert traci_records == libsumo_records


def _av_beside_a_sumo_car():
    """One AV on the left lane of an intersection approach, a SUMO car (lane changing off) 25 m behind it on
    the right lane, faster; the AV then asks for the right lane."""
    from mach3_sumo.config import Config, PlannerConfig
    from mach3_sumo.env.arrays import Mach3ArrayEnv

    # a 2 s lateral move: the paper's fastest one leaves the road at this speed (the driving-fidelity issue)
    # the paper's MLL: seeing the others, the AV would not cut in before the car (this is SUMO's side of it)
    planner = PlannerConfig(lateral_t_min=2.0, interaction="off")
    config = Config(sim=SimConfig(net="intersection", agents=1, horizon=400), planner=planner)
    env = Mach3ArrayEnv(config)
    sim = env.sim
    for seed in range(40):  # a start on the left lane, far enough up the approach
        env.reset(seed)
        route = sim.network.routes[sim.route[0]]
        if route.entry_lane == 1 and sim.s[0] > 60:
            break
    api = sim.bridge.api
    av = str(sim.vehicle_id[0])
    api.vehicle.add(
        "car",
        route.id,
        typeID="DEFAULT_VEHTYPE",
        departLane="0",
        departPos=str(api.vehicle.getLanePosition(av) - 25),
        departSpeed="8",
    )
    api.vehicle.setLaneChangeMode("car", 0)
    api.vehicle.setMaxSpeed("car", 9.0)
    for _ in range(5):
        env.step(np.array([[0.5, 0.6]]))
    return env, av


def test_an_av_that_changes_lanes_becomes_the_leader_of_the_sumo_car_behind():
    env, av = _av_beside_a_sumo_car()
    sim, api = env.sim, env.sim.bridge.api
    try:
        assert "car" in sim.background and api.vehicle.getLeader("car", 100.0) is None
        assert not len(env.driver.decide(np.array([0]), np.array([[0.0, 0.6]])))  # to the right lane
        crossed, speeds = None, []
        for step in range(30):
            if sim.step(*env.driver.act()):
                break
            leader = api.vehicle.getLeader("car", 100.0)
            speeds.append(api.vehicle.getSpeed("car"))
            if crossed is None and sim.d[0] < -1.75:  # the rear axle crossed the lane line
                crossed = step
            if crossed is not None and step >= crossed + 1:
                assert leader is not None and leader[0] == av, (step, crossed)
        assert crossed is not None
        assert min(speeds[crossed:]) < speeds[crossed] - 1.0  # the car brakes for it
    finally:
        env.close()


def test_sumo_sees_the_speed_and_acceleration_of_moved_avs():
    sim = CoSimulation(SimConfig(net="roundabout", horizon=200, agents=10))
    policy = TrackPolicy()
    sim.reset(0)
    checked = 0
    try:
        for _ in range(150):
            sim.step(*policy.act(sim))
            checked += sumo_sees_speeds(sim, np.flatnonzero(sim.active & (sim.steps >= 1)))
    finally:
        sim.close()
    assert checked > 500


def test_a_sumo_car_on_the_minor_road_gives_way_to_an_av_on_the_major_road(priority_net):
    """The AV drives straight on the major road at 8.3 m/s; a SUMO car comes in on the minor road, timed to
    meet it at the junction. The car slows down for the AV and enters the junction only after it."""
    from mach3_sumo.config import Config
    from mach3_sumo.env.arrays import Mach3ArrayEnv

    env = Mach3ArrayEnv(Config(sim=SimConfig(net=priority_net, agents=1, horizon=600)))
    sim, api = env.sim, env.sim.bridge.api
    try:
        for seed in range(100):
            env.reset(seed)
            if sim.network.routes[sim.route[0]].id == "r_N_in_S_out":
                break
        junction = sim.network.junction_stretches[sim.route[0]][0]  # [entry, exit] arc lengths [m]
        api.route.add("minor", ["E_in", "W_out"])
        api.vehicle.add("car", "minor", typeID="DEFAULT_VEHTYPE", departLane="0", departPos="5", departSpeed="8")
        api.vehicle.setMaxSpeed("car", 9.0)
        speeds, av_entered, car_entered = [], None, None
        for k in range(80):
            interval, _ = env.step(np.array([[0.5, min(1.0, sim.speed[0] / 8.3 + 0.35)]]))
            assert not any(r.outcome == "collision" for r in interval.records)
            if interval.records:
                break
            if av_entered is None and sim.s[0] + sim.vehicle.rear_to_front >= junction[0]:
                av_entered = k
            if "car" in api.vehicle.getIDList():
                speeds.append(api.vehicle.getSpeed("car"))
                if car_entered is None and api.vehicle.getLaneID("car").startswith(":"):
                    car_entered = k
        assert av_entered is not None and car_entered is not None
        assert car_entered >= av_entered  # after the AV
        assert min(speeds[: car_entered + 1]) < max(speeds) - 2.0  # it slowed down for it
    finally:
        env.close()


def test_standstills_inside_a_junction_are_timed_and_the_longest_kept():
    """Worked by hand, one slot, 0.1 s steps: standing inside 3 steps (0.3 s), moving inside (reset), standing
    outside (not counted), standing inside 2 steps: longest 0.3 s, current 0.2 s."""
    from mach3_sumo.config import VehicleConfig
    from mach3_sumo.sim.slots import SlotTable

    slots = SlotTable(1, VehicleConfig())
    slots.active[0] = True
    for inside, speed in [(1, 0.0)] * 3 + [(1, 5.0), (0, 0.0)] + [(1, 0.05)] * 2:
        slots.speed[0] = speed
        slots.track_junction_waits(np.array([bool(inside)]), 0.1)
    assert slots.junction_wait_max[0] == pytest.approx(0.3) and slots.junction_wait[0] == pytest.approx(0.2)


def test_in_every_collision_of_two_avs_one_at_least_struck_and_a_rear_ended_av_did_not():
    """`cruise` with the paper's MLL gives way to nobody: its AVs run into each other at the conflict points."""
    from mach3_sumo.config import Config, PlannerConfig
    from mach3_sumo.env.arrays import Mach3ArrayEnv
    from mach3_sumo.episodes import run_hll_episode
    from mach3_sumo.policy.registry import make_policy

    env = Mach3ArrayEnv(
        Config(sim=SimConfig(net="intersection", horizon=400), planner=PlannerConfig(interaction="off"))
    )
    try:
        records = {r.vehicle_id: r for r in run_hll_episode(env, make_policy("cruise"), 0)}
    finally:
        env.close()
    pairs = {frozenset((r.vehicle_id, r.collided_with)) for r in records.values() if r.collided_with_kind == "av"}
    assert pairs
    for pair in pairs:
        a, b = (records[v] for v in pair)
        assert a.at_fault or b.at_fault
    assert not any(r.at_fault for r in records.values() if r.outcome != "collision")
    assert not any(r.at_fault for r in records.values() if r.rear_ended)
