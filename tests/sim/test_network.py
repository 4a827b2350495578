"""Bundled networks: geometry, routes, reproducible build; user networks; unusable ones."""

from __future__ import annotations

import os
from itertools import pairwise
from pathlib import Path

import numpy as np
import pytest

from mach3_sumo.config import VehicleConfig
from mach3_sumo.sim.netbuild import build_network
from mach3_sumo.sim.network import BUNDLED_NETWORKS, Network, NetworkError, data_dir, resolve_net
from mach3_sumo.sim.traffic import av_routes_xml


def test_two_lanes_of_3_5_m_on_every_edge(network):
    for edge in network.net.getEdges(withInternal=False):
        assert edge.getLaneNumber() == 2, edge.getID()
        assert [lane.getWidth() for lane in edge.getLanes()] == [3.5, 3.5], edge.getID()


def test_every_entry_reaches_every_other_exit_and_no_u_turns(network):
    assert len(network.routes) == 12  # 4 entries x 3 exits
    for route in network.routes:
        assert route.entry[0] != route.exit[0], route.id  # arms are named by compass point
        assert "t" not in route.turn
    assert {r.entry for r in network.routes} == {f"{c}_in" for c in "NESW"}


def test_reference_lanes_are_connected_end_to_end(network):
    for route in network.routes:
        lanes = [network.net.getLane(lane_id) for lane_id in route.lanes]
        for a, b in pairwise(lanes):
            successors = {c.getViaLaneID() or c.getToLane().getID() for c in a.getOutgoing()}
            assert b.getID() in successors, (route.id, a.getID(), b.getID())
            assert np.allclose(a.getShape()[-1], b.getShape()[0], atol=1e-6)
        # the (smoothed) path is as long as its lanes' polylines, less a little corner cutting
        index = network.route_index[route.id]
        polyline_length = sum(np.sum(np.linalg.norm(np.diff(np.array(la.getShape()), axis=0), axis=1)) for la in lanes)
        assert polyline_length - 0.2 < network.paths.length[index] <= polyline_length + 1e-9


def test_routes_take_at_least_30_s_at_v_max(network):
    assert np.min(network.paths.length) / VehicleConfig().max_speed >= 30.0


def test_roundabout_ring_leaves_room_for_a_lane_change(roundabout):
    ring = [e for e in roundabout.net.getEdges(withInternal=False) if e.getID().startswith("ring_")]
    assert len(ring) == 4
    # 8.3 m/s over a 3 s lane change is 25 m; every ring lane keeps more than that between junctions.
    for edge in ring:
        for lane in edge.getLanes():
            assert np.sum(np.linalg.norm(np.diff(np.array(lane.getShape()), axis=0), axis=1)) > 30.0
    assert len(roundabout.net.getRoundabouts()) == 1


def test_intersection_is_unsignalised(network):
    assert not network.net.getTrafficLights()


def test_network_coordinates_are_not_shifted(network):
    assert list(network.net.getLocationOffset()) == [0.0, 0.0]
    (x0, y0), (x1, y1) = network.net.getBBoxXY()
    assert x0 == pytest.approx(-x1) and y0 == pytest.approx(-y1)  # symmetric about the source origin


@pytest.mark.parametrize("name", BUNDLED_NETWORKS)
def test_rebuild_gives_identical_files(name, tmp_path):
    net_path, route_path = build_network(name, tmp_path, tmp_path)
    assert net_path.read_bytes() == (data_dir("networks") / f"{name}.net.xml").read_bytes()
    assert route_path.read_bytes() == (data_dir("routes") / f"{name}.rou.xml").read_bytes()


def test_shipped_routes_match_the_network(network):
    assert (data_dir("routes") / f"{network.name}.rou.xml").read_text() == av_routes_xml(network, VehicleConfig())


def test_bundled_names_resolve_from_any_directory(tmp_path):
    cwd = os.getcwd()
    try:
        os.chdir(tmp_path)
        assert resolve_net("roundabout") == resolve_net("roundabout.net.xml")
        assert resolve_net("intersection").exists()
    finally:
        os.chdir(cwd)


def test_user_network_routes_are_derived_from_its_fringe(grid_net):
    network = Network(grid_net)
    assert len(network.routes) > 0
    entries = {r.entry for r in network.routes}
    for edge_id in entries:
        edge = network.net.getEdge(edge_id)
        assert not [c for conns in edge.getIncoming().values() for c in conns if c.getDirection() != "t"]
    assert network.default_agents == 30


def test_missing_file_is_an_error(tmp_path):
    with pytest.raises(NetworkError, match="no such network file"):
        resolve_net(str(tmp_path / "missing.net.xml"))


def test_not_xml_is_an_error(tmp_path):
    path = tmp_path / "junk.net.xml"
    path.write_text("this is not xml")
    with pytest.raises(NetworkError, match="not valid XML"):
        Network(path)


