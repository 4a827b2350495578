"""Where results and checkpoints come from: the source tree's git commit and files' SHA-256."""

from __future__ import annotations

import functools
import hashlib
import subprocess
from pathlib import Path

from .. import __version__
from ..sim.tools import sumo_version


def file_sha256(path: str | Path) -> str:
    """SHA-256 of a file's bytes (hex), read in 1 MiB blocks."""
    digest = hashlib.sha256()
    with open(path, "rb") as handle:
        for block in iter(lambda: handle.read(1 << 20), b""):
            digest.update(block)
    return digest.hexdigest()


@functools.cache
def git_commit() -> str | None:
    """The commit of the source tree this package runs from, "-dirty" if tracked files differ from it;
    None outside a git checkout of this project. Read once per process, before any result is written."""
    root = Path(__file__).resolve().parents[2]

    def git(*args: str) -> str:
        return subprocess.run(
            ["git", "-C", str(root), *args], capture_output=True, text=True, timeout=10, check=True
        ).stdout.strip()

    try:
        if Path(git("rev-parse", "--show-toplevel")).resolve() != root:
            return None  # installed inside some other repository
        return git("rev-parse", "HEAD") + ("-dirty" if git("status", "--porcelain", "--untracked-files=no") else "")
    except (OSError, subprocess.SubprocessError):
        return None


def provenance(network_path: Path, checkpoint: str | None) -> dict[str, object]:
    """Where a result comes from: package, git commit of the source tree (None outside a checkout),
    SUMO version, SHA-256 of the network file and of the checkpoint."""
    return {
        "package_version": __version__,
        "git_commit": git_commit(),
        "sumo_version": sumo_version(),
        "network_sha256": file_sha256(network_path),
        "checkpoint_sha256": file_sha256(checkpoint) if checkpoint else None,
    }
