"""Episodes on a Ray cluster (`evaluate --ray auto|ADDRESS`): the same work as `--workers N` processes,
sent to N Ray actors, each holding one SUMO and the policy for every episode it is given (libsumo allows
one simulation per process, and an actor is a process). Results come back in episode order, so the
tables are those of a serial run. An actor that dies (its node lost, killed) is replaced and its episode
runs again, counted once; an episode whose actor died MAX_ATTEMPTS times ends the run.

Ray is an optional extra (`pip install "mach3-sumo[ray]"`); every node needs this package installed in the
same version (the actors import it).
"""

from __future__ import annotations

import sys
from collections.abc import Iterator

from ..config import Config, ConfigError
from ..episodes import MAX_ATTEMPTS, EpisodeResult, EpisodeRunner, EvaluationError, Progress


class _EpisodeActor:
    """One SUMO and one policy in a Ray actor process."""

    def __init__(self, config: Config, policy_name: str, checkpoint: str | None):
        from ..policy.registry import make_policy

        self.runner = EpisodeRunner(config, make_policy(policy_name, checkpoint))

    def run(self, seed: int) -> EpisodeResult:
        return self.runner.run(seed)


def connect(address: str):
    """Join the Ray cluster at `address` (`auto`: the one this machine belongs to); the ray module.
    ConfigError (one line) without Ray or without a cluster there."""
    try:
        import ray
    except ImportError:
        raise ConfigError('--ray: Ray is not installed (pip install "mach3-sumo[ray]")') from None
    if not ray.is_initialized():
        try:
            ray.init(address=address, log_to_driver=False, logging_level="ERROR")
        except (ConnectionError, RuntimeError, ValueError) as error:
            raise ConfigError(f"--ray {address}: no Ray cluster to join ({str(error).splitlines()[0]})") from None
    return ray


def run_episodes_ray(
    address: str,
    config: Config,
    policy_name: str,
    checkpoint: str | None,
    seeds: list[int],
    workers: int,
    progress: Progress | None = None,
) -> Iterator[EpisodeResult]:
    """The episodes of `seeds`, in that order, run by `workers` Ray actors (at most one episode each at a
    time); each is counted on `progress` as it is handed back."""
    ray = connect(address)
    from ray.exceptions import RayActorError

    actor_class = ray.remote(num_cpus=1, max_restarts=0)(_EpisodeActor)
    made = [actor_class.remote(config, policy_name, checkpoint) for _ in range(min(workers, len(seeds)))]
    idle = list(made)
    queue = list(range(len(seeds)))
    attempts = dict.fromkeys(queue, 0)
    running: dict = {}  # object ref -> (episode index, actor)
    done: dict[int, EpisodeResult] = {}
    next_out = 0
    try:
        while next_out < len(seeds):
            while queue and idle:
                k, actor = queue.pop(0), idle.pop()
                attempts[k] += 1
                if attempts[k] > MAX_ATTEMPTS:
                    raise EvaluationError(f"episode with seed {seeds[k]}: its Ray actor died {MAX_ATTEMPTS} times")
                running[actor.run.remote(seeds[k])] = (k, actor)
            ready, _ = ray.wait(list(running), num_returns=1)
            for ref in ready:
                k, actor = running.pop(ref)
                try:
                    done[k] = ray.get(ref)
                    idle.append(actor)
                except RayActorError:
                    print(f"mach3-sumo: a Ray actor died; episode seed {seeds[k]} runs again", file=sys.stderr)
                    queue.insert(0, k)
                    made.append(actor_class.remote(config, policy_name, checkpoint))
                    idle.append(made[-1])
            while next_out in done:
                if progress is not None:
                    progress.episode_done()
                yield done.pop(next_out)
                next_out += 1
    finally:
        for actor in made:
            ray.kill(actor)
