"""Co-simulation in a user's own SUMO scenario: their network, demand, vehicle types, step length and
traffic lights; some of their vehicles become our AVs.

Every vehicle that departs with vType `av_type` (or, with `av_share`, a seeded share of the passenger cars,
drawn once per car in order of departure) is handed to our stack at the next step that is both one of
SUMO's and one of our decision steps (every HLL decides on one shared clock) and finds it within our AV's
speed limit (SUMO is told that limit at its departure); until then, and for every other vehicle, SUMO
drives. Its own SUMO route becomes its reference path (through the junctions' internal
lanes, as on our networks); a vehicle whose route the scenario's files do not give, or that finds every
slot taken, stays SUMO's and is counted. At the end of its route (success) the AV is let go at its speed,
and SUMO lets it arrive as it does its own vehicles; an AV that collides, leaves the road or finds no
trajectory is taken out of SUMO.

SUMO's step may be a whole multiple k of ours (SUMO's default 1.0 s = 10 of our 0.1 s): the stack plans,
tracks and checks at our step, SUMO's own vehicles stay where SUMO's last step put them (SUMO moves them
in jumps), and SUMO hears where each AV is once per SUMO step (moveToXY at the last sub-step).

The run ends after `max_steps` of our steps, when SUMO's demand is done or its end time is reached; AVs
still driving then are unfinished (UR), not timeouts: the run stopped, they did not fail. Only `sim.bridge`
talks to SUMO.
"""

from __future__ import annotations

import dataclasses

import numpy as np

from ..config import ConfigError, SimConfig
from .bridge import SumoBridge
from .cosim import CoSimulation
from .network import Network, resolve_net
from .outputs import output_options
from .records import VehicleRecord
from .scenario import Scenario, substeps

PASSENGER = "passenger"
"""The vehicle class `av_share` draws from (SUMO's class of a vType that names none)."""
MAX_CAR_LENGTH = 6.0
"""Longest vehicle `av_share` takes for a car [m]: a bus or truck type that names no vClass is `passenger`
to SUMO, and its length tells it from a car (SUMO's default bus is 12 m, truck 7.1 m)."""
HUMAN_MEASURES = ("travel_time", "time_loss", "waiting_time")
"""SUMO's trip measures of its own drivers that `takeover` reports [s]."""
SPEED_SLACK = 0.05
"""A chosen vehicle is taken over once SUMO has it within this of our AV's speed limit [m/s] (a car
inserted faster is first slowed by SUMO)."""


