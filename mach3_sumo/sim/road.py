"""The road grid: square cells over a drivable area that answer most on-road and clearance queries
without shapely (`RoadGrid`, `road_kind`, `cell_kinds`), and the signed distance to the area's edge on its
border cells (`RoadClearance`, `road_clearance`) for the planner's footprint check."""

from __future__ import annotations

from dataclasses import dataclass

import numba
import numpy as np
import shapely

ROAD_CELL = 1.0
"""Cell size of the grid that answers most on-road queries without shapely [m]."""
ROAD_SUBCELLS = 4
"""Finer cells per side of a border cell."""
ROAD_MARGIN = 1e-6
"""Margin around each cell when it is classified [m] (covers the rounding of a point into a cell)."""
ROAD_OUTSIDE, ROAD_INSIDE, ROAD_BORDER = 0, 1, 2
"""Kinds of road-grid cell: wholly outside the drivable area, within its interior, on its border."""


@dataclass(frozen=True)
class RoadGrid:
    """Square cells of ROAD_CELL over an area's bounds, each ROAD_INSIDE (within the area's interior),
    ROAD_OUTSIDE (apart from it) or ROAD_BORDER; a border cell is split once more into ROAD_SUBCELLS x
    ROAD_SUBCELLS cells of the same three kinds. Each cell is classified with a margin of ROAD_MARGIN
    around it, so a point rounded into a neighbouring cell still gets a true answer."""

    kinds: np.ndarray
    """(rows, columns) int8, row = y."""
    fine_index: np.ndarray
    """(rows, columns) int64: a border cell's index into `fine` (-1 for the others)."""
    fine: np.ndarray
    """(border cells, ROAD_SUBCELLS, ROAD_SUBCELLS) int8 kinds of the finer cells."""
    x0: float
    y0: float

    @staticmethod
    def of(area: shapely.Geometry) -> "RoadGrid":
        x_min, y_min, x_max, y_max = area.bounds
        x0, y0 = x_min - ROAD_CELL, y_min - ROAD_CELL
        columns = int(np.ceil((x_max - x0) / ROAD_CELL)) + 1
        rows = int(np.ceil((y_max - y0) / ROAD_CELL)) + 1
        gx, gy = np.meshgrid(x0 + ROAD_CELL * np.arange(columns), y0 + ROAD_CELL * np.arange(rows))
        kinds = _classify(area, gx, gy, ROAD_CELL)
        border_rows, border_columns = np.nonzero(kinds == ROAD_BORDER)
        fine_index = np.full(kinds.shape, -1, dtype=np.int64)
        fine_index[border_rows, border_columns] = np.arange(len(border_rows))
        sub = ROAD_CELL / ROAD_SUBCELLS
        offset = sub * np.arange(ROAD_SUBCELLS)
        fx = gx[border_rows, border_columns][:, None, None] + offset[None, None, :]
        fy = gy[border_rows, border_columns][:, None, None] + offset[None, :, None]
        fx, fy = np.broadcast_arrays(fx, fy)
        fine = _classify(area, fx, fy, sub) if len(border_rows) else np.zeros((0, ROAD_SUBCELLS, ROAD_SUBCELLS))
        return RoadGrid(kinds, fine_index, fine.astype(np.int8), float(x0), float(y0))


@dataclass(frozen=True)
class RoadClearance:
    """Signed distance [m] to the edge of an area (positive inside) on the border cells of its `RoadGrid`,
    sampled on their subcell corners (every ROAD_CELL / ROAD_SUBCELLS m) and bilinear in between: exact on
    straight edges, within 6 cm near the edges' vertices. `road_clearance` answers a point."""

    grid: RoadGrid
    distance: np.ndarray
    """(border cells, ROAD_SUBCELLS + 1, ROAD_SUBCELLS + 1) signed distance [m], row = y."""

    @staticmethod
    def of(area: shapely.Geometry, grid: RoadGrid) -> "RoadClearance":
        rows, columns = np.nonzero(grid.fine_index >= 0)
        order = np.argsort(grid.fine_index[rows, columns])
        rows, columns = rows[order], columns[order]
        offset = ROAD_CELL / ROAD_SUBCELLS * np.arange(ROAD_SUBCELLS + 1)
        x = grid.x0 + ROAD_CELL * columns[:, None, None] + offset[None, None, :]
        y = grid.y0 + ROAD_CELL * rows[:, None, None] + offset[None, :, None]
        x, y = np.broadcast_arrays(x, y)
        distance = shapely.distance(area.boundary, shapely.points(x, y))
        distance = np.where(shapely.contains_xy(area, x, y), distance, -distance)
        return RoadClearance(grid, np.ascontiguousarray(distance, dtype=np.float64))


