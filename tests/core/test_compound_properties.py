"""Properties of the compound engine (issue 23; docs/math.md §14, §19), by hypothesis.

- The pairs do not change when either shape is translated or uniformly scaled
  (×1e-6 … ×1e6, and moved by 1e6).
- An unpaired hole whose outer is paired shrinks to (or grows from) a point strictly
  inside its outer's partner region: at least 2% of that shape's box from every edge, or
  the region's pole where no point has that clearance.
- No NaN (nor a RuntimeWarning from fdstudio, an error under the test settings) for any
  finite input within the limits, from tiny shapes (1e-150) to coordinates near 1e14.
- The pairing never has more crossing frames (linear path, 8·Q grid, box units) than the
  pairing by place alone.

Each example is drawn from a seed (hypothesis chooses the seeds and the transforms), so
the shapes are generic: no two contours alike by accident, nothing exactly on an edge.
The runs are derandomized and keep no database, so CI sees the same examples every time.
"""

from __future__ import annotations

import numpy as np
import pytest
import shapely
from hypothesis import given, settings
from hypothesis import strategies as st

from fdstudio.core.compound import (
    Shape,
    compound_quality,
    filled_areas,
    interpolate_shapes,
    match_contours,
    match_shapes,
)
from fdstudio.core.crossing_check import crossing_frames

Q = 8  # frames of a morph: the crossing check's grid is 64 steps

SETTINGS = settings(max_examples=25, deadline=None, derandomize=True, database=None)
SEEDS = st.integers(min_value=0, max_value=2**31 - 1)


def blob(rng, c: complex, rx: float, ry: float, n: int, clockwise: bool = False):
    """A wobbly ellipse (wobble under 8%, so a blob of radius r holds a disc of 0.92·r)."""
    t = 2 * np.pi * (np.arange(n) + rng.uniform(0, 1)) / n
    k = int(rng.integers(2, 6))
    wob = 1 + 0.08 * np.sin(k * t + rng.uniform(0, 2 * np.pi))
    rot = np.exp(1j * rng.uniform(0, 2 * np.pi)) if rx != ry else 1.0
    z = c + rot * wob * (rx * np.cos(t) + 1j * ry * np.sin(t))
    return z[::-1].copy() if clockwise else z


def compound(rng, outers: int, holes: list[int], thin: bool = False) -> Shape:
    """``outers`` blobs 7 apart, outer k with ``holes[k]`` holes (at most 2) inside it.
    ``thin``: the first outer is a sliver (0.03 of its length high), with no hole."""
    contours = []
    for k in range(outers):
        c = complex(7 * k + rng.uniform(-0.5, 0.5), rng.uniform(-0.5, 0.5))
        r = rng.uniform(1.8, 2.4)
        if thin and k == 0:
            contours.append(blob(rng, c, r, 0.03 * r, int(rng.integers(24, 48))))
            continue
        contours.append(blob(rng, c, r, r, int(rng.integers(20, 48))))
        h = holes[k]
        if h == 1:
            off = rng.uniform(0, 0.6) * np.exp(1j * rng.uniform(0, 2 * np.pi))
            contours.append(blob(rng, c + off, *(2 * [rng.uniform(0.2, 0.6)]),
                                 int(rng.integers(12, 32)), clockwise=True))
        elif h == 2:
            d = rng.uniform(0.45, 0.9) * np.exp(1j * rng.uniform(0, 2 * np.pi))
            for sign in (1, -1):
                rh = rng.uniform(0.15, min(0.6, abs(d) - 0.05))
                contours.append(blob(rng, c + sign * d, rh, rh, int(rng.integers(12, 32)),
                                     clockwise=True))
    return Shape(contours)


