"""The key chain's fast alignment is ``match_pair``'s, bit for bit (docs/math.md §11, §15)."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from fdstudio.core import Shape, match_pair, preset
from fdstudio.core.curves import matched_end, matched_ends
from fdstudio.core.keyframes import match_chain

SEEDS = st.integers(0, 2**32 - 1)


def _curve(rng: np.random.Generator, n: int) -> np.ndarray:
    kind = rng.integers(0, 4)
    if kind == 0:  # a random star-like polygon, far from the origin at times
        t = np.sort(rng.random(n)) * 2 * np.pi
        z = (1 + 0.5 * rng.random(n)) * np.exp(1j * t)
    elif kind == 1:  # a preset, either way round, any start
        z = preset(str(rng.choice(["heart", "star:5", "circle", "polygon:6"])), n)
        z = np.roll(z[:: int(rng.choice([-1, 1]))], int(rng.integers(0, n)))
    elif kind == 2:  # nearly flat: orientation 0 or a sign decided by rounding
        x = np.linspace(0.0, 1.0, n)
        z = x + 1j * (x * 1e-9 + 1e-17 * rng.standard_normal(n))
    else:  # any points
        z = rng.standard_normal(n) + 1j * rng.standard_normal(n)
    scale = 10.0 ** rng.uniform(-6, 6)
    return np.ascontiguousarray(scale * z + complex(*rng.normal(0, 1e3 * scale, 2)))


@settings(max_examples=300, deadline=None)
@given(SEEDS, st.integers(3, 130), st.integers(3, 130), st.sampled_from(["same", "n"]),
       st.sampled_from(["arclength", "pseudo"]), st.booleans(), st.booleans())
def test_matched_end_is_match_pairs_end_bit_for_bit(seed, n0, nq, which, method,
                                                    align_start, orient):
    rng = np.random.default_rng(seed)
    z0, zq = _curve(rng, n0), _curve(rng, nq)
    n = n0 if which == "same" else max(n0, nq) + int(rng.integers(0, 9))
    want = match_pair(z0, zq, n, method, align_start=align_start,
                      match_orientation=orient)[1]
    got = matched_end(z0, zq, n, method, align_start=align_start, match_orientation=orient)
    assert got.dtype == want.dtype and got.shape == want.shape
    assert got.tobytes() == want.tobytes()
    assert not np.shares_memory(got, zq) and got.flags.writeable


@settings(max_examples=150, deadline=None)
@given(SEEDS, st.integers(1, 12), st.sampled_from(["arclength", "pseudo"]), st.booleans(),
       st.booleans())
def test_matched_ends_is_matched_end_of_each_bit_for_bit(seed, count, method, align_start,
                                                         orient):
    # a batch of curves, several of each N (aligned together in one array) and some alone
    rng = np.random.default_rng(seed)
    ns = [int(rng.choice([5, 16, 31, 64])) for _ in range(count)]
    refs = [_curve(rng, n) if rng.random() < 0.8 else _curve(rng, int(rng.integers(3, 70)))
            for n in ns]
    zs = [_curve(rng, int(rng.integers(3, 90))) for _ in ns]
    got = matched_ends(refs, zs, ns, method, align_start=align_start, match_orientation=orient)
    assert len(got) == count
    for ref, z, n, g in zip(refs, zs, ns, got, strict=True):
        want = matched_end(ref, z, n, method, align_start=align_start, match_orientation=orient)
        assert g.dtype == want.dtype and g.shape == want.shape
        assert g.tobytes() == want.tobytes()
        assert not np.shares_memory(g, z) and g.flags.writeable


def test_matched_ends_reverses_and_aligns_rows_of_one_n_as_one_by_one():
    # every row of one N: some run the other way, every start shifted
    z = preset("heart", 48)
    zs = [np.roll(z[::(-1) ** k], 7 * k) * (1 + 0.1 * k) for k in range(9)]
    refs = [z] * 9
    got = matched_ends(refs, zs, [48] * 9)
    for k, g in enumerate(got):
        assert g.tobytes() == matched_end(z, zs[k], 48).tobytes()
        assert np.allclose(g / (1 + 0.1 * k), z)  # each brought back onto the heart


def test_matched_end_takes_what_match_pair_takes():
    z = preset("heart", 40)
    view = np.repeat(z, 2)[::2]  # not contiguous
    for a in (view, list(z), z.astype(np.complex64)):
        assert (matched_end(a, z[::-1], 40).tobytes()
                == match_pair(a, z[::-1], 40)[1].tobytes())


def _keys(seed: int) -> list[Shape]:
    rng = np.random.default_rng(seed)
    keys = []
    for _ in range(3):
        contours = []
        for c in range(12):
            z = preset(f"star:{3 + c % 4}:{0.4 + 0.3 * rng.random():.3f}", 30 + 5 * (c % 3))
            z = z * np.exp(1j * rng.random() * 6) * (0.5 + 0.4 * rng.random())
            contours.append(complex(c % 4 * 3, c // 4 * 3) + np.roll(z, int(rng.integers(30))))
        keys.append(Shape(contours, [False] * len(contours)))
    return keys


@pytest.mark.parametrize("total", [None, 900])
def test_a_chain_aligns_each_contour_as_match_pair_does(total):
    keys = _keys(7)
    chain = match_chain(keys, total_points=total)
    for k in range(1, len(keys)):
        for t, m in enumerate(chain.members):
            c = m[k]
            if c is None or m[k - 1] is None:
                continue
            ref = chain.polygons(k - 1)[t]
            want = match_pair(ref, keys[k].contours[c], int(chain.ns[t]))[1]
            assert chain.polygons(k)[t].tobytes() == want.tobytes()
