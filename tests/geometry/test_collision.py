"""Oriented-box overlap: touching, rotated, separated; batched pairs against a brute force."""

from __future__ import annotations

import numpy as np
import pytest
import shapely

from mach3_sumo.geometry.collision import (
    box_corners,
    boxes_overlap,
    overlapping_pairs,
    separation,
    strikes,
    struck_from_behind,
)

L, W = 2.25, 0.925  # half length, half width of an AV [m]


def overlap(ca, ha, cb, hb) -> bool:
    return bool(
        boxes_overlap(np.array([ca], float), np.array([ha]), L, W, np.array([cb], float), np.array([hb]), L, W)[0]
    )


def test_nose_to_tail_touching_is_not_a_collision_but_any_overlap_is():
    assert not overlap((0, 0), 0.0, (4.5, 0), 0.0)  # exactly touching
    assert overlap((0, 0), 0.0, (4.49, 0), 0.0)
    assert not overlap((0, 0), 0.0, (4.51, 0), 0.0)


def test_side_by_side_in_adjacent_lanes_do_not_collide():
    assert not overlap((0, 0), 0.0, (0, 3.5), 0.0)  # lane centres 3.5 m apart: 1.65 m gap
    assert overlap((0, 0), 0.0, (0, 1.8), 0.0)


def test_rotated_corner_cases():
    # B turned 90 deg in front of A: A's front at x = 2.25, B's side face at x = cx - 0.925.
    assert not overlap((0, 0), 0.0, (2.25 + 0.925 + 0.01, 0), np.pi / 2)
    assert overlap((0, 0), 0.0, (2.25 + 0.925 - 0.01, 0), np.pi / 2)
    # B turned 45 deg with its rear-left corner, at c + (-(L + W), W - L) / sqrt(2), on A's axis.
    reach, lift = (L + W) / np.sqrt(2), (L - W) / np.sqrt(2)
    assert not overlap((0, 0), 0.0, (2.25 + reach + 0.01, lift), np.pi / 4)
    assert overlap((0, 0), 0.0, (2.25 + reach - 0.01, lift), np.pi / 4)


def test_diagonal_near_miss_that_bounding_circles_would_call_a_hit():
    # Circumscribed circles (radius 2.43 m) of these boxes overlap, the boxes do not.
    assert not overlap((0, 0), 0.0, (4.0, 2.0), 0.0)


def test_agrees_with_shapely_on_random_boxes():
    rng = np.random.default_rng(0)
    n = 3000
    ca, cb = rng.uniform(-4, 4, (n, 2)), rng.uniform(-4, 4, (n, 2))
    ha, hb = rng.uniform(-np.pi, np.pi, n), rng.uniform(-np.pi, np.pi, n)
    ours = boxes_overlap(ca, ha, L, W, cb, hb, L, W)
    polys_a = shapely.polygons(box_corners(ca, ha, L, W))
    polys_b = shapely.polygons(box_corners(cb, hb, L, W))
    reference = shapely.area(shapely.intersection(polys_a, polys_b)) > 1e-12
    assert np.mean(ours == reference) == 1.0


@pytest.mark.parametrize("count", [0, 1, 2, 30, 300])
def test_pairs_match_a_brute_force_over_all_pairs(count):
    rng = np.random.default_rng(count)
    centre = rng.uniform(-30, 30, (count, 2))
    heading = rng.uniform(-np.pi, np.pi, count)
    half_length = rng.uniform(1.5, 3.0, count)
    half_width = rng.uniform(0.8, 1.2, count)
    found = {tuple(sorted(p)) for p in overlapping_pairs(centre, heading, half_length, half_width).tolist()}
    i, j = np.triu_indices(count, 1)
    hit = boxes_overlap(
        centre[i], heading[i], half_length[i], half_width[i], centre[j], heading[j], half_length[j], half_width[j]
    )
    assert found == {(a, b) for a, b in zip(i[hit].tolist(), j[hit].tolist(), strict=True)}
    if count == 300:
        assert len(found) > 10  # the test exercises real overlaps


