"""Frame exports — the one code path behind File ▸ Export… and ``fdstudio export``.

Formats (:data:`FORMATS`): PNG and SVG sequences (``frame_0000.png`` …, numbered by
frame q), animated GIF (Pillow), MP4 (only with the optional ``video`` extra,
imageio-ffmpeg), a contact sheet of all frames (PNG, SVG, PDF) like the paper's
Figs. 2–4, vertex data (.npz/.csv/.json, through :mod:`fdstudio.io.vertex_data`) and the
matched pair (the resampled, aligned start and end shapes with their descriptors).
PNG frames are drawn on the calling thread and written by Qt's PNG writer
(:func:`fdstudio.io.render.write_png`) in a pool of threads, one more than the cores, so
encoding overlaps drawing and uses every core.

Guarantees: nothing is overwritten unless ``overwrite`` is set (checked before any work
and again before the files are put in place); every file is written under a temporary
name in the destination folder and renamed at the end, so a cancel (the progress
callback returning False) or an error leaves no partial file.
"""

from __future__ import annotations

import contextlib
import os
import shutil
import tempfile
from collections import deque
from collections.abc import Callable, Sequence
from concurrent.futures import Future, ThreadPoolExecutor
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from fdstudio import core

from . import contact_sheet, render
from .atomic import OutputExists, atomic_write
from .render import FrameRenderer, Style

__all__ = [
    "FORMATS",
    "ExportOptions",
    "ExportError",
    "ExportCancelled",
    "OutputExists",
    "Progress",
    "detect_format",
    "frame_indices",
    "planned_outputs",
    "export_frames",
    "export_pair",
    "video_available",
]

#: A progress callback: ``progress(done, total)``; returning False cancels.
Progress = Callable[[int, int], "bool | None"]

#: format key → (description, file name ending). Sequences number their files.
FORMATS: dict[str, tuple[str, str]] = {
    "png": ("PNG sequence", ".png"),
    "svg": ("SVG sequence", ".svg"),
    "gif": ("animated GIF", ".gif"),
    "mp4": ("MP4 video (needs imageio-ffmpeg)", ".mp4"),
    "sheet-png": ("contact sheet, PNG", ".sheet.png"),
    "sheet-svg": ("contact sheet, SVG", ".sheet.svg"),
    "sheet-pdf": ("contact sheet, PDF", ".pdf"),
    "npz": ("vertex data, NumPy .npz", ".npz"),
    "csv": ("vertex data, CSV", ".csv"),
    "json": ("vertex data, JSON", ".json"),
    "pair-npz": ("matched pair, NumPy .npz", ".pair.npz"),
    "pair-json": ("matched pair, JSON", ".pair.json"),
}

_SEQUENCES = ("png", "svg")
_PAIRS = ("pair-npz", "pair-json")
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


class ExportError(ValueError):
    """An export that cannot be done; the message is meant for the user."""


class ExportCancelled(ExportError):
    """The progress callback asked to stop; no file was left behind."""


@dataclass(frozen=True)
class ExportOptions:
    """What to export and how.

    Parameters
    ----------
    style : size, margin, stroke width and colour, fill, background (None = transparent).
    first, last, step : the frame range, inclusive (``last`` None = the last frame).
    fps : frames per second of GIF and MP4.
    fixed_view : one view for all frames (the bounding box of the whole range), so
        nothing jumps; otherwise each frame fills the image.
    columns : contact-sheet columns (None: a near-square grid).
    labels : frame numbers under the contact sheet's thumbnails.
    loop : the GIF repeats forever.
    overwrite : replace existing files (the CLI's ``--force``, the GUI's "Replace").
    meta : how the frames were made (settings), stored in vertex data and pair files.
    """

    style: Style = field(default_factory=Style)
    first: int = 0
    last: int | None = None
    step: int = 1
    fps: float = 12.0
    fixed_view: bool = True
    columns: int | None = None
    labels: bool = True
    loop: bool = True
    overwrite: bool = False
    meta: dict[str, Any] | None = None

    def __post_init__(self) -> None:
        if self.step < 1:
            raise ExportError("the frame step must be at least 1")
        if not 0 < self.fps <= 240:
            raise ExportError("fps must be between 0 and 240")
        if self.columns is not None and self.columns < 1:
            raise ExportError("a contact sheet needs at least one column")