def pair_for(seed: int, thin: bool = False, fewer_holes: bool = False):
    rng = np.random.default_rng(seed)
    n = int(rng.integers(1, 4))
    holes_a = [int(h) for h in rng.integers(0, 3, n)]
    if fewer_holes:
        holes_a = [max(h, 1) for h in holes_a]
        holes_b = [int(rng.integers(0, h)) for h in holes_a]
    else:
        holes_b = [int(h) for h in rng.integers(0, 3, n)]
    m = n if rng.random() < 0.8 else int(rng.integers(1, 4))
    holes_b = (holes_b + [0] * m)[:m]
    return compound(rng, n, holes_a), compound(rng, m, holes_b, thin=thin)


def moved(shape: Shape, scale: float, shift: complex) -> Shape:
    return Shape([z * scale + shift for z in shape.contours], shape.holes)


TRANSFORMS = st.sampled_from([(1e-6, 0), (1e-3, 0), (1e3, 0), (1e6, 0),
                              (1.0, 1e6 + 1e6j), (1e-6, 3e6 - 1e6j), (1e6, -1e6j)])


# -- pairs are scale- and shift-free ------------------------------------------------------


@SETTINGS
@given(seed=SEEDS, transform=TRANSFORMS, which=st.sampled_from(["a", "b", "both"]))
def test_pairs_do_not_change_when_a_shape_is_scaled_or_moved(seed, transform, which):
    a, b = pair_for(seed)
    want = match_shapes(a, b, frames=Q).pairs
    k, shift = transform
    a2 = moved(a, k, shift) if which in ("a", "both") else a
    b2 = moved(b, k, shift) if which in ("b", "both") else b
    assert match_shapes(a2, b2, frames=Q).pairs == want
    assert match_contours(a2, b2) == match_contours(a, b)


# -- an unpaired hole stays inside ----------------------------------------------------------


def _region(shape: Shape, outer: int) -> shapely.Polygon:
    """Contour ``outer`` of ``shape`` minus its holes, as a polygon."""
    inner = [shape.contours[h] for h in range(len(shape))
             if shape.holes[h] and shape.parents()[h] == outer]
    ring = shape.contours[outer]
    return shapely.Polygon(np.c_[ring.real, ring.imag],
                           [np.c_[z.real, z.imag] for z in inner])


def _check_unpaired_holes(src: Shape, dst: Shape, pairs, points) -> int:
    """Every hole of ``src`` without a partner whose outer has one: its point in ``dst``
    lies in the partner's region, 2% of ``dst``'s box clear of its edges, or at the
    region's pole where nothing there has that clearance. Returns how many it checked."""
    partner = {i: j for i, j in pairs if i is not None and j is not None}
    centre, size = dst.box()
    seen = 0
    for (i, j), p in zip(pairs, points, strict=True):
        if i is None or j is not None or not src.holes[i]:
            continue
        outer = src.parents()[i]
        if outer is None or partner.get(outer) is None:
            continue
        region = _region(dst, partner[outer])
        pt = shapely.Point(p.real, p.imag)
        assert region.contains(pt), (i, p)
        clear = region.exterior.distance(pt)
        for ring in region.interiors:
            clear = min(clear, ring.distance(pt))
        if clear < 0.02 * size * (1 - 1e-9):
            # nothing in the region has that clearance: the point is the region's pole
            pole = complex(dst._features().places[partner[outer]] * size + centre)
            assert abs(p - pole) <= 1e-9 * size, (i, p, pole)
            inscribed = shapely.maximum_inscribed_circle(region, 1e-4 * size)
            assert shapely.length(inscribed) < 0.02 * size
        seen += 1
    return seen


@SETTINGS
@given(seed=SEEDS, thin=st.booleans())
def test_an_unpaired_hole_shrinks_to_a_point_inside_its_outers_partner(seed, thin):
    a, b = pair_for(seed, thin=thin, fewer_holes=True)
    m = match_shapes(a, b, frames=Q)
    # shrinking: A's holes without a partner end at a point of B (their zq)
    _check_unpaired_holes(a, b, m.pairs, [z[0] for z in m.zq])
    # growing: B to A, A's holes without a partner start at a point of B (their z0)
    back = match_shapes(b, a, frames=Q)
    _check_unpaired_holes(a, b, [(j, i) for i, j in back.pairs], [z[0] for z in back.z0])


