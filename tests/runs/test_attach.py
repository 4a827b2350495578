"""`mach3-sumo attach`: one more TraCI client of a SUMO that its user runs (with their own client beside
ours), the tables kept up to date, a SUMO that goes away, an old TraCI API refused; and `Follower`, the
same for a user's own script that steps SUMO itself."""

from __future__ import annotations

import json
import socket
import subprocess
import sys
import time

import pandas as pd
import pytest
import traci

from mach3_sumo.config import Config, SimConfig
from mach3_sumo.policy.registry import make_policy
from mach3_sumo.runs.attach import Follower
from mach3_sumo.sim.bridge import sumo_binary

USER_CLIENT = """
import sys, traci
traci.init(int(sys.argv[1]), numRetries=100)
traci.setOrder(1)
steps = 0
while traci.simulation.getMinExpectedNumber() > 0:
    traci.simulationStep()
    steps += 1
traci.close()
print(steps)
"""
"""A user's own TraCI client (order 1): steps SUMO until its demand is done."""


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def serve(cfg, clients: int) -> tuple[subprocess.Popen, int]:
    """SUMO on `cfg` waiting for `clients` TraCI clients on a free port."""
    port = _free_port()
    sumo = subprocess.Popen(
        [sumo_binary("sumo"), "-c", str(cfg), "--remote-port", str(port), "--num-clients", str(clients)],
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
    )
    return sumo, port


def attach(port: int, out, *extra: str) -> subprocess.Popen:
    return subprocess.Popen(
        [sys.executable, "-m", "mach3_sumo.cli", "attach", "--port", str(port), "--av-type", "av", "--policy",
         "yield", "--out", str(out), *extra],
        stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
    )  # fmt: skip


def test_attach_beside_the_users_own_client_drives_the_av_type_and_keeps_the_tables(user_scenario, tmp_path):
    cfg = user_scenario(tmp_path / "s", 1.0)
    sumo, port = serve(cfg, clients=2)
    user = subprocess.Popen([sys.executable, "-c", USER_CLIENT, str(port)], stdout=subprocess.PIPE, text=True)
    ours = attach(port, tmp_path / "out", "--order", "2", "--sumocfg", str(cfg), "--steps", "150")
    try:
        _, err = ours.communicate(timeout=300)
        assert ours.returncode == 0, err
        user_out, _ = user.communicate(timeout=60)
    finally:
        for process in (ours, user, sumo):
            process.kill()
    assert user.returncode == 0 and int(user_out) > 150  # their client stepped SUMO on to its end after ours
    vehicles = pd.read_csv(tmp_path / "out" / "vehicles.csv")
    episodes = pd.read_csv(tmp_path / "out" / "episodes.csv")
    assert episodes.loc[0, "steps"] == 1500 and episodes.loc[0, "sumo_step_length"] == 1.0  # 150 SUMO steps
    assert len(vehicles) == episodes.loc[0, "avs_chosen"] == 15  # every av of the scenario departs by 100 s
    assert (vehicles["red_light_runs"] == 0).all() and (vehicles["outcome"] == "success").sum() >= 5
    assert set(vehicles["outcome"]) <= {"success", "unfinished"}  # those still driving at the end: unfinished
    assert episodes.loc[0, "UR"] == 100 * (vehicles["outcome"] == "unfinished").mean()
    assert episodes.loc[0, "agents"] == 64 and episodes.loc[0, "avs_taken_over"] == 15
    humans = pd.read_csv(tmp_path / "out" / "humans.csv")  # SUMO's own drivers that arrived within 150 s
    assert len(humans) == episodes.loc[0, "human_trips"] > 15 and not humans["vehicle_id"].str.startswith("avs_").any()
    assert (humans["travel_time"] > 0).all() and episodes.loc[0, "human_time_loss_mean"] >= 0
    manifest = json.loads((tmp_path / "out" / "run.json").read_text())
    assert manifest["command"] == "attach" and manifest["episodes_finished"] == 1


@pytest.mark.parametrize("stop", ["SUMO killed", "attach terminated"])
def test_a_run_that_stops_keeps_every_av_taken_over(user_scenario, tmp_path, stop):
    """SUMO killed (kill -9: one line, exit 2) or attach sent SIGTERM (exit 143), once an AV has ended: the
    tables hold every AV taken over, those still driving as unfinished (they held only the ended ones)."""
    cfg = user_scenario(tmp_path / "s", 0.1)
    sumo, port = serve(cfg, clients=1)
    ours = attach(port, tmp_path / "out", "--net", str(cfg.parent / "cross.net.xml"))
    try:
        deadline = time.monotonic() + 120
        while not (tmp_path / "out" / "vehicles.csv").exists() and time.monotonic() < deadline:
            time.sleep(0.2)  # an AV has ended: the tables are on disk
        if stop == "SUMO killed":
            sumo.kill()
        else:
            ours.terminate()
        _, err = ours.communicate(timeout=120)
    finally:
        ours.kill()
        sumo.kill()
    if stop == "SUMO killed":
        assert ours.returncode == 2 and "SUMO went away" in err and len(err.strip().splitlines()) == 1, err
    else:
        assert ours.returncode == 143, err
    vehicles = pd.read_csv(tmp_path / "out" / "vehicles.csv")
    episodes = pd.read_csv(tmp_path / "out" / "episodes.csv")
    assert len(episodes) == 1 and len(vehicles) == episodes.loc[0, "avs_taken_over"] >= 2
    assert (vehicles["outcome"] == "unfinished").any() and (vehicles["outcome"] != "unfinished").any()


