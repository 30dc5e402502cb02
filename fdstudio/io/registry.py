"""The one table of shape readers: each input format is one row, read once.

A *shape spec* names a preset (``star:5@128``), a file by its extension (``icon.svg``,
``run.npz#10``: the text after ``#`` is the reader's fragment) or ``scheme:ARGUMENT``
(``glyph:B``). :func:`read_source` reads it once into a :class:`ShapeSource`, from which
both views are derived without reading again:

- :meth:`ShapeSource.contours` — the compound shape: every contour with its holes, in the
  source's units (:class:`~fdstudio.io.points_layout.Contours`);
- :meth:`ShapeSource.outline` — one outline, by the format's own rule (its largest
  outline as drawn, for SVG and glyphs; the traced silhouette for images; the largest
  contour of a points file). A reader that gives only contours: the largest outer one.
  A reader that gives only one outline: the compound shape is that outline.

:func:`fdstudio.io.shapes.load_shape` and :func:`~fdstudio.io.shapes.load_compound` are
those two views brought to a vertex count; the import dialog and the CLI read a spec
once here and ask for both.

A file row is ``fn(path, fragment, cancel) -> ShapeSource``; a scheme row
``fn(argument) -> ShapeSource``. Rows may be ``"package.module:function"``, imported on
first use, which keeps Pillow, scikit-image, svgelements and Qt out of start-up and this
module free of any reader's import (no import circle through the table).
"""

from __future__ import annotations

import importlib
import os
import re
import threading
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any

import numpy as np

from fdstudio.core import MAX_COORDINATE, MAX_POINTS, PRESETS, CurveError, clean, preset

from .points_common import InputError
from .points_layout import Contours

__all__ = ["ShapeSource", "Reader", "SchemeReader", "register_reader", "register_scheme_reader",
           "reader_for", "read_source", "spec_kind", "file_extensions", "scheme_names",
           "check_n", "check_preset_spec", "PRESET_PARAMETERS", "resolve"]

#: ``fn(path, fragment, cancel) -> ShapeSource``; ``cancel`` is a ``threading.Event`` or
#: None (an SVG import stops between shapes when it is set).
Reader = Callable[..., "ShapeSource"]
#: ``fn(argument) -> ShapeSource``.
SchemeReader = Callable[[str], "ShapeSource"]

_SCHEME_RE = re.compile(r"^([A-Za-z][A-Za-z0-9_+-]*):(.*)$", re.DOTALL)
_EXT_RE = re.compile(r"\.[A-Za-z][A-Za-z0-9]{0,7}$")

#: The one table: ``".ext"`` → a file reader, ``"scheme:"`` → a scheme reader.
_READERS: dict[str, Any] = {
    **{ext: "fdstudio.io.points:read_points_source"
       for ext in (".csv", ".txt", ".npy", ".json", ".npz")},
    ".svg": "fdstudio.io.importers:read_svg",
    **{ext: "fdstudio.io.importers:read_image"
       for ext in (".png", ".jpg", ".jpeg", ".bmp", ".tif", ".tiff")},
    "glyph:": "fdstudio.io.importers:read_glyph",
}


class ShapeSource:
    """What one read of a shape spec gives: its compound shape and its one outline.

    Parameters
    ----------
    where : how the source is named in messages (the path, the spec).
    outline : ``fn(n) -> points`` — the one outline at ``n`` vertices (None: the
        reader's default); anything :func:`fdstudio.core.clean` accepts. None: the largest
        outer contour of ``contours``.
    contours : ``fn(notes) -> Contours`` — every contour with its holes (``notes``: a list
        for one-line remarks). None: the source is one outline (:attr:`compound` False).
    outlines : the candidate outlines as drawn (an SVG's or a glyph's closed outlines),
        for a dialog that lets the user pick one.
    image : the decoded image of a raster source (a threshold preview traces it again).

    Each view is computed once (an error too) and kept; neither reads the file again.
    """

    def __init__(self, where: str, outline: Callable[[int | None], Any] | None = None,
                 contours: Callable[[list[str]], Contours] | None = None, *,
                 outlines: Sequence[Any] = (), image: Any = None) -> None:
        if outline is None and contours is None:
            raise ValueError("a shape source needs an outline or contours")
        self.where = where
        self._outline_fn = outline
        self._contours_fn = contours
        self.outlines = tuple(outlines)
        self.image = image
        self.notes: list[str] = []
        self._outlines_at: dict[int | None, Any] = {}
        self._contours: Contours | Exception | None = None

    @property
    def compound(self) -> bool:
        """Whether the reader gives contours of its own (else the shape is the outline)."""
        return self._contours_fn is not None

    def contours(self) -> Contours:
        """Every contour with its holes, in the source's units (computed once).

        A source of one outline gives it as one contour, kept as read."""
        if self._contours is None:
            try:
                if self._contours_fn is None:
                    self._contours = Contours([self.outline()], [False], False)
                else:
                    self._contours = self._contours_fn(self.notes)
            except Exception as exc:  # kept, so asking again does not read again
                self._contours = exc
        if isinstance(self._contours, Exception):
            raise self._contours
        return self._contours

    def outline(self, n: int | None = None) -> Any:
        """The one outline at ``n`` vertices (None: the reader's default), by the
        format's rule; for a reader of contours only, the largest outer contour."""
        if n not in self._outlines_at:
            try:
                if self._outline_fn is not None:
                    got: Any = self._outline_fn(n)
                else:
                    got = largest_outer(self.contours())
            except Exception as exc:
                got = exc
            self._outlines_at[n] = got
        got = self._outlines_at[n]
        if isinstance(got, Exception):
            raise got
        return got


