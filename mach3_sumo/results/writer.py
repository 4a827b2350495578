"""Result tables on disk: vehicles.csv, episodes.csv, summary.csv and the manifest run.json.

`run.json` names the run (policy, network, seed, resolved configuration, hashes of the network file and the
checkpoint) and where it comes from (package version, git commit, SUMO version, seeds), counts the finished
episodes and holds the SHA-256 of each table. It is written first, before any episode runs (a folder is
then resumable or empty, whatever happens next: a full disk at the first table too); after every episode
the three tables are rewritten, each atomically (a temporary file, then a rename), in that order, and then
`run.json`. SIGINT, SIGTERM and SIGHUP wait until the four renames are done, so an interrupted run always
leaves tables that agree with each other. A SIGKILL can fall between two renames: then the hashes in run.json
let a reader tell (they no longer match), and `--resume` keeps the episodes that check out (`resume`) and
runs the others again.

An output folder is held by one run at a time (`folder`); one that holds results is refused unless the run
overwrites it (`overwrite`) or continues it (`resume`: the same run, from the episode after the last finished
one, giving the same tables as an uninterrupted run).
"""

from __future__ import annotations

import contextlib
import json
import signal
import sys
import threading
from dataclasses import asdict
from pathlib import Path

import pandas as pd

from ..config import Config, ConfigError, with_defaults
from ..io import atomic_write_text
from ..sim.network import network_name
from ..sim.records import VehicleRecord
from .folder import MANIFEST, TABLES, check_out_dir, holds_results
from .kpi import VEHICLE_COLUMNS, episode_kpis, summarise
from .resume import finished_tables, text_sha256


