"""What the Lottie, animated-SVG and sprite-sheet writers share.

- :class:`WriterOption` and the option descriptions (:data:`DRAWING_OPTIONS`,
  :data:`PRECISION_OPTION`, :data:`LAYOUT_OPTIONS`): one row per option, for the format
  table and the export dialog;
- :func:`contour_groups`: the compound layout (``offsets``, ``holes``) as groups of
  contours, an outer contour with its holes, each group drawn as one filled path;
- :func:`prepare`: the frames, the :class:`~fdstudio.io.export.ExportOptions` and the
  fixed view of a writer call, decided exactly as the PNG export decides them (so frame q
  of every format lands on the pixels of ``frames_q.png``);
- :func:`format_number`: compact numbers for the text formats.

Light to import: numpy only. Nothing here needs Qt — the geometry comes from
:mod:`fdstudio.io.frame_style` — except :attr:`Prepared.renderer`, which the sprite sheet
draws with (the notebook helpers, the animated SVG and Lottie work without PySide6).
"""

from __future__ import annotations

import functools
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from . import limits

__all__ = [
    "WriterOption",
    "DRAWING_OPTIONS",
    "PRECISION_OPTION",
    "LAYOUT_OPTIONS",
    "Prepared",
    "render_module",
    "prepare",
    "prepare_job",
    "merged_options",
    "contour_groups",
    "precision_of",
    "format_number",
]


@dataclass(frozen=True)
class WriterOption:
    """One writer option, with the fields of the format table's ``Option``
    (``fdstudio.io.formats``), so a row is ``Option(o.name, o.type, o.lo, o.hi,
    o.default, o.help, o.choices)``.

    ``type`` is ``"int"``, ``"float"``, ``"bool"``, ``"colour"``, ``"choice"`` or
    ``"list"`` (the compound layout, which comes from the shape, not from ``-O``);
    ``lo``/``hi`` the inclusive range of numbers.
    """

    name: str
    type: str
    lo: float | None = None
    hi: float | None = None
    default: Any = None
    help: str = ""
    choices: tuple[str, ...] = ()

    @property
    def range(self) -> str:
        """The accepted values in a few words (for a table)."""
        if self.type == "choice":
            return ", ".join(self.choices)
        if self.type == "bool":
            return "true, false"
        if self.type == "colour":
            return "#rrggbb, #rrggbbaa, a name, none"
        lo = "" if self.lo is None else f"{self.lo:g}"
        hi = "" if self.hi is None else f"{self.hi:g}"
        return f"{lo}-{hi}" if lo or hi else "any"


_SIDE = limits.MAX_SIDE

#: The drawing options every image format shares with the PNG export.
DRAWING_OPTIONS: tuple[WriterOption, ...] = (
    WriterOption("size", "int", 1, _SIDE, None, "width and height of a square image, px"),
    WriterOption("width", "int", 1, _SIDE, 800, "image width, px"),
    WriterOption("height", "int", 1, _SIDE, 800, "image height, px"),
    WriterOption("margin", "float", 0, _SIDE / 2, None,
                 "space around the drawing, px (default 3 % of the smaller side)"),
    WriterOption("fill", "colour", default=None, help="fill colour (none: not filled)"),
    WriterOption("stroke", "colour", default="#1b1b1b", help="outline colour"),
    WriterOption("stroke_width", "float", 0, 1000, 2.0, "outline width, px"),
    WriterOption("background", "colour", default="#ffffff",
                 help="background (none: transparent)"),
    WriterOption("fill_rule", "choice", default="nonzero", choices=("nonzero", "evenodd"),
                 help="how crossing outlines fill"),
    WriterOption("fixed_view", "bool", default=True,
                 help="one view for all frames (false: each frame fills the image)"),
    WriterOption("fps", "float", 0.1, 240, 12.0, "frames per second"),
    WriterOption("first", "int", 0, None, 0, "first frame exported"),
    WriterOption("last", "int", 0, None, None, "last frame exported (default: the last)"),
    WriterOption("step", "int", 1, None, 1, "export every step-th frame"),
)

#: Digits after the decimal point of pixel coordinates (text formats).
PRECISION_OPTION = WriterOption(
    "precision", "int", 0, 6, 1,
    "decimals of pixel coordinates; 1 is exact to a tenth of a pixel at the output size")

#: A compound shape: contour j is ``frames[:, offsets[j]:offsets[j+1]]``.
LAYOUT_OPTIONS: tuple[WriterOption, ...] = (
    WriterOption("offsets", "list", default=None,
                 help="where each contour starts: C + 1 increasing ints from 0 to N "
                      "(default: one contour)"),
    WriterOption("holes", "list", default=None,
                 help="C true/false: which contours are holes of the outer one before them"),
)


