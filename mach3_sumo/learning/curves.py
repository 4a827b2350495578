"""Training curves: the periodic evaluation's SR and CR (evaluation seeds 0, 1, ...) against primitive
simulation steps and against wall time, with the training AVs' recent CR, as a PNG."""

from __future__ import annotations

from pathlib import Path

import pandas as pd

from ..io import atomic_write_bytes, figure_png


def plot_training(log: pd.DataFrame, out: str | Path, title: str) -> None:
    """Draw a train.csv log into the PNG file `out` (atomically)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    if "eval_SR" not in log:  # a run without periodic evaluation
        log = log.assign(eval_SR=float("nan"), eval_CR=float("nan"))
    evaluated = log.dropna(subset=["eval_SR"])
    figure, axes = plt.subplots(1, 2, figsize=(10, 4), sharey=True)
    for axis, column, label in ((axes[0], "steps", "primitive simulation steps"), (axes[1], "wall_s", "wall time [s]")):
        axis.plot(evaluated[column], evaluated["eval_SR"], "o-", label="SR (evaluation)")
        axis.plot(evaluated[column], evaluated["eval_CR"], "s-", label="CR (evaluation)")
        axis.plot(log[column], log["recent_CR"], ":", alpha=0.5, label="CR (last 200 training AVs)")
        axis.set_xlabel(label)
        axis.grid(alpha=0.3)
    axes[0].set_ylabel("share of AVs [%]")
    axes[0].set_ylim(0, 100)
    axes[0].legend()
    figure.suptitle(title)
    figure.tight_layout()
    atomic_write_bytes(out, figure_png(figure, dpi=100))
