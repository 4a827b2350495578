"""`mach3-sumo`: evaluate policies on SUMO networks, build the bundled networks, benchmark.

Bad input ends with one line on stderr naming the problem and exit code 2, never a traceback.
"""

from __future__ import annotations

import argparse
import dataclasses
import signal
import sys
import threading
from pathlib import Path

from . import __version__

# Everything heavier is imported inside main(), so that Ctrl-C during start-up ends cleanly too.

EXIT_USAGE = 2
DEFAULT_EPISODES = 20
"""Episodes per network and policy of `evaluate`, as the paper's tables."""
DEFAULT_POLICY = "yield"
"""Best of our own controllers until a learned policy ships (SUMO's drivers, `sumo`, are the human
reference, not our controller)."""


class _Parser(argparse.ArgumentParser):
    """argparse with a one-line error (no usage dump)."""

    def error(self, message: str):
        self.exit(EXIT_USAGE, f"{self.prog}: error: {message}\n")


def _positive_int(text: str) -> int:
    value = _int(text)
    if value < 1:
        raise argparse.ArgumentTypeError(f"must be at least 1, not {value}")
    return value


def _int(text: str) -> int:
    try:
        return int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"not an integer: {text!r}") from None


def _float(text: str) -> float:
    try:
        return float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"not a number: {text!r}") from None


def _rate(text: str) -> float:
    value = _float(text)
    if not value >= 0 or value == float("inf"):
        raise argparse.ArgumentTypeError(f"must be a finite number >= 0 veh/h, not {text}")
    return value


def _positive_float(text: str) -> float:
    value = _float(text)
    if not 0 < value < float("inf"):
        raise argparse.ArgumentTypeError(f"must be a finite number > 0, not {text}")
    return value


def _demand(text: str) -> tuple[float, ...]:
    """`600` (veh/h on every approach) or `2400:0.4,0.2,0.2,0.2` (veh/h in all, shared out over the
    approaches in id order) -> rates per approach."""
    total, _, shares = text.partition(":")
    rate = _rate(total)
    if not shares:
        return (rate,)
    try:
        parts = [float(x) for x in shares.split(",")]
    except ValueError:
        raise argparse.ArgumentTypeError(f"shares must be numbers separated by commas, not {shares!r}") from None
    if not all(0 <= x < float("inf") for x in parts) or sum(parts) <= 0:
        raise argparse.ArgumentTypeError(f"shares must be >= 0 with a positive sum, not {shares!r}")
    return tuple(rate * x / sum(parts) for x in parts)


def _share(text: str) -> float:
    value = _float(text)
    if not 0 <= value <= 1:
        raise argparse.ArgumentTypeError(f"must lie in [0, 1], not {text}")
    return value


def _add_scenario_options(parser: argparse.ArgumentParser, several_nets: bool = False) -> None:
    if several_nets:
        parser.add_argument(
            "--net",
            nargs="+",
            action="extend",
            help="bundled networks (roundabout, intersection) or .net.xml paths, one or more [default: roundabout]",
        )
    else:
        parser.add_argument(
            "--net", help="bundled network (roundabout, intersection) or a .net.xml path [default: roundabout]"
        )
    parser.add_argument(
        "--agents", type=_positive_int, help="AVs kept active at once [default: roundabout 40, intersection 30]"
    )
    parser.add_argument(
        "--horizon",
        type=_positive_int,
        help="insertion horizon in 0.1 s steps: AVs enter only before it, then the episode drains [default: 1000]",
    )
    parser.add_argument(
        "--av-max-steps",
        type=_positive_int,
        dest="av_max_steps",
        help="steps an AV may drive before it times out [default: 1000]",
    )
    parser.add_argument(
        "--background", type=_rate, metavar="VEH_PER_HOUR", help="SUMO-driven background traffic per entry [default: 0]"
    )
    parser.add_argument(
        "--background-count",
        type=_int,
        dest="background_count",
        metavar="N",
        help="SUMO-driven cars held in the network at once, each that leaves replaced (mixed traffic) [default: 0]",
    )
    parser.add_argument(
        "--demand",
        type=_demand,
        metavar="VEH_PER_HOUR[:SHARES]",
        help="arrivals instead of a constant AV count: veh/h on every approach, or in all with per-approach "
        "shares (e.g. 2400:0.4,0.2,0.2,0.2, approaches in entry-edge id order), AVs and SUMO's drivers together",
    )
    parser.add_argument(
        "--av-share", type=_share, dest="av_share", help="share of --demand that are AVs, the rest SUMO's [default: 1]"
    )
    parser.add_argument("--backend", choices=("libsumo", "traci"), help="SUMO API [default: libsumo]")
    parser.add_argument("--gui", action="store_true", default=None, help="show sumo-gui (TraCI; needs a display)")
    parser.add_argument(
        "--config",
        type=Path,
        help="TOML file with [sim], [planner], [tracker] and [reward] tables (options given here win)",
    )


