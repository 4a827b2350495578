"""Shared fixtures: the bundled networks and small networks built with SUMO's own tools."""

from __future__ import annotations

import functools
import re
import shutil
import signal
import subprocess
import time
from pathlib import Path

import pytest

from mach3_sumo.sim.bridge import sumo_binary
from mach3_sumo.sim.network import Network, resolve_net


@pytest.fixture(scope="session", params=["roundabout", "intersection"])
def network(request) -> Network:
    return Network(resolve_net(request.param))


@pytest.fixture(scope="session")
def roundabout() -> Network:
    return Network(resolve_net("roundabout"))


@pytest.fixture(scope="session")
def grid_net(tmp_path_factory) -> str:
    """A user's network: a 2x2 grid with fringe arms, made by netgenerate."""
    path = tmp_path_factory.mktemp("grid") / "grid.net.xml"
    subprocess.run(
        [
            sumo_binary("netgenerate"),
            "--grid",
            "--grid.number",
            "2",
            "--grid.length",
            "120",
            "--grid.attach-length",
            "100",
            "--default.lanenumber",
            "2",
            "--no-turnarounds",
            "true",
            "-o",
            str(path),
        ],
        check=True,
        capture_output=True,
    )
    return str(path)


@pytest.fixture(scope="session")
def dead_end_net(tmp_path_factory) -> str:
    """A valid SUMO network with one edge and nowhere to go: no entry->exit route."""
    folder = tmp_path_factory.mktemp("dead")
    (folder / "n.nod.xml").write_text('<nodes><node id="a" x="0" y="0"/><node id="b" x="100" y="0"/></nodes>')
    (folder / "n.edg.xml").write_text('<edges><edge id="ab" from="a" to="b" numLanes="1"/></edges>')
    path = folder / "dead.net.xml"
    subprocess.run(
        [sumo_binary("netconvert"), "-n", "n.nod.xml", "-e", "n.edg.xml", "-o", path.name],
        cwd=folder,
        check=True,
        capture_output=True,
    )
    return str(path)


def _sigint_as_in_a_terminal() -> None:
    signal.signal(signal.SIGINT, signal.SIG_DFL)


@pytest.fixture
def default_sigint():
    """A `preexec_fn` that gives a child process Ctrl-C as in a terminal: a test runner started in the
    background ignores SIGINT, and its children would inherit that."""
    return _sigint_as_in_a_terminal


@pytest.fixture(scope="session")
def priority_net(tmp_path_factory) -> str:
    """A priority cross: one lane per direction, north-south the major road, east-west the minor one."""
    folder = tmp_path_factory.mktemp("priority")
    arms = {"N": (0, 150), "S": (0, -150), "E": (150, 0), "W": (-150, 0)}
    nodes = "".join(f'<node id="{k}" x="{x}" y="{y}"/>' for k, (x, y) in arms.items())
    (folder / "p.nod.xml").write_text(f'<nodes><node id="C" x="0" y="0" type="priority"/>{nodes}</nodes>')
    edges = "".join(
        f'<edge id="{k}_in" from="{k}" to="C" numLanes="1" priority="{3 if k in "NS" else 1}"/>'
        f'<edge id="{k}_out" from="C" to="{k}" numLanes="1" priority="{3 if k in "NS" else 1}"/>'
        for k in arms
    )
    (folder / "p.edg.xml").write_text(f"<edges>{edges}</edges>")
    path = folder / "priority.net.xml"
    subprocess.run(
        [
            sumo_binary("netconvert"),
            "-n",
            "p.nod.xml",
            "-e",
            "p.edg.xml",
            "--no-turnarounds",
            "true",
            "--offset.disable-normalization",
            "true",
            "-o",
            path.name,
        ],
        cwd=folder,
        check=True,
        capture_output=True,
    )
    return str(path)


CROSS_NODES = """<nodes>
  <node id="C" x="0" y="0" type="traffic_light"/>
  <node id="N" x="0" y="150"/><node id="S" x="0" y="-150"/><node id="E" x="150" y="0"/><node id="W" x="-150" y="0"/>
</nodes>"""


