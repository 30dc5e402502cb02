"""Matching two compound shapes (docs/math.md §14, §16): which contour becomes which
(:func:`match_contours`), where a contour without a partner grows from
(:func:`matching_place`), the vertex budget (:func:`budget`), and the matched pair's
types (:class:`MatchedPair`, :class:`CompoundFrames`).

Everything is compared in *box units* (each shape translated and scaled so that its
bounding box is centred at 0 with its larger side 1): pairs do not change when either
shape is moved or scaled as a whole, and nothing under- or overflows. The geometry is
:mod:`.places` (matching places, clear points), the assignment :mod:`.pairing`.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any, NamedTuple

import numpy as np

from . import valid
from .pairing import assign, form_distance, form_lower, form_matrix
from .pins import _at, _point, _snap
from .places import clear_point
from .shape import MIN_CONTOUR_POINTS, Shape

#: The weights of (place, size, form) in the cost of a pair, for each ``by`` of
#: :func:`match_contours` (docs/math.md §14: ``place + ¼·size + ¼·form``; the crossing
#: check also tries place alone and form alone).
COST_WEIGHTS = {"cost": (1.0, 0.25, 0.25), "place": (1.0, 0.0, 0.0), "form": (0.0, 0.0, 1.0)}

#: An unpaired hole's point lies at least this far inside its outer's partner region
#: (box units of the shape it grows in, docs/math.md §14).
HOLE_CLEARANCE = 0.02

_LOG4 = float(np.log(4.0))

# -- matching ----------------------------------------------------------------------------


def _size_cost(aa: np.ndarray, ab: np.ndarray) -> np.ndarray:
    """``min(|log(area ratio)|, log 4) / log 4`` of every pair, in [0, 1] (a zero area
    against a non-zero one: 1; two zero areas: 0)."""
    with np.errstate(divide="ignore", invalid="ignore"):
        d = np.abs(np.log(aa)[:, None] - np.log(ab)[None, :])
    return np.minimum(np.nan_to_num(d, nan=0.0), _LOG4) / _LOG4


def _base_cost(a: Shape, b: Shape, ia: np.ndarray, ib: np.ndarray, by: str) -> np.ndarray:
    fa, fb = a._features(), b._features()
    wp, ws, _ = COST_WEIGHTS[by]
    base = np.zeros((ia.size, ib.size))
    if wp:
        base += wp * np.abs(fa.places[ia][:, None] - fb.places[ib][None, :])
    if ws:
        base += ws * _size_cost(fa.areas[ia], fb.areas[ib])
    return base


def pair_costs(a: Shape, b: Shape, by: str = "cost") -> np.ndarray:
    """The cost of pairing each contour of A with each of B, (len(A), len(B)), as
    :func:`match_contours` weighs it (every pair computed, allowed or not)."""
    if by not in COST_WEIGHTS:
        raise ValueError(f"by must be one of {', '.join(COST_WEIGHTS)}, got {by!r}")
    ia, ib = np.arange(len(a)), np.arange(len(b))
    out = _base_cost(a, b, ia, ib, by)
    wf = COST_WEIGHTS[by][2]
    if wf:
        out += wf * form_matrix(a._features().forms, b._features().forms)
    return out


def _stage(a: Shape, b: Shape, ia: np.ndarray, ib: np.ndarray, by: str,
           allowed: np.ndarray | None = None) -> list[tuple[int, int]]:
    """The pairs of contours ``ia`` of A with ``ib`` of B at least total cost (each
    contour unpaired costing U = 1, the pairs not ``allowed`` infeasible:
    :func:`fdstudio.core.pairing.assign`)."""
    base = _base_cost(a, b, ia, ib, by)
    wf = COST_WEIGHTS[by][2]
    if wf:
        forms_a, forms_b = a._features().forms[ia], b._features().forms[ib]
        lower = base + wf * form_lower(forms_a, forms_b)

        def exact(r: np.ndarray, c: np.ndarray) -> np.ndarray:
            return base[r, c] + wf * form_distance(forms_a, forms_b, r, c)

        got = assign(lower, exact, allowed,
                     every=lambda: base + wf * form_matrix(forms_a, forms_b))
    else:
        got = assign(base, lambda r, c: base[r, c], allowed,
                     known=np.ones(base.shape, dtype=bool))
    return [(int(ia[r]), int(ib[c])) for r, c in got]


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
    a: Shape, b: Shape, pairs: Sequence[tuple[int | None, int | None]] | None = None,
    by: str = "cost",
) -> list[tuple[int | None, int | None]]:
    """Pair the contours of A with those of B (docs/math.md §14).

    In box units, the cost of pairing contour a of A with contour b of B is

        ``place + ¼·size + ¼·form``

    with ``place = |p_a − p_b|`` (their matching places, :func:`matching_place`),
    ``size = min(|log(area_a / area_b)|, log 4) / log 4`` (in [0, 1]) and ``form`` the
    shape distance of the two contours normalised (32 vertices by arc length, centred,
    unit RMS radius, best start shift; in [0, 2]). Leaving a contour unpaired costs
    U = 1, so a pair is kept only where it costs less than 2. Outers pair with outers
    first; then, for each pair of outers, the holes of one with the holes of the other
    (a hole pairs only with a hole whose outer — innermost containing contour — is its
    own outer's partner; the holes of an unpaired outer stay unpaired). Each stage is
    one least-cost assignment (:func:`fdstudio.core.pairing.assign`,
    ``scipy.optimize.linear_sum_assignment``) with the pairs that are not allowed
    infeasible, so they do not steer the others; the form term is computed only for
    the pairs the assignment may take.

    Parameters
    ----------
    a, b : the two shapes.
    pairs : pairs the user fixed, ``(i, j)``, ``(i, None)`` (contour i of A has no
        partner) or ``(None, j)``; the other contours are matched automatically.
    by : ``"cost"`` (the cost above), ``"place"`` (``place`` alone) or ``"form"``
        (``form`` alone): the pairings the crossing check compares.

    Returns
    -------
    list of ``(i or None, j or None)``: every contour of A once, in order (with its partner
    or None), then the contours of B left without a partner. A contour without a partner
    morphs to or from a point (:func:`matching_place`).
    """
    valid.instance("a", a, Shape, "a Shape")
    valid.instance("b", b, Shape, "a Shape")
    valid.index_pairs("pairs", pairs)  # docs/math.md §1: whole numbers (no bools) or None
    if by not in COST_WEIGHTS:
        raise ValueError(f"by must be one of {', '.join(COST_WEIGHTS)}, got {by!r}")
    fixed = _check_pairs(a, b, pairs or [])
    partner_a: dict[int, int | None] = {}
    partner_b: dict[int, int | None] = {}
    for i, j in fixed:
        if i is not None:
            partner_a[i] = j
        if j is not None:
            partner_b[j] = i

    def take(found: list[tuple[int, int]]) -> None:
        for i, j in found:
            partner_a[i] = j
            partner_b[j] = i

    ia = np.array([i for i in range(len(a)) if not a.holes[i] and i not in partner_a],
                  dtype=np.int64)
    ib = np.array([j for j in range(len(b)) if not b.holes[j] and j not in partner_b],
                  dtype=np.int64)
    if ia.size and ib.size:
        take(_stage(a, b, ia, ib, by))
    if any(a.holes) and any(b.holes):
        # a hole pairs only with a hole whose outer is its own outer's partner: one
        # assignment of every free hole, the other pairs infeasible
        pa, pb = a.parents(), b.parents()
        ia = np.array([i for i in range(len(a)) if a.holes[i] and i not in partner_a],
                      dtype=np.int64)
        ib = np.array([j for j in range(len(b)) if b.holes[j] and j not in partner_b],
                      dtype=np.int64)
        if ia.size and ib.size:
            want = np.array([-2 if (q := pa[i]) is None or partner_a.get(q) is None
                             else partner_a[q] for i in ia.tolist()], dtype=np.int64)
            have = np.array([-1 if (q := pb[j]) is None else q for j in ib.tolist()],
                            dtype=np.int64)
            allowed = want[:, None] == have[None, :]
            rows, cols = np.nonzero(allowed.any(axis=1))[0], np.nonzero(allowed.any(axis=0))[0]
            if rows.size:
                take(_stage(a, b, ia[rows], ib[cols], by, allowed[np.ix_(rows, cols)]))
    out: list[tuple[int | None, int | None]] = [(i, partner_a.get(i)) for i in range(len(a))]
    out += [(None, j) for j in range(len(b)) if partner_b.get(j) is None]
    return out


def _carry(p: complex, dst: Shape, partner: int | None) -> complex:
    """Point ``p`` (box units) in ``dst``'s plane; with ``partner``, moved into that
    contour's region of ``dst`` at least :data:`HOLE_CLEARANCE` from every edge (the
    nearest such point), or to the region's own matching place where none has it."""
    if partner is not None:
        u, o = dst._units()
        q = clear_point(u, o, dst._regions()[partner], p, HOLE_CLEARANCE)
        p = dst._features().places[partner] if q is None else q
    centre, size = dst.box()
    return complex(p * size + centre)