def _config(args: argparse.Namespace):
    from .config import Config, load_config

    overrides = {
        k: getattr(args, k, None)
        for k in (
            "net",
            "agents",
            "horizon",
            "av_max_steps",
            "background",
            "background_count",
            "demand",
            "av_share",
            "backend",
            "gui",
            "av_type",
        )  # fmt: skip
    }
    if getattr(args, "sumocfg", None) is not None:
        overrides["sumocfg"] = str(args.sumocfg)
    if args.config is not None:
        return load_config(args.config, **overrides)
    config = Config()
    sim = dataclasses.replace(config.sim, **{k: v for k, v in overrides.items() if v is not None})
    return dataclasses.replace(config, sim=sim).validate()


def build_parser() -> argparse.ArgumentParser:
    from .config import METHODS
    from .policy.registry import names

    parser = _Parser(prog="mach3-sumo", description=__doc__.splitlines()[0])
    parser.add_argument("--version", action="version", version=f"mach3-sumo {__version__}")
    commands = parser.add_subparsers(dest="command", required=True, parser_class=_Parser)

    evaluate = commands.add_parser(
        "evaluate", help="run episodes of one or more policies on one or more networks; the ten KPIs to CSV"
    )
    _add_scenario_options(evaluate, several_nets=True)
    evaluate.add_argument(
        "--policy",
        nargs="+",
        action="extend",
        help=f"one or more of {', '.join(names())} [default: {DEFAULT_POLICY}]",
    )
    evaluate.add_argument(
        "--checkpoint", type=Path, help="weights of the learned policy given (a file written by train)"
    )
    evaluate.add_argument(
        "--sumocfg",
        type=Path,
        help="run your own SUMO scenario (network, demand, vehicle types, lights) instead of --net: the vehicles "
        "of --av-type, or --av-share of its passenger cars, become AVs (one run per episode seed)",
    )
    evaluate.add_argument("--av-type", dest="av_type", metavar="TYPE", help="with --sumocfg: the vType driven as AVs")
    evaluate.add_argument(
        "--max-steps",
        type=_positive_int,
        dest="max_steps",
        help="with --sumocfg: end each run after this many 0.1 s steps [default: when the scenario ends]",
    )
    evaluate.add_argument(
        "--ray",
        metavar="auto|ADDRESS",
        help="run the episodes on a Ray cluster as --workers actors, one SUMO each (pip install 'mach3-sumo[ray]')",
    )
    evaluate.add_argument(
        "--sumo-output",
        type=Path,
        metavar="DIR",
        help="write SUMO's FCD and tripinfo files of every episode into DIR (DIR/NETWORK/POLICY/ for several)",
    )
    evaluate.add_argument(
        "--suite",
        type=Path,
        help="a TOML file naming nets, policies, episodes, seed, config and checkpoints (evaluation/*.toml)",
    )
    evaluate.add_argument(
        "--episodes", type=_positive_int, help=f"episodes per network and policy [default: {DEFAULT_EPISODES}]"
    )
    evaluate.add_argument("--seed", type=_int, help="seed of the first episode; episode k uses seed + k [default: 0]")
    evaluate.add_argument(
        "--workers", type=_positive_int, default=1, help="processes running episodes, one SUMO each [default: 1]"
    )
    evaluate.add_argument(
        "--out",
        type=Path,
        default=Path("results"),
        help="folder for vehicles.csv, episodes.csv, summary.csv; with several networks or policies one "
        "folder per network and policy inside it, and summary.csv, table.md, table.tex comparing them "
        "[default: results]",
    )
    evaluate.add_argument("--quiet", action="store_true", help="no progress bar")
    again = evaluate.add_mutually_exclusive_group()
    again.add_argument("--overwrite", action="store_true", help="replace the results already in --out")
    again.add_argument(
        "--resume",
        action="store_true",
        help="continue the run in --out after its last finished episode (same tables as an uninterrupted run)",
    )

    compare = commands.add_parser(
        "compare",
        help="junction layouts side by side under the same demand: KPIs, delay and LOS per approach, queues, "
        "SSM conflicts, SUMO drivers' trips -> CSV, Markdown, PNG",
    )
    compare.add_argument(
        "--net", nargs="+", action="extend", required=True, help="the layouts: .net.xml paths or bundled names"
    )
    compare.add_argument(
        "--policy", nargs="+", action="extend", help=f"one or more policies [default: {DEFAULT_POLICY}]"
    )
    compare.add_argument("--checkpoint", type=Path, help="weights of the one learned policy given")
    compare.add_argument(
        "--demand",
        type=_demand,
        default=(600.0,),
        metavar="VEH_PER_HOUR[:SHARES]",
        help="veh/h on every approach, or in all with per-approach shares (approaches in entry-edge id order), "
        "AVs and SUMO's drivers together [default: 600]",
    )
    compare.add_argument(
        "--av-share", type=_share, default=0.5, dest="av_share", help="share of the demand that are AVs [default: 0.5]"
    )
    compare.add_argument(
        "--horizon", type=_positive_int, default=3000, help="arrivals for this many 0.1 s steps, then drain [3000]"
    )
    compare.add_argument("--episodes", type=_positive_int, default=3, help="episodes (seeds) per layout [default: 3]")
    compare.add_argument("--seed", type=_int, default=0, help="seed of the first episode [default: 0]")
    compare.add_argument("--workers", type=_positive_int, default=1, help="processes, one SUMO each [default: 1]")
    compare.add_argument("--config", type=Path, help="TOML file with [sim], [planner], [tracker], [reward] tables")
    compare.add_argument("--out", type=Path, default=Path("results/compare"), help="folder for everything")
    compare.add_argument("--quiet", action="store_true", help="no progress bar")
    again_compare = compare.add_mutually_exclusive_group()
    again_compare.add_argument("--overwrite", action="store_true", help="replace the results already in --out")
    again_compare.add_argument("--resume", action="store_true", help="continue an interrupted comparison in --out")

    render = commands.add_parser(
        "render", help="draw one episode top-down (headless): a GIF, an MP4 or a folder of PNG frames"
    )
    _add_scenario_options(render)
    render.add_argument("--policy", help=f"one of {', '.join(names())} [default: {DEFAULT_POLICY}]")
    render.add_argument("--checkpoint", type=Path, help="weights of a learned policy (a file written by train)")
    render.add_argument("--seed", type=_int, default=0, help="the episode's seed, as evaluate's [default: 0]")
    render.add_argument(
        "--every", type=_positive_int, default=4, help="primitive steps per frame (an HLL decides every 4) [default: 4]"
    )
    render.add_argument(
        "--fps", type=_positive_float, default=10.0, help="frames per second of a GIF or MP4 [default: 10]"
    )
    render.add_argument(
        "--out", type=Path, default=Path("results/episode.gif"), help="NAME.gif, NAME.mp4, or a folder for PNG frames"
    )

    sweep = commands.add_parser(
        "sweep", help="zero-shot scalability (Fig. 2): each policy's KPIs against the number of AVs -> CSV, PNG"
    )
    sweep.add_argument("--net", default="roundabout", help="bundled network or .net.xml path [default: roundabout]")
    sweep.add_argument("--agents", required=True, help="AV counts: START:STOP:STEP, both ends included, or a list")
    sweep.add_argument("--policy", nargs="+", action="extend", help=f"one or more policies [default: {DEFAULT_POLICY}]")
    sweep.add_argument("--checkpoint", type=Path, help="weights of the one learned policy given")
    sweep.add_argument(
        "--episodes", type=_positive_int, default=DEFAULT_EPISODES, help="episodes per policy and count [default: 20]"
    )
    sweep.add_argument("--seed", type=_int, default=0, help="seed of the first episode [default: 0]")
    sweep.add_argument("--workers", type=_positive_int, default=1, help="processes, one SUMO each [default: 1]")
    sweep.add_argument("--horizon", type=_positive_int, help="insertion horizon in 0.1 s steps [default: 1000]")
    sweep.add_argument("--config", type=Path, help="TOML file with [sim], [planner], [tracker], [reward] tables")
    sweep.add_argument(
        "--out", type=Path, default=Path("results/sweep"), help="folder of the runs, sweep.csv and sweep.png"
    )
    sweep.add_argument("--quiet", action="store_true", help="no progress bar")
    again = sweep.add_mutually_exclusive_group()
    again.add_argument("--overwrite", action="store_true", help="replace the results already in --out")
    again.add_argument(
        "--resume", action="store_true", help="continue an interrupted sweep in --out (each run after its last episode)"
    )

    train = commands.add_parser("train", help="learn a cooperative HLL (MACH3, HRL-ITD3, ablations)")
    _add_scenario_options(train)
    train.add_argument("--method", choices=METHODS, help="learning method [default: mach3, or [learner] method]")
    train.add_argument(
        "--steps",
        type=_positive_int,
        default=200_000,
        help="primitive simulation steps to train for in all, counting a resumed run's "
        "(whole episodes: it stops at the first episode end past it) [default: 200000]",
    )
    train.add_argument("--seed", type=_int, default=0, help="seed of the networks and exploration [default: 0]")
    train.add_argument(
        "--out", type=Path, help="folder for checkpoint.pt, replay.npz, train.csv [default: training/runs/METHOD-NET]"
    )
    train.add_argument(
        "--eval-every",
        type=_int,
        default=20_000,
        dest="eval_every",
        help="steps between evaluations on seeds 0.. (0: none) [default: 20000]",
    )
    train.add_argument(
        "--eval-episodes",
        type=_positive_int,
        default=2,
        dest="eval_episodes",
        help="episodes per evaluation [default: 2]",
    )
    train.add_argument(
        "--workers",
        type=_int,
        default=0,
        help="rollout processes collecting whole episodes (one SUMO each) while the learner learns; 0: "
        "collection and learning take turns in this process [default: 0]",
    )
    train.add_argument(
        "--ray",
        metavar="auto|ADDRESS",
        help="run the rollout workers as --workers Ray actors (at least 1), one SUMO each "
        "(pip install 'mach3-sumo[ray]')",
    )
    train.add_argument("--quiet", action="store_true", help="no progress bar")
    again_train = train.add_mutually_exclusive_group()
    again_train.add_argument("--overwrite", action="store_true", help="start again in an --out that holds a run")
    again_train.add_argument("--resume", action="store_true", help="continue the run in --out from its checkpoint")
    train.add_argument(
        "--refill",
        action="store_true",
        help="with --resume: a checkpoint without its replay.npz "
        "goes on with an empty buffer, refilled by the restored actor before learning resumes",
    )

    attach = commands.add_parser(
        "attach",
        help="join your running SUMO (started with --remote-port PORT --num-clients K) and drive some of its "
        "vehicles as AVs",
    )
    attach.add_argument("--port", type=_positive_int, required=True, help="SUMO's --remote-port")
    attach.add_argument("--host", default="127.0.0.1", help="where SUMO runs [default: 127.0.0.1]")
    attach.add_argument(
        "--order", type=_positive_int, default=1, help="our TraCI client order among SUMO's clients [default: 1]"
    )
    chosen = attach.add_mutually_exclusive_group(required=True)
    chosen.add_argument("--av-type", dest="av_type", metavar="TYPE", help="vehicles of this vType become AVs")
    chosen.add_argument(
        "--av-share", type=_share, dest="av_share", metavar="FRACTION", help="this share of the passenger cars does"
    )
    where = attach.add_mutually_exclusive_group(required=True)
    where.add_argument(
        "--sumocfg", type=Path, help="the scenario SUMO runs: its network and the routes of its vehicles"
    )
    where.add_argument("--net", help="the network SUMO runs (then only fringe-to-fringe routes are known)")
    attach.add_argument("--policy", default=DEFAULT_POLICY, help=f"HLL or sumo [default: {DEFAULT_POLICY}]")
    attach.add_argument("--checkpoint", type=Path, help="weights of a learned --policy (default: the shipped one)")
    attach.add_argument("--steps", type=_positive_int, help="SUMO steps to drive for [default: until SUMO's end]")
    attach.add_argument("--seed", type=_int, default=0, help="seed of --av-share's draw [default: 0]")
    attach.add_argument("--agents", type=_positive_int, help="AVs that can drive at once [default: 64]")
    attach.add_argument("--config", type=Path, help="TOML file with [sim], [planner], [tracker] tables")
    attach.add_argument("--out", type=Path, required=True, help="folder for vehicles.csv, episodes.csv, summary.csv")
    attach.add_argument("--overwrite", action="store_true", help="replace the results already in --out")

    net = commands.add_parser("net", help="bundled networks")
    net_commands = net.add_subparsers(dest="net_command", required=True, parser_class=_Parser)
    build = net_commands.add_parser("build", help="rebuild the bundled networks and AV routes with netconvert")
    build.add_argument(
        "--out",
        type=Path,
        help="write NAME.net.xml and NAME.rou.xml here instead of the bundled networks/ and routes/ folders",
    )
    info = net_commands.add_parser("info", help="list a network's entry->exit routes")
    info.add_argument("--net", default="roundabout", help="bundled network or .net.xml path")

    bench = commands.add_parser("bench", help="measure speed against baselines run alongside")
    bench.add_argument(
        "--part",
        choices=("cosim", "stack", "train", "attach", "all"),
        default="all",
        help="cosim: co-simulation vs bare SUMO; stack: HLL/MLL/LLL latency and the whole "
        "stack; train: collection and learning of train; attach: a user's scenario over TraCI against embedded; "
        "all: every part [default: all]",
    )
    bench.add_argument(
        "--hll", default="cruise", help="HLL for --part stack: cruise, yield or a learned policy [default: cruise]"
    )
    bench.add_argument("--checkpoint", type=Path, help="weights of a learned --hll (default: the shipped one)")
    bench.add_argument(
        "--out", type=Path, help="--part stack: also write the per-layer latency table (Markdown) beside the paper's"
    )
    bench.add_argument("--net", default="roundabout", help="network [default: roundabout]")
    bench.add_argument("--agents", type=_positive_int, default=40, help="AVs [default: 40]")
    bench.add_argument("--steps", type=_positive_int, default=1000, help="steps per repetition [default: 1000]")
    bench.add_argument("--repeats", type=_positive_int, default=3, help="repetitions [default: 3]")
    bench.add_argument(
        "--train-episodes",
        type=_int,
        default=3,
        help="--part train: episodes of `train` end to end with --workers 0 and 1 (0: skip) [default: 3]",
    )
    return parser