def merged_options(options: Mapping[str, Any] | None) -> dict[str, Any]:
    """The writer's options with the CLI's ``-O KEY=VALUE`` settings merged on top."""
    opts = dict(options or {})
    opts.update(opts.pop("writer_options", None) or {})
    return opts


def _error(message: str) -> Exception:
    from .export import ExportError

    return ExportError(message)


def _plain_error(message: str) -> Exception:
    return ValueError(message)


def contour_groups(n: int, offsets: Sequence[int] | None = None,
                   holes: Sequence[bool] | None = None,
                   error=_plain_error) -> list[list[tuple[int, int]]]:
    """Contours grouped for filling: each outer contour with the holes that follow it.

    Parameters
    ----------
    n : vertices per frame.
    offsets : C + 1 increasing ints from 0 to ``n``; None is one contour.
    holes : C bools; a hole belongs to the nearest outer contour before it (a hole
        with none before it is drawn as a group of its own).

    Returns
    -------
    Groups, each a list of ``(start, stop)`` vertex ranges, the outer contour first.

    Raises
    ------
    ValueError (an ``ExportError`` from the writers) for a layout that does not fit.
    """
    if offsets is None:
        if holes is not None and len(holes) not in (0, 1):
            raise error("holes given without offsets (one contour has one holes value)")
        return [[(0, n)]]
    try:
        off = [int(o) for o in offsets]
    except (TypeError, ValueError):
        raise error(f"offsets must be whole numbers, got {offsets!r}") from None
    if any(float(o) != int(o) for o in offsets):
        raise error(f"offsets must be whole numbers, got {offsets!r}")
    if len(off) < 2 or off[0] != 0 or off[-1] != n:
        raise error(f"offsets must run from 0 to N = {n}, got {off}")
    if any(b - a < 3 for a, b in zip(off, off[1:], strict=False)):
        raise error(f"every contour needs at least 3 vertices (offsets {off})")
    count = len(off) - 1
    flags = [False] * count if holes is None else list(holes)
    if len(flags) != count or not all(isinstance(h, bool | np.bool_) for h in flags):
        raise error(f"holes must be {count} true/false values, got {holes!r}")
    groups: list[list[tuple[int, int]]] = []
    for j in range(count):
        span = (off[j], off[j + 1])
        if flags[j] and groups:
            groups[-1].append(span)
        else:
            groups.append([span])
    return groups


def precision_of(opts: Mapping[str, Any], error=_plain_error) -> int:
    """The ``precision`` option: decimals of pixel coordinates, 0-6 (default 1)."""
    value = opts.get("precision", PRECISION_OPTION.default)
    if isinstance(value, bool) or not isinstance(value, int | np.integer) or not 0 <= value <= 6:
        raise error(f"precision must be a whole number 0-6, got {value!r}")
    return int(value)


def format_number(value: float, decimals: int) -> str:
    """``value`` rounded to ``decimals``, with no trailing zeros and no ``-0``."""
    text = f"{value:.{decimals}f}"
    if decimals:
        text = text.rstrip("0").rstrip(".")
    return "0" if text in ("-0", "") else text


def render_module():
    """The frame-drawing module, :mod:`fdstudio.io.frame_render` (it imports Qt)."""
    from . import frame_render

    return frame_render


@dataclass(frozen=True)
class Prepared:
    """One writer call, decided: what to draw, where, and how.

    ``frames`` are the exported frames (``indices`` of the input); ``style`` the
    :class:`~fdstudio.io.frame_style.Style`; ``geometry`` a
    :class:`~fdstudio.io.frame_style.FrameGeometry` with that style and the export's
    fixed view (the bounding box of the exported frames, as the PNG export fits them);
    ``fps``, ``loop``, ``columns`` the timing and grid; ``groups`` the contour groups;
    ``decimals`` the precision; ``opts`` the format's own options.
    """

    frames: np.ndarray
    indices: list[int]
    style: Any
    geometry: Any
    fps: float
    loop: bool
    columns: int | None
    groups: list[list[tuple[int, int]]]
    decimals: int
    opts: dict[str, Any]

    def pixels(self, k: int) -> np.ndarray:
        """(N, 2) pixel coordinates of exported frame ``k`` (as the PNG export maps it)."""
        z = self.frames[k]
        return self.geometry.mapping(z).points(z)

    @functools.cached_property
    def renderer(self):
        """A :class:`~fdstudio.io.frame_render.FrameRenderer` (QPainter) with the same
        style and view, made on first use: the formats that draw pixels need Qt."""
        return render_module().FrameRenderer(self.style, self.geometry.view)


