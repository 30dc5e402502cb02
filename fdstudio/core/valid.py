"""Valid input (docs/math.md §1): the limits of the engine and the checks every public
function of :mod:`fdstudio.core` makes first.

Each check raises a :class:`ValueError` (a :class:`CurveError` for curves) whose message
starts with the name of the argument it refuses, before any work is done: coordinates,
descriptors, pins and law parameters that are not finite; coordinates beyond
:data:`MAX_COORDINATE`; counts that are not whole numbers (a bool is not a count; numpy
integers are); a contour of zero extent where a contour is to be prepared (the engine's
own degenerate partner, a point repeated, is accepted where frames are made from it); a
sequence of more samples than :data:`MAX_SAMPLES`. This module imports numpy only, so
every other module of the engine can use it.
"""

from __future__ import annotations

import operator
from collections.abc import Iterable, Mapping
from typing import Any

import numpy as np

__all__ = [
    "MAX_POINTS",
    "MAX_COORDINATE",
    "MAX_SAMPLES",
    "MAX_DESCRIPTOR",
    "MAX_FRAME_COORDINATE",
    "CurveError",
    "coordinates",
    "frame_coordinates",
    "spectrum",
    "extent",
    "count",
    "number",
    "frame_budget",
    "weights",
    "pin_points",
    "key_frames",
    "TINY",
    "tiny_exponent",
    "exponent_of",
    "coordinates_top",
    "scaled",
    "instance",
    "index_pairs",
    "offsets",
    "layout",
]

#: The largest vertex count FD Studio accepts (2**18). Spectra, previews and exports are
#: interactive up to 65 536; beyond the cap a file is refused with a clear message
#: rather than freezing the window.
MAX_POINTS = 262_144

#: The largest coordinate magnitude accepted (|x| and |y|). Squared distances and areas of
#: larger values overflow float64 (~1.8e308) on the way; 1e15 leaves every sum exact enough.
MAX_COORDINATE = 1e15

#: Most samples (frames × vertices, Q + 1 times N) any sequence may hold: 2**24, i.e.
#: 256 MiB for each complex array of frames or descriptors (issue 24: 2**26 peaked at
#: 4.3 GB; fdstudio.io.limits says what it costs now). The one definition: the CLI,
#: the project reader and the window (``fdstudio.io.limits.MAX_SAMPLES``) import it, so
#: the engine refuses exactly what they refuse.
MAX_SAMPLES = 2**24

#: The largest |Re c(k)| or |Im c(k)| of a descriptor accepted. A shape within
#: MAX_COORDINATE has |c(k)| <= √2·MAX_COORDINATE (c(k) is a mean of its vertices times
#: unit phasors), and every spectrum the engine makes from two such shapes (linear, HFS on
#: its semicircle, polar, casting, the soft cut-offs) has |c_q(k)| <= |c_0(k)| + |c_Q(k)|,
#: below 2√2 of it: every one of them passes.
MAX_DESCRIPTOR = 4 * MAX_COORDINATE

#: The largest coordinate magnitude of frames given to the quality measures. A frame the
#: engine makes from shapes within MAX_COORDINATE is a sum of its N components, each at
#: most |c_0(k)| + |c_Q(k)| (above), so |z| <= √N·2√2·MAX_COORDINATE < 1449·MAX_COORDINATE
#: for N <= MAX_POINTS (Cauchy-Schwarz and Parseval): every frame of the engine passes, and
#: the squares the measures sum stay far from overflow (below 1e45 over MAX_SAMPLES).
MAX_FRAME_COORDINATE = 2**11 * MAX_COORDINATE


#: Below this magnitude (2**-400, about 3.9e-121) the squares of a shape's coordinates, and
#: of the rounding noise of its spectrum (1e-32 of them), come near float64's underflow
#: (2**-1022): the engine then works on the shape scaled by a power of two to unit size —
#: exactly, so the result, scaled back, is the same up to that exact factor
#: (docs/math.md §1, "in box units"). Above it every square is a normal number, and the
#: arithmetic is left as it is, bit for bit.
TINY = 2.0**-400


class CurveError(ValueError):
    """A curve that cannot be used; the message is meant for the user."""


#: Arrays up to this many values are measured by one ``abs`` and one ``max`` (the fewest
#: numpy calls); larger ones by ``max`` and ``min``, with no temporary of their size.
_SMALL = 1 << 15