def test_xml_that_is_not_a_network_is_an_error(tmp_path):
    path = tmp_path / "routes.net.xml"
    path.write_text("<routes/>")
    with pytest.raises(NetworkError, match="not a SUMO network"):
        Network(path)


def test_network_without_route_is_an_error(dead_end_net):
    with pytest.raises(NetworkError, match="no connected entry->exit route"):
        Network(dead_end_net)


def test_bundled_networks_ship_with_an_installed_package(tmp_path):
    """Outside a checkout (a plain `pip install`), bundled names resolve to the package's data."""
    import subprocess
    import sys
    from pathlib import Path

    root = Path(__file__).resolve().parents[2]
    subprocess.run(
        [
            sys.executable,
            "-m",
            "pip",
            "install",
            "--quiet",
            "--no-deps",
            "--no-build-isolation",
            "--target",
            str(tmp_path / "site"),
            str(root),
        ],
        check=True,
        capture_output=True,
    )
    probe = (
        "from mach3_sumo.sim.network import Network, resolve_net, data_dir; "
        "n = Network(resolve_net('roundabout')); print(len(n.routes), data_dir('routes'))"
    )
    out = subprocess.run(
        [sys.executable, "-c", probe],
        cwd=tmp_path,
        capture_output=True,
        text=True,
        env={"PYTHONPATH": str(tmp_path / "site"), "PATH": os.environ["PATH"]},
        check=True,
    )
    count, routes = out.stdout.split()
    assert count == "12"
    assert routes.startswith(str(tmp_path / "site")) and (Path(routes) / "roundabout.rou.xml").exists()


def test_road_grid_answers_exactly_as_shapely(network):
    """The cell grid behind `on_road` must not change a single answer: random points over the whole area
    (many near lane edges) against shapely's contains on the same grown area."""
    import shapely

    area, _ = network.road_area(0.1)
    x_min, y_min, x_max, y_max = area.bounds
    points = np.random.default_rng(0).uniform([x_min - 5, y_min - 5], [x_max + 5, y_max + 5], (100_000, 2))
    exact = shapely.contains_xy(area, points[:, 0], points[:, 1])
    assert exact.any() and not exact.all()
    np.testing.assert_array_equal(network.on_road(points.reshape(-1, 4, 2), 0.1).reshape(-1), exact)


LAYOUTS = Path(__file__).resolve().parents[2] / "evaluation" / "layouts"


def test_road_clearance_is_the_signed_distance_to_the_edge(roundabout):
    """Bilinear in the border cells: within 6 cm (near the edge's vertices; exact on straight edges) of
    shapely's distance to the drivable area's edge (positive inside); the right sign elsewhere."""
    import shapely

    from mach3_sumo.sim.road import road_clearance

    clearance = roundabout.clearance
    grid = clearance.grid
    x_min, y_min, x_max, y_max = roundabout.drivable.bounds
    points = np.random.default_rng(1).uniform([x_min, y_min], [x_max, y_max], (20_000, 2))
    got = np.array(
        [road_clearance(grid.kinds, grid.fine_index, clearance.distance, grid.x0, grid.y0, *p) for p in points]
    )
    exact = shapely.distance(roundabout.drivable.boundary, shapely.points(points))
    exact = np.where(shapely.contains_xy(roundabout.drivable, points[:, 0], points[:, 1]), exact, -exact)
    near = np.abs(got) < 1.0  # border cells; the others answer +-1 m for "wholly inside / outside"
    assert near.sum() > 300
    np.testing.assert_allclose(got[near], exact[near], atol=0.06)
    assert np.all((got[~near] > 0) == (exact[~near] > 0))


@pytest.mark.parametrize("layout", ["grid-netgenerate", "star-5arm", "t-skewed-1to3"])
def test_drivable_area_is_polygons_with_a_clearance_everywhere(layout):
    """netconvert's outline of some junctions touches itself; made valid it is polygons plus stray lines.
    Kept as they were, the union was a geometry collection without a boundary, and every clearance of the
    planner's corner check NaN (which passes: no corner check at all on these layouts)."""
    network = Network(LAYOUTS / f"{layout}.net.xml")
    assert network.drivable.geom_type in ("Polygon", "MultiPolygon")
    assert np.isfinite(network.clearance.distance).all()


@pytest.mark.parametrize("layout", ["t-skewed-1to3", "star-5arm", "roundabout-1lane-r20"])
def test_reference_paths_bend_no_tighter_than_a_car_can_follow(layout):
    """netconvert's junction lanes on these layouts turn on radii down to 0.8 m (curvature 1.25 1/m); the
    car turns on 2.98 m at most (tan 40 deg / 2.5 m = 0.336 1/m). The reference paths stay below 85 % of
    that."""
    from mach3_sumo.sim.network import PATH_MAX_CURVATURE

    network = Network(LAYOUTS / f"{layout}.net.xml")
    assert PATH_MAX_CURVATURE == pytest.approx(0.85 * np.tan(np.radians(40)) / 2.5)
    assert np.abs(network.paths.curvature).max() <= PATH_MAX_CURVATURE * 1.01


