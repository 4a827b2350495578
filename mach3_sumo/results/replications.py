"""How many replications a simulation study needs: the t-interval of a mean over replications, and the
stopping rule of FHWA's Traffic Analysis Toolbox Vol. III (Dowling, Skabardonis and Alexiadis 2004,
"Guidelines for applying traffic microsimulation modeling software", sec. 2.3.4): add replications until
the 95 % confidence interval of the measure is narrow enough against its mean, N = (2 t s / R)^2 with R
the interval's width, here asked for as a half-width within RELATIVE_HALF_WIDTH of the mean."""

from __future__ import annotations

import numpy as np
from scipy import stats

CONFIDENCE = 0.95
"""Confidence level of every interval [-]."""
RELATIVE_HALF_WIDTH = 0.10
"""The half-width of the interval the stopping rule asks for, as a share of the mean [-]."""
MIN_REPLICATIONS, MAX_REPLICATIONS = 10, 25
"""`--episodes auto` runs at least and at most this many replications (seeds)."""


def half_width(values, confidence: float = CONFIDENCE) -> float:
    """Half-width of the t-interval of the mean of `values` (one per replication), t_{(1+c)/2, n-1} s /
    sqrt(n) with s the sample standard deviation; NaN with fewer than two values."""
    values = np.asarray(values, dtype=float)
    n = len(values)
    if n < 2:
        return float("nan")
    return float(stats.t.ppf((1.0 + confidence) / 2.0, n - 1) * values.std(ddof=1) / np.sqrt(n))


def precise_enough(values, relative: float = RELATIVE_HALF_WIDTH) -> bool:
    """The stopping rule: at least MIN_REPLICATIONS values and the interval's half-width within `relative`
    of the mean's magnitude (a mean of zero is precise once every value is zero)."""
    values = np.asarray(values, dtype=float)
    if len(values) < MIN_REPLICATIONS:
        return False
    return half_width(values) <= relative * abs(float(values.mean()))
