"""Batch KPI evaluation: episodes of a policy on a network -> vehicles.csv, episodes.csv, summary.csv.

An HLL runs through the array interface (`env.arrays`), the same decision clock, planner and tracker the
environment and training use; a primitive policy (`sumo`, `track`) drives the co-simulation directly.
Episodes follow the co-simulation's protocol: AVs enter during the first `horizon` steps, then the
episode drains until every AV has ended (or the hard cap).
"""

from __future__ import annotations

import atexit
import contextlib
import dataclasses
import multiprocessing
import signal
import sys
from concurrent.futures import FIRST_COMPLETED, Future, ProcessPoolExecutor, wait
from concurrent.futures.process import BrokenProcessPool
from pathlib import Path
from typing import Iterator, NamedTuple

import numpy as np
import pandas as pd
from tqdm import tqdm

from . import __version__
from .config import Config, ConfigError
from .cosim import CoSimulation
from .env.arrays import Mach3ArrayEnv
from .kpi import VehicleRecord
from .policy.registry import is_hierarchical
from .processes import exit_with_parent
from .provenance import file_sha256, git_commit
from .results import ResultWriter
from .sim.bridge import sumo_version
from .takeover import simulation


class _Progress:
    """Steps of the insertion phase on a bar; while an episode drains, the bar says so and counts the AVs
    still driving instead of pretending to know how long it takes."""

    def __init__(self, bar: tqdm | None, horizon: int, label: str):
        self.bar, self.horizon, self.label = bar, horizon, label
        self.shown = 0

    def update(self, sim: CoSimulation) -> None:
        if self.bar is None:
            return
        done = min(sim.step_count, self.horizon)
        if done > self.shown:
            self.bar.update(done - self.shown)
            self.shown = done
        if sim.draining and sim.step_count % 50 == 0:
            self.bar.set_description(f"{self.label}: draining, {int(sim.active.sum())} AVs still driving")

    def episode_done(self) -> None:
        if self.bar is not None:
            self.bar.update(self.horizon - self.shown)
            self.bar.set_description(self.label)
        self.shown = 0


def run_episode(sim: CoSimulation, policy, seed: int, progress: _Progress | None = None) -> list[VehicleRecord]:
    """Reset `sim` with `seed` and drive it with the primitive policy `policy` until the episode is over;
    return every AV's record."""
    sim.reset(seed)
    records: list[VehicleRecord] = []
    while not sim.done:
        steer, accel = policy.act(sim)
        records += sim.step(steer, accel)
        if progress is not None:
            progress.update(sim)
    return records


def run_hll_episode(
    env: Mach3ArrayEnv, hll, seed: int, progress: _Progress | None = None, drain: bool | None = None
) -> list[VehicleRecord]:
    """Reset `env` with `seed` (and `drain`, see `Mach3ArrayEnv.reset`) and let the HLL `hll` decide at every
    decision step until the episode is over; return every AV's record."""
    decision = env.reset(seed, drain)
    records: list[VehicleRecord] = []
    while not decision.done:
        slots = decision.mask.nonzero()[0]
        choice = hll.macro_actions(
            decision.observation[slots], decision.previous_macro_action[slots], env.sim.view(slots)
        )
        u = scatter(choice, env.n_slots, slots)
        interval, decision = env.step(u)
        records += interval.records
        if progress is not None:
            progress.update(env.sim)
    return records


def scatter(choice: np.ndarray, n: int, slots: np.ndarray) -> np.ndarray:
    """Scatter the deciding AVs' macro-actions (M, 2) or (M, K, 2) into slot rows."""
    full = np.zeros((n, *np.shape(choice)[1:]))
    full[slots] = choice
    return full


def kernels_compiled() -> bool:
    """numba has cached the compiled kernels of this installation (the first run compiles them)."""
    return any(Path(__file__).parent.rglob("*.nbi"))


class EpisodeResult(NamedTuple):
    """What one episode gives the tables."""

    records: list[VehicleRecord]
    steps: int
    """The episode's real length [primitive steps]."""
    extra: dict[str, object]
    """Extra columns of its episodes.csv row."""


class EpisodeRunner:
    """One SUMO and one policy that run episodes by seed: in this process, or in a worker of `run_episodes`.
    An episode depends on its seed only (the co-simulation is reset), so any process gives the same one. A
    learned policy runs torch on one thread in every process, so that its sums are the same everywhere."""

    def __init__(self, config: Config, policy):
        self.policy = policy
        self.hierarchical = is_hierarchical(policy)
        if "torch" in sys.modules:
            import torch

            torch.set_num_threads(1)
        self.env = Mach3ArrayEnv(config) if self.hierarchical else None
        self.sim = self.env.sim if self.hierarchical else simulation(config.sim, sumo_driven=policy.sumo_driven)

    def run(self, seed: int, progress: _Progress | None = None) -> EpisodeResult:
        if self.hierarchical:
            records = run_hll_episode(self.env, self.policy, seed, progress)
        else:
            records = run_episode(self.sim, self.policy, seed, progress)
        extra = {
            "sumo_collision_reports": self.sim.sumo_collision_reports,
            "rear_ended_by_sumo": sum(r.rear_ended for r in records),
        }
        if hasattr(self.sim, "takeover_counts"):  # a user's scenario: which of its vehicles we drove
            extra.update(self.sim.takeover_counts())
        return EpisodeResult(records, self.sim.step_count, extra)

    def close(self) -> None:
        self.sim.close()


