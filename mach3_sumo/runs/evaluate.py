"""Batch KPI evaluation: episodes of a policy on a network -> vehicles.csv, episodes.csv, summary.csv
(`mach3-sumo evaluate`), in this process, in worker processes or on a Ray cluster."""

from __future__ import annotations

import contextlib
import dataclasses
import sys
from pathlib import Path

import pandas as pd
from tqdm import tqdm

from .. import __version__
from ..config import Config, ConfigError
from ..episodes import EpisodeRunner, Progress, kernels_compiled
from ..results.provenance import provenance
from ..results.writer import ResultWriter
from ..workers.pool import run_episodes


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
    `out_dir` are rewritten after every episode (`results.writer`), and are the same for any number of workers.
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
        # the validation seeds that chose a learned checkpoint (None: a scripted policy, or a checkpoint from
        # before they were recorded, chosen on seeds 0 .. its eval_episodes - 1)
        source["checkpoint_selection_seeds"] = getattr(policy, "description", {}).get("selection_seeds")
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
    _warn_out_of_reach(config, sim.network)
    if progress and not kernels_compiled():
        print("compiling kernels (once, about a minute)", file=sys.stderr, flush=True)
    if writer.finished > episodes:
        runner.close()
        raise ConfigError(
            f"--resume: {out_dir} holds {writer.finished} finished episodes, more than --episodes {episodes}"
        )
    start = writer.finished
    bar = tqdm(total=episodes, initial=start, unit="episode", desc=label, disable=not progress, leave=False)
    tracker = Progress(bar if progress else None, label)  # a serial run shows its running episode's step too
    seeds = [seed + episode for episode in range(start, episodes)]
    try:
        if ray is not None:
            from ..workers.ray_runner import run_episodes_ray

            results = run_episodes_ray(ray, config, policy.name, policy_file, seeds, workers, tracker)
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
    traffic = _traffic(config, sim.n_agents, [int(row["vehicles"]) for row in writer.episodes])
    summary.attrs["title"] = f"{label}, {traffic}: {episodes} episodes, seeds {seed}-{seed + episodes - 1}"
    return summary


def _traffic(config: Config, slots: int, avs: list[int]) -> str:
    """What drove, for the title: the demand and its share of AVs; the `slots` AVs (driving at once, as in
    the paper's tables); or, in a user's scenario, where `slots` is only a cap, how many vehicles became AVs
    per episode (`avs`, the AVs of each episode)."""
    if config.sim.demand:
        rates = "/".join(f"{rate:g}" for rate in config.sim.demand)
        return f"demand {rates} veh/h per approach, {100 * config.sim.av_share:g} % AVs"
    if config.sim.sumocfg is None:
        return f"{slots} AVs"
    if not avs:
        return f"at most {slots} AVs at a time"
    taken = f"{min(avs)}" if min(avs) == max(avs) else f"{min(avs)}-{max(avs)}"
    return f"{taken} AVs taken over{' per episode' if len(avs) > 1 else ''} (at most {slots} at a time)"


def _warn_out_of_reach(config: Config, network) -> None:
    """Say (stderr, one line) how many routes are longer than an AV can drive within its step limit at its
    speed limit: their AVs can only time out."""
    sim = config.sim
    reach = sim.av_reach
    beyond = network.routes_beyond(reach)
    if beyond:
        print(
            f"mach3-sumo: {beyond} of the {len(network.routes)} routes of {network.name} are longer than an AV "
            f"covers within --av-max-steps {sim.av_max_steps} at {sim.vehicle.max_speed:g} m/s ({reach:.0f} m): "
            "their AVs time out",
            file=sys.stderr,
            flush=True,
        )
