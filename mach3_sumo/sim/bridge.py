"""The bridge to SUMO: the only module that imports libsumo or traci.

Both backends expose the same TraCI API; libsumo runs SUMO inside this process (one simulation per
process, SUMO-FACTS §7), traci talks to a `sumo` or `sumo-gui` process over a socket (25-39x slower, but it
can drive the GUI). Vehicles under our control are moved every step with `vehicle.moveToXY`.

SUMO options are chosen for co-simulation (SUMO-FACTS §3, §5): no teleports (a moved vehicle that stands
still would otherwise be teleported after 300 s), collisions only warned about, counted on real contact
and checked inside junctions too. SUMO's collision reports are only a second opinion: our own box check
(`geometry.collision`) decides.
"""

from __future__ import annotations

import contextlib
import itertools
import os
import struct
from pathlib import Path
from typing import Sequence

import libsumo
import numpy as np
import traci
import traci.constants as tc

from .tools import BridgeError, sumo_binary

MOVE_KEEP_ROUTE = 1
"""moveToXY keepRoute mode 1: map the AV onto the lanes of its own route only. Mode 2 keeps the exact x, y
but matches any lane nearby: where a junction's internal lanes overlap (a roundabout entry and the ring
lane it merges into) it put an AV on the other movement and replaced its SUMO route (by the ring alone),
and background cars then misjudge it (SUMO-FACTS §4). Mode 1 keeps the route; the price is that SUMO
sees the AV on the centre of the lane it is on (no sublane model), while our own checks use the exact
pose."""
MOVE_MATCH_THRESHOLD = 100.0
"""moveToXY map-matching radius [m]; with keepRoute 1 only the route's lanes are searched (4 us a call)."""
POSE_VARS = (tc.VAR_POSITION, tc.VAR_ANGLE, tc.VAR_SPEED, tc.VAR_ACCELERATION)
_TRIP_VARS = (tc.VAR_TIMELOSS, tc.VAR_ACCUMULATED_WAITING_TIME)

CO_SIMULATION_OPTIONS = (
    "--time-to-teleport",
    "-1",
    "--collision.action",
    "warn",
    "--collision.check-junctions",
    "true",
    "--collision.mingap-factor",
    "0",
    "--no-step-log",
    "true",
    "--no-warnings",
    "true",
    "--duration-log.disable",
    "true",
)


_libsumo_owner = None
"""The bridge holding this process's one libsumo simulation, if any."""

_LABELS = itertools.count()
"""traci may still hold a connection under a label whose handshake failed, so no label is used twice."""


_TRACI_REFUSAL = traci.connection.TraCIException
"""What a traci connection raises when SUMO refuses: importing libsumo rebinds `traci.exceptions.TraCIException`
to libsumo's own class, so that name no longer catches traci's."""

_SUMO_ERRORS = (libsumo.TraCIException, _TRACI_REFUSAL, traci.exceptions.FatalTraCIError)
"""What libsumo and traci raise when SUMO refuses a command or goes away."""


