"""The one table of output formats: :data:`FORMATS`.

Each row (:class:`Format`) says what a format is called (key, label), which file names
ask for it (suffixes), its kind (``"sequence"``: one numbered file a frame; ``"file"``:
one image, animation or page; ``"data"``: vertex data), the function that writes it and
the options it takes, each with its type and range (:class:`Option`). Everything that
deals in formats reads this table:

- ``fdstudio export`` / ``pair`` (:mod:`fdstudio.cli`): format detection from ``-o``,
  the ``--help`` list, and ``-O KEY=VALUE`` parsing — every value is checked against its
  option's type and range and refused with one line naming the option and its range;
- :func:`fdstudio.io.export.export_frames`, the one export code path;
- the export dialog (:mod:`fdstudio.ui.export_dialog`): its format list, file suffixes
  and which option widgets apply.

Adding a format
---------------
1. Write the writer in a module of ``fdstudio/io`` (or anywhere importable):
   ``write(job)`` with a :class:`fdstudio.io.export.Job` — ``job.frames``,
   ``job.indices`` (the frames to write), ``job.paths`` (where to write: temporary
   names that the driver puts in place after success; never write the targets
   yourself), ``job.options`` (:class:`~fdstudio.io.export.ExportOptions`, with the
   format's own options in ``job.options.extra``) and ``job.tick(n)`` for progress.
   Raise :class:`~fdstudio.io.export.ExportError` for what the user must fix. Optionally
   a ``verify(path, job)`` that checks the finished file (the encoder's result).
   Files written beside the main one (the sprite atlas) are declared on the writer with
   :func:`fdstudio.io.atomic.with_companions` and written at ``job.path_of(file)``: they
   are then refused without ``--force`` and committed with the main file (issue 24).
2. Add one :class:`Format` row to :data:`FORMATS` below, its writer as the string
   ``"module:function"`` (imported on first use, so start-up stays light).

That is all: the CLI, the dialog and the API pick it up. Tests: add the format to the
parametrised round trips in ``tests/io/test_io_export.py``.
"""

from __future__ import annotations

import importlib
import math
import os
import re
from collections.abc import Callable, Iterable, Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Literal

from .limits import MAX_SIDE
from .points import InputError

__all__ = [
    "Option",
    "Format",
    "OptionError",
    "FORMATS",
    "MAX_SHEET_CELLS",
    "register_format",
    "detect_format",
    "format_for",
    "parse_options",
    "suffixes",
    "resolve",
]

Kind = Literal["sequence", "file", "data"]

#: Most frames one contact sheet shows (a bigger sheet is refused before any work).
MAX_SHEET_CELLS = 1024


class OptionError(InputError):
    """A writer option that is unknown, of the wrong type or out of range (one line)."""


_INT = re.compile(r"[+-]?\d{1,18}")
_TRUE = ("true", "yes", "on", "1")
_FALSE = ("false", "no", "off", "0")


