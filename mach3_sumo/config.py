"""Frozen configuration dataclasses with the paper's defaults (units in the field docs).

The CLI and TOML files fill them; nothing else mutates them.
"""

from __future__ import annotations

import dataclasses
import math
import tomllib
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any


class ConfigError(ValueError):
    """A configuration value or file is unusable; the message names it."""


def _check(checks: list[tuple[bool, str]]) -> None:
    """Raise ConfigError with the message of the first failed check."""
    for ok, message in checks:
        if not ok:
            raise ConfigError(message)


def _finite(*values: float) -> bool:
    return all(isinstance(v, (int, float)) and math.isfinite(v) for v in values)


def _turning_counts_ok(rows) -> bool:
    return all(
        len(row) == 3 and isinstance(row[0], str) and isinstance(row[1], str) and _finite(row[2]) and row[2] >= 0
        for row in rows
    )


@dataclass(frozen=True)
class VehicleConfig:
    """Geometry and limits of an autonomous vehicle (paper §4, MetaDrive's default car)."""

    length: float = 4.5
    """Bumper-to-bumper length [m]."""
    width: float = 1.85
    """Body width [m]."""
    wheelbase: float = 2.5
    """Distance between the axles [m]; the overhangs front and rear are equal."""
    max_speed: float = 8.3
    """Speed limit v_max [m/s]; the model never goes faster, nor backwards."""
    max_accel: float = 3.06
    """Largest acceleration [m/s^2]."""
    max_decel: float = 10.0
    """Largest braking deceleration, a positive number [m/s^2]."""
    max_steer_deg: float = 40.0
    """Largest front-wheel steering angle, either side [deg]."""

    def validate(self) -> "VehicleConfig":
        """Raise ConfigError naming the first impossible value; return self."""
        _check(
            [
                (
                    _finite(
                        self.length,
                        self.width,
                        self.wheelbase,
                        self.max_speed,
                        self.max_accel,
                        self.max_decel,
                        self.max_steer_deg,
                    ),
                    "vehicle: every value must be a finite number",
                ),
                (self.length > 0, f"vehicle.length = {self.length} m must be positive"),
                (self.width > 0, f"vehicle.width = {self.width} m must be positive"),
                (
                    0 < self.wheelbase < self.length,
                    f"vehicle.wheelbase = {self.wheelbase} m must lie between 0 and the length ({self.length} m)",
                ),
                (self.max_speed > 0, f"vehicle.max_speed = {self.max_speed} m/s must be positive"),
                (self.max_accel > 0, f"vehicle.max_accel = {self.max_accel} m/s^2 must be positive"),
                (self.max_decel > 0, f"vehicle.max_decel = {self.max_decel} m/s^2 must be positive"),
                (0 < self.max_steer_deg < 90, f"vehicle.max_steer_deg = {self.max_steer_deg} must lie in (0, 90) deg"),
            ]
        )
        return self

    @property
    def max_steer(self) -> float:
        """Largest steering angle [rad]."""
        return math.radians(self.max_steer_deg)

    @property
    def rear_overhang(self) -> float:
        """Rear bumper to rear axle [m]."""
        return 0.5 * (self.length - self.wheelbase)

    @property
    def rear_to_centre(self) -> float:
        """Rear axle to the centre of the body box [m]."""
        return 0.5 * self.length - self.rear_overhang

    @property
    def rear_to_front(self) -> float:
        """Rear axle to the front bumper (SUMO's reference point) [m]."""
        return self.length - self.rear_overhang


INTERACTIONS = ("predicted", "off")
"""Values of `[planner] interaction`."""