def test_a_step_length_that_is_not_a_multiple_of_ours_is_refused(user_scenario, tmp_path):
    cfg = user_scenario(tmp_path / "s", 0.25)
    sumo, port = serve(cfg, clients=1)
    ours = attach(port, tmp_path / "out", "--sumocfg", str(cfg))
    try:
        _, err = ours.communicate(timeout=120)
    finally:
        ours.kill()
        sumo.kill()
    assert ours.returncode == 2 and "0.25 s is not a whole multiple" in err and len(err.strip().splitlines()) == 1


def test_a_server_older_than_the_tested_api_is_refused(user_scenario, tmp_path, monkeypatch):
    """The real SUMO's API version against a minimum raised above it."""
    import mach3_sumo.runs.attach as attach_module

    cfg = user_scenario(tmp_path / "s", 0.1)
    traci.start([sumo_binary("sumo"), "-c", str(cfg)], label="old-api")
    connection = traci.getConnection("old-api")
    api = connection.getVersion()[0]
    monkeypatch.setattr(attach_module, "MIN_TRACI_API", api + 1)
    config = Config(sim=SimConfig(net=str(cfg.parent / "cross.net.xml"), sumocfg=str(cfg), av_type="av"))
    try:
        with pytest.raises(Exception, match=f"TraCI API {api} .* needs {api + 1} or newer"):
            Follower(config, make_policy("yield"), connection)
    finally:
        connection.close()


def test_a_users_script_that_steps_sumo_itself_gets_the_same_avs(user_scenario, tmp_path):
    cfg = user_scenario(tmp_path / "s", 1.0)
    traci.start([sumo_binary("sumo"), "-c", str(cfg)], label="script")
    connection = traci.getConnection("script")
    config = Config(
        sim=SimConfig(
            net=str(cfg.parent / "cross.net.xml"), sumocfg=str(cfg), av_type="av", av_max_steps=10**6,
            max_episode_steps=10**9,
        )
    )  # fmt: skip
    try:
        follower = Follower(config, make_policy("yield"), connection)
        ended, steps = [], 0
        while connection.simulation.getMinExpectedNumber() > 0:
            connection.simulationStep()
            steps += 1
            ended += follower.step()
    finally:
        connection.close()
    assert steps > 100 and len(ended) == 15 and {r.outcome for r in ended} == {"success"}
    assert sorted(r.vehicle_id for r in ended) == sorted(r.vehicle_id for r in follower.records)
    assert all(r.red_light_runs == 0 for r in ended)


def test_attach_takes_a_bundled_network_by_name_and_nothing_listening_is_one_line(tmp_path):
    """`--net intersection` as `evaluate` takes it (it read the name as a file and failed on opening it); with
    no SUMO at the port, one line naming the port, exit 2, and no --out folder left behind."""
    port = _free_port()
    result = subprocess.run(
        [sys.executable, "-m", "mach3_sumo.cli", "attach", "--port", str(port), "--av-type", "av", "--net",
         "intersection", "--out", str(tmp_path / "out")],
        capture_output=True, text=True, timeout=120,
    )  # fmt: skip
    assert result.returncode == 2 and result.stderr.startswith(f"mach3-sumo: error: --port {port}: no SUMO"), result
    assert len(result.stderr.strip().splitlines()) == 1 and not (tmp_path / "out").exists()
    earlier = tmp_path / "earlier"  # an earlier run's folder, to be overwritten: left as it was
    earlier.mkdir()
    files = {name: f"{name} of an earlier run\n" for name in ("vehicles.csv", "episodes.csv", "run.json")}
    for name, text in files.items():
        (earlier / name).write_text(text)
    again = subprocess.run(
        [sys.executable, "-m", "mach3_sumo.cli", "attach", "--port", str(port), "--av-type", "av", "--net",
         "intersection", "--out", str(earlier), "--overwrite"],
        capture_output=True, text=True, timeout=120,
    )  # fmt: skip
    assert again.returncode == 2 and f"--port {port}: no SUMO" in again.stderr
    assert {name: (earlier / name).read_text() for name in files} == files
