"""Result tables that survive: refusing to overwrite, resuming to the same tables, a manifest that tells
whether the tables agree after any kill, what a collision hit."""

from __future__ import annotations

import hashlib
import json
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from mach3_sumo.config import SimConfig
from mach3_sumo.episodes import run_episode
from mach3_sumo.policy.scripted import TrackPolicy
from mach3_sumo.sim.bridge import BridgeError
from mach3_sumo.sim.cosim import CoSimulation

TABLES = ("vehicles.csv", "episodes.csv", "summary.csv")
RUN = ("evaluate", "--net", "intersection", "--policy", "track", "--agents", "6", "--horizon", "100", "--quiet")


def cli(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "mach3_sumo.cli", *args], capture_output=True, text=True)


def agree(folder) -> bool:
    """The manifest's hashes match the three tables, and they count the same episodes."""
    manifest = json.loads((folder / "run.json").read_text())
    for name in TABLES:
        if hashlib.sha256((folder / name).read_bytes()).hexdigest() != manifest["sha256"][name]:
            return False
    episodes = pd.read_csv(folder / "episodes.csv")
    vehicles = pd.read_csv(folder / "vehicles.csv")
    return len(episodes) == manifest["episodes_finished"] and set(vehicles["episode"]) == set(episodes["episode"])


def test_a_folder_with_results_is_refused_then_overwritten_or_resumed(tmp_path):
    assert cli(*RUN, "--episodes", "1", "--out", str(tmp_path)).returncode == 0
    before = (tmp_path / "episodes.csv").read_bytes()
    refused = cli(*RUN, "--episodes", "1", "--out", str(tmp_path))
    assert refused.returncode == 2 and "--overwrite" in refused.stderr and "--resume" in refused.stderr
    assert (tmp_path / "episodes.csv").read_bytes() == before
    assert cli(*RUN, "--episodes", "1", "--seed", "3", "--out", str(tmp_path), "--overwrite").returncode == 0
    assert pd.read_csv(tmp_path / "episodes.csv").loc[0, "seed"] == 3


def test_resume_gives_the_tables_of_an_uninterrupted_run(tmp_path):
    assert cli(*RUN, "--episodes", "3", "--out", str(tmp_path / "whole")).returncode == 0
    assert cli(*RUN, "--episodes", "1", "--out", str(tmp_path / "parts")).returncode == 0
    assert cli(*RUN, "--episodes", "3", "--out", str(tmp_path / "parts"), "--resume").returncode == 0
    for name in TABLES:
        assert (tmp_path / "whole" / name).read_bytes() == (tmp_path / "parts" / name).read_bytes(), name
    assert agree(tmp_path / "parts")


def test_a_run_resumes_from_another_copy_of_its_files_but_not_from_another_network(tmp_path):
    """The network's and checkpoint's contents make a run, not their paths (a checkout moved or cloned)."""
    bundled = (Path(__file__).parents[2] / "networks" / "intersection.net.xml").read_text()
    here, there = tmp_path / "here" / "junction.net.xml", tmp_path / "there" / "junction.net.xml"
    for path in (here, there):
        path.parent.mkdir()
        path.write_text(bundled)
    run = tuple(str(here) if arg == "intersection" else arg for arg in RUN)
    moved = tuple(str(there) if arg == "intersection" else arg for arg in RUN)
    out = str(tmp_path / "run")
    assert cli(*run, "--episodes", "1", "--out", out).returncode == 0
    assert cli(*moved, "--episodes", "2", "--out", out, "--resume").returncode == 0
    assert len(pd.read_csv(tmp_path / "run" / "episodes.csv")) == 2
    assert json.loads((tmp_path / "run" / "run.json").read_text())["network"] == str(there.resolve())
    there.write_text(bundled + "<!-- edited -->\n")
    refused = cli(*moved, "--episodes", "3", "--out", out, "--resume")
    assert refused.returncode == 2 and "network_sha256" in refused.stderr


def test_a_run_from_before_a_new_option_resumes_while_the_option_keeps_its_default(tmp_path):
    assert cli(*RUN, "--episodes", "1", "--out", str(tmp_path)).returncode == 0
    manifest = json.loads((tmp_path / "run.json").read_text())
    del manifest["config"]["sim"]["sumocfg"], manifest["config"]["sim"]["av_type"]  # as an older version wrote
    (tmp_path / "run.json").write_text(json.dumps(manifest))
    assert cli(*RUN, "--episodes", "2", "--out", str(tmp_path), "--resume").returncode == 0
    assert len(pd.read_csv(tmp_path / "episodes.csv")) == 2


