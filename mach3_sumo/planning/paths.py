"""Reference paths and their lane corridors as the planner's numba kernels read them.

`Paths` holds every path of a `PathSet` (padded to a common length) with the corridor of lanes beside it;
`path_of` and `corridor_of` take one path's rows out of it, and `pose`, `path_curvature` and `corridor_at`
answer a point on that path.
"""

from __future__ import annotations

from typing import NamedTuple

import numba
import numpy as np

from ..geometry.frenet import PathSet


class Paths(NamedTuple):
    """Every reference path with its corridor, P paths of at most M points, corridors of K samples."""

    points: np.ndarray
    """(P, M, 2) vertices [m], padding repeating the last."""
    tangent: np.ndarray
    """(P, M - 1, 2) unit tangent of each segment (zero on padding)."""
    seg_start: np.ndarray
    """(P, M) arc length [m] at each vertex."""
    seg_len: np.ndarray
    """(P, M - 1) segment lengths [m] (zero on padding)."""
    curvature: np.ndarray
    """(P, M) curvature [1/m] at each vertex."""
    n_segments: np.ndarray
    """(P,) int64 real segments per path."""
    corridor_lo: np.ndarray
    """(P, K) lowest lateral offset [m] of the lanes beside the path, every `corridor_spacing` m."""
    corridor_hi: np.ndarray
    """(P, K) highest lateral offset [m]."""
    corridor_spacing: float
    """[m] between corridor samples."""

    @staticmethod
    def of(paths: PathSet, corridor: tuple[np.ndarray, np.ndarray], spacing: float) -> "Paths":
        """The kernels' view of a `PathSet` and its (lo, hi) corridor sampled every `spacing` m."""
        lo, hi = (np.ascontiguousarray(c) for c in corridor)
        return Paths(
            paths.points,
            paths.tangent,
            paths.seg_start,
            paths.seg_len,
            paths.curvature,
            paths.n_segments,
            lo,
            hi,
            spacing,
        )


class Path(NamedTuple):
    """One reference path's rows of `Paths`."""

    points: np.ndarray
    tangent: np.ndarray
    seg_start: np.ndarray
    seg_len: np.ndarray
    curvature: np.ndarray
    n_seg: int


class Corridor(NamedTuple):
    """One reference path's corridor: lateral bounds lo, hi [m] every `spacing` m of arc length."""

    lo: np.ndarray
    hi: np.ndarray
    spacing: float


@numba.njit(cache=True)
def path_of(paths, p):
    """Path p of `Paths`."""
    return Path(
        paths.points[p], paths.tangent[p], paths.seg_start[p], paths.seg_len[p], paths.curvature[p], paths.n_segments[p]
    )


@numba.njit(cache=True)
def corridor_of(paths, p):
    """The corridor of path p of `Paths`."""
    return Corridor(paths.corridor_lo[p], paths.corridor_hi[p], paths.corridor_spacing)


@numba.njit(cache=True)
def path_end(path):
    """Arc length [m] of the path's last vertex."""
    return path.seg_start[path.n_seg - 1] + path.seg_len[path.n_seg - 1]


@numba.njit(cache=True)
def _segment(seg_start, n_seg, s):
    """The segment holding arc length s [m] (the first or last beyond the ends), by bisection."""
    lo, hi = 0, n_seg - 1
    while lo < hi:
        mid = (lo + hi + 1) // 2
        if seg_start[mid] <= s:
            lo = mid
        else:
            hi = mid - 1
    return lo


@numba.njit(cache=True)
def path_curvature(path, s):
    """The path's curvature [1/m] at arc length s [m], linear along each segment, and the segment."""
    j = _segment(path.seg_start, path.n_seg, s)
    frac = min(max((s - path.seg_start[j]) / max(path.seg_len[j], 1e-12), 0.0), 1.0)
    return (1.0 - frac) * path.curvature[j] + frac * path.curvature[j + 1], j


@numba.njit(cache=True)
def corridor_at(corridor, s):
    """Conservative corridor (lo, hi) [m] at arc length s [m]: the narrower of the two neighbouring samples."""
    lo_row, hi_row = corridor.lo, corridor.hi
    k = int(np.floor(s / corridor.spacing))
    k0 = min(max(k, 0), len(lo_row) - 1)
    k1 = min(max(k + 1, 0), len(lo_row) - 1)
    return max(lo_row[k0], lo_row[k1]), min(hi_row[k0], hi_row[k1])


@numba.njit(cache=True)
def pose(path, s, d):
    """Cartesian point at (s, d) [m] on a path, the path's heading there [rad], its curvature and the
    scale 1 - kappa_ref d. The normal turns smoothly along each segment (from the mean of the neighbouring
    segments' tangents at each vertex), so offset points and headings do not jump at the vertices."""
    points, tangent, seg_start, seg_len, n_seg = path.points, path.tangent, path.seg_start, path.seg_len, path.n_seg
    kappa_ref, j = path_curvature(path, s)
    along = s - seg_start[j]
    frac = min(max(along / max(seg_len[j], 1e-12), 0.0), 1.0)
    ax, ay = tangent[j, 0] + tangent[max(j - 1, 0), 0], tangent[j, 1] + tangent[max(j - 1, 0), 1]
    bx, by = tangent[j, 0] + tangent[min(j + 1, n_seg - 1), 0], tangent[j, 1] + tangent[min(j + 1, n_seg - 1), 1]
    tx, ty = (1.0 - frac) * ax + frac * bx, (1.0 - frac) * ay + frac * by
    norm = np.hypot(tx, ty)
    tx, ty = tx / norm, ty / norm
    x = points[j, 0] + along * tangent[j, 0] - d * ty
    y = points[j, 1] + along * tangent[j, 1] + d * tx
    return x, y, np.arctan2(ty, tx), kappa_ref, max(1.0 - kappa_ref * d, 0.1)
