"""Frame exports — the one code path behind File ▸ Export… and ``fdstudio export``.

The formats are the rows of :data:`fdstudio.io.formats.FORMATS` (their writers live in
:mod:`~fdstudio.io.image_sequence` — PNG and SVG sequences —,
:mod:`~fdstudio.io.animation` — GIF and MP4 —, :mod:`~fdstudio.io.sheet_render` —
contact sheets like the paper's Figs. 2–4 — and :mod:`~fdstudio.io.vertex_data`).
:func:`export_frames` checks the request (frame range, options, the format's own
limits), then hands the writer a :class:`Job` whose ``paths`` are temporary names
(:func:`fdstudio.io.atomic.staged_outputs`), checks the finished files with the
format's ``verify`` (an encoder's result: ffmpeg's exit status and frame count, the GIF
and PDF read back), and only then puts them in place.

Guarantees: nothing is overwritten unless ``overwrite`` is set — checked before any work
and again, binding, as each file is put in place; a cancel (the progress callback
returning False), an error or an interrupt leaves no file and no temporary behind.

An output is a set of files (:func:`planned_outputs`: the main file or a sequence's
frames, then the companions its writer declares, :func:`fdstudio.io.atomic.with_companions`),
checked and committed whole or not at all; with ``overwrite`` a sequence is the new run
alone (:func:`old_frames`).
"""

from __future__ import annotations

import os
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from fdstudio import core

from . import frame_style as render
from . import limits
from .atomic import OutputExists, check_outputs, companions_of, existing, staged_outputs
from .formats import FORMATS, Format, format_for, parse_options, resolve
from .formats import detect_format as _detect
from .frame_style import FrameGeometry, Style
from .image_sequence import sequence_leftovers, sequence_paths
from .points import InputError

if TYPE_CHECKING:  # Qt: imported by the raster writers only (Job.renderer)
    from .frame_render import FrameRenderer

__all__ = [
    "FORMATS",
    "LAYOUT_FORMATS",
    "check_layout",
    "ExportOptions",
    "ExportError",
    "ExportCancelled",
    "OutputExists",
    "Progress",
    "Job",
    "detect_format",
    "frame_indices",
    "planned_outputs",
    "old_frames",
    "existing_outputs",
    "options_from",
    "check_request",
    "check_targets",
    "export_frames",
    "export_pair",
    "video_available",
]

#: A progress callback: ``progress(done, total)``; returning False cancels.
Progress = Callable[[int, int], "bool | None"]

_STYLE_KEYS = ("width", "height", "margin", "stroke", "stroke_width", "fill", "background",
               "fill_rule", "antialias")
_EXPORT_KEYS = ("first", "last", "step", "fps", "fixed_view", "columns", "labels", "loop")


class ExportError(InputError):
    """An export that cannot be done; the message is meant for the user (one line)."""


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
    extra : a format's own options (e.g. ``compress_level`` of PNG), as checked by
        :func:`fdstudio.io.formats.parse_options`.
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
    extra: dict[str, Any] = field(default_factory=dict)

    def __post_init__(self) -> None:
        if not isinstance(self.step, int) or self.step < 1:
            raise ExportError("the frame step must be a whole number of at least 1")
        if not (isinstance(self.fps, int | float) and 0.1 <= self.fps <= 240):
            raise ExportError("fps must be a number from 0.1 to 240")
        if self.columns is not None and (not isinstance(self.columns, int) or self.columns < 1):
            raise ExportError("a contact sheet needs at least one column")

    def offsets(self) -> list[int] | None:
        """A compound shape's layout (``offsets`` in ``extra`` or ``meta``), or None."""
        for where in (self.extra, self.meta or {}):
            if where.get("offsets") is not None:
                return [int(x) for x in where["offsets"]]
        return None


