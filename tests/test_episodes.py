"""Running episodes: the progress of a run counts what it can know, finished episodes, and shows the real
step of the one running (an evaluation's episode drains past the horizon)."""

from __future__ import annotations

import io
import re

import pytest
from tqdm import tqdm

from mach3_sumo.config import Config, SimConfig
from mach3_sumo.episodes import EpisodeRunner, Progress
from mach3_sumo.policy.registry import make_policy

HORIZON = 200


@pytest.mark.parametrize("policy", ["track", "yield"])  # a primitive policy and an HLL
def test_the_bar_counts_episodes_and_shows_the_running_episodes_real_step(policy):
    config = Config(sim=SimConfig(net="intersection", agents=4, horizon=HORIZON, drain=True))
    runner = EpisodeRunner(config, make_policy(policy))
    out = io.StringIO()
    bar = tqdm(total=2, unit="episode", file=out, mininterval=0, desc="run")  # every step shown
    progress = Progress(bar, "run")
    try:
        for done, seed in enumerate((0, 1)):
            out.seek(0), out.truncate()
            result = runner.run(seed, progress)
            assert bar.n == done and bar.total == 2  # the running episode is not counted before it ends
            shown = [int(step) for step in re.findall(r"run: step (\d+)", out.getvalue())]
            assert result.steps > HORIZON  # it drained past the horizon ...
            assert max(shown) == result.steps and shown == sorted(shown)  # ... and the bar said so, step by step
            assert "draining" in out.getvalue()
            progress.episode_done()
            assert bar.n == done + 1 and "step" not in bar.desc  # between episodes: the label alone
    finally:
        bar.close()
        runner.close()
