"""`mach3-sumo sweep` (the paper's Fig. 2) over tiny agent counts: a run per policy and count, the table
and the plot; agent specifications worked by hand."""

from __future__ import annotations

import subprocess
import sys

import pandas as pd
import pytest

from mach3_sumo.config import ConfigError
from mach3_sumo.runs.sweep import parse_agents


def test_agent_counts_from_a_range_or_a_list():
    assert parse_agents("6:36:6") == [6, 12, 18, 24, 30, 36]  # both ends included, as the paper's axis
    assert parse_agents("8:48:8")[-1] == 48
    assert parse_agents("4,2,9") == [4, 2, 9]
    for bad in ("6-36", "0:4:2", "6:3:1", "2,2", "x"):
        with pytest.raises(ConfigError, match="--agents"):
            parse_agents(bad)


def test_a_sweep_writes_a_run_per_policy_and_count_a_table_and_a_plot(tmp_path):
    result = subprocess.run(
        [sys.executable, "-m", "mach3_sumo.cli", "sweep", "--net", "intersection", "--agents", "2:4:2",
         "--policy", "track", "yield", "--episodes", "1", "--horizon", "150", "--quiet", "--out", str(tmp_path)],
        capture_output=True, text=True,
    )  # fmt: skip
    assert result.returncode == 0, result.stderr
    table = pd.read_csv(tmp_path / "sweep.csv")
    assert list(zip(table["policy"], table["agents"], strict=True)) == [
        ("track", 2), ("track", 4), ("yield", 2), ("yield", 4),
    ]  # fmt: skip
    for row in table.itertuples(index=False):
        episodes = pd.read_csv(tmp_path / row.policy / f"agents-{row.agents}" / "episodes.csv")
        assert (episodes["agents"] == row.agents).all()
        assert episodes["SR"].mean() == pytest.approx(getattr(row, "_3"))  # "SR avg"
    assert (tmp_path / "sweep.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    again = subprocess.run(
        [sys.executable, "-m", "mach3_sumo.cli", "sweep", "--net", "intersection", "--agents", "2:4:2",
         "--policy", "track", "yield", "--episodes", "2", "--horizon", "150", "--quiet", "--out", str(tmp_path),
         "--resume"],
        capture_output=True, text=True,
    )  # fmt: skip
    assert again.returncode == 0, again.stderr  # one more episode per run, the first kept
    longer = pd.read_csv(tmp_path / "track" / "agents-2" / "episodes.csv")
    assert list(longer["episode"]) == [0, 1]


def test_a_bad_agent_range_is_one_line(tmp_path):
    result = subprocess.run(
        [sys.executable, "-m", "mach3_sumo.cli", "sweep", "--agents", "9:3:1", "--out", str(tmp_path)],
        capture_output=True, text=True,
    )  # fmt: skip
    assert result.returncode == 2 and result.stderr.count("\n") == 1 and "--agents 9:3:1" in result.stderr
