"""`mach3-sumo train`: collect planning intervals with the actor (plus exploration noise) through the array
interface, learn with the cooperative TD3 update, evaluate now and then under the evaluation protocol,
write a CSV log and atomic checkpoints, and resume a killed run exactly.

Seeds: training episode e uses SUMO seed TRAIN_SEED_START + e (1,000,000 upwards); the periodic evaluation,
which selects `best.pt`, uses the validation seeds VALIDATION_SEED_START, +1, ... (900,000 upwards), and
`evaluate` takes seeds below those only: a shipped checkpoint is never scored on a seed that chose it.
Training episodes are cut at the horizon (a truncation, bootstrapped); evaluation episodes drain as
`evaluate`'s do, in the same SUMO (libsumo runs one simulation per process).

Files in the output folder: `checkpoint.pt` (self-describing: method, configuration, observation layout,
network, version, commit, weights, optimisers, counters, random states), `replay.npz` (the replay buffer,
for an exact resume; not meant for git), `train.csv` (one row per log period) and the same rows as
TensorBoard scalars in `tensorboard/` (`tensorboard --logdir OUT/tensorboard`). A checkpoint without its
buffer (copied without it) continues with `refill`: the buffer starts empty and learning waits for
`warmup_intervals` new intervals collected by the restored actor, so such a resume is not exact.
"""

from __future__ import annotations

import collections
import dataclasses
import math
import time
from pathlib import Path

import numpy as np
import pandas as pd
import torch
from torch.utils.tensorboard import SummaryWriter
from tqdm import tqdm

from ..config import Config, ConfigError, with_defaults
from ..env.arrays import TRAIN_SEED_START, VALIDATION_SEED_START, Mach3ArrayEnv
from ..episodes import run_hll_episode
from ..io import atomic_write_text
from ..policy.actor import load as load_checkpoint
from ..policy.learned import ActorHLL, Shield
from ..results.folder import check_out_dir
from ..results.kpi import episode_kpis
from . import checkpoint
from .buffer import IntervalBuffer
from .curves import plot_training
from .rollout import GUIDE_HLLS, EpisodeTask, ProcessRollouts, RayRollouts, Step, choose, training_env
from .td3 import Mach3Learner

RECENT_OUTCOMES = 200
"""Outcomes of the last AVs that the log's recent SR and CR are taken over."""


@dataclasses.dataclass
class Counters:
    """What a run has done so far (all counted across resumes)."""

    steps: int = 0
    """Primitive simulation steps collected."""
    intervals: int = 0
    """Planning intervals stored."""
    transitions: int = 0
    """Agent transitions stored (acting AVs summed over the intervals)."""
    episodes: int = 0
    """Training episodes finished."""
    updates: int = 0
    """Critic updates."""
    wall_s: float = 0.0
    """Wall time [s]."""
    update_credit: float = 0.0
    """Updates owed at `updates_per_interval` below one per interval (the fraction carried over)."""


@dataclasses.dataclass
class TrainingState:
    """The counters, and the marks and flags that steer a run: all of it goes into the checkpoint, flat (the
    layout of the checkpoint's `training.counters`, which older checkpoints share)."""

    counters: Counters = dataclasses.field(default_factory=Counters)
    next_episode: int = 0
    """Number of the next training episode to send to a worker."""
    next_eval: int | None = None
    """Step count of the next periodic evaluation (None: off)."""
    pretrained: bool = False
    """The clone and the critics' pre-training are done."""
    refill_until: int = 0
    """Learning waits until this many intervals (a resume that refills an empty buffer)."""
    best_eval_SR: float = -1.0
    """Best periodic evaluation SR so far [%] (`best.pt`)."""
    best_steps: int = -1
    """Step count of that evaluation."""
    clone_loss: float = math.nan
    last_actor_loss: float = math.nan
    recent: list[str] = dataclasses.field(default_factory=list)
    """Outcomes of the last RECENT_OUTCOMES AVs."""

    def to_checkpoint(self) -> dict:
        """The flat dict stored as the checkpoint's `training.counters`."""
        flat = {**dataclasses.asdict(self.counters), **dataclasses.asdict(self)}
        del flat["counters"]
        return flat

    @classmethod
    def from_checkpoint(cls, flat: dict) -> TrainingState:
        """Read `to_checkpoint`'s dict, or an older checkpoint's (keys it lacks keep their defaults)."""
        counters = {f.name: flat[f.name] for f in dataclasses.fields(Counters) if f.name in flat}
        marks = {f.name: flat[f.name] for f in dataclasses.fields(cls) if f.name != "counters" and f.name in flat}
        state = cls(Counters(**counters), **marks)
        state.next_episode = flat.get("next_episode", state.counters.episodes)
        state.recent = list(state.recent)
        return state


