"""The reference path of every route is where a SUMO-driven car really drives; the drivable area."""

from __future__ import annotations

import numpy as np
import pytest

from mach3_sumo.config import VehicleConfig
from mach3_sumo.sim.bridge import SumoBridge
from mach3_sumo.sim.traffic import AV_TYPE, route_files


def test_sumo_cars_front_bumper_follows_the_reference_path(network, tmp_path):
    """One SUMO car per route, inserted on the reference lane with lane changing off: its front bumper
    (SUMO's reference point) must stay on the route's reference path all the way."""
    files = route_files(network, VehicleConfig(), 0.0, tmp_path)
    worst = {}
    with SumoBridge() as bridge:
        bridge.start(network.path, files, seed=0)
        for i, route in enumerate(network.routes):
            bridge.add_vehicle(f"car{i}", route.id, AV_TYPE, route.entry_lane, "base", "desired")
        for step in range(6000):
            bridge.step()
            for vid in bridge.departed:
                bridge.set_lane_changing(vid, False)
                bridge.subscribe_pose(vid)
            poses = bridge.poses()
            if not poses and step > 10:
                break
            for vid, (x, y, *_rest) in poses.items():
                index = int(vid[3:])
                frenet = network.paths.to_frenet(np.array([index]), np.array([[x, y]]))
                inside = 0.5 < frenet.s[0] < network.paths.length[index] - 0.5
                if inside:
                    worst[vid] = max(worst.get(vid, 0.0), abs(frenet.d[0]))
    assert len(worst) == len(network.routes)
    # The smoothed path cuts the lane polylines' corners by a few centimetres (SUMO drives the polylines).
    assert max(worst.values()) < 0.10  # [m]


@pytest.mark.parametrize("inside", [True, False])
def test_off_road_test_just_inside_and_just_outside_the_road_edge(network, inside):
    """Points 0.3 m inside / outside the right border of every entry and exit edge, away from junctions."""
    points = []
    for edge in network.net.getEdges(withInternal=False):
        lane = edge.getLanes()[0]  # rightmost lane: its right border is the road edge
        shape = np.array(lane.getShape())
        start, end = shape[0], shape[-1]
        direction = (end - start) / np.linalg.norm(end - start)
        right = np.array([direction[1], -direction[0]])
        if len(shape) != 2:
            continue  # curved ring edges: the arms suffice
        for t in np.linspace(0.2, 0.8, 5):
            centre = start + t * (end - start)
            offset = lane.getWidth() / 2 + (-0.3 if inside else 0.3)
            points.append(centre + offset * right)
    points = np.array(points)
    assert len(points) >= 40
    on_road = network.on_road(points, tolerance=0.1)
    assert np.all(on_road) if inside else not np.any(on_road)