@dataclass(frozen=True)
class Option:
    """One writer option: its name, type, range, default and help.

    Parameters
    ----------
    name : the key (``-O name=value``).
    type : ``"int"``, ``"float"``, ``"bool"``, ``"colour"`` (``#rrggbb``, a name or
        ``none``) or ``"choice"`` (one of ``choices``).
    lo, hi : the inclusive range of numbers (None: unbounded on that side).
    default : the value when not given (None: decided by the writer).
    help : one line for ``--help`` and tooltips.
    choices : the allowed words of a ``"choice"``.
    """

    name: str
    type: Literal["int", "float", "bool", "colour", "choice"]
    lo: float | None = None
    hi: float | None = None
    default: Any = None
    help: str = ""
    choices: tuple[str, ...] = ()

    def describe(self) -> str:
        """The accepted values in words: "a whole number from 1 to 16384", …"""
        if self.type == "bool":
            return "true or false"
        if self.type == "colour":
            return "a colour (#rrggbb, #rrggbbaa, a name such as steelblue, or none)"
        if self.type == "choice":
            return "one of " + ", ".join(self.choices)
        what = "a whole number" if self.type == "int" else "a number"
        fmt = (lambda v: f"{int(v)}") if self.type == "int" else (lambda v: f"{v:g}")
        if self.lo is not None and self.hi is not None:
            return f"{what} from {fmt(self.lo)} to {fmt(self.hi)}"
        if self.lo is not None:
            return f"{what} of at least {fmt(self.lo)}"
        if self.hi is not None:
            return f"{what} of at most {fmt(self.hi)}"
        return what

    def _refuse(self, value: object) -> OptionError:
        try:
            shown = repr(value)
        except ValueError:  # an int beyond Python's digit limit for str()
            shown = "a number of more than 4,300 digits"
        if len(shown) > 40:
            shown = shown[:40] + "…"
        return OptionError(f"option {self.name} must be {self.describe()}, got {shown}")

    def parse(self, value: object) -> Any:
        """The value checked and converted: from ``-O`` text or from a Python value.

        Raises
        ------
        OptionError
            One line naming the option and what it accepts.
        """
        if self.type == "bool":
            if isinstance(value, bool):
                return value
            if isinstance(value, str) and value.strip().lower() in _TRUE + _FALSE:
                return value.strip().lower() in _TRUE
            raise self._refuse(value)
        if self.type == "colour":
            if value is None:
                return None
            if not isinstance(value, str):
                raise self._refuse(value)
            from .frame_style import parse_colour

            try:
                rgba = parse_colour(value)
            except ValueError:
                raise self._refuse(value) from None
            return None if rgba is None else value.strip()
        if self.type == "choice":
            if isinstance(value, str) and value.strip().lower() in self.choices:
                return value.strip().lower()
            raise self._refuse(value)
        if self.type == "int":
            if isinstance(value, bool):
                raise self._refuse(value)
            if isinstance(value, str):
                text = value.strip()
                if not _INT.fullmatch(text):  # no 1.5, 1e3, [1], null, 5,000-digit numbers
                    raise self._refuse(value)
                v: Any = int(text)
            elif isinstance(value, int):
                v = value
            elif isinstance(value, float) and value.is_integer():
                v = int(value)
            else:
                raise self._refuse(value)
        else:  # float
            if isinstance(value, bool):
                raise self._refuse(value)
            if isinstance(value, str):
                try:
                    v = float(value.strip()) if len(value) <= 64 else math.nan
                except ValueError:
                    raise self._refuse(value) from None
            elif isinstance(value, int | float):
                try:
                    v = float(value)
                except OverflowError:
                    raise self._refuse(value) from None
            else:
                raise self._refuse(value)
            if not math.isfinite(v):
                raise self._refuse(value)
        if (self.lo is not None and v < self.lo) or (self.hi is not None and v > self.hi):
            raise self._refuse(value)
        return v


@dataclass(frozen=True)
class Format:
    """One output format: a row of :data:`FORMATS` (see the module docstring)."""

    key: str
    label: str
    suffixes: tuple[str, ...]
    kind: Kind
    writer: str | Callable[..., None]
    options: tuple[Option, ...] = ()
    verify: str | Callable[..., None] | None = None
    #: ``check(indices, options)``: refuse (ValueError) before any work is done
    check: str | Callable[..., None] | None = None
    #: most frames it can hold (None: no limit of its own)
    max_frames: int | None = None
    #: a module that must be importable, and the sentence to say when it is not; or a
    #: ``"package.module:function"`` returning None when the format can be written, else
    #: that sentence
    needs: tuple[str, str] | str | None = None
    #: only the matched pair (two frames) is written in it (``fdstudio pair``)
    pair: bool = False
    help: str = ""
    #: drawn with Qt (QPainter): refused with one line where PySide6 is not installed or
    #: does not load (the engine alone, README "Installing"); checked before ``needs``
    qt: bool = False

    @property
    def suffix(self) -> str:
        """The suffix a new file of this format gets."""
        return self.suffixes[0]

    def option(self, name: str) -> Option | None:
        """The option called ``name`` (None if the format has none of that name)."""
        return next((o for o in self.options if o.name == name), None)

    def available(self) -> str | None:
        """None when the format can be written here, else why not (one sentence)."""
        if self.qt:
            from .qt_offscreen import qt_missing

            why = qt_missing(f"export to {self.suffix}", "to draw the frames")
            if why is not None:
                return why
        if self.needs is None:
            return None
        if isinstance(self.needs, str):
            return resolve(self.needs)()
        module, why = self.needs
        try:
            importlib.import_module(module)
        except ImportError:
            return why
        return None


