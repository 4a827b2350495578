"""Paired differences on the same seeds, worked by hand: one run against another, and a policy of several
training runs (the mean over its runs per seed) against a reference."""

from __future__ import annotations

import pandas as pd
import pytest

from mach3_sumo.results.paired import paired_difference, per_seed


def write_run(folder, seeds, sr):
    folder.mkdir(parents=True)
    pd.DataFrame({"seed": seeds, "SR": sr, "CR": 0.0}).to_csv(folder / "episodes.csv", index=False)
    return folder


def test_paired_differences_worked_by_hand(tmp_path):
    """SR of A 90, 80, 70 and of B 80, 80, 80 on seeds 1-3 (B also ran seed 4): differences 10, 0, -10, mean
    0, sd 10, t(0.975, 2) = 4.303, half width 4.303 x 10 / sqrt(3) = 24.84."""
    a = write_run(tmp_path / "a", [1, 2, 3], [90.0, 80.0, 70.0])
    b = write_run(tmp_path / "b", [4, 3, 2, 1], [50.0, 80.0, 80.0, 80.0])
    table = paired_difference(per_seed([a]), per_seed([b])).set_index("kpi")
    assert table.loc["SR", "seeds"] == 3 and table.loc["SR", "mean"] == pytest.approx(0.0)
    assert table.loc["SR", "half_width"] == pytest.approx(24.84, abs=0.01)
    assert table.loc["CR", "mean"] == 0.0 and "EFF" not in table.index  # only the KPIs both hold


def test_several_runs_count_their_mean_per_seed(tmp_path):
    """Two runs of A, SR 90, 80, 70 and 80, 80, 60 on seeds 1-3: per seed 85, 80, 65; against B's 80, 80, 80
    the differences 5, 0, -15: mean -3.33, sd sqrt((8.33^2 + 3.33^2 + 11.67^2) / 2) = 10.41, half width
    4.303 x 10.41 / sqrt(3) = 25.86."""
    runs = [
        write_run(tmp_path / f"a{k}", [1, 2, 3], sr) for k, sr in enumerate(([90.0, 80.0, 70.0], [80.0, 80.0, 60.0]))
    ]
    b = write_run(tmp_path / "b", [1, 2, 3], [80.0, 80.0, 80.0])
    assert per_seed(runs)["SR"].tolist() == [85.0, 80.0, 65.0]
    row = paired_difference(per_seed(runs), per_seed([b])).set_index("kpi").loc["SR"]
    assert row["mean"] == pytest.approx(-10.0 / 3.0) and row["half_width"] == pytest.approx(25.86, abs=0.01)


def test_one_seed_has_no_interval(tmp_path):
    a, b = write_run(tmp_path / "a", [1], [90.0]), write_run(tmp_path / "b", [1], [80.0])
    row = paired_difference(per_seed([a]), per_seed([b])).set_index("kpi").loc["SR"]
    assert row["mean"] == 10.0 and pd.isna(row["half_width"])
