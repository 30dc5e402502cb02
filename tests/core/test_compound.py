"""Compound shapes: normal form, filled area, matching, budget, pins, modes
(docs/math.md §14, §16)."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from fdstudio.core import (
    MODES,
    CurveError,
    circle,
    descriptors,
    frequencies,
    interpolate,
    match_pair,
    preset,
    progress,
    resample,
    reverse,
    signed_area,
)
from fdstudio.core.auto_pairs import WINDOWS, _staggered
from fdstudio.core.compound import (
    Shape,
    _winding,
    budget,
    choose_matched,
    choose_shapes,
    compound_perimeters,
    compound_quality,
    contour_areas,
    crossings,
    filled_areas,
    interpolate_matched,
    interpolate_shapes,
    match_contours,
    match_shapes,
    pin_resample,
)
from fdstudio.core.matched import settings_frames, split_clock
from fdstudio.core.quality import perimeters, self_intersections, sequence_score
from fdstudio.core.relative_holes import outers

SEEDS = st.integers(0, 2**32 - 1)


def rect(x0, y0, x1, y1, n=64):
    return resample(np.array([x0 + 1j * y0, x1 + 1j * y0, x1 + 1j * y1, x0 + 1j * y1]), n)


def ellipse(cx, cy, rx, ry, n=96, ccw=True):
    t = 2 * np.pi * np.arange(n) / n
    z = cx + rx * np.cos(t) + 1j * (cy + ry * np.sin(t))
    return z if ccw else reverse(z)


def raster_area(contours, cells=700) -> float:
    """Filled area by an even-odd point-in-polygon test on a grid of cell centres."""
    pts = np.concatenate(contours)
    x0, x1 = pts.real.min(), pts.real.max()
    y0, y1 = pts.imag.min(), pts.imag.max()
    hx, hy = (x1 - x0) / cells, (y1 - y0) / cells
    gx = x0 + hx * (np.arange(cells) + 0.5)
    gy = y0 + hy * (np.arange(cells) + 0.5)
    inside = np.zeros((cells, cells), dtype=bool)
    for z in contours:
        a, b = z, np.roll(z, -1)
        for ax, ay, bx, by in zip(a.real, a.imag, b.real, b.imag, strict=True):
            if ay == by:
                continue
            rows = (gy >= min(ay, by)) & (gy < max(ay, by))
            if not rows.any():
                continue
            xc = ax + (gy[rows] - ay) * (bx - ax) / (by - ay)  # edge x at each row
            inside[rows] ^= gx[None, :] < xc[:, None]
    return float(inside.sum() * hx * hy)


# -- normal form -------------------------------------------------------------------------


def test_ring_normal_form_and_area():
    for outer_ccw, inner_ccw in [(True, True), (False, True), (True, False), (False, False)]:
        ring = Shape.from_contours(
            [ellipse(0, 0, 2, 2, 256, outer_ccw), ellipse(0, 0, 1, 1, 128, inner_ccw)], "evenodd"
        )
        assert ring.holes == (False, True)
        assert signed_area(ring.contours[0]) > 0 > signed_area(ring.contours[1])
        # the polygons' exact area, and the annulus within a few tenths of a per cent
        exact = 0.5 * 256 * 4 * np.sin(2 * np.pi / 256) - 0.5 * 128 * np.sin(2 * np.pi / 128)
        assert ring.filled_area == pytest.approx(exact, rel=1e-12)
        assert ring.filled_area == pytest.approx(np.pi * 3, rel=2e-3)


def test_nonzero_fill_rule():
    outer, inner = ellipse(0, 0, 2, 2), ellipse(0, 0, 1, 1)
    # opposite directions: a hole
    ring = Shape.from_contours([outer, reverse(inner)], "nonzero")
    assert ring.holes == (False, True)
    # the same direction: filled on both sides, the inner contour bounds nothing
    disc = Shape.from_contours([outer, inner], "nonzero")
    assert len(disc) == 1 and disc.filled_area == pytest.approx(signed_area(outer))
    # a clockwise lone contour is filled: an outer, reversed to run counter-clockwise
    lone = Shape.from_contours([reverse(outer)], "nonzero")
    assert lone.holes == (False,) and signed_area(lone.contours[0]) > 0


def test_reversal_keeps_vertex_zero():
    z = ellipse(3, 1, 2, 1, ccw=False)
    s = Shape.single(z)
    assert s.contours[0][0] == z[0]
    np.testing.assert_array_equal(s.contours[0], reverse(z))


def test_vertex_touching_another_outline_does_not_flip_nesting():
    outer = rect(0, 0, 4, 4, 64)
    # a hole whose vertex 0 lies exactly on the outer's edge (x = 0)
    hole = np.array([0 + 2j, 1 + 1j, 3 + 1.5j, 3 + 2.5j, 1 + 3j])
    s = Shape.from_contours([outer, hole], "evenodd")
    assert s.holes == (False, True)
    # an island next to the outer touching it from outside at a vertex is not a hole
    island = np.array([4 + 2j, 6 + 1j, 6 + 3j])
    s2 = Shape.from_contours([outer, island], "evenodd")
    assert s2.holes == (False, False)


@st.composite
def nested(draw):
    """Concentric-ish rings of random depth and direction, plus side-by-side groups."""
    groups = draw(st.integers(1, 3))
    contours, holes = [], []
    for g in range(groups):
        depth = draw(st.integers(1, 4))
        cx = 10.0 * g
        for d in range(depth):
            r = 4.0 - 0.9 * d
            n = draw(st.integers(8, 40))
            ccw = draw(st.booleans())
            contours.append(ellipse(cx + 0.05 * d, 0.03 * d, r, r * 0.8, n, ccw))
            holes.append(d % 2 == 1)
    order = draw(st.permutations(range(len(contours))))
    return [contours[i] for i in order], [holes[i] for i in order]


@given(nested())
@settings(max_examples=60, deadline=None)
def test_holes_orientation_after_normalisation(case):
    contours, holes = case
    s = Shape.from_contours(contours, "evenodd")
    assert s.holes == tuple(holes)
    for z, h in zip(s.contours, s.holes, strict=True):
        assert (signed_area(z) < 0) == h
    # the default constructor reads nesting the same way
    assert Shape(contours).holes == tuple(holes)


def test_glyph_like_filled_area_against_raster():
    glyphs = {
        "B": [rect(0, 0, 3, 5, 128), rect(0.8, 0.7, 2.2, 2.2, 64), rect(0.8, 2.8, 2.2, 4.3, 64)],
        "8": [ellipse(0, 0, 2, 3.2, 200), ellipse(0, 1.5, 1, 1.0, 80),
              ellipse(0, -1.5, 1.1, 1.1, 80)],
        "i": [rect(0, 0, 0.6, 3, 48), ellipse(0.3, 3.8, 0.4, 0.4, 48)],
        "O": [ellipse(0, 0, 2, 3, 150), ellipse(0, 0, 1.2, 2.2, 120)],
        "ring-icon": [ellipse(0, 0, 3, 3, 200), ellipse(0, 0, 2, 2, 160),
                      ellipse(0, 0, 1, 1, 120)],  # a disc inside a ring: an island
    }
    for name, contours in glyphs.items():
        s = Shape.from_contours(contours, "evenodd")
        ref = raster_area(contours)
        assert s.filled_area == pytest.approx(ref, rel=0.02), name
        assert filled_areas(s.points, s.offsets)[0] == pytest.approx(s.filled_area, rel=1e-12)
    assert Shape.from_contours(glyphs["ring-icon"], "evenodd").holes == (False, True, False)


def test_shape_is_immutable_and_read_only():
    s = Shape.single(circle(16))
    with pytest.raises(AttributeError):
        s.holes = (True,)
    with pytest.raises(ValueError):
        s.contours[0][0] = 5
    assert list(s.offsets) == [0, 16]


def test_layout_round_trip():
    ring = Shape.from_contours([ellipse(0, 0, 2, 2, 64), ellipse(0, 0, 1, 1, 32)], "evenodd")
    back = Shape.from_layout(ring.points, ring.offsets, ring.holes)
    assert back.holes == ring.holes
    np.testing.assert_array_equal(back.points, ring.points)
    xy = np.column_stack((ring.points.real, ring.points.imag))
    np.testing.assert_array_equal(Shape.from_layout(xy, ring.offsets).points, ring.points)
    with pytest.raises(CurveError, match="offsets must rise"):
        Shape.from_layout(ring.points, [0, 64, 90])


def test_shape_refusals():
    with pytest.raises(CurveError, match="at least one contour"):
        Shape([])
    with pytest.raises(CurveError, match="outer"):
        Shape([circle(8)], [True])
    with pytest.raises(CurveError, match="hole flags"):
        Shape([circle(8)], [False, True])
    with pytest.raises(CurveError, match="fill rule"):
        Shape.from_contours([circle(8)], "winding")
    with pytest.raises(CurveError, match="contour 1: .*distinct"):
        Shape([[0, 1, 1j], np.zeros(3, complex)], [False, False])


# -- matching ----------------------------------------------------------------------------


def blobs(seed: int, count: int, holes: bool = False):
    """``count`` distinct star-like blobs on a jittered grid, some with a hole."""
    rng = np.random.default_rng(seed)
    side = int(np.ceil(np.sqrt(count)))
    contours, flags = [], []
    for k in range(count):
        c = (k % side) * 3.0 + 1j * (k // side) * 3.0 + (rng.random() + 1j * rng.random()) * 0.3
        n = int(rng.integers(12, 60))
        r = 0.6 + 0.5 * rng.random()
        z = preset(f"star:{int(rng.integers(3, 8))}:{0.4 + 0.4 * rng.random():.3f}", n)
        z = c + r * z * np.exp(1j * rng.random() * 6)
        contours.append(z)
        flags.append(False)
        if holes and rng.random() < 0.5:
            contours.append(c + 0.25 * r * circle(int(rng.integers(8, 30))))
            flags.append(True)
    return contours, flags


@given(SEEDS, st.integers(1, 25), st.booleans())
@settings(max_examples=40, deadline=None)
def test_permuted_copy_pairs_back_to_identity(seed, count, holes):
    contours, flags = blobs(seed, count, holes)
    perm = np.random.default_rng(seed + 1).permutation(len(contours))
    a = Shape(contours, flags)
    b = Shape([contours[p] for p in perm], [flags[p] for p in perm])
    pairs = match_contours(a, b)
    inv = np.argsort(perm)
    assert pairs == [(i, int(inv[i])) for i in range(len(contours))]


def test_holes_pair_inside_their_outers_partner():
    # two blobs, each with a hole; in B the holes' sizes are swapped, so by cost alone the
    # left hole would prefer the right blob's hole
    def shape(small_left):
        r1, r2 = (0.3, 0.8) if small_left else (0.8, 0.3)
        return Shape([circle(64, 1.0), circle(32, r1), 5 + circle(64, 1.0), 5 + circle(32, r2)],
                     [False, True, False, True])

    a, b = shape(True), shape(False)
    pairs = dict(p for p in match_contours(a, b) if None not in p)
    assert pairs[0] == 0 and pairs[2] == 2
    for h in (1, 3):
        assert b.parents()[pairs[h]] == pairs[a.parents()[h]]
    # force the outers crossed: the holes follow their outers
    crossed = dict(p for p in match_contours(a, b, pairs=[(0, 2), (2, 0)]) if None not in p)
    assert crossed[1] == 3 and crossed[3] == 1


def test_unmatched_contour_shrinks_to_its_matching_place():
    a = Shape([circle(64, 1.0), 4 + circle(40, 0.5)], [False, False])
    b = Shape.single(circle(80, 2.0))  # twice the size: the box maps 4 -> ~8
    m = match_shapes(a, b)
    assert m.pairs == ((0, 0), (1, None))
    z = m.zq[1]
    assert np.all(z == z[0])  # the degenerate contour: every c(k ≠ 0) = 0
    np.testing.assert_allclose(descriptors(z)[1:], 0, atol=1e-15)
    ca, sa = a.box()
    cb, sb = b.box()
    assert z[0] == pytest.approx((4 - ca) / sa * sb + cb)
    # a contour that appears grows from the start shape's matching place
    m2 = match_shapes(b, a)
    assert m2.pairs == ((0, 0), (None, 1))
    assert np.all(m2.z0[1] == m2.z0[1][0])
    frames = interpolate_matched(m2, 10, "hfs").frames
    np.testing.assert_array_equal(frames[-1], m2.end)


def _inside_or_on(z, p):
    return bool(_winding(np.array([p]), z)[0] != 0) or np.min(np.abs(z - p)) < 1e-12


def test_vanishing_hole_stays_inside_its_outers_partner():
    # the hole sits far right in its ring; the end shape's outer is a thin bar at the
    # left, so the hole's place carried through the boxes falls outside it
    ring = Shape([circle(64, 2.0), 1.5 + circle(32, 0.3)], [False, True])
    bar = Shape([rect(-2, -2, -1.6, 2, 64), rect(1.8, 1.8, 2, 2, 16)], [False, False])
    m = match_shapes(ring, bar)
    assert m.pairs[1] == (1, None)
    partner = bar.contours[m.pairs[0][1]]
    carried = (1.5 - ring.box()[0]) / ring.box()[1] * bar.box()[1] + bar.box()[0]
    assert not _inside_or_on(partner, carried)
    p = m.zq[1][0]
    assert _inside_or_on(partner, p)
    # inside, the carried place is kept
    m2 = match_shapes(ring, Shape.single(circle(64, 4.0)))
    assert m2.zq[1][0] == pytest.approx(3.0)


def test_pairs_refused_with_clear_messages():
    a = Shape([circle(32, 2.0), circle(16, 1.0)], [False, True])
    b = Shape([circle(32, 2.0), circle(16, 1.0)], [False, True])
    with pytest.raises(ValueError, match="holes pair with holes"):
        match_contours(a, b, pairs=[(0, 1)])
    with pytest.raises(ValueError, match="does not exist"):
        match_contours(a, b, pairs=[(0, 5)])
    with pytest.raises(ValueError, match="paired twice"):
        match_contours(a, b, pairs=[(0, 0), (0, None)])
    assert match_contours(a, b, pairs=[(1, None)]) == [(0, 0), (1, None), (None, 1)]


# -- budget ------------------------------------------------------------------------------


@given(st.lists(st.floats(0, 100), min_size=1, max_size=40), st.integers(0, 5000))
@settings(max_examples=100, deadline=None)
def test_budget_sums_and_minimum(weights, extra):
    total = 16 * len(weights) + extra
    n = budget(weights, total)
    assert n.sum() == total and n.min() >= 16
    w = np.asarray(weights)
    if w.sum() > 0:
        share = total * w / w.sum()
        big = share > 16 * 3
        # proportional where the minimum does not bind (within rounding of the re-share)
        assert np.all(n[big] <= np.ceil(share[big]) + 1)


def test_budget_proportional_and_refused():
    assert list(budget([1, 1, 2], 400)) == [100, 100, 200]
    assert list(budget([1, 1000], 100)) == [16, 84]
    with pytest.raises(ValueError, match="too few"):
        budget([1, 1, 1], 40)


def test_budget_by_perimeter_in_match_shapes():
    a = Shape([circle(64, 3.0), 8 + circle(64, 1.0)], [False, False])
    m = match_shapes(a, a, total_points=400)
    assert [z.size for z in m.z0] == [300, 100]
    assert all(z0.size == zq.size for z0, zq in zip(m.z0, m.zq, strict=True))
    assert list(m.offsets) == [0, 300, 400]


# -- pins --------------------------------------------------------------------------------


def _index_of(z, p):
    return int(np.argmin(np.abs(z - p)))


@given(SEEDS, st.integers(1, 6), st.integers(40, 200))
@settings(max_examples=60, deadline=None)
def test_pinned_vertices_coincide(seed, count, n):
    rng = np.random.default_rng(seed)
    za = preset("star:5", 80) * 2
    zb = 5 + preset("heart", 50)
    ta = np.sort(rng.choice(np.arange(80), count, replace=False))
    tb = np.sort(rng.choice(np.arange(50), count, replace=False))
    shift = int(rng.integers(count))
    pins = [((za[ta[k]].real, za[ta[k]].imag), (zb[tb[k]].real, zb[tb[k]].imag))
            for k in np.roll(np.arange(count), shift)]
    a, b = pin_resample(za, zb, n, pins)
    assert a.size == b.size == n
    for k, (p, q) in enumerate(pins):
        p, q = complex(*p), complex(*q)
        ia = _index_of(a, p)
        assert abs(a[ia] - p) < 1e-9 and abs(b[ia] - q) < 1e-9, k
        if k == 0:
            assert ia == 0  # pin a is vertex 0 of both


def test_pins_on_a_fixed_contour():
    za = resample(preset("star:5", 80), 96)
    zb = preset("heart", 70)
    pins = [((za[10].real, za[10].imag), (zb[3].real, zb[3].imag)),
            ((za[50].real, za[50].imag), (zb[40].real, zb[40].imag))]
    a, b = pin_resample(za, zb, 96, pins, fixed="a")
    np.testing.assert_array_equal(a, za)
    assert abs(b[10] - zb[3]) < 1e-12 and abs(b[50] - zb[40]) < 1e-12
    b2, a2 = pin_resample(zb, za, 96, [(q, p) for p, q in pins], fixed="b")
    np.testing.assert_array_equal(a2, za)
    np.testing.assert_allclose(b2, b, atol=1e-12)


def test_crossed_pins_refused():
    za, zb = circle(64), circle(64)
    p = [(np.cos(t), np.sin(t)) for t in (0.0, 2.0, 4.0)]
    with pytest.raises(ValueError, match="crossed"):
        pin_resample(za, zb, 64, [(p[0], p[0]), (p[1], p[2]), (p[2], p[1])])
    with pytest.raises(ValueError, match="same point"):
        pin_resample(za, zb, 64, [(p[0], p[0]), (p[0], p[1])])
    with pytest.raises(ValueError, match="more than"):
        pin_resample(za, zb, 3, [(q, q) for q in p] + [((-1, 0), (-1, 0))])


def test_pins_fix_the_start_in_match_shapes():
    a = Shape.single(preset("star:5", 64))
    b = Shape.single(preset("heart", 64))
    pa, pb = a.contours[0][20], b.contours[0][7]
    m = match_shapes(a, b, pins=[((pa.real, pa.imag), (pb.real, pb.imag))])
    assert m.z0[0][0] == pytest.approx(pa) and m.zq[0][0] == pytest.approx(pb)
    unpinned = match_shapes(a, b)
    assert unpinned.zq[0][0] != pytest.approx(pb)  # alignment alone starts elsewhere


def test_pin_on_a_contour_without_partner_refused():
    a = Shape([circle(32), 5 + circle(32, 0.5)], [False, False])
    b = Shape.single(circle(32))
    with pytest.raises(ValueError, match="no partner"):
        match_shapes(a, b, pins=[((5.5, 0.0), (1.0, 0.0))])


# -- interpolation -----------------------------------------------------------------------


LAW_OPTIONS = [{}, {"law": "linear", "ratio": 3.0}, {"law": "ease"}]


@pytest.mark.parametrize("mode", MODES)
@pytest.mark.parametrize("opts", LAW_OPTIONS)
def test_single_contour_bit_for_bit(mode, opts):
    z0, zq = preset("star:5", 64), preset("heart", 80)
    assert signed_area(z0) > 0 and signed_area(zq) > 0
    # auto on shapes keeps the matched correspondence (see choose_matched)
    extra = {"reindex": False} if mode == "auto" else {}
    got = interpolate_shapes(Shape.single(z0), Shape.single(zq), 19, mode, **opts)
    want = interpolate(*match_pair(z0, zq), 19, mode, **opts, **extra)
    np.testing.assert_array_equal(got.frames, want)
    assert list(got.offsets) == [0, 80] and got.holes == (False,)
    np.testing.assert_array_equal(got.frames[-1], match_pair(z0, zq)[1])
    # a total budget is the single pair's N
    got = interpolate_shapes(Shape.single(z0), Shape.single(zq), 19, mode, total_points=100,
                             **opts)
    np.testing.assert_array_equal(got.frames, interpolate(*match_pair(z0, zq, 100), 19, mode,
                                                          **opts, **extra))


def test_single_clockwise_contour_is_reversed_then_bit_for_bit():
    z0, zq = reverse(preset("star:5", 64)), preset("heart", 80)
    got = interpolate_shapes(Shape.single(z0), Shape.single(zq), 19, "hfs")
    np.testing.assert_array_equal(got.frames,
                                  interpolate(*match_pair(reverse(z0), zq), 19, "hfs"))


def compound_pair():
    a = Shape.from_contours(
        [rect(0, 0, 3, 5, 100), rect(0.8, 0.7, 2.2, 2.2, 40), rect(0.8, 2.8, 2.2, 4.3, 40)],
        "evenodd")
    b = Shape.from_contours(
        [ellipse(1.5, 2.5, 1.6, 2.6, 90), ellipse(1.5, 1.5, 0.6, 0.6, 50),
         ellipse(1.5, 3.6, 0.5, 0.5, 30), ellipse(5, 5, 0.3, 0.3, 20)], "evenodd")
    return a, b


@pytest.mark.parametrize("mode", MODES)
@pytest.mark.parametrize("opts", LAW_OPTIONS + [{"translation": "uniform"}])
def test_all_modes_on_compound_shapes(mode, opts):
    a, b = compound_pair()
    m = match_shapes(a, b, total_points=400)
    out = interpolate_matched(m, 12, mode, **opts)
    f = out.frames
    assert f.shape == (13, 400)
    np.testing.assert_array_equal(f[0], m.start)
    np.testing.assert_array_equal(f[-1], m.end)
    if mode == "auto":
        # auto chooses per contour pair, keeping the matched correspondence: the settings
        # reproduce the frames, and on the paper's clock (the whole shape's clock and area
        # split off) each pair's columns are interpolate() with its settings, bit for bit
        assert out.settings is not None and len(out.settings) == len(m.z0)
        np.testing.assert_array_equal(f, settings_frames(m, 12, out.settings))
        per = split_clock(out.settings)[0]
        paper = settings_frames(m, 12, per)
        own = np.empty_like(f)
        for j, (z0, zq) in enumerate(zip(m.z0, m.zq, strict=True)):
            chosen = per[j]
            assert "shift" not in chosen and "reverse" not in chosen
            for key, value in opts.items():
                assert chosen[key] == value
            cols = paper[:, out.offsets[j] : out.offsets[j + 1]]
            np.testing.assert_array_equal(cols, interpolate(z0, zq, 12, **chosen))
            own[:, out.offsets[j] : out.offsets[j + 1]] = interpolate(z0, zq, 12, "auto",
                                                                      reindex=False, **opts)
        # chosen for the whole shape: no more crossing frames than each pair's own best
        assert (sequence_score(paper, out.offsets).crossing_frames
                <= sequence_score(own, out.offsets).crossing_frames)
        assert out.holes == m.holes
        return
    assert out.settings is None
    # each contour pair is interpolate() on it (HFS and linear are batched: to rounding)
    for j, (z0, zq) in enumerate(zip(m.z0, m.zq, strict=True)):
        part = interpolate(z0, zq, 12, mode, **opts)
        np.testing.assert_allclose(f[:, out.offsets[j] : out.offsets[j + 1]], part,
                                   rtol=0, atol=1e-12)
    assert out.holes == m.holes


def test_compound_linear_and_hfs_batched_are_exact():
    a, b = compound_pair()
    m = match_shapes(a, b, total_points=400)
    for mode in ("linear", "hfs"):
        f = interpolate_matched(m, 30, mode, law="linear", ratio=2.0).frames
        for j, (z0, zq) in enumerate(zip(m.z0, m.zq, strict=True)):
            part = interpolate(z0, zq, 30, mode, law="linear", ratio=2.0)
            np.testing.assert_array_equal(f[:, m.offsets[j] : m.offsets[j + 1]], part)


def test_compound_hfs_follows_the_law_and_cast_lowpasses_each_contour():
    a, b = compound_pair()
    m = match_shapes(a, b, total_points=400)
    f = interpolate_matched(m, 19, "hfs", law="linear", ratio=3.0).frames
    qual = compound_quality(f, m.offsets, crossings=False)
    s = progress(19, "linear", 3.0)
    np.testing.assert_allclose(qual.from_start, s * qual.total, rtol=1e-9, atol=1e-12)
    cast = interpolate_matched(m, 19, "cast", nu=3, phases=(8, 3, 8)).frames
    for j in range(len(m.z0)):
        c = descriptors(cast[8, m.offsets[j] : m.offsets[j + 1]])
        k = frequencies(c.size)
        assert np.abs(c[np.abs(k) > 3]).max() < 1e-12


def test_mode_errors_pass_through():
    a, b = compound_pair()
    with pytest.raises(ValueError, match="unknown mode"):
        interpolate_shapes(a, b, 10, "warp")
    with pytest.raises(ValueError, match="too few"):
        interpolate_shapes(a, b, 10, "hfs", total_points=40)


# -- quality with holes ------------------------------------------------------------------


def test_areas_and_perimeters_per_frame():
    a, b = compound_pair()
    m = match_shapes(a, b, total_points=400)
    f = interpolate_matched(m, 10, "linear").frames
    area = filled_areas(f, m.offsets)
    assert area[0] == pytest.approx(a.filled_area, rel=1e-3)
    assert area[-1] == pytest.approx(b.filled_area, rel=1e-2)
    per = contour_areas(f, m.offsets)
    for j in range(len(m.z0)):
        np.testing.assert_allclose(per[:, j], signed_area(f[:, m.offsets[j] : m.offsets[j + 1]]))
    np.testing.assert_allclose(
        compound_perimeters(f, m.offsets),
        sum(perimeters(f[:, m.offsets[j] : m.offsets[j + 1]]) for j in range(len(m.z0))))


def test_crossings_within_and_between_contours():
    outer = rect(0, 0, 4, 4, 16)
    inside = reverse(rect(1, 1, 3, 3, 8))
    touching = reverse(np.array([0 + 2j, 1 + 1j, 3 + 2j, 1 + 3j]))  # vertex 0 on the outer
    crossing = reverse(rect(3, 1, 5, 3, 8))
    o2 = lambda a, b: np.array([0, a.size, a.size + b.size])  # noqa: E731
    assert crossings(np.concatenate((outer, inside)), o2(outer, inside)) == 0
    assert crossings(np.concatenate((outer, touching)), o2(outer, touching)) >= 1
    assert crossings(np.concatenate((outer, crossing)), o2(outer, crossing)) == 2
    eight = np.array([1 + 1j, 2, 1 - 1j, -1 + 1j, -2, -1 - 1j])
    assert crossings(eight, [0, 6]) == self_intersections(eight)


@given(SEEDS, st.integers(4, 60))
@settings(max_examples=50, deadline=None)
def test_crossings_of_one_contour_match_quality(seed, n):
    rng = np.random.default_rng(seed)
    z = rng.normal(size=n) + 1j * rng.normal(size=n)
    assert crossings(z, [0, n]) == self_intersections(z)


def test_point_at_and_snap():
    from fdstudio.core.pins import point_at, snap

    square = np.array([0, 1, 1 + 1j, 1j])
    np.testing.assert_allclose(point_at(square, [0.5, 1.5, 4.25]), [0.5, 1 + 0.5j, 0.25])
    assert snap(square, (0.3, -2.0)) == pytest.approx(0.3)
    assert snap(square, 2 + 2j) == pytest.approx(1 + 1j)


def test_quality_stride_and_layout_check():
    a, b = compound_pair()
    m = match_shapes(a, b, total_points=400)
    f = interpolate_matched(m, 10, "hfs").frames
    q = compound_quality(f, m.offsets, stride=4)
    assert list(np.flatnonzero(q.crossings >= 0)) == [0, 4, 8, 10]
    assert q.crossings[0] == crossings(f[0], m.offsets)
    with pytest.raises(ValueError, match="offsets end at"):
        compound_quality(f, m.offsets[:-1])


@given(nested(), SEEDS, st.sampled_from(["nonzero", "evenodd"]))
@settings(max_examples=60, deadline=None)
def test_normal_form_keeps_the_fill(case, seed, rule):
    """Any point is filled by the normalised shape (non-zero winding) exactly when the
    drawing fills it under its own fill rule."""
    contours, _ = case
    s = Shape.from_contours(contours, rule)
    pts = np.concatenate(contours)
    rng = np.random.default_rng(seed)
    p = (rng.uniform(pts.real.min(), pts.real.max(), 400)
         + 1j * rng.uniform(pts.imag.min(), pts.imag.max(), 400))
    w = sum(_winding(p, z) for z in contours)
    drawn = (w != 0) if rule == "nonzero" else (sum(_winding(p, z) != 0 for z in contours)
                                                 % 2 == 1)
    norm = sum(_winding(p, z) for z in s.contours)
    assert set(np.unique(norm)) <= {0, 1}  # outers +1, holes −1: never 2 deep
    np.testing.assert_array_equal(norm != 0, drawn)


# -- auto per contour pair (issue 16) ----------------------------------------------------


def test_choose_shapes_reports_per_pair_settings_and_tables():
    a, b = compound_pair()
    out, chosen, tables = choose_shapes(a, b, 12, total_points=400, law="ease")
    m = match_shapes(a, b, total_points=400)
    assert out.settings == chosen and len(chosen) == len(tables) == len(m.z0)
    np.testing.assert_array_equal(out.frames, interpolate_matched(m, 12, "auto",
                                                                  law="ease").frames)
    np.testing.assert_array_equal(out.frames, settings_frames(m, 12, chosen))
    per = split_clock(chosen)[0]
    paper = settings_frames(m, 12, per)
    for j, (kw, table) in enumerate(zip(per, tables, strict=True)):
        # the pair's choice is a row of its own table (the best on its contour alone unless
        # the whole shape chose another, or staggered it: docs/math.md §14), every row on
        # the matched ends
        rows = [c.settings for c in table]
        assert kw in rows or kw in [st for r in rows for kind in WINDOWS
                                    for _, st in _staggered(r, kind, 12)]
        assert all("shift" not in c.settings and "reverse" not in c.settings for c in table)
        assert all(c.settings["law"] == "ease" for c in table)
        best = min(c.key() for c in table)
        assert table[0].key() == best
        z0, zq = m.z0[j], m.zq[j]
        np.testing.assert_array_equal(paper[:, m.offsets[j] : m.offsets[j + 1]],
                                      interpolate(z0, zq, 12, **kw))


def test_compound_auto_refusals():
    a, b = compound_pair()
    m = match_shapes(a, b, total_points=400)
    with pytest.raises(ValueError, match="chooses nu itself"):
        interpolate_matched(m, 12, "auto", nu=4)
    with pytest.raises(ValueError, match="cannot re-index"):
        interpolate_matched(m, 12, "auto", reindex=True)
    with pytest.raises(ValueError, match="vary_nu must be true or false"):
        interpolate_matched(m, 12, "auto", vary_nu="yes")
    with pytest.raises(ValueError, match="reindex only applies to mode 'auto'"):
        interpolate_matched(m, 12, "cast", reindex=False)


@st.composite
def compound_shapes(draw):
    """Two shapes of 1-3 blobs each, some with a hole: contours pair, appear and vanish."""
    rng = np.random.default_rng(draw(SEEDS))
    out = []
    for _ in range(2):
        contours, holes = [], []
        for g in range(draw(st.integers(1, 3))):
            n = int(rng.integers(16, 48))
            t = 2 * np.pi * np.arange(n) / n
            r = 1.0 + 0.4 * rng.random(n)
            c = 3.0 * g + 0.2 * (rng.random() + 1j * rng.random())
            contours.append(c + r * np.exp(1j * t))
            holes.append(False)
            if draw(st.booleans()):
                contours.append(c + 0.3 * np.exp(-1j * t[::2]))
                holes.append(True)
        out.append(Shape(contours, holes))
    return out[0], out[1]


@given(compound_shapes(), st.integers(3, 10), st.sampled_from([{}, {"law": "ease"}]))
@settings(max_examples=20, deadline=None)
def test_compound_auto_exact_ends_and_reproducible(shapes, q, law):
    a, b = shapes
    m = match_shapes(a, b)
    out, chosen, tables = choose_matched(m, q, **law)
    np.testing.assert_array_equal(out.frames[0], m.start)
    np.testing.assert_array_equal(out.frames[-1], m.end)
    again = interpolate_matched(m, q, "auto", **law)
    np.testing.assert_array_equal(again.frames, out.frames)  # deterministic
    assert again.settings == chosen
    # the settings reproduce the frames; a pair whose hole rides with its outer (auto
    # chose holes="relative", docs/math.md §14) is its local pair's frames, placed
    np.testing.assert_array_equal(settings_frames(m, q, chosen), out.frames)
    rides = outers(m) if any("holes" in kw for kw in chosen) else (None,) * len(chosen)
    per = split_clock(chosen)[0] if len(chosen) > 1 else chosen
    paper = settings_frames(m, q, per)
    for j, kw in enumerate(per):
        cols = paper[:, m.offsets[j] : m.offsets[j + 1]]
        kw = {k: v for k, v in kw.items() if k != "holes"}
        if rides[j] is None:
            np.testing.assert_array_equal(cols, interpolate(m.z0[j], m.zq[j], q, **kw))
        # never worse than any of its own candidates
        assert tables[j][0].key() == min(c.key() for c in tables[j])