@dataclass(frozen=True)
class PlannerConfig:
    """The MLL Frenet lattice (paper §3.2, §4.1)."""

    horizon_steps: int = 30
    """Trajectory length H [primitive steps]; H + 1 samples including the start."""
    n_terminal_times: int = 17
    """N^t terminal times, evenly spaced in [t_min, t_max]."""
    t_min: float = 0.4
    """Shortest terminal time [s] (4 steps)."""
    t_max: float = 3.0
    """Longest terminal time [s] (30 steps)."""
    n_terminal_positions: int = 17
    """N^nu terminal longitudinal positions, evenly spaced in
    [min(v_f, v_b) t_min, max(v_f, v_b) t_max] ahead of the start [m]."""
    lane_width: float | None = None
    """w: lateral distance between lane centres [m]; None reads each lane's width from the network (3.5 m
    on the bundled networks, the paper's)."""
    lateral_t_min: float = 1.0
    """Shortest duration of the lateral move [s]: a candidate with terminal time T moves sideways over
    max(T, lateral_t_min) while its speed profile keeps T; the paper's lattice has one T for both
    (lateral_t_min <= t_min). Why and what it changes: README, Deviations from the paper."""
    max_lateral_accel: float | None = None
    """Target speeds are capped at each lane's speed limit from the network and, if set, where the
    reference path bends: v <= sqrt(max_lateral_accel / |kappa|) [m/s^2] (not in the paper; off by default,
    measured in the README's Deviations from the paper)."""
    footprint_clearance: float = 0.0
    """Least signed distance [m] from each body corner to the edge of the drivable area (lanes and junction
    areas) along a feasible plan: 0 keeps the corners on it, leaving the off-road check's tolerance for
    tracking errors; a negative value lets them that far off. At most 0: the distance table is exact only
    near the edge (cells wholly inside read as 1 m)."""
    curve_decel: float = 2.0
    """Deceleration [m/s^2] by which the speed cap falls ahead of a bend or a lower limit, so an AV slows
    down before it rather than in it."""
    interaction: str = "predicted"
    """"predicted": every candidate is checked over the horizon against the other AVs' shared plans and
    SUMO's vehicles' predicted boxes, and an AV without a safe plan brakes (`planning.interaction`; not in
    the paper); "off": the paper's MLL, which leaves the others to the HLL. A configuration saved without
    this key (an earlier version's) reads as "off"."""
    interaction_checks: int = 289
    """Most candidates of one AV considered per plan while others are near, cheapest first (289: all of
    the default lattice); an AV none of whose considered candidates is feasible and keeps clear brakes.
    Bounds the planner's work (README, Speed)."""
    interaction_margin: float = 0.3
    """[m] added to each half size of the others' predicted boxes."""
    clearance_distance: float = 1.0
    """[m] separation from a predicted box below which a candidate's cost grows."""
    clearance_weight: float = 10.0
    """Cost per m^2 of shortfall below `clearance_distance`, per sample (J's speed term costs 1 per
    (m/s)^2 per sample)."""

    def validate(self) -> "PlannerConfig":
        """Raise ConfigError naming the first unusable value; return self."""
        _check(
            [
                (_finite(self.t_min, self.t_max), "planner: t_min and t_max must be finite"),
                (self.horizon_steps >= 1, f"planner.horizon_steps = {self.horizon_steps} must be at least 1"),
                (self.n_terminal_times >= 1, f"planner.n_terminal_times = {self.n_terminal_times} must be at least 1"),
                (
                    self.n_terminal_positions >= 1,
                    f"planner.n_terminal_positions = {self.n_terminal_positions} must be at least 1",
                ),
                (
                    0 < self.t_min <= self.t_max,
                    f"planner: need 0 < t_min <= t_max, not {self.t_min} and {self.t_max} s",
                ),
                (
                    self.lane_width is None or (_finite(self.lane_width) and self.lane_width > 0),
                    f"planner.lane_width = {self.lane_width} m must be positive",
                ),
                (
                    _finite(self.lateral_t_min) and self.lateral_t_min >= 0,
                    f"planner.lateral_t_min = {self.lateral_t_min} s must be >= 0",
                ),
                (
                    self.max_lateral_accel is None or (_finite(self.max_lateral_accel) and self.max_lateral_accel > 0),
                    f"planner.max_lateral_accel = {self.max_lateral_accel} m/s^2 must be positive",
                ),
                (
                    _finite(self.footprint_clearance) and self.footprint_clearance <= 0,
                    f"planner.footprint_clearance = {self.footprint_clearance} m must be a finite number <= 0",
                ),
                (
                    _finite(self.curve_decel) and self.curve_decel > 0,
                    f"planner.curve_decel = {self.curve_decel} m/s^2 must be positive",
                ),
                (
                    self.interaction in INTERACTIONS,
                    f"planner.interaction = {self.interaction!r} must be one of {', '.join(INTERACTIONS)}",
                ),
                (
                    isinstance(self.interaction_checks, int) and self.interaction_checks >= 1,
                    f"planner.interaction_checks = {self.interaction_checks} must be a whole number >= 1",
                ),
                (
                    _finite(self.interaction_margin) and self.interaction_margin >= 0,
                    f"planner.interaction_margin = {self.interaction_margin} m must be >= 0",
                ),
                (
                    _finite(self.clearance_distance) and self.clearance_distance >= 0,
                    f"planner.clearance_distance = {self.clearance_distance} m must be >= 0",
                ),
                (
                    _finite(self.clearance_weight) and self.clearance_weight >= 0,
                    f"planner.clearance_weight = {self.clearance_weight} must be >= 0",
                ),
            ]
        )
        return self