MAX_ATTEMPTS = 3
"""Times an episode is started before a run gives up on it (its worker process died each time)."""

_worker: EpisodeRunner | None = None
_worker_error: BaseException | None = None


def _start_worker(config: Config, policy_name: str, checkpoint: str | None) -> None:
    """Initializer of a worker process: one SUMO and the policy, kept for every episode it is given. Ctrl-C
    is the main process's to handle; an error here (SUMO would not start, ...) is raised again with the
    first episode, so that it reaches the user as it is rather than as a dead worker."""
    global _worker, _worker_error
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    exit_with_parent()
    try:
        from .policy.registry import make_policy

        _worker = EpisodeRunner(config, make_policy(policy_name, checkpoint))
        atexit.register(_worker.close)
    except Exception as error:  # noqa: BLE001 - handed to the main process with the first episode
        _worker_error = error


def _worker_episode(seed: int) -> EpisodeResult:
    if _worker_error is not None:
        raise _worker_error
    return _worker.run(seed)


def run_episodes(
    runner: EpisodeRunner,
    config: Config,
    policy_name: str,
    checkpoint: str | None,
    seeds: list[int],
    workers: int = 1,
    progress: _Progress | None = None,
) -> Iterator[EpisodeResult]:
    """The episodes of `seeds`, in that order: run by `runner` here (workers = 1), or spread over `workers`
    processes (one SUMO each, at most one episode each at a time) and handed back in order, so the tables
    are those of a serial run. When a worker process dies, the pool is started again and the episodes that
    had not come back run again (each counted once); an episode that was running when its worker died
    MAX_ATTEMPTS times ends the run with EvaluationError. Closing the generator stops the workers."""
    if workers <= 1:
        for seed in seeds:
            yield runner.run(seed, progress)
            if progress is not None:
                progress.episode_done()
        return
    done: dict[int, EpisodeResult | None] = {}  # None: handed back already
    attempts = dict.fromkeys(range(len(seeds)), 0)
    order = iter(range(len(seeds)))
    next_out = next(order, None)
    context = multiprocessing.get_context("spawn")

    def ready() -> Iterator[EpisodeResult]:
        nonlocal next_out
        while next_out is not None and done.get(next_out) is not None:
            result, done[next_out] = done[next_out], None
            if progress is not None:
                progress.episode_done()
            yield result
            next_out = next(order, None)

    while next_out is not None:
        queue = [k for k in range(len(seeds)) if k not in done]
        pool = ProcessPoolExecutor(
            max_workers=min(workers, len(queue)),
            mp_context=context,
            initializer=_start_worker,
            initargs=(config, policy_name, checkpoint),
        )
        running: dict[Future, int] = {}
        finished = False
        try:
            while queue or running:
                while queue and len(running) < workers:
                    k = queue.pop(0)
                    attempts[k] += 1
                    if attempts[k] > MAX_ATTEMPTS:
                        raise EvaluationError(
                            f"episode with seed {seeds[k]}: its worker process died {MAX_ATTEMPTS} times; giving up"
                        )
                    running[pool.submit(_worker_episode, seeds[k])] = k
                complete, _ = wait(running, return_when=FIRST_COMPLETED)
                broken = False
                for future in complete:
                    k = running.pop(future)
                    try:
                        done[k] = future.result()
                    except BrokenProcessPool:
                        broken = True
                if broken:
                    print(
                        f"mach3-sumo: a worker process died; running the {len(seeds) - len(done)} episodes not "
                        "yet returned again",
                        file=sys.stderr,
                        flush=True,
                    )
                    for future, k in running.items():  # the others died with the pool: not their fault
                        if future.done() and future.exception() is None:
                            done[k] = future.result()
                        else:
                            attempts[k] -= 1
                    break
                yield from ready()
            finished = True
        finally:
            _stop(pool, finished)
        yield from ready()


def _stop(pool: ProcessPoolExecutor, finished: bool) -> None:
    """Shut a pool down; after an error or Ctrl-C, without waiting for the episodes still running."""
    if finished:
        pool.shutdown(wait=True)
        return
    processes = list(getattr(pool, "_processes", {}).values())
    pool.shutdown(wait=False, cancel_futures=True)
    for process in processes:
        if process.is_alive():
            process.terminate()