def video_available() -> bool:
    """True when MP4 can be written (the optional imageio-ffmpeg is importable)."""
    try:
        import imageio_ffmpeg  # noqa: F401
    except ImportError:
        return False
    return True


def detect_format(path: str | os.PathLike[str]) -> str:
    """The format key a file name asks for: ``x.sheet.png``, ``x.pair.npz``, ``x.gif`` …

    Raises
    ------
    ExportError for an ending no format writes.
    """
    name = Path(path).name.lower()
    for key, (_, ending) in sorted(FORMATS.items(), key=lambda kv: -len(kv[1][1])):
        if name.endswith(ending):
            return key
    known = ", ".join(e for _, e in FORMATS.values())
    raise ExportError(f"cannot tell the export format of {Path(path).name!r}; use one of {known}")


def frame_indices(count: int, options: ExportOptions) -> list[int]:
    """The frames q to export, from ``first`` to ``last`` inclusive by ``step``."""
    last = count - 1 if options.last is None else options.last
    if not (0 <= options.first < count and 0 <= last < count):
        raise ExportError(f"frame range {options.first}–{last} is outside 0–{count - 1}")
    if last < options.first:
        raise ExportError(f"the frame range {options.first}–{last} is empty")
    return list(range(options.first, last + 1, options.step))


def _sequence_paths(path: Path, fmt: str, indices: Sequence[int]) -> list[Path]:
    ending = FORMATS[fmt][1]
    if path.is_dir() or str(path).endswith(os.sep):
        folder, stem = path, "frame"
    else:
        folder = path.parent
        stem = path.name[: -len(ending)] if path.name.lower().endswith(ending) else path.name
    digits = max(4, len(str(max(indices))))
    return [folder / f"{stem}_{q:0{digits}d}{ending}" for q in indices]


def planned_outputs(path: str | os.PathLike[str], fmt: str, indices: Sequence[int]) -> list[Path]:
    """Every file an export would write (to ask before overwriting)."""
    if fmt not in FORMATS:
        raise ExportError(f"unknown export format {fmt!r}; choose one of {', '.join(FORMATS)}")
    p = Path(path)
    return _sequence_paths(p, fmt, indices) if fmt in _SEQUENCES else [p]


def _refuse_existing(paths: Sequence[Path], overwrite: bool) -> None:
    if overwrite:
        return
    existing = [p for p in paths if p.exists() or p.is_symlink()]
    if existing:
        what = (f"{existing[0]} and {len(existing) - 1} more files already exist"
                if len(existing) > 1 else f"{existing[0]} already exists")
        raise OutputExists(f"{what}; nothing was overwritten (use --force, or choose "
                           "Replace)", existing[0])
    for folder in {p.parent for p in paths}:
        if not folder.is_dir():
            raise ExportError(f"cannot write there: the folder {folder} does not exist")


class _Ticker:
    def __init__(self, progress: Progress | None, total: int) -> None:
        self.progress = progress
        self.total = total
        self.done = 0
        self.tick(0)

    def tick(self, n: int = 1) -> None:
        self.done += n
        if self.progress is not None and self.progress(self.done, self.total) is False:
            raise ExportCancelled("export cancelled; no files were written")


def _fixed_view(frames: np.ndarray, indices: Sequence[int],
                options: ExportOptions) -> render.View | None:
    """The bounding box of the exported frames (None: each frame fits on its own)."""
    if not options.fixed_view:
        return None
    # the indices are a range: slice it (a view), never copy a long sequence
    step = indices[1] - indices[0] if len(indices) > 1 else 1
    return render.fit_view(frames[indices[0] : indices[-1] + 1 : step])


def _renderer(frames: np.ndarray, indices: Sequence[int], options: ExportOptions,
              style: Style | None = None) -> FrameRenderer:
    return FrameRenderer(style or options.style, _fixed_view(frames, indices, options))


# -- sequences ------------------------------------------------------------------------
def _write_sequence(frames, indices, targets, fmt, options, ticker) -> list[Path]:
    renderer = _renderer(frames, indices, options)
    folder = targets[0].parent
    tmp = Path(tempfile.mkdtemp(prefix=".fdstudio-export-", dir=folder))
    try:
        if fmt == "png":
            _write_png_sequence(frames, indices, targets, renderer, tmp, ticker)
        else:
            for q, target in zip(indices, targets, strict=True):
                (tmp / target.name).write_text(render.svg_frame(frames[q], renderer, f"frame {q}"),
                                               encoding="utf-8")
                ticker.tick()
        _refuse_existing(targets, options.overwrite)  # a file may have appeared meanwhile
        for target in targets:
            os.replace(tmp / target.name, target)
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    return list(targets)


