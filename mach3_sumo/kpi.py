"""Per-AV records -> the paper's ten KPIs per episode -> CSV tables.

Episodes follow MetaDrive's multi-agent protocol (`cosim`): AVs enter during the first `horizon` steps,
then the episode runs on until every AV has ended, so every AV that entered ends with exactly one outcome
and SR + OR + WR + TR + CR = 100 %. Definitions (DESIGN.md):

    SR, OR, WR, TR, CR   share of AVs [%] that succeeded, went off-road, had no valid trajectory,
                         timed out (past their own step limit, or still driving at the hard cap), collided
    EFF                  (N_succ - N_fail) per 1000 primitive steps of the episode's real length T_ep,
                         N_fail = every non-success
    ATS                  mean steps from entry to success, successful AVs only [steps]
    Avg SCR              mean over AVs of mean |d steer / dt| [rad/s] (AVs that drove at least two steps)
    Avg Acc              mean over AVs of mean |acceleration| [m/s^2]
    Avg ACR              mean over AVs of mean |d acceleration / dt| (jerk) [m/s^3]
"""

from __future__ import annotations

from dataclasses import dataclass, fields

import numpy as np
import pandas as pd

OUTCOMES = ("success", "offroad", "no_trajectory", "timeout", "collision")
"""The five ways an AV's run ends, in the order of the rate KPIs."""
RATE_KPIS = ("SR", "OR", "WR", "TR", "CR")
KPIS = (*RATE_KPIS, "EFF", "ATS", "Avg SCR", "Avg Acc", "Avg ACR", "RLV", "PV")
"""The paper's ten KPIs in its Table 1 order, red-light violations (RLV: AVs per episode that crossed a
stop line on red; 0 on networks without traffic lights) and priority violations (PV: AVs per episode that
entered a junction from a minor link while a SUMO vehicle on the priority road had the right of way; 0
without SUMO's vehicles)."""
KPI_UNITS = {
    "SR": "%",
    "OR": "%",
    "WR": "%",
    "TR": "%",
    "CR": "%",
    "EFF": "1/1000 steps",
    "ATS": "steps",
    "Avg SCR": "rad/s",
    "Avg Acc": "m/s^2",
    "Avg ACR": "m/s^3",
    "RLV": "AVs",
    "PV": "AVs",
}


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


VEHICLE_COLUMNS = ("episode", *(f.name for f in fields(VehicleRecord)))


def episode_kpis(records: pd.DataFrame, episode_steps: int) -> dict[str, float]:
    """The ten KPIs of one episode from its vehicle records and its real length [primitive steps] (NaN where
    no AV qualifies)."""
    count = len(records)
    shares = {
        kpi: 100.0 * float(np.sum(records["outcome"] == outcome)) / count if count else np.nan
        for kpi, outcome in zip(RATE_KPIS, OUTCOMES, strict=True)
    }
    successes = records["outcome"] == "success"
    n_succ = int(successes.sum())
    return {
        **shares,
        "EFF": (n_succ - (count - n_succ)) * 1000.0 / episode_steps,
        "ATS": float(records.loc[successes, "steps"].mean()) if n_succ else np.nan,
        "Avg SCR": float(records["mean_abs_steer_rate"].mean()) if count else np.nan,
        "Avg Acc": float(records["mean_abs_accel"].mean()) if count else np.nan,
        "Avg ACR": float(records["mean_abs_jerk"].mean()) if count else np.nan,
        "RLV": float(np.sum(records["red_light_runs"] > 0)) if "red_light_runs" in records else 0.0,
        "PV": float(np.sum(records["priority_violations"] > 0)) if "priority_violations" in records else 0.0,
    }


def summarise(episodes: pd.DataFrame) -> pd.DataFrame:
    """Average and standard deviation (over episodes, ddof 0 for one episode) per KPI, Table 1 order."""
    ddof = 1 if len(episodes) > 1 else 0
    return pd.DataFrame(
        {
            "kpi": list(KPIS),
            "unit": [KPI_UNITS[k] for k in KPIS],
            "avg": [episodes[k].mean() for k in KPIS],
            "std": [episodes[k].std(ddof=ddof) for k in KPIS],
        }
    )


def format_summary(summary: pd.DataFrame) -> str:
    """The summary as the paper prints it: avg (std) per KPI."""
    width = max(len(k) for k in KPIS)
    lines = [f"{'KPI':<{width}}  {'avg (std)':>20}  unit"]
    for row in summary.itertuples():
        lines.append(f"{row.kpi:<{width}}  {f'{row.avg:.2f} ({row.std:.2f})':>20}  {row.unit}")
    return "\n".join(lines)