_STYLE_KEYS = ("width", "height", "margin", "stroke", "stroke_width", "fill", "background",
               "fill_rule", "antialias")


def _check_frames(frames: np.ndarray) -> np.ndarray:
    z = np.asarray(frames, dtype=complex)
    if z.ndim != 2 or z.shape[0] < 1 or z.shape[1] < 3:
        raise _error(f"frames must be (Q+1, N) with N >= 3, got shape {z.shape}")
    if not np.isfinite(z).all():
        raise _error("the frames hold non-finite coordinates (NaN or infinity)")
    return z


def _whole(opts: Mapping[str, Any], name: str, default, lo: int) -> Any:
    value = opts.get(name, default)
    if value is None and default is None:
        return None
    if isinstance(value, bool) or not isinstance(value, int | np.integer) or value < lo:
        raise _error(f"{name} must be a whole number of at least {lo}, got {value!r}")
    return int(value)


def _indices(count: int, first: int, last: int | None, step: int) -> list[int]:
    last = count - 1 if last is None else last
    if not (0 <= first < count and 0 <= last < count):
        raise _error(f"frame range {first}–{last} is outside 0–{count - 1}")
    if last < first:
        raise _error(f"the frame range {first}–{last} is empty")
    return list(range(first, last + 1, step))


def _finish(z: np.ndarray, indices: list[int], style, view, fps: float, loop: bool,
            columns: int | None, opts: dict[str, Any]) -> Prepared:
    from .frame_style import FrameGeometry

    groups = contour_groups(z.shape[1], opts.get("offsets"), opts.get("holes"), _error)
    decimals = precision_of(opts, _error)
    return Prepared(z[indices], indices, style, FrameGeometry(style, view), fps, loop,
                    columns, groups, decimals, opts)


def prepare(frames: np.ndarray, options: Mapping[str, Any] | None) -> Prepared:
    """Everything a ``write_x(path, frames, descriptors, options)`` call needs, chosen as
    the PNG sequence export chooses it: ``size`` sets width and height, the margin
    defaults to 3 % of the smaller side, the view is the bounding box of the exported
    frames (``fixed_view``, the default), the range is ``first``–``last`` by ``step``.

    Raises
    ------
    ExportError for frames or options that cannot be drawn.
    """
    from . import frame_style as render

    z = _check_frames(frames)
    opts = merged_options(options)
    if "size" in opts:  # a square image
        opts.setdefault("width", opts["size"])
        opts.setdefault("height", opts["size"])
    kw = {k: opts[k] for k in _STYLE_KEYS if k in opts}
    if "margin" not in kw:  # 3 % of the smaller side (24 px at the default 800)
        try:
            side = min(int(kw.get("width", 800)), int(kw.get("height", 800)))
        except (TypeError, ValueError):
            side = 800  # Style refuses the bad size below, with its own message
        kw["margin"] = max(1.0, round(0.03 * side))
    try:
        style = render.Style(**kw)
    except (TypeError, ValueError) as exc:
        raise _error(str(exc)) from None
    fps = opts.get("fps", 12.0)
    if isinstance(fps, bool) or not isinstance(fps, int | float) or not 0 < fps <= 240:
        raise _error(f"fps must be a number between 0 and 240, got {fps!r}")
    loop = opts.get("loop", True)
    if not isinstance(loop, bool):
        raise _error(f"loop must be true or false, got {loop!r}")
    fixed = opts.get("fixed_view", True)
    if not isinstance(fixed, bool):
        raise _error(f"fixed_view must be true or false, got {fixed!r}")
    indices = _indices(z.shape[0], _whole(opts, "first", 0, 0), _whole(opts, "last", None, 0),
                       _whole(opts, "step", 1, 1))
    columns = _whole(opts, "columns", None, 1)
    view = render.export_view(z, z[indices], fixed)
    return _finish(z, indices, style, view, float(fps), loop, columns, opts)


def prepare_job(job) -> Prepared:
    """The same from an export driver's job (``fdstudio.io.export.Job`` of the format
    table: ``frames``, ``indices``, ``options`` with ``style``, ``fps``, ``loop``,
    ``columns`` and the format's own options in ``options.extra``; a compound layout as
    ``offsets``/``holes`` in ``extra`` or ``meta``).
    """
    z = _check_frames(job.frames)
    options = job.options
    opts = {**(getattr(options, "meta", None) or {}), **(getattr(options, "extra", None) or {})}
    opts = {k: v for k, v in opts.items()
            if k in ("offsets", "holes") or k in getattr(options, "extra", {})}
    indices = list(job.indices)
    return _finish(z, indices, options.style, job.view(), float(options.fps),
                   bool(options.loop), options.columns, opts)
