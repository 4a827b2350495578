"""Plot a training log (`train` draws its own curve.png; this re-draws one, e.g. for an old log):

    .venv/bin/python training/plot.py training/checkpoints/mach3-intersection/train.csv
writes curve.png beside the log."""

import sys
from pathlib import Path

import pandas as pd

from mach3_sumo.learning.curves import plot_training

log_path = Path(sys.argv[1])
plot_training(pd.read_csv(log_path), log_path.with_name("curve.png"), f"{log_path.parent.name}: periodic evaluation")
print(f"wrote {log_path.with_name('curve.png')}")
