"""`compare.html`: the comparison as one self-contained page an engineer can mail: what was run and how it
was measured, the summary, the layouts' paired differences, the approaches, and every plot inlined (the
layouts are drawn in their conflict maps); no external resource, the CSVs linked beside it."""

from __future__ import annotations

import base64
import html
from pathlib import Path

import pandas as pd

from .compare import SUMMARY_COLUMNS

METHOD = (
    "Every layout and policy ran the same seeds under the same demand: one seeded stream of arrivals, vehicle "
    "for vehicle the same on every layout (approaches named by compass point, turning movements left, "
    "through, right, u), AVs a share of it, the rest SUMO's own drivers, with SUMO writing its trip "
    "information, queue and surrogate-safety (SSM) outputs. As the Highway Capacity Manual works, a warm-up "
    "is not measured; the vehicles that arrived in the analysis period are, finished or not, and the run went "
    "on until they had left or a cap. Control delay of a vehicle is the time it lost against its ideal speed "
    "(SUMO's timeLoss) plus the time from its arrival to its entry; an unfinished vehicle counts with its delay "
    "so far, and is unserved. A free-flow run of each layout and policy (120 veh/h in all) gives the "
    "geometric delay, a saturated run (3000 veh/h on every approach) the capacity of each approach and so "
    "the volume-to-capacity ratio. The level of service follows HCM's thresholds (unsignalised: A up to 10 s, "
    "B 15, C 25, D 35, E 50, F above; signalised: 10, 20, 35, 55, 80), F wherever v/c exceeds 1, and on a "
    "roundabout from the control delay less the geometric delay. The junction's control delay carries the "
    "half-width of its 95 % t-interval over the episodes' means, and a layout's difference to the first "
    "layout is paired on the same seeds. SSM conflicts are vehicle pairs with TTC below 1.5 s, PET below "
    "1.5 s or DRAC above 3 m/s^2, by kind (crossing, rear-end, merging) from SUMO's encounter types."
)
"""The method paragraph of the page."""

STYLE = (
    "body{font-family:sans-serif;margin:2em;max-width:80em;color:#222}"
    "table{border-collapse:collapse;margin:1em 0;font-size:90%}"
    "th,td{border:1px solid #bbb;padding:0.25em 0.5em;text-align:right}th{background:#eee}"
    "img{max-width:100%;border:1px solid #ddd;margin:0.5em 0}"
)


def compare_html(
    title: str,
    header: str,
    table: pd.DataFrame,
    per_approach: pd.DataFrame,
    per_movement: pd.DataFrame,
    differences: pd.DataFrame,
    images: list[Path],
    csvs: list[str],
) -> str:
    """The page: `header` (what ran), the method, the summary (`SUMMARY_COLUMNS` of `table`), the
    paired differences, the approaches and their movements, the PNG files `images` inlined as data URIs
    (captioned by their names), and links to the CSV files `csvs` (names beside the page)."""
    parts = [
        f"<h1>{html.escape(title)}</h1>",
        f"<p>{html.escape(header)}</p>",
        f"<h2>Method</h2><p>{html.escape(METHOD)}</p>",
        "<h2>Layouts and policies</h2>",
        _table(table[[c for c in SUMMARY_COLUMNS if c in table]]),
    ]
    if len(differences):
        parts += ["<h2>Differences to the first layout (paired, same seeds)</h2>", _table(differences)]
    parts += ["<h2>Per approach</h2>", _table(per_approach)]
    parts += ["<h2>Per approach and turning movement</h2>", _table(per_movement), "<h2>Plots</h2>"]
    for image in images:
        data = base64.b64encode(Path(image).read_bytes()).decode()
        name = html.escape(Path(image).name)
        parts.append(
            f'<figure><img alt="{name}" src="data:image/png;base64,{data}"><figcaption>{name}</figcaption></figure>'
        )
    links = " ".join(f'<a href="{html.escape(name)}">{html.escape(name)}</a>' for name in csvs)
    parts.append(f"<h2>Data</h2><p>Beside this page: {links}</p>")
    body = "\n".join(parts)
    return (
        f'<!doctype html>\n<html lang="en"><head><meta charset="utf-8"><title>{html.escape(title)}</title>'
        f"<style>{STYLE}</style></head>\n<body>\n{body}\n</body></html>\n"
    )


def _table(frame: pd.DataFrame) -> str:
    """A table as HTML, numbers with two decimals, no index."""
    return frame.to_html(index=False, float_format=lambda value: f"{value:.2f}", na_rep="–", border=0)
