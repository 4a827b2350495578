"""`mach3-sumo sweep`: zero-shot scalability (Fig. 2), each policy's KPIs against the number of AVs -> CSV,
PNG."""

from __future__ import annotations

import argparse
from pathlib import Path

from .common import (
    DEFAULT_EPISODES,
    DEFAULT_POLICY,
    add_again_options,
    build_config,
    check_seeds,
    checkpoint_owner,
    folder,
    integer,
    mode,
    policy_file,
    positive_int,
    shipped,
)


def register(commands) -> None:
    """Add `sweep` to the sub-parsers `commands`."""
    parser = commands.add_parser(
        "sweep", help="zero-shot scalability (Fig. 2): each policy's KPIs against the number of AVs -> CSV, PNG"
    )
    parser.set_defaults(func=cmd_sweep)
    parser.add_argument("--net", default="roundabout", help="bundled network or .net.xml path [default: roundabout]")
    parser.add_argument("--agents", required=True, help="AV counts: START:STOP:STEP, both ends included, or a list")
    parser.add_argument(
        "--policy", nargs="+", action="extend", help=f"one or more policies [default: {DEFAULT_POLICY}]"
    )
    parser.add_argument("--checkpoint", type=Path, help="weights of the one learned policy given")
    parser.add_argument(
        "--episodes", type=positive_int, default=DEFAULT_EPISODES, help="episodes per policy and count [default: 20]"
    )
    parser.add_argument("--seed", type=integer, default=0, help="seed of the first episode [default: 0]")
    parser.add_argument("--workers", type=positive_int, default=1, help="processes, one SUMO each [default: 1]")
    parser.add_argument("--horizon", type=positive_int, help="insertion horizon in 0.1 s steps [default: 1000]")
    parser.add_argument("--config", type=Path, help="TOML file with [sim], [planner], [tracker], [reward] tables")
    parser.add_argument(
        "--out", type=folder, default=Path("results/sweep"), help="folder of the runs, sweep.csv and sweep.png"
    )
    parser.add_argument("--quiet", action="store_true", help="no progress bar")
    add_again_options(parser, "continue an interrupted sweep in --out (each run after its last episode)")


def cmd_sweep(args: argparse.Namespace) -> int:
    """Run every policy at every AV count of --agents; print and write the table and the plot."""
    from ..policy.registry import make_policy
    from ..runs.sweep import parse_agents, sweep

    agents = parse_agents(args.agents)
    check_seeds(args.seed, args.episodes)
    names = tuple(dict.fromkeys(args.policy or [DEFAULT_POLICY]))
    checkpoints = checkpoint_owner(names, args.checkpoint)
    policies = []
    for name in names:
        checkpoint = checkpoints.get(name) or shipped(name, args.net)
        policies.append((name, make_policy(name, checkpoint), policy_file(checkpoint)))
    config = build_config(args.config, net=args.net, horizon=args.horizon)  # the AV counts are the sweep's
    table = sweep(
        config,
        policies,
        agents,
        args.episodes,
        args.seed,
        args.out,
        progress=not args.quiet,
        mode=mode(args),
        workers=args.workers,
    )
    columns = ["policy", "agents", "SR avg", "SR std", "CR avg", "TR avg"]
    print(table[columns].to_string(index=False, float_format=lambda v: f"{v:.2f}"))
    print(f"wrote {args.out / 'sweep.csv'}, {args.out / 'sweep.png'} and one folder per policy and AV count")
    return 0
