"""The slot table: the state of N AVs in arrays with a leading slot axis and an `active` mask. A slot holds
one AV from its queueing to its outcome, then frees for the next.

Every slot is computed every step (arrays of N, no gathers); an inactive slot is parked far outside the
network, 20 m from the next one, so it never collides, and its results are masked out."""

from __future__ import annotations

import numpy as np

from ..config import VehicleConfig
from .vehicle import from_sumo_angle, offset_along, wrap_angle

PARK_XY = (1e6, 1e6)
STANDSTILL_SPEED = 0.1
"""[m/s] Below this an AV stands (for its junction standstill, `junction_wait`)."""
"""Where inactive slots wait, far outside any network [m]."""


class SlotTable:
    """Per-slot state of N AVs: who holds each slot, its pose, controls, comfort sums and Frenet coordinates.

    Args:
        n: slots.
        vehicle: our AV's dimensions.
    """

    def __init__(self, n: int, vehicle: VehicleConfig):
        self.vehicle = vehicle
        self.active = np.zeros(n, dtype=bool)
        """The slot's AV is driving (SUMO inserted it, and it has no outcome yet)."""
        self.vehicle_id = np.full(n, "", dtype=object)
        """Id of the AV holding the slot, driving or queued ('' when free)."""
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
        self.entry_step = np.zeros(n, dtype=np.int64)
        self.steps = np.zeros(n, dtype=np.int64)
        """Steps the slot's AV has driven."""
        self.planner_sees_others = False
        """The planner driving these AVs keeps clear of the other vehicles (set by `env.driver`; HLLs read it
        through `WorldView`, and may leave SUMO's drivers to it)."""
        self.stop_line = np.full(n, np.inf)
        """Per slot: the rear-axle arc length [m] the AV must stay behind (a red light's stop line, less
        STOP_MARGIN; a yellow one it can still stop for comfortably; a junction it must give way at), inf
        when none."""
        self._junction_wait = np.zeros((2, n))
        self.junction_wait, self.junction_wait_max = self._junction_wait
        """Per slot: how long [s] its AV has stood inside a junction (below STANDSTILL_SPEED) until now, and
        the longest such standstill of its run."""
        self._slot_of: dict[str, int] = {}
        self._ended: list[int] = []
        """Slots whose AV ended in the last step: they keep its final pose until the next step parks them."""
        self.park(np.arange(n))

    def slot_of(self, vehicle_id: str) -> int | None:
        """The slot of an AV that is driving or queued for insertion (None otherwise)."""
        return self._slot_of.get(vehicle_id)

    def holds(self, vehicle_id: str) -> bool:
        """A slot holds the AV `vehicle_id` (driving or queued)."""
        return vehicle_id in self._slot_of

    def free_slots(self) -> np.ndarray:
        """Slots no AV holds."""
        return np.flatnonzero(self.vehicle_id == "")

    def claim(self, k: int, vehicle_id: str) -> None:
        """AV `vehicle_id` takes slot k."""
        self.vehicle_id[k] = vehicle_id
        self._slot_of[vehicle_id] = k

    def release(self, k: int) -> None:
        """Slot k is free again."""
        del self._slot_of[self.vehicle_id[k]]
        self.vehicle_id[k] = ""

    def clear_slots(self) -> None:
        """Every slot free, inactive and parked."""
        self.active[:] = False
        self.park(np.arange(len(self.active)))
        self._ended = []
        self.vehicle_id[:] = ""
        self._slot_of.clear()

    def park(self, k: np.ndarray) -> None:
        """Move slots k to their places far outside the network, standing."""
        self.x[k] = PARK_XY[0] + 20.0 * np.asarray(k)
        self.y[k] = PARK_XY[1]
        self.speed[k] = 0.0

    def keep_final_pose(self, k: int) -> None:
        """Slot k's AV ended in this step: the slot keeps its final pose (for a last observation) until the
        next step parks it."""
        self._ended.append(k)

    def park_ended(self) -> None:
        """Park the slots whose AV ended in the last step."""
        if self._ended:
            self.park(np.array(self._ended))
            self._ended = []

    def start(self, k: int, rear: np.ndarray, heading: float, speed: float, step: int) -> None:
        """Slot k's AV enters at episode step `step` with its rear axle at `rear` [m], `heading` [rad] and
        `speed` [m/s]: controls, comfort sums and stop line start afresh."""
        self.x[k], self.y[k], self.heading[k], self.speed[k] = rear[0], rear[1], heading, speed
        self.steer[k] = self.accel[k] = 0.0
        self.steps[k] = 0
        self._sum_steer_rate[k] = self._sum_accel[k] = self._sum_jerk[k] = 0.0
        self.entry_step[k] = step
        self.stop_line[k] = np.inf
        self.junction_wait[k] = self.junction_wait_max[k] = 0.0

    def track_junction_waits(self, inside: np.ndarray, dt: float) -> None:
        """Add a step of `dt` [s] to the standstill of the active AVs standing `inside` (N,) a junction."""
        standing = self.active & inside & (self.speed < STANDSTILL_SPEED)
        self.junction_wait[:] = np.where(standing, self.junction_wait + dt, 0.0)
        np.maximum(self.junction_wait_max, self.junction_wait, out=self.junction_wait_max)

    def box_centres(self) -> np.ndarray:
        """(N, 2) body-box centres of every slot [m]."""
        return offset_along(self.x, self.y, self.heading, self.vehicle.rear_to_centre)

    def comfort_means(self, k: int) -> tuple[float, float, float]:
        """Slot k's mean |steering rate| [rad/s], |acceleration| [m/s^2] and |jerk| [m/s^3] so far (NaN for an
        AV that drove fewer than two steps: it has no rates, and is left out of the comfort means)."""
        steps = int(self.steps[k])
        if steps <= 1:
            return np.nan, np.nan, np.nan
        return (
            float(self._sum_steer_rate[k] / (steps - 1)),
            float(self._sum_accel[k] / steps),
            float(self._sum_jerk[k] / (steps - 1)),
        )

    def record_controls(self, active, steer, accel, prev_steer, prev_accel, dt: float) -> None:
        """Store the applied controls of the active slots and add them to the comfort KPI sums (step `dt` [s])."""
        prev_steer, prev_accel = np.array(prev_steer), np.array(prev_accel)  # they may be our own rows
        self.steer[:] = np.where(active, steer, self.steer)
        self.accel[:] = np.where(active, accel, self.accel)
        self.steps += active
        has_prev = active & (self.steps >= 2)
        self._sum_accel += np.where(active, np.abs(accel), 0.0)
        self._sum_steer_rate += np.where(has_prev, np.abs(steer - prev_steer) / dt, 0.0)
        self._sum_jerk += np.where(has_prev, np.abs(accel - prev_accel) / dt, 0.0)

    def read_sumo_driven(self, idx: np.ndarray, poses: dict, dt: float) -> None:
        """Slots `idx` were driven by SUMO for a step of `dt` [s]: their pose, speed and acceleration from SUMO's
        `poses` (vehicle id -> front-bumper x, y [m], SUMO angle [deg], speed [m/s], acceleration [m/s^2]);
        steering estimated from the yaw change."""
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
        self.record_controls(mask, steer, accel, self.steer, self.accel, dt)
