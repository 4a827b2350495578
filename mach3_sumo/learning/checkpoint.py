"""Checkpoints that describe themselves: method, configuration, observation layout, the network trained on,
package version and commit, counters, and the learner's weights and optimisers. Written atomically."""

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
