"""The comparison tables of a batch evaluation: ranks worked by hand, Table 1's bold and underline."""

from __future__ import annotations

import math

import pandas as pd

from mach3_sumo.results.kpi import KPIS, summarise
from mach3_sumo.results.tables import comparison, latex, markdown, ranks


def test_ranks_follow_each_kpis_direction_and_share_ties():
    assert ranks([80.0, 90.0, 85.0], "SR") == [None, 1, 2]  # higher is better
    assert ranks([5.0, 2.0, 2.0, 7.0], "CR") == [2, 1, 1, None]  # lower; a tie shares the best
    assert ranks([0.051, 0.049, 0.2], "Avg SCR") == [1, 1, 2]  # compared as printed, 0.05 and 0.05
    assert ranks([math.nan, 400.0], "ATS") == [None, 1]  # no successful AV: no ATS, no rank


def _summary(sr: float, cr: float) -> pd.DataFrame:
    episode = {k: 1.0 for k in KPIS} | {"SR": sr, "CR": cr, "OR": 0.0, "WR": 0.0, "TR": 100.0 - sr - cr}
    return summarise(pd.DataFrame([episode, episode]))


def test_markdown_puts_the_best_in_bold_and_the_second_underlined_per_network():
    table = comparison(
        [
            ("roundabout", "yield", _summary(90.0, 2.0)),
            ("roundabout", "cruise", _summary(50.0, 50.0)),
            ("roundabout", "sumo_like", _summary(99.0, 0.0)),
            ("intersection", "yield", _summary(95.0, 5.0)),
        ]
    )
    assert list(table.columns[:4]) == ["network", "policy", "SR avg", "SR std"]
    assert len(table) == 4 and table.loc[0, "SR avg"] == 90.0 and table.loc[0, "SR std"] == 0.0
    text = markdown(table, episodes=2)
    roundabout, intersection = text.split("### intersection")
    rows = {line.split(" | ")[0].strip("| "): line for line in roundabout.splitlines() if line.startswith("| ")}
    assert "**99.00 (0.00)**" in rows["sumo_like"] and "<u>90.00 (0.00)</u>" in rows["yield"]
    assert "| 50.00 (0.00) |" in rows["cruise"]  # third: plain
    assert "SR ↑ [%]" in roundabout and "CR ↓ [%]" in roundabout
    assert "| 95.00 (0.00) |" in intersection  # alone on its network: nothing to compare, no mark


def test_latex_splits_rates_from_performance_and_escapes_names():
    table = comparison([("roundabout", "hrl_itd3", _summary(90.0, 2.0)), ("roundabout", "yield", _summary(80.0, 1.0))])
    text = latex(table)
    assert text.count(r"\begin{tabular}") == 1 and text.count("Method &") == 2  # rates, then the rest
    assert r"hrl\_itd3 & \textbf{90.00 (0.00)}" in text
    assert r"\underline{2.00 (0.00)}" in text and r"\textbf{1.00 (0.00)}" in text  # CR: lower is better
    assert r"SR $\uparrow$ [\%]" in text and r"m/s$^3$" in text


def test_a_lone_policy_is_not_marked_and_a_missing_spread_is_a_dash():
    summary = _summary(90.0, 2.0)
    summary.loc[summary["kpi"] == "ATS", "std"] = float("nan")  # one episode with a success
    text = markdown(comparison([("roundabout", "yield", summary)]))
    assert "**" not in text and "<u>" not in text
    assert "1.00 (–)" in text
