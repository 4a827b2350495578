"""Batch evaluation from the command line: several networks and policies, suite files, worker processes
(tables identical to a serial run, a killed worker's episode run again and counted once), provenance."""

from __future__ import annotations

import hashlib
import json
import os
import re
import signal
import subprocess
import sys
import time
from pathlib import Path

import pandas as pd
import pytest
from conftest import ORPHAN_LIFETIME, alive, seconds_until_gone, workers_of

from mach3_sumo.results.kpi import KPIS
from mach3_sumo.sim.network import resolve_net

SMALL = ("--agents", "4", "--horizon", "200", "--quiet")
TABLES = ("vehicles.csv", "episodes.csv", "summary.csv")


def cli(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "mach3_sumo.cli", *args], capture_output=True, text=True)


def one_line_error(result: subprocess.CompletedProcess, *fragments: str) -> None:
    assert result.returncode == 2, result.stderr
    assert result.stderr.count("\n") == 1 and "Traceback" not in result.stderr, result.stderr
    for fragment in fragments:
        assert fragment in result.stderr, result.stderr


def test_several_networks_and_policies_give_a_folder_each_and_one_comparison(tmp_path):
    out = tmp_path / "batch"
    result = cli(
        "evaluate", "--net", "intersection", "roundabout", "--policy", "track", "cruise", "--episodes", "2",
        "--out", str(out), *SMALL,
    )  # fmt: skip
    assert result.returncode == 0, result.stderr
    table = pd.read_csv(out / "summary.csv")
    assert list(zip(table["network"], table["policy"], strict=True)) == [
        ("intersection", "track"), ("intersection", "cruise"), ("roundabout", "track"), ("roundabout", "cruise"),
    ]  # fmt: skip
    kpi_columns = [f"{k} {s}" for k in KPIS for s in ("avg", "std")]
    assert list(table.columns) == ["network", "policy", *kpi_columns, "runs"] and (table["runs"] == 1).all()
    for row in table.itertuples(index=False):
        own = pd.read_csv(out / row.network / row.policy / "summary.csv").set_index("kpi")
        episodes = pd.read_csv(out / row.network / row.policy / "episodes.csv")
        assert len(episodes) == 2 and (episodes["network"] == row.network).all()
        assert getattr(row, "_2") == own.loc["SR", "avg"]  # "SR avg"
    markdown = (out / "table.md").read_text()
    assert "### intersection" in markdown and "### roundabout" in markdown and "**" in markdown
    assert r"\begin{tabular}" in (out / "table.tex").read_text()


def test_workers_give_the_tables_of_a_serial_run(tmp_path):
    args = ("evaluate", "--net", "intersection", "--policy", "track", "--episodes", "4", *SMALL)
    serial = cli(*args, "--out", str(tmp_path / "serial"))
    parallel = cli(*args, "--workers", "2", "--out", str(tmp_path / "parallel"))
    assert serial.returncode == 0 and parallel.returncode == 0, parallel.stderr
    for name in TABLES:
        assert (tmp_path / "serial" / name).read_bytes() == (tmp_path / "parallel" / name).read_bytes(), name


@pytest.mark.parametrize("kills", [1, 2], ids=["one worker", "and one of the pool started again"])
def test_a_killed_worker_is_replaced_and_its_episode_counted_once(tmp_path, kills):
    """A worker SIGKILLed once an episode has finished (and, with 2, one of the new pool's workers once they
    are seen: a pool that breaks again while episodes are handed to it once ended in a traceback)."""
    episodes = 6 * kills
    args = ("evaluate", "--net", "intersection", "--policy", "track", "--episodes", str(episodes), *SMALL)
    serial = cli(*args, "--out", str(tmp_path / "serial"))
    assert serial.returncode == 0, serial.stderr
    process = subprocess.Popen(
        [sys.executable, "-m", "mach3_sumo.cli", *args, "--workers", "2", "--out", str(tmp_path / "parallel")],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )
    manifest = tmp_path / "parallel" / "run.json"
    deadline = time.monotonic() + 300
    killed: list[int] = []
    seen: set[int] = set()  # the workers of the pools killed in so far
    while len(killed) < kills and time.monotonic() < deadline and process.poll() is None:
        workers = [pid for pid in workers_of(process.pid) if pid not in seen]
        if manifest.exists() and json.loads(manifest.read_text())["episodes_finished"] >= 1 and workers:
            try:  # it is running one of the later episodes
                os.kill(workers[0], signal.SIGKILL)
                killed.append(workers[0])
                seen |= set(workers)
            except ProcessLookupError:  # it had just ended: try the next one
                pass
        time.sleep(0.05)
    stdout, stderr = process.communicate(timeout=600)
    assert len(killed) == kills, "the run ended before the workers could be killed"
    assert process.returncode == 0, stderr
    assert "a worker process died" in stderr and "Traceback" not in stderr
    table = pd.read_csv(tmp_path / "parallel" / "episodes.csv")
    assert list(table["episode"]) == list(range(episodes))  # each once, in order
    for name in TABLES:
        assert (tmp_path / "serial" / name).read_bytes() == (tmp_path / "parallel" / name).read_bytes(), name


