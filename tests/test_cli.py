"""The command line as a user runs it: CSV tables, determinism, one-line errors with exit code 2."""

from __future__ import annotations

import os
import re
import subprocess
import sys
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from mach3_sumo.results.kpi import KPIS, VEHICLE_COLUMNS, episode_kpis


def cli(*args: str, cwd: Path | None = None, env: dict | None = None) -> subprocess.CompletedProcess:
    return subprocess.run(
        [sys.executable, "-m", "mach3_sumo.cli", *args], capture_output=True, text=True, cwd=cwd, env=env
    )


def evaluate(out: Path, *args: str) -> subprocess.CompletedProcess:
    result = cli("evaluate", "--episodes", "2", "--horizon", "400", "--quiet", "--out", str(out), *args)
    assert result.returncode == 0, result.stderr
    return result


@pytest.mark.parametrize("net,policy", [("roundabout", "sumo"), ("intersection", "track")])
def test_evaluate_writes_three_consistent_tables(tmp_path, net, policy):
    result = evaluate(tmp_path, "--net", net, "--policy", policy)
    vehicles = pd.read_csv(tmp_path / "vehicles.csv")
    episodes = pd.read_csv(tmp_path / "episodes.csv")
    summary = pd.read_csv(tmp_path / "summary.csv")
    assert list(vehicles.columns) == list(VEHICLE_COLUMNS)
    assert list(summary["kpi"]) == list(KPIS)
    assert list(summary.columns) == ["kpi", "unit", "avg", "std"]
    assert len(episodes) == 2 and set(KPIS) <= set(episodes.columns)
    assert (episodes["policy"] == policy).all() and (episodes["network"] == net).all()
    for row in episodes.itertuples():
        mine = vehicles[vehicles["episode"] == row.episode]
        assert len(mine) == row.vehicles
        assert row.steps >= 400  # the real length: AVs enter for 400 steps, then the episode drains
        recomputed = episode_kpis(mine, row.steps)
        for kpi in KPIS:
            assert recomputed[kpi] == pytest.approx(episodes.loc[row.Index, kpi], nan_ok=True)
        assert sum(episodes.loc[row.Index, k] for k in ("SR", "OR", "WR", "TR", "CR")) == pytest.approx(100.0)
    for kpi in KPIS:
        assert summary.set_index("kpi").loc[kpi, "avg"] == pytest.approx(episodes[kpi].mean(), nan_ok=True)
    assert "SR" in result.stdout and "avg (std)" in result.stdout


def test_same_seed_gives_identical_csvs_and_another_seed_does_not(tmp_path):
    evaluate(tmp_path / "a", "--net", "intersection", "--policy", "track", "--seed", "3")
    evaluate(tmp_path / "b", "--net", "intersection", "--policy", "track", "--seed", "3")
    evaluate(tmp_path / "c", "--net", "intersection", "--policy", "track", "--seed", "4")
    for name in ("vehicles.csv", "episodes.csv", "summary.csv"):
        assert (tmp_path / "a" / name).read_bytes() == (tmp_path / "b" / name).read_bytes()
    assert (tmp_path / "a" / "vehicles.csv").read_bytes() != (tmp_path / "c" / "vehicles.csv").read_bytes()


@pytest.mark.parametrize("policy", ["track", "cruise", "yield"])
def test_user_network_from_another_directory(tmp_path, grid_net, policy):
    result = cli(
        "evaluate",
        "--net",
        grid_net,
        "--policy",
        policy,
        "--episodes",
        "1",
        "--horizon",
        "300",
        "--quiet",
        "--out",
        "out",
        cwd=tmp_path,
    )
    assert result.returncode == 0, result.stderr
    vehicles = pd.read_csv(tmp_path / "out" / "vehicles.csv")
    assert len(vehicles) > 0 and (vehicles["outcome"] == "success").any()
    # netgenerate's right turns (3.9 m radius, 3.2 m lanes) taken at 8.3 m/s: the tracker lags by up to
    # half a metre and a few AVs clip the kerb; it is the rare outcome, not the rule
    assert (vehicles["outcome"] == "offroad").mean() < 0.15


def test_background_traffic_through_the_cli(tmp_path):
    evaluate(tmp_path, "--net", "intersection", "--policy", "sumo", "--background", "600", "--agents", "5")
    episodes = pd.read_csv(tmp_path / "episodes.csv")
    assert (episodes["background"] == 600).all()
    vehicles = pd.read_csv(tmp_path / "vehicles.csv", keep_default_na=False)
    # the rear-end count of each episode is the vehicles' own flag summed
    assert episodes["rear_ended_by_sumo"].tolist() == vehicles.groupby("episode")["rear_ended"].sum().tolist()


