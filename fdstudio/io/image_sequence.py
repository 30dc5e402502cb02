"""PNG and SVG sequences: one numbered file a frame (the ``png`` and ``svg`` rows of
:data:`fdstudio.io.formats.FORMATS`).

PNG frames are drawn with QPainter on the calling thread and encoded
(:func:`fdstudio.io.frame_render.write_png`: numpy and zlib, which release the GIL) in a
pool of threads, one more than the cores, so encoding overlaps drawing and uses every
core. The files go into the staging
folder the export driver gives (``job.paths``) and are put in place by it.
"""

from __future__ import annotations

import os
import re
from collections import deque
from collections.abc import Sequence
from concurrent.futures import Future, ThreadPoolExecutor
from pathlib import Path
from typing import TYPE_CHECKING

from . import frame_style

if TYPE_CHECKING:
    from .formats import Format

__all__ = ["write_png", "write_svg", "sequence_name", "sequence_paths", "sequence_leftovers"]


def sequence_name(path: Path, row: Format) -> tuple[Path, str]:
    """A sequence's folder and stem: ``out/frame.png`` → (out, "frame"); a folder → frame."""
    if path.is_dir() or str(path).endswith(os.sep):
        return path, "frame"
    name = path.name
    stem = next((name[: -len(s)] for s in row.suffixes if name.lower().endswith(s)), name)
    return path.parent, stem


def sequence_paths(path: Path, row: Format, indices: Sequence[int]) -> list[Path]:
    """The numbered files of frames ``indices``: ``STEM_0000.png`` … (four digits or more)."""
    folder, stem = sequence_name(path, row)
    digits = max(4, len(str(max(indices))))
    return [folder / f"{stem}_{q:0{digits}d}{row.suffix}" for q in indices]


def sequence_leftovers(path: Path, row: Format, keep: Sequence[Path]) -> list[Path]:
    """The frames of this sequence's name already in its folder that are not ``keep``.

    A frame of the name is ``STEM_`` then four digits or more then the format's suffix
    (``f_0007.png``, ``f_12000.png``), as :func:`sequence_paths` writes them, a file or a
    symlink; another suffix (``f_0007.svg``), another stem (``f_0007_0000.png``), three
    digits, or a folder are never counted. These are what ``--force`` removes once the new
    frames are in place (:func:`fdstudio.io.export.old_frames`).
    """
    folder, stem = sequence_name(path, row)
    frame = re.compile(re.escape(stem) + r"_\d{4,}" + re.escape(row.suffix))
    kept = {p.name for p in keep}
    try:
        entries = list(os.scandir(folder))
    except OSError:
        return []
    return sorted(Path(e.path) for e in entries if frame.fullmatch(e.name)
                  and e.name not in kept and not e.is_dir(follow_symlinks=False))

#: Drawn PNG frames held at once (waiting or being encoded), in bytes of pixels: bounds
#: the memory of big frames (a 1024² frame is 4 MiB).
_IN_FLIGHT_BYTES = 256 << 20


def _encoders() -> int:
    """PNG encoder threads: one more than the cores (at least 2, at most 8).

    Drawing holds the GIL and runs on the calling thread; encoding does not, so the
    encoders use every core, and the extra one keeps a core busy while the drawing thread
    waits for a finished frame (on 2 cores, 1.93 cores used with 3 encoders against 1.86
    with 2; the frame rates were within the machine's noise).
    """
    try:
        cores = len(os.sched_getaffinity(0))
    except AttributeError:  # pragma: no cover - not Linux
        cores = os.cpu_count() or 1
    return max(2, min(cores + 1, 8))


def write_png(job) -> None:
    """Draw each frame here, encode it in a pool of threads, each into its ``job.paths``.

    A bounded queue: at most ``in_flight`` frames are drawn and not yet written (twice
    the encoders, fewer for big frames); progress ticks in frame order as each frame's
    file is written. On a cancel or an error the frames not yet started are dropped and
    the running ones finish before this returns (the driver then removes the staging
    folder), so no thread writes after the export has ended.
    """
    renderer = job.renderer()
    st = renderer.style
    level = int(job.options.extra.get("compress_level", 1))
    workers = _encoders()
    in_flight = max(1, min(2 * workers, _IN_FLIGHT_BYTES // (4 * st.width * st.height)))
    pending: deque[Future] = deque()
    with ThreadPoolExecutor(workers, thread_name_prefix="fdstudio-png") as pool:
        try:
            for q, path in zip(job.indices, job.paths, strict=True):
                img = renderer.render(job.frames[q])
                pending.append(pool.submit(_write_png, path, img, renderer.transparent, level))
                del img  # the worker holds the only reference: freed once written
                while len(pending) >= in_flight:
                    pending.popleft().result()
                    job.tick(1)
            while pending:
                pending.popleft().result()
                job.tick(1)
        finally:
            for fut in pending:
                fut.cancel()


def _write_png(path: Path, img, alpha: bool, level: int) -> None:
    # runs in a worker thread; the encoding (numpy, zlib) and the writing release the GIL
    from . import frame_render

    frame_render.write_png(img, path, alpha, level)


def write_svg(job) -> None:
    """One standalone SVG document a frame, the same geometry as the PNG frames (no Qt)."""
    geometry = job.geometry()
    decimals = job.options.extra.get("precision")
    decimals = 2 if decimals is None else int(decimals)
    for q, path in zip(job.indices, job.paths, strict=True):
        text = frame_style.svg_frame(job.frames[q], geometry, f"frame {q}", decimals)
        with open(path, "w", encoding="utf-8") as fh:
            fh.write(text)
        job.tick(1)
