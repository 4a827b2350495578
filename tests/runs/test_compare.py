"""`mach3-sumo compare`: levels of service and control delay against values worked out by hand, a staged
near-miss against SUMO's own SSM output, two tiny layouts side by side through the CLI (their paired
difference by hand), and `--episodes auto`'s stopping rule."""

from __future__ import annotations

import re
import subprocess
import sys

import numpy as np
import pandas as pd
import pytest
from conftest import open_in_chromium

from mach3_sumo.results.replications import precise_enough
from mach3_sumo.runs.compare import layout_report, level_of_service, read_conflicts, read_tripinfo
from mach3_sumo.sim.bridge import sumo_binary
from mach3_sumo.sim.network import Network, resolve_net


def test_levels_of_service_follow_the_hcm_thresholds():
    assert [level_of_service(d) for d in (0, 10, 10.1, 15, 25, 35, 50, 50.1)] == list("AABBCDEF")
    assert [level_of_service(d, signalised=True) for d in (10, 20, 35, 55, 80, 80.1)] == list("ABCDEF")
    assert level_of_service(float("nan")) == ""


def _trip(vid, vtype, lane, arrival, time_loss, depart_delay, duration=60.0, waiting=0.0, arrival_lane=""):
    return (
        f'<tripinfo id="{vid}" depart="1.00" departLane="{lane}" arrivalLane="{arrival_lane}" arrival="{arrival:.2f}" '
        f'duration="{duration:.2f}" '
        f'timeLoss="{time_loss:.2f}" waitingTime="{waiting:.2f}" departDelay="{depart_delay:.2f}" vType="{vtype}"/>'
    )


def test_control_delay_throughput_and_los_per_approach_by_hand(tmp_path):
    """One hour of simulated time (36,000 steps). E_in (from the east): two finished cars with timeLoss +
    departDelay 8 + 1 (through) and 12 + 1 s (right) -> 11 s, LOS B, 2 veh/h; N_in: one AV with 30 + 0 s
    -> D (an unfinished car there is left out of the delay but counted as a vehicle); the AV took 400 steps
    = 40 s for a route of length L at v_max -> delay 40 - L / v_max."""
    network = Network(resolve_net("intersection"))
    route = next(r for r in network.routes if r.entry == "N_in")
    sumo = tmp_path / "sumo"
    sumo.mkdir()
    trips = [
        _trip("h1", "human", "E_in_0", 61, 8, 1, duration=50, waiting=2, arrival_lane="W_out_0"),
        _trip("h2", "human", "E_in_1", 71, 12, 1, duration=70, waiting=4, arrival_lane="N_out_0"),
        _trip("av0", "av", f"{route.entry}_0", 41, 30, 0, duration=40),
        _trip("h3", "human", f"{route.entry}_1", -1, 5, 0),
    ]
    (sumo / "seed7.tripinfo.xml").write_text("<tripinfos>" + "".join(trips) + "</tripinfos>")
    (sumo / "seed7.queue.xml").write_text(
        '<queue-export><interval begin="0" end="60"><edge id="E_in" percentileQueueLengthInMeters="12.5" '
        'maxQueueLengthInMeters="20"/></interval><interval begin="60" end="120"><edge id="E_in" '
        'percentileQueueLengthInMeters="17.5" maxQueueLengthInMeters="25"/></interval></queue-export>'
    )
    (sumo / "seed7.ssm.xml").write_text("<SSMLog/>")
    run = tmp_path / "run"
    run.mkdir()
    pd.DataFrame({"episode": [0], "seed": [7], "steps": [36_000]}).to_csv(run / "episodes.csv", index=False)
    pd.DataFrame(
        {
            "vehicle_id": ["av0"],
            "route": [route.id],
            "outcome": ["success"],
            "steps": [400],
            "end_x": [0.0],
            "end_y": [0.0],
        }
    ).to_csv(run / "vehicles.csv", index=False)
    assert route.entry == "N_in"
    summary, approaches, movements, events = layout_report(run, sumo, network, "av", 10.0, 0.1)
    table = approaches.set_index("approach")
    assert table.loc["E_in", "control_delay_s"] == pytest.approx(11.0)
    assert table.loc["E_in", "LOS"] == "B" and table.loc["E_in", "throughput_veh_h"] == pytest.approx(2.0)
    assert table.loc["E_in", "queue_p95_m"] == pytest.approx(17.5)  # the worst interval's 95th percentile
    assert table.loc["N_in", "control_delay_s"] == pytest.approx(30.0) and table.loc["N_in", "LOS"] == "D"
    assert table.loc["N_in", "vehicles"] == 2 and table.loc["N_in", "queue_p95_m"] == 0.0
    length = network.paths.length[network.route_index[route.id]]
    assert summary["AV delay [s]"] == pytest.approx(40.0 - length / 10.0)
    assert summary["AV throughput [AV/h]"] == pytest.approx(1.0)
    assert summary["control delay [s]"] == pytest.approx((9 + 13 + 30) / 3)
    assert summary["worst approach LOS"] == "D"
    # per movement: from the east (E_in), h1 straight through to W_out (9 s, A), h2 right to N_out (13 s, B)
    turns = movements.set_index(["approach", "movement"])
    assert turns.loc[("E_in", "through"), "control_delay_s"] == pytest.approx(9.0)
    assert turns.loc[("E_in", "right"), ["vehicles", "LOS"]].tolist() == [1, "B"]
    assert set(movements["direction"]) == {"E", "N"} and table.loc["E_in", "direction"] == "E"
    assert summary["human travel time [s]"] == pytest.approx(60.0)  # finished SUMO drivers only
    assert summary["human waiting time [s]"] == pytest.approx(3.0)
    assert summary["SSM conflicts [1/h]"] == 0.0 and len(events) == 0


