"""Crossing frames (core.crossing), the crossing check of matching (core.crossing_check)
and filled areas that count an overlap once (docs/math.md §14)."""

from __future__ import annotations

import numpy as np
import pytest

from fdstudio.core.compound import (
    CompoundFrames,
    MatchedPair,
    Shape,
    compound_quality,
    contour_areas,
    filled_areas,
    interpolate_matched,
    match_contours,
    match_shapes,
)
from fdstudio.core.crossing import frame_crossings, key_contacts, linear_crossings
from fdstudio.core.crossing_check import (
    MatchRules,
    check_grid,
    crossing_frames,
    path_crossing_frames,
    realise,
)
from fdstudio.core.keyframes import KeyChain, match_chain


def polygon(corners, per_side: int = 1) -> np.ndarray:
    """A closed polygon through ``corners`` with ``per_side`` vertices a side."""
    c = np.asarray(corners, dtype=complex)
    t = np.arange(per_side) / per_side
    return np.concatenate([a + t * (b - a) for a, b in zip(c, np.roll(c, -1), strict=True)])


def square(cx: complex, half: float, per_side: int = 2) -> np.ndarray:
    return polygon([cx - half - half * 1j, cx + half - half * 1j, cx + half + half * 1j,
                    cx - half + half * 1j], per_side)


def circle(c: complex, r: float, n: int = 48, clockwise: bool = False) -> np.ndarray:
    z = c + r * np.exp(2j * np.pi * np.arange(n) / n)
    return z[::-1].copy() if clockwise else z


def brute_cross(z: np.ndarray, offsets, exempt=()) -> bool:
    """Any proper crossing in one frame, by every pair of edges (the definition)."""
    o = np.asarray(offsets)
    n = z.size
    cid = np.repeat(np.arange(o.size - 1), np.diff(o))
    nxt = np.arange(1, n + 1)
    nxt[o[1:] - 1] = o[:-1]
    skip = {tuple(sorted(map(int, p))) for p in exempt}

    def cross(a, b):
        return a.real * b.imag - a.imag * b.real

    for i in range(n):
        for j in range(i + 1, n):
            if cid[i] == cid[j] and (nxt[i] == j or nxt[j] == i):
                continue
            if cid[i] != cid[j] and (int(cid[i]), int(cid[j])) in skip:
                continue
            p, r = z[i], z[nxt[i]] - z[i]
            q, w = z[j], z[nxt[j]] - z[j]
            if (cross(r, q - p) * cross(r, q + w - p) < 0
                    and cross(w, p - q) * cross(w, p + r - q) < 0):
                return True
    return False


def pair_of(z0s, z1s) -> MatchedPair:
    ns = [z.size for z in z0s]
    o = np.concatenate(([0], np.cumsum(ns))).astype(np.int64)
    pairs = tuple((k, k) for k in range(len(ns)))
    return MatchedPair(tuple(z0s), tuple(z1s), pairs, o, (False,) * len(ns))


# -- the counter on constructed cases ------------------------------------------------------


