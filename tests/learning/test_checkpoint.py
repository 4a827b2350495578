"""What ships is what `evaluate` needs: the actor's weights with the run's description (`save_actor`,
`ship`); `train`'s best.pt is written so, `evaluate` reads both kinds, and a resume refuses the actor alone."""

from __future__ import annotations

import json
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from conftest import TINY_TRAINING

from mach3_sumo.learning.checkpoint import ACTOR_ONLY, ship
from mach3_sumo.policy.actor import load
from mach3_sumo.policy.learned import LearnedHLL

SHIPPED = Path(__file__).resolve().parents[2] / "training" / "checkpoints"
SHIPPED_LIMIT = 1 << 20
"""Bytes a shipped checkpoint may have (the issue's 1 MB)."""


def cli(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "mach3_sumo.cli", *args], capture_output=True, text=True)


@pytest.fixture(scope="module")
def run(tmp_path_factory) -> Path:
    """A tiny training run with one periodic evaluation: checkpoint.pt (full) and best.pt."""
    folder = tmp_path_factory.mktemp("run")
    (folder / "tiny.toml").write_text(TINY_TRAINING)
    result = cli("train", "--config", str(folder / "tiny.toml"), "--quiet", "--steps", "80", "--eval-every", "80",
                 "--eval-episodes", "1", "--out", str(folder / "out"))  # fmt: skip
    assert result.returncode == 0, result.stderr
    return folder / "out"


def test_best_pt_holds_the_actor_alone_with_the_description(run):
    best, full = load(run / "best.pt"), load(run / "checkpoint.pt")
    assert best["kind"] == ACTOR_ONLY and set(best["learner"]) == {"actor"}
    assert set(best["training"]) == {"seed", "counters"} and best["training"]["counters"]["best_eval_SR"] >= 0
    for key in ("method", "config", "observation_layout", "network_sha256", "commit", "selection_seeds"):
        assert best[key] == full[key], key
    assert best["selection_seeds"] == [900_000, 900_000]  # --eval-episodes 1: validation seeds, not evaluate's
    assert (run / "best.pt").stat().st_size < (run / "checkpoint.pt").stat().st_size / 5


def test_a_shipped_actor_acts_as_the_training_checkpoint_it_came_from(run, tmp_path):
    ship(load(run / "checkpoint.pt"), tmp_path / "shipped.pt")
    observation = np.random.default_rng(0).uniform(-1, 1, (16, 93))
    shipped = LearnedHLL(tmp_path / "shipped.pt").actor(observation)
    trained = LearnedHLL(run / "checkpoint.pt").actor(observation)
    assert np.array_equal(shipped, trained)
    evaluated = cli("evaluate", "--net", "intersection", "--agents", "2", "--horizon", "40", "--episodes", "1",
                    "--policy", "mach3", "--checkpoint", str(tmp_path / "shipped.pt"), "--quiet",
                    "--out", str(tmp_path / "eval"))  # fmt: skip
    assert evaluated.returncode == 0, evaluated.stderr
    assert json.loads((tmp_path / "eval" / "run.json").read_text())["checkpoint_selection_seeds"] == [900_000] * 2


def test_a_resume_from_the_actor_alone_is_refused_in_one_line(run, tmp_path):
    folder = tmp_path / "again"
    folder.mkdir()
    shutil.copy(run / "best.pt", folder / "checkpoint.pt")
    shutil.copy(run.parent / "tiny.toml", tmp_path / "tiny.toml")
    result = cli("train", "--config", str(tmp_path / "tiny.toml"), "--quiet", "--steps", "160", "--out", str(folder),
                 "--resume")  # fmt: skip
    assert result.returncode == 2 and "holds the actor alone" in result.stderr
    assert len(result.stderr.strip().splitlines()) == 1


@pytest.mark.parametrize("path", sorted(SHIPPED.glob("*/checkpoint.pt")), ids=lambda p: p.parent.name)
def test_shipped_checkpoints_are_the_actor_alone_and_small(path):
    assert path.stat().st_size < SHIPPED_LIMIT
    assert load(path)["kind"] == ACTOR_ONLY
