"""One entry point for every shape the user can name: presets, files and schemes.

:func:`load_shape` takes a *shape spec*:

- a preset, as :func:`fdstudio.core.preset` reads it: ``circle``, ``star:5``,
  ``star:5:0.4``, ``fig1c``, ``star:5@128`` …;
- a file, by extension, through the loader registered for it: built in are
  ``.csv``/``.txt``, ``.npy``, ``.json`` and ``.npz`` (:mod:`fdstudio.io.points`).
  ``file.ext#FRAGMENT`` passes ``FRAGMENT`` to the loader (a frame number for frames
  files; an outline index for ``.svg`` once that loader exists);
- ``scheme:ARGUMENT`` for a registered scheme, e.g. ``glyph:A`` once registered.

Every spec is read once by the one table of readers, :mod:`fdstudio.io.registry`
(:func:`read_source` → a :class:`~fdstudio.io.registry.ShapeSource`); :func:`load_shape`
is its one outline (:func:`outline_of`), :func:`load_compound` its every contour
(:func:`compound_of`). A caller that wants both reads once and asks for both. The
``register_*`` functions below are facades over that table: each puts one row in it.

Extending it (no change to the CLI or the GUI needed)::

    from fdstudio.io.shapes import register_loader, register_scheme

    register_loader(".svg", read_svg_outline)            # fn(path, fragment, n) -> points
    register_loader(".png", "fdstudio.io.images:trace")  # lazy: imported on first use
    register_scheme("glyph", glyph_outline)              # fn(argument, n) -> points

A loader returns anything :func:`fdstudio.core.clean` accepts (complex (N,) or real
(N, 2)) and raises :class:`~fdstudio.io.points.InputError` with a one-line message for
the user. :func:`load_shape` cleans the result and brings it to ``n`` vertices.

Compound shapes (issue 12, docs/math.md §14)
---------------------------------------
:func:`load_compound` reads the same specs as a :class:`fdstudio.core.Shape`: every
contour with its holes. Sources with a compound reader (registered with
:func:`register_compound_loader` / :func:`register_compound_scheme`) give all their
contours — points files (a CSV ``contour`` column, ``.npz`` ``offsets``/``holes``,
JSON contours), SVG drawings, images and glyphs once :mod:`fdstudio.io.importers` is
registered —; any other spec (presets, plug-in loaders) is one outer contour, read by
:func:`load_shape`. A compound reader is ``fn(path_or_argument, fragment, notes) ->
Contours``.
"""

from __future__ import annotations

import inspect
import threading
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np

from fdstudio.core import CurveError, clean, to_common_n

from . import registry
from .points_common import InputError
from .points_layout import Contours
from .registry import (
    PRESET_PARAMETERS,
    ShapeSource,
    check_preset_spec,
    read_source,
    resolve,
    scheme_names,
    spec_kind,
)
from .registry import check_n as _check_n

__all__ = [
    "Loader",
    "SchemeLoader",
    "register_loader",
    "register_scheme",
    "loader_extensions",
    "scheme_names",
    "spec_kind",
    "load_shape",
    "load_compound",
    "read_source",
    "outline_of",
    "compound_of",
    "ShapeSource",
    "Contours",
    "CompoundLoader",
    "register_compound_loader",
    "register_compound_scheme",
    "compound_extensions",
    "DEFAULT_COMPOUND_POINTS",
    "check_preset_spec",
    "PRESET_PARAMETERS",
]

#: ``fn(path, fragment, n) -> points``; ``fragment`` is the text after ``#`` or None, ``n``
#: the vertex count asked for or None (a loader that samples curves can use it; the
#: result is resampled to ``n`` anyway). Two-argument ``fn(path, fragment)`` also works.
Loader = Callable[..., Any]
#: ``fn(argument, n) -> points``; ``n`` is the vertex count asked for, or None.
SchemeLoader = Callable[[str, "int | None"], Any]
#: ``fn(path, fragment, notes) -> Contours`` (a scheme: ``fn(argument, notes)``);
#: ``notes`` is a list the reader may append one-line remarks to (skipped strokes …).
CompoundLoader = Callable[..., Contours]


def _call_loader(fn: Callable[..., Any], path: Path, fragment: str | None, n: int | None):
    try:
        params = inspect.signature(fn).parameters.values()
    except (TypeError, ValueError):
        return fn(path, fragment)
    positional = [p for p in params if p.kind in (p.POSITIONAL_ONLY, p.POSITIONAL_OR_KEYWORD)]
    if len(positional) >= 3 or any(p.kind == p.VAR_POSITIONAL for p in params):
        return fn(path, fragment, n)
    return fn(path, fragment)


