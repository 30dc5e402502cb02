"""The cost of pairing contours and the assignment (docs/math.md §14): place + ¼·size +
¼·form in box units, one unpaired slot per contour at U = 1, forbidden pairs infeasible,
pairs that do not move when either shape is moved or scaled."""

from __future__ import annotations

import itertools
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.optimize import linear_sum_assignment

from fdstudio.core import circle, pairing, preset, resample, reverse
from fdstudio.core.compound import Shape, crossing_counts, interpolate_shapes, match_contours
from fdstudio.core.matching import COST_WEIGHTS, pair_costs
from fdstudio.core.pairing import UNPAIRED, assign, form_distance, form_lower, spectra

GLYPHS = np.load(Path(__file__).with_name("data") / "auto_glyph_pairs.npz")


def glyph(text: str) -> Shape:
    return Shape.from_layout(GLYPHS[f"{text}/points"], GLYPHS[f"{text}/offsets"],
                             [bool(h) for h in GLYPHS[f"{text}/holes"]])


def ellipse(cx, cy, rx, ry, n=96):
    t = 2 * np.pi * np.arange(n) / n
    return cx + rx * np.cos(t) + 1j * (cy + ry * np.sin(t))


def hole(cx, cy, r, n=64):
    return reverse(ellipse(cx, cy, r, r, n))


def square(x0, y0, x1, y1, n=64):
    return resample(np.array([x0 + 1j * y0, x1 + 1j * y0, x1 + 1j * y1, x0 + 1j * y1]), n)


def two_holes(top, bottom):
    return Shape([ellipse(0, 0, 4, 8, 128), hole(0, 4, top), hole(0, -4, bottom)],
                 [False, True, True])


