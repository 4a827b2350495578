"""The co-simulation loop: N AVs moved by our vehicle model (or by SUMO) among SUMO's own traffic.

State is kept in arrays with a leading slot axis and an `active` mask; a slot holds one AV from SUMO's
insertion to its outcome, then the slot frees and a replacement AV is queued at an entry. Per step:

    our vehicle model -> moveToXY for every AV -> simulationStep -> insertions and background poses
    -> Frenet progress -> our checks (box collisions, off-road, success, time limit) -> outcomes
    -> finished AVs removed from SUMO, replacements queued

Episode protocol (MetaDrive's multi-agent envs, which the paper's tables use): AVs enter only during the
first `horizon` steps; after that nobody new enters and the episode runs on until every AV has ended
(`drain`), or at most `episode_cap` steps, when the AVs still driving time out. Every AV that entered ends
with exactly one outcome. Training may instead cut the episode at the horizon (`drain=False`): AVs still
driving then end with outcome `cut`, a truncation.

AVs enter only at decision steps (multiples of D), so every HLL decides on one shared clock and every
planning interval of an AV is D steps long (as MetaDrive spawns agents between env steps). SUMO still
decides whether there is room: queued AVs are offered to SUMO's insertion in the step that ends at a
decision step, and an AV SUMO could not insert then is withdrawn and offered again at the next one.

Only `sim.bridge` talks to SUMO.
"""

from __future__ import annotations

import collections
import tempfile
from pathlib import Path

import numba
import numpy as np
import shapely

from ..config import ConfigError, SimConfig
from ..geometry.collision import _sweep, corner, struck_from_behind
from .bridge import SumoBridge
from .netfile import internal_lane_node
from .network import Network, resolve_net
from .records import VehicleRecord
from .road import ROAD_BORDER, ROAD_INSIDE, road_kind
from .traffic import AV_TYPE, BACKGROUND_TYPE, Demand, Placement, approach_rates, route_files
from .vehicle import advance, from_sumo_angle, offset_along, wrap_angle

PARK_XY = (1e6, 1e6)
"""Where inactive slots wait, far outside any network [m]."""
_CHECK_OUTCOMES = {1: "collision", 2: "offroad", 3: "success", 4: "timeout"}
_NO_BACKGROUND = np.zeros((0, 5))


