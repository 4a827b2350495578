"""The learned HLL: the actor of a checkpoint written by `mach3-sumo train`, deciding from observations."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import torch

from ..config import ConfigError
from ..learning.checkpoint import load
from ..learning.networks import Actor


class LearnedHLL:
    """Macro-actions pi(o) of a trained actor (deterministic, no exploration noise).

    Args:
        checkpoint: a file written by `mach3-sumo train`.
        name: the policy's name in tables (the checkpoint's method when not given).
    """

    def __init__(self, checkpoint: str | Path, name: str | None = None):
        data = load(checkpoint)
        if name is not None and data["method"] != name:
            raise ConfigError(f"--checkpoint: {checkpoint} holds a {data['method']} policy, not {name}")
        self.checkpoint = Path(checkpoint)
        self.description = {k: v for k, v in data.items() if k not in ("learner", "training")}
        self.name = name or data["method"]
        self.actor = Actor(data["config"]["learner"]["hidden"])
        self.actor.load_state_dict(data["learner"]["actor"])
        self.actor.eval()

    @torch.no_grad()
    def macro_actions(self, observation: np.ndarray, previous: np.ndarray, world) -> np.ndarray:
        """(M, 2) macro-actions in [0, 1]^2 for the M deciding AVs."""
        u = self.actor(torch.as_tensor(np.asarray(observation, dtype=np.float32))).numpy()
        return u.astype(np.float64)
