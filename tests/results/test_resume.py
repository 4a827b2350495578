"""--resume of a damaged folder: the episodes whose rows are whole and agree are kept, the others run again,
and the tables come out as those of an uninterrupted run; what cannot be read is one line."""

from __future__ import annotations

import hashlib
import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from mach3_sumo.results.kpi import VEHICLE_COLUMNS, episode_kpis
from mach3_sumo.results.resume import finished_tables

RUN = ("evaluate", "--net", "intersection", "--policy", "track", "--agents", "6", "--horizon", "100", "--quiet")
TABLES = ("vehicles.csv", "episodes.csv", "summary.csv")


def cli(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "mach3_sumo.cli", *args], capture_output=True, text=True)


@pytest.fixture(scope="module")
def whole(tmp_path_factory) -> Path:
    """An uninterrupted run of three episodes."""
    out = tmp_path_factory.mktemp("whole")
    assert cli(*RUN, "--episodes", "3", "--out", str(out)).returncode == 0
    return out


@pytest.fixture(scope="module")
def two(tmp_path_factory) -> Path:
    """The same run's first two episodes, to copy and damage."""
    out = tmp_path_factory.mktemp("two")
    assert cli(*RUN, "--episodes", "2", "--out", str(out)).returncode == 0
    return out


def copy_of(folder: Path, to: Path) -> Path:
    to.mkdir()
    for name in (*TABLES, "run.json"):
        (to / name).write_bytes((folder / name).read_bytes())
    return to


def cut(path: Path, size: int) -> None:
    path.write_bytes(path.read_bytes()[:size])


def first_vehicle_of_episode_1_times_out(out: Path) -> None:
    """An edit the row counts cannot see: one AV of episode 1 changes its outcome."""
    path = out / "vehicles.csv"
    frame = pd.read_csv(path, keep_default_na=False, na_values=[""])
    frame.loc[frame.index[frame["episode"] == 1][0], "outcome"] = "timeout"
    path.write_text(frame.to_csv(index=False))


@pytest.mark.parametrize(
    "damage, kept",
    [
        (lambda out: cut(out / "vehicles.csv", 300), 0),  # the case: a padded row of episode 0
        (first_vehicle_of_episode_1_times_out, 1),
        (lambda out: (out / "episodes.csv").unlink(), 0),
        (lambda out: cut(out / "episodes.csv", len((out / "episodes.csv").read_text().splitlines()[0]) + 5), 0),
    ],
    ids=["vehicles cut", "an outcome edited", "episodes gone", "episodes cut"],
)
def test_a_damaged_folder_keeps_what_agrees_and_resumes_to_the_uninterrupted_tables(tmp_path, whole, two, damage, kept):
    out = copy_of(two, tmp_path / "run")
    damage(out)
    vehicles, episodes = finished_tables(out, json.loads((out / "run.json").read_text()))
    assert list(episodes.get("episode", [])) == list(range(kept))
    assert set(vehicles["episode"]) == set(range(kept))
    resumed = cli(*RUN, "--episodes", "3", "--out", str(out), "--resume")
    assert resumed.returncode == 0, resumed.stderr
    assert "do not agree with its run.json from episode" in resumed.stderr
    for name in TABLES:
        assert (out / name).read_bytes() == (whole / name).read_bytes(), name


def test_tables_that_match_their_hashes_are_taken_as_they_are(tmp_path, two):
    out = copy_of(two, tmp_path / "run")
    vehicles, episodes = finished_tables(out, json.loads((out / "run.json").read_text()))
    assert list(episodes["episode"]) == [0, 1]
    assert len(vehicles) == episodes["vehicles"].sum()


@pytest.mark.parametrize("manifest", ["{not json", "[1, 2]", ""], ids=["not JSON", "a list", "empty"])
def test_a_run_json_that_cannot_be_read_is_one_line(tmp_path, two, manifest):
    out = copy_of(two, tmp_path / "run")
    (out / "run.json").write_text(manifest)
    before = {name: (out / name).read_bytes() for name in TABLES}
    refused = cli(*RUN, "--episodes", "3", "--out", str(out), "--resume")
    assert refused.returncode == 2 and len(refused.stderr.strip().splitlines()) == 1, refused.stderr
    assert f"--resume: {out} holds no readable run" in refused.stderr
    assert {name: (out / name).read_bytes() for name in TABLES} == before  # nothing touched


def test_a_run_written_before_a_kpi_existed_resumes_with_it_worked_out(tmp_path, whole, two):
    """A folder as a version without UR wrote it (no UR column, its hashes matching) resumes to the
    uninterrupted tables: UR of the old episodes is worked out from their vehicles."""
    out = copy_of(two, tmp_path / "run")
    episodes = pd.read_csv(out / "episodes.csv").drop(columns=["UR"])
    (out / "episodes.csv").write_text(episodes.to_csv(index=False))
    summary = pd.read_csv(out / "summary.csv")
    (out / "summary.csv").write_text(summary[summary["kpi"] != "UR"].to_csv(index=False))
    manifest = json.loads((out / "run.json").read_text())
    for name in TABLES:
        manifest["sha256"][name] = hashlib.sha256((out / name).read_bytes()).hexdigest()
    (out / "run.json").write_text(json.dumps(manifest))
    resumed = cli(*RUN, "--episodes", "3", "--out", str(out), "--resume")
    assert resumed.returncode == 0, resumed.stderr
    assert "do not agree" not in resumed.stderr
    for name in TABLES:
        assert (out / name).read_bytes() == (whole / name).read_bytes(), name


def test_an_episode_without_avs_is_kept_when_the_hashes_do_not_match(tmp_path):
    """A run of the user's scenario may have an episode that no AV entered: no vehicles.csv rows, its KPI
    rates NaN. Hand-made: episode 0 with one AV (success, 300 steps), episode 1 with none; the hashes in
    run.json are stale, so every episode is checked."""
    vehicle = {column: 0 for column in VEHICLE_COLUMNS} | {"episode": 0, "vehicle_id": "av.0", "route": "r"}
    vehicle |= {"outcome": "success", "steps": 300, "collided_with": "", "collided_with_kind": ""}
    vehicles = pd.DataFrame([vehicle], columns=list(VEHICLE_COLUMNS))
    rows = [
        {"episode": 0, "seed": 0, "vehicles": 1, "steps": 1000, **episode_kpis(vehicles, 1000)},
        {"episode": 1, "seed": 1, "vehicles": 0, "steps": 1000, **episode_kpis(vehicles.iloc[:0], 1000)},
    ]
    (tmp_path / "vehicles.csv").write_text(vehicles.to_csv(index=False))
    (tmp_path / "episodes.csv").write_text(pd.DataFrame(rows).to_csv(index=False))
    kept_vehicles, kept = finished_tables(tmp_path, {"episodes_finished": 2, "sha256": {}})
    assert list(kept["episode"]) == [0, 1] and len(kept_vehicles) == 1
    assert kept.loc[0, "SR"] == 100.0 and np.isnan(kept.loc[1, "SR"])
