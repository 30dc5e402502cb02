"""The crossing counter's GEOS prefilter (``core.quality._suspect_rows``): only frames GEOS
cannot clear are swept, and the counts are the sweep's exactly — on random polygons,
touching, overlapping and degenerate contours, tiny and huge coordinates."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from fdstudio.core import auto_score, preset, quality
from fdstudio.core.quality import crossing_counts


def sweep_only(z, offsets=None) -> np.ndarray:
    """The counts without the prefilter: every frame swept."""
    real = quality._suspect_rows
    quality._suspect_rows = lambda _z, _off: None
    try:
        return crossing_counts(z, offsets)
    finally:
        quality._suspect_rows = real


def frames_of(rng: np.random.Generator, f: int, sizes: list[int], grid: bool) -> np.ndarray:
    """F frames of contours of ``sizes``: vertices on a small integer grid (``grid``: many
    exact touches, shared vertices and collinear overlaps) or random reals."""
    n = sum(sizes)
    if grid:
        return rng.integers(0, 4, (f, n)) + 1j * rng.integers(0, 4, (f, n))
    return rng.normal(size=(f, n)) + 1j * rng.normal(size=(f, n))


@given(st.integers(0, 2**32 - 1), st.lists(st.integers(3, 12), min_size=1, max_size=4),
       st.booleans(), st.sampled_from([1.0, 1e-300, 1e15]))
@settings(max_examples=120, deadline=None)
def test_prefiltered_counts_are_the_sweeps(seed, sizes, grid, scale):
    rng = np.random.default_rng(seed)
    z = frames_of(rng, 6, sizes, grid) * scale
    # some contours collapse to a point (an unpaired contour's end), some are a ring of
    # repeated vertices, some frames repeat another's contour shifted onto it
    o = np.concatenate(([0], np.cumsum(sizes)))
    if rng.random() < 0.3:
        j = int(rng.integers(len(sizes)))
        z[int(rng.integers(6)), o[j]:o[j + 1]] = z[0, o[j]]
    if rng.random() < 0.3:
        z[:, 1] = z[:, 0]
    offsets = o if len(sizes) > 1 else None
    np.testing.assert_array_equal(crossing_counts(z, offsets), sweep_only(z, offsets))


@pytest.mark.parametrize("shift", [0.0, 1.0, 0.5, 2.0])
def test_touching_and_overlapping_squares(shift):
    # two unit squares sharing an edge (shift 1), overlapping (0.5), identical (0), apart
    sq = np.array([0, 1, 1 + 1j, 1j], dtype=complex)
    z = np.concatenate((sq, sq + shift))[None, :]
    o = np.array([0, 4, 8])
    np.testing.assert_array_equal(crossing_counts(z, o), sweep_only(z, o))


def test_a_morph_that_folds_counts_the_same():
    z0, zq = preset("star:5@64"), preset("polygon:4@64") * 0.7
    s = np.linspace(0, 1, 41)[:, None]
    spin = np.roll(zq, 17)
    z = (1 - s) * z0 + s * spin  # folds in the middle
    counts = crossing_counts(z)
    assert counts.any() and not counts[[0, -1]].any()
    np.testing.assert_array_equal(counts, sweep_only(z))
    two = np.concatenate((z, z * 0.5 + 0.2), axis=1)
    o = np.array([0, 64, 128])
    np.testing.assert_array_equal(crossing_counts(two, o), sweep_only(two, o))


def test_a_frame_without_a_crossing_is_not_swept(monkeypatch):
    z = np.stack([preset("circle@32") * (1 + 0.1 * k) for k in range(5)])
    calls = []
    real = quality._sweep

    def counted(zz, *args):
        calls.append(zz.shape[0])
        return real(zz, *args)

    monkeypatch.setattr(quality, "_sweep", counted)
    assert not crossing_counts(z).any()
    assert calls == []


@given(st.integers(0, 2**32 - 1), st.lists(st.integers(3, 10), min_size=2, max_size=4),
       st.booleans())
@settings(max_examples=60, deadline=None)
def test_crossing_rows_with_exempt_pairs_are_the_sweeps(seed, sizes, grid):
    rng = np.random.default_rng(seed)
    z = frames_of(rng, 8, sizes, grid)
    o = np.concatenate(([0], np.cumsum(sizes)))
    c = len(sizes)
    exempt = [(j, k) for j in range(c) for k in range(j + 1, c) if rng.random() < 0.5]
    want = sweep_only(z, o)
    for j, k in exempt:
        a, b = z[:, o[j]:o[j + 1]], z[:, o[k]:o[k + 1]]
        both = sweep_only(np.concatenate((a, b), axis=1),
                          np.array([0, a.shape[1], a.shape[1] + b.shape[1]]))
        want = want - (both - sweep_only(a) - sweep_only(b))
    np.testing.assert_array_equal(auto_score.crossing_rows(z, o, exempt), want > 0)


@given(st.integers(0, 2**32 - 1), st.integers(3, 12), st.integers(3, 12), st.integers(1, 9),
       st.booleans(), st.sampled_from([1.0, 1e-300, 1e15]))
@settings(max_examples=200, deadline=None)
def test_between_counts_are_the_two_together_less_their_own(seed, nj, nk, f, grid, scale):
    rng = np.random.default_rng(seed)
    z = frames_of(rng, f, [nj, nk], grid) * scale
    together = sweep_only(z, np.array([0, nj, nj + nk]))
    own = sweep_only(z[:, :nj]) + sweep_only(z[:, nj:])
    np.testing.assert_array_equal(quality.between_counts(z, nj), together - own)


def test_between_counts_of_two_overlapping_rings():
    s = np.exp(2j * np.pi * np.arange(64) / 64)
    z = np.concatenate((s[None], (0.5 + 0.8 * s)[None]), axis=1)
    assert quality.between_counts(z, 64).tolist() == [2]  # two circles meet twice
    assert quality.between_counts(z[:, :64], 64).tolist() == [0]  # one contour: none
