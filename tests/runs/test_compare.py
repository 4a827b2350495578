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
from mach3_sumo.runs.compare import layout_report, level_of_service
from mach3_sumo.runs.trips import Period, read_conflicts, read_tripinfo
from mach3_sumo.sim.arrivals import ARRIVAL_COLUMNS
from mach3_sumo.sim.bridge import sumo_binary
from mach3_sumo.sim.network import Network, resolve_net


def test_levels_of_service_follow_the_hcm_thresholds():
    assert [level_of_service(d) for d in (0, 10, 10.1, 15, 25, 35, 50, 50.1)] == list("AABBCDEF")
    assert [level_of_service(d, signalised=True) for d in (10, 20, 35, 55, 80, 80.1)] == list("ABCDEF")
    assert level_of_service(float("nan")) == ""


def _trip(vid, vtype, lane, depart, arrival, time_loss, duration=60.0, waiting=0.0, arrival_lane=""):
    return (
        f'<tripinfo id="{vid}" depart="{depart:.2f}" departLane="{lane}" arrivalLane="{arrival_lane}" '
        f'arrival="{arrival:.2f}" duration="{duration:.2f}" timeLoss="{time_loss:.2f}" waitingTime="{waiting:.2f}" '
        f'departDelay="0.00" vType="{vtype}"/>'
    )


