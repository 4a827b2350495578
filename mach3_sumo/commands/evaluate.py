"""`mach3-sumo evaluate`: episodes of one or more policies on one or more networks (or the user's own SUMO
scenario); the ten KPIs to CSV, and a comparison table when there are several."""

from __future__ import annotations

import argparse
import dataclasses
from pathlib import Path

from .common import (
    DEFAULT_EPISODES,
    DEFAULT_POLICY,
    SCENARIO_AV_MAX_STEPS,
    SCENARIO_MAX_STEPS,
    add_again_options,
    add_scenario_options,
    build_config,
    check_seeds,
    checkpoint_owner,
    folder,
    integer,
    mode,
    output_folder,
    policy_file,
    positive_int,
    scenario_overrides,
    shipped,
    write_tables,
)


def register(commands) -> None:
    """Add `evaluate` to the sub-parsers `commands`."""
    from ..policy.registry import names

    parser = commands.add_parser(
        "evaluate", help="run episodes of one or more policies on one or more networks; the ten KPIs to CSV"
    )
    parser.set_defaults(func=cmd_evaluate)
    add_scenario_options(parser, several_nets=True)
    parser.add_argument(
        "--policy",
        nargs="+",
        action="extend",
        help=f"one or more of {', '.join(names())} [default: {DEFAULT_POLICY}]",
    )
    parser.add_argument("--checkpoint", type=Path, help="weights of the learned policy given (a file written by train)")
    _add_scenario_file_options(parser)
    _add_run_options(parser)


def _add_scenario_file_options(parser: argparse.ArgumentParser) -> None:
    parser.add_argument(
        "--sumocfg",
        type=Path,
        help="run your own SUMO scenario (network, demand, vehicle types, lights) instead of --net: the vehicles "
        "of --av-type, or --av-share of its passenger cars, become AVs (one run per episode seed)",
    )
    parser.add_argument("--av-type", dest="av_type", metavar="TYPE", help="with --sumocfg: the vType driven as AVs")
    parser.add_argument(
        "--max-steps",
        type=positive_int,
        dest="max_steps",
        help="with --sumocfg: end each run after this many 0.1 s steps [default: when the scenario ends]",
    )


def _add_run_options(parser: argparse.ArgumentParser) -> None:
    parser.add_argument(
        "--ray",
        metavar="auto|ADDRESS",
        help="run the episodes on a Ray cluster as --workers actors, one SUMO each (pip install 'mach3-sumo[ray]')",
    )
    parser.add_argument(
        "--sumo-output",
        type=folder,
        metavar="DIR",
        help="write SUMO's FCD and tripinfo files of every episode into DIR (DIR/NETWORK/POLICY/ for several)",
    )
    parser.add_argument(
        "--suite",
        type=Path,
        help="a TOML file naming nets, policies, episodes, seed, config and checkpoints (evaluation/*.toml)",
    )
    parser.add_argument(
        "--episodes", type=positive_int, help=f"episodes per network and policy [default: {DEFAULT_EPISODES}]"
    )
    parser.add_argument("--seed", type=integer, help="seed of the first episode; episode k uses seed + k [default: 0]")
    parser.add_argument(
        "--workers", type=positive_int, default=1, help="processes running episodes, one SUMO each [default: 1]"
    )
    parser.add_argument(
        "--out",
        type=folder,
        default=Path("results"),
        help="folder for vehicles.csv, episodes.csv, summary.csv; with several networks or policies one "
        "folder per network and policy inside it, and summary.csv, table.md, table.tex comparing them "
        "[default: results]",
    )
    parser.add_argument("--quiet", action="store_true", help="no progress bar")
    add_again_options(
        parser, "continue the run in --out after its last finished episode (same tables as an uninterrupted run)"
    )