def assert_one_line_error(result: subprocess.CompletedProcess, *fragments: str) -> None:
    assert result.returncode == 2
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1, result.stderr
    assert "Traceback" not in result.stderr
    for fragment in fragments:
        assert fragment in lines[0]


def test_missing_network_file(tmp_path):
    assert_one_line_error(
        cli("evaluate", "--net", str(tmp_path / "nope.net.xml")), "nope.net.xml", "no such network file"
    )


def test_network_that_is_not_xml(tmp_path):
    path = tmp_path / "junk.net.xml"
    path.write_text("junk")
    assert_one_line_error(cli("evaluate", "--net", str(path)), "junk.net.xml", "not valid XML")


def test_network_without_usable_route(dead_end_net):
    assert_one_line_error(cli("evaluate", "--net", dead_end_net), "dead.net.xml", "no connected entry->exit route")


@pytest.mark.parametrize(
    "args,fragment",
    [
        (("--policy", "fly"), "--policy"),
        (("--agents", "0"), "--agents"),
        (("--agents", "many"), "--agents"),
        (("--horizon", "-5"), "--horizon"),
        (("--background", "-1"), "--background"),
        (("--backend", "carla"), "--backend"),
        (("--config", "/nonexistent.toml"), "nonexistent.toml"),
    ],
)
def test_bad_option_values(args, fragment):
    assert_one_line_error(cli("evaluate", *args), fragment)


def test_gui_without_a_display_is_a_clear_error():
    env = {k: v for k, v in os.environ.items() if k not in ("DISPLAY", "WAYLAND_DISPLAY")}
    assert_one_line_error(cli("evaluate", "--gui", "--episodes", "1", env=env), "--gui", "display")


def test_toml_config_fills_the_scenario(tmp_path):
    config = tmp_path / "scenario.toml"
    config.write_text('[sim]\nnet = "intersection"\nagents = 4\nhorizon = 120\n')
    result = cli(
        "evaluate",
        "--config",
        str(config),
        "--policy",
        "track",
        "--episodes",
        "1",
        "--quiet",
        "--out",
        str(tmp_path / "out"),
    )
    assert result.returncode == 0, result.stderr
    episodes = pd.read_csv(tmp_path / "out" / "episodes.csv")
    assert episodes.loc[0, "network"] == "intersection" and episodes.loc[0, "agents"] == 4
    bad = tmp_path / "bad.toml"
    bad.write_text("[sim]\nlanes = 3\n")
    assert_one_line_error(cli("evaluate", "--config", str(bad)), "bad.toml", "lanes")


@pytest.mark.parametrize(
    "text,fragments",
    [
        ("[simulation]\nagents = 3\n", ("[simulation]", "unknown table")),
        ('net = "intersection"\n', ("net", "unknown table")),
        ("sim = 5\n", ("sim", "must be a table")),
        ("[planner]\nt_minimum = 1.0\n", ("[planner]", "t_minimum")),
        ('[reward]\nsuccess = "lots"\n', ("[reward]", "success")),
        ("[tracker]\nposition_weight = true\n", ("[tracker]", "position_weight")),
    ],
)
def test_bad_config_tables_and_keys_are_errors_not_ignored(tmp_path, text, fragments):
    path = tmp_path / "c.toml"
    path.write_text(text)
    assert_one_line_error(cli("evaluate", "--config", str(path)), "c.toml", *fragments)


def test_binary_config_file_is_a_clear_error(tmp_path):
    path = tmp_path / "c.toml"
    path.write_bytes(bytes(range(256)))
    assert_one_line_error(cli("evaluate", "--config", str(path)), "c.toml")


def test_config_tables_reach_the_run(tmp_path):
    """[reward], [planner] and [sim] from one file; the network path is relative to the file's folder."""
    (tmp_path / "nets").mkdir()
    net = Path(__file__).parents[1] / "networks" / "intersection.net.xml"
    (tmp_path / "nets" / "x.net.xml").write_bytes(net.read_bytes())
    config = tmp_path / "run.toml"
    config.write_text(
        '[sim]\nnet = "nets/x.net.xml"\nagents = 3\nhorizon = 60\nav_max_steps = 40\n'
        "[planner]\nn_terminal_times = 9\n[reward]\nsuccess = 20.0\n"
    )
    result = cli("evaluate", "--config", str(config), "--episodes", "1", "--quiet", "--out", str(tmp_path / "o"))
    assert result.returncode == 0, result.stderr
    vehicles = pd.read_csv(tmp_path / "o" / "vehicles.csv")
    assert (vehicles["steps"] <= 40).all() and (vehicles["outcome"] == "timeout").any()