def test_run_json_says_where_a_result_comes_from(tmp_path):
    result = cli("evaluate", "--net", "intersection", "--policy", "track", "--episodes", "1", "--seed", "5",
                 "--out", str(tmp_path), *SMALL)  # fmt: skip
    assert result.returncode == 0, result.stderr
    manifest = json.loads((tmp_path / "run.json").read_text())
    network = resolve_net("intersection")
    assert manifest["network_sha256"] == hashlib.sha256(network.read_bytes()).hexdigest()
    assert manifest["checkpoint_sha256"] is None and manifest["seeds"] == [5, 5]
    assert re.fullmatch(r"\d+\.\d+\.\d+", manifest["sumo_version"])
    if (Path(__file__).resolve().parents[2] / ".git").exists():
        assert re.fullmatch(r"[0-9a-f]{40}(-dirty)?", manifest["git_commit"])
    assert manifest["config"]["sim"]["net"] == "intersection"


def test_a_suite_file_runs_its_combinations(tmp_path):
    suite = tmp_path / "suite.toml"
    suite.write_text('nets = ["intersection"]\npolicies = ["track", "cruise"]\nepisodes = 1\nseed = 2\n')
    result = cli("evaluate", "--suite", str(suite), "--out", str(tmp_path / "o"), *SMALL)
    assert result.returncode == 0, result.stderr
    table = pd.read_csv(tmp_path / "o" / "summary.csv")
    assert list(table["policy"]) == ["track", "cruise"]
    assert pd.read_csv(tmp_path / "o" / "intersection" / "cruise" / "episodes.csv")["seed"].tolist() == [2]


def test_a_policy_of_several_runs_gets_the_mean_over_runs_and_paired_differences_to_the_reference(tmp_path):
    """The shipped intersection `mach3` checkpoint twice (two "runs" of the same weights, so the std over
    runs is 0 and their mean is either run's) and `yield` as the reference, 2 episodes: mach3/run-1 and
    run-2 each hold a run; the comparison row has runs 2; paired.csv holds mach3 minus yield per KPI, as
    worked out from the two episodes.csv files."""
    first = Path(__file__).resolve().parents[2] / "training" / "checkpoints" / "mach3-intersection" / "checkpoint.pt"
    second = tmp_path / "copy" / first.name
    second.parent.mkdir()
    second.write_bytes(first.read_bytes())
    suite = tmp_path / "suite.toml"
    suite.write_text(
        f'nets = ["intersection"]\npolicies = ["yield", "mach3"]\nepisodes = 2\nseed = 5\nreference = "yield"\n'
        f'[checkpoints]\nmach3 = ["{first}", "{second}"]\n'
    )
    out = tmp_path / "o"
    result = cli("evaluate", "--suite", str(suite), "--out", str(out), *SMALL)
    assert result.returncode == 0, result.stderr
    runs = [pd.read_csv(out / "intersection" / "mach3" / run / "episodes.csv") for run in ("run-1", "run-2")]
    assert runs[0]["SR"].tolist() == runs[1]["SR"].tolist()
    row = pd.read_csv(out / "summary.csv").set_index("policy").loc["mach3"]
    assert row["runs"] == 2 and row["SR std"] == 0.0 and row["SR avg"] == pytest.approx(runs[0]["SR"].mean())
    reference = pd.read_csv(out / "intersection" / "yield" / "episodes.csv").set_index("seed")
    paired = pd.read_csv(out / "paired.csv").set_index("kpi")
    difference = runs[0].set_index("seed")["SR"] - reference["SR"]
    assert paired.loc["SR", "mean"] == pytest.approx(difference.mean()) and paired.loc["SR", "seeds"] == 2
    assert "paired differences to yield" in (out / "table.md").read_text()
    assert "mach3 (2 runs)" in (out / "table.md").read_text()


