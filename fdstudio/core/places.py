"""Points inside contours' regions, in box units (docs/math.md §14).

Three questions the matching of compound shapes asks, each answered for many contours at
once on a shape's vertices in *box units* (its bounding box centred at 0, its larger side
1, so every tolerance here is a fraction of the box and no quantity under- or overflows):

- :func:`interior_points`: a point strictly inside each contour (at least
  :data:`NEST_CLEARANCE` from its edges, never a vertex), to decide nesting;
- :func:`region_places`: each region's *matching place* — its pole of inaccessibility
  (the point farthest from its edges) to :data:`PLACE_TOLERANCE`, and among the points
  within that tolerance of the best the one nearest the region's area centroid;
- :func:`clear_point`: the point of a region nearest a given one that lies at least a
  clearance from every edge (where a vanishing hole shrinks to).

A *region* is a contour's interior (non-zero winding) minus the interiors of the contours
subtracted from it (an outer's holes). Distances and windings are numpy on every edge at
once; the pole itself, the erosion and the nearest point are shapely's (GEOS
``MaximumInscribedCircle``, ``buffer``, ``shortest_line``), called only for the regions
where the area centroid does not already answer.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
import shapely

__all__ = ["NEST_CLEARANCE", "PLACE_TOLERANCE", "interior_points", "region_places",
           "clear_point", "edge_queries"]

#: A nesting point's least distance from its contour's edges (box units).
NEST_CLEARANCE = 1e-9

#: The matching place is the pole of inaccessibility to this much (box units): the
#: points whose distance from the edges is within it of the best are all poles.
PLACE_TOLERANCE = 0.01

#: GEOS's search (``maximum_inscribed_circle``) stops when no cell can beat the best
#: found by more than this: the pole found to the place tolerance.
_MIC_TOLERANCE = PLACE_TOLERANCE

#: Segments a quarter circle of ``shapely.buffer``: its arcs are chords, whose points lie
#: closer to the edges than the radius by at most ``1 − cos(π / (4·16))`` of it
_QUAD_SEGS = 16
_CHORD = 1.0 / np.cos(np.pi / (4 * _QUAD_SEGS))


def _next_index(o: np.ndarray) -> np.ndarray:
    nxt = np.arange(1, int(o[-1]) + 1)
    nxt[o[1:] - 1] = o[:-1]
    return nxt


def edge_queries(u: np.ndarray, o: np.ndarray, points: np.ndarray,
                 groups: Sequence[Sequence[int]]) -> tuple[np.ndarray, np.ndarray]:
    """Distances and winding numbers of query points against groups of contours
    (:func:`edge_nearest`'s first two)."""
    dist, wind, _ = edge_nearest(u, o, points, groups)
    return dist, wind


def edge_nearest(u: np.ndarray, o: np.ndarray, points: np.ndarray,
                 groups: Sequence[Sequence[int]]
                 ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Distances, winding numbers and nearest edge points of query points against
    groups of contours.

    Parameters
    ----------
    u, o : every contour's vertices, concatenated, and the offsets (C + 1).
    points : one complex point per query.
    groups : per query, the contours it is measured against (each at least one).

    Returns
    -------
    ``dist`` (per query: the least distance from its point to an edge of its contours),
    ``wind`` (per query and contour of its group, in that order flattened: the winding
    number of the contour around the point, by the crossing rule) and ``nearest`` (per
    query: the point of its contours' edges at that least distance, the first one).
    """
    sizes = np.diff(o)
    qk = np.repeat(np.arange(len(groups)), [len(g) for g in groups])
    qc = np.fromiter((c for g in groups for c in g), dtype=np.int64, count=qk.size)
    n = sizes[qc]
    gstart = np.concatenate(([0], np.cumsum(n)[:-1]))
    idx = np.repeat(o[:-1][qc] - gstart, n) + np.arange(int(n.sum()))
    a = u[idx]
    b = u[_next_index(o)[idx]]
    p = np.repeat(np.asarray(points, dtype=complex)[qk], n)
    ab = b - a
    ap = p - a
    len2 = ab.real * ab.real + ab.imag * ab.imag
    t = np.clip((ap.real * ab.real + ap.imag * ab.imag) / np.where(len2 > 0, len2, 1.0),
                0.0, 1.0)
    foot = a + t * ab
    d = np.abs(p - foot)
    left = ab.real * ap.imag - ap.real * ab.imag
    up = (a.imag <= p.imag) & (b.imag > p.imag) & (left > 0)
    down = (b.imag <= p.imag) & (a.imag > p.imag) & (left < 0)
    wind = np.add.reduceat(up.astype(np.int64) - down, gstart)
    dmin = np.minimum.reduceat(d, gstart)
    kstart = np.concatenate(([0], np.cumsum([len(g) for g in groups])[:-1]))
    dist = np.minimum.reduceat(dmin, kstart)
    # each query's segments are contiguous: its first segment at the least distance
    # (none for a NaN point: its nearest point is NaN)
    total = d.size
    key = np.where(d == dist[np.repeat(qk, n)], np.arange(total), total)
    first = np.minimum.reduceat(key, gstart[kstart])
    nearest = np.where(first < total, foot[np.minimum(first, total - 1)], np.nan + 0j)
    return dist, wind, nearest


def _moments(u: np.ndarray, o: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Signed area and first moment (area × centroid) of each contour."""
    zn = u[_next_index(o)]
    cr = u.real * zn.imag - u.imag * zn.real
    return np.add.reduceat(cr, o[:-1]) / 2, np.add.reduceat((u + zn) * cr, o[:-1]) / 6


def _rings(u: np.ndarray, o: np.ndarray, contours: Sequence[int]) -> np.ndarray:
    """shapely linear rings of some contours."""
    which = np.asarray(contours, dtype=np.int64)
    sizes = np.diff(o)[which]
    start = np.concatenate(([0], np.cumsum(sizes)[:-1]))
    idx = np.repeat(o[:-1][which] - start, sizes) + np.arange(int(sizes.sum()))
    xy = np.column_stack((u.real[idx], u.imag[idx]))
    return shapely.linearrings(xy, indices=np.repeat(np.arange(which.size), sizes))


def _polygons(u: np.ndarray, o: np.ndarray, groups: Sequence[Sequence[int]]) -> np.ndarray:
    """One shapely polygon per group: its first contour the shell, the others holes."""
    flat = [c for g in groups for c in g]
    rings = _rings(u, o, flat)
    return shapely.polygons(rings, indices=np.repeat(np.arange(len(groups)),
                                                     [len(g) for g in groups]))


def _inside(wind: np.ndarray, groups: Sequence[Sequence[int]]) -> np.ndarray:
    """Whether each query's point lies in its region: inside the first contour of its
    group (winding ≠ 0), inside none of the others."""
    counts = np.array([len(g) for g in groups])
    start = np.concatenate(([0], np.cumsum(counts)[:-1]))
    own = wind[start] != 0
    other = wind != 0
    other[start] = False
    return own & ~np.logical_or.reduceat(other, start)


def interior_points(u: np.ndarray, o: np.ndarray) -> np.ndarray:
    """A point strictly inside each contour (alone), for nesting (docs/math.md §14).

    The contour's area centroid where it lies inside at least 1e-3 of the contour's own
    size from every edge (most contours), else the centre of its largest inscribed
    circle (GEOS, to 1% of its size) when that is at least :data:`NEST_CLEARANCE` from
    every edge and inside by the winding rule. A contour with no such point (zero area)
    takes the mean of its vertices. None of this depends on where the contour starts
    or which way it runs, beyond rounding.
    """
    c = o.size - 1
    area, mom = _moments(u, o)
    mean = np.add.reduceat(u, o[:-1]) / np.diff(o)
    cen = np.where(area != 0, mom / np.where(area != 0, area, 1.0), mean)
    lo_x, hi_x = np.minimum.reduceat(u.real, o[:-1]), np.maximum.reduceat(u.real, o[:-1])
    lo_y, hi_y = np.minimum.reduceat(u.imag, o[:-1]), np.maximum.reduceat(u.imag, o[:-1])
    own = np.maximum(hi_x - lo_x, hi_y - lo_y)
    groups = [[j] for j in range(c)]
    dist, wind = edge_queries(u, o, cen, groups)
    ok = (wind != 0) & (dist >= np.maximum(1e-3 * own, NEST_CLEARANCE))
    out = cen.copy()
    bad = np.flatnonzero(~ok)
    if bad.size:
        polys = _polygons(u, o, [[int(j)] for j in bad])
        mic = shapely.maximum_inscribed_circle(polys, 0.01 * own[bad])
        xy = shapely.get_coordinates(shapely.get_point(mic, 0))
        centre = xy[:, 0] + 1j * xy[:, 1]
        d2, w2 = edge_queries(u, o, centre, [[int(j)] for j in bad])
        good = (w2 != 0) & (d2 >= NEST_CLEARANCE)
        fallback = np.where((wind[bad] != 0) & (dist[bad] > 0), cen[bad], mean[bad])
        out[bad] = np.where(good, centre, fallback)
    return out


def _pole_bound(u: np.ndarray, o: np.ndarray, which: np.ndarray, origin: np.ndarray
                ) -> np.ndarray:
    """An upper bound of the largest distance from its edges of a point inside each of
    contours ``which``: a disc of that radius fits in the contour's bounding box, and
    in its area, which is at most the sum of the unsigned triangles of the fan from
    ``origin`` (a point of non-zero winding lies in one of them, however the contour
    crosses itself)."""
    lo_x = np.minimum.reduceat(u.real, o[:-1])[which]
    hi_x = np.maximum.reduceat(u.real, o[:-1])[which]
    lo_y = np.minimum.reduceat(u.imag, o[:-1])[which]
    hi_y = np.maximum.reduceat(u.imag, o[:-1])[which]
    sizes = np.diff(o)[which]
    start = np.concatenate(([0], np.cumsum(sizes)[:-1]))
    idx = np.repeat(o[:-1][which] - start, sizes) + np.arange(int(sizes.sum()))
    at = np.repeat(origin, sizes)
    w, wn = u[idx] - at, u[_next_index(o)[idx]] - at
    fan = np.add.reduceat(np.abs(w.real * wn.imag - w.imag * wn.real), start) / 2
    return np.minimum(np.minimum(hi_x - lo_x, hi_y - lo_y) / 2, np.sqrt(fan / np.pi))


def region_places(u: np.ndarray, o: np.ndarray, groups: Sequence[Sequence[int]],
                  tolerance: float = PLACE_TOLERANCE) -> np.ndarray:
    """The matching place of each region (docs/math.md §14), in box units.

    ``groups[r]`` is region r: a contour, then the contours subtracted from it. Its
    pole of inaccessibility is found to ``tolerance``: a point at distance d̂ from the
    region's edges, the largest distance d* being at most d̂ + tolerance. The place is
    the point of the set P of points at least ``max(d̂ − tolerance, d̂ / 2)`` from the
    edges (within the tolerance of the best found, so at least d* − 2·tolerance) nearest
    the region's area centroid. So for a convex or symmetric region whose centroid is
    nearly a pole the place *is* the centroid; for a ring, a C or an L it is the nearest
    point of P. ``d̂ / 2`` keeps the place off the outline of regions thinner than the
    tolerance.

    The centroid is checked first against an upper bound of d* (:func:`_pole_bound`):
    where its distance is at least ``max(bound − tolerance, bound / 2)`` it is the place
    whatever d̂ would be, with no search (most contours). The others get d̂ from GEOS's
    maximum inscribed circle (``shapely.maximum_inscribed_circle`` with the tolerance:
    its search stops when no cell can beat the best found by more than that), P as the
    region eroded by the threshold (``shapely.buffer``, its arcs' chords kept outside the
    threshold) and the nearest point of P by ``shapely.shortest_line``; where that fails
    (an invalid region GEOS cannot erode) the place is the circle's centre.
    """
    area, mom = _moments(u, o)
    first = np.array([g[0] for g in groups], dtype=np.int64)
    ra = np.array([area[g[0]] - sum(np.sign(area[g[0]]) * abs(area[c]) for c in g[1:])
                   if len(g) > 1 else area[g[0]] for g in groups])
    rm = np.array([mom[g[0]] - sum(np.sign(area[g[0]]) * np.sign(area[c]) * mom[c]
                                   for c in g[1:]) if len(g) > 1 else mom[g[0]]
                   for g in groups])
    own_cen = np.where(area[first] != 0, mom[first] / np.where(area[first] != 0,
                                                              area[first], 1.0),
                       (np.add.reduceat(u, o[:-1]) / np.diff(o))[first])
    cen = np.where(ra * area[first] > 0, rm / np.where(ra != 0, ra, 1.0), own_cen)
    bound = _pole_bound(u, o, first, own_cen)
    dist, wind = edge_queries(u, o, cen, groups)
    inside = _inside(wind, groups)
    out = cen.copy()
    hard = np.flatnonzero(~(inside & (dist >= np.maximum(bound - tolerance, bound / 2))))
    if not hard.size:
        return out
    sub = [groups[int(r)] for r in hard]
    polys = _polygons(u, o, sub)
    mic = shapely.maximum_inscribed_circle(polys, _MIC_TOLERANCE)
    d = shapely.length(mic)
    xy = shapely.get_coordinates(shapely.get_point(mic, 0))
    pole = xy[:, 0] + 1j * xy[:, 1]
    threshold = np.maximum(d - tolerance, d / 2)
    near = inside[hard] & (dist[hard] >= threshold)
    out[hard] = np.where(near, cen[hard], pole)
    far = np.flatnonzero(~near)
    if far.size:
        at = _nearest_clear(u, o, [sub[int(k)] for k in far], polys[far], threshold[far],
                            cen[hard][far])
        out[hard[far]] = np.where(np.isfinite(at), at, pole[far])
    return out


def _nearest_clear(u: np.ndarray, o: np.ndarray, groups: Sequence[Sequence[int]],
                   polys: np.ndarray, clearance: np.ndarray, points: np.ndarray
                   ) -> np.ndarray:
    """For each region, its point nearest ``points`` with at least ``clearance`` to its
    edges (NaN where there is none, or GEOS fails).

    First the point straight across the nearest edge point b, at ``r + clearance`` from
    a point outside the region (r its distance to the edges) or ``clearance − r`` from
    one inside too near them: no point of the set is nearer (a path from outside crosses
    an edge at least r away and is then at least the clearance long; inside, the
    distance to the edges changes no faster than the position), so where it has the
    clearance it is the answer. Elsewhere, the nearest point of the region eroded by
    the clearance (``shapely.buffer`` and ``shortest_line``).
    """
    dist, wind, b = edge_nearest(u, o, points, groups)
    inside = _inside(wind, groups)
    want = clearance * (1 + 1e-9)
    with np.errstate(invalid="ignore", divide="ignore"):
        step = np.where(inside, want - dist, dist + want) / np.where(dist > 0, dist, 1.0)
    q = points + np.where(inside, points - b, b - points) * step
    got, wq, _ = edge_nearest(u, o, q, groups)
    ok = (dist > 0) & _inside(wq, groups) & (got >= clearance)
    out = np.where(ok, q, np.nan + 0j)
    rest = np.flatnonzero(~ok)
    if rest.size:
        out[rest] = _eroded_nearest(polys[rest], clearance[rest], points[rest])
        got, wr, _ = edge_nearest(u, o, out[rest], [groups[int(k)] for k in rest])
        bad = ~(_inside(wr, [groups[int(k)] for k in rest]) & (got >= clearance[rest]))
        out[rest[bad]] = np.nan
    return out


def _eroded_nearest(polys: np.ndarray, clearance: np.ndarray, points: np.ndarray
                    ) -> np.ndarray:
    """For each polygon, its point nearest ``points`` with at least ``clearance`` to its
    edges by GEOS (NaN where there is none, or GEOS fails)."""
    out = np.full(len(polys), np.nan + 0j)
    try:
        eroded = shapely.buffer(polys, -clearance * _CHORD, quad_segs=_QUAD_SEGS)
    except shapely.errors.GEOSException:  # an invalid region GEOS cannot erode
        return out
    empty = shapely.is_empty(eroded)
    keep = np.flatnonzero(~empty)
    if keep.size:
        line = shapely.shortest_line(eroded[keep], shapely.points(points[keep].real,
                                                                  points[keep].imag))
        xy = shapely.get_coordinates(shapely.get_point(line, 0))
        out[keep] = xy[:, 0] + 1j * xy[:, 1]
    return out


def clear_point(u: np.ndarray, o: np.ndarray, group: Sequence[int], p: complex,
                clearance: float) -> complex | None:
    """The point of region ``group`` (a contour, then those subtracted from it) nearest
    ``p`` that lies inside it at least ``clearance`` from every edge: ``p`` itself where
    it does, else the nearest point of the region eroded by ``clearance``
    (:func:`_nearest_clear`); None where the region has no such point."""
    dist, wind = edge_queries(u, o, np.array([p]), [group])
    if _inside(wind, [group])[0] and dist[0] >= clearance:
        return complex(p)
    q = _nearest_clear(u, o, [group], _polygons(u, o, [group]), np.array([clearance]),
                       np.array([p], dtype=complex))[0]
    return complex(q) if np.isfinite(q) else None