def _write_png_sequence(frames, indices, targets, renderer: FrameRenderer, tmp: Path,
                        ticker) -> None:
    """Draw each frame here, encode it in a pool of threads, all files into ``tmp``.

    A bounded queue: at most ``in_flight`` frames are drawn and not yet written (twice
    the encoders, fewer for big frames); progress ticks in frame order as each frame's
    file is written. On a cancel or an error the frames not yet started are dropped and
    the running ones finish before this returns (the caller then removes ``tmp``), so no
    thread writes after the export has ended.
    """
    st = renderer.style
    workers = _encoders()
    in_flight = max(1, min(2 * workers, _IN_FLIGHT_BYTES // (4 * st.width * st.height)))
    pending: deque[Future] = deque()
    with ThreadPoolExecutor(workers, thread_name_prefix="fdstudio-png") as pool:
        try:
            for q, target in zip(indices, targets, strict=True):
                img = renderer.render(frames[q])
                pending.append(pool.submit(_write_png, tmp / target.name, img,
                                           renderer.transparent))
                del img  # the worker holds the only reference: freed once written
                while len(pending) >= in_flight:
                    pending.popleft().result()
                    ticker.tick()
            while pending:
                pending.popleft().result()
                ticker.tick()
        finally:
            for fut in pending:
                fut.cancel()


def _write_png(path: Path, img, alpha: bool) -> None:
    # runs in a worker thread; Qt's PNG writer encodes and writes without the GIL
    render.write_png(img, path, alpha)


# -- animations -----------------------------------------------------------------------
def _write_gif(frames, indices, target: Path, options, ticker) -> None:
    from PIL import Image

    renderer = _renderer(frames, indices, options)

    def images():
        for q in indices[1:]:
            img = Image.fromarray(renderer.render_array(frames[q]))
            ticker.tick()
            yield img

    first = Image.fromarray(renderer.render_array(frames[indices[0]]))
    ticker.tick()
    extra: dict[str, Any] = {"loop": 0} if options.loop else {}

    def write(fh) -> None:
        first.save(fh, format="GIF", save_all=True, append_images=images(),
                   duration=int(round(1000 / options.fps)), disposal=2, optimize=False, **extra)

    atomic_write(target, write, overwrite=options.overwrite)


def _need_video() -> None:
    if not video_available():
        raise ExportError(
            "MP4 export needs imageio-ffmpeg, which is not installed; install the optional "
            "extra with `pip install fdstudio[video]` (or export a GIF or a PNG sequence)"
        )


def _write_mp4(frames, indices, target: Path, options, ticker) -> None:
    _need_video()
    import imageio_ffmpeg

    st = options.style
    if st.width % 2 or st.height % 2:
        raise ExportError("MP4 (H.264) needs an even width and height")
    renderer = _renderer(frames, indices, options)
    fd, name = tempfile.mkstemp(prefix=f".{target.stem}.", suffix=".mp4", dir=target.parent)
    os.close(fd)
    tmp = Path(name)
    writer = None
    try:
        writer = imageio_ffmpeg.write_frames(
            str(tmp), (st.width, st.height), fps=options.fps, pix_fmt_in="rgb24",
            codec="libx264", quality=7, macro_block_size=2,
        )
        writer.send(None)
        for q in indices:
            rgb = render.qimage_to_array(renderer.render(frames[q]), alpha=False)
            writer.send(np.ascontiguousarray(rgb))
            ticker.tick()
        writer.close()
        writer = None
        _refuse_existing([target], options.overwrite)
        mask = os.umask(0o022)
        os.umask(mask)
        os.chmod(tmp, 0o666 & ~mask)  # mkstemp made it private; a video is not
        os.replace(tmp, target)
    finally:
        if writer is not None:
            with contextlib.suppress(Exception):
                writer.close()
        with contextlib.suppress(OSError):
            tmp.unlink()


# -- data -----------------------------------------------------------------------------
def _write_vertex_data(frames, indices, target, fmt, options, ticker) -> None:
    from . import vertex_data as points

    writer = {"npz": points.write_frames_npz, "csv": points.write_frames_csv,
              "json": points.write_frames_json}[fmt]
    meta = dict(options.meta or {})
    meta["frames_exported"] = [int(q) for q in indices]
    _refuse_existing([target], options.overwrite)
    writer(target, np.asarray(frames)[list(indices)], None, meta)
    ticker.tick(len(indices))


def export_frames(
    frames: np.ndarray,
    path: str | os.PathLike[str],
    fmt: str | None = None,
    options: ExportOptions | None = None,
    progress: Progress | None = None,
) -> list[Path]:
    """Write frames (complex (Q+1, N)) in one of :data:`FORMATS`.

    Parameters
    ----------
    frames : the sequence, frame q at row q (``Document.sequence()`` or
        :func:`fdstudio.core.interpolate`).
    path : the output: a file, or for sequences a file name ``out/frame.png`` (written
        as ``out/frame_0000.png`` …) or a folder (``folder/frame_0000.png`` …).
    fmt : a key of :data:`FORMATS`; None reads it from ``path`` (:func:`detect_format`).
    options : :class:`ExportOptions`.
    progress : called as ``progress(done, total)``; return False to cancel.

    Returns
    -------
    The files written.

    Raises
    ------
    OutputExists : a file exists and ``options.overwrite`` is false (nothing written).
    ExportCancelled : ``progress`` returned False (nothing left behind).
    ExportError : anything else the user must fix (range, format, missing encoder).
    """
    options = options or ExportOptions()
    fmt = fmt or detect_format(path)
    if fmt in _PAIRS:
        raise ExportError("the matched pair is written by export_pair (it needs both shapes)")
    z = np.asarray(frames, dtype=complex)
    if z.ndim != 2 or z.shape[0] < 1 or z.shape[1] < 3:
        raise ExportError(f"frames must be (Q+1, N) with N >= 3, got shape {z.shape}")
    indices = frame_indices(z.shape[0], options)
    targets = planned_outputs(path, fmt, indices)
    _refuse_existing(targets, options.overwrite)
    if fmt == "mp4":
        _need_video()
    ticker = _Ticker(progress, len(indices))
    if fmt in _SEQUENCES:
        return _write_sequence(z, indices, targets, fmt, options, ticker)
    target = targets[0]
    if fmt == "gif":
        _write_gif(z, indices, target, options, ticker)
    elif fmt == "mp4":
        _write_mp4(z, indices, target, options, ticker)
    elif fmt.startswith("sheet-"):
        view = _fixed_view(z, indices, options)
        writer = {"sheet-png": contact_sheet.write_png, "sheet-svg": contact_sheet.write_svg,
                  "sheet-pdf": contact_sheet.write_pdf}[fmt]
        writer(z, indices, target, options, view, ticker.tick)
    else:
        _write_vertex_data(z, indices, target, fmt, options, ticker)
    return [target]


def export_pair(
    start: np.ndarray,
    end: np.ndarray,
    path: str | os.PathLike[str],
    fmt: str | None = None,
    overwrite: bool = False,
    meta: dict[str, Any] | None = None,
) -> list[Path]:
    """Write the matched pair: both shapes at one N, aligned, with their descriptors.

    The file is a frames file of two frames — frame 0 the start, frame 1 the end — in
    the layout of :mod:`fdstudio.io.vertex_data` (``.npz``: ``frames``, ``descriptors`` in
    FFT order, ``k``, ``meta``; ``.json`` the same as lists), exactly what
    ``fdstudio pair`` writes, so another tool gets the correspondence the interpolation
    uses (``Document.matched_pair()``) and FD Studio can read either shape back
    (``file.pair.npz#1``).
    """
    from . import vertex_data as points

    fmt = fmt or detect_format(path)
    if fmt not in _PAIRS:
        raise ExportError(f"{fmt!r} is not a matched-pair format (use .pair.npz or .pair.json)")
    a = np.asarray(start, dtype=complex)
    b = np.asarray(end, dtype=complex)
    if a.shape != b.shape or a.ndim != 1:
        raise ExportError("the matched pair must be two shapes of the same N")
    target = Path(path)
    _refuse_existing([target], overwrite)
    frames = np.stack((a, b))
    info = {"kind": "pair", "N": int(a.size), **(meta or {})}
    writer = points.write_frames_npz if fmt == "pair-npz" else points.write_frames_json
    writer(target, frames, core.descriptors(frames), info)
    return [target]