def test_a_checkpoint_for_a_scripted_policy_is_refused(tmp_path):
    path = tmp_path / "w.pt"
    path.write_bytes(b"x")
    assert_one_line_error(cli("evaluate", "--policy", "yield", "--checkpoint", str(path)), "--checkpoint", "yield")


def test_net_info_lists_routes():
    result = cli("net", "info", "--net", "intersection")
    assert result.returncode == 0
    assert result.stdout.count("r_") == 12


def test_interrupted_evaluation_keeps_finished_episodes(tmp_path):
    """Kill the run during episode 2: the tables of episode 1 are complete and readable."""
    process = subprocess.Popen(
        [sys.executable, "-m", "mach3_sumo.cli", "evaluate", "--episodes", "50", "--quiet", "--out", str(tmp_path)],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
    )
    try:
        for _ in range(600):
            if (tmp_path / "episodes.csv").exists():
                break
            try:
                process.wait(timeout=0.1)
            except subprocess.TimeoutExpired:
                pass
    finally:
        process.kill()
        process.wait()
    episodes = pd.read_csv(tmp_path / "episodes.csv")
    assert len(episodes) >= 1
    assert not np.isnan(episodes.loc[0, "SR"])
    assert not list(tmp_path.glob(".*.tmp"))


@pytest.mark.parametrize(
    "args,fragment",
    [
        (("--seed", "-1"), "--seed -1"),
        (("--seed", "99999999999"), "--seed 99999999999"),
        (("--seed", "2147483647", "--episodes", "2"), "--seed 2147483647"),
        (("--agents", "100000"), "--agents"),
    ],
)
def test_bad_values_found_up_front(tmp_path, args, fragment):
    assert_one_line_error(cli("evaluate", "--out", str(tmp_path / "o"), *args), fragment)
    assert not (tmp_path / "o" / "episodes.csv").exists()


@pytest.mark.parametrize(
    "table,fragment",
    [
        ("[sim.vehicle]\nwheelbase = 9.0\n", "wheelbase"),
        ("[sim.vehicle]\nlength = -4.5\n", "length"),
        ("[sim]\nspawn_gap = 1.0\n", "spawn_gap"),
    ],
)
def test_impossible_vehicle_geometry_names_the_file_and_key(tmp_path, table, fragment):
    path = tmp_path / "geometry.toml"
    path.write_text(table)
    result = cli("evaluate", "--config", str(path), "--out", str(tmp_path / "o"))
    assert_one_line_error(result, "geometry.toml", fragment)
    assert "--" not in result.stderr.split("error:")[1]  # names the file's key, not a command-line option


def test_out_that_is_a_file_or_cannot_be_made(tmp_path):
    existing = tmp_path / "file"
    existing.write_text("x")
    assert_one_line_error(cli("evaluate", "--out", str(existing)), "--out", "not a folder")
    assert_one_line_error(cli("evaluate", "--out", "/proc/mach3-sumo/out"), "--out", "cannot write")


def test_version():
    result = cli("--version")
    assert result.returncode == 0 and result.stdout.startswith("mach3-sumo ")


def test_printed_table_says_what_made_it(tmp_path):
    result = evaluate(tmp_path, "--net", "intersection", "--policy", "track", "--agents", "4", "--seed", "7")
    assert "track on intersection, 4 AVs: 2 episodes, seeds 7-8" in result.stdout


def test_the_progress_bar_counts_episodes_and_shows_real_steps(tmp_path):
    """An evaluation's episode drains past the horizon (its length is known at its end): the bar (tqdm, on
    stderr, also when that is no terminal) counts finished episodes, never to its total before the last one
    ended, and the steps it shows beside the label are those of the running episode."""
    result = cli("evaluate", "--net", "intersection", "--policy", "track", "--agents", "4", "--horizon", "200",
                 "--episodes", "2", "--out", str(tmp_path))  # fmt: skip
    assert result.returncode == 0, result.stderr
    episodes = pd.read_csv(tmp_path / "episodes.csv")
    assert (episodes["steps"] > 200).all()  # both drained past the horizon
    frames = [re.search(r"\| (\d+)/(\d+) \[.*?(?:episode=(\d+))?\]", f) for f in result.stderr.splitlines()]
    counts = [(int(m[1]), int(m[2]), m[3]) for m in frames if m]
    assert counts and {total for _, total, _ in counts} == {2}, counts
    assert [n for n, _, _ in counts] == sorted(n for n, _, _ in counts) and counts[-1][0] == 2
    assert all(n > int(last) for n, _, last in counts if last is not None)  # KPIs of a counted episode
    shown = [int(step) for step in re.findall(r": step (\d+)", result.stderr)]
    assert shown and max(shown) <= episodes["steps"].max()


