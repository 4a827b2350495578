"""The policies `evaluate` (and later `train`, `compare`, `attach`) can run, by name.

The CLI resolves a name (and a checkpoint) here and hands the policy object down; no lower layer imports
this registry. A policy is either an HLL (`macro_actions(observation, previous, world)`, driven through
the array interface on the shared decision clock, with the planner and tracker below it) or a primitive
policy (`act(sim)`: steering and acceleration every step); `policy.scripted` describes both.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Callable

from ..config import ConfigError


@dataclass(frozen=True)
class PolicyEntry:
    """One registered policy."""

    name: str
    description: str
    build: Callable[[Path | None], object]
    """Makes the policy object from an optional checkpoint file."""
    needs_checkpoint: bool = False
    """A learned policy: it loads weights from a checkpoint (a shipped default or --checkpoint FILE)."""
    hierarchical: bool = True
    """An HLL (macro-actions through the planner and tracker), not a primitive policy."""


REGISTRY: dict[str, PolicyEntry] = {}


def register(entry: PolicyEntry) -> PolicyEntry:
    """Add a policy to the registry (a later entry of the same name replaces the earlier one)."""
    REGISTRY[entry.name] = entry
    return entry


def names() -> list[str]:
    """Registered policy names, in registration order."""
    return list(REGISTRY)


def make_policy(name: str, checkpoint: str | Path | None = None):
    """The policy object for `name`. Raises ConfigError naming --policy or --checkpoint when it is unknown,
    or when a checkpoint is given to a policy that takes none."""
    entry = REGISTRY.get(name)
    if entry is None:
        raise ConfigError(f"--policy: unknown policy {name!r} (choose from {', '.join(REGISTRY)})")
    if checkpoint is not None and not entry.needs_checkpoint:
        raise ConfigError(f"--checkpoint: policy {name!r} takes no checkpoint (it is not learned)")
    if checkpoint is not None and Path(checkpoint).is_dir():
        raise ConfigError(f"--checkpoint: {checkpoint}: is a folder, not a checkpoint file")
    if checkpoint is not None and not Path(checkpoint).is_file():
        raise ConfigError(f"--checkpoint: {checkpoint}: no such file")
    return entry.build(Path(checkpoint) if checkpoint is not None else None)


SHIPPED_CHECKPOINTS_ENV = "MACH3_SUMO_CHECKPOINTS"
"""Environment variable naming another folder of shipped checkpoints (METHOD-NETWORK/checkpoint.pt)."""


def shipped_checkpoint_dir() -> Path:
    """Where the trained checkpoints that ship live: `training/checkpoints/` of the source checkout (or the
    folder named by $MACH3_SUMO_CHECKPOINTS)."""
    import os

    from ..sim.network import data_dir

    override = os.environ.get(SHIPPED_CHECKPOINTS_ENV)
    return Path(override) if override else data_dir("training") / "checkpoints"


def shipped_checkpoint(name: str, net_file: Path) -> tuple[Path | None, str | None]:
    """The shipped checkpoint of learned policy `name` for a network file, and a note when it was trained
    on another network: a bundled network's own, else the most similar bundled network's (the roundabout
    for a network with a roundabout, else the intersection). (None, None) when none ships."""
    from ..sim.network import BUNDLED_NETWORKS, mentions, network_name

    own = network_name(net_file)
    bundled = own in BUNDLED_NETWORKS and net_file.parent.resolve() == _bundled_dir()
    if bundled and (shipped_checkpoint_dir() / f"{name}-{own}" / "checkpoint.pt").is_file():
        base = own
    else:  # a user's network, or a bundled one no checkpoint was trained on (the signalised ones)
        base = "roundabout" if mentions(net_file, "roundabout") else "intersection"
    path = shipped_checkpoint_dir() / f"{name}-{base}" / "checkpoint.pt"
    if not path.is_file():
        return None, None
    note = (
        None
        if base == own
        else f"{name} on {own}: the shipped checkpoint of the {base} (the most similar bundled network)"
    )
    return path, note


def _bundled_dir() -> Path:
    from ..sim.network import data_dir

    return data_dir("networks").resolve()


def is_hierarchical(policy) -> bool:
    """The policy gives macro-actions (an HLL) rather than steering and acceleration."""
    return hasattr(policy, "macro_actions")


def _register_scripted() -> None:
    from . import scripted

    register(
        PolicyEntry(
            "yield",
            "keep the lane, queue behind leaders, give way at junctions first come first "
            "served (best of the scripted HLLs)",
            lambda _: scripted.YieldHLL(),
        )
    )
    register(PolicyEntry("cruise", "keep the lane at v_max", lambda _: scripted.CruiseHLL()))
    register(
        PolicyEntry(
            "sumo",
            "SUMO's own car-following and lane-change models drive the AVs",
            lambda _: scripted.SumoPolicy(),
            hierarchical=False,
        )
    )
    register(
        PolicyEntry(
            "track",
            "pure pursuit along the reference path at v_max, blind to others",
            lambda _: scripted.TrackPolicy(),
            hierarchical=False,
        )
    )


def _learned(method: str):
    def build(checkpoint: Path | None):
        from .learned import LearnedHLL

        if checkpoint is None:
            raise ConfigError(
                f"--policy {method}: give --checkpoint FILE (a file written by mach3-sumo train); "
                f"no trained {method} checkpoint ships in {shipped_checkpoint_dir()} for this network"
            )
        return LearnedHLL(checkpoint, method)

    return build


def _register_learned() -> None:
    from ..config import METHODS

    for method in METHODS:
        register(
            PolicyEntry(
                method,
                f"learned HLL ({method}) from a checkpoint of mach3-sumo train",
                _learned(method),
                needs_checkpoint=True,
            )
        )


_register_scripted()
_register_learned()
