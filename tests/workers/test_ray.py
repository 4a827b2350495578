"""`evaluate --ray ADDRESS`: the episodes run as Ray actors on a local Ray instance started by the test, and
the tables are byte-identical to a serial run."""

from __future__ import annotations

import os
import secrets
import socket
import subprocess
import sys
from pathlib import Path

import pytest
from conftest import TINY_TRAINING

pytest.importorskip("ray")  # a test extra: installed by scripts/setup.sh

SCENARIO = ["--net", "intersection", "--agents", "4", "--horizon", "100", "--episodes", "3", "--quiet"]


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@pytest.fixture
def ray_cluster(tmp_path):
    env = {**os.environ, "RAY_AUTH_TOKEN": secrets.token_hex(32)}
    ray = Path(sys.executable).with_name("ray")
    port = _free_port()
    started = subprocess.run(
        [str(ray), "start", "--head", "--port", str(port), "--num-cpus", "2", "--include-dashboard", "false",
         "--disable-usage-stats"],
        env=env, capture_output=True, text=True,
    )  # fmt: skip
    assert started.returncode == 0, started.stderr
    try:
        yield f"127.0.0.1:{port}", env
    finally:
        subprocess.run([str(ray), "stop", "--force"], env=env, capture_output=True)


def test_ray_runs_give_the_tables_of_a_serial_run(tmp_path, ray_cluster):
    address, env = ray_cluster
    cli = [sys.executable, "-m", "mach3_sumo.cli", "evaluate", *SCENARIO]
    distributed = subprocess.run(
        [*(arg for arg in cli if arg != "--quiet"), "--ray", address, "--workers", "2", "--out", str(tmp_path / "ray")],
        env=env,
        capture_output=True,
        text=True,
    )
    assert distributed.returncode == 0, distributed.stderr
    assert "| 3/3 [" in distributed.stderr  # the progress bar counted the actors' episodes
    serial = subprocess.run(cli + ["--out", str(tmp_path / "serial")], capture_output=True, text=True)
    assert serial.returncode == 0, serial.stderr
    for table in ("vehicles.csv", "episodes.csv", "summary.csv"):
        assert (tmp_path / "ray" / table).read_bytes() == (tmp_path / "serial" / table).read_bytes(), table


def test_train_with_ray_actors_is_the_run_of_as_many_rollout_processes(tmp_path, ray_cluster):
    import torch

    address, env = ray_cluster
    config = tmp_path / "tiny.toml"
    config.write_text(TINY_TRAINING)
    cli = [sys.executable, "-m", "mach3_sumo.cli", "train", "--config", str(config), "--quiet", "--steps", "240"]
    cli += ["--eval-every", "0", "--workers", "1"]
    distributed = subprocess.run(
        cli + ["--ray", address, "--out", str(tmp_path / "ray")], env=env, capture_output=True, text=True
    )
    assert distributed.returncode == 0, distributed.stderr
    local = subprocess.run(cli + ["--out", str(tmp_path / "local")], capture_output=True, text=True)
    assert local.returncode == 0, local.stderr
    ray_run = torch.load(tmp_path / "ray" / "checkpoint.pt", weights_only=False)
    local_run = torch.load(tmp_path / "local" / "checkpoint.pt", weights_only=False)
    assert ray_run["training"]["counters"]["updates"] == local_run["training"]["counters"]["updates"] > 0
    for name, tensor in ray_run["learner"]["actor"].items():
        torch.testing.assert_close(tensor, local_run["learner"]["actor"][name])


def test_no_cluster_at_the_address_is_a_one_line_error(tmp_path):
    result = subprocess.run(
        [sys.executable, "-m", "mach3_sumo.cli", "evaluate", *SCENARIO, "--ray", f"127.0.0.1:{_free_port()}"]
        + ["--out", str(tmp_path / "x")],
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert result.returncode == 2 and "--ray" in result.stderr, result.stderr
    assert len(result.stderr.strip().splitlines()) == 1
