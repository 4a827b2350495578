"""Checkpoints that describe themselves: method, configuration, observation layout, the network trained on,
package version and commit, counters, and the learner's weights and optimisers; or, to ship, the actor's
weights alone with the same description (`save_actor`, what `evaluate` needs). Written atomically."""

from __future__ import annotations

import dataclasses
import io
from pathlib import Path

import torch

from .. import __version__
from ..io import atomic_write_bytes
from ..policy.actor import FORMAT, OBSERVATION_LAYOUT
from ..results import provenance
from ..results.provenance import file_sha256


def git_commit() -> str:
    """The checkout's commit, or '' outside a git checkout."""
    return (provenance.git_commit() or "").removesuffix("-dirty")


def describe(config, network) -> dict:
    """The self-description stored with every checkpoint."""
    return {
        "format": FORMAT,
        "method": config.learner.method,
        "config": dataclasses.asdict(config),
        "observation_layout": OBSERVATION_LAYOUT,
        "network": network.name,
        "network_sha256": file_sha256(network.path),
        "package_version": __version__,
        "commit": git_commit(),
    }


def save(path: str | Path, description: dict, learner_state: dict, training_state: dict) -> None:
    """Write a checkpoint atomically."""
    buffer = io.BytesIO()
    torch.save({**description, "learner": learner_state, "training": training_state}, buffer)
    atomic_write_bytes(path, buffer.getvalue())


ACTOR_ONLY = "actor"
"""`kind` of a checkpoint that holds the actor alone (no critics, optimisers, random states or episodes in
flight): what ships, under 1 MB with hidden 256; it drives `evaluate` but cannot be resumed."""


def save_actor(path: str | Path, description: dict, actor_state: dict, training_state: dict) -> None:
    """Write the actor's weights with the run's description, seed and counters atomically (`ACTOR_ONLY`)."""
    training = {"seed": training_state["seed"], "counters": training_state["counters"]}
    save(path, {**description, "kind": ACTOR_ONLY}, {"actor": actor_state}, training)


def ship(data: dict, path: str | Path) -> None:
    """Write the actor-only checkpoint of a loaded training checkpoint `data` (its own description kept)."""
    description = {k: v for k, v in data.items() if k not in ("learner", "training", "kind")}
    save_actor(path, description, data["learner"]["actor"], data["training"])