def largest_outer(got: Contours) -> np.ndarray:
    """The outer contour of largest area (holes by ``got.holes``, else by nesting)."""
    from fdstudio.core import Shape, signed_area

    contours = [clean(z) for z in got.contours]
    holes = got.holes if got.holes is not None else Shape(contours).holes
    outer = [z for z, h in zip(contours, holes, strict=True) if not h] or contours
    return max(outer, key=lambda z: abs(float(signed_area(z))))


def _norm_ext(ext: str) -> str:
    ext = ext.strip().lower()
    if not ext:
        raise ValueError("an extension is needed, e.g. '.svg'")
    return ext if ext.startswith(".") else "." + ext


def _scheme_key(name: str) -> str:
    key = name.strip().lower()
    if not _SCHEME_RE.match(key + ":"):
        raise ValueError(f"bad scheme name {name!r}")
    if key in PRESETS:
        raise ValueError(f"{name!r} is a preset name")
    return key + ":"


def register_reader(ext: str, fn: Reader | str) -> None:
    """Make files ending in ``ext`` (any case; ``".pair.npz"`` allowed, the longest
    registered ending wins) read by ``fn(path, fragment, cancel) -> ShapeSource``.

    A later registration for the same ending replaces the earlier one."""
    _READERS[_norm_ext(ext)] = fn


def register_scheme_reader(name: str, fn: SchemeReader | str) -> None:
    """Make ``name:ARGUMENT`` specs read by ``fn(ARGUMENT) -> ShapeSource``; ``name``
    starts with a letter and is not a preset name."""
    _READERS[_scheme_key(name)] = fn


def reader_for(key: str) -> Any:
    """The row of ``".ext"`` or ``"scheme:"`` (None when there is none)."""
    return _READERS.get(key)


def file_extensions() -> tuple[str, ...]:
    """The file endings with a reader, sorted."""
    return tuple(sorted(k for k in _READERS if k.startswith(".")))


def scheme_names() -> tuple[str, ...]:
    """The registered ``scheme:`` names, sorted."""
    return tuple(sorted(k[:-1] for k in _READERS if k.endswith(":")))


def resolve(fn: Any) -> Callable[..., Any]:
    """``fn``, or the function a ``"package.module:function"`` row names."""
    if callable(fn):
        return fn
    module, _, attr = str(fn).partition(":")
    try:
        return getattr(importlib.import_module(module), attr)
    except (ImportError, AttributeError) as exc:
        raise InputError(f"the reader {fn} is not available ({exc})") from None


def _ending(name: str) -> str:
    """The longest registered ending of ``name`` (case-insensitive), else its suffix."""
    low = Path(name).name.lower()
    hits = [e for e in _READERS if e.startswith(".") and low.endswith(e)]
    return max(hits, key=len) if hits else Path(low).suffix


def _split_file(spec: str) -> tuple[str, str | None]:
    if os.path.exists(spec) or "#" not in spec:
        return spec, None
    path, _, fragment = spec.rpartition("#")
    return path, fragment


def _preset_name(spec: str) -> str:
    return spec.strip().lower().partition("@")[0].split(":")[0]


def spec_kind(spec: str) -> str:
    """How ``spec`` is read: ``"scheme"``, ``"file"`` or ``"preset"``.

    A name that is neither a registered scheme, an existing file, a file with a known
    extension nor a path-looking name is taken as a preset (and may then be refused).
    """
    text = spec.strip()
    m = _SCHEME_RE.match(text)
    if m and m.group(1).lower() + ":" in _READERS and not os.path.exists(text):
        return "scheme"
    path, _ = _split_file(text)
    if os.path.exists(path):
        return "file"
    if _ending(path) in _READERS:
        return "file"
    if _preset_name(text) in PRESETS:
        return "preset"
    if os.sep in path or "/" in path or _EXT_RE.search(path):
        return "file"
    return "preset"


