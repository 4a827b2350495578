"""The cooperative TD3 update of MACH3 (paper §3.1, eqs. 1-3), in plain torch.

Per critic update, on B sampled intervals with all their agents (mask (B, N)):

    u'    = clip(pi_targ(o') + clip(eps, -c, c), 0, 1),  eps ~ N(0, sigma)          for every agent
    y^I   = R^I + gamma (1 - zeta) min_l Q^I_l,targ(o', u')                          (eq. 1)
    y^G   = R^G + gamma (1 - zeta) min_l Q^G_l,targ(o', U', S')                      (eq. 2)

the twin local and twin global critics regress on them (mean squared error over the agents). Every
`policy_delay` updates the actor follows eq. 3 on P sampled (interval, agent) pairs,

    L = -mean[ Q^I_1(o_i, pi(o_i)) + omega_G Q^G_1(o_i, (pi(o_i), U without i), S) ]

each pair one graph with only agent i's macro-action replaced by the policy's (exact in expectation), and
every target network moves by polyak averaging. A timeout or an episode cut is a truncation: zeta = 0 and
the target bootstraps from the AV's final observation.
"""

from __future__ import annotations

import copy
from typing import NamedTuple

import numpy as np
import torch

from ..config import LearnerConfig
from ..policy.actor import Actor
from .buffer import IntervalBatch
from .networks import GlobalCritic, LocalCritic, polyak_update


class Losses(NamedTuple):
    local: float
    global_: float
    actor: float | None
    """None on updates without an actor step."""


