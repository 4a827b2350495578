"""Benchmarks that print figures and ratios against baselines measured in the same run.

`stack`: latency per agent per call of the HLL, MLL and LLL, and primitive steps/s of the whole
hierarchical stack, with python-control's dlqr, bare SUMO and (when installed) FRENETIX alongside.

`cosim`: primitive steps/s of the co-simulation (our vehicle model, moveToXY, SUMO's step, our checks
and bookkeeping) with N AVs under the `track` policy, against bare SUMO stepping that replays exactly the
same SUMO calls (vehicle.add, vehicle.remove, N moveToXY and setPreviousSpeed, simulationStep, the reads)
recorded from that run, with nothing of ours around them. Target: ratio <= 1.5.
"""

from __future__ import annotations

import re
import time
from pathlib import Path

import numpy as np

from .config import Config, SimConfig
from .cosim import CoSimulation
from .policy.scripted import TrackPolicy
from .sim.bridge import _POSE_VARS, MOVE_KEEP_ROUTE, MOVE_MATCH_THRESHOLD, SumoBridge


class _RecordingBridge(SumoBridge):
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


def _replay_bare(sim: CoSimulation, log: list[list[tuple]], seed: int) -> float:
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
            vehicle.subscribe(args[0], _POSE_VARS)
            vehicle.getLength(args[0]), vehicle.getWidth(args[0])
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
    sim = CoSimulation(SimConfig(net=net, agents=agents, horizon=steps + 1), bridge=_RecordingBridge())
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
            bare.append(_replay_bare(sim, log, seed))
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
    print(f"  ratio co-simulation time / bare time: {result['ratio']:.2f} (target <= 1.5)")
    return result


MIN_INTERVALS = 10_358
"""Planning intervals (agent decisions) the stack benchmark averages over at least (the paper's real-time
table counts 10,358)."""
PAPER_LATENCY_MS = {"HLL": 0.3, "MLL": 10.2, "LLL": 2.2}
"""The paper's per-layer latencies on its laptop [ms] (its real-time table)."""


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

        self.original = original
        setattr(target, method, timed)

    def remove(self) -> None:
        """Unwrap the method."""
        setattr(self.target, self.method, self.original)

    def agent_calls(self) -> int:
        """Agents summed over the calls so far."""
        return sum(n for n, _ in self.calls)

    def per_agent_us(self) -> np.ndarray:
        """Microseconds per agent of every call with at least one agent."""
        return np.array([1e6 * t / n for n, t in self.calls if n])


def _straight_reference(tracker) -> tuple[np.ndarray, np.ndarray]:
    """A state 0.2 m beside and slightly askew of a straight plan at 8 m/s, and that plan's N^P + 1 samples."""
    from .planning.lattice import HEADING, SPEED, TRAJECTORY_FIELDS, X, Y

    samples = tracker.config.horizon_steps + 1
    reference = np.zeros((samples, TRAJECTORY_FIELDS))
    reference[:, X] = 8.0 * tracker.step_length * np.arange(samples)
    reference[:, Y], reference[:, HEADING], reference[:, SPEED] = 0.2, 0.0, 8.0
    return np.array([0.0, 0.0, 0.05, 7.5]), reference


