"""`mach3-sumo train`: collect planning intervals with the actor (plus exploration noise) through the array
interface, learn with the cooperative TD3 update, evaluate now and then under the evaluation protocol,
write a CSV log and atomic checkpoints, and resume a killed run exactly.

Seeds: training episode e uses SUMO seed TRAIN_SEED_START + e (1,000,000 upwards); the periodic evaluation
uses seeds 0, 1, ... (those of `evaluate`), so the two never overlap. Training episodes are cut at the
horizon (a truncation, bootstrapped); evaluation episodes drain as `evaluate`'s do, in the same SUMO
(libsumo runs one simulation per process).

Files in the output folder: `checkpoint.pt` (self-describing: method, configuration, observation layout,
network, version, commit, weights, optimisers, counters, random states), `replay.npz` (the replay buffer,
for an exact resume; not meant for git), `train.csv` (one row per log period) and the same rows as
TensorBoard scalars in `tensorboard/` (`tensorboard --logdir OUT/tensorboard`). A checkpoint without its
buffer (a committed one) continues with `refill`: the buffer starts empty and learning waits for
`warmup_intervals` new intervals collected by the restored actor, so such a resume is not exact.
"""

from __future__ import annotations

import collections
import dataclasses
import time
from pathlib import Path

import numpy as np
import pandas as pd
import torch
from torch.utils.tensorboard import SummaryWriter
from tqdm import tqdm

from ..config import Config, ConfigError, with_defaults
from ..env.arrays import TRAIN_SEED_START, Mach3ArrayEnv
from ..episodes import run_hll_episode
from ..io import atomic_write_text
from ..policy.learned import with_fallbacks
from ..results.kpi import episode_kpis
from ..results.writer import check_out_dir
from . import checkpoint
from .buffer import IntervalBuffer
from .curves import plot_training
from .rollout import GUIDE_HLLS, EpisodeTask, ProcessRollouts, RayRollouts, Step, choose, training_env
from .td3 import Mach3Learner

COUNTERS = ("steps", "intervals", "transitions", "episodes", "updates", "wall_s", "update_credit")


class _ActorHLL:
    """The learner's current actor as an HLL (deterministic), for the periodic evaluation."""

    name = "actor"

    def __init__(self, learner: Mach3Learner):
        self.learner = learner

    def macro_actions(self, observation, previous, world):
        return with_fallbacks(self.learner.act(observation), world.speed[world.slots], world.vehicle.max_speed)


