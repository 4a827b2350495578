"""`mach3-sumo train`: learn a cooperative HLL (MACH3, HRL-ITD3, ablations)."""

from __future__ import annotations

import argparse
import dataclasses
from pathlib import Path

from .common import add_scenario_options, build_config, folder, integer, mode, positive_int, scenario_overrides

DEFAULT_WORKERS = 1
"""`--workers` of a new run: on two cores one rollout process collects while the learner learns."""
SHIPPED_RECIPE = "guided.toml"
"""The recipe every shipped checkpoint was trained with (in training/configs/): `train`'s default without
--config. The paper's own recipe (the defaults of mach3_sumo.config) is training/configs/paper.toml."""


def register(commands) -> None:
    """Add `train` to the sub-parsers `commands`."""
    from ..config import METHODS

    parser = commands.add_parser("train", help="learn a cooperative HLL (MACH3, HRL-ITD3, ablations)")
    parser.set_defaults(func=cmd_train)
    add_scenario_options(parser)
    parser.add_argument("--method", choices=METHODS, help="learning method [default: mach3, or [learner] method]")
    parser.add_argument(
        "--steps",
        type=positive_int,
        default=200_000,
        help="primitive simulation steps to train for in all, counting a resumed run's "
        "(whole episodes: it stops at the first episode end past it) [default: 200000]",
    )
    parser.add_argument("--seed", type=integer, default=0, help="seed of the networks and exploration [default: 0]")
    parser.add_argument(
        "--runs",
        type=positive_int,
        default=1,
        help="independent training runs, one after the other, seeds --seed, --seed + 1, ..., into --out/run-1, "
        "run-2, ... (1: into --out itself) [default: 1]",
    )
    parser.add_argument(
        "--out", type=folder, help="folder for checkpoint.pt, replay.npz, train.csv [default: training/runs/METHOD-NET]"
    )
    parser.add_argument(
        "--eval-every",
        type=integer,
        default=20_000,
        dest="eval_every",
        help="steps between evaluations on the validation seeds 900000.. (0: none) [default: 20000]",
    )
    parser.add_argument(
        "--eval-episodes",
        type=positive_int,
        default=2,
        dest="eval_episodes",
        help="episodes per evaluation [default: 2]",
    )
    _add_worker_options(parser)


def _add_worker_options(parser: argparse.ArgumentParser) -> None:
    parser.add_argument(
        "--workers",
        type=integer,
        help="rollout processes collecting whole episodes (one SUMO each) while the learner learns; 0: "
        f"collection and learning take turns in this process [default: {DEFAULT_WORKERS}, 0 with --gui; with "
        "--resume the run's own]",
    )
    parser.add_argument(
        "--ray",
        metavar="auto|ADDRESS",
        help="run the rollout workers as --workers Ray actors (at least 1), one SUMO each "
        "(pip install 'mach3-sumo[ray]')",
    )
    parser.add_argument("--quiet", action="store_true", help="no progress bar")
    again = parser.add_mutually_exclusive_group()
    again.add_argument("--overwrite", action="store_true", help="start again in an --out that holds a run")
    again.add_argument("--resume", action="store_true", help="continue the run in --out from its checkpoint")
    parser.add_argument(
        "--refill",
        action="store_true",
        help="with --resume: a checkpoint without its replay.npz "
        "goes on with an empty buffer, refilled by the restored actor before learning resumes",
    )


def cmd_train(args: argparse.Namespace) -> int:
    """Train for --steps, checkpointing into --out; print where the run ended."""
    from ..learning.train import Schedule, Trainer

    config = _config(args)
    _check(args)
    net = config.sim.net[: -len(".net.xml")] if config.sim.net.endswith(".net.xml") else config.sim.net
    out = args.out or Path("training") / "runs" / f"{config.learner.method}-{Path(net).name}"
    schedule = Schedule(eval_every=args.eval_every, eval_episodes=args.eval_episodes)
    for k in range(args.runs):
        run_out = out / f"run-{k + 1}" if args.runs > 1 else out
        # resuming several runs: those after the first that had not started yet start now
        unstarted = k > 0 and mode(args) == "resume" and not (run_out / "checkpoint.pt").exists()
        workers = _workers(args, None if unstarted else run_out)
        trainer = Trainer(config, run_out, args.seed + k, schedule, workers, args.ray, progress=not args.quiet)
        last = trainer.run(args.steps, "new" if unstarted else mode(args), refill=args.refill).iloc[-1]
        run = f" (run {k + 1} of {args.runs}, seed {args.seed + k})" if args.runs > 1 else ""
        print(
            f"{config.learner.method} on {net}{run}: {int(last['steps'])} steps, {int(last['intervals'])} planning "
            f"intervals, {int(last['transitions'])} agent transitions, {int(last['updates'])} updates in "
            f"{last['wall_s']:.0f} s; recent SR {last['recent_SR']:.1f} %, CR {last['recent_CR']:.1f} %"
        )
        print(f"wrote {run_out / 'checkpoint.pt'}, {run_out / 'train.csv'}, {run_out / 'replay.npz'}")
    return 0


def _config(args: argparse.Namespace):
    """The run's Config, --method in its [learner] table; without --config the shipped recipe (said)."""
    from ..config import ConfigError
    from ..sim.network import data_dir

    recipe = args.config
    if recipe is None:
        recipe = data_dir("training") / "configs" / SHIPPED_RECIPE
        if not recipe.is_file():
            raise ConfigError(f"train: the shipped recipe {recipe} is not here (a checkout has it); give --config")
        print(f"recipe: {recipe}, as the shipped checkpoints (the paper's: --config training/configs/paper.toml)")
    config = build_config(recipe, **scenario_overrides(args))
    if args.method is not None:
        config = dataclasses.replace(config, learner=dataclasses.replace(config.learner, method=args.method))
    return config


def _check(args: argparse.Namespace) -> None:
    """The options that go together; ConfigError otherwise."""
    from ..config import ConfigError

    if args.refill and not args.resume:
        raise ConfigError("--refill: only with --resume")
    if args.eval_every < 0:
        raise ConfigError(f"--eval-every: must be >= 0 steps, not {args.eval_every}")
    if args.workers is not None and args.workers < 0:
        raise ConfigError(f"--workers: must be >= 0, not {args.workers}")
    if args.gui and (args.workers or args.ray):
        raise ConfigError("--gui: not with --workers or --ray (the episodes run in other processes)")


def _workers(args: argparse.Namespace, resumed: Path | None) -> int:
    """Rollout workers of a run: --workers (at least one with --ray), else those of the run in `resumed`
    (with --resume), else DEFAULT_WORKERS (0 with --gui)."""
    workers = args.workers
    if workers is None and args.resume and resumed is not None and (resumed / "checkpoint.pt").is_file():
        from ..policy.actor import load

        workers = load(resumed / "checkpoint.pt").get("training", {}).get("workers", 0)
    if workers is None:
        workers = 0 if args.gui else DEFAULT_WORKERS
    return max(1, workers) if args.ray else workers
