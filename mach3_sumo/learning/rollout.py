"""Rollout workers for `train --workers N` and `train --ray`: whole training episodes collected in other
processes (one SUMO each; libsumo allows one simulation per process) for one learner.

A task is self-contained: the episode's number (its SUMO seed is TRAIN_SEED_START + number), the actor's
weights at dispatch (None while the warm-up's guide or uniform random macro-actions drive), the
exploration noise and the run's seed. The worker's exploration draws from a generator seeded with
(run seed, episode number), so a task gives the same episode in any process, and a run that resumes can
dispatch the tasks that were in flight at its checkpoint again (the checkpoint keeps them) and go on exactly.
"""

from __future__ import annotations

import dataclasses
import multiprocessing
import sys
from collections.abc import Callable
from concurrent.futures import Future, ProcessPoolExecutor
from concurrent.futures.process import BrokenProcessPool
from typing import NamedTuple

import numpy as np
import torch

from ..config import Config, ConfigError
from ..env.arrays import TRAIN_SEED_START, Decision, Interval, Mach3ArrayEnv
from ..episodes import MAX_ATTEMPTS, hll_choice, scatter
from ..policy.actor import Actor
from ..policy.learned import Shield, shielded, with_fallbacks
from ..policy.scripted import CruiseHLL, YieldHLL
from ..workers.processes import watched

GUIDE_HLLS = {"yield": YieldHLL, "cruise": CruiseHLL}
"""The scripted HLLs that `LearnerConfig.guide` names."""


class EpisodeTask(NamedTuple):
    """One training episode for a worker."""

    episode: int
    """Training episode number (SUMO seed TRAIN_SEED_START + episode)."""
    actor: dict | None
    """The actor's weights at dispatch; None: the warm-up drives (the guide, else uniform random)."""
    noise: float
    """Gaussian exploration noise of the actor's macro-actions (macro-action units)."""
    seed: int
    """The training run's seed (exploration draws from (seed, episode))."""


class Step(NamedTuple):
    """One planning interval as the learner stores it."""

    observation: np.ndarray
    state: np.ndarray
    interval: Interval
    guide_action: np.ndarray | None
    steps: int
    """Primitive simulation steps the interval took."""


class EpisodeData(NamedTuple):
    episode: int
    steps: list[Step]


def choose(
    env: Mach3ArrayEnv,
    decision: Decision,
    guide,
    actor: Callable[[np.ndarray], np.ndarray] | None,
    noise: float,
    rng: np.random.Generator,
    shield: Shield | None = None,
) -> tuple[np.ndarray, np.ndarray | None]:
    """The joint macro-action (N, 2) for a decision and the guide's (the alternative the planner takes, or
    None without a guide). `actor` None: the warm-up drives (the guide, else uniform random macro-actions);
    else the actor's output plus Gaussian `noise`, with the fallbacks every learned HLL has, and with
    a `shield` the guide's macro-actions where the shield takes over (`LearnerConfig.shield`)."""
    slots = np.flatnonzero(decision.mask)
    guide_action = holds = None
    if guide is not None:  # (M, K, 2): alternatives in order of preference; the one the planner takes is
        # stored (yield's stop, u_nu = 0, is out of reach at speed: it then slows by 3 m/s)
        if shield is not None:  # the guide is yield (LearnerConfig.validate)
            holds, choice = shield.decide(env.sim.view(slots))
        else:
            choice = hll_choice(env, guide, decision)[1]
        guide_action = scatter(env.driver.first_valid(slots, choice), env.n_slots, slots)
    if actor is None:
        if guide is not None:
            return scatter(choice, env.n_slots, slots), guide_action
        u = np.zeros((env.n_slots, 2))
        u[slots] = rng.uniform(0.0, 1.0, (len(slots), 2))
        return u, guide_action
    explored = actor(decision.observation[slots])
    if noise > 0:
        explored = np.clip(explored + rng.normal(0.0, noise, explored.shape), 0.0, 1.0)
    alternatives = with_fallbacks(explored, env.sim.speed[slots], env.sim.vehicle.max_speed)
    if shield is not None:
        alternatives = shielded(holds, choice, alternatives)
    return scatter(alternatives, env.n_slots, slots), guide_action


def training_env(config: Config) -> Mach3ArrayEnv:
    """The environment of training episodes: cut at the horizon (a truncation, bootstrapped)."""
    return Mach3ArrayEnv(dataclasses.replace(config, sim=dataclasses.replace(config.sim, drain=False)))