@numba.njit(cache=True)
def road_clearance(kinds, fine_index, distance, x0, y0, px, py):
    """Signed distance [m] from point (px, py) to the area's edge where the point lies in a border cell;
    in a cell wholly inside it, ROAD_CELL (at least 0), wholly outside, -ROAD_CELL (less than 0)."""
    u = (px - x0) / ROAD_CELL
    v = (py - y0) / ROAD_CELL
    if not (u >= 0.0 and v >= 0.0):
        return -ROAD_CELL
    column, row = int(u), int(v)
    if column >= kinds.shape[1] or row >= kinds.shape[0]:
        return -ROAD_CELL
    kind = kinds[row, column]
    if kind == ROAD_INSIDE:
        return ROAD_CELL
    if kind == ROAD_OUTSIDE:
        return -ROAD_CELL
    table = distance[fine_index[row, column]]
    fu, fv = (u - column) * ROAD_SUBCELLS, (v - row) * ROAD_SUBCELLS
    i, j = min(int(fu), ROAD_SUBCELLS - 1), min(int(fv), ROAD_SUBCELLS - 1)
    a, b = fu - i, fv - j
    return (1.0 - b) * ((1.0 - a) * table[j, i] + a * table[j, i + 1]) + b * (
        (1.0 - a) * table[j + 1, i] + a * table[j + 1, i + 1]
    )


def _classify(area: shapely.Geometry, x: np.ndarray, y: np.ndarray, size: float) -> np.ndarray:
    """Kinds of the square cells with lower-left corners (x, y) [m] and side `size` [m], grown by
    ROAD_MARGIN."""
    cells = shapely.box(x - ROAD_MARGIN, y - ROAD_MARGIN, x + size + ROAD_MARGIN, y + size + ROAD_MARGIN)
    kinds = np.full(x.shape, ROAD_BORDER, dtype=np.int8)
    kinds[shapely.contains_properly(area, cells)] = ROAD_INSIDE
    kinds[~shapely.intersects(area, cells)] = ROAD_OUTSIDE
    return kinds


@numba.njit(cache=True)
def road_kind(kinds, fine_index, fine, x0, y0, px, py):
    """Kind of the road-grid cell (the finer one inside a border cell) under point (px, py) [m]."""
    u = (px - x0) / ROAD_CELL
    v = (py - y0) / ROAD_CELL
    if not (u >= 0.0 and v >= 0.0):  # also NaN
        return ROAD_OUTSIDE
    column, row = int(u), int(v)  # truncation is the floor here
    if column >= kinds.shape[1] or row >= kinds.shape[0]:
        return ROAD_OUTSIDE
    kind = kinds[row, column]
    if kind != ROAD_BORDER:
        return kind
    sub_column = min(int((u - column) * ROAD_SUBCELLS), ROAD_SUBCELLS - 1)
    sub_row = min(int((v - row) * ROAD_SUBCELLS), ROAD_SUBCELLS - 1)
    return fine[fine_index[row, column], sub_row, sub_column]


@numba.njit(cache=True)
def cell_kinds(kinds, fine_index, fine, x0, y0, px, py):
    """`road_kind` of each point."""
    out = np.empty(len(px), dtype=np.int8)
    for i in range(len(px)):
        out[i] = road_kind(kinds, fine_index, fine, x0, y0, px[i], py[i])
    return out