def test_bad_batch_input_is_one_line(tmp_path):
    suite = tmp_path / "s.toml"
    suite.write_text('nets = ["intersection"]\n')
    one_line_error(cli("evaluate", "--suite", str(suite), "--out", str(tmp_path / "a")), "s.toml", "policies")
    suite.write_text('nets = ["intersection"]\npolicies = ["yield"]\n')
    one_line_error(cli("evaluate", "--suite", str(suite), "--policy", "cruise"), "--suite", "--policy")
    one_line_error(cli("evaluate", "--policy", "yield", "nope", "--out", str(tmp_path / "b")), "nope")
    one_line_error(cli("evaluate", "--seed", "999999", "--episodes", "2"), "--seed", "training")
    for seed, episodes in (("899999", "2"), ("900000", "1")):  # validation seeds: they chose the checkpoints
        one_line_error(cli("evaluate", "--seed", seed, "--episodes", episodes), f"--seed {seed}", "0 .. 899999")
    one_line_error(cli("render", "--seed", "950000"), "--seed 950000", "selects its checkpoints on 900000")
    one_line_error(cli("evaluate", "--workers", "0"), "--workers")
    out = tmp_path / "early"
    late_error = cli("evaluate", "--net", "intersection", str(tmp_path / "nope.net.xml"), "--out", str(out), *SMALL)
    one_line_error(late_error, "nope.net.xml")
    assert not (out / "intersection").exists()  # checked before the first combination ran
    (out / "summary.csv").parent.mkdir(parents=True, exist_ok=True)
    (out / "summary.csv").write_text("network,policy\n")  # an earlier batch's comparison
    one_line_error(cli("evaluate", "--net", "intersection", "roundabout", "--out", str(out)), "--out", "--overwrite")
    checkpoint = tmp_path / "c.pt"
    checkpoint.write_bytes(b"x")
    one_line_error(cli("evaluate", "--policy", "yield", "cruise", "--checkpoint", str(checkpoint)), "--checkpoint")


def _finished(out: Path) -> int:
    manifest = out / "run.json"
    return json.loads(manifest.read_text())["episodes_finished"] if manifest.exists() else 0


@pytest.mark.parametrize(
    "kill, when",
    [(signal.SIGTERM, "start-up"), (signal.SIGHUP, "start-up"), (signal.SIGKILL, "start-up"), (signal.SIGKILL, "run")],
    ids=["SIGTERM", "SIGHUP", "SIGKILL-at-start-up", "SIGKILL-mid-run"],
)
def test_a_killed_run_takes_its_workers_with_it(tmp_path, kill, when):
    """SIGTERM, and SIGHUP (a closed terminal), are handled as Ctrl-C (one line, exit 143 / 129, workers
    stopped, tables whole); after a SIGKILL, which nothing can handle, the workers see their parent gone and
    end themselves within a second, also when it came while they were still starting up (importing)."""
    args = ("evaluate", "--net", "intersection", "--policy", "track", "--episodes", "20", *SMALL)
    process = subprocess.Popen(
        [sys.executable, "-m", "mach3_sumo.cli", *args, "--workers", "2", "--out", str(tmp_path)],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )
    deadline = time.monotonic() + 300
    workers: list[int] = []
    while time.monotonic() < deadline and process.poll() is None:
        workers = workers_of(process.pid)
        if len(workers) == 2 and (when == "start-up" or _finished(tmp_path) >= 1):
            break
        time.sleep(0.02)
    assert len(workers) == 2, "the run ended before its workers were seen"
    if when == "start-up":
        assert _finished(tmp_path) == 0  # they had not run an episode yet
    process.send_signal(kill)
    killed = time.monotonic()
    _, stderr = process.communicate(timeout=300)
    if kill != signal.SIGKILL:
        assert process.returncode == 128 + kill and stderr.strip().splitlines() == [
            "mach3-sumo: terminated (finished episodes are kept)"
        ], stderr
    lived = seconds_until_gone(workers, since=killed)
    assert not any(alive(pid) for pid in workers)
    if kill == signal.SIGKILL:
        assert lived < ORPHAN_LIFETIME, f"the workers outlived their killed parent by {lived:.1f} s"
