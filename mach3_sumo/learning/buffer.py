"""Replay of whole planning intervals (slot arrays and mask), so that one graph pass of the global critic
gives Q^G for every agent of a sampled interval. Preallocated arrays, no per-transition objects."""

from __future__ import annotations

import os
from pathlib import Path
from typing import NamedTuple

import numpy as np

from ..env.arrays import Interval
from ..env.observation import OBSERVATION_SIZE, STATE_SIZE


class IntervalBatch(NamedTuple):
    """B sampled intervals, N slots each (float32 unless said)."""

    observation: np.ndarray
    """(B, N, 93) o_k."""
    state: np.ndarray
    """(B, N, 9) S_k."""
    action: np.ndarray
    """(B, N, 2) U_k."""
    mask: np.ndarray
    """(B, N) bool: the slot's AV acted in the interval."""
    reward: np.ndarray
    """(B, N) R^I."""
    global_reward: np.ndarray
    """(B, N) R^G."""
    next_observation: np.ndarray
    """(B, N, 93) o_{k+1} (the final observation of an AV that ended)."""
    next_state: np.ndarray
    """(B, N, 9) S_{k+1} over the same AVs."""
    terminal: np.ndarray
    """(B, N) zeta: 1 for success, collision, off-road and WR (no bootstrap), 0 otherwise."""
    guide_action: np.ndarray
    """(B, N, 2) the guide's preferred macro-action at o_k (zeros without a guide)."""


class IntervalBuffer:
    """A ring of `capacity` planning intervals with `n_slots` slots each."""

    FIELDS = (
        "observation",
        "state",
        "action",
        "mask",
        "reward",
        "global_reward",
        "next_observation",
        "next_state",
        "terminal",
        "guide_action",
    )

    def __init__(self, capacity: int, n_slots: int):
        self.capacity, self.n_slots = capacity, n_slots
        n, c = n_slots, capacity
        self.observation = np.zeros((c, n, OBSERVATION_SIZE), np.float32)
        self.state = np.zeros((c, n, STATE_SIZE), np.float32)
        self.action = np.zeros((c, n, 2), np.float32)
        self.mask = np.zeros((c, n), bool)
        self.reward = np.zeros((c, n), np.float32)
        self.global_reward = np.zeros((c, n), np.float32)
        self.next_observation = np.zeros((c, n, OBSERVATION_SIZE), np.float32)
        self.next_state = np.zeros((c, n, STATE_SIZE), np.float32)
        self.terminal = np.zeros((c, n), np.float32)
        self.guide_action = np.zeros((c, n, 2), np.float32)
        self.size = 0
        self.position = 0

    def add(
        self, observation: np.ndarray, state: np.ndarray, interval: Interval, guide_action: np.ndarray | None = None
    ) -> None:
        """Store one interval: the decision's observations and joint state, what the interval brought, and
        the guide's macro-actions (N, 2) for the decision (zeros when None)."""
        k = self.position
        self.guide_action[k] = 0.0 if guide_action is None else guide_action
        self.observation[k], self.state[k] = observation, state
        self.action[k], self.mask[k] = interval.macro_action, interval.acted
        self.reward[k], self.global_reward[k] = interval.reward, interval.global_reward
        self.next_observation[k], self.next_state[k] = interval.final_observation, interval.final_state
        self.terminal[k] = interval.terminated
        self.position = (k + 1) % self.capacity
        self.size = min(self.size + 1, self.capacity)

    def sample(self, count: int, rng: np.random.Generator) -> IntervalBatch:
        """`count` intervals drawn uniformly (with replacement)."""
        index = rng.integers(0, self.size, count)
        return IntervalBatch(*(getattr(self, name)[index] for name in self.FIELDS))

    def save(self, path: str | Path, tag: int = 0) -> None:
        """Write the filled part atomically (numpy .npz, straight to a temporary file), with `tag` (the
        training run's interval count) so that a resume can tell the buffer belongs to its checkpoint."""
        path = Path(path)
        tmp = path.with_name(f".{path.name}.{os.getpid()}.tmp.npz")
        try:
            np.savez(
                tmp,
                size=self.size,
                position=self.position,
                tag=tag,
                **{name: getattr(self, name)[: self.size] for name in self.FIELDS},
            )
            os.replace(tmp, path)
        finally:
            if tmp.exists():
                tmp.unlink()

    def load(self, path: str | Path) -> int:
        """Read what `save` wrote into a buffer of the same capacity and slots; return its tag."""
        with np.load(path) as data:
            size = int(data["size"])
            if size > self.capacity or data["observation"].shape[1:2] != (self.n_slots,):
                raise ValueError(f"{path}: a buffer of another size")
            for name in self.FIELDS:
                getattr(self, name)[:size] = data[name]
            self.size = size
            self.position = int(data["position"]) % self.capacity
            return int(data["tag"])
