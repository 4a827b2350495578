"""What the commands share: the one-line-error parser, the option types, the scenario options, building the
configuration from a TOML file and the options given, and the checks made before the first episode runs."""

from __future__ import annotations

import argparse
import dataclasses
from pathlib import Path
from typing import NamedTuple

EXIT_USAGE = 2
DEFAULT_EPISODES = 20
"""Episodes per network and policy of `evaluate`, as the paper's tables."""
DEFAULT_POLICY = "yield"
"""Best of our own controllers until a learned policy ships (SUMO's drivers, `sumo`, are the human
reference, not our controller)."""
SCENARIO_AV_MAX_STEPS = 36_000
"""With --sumocfg: steps an AV may drive before it times out unless --av-max-steps says (an hour)."""
SCENARIO_MAX_STEPS = 10**9
"""With --sumocfg and no --max-steps: a run goes on until the scenario ends."""
SCENARIO_OPTIONS = (
    "net", "agents", "horizon", "av_max_steps", "background", "background_count", "demand", "av_share", "backend",
    "gui",
)  # fmt: skip
"""The `[sim]` fields that `add_scenario_options` adds an option for, under the same name."""


class Parser(argparse.ArgumentParser):
    """argparse with a one-line error (no usage dump)."""

    def error(self, message: str):
        """End with `PROG: error: MESSAGE` on stderr and exit code 2."""
        self.exit(EXIT_USAGE, f"{self.prog}: error: {message}\n")


def positive_int(text: str) -> int:
    """An option's integer, at least 1."""
    value = integer(text)
    if value < 1:
        raise argparse.ArgumentTypeError(f"must be at least 1, not {value}")
    return value


def integer(text: str) -> int:
    """An option's integer."""
    try:
        return int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"not an integer: {text!r}") from None


def number(text: str) -> float:
    """An option's number."""
    try:
        return float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"not a number: {text!r}") from None


def rate(text: str) -> float:
    """A flow in veh/h: finite and >= 0."""
    value = number(text)
    if not value >= 0 or value == float("inf"):
        raise argparse.ArgumentTypeError(f"must be a finite number >= 0 veh/h, not {text}")
    return value


def positive_float(text: str) -> float:
    """A finite number > 0."""
    value = number(text)
    if not 0 < value < float("inf"):
        raise argparse.ArgumentTypeError(f"must be a finite number > 0, not {text}")
    return value


def non_negative_float(text: str) -> float:
    """A finite number >= 0."""
    value = number(text)
    if not 0 <= value < float("inf"):
        raise argparse.ArgumentTypeError(f"must be a finite number >= 0, not {text}")
    return value


def demand(text: str) -> tuple[float, ...]:
    """`600` (veh/h on every approach) or `2400:0.4,0.2,0.2,0.2` (veh/h in all, shared out over the
    approaches in id order) -> rates per approach."""
    total, _, shares = text.partition(":")
    value = rate(total)
    if not shares:
        return (value,)
    try:
        parts = [float(x) for x in shares.split(",")]
    except ValueError:
        raise argparse.ArgumentTypeError(f"shares must be numbers separated by commas, not {shares!r}") from None
    if not all(0 <= x < float("inf") for x in parts) or sum(parts) <= 0:
        raise argparse.ArgumentTypeError(f"shares must be >= 0 with a positive sum, not {shares!r}")
    return tuple(value * x / sum(parts) for x in parts)


class TurningCounts(NamedTuple):
    """A turning-count table (`compare --demand FILE.csv`): its file and its (approach, movement, veh/h) rows."""

    path: Path
    rows: tuple[tuple[str, str, float], ...]


def demands(text: str) -> tuple[tuple[float, ...] | TurningCounts, ...]:
    """`compare --demand`: one `demand` (`2400:0.4,0.2,0.2,0.2` or `600`), a turning-count table
    (`counts.csv`, `turning_counts`), or a comma list of veh/h on every approach (`300,600,900`: a sweep)."""
    if text.lower().endswith(".csv"):
        return (turning_counts(Path(text)),)
    if ":" in text:
        return (demand(text),)
    return tuple((rate(part),) for part in text.split(","))