class Mach3Learner:
    """Actor, critics, their targets and optimisers, and the update."""

    def __init__(self, config: LearnerConfig = LearnerConfig(), seed: int = 0):
        self.config = config
        torch.manual_seed(seed)
        self.generator = torch.Generator().manual_seed(seed)
        h = config.hidden
        self.actor = Actor(h)
        self.local = torch.nn.ModuleList([LocalCritic(h), LocalCritic(h)])
        self.uses_global = config.global_critic != "none"
        pooling = config.global_critic if self.uses_global else "mean"
        self.global_ = torch.nn.ModuleList([GlobalCritic(h, config.gat_heads, pooling) for _ in range(2)])
        self.actor_target = copy.deepcopy(self.actor)
        self.local_target = copy.deepcopy(self.local)
        self.global_target = copy.deepcopy(self.global_)
        self.actor_optimizer = torch.optim.Adam(self.actor.parameters(), lr=config.actor_lr, fused=True)
        critics = list(self.local.parameters()) + (list(self.global_.parameters()) if self.uses_global else [])
        self.critic_optimizer = torch.optim.Adam(critics, lr=config.critic_lr, fused=True)
        self.updates = 0

    # -- acting ---------------------------------------------------------------------------------------
    @torch.no_grad()
    def act(self, observation: np.ndarray, noise: float = 0.0, rng: np.random.Generator | None = None) -> np.ndarray:
        """Macro-actions (M, 2) in [0, 1]^2 for observations (M, 93), with Gaussian exploration `noise`."""
        u = self.actor(torch.as_tensor(observation, dtype=torch.float32)).numpy().astype(np.float64)
        if noise > 0:
            u = u + (rng or np.random.default_rng()).normal(0.0, noise, u.shape)
        return np.clip(u, 0.0, 1.0)

    # -- learning -------------------------------------------------------------------------------------
    def update(self, batch: IntervalBatch, rng: np.random.Generator, critic_only: bool = False) -> Losses:
        """One critic update (and, every policy_delay, an actor and target update) on a batch of intervals.
        `critic_only`: the critics and their targets learn, the actor and its target stay (pre-training)."""
        c = self.config
        t = {name: torch.as_tensor(value) for name, value in batch._asdict().items()}
        mask = t["mask"]
        weight = mask.float()
        count = weight.sum().clamp(min=1.0)
        y_local, y_global = self.targets(t)
        local_loss = sum(((q(t["observation"], t["action"]) - y_local) ** 2 * weight).sum() / count for q in self.local)
        loss = local_loss
        global_loss = torch.zeros(())
        if self.uses_global:
            global_loss = sum(
                ((q(t["observation"], t["action"], t["state"], mask) - y_global) ** 2 * weight).sum() / count
                for q in self.global_
            )
            loss = loss + global_loss
        self.critic_optimizer.zero_grad()
        loss.backward()
        self.critic_optimizer.step()
        self.updates += 1
        actor_loss = None
        if self.updates % c.policy_delay == 0:
            if not critic_only:
                actor_loss = float(self._actor_step(t, rng))
                polyak_update(self.actor, self.actor_target, c.tau)
            polyak_update(self.local, self.local_target, c.tau)
            if self.uses_global:
                polyak_update(self.global_, self.global_target, c.tau)
        return Losses(local_loss.item(), global_loss.item(), actor_loss)

    @torch.no_grad()
    def targets(self, t: dict) -> tuple[torch.Tensor, torch.Tensor | None]:
        """y^I (eq. 1) and y^G (eq. 2, None without a global critic) for every slot of a batch (tensors)."""
        c = self.config
        noise = (torch.randn(t["action"].shape, generator=self.generator) * c.policy_noise).clamp(
            -c.noise_clip, c.noise_clip
        )
        next_action = (self.actor_target(t["next_observation"]) + noise).clamp(0.0, 1.0)
        keep = c.gamma * (1.0 - t["terminal"])
        q_local = torch.min(*(q(t["next_observation"], next_action) for q in self.local_target))
        y_global = None
        if self.uses_global:
            q_global = torch.min(
                *(q(t["next_observation"], next_action, t["next_state"], t["mask"]) for q in self.global_target)
            )
            y_global = t["global_reward"] + keep * q_global
        return t["reward"] + keep * q_local, y_global

    def actor_loss(self, t: dict, pairs: tuple[torch.Tensor, torch.Tensor]) -> torch.Tensor:
        """Eq. 3 on (interval, agent) pairs: only agent i's macro-action is the policy's in its graph. With
        `guide_weight` w > 0: -J / mean|J| + w mean[f ||pi - u_guide||^2] instead, f = 1 or, with
        `guide_filter`, 1{J(u_guide) > J(pi)}, and w annealed by `guide_share` (`LearnerConfig.guide_weight`)."""
        rows, agents = pairs
        u = self.actor(t["observation"][rows, agents])
        guide = t["guide_action"][rows, agents]
        objective = self.objective(t, pairs, u)
        weight = self.config.guide_weight
        if weight <= 0:
            return -objective.mean()
        weight *= self.guide_share()
        imitation = ((u - guide) ** 2).sum(-1)
        if self.config.guide_filter:
            with torch.no_grad():
                imitation = imitation * (self.objective(t, pairs, guide) > objective).float()  # the Q-filter
        return -objective.mean() / objective.abs().mean().detach().clamp(min=1e-6) + weight * imitation.mean()

    def guide_share(self) -> float:
        """The share of `guide_weight` the guide term has now: 1, or falling linearly to 0 over
        `guide_anneal_updates` critic updates."""
        anneal = self.config.guide_anneal_updates
        return max(0.0, 1.0 - self.updates / anneal) if anneal else 1.0

    def objective(self, t: dict, pairs: tuple[torch.Tensor, torch.Tensor], u: torch.Tensor) -> torch.Tensor:
        """J_i = Q^I_1(o_i, u_i) + omega_G Q^G_1(o_i, (u_i, U without i), S) for (interval, agent) pairs, each
        with the macro-action u (P, 2) in place of the agent's own in its interval's graph."""
        rows, agents = pairs
        index = torch.arange(len(rows))
        observation = t["observation"][rows]  # (P, N, 93): each pair's whole interval
        own = observation[index, agents]
        value = self.local[0](own, u)
        if self.config.omega_g > 0 and self.uses_global:
            actions = t["action"][rows].clone()
            actions[index, agents] = u
            q = self.global_[0].node_value(own, actions, t["state"][rows], t["mask"][rows], agents)
            value = value + self.config.omega_g * q
        return value

    def _actor_step(self, t: dict, rng: np.random.Generator) -> torch.Tensor:
        rows, agents = np.nonzero(t["mask"].numpy())
        pick = rng.integers(0, len(rows), min(self.config.actor_pairs, len(rows)))
        critics = [*self.local.parameters(), *self.global_.parameters()]
        for p in critics:  # the actor's step needs no critic gradients: skip their weight products
            p.requires_grad_(False)
        try:
            loss = self.actor_loss(t, (torch.as_tensor(rows[pick]), torch.as_tensor(agents[pick])))
            self.actor_optimizer.zero_grad()
            loss.backward()
        finally:
            for p in critics:
                p.requires_grad_(True)
        self.actor_optimizer.step()
        return loss.detach()

    def clone_step(self, batch: IntervalBatch) -> float:
        """One behaviour-cloning step of the actor on every agent of a batch: mean ||pi(o) - u_guide||^2
        (pre-training; no critic pass, so it is cheap). The actor's target follows it exactly."""
        mask = torch.as_tensor(batch.mask)
        u = self.actor(torch.as_tensor(batch.observation)[mask])
        loss = ((u - torch.as_tensor(batch.guide_action)[mask]) ** 2).sum(-1).mean()
        self.actor_optimizer.zero_grad()
        loss.backward()
        self.actor_optimizer.step()
        self.actor_target.load_state_dict(self.actor.state_dict())
        return loss.item()

    def set_actor_lr(self, lr: float) -> None:
        """Set the actor optimiser's learning rate (cloning runs at its own)."""
        for group in self.actor_optimizer.param_groups:
            group["lr"] = lr

    # -- checkpoints ----------------------------------------------------------------------------------
    def state_dict(self) -> dict:
        return {
            "actor": self.actor.state_dict(),
            "local": self.local.state_dict(),
            "global": self.global_.state_dict(),
            "actor_target": self.actor_target.state_dict(),
            "local_target": self.local_target.state_dict(),
            "global_target": self.global_target.state_dict(),
            "actor_optimizer": self.actor_optimizer.state_dict(),
            "critic_optimizer": self.critic_optimizer.state_dict(),
            "updates": self.updates,
            "generator": self.generator.get_state(),
        }

    def load_state_dict(self, state: dict) -> None:
        self.actor.load_state_dict(state["actor"])
        self.local.load_state_dict(state["local"])
        self.global_.load_state_dict(state["global"])
        self.actor_target.load_state_dict(state["actor_target"])
        self.local_target.load_state_dict(state["local_target"])
        self.global_target.load_state_dict(state["global_target"])
        self.actor_optimizer.load_state_dict(state["actor_optimizer"])
        self.critic_optimizer.load_state_dict(state["critic_optimizer"])
        self.updates = state["updates"]
        self.generator.set_state(state["generator"])
