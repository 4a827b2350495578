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

    def __len__(self) -> int:
        return len(self.n_segments)

    def polyline(self, path: int) -> np.ndarray:
        """The (M, 2) points of one path [m], without padding."""
        return self.points[path, : self.n_segments[path] + 1]

    def to_frenet(self, path: np.ndarray, xy: np.ndarray, hint: np.ndarray | None = None,
                  window: int = 24) -> FrenetPoint:
        """Project points onto their paths.

        Args:
            path: (N,) path index per point.
            xy: (N, 2) Cartesian points [m].
            hint: (N,) segment index from the previous call; the search then covers `window` segments
                starting two before it (vehicles move well under a segment's worth per step). None
                searches every segment.
            window: segments searched around the hint.
        Returns:
            FrenetPoint of (N,) arrays.
        """
        path = np.asarray(path)
        xy = np.asarray(xy, dtype=np.float64)
        n_seg = self.n_segments[path]
        if hint is None:
            candidates = np.broadcast_to(np.arange(self.seg_len.shape[1]), (len(path), self.seg_len.shape[1]))
        else:
            candidates = np.asarray(hint)[:, None] - 2 + np.arange(window)[None, :]
        candidates = np.clip(candidates, 0, (n_seg - 1)[:, None])
        rows = path[:, None]
        start = self.points[rows, candidates]  # (N, W, 2)
        tangent = self.tangent[rows, candidates]
        seg_len = self.seg_len[rows, candidates]
        rel = xy[:, None, :] - start
        along = np.einsum("nwk,nwk->nw", rel, tangent)
        # Clamp to the segment, except before the first and past the last one (extrapolation).
        low = np.where(candidates == 0, -np.inf, 0.0)
        high = np.where(candidates == (n_seg - 1)[:, None], np.inf, seg_len)
        along_c = np.clip(along, low, high)
        foot = start + along_c[..., None] * tangent
        dist2 = np.sum((xy[:, None, :] - foot) ** 2, axis=2)
        best = np.argmin(dist2, axis=1)
        pick = np.arange(len(path))
        seg = candidates[pick, best]
        tan = tangent[pick, best]
        rel_b = rel[pick, best]
        s = self.seg_start[path, seg] + along_c[pick, best]
        d = tan[:, 0] * rel_b[:, 1] - tan[:, 1] * rel_b[:, 0]
        return FrenetPoint(s, d, seg)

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
