"""Matching places and nesting points (docs/math.md §14): the pole of inaccessibility of
each contour's region, where an unpaired contour grows or shrinks, and the point strictly
inside each contour that decides nesting."""

from __future__ import annotations

import numpy as np
import pytest
import shapely

from fdstudio.core import circle, resample, reverse
from fdstudio.core.compound import (
    Shape,
    _winding,
    interpolate_shapes,
    match_contours,
    match_shapes,
)
from fdstudio.core.matching import HOLE_CLEARANCE, matching_place
from fdstudio.core.places import (
    NEST_CLEARANCE,
    PLACE_TOLERANCE,
    edge_queries,
    interior_points,
    region_places,
)


def poly(*xy, n=None):
    z = np.array([complex(x, y) for x, y in xy])
    return z if n is None else resample(z, n)


def square(x0, y0, x1, y1, n=64):
    return poly((x0, y0), (x1, y0), (x1, y1), (x0, y1), n=n)


def ring_of(cx, cy, r, n=48):
    return reverse(cx + 1j * cy + circle(n, r))  # clockwise: a hole


def edge_distance(contours, p):
    """Least distance from p to any edge of the contours."""
    best = np.inf
    for z in contours:
        a, b = z, np.roll(z, -1)
        t = np.clip(((p - a) * np.conj(b - a)).real / np.abs(b - a) ** 2, 0, 1)
        best = min(best, float(np.abs(p - (a + t * (b - a))).min()))
    return best


def filled(contours, p):
    return sum(int(_winding(np.array([p]), z)[0]) for z in contours) != 0


def grid(contours, step):
    """Points of a grid over the filled region (one contour, or an outer and its holes)
    and their distances from the edges (shapely, independent of the code tested)."""
    pts = np.concatenate(contours)
    x, y = np.meshgrid(np.arange(pts.real.min(), pts.real.max(), step),
                       np.arange(pts.imag.min(), pts.imag.max(), step))
    x, y = x.ravel(), y.ravel()
    region = shapely.Polygon(np.column_stack((contours[0].real, contours[0].imag)),
                             [np.column_stack((z.real, z.imag)) for z in contours[1:]])
    inside = shapely.contains_xy(region, x, y)
    q = x[inside] + 1j * y[inside]
    return q, shapely.distance(region.boundary, shapely.points(q.real, q.imag))


L_SHAPE = poly((0, 0), (10, 0), (10, 5), (5, 5), (5, 10), (0, 10), n=120)


# -- the hole that vanishes into an L (issue 23, item 2) ---------------------------------


def test_hole_into_L_shrinks_strictly_inside_the_L():
    a = Shape([square(0, 0, 10, 10, 80), ring_of(8, 8, 1.0)], [False, True])
    b = Shape.single(L_SHAPE)
    m = match_shapes(a, b)
    assert m.pairs == ((0, 0), (1, None))
    p = m.zq[1][0]
    assert np.all(m.zq[1] == p)
    box = b.box()[1]
    assert filled(b.contours, p)
    assert edge_distance(b.contours, p) >= HOLE_CLEARANCE * box == pytest.approx(0.2)
    # the frames: the hole's last frame is that point, inside the L (not its edge (8, 5))
    frames = interpolate_shapes(a, b, 10, "linear")
    last = frames.frames[-1, frames.offsets[1] : frames.offsets[2]]
    np.testing.assert_array_equal(last, np.full(last.size, p))
    assert abs(p - (8 + 5j)) > 0.1
    # and back: the L's partner grows the hole from the same kind of point
    back = match_shapes(b, a)
    q = back.z0[1][0]
    assert filled(b.contours, q) and edge_distance(b.contours, q) >= 0.2


def test_unpaired_hole_in_a_thin_partner_takes_the_partners_pole():
    # the partner is a bar 1% of the box wide: no point is 2% clear of its edges
    a = Shape([square(0, 0, 10, 10, 64), ring_of(7, 5, 1.0)], [False, True])
    bar = square(0, 0, 0.1, 10, 64)
    b = Shape.single(bar)
    p = matching_place(a, 1, b, 0)
    assert filled(b.contours, p)
    d = edge_distance(b.contours, p)
    assert 0 < d <= 0.05 + 1e-12
    assert d >= 0.05 - PLACE_TOLERANCE * b.box()[1]  # the bar's pole: its mid-line
    assert p == pytest.approx(b._features().places[0] * b.box()[1] + b.box()[0])


