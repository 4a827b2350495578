"""A non-editable install: build the wheel, install it into a fresh venv and import every module of the
package from there, outside the source tree (a wheel once shipped without `learning/`: pyproject.toml
lists the packages by hand). The bundled networks and routes must be in it, and the `mach3-sumo` command.

The wheel is built from a copy of what pyproject.toml names (the package, the folders mapped into it, the
readme), so the checkout gets no build/ or egg-info; the dependencies come from this venv's site-packages
through PYTHONPATH (offline, no pip download), the source tree never."""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
import sysconfig
import tomllib
import zipfile
from pathlib import Path

import pytest

REPOSITORY = Path(__file__).resolve().parents[1]
PACKAGE = "mach3_sumo"
IMPORT_ALL = """
import importlib, json, sys
found = {}
for name in sys.argv[1:]:
    try:
        found[name] = importlib.import_module(name).__file__
    except BaseException as error:  # report each, go on
        found[name] = f"{type(error).__name__}: {error}"
print(json.dumps(found))
"""


def source_copy(folder: Path) -> Path:
    """The files pyproject.toml builds from, copied to `folder`."""
    project = tomllib.loads((REPOSITORY / "pyproject.toml").read_text())
    setuptools = project["tool"]["setuptools"]
    folders = {PACKAGE, *setuptools.get("package-dir", {}).values()}
    ignore = shutil.ignore_patterns("__pycache__", "*.pyc", "*.egg-info", "*.nbi", "*.nbc")
    for name in sorted(folders):
        shutil.copytree(REPOSITORY / name, folder / name, ignore=ignore)
    shutil.copy(REPOSITORY / "pyproject.toml", folder)
    shutil.copy(REPOSITORY / project["project"]["readme"], folder)
    return folder


def outside_env() -> dict[str, str]:
    """An environment that finds the dependencies in this venv's site-packages and nothing of the checkout
    (PYTHONPATH entries are not site folders: this venv's editable-install hook is not run)."""
    env = {k: v for k, v in os.environ.items() if not k.startswith("PYTHON") and k != "VIRTUAL_ENV"}
    site = {sysconfig.get_paths()["purelib"], sysconfig.get_paths()["platlib"]}
    env.update(PYTHONPATH=os.pathsep.join(sorted(site)), PYTHONNOUSERSITE="1", PYTHONSAFEPATH="1")
    return env


@pytest.fixture(scope="module")
def installed(tmp_path_factory):
    """(wheel, fresh venv, its site-packages, the copied source) with the wheel installed without deps."""
    base = tmp_path_factory.mktemp("packaging")
    source = source_copy(base / "source")
    built = subprocess.run(
        [sys.executable, "-m", "pip", "wheel", "--no-deps", "--no-build-isolation", "--no-index", "-q",
         "-w", str(base / "dist"), str(source)],
        capture_output=True, text=True, cwd=base, timeout=300,
    )  # fmt: skip
    assert built.returncode == 0, built.stdout + built.stderr
    (wheel,) = (base / "dist").glob("*.whl")
    venv = base / "fresh"
    subprocess.run([sys.executable, "-m", "venv", "--without-pip", str(venv)], check=True, timeout=120)
    python = venv / "bin" / "python"
    done = subprocess.run(
        [sys.executable, "-m", "pip", "--python", str(python), "install", "--no-deps", "--no-index", "-q", str(wheel)],
        capture_output=True, text=True, cwd=base, timeout=300,
    )  # fmt: skip
    assert done.returncode == 0, done.stdout + done.stderr
    site = subprocess.run(
        [str(python), "-c", "import sysconfig; print(sysconfig.get_paths()['purelib'])"],
        capture_output=True, text=True, check=True, env=outside_env(),
    ).stdout.strip()  # fmt: skip
    return wheel, venv, Path(site), source


def modules(source: Path) -> list[str]:
    """Every module of the package in the source tree, by its dotted name."""
    names = []
    for path in sorted((source / PACKAGE).rglob("*.py")):
        parts = path.relative_to(source).with_suffix("").parts
        names.append(".".join(parts[:-1] if parts[-1] == "__init__" else parts))
    return names


def test_the_wheel_holds_every_module_and_every_bundled_network_and_route_file(installed):
    wheel, _, _, source = installed
    inside = set(zipfile.ZipFile(wheel).namelist())
    missing = [p for p in (source / PACKAGE).rglob("*.py") if str(p.relative_to(source)) not in inside]
    assert not missing, f"not in the wheel: {missing}"
    for folder in ("networks", "routes"):
        files = sorted(p.name for p in (REPOSITORY / folder).iterdir() if p.suffix in (".xml", ".netccfg"))
        assert files, folder
        assert not [f for f in files if f"{PACKAGE}/data/{folder}/{f}" not in inside], folder
    assert {"roundabout.net.xml", "intersection.net.xml"} <= {Path(n).name for n in inside if "/data/networks/" in n}
    assert {"roundabout.rou.xml", "intersection.rou.xml"} <= {Path(n).name for n in inside if "/data/routes/" in n}


def test_every_module_imports_from_the_fresh_venv_outside_the_source_tree(installed, tmp_path):
    _, venv, site, source = installed
    names = modules(source)
    assert {f"{PACKAGE}.learning", f"{PACKAGE}.learning.train", f"{PACKAGE}.sim.bridge"} <= set(names)
    result = subprocess.run(
        [str(venv / "bin" / "python"), "-c", IMPORT_ALL, *names],
        capture_output=True, text=True, cwd=tmp_path, env=outside_env(), timeout=300,
    )  # fmt: skip
    assert result.returncode == 0, result.stderr
    found = json.loads(result.stdout)
    failed = {name: where for name, where in found.items() if not str(where).startswith(str(site))}
    assert not failed, failed  # each imported, and from the installed copy
    assert Path(found[PACKAGE]) == site / PACKAGE / "__init__.py"


def test_the_installed_package_finds_its_bundled_data_and_has_its_command(installed, tmp_path):
    _, venv, site, _ = installed
    code = (
        "from mach3_sumo.sim.network import data_dir, resolve_net\n"
        "print(resolve_net('roundabout'))\n"
        "print(data_dir('routes') / 'intersection.rou.xml')\n"
    )
    result = subprocess.run(
        [str(venv / "bin" / "python"), "-c", code], capture_output=True, text=True, cwd=tmp_path, env=outside_env()
    )
    assert result.returncode == 0, result.stderr
    network, routes = (Path(line) for line in result.stdout.split())
    assert network == site / PACKAGE / "data" / "networks" / "roundabout.net.xml" and network.is_file()
    assert routes.is_file() and routes.read_bytes() == (REPOSITORY / "routes" / "intersection.rou.xml").read_bytes()
    command = subprocess.run(
        [str(venv / "bin" / "mach3-sumo"), "--help"], capture_output=True, text=True, cwd=tmp_path, env=outside_env()
    )
    assert command.returncode == 0 and "evaluate" in command.stdout, command.stderr
