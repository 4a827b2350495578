"""`evaluate --sumo-output DIR`: SUMO's own FCD and tripinfo files of every episode, AVs and background cars,
agreeing with our own vehicles.csv."""

from __future__ import annotations

import subprocess
import sys
import xml.etree.ElementTree as ET

import pandas as pd


def test_sumo_output_writes_fcd_and_tripinfo_per_episode(tmp_path):
    out, sumo = tmp_path / "res", tmp_path / "sumo"
    args = ["--net", "intersection", "--agents", "4", "--horizon", "100", "--episodes", "2", "--seed", "3"]
    result = subprocess.run(
        [sys.executable, "-m", "mach3_sumo.cli", "evaluate", *args, "--background", "900", "--quiet"]
        + ["--policy", "yield", "--out", str(out), "--sumo-output", str(sumo)],
        capture_output=True,
        text=True,
    )
    assert result.returncode == 0, result.stderr
    assert sorted(p.name for p in sumo.iterdir()) == [
        "seed3.fcd.xml",
        "seed3.tripinfo.xml",
        "seed4.fcd.xml",
        "seed4.tripinfo.xml",
    ]
    vehicles = pd.read_csv(out / "vehicles.csv")
    for seed in (3, 4):
        trips = {t.get("id"): t for t in ET.parse(sumo / f"seed{seed}.tripinfo.xml").getroot().iter("tripinfo")}
        ours = set(vehicles.loc[vehicles["episode"] == seed - 3, "vehicle_id"])
        assert ours <= set(trips)  # every AV of the episode has SUMO's trip record ...
        succeeded = set(
            vehicles.loc[(vehicles["episode"] == seed - 3) & (vehicles["outcome"] == "success"), "vehicle_id"]
        )
        # SUMO's arrival time of a succeeded AV is within a step of ours (episode steps of 0.1 s); one that
        # ends in the episode's last step is written as an unfinished trip (arrival -1)
        episode = vehicles[vehicles["episode"] == seed - 3].set_index("vehicle_id")
        ends = episode.loc[list(succeeded), "end_step"]
        arrivals = {v: float(trips[v].get("arrival")) for v in succeeded}
        assert any(a >= 0 for a in arrivals.values())
        assert all(a < 0 or abs(a - 0.1 * ends[v]) <= 0.1 + 1e-6 for v, a in arrivals.items())
        fcd = ET.parse(sumo / f"seed{seed}.fcd.xml").getroot()
        seen = {v.get("id") for step in fcd.iter("timestep") for v in step.iter("vehicle")}
        assert ours <= seen
