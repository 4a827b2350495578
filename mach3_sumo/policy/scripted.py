"""Policies that need no learning: SUMO's own driver models, and a path tracker at v_max.

A policy maps the co-simulation's slot arrays to per-slot steering [rad] and acceleration [m/s^2].
"""

from __future__ import annotations

import numpy as np

from ..cosim import CoSimulation


class SumoPolicy:
    """AVs driven by SUMO's car-following (Krauss) and lane-change (LC2013) models: the human-driver
    reference traffic engineers know. The co-simulation only observes and checks them."""

    name = "sumo"
    sumo_driven = True

    def act(self, sim: CoSimulation) -> tuple[None, None]:
        return None, None


class TrackPolicy:
    """Our vehicle model along the reference path at v_max, steered by pure pursuit; it ignores every
    other vehicle, so it collides at conflict points (by design: it exercises the co-simulation end to
    end before a planner exists).

    Pure pursuit: the rear axle aims at the path point `lookahead` ahead of its projection,
    delta = atan(2 L sin(alpha) / l), alpha the bearing of that point, l its distance.
    """

    name = "track"
    sumo_driven = False

    def __init__(self, min_lookahead: float = 4.0, lookahead_time: float = 0.6):
        self.min_lookahead = min_lookahead
        """Shortest look-ahead distance [m]."""
        self.lookahead_time = lookahead_time
        """Look-ahead distance per unit speed [s]."""

    def act(self, sim: CoSimulation) -> tuple[np.ndarray, np.ndarray]:
        lookahead = np.maximum(self.min_lookahead, self.lookahead_time * sim.speed)
        target, _ = sim.network.paths.to_cartesian(sim.route, sim.s + lookahead, np.zeros_like(sim.s))
        dx, dy = target[:, 0] - sim.x, target[:, 1] - sim.y
        bearing = np.arctan2(dy, dx) - sim.heading
        distance = np.maximum(np.hypot(dx, dy), 1e-6)
        steer = np.arctan2(2.0 * sim.vehicle.wheelbase * np.sin(bearing), distance)
        accel = np.full_like(sim.speed, sim.vehicle.max_accel)
        return steer, accel


POLICIES = {"sumo": SumoPolicy, "track": TrackPolicy}
"""Policy name -> class, for the CLI."""
