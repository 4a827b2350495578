#!/usr/bin/env bash
# Set up (scripts/setup.sh, and Debian's chromium for the browser test) and run the test suite against the real
# SUMO, torch and planner, in two processes (pytest-xdist; PYTEST_WORKERS=N for another count, 0 for one process).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
# Debian's chromium: the test of compare.html opens it in a real headless browser
if ! command -v chromium > /dev/null; then
    sudo=""
    [ "$(id -u)" = 0 ] || sudo="sudo"
    export DEBIAN_FRONTEND=noninteractive
    $sudo apt-get install -y -qq --no-install-recommends chromium > /dev/null \
        || { $sudo apt-get update -qq && $sudo apt-get install -y -qq --no-install-recommends chromium > /dev/null; } \
        || echo "scripts/test.sh: could not install chromium (apt-get install chromium): the compare.html test fails" >&2
fi
exec .venv/bin/python -m pytest -q -n "${PYTEST_WORKERS:-2}" "$@"
