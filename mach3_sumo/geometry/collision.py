"""Oriented-box collision checks, batched.

Boxes are (centre [m], heading [rad], half length [m], half width [m]). Two boxes collide when they
overlap with positive depth (separating-axis test on the four box axes); boxes that only touch do not.
Candidate pairs come from a sort-and-sweep over the centres (within two circumscribed radii), so the
cost grows with the number of nearby pairs, not with every pair. The loops are compiled with numba:
at tens of vehicles numpy's per-call overhead, not arithmetic, would dominate.
"""

from __future__ import annotations

import numba
import numpy as np

ALONG_SIGN = (1.0, 1.0, -1.0, -1.0)
SIDE_SIGN = (1.0, -1.0, -1.0, 1.0)
"""Corners in order front-left, front-right, rear-right, rear-left: signs of the half length and width."""


@numba.njit(cache=True)
def corner(cx, cy, cos, sin, half_length, half_width, c):
    """Corner c (front-left, front-right, rear-right, rear-left) of a box with centre (cx, cy) [m], heading
    of cosine `cos` and sine `sin`, half sizes [m]."""
    return (
        cx + ALONG_SIGN[c] * (cos * half_length) + SIDE_SIGN[c] * (-sin * half_width),
        cy + ALONG_SIGN[c] * (sin * half_length) + SIDE_SIGN[c] * (cos * half_width),
    )


def box_corners(centre: np.ndarray, heading: np.ndarray, half_length: np.ndarray, half_width: np.ndarray) -> np.ndarray:
    """(N, 4, 2) corners [m]: front-left, front-right, rear-right, rear-left (half sizes scalars or (N,))."""
    centre = np.asarray(centre, dtype=np.float64)
    n = len(centre)
    as_array = [
        np.ascontiguousarray(np.broadcast_to(np.asarray(a, dtype=np.float64), (n,)))
        for a in (centre[:, 0], centre[:, 1], heading, half_length, half_width)
    ]
    return _corners(*as_array)


@numba.njit(cache=True)
def _corners(cx, cy, heading, half_length, half_width):
    out = np.empty((len(cx), 4, 2))
    for i in range(len(cx)):
        cos, sin = np.cos(heading[i]), np.sin(heading[i])
        for c in range(4):
            out[i, c, 0], out[i, c, 1] = corner(cx[i], cy[i], cos, sin, half_length[i], half_width[i], c)
    return out


REAR_END_HEADING = np.radians(45.0)
"""Largest heading difference [rad] at which a collision counts as one car running into the other."""


def struck_from_behind(centre_a, heading_a, centre_b, heading_b, width: float = 1.85) -> np.ndarray:
    """Element-wise: was box a hit from behind by box b? True where both travel the same way (headings
    within REAR_END_HEADING), b's centre lies behind a's along a's heading and less than `width` [m] to
    its side (a side-swipe or a cut-in beside the other car is not a rear-end). (P,) bool; centres
    (P, 2) [m], headings (P,) [rad]; scalars broadcast."""
    centre_a, centre_b = np.atleast_2d(centre_a), np.atleast_2d(centre_b)
    heading_a, heading_b = np.asarray(heading_a, dtype=np.float64), np.asarray(heading_b, dtype=np.float64)
    rel_x, rel_y = centre_b[:, 0] - centre_a[:, 0], centre_b[:, 1] - centre_a[:, 1]
    behind = rel_x * np.cos(heading_a) + rel_y * np.sin(heading_a)
    beside = -rel_x * np.sin(heading_a) + rel_y * np.cos(heading_a)
    turn = np.abs((heading_b - heading_a + np.pi) % (2.0 * np.pi) - np.pi)
    return (behind < 0.0) & (np.abs(beside) < width) & (turn < REAR_END_HEADING)


STRIKE_CONE = np.radians(60.0)
"""Largest angle [rad] between a vehicle's heading and the direction to the other's centre at which, in a
collision, it struck the other whatever the other did."""


def strikes(centre_a, heading_a, centre_b, heading_b) -> np.ndarray:
    """Element-wise: in a collision of a with b, was a a striking vehicle? True where b's centre lies ahead
    of a's within STRIKE_CONE of a's heading (a ran into it with its front), or a's heading points at b at
    least as much as b's points at a (converging side by side: the one turning into the other); in every
    collision one at least struck, in a head-on both. (P,) bool; centres (P, 2) [m], headings (P,) [rad]."""
    centre_a, centre_b = np.atleast_2d(centre_a), np.atleast_2d(centre_b)
    heading_a, heading_b = np.asarray(heading_a, dtype=np.float64), np.asarray(heading_b, dtype=np.float64)
    rel_x, rel_y = centre_b[:, 0] - centre_a[:, 0], centre_b[:, 1] - centre_a[:, 1]
    distance = np.maximum(np.hypot(rel_x, rel_y), 1e-9)
    towards_b = (rel_x * np.cos(heading_a) + rel_y * np.sin(heading_a)) / distance
    towards_a = -(rel_x * np.cos(heading_b) + rel_y * np.sin(heading_b)) / distance
    return (towards_b > np.cos(STRIKE_CONE)) | (towards_b >= towards_a)


