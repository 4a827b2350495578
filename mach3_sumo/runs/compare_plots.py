"""The comparison's figures: where collisions and SSM conflicts happened on a layout, the measures per
layout and policy as bars with their intervals, and a sweep's heat maps."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd

EVENT_STYLE = {"collision": ("X", "#d62728", 60), "TTC": ("o", "#ff7f0e", 18), "PET": ("s", "#9467bd", 18),
               "DRAC": ("^", "#1f77b4", 18)}  # fmt: skip
"""Marker, colour and size of each kind of event on a conflict map."""


def conflict_map(events: pd.DataFrame, network, out: Path, title: str) -> None:
    """Draw where collisions and SSM conflicts happened on the network's lanes into the PNG `out`."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from ..io import atomic_write_bytes, figure_png
    from .render import draw_network

    figure, axis = plt.subplots(figsize=(7, 7))
    draw_network(axis, network)
    for kind, (marker, colour, size) in EVENT_STYLE.items():
        rows = events[events["kind"] == kind]
        label = "collision (ours)" if kind == "collision" else f"SSM {kind}"
        axis.scatter(rows["x"], rows["y"], marker=marker, c=colour, s=size, label=f"{label}: {len(rows)}", zorder=6)
    if len(events):  # zoom to where things happened, with the junction in view
        x, y = events["x"], events["y"]
        pad = 30.0
        axis.set_xlim(x.min() - pad, x.max() + pad)
        axis.set_ylim(y.min() - pad, y.max() + pad)
    axis.set_aspect("equal")
    axis.set_xlabel("x [m]")
    axis.set_ylabel("y [m]")
    axis.set_title(title, fontsize=10)
    axis.legend(loc="lower right", fontsize=8)
    atomic_write_bytes(out, figure_png(figure, dpi=100))


def comparison_plot(table: pd.DataFrame, out: Path) -> None:
    """Bars per measure (SR, CR, served and unserved demand, AV delay, control delay with its 95 % interval
    as error bars, human time loss, SSM conflicts), one group per layout and one bar per policy, into the
    PNG `out`."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from ..io import atomic_write_bytes, figure_png

    measures = [
        ("SR", "SR [%]"),
        ("CR", "CR [%]"),
        ("served [veh/h]", "served [veh/h]"),
        ("unserved [veh/period]", "unserved [veh per period]"),
        ("AV delay [s]", "AV delay vs free flow [s]"),
        ("control delay [s]", "control delay [s] (95 % interval)"),
        ("human time loss [s]", "SUMO drivers' time loss [s]"),
        ("SSM conflicts [1/h]", "SSM conflicts [1/h]"),
    ]
    layouts, policies = list(dict.fromkeys(table["network"])), list(dict.fromkeys(table["policy"]))
    figure, axes = plt.subplots(2, 4, figsize=(17, 7))
    width = 0.8 / len(policies)
    for axis, (column, label) in zip(axes.ravel(), measures, strict=False):
        named = column.replace(" [", " +- [")  # the column of its interval's half-width, where one exists
        interval = named if named != column and named in table else None
        for j, policy in enumerate(policies):
            rows = table[table["policy"] == policy].set_index("network").reindex(layouts)
            error = rows[interval] if interval else None
            axis.bar(np.arange(len(layouts)) + j * width, rows[column], width, yerr=error, capsize=3, label=policy)
        axis.set_xticks(np.arange(len(layouts)) + width * (len(policies) - 1) / 2, layouts, fontsize=8)
        axis.set_ylabel(label)
        axis.set_ylim(bottom=0)
        axis.grid(axis="y", alpha=0.3)
    axes[0, 0].legend(fontsize=8)
    figure.suptitle("layouts under the same demand, vehicles of the analysis period (bars: mean over the episodes)")
    figure.tight_layout()
    atomic_write_bytes(out, figure_png(figure, dpi=100))


def sweep_heatmaps(sweep: pd.DataFrame, out: Path) -> None:
    """A sweep's heat maps into the PNG `out`: per layout and policy (a column each), the junction's
    control delay [s] and SSM conflicts [1/h] against AV share (x) and demand (y), values written in."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from ..io import atomic_write_bytes, figure_png

    cases = list(dict.fromkeys(zip(sweep["network"], sweep["policy"], strict=True)))
    demands, av_shares = list(dict.fromkeys(sweep["demand"])), sorted(set(sweep["av_share"]))
    measures = [("control delay [s]", "control delay [s]"), ("SSM conflicts [1/h]", "SSM conflicts [1/h]")]
    figure, axes = plt.subplots(2, len(cases), figsize=(4.2 * len(cases), 7), squeeze=False)
    for column, (network, policy) in enumerate(cases):
        rows = sweep[(sweep["network"] == network) & (sweep["policy"] == policy)]
        for row, (measure, label) in enumerate(measures):
            # a point that measured nothing (no trip finished) stays in the grid, blank
            grid = rows.pivot_table(index="demand", columns="av_share", values=measure, dropna=False)
            grid = grid.reindex(index=demands, columns=av_shares)
            axis = axes[row, column]
            image = axis.imshow(grid.to_numpy(dtype=float), cmap="viridis", aspect="auto", origin="lower")
            for (i, j), value in np.ndenumerate(grid.to_numpy(dtype=float)):
                light = np.isfinite(value) and image.norm(value) > 0.6  # viridis runs from dark blue to yellow
                axis.text(j, i, f"{value:.1f}", ha="center", va="center", color="black" if light else "white",
                          fontsize=8)  # fmt: skip
            axis.set_xticks(range(len(av_shares)), [f"{s:g}" for s in av_shares])
            axis.set_yticks(range(len(demands)), demands)
            axis.set_xlabel("AV share")
            axis.set_ylabel("demand [veh/h per approach]")
            axis.set_title(f"{policy} on {network}: {label}", fontsize=9)
            figure.colorbar(image, ax=axis)
    figure.tight_layout()
    atomic_write_bytes(out, figure_png(figure, dpi=100))