# -- the options ---------------------------------------------------------------------

_SIDE = MAX_SIDE  # fdstudio.io.limits: one definition (the export dialog's spin boxes too)
STYLE: tuple[Option, ...] = (
    Option("width", "int", 1, _SIDE, 800, "image width in pixels (a sheet's whole width)"),
    Option("height", "int", 1, _SIDE, 800, "image height in pixels"),
    Option("size", "int", 1, _SIDE, None, "width and height at once (a square image)"),
    Option("margin", "float", 0, _SIDE / 2, None,
           "empty border in pixels (default: 3 % of the smaller side)"),
    Option("stroke", "colour", default="#1b1b1b", help="outline colour"),
    Option("stroke_width", "float", 0, 1000, 2.0, "outline width in pixels (0: none)"),
    Option("fill", "colour", default=None, help="fill colour (default: none)"),
    Option("background", "colour", default="#ffffff", help="background (none: transparent)"),
    Option("fill_rule", "choice", default="nonzero", choices=("nonzero", "evenodd"),
           help="how self-crossing frames are filled"),
    Option("antialias", "bool", default=True, help="smooth edges"),
    Option("fixed_view", "bool", default=True,
           help="one view for all frames (nothing jumps); false: each frame fills the image"),
)
_MAXQ = 10**9
RANGE: tuple[Option, ...] = (
    Option("first", "int", 0, _MAXQ, 0, "first frame written"),
    Option("last", "int", 0, _MAXQ, None, "last frame written (default: the last)"),
    Option("step", "int", 1, _MAXQ, 1, "write every step-th frame"),
)
FPS = Option("fps", "float", 0.1, 240, 12.0, "frames per second (a GIF: at most 50)")
LOOP = Option("loop", "bool", default=True, help="repeat forever")
#: a contact sheet's height follows from its width, its grid and its frame count
SHEET_STYLE: tuple[Option, ...] = tuple(o for o in STYLE if o.name != "height")
SHEET: tuple[Option, ...] = (
    Option("columns", "int", 1, 1000, None, "columns of the grid (default: near-square)"),
    Option("labels", "bool", default=True, help="frame numbers under the thumbnails"),
)
#: digits after the point of an SVG sequence's pixel coordinates (2: a hundredth of a pixel,
#: as 0.1 wrote; the animated SVG and Lottie default to 1, a tenth)
PRECISION = Option("precision", "int", 0, 6, 2,
                   "decimals of pixel coordinates (1 is exact to a tenth of a pixel)")
#: digits after the point of vertex data (default: every digit, so the file is exact)
DATA_PRECISION = Option("precision", "int", 0, 17, None,
                        "decimals of coordinates and descriptors (default: exact)")
PNG_LEVEL = Option("compress_level", "int", 0, 9, 1,
                   "zlib level 0-9: 1 is fast and small for drawings, 9 smallest")


def _own(module: str) -> tuple[Option, ...]:
    """A writer module's own options (its ``FORMAT_OPTIONS``) as rows of this table."""
    mod = importlib.import_module(f"fdstudio.io.{module}")
    return tuple(Option(o.name, o.type, o.lo, o.hi, o.default, o.help, o.choices)
                 for o in mod.FORMAT_OPTIONS)


