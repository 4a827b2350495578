"""Soak test of `evaluate --workers 2`: nothing lost under kills, no growth over a long run.

    python evaluation/soak.py [--episodes 200] [--seed 0] [--out evaluation/runs/soak]

Runs the same evaluation twice into OUT/whole and OUT/faulted:
- whole: uninterrupted; after each finished episode the time since the one before [s] (from the first on:
  the start-up is no episode) and the resident memory of the run's processes (main and workers) [MB] are
  sampled;
- faulted: two worker processes SIGKILLed and the main process SIGKILLed once, each when a seeded random
  number of episodes has finished, then the run continued with `--resume` until it is done.
It prints whether the faulted tables are byte-identical to the whole ones, and the mean time and memory per
episode of the last 50 episodes against the first 50; exit 1 when the tables differ or a ratio is off by
more than 10 %.
"""

from __future__ import annotations

import argparse
import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np

RUN = ("evaluate", "--net", "intersection", "--policy", "yield", "--agents", "8", "--horizon", "300", "--quiet")
"""The evaluation soaked (about 1 s per episode on one of two cores)."""
TABLES = ("vehicles.csv", "episodes.csv", "summary.csv")
WINDOW = 50
"""Episodes at the start and at the end whose time and memory are compared."""
TOLERANCE = 0.10


def finished(out: Path) -> int:
    """Episodes run.json counts (0 before it exists or while it is being replaced)."""
    try:
        return int(json.loads((out / "run.json").read_text())["episodes_finished"])
    except (OSError, ValueError, KeyError):
        return 0


def descendants(pid: int) -> list[int]:
    """The pids of a process's children, their children, ..."""
    found, queue = [], [pid]
    while queue:
        parent = queue.pop()
        for task in Path(f"/proc/{parent}/task").glob("*"):
            try:
                children = [int(c) for c in (task / "children").read_text().split()]
            except OSError:
                continue
            found += children
            queue += children
    return found


def rss_mb(pids: list[int]) -> float:
    """Resident memory of the processes together [MB] (those gone count 0)."""
    total = 0
    for pid in pids:
        try:
            status = Path(f"/proc/{pid}/status").read_text()
        except OSError:
            continue
        total += next((int(line.split()[1]) for line in status.splitlines() if line.startswith("VmRSS:")), 0)
    return total / 1024


def start(out: Path, episodes: int, seed: int, *extra: str) -> subprocess.Popen:
    """The soaked evaluation into `out`; its stderr goes to OUT.stderr.log beside it (a pipe nobody reads
    while it runs could fill and stall it)."""
    command = [sys.executable, "-m", "mach3_sumo.cli", *RUN, "--episodes", str(episodes), "--seed", str(seed)]
    out.parent.mkdir(parents=True, exist_ok=True)
    with open(out.parent / f"{out.name}.stderr.log", "a") as log:
        return subprocess.Popen(
            [*command, "--workers", "2", "--out", str(out), *extra], stdout=subprocess.DEVNULL, stderr=log
        )


def whole_run(out: Path, episodes: int, seed: int) -> tuple[np.ndarray, np.ndarray]:
    """The uninterrupted run: seconds and MB per finished episode."""
    process = start(out, episodes, seed)
    seconds, memory, seen, last = [], [], 0, time.monotonic()
    while process.poll() is None:
        done = finished(out)
        if done > seen:
            now = time.monotonic()
            if seen:  # from the first finished episode on: the start-up (SUMO, kernels, workers) is no episode
                seconds += [(now - last) / (done - seen)] * (done - seen)
            memory += [rss_mb([process.pid, *descendants(process.pid)])] * (done - seen)
            seen, last = done, now
        time.sleep(0.05)
    if process.returncode != 0:
        sys.exit(f"soak: the whole run failed (exit {process.returncode}; see {out.parent}/{out.name}.stderr.log)")
    return np.array(seconds), np.array(memory)


def faulted_run(out: Path, episodes: int, seed: int) -> list[str]:
    """The run with two workers and the main process killed; what was done, in words."""
    rng = np.random.default_rng(seed)
    kill_worker_at = sorted(rng.choice(np.arange(5, episodes - 10), size=2, replace=False).tolist())
    kill_main_at = int(rng.integers(kill_worker_at[1] + 5, episodes - 5))
    log, process = [], start(out, episodes, seed)
    while process.poll() is None:
        done = finished(out)
        if kill_worker_at and done >= kill_worker_at[0]:
            workers = [pid for pid in descendants(process.pid) if b"spawn_main" in _cmdline(pid)]
            if workers:
                victim = int(rng.choice(workers))
                os.kill(victim, signal.SIGKILL)
                log.append(f"worker {victim} killed after {done} episodes")
                kill_worker_at.pop(0)
        if done >= kill_main_at:
            process.kill()
            process.wait()
            log.append(f"main process killed after {done} episodes")
            break
        time.sleep(0.05)
    resumed = start(out, episodes, seed, "--resume")
    if resumed.wait() != 0:
        sys.exit(f"soak: the resumed run failed (exit {resumed.returncode}; see {out.parent}/{out.name}.stderr.log)")
    return log


def _cmdline(pid: int) -> bytes:
    try:
        return Path(f"/proc/{pid}/cmdline").read_bytes()
    except OSError:
        return b""


def ratio(values: np.ndarray) -> float:
    """Mean of the last WINDOW values over the mean of the first WINDOW."""
    return float(np.mean(values[-WINDOW:]) / np.mean(values[:WINDOW]))


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--episodes", type=int, default=200)
    parser.add_argument("--seed", type=int, default=0, help="first episode's seed, and the kills' random numbers")
    parser.add_argument("--out", type=Path, default=Path("evaluation/runs/soak"))
    args = parser.parse_args(argv)
    if args.episodes < 2 * WINDOW + 20:
        parser.error(f"--episodes: at least {2 * WINDOW + 20} (two windows of {WINDOW} and room for the kills)")
    for name in ("whole", "faulted"):
        if (args.out / name).exists():
            parser.error(f"--out {args.out}: holds {name}/ already; give another --out")
    seconds, memory = whole_run(args.out / "whole", args.episodes, args.seed)
    log = faulted_run(args.out / "faulted", args.episodes, args.seed)
    same = all((args.out / "whole" / t).read_bytes() == (args.out / "faulted" / t).read_bytes() for t in TABLES)
    time_ratio, memory_ratio = ratio(seconds), ratio(memory)
    print(f"soak: {args.episodes} episodes of `mach3-sumo {' '.join(RUN)} --workers 2`, seeds from {args.seed}")
    print("faulted run: " + "; ".join(log) + "; resumed with --resume")
    print(f"tables of the faulted run byte-identical to the whole run's: {'yes' if same else 'NO'}")
    print(
        f"time per episode, last {WINDOW} / first {WINDOW}: {np.mean(seconds[-WINDOW:]):.2f} / "
        f"{np.mean(seconds[:WINDOW]):.2f} s = {time_ratio:.3f}"
    )
    print(
        f"memory of the run's processes, last {WINDOW} / first {WINDOW}: {np.mean(memory[-WINDOW:]):.0f} / "
        f"{np.mean(memory[:WINDOW]):.0f} MB = {memory_ratio:.3f}"
    )
    all_kills = len(log) == 3  # a run that ended before a kill was due tested less than it says
    held = all_kills and same and abs(time_ratio - 1) <= TOLERANCE and abs(memory_ratio - 1) <= TOLERANCE
    print("soak: " + ("held" if held else "FAILED"))
    return 0 if held else 1


if __name__ == "__main__":
    sys.exit(main())