def test_two_squares_sliding_through_each_other():
    # B (half side 0.5, at height 0.3) slides from x = 4.03 to x = -3.97 through A, the
    # square [-1, 1]²: an outline crosses A's while B straddles x = 1 or x = -1, that is
    # for x in (0.5, 1.5) or (-1.5, -0.5): s in (0.31625, 0.44125) and (0.56625, 0.69125)
    a = square(0, 1.0)
    z0 = np.concatenate((a, square(4.03 + 0.3j, 0.5)))
    z1 = np.concatenate((a, square(-3.97 + 0.3j, 0.5)))
    o = np.array([0, a.size, 2 * a.size])
    g = 80
    s = np.arange(1, g) / g
    want = set(range(26, 36)) | set(range(46, 56))
    got = linear_crossings(z0, z1, o, s)
    assert set((np.flatnonzero(got) + 1).tolist()) == want
    frames = z0[None, :] + s[:, None] * (z1 - z0)[None, :]
    assert set((np.flatnonzero(frame_crossings(frames, o)) + 1).tolist()) == want
    assert [brute_cross(f, o) for f in frames] == got.tolist()
    # the segment's path at Q = 10 on the 8x grid: 20 crossing frames of 79
    m = pair_of([a, square(4.03 + 0.3j, 0.5)], [a, square(-3.97 + 0.3j, 0.5)])
    fine = path_crossing_frames(m, 10)
    assert fine.shape == (81,) and not fine[0] and not fine[-1]
    assert set(np.flatnonzero(fine).tolist()) == want
    assert crossing_frames(m, 10, unit=False) == 20
    assert crossing_frames(m, 10) == 20  # each end in its box: here a shift per frame
    # with a law the grid is s(q) of that law on 80 steps: the same path, other frames
    eased = path_crossing_frames(m, 10, law="ease")
    f_eased = interpolate_matched(m, 80, "linear", law="ease").frames
    assert eased[1:-1].tolist() == frame_crossings(f_eased[1:-1], o).tolist()


def test_a_fold_between_two_frames_is_found_only_on_the_finer_grid():
    # vertex 3 sweeps across edge 0 (from (-1, 0) to (1, 0)) and past its end: edge 2
    # crosses edge 0 for s in (0.12, 0.17) only, between frames 1 and 2 of Q = 10
    z0 = np.array([-1 + 0j, 1 + 0j, 1 + 1j, -0.2 + 0.06j])
    z1 = np.array([-1 + 0j, 1 + 0j, 1 + 1j, -5.2 - 0.44j])
    o = np.array([0, 4])
    q = 10
    frames = z0[None, :] + (np.arange(q + 1) / q)[:, None] * (z1 - z0)[None, :]
    assert not frame_crossings(frames, o).any()  # the frames themselves never cross
    fine = linear_crossings(z0, z1, o, check_grid(q))
    assert (np.flatnonzero(fine) + 1).tolist() == [10, 11, 12, 13]  # s = 0.125 … 0.1625
    fine_frames = z0[None, :] + check_grid(q)[:, None] * (z1 - z0)[None, :]
    assert [brute_cross(f, o) for f in fine_frames] == fine.tolist()
    m = pair_of([z0], [z1])
    assert crossing_frames(m, q, unit=False) == 4
    assert path_crossing_frames(m, q, "linear").sum() == 4


def test_outers_that_overlap_in_the_keys_do_not_cross():
    a0, a1 = circle(0, 1.0), circle(0.3, 1.0)
    b0, b1 = circle(1.5 + 0.1j, 1.0), circle(1.2 + 0.1j, 1.1)
    z0, z1 = np.concatenate((a0, b0)), np.concatenate((a1, b1))
    o = np.array([0, a0.size, 2 * a0.size])
    assert key_contacts(z0, z1, o).tolist() == [[0, 1]]
    s = check_grid(10)
    assert linear_crossings(z0, z1, o, s).all()  # their outlines cross in every frame
    assert not linear_crossings(z0, z1, o, s, key_contacts(z0, z1, o)).any()
    m = pair_of([a0, b0], [a1, b1])
    assert crossing_frames(m, 10) == 0
    assert path_crossing_frames(m, 10, "hfs").sum() == 0
    # overlapping in one key is enough; apart in both, the overlap in between counts
    m1 = pair_of([a0, b0], [a1, circle(4.0, 1.0)])
    assert key_contacts(m1.start, m1.end, m1.offsets).tolist() == [[0, 1]]
    assert crossing_frames(m1, 10) == 0
    m2 = pair_of([a0, circle(-3.0, 0.5)], [a1, circle(3.0, 0.5)])
    assert key_contacts(m2.start, m2.end, m2.offsets).size == 0
    assert crossing_frames(m2, 10) > 0