def _scenario_config(base, args: argparse.Namespace):
    """The configuration of a run of the user's own scenario (`--sumocfg`), checked up front."""
    from .config import ConfigError
    from .sim.scenario import read_scenario, substeps

    if args.suite is not None:
        raise ConfigError("--sumocfg: not with --suite (a suite names networks)")
    scenario = read_scenario(args.sumocfg)
    substeps(scenario.step_length, base.sim.step_length)
    sim = dataclasses.replace(
        base.sim,
        net=str(scenario.net_file),
        sumocfg=str(args.sumocfg),
        av_type=args.av_type,
        av_share=1.0 if args.av_share is None else args.av_share,
        av_max_steps=args.av_max_steps or SCENARIO_AV_MAX_STEPS,
        max_episode_steps=args.max_steps or SCENARIO_MAX_STEPS,
        horizon=round(scenario.end / base.sim.step_length) if scenario.end else base.sim.horizon,
    )
    return dataclasses.replace(base, sim=sim).validate()


SCENARIO_AV_MAX_STEPS = 36_000
"""With --sumocfg: steps an AV may drive before it times out unless --av-max-steps says (an hour)."""
SCENARIO_MAX_STEPS = 10**9
"""With --sumocfg and no --max-steps: a run goes on until the scenario ends."""


