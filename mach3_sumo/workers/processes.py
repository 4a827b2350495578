"""Worker processes that do not outlive the process that started them.

A `ProcessPoolExecutor` worker waits on its task queue, whose pipe it holds both ends of: when the main
process is killed (SIGKILL, an out-of-memory kill) it never sees the end, and would keep its SUMO and
hundreds of MB forever. `exit_with_parent` ends it instead, and `watched` starts a pool's workers so that
it runs before anything heavy is imported. This module imports nothing heavy, on purpose.
"""

from __future__ import annotations

import ctypes
import importlib
import multiprocessing
import os
import signal
import threading
import time
from collections.abc import Callable
from typing import Any

PR_SET_PDEATHSIG = 1
"""Linux prctl option: a signal the kernel sends this process when the thread that started it ends."""
PARENT_POLL = 0.25
"""How often a worker looks whether its parent is still there [s]: well under the second the README
promises, as the look can wait for the interpreter's lock while the worker imports compiled modules."""


def exit_with_parent(poll: float = PARENT_POLL) -> None:
    """In a worker process: end it (SUMO with it, libsumo runs in-process) once the process that started it
    is gone. A daemon thread compares the parent's pid every `poll` seconds [s]. The pid is the one
    multiprocessing started the worker from, not `os.getppid()` now: a parent killed while the worker was
    still importing has made it an orphan already."""
    started_by = multiprocessing.parent_process()
    parent = started_by.pid if started_by is not None else os.getppid()
    _killed_with_parent()

    def watch() -> None:
        while os.getppid() == parent:
            time.sleep(poll)
        os._exit(1)  # no clean-up left to do for anyone: the results are the parent's, and it is gone

    threading.Thread(target=watch, name="exit-with-parent", daemon=True).start()


def _killed_with_parent() -> None:
    """Where Linux allows it, have the kernel SIGKILL this process the moment its parent's starting thread
    ends (the pools are started from the main thread, whose end is the process's): the watcher's thread
    needs the interpreter's lock, which a long compiled import can hold for a second."""
    try:
        ctypes.CDLL(None, use_errno=True).prctl(PR_SET_PDEATHSIG, int(signal.SIGKILL), 0, 0, 0)
    except (OSError, AttributeError):  # not Linux: the watcher alone
        pass


def watched(initializer: Callable[..., None], *args: Any) -> dict[str, Any]:
    """The `initializer` and `initargs` of a ProcessPoolExecutor whose workers run `initializer(*args)` after
    `start_watched` has made them watch their parent: `ProcessPoolExecutor(..., **watched(_start, config))`.
    `initializer` is handed over by name, and `args` must be light to unpickle (plain values, a Config)."""
    return {"initializer": start_watched, "initargs": (f"{initializer.__module__}:{initializer.__qualname__}", *args)}


def start_watched(target: str, *args: Any) -> None:
    """Initializer of a worker process: ignore Ctrl-C (the main process's to handle), start the watcher of
    `exit_with_parent`, and only then import `target` ("package.module:function") and call it with `args`.

    Handed to the pool itself, the real initializer would be imported while the worker unpickles it, before
    any of it runs: its module and all that module imports (torch, numba, the simulation: seconds) came
    first, and a parent killed meanwhile left its workers running for those seconds."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    exit_with_parent()
    module, _, name = target.partition(":")
    getattr(importlib.import_module(module), name)(*args)
