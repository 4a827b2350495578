"""Evaluation suites: the networks, policies, seeds and checkpoints of a batch evaluation in a TOML file.

    # evaluation/table1.toml
    nets = ["roundabout", "intersection"]      # bundled names or .net.xml paths (relative to this file)
    policies = ["cruise", "yield", "sumo"]
    episodes = 20                               # seeds seed .. seed + episodes - 1
    seed = 0
    config = "my-config.toml"                   # optional: [sim], [planner], [tracker], [reward] tables
    [checkpoints]                               # optional: a checkpoint per learned policy
    mach3 = "../training/checkpoints/mach3-intersection/actor.pt"

`mach3-sumo evaluate --suite FILE` runs every (network, policy) combination.
"""

from __future__ import annotations

import tomllib
from dataclasses import dataclass, field
from pathlib import Path

from ..config import ConfigError

SUITE_KEYS = ("nets", "policies", "episodes", "seed", "config", "checkpoints")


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
    checkpoints: dict[str, Path] = field(default_factory=dict)
    """Checkpoint per learned policy."""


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

    checkpoints = data.get("checkpoints", {})
    if not isinstance(checkpoints, dict) or not all(isinstance(v, str) for v in checkpoints.values()):
        raise ConfigError(f"{where}: [checkpoints] must map policy names to checkpoint files")
    policies = names("policies")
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
        checkpoints={policy: base / file for policy, file in checkpoints.items()},
    )