def cmd_evaluate(args: argparse.Namespace) -> int:
    from .config import ConfigError
    from .policy.registry import make_policy
    from .results.kpi import format_summary
    from .results.tables import comparison, latex, markdown
    from .results.writer import holds_results
    from .runs.evaluate import evaluate
    from .runs.suite import Suite, load_suite
    from .sim.network import network_name, resolve_net

    if args.suite is not None:
        given = [name for name in ("net", "policy", "checkpoint") if getattr(args, name) is not None]
        if given:
            what = {"net": "networks", "policy": "policies", "checkpoint": "checkpoints"}[given[0]]
            raise ConfigError(f"--suite: give the {what} in the suite file, not also as --{given[0]}")
        suite = load_suite(args.suite)
        if args.config is None and suite.config is not None:
            args.config = suite.config
    else:
        policies = tuple(dict.fromkeys(args.policy or [DEFAULT_POLICY]))
        checkpoints = _checkpoint_owner(policies, args.checkpoint, "several: a --suite file's [checkpoints]; ")
        suite = Suite(tuple(args.net or [None]), policies, checkpoints=checkpoints)
    episodes = args.episodes or suite.episodes or DEFAULT_EPISODES
    seed = args.seed if args.seed is not None else suite.seed if suite.seed is not None else 0
    _check_seeds(
        seed, episodes, "--seed" if args.seed is not None or suite.seed is None else f"--suite {args.suite}: seed"
    )
    if args.gui and args.ray is not None:
        raise ConfigError("--gui: not with --ray (the episodes run on the cluster's nodes)")
    if args.gui and args.workers > 1:
        raise ConfigError("--gui: one sumo-gui at a time; not with --workers")
    if args.sumocfg is not None and args.net:
        raise ConfigError("--net: not with --sumocfg (the scenario names its network)")
    args.net = None
    if args.sumocfg is not None and (args.av_type is None) == (args.av_share is None):
        raise ConfigError("--sumocfg: give one of --av-type TYPE and --av-share FRACTION (which vehicles are AVs)")
    if args.sumocfg is None and (args.av_type is not None or args.max_steps is not None):
        raise ConfigError(f"--{'av-type' if args.av_type is not None else 'max-steps'}: only with --sumocfg")
    base = _config(args)
    if args.sumocfg is not None:
        base = _scenario_config(base, args)
    mode = "resume" if args.resume else "overwrite" if args.overwrite else "new"
    # everything is checked before the first episode runs: networks, policies, checkpoints, folders
    plans = []
    several = len(suite.nets) * len(suite.policies) > 1
    for net in suite.nets:
        config = base if net is None else dataclasses.replace(base, sim=dataclasses.replace(base.sim, net=net))
        config = config.validate()
        resolve_net(config.sim.net)
        for policy_name in suite.policies:
            checkpoint = suite.checkpoints.get(policy_name) or _shipped(policy_name, config.sim.net)
            plan_config = config
            if args.sumo_output is not None:
                folder = args.sumo_output / network_name(config.sim.net) / policy_name if several else args.sumo_output
                plan_config = dataclasses.replace(
                    config, sim=dataclasses.replace(config.sim, sumo_output=str(_output_folder(folder)))
                )
            plans.append((plan_config, policy_name, make_policy(policy_name, checkpoint), checkpoint))
    folders = [(network_name(config.sim.net), name) for config, name, _, _ in plans]
    if len(set(folders)) != len(folders):
        twice = next(f for f in folders if folders.count(f) > 1)
        raise ConfigError(f"--net: two networks named {twice[0]!r}; give each its own file name")
    if several and mode == "new" and holds_results(args.out):
        raise ConfigError(
            f"--out {args.out}: holds results already (give --overwrite to replace them or --resume to "
            "continue that batch)"
        )
    runs, written = [], []
    for (config, policy_name, policy, checkpoint), (network, _) in zip(plans, folders, strict=True):
        out = args.out / network / policy_name if several else args.out
        summary = evaluate(
            config,
            policy,
            episodes,
            seed,
            out,
            progress=not args.quiet,
            mode=mode,
            policy_file=str(Path(checkpoint).resolve()) if checkpoint is not None else None,
            workers=args.workers,
            ray=args.ray,
        )
        print(summary.attrs["title"])
        print(format_summary(summary))
        runs.append((network, policy_name, summary))
        written.append(out)
    if several:
        table = comparison(runs)
        _write_tables(args.out, table, markdown(table, episodes), latex(table))
        print(markdown(table, episodes))
        print(
            f"wrote {len(runs)} runs under {args.out}/<network>/<policy>/ and the comparison in "
            f"{args.out}/summary.csv, table.md, table.tex"
        )
    else:
        names = ("vehicles.csv", "episodes.csv", "summary.csv", "run.json")
        print(f"wrote {', '.join(str(written[0] / name) for name in names)}")
    return 0


