"""`mach3-sumo train` on a bundled network: a checkpoint is written, a resumed run ends where an
uninterrupted one does, the checkpoint drives `evaluate`, and a checkpoint of another layout is refused."""

from __future__ import annotations

import json
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pandas as pd
import torch
from conftest import ORPHAN_LIFETIME, TINY_TRAINING, alive, seconds_until_gone, workers_of
from tensorboard.backend.event_processing.event_accumulator import EventAccumulator

TINY = TINY_TRAINING


PAPER_RECIPE = Path(__file__).resolve().parents[2] / "training" / "configs" / "paper.toml"
SHIPPED = Path(__file__).resolve().parents[2] / "training" / "checkpoints"


def cli(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "mach3_sumo.cli", *args], capture_output=True, text=True)


def train(tmp_path, out, *args):
    config = tmp_path / "tiny.toml"
    config.write_text(TINY)
    result = cli("train", "--config", str(config), "--quiet", "--eval-every", "0", "--out", str(out), *args)
    assert result.returncode == 0, result.stderr
    return result


def test_train_resume_and_evaluate(tmp_path):
    """`--workers 0`: collection and learning take turns in one process."""
    train(tmp_path, tmp_path / "whole", "--steps", "320", "--workers", "0")
    train(tmp_path, tmp_path / "parts", "--steps", "160", "--workers", "0")
    refused = cli(
        "train", "--config", str(tmp_path / "tiny.toml"), "--quiet", "--steps", "320", "--out", str(tmp_path / "parts")
    )
    assert refused.returncode == 2 and "--resume" in refused.stderr
    train(tmp_path, tmp_path / "parts", "--steps", "320", "--resume")
    whole = torch.load(tmp_path / "whole" / "checkpoint.pt", weights_only=False)
    parts = torch.load(tmp_path / "parts" / "checkpoint.pt", weights_only=False)
    assert whole["training"]["counters"]["steps"] == parts["training"]["counters"]["steps"] >= 320
    for name, tensor in whole["learner"]["actor"].items():
        torch.testing.assert_close(tensor, parts["learner"]["actor"][name])  # same state as uninterrupted
    assert whole["method"] == "mach3" and whole["network"] == "intersection" and whole["observation_layout"]
    log = pd.read_csv(tmp_path / "whole" / "train.csv")
    assert {"steps", "intervals", "transitions", "updates", "recent_SR", "recent_CR"} <= set(log.columns)
    assert (tmp_path / "whole" / "curve.png").read_bytes()[:4] == b"\x89PNG"
    # the same rows as TensorBoard scalars, the resumed run's too
    for run in ("whole", "parts"):
        events = EventAccumulator(str(tmp_path / run / "tensorboard"))
        events.Reload()
        logged = pd.read_csv(tmp_path / run / "train.csv")
        assert [e.step for e in events.Scalars("train/intervals")] == list(logged["steps"])
        assert [e.value for e in events.Scalars("train/intervals")] == list(logged["intervals"].astype(float))
    evaluated = cli(
        "evaluate",
        "--net",
        "intersection",
        "--agents",
        "4",
        "--horizon",
        "80",
        "--episodes",
        "1",
        "--quiet",
        "--policy",
        "mach3",
        "--checkpoint",
        str(tmp_path / "whole" / "checkpoint.pt"),
        "--out",
        str(tmp_path / "eval"),
    )
    assert evaluated.returncode == 0, evaluated.stderr
    assert pd.read_csv(tmp_path / "eval" / "episodes.csv").loc[0, "policy"] == "mach3"


