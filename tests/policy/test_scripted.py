"""The scripted HLLs' rules on hand-placed vehicles."""

from __future__ import annotations

import subprocess
import sys
from types import SimpleNamespace

import numpy as np
import pandas as pd
import pytest

from mach3_sumo.policy.scripted import YieldHLL


def test_yield_finds_its_leader_along_the_lanes_round_a_bend(roundabout):
    """Queueing by the lanes, not by a straight line: with a 6 m limit and the ego 2 m before the end of
    its lane, a car 1.5 m ahead on the same lane leads, one 3 m into the next (junction) lane, 5 m along the
    lanes, leads, one 7 m into it (9 m along the lanes, still on that 9.1 m lane) does not, nor one behind;
    the ego leads a car 4 m behind it."""
    network = roundabout
    i = next(k for k, r in enumerate(network.routes) if any(lane.startswith(":") for lane in r.lanes))
    route = network.routes[i]
    junction = next(k for k, lane in enumerate(route.lanes) if lane.startswith(":"))
    start = route.lane_start[junction]  # the junction lane begins here, the approach lane ends here
    assert route.lane_start[junction + 1] - start > 9.0
    s = np.array([start - 2.0, start - 0.5, start + 7.0, start + 3.0, start - 6.0])
    sim = SimpleNamespace(network=network, route=np.full(5, i), s=s)
    leads = YieldHLL._lane_leaders(sim, np.arange(5), np.full(5, 6.0))
    assert leads[0, 1]  # same lane, 1.5 m ahead
    assert leads[0, 3]  # next lane: 2 m + 3 m ahead along the lanes
    assert not leads[0, 2]  # 9 m ahead along the lanes: beyond the limit
    assert not leads[0, 4]  # behind
    assert leads[4, 0] and not leads[1, 0]  # the ego leads the car 4 m behind it, not the one ahead


def test_yield_shares_lanes_across_routes(roundabout):
    """Two routes from the same entry share their entry lane: the same SUMO lane has one id."""
    network = roundabout
    entry = network.routes[0].lanes[0]
    sharing = [k for k, r in enumerate(network.routes) if r.lanes[0] == entry]
    assert len(sharing) > 1
    ids = network.route_lane_ids[sharing, 0]
    assert np.all(ids == ids[0])
    sim = SimpleNamespace(network=network, route=np.array(sharing[:2]), s=np.array([20.0, 26.0]))
    leads = YieldHLL._lane_leaders(sim, np.arange(2), np.full(2, 17.0))
    assert leads[0, 1] and not leads[1, 0]


def test_yield_puts_an_av_standing_in_anothers_way_inside_a_junction_first(roundabout):
    """`_in_the_way` by hand on a roundabout route: AV 0 drives its lane; 8 m ahead of its body's centre
    AV 1 stands across the lane (inside a junction): it blocks AV 0's way; AV 2 stands across it 3.5 m to
    the side (its body from 1.25 m to 5.75 m off the lane centre, AV 0's 0.925 m wide half: apart), AV 3 on
    the lane as AV 1 but outside a junction (a queue, `leads`' business): neither does. AV 4 overlaps AV 0
    on the same lane: each is in the other's way, so neither counts."""
    network, vehicle = roundabout, SimpleNamespace(length=4.5, width=1.85, rear_to_centre=1.25)
    s = np.array([20.0, 28.0, 28.0, 28.0, 20.5])
    d = np.array([0.0, 0.0, 3.5, 0.0, 0.0])
    centre, heading = network.paths.to_cartesian(np.zeros(5, dtype=int), s + vehicle.rear_to_centre, d)
    heading = heading + np.array([0.0, 1.0, 1.0, 1.0, 0.0]) * np.pi / 2
    sim = SimpleNamespace(
        network=network, vehicle=vehicle, route=np.zeros(5, dtype=int), s=s, d=np.zeros(5), heading=heading,
    )  # fmt: skip
    inside = np.array([True, True, True, False, True])
    blocked = YieldHLL._in_the_way(sim, np.arange(5), centre, heading, inside)
    assert blocked[0, 1] and not blocked[0, 2] and not blocked[0, 3]
    assert not blocked[1, 0]  # AV 0 is behind AV 1
    assert not blocked[0, 4] and not blocked[4, 0]