def _output_folder(folder: Path) -> Path:
    """Make a --sumo-output folder (ConfigError naming it when that is impossible); its absolute path."""
    from .config import ConfigError

    try:
        folder.mkdir(parents=True, exist_ok=True)
    except OSError as error:
        raise ConfigError(f"--sumo-output {folder}: cannot make the folder ({error.strerror})") from None
    return folder.resolve()


def _shipped(policy_name: str, net) -> Path | None:
    """A learned policy's shipped checkpoint for a network (saying so when it was trained on another one),
    None for a scripted policy or when none ships."""
    from .policy.registry import REGISTRY, shipped_checkpoint
    from .sim.network import resolve_net

    entry = REGISTRY.get(policy_name)
    if entry is None or not entry.needs_checkpoint:
        return None
    checkpoint, note = shipped_checkpoint(policy_name, resolve_net(net))
    if note:
        print(note)
    return checkpoint


def _checkpoint_owner(policies, checkpoint: Path | None, hint: str = "") -> dict:
    """{policy: checkpoint} for --checkpoint: the one policy given (make_policy says whether it takes
    one), or the one learned policy among several; ConfigError otherwise."""
    from .config import ConfigError
    from .policy.registry import REGISTRY

    if checkpoint is None:
        return {}
    if len(policies) == 1:
        return {policies[0]: checkpoint}
    learned = [p for p in policies if p in REGISTRY and REGISTRY[p].needs_checkpoint]
    if len(learned) != 1:
        raise ConfigError(
            f"--checkpoint: among several policies, give it with exactly one learned policy ({hint}learned "
            f"here: {', '.join(learned) or 'none'})"
        )
    return {learned[0]: checkpoint}


