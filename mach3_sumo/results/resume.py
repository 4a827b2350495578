"""What `--resume` keeps of a results folder: the finished episodes whose rows are whole and agree.

The two tables are taken as they are when their SHA-256 match those `run.json` recorded. Otherwise (a
SIGKILL between two renames, a disk that filled, a file cut or edited by hand) every finished episode is
checked in turn: one whole episodes.csv row, as many whole vehicles.csv rows (every field there, an outcome
of OUTCOMES) as that row's `vehicles` says, and the KPIs worked out again from those rows equal to the
row's. The episodes before the first that fails are kept; it and those after it are run again. A KPI
added to the tables after a row was written (UR) is worked out from that episode's vehicles.
"""

from __future__ import annotations

import csv
import hashlib
import io
from pathlib import Path

import numpy as np
import pandas as pd

from ..sim.records import OUTCOMES
from .kpi import KPIS, VEHICLE_COLUMNS, episode_kpis

REQUIRED = ("vehicle_id", "route", "entry_step", "end_step", "outcome", "steps", "distance")
"""vehicles.csv columns that every whole row fills (the comfort means are NaN for AVs of one step)."""


def finished_tables(out_dir: Path, manifest: dict) -> tuple[pd.DataFrame, pd.DataFrame]:
    """(vehicles, episodes) of the finished episodes in `out_dir` that can be kept: all that `manifest`
    (run.json) counts when the tables are those it hashed, else the longest run of episodes that check out."""
    done = int(manifest.get("episodes_finished", 0))
    texts = {name: _text(out_dir / name) for name in ("vehicles.csv", "episodes.csv")}
    hashes = manifest.get("sha256", {})
    if done and all(text is not None and text_sha256(text) == hashes.get(name) for name, text in texts.items()):
        vehicles, episodes = parse_vehicles(texts["vehicles.csv"]), pd.read_csv(io.StringIO(texts["episodes.csv"]))
        vehicles, episodes = vehicles[vehicles["episode"] < done], episodes[episodes["episode"] < done]
        return vehicles, with_kpis_added_since(vehicles, episodes)
    vehicle_rows, episode_rows = _rows(texts["vehicles.csv"]), _rows(texts["episodes.csv"])
    kept = 0
    while kept < done and _agrees(kept, vehicle_rows, episode_rows):
        kept += 1
    vehicles = parse_vehicles(_csv(list(VEHICLE_COLUMNS), _first_rows(vehicle_rows, kept)))
    episodes = pd.DataFrame()
    if kept:
        episodes = pd.read_csv(io.StringIO(_csv(episode_rows[0], _first_rows(episode_rows, kept))))
    return vehicles, with_kpis_added_since(vehicles, episodes)


def with_kpis_added_since(vehicles: pd.DataFrame, episodes: pd.DataFrame) -> pd.DataFrame:
    """`episodes` with the KPIs of KPIS its rows lack (added after they were written) worked out from their
    vehicles, each in its place: after the KPI before it, as a new run writes them."""
    missing = [kpi for kpi in KPIS if kpi not in episodes]
    if not missing or episodes.empty:
        return episodes
    rows = [  # once per resumed episode, not a hot path
        episode_kpis(vehicles[vehicles["episode"] == row.episode], int(row.steps)) for row in episodes.itertuples()
    ]
    episodes = episodes.copy()
    for kpi in missing:
        before = KPIS[KPIS.index(kpi) - 1]
        episodes.insert(episodes.columns.get_loc(before) + 1, kpi, [kpis[kpi] for kpis in rows])
    return episodes


def parse_vehicles(text: str) -> pd.DataFrame:
    """vehicles.csv's text as a table (empty ids stay empty strings, not NaN)."""
    return pd.read_csv(io.StringIO(text), keep_default_na=False, na_values=[""])


def _text(path: Path) -> str | None:
    try:
        return path.read_bytes().decode()  # as written and hashed: UTF-8, newlines as they are
    except (OSError, UnicodeDecodeError):
        return None


def text_sha256(text: str) -> str:
    """The SHA-256 of a text's UTF-8 bytes (as run.json records each table's), in hex."""
    return hashlib.sha256(text.encode()).hexdigest()


def _rows(text: str | None) -> tuple[list[str], dict[str, list[list[str]]]]:
    """(header, {episode field: rows}) of a table's text; a row with a field too few or too many is kept
    as it is, and fails its episode's check."""
    try:
        lines = list(csv.reader(io.StringIO(text or "")))
    except csv.Error:
        return [], {}
    if not lines or lines[0][:1] != ["episode"]:
        return [], {}
    by_episode: dict[str, list[list[str]]] = {}
    for row in lines[1:]:
        by_episode.setdefault(row[0] if row else "", []).append(row)
    return lines[0], by_episode


def _first_rows(rows: tuple[list[str], dict[str, list[list[str]]]], episodes: int) -> list[list[str]]:
    """The rows of a table's first `episodes` episodes, in order (an episode without AVs has no vehicle rows)."""
    return [row for episode in range(episodes) for row in rows[1].get(str(episode), [])]


def _csv(header: list[str], rows: list[list[str]]) -> str:
    """CSV text of `rows` under `header`, as pandas writes it."""
    buffer = io.StringIO()
    writer = csv.writer(buffer, lineterminator="\n")
    writer.writerow(header)
    writer.writerows(rows)
    return buffer.getvalue()


def _agrees(episode: int, vehicle_rows, episode_rows) -> bool:
    """Whether an episode's rows are whole and its KPIs are those of its vehicles."""
    (vehicle_header, vehicles), (episode_header, episodes) = vehicle_rows, episode_rows
    own = episodes.get(str(episode), [])
    mine = vehicles.get(str(episode), [])
    if vehicle_header != list(VEHICLE_COLUMNS) or len(own) != 1 or len(own[0]) != len(episode_header):
        return False
    if any(len(row) != len(vehicle_header) for row in mine):
        return False
    try:
        row = pd.read_csv(io.StringIO(_csv(episode_header, own))).iloc[0]
        frame = parse_vehicles(_csv(vehicle_header, mine))
        if int(row["vehicles"]) != len(frame) or frame[list(REQUIRED)].isna().any().any():
            return False
        if not frame["outcome"].isin(OUTCOMES).all():
            return False
        kpis = episode_kpis(frame, int(row["steps"]))
        # a KPI added since the row was written is not in it
        return all(np.isclose(float(row[k]), v, rtol=1e-9, atol=0, equal_nan=True) for k, v in kpis.items() if k in row)
    except (ValueError, TypeError, KeyError):
        return False