class _Plugin:
    """The registry row a facade makes: a plug-in's outline loader and/or contour reader
    (a row registered earlier, kept as ``base``, gives the view not plugged in)."""

    def __init__(self, base: Any = None, scheme: bool = False) -> None:
        self.base = base
        self.scheme = scheme
        self.outline: Any = None
        self.contours: Any = None

    def _base(self, *args: Any) -> ShapeSource | None:
        if self.base is None:
            return None
        return resolve(self.base)(*args)

    def __call__(self, first: Any, fragment: str | None = None,
                 cancel: threading.Event | None = None) -> ShapeSource:
        base = self._base(first) if self.scheme else self._base(first, fragment, cancel)
        outline, contours = self.outline, self.contours
        if outline is not None:
            out: Any = ((lambda n: resolve(outline)(first, n)) if self.scheme else
                        (lambda n: _call_loader(resolve(outline), first, fragment, n)))
        else:
            out = None if base is None else base.outline
        if contours is not None:
            every: Any = ((lambda notes: resolve(contours)(first, notes)) if self.scheme else
                          (lambda notes: resolve(contours)(first, fragment, notes)))
        else:
            every = base.contours if base is not None and base.compound else None
        return ShapeSource(str(first), out, every)


def _plug(key: str, scheme: bool) -> _Plugin:
    row = registry.reader_for(key)
    if not isinstance(row, _Plugin):
        row = _Plugin(row, scheme)
        if scheme:
            registry.register_scheme_reader(key[:-1], row)
        else:
            registry.register_reader(key, row)
    return row


def _ext_key(ext: str) -> str:
    return registry._norm_ext(ext)  # refuses an empty one


def _scheme(name: str) -> str:
    return registry._scheme_key(name)  # refuses a bad or a preset name


def register_loader(ext: str, fn: Loader | str) -> None:
    """Read files ending in ``ext`` with ``fn(path, fragment, n) -> points``.

    A facade over :func:`fdstudio.io.registry.register_reader`: the file's row then gives
    ``fn``'s outline (its compound shape: that outline, unless the row has contours).

    Parameters
    ----------
    ext : the ending, with or without the dot, any case (``".svg"``); several parts are
        allowed (``".pair.npz"``) and the longest registered ending of a name wins.
    fn : the loader, or ``"package.module:function"`` to import it on first use (keeps
        heavy dependencies such as Pillow out of start-up). A later registration for
        the same extension replaces the earlier one.
    """
    _plug(_ext_key(ext), False).outline = fn


def register_scheme(name: str, fn: SchemeLoader | str) -> None:
    """Make ``name:ARGUMENT`` specs call ``fn(ARGUMENT, n) -> points``.

    Parameters
    ----------
    name : the scheme, letters first (``"glyph"``). It must not be a preset name.
    fn : the loader, or ``"package.module:function"`` to import it on first use.
    """
    _plug(_scheme(name), True).outline = fn


def register_compound_loader(ext: str, fn: CompoundLoader | str) -> None:
    """Read every contour of files ending in ``ext`` with ``fn(path, fragment, notes)``.

    ``fn`` may be ``"package.module:function"``, imported on first use. The row's one
    outline stays its :func:`register_loader` loader's; without one, the largest outer
    contour.
    """
    _plug(_ext_key(ext), False).contours = fn


def register_compound_scheme(name: str, fn: CompoundLoader | str) -> None:
    """Make :func:`load_compound` read ``name:ARGUMENT`` with ``fn(argument, notes)``."""
    _plug(_scheme(name), True).contours = fn


def compound_extensions() -> tuple[str, ...]:
    """The file extensions whose readers give every contour (not only one outline)."""

    def every(ext: str, row: Any) -> bool:
        if isinstance(row, _Plugin):
            return row.contours is not None or (row.base is not None and every(ext, row.base))
        return not (ext == ".npy" and row == "fdstudio.io.points:read_points_source")

    return tuple(e for e in registry.file_extensions() if every(e, registry.reader_for(e)))


def loader_extensions() -> tuple[str, ...]:
    """The file extensions :func:`load_shape` can read, e.g. ``('.csv', '.json', …)``."""
    return registry.file_extensions()


def outline_of(source: ShapeSource, n: int | None = None, method: str = "arclength"
               ) -> np.ndarray:
    """The one outline of a source read once, cleaned and brought to ``n`` vertices (the
    arguments and the result of :func:`load_shape`)."""
    n = _check_n(n)
    raw = source.outline(n)
    try:
        z = clean(raw)
        if n is not None and z.size != n:
            z = to_common_n(z, n, method)
    except CurveError as exc:
        raise InputError(f"{source.where}: {exc}") from None
    return z


def load_shape(spec: str, n: int | None = None, method: str = "arclength") -> np.ndarray:
    """The closed polygon a shape spec names (see the module docstring).

    Parameters
    ----------
    spec : a preset (``"star:5@128"``), a file (``"outline.csv"``, ``"run.npz#10"``) or
        ``scheme:ARGUMENT``.
    n : the vertex count wanted. Presets are generated at ``n`` (an explicit ``@N`` in
        the spec is then resampled to ``n``); files keep their own vertices when ``n`` is
        None and are otherwise brought to ``n`` by ``method``.
    method : ``"arclength"`` (resample, docs/math.md §10) or ``"pseudo"`` (insert
        pseudo-vertices on the longest edges; reducing falls back to arc length).

    Returns
    -------
    complex array (N,), cleaned (:func:`fdstudio.core.clean`).

    Raises
    ------
    InputError
        One line for the user: unknown preset or file type, a file that cannot be read,
        a bad shape.
    """
    n = _check_n(n)
    return outline_of(read_source(spec), n, method)