def _check_seeds(seed: int, episodes: int, where: str = "--seed") -> None:
    """Evaluation seeds seed .. seed + episodes - 1 must lie below the training seeds; ConfigError naming
    `where` otherwise."""
    from .config import ConfigError
    from .env.arrays import TRAIN_SEED_START

    if not 0 <= seed or seed + episodes - 1 >= TRAIN_SEED_START:
        raise ConfigError(
            f"{where} {seed}: evaluation seeds seed .. seed + episodes - 1 must lie in 0 .. {TRAIN_SEED_START - 1} "
            "(training episodes use the seeds from there on)"
        )


def _write_tables(out: Path, table, markdown_text: str, latex_text: str) -> None:
    from .io import atomic_write_text

    atomic_write_text(out / "summary.csv", table.to_csv(index=False))
    atomic_write_text(out / "table.md", markdown_text)
    atomic_write_text(out / "table.tex", latex_text)


def cmd_compare(args: argparse.Namespace) -> int:
    import pandas as pd

    from .config import ConfigError
    from .io import atomic_write_text
    from .policy.registry import make_policy
    from .results.writer import holds_results
    from .runs.compare import compare_markdown, comparison_plot, conflict_map, layout_report
    from .runs.evaluate import evaluate
    from .sim.network import Network, network_name, resolve_net
    from .sim.traffic import AV_TYPE

    _check_seeds(args.seed, args.episodes)
    names = tuple(dict.fromkeys(args.policy or [DEFAULT_POLICY]))
    checkpoints = _checkpoint_owner(names, args.checkpoint)
    args.agents = args.av_max_steps = args.background = args.backend = args.gui = None
    net_names = [network_name(resolve_net(net)) for net in args.net]
    if len(set(net_names)) != len(net_names):
        raise ConfigError("--net: two layouts of the same file name; give each its own name")
    mode = "resume" if args.resume else "overwrite" if args.overwrite else "new"
    if mode == "new" and holds_results(args.out):
        raise ConfigError(f"--out {args.out}: holds results already (give --overwrite or --resume)")
    plans = []
    nets = args.net
    for net, name in zip(nets, net_names, strict=True):
        args.net = net
        config = _config(args)
        for policy_name in names:
            folder = args.out / name / policy_name
            sim = dataclasses.replace(
                config.sim,
                sumo_output=str(_output_folder(folder / "sumo")),
                sumo_outputs=("tripinfo", "queue", "ssm"),
            )
            checkpoint = checkpoints.get(policy_name) or _shipped(policy_name, net)
            policy = make_policy(policy_name, checkpoint)
            plans.append((name, policy_name, dataclasses.replace(config, sim=sim).validate(), policy, checkpoint))
    rows, approach_tables, networks = [], [], {}
    for name, policy_name, config, policy, checkpoint in plans:
        folder = args.out / name / policy_name
        summary = evaluate(
            config,
            policy,
            args.episodes,
            args.seed,
            folder,
            progress=not args.quiet,
            mode=mode,
            policy_file=str(Path(checkpoint).resolve()) if checkpoint is not None else None,
            workers=args.workers,
        )
        if name not in networks:
            networks[name] = Network(resolve_net(config.sim.net))
        network = networks[name]
        measures, approaches, events = layout_report(
            folder, Path(config.sim.sumo_output), network, AV_TYPE, config.sim.vehicle.max_speed, config.sim.step_length
        )
        kpis = dict(zip(summary["kpi"], summary["avg"], strict=True))
        rows.append({"network": name, "policy": policy_name, **kpis, **measures})
        approach_tables.append(approaches.assign(network=name, policy=policy_name))
        conflict_map(events, network, args.out / f"conflicts-{name}-{policy_name}.png", f"{policy_name} on {name}: "
                     f"where AVs collided and SUMO's SSM device saw conflicts ({args.episodes} episodes)")  # fmt: skip
    table = pd.DataFrame(rows)
    per_approach = pd.concat(approach_tables, ignore_index=True)[
        ["network", "policy", "approach", "vehicles", "throughput_veh_h", "control_delay_s", "LOS", "queue_p95_m"]
    ]
    atomic_write_text(args.out / "compare.csv", table.to_csv(index=False))
    atomic_write_text(args.out / "approaches.csv", per_approach.to_csv(index=False))
    rates = "/".join(f"{r:g}" for r in args.demand)
    text = compare_markdown(
        table,
        per_approach,
        f"Demand {rates} veh/h per approach, {100 * args.av_share:g} % AVs, arrivals for {args.horizon / 10:g} s, "
        f"{args.episodes} episodes (seeds {args.seed}-{args.seed + args.episodes - 1}).",
    )
    atomic_write_text(args.out / "compare.md", text)
    comparison_plot(table, args.out / "compare.png")
    print(text)
    print(f"wrote {args.out}/compare.csv, approaches.csv, compare.md, compare.png, conflicts-*.png")
    return 0


