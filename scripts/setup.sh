#!/usr/bin/env bash
# Create .venv (if missing) and install mach3-sumo with its test extras into it.
# torch is pinned to 2.13.0, the CPU build this machine serves from local disk.
set -euo pipefail
cd "$(dirname "$0")/.."
if [ ! -x .venv/bin/python ]; then
    python3 -m venv .venv
fi
.venv/bin/python -m pip install --quiet --upgrade pip
.venv/bin/python -m pip install --quiet -e ".[test]"
# Fail loudly if a dependency pulled a CUDA build of torch.
.venv/bin/python - <<'PY'
import torch
assert torch.__version__.startswith("2.13.0"), torch.__version__
assert torch.version.cuda is None, f"CUDA build of torch installed: {torch.version.cuda}"
PY