def boxes_overlap(
    centre_a, heading_a, half_length_a, half_width_a, centre_b, heading_b, half_length_b, half_width_b
) -> np.ndarray:
    """Element-wise: do box a[k] and box b[k] overlap? (P,) bool. Scalars broadcast.

    Separating-axis test on the four box axes. With T the centre offset, u/v a box's along/side unit
    vectors and c = |cos(heading_b - heading_a)|, s = |sin(...)|, the boxes are apart when any of
        |T.u_a| >= l_a + l_b c + w_b s      |T.v_a| >= w_a + l_b s + w_b c
        |T.u_b| >= l_b + l_a c + w_a s      |T.v_b| >= w_b + l_a s + w_a c
    holds (l, w the half length and half width).
    """
    centre_a, centre_b = np.asarray(centre_a, dtype=np.float64), np.asarray(centre_b, dtype=np.float64)
    parts = np.broadcast_arrays(
        centre_a[..., 0],
        centre_a[..., 1],
        heading_a,
        half_length_a,
        half_width_a,
        centre_b[..., 0],
        centre_b[..., 1],
        heading_b,
        half_length_b,
        half_width_b,
    )
    flat = [np.array(p, dtype=np.float64).ravel() for p in parts]  # copies: broadcast views are read-only
    return _overlap_many(*flat).reshape(parts[0].shape)


def overlapping_pairs(
    centre: np.ndarray, heading: np.ndarray, half_length: np.ndarray, half_width: np.ndarray
) -> np.ndarray:
    """(K, 2) index pairs (i, j) of overlapping boxes among N boxes, each pair once.

    Broad phase by sort and sweep along x: after sorting the centres, box i is tested only against the
    boxes whose x lies within two circumscribed radii after it and whose y is as close; O(N log N +
    candidates).
    """
    centre = np.asarray(centre, dtype=np.float64)
    return sweep(
        np.ascontiguousarray(centre[:, 0]),
        np.ascontiguousarray(centre[:, 1]),
        np.ascontiguousarray(heading, dtype=np.float64),
        np.ascontiguousarray(half_length, dtype=np.float64),
        np.ascontiguousarray(half_width, dtype=np.float64),
    )


@numba.njit(cache=True)
def _overlap(ax, ay, ha, la, wa, bx, by, hb, lb, wb) -> bool:
    tx, ty = bx - ax, by - ay
    ca, sa, cb, sb = np.cos(ha), np.sin(ha), np.cos(hb), np.sin(hb)
    c = abs(ca * cb + sa * sb)
    s = abs(sa * cb - ca * sb)
    return (
        abs(tx * ca + ty * sa) < la + lb * c + wb * s
        and abs(ty * ca - tx * sa) < wa + lb * s + wb * c
        and abs(tx * cb + ty * sb) < lb + la * c + wa * s
        and abs(ty * cb - tx * sb) < wb + la * s + wa * c
    )


@numba.njit(cache=True)
def separation(ax, ay, ca, sa, la, wa, bx, by, cb, sb, lb, wb):
    """Separating-axis gap [m] between box a (centre (ax, ay), heading cosine/sine (ca, sa), half sizes la,
    wa) and box b: the largest of the four axes' gaps (`boxes_overlap`'s inequalities, left minus right).
    Positive: apart by at least that much along some axis (a lower bound of their distance); zero or less:
    they overlap (by at least its magnitude along every axis)."""
    tx, ty = bx - ax, by - ay
    c = abs(ca * cb + sa * sb)
    s = abs(sa * cb - ca * sb)
    return max(
        abs(tx * ca + ty * sa) - (la + lb * c + wb * s),
        abs(ty * ca - tx * sa) - (wa + lb * s + wb * c),
        abs(tx * cb + ty * sb) - (lb + la * c + wa * s),
        abs(ty * cb - tx * sb) - (wb + la * s + wa * c),
    )


@numba.njit(cache=True)
def _overlap_many(ax, ay, ha, la, wa, bx, by, hb, lb, wb):
    out = np.empty(len(ax), dtype=np.bool_)
    for k in range(len(ax)):
        out[k] = _overlap(ax[k], ay[k], ha[k], la[k], wa[k], bx[k], by[k], hb[k], lb[k], wb[k])
    return out


@numba.njit(cache=True)
def sweep(x, y, heading, half_length, half_width):
    """(K, 2) index pairs of overlapping boxes among the boxes with centres (x, y) [m], headings [rad] and
    half sizes [m] (contiguous float64 arrays; `overlapping_pairs`' sort and sweep), for compiled callers."""
    n = len(x)
    pairs = np.empty((0, 2), dtype=np.int64)
    if n < 2:
        return pairs
    radius = 0.0
    for i in range(n):
        radius = max(radius, 2.0 * np.hypot(half_length[i], half_width[i]))
    order = np.argsort(x)
    found = []
    for a in range(n):
        i = order[a]
        for b in range(a + 1, n):
            j = order[b]
            if x[j] - x[i] > radius:
                break
            if abs(y[j] - y[i]) <= radius and _overlap(
                x[i],
                y[i],
                heading[i],
                half_length[i],
                half_width[i],
                x[j],
                y[j],
                heading[j],
                half_length[j],
                half_width[j],
            ):
                found.append((i, j))
    pairs = np.empty((len(found), 2), dtype=np.int64)
    for k in range(len(found)):
        pairs[k, 0], pairs[k, 1] = found[k]
    return pairs
