"""`bench --part attach`: one user scenario driven embedded through libsumo and attached over TraCI."""

from __future__ import annotations

import re
import time
from pathlib import Path

from ..config import Config, SimConfig
from ..sim.bridge import SumoBridge


def _bench_scenario(folder: Path, net: str) -> Path:
    """A user's scenario on a bundled network for `bench --part attach`: flows on every route (the routes
    of `routes/NET.rou.xml`), a third of them of vType `av`, 0.1 s steps, 120 s."""
    from ..sim.network import data_dir, resolve_net

    routes = (data_dir("routes") / f"{net}.rou.xml").read_text()
    flows = "".join(
        f'<flow id="f{k}" type="{"av" if k % 3 == 0 else "car"}" route="{route}" begin="0" end="100" '
        'vehsPerHour="120"/>'
        for k, route in enumerate(sorted(set(re.findall(r'route id="([^"]+)"', routes))))
    )
    body = routes[routes.index("<routes>") + len("<routes>") : routes.index("</routes>")]
    (folder / "demand.rou.xml").write_text(f'<routes><vType id="car" vClass="passenger"/>{body}{flows}</routes>')
    cfg = folder / "scenario.sumocfg"
    cfg.write_text(
        f'<configuration><input><net-file value="{resolve_net(net)}"/><route-files value="demand.rou.xml"/>'
        '</input><time><begin value="0"/><end value="120"/><step-length value="0.1"/></time></configuration>'
    )
    return cfg


def bench_attach(net: str = "intersection", steps: int = 1000) -> dict:
    """The same user scenario (`_bench_scenario`) driven by `yield` for `steps` SUMO steps of 0.1 s: embedded
    through libsumo (`evaluate --sumocfg`) against attached over TraCI to a `sumo --remote-port` process as
    its only client (`attach`); SUMO steps/s and the ratio. Same seed, same AVs, same calls to SUMO."""
    import socket
    import subprocess
    import tempfile

    from ..env.arrays import Mach3ArrayEnv
    from ..episodes import hll_step
    from ..policy.scripted import YieldHLL
    from ..runs.attach import Attachment
    from ..sim.tools import sumo_binary

    with tempfile.TemporaryDirectory(prefix="mach3-sumo-bench-") as folder:
        cfg = _bench_scenario(Path(folder), net)
        sim = SimConfig(net=net, sumocfg=str(cfg), av_type="av", av_max_steps=10**6, max_episode_steps=steps)
        config = Config(sim=sim)
        hll = YieldHLL()
        env = Mach3ArrayEnv(config)
        try:
            t0 = time.perf_counter()
            decision = env.reset(0)
            while not decision.done:
                _, decision = hll_step(env, hll, decision)
            embedded = time.perf_counter() - t0
            avs = env.sim.chosen_count
        finally:
            env.close()
        with socket.socket() as s:
            s.bind(("127.0.0.1", 0))
            port = s.getsockname()[1]
        sumo = subprocess.Popen(
            [sumo_binary("sumo"), "-c", str(cfg), "--remote-port", str(port), "--seed", "0"],
            stdout=subprocess.DEVNULL,
            stderr=subprocess.DEVNULL,
        )
        bridge = SumoBridge("traci")
        try:
            bridge.attach(port)
            t0 = time.perf_counter()
            attachment = Attachment(config, hll, bridge, 0)
            while not attachment.done:
                attachment.step()
            attached = time.perf_counter() - t0
        finally:
            bridge.close()
            sumo.kill()
    print(
        f"attach on {net}: a user scenario (flows on every route, a third of vType av; {avs} AVs taken over), "
        f"yield, {steps} SUMO steps of 0.1 s, seed 0; wall time from the start of the run"
    )
    print(f"  embedded (libsumo, evaluate --sumocfg):  {steps / embedded:7.1f} steps/s")
    print(f"  attached (TraCI socket, attach):         {steps / attached:7.1f} steps/s")
    print(f"  attached / embedded time: {attached / embedded:.2f}x")
    return {"embedded_steps_per_s": steps / embedded, "attached_steps_per_s": steps / attached}
