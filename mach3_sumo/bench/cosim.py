"""`bench --part cosim`: primitive steps/s of the co-simulation (our vehicle model, moveToXY, SUMO's step,
our checks and bookkeeping) with N AVs under the `track` policy, against bare SUMO stepping that replays exactly
the same SUMO calls (vehicle.add, vehicle.remove, N moveToXY and setPreviousSpeed, simulationStep, the reads)
recorded from that run, with nothing of ours around them; the rules' reads (lights, right of way, the lanes
past a junction) go through the bridge's methods, whose SUMO calls they are. Target: ratio <= 1.4."""

from __future__ import annotations

import time

import numpy as np

from ..config import SimConfig
from ..policy.scripted import TrackPolicy
from ..sim.bridge import MOVE_KEEP_ROUTE, MOVE_MATCH_THRESHOLD, POSE_VARS, SumoBridge
from ..sim.cosim import CoSimulation

RULE_READS = ("next_signals", "signal_states", "approaches", "lane_vehicles")
"""The bridge's reads for the lights, the right of way and the lanes past a junction (`RecordingBridge`)."""


class RecordingBridge(SumoBridge):
    """A libsumo bridge that can log the SUMO calls of every step (writes and reads), for the bare replay.
    Logging is switched on for an untimed recording run and off for the timed run."""

    def __init__(self):
        super().__init__("libsumo")
        self.recording = False
        self.log: list[list[tuple]] = [[]]

    def add_vehicle(self, *args):
        if self.recording:
            self.log[-1].append(("add", args))
        super().add_vehicle(*args)

    def remove_vehicle(self, vehicle_id):
        if self.recording:
            self.log[-1].append(("remove", (vehicle_id, vehicle_id in self._subscribed)))
        super().remove_vehicle(vehicle_id)

    def move_to_xy(self, vehicle_ids, edge_ids, lane_indices, front_xy, angle_deg, speed, accel):
        if self.recording:
            arrays = (lane_indices, front_xy, angle_deg, speed, accel)
            self.log[-1].append(("move", (list(vehicle_ids), list(edge_ids), *(a.tolist() for a in arrays))))
        super().move_to_xy(vehicle_ids, edge_ids, lane_indices, front_xy, angle_deg, speed, accel)

    def subscribe_pose(self, vehicle_id, trip=False):
        if self.recording:
            self.log[-1].append(("subscribe", (vehicle_id,)))
        return super().subscribe_pose(vehicle_id, trip)

    def pose(self, vehicle_id):
        if self.recording:
            self.log[-1].append(("pose", (vehicle_id,)))
        return super().pose(vehicle_id)

    def poses(self):
        if self.recording:
            self.log[-1].append(("poses", ()))
        return super().poses()

    def next_signals(self, vehicle_ids):
        return self._read("next_signals", list(vehicle_ids))

    def signal_states(self, links):
        return self._read("signal_states", list(links))

    def approaches(self, vehicle_ids):
        return self._read("approaches", list(vehicle_ids))

    def lane_vehicles(self, lanes):
        return self._read("lane_vehicles", list(lanes))

    def _read(self, method: str, argument: list):
        """One of the rules' reads (lights, right of way, the lanes past a junction), logged by its name."""
        if self.recording:
            self.log[-1].append((method, (argument,)))
        return getattr(SumoBridge, method)(self, argument)

    def collisions(self):
        if self.recording:
            self.log[-1].append(("collisions", ()))
        return super().collisions()

    def step(self):
        super().step()
        if self.recording:
            self.log.append([])


def _run_cosim(sim: CoSimulation, policy: TrackPolicy, seed: int, steps: int, record: bool) -> tuple[float, float]:
    """Seconds spent in sim.step and in policy.act over `steps` steps after a reset. With `record`, the
    bridge's log then holds the reset's calls first, then each step's SUMO calls (writes and reads)."""
    sim.bridge.recording = record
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
    sim.bridge.recording = False
    return step_time, act_time


