"""The bridge's error paths, on a real SUMO: each is one BridgeError line naming what was refused.

Starting on a network or scenario SUMO refuses (libsumo and traci), a second libsumo simulation in one
process, a command SUMO refuses mid-run (naming the command, the vehicle and the step, the simulation going
on), SUMO going away under a traci bridge, a refused reload, attaching where no SUMO listens, and the
settings refused before SUMO is asked."""

from __future__ import annotations

import os
import signal
import socket
import subprocess
import sys
import textwrap
import threading
from pathlib import Path

import numpy as np
import pytest

from mach3_sumo.sim.bridge import BridgeError, SumoBridge
from mach3_sumo.sim.network import data_dir, resolve_net
from mach3_sumo.sim.tools import sumo_binary

NET = resolve_net("intersection")
ROUTES = data_dir("routes") / "intersection.rou.xml"
"""The bundled intersection and its AV demand: vType `av`, routes `r_<entry>_<exit>` and no flows."""


def refusal(call, *args, **kwargs) -> str:
    """The one-line message of the BridgeError that `call(*args, **kwargs)` raises."""
    with pytest.raises(BridgeError) as error:
        call(*args, **kwargs)
    message = str(error.value)
    assert message and "\n" not in message, message
    return message


def broken_networks(folder: Path) -> dict[str, Path]:
    (folder / "text.net.xml").write_text("not a network\n")
    (folder / "nodeless.net.xml").write_text('<net version="1.20"><edge id="x"/></net>')
    return {
        "missing": folder / "missing.net.xml",
        "not xml": folder / "text.net.xml",
        "edge without nodes": folder / "nodeless.net.xml",
    }


def test_settings_refused_before_sumo_is_asked(monkeypatch):
    assert refusal(SumoBridge, "socket") == "unknown backend 'socket' (use libsumo or traci)"
    monkeypatch.delenv("DISPLAY", raising=False)
    monkeypatch.delenv("WAYLAND_DISPLAY", raising=False)
    assert refusal(SumoBridge, gui=True) == "--gui needs a display, and DISPLAY is not set"
    message = refusal(sumo_binary, "sumo-no-such-tool")
    assert message.startswith("sumo-no-such-tool: not found in ") and message.endswith("bin")
    assert refusal(SumoBridge("libsumo").attach, 8813) == "attach: needs the traci backend (libsumo runs its own SUMO)"


@pytest.mark.parametrize("case", ["missing", "not xml", "edge without nodes"])
def test_libsumo_refusing_a_network_is_one_line_and_the_process_can_start_sumo_after(tmp_path, capfd, case):
    path = broken_networks(tmp_path)[case]
    bridge = SumoBridge("libsumo")
    assert refusal(bridge.start, path, [ROUTES], seed=1).startswith(f"SUMO refused to start on {path}: ")
    assert "Error: " in capfd.readouterr().err  # SUMO's own reason, on its stderr
    bridge.close()  # nothing to close: safe
    with SumoBridge("libsumo") as good:
        good.start(NET, [ROUTES], seed=1)
        good.step()
        assert good.time == pytest.approx(0.1)


def test_traci_refusing_a_network_is_one_line(tmp_path):
    path = broken_networks(tmp_path)["edge without nodes"]
    bridge = SumoBridge("traci")
    assert refusal(bridge.start, path, [ROUTES], seed=1).startswith(f"SUMO refused to start on {path}: ")
    bridge.close()


def test_a_scenario_sumo_refuses_is_one_line(tmp_path):
    cfg = tmp_path / "scenario.sumocfg"
    cfg.write_text('<configuration><input><net-file value="gone.net.xml"/></input></configuration>')
    bridge = SumoBridge("libsumo")
    assert refusal(bridge.start_scenario, cfg, seed=None).startswith(f"SUMO refused to start on {cfg}: ")
    missing = tmp_path / "none.sumocfg"
    assert refusal(bridge.start_scenario, missing, seed=3) == (
        f"SUMO refused to start on {missing}: Could not access configuration '{missing}'."
    )


def test_libsumo_runs_one_simulation_per_process():
    with SumoBridge("libsumo") as first:
        first.start(NET, [ROUTES], seed=1)
        second = SumoBridge("libsumo")
        assert refusal(second.start, NET, [ROUTES], seed=2) == (
            "libsumo runs one simulation per process and one is running here: "
            "close it, use backend='traci', or use another process"
        )
        first.step()  # the running one is untouched
        assert first.time == pytest.approx(0.1)
    with second:
        second.start(NET, [ROUTES], seed=2)  # free once the first is closed
        second.step()


