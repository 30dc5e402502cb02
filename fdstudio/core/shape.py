"""Compound shapes: one or more closed contours with holes, in normal form (docs/math.md §14).

A :class:`Shape` is a list of closed contours filled by the non-zero winding rule: outer
contours run counter-clockwise, holes clockwise, and a hole is a contour inside an odd
number of others. A single outline is a one-contour shape (:meth:`Shape.single`).
Matching two shapes is :mod:`.matching`; interpolating them, :mod:`.compound`.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import NamedTuple

import numpy as np

from . import valid
from .compound_quality import (
    _next_index,
    contour_areas,
)
from .curves import (
    MAX_COORDINATE,
    MAX_POINTS,
    CurveError,
    as_complex,
    clean,
    reverse,
    signed_area,
)
from .pairing import spectra
from .places import edge_queries, interior_points, region_places

#: The fewest vertices a contour gets from the budget (docs/math.md §14).
MIN_CONTOUR_POINTS = 16

_FILL_RULES = ("nonzero", "evenodd")

#: Edges measured at once when testing nesting (bounds the temporary arrays).
_NEST_EDGES = 1 << 18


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


def _box_of(pts: np.ndarray) -> tuple[complex, float]:
    x0, y0, x1, y1 = _bbox(pts)
    size = max(x1 - x0, y1 - y0)
    return complex((x0 + x1) / 2, (y0 + y1) / 2), (size if size > 0 else 1.0)


def _box_units(contours: Sequence[np.ndarray]) -> tuple[np.ndarray, np.ndarray]:
    """Every contour's vertices in box units (the bounding box of all of them centred at
    0, its larger side 1), concatenated, and the offsets (C + 1)."""
    sizes = np.fromiter((z.size for z in contours), dtype=np.int64, count=len(contours))
    o = np.concatenate(([0], np.cumsum(sizes)))
    pts = np.concatenate(contours)
    centre, size = _box_of(pts)
    return (pts - centre) / size, o


def _nesting(contours: Sequence[np.ndarray]
             ) -> tuple[list[list[int]], list[dict[int, int]], np.ndarray]:
    """For each contour: the others containing it, their winding numbers around it, and
    its unsigned area in box units.

    Contour j contains contour i when the winding number of j around a point strictly
    inside i (:func:`fdstudio.core.places.interior_points`: at least 1e-9 of the box from
    i's edges, never one of i's vertices, which may lie on j's outline) is not 0. Only j
    whose bounding box holds i's and whose area is larger are tested, every candidate
    pair at once (:func:`fdstudio.core.places.edge_queries`); everything in box units.
    """
    u, o = _box_units(contours)
    starts = o[:-1]
    boxes = np.stack([np.minimum.reduceat(u.real, starts), np.minimum.reduceat(u.imag, starts),
                      np.maximum.reduceat(u.real, starts),
                      np.maximum.reduceat(u.imag, starts)], axis=1)
    area = np.abs(contour_areas(u, o)[0])
    inside: list[list[int]] = [[] for _ in contours]
    winds: list[dict[int, int]] = [{} for _ in contours]
    if len(contours) == 1:
        return inside, winds, area
    # candidates by bounding boxes and areas, all pairs at once: cand[i, j] when j may hold i
    cand = ((boxes[None, :, 0] <= boxes[:, None, 0]) & (boxes[None, :, 1] <= boxes[:, None, 1])
            & (boxes[None, :, 2] >= boxes[:, None, 2]) & (boxes[None, :, 3] >= boxes[:, None, 3])
            & (area[None, :] > area[:, None]))
    if not cand.any():
        return inside, winds, area
    point = interior_points(u, o)
    held, holder = np.nonzero(cand)  # the candidate pairs, i's point against j
    # at most about _NEST_EDGES edges measured at once (deeply nested shapes have ~C²/2
    # pairs)
    load = np.cumsum(np.diff(o)[holder])
    cut = np.searchsorted(load, np.arange(_NEST_EDGES, int(load[-1]), _NEST_EDGES))
    wind = np.concatenate([
        edge_queries(u, o, point[h], j[:, None].tolist())[1]
        for h, j in zip(np.split(held, cut), np.split(holder, cut), strict=True) if h.size])
    for i, j, w in zip(held.tolist(), holder.tolist(), wind.tolist(), strict=True):
        if w != 0:
            inside[i].append(j)
            winds[i][j] = w
    return inside, winds, area


def _parents(inside: list[list[int]], areas: np.ndarray) -> tuple[int | None, ...]:
    area = np.abs(areas)
    return tuple(min(s, key=lambda j: area[j]) if s else None for s in inside)


def is_clean(contours: Sequence) -> bool:
    """Whether :func:`~fdstudio.core.clean` would give back every contour unchanged:
    complex (N,) arrays of 3 to ``MAX_POINTS`` finite vertices within ``MAX_COORDINATE``,
    no vertex equal to the one before it (nor the last to the first), at least 3
    distinct. Every contour checked at once, a few array operations in all."""
    if not contours or not all(isinstance(z, np.ndarray) and z.dtype == np.complex128
                               and z.ndim == 1 and 3 <= z.size <= MAX_POINTS
                               for z in contours):
        return False
    sizes = np.fromiter((z.size for z in contours), dtype=np.int64, count=len(contours))
    o = np.concatenate(([0], np.cumsum(sizes)))
    pts = np.concatenate(contours)
    if not np.isfinite(pts).all():
        return False
    if max(float(np.abs(pts.real).max()), float(np.abs(pts.imag).max())) > MAX_COORDINATE:
        return False
    first, second = pts[o[:-1]], pts[o[:-1] + 1]
    if np.any(pts[o[1:] - 1] == first):
        return False  # a closing vertex equal to the first
    step = pts[1:] != pts[:-1]
    step[o[1:-1] - 1] = True  # from one contour's last vertex to the next one's first
    if not step.all():
        return False  # consecutive duplicates
    # no consecutive duplicates: vertices 0 and 1 differ, so a third distinct one is one
    # equal to neither
    other = (pts != np.repeat(first, sizes)) & (pts != np.repeat(second, sizes))
    return bool(np.logical_or.reduceat(other, o[:-1]).all())


def _clean_all(contours) -> list[np.ndarray]:
    contours = list(contours)
    if is_clean(contours):
        return list(contours)
    out = []
    for j, z in enumerate(contours):
        try:
            out.append(clean(z))
        except CurveError as exc:
            raise CurveError(f"contour {j}: {exc}") from None
    if not out:
        raise CurveError("a shape needs at least one contour")
    return out


def _signed_areas(contours: Sequence[np.ndarray]) -> list[float]:
    """:func:`~fdstudio.core.curves.signed_area` of each contour in box units, all at once
    (only the sign is used: box units keep a tiny or huge shape's areas from under- or
    overflowing).

    One summation over every contour (``np.add.reduceat``) adds the same terms in
    another order than ``signed_area``'s ``sum``; a contour whose area is within rounding
    of zero (relative to its terms) is summed again as ``signed_area`` sums it, and
    every sign is that of ``signed_area`` on the contour in box units.
    """
    u, o = _box_units(contours)
    if len(contours) == 1:
        return [float(signed_area(u))]
    terms = 0.5 * np.imag(np.conj(u) * u[_next_index(o)])
    areas = np.add.reduceat(terms, o[:-1])
    scale = np.add.reduceat(np.abs(terms), o[:-1])
    out = areas.tolist()
    for j in np.flatnonzero(np.abs(areas) <= 1e-6 * scale).tolist():
        out[j] = float(signed_area(u[o[j] : o[j + 1]]))
    return out


# -- the shape ---------------------------------------------------------------------------


class Features(NamedTuple):
    """What matching compares of each contour, in its shape's box units (docs/math.md §14).

    ``places``: matching places (complex, C); ``areas``: unsigned areas (C); ``forms``:
    normalised forms as spectra (C, 32), see :func:`fdstudio.core.pairing.spectra`.
    """

    places: np.ndarray
    areas: np.ndarray
    forms: np.ndarray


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
        # docs/math.md §1: each contour cleaned (finite, within MAX_COORDINATE, 3 distinct
        # vertices: never of zero extent), refused naming it ("contour j: …")
        self._build(_clean_all(contours), holes)

    def _build(self, cleaned: list[np.ndarray], holes: Sequence[bool] | None) -> None:
        """Set the contours (each as :func:`~fdstudio.core.clean` returns it) in normal
        form: a contour running against its role is reversed, keeping its vertex 0."""
        inside = None
        if holes is None:
            inside, _, unit_area = _nesting(cleaned)
            holes = [len(s) % 2 == 1 for s in inside]
        holes = tuple(bool(h) for h in holes)
        if len(holes) != len(cleaned):
            raise CurveError(f"{len(cleaned)} contours but {len(holes)} hole flags")
        if all(holes):
            raise CurveError("a shape needs at least one outer contour (all are holes)")
        out = []
        for z, h, a in zip(cleaned, holes, _signed_areas(cleaned), strict=True):
            if (a < 0) != h and a != 0:
                z = reverse(z)
            z = np.array(z, dtype=complex)
            z.flags.writeable = False
            out.append(z)
        object.__setattr__(self, "_contours", tuple(out))
        object.__setattr__(self, "_holes", holes)
        object.__setattr__(self, "_cache", {})
        if inside is not None:  # nesting does not depend on direction: keep it
            self._cache["parents"] = _parents(inside, unit_area)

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
        inside, winds, _ = _nesting(cleaned)
        keep = []
        for i, o in enumerate(np.sign(_signed_areas(cleaned)).tolist()):
            o = 1 if o > 0 else -1
            # a point strictly inside z: the winding of the contours around it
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
        o = valid.offsets("offsets", offsets)  # docs/math.md §1: whole numbers (no 1.5)
        z = as_complex(points)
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
            inside, _, unit_area = _nesting(self._contours)
            self._cache["parents"] = _parents(inside, unit_area)
        return self._cache["parents"]

    def box(self) -> tuple[complex, float]:
        """Centre and size (the larger side) of the bounding box of every contour."""
        return _box_of(self.points)

    def _units(self) -> tuple[np.ndarray, np.ndarray]:
        """Every vertex in box units (:meth:`box` centred at 0, its larger side 1) and
        the offsets."""
        if "units" not in self._cache:
            u, o = _box_units(self._contours)
            u.flags.writeable = False
            self._cache["units"] = (u, o)
        return self._cache["units"]

    def _regions(self) -> list[list[int]]:
        """Each contour's region for matching (docs/math.md §14): the contour, then the
        contours directly inside it of the other kind (an outer's holes, a hole's
        islands), subtracted from it."""
        if not any(self._holes):
            return [[j] for j in range(len(self))]
        out = [[j] for j in range(len(self))]
        for c, p in enumerate(self.parents()):
            if p is not None and self._holes[c] != self._holes[p]:
                out[p].append(c)
        return out

    def _features(self) -> Features:
        """Each contour's matching place, area and form, in box units (docs/math.md §14)."""
        if "features" not in self._cache:
            u, o = self._units()
            places = region_places(u, o, self._regions())
            area = np.abs(contour_areas(u, o)[0])
            form = spectra(u, o)
            self._cache["features"] = Features(places, area, form)
        return self._cache["features"]

    def __repr__(self) -> str:
        sizes = ", ".join(f"{z.size}{'h' if h else ''}" for z, h in zip(self._contours,
                                                                       self._holes, strict=True))
        return f"Shape([{sizes}])"


