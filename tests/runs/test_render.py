"""`mach3-sumo render`: one episode to a GIF and to PNG frames, headless; an MP4 without ffmpeg is refused
with one line."""

from __future__ import annotations

import shutil
import subprocess
import sys

import numpy as np
import pytest
from PIL import Image

from mach3_sumo.runs.render import box_corners

SCENARIO = ["--net", "intersection", "--agents", "3", "--horizon", "40", "--background", "600", "--seed", "1"]


def render(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run(
        [sys.executable, "-m", "mach3_sumo.cli", "render", *SCENARIO, *args], capture_output=True, text=True
    )


def test_box_corners_by_hand():
    corners = box_corners(np.array([[10.0, 5.0]]), np.array([np.pi / 2]), 2.0, 1.0)
    np.testing.assert_allclose(corners[0], [[9.0, 7.0], [11.0, 7.0], [11.0, 3.0], [9.0, 3.0]], atol=1e-12)


def test_render_to_gif_and_to_png_frames(tmp_path):
    gif = render("--every", "20", "--out", str(tmp_path / "episode.gif"))
    assert gif.returncode == 0, gif.stderr
    frames = int(gif.stdout.split("(")[1].split()[0])
    image = Image.open(tmp_path / "episode.gif")
    assert image.n_frames == frames > 1
    folder = render("--every", "20", "--out", str(tmp_path / "frames"))
    assert folder.returncode == 0, folder.stderr
    pngs = sorted((tmp_path / "frames").iterdir())
    assert [p.name for p in pngs] == [f"frame_{i:05d}.png" for i in range(frames)]  # the same episode
    first = np.asarray(Image.open(pngs[0]).convert("RGB"))
    assert first.shape[0] > 400 and len(np.unique(first.reshape(-1, 3), axis=0)) > 10  # a picture, not blank
    assert not any(p.name.startswith(".") for p in tmp_path.iterdir())  # no temporary left behind


@pytest.mark.skipif(shutil.which("ffmpeg") is not None, reason="an ffmpeg is installed here")
def test_an_mp4_without_ffmpeg_is_refused_in_one_line(tmp_path):
    try:
        import imageio_ffmpeg  # noqa: F401

        pytest.skip("imageio-ffmpeg is installed here")
    except ImportError:
        pass
    result = render("--out", str(tmp_path / "episode.mp4"))
    assert result.returncode == 2 and "ffmpeg" in result.stderr
    assert len(result.stderr.strip().splitlines()) == 1
    assert not (tmp_path / "episode.mp4").exists()
