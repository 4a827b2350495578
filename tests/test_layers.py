"""The package's import graph (grimp, import-linter's engine): one door to SUMO, no import cycle. The layers
themselves are pyproject.toml's import-linter contract, checked by `lint-imports` in `.ci/run`."""

from __future__ import annotations

import grimp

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
