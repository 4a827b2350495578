"""The learned HLL's fallbacks, worked by hand."""

from __future__ import annotations

import numpy as np

from mach3_sumo.policy.learned import with_fallbacks


def test_fallbacks_bring_the_target_speed_within_three_metres_per_second():
    u = np.array([[0.9, 1.0], [0.5, 0.2], [0.1, 0.6]])
    speed = np.array([0.0, 8.0, 6.0])  # max speed 10 m/s: reachable bands [0, 3], [5, 11], [3, 9] m/s
    alternatives = with_fallbacks(u, speed, 10.0)
    np.testing.assert_allclose(
        alternatives,
        [
            [[0.9, 1.0], [0.9, 0.3], [0.5, 0.3], [0.5, 0.0]],
            [[0.5, 0.2], [0.5, 0.5], [0.5, 0.5], [0.5, 0.8]],
            [[0.1, 0.6], [0.1, 0.6], [0.5, 0.6], [0.5, 0.6]],
        ],
    )