def _numpy_track(tracker, state: np.ndarray, reference: np.ndarray) -> np.ndarray:
    """The tracker's finite-horizon problem (LqrTracker.track: same cost, horizon and iLQR passes) for one
    AV, written the textbook way: numpy matrices, np.linalg.solve at every stage. Returns (steer, accel)."""
    from .control.lqr import linearise, reference_outputs
    from .vehicle import advance

    params, v = tracker._params, tracker.vehicle
    y_ref, u_ref = (a[0] for a in reference_outputs(reference[None], v.wheelbase))
    N, Q, R = len(reference) - 1, tracker.Q, tracker.R

    def clip(u):
        return np.array([np.clip(u[0], -v.max_steer, v.max_steer), np.clip(u[1], -v.max_decel, v.max_accel)])

    def rollout(u_of):
        z, u = [state.astype(float)], []
        for n in range(N):
            u.append(clip(u_of(n, z[n])))
            z.append(np.array(advance(*z[n], u[n][0], u[n][1], params[0], params[1], params[5])))
        return z, u

    def outputs(z, u):
        omega = z[3] * np.tan(u[0]) / v.wheelbase
        c, s = np.cos(z[2]), np.sin(z[2])
        return np.array(
            [
                z[0],
                z[1],
                z[2],
                z[3] * c,
                z[3] * s,
                omega,
                u[1] * c - z[3] * omega * s,
                u[1] * s + z[3] * omega * c,
                u[1] * np.tan(u[0]) / v.wheelbase,
            ]
        )

    z, u = rollout(lambda n, _: u_ref[n])
    for _ in range(tracker.config.iterations):
        stages = [linearise(z[n], u[n] if n < N else u_ref[N], params) for n in range(N + 1)]
        e = [outputs(z[n], u[n] if n < N else u_ref[N]) - y_ref[n] for n in range(N + 1)]
        for err in e:
            err[2] = (err[2] + np.pi) % (2 * np.pi) - np.pi
        _, _, C, _ = stages[N]
        Vzz, Vz = C.T @ Q @ C, C.T @ Q @ e[N]
        gains = [None] * N
        for n in range(N - 1, -1, -1):
            A, B, C, D = stages[n]
            Qz = C.T @ Q @ e[n] + A.T @ Vz
            Qu = D.T @ Q @ e[n] + R @ (u[n] - u_ref[n]) + B.T @ Vz
            Qzz = C.T @ Q @ C + A.T @ Vzz @ A
            Quu = D.T @ Q @ D + R + B.T @ Vzz @ B
            Quz = D.T @ Q @ C + B.T @ Vzz @ A
            K, k = -np.linalg.solve(Quu, Quz), -np.linalg.solve(Quu, Qu)
            Vz = Qz + K.T @ Quu @ k + K.T @ Qu + Quz.T @ k
            Vzz = Qzz + K.T @ Quu @ K + K.T @ Quz + Quz.T @ K
            Vzz = 0.5 * (Vzz + Vzz.T)
            gains[n] = (K, k)
        z_new, u_new = rollout(lambda n, zn: u[n] + gains[n][1] + gains[n][0] @ (zn - z[n]))
        change = max(np.abs(a - b).max() for a, b in zip(u_new, u, strict=True))
        z, u = z_new, u_new
        if change < tracker.config.tolerance:
            break
    return u[0]


def _time_lll_baselines(repeats: int = 200) -> dict:
    """Median seconds of (a) the tracker's finite-horizon problem solved for one AV in plain numpy, and
    (b) python-control's dlqr on the linearised 4-state, 9-output problem (infinite horizon: a different
    problem, context only); and the largest difference between (a)'s controls and ours."""
    import control

    from .control.lqr import LqrTracker, linearise

    tracker = LqrTracker()
    state, reference = _straight_reference(tracker)
    ours = tracker.track(state[None], reference[None])
    difference = float(np.abs(_numpy_track(tracker, state, reference) - [ours.steer[0], ours.accel[0]]).max())
    numpy_times = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        _numpy_track(tracker, state, reference)
        numpy_times.append(time.perf_counter() - t0)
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
    return {"numpy": float(np.median(numpy_times)), "dlqr": float(np.median(times)), "difference": difference}


def _time_our_planner_one_agent(net: str, repeats: int = 200) -> dict:
    """Median seconds of our lattice planner called for one AV, as FRENETIX is timed (same route, start
    and lattice size): with the early exit (`plan`, cost order, stop at the first feasible) and with every
    candidate evaluated (`evaluate_all`)."""
    from .config import PlannerConfig
    from .planning.lattice import FrenetState, LatticePlanner
    from .sim.network import Network, resolve_net

    network = Network(resolve_net(net))
    planner = LatticePlanner(
        network.paths,
        network.corridor,
        network.CORRIDOR_SPACING,
        PlannerConfig(),
        SimConfig().vehicle,
        0.1,
        network.clearance,
    )
    path = np.zeros(1, dtype=np.int64)
    state = FrenetState(*(np.array([value]) for value in (20.0, 8.0, 0.0, 0.0, 0.0, 0.0)))
    target_d, target_v = np.zeros(1), np.array([SimConfig().vehicle.max_speed])
    result = {}
    for name, method in (("early_exit", planner.plan), ("all_candidates", planner.evaluate_all)):
        method(path, state, target_d, target_v)
        times = []
        for _ in range(repeats):
            t0 = time.perf_counter()
            method(path, state, target_d, target_v)
            times.append(time.perf_counter() - t0)
        result[name] = float(np.median(times))
    return result