@pytest.fixture(scope="session")
def signalised(tmp_path_factory) -> str:
    """A four-arm cross, one lane each way, netconvert's static light program (42 s green, 3 s yellow)."""
    folder = tmp_path_factory.mktemp("tls")
    (folder / "n.nod.xml").write_text(CROSS_NODES)
    edges = "".join(
        f'<edge id="{a}_in" from="{a}" to="C" numLanes="1" speed="13.89"/>'
        f'<edge id="{a}_out" from="C" to="{a}" numLanes="1" speed="13.89"/>'
        for a in "NSEW"
    )
    (folder / "n.edg.xml").write_text(f"<edges>{edges}</edges>")
    out = folder / "tls.net.xml"
    subprocess.run(
        [sumo_binary("netconvert"), "-n", str(folder / "n.nod.xml"), "-e", str(folder / "n.edg.xml"),
         "--no-turnarounds", "true", "--offset.disable-normalization", "true", "-o", str(out)],
        check=True, capture_output=True,
    )  # fmt: skip
    return str(out)


DEMAND = """<routes>
  <vType id="car" vClass="passenger"/>
  <vType id="av" vClass="passenger"/>
  <vType id="bus" vClass="bus" length="12"/>
  <vType id="truck" vClass="truck" length="8"/>
  <route id="we" edges="W_in E_out"/>
  <flow id="cars_we" type="car" route="we" begin="0" end="100" vehsPerHour="400"/>
  <flow id="avs_ns" type="av" begin="0" end="100" vehsPerHour="300" from="N_in" to="S_out"/>
  <flow id="avs_ew" type="av" begin="0" end="100" vehsPerHour="200" from="E_in" to="W_out"/>
  <flow id="cars_sn" type="car" begin="0" end="100" vehsPerHour="300" from="S_in" to="N_out"/>
  <flow id="bus_sw" type="bus" begin="0" end="100" vehsPerHour="60" from="S_in" to="W_out"/>
  <flow id="truck_ne" type="truck" begin="0" end="100" vehsPerHour="60" from="N_in" to="E_out"/>
</routes>"""
"""A day at the cross: SUMO's cars, buses and trucks, and a vType `av` on two approaches."""


@pytest.fixture
def user_scenario(signalised):
    """make(folder, step_length): a user's scenario folder on the signalised cross: network, route file
    (DEMAND) and `scenario.sumocfg` with SUMO's step `step_length` [s]; returns the .sumocfg."""
    return functools.partial(_scenario, net=signalised)


def _scenario(folder: Path, step_length: float, net: str) -> Path:
    folder.mkdir(parents=True, exist_ok=True)
    shutil.copy(net, folder / "cross.net.xml")
    (folder / "demand.rou.xml").write_text(DEMAND)
    cfg = folder / "scenario.sumocfg"
    cfg.write_text(
        '<configuration><input><net-file value="cross.net.xml"/><route-files value="demand.rou.xml"/></input>'
        f'<time><begin value="0"/><end value="250"/><step-length value="{step_length}"/></time></configuration>'
    )
    return cfg


def sumo_sees_speeds(sim, slots) -> int:
    """Assert that SUMO's speed and acceleration of each AV of `slots` are ours (moved AVs tell SUMO with
    setPreviousSpeed after each SUMO step); return how many were checked."""
    import numpy as np

    for k in np.asarray(slots).tolist():
        vid = str(sim.vehicle_id[k])
        assert sim.bridge.api.vehicle.getSpeed(vid) == pytest.approx(sim.speed[k], abs=1e-9)
        assert sim.bridge.api.vehicle.getAcceleration(vid) == pytest.approx(sim.accel[k], abs=1e-9)
    return len(slots)


TINY_TRAINING = """
[sim]
net = "intersection"
agents = 4
horizon = 80
[learner]
hidden = 32
gat_heads = 2
warmup_intervals = 20
batch_intervals = 2
actor_pairs = 8
buffer_intervals = 500
"""
"""A training run of a few seconds: 4 AVs, 80-step episodes, tiny networks (tests of `train`)."""