class TakeOver(CoSimulation):
    """Our AVs among a user scenario's vehicles (embedded through libsumo, or attached over TraCI).

    Args:
        config: our side of the scenario (step length, checks, vehicle); `agents` is the number of AVs that
            can drive at once (slots), `max_episode_steps` the run's length in our steps (None: until SUMO
            ends).
        scenario: the user's scenario (None when attached: `network` must then be given).
        av_type: vehicles of this vType become AVs, or
        av_share: this share of the passenger cars does (seeded per run).
        sumo_driven: leave the chosen vehicles to SUMO (the `sumo` policy), for comparison.
        attached: the bridge is already connected to a running SUMO (`mach3-sumo attach`): `reset` starts
            nothing, and the step length is the server's.
    """

    def __init__(
        self,
        config: SimConfig,
        scenario: Scenario | None = None,
        av_type: str | None = None,
        av_share: float | None = None,
        sumo_driven: bool = False,
        network: Network | None = None,
        bridge: SumoBridge | None = None,
        attached: bool = False,
    ):
        if (av_type is None) == (av_share is None):
            raise ConfigError("give one of --av-type TYPE and --av-share FRACTION")
        if av_share is not None and not 0.0 <= av_share <= 1.0:
            raise ConfigError(f"--av-share: must be in [0, 1], not {av_share}")
        if av_type is not None and scenario is not None and av_type not in scenario.vtypes:
            defined = ", ".join(t for t in scenario.vtypes if not t.startswith("DEFAULT_")) or "none"
            raise ConfigError(f"--av-type {av_type}: {scenario.path} defines no such vType (it has: {defined})")
        if network is None:
            if scenario is not None:
                network = Network(scenario.net_file, extra_routes=scenario.routes)
            else:
                network = Network(resolve_net(config.net))
        self.scenario, self.av_type, self.av_share, self.attached = scenario, av_type, av_share, attached
        # the choice of AVs is ours here (an attached run needs no .sumocfg), not our protocol's
        config = dataclasses.replace(
            config, net=str(network.path), demand=(), background=0.0, background_count=0, av_type=None, av_share=1.0
        )
        super().__init__(config, sumo_driven=sumo_driven, network=network, bridge=bridge)
        self.substeps = substeps(scenario.step_length, config.step_length) if scenario is not None else 1
        self.sumo_step_length = self.substeps * config.step_length
        self._phase = 0
        self._sumo_done = False
        self._end: float | None = None
        """SUMO's end time [s] (None: it runs until its demand is done)."""
        self._chosen: dict[str, None] = {}
        """Vehicles chosen to become AVs that SUMO still drives (waiting for a shared decision step)."""
        self.left_to_sumo = {"no_slot": 0, "unknown_route": 0, "not_a_car": 0}
        """Vehicles that stayed SUMO's: chosen ones because every slot was taken or their route is not the
        scenario's; with `av_share`, passenger-class vehicles longer than MAX_CAR_LENGTH (never drawn)."""
        self.chosen_count = 0
        self.taken_count = 0
        """Chosen vehicles taken over (each is in the tables, as unfinished while it drives)."""
        self.trip_stats = True
        self.human_trips: list[dict[str, object]] = []
        """SUMO-driven vehicles that arrived this run: id, depart and arrival time, travel time,
        time loss and waiting time [s] (SUMO's own measures, as in its tripinfo output)."""
        self._departed_at: dict[str, float] = {}

    def takeover_counts(self) -> dict[str, float]:
        """This run's chosen vehicles (how many, how many stayed SUMO's and why) and the trips of SUMO's
        drivers that arrived (how many; mean travel time, time loss and waiting time [s]): episodes.csv."""
        trips = self.human_trips
        mean = {key: float(np.mean([t[key] for t in trips])) if trips else np.nan for key in HUMAN_MEASURES}
        return {
            "avs_chosen": self.chosen_count,
            "left_to_sumo_no_slot": self.left_to_sumo["no_slot"],
            "left_to_sumo_unknown_route": self.left_to_sumo["unknown_route"],
            "human_trips": len(trips),
            **{f"human_{key}_mean": value for key, value in mean.items()},
            "left_to_sumo_not_a_car": self.left_to_sumo["not_a_car"],  # later columns: appended
            "avs_taken_over": self.taken_count,
        }

    def driving_records(self) -> list[VehicleRecord]:
        """Records of the AVs driving now, as `unfinished`, without ending them: what the tables say of
        them when the run stops here (SUMO gone, Ctrl-C) or is written while it goes on."""
        return [self._record(k, "unfinished") for k in np.flatnonzero(self.active).tolist()]

    def _size_slots(self, config: SimConfig) -> float:
        self.n_agents = config.agents or 64
        return 0.0

    # -- run ------------------------------------------------------------------------------------------------
    def reset(self, seed: int, drain: bool | None = None) -> None:
        """Start the scenario with SUMO seed `seed` (or, attached, take the running one as it is), and seed
        the choice of AVs with it."""
        self._rng = np.random.default_rng(seed)
        if not self.attached:
            self.bridge.start_scenario(self.scenario.path, seed, output_options(self.config, seed))
        self.substeps = substeps(self.bridge.step_length, self.config.step_length)
        self._end = self.bridge.end_time()
        self.sumo_step_length = self.substeps * self.config.step_length
        self._clear_episode()
        self._phase, self._sumo_done = 0, False
        self._chosen.clear()
        self.left_to_sumo = dict.fromkeys(self.left_to_sumo, 0)
        self.chosen_count = self.taken_count = 0
        self.human_trips, self._departed_at = [], {}
        self._tell_sumo = self.substeps == 1

    @property
    def done(self) -> bool:
        return self._sumo_done or self.step_count >= self.config.episode_cap

    @property
    def draining(self) -> bool:
        return False

    def step(self, steer: np.ndarray | None = None, accel: np.ndarray | None = None):
        """One of our steps (a SUMO step every `substeps`-th); returns the records of the AVs that ended."""
        moved = self.active.copy()
        self.park_ended()
        sumo_steps = self._phase == self.substeps - 1
        self._tell_sumo = sumo_steps
        if not self.sumo_driven and moved.any():
            self._drive(moved, steer, accel)
        self.step_count += 1
        if sumo_steps:
            self._phase = 0
            self.bridge.step()
            self._sync_with_sumo(moved)
            self._read_rules()
            # SUMO's simulation is over: no vehicle left or to come, or its end time reached (it would
            # close the connection on the next step)
            self._sumo_done = self.bridge.remaining_vehicles() == 0 or (
                self._end is not None and self.bridge.time >= self._end - 1e-9
            )
        else:
            self._phase += 1
            self._carry_background()
        self._track_junctions()
        self._check()
        if self.done and self.active.any():
            self._end_all("unfinished")
        return self._hand_over_finished()

    # -- internals ----------------------------------------------------------------------------------------
    def _carry_background(self) -> None:
        """Between two SUMO steps: SUMO's vehicles stay where SUMO's last step put them (SUMO moves them in
        jumps, and judges them so; carrying them on at their speed ran a braking truck into an AV standing at
        a light); our AVs' Frenet coordinates follow our own model."""
        self.s, self.d, self.segment = self.network.paths.project(self.route, self.x, self.y, self.segment)

    def _sync_with_sumo(self, moved: np.ndarray | None = None) -> None:
        """Choose AVs among the departed vehicles; at a shared decision step take the chosen ones over;
        then SUMO's poses as for our own scenarios."""
        for vid in self.bridge.departed:
            type_id, vehicle_class, length = self.bridge.type_of(vid)
            if self.av_type is not None:
                chosen = type_id == self.av_type
            elif vehicle_class != PASSENGER:
                chosen = False
            elif length > MAX_CAR_LENGTH:
                chosen = False
                self.left_to_sumo["not_a_car"] += 1
            else:
                chosen = bool(self._rng.random() < self.av_share)
            if chosen:  # SUMO keeps it within our AV's speed limit until we take it (our model's range)
                self._chosen[vid] = None
                self.chosen_count += 1
                self.bridge.limit_speed(vid, self.vehicle.max_speed)
        now = self.bridge.time
        for vid in self.bridge.arrived:
            self._chosen.pop(vid, None)
            if vid in self.background and vid in self._departed_at:  # one of SUMO's drivers ended its trip
                time_loss, waiting = self.bridge.trip_stats.get(vid, (np.nan, np.nan))
                depart = self._departed_at.pop(vid)
                self.human_trips.append(
                    {"vehicle_id": vid, "depart": depart, "arrival": now, "travel_time": now - depart,
                     "time_loss": time_loss, "waiting_time": waiting}
                )  # fmt: skip
        for vid in self.bridge.departed:
            self._departed_at[vid] = now
        departed = set(self.bridge.departed)
        if self._chosen and self.step_count % self.config.decision_interval == 0:
            for vid in list(self._chosen):
                if self.bridge.pose(vid)[3] <= self.vehicle.max_speed + SPEED_SLACK:
                    self._take(vid, vid in departed)
        super()._sync_with_sumo(moved)

    def _take(self, vid: str, just_departed: bool) -> None:
        """Hand a chosen vehicle to a free slot (it becomes active at once), or leave it to SUMO."""
        del self._chosen[vid]
        self._departed_at.pop(vid, None)  # ours now: not one of SUMO's drivers' trips
        route = self.network.route_of_edges.get(self.bridge.route_of(vid))
        free = self.free_slots()
        if route is None or not len(free):
            self.left_to_sumo["unknown_route" if route is None else "no_slot"] += 1
            return
        k = int(free[0])
        self.claim(k, vid)
        self.taken_count += 1
        self.entry.pending_route[vid] = route
        if not self.sumo_driven:
            self.bridge.take_over(vid)
        if not just_departed:  # SUMO drove it since its departure: no longer background
            self.background.pop(vid, None)
            self.background_route.pop(vid, None)
            self._enter(k)

    def _finish(self, k: int, outcome: str, in_sumo: bool = True, **collision) -> None:
        """Close slot k (`collision`: `CoSimulation._finish`'s hit, rear_ended, at_fault); at its route's end
        an AV we drive is let go to arrive as SUMO's vehicles do, any other outcome takes it out of SUMO. No
        replacement: the scenario's demand is the user's."""
        self._close_record(k, self._record(k, outcome, **collision))
        vid = self.vehicle_id[k]
        if in_sumo and outcome == "success" and not self.sumo_driven:
            self.bridge.release(vid, float(self.speed[k]))
        elif in_sumo and not (outcome == "success" and self.sumo_driven):
            self.bridge.remove_vehicle(vid)
        self.release(k)