def bench_stack(
    net: str = "roundabout", agents: int = 40, steps: int = 1000, hll="cruise", out: Path | None = None
) -> dict:
    """Per-layer latency per agent per call (HLL, MLL, LLL) and primitive steps/s of the whole stack with
    `agents` AVs, against bare SUMO replaying the same SUMO calls, python-control's dlqr and, when it is
    installed, FRENETIX, all in this run. `hll`: a policy name or an HLL object (a learned one, say);
    `out`: also write the per-layer table beside the paper's figures (Markdown)."""
    from .env.arrays import Mach3ArrayEnv
    from .evaluate import scatter
    from .policy.registry import make_policy

    env = Mach3ArrayEnv(Config(sim=SimConfig(net=net, agents=agents, horizon=10 * steps)), bridge=_RecordingBridge())
    sim = env.sim
    policy = make_policy(hll) if isinstance(hll, str) else hll
    hll = policy.name

    def interval(decision):
        slots = decision.mask.nonzero()[0]
        u = policy.macro_actions(decision.observation[slots], decision.previous_macro_action[slots], sim.view(slots))
        return env.step(scatter(u, env.n_slots, slots))[1]

    def run(intervals: int | None = None, counted: _LayerTimer | None = None) -> int:
        """Planning intervals of episode seed 0: `intervals` of them, or (counting) until at least `steps`
        primitive steps and MIN_INTERVALS agent plans, or the episode's end."""
        decision, done = env.reset(0), 0
        while not decision.done:
            if intervals is not None and done >= intervals:
                break
            if counted is not None and sim.step_count >= steps and counted.agent_calls() >= MIN_INTERVALS:
                break
            decision = interval(decision)
            done += 1
        return done

    try:
        decision = env.reset(1)  # warm-up: numba compiles (or loads its cache) on first use
        for _ in range(5):
            decision = interval(decision)
        sim.bridge.recording, sim.bridge.log = True, [[]]  # untimed: the SUMO calls to replay
        counting = _LayerTimer(policy, "macro_actions")  # agent decisions (the planner's calls add fallbacks)
        intervals = run(counted=counting)
        counting.remove()
        sim.bridge.recording, log = False, sim.bridge.log
        timers = {
            "HLL": _LayerTimer(policy, "macro_actions"),
            "MLL": _LayerTimer(env.driver.planner, "plan"),
            "LLL": _LayerTimer(env.driver.tracker, "track"),
        }
        t0 = time.perf_counter()
        run(intervals=intervals)
        stack_time = time.perf_counter() - t0
        steps = sim.step_count
        bare_time = _replay_bare(sim, log, 0)
    finally:
        env.close()
    result = {"stack_steps_per_s": steps / stack_time, "bare_steps_per_s": steps / bare_time}
    print(
        f"hierarchical stack ({hll} HLL -> lattice MLL -> LQR LLL, observations and rewards included) on "
        f"{net}, {agents} AVs, {steps} steps"
    )
    print(
        f"  {'layer':<5} {'calls':>7} {'agent-calls':>12} {'mean':>9} {'min':>9} {'max':>9}   [us per agent per call]"
    )
    table = []
    for name, timer in timers.items():
        per_agent = timer.per_agent_us()
        agent_calls = sum(n for n, _ in timer.calls)
        result[f"{name}_mean_us"] = float(per_agent.mean())
        print(
            f"  {name:<5} {len(per_agent):>7} {agent_calls:>12} {per_agent.mean():9.1f} {per_agent.min():9.1f} "
            f"{per_agent.max():9.1f}"
        )
        table.append((name, len(per_agent), agent_calls, per_agent.mean(), per_agent.min(), per_agent.max()))
    if out is not None:
        _write_latency_table(out, table, hll, net, agents, sim.step_count)
    print(
        f"  whole stack: {result['stack_steps_per_s']:.0f} primitive steps/s (target >= 200); bare SUMO replay "
        f"of the same calls: {result['bare_steps_per_s']:.0f} steps/s, "
        f"ratio {result['bare_steps_per_s'] / result['stack_steps_per_s']:.2f}"
    )
    lll = _time_lll_baselines()
    result["lll_numpy_us"], result["dlqr_us"] = 1e6 * lll["numpy"], 1e6 * lll["dlqr"]
    print(
        f"  LLL vs the same finite-horizon problem solved for one AV in plain numpy (same controls within "
        f"{lll['difference']:.1e}): {result['lll_numpy_us']:.0f} us per solve, "
        f"{result['lll_numpy_us'] / result['LLL_mean_us']:.0f}x our time per agent per step (target LLL <= 20 us); "
        f"python-control dlqr, the infinite-horizon problem (context only): {result['dlqr_us']:.0f} us"
    )
    ours = _time_our_planner_one_agent(net)
    early, every = 1e6 * ours["early_exit"], 1e6 * ours["all_candidates"]
    result["MLL_one_agent_us"], result["MLL_one_agent_all_candidates_us"] = early, every
    frenetix_us = _time_frenetix(net)
    print(
        f"  MLL one AV per call (as FRENETIX is timed): {early:.0f} us with the early exit, {every:.0f} us with "
        f"all 289 candidates evaluated; batched: {result['MLL_mean_us']:.1f} us per agent"
    )
    if frenetix_us is None:
        print("  MLL vs FRENETIX: frenetix not installed (pip install frenetix==0.4.0 to compare)")
    else:
        result["frenetix_us"] = frenetix_us
        print(
            f"  MLL vs FRENETIX 0.4.0 (289 candidates, 31 points, one agent): {frenetix_us:.0f} us per call: "
            f"{frenetix_us / early:.1f}x ours one AV per call with the early exit, {frenetix_us / every:.1f}x "
            f"with every candidate evaluated, {frenetix_us / result['MLL_mean_us']:.1f}x ours batched per agent "
            "(target MLL <= 150 us, >= 10x)"
        )
    return result