class SumoBridge:
    """One SUMO simulation, through libsumo (default) or TraCI.

    Args:
        backend: `libsumo` or `traci`.
        gui: start sumo-gui (TraCI only; needs a display).
    """

    def __init__(self, backend: str = "libsumo", gui: bool = False):
        if backend not in ("libsumo", "traci"):
            raise BridgeError(f"unknown backend {backend!r} (use libsumo or traci)")
        if gui:
            if not os.environ.get("DISPLAY") and not os.environ.get("WAYLAND_DISPLAY"):
                raise BridgeError("--gui needs a display, and DISPLAY is not set")
            backend = "traci"
        self.backend = backend
        self.gui = gui
        self.api = libsumo  # a traci connection once started with the traci backend
        self._label = ""
        """traci's name for this bridge's connection: a new one for each connection it opens."""
        self._running = False
        self._unloaded = False
        """libsumo refused a reload and holds no simulation: a step would crash the process (close or start)."""
        self._step_length = 0.1
        self._speeds: tuple = ((), (), ())
        """Vehicles moved for the coming step, with the speeds and accelerations to tell SUMO after it."""
        self._subscribed: set[str] = set()
        self.departed: tuple[str, ...] = ()
        """Vehicles SUMO inserted during the last step."""
        self.arrived: tuple[str, ...] = ()
        """Vehicles that left the simulation during the last step (or were removed since)."""
        self._trips = False
        self.trip_stats: dict[str, tuple[float, float]] = {}
        """Vehicles subscribed with `trip`: (time loss [s], accumulated waiting time [s]) at the last `poses`."""
        self.advance = None
        """Set by `attach.Follower`: SUMO is stepped by someone else, and this returns once they have."""

    # -- life cycle -------------------------------------------------------------------------------------
    def start(
        self,
        net_file: str | Path,
        route_files: Sequence[str | Path],
        seed: int,
        step_length: float = 0.1,
        extra_options: Sequence[str] = (),
    ) -> None:
        """Start SUMO on a network, or reload the running one (much cheaper than a restart), with
        `extra_options` (SUMO command-line options, e.g. outputs) after ours."""
        options = [
            "--net-file",
            str(net_file),
            "--route-files",
            ",".join(str(f) for f in route_files),
            "--step-length",
            repr(float(step_length)),
            "--seed",
            str(int(seed)),
            *CO_SIMULATION_OPTIONS,
            *extra_options,
        ]
        self._step_length = float(step_length)
        self._launch(options, str(net_file))

    def _launch(self, options: list[str], what: str) -> None:
        """Start SUMO with `options`, or reload the running one."""
        global _libsumo_owner
        if self.gui:
            options = [*options, "--start", "--quit-on-end"]
        try:
            if self._running:
                self.api.load(options)
            elif self.backend == "libsumo":
                if _libsumo_owner is not None:
                    raise BridgeError(
                        "libsumo runs one simulation per process and one is running here: "
                        "close it, use backend='traci', or use another process"
                    )
                self.api.start([sumo_binary("sumo"), *options])
                _libsumo_owner = self
                self._running = True
            else:
                binary = sumo_binary("sumo-gui" if self.gui else "sumo")
                traci.start([binary, *options], label=self._new_label())
                self.api = traci.getConnection(self._label)
                self._running = True
        except _SUMO_ERRORS as error:
            # a refused libsumo reload leaves it half-loaded: closing and starting again still work
            self._unloaded = self._running and self.backend == "libsumo"
            self._running = self._unloaded
            raise BridgeError(f"SUMO refused to start on {what}: {error}") from None
        self._unloaded = False
        self.departed, self.arrived = (), ()
        self._speeds = ((), (), ())
        self._subscribed.clear()

    def start_scenario(self, sumocfg: str | Path, seed: int | None, extra_options: Sequence[str] = ()) -> None:
        """Start SUMO on a user's own `.sumocfg` (their network, demand, step length and traffic lights),
        with our co-simulation options and `extra_options` after theirs, and SUMO's seed `seed` (None:
        the scenario's own)."""
        options = ["-c", str(sumocfg), *CO_SIMULATION_OPTIONS, *extra_options]
        if seed is not None:
            options += ["--seed", str(int(seed))]
        self._launch(options, str(sumocfg))
        self._step_length = float(self.api.simulation.getDeltaT())

    def attach(self, port: int, host: str = "127.0.0.1", order: int = 1) -> None:
        """Join a SUMO that its user started with `--remote-port PORT --num-clients K` as the client of
        `order` (SUMO serves its clients by order in every step). BridgeError (one line) when nothing
        answers there."""
        if self.backend != "traci":
            raise BridgeError("attach: needs the traci backend (libsumo runs its own SUMO)")
        try:
            traci.init(port=int(port), host=host, label=self._new_label(), numRetries=5)
            self.api = traci.getConnection(self._label)
            self.api.setOrder(int(order))
        except (_TRACI_REFUSAL, traci.exceptions.FatalTraCIError, OSError) as error:
            self._drop_connection()
            raise BridgeError(f"--port {port}: no SUMO to attach to at {host}:{port} ({error})") from None
        except (struct.error, ValueError, IndexError) as error:  # a peer that is not SUMO answered in other bytes
            self._drop_connection()
            raise BridgeError(f"--port {port}: {host}:{port} answers, but not as SUMO does ({error})") from None
        self._running = True
        self._step_length = float(self.api.simulation.getDeltaT())
        self.departed, self.arrived = (), ()
        self._speeds = ((), (), ())
        self._subscribed.clear()

    def _new_label(self) -> str:
        """A traci label no connection in this process has had."""
        self._label = f"mach3-{os.getpid()}-{next(_LABELS)}"
        return self._label

    def _drop_connection(self) -> None:
        """Close what a failed handshake left registered under this bridge's label, if anything."""
        with contextlib.suppress(_TRACI_REFUSAL):
            connection = traci.getConnection(self._label)
            with contextlib.suppress(Exception):
                connection.close(wait=False)

    def end_time(self) -> float | None:
        """SUMO's end time [s], None when it runs until its demand is done."""
        end = float(self._ask("its end time", self.api.simulation.getEndTime))
        return end if end >= 0 else None

    @classmethod
    def on(cls, connection) -> "SumoBridge":
        """A bridge on a TraCI connection that a user's script opened and steps itself: `step()` then waits
        for `advance` (their step) instead of stepping SUMO."""
        bridge = cls("traci")
        bridge.api = connection
        bridge._running = True
        bridge._step_length = float(connection.simulation.getDeltaT())
        return bridge

    def api_version(self) -> tuple[int, str]:
        """(TraCI API version, SUMO's version string) of the server."""
        return tuple(self.api.getVersion())

    @property
    def step_length(self) -> float:
        """SUMO's step [s]."""
        return self._step_length

    def close(self) -> None:
        """Stop SUMO (safe to call twice)."""
        global _libsumo_owner
        if self._running:
            try:
                self.api.close()
            finally:
                self._running = False
                if _libsumo_owner is self:
                    _libsumo_owner = None

    def __enter__(self) -> "SumoBridge":
        return self

    def __exit__(self, *exc) -> None:
        self.close()

    # -- time -------------------------------------------------------------------------------------------
    def _refused(self, what: str, error: Exception) -> BridgeError:
        """A one-line error naming the command, the vehicle and the step SUMO refused it in."""
        try:
            now = float(self.api.simulation.getTime())
            when = f"step {round(now / self._step_length)} ({now:.1f} s)"
        except _SUMO_ERRORS:
            when = "a step after SUMO went away"
        message = " ".join(str(error).split()) or type(error).__name__
        return BridgeError(f"SUMO refused {what} at {when}: {message}")

    def step(self) -> None:
        """Advance one step; `departed` and `arrived` then list what changed in it."""
        if self._unloaded:
            raise BridgeError("SUMO holds no simulation: its last reload was refused (start it again or close it)")
        vid = ""
        try:
            if self.advance is None:
                self.api.simulationStep()
            else:
                self.advance()
            tell_speed = self.api.vehicle.setPreviousSpeed
            for vid, v, a in zip(*self._speeds, strict=True):
                tell_speed(vid, v, a)
            self._speeds = ((), (), ())
            self.departed = tuple(self.api.simulation.getDepartedIDList())
            self.arrived = tuple(self.api.simulation.getArrivedIDList())
        except _SUMO_ERRORS as error:
            raise self._refused(f"the speed of {vid}" if vid else "the simulation step", error) from None
        self._subscribed.difference_update(self.arrived)

    @property
    def time(self) -> float:
        """Simulation time [s]."""
        return self.api.simulation.getTime()

    # -- vehicles ---------------------------------------------------------------------------------------
    def add_vehicle(
        self,
        vehicle_id: str,
        route_id: str,
        type_id: str,
        lane: int | str,
        pos: float | str,
        speed: float | str,
        depart: float | None = None,
    ) -> None:
        """Queue a vehicle for insertion now or at `depart` [s]; SUMO inserts it when there is room (it shows
        in `departed`)."""
        when = "now" if depart is None else f"{depart:.3f}"
        try:
            self.api.vehicle.add(
                vehicle_id, route_id, typeID=type_id, depart=when, departLane=str(lane), departPos=str(pos),
                departSpeed=str(speed),
            )  # fmt: skip
        except _SUMO_ERRORS as error:
            raise self._refused(f"to add vehicle {vehicle_id}", error) from None

    def remove_vehicle(self, vehicle_id: str) -> None:
        """Take a vehicle out now (unsubscribing first: libsumo would fail on the next step otherwise)."""
        try:
            if vehicle_id in self._subscribed:
                self.api.vehicle.unsubscribe(vehicle_id)
                self._subscribed.discard(vehicle_id)
            self.api.vehicle.remove(vehicle_id, tc.REMOVE_ARRIVED)
        except _SUMO_ERRORS as error:
            raise self._refused(f"to remove vehicle {vehicle_id}", error) from None

    def move_to_xy(
        self,
        vehicle_ids: Sequence[str],
        edge_ids: Sequence[str],
        lane_indices: np.ndarray,
        front_xy: np.ndarray,
        angle_deg: np.ndarray,
        speed: np.ndarray,
        accel: np.ndarray,
    ) -> None:
        """Place vehicles for the next step: front bumper at `front_xy` [m], heading `angle_deg`
        [deg, 0 = north, clockwise]; the edge and lane are map-matching hints. After the step SUMO is told
        each vehicle's speed [m/s] and acceleration [m/s^2] at its new pose (`setPreviousSpeed`): SUMO
        derives them from the distance moved along its lanes otherwise, and only a call after the step
        sticks (one before or right after moveToXY is overwritten by the move)."""
        move = self.api.vehicle.moveToXY
        vid = ""
        try:
            for vid, edge, lane, (x, y), angle in zip(
                vehicle_ids, edge_ids, lane_indices.tolist(), front_xy.tolist(), angle_deg.tolist(), strict=True
            ):
                move(vid, edge, lane, x, y, angle, MOVE_KEEP_ROUTE, MOVE_MATCH_THRESHOLD)
        except _SUMO_ERRORS as error:
            raise self._refused(f"to move vehicle {vid}", error) from None
        self._speeds = (vehicle_ids, speed.tolist(), accel.tolist())

    def subscribe_pose(self, vehicle_id: str, trip: bool = False) -> tuple[float, float]:
        """Report the vehicle's pose every step from now on (and with `trip` its time loss and waiting
        time so far, in `trip_stats`); returns its (length, width) [m]."""
        try:
            self.api.vehicle.subscribe(vehicle_id, POSE_VARS + (_TRIP_VARS if trip else ()))
            self._trips |= trip
            self._subscribed.add(vehicle_id)
            return self.api.vehicle.getLength(vehicle_id), self.api.vehicle.getWidth(vehicle_id)
        except _SUMO_ERRORS as error:
            raise self._refused(f"to report vehicle {vehicle_id}", error) from None

    def poses(self) -> dict[str, tuple[float, float, float, float, float]]:
        """Subscribed vehicles -> (front x [m], front y [m], angle [deg, north clockwise], speed [m/s],
        acceleration [m/s^2])."""
        results = self.api.vehicle.getAllSubscriptionResults()
        if self._trips:
            time_loss, waiting = _TRIP_VARS
            self.trip_stats = {vid: (r[time_loss], r[waiting]) for vid, r in results.items() if time_loss in r}
        return {
            vid: (*r[tc.VAR_POSITION], r[tc.VAR_ANGLE], r[tc.VAR_SPEED], r[tc.VAR_ACCELERATION])
            for vid, r in results.items()
        }

    def pose(self, vehicle_id: str) -> tuple[float, float, float, float]:
        """(front x [m], front y [m], angle [deg, north clockwise], speed [m/s]) of one vehicle."""
        try:
            x, y = self.api.vehicle.getPosition(vehicle_id)
            return x, y, self.api.vehicle.getAngle(vehicle_id), self.api.vehicle.getSpeed(vehicle_id)
        except _SUMO_ERRORS as error:
            raise self._refused(f"to report vehicle {vehicle_id}", error) from None

    def next_signals(self, vehicle_ids: Sequence[str]) -> tuple[np.ndarray, list[str], list[tuple[str, int]]]:
        """The next traffic light on each vehicle's route: distance from its front bumper to the stop line
        [m] (inf when none is ahead), the light's state letter for its link (SUMO's r, y, G, g, ...; ''
        when none) and that link as (light id, link index) (('', -1) when none). Right for moved vehicles
        too (SUMO-FACTS §11)."""
        distance = np.full(len(vehicle_ids), np.inf)
        state = [""] * len(vehicle_ids)
        link = [("", -1)] * len(vehicle_ids)
        try:
            for i, vid in enumerate(vehicle_ids):
                ahead = self.api.vehicle.getNextTLS(vid)
                if ahead:
                    distance[i], state[i] = float(ahead[0][2]), str(ahead[0][3])
                    link[i] = (str(ahead[0][0]), int(ahead[0][1]))
        except _SUMO_ERRORS as error:
            raise self._refused("to report traffic lights", error) from None
        return distance, state, link

    def signal_states(self, links: Sequence[tuple[str, int]]) -> list[str]:
        """The state letter each (light id, link index) shows now."""
        try:
            return [self.api.trafficlight.getRedYellowGreenState(tls)[index] for tls, index in links]
        except _SUMO_ERRORS as error:
            raise self._refused("to report traffic lights", error) from None

    def approaches(self, vehicle_ids: Sequence[str]) -> list[tuple[str, float, str]]:
        """Per vehicle: (its lane, position on it [m], the internal lane of the next junction link it
        approaches, '' when none: SUMO's `getNextLinks`). A vehicle on an internal lane reports that lane
        and ''."""
        rows = []
        try:
            for vid in vehicle_ids:
                lane = self.api.vehicle.getLaneID(vid)
                position = self.api.vehicle.getLanePosition(vid)
                links = () if lane.startswith(":") else self.api.vehicle.getNextLinks(vid)
                rows.append((lane, position, str(links[0][4]) if links else ""))
        except _SUMO_ERRORS as error:
            raise self._refused("to report the links ahead", error) from None
        return rows

    def lane_vehicles(self, lanes: Sequence[str]) -> dict[str, list[tuple[float, float, float]]]:
        """Per lane: (front position on it [m], length [m], speed [m/s]) of each vehicle on it."""
        vehicle = self.api.vehicle
        try:
            return {
                lane: [(vehicle.getLanePosition(v), vehicle.getLength(v), vehicle.getSpeed(v)) for v in on_lane]
                for lane in lanes
                if (on_lane := self.api.lane.getLastStepVehicleIDs(lane))
            }
        except _SUMO_ERRORS as error:
            raise self._refused("to report the vehicles on lanes", error) from None

    def take_over(self, vehicle_id: str) -> None:
        """Hand a SUMO vehicle to us: SUMO's car-following checks and lane changing off (SUMO-FACTS §11);
        from now on it moves where `move_to_xy` puts it."""
        try:
            self.api.vehicle.setSpeedMode(vehicle_id, 0)
            self.api.vehicle.setLaneChangeMode(vehicle_id, 0)
        except _SUMO_ERRORS as error:
            raise self._refused(f"to hand over vehicle {vehicle_id}", error) from None

    def release(self, vehicle_id: str, speed: float) -> None:
        """Let SUMO drive a taken-over vehicle the last metres of its route at `speed` [m/s] (it arrives as
        SUMO's vehicles do: normal tripinfo)."""
        try:
            self.api.vehicle.setSpeed(vehicle_id, float(speed))
        except _SUMO_ERRORS as error:
            raise self._refused(f"to release vehicle {vehicle_id}", error) from None

    def limit_speed(self, vehicle_id: str, max_speed: float) -> None:
        """Tell SUMO a vehicle's top speed [m/s] (it drives it within that)."""
        try:
            self.api.vehicle.setMaxSpeed(vehicle_id, float(max_speed))
        except _SUMO_ERRORS as error:
            raise self._refused(f"to limit vehicle {vehicle_id}", error) from None

    def type_of(self, vehicle_id: str) -> tuple[str, str, float]:
        """(vType id, vehicle class, length [m]) of a vehicle."""
        vehicle = self.api.vehicle
        try:
            return vehicle.getTypeID(vehicle_id), vehicle.getVehicleClass(vehicle_id), vehicle.getLength(vehicle_id)
        except _SUMO_ERRORS as error:
            raise self._refused(f"to report vehicle {vehicle_id}", error) from None

    def set_lane_changing(self, vehicle_id: str, allowed: bool) -> None:
        """Allow SUMO's lane-change model for a SUMO-driven vehicle, or forbid every lane change."""
        mode = 0b011001010101 if allowed else 0
        self._ask(
            f"to set the lane changing of vehicle {vehicle_id}", self.api.vehicle.setLaneChangeMode, vehicle_id, mode
        )

    def vehicle_ids(self) -> tuple[str, ...]:
        """Vehicles in the network now."""
        return tuple(self._ask("the list of vehicles", self.api.vehicle.getIDList))

    def pending_ids(self) -> tuple[str, ...]:
        """Vehicles waiting for insertion."""
        return tuple(self._ask("the list of pending vehicles", self.api.simulation.getPendingVehicles))

    def lane_of(self, vehicle_id: str) -> str:
        """Lane SUMO has the vehicle on ('' when it is off the network)."""
        return self._ask(f"the lane of vehicle {vehicle_id}", self.api.vehicle.getLaneID, vehicle_id)

    def route_of(self, vehicle_id: str) -> tuple[str, ...]:
        """Edges of the vehicle's current SUMO route."""
        return tuple(self._ask(f"the route of vehicle {vehicle_id}", self.api.vehicle.getRoute, vehicle_id))

    def collisions(self) -> list[tuple[str, str]]:
        """(collider, victim) pairs SUMO reported in the last step (a second opinion only)."""
        return [(c.collider, c.victim) for c in self._ask("its collisions", self.api.simulation.getCollisions)]

    def remaining_vehicles(self) -> int:
        """Vehicles running or still to be inserted (SUMO's getMinExpectedNumber)."""
        return self._ask("the count of vehicles to come", self.api.simulation.getMinExpectedNumber)

    def _ask(self, what: str, call, *args):
        """`call(*args)` of SUMO's API; a refusal, or SUMO gone, as one BridgeError naming `what`."""
        try:
            return call(*args)
        except _SUMO_ERRORS as error:
            raise self._refused(what, error) from None
