"""Write the actor-only checkpoint that ships from a training checkpoint (critics, optimisers, random states
and episodes in flight dropped; the description, seed and counters kept):

    .venv/bin/python training/ship.py training/runs/mach3-roundabout/checkpoint.pt OUT.pt

`train` writes its `best.pt` in this form already; `evaluate` reads either kind.
"""

from __future__ import annotations

import sys

from mach3_sumo.learning.checkpoint import ship
from mach3_sumo.policy.actor import load


def main() -> None:
    if len(sys.argv) != 3:
        sys.exit("usage: ship.py TRAINING_CHECKPOINT OUT")
    ship(load(sys.argv[1]), sys.argv[2])
    print(f"wrote {sys.argv[2]}")


if __name__ == "__main__":
    main()
