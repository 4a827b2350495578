#!/usr/bin/env bash
# Set up (scripts/setup.sh) and run the test suite against the real SUMO, torch and planner, in two
# processes (pytest-xdist; PYTEST_WORKERS=N for another count, 0 for one process).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
exec .venv/bin/python -m pytest -q -n "${PYTEST_WORKERS:-2}" "$@"
