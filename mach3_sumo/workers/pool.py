"""Episodes spread over worker processes (`evaluate --workers N`): one SUMO and the policy per process,
results handed back in episode order, so the tables are those of a serial run."""

from __future__ import annotations

import atexit
import multiprocessing
import sys
from concurrent.futures import FIRST_COMPLETED, Future, ProcessPoolExecutor, wait
from concurrent.futures.process import BrokenProcessPool
from typing import Iterator

from ..config import Config
from ..episodes import MAX_ATTEMPTS, EpisodeResult, EpisodeRunner, EvaluationError, Progress
from .processes import watched

_worker: EpisodeRunner | None = None
_worker_error: BaseException | None = None


def _start_worker(config: Config, policy_name: str, checkpoint: str | None) -> None:
    """Initializer of a worker process (through `processes.watched`: it watches its parent and leaves Ctrl-C
    to the main process first): one SUMO and the policy, kept for every episode it is given. An error here
    (SUMO would not start, ...) is raised again with the first episode, so that it reaches the user as it
    is rather than as a dead worker."""
    global _worker, _worker_error
    try:
        from ..policy.registry import make_policy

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
    progress: Progress | None = None,
) -> Iterator[EpisodeResult]:
    """The episodes of `seeds`, in that order: run by `runner` here (workers = 1), or spread over `workers`
    processes (one SUMO each, at most one episode each at a time) and handed back in order, so the tables
    are those of a serial run. When a worker process dies, the pool is started again and the episodes that
    had not come back run again (each counted once); an episode that was running when its worker died
    MAX_ATTEMPTS times ends the run with EvaluationError. Closing the generator stops the workers."""
    if workers <= 1:
        for seed in seeds:
            result = runner.run(seed, progress)
            if progress is not None:  # counted once run, as from the workers
                progress.episode_done()
            yield result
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
            **watched(_start_worker, config, policy_name, checkpoint),
        )
        running: dict[Future, int] = {}
        finished = False
        try:
            while queue or running:
                broken = False
                while queue and len(running) < workers:
                    k = queue.pop(0)
                    attempts[k] += 1
                    if attempts[k] > MAX_ATTEMPTS:
                        raise EvaluationError(
                            f"episode with seed {seeds[k]}: its worker process died {MAX_ATTEMPTS} times; giving up"
                        )
                    try:
                        running[pool.submit(_worker_episode, seeds[k])] = k
                    except BrokenProcessPool:  # a worker died since the last wait: this episode never left
                        attempts[k] -= 1
                        broken = True
                        break
                complete = wait(running, return_when=FIRST_COMPLETED)[0] if running else set()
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
