"""`mach3-sumo compare`: junction layouts side by side under the same demand: KPIs, delay and LOS per
approach, queues, SSM conflicts, SUMO drivers' trips -> CSV, Markdown, PNG."""

from __future__ import annotations

import argparse
import dataclasses
from pathlib import Path

from .common import (
    DEFAULT_POLICY,
    TurningCounts,
    add_again_options,
    build_config,
    check_seeds,
    checkpoint_owner,
    demands,
    folder,
    integer,
    mode,
    non_negative_float,
    output_folder,
    policy_file,
    positive_float,
    positive_int,
    shares,
    shipped,
)

DRAIN_CAP = 600.0
"""After the analysis period a run goes on until its vehicles have left, for at most this long [s]; those
still in the network then are unfinished."""


def register(commands) -> None:
    """Add `compare` to the sub-parsers `commands`."""
    parser = commands.add_parser(
        "compare",
        help="junction layouts side by side under the same demand: KPIs, delay and LOS per approach, queues, "
        "SSM conflicts, SUMO drivers' trips -> CSV, Markdown, PNG",
    )
    parser.set_defaults(func=cmd_compare)
    parser.add_argument(
        "--net", nargs="+", action="extend", required=True, help="the layouts: .net.xml paths or bundled names"
    )
    parser.add_argument(
        "--policy", nargs="+", action="extend", help=f"one or more policies [default: {DEFAULT_POLICY}]"
    )
    parser.add_argument("--checkpoint", type=Path, help="weights of the one learned policy given")
    parser.add_argument(
        "--demand",
        type=demands,
        default=((600.0,),),
        metavar="VEH_PER_HOUR[:SHARES]|COUNTS.csv",
        help="veh/h on every approach, or in all with per-approach shares (approaches in entry-edge id order), "
        "or a turning-count table (CSV: approach,movement,veh_h; approach a compass point N, NE, ..., movement "
        "left/through/right/u), AVs and SUMO's drivers together; a comma list of veh/h (300,600,900) sweeps "
        "them [default: 600]",
    )
    parser.add_argument(
        "--av-share",
        type=shares,
        default=(0.5,),
        dest="av_share",
        help="share of the demand that are AVs; a comma list (0.25,0.5,1) sweeps them [default: 0.5]",
    )
    parser.add_argument(
        "--warmup",
        type=non_negative_float,
        default=300.0,
        help="warm-up before the analysis period, not measured [s] [300]",
    )
    parser.add_argument(
        "--period",
        type=positive_float,
        default=900.0,
        help=f"analysis period [s]: its arrivals are measured, and the run goes on until they have left (at most "
        f"{DRAIN_CAP:g} s more; those still there are unfinished) [900]",
    )
    parser.add_argument(
        "--episodes",
        type=episodes_or_auto,
        default=3,
        help="episodes (seeds) per layout, or auto: as many as the 95 %% interval of each layout's control delay "
        "needs to come within 10 %% of its mean (at least 10, at most 25, the same seeds for every layout) "
        "[default: 3]",
    )
    parser.add_argument("--seed", type=integer, default=0, help="seed of the first episode [default: 0]")
    parser.add_argument("--workers", type=positive_int, default=1, help="processes, one SUMO each [default: 1]")
    parser.add_argument("--config", type=Path, help="TOML file with [sim], [planner], [tracker], [reward] tables")
    parser.add_argument("--out", type=folder, default=Path("results/compare"), help="folder for everything")
    parser.add_argument("--quiet", action="store_true", help="no progress bar")
    add_again_options(parser, "continue an interrupted comparison in --out")


def episodes_or_auto(text: str) -> int | str:
    """--episodes: a count of at least 1, or `auto`."""
    return "auto" if text == "auto" else positive_int(text)