def replay_bare(sim: CoSimulation, log: list[list[tuple]], seed: int) -> float:
    """Seconds to replay the logged per-step SUMO calls, the reads included, straight through the SUMO API
    (with SUMO's own step and its departed / arrived lists)."""
    api = sim.bridge.api
    vehicle, simulation = api.vehicle, api.simulation
    add, remove, move, step = vehicle.add, vehicle.remove, vehicle.moveToXY, api.simulationStep
    tell_speed = vehicle.setPreviousSpeed
    told = [(), (), ()]  # speeds to tell SUMO after the step, as the bridge does

    def stepped():
        step()
        for vid, v, a in zip(*told, strict=True):
            tell_speed(vid, v, a)
        told[:] = [(), (), ()]
        simulation.getDepartedIDList(), simulation.getArrivedIDList()

    def call(kind, args):
        if kind == "move":
            for vid, edge, lane, (x, y), angle in zip(*args[:5], strict=True):
                move(vid, edge, lane, x, y, angle, MOVE_KEEP_ROUTE, MOVE_MATCH_THRESHOLD)
            told[:] = [args[0], args[5], args[6]]
        elif kind == "poses":
            vehicle.getAllSubscriptionResults()
        elif kind == "collisions":
            simulation.getCollisions()
        elif kind == "pose":
            vehicle.getPosition(args[0]), vehicle.getAngle(args[0]), vehicle.getSpeed(args[0])
        elif kind == "subscribe":
            vehicle.subscribe(args[0], POSE_VARS)
            vehicle.getLength(args[0]), vehicle.getWidth(args[0])
        elif kind in RULE_READS:  # through the bridge's own reads: the SUMO calls are the rules' own
            getattr(SumoBridge, kind)(sim.bridge, *args)
        elif kind == "add":
            vid, route, type_id, lane, pos, speed = args
            add(vid, route, typeID=type_id, departLane=str(lane), departPos=str(pos), departSpeed=str(speed))
        else:
            if args[1]:
                vehicle.unsubscribe(args[0])
            remove(args[0], 2)

    # The same start as the co-simulation's reset, untimed: reload, queue the placements, one step.
    SumoBridge.start(sim.bridge, sim.network.path, sim.route_files, seed, sim.config.step_length)
    for kind, args in log[0]:
        call(kind, args)
    stepped()
    t0 = time.perf_counter()
    for calls in log[1:-1]:
        for kind, args in calls:
            call(kind, args)
        stepped()
    for kind, args in log[-1]:  # the reads after the final step
        call(kind, args)
    return time.perf_counter() - t0


def bench_cosim(net: str = "roundabout", agents: int = 40, steps: int = 1000, repeats: int = 3) -> dict:
    """Print and return steps/s of the co-simulation and of the bare replay, and their ratio."""
    sim = CoSimulation(SimConfig(net=net, agents=agents, horizon=steps + 1), bridge=RecordingBridge())
    policy = TrackPolicy()
    cosim, acts, bare = [], [], []
    try:
        _run_cosim(sim, policy, repeats, 50, record=False)  # warm-up: numba loads its cache
        for seed in range(repeats):
            _run_cosim(sim, policy, seed, steps, record=True)  # untimed: the calls to replay
            log = sim.bridge.log
            step_time, act_time = _run_cosim(sim, policy, seed, steps, record=False)
            cosim.append(step_time)
            acts.append(act_time)
            bare.append(replay_bare(sim, log, seed))
    finally:
        sim.close()
    result = {
        "cosim_steps_per_s": steps / float(np.median(cosim)),
        "cosim_with_policy_steps_per_s": steps / float(np.median(np.add(cosim, acts))),
        "bare_steps_per_s": steps / float(np.median(bare)),
    }
    result["ratio"] = result["bare_steps_per_s"] / result["cosim_steps_per_s"]
    print(
        f"co-simulation on {net}, {agents} AVs (track policy), {steps} steps x {repeats}, median; timed: "
        "sim.step (our model, moveToXY, SUMO's step, reads, our checks, insertion) against the same SUMO "
        "calls and reads replayed bare, recorded in an untimed run of the same seed:"
    )
    print(f"  co-simulation (model, moveToXY, SUMO step, our checks): {result['cosim_steps_per_s']:8.0f} steps/s")
    with_policy = result["cosim_with_policy_steps_per_s"]
    print(f"  ... plus the track policy:                             {with_policy:8.0f} steps/s")
    print(f"  bare libsumo replay (same writes and reads, SUMO step): {result['bare_steps_per_s']:8.0f} steps/s")
    print(f"  ratio co-simulation time / bare time: {result['ratio']:.2f} (target <= 1.4)")
    return result