@dataclass(frozen=True)
class TrackerConfig:
    """The LLL time-varying LQR (paper §3.3, §4.1); see control/lqr.py for the cost."""

    position_weight: float = 1000.0
    """Q entries of x and y [1/m^2]; the paper has 5 (`position_weight = 5.0` gives it). Why: README,
    Deviations from the paper."""
    heading_weight: float = 10000.0
    """Q entry of the heading [1/rad^2]; the paper has 7. Why: README, Deviations from the paper."""
    other_weight: float = 7.0
    """Q entries of the six other outputs (velocities, yaw rate, accelerations)."""
    steer_weight: float = 1000.0
    """R entry of steering [1/rad^2], on its deviation from the plan's nominal steering; the paper has 0.01.
    Why: README, Deviations from the paper."""
    input_weight: float = 0.01
    """R entry of acceleration [s^4/m^2], on its deviation from the plan's nominal acceleration (the
    paper's 0.01; README, Deviations from the paper)."""
    horizon_steps: int = 4
    """N^P: prediction and control horizon [primitive steps]."""
    iterations: int = 3
    """Re-linearisations about the latest rollout (iLQR passes); stops early once converged."""
    tolerance: float = 1e-4
    """Convergence: largest change of a control between passes [rad or m/s^2]."""

    def validate(self) -> "TrackerConfig":
        """Raise ConfigError naming the first unusable value; return self."""
        _check(
            [
                (
                    _finite(
                        self.position_weight,
                        self.heading_weight,
                        self.other_weight,
                        self.steer_weight,
                        self.input_weight,
                        self.tolerance,
                    ),
                    "tracker: weights and tolerance must be finite",
                ),
                (
                    min(self.position_weight, self.heading_weight, self.other_weight) >= 0,
                    "tracker: Q weights must be >= 0",
                ),
                (
                    self.input_weight > 0 and self.steer_weight > 0,
                    f"tracker: steer_weight = {self.steer_weight}, input_weight = {self.input_weight} must be "
                    "positive (R > 0)",
                ),
                (self.horizon_steps >= 1, f"tracker.horizon_steps = {self.horizon_steps} must be at least 1"),
                (self.iterations >= 1, f"tracker.iterations = {self.iterations} must be at least 1"),
                (self.tolerance >= 0, f"tracker.tolerance = {self.tolerance} must be >= 0"),
            ]
        )
        return self


