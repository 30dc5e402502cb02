"""Closed polygons: validation, resampling, orientation, correspondence
(docs/math.md §1, §10-11)."""

from __future__ import annotations

import heapq
from collections.abc import Sequence
from typing import NamedTuple

import numpy as np
import scipy.fft as sfft

from . import valid
from .valid import MAX_COORDINATE, MAX_POINTS, MAX_SAMPLES, CurveError

__all__ = [
    "MAX_POINTS",
    "MAX_COORDINATE",
    "MAX_SAMPLES",
    "CurveError",
    "as_complex",
    "clean",
    "signed_area",
    "orientation",
    "perimeter",
    "reverse",
    "resample",
    "insert_pseudo_vertices",
    "to_common_n",
    "Alignment",
    "align",
    "align_candidates",
    "apply_alignment",
    "match_pair",
]

def as_complex(points) -> np.ndarray:
    """Complex vertices from a complex (N,) array or a real (N, 2) array / list of pairs,
    refused unless every coordinate is finite and within ``MAX_COORDINATE``."""
    return valid.coordinates("points", _as_complex(points))


def _as_complex(points) -> np.ndarray:
    try:
        return _complex_of(points)
    except (TypeError, ValueError) as exc:
        if isinstance(exc, CurveError):
            raise
        raise CurveError(f"points are not numeric: {exc}") from None


def _complex_of(points) -> np.ndarray:
    a = np.asarray(points)
    if a.dtype == object:
        raise CurveError("points must be numbers")
    if np.iscomplexobj(a):
        if a.ndim != 1:
            raise CurveError(f"complex points must be one-dimensional, got shape {a.shape}")
        return a.astype(complex)
    if a.ndim == 2 and a.shape[1] == 2:
        a = a.astype(float)
        with np.errstate(invalid="ignore"):  # 1j·inf is NaN + inf·j: refused by the caller
            return a[:, 0] + 1j * a[:, 1]
    if a.ndim == 1 and a.size == 0:
        return a.astype(complex)
    raise CurveError(f"points must be complex (N,) or real (N, 2), got shape {a.shape}")


def clean(points, max_points: int = MAX_POINTS) -> np.ndarray:
    """Validate a closed polygon and drop what would break it.

    An explicit closing vertex equal to the first and consecutive duplicate vertices
    are removed (peer libraries produce NaN on them); non-finite values, fewer than
    3 distinct vertices and more than ``max_points`` vertices are refused.

    Returns
    -------
    z : complex array (N,), N >= 3.

    Raises
    ------
    CurveError with a message for the user.
    """
    max_points = valid.count("max_points", max_points, 1, error=CurveError)
    z = _as_complex(points)
    if z.size > max_points:
        raise CurveError(f"too many vertices: {z.size:,} (the limit is {max_points:,})")
    if not np.all(np.isfinite(z)):
        bad = int(np.count_nonzero(~np.isfinite(z)))
        raise CurveError(f"{bad} coordinate(s) are not finite (NaN or infinity)")
    big = float(max(np.abs(z.real).max(initial=0.0), np.abs(z.imag).max(initial=0.0)))
    if big > MAX_COORDINATE:
        raise CurveError(f"coordinates too large: {big:.3g} (the limit is {MAX_COORDINATE:.0e})")
    if z.size:
        # consecutive duplicates, keeping the first of each run so vertex 0 stays the
        # start; then a closing vertex equal to the first (at most one is left)
        keep = np.ones(z.size, dtype=bool)
        keep[1:] = z[1:] != z[:-1]
        z = z[keep]
        if z.size > 1 and z[-1] == z[0]:
            z = z[:-1]
    distinct = np.unique(z).size
    if distinct < 3:
        raise CurveError(f"a closed curve needs at least 3 distinct vertices, got {distinct}")
    return z


def signed_area(z: np.ndarray) -> float | np.ndarray:
    """Signed area (shoelace), positive for counter-clockwise. Works on (..., N)."""
    return _signed_area(valid.coordinates("z", z))


