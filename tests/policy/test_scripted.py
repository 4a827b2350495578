"""The scripted HLLs' rules on hand-placed vehicles."""

from __future__ import annotations

from types import SimpleNamespace

import numpy as np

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
