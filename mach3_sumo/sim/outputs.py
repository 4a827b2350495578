"""SUMO's own output files for an episode (`SimConfig.sumo_output`, `sumo_outputs`), as SUMO options."""

from __future__ import annotations

from pathlib import Path

import pandas as pd

from ..config import SimConfig
from ..io import atomic_write_text


def output_options(config: SimConfig, seed: int) -> list[str]:
    """SUMO's output options for episode `seed`: `seed<K>.<kind>.xml` in `config.sumo_output` for each of
    `config.sumo_outputs` (none without a folder)."""
    if config.sumo_output is None:
        return []
    folder, kinds = Path(config.sumo_output), config.sumo_outputs
    options = []
    if "fcd" in kinds:
        options += ["--fcd-output", str(folder / f"seed{seed}.fcd.xml")]
    if "tripinfo" in kinds:
        # the AVs that end in an episode's last step are removed after it, when SUMO has moved on
        options += ["--tripinfo-output", str(folder / f"seed{seed}.tripinfo.xml")]
        options += ["--tripinfo-output.write-unfinished", "true"]
    if "queue" in kinds:
        options += ["--queue-output", str(folder / f"seed{seed}.queue.xml")]
        options += ["--queue-output.aggregation", "60", "--queue-output.percentile", "95"]
    if "ssm" in kinds:
        options += ["--device.ssm.probability", "1", "--device.ssm.measures", "TTC DRAC PET"]
        options += ["--device.ssm.thresholds", "1.5 3.0 1.5", "--device.ssm.file", str(folder / f"seed{seed}.ssm.xml")]
    return options


def write_arrivals(config: SimConfig, seed: int, arrivals: pd.DataFrame) -> None:
    """A demand's vehicles of episode `seed` (`sim.arrivals.place`) as `seed<K>.arrivals.csv` in
    `config.sumo_output` (nothing without a folder): what the trips of SUMO's outputs are measured against
    (each vehicle's arrival time, approach and movement)."""
    if config.sumo_output is not None:
        atomic_write_text(Path(config.sumo_output) / f"seed{seed}.arrivals.csv", arrivals.to_csv(index=False))