def _signed_area(z: np.ndarray) -> float | np.ndarray:
    zn = np.roll(z, -1, axis=-1)
    return 0.5 * np.imag(np.conj(z) * zn).sum(axis=-1)


def orientation(z: np.ndarray) -> int:
    """+1 counter-clockwise, −1 clockwise, 0 degenerate (zero area)."""
    z = valid.coordinates("z", z)
    if z.ndim != 1:
        raise CurveError(f"z must be one curve, complex (N,), got shape {z.shape}")
    if z.size == 0:
        return 0
    return _orientation(z, float(_signed_area(z)))


#: Below this extent (about 3.5e-136) a curve's squares near float64's underflow
#: (docs/math.md §1): its orientation is decided on the curve centred and scaled by a
#: power of two to unit size (exact), the same sign without losing the area to rounding.
_TINY_EXTENT = 2.0**-450


def _orientation(z: np.ndarray, a: float) -> int:
    extent = float(np.abs(z - np.mean(z)).max(initial=0.0))
    if 0 < extent < _TINY_EXTENT:
        return _tiny_orientation(z, extent)
    if abs(a) <= 1e-12 * max(extent**2, 1e-300):
        return 0
    return 1 if a > 0 else -1


def _tiny_orientation(z: np.ndarray, extent: float) -> int:
    """:func:`orientation` of a curve of extent below :data:`_TINY_EXTENT`, in its own
    units: centred, times 2**k so that its extent is in [0.5, 1)."""
    c = z - z.mean()
    k = -int(np.frexp(extent)[1])
    u = np.ldexp(c.real, k) + 1j * np.ldexp(c.imag, k)  # both parts scaled exactly
    a = float(0.5 * np.imag(np.conj(u) * np.roll(u, -1)).sum())
    if abs(a) <= 1e-12:
        return 0
    return 1 if a > 0 else -1


def perimeter(z: np.ndarray) -> float | np.ndarray:
    """Length of the closed polygon. Works on (..., N)."""
    z = valid.coordinates("z", z)
    return np.abs(np.roll(z, -1, axis=-1) - z).sum(axis=-1)


def reverse(z: np.ndarray) -> np.ndarray:
    """The same polygon run the other way, keeping vertex 0 as the start."""
    return _reverse(valid.coordinates("z", z))


def _reverse(z: np.ndarray) -> np.ndarray:
    return np.roll(z[::-1], 1)


def _curve(z, n) -> tuple[np.ndarray, int]:
    """A curve to bring to N vertices, and N, checked (docs/math.md §1)."""
    z = valid.coordinates("z", z)
    n = _count_n(n)
    valid.extent("z", z)
    return z, n


def resample(z: np.ndarray, n: int) -> np.ndarray:
    """``n`` vertices equally spaced by arc length along the closed polygon, from vertex 0."""
    return _resample(*_curve(z, n))


def _resample(z: np.ndarray, n: int) -> np.ndarray:
    closed = np.append(z, z[0])
    seg = np.abs(np.diff(closed))
    cum = np.concatenate(([0.0], np.cumsum(seg)))
    total = cum[-1]
    if total <= 0:
        raise CurveError("the curve has zero length")
    t = np.arange(n) * (total / n)
    xr = np.interp(t, cum, closed.real)
    yi = np.interp(t, cum, closed.imag)
    return xr + 1j * yi


def insert_pseudo_vertices(z: np.ndarray, n: int) -> np.ndarray:
    """Bring the polygon to ``n`` vertices by splitting its longest edges (paper §3).

    Every original vertex is kept, in place and in order; each edge is cut into equal
    parts, the longest pieces first.
    """
    return _insert_pseudo_vertices(*_curve(z, n))


