"""The user-facing scripts (examples/, evaluation/, training/) still import: a moved import path breaks a
test here, not a user's run. A script with a `__name__ == "__main__"` guard is loaded from its path as a
module (its imports and definitions run, its main work does not); the two without one do their work at
import, so they are run the way their docs say, on small real inputs."""

from __future__ import annotations

import ast
import importlib.util
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from mach3_sumo.results.kpi import KPIS

REPOSITORY = Path(__file__).resolve().parents[1]
SCRIPTS = sorted(
    str(p.relative_to(REPOSITORY))
    for folder in ("examples", "evaluation", "training")
    for p in (REPOSITORY / folder).glob("*.py")
)
UNGUARDED = ("evaluation/table.py", "training/plot.py")
"""Scripts without a main guard: they do their work at import (reported, left as they are)."""


def has_main_guard(path: Path) -> bool:
    """A top-level `if __name__ == "__main__":`."""
    for node in ast.parse(path.read_text()).body:
        test = getattr(node, "test", None)
        if (
            isinstance(node, ast.If)
            and isinstance(test, ast.Compare)
            and isinstance(test.left, ast.Name)
            and test.left.id == "__name__"
            and isinstance(test.ops[0], ast.Eq)
            and isinstance(test.comparators[0], ast.Constant)
            and test.comparators[0].value == "__main__"
        ):
            return True
    return False


def test_the_scripts_are_the_known_ones_each_guarded_or_listed():
    assert {"examples/ppo_supersuit.py", "evaluation/layouts.py", "evaluation/mixed.py", *UNGUARDED} <= set(SCRIPTS)
    for script in SCRIPTS:
        assert has_main_guard(REPOSITORY / script) != (script in UNGUARDED), (
            f"{script}: UNGUARDED must list exactly the scripts without a main guard (a new script: give it one)"
        )


@pytest.mark.parametrize("script", [s for s in SCRIPTS if s not in UNGUARDED])
def test_a_guarded_script_loads_from_its_path_without_running(script, monkeypatch, capsys):
    if script == "examples/ppo_supersuit.py":
        pytest.importorskip("supersuit")  # a test extra
    path = REPOSITORY / script
    name = f"user_script_{path.stem}"
    spec = importlib.util.spec_from_file_location(name, path)
    module = importlib.util.module_from_spec(spec)
    monkeypatch.setitem(sys.modules, name, module)  # dataclasses look their module up there
    monkeypatch.setattr(sys, "path", list(sys.path))  # a script may add the checkout to it
    monkeypatch.setattr(sys, "argv", [str(path)])
    spec.loader.exec_module(module)
    assert callable(module.main)
    assert capsys.readouterr().out == ""  # nothing ran


def test_table_prints_the_kpi_table_of_result_folders(tmp_path):
    """`python evaluation/table.py FOLDER...` (evaluation/README.md): a header, then one row per folder with
    avg (std) of each KPI from its summary.csv."""
    folders = [
        REPOSITORY / "evaluation" / "baselines" / f"{net}-{policy}"
        for net, policy in (("intersection", "track"), ("roundabout", "yield"))
    ]
    result = subprocess.run(
        [sys.executable, str(REPOSITORY / "evaluation" / "table.py"), *map(str, folders)],
        capture_output=True, text=True, cwd=tmp_path, timeout=120,
    )  # fmt: skip
    assert result.returncode == 0, result.stderr
    lines = result.stdout.splitlines()
    assert lines[0] == "| network | policy | " + " | ".join(KPIS) + " |"
    assert lines[1] == "|---|---|" + "---|" * len(KPIS)
    assert len(lines) == 4 and all(line.count("|") == len(KPIS) + 3 for line in lines[2:])
    for line, folder, start in zip(
        lines[2:], folders, ("| intersection | track | ", "| roundabout | yield | "), strict=True
    ):
        assert line.startswith(start), line
        summary = {row.split(",")[0]: row.split(",") for row in (folder / "summary.csv").read_text().splitlines()}
        header = summary["kpi"]
        sr = dict(zip(header, summary["SR"], strict=True))
        assert line.split(" | ")[2] == f"{float(sr['avg']):.2f} ({float(sr['std']):.2f})"  # SR first


def test_plot_draws_the_curve_of_a_training_log(tmp_path):
    """`python training/plot.py LOG` (its docstring): writes curve.png beside the log."""
    log = tmp_path / "run" / "train.csv"
    log.parent.mkdir()
    shutil.copy(REPOSITORY / "training" / "checkpoints" / "hrl-itd3-intersection" / "train.csv", log)
    result = subprocess.run(
        [sys.executable, str(REPOSITORY / "training" / "plot.py"), str(log)],
        capture_output=True, text=True, cwd=tmp_path, timeout=120, env={**os.environ, "MPLBACKEND": "Agg"},
    )  # fmt: skip
    assert result.returncode == 0, result.stderr
    assert result.stdout.strip() == f"wrote {tmp_path / 'run' / 'curve.png'}"
    assert (tmp_path / "run" / "curve.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_paired_script_prints_the_differences_and_refuses_a_folder_without_episodes(tmp_path, capsys):
    """evaluation/paired.py over two hand-made run folders (the arithmetic: tests/results/test_paired.py)."""
    import pandas as pd

    spec = importlib.util.spec_from_file_location("paired", REPOSITORY / "evaluation" / "paired.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    for name, sr in (("a", [90.0, 80.0, 70.0]), ("b", [80.0, 80.0, 80.0])):
        (tmp_path / name).mkdir()
        pd.DataFrame({"seed": [1, 2, 3], "SR": sr, "CR": 0.0}).to_csv(tmp_path / name / "episodes.csv", index=False)
    assert module.main([str(tmp_path / "a"), str(tmp_path / "b")]) == 0
    assert "SR    +0.00 +- 24.84  (3 seeds)" in capsys.readouterr().out
    assert module.main([str(tmp_path / "a"), str(tmp_path / "nowhere")]) == 2