def test_rollout_workers_give_the_learner_their_episodes_and_a_resume_goes_on_exactly(tmp_path):
    """`--workers 1`: episodes collected in another process while the learner learns; the episode still in
    flight at the end is part of the checkpoint, so a resumed run ends in the state of an uninterrupted one,
    and the learner stored exactly what a worker collects for each task."""
    train(tmp_path, tmp_path / "whole", "--steps", "320", "--workers", "1")
    train(tmp_path, tmp_path / "parts", "--steps", "160", "--workers", "1")
    part = torch.load(tmp_path / "parts" / "checkpoint.pt", weights_only=False)["training"]
    assert [task["episode"] for task in part["in_flight"]] == [2] and part["workers"] == 1
    assert part["in_flight"][0]["actor"] is not None  # sent out after the warm-up (20 intervals: episode 0)
    other = cli(
        "train", "--config", str(tmp_path / "tiny.toml"), "--quiet", "--eval-every", "0", "--steps", "320",
        "--out", str(tmp_path / "parts"), "--resume", "--workers", "0",
    )  # fmt: skip
    assert other.returncode == 2 and "--workers 1" in other.stderr and len(other.stderr.strip().splitlines()) == 1
    train(tmp_path, tmp_path / "parts", "--steps", "320", "--resume")  # without --workers: the run's own
    whole = torch.load(tmp_path / "whole" / "checkpoint.pt", weights_only=False)
    parts = torch.load(tmp_path / "parts" / "checkpoint.pt", weights_only=False)
    for key in ("steps", "intervals", "updates", "episodes"):
        assert whole["training"]["counters"][key] == parts["training"]["counters"][key], key
    for name, tensor in whole["learner"]["actor"].items():
        torch.testing.assert_close(tensor, parts["learner"]["actor"][name])
    with np.load(tmp_path / "whole" / "replay.npz") as replay:
        stored_action, stored_mask = replay["action"][:20], replay["mask"][:20]
    # episode 0 of the run, collected here by a worker of the same configuration: what the learner stored
    from mach3_sumo.config import load_config
    from mach3_sumo.learning.rollout import EpisodeTask, RolloutWorker

    worker = RolloutWorker(load_config(tmp_path / "tiny.toml"))
    try:
        data = worker.run(EpisodeTask(0, None, 0.05, 0))
    finally:
        worker.close()
    assert len(data.steps) == 20 and sum(step.steps for step in data.steps) == 80
    np.testing.assert_array_equal(np.array([step.interval.acted for step in data.steps]), stored_mask)
    np.testing.assert_allclose(np.array([step.interval.macro_action for step in data.steps]), stored_action, atol=1e-6)


def test_rollout_workers_of_a_run_killed_while_they_start_end_with_it(tmp_path):
    """A training run killed outright (SIGKILL) while its rollout workers still start up (they import torch
    and the simulation: seconds): they see their parent gone and end within a second."""
    config = tmp_path / "tiny.toml"
    config.write_text(TINY)
    process = subprocess.Popen(
        [sys.executable, "-m", "mach3_sumo.cli", "train", "--config", str(config), "--quiet", "--eval-every", "0",
         "--steps", "2000", "--workers", "2", "--out", str(tmp_path / "run")],
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
    )  # fmt: skip
    deadline = time.monotonic() + 300
    workers: list[int] = []
    while len(workers) < 2 and time.monotonic() < deadline and process.poll() is None:
        workers = workers_of(process.pid)
        time.sleep(0.02)
    assert len(workers) == 2, "the run ended before its workers were seen"
    process.send_signal(signal.SIGKILL)
    killed = time.monotonic()
    process.wait(timeout=60)
    lived = seconds_until_gone(workers, since=killed)
    assert not any(alive(pid) for pid in workers)
    assert lived < ORPHAN_LIFETIME, f"the rollout workers outlived their killed parent by {lived:.1f} s"


def test_a_checkpoint_of_another_observation_layout_is_refused(tmp_path):
    train(tmp_path, tmp_path / "run", "--steps", "80")
    data = torch.load(tmp_path / "run" / "checkpoint.pt", weights_only=False)
    data["observation_layout"] = "something else, 12 entries"
    torch.save(data, tmp_path / "other.pt")
    result = cli(
        "evaluate", "--policy", "mach3", "--checkpoint", str(tmp_path / "other.pt"), "--out", str(tmp_path / "e")
    )
    assert result.returncode == 2 and "observation layout" in result.stderr
    assert len(result.stderr.strip().splitlines()) == 1
    (tmp_path / "junk.pt").write_bytes(b"not a checkpoint")
    junk = cli("evaluate", "--policy", "mach3", "--checkpoint", str(tmp_path / "junk.pt"), "--out", str(tmp_path / "f"))
    assert junk.returncode == 2 and "not a mach3-sumo checkpoint" in junk.stderr
    # the ablations ship for the intersection only
    missing = cli("evaluate", "--net", "roundabout", "--policy", "omega1", "--out", str(tmp_path / "g"))
    assert missing.returncode == 2 and "--checkpoint" in missing.stderr and "ships" in missing.stderr
    other_method = cli(
        "evaluate",
        "--policy",
        "hrl-itd3",
        "--checkpoint",
        str(tmp_path / "run" / "checkpoint.pt"),
        "--out",
        str(tmp_path / "h"),
    )
    assert other_method.returncode == 2 and "holds a mach3 policy" in other_method.stderr
    (tmp_path / "run" / "replay.npz").unlink()  # a resume without its replay buffer is refused, not silent
    no_buffer = cli(
        "train",
        "--config",
        str(tmp_path / "tiny.toml"),
        "--quiet",
        "--steps",
        "200",
        "--out",
        str(tmp_path / "run"),
        "--resume",
    )
    assert no_buffer.returncode == 2 and "replay.npz" in no_buffer.stderr
    before = torch.load(tmp_path / "run" / "checkpoint.pt", weights_only=False)["training"]["counters"]
    refilled = cli(
        "train",
        "--config",
        str(tmp_path / "tiny.toml"),
        "--quiet",
        "--steps",
        "240",
        "--out",
        str(tmp_path / "run"),
        "--resume",
        "--refill",
    )
    assert refilled.returncode == 0, refilled.stderr
    after = torch.load(tmp_path / "run" / "checkpoint.pt", weights_only=False)["training"]["counters"]
    assert after["steps"] >= 240 and after["refill_until"] == before["intervals"] + 20  # warm-up of new data
    assert after["updates"] == before["updates"] + after["intervals"] - after["refill_until"] + 1  # ratio 1 after