def check_n(n: int | None) -> int | None:
    """``n`` as an int, refused (one line) below 3 or above the vertex limit."""
    if n is None:
        return None
    n = int(n)
    if n < 3:
        raise InputError(f"N = {n} is too small (a closed curve needs at least 3 vertices)")
    if n > MAX_POINTS:
        raise InputError(f"N = {n:,} is above the limit of {MAX_POINTS:,}")
    return n


#: What each preset parameter may be, checked on the spec's text before anything is
#: built (``polygon:1e8`` once took 5.4 GB and 21 s): (name, whole number?, lo, hi).
#: A polygon or star with more corners than the vertex limit could not show them.
PRESET_PARAMETERS: dict[str, tuple[tuple[str, bool, float, float], ...]] = {
    "circle": (("radius", False, 1e-12, MAX_COORDINATE),),
    "polygon": (("sides", True, 3, MAX_POINTS),),
    "star": (("points", True, 2, MAX_POINTS // 2), ("inner radius", False, 1e-9, 1.0)),
    "heart": (),
}


def check_preset_spec(text: str) -> None:
    """Refuse a preset spec whose parameters are out of range, before it is built.

    Raises
    ------
    InputError
        One line naming the spec, the parameter and its range.
    """
    body, _, count = text.strip().lower().partition("@")
    name, *args = body.split(":")
    if count:
        try:
            n = int(count)
        except ValueError:
            raise InputError(f"{text}: bad vertex count {count[:20]!r} after '@' (a whole "
                             f"number from 3 to {MAX_POINTS:,})") from None
        check_n(n)
    table = PRESET_PARAMETERS.get(name)
    if table is None:
        if args and name.startswith("fig1"):
            raise InputError(f"{text}: the Fig. 1 shapes take no parameters")
        return  # unknown names are core.preset's to refuse
    if len(args) > len(table):
        raise InputError(f"{text}: {name} takes at most {len(table)} parameter(s)")
    for arg, (what, whole, lo, hi) in zip(args, table, strict=False):
        try:
            value = float(arg)
        except ValueError:
            return  # not a number: core.preset's own message says so
        if whole and value.is_integer() is False:
            raise InputError(f"{text}: the {name}'s {what} must be a whole number")
        if not (lo <= value <= hi):  # NaN fails this too
            shown = f"{hi:,.0f}" if whole else f"{hi:g}"
            raise InputError(f"{text}: the {name}'s {what} must be from {lo:g} to {shown}")


def _preset_source(text: str) -> ShapeSource:
    check_preset_spec(text)

    def outline(n: int | None) -> np.ndarray:
        try:
            return preset(text, n)
        except CurveError as exc:
            msg = str(exc)
            if msg.startswith("unknown shape"):
                known = ", ".join(file_extensions())
                raise InputError(f"unknown shape {text!r}: not a preset ({', '.join(PRESETS)}) "
                                 f"nor a readable file ({known})") from None
            raise InputError(f"{text}: {msg}") from None

    return ShapeSource(text, outline)


def read_source(spec: str, cancel: threading.Event | None = None) -> ShapeSource:
    """Read ``spec`` once (see the module docstring).

    Parameters
    ----------
    spec : a preset, a file (``path`` or ``path#FRAGMENT``) or ``scheme:ARGUMENT``.
    cancel : set from another thread to stop a long read (an SVG, between shapes).

    Raises
    ------
    InputError
        One line for the user: an empty spec, an unknown preset or file type, a file that
        cannot be read (each reader's caps and refusals).
    """
    text = spec.strip()
    if not text:
        raise InputError("empty shape name")
    kind = spec_kind(text)
    if kind == "scheme":
        name, _, arg = text.partition(":")
        source = resolve(_READERS[name.lower() + ":"])(arg)
        source.where = text
        return source
    if kind == "file":
        path, fragment = _split_file(text)
        ext = _ending(path)
        if ext not in _READERS:
            known = ", ".join(file_extensions())
            if not os.path.exists(path):
                raise InputError(f"{path}: no such file (and {ext or 'no extension'} files "
                                 f"cannot be read; readable: {known})")
            raise InputError(f"{path}: cannot read {ext or 'extension-less'} files "
                             f"(readable: {known})")
        source = resolve(_READERS[ext])(Path(path), fragment, cancel)
        source.where = path  # messages name the file as it was given
        return source
    return _preset_source(text)