def test_unpaired_hole_keeps_clear_of_the_partners_other_holes():
    # the carried place falls inside one of the partner's holes: it moves out of it
    a = Shape([square(0, 0, 10, 10, 64), ring_of(3, 3, 1.0), ring_of(7, 7, 1.0)],
              [False, True, True])
    b = Shape([square(0, 0, 10, 10, 64), ring_of(7, 7, 2.0)], [False, True])
    pairs = match_contours(a, b)
    assert (1, None) in pairs
    assert (2, 1) in pairs
    grown = Shape([square(0, 0, 10, 10, 64), ring_of(3, 3, 2.5)], [False, True])
    p = matching_place(a, 2, grown, 0)  # a's hole at (7, 7) carried into grown, not paired
    assert filled(grown.contours, p)
    assert edge_distance(grown.contours, p) >= 0.2
    p = matching_place(a, 1, grown, 0)  # carried to (3, 3): inside grown's hole
    assert abs(p - (3 + 3j)) > 2.5 and filled(grown.contours, p)
    assert edge_distance(grown.contours, p) >= 0.2


def test_unpaired_outer_grows_at_its_carried_place():
    a = Shape([square(0, 0, 4, 4, 32), square(6, 0, 10, 4, 32)], [False, False])
    b = Shape.single(square(0, 0, 4, 4, 32) * 2)
    m = match_shapes(a, b)
    assert m.pairs == ((0, 0), (1, None))
    ca, sa = a.box()
    cb, sb = b.box()
    assert m.zq[1][0] == pytest.approx((8 + 2j - ca) / sa * sb + cb)


# -- the places themselves --------------------------------------------------------------


def test_convex_places_are_their_centroids():
    s = Shape([circle(64, 1.0), 5 + circle(64, 2.0), 12 + 3j + square(0, 0, 2, 1, 40)],
              [False] * 3)
    centre, size = s.box()
    for j, z in enumerate(s.contours):
        g = shapely.centroid(shapely.Polygon(np.column_stack((z.real, z.imag))))
        want = (complex(g.x, g.y) - centre) / size
        assert s._features().places[j] == pytest.approx(want, abs=1e-12)


@pytest.mark.parametrize("rotation", [0.0, 0.7, 2.0])
def test_L_place_is_the_pole_nearest_the_centroid(rotation):
    turn = np.exp(1j * rotation)
    z = L_SHAPE * turn + (3 - 2j)
    s = Shape.single(z)
    centre, size = s.box()
    tol = PLACE_TOLERANCE * size
    p = s._features().places[0] * size + centre
    assert filled([z], p)
    q, d = grid([z], 0.02)
    best = d.max()  # within 0.015 of the true best (half a cell's diagonal)
    assert best == pytest.approx(5 * np.sqrt(2) / (1 + np.sqrt(2)), abs=0.015)
    # the pole found to the tolerance, the place within the tolerance of it
    assert edge_distance([z], p) >= best - 2 * tol
    # among the points within the tolerance of the best found, the one nearest the
    # centroid: no grid point surely in that set (within tol − 0.02 of the grid's best,
    # which is within 0.015 of the true best) is nearer it, to the grid's resolution
    cen = (25 / 6 + 25j / 6) * turn + (3 - 2j)  # the L's area centroid
    rival = np.abs(q[d >= best - tol + 0.02] - cen).min()
    assert abs(p - cen) <= rival + 0.02
    # on the diagonal from the notch's corner, about (3, 3) of the upright L
    assert abs(p - cen) == pytest.approx(abs((3 + 3j) - 25 / 6 * (1 + 1j)), abs=0.15)


def test_ring_place_lies_in_the_ring_not_its_hole():
    s = Shape([circle(128, 3.0), ring_of(0, 0, 2.0, 96)], [False, True])
    centre, size = s.box()
    p = s._features().places[0] * size + centre
    assert 2.0 < abs(p) < 3.0
    # the pole (d* = 0.5) found to the tolerance, the place within it of the best found
    assert edge_distance(s.contours, p) >= 0.5 - 2 * PLACE_TOLERANCE * size
    # the hole's own place is its middle
    assert s._features().places[1] * size + centre == pytest.approx(0, abs=1e-9)


def test_thin_contours_get_a_place_off_their_outline():
    sliver = poly((0, 0), (10, 0), (10, 0.02), (0, 0.02), n=64)  # 0.2% of its box thick
    s = Shape([square(-1, -5, 11, 5, 64), sliver * 1 + 2j], [False, False])
    centre, size = s.box()
    z = s.contours[1]
    p = s._features().places[1] * size + centre
    assert filled([z], p) and edge_distance([z], p) > 0.004


def test_places_agree_with_edge_queries_and_region_holes():
    # an outer with two holes: its place is in the outer minus the holes
    s = Shape([square(0, 0, 10, 4, 80), ring_of(2.5, 2, 1.8), ring_of(7.5, 2, 1.8)],
              [False, True, True])
    u, o = s._units()
    got = region_places(u, o, s._regions())
    np.testing.assert_array_equal(got, s._features().places)
    dist, wind = edge_queries(u, o, got[:1], [s._regions()[0]])
    assert wind[0] != 0 and np.all(wind[1:] == 0)
    assert dist[0] > 0


