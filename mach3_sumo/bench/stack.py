"""`bench --part stack`: latency per agent per call of the HLL, MLL and LLL, and primitive steps/s of the whole
hierarchical stack, with python-control's dlqr, bare SUMO and (when installed) FRENETIX timed alongside."""

from __future__ import annotations

import time
from pathlib import Path

import numpy as np

from ..config import Config, SimConfig
from .cosim import RecordingBridge, replay_bare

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


def straight_reference(tracker) -> tuple[np.ndarray, np.ndarray]:
    """A state 0.2 m beside and slightly askew of a straight plan at 8 m/s, and that plan's N^P + 1 samples."""
    from ..planning.lattice import HEADING, SPEED, TRAJECTORY_FIELDS, X, Y

    samples = tracker.config.horizon_steps + 1
    reference = np.zeros((samples, TRAJECTORY_FIELDS))
    reference[:, X] = 8.0 * tracker.step_length * np.arange(samples)
    reference[:, Y], reference[:, HEADING], reference[:, SPEED] = 0.2, 0.0, 8.0
    return np.array([0.0, 0.0, 0.05, 7.5]), reference


def numpy_track(tracker, state: np.ndarray, reference: np.ndarray) -> np.ndarray:
    """The tracker's finite-horizon problem (LqrTracker.track: same cost, horizon and iLQR passes) for one
    AV, written the textbook way: numpy matrices, np.linalg.solve at every stage. Returns (steer, accel)."""
    from ..control.lqr import linearise, reference_outputs
    from ..sim.vehicle import advance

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

    from ..control.lqr import LqrTracker, linearise

    tracker = LqrTracker()
    state, reference = straight_reference(tracker)
    ours = tracker.track(state[None], reference[None])
    difference = float(np.abs(numpy_track(tracker, state, reference) - [ours.steer[0], ours.accel[0]]).max())
    numpy_times = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        numpy_track(tracker, state, reference)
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
    from ..config import PlannerConfig
    from ..planning.lattice import FrenetState, LatticePlanner
    from ..sim.network import Network, resolve_net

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
    from ..env.arrays import Mach3ArrayEnv
    from ..episodes import hll_step
    from ..policy.registry import make_policy

    env = Mach3ArrayEnv(Config(sim=SimConfig(net=net, agents=agents, horizon=10 * steps)), bridge=RecordingBridge())
    sim = env.sim
    policy = make_policy(hll) if isinstance(hll, str) else hll
    hll = policy.name

    def interval(decision):
        return hll_step(env, policy, decision)[1]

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
        bare_time = replay_bare(sim, log, 0)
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


def bench_interaction(net: str = "roundabout", agents: int = 40, steps: int = 1000, hll="cruise", rounds: int = 3):
    """Primitive steps/s of the whole stack with the planner seeing the others (`[planner] interaction =
    "predicted"`) and without ("off"), timed alternately in this run, `rounds` times each: the same network,
    AVs, HLL, episode seed and number of steps (the AVs' paths differ, since the plans do). Returns the
    median steps/s of each and their ratio on / off."""
    from ..config import PlannerConfig
    from ..env.arrays import Mach3ArrayEnv
    from ..episodes import hll_step
    from ..policy.registry import make_policy

    policy = make_policy(hll) if isinstance(hll, str) else hll
    rates: dict[str, list[float]] = {"predicted": [], "off": []}
    for _ in range(rounds):
        for mode, measured in rates.items():  # one SUMO at a time: libsumo runs one per process
            config = Config(
                sim=SimConfig(net=net, agents=agents, horizon=10 * steps), planner=PlannerConfig(interaction=mode)
            )
            env = Mach3ArrayEnv(config)
            try:
                decision = env.reset(1)  # warm-up: numba compiles (or loads its cache) on first use
                for _ in range(5):
                    decision = hll_step(env, policy, decision)[1]
                decision = env.reset(0)
                t0 = time.perf_counter()
                while not decision.done and env.sim.step_count < steps:
                    decision = hll_step(env, policy, decision)[1]
                measured.append(env.sim.step_count / (time.perf_counter() - t0))
            finally:
                env.close()
    result = {f"{mode}_steps_per_s": float(np.median(r)) for mode, r in rates.items()}
    result["ratio"] = result["predicted_steps_per_s"] / result["off_steps_per_s"]
    print(
        f"planner seeing the others ({policy.name} HLL, {net}, {agents} AVs, {steps} steps of episode seed 0, "
        f"median of {rounds} alternating runs): interaction predicted {result['predicted_steps_per_s']:.0f} "
        f"steps/s, off {result['off_steps_per_s']:.0f} steps/s, ratio on / off {result['ratio']:.2f} (target >= 0.85)"
    )
    return result


def _write_latency_table(out: Path, rows: list, hll: str, net: str, agents: int, steps: int) -> None:
    """The real-time table: per-layer latency per agent per call [ms] beside the paper's laptop figures."""
    from ..io import atomic_write_text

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
    from ..sim.network import Network, resolve_net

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