def test_period_measures_with_unfinished_and_unserved_trips_by_hand(tmp_path):
    """A 10 s warm-up, then a 3600 s analysis period (one hour); the run ended at 3700 s. Arrivals (route
    numbers of the bundled intersection): sumo0 at 5 s and av8 at 2 s are the warm-up's, sumo6 at 3700 s
    after the period: none of them counts. From the east: sumo1 (through) arrived at 20 s, entered at 21 s,
    lost 8 s -> 9 s; sumo2 (right) 30 -> 31 s, lost 12 -> 13 s: mean 11 s, LOS B. From the north: av3 (left)
    arrived at 40 s, entered at the decision step 40.4 s, lost 30 s -> 30.4 s (D); sumo4 (through) entered at
    50 s and is still driving at the end with 100 s lost so far (unfinished: 100 s); sumo5 (through) arrived
    at 3000 s and never entered (blocked: 3700 - 3000 = 700 s): the north's through movement 400 s, F, two
    unserved; the approach (30.4 + 100 + 700) / 3 = 276.8 s, F; the junction (9 + 13 + 30.4 + 100 + 700) / 5
    = 170.48 s."""
    network = Network(resolve_net("intersection"))
    sumo = tmp_path / "sumo"
    sumo.mkdir()
    arrivals = [  # id, time_s, kind, approach, direction, movement, route
        ("av8", 2.0, "av", "N_in", "N", "left", 3), ("sumo0", 5.0, "sumo", "E_in", "E", "through", 2),
        ("sumo1", 20.0, "sumo", "E_in", "E", "through", 2), ("sumo2", 30.0, "sumo", "E_in", "E", "right", 0),
        ("av3", 40.0, "av", "N_in", "N", "left", 3), ("sumo4", 50.0, "sumo", "N_in", "N", "through", 4),
        ("sumo5", 3000.0, "sumo", "N_in", "N", "through", 4), ("sumo6", 3700.0, "sumo", "E_in", "E", "left", 1),
    ]  # fmt: skip
    pd.DataFrame(arrivals, columns=ARRIVAL_COLUMNS).to_csv(sumo / "seed7.arrivals.csv", index=False)
    trips = [
        _trip("av8", "av", "N_in_1", 2.4, 30.0, 3.0),
        _trip("sumo0", "human", "E_in_0", 5.0, 40.0, 2.0),
        _trip("sumo1", "human", "E_in_0", 21.0, 71.0, 8.0, duration=50, waiting=2, arrival_lane="W_out_0"),
        _trip("sumo2", "human", "E_in_1", 31.0, 101.0, 12.0, duration=70, waiting=4, arrival_lane="N_out_0"),
        _trip("av3", "av", "N_in_1", 40.4, 80.4, 30.0, duration=40),
        _trip("sumo4", "human", "N_in_0", 50.0, -1.0, 100.0),
    ]
    (sumo / "seed7.tripinfo.xml").write_text("<tripinfos>" + "".join(trips) + "</tripinfos>")
    (sumo / "seed7.queue.xml").write_text(
        '<queue-export><interval begin="0" end="60"><edge id="E_in" percentileQueueLengthInMeters="30" '
        'maxQueueLengthInMeters="40"/></interval><interval begin="60" end="120"><edge id="E_in" '
        'percentileQueueLengthInMeters="17.5" maxQueueLengthInMeters="25"/></interval></queue-export>'
    )
    (sumo / "seed7.ssm.xml").write_text("<SSMLog/>")
    run = tmp_path / "run"
    run.mkdir()
    pd.DataFrame({"episode": [0], "seed": [7], "steps": [37_000]}).to_csv(run / "episodes.csv", index=False)
    records = {"episode": [0, 0], "vehicle_id": ["av8", "av3"], "route": ["r_N_in_E_out"] * 2,
               "outcome": ["collision", "success"], "steps": [100, 400], "end_x": [0.0, 0.0], "end_y": [0.0, 0.0],
               "mean_abs_steer_rate": [0.0, 0.0], "mean_abs_accel": [0.0, 0.0], "mean_abs_jerk": [0.0, 0.0],
               "red_light_runs": [0, 0], "priority_violations": [0, 0]}  # fmt: skip
    pd.DataFrame(records).to_csv(run / "vehicles.csv", index=False)
    summary, approaches, movements, events = layout_report(run, sumo, network, Period(10.0, 3600.0), 10.0, 0.1)
    table = approaches.set_index("approach")
    assert table.loc["E_in", "control_delay_s"] == pytest.approx(11.0) and table.loc["E_in", "LOS"] == "B"
    assert table.loc["E_in", ["vehicles", "demand_veh_h", "served_veh_h", "unserved"]].tolist() == [2, 2, 2, 0]
    assert table.loc["E_in", "queue_p95_m"] == pytest.approx(17.5)  # the warm-up's interval left out
    assert table.loc["N_in", "control_delay_s"] == pytest.approx(276.8) and table.loc["N_in", "LOS"] == "F"
    assert table.loc["N_in", ["vehicles", "served_veh_h", "unserved"]].tolist() == [3, 1, 2]
    assert table.loc["N_in", "queue_p95_m"] == 0.0 and table.loc["E_in", "queue_p95_veh"] == pytest.approx(17.5 / 7.5)
    assert table.loc["N_in", "av_delay_s"] == pytest.approx(30.4) and table.loc["N_in", "sumo_delay_s"] == 400.0
    assert np.isnan(table.loc["E_in", "av_delay_s"]) and np.isnan(table.loc["E_in", "control_delay_pm_s"])
    turns = movements.set_index(["direction", "movement"])
    assert turns.loc[("E", "through"), "control_delay_s"] == pytest.approx(9.0)
    assert turns.loc[("E", "right"), ["vehicles", "LOS"]].tolist() == [1, "B"]
    assert turns.loc[("N", "left"), "control_delay_s"] == pytest.approx(30.4) and turns.loc[("N", "left"), "LOS"] == "D"
    assert turns.loc[("N", "through"), ["control_delay_s", "LOS", "unserved"]].tolist() == [400.0, "F", 2.0]
    assert ("E", "left") not in turns.index  # sumo6 came after the period
    assert summary["control delay [s]"] == pytest.approx(170.48)
    assert summary["demand [veh/h]"] == 5 and summary["served [veh/h]"] == 3 and summary["unserved [veh/period]"] == 2
    length = network.paths.length[network.route_index["r_N_in_E_out"]]
    assert summary["AV delay [s]"] == pytest.approx(40.0 - length / 10.0)
    assert summary["SR"] == 100.0 and summary["CR"] == 0.0  # av8's collision was in the warm-up
    assert summary["worst approach LOS"] == "F"
    assert summary["human travel time [s]"] == pytest.approx(60.0)  # finished SUMO drivers of the period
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
    assert (row["a"], row["b"], row["measure"], row["type"]) == ("north", "west", "PET", "crossing")
    assert row["value"] == pytest.approx(1.49) and (row["x"], row["y"]) == pytest.approx((-6.15, -5.25))


