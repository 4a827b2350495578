"""Per-AV records -> the paper's ten KPIs per episode -> CSV tables.

Episodes follow MetaDrive's multi-agent protocol (`cosim`): AVs enter during the first `horizon` steps,
then the episode runs on until every AV has ended, so every AV that entered ends with exactly one outcome
and SR + OR + WR + TR + CR + UR = 100 %. Definitions (DESIGN.md):

    SR, OR, WR, TR, CR   share of AVs [%] that succeeded, went off-road, had no valid trajectory,
                         timed out (past their own step limit, or still driving at the hard cap), collided
    UR                   share of AVs [%] still driving when a run of the user's own scenario ended
                         (unfinished: neither success nor failure); 0 in our own episodes, which drain
    EFF                  (N_succ - N_fail) per 1000 primitive steps of the episode's real length T_ep,
                         N_fail = every AV that ended otherwise than in success (the unfinished did not end)
    ATS                  mean steps from entry to success, successful AVs only [steps]
    Avg SCR              mean over AVs of mean |d steer / dt| [rad/s] (AVs that drove at least two steps)
    Avg Acc              mean over AVs of mean |acceleration| [m/s^2]
    Avg ACR              mean over AVs of mean |d acceleration / dt| (jerk) [m/s^3]
"""

from __future__ import annotations

from dataclasses import fields

import numpy as np
import pandas as pd

from ..sim.records import OUTCOMES, VehicleRecord

RATE_KPIS = ("SR", "OR", "WR", "TR", "CR", "UR")
"""The share of each outcome of OUTCOMES, in its order."""
KPIS = (*RATE_KPIS[:5], "EFF", "ATS", "Avg SCR", "Avg Acc", "Avg ACR", "RLV", "PV", "UR")
"""The paper's ten KPIs in its Table 1 order, red-light violations (RLV: AVs per episode that crossed a
stop line on red; 0 on networks without traffic lights), priority violations (PV: AVs per episode that
entered a junction from a minor link while a SUMO vehicle on the priority road had the right of way; 0
without SUMO's vehicles) and the unfinished (UR), appended after the others as it came later."""
KPI_UNITS = {
    "SR": "%",
    "OR": "%",
    "WR": "%",
    "TR": "%",
    "CR": "%",
    "UR": "%",
    "EFF": "1/1000 steps",
    "ATS": "steps",
    "Avg SCR": "rad/s",
    "Avg Acc": "m/s^2",
    "Avg ACR": "m/s^3",
    "RLV": "AVs",
    "PV": "AVs",
}


VEHICLE_COLUMNS = ("episode", *(f.name for f in fields(VehicleRecord)))


def episode_kpis(records: pd.DataFrame, episode_steps: int) -> dict[str, float]:
    """The KPIs of KPIS of one episode from its vehicle records and its real length [primitive steps] (NaN
    where no AV qualifies)."""
    count = len(records)
    shares = {
        kpi: 100.0 * float(np.sum(records["outcome"] == outcome)) / count if count else np.nan
        for kpi, outcome in zip(RATE_KPIS, OUTCOMES, strict=True)
    }
    successes = records["outcome"] == "success"
    n_succ = int(successes.sum())
    n_fail = count - n_succ - int(np.sum(records["outcome"] == "unfinished"))
    unfinished = shares.pop("UR")
    return {
        **shares,
        "EFF": (n_succ - n_fail) * 1000.0 / episode_steps,
        "ATS": float(records.loc[successes, "steps"].mean()) if n_succ else np.nan,
        "Avg SCR": float(records["mean_abs_steer_rate"].mean()) if count else np.nan,
        "Avg Acc": float(records["mean_abs_accel"].mean()) if count else np.nan,
        "Avg ACR": float(records["mean_abs_jerk"].mean()) if count else np.nan,
        "RLV": float(np.sum(records["red_light_runs"] > 0)) if "red_light_runs" in records else 0.0,
        "PV": float(np.sum(records["priority_violations"] > 0)) if "priority_violations" in records else 0.0,
        "UR": unfinished,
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
