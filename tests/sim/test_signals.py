"""Traffic lights: AVs stop at red and go at green on a signalised junction built with netconvert, among
SUMO's cross traffic; red-light runs (RLV) are detected by us, since SUMO does not flag a moved vehicle's."""

from __future__ import annotations

import subprocess
import sys

import numpy as np
import pandas as pd
import pytest

from mach3_sumo.config import Config, SimConfig
from mach3_sumo.env.arrays import Mach3ArrayEnv
from mach3_sumo.episodes import run_hll_episode, scatter
from mach3_sumo.policy.registry import make_policy
from mach3_sumo.policy.scripted import YieldHLL


def evaluate(net, policy, out, *extra):
    return subprocess.run(
        [sys.executable, "-m", "mach3_sumo.cli", "evaluate", "--net", net, "--policy", policy, "--agents", "8",
         "--background", "300", "--horizon", "600", "--episodes", "1", "--seed", "1", "--quiet", "--out", str(out),
         *extra],
        capture_output=True, text=True,
    )  # fmt: skip


def test_avs_obey_the_lights_among_sumo_cross_traffic(signalised, tmp_path):
    result = evaluate(signalised, "yield", tmp_path / "yield")
    assert result.returncode == 0, result.stderr
    vehicles = pd.read_csv(tmp_path / "yield" / "vehicles.csv")
    assert (vehicles["red_light_runs"] == 0).all()
    assert pd.read_csv(tmp_path / "yield" / "episodes.csv").loc[0, "RLV"] == 0
    assert not (vehicles["collided_with_kind"] == "background").any()  # never hit SUMO's cross traffic
    assert (vehicles["outcome"] == "success").mean() > 0.5
    assert (vehicles["outcome"] != "no_trajectory").all()  # a stop for a light is never WR


@pytest.mark.parametrize("policy", ["cruise", "mach3"])
def test_avs_that_find_no_plan_behind_a_red_line_hold_there(signalised, tmp_path, policy):
    """`cruise` and the shipped `mach3` creep up to the line and then find no plan that keeps behind it: they
    went on through the red (RLV 6 and 7 per episode of 12 AVs here); now they hold unless they are in the
    dilemma zone, and never end WR for it."""
    result = evaluate(signalised, policy, tmp_path / policy, "--agents", "12", "--background", "0")
    assert result.returncode == 0, result.stderr
    vehicles = pd.read_csv(tmp_path / policy / "vehicles.csv")
    assert (vehicles["red_light_runs"] == 0).all() and (vehicles["outcome"] != "no_trajectory").all()


def test_a_blind_policy_runs_reds_and_they_are_counted(signalised, tmp_path):
    """`track` drives the path at v_max with neither planner nor lights: it must run reds, and RLV says so."""
    result = evaluate(signalised, "track", tmp_path / "track")
    assert result.returncode == 0, result.stderr
    vehicles = pd.read_csv(tmp_path / "track" / "vehicles.csv")
    runs = int((vehicles["red_light_runs"] > 0).sum())
    assert runs > 0 and pd.read_csv(tmp_path / "track" / "episodes.csv").loc[0, "RLV"] == runs


def test_an_av_stands_at_red_and_goes_at_green(signalised):
    env = Mach3ArrayEnv(Config(sim=SimConfig(net=signalised, agents=4, horizon=2000, drain=False)))
    hll = YieldHLL()
    sim = env.sim
    try:
        decision = env.reset(0)
        stood, went = set(), set()
        for _ in range(400):
            slots = decision.mask.nonzero()[0]
            for k in slots:
                vid = sim.vehicle_id[k]
                at_red = np.isfinite(sim.stop_line[k]) and sim.signal_ahead[k] < 8.0
                if at_red and sim.speed[k] < 0.1:
                    stood.add(vid)
                if vid in stood and not np.isfinite(sim.signal_ahead[k]):
                    went.add(vid)  # past the line: the light it stood at is behind it
            u = hll.macro_actions(decision.observation[slots], decision.previous_macro_action[slots], sim.view(slots))
            _, decision = env.step(scatter(u, env.n_slots, slots))
        assert stood and went, (stood, went)
        assert not sim.red_runs.any()
    finally:
        env.close()


