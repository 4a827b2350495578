"""`mach3-sumo bench`: speed measured against baselines run alongside (co-simulation, stack, training,
attachment)."""

from __future__ import annotations

import argparse
from pathlib import Path

from .common import folder, integer, positive_int, shipped


def register(commands) -> None:
    """Add `bench` to the sub-parsers `commands`."""
    parser = commands.add_parser("bench", help="measure speed against baselines run alongside")
    parser.set_defaults(func=cmd_bench)
    parser.add_argument(
        "--part",
        choices=("cosim", "stack", "train", "attach", "all"),
        default="all",
        help="cosim: co-simulation vs bare SUMO; stack: HLL/MLL/LLL latency and the whole "
        "stack; train: collection and learning of train; attach: a user's scenario over TraCI against embedded; "
        "all: every part [default: all]",
    )
    parser.add_argument(
        "--hll", default="cruise", help="HLL for --part stack: cruise, yield or a learned policy [default: cruise]"
    )
    parser.add_argument("--checkpoint", type=Path, help="weights of a learned --hll (default: the shipped one)")
    parser.add_argument(
        "--out", type=folder, help="--part stack: also write the per-layer latency table (Markdown) beside the paper's"
    )
    parser.add_argument("--net", default="roundabout", help="network [default: roundabout]")
    parser.add_argument("--agents", type=positive_int, default=40, help="AVs [default: 40]")
    parser.add_argument("--steps", type=positive_int, default=1000, help="steps per repetition [default: 1000]")
    parser.add_argument("--repeats", type=positive_int, default=3, help="repetitions [default: 3]")
    parser.add_argument(
        "--train-episodes",
        type=integer,
        default=5,
        help="--part train: episodes of `train` end to end per setting, the first a warm-up (0: skip, else at "
        "least 2) [default: 5]",
    )


def cmd_bench(args: argparse.Namespace) -> int:
    """Run the parts of --part in turn, each printing its table."""
    from ..bench.attach import bench_attach
    from ..bench.cosim import bench_cosim
    from ..bench.stack import bench_interaction, bench_stack
    from ..bench.train import bench_train

    if args.part in ("cosim", "all"):
        bench_cosim(args.net, args.agents, args.steps, args.repeats)
    if args.part in ("stack", "all"):
        bench_stack(args.net, args.agents, args.steps, _hll(args), args.out)
        bench_interaction(args.net, args.agents, args.steps, _hll(args))
    if args.part in ("train", "all"):
        if args.train_episodes < 0 or args.train_episodes == 1:
            from ..config import ConfigError

            raise ConfigError(
                f"--train-episodes: must be 0 or at least 2 (a warm-up, then learning), not {args.train_episodes}"
            )
        bench_train(args.net, args.agents, episodes=args.train_episodes)
    if args.part in ("attach", "all"):
        bench_attach(args.net, args.steps)
    return 0


def _hll(args: argparse.Namespace):
    """The high-level policy of --hll (its shipped checkpoint unless --checkpoint); ConfigError for another."""
    from ..policy.registry import is_hierarchical, make_policy

    hll = make_policy(args.hll, args.checkpoint or shipped(args.hll, args.net))
    if not is_hierarchical(hll):
        from ..config import ConfigError

        raise ConfigError(f"--hll {args.hll}: not a high-level policy (give cruise, yield or a learned one)")
    return hll