@dataclass(frozen=True)
class SimConfig:
    """One co-simulation scenario: network, demand, horizon and checks."""

    net: str = "roundabout"
    """A bundled network name (`roundabout`, `intersection`) or a path to a SUMO .net.xml."""
    agents: int | None = None
    """AVs kept active at once; None takes the network's default (roundabout 40, intersection 30, else 30,
    at most what the routes' entry lanes hold)."""
    horizon: int = 1000
    """Insertion horizon [primitive steps]: AVs are inserted and re-inserted only during the first `horizon`
    steps; after that nobody new enters and the episode drains (MetaDrive's multi-agent protocol)."""
    av_max_steps: int = 1000
    """Steps an AV may drive after entering before it times out (TR) [primitive steps]; MetaDrive's
    per-vehicle horizon."""
    max_episode_steps: int | None = None
    """Hard cap on an episode's length [primitive steps]; None means 5 x horizon. AVs still driving at the cap
    time out."""
    drain: bool = True
    """After the horizon, run on until every AV has ended (evaluation). False cuts the episode at the
    horizon instead (training): AVs still driving are truncated with outcome `cut`, never terminated."""
    decision_interval: int = 4
    """D: primitive steps per planning interval. Every HLL decides on one shared clock, at the steps that
    are multiples of D, and AVs enter only at those steps."""
    step_length: float = 0.1
    """Primitive step [s]."""
    background: float = 0.0
    """SUMO-driven background traffic per entry [veh/h]; 0 as in the paper."""
    background_count: int = 0
    """SUMO-driven cars kept in the network at once (the mixed-traffic experiment: the total number of
    vehicles held, a share of them SUMO's): at reset they stand at distinct slots along the entry lanes
    beside the AVs', and each that leaves is replaced by a new one queued at an entry on a uniformly
    drawn route until the horizon. 0: none. Not together with `background` or `demand`."""
    demand: tuple[float, ...] = ()
    """Traffic demand as traffic engineers give it: vehicles per hour arriving on each approach (the
    network's entry edges in id order), AVs and SUMO's drivers together; one value for every approach or
    one per approach. The arrivals until the horizon are one seeded Poisson stream (`sim.arrivals`: the same
    vehicles on two layouts of one junction), each vehicle an AV with probability `av_share` (entering at
    the decision steps, when SUMO has room), else one of SUMO's drivers; nobody is re-inserted, and the
    episode drains until every vehicle has left or the cap, where the AVs still driving are unfinished.
    Empty (default): the paper's protocol, a constant number of AVs re-inserted as they end."""
    turning_counts: tuple[tuple[str, str, float], ...] = ()
    """A demand as a turning-count table instead of `demand`: (approach, movement, veh/h) rows, the approach
    a compass point (N, NE, E, ... from the entry's bearing) and the movement left, through, right or u
    (`sim.movements`), so that one table fits two layouts of one junction."""
    av_share: float = 1.0
    """Share of `demand` that are AVs, in [0, 1]; with `sumocfg` (and no `av_type`), the share of the
    scenario's passenger cars that become AVs (drawn per car at departure, seeded)."""
    sumocfg: str | None = None
    """A user's own SUMO scenario (`.sumocfg`): its network, demand, vehicle types, step length (a whole
    multiple of `step_length`) and traffic lights; AVs are taken over from its vehicles (`av_type` or
    `av_share`) instead of inserted by us (`takeover`). `net` is then its network; `max_episode_steps`
    bounds a run [our steps], else it runs until SUMO's demand or end time is done."""
    av_type: str | None = None
    """With `sumocfg`: the vType whose vehicles become AVs (else `av_share` of the passenger cars do)."""
    success_distance: float = 5.0
    """An AV succeeds when its rear axle is this close to the end of its route [m]."""
    offroad_tolerance: float = 0.1
    """A footprint corner may lie this far outside the lane and junction polygons before the AV is off-road
    [m]; it absorbs the polylines' discretisation."""
    spawn_gap: float = 12.0
    """Spacing of the reset placements along each entry lane, front to front [m]."""
    spawn_start: float = 10.0
    """Front-bumper position of the first reset placement on an entry lane [m from the lane start]."""
    backend: str = "libsumo"
    """`libsumo` (in-process, fast) or `traci` (socket; needed for the GUI)."""
    gui: bool = False
    """Run sumo-gui (through TraCI; needs a display)."""
    sumo_output: str | None = None
    """A folder for SUMO's own outputs of every episode: `seed<K>.fcd.xml` (every vehicle's pose each step,
    AVs included) and `seed<K>.tripinfo.xml` (trip statistics, AVs included: an AV arrives when we end
    it; one that ends in the episode's last step, and every vehicle still driving then, is written as an
    unfinished trip, arrival -1); with a demand also `seed<K>.arrivals.csv`, every vehicle of its stream
    (`sim.arrivals`). None writes nothing."""
    sumo_outputs: tuple[str, ...] = ("fcd", "tripinfo")
    """Which of SUMO's outputs `sumo_output` gets: `fcd`, `tripinfo`, `queue` (`seed<K>.queue.xml`: queues
    per approach edge every 60 s with their 95th percentile) and `ssm` (`seed<K>.ssm.xml`: SUMO's
    surrogate-safety device on every vehicle, conflicts with TTC < 1.5 s, DRAC > 3 m/s^2 or PET < 1.5 s)."""
    vehicle: VehicleConfig = field(default_factory=VehicleConfig)
    """The AV model."""

    def validate(self) -> "SimConfig":
        """Raise ConfigError naming the first unusable value (by its field name); return self."""
        self.vehicle.validate()
        _check(
            [
                (self.agents is None or self.agents >= 1, f"agents = {self.agents} must be at least 1"),
                (self.horizon >= 1, f"horizon = {self.horizon} must be at least 1 step"),
                (
                    _finite(self.step_length) and self.step_length > 0,
                    f"step_length = {self.step_length} must be positive",
                ),
                (
                    _finite(self.background) and self.background >= 0,
                    f"background = {self.background} must be >= 0 veh/h",
                ),
                (self.av_max_steps >= 1, f"av_max_steps = {self.av_max_steps} must be at least 1 step"),
                (
                    _finite(*self.demand) and all(rate >= 0 for rate in self.demand),
                    f"demand = {list(self.demand)} must be finite rates >= 0 veh/h",
                ),
                (_turning_counts_ok(self.turning_counts), "turning_counts: rows of (approach, movement, veh/h >= 0)"),
                (not (self.demand and self.turning_counts), "demand and turning_counts: give one"),
                (
                    _finite(self.av_share) and 0 <= self.av_share <= 1,
                    f"av_share = {self.av_share} must lie in [0, 1]",
                ),
                (
                    self.av_share == 1.0 or self.has_demand or self.sumocfg is not None,
                    "av_share needs a demand (--demand) or a scenario (--sumocfg)",
                ),
                (self.av_type is None or self.sumocfg is not None, "av_type needs a scenario (--sumocfg)"),
                (
                    self.sumocfg is None or not (self.has_demand or self.background or self.background_count),
                    "sumocfg: the scenario's demand is its own (not with demand, background or background_count)",
                ),
                (
                    self.background_count >= 0
                    and (self.background_count == 0 or not (self.background or self.has_demand)),
                    f"background_count = {self.background_count} must be >= 0 and not with background or demand",
                ),
                (
                    set(self.sumo_outputs) <= set(SUMO_OUTPUTS),
                    f"sumo_outputs = {list(self.sumo_outputs)}: each must be one of {', '.join(SUMO_OUTPUTS)}",
                ),
                (
                    not (self.has_demand and self.background > 0),
                    "background and demand: give one (with demand, SUMO's drivers are 1 - av_share of it)",
                ),
                (
                    self.max_episode_steps is None or self.max_episode_steps >= self.horizon or self.sumocfg,
                    f"max_episode_steps = {self.max_episode_steps} must be at least the horizon ({self.horizon})",
                ),
                (self.decision_interval >= 1, f"decision_interval = {self.decision_interval} must be at least 1 step"),
                (self.backend in ("libsumo", "traci"), f"backend must be libsumo or traci, not {self.backend!r}"),
                (
                    _finite(self.success_distance, self.offroad_tolerance, self.spawn_start, self.spawn_gap),
                    "success_distance, offroad_tolerance, spawn_start, spawn_gap must be finite",
                ),
                (self.success_distance >= 0, f"success_distance = {self.success_distance} m must be >= 0"),
                (self.offroad_tolerance >= 0, f"offroad_tolerance = {self.offroad_tolerance} m must be >= 0"),
                (
                    self.spawn_start >= self.vehicle.length,
                    f"spawn_start = {self.spawn_start} m must be at least the vehicle length ({self.vehicle.length} m)",
                ),
                (
                    self.spawn_gap > self.vehicle.length,
                    f"spawn_gap = {self.spawn_gap} m must exceed the vehicle length ({self.vehicle.length} m)",
                ),
            ]
        )
        return self

    @property
    def has_demand(self) -> bool:
        """Vehicles arrive as a demand (`demand` or `turning_counts`)."""
        return bool(self.demand or self.turning_counts)

    @property
    def episode_cap(self) -> int:
        """The hard cap on an episode's length [primitive steps]."""
        return self.max_episode_steps if self.max_episode_steps is not None else 5 * self.horizon

    @property
    def av_reach(self) -> float:
        """The farthest an AV can drive within its step limit at its speed limit [m]."""
        return self.vehicle.max_speed * self.av_max_steps * self.step_length


