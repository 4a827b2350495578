"""The t-interval over replications and FHWA's stopping rule, worked by hand."""

from __future__ import annotations

import math

import pytest

from mach3_sumo.results.replications import half_width, precise_enough


def test_half_width_of_a_sample_by_hand():
    """mean 11, squared deviations 14, s^2 = 14 / 9, t(0.975, 9) = 2.2622: 2.2622 * 1.2472 / sqrt(10)."""
    values = [10, 12, 11, 13, 9, 10, 12, 11, 10, 12]
    assert half_width(values) == pytest.approx(2.2622 * math.sqrt(14 / 9) / math.sqrt(10), rel=1e-4)
    assert half_width(values) == pytest.approx(0.8922, abs=1e-4)
    assert math.isnan(half_width([3.0]))


def test_the_stopping_rule_asks_for_ten_replications_and_a_half_width_within_ten_percent():
    tight = [10, 12, 11, 13, 9, 10, 12, 11, 10, 12]  # half-width 0.89 <= 1.1
    assert precise_enough(tight) and not precise_enough(tight[:9])  # nine are too few however tight
    noisy = [5, 15, 10, 20, 0, 10, 12, 8, 10, 10]  # mean 10, s^2 = 258 / 9: half-width 3.83 > 1.0
    assert half_width(noisy) == pytest.approx(2.2622 * math.sqrt(258 / 9) / math.sqrt(10), rel=1e-4)
    assert not precise_enough(noisy)
    assert precise_enough([0.0] * 10)  # no delay at all: nothing to narrow
