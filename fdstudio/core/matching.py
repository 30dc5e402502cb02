"""Matching two compound shapes (docs/math.md §14, §16): which contour becomes which
(:func:`match_contours`), where a contour without a partner grows from
(:func:`matching_place`), the vertex budget (:func:`budget`), and the matched pair's
types (:class:`MatchedPair`, :class:`CompoundFrames`).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any, NamedTuple

import numpy as np
import scipy.fft as sfft
from scipy.optimize import linear_sum_assignment

from . import valid
from .pins import _at, _point, _snap
from .shape import _MATCH_SAMPLES, MIN_CONTOUR_POINTS, Shape, _area_centroid, _winding

#: Added to a forbidden pairing's cost so the assignment avoids it (a forbidden pair the
#: assignment still returns is dropped: both contours become unmatched).
_FORBIDDEN = 1e9

# -- matching ----------------------------------------------------------------------------


def _cost(a: Shape, b: Shape, ia: np.ndarray, ib: np.ndarray) -> np.ndarray:
    """docs/math.md §14 cost of pairing contours ``ia`` of A with ``ib`` of B."""
    ca, aa, fa = a._features()
    cb, ab, fb = b._features()
    ca, aa, fa = ca[ia], aa[ia], fa[ia]
    cb, ab, fb = cb[ib], ab[ib], fb[ib]
    centroid = np.abs(ca[:, None] - cb[None, :])
    with np.errstate(divide="ignore"):
        logratio = np.abs(np.log(np.maximum(aa, 1e-300))[:, None]
                          - np.log(np.maximum(ab, 1e-300))[None, :])
    # best cyclic shift of each pair at once: Σ|a − b_{·+s}|² = 2M − 2 Re r(s) for unit-RMS
    # contours, so the shape distance d (k ≠ 0) is 2 − 2 max_s Re r(s) / M (docs/math.md §3, §11)
    m = _MATCH_SAMPLES
    # (single precision: the cost needs a few digits, and the (A, B, M) array is the bulk
    # of matching's time)
    fa32, fb32 = np.conj(fa).astype(np.complex64), fb.astype(np.complex64)
    r = sfft.ifft(fa32[:, None, :] * fb32[None, :, :], axis=-1, overwrite_x=True)
    shape = np.maximum(2.0 - 2.0 * r.real.max(axis=-1) / m, 0.0)
    return centroid + logratio + shape


def _check_pairs(a: Shape, b: Shape, pairs) -> list[tuple[int | None, int | None]]:
    out: list[tuple[int | None, int | None]] = []
    used_a: set[int] = set()
    used_b: set[int] = set()
    for p in pairs:
        try:
            i, j = p
        except (TypeError, ValueError):
            raise ValueError(f"a contour pair is (i, j), got {p!r}") from None
        if i is None and j is None:
            raise ValueError("a contour pair needs at least one contour")
        for idx, n, used, side in ((i, len(a), used_a, "start"), (j, len(b), used_b, "end")):
            if idx is None:
                continue
            if not isinstance(idx, int | np.integer) or not 0 <= idx < n:
                raise ValueError(f"contour {idx!r} of the {side} shape does not exist "
                                 f"(it has {n})")
            if idx in used:
                raise ValueError(f"contour {idx} of the {side} shape is paired twice")
            used.add(int(idx))
        if i is not None and j is not None and a.holes[i] != b.holes[j]:
            raise ValueError(f"cannot pair contour {i} ({'hole' if a.holes[i] else 'outer'}) "
                             f"with contour {j} ({'hole' if b.holes[j] else 'outer'}): "
                             "holes pair with holes, outers with outers")
        out.append((None if i is None else int(i), None if j is None else int(j)))
    return out


def match_contours(
    a: Shape, b: Shape, pairs: Sequence[tuple[int | None, int | None]] | None = None
) -> list[tuple[int | None, int | None]]:
    """Pair the contours of A with those of B (docs/math.md §14).

    The cost of a pair adds the distance of the two centroids (each shape mapped to the
    unit box: its bounding box centred, divided by its larger side), ``|log|`` of the ratio
    of their areas (in the same units) and the shape distance of the two contours
    normalised (32 vertices by arc length, centred, unit RMS radius, best start shift).
    ``scipy.optimize.linear_sum_assignment`` minimises the total, outers with outers,
    then holes with holes, a hole of A pairing only with a hole of B whose outer
    (innermost containing contour) is the partner of its own.

    Parameters
    ----------
    a, b : the two shapes.
    pairs : pairs the user fixed, ``(i, j)``, ``(i, None)`` (contour i of A has no
        partner) or ``(None, j)``; the other contours are matched automatically.

    Returns
    -------
    list of ``(i or None, j or None)``: every contour of A once, in order (with its partner
    or None), then the contours of B left without a partner. A contour without a partner
    morphs to or from a point, its *matching place* in the other shape
    (:func:`matching_place`: its area centroid carried through the two boxes, kept inside
    its parent's partner).
    """
    valid.instance("a", a, Shape, "a Shape")
    valid.instance("b", b, Shape, "a Shape")
    valid.index_pairs("pairs", pairs)  # docs/math.md §1: whole numbers (no bools) or None
    fixed = _check_pairs(a, b, pairs or [])
    partner_a: dict[int, int | None] = {}
    partner_b: dict[int, int | None] = {}
    for i, j in fixed:
        if i is not None:
            partner_a[i] = j
        if j is not None:
            partner_b[j] = i
    any_holes = any(a.holes) and any(b.holes)
    pa = a.parents() if any_holes else ()
    pb = b.parents() if any_holes else ()
    for hole in (False, True):
        ia = np.array([i for i in range(len(a)) if a.holes[i] == hole and i not in partner_a],
                      dtype=np.int64)
        ib = np.array([j for j in range(len(b)) if b.holes[j] == hole and j not in partner_b],
                      dtype=np.int64)
        if not ia.size or not ib.size:
            continue
        cost = _cost(a, b, ia, ib)
        if hole:
            # a hole's partner lies in its outer's partner
            partner_of = np.full(len(a) + 1, -2, dtype=np.int64)  # the last: no parent
            for i, j in partner_a.items():
                if j is not None:
                    partner_of[i] = j
            par_a = np.array([len(a) if pa[i] is None else pa[i] for i in ia])
            par_b = np.array([-1 if pb[j] is None else pb[j] for j in ib])
            allowed = partner_of[par_a][:, None] == par_b[None, :]
            cost = np.where(allowed, cost, cost + _FORBIDDEN)
        else:
            allowed = np.ones(cost.shape, dtype=bool)
        rows, cols = linear_sum_assignment(cost)
        for r, c in zip(rows, cols, strict=True):
            if allowed[r, c]:
                partner_a[int(ia[r])] = int(ib[c])
                partner_b[int(ib[c])] = int(ia[r])
    out: list[tuple[int | None, int | None]] = [(i, partner_a.get(i)) for i in range(len(a))]
    out += [(None, j) for j in range(len(b)) if partner_b.get(j) is None]
    return out


def matching_place(src: Shape, i: int, dst: Shape, parent_partner: int | None) -> complex:
    """Where contour ``i`` of ``src`` grows from or shrinks to in ``dst`` (docs/math.md §14).

    The matching place is the area centroid of the contour carried from ``src``'s box to
    ``dst``'s box (same relative place); when the contour's parent (the innermost contour
    containing it) has a partner in ``dst`` and that place falls outside the partner, the
    partner's vertex nearest to it is taken instead, so a hole stays within its outer.
    """
    ca, sa = src.box()
    cb, sb = dst.box()
    p = (_area_centroid(src.contours[i]) - ca) / sa * sb + cb
    if parent_partner is not None:
        z = dst.contours[parent_partner]
        if _winding(np.array([p]), z)[0] == 0:
            p = complex(z[int(np.argmin(np.abs(z - p)))])
    return complex(p)


# -- vertex budget -----------------------------------------------------------------------


def pair_weights(a: Shape, b: Shape, pairs) -> np.ndarray:
    """Each pair's mean share of the two shapes' total perimeters (a missing contour: 0)."""
    valid.instance("a", a, Shape, "a Shape")
    valid.instance("b", b, Shape, "a Shape")
    valid.index_pairs("pairs", pairs, (len(a), len(b)), required=True)  # docs/math.md §1
    la, lb = a.perimeters, b.perimeters
    la, lb = la / la.sum(), lb / lb.sum()
    return np.array([((la[i] if i is not None else 0.0) + (lb[j] if j is not None else 0.0)) / 2
                     for i, j in pairs])


def budget(weights, total: int, minimum: int = MIN_CONTOUR_POINTS) -> np.ndarray:
    """Split ``total`` vertices over contour pairs in proportion to ``weights`` (docs/math.md §14).

    Each pair gets at least ``minimum``; those whose share would be smaller are set to the
    minimum and the rest is shared again, then rounded by largest remainders so the counts
    add up to ``total`` exactly.

    Parameters
    ----------
    weights : each pair's perimeter weight, e.g. :func:`pair_weights`.
    total : the total vertex budget.
    minimum : the fewest vertices of a contour (16).

    Returns
    -------
    int array, one N per pair, summing to ``total``.
    """
    # docs/math.md §1: finite weights >= 0, scaled exactly (a power of two) so no sum
    # overflows; whole-number counts within the vertex limit
    weights = valid.weights("weights", weights)
    total = valid.count("total", total, hi=valid.MAX_POINTS)
    minimum = valid.count("minimum", minimum, 3, valid.MAX_POINTS)
    w = np.asarray(weights, dtype=float)
    total = int(total)
    c = w.size
    if c == 0:
        raise ValueError("no contour pairs to share the vertices between")
    if total < minimum * c:
        raise ValueError(f"{total} vertices are too few for {c} contour pairs "
                         f"(at least {minimum} each: {minimum * c})")
    if not np.all(np.isfinite(w)) or np.any(w < 0):
        raise ValueError("perimeter weights must be finite and >= 0")
    w = np.where(w > 0, w, 0.0)
    if w.sum() == 0:
        w = np.ones(c)
    floor = np.zeros(c, dtype=bool)
    while True:
        left = total - minimum * floor.sum()
        free = ~floor
        share = np.zeros(c)
        share[free] = left * w[free] / w[free].sum() if w[free].sum() > 0 else left / free.sum()
        low = free & (share < minimum)
        if not low.any():
            break
        floor |= low
    share[floor] = minimum
    n = np.floor(share).astype(np.int64)
    n[floor] = minimum
    rest = total - int(n.sum())
    if rest:
        frac = np.where(floor, -1.0, share - n)
        n[np.argsort(-frac, kind="stable")[:rest]] += 1
    return n


def _assign_pins(a: Shape, pairs, pins) -> dict[int, list]:
    """Pins per pair index: a mapping is taken as it is; a flat list goes, pin by pin, to
    the pair whose start contour passes nearest the pin's first point."""
    if pins is None:
        return {}
    if isinstance(pins, Mapping):
        out = {int(k): list(v) for k, v in pins.items()}
        for k in out:
            if not 0 <= k < len(pairs):
                raise ValueError(f"pins given for contour pair {k}, which does not exist")
    else:
        out = {}
        for pin in pins:
            try:
                p, _ = pin
            except (TypeError, ValueError):
                raise ValueError(f"a pin is ((x0, y0), (x1, y1)), got {pin!r}") from None
            p = _point(p)
            best, where = np.inf, None
            for k, (i, _j) in enumerate(pairs):
                if i is None:
                    continue
                z = a.contours[i]
                d = abs(_at(z, np.array([_snap(z, p)]))[0] - p)
                if d < best:
                    best, where = d, k
            if where is None:
                raise ValueError("no contour to pin")
            out.setdefault(where, []).append(pin)
    for k in out:
        i, j = pairs[k]
        if i is None or j is None:
            raise ValueError(f"a pin lies on contour pair {k}, which has no partner "
                             "(it grows from or shrinks to a point)")
    return out


# -- matched pairs and interpolation -----------------------------------------------------


class MatchedPair(NamedTuple):
    """Two compound shapes ready to interpolate: one polygon pair per contour pair.

    ``z0[j]`` and ``zq[j]`` have the same N, direction and (matched) start vertex; a
    contour without a partner is the degenerate contour (one point repeated) on its
    missing side. ``pairs[j]`` is ``(i or None, j or None)`` (see :func:`match_contours`).
    """

    z0: tuple[np.ndarray, ...]
    zq: tuple[np.ndarray, ...]
    pairs: tuple[tuple[int | None, int | None], ...]
    offsets: np.ndarray
    holes: tuple[bool, ...]

    @property
    def start(self) -> np.ndarray:
        """Every start contour, concatenated (see :attr:`offsets`)."""
        return np.concatenate(self.z0)

    @property
    def end(self) -> np.ndarray:
        """Every end contour, concatenated."""
        return np.concatenate(self.zq)


class CompoundFrames(NamedTuple):
    """Frames (F, N_total) of a compound morph; contour j is ``frames[:, o[j]:o[j+1]]``.

    ``settings`` is None for a fixed mode; for ``mode="auto"`` it holds, per contour pair,
    the :func:`fdstudio.core.interpolate` keywords (``mode`` included) that pair chose:
    ``interpolate(z0[j], zq[j], Q, **settings[j])`` is its columns bit for bit.
    """

    frames: np.ndarray
    offsets: np.ndarray
    holes: tuple[bool, ...]
    settings: tuple[dict[str, Any], ...] | None = None


def _offsets(ns) -> np.ndarray:
    return np.concatenate(([0], np.cumsum(ns))).astype(np.int64)