def _insert_pseudo_vertices(z: np.ndarray, n: int) -> np.ndarray:
    m = z.size
    if n < m:
        raise CurveError(f"cannot insert pseudo-vertices to go from {m} down to {n} vertices")
    if n == m:
        return z.copy()
    edges = np.roll(z, -1) - z
    length = np.abs(edges)
    parts = np.ones(m, dtype=np.int64)
    heap = [(-float(length[e]), e) for e in range(m)]
    heapq.heapify(heap)
    for _ in range(n - m):
        _, e = heapq.heappop(heap)
        parts[e] += 1
        heapq.heappush(heap, (-float(length[e]) / parts[e], e))
    out = np.empty(n, dtype=complex)
    starts = np.concatenate(([0], np.cumsum(parts)[:-1]))
    edge_of = np.repeat(np.arange(m), parts)
    frac = (np.arange(n) - starts[edge_of]) / parts[edge_of]
    out[:] = z[edge_of] + frac * edges[edge_of]
    return out


def to_common_n(z: np.ndarray, n: int, method: str = "arclength") -> np.ndarray:
    """Bring a curve to ``n`` vertices by ``method``: ``"arclength"`` or ``"pseudo"`` (§10).

    ``"pseudo"`` can only add vertices; asked to reduce, it resamples by arc length.
    """
    z, n = _curve(z, n)
    return _to_common_n(z, n, method)


def _to_common_n(z: np.ndarray, n: int, method: str) -> np.ndarray:
    if z.size == n:
        return z.copy()
    if method == "arclength":
        return _resample(z, n)
    if method == "pseudo":
        return _insert_pseudo_vertices(z, n) if n > z.size else _resample(z, n)
    raise CurveError(f"unknown resampling method {valid.shown(method)} (use 'arclength' or "
                     "'pseudo')")


class Alignment(NamedTuple):
    """The correspondence that best maps a curve onto a reference (docs/math.md §11).

    ``aligned[i] = z'[(i + shift) % N]`` where ``z'`` is ``z`` reversed when
    ``reversed`` is true; ``cost`` is ``Σ |z_ref − aligned|²`` with both centred.
    """

    shift: int
    reversed: bool
    cost: float


def _best_shift(a: np.ndarray, b: np.ndarray) -> tuple[int, float]:
    # Σ_i |a_i − b_{i+s}|² = |a|² + |b|² − 2 Re r(s),  r(s) = Σ_i conj(a_i) b_{i+s}
    r = sfft.ifft(np.conj(sfft.fft(a)) * sfft.fft(b))
    s = int(np.argmax(r.real))
    cost = float(np.vdot(a, a).real + np.vdot(b, b).real - 2 * r.real[s])
    return s, max(cost, 0.0)


def align(z_ref: np.ndarray, z: np.ndarray, allow_reverse: bool = False) -> Alignment:
    """Best cyclic start shift (and optionally direction) of ``z`` against ``z_ref``.

    Every shift at once by FFT cross-correlation, O(N log N) (docs/math.md §11). Both curves
    are centred first, so position does not bias the match.

    Parameters
    ----------
    z_ref, z : complex arrays of the same length N.
    allow_reverse : also try ``z`` run the other way and keep the better.
    """
    a = valid.coordinates("z_ref", z_ref)
    b = valid.coordinates("z", z)
    if a.shape != b.shape or a.ndim != 1:
        raise CurveError(f"align needs two curves of the same N, got {a.shape} and {b.shape}")
    return _align(a, b, allow_reverse)


def _align(a: np.ndarray, b: np.ndarray, allow_reverse: bool = False) -> Alignment:
    k = valid.tiny_exponent(a, b)
    if k:  # docs/math.md §1: the correlation's products would underflow; in its units
        best = _align(valid.scaled(a, k), valid.scaled(b, k), allow_reverse)
        return best._replace(cost=float(np.ldexp(best.cost, -2 * k)))
    a = a - a.mean()
    b = b - b.mean()
    s, cost = _best_shift(a, b)
    best = Alignment(s, False, cost)
    if allow_reverse:
        s2, cost2 = _best_shift(a, _reverse(b))
        if cost2 < cost:
            best = Alignment(s2, True, cost2)
    return best


