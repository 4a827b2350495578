"""`mach3-sumo render`: one episode drawn top-down, headless (matplotlib's Agg backend, no display).

The episode runs as `evaluate` runs it (same seed, same episode); a frame is kept every `every` primitive
steps (an HLL's episode can be seen at its decision steps only, every D steps). Each frame shows the
drivable area and lane centre lines, every AV as its body box coloured by the outcome it will have,
SUMO's background vehicles grey, each AV's current plan (the MLL's trajectory from where the AV is along
it), and a clock. Written as a GIF (Pillow), an MP4 (needs an ffmpeg: on the PATH or from the
`imageio-ffmpeg` package) or, for any other `--out`, a folder of PNG frames `frame_00000.png`, ...
"""

from __future__ import annotations

import os
import shutil
import tempfile
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ..config import Config, ConfigError
from ..episodes import EpisodeRunner
from ..planning.lattice import X, Y

OUTCOME_COLOURS = {
    "success": "#2ca02c",
    "collision": "#d62728",
    "offroad": "#ff7f0e",
    "no_trajectory": "#9467bd",
    "timeout": "#1f77b4",
}
"""Body colour of an AV by the outcome it ends with (the legend's order)."""
BACKGROUND_COLOUR = "#7f7f7f"


@dataclass
class Frame:
    """What one picture shows."""

    time: float
    """Simulated time [s]."""
    av_ids: np.ndarray
    """(M,) ids of the AVs driving."""
    av_corners: np.ndarray
    """(M, 4, 2) body corners [m]."""
    background_corners: np.ndarray
    """(B, 4, 2) body corners of SUMO's vehicles [m]."""
    plans: list[np.ndarray]
    """Each AV's plan ahead of it, (P_i, 2) points [m] (empty for a primitive policy)."""


def box_corners(centre: np.ndarray, heading: np.ndarray, half_length, half_width) -> np.ndarray:
    """(M, 4, 2) corners of boxes with centres (M, 2) [m], headings (M,) [rad], half sizes [m]."""
    forward = np.stack([np.cos(heading), np.sin(heading)], -1)
    left = np.stack([-forward[:, 1], forward[:, 0]], -1)
    hl = np.broadcast_to(np.asarray(half_length, float), heading.shape)[:, None]
    hw = np.broadcast_to(np.asarray(half_width, float), heading.shape)[:, None]
    signs = ((1, 1), (1, -1), (-1, -1), (-1, 1))
    return np.stack([centre + a * hl * forward + b * hw * left for a, b in signs], axis=1)


class _Recorder:
    """Keeps a frame every `every` steps; the episode runners call `update(sim)` after each step (or
    planning interval) as they would a progress bar."""

    def __init__(self, runner: EpisodeRunner, every: int):
        self.runner, self.every = runner, every
        self.frames: list[Frame] = []
        self.last = -every

    def update(self, sim) -> None:
        if sim.step_count - self.last < self.every:
            return
        self.last = sim.step_count
        active = np.flatnonzero(sim.active)
        vehicle = sim.vehicle
        corners = box_corners(sim.box_centres()[active], sim.heading[active], vehicle.length / 2, vehicle.width / 2)
        if len(sim.background_pose):
            halves = np.array(list(sim.background.values()))
            pose = sim.background_pose
            background = box_corners(pose[:, :2], pose[:, 2], halves[:, 0], halves[:, 1])
        else:
            background = np.zeros((0, 4, 2))
        plans = []
        if self.runner.env is not None:
            driver = self.runner.env.driver
            for k in active:
                plan = driver.plan[k, min(driver.plan_step[k], driver.plan.shape[1] - 1) :]
                plans.append(plan[np.isfinite(plan[:, X])][:, [X, Y]])
        self.frames.append(
            Frame(sim.step_count * sim.config.step_length, sim.vehicle_id[active].copy(), corners, background, plans)
        )

    def episode_done(self) -> None:
        pass


def record(config: Config, policy, seed: int, every: int) -> tuple[list[Frame], dict[str, str], object]:
    """Run episode `seed` of `policy`; (frames, outcome of every AV, the network)."""
    runner = EpisodeRunner(config, policy)
    try:
        recorder = _Recorder(runner, every)
        result = runner.run(seed, recorder)
        return recorder.frames, {r.vehicle_id: r.outcome for r in result.records}, runner.sim.network
    finally:
        runner.close()


def output_kind(out: Path) -> str:
    """`gif`, `mp4` or `frames` (a folder) from the --out name; ConfigError when an MP4 has no ffmpeg."""
    suffix = out.suffix.lower()
    if suffix == ".mp4" and _ffmpeg() is None:
        raise ConfigError(f"--out {out}: an MP4 needs ffmpeg (on the PATH, or pip install imageio-ffmpeg)")
    return {".gif": "gif", ".mp4": "mp4"}.get(suffix, "frames")