def _top(a: np.ndarray) -> float:
    """A bound of the largest |x| or |y| of ``a`` (complex or real), NaN if any value is
    NaN: for a small complex array its largest modulus (one ``abs``, one ``max``; at most
    √2 above), else exactly, by reductions without a temporary of its size."""
    if a.size == 0:
        return 0.0
    if a.size <= _SMALL:
        return float(np.abs(a).max())
    parts = (a.real, a.imag) if a.dtype.kind == "c" else (a,)
    top = 0.0
    for p in parts:
        hi, lo = float(p.max()), -float(p.min())  # with a NaN both are NaN
        t = hi if hi >= lo else lo
        if t != t:
            return t
        top = max(top, t)
    return top


def _exact_top(a: np.ndarray) -> float:
    """The largest |x| or |y| of a finite ``a`` exactly (for a message, or a modulus that
    passed a limit its parts may not)."""
    if a.size == 0:
        return 0.0
    if a.dtype.kind == "c":
        return float(max(np.abs(a.real).max(), np.abs(a.imag).max()))
    return float(np.abs(a).max())


def _within(a: np.ndarray, limit: float) -> bool:
    """Whether every |x| and |y| of ``a`` is at most ``limit`` (False for any NaN)."""
    return _top(a) <= limit


def _array(name: str, value, what: str, error: type[ValueError] = ValueError,
           dtype: type = complex) -> np.ndarray:
    """``value`` as an array of at least one dimension, refused (naming ``name``) when it
    is not numbers (a complex value where reals are meant: its imaginary part would be
    dropped)."""
    try:
        if dtype is float and np.iscomplexobj(value):
            raise TypeError
        a: np.ndarray = np.asarray(value, dtype=dtype)
    except (TypeError, ValueError, OverflowError):
        raise error(f"{name}: the {what} must be {'real ' if dtype is float else ''}"
                    "numbers") from None
    if a.ndim == 0:
        raise error(f"{name}: the {what} must be an array, got one number")
    return a


def coordinates_top(name: str, z) -> tuple[np.ndarray, float]:
    """:func:`coordinates`, and the largest |x| or |y| it measured (for
    :func:`exponent_of`, without a second pass)."""
    a = _array(name, z, "vertices", CurveError)
    return a, _bounded(name, a, MAX_COORDINATE, "coordinate", CurveError)


def _bounded(name: str, a: np.ndarray, limit: float, what: str,
             error: type[ValueError] = ValueError) -> float:
    """The largest |x| or |y| of ``a``; refused (naming ``name``) unless finite and at
    most ``limit``."""
    top = _top(a)
    if top <= limit:  # False for NaN: one comparison decides the common case
        return top
    finite = np.isfinite(a)
    if not finite.all():
        bad = int(np.count_nonzero(~finite))
        raise error(f"{name}: {bad:,} {what}(s) are not finite (NaN or infinity)")
    top = _exact_top(a)
    if top <= limit:  # a modulus above the limit, its parts within it
        return top
    raise error(f"{name}: {what}s too large: {top:.3g} (the limit is {limit:.0e})")


def coordinates(name: str, z, error: type[ValueError] = CurveError) -> np.ndarray:
    """``z`` as a complex array, refused (naming ``name``) unless every coordinate is
    finite and within ±:data:`MAX_COORDINATE`."""
    a = _array(name, z, "vertices", error)
    _bounded(name, a, MAX_COORDINATE, "coordinate", error)
    return a


def frame_coordinates(name: str, frames) -> np.ndarray:
    """Frames to measure as a complex array: finite, within ±:data:`MAX_FRAME_COORDINATE`
    (every frame the engine makes from shapes within its limits)."""
    a = _array(name, frames, "frames")
    _bounded(name, a, MAX_FRAME_COORDINATE, "coordinate")
    return a


def spectrum(name: str, c) -> np.ndarray:
    """Descriptors as a complex array: finite, |Re|, |Im| within :data:`MAX_DESCRIPTOR`."""
    a = _array(name, c, "descriptors")
    _bounded(name, a, MAX_DESCRIPTOR, "descriptor")
    return a


def tiny_exponent(*arrays: np.ndarray) -> int:
    """0 when the arrays' largest |x|, |y| is at least :data:`TINY` (or every value is 0);
    else the power of two k for which ``scaled(a, k)`` has its largest in [0.5, 1)."""
    return exponent_of(max((_top(a) for a in arrays), default=0.0))


def exponent_of(top: float) -> int:
    """:func:`tiny_exponent` of arrays whose largest |x| or |y| is ``top``."""
    if top == 0.0 or top >= TINY:
        return 0
    return -int(np.frexp(top)[1])