_ROWS: tuple[Format, ...] = (
    Format("png", "PNG sequence", (".png",), "sequence",
           "fdstudio.io.image_sequence:write_png", (*STYLE, *RANGE, PNG_LEVEL),
           help="OUT_0000.png … one file a frame", qt=True),
    Format("svg", "SVG sequence", (".svg",), "sequence",
           "fdstudio.io.image_sequence:write_svg", (*STYLE, *RANGE, PRECISION),
           help="OUT_0000.svg … one file a frame"),
    Format("gif", "animated GIF", (".gif",), "file", "fdstudio.io.animation:write_gif",
           (*STYLE, *RANGE, FPS, LOOP), verify="fdstudio.io.animation:verify_gif",
           check="fdstudio.io.animation:check_gif", qt=True),
    Format("mp4", "MP4 video (needs ffmpeg)", (".mp4",), "file",
           "fdstudio.io.animation:write_mp4", (*STYLE, *RANGE, FPS),
           verify="fdstudio.io.animation:verify_mp4", needs="fdstudio.io.ffmpeg:missing",
           qt=True),
    Format("sheet-png", "contact sheet, PNG", (".sheet.png",), "file",
           "fdstudio.io.sheet_render:write_png", (*SHEET_STYLE, *RANGE, *SHEET),
           verify="fdstudio.io.sheet_render:verify_png", max_frames=MAX_SHEET_CELLS,
           check="fdstudio.io.sheet_render:check", qt=True),
    Format("sheet-svg", "contact sheet, SVG", (".sheet.svg",), "file",
           "fdstudio.io.sheet_render:write_svg", (*SHEET_STYLE, *RANGE, *SHEET),
           max_frames=MAX_SHEET_CELLS, check="fdstudio.io.sheet_render:check"),
    Format("sheet-pdf", "contact sheet, PDF", (".pdf", ".sheet.pdf"), "file",
           "fdstudio.io.sheet_render:write_pdf", (*SHEET_STYLE, *RANGE, *SHEET),
           verify="fdstudio.io.sheet_render:verify_pdf", max_frames=MAX_SHEET_CELLS,
           check="fdstudio.io.sheet_render:check", qt=True),
    Format("anim-svg", "animated SVG (SMIL)", (".anim.svg",), "file",
           "fdstudio.io.anim_svg:write_job", (*STYLE, *RANGE, FPS, *_own("anim_svg")),
           help="one SVG whose path data is animated; plays in a browser with no script"),
    Format("lottie", "Lottie animation", (".lottie.json",), "file",
           "fdstudio.io.lottie:write_job", (*STYLE, *RANGE, FPS, *_own("lottie")),
           help="a Lottie file (lottie-web, After Effects' Bodymovin, Android/iOS players)"),
    Format("sprites", "sprite sheet + atlas", (".sprites.png",), "file",
           "fdstudio.io.sprites:write_job", (*STYLE, *RANGE, FPS, *_own("sprites")),
           help="OUT.sprites.png and a TexturePacker-style OUT.sprites.json atlas", qt=True),
    Format("npz", "vertex data, NumPy .npz", (".npz",), "data",
           "fdstudio.io.vertex_data:write_npz", RANGE,
           help="frames, descriptors, k and how they were made"),
    Format("csv", "vertex data, CSV", (".csv",), "data", "fdstudio.io.vertex_data:write_csv",
           RANGE, help="a table frame,vertex,x,y"),
    Format("json", "vertex data, JSON", (".json",), "data",
           "fdstudio.io.vertex_data:write_json", (*RANGE, DATA_PRECISION),
           help="k, frames, descriptors"),
    Format("pair-npz", "matched pair, NumPy .npz", (".pair.npz",), "data",
           "fdstudio.io.vertex_data:write_npz", (), pair=True,
           help="the two shapes as matched (frame 0 start, 1 end)"),
    Format("pair-json", "matched pair, JSON", (".pair.json",), "data",
           "fdstudio.io.vertex_data:write_json", (), pair=True,
           help="the two shapes as matched (frame 0 start, 1 end)"),
)

