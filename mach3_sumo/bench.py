"""Benchmarks that print figures and ratios against baselines measured in the same run.

`stack`: latency per agent per call of the HLL, MLL and LLL, and primitive steps/s of the whole
hierarchical stack, with python-control's dlqr, bare SUMO and (when installed) FRENETIX alongside.

`cosim`: primitive steps/s of the co-simulation (our vehicle model, moveToXY, SUMO's step, our checks
and bookkeeping) with N AVs under the `track` policy, against bare SUMO stepping that replays exactly the
same SUMO calls (vehicle.add, vehicle.remove, N moveToXY, simulationStep) recorded from that run, with
nothing of ours around them. Target: ratio <= 2 (our part costs no more than SUMO's own step).
"""

from __future__ import annotations

import time

import numpy as np

from .config import Config, SimConfig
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


MIN_INTERVALS = 10_000
"""Planning intervals (agent decisions) the stack benchmark averages over at least."""


class _LayerTimer:
    """Wraps one layer's method and records (agents, seconds) per call."""

    def __init__(self, target, method: str):
        self.target, self.method = target, method
        self.calls: list[tuple[int, float]] = []
        original = getattr(target, method)

        def timed(*args, **kwargs):
            t0 = time.perf_counter()
            result = original(*args, **kwargs)
            agents = len(args[0])  # observations (HLL), paths (MLL), states (LLL): one row per agent
            self.calls.append((agents, time.perf_counter() - t0))
            return result

        setattr(target, method, timed)

    def per_agent_us(self) -> np.ndarray:
        """Microseconds per agent of every call with at least one agent."""
        return np.array([1e6 * t / n for n, t in self.calls if n])


def _time_dlqr(repeats: int = 200) -> float:
    """Median seconds of python-control's dlqr on the tracker's linearised 4-state, 9-output problem."""
    import control

    from .control.lqr import LqrTracker, linearise

    tracker = LqrTracker()
    A, B, C, D = linearise(np.array([0.0, 0.0, 0.3, 8.0]), np.array([0.05, 0.5]), tracker._params)
    Q, R = tracker.Q, tracker.R
    Qz = C.T @ Q @ C
    Rz = R + D.T @ Q @ D
    args = (A, B, 0.5 * (Qz + Qz.T), 0.5 * (Rz + Rz.T), C.T @ Q @ D)
    times = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        control.dlqr(*args)
        times.append(time.perf_counter() - t0)
    return float(np.median(times))


def bench_stack(net: str = "roundabout", agents: int = 40, steps: int = 1000, hll: str = "cruise") -> dict:
    """Per-layer latency per agent per call (HLL, MLL, LLL) and primitive steps/s of the whole stack with
    `agents` AVs, against bare SUMO replaying the same SUMO calls, python-control's dlqr and, when it is
    installed, FRENETIX, all in this run."""
    from .env.arrays import Mach3ArrayEnv
    from .evaluate import scatter
    from .policy.registry import make_policy

    env = Mach3ArrayEnv(Config(sim=SimConfig(net=net, agents=agents, horizon=10 * steps)), bridge=_RecordingBridge())
    sim = env.sim
    policy = make_policy(hll)

    def interval(decision):
        slots = decision.mask.nonzero()[0]
        u = policy.macro_actions(decision.observation[slots], decision.previous_macro_action[slots],
                                 sim.view(slots))
        return env.step(scatter(u, env.n_slots, slots))[1]

    try:
        decision = env.reset(1)  # warm-up: numba compiles (or loads its cache) on first use
        for _ in range(5):
            decision = interval(decision)
        sim.bridge.log = [[]]
        decision = env.reset(0)
        timers = {"HLL": _LayerTimer(policy, "macro_actions"), "MLL": _LayerTimer(env.driver.planner, "plan"),
                  "LLL": _LayerTimer(env.driver.tracker, "track")}
        t0 = time.perf_counter()
        # at least `steps` primitive steps and 10,000 planning intervals, or until the episode ends
        while not decision.done and (sim.step_count < steps
                                     or sum(n for n, _ in timers["MLL"].calls) < MIN_INTERVALS):
            decision = interval(decision)
        stack_time = time.perf_counter() - t0
        steps = sim.step_count
        bare_time = _replay_bare(sim, sim.bridge.log, 0)
    finally:
        env.close()
    result = {"stack_steps_per_s": steps / stack_time, "bare_steps_per_s": steps / bare_time}
    print(f"hierarchical stack ({hll} HLL -> lattice MLL -> LQR LLL, observations and rewards included) on "
          f"{net}, {agents} AVs, {steps} steps")
    print(f"  {'layer':<5} {'calls':>7} {'agent-calls':>12} {'mean':>9} {'min':>9} {'max':>9}   [us per agent per call]")
    for name, timer in timers.items():
        per_agent = timer.per_agent_us()
        agent_calls = sum(n for n, _ in timer.calls)
        result[f"{name}_mean_us"] = float(per_agent.mean())
        print(f"  {name:<5} {len(per_agent):>7} {agent_calls:>12} {per_agent.mean():9.1f} {per_agent.min():9.1f} "
              f"{per_agent.max():9.1f}")
    print(f"  whole stack: {result['stack_steps_per_s']:.0f} primitive steps/s (target >= 200); bare SUMO replay "
          f"of the same calls: {result['bare_steps_per_s']:.0f} steps/s, ratio {result['bare_steps_per_s'] / result['stack_steps_per_s']:.2f}")
    dlqr = _time_dlqr()
    result["dlqr_us"] = 1e6 * dlqr
    print(f"  LLL vs python-control dlqr (one 4-state, 9-output solve): {1e6 * dlqr:.0f} us per call, "
          f"{dlqr * 1e6 / result['LLL_mean_us']:.0f}x our time per agent per step (target LLL <= 20 us)")
    frenetix_us = _time_frenetix(net)
    if frenetix_us is None:
        print("  MLL vs FRENETIX: frenetix not installed (pip install frenetix==0.4.0 to compare)")
    else:
        result["frenetix_us"] = frenetix_us
        print(f"  MLL vs FRENETIX 0.4.0 (289 candidates, 31 points, one agent): {frenetix_us:.0f} us per call, "
              f"{frenetix_us / result['MLL_mean_us']:.1f}x our time per agent (target MLL <= 150 us, >= 10x)")
    return result