@dataclasses.dataclass(frozen=True)
class Schedule:
    """When a run logs, evaluates and checkpoints [primitive steps]."""

    eval_every: int = 20_000
    """Periodic evaluation every this many steps; 0 switches it off."""
    eval_episodes: int = 2
    """Episodes per periodic evaluation (validation seeds VALIDATION_SEED_START, +1, ...)."""
    log_every: int = 2_000
    """A row of train.csv every this many steps."""
    checkpoint_every: int = 20_000
    """Checkpoint and replay buffer (about 1.7 GB with 40 slots) every this many steps."""

    def check(self) -> Schedule:
        if self.log_every < 1 or self.checkpoint_every < 1 or self.eval_every < 0:
            raise ConfigError("train: log_every and checkpoint_every must be >= 1 step, eval_every >= 0")
        return self


class Trainer:
    """One training run in `out_dir`. The replay buffer, the log and then the checkpoint are written, so the
    checkpoint is the commit point: a resume checks that the buffer belongs to it and drops the log rows
    past it.

    `workers` 0 collects in this process, taking turns with the learner interval by interval; N >= 1 runs
    N rollout processes (or, with `ray_address`, N Ray actors) that collect whole episodes while the
    learner learns (the two give different runs; processes and Ray actors the same one for the same N)."""

    def __init__(
        self,
        config: Config,
        out_dir: str | Path,
        seed: int = 0,
        schedule: Schedule = Schedule(),
        workers: int = 0,
        ray_address: str | None = None,
        progress: bool = True,
    ):
        self.schedule = schedule.check()
        if workers < 0 or (ray_address and workers < 1):
            raise ConfigError(f"--workers {workers}: must be >= 0 (>= 1 with --ray)")
        self.config, self.seed, self.workers, self.ray_address = config, seed, workers, ray_address
        self.progress = progress
        self.out = Path(out_dir)
        self.ckpt, self.replay, self.log_file = (
            self.out / "checkpoint.pt",
            self.out / "replay.npz",
            self.out / "train.csv",
        )

    def run(self, steps: int, mode: str = "new", refill: bool = False) -> pd.DataFrame:
        """Train until `steps` primitive steps in all; `mode` "new", "overwrite" or "resume"."""
        self._check_out(mode)
        torch.set_num_threads(1)  # the other core runs SUMO
        learner_config = self.config.learner
        self.env = training_env(self.config)
        self.writer = self.bar = rollouts = None
        try:
            self.learner = Mach3Learner(learner_config, self.seed)
            self.guide = GUIDE_HLLS[learner_config.guide]() if learner_config.guide != "none" else None
            self.shield = Shield.of(dataclasses.asdict(learner_config))
            self.buffer = IntervalBuffer(learner_config.buffer_intervals, self.env.n_slots)
            self.rng = np.random.default_rng(self.seed)
            self.state, self.rows, self.losses = TrainingState(), [], None
            self.in_flight: collections.deque[EpisodeTask] = collections.deque()
            if mode == "resume":
                self._resume(refill)
            self._start(steps, resuming=mode == "resume")
            if not self.workers:
                self._collect_here(steps)
            else:
                rollouts = self._rollouts()
                self._collect_with_workers(steps, rollouts)
        finally:
            for part in (rollouts, self.bar, self.writer, self.env):
                if part is not None:
                    part.close()
        return pd.DataFrame(self.rows)

    def _check_out(self, mode: str) -> None:
        check_out_dir(self.out)
        if self.ckpt.exists() and mode == "new":
            raise ConfigError(
                f"--out {self.out}: holds a training run already (give --resume to continue it or --overwrite to "
                "start again)"
            )
        if mode == "resume" and not self.ckpt.exists():
            raise ConfigError(f"--resume: {self.out} holds no checkpoint.pt")

    def _resume(self, refill: bool) -> None:
        """Restore the learner, counters, episodes in flight, random states and replay buffer of the checkpoint
        (ConfigError where it belongs to another run), and the log rows up to it."""
        data, ckpt = load_checkpoint(self.ckpt), self.ckpt
        training = data["training"]
        if data.get("kind") == checkpoint.ACTOR_ONLY:
            raise ConfigError(
                f"--resume: {ckpt} holds the actor alone (a shipped or best.pt checkpoint); resume from the "
                "checkpoint.pt of a training run"
            )
        if with_defaults(data["config"]) != dataclasses.asdict(self.config) or training["seed"] != self.seed:
            raise ConfigError(f"--resume: {ckpt} was trained with another configuration or seed")
        self.learner.load_state_dict(data["learner"])
        if data["network_sha256"] != checkpoint.file_sha256(self.env.sim.network.path):
            raise ConfigError(f"--resume: {ckpt} was trained on another version of {self.env.sim.network.path}")
        self.state = TrainingState.from_checkpoint(training["counters"])
        if training.get("workers", 0) != self.workers:
            raise ConfigError(
                f"--workers {self.workers}: {ckpt} was trained with --workers {training.get('workers', 0)} "
                "(the number of episodes in flight shapes the run)"
            )
        self.in_flight.extend(EpisodeTask(**task) for task in training.get("in_flight", []))
        self.rng.bit_generator.state = training["rng"]
        torch.set_rng_state(training["torch_rng"])
        self._restore_buffer(refill)
        if self.log_file.exists():
            rows = pd.read_csv(self.log_file).to_dict("records")
            self.rows = [r for r in rows if r["steps"] <= self.state.counters.steps]

    def _restore_buffer(self, refill: bool) -> None:
        try:
            tag = self.buffer.load(self.replay)
        except (OSError, ValueError, KeyError):
            tag = None
        intervals = self.state.counters.intervals
        if tag != intervals and refill:
            # an empty buffer refills with the restored actor (exploring) before learning goes on
            self.buffer = IntervalBuffer(self.config.learner.buffer_intervals, self.env.n_slots)
            self.state.refill_until = intervals + self.config.learner.warmup_intervals
        elif tag != intervals:
            raise ConfigError(
                f"--resume: {self.replay} is missing or does not belong to {self.ckpt} (killed while saving?); "
                "--refill continues with a refilled buffer, --overwrite starts again"
            )

    def _start(self, steps: int, resuming: bool) -> None:
        """The run's description, TensorBoard writer, progress bar, clock and next log, checkpoint and
        evaluation marks."""
        schedule, counters, method = self.schedule, self.state.counters, self.config.learner.method
        network = self.env.sim.network
        seeds = [VALIDATION_SEED_START, VALIDATION_SEED_START + schedule.eval_episodes - 1]
        self.description = {**checkpoint.describe(self.config, network), "selection_seeds": seeds}
        self.title = f"{method} on {network.name}: validation on seeds {seeds[0]}-{seeds[1]}"
        # TensorBoard: a resume drops the events past the checkpoint, as it drops those rows of train.csv
        self.writer = SummaryWriter(str(self.out / "tensorboard"), purge_step=counters.steps + 1 if resuming else None)
        self.bar = tqdm(
            total=steps,
            initial=min(counters.steps, steps),
            unit="step",
            disable=not self.progress,
            leave=False,
            desc=f"train {method} on {network.name}",
        )
        self.steps = steps
        self.started = time.perf_counter() - counters.wall_s
        self.next_log = _next_multiple(counters.steps, schedule.log_every)
        self.next_checkpoint = _next_multiple(counters.steps, schedule.checkpoint_every)
        if not self.state.next_eval:
            self.state.next_eval = _next_multiple(counters.steps, schedule.eval_every) if schedule.eval_every else None

    def _collect_here(self, steps: int) -> None:
        """Collection and learning take turns, interval by interval, in this process; whole episodes, so that
        every checkpoint falls between two."""
        env, learner_config, counters = self.env, self.config.learner, self.state.counters
        while counters.steps < steps:
            decision = env.reset(TRAIN_SEED_START + counters.episodes)
            while not decision.done:
                actor = self.learner.act if counters.intervals >= learner_config.warmup_intervals else None
                u, guide_action = choose(
                    env, decision, self.guide, actor, learner_config.exploration_noise, self.rng, self.shield
                )
                before = env.sim.step_count
                interval, next_decision = env.step(u)
                taken = env.sim.step_count - before
                self._learn(Step(decision.observation, decision.state, interval, guide_action, taken))
                decision = next_decision
                self.bar.update(taken)
            self._end_episode()

    def _rollouts(self) -> ProcessRollouts | RayRollouts:
        if self.ray_address:
            return RayRollouts(self.ray_address, self.config, self.workers)
        return ProcessRollouts(self.config, self.workers)

    def _collect_with_workers(self, steps: int, rollouts: ProcessRollouts | RayRollouts) -> None:
        """`workers` episodes in flight, each collected with the actor as it was when the episode was sent out;
        the next one leaves as soon as one comes back, before the learner learns from it. The episodes in
        flight are part of the checkpoint (as tasks), also those still out when the budget is reached, so a
        resumed or a longer run goes on exactly as one run would."""
        for task in self.in_flight:
            rollouts.submit(task)
        self._dispatch(rollouts)
        while self.state.counters.steps < steps:
            data = rollouts.result(self.in_flight.popleft().episode)
            self._dispatch(rollouts)
            for step in data.steps:
                self._learn(step)
            self.bar.update(sum(step.steps for step in data.steps))
            self._end_episode()

    def _dispatch(self, rollouts: ProcessRollouts | RayRollouts) -> None:
        """Send out episodes until `workers` are in flight (the actor's weights at this moment; none while the
        warm-up drives)."""
        while len(self.in_flight) < self.workers:
            warm = self.state.counters.intervals < self.config.learner.warmup_intervals
            weights = None if warm else {k: v.detach().clone() for k, v in self.learner.actor.state_dict().items()}
            task = EpisodeTask(self.state.next_episode, weights, self.config.learner.exploration_noise, self.seed)
            rollouts.submit(task)
            self.in_flight.append(task)
            self.state.next_episode += 1

    def _learn(self, step: Step) -> None:
        """Store one interval, count it, and learn: the clone and pre-training once the warm-up is full,
        then `updates_per_interval` updates per interval."""
        learner_config, state, counters = self.config.learner, self.state, self.state.counters
        self.buffer.add(step.observation, step.state, step.interval, step.guide_action)
        counters.steps += step.steps
        counters.intervals += 1
        counters.transitions += int(step.interval.acted.sum())
        state.recent = (state.recent + [r.outcome for r in step.interval.records])[-RECENT_OUTCOMES:]
        if counters.intervals == learner_config.warmup_intervals and not state.pretrained:
            self._pretrain()
        if counters.intervals >= max(learner_config.warmup_intervals, state.refill_until):
            counters.update_credit += learner_config.updates_per_interval
            while counters.update_credit >= 1.0:
                self.losses = self.learner.update(
                    self.buffer.sample(learner_config.batch_intervals, self.rng), self.rng
                )
                if self.losses.actor is not None:
                    state.last_actor_loss = self.losses.actor
                counters.updates += 1
                counters.update_credit -= 1.0

    def _pretrain(self) -> None:
        """The actor clones the guide, then the critics learn its values, before it drives."""
        learner_config, learner = self.config.learner, self.learner
        learner.set_actor_lr(learner_config.clone_lr)
        for _ in range(learner_config.clone_steps):
            self.state.clone_loss = learner.clone_step(self.buffer.sample(learner_config.clone_intervals, self.rng))
        learner.set_actor_lr(learner_config.actor_lr)
        for _ in range(learner_config.pretrain_updates):
            self.losses = learner.update(self.buffer.sample(learner_config.batch_intervals, self.rng), self.rng, True)
            self.state.counters.updates += 1
        self.state.pretrained = True

    def _end_episode(self) -> None:
        """Count the episode; log, evaluate and checkpoint when due."""
        counters, schedule = self.state.counters, self.schedule
        counters.episodes += 1
        row = _log_row(self.state, self.started, self.losses)
        if self.state.next_eval is not None and counters.steps >= self.state.next_eval:
            self.state.next_eval += schedule.eval_every
            # the actor as `evaluate` drives best.pt (portable forward pass, shield), so that a validation SR is
            # the one `evaluate` gives on those seeds
            hll = ActorHLL(self.learner.actor, self.shield)
            row.update(_evaluate(self.env, hll, schedule.eval_episodes))
            if row["eval_SR"] > self.state.best_eval_SR:
                # the best actor so far by the periodic evaluation (a few seeds: a noisy pick), kept alone
                # (what ships: `evaluate` reads it)
                self.state.best_eval_SR, self.state.best_steps = row["eval_SR"], counters.steps
                checkpoint.save_actor(
                    self.out / "best.pt", self.description, self.learner.actor.state_dict(), self._training()
                )
        if counters.steps >= self.next_log or counters.steps >= self.steps or "eval_SR" in row:
            self.next_log = _next_multiple(counters.steps, schedule.log_every)
            self._write_row(row)
        if counters.steps >= self.next_checkpoint or counters.steps >= self.steps:
            self.next_checkpoint = _next_multiple(counters.steps, schedule.checkpoint_every)
            self._save()

    def _write_row(self, row: dict) -> None:
        """A row of train.csv and TensorBoard."""
        self.rows.append(row)
        for key, value in row.items():
            if key != "steps" and np.isfinite(value):
                self.writer.add_scalar(f"train/{key}", value, row["steps"])
        self.writer.flush()
        self.bar.set_postfix(
            SR=f"{row['recent_SR']:.0f}%", CR=f"{row['recent_CR']:.0f}%", upd_s=f"{row['updates_per_s']:.1f}"
        )
        atomic_write_text(self.log_file, pd.DataFrame(self.rows).to_csv(index=False))

    def _training(self) -> dict:
        """The checkpoint's `training` entry: seed, counters and marks, episodes in flight, random states."""
        self.state.counters.wall_s = time.perf_counter() - self.started
        return {
            "seed": self.seed,
            "counters": self.state.to_checkpoint(),
            "workers": self.workers,
            "in_flight": [task._asdict() for task in self.in_flight],
            "rng": self.rng.bit_generator.state,
            "torch_rng": torch.get_rng_state(),
        }

    def _save(self) -> None:
        """Replay buffer, log, curve, then the checkpoint (the commit point)."""
        self.buffer.save(self.replay, tag=self.state.counters.intervals)
        atomic_write_text(self.log_file, pd.DataFrame(self.rows).to_csv(index=False))
        if self.rows:
            plot_training(pd.DataFrame(self.rows), self.out / "curve.png", self.title)
        checkpoint.save(self.ckpt, self.description, self.learner.state_dict(), self._training())