def cmd_evaluate(args: argparse.Namespace) -> int:
    """Check everything (networks, policies, checkpoints, folders), then run each network and policy."""
    suite = _suite(args)
    episodes = args.episodes or suite.episodes or DEFAULT_EPISODES
    seed = args.seed if args.seed is not None else suite.seed if suite.seed is not None else 0
    check_seeds(
        seed, episodes, "--seed" if args.seed is not None or suite.seed is None else f"--suite {args.suite}: seed"
    )
    _check_options(args)
    base = build_config(
        args.config if args.config is not None else suite.config,
        **{**scenario_overrides(args), "net": None},  # the networks are the suite's
        av_type=args.av_type,
        sumocfg=str(args.sumocfg) if args.sumocfg is not None else None,
    )
    if args.sumocfg is not None:
        base = _scenario_config(base, args)
    plans, folders = _plans(args, suite, base)
    several = len(folders) > 1
    _check_out(args, several)
    runs: dict[tuple[str, str], list] = {}  # (network, policy) -> [(summary, folder)], one per checkpoint
    for (config, policy_name, policy, checkpoint), (network, _, run) in zip(plans, folders, strict=True):
        out = args.out / network / policy_name / run if several else args.out
        summary = _run(args, config, policy, checkpoint, episodes, seed, out)
        runs.setdefault((network, policy_name), []).append((summary, out))
    if several:
        _report_batch(args.out, runs, episodes, suite.reference)
    else:
        names = ("vehicles.csv", "episodes.csv", "summary.csv", "run.json")
        print(f"wrote {', '.join(str(args.out / name) for name in names)}")
    return 0


def _suite(args: argparse.Namespace):
    """What to run: the --suite file, or the networks, policies and checkpoint given."""
    from ..config import ConfigError
    from ..runs.suite import Suite, load_suite

    if args.suite is not None:
        given = [name for name in ("net", "policy", "checkpoint") if getattr(args, name) is not None]
        if given:
            what = {"net": "networks", "policy": "policies", "checkpoint": "checkpoints"}[given[0]]
            raise ConfigError(f"--suite: give the {what} in the suite file, not also as --{given[0]}")
        return load_suite(args.suite)
    policies = tuple(dict.fromkeys(args.policy or [DEFAULT_POLICY]))
    checkpoints = checkpoint_owner(policies, args.checkpoint, "several: a --suite file's [checkpoints]; ")
    return Suite(tuple(args.net or [None]), policies, checkpoints={p: (c,) for p, c in checkpoints.items()})


def _check_options(args: argparse.Namespace) -> None:
    """Options that do not go together; ConfigError naming the first."""
    from ..config import ConfigError

    if args.gui and args.ray is not None:
        raise ConfigError("--gui: not with --ray (the episodes run on the cluster's nodes)")
    if args.gui and args.workers > 1:
        raise ConfigError("--gui: one sumo-gui at a time; not with --workers")
    if args.sumocfg is not None and args.net:
        raise ConfigError("--net: not with --sumocfg (the scenario names its network)")
    if args.sumocfg is not None and (args.av_type is None) == (args.av_share is None):
        raise ConfigError("--sumocfg: give one of --av-type TYPE and --av-share FRACTION (which vehicles are AVs)")
    if args.sumocfg is None and (args.av_type is not None or args.max_steps is not None):
        raise ConfigError(f"--{'av-type' if args.av_type is not None else 'max-steps'}: only with --sumocfg")


def _scenario_config(base, args: argparse.Namespace):
    """The configuration of a run of the user's own scenario (`--sumocfg`), checked up front."""
    from ..config import ConfigError
    from ..sim.scenario import read_scenario, substeps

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