def cmd_compare(args: argparse.Namespace) -> int:
    """The comparison at the one demand and AV share given, or (comma lists) a sweep: the comparison at each
    demand and share in a folder of its own, then the sweep's table and heat maps."""
    import pandas as pd

    from ..config import ConfigError
    from ..io import atomic_write_text
    from ..runs.compare import markdown_table
    from ..runs.compare_plots import sweep_heatmaps

    pairs = [(rates, share) for rates in args.demand for share in args.av_share]
    if len(pairs) == 1:
        point = argparse.Namespace(**{**vars(args), "demand": pairs[0][0], "av_share": pairs[0][1]})
        _compare(point, _plans(point))
        return 0
    if args.episodes == "auto":
        raise ConfigError("--episodes auto: not in a sweep (several --demand or --av-share values); give a number")
    points = []
    for rates, share in pairs:
        out = args.out / f"demand-{_demand_text(rates).replace('/', '-')}-avs-{share:g}"
        points.append(argparse.Namespace(**{**vars(args), "demand": rates, "av_share": share, "out": out}))
    plans = [_plans(point) for point in points]  # every point checked before the first runs
    tables = [
        _compare(point, point_plans).assign(demand=_demand_text(point.demand), av_share=point.av_share)
        for point, point_plans in zip(points, plans, strict=True)
    ]
    sweep = pd.concat(tables, ignore_index=True)
    columns = ["network", "policy", "demand", "av_share", "SR", "CR", "control delay [s]", "control delay +- [s]",
               "worst approach LOS", "SSM conflicts [1/h]"]  # fmt: skip
    atomic_write_text(args.out / "sweep.csv", sweep.to_csv(index=False))
    atomic_write_text(args.out / "sweep.md", markdown_table(sweep[columns]) + "\n")
    sweep_heatmaps(sweep, args.out / "sweep.png")
    print(markdown_table(sweep[columns]))
    print(f"wrote {args.out}/sweep.csv, sweep.md, sweep.png and a comparison per point in {args.out}/demand-*")
    return 0


def _compare(args: argparse.Namespace, plans: list):
    """Run every layout and policy of `plans` (`_plans`; with --episodes auto, one more seed for all of them
    until each layout's control delay is precise enough), then write the comparison, its page and the
    conflict maps into --out; the comparison table."""
    import pandas as pd

    from ..io import atomic_write_text
    from ..runs.compare import FLOW_COLUMNS, REFERENCE_COLUMNS, compare_markdown, layout_differences
    from ..runs.compare_plots import comparison_plot
    from ..runs.report import compare_html

    episodes, delays = _simulate(args, plans)
    rows, approach_tables, movement_tables, networks = [], [], [], {}
    for name, policy_name, config, _, _ in plans:
        row, approaches, movements = _report(args, name, policy_name, config, networks, episodes)
        rows.append(row)
        approach_tables.append(approaches)
        movement_tables.append(movements)
    table = pd.DataFrame(rows)
    per_approach = pd.concat(approach_tables, ignore_index=True)[
        ["network", "policy", "approach", "direction", *FLOW_COLUMNS, *REFERENCE_COLUMNS, "capacity_veh_h", "v_c",
         "queue_p95_m", "queue_p95_veh"]
    ]  # fmt: skip
    per_movement = pd.concat(movement_tables, ignore_index=True)[
        ["network", "policy", "approach", "direction", "movement", *FLOW_COLUMNS, *REFERENCE_COLUMNS, "v_c"]
    ]
    differences = layout_differences(delays)
    atomic_write_text(args.out / "compare.csv", table.to_csv(index=False))
    atomic_write_text(args.out / "approaches.csv", per_approach.to_csv(index=False))
    atomic_write_text(args.out / "movements.csv", per_movement.to_csv(index=False))
    atomic_write_text(args.out / "differences.csv", differences.to_csv(index=False))
    demand = (
        f"turning counts of {args.demand.path.name}" if isinstance(args.demand, TurningCounts)
        else f"{_demand_text(args.demand)} veh/h per approach"
    )  # fmt: skip
    text = compare_markdown(
        table,
        per_approach,
        per_movement,
        f"Demand {demand}, {100 * args.av_share:g} % AVs, one stream of arrivals for every layout; a warm-up of "
        f"{args.warmup:g} s, then the analysis period of {args.period:g} s, whose vehicles are measured (the run "
        f"went on until they had left, at most {DRAIN_CAP:g} s); {_episodes_said(args, episodes, delays)} "
        f"(seeds {args.seed}-{args.seed + episodes - 1}).",
        differences,
    )
    atomic_write_text(args.out / "compare.md", text)
    comparison_plot(table, args.out / "compare.png")
    images = [args.out / "compare.png"] + [args.out / f"conflicts-{name}-{policy}.png" for name, policy, *_ in plans]
    page = compare_html(
        f"Layouts compared: {', '.join(dict.fromkeys(name for name, *_ in plans))}",
        text.split("\n", 1)[0],
        table,
        per_approach,
        per_movement,
        differences,
        images,
        ["compare.csv", "approaches.csv", "movements.csv", "differences.csv"],
    )
    atomic_write_text(args.out / "compare.html", page)
    print(text)
    print(
        f"wrote {args.out}/compare.csv, approaches.csv, movements.csv, differences.csv, compare.md, compare.png, "
        "conflicts-*.png, compare.html"
    )
    return table