def test_a_staged_near_miss_is_read_as_sumo_records_it(tmp_path):
    """Two SUMO cars 100 m into crossing arms at 13 m/s at the same time: SUMO's SSM device records one
    encounter (from each side) with PET 1.49 s at (-6.15, -5.25); TTC 2.64 s and DRAC 1.39 m/s^2 stay
    inside the thresholds."""
    routes = tmp_path / "staged.rou.xml"
    routes.write_text(
        '<routes><vType id="human" vClass="passenger"/>'
        '<vehicle id="north" type="human" route="r_N_in_S_out" depart="0" departPos="100" departSpeed="13"/>'
        '<vehicle id="west" type="human" route="r_W_in_E_out" depart="0" departPos="100" departSpeed="13"/></routes>'
    )
    ssm = tmp_path / "ssm.xml"
    network_routes = resolve_net("intersection").parents[1] / "routes" / "intersection.rou.xml"
    subprocess.run(
        [sumo_binary("sumo"), "-n", str(resolve_net("intersection")), "-r", f"{network_routes},{routes}",
         "--end", "60", "--step-length", "0.1", "--no-step-log", "--device.ssm.probability", "1",
         "--device.ssm.measures", "TTC DRAC PET", "--device.ssm.thresholds", "1.5 3.0 1.5",
         "--device.ssm.file", str(ssm)],
        check=True, capture_output=True,
    )  # fmt: skip
    conflicts = read_conflicts(ssm)
    assert len(conflicts) == 1
    row = conflicts.iloc[0]
    assert (row["a"], row["b"], row["measure"]) == ("north", "west", "PET")
    assert row["value"] == pytest.approx(1.49) and (row["x"], row["y"]) == pytest.approx((-6.15, -5.25))


def test_compare_two_tiny_layouts(tmp_path):
    layout = tmp_path / "cross-b.net.xml"
    layout.write_bytes(resolve_net("intersection").read_bytes())
    out = tmp_path / "cmp"
    args = ["--demand", "1200", "--av-share", "0.5", "--horizon", "300", "--episodes", "2", "--quiet"]
    result = subprocess.run(
        [sys.executable, "-m", "mach3_sumo.cli", "compare", "--net", str(layout), "--net", "roundabout", *args]
        + ["--out", str(out)],
        capture_output=True,
        text=True,
    )
    assert result.returncode == 0, result.stderr
    table = pd.read_csv(out / "compare.csv")
    assert list(table["network"]) == ["cross-b", "roundabout"] and list(table["policy"]) == ["yield", "yield"]
    assert {"SR", "CR", "AV throughput [AV/h]", "AV delay [s]", "SSM conflicts [1/h]"} <= set(table.columns)
    assert (table["AV throughput [AV/h]"] > 0).all()
    approaches = pd.read_csv(out / "approaches.csv")
    assert (approaches.groupby("network").size() == 4).all()
    assert set(approaches["LOS"].dropna()) <= set("ABCDEF")
    for name in ("compare.png", "conflicts-cross-b-yield.png", "conflicts-roundabout-yield.png"):
        assert (out / name).read_bytes()[:4] == b"\x89PNG"
    assert "Per approach" in (out / "compare.md").read_text()

    # the roundabout minus the cross on the same two seeds, seed by seed from SUMO's tripinfo
    def delays(layout):
        means = []
        for seed in (0, 1):
            trips = read_tripinfo(out / layout / "yield" / "sumo" / f"seed{seed}.tripinfo.xml")
            done = trips[trips["finished"]]
            means.append((done["time_loss"] + done["depart_delay"]).mean())
        return np.array(means)

    difference = delays("roundabout") - delays("cross-b")
    paired = pd.read_csv(out / "differences.csv").iloc[0]
    assert (paired["layout"], paired["minus"], paired["seeds"]) == ("roundabout", "cross-b", 2)
    assert paired["control delay difference [s]"] == pytest.approx(difference.mean())
    # n = 2: s = |d0 - d1| / sqrt(2), half-width t(0.975, 1) s / sqrt(2) = 12.7062 |d0 - d1| / 2
    assert paired["+- [s]"] == pytest.approx(12.7062 * abs(difference[0] - difference[1]) / 2, rel=1e-4)
    assert (table["episodes"] == 2).all() and table["control delay +- [s]"].notna().all()
    # compare.html, self-contained, in a real headless browser: every table and image shows
    page = (out / "compare.html").read_text()
    assert not re.search(r'(src|href)="(https?:)?//', page)  # nothing fetched from elsewhere
    loaded = open_in_chromium(out / "compare.html", out / "compare-screenshot.png")
    assert loaded == {"images": "3/3", "tables": "4"}, loaded  # summary, differences, approaches, movements
    assert (out / "compare-screenshot.png").read_bytes()[:4] == b"\x89PNG"
    again = subprocess.run(
        [sys.executable, "-m", "mach3_sumo.cli", "compare", "--net", str(layout), "--net", "roundabout", *args]
        + ["--out", str(out)],
        capture_output=True,
        text=True,
    )
    assert again.returncode == 2 and "--overwrite" in again.stderr and len(again.stderr.strip().splitlines()) == 1