@dataclass(frozen=True)
class RewardConfig:
    """The individual reward of paper §3.1, per primitive step:
    r^I = c1 r^d + c2 r^s + c3 r^l + r^t, with r^d the progress along the AV's current lane [m],
    r^s = |v| / v_max and r^l = -|d_t - d_{t-1}| [m]; r^t is paid in the step an AV ends."""

    drive_weight: float = 0.2
    """c1, on the progress along the current lane [1/m]."""
    speed_weight: float = 0.2
    """c2, on the normalised speed."""
    lateral_weight: float = 0.2
    """c3, on the lateral move [1/m]."""
    success: float = 10.0
    """r^succ, reaching the end of the route."""
    offroad: float = -10.0
    """r^out, leaving the drivable area."""
    no_trajectory: float = -10.0
    """r^way, a waypoint without a valid trajectory."""
    collision: float = -10.0
    """r^coll, a collision."""

    def validate(self) -> "RewardConfig":
        """Raise ConfigError when a value is not a finite number; return self."""
        _check(
            [
                (_finite(getattr(self, f.name)), f"reward.{f.name} = {getattr(self, f.name)} must be finite")
                for f in dataclasses.fields(self)
            ]
        )
        return self


@dataclass(frozen=True)
class LearnerConfig:
    """The cooperative HLL learner (paper §3.1 and §4: TD3 with twin local critics and twin global critics on
    a Graph Attention Network). Where the paper is silent the values follow CleanRL's and Fujimoto's TD3."""

    method: str = "mach3"
    """`mach3` (GAT global critic, omega_G 0.6), `hrl-itd3` (no global critic), `mach3-nogat` (global critic
    on mean-pooled node features), `omega0`, `omega1` (the GAT critic with omega_G 0 or 1)."""
    gamma: float = 0.99
    """Discount per planning interval."""
    tau: float = 0.005
    """Target network update rate."""
    actor_lr: float = 1e-5
    """Actor learning rate (paper)."""
    critic_lr: float = 2e-5
    """Critic learning rate, local and global (paper)."""
    policy_noise: float = 0.2
    """Std of the target policy smoothing noise sigma (in macro-action units, [0, 1])."""
    noise_clip: float = 0.5
    """Clip of the smoothing noise."""
    policy_delay: int = 3
    """Critic updates per actor and target update."""
    hidden: int = 256
    """Hidden units of every MLP."""
    gat_heads: int = 1
    """Attention heads of each GAT layer (their outputs are averaged); the paper does not say (README,
    Deviations from the paper)."""
    exploration_noise: float = 0.05
    """Std of the Gaussian exploration noise on the actor's macro-actions, in macro-action units ([0, 1]):
    CleanRL's 0.1 of the half-range (README, Deviations from the paper)."""
    warmup_intervals: int = 250
    """Planning intervals of uniformly random macro-actions before the actor acts (and learning starts)."""
    buffer_intervals: int = 50_000
    """Planning intervals the replay buffer holds (each with all its slots)."""
    batch_intervals: int = 8
    """Intervals per critic update, with all their agents."""
    actor_pairs: int = 16
    """(interval, agent) pairs per actor update; each is one graph pass with only that agent's action
    replaced by the policy's (exact in expectation; timings in the README, Deviations from the paper)."""
    updates_per_interval: float = 1.0
    """Replay ratio: critic updates per collected planning interval."""
    guide: str = "none"
    """A scripted HLL (`yield` or `cruise`, or `none`) whose preferred macro-action is worked out at every
    decision and stored with the interval; with a guide the warm-up intervals are driven by it instead of
    by uniformly random macro-actions. Not in the paper (a deviation, see `guide_weight`)."""
    guide_weight: float = 0.0
    """Weight of the guide term of the actor loss (0: the paper's eq. 3). With a weight w > 0 the actor loss
    is -J / mean|J| + w mean[1{J(u_guide) > J(pi(o))} ||pi(o) - u_guide||^2], J = Q^I_1 + omega_G Q^G_1:
    eq. 3 scaled as in TD3+BC (Fujimoto and Gu 2021) plus behaviour cloning of the guide where the critics
    rate its macro-action higher than the actor's (the Q-filter of Nair et al. 2018, with `guide_filter`;
    without it, everywhere, as TD3+BC's w = 1 / 2.5), so the actor stays near the guide and leaves it
    where the critics have learned better."""
    guide_anneal_updates: int = 0
    """Critic updates over which the guide term's weight falls linearly from `guide_weight` to zero, counted
    from the first update (the critics' pre-training included); 0: it stays at `guide_weight`. So the
    actor leaves its teacher once the critics know better (not in the paper)."""
    guide_filter: bool = False
    """Clone the guide only where the critics rate its macro-action above the actor's (off by default:
    README, Deviations from the paper)."""
    shield: bool = False
    """The guide (`yield`) overrides the actor where it holds its AV back (queueing behind a vehicle, giving
    way at a junction, stopping for a light): there the AV takes the guide's macro-actions, in training and
    in `evaluate`; elsewhere the actor's. A shield (Alshiekh et al. 2018, "Safe reinforcement learning via
    shielding"): the actor decides how to drive where the rule lets it go. Not in the paper."""
    shield_approach: float = -1.0
    """With `shield`, the guide also drives every AV at most this long [s] from the next junction's entry on
    its route (distance / max(speed, 1 m/s)) or inside a junction: 0 those inside, < 0 none. Where the actor
    chose how to cross, two AVs that stopped in each other's way jammed the intersection (README, Deviations
    from the paper). Not in the paper."""
    clone_steps: int = 0
    """Pre-training at the end of the warm-up, before the actor drives: behaviour-cloning steps of the actor
    on the guide's macro-actions, each on every agent of `clone_intervals` sampled intervals (needs a
    guide; measured in the README, Deviations from the paper)."""
    clone_intervals: int = 8
    """Intervals per cloning step."""
    clone_lr: float = 1e-3
    """Learning rate of the cloning steps (Adam, the actor's optimiser)."""
    pretrain_updates: int = 0
    """Critic updates after the cloning, with the actor held (the critics learn the cloned actor's values
    before it drives)."""

    @property
    def omega_g(self) -> float:
        """omega_G, the weight of the global objective in the actor loss."""
        return {"mach3": 0.6, "mach3-nogat": 0.6, "omega0": 0.0, "omega1": 1.0, "hrl-itd3": 0.0}[self.method]

    @property
    def global_critic(self) -> str:
        """`gat`, `mean` or `none`."""
        return {"hrl-itd3": "none", "mach3-nogat": "mean"}.get(self.method, "gat")

    def validate(self) -> "LearnerConfig":
        """Raise ConfigError naming the first unusable value; return self."""
        _check(
            [
                (self.method in METHODS, f"learner.method must be one of {', '.join(METHODS)}, not {self.method!r}"),
                (
                    _finite(
                        self.gamma,
                        self.tau,
                        self.actor_lr,
                        self.critic_lr,
                        self.policy_noise,
                        self.noise_clip,
                        self.exploration_noise,
                        self.updates_per_interval,
                    ),
                    "learner: values must be finite",
                ),
                (0 < self.gamma <= 1 and 0 < self.tau <= 1, "learner: gamma and tau must lie in (0, 1]"),
                (self.actor_lr > 0 and self.critic_lr > 0, "learner: learning rates must be positive"),
                (self.policy_delay >= 1 and self.hidden >= 1 and self.gat_heads >= 1, "learner: sizes must be >= 1"),
                (
                    self.buffer_intervals >= self.batch_intervals >= 1,
                    "learner: need buffer_intervals >= batch_intervals >= 1",
                ),
                (self.actor_pairs >= 1 and self.warmup_intervals >= 0, "learner: actor_pairs >= 1, warmup >= 0"),
                (self.updates_per_interval > 0, "learner.updates_per_interval must be positive"),
                (min(self.policy_noise, self.noise_clip, self.exploration_noise) >= 0, "learner: noises must be >= 0"),
                (self.guide in GUIDES, f"learner.guide must be one of {', '.join(GUIDES)}, not {self.guide!r}"),
                (_finite(self.guide_weight) and self.guide_weight >= 0, "learner.guide_weight must be >= 0"),
                (self.guide_anneal_updates >= 0, "learner.guide_anneal_updates must be >= 0"),
                (
                    self.guide_weight == 0 or self.guide != "none",
                    "learner.guide_weight > 0 needs a learner.guide (yield or cruise)",
                ),
                (not self.shield or self.guide == "yield", 'learner.shield needs learner.guide = "yield"'),
                (
                    _finite(self.shield_approach) and (self.shield or self.shield_approach < 0),
                    "learner.shield_approach must be a number and needs learner.shield = true",
                ),
                (
                    self.clone_steps >= 0 and (self.clone_steps == 0 or self.guide != "none"),
                    "learner.clone_steps must be >= 0 and needs a learner.guide (yield or cruise)",
                ),
                (
                    self.pretrain_updates >= 0 and self.clone_intervals >= 1 and self.clone_lr > 0,
                    "learner: pretrain_updates >= 0, clone_intervals >= 1 and clone_lr > 0",
                ),
            ]
        )
        return self