def test_a_guided_warm_up_drives_with_the_guide_and_stores_its_macro_actions(tmp_path):
    """With guide = "yield" the warm-up intervals are yield's (its preferred macro-action, or a fallback
    where that had no valid trajectory), and every later interval still stores yield's choice."""
    config = tmp_path / "tiny.toml"
    config.write_text(TINY + 'guide = "yield"\nguide_weight = 1.0\nclone_steps = 30\npretrain_updates = 5\n')
    result = cli(
        "train",
        "--config",
        str(config),
        "--quiet",
        "--eval-every",
        "80",
        "--eval-episodes",
        "1",
        "--steps",
        "160",
        "--workers",
        "0",  # here the actor drives the episode after the warm-up's (a worker gets it before the warm-up ends)
        "--out",
        str(tmp_path / "g"),
    )
    assert result.returncode == 0, result.stderr
    with np.load(tmp_path / "g" / "replay.npz") as replay:
        mask, action, guide = replay["mask"], replay["action"], replay["guide_action"]
    warmup = mask[:20]
    assert warmup.any() and (guide[:20][warmup][:, 0] == 0.5).all()  # yield keeps the lane
    same = np.isclose(action[:20][warmup], guide[:20][warmup]).all(-1)
    assert same.all()  # the stored choice is the alternative the planner took
    later = mask[20:]
    assert later.any() and (guide[20:][later][:, 0] == 0.5).all()
    assert not np.isclose(action[20:][later], guide[20:][later]).all()  # the actor drives after the warm-up
    log = pd.read_csv(tmp_path / "g" / "train.csv")
    assert np.isfinite(log["loss_clone"].iloc[-1])
    counters = torch.load(tmp_path / "g" / "checkpoint.pt", weights_only=False)["training"]["counters"]
    assert counters["pretrained"] and counters["updates"] == 5 + counters["intervals"] - 20 + 1
    # the best evaluated actor is kept apart, with the step count and SR it was evaluated at
    best = torch.load(tmp_path / "g" / "best.pt", weights_only=False)["training"]["counters"]
    evaluated = log.dropna(subset=["eval_SR"])
    assert best["best_eval_SR"] == evaluated["eval_SR"].max()
    assert best["best_steps"] == evaluated.loc[evaluated["eval_SR"].idxmax(), "steps"] == best["steps"]


def test_evaluate_finds_the_shipped_checkpoint_of_the_network_or_of_the_most_similar_one(tmp_path):
    import os
    import shutil

    from mach3_sumo.sim.network import resolve_net

    train(tmp_path, tmp_path / "run", "--steps", "80")
    shipped = tmp_path / "shipped" / "mach3-intersection"
    shipped.mkdir(parents=True)
    shutil.copy(tmp_path / "run" / "checkpoint.pt", shipped / "checkpoint.pt")
    shutil.copy(resolve_net("intersection"), tmp_path / "mycross.net.xml")
    shutil.copy(resolve_net("roundabout"), tmp_path / "myring.net.xml")
    env = {**os.environ, "MACH3_SUMO_CHECKPOINTS": str(tmp_path / "shipped")}
    short = ["--agents", "4", "--horizon", "40", "--episodes", "1", "--quiet", "--policy", "mach3"]

    def evaluate(net, out):
        return subprocess.run(
            [sys.executable, "-m", "mach3_sumo.cli", "evaluate", "--net", net, *short, "--out", str(tmp_path / out)],
            capture_output=True,
            text=True,
            env=env,
        )

    own = evaluate("intersection", "own")
    assert own.returncode == 0, own.stderr
    assert "most similar" not in own.stdout
    manifest = json.loads((tmp_path / "own" / "run.json").read_text())
    assert manifest["checkpoint"] == str((shipped / "checkpoint.pt").resolve())
    similar = evaluate(str(tmp_path / "mycross.net.xml"), "similar")
    assert similar.returncode == 0, similar.stderr
    assert "mach3 on mycross: the shipped checkpoint of the intersection" in similar.stdout
    ring = evaluate(str(tmp_path / "myring.net.xml"), "ring")  # has a roundabout: none ships for it here
    assert ring.returncode == 2 and "no trained mach3 checkpoint ships" in ring.stderr
    assert len(ring.stderr.strip().splitlines()) == 1