def _plans(args: argparse.Namespace, suite, base) -> tuple[list, list]:
    """[(config, policy name, policy, checkpoint)] per network, policy and checkpoint (a policy's training
    runs), and their [(network, policy, run)] folder names (run: "" for a policy of one checkpoint, else
    run-1, run-2, ...); everything made (and so checked) before the first episode runs."""
    from ..config import ConfigError
    from ..policy.registry import make_policy
    from ..sim.network import network_name, resolve_net

    plans, folders = [], []
    several = len(suite.nets) * len(suite.policies) > 1 or any(len(c) > 1 for c in suite.checkpoints.values())
    for net in suite.nets:
        config = base if net is None else dataclasses.replace(base, sim=dataclasses.replace(base.sim, net=net))
        config = config.validate()
        resolve_net(config.sim.net)
        for policy_name in suite.policies:
            checkpoints = suite.checkpoints.get(policy_name) or (shipped(policy_name, config.sim.net),)
            for k, checkpoint in enumerate(checkpoints):
                run = f"run-{k + 1}" if len(checkpoints) > 1 else ""
                plan_config = config
                if args.sumo_output is not None:
                    folder = args.sumo_output / network_name(config.sim.net) / policy_name / run
                    plan_config = _with_sumo_output(config, folder if several else args.sumo_output)
                plans.append((plan_config, policy_name, make_policy(policy_name, checkpoint), checkpoint))
                folders.append((network_name(config.sim.net), policy_name, run))
    if len(set(folders)) != len(folders):
        twice = next(f for f in folders if folders.count(f) > 1)
        raise ConfigError(f"--net: two networks named {twice[0]!r}; give each its own file name")
    return plans, folders


def _with_sumo_output(config, folder: Path):
    """`config` writing SUMO's own outputs into `folder` (made if missing)."""
    return dataclasses.replace(config, sim=dataclasses.replace(config.sim, sumo_output=str(output_folder(folder))))


def _check_out(args: argparse.Namespace, several: bool) -> None:
    """A batch starts only in an --out without results, unless told to overwrite or resume them."""
    from ..config import ConfigError
    from ..results.folder import check_out_dir, holds_results

    if several:
        check_out_dir(args.out)
    if several and mode(args) == "new" and holds_results(args.out):
        raise ConfigError(
            f"--out {args.out}: holds results already (give --overwrite to replace them or --resume to "
            "continue that batch)"
        )


def _run(args: argparse.Namespace, config, policy, checkpoint, episodes: int, seed: int, out: Path):
    """The episodes of one network and policy into `out`, their summary printed; the summary."""
    from ..results.kpi import format_summary
    from ..runs.evaluate import evaluate

    summary = evaluate(
        config,
        policy,
        episodes,
        seed,
        out,
        progress=not args.quiet,
        mode=mode(args),
        policy_file=policy_file(checkpoint),
        workers=args.workers,
        ray=args.ray,
    )
    print(summary.attrs["title"])
    print(format_summary(summary))
    return summary


def _report_batch(out: Path, runs: dict, episodes: int, reference: str | None) -> None:
    """The comparison of a batch's runs ({(network, policy): [(summary, folder)]}, a policy's training runs
    making one row) as out/summary.csv, table.md, table.tex, and printed; with a `reference` policy also
    out/paired.csv and its block in table.md."""
    from ..io import atomic_write_text
    from ..results.paired import paired_markdown, paired_table
    from ..results.tables import comparison, latex, markdown

    table = comparison([(network, policy, [s for s, _ in done]) for (network, policy), done in runs.items()])
    text = markdown(table, episodes)
    if reference is not None:
        folders: dict[str, dict[str, list[Path]]] = {}
        for (network, policy), done in runs.items():
            folders.setdefault(network, {})[policy] = [folder for _, folder in done]
        differences = paired_table(reference, folders)
        atomic_write_text(out / "paired.csv", differences.to_csv(index=False))
        text += "\n" + paired_markdown(differences)
    write_tables(out, table, text, latex(table))
    print(text)
    print(
        f"wrote {sum(map(len, runs.values()))} runs under {out}/<network>/<policy>/ and the comparison in "
        f"{out}/summary.csv, table.md, table.tex" + (", paired.csv" if reference is not None else "")
    )
