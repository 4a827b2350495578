"""Only sane inputs: a network whose lanes are too narrow for the AV, an AV no lane holds, an `--av-type` the
scenario lacks are refused in one line (exit 2); `--av-share` takes only cars (a long vType without vClass is
`passenger` to SUMO, its length tells it from a car); routes an AV cannot finish within its step limit are
reported at the start; `net info` says what the network holds."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pandas as pd
import pytest
from conftest import DEMAND

from mach3_sumo.sim.network import LANE_MARGIN
from mach3_sumo.sim.tools import sumo_binary


def cli(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "mach3_sumo.cli", *args], capture_output=True, text=True)


def refused(result: subprocess.CompletedProcess) -> str:
    """The one line of a refusal (exit 2)."""
    assert result.returncode == 2, result.stdout + result.stderr
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1, result.stderr
    return lines[0]


@pytest.fixture(scope="module")
def narrow_net(tmp_path_factory) -> Path:
    """A straight road of two edges, one lane each, 1.5 m wide."""
    folder = tmp_path_factory.mktemp("narrow")
    (folder / "n.nod.xml").write_text(
        '<nodes><node id="a" x="0" y="0"/><node id="b" x="100" y="0"/><node id="c" x="200" y="0"/></nodes>'
    )
    (folder / "n.edg.xml").write_text(
        '<edges><edge id="ab" from="a" to="b" numLanes="1" width="1.5"/>'
        '<edge id="bc" from="b" to="c" numLanes="1" width="1.5"/></edges>'
    )
    path = folder / "narrow.net.xml"
    subprocess.run(
        [sumo_binary("netconvert"), "-n", "n.nod.xml", "-e", "n.edg.xml", "-o", path.name],
        cwd=folder, check=True, capture_output=True,
    )  # fmt: skip
    return path


def test_a_lane_narrower_than_the_av_and_its_margin_is_refused_by_name(narrow_net, tmp_path):
    line = refused(cli("evaluate", "--net", str(narrow_net), "--episodes", "1", "--out", str(tmp_path / "o")))
    assert f"{narrow_net}: lane ab_0 is 1.5 m wide, too narrow for the AV (1.85 m wide" in line
    assert not (tmp_path / "o").exists()


def test_an_av_no_lane_holds_is_refused_naming_the_key(tmp_path):
    config = tmp_path / "wide.toml"
    config.write_text("[sim.vehicle]\nwidth = 50.0\n")
    line = refused(cli("evaluate", "--config", str(config), "--episodes", "1", "--out", str(tmp_path / "o")))
    assert line.startswith("mach3-sumo: error: [sim.vehicle] width = 50 m: no lane of")
    assert "the widest is 3.5 m" in line
    # 3.5 m lanes hold a car up to 3.5 - LANE_MARGIN wide: just above it is refused
    config.write_text(f"[sim.vehicle]\nwidth = {3.5 - LANE_MARGIN + 0.01}\n")
    assert "no lane of" in refused(cli("evaluate", "--config", str(config), "--out", str(tmp_path / "p")))


def test_an_av_type_the_scenario_lacks_is_refused(user_scenario, tmp_path):
    cfg = user_scenario(tmp_path / "s", 1.0)
    line = refused(cli("evaluate", "--sumocfg", str(cfg), "--av-type", "robotaxi", "--out", str(tmp_path / "o")))
    assert line == f"mach3-sumo: error: --av-type robotaxi: {cfg} defines no such vType (it has: car, av, bus, truck)"


def test_av_share_takes_no_long_vehicle_that_names_no_class(user_scenario, tmp_path):
    """A coach type without vClass (passenger to SUMO) 12.5 m long: never drawn, counted in episodes.csv."""
    cfg = user_scenario(tmp_path / "s", 1.0)
    coach = '  <vType id="coach" length="12.5"/>\n  <flow id="coach_we" type="coach" route="we" begin="0" end="100"'
    demand = DEMAND.replace("</routes>", f'{coach} vehsPerHour="120"/>\n</routes>')
    (cfg.parent / "demand.rou.xml").write_text(demand)
    result = cli("evaluate", "--sumocfg", str(cfg), "--av-share", "1", "--episodes", "1", "--quiet",
                 "--out", str(tmp_path / "o"))  # fmt: skip
    assert result.returncode == 0, result.stderr
    vehicles = pd.read_csv(tmp_path / "o" / "vehicles.csv")
    episode = pd.read_csv(tmp_path / "o" / "episodes.csv").iloc[0]
    assert len(vehicles) and not vehicles["vehicle_id"].str.startswith(("coach", "bus", "truck")).any()
    assert episode["left_to_sumo_not_a_car"] == 4  # 120 veh/h for 100 s
    assert list(episode.index[-2:]) == ["left_to_sumo_not_a_car", "avs_taken_over"]  # new columns come last


def test_routes_an_av_cannot_finish_within_its_step_limit_are_reported(tmp_path):
    """At 8.3 m/s an AV covers 8.3 m * 10 * 0.1 = 83 m within 100 steps: every bundled route is longer."""
    result = cli("evaluate", "--net", "intersection", "--av-max-steps", "100", "--agents", "2", "--horizon", "8",
                 "--episodes", "1", "--quiet", "--out", str(tmp_path / "o"))  # fmt: skip
    assert result.returncode == 0, result.stderr
    assert (
        "mach3-sumo: 12 of the 12 routes of intersection are longer than an AV covers within --av-max-steps 100 "
        "at 8.3 m/s (83 m): their AVs time out" in result.stderr
    )
    quiet = cli("evaluate", "--net", "intersection", "--agents", "2", "--horizon", "8", "--episodes", "1",
                "--quiet", "--out", str(tmp_path / "p"))  # fmt: skip
    assert quiet.returncode == 0 and "longer than" not in quiet.stderr


def test_net_info_reports_lights_roundabouts_lane_widths_and_reach(signalised):
    roundabout = cli("net", "info", "--net", "roundabout")
    assert roundabout.returncode == 0, roundabout.stderr
    assert "traffic lights: 0, roundabouts: 1" in roundabout.stdout
    assert "lane widths on the routes: 3.5-3.5 m" in roundabout.stdout
    assert "longest route 466.3 m; an AV covers 830 m within --av-max-steps 1000 at 8.3 m/s" in roundabout.stdout
    cross = cli("net", "info", "--net", signalised)
    assert "traffic lights: 1, roundabouts: 0" in cross.stdout