def test_a_left_turn_on_a_minor_green_waits_for_oncoming_cars(signalised):
    """netconvert's program gives the left turns a minor green (g): they go with the through traffic and give
    way to it, by the junction's right-of-way table (as at a junction without lights). With SUMO's cars at
    600 veh/h per entry some AV must wait on a g for an oncoming car, none enters in front of one (PV) and
    none hits one."""
    sim_config = SimConfig(net=signalised, agents=12, horizon=2400, background=600.0, drain=False)
    env = Mach3ArrayEnv(Config(sim=sim_config))
    hll, sim = YieldHLL(), env.sim
    waited = 0
    records = []
    try:
        decision = env.reset(2)
        for _ in range(500):  # 2000 of the 2400 steps
            slots = decision.mask.nonzero()[0]
            waited += int(np.sum(sim.signals.minor_green & np.isfinite(sim.stop_line) & sim.active))
            u = hll.macro_actions(decision.observation[slots], decision.previous_macro_action[slots], sim.view(slots))
            interval, decision = env.step(scatter(u, env.n_slots, slots))
            records += interval.records
    finally:
        env.close()
    assert waited > 0
    assert not sim.priority.runs.any() and all(r.priority_violations == 0 for r in records)
    assert not any(r.collided_with_kind == "background" for r in records)


def test_going_on_green_within_a_long_step_is_no_red_run(user_scenario, tmp_path):
    """At SUMO's 1 s step a car waiting at the line reads red, and one step later it is past the line on
    the green that came in between: not a red run (SUMO's own drivers, `sumo`, had RLV 3 here). `track`
    ignores the lights and still counts its runs at that step."""
    config = user_scenario(tmp_path / "scenario", 1.0)
    runs = {}
    for policy in ("sumo", "track"):
        result = subprocess.run(
            [sys.executable, "-m", "mach3_sumo.cli", "evaluate", "--sumocfg", str(config), "--av-type", "av",
             "--policy", policy, "--episodes", "1", "--quiet", "--out", str(tmp_path / policy)],
            capture_output=True, text=True,
        )  # fmt: skip
        assert result.returncode == 0, result.stderr
        runs[policy] = pd.read_csv(tmp_path / policy / "episodes.csv").loc[0, "RLV"]
    assert runs["sumo"] == 0 and runs["track"] > 0


@pytest.mark.parametrize("net", ["signalised", "signalised-large"])
def test_every_hll_but_the_blind_one_keeps_the_lights_on_the_bundled_signalised_networks(net, tmp_path):
    """networks/signalised (a two-lane cross) and signalised-large (three lanes, a 30 m junction radius: long
    internal lanes), netconvert's light programs: RLV 0 and no WR for yield, cruise and the shipped mach3
    (the intersection's checkpoint, the most similar); `track`, blind by design, runs reds."""
    for policy in ("yield", "cruise", "mach3", "track"):
        result = subprocess.run(
            [sys.executable, "-m", "mach3_sumo.cli", "evaluate", "--net", net, "--policy", policy, "--agents", "12",
             "--episodes", "1", "--quiet", "--out", str(tmp_path / policy)],
            capture_output=True, text=True,
        )  # fmt: skip
        assert result.returncode == 0, result.stderr
        episode = pd.read_csv(tmp_path / policy / "episodes.csv").iloc[0]
        assert (episode["RLV"] > 0) == (policy == "track"), (policy, episode["RLV"])
        assert episode["WR"] == 0, policy


def test_an_av_that_began_to_stop_for_a_yellow_keeps_stopping():
    """networks/signalised, 30 AVs, seed 3000, `cruise`: av36 braked for a yellow from 21.5 m at 8.3 m/s;
    7.7 m before the line at 6.8 m/s it could no longer stop at COMFORT_DECEL, went on and crossed as the
    light turned red (seed 3001 had one more such AV). Kept to its stop, every AV holds the red."""
    env = Mach3ArrayEnv(Config(sim=SimConfig(net="signalised", agents=30)))
    try:
        records = run_hll_episode(env, make_policy("cruise"), 3000)
    finally:
        env.close()
    assert records and sum(r.red_light_runs for r in records) == 0
    assert all(r.outcome != "collision" for r in records)
