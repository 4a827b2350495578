"""A results folder (`--out`): made, checked to be writable, and held by one run at a time.

Every command that writes a folder of results (evaluate, compare, sweep, attach, train) takes its exclusive
lock first: `fcntl.flock` on `LOCK_FILE` inside it, which also holds the owner's pid. The OS releases the
lock when the process ends, however it ends (a SIGKILL too), so a lock is never stale; a second run into the
same folder is refused with one line naming that pid. The lock file is no result: it is left out of the
tables' hashes and of committed result folders (.gitignore).
"""

from __future__ import annotations

import fcntl
import json
import os
from pathlib import Path

from ..config import ConfigError

LOCK_FILE = ".mach3-sumo.lock"
MANIFEST = "run.json"
TABLES = ("vehicles.csv", "episodes.csv", "summary.csv")

_held: dict[Path, object] = {}
"""The locks this process holds, by folder: open files, kept open until the process ends."""


def check_out_dir(out_dir: Path, option: str = "--out") -> None:
    """Make the output folder and take its lock (for the rest of this process), or raise ConfigError naming
    `option` when it cannot hold results or another run holds it."""
    out_dir = Path(out_dir)
    if out_dir.exists() and not out_dir.is_dir():
        raise ConfigError(f"{option} {out_dir}: exists and is not a folder")
    key = out_dir.resolve()
    try:
        out_dir.mkdir(parents=True, exist_ok=True)
        if key in _held and _same_file(_held[key], out_dir / LOCK_FILE):
            return
        lock = open(out_dir / LOCK_FILE, "a+")  # held open until the process ends
    except OSError as error:
        raise ConfigError(f"{option} {out_dir}: cannot write there ({error.strerror or error})") from None
    try:
        fcntl.flock(lock, fcntl.LOCK_EX | fcntl.LOCK_NB)
    except BlockingIOError:
        lock.seek(0)
        owner = lock.read().strip() or "unknown"
        lock.close()
        raise ConfigError(
            f"{option} {out_dir}: another run (pid {owner}) is writing there; wait for it to end or use another "
            f"{option}"
        ) from None
    lock.truncate(0)
    lock.write(f"{os.getpid()}\n")
    lock.flush()
    if key in _held:  # the folder was removed and made again since: the old lock holds nothing
        _held[key].close()
    _held[key] = lock


def _same_file(handle, path: Path) -> bool:
    """Whether the open file `handle` is the file at `path` (not one made anew under that name)."""
    try:
        now, held = os.stat(path), os.fstat(handle.fileno())
    except OSError:
        return False
    return (now.st_dev, now.st_ino) == (held.st_dev, held.st_ino)


def holds_results(out_dir: Path) -> bool:
    """Whether `out_dir` holds tables, or a manifest that counts finished episodes (a manifest of a run that
    finished none, or a lock file, is no result)."""
    out_dir = Path(out_dir)
    if any((out_dir / name).exists() for name in TABLES):
        return True
    try:
        return json.loads((out_dir / MANIFEST).read_text()).get("episodes_finished") != 0
    except FileNotFoundError:
        return False
    except (OSError, ValueError, AttributeError):  # unreadable: it may be a run's, so it counts
        return True