class ResultWriter:
    """Writes the tables of one evaluation run into `out_dir` after every episode.

    Args:
        out_dir: the folder (made if missing).
        meta: columns every episode row carries (network, policy, agents, background).
        identity: what makes two runs the same run (compared on --resume).
        mode: `new` (refuse a folder with results), `overwrite`, or `resume`.
        provenance: written into the manifest, not compared (git commit, SUMO version, seeds: a run
            resumed under another commit says the commit of its last part).
        begin: write run.json (and remove an overwritten run's tables) now; False: at `begin()`, once the
            run is sure to start (attach: once SUMO answered), so that a run that never started leaves the
            folder as it was.
    """

    def __init__(
        self,
        out_dir: str | Path,
        meta: dict[str, object],
        identity: dict[str, object] | None = None,
        mode: str = "new",
        provenance: dict[str, object] | None = None,
        begin: bool = True,
    ):
        self.out_dir = Path(out_dir)
        check_out_dir(self.out_dir)
        self.meta = meta
        self.identity = identity or {}
        self.provenance = provenance or {}
        self.vehicles: list[dict] = []
        self.episodes: list[dict] = []
        for name in (*TABLES, MANIFEST):  # temporary files a killed run left
            for stray in self.out_dir.glob(f".{name}.*.tmp"):
                stray.unlink()
        if holds_results(self.out_dir):
            if mode == "new":
                raise ConfigError(
                    f"--out {self.out_dir}: holds results already (give --overwrite to replace them "
                    "or --resume to continue that run)"
                )
            if mode == "resume":
                self._load()
        if begin:
            self.begin()

    def begin(self) -> None:
        """Before any episode: the folder is this run's, and agrees with itself from here (`write`)."""
        self.write()

    @property
    def finished(self) -> int:
        """Episodes finished (and on disk)."""
        return len(self.episodes)

    def add_episode(
        self,
        episode: int,
        seed: int,
        records: list[VehicleRecord],
        episode_steps: int,
        extra: dict[str, object] | None = None,
    ) -> dict:
        """Append one episode's records (and `extra` columns), rewrite the tables, return its KPIs.
        `episode_steps` is the episode's real length [primitive steps]."""
        rows = [{"episode": episode, **asdict(r)} for r in records]
        frame = pd.DataFrame(rows, columns=list(VEHICLE_COLUMNS))
        kpis = episode_kpis(frame, episode_steps)
        self.vehicles.extend(rows)
        self.episodes.append(
            {
                "episode": episode,
                "seed": seed,
                **self.meta,
                "vehicles": len(rows),
                "steps": episode_steps,
                **kpis,
                **(extra or {}),
            }
        )
        self.write()
        return kpis

    def set_episode(self, episode: int, *args, **kwargs) -> dict:
        """`add_episode` (same arguments) for an episode still running: its rows so far replace those
        written before (`attach` keeps its one run's tables up to date this way)."""
        self.vehicles = [row for row in self.vehicles if row["episode"] != episode]
        self.episodes = [row for row in self.episodes if row["episode"] != episode]
        return self.add_episode(episode, *args, **kwargs)

    def write(self) -> None:
        """Rewrite the three tables and then the manifest (without episodes: the manifest alone, the tables
        removed); SIGINT, SIGTERM and SIGHUP wait until all four are done."""
        if not self.episodes:
            self._write_manifest({})
            for name in TABLES:  # an overwritten run's
                (self.out_dir / name).unlink(missing_ok=True)
            return
        texts = {
            "vehicles.csv": pd.DataFrame(self.vehicles, columns=list(VEHICLE_COLUMNS)).to_csv(index=False),
            "episodes.csv": pd.DataFrame(self.episodes).to_csv(index=False),
            "summary.csv": self.summary().to_csv(index=False),
        }
        with _signals_deferred():
            for name, text in texts.items():
                atomic_write_text(self.out_dir / name, text)
            self._write_manifest({name: text_sha256(text) for name, text in texts.items()})

    def _write_manifest(self, hashes: dict[str, str]) -> None:
        manifest = {**self.provenance, **self.identity, "episodes_finished": len(self.episodes), "sha256": hashes}
        atomic_write_text(self.out_dir / MANIFEST, json.dumps(manifest, indent=2, sort_keys=True) + "\n")

    def summary(self) -> pd.DataFrame:
        return summarise(pd.DataFrame(self.episodes))

    def _load(self) -> None:
        """Take over the finished episodes of the run in `out_dir` (--resume)."""
        try:
            manifest = json.loads((self.out_dir / MANIFEST).read_text())
            if not isinstance(manifest, dict):
                raise ValueError(f"{MANIFEST} holds no run")
        except (OSError, ValueError) as error:
            raise ConfigError(f"--resume: {self.out_dir} holds no readable run ({error})") from None
        for key, value in self.identity.items():
            value = json.loads(json.dumps(value))  # as run.json holds it (tuples are lists there)
            was = manifest.get(key)
            if key == "config" and isinstance(was, dict):  # options added since it ran keep their defaults
                was = json.loads(json.dumps(with_defaults(was, json.loads(json.dumps(asdict(Config()))))))
                if was["sim"]["net"]:  # a run written before the network was named by its file name alone
                    was["sim"]["net"] = network_name(was["sim"]["net"])
            if was != value:
                where, was, now = _first_difference(key, was, value)
                raise ConfigError(
                    f"--resume: {self.out_dir} holds another run ({where} was {was!r}, now {now!r}); "
                    "use another --out or --overwrite"
                )
        vehicles, episodes = finished_tables(self.out_dir, manifest)
        done = int(manifest.get("episodes_finished", 0))
        if len(episodes) < done:
            print(
                f"mach3-sumo: --resume: the tables in {self.out_dir} do not agree with its {MANIFEST} from episode "
                f"{len(episodes)} on (damaged?): keeping {_first(len(episodes))}, running the others again",
                file=sys.stderr,
                flush=True,
            )
        self.episodes = episodes.to_dict("records")
        self.vehicles = [
            {k: ("" if k.startswith("collided_with") and pd.isna(v) else v) for k, v in row.items()}
            for row in vehicles.to_dict("records")
        ]


@contextlib.contextmanager
def _signals_deferred():
    """Hold SIGINT, SIGTERM and SIGHUP back until the block ends, then act on them as before; a no-op outside the
    main thread. A Python-level handler, not a signal mask: the process has other threads (BLAS, SUMO)
    and the kernel may hand the signal to any of them."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    received: list[int] = []
    previous = {
        number: signal.signal(number, lambda n, _frame: received.append(n))
        for number in (signal.SIGINT, signal.SIGTERM, signal.SIGHUP)
    }
    try:
        yield
    finally:
        for number, handler in previous.items():
            signal.signal(number, handler)
        if received:
            handler = previous[received[0]]
            if callable(handler):
                handler(received[0], None)  # Python's default SIGINT handler raises KeyboardInterrupt
            elif handler == signal.SIG_DFL:
                signal.raise_signal(received[0])


def _first_difference(path: str, was, now) -> tuple[str, object, object]:
    """The first entry (dotted path) where two JSON values differ, and its two values."""
    if isinstance(was, dict) and isinstance(now, dict):
        for key in sorted(set(was) | set(now)):
            if was.get(key) != now.get(key):
                return _first_difference(f"{path}.{key}", was.get(key), now.get(key))
    return path, was, now


def _first(count: int) -> str:
    """The first `count` episodes, in words."""
    return "no episode" if count == 0 else "episode 0" if count == 1 else f"episodes 0-{count - 1}"