def test_struck_from_behind_only_by_a_car_behind_going_the_same_way():
    def hit(cb, hb, ha=0.0):
        return bool(
            struck_from_behind(np.array([[0.0, 0.0]]), np.array([ha]), np.array([cb], float), np.array([hb]))[0]
        )

    assert hit((-4.4, 0.0), 0.0)  # nose into the tail, same lane
    assert hit((-4.0, 1.0), np.radians(30))  # from behind, a little askew
    assert not hit((4.4, 0.0), 0.0)  # the AV ran into the car ahead
    assert not hit((-4.0, 1.0), np.radians(60))  # crossing traffic, not a rear-end
    assert not hit((-4.4, 0.0), np.pi)  # head-on
    assert not hit((-2.0, 1.9), 0.0)  # a side-swipe from the next lane: 1.9 m to the side
    # headings wrap: an AV heading -179 deg struck by a car heading +179 deg from behind (its +x side)
    assert hit((4.4, 0.0), np.radians(179), ha=np.radians(-179))


def test_separation_is_the_gap_along_the_separating_axis_worked_by_hand():
    """Boxes of half length 2, half width 1. Side by side along x, 10 m apart: 10 - (2 + 2) = 6 m. One turned
    90 degrees 5 m to the side: it spans y in [3, 7] against [-1, 1], so 2 m. Nose in tail, 3 m apart:
    overlapping by 1 m."""
    axis_aligned = (0.0, 0.0, 1.0, 0.0, 2.0, 1.0)
    assert separation(*axis_aligned, 10.0, 0.0, 1.0, 0.0, 2.0, 1.0) == pytest.approx(6.0)
    assert separation(*axis_aligned, 0.0, 5.0, 0.0, 1.0, 2.0, 1.0) == pytest.approx(2.0)
    assert separation(*axis_aligned, 3.0, 0.0, 1.0, 0.0, 2.0, 1.0) == pytest.approx(-1.0)


def test_separation_is_negative_exactly_where_boxes_overlap():
    rng = np.random.default_rng(3)
    a, b = rng.uniform(-4, 4, (500, 2)), rng.uniform(-4, 4, (500, 2))
    ha, hb = rng.uniform(-np.pi, np.pi, 500), rng.uniform(-np.pi, np.pi, 500)
    overlap = boxes_overlap(a, ha, 2.25, 0.925, b, hb, 2.25, 0.925)
    gaps = np.array(
        [
            separation(
                *a[k], np.cos(ha[k]), np.sin(ha[k]), 2.25, 0.925, *b[k], np.cos(hb[k]), np.sin(hb[k]), 2.25, 0.925
            )
            for k in range(500)
        ]
    )
    assert overlap.any() and not overlap.all()
    np.testing.assert_array_equal(gaps < 0.0, overlap)


def test_the_striking_vehicle_worked_by_hand():
    """a at the origin heading east. b at (3, 1) or (1, 1.5), 18.4 and 56.3 deg off a's heading: a struck,
    whatever b did. b at (1, 2) (63.4 deg) heading north, away: a points at it more (cos 0.447) than it at
    a (-0.894): a struck. b at (0, 3) heading south, at a: a (cos 0) did not, b (cos 1) did. b at (-3, 0)
    heading east: b ran into a from behind."""
    others = np.array([[3.0, 1.0], [1.0, 1.5], [1.0, 2.0], [0.0, 3.0], [-3.0, 0.0]])
    headings = np.array([np.pi, np.pi, np.pi / 2, -np.pi / 2, 0.0])
    hit = strikes(np.zeros((5, 2)), np.zeros(5), others, headings)
    np.testing.assert_array_equal(hit, [True, True, True, False, False])
    back = strikes(others, headings, np.zeros((5, 2)), np.zeros(5))
    np.testing.assert_array_equal(back, [True, True, False, True, True])  # head-ons: both