def test_a_hole_crossing_its_outer_counts():
    # the hole leaves its outer through the wall x = 2: inside in key 0, outside in key 1,
    # crossing while its centre is in (1.5, 2.5), that is s in (0.625, 0.875)
    outer = square(0, 2.0, 8)
    # (47 vertices: none of them lands exactly on the wall at a grid frame, where the
    # outline would pass through a vertex, which no pair of edges crosses properly)
    z0 = np.concatenate((outer, circle(-1.0, 0.5, 47, clockwise=True)))
    z1 = np.concatenate((outer, circle(3.0, 0.5, 47, clockwise=True)))
    o = np.array([0, outer.size, z0.size])
    assert key_contacts(z0, z1, o).size == 0
    hits = linear_crossings(z0, z1, o, check_grid(10), key_contacts(z0, z1, o))
    assert (np.flatnonzero(hits) + 1).tolist() == list(range(51, 70))


def test_stop_ends_the_count_early_and_is_exact_below_it():
    a = square(0, 1.0)
    z0 = np.concatenate((a, square(4.03 + 0.3j, 0.5)))
    z1 = np.concatenate((a, square(-3.97 + 0.3j, 0.5)))
    o = np.array([0, a.size, 2 * a.size])
    s = check_grid(10)
    full = linear_crossings(z0, z1, o, s)
    assert 1 <= linear_crossings(z0, z1, o, s, stop=0).sum() <= full.sum()
    assert (linear_crossings(z0, z1, o, s, stop=20) == full).all()  # 20 is not exceeded


@pytest.mark.parametrize("seed", range(40))
def test_linear_crossings_are_the_frames_crossings(seed):
    rng = np.random.default_rng(seed)
    c = int(rng.integers(1, 4))
    sizes = rng.integers(3, 9, c)
    o = np.concatenate(([0], np.cumsum(sizes)))
    z0 = rng.normal(size=o[-1]) + 1j * rng.normal(size=o[-1])
    z1 = z0 + rng.uniform(0.05, 2.0) * (rng.normal(size=o[-1]) + 1j * rng.normal(size=o[-1]))
    s = np.sort(rng.uniform(0, 1, 12))
    exempt = key_contacts(z0, z1, o) if seed % 2 else None
    got = linear_crossings(z0, z1, o, s, exempt)
    frames = z0[None, :] + s[:, None] * (z1 - z0)[None, :]
    ex = np.zeros((0, 2)) if exempt is None else exempt
    assert got.tolist() == [brute_cross(f, o, ex) for f in frames]
    assert got.tolist() == frame_crossings(frames, o, exempt).tolist()


def test_linear_crossings_refuse_what_is_not_a_path():
    z = circle(0, 1.0, 8)
    with pytest.raises(ValueError, match="non-decreasing"):
        linear_crossings(z, z, [0, 8], [0.5, 0.2])
    with pytest.raises(ValueError, match="8 and 7"):
        linear_crossings(z, z[:7], [0, 8], [0.5])
    with pytest.raises(ValueError, match="offsets"):
        linear_crossings(z, z, [0, 7], [0.5])
    with pytest.raises(ValueError, match="finite"):
        linear_crossings(np.where(np.arange(8) == 3, np.nan, z), z, [0, 8], [0.5])


def test_casting_is_checked_with_its_phases_scaled():
    m = pair_of([circle(0, 1.0, 32)], [square(0.2, 0.8, 8)])
    fine = path_crossing_frames(m, 12, "cast", phases=(3, 6, 3))
    ref = interpolate_matched(m, 96, "cast", phases=(24, 48, 24)).frames
    assert fine.shape == (97,)
    assert fine[1:-1].tolist() == frame_crossings(ref[1:-1], m.offsets).tolist()
    with pytest.raises(ValueError, match="frame by frame"):
        path_crossing_frames(m, 12, "hfs", frame_nu=[(3, 2)])


# -- the crossing check --------------------------------------------------------------------