def matching_place(src: Shape, i: int, dst: Shape, parent_partner: int | None) -> complex:
    """Where contour ``i`` of ``src`` grows from or shrinks to in ``dst`` (docs/math.md §14).

    The contour's matching place — the pole of inaccessibility of its region (its
    interior minus its holes) to 1% of the box, among the points within that 1% of the
    best the one nearest the region's area centroid
    (:func:`fdstudio.core.places.region_places`) — carried from ``src``'s box to
    ``dst``'s box (the same place in box units). For a hole whose outer has a partner in
    ``dst`` (``parent_partner``), the point is kept inside that partner's region (its
    interior minus its holes) at least 2% of ``dst``'s box from every edge: the nearest
    such point where the carried one is not, and the region's own matching place where
    no point has that clearance. An outer (or a hole whose outer has no partner) grows
    at its carried place.
    """
    p = complex(src._features().places[i])
    return _carry(p, dst, parent_partner if src.holes[i] else None)


def carried_place(p: complex, src: Shape, dst: Shape, parent_partner: int | None,
                  hole: bool) -> complex:
    """Point ``p`` of ``src``'s plane carried into ``dst``'s box as :func:`matching_place`
    carries a place (a ``hole`` kept inside ``parent_partner``'s region, 2% clear)."""
    centre, size = src.box()
    return _carry((p - centre) / size, dst, parent_partner if hole else None)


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
    the :func:`fdstudio.core.interpolate` keywords (``mode`` included) that pair chose;
    :func:`fdstudio.core.matched.settings_frames` reproduces the frames from them bit for
    bit. On the paper's clock ``interpolate(z0[j], zq[j], Q, **settings[j])`` is pair j's
    columns, except where they say ``"holes": "relative"`` (holes riding with their
    outer, docs/math.md §14); with several pairs, ``pacing`` and ``area`` in them are the
    whole shape's clock and area ramp (docs/math.md §21,
    :func:`fdstudio.core.matched.split_clock`).
    """

    frames: np.ndarray
    offsets: np.ndarray
    holes: tuple[bool, ...]
    settings: tuple[dict[str, Any], ...] | None = None


def _offsets(ns) -> np.ndarray:
    return np.concatenate(([0], np.cumsum(ns))).astype(np.int64)


