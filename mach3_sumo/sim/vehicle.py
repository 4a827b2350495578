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

import numba
import numpy as np

from ..config import VehicleConfig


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


def bicycle_step(
    x: np.ndarray,
    y: np.ndarray,
    heading: np.ndarray,
    speed: np.ndarray,
    steer: np.ndarray,
    accel: np.ndarray,
    dt: float,
    vehicle: VehicleConfig,
) -> BicycleStep:
    """Advance the kinematic bicycle by `dt` [s] with inputs clipped to the vehicle's limits."""
    arrays = [np.ascontiguousarray(a, dtype=np.float64) for a in (x, y, heading, speed, steer, accel)]
    return BicycleStep(
        *_bicycle(
            *arrays, dt, vehicle.wheelbase, vehicle.max_speed, vehicle.max_accel, vehicle.max_decel, vehicle.max_steer
        )
    )


@numba.njit(cache=True)
def advance(x, y, heading, speed, steer, accel, dt, wheelbase, max_speed):
    """One exact step of one vehicle, inputs already within limits: new x, y, heading (not wrapped),
    speed. Accelerating for (v_end - v) / a, then at v_end for the rest of the step, it covers
    distance = v_end dt - (v_end - v)^2 / (2 a) (v dt when a = 0) along an arc of curvature
    tan(steer) / wheelbase, whose chord is 2 sin(turn / 2) / curvature."""
    v_end = min(max(speed + accel * dt, 0.0), max_speed)
    change = v_end - speed
    distance = v_end * dt - (change * change / (2.0 * accel) if accel != 0.0 else 0.0)
    turn = distance * np.tan(steer) / wheelbase
    half = 0.5 * turn
    chord = distance * (np.sin(half) / half if half != 0.0 else 1.0)
    return x + chord * np.cos(heading + half), y + chord * np.sin(heading + half), heading + turn, v_end


@numba.njit(cache=True)
def _bicycle(x, y, heading, speed, steer, accel, dt, wheelbase, max_speed, max_accel, max_decel, max_steer):
    n = len(x)
    out = np.empty((6, n))
    for i in range(n):
        delta = min(max(steer[i], -max_steer), max_steer)
        a = min(max(accel[i], -max_decel), max_accel)
        nx, ny, nh, nv = advance(x[i], y[i], heading[i], speed[i], delta, a, dt, wheelbase, max_speed)
        out[0, i], out[1, i] = nx, ny
        out[2, i] = (nh + np.pi) % (2.0 * np.pi) - np.pi
        out[3, i] = nv
        out[4, i] = delta
        out[5, i] = (nv - speed[i]) / dt
    return out[0], out[1], out[2], out[3], out[4], out[5]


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