@pytest.mark.parametrize(
    "layout, tolerance",
    [("roundabout-3lane-r40", 0.0), ("cross-1to2-turnlanes", 0.0), ("star-5arm", 0.0), ("roundabout-1lane-r20", 0.01)],
)
def test_a_car_placed_on_the_reference_path_is_on_the_road(layout, tolerance):
    """A 4.5 x 1.85 m box with its rear axle on the path, heading along it, every 0.5 m: every corner on the
    drivable area (the entry and exit ends aside, where the body reaches past the lanes). The lane
    centrelines themselves put the outer front corner up to 0.3 m off on these layouts' tight entries. On
    the one-lane 20 m ring drawn as chords an undamped fit swung from side to side and left corners 0.19 m
    off; damped, it stops within 1 cm of the edge (the fit looks only at the path's own points, these
    boxes are 0.5 m apart)."""
    from mach3_sumo.geometry.collision import box_corners

    network = Network(LAYOUTS / f"{layout}.net.xml")
    vehicle = VehicleConfig()
    for i in range(len(network.routes)):
        s = np.arange(8.0, network.paths.length[i] - 8.0, 0.5)
        xy, heading = network.paths.to_cartesian(np.full(len(s), i), s, np.zeros(len(s)))
        centre = xy + vehicle.rear_to_centre * np.column_stack([np.cos(heading), np.sin(heading)])
        corners = box_corners(centre, heading, 0.5 * vehicle.length, 0.5 * vehicle.width)
        assert network.on_road(corners, tolerance).all(), network.routes[i].id


def test_speed_limits_from_bends_and_lanes():
    """The intersection's tightest turn (curvature 0.239 1/m, a 4.2 m radius) is capped at
    sqrt(4 m/s^2 * 4.2 m) = 4.1 m/s; ahead of it the cap rises as braking at 2 m/s^2 allows,
    v(s) <= sqrt(v(s')^2 + 2 * 2 * (s' - s)); far from bends it is the lane's limit (13.89 m/s)."""
    network = Network(resolve_net("intersection"))
    # lanes only: 13.89 m/s on every arm, and inside the junction too (its lanes carry netconvert's turning
    # speeds, down to 6.6 m/s here, which are not posted limits)
    assert np.all(network.speed_limits(None, 2.0) == pytest.approx(13.89))
    limits = network.speed_limits(4.0, 2.0)
    spacing = network.CORRIDOR_SPACING
    s = np.arange(limits.shape[1]) * spacing
    for i in range(len(network.routes)):
        kappa = np.abs(network.paths.curvature_at(np.full(len(s), i), s))
        assert np.all(limits[i] <= np.sqrt(4.0 / np.maximum(kappa, 1e-9)) + 1e-9)
        ahead = np.sqrt(limits[i, 1:] ** 2 + 2 * 2.0 * spacing)
        assert np.all(limits[i, :-1] <= ahead + 1e-9)
    assert limits.min() == pytest.approx(np.sqrt(4.0 / np.abs(network.paths.curvature).max()), rel=0.01)
    assert limits.min() == pytest.approx(4.1, abs=0.05)
    assert limits[:, 0].max() == pytest.approx(13.89)


def test_right_of_way_at_a_roundabout_entry_is_the_ring_going_past(roundabout):
    """At entry node E_ring of the bundled roundabout (its <request> rows, read by hand): the entry from
    E_in lane 0 (link 0, via :E_ring_0_0) gives way to the ring's lane 0 going on to ring_EN (link 4,
    :E_ring_4_0) and not to its lane 1 (link 5); from lane 1 (link 1) to both ring lanes; neither gives
    way to a car leaving the ring to E_out there (links 2, 3), nor does the ring to the entry."""
    assert roundabout.gives_way(":E_ring_0_0", ":E_ring_4_0") and not roundabout.gives_way(":E_ring_0_0", ":E_ring_4_1")
    assert roundabout.gives_way(":E_ring_0_1", ":E_ring_4_0") and roundabout.gives_way(":E_ring_0_1", ":E_ring_4_1")
    for leaving in (":E_ring_2_0", ":E_ring_2_1"):
        assert not roundabout.gives_way(":E_ring_0_0", leaving) and not roundabout.gives_way(":E_ring_0_1", leaving)
        assert not roundabout.crosses(":E_ring_0_1", leaving)
    assert not roundabout.gives_way(":E_ring_4_0", ":E_ring_0_0")
    assert roundabout.crosses(":E_ring_4_0", ":E_ring_0_0") and roundabout.crosses(":E_ring_0_0", ":E_ring_4_0")
    assert not roundabout.gives_way(":E_ring_0_0", ":N_ring_4_0")  # another junction's link
