"""The HLL's networks (paper §3.1): a shared actor, twin local critics and twin global critics on a dense,
masked Graph Attention Network over every active agent of a planning interval.

Shapes: a batch of B intervals with N slots each; `mask` (B, N) says which slots hold an agent. The global
critic's graph is fully connected over the masked nodes (self-loops included, so a one-agent graph is
well defined: its softmax is over itself). Masked-out columns get no attention; masked-out rows give
features that are zeroed and never read.
"""

from __future__ import annotations

import torch
from torch import nn

from ..env.observation import OBSERVATION_SIZE, STATE_SIZE
from ..policy.actor import ACTION_SIZE, mlp

STATE_SCALE = (100.0, 100.0, 3.1416, 15.0, 15.0, 1.0, 5.0, 5.0, 1.0)
"""What the global critic divides the joint state s = (x, y, theta, x', y', theta', x'', y'', theta'') by
[m, m, rad, m/s, m/s, rad/s, m/s^2, m/s^2, rad/s^2] before its node MLP, so that every entry is of order
one as the observation's are (positions on the bundled networks reach 190 m)."""


class LocalCritic(nn.Module):
    """Q^I(o, u) for one agent from its own observation and macro-action."""

    def __init__(self, hidden: int = 256):
        super().__init__()
        self.net = mlp([OBSERVATION_SIZE + ACTION_SIZE, hidden, hidden, 1])

    def forward(self, observation: torch.Tensor, action: torch.Tensor) -> torch.Tensor:
        return self.net(torch.cat([observation, action], dim=-1)).squeeze(-1)


class GraphAttention(nn.Module):
    """One dense GAT layer (paper eq. 4), multi-head with the heads averaged:
    e_mn = LeakyReLU(q' [W h_m || W h_n]),  alpha_mn = softmax over the masked n of e_mn,
    h'_m = ReLU(sum_n alpha_mn W h_n).
    """

    def __init__(self, width: int, heads: int = 4):
        super().__init__()
        self.heads = heads
        self.W = nn.Linear(width, width * heads, bias=False)
        self.q_source = nn.Parameter(torch.empty(heads, width))
        self.q_target = nn.Parameter(torch.empty(heads, width))
        nn.init.xavier_uniform_(self.q_source)
        nn.init.xavier_uniform_(self.q_target)
        self.leaky = nn.LeakyReLU(0.2)
        self.last_attention: torch.Tensor | None = None
        """(B, heads, N, N) attention of the last forward pass (for tests and inspection)."""

    def forward(self, h: torch.Tensor, mask: torch.Tensor, nodes: torch.Tensor | None = None) -> torch.Tensor:
        """h (B, N, F), mask (B, N) -> h' (B, N, F); with `nodes` (B,) long, only node nodes[b]'s h' of
        graph b, (B, F): the same numbers, without the other rows' attention."""
        batch, n, width = h.shape
        wh = self.W(h).view(batch, n, self.heads, width).transpose(1, 2)  # (B, H, N, F)
        source = (wh * self.q_source[None, :, None, :]).sum(-1)  # (B, H, N)
        target = (wh * self.q_target[None, :, None, :]).sum(-1)
        if nodes is not None:
            source = source[torch.arange(batch), :, nodes][..., None]  # (B, H, 1): the chosen rows only
        scores = self.leaky(source[..., :, None] + target[..., None, :])  # (B, H, M, N): row m, column n
        columns = mask[:, None, None, :]
        scores = scores.masked_fill(~columns, float("-inf"))
        # an interval without any agent would give rows of -inf only, and NaN: give them a harmless
        # uniform row, zeroed below
        empty_row = ~columns.any(-1, keepdim=True)
        scores = torch.where(empty_row, torch.zeros_like(scores), scores)
        attention = torch.softmax(scores, dim=-1)
        self.last_attention = attention.detach()
        out = torch.relu((attention @ wh).mean(1))  # (B, M, F)
        if nodes is not None:
            return out[:, 0] * mask[torch.arange(batch), nodes][..., None]
        return out * mask[..., None]


class GlobalCritic(nn.Module):
    """Q^G_i(o_i, U, S) for every agent of a batch of graphs: node features h^(0) = MLP(s_m || u_m), two GAT
    layers (or, `pooling="mean"`, the masked mean of h^(0) for the no-GAT ablation), then
    Q^G_i = MLP(h_i^(2) || MLP(o_i))."""

    def __init__(self, hidden: int = 256, heads: int = 4, pooling: str = "gat"):
        super().__init__()
        self.pooling = pooling
        self.register_buffer("state_scale", torch.tensor(STATE_SCALE), persistent=False)
        self.node = mlp([STATE_SIZE + ACTION_SIZE, hidden, hidden], nn.ReLU())
        self.layers = nn.ModuleList([GraphAttention(hidden, heads) for _ in range(2)] if pooling == "gat" else [])
        self.own = mlp([OBSERVATION_SIZE, hidden], nn.ReLU())
        self.head = mlp([2 * hidden, hidden, 1])

    def forward(
        self, observation: torch.Tensor, actions: torch.Tensor, state: torch.Tensor, mask: torch.Tensor
    ) -> torch.Tensor:
        """observation (B, N, 93), actions (B, N, 2), state (B, N, 9), mask (B, N) bool -> (B, N)."""
        h = self._nodes(actions, state, mask)
        if self.pooling == "gat":
            for layer in self.layers:
                h = layer(h, mask)
        else:
            h = self._mean(h, mask)
        return self.head(torch.cat([h, self.own(observation)], dim=-1)).squeeze(-1)

    def node_value(
        self, own: torch.Tensor, actions: torch.Tensor, state: torch.Tensor, mask: torch.Tensor, nodes: torch.Tensor
    ) -> torch.Tensor:
        """Q^G of node nodes[b] of each graph b alone, (B,): `forward(...)[b, nodes[b]]` with `own` (B, 93)
        that node's observation, without the head and the last layer's attention for the other nodes (the
        actor's loss needs one node per graph)."""
        h = self._nodes(actions, state, mask)
        index = torch.arange(len(nodes))
        if self.pooling == "gat":
            h = self.layers[1](self.layers[0](h, mask), mask, nodes)
        else:
            h = self._mean(h, mask)[index, nodes]
        return self.head(torch.cat([h, self.own(own)], dim=-1)).squeeze(-1)

    def _nodes(self, actions: torch.Tensor, state: torch.Tensor, mask: torch.Tensor) -> torch.Tensor:
        """h^(0) = MLP(s_m || u_m), zero on masked-out slots."""
        return self.node(torch.cat([state / self.state_scale, actions], dim=-1)) * mask[..., None]

    @staticmethod
    def _mean(h: torch.Tensor, mask: torch.Tensor) -> torch.Tensor:
        """The no-GAT ablation: every node gets the masked mean of h^(0)."""
        count = mask.sum(-1, keepdim=True).clamp(min=1)[..., None]
        return (h.sum(1, keepdim=True) / count).expand_as(h) * mask[..., None]


@torch.no_grad()
def polyak_update(source: nn.Module, target: nn.Module, tau: float) -> None:
    """target <- (1 - tau) target + tau source, parameter by parameter."""
    for p, q in zip(source.parameters(), target.parameters(), strict=True):
        q.mul_(1.0 - tau).add_(p, alpha=tau)