class EvaluationError(RuntimeError):
    """An evaluation could not finish (a worker process kept dying)."""


def provenance(network_path: Path, checkpoint: str | None) -> dict[str, object]:
    """Where a result comes from: package, git commit of the source tree (None outside a checkout),
    SUMO version, SHA-256 of the network file and of the checkpoint."""
    return {
        "package_version": __version__,
        "git_commit": git_commit(),
        "sumo_version": sumo_version(),
        "network_sha256": file_sha256(network_path),
        "checkpoint_sha256": file_sha256(checkpoint) if checkpoint else None,
    }


def evaluate(
    config: Config,
    policy,
    episodes: int,
    seed: int,
    out_dir: str | Path,
    progress: bool = True,
    mode: str = "new",
    policy_file: str | None = None,
    workers: int = 1,
    ray: str | None = None,
) -> pd.DataFrame:
    """Run `episodes` episodes (episode k with seed + k) of `policy` (an object from `policy.registry`),
    in `workers` processes (or, with `ray` a Ray cluster's address, `workers` Ray actors); the tables in
    `out_dir` are rewritten after every episode (`results`), and are the same for any number of workers.
    `mode` is `new`, `overwrite` or `resume` (go on after the last finished episode of the same run).
    Returns the summary table, whose `attrs["title"]` says what made it."""
    config = dataclasses.replace(config, sim=dataclasses.replace(config.sim, drain=True))
    runner = EpisodeRunner(config, policy)
    sim = runner.sim
    try:
        network_path = sim.network.path.resolve()
        identity = {
            "package_version": __version__,
            "policy": policy.name,
            "seed": seed,
            "agents": sim.n_agents,
            # where SUMO's own outputs go does not make another run (a resume may add or move them), nor
            # where the network file lies (its SHA-256 below is what counts)
            "config": dataclasses.asdict(
                dataclasses.replace(config, sim=dataclasses.replace(config.sim, sumo_output=None, net=sim.network.name))
            ),
        }
        # the files' contents (their SHA-256) make the run, not where they lie: a run moved with its
        # checkout, or resumed from another one, is still the same run
        source = {"checkpoint": policy_file, "network": str(network_path), **provenance(network_path, policy_file)}
        source["sumo_output"] = config.sim.sumo_output
        for key in ("network_sha256", "checkpoint_sha256", "sumo_version"):  # compared on --resume too
            identity[key] = source.pop(key)
        writer = ResultWriter(
            out_dir,
            {
                "network": sim.network.name,
                "policy": policy.name,
                "agents": sim.n_agents,
                "background": config.sim.background,
            },
            identity,
            mode,
            {**source, "seeds": [seed, seed + episodes - 1]},
        )
    except BaseException:
        runner.close()
        raise
    label = f"{policy.name} on {sim.network.name}"
    if config.sim.demand:
        rates = "/".join(f"{rate:g}" for rate in config.sim.demand)
        traffic = f"demand {rates} veh/h per approach, {100 * config.sim.av_share:g} % AVs"
    else:
        traffic = f"{sim.n_agents} AVs"
    title = f"{policy.name} on {sim.network.name}, {traffic}: {episodes} episodes, seeds {seed}-{seed + episodes - 1}"
    if progress and not kernels_compiled():
        print("compiling kernels (once, about a minute)", file=sys.stderr, flush=True)
    if writer.finished > episodes:
        runner.close()
        raise ConfigError(
            f"--resume: {out_dir} holds {writer.finished} finished episodes, more than --episodes {episodes}"
        )
    start = writer.finished
    serial = workers <= 1 and ray is None
    steps_per_episode = config.sim.horizon if serial else 1
    bar = tqdm(
        total=episodes * steps_per_episode,
        initial=start * steps_per_episode,
        unit="step" if serial else "episode",
        desc=label,
        disable=not progress,
        leave=False,
    )
    tracker = _Progress(bar if progress else None, steps_per_episode, label)
    seeds = [seed + episode for episode in range(start, episodes)]
    try:
        if ray is not None:
            from .distributed import run_episodes_ray

            results = run_episodes_ray(ray, config, policy.name, policy_file, seeds, workers)
        else:
            results = run_episodes(runner, config, policy.name, policy_file, seeds, workers, tracker)
        with contextlib.closing(results):  # an error or Ctrl-C here stops the workers too
            for episode, result in zip(range(start, episodes), results, strict=True):
                kpis = writer.add_episode(episode, seed + episode, result.records, result.steps, result.extra)
                bar.set_postfix(episode=episode, SR=f"{kpis['SR']:.1f}%", CR=f"{kpis['CR']:.1f}%")
    finally:
        bar.close()
        runner.close()
    summary = writer.summary()
    summary.attrs["title"] = title
    return summary