def test_yield_leaves_no_junction_blocked_on_the_large_signalised_cross(tmp_path):
    """networks/signalised-large (three lanes, long internal lanes), 30 AVs, seed 3000: every AV ends well
    and none stands in the junction for more than 30 s. Before AVs standing in another's way went first,
    a left turn stopped with its nose in the oncoming lane waited for the oncoming AV that waited in front
    of it, and 18 of 50 AVs timed out, up to 82 s standing in the junction."""
    result = subprocess.run(
        [sys.executable, "-m", "mach3_sumo.cli", "evaluate", "--net", "signalised-large", "--policy", "yield",
         "--agents", "30", "--episodes", "1", "--seed", "3000", "--quiet", "--out", str(tmp_path)],
        capture_output=True, text=True,
    )  # fmt: skip
    assert result.returncode == 0, result.stderr
    vehicles = pd.read_csv(tmp_path / "vehicles.csv")
    assert (vehicles["outcome"] == "success").all(), vehicles["outcome"].value_counts()
    assert vehicles["junction_standstill"].max() <= 30.0


def _ring_scene(roundabout, sees_others: bool, car_heading: float) -> SimpleNamespace:
    """One AV standing on the roundabout's ring just inside the N junction, and one SUMO car standing 9 m
    straight ahead of it, heading `car_heading` [rad] off the AV's heading."""
    network = roundabout
    i = next(k for k, r in enumerate(network.routes) if ":N_ring_2_0" in r.lanes)
    s = network.routes[i].lane_start[network.routes[i].lanes.index(":N_ring_2_0")] + 1.0
    vehicle = SimpleNamespace(length=4.5, width=1.85, rear_to_centre=1.25, rear_to_front=3.5, max_speed=8.33)
    xy, heading = network.paths.to_cartesian(np.array([i]), np.array([s]), np.zeros(1))
    centre = xy + vehicle.rear_to_centre * np.column_stack([np.cos(heading), np.sin(heading)])
    ahead = centre[0] + 9.0 * np.array([np.cos(heading[0]), np.sin(heading[0])])
    car = np.array([[ahead[0], ahead[1], heading[0] + car_heading, 0.0]])
    return SimpleNamespace(
        network=network, vehicle=vehicle, active=np.ones(1, dtype=bool), slots=np.zeros(1, dtype=int),
        route=np.array([i]), s=np.array([s]), d=np.zeros(1), heading=heading, speed=np.zeros(1),
        box_centres=lambda: centre, background_pose=car, stop_line=np.full(1, np.inf),
        signal_ahead=np.full(1, np.inf), signal_priority=np.zeros(1, dtype=bool), signalised=False,
        planner_sees_others=sees_others,
    )  # fmt: skip


def test_yield_does_not_queue_behind_a_sumo_car_waiting_at_the_next_entry(roundabout):
    """An AV on the ring, a SUMO car standing 9 m straight ahead across its way (the one waiting at the N
    entry for the ring, which it waits for): with the planner seeing the others, not a leader, the AV goes
    (at 600 veh/h this locked the ring; yield SR 24.7 -> 80.4 with the other fixes, SUMO's drivers 83.5);
    with the paper's MLL, which sees nobody, yield still stops for it. A SUMO car standing ahead going the
    AV's way is a queue in both."""
    stop, go = 0.0, 3.0 / 8.33
    for sees_others, car_heading, first in ((True, np.radians(-130), go), (False, np.radians(-130), stop),
                                            (True, 0.0, stop), (False, 0.0, stop)):  # fmt: skip
        scene = _ring_scene(roundabout, sees_others, car_heading)
        u = YieldHLL().macro_actions(np.zeros((1, 93)), np.zeros((1, 2)), scene)
        assert u[0, 0, 1] == pytest.approx(first), (sees_others, car_heading)
