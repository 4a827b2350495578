"""The learned HLL: the actor of a checkpoint written by `mach3-sumo train`, deciding from observations."""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path
from typing import Any

import numpy as np

from ..config import ConfigError
from .actor import Actor, PortableActor, load
from .scripted import SPEED_STEP, YieldHLL


def with_fallbacks(u: np.ndarray, speed: np.ndarray, max_speed: float) -> np.ndarray:
    """A learned HLL's macro-actions (M, 2) with the alternatives the planner tries where one has no valid
    trajectory, (M, 4, 2): u itself; its target speed brought within SPEED_STEP [m/s] of the AV's speed
    `speed` (M,) [m/s]; the same keeping the lane (u_lambda 0.5); the lane kept at the present speed.

    Why: the lattice plans to the target speed itself (FRENETIX samples a band of end speeds around it), so
    a target more than about 3 m/s from the present speed has no trajectory (v_max from standstill never
    has); without fallbacks 41 % of a cloned actor's AVs ended WR on the intersection. The scripted HLLs
    give fallbacks too. The macro-action that was planned is the one stored for learning."""
    u = np.asarray(u, dtype=np.float64)
    low = np.clip((speed - SPEED_STEP) / max_speed, 0.0, 1.0)
    high = np.clip((speed + SPEED_STEP) / max_speed, 0.0, 1.0)
    near = np.column_stack([u[:, 0], np.clip(u[:, 1], low, high)])
    keep_lane = np.column_stack([np.full(len(u), 0.5), near[:, 1]])
    hold = np.column_stack([np.full(len(u), 0.5), np.clip(speed / max_speed, 0.0, 1.0)])
    return np.stack([u, near, keep_lane, hold], axis=1)


def shielded(holds: np.ndarray, ruled: np.ndarray, alternatives: np.ndarray) -> np.ndarray:
    """The shield (`LearnerConfig.shield`): the rule's macro-actions `ruled` (M, K, 2) for the AVs it holds
    back (`holds` (M,) bool), the actor's `alternatives` (M, K, 2) for the others."""
    return np.where(holds[:, None, None], ruled, alternatives)


class Shield:
    """`yield` overriding an actor (`LearnerConfig.shield`): it says which AVs it takes over, those it holds
    back (queueing, giving way, stopping for a light) and, with `approach` [s] (`LearnerConfig.shield_approach`)
    not None, every AV at most that long from the next junction's entry or inside one, and gives its
    macro-actions for them."""

    def __init__(self, approach: float | None = None):
        self.rule = YieldHLL()
        self.approach = approach

    @staticmethod
    def of(learner: Mapping[str, Any]) -> Shield | None:
        """The shield of a recipe's `[learner]` table (as `dataclasses.asdict` gives it), None without one;
        a key missing from an older checkpoint's table reads as off."""
        if not learner.get("shield", False):
            return None
        approach = learner.get("shield_approach", -1.0)
        return Shield(approach if approach >= 0 else None)

    def decide(self, world) -> tuple[np.ndarray, np.ndarray]:
        """For the deciding AVs of `world`: which the shield takes over (M,) bool and yield's macro-actions
        (M, K, 2)."""
        holds, ruled = self.rule.decide(world)
        if self.approach is not None:
            holds = holds | (self.rule.time_to_junction(world, world.slots)[0] <= self.approach)
        return holds, ruled


class ActorHLL:
    """An actor as an HLL: its macro-actions through `PortableActor` (the same numbers on any x86-64 CPU)
    with `with_fallbacks`, and, with a `shield`, `yield`'s where the shield takes over (`shielded`).

    Args:
        actor: the actor network.
        shield: the shield of the recipe it was trained with (`Shield.of`), or None.
    """

    name = "actor"

    def __init__(self, actor: Actor, shield: Shield | None = None):
        self.actor = PortableActor(actor)
        self.shield = shield

    def macro_actions(self, observation: np.ndarray, previous: np.ndarray, world) -> np.ndarray:
        """(M, 4, 2) macro-actions in [0, 1]^2 for the M deciding AVs: the actor's, then its fallbacks."""
        alternatives = with_fallbacks(self.actor(observation), world.speed[world.slots], world.vehicle.max_speed)
        if self.shield is None:
            return alternatives
        return shielded(*self.shield.decide(world), alternatives)


class LearnedHLL(ActorHLL):
    """The actor of a checkpoint written by `mach3-sumo train`, deciding from observations (deterministic,
    no exploration noise), shielded where its recipe was.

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
        learner = data["config"]["learner"]
        actor = Actor(learner["hidden"])
        actor.load_state_dict(data["learner"]["actor"])
        super().__init__(actor, Shield.of(learner))
        self.name = name or data["method"]
