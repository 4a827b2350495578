"""Plot a training log: evaluation SR and CR (seeds 0..) against primitive steps and against wall time.

    .venv/bin/python training/plot.py training/checkpoints/mach3-intersection/train.csv
writes curve.png beside the log."""

import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import pandas as pd  # noqa: E402

log_path = Path(sys.argv[1])
log = pd.read_csv(log_path)
evaluated = log.dropna(subset=["eval_SR"])
figure, axes = plt.subplots(1, 2, figsize=(10, 4), sharey=True)
for axis, column, label in ((axes[0], "steps", "primitive simulation steps"), (axes[1], "wall_s", "wall time [s]")):
    axis.plot(evaluated[column], evaluated["eval_SR"], "o-", label="SR (evaluation)")
    axis.plot(evaluated[column], evaluated["eval_CR"], "s-", label="CR (evaluation)")
    axis.plot(log[column], log["recent_CR"], ":", alpha=0.5, label="CR (last 200 training AVs)")
    axis.set_xlabel(label)
    axis.grid(alpha=0.3)
axes[0].set_ylabel("share of AVs [%]")
axes[0].legend()
figure.suptitle(f"{log_path.parent.name}: evaluation on seeds 0-1 every 20,000 steps")
figure.tight_layout()
figure.savefig(log_path.with_name("curve.png"), dpi=100)
print(f"wrote {log_path.with_name('curve.png')}")