@dataclass
class Job:
    """What a format's writer gets (see :mod:`fdstudio.io.formats`).

    ``frames`` complex (Q+1, N) — all of them; ``indices`` the frames to write;
    ``targets`` the final files — the main file (or a sequence's frames), then the
    companions the writer declared — and ``paths`` where to write them (temporary names
    the driver puts in place after success; :meth:`path_of`); ``tick(n)`` reports n
    more frames done and raises :class:`ExportCancelled` when the user cancelled.
    """

    format: Format
    frames: np.ndarray
    indices: Sequence[int]
    targets: list[Path]
    paths: list[Path]
    options: ExportOptions
    tick: Callable[[int], None]
    descriptors: np.ndarray | None = None

    def path_of(self, target: str | os.PathLike[str]) -> Path:
        """Where to write ``target`` (one of :attr:`targets`, e.g. a companion file)."""
        return self.paths[self.targets.index(Path(target))]

    def view(self) -> render.View:
        """The bounding box of the exported frames, or (``fixed_view`` False) each frame
        fitted on its own; never below rounding of the animation's box
        (:func:`~fdstudio.io.frame_style.export_view`)."""
        idx = self.indices
        # the indices are a range: slice it (a view), never copy a long sequence
        step = idx[1] - idx[0] if len(idx) > 1 else 1
        return render.export_view(self.frames, self.frames[idx[0] : idx[-1] + 1 : step],
                                  self.options.fixed_view)

    def geometry(self, style: Style | None = None) -> FrameGeometry:
        """The export's style, fixed view and layout without Qt: for the vector writers,
        which map each frame onto the pixels :meth:`renderer` draws it on."""
        return FrameGeometry(style or self.options.style, self.view(), self.options.offsets())

    def renderer(self, style: Style | None = None) -> FrameRenderer:
        """A renderer (QPainter) in the export's style and fixed view.

        Makes sure a Qt application exists first, on this thread: Qt takes the thread
        that makes its first object for the main one, and the PNG encoders' buffers,
        made in worker threads, must not be that first object.
        """
        from .frame_render import FrameRenderer
        from .qt_offscreen import ensure_gui_app

        ensure_gui_app()
        return FrameRenderer(style or self.options.style, self.view(), self.options.offsets())


#: Formats that draw (or store) a compound layout — ``offsets`` and ``holes`` in
#: ``ExportOptions.meta`` (or ``extra``): every format but the matched-pair files, whose
#: two frames are single outlines. The image formats draw the contours as the subpaths
#: of one path (:class:`~fdstudio.io.frame_render.FrameRenderer`), so holes stay empty.
LAYOUT_FORMATS = frozenset(k for k, f in FORMATS.items() if not f.pair)


def _contours(options: ExportOptions) -> int:
    offsets = options.offsets()
    return 1 if offsets is None else max(1, len(offsets) - 1)


def check_layout(fmt: str | Format, contours: int) -> None:
    """Refuse a compound shape (``contours`` > 1) for a format that draws one outline.

    Raises
    ------
    ExportError naming the formats that can hold it.
    """
    row = fmt if isinstance(fmt, Format) else format_for(fmt)
    if contours > 1 and row.key not in LAYOUT_FORMATS:
        can = sorted(f.suffix for k, f in FORMATS.items() if k in LAYOUT_FORMATS)
        raise ExportError(
            f"{row.label} draws one outline a frame, and this shape has {contours} contours; "
            f"write one of {', '.join(can)}")


#: Writers that fill each outer contour together with the holes that follow it in the
#: layout (:func:`fdstudio.io.anim_common.contour_groups`).
_GROUPED_FORMATS = frozenset({"anim-svg", "lottie", "sprites"})


def _inside(p: complex, z: np.ndarray) -> bool:
    """Whether point ``p`` is inside polygon ``z`` (even-odd ray crossing)."""
    x, y = z.real, z.imag
    x2, y2 = np.roll(x, -1), np.roll(y, -1)
    cross = (y > p.imag) != (y2 > p.imag)
    with np.errstate(divide="ignore", invalid="ignore"):
        at = x + (p.imag - y) * (x2 - x) / (y2 - y)
    return bool(np.count_nonzero(cross & (p.real < at)) % 2)


