"""Keep the junction clear: the lane past each route's junctions, the lanes that feed it, and an AV that
holds before a junction whose exit lane is full, with real SUMO."""

from __future__ import annotations

from conftest import lone_av_up_its_approach

from mach3_sumo.episodes import hll_step
from mach3_sumo.policy.registry import make_policy
from mach3_sumo.sim.keepclear import exit_lanes, feeder_lanes


def test_each_route_lane_names_the_lane_past_its_next_junction(network):
    """Every route: the approach lane and the junction's own lanes name the first lane after the junction;
    that lane is fed by the route's junction lane; past the last junction, and on a roundabout's ring: ''."""
    table, feeders = exit_lanes(network), feeder_lanes(network)
    ring = {edge for roundabout in network.net.getRoundabouts() for edge in roundabout.getEdges()}
    on_ring = [(i, k) for i, r in enumerate(network.routes) for k, lane in enumerate(r.lanes) if lane[:-2] in ring]
    assert bool(on_ring) == (network.name == "roundabout")
    assert all(table[i, k] == "" for i, k in on_ring)
    for i, route in enumerate(network.routes):
        lanes = route.lanes
        first = next(k for k, lane in enumerate(lanes) if lane.startswith(":"))
        after = next(k for k in range(first, len(lanes)) if not lanes[k].startswith(":"))
        assert all(table[i, k] == lanes[after] for k in range(after))
        assert lanes[first] in feeders[lanes[after]]
        last = max(k for k, lane in enumerate(lanes) if lane.startswith(":"))
        assert all(table[i, k] == "" for k in range(last + 1, len(lanes)))


def test_an_av_holds_before_a_junction_whose_exit_lane_is_full_and_goes_once_it_clears():
    """On the intersection, a SUMO car stands 0.5 m into the lane past the junction on the AV's route (no
    room for the AV there); `cruise` (v_max, blind to other rules) stops before the junction's entry, not
    inside it; once the car drives off, the AV enters."""
    env, decision = lone_av_up_its_approach()
    sim = env.sim
    try:
        api, network = sim.bridge.api, sim.network
        exit_lane = sim.keep_clear.exit_lane[sim.route[0], 0]
        edge, index = exit_lane.rsplit("_", 1)
        api.route.add("blocked", [edge])
        api.vehicle.add("car", "blocked", departLane=index, departPos="5.0")
        api.vehicle.setSpeed("car", 0.0)
        cruise, records = make_policy("cruise"), []
        for _ in range(60):
            step, decision = hll_step(env, cruise, decision)
            records += step.records
        to_junction = network.distance_to_junction(sim.route[:1], sim.s[:1] + sim.vehicle.rear_to_front)[0]
        assert not records and sim.speed[0] < 0.1
        assert 0.0 < to_junction < 3.0  # stands at the junction's entry
        held_at = sim.s[0]
        api.vehicle.setSpeed("car", 10.0)
        for _ in range(20):
            step, decision = hll_step(env, cruise, decision)
            records += step.records
        assert not records and sim.s[0] > held_at + to_junction + 10.0  # through the junction
    finally:
        env.close()
