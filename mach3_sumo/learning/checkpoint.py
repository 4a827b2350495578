"""Checkpoints that describe themselves: method, configuration, observation layout, the network trained on,
package version and commit, counters, and the learner's weights and optimisers. Written atomically."""

from __future__ import annotations

import dataclasses
import io
from pathlib import Path

import torch

from .. import __version__, provenance
from ..config import ConfigError
from ..env.observation import OBSERVATION_SIZE
from ..io import atomic_write_bytes
from ..provenance import file_sha256

FORMAT = 1
"""Version of the checkpoint layout."""
OBSERVATION_LAYOUT = f"mach3-sumo observation v1, {OBSERVATION_SIZE} entries (env/observation.py)"
"""What a policy was trained to see; a checkpoint with another layout is refused."""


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


def load(path: str | Path) -> dict:
    """Read a checkpoint; ConfigError (one line) when it is not one of ours or sees another observation."""
    path = Path(path)
    try:
        data = torch.load(path, map_location="cpu", weights_only=True)  # no code runs from a foreign file
    except FileNotFoundError:
        raise ConfigError(f"{path}: no such checkpoint") from None
    except Exception as error:  # torch raises assorted errors on foreign or broken files
        raise ConfigError(f"{path}: not a mach3-sumo checkpoint ({type(error).__name__})") from None
    if not isinstance(data, dict) or data.get("format") != FORMAT or "learner" not in data:
        raise ConfigError(f"{path}: not a mach3-sumo checkpoint (format {FORMAT} expected)")
    if data.get("observation_layout") != OBSERVATION_LAYOUT:
        raise ConfigError(
            f"{path}: trained on another observation layout ({data.get('observation_layout')!r}, "
            f"this version has {OBSERVATION_LAYOUT!r})"
        )
    return data
