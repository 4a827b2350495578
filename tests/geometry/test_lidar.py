"""LiDAR rays against boxes: distances worked by hand."""

from __future__ import annotations

import numpy as np

from mach3_sumo.geometry.lidar import lidar_scan


def test_box_straight_ahead_and_to_the_left():
    # ego at the origin heading +x; a 4.5 x 1.85 box centred 12 m ahead, another 8 m to the left, turned 90 deg
    distances = lidar_scan(
        np.zeros((1, 2)),
        np.zeros(1),
        np.array([-1]),
        np.array([[12.0, 0.0], [0.0, 8.0]]),
        np.array([0.0, np.pi / 2]),
        np.array([2.25, 2.25]),
        np.array([0.925, 0.925]),
        n_rays=72,
        max_range=50.0,
    )[0]
    assert distances[0] == np.float64(12.0 - 2.25)  # rear face of the box ahead
    assert abs(distances[18] - (8.0 - 2.25)) < 1e-9  # ray 18 = 90 deg: the turned box's near end
    assert distances[36] == 50.0  # behind: nothing
    # ray 1 (5 deg) still hits the box ahead: tan(5 deg) * 9.75 = 0.85 m < 0.925 m
    assert abs(distances[1] - 9.75 / np.cos(np.radians(5))) < 1e-9
    assert distances[2] == 50.0  # 10 deg passes beside it


def test_own_box_is_skipped_and_far_boxes_are_ignored():
    centres = np.array([[0.0, 0.0], [60.0, 0.0]])
    d = lidar_scan(centres[:1], np.zeros(1), np.array([0]), centres, np.zeros(2), np.full(2, 2.25), np.full(2, 0.925))
    assert np.all(d == 50.0)
