"""The HLL's actor (paper §3.1), shared by every agent, and reading it from a checkpoint: what a learned
policy needs to act. The critics and the writing of checkpoints are the learner's (`learning/`)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import torch
from torch import nn

from ..config import ConfigError
from ..env.observation import OBSERVATION_SIZE

ACTION_SIZE = 2
FORMAT = 1
"""Version of the checkpoint layout."""
OBSERVATION_LAYOUT = f"mach3-sumo observation v1, {OBSERVATION_SIZE} entries (env/observation.py)"
"""What a policy was trained to see; a checkpoint with another layout is refused."""


def mlp(sizes: list[int], out_activation: nn.Module | None = None) -> nn.Sequential:
    """Linear layers with ReLU between them (and `out_activation` after the last)."""
    layers: list[nn.Module] = []
    for k, (a, b) in enumerate(zip(sizes[:-1], sizes[1:], strict=True)):
        layers.append(nn.Linear(a, b))
        if k < len(sizes) - 2:
            layers.append(nn.ReLU())
    if out_activation is not None:
        layers.append(out_activation)
    return nn.Sequential(*layers)


class Actor(nn.Module):
    """pi(o) -> u in [0, 1]^2 (sigmoid output), shared by every agent."""

    def __init__(self, hidden: int = 256):
        super().__init__()
        self.net = mlp([OBSERVATION_SIZE, hidden, hidden, ACTION_SIZE], nn.Sigmoid())

    def forward(self, observation: torch.Tensor) -> torch.Tensor:
        return self.net(observation)


ACTION_GRID = 1e-6
"""What a learned HLL's macro-action is rounded to [1] (the target speed to 1e-6 v_max, 8.3e-6 m/s)."""


class PortableActor:
    """The actor's forward pass in float64 numpy, its macro-action rounded to ACTION_GRID: the same decisions
    on any x86-64 CPU. Why: torch's float32 kernels differ per CPU (`ATEN_CPU_CAPABILITY` avx512 / avx2 /
    default) in the last bits, and a decision a last bit flips sends the whole episode elsewhere (the same
    checkpoint and seed gave SR 76.1 and 85.9 on two machines). Differences between CPUs' float64 kernels
    (BLAS, numpy's SIMD exp) are ~1e-15, so a rounded value changes only when it lies that close to a grid
    boundary: about one value in 1e9.

    Args:
        actor: the trained actor (its weights are copied; float32 values are exact in float64).
    """

    def __init__(self, actor: Actor):
        kinds = [type(layer) for layer in actor.net]
        if kinds != [nn.Linear, nn.ReLU] * (len(kinds) // 2 - 1) + [nn.Linear, nn.Sigmoid]:
            raise ValueError(f"PortableActor: Linear and ReLU layers, then Linear and Sigmoid, not {kinds}")
        linear = [layer for layer in actor.net if isinstance(layer, nn.Linear)]
        self.layers = [
            (layer.weight.detach().double().numpy().T.copy(), layer.bias.detach().double().numpy()) for layer in linear
        ]

    def __call__(self, observation: np.ndarray) -> np.ndarray:
        """u (M, 2) in [0, 1]^2 for observations (M, OBSERVATION_SIZE)."""
        h = np.asarray(observation, dtype=np.float64)
        for k, (weight, bias) in enumerate(self.layers):
            h = h @ weight + bias
            if k < len(self.layers) - 1:
                h = np.maximum(h, 0.0)
        with np.errstate(over="ignore"):  # exp(-z) for z << 0 is inf, and u then 0 as it should be
            u = 1.0 / (1.0 + np.exp(-h))
        return np.round(u / ACTION_GRID) * ACTION_GRID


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