SUMO_OUTPUTS = ("fcd", "tripinfo", "queue", "ssm")
"""SUMO's own outputs that `SimConfig.sumo_outputs` can name."""
METHODS = ("mach3", "hrl-itd3", "mach3-nogat", "omega0", "omega1")
"""Learning methods (the paper's MACH3, its HRL-ITD3 baseline and the ablations)."""
GUIDES = ("none", "yield", "cruise")
"""Scripted HLLs that can guide the learner (`LearnerConfig.guide`)."""


@dataclass(frozen=True)
class Config:
    """Everything a run is made of: scenario, planner, tracker, reward and learner. A TOML file fills it with
    the tables `[sim]` (and `[sim.vehicle]`), `[planner]`, `[tracker]`, `[reward]` and `[learner]`."""

    sim: SimConfig = field(default_factory=SimConfig)
    planner: PlannerConfig = field(default_factory=PlannerConfig)
    tracker: TrackerConfig = field(default_factory=TrackerConfig)
    reward: RewardConfig = field(default_factory=RewardConfig)
    learner: LearnerConfig = field(default_factory=LearnerConfig)

    def validate(self) -> "Config":
        """Raise ConfigError naming the first unusable value; return self."""
        self.sim.validate()
        self.planner.validate()
        self.tracker.validate()
        self.reward.validate()
        self.learner.validate()
        return self


