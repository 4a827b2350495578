"""The entry queue: AVs on their way into the co-simulation's slots, and the SUMO-driven cars of
`background_count`.

AVs enter only at decision steps (multiples of D), so every HLL decides on one shared clock and every
planning interval of an AV is D steps long. A queued AV takes a free slot at once; it is offered to SUMO's
insertion in the step that ends at a decision step, and one SUMO found no room for then is withdrawn and
offered again at the next. Past the insertion horizon nobody new enters."""

from __future__ import annotations

import collections

import numpy as np
import pandas as pd

from .bridge import SumoBridge
from .network import Network
from .slots import SlotTable
from .traffic import AV_TYPE, BACKGROUND_TYPE, Placement

HUMAN_PREFIX = "human"
"""Id prefix of the SUMO-driven cars of `background_count` (`human0`, `human1`, ...)."""


class EntryQueue:
    """AVs queued for a slot or for SUMO's insertion.

    Args:
        slots: the slot table queued AVs take their slots in.
        network: the network (the routes' SUMO ids).
        bridge: the SUMO bridge AVs are offered to SUMO's insertion through.
        decision_interval: D, our steps between two decisions [steps].
        horizon: the last episode step at which AVs may enter (exclusive) [steps].
    """

    def __init__(self, slots: SlotTable, network: Network, bridge: SumoBridge, decision_interval: int, horizon: int):
        self.slots, self.network, self.bridge = slots, network, bridge
        self.decision_interval, self.horizon = decision_interval, horizon
        self.next_id = 0
        """Number of the next AV's id (`av0`, `av1`, ...)."""
        self.humans = 0
        """SUMO-driven cars of `background_count` added so far this episode (their ids count up)."""
        self.pending_route: dict[str, int] = {}
        """Route of each AV that holds a slot and has not entered yet."""
        self.arrivals: collections.deque[tuple[int, Placement, str]] = collections.deque()
        """With a demand: AVs that have not arrived yet, or found no free slot, (arrival step, placement,
        id)."""
        self.waiting: dict[str, Placement] = {}
        """AVs queued for a slot and not yet inserted by SUMO, with where they enter."""
        self.offered: list[str] = []
        """Waiting AVs handed to SUMO's insertion for the step now running."""

    @property
    def pending(self) -> bool:
        """Some AV of this episode has not entered yet (waiting in a slot, or still to arrive)."""
        return bool(self.waiting or self.arrivals)

    def clear(self) -> None:
        """Forget the last episode's queue (the slot table is cleared apart)."""
        self.next_id = 0
        self.pending_route.clear()
        self.waiting.clear()
        self.arrivals.clear()

    def entry_at(self, step: int) -> bool:
        """AVs may enter at episode step `step`: a decision step within the insertion horizon."""
        return step % self.decision_interval == 0 and step < self.horizon

    def open_after(self, step: int) -> bool:
        """AVs may still enter at the first decision step after episode step `step`."""
        return self.entry_at((step // self.decision_interval + 1) * self.decision_interval)

    def queue(self, placement: Placement, slot: int | None = None, vid: str | None = None) -> None:
        """Queue a new AV (`vid`, else the next `av<k>`) for SUMO's insertion at the next decision step; it
        takes a free slot now (`slot`, else the first) and becomes active once inserted."""
        if slot is None:
            slot = int(self.slots.free_slots()[0])
        if vid is None:
            vid = f"av{self.next_id}"
            self.next_id += 1
        self.slots.claim(slot, vid)
        self.pending_route[vid] = placement.route  # the slot keeps its finished AV's route until insertion
        self.waiting[vid] = placement

    def entered(self, vid: str) -> int:
        """SUMO inserted AV `vid`: it waits no more; returns its route."""
        self.waiting.pop(vid, None)
        return self.pending_route.pop(vid)

    def offer(self) -> None:
        """Hand every waiting AV to SUMO's insertion for the coming step."""
        for vid, placement in self.waiting.items():
            self.bridge.add_vehicle(
                vid, self.network.routes[placement.route].id, AV_TYPE, placement.lane, placement.pos, placement.speed
            )
        self.offered = list(self.waiting)

    def withdraw(self) -> None:
        """Take back the offered AVs SUMO found no room for: they wait for the next decision step."""
        for vid in self.offered:
            if vid in self.waiting:
                self.bridge.remove_vehicle(vid)
        self.offered = []

    def add_humans(self, placements: list[Placement]) -> None:
        """This episode's SUMO-driven cars of `background_count`, numbered from `human0`."""
        self.humans = 0
        for placement in placements:
            self.add_human(placement)

    def add_human(self, placement: Placement) -> None:
        """Queue one SUMO-driven car of `background_count` (SUMO inserts it when there is room)."""
        route = self.network.routes[placement.route].id
        self.bridge.add_vehicle(
            f"{HUMAN_PREFIX}{self.humans}", route, BACKGROUND_TYPE, placement.lane, placement.pos, placement.speed
        )
        self.humans += 1

    def schedule(self, arrivals: pd.DataFrame, step_length: float) -> None:
        """An episode's demand (`sim.arrivals.place`): its AVs arrive at the first step at or after their
        time [s], SUMO's drivers are handed to SUMO now to depart at theirs (SUMO inserts them when there is
        room, as its flows would)."""
        routes = self.network.routes
        for row in arrivals.itertuples(index=False):
            if row.kind == "av":
                placement = Placement(row.route, routes[row.route].entry_lane, "base", "desired")
                self.arrivals.append((int(np.ceil(row.time_s / step_length - 1e-9)), placement, row.id))
            else:
                route = routes[row.route].id
                self.bridge.add_vehicle(row.id, route, BACKGROUND_TYPE, "best", "base", "max", row.time_s)

    def admit(self, step: int) -> None:
        """Queue the AVs of the demand that have arrived by episode step `step`, as far as slots are free
        (the others wait, in arrival order, for a slot)."""
        free = int(np.count_nonzero(self.slots.vehicle_id == ""))
        while self.arrivals and self.arrivals[0][0] <= step and free:
            _, placement, vid = self.arrivals.popleft()
            self.queue(placement, vid=vid)
            free -= 1

    def drop_waiting(self) -> None:
        """Past the last entry step: the AVs still waiting never enter (and are never counted)."""
        self.arrivals.clear()
        for vid in self.waiting:
            self.slots.release(self.slots.slot_of(vid))
            self.pending_route.pop(vid)
        self.waiting.clear()
