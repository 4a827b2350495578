"""`mach3-sumo net`: the bundled networks (`build` rebuilds them, `info` lists a network's routes)."""

from __future__ import annotations

import argparse

from .common import Parser, folder


def register(commands) -> None:
    """Add `net` and its `build` and `info` to the sub-parsers `commands`."""
    parser = commands.add_parser("net", help="bundled networks")
    parser.set_defaults(func=cmd_net)
    net_commands = parser.add_subparsers(dest="net_command", required=True, parser_class=Parser)
    build = net_commands.add_parser("build", help="rebuild the bundled networks and AV routes with netconvert")
    build.add_argument(
        "--out",
        type=folder,
        help="write NAME.net.xml and NAME.rou.xml here instead of the bundled networks/ and routes/ folders",
    )
    info = net_commands.add_parser("info", help="list a network's entry->exit routes")
    info.add_argument("--net", default="roundabout", help="bundled network or .net.xml path")


def cmd_net(args: argparse.Namespace) -> int:
    """`build`: write the bundled networks and routes; `info`: print a network's routes."""
    if args.net_command == "build":
        from ..sim.netbuild import build_all

        for path in build_all(args.out, args.out):
            print(f"wrote {path}")
        return 0
    from ..config import SimConfig
    from ..sim.network import Network, resolve_net

    network = Network(resolve_net(args.net))
    print(f"{network.path}: {len(network.routes)} routes, default {network.default_agents} AVs")
    for i, route in enumerate(network.routes):
        print(f"  {route.id:<24} turn {route.turn:<6} entry lane {route.entry_lane}  {network.paths.length[i]:7.1f} m")
    widths = network.route_lane_widths.values()
    print(f"traffic lights: {len(network.net.getTrafficLights())}, roundabouts: {len(network.net.getRoundabouts())}")
    print(f"lane widths on the routes: {min(widths):g}-{max(widths):g} m")
    sim = SimConfig()
    reach = sim.av_reach
    beyond = network.routes_beyond(reach)
    print(
        f"longest route {network.paths.length.max():.1f} m; an AV covers {reach:.0f} m within --av-max-steps "
        f"{sim.av_max_steps} at {sim.vehicle.max_speed:g} m/s" + (f": {beyond} routes are longer" if beyond else "")
    )
    return 0