def _ffmpeg() -> str | None:
    found = shutil.which("ffmpeg")
    if found:
        return found
    try:
        import imageio_ffmpeg

        return imageio_ffmpeg.get_ffmpeg_exe()
    except (ImportError, RuntimeError):
        return None


def draw(frames: list[Frame], outcomes: dict[str, str], network, out: Path, title: str, fps: float) -> int:
    """Draw the frames into `out` (GIF, MP4 or a folder of PNGs, written whole or not at all); return the
    number of frames."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib import animation
    from matplotlib.collections import LineCollection, PolyCollection
    from matplotlib.patches import Patch

    kind = output_kind(out)
    if not frames:
        raise ConfigError("render: the episode has no frame to draw")
    figure, axis = plt.subplots(figsize=(7, 7))
    draw_network(axis, network)
    axis.set_aspect("equal")
    axis.set_xlabel("x [m]")
    axis.set_ylabel("y [m]")
    axis.set_title(title, fontsize=10)
    plans = LineCollection([], colors="#17becf", linewidths=1.0, zorder=3)
    background = PolyCollection([], facecolors=BACKGROUND_COLOUR, edgecolors="black", linewidths=0.3, zorder=4)
    avs = PolyCollection([], edgecolors="black", linewidths=0.4, zorder=5)
    for collection in (plans, background, avs):
        axis.add_collection(collection)
    clock = axis.text(0.02, 0.97, "", transform=axis.transAxes, va="top", fontsize=11, family="monospace")
    handles = [Patch(color=c, label=name) for name, c in OUTCOME_COLOURS.items()]
    handles += [Patch(color=BACKGROUND_COLOUR, label="SUMO's vehicles"), Patch(color="#17becf", label="plan")]
    axis.legend(handles=handles, loc="lower right", fontsize=7, framealpha=0.8)

    def show(frame: Frame) -> None:
        plans.set_segments(frame.plans)
        background.set_verts(list(frame.background_corners))
        avs.set_verts(list(frame.av_corners))
        avs.set_facecolor([OUTCOME_COLOURS.get(outcomes.get(v, "timeout"), "white") for v in frame.av_ids])
        clock.set_text(f"t = {frame.time:6.1f} s  AVs {len(frame.av_ids)}")

    out.parent.mkdir(parents=True, exist_ok=True)
    try:
        if kind == "frames":
            staging = Path(tempfile.mkdtemp(prefix=f".{out.name}.", dir=out.parent))
            try:
                for i, frame in enumerate(frames):
                    show(frame)
                    figure.savefig(staging / f"frame_{i:05d}.png", dpi=90)
                if out.exists():
                    shutil.rmtree(out)
                os.replace(staging, out)
            finally:
                shutil.rmtree(staging, ignore_errors=True)
        else:
            if kind == "mp4":
                matplotlib.rcParams["animation.ffmpeg_path"] = _ffmpeg()
                writer = animation.FFMpegWriter(fps=fps)
            else:
                writer = animation.PillowWriter(fps=fps)
            tmp = out.with_name(f".{out.stem}.{os.getpid()}.tmp{out.suffix}")
            try:
                with writer.saving(figure, str(tmp), dpi=90):
                    for frame in frames:
                        show(frame)
                        writer.grab_frame()
                os.replace(tmp, out)
            finally:
                tmp.unlink(missing_ok=True)
    finally:
        plt.close(figure)
    return len(frames)


def draw_network(axis, network) -> None:
    """The drivable area (light grey) and every lane's centre line (white), with the view fitted to it."""
    import shapely

    area = network.drivable
    polygons = [area] if area.geom_type == "Polygon" else list(getattr(area, "geoms", []))
    for polygon in polygons:
        if polygon.geom_type != "Polygon":
            continue
        x, y = polygon.exterior.xy
        axis.fill(x, y, color="#d9d9d9", zorder=1, linewidth=0)
        for hole in polygon.interiors:
            hx, hy = hole.xy
            axis.fill(hx, hy, color="white", zorder=1, linewidth=0)
    for edge in network.net.getEdges(withInternal=True):
        for lane in edge.getLanes():
            shape = np.array(lane.getShape())
            axis.plot(shape[:, 0], shape[:, 1], color="white", linewidth=0.6, zorder=2)
    minx, miny, maxx, maxy = shapely.bounds(area)
    margin = 5.0
    axis.set_xlim(minx - margin, maxx + margin)
    axis.set_ylim(miny - margin, maxy + margin)
