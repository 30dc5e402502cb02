"""Descriptors, synthesis, frequencies, distance and the paper's §2 rules
(docs/math.md §2-3, §7)."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from fdstudio.core import (
    descriptors,
    distance,
    frequencies,
    hfs_order,
    keep_largest,
    lowpass,
    synthesize,
)

SEEDS = st.integers(0, 2**32 - 1)


def random_z(seed: int, n: int, scale: float = 1.0) -> np.ndarray:
    rng = np.random.default_rng(seed)
    offset = rng.normal() + 1j * rng.normal()
    return scale * (rng.normal(size=n) + 1j * rng.normal(size=n)) + offset


def cyclic_maxima(r: np.ndarray) -> np.ndarray:
    """Indices of the strict cyclic local maxima of a real sequence."""
    return np.nonzero((r > np.roll(r, 1)) & (r > np.roll(r, -1)))[0]


def cyclic_minima(r: np.ndarray) -> np.ndarray:
    return cyclic_maxima(-r)


def circ_dist(a, b, n):
    d = np.abs(np.asarray(a, float) - np.asarray(b, float)) % n
    return np.minimum(d, n - d)


# --------------------------------------------------------------------------- round trip


@settings(max_examples=100, deadline=None)
@given(seed=SEEDS, n=st.integers(3, 300))
def test_round_trip_synthesize_descriptors(seed, n):
    z = random_z(seed, n, scale=10.0)
    back = synthesize(descriptors(z))
    np.testing.assert_allclose(back, z, rtol=0, atol=1e-10 * (1 + np.abs(z).max()))
    c = descriptors(z)
    np.testing.assert_allclose(descriptors(synthesize(c)), c, rtol=0, atol=1e-11 * np.abs(z).max())


@settings(max_examples=60, deadline=None)
@given(seed=SEEDS, n=st.integers(3, 128))
def test_descriptors_match_the_defining_sum(seed, n):
    """c(k) = (1/N) Σ_i z[i] e^{-2πi·ik/N}, vertices counted from 0, c in FFT order."""
    z = random_z(seed, n)
    i = np.arange(n)
    k = frequencies(n)
    expected = (z[None, :] * np.exp(-2j * np.pi * np.outer(k, i) / n)).sum(axis=1) / n
    np.testing.assert_allclose(descriptors(z), expected, rtol=0, atol=1e-11 * np.abs(z).max())
    # and the inverse: z[i] = Σ_k c(k) e^{2πi·ik/N}
    c = descriptors(z)
    zz = (c[None, :] * np.exp(2j * np.pi * np.outer(i, k) / n)).sum(axis=1)
    np.testing.assert_allclose(zz, z, rtol=0, atol=1e-10 * np.abs(z).max())


def test_descriptors_and_synthesis_work_on_batches():
    z = np.stack([random_z(s, 17) for s in range(5)])
    c = descriptors(z)
    assert c.shape == (5, 17)
    for row in range(5):
        np.testing.assert_allclose(c[row], descriptors(z[row]), atol=1e-14)
    np.testing.assert_allclose(synthesize(c), z, atol=1e-12)


# --------------------------------------------------------------------------- frequencies


@pytest.mark.parametrize(
    ("n", "expected"),
    [
        (8, [0, 1, 2, 3, 4, -3, -2, -1]),
        (7, [0, 1, 2, 3, -3, -2, -1]),
        (4, [0, 1, 2, -1]),
        (3, [0, 1, -1]),
        (1, [0]),
    ],
)
def test_frequencies_exact(n, expected):
    assert frequencies(n).tolist() == expected


@pytest.mark.parametrize("n", [3, 4, 5, 6, 63, 64, 65, 128, 257])
def test_frequencies_range_even_and_odd(n):
    k = frequencies(n)
    if n % 2 == 0:
        assert sorted(k.tolist()) == list(range(-n // 2 + 1, n // 2 + 1))
    else:
        assert sorted(k.tolist()) == list(range(-(n - 1) // 2, (n - 1) // 2 + 1))
    # FFT order: slot j holds a k congruent to j (mod N)
    assert np.all((k - np.arange(n)) % n == 0)


def test_frequencies_rejects_bad_n():
    with pytest.raises(ValueError):
        frequencies(0)


@settings(max_examples=60, deadline=None)
@given(seed=SEEDS, n=st.integers(3, 200))
def test_c0_is_the_centroid_of_the_vertices(seed, n):
    z = random_z(seed, n, scale=5.0)
    assert descriptors(z)[0] == pytest.approx(z.mean(), abs=1e-12 * (1 + np.abs(z).max()))


@pytest.mark.parametrize("n", [3, 7, 16, 64, 101])
@pytest.mark.parametrize("radius", [0.5, 1.0, 7.25])
def test_sampled_circle_has_only_c1_equal_to_r(n, radius):
    z = radius * np.exp(2j * np.pi * np.arange(n) / n)
    c = descriptors(z)
    assert c[1] == pytest.approx(radius, abs=1e-13 * radius)
    others = np.delete(c, 1)
    assert np.abs(others).max() < 1e-13 * radius


def test_shifting_the_start_vertex_multiplies_ck_by_a_phase():
    """Counting from 1 (the paper) instead of 0 multiplies c(k) by e^{-2πik/N} (docs/math.md §2)."""
    n = 32
    z = random_z(3, n)
    c = descriptors(z)
    c_from_1 = descriptors(np.roll(z, 1))  # the paper's z(1) is our z[0]
    k = frequencies(n)
    np.testing.assert_allclose(c_from_1, c * np.exp(-2j * np.pi * k / n), atol=1e-13)


# --------------------------------------------------------------------------- the |k-1| rule


N_LOBES = 512
LOBE_KS = [2, 3, 4, 5, 8, 13, -1, -2, -3, -4, -7, -13]


def shape_c1_plus(k: int, a: float, theta: float, n: int = N_LOBES, radius: float = 1.0):
    c = np.zeros(n, dtype=complex)
    c[1] = radius
    c[k] = a * np.exp(1j * theta)
    return synthesize(c)


@pytest.mark.parametrize("k", LOBE_KS)
@pytest.mark.parametrize("theta", [0.3, 1.9, -2.6])
def test_one_harmonic_gives_abs_k_minus_1_maxima(k, theta):
    z = shape_c1_plus(k, 0.04, theta)
    r = np.abs(z - descriptors(z)[0])
    maxima = cyclic_maxima(r)
    assert maxima.size == abs(k - 1)
    # as many minima: the pushes alternate with the pulls
    assert cyclic_minima(r).size == abs(k - 1)


@pytest.mark.parametrize("k", LOBE_KS)
@pytest.mark.parametrize("theta", [0.0, 0.3, 1.9, -2.6])
def test_maxima_positions_follow_theta(k, theta):
    """|z|² = R² + a² + 2Ra·cos(2π(k−1)i/N + θ): maxima at i = N(p − θ/2π)/(k−1) mod N.

    So θ rotates the pattern by −θ/(k−1) of a radian (k ≥ 2 and k ≤ −1 alike).
    """
    n = N_LOBES
    z = shape_c1_plus(k, 0.04, theta)
    r = np.abs(z)
    found = cyclic_maxima(r)
    m = abs(k - 1)
    expected = np.array([n * (p - theta / (2 * np.pi)) / (k - 1) for p in range(m)]) % n
    assert found.size == m
    for i in found:
        assert circ_dist(i, expected, n).min() <= 0.5 + 1e-9
    for e in expected:
        assert circ_dist(e, found, n).min() <= 0.5 + 1e-9


@pytest.mark.parametrize("k", [2, 3, 5, 8, -1, -2, -4, -7])
def test_paper_positions_are_the_extrema_between_the_maxima(k):
    """The paper's §2 positions, i = N/(2|k−1|) + pN/|k−1| (+ θN/2π), at θ = 0.

    Under eq. (2) (the paper's own synthesis, and ours) those are the least-radius
    points of |z − c(0)|, halfway between the maxima (1-based counting moves them by
    one vertex only).
    """
    n = N_LOBES
    m = abs(k - 1)
    z = shape_c1_plus(k, 0.04, 0.0)
    minima = cyclic_minima(np.abs(z))
    paper = np.array([n / (2 * m) + p * n / m for p in range(1, m + 1)]) % n
    assert minima.size == m
    for e in paper:
        assert circ_dist(e, minima, n).min() <= 1.0


@settings(max_examples=60, deadline=None)
@given(
    k=st.sampled_from([2, 3, 4, 6, -1, -2, -3, -5]),
    shift=st.integers(1, N_LOBES - 1),
    a=st.floats(0.01, 0.2),
)
def test_theta_is_a_rigid_rotation_of_the_pattern(k, shift, a):
    """With θ = (1−k)·φ the shape is the θ = 0 shape turned by φ (here φ = 2π·shift/N)."""
    n = N_LOBES
    phi = 2 * np.pi * shift / n
    base = shape_c1_plus(k, a, 0.0)
    turned = shape_c1_plus(k, a, (1 - k) * phi)
    np.testing.assert_allclose(turned, np.exp(1j * phi) * np.roll(base, shift), atol=1e-12)


# --------------------------------------------------------------------------- Parseval


@settings(max_examples=100, deadline=None)
@given(seed=SEEDS, n=st.integers(3, 256))
def test_parseval_with_the_factor_n(seed, n):
    z = random_z(seed, n, 3.0)
    z2 = random_z(seed + 1, n, 2.0)
    c, c2 = descriptors(z), descriptors(z2)
    lhs = float(np.sum(np.abs(z - z2) ** 2))
    assert lhs == pytest.approx(n * distance(c, c2, include_position=True), rel=1e-11)


@settings(max_examples=100, deadline=None)
@given(seed=SEEDS, n=st.integers(3, 256))
def test_shape_distance_is_parseval_only_for_equal_centroids(seed, n):
    """d is the k ≠ 0 sum: N·d = Σ|z − z'|² − N|c(0) − c'(0)|², = Σ|z − z'|² when centred."""
    z = random_z(seed, n, 3.0)
    z2 = random_z(seed + 1, n, 2.0)
    c, c2 = descriptors(z), descriptors(z2)
    lhs = float(np.sum(np.abs(z - z2) ** 2))
    gap = n * abs(c[0] - c2[0]) ** 2
    assert n * distance(c, c2) == pytest.approx(lhs - gap, rel=1e-9, abs=1e-9 * lhs)
    za, zb = z - z.mean(), z2 - z2.mean()
    centred = float(np.sum(np.abs(za - zb) ** 2))
    assert n * distance(descriptors(za), descriptors(zb)) == pytest.approx(centred, rel=1e-10)


@settings(max_examples=60, deadline=None)
@given(seed=SEEDS, n=st.integers(3, 128), offset=st.complex_numbers(max_magnitude=1e3))
def test_distance_excludes_position_by_default(seed, n, offset):
    z = random_z(seed, n)
    z2 = random_z(seed + 7, n)
    c, c2 = descriptors(z), descriptors(z2)
    full = distance(c, c2, include_position=True)
    shape = distance(c, c2)
    assert shape == pytest.approx(full - abs(c[0] - c2[0]) ** 2, rel=1e-10, abs=1e-12)
    # a translation changes only c(0): no shape distance at all
    moved = descriptors(z + offset)
    assert distance(c, moved) == pytest.approx(0.0, abs=1e-18 * (1 + abs(offset) ** 2) * n)
    assert distance(c, descriptors(z + offset), include_position=True) == pytest.approx(
        abs(offset) ** 2, rel=1e-8, abs=1e-20
    )


def test_distance_explicit_values_and_batches():
    a = np.array([5, 1, 0, 0], dtype=complex)
    b = np.array([-5, 1 + 1j, 2, 0], dtype=complex)
    assert distance(a, b) == pytest.approx(1 + 4)
    assert distance(a, b, include_position=True) == pytest.approx(100 + 1 + 4)
    batch = np.stack([a, b, a])
    np.testing.assert_allclose(distance(batch, b), [5.0, 0.0, 5.0])


# --------------------------------------------------------------------------- helpers


@pytest.mark.parametrize("n", [7, 8, 64, 65])
@pytest.mark.parametrize("nu", [0, 1, 3, 6])
def test_lowpass_keeps_exactly_abs_k_up_to_nu(n, nu):
    c = descriptors(random_z(n + nu, n))
    out = lowpass(c, nu)
    k = frequencies(n)
    keep = np.abs(k) <= nu
    assert np.array_equal(out[keep], c[keep])
    assert np.all(out[~keep] == 0)


def test_lowpass_rejects_negative_cutoff():
    with pytest.raises(ValueError):
        lowpass(np.ones(8, dtype=complex), -1)


def test_keep_largest():
    c = np.array([9, 1, -5, 0.5j, 3, 0, 2j, -0.1], dtype=complex)
    out = keep_largest(c, 2)
    assert out[0] == 9  # the position is kept apart
    assert np.count_nonzero(out[1:]) == 2
    assert out[2] == -5 and out[4] == 3
    out2 = keep_largest(c, 2, keep_position=False)
    assert np.count_nonzero(out2) == 2 and out2[0] == 9 and out2[2] == -5


# --------------------------------------------------------------------------- HFS order


def test_hfs_order_exact_n8():
    assert frequencies(8)[hfs_order(8)].tolist() == [4, -3, 3, -2, 2, -1, 1]
    assert hfs_order(8).tolist() == [4, 5, 3, 6, 2, 7, 1]


def test_hfs_order_exact_n7():
    assert frequencies(7)[hfs_order(7)].tolist() == [-3, 3, -2, 2, -1, 1]
    assert hfs_order(7).tolist() == [4, 3, 5, 2, 6, 1]


@pytest.mark.parametrize("n", [3, 4, 5, 6, 31, 32, 64, 65])
def test_hfs_order_general(n):
    order = hfs_order(n)
    k = frequencies(n)[order]
    assert sorted(order.tolist()) == list(range(1, n))  # every slot but c(0), once
    expected = []
    for m in range(n // 2, 0, -1):
        for kk in (-m, m):
            if kk in frequencies(n):
                expected.append(kk)
    assert k.tolist() == expected
    assert hfs_order(n, low_first=True).tolist() == order[::-1].tolist()