TABLES = {
    "sim": SimConfig,
    "planner": PlannerConfig,
    "tracker": TrackerConfig,
    "reward": RewardConfig,
    "learner": LearnerConfig,
}
"""TOML tables and the dataclass each fills."""


def _from_dict(cls, values: dict[str, Any], where: str):
    """Build dataclass `cls` from a TOML table, rejecting unknown keys and values of the wrong type."""
    known = {f.name: f for f in dataclasses.fields(cls)}
    kwargs = {}
    for key, value in values.items():
        if key not in known:
            raise ConfigError(f"{where}: unknown key {key!r} (known: {', '.join(known)})")
        if key == "vehicle":
            if not isinstance(value, dict):
                raise ConfigError(f"{where}: 'vehicle' must be a table")
            value = _from_dict(VehicleConfig, value, f"{where}.vehicle")
        elif not _type_ok(value, known[key].type):
            raise ConfigError(f"{where}: {key} = {value!r} is not of type {known[key].type}")
        elif isinstance(value, list):
            value = tuple(float(v) if known[key].type.startswith("tuple[float") else v for v in value)
        kwargs[key] = value
    return cls(**kwargs)


def _type_ok(value: Any, annotation: str) -> bool:
    """Check a TOML value against a field annotation written as a string (postponed annotations)."""
    if isinstance(value, bool):
        return "bool" in annotation
    if annotation.startswith("tuple[float"):
        return isinstance(value, list | tuple) and all(
            isinstance(v, int | float) and not isinstance(v, bool) for v in value
        )
    if annotation.startswith("tuple[str"):
        return isinstance(value, list | tuple) and all(isinstance(v, str) for v in value)
    accepted = {"int": (int,), "float": (int, float), "str": (str,)}
    kinds = [k for k in accepted if k in annotation.replace("None", "").split(" | ")]
    if value is None:
        return "None" in annotation
    return any(isinstance(value, accepted[k]) for k in kinds)