def turning_counts(path: Path) -> TurningCounts:
    """A CSV file with the columns approach,movement,veh_h: a compass point (N, NE, ..., numbered from the
    second entry sharing one: N2), left/through/right/u, and a rate >= 0 veh/h, one row per movement;
    ArgumentTypeError naming the file and the line otherwise."""
    import csv

    from ..sim.arrivals import MOVEMENTS
    from ..sim.movements import COMPASS

    try:
        with open(path, newline="") as file:
            lines = list(csv.reader(file))
    except OSError as error:
        raise argparse.ArgumentTypeError(f"{path}: cannot read it ({error.strerror})") from None
    if not lines or [c.strip() for c in lines[0]] != ["approach", "movement", "veh_h"]:
        raise argparse.ArgumentTypeError(f"{path}: line 1 must be the header approach,movement,veh_h")
    rows, seen = [], set()
    for number, line in enumerate(lines[1:], start=2):
        cells = [c.strip() for c in line]
        if not any(cells):
            continue
        where = f"{path} line {number} ({','.join(cells)})"
        if len(cells) != 3:
            raise argparse.ArgumentTypeError(f"{where}: give approach,movement,veh_h")
        approach, turn, value = cells
        if approach.rstrip("0123456789") not in COMPASS:
            raise argparse.ArgumentTypeError(f"{where}: the approach must be a compass point ({', '.join(COMPASS)})")
        if turn not in MOVEMENTS:
            raise argparse.ArgumentTypeError(f"{where}: the movement must be one of {', '.join(MOVEMENTS)}")
        try:
            veh_h = rate(value)
        except argparse.ArgumentTypeError as error:
            raise argparse.ArgumentTypeError(f"{where}: veh_h {error}") from None
        if (approach, turn) in seen:
            raise argparse.ArgumentTypeError(f"{where}: {approach} {turn} is given twice")
        seen.add((approach, turn))
        rows.append((approach, turn, veh_h))
    if not rows or sum(r[2] for r in rows) <= 0:
        raise argparse.ArgumentTypeError(f"{path}: no movement with a count above 0 veh/h")
    return TurningCounts(path, tuple(rows))


def shares(text: str) -> tuple[float, ...]:
    """`compare --av-share`: a fraction in [0, 1], or a comma list of them (a sweep)."""
    return tuple(share(part) for part in text.split(","))


def share(text: str) -> float:
    """A fraction in [0, 1]."""
    value = number(text)
    if not 0 <= value <= 1:
        raise argparse.ArgumentTypeError(f"must lie in [0, 1], not {text}")
    return value


def folder(text: str) -> Path:
    """An --out path: refused when empty (`Path("")` is the working folder, and results would land there)."""
    if not text.strip():
        raise argparse.ArgumentTypeError("must name a folder or file, not an empty string")
    return Path(text)


def port(text: str) -> int:
    """A TCP port, 1-65535."""
    value = integer(text)
    if not 1 <= value <= 65535:
        raise argparse.ArgumentTypeError(f"must be a TCP port, 1-65535, not {value}")
    return value


def add_scenario_options(parser: argparse.ArgumentParser, several_nets: bool = False) -> None:
    """The options of SCENARIO_OPTIONS and --config; `several_nets`: --net takes one or more networks."""
    if several_nets:
        parser.add_argument(
            "--net",
            nargs="+",
            action="extend",
            help="bundled networks (roundabout, intersection, signalised, signalised-large) or .net.xml paths, "
            "one or more [default: roundabout]",
        )
    else:
        parser.add_argument(
            "--net",
            help="bundled network (roundabout, intersection, signalised, signalised-large) or a .net.xml path "
            "[default: roundabout]",
        )
    parser.add_argument(
        "--agents", type=positive_int, help="AVs kept active at once [default: roundabout 40, intersection 30]"
    )
    parser.add_argument(
        "--horizon",
        type=positive_int,
        help="insertion horizon in 0.1 s steps: AVs enter only before it, then the episode drains [default: 1000]",
    )
    parser.add_argument(
        "--av-max-steps",
        type=positive_int,
        dest="av_max_steps",
        help="steps an AV may drive before it times out [default: 1000]",
    )
    _add_traffic_options(parser)
    parser.add_argument("--backend", choices=("libsumo", "traci"), help="SUMO API [default: libsumo]")
    parser.add_argument("--gui", action="store_true", default=None, help="show sumo-gui (TraCI; needs a display)")
    parser.add_argument(
        "--config",
        type=Path,
        help="TOML file with [sim], [planner], [tracker] and [reward] tables (options given here win)",
    )


