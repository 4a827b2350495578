"""Kinematic bicycle: closed forms and SUMO conventions."""

from __future__ import annotations

import numpy as np
import pytest

from mach3_sumo.config import VehicleConfig
from mach3_sumo.sim.vehicle import bicycle_step, from_sumo_angle, offset_along, to_sumo_angle

CAR = VehicleConfig()
DT = 0.1


def run(steps, x=0.0, y=0.0, heading=0.0, speed=0.0, steer=0.0, accel=0.0):
    state = [np.array([v], float) for v in (x, y, heading, speed)]
    for _ in range(steps):
        out = bicycle_step(*state, np.array([steer]), np.array([accel]), DT, CAR)
        state = [out.x, out.y, out.heading, out.speed]
    return out


def test_straight_line_at_constant_speed():
    out = run(50, heading=np.pi / 6, speed=8.0)
    np.testing.assert_allclose([out.x[0], out.y[0]], [40.0 * np.cos(np.pi / 6), 40.0 * np.sin(np.pi / 6)])
    assert out.speed[0] == 8.0


def test_constant_steering_follows_a_circle_of_radius_wheelbase_over_tan_delta():
    steer = np.radians(20.0)
    radius = CAR.wheelbase / np.tan(steer)  # 6.87 m
    out = run(37, speed=5.0, steer=steer)
    travelled = 37 * DT * 5.0
    # Centre of the turn is at (0, R) for a car starting at the origin heading +x, turning left.
    assert np.hypot(out.x[0], out.y[0] - radius) == pytest.approx(radius, abs=1e-9)
    assert out.heading[0] == pytest.approx(travelled / radius - 2 * np.pi * (travelled / radius > np.pi))


def test_braking_from_v_max_stops_after_v_squared_over_2b():
    out = run(20, speed=CAR.max_speed, accel=-CAR.max_decel)
    assert out.speed[0] == 0.0
    assert out.x[0] == pytest.approx(CAR.max_speed**2 / (2 * CAR.max_decel), abs=1e-12)  # 3.4445 m


def test_acceleration_saturates_at_v_max():
    out = run(40, speed=0.0, accel=100.0)  # asked for far more than the limit
    assert out.speed[0] == pytest.approx(CAR.max_speed)
    # 0 -> 8.3 m/s at 3.06 m/s^2 takes 2.712 s and covers 11.257 m, then 1.288 s at 8.3 m/s.
    ramp = CAR.max_speed / CAR.max_accel
    assert out.x[0] == pytest.approx(0.5 * CAR.max_accel * ramp**2 + CAR.max_speed * (4.0 - ramp))


def test_inputs_are_clipped_to_the_limits():
    out = run(1, speed=5.0, steer=np.radians(80.0), accel=-50.0)
    assert out.steer[0] == pytest.approx(np.radians(40.0))
    assert out.accel[0] == pytest.approx(-10.0)


def test_sumo_angle_conventions():
    headings = np.array([0.0, np.pi / 2, np.pi, -np.pi / 2])  # east, north, west, south
    np.testing.assert_allclose(to_sumo_angle(headings), [90.0, 0.0, 270.0, 180.0])
    np.testing.assert_allclose(
        from_sumo_angle(to_sumo_angle(headings + 0.3)), np.array(headings) + 0.3 - 2 * np.pi * (headings + 0.3 >= np.pi)
    )


def test_front_bumper_is_length_minus_rear_overhang_ahead_of_the_rear_axle():
    assert CAR.rear_to_front == pytest.approx(3.5)
    assert CAR.rear_to_centre == pytest.approx(1.25)
    front = offset_along(np.array([1.0]), np.array([2.0]), np.array([np.pi / 2]), CAR.rear_to_front)
    np.testing.assert_allclose(front, [[1.0, 5.5]])