@pytest.mark.parametrize("delay", [0.3, 1.0, 1.5, 2.5])
def test_ctrl_c_during_start_up_is_one_line(tmp_path, delay, default_sigint):
    import signal
    import time

    process = subprocess.Popen(
        [sys.executable, "-m", "mach3_sumo.cli", "evaluate", "--quiet", "--out", str(tmp_path)],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        preexec_fn=default_sigint,
    )
    time.sleep(delay)
    process.send_signal(signal.SIGINT)
    _, stderr = process.communicate(timeout=60)
    # exit 130, or (seen once, 0.3 s in, on a loaded machine) the interpreter ending itself by SIGINT after
    # our line, which a shell reports as 130 too
    assert process.returncode in (130, -signal.SIGINT), stderr
    assert "Traceback" not in stderr and len(stderr.strip().splitlines()) == 1


def test_stack_benchmark_ends_for_few_agents_and_steps():
    result = cli("bench", "--part", "stack", "--agents", "3", "--steps", "100")
    assert result.returncode == 0, result.stderr
    assert "whole stack" in result.stdout and "numpy" in result.stdout


def test_pyproject_declares_what_the_code_needs():
    import tomllib

    root = Path(__file__).parents[1]
    project = tomllib.loads((root / "pyproject.toml").read_text())
    assert project["project"]["requires-python"] == ">=3.11"  # tomllib
    dependencies = " ".join(project["project"]["dependencies"])
    for needed in ("gymnasium", "pettingzoo", "torch==2.13.0", "libsumo", "numba", "shapely"):
        assert needed in dependencies
    assert (root / project["project"]["readme"]).is_file()
    for folder in project["tool"]["setuptools"]["package-dir"].values():
        assert (root / folder).is_dir()


def test_train_benchmark_prints_its_figures():
    result = cli("bench", "--part", "train", "--net", "intersection", "--agents", "4", "--train-episodes", "2")
    assert result.returncode == 0, result.stderr
    assert "planning intervals/s" in result.stdout and "ms per critic update" in result.stdout
    for setting in ("today: guided.toml, --workers 0", "guided.toml, --workers 1", "new: guided-fast.toml"):
        assert setting in result.stdout
    assert "(1.00x today)" in result.stdout


def test_attach_benchmark_times_the_same_scenario_embedded_and_over_traci():
    result = cli("bench", "--part", "attach", "--net", "intersection", "--steps", "100")
    assert result.returncode == 0, result.stderr
    assert "embedded (libsumo" in result.stdout and "attached (TraCI" in result.stdout
    assert "attached / embedded time" in result.stdout


def test_an_empty_out_a_port_out_of_range_and_a_checkpoint_folder_are_one_line(tmp_path):
    """`--out ''` is the working folder to pathlib: refused; a TCP port lies in 1-65535; a folder given as
    the checkpoint is named as a folder."""
    cases = [
        (("evaluate", "--out", ""), "--out: must name a folder or file, not an empty string"),
        (("train", "--out", " "), "--out: must name a folder or file, not an empty string"),
        (("evaluate", "--sumo-output", ""), "--sumo-output: must name a folder or file"),
        (("attach", "--port", "70000", "--av-type", "av", "--net", "intersection", "--out", str(tmp_path / "a")),
         "--port: must be a TCP port, 1-65535, not 70000"),
        (("attach", "--port", "0", "--av-type", "av", "--net", "intersection", "--out", str(tmp_path / "a")),
         "--port: must be a TCP port, 1-65535, not 0"),
        (("evaluate", "--policy", "mach3", "--checkpoint", str(tmp_path), "--out", str(tmp_path / "e")),
         f"--checkpoint: {tmp_path}: is a folder, not a checkpoint file"),
        (("bench", "--part", "train", "--train-episodes", "1"),
         "--train-episodes: must be 0 or at least 2 (a warm-up, then learning), not 1"),
    ]  # fmt: skip
    for args, message in cases:
        result = cli(*args, cwd=tmp_path)
        assert result.returncode == 2 and message in result.stderr, (args, result.stderr)
        assert len(result.stderr.strip().splitlines()) == 1, result.stderr
    assert not (tmp_path / "a").exists() and sorted(p.name for p in tmp_path.iterdir()) == []