def _add_traffic_options(parser: argparse.ArgumentParser) -> None:
    parser.add_argument(
        "--background", type=rate, metavar="VEH_PER_HOUR", help="SUMO-driven background traffic per entry [default: 0]"
    )
    parser.add_argument(
        "--background-count",
        type=integer,
        dest="background_count",
        metavar="N",
        help="SUMO-driven cars held in the network at once, each that leaves replaced (mixed traffic) [default: 0]",
    )
    parser.add_argument(
        "--demand",
        type=demand,
        metavar="VEH_PER_HOUR[:SHARES]",
        help="arrivals instead of a constant AV count: veh/h on every approach, or in all with per-approach "
        "shares (e.g. 2400:0.4,0.2,0.2,0.2, approaches in entry-edge id order), AVs and SUMO's drivers together",
    )
    parser.add_argument(
        "--av-share", type=share, dest="av_share", help="share of --demand that are AVs, the rest SUMO's [default: 1]"
    )


def scenario_overrides(args: argparse.Namespace) -> dict:
    """{field: value} of the scenario options (`add_scenario_options`) as given, None where not given."""
    return {name: getattr(args, name) for name in SCENARIO_OPTIONS}


def build_config(config_file: Path | None, **sim_overrides):
    """The Config of a run: the TOML `config_file` (--config) or the defaults, then the `[sim]` fields of
    `sim_overrides` that are not None (the options given win); validated, ConfigError otherwise."""
    from ..config import Config, load_config

    if config_file is not None:
        return load_config(config_file, **sim_overrides)
    config = Config()
    sim = dataclasses.replace(config.sim, **{k: v for k, v in sim_overrides.items() if v is not None})
    return dataclasses.replace(config, sim=sim).validate()


def add_again_options(parser: argparse.ArgumentParser, resume_help: str) -> None:
    """--overwrite and --resume, one or the other (`mode` reads them)."""
    again = parser.add_mutually_exclusive_group()
    again.add_argument("--overwrite", action="store_true", help="replace the results already in --out")
    again.add_argument("--resume", action="store_true", help=resume_help)


def mode(args: argparse.Namespace) -> str:
    """What to do with the results already in --out: "resume", "overwrite" or "new" (refuse any)."""
    return "resume" if args.resume else "overwrite" if args.overwrite else "new"


def check_seeds(seed: int, episodes: int, where: str = "--seed") -> None:
    """Evaluation seeds seed .. seed + episodes - 1 must lie below the validation and training seeds;
    ConfigError naming `where` otherwise."""
    from ..config import ConfigError
    from ..env.arrays import TRAIN_SEED_START, VALIDATION_SEED_START

    if not 0 <= seed or seed + episodes - 1 >= VALIDATION_SEED_START:
        raise ConfigError(
            f"{where} {seed}: evaluation seeds seed .. seed + episodes - 1 must lie in 0 .. "
            f"{VALIDATION_SEED_START - 1} (training selects its checkpoints on {VALIDATION_SEED_START} .. "
            f"{TRAIN_SEED_START - 1} and trains on {TRAIN_SEED_START} on)"
        )


def output_folder(folder: Path) -> Path:
    """Make a --sumo-output folder (ConfigError naming it when that is impossible); its absolute path."""
    from ..config import ConfigError

    try:
        folder.mkdir(parents=True, exist_ok=True)
    except OSError as error:
        raise ConfigError(f"--sumo-output {folder}: cannot make the folder ({error.strerror})") from None
    return folder.resolve()


def shipped(policy_name: str, net) -> Path | None:
    """A learned policy's shipped checkpoint for a network (saying so when it was trained on another one),
    None for a scripted policy or when none ships."""
    from ..policy.registry import REGISTRY, shipped_checkpoint
    from ..sim.network import resolve_net

    entry = REGISTRY.get(policy_name)
    if entry is None or not entry.needs_checkpoint:
        return None
    checkpoint, note = shipped_checkpoint(policy_name, resolve_net(net))
    if note:
        print(note)
    return checkpoint


def checkpoint_owner(policies, checkpoint: Path | None, hint: str = "") -> dict:
    """{policy: checkpoint} for --checkpoint: the one policy given (make_policy says whether it takes
    one), or the one learned policy among several; ConfigError otherwise."""
    from ..config import ConfigError
    from ..policy.registry import REGISTRY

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


def policy_file(checkpoint) -> str | None:
    """The absolute path of a checkpoint as a run records it, None for none."""
    return str(Path(checkpoint).resolve()) if checkpoint is not None else None


def write_tables(out: Path, table, markdown_text: str, latex_text: str) -> None:
    """A comparison as out/summary.csv, table.md and table.tex."""
    from ..io import atomic_write_text

    atomic_write_text(out / "summary.csv", table.to_csv(index=False))
    atomic_write_text(out / "table.md", markdown_text)
    atomic_write_text(out / "table.tex", latex_text)
