"""The learner's networks and TD3 update: shapes and masks, attention, polyak averaging, where gradients
flow, omega_G, truncation against termination, determinism."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest
import torch

from mach3_sumo.config import LearnerConfig
from mach3_sumo.learning.buffer import IntervalBatch
from mach3_sumo.learning.networks import GlobalCritic, polyak_update
from mach3_sumo.learning.td3 import Mach3Learner

SMALL = LearnerConfig(hidden=32, gat_heads=2, actor_pairs=8, policy_delay=1)


def batch(b=3, n=7, active=5, seed=0, terminal=0.0) -> IntervalBatch:
    rng = np.random.default_rng(seed)
    mask = np.zeros((b, n), bool)
    mask[:, :active] = True
    f = lambda *shape: rng.normal(size=shape).astype(np.float32)  # noqa: E731
    return IntervalBatch(
        f(b, n, 93),
        f(b, n, 9),
        rng.uniform(size=(b, n, 2)).astype(np.float32),
        mask,
        f(b, n),
        f(b, n),
        f(b, n, 93),
        f(b, n, 9),
        np.full((b, n), terminal, np.float32),
        rng.uniform(size=(b, n, 2)).astype(np.float32),
    )


@pytest.mark.parametrize("n,active", [(1, 1), (7, 3), (40, 40)])
def test_global_critic_shapes_masks_and_attention(n, active):
    critic = GlobalCritic(hidden=32, heads=2)
    data = batch(b=2, n=n, active=active)
    t = {k: torch.as_tensor(v) for k, v in data._asdict().items()}
    q = critic(t["observation"], t["action"], t["state"], t["mask"])
    assert q.shape == (2, n) and torch.isfinite(q).all()
    attention = critic.layers[0].last_attention  # (B, H, N, N)
    rows = attention[:, :, :active, :]
    torch.testing.assert_close(rows.sum(-1), torch.ones_like(rows.sum(-1)))
    assert (rows[..., active:] == 0).all()  # masked agents get no attention
    # what sits in a masked slot does not change the active agents' values
    changed = {k: v.clone() for k, v in t.items()}
    changed["state"][:, active:] += 100.0
    changed["action"][:, active:] = 0.123
    q2 = critic(changed["observation"], changed["action"], changed["state"], changed["mask"])
    torch.testing.assert_close(q[:, :active], q2[:, :active])


def test_a_graph_without_agents_is_finite():
    critic = GlobalCritic(hidden=16, heads=2)
    data = batch(b=1, n=4, active=0)
    t = {k: torch.as_tensor(v) for k, v in data._asdict().items()}
    assert torch.isfinite(critic(t["observation"], t["action"], t["state"], t["mask"])).all()


@pytest.mark.parametrize("pooling", ["gat", "mean"])
def test_one_node_per_graph_gives_the_full_passes_values_and_gradients(pooling):
    critic = GlobalCritic(hidden=32, heads=3, pooling=pooling)
    data = batch(b=4, n=7, active=5)
    t = {k: torch.as_tensor(v) for k, v in data._asdict().items()}
    nodes = torch.tensor([0, 4, 2, 4])
    index = torch.arange(4)
    u = torch.rand(4, 2, requires_grad=True)

    def with_u():
        actions = t["action"].clone()
        actions[index, nodes] = u
        return actions

    full = critic(t["observation"], with_u(), t["state"], t["mask"])[index, nodes]
    (grad_full,) = torch.autograd.grad(full.sum(), u)
    one = critic.node_value(t["observation"][index, nodes], with_u(), t["state"], t["mask"], nodes)
    (grad_one,) = torch.autograd.grad(one.sum(), u)
    torch.testing.assert_close(one, full)
    torch.testing.assert_close(grad_one, grad_full)
    assert grad_one.abs().sum() > 0


def test_polyak_update():
    a, b = torch.nn.Linear(2, 2), torch.nn.Linear(2, 2)
    expected = [0.9 * q.detach() + 0.1 * p.detach() for p, q in zip(a.parameters(), b.parameters(), strict=True)]
    polyak_update(a, b, 0.1)
    for q, e in zip(b.parameters(), expected, strict=True):
        torch.testing.assert_close(q.detach(), e)


def test_actor_gradient_flows_through_both_critics_and_omega_zero_removes_the_global_term():
    data = batch()
    t = {k: torch.as_tensor(v) for k, v in data._asdict().items()}
    pairs = (torch.tensor([0, 1, 2]), torch.tensor([0, 2, 4]))
    for method, global_grad in (("mach3", True), ("omega0", False)):
        learner = Mach3Learner(dataclasses.replace(SMALL, method=method))
        learner.actor_loss(t, pairs).backward()
        assert any(p.grad is not None and p.grad.abs().sum() > 0 for p in learner.actor.parameters())
        assert any(p.grad is not None and p.grad.abs().sum() > 0 for p in learner.local[0].parameters())
        touched = any(p.grad is not None and p.grad.abs().sum() > 0 for p in learner.global_[0].parameters())
        assert touched == global_grad, method


def test_truncation_bootstraps_and_termination_does_not():
    """Without smoothing noise: y^I = R^I + gamma min_l Q^I_l,targ(o', pi_targ(o')) when truncated
    (zeta = 0), y^I = R^I when terminated; the same for y^G with R^G and the global critics."""
    learner = Mach3Learner(dataclasses.replace(SMALL, policy_noise=0.0))
    for terminal in (0.0, 1.0):
        t = {k: torch.as_tensor(v) for k, v in batch(terminal=terminal)._asdict().items()}
        y_local, y_global = learner.targets(t)
        with torch.no_grad():
            u = learner.actor_target(t["next_observation"])
            q_local = torch.min(*(q(t["next_observation"], u) for q in learner.local_target))
            q_global = torch.min(
                *(q(t["next_observation"], u, t["next_state"], t["mask"]) for q in learner.global_target)
            )
        bootstrap = 0.99 * (1.0 - terminal)
        torch.testing.assert_close(y_local, t["reward"] + bootstrap * q_local)
        torch.testing.assert_close(y_global, t["global_reward"] + bootstrap * q_global)
        if terminal:
            torch.testing.assert_close(y_local, t["reward"])


def test_same_seed_gives_the_same_first_updates():
    results = []
    for _ in range(2):
        learner = Mach3Learner(SMALL, seed=3)
        rng = np.random.default_rng(1)
        losses = [learner.update(batch(seed=k), rng) for k in range(3)]
        results.append((losses, [p.detach().clone() for p in learner.actor.parameters()]))
    assert results[0][0] == results[1][0]
    for a, b in zip(results[0][1], results[1][1], strict=True):
        torch.testing.assert_close(a, b)


def test_hrl_itd3_has_no_global_critic_in_its_loss():
    learner = Mach3Learner(dataclasses.replace(SMALL, method="hrl-itd3"))
    losses = learner.update(batch(), np.random.default_rng(0))
    assert losses.global_ == 0.0 and losses.actor is not None


class _BowlCritic(torch.nn.Module):
    """Q^I(o, u) = -||u - best||^2: a critic whose ranking of macro-actions is known by hand."""

    def __init__(self, best):
        super().__init__()
        self.best = torch.tensor(best)

    def forward(self, observation, action):
        return -((action - self.best) ** 2).sum(-1)


def _bowl_learner(config: LearnerConfig):
    """A learner of `config` whose Q^I_1 is the bowl around u* = (0.5, 0.2), two (interval, agent) pairs of
    a small batch, the actor's macro-actions pi for them and J(pi) = -||pi - u*||^2."""
    learner = Mach3Learner(config)
    learner.local[0] = _BowlCritic([0.5, 0.2])
    t = {k: torch.as_tensor(v) for k, v in batch(b=2, n=3, active=3)._asdict().items()}
    pairs = (torch.tensor([0, 1]), torch.tensor([1, 2]))
    with torch.no_grad():
        pi = learner.actor(t["observation"][pairs[0], pairs[1]])
    return learner, t, pairs, pi, -((pi - torch.tensor([0.5, 0.2])) ** 2).sum(-1)


