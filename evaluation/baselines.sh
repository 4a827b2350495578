#!/usr/bin/env bash
# Re-measure the tables of evaluation/baselines/ (and the README's KPI table): every policy that needs no
# learning on both bundled networks, 5 episodes, seeds 0-4, the episode protocol of `mach3-sumo evaluate`,
# the default planner (seeing the others).
set -euo pipefail
cd "$(dirname "$0")/.."
for net in roundabout intersection; do
  for policy in cruise yield sumo track; do
    .venv/bin/mach3-sumo evaluate --net "$net" --policy "$policy" --episodes 5 --seed 0 --quiet \
      --overwrite --out "evaluation/baselines/$net-$policy"
  done
done
