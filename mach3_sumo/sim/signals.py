"""Traffic lights for our AVs: each AV's next light, read from SUMO every SUMO step, gives the stop line it
must stay behind, and the red lights it crossed are counted (SUMO does not flag a moved vehicle's)."""

from __future__ import annotations

import numpy as np

from .bridge import SumoBridge

RED = frozenset("rRu")
"""SUMO link states an AV must stop for (red; red-yellow)."""
YELLOW = frozenset("yY")
"""SUMO link states an AV stops for when it can do so comfortably."""
COMFORT_DECEL = 3.0
"""Deceleration [m/s^2] up to which an AV stops for a yellow light (beyond it, it goes on)."""
STOP_MARGIN = 0.5
"""An AV stops with its front bumper this far [m] behind a stop line."""


class Signals:
    """Per slot, the last reading of the AV's next traffic light, and the reds it ran this drive.

    Args:
        n: slots.
        bridge: the SUMO bridge the lights are read through.
    """

    def __init__(self, n: int, bridge: SumoBridge):
        self.bridge = bridge
        self.priority_green = np.zeros(n, dtype=bool)
        """Per slot: the next light shows a priority green (SUMO's G) for the AV's link."""
        self.minor_green = np.zeros(n, dtype=bool)
        """Per slot: the next light shows a minor green (SUMO's g, a permissive left turn): the AV goes, but
        gives way to the links SUMO's right-of-way table puts before its own (`Priority`)."""
        self.ahead = np.full(n, np.inf)
        self._red = np.zeros(n, dtype=bool)
        self._tls, self._index = np.full(n, "", dtype=object), np.full(n, -1, dtype=np.int64)
        """Last reading per slot: distance from the front bumper to the next traffic light's stop line [m]
        (inf when none is ahead), whether it was red, and its link (light id, link index)."""
        self.red_runs = np.zeros(n, dtype=np.int64)
        """Stop lines each AV crossed on red this drive."""
        self._stopping = np.zeros(n, dtype=bool)
        """Per slot: it was stopping for a yellow at the last reading (it keeps stopping while it stays yellow)."""

    def enter(self, k: int) -> None:
        """A new AV in slot k: no light read yet, no red run."""
        self.red_runs[k] = 0
        self.ahead[k], self._red[k], self._stopping[k] = np.inf, False, False

    def read(
        self,
        slots: np.ndarray,
        vehicle_ids: list[str],
        speed: np.ndarray,
        s: np.ndarray,
        step_length: float,
        stop_line: np.ndarray,
    ) -> None:
        """Each active AV's next traffic light (`slots`, with their ids, speeds [m/s] and rear-axle arc
        lengths [m]): the stop line to obey, written into `stop_line` (red; yellow when it can still stop
        at COMFORT_DECEL, and then for as long as it stays yellow: one that braked for a yellow and went on
        once it no longer could stop comfortably reached the line as it turned red; inf for every other
        slot), and whether it crossed one on red in this SUMO step of `step_length` [s] (the line it had
        ahead is gone, was red at the last reading, when it was within this step's reach, and is red still:
        a light that turned green during the step lets a car waiting at the line go, as SUMO's drivers do
        at 1 s steps)."""
        stop_line[:] = np.inf
        self.priority_green[:] = self.minor_green[:] = False
        if not len(slots):
            return
        distance, states, links = self.bridge.next_signals(vehicle_ids)
        red = np.array([state in RED for state in states], dtype=bool)
        yellow = np.array([state in YELLOW for state in states], dtype=bool)
        passed = np.isfinite(self.ahead[slots]) & (distance > self.ahead[slots] + 1.0)
        reach = speed * step_length + 1.0
        crossed = np.flatnonzero(passed & self._red[slots] & (self.ahead[slots] <= reach))
        if len(crossed):
            ran = slots[crossed]
            still = self.bridge.signal_states(list(zip(self._tls[ran], self._index[ran], strict=True)))
            self.red_runs[ran] += np.array([state in RED for state in still], dtype=np.int64)
        stoppable = distance >= speed**2 / (2.0 * COMFORT_DECEL)
        obey = red | (yellow & (stoppable | self._stopping[slots]))
        self._stopping[slots] = yellow & obey
        stop_line[slots] = np.where(obey, s + distance - STOP_MARGIN, np.inf)
        self.ahead[slots], self._red[slots] = distance, red
        self._tls[slots] = [tls for tls, _ in links]
        self._index[slots] = [index for _, index in links]
        self.priority_green[slots] = np.array([state == "G" for state in states], dtype=bool)
        self.minor_green[slots] = np.array([state == "g" for state in states], dtype=bool)