def cmd_render(args: argparse.Namespace) -> int:
    from .policy.registry import make_policy
    from .runs.render import draw, output_kind, record

    output_kind(args.out)  # an MP4 without ffmpeg is refused before the episode runs
    name = args.policy or DEFAULT_POLICY
    config = _config(args)
    policy = make_policy(name, args.checkpoint or _shipped(name, config.sim.net))
    frames, outcomes, network = record(config, policy, args.seed, args.every)
    title = f"{name} on {network.name}, seed {args.seed}: AVs coloured by their outcome"
    count = draw(frames, outcomes, network, args.out, title, args.fps)
    print(f"wrote {args.out} ({count} frames, one every {args.every} steps of {config.sim.step_length} s)")
    return 0


def cmd_sweep(args: argparse.Namespace) -> int:
    from .policy.registry import make_policy
    from .runs.sweep import parse_agents, sweep

    agents = parse_agents(args.agents)
    _check_seeds(args.seed, args.episodes)
    names = tuple(dict.fromkeys(args.policy or [DEFAULT_POLICY]))
    checkpoints = _checkpoint_owner(names, args.checkpoint)
    policies = []
    for name in names:
        checkpoint = checkpoints.get(name) or _shipped(name, args.net)
        policy = make_policy(name, checkpoint)
        policies.append((name, policy, str(checkpoint.resolve()) if checkpoint is not None else None))
    args.agents = args.av_max_steps = args.background = args.backend = args.gui = None
    config = _config(args)
    table = sweep(
        config,
        policies,
        agents,
        args.episodes,
        args.seed,
        args.out,
        progress=not args.quiet,
        mode="resume" if args.resume else "overwrite" if args.overwrite else "new",
        workers=args.workers,
    )
    columns = ["policy", "agents", "SR avg", "SR std", "CR avg", "TR avg"]
    print(table[columns].to_string(index=False, float_format=lambda v: f"{v:.2f}"))
    print(f"wrote {args.out / 'sweep.csv'}, {args.out / 'sweep.png'} and one folder per policy and AV count")
    return 0


def cmd_attach(args: argparse.Namespace) -> int:
    from .policy.registry import make_policy
    from .results.kpi import format_summary
    from .runs.attach import attach
    from .sim.scenario import read_scenario

    for name in ("horizon", "av_max_steps", "background", "background_count", "demand", "backend", "gui"):
        setattr(args, name, None)
    if args.sumocfg is not None:
        scenario = read_scenario(args.sumocfg)
        args.net = str(scenario.net_file)
    av_type, av_share = args.av_type, args.av_share
    args.av_type = args.av_share = None  # the AVs are chosen by the attachment (a .sumocfg is not needed)
    config = _config(args)
    sim = dataclasses.replace(
        config.sim,
        av_max_steps=SCENARIO_AV_MAX_STEPS,
        agents=args.agents or config.sim.agents,
    )
    config = dataclasses.replace(config, sim=sim)
    checkpoint = args.checkpoint or _shipped(args.policy, config.sim.net)
    policy = make_policy(args.policy, checkpoint)
    writer = attach(
        config, policy, args.policy, checkpoint, args.port, args.host, args.order, args.steps, args.out,
        seed=args.seed, overwrite=args.overwrite, av_type=av_type, av_share=av_share,
    )  # fmt: skip
    print(format_summary(writer.summary()))
    print(f"wrote {args.out / 'vehicles.csv'}, episodes.csv, summary.csv, run.json")
    return 0


