"""Comparison tables of a batch evaluation: one row per (network, policy), rendered as the paper's Table 1.

`comparison` gathers the summaries of several runs into one frame with an avg and a std column per KPI (a
policy with several training runs: the mean over runs of each run's mean, and the std over runs);
`markdown` and `latex` print it as Table 1 does: one block per network, a row per policy, avg (std) per
KPI, the best value of each KPI in bold and the second best underlined (higher is better for SR and EFF,
lower for the rest).
"""

from __future__ import annotations

import math

import pandas as pd

from .kpi import KPI_UNITS, KPIS

HIGHER_IS_BETTER = ("SR", "EFF")
"""KPIs where a larger value is better; lower is better for the others."""


def comparison(runs: list[tuple[str, str, pd.DataFrame | list[pd.DataFrame]]]) -> pd.DataFrame:
    """One row per entry of `runs` (network, policy, its `kpi.summarise` table, or a list of them: the
    training runs of one learned policy): columns `network`, `policy`, `<KPI> avg` and `<KPI> std` for each
    KPI in Table 1 order, then `runs`. One summary: its avg and its std over episodes; several: the mean of
    their avgs and the std over runs (ddof 1)."""
    rows = []
    for network, policy, summaries in runs:
        by_kpi = [s.set_index("kpi") for s in (summaries if isinstance(summaries, list) else [summaries])]
        row: dict[str, object] = {"network": network, "policy": policy}
        for kpi in KPIS:
            means = pd.Series([float(s.loc[kpi, "avg"]) for s in by_kpi])
            row[f"{kpi} avg"] = float(means.mean())
            row[f"{kpi} std"] = float(by_kpi[0].loc[kpi, "std"]) if len(by_kpi) == 1 else float(means.std(ddof=1))
        row["runs"] = len(by_kpi)
        rows.append(row)
    columns = ["network", "policy", *(f"{k} {s}" for k in KPIS for s in ("avg", "std")), "runs"]
    return pd.DataFrame(rows, columns=columns)


def ranks(values: list[float], kpi: str) -> list[int | None]:
    """Rank of each value for `kpi` as printed (2 decimals): 1 for the best (ties share it), 2 for the
    second best, None for the rest and for missing values."""
    shown = [round(v, 2) if not math.isnan(v) else None for v in values]
    distinct = sorted({v for v in shown if v is not None}, reverse=kpi in HIGHER_IS_BETTER)
    order = {v: i + 1 for i, v in enumerate(distinct[:2])}
    return [order.get(v) if v is not None else None for v in shown]


def _cells(table: pd.DataFrame, bold, underline, missing: str) -> dict[str, list[list[str]]]:
    """Per network, the rows of formatted cells (policy first)."""
    blocks: dict[str, list[list[str]]] = {}
    for network, group in table.groupby("network", sort=False):
        names = zip(group["policy"], group["runs"], strict=True)
        columns = [[f"{p} ({n} runs)" if n > 1 else str(p) for p, n in names]]
        for kpi in KPIS:
            avg, std = group[f"{kpi} avg"].tolist(), group[f"{kpi} std"].tolist()
            cells = []
            marks = ranks(avg, kpi) if len(avg) > 1 else [None] * len(avg)  # one policy: nothing to compare
            for a, s, rank in zip(avg, std, marks, strict=True):
                spread = missing if math.isnan(s) else f"{s:.2f}"
                text = missing if math.isnan(a) else f"{a:.2f} ({spread})"
                cells.append(bold(text) if rank == 1 else underline(text) if rank == 2 else text)
            columns.append(cells)
        blocks[str(network)] = [list(row) for row in zip(*columns, strict=True)]
    return blocks


def _arrow(kpi: str) -> str:
    return "↑" if kpi in HIGHER_IS_BETTER else "↓"


def markdown(table: pd.DataFrame, episodes: int | None = None) -> str:
    """Table 1 in Markdown: a heading and a table per network; bold best, underlined (`<u>`) second."""
    lines = []
    several = "; std over runs for a policy of several runs" if (table["runs"] > 1).any() else ""
    for network, rows in _cells(table, lambda t: f"**{t}**", lambda t: f"<u>{t}</u>", "–").items():
        lines.append(f"### {network}" + (f" ({episodes} episodes per policy, avg (std){several})" if episodes else ""))
        lines.append("")
        lines.append("| policy | " + " | ".join(f"{k} {_arrow(k)} [{KPI_UNITS[k]}]" for k in KPIS) + " |")
        lines.append("|---|" + "---|" * len(KPIS))
        lines += ["| " + " | ".join(row) + " |" for row in rows]
        lines.append("")
    return "\n".join(lines)


def latex(table: pd.DataFrame) -> str:
    """Table 1 in LaTeX (booktabs): per network, the five rates, then the performance and comfort KPIs
    (and RLV), as the paper splits them; best in \\textbf, second \\underline."""
    units = {"%": r"\%", "1/1000 steps": r"1/1000 steps", "steps": "steps"}
    units.update({"rad/s": r"rad/s", "m/s^2": r"m/s$^2$", "m/s^3": r"m/s$^3$", "AVs": "AVs"})
    arrow = {"↑": r"$\uparrow$", "↓": r"$\downarrow$"}
    out = []
    blocks = _cells(table, lambda t: rf"\textbf{{{t}}}", lambda t: rf"\underline{{{t}}}", "--")
    halves = (KPIS[:5], KPIS[5:])
    width = max(len(half) for half in halves)
    for network, rows in blocks.items():
        out.append(r"\begin{tabular}{l" + "c" * width + "}")
        out.append(r"\toprule")
        out.append(rf"\multicolumn{{{width + 1}}}{{l}}{{{_escape(network)}}} \\")
        for half in halves:
            offset = 1 + KPIS.index(half[0])
            pad = " &" * (width - len(half))
            header = " & ".join(f"{_escape(k)} {arrow[_arrow(k)]} [{units[KPI_UNITS[k]]}]" for k in half)
            out.append(r"\midrule")
            out.append(rf"Method & {header}{pad} \\")
            out.append(r"\midrule")
            for row in rows:
                cells = " & ".join(row[offset : offset + len(half)])
                out.append(_escape(row[0]) + " & " + cells + pad + r" \\")
        out.append(r"\bottomrule")
        out.append(r"\end{tabular}")
        out.append("")
    return "\n".join(out)


def _escape(text: str) -> str:
    return text.replace("_", r"\_").replace("%", r"\%").replace("&", r"\&")