def with_defaults(saved: dict, defaults: dict | None = None) -> dict:
    """A configuration written by an earlier version (a checkpoint's, a run's manifest), as
    `dataclasses.asdict` gives it, with the options added since at their defaults: a run resumes under a
    newer version as long as it leaves them there."""
    defaults = dataclasses.asdict(Config()) if defaults is None else defaults
    if isinstance(saved.get("planner"), dict) and "interaction" not in saved["planner"]:
        saved = {**saved, "planner": {**saved["planner"], "interaction": "off"}}  # what it ran with
    merged = dict(defaults)
    for key, value in saved.items():
        merged[key] = with_defaults(value, defaults[key]) if isinstance(value, dict) and key in defaults else value
    return merged


def load_config(path: str | Path, **sim_overrides: Any) -> Config:
    """Read a Config from a TOML file, then apply the non-None `sim_overrides` to its `[sim]` table.

    Every top-level entry must be one of the tables of TABLES; a misspelt table or key is an error, not
    ignored. A relative `net` path in the file is taken relative to the file's folder."""
    path = Path(path)
    try:
        data = tomllib.loads(path.read_text())
    except FileNotFoundError:
        raise ConfigError(f"{path}: no such file") from None
    except IsADirectoryError:
        raise ConfigError(f"{path}: is a folder, not a TOML file") from None
    except UnicodeDecodeError:
        raise ConfigError(f"{path}: not a text file (TOML expected)") from None
    except tomllib.TOMLDecodeError as error:
        raise ConfigError(f"{path}: not valid TOML ({error})") from None
    parts = {}
    for name, values in data.items():
        if name not in TABLES:
            raise ConfigError(f"{path}: unknown table [{name}] (known: {', '.join(f'[{t}]' for t in TABLES)})")
        if not isinstance(values, dict):
            raise ConfigError(f"{path}: {name} must be a table [{name}], not {values!r}")
        if name == "sim" and isinstance(values.get("net"), str) and values["net"].endswith(".xml"):
            net = Path(values["net"])
            values = {**values, "net": str(net if net.is_absolute() else path.parent / net)}
        parts[name] = _from_dict(TABLES[name], values, f"{path} [{name}]")
    config = Config(**parts)
    try:
        config.validate()
    except ConfigError as error:
        raise ConfigError(f"{path}: {error}") from None
    sim = dataclasses.replace(config.sim, **{k: v for k, v in sim_overrides.items() if v is not None})
    return dataclasses.replace(config, sim=sim).validate()