def cmd_train(args: argparse.Namespace) -> int:
    from .config import ConfigError
    from .learning.train import train

    config = _config(args)
    if args.method is not None:
        config = dataclasses.replace(config, learner=dataclasses.replace(config.learner, method=args.method))
    if args.refill and not args.resume:
        raise ConfigError("--refill: only with --resume")
    if args.eval_every < 0:
        raise ConfigError(f"--eval-every: must be >= 0 steps, not {args.eval_every}")
    if args.workers < 0:
        raise ConfigError(f"--workers: must be >= 0, not {args.workers}")
    workers = max(1, args.workers) if args.ray else args.workers
    if args.gui and workers:
        raise ConfigError("--gui: not with --workers or --ray (the episodes run in other processes)")
    net = config.sim.net[: -len(".net.xml")] if config.sim.net.endswith(".net.xml") else config.sim.net
    out = args.out or Path("training") / "runs" / f"{config.learner.method}-{Path(net).name}"
    log = train(
        config,
        out,
        args.steps,
        seed=args.seed,
        resume=args.resume,
        refill=args.refill,
        overwrite=args.overwrite,
        eval_every=args.eval_every,
        eval_episodes=args.eval_episodes,
        progress=not args.quiet,
        workers=workers,
        ray_address=args.ray,
    )
    last = log.iloc[-1]
    print(
        f"{config.learner.method} on {net}: {int(last['steps'])} steps, {int(last['intervals'])} planning "
        f"intervals, {int(last['transitions'])} agent transitions, {int(last['updates'])} updates in "
        f"{last['wall_s']:.0f} s; recent SR {last['recent_SR']:.1f} %, CR {last['recent_CR']:.1f} %"
    )
    print(f"wrote {out / 'checkpoint.pt'}, {out / 'train.csv'}, {out / 'replay.npz'}")
    return 0


def cmd_net(args: argparse.Namespace) -> int:
    if args.net_command == "build":
        from .sim.netbuild import build_all

        for path in build_all(args.out, args.out):
            print(f"wrote {path}")
        return 0
    from .sim.network import Network, resolve_net

    network = Network(resolve_net(args.net))
    print(f"{network.path}: {len(network.routes)} routes, default {network.default_agents} AVs")
    for i, route in enumerate(network.routes):
        print(f"  {route.id:<24} turn {route.turn:<6} entry lane {route.entry_lane}  {network.paths.length[i]:7.1f} m")
    return 0


def cmd_bench(args: argparse.Namespace) -> int:
    from .bench.attach import bench_attach
    from .bench.cosim import bench_cosim
    from .bench.stack import bench_stack
    from .bench.train import bench_train

    if args.part in ("cosim", "all"):
        bench_cosim(args.net, args.agents, args.steps, args.repeats)
    if args.part in ("stack", "all"):
        from .policy.registry import is_hierarchical, make_policy

        hll = make_policy(args.hll, args.checkpoint or _shipped(args.hll, args.net))
        if not is_hierarchical(hll):
            from .config import ConfigError

            raise ConfigError(f"--hll {args.hll}: not a high-level policy (give cruise, yield or a learned one)")
        bench_stack(args.net, args.agents, args.steps, hll, args.out)
    if args.part in ("train", "all"):
        if args.train_episodes < 0:
            from .config import ConfigError

            raise ConfigError(f"--train-episodes: must be >= 0, not {args.train_episodes}")
        bench_train(args.net, args.agents, episodes=args.train_episodes)
    if args.part in ("attach", "all"):
        bench_attach(args.net, args.steps)
    return 0


class Terminated(KeyboardInterrupt):
    """SIGTERM (`kill`, `timeout`, a batch scheduler ending a job): handled as Ctrl-C is, so that worker
    processes are stopped and tables stay whole (a training run goes on from its last checkpoint with
    `--resume`, as after Ctrl-C)."""


def _terminate(number: int, frame) -> None:
    raise Terminated


def main(argv: list[str] | None = None) -> int:
    main_thread = threading.current_thread() is threading.main_thread()  # signals are the main thread's
    previous = signal.signal(signal.SIGTERM, _terminate) if main_thread else None
    try:
        return _run(argv)
    except BaseException as error:
        interrupt = _interrupted(error)
        if interrupt is None:
            raise
        word = "terminated" if isinstance(interrupt, Terminated) else "interrupted"
        print(f"mach3-sumo: {word} (finished episodes are kept)", file=sys.stderr)
        return 143 if isinstance(interrupt, Terminated) else 130
    finally:
        if main_thread:
            signal.signal(signal.SIGTERM, previous)


def _interrupted(error: BaseException | None) -> KeyboardInterrupt | None:
    """Ctrl-C or SIGTERM, also when it arrived inside compiled code and comes back wrapped (numba then
    raises SystemError with the KeyboardInterrupt as its context)."""
    seen = 0
    while error is not None and seen < 10:
        if isinstance(error, KeyboardInterrupt):
            return error
        error, seen = error.__cause__ or error.__context__, seen + 1
    return None


def _run(argv: list[str] | None) -> int:
    from .config import ConfigError
    from .episodes import EvaluationError
    from .sim.bridge import BridgeError
    from .sim.network import NetworkError

    args = build_parser().parse_args(argv)
    handlers = {
        "evaluate": cmd_evaluate,
        "attach": cmd_attach,
        "sweep": cmd_sweep,
        "render": cmd_render,
        "compare": cmd_compare,
        "train": cmd_train,
        "net": cmd_net,
        "bench": cmd_bench,
    }
    try:
        return handlers[args.command](args)
    except (ConfigError, NetworkError, BridgeError, EvaluationError, OSError) as error:
        print(f"mach3-sumo: error: {error}", file=sys.stderr)
        return EXIT_USAGE


if __name__ == "__main__":
    sys.exit(main())