def grouped_layout(frames: np.ndarray, offsets, holes) -> list[int] | None:
    """The contour order that puts each hole right after the outer contour holding it.

    The grouped writers fill an outer contour with the holes that follow it; a compound
    shape's contours come in the matching's order (a glyph's holes may come first). Each
    hole goes after the outer containing its vertex mean in the frame where the hole is
    largest (a hole that grows from a point is a point at one end). None when the
    order is already grouped (or there are no holes).
    """
    o = [int(x) for x in offsets]
    flags = [bool(h) for h in holes]
    if not any(flags) or all(flags):
        return None
    outers = [j for j, h in enumerate(flags) if not h]
    parent: dict[int, int] = {}
    for j, h in enumerate(flags):
        if not h:
            continue
        block = frames[:, o[j]:o[j + 1]]
        spread = np.ptp(block.real, axis=1) + np.ptp(block.imag, axis=1)
        q = int(np.argmax(spread))
        p = complex(block[q].mean())
        inside = [i for i in outers if _inside(p, frames[q, o[i]:o[i + 1]])]
        # the innermost containing outer: the smallest; none found: the nearest before it
        if inside:
            parent[j] = min(inside, key=lambda i: abs(float(
                core.signed_area(frames[q, o[i]:o[i + 1]]))))
        else:
            before = [i for i in outers if i < j]
            parent[j] = before[-1] if before else outers[0]
    order: list[int] = []
    for i in outers:
        order.append(i)
        order.extend(j for j in range(len(flags)) if flags[j] and parent[j] == i)
    if order == list(range(len(flags))):
        return None
    return order


def _regroup(z: np.ndarray, options: ExportOptions) -> tuple[np.ndarray, ExportOptions]:
    """``z`` and ``options`` with the contours reordered for a grouped writer."""
    for field_name in ("extra", "meta"):
        where = getattr(options, field_name) or {}
        if where.get("offsets") is not None:
            break
    else:
        return z, options
    offsets, holes = where["offsets"], where.get("holes")
    if holes is None or len(offsets) != len(holes) + 1:
        return z, options
    order = grouped_layout(z, offsets, holes)
    if order is None:
        return z, options
    o = [int(x) for x in offsets]
    cols = np.concatenate([np.arange(o[j], o[j + 1]) for j in order])
    sizes = [o[j + 1] - o[j] for j in order]
    new = dict(where, offsets=[0, *np.cumsum(sizes).tolist()],
               holes=[bool(holes[j]) for j in order])
    changes: dict[str, Any] = {field_name: new}  # "extra" or "meta", both dict[str, Any]
    return z[:, cols], replace(options, **changes)


def video_available() -> bool:
    """True when MP4 can be written (imageio-ffmpeg is installed or an ffmpeg is on PATH)."""
    return FORMATS["mp4"].available() is None


def detect_format(path: str | os.PathLike[str]) -> str:
    """The format key a file name asks for: ``x.sheet.png``, ``x.pair.npz``, ``x.gif`` …

    Raises
    ------
    ExportError for an ending no format writes.
    """
    try:
        return _detect(path).key
    except InputError as exc:
        raise ExportError(f"cannot tell the export format: {exc}") from None


def options_from(fmt: str | Format, values: Mapping[str, Any] | None = None, *,
                 overwrite: bool = False, meta: dict[str, Any] | None = None
                 ) -> ExportOptions:
    """:class:`ExportOptions` from option values of the format's table (``-O`` settings).

    Every value is checked (:func:`fdstudio.io.formats.parse_options`); ``size`` sets
    width and height; the margin defaults to 3 % of the smaller side.

    Raises
    ------
    fdstudio.io.formats.OptionError
        An unknown option or a value of the wrong type or out of range.
    ExportError
        Values that do not go together (a margin that leaves no room).
    """
    row = fmt if isinstance(fmt, Format) else format_for(fmt)
    opts = parse_options(row, values or {})
    if "size" in opts:
        size = opts.pop("size")
        opts.setdefault("width", size)
        opts.setdefault("height", size)
    kw_style = {k: opts.pop(k) for k in _STYLE_KEYS if k in opts}
    if kw_style.get("background", "x") is None:
        kw_style["background"] = None
    if "margin" not in kw_style:  # 3 % of the smaller side (24 px at the default 800)
        side = min(int(kw_style.get("width", 800)), int(kw_style.get("height", 800)))
        kw_style["margin"] = max(1.0, round(0.03 * side))
    try:
        style = Style(**kw_style)
    except ValueError as exc:
        raise ExportError(str(exc)) from None
    kw = {k: opts.pop(k) for k in _EXPORT_KEYS if k in opts}
    return ExportOptions(style=style, overwrite=overwrite, meta=meta, extra=opts, **kw)