def trading_holes(d: float = 1.75):
    """A plate with two holes 2d apart that trade sizes (r = 1 and 2.2)."""
    plate = polygon([-8 - 4j, 8 - 4j, 8 + 4j, -8 + 4j], 16)
    a = Shape([plate, circle(-d, 1.0, clockwise=True), circle(d, 2.2, clockwise=True)])
    b = Shape([plate, circle(-d, 2.2, clockwise=True), circle(d, 1.0, clockwise=True)])
    return a, b


def test_the_check_pairs_close_holes_by_place_when_the_cost_swaps_them():
    # 3.5 apart in a box of 16: closer than a quarter of the box, so the cost swaps the
    # holes (small with small) and they pass through each other; by place they do not
    a, b = trading_holes()
    by_cost = match_contours(a, b)
    assert by_cost == [(0, 0), (1, 2), (2, 1)]
    assert match_contours(a, b, by="place") == [(0, 0), (1, 1), (2, 2)]
    swapped = match_shapes(a, b, pairs=by_cost, frames=10)
    assert crossing_frames(swapped, 10) > 30
    m = match_shapes(a, b, frames=10)
    assert m.pairs == ((0, 0), (1, 1), (2, 2))
    assert crossing_frames(m, 10) == 0
    assert path_crossing_frames(m, 10, "linear").sum() == 0
    # the chain of keys checks every segment the same way
    chain = KeyChain([a, b, a], [0, 10, 20], {"mode": "linear"})
    assert chain.chain.pair(0).pairs == ((0, 0), (1, 1), (2, 2))
    assert chain.chain.pair(1).pairs == ((0, 0), (1, 1), (2, 2))
    assert match_chain([a, b], check=False).pair(0).pairs == tuple(by_cost)


def test_the_check_never_changes_pairs_fixed_by_hand_or_pinned():
    a, b = trading_holes()
    fixed = match_shapes(a, b, pairs=[(1, 2)], frames=10)
    assert fixed.pairs == ((0, 0), (1, 2), (2, 1))
    # a pin on hole 1 of A (its left edge) to hole 2 of B ties that pair as the cost made it
    pin = ((-2.75, 0.0), (0.75, 0.0))
    pinned = match_shapes(a, b, pins=[pin], frames=10)
    assert pinned.pairs == ((0, 0), (1, 2), (2, 1))


def test_the_check_is_the_same_for_a_key_scaled_or_moved():
    a, b = trading_holes()
    m = match_shapes(a, b, pairs=match_contours(a, b), frames=10)
    n = crossing_frames(m, 10)
    for k, shift in ((1e-6, 0), (1e6, 0), (1.0, 1e6 + 1e6j)):
        b2 = Shape([z * k + shift for z in b.contours])
        m2 = match_shapes(a, b2, pairs=match_contours(a, b), frames=10)
        assert crossing_frames(m2, 10) == n
        assert match_shapes(a, b2, frames=10).pairs == ((0, 0), (1, 1), (2, 2))


def test_realise_is_the_two_key_chain_bit_for_bit():
    rng = np.random.default_rng(5)

    def shape():
        cs = []
        for k in range(int(rng.integers(1, 4))):
            c = complex(6 * k, rng.random())
            wob = 1 + 0.2 * np.sin(3 * np.linspace(0, 2 * np.pi, 24, endpoint=False))
            cs.append(c + 2 * wob * np.exp(2j * np.pi * np.arange(24) / 24))
            if rng.random() < 0.6:
                cs.append(circle(c + 0.3, 0.6, int(rng.integers(12, 30)), clockwise=True))
        return Shape(cs)

    for _ in range(12):
        a, b = shape(), shape()
        base = match_contours(a, b)
        outers_a = [i for i in range(len(a)) if not a.holes[i]]
        outers_b = [int(j) for j in rng.permutation([j for j in range(len(b))
                                                     if not b.holes[j]])]
        other = match_contours(a, b, list(zip(outers_a, outers_b, strict=False)))
        for total in (None, 400):
            rules = MatchRules(total, "arclength", True, True, 16)
            ref = match_chain([a, b], total, pairs=[base], check=False).pair(0)
            for pairs in (base, other):
                want = match_chain([a, b], total, pairs=[pairs], check=False).pair(0)
                for reference in (None, ref):
                    got = realise(a, b, pairs, rules, reference=reference)
                    assert got.pairs == want.pairs and got.holes == want.holes
                    assert np.array_equal(got.offsets, want.offsets)
                    for x, y in zip(got.z0 + got.zq, want.z0 + want.zq, strict=True):
                        assert np.array_equal(x, y)