#: The total vertex budget of an imported drawing (SVG, image, glyph) when none is asked
#: for: the single-outline import's N (``limits.DEFAULT_IMPORT_N``), or 16 per contour
#: when the contours are many.
DEFAULT_COMPOUND_POINTS = 256


def _budgeted(contours: list[np.ndarray], total: int, method: str, where: str) -> list[np.ndarray]:
    from fdstudio.core import budget

    per = np.array([np.abs(np.roll(z, -1) - z).sum() for z in contours])
    from fdstudio.core.compound import MIN_CONTOUR_POINTS

    least = MIN_CONTOUR_POINTS * len(contours)
    if total < least:
        raise InputError(f"{where}: {total} vertices are too few for {len(contours)} contours "
                         f"(at least {MIN_CONTOUR_POINTS} each: {least})")
    try:
        counts = budget(per, total)
    except ValueError as exc:
        raise InputError(f"{where}: {exc}") from None
    return [to_common_n(z, int(k), method) for z, k in zip(contours, counts, strict=True)]


def load_compound(spec: str, total_points: int | None = None, method: str = "arclength",
                  keep_units: bool = False, notes: list[str] | None = None) -> Any:
    """The compound shape a spec names: every contour, with its holes (docs/math.md §14).

    Parameters
    ----------
    spec : as for :func:`load_shape`. ``drawing.svg`` gives every filled element
        (``drawing.svg#INDEX``: element INDEX only), ``scan.png`` every component above
        the minimum area with its holes (``#largest``: the largest outline only, holes
        filled; ``#min=0.5%`` or ``#min=200`` — a fraction of the image or pixels),
        ``glyph:B`` every contour of the text, a points file every contour it stores
        (``.npz``/``.json`` frames: ``#FRAME``); other specs give one outer contour.
    total_points : the total vertex budget, split over the contours in proportion to
        their perimeters (at least 16 each, :func:`fdstudio.core.budget`). None: imported
        drawings get :data:`DEFAULT_COMPOUND_POINTS` (16 per contour if that is more);
        points files keep their vertices; presets are generated at their default N.
    method : ``"arclength"`` or ``"pseudo"``, as for :func:`load_shape`.
    keep_units : imported drawings (SVG, images, glyphs) are by default normalised as a
        whole — centred on the mean of all their vertices and scaled so the farthest is
        at distance 1, the single-outline import's convention —; True keeps the source's
        coordinates (SVG user units after transforms, image pixels, glyph pixels at
        ``limits.GLYPH_PIXEL_SIZE``; y up, i.e. y negated), so two drawings of one
        artboard keep their relative place and size. Points files and presets always
        keep their coordinates.
    notes : if given, a list the readers append one-line remarks to (SVG strokes without
        fill skipped, contours dropped …); they are also logged on the
        ``fdstudio.io.shapes`` logger at INFO level.

    Returns
    -------
    :class:`fdstudio.core.Shape` (outer contours counter-clockwise, holes clockwise).

    Raises
    ------
    InputError
        One line for the user, as :func:`load_shape` (every reader's caps and refusals
        apply), or a budget too small for the contours.
    """
    total = _check_n(total_points)
    return compound_of(read_source(spec), total, method, keep_units, notes)


def compound_of(source: ShapeSource, total_points: int | None = None,
                method: str = "arclength", keep_units: bool = False,
                notes: list[str] | None = None) -> Any:
    """Every contour of a source read once, brought to a vertex budget (the arguments
    after the spec and the result of :func:`load_compound`); a source of one outline is
    that outline at ``total_points``, as :func:`outline_of` gives it."""
    import logging

    from fdstudio.core import Shape
    from fdstudio.core.compound import MIN_CONTOUR_POINTS

    total = _check_n(total_points)
    if not source.compound:
        return Shape.single(outline_of(source, total, method))
    where = source.where
    got = source.contours()
    found = list(source.notes)
    for line in found:
        logging.getLogger(__name__).info("%s", line)
    if notes is not None:
        notes.extend(found)
    try:
        contours = [clean(z) for z in got.contours]
        if not contours:
            raise CurveError("no contour found")
        holes = None if got.holes is None else [bool(h) for h in got.holes]
        if holes is None:
            holes = list(Shape(contours).holes)
        if got.imported and total is None:
            total = max(DEFAULT_COMPOUND_POINTS, MIN_CONTOUR_POINTS * len(contours))
            _check_n(total)
        if total is not None:
            contours = _budgeted(contours, total, method, where)
        if got.imported and not keep_units:
            pts = np.concatenate(contours)
            centre = pts.mean()
            r = float(np.abs(pts - centre).max())
            if not np.isfinite(r) or r <= 0:
                raise CurveError("the drawing has no extent")
            contours = [(z - centre) / r for z in contours]
        return Shape(contours, holes)
    except CurveError as exc:
        raise InputError(f"{where}: {exc}") from None