@pytest.mark.parametrize("backend", ["libsumo", "traci"])
def test_commands_sumo_refuses_mid_run_name_the_command_the_vehicle_and_the_step(backend):
    """Three steps of 0.1 s: the refusals come at step 3 (0.3 s), and the simulation goes on after them.
    traci raises its own TraCIException, not the one libsumo puts under `traci.exceptions`."""
    with SumoBridge(backend) as bridge:
        bridge.start(NET, [ROUTES], seed=1)
        bridge.add_vehicle("car", "r_W_in_E_out", "av", 0, "base", "0")
        for _ in range(3):
            bridge.step()
        assert "car" in bridge.vehicle_ids()
        at = "at step 3 (0.3 s): "
        one = np.zeros(1)
        refused = {
            f"to add vehicle car {at}": lambda: bridge.add_vehicle("car", "r_W_in_E_out", "av", 0, "base", "0"),
            f"to add vehicle bus {at}Invalid route 'r_nowhere'": lambda: bridge.add_vehicle(
                "bus", "r_nowhere", "av", 0, "base", "0"
            ),
            f"to add vehicle van {at}": lambda: bridge.add_vehicle("van", "r_W_in_E_out", "no_type", 0, "base", "0"),
            f"to remove vehicle ghost {at}Vehicle 'ghost' is not known": lambda: bridge.remove_vehicle("ghost"),
            f"to move vehicle ghost {at}Vehicle 'ghost' is not known": lambda: bridge.move_to_xy(
                ["ghost"], ["W_in"], np.zeros(1, int), np.zeros((1, 2)), one, one, one
            ),
            f"to report vehicle ghost {at}": lambda: bridge.subscribe_pose("ghost"),
            f"to hand over vehicle ghost {at}": lambda: bridge.take_over("ghost"),
            f"to release vehicle ghost {at}": lambda: bridge.release("ghost", 3.0),
            f"to limit vehicle ghost {at}": lambda: bridge.limit_speed("ghost", 3.0),
            f"to report traffic lights {at}Traffic light 'tlsX' is not known": lambda: bridge.signal_states(
                [("tlsX", 0)]
            ),
            f"to report traffic lights {at}Vehicle 'ghost'": lambda: bridge.next_signals(["car", "ghost"]),
            f"to report the links ahead {at}Vehicle 'ghost'": lambda: bridge.approaches(["car", "ghost"]),
        }
        for start, call in refused.items():
            assert refusal(call).startswith(f"SUMO refused {start}"), start
        assert bridge.pose("car")[3] >= 0.0 and len(bridge.vehicle_ids()) == 1
        bridge.step()  # SUMO goes on
        assert bridge.time == pytest.approx(0.4)


def test_telling_sumo_the_speed_of_a_vehicle_that_left_names_it_and_the_step():
    with SumoBridge("libsumo") as bridge:
        bridge.start(NET, [ROUTES], seed=1)
        bridge.add_vehicle("car", "r_W_in_E_out", "av", 0, "base", "0")
        bridge.step()
        x, y, angle, _ = bridge.pose("car")
        bridge.move_to_xy(["car"], ["W_in"], np.zeros(1, int), np.array([[x, y]]), np.array([angle]), *np.ones((2, 1)))
        bridge.remove_vehicle("car")  # gone before the step after which SUMO is told its speed
        assert refusal(bridge.step).startswith("SUMO refused the speed of car at step 2 (0.2 s): Vehicle 'car'")


def test_sumo_going_away_under_a_traci_bridge_is_one_line_and_close_is_quiet():
    bridge = SumoBridge("traci")
    bridge.start(NET, [ROUTES], seed=1)
    try:
        bridge.step()
        process = bridge.api._process  # the `sumo` that traci started for this bridge
        os.kill(process.pid, signal.SIGKILL)
        process.wait(timeout=10)
        message = refusal(bridge.step)
        assert message.startswith("SUMO refused the simulation step at a step after SUMO went away: ")
        assert refusal(bridge.add_vehicle, "car", "r_W_in_E_out", "av", 0, "base", "0").startswith(
            "SUMO refused to add vehicle car at a step after SUMO went away: "
        )
    finally:
        bridge.close()
        bridge.close()


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def test_attaching_where_no_sumo_listens_is_one_line_naming_the_port():
    """traci tries six times a second apart (numRetries 5): about 5 s."""
    port = _free_port()
    bridge = SumoBridge("traci")
    assert (
        refusal(bridge.attach, port)
        == f"--port {port}: no SUMO to attach to at 127.0.0.1:{port} (Could not connect in 6 tries)"
    )