def scaled(a: np.ndarray, k: int) -> np.ndarray:
    """``a · 2**k`` computed exactly (``np.ldexp`` on each part; complex or real)."""
    if k == 0:
        return a
    if np.iscomplexobj(a):
        out = np.empty_like(a)
        out.real = np.ldexp(a.real, k)
        out.imag = np.ldexp(a.imag, k)
        return out
    return np.ldexp(a, k)


def extent(name: str, z: np.ndarray) -> None:
    """Refuse a contour of zero extent (every vertex the same point, or no vertex)."""
    if z.size == 0 or bool(np.all(z == z.flat[0])):
        raise CurveError(f"{name} has zero extent (all its vertices are the same point)")


def count(name: str, value, lo: int | None = None, hi: int | None = None,
          error: type[ValueError] = ValueError) -> int:
    """``value`` as an int: a whole number (int or numpy integer, never a bool, never a
    float such as 1.5 or 2.0), within ``lo … hi`` when given."""
    if isinstance(value, bool | np.bool_):
        raise error(f"{name} must be a whole number, not {bool(value)}")
    try:
        v = operator.index(value)
    except TypeError:
        raise error(f"{name} must be a whole number, got {shown(value)}") from None
    if lo is not None and v < lo:
        raise error(f"{name} must be at least {lo:,}, got {v:,}")
    if hi is not None and v > hi:
        raise error(f"{name} must be at most {hi:,}, got {v:,}")
    return int(v)


def number(name: str, value, lo: float | None = None, hi: float | None = None,
           error: type[ValueError] = ValueError) -> float:
    """``value`` as a finite float (never a bool, never complex), within ``lo … hi``
    when given."""
    if isinstance(value, bool | np.bool_):
        raise error(f"{name} must be a number, not {bool(value)}")
    try:
        v = float(value)
    except (TypeError, ValueError, OverflowError):
        raise error(f"{name} must be a number, got {shown(value)}") from None
    if not np.isfinite(v):
        raise error(f"{name} must be finite, got {v}")
    if lo is not None and v < lo:
        raise error(f"{name} must be at least {lo:g}, got {v:g}")
    if hi is not None and v > hi:
        raise error(f"{name} must be at most {hi:g}, got {v:g}")
    return v