def test_episodes_auto_runs_seeds_until_the_control_delay_is_known_within_ten_percent(tmp_path):
    """One layout, --episodes auto: at least 10 seeds; stopping before 25 means the 95 % half-width of the
    per-episode control delay (read back from SUMO's tripinfo) lies within 10 % of its mean, and one seed
    fewer did not."""
    out = tmp_path / "auto"
    result = subprocess.run(
        [sys.executable, "-m", "mach3_sumo.cli", "compare", "--net", "intersection", "--demand", "900",
         "--av-share", "0.3", "--horizon", "200", "--episodes", "auto", "--quiet", "--out", str(out)],
        capture_output=True, text=True,
    )  # fmt: skip
    assert result.returncode == 0, result.stderr
    episodes = int(pd.read_csv(out / "compare.csv")["episodes"].iloc[0])
    assert 10 <= episodes <= 25
    assert len(pd.read_csv(out / "intersection" / "yield" / "episodes.csv")) == episodes
    delays = []
    for seed in range(episodes):
        trips = read_tripinfo(out / "intersection" / "yield" / "sumo" / f"seed{seed}.tripinfo.xml")
        done = trips[trips["finished"]]
        delays.append((done["time_loss"] + done["depart_delay"]).mean())
    if episodes < 25:
        assert precise_enough(delays) and (episodes == 10 or not precise_enough(delays[:-1]))
        assert "known within 10 %" in (out / "compare.md").read_text()
    else:
        assert "not within 10 % there: intersection / yield" in (out / "compare.md").read_text()


def test_a_sweep_runs_the_comparison_at_every_demand_and_av_share(tmp_path):
    """--demand 600,1200 --av-share 0.25,0.5: four comparisons, each in its own folder, gathered in
    sweep.csv (the points' own rows) with a heat map; --episodes auto is refused in a sweep."""
    out = tmp_path / "sweep"
    base = [sys.executable, "-m", "mach3_sumo.cli", "compare", "--net", "intersection", "--demand", "600,1200",
            "--av-share", "0.25,0.5", "--horizon", "150", "--quiet", "--out", str(out)]  # fmt: skip
    result = subprocess.run([*base, "--episodes", "1"], capture_output=True, text=True)
    assert result.returncode == 0, result.stderr
    sweep = pd.read_csv(out / "sweep.csv")
    points = list(zip(sweep["demand"], sweep["av_share"], strict=True))
    assert points == [(600, 0.25), (600, 0.5), (1200, 0.25), (1200, 0.5)]
    for row in sweep.itertuples():
        point = pd.read_csv(out / f"demand-{row.demand}-avs-{row.av_share:g}" / "compare.csv").iloc[0]
        assert point["control delay [s]"] == pytest.approx(sweep.loc[row.Index, "control delay [s]"])
        assert point["SR"] == sweep.loc[row.Index, "SR"]
    assert (out / "sweep.png").read_bytes()[:4] == b"\x89PNG" and "control delay" in (out / "sweep.md").read_text()
    refused = subprocess.run([*base, "--episodes", "auto", "--overwrite"], capture_output=True, text=True)
    assert refused.returncode == 2 and "--episodes auto: not in a sweep" in refused.stderr
    assert len(refused.stderr.strip().splitlines()) == 1