def test_a_checkpoint_from_before_a_new_option_resumes_while_the_option_keeps_its_default():
    import copy
    import dataclasses

    from mach3_sumo.config import Config, with_defaults

    current = dataclasses.asdict(Config())
    older = copy.deepcopy(current)
    del older["sim"]["demand"], older["learner"]["guide"]  # written before these options existed
    assert with_defaults(older) == current
    older["sim"]["horizon"] = 5  # a real difference still tells
    assert with_defaults(older) != current


def test_train_without_a_config_trains_the_shipped_recipe_and_says_so(capsys):
    """Every shipped checkpoint was trained with training/configs/guided.toml; the paper's recipe is
    training/configs/paper.toml (the defaults as they are)."""
    from mach3_sumo.cli import build_parser
    from mach3_sumo.commands.train import _config
    from mach3_sumo.config import Config

    shipped = _config(build_parser().parse_args(["train", "--net", "intersection"]))
    assert "recipe: " in capsys.readouterr().out
    assert (shipped.learner.guide, shipped.learner.guide_weight, shipped.learner.actor_lr) == ("yield", 2.0, 1e-4)
    paper = _config(build_parser().parse_args(["train", "--net", "intersection", "--config", str(PAPER_RECIPE)]))
    assert paper.learner == Config().learner


def test_several_runs_train_with_their_own_seeds_and_resume_where_they_stopped(tmp_path):
    """`--runs 2`: run-1 and run-2 with seeds 0 and 1 (other weights); with run-2 gone, as if the session
    ended before it began, `--resume --runs 2` leaves run-1 as it was and trains run-2 from the start."""
    out = tmp_path / "runs"
    train(tmp_path, out, "--steps", "80", "--runs", "2")
    first, second = (torch.load(out / f"run-{k}" / "checkpoint.pt", weights_only=False) for k in (1, 2))
    assert (first["training"]["seed"], second["training"]["seed"]) == (0, 1)
    name = next(iter(first["learner"]["actor"]))
    assert not torch.equal(first["learner"]["actor"][name], second["learner"]["actor"][name])
    before = (out / "run-1" / "checkpoint.pt").read_bytes()
    for part in sorted((out / "run-2").rglob("*"), reverse=True):
        part.unlink() if part.is_file() else part.rmdir()
    (out / "run-2").rmdir()
    result = train(tmp_path, out, "--steps", "80", "--runs", "2", "--resume")
    assert "run 2 of 2, seed 1" in result.stdout
    assert (out / "run-1" / "checkpoint.pt").read_bytes() == before
    again = torch.load(out / "run-2" / "checkpoint.pt", weights_only=False)
    torch.testing.assert_close(again["learner"]["actor"], second["learner"]["actor"])


def test_a_shielded_recipe_ships_its_shield(tmp_path):
    """`shield` and `shield_approach` are in the checkpoint's configuration, so `evaluate` drives the actor
    with them; a checkpoint from before the shield drives without."""
    from mach3_sumo.policy.learned import LearnedHLL

    config = tmp_path / "tiny.toml"
    config.write_text(TINY + 'guide = "yield"\nshield = true\nshield_approach = 3.0\n')
    result = cli("train", "--config", str(config), "--quiet", "--eval-every", "0", "--steps", "160",
                 "--workers", "0", "--out", str(tmp_path / "s"))  # fmt: skip
    assert result.returncode == 0, result.stderr
    assert LearnedHLL(tmp_path / "s" / "checkpoint.pt").shield.approach == 3.0
    assert LearnedHLL(SHIPPED / "mach3-intersection" / "checkpoint.pt").shield is None