def _simulate(args: argparse.Namespace, plans: list) -> tuple[int, dict]:
    """Run every plan's episodes: --episodes of them, or (auto) MIN_REPLICATIONS and then one more seed for
    every plan until each plan's per-episode control delay is `precise_enough` or MAX_REPLICATIONS ran.
    The episode count and each plan's per-episode control delays."""
    from ..results.replications import MAX_REPLICATIONS, MIN_REPLICATIONS, precise_enough
    from ..runs.compare import delay_per_episode

    auto = args.episodes == "auto"
    episodes, how = (MIN_REPLICATIONS if auto else args.episodes), mode(args)
    if auto and how == "resume":  # go on from the seeds an interrupted (or finished) comparison ran
        episodes = min(
            max(episodes, *(_finished(args.out / name / policy) for name, policy, *_ in plans)), MAX_REPLICATIONS
        )
    for plan in plans:
        _reference_runs(args, plan, how)
    while True:
        delays = {}
        for name, policy_name, config, policy, checkpoint in plans:
            _evaluate(args, args.out / name / policy_name, config, policy, checkpoint, episodes, how)
            delays[(name, policy_name)] = delay_per_episode(
                args.out / name / policy_name, Path(config.sim.sumo_output), _period(args), config.sim.step_length
            )
        if not auto or episodes >= MAX_REPLICATIONS or all(precise_enough(d.dropna()) for d in delays.values()):
            return episodes, delays
        episodes, how = episodes + 1, "resume"  # the episodes run so far stay; one more seed for every plan


def _finished(folder: Path) -> int:
    """Episodes a run's folder holds finished (its episodes.csv rows; 0 without one)."""
    import pandas as pd

    table = folder / "episodes.csv"
    return len(pd.read_csv(table)) if table.is_file() else 0


def _reference_runs(args: argparse.Namespace, plan: tuple, how: str) -> None:
    """A plan's free-flow and saturated runs (`runs.reference`), one episode each on the first seed, into
    `free-flow/` and `saturated/` of its folder (`how` as its own runs; --resume keeps them); the saturated
    run stops at the end of the period (its flow out during the period is what it measures)."""
    from ..runs.reference import free_flow_config, saturated_config

    name, policy_name, config, policy, checkpoint = plan
    for kind, reference in (("free-flow", free_flow_config(config)), ("saturated", saturated_config(config))):
        folder = args.out / name / policy_name / kind
        sumo = str(output_folder(folder / "sumo"))
        sim = dataclasses.replace(reference.sim, sumo_output=sumo, sumo_outputs=("tripinfo",))
        if kind == "saturated":
            sim = dataclasses.replace(sim, max_episode_steps=sim.horizon, av_max_steps=sim.horizon)
        _evaluate(args, folder, dataclasses.replace(reference, sim=sim), policy, checkpoint, 1, how)


def _episodes_said(args: argparse.Namespace, episodes: int, delays: dict) -> str:
    """How many episodes ran, and with --episodes auto why they stopped there."""
    from ..results.replications import precise_enough

    if args.episodes != "auto":
        return f"{episodes} episodes"
    short = [f"{name} / {policy}" for (name, policy), d in delays.items() if not precise_enough(d.dropna())]
    reason = (
        "each layout's control delay known within 10 % (95 % interval)"
        if not short
        else f"the most --episodes auto runs; not within 10 % there: {', '.join(short)}"
    )
    return f"{episodes} episodes (--episodes auto: {reason})"


def _plans(args: argparse.Namespace) -> list:
    """[(layout name, policy name, config, policy, checkpoint)], everything checked before a run starts."""
    from ..config import ConfigError
    from ..policy.registry import make_policy
    from ..results.folder import check_out_dir, holds_results
    from ..results.replications import MAX_REPLICATIONS
    from ..sim.network import network_name, resolve_net

    check_seeds(args.seed, MAX_REPLICATIONS if args.episodes == "auto" else args.episodes)
    names = tuple(dict.fromkeys(args.policy or [DEFAULT_POLICY]))
    checkpoints = checkpoint_owner(names, args.checkpoint)
    net_names = [network_name(resolve_net(net)) for net in args.net]
    if len(set(net_names)) != len(net_names):
        raise ConfigError("--net: two layouts of the same file name; give each its own name")
    configs = [_config(args, net) for net in args.net]
    check_out_dir(args.out)
    if mode(args) == "new" and holds_results(args.out):
        raise ConfigError(f"--out {args.out}: holds results already (give --overwrite or --resume)")
    plans = []
    for config, name in zip(configs, net_names, strict=True):
        for policy_name in names:
            folder = args.out / name / policy_name
            sim = dataclasses.replace(
                config.sim,
                sumo_output=str(output_folder(folder / "sumo")),
                sumo_outputs=("tripinfo", "queue", "ssm"),
            )
            checkpoint = checkpoints.get(policy_name) or shipped(policy_name, config.sim.net)
            policy = make_policy(policy_name, checkpoint)
            plans.append((name, policy_name, dataclasses.replace(config, sim=sim).validate(), policy, checkpoint))
    return plans


