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

The parts: the slot table (`slots`, which CoSimulation extends), the entry queue (`entry`), the traffic
lights (`signals`) and the priority rule (`priority`) each AV obeys, and the compiled passes (`kernels`).
Only `sim.bridge` talks to SUMO.
"""

from __future__ import annotations

import tempfile
from pathlib import Path

import numpy as np
import pandas as pd

from ..config import ConfigError, SimConfig
from ..geometry.collision import strikes, struck_from_behind
from .arrivals import ARRIVAL_COLUMNS, demand_rates, draw_arrivals, place
from .bridge import SumoBridge
from .checks import NO_BACKGROUND, Checks
from .entry import HUMAN_PREFIX, EntryQueue
from .keepclear import KeepClear
from .kernels import CHECK_OUTCOMES, DriveLimits, drive_kernel
from .network import Network, resolve_net
from .outputs import output_options, write_arrivals
from .priority import Priority
from .records import VehicleRecord
from .signals import Signals
from .slots import STANDSTILL_SPEED, SlotTable
from .traffic import Demand, route_files
from .vehicle import from_sumo_angle, offset_along
from .view import WorldView


class CoSimulation(SlotTable):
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
        self.network.check_fits(config.vehicle)
        self.sumo_driven = sumo_driven
        self.demand = Demand(self.network, config.spawn_start, config.spawn_gap, config.vehicle.length)
        self.demand_rates: dict[tuple[str, str], float] = {}
        """With a demand: veh/h per (approach, movement) (`sim.arrivals`; else empty: the paper's protocol)."""
        self.arrivals = pd.DataFrame(columns=ARRIVAL_COLUMNS)
        """With a demand: this episode's vehicles (`sim.arrivals.place`), AVs and SUMO's drivers."""
        background = self._size_slots(config)
        super().__init__(self.n_agents, config.vehicle)
        self._workdir = tempfile.TemporaryDirectory(prefix="mach3-sumo-")
        keep_type = config.background_count > 0 or config.has_demand  # SUMO's drivers' vType, flows or not
        self.route_files = route_files(self.network, self.vehicle, background, Path(self._workdir.name), keep_type)
        self.bridge = bridge or SumoBridge(config.backend, config.gui)
        # with a demand, an AV that arrived before the horizon enters when it finds room, until the cap
        entry_until = config.episode_cap if config.has_demand else config.horizon
        self.entry = EntryQueue(self, self.network, self.bridge, config.decision_interval, entry_until)
        self.signals = Signals(self.n_agents, self.bridge)
        self.priority = Priority(self.n_agents, self.network, self.vehicle, self.bridge)
        self.keep_clear = KeepClear(self.n_agents, self.network, self.vehicle, self.bridge)
        self.signalised = self.network.signalised
        """The network has traffic lights: every step each AV's next signal is read and obeyed."""
        self.keep_priority = self.network.has_minor_links or self.signalised
        """Some route enters a junction on a minor link, or a light may show a minor green: every SUMO step,
        an AV there gives way to SUMO's vehicles on the priority road (`Priority`)."""
        self.trip_stats = False
        """Background vehicles report their time loss and waiting time (`takeover`: SUMO's drivers' trips)."""
        self._drive_limits = DriveLimits.of(self.vehicle, config.step_length)
        self.checks = Checks(self.network, config)
        self.background: dict[str, tuple[float, float]] = {}
        self.background_route: dict[str, int] = {}
        """Background vehicle -> the network route its SUMO route is (-1: none of them)."""
        self.background_accel = np.zeros(0)
        """(B,) the background vehicles' accelerations [m/s^2], in `background_pose`'s order."""
        """Background vehicle id -> (half length, half width) [m]."""
        self.background_pose = np.zeros((0, 4))
        """Background vehicles' box centre x, y [m], heading [rad] and speed [m/s], one row each."""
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
        self._finished: list[VehicleRecord] = []
        self._finished_slots: dict[str, int] = {}
        self.finished_slots: dict[str, int] = {}
        """Slot of each AV whose record the last `step()` returned; the slot keeps that AV's final pose
        until the next step."""

    def _size_slots(self, config: SimConfig) -> float | dict[str, float]:
        """Set `n_agents` (and `demand_rates`) from the scenario, checked against what the entry lanes hold;
        return the background traffic [veh/h], for all entries or per entry edge."""
        capacity = self.demand.capacity
        if config.agents is not None and config.agents > capacity and not config.has_demand:
            raise ConfigError(
                f"agents = {config.agents} (--agents, or agents in [sim]): the entry lanes of {self.network.name} "
                f"hold at most {capacity} AVs"
            )
        background: float | dict[str, float] = config.background
        if config.has_demand:
            try:
                self.demand_rates = demand_rates(self.network, config.demand, config.turning_counts)
            except ValueError as error:
                raise ConfigError(str(error)) from None
            # AVs come as they arrive: the slots only bound how many drive (or wait to enter) at once
            self.n_agents = config.agents or capacity
        else:
            self.n_agents = config.agents or min(self.network.default_agents, capacity)
        if not config.has_demand and self.n_agents + config.background_count > capacity:
            raise ConfigError(
                f"agents + background_count = {self.n_agents + config.background_count}: the entry lanes of "
                f"{self.network.name} hold at most {capacity} vehicles"
            )
        return background

    # -- what the layers above read -------------------------------------------------------------------------
    @property
    def signal_ahead(self) -> np.ndarray:
        """Per slot: distance from the front bumper to the next traffic light's stop line [m] (inf when none
        is ahead), at the last reading."""
        return self.signals.ahead

    @property
    def signal_priority(self) -> np.ndarray:
        """Per slot: the next light shows a priority green (SUMO's G) for the AV's link."""
        return self.signals.priority_green

    @property
    def red_runs(self) -> np.ndarray:
        """Per slot: stop lines the AV crossed on red this drive (SUMO does not flag a moved vehicle's)."""
        return self.signals.red_runs

    @property
    def priority_runs(self) -> np.ndarray:
        """Per slot: junctions the AV entered from a minor link while it had to give way."""
        return self.priority.runs

    # -- episode ------------------------------------------------------------------------------------------
    def reset(self, seed: int, drain: bool | None = None) -> None:
        """Start (or reload) SUMO with `seed` and place the AVs: those SUMO inserted are active after this
        call, the others wait for the next decision step."""
        self.drain = self.config.drain if drain is None else drain
        self._rng = np.random.default_rng(seed)
        self.bridge.start(
            self.network.path, self.route_files, seed, self.config.step_length, output_options(self.config, seed)
        )
        self._clear_episode()
        if self.demand_rates:
            duration = self.config.horizon * self.config.step_length
            self.arrivals = place(draw_arrivals(self.demand_rates, duration, seed), self.network, self.config.av_share)
            self.entry.schedule(self.arrivals, self.config.step_length)
            write_arrivals(self.config, seed, self.arrivals)
            self.entry.admit(0)
        else:
            placements = self.demand.reset_placements(self.n_agents + self.config.background_count, self._rng)
            for placement in placements[: self.n_agents]:
                self.entry.queue(placement)
            self.entry.add_humans(placements[self.n_agents :])  # the AVs' placements are those without humans
        self.entry.offer()
        self.bridge.step()
        self._sync_with_sumo()
        self.entry.withdraw()
        if not self.entry.open_after(self.step_count):
            self.entry.drop_waiting()

    def _clear_episode(self) -> None:
        """Forget the last episode: every slot free and parked, no background, counters at zero."""
        self.clear_slots()
        self.background.clear()
        self.background_route.clear()
        self.background_pose = np.zeros((0, 4))
        self.background_accel = np.zeros(0)
        self.step_count = 0
        self.sumo_collision_reports = 0
        self.entry.clear()
        self._finished, self._finished_slots, self.finished_slots = [], {}, {}

    @property
    def done(self) -> bool:
        """The episode is over: the hard cap is reached, or (cut) the horizon, or (drain) every AV that
        entered has ended and nobody can enter any more (with a demand: and SUMO's drivers have left)."""
        config = self.config
        if self.step_count >= config.episode_cap:
            return True
        if self.step_count < config.horizon:
            return False
        if not self.drain or self.active.any() or self.entry.pending:
            return not self.drain
        return not config.has_demand or self.bridge.remaining_vehicles() == 0

    @property
    def draining(self) -> bool:
        """Past the insertion horizon: nobody new enters."""
        return self.step_count >= self.config.horizon

    def step(self, steer: np.ndarray | None = None, accel: np.ndarray | None = None) -> list[VehicleRecord]:
        """One primitive step with per-slot steering [rad] and acceleration [m/s^2] (ignored for
        SUMO-driven AVs and for inactive slots); returns the records of the AVs that finished in it."""
        moved = self.active.copy()
        self.park_ended()  # AVs that finished last step kept their pose until now
        if not self.sumo_driven and moved.any():
            self._drive(moved, steer, accel)
        if self.entry.entry_at(self.step_count + 1):
            self.entry.admit(self.step_count + 1)
            self.entry.offer()
        self.bridge.step()
        self.step_count += 1
        self._sync_with_sumo(moved)
        self._track_junctions()
        self.entry.withdraw()
        self._read_rules()
        self._check()
        if self.entry.pending and not self.entry.open_after(self.step_count):
            self.entry.drop_waiting()
        if self.step_count >= self.config.horizon and self.active.any() and self.done:
            cut = not self.drain and self.step_count < self.config.episode_cap
            # a demand's vehicles still driving at the cap have not failed: the run stopped (UR)
            self._end_all("cut" if cut else "unfinished" if self.config.has_demand else "timeout")
        return self._hand_over_finished()

    def _hand_over_finished(self) -> list[VehicleRecord]:
        """The records of the AVs that ended in this step (and their slots, in `finished_slots`)."""
        finished, self._finished = self._finished, []
        self.finished_slots, self._finished_slots = self._finished_slots, {}
        return finished

    def view(self, slots: np.ndarray) -> WorldView:
        """A read-only view of this co-simulation for HLLs deciding for `slots`."""
        return WorldView(self, slots)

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

    # -- internals -----------------------------------------------------------------------------------------
    def _drive(self, active: np.ndarray, steer: np.ndarray, accel: np.ndarray) -> None:
        """Our vehicle model moves the AVs (one compiled pass: model, control records, moveToXY's inputs);
        SUMO is told where they are."""
        idx, lane, sumo_lane, front, angle = drive_kernel(
            self._pose,
            np.ascontiguousarray(steer, dtype=np.float64),
            np.ascontiguousarray(accel, dtype=np.float64),
            active,
            self._drive_limits,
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

    def _sync_with_sumo(self, moved: np.ndarray | None = None) -> None:
        """Take over newly inserted AVs, track background traffic, read SUMO-driven poses."""
        for vid in self.bridge.arrived:
            self.background_route.pop(vid, None)
            if self.background.pop(vid, None) is not None and vid.startswith(HUMAN_PREFIX) and not self.draining:
                self.entry.add_human(self.demand.reinsertion(self._rng))  # the number of SUMO's cars is held
            k = self.slot_of(vid)
            if k is not None and self.active[k]:  # only SUMO-driven AVs arrive on their own
                self._finish(k, "success", in_sumo=False)
        for vid in self.bridge.departed:
            k = self.slot_of(vid)
            if k is None:
                length, width = self.bridge.subscribe_pose(vid, trip=self.trip_stats)
                self.background[vid] = (0.5 * length, 0.5 * width)
                self.background_route[vid] = self.network.route_of_edges.get(self.bridge.route_of(vid), -1)
            else:
                self._enter(k)
        poses = self.bridge.poses()
        self._read_background(poses)
        if self.sumo_driven and moved is not None:
            self.read_sumo_driven(np.flatnonzero(moved & self.active), poses, self.config.step_length)
        self.s, self.d, self.segment = self.network.paths.project(self.route, self.x, self.y, self.segment)

    def _read_background(self, poses: dict) -> None:
        """The background vehicles' box centres, headings and speeds from SUMO's front-bumper poses."""
        if self.background:
            rows = np.array([poses[vid] for vid in self.background])
            half_length = np.array([h for h, _ in self.background.values()])
            heading = from_sumo_angle(rows[:, 2])
            centre = offset_along(rows[:, 0], rows[:, 1], heading, -half_length)
            self.background_pose = np.column_stack([centre, heading, rows[:, 3]])
            self.background_accel = rows[:, 4]
        elif len(self.background_pose):
            self.background_pose, self.background_accel = np.zeros((0, 4)), np.zeros(0)

    def _read_rules(self) -> None:
        """After a SUMO step: each active AV's stop line, from its next traffic light (`Signals`), the
        priority rule (`Priority`) and the lane past its next junction (`KeepClear`), the nearest."""
        active = np.flatnonzero(self.active)
        speed, s, route = self.speed[active], self.s[active], self.route[active]
        if self.signalised:
            ids = self.vehicle_id[active].tolist()
            self.signals.read(active, ids, speed, s, self.sumo_step_length, self.stop_line)
        else:
            self.stop_line[:] = np.inf  # no light wrote this step's
        junction = self.network.next_junction(route, s + self.vehicle.rear_to_front)
        if self.keep_priority:
            pose, green = self.background_pose, (self.signals.minor_green[active], self.signals.ahead[active])
            self.priority.read(active, route, s, speed, self.background, pose, self.stop_line, junction, green)
        self.keep_clear.read(active, route, s, speed, self.stop_line, junction[0])

    def _enter(self, k: int) -> None:
        """SUMO inserted the AV of slot k: start tracking it from SUMO's pose."""
        vid = self.vehicle_id[k]
        self.route[k] = self.entry.entered(vid)
        x, y, angle, speed = self.bridge.pose(vid)
        heading = float(from_sumo_angle(angle))
        rear = offset_along(np.array([x]), np.array([y]), np.array([heading]), -self.vehicle.rear_to_front)[0]
        self.start(k, rear, heading, speed, self.step_count)
        self.signals.enter(k)
        self.priority.enter(k)
        self.keep_clear.enter(k)
        frenet = self.network.paths.to_frenet(self.route[k : k + 1], rear[None, :])
        self.s[k], self.d[k], self.segment[k] = frenet.s[0], frenet.d[0], frenet.segment[0]
        self.active[k] = True
        if self.sumo_driven:
            self.bridge.subscribe_pose(vid)

    def _check(self) -> None:
        """Our own checks on the active AVs (`Checks`); each finishing AV gets exactly one outcome, the first
        that applies of collision, off-road, success, timeout."""
        active = self.active
        if not active.any():
            return
        n = len(active)
        if self.background:  # rows: centre x, y [m], heading [rad], half length, half width [m]
            background = np.column_stack([self.background_pose[:, :3], np.array(list(self.background.values()))])
        else:
            background = NO_BACKGROUND
        code, partner = self.checks.outcomes(self._pose, active, background, self.s, self.route, self.steps)
        reports = self.bridge.collisions()
        if reports:
            self.sumo_collision_reports += sum(self.holds(a) or self.holds(b) for a, b in reports)
        ended = np.flatnonzero(code)
        hit = {int(k): self._vehicle_at(int(partner[k]), n) for k in ended if code[k] == 1}
        for k in ended.tolist():
            rear_ended = bool(code[k] == 1 and partner[k] >= n) and self._struck_from_behind(k, int(partner[k]) - n)
            at_fault = bool(code[k] == 1) and self._at_fault(k, int(partner[k]), n)
            self._finish(k, CHECK_OUTCOMES[code[k]], hit=hit.get(k, ("", "")), rear_ended=rear_ended, at_fault=at_fault)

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

    def _track_junctions(self) -> None:
        """After a step: the standstills of AVs inside a junction (`junction_wait`), looked up for the
        standing AVs only (few, most steps: a per-step cost of the co-simulation)."""
        inside = np.zeros(len(self.active), dtype=bool)
        standing = np.flatnonzero(self.active & (self.speed < STANDSTILL_SPEED))
        if len(standing):
            inside[standing] = self.network.distance_to_junction(self.route[standing], self.s[standing]) == 0.0
        self.track_junction_waits(inside, self.config.step_length)

    def _at_fault(self, k: int, index: int, n: int) -> bool:
        """Was AV slot k at fault in its collision with row `index` of the check (`VehicleRecord.at_fault`)?"""
        centres = self.box_centres()
        if index < n:
            other, other_heading = centres[index], self.heading[index : index + 1]
        else:
            other, other_heading = self.background_pose[index - n, :2], self.background_pose[index - n, 2:3]
        broke_a_rule = self.red_runs[k] > 0 or self.priority_runs[k] > 0
        return bool(broke_a_rule or strikes(centres[k], self.heading[k : k + 1], other, other_heading)[0])

    def _vehicle_at(self, index: int, n: int) -> tuple[str, str]:
        """(id, kind) of row `index` of the collision check: AV slots first, then background vehicles."""
        if index < n:
            return str(self.vehicle_id[index]), "av"
        return list(self.background)[index - n], "background"

    def _finish(
        self,
        k: int,
        outcome: str,
        in_sumo: bool = True,
        hit: tuple[str, str] = ("", ""),
        rear_ended: bool = False,
        at_fault: bool = False,
    ) -> None:
        """Close slot k with `outcome` (and, for a collision, the id and kind of the vehicle hit, whether it
        ran into the AV from behind and whether the AV was at fault), take the AV out of SUMO and queue a
        replacement."""
        self._close_record(k, self._record(k, outcome, hit, rear_ended, at_fault))
        if in_sumo:
            self.bridge.remove_vehicle(self.vehicle_id[k])
        self.release(k)
        if not self.demand_rates and self.entry.open_after(self.step_count):
            self.entry.queue(self.demand.reinsertion(self._rng), slot=k)

    def _close_record(self, k: int, record: VehicleRecord) -> None:
        """Slot k's AV ended with `record`: it is handed over after this step, and the slot keeps its final
        pose (for a last observation) until the next step."""
        self._finished.append(record)
        self._finished_slots[str(self.vehicle_id[k])] = k
        self.keep_final_pose(k)
        self.active[k] = False

    def _end_all(self, outcome: str) -> None:
        """End every active AV now with `outcome`: the episode is over (`timeout`, `cut` at the horizon, or
        `unfinished` when a scenario of the user's ends)."""
        for k in np.flatnonzero(self.active).tolist():
            self._close_record(k, self._record(k, outcome))

    def _record(
        self, k: int, outcome: str, hit: tuple[str, str] = ("", ""), rear_ended: bool = False, at_fault: bool = False
    ) -> VehicleRecord:
        centre = offset_along(
            self.x[k : k + 1], self.y[k : k + 1], self.heading[k : k + 1], self.vehicle.rear_to_centre
        )[0]
        steer_rate, accel, jerk = self.comfort_means(k)
        return VehicleRecord(
            vehicle_id=str(self.vehicle_id[k]),
            route=self.network.routes[self.route[k]].id,
            entry_step=int(self.entry_step[k]),
            end_step=self.step_count,
            outcome=outcome,
            steps=self.step_count - int(self.entry_step[k]),
            distance=float(self.s[k]),
            mean_abs_steer_rate=steer_rate,
            mean_abs_accel=accel,
            mean_abs_jerk=jerk,
            collided_with=hit[0],
            collided_with_kind=hit[1],
            rear_ended=rear_ended,
            end_x=float(centre[0]),
            end_y=float(centre[1]),
            red_light_runs=int(self.red_runs[k]),
            priority_violations=int(self.priority_runs[k]),
            junction_standstill=float(self.junction_wait_max[k]),
            at_fault=at_fault,
        )