def test_guide_term_imitates_the_guide_only_where_the_critic_rates_it_higher():
    """hrl-itd3 (J = Q^I_1) with a bowl critic around u* = (0.5, 0.2). Loss by hand:
    -mean J / mean|J| + w mean[1{J(u_g) > J(pi)} ||pi - u_g||^2]."""
    config = dataclasses.replace(SMALL, method="hrl-itd3", guide="yield", guide_weight=2.0, guide_filter=True)
    learner, t, pairs, pi, j_pi = _bowl_learner(config)
    # pair 0: the guide sits on u* (rated higher: imitated); pair 1: the guide far off (rated lower: not)
    t["guide_action"][0, 1] = torch.tensor([0.5, 0.2])
    t["guide_action"][1, 2] = torch.tensor([0.5, 0.2]) + (pi[1] - torch.tensor([0.5, 0.2])) * 3.0
    imitation = torch.stack([((pi[0] - t["guide_action"][0, 1]) ** 2).sum(), torch.tensor(0.0)])
    expected = -j_pi.mean() / j_pi.abs().mean() + 2.0 * imitation.mean()
    torch.testing.assert_close(learner.actor_loss(t, pairs), expected)
    # without a guide weight the loss is the paper's eq. 3 (here -mean Q^I_1)
    learner.config = dataclasses.replace(config, guide_weight=0.0)
    torch.testing.assert_close(learner.actor_loss(t, pairs), -j_pi.mean())


def test_the_guide_term_fades_over_the_anneal_updates():
    """guide_weight 2 annealed over 100 updates: after 25 the imitation weighs 2 * 0.75 = 1.5, after 100
    and beyond nothing, the scaled eq. 3 staying as it was."""
    config = dataclasses.replace(SMALL, method="hrl-itd3", guide="yield", guide_weight=2.0, guide_anneal_updates=100)
    learner, t, pairs, pi, j_pi = _bowl_learner(config)
    imitation = ((pi - t["guide_action"][pairs[0], pairs[1]]) ** 2).sum(-1).mean()
    for updates, weight in ((0, 2.0), (25, 1.5), (100, 0.0), (250, 0.0)):
        learner.updates = updates
        expected = -j_pi.mean() / j_pi.abs().mean() + weight * imitation
        torch.testing.assert_close(learner.actor_loss(t, pairs), expected)


def test_guide_weight_needs_a_guide():
    from mach3_sumo.config import ConfigError

    with pytest.raises(ConfigError, match="guide"):
        LearnerConfig(guide_weight=1.0).validate()
    with pytest.raises(ConfigError, match="learner.guide"):
        LearnerConfig(guide="nobody").validate()


def test_cloning_steps_reproduce_the_guide_and_the_target_follows():
    learner = Mach3Learner(dataclasses.replace(SMALL, guide="yield", clone_steps=1))
    learner.set_actor_lr(1e-2)
    data = batch(b=2, n=3, active=2)
    losses = [learner.clone_step(data) for _ in range(300)]
    assert losses[-1] < 1e-3 < losses[0]  # a fixed batch is learnt by heart
    mask = torch.as_tensor(data.mask)
    with torch.no_grad():
        u = learner.actor_target(torch.as_tensor(data.observation)[mask])
    torch.testing.assert_close(u, torch.as_tensor(data.guide_action)[mask], atol=0.05, rtol=0)