class RolloutWorker:
    """One SUMO, the guide and a copy of the actor: runs training episodes given as EpisodeTasks."""

    def __init__(self, config: Config):
        torch.set_num_threads(1)
        self.env = training_env(config)
        self.guide = GUIDE_HLLS[config.learner.guide]() if config.learner.guide != "none" else None
        self.actor = Actor(config.learner.hidden)
        self.shield = Shield.of(dataclasses.asdict(config.learner))

    @torch.no_grad()
    def _act(self, observation: np.ndarray) -> np.ndarray:
        return self.actor(torch.as_tensor(observation, dtype=torch.float32)).numpy().astype(np.float64)

    def run(self, task: EpisodeTask) -> EpisodeData:
        rng = np.random.default_rng([task.seed, task.episode])
        if task.actor is not None:
            self.actor.load_state_dict(task.actor)
        actor = self._act if task.actor is not None else None
        steps = []
        decision = self.env.reset(TRAIN_SEED_START + task.episode)
        while not decision.done:
            u, guide_action = choose(self.env, decision, self.guide, actor, task.noise, rng, self.shield)
            before = self.env.sim.step_count
            interval, next_decision = self.env.step(u)
            taken = self.env.sim.step_count - before
            steps.append(Step(decision.observation, decision.state, interval, guide_action, taken))
            decision = next_decision
        return EpisodeData(task.episode, steps)

    def close(self) -> None:
        self.env.close()


_worker: RolloutWorker | None = None
_worker_error: BaseException | None = None


def _start(config: Config) -> None:
    """Initializer of a rollout process, through `workers.processes.watched` (it watches its parent and
    leaves Ctrl-C to the learner first); a start-up error comes back with the first task, as itself."""
    global _worker, _worker_error
    try:
        _worker = RolloutWorker(config)
    except Exception as error:  # noqa: BLE001 - handed to the learner with the first task
        _worker_error = error


def _run(task: EpisodeTask) -> EpisodeData:
    if _worker_error is not None:
        raise _worker_error
    return _worker.run(task)


class ProcessRollouts:
    """`workers` rollout processes (spawned); `submit` a task, `result` waits for it. A process that dies
    takes the pool with it: the pool starts again and the tasks not yet returned are sent again (their
    episodes are the same); a task whose process died MAX_ATTEMPTS times ends the run with ConfigError."""

    def __init__(self, config: Config, workers: int):
        self.config, self.workers = config, workers
        self._pool = self._new_pool()
        self._futures: dict[int, Future] = {}
        self._tasks: dict[int, EpisodeTask] = {}
        self._attempts: dict[int, int] = {}

    def _new_pool(self) -> ProcessPoolExecutor:
        return ProcessPoolExecutor(
            self.workers, mp_context=multiprocessing.get_context("spawn"), **watched(_start, self.config)
        )

    def submit(self, task: EpisodeTask) -> None:
        self._tasks[task.episode] = task
        self._attempts[task.episode] = self._attempts.get(task.episode, 0) + 1
        if self._attempts[task.episode] > MAX_ATTEMPTS:
            raise ConfigError(f"train: the worker of training episode {task.episode} died {MAX_ATTEMPTS} times")
        self._futures[task.episode] = self._pool.submit(_run, task)

    def result(self, episode: int) -> EpisodeData:
        while True:
            try:
                data = self._futures[episode].result()
            except BrokenProcessPool:
                print("mach3-sumo: a rollout worker died; its episodes run again", file=sys.stderr, flush=True)
                self._pool.shutdown(wait=False, cancel_futures=True)
                self._pool = self._new_pool()
                for k in list(self._futures):
                    self.submit(self._tasks[k])
                continue
            del self._futures[episode], self._tasks[episode], self._attempts[episode]
            return data

    def close(self) -> None:
        processes = list(getattr(self._pool, "_processes", {}).values())
        self._pool.shutdown(wait=False, cancel_futures=True)
        for process in processes:
            if process.is_alive():
                process.terminate()


class RayRollouts:
    """The same as ProcessRollouts on a Ray cluster: `workers` Ray actors, one SUMO each (`train --ray`)."""

    def __init__(self, address: str, config: Config, workers: int):
        from ..workers.ray_runner import connect

        self.ray = connect(address)
        from ray.exceptions import RayActorError

        self._died = RayActorError
        self._class = self.ray.remote(num_cpus=1, max_restarts=0)(_RayRolloutWorker)
        self.config = config
        self._actors = [self._class.remote(config) for _ in range(workers)]
        self._next = 0
        self._refs: dict[int, tuple] = {}
        self._attempts: dict[int, int] = {}

    def submit(self, task: EpisodeTask) -> None:
        self._attempts[task.episode] = self._attempts.get(task.episode, 0) + 1
        if self._attempts[task.episode] > MAX_ATTEMPTS:
            raise ConfigError(f"train: the Ray actor of training episode {task.episode} died {MAX_ATTEMPTS} times")
        actor = self._actors[self._next % len(self._actors)]
        self._next += 1
        self._refs[task.episode] = (actor.run.remote(task), actor, task)

    def result(self, episode: int) -> EpisodeData:
        while True:
            ref, actor, task = self._refs[episode]
            try:
                data = self.ray.get(ref)
            except self._died:
                print(f"mach3-sumo: a Ray actor died; training episode {episode} runs again", file=sys.stderr)
                self._actors[self._actors.index(actor)] = self._class.remote(self.config)
                self.submit(task)
                continue
            del self._refs[episode], self._attempts[episode]
            return data

    def close(self) -> None:
        for actor in self._actors:
            self.ray.kill(actor)


class _RayRolloutWorker(RolloutWorker):
    """A RolloutWorker in a Ray actor (a class of its own, so that Ray's decorator leaves ours alone)."""