def frame_indices(count: int, options: ExportOptions) -> range:
    """The frames q to export, from ``first`` to ``last`` inclusive by ``step`` (a range:
    its length is known without building a list of a billion frames)."""
    last = count - 1 if options.last is None else options.last
    if not (0 <= options.first < count and 0 <= last < count):
        raise ExportError(f"frame range {options.first}–{last} is outside 0–{count - 1}")
    if last < options.first:
        raise ExportError(f"the frame range {options.first}–{last} is empty")
    return range(options.first, last + 1, options.step)


def _main_paths(path: Path, row: Format, indices: Sequence[int]) -> list[Path]:
    return sequence_paths(path, row, indices) if row.kind == "sequence" else [path]


def _companions(row: Format, path: Path, indices: Sequence[int],
                options: ExportOptions | None) -> list[Path]:
    """The files the format's writer declared beside ``path`` (its companions)."""
    declared = companions_of(resolve(row.writer))
    if declared is None:
        return []
    return [Path(p) for p in declared(path, indices, options or ExportOptions())]


def planned_outputs(path: str | os.PathLike[str], fmt: str, indices: Sequence[int],
                    options: ExportOptions | None = None) -> list[Path]:
    """Every file an export would write (to ask before overwriting): the main file — or
    a sequence's numbered frames — then the companions its writer declares."""
    try:
        row = format_for(fmt)
    except InputError as exc:
        raise ExportError(str(exc)) from None
    p = Path(path)
    return [*_main_paths(p, row, indices), *_companions(row, p, indices, options)]


def old_frames(path: str | os.PathLike[str], fmt: str, indices: Sequence[int]) -> list[Path]:
    """A sequence's frames already there that this export would not write.

    The frames of the sequence's name (``STEM_NNNN.png``, four digits or more, of this
    format's suffix) from an earlier run: without ``overwrite`` they refuse the export
    like an existing target (the sequence of that name exists); with it they are removed
    once the new frames are in place, so the sequence is the new run alone. Other files
    (another suffix, another stem, a folder of that name) are never counted.
    """
    try:
        row = format_for(fmt)
    except InputError as exc:
        raise ExportError(str(exc)) from None
    if row.kind != "sequence":
        return []
    p = Path(path)
    return sequence_leftovers(p, row, sequence_paths(p, row, indices))


def existing_outputs(path: str | os.PathLike[str], fmt: str, indices: Sequence[int],
                     options: ExportOptions | None = None) -> list[Path]:
    """The files an export would replace or remove: its planned files already there
    (symlinks too), then a sequence's :func:`old_frames`."""
    there = [p for p in planned_outputs(path, fmt, indices, options) if existing(p)]
    return there + old_frames(path, fmt, indices)


_HINT = "nothing was overwritten; use --force, or choose Replace"


def _refuse_existing(paths: Sequence[Path], overwrite: bool, old: Sequence[Path] = (),
                     hint: str = _HINT) -> None:
    for folder in {p.parent for p in paths}:
        if not folder.is_dir():
            raise ExportError(f"cannot write there: the folder {folder} does not exist")
    check_outputs([*paths, *old], overwrite, hint)


def check_targets(path: str | os.PathLike[str], fmt: str, indices: Sequence[int],
                  overwrite: bool = False, options: ExportOptions | None = None,
                  hint: str = _HINT) -> list[Path]:
    """The files an export would write, refused early if one exists — a companion file
    or an earlier frame of the sequence too — or is a folder (or their folder is missing).

    The binding check is made again as the files are put in place.

    Raises
    ------
    OutputExists, IsADirectoryError, ExportError
    """
    targets = planned_outputs(path, fmt, indices, options)
    _refuse_existing(targets, overwrite, old_frames(path, fmt, indices), hint)
    return targets


