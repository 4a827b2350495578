"""The record of one AV from entry to outcome: what the co-simulation hands to the tables (`results.kpi`)."""

from __future__ import annotations

from dataclasses import dataclass

OUTCOMES = ("success", "offroad", "no_trajectory", "timeout", "collision", "unfinished")
"""The ways an AV's run ends, in the order of the rate KPIs. `unfinished`: still driving when a run of the
user's own scenario (`evaluate --sumocfg`, `attach`) ended, by its step limit, SUMO's end or a stop; our own
episodes drain, so none of their AVs is unfinished."""


@dataclass(frozen=True)
class VehicleRecord:
    """What one AV did, from entry to its outcome."""

    vehicle_id: str
    route: str
    entry_step: int
    """Episode step at which SUMO inserted the AV."""
    end_step: int
    """Episode step of its outcome."""
    outcome: str
    """One of OUTCOMES."""
    steps: int
    """Primitive steps driven (end_step - entry_step)."""
    distance: float
    """Progress along its reference path [m]."""
    mean_abs_steer_rate: float
    """Mean |d steer / dt| over its steps [rad/s]; NaN (left out of the comfort KPIs) with fewer than two
    steps, as for the two below."""
    mean_abs_accel: float
    """Mean |acceleration| [m/s^2]."""
    mean_abs_jerk: float
    """Mean |d acceleration / dt| [m/s^3]."""
    collided_with: str = ""
    """Id of the vehicle it collided with (an AV or a background vehicle); '' without a collision."""
    collided_with_kind: str = ""
    """`av` or `background` for a collision, '' otherwise."""
    rear_ended: bool = False
    """The collision was a background vehicle running into the AV from behind (a rear-end by SUMO's driver:
    same direction of travel, its centre behind the AV's; `geometry.collision.struck_from_behind`)."""
    end_x: float = float("nan")
    """Where the AV ended: its body centre x [m] (network coordinates)."""
    end_y: float = float("nan")
    """... and y [m]."""
    red_light_runs: int = 0
    """Stop lines it crossed on red (detected by us: SUMO does not flag a moved vehicle that runs a red)."""
    priority_violations: int = 0
    """Junctions it entered from a minor link while it had to give way to a SUMO vehicle (`cosim`)."""
    junction_standstill: float = 0.0
    """Longest time [s] it stood (below 0.1 m/s) inside a junction."""
    at_fault: bool = False
    """In a collision: it was the striking vehicle (the other one's centre ahead of it along its heading,
    `geometry.collision.strikes`), or it had run a red light or entered a junction against the right of
    way on its way there."""
