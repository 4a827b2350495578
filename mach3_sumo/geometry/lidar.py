"""A 2-D LiDAR: rays from each ego box centre against every other vehicle's oriented box, batched.

Ray k of ego i leaves the centre of i at angle heading_i + 2 pi k / n_rays (counter-clockwise, ray 0
straight ahead) and returns the distance to the first box it enters, or `max_range` [m] when it hits
nothing. Boxes whose centres are farther than max_range + their circumscribed radius are skipped; the
ray-box test is the slab method in the box's frame. Compiled with numba.
"""

from __future__ import annotations

import numba
import numpy as np


def lidar_scan(
    ego_centre: np.ndarray,
    ego_heading: np.ndarray,
    ego_index: np.ndarray,
    centre: np.ndarray,
    heading: np.ndarray,
    half_length: np.ndarray,
    half_width: np.ndarray,
    n_rays: int = 72,
    max_range: float = 50.0,
) -> np.ndarray:
    """(M, n_rays) hit distances [m] for M egos among K boxes; `ego_index` (M,) is each ego's own row in
    the boxes (skipped), -1 if it has none."""
    return _scan(
        np.ascontiguousarray(ego_centre, dtype=np.float64),
        np.ascontiguousarray(ego_heading, dtype=np.float64),
        np.ascontiguousarray(ego_index, dtype=np.int64),
        np.ascontiguousarray(centre, dtype=np.float64),
        np.ascontiguousarray(heading, dtype=np.float64),
        np.ascontiguousarray(half_length, dtype=np.float64),
        np.ascontiguousarray(half_width, dtype=np.float64),
        n_rays,
        max_range,
    )


@numba.njit(cache=True)
def _scan(ego_centre, ego_heading, ego_index, centre, heading, half_length, half_width, n_rays, max_range):
    m = ego_centre.shape[0]
    out = np.full((m, n_rays), max_range)
    for i in range(m):
        ex, ey = ego_centre[i, 0], ego_centre[i, 1]
        for j in range(centre.shape[0]):
            if j == ego_index[i]:
                continue
            ox, oy = centre[j, 0] - ex, centre[j, 1] - ey
            radius = np.hypot(half_length[j], half_width[j])
            if np.hypot(ox, oy) > max_range + radius:
                continue
            c, s = np.cos(heading[j]), np.sin(heading[j])
            # ray origin in the box frame
            px = -(ox * c + oy * s)
            py = -(-ox * s + oy * c)
            for k in range(n_rays):
                angle = ego_heading[i] + 2.0 * np.pi * k / n_rays
                dx, dy = np.cos(angle), np.sin(angle)
                ux = dx * c + dy * s
                uy = -dx * s + dy * c
                t_near, t_far = 0.0, out[i, k]
                hit = True
                for origin, direction, half in ((px, ux, half_length[j]), (py, uy, half_width[j])):
                    if abs(direction) < 1e-12:
                        if abs(origin) > half:
                            hit = False
                            break
                    else:
                        t1 = (-half - origin) / direction
                        t2 = (half - origin) / direction
                        if t1 > t2:
                            t1, t2 = t2, t1
                        t_near = max(t_near, t1)
                        t_far = min(t_far, t2)
                        if t_near > t_far:
                            hit = False
                            break
                if hit and t_near < out[i, k]:
                    out[i, k] = t_near
    return out
