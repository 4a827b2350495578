"""A user's own SUMO scenario (`evaluate --sumocfg`): their demand with buses and trucks, their step
length, their traffic lights; the vehicles of one vType, or a seeded share of the cars, become our AVs."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
from conftest import sumo_sees_speeds

from mach3_sumo.config import Config, SimConfig
from mach3_sumo.env.arrays import Mach3ArrayEnv
from mach3_sumo.episodes import run_hll_episode, scatter
from mach3_sumo.policy.scripted import YieldHLL


def run(cfg: Path, seed: int = 0, **choice) -> tuple[pd.DataFrame, Mach3ArrayEnv]:
    """One run of the scenario with `yield` driving the chosen vehicles; their records and the env (closed)."""
    sim = SimConfig(
        net=str(cfg.parent / "cross.net.xml"), sumocfg=str(cfg), av_max_steps=10**6, max_episode_steps=10**7, **choice
    )
    env = Mach3ArrayEnv(Config(sim=sim))
    try:
        records = run_hll_episode(env, YieldHLL(), seed)
    finally:
        env.close()
    return pd.DataFrame([r.__dict__ for r in records]), env


@pytest.mark.parametrize("step_length", [1.0, 0.1])
def test_the_vehicles_of_the_av_type_obey_the_lights_among_buses_and_trucks(user_scenario, tmp_path, step_length):
    """SUMO's default 1.0 s step (ten of our sub-steps per SUMO step) and our own 0.1 s: every `av` vehicle
    is taken over, and only they; they stop at red (RLV 0), never hit SUMO's vehicles, and arrive."""
    records, env = run(user_scenario(tmp_path, step_length), av_type="av")
    assert env.sim.substeps == round(step_length / 0.1)
    # 100 s of two av flows (300 + 200 veh/h): SUMO spaces a flow's departures evenly, 9 + 6 vehicles
    assert len(records) == env.sim.chosen_count == 15
    assert records["vehicle_id"].str.startswith("avs_").all()
    assert env.sim.left_to_sumo == {"no_slot": 0, "unknown_route": 0, "not_a_car": 0}
    assert set(records["route"]) == {"r_N_in_S_out", "r_E_in_W_out"}
    assert (records["red_light_runs"] == 0).all()
    assert not (records["collided_with_kind"] == "background").any()
    assert (records["outcome"] == "success").all()


def test_a_share_of_the_cars_is_drawn_by_seed_and_never_a_bus_or_a_truck(user_scenario, tmp_path):
    cfg = user_scenario(tmp_path, 0.5)
    first, env = run(cfg, seed=3, av_share=0.5)
    again, _ = run(cfg, seed=3, av_share=0.5)
    other, _ = run(cfg, seed=4, av_share=0.5)
    assert list(first["vehicle_id"]) == list(again["vehicle_id"])  # the same cars for the same seed
    assert set(first["vehicle_id"]) != set(other["vehicle_id"])
    assert not first["vehicle_id"].str.startswith(("bus", "truck")).any()
    every_car, _ = run(cfg, seed=3, av_share=1.0)  # the av flows' vehicles are passenger cars too
    assert 0.3 < len(first) / len(every_car) < 0.7 and env.sim.chosen_count == len(first)
    assert set(first["vehicle_id"]) < set(every_car["vehicle_id"])


def test_sumo_sees_the_speed_of_a_taken_over_vehicle_after_each_of_its_steps(user_scenario, tmp_path):
    """As for our own AVs (test_cosim): SUMO's speed and acceleration of a moved AV are ours, here at every
    SUMO step of a 0.5 s scenario (five sub-steps each)."""
    cfg = user_scenario(tmp_path, 0.5)
    sim_config = SimConfig(
        net=str(cfg.parent / "cross.net.xml"), sumocfg=str(cfg), av_type="av", av_max_steps=10**6, max_episode_steps=800
    )
    env = Mach3ArrayEnv(Config(sim=sim_config))
    sim, hll, checked = env.sim, YieldHLL(), 0
    try:
        decision = env.reset(0)
        while not decision.done:
            slots = np.flatnonzero(decision.mask)
            observation, previous = decision.observation[slots], decision.previous_macro_action[slots]
            choice = hll.macro_actions(observation, previous, sim.view(slots))
            _, decision = env.step(scatter(choice, env.n_slots, slots))
            assert sim.step_count % 4 == 0 and sim._phase == (sim.step_count % 5)
            if sim._phase == 0:  # a SUMO step just ended
                checked += sumo_sees_speeds(sim, np.flatnonzero(sim.active & (sim.steps >= 5)))
    finally:
        env.close()
    assert checked > 20


