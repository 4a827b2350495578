"""A user's own SUMO scenario (`.sumocfg`): its network, route files, step length and the routes its
vehicles may drive, read without running SUMO.

The routes are what a taken-over vehicle's reference path can be: every `<route edges=...>` in the route
files (top level, inside vehicles, flows and route distributions), and for trips and flows given by
`from` / `to` (and `via`) the shortest path SUMO would take in an empty network. A vehicle whose SUMO
route is none of them (rerouted on the way) is left to SUMO.
"""

from __future__ import annotations

import math
import xml.etree.ElementTree as ElementTree
from dataclasses import dataclass
from pathlib import Path

import sumolib

from ..config import ConfigError

SUMO_DEFAULT_STEP = 1.0
"""SUMO's step length when a configuration gives none [s]."""
SUMO_DEFAULT_TYPES = ("DEFAULT_VEHTYPE", "DEFAULT_PEDTYPE", "DEFAULT_BIKETYPE", "DEFAULT_TAXITYPE")
"""The vTypes SUMO defines without being told (a vehicle that names no type is DEFAULT_VEHTYPE)."""


@dataclass(frozen=True)
class Scenario:
    """What a `.sumocfg` names."""

    path: Path
    net_file: Path
    route_files: tuple[Path, ...]
    step_length: float
    """SUMO's step [s]."""
    end: float | None
    """The configuration's end time [s], None when it runs until the demand is done."""
    routes: tuple[tuple[str, ...], ...]
    """Edge-id sequences the vehicles of the route files drive (shortest paths for trips and flows)."""
    vtypes: tuple[str, ...] = ()
    """The vType ids its route and additional files define, and SUMO's own default types."""


def _option(root: ElementTree.Element, name: str) -> str | None:
    for element in root.iter(name):
        if "value" in element.attrib:
            return element.attrib["value"]
    return None


def read_scenario(path: str | Path) -> Scenario:
    """Read a `.sumocfg`; ConfigError (one line, naming the file) when it is not one or names files that
    are not there."""
    path = Path(path)
    try:
        root = ElementTree.parse(path).getroot()
    except FileNotFoundError:
        raise ConfigError(f"--sumocfg {path}: no such file") from None
    except ElementTree.ParseError as error:
        raise ConfigError(f"--sumocfg {path}: not a SUMO configuration ({error})") from None
    if root.tag != "configuration":
        raise ConfigError(f"--sumocfg {path}: not a SUMO configuration (root element <{root.tag}>)")
    net = _option(root, "net-file")
    if not net:
        raise ConfigError(f"--sumocfg {path}: names no net-file")
    base = path.parent
    net_file = base / net
    route_files = tuple(base / f.strip() for f in (_option(root, "route-files") or "").split(",") if f.strip())
    for file in (net_file, *route_files):
        if not file.is_file():
            raise ConfigError(f"--sumocfg {path}: {file} does not exist")
    try:
        step_length = float(_option(root, "step-length") or SUMO_DEFAULT_STEP)
        end = _option(root, "end")
        end_time = float(end) if end is not None and float(end) >= 0 else None
    except ValueError as error:
        raise ConfigError(f"--sumocfg {path}: {error}") from None
    if not (math.isfinite(step_length) and step_length > 0):
        raise ConfigError(f"--sumocfg {path}: step-length must be > 0 s, not {step_length}")
    additional = tuple(base / f.strip() for f in (_option(root, "additional-files") or "").split(",") if f.strip())
    routes = _routes(net_file, route_files, path)
    return Scenario(path, net_file, route_files, step_length, end_time, routes, _vtypes((*route_files, *additional)))


def _vtypes(files: tuple[Path, ...]) -> tuple[str, ...]:
    """The vType ids defined in `files` (those that cannot be read are SUMO's to refuse), and SUMO's own."""
    ids = list(SUMO_DEFAULT_TYPES)
    for file in files:
        try:
            ids += [e.get("id") for e in ElementTree.parse(file).getroot().iter("vType") if e.get("id")]
        except (OSError, ElementTree.ParseError):
            continue
    return tuple(dict.fromkeys(ids))


def _routes(net_file: Path, route_files: tuple[Path, ...], where: Path) -> tuple[tuple[str, ...], ...]:
    """The edge sequences of every route, trip and flow in the route files, in order of appearance."""
    routes: list[tuple[str, ...]] = []
    trips: list[list[str]] = []
    for file in route_files:
        try:
            root = ElementTree.parse(file).getroot()
        except ElementTree.ParseError as error:
            raise ConfigError(f"--sumocfg {where}: {file} is not a route file ({error})") from None
        for element in root.iter():
            if element.tag == "route" and element.get("edges"):
                routes.append(tuple(element.get("edges").split()))
            elif element.tag in ("trip", "flow") and element.get("from") and element.get("to"):
                trips.append([element.get("from"), *(element.get("via") or "").split(), element.get("to")])
    if trips:
        net = sumolib.net.readNet(str(net_file))
        for stops in trips:
            edges: list[str] = []
            for a, b in zip(stops, stops[1:], strict=False):
                if not (net.hasEdge(a) and net.hasEdge(b)):
                    raise ConfigError(f"--sumocfg {where}: a trip names an edge the network lacks ({a} or {b})")
                path, _cost = net.getShortestPath(net.getEdge(a), net.getEdge(b), vClass="passenger")
                if not path:
                    break
                ids = [e.getID() for e in path]
                edges += ids[1:] if edges else ids
            else:
                routes.append(tuple(edges))
    return tuple(dict.fromkeys(routes))


def substeps(step_length: float, ours: float) -> int:
    """Our steps per SUMO step; ConfigError (one line) unless SUMO's step is a whole multiple of ours."""
    ratio = step_length / ours
    if round(ratio) < 1 or abs(ratio - round(ratio)) > 1e-6:
        raise ConfigError(
            f"SUMO's step length {step_length:g} s is not a whole multiple of the controller's {ours:g} s "
            "(use --step-length 0.1, 0.2, ..., 1.0 in the scenario)"
        )
    return int(round(ratio))