def align_candidates(
    z_ref: np.ndarray, z: np.ndarray, count: int = 3, reversed_: bool = False
) -> list[Alignment]:
    """The ``count`` best start shifts of ``z`` against ``z_ref``: peaks of the correlation.

    The cost ``Σ_i |z_ref[i] − z[i + s]|²`` (both centred) of every shift s comes from one
    FFT cross-correlation (docs/math.md §11); its cyclic local minima (ties: the first shift)
    are returned cheapest first, so ``align_candidates(a, b, 1)[0]`` is :func:`align`'s
    shift (up to exact ties). With ``reversed_`` the shifts are those of ``z`` run the
    other way (``Alignment.reversed`` true).
    """
    a = valid.coordinates("z_ref", z_ref)
    b = valid.coordinates("z", z)
    count = valid.count("count", count, 0, error=CurveError)
    if a.shape != b.shape or a.ndim != 1:
        raise CurveError(f"align needs two curves of the same N, got {a.shape} and {b.shape}")
    k = valid.tiny_exponent(a, b)
    if k:  # docs/math.md §1: the correlation's products would underflow; in its units
        found = align_candidates(valid.scaled(a, k), valid.scaled(b, k), count, reversed_)
        return [al._replace(cost=float(np.ldexp(al.cost, -2 * k))) for al in found]
    a = a - a.mean()
    b = b - b.mean()
    if reversed_:
        b = _reverse(b)
    r = sfft.ifft(np.conj(sfft.fft(a)) * sfft.fft(b)).real
    cost = np.maximum(np.vdot(a, a).real + np.vdot(b, b).real - 2 * r, 0.0)
    # a peak is at least its left neighbour and above its right one (plateaus count once)
    peak = (r >= np.roll(r, 1)) & (r > np.roll(r, -1)) if r.size > 1 else np.ones(1, bool)
    idx = np.flatnonzero(peak)
    if idx.size == 0:  # a flat correlation (e.g. a point): every shift is the same
        idx = np.array([0])
    idx = idx[np.argsort(-r[idx], kind="stable")][:count]
    return [Alignment(int(i), bool(reversed_), float(cost[i])) for i in idx]


def apply_alignment(z: np.ndarray, alignment: Alignment) -> np.ndarray:
    """The curve ``z`` re-indexed as ``alignment`` says."""
    z = valid.coordinates("z", z)
    valid.count("alignment.shift", alignment.shift, error=CurveError)
    return _apply_alignment(z, alignment)


def _apply_alignment(z: np.ndarray, alignment: Alignment) -> np.ndarray:
    if alignment.reversed:
        z = _reverse(z)
    return np.roll(z, -int(alignment.shift))


def match_pair(
    z0: np.ndarray,
    zq: np.ndarray,
    n: int | None = None,
    method: str = "arclength",
    align_start: bool = True,
    match_orientation: bool = True,
) -> tuple[np.ndarray, np.ndarray]:
    """Prepare two shapes for interpolation: one N, one direction, matched start vertices.

    Parameters
    ----------
    z0, zq : the start and end shapes (cleaned).
    n : the common N; by default the larger vertex count (§10).
    method : ``"arclength"`` or ``"pseudo"`` (§10).
    align_start : shift the end shape's start vertex to best match the start shape (§11).
    match_orientation : reverse the end shape when it runs the other way (§11).
    """
    z0 = valid.coordinates("z0", z0)
    zq = valid.coordinates("zq", zq)
    for name, z in (("z0", z0), ("zq", zq)):
        if z.ndim != 1:
            raise CurveError(f"{name} must be one curve, complex (N,), got shape {z.shape}")
        valid.extent(name, z)
    n = _count_n(n) if n is not None else _count_n(max(z0.size, zq.size))
    k = valid.tiny_exponent(z0, zq)
    if k:  # docs/math.md §1: a tiny pair's squares would underflow; work in its units
        a, b = match_pair(valid.scaled(z0, k), valid.scaled(zq, k), n, method, align_start,
                          match_orientation)
        return valid.scaled(a, -k), valid.scaled(b, -k)
    if method not in ("arclength", "pseudo"):
        raise CurveError(f"unknown resampling method {valid.shown(method)} (use 'arclength' or "
                         "'pseudo')")
    a = _to_common_n(z0, n, method)
    b = _to_common_n(zq, n, method)
    if match_orientation:
        oa = _orientation(a, float(_signed_area(a)))
        ob = _orientation(b, float(_signed_area(b)))
        if oa and ob and oa != ob:
            b = _reverse(b)
    if align_start:
        b = _apply_alignment(b, _align(a, b))
    return a, b


