"""Crossings of assignments put together part by part (``core.auto_cross.PartCrossings``):
the rows and counts of every assignment are the whole-shape check's exactly, a bound
stops the check without changing what it answers, and each part is swept once."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from fdstudio.core import auto_cross, auto_score, preset
from fdstudio.core.auto_cross import PartCrossings, block_order
from fdstudio.core.compound_quality import _reached
from fdstudio.core.quality import crossing_counts


def candidates(rng: np.random.Generator, sizes: list[int], per: int, f: int, grid: bool):
    """Per contour pair, ``per`` candidate paths of ``f`` rows: random reals (many
    crossings) or points of a small integer grid (touches, shared vertices, overlaps),
    some moving a preset about (few crossings)."""
    out = []
    for j, n in enumerate(sizes):
        rows = []
        for i in range(per):
            if grid:
                z = rng.integers(0, 5, (f, n)) + 1j * rng.integers(0, 5, (f, n))
            elif i % 2:
                s = np.linspace(0.0, 1.0, f)[:, None]
                base = preset(f"circle@{n}") * (0.4 + 0.3 * j)
                z = base * (1 - s) + np.roll(base, int(rng.integers(n))) * s + j * 0.3
            else:
                z = rng.normal(size=(f, n)) + 1j * rng.normal(size=(f, n))
            rows.append(z.astype(complex))
        out.append(rows)
    return out


def assembled(parts, assign, o):
    return np.concatenate([parts[j][i] for j, i in enumerate(assign)], axis=1)


@given(st.integers(0, 2**32 - 1), st.lists(st.integers(3, 9), min_size=2, max_size=4),
       st.booleans(), st.integers(1, 40))
@settings(max_examples=60, deadline=None)
def test_rows_and_counts_are_the_whole_shapes(seed, sizes, grid, f):
    rng = np.random.default_rng(seed)
    fine = candidates(rng, sizes, 3, f, grid)
    frames = candidates(rng, sizes, 3, 5, grid)
    o = np.concatenate(([0], np.cumsum(sizes)))
    c = len(sizes)
    exempt = [(0, 1)] if rng.random() < 0.5 else []
    pc = PartCrossings(o, exempt, lambda g, j, i: (fine if g == "fine" else frames)[j][i])
    for _ in range(8):  # assignments sharing parts, in any order
        assign = [int(x) for x in rng.integers(0, 3, c)]
        z = assembled(fine, assign, o)
        want = auto_score.crossing_rows(z, o, exempt)
        got, whole = pc.rows(assign)
        assert whole
        np.testing.assert_array_equal(got, want)
        shown = assembled(frames, assign, o)
        np.testing.assert_array_equal(pc.counts(assign, shown), crossing_counts(shown, o))
        # a bound: past it the check stops (and says so); within it, the same rows
        n_in = int(np.count_nonzero(want[1:-1]))
        for limit in {0, n_in - 1, n_in, n_in + 3} - {-1}:
            rows, within = pc.rows(assign, limit)
            assert within == (n_in <= limit)
            if within:
                np.testing.assert_array_equal(rows, want)
            else:
                assert not (rows & ~want).any()  # what it found is there


def test_each_part_is_swept_once(monkeypatch):
    sizes = [32, 24, 16]
    o = np.concatenate(([0], np.cumsum(sizes)))
    s = np.linspace(0, 1, 33)[:, None]
    # three contours that fold and run over each other in the middle of the path
    paths = [[(1 - s) * preset(f"star:5@{n}") * (1 + 0.2 * j)
              + s * np.roll(preset(f"polygon:4@{n}"), 3 + i) * 0.8 + 0.3 * j
              for i in range(2)] for j, n in enumerate(sizes)]
    pc = PartCrossings(o, [], lambda g, j, i: paths[j][i])
    swept = []
    real = auto_cross._counts

    def counted(z, offsets, prefilter):
        swept.append(z.shape[0])
        return real(z, offsets, prefilter)

    monkeypatch.setattr(auto_cross, "_counts", counted)
    first, _ = pc.rows([0, 0, 0])
    assert first[1:-1].any() and swept  # it crosses, and the sweep was needed
    n = len(swept)
    again, _ = pc.rows([0, 0, 0])
    np.testing.assert_array_equal(again, first)
    assert len(swept) == n  # nothing swept twice
    pc.rows([1, 0, 0])  # only the parts of the pair that changed are new
    z = assembled(paths, [1, 0, 0], o)
    np.testing.assert_array_equal(pc.rows([1, 0, 0])[0], auto_score.crossing_rows(z, o))


def test_block_order_starts_in_the_middle():
    assert block_order(161) == [80, 64, 96, 48, 112, 32, 128, 16, 144, 0, 160]
    assert sorted(block_order(161)) == list(range(0, 161, 16))
    assert block_order(5) == [0]


def test_needs_contours_of_three_vertices():
    with pytest.raises(ValueError, match="three vertices"):
        PartCrossings([0, 2, 6], [], lambda g, j, i: None)
    with pytest.raises(ValueError, match="two contours"):
        PartCrossings([0, 6], [], lambda g, j, i: None)


@given(st.integers(0, 2**32 - 1), st.integers(1, 9), st.integers(0, 20))
@settings(max_examples=80, deadline=None)
def test_reached_is_scipys_connected_components(seed, c, m):
    from scipy.sparse import coo_matrix
    from scipy.sparse.csgraph import connected_components

    rng = np.random.default_rng(seed)
    ci, cj = rng.integers(0, c, m), rng.integers(0, c, m)
    seeds = np.unique(rng.integers(0, c, 1 + m % 3))
    graph = coo_matrix((np.ones(m), (ci, cj)), shape=(c, c))
    _, label = connected_components(graph, directed=False)
    np.testing.assert_array_equal(_reached(c, ci, cj, seeds),
                                  np.flatnonzero(np.isin(label, label[seeds])))


def _pairwise(shown, o):
    """The whole shape's crossings as the sum of its parts': each contour alone and each
    two contours together, less their own."""
    parts = [shown[:, o[j]:o[j + 1]] for j in range(o.size - 1)]
    own = [crossing_counts(p) for p in parts]
    total = sum(own)
    for j in range(len(parts)):
        for k in range(j + 1, len(parts)):
            nj, nk = parts[j].shape[1], parts[k].shape[1]
            both = crossing_counts(np.concatenate((parts[j], parts[k]), axis=1),
                                   np.array([0, nj, nj + nk]))
            total = total + both - own[j] - own[k]
    return total


def test_a_touch_geos_does_not_flag_counts_as_the_whole_shape_counts_it():
    # a square whose corner lies on a diamond's edge (to rounding): GEOS finds the two
    # rings apart, and two contours swept together do not count the touch; the whole
    # shape, swept because contour 0 crosses itself, does (its sweep's boxes are padded
    # by its own width). The counts are the whole shape's.
    z0 = np.array([-0.7571312995306162 - 0.06158968797964874j,
                   0.8631522733254882 - 0.4148374053179072j,
                   0.5734427158299401 + 1.355705798160102j,
                   -0.0944562302578779 + 0.5422486928133731j,
                   0.7469035515345511 - 0.5493815678226727j,
                   0.6666704446066029 - 1.205642823383693j,
                   2.2766358485819578 - 0.5420900124837907j,
                   0.4197111286256393 - 0.7954877426892676j,
                   -0.0352529648365324 - 1.5759593676830819j])
    square = np.array([0.6499999999999999 - 0.35j, 0.6499999999999999 + 0.35j,
                       -0.04999999999999999 + 0.35000000000000003j,
                       -0.05000000000000004 - 0.3499999999999999j])
    diamond = 0.6 + np.exp(0.5j * np.pi * np.arange(4))
    frames = [[z0[None]], [square[None]], [diamond[None]]]
    o = np.array([0, 9, 13, 17])
    shown = np.concatenate((z0, square, diamond))[None]
    whole = crossing_counts(shown, o)
    assert whole[0] != _pairwise(shown, o)[0]  # the case: parts and whole differ
    pc = PartCrossings(o, [], lambda g, j, i: frames[j][i])
    np.testing.assert_array_equal(pc.counts([0, 0, 0], shown), whole)
