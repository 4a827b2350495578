"""Vectorised Cartesian <-> Frenet conversion on a set of polyline reference paths.

A path is a polyline; its Frenet frame is piecewise: on segment j, with start point a_j, unit tangent u_j
and left normal n_j = rot90(u_j), a point is p = a_j + (s - s_j) u_j + d n_j, with s the arc length along
the path [m] and d the signed lateral offset [m], positive to the left. Beyond both ends the first and the
last segment are extended, so s < 0 before the start and s > length past the end.

Every path of a `PathSet` is padded to the same number of points, so a batch of vehicles on different
paths is converted with array operations alone (leading agent axis; the per-vehicle search loops are
compiled with numba). `smooth_polyline` turns lane polylines, whose vertices make the heading jump, into
a dense polyline with continuous curvature, which the planner and the tracker need.
"""

from __future__ import annotations

from typing import NamedTuple, Sequence

import numba
import numpy as np
from scipy.interpolate import splev, splprep


class FrenetPoint(NamedTuple):
    """Frenet coordinates of a batch of points."""

    s: np.ndarray
    """Arc length along the path [m]."""
    d: np.ndarray
    """Signed lateral offset, left positive [m]."""
    segment: np.ndarray
    """Index of the segment the point projects onto (a hint for the next call)."""


