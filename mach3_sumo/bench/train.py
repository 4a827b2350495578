"""`bench --part train`: the learner's collection and learning timed apart, and rollout workers against none."""

from __future__ import annotations

import time

import numpy as np

from ..config import Config, SimConfig


def bench_train(
    net: str = "roundabout", agents: int = 40, intervals: int = 300, method: str = "mach3", episodes: int = 3
) -> dict:
    """Collection and learning of `train` timed apart, in one process: env planning intervals/s and agent
    transitions/s with the actor deciding (exploration noise on), then critic (+ actor every
    policy_delay) updates/s on batches from what was collected, and the learner's share of a training
    interval at replay ratio 1; then (`episodes` > 0) `train` end to end with and without a rollout
    process."""

    import torch

    from ..config import LearnerConfig
    from ..env.arrays import Mach3ArrayEnv
    from ..learning.buffer import IntervalBuffer
    from ..learning.td3 import Mach3Learner

    torch.set_num_threads(1)
    config = Config(sim=SimConfig(net=net, agents=agents, drain=False), learner=LearnerConfig(method=method))
    env = Mach3ArrayEnv(config)
    learner = Mach3Learner(config.learner)
    buffer = IntervalBuffer(intervals, env.n_slots)
    rng = np.random.default_rng(0)
    collected = transitions = 0
    env_time = 0.0
    try:
        decision = env.reset(1_000_000)
        while collected < intervals:
            if decision.done:
                decision = env.reset(1_000_000 + collected)
            t0 = time.perf_counter()
            u = np.zeros((env.n_slots, 2))
            slots = np.flatnonzero(decision.mask)
            u[slots] = learner.act(decision.observation[slots], config.learner.exploration_noise, rng)
            interval, next_decision = env.step(u)
            env_time += time.perf_counter() - t0
            buffer.add(decision.observation, decision.state, interval)
            decision = next_decision
            collected += 1
            transitions += int(interval.acted.sum())
    finally:
        env.close()
    updates = max(30, config.learner.policy_delay * 10)
    learner.update(buffer.sample(config.learner.batch_intervals, rng), rng)  # warm-up
    t0 = time.perf_counter()
    for _ in range(updates):
        learner.update(buffer.sample(config.learner.batch_intervals, rng), rng)
    update_time = (time.perf_counter() - t0) / updates
    per_interval = env_time / collected
    result = {
        "intervals_per_s": collected / env_time,
        "transitions_per_s": transitions / env_time,
        "updates_per_s": 1.0 / update_time,
        "learner_share": update_time / (update_time + per_interval),
    }
    batch = config.learner.batch_intervals
    print(
        f"train ({method}) on {net}, {agents} AVs, one process, torch on 1 thread: {collected} intervals "
        f"collected with the actor, then {updates} updates on batches of {batch} whole intervals"
    )
    print(
        f"  collection: {result['intervals_per_s']:.1f} planning intervals/s, "
        f"{result['transitions_per_s']:.0f} agent transitions/s"
    )
    print(
        f"  learning: {result['updates_per_s']:.1f} updates/s ({1e3 * update_time:.1f} ms per critic update, "
        f"actor every {config.learner.policy_delay}); at replay ratio 1 the learner takes "
        f"{100 * result['learner_share']:.0f} % of a training interval"
    )
    if episodes:
        result.update(_bench_train_workers(config, episodes))
    return result


def _bench_train_workers(config: Config, episodes: int) -> dict:
    """`train` end to end with `--workers 0` (collection and learning take turns in one process) and then
    `--workers 1` (one rollout process collects while the learner learns), on the same work: `episodes`
    training episodes (the first a warm-up of uniform random macro-actions), replay ratio 1, no evaluation."""
    import dataclasses
    import tempfile

    from ..learning.train import Schedule, Trainer

    intervals = config.sim.horizon // config.sim.decision_interval
    learner = dataclasses.replace(config.learner, warmup_intervals=intervals, guide="none")
    config = dataclasses.replace(config, learner=learner)
    steps = episodes * config.sim.horizon
    rates = {}
    for workers in (0, 1):
        with tempfile.TemporaryDirectory(prefix="mach3-sumo-bench-") as out:
            schedule = Schedule(eval_every=0, checkpoint_every=10 * steps)
            log = Trainer(config, out, schedule=schedule, workers=workers, progress=False).run(steps)
        last = log.iloc[-1]
        rates[workers] = (last["steps"] / last["wall_s"], last["updates"] / last["wall_s"], int(last["updates"]))
    print(
        f"  train end to end, {episodes} episodes of {config.sim.horizon} steps ({steps} steps, the first "
        f"episode a warm-up without updates), replay ratio {config.learner.updates_per_interval:g}:"
    )
    for workers, (steps_s, updates_s, updates) in rates.items():
        how = "collection and learning take turns" if workers == 0 else "1 rollout process beside the learner"
        print(f"    --workers {workers} ({how}): {steps_s:.1f} steps/s, {updates_s:.1f} updates/s ({updates} updates)")
    ratio = rates[1][0] / rates[0][0]
    print(f"    --workers 1 / --workers 0: {ratio:.2f}x steps/s")
    return {"workers0_steps_per_s": rates[0][0], "workers1_steps_per_s": rates[1][0], "workers_ratio": ratio}
