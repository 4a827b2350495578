"""The co-simulation loop: N AVs moved by our vehicle model (or by SUMO) among SUMO's own traffic.

State is kept in arrays with a leading slot axis and an `active` mask; a slot holds one AV from SUMO's
insertion to its outcome, then the slot frees and a replacement AV is queued at an entry. Per step:

    our vehicle model -> moveToXY for every AV -> simulationStep -> insertions and background poses
    -> Frenet progress -> our checks (box collisions, off-road, success, time limit) -> outcomes
    -> finished AVs removed from SUMO, replacements queued

Only `sim.bridge` talks to SUMO.
"""

from __future__ import annotations

import tempfile
from pathlib import Path

import numpy as np

from .config import SimConfig
from .geometry.collision import box_corners, overlapping_pairs
from .kpi import VehicleRecord
from .sim.bridge import SumoBridge
from .sim.network import Network, resolve_net
from .sim.traffic import AV_TYPE, Demand, route_files
from .vehicle import bicycle_step, from_sumo_angle, offset_along, to_sumo_angle, wrap_angle


class CoSimulation:
    """N AVs on one SUMO network.

    Args:
        config: the scenario (validated here).
        sumo_driven: let SUMO's car-following and lane-change models drive the AVs (the `sumo` policy)
            instead of our vehicle model; the checks and records are the same.
        network: an already loaded Network (else read from `config.net`).
        bridge: the SUMO bridge to use (else one for `config.backend` and `config.gui`).
    """

    def __init__(self, config: SimConfig, sumo_driven: bool = False, network: Network | None = None,
                 bridge: SumoBridge | None = None):
        self.config = config.validate()
        self.network = network or Network(resolve_net(config.net))
        self.sumo_driven = sumo_driven
        self.vehicle = config.vehicle
        self.n_agents = config.agents or self.network.default_agents
        self.demand = Demand(self.network, config.spawn_start, config.spawn_gap)
        self._workdir = tempfile.TemporaryDirectory(prefix="mach3-sumo-")
        self.route_files = route_files(self.network, self.vehicle, config.background, Path(self._workdir.name))
        self.bridge = bridge or SumoBridge(config.backend, config.gui)
        n = self.n_agents
        self.active = np.zeros(n, dtype=bool)
        self.vehicle_id = np.full(n, "", dtype=object)
        self.route = np.zeros(n, dtype=np.int64)
        self.x, self.y, self.heading, self.speed = (np.zeros(n) for _ in range(4))
        self.steer, self.accel = np.zeros(n), np.zeros(n)
        """Last applied steering [rad] and realised acceleration [m/s^2]."""
        self.s, self.d = np.zeros(n), np.zeros(n)
        """Frenet coordinates of the rear axle on the AV's reference path [m]."""
        self.segment = np.zeros(n, dtype=np.int64)
        self.entry_step = np.zeros(n, dtype=np.int64)
        self.steps = np.zeros(n, dtype=np.int64)
        self._sum_steer_rate, self._sum_accel, self._sum_jerk = np.zeros(n), np.zeros(n), np.zeros(n)
        self.background: dict[str, tuple[float, float]] = {}
        """Background vehicle id -> (half length, half width) [m]."""
        self.background_pose = np.zeros((0, 4))
        """Background vehicles' box centre x, y [m], heading [rad] and speed [m/s], one row each."""
        self.step_count = 0
        self.sumo_collision_reports = 0
        """Collisions SUMO itself reported with an AV involved this episode (a second opinion)."""
        self._rng = np.random.default_rng(0)
        self._next_id = 0
        self._finished: list[VehicleRecord] = []
        self._slot_of: dict[str, int] = {}

    # -- episode ------------------------------------------------------------------------------------------
    def reset(self, seed: int) -> None:
        """Start (or reload) SUMO with `seed` and place the AVs; they are active after this call."""
        self._rng = np.random.default_rng(seed)
        self.bridge.start(self.network.path, self.route_files, seed, self.config.step_length)
        self.active[:] = False
        self.vehicle_id[:] = ""
        self.background.clear()
        self.background_pose = np.zeros((0, 4))
        self.step_count = 0
        self.sumo_collision_reports = 0
        self._next_id = 0
        self._slot_of.clear()
        for placement in self.demand.reset_placements(self.n_agents, self._rng):
            self._queue(placement)
        self.bridge.step()
        self._sync_with_sumo()

    @property
    def done(self) -> bool:
        """The episode horizon is reached."""
        return self.step_count >= self.config.horizon

    def step(self, steer: np.ndarray | None = None, accel: np.ndarray | None = None) -> list[VehicleRecord]:
        """One primitive step with per-slot steering [rad] and acceleration [m/s^2] (ignored for
        SUMO-driven AVs); returns the records of the AVs that finished in it."""
        idx = np.flatnonzero(self.active)
        if not self.sumo_driven and len(idx):
            self._drive(idx, steer[idx], accel[idx])
        self.bridge.step()
        self.step_count += 1
        self._sync_with_sumo(moved=idx)
        self._check()
        finished, self._finished = self._finished, []
        if self.done:
            finished += self._end_all("timeout")
        return finished

    def close(self) -> None:
        """Stop SUMO and drop the run's temporary files."""
        self.bridge.close()
        self._workdir.cleanup()

    # -- geometry helpers ----------------------------------------------------------------------------------
    def box_centres(self, idx: np.ndarray) -> np.ndarray:
        """(len(idx), 2) body-box centres of AV slots [m]."""
        return offset_along(self.x[idx], self.y[idx], self.heading[idx], self.vehicle.rear_to_centre)

    def front_bumpers(self, idx: np.ndarray) -> np.ndarray:
        """(len(idx), 2) front-bumper positions (SUMO's reference point) [m]."""
        return offset_along(self.x[idx], self.y[idx], self.heading[idx], self.vehicle.rear_to_front)

    # -- internals -----------------------------------------------------------------------------------------
    def _drive(self, idx: np.ndarray, steer: np.ndarray, accel: np.ndarray) -> None:
        """Our vehicle model moves the AVs; SUMO is told where they are."""
        dt = self.config.step_length
        prev_steer, prev_accel = self.steer[idx], self.accel[idx]
        new = bicycle_step(self.x[idx], self.y[idx], self.heading[idx], self.speed[idx], steer, accel, dt,
                           self.vehicle)
        self.x[idx], self.y[idx], self.heading[idx], self.speed[idx] = new.x, new.y, new.heading, new.speed
        self._record_controls(idx, new.steer, new.accel, prev_steer, prev_accel)
        route = self.route[idx]
        # The lane under the front bumper hints moveToXY's map matching (a hint that names the right lane
        # outweighs distance and angle there, so the AV keeps its route inside junctions).
        lane = self.network.lane_on_path(route, self.s[idx] + self.vehicle.rear_to_front)
        self.bridge.move_to_xy(self.vehicle_id[idx], self.network.hint_edge[route, lane],
                               self.network.hint_lane[route, lane], self.front_bumpers(idx),
                               to_sumo_angle(new.heading))

    def _record_controls(self, idx, steer, accel, prev_steer, prev_accel) -> None:
        dt = self.config.step_length
        self.steer[idx], self.accel[idx] = steer, accel
        self.steps[idx] += 1
        has_prev = self.steps[idx] >= 2
        self._sum_accel[idx] += np.abs(accel)
        self._sum_steer_rate[idx] += np.where(has_prev, np.abs(steer - prev_steer) / dt, 0.0)
        self._sum_jerk[idx] += np.where(has_prev, np.abs(accel - prev_accel) / dt, 0.0)

    def _sync_with_sumo(self, moved: np.ndarray | None = None) -> None:
        """Take over newly inserted AVs, track background traffic, read SUMO-driven poses."""
        for vid in self.bridge.arrived:
            self.background.pop(vid, None)
            k = self._slot_of.get(vid)
            if k is not None and self.active[k]:  # only SUMO-driven AVs arrive on their own
                self._finish(k, "success", in_sumo=False)
        for vid in self.bridge.departed:
            k = self._slot_of.get(vid)
            if k is None:
                length, width = self.bridge.subscribe_pose(vid)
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
        else:
            self.background_pose = np.zeros((0, 4))
        if self.sumo_driven and moved is not None and len(moved):
            self._read_sumo_driven(moved[self.active[moved]], poses)
        idx = np.flatnonzero(self.active)
        frenet = self.network.paths.to_frenet(self.route[idx], np.column_stack([self.x[idx], self.y[idx]]),
                                              self.segment[idx])
        self.s[idx], self.d[idx], self.segment[idx] = frenet

    def _read_sumo_driven(self, idx: np.ndarray, poses: dict) -> None:
        """Pose, speed and acceleration from SUMO; steering estimated from the yaw change."""
        dt = self.config.step_length
        rows = np.array([poses[vid] for vid in self.vehicle_id[idx]])
        heading = from_sumo_angle(rows[:, 2])
        rear = offset_along(rows[:, 0], rows[:, 1], heading, -self.vehicle.rear_to_front)
        distance = np.hypot(rear[:, 0] - self.x[idx], rear[:, 1] - self.y[idx])
        yaw = wrap_angle(heading - self.heading[idx])
        steer = np.where(distance > 1e-3, np.arctan2(self.vehicle.wheelbase * yaw, np.maximum(distance, 1e-3)),
                         self.steer[idx])
        prev_steer, prev_accel = self.steer[idx], self.accel[idx]
        self.x[idx], self.y[idx], self.heading[idx], self.speed[idx] = rear[:, 0], rear[:, 1], heading, rows[:, 3]
        self._record_controls(idx, steer, rows[:, 4], prev_steer, prev_accel)

    def _enter(self, k: int) -> None:
        """SUMO inserted the AV of slot k: start tracking it from SUMO's pose."""
        vid = self.vehicle_id[k]
        x, y, angle, speed = self.bridge.pose(vid)
        heading = float(from_sumo_angle(angle))
        rear = offset_along(np.array([x]), np.array([y]), np.array([heading]), -self.vehicle.rear_to_front)[0]
        self.x[k], self.y[k], self.heading[k], self.speed[k] = rear[0], rear[1], heading, speed
        self.steer[k] = self.accel[k] = 0.0
        self.steps[k] = 0
        self._sum_steer_rate[k] = self._sum_accel[k] = self._sum_jerk[k] = 0.0
        self.entry_step[k] = self.step_count
        frenet = self.network.paths.to_frenet(self.route[k : k + 1], rear[None, :])
        self.s[k], self.d[k], self.segment[k] = frenet.s[0], frenet.d[0], frenet.segment[0]
        self.active[k] = True
        if self.sumo_driven:
            self.bridge.subscribe_pose(vid)

    def _check(self) -> None:
        """Our own checks on the active AVs; each finishing AV gets exactly one outcome."""
        idx = np.flatnonzero(self.active)
        if not len(idx):
            return
        v = self.vehicle
        centre = self.box_centres(idx)
        heading = self.heading[idx]
        half_length = np.full(len(idx), 0.5 * v.length)
        half_width = np.full(len(idx), 0.5 * v.width)
        if len(self.background):
            half = np.array(list(self.background.values()))
            centre_all = np.concatenate([centre, self.background_pose[:, :2]])
            heading_all = np.concatenate([heading, self.background_pose[:, 2]])
            half_length = np.concatenate([half_length, half[:, 0]])
            half_width = np.concatenate([half_width, half[:, 1]])
        else:
            centre_all, heading_all = centre, heading
        pairs = overlapping_pairs(centre_all, heading_all, half_length, half_width)
        collided = np.zeros(len(idx), dtype=bool)
        for column in (0, 1):
            hits = pairs[:, column]
            collided[hits[hits < len(idx)]] = True
        corners = box_corners(centre, heading, 0.5 * v.length, 0.5 * v.width)
        offroad = ~np.all(self.network.on_road(corners, self.config.offroad_tolerance), axis=1)
        route = self.route[idx]
        success = self.s[idx] >= self.network.paths.length[route] - self.config.success_distance
        timeout = self.steps[idx] >= self.config.vehicle_time_limit
        reports = self.bridge.collisions()
        if reports:
            ids = set(self.vehicle_id[idx])
            self.sumo_collision_reports += sum(a in ids or b in ids for a, b in reports)
        for outcome, hit in (("collision", collided), ("offroad", offroad), ("success", success),
                             ("timeout", timeout)):
            for k in idx[hit & self.active[idx]]:
                self._finish(int(k), outcome)

    def _finish(self, k: int, outcome: str, in_sumo: bool = True) -> None:
        """Close slot k with `outcome`, take the AV out of SUMO and queue a replacement."""
        self._finished.append(self._record(k, outcome))
        self.active[k] = False
        vid = self.vehicle_id[k]
        if in_sumo:
            self.bridge.remove_vehicle(vid)
        del self._slot_of[vid]
        self.vehicle_id[k] = ""
        if not self.done:
            self._queue(self.demand.reinsertion(self._rng), slot=k)

    def _end_all(self, outcome: str) -> list[VehicleRecord]:
        records = [self._record(int(k), outcome) for k in np.flatnonzero(self.active)]
        self.active[:] = False
        return records

    def _record(self, k: int, outcome: str) -> VehicleRecord:
        steps = int(self.steps[k])
        return VehicleRecord(
            vehicle_id=str(self.vehicle_id[k]), route=self.network.routes[self.route[k]].id,
            entry_step=int(self.entry_step[k]), end_step=self.step_count, outcome=outcome,
            steps=self.step_count - int(self.entry_step[k]), distance=float(self.s[k]),
            mean_abs_steer_rate=float(self._sum_steer_rate[k] / (steps - 1)) if steps > 1 else 0.0,
            mean_abs_accel=float(self._sum_accel[k] / steps) if steps else 0.0,
            mean_abs_jerk=float(self._sum_jerk[k] / (steps - 1)) if steps > 1 else 0.0,
        )

    def _queue(self, placement, slot: int | None = None) -> None:
        """Ask SUMO to insert a new AV; it takes a free slot now and becomes active once inserted."""
        if slot is None:
            slot = int(np.flatnonzero(self.vehicle_id == "")[0])
        vid = f"av{self._next_id}"
        self._next_id += 1
        self.vehicle_id[slot] = vid
        self.route[slot] = placement.route
        self._slot_of[vid] = slot
        self.bridge.add_vehicle(vid, self.network.routes[placement.route].id, AV_TYPE, placement.lane,
                                placement.pos, placement.speed)