# -- nesting by a point strictly inside ------------------------------------------------


def flush(side):
    """A D-shaped contour flush with the line x = 0, bulging to ``side`` (±1): 40 of its
    46 vertices lie on that line."""
    edge = [(0.0, y) for y in np.linspace(3, 1, 40)]
    bulge = [(0.8, 1.0), (1.4, 1.3), (1.6, 2.0), (1.4, 2.7), (0.8, 3.0), (0.3, 3.0)]
    return poly(*edge, *[(side * x, y) for x, y in bulge])


def flush_hole():
    """A hole flush with the right edge (x = 4) of the square [0, 4]²: a point on that
    edge has winding number 0 about the square by the crossing rule."""
    return 4 + flush(-1)


def flush_island():
    """A contour outside the square touching its left edge (x = 0) along a segment: a
    point on that edge has winding number 1 about the square."""
    return flush(-1)


@pytest.mark.parametrize("flip", [False, True])
def test_touching_contours_nest_the_same_for_every_start_vertex(flip):
    outer = square(0, 0, 4, 4, 64)
    for s0 in range(0, outer.size, 7):
        o = np.roll(outer, s0)
        o = reverse(o) if flip else o
        for s1 in range(46):
            for way in (1, -1):
                h = np.roll(flush_hole(), s1)[::way]
                s = Shape.from_contours([o, h], "evenodd")
                assert s.holes == (False, True), (s0, s1, way)
                assert s.parents() == (None, 0)
                i = np.roll(flush_island(), s1)[::way]
                s = Shape.from_contours([o, i], "evenodd")
                assert s.holes == (False, False), (s0, s1, way)
                assert s.parents() == (None, None)
        # non-zero: the hole running against the outer bounds the fill; with it, none
        h = flush_hole()
        against = h if signed_area_sign(h) == -signed_area_sign(o) else reverse(h)
        assert Shape.from_contours([o, against], "nonzero").holes == (False, True)
        assert len(Shape.from_contours([o, reverse(against)], "nonzero")) == 1


def signed_area_sign(z):
    return np.sign(np.imag(np.conj(z) * np.roll(z, -1)).sum())


def test_interior_points_are_strictly_inside_and_never_a_vertex():
    cs = [square(0, 0, 4, 4, 64), flush_hole(), L_SHAPE + 10,
          poly((20, 0), (30, 0), (30, 1), (21, 1), (21, 9), (30, 9), (30, 10), (20, 10))]
    s = Shape(cs, [False, True, False, False])
    u, o = s._units()
    pts = interior_points(u, o)
    dist, wind = edge_queries(u, o, pts, [[j] for j in range(len(s))])
    assert np.all(wind != 0)
    assert np.all(dist >= NEST_CLEARANCE)
    for j in range(len(s)):
        assert np.min(np.abs(u[o[j] : o[j + 1]] - pts[j])) > 0


@pytest.mark.parametrize("scale", [1e-200, 1e-6, 1.0, 1e6, 1e14])
def test_nesting_and_orientation_are_scale_free(scale):
    cs = [square(0, 0, 4, 4, 64), flush_hole(), ring_of(2.8, 2, 0.5)[::-1]]
    want = Shape.from_contours(cs, "evenodd")
    s = Shape.from_contours([z * scale for z in cs], "evenodd")
    assert s.holes == want.holes == (False, True, True)
    assert s.parents() == want.parents()
    for z, h in zip(s.contours, s.holes, strict=True):
        w = (z - z.mean()) / scale
        area = 0.5 * np.imag(np.conj(w) * np.roll(w, -1)).sum()
        assert (area < 0) == h


def test_a_hole_absent_from_later_keys_stays_inside_every_partner():
    from fdstudio.core.keyframes import match_chain

    a = Shape([square(0, 0, 10, 10, 80), ring_of(8, 8, 1.0)], [False, True])
    l1 = Shape.single(L_SHAPE)
    # the next key: an L of thinner arms (4 wide), so the point carried from key 1 (2%
    # inside one of the first L's arms, at x or y = 4.8) falls into its notch
    l2 = Shape.single(poly((0, 0), (10, 0), (10, 4), (4, 4), (4, 10), (0, 10), n=120))
    chain = match_chain([a, l1, l2])
    track = chain.track_of(0)[1]
    carried = chain.polygons(1)[track][0]
    assert not filled(l2.contours, (carried - l1.box()[0]) / l1.box()[1] * l2.box()[1]
                      + l2.box()[0])
    for k, key in ((1, l1), (2, l2)):
        z = chain.polygons(k)[track]
        assert np.all(z == z[0])
        p = z[0]
        assert filled(key.contours, p), k
        assert edge_distance(key.contours, p) >= HOLE_CLEARANCE * key.box()[1], k