def test_a_chain_matched_with_the_check_crosses_less():
    # what the check reads: a chain matched with it has no more crossing frames in any
    # segment than the same chain matched without it
    a, b = trading_holes()
    with_check = match_chain([a, b, a], frames=[10, 10])
    without = match_chain([a, b, a], frames=[10, 10], check=False)
    for i in range(2):
        assert (crossing_frames(with_check.pair(i), 10)
                < crossing_frames(without.pair(i), 10))


def test_a_segment_with_no_other_pairing_is_not_counted(monkeypatch):
    # one contour in each key, or few contours whose pairings by place and by form are
    # the cost's: there is no other pairing, so the check counts nothing (on a
    # 65,536-vertex outline its count took minutes); the chain is the unchecked one
    import fdstudio.core.crossing_check as cc
    from fdstudio import core

    def no_count(*args, **kwargs):
        raise AssertionError("a segment with one contour each was counted")

    keys = [Shape([core.preset(p)]) for p in ("star:5@64", "fig1c@64", "heart@64")]
    # and a key of two contours whose pairings by place and by form are the cost's
    keys.append(Shape([core.preset("circle@64"), 0.2 * core.preset("star:5@32") + 3.0]))
    without = match_chain(keys, frames=[10, 10, 10], check=False)
    monkeypatch.setattr(cc, "_count", no_count)
    checked = match_chain(keys, frames=[10, 10, 10])
    for i in range(3):
        assert checked.pair(i).pairs == without.pair(i).pairs
        for x, y in zip(checked.pair(i).z0 + checked.pair(i).zq,
                        without.pair(i).z0 + without.pair(i).zq, strict=True):
            assert x.tobytes() == y.tobytes()


def test_a_segment_with_a_contour_too_large_to_count_is_not_checked(monkeypatch):
    # past CHECK_MAX_VERTICES the cost's pairing stands uncounted; at the limit it is
    # counted (the pairing by form differs here: the heart with the small circle)
    import fdstudio.core.crossing_check as cc
    from fdstudio import core

    calls = []
    real = cc._count
    monkeypatch.setattr(cc, "_count", lambda *a, **k: calls.append(1) or real(*a, **k))
    n = 128
    keys = [Shape([core.preset(f"heart@{n}")]),
            Shape([core.preset(f"circle@{n}"), 0.2 * core.preset("circle@32") + 3.0])]
    match_chain(keys, frames=[10])
    assert calls  # within the limit: counted
    calls.clear()
    monkeypatch.setattr(cc, "CHECK_MAX_VERTICES", n - 1)
    assert (match_chain(keys, frames=[10]).pair(0).pairs
            == match_chain(keys, frames=[10], check=False).pair(0).pairs)
    assert not calls


# -- filled areas --------------------------------------------------------------------------


def test_filled_area_of_two_overlapping_squares_counts_the_overlap_once():
    z = np.concatenate((square(1 + 1j, 1.0), square(2 + 2j, 1.0)))  # [0,2]² and [1,3]²
    o = np.array([0, 8, 16])
    assert contour_areas(z, o).sum() == pytest.approx(8.0)
    assert filled_areas(z, o)[0] == pytest.approx(7.0, rel=1e-12)
    apart = np.concatenate((square(1 + 1j, 1.0), square(6 + 6j, 1.0)))
    assert filled_areas(apart, o)[0] == 8.0
    # a square sliding over another: 8, then 8 - 1.5, then 8 - 3 (B is [x, x+2] x [0.5, 2.5])
    frames = np.stack([np.concatenate((square(1 + 1j, 1.0), square(x + 1 + 1.5j, 1.0)))
                       for x in (4.0, 1.0, 0.0)])
    np.testing.assert_allclose(filled_areas(frames, o), [8.0, 6.5, 5.0], rtol=1e-12)
    q = compound_quality(frames, o, crossings=False)
    np.testing.assert_allclose(q.area, [8.0, 6.5, 5.0], rtol=1e-12)


