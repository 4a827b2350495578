"""One run per results folder: a second run into a folder in use is refused naming the first one's pid, the
lock goes with its process however it ends, and a folder is resumable or empty after a write that failed."""

from __future__ import annotations

import json
import resource
import signal
import subprocess
import sys
import time
from pathlib import Path

import pandas as pd
import pytest

from mach3_sumo.episodes import kernels_compiled
from mach3_sumo.results.folder import LOCK_FILE, holds_results

RUN = ("evaluate", "--net", "intersection", "--policy", "track", "--agents", "6", "--horizon", "100", "--quiet")
TABLES = ("vehicles.csv", "episodes.csv", "summary.csv")


def cli(*args: str, **popen) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "mach3_sumo.cli", *args], capture_output=True, text=True, **popen)


def start(out: Path, *args: str, preexec_fn=None) -> subprocess.Popen:
    """A long evaluation into `out`, once its run.json (written before the first episode) is there."""
    process = subprocess.Popen(
        [sys.executable, "-m", "mach3_sumo.cli", *RUN, "--episodes", "40", "--out", str(out), *args],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        preexec_fn=preexec_fn,
    )
    while not (out / "run.json").exists() and process.poll() is None:
        time.sleep(0.02)
    assert process.poll() is None, process.communicate()
    return process


def one_line(result: subprocess.CompletedProcess, *fragments: str) -> None:
    assert result.returncode == 2, result.stderr
    assert "Traceback" not in result.stderr and len(result.stderr.strip().splitlines()) == 1, result.stderr
    for fragment in fragments:
        assert fragment in result.stderr, result.stderr


@pytest.mark.parametrize("again", ["--overwrite", "--resume"])
def test_a_second_run_into_a_folder_in_use_is_refused_naming_the_pid_of_the_first(tmp_path, again, default_sigint):
    first = start(tmp_path, preexec_fn=default_sigint)
    try:
        second = cli(*RUN, "--episodes", "2", "--seed", "100", "--out", str(tmp_path), again)
        one_line(second, f"--out {tmp_path}: another run (pid {first.pid}) is writing there")
        assert json.loads((tmp_path / "run.json").read_text())["seed"] == 0  # the first run's, untouched
        while not (tmp_path / "episodes.csv").exists() and first.poll() is None:
            time.sleep(0.02)
    finally:
        first.send_signal(signal.SIGINT)
        first.wait(timeout=60)
    assert first.returncode == 130
    assert set(pd.read_csv(tmp_path / "episodes.csv")["seed"]) <= set(range(40))
    assert cli(*RUN, "--episodes", "2", "--out", str(tmp_path), "--overwrite").returncode == 0  # the lock went


def test_the_lock_of_a_killed_run_goes_with_it(tmp_path):
    first = start(tmp_path)
    first.kill()
    first.wait(timeout=60)
    resumed = cli(*RUN, "--episodes", "1", "--out", str(tmp_path), "--resume")
    assert resumed.returncode == 0, resumed.stderr
    assert len(pd.read_csv(tmp_path / "episodes.csv")) == 1


def test_a_lock_file_and_a_run_that_finished_no_episode_are_no_results(tmp_path):
    (tmp_path / LOCK_FILE).write_text("123\n")
    assert not holds_results(tmp_path)
    (tmp_path / "run.json").write_text(json.dumps({"episodes_finished": 0}))
    assert not holds_results(tmp_path)
    (tmp_path / "run.json").write_text(json.dumps({"episodes_finished": 2}))
    assert holds_results(tmp_path)
    (tmp_path / "run.json").write_text("{not json")
    assert holds_results(tmp_path)


def file_size_limit(limit: int):
    """A `preexec_fn`: files of this process may grow to `limit` bytes; a write past it fails with EFBIG
    (SIGXFSZ ignored), as a full disk fails a write with ENOSPC."""

    def apply() -> None:
        signal.signal(signal.SIGXFSZ, signal.SIG_IGN)
        resource.setrlimit(resource.RLIMIT_FSIZE, (limit, limit))

    return apply


@pytest.mark.parametrize(
    "limit, failing", [(1_000, "run.json"), (5_000, "vehicles.csv")], ids=["at run.json", "at the first table"]
)
def test_a_write_that_fails_names_its_file_and_leaves_a_folder_resumable_or_empty(tmp_path, limit, failing):
    """30 AVs: run.json (about 3 kB) fits under 5 kB and the first vehicles.csv (about 6 kB) does not."""
    run = ("evaluate", "--net", "intersection", "--policy", "track", "--agents", "30", "--horizon", "100", "--quiet")
    run = (*run, "--out", str(tmp_path))
    if not kernels_compiled():  # numba's first compilation writes its cache: that write is not under test
        assert cli(*run[:-2], "--episodes", "1", "--out", str(tmp_path / "warm-up")).returncode == 0
    failed = cli(*run, "--episodes", "1", preexec_fn=file_size_limit(limit))
    one_line(failed, str(tmp_path / failing), "File too large")
    assert not list(tmp_path.glob(".*.tmp")) and not any((tmp_path / name).exists() for name in TABLES)
    assert (tmp_path / "run.json").exists() == (failing != "run.json")
    again = cli(*run, "--episodes", "1")  # plain: the folder holds no finished episode
    assert again.returncode == 0, again.stderr
    resumed = cli(*run, "--episodes", "2", "--resume")
    assert resumed.returncode == 0, resumed.stderr
    assert list(pd.read_csv(tmp_path / "episodes.csv")["episode"]) == [0, 1]
