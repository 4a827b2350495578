"""Rollout workers: a training episode collected in a worker process is the one collected here for the same
task (episode number, actor weights, noise, run seed), a worker that dies is replaced and its episode run
again alike, and a worker's start-up error comes back with its first task."""

from __future__ import annotations

import dataclasses
import os
import signal

import numpy as np
import pytest
import torch
from conftest import TINY_TRAINING

from mach3_sumo.config import load_config
from mach3_sumo.learning.rollout import EpisodeData, EpisodeTask, ProcessRollouts, RolloutWorker
from mach3_sumo.policy.actor import Actor


@pytest.fixture(scope="module")
def config(tmp_path_factory):
    """4 AVs on the intersection, cut at 80 steps: 20 planning intervals of 4 steps."""
    path = tmp_path_factory.mktemp("rollout") / "tiny.toml"
    path.write_text(TINY_TRAINING)
    return load_config(path)


def actor_weights(seed: int) -> dict:
    torch.manual_seed(seed)
    return Actor(32).state_dict()  # [learner] hidden = 32


def as_plain(data: EpisodeData) -> dict:
    """Everything an episode gives the learner, as nested plain values (NaN equal to NaN when compared)."""
    steps = []
    for step in data.steps:
        interval = step.interval._asdict()
        interval["records"] = [dataclasses.asdict(record) for record in interval["records"]]
        steps.append({**step._asdict(), "interval": interval})
    return {"episode": data.episode, "steps": steps}


def collected_here(config, tasks: list[EpisodeTask]) -> list[EpisodeData]:
    worker = RolloutWorker(config)
    try:
        return [worker.run(task) for task in tasks]
    finally:
        worker.close()


def test_a_worker_process_collects_the_episodes_collected_here_and_a_dead_worker_is_replaced(config, capfd):
    tasks = [
        EpisodeTask(3, actor_weights(0), 0.05, 11),  # the actor drives, with exploration noise
        EpisodeTask(4, None, 0.05, 11),  # the warm-up: uniform random macro-actions
        EpisodeTask(5, actor_weights(1), 0.2, 12),
    ]
    here = collected_here(config, tasks)
    for data, task in zip(here, tasks, strict=True):
        assert data.episode == task.episode
        assert len(data.steps) == 20 and sum(step.steps for step in data.steps) == 80  # cut at the horizon
        assert all(step.guide_action is None for step in data.steps)  # [learner] guide = "none"
        assert any(step.interval.acted.any() for step in data.steps)
    actions = [np.concatenate([s.interval.macro_action[s.interval.acted] for s in d.steps]) for d in here]
    assert not np.array_equal(actions[0], actions[2])  # another actor, another episode: the test can tell

    rollouts = ProcessRollouts(config, 1)
    try:
        rollouts.submit(tasks[0])
        (process,) = rollouts._pool._processes.values()
        os.kill(process.pid, signal.SIGKILL)  # the worker dies before it has given its episode
        np.testing.assert_equal(as_plain(rollouts.result(3)), as_plain(here[0]))
        assert "a rollout worker died; its episodes run again" in capfd.readouterr().err
        assert process.pid not in rollouts._pool._processes  # a new process ran it
        for task in tasks[1:]:
            rollouts.submit(task)
        for data, task in zip(here[1:], tasks[1:], strict=True):
            np.testing.assert_equal(as_plain(rollouts.result(task.episode)), as_plain(data))
    finally:
        rollouts.close()


def test_a_workers_start_up_error_comes_back_with_its_first_task(config, tmp_path):
    missing = tmp_path / "gone.net.xml"
    broken = dataclasses.replace(config, sim=dataclasses.replace(config.sim, net=str(missing)))
    rollouts = ProcessRollouts(broken, 1)
    try:
        rollouts.submit(EpisodeTask(0, None, 0.05, 0))
        with pytest.raises(ValueError) as error:
            rollouts.result(0)
        assert str(missing) in str(error.value) and "\n" not in str(error.value)
    finally:
        rollouts.close()
