"""`bench --part train`: today's training recipe beside the faster one, in the same run: the learner's
updates timed apart from collection, then `train` end to end."""

from __future__ import annotations

import dataclasses
import time
from typing import NamedTuple

import numpy as np

from ..config import Config, ConfigError, load_config


class Setting(NamedTuple):
    """A way to train: a recipe in training/configs/ and `train --workers`."""

    label: str
    recipe: str
    workers: int


TODAY = Setting("today: guided.toml, --workers 0", "guided.toml", 0)
"""How the shipped checkpoints were trained (hidden 256, one critic update per planning interval)."""
SETTINGS = (
    TODAY,
    Setting("guided.toml, --workers 1", "guided.toml", 1),
    Setting("new: guided-fast.toml, --workers 1", "guided-fast.toml", 1),
)


def recipe_config(recipe: str, net: str, agents: int, method: str) -> Config:
    """The Config of `recipe` (a file in training/configs/) on `net` with `agents` AVs, `method` learning;
    ConfigError where the recipe is not here (an installed package has no training/)."""
    from ..sim.network import data_dir

    path = data_dir("training") / "configs" / recipe
    if not path.is_file():
        raise ConfigError(f"bench --part train: the recipe {path} is not here (a checkout has it)")
    config = load_config(path, net=net, agents=agents)
    return dataclasses.replace(config, learner=dataclasses.replace(config.learner, method=method))


def bench_train(
    net: str = "roundabout", agents: int = 40, intervals: int = 300, method: str = "mach3", episodes: int = 3
) -> dict:
    """Collection and learning of `train` timed apart, in one process: env planning intervals/s with the
    actor deciding (exploration noise on), then each recipe's critic (+ actor every policy_delay) updates
    on batches from what was collected, and its learner time per collected interval; then (`episodes` > 0)
    `train` end to end in each of SETTINGS."""
    import torch

    torch.set_num_threads(1)
    recipes = {s.recipe: recipe_config(s.recipe, net, agents, method) for s in SETTINGS}
    buffer, per_interval, collected = _collect(recipes[TODAY.recipe], intervals)
    print(
        f"train ({method}) on {net}, {agents} AVs, one process, torch on 1 thread: {collected} intervals "
        f"collected with the actor: {1 / per_interval:.1f} planning intervals/s"
    )
    result = {"intervals_per_s": 1 / per_interval}
    for recipe, config in recipes.items():
        update_s = _time_updates(config, buffer)
        learner_s = update_s * config.learner.updates_per_interval
        c = config.learner
        print(
            f"  {recipe} (hidden {c.hidden}, {c.updates_per_interval:g} critic updates per planning interval, "
            f"batches of {c.batch_intervals} intervals): {1e3 * update_s:.1f} ms per critic update (actor every "
            f"{c.policy_delay}), {1e3 * learner_s:.1f} ms of learning per collected interval: "
            f"{100 * learner_s / (learner_s + per_interval):.0f} % of a training interval in one process"
        )
        result[f"{recipe}_learner_ms_per_interval"] = 1e3 * learner_s
    if episodes:
        result.update(_bench_end_to_end(recipes, episodes))
    return result


def _collect(config: Config, intervals: int):
    """`intervals` planning intervals collected with a fresh actor (exploring) into a buffer: the buffer,
    the seconds per interval, the count."""
    from ..env.arrays import TRAIN_SEED_START, Mach3ArrayEnv
    from ..learning.buffer import IntervalBuffer
    from ..learning.td3 import Mach3Learner

    config = dataclasses.replace(config, sim=dataclasses.replace(config.sim, drain=False))
    env = Mach3ArrayEnv(config)
    learner = Mach3Learner(config.learner)
    buffer = IntervalBuffer(intervals, env.n_slots)
    rng = np.random.default_rng(0)
    collected, env_time = 0, 0.0
    try:
        decision = env.reset(TRAIN_SEED_START)
        while collected < intervals:
            if decision.done:
                decision = env.reset(TRAIN_SEED_START + collected)
            t0 = time.perf_counter()
            u = np.zeros((env.n_slots, 2))
            slots = np.flatnonzero(decision.mask)
            u[slots] = learner.act(decision.observation[slots], config.learner.exploration_noise, rng)
            interval, next_decision = env.step(u)
            env_time += time.perf_counter() - t0
            buffer.add(decision.observation, decision.state, interval)
            decision = next_decision
            collected += 1
    finally:
        env.close()
    return buffer, env_time / collected, collected


def _time_updates(config: Config, buffer) -> float:
    """Seconds per critic update of `config`'s learner (actor updates included every policy_delay)."""
    from ..learning.td3 import Mach3Learner

    learner, rng = Mach3Learner(config.learner), np.random.default_rng(0)
    updates = max(30, config.learner.policy_delay * 10)
    learner.update(buffer.sample(config.learner.batch_intervals, rng), rng)  # warm-up
    t0 = time.perf_counter()
    for _ in range(updates):
        learner.update(buffer.sample(config.learner.batch_intervals, rng), rng)
    return (time.perf_counter() - t0) / updates


def _bench_end_to_end(recipes: dict[str, Config], episodes: int) -> dict:
    """`train` in each of SETTINGS on the same work: `episodes` training episodes, the first a warm-up driven
    by the recipe's guide (no updates), no cloning or pre-training (a one-off at the warm-up's end), no
    evaluation; steps/s over the episodes after the warm-up, while the learner learns."""
    import tempfile

    from ..learning.train import Schedule, Trainer

    rates = {}
    for setting in SETTINGS:
        config = recipes[setting.recipe]
        horizon = config.sim.horizon
        learner = dataclasses.replace(
            config.learner, warmup_intervals=horizon // config.sim.decision_interval, clone_steps=0, pretrain_updates=0
        )
        config = dataclasses.replace(config, learner=learner)
        schedule = Schedule(eval_every=0, log_every=horizon, checkpoint_every=10 * episodes * horizon)
        with tempfile.TemporaryDirectory(prefix="mach3-sumo-bench-") as out:
            log = Trainer(config, out, schedule=schedule, workers=setting.workers, progress=False).run(
                episodes * horizon
            )
        first, last = log.iloc[0], log.iloc[-1]  # the warm-up's end, the run's
        rates[setting] = (last["steps"] - first["steps"]) / (last["wall_s"] - first["wall_s"])
    print(
        f"  train end to end, {episodes} episodes of {horizon} steps, the first a warm-up without updates; "
        "primitive steps/s while learning:"
    )
    for setting, rate in rates.items():
        print(f"    {setting.label}: {rate:.1f} steps/s ({rate / rates[TODAY]:.2f}x today)")
    return {f"steps_per_s[{s.label}]": rate for s, rate in rates.items()}
