"""One entry point for every shape the user can name: presets, files and schemes.

:func:`load_shape` takes a *shape spec*:

- a preset, as :func:`fdstudio.core.preset` reads it: ``circle``, ``star:5``,
  ``star:5:0.4``, ``fig1c``, ``star:5@128`` …;
- a file, by extension, through the loader registered for it: built in are
  ``.csv``/``.txt``, ``.npy``, ``.json`` and ``.npz`` (:mod:`fdstudio.io.points`).
  ``file.ext#FRAGMENT`` passes ``FRAGMENT`` to the loader (a frame number for frames
  files; an outline index for ``.svg`` once that loader exists);
- ``scheme:ARGUMENT`` for a registered scheme, e.g. ``glyph:A`` once registered.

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

import importlib
import inspect
import os
import re
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np

from fdstudio.core import (
    MAX_COORDINATE,
    MAX_POINTS,
    PRESETS,
    CurveError,
    clean,
    preset,
    to_common_n,
)

from .points import (
    Contours,
    InputError,
    read_compound_points,
    read_csv_points,
    read_json_points,
    read_npy_points,
    read_npz_points,
)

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

_LOADERS: dict[str, Loader | str] = {}
_SCHEMES: dict[str, SchemeLoader | str] = {}

_COMPOUND_LOADERS: dict[str, Any] = {}
_COMPOUND_SCHEMES: dict[str, Any] = {}

_SCHEME_RE = re.compile(r"^([A-Za-z][A-Za-z0-9_+-]*):(.*)$", re.DOTALL)
_EXT_RE = re.compile(r"\.[A-Za-z][A-Za-z0-9]{0,7}$")


def _norm_ext(ext: str) -> str:
    ext = ext.strip().lower()
    if not ext:
        raise ValueError("an extension is needed, e.g. '.svg'")
    return ext if ext.startswith(".") else "." + ext


def register_loader(ext: str, fn: Loader | str) -> None:
    """Read files ending in ``ext`` with ``fn(path, fragment, n) -> points``.

    Parameters
    ----------
    ext : the ending, with or without the dot, any case (``".svg"``); several parts are
        allowed (``".pair.npz"``) and the longest registered ending of a name wins.
    fn : the loader, or ``"package.module:function"`` to import it on first use (keeps
        heavy dependencies such as Pillow out of start-up). A later registration for
        the same extension replaces the earlier one.
    """
    _LOADERS[_norm_ext(ext)] = fn


def register_scheme(name: str, fn: SchemeLoader | str) -> None:
    """Make ``name:ARGUMENT`` specs call ``fn(ARGUMENT, n) -> points``.

    Parameters
    ----------
    name : the scheme, letters first (``"glyph"``). It must not be a preset name.
    fn : the loader, or ``"package.module:function"`` to import it on first use.
    """
    key = name.strip().lower()
    if not _SCHEME_RE.match(key + ":"):
        raise ValueError(f"bad scheme name {name!r}")
    if key in PRESETS:
        raise ValueError(f"{name!r} is a preset name")
    _SCHEMES[key] = fn


#: ``fn(path, fragment, notes) -> Contours`` (a scheme: ``fn(argument, notes)``);
#: ``notes`` is a list the reader may append one-line remarks to (skipped strokes …).
CompoundLoader = Callable[..., Contours]


def register_compound_loader(ext: str, fn: CompoundLoader | str) -> None:
    """Read every contour of files ending in ``ext`` with ``fn(path, fragment, notes)``.

    ``fn`` may be ``"package.module:function"``, imported on first use. Files without a
    compound reader are read by their :func:`register_loader` loader as one contour.
    """
    _COMPOUND_LOADERS[_norm_ext(ext)] = fn


def register_compound_scheme(name: str, fn: CompoundLoader | str) -> None:
    """Make :func:`load_compound` read ``name:ARGUMENT`` with ``fn(argument, notes)``.

    The scheme must also be registered with :func:`register_scheme` (for
    :func:`load_shape` and :func:`spec_kind`).
    """
    key = name.strip().lower()
    if not _SCHEME_RE.match(key + ":"):
        raise ValueError(f"bad scheme name {name!r}")
    _COMPOUND_SCHEMES[key] = fn


def compound_extensions() -> tuple[str, ...]:
    """The file extensions :func:`load_compound` reads with every contour."""
    return tuple(sorted(_COMPOUND_LOADERS))


def loader_extensions() -> tuple[str, ...]:
    """The file extensions :func:`load_shape` can read, e.g. ``('.csv', '.json', …)``."""
    return tuple(sorted(_LOADERS))


def scheme_names() -> tuple[str, ...]:
    """The registered ``scheme:`` names."""
    return tuple(sorted(_SCHEMES))


def _resolve(fn: Any) -> Callable[..., Any]:
    if callable(fn):
        return fn
    module, _, attr = str(fn).partition(":")
    try:
        return getattr(importlib.import_module(module), attr)
    except (ImportError, AttributeError) as exc:
        raise InputError(f"the reader {fn} is not available ({exc})") from None


def _ending(name: str, table: dict[str, Any]) -> str:
    """The longest registered ending of ``name`` (case-insensitive), else its suffix."""
    low = Path(name).name.lower()
    hits = [e for e in table if low.endswith(e)]
    return max(hits, key=len) if hits else Path(low).suffix


def _call_loader(fn: Callable[..., Any], path: Path, fragment: str | None, n: int | None):
    try:
        params = inspect.signature(fn).parameters.values()
    except (TypeError, ValueError):
        return fn(path, fragment)
    positional = [p for p in params if p.kind in (p.POSITIONAL_ONLY, p.POSITIONAL_OR_KEYWORD)]
    if len(positional) >= 3 or any(p.kind == p.VAR_POSITIONAL for p in params):
        return fn(path, fragment, n)
    return fn(path, fragment)


def _split_file(spec: str) -> tuple[str, str | None]:
    if os.path.exists(spec) or "#" not in spec:
        return spec, None
    path, _, fragment = spec.rpartition("#")
    return path, fragment


def _preset_name(spec: str) -> str:
    return spec.strip().lower().partition("@")[0].split(":")[0]


def spec_kind(spec: str) -> str:
    """How :func:`load_shape` reads ``spec``: ``"scheme"``, ``"file"`` or ``"preset"``.

    A name that is neither a registered scheme, an existing file, a file with a known
    extension nor a path-looking name is taken as a preset (and may then be refused).
    """
    text = spec.strip()
    m = _SCHEME_RE.match(text)
    if m and m.group(1).lower() in _SCHEMES and not os.path.exists(text):
        return "scheme"
    path, _ = _split_file(text)
    if os.path.exists(path):
        return "file"
    if _ending(path, _LOADERS) in _LOADERS:
        return "file"
    if _preset_name(text) in PRESETS:
        return "preset"
    if os.sep in path or "/" in path or _EXT_RE.search(path):
        return "file"
    return "preset"


def _check_n(n: int | None) -> int | None:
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
        _check_n(n)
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
    text = spec.strip()
    if not text:
        raise InputError("empty shape name")
    kind = spec_kind(text)
    if kind == "scheme":
        name, _, arg = text.partition(":")
        raw = _resolve(_SCHEMES[name.lower()])(arg, n)
        where = text
    elif kind == "file":
        path, fragment = _split_file(text)
        ext = _ending(path, _LOADERS)
        if ext not in _LOADERS:
            known = ", ".join(loader_extensions())
            if not os.path.exists(path):
                raise InputError(f"{path}: no such file (and {ext or 'no extension'} files "
                                 f"cannot be read; readable: {known})")
            raise InputError(f"{path}: cannot read {ext or 'extension-less'} files "
                             f"(readable: {known})")
        raw = _call_loader(_resolve(_LOADERS[ext]), Path(path), fragment, n)
        where = path
    else:
        check_preset_spec(text)
        try:
            raw = preset(text, n)
        except CurveError as exc:
            msg = str(exc)
            if msg.startswith("unknown shape"):
                known = ", ".join(loader_extensions())
                raise InputError(
                    f"unknown shape {text!r}: not a preset ({', '.join(PRESETS)}) "
                    f"nor a readable file ({known})"
                ) from None
            raise InputError(f"{text}: {msg}") from None
        where = text
    try:
        z = clean(raw)
        if n is not None and z.size != n:
            z = to_common_n(z, n, method)
    except CurveError as exc:
        raise InputError(f"{where}: {exc}") from None
    return z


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
    import logging

    from fdstudio.core import Shape
    from fdstudio.core.compound import MIN_CONTOUR_POINTS

    total = _check_n(total_points)
    text = spec.strip()
    if not text:
        raise InputError("empty shape name")
    kind = spec_kind(text)
    found: list[str] = []
    got: Contours | None = None
    where = text
    if kind == "scheme":
        name, _, arg = text.partition(":")
        fn = _COMPOUND_SCHEMES.get(name.lower())
        if fn is not None:
            got = _resolve(fn)(arg, found)
    elif kind == "file":
        path, fragment = _split_file(text)
        ext = _ending(path, _COMPOUND_LOADERS)
        if ext in _COMPOUND_LOADERS:
            got = _resolve(_COMPOUND_LOADERS[ext])(Path(path), fragment, found)
            where = path
    if got is None:
        z = load_shape(text, total, method)
        return Shape.single(z)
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


register_loader(".csv", read_csv_points)
register_loader(".txt", read_csv_points)
register_loader(".npy", read_npy_points)
register_loader(".json", read_json_points)
register_loader(".npz", read_npz_points)

for _ext in (".csv", ".txt", ".json", ".npz"):
    register_compound_loader(_ext, read_compound_points)