def test_compare_two_tiny_layouts(tmp_path):
    layout = tmp_path / "cross-b.net.xml"
    layout.write_bytes(resolve_net("intersection").read_bytes())
    out = tmp_path / "cmp"
    args = ["--demand", "1200", "--av-share", "0.5", "--warmup", "10", "--period", "30", "--episodes", "2", "--quiet"]
    result = subprocess.run(
        [sys.executable, "-m", "mach3_sumo.cli", "compare", "--net", str(layout), "--net", "roundabout", *args]
        + ["--out", str(out)],
        capture_output=True,
        text=True,
    )
    assert result.returncode == 0, result.stderr
    table = pd.read_csv(out / "compare.csv")
    assert list(table["network"]) == ["cross-b", "roundabout"] and list(table["policy"]) == ["yield", "yield"]
    assert {"SR", "CR", "UR", "served [veh/h]", "AV delay [s]", "SSM conflicts [1/h]"} <= set(table.columns)
    assert (table["served [veh/h]"] > 0).all()
    # one stream of arrivals for both layouts, vehicle for vehicle (common random numbers)
    for seed in (0, 1):
        name = f"yield/sumo/seed{seed}.arrivals.csv"
        cross, ring = (pd.read_csv(out / net / name) for net in ("cross-b", "roundabout"))
        same = ["id", "time_s", "kind", "direction", "movement"]
        assert len(cross) > 20 and cross[same].equals(ring[same])
        assert set(cross["kind"]) == {"av", "sumo"} and cross["time_s"].max() < 40.0
    approaches = pd.read_csv(out / "approaches.csv")
    assert (approaches.groupby("network").size() == 4).all()
    # the reference runs: geometric delay from free flow, capacity and v/c from saturation
    for net in ("cross-b", "roundabout"):
        for kind in ("free-flow", "saturated"):
            assert len(pd.read_csv(out / net / "yield" / kind / "episodes.csv")) == 1
    assert (approaches["capacity_veh_h"] > 0).all()
    assert approaches["v_c"].to_numpy() == pytest.approx((approaches["demand_veh_h"] / approaches["capacity_veh_h"]))
    assert set(approaches["LOS"].dropna()) <= set("ABCDEF")
    for name in ("compare.png", "conflicts-cross-b-yield.png", "conflicts-roundabout-yield.png"):
        assert (out / name).read_bytes()[:4] == b"\x89PNG"
    assert "Per approach" in (out / "compare.md").read_text()

    # the roundabout minus the cross on the same two seeds, seed by seed from the arrivals and SUMO's tripinfo
    def delays(layout):
        return np.array([_period_delay(out / layout / "yield", seed, 10.0, 40.0) for seed in (0, 1)])

    difference = delays("roundabout") - delays("cross-b")
    paired = pd.read_csv(out / "differences.csv").iloc[0]
    assert (paired["layout"], paired["minus"], paired["seeds"]) == ("roundabout", "cross-b", 2)
    assert paired["control delay difference [s]"] == pytest.approx(difference.mean())
    # n = 2: s = |d0 - d1| / sqrt(2), half-width t(0.975, 1) s / sqrt(2) = 12.7062 |d0 - d1| / 2
    assert paired["+- [s]"] == pytest.approx(12.7062 * abs(difference[0] - difference[1]) / 2, rel=1e-4)
    assert (table["episodes"] == 2).all() and table["control delay +- [s]"].notna().all()
    assert pd.read_csv(out / "movements.csv")["control_delay_pm_s"].notna().any()  # over the two episodes
    kinds = table[["SSM crossing [1/h]", "SSM rear-end [1/h]", "SSM merging [1/h]", "SSM other [1/h]"]].sum(axis=1)
    assert kinds.to_numpy() == pytest.approx(table["SSM conflicts [1/h]"].to_numpy())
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


def _period_delay(run, seed, start, end):
    """Mean control delay [s] of the vehicles arriving in [start, end) s of one seed's episode, worked out
    from its arrivals and SUMO's tripinfo: time lost + departure - arrival, or for one that never entered,
    the run's end - arrival."""
    arrivals = pd.read_csv(run / "sumo" / f"seed{seed}.arrivals.csv")
    arrivals = arrivals[(arrivals["time_s"] >= start) & (arrivals["time_s"] < end)]
    trips = read_tripinfo(run / "sumo" / f"seed{seed}.tripinfo.xml").set_index("id")
    episodes = pd.read_csv(run / "episodes.csv").set_index("seed")
    total = 0.0
    for vid, time in zip(arrivals["id"], arrivals["time_s"], strict=True):
        if vid in trips.index and trips.loc[vid, "depart"] >= 0:
            total += trips.loc[vid, "time_loss"] + trips.loc[vid, "depart"] - time
        else:
            total += episodes.loc[seed, "steps"] * 0.1 - time
    return total / len(arrivals)


