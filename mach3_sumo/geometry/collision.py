"""Oriented-box collision checks, batched.

Boxes are (centre [m], heading [rad], half length [m], half width [m]). Two boxes collide when they
overlap with positive depth (separating-axis test on the four box axes); boxes that only touch do not.
Candidate pairs come from a k-d tree over the centres within two circumscribed radii, so the cost grows
with the number of nearby pairs, not with every pair.
"""

from __future__ import annotations

import numpy as np
from scipy.spatial import cKDTree


def box_corners(centre: np.ndarray, heading: np.ndarray, half_length: np.ndarray,
                half_width: np.ndarray) -> np.ndarray:
    """(N, 4, 2) corners [m]: front-left, front-right, rear-right, rear-left."""
    along = np.stack([np.cos(heading), np.sin(heading)], axis=-1) * np.asarray(half_length)[..., None]
    side = np.stack([-np.sin(heading), np.cos(heading)], axis=-1) * np.asarray(half_width)[..., None]
    return np.stack([centre + along + side, centre + along - side, centre - along - side,
                     centre - along + side], axis=-2)


def boxes_overlap(centre_a, heading_a, half_length_a, half_width_a,
                  centre_b, heading_b, half_length_b, half_width_b) -> np.ndarray:
    """Element-wise: do box a[k] and box b[k] overlap? (P,) bool."""
    axes_a = _axes(heading_a)  # (P, 2, 2): rows are the along and side unit vectors
    axes_b = _axes(heading_b)
    extent_a = np.stack([half_length_a, half_width_a], axis=-1)  # (P, 2)
    extent_b = np.stack([half_length_b, half_width_b], axis=-1)
    offset = np.asarray(centre_b, dtype=np.float64) - centre_a  # (P, 2)
    axes = np.concatenate([axes_a, axes_b], axis=1)  # (P, 4, 2) candidate separating axes
    distance = np.abs(np.einsum("pk,pak->pa", offset, axes))
    reach_a = np.einsum("pj,paj->pa", extent_a, np.abs(np.einsum("pak,pjk->paj", axes, axes_a)))
    reach_b = np.einsum("pj,paj->pa", extent_b, np.abs(np.einsum("pak,pjk->paj", axes, axes_b)))
    return np.all(distance < reach_a + reach_b, axis=1)


def overlapping_pairs(centre: np.ndarray, heading: np.ndarray, half_length: np.ndarray,
                      half_width: np.ndarray) -> np.ndarray:
    """(K, 2) index pairs i < j of overlapping boxes among N boxes."""
    if len(centre) < 2:
        return np.empty((0, 2), dtype=np.int64)
    radius = 2.0 * float(np.max(np.hypot(half_length, half_width)))
    pairs = cKDTree(centre).query_pairs(radius, output_type="ndarray")
    if len(pairs) == 0:
        return pairs.reshape(0, 2)
    i, j = pairs[:, 0], pairs[:, 1]
    hit = boxes_overlap(centre[i], heading[i], half_length[i], half_width[i],
                        centre[j], heading[j], half_length[j], half_width[j])
    return pairs[hit]


def _axes(heading) -> np.ndarray:
    c, s = np.cos(heading), np.sin(heading)
    return np.stack([np.stack([c, s], axis=-1), np.stack([-s, c], axis=-1)], axis=-2)
