"""Compound shapes: several closed contours with holes, matched and interpolated
(docs/math.md §14, §16).

A :class:`Shape` is a list of closed contours filled by the non-zero winding rule, kept in a
normal form: outer contours run counter-clockwise, holes clockwise, and a hole is a contour
inside an odd number of others. Interpolating two shapes is done pair by pair: contours are
matched (:func:`match_contours`), the vertex budget is split by perimeter (:func:`budget`),
each pair is brought to one N with one direction and a matched start vertex (or resampled
so that its pins coincide, §16), and every mode of :func:`fdstudio.core.interpolate.interpolate`
runs per pair. A contour without a partner grows from, or shrinks to, a point.

Frames of a compound shape are one complex array (F, N_total); contour j of every frame is
``frames[:, offsets[j]:offsets[j + 1]]`` and ``holes[j]`` says whether it is a hole.

Siblings: :mod:`.pins` (docs/math.md §16), :mod:`.compound_hfs` (HFS for many pairs at once),
:mod:`.compound_quality` (area with holes, crossings; re-exported here) and
:mod:`.keyframes` (chains of keys, §15).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any, NamedTuple

import numpy as np
import scipy.fft as sfft
from scipy.optimize import linear_sum_assignment

from .auto import Candidate, choose_pairs
from .compound_hfs import hfs_frames
from .compound_quality import (
    CompoundQuality,
    _next_index,
    compound_perimeters,
    compound_quality,
    contour_areas,
    crossing_counts,
    crossings,
    filled_areas,
)
from .curves import CurveError, as_complex, clean, reverse, signed_area
from .interpolate import AUTO_OPTIONS, _parse, interpolate
from .laws import progress
from .pins import _at, _point, _snap, pin_resample

__all__ = [
    "MIN_CONTOUR_POINTS",
    "Shape",
    "MatchedPair",
    "CompoundFrames",
    "CompoundQuality",
    "match_contours",
    "pair_weights",
    "budget",
    "pin_resample",
    "match_shapes",
    "interpolate_matched",
    "interpolate_shapes",
    "choose_matched",
    "choose_shapes",
    "contour_areas",
    "filled_areas",
    "compound_perimeters",
    "crossings",
    "crossing_counts",
    "compound_quality",
]

#: The fewest vertices a contour gets from the budget (docs/math.md §14).
MIN_CONTOUR_POINTS = 16

#: Vertices of the arc-length resampling used only to compare contours' shapes in matching.
_MATCH_SAMPLES = 32

#: Vertices of each contour tested for nesting (the majority decides, so one vertex lying
#: on another contour's outline cannot flip the answer).
_NEST_SAMPLES = 7

#: Added to a forbidden pairing's cost so the assignment avoids it (a forbidden pair the
#: assignment still returns is dropped: both contours become unmatched).
_FORBIDDEN = 1e9

_FILL_RULES = ("nonzero", "evenodd")


# -- geometry helpers ------------------------------------------------------------------


def _winding(points: np.ndarray, z: np.ndarray) -> np.ndarray:
    """Winding number of closed polygon ``z`` around each of ``points`` (crossing rule)."""
    p = np.asarray(points, dtype=complex)[:, None]
    a = z[None, :]
    b = np.roll(z, -1)[None, :]
    left = (b.real - a.real) * (p.imag - a.imag) - (p.real - a.real) * (b.imag - a.imag)
    up = (a.imag <= p.imag) & (b.imag > p.imag) & (left > 0)
    down = (b.imag <= p.imag) & (a.imag > p.imag) & (left < 0)
    return up.sum(axis=1) - down.sum(axis=1)


def _bbox(z: np.ndarray) -> tuple[float, float, float, float]:
    return float(z.real.min()), float(z.imag.min()), float(z.real.max()), float(z.imag.max())


def _mode(values: np.ndarray) -> int:
    vals, counts = np.unique(values, return_counts=True)
    return int(vals[np.argmax(counts)])


def _nesting(contours: Sequence[np.ndarray]) -> tuple[list[list[int]], list[dict[int, int]]]:
    """For each contour: the others containing it, and their winding numbers around it.

    Contour j contains contour i when most of i's sampled vertices (7, spread along it) lie
    inside j (winding number ≠ 0); only j whose bounding box holds i's and whose area is
    larger are tested, and each j is tested against all its candidates at once.
    """
    sizes = np.array([z.size for z in contours])
    o = np.concatenate(([0], np.cumsum(sizes)))
    pts = np.concatenate(contours)
    starts = o[:-1]
    boxes = np.stack([np.minimum.reduceat(pts.real, starts), np.minimum.reduceat(pts.imag, starts),
                      np.maximum.reduceat(pts.real, starts),
                      np.maximum.reduceat(pts.imag, starts)], axis=1)
    area = np.abs(contour_areas(pts, o)[0])
    # candidates by bounding boxes and areas, all pairs at once: cand[i, j] when j may hold i
    cand = ((boxes[None, :, 0] <= boxes[:, None, 0]) & (boxes[None, :, 1] <= boxes[:, None, 1])
            & (boxes[None, :, 2] >= boxes[:, None, 2]) & (boxes[None, :, 3] >= boxes[:, None, 3])
            & (area[None, :] > area[:, None]))
    sample = starts[:, None] + (np.arange(_NEST_SAMPLES)[None, :] * sizes[:, None]) // _NEST_SAMPLES
    inside: list[list[int]] = [[] for _ in contours]
    winds: list[dict[int, int]] = [{} for _ in contours]
    holders = np.flatnonzero(cand.any(axis=0))
    for j in holders:
        held = np.flatnonzero(cand[:, j])
        w = _winding(pts[sample[held].ravel()], contours[int(j)]).reshape(held.size, -1)
        for i, wi in zip(held, w, strict=True):
            if np.count_nonzero(wi) * 2 > wi.size:
                inside[int(i)].append(int(j))
                winds[int(i)][int(j)] = _mode(wi[wi != 0])
    for lst in inside:
        lst.sort()
    return inside, winds


def _parents(inside: list[list[int]], areas: np.ndarray) -> tuple[int | None, ...]:
    area = np.abs(areas)
    return tuple(min(s, key=lambda j: area[j]) if s else None for s in inside)


def _clean_all(contours) -> list[np.ndarray]:
    out = []
    for j, z in enumerate(contours):
        try:
            out.append(clean(z))
        except CurveError as exc:
            raise CurveError(f"contour {j}: {exc}") from None
    if not out:
        raise CurveError("a shape needs at least one contour")
    return out


def _oriented(z: np.ndarray, hole: bool) -> np.ndarray:
    a = float(signed_area(z))
    if (a < 0) != hole and a != 0:
        z = reverse(z)
    return z


def _area_centroid(z: np.ndarray) -> complex:
    zn = np.roll(z, -1)
    cr = np.imag(np.conj(z) * zn)
    a = cr.sum()
    scale = float(np.abs(z - z.mean()).max()) ** 2
    if abs(a) <= 1e-12 * max(scale, 1e-300):
        return complex(z.mean())
    return complex(((z + zn) * cr).sum() / (3.0 * a))


# -- the shape ---------------------------------------------------------------------------


class Shape:
    """One or more closed contours, filled by the non-zero winding rule (docs/math.md §14).

    The contours are kept in normal form: each is cleaned (:func:`fdstudio.core.clean`),
    outer contours run counter-clockwise and holes clockwise (a contour running the other
    way is reversed, keeping its vertex 0). ``Shape`` is immutable; its arrays are
    read-only.

    Parameters
    ----------
    contours : sequence of closed polygons (complex (N,) or real (N, 2) each).
    holes : which contours are holes; by default a contour inside an odd number of others
        (see :meth:`from_contours` with ``fill_rule="evenodd"``).
    """

    __slots__ = ("_contours", "_holes", "_cache")
    _contours: tuple[np.ndarray, ...]
    _holes: tuple[bool, ...]
    _cache: dict

    def __init__(self, contours: Sequence, holes: Sequence[bool] | None = None) -> None:
        cleaned = _clean_all(contours)
        inside = None
        if holes is None:
            inside, _ = _nesting(cleaned)
            holes = [len(s) % 2 == 1 for s in inside]
        holes = tuple(bool(h) for h in holes)
        if len(holes) != len(cleaned):
            raise CurveError(f"{len(cleaned)} contours but {len(holes)} hole flags")
        if all(holes):
            raise CurveError("a shape needs at least one outer contour (all are holes)")
        out = []
        for z, h in zip(cleaned, holes, strict=True):
            z = np.array(_oriented(z, h), dtype=complex)
            z.flags.writeable = False
            out.append(z)
        object.__setattr__(self, "_contours", tuple(out))
        object.__setattr__(self, "_holes", holes)
        object.__setattr__(self, "_cache", {})
        if inside is not None:  # nesting does not depend on direction: keep it
            self._cache["parents"] = _parents(inside, self.areas)

    def __setattr__(self, name, value):
        raise AttributeError("Shape is immutable")

    @classmethod
    def single(cls, z) -> Shape:
        """A shape of one outer contour (a clockwise ``z`` is reversed, keeping vertex 0).

        For a counter-clockwise ``z`` the compound functions give exactly today's
        single-contour frames: ``interpolate_shapes(Shape.single(a), Shape.single(b), Q,
        mode)`` is ``interpolate(*match_pair(a, b), Q, mode)`` bit for bit (for a clockwise
        ``a``, the same with ``reverse(a)``). ``mode="auto"`` keeps the matched
        correspondence: it is ``interpolate(…, "auto", reindex=False)``.
        """
        return cls([z], [False])

    @classmethod
    def from_contours(cls, contours: Sequence, fill_rule: str = "nonzero") -> Shape:
        """Normalise contours as drawn, with their fill rule, into a :class:`Shape`.

        ``"evenodd"``: a contour inside an odd number of others is a hole, whatever its
        direction. ``"nonzero"`` (SVG's default): the winding number ``w`` of the other
        contours just outside a contour and its own direction ``o = ±1`` decide —
        ``w = 0`` makes it an outer (its inside is filled), ``w + o = 0`` a hole; a
        contour with the fill on both sides (say a second counter-clockwise contour
        inside a counter-clockwise one) bounds nothing and is dropped, as it changes
        nothing in the fill. Containment is decided by most of a contour's sampled
        vertices, so a vertex touching another outline does not flip it.
        """
        if fill_rule not in _FILL_RULES:
            raise CurveError(f"unknown fill rule {fill_rule!r}; choose nonzero or evenodd")
        cleaned = _clean_all(contours)
        if fill_rule == "evenodd":
            return cls(cleaned, None)
        inside, winds = _nesting(cleaned)
        keep = []
        for i, z in enumerate(cleaned):
            o = 1 if float(signed_area(z)) > 0 else -1
            # one sample point of z: the winding of the contours around it
            w = sum(winds[i][j] for j in inside[i])
            if w == 0 or w + o == 0:
                keep.append(i)
        if not keep:
            raise CurveError("no contour bounds a filled region")
        kept = [cleaned[i] for i in keep]
        return cls(kept, None)

    @classmethod
    def from_layout(cls, points, offsets, holes: Sequence[bool] | None = None) -> Shape:
        """The shape stored as one array with its layout (the ``.npz`` form of issue 12).

        Contour j is ``points[offsets[j]:offsets[j + 1]]``; ``holes`` as in :class:`Shape`.
        """
        z = as_complex(points)
        o = np.asarray(offsets, dtype=np.int64).ravel()
        if o.size < 2 or o[0] != 0 or o[-1] != z.size or np.any(np.diff(o) < 1):
            raise CurveError(f"offsets must rise from 0 to {z.size} (the number of points), "
                             f"got {o.tolist()[:8]}")
        return cls([z[o[j] : o[j + 1]] for j in range(o.size - 1)], holes)

    # -- properties -----------------------------------------------------------------------
    @property
    def contours(self) -> tuple[np.ndarray, ...]:
        """The contours, each a read-only complex array (N_j,)."""
        return self._contours

    @property
    def holes(self) -> tuple[bool, ...]:
        """Whether each contour is a hole."""
        return self._holes

    def __len__(self) -> int:
        return len(self._contours)

    @property
    def offsets(self) -> np.ndarray:
        """C + 1 ints: contour j is ``points[offsets[j]:offsets[j + 1]]``."""
        return np.concatenate(([0], np.cumsum([z.size for z in self._contours]))).astype(np.int64)

    @property
    def points(self) -> np.ndarray:
        """Every contour's vertices, one after the other (see :attr:`offsets`)."""
        return np.concatenate(self._contours)

    @property
    def areas(self) -> np.ndarray:
        """Signed area of each contour (positive for outers, negative for holes)."""
        return contour_areas(self.points, self.offsets)[0]

    @property
    def filled_area(self) -> float:
        """The filled area: outers minus holes."""
        return float(self.areas.sum())

    @property
    def perimeters(self) -> np.ndarray:
        """Length of each contour."""
        pts, o = self.points, self.offsets
        return np.add.reduceat(np.abs(pts[_next_index(o)] - pts), o[:-1])

    def parents(self) -> tuple[int | None, ...]:
        """For each contour, the innermost contour containing it (None at the top level)."""
        if "parents" not in self._cache:
            if len(self) == 1:
                return (None,)
            inside, _ = _nesting(self._contours)
            self._cache["parents"] = _parents(inside, self.areas)
        return self._cache["parents"]

    def box(self) -> tuple[complex, float]:
        """Centre and size (the larger side) of the bounding box of every contour."""
        pts = self.points
        x0, y0, x1, y1 = _bbox(pts)
        size = max(x1 - x0, y1 - y0)
        return complex((x0 + x1) / 2, (y0 + y1) / 2), (size if size > 0 else 1.0)

    def _features(self):
        """Centroids and areas in box units, and unit-RMS spectra of each contour.

        Every contour at once: the closed contours are laid end to end on one arc-length
        axis (a gap of one unit between two, never sampled) and resampled by one
        ``np.interp``.
        """
        if "features" not in self._cache:
            centre, size = self.box()
            pts, o = self.points, self.offsets
            zn = pts[_next_index(o)]
            cr = np.imag(np.conj(pts) * zn)
            a2 = np.add.reduceat(cr, o[:-1])
            mom = np.add.reduceat((pts + zn) * cr, o[:-1])
            mean = np.add.reduceat(pts, o[:-1]) / np.diff(o)
            scale = np.maximum.reduceat(np.abs(pts - np.repeat(mean, np.diff(o))), o[:-1]) ** 2
            flat = np.abs(a2) <= 2e-12 * np.maximum(scale, 1e-300)
            cen = np.where(flat, mean, mom / np.where(flat, 1.0, 3.0 * a2))
            area = np.abs(a2) / 2 / size**2
            m = _MATCH_SAMPLES
            seg = np.abs(zn - pts)
            length = np.add.reduceat(seg, o[:-1])
            cid = np.repeat(np.arange(len(self)), np.diff(o))
            # vertex i sits at start_j + (arc length before i); contour j closes at
            # start_j + L_j on a copy of its vertex 0
            start = np.concatenate(([0.0], np.cumsum(length + 1.0)[:-1]))
            before = np.cumsum(seg) - seg - np.repeat(np.cumsum(length) - length, np.diff(o))
            xp = np.concatenate((start[cid] + before, start + length))
            fp = np.concatenate((pts, pts[o[:-1]]))
            srt = np.argsort(xp, kind="stable")
            xp, fp = xp[srt], fp[srt]
            t = (start[:, None] + np.arange(m)[None, :] * (length / m)[:, None]).ravel()
            r = (np.interp(t, xp, fp.real) + 1j * np.interp(t, xp, fp.imag)).reshape(-1, m)
            r -= r.mean(axis=1, keepdims=True)
            rms = np.sqrt(np.mean(np.abs(r) ** 2, axis=1, keepdims=True))
            r /= np.where(rms > 0, rms, 1.0)
            self._cache["features"] = ((cen - centre) / size, area, sfft.fft(r, axis=-1))
        return self._cache["features"]

    def __repr__(self) -> str:
        sizes = ", ".join(f"{z.size}{'h' if h else ''}" for z, h in zip(self._contours,
                                                                       self._holes, strict=True))
        return f"Shape([{sizes}])"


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


def match_shapes(
    a: Shape,
    b: Shape,
    total_points: int | None = None,
    pins=None,
    pairs: Sequence[tuple[int | None, int | None]] | None = None,
    align: bool = True,
    method: str = "arclength",
) -> MatchedPair:
    """Match two compound shapes for interpolation (docs/math.md §10, §11, §14, §16).

    Parameters
    ----------
    a, b : the start and end shapes.
    total_points : the total vertex budget, split by perimeter (:func:`budget`); by
        default each pair takes the larger vertex count of its two contours (§10).
    pins : ``[((x0, y0), (x1, y1)), …]``, each given to the pair whose start contour
        passes nearest its first point, or ``{pair index: [pins]}``; a pinned pair is
        resampled by :func:`pin_resample` and its start vertex is not moved by alignment.
    pairs : contour pairs fixed by the user (see :func:`match_contours`).
    align : shift each end contour's start vertex to best match its start contour (§11).
    method : ``"arclength"`` or ``"pseudo"`` (§10).
    """
    from .keyframes import match_chain

    chain = match_chain([a, b], total_points, pairs=[pairs], pins=[pins], align=align,
                        method=method)
    return chain.pair(0)


#: Options the batched compound paths read; any other option sends every pair through
#: :func:`interpolate` one by one.
_BATCHED_OPTIONS = {"law", "ratio", "points", "order", "alpha", "translation"}


def _auto_options(options) -> dict[str, Any]:
    """The options of compound ``auto``: auto's own, without re-indexing the end shape."""
    extra = set(options) - AUTO_OPTIONS
    if extra:
        raise ValueError(f"mode 'auto' chooses {', '.join(sorted(extra))} itself; it takes "
                         f"only {', '.join(sorted(AUTO_OPTIONS))}")
    if options.get("reindex", False):
        raise ValueError("compound shapes and keyframes keep the matched correspondence "
                         "(alignment, pins, the keys of a chain): auto cannot re-index "
                         "their end contours (reindex must be false)")
    return dict(options, reindex=False)


def choose_matched(
    matched: MatchedPair, frames: int, **options
) -> tuple[CompoundFrames, tuple[dict[str, Any], ...], tuple[list[Candidate], ...]]:
    """``auto`` on a matched compound pair: a setting per contour pair, chosen for the
    whole shape (:func:`fdstudio.core.auto.choose_pairs`).

    Every contour pair ranks the candidates of :func:`fdstudio.core.auto.choose` on its
    two polygons with ``reindex=False``: the matching owns the correspondence (its
    alignment, pins, and a key shared by two segments of a chain), so auto picks among
    modes and parameters only, and each pair's end frames are its matched contours
    exactly. The per-pair choices put together, and each mode candidate used for every
    pair, are then scored on the whole shape — crossings within and between contours
    first — and the best wins; a pair taking part in a crossing may then be re-chosen.
    So auto is never worse on the whole shape than any one of its candidates for every
    pair (docs/quality.md).

    Parameters
    ----------
    matched : from :func:`match_shapes` (or a segment of a chain).
    frames : Q.
    law, ratio, points, translation, vary_nu : as :func:`fdstudio.core.auto.choose`.

    Returns
    -------
    frames : :class:`CompoundFrames` with ``settings`` (one dict a pair).
    settings : per pair, the ``interpolate`` keywords it uses (the same dicts).
    tables : per pair, every candidate it tried, best first on its own contour; the
        setting a pair uses is one of its rows (the first, unless the whole shape chose
        another).
    """
    opts = _auto_options(options)
    out, chosen, tables, _ = choose_pairs(matched.z0, matched.zq, matched.offsets, frames,
                                          **opts)
    result = CompoundFrames(out, matched.offsets, matched.holes, tuple(chosen))
    return result, result.settings or (), tuple(tables)


def interpolate_matched(matched: MatchedPair, frames: int, mode: str = "linear",
                        **options) -> CompoundFrames:
    """Interpolate a matched compound pair, pair by pair (docs/math.md §14).

    Every mode and law applies per pair with the same settings; casting low-passes each
    contour (it is per pair). With one contour pair the frames are exactly those of
    :func:`fdstudio.core.interpolate` on it. With several, linear (translation by the
    law) is eq. (4) on every vertex at once — the same arithmetic as ``interpolate``, so
    the same frames bit for bit — and HFS writes each pair's frames straight into the
    output from the few distinct states of its plan
    (:func:`fdstudio.core.compound_hfs.hfs_frames`: ``interpolate``'s plan and arithmetic,
    so equal to it to rounding, bit for bit where ``interpolate`` takes the same
    few-states path), since calling ``interpolate`` 50 times costs a fixed ~0.2 ms a call
    (benchmarks/bench_compound.py). Every other mode and option runs ``interpolate`` per
    pair.

    ``mode="auto"`` chooses per contour pair (:func:`choose_matched`, the end contours
    kept as matched); the settings each pair chose are in the result's ``settings``.
    """
    if mode == "auto":
        return choose_matched(matched, frames, **options)[0]
    if len(matched.z0) == 1:
        out = interpolate(matched.z0[0], matched.zq[0], frames, mode, **options)
        return CompoundFrames(out, matched.offsets, matched.holes)
    o = matched.offsets
    batched = mode in ("linear", "hfs") and set(options) <= _BATCHED_OPTIONS
    if batched:
        frames_, base = _parse(frames, mode, options)  # validates as interpolate does
        s = progress(frames_, base.law, base.ratio, base.points)
        if mode == "linear" and base.translation == "law":
            z0, zq = matched.start, matched.end
            out = z0[None, :] + s[:, None] * (zq - z0)[None, :]  # eq. (4)
        elif mode == "hfs":
            st = s if base.translation == "law" else np.linspace(0.0, 1.0, s.size)
            out = hfs_frames(matched.z0, matched.zq, o, s, st, base.order, base.alpha)
        else:
            batched = False
        if batched:
            out[0] = matched.start
            out[-1] = matched.end
            return CompoundFrames(out, matched.offsets, matched.holes)
    first = interpolate(matched.z0[0], matched.zq[0], frames, mode, **options)
    out = np.empty((first.shape[0], int(o[-1])), dtype=complex)
    out[:, o[0] : o[1]] = first
    for j in range(1, len(matched.z0)):
        out[:, o[j] : o[j + 1]] = interpolate(matched.z0[j], matched.zq[j], frames, mode,
                                              **options)
    return CompoundFrames(out, matched.offsets, matched.holes)


def interpolate_shapes(
    a: Shape,
    b: Shape,
    frames: int,
    mode: str = "linear",
    total_points: int | None = None,
    pins=None,
    pairs=None,
    align: bool = True,
    method: str = "arclength",
    **options,
) -> CompoundFrames:
    """Interpolate two compound shapes: :func:`match_shapes`, then :func:`interpolate_matched`.

    ``options`` are those of :func:`fdstudio.core.interpolate` (law, ratio, nu, phases …).
    ``mode="auto"`` chooses per contour pair (see :func:`choose_shapes` for the scores).

    Returns
    -------
    :class:`CompoundFrames`: frames (Q + 1, N_total), offsets (C + 1), holes (C), and with
    ``mode="auto"`` the settings each contour pair chose.
    """
    matched = match_shapes(a, b, total_points, pins=pins, pairs=pairs, align=align,
                           method=method)
    return interpolate_matched(matched, frames, mode, **options)




def choose_shapes(
    a: Shape,
    b: Shape,
    frames: int,
    total_points: int | None = None,
    pins=None,
    pairs=None,
    align: bool = True,
    method: str = "arclength",
    **options,
) -> tuple[CompoundFrames, tuple[dict[str, Any], ...], tuple[list[Candidate], ...]]:
    """``auto`` on two compound shapes: :func:`match_shapes`, then :func:`choose_matched`.

    ``options``: ``law``, ``ratio``, ``points``, ``translation``, ``vary_nu``. Returns the
    frames (with ``settings``), the settings each contour pair chose, and each pair's
    table of candidates (best first).
    """
    matched = match_shapes(a, b, total_points, pins=pins, pairs=pairs, align=align,
                           method=method)
    return choose_matched(matched, frames, **options)
