"""Vectorised Cartesian <-> Frenet conversion on a set of polyline reference paths.

A path is a polyline; its Frenet frame is piecewise: on segment j, with start point a_j, unit tangent u_j
and left normal n_j = rot90(u_j), a point is p = a_j + (s - s_j) u_j + d n_j, with s the arc length along
the path [m] and d the signed lateral offset [m], positive to the left. Beyond both ends the first and the
last segment are extended, so s < 0 before the start and s > length past the end.

Every path of a `PathSet` is padded to the same number of points, so a batch of vehicles on different
paths is converted with array operations alone (leading agent axis, no Python loop per vehicle).
"""

from __future__ import annotations

from typing import NamedTuple, Sequence

import numpy as np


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
    """

    def __init__(self, polylines: Sequence[np.ndarray]):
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
        # Flat copies per segment for the hot projection (one gather per quantity).
        self._start_x = self.points[:, :-1, 0].ravel().copy()
        self._start_y = self.points[:, :-1, 1].ravel().copy()
        self._tan_x = self.tangent[..., 0].ravel().copy()
        self._tan_y = self.tangent[..., 1].ravel().copy()
        self._len_flat = self.seg_len.ravel().copy()
        self._seg_start_flat = self.seg_start[:, :-1].ravel().copy()

    def __len__(self) -> int:
        return len(self.n_segments)

    def polyline(self, path: int) -> np.ndarray:
        """The (M, 2) points of one path [m], without padding."""
        return self.points[path, : self.n_segments[path] + 1]

    def to_frenet(self, path: np.ndarray, xy: np.ndarray, hint: np.ndarray | None = None,
                  window: int = 8) -> FrenetPoint:
        """Project points onto their paths.

        Args:
            path: (N,) path index per point.
            xy: (N, 2) Cartesian points [m].
            hint: (N,) segment index from the previous call; the search then covers `window` segments
                starting two before it (vehicles move less than a segment per step: the bundled paths'
                shortest segment is 1.16 m, a step at v_max 0.83 m). None searches every segment.
            window: segments searched around the hint.
        Returns:
            FrenetPoint of (N,) arrays.
        """
        path = np.asarray(path)
        xy = np.asarray(xy, dtype=np.float64)
        last = (self.n_segments[path] - 1)[:, None]
        if hint is None:
            candidates = np.broadcast_to(np.arange(self.seg_len.shape[1]), (len(path), self.seg_len.shape[1]))
        else:
            candidates = np.asarray(hint)[:, None] + np.arange(-2, window - 2)[None, :]
        candidates = np.minimum(np.maximum(candidates, 0), last)
        flat = path[:, None] * self.seg_len.shape[1] + candidates  # index into the flattened segments
        rel_x = xy[:, 0:1] - self._start_x[flat]
        rel_y = xy[:, 1:2] - self._start_y[flat]
        tx, ty = self._tan_x[flat], self._tan_y[flat]
        along = rel_x * tx + rel_y * ty
        # Clamp to the segment, except before the first and past the last one (extrapolation).
        along_c = np.where(candidates == 0, along, np.maximum(along, 0.0))
        along_c = np.where(candidates == last, along_c, np.minimum(along_c, self._len_flat[flat]))
        dist2 = (rel_x - along_c * tx) ** 2 + (rel_y - along_c * ty) ** 2
        pick = (np.arange(len(path)), np.argmin(dist2, axis=1))
        seg_flat = flat[pick]
        s = self._seg_start_flat[seg_flat] + along_c[pick]
        d = self._tan_x[seg_flat] * rel_y[pick] - self._tan_y[seg_flat] * rel_x[pick]
        return FrenetPoint(s, d, candidates[pick])

    def segment_at(self, path: np.ndarray, s: np.ndarray) -> np.ndarray:
        """Index of the segment that holds arc length s on each path (clamped to the ends)."""
        path = np.asarray(path)
        s = np.asarray(s, dtype=np.float64)
        inner = self.seg_start[path, 1:-1]  # boundaries between segments
        seg = np.sum(inner <= s[:, None], axis=1)
        return np.minimum(seg, self.n_segments[path] - 1)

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