def attach_to_a_peer(answer: bytes | None, bridge: SumoBridge | None = None) -> tuple[int, str]:
    """(port, message) of attaching `bridge` (a fresh traci one by default) to a peer that reads the
    handshake and then sends `answer` (None: hangs up)."""
    with socket.socket() as server:
        server.bind(("127.0.0.1", 0))
        server.listen(1)
        port = server.getsockname()[1]

        def serve():
            connection, _ = server.accept()
            connection.recv(64)
            if answer is not None:
                connection.sendall(answer)
                connection.recv(64)  # until the client gives up
            connection.close()

        thread = threading.Thread(target=serve, daemon=True)
        thread.start()
        message = refusal((bridge or SumoBridge("traci")).attach, port)
        thread.join(timeout=10)
    return port, message


@pytest.mark.parametrize(
    "answer, expected",
    [
        (None, "no SUMO to attach to at 127.0.0.1:{port} ("),  # it hangs up
        (b"\x00\x00\x00\x08garbage!", "127.0.0.1:{port} answers, but not as SUMO does ("),  # traci: struct.error
        (b"\x00\x00\x00\x05\x01", "127.0.0.1:{port} answers, but not as SUMO does ("),
    ],
    ids=["hangs up", "other bytes", "a short message"],
)
def test_attaching_to_a_port_that_is_not_sumo_is_one_line(answer, expected):
    port, message = attach_to_a_peer(answer)
    assert message.startswith(f"--port {port}: " + expected.format(port=port)), message


def test_attaching_again_after_a_peer_that_is_not_sumo_is_the_same_line():
    """traci keeps a connection registered when the handshake fails; trying again must not meet it
    ("Connection ... is already active", once a traceback)."""
    bridge = SumoBridge("traci")
    for _ in range(3):
        port, message = attach_to_a_peer(b"\x00\x00\x00\x08garbage!", bridge)
        assert message.startswith(f"--port {port}: 127.0.0.1:{port} answers, but not as SUMO does ("), message


def run_alone(script: str, cwd: Path) -> subprocess.CompletedProcess:
    """A script in a process of its own (libsumo's one simulation per process stays out of this one), in `cwd`
    (libsumo writes the refused configuration there, as `_0.00`)."""
    preamble = f"""
        from mach3_sumo.sim.bridge import BridgeError, SumoBridge
        NET, ROUTES = {str(NET)!r}, {str(ROUTES)!r}
        bridge = SumoBridge("libsumo")
        bridge.start(NET, [ROUTES], seed=1)
        bridge.step()
        try:  # a reload SUMO refuses: an output it cannot write
            bridge.start(NET, [ROUTES], seed=2, extra_options=["--tripinfo-output", "/no/such/folder/t.xml"])
        except BridgeError as error:
            assert "Could not build output file '/no/such/folder/t.xml'" in str(error), error
            print("refused:", error)
        else:
            raise SystemExit("the reload was not refused")
    """
    code = textwrap.dedent(preamble) + textwrap.dedent(script)
    return subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120, cwd=cwd)


def test_after_a_refused_reload_the_process_can_start_sumo_again(tmp_path):
    """A reload SUMO refuses leaves no simulation; once the bridge is closed another one starts."""
    result = run_alone(
        """
        bridge.close()
        again = SumoBridge("libsumo")
        again.start(NET, [ROUTES], seed=3)
        again.step()
        print("started again at", again.time)
        again.close()
        """,
        tmp_path,
    )
    assert result.returncode == 0 and "started again at 0.1" in result.stdout, result.stdout + result.stderr


def test_a_command_after_a_refused_reload_is_a_bridge_error(tmp_path):
    """The bridge's next command is refused in one line, whatever it is: SUMO is not to be asked (libsumo,
    half-loaded, crashes the process)."""
    result = run_alone(
        """
        try:
            bridge.step()
        except BridgeError as error:
            print("step refused in one line:", "\\n" not in str(error) and bool(str(error)))
        bridge.close()
        """,
        tmp_path,
    )
    assert result.returncode == 0, f"exit {result.returncode}: " + result.stdout + result.stderr
    assert "step refused in one line: True" in result.stdout, result.stdout + result.stderr
