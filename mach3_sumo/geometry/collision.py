"""Oriented-box collision checks, batched.

Boxes are (centre [m], heading [rad], half length [m], half width [m]). Two boxes collide when they
overlap with positive depth (separating-axis test on the four box axes); boxes that only touch do not.
Candidate pairs come from a sort-and-sweep over the centres (within two circumscribed radii), so the
cost grows with the number of nearby pairs, not with every pair.
"""

from __future__ import annotations

import numpy as np


_ALONG_SIGN = np.array([1.0, 1.0, -1.0, -1.0])[None, :, None]
_SIDE_SIGN = np.array([1.0, -1.0, -1.0, 1.0])[None, :, None]


def box_corners(centre: np.ndarray, heading: np.ndarray, half_length: np.ndarray,
                half_width: np.ndarray) -> np.ndarray:
    """(N, 4, 2) corners [m]: front-left, front-right, rear-right, rear-left."""
    cos, sin = np.cos(heading), np.sin(heading)
    along = np.empty((len(cos), 1, 2))
    along[:, 0, 0], along[:, 0, 1] = cos * half_length, sin * half_length
    side = np.empty((len(cos), 1, 2))
    side[:, 0, 0], side[:, 0, 1] = -sin * half_width, cos * half_width
    return centre[:, None, :] + _ALONG_SIGN * along + _SIDE_SIGN * side


def boxes_overlap(centre_a, heading_a, half_length_a, half_width_a,
                  centre_b, heading_b, half_length_b, half_width_b) -> np.ndarray:
    """Element-wise: do box a[k] and box b[k] overlap? (P,) bool.

    Separating-axis test on the four box axes. With T the centre offset, u/v a box's along/side unit
    vectors and c = |cos(heading_b - heading_a)|, s = |sin(...)|, the boxes are apart when any of
        |T.u_a| >= l_a + l_b c + w_b s      |T.v_a| >= w_a + l_b s + w_b c
        |T.u_b| >= l_b + l_a c + w_a s      |T.v_b| >= w_b + l_a s + w_a c
    holds (l, w the half length and half width).
    """
    offset = np.asarray(centre_b, dtype=np.float64) - centre_a
    tx, ty = offset[..., 0], offset[..., 1]
    ca, sa, cb, sb = np.cos(heading_a), np.sin(heading_a), np.cos(heading_b), np.sin(heading_b)
    c = np.abs(ca * cb + sa * sb)
    s = np.abs(sa * cb - ca * sb)
    la, wa, lb, wb = half_length_a, half_width_a, half_length_b, half_width_b
    return ((np.abs(tx * ca + ty * sa) < la + lb * c + wb * s)
            & (np.abs(ty * ca - tx * sa) < wa + lb * s + wb * c)
            & (np.abs(tx * cb + ty * sb) < lb + la * c + wa * s)
            & (np.abs(ty * cb - tx * sb) < wb + la * s + wa * c))


def overlapping_pairs(centre: np.ndarray, heading: np.ndarray, half_length: np.ndarray,
                      half_width: np.ndarray) -> np.ndarray:
    """(K, 2) index pairs i != j of overlapping boxes among N boxes (each pair once).

    Broad phase by sort and sweep along x: after sorting the centres, box i is paired only with the boxes
    whose x lies within two circumscribed radii after it, then pairs too far apart in y are dropped;
    O(N log N + candidates), all in array operations.
    """
    n = len(centre)
    if n < 2:
        return np.empty((0, 2), dtype=np.int64)
    radius = 2.0 * float(np.max(np.hypot(half_length, half_width)))
    order = np.argsort(centre[:, 0])
    x_sorted = centre[order, 0]
    stop = np.searchsorted(x_sorted, x_sorted + radius, side="right")
    counts = stop - np.arange(1, n + 1)
    first = np.repeat(np.arange(n), counts)
    # second = first + 1 + (rank within first's run)
    second = first + 1 + np.arange(len(first)) - np.repeat(np.cumsum(counts) - counts, counts)
    i, j = order[first], order[second]
    near = np.abs(centre[i, 1] - centre[j, 1]) <= radius
    i, j = i[near], j[near]
    if not len(i):
        return np.empty((0, 2), dtype=np.int64)
    hit = boxes_overlap(centre[i], heading[i], half_length[i], half_width[i],
                        centre[j], heading[j], half_length[j], half_width[j])
    return np.stack([i[hit], j[hit]], axis=1)
