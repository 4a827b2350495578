"""Demand as traffic engineers give it: rates per approach, a seeded Poisson stream of AVs, the rest SUMO's
flows; entering on the decision clock; no re-insertion."""

from __future__ import annotations

import subprocess
import sys
import xml.etree.ElementTree as ET

import pandas as pd
import pytest

from mach3_sumo.sim.network import Network, resolve_net
from mach3_sumo.sim.traffic import approach_rates, approaches, background_xml


@pytest.fixture(scope="module")
def intersection():
    return Network(resolve_net("intersection"))


def test_rates_per_approach(intersection):
    assert approaches(intersection) == ["E_in", "N_in", "S_in", "W_in"]
    assert approach_rates(intersection, (600.0,)) == dict.fromkeys(["E_in", "N_in", "S_in", "W_in"], 600.0)
    assert approach_rates(intersection, (1.0, 2.0, 3.0, 4.0))["S_in"] == 3.0
    with pytest.raises(ValueError, match="3 rates for the 4 approaches of intersection"):
        approach_rates(intersection, (1.0, 2.0, 3.0))
    flows = ET.fromstring(background_xml(intersection, {"E_in": 900.0, "N_in": 0.0}))
    rates = {f.get("route"): float(f.get("vehsPerHour")) for f in flows.iter("flow")}
    assert set(rates) == {r.id for r in intersection.routes if r.entry == "E_in"}  # none from a 0 approach
    assert sum(rates.values()) == pytest.approx(900.0)  # split evenly over the exits


def cli(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "mach3_sumo.cli", *args], capture_output=True, text=True)


def test_a_demand_run_mixes_avs_and_sumo_drivers_on_the_given_approaches(tmp_path):
    result = cli(
        "evaluate", "--net", "intersection", "--demand", "2400:1,1,0,0", "--av-share", "0.5", "--horizon", "400",
        "--episodes", "1", "--quiet", "--out", str(tmp_path / "r"), "--sumo-output", str(tmp_path / "s"),
    )  # fmt: skip
    assert result.returncode == 0, result.stderr
    assert "demand 1200/1200/0/0 veh/h per approach, 50 % AVs" in result.stdout
    vehicles = pd.read_csv(tmp_path / "r" / "vehicles.csv")
    assert len(vehicles) > 5 and vehicles["vehicle_id"].is_unique
    assert (vehicles["entry_step"] % 4 == 0).all()  # the decision clock
    arrivals = pd.read_csv(tmp_path / "s" / "seed0.arrivals.csv")  # until the horizon, the AVs among them
    assert arrivals["time_s"].max() < 40.0 and set(vehicles["vehicle_id"]) == set(
        arrivals.loc[arrivals["kind"] == "av", "id"]
    )
    assert set(vehicles["route"].str.split("_").str[1]) <= {"E", "N"}  # only the two approaches with demand
    trips = ET.parse(tmp_path / "s" / "seed0.tripinfo.xml").getroot().findall("tripinfo")
    humans = [t for t in trips if t.get("vType") != "av"]
    assert humans and {t.get("departLane").split("_")[0] for t in humans} <= {"E", "N"}


def test_bad_demand_options_are_one_line_errors(tmp_path):
    for args, message in (
        (["--av-share", "0.5"], "av_share needs a demand"),
        (["--demand", "600", "--background", "300"], "background and demand"),
        (["--demand", "600:1,2"], "2 rates for the 4 approaches of intersection"),
        (["--demand", "600:a,b"], "--demand"),
        (["--demand", "600", "--av-share", "1.5"], "--av-share"),
    ):
        result = cli("evaluate", "--net", "intersection", "--episodes", "1", "--out", str(tmp_path / "x"), *args)
        assert result.returncode == 2 and message in result.stderr, (args, result.stderr)
        assert len(result.stderr.strip().splitlines()) == 1


def test_background_count_holds_the_number_of_sumo_cars(tmp_path):
    """10 SUMO cars from the start and, until the horizon, one new for each that leaves: the count in the
    network stays near 10 (a replacement waits at its entry until SUMO has room), then drains."""
    result = cli(
        "evaluate", "--net", "intersection", "--agents", "6", "--background-count", "10", "--horizon", "600",
        "--episodes", "1", "--quiet", "--out", str(tmp_path / "r"), "--sumo-output", str(tmp_path / "s"),
    )  # fmt: skip
    assert result.returncode == 0, result.stderr
    fcd = ET.parse(tmp_path / "s" / "seed0.fcd.xml").getroot()
    counts = {
        float(step.get("time")): sum(v.get("id").startswith("human") for v in step.iter("vehicle"))
        for step in fcd.iter("timestep")
    }
    assert counts[0.0] == 10  # standing at their slots, as the AVs
    during = [n for t, n in counts.items() if t < 60.0]
    assert max(during) == 10 and min(during) >= 7
    trips = ET.parse(tmp_path / "s" / "seed0.tripinfo.xml").getroot().findall("tripinfo")
    assert sum(t.get("id").startswith("human") for t in trips) > 10  # replaced as they left
    vehicles = pd.read_csv(tmp_path / "r" / "vehicles.csv")
    assert vehicles["vehicle_id"].str.startswith("av").all()


def test_a_demands_avs_still_driving_at_the_cap_are_unfinished(tmp_path):
    """Arrivals for 20 s, the episode capped at 25 s: AVs still driving then are unfinished (UR), none
    times out, and the six rates sum to 100 %."""
    result = cli(
        "evaluate", "--net", "intersection", "--demand", "1200", "--config", str(_capped(tmp_path, 200, 250)),
        "--episodes", "1", "--quiet", "--out", str(tmp_path / "r"),
    )  # fmt: skip
    assert result.returncode == 0, result.stderr
    vehicles = pd.read_csv(tmp_path / "r" / "vehicles.csv")
    assert (vehicles["outcome"] == "unfinished").any() and not (vehicles["outcome"] == "timeout").any()
    assert (vehicles.loc[vehicles["outcome"] == "unfinished", "end_step"] == 250).all()
    episode = pd.read_csv(tmp_path / "r" / "episodes.csv").iloc[0]
    assert episode["steps"] == 250 and episode[["SR", "OR", "WR", "TR", "CR", "UR"]].sum() == pytest.approx(100.0)


def _capped(tmp_path, horizon: int, cap: int):
    config = tmp_path / "capped.toml"
    config.write_text(f"[sim]\nhorizon = {horizon}\nmax_episode_steps = {cap}\n")
    return config
