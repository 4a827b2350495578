"""SUMO's programs: where they are (PATH or the eclipse-sumo wheel) and which version they are, and the one
error the bridge raises for anything SUMO refuses."""

from __future__ import annotations

import functools
import re
import shutil
import subprocess
from pathlib import Path


class BridgeError(RuntimeError):
    """SUMO could not be started or refused a command; the message says why."""


@functools.cache
def sumo_version() -> str:
    """The version of the `sumo` this package runs (e.g. "1.28.0"), from `sumo --version`."""
    try:
        out = subprocess.run([sumo_binary("sumo"), "--version"], capture_output=True, text=True, timeout=30).stdout
    except (OSError, subprocess.SubprocessError) as error:
        raise BridgeError(f"sumo --version failed: {error}") from None
    match = re.search(r"SUMO sumo (?:Version )?v?(\S+)", out)
    return match.group(1) if match else (out.splitlines() or ["unknown"])[0]


def sumo_binary(name: str) -> str:
    """Path of a SUMO tool (`sumo`, `sumo-gui`, `netconvert`, ...), from PATH or the eclipse-sumo wheel."""
    found = shutil.which(name)
    if found:
        return found
    try:
        import sumo  # the eclipse-sumo wheel
    except ImportError:
        raise BridgeError(f"{name}: not found (install the eclipse-sumo package)") from None
    path = Path(sumo.SUMO_HOME) / "bin" / name
    if not path.exists():
        raise BridgeError(f"{name}: not found in {path.parent}")
    return str(path)