def test_filled_area_with_holes_islands_and_an_outer_over_a_hole():
    o3 = np.array([0, 8, 16, 24])
    # an island inside a hole inside an outer: 16 - 4 + 1
    island = np.concatenate((square(2 + 2j, 2.0), square(2 + 2j, 1.0)[::-1],
                             square(2 + 2j, 0.5)))
    assert filled_areas(island, o3, [False, True, False])[0] == pytest.approx(13.0)
    # a second outer over the hole fills it again (non-zero winding: 1 - 1 + 1)
    over = np.concatenate((square(1 + 1j, 1.0), square(1 + 1j, 0.5)[::-1],
                           square(1 + 1j, 0.6)))
    assert filled_areas(over, o3, [False, True, False])[0] == pytest.approx(4.0)
    # two overlapping holes in one outer take their union away
    holes = np.concatenate((square(0, 3.0), square(-0.5, 1.0)[::-1], square(0.5, 1.0)[::-1]))
    assert filled_areas(holes, o3, [False, True, True])[0] == pytest.approx(36 - 6)
    # without hole flags, the holes are the contours of negative area in frame 0
    assert filled_areas(holes, o3)[0] == pytest.approx(36 - 6)


def test_filled_area_of_frames_whose_outers_merge():
    a = Shape([circle(-1.2, 1.0, 64), circle(1.2, 1.0, 64)])
    b = Shape([circle(-0.4, 1.0, 64), circle(0.4, 1.0, 64)])
    m = match_shapes(a, b, pairs=[(0, 0), (1, 1)])
    f = interpolate_matched(m, 8, "linear").frames
    area = filled_areas(f, m.offsets, m.holes)
    summed = contour_areas(f, m.offsets).sum(axis=1)
    # apart at first (the sum), overlapping at the end: less than the sum
    assert area[0] == summed[0]
    assert area[-1] < summed[-1] - 0.5
    # lens of two unit discs 0.8 apart: 2·acos(0.4) − 0.4·√(4 − 0.64) each side doubled
    lens = 2 * np.arccos(0.4) - 0.4 * np.sqrt(4 - 0.64)
    assert area[-1] == pytest.approx(2 * np.pi - lens, rel=5e-3)  # 64-gons, not circles
    assert isinstance(interpolate_matched(m, 8, "linear"), CompoundFrames)


def test_a_pairings_cost_is_its_pairs_costs_and_one_a_contour_unpaired():
    # the tie-break of the check: the cost match_contours minimises (docs/math.md §14)
    from fdstudio.core.crossing_check import _pairing_cost
    from fdstudio.core.matching import pair_costs

    a, b = trading_holes()
    c = Shape([b.contours[0], b.contours[1]])  # one hole fewer
    table = pair_costs(a, b)
    for pairs in ([(0, 0), (1, 2), (2, 1)], [(0, 0), (1, 1), (2, 2)]):
        assert _pairing_cost(a, b, pairs) == pytest.approx(
            sum(table[i, j] for i, j in pairs), rel=1e-12)
    pairs = match_contours(a, c)
    unpaired = sum(1 for i, j in pairs if i is None or j is None)
    assert unpaired == 1
    assert _pairing_cost(a, c, pairs) == pytest.approx(
        sum(pair_costs(a, c)[i, j] for i, j in pairs if i is not None and j is not None)
        + unpaired, rel=1e-12)
