"""Kinematic bicycle model of the AVs, batched over vehicles, and conversions to SUMO's conventions.

State per vehicle (rear-axle reference point, the model's natural one):
    x, y      rear-axle position [m]
    heading   yaw angle [rad], counter-clockwise from +x
    speed     [m/s], within [0, v_max]
Inputs: front-wheel steering angle delta [rad] and longitudinal acceleration a [m/s^2], held over a step.

    dx/dt = v cos(heading),  dy/dt = v sin(heading),  d(heading)/dt = v tan(delta) / wheelbase

With delta and a constant over a step the path is a circular arc (curvature tan(delta)/wheelbase) whose
length depends on the speed profile only, so the step is integrated exactly: no Euler error on a straight
line, a constant-radius turn or a braking manoeuvre. Speed saturates at 0 and v_max inside the step.

SUMO's reference point is the front bumper and its angle is in degrees, 0 = north (+y), clockwise.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

from .config import VehicleConfig


class BicycleStep(NamedTuple):
    """Result of one model step, (N,) arrays."""

    x: np.ndarray
    y: np.ndarray
    heading: np.ndarray
    speed: np.ndarray
    steer: np.ndarray
    """Applied steering angle after clipping [rad]."""
    accel: np.ndarray
    """Realised acceleration (speed change / dt, after saturation) [m/s^2]."""


def bicycle_step(x: np.ndarray, y: np.ndarray, heading: np.ndarray, speed: np.ndarray, steer: np.ndarray,
                 accel: np.ndarray, dt: float, vehicle: VehicleConfig) -> BicycleStep:
    """Advance the kinematic bicycle by `dt` [s] with inputs clipped to the vehicle's limits."""
    # np.minimum/np.maximum rather than np.clip: a tenth of the call overhead at these sizes.
    steer = np.minimum(np.maximum(steer, -vehicle.max_steer), vehicle.max_steer)
    accel = np.minimum(np.maximum(accel, -vehicle.max_decel), vehicle.max_accel)
    speed_end = np.minimum(np.maximum(speed + accel * dt, 0.0), vehicle.max_speed)
    # Time spent accelerating before the speed saturates, then distance: trapezoid + constant part.
    moving = accel != 0.0
    ramp = np.where(moving, (speed_end - speed) / np.where(moving, accel, 1.0), dt)
    ramp = np.minimum(np.maximum(ramp, 0.0), dt)
    distance = 0.5 * (speed + speed_end) * ramp + speed_end * (dt - ramp)
    turn = distance * np.tan(steer) / vehicle.wheelbase
    chord = distance * np.sinc(turn / (2 * np.pi))  # 2 sin(turn/2) / curvature, exact for any turn
    mid = heading + 0.5 * turn
    return BicycleStep(x + chord * np.cos(mid), y + chord * np.sin(mid), wrap_angle(heading + turn),
                       speed_end, steer, (speed_end - speed) / dt)


def wrap_angle(angle: np.ndarray) -> np.ndarray:
    """Angle(s) wrapped to [-pi, pi) [rad]."""
    return (np.asarray(angle) + np.pi) % (2 * np.pi) - np.pi


def to_sumo_angle(heading: np.ndarray) -> np.ndarray:
    """Heading [rad, CCW from +x] -> SUMO angle [deg, clockwise from north], in [0, 360)."""
    return (90.0 - np.degrees(heading)) % 360.0


def from_sumo_angle(angle_deg: np.ndarray) -> np.ndarray:
    """SUMO angle [deg, clockwise from north] -> heading [rad, CCW from +x], in [-pi, pi)."""
    return wrap_angle(np.radians(90.0 - np.asarray(angle_deg)))


def offset_along(x: np.ndarray, y: np.ndarray, heading: np.ndarray, distance: float) -> np.ndarray:
    """Points `distance` [m] ahead of (x, y) along `heading`, as an (N, 2) array."""
    out = np.empty((len(x), 2))
    out[:, 0] = x + distance * np.cos(heading)
    out[:, 1] = y + distance * np.sin(heading)
    return out