def cli(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "mach3_sumo.cli", *args], capture_output=True, text=True)


def test_evaluate_runs_a_users_scenario_and_refuses_what_it_cannot_run_with_one_line(user_scenario, tmp_path):
    cfg = user_scenario(tmp_path / "s", 1.0)
    result = cli("evaluate", "--sumocfg", str(cfg), "--av-type", "av", "--episodes", "1", "--quiet", "--out",
                 str(tmp_path / "out"), "--policy", "yield")  # fmt: skip
    assert result.returncode == 0, result.stderr
    episodes = pd.read_csv(tmp_path / "out" / "episodes.csv")
    assert episodes.loc[0, "avs_chosen"] == 15 and episodes.loc[0, "SR"] == 100.0 and episodes.loc[0, "RLV"] == 0
    assert len(pd.read_csv(tmp_path / "out" / "vehicles.csv")) == 15
    assert ", 15 AVs taken over (at most 64 at a time): 1 episodes" in result.stdout  # not "64 AVs", the cap
    odd = user_scenario(tmp_path / "odd", 0.25)
    refusals = [
        (("--sumocfg", str(odd), "--av-type", "av"), "0.25 s is not a whole multiple"),
        (("--sumocfg", str(cfg)), "--av-type TYPE and --av-share"),
        (("--sumocfg", str(cfg), "--av-type", "av", "--av-share", "0.5"), "--av-type TYPE and --av-share"),
        (("--sumocfg", str(tmp_path / "none.sumocfg"), "--av-type", "av"), "no such file"),
        (("--sumocfg", str(cfg.parent / "demand.rou.xml"), "--av-type", "av"), "not a SUMO configuration"),
        (("--av-type", "av"), "only with --sumocfg"),
        (("--sumocfg", str(cfg), "--av-type", "av", "--net", "intersection"), "not with --sumocfg"),
    ]
    for args, message in refusals:
        refused = cli("evaluate", *args, "--episodes", "1", "--quiet", "--out", str(tmp_path / "x"))
        assert refused.returncode == 2 and message in refused.stderr, (args, refused.stderr)
        assert len(refused.stderr.strip().splitlines()) == 1


def test_the_trips_of_sumos_own_drivers_are_those_of_sumos_tripinfo(user_scenario, tmp_path):
    """Travel time, time loss and waiting time of the vehicles SUMO drove, as episodes.csv reports them,
    against SUMO's own tripinfo output of the same run (time loss is read one SUMO step before arrival)."""
    import xml.etree.ElementTree as ElementTree

    cfg = user_scenario(tmp_path / "s", 1.0)
    result = cli("evaluate", "--sumocfg", str(cfg), "--av-type", "av", "--episodes", "1", "--quiet", "--out",
                 str(tmp_path / "out"), "--sumo-output", str(tmp_path / "sumo"))  # fmt: skip
    assert result.returncode == 0, result.stderr
    trips = [t.attrib for t in ElementTree.parse(tmp_path / "sumo" / "seed0.tripinfo.xml").getroot().iter("tripinfo")]
    humans = [t for t in trips if not t["id"].startswith("avs_")]
    episode = pd.read_csv(tmp_path / "out" / "episodes.csv").iloc[0]
    assert episode["human_trips"] == len(humans) == 25  # 12 + 9 cars, 2 buses, 2 trucks in 100 s of flows

    def mean(key: str) -> float:
        return float(np.mean([float(t[key]) for t in humans]))

    assert episode["human_travel_time_mean"] == pytest.approx(mean("duration"))
    assert episode["human_waiting_time_mean"] == pytest.approx(mean("waitingTime"), abs=1.0)
    assert episode["human_time_loss_mean"] == pytest.approx(mean("timeLoss"), abs=1.0)