def test_resume_of_another_run_is_refused(tmp_path):
    assert cli(*RUN, "--episodes", "1", "--out", str(tmp_path)).returncode == 0
    other = tuple("sumo" if arg == "track" else arg for arg in RUN)  # --policy sumo
    result = cli(*other, "--episodes", "2", "--out", str(tmp_path), "--resume")
    assert result.returncode == 2 and "another run" in result.stderr


@pytest.mark.parametrize("kill", [signal.SIGINT, signal.SIGKILL], ids=["SIGINT", "SIGKILL"])
def test_tables_agree_after_a_kill_at_any_moment(tmp_path, kill, default_sigint):
    """Killed at several moments: after SIGINT the tables agree; after SIGKILL the manifest tells whether
    they do, and --resume always brings them back to agreement. No temporary file survives either."""
    rng = np.random.default_rng(0)
    for attempt in range(3):
        out = tmp_path / str(attempt)
        process = subprocess.Popen(
            [sys.executable, "-m", "mach3_sumo.cli", *RUN, "--episodes", "40", "--out", str(out)],
            stdout=subprocess.PIPE,
            stderr=subprocess.PIPE,
            preexec_fn=default_sigint,
        )
        while not (out / "episodes.csv").exists() and process.poll() is None:
            time.sleep(0.02)
        time.sleep(float(rng.uniform(0.0, 1.5)))
        process.send_signal(kill)
        process.wait(timeout=60)
        if kill == signal.SIGINT:
            assert process.returncode == 130
            assert agree(out)
            assert not list(out.glob(".*.tmp"))
        finished = json.loads((out / "run.json").read_text())["episodes_finished"]
        resumed = cli(*RUN, "--episodes", str(finished + 1), "--out", str(out), "--resume")
        assert resumed.returncode == 0, resumed.stderr
        assert agree(out) and not list(out.glob(".*.tmp"))
        assert len(pd.read_csv(out / "episodes.csv")) == finished + 1


def test_collisions_record_what_was_hit():
    sim = CoSimulation(SimConfig(net="intersection", horizon=400, agents=12, background=300.0))
    try:
        records = run_episode(sim, TrackPolicy(), seed=0)
    finally:
        sim.close()
    collided = [r for r in records if r.outcome == "collision"]
    assert collided and all(r.collided_with and r.collided_with_kind in ("av", "background") for r in collided)
    assert all(not r.collided_with for r in records if r.outcome != "collision")
    by_id = {r.vehicle_id: r for r in records}
    for r in collided:
        if r.collided_with_kind == "av":  # both AVs end in the same step, each naming the other
            other = by_id[r.collided_with]
            if other.end_step == r.end_step and other.outcome == "collision":
                assert other.collided_with == r.vehicle_id
        else:
            assert r.collided_with.startswith("bg_")
    assert {r.collided_with_kind for r in collided} == {"av", "background"}


def test_sumo_refusing_a_command_mid_run_names_the_step_and_vehicle():
    sim = CoSimulation(SimConfig(net="intersection", horizon=100, agents=3))
    policy = TrackPolicy()
    try:
        sim.reset(0)
        for _ in range(5):
            sim.step(*policy.act(sim))
        victim = str(sim.vehicle_id[np.flatnonzero(sim.active)[0]])
        sim.bridge.api.vehicle.remove(victim)  # behind the co-simulation's back
        with pytest.raises(BridgeError, match=rf"{victim}.*step 6"):
            for _ in range(3):
                sim.step(*policy.act(sim))
    finally:
        sim.close()


def test_an_env_cannot_be_stepped_after_close():
    from mach3_sumo.config import Config
    from mach3_sumo.env.arrays import Mach3ArrayEnv

    env = Mach3ArrayEnv(Config(sim=SimConfig(net="intersection", agents=2, horizon=20)))
    env.reset(seed=0)
    env.close()
    with pytest.raises(RuntimeError, match="closed"):
        env.step(np.full((2, 2), 0.5))