def frame_budget(name: str, frames: int, n: int) -> None:
    """Refuse Q = ``frames`` steps of ``n`` vertices beyond :data:`MAX_SAMPLES` samples,
    from the numbers alone (before anything is allocated)."""
    samples = (int(frames) + 1) * max(int(n), 1)
    if samples > MAX_SAMPLES:
        fits = max(MAX_SAMPLES // max(int(n), 1) - 1, 0)
        raise ValueError(f"{name}: Q = {frames:,} frames of N = {n:,} vertices is "
                         f"{samples:,} samples, above the budget of {MAX_SAMPLES:,} "
                         f"(frames × vertices); at N = {n:,} at most Q = {fits:,} fits")


def weights(name: str, w) -> np.ndarray:
    """Finite weights >= 0 as floats, scaled by a power of two (exactly) so that the
    largest is in [0.5, 1): their sum cannot overflow, and every ratio between them is
    what it was, bit for bit."""
    a = _array(name, w, "weights", dtype=float)
    if a.ndim > 1:
        raise ValueError(f"{name} must be one number per contour pair, got shape {a.shape}")
    if not np.all(np.isfinite(a)):
        raise ValueError(f"{name} must be finite (no NaN or infinity)")
    if np.any(a < 0):
        raise ValueError(f"{name} must be >= 0")
    top = float(a.max(initial=0.0))
    if top > 0:
        a = np.ldexp(a, -np.frexp(top)[1])
    return a


def pin_points(name: str, pins) -> None:
    """Refuse pins ``((x0, y0), (x1, y1))`` whose coordinates are not finite or beyond
    :data:`MAX_COORDINATE`: a list of pins, or a mapping of pair index to such a list
    (what each pin is made of is its function's to check)."""
    if pins is None:
        return
    if not isinstance(pins, Mapping) and not isinstance(pins, Iterable):
        raise ValueError(f"{name} must be a list of pins ((x0, y0), (x1, y1)), got "
                         f"{shown(pins)}")
    groups = ([(f"{name}[{k!r}]", v) for k, v in pins.items()] if isinstance(pins, Mapping)
              else [(name, pins)])
    for where, group in groups:
        try:
            items = list(group)
        except TypeError:
            continue
        for j, pin in enumerate(items):
            try:
                a = np.asarray(pin)
            except (TypeError, ValueError):
                continue
            if a.dtype.kind in "iuf" and not _within(a, MAX_COORDINATE):
                problem = (f"within ±{MAX_COORDINATE:.0e}" if np.all(np.isfinite(a))
                           else "finite (no NaN or infinity)")
                raise ValueError(f"{where}[{j}]: a pin's coordinates must be {problem}")


def instance(name: str, value, kind: type, what: str):
    """``value`` if it is a ``kind``, else a ValueError naming ``name`` and ``what`` it
    must be."""
    if not isinstance(value, kind):
        raise ValueError(f"{name} must be {what}, got {type(value).__name__}")
    return value


def index_pairs(name: str, pairs, sizes: tuple[int, int] | None = None,
                required: bool = False) -> None:
    """Refuse contour pairs ``(i, j)`` whose indices are neither None nor whole numbers
    (a bool is not an index), or, with ``sizes``, outside ``0 … size − 1`` (None: no
    pairs, unless ``required``)."""
    if pairs is None and not required:
        return
    try:
        items = list(pairs)
    except TypeError:
        raise ValueError(f"{name} must be a list of contour pairs (i, j)") from None
    for k, pair in enumerate(items):
        try:
            ends = tuple(pair)
        except TypeError:
            raise ValueError(f"{name}[{k}]: a contour pair is (i, j), got {shown(pair)}"
                             ) from None
        if len(ends) != 2:
            raise ValueError(f"{name}[{k}]: a contour pair is (i, j), got {shown(pair)}")
        for side, idx in enumerate(ends):
            if idx is None:
                continue
            v = count(f"{name}[{k}][{side}]", idx)
            if sizes is not None and not 0 <= v < sizes[side]:
                raise ValueError(f"{name}[{k}][{side}]: contour {v} does not exist (the "
                                 f"{'start' if side == 0 else 'end'} shape has {sizes[side]})")


def offsets(name: str, value) -> np.ndarray:
    """A layout's offsets as a 1-D int64 array: whole numbers (1.5 and True are not)."""
    if not isinstance(value, np.ndarray):
        try:  # a list: each entry a whole number (numpy would make [0, True, 3] ints)
            items = list(value)
        except TypeError:
            raise ValueError(f"{name} must be whole numbers") from None
        return np.array([count(f"{name}[{i}]", v) for i, v in enumerate(items)],
                        dtype=np.int64)
    if value.size and value.dtype.kind not in "iu":
        raise ValueError(f"{name} must be whole numbers, got {value.dtype.name} values")
    return value.astype(np.int64).ravel()


def layout(name: str, value, n: int) -> np.ndarray:
    """Offsets ``[0, …, n]`` of C contours over ``n`` columns, each at least one vertex:
    :func:`offsets`, then refused unless they rise from 0 to ``n``."""
    o = offsets(name, value)
    if o.size and o[-1] != n:
        raise ValueError(f"{name} end at {o[-1]} but frames have {n} vertices")
    if o.size < 2 or o[0] != 0 or np.any(np.diff(o) < 1):
        raise ValueError(f"{name} must rise from 0 to N = {n}, each contour at least one "
                         f"vertex, got {o.tolist()[:8]}")
    return o


def key_frames(name: str, frames: Iterable) -> list[int]:
    """Key frames as ints, each a whole number (a key time of 12.5 is refused)."""
    try:
        items = list(frames)
    except TypeError:
        raise ValueError(f"{name} must be a list of whole numbers") from None
    return [count(f"{name}[{i}]", f) for i, f in enumerate(items)]


def choice(name: str, value: Any, allowed, note: str = "") -> str:
    """``value`` if it is one of the strings ``allowed``; otherwise ``ValueError``
    "unknown {name} {value}; choose one of …" (and ``note``) — one message for every
    named option (pacing, area, cutoff, holes, modes, laws …)."""
    if not isinstance(value, str) or value not in allowed:
        raise ValueError(f"unknown {name} {shown(value)}; choose one of "
                         f"{', '.join(allowed)}{note}")
    return value


def shown(value, limit: int = 40) -> str:
    """A value as a message quotes it: its repr on one line, cut to ``limit`` characters."""
    r = " ".join(repr(value).split())
    return r if len(r) <= limit else r[: limit - 1] + "…"
