"""Off-the-shelf PPO on mach3-sumo: the fixed-slot PettingZoo env through SuperSuit's vector wrappers and a
CleanRL-style PPO loop (`ppo_continuous_action.py`, one shared policy for every slot), against random
macro-actions on the same seeds.

    .venv/bin/python examples/ppo_supersuit.py | tee examples/ppo_supersuit.log   # a few minutes on 2 cores

What the recipe must get right, beside CleanRL's loop:
* `agent_ids="slot"`: N agents that live for the whole episode, so `pettingzoo_env_to_vec_env_v1` holds.
* A slot hands over from one AV to the next; the info says so with `av_ended`. Treat it as the end of an
  episode for that slot (GAE never bootstraps across two AVs). An AV that was truncated (a timeout or the
  training cut) bootstraps from its `final_observation`, as a timeout should.
* Empty slots (`empty`) act for nobody: their steps are left out of the loss.
"""

from __future__ import annotations

import time
from dataclasses import dataclass

import numpy as np
import supersuit
import torch
from torch import nn

from mach3_sumo.config import SimConfig
from mach3_sumo.env.observation import OBSERVATION_SIZE
from mach3_sumo.env.parallel import Mach3ParallelEnv


@dataclass(frozen=True)
class Args:
    net: str = "intersection"
    """Bundled network or .net.xml path."""
    agents: int = 10
    """Slots (AVs active at once)."""
    horizon: int = 400
    """Training episodes are cut here [primitive steps] (a truncation)."""
    iterations: int = 400
    """PPO iterations (rollout + update)."""
    num_steps: int = 64
    """Intervals per rollout (each gives one transition per slot)."""
    learning_rate: float = 3e-4
    gamma: float = 0.99
    gae_lambda: float = 0.95
    update_epochs: int = 4
    num_minibatches: int = 4
    clip_coef: float = 0.2
    vf_coef: float = 0.5
    max_grad_norm: float = 0.5
    eval_episodes: int = 3
    """Evaluation episodes (seeds 0, 1, ...), drained under the evaluation protocol's horizon."""
    seed: int = 1_000_000
    """Training seeds start here, apart from the evaluation seeds."""


def layer(n_in: int, n_out: int, std: float = np.sqrt(2)) -> nn.Linear:
    linear = nn.Linear(n_in, n_out)
    nn.init.orthogonal_(linear.weight, std)
    nn.init.constant_(linear.bias, 0.0)
    return linear


class Agent(nn.Module):
    """CleanRL's continuous-action agent: Gaussian policy around an MLP mean; the env clips to [0, 1]^2."""

    def __init__(self):
        super().__init__()
        self.critic = nn.Sequential(layer(OBSERVATION_SIZE, 64), nn.Tanh(), layer(64, 64), nn.Tanh(), layer(64, 1, 1.0))
        self.actor_mean = nn.Sequential(
            layer(OBSERVATION_SIZE, 64), nn.Tanh(), layer(64, 64), nn.Tanh(), layer(64, 2, 0.01)
        )
        nn.init.constant_(self.actor_mean[-1].bias, 0.5)  # start in the middle of [0, 1]^2
        self.actor_logstd = nn.Parameter(torch.full((1, 2), -1.0))

    def value(self, x):
        return self.critic(x).squeeze(-1)

    def act(self, x, action=None):
        mean = self.actor_mean(x)
        dist = torch.distributions.Normal(mean, self.actor_logstd.expand_as(mean).exp())
        if action is None:
            action = dist.sample()
        return action, dist.log_prob(action).sum(-1), dist.entropy().sum(-1), self.value(x)


def vector_env(args: Args, horizon: int, drain: bool):
    env = Mach3ParallelEnv(SimConfig(net=args.net, agents=args.agents, horizon=horizon, drain=drain), agent_ids="slot")
    return supersuit.concat_vec_envs_v1(
        supersuit.pettingzoo_env_to_vec_env_v1(env), 1, num_cpus=0, base_class="gymnasium"
    )


def evaluate(vec, choose, episodes: int) -> dict:
    """Run `episodes` drained episodes (seeds 0..); SR and mean return per AV from the slots' infos."""
    outcomes, returns = [], []
    for seed in range(episodes):
        obs, infos = vec.reset(seed=seed)
        running = np.zeros(vec.num_envs)
        while True:
            obs, rewards, terminations, truncations, infos = vec.step(choose(obs))
            running += rewards
            for k, info in enumerate(infos):
                if info.get("av_ended"):
                    outcomes.append(info["outcome"])
                    returns.append(running[k])
                    running[k] = 0.0
            if np.all(terminations | truncations):
                break
    outcomes = np.array(outcomes)
    return {
        "AVs": len(outcomes),
        "SR": 100.0 * np.mean(outcomes == "success"),
        "WR": 100.0 * np.mean(outcomes == "no_trajectory"),
        "CR": 100.0 * np.mean(outcomes == "collision"),
        "return": float(np.mean(returns)),
    }