def test_episodes_auto_runs_seeds_until_the_control_delay_is_known_within_ten_percent(tmp_path):
    """One layout, --episodes auto: at least 10 seeds; stopping before 25 means the 95 % half-width of the
    per-episode control delay (read back from SUMO's tripinfo) lies within 10 % of its mean, and one seed
    fewer did not."""
    out = tmp_path / "auto"
    result = subprocess.run(
        [sys.executable, "-m", "mach3_sumo.cli", "compare", "--net", "intersection", "--demand", "900",
         "--av-share", "0.3", "--warmup", "0", "--period", "20", "--episodes", "auto", "--quiet", "--out", str(out)],
        capture_output=True, text=True,
    )  # fmt: skip
    assert result.returncode == 0, result.stderr
    episodes = int(pd.read_csv(out / "compare.csv")["episodes"].iloc[0])
    assert 10 <= episodes <= 25
    assert len(pd.read_csv(out / "intersection" / "yield" / "episodes.csv")) == episodes
    delays = [_period_delay(out / "intersection" / "yield", seed, 0.0, 20.0) for seed in range(episodes)]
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
            "--av-share", "0.25,0.5", "--warmup", "0", "--period", "15", "--quiet", "--out", str(out)]  # fmt: skip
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


def test_a_turning_count_table_gives_both_layouts_the_same_movements(tmp_path):
    """counts.csv with four movements: both layouts get exactly those, the same vehicles, and movements.csv
    names them by compass point."""
    counts = tmp_path / "counts.csv"
    counts.write_text("approach,movement,veh_h\nN,left,600\nN,through,300\nE,right,900\nS,through,0\n")
    out = tmp_path / "cmp"
    result = subprocess.run(
        [sys.executable, "-m", "mach3_sumo.cli", "compare", "--net", "intersection", "roundabout", "--demand",
         str(counts), "--warmup", "0", "--period", "30", "--episodes", "1", "--quiet", "--out", str(out)],
        capture_output=True, text=True,
    )  # fmt: skip
    assert result.returncode == 0, result.stderr
    movements = pd.read_csv(out / "movements.csv")
    for network in ("intersection", "roundabout"):
        turns = movements[movements["network"] == network]
        assert set(zip(turns["direction"], turns["movement"], strict=True)) <= {("N", "left"), ("N", "through"),
                                                                                ("E", "right")}  # fmt: skip
    arrivals = [pd.read_csv(out / n / "yield" / "sumo" / "seed0.arrivals.csv") for n in ("intersection", "roundabout")]
    assert arrivals[0][["id", "time_s", "movement"]].equals(arrivals[1][["id", "time_s", "movement"]])
    assert "turning counts of counts.csv" in (out / "compare.md").read_text()


@pytest.mark.parametrize(
    "table, message",
    [
        ("approach,movement,veh_h\nN,left,60\nN,u,30\n", "line 3 (N,u,30): intersection has no u movement from the N"),
        ("approach,movement,veh_h\nNE,left,60\n", "line 2 (NE,left,60): intersection has no left movement from the NE"),
        ("approach,movement,veh_h\nN,left,-5\n", "line 2 (N,left,-5): veh_h must be a finite number >= 0"),
        ("approach,movement,veh_h\nN,left,lots\n", "line 2 (N,left,lots): veh_h not a number: 'lots'"),
        ("approach,movement,veh_h\nN,sideways,5\n", "line 2 (N,sideways,5): the movement must be one of left"),
        ("approach,movement,veh_h\nup,left,5\n", "line 2 (up,left,5): the approach must be a compass point"),
        ("approach,movement,veh_h\nN,left,5\nN,left,7\n", "line 3 (N,left,7): N left is given twice"),
        ("from,turn,flow\nN,left,5\n", "line 1 must be the header approach,movement,veh_h"),
    ],
)
def test_a_bad_count_table_is_one_line_naming_its_row(tmp_path, table, message):
    counts = tmp_path / "counts.csv"
    counts.write_text(table)
    result = subprocess.run(
        [sys.executable, "-m", "mach3_sumo.cli", "compare", "--net", "intersection", "--demand", str(counts),
         "--quiet", "--out", str(tmp_path / "out")],
        capture_output=True, text=True,
    )  # fmt: skip
    assert result.returncode == 2 and message in result.stderr, result.stderr
    assert len(result.stderr.strip().splitlines()) == 1 and str(counts) in result.stderr
    assert not (tmp_path / "out").exists()