class PathSet:
    """Polylines padded to a common length for batched Frenet conversion.

    Args:
        polylines: one (M_i, 2) array of points [m] per path; consecutive duplicates are dropped.
        curvature: optional (M_i,) signed curvature at each point [1/m] (left turns positive), e.g. from
            `smooth_polyline`; zero (a polyline's segments are straight) when not given.
    """

    def __init__(self, polylines: Sequence[np.ndarray], curvature: Sequence[np.ndarray] | None = None):
        if curvature is not None:
            polylines = [np.asarray(p, dtype=np.float64) for p in polylines]
            if any(len(np.atleast_1d(k)) != len(p) for k, p in zip(curvature, polylines, strict=True)):
                raise ValueError("curvature needs one value per point")
            if any(np.any(np.linalg.norm(np.diff(p, axis=0), axis=1) <= 1e-6) for p in polylines):
                raise ValueError("points with curvature must be distinct")
        cleaned = [_drop_duplicates(np.asarray(p, dtype=np.float64)) for p in polylines]
        if any(len(p) < 2 for p in cleaned):
            raise ValueError("every path needs at least two distinct points")
        n_points = max(len(p) for p in cleaned)
        count = len(cleaned)
        self.points = np.zeros((count, n_points, 2))
        self.n_segments = np.array([len(p) - 1 for p in cleaned])
        for i, p in enumerate(cleaned):
            self.points[i, : len(p)] = p
            self.points[i, len(p) :] = p[-1]  # padding repeats the end point
        delta = np.diff(self.points, axis=1)
        seg_len = np.linalg.norm(delta, axis=2)
        valid = np.arange(n_points - 1)[None, :] < self.n_segments[:, None]
        # Padded segments (never selected: indices are clamped to real ones) get a zero tangent.
        safe_len = np.where(valid, seg_len, 1.0)
        tangent = np.where(valid[..., None], delta / safe_len[..., None], 0.0)
        self.seg_len = np.where(valid, seg_len, 0.0)
        self.tangent = tangent
        self.normal = np.stack([-tangent[..., 1], tangent[..., 0]], axis=-1)
        self.seg_start = np.concatenate([np.zeros((count, 1)), np.cumsum(self.seg_len, axis=1)], axis=1)
        self.length = self.seg_start[np.arange(count), self.n_segments]
        self.curvature = np.zeros((count, n_points))
        """Curvature at each point [1/m] (padding repeats the last)."""
        if curvature is not None:
            for i, k in enumerate(curvature):
                self.curvature[i, : len(k)] = k
                self.curvature[i, len(k) :] = k[-1]
        # One row per (path, segment) for the hot projection: start x, y, tangent x, y, arc length at the
        # start, and the clamp bounds of the foot point (open-ended before the first / past the last segment).
        n_seg_max = self.seg_len.shape[1]
        index = np.arange(n_seg_max)[None, :]
        low = np.where(index == 0, -np.inf, 0.0)
        high = np.where(index >= (self.n_segments - 1)[:, None], np.inf, self.seg_len)
        self._table = np.stack(
            [
                self.points[:, :-1, 0],
                self.points[:, :-1, 1],
                self.tangent[..., 0],
                self.tangent[..., 1],
                self.seg_start[:, :-1],
                np.broadcast_to(low, high.shape),
                high,
            ],
            axis=-1,
        ).reshape(count * n_seg_max, 7)

    def __len__(self) -> int:
        return len(self.n_segments)

    def polyline(self, path: int) -> np.ndarray:
        """The (M, 2) points of one path [m], without padding."""
        return self.points[path, : self.n_segments[path] + 1]

    def to_frenet(
        self, path: np.ndarray, xy: np.ndarray, hint: np.ndarray | None = None, window: int = 16
    ) -> FrenetPoint:
        """Project points onto their paths.

        Args:
            path: (N,) path index per point.
            xy: (N, 2) Cartesian points [m].
            hint: (N,) segment index from the previous call; the search then covers `window` segments
                starting two before it (a step at v_max is 0.83 m, under four of the 0.25 m segments of
                a smoothed path). None searches every segment.
            window: segments searched around the hint.
        Returns:
            FrenetPoint of (N,) arrays.
        """
        path = np.ascontiguousarray(path, dtype=np.int64)
        xy = np.asarray(xy, dtype=np.float64)
        n_seg_max = self.seg_len.shape[1]
        if hint is None:
            first, window = np.zeros(len(path), dtype=np.int64), n_seg_max
        else:
            first = np.asarray(hint, dtype=np.int64) - 2
        s, d, segment = _project(
            self._table,
            n_seg_max,
            self.n_segments,
            path,
            np.ascontiguousarray(xy[:, 0]),
            np.ascontiguousarray(xy[:, 1]),
            first,
            window,
        )
        return FrenetPoint(s, d, segment)

    def project(
        self, path: np.ndarray, x: np.ndarray, y: np.ndarray, hint: np.ndarray, window: int = 16
    ) -> FrenetPoint:
        """`to_frenet` for points given as contiguous float64 x and y arrays [m], with a segment hint (the
        co-simulation's per-step call, without the copies)."""
        first = np.asarray(hint, dtype=np.int64) - 2
        s, d, segment = _project(
            self._table,
            self.seg_len.shape[1],
            self.n_segments,
            np.ascontiguousarray(path, dtype=np.int64),
            x,
            y,
            first,
            window,
        )
        return FrenetPoint(s, d, segment)

    def segment_at(self, path: np.ndarray, s: np.ndarray) -> np.ndarray:
        """Index of the segment that holds arc length s on each path (clamped to the ends)."""
        return _segment_at(
            self.seg_start,
            self.n_segments,
            np.ascontiguousarray(path, dtype=np.int64),
            np.ascontiguousarray(s, dtype=np.float64),
        )

    def curvature_at(self, path: np.ndarray, s: np.ndarray) -> np.ndarray:
        """Curvature of the path at arc length s [1/m], linear between points, held beyond the ends."""
        path = np.asarray(path)
        seg = self.segment_at(path, s)
        start = self.seg_start[path, seg]
        frac = np.clip((np.asarray(s) - start) / np.maximum(self.seg_len[path, seg], 1e-12), 0.0, 1.0)
        return (1 - frac) * self.curvature[path, seg] + frac * self.curvature[path, seg + 1]

    def to_cartesian(self, path: np.ndarray, s: np.ndarray, d: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Frenet (s, d) [m] -> Cartesian points (N, 2) [m] and path heading (N,) [rad, from +x, CCW]."""
        path = np.asarray(path)
        s = np.asarray(s, dtype=np.float64)
        d = np.asarray(d, dtype=np.float64)
        seg = self.segment_at(path, s)
        start = self.points[path, seg]
        tangent = self.tangent[path, seg]
        normal = self.normal[path, seg]
        along = s - self.seg_start[path, seg]
        xy = start + along[:, None] * tangent + d[:, None] * normal
        return xy, np.arctan2(tangent[:, 1], tangent[:, 0])


def _drop_duplicates(points: np.ndarray, eps: float = 1e-6) -> np.ndarray:
    keep = np.ones(len(points), dtype=bool)
    keep[1:] = np.linalg.norm(np.diff(points, axis=0), axis=1) > eps
    return points[keep]


@numba.njit(cache=True)
def _project(table, n_seg_max, n_segments, path, x, y, first, window):
    """Nearest foot point over segments first .. first + window - 1 (clamped) of each point's path.

    table rows: start x, start y, tangent x, tangent y, arc length at the start, lowest and highest foot
    position along the segment. The first minimum wins, as numpy's argmin would pick it.
    """
    n = len(path)
    s_out = np.empty(n)
    d_out = np.empty(n)
    seg_out = np.empty(n, dtype=np.int64)
    for i in range(n):
        last = n_segments[path[i]] - 1
        best = np.inf
        for w in range(window):
            c = min(max(first[i] + w, 0), last)
            k = path[i] * n_seg_max + c
            start_x, start_y, tangent_x, tangent_y = table[k, 0], table[k, 1], table[k, 2], table[k, 3]
            rel_x = x[i] - start_x
            rel_y = y[i] - start_y
            along = min(max(rel_x * tangent_x + rel_y * tangent_y, table[k, 5]), table[k, 6])
            gap_x = rel_x - along * tangent_x
            gap_y = rel_y - along * tangent_y
            dist2 = gap_x * gap_x + gap_y * gap_y
            if dist2 < best:
                best = dist2
                s_out[i] = table[k, 4] + along
                d_out[i] = tangent_x * rel_y - tangent_y * rel_x
                seg_out[i] = c
    return s_out, d_out, seg_out


@numba.njit(cache=True)
def _segment_at(seg_start, n_segments, path, s):
    out = np.empty(len(path), dtype=np.int64)
    for i in range(len(path)):
        row = seg_start[path[i]]
        # last segment whose start is <= s, by bisection over the real segments
        lo, hi = 0, n_segments[path[i]] - 1
        while lo < hi:
            mid = (lo + hi + 1) // 2
            if row[mid] <= s[i]:
                lo = mid
            else:
                hi = mid - 1
        out[i] = lo
    return out


def smooth_polyline(
    points: np.ndarray,
    spacing: float = 0.25,
    rms: float = 0.01,
    knot_spacing: float = 0.5,
    max_curvature: float = np.inf,
) -> tuple[np.ndarray, np.ndarray]:
    """A dense, curvature-continuous version of a polyline.

    The polyline is resampled every `knot_spacing` m, fitted with a quintic smoothing spline whose
    residual is `rms` m per sample, and sampled every `spacing` m. On the bundled networks the result
    stays within 8 cm of the lane polylines (the tightest turn has a 4.2 m radius). Where the fit bends
    tighter than `max_curvature` [1/m] (a junction lane drawn with a kink, a lane that turns tighter than a
    car can), the knots near the bend (within SMOOTH_REACH, growing) lose weight and the fit is redone, up to
    SMOOTH_PASSES times: the path widens the bend locally and stays on the lane elsewhere.

    Returns:
        (M, 2) points [m] and (M,) signed curvature [1/m], left turns positive.
    """
    points = _drop_duplicates(np.asarray(points, dtype=np.float64))
    arc = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(points, axis=0), axis=1))])
    knots = np.linspace(0.0, arc[-1], max(int(np.ceil(arc[-1] / knot_spacing)), 1) + 1)
    resampled = np.column_stack([np.interp(knots, arc, points[:, 0]), np.interp(knots, arc, points[:, 1])])
    degree = min(5, len(knots) - 1)
    if degree < 3:
        return resampled, np.zeros(len(resampled))
    weight = np.ones(len(knots))
    for attempt in range(SMOOTH_PASSES):
        tck, _ = splprep([resampled[:, 0], resampled[:, 1]], u=knots, w=weight, s=len(knots) * rms**2, k=degree)
        over = np.abs(_spline_curvature(tck, knots)) > max_curvature
        if not over.any():
            break
        reach = SMOOTH_REACH * (1.0 + 0.25 * attempt)  # a bend that stays tight widens over a longer stretch
        near = np.abs(knots[:, None] - knots[over][None, :]).min(axis=1) < reach
        weight[near] *= SMOOTH_RELAX
    u = np.linspace(0.0, arc[-1], max(int(np.ceil(arc[-1] / spacing)), 1) + 1)
    x, y = splev(u, tck)
    return np.column_stack([x, y]), _spline_curvature(tck, u)


SMOOTH_PASSES = 20
"""Most fits of `smooth_polyline` that relax a too-tight bend."""
SMOOTH_REACH = 3.0
"""Knots this close to a too-tight bend lose weight in the first pass [m]; a quarter more each pass."""
SMOOTH_RELAX = 0.4
"""Factor on their weight per pass."""


def _spline_curvature(tck, u: np.ndarray) -> np.ndarray:
    dx, dy = splev(u, tck, der=1)
    ddx, ddy = splev(u, tck, der=2)
    return (dx * ddy - dy * ddx) / np.maximum(dx * dx + dy * dy, 1e-12) ** 1.5
