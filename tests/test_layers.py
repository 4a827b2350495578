"""The package's import graph (grimp, import-linter's engine): one door to SUMO, no import cycle; short
modules, few at the top. The layers themselves are pyproject.toml's import-linter contract, checked by
`lint-imports` in `.ci/run`."""

from __future__ import annotations

from pathlib import Path

import grimp

import mach3_sumo

SUMO_APIS = ("libsumo", "traci")


def test_only_the_bridge_imports_libsumo_or_traci():
    graph = grimp.build_graph("mach3_sumo", include_external_packages=True)
    importers = set().union(*(graph.find_modules_that_directly_import(api) for api in SUMO_APIS))
    assert importers == {"mach3_sumo.sim.bridge"}


def test_no_two_packages_import_each_other():
    graph = grimp.build_graph("mach3_sumo")
    packages = sorted({module.split(".")[1] for module in graph.modules if module.count(".") >= 1})
    loops = [
        (a, b)
        for a in packages
        for b in packages
        if a < b
        and graph.find_shortest_chain(f"mach3_sumo.{a}", f"mach3_sumo.{b}", as_packages=True)
        and graph.find_shortest_chain(f"mach3_sumo.{b}", f"mach3_sumo.{a}", as_packages=True)
    ]
    assert loops == []


def test_no_module_imports_one_that_imports_it_back():
    graph = grimp.build_graph("mach3_sumo")
    cycles = {
        tuple(sorted((module, imported)))
        for module in graph.modules
        for imported in graph.find_modules_directly_imported_by(module)
        if graph.find_shortest_chain(imported, module)
    }
    assert cycles == set()


PACKAGE = Path(mach3_sumo.__file__).parent
LONGEST_MODULE = 500
"""Lines a module may have (config.py, the one table of every setting, is exempt)."""


def test_modules_are_short_and_few_lie_at_the_top():
    long = {
        str(path.relative_to(PACKAGE)): n
        for path in PACKAGE.rglob("*.py")
        if path.name != "config.py" and (n := len(path.read_text().splitlines())) > LONGEST_MODULE
    }
    assert long == {}
    assert len(list(PACKAGE.glob("*.py"))) <= 8