def blobs(seed, count, holes=True):
    """Star-like blobs on a jittered grid, about half with a hole."""
    rng = np.random.default_rng(seed)
    side = int(np.ceil(np.sqrt(count)))
    contours, flags = [], []
    for k in range(count):
        c = (k % side) * 3.0 + 1j * (k // side) * 3.0 + (rng.random() + 1j * rng.random()) * 0.3
        r = 0.6 + 0.5 * rng.random()
        z = preset(f"star:{int(rng.integers(3, 8))}:{0.5 + 0.3 * rng.random():.3f}",
                   int(rng.integers(16, 60)))
        contours.append(c + r * z * np.exp(1j * rng.random() * 6))
        flags.append(False)
        if holes and rng.random() < 0.5:
            contours.append(c + 0.2 * r * reverse(circle(int(rng.integers(8, 30)))))
            flags.append(True)
    return contours, flags


# -- the two holes that trade sizes (issue 23, item 1) ----------------------------------


def test_two_holes_that_trade_sizes_keep_their_places():
    a, b = two_holes(1.0, 2.2), two_holes(2.2, 1.0)
    assert match_contours(a, b) == [(0, 0), (1, 1), (2, 2)]
    assert match_contours(a, b, by="place") == [(0, 0), (1, 1), (2, 2)]
    frames = interpolate_shapes(a, b, 20, "linear")
    assert frames.frames.shape[0] == 21
    assert np.count_nonzero(crossing_counts(frames.frames, frames.offsets)) == 0
    # the swapped pairing (what size alone would choose) crosses
    swapped = interpolate_shapes(a, b, 20, "linear", pairs=[(0, 0), (1, 2), (2, 1)])
    assert np.count_nonzero(crossing_counts(swapped.frames, swapped.offsets)) > 0


def test_size_is_capped_so_place_wins_far_off():
    a, b = two_holes(0.3, 2.5), two_holes(2.5, 0.3)  # area ratio 69: size capped at 1
    c = pair_costs(a, b)
    assert c[1, 1] == pytest.approx(c[2, 2])
    fa, fb = a._features(), b._features()
    size = min(abs(np.log(fa.areas[1] / fb.areas[1])), np.log(4)) / np.log(4)
    assert size == 1.0
    assert match_contours(a, b) == [(0, 0), (1, 1), (2, 2)]


# -- the cost, term by term --------------------------------------------------------------


def brute_form(za, zb):
    """Normalised shape distance by every cyclic shift, directly (no FFT)."""
    def norm(z):
        w = z - z.mean()
        return w / np.sqrt(np.mean(np.abs(w) ** 2))

    a, b = norm(za), norm(zb)
    return min(np.mean(np.abs(a - np.roll(b, -s)) ** 2) for s in range(b.size))


def arclength_samples(z, m=32):
    closed = np.append(z, z[0])
    s = np.concatenate(([0], np.cumsum(np.abs(np.diff(closed)))))
    t = np.arange(m) * s[-1] / m
    return np.interp(t, s, closed.real) + 1j * np.interp(t, s, closed.imag)


def test_pair_costs_are_place_plus_quarter_size_plus_quarter_form():
    a = Shape([square(0, 0, 4, 4), ellipse(9, 2, 1.5, 1, 40), hole(2, 2, 1.0)],
              [False, False, True])
    b = Shape([preset("star:5", 80) * 3 + (2 + 2j), ellipse(8, 1, 1, 1, 40),
               hole(2, 2, 0.5, 24)], [False, False, True])
    got = pair_costs(a, b)
    (ca, sa), (cb, sb) = a.box(), b.box()
    fa, fb = a._features(), b._features()
    for i, j in itertools.product(range(3), range(3)):
        za = (a.contours[i] - ca) / sa
        zb = (b.contours[j] - cb) / sb
        area_a = abs(0.5 * np.imag(np.conj(za) * np.roll(za, -1)).sum())
        area_b = abs(0.5 * np.imag(np.conj(zb) * np.roll(zb, -1)).sum())
        size = min(abs(np.log(area_a / area_b)), np.log(4)) / np.log(4)
        form = brute_form(arclength_samples(za), arclength_samples(zb))
        place = abs(fa.places[i] - fb.places[j])
        assert got[i, j] == pytest.approx(place + size / 4 + form / 4, abs=1e-9), (i, j)
        assert 0 <= form <= 2
    np.testing.assert_allclose(pair_costs(a, b, by="place"),
                               np.abs(fa.places[:, None] - fb.places[None, :]))
    assert np.all(pair_costs(a, b, by="form") <= 2)


def test_form_lower_bounds_the_form_distance():
    cs, _ = blobs(3, 30, holes=False)
    s = Shape(cs, [False] * len(cs))
    f = spectra(*s._units())
    r, c = np.divmod(np.arange(30 * 30), 30)
    exact = form_distance(f, f, r, c).reshape(30, 30)
    lower = form_lower(f, f)
    assert np.all(lower <= exact + 1e-12)
    np.testing.assert_array_equal(pairing.form_matrix(f, f), exact)  # bit for bit
    np.testing.assert_allclose(np.diag(exact), 0, atol=1e-12)
    assert np.all((exact >= 0) & (exact <= 2))


def test_pairing_by_place_or_by_form():
    star, disc = preset("star:5", 64), circle(64)
    a = Shape([star, 6 + disc], [False, False])
    b = Shape([disc, 6 + star], [False, False])
    assert match_contours(a, b, by="place") == [(0, 0), (1, 1)]
    assert match_contours(a, b, by="form") == [(0, 1), (1, 0)]
    with pytest.raises(ValueError, match="by must be one of cost, place, form"):
        match_contours(a, b, by="size")
    assert set(COST_WEIGHTS) == {"cost", "place", "form"}


# -- the assignment ------------------------------------------------------------------------


def slot_assignment(cost, allowed, u=UNPAIRED):
    """The (A + B) × (B + A) assignment with one unpaired slot per contour, written out."""
    n, m = cost.shape
    big = np.full((n + m, m + n), np.inf)
    big[:n, :m] = np.where(allowed, cost, np.inf)
    big[np.arange(n), m + np.arange(n)] = u
    big[n + np.arange(m), np.arange(m)] = u
    big[n:, m:] = 0.0
    rows, cols = linear_sum_assignment(big)
    return float(big[rows, cols].sum())


def total(cost, pairs, u=UNPAIRED):
    n, m = cost.shape
    return float(sum(cost[i, j] for i, j in pairs) + u * (n + m - 2 * len(pairs)))


@given(st.integers(0, 2**32 - 1), st.integers(1, 9), st.integers(1, 9), st.floats(0, 0.7))
@settings(max_examples=120, deadline=None)
def test_assign_is_the_slot_assignment(seed, n, m, forbid):
    rng = np.random.default_rng(seed)
    cost = rng.random((n, m)) * 3.0  # some pairs cost more than splitting them (2U)
    allowed = rng.random((n, m)) >= forbid
    got = assign(cost, lambda r, c: cost[r, c], allowed, known=np.ones((n, m), bool))
    assert all(allowed[i, j] and cost[i, j] < 2 for i, j in got)
    assert len({i for i, _ in got}) == len(got) == len({j for _, j in got})
    assert total(cost, got) == pytest.approx(slot_assignment(cost, allowed), abs=1e-9)


@pytest.mark.parametrize("seed", [0, 1, 2])
@pytest.mark.parametrize("gap", [0.02, 0.5])
def test_assign_with_bounds_is_optimal(seed, gap):
    # the bounds miss the costs by up to ``gap``: tight bounds settle after a few
    # rounds of a few pairs each; loose ones end with every cost computed, still optimal
    rng = np.random.default_rng(seed)
    n, m = 120, 110
    xa, xb = rng.random(n) + 1j * rng.random(n), rng.random(m) + 1j * rng.random(m)
    base = np.abs(xa[:, None] - xb[None, :])
    cost = base + rng.random((n, m)) * gap
    asked = []

    def exact(r, c):
        asked.append(r.size)
        return cost[r, c]

    got = assign(base, exact)
    assert total(cost, got) == pytest.approx(slot_assignment(cost, np.ones((n, m), bool)),
                                             abs=1e-9)
    assert sum(asked) <= n * m
    if gap < 0.1:
        assert sum(asked) < n * m / 4


def test_forbidden_pairs_do_not_steer():
    # outer 0 of A holds holes at x = 8 and x = 3, its partner one hole at x = 6; the
    # other outers: none in A, one hole at x = 14 in B. Hole 1 is the nearer to x = 6, so
    # it pairs; with a large cost added to forbidden pairs (the assignment forced to pair
    # every hole of A), the forbidden pair's cost chose hole 2 instead (3 + 6 < 2 + 11).
    a = Shape([square(0, 0, 10, 4), hole(8, 2, 1.0), hole(3, 2, 1.0), square(12, 0, 16, 4)],
              [False, True, True, False])
    b = Shape([square(0, 0, 10, 4), hole(6, 2, 1.0), square(12, 0, 16, 4), hole(14, 2, 1.0)],
              [False, True, False, True])
    pairs = match_contours(a, b)
    assert (0, 0) in pairs and (3, 2) in pairs
    assert (1, 1) in pairs
    assert (2, None) in pairs and (None, 3) in pairs
    # the spec's optimum by exhaustion over the allowed hole pairs (slot form)
    c = pair_costs(a, b)
    allowed = np.array([[True, False], [True, False]])
    sub = c[np.ix_([1, 2], [1, 3])]
    assert total(sub, [(0, 0)]) == pytest.approx(slot_assignment(sub, allowed))


def allowed_pairs(a, b, pairs_outer):
    """The hole pairs allowed once the outers are paired as ``pairs_outer``."""
    pa, pb = a.parents(), b.parents()
    partner = dict(pairs_outer)
    return {(i, j) for i in range(len(a)) for j in range(len(b))
            if a.holes[i] and b.holes[j] and pa[i] is not None and pb[j] is not None
            and partner.get(pa[i]) == pb[j]}


def matchings(rows, cols, ok):
    """Every partial matching of rows to cols using only pairs in ``ok``."""
    rows = list(rows)
    if not rows:
        yield []
        return
    first, rest = rows[0], rows[1:]
    yield from matchings(rest, cols, ok)
    for c in cols:
        if (first, c) in ok:
            for m in matchings(rest, [x for x in cols if x != c], ok):
                yield [(first, c), *m]


@given(st.integers(0, 2**32 - 1), st.integers(1, 3), st.integers(1, 3))
@settings(max_examples=25, deadline=None)
def test_two_stages_are_optimal_by_exhaustion(seed, na, nb):
    ca, fa = blobs(seed, na)
    cb, fb = blobs(seed + 7, nb)
    a, b = Shape(ca, fa), Shape(cb, fb)
    cost = pair_costs(a, b)
    got = match_contours(a, b)
    got_pairs = [(i, j) for i, j in got if i is not None and j is not None]
    outers_a = [i for i in range(len(a)) if not a.holes[i]]
    outers_b = [j for j in range(len(b)) if not b.holes[j]]
    ok = {(i, j) for i in outers_a for j in outers_b}
    best = min(matchings(outers_a, outers_b, ok),
               key=lambda m: total(cost[np.ix_(outers_a, outers_b)],
                                   [(outers_a.index(i), outers_b.index(j)) for i, j in m]))
    got_outer = [p for p in got_pairs if not a.holes[p[0]]]

    def value(m, ra, rb):
        return sum(cost[i, j] for i, j in m) + UNPAIRED * (len(ra) + len(rb) - 2 * len(m))

    assert value(got_outer, outers_a, outers_b) == pytest.approx(
        value(best, outers_a, outers_b), abs=1e-9)
    holes_a = [i for i in range(len(a)) if a.holes[i]]
    holes_b = [j for j in range(len(b)) if b.holes[j]]
    ok = allowed_pairs(a, b, got_outer)
    got_holes = [p for p in got_pairs if a.holes[p[0]]]
    assert set(got_holes) <= ok
    best_h = min(matchings(holes_a, holes_b, ok), key=lambda m: value(m, holes_a, holes_b))
    assert value(got_holes, holes_a, holes_b) == pytest.approx(
        value(best_h, holes_a, holes_b), abs=1e-9)


# -- units: moving or scaling a shape changes no pair -------------------------------------


def moved(s: Shape, scale: float, shift: complex) -> Shape:
    return Shape([z * scale + shift for z in s.contours], list(s.holes))


CASES = {
    "blobs": lambda: (Shape(*blobs(5, 16)), Shape(*blobs(6, 14))),
    # 90 × 90 outers: more than pairing._SMALL pairs, so the form costs are bounds first
    "many blobs": lambda: (Shape(*blobs(11, 90, holes=False)),
                           Shape(*blobs(12, 90, holes=False))),
    "two holes": lambda: (two_holes(1.0, 2.2), two_holes(2.2, 1.0)),
    "B → 8": lambda: (glyph("B"), glyph("8")),
    "ab → cd": lambda: (glyph("ab"), glyph("cd")),
    "ox → yz": lambda: (glyph("ox"), glyph("yz")),
}


@pytest.mark.parametrize("name", list(CASES))
@pytest.mark.parametrize("by", ["cost", "place", "form"])
def test_pairs_do_not_change_when_a_shape_is_moved_or_scaled(name, by):
    a, b = CASES[name]()
    if name == "many blobs":
        assert len(a) * len(b) > pairing._SMALL
    want = match_contours(a, b, by=by)
    for scale in (1e-6, 1.0, 1e6):
        for shift in (0, 1e6 + 1e6j):
            assert match_contours(moved(a, scale, shift), b, by=by) == want, (scale, shift)
            assert match_contours(a, moved(b, scale, shift), by=by) == want, (scale, shift)


@pytest.mark.parametrize("scale", [1e-150, 1e-100, 1e14])
def test_no_underflow_or_overflow_at_extreme_scales(scale):
    a, b = Shape(*blobs(8, 9)), Shape(*blobs(9, 9))
    want = match_contours(a, b)
    sa, sb = moved(a, scale, 0), moved(b, scale, 0)
    with np.errstate(all="raise"):
        assert match_contours(sa, sb) == want
        for f in (sa._features(), sb._features()):
            assert np.all(np.isfinite(f.places)) and np.all(f.areas > 0)
            assert np.all(np.isfinite(f.forms))


@pytest.mark.parametrize("by", ["cost", "form"])
def test_large_pairings_are_optimal_with_bounded_form_costs(by):
    a, b = CASES["many blobs"]()
    got = [(i, j) for i, j in match_contours(a, b, by=by) if i is not None and j is not None]
    cost = pair_costs(a, b, by=by)
    assert total(cost, got) == pytest.approx(
        slot_assignment(cost, np.ones(cost.shape, dtype=bool)), abs=1e-9)
