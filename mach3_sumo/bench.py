"""Benchmarks that print figures and ratios against baselines measured in the same run.

`cosim`: primitive steps/s of the co-simulation (our vehicle model, moveToXY, SUMO's step, our checks
and bookkeeping) with N AVs under the `track` policy, against bare SUMO stepping that replays exactly the
same SUMO calls (vehicle.add, vehicle.remove, N moveToXY, simulationStep) recorded from that run, with
nothing of ours around them. Target: ratio <= 2 (our part costs no more than SUMO's own step).
"""

from __future__ import annotations

import time

import numpy as np

from .config import SimConfig
from .cosim import CoSimulation
from .policy.scripted import TrackPolicy
from .sim.bridge import MOVE_KEEP_ROUTE, MOVE_MATCH_THRESHOLD, SumoBridge


class _RecordingBridge(SumoBridge):
    """A libsumo bridge that also logs the SUMO calls of every step, for the bare replay."""

    def __init__(self):
        super().__init__("libsumo")
        self.log: list[list[tuple]] = [[]]

    def add_vehicle(self, *args):
        self.log[-1].append(("add", args))
        super().add_vehicle(*args)

    def remove_vehicle(self, vehicle_id):
        self.log[-1].append(("remove", (vehicle_id,)))
        super().remove_vehicle(vehicle_id)

    def move_to_xy(self, vehicle_ids, edge_ids, lane_indices, front_xy, angle_deg):
        self.log[-1].append(("move", (list(vehicle_ids), list(edge_ids), lane_indices.tolist(),
                                      front_xy.tolist(), angle_deg.tolist())))
        super().move_to_xy(vehicle_ids, edge_ids, lane_indices, front_xy, angle_deg)

    def step(self):
        super().step()
        self.log.append([])


def _run_cosim(sim: CoSimulation, policy: TrackPolicy, seed: int, steps: int) -> tuple[float, float]:
    """Seconds spent in sim.step and in policy.act over `steps` steps after a reset; the bridge's log
    then holds the reset's insertions first, then each step's SUMO calls."""
    sim.bridge.log = [[]]
    sim.reset(seed)
    step_time = act_time = 0.0
    for _ in range(steps):
        t0 = time.perf_counter()
        steer, accel = policy.act(sim)
        t1 = time.perf_counter()
        sim.step(steer, accel)
        t2 = time.perf_counter()
        act_time += t1 - t0
        step_time += t2 - t1
    return step_time, act_time


def _replay_bare(sim: CoSimulation, log: list[list[tuple]], seed: int) -> float:
    """Seconds to replay the logged per-step SUMO calls straight through the SUMO API."""
    api = sim.bridge.api
    add, remove, move, step = api.vehicle.add, api.vehicle.remove, api.vehicle.moveToXY, api.simulationStep

    def call(kind, args):
        if kind == "move":
            for vid, edge, lane, (x, y), angle in zip(*args):
                move(vid, edge, lane, x, y, angle, MOVE_KEEP_ROUTE, MOVE_MATCH_THRESHOLD)
        elif kind == "add":
            vid, route, type_id, lane, pos, speed = args
            add(vid, route, typeID=type_id, departLane=str(lane), departPos=str(pos), departSpeed=str(speed))
        else:
            remove(args[0], 2)

    # The same start as the co-simulation's reset, untimed: reload, queue the placements, one step.
    SumoBridge.start(sim.bridge, sim.network.path, sim.route_files, seed, sim.config.step_length)
    for kind, args in log[0]:
        call(kind, args)
    step()
    t0 = time.perf_counter()
    for calls in log[1:-1]:  # the last entry holds what came after the final step
        for kind, args in calls:
            call(kind, args)
        step()
    return time.perf_counter() - t0


def bench_cosim(net: str = "roundabout", agents: int = 40, steps: int = 1000, repeats: int = 3) -> dict:
    """Print and return steps/s of the co-simulation and of the bare replay, and their ratio."""
    sim = CoSimulation(SimConfig(net=net, agents=agents, horizon=steps + 1), bridge=_RecordingBridge())
    policy = TrackPolicy()
    cosim, acts, bare = [], [], []
    try:
        for seed in range(repeats):
            step_time, act_time = _run_cosim(sim, policy, seed, steps)
            cosim.append(step_time)
            acts.append(act_time)
            bare.append(_replay_bare(sim, sim.bridge.log, seed))
    finally:
        sim.close()
    result = {
        "cosim_steps_per_s": steps / float(np.median(cosim)),
        "cosim_with_policy_steps_per_s": steps / float(np.median(np.add(cosim, acts))),
        "bare_steps_per_s": steps / float(np.median(bare)),
    }
    result["ratio"] = result["bare_steps_per_s"] / result["cosim_steps_per_s"]
    print(f"co-simulation on {net}, {agents} AVs (track policy), {steps} steps x {repeats}, median:")
    print(f"  co-simulation (model, moveToXY, SUMO step, our checks): {result['cosim_steps_per_s']:8.0f} steps/s")
    print(f"  ... plus the track policy:                             {result['cosim_with_policy_steps_per_s']:8.0f} steps/s")
    print(f"  bare libsumo replay (same add, remove, moveToXY, step): {result['bare_steps_per_s']:8.0f} steps/s")
    print(f"  ratio co-simulation time / bare time: {result['ratio']:.2f} (target <= 2)")
    return result