def _write_latency_table(out: Path, rows: list, hll: str, net: str, agents: int, steps: int) -> None:
    """The real-time table: per-layer latency per agent per call [ms] beside the paper's laptop figures."""
    from .io import atomic_write_text

    lines = [
        f"Per-layer latency per agent per call, `{hll}` HLL -> lattice MLL -> LQR LLL, {net}, {agents} AVs, "
        f"{steps} primitive steps (`mach3-sumo bench --part stack`; one run on this 2-core machine). The HLL and "
        "MLL are called once per planning interval for all deciding AVs at once, the LLL every 0.1 s step; "
        "each call's time is divided by its AVs.",
        "",
        "| layer | calls | agent-calls | mean [ms] | min [ms] | max [ms] | paper, laptop, mean [ms] |",
        "|---|---|---|---|---|---|---|",
    ]
    for name, calls, agent_calls, mean, low, high in rows:
        lines.append(
            f"| {name} | {calls} | {agent_calls} | {mean / 1e3:.4f} | {low / 1e3:.4f} | {high / 1e3:.4f} | "
            f"{PAPER_LATENCY_MS[name]} |"
        )
    atomic_write_text(out, "\n".join(lines) + "\n")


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
    handler.add_cost_function(
        costs.CalculateVelocityOffsetCost("velocity_offset", 1.0, vehicle.max_speed, dt, 0.4, False, 2)
    )
    handler.add_cost_function(costs.CalculateDistanceToReferencePathCost("distance_to_reference_path", 1.0))
    s0, v0 = 20.0, 8.0
    # columns: t0, t1, s0, s'0, s''0, s'1, s''1, d0, d'0, d''0, d1, d'1, d''1
    samples = np.array(
        [
            [0.0, t, s0, v0, 0.0, v1, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
            for t in times
            for v1 in np.linspace(0.0, vehicle.max_speed, 17)
        ]
    )
    elapsed = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        handler.reset_Trajectories()
        handler.generate_trajectories(samples, False)
        handler.evaluate_all_current_functions(True)
        next(iter(handler.get_sorted_trajectories()))
        elapsed.append(time.perf_counter() - t0)
    return 1e6 * float(np.median(elapsed))


def bench_train(
    net: str = "roundabout", agents: int = 40, intervals: int = 300, method: str = "mach3", episodes: int = 3
) -> dict:
    """Collection and learning of `train` timed apart, in one process: env planning intervals/s and agent
    transitions/s with the actor deciding (exploration noise on), then critic (+ actor every
    policy_delay) updates/s on batches from what was collected, and the learner's share of a training
    interval at replay ratio 1; then (`episodes` > 0) `train` end to end with and without a rollout
    process."""

    import torch

    from .config import LearnerConfig
    from .env.arrays import Mach3ArrayEnv
    from .learning.buffer import IntervalBuffer
    from .learning.td3 import Mach3Learner

    torch.set_num_threads(1)
    config = Config(sim=SimConfig(net=net, agents=agents, drain=False), learner=LearnerConfig(method=method))
    env = Mach3ArrayEnv(config)
    learner = Mach3Learner(config.learner)
    buffer = IntervalBuffer(intervals, env.n_slots)
    rng = np.random.default_rng(0)
    collected = transitions = 0
    env_time = 0.0
    try:
        decision = env.reset(1_000_000)
        while collected < intervals:
            if decision.done:
                decision = env.reset(1_000_000 + collected)
            t0 = time.perf_counter()
            u = np.zeros((env.n_slots, 2))
            slots = np.flatnonzero(decision.mask)
            u[slots] = learner.act(decision.observation[slots], config.learner.exploration_noise, rng)
            interval, next_decision = env.step(u)
            env_time += time.perf_counter() - t0
            buffer.add(decision.observation, decision.state, interval)
            decision = next_decision
            collected += 1
            transitions += int(interval.acted.sum())
    finally:
        env.close()
    updates = max(30, config.learner.policy_delay * 10)
    learner.update(buffer.sample(config.learner.batch_intervals, rng), rng)  # warm-up
    t0 = time.perf_counter()
    for _ in range(updates):
        learner.update(buffer.sample(config.learner.batch_intervals, rng), rng)
    update_time = (time.perf_counter() - t0) / updates
    per_interval = env_time / collected
    result = {
        "intervals_per_s": collected / env_time,
        "transitions_per_s": transitions / env_time,
        "updates_per_s": 1.0 / update_time,
        "learner_share": update_time / (update_time + per_interval),
    }
    batch = config.learner.batch_intervals
    print(
        f"train ({method}) on {net}, {agents} AVs, one process, torch on 1 thread: {collected} intervals "
        f"collected with the actor, then {updates} updates on batches of {batch} whole intervals"
    )
    print(
        f"  collection: {result['intervals_per_s']:.1f} planning intervals/s, "
        f"{result['transitions_per_s']:.0f} agent transitions/s"
    )
    print(
        f"  learning: {result['updates_per_s']:.1f} updates/s ({1e3 * update_time:.1f} ms per critic update, "
        f"actor every {config.learner.policy_delay}); at replay ratio 1 the learner takes "
        f"{100 * result['learner_share']:.0f} % of a training interval"
    )
    if episodes:
        result.update(_bench_train_workers(config, episodes))
    return result


def _bench_train_workers(config: Config, episodes: int) -> dict:
    """`train` end to end with `--workers 0` (collection and learning take turns in one process) and then
    `--workers 1` (one rollout process collects while the learner learns), on the same work: `episodes`
    training episodes (the first a warm-up of uniform random macro-actions), replay ratio 1, no evaluation."""
    import dataclasses
    import tempfile

    from .learning.train import train

    intervals = config.sim.horizon // config.sim.decision_interval
    learner = dataclasses.replace(config.learner, warmup_intervals=intervals, guide="none")
    config = dataclasses.replace(config, learner=learner)
    steps = episodes * config.sim.horizon
    rates = {}
    for workers in (0, 1):
        with tempfile.TemporaryDirectory(prefix="mach3-sumo-bench-") as out:
            log = train(config, out, steps, eval_every=0, checkpoint_every=10 * steps, progress=False, workers=workers)
        last = log.iloc[-1]
        rates[workers] = (last["steps"] / last["wall_s"], last["updates"] / last["wall_s"], int(last["updates"]))
    print(
        f"  train end to end, {episodes} episodes of {config.sim.horizon} steps ({steps} steps, the first "
        f"episode a warm-up without updates), replay ratio {config.learner.updates_per_interval:g}:"
    )
    for workers, (steps_s, updates_s, updates) in rates.items():
        how = "collection and learning take turns" if workers == 0 else "1 rollout process beside the learner"
        print(f"    --workers {workers} ({how}): {steps_s:.1f} steps/s, {updates_s:.1f} updates/s ({updates} updates)")
    ratio = rates[1][0] / rates[0][0]
    print(f"    --workers 1 / --workers 0: {ratio:.2f}x steps/s")
    return {"workers0_steps_per_s": rates[0][0], "workers1_steps_per_s": rates[1][0], "workers_ratio": ratio}


def _bench_scenario(folder: Path, net: str) -> Path:
    """A user's scenario on a bundled network for `bench --part attach`: flows on every route (the routes
    of `routes/NET.rou.xml`), a third of them of vType `av`, 0.1 s steps, 120 s."""
    from .sim.network import data_dir, resolve_net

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

    from .attach import Attachment
    from .config import Config
    from .env.arrays import Mach3ArrayEnv
    from .evaluate import scatter
    from .policy.scripted import YieldHLL
    from .sim.bridge import SumoBridge, sumo_binary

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
                slots = np.flatnonzero(decision.mask)
                observation, previous = decision.observation[slots], decision.previous_macro_action[slots]
                choice = hll.macro_actions(observation, previous, env.sim.view(slots))
                _, decision = env.step(scatter(choice, env.n_slots, slots))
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
