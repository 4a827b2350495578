"""`mach3-sumo render`: one episode drawn top-down (headless) as a GIF, an MP4 or a folder of PNG frames."""

from __future__ import annotations

import argparse
from pathlib import Path

from .common import (
    DEFAULT_POLICY,
    add_scenario_options,
    build_config,
    check_seeds,
    folder,
    integer,
    positive_float,
    positive_int,
    scenario_overrides,
    shipped,
)


def register(commands) -> None:
    """Add `render` to the sub-parsers `commands`."""
    from ..policy.registry import names

    parser = commands.add_parser(
        "render", help="draw one episode top-down (headless): a GIF, an MP4 or a folder of PNG frames"
    )
    parser.set_defaults(func=cmd_render)
    add_scenario_options(parser)
    parser.add_argument("--policy", help=f"one of {', '.join(names())} [default: {DEFAULT_POLICY}]")
    parser.add_argument("--checkpoint", type=Path, help="weights of a learned policy (a file written by train)")
    parser.add_argument("--seed", type=integer, default=0, help="the episode's seed, as evaluate's [default: 0]")
    parser.add_argument(
        "--every", type=positive_int, default=4, help="primitive steps per frame (an HLL decides every 4) [default: 4]"
    )
    parser.add_argument(
        "--fps", type=positive_float, default=10.0, help="frames per second of a GIF or MP4 [default: 10]"
    )
    parser.add_argument(
        "--out", type=folder, default=Path("results/episode.gif"), help="NAME.gif, NAME.mp4, or a folder for PNG frames"
    )


def cmd_render(args: argparse.Namespace) -> int:
    """Run the episode, recording its frames, then draw them into --out."""
    from ..policy.registry import make_policy
    from ..runs.render import draw, output_kind, record

    output_kind(args.out)  # an MP4 without ffmpeg is refused before the episode runs
    check_seeds(args.seed, 1)
    name = args.policy or DEFAULT_POLICY
    config = build_config(args.config, **scenario_overrides(args))
    policy = make_policy(name, args.checkpoint or shipped(name, config.sim.net))
    frames, outcomes, network = record(config, policy, args.seed, args.every)
    title = f"{name} on {network.name}, seed {args.seed}: AVs coloured by their outcome"
    count = draw(frames, outcomes, network, args.out, title, args.fps)
    print(f"wrote {args.out} ({count} frames, one every {args.every} steps of {config.sim.step_length} s)")
    return 0
