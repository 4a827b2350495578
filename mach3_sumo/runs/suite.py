"""Evaluation suites: the networks, policies, seeds and checkpoints of a batch evaluation in a TOML file.

    # evaluation/table1.toml
    nets = ["roundabout", "intersection"]      # bundled names or .net.xml paths (relative to this file)
    policies = ["cruise", "yield", "sumo"]
    episodes = 20                               # seeds seed .. seed + episodes - 1
    seed = 0
    config = "my-config.toml"                   # optional: [sim], [planner], [tracker], [reward] tables
    reference = "yield"                         # optional: paired differences of every other policy to it
    [checkpoints]                               # optional: a checkpoint per learned policy, or a list of
    mach3 = "../training/checkpoints/mach3-intersection/actor.pt"   # several training runs' checkpoints
    hrl-itd3 = ["runs/hrl-1/actor.pt", "runs/hrl-2/actor.pt", "runs/hrl-3/actor.pt"]

`mach3-sumo evaluate --suite FILE` runs every (network, policy) combination, each of a policy's checkpoints
as a run of its own (POLICY/run-K/ when it has several).
"""

from __future__ import annotations

import tomllib
from dataclasses import dataclass, field
from pathlib import Path

from ..config import ConfigError

SUITE_KEYS = ("nets", "policies", "episodes", "seed", "config", "reference", "checkpoints")


@dataclass(frozen=True)
class Suite:
    """What a batch evaluation runs."""

    nets: tuple[str, ...]
    """Bundled network names or .net.xml paths."""
    policies: tuple[str, ...]
    episodes: int | None = None
    """Episodes per combination (None: the command's default)."""
    seed: int | None = None
    """Seed of the first episode (None: the command's default)."""
    config: Path | None = None
    """A TOML configuration for every run."""
    checkpoints: dict[str, tuple[Path, ...]] = field(default_factory=dict)
    """Checkpoints per learned policy, one per training run."""
    reference: str | None = None
    """The policy every other one's paired differences are taken to (None: none)."""


def load_suite(path: str | Path) -> Suite:
    """Read a suite file; ConfigError naming the file and what is wrong with it."""
    path = Path(path)
    where = f"--suite {path}"
    try:
        data = tomllib.loads(path.read_text())
    except FileNotFoundError:
        raise ConfigError(f"{where}: no such file") from None
    except (OSError, UnicodeDecodeError) as error:
        raise ConfigError(f"{where}: cannot read it ({error})") from None
    except tomllib.TOMLDecodeError as error:
        raise ConfigError(f"{where}: not valid TOML ({error})") from None
    unknown = sorted(set(data) - set(SUITE_KEYS))
    if unknown:
        raise ConfigError(f"{where}: unknown key {unknown[0]!r} (known: {', '.join(SUITE_KEYS)})")
    base = path.resolve().parent

    def names(key: str) -> tuple[str, ...]:
        value = data.get(key)
        if not isinstance(value, list) or not value or not all(isinstance(v, str) and v for v in value):
            raise ConfigError(f"{where}: {key} must be a non-empty list of strings")
        if len(set(value)) != len(value):
            raise ConfigError(f"{where}: {key} names one entry twice")
        return tuple(value)

    def whole(key: str, least: int) -> int | None:
        value = data.get(key)
        if value is None:
            return None
        if not isinstance(value, int) or isinstance(value, bool) or value < least:
            raise ConfigError(f"{where}: {key} must be an integer >= {least}, not {value!r}")
        return value

    def local(value) -> str:  # a .net.xml or other file path: relative to the suite file
        return str(base / value) if value.endswith(".xml") or "/" in value else value

    checkpoints = _checkpoint_lists(data.get("checkpoints", {}), where)
    policies = names("policies")
    reference = data.get("reference")
    if reference is not None and reference not in policies:
        raise ConfigError(f"{where}: reference = {reference!r} is not among the policies")
    stray = sorted(set(checkpoints) - set(policies))
    if stray:
        raise ConfigError(f"{where}: [checkpoints] names {stray[0]!r}, which is not among the policies")
    config = data.get("config")
    if config is not None and not isinstance(config, str):
        raise ConfigError(f"{where}: config must be a file name")
    return Suite(
        nets=tuple(local(net) for net in names("nets")),
        policies=policies,
        episodes=whole("episodes", 1),
        seed=whole("seed", 0),
        config=base / config if config else None,
        checkpoints={policy: tuple(base / file for file in files) for policy, files in checkpoints.items()},
        reference=reference,
    )


def _checkpoint_lists(table, where: str) -> dict[str, list[str]]:
    """[checkpoints] as {policy: [file, ...]} (a single file is a list of one); ConfigError otherwise."""
    wrong = ConfigError(f"{where}: [checkpoints] must map policy names to a checkpoint file or a list of them")
    if not isinstance(table, dict):
        raise wrong
    lists = {policy: [files] if isinstance(files, str) else files for policy, files in table.items()}
    if not all(isinstance(v, list) and v and all(isinstance(f, str) and f for f in v) for v in lists.values()):
        raise wrong
    if any(len(set(files)) != len(files) for files in lists.values()):
        raise ConfigError(f"{where}: [checkpoints] names one checkpoint twice for a policy")
    return lists