def _count_n(n) -> int:
    """A vertex count N: a whole number from 3 to :data:`MAX_POINTS`."""
    n = valid.count("N", n, error=CurveError)
    if n < 3:
        raise CurveError(f"N must be at least 3, got {n}")
    if n > MAX_POINTS:
        raise CurveError(f"N = {n:,} is above the limit of {MAX_POINTS:,}")
    return n


def _rolled(z: np.ndarray, s: int) -> np.ndarray:
    """``np.roll(z, -s)`` of a 1-D array for ``0 <= s < z.size``: the same values in a new
    array, without ``np.roll``'s general machinery."""
    return np.concatenate((z[s:], z[:s]))


def _centred_orientation(z: np.ndarray) -> tuple[int, np.ndarray]:
    """:func:`orientation` of a non-empty 1-D complex array and ``z - z.mean()``: the same
    arithmetic on the same values (``signed_area``'s ``np.roll(z, -1)`` is
    :func:`_rolled`; ``np.mean(z)`` is ``z.mean()``; of absolute values, none below
    +0.0, ``max(initial=0.0)`` is ``max()``)."""
    centred = z - z.mean()
    a = float(0.5 * np.imag(np.conj(z) * _rolled(z, 1)).sum(axis=-1))
    extent = float(np.abs(centred).max())
    if 0 < extent < _TINY_EXTENT:
        return _tiny_orientation(z, extent), centred
    if abs(a) <= 1e-12 * max(extent**2, 1e-300):
        return 0, centred
    return (1 if a > 0 else -1), centred


def matched_end(
    z0: np.ndarray,
    zq: np.ndarray,
    n: int,
    method: str = "arclength",
    align_start: bool = True,
    match_orientation: bool = True,
) -> np.ndarray:
    """``match_pair(z0, zq, n, method, align_start, match_orientation)[1]``, bit for bit.

    A key chain aligns every contour of a key to its partner in the key before
    (docs/math.md §15): thousands of small curves, where :func:`match_pair`'s cost is
    its calls rather than its arithmetic. This runs the same operations on the same
    values — :func:`to_common_n`, :func:`orientation`, :func:`align`'s centring and FFT
    cross-correlation, :func:`apply_alignment` — but computes each curve's mean and
    centred copy once (orientation and alignment both take them), skips what only the
    other results need (the start curve's copy, the alignment's cost) and ``np.roll``'s
    overhead.
    """
    z0 = np.asarray(z0, dtype=complex)
    zq = np.asarray(zq, dtype=complex)
    n = int(n)
    k = valid.tiny_exponent(z0, zq)
    if k:  # as match_pair does: a tiny pair in its own units, exactly
        b = matched_end(valid.scaled(z0, k), valid.scaled(zq, k), n, method, align_start,
                        match_orientation)
        return valid.scaled(b, -k)
    same = z0.size == n and z0.ndim == 1 and z0.flags.c_contiguous
    a = z0 if same else _to_common_n(z0, n, method)  # only read: no copy needed
    b = _to_common_n(zq, n, method)
    if a.ndim != 1 or b.ndim != 1 or a.size != b.size or not a.size:
        return match_pair(z0, zq, n, method, align_start, match_orientation)[1]
    ac = bc = None
    if match_orientation:
        (oa, ac), (ob, bc) = _centred_orientation(a), _centred_orientation(b)
        if oa and ob and oa != ob:
            b, bc = _reverse(b), None
    if align_start:
        if ac is None:
            ac = a - a.mean()
        if bc is None:
            bc = b - b.mean()
        r = sfft.ifft(np.conj(sfft.fft(ac)) * sfft.fft(bc))
        b = _rolled(b, int(np.argmax(r.real)))
    return b