class CoSimulation:
    """N AVs on one SUMO network.

    Args:
        config: the scenario (validated here).
        sumo_driven: let SUMO's car-following and lane-change models drive the AVs (the `sumo` policy)
            instead of our vehicle model; the checks and records are the same.
        network: an already loaded Network (else read from `config.net`).
        bridge: the SUMO bridge to use (else one for `config.backend` and `config.gui`).
    """

    def __init__(
        self,
        config: SimConfig,
        sumo_driven: bool = False,
        network: Network | None = None,
        bridge: SumoBridge | None = None,
    ):
        self.config = config.validate()
        self.network = network or Network(resolve_net(config.net))
        self.sumo_driven = sumo_driven
        self.vehicle = config.vehicle
        self.demand = Demand(self.network, config.spawn_start, config.spawn_gap, config.vehicle.length)
        self.av_rates: dict[str, float] = {}
        """With a `demand`: AVs per hour arriving on each entry edge (else empty: the paper's protocol)."""
        background = self._size_slots(config)
        self._workdir = tempfile.TemporaryDirectory(prefix="mach3-sumo-")
        self.route_files = route_files(
            self.network, self.vehicle, background, Path(self._workdir.name), keep_type=config.background_count > 0
        )
        self._humans = 0
        """SUMO-driven cars of `background_count` added so far this episode (their ids count up)."""
        self.bridge = bridge or SumoBridge(config.backend, config.gui)
        n = self.n_agents
        self.active = np.zeros(n, dtype=bool)
        self.vehicle_id = np.full(n, "", dtype=object)
        self.route = np.zeros(n, dtype=np.int64)
        self._pose = np.zeros((4, n))
        self.x, self.y, self.heading, self.speed = self._pose  # rows of one block, updated in place
        """Rear-axle x, y [m], heading [rad] and speed [m/s] per slot."""
        self._controls = np.zeros((5, n))
        self.steer, self.accel, self._sum_steer_rate, self._sum_accel, self._sum_jerk = self._controls
        """Last applied steering [rad] and realised acceleration [m/s^2]; the comfort KPI sums of
        |steering rate| [rad/s], |acceleration| [m/s^2] and |jerk| [m/s^3] (rows of one block, in place)."""
        self.s, self.d = np.zeros(n), np.zeros(n)
        """Frenet coordinates of the rear axle on the AV's reference path [m]."""
        self.segment = np.zeros(n, dtype=np.int64)
        self.signalised = self.network.signalised
        """The network has traffic lights: every step each AV's next signal is read and obeyed."""
        self.stop_line = np.full(n, np.inf)
        """Per slot: the rear-axle arc length [m] the AV must stay behind (a red light's stop line, less
        STOP_MARGIN; a yellow one it can still stop for comfortably), inf when none."""
        self.signal_priority = np.zeros(n, dtype=bool)
        """Per slot: the next light shows a priority green (SUMO's G) for the AV's link."""
        self.signal_ahead = np.full(n, np.inf)
        self._signal_red = np.zeros(n, dtype=bool)
        self._signal_tls, self._signal_index = np.full(n, "", dtype=object), np.full(n, -1, dtype=np.int64)
        """Last reading per slot: distance from the front bumper to the next traffic light's stop line [m]
        (inf when none is ahead), whether it was red, and its link (light id, link index)."""
        self.red_runs = np.zeros(n, dtype=np.int64)
        """Stop lines each AV crossed on red this drive (SUMO does not flag a moved vehicle's)."""
        self.trip_stats = False
        """Background vehicles report their time loss and waiting time (`takeover`: SUMO's drivers' trips)."""
        self.keep_priority = self.network.has_minor_links
        """Some route enters a junction on a minor link: every SUMO step, an AV there gives way to SUMO's
        vehicles on the priority road (`_read_priority`)."""
        self.priority_runs = np.zeros(n, dtype=np.int64)
        """Junctions each AV entered from a minor link while it had to give way (to a SUMO vehicle on the
        priority road arriving within PRIORITY_GAP, or in the junction)."""
        self._must_yield = np.zeros(n, dtype=bool)
        self._yielding = np.zeros(n, dtype=bool)
        self._junction_distance = np.full(n, np.inf)
        """Last reading per slot: it had to give way, it was stopping for that, and its front bumper's
        distance to the next junction [m]."""
        self.entry_step = np.zeros(n, dtype=np.int64)
        self.steps = np.zeros(n, dtype=np.int64)
        v = self.vehicle
        self._drive_params = np.array(
            [config.step_length, v.wheelbase, v.max_speed, v.max_accel, v.max_decel, v.max_steer, v.rear_to_front]
        )
        """dt [s], wheelbase [m], max speed [m/s], max accel and decel [m/s^2], max steer [rad], rear axle to
        front bumper [m]: the drive kernel's constants."""
        self._road = self.network.road_area(config.offroad_tolerance)
        """Drivable area grown by the off-road tolerance, and its road grid."""
        grid = self._road[1]
        self._check_params = np.array(
            [v.rear_to_centre, 0.5 * v.length, 0.5 * v.width, config.av_max_steps, grid.x0, grid.y0]
        )
        """Rear axle to box centre, half length, half width [m], per-AV step limit [steps], road-grid origin
        x, y [m]: the check kernel's constants."""
        self.background: dict[str, tuple[float, float]] = {}
        """Background vehicle id -> (half length, half width) [m]."""
        self.background_pose = np.zeros((0, 4))
        """Background vehicles' box centre x, y [m], heading [rad] and speed [m/s], one row each."""
        self._success_s = self.network.paths.length - config.success_distance
        """Arc length at which an AV on each route succeeds [m]."""
        self._park(np.arange(n))
        self._unparked: list[int] = []
        """Slots whose AV ended in the last step: they keep its final pose until the next step parks them."""
        self.step_count = 0
        self._tell_sumo = True
        """The coming step ends with one of SUMO's: the AVs are moved there (always, but in `takeover`'s
        sub-steps)."""
        self.sumo_step_length = config.step_length
        """SUMO's step [s] (a whole multiple of ours in `takeover`)."""
        self.drain = config.drain
        """This episode drains after the horizon (else it is cut there); `reset` may choose per episode."""
        self.sumo_collision_reports = 0
        """Collisions SUMO itself reported with an AV involved this episode (a second opinion)."""
        self._rng = np.random.default_rng(0)
        self._next_id = 0
        self._finished: list[VehicleRecord] = []
        self._slot_of: dict[str, int] = {}
        self._pending_route: dict[str, int] = {}
        self._arrivals: collections.deque[tuple[int, Placement]] = collections.deque()
        """With a demand: AVs that have not arrived yet, or found no free slot, (arrival step, placement)."""
        self._waiting: dict[str, Placement] = {}
        """AVs queued for a slot and not yet inserted by SUMO, with where they enter."""
        self._offered: list[str] = []
        """Waiting AVs handed to SUMO's insertion for the step now running."""
        self._finished_slots: dict[str, int] = {}
        self.finished_slots: dict[str, int] = {}
        """Slot of each AV whose record the last `step()` returned; the slot keeps that AV's final pose
        until the next step."""

    def _size_slots(self, config: SimConfig) -> float | dict[str, float]:
        """Set `n_agents` (and `av_rates`) from the scenario, checked against what the entry lanes hold;
        return the background traffic [veh/h], for all entries or per entry edge."""
        capacity = self.demand.capacity
        if config.agents is not None and config.agents > capacity and not config.demand:
            raise ConfigError(
                f"agents = {config.agents} (--agents, or agents in [sim]): the entry lanes of {self.network.name} "
                f"hold at most {capacity} AVs"
            )
        background: float | dict[str, float] = config.background
        if config.demand:
            try:
                rates = approach_rates(self.network, config.demand)
            except ValueError as error:
                raise ConfigError(str(error)) from None
            self.av_rates = {entry: config.av_share * rate for entry, rate in rates.items()}
            background = {entry: (1.0 - config.av_share) * rate for entry, rate in rates.items()}
            # AVs come as they arrive: the slots only bound how many drive (or wait to enter) at once
            self.n_agents = config.agents or capacity
        else:
            self.n_agents = config.agents or min(self.network.default_agents, capacity)
        if not config.demand and self.n_agents + config.background_count > capacity:
            raise ConfigError(
                f"agents + background_count = {self.n_agents + config.background_count}: the entry lanes of "
                f"{self.network.name} hold at most {capacity} vehicles"
            )
        return background

    # -- episode ------------------------------------------------------------------------------------------
    def reset(self, seed: int, drain: bool | None = None) -> None:
        """Start (or reload) SUMO with `seed` and place the AVs: those SUMO inserted are active after this
        call, the others wait for the next decision step."""
        self.drain = self.config.drain if drain is None else drain
        self._rng = np.random.default_rng(seed)
        self.bridge.start(self.network.path, self.route_files, seed, self.config.step_length, self._outputs(seed))
        self._clear_episode()
        if self.av_rates:
            duration = self.config.horizon * self.config.step_length
            self._arrivals.extend(self.demand.arrivals(self.av_rates, duration, self.config.step_length, self._rng))
            self._admit(0)
        else:
            placements = self.demand.reset_placements(self.n_agents + self.config.background_count, self._rng)
            for placement in placements[: self.n_agents]:
                self._queue(placement)
            self._humans = 0
            for placement in placements[self.n_agents :]:  # the AVs' placements are those without humans
                self._add_human(placement)
        self._offer()
        self.bridge.step()
        self._sync_with_sumo()
        self._withdraw()
        if not self._entry_at(self._next_decision_step()):
            self._drop_waiting()

    def _clear_episode(self) -> None:
        """Forget the last episode: every slot free and parked, no background, counters at zero."""
        self.active[:] = False
        self._park(np.arange(self.n_agents))
        self._unparked = []
        self.vehicle_id[:] = ""
        self.background.clear()
        self.background_pose = np.zeros((0, 4))
        self.step_count = 0
        self.sumo_collision_reports = 0
        self._next_id = 0
        self._slot_of.clear()
        self._pending_route.clear()
        self._waiting.clear()
        self._finished, self._finished_slots, self.finished_slots = [], {}, {}
        self._arrivals.clear()

    def _outputs(self, seed: int) -> list[str]:
        """SUMO's output options for episode `seed` (`sumo_output`, `sumo_outputs`; none without a folder)."""
        if self.config.sumo_output is None:
            return []
        folder, kinds = Path(self.config.sumo_output), self.config.sumo_outputs
        options = []
        if "fcd" in kinds:
            options += ["--fcd-output", str(folder / f"seed{seed}.fcd.xml")]
        if "tripinfo" in kinds:
            # the AVs that end in an episode's last step are removed after it, when SUMO has moved on
            options += ["--tripinfo-output", str(folder / f"seed{seed}.tripinfo.xml")]
            options += ["--tripinfo-output.write-unfinished", "true"]
        if "queue" in kinds:
            options += ["--queue-output", str(folder / f"seed{seed}.queue.xml")]
            options += ["--queue-output.aggregation", "60", "--queue-output.percentile", "95"]
        if "ssm" in kinds:
            options += ["--device.ssm.probability", "1", "--device.ssm.measures", "TTC DRAC PET"]
            options += [
                "--device.ssm.thresholds",
                "1.5 3.0 1.5",
                "--device.ssm.file",
                str(folder / f"seed{seed}.ssm.xml"),
            ]
        return options

    @property
    def done(self) -> bool:
        """The episode is over: the hard cap is reached, or (cut) the horizon, or (drain) every AV that
        entered has ended and nobody can enter any more."""
        config = self.config
        if self.step_count >= config.episode_cap:
            return True
        if self.step_count < config.horizon:
            return False
        return not self.drain or not (self.active.any() or self._waiting or self._arrivals)

    @property
    def draining(self) -> bool:
        """Past the insertion horizon: nobody new enters."""
        return self.step_count >= self.config.horizon

    def step(self, steer: np.ndarray | None = None, accel: np.ndarray | None = None) -> list[VehicleRecord]:
        """One primitive step with per-slot steering [rad] and acceleration [m/s^2] (ignored for
        SUMO-driven AVs and for inactive slots); returns the records of the AVs that finished in it."""
        moved = self.active.copy()
        if self._unparked:  # AVs that finished last step kept their pose until now
            self._park(np.array(self._unparked))
            self._unparked = []
        if not self.sumo_driven and moved.any():
            self._drive(moved, steer, accel)
        if self._entry_at(self.step_count + 1):
            self._admit(self.step_count + 1)
            self._offer()
        self.bridge.step()
        self.step_count += 1
        self._sync_with_sumo(moved)
        if self._offered:
            self._withdraw()
        if self.signalised:
            self._read_signals()
        if self.keep_priority:
            self._read_priority()
        self._check()
        if (self._waiting or self._arrivals) and not self._entry_at(self._next_decision_step()):
            self._drop_waiting()
        if self.step_count >= self.config.horizon and self.active.any() and self.done:
            cut = not self.drain and self.step_count < self.config.episode_cap
            self._end_all("cut" if cut else "timeout")
        finished, self._finished = self._finished, []
        self.finished_slots, self._finished_slots = self._finished_slots, {}
        return finished

    def view(self, slots: np.ndarray) -> "WorldView":
        """A read-only view of this co-simulation for HLLs deciding for `slots`."""
        return WorldView(self, slots)

    def slot_of(self, vehicle_id: str) -> int | None:
        """The slot of an AV that is driving or queued for insertion (None otherwise)."""
        return self._slot_of.get(vehicle_id)

    def terminate(self, slots: np.ndarray, outcome: str) -> None:
        """End active AVs now with `outcome` (the planner found no valid trajectory, say); their records
        come back from the next `step()`."""
        for k in np.asarray(slots).tolist():
            if self.active[k]:
                self._finish(int(k), outcome)

    def close(self) -> None:
        """Stop SUMO and drop the run's temporary files."""
        self.bridge.close()
        self._workdir.cleanup()

    # -- geometry helpers ----------------------------------------------------------------------------------
    def box_centres(self) -> np.ndarray:
        """(N, 2) body-box centres of every slot [m]."""
        return offset_along(self.x, self.y, self.heading, self.vehicle.rear_to_centre)

    # -- internals -----------------------------------------------------------------------------------------
    # Every slot is computed every step (arrays of N, no gathers); an inactive slot is parked far outside
    # the network, 20 m from the next one, so it never collides, and its results are masked out.
    def _park(self, k: np.ndarray) -> None:
        self.x[k] = PARK_XY[0] + 20.0 * np.asarray(k)
        self.y[k] = PARK_XY[1]
        self.speed[k] = 0.0

    def _drive(self, active: np.ndarray, steer: np.ndarray, accel: np.ndarray) -> None:
        """Our vehicle model moves the AVs (one compiled pass: model, control records, moveToXY's inputs);
        SUMO is told where they are."""
        idx, lane, sumo_lane, front, angle = _drive_kernel(
            self._pose,
            np.ascontiguousarray(steer, dtype=np.float64),
            np.ascontiguousarray(accel, dtype=np.float64),
            active,
            self._drive_params,
            self._controls,
            self.steps,
            self.s,
            self.route,
            self.network.lane_start,
            self.network.hint_lane,
            self.network.hint_lanes,
            self.network.hint_width,
            self.d,
        )
        # moveToXY's map matching is told the route's edge under the front bumper and the lane of that edge
        # under the AV (so SUMO's drivers see an AV that changed lanes in its new lane), and SUMO is told the
        # AV's true speed and acceleration (else it derives them from the moved distance along its lanes).
        if not self._tell_sumo:  # a sub-step between two of SUMO's (`takeover`): SUMO hears at the last
            return
        edge = self.network.hint_edge[self.route[idx], lane].tolist()
        self.bridge.move_to_xy(
            self.vehicle_id[idx].tolist(), edge, sumo_lane, front, angle, self.speed[idx], self.accel[idx]
        )

    def _record_controls(self, active, steer, accel, prev_steer, prev_accel) -> None:
        """Store the applied controls of the active slots and add them to the comfort KPI sums."""
        dt = self.config.step_length
        prev_steer, prev_accel = np.array(prev_steer), np.array(prev_accel)  # they may be our own rows
        self.steer[:] = np.where(active, steer, self.steer)
        self.accel[:] = np.where(active, accel, self.accel)
        self.steps += active
        has_prev = active & (self.steps >= 2)
        self._sum_accel += np.where(active, np.abs(accel), 0.0)
        self._sum_steer_rate += np.where(has_prev, np.abs(steer - prev_steer) / dt, 0.0)
        self._sum_jerk += np.where(has_prev, np.abs(accel - prev_accel) / dt, 0.0)

    def _sync_with_sumo(self, moved: np.ndarray | None = None) -> None:
        """Take over newly inserted AVs, track background traffic, read SUMO-driven poses."""
        for vid in self.bridge.arrived:
            if self.background.pop(vid, None) is not None and vid.startswith(HUMAN_PREFIX) and not self.draining:
                self._add_human(self.demand.reinsertion(self._rng))  # the number of SUMO's cars is held
            k = self._slot_of.get(vid)
            if k is not None and self.active[k]:  # only SUMO-driven AVs arrive on their own
                self._finish(k, "success", in_sumo=False)
        for vid in self.bridge.departed:
            k = self._slot_of.get(vid)
            if k is None:
                length, width = self.bridge.subscribe_pose(vid, trip=self.trip_stats)
                self.background[vid] = (0.5 * length, 0.5 * width)
            else:
                self._enter(k)
        poses = self.bridge.poses()
        if self.background:
            rows = np.array([poses[vid] for vid in self.background])
            half_length = np.array([h for h, _ in self.background.values()])
            heading = from_sumo_angle(rows[:, 2])
            centre = offset_along(rows[:, 0], rows[:, 1], heading, -half_length)
            self.background_pose = np.column_stack([centre, heading, rows[:, 3]])
        elif len(self.background_pose):
            self.background_pose = np.zeros((0, 4))
        if self.sumo_driven and moved is not None:
            self._read_sumo_driven(np.flatnonzero(moved & self.active), poses)
        self.s, self.d, self.segment = self.network.paths.project(self.route, self.x, self.y, self.segment)

    def _read_sumo_driven(self, idx: np.ndarray, poses: dict) -> None:
        """Pose, speed and acceleration from SUMO; steering estimated from the yaw change."""
        if not len(idx):
            return
        rows = np.array([poses[vid] for vid in self.vehicle_id[idx]])
        heading = from_sumo_angle(rows[:, 2])
        rear = offset_along(rows[:, 0], rows[:, 1], heading, -self.vehicle.rear_to_front)
        distance = np.hypot(rear[:, 0] - self.x[idx], rear[:, 1] - self.y[idx])
        yaw = wrap_angle(heading - self.heading[idx])
        steer = np.full(len(self.x), 0.0)
        accel = np.full(len(self.x), 0.0)
        steer[idx] = np.where(
            distance > 1e-3, np.arctan2(self.vehicle.wheelbase * yaw, np.maximum(distance, 1e-3)), self.steer[idx]
        )
        accel[idx] = rows[:, 4]
        self.x[idx], self.y[idx], self.heading[idx], self.speed[idx] = rear[:, 0], rear[:, 1], heading, rows[:, 3]
        mask = np.zeros(len(self.x), dtype=bool)
        mask[idx] = True
        self._record_controls(mask, steer, accel, self.steer, self.accel)

    def _read_signals(self) -> None:
        """Each active AV's next traffic light: the stop line to obey (red; yellow when it can still stop at
        COMFORT_DECEL) and whether it crossed one on red in this step (the line it had ahead is gone, was
        red at the last reading, when it was within this step's reach, and is red still: a light that
        turned green during the step lets a car waiting at the line go, as SUMO's drivers do at 1 s steps)."""
        active = np.flatnonzero(self.active)
        self.stop_line[:] = np.inf
        self.signal_priority[:] = False
        if not len(active):
            return
        distance, states, links = self.bridge.next_signals(self.vehicle_id[active].tolist())
        red = np.array([state in RED for state in states], dtype=bool)
        yellow = np.array([state in YELLOW for state in states], dtype=bool)
        speed = self.speed[active]
        passed = np.isfinite(self.signal_ahead[active]) & (distance > self.signal_ahead[active] + 1.0)
        reach = speed * self.sumo_step_length + 1.0
        crossed = np.flatnonzero(passed & self._signal_red[active] & (self.signal_ahead[active] <= reach))
        if len(crossed):
            slots = active[crossed]
            still = self.bridge.signal_states(
                list(zip(self._signal_tls[slots], self._signal_index[slots], strict=True))
            )
            self.red_runs[slots] += np.array([state in RED for state in still], dtype=np.int64)
        stoppable = distance >= speed**2 / (2.0 * COMFORT_DECEL)
        obey = red | (yellow & stoppable)
        self.stop_line[active] = np.where(obey, self.s[active] + distance - STOP_MARGIN, np.inf)
        self.signal_ahead[active], self._signal_red[active] = distance, red
        self._signal_tls[active] = [tls for tls, _ in links]
        self._signal_index[active] = [index for _, index in links]
        self.signal_priority[active] = np.array([state == "G" for state in states], dtype=bool)

    def _read_priority(self) -> None:
        """Each active AV approaching a junction on a minor link gives way to SUMO's vehicles on the links
        that SUMO's right-of-way table puts before its own (the priority road, a roundabout's ring going
        past the entry): while one of them reaches the junction within PRIORITY_GAP, or a SUMO vehicle is
        in it on a crossing link, the junction's entry is the AV's stop line. An AV that meets the
        obligation too close to stop comfortably, or that has taken a gap and is moving into the junction,
        goes on. An AV that enters while such a vehicle is less than PRIORITY_CONFLICT from the junction
        counts a priority violation. AV-AV negotiation stays the HLL's."""
        if not self.signalised:
            self.stop_line[:] = np.inf
        active = np.flatnonzero(self.active)
        if not self.background:  # nobody to give way to (our own protocol without SUMO's drivers): no cost
            self._must_yield[:] = self._yielding[:] = False
            self._junction_distance[:] = 0.0  # no entry counts until a reading with SUMO's drivers
            return
        if not len(active):
            return
        s_front = self.s[active] + self.vehicle.rear_to_front
        distance, minor = self.network.next_junction(self.route[active], s_front)
        speed = self.speed[active]
        braking = speed**2 / (2.0 * COMFORT_DECEL)
        entered = minor & (distance <= 0.0) & (self._junction_distance[active] > 0.0)
        watch = minor & (distance > 0.0) & (distance < braking + PRIORITY_LOOKAHEAD)
        self._junction_distance[active] = distance
        approach, inside = np.full(len(active), np.inf), np.zeros(len(active), dtype=bool)
        asked = watch | entered
        if asked.any():
            lanes = self.network.next_junction_lane(self.route[active[asked]], s_front[asked])
            arrival = self._priority_arrivals(set(lanes.tolist()))
            approach[asked] = [arrival.get(lane, (np.inf, False))[0] for lane in lanes]
            inside[asked] = [arrival.get(lane, (np.inf, False))[1] for lane in lanes]
        self.priority_runs[active] += entered & (approach < PRIORITY_CONFLICT)
        # one that took a gap (no obligation at the last reading) and is within its braking distance plus a
        # car's length goes on, as does one that meets the obligation too close to stop comfortably; one
        # already stopping for it keeps stopping (its plan may brake harder than COMFORT_DECEL near the line)
        taken = ~self._must_yield[active] & (distance < braking + self.vehicle.length)
        must = watch & ((approach < PRIORITY_GAP) | inside) & ~taken
        obey = must & ((distance >= braking) | self._yielding[active])
        self._must_yield[active], self._yielding[active] = must, obey
        line = np.where(obey, self.s[active] + distance - STOP_MARGIN, np.inf)
        self.stop_line[active] = np.minimum(self.stop_line[active], line)

    def _priority_arrivals(self, lanes: set[str]) -> dict[str, tuple[float, bool]]:
        """Per AV link into a junction (its internal lane, of `lanes`): the soonest a SUMO vehicle on a link
        it must give way to reaches the junction [s] (at its speed; SUMO's right-of-way table, so a car
        leaving a roundabout at this entry does not count), and whether a SUMO vehicle is in the junction
        on a link that crosses it; from SUMO's next links of the vehicles within PRIORITY_RADIUS of it."""
        nodes = {internal_lane_node(lane) for lane in lanes}
        centres = np.array([self.network.net.getNode(node).getCoord()[:2] for node in nodes])
        gap = np.linalg.norm(self.background_pose[:, None, :2] - centres[None, :, :], axis=2).min(axis=1)
        ids = [vid for vid, near in zip(self.background, gap < PRIORITY_RADIUS, strict=True) if near]
        speeds = {vid: float(self.background_pose[k, 3]) for k, vid in enumerate(self.background)}
        arrival = dict.fromkeys(lanes, (np.inf, False))
        for vid, (lane, position, internal) in zip(ids, self.bridge.approaches(ids), strict=True):
            if lane.startswith(":"):
                for mine in lanes:
                    if self.network.crosses(mine, lane):
                        arrival[mine] = (arrival[mine][0], True)
            elif internal:
                time = (self.network.net.getLane(lane).getLength() - position) / max(speeds[vid], 0.1)
                for mine in lanes:
                    if time < arrival[mine][0] and self.network.gives_way(mine, internal):
                        arrival[mine] = (time, arrival[mine][1])
        return arrival

    def _enter(self, k: int) -> None:
        """SUMO inserted the AV of slot k: start tracking it from SUMO's pose."""
        vid = self.vehicle_id[k]
        self._waiting.pop(vid, None)
        self.route[k] = self._pending_route.pop(vid)
        x, y, angle, speed = self.bridge.pose(vid)
        heading = float(from_sumo_angle(angle))
        rear = offset_along(np.array([x]), np.array([y]), np.array([heading]), -self.vehicle.rear_to_front)[0]
        self.x[k], self.y[k], self.heading[k], self.speed[k] = rear[0], rear[1], heading, speed
        self.steer[k] = self.accel[k] = 0.0
        self.steps[k] = 0
        self._sum_steer_rate[k] = self._sum_accel[k] = self._sum_jerk[k] = 0.0
        self.entry_step[k] = self.step_count
        self.red_runs[k] = 0
        self.priority_runs[k], self._junction_distance[k] = 0, np.inf
        self._must_yield[k] = self._yielding[k] = False
        self.signal_ahead[k], self._signal_red[k], self.stop_line[k] = np.inf, False, np.inf
        frenet = self.network.paths.to_frenet(self.route[k : k + 1], rear[None, :])
        self.s[k], self.d[k], self.segment[k] = frenet.s[0], frenet.d[0], frenet.segment[0]
        self.active[k] = True
        if self.sumo_driven:
            self.bridge.subscribe_pose(vid)

    def _check(self) -> None:
        """Our own checks on the active AVs; each finishing AV gets exactly one outcome, the first that
        applies of collision, off-road, success, timeout."""
        active = self.active
        if not active.any():
            return
        n = len(active)
        area, grid = self._road
        if self.background:  # rows: centre x, y [m], heading [rad], half length, half width [m]
            background = np.column_stack([self.background_pose[:, :3], np.array(list(self.background.values()))])
        else:
            background = _NO_BACKGROUND
        partner, corners, kinds, code, border_corners = _check_kernel(
            self._pose,
            active,
            self._check_params,
            background,
            grid.kinds,
            grid.fine_index,
            grid.fine,
            self.s,
            self._success_s,
            self.route,
            self.steps,
        )
        if border_corners:  # the few corners near the road's edge get shapely's exact answer
            border = kinds == ROAD_BORDER
            on_road = kinds == ROAD_INSIDE
            points = corners[border]
            on_road[border] = shapely.contains_xy(area, points[:, 0], points[:, 1])
            code = _outcome_codes(
                partner >= 0,
                on_road.all(axis=1),
                active,
                self.s,
                self._success_s,
                self.route,
                self.steps,
                self.config.av_max_steps,
            )
        reports = self.bridge.collisions()
        if reports:
            self.sumo_collision_reports += sum(a in self._slot_of or b in self._slot_of for a, b in reports)
        ended = np.flatnonzero(code)
        hit = {int(k): self._vehicle_at(int(partner[k]), n) for k in ended if code[k] == 1}
        for k in ended.tolist():
            rear_ended = bool(code[k] == 1 and partner[k] >= n) and self._struck_from_behind(k, int(partner[k]) - n)
            self._finish(k, _CHECK_OUTCOMES[code[k]], hit=hit.get(k, ("", "")), rear_ended=rear_ended)

    def _struck_from_behind(self, k: int, j: int) -> bool:
        """Did background vehicle j run into AV slot k from behind?"""
        centre = self.box_centres()[k]
        return bool(
            struck_from_behind(
                centre,
                self.heading[k : k + 1],
                self.background_pose[j, :2],
                self.background_pose[j, 2:3],
                self.vehicle.width,
            )[0]
        )

    def _vehicle_at(self, index: int, n: int) -> tuple[str, str]:
        """(id, kind) of row `index` of the collision check: AV slots first, then background vehicles."""
        if index < n:
            return str(self.vehicle_id[index]), "av"
        return list(self.background)[index - n], "background"

    def _finish(
        self, k: int, outcome: str, in_sumo: bool = True, hit: tuple[str, str] = ("", ""), rear_ended: bool = False
    ) -> None:
        """Close slot k with `outcome` (and, for a collision, the id and kind of the vehicle hit and whether
        it ran into the AV from behind), take the AV out of SUMO and queue a replacement."""
        self._finished.append(self._record(k, outcome, hit, rear_ended))
        self._finished_slots[str(self.vehicle_id[k])] = k
        self._unparked.append(k)
        self.active[k] = False  # the slot keeps the final pose (for a last observation) until the next step
        vid = self.vehicle_id[k]
        if in_sumo:
            self.bridge.remove_vehicle(vid)
        del self._slot_of[vid]
        self.vehicle_id[k] = ""
        if not self.av_rates and self._entry_at(self._next_decision_step()):
            self._queue(self.demand.reinsertion(self._rng), slot=k)

    def _end_all(self, outcome: str) -> None:
        for k in np.flatnonzero(self.active).tolist():
            self._finished.append(self._record(k, outcome))
            self._finished_slots[str(self.vehicle_id[k])] = k
            self._unparked.append(k)
        self.active[:] = False

    def _record(self, k: int, outcome: str, hit: tuple[str, str] = ("", ""), rear_ended: bool = False) -> VehicleRecord:
        steps = int(self.steps[k])
        centre = offset_along(
            self.x[k : k + 1], self.y[k : k + 1], self.heading[k : k + 1], self.vehicle.rear_to_centre
        )[0]
        return VehicleRecord(
            vehicle_id=str(self.vehicle_id[k]),
            route=self.network.routes[self.route[k]].id,
            entry_step=int(self.entry_step[k]),
            end_step=self.step_count,
            outcome=outcome,
            steps=self.step_count - int(self.entry_step[k]),
            distance=float(self.s[k]),
            # an AV that drove fewer than two steps has no rates: it is left out of the comfort means
            mean_abs_steer_rate=float(self._sum_steer_rate[k] / (steps - 1)) if steps > 1 else np.nan,
            mean_abs_accel=float(self._sum_accel[k] / steps) if steps > 1 else np.nan,
            mean_abs_jerk=float(self._sum_jerk[k] / (steps - 1)) if steps > 1 else np.nan,
            collided_with=hit[0],
            collided_with_kind=hit[1],
            rear_ended=rear_ended,
            end_x=float(centre[0]),
            end_y=float(centre[1]),
            red_light_runs=int(self.red_runs[k]),
            priority_violations=int(self.priority_runs[k]),
        )

    def _queue(self, placement: Placement, slot: int | None = None) -> None:
        """Queue a new AV for SUMO's insertion at the next decision step; it takes a free slot now and
        becomes active once inserted."""
        if slot is None:
            slot = int(np.flatnonzero(self.vehicle_id == "")[0])
        vid = f"av{self._next_id}"
        self._next_id += 1
        self.vehicle_id[slot] = vid
        self._pending_route[vid] = placement.route  # the slot keeps its finished AV's route until insertion
        self._slot_of[vid] = slot
        self._waiting[vid] = placement

    def _entry_at(self, step: int) -> bool:
        """AVs may enter at episode step `step`: a decision step within the insertion horizon."""
        return step % self.config.decision_interval == 0 and step < self.config.horizon

    def _next_decision_step(self) -> int:
        interval = self.config.decision_interval
        return (self.step_count // interval + 1) * interval

    def _offer(self) -> None:
        """Hand every waiting AV to SUMO's insertion for the coming step."""
        for vid, placement in self._waiting.items():
            self.bridge.add_vehicle(
                vid, self.network.routes[placement.route].id, AV_TYPE, placement.lane, placement.pos, placement.speed
            )
        self._offered = list(self._waiting)

    def _withdraw(self) -> None:
        """Take back the offered AVs SUMO found no room for: they wait for the next decision step."""
        for vid in self._offered:
            if vid in self._waiting:
                self.bridge.remove_vehicle(vid)
        self._offered = []

    def _add_human(self, placement: Placement) -> None:
        """Queue one SUMO-driven car of `background_count` (SUMO inserts it when there is room)."""
        route = self.network.routes[placement.route].id
        self.bridge.add_vehicle(
            f"{HUMAN_PREFIX}{self._humans}", route, BACKGROUND_TYPE, placement.lane, placement.pos, placement.speed
        )
        self._humans += 1

    def _admit(self, step: int) -> None:
        """Queue the AVs of the demand that have arrived by episode step `step`, as far as slots are free
        (the others wait, in arrival order, for a slot)."""
        free = int(np.count_nonzero(self.vehicle_id == ""))
        while self._arrivals and self._arrivals[0][0] <= step and free:
            self._queue(self._arrivals.popleft()[1])
            free -= 1

    def _drop_waiting(self) -> None:
        """Past the last entry step: the AVs still waiting never enter (and are never counted)."""
        self._arrivals.clear()
        for vid in self._waiting:
            k = self._slot_of.pop(vid)
            self.vehicle_id[k] = ""
            self._pending_route.pop(vid)
        self._waiting.clear()


RED = frozenset("rRu")
"""SUMO link states an AV must stop for (red; red-yellow)."""
YELLOW = frozenset("yY")
"""SUMO link states an AV stops for when it can do so comfortably."""
COMFORT_DECEL = 3.0
"""Deceleration [m/s^2] up to which an AV stops for a yellow light (beyond it, it goes on)."""
STOP_MARGIN = 0.5
"""An AV stops with its front bumper this far [m] behind a stop line."""
PRIORITY_GAP = 4.0
"""An AV on a minor link gives way while a SUMO vehicle on the priority road reaches the junction within
this time [s] (at its present speed), or is in it."""
PRIORITY_CONFLICT = 2.0
"""An AV that enters a junction from a minor link while a SUMO vehicle on the priority road is less than this
from it [s] counts a priority violation (that vehicle must brake for it)."""
PRIORITY_LOOKAHEAD = 15.0
"""An AV starts to look for priority traffic this far [m] beyond its comfortable stopping distance."""
PRIORITY_RADIUS = 80.0
"""SUMO vehicles within this distance [m] of the junction are asked which link they approach."""
HUMAN_PREFIX = "human"
"""Id prefix of the SUMO-driven cars of `background_count` (`human0`, `human1`, ...)."""


class WorldView:
    """What an HLL may read of the co-simulation, read-only: the slot arrays (`active`, `x`, `y`, `heading`,
    `speed`, `steer`, `accel`, `s`, `d`, `route`), body-box centres, background vehicles, the network and
    the vehicle model. `slots` are the slots the HLL decides for. The arrays are views of the live state,
    valid for the decision at hand (the simulation moves on in place)."""

    _ARRAYS = (
        "active", "x", "y", "heading", "speed", "steer", "accel", "s", "d", "route", "background_pose", "stop_line",
        "signal_ahead", "signal_priority",
    )  # fmt: skip

    def __init__(self, sim: CoSimulation, slots: np.ndarray):
        self._sim = sim
        self.slots = _read_only(np.asarray(slots, dtype=np.int64))
        self.network = sim.network
        self.vehicle = sim.vehicle
        self.step_count = sim.step_count

    def __getattr__(self, name: str) -> np.ndarray:
        if name in WorldView._ARRAYS:
            return _read_only(getattr(self._sim, name))
        raise AttributeError(name)

    @property
    def background(self) -> dict[str, tuple[float, float]]:
        """Background vehicle id -> (half length, half width) [m] (a copy)."""
        return dict(self._sim.background)

    def box_centres(self) -> np.ndarray:
        """(N, 2) body-box centres of every slot [m]."""
        return _read_only(self._sim.box_centres())

    @property
    def signalised(self) -> bool:
        """The network has traffic lights."""
        return self._sim.signalised


def _read_only(array: np.ndarray) -> np.ndarray:
    view = array.view()
    view.flags.writeable = False
    return view


@numba.njit(cache=True)
def _drive_kernel(
    pose, steer, accel, active, params, controls, steps, s, route, lane_start, hint_lane, hint_lanes, hint_width, d
):
    """One step of every slot's kinematic bicycle (inputs clipped; inactive slots get no acceleration), in
    place; for the active slots, the applied controls and the comfort KPI sums (`_record_controls`), the
    route lane under the front bumper (from `s` before the step), its SUMO lane index, and the front-bumper
    position and SUMO angle after the step (`vehicle.to_sumo_angle`). Returns (active slots, their lane on
    the route, SUMO lane index, (M, 2) front bumpers [m], SUMO angles [deg])."""
    x, y, heading, speed = pose[0], pose[1], pose[2], pose[3]
    steer_state, accel_state = controls[0], controls[1]
    sum_steer_rate, sum_accel, sum_jerk = controls[2], controls[3], controls[4]
    dt, wheelbase, max_speed, max_accel = params[0], params[1], params[2], params[3]
    max_decel, max_steer, rear_to_front = params[4], params[5], params[6]
    n = len(x)
    count = 0
    for i in range(n):
        count += active[i]
    idx = np.empty(count, dtype=np.int64)
    lane = np.empty(count, dtype=np.int64)
    sumo_lane = np.empty(count, dtype=np.int64)
    front = np.empty((count, 2))
    angle = np.empty(count)
    j = 0
    for i in range(n):
        delta = min(max(steer[i], -max_steer), max_steer)
        a = min(max(accel[i] if active[i] else 0.0, -max_decel), max_accel)
        nx, ny, nh, nv = advance(x[i], y[i], heading[i], speed[i], delta, a, dt, wheelbase, max_speed)
        realised = (nv - speed[i]) / dt
        x[i], y[i], heading[i], speed[i] = nx, ny, (nh + np.pi) % (2.0 * np.pi) - np.pi, nv
        if not active[i]:
            continue
        previous_steer, previous_accel = steer_state[i], accel_state[i]
        steer_state[i], accel_state[i] = delta, realised
        steps[i] += 1
        sum_accel[i] += abs(realised)
        if steps[i] >= 2:
            sum_steer_rate[i] += abs(delta - previous_steer) / dt
            sum_jerk[i] += abs(realised - previous_accel) / dt
        ahead = s[i] + rear_to_front
        k = -1
        for start in lane_start[route[i]]:
            k += start <= ahead
        beside = int(np.round(d[i] / hint_width[route[i], k]))  # lanes left of the path's (d before the step)
        sumo_lane[j] = min(max(hint_lane[route[i], k] + beside, 0), hint_lanes[route[i], k] - 1)
        idx[j], lane[j] = i, k
        front[j, 0] = x[i] + rear_to_front * np.cos(heading[i])
        front[j, 1] = y[i] + rear_to_front * np.sin(heading[i])
        angle[j] = (90.0 - heading[i] * (180.0 / np.pi)) % 360.0
        j += 1
    return idx, lane, sumo_lane, front, angle


@numba.njit(cache=True)
def _outcome_codes(collided, on_road, active, s, success_s, route, steps, max_steps):
    """Per slot, the first outcome that applies: 1 collision, 2 off-road, 3 success (s past the route's
    success arc length), 4 timeout (past `max_steps`); 0 still driving or inactive."""
    code = np.zeros(len(active), dtype=np.int64)
    for i in range(len(active)):
        if not active[i]:
            continue
        if collided[i]:
            code[i] = 1
        elif not on_road[i]:
            code[i] = 2
        elif s[i] >= success_s[route[i]]:
            code[i] = 3
        elif steps[i] >= max_steps:
            code[i] = 4
    return code


@numba.njit(cache=True)
def _check_kernel(pose, active, params, background, kinds, fine_index, fine, s, success_s, route, steps):
    """Our collision and off-road checks in one compiled pass. Boxes: every slot's body (centre
    `rear_to_centre` ahead of the rear axle; parked slots are far away), then the background vehicles.
    Returns, per box, the index of a box it overlaps (-1 if none; `geometry.collision` sort and sweep);
    for the active slots the four corners (`geometry.collision.corner`) with the kind of road-grid cell under each
    (`sim.network`; 0 for inactive slots); the outcome codes (`_outcome_codes`) if the corners in border
    cells were off the road, and the number of such corners (then the caller decides them exactly)."""
    x, y, heading = pose[0], pose[1], pose[2]
    rear_to_centre, half_length, half_width, max_steps = params[0], params[1], params[2], params[3]
    x0, y0 = params[4], params[5]
    bg_x, bg_y, bg_heading = background[:, 0], background[:, 1], background[:, 2]
    bg_half_length, bg_half_width = background[:, 3], background[:, 4]
    n, m = len(x), len(bg_x)
    cx, cy = np.empty(n + m), np.empty(n + m)
    box_heading, box_length, box_width = np.empty(n + m), np.empty(n + m), np.empty(n + m)
    for i in range(n):
        cx[i] = x[i] + rear_to_centre * np.cos(heading[i])
        cy[i] = y[i] + rear_to_centre * np.sin(heading[i])
        box_heading[i], box_length[i], box_width[i] = heading[i], half_length, half_width
    for j in range(m):
        cx[n + j], cy[n + j] = bg_x[j], bg_y[j]
        box_heading[n + j], box_length[n + j], box_width[n + j] = bg_heading[j], bg_half_length[j], bg_half_width[j]
    partner = np.full(n + m, -1, dtype=np.int64)
    pairs = _sweep(cx, cy, box_heading, box_length, box_width)
    for k in range(len(pairs)):  # as numpy's partner[a] = b, then partner[b] = a: the last pair wins
        partner[pairs[k, 0]] = pairs[k, 1]
    for k in range(len(pairs)):
        partner[pairs[k, 1]] = pairs[k, 0]
    corners = np.zeros((n, 4, 2))
    cell = np.zeros((n, 4), dtype=np.int8)
    for i in range(n):
        if not active[i]:
            continue
        cos, sin = np.cos(heading[i]), np.sin(heading[i])
        for c in range(4):
            px, py = corner(cx[i], cy[i], cos, sin, half_length, half_width, c)
            corners[i, c, 0], corners[i, c, 1] = px, py
            cell[i, c] = road_kind(kinds, fine_index, fine, x0, y0, px, py)
    on_road = np.ones(n, dtype=np.bool_)
    border_corners = 0
    for i in range(n):
        for c in range(4):
            on_road[i] &= cell[i, c] == ROAD_INSIDE
            border_corners += cell[i, c] == ROAD_BORDER
    code = _outcome_codes(partner >= 0, on_road, active, s, success_s, route, steps, max_steps)
    return partner, corners, cell, code, border_corners