def _time_frenetix(net: str, repeats: int = 200) -> float | None:
    """Median microseconds of one FRENETIX 0.4.0 planning call (generate + evaluate 17 x 17 candidates over
    3 s at 0.1 s, velocity, acceleration and curvature checks, velocity-offset and distance-to-reference
    costs) on the first route of `net`; None when frenetix is not installed. FRENETIX samples terminal
    velocities (quartic longitudinal polynomials) where our lattice samples terminal positions, so the
    lattices are the same size but not the same candidates."""
    try:
        import frenetix
        import frenetix.trajectory_functions as functions
        from frenetix.trajectory_functions import cost_functions as costs
        from frenetix.trajectory_functions import feasability_functions as checks
    except ImportError:
        return None
    from .sim.network import Network, resolve_net

    network = Network(resolve_net(net))
    vehicle = SimConfig().vehicle
    reference = np.ascontiguousarray(network.paths.polyline(0)[::2])  # 0.5 m spacing
    coordinates = frenetix.CoordinateSystemWrapper(reference)
    dt, times = 0.1, np.linspace(0.4, 3.0, 17)
    handler = frenetix.TrajectoryHandler(dt)
    handler.add_function(functions.FillCoordinates(False, 0.0, coordinates, float(times[-1])))
    handler.add_feasability_function(checks.CheckAccelerationConstraint(4.0, vehicle.max_accel, True))
    handler.add_feasability_function(checks.CheckCurvatureConstraint(vehicle.max_steer, vehicle.wheelbase, True))
    handler.add_cost_function(costs.CalculateVelocityOffsetCost("velocity_offset", 1.0, vehicle.max_speed, dt,
                                                                0.4, False, 2))
    handler.add_cost_function(costs.CalculateDistanceToReferencePathCost("distance_to_reference_path", 1.0))
    s0, v0 = 20.0, 8.0
    # columns: t0, t1, s0, s'0, s''0, s'1, s''1, d0, d'0, d''0, d1, d'1, d''1
    samples = np.array([[0.0, t, s0, v0, 0.0, v1, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
                        for t in times for v1 in np.linspace(0.0, vehicle.max_speed, 17)])
    elapsed = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        handler.reset_Trajectories()
        handler.generate_trajectories(samples, False)
        handler.evaluate_all_current_functions(True)
        next(iter(handler.get_sorted_trajectories()))
        elapsed.append(time.perf_counter() - t0)
    return 1e6 * float(np.median(elapsed))
