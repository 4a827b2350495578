"""What an HLL may read of the co-simulation: a read-only `WorldView`."""

from __future__ import annotations

import numpy as np


class WorldView:
    """What an HLL may read of the co-simulation, read-only: the slot arrays (`active`, `x`, `y`, `heading`,
    `speed`, `steer`, `accel`, `s`, `d`, `route`), body-box centres, background vehicles, the network and
    the vehicle model. `slots` are the slots the HLL decides for. The arrays are views of the live state,
    valid for the decision at hand (the simulation moves on in place)."""

    _ARRAYS = (
        "active", "x", "y", "heading", "speed", "steer", "accel", "s", "d", "route", "background_pose", "stop_line",
        "signal_ahead", "signal_priority",
    )  # fmt: skip

    def __init__(self, sim, slots: np.ndarray):
        """`sim`: the co-simulation (`sim.cosim.CoSimulation`, which imports this module)."""
        self._sim = sim
        self.slots = read_only(np.asarray(slots, dtype=np.int64))
        self.network = sim.network
        self.vehicle = sim.vehicle
        self.step_count = sim.step_count
        self.planner_sees_others = sim.planner_sees_others
        """The planner below the HLL keeps clear of the other vehicles (`[planner] interaction`)."""

    def __getattr__(self, name: str) -> np.ndarray:
        if name in WorldView._ARRAYS:
            return read_only(getattr(self._sim, name))
        raise AttributeError(name)

    @property
    def background(self) -> dict[str, tuple[float, float]]:
        """Background vehicle id -> (half length, half width) [m] (a copy)."""
        return dict(self._sim.background)

    def box_centres(self) -> np.ndarray:
        """(N, 2) body-box centres of every slot [m]."""
        return read_only(self._sim.box_centres())

    @property
    def signalised(self) -> bool:
        """The network has traffic lights."""
        return self._sim.signalised


def read_only(array: np.ndarray) -> np.ndarray:
    """A view of `array` that cannot be written through."""
    view = array.view()
    view.flags.writeable = False
    return view