def main(args: Args = Args()) -> None:
    torch.manual_seed(args.seed)
    torch.set_num_threads(1)
    rng = np.random.default_rng(args.seed)
    vec = vector_env(args, args.horizon, drain=False)
    n = vec.num_envs
    agent = Agent()
    optimizer = torch.optim.Adam(agent.parameters(), lr=args.learning_rate, eps=1e-5)
    shape = (args.num_steps, n)
    obs_buf = torch.zeros(shape + (OBSERVATION_SIZE,))
    actions, logprobs, rewards, dones, values, valid = (
        torch.zeros(shape + (2,)),
        *(torch.zeros(shape) for _ in range(5)),
    )
    obs, infos = vec.reset(seed=args.seed)
    next_obs = torch.tensor(obs)
    next_done = torch.zeros(n)
    next_valid = torch.tensor([not info["empty"] for info in infos], dtype=torch.float32)
    start, intervals = time.time(), 0
    for iteration in range(args.iterations):
        for step in range(args.num_steps):
            obs_buf[step], dones[step], valid[step] = next_obs, next_done, next_valid
            with torch.no_grad():
                action, logprob, _, value = agent.act(next_obs)
            actions[step], logprobs[step], values[step] = action, logprob, value
            obs, reward, terminations, truncations, infos = vec.step(action.numpy())
            intervals += 1
            reward = np.asarray(reward, dtype=np.float64)
            av_ended = np.array([bool(info.get("av_ended")) for info in infos])
            for k, info in enumerate(infos):  # a truncated AV bootstraps from its own final observation
                if info.get("av_ended") and info["av_truncated"]:
                    with torch.no_grad():
                        reward[k] += args.gamma * float(agent.value(torch.tensor(info["final_observation"])))
            episode_over = np.logical_or(terminations, truncations)  # SuperSuit then resets on its own
            rewards[step] = torch.tensor(reward, dtype=torch.float32)
            next_obs = torch.tensor(obs)
            next_done = torch.tensor(np.logical_or(episode_over, av_ended), dtype=torch.float32)
            next_valid = torch.tensor([not info["empty"] for info in infos], dtype=torch.float32)
        with torch.no_grad():  # GAE, CleanRL's, with av_ended as the end of the slot's episode
            next_value = agent.value(next_obs)
            advantages = torch.zeros_like(rewards)
            last = 0.0
            for t in reversed(range(args.num_steps)):
                not_done = 1.0 - (next_done if t == args.num_steps - 1 else dones[t + 1])
                following = next_value if t == args.num_steps - 1 else values[t + 1]
                delta = rewards[t] + args.gamma * following * not_done - values[t]
                advantages[t] = last = delta + args.gamma * args.gae_lambda * not_done * last
            returns = advantages + values
        keep = valid.reshape(-1) > 0
        b_obs, b_actions = obs_buf.reshape(-1, OBSERVATION_SIZE)[keep], actions.reshape(-1, 2)[keep]
        b_logprobs, b_advantages, b_returns = (x.reshape(-1)[keep] for x in (logprobs, advantages, returns))
        batch = len(b_obs)
        minibatch = max(1, batch // args.num_minibatches)
        for _ in range(args.update_epochs):
            order = torch.randperm(batch)
            for lo in range(0, batch - minibatch + 1, minibatch):  # whole minibatches only
                idx = order[lo : lo + minibatch]
                _, newlogprob, entropy, newvalue = agent.act(b_obs[idx], b_actions[idx])
                ratio = (newlogprob - b_logprobs[idx]).exp()
                adv = b_advantages[idx]
                adv = (adv - adv.mean()) / (adv.std() + 1e-8)
                pg_loss = torch.max(-adv * ratio, -adv * ratio.clamp(1 - args.clip_coef, 1 + args.clip_coef)).mean()
                v_loss = 0.5 * ((newvalue - b_returns[idx]) ** 2).mean()
                loss = pg_loss + args.vf_coef * v_loss
                optimizer.zero_grad()
                loss.backward()
                nn.utils.clip_grad_norm_(agent.parameters(), args.max_grad_norm)
                optimizer.step()
        print(
            f"iteration {iteration + 1}/{args.iterations}: {intervals} intervals, {intervals * n} slot "
            f"transitions, {time.time() - start:.0f} s, mean reward {rewards[valid > 0].mean():.3f}",
            flush=True,
        )
    vec.close()

    evaluation = vector_env(args, 1000, drain=True)  # libsumo: one simulation per process, so one at a time
    try:
        random = evaluate(
            evaluation, lambda obs: rng.uniform(0.0, 1.0, (len(obs), 2)).astype(np.float32), args.eval_episodes
        )
        with torch.no_grad():
            mean = evaluate(evaluation, lambda obs: agent.actor_mean(torch.tensor(obs)).numpy(), args.eval_episodes)
            sampled = evaluate(evaluation, lambda obs: agent.act(torch.tensor(obs))[0].numpy(), args.eval_episodes)
    finally:
        evaluation.close()
    print(f"evaluation on {args.net}, {args.agents} slots, seeds 0-{args.eval_episodes - 1}, drained episodes:")
    for name, result in (("random macro-actions", random), ("PPO (mean action)", mean), ("PPO (sampled)", sampled)):
        print(
            f"  {name:<22} {result['AVs']:4d} AVs  SR {result['SR']:5.1f} %  WR {result['WR']:5.1f} %  "
            f"CR {result['CR']:5.1f} %  mean return per AV {result['return']:7.2f}"
        )


if __name__ == "__main__":
    main()
