"""A SUMO network as the controller sees it: entry->exit routes, reference paths, drivable area.

Reads `.net.xml` files with sumolib (no running simulation needed). Bundled networks are found by name.
"""

from __future__ import annotations

import os
from functools import cached_property
from itertools import pairwise
from pathlib import Path
from typing import Sequence

import numpy as np
import shapely
import sumolib
from scipy.ndimage import maximum_filter1d, uniform_filter1d

from ..config import ConfigError, VehicleConfig
from ..geometry.collision import box_corners
from ..geometry.frenet import PathSet, smooth_polyline
from .netfile import NetworkError, Route, entry_exit_pairs, poly_length, read_net, route_lanes
from .road import ROAD_BORDER, ROAD_INSIDE, RoadClearance, RoadGrid, cell_kinds

BUNDLED_NETWORKS = ("roundabout", "intersection", "signalised", "signalised-large")
DEFAULT_AGENTS = {"roundabout": 40, "intersection": 30}
"""Paper defaults for the AVs kept active on each bundled network."""
FALLBACK_AGENTS = 30
"""AVs kept active on a user's network when --agents is not given."""
LANE_MARGIN = 0.3
"""How much wider than the AV's body a lane must be for an AV to drive it [m] (15 cm on either side)."""
PATH_MAX_CURVATURE = 0.85 * np.tan(VehicleConfig().max_steer) / VehicleConfig().wheelbase
"""Tightest bend of a reference path [1/m]: 85 % of the car's own limit tan(40 deg) / 2.5 m (a 3.5 m
radius), so a car on the path keeps some steering to correct with. Junction lanes that bend tighter are
widened by the smoothing (`smooth_polyline`); the car then uses the junction's area beside the lane."""
FIT_PASSES = 24
"""Most passes of `Network._fit_body`."""
FIT_DAMPING = 0.5
"""Share of a corner's overhang that one pass of `Network._fit_body` moves the path by (plus FIT_MARGIN):
moving by all of it overshot on a ring drawn as chords (one side in, the other out a few metres on) and
never settled."""
FIT_MARGIN = 0.15
"""Room kept between a fitted path's car body and the edge of the drivable area [m]."""
FIT_REACH = 3.0
"""A fitted path's sideways move ramps in and out over this distance [m]."""


def data_dir(kind: str) -> Path:
    """Folder of the bundled `networks` or `routes`: the repository's when running from a checkout,
    else the installed package data."""
    package = Path(__file__).resolve().parents[1]
    checkout = package.parent / kind
    if checkout.is_dir() and (package.parent / "pyproject.toml").is_file():
        return checkout
    return package / "data" / kind  # where pyproject.toml maps them in an installed package


def mentions(net_file: str | os.PathLike, element: str) -> bool:
    """The network file holds an `<element ...>` (`tlLogic`: traffic lights, `roundabout`), without parsing it."""
    return f"<{element} ".encode() in Path(net_file).read_bytes()


def network_name(net: str | os.PathLike) -> str:
    """A network's name, as results show it: the file name without .net.xml (a bundled network's name)."""
    name = Path(net).name
    return name[: -len(".net.xml")] if name.endswith(".net.xml") else Path(net).stem


def resolve_net(net: str | os.PathLike) -> Path:
    """Map `roundabout`, `roundabout.net.xml` or a path to an existing network file."""
    text = str(net)
    name = text[: -len(".net.xml")] if text.endswith(".net.xml") else text
    bundled = data_dir("networks") / f"{name}.net.xml"
    if name in BUNDLED_NETWORKS and not Path(text).exists():
        return bundled
    path = Path(text).expanduser()
    if not path.exists():
        raise NetworkError(f"{text}: no such network file (bundled networks: {', '.join(BUNDLED_NETWORKS)})")
    if path.is_dir():
        raise NetworkError(f"{text}: is a directory, not a SUMO .net.xml file")
    return path


