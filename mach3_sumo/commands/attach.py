"""`mach3-sumo attach`: join the user's running SUMO (started with --remote-port PORT --num-clients K) and
drive some of its vehicles as AVs."""

from __future__ import annotations

import argparse
import dataclasses
from pathlib import Path

from .common import (
    DEFAULT_POLICY,
    SCENARIO_AV_MAX_STEPS,
    build_config,
    folder,
    integer,
    port,
    positive_int,
    share,
    shipped,
)


def register(commands) -> None:
    """Add `attach` to the sub-parsers `commands`."""
    parser = commands.add_parser(
        "attach",
        help="join your running SUMO (started with --remote-port PORT --num-clients K) and drive some of its "
        "vehicles as AVs",
    )
    parser.set_defaults(func=cmd_attach)
    parser.add_argument("--port", type=port, required=True, help="SUMO's --remote-port (1-65535)")
    parser.add_argument("--host", default="127.0.0.1", help="where SUMO runs [default: 127.0.0.1]")
    parser.add_argument(
        "--order", type=positive_int, default=1, help="our TraCI client order among SUMO's clients [default: 1]"
    )
    chosen = parser.add_mutually_exclusive_group(required=True)
    chosen.add_argument("--av-type", dest="av_type", metavar="TYPE", help="vehicles of this vType become AVs")
    chosen.add_argument(
        "--av-share", type=share, dest="av_share", metavar="FRACTION", help="this share of the passenger cars does"
    )
    where = parser.add_mutually_exclusive_group(required=True)
    where.add_argument(
        "--sumocfg", type=Path, help="the scenario SUMO runs: its network and the routes of its vehicles"
    )
    where.add_argument(
        "--net", help="the network SUMO runs, bundled or a .net.xml path (then only fringe-to-fringe routes are known)"
    )
    parser.add_argument("--policy", default=DEFAULT_POLICY, help=f"HLL or sumo [default: {DEFAULT_POLICY}]")
    parser.add_argument("--checkpoint", type=Path, help="weights of a learned --policy (default: the shipped one)")
    parser.add_argument("--steps", type=positive_int, help="SUMO steps to drive for [default: until SUMO's end]")
    parser.add_argument("--seed", type=integer, default=0, help="seed of --av-share's draw [default: 0]")
    parser.add_argument("--agents", type=positive_int, help="AVs that can drive at once [default: 64]")
    parser.add_argument("--config", type=Path, help="TOML file with [sim], [planner], [tracker] tables")
    parser.add_argument("--out", type=folder, required=True, help="folder for vehicles.csv, episodes.csv, summary.csv")
    parser.add_argument("--overwrite", action="store_true", help="replace the results already in --out")


def cmd_attach(args: argparse.Namespace) -> int:
    """Drive the chosen vehicles of the running SUMO until it ends (or --steps); write their KPIs."""
    from ..policy.registry import make_policy
    from ..results.kpi import format_summary
    from ..runs.attach import attach
    from ..sim.network import resolve_net
    from ..sim.scenario import read_scenario

    net = str(read_scenario(args.sumocfg).net_file) if args.sumocfg is not None else str(resolve_net(args.net))
    # no av_type, av_share: the AVs are chosen by the attachment (a .sumocfg is not needed)
    config = build_config(
        args.config, net=net, agents=args.agents, sumocfg=str(args.sumocfg) if args.sumocfg is not None else None
    )
    sim = dataclasses.replace(
        config.sim,
        av_max_steps=SCENARIO_AV_MAX_STEPS,
        agents=args.agents or config.sim.agents,
    )
    config = dataclasses.replace(config, sim=sim)
    checkpoint = args.checkpoint or shipped(args.policy, config.sim.net)
    policy = make_policy(args.policy, checkpoint)
    writer = attach(
        config, policy, args.policy, checkpoint, args.port, args.host, args.order, args.steps, args.out,
        seed=args.seed, overwrite=args.overwrite, av_type=args.av_type, av_share=args.av_share,
    )  # fmt: skip
    print(format_summary(writer.summary()))
    print(f"wrote {args.out / 'vehicles.csv'}, episodes.csv, summary.csv, run.json")
    return 0