def _next_multiple(steps: int, every: int) -> int:
    """The first multiple of `every` above `steps`."""
    return (steps // every + 1) * every


def _log_row(state: TrainingState, started: float, losses) -> dict:
    wall = time.perf_counter() - started
    counters = state.counters
    outcomes = np.array(state.recent) if state.recent else np.array(["none"])
    return {
        **{k: getattr(counters, k) for k in ("steps", "intervals", "transitions", "episodes", "updates")},
        "wall_s": round(wall, 3),
        "steps_per_s": counters.steps / max(wall, 1e-9),
        "updates_per_s": counters.updates / max(wall, 1e-9),
        "recent_SR": 100.0 * float(np.mean(outcomes == "success")),
        "recent_CR": 100.0 * float(np.mean(outcomes == "collision")),
        "loss_local": losses.local if losses else np.nan,
        "loss_global": losses.global_ if losses else np.nan,
        "loss_actor": state.last_actor_loss,
        "loss_clone": state.clone_loss,
    }


def _evaluate(env: Mach3ArrayEnv, hll: ActorHLL, episodes: int) -> dict:
    """The actor on the validation seeds VALIDATION_SEED_START .. + episodes - 1, drained as `evaluate` does:
    mean SR and CR."""
    kpis = [
        episode_kpis(
            pd.DataFrame([r.__dict__ for r in run_hll_episode(env, hll, seed, drain=True)]),
            env.sim.step_count,
        )
        for seed in range(VALIDATION_SEED_START, VALIDATION_SEED_START + episodes)
    ]
    return {"eval_SR": float(np.mean([k["SR"] for k in kpis])), "eval_CR": float(np.mean([k["CR"] for k in kpis]))}