def check_request(row: Format, count: int, options: ExportOptions, n: int | None = None
                  ) -> range:
    """Everything about an export that can be refused before any work: returns the indices.

    The frame range against ``count`` frames, the format's availability and its frame
    limit (a contact sheet shows at most :data:`~fdstudio.io.formats.MAX_SHEET_CELLS`).

    Raises
    ------
    ExportError
    """
    why = row.available()
    if why is not None:
        raise ExportError(why)
    indices = frame_indices(count, options)
    if row.max_frames is not None and len(indices) > row.max_frames:
        raise ExportError(
            f"this format ({row.label}) holds at most {row.max_frames:,} frames, and this "
            f"export has "
            f"{len(indices):,}; export fewer (a larger step, or first/last)")
    problem = limits.output_problem(row.key, len(indices), n, options.style.width,
                                    options.style.height)  # memory and time budgets
    if problem:
        raise ExportError(problem)
    if row.key == "mp4" and (options.style.width % 2 or options.style.height % 2):
        raise ExportError("MP4 (H.264) needs an even width and height")
    if row.check is not None:
        try:
            resolve(row.check)(indices, options)
        except ValueError as exc:
            raise ExportError(str(exc)) from None
    return indices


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


def export_frames(
    frames: np.ndarray,
    path: str | os.PathLike[str],
    fmt: str | None = None,
    options: ExportOptions | None = None,
    progress: Progress | None = None,
    descriptors: np.ndarray | None = None,
    *,
    before_commit: Callable[[], None] | None = None,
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
    descriptors : complex (Q+1, N) in FFT order, stored by the vertex-data formats
        (default: ``fft(frames)/N``).
    before_commit : called once every file is written and checked, right before the set
        is put in place; what it raises stops the export with nothing written (the CLI
        acts there on a signal that came while the files were written).

    Returns
    -------
    The files written (:func:`planned_outputs`: the companion files too).

    Raises
    ------
    OutputExists : a file of the output — a companion, an earlier frame of a sequence —
        exists and ``options.overwrite`` is false (nothing written).
    ExportCancelled : ``progress`` returned False (nothing left behind).
    ExportError : anything else the user must fix (range, format, missing encoder).
    OSError : the files cannot be written (disk full, …); nothing is left behind.
    """
    options = options or ExportOptions()
    try:
        row = format_for(fmt or detect_format(path))
    except InputError as exc:
        raise ExportError(str(exc)) from None
    z = np.asarray(frames, dtype=complex)
    if z.ndim != 2 or z.shape[0] < 1 or z.shape[1] < 3:
        raise ExportError(f"frames must be (Q+1, N) with N >= 3, got shape {z.shape}")
    if not np.isfinite(z).all():
        raise ExportError("the frames hold NaN or infinite coordinates")
    if row.pair and z.shape[0] != 2:
        raise ExportError("the matched pair is written by export_pair (it needs both shapes)")
    indices = check_request(row, z.shape[0], options, z.shape[1])
    check_layout(row, _contours(options))
    if row.key in _GROUPED_FORMATS:
        z, options = _regroup(z, options)
    out = Path(path)
    mains = _main_paths(out, row, indices)
    targets = [*mains, *_companions(row, out, indices, options)]

    def stale() -> list[Path]:
        return sequence_leftovers(out, row, mains) if row.kind == "sequence" else []

    _refuse_existing(targets, options.overwrite, stale())
    ticker = _Ticker(progress, len(indices))
    writer = resolve(row.writer)
    verify = resolve(row.verify) if row.verify is not None else None
    with staged_outputs(targets, overwrite=options.overwrite, stale=stale) as paths:
        job = Job(row, z, indices, list(targets), paths, options, ticker.tick, descriptors)
        writer(job)
        if verify is not None:
            for p in paths[: len(mains)]:  # the format's own files (not its companions)
                verify(p, job)
        if before_commit is not None:
            before_commit()  # the last moment to stop: nothing of the set is in place yet
    return list(targets)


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
    fmt = fmt or detect_format(path)
    if not FORMATS.get(fmt, FORMATS["png"]).pair:
        raise ExportError(f"{fmt!r} is not a matched-pair format (use .pair.npz or .pair.json)")
    a = np.asarray(start, dtype=complex)
    b = np.asarray(end, dtype=complex)
    if a.shape != b.shape or a.ndim != 1:
        raise ExportError("the matched pair must be two shapes of the same N")
    frames = np.stack((a, b))
    info = {"kind": "pair", "N": int(a.size), **(meta or {})}
    options = ExportOptions(overwrite=overwrite, meta=info)
    return export_frames(frames, path, fmt, options, descriptors=core.descriptors(frames))


def with_overwrite(options: ExportOptions, overwrite: bool = True) -> ExportOptions:
    """``options`` with ``overwrite`` set (the GUI's "Replace")."""
    return replace(options, overwrite=overwrite)