def _centred_orientations(z: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """:func:`_centred_orientation` of each row of a 2-D complex array: the same arithmetic
    row by row (numpy's row reductions along a contiguous last axis sum as its 1-D ones)."""
    centred = z - z.mean(axis=1, keepdims=True)
    a = 0.5 * np.imag(np.conj(z) * np.concatenate((z[:, 1:], z[:, :1]), axis=1)).sum(axis=-1)
    extent = np.abs(centred).max(axis=1)
    sign = np.where(a > 0, 1, -1)
    out = np.where(np.abs(a) <= 1e-12 * np.maximum(extent**2, 1e-300), 0, sign)
    for row in np.flatnonzero((extent > 0) & (extent < _TINY_EXTENT)).tolist():
        out[row] = _tiny_orientation(z[row], float(extent[row]))  # as _centred_orientation
    return out, centred


def matched_ends(
    refs: Sequence[np.ndarray],
    zs: Sequence[np.ndarray],
    ns: Sequence[int],
    method: str = "arclength",
    align_start: bool = True,
    match_orientation: bool = True,
) -> list[np.ndarray]:
    """``[matched_end(r, z, n, …) for r, z, n in zip(refs, zs, ns)]``, bit for bit.

    The curves of one N are aligned together: their orientations, centring and FFT
    cross-correlations computed on one 2-D array (a 500-contour key: 500 calls of a few
    small numpy operations each become a few operations). Each row goes through the same
    arithmetic as :func:`matched_end`'s 1-D arrays — the row means, sums and pocketfft's
    row transforms give the same bits (tests/core/test_curves_batch.py checks it); only
    the resampling (:func:`to_common_n`) stays curve by curve.
    """
    out: list[np.ndarray | None] = [None] * len(zs)
    groups: dict[int, list[tuple[int, np.ndarray, np.ndarray]]] = {}
    for i, (ref, z, n) in enumerate(zip(refs, zs, ns, strict=True)):
        ref, z, n = np.asarray(ref, dtype=complex), np.asarray(z, dtype=complex), int(n)
        if valid.tiny_exponent(ref, z):  # a tiny pair, in its own units as matched_end does
            out[i] = matched_end(ref, z, n, method, align_start, match_orientation)
            continue
        same = ref.size == n and ref.ndim == 1 and ref.flags.c_contiguous
        a = ref if same else to_common_n(ref, n, method)
        b = to_common_n(z, n, method)
        if a.ndim != 1 or b.ndim != 1 or a.size != b.size or not a.size:
            out[i] = matched_end(ref, z, n, method, align_start, match_orientation)
        else:
            groups.setdefault(n, []).append((i, a, b))
    for items in groups.values():
        a2 = np.stack([a for _, a, _ in items])
        b2 = np.stack([b for _, _, b in items])
        ac2 = bc2 = None
        if match_orientation:
            (oa, ac2), (ob, bc2) = _centred_orientations(a2), _centred_orientations(b2)
            flip = (oa != 0) & (ob != 0) & (oa != ob)
            if flip.any():  # reverse(b) keeping vertex 0, then centred anew (its mean
                rows = b2[flip]  # sums the values in the reversed order)
                b2[flip] = np.concatenate((rows[:, :1], rows[:, :0:-1]), axis=1)
                bc2[flip] = b2[flip] - b2[flip].mean(axis=1, keepdims=True)
        if align_start:
            if ac2 is None:
                ac2 = a2 - a2.mean(axis=1, keepdims=True)
            if bc2 is None:
                bc2 = b2 - b2.mean(axis=1, keepdims=True)
            r = sfft.ifft(np.conj(sfft.fft(ac2, axis=-1)) * sfft.fft(bc2, axis=-1), axis=-1)
            shifts = np.argmax(r.real, axis=1)
            for row, (i, _, _) in enumerate(items):
                out[i] = _rolled(b2[row], int(shifts[row]))
        else:
            for row, (i, _, _) in enumerate(items):
                out[i] = b2[row].copy()
    return out  # type: ignore[return-value]  # every slot filled above
