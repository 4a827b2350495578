"""Frenet conversion: closed forms on a straight line and a circle, round trips, windowed search."""

from __future__ import annotations

import numpy as np
import pytest

from mach3_sumo.geometry.frenet import PathSet


def circle(radius: float, points: int) -> np.ndarray:
    angle = np.linspace(0.0, np.pi, points)
    return np.column_stack([radius * np.cos(angle), radius * np.sin(angle)])


def test_straight_line_closed_form():
    paths = PathSet([np.array([[0.0, 0.0], [100.0, 0.0]])])
    frenet = paths.to_frenet(np.zeros(3, int), np.array([[10.0, 2.0], [50.0, -1.5], [99.0, 0.0]]))
    np.testing.assert_allclose(frenet.s, [10.0, 50.0, 99.0])
    np.testing.assert_allclose(frenet.d, [2.0, -1.5, 0.0])  # left of the direction of travel is positive


def test_extrapolates_before_the_start_and_past_the_end():
    paths = PathSet([np.array([[0.0, 0.0], [10.0, 0.0], [10.0, 10.0]])])
    frenet = paths.to_frenet(np.zeros(2, int), np.array([[-3.0, 1.0], [10.0, 14.0]]))
    np.testing.assert_allclose(frenet.s, [-3.0, 24.0])
    np.testing.assert_allclose(frenet.d, [1.0, 0.0])


def test_round_trip_on_a_polyline_circle():
    """On segment j, p = a_j + (s - s_j) u_j + d n_j exactly; near a vertex on the inner side the point
    may be closer to the next segment, which shifts (s, d) by at most |d| * (turn per vertex)."""
    radius, n = 30.0, 181
    paths = PathSet([circle(radius, n), circle(radius + 10.0, 50)])
    rng = np.random.default_rng(0)
    s = rng.uniform(1.0, paths.length[0] - 1.0, 500)
    d = rng.uniform(-2.0, 2.0, 500)
    xy, heading = paths.to_cartesian(np.zeros(500, int), s, d)
    back = paths.to_frenet(np.zeros(500, int), xy)
    bound = 2.0 * (np.pi / (n - 1)) + 1e-9
    assert np.max(np.abs(back.s - s)) <= bound
    assert np.max(np.abs(back.d - d)) <= bound
    # Points on the centreline lie on the circle, headings are tangent (counter-clockwise).
    on_line, tangent = paths.to_cartesian(np.zeros(500, int), s, np.zeros(500))
    chord_sag = radius * (1 - np.cos(np.pi / (n - 1) / 2))
    assert np.all(np.abs(np.hypot(on_line[:, 0], on_line[:, 1]) - radius) <= chord_sag + 1e-9)
    angle = np.arctan2(on_line[:, 1], on_line[:, 0])
    np.testing.assert_allclose(np.cos(tangent - (angle + np.pi / 2)), 1.0, atol=1e-3)


def test_windowed_search_matches_the_full_search():
    paths = PathSet([circle(30.0, 181), np.array([[0.0, 0.0], [50.0, 0.0], [80.0, 30.0]])])
    rng = np.random.default_rng(1)
    route = rng.integers(0, 2, 200)
    s = rng.uniform(0.0, 90.0, 200)
    xy, _ = paths.to_cartesian(route, s, rng.uniform(-1.5, 1.5, 200))
    full = paths.to_frenet(route, xy)
    # a hint one step behind (0.83 m at v_max)
    hint = paths.segment_at(route, s - 0.83)
    windowed = paths.to_frenet(route, xy, hint)
    np.testing.assert_allclose(windowed.s, full.s)
    np.testing.assert_allclose(windowed.d, full.d)


def test_paths_of_different_lengths_are_padded_consistently():
    short = np.array([[0.0, 0.0], [5.0, 0.0]])
    paths = PathSet([short, circle(10.0, 40)])
    assert paths.length[0] == pytest.approx(5.0)
    np.testing.assert_allclose(paths.polyline(0), short)
    frenet = paths.to_frenet(np.array([0, 0]), np.array([[2.0, 1.0], [7.0, 0.0]]), np.array([0, 0]))
    np.testing.assert_allclose(frenet.s, [2.0, 7.0])


def test_rejects_degenerate_paths():
    with pytest.raises(ValueError):
        PathSet([np.array([[1.0, 1.0], [1.0, 1.0]])])


def test_smoothing_keeps_a_polyline_circle_and_recovers_its_curvature():
    from mach3_sumo.geometry.frenet import smooth_polyline

    radius = 12.0
    points, curvature = smooth_polyline(circle(radius, 25))  # 24 chords of 7.5 deg
    assert np.all(np.abs(np.hypot(points[:, 0], points[:, 1]) - radius) < 0.08)
    inner = slice(len(curvature) // 10, -len(curvature) // 10)  # away from the free ends
    np.testing.assert_allclose(curvature[inner], 1 / radius, rtol=0.05)
    paths = PathSet([points], [curvature])
    assert paths.curvature_at(np.array([0]), np.array([paths.length[0] / 2]))[0] == pytest.approx(1 / radius, rel=0.05)


def test_segment_at_finds_the_segment_holding_s():
    paths = PathSet([np.array([[0.0, 0.0], [1.0, 0.0], [3.0, 0.0], [6.0, 0.0]])])
    np.testing.assert_array_equal(
        paths.segment_at(np.zeros(6, int), np.array([-1.0, 0.0, 0.99, 1.0, 2.9, 9.0])), [0, 0, 0, 1, 1, 2]
    )