#: format key → :class:`Format`, in the order menus show them.
FORMATS: dict[str, Format] = {f.key: f for f in _ROWS}


def register_format(fmt: Format) -> None:
    """Add a row to :data:`FORMATS` (or replace the row with the same key)."""
    if fmt.kind not in ("sequence", "file", "data"):
        raise ValueError(f"unknown format kind {fmt.kind!r}")
    if not fmt.suffixes or not all(s.startswith(".") and s == s.lower() for s in fmt.suffixes):
        raise ValueError("suffixes must be lower-case and start with a dot")
    FORMATS[fmt.key] = fmt


def suffixes() -> list[str]:
    """Every suffix of every format, longest first (the order they are matched in)."""
    return sorted({s for f in FORMATS.values() for s in f.suffixes}, key=lambda s: (-len(s), s))


def detect_format(path: str | os.PathLike[str], pair: bool | None = None) -> Format:
    """The format a file name asks for, by its longest known suffix.

    ``x.sheet.png`` is the PNG contact sheet, ``x.png`` the PNG sequence, ``x.pair.npz``
    the matched pair. ``pair`` False skips the matched-pair rows (``fdstudio export``:
    ``x.pair.npz`` is then plain vertex data); None or True includes them.

    Raises
    ------
    InputError
        No format writes that name; the message lists the known suffixes.
    """
    name = Path(path).name.lower()
    for suffix in suffixes():
        if not (name.endswith(suffix) and len(name) > len(suffix)):
            continue
        for f in FORMATS.values():
            if suffix in f.suffixes and (pair is None or not f.pair or pair):
                return f
    ext = Path(name).suffix
    what = f"{ext} files" if ext else "a file without an extension"
    known = ", ".join(sorted({f.suffix for f in FORMATS.values()
                              if pair is None or not f.pair}))
    raise InputError(f"{Path(path)}: cannot write {what} (known: {known})")


def format_for(key: str) -> Format:
    """The row of a format key.

    Raises
    ------
    InputError
        An unknown key; the message lists the known ones.
    """
    try:
        return FORMATS[key]
    except KeyError:
        raise InputError(f"unknown export format {key!r}; choose one of "
                         f"{', '.join(FORMATS)}") from None


def parse_options(fmt: Format, values: Iterable[tuple[str, object]] | Mapping[str, object]
                  ) -> dict[str, Any]:
    """Check writer options against ``fmt``'s table: known names, types and ranges.

    Parameters
    ----------
    fmt : the format row.
    values : ``(name, value)`` pairs (the CLI's ``-O`` texts) or a mapping (the API).

    Returns
    -------
    dict
        The values converted (ints, floats, bools, colours); the last of repeated names.

    Raises
    ------
    OptionError
        An unknown name (the message lists the format's options) or a bad value (it
        names the option and its range).
    """
    items = values.items() if isinstance(values, Mapping) else values
    out: dict[str, Any] = {}
    for name, value in items:
        opt = fmt.option(str(name).strip())
        if opt is None:
            known = ", ".join(o.name for o in fmt.options) or "none"
            raise OptionError(f"{name!s} is not an option of {fmt.label} (its options: "
                              f"{known})")
        out[opt.name] = opt.parse(value)
    return out


def resolve(ref: str | Callable[..., Any]) -> Callable[..., Any]:
    """The function a row names (``"package.module:function"``), imported on first use.

    Raises
    ------
    InputError
        The module or the function cannot be found.
    """
    if callable(ref):
        return ref
    module, _, attr = ref.partition(":")
    try:
        return getattr(importlib.import_module(module), attr)
    except (ImportError, AttributeError) as exc:
        raise InputError(f"the writer {ref} is not available ({exc})") from None