def train(
    config: Config,
    out_dir: str | Path,
    steps: int,
    seed: int = 0,
    resume: bool = False,
    overwrite: bool = False,
    refill: bool = False,
    eval_every: int = 20_000,
    eval_episodes: int = 2,
    log_every: int = 2_000,
    checkpoint_every: int = 20_000,
    progress: bool = True,
    workers: int = 0,
    ray_address: str | None = None,
) -> pd.DataFrame:
    """Train for `steps` primitive simulation steps in all (counting those of a resumed run) and return the
    log. `eval_every`, `log_every` (a row of train.csv) and `checkpoint_every` (checkpoint and replay buffer,
    which grows to about 1.7 GB with 40 slots) are in primitive steps; eval_every 0 switches the evaluation
    off. The replay buffer, the log and then the checkpoint are written, so the checkpoint is the commit
    point: a resume checks that the buffer belongs to it and drops the log rows past it.

    `workers` 0 collects in this process, taking turns with the learner interval by interval; N >= 1 runs
    N rollout processes (or, with `ray_address`, N Ray actors) that collect whole episodes while the
    learner learns (the two give different runs; processes and Ray actors the same one for the same N)."""
    if log_every < 1 or checkpoint_every < 1 or eval_every < 0:
        raise ConfigError("train: log_every and checkpoint_every must be >= 1 step, eval_every >= 0")
    if workers < 0 or (ray_address and workers < 1):
        raise ConfigError(f"--workers {workers}: must be >= 0 (>= 1 with --ray)")
    out = Path(out_dir)
    check_out_dir(out)
    ckpt, replay, log_file = out / "checkpoint.pt", out / "replay.npz", out / "train.csv"
    if ckpt.exists() and not (resume or overwrite):
        raise ConfigError(
            f"--out {out}: holds a training run already (give --resume to continue it or --overwrite to start again)"
        )
    if resume and not ckpt.exists():
        raise ConfigError(f"--resume: {out} holds no checkpoint.pt")
    torch.set_num_threads(1)  # the other core runs SUMO
    env = training_env(config)
    learner = Mach3Learner(config.learner, seed)
    guide = GUIDE_HLLS[config.learner.guide]() if config.learner.guide != "none" else None
    buffer = IntervalBuffer(config.learner.buffer_intervals, env.n_slots)
    rng = np.random.default_rng(seed)
    count = dict.fromkeys(COUNTERS, 0)
    rows: list[dict] = []
    in_flight: collections.deque[EpisodeTask] = collections.deque()
    if resume:
        data = checkpoint.load(ckpt)
        if with_defaults(data["config"]) != dataclasses.asdict(config) or data["training"]["seed"] != seed:
            env.close()
            raise ConfigError(f"--resume: {ckpt} was trained with another configuration or seed")
        learner.load_state_dict(data["learner"])
        if data["network_sha256"] != checkpoint.file_sha256(env.sim.network.path):
            env.close()
            raise ConfigError(f"--resume: {ckpt} was trained on another version of {env.sim.network.path}")
        count.update(data["training"]["counters"])
        if data["training"].get("workers", 0) != workers:
            env.close()
            raise ConfigError(
                f"--workers {workers}: {ckpt} was trained with --workers {data['training'].get('workers', 0)} "
                "(the number of episodes in flight shapes the run)"
            )
        in_flight.extend(EpisodeTask(**task) for task in data["training"].get("in_flight", []))
        rng.bit_generator.state = data["training"]["rng"]
        torch.set_rng_state(data["training"]["torch_rng"])
        try:
            tag = buffer.load(replay)
        except (OSError, ValueError, KeyError):
            tag = None
        if tag != count["intervals"] and refill:
            # an empty buffer refills with the restored actor (exploring) before learning goes on
            buffer = IntervalBuffer(config.learner.buffer_intervals, env.n_slots)
            count["refill_until"] = count["intervals"] + config.learner.warmup_intervals
        elif tag != count["intervals"]:
            env.close()
            raise ConfigError(
                f"--resume: {replay} is missing or does not belong to {ckpt} (killed while saving?); "
                "--refill continues with a refilled buffer, --overwrite starts again"
            )
        if log_file.exists():
            rows = [r for r in pd.read_csv(log_file).to_dict("records") if r["steps"] <= count["steps"]]
    description = checkpoint.describe(config, env.sim.network)
    title = f"{config.learner.method} on {env.sim.network.name}: evaluation on seeds 0-{eval_episodes - 1}"
    # TensorBoard: a resume drops the events past the checkpoint, as it drops those rows of train.csv
    writer = SummaryWriter(str(out / "tensorboard"), purge_step=count["steps"] + 1 if resume else None)
    recent: list[str] = list(count.pop("recent", []))
    bar = tqdm(
        total=steps,
        initial=min(count["steps"], steps),
        unit="step",
        disable=not progress,
        leave=False,
        desc=f"train {config.learner.method} on {env.sim.network.name}",
    )
    started = time.perf_counter() - count["wall_s"]
    next_log = (count["steps"] // log_every + 1) * log_every
    next_checkpoint = (count["steps"] // checkpoint_every + 1) * checkpoint_every
    count.setdefault("next_episode", count["episodes"])
    next_eval = count.get("next_eval") or ((count["steps"] // eval_every + 1) * eval_every if eval_every else None)
    losses = None

    def training_state() -> dict:
        count["wall_s"] = time.perf_counter() - started
        count["next_eval"] = next_eval
        return {
            "seed": seed,
            "counters": {**count, "recent": list(recent)},
            "workers": workers,
            "in_flight": [task._asdict() for task in in_flight],
            "rng": rng.bit_generator.state,
            "torch_rng": torch.get_rng_state(),
        }

    def save() -> None:
        buffer.save(replay, tag=count["intervals"])
        atomic_write_text(log_file, pd.DataFrame(rows).to_csv(index=False))
        if rows:
            plot_training(pd.DataFrame(rows), out / "curve.png", title)
        checkpoint.save(ckpt, description, learner.state_dict(), training_state())

    def learn(step: Step) -> None:
        """Store one interval, count it, and learn: the clone and pre-training once the warm-up is full,
        then `updates_per_interval` updates per interval."""
        nonlocal losses, recent
        buffer.add(step.observation, step.state, step.interval, step.guide_action)
        count["steps"] += step.steps
        count["intervals"] += 1
        count["transitions"] += int(step.interval.acted.sum())
        recent = (recent + [r.outcome for r in step.interval.records])[-200:]
        if count["intervals"] == config.learner.warmup_intervals and not count.get("pretrained"):
            # the actor clones the guide, then the critics learn its values, before it drives
            learner.set_actor_lr(config.learner.clone_lr)
            for _ in range(config.learner.clone_steps):
                count["clone_loss"] = learner.clone_step(buffer.sample(config.learner.clone_intervals, rng))
            learner.set_actor_lr(config.learner.actor_lr)
            for _ in range(config.learner.pretrain_updates):
                losses = learner.update(buffer.sample(config.learner.batch_intervals, rng), rng, True)
                count["updates"] += 1
            count["pretrained"] = True
        if count["intervals"] >= max(config.learner.warmup_intervals, count.get("refill_until", 0)):
            count["update_credit"] += config.learner.updates_per_interval
            while count["update_credit"] >= 1.0:
                losses = learner.update(buffer.sample(config.learner.batch_intervals, rng), rng)
                if losses.actor is not None:
                    count["last_actor_loss"] = losses.actor
                count["updates"] += 1
                count["update_credit"] -= 1.0

    def end_episode() -> None:
        """Count the episode; log, evaluate and checkpoint when due."""
        nonlocal next_eval, next_log, next_checkpoint
        count["episodes"] += 1
        row = _log_row(count, started, recent, losses)
        if next_eval is not None and count["steps"] >= next_eval:
            next_eval += eval_every
            row.update(_evaluate(env, learner, eval_episodes))
            if row["eval_SR"] > count.get("best_eval_SR", -1.0):
                # the best actor so far by the periodic evaluation (a few seeds: a noisy pick), kept
                # without its replay buffer
                count["best_eval_SR"], count["best_steps"] = row["eval_SR"], count["steps"]
                checkpoint.save(out / "best.pt", description, learner.state_dict(), training_state())
        if count["steps"] >= next_log or count["steps"] >= steps or "eval_SR" in row:
            next_log = (count["steps"] // log_every + 1) * log_every
            rows.append(row)
            for key, value in row.items():
                if key != "steps" and np.isfinite(value):
                    writer.add_scalar(f"train/{key}", value, row["steps"])
            writer.flush()
            bar.set_postfix(
                SR=f"{row['recent_SR']:.0f}%", CR=f"{row['recent_CR']:.0f}%", upd_s=f"{row['updates_per_s']:.1f}"
            )
            atomic_write_text(log_file, pd.DataFrame(rows).to_csv(index=False))
        if count["steps"] >= next_checkpoint or count["steps"] >= steps:
            next_checkpoint = (count["steps"] // checkpoint_every + 1) * checkpoint_every
            save()

    def act(observation: np.ndarray) -> np.ndarray:
        return learner.act(observation)

    rollouts = None
    try:
        if not workers:  # collection and learning take turns, interval by interval, in this process
            while count["steps"] < steps:  # whole episodes: every checkpoint falls between two
                decision = env.reset(TRAIN_SEED_START + count["episodes"])
                while not decision.done:
                    actor = act if count["intervals"] >= config.learner.warmup_intervals else None
                    u, guide_action = choose(env, decision, guide, actor, config.learner.exploration_noise, rng)
                    before = env.sim.step_count
                    interval, next_decision = env.step(u)
                    taken = env.sim.step_count - before
                    learn(Step(decision.observation, decision.state, interval, guide_action, taken))
                    decision = next_decision
                    bar.update(taken)
                end_episode()
        else:
            # `workers` episodes in flight, each collected with the actor as it was when the episode was
            # sent out; the next one leaves as soon as one comes back, before the learner learns from it.
            # The episodes in flight are part of the checkpoint (as tasks), also those still out when the
            # budget is reached, so a resumed or a longer run goes on exactly as one run would.
            rollouts = RayRollouts(ray_address, config, workers) if ray_address else ProcessRollouts(config, workers)
            for task in in_flight:
                rollouts.submit(task)

            def dispatch() -> None:
                while len(in_flight) < workers:
                    warm = count["intervals"] < config.learner.warmup_intervals
                    weights = None if warm else {k: v.detach().clone() for k, v in learner.actor.state_dict().items()}
                    task = EpisodeTask(count["next_episode"], weights, config.learner.exploration_noise, seed)
                    rollouts.submit(task)
                    in_flight.append(task)
                    count["next_episode"] += 1

            dispatch()
            while count["steps"] < steps:
                data = rollouts.result(in_flight.popleft().episode)
                dispatch()
                for step in data.steps:
                    learn(step)
                bar.update(sum(step.steps for step in data.steps))
                end_episode()
    finally:
        if rollouts is not None:
            rollouts.close()
        bar.close()
        writer.close()
        env.close()
    return pd.DataFrame(rows)


def _log_row(count: dict, started: float, recent: list[str], losses) -> dict:
    wall = time.perf_counter() - started
    outcomes = np.array(recent) if recent else np.array(["none"])
    return {
        **{k: count[k] for k in ("steps", "intervals", "transitions", "episodes", "updates")},
        "wall_s": round(wall, 3),
        "steps_per_s": count["steps"] / max(wall, 1e-9),
        "updates_per_s": count["updates"] / max(wall, 1e-9),
        "recent_SR": 100.0 * float(np.mean(outcomes == "success")),
        "recent_CR": 100.0 * float(np.mean(outcomes == "collision")),
        "loss_local": losses.local if losses else np.nan,
        "loss_global": losses.global_ if losses else np.nan,
        "loss_actor": count.get("last_actor_loss", np.nan),
        "loss_clone": count.get("clone_loss", np.nan),
    }


def _evaluate(env: Mach3ArrayEnv, learner: Mach3Learner, episodes: int) -> dict:
    """The actor on evaluation seeds 0 .. episodes - 1, drained as `evaluate` does: mean SR and CR."""
    kpis = [
        episode_kpis(
            pd.DataFrame([r.__dict__ for r in run_hll_episode(env, _ActorHLL(learner), seed, drain=True)]),
            env.sim.step_count,
        )
        for seed in range(episodes)
    ]
    return {"eval_SR": float(np.mean([k["SR"] for k in kpis])), "eval_CR": float(np.mean([k["CR"] for k in kpis]))}
