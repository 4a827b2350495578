"""Atomic file writes: results and checkpoints are never left half-written."""

from __future__ import annotations

import os
from pathlib import Path


def atomic_write_bytes(path: str | os.PathLike, data: bytes) -> None:
    """Write `data` to `path` through a temporary file in the same folder and a rename; an OSError (a full
    disk, ...) names `path`."""
    path = Path(path)
    tmp = path.with_name(f".{path.name}.{os.getpid()}.tmp")
    try:
        tmp.write_bytes(data)
        os.replace(tmp, path)
    except OSError as error:  # a failed write() names no file
        raise OSError(error.errno, error.strerror, str(path)) from None
    finally:
        if tmp.exists():
            tmp.unlink()


def figure_png(figure, dpi: float | None = None) -> bytes:
    """A matplotlib figure as PNG bytes (at `dpi`, or the figure's own), and the figure closed."""
    import io

    import matplotlib.pyplot as plt

    buffer = io.BytesIO()
    figure.savefig(buffer, format="png", **({"dpi": dpi} if dpi is not None else {}))
    plt.close(figure)
    return buffer.getvalue()


def atomic_write_text(path: str | os.PathLike, text: str) -> None:
    """Write `text` (UTF-8) to `path` atomically."""
    atomic_write_bytes(path, text.encode())