def _config(args: argparse.Namespace, net):
    """The configuration of one layout: arrivals through the warm-up and the analysis period, then up to
    DRAIN_CAP for them to leave, no AV timing out before that (one still driving then is unfinished); a
    turning-count table checked against the layout (ConfigError naming the file and line it lacks)."""
    from ..config import ConfigError
    from ..sim.arrivals import demand_rates
    from ..sim.network import Network, resolve_net

    step = build_config(args.config).sim.step_length
    horizon = round((args.warmup + args.period) / step)
    cap = horizon + round(DRAIN_CAP / step)
    counts = args.demand.rows if isinstance(args.demand, TurningCounts) else None
    if counts is not None:
        try:
            demand_rates(Network(resolve_net(net)), (), counts)
        except ValueError as error:
            raise ConfigError(f"--demand {args.demand.path}: {error}") from None
    return build_config(
        args.config, net=net, horizon=horizon, max_episode_steps=cap, av_max_steps=cap, av_share=args.av_share,
        demand=None if counts else args.demand, turning_counts=counts,
    )  # fmt: skip


def _period(args: argparse.Namespace):
    """The analysis period of the options."""
    from ..runs.trips import Period

    return Period(args.warmup, args.period)


def _demand_text(demand) -> str:
    """A demand as folder names and tables give it: `600`, `1200/600/0/0` or the count table's file stem."""
    if isinstance(demand, TurningCounts):
        return demand.path.stem
    return "/".join(f"{r:g}" for r in demand)


def _evaluate(args: argparse.Namespace, folder: Path, config, policy, checkpoint, episodes: int, how: str):
    """The first `episodes` episodes of one layout and policy into `folder` (`how`: new, overwrite or
    resume, which runs only those not yet finished)."""
    from ..runs.evaluate import evaluate

    evaluate(
        config,
        policy,
        episodes,
        args.seed,
        folder,
        progress=not args.quiet,
        mode=how,
        policy_file=policy_file(checkpoint),
        workers=args.workers,
    )


def _report(args: argparse.Namespace, name: str, policy_name: str, config, networks: dict, episodes: int):
    """One layout and policy's row of compare.csv and its per-approach table, its conflict map drawn, from
    the tables and SUMO's outputs of its run. `networks` caches the layouts read."""
    import pandas as pd

    from ..runs.compare import layout_report, with_references
    from ..runs.compare_plots import conflict_map
    from ..sim.network import Network, mentions, resolve_net

    folder = args.out / name / policy_name
    if name not in networks:
        networks[name] = Network(resolve_net(config.sim.net))
    network = networks[name]
    period, step = _period(args), config.sim.step_length
    measures, approaches, movements, events = layout_report(
        folder, Path(config.sim.sumo_output), network, period, config.sim.vehicle.max_speed, step
    )
    roundabout = mentions(network.path, "roundabout")
    approaches, movements, measures["geometric delay [s]"] = with_references(
        approaches, movements, folder / "free-flow", folder / "saturated", period, step, network.signalised, roundabout
    )
    measures["worst approach LOS"] = max(approaches["LOS"], default="")
    measures["max v/c"] = float(approaches["v_c"].max())
    summary = pd.read_csv(folder / "summary.csv")
    kpis = dict(zip(summary["kpi"], summary["avg"], strict=True))
    row = {"network": name, "policy": policy_name, "episodes": episodes, **kpis, **measures}
    conflict_map(events, network, args.out / f"conflicts-{name}-{policy_name}.png", f"{policy_name} on {name}: "
                 f"where AVs collided and SUMO's SSM device saw conflicts ({episodes} episodes)")  # fmt: skip
    return row, approaches.assign(network=name, policy=policy_name), movements.assign(network=name, policy=policy_name)