def workers_of(pid: int) -> list[int]:
    """Live child processes of `pid` that multiprocessing spawned (worker processes)."""
    found = []
    for stat in Path("/proc").glob("[0-9]*/stat"):
        try:
            fields = stat.read_text().rsplit(")", 1)[1].split()
            cmdline = (stat.parent / "cmdline").read_bytes()
        except OSError:
            continue
        if int(fields[1]) == pid and b"spawn_main" in cmdline and fields[0] != "Z":
            found.append(int(stat.parent.name))
    return found


def alive(pid: int) -> bool:
    """The process runs (a zombie waiting to be reaped has ended)."""
    try:
        state = (Path("/proc") / str(pid) / "stat").read_text().rsplit(")", 1)[1].split()[0]
    except OSError:
        return False
    return state != "Z"


def seconds_until_gone(pids: list[int], since: float, give_up: float = 120.0) -> float:
    """Seconds from `since` (a `time.monotonic()`) until none of `pids` runs any more; at most `give_up`."""
    while any(alive(pid) for pid in pids) and time.monotonic() - since < give_up:
        time.sleep(0.02)
    return time.monotonic() - since


ORPHAN_LIFETIME = 2.0
"""Seconds a worker process may outlive a parent killed outright (SIGKILL): the README's promise is within
a second (it looks every PARENT_POLL), this allows one more for a loaded machine. A worker that imported
torch or numba before it looked lived 3-9 s."""


def lone_av_up_its_approach(beyond: float = 60.0):
    """A `Mach3ArrayEnv` with one AV on the intersection (horizon 400), reset with the first seed whose AV
    starts more than `beyond` m up its path, and its first decision; the caller closes it."""
    from mach3_sumo.config import Config, SimConfig
    from mach3_sumo.env.arrays import Mach3ArrayEnv

    env = Mach3ArrayEnv(Config(sim=SimConfig(net="intersection", agents=1, horizon=400)))
    for seed in range(40):
        decision = env.reset(seed)
        if env.sim.s[0] > beyond:
            break
    return env, decision


_PAGE_PROBE = """<!doctype html><html><body><iframe id="page" src="{src}" width="1280" height="1000"></iframe>
<script>
document.getElementById("page").addEventListener("load", () => {{
  const doc = document.getElementById("page").contentDocument;
  const images = [...doc.images];
  document.body.dataset.images = images.filter(i => i.complete && i.naturalWidth > 0).length + "/" + images.length;
  document.body.dataset.tables = doc.querySelectorAll("table").length;
}});
</script></body></html>
"""


def open_in_chromium(page: Path, screenshot: Path) -> dict[str, str]:
    """Load the HTML file `page` in Debian's Chromium, headless (scripts/setup.sh installs it): what loaded,
    {"images": "LOADED/ALL", "tables": "N"}, read from a probe page that frames it; and a screenshot of
    `page` itself into `screenshot`."""
    chromium = shutil.which("chromium")
    assert chromium, "no chromium on PATH: scripts/setup.sh installs Debian's chromium package"
    flags = [chromium, "--headless", "--no-sandbox", "--disable-gpu", "--allow-file-access-from-files"]
    probe = page.parent / f".probe-{page.name}"
    probe.write_text(_PAGE_PROBE.format(src=page.name))
    try:
        dom = subprocess.run(
            [*flags, "--virtual-time-budget=10000", "--dump-dom", probe.resolve().as_uri()],
            capture_output=True, text=True, timeout=120, check=True,
        ).stdout  # fmt: skip
    finally:
        probe.unlink()
    subprocess.run(
        [*flags, f"--screenshot={screenshot}", "--window-size=1280,2400", page.resolve().as_uri()],
        capture_output=True, timeout=120, check=True,
    )  # fmt: skip
    return dict(re.findall(r'data-(images|tables)="([^"]*)"', dom))
