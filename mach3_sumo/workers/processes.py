"""Worker processes that do not outlive the process that started them.

A `ProcessPoolExecutor` worker waits on its task queue, whose pipe it holds both ends of: when the main
process is killed (SIGKILL, an out-of-memory kill) it never sees the end, and would keep its SUMO and
hundreds of MB forever. `exit_with_parent` ends it instead.
"""

from __future__ import annotations

import multiprocessing
import os
import threading
import time

PARENT_POLL = 1.0
"""How often a worker looks whether its parent is still there [s]."""


def exit_with_parent(poll: float = PARENT_POLL) -> None:
    """In a worker process: end it (SUMO with it, libsumo runs in-process) once the process that started it
    is gone. A daemon thread compares the parent's pid every `poll` seconds [s]. The pid is the one
    multiprocessing started the worker from, not `os.getppid()` now: a parent killed while the worker was
    still importing has made it an orphan already."""
    started_by = multiprocessing.parent_process()
    parent = started_by.pid if started_by is not None else os.getppid()

    def watch() -> None:
        while os.getppid() == parent:
            time.sleep(poll)
        os._exit(1)  # no clean-up left to do for anyone: the results are the parent's, and it is gone

    threading.Thread(target=watch, name="exit-with-parent", daemon=True).start()