def test_the_unpaired_hole_examples_have_unpaired_holes():
    # the property above is not empty: over its first seeds, many holes are checked,
    # some of them in a sliver where the pole is the only place
    checked = thin_poles = 0
    for seed in range(30):
        a, b = pair_for(seed, thin=bool(seed % 2), fewer_holes=True)
        m = match_shapes(a, b, frames=Q)
        checked += _check_unpaired_holes(a, b, m.pairs, [z[0] for z in m.zq])
        if seed % 2:
            partner = {i: j for i, j in m.pairs if i is not None and j is not None}
            for i, j in m.pairs:
                if (j is None and a.holes[i] and a.parents()[i] is not None
                        and partner.get(a.parents()[i]) == 0):
                    thin_poles += 1
    assert checked >= 20
    assert thin_poles >= 3


# -- no NaN ---------------------------------------------------------------------------------


@SETTINGS
@given(seed=SEEDS, exp_a=st.integers(-150, 13), exp_b=st.integers(-150, 13),
       shift=st.sampled_from([0.0, 1.0, -1.0]), mode=st.sampled_from(["linear", "hfs"]))
def test_no_nan_for_finite_input_within_the_limits(seed, exp_a, exp_b, shift, mode):
    a, b = pair_for(seed)
    ka, kb = 10.0 ** exp_a, 10.0 ** exp_b
    # moved by up to ten times its own size (1e14 at most: coordinates stay below 1e15)
    a2 = moved(a, ka, shift * 10 * ka * (1 + 1j))
    b2 = moved(b, kb, -shift * 10 * kb)
    out = interpolate_shapes(a2, b2, Q, mode)
    assert np.isfinite(out.frames).all()
    assert np.isfinite(filled_areas(out.frames, out.offsets, out.holes)).all()
    q = compound_quality(out.frames, out.offsets, out.holes, crossings=False)
    assert np.isfinite(q.perimeter).all() and np.isfinite(q.from_start).all()
    m = match_shapes(a2, b2, frames=Q)
    assert 0 <= crossing_frames(m, Q) <= 8 * Q - 1


# -- the check never does worse than place alone ---------------------------------------------


@SETTINGS
@given(seed=SEEDS)
def test_the_pairing_never_crosses_more_than_the_pairing_by_place(seed):
    a, b = pair_for(seed)
    m = match_shapes(a, b, frames=Q)
    by_place = match_shapes(a, b, pairs=match_contours(a, b, by="place"), frames=Q)
    assert (crossing_frames(m, Q)
            <= crossing_frames(by_place, Q))


@pytest.mark.slow
@settings(max_examples=300, deadline=None, derandomize=True, database=None)
@given(seed=SEEDS)
def test_the_pairing_never_crosses_more_than_the_pairing_by_place_long(seed):
    a, b = pair_for(seed)
    m = match_shapes(a, b, frames=Q)
    by_place = match_shapes(a, b, pairs=match_contours(a, b, by="place"), frames=Q)
    assert (crossing_frames(m, Q)
            <= crossing_frames(by_place, Q))


def test_the_crossing_property_examples_exercise_the_check():
    # the property above is not empty: over its first seeds the pairing the cost chose
    # often crosses, and the check then often finds a pairing that crosses less
    from fdstudio.core.keyframes import match_chain

    crossing = improved = 0
    for seed in range(60):
        a, b = pair_for(seed)
        by_cost = match_chain([a, b], frames=[Q], check=False).pair(0)
        before = crossing_frames(by_cost, Q)
        after = crossing_frames(match_shapes(a, b, frames=Q), Q)
        assert after <= before
        crossing += before > 0
        improved += after < before
    assert crossing >= 5
    assert improved >= 2