class Network:
    """Routes, reference paths and drivable area of one SUMO network.

    Args:
        path: a `.net.xml` file.
        extra_routes: edge-id sequences of further routes (a user scenario's own), beside the shortest
            route of every fringe entry->exit pair; repeated ones are kept once.
    Raises:
        NetworkError: when the file is not a SUMO network, has no usable route, or an extra route names an
            edge it does not have.
    """

    def __init__(self, path: str | os.PathLike, extra_routes: Sequence[Sequence[str]] = ()):
        self.path = Path(path)
        self.name = network_name(self.path)
        self.net = read_net(self.path)
        self.routes: list[Route] = []
        polylines = []
        candidates = []
        for entry, exit_ in entry_exit_pairs(self.net):
            edges, _cost = self.net.getShortestPath(entry, exit_, vClass="passenger")
            if edges:
                candidates.append((f"r_{entry.getID()}_{exit_.getID()}", edges))
        for edge_ids in extra_routes:
            missing = [e for e in edge_ids if not self.net.hasEdge(e)]
            if missing or not edge_ids:
                raise NetworkError(f"{self.path}: a route names edges the network does not have: {missing}")
            candidates.append((f"r_{edge_ids[0]}_{edge_ids[-1]}", [self.net.getEdge(e) for e in edge_ids]))
        seen: set[tuple[str, ...]] = set()
        names: set[str] = set()
        for route_id, edges in candidates:
            key = tuple(e.getID() for e in edges)
            if key in seen:
                continue
            seen.add(key)
            found = route_lanes(self.net, edges)
            if found is None:
                continue
            while route_id in names:  # another route between the same two edges
                route_id += "'"
            names.add(route_id)
            lanes, turn, link_states = found
            shapes = [np.asarray(self.net.getLane(lane).getShape(), dtype=np.float64) for lane in lanes]
            lane_start = np.concatenate([[0.0], np.cumsum([poly_length(s) for s in shapes])[:-1]])
            polyline = np.concatenate(
                [shapes[0]] + [s[1:] if np.allclose(s[0], prev[-1]) else s for prev, s in pairwise(shapes)]
            )
            self.routes.append(
                Route(
                    id=route_id,
                    edges=key,
                    lanes=tuple(lanes),
                    lane_start=tuple(float(x) for x in lane_start),
                    entry_lane=self.net.getLane(lanes[0]).getIndex(),
                    turn=turn,
                    link_states=link_states,
                )
            )
            polylines.append(polyline)
        if not self.routes:
            raise NetworkError(
                f"{self.path}: no connected entry->exit route for passenger cars "
                "(needs fringe edges in and out, and connections between them)"
            )
        smoothed = [self._fit_body(*smooth_polyline(p, max_curvature=PATH_MAX_CURVATURE)) for p in polylines]
        self.centrelines = PathSet(polylines)
        """The routes' lane centrelines as SUMO draws them (the reference paths before smoothing)."""
        self.paths = PathSet([p for p, _ in smoothed], [k for _, k in smoothed])
        """Reference paths, one per route: the lane centrelines, smoothed to continuous curvature of at most
        PATH_MAX_CURVATURE."""
        self.route_index = {route.id: i for i, route in enumerate(self.routes)}
        self.route_of_edges = {route.edges: i for i, route in enumerate(self.routes)}
        """Route index by its edge ids (for vehicles whose SUMO route is given, a user scenario's)."""
        # Per route: lane boundaries on the path and the edge id / lane index to hint moveToXY with.
        n_lanes = max(len(r.lanes) for r in self.routes)
        self.lane_start = np.full((len(self.routes), n_lanes), np.inf)
        self.hint_edge = np.empty((len(self.routes), n_lanes), dtype=object)
        self.hint_lane = np.zeros((len(self.routes), n_lanes), dtype=np.int64)
        self.hint_lanes = np.ones((len(self.routes), n_lanes), dtype=np.int64)
        """Lanes of the edge each route lane belongs to (the lane under an AV beside its path is among them)."""
        self.hint_width = np.full((len(self.routes), n_lanes), 3.5)
        """Width of each route lane [m]."""
        for i, route in enumerate(self.routes):
            self.lane_start[i, : len(route.lanes)] = route.lane_start
            for k, lane_id in enumerate(route.lanes):
                lane = self.net.getLane(lane_id)
                self.hint_edge[i, k] = lane.getEdge().getID()
                self.hint_lane[i, k] = lane.getIndex()
                self.hint_lanes[i, k] = len(lane.getEdge().getLanes())
                self.hint_width[i, k] = lane.getWidth()
        self.lane_start[:, 0] = -np.inf

    def _fit_body(self, points: np.ndarray, curvature: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Move a smoothed lane centreline sideways where a car whose rear axle follows it (heading along
        it) would put a corner off the drivable area, and smooth it again; up to FIT_PASSES times.

        On a bend tighter than the lane allows for a 4.5 m car (a 3.2 m lane turning on a 5 m radius), the
        outer front corner overhangs the lane's edge; the path moves away from the side that is out, by
        FIT_DAMPING of the overhang plus FIT_MARGIN per pass, ramped over FIT_REACH either side, into the
        room that lanes beside it or the junction's area give. Where both sides are out (no room) it stays."""
        vehicle = VehicleConfig()
        for _ in range(FIT_PASSES):
            tangent = np.gradient(points, axis=0)
            tangent /= np.linalg.norm(tangent, axis=1, keepdims=True)
            heading = np.arctan2(tangent[:, 1], tangent[:, 0])
            centre = points + vehicle.rear_to_centre * tangent
            corners = box_corners(centre, heading, 0.5 * vehicle.length, 0.5 * vehicle.width)  # FL, FR, RR, RL
            off = ~self.on_road(corners)
            # a body that reaches past either end of the path leaves the lanes there: not a bend to fit
            arc = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(points, axis=0), axis=1))])
            off[(arc < vehicle.rear_overhang + FIT_REACH) | (arc > arc[-1] - vehicle.rear_to_front - FIT_REACH)] = False
            if not off.any():
                break
            out = np.zeros(off.shape)
            out[off] = shapely.distance(self.drivable, shapely.points(corners[off]))
            left, right = np.maximum(out[:, 0], out[:, 3]), np.maximum(out[:, 1], out[:, 2])
            to_left = np.where((right > 0) & (left == 0), FIT_DAMPING * right + FIT_MARGIN, 0.0)
            to_right = np.where((left > 0) & (right == 0), FIT_DAMPING * left + FIT_MARGIN, 0.0)
            window = 2 * int(FIT_REACH / np.median(np.linalg.norm(np.diff(points, axis=0), axis=1))) + 1
            # a plateau over the stretch that is out and FIT_REACH beyond it, ramped in and out over FIT_REACH
            shift = uniform_filter1d(maximum_filter1d(to_left, 2 * window), window) - uniform_filter1d(
                maximum_filter1d(to_right, 2 * window), window
            )
            points, curvature = smooth_polyline(
                points + shift[:, None] * np.column_stack([-tangent[:, 1], tangent[:, 0]]),
                max_curvature=PATH_MAX_CURVATURE,
            )
        return points, curvature

    def check_fits(self, vehicle: VehicleConfig) -> None:
        """Refuse, in one line, an AV that no lane of the routes holds though the default car would (naming
        the key), or a route lane too narrow for it (naming the lane): every lane an AV drives must be
        LANE_MARGIN wider than its body."""
        widths = self.route_lane_widths
        needed, widest = vehicle.width + LANE_MARGIN, max(widths.values())
        if widest < needed and VehicleConfig().width + LANE_MARGIN <= widest:
            raise ConfigError(
                f"[sim.vehicle] width = {vehicle.width:g} m: no lane of {self.path} holds it (the widest is "
                f"{widest:g} m, and a lane must be {LANE_MARGIN:g} m wider than the car)"
            )
        lane, width = min(widths.items(), key=lambda item: item[1])
        if width < needed:
            raise NetworkError(
                f"{self.path}: lane {lane} is {width:g} m wide, too narrow for the AV ({vehicle.width:g} m wide, "
                f"and a lane must be {LANE_MARGIN:g} m wider than the car)"
            )

    @cached_property
    def route_lane_widths(self) -> dict[str, float]:
        """Width [m] of every lane an AV route drives, by lane id."""
        return {lane: self.net.getLane(lane).getWidth() for route in self.routes for lane in route.lanes}

    def routes_beyond(self, reach: float) -> int:
        """How many routes are longer than `reach` [m] (an AV's step limit times its speed limit)."""
        return int(np.sum(self.paths.length > reach))

    @property
    def default_agents(self) -> int:
        """The paper's number of active AVs for this network."""
        return DEFAULT_AGENTS.get(self.name, FALLBACK_AGENTS)

    def lane_width_at(self, route: np.ndarray, s: np.ndarray, override: float | None = None) -> np.ndarray:
        """Width [m] of the lane each path runs on at arc length s (`override` instead, if given), taken as
        the spacing of the lane centres beside the path (exact where an edge's lanes are equally wide)."""
        if override is not None:
            return np.full(np.shape(s), float(override))
        route = np.asarray(route)
        return self.hint_width[route, self.lane_on_path(route, s)]

    @cached_property
    def signalised(self) -> bool:
        """The network has traffic lights."""
        return mentions(self.path, "tlLogic")

    @cached_property
    def route_lane_ids(self) -> np.ndarray:
        """(routes, lanes) integer id of each route lane (the same SUMO lane has the same id on every
        route; -1 pads), for comparing where vehicles on different routes are."""
        ids: dict[str, int] = {}
        table = np.full(self.lane_start.shape, -1, dtype=np.int64)
        for i, route in enumerate(self.routes):
            table[i, : len(route.lanes)] = [ids.setdefault(lane, len(ids)) for lane in route.lanes]
        return table

    def lane_on_path(self, route: np.ndarray, s: np.ndarray) -> np.ndarray:
        """Index into `routes[route].lanes` of the lane that holds arc length s [m] on each path."""
        return np.sum(self.lane_start[route] <= np.asarray(s)[:, None], axis=1) - 1

    @cached_property
    def junction_area(self) -> shapely.Geometry:
        """Union of the junction polygons (prepared)."""
        shapes = [
            shapely.make_valid(shapely.Polygon(n.getShape())) for n in self.net.getNodes() if len(n.getShape()) >= 3
        ]
        area = shapely.union_all(shapes) if shapes else shapely.Polygon()
        shapely.prepare(area)
        return area

    def distance_to_junction_area(self, xy: np.ndarray) -> np.ndarray:
        """Distance [m] from each (N, 2) point to the nearest junction polygon (0 inside one), for vehicles
        whose route is unknown (SUMO's own)."""
        if not len(xy):
            return np.zeros(0)
        return shapely.distance(self.junction_area, shapely.points(np.asarray(xy, dtype=np.float64)))

    @cached_property
    def junction_stretches(self) -> list[np.ndarray]:
        """Per route, (J, 2) arc lengths [m] at which its path enters and leaves each junction (runs on
        internal lanes)."""
        stretches = []
        for route in self.routes:
            starts = np.array(route.lane_start + (np.inf,))
            inside = np.array([lane.startswith(":") for lane in route.lanes])
            stretches.append(np.column_stack([starts[:-1][inside], starts[1:][inside]]))
        return stretches

    @cached_property
    def _junction_table(self) -> np.ndarray:
        """(routes, J, 2) junction stretches padded with inf."""
        width = max(1, max(len(j) for j in self.junction_stretches))
        table = np.full((len(self.routes), width, 2), np.inf)
        for i, stretches in enumerate(self.junction_stretches):
            table[i, : len(stretches)] = stretches
        return table

    def distance_to_junction(self, route: np.ndarray, s: np.ndarray) -> np.ndarray:
        """Distance [m] from arc length s to the entry of the next junction on each route (0 inside one,
        inf past the last)."""
        return self.next_junction(route, s)[0]

    def next_junction(self, route: np.ndarray, s: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Distance [m] from arc length s to the next junction on each route (as `distance_to_junction`)
        and whether the route enters it on a minor link (SUMO's link state `m` or `s`: give way to the
        major road, as a roundabout's entries do); False past the last."""
        route = np.asarray(route)
        table = self._junction_table[route]  # (N, J, 2)
        s = np.asarray(s, dtype=np.float64)
        ahead = table[..., 1] > s[:, None]  # stretches not yet left
        first = np.argmax(ahead, axis=1)
        start = table[np.arange(len(s)), first, 0]
        found = ahead.any(axis=1)
        return np.where(found, np.maximum(start - s, 0.0), np.inf), found & self._junction_minor[route, first]

    def next_junction_lane(self, route: np.ndarray, s: np.ndarray) -> np.ndarray:
        """The internal lane of the next junction stretch on each route ('' past the last)."""
        route = np.asarray(route)
        table = self._junction_table[route]
        ahead = table[..., 1] > np.asarray(s, dtype=np.float64)[:, None]
        first = np.argmax(ahead, axis=1)
        return np.where(ahead.any(axis=1), self._junction_lanes[route, first], "")

    @cached_property
    def _junction_lanes(self) -> np.ndarray:
        """(routes, J) the internal lane of each junction stretch, padded with ''."""
        table = np.full(self._junction_table.shape[:2], "", dtype=object)
        for i, route in enumerate(self.routes):
            lanes = [lane for lane in route.lanes if lane.startswith(":")]
            table[i, : len(lanes)] = lanes
        return table

    @cached_property
    def _links(self) -> dict[str, tuple[sumolib.net.node.Node, int]]:
        """Internal lane id -> (its junction, the index of the link it belongs to in that junction's
        right-of-way table); every internal lane of a link split at an internal junction maps to the link."""
        links: dict[str, tuple[sumolib.net.node.Node, int]] = {}
        for node in self.net.getNodes():
            for connection in node.getConnections():
                lane, index = connection.getViaLaneID(), node.getLinkIndex(connection)
                while lane and index >= 0 and lane not in links:
                    links[lane] = (node, index)
                    after = self.net.getLane(lane).getOutgoing()
                    lane = after[0].getViaLaneID() if after else ""
        return links

    def gives_way(self, lane: str, foe_lane: str) -> bool:
        """SUMO's right of way at a junction: the link of internal lane `lane` must give way to the link of
        internal lane `foe_lane` (they conflict, and the foe's has priority: the junction's `response`).
        A roundabout's entry gives way to the ring going past it, not to a car leaving the ring there."""
        return self._right_of_way(lane, foe_lane, "_prohibits")

    def crosses(self, lane: str, foe_lane: str) -> bool:
        """The links of internal lanes `lane` and `foe_lane` conflict (the junction's `foes`): a vehicle on
        the one blocks the other, whoever has priority."""
        return self._right_of_way(lane, foe_lane, "_foes") or self._right_of_way(foe_lane, lane, "_foes")

    def _right_of_way(self, lane: str, foe_lane: str, table: str) -> bool:
        mine, theirs = self._links.get(lane), self._links.get(foe_lane)
        if mine is None or theirs is None or mine[0] is not theirs[0]:
            return False
        row = getattr(mine[0], table).get(mine[1], "")  # bit k from the right: link k
        return theirs[1] < len(row) and row[-(theirs[1] + 1)] == "1"

    @cached_property
    def has_minor_links(self) -> bool:
        """Some route enters a junction on a minor link (give way, stop): priority is there to keep."""
        return bool(self._junction_minor.any())

    @cached_property
    def _junction_minor(self) -> np.ndarray:
        """(routes, J) the route enters junction stretch j on a minor link, padded with False."""
        table = np.zeros(self._junction_table.shape[:2], dtype=bool)
        for i, route in enumerate(self.routes):
            pairs = zip(route.lanes, route.link_states, strict=True)
            minor = [state in ("m", "s") for lane, state in pairs if lane.startswith(":")]
            table[i, : len(minor)] = minor
        return table

    CORRIDOR_SPACING = 0.5
    """Spacing of the corridor samples along each path [m]."""

    @cached_property
    def corridor(self) -> tuple[np.ndarray, np.ndarray]:
        """Lateral range of the lanes beside each reference path: (lo, hi), each (paths, samples) [m],
        at s = k * CORRIDOR_SPACING. At each s the path runs on one lane of an edge (a normal edge, or
        inside a junction an internal edge whose lanes are parallel connections); the corridor spans that
        edge's lanes, so lanes that do not exist beside the path, and the oncoming lanes, are outside. The
        bounds are measured from the path, which may run beside the lane centreline (`_fit_body`)."""
        n_samples = int(np.ceil(np.max(self.paths.length) / self.CORRIDOR_SPACING)) + 1
        s = np.arange(n_samples) * self.CORRIDOR_SPACING
        lo = np.zeros((len(self.routes), n_samples))
        hi = np.zeros((len(self.routes), n_samples))
        for i, route in enumerate(self.routes):
            bounds = []
            for lane_id in route.lanes:
                lane = self.net.getLane(lane_id)
                widths = [la.getWidth() for la in lane.getEdge().getLanes()]
                k = lane.getIndex()  # SUMO counts lanes from the right
                bounds.append((-(widths[k] / 2 + sum(widths[:k])), widths[k] / 2 + sum(widths[k + 1 :])))
            bounds = np.array(bounds)
            lane = self.lane_on_path(np.full(n_samples, i), s)
            # the lanes' bounds are about their centreline; the smoothed, body-fitted path runs beside it
            xy, _ = self.paths.to_cartesian(np.full(n_samples, i), s, np.zeros(n_samples))
            beside = self.centrelines.to_frenet(np.full(n_samples, i), xy).d
            lo[i], hi[i] = bounds[lane, 0] - beside, bounds[lane, 1] - beside
        return lo, hi

    def speed_limits(self, max_lateral_accel: float | None, decel: float) -> np.ndarray:
        """(paths, samples) speed cap [m/s] at s = k * CORRIDOR_SPACING on each reference path: the lane's
        speed limit (inside a junction, the limit of the lane before it) and sqrt(max_lateral_accel [m/s^2]
        / |curvature|) (None: no bend limit), whichever is lower, lowered ahead of each drop so that
        braking at `decel` [m/s^2] reaches it: v(s) <= sqrt(v(s')^2 + 2 decel (s' - s)) for every s' > s."""
        n_samples = self.corridor[0].shape[1]
        s = np.arange(n_samples) * self.CORRIDOR_SPACING
        paths = np.repeat(np.arange(len(self.routes)), n_samples)
        lane = self.lane_on_path(paths, np.tile(s, len(self.routes))).reshape(len(self.routes), n_samples)
        lane_speed = np.full(self.lane_start.shape, np.inf)
        for i, route in enumerate(self.routes):
            posted = np.inf
            for k, lane_id in enumerate(route.lanes):
                # a junction's internal lanes carry netconvert's estimate of a comfortable turning speed,
                # not a posted limit: they keep the limit of the lane they come from
                if not lane_id.startswith(":"):
                    posted = self.net.getLane(lane_id).getSpeed()
                lane_speed[i, k] = posted
        limit = np.take_along_axis(lane_speed, lane, axis=1)
        if max_lateral_accel is not None:
            kappa = np.abs(self.paths.curvature_at(paths, np.tile(s, len(self.routes)))).reshape(limit.shape)
            limit = np.minimum(limit, np.sqrt(max_lateral_accel / np.maximum(kappa, 1e-9)))
        for k in range(n_samples - 2, -1, -1):  # backwards: brake ahead of each drop
            limit[:, k] = np.minimum(limit[:, k], np.sqrt(limit[:, k + 1] ** 2 + 2.0 * decel * self.CORRIDOR_SPACING))
        return limit

    @cached_property
    def drivable(self) -> shapely.Geometry:
        """Union of every lane (normal and internal) and junction polygon, prepared for fast queries."""
        parts = []
        for edge in self.net.getEdges(withInternal=True):
            for lane in edge.getLanes():
                if not lane.allows("passenger"):
                    continue
                shape = lane.getShape()
                if len(shape) >= 2:
                    parts.append(shapely.buffer(shapely.LineString(shape), lane.getWidth() / 2, cap_style="flat"))
        for node in self.net.getNodes():
            shape = node.getShape()
            if len(shape) >= 3:
                # a self-touching junction outline is made valid as polygons plus stray lines; only
                # polygons are area (a line in the union left it a collection without a boundary, and
                # every clearance of the planner's corner check NaN, which passes)
                valid = shapely.get_parts(shapely.make_valid(shapely.Polygon(shape)))
                parts += [g for g in valid if g.geom_type in ("Polygon", "MultiPolygon")]
        area = shapely.union_all(parts)
        if area.is_empty:
            raise NetworkError(f"{self.path}: nothing drivable (no lanes for passenger cars)")
        shapely.prepare(area)
        return area

    def on_road(self, xy: np.ndarray, tolerance: float = 0.0) -> np.ndarray:
        """True for each (…, 2) point [m] that lies on the drivable area grown by `tolerance` [m].

        Exact (shapely's contains): the `RoadGrid` answers every point in a cell wholly inside the area's
        interior or wholly outside it; only points in cells on its border are handed to shapely."""
        area, grid = self.road_area(tolerance)
        xy = np.asarray(xy, dtype=np.float64)
        flat = xy.reshape(-1, 2)
        px, py = np.ascontiguousarray(flat[:, 0]), np.ascontiguousarray(flat[:, 1])
        cells = cell_kinds(grid.kinds, grid.fine_index, grid.fine, grid.x0, grid.y0, px, py)
        inside = cells == ROAD_INSIDE
        border = np.flatnonzero(cells == ROAD_BORDER)
        if len(border):
            inside[border] = shapely.contains_xy(area, px[border], py[border])
        return inside.reshape(xy.shape[:-1])

    @cached_property
    def clearance(self) -> "RoadClearance":
        """Signed distance to the edge of the drivable area, for the planner's footprint check."""
        return RoadClearance.of(self.drivable, self.road_area(0.0)[1])

    def road_area(self, tolerance: float) -> tuple[shapely.Geometry, RoadGrid]:
        """The drivable area grown by `tolerance` [m] (prepared) and its cell grid, made once each."""
        cache = self.__dict__.setdefault("_area_cache", {})
        if tolerance not in cache:
            area = self.drivable if tolerance == 0 else shapely.buffer(self.drivable, tolerance)
            shapely.prepare(area)
            cache[tolerance] = (area, RoadGrid.of(area))
        return cache[tolerance]
