"""Closed polygons: cleaning, resampling, orientation, correspondence (docs/math.md §1, §10-11)."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from fdstudio.core import (
    MAX_POINTS,
    Alignment,
    CurveError,
    align,
    apply_alignment,
    as_complex,
    clean,
    descriptors,
    insert_pseudo_vertices,
    interpolate,
    match_pair,
    orientation,
    perimeter,
    resample,
    reverse,
    signed_area,
    to_common_n,
)

SEEDS = st.integers(0, 2**32 - 1)

SQUARE = np.array([0, 1, 1 + 1j, 1j], dtype=complex)


def star_shaped(seed: int, n: int) -> np.ndarray:
    """A random simple polygon, counter-clockwise, with no symmetry (random radii)."""
    rng = np.random.default_rng(seed)
    # jittered even angles: every gap below π, so the origin sees the whole outline
    ang = 2 * np.pi * (np.arange(n) + rng.uniform(-0.2, 0.2, n)) / n
    r = rng.uniform(0.5, 1.5, n)
    return r * np.exp(1j * ang) + (rng.normal() + 1j * rng.normal())


def random_z(seed: int, n: int) -> np.ndarray:
    rng = np.random.default_rng(seed)
    return rng.normal(size=n) + 1j * rng.normal(size=n)


def arc_position(z: np.ndarray, p: complex) -> tuple[float, float]:
    """(distance from p to the polygon, arc length from z[0] to the nearest point)."""
    a = z
    b = np.roll(z, -1)
    e = b - a
    t = np.clip(((p - a) * np.conj(e)).real / np.abs(e) ** 2, 0, 1)
    foot = a + t * e
    d = np.abs(p - foot)
    j = int(np.argmin(d))
    cum = np.concatenate(([0.0], np.cumsum(np.abs(e))))
    return float(d[j]), float(cum[j] + t[j] * np.abs(e[j]))


# --------------------------------------------------------------------------- clean


def test_clean_removes_the_explicit_closing_vertex_and_keeps_the_start():
    a, b, c = 0j, 1 + 0j, 1 + 1j
    np.testing.assert_array_equal(clean([a, b, c, a]), [a, b, c])
    # the same from real (N, 2) input
    np.testing.assert_array_equal(clean([(0, 0), (1, 0), (1, 1), (0, 1), (0, 0)]), SQUARE)


def test_clean_removes_consecutive_duplicates():
    pts = [0, 0, 1, 1, 1, 1 + 1j, 1j, 1j, 0, 0]
    np.testing.assert_array_equal(clean(pts), SQUARE)
    # a curve without duplicates is returned unchanged
    np.testing.assert_array_equal(clean(SQUARE), SQUARE)


@settings(max_examples=60, deadline=None)
@given(seed=SEEDS, n=st.integers(3, 40), data=st.data())
def test_clean_undoes_duplicated_vertices(seed, n, data):
    z = star_shaped(seed, n)
    reps = data.draw(st.lists(st.integers(1, 4), min_size=n, max_size=n))
    closing = data.draw(st.booleans())
    dirty = np.repeat(z, reps)
    if closing:
        dirty = np.append(dirty, z[0])
    out = clean(dirty)
    np.testing.assert_array_equal(out, z)
    # nothing downstream sees a zero-length edge, so nothing turns into NaN
    assert np.all(np.abs(np.roll(out, -1) - out) > 0)
    assert np.all(np.isfinite(resample(out, 64)))
    assert np.all(np.isfinite(insert_pseudo_vertices(out, 64)))
    assert np.all(np.isfinite(interpolate(resample(out, 32), resample(z[::-1], 32), 5, "hfs")))


@pytest.mark.parametrize(
    "bad",
    [
        [0, 1, np.nan],
        [0, 1, 1j, complex(np.inf, 0)],
        [(0, 0), (1, np.nan), (0, 1)],
        [(0, 0), (1, 0), (-np.inf, 1)],
    ],
)
def test_clean_rejects_non_finite(bad):
    with pytest.raises(CurveError):
        clean(bad)


@pytest.mark.parametrize(
    "bad",
    [
        [],
        [1 + 1j],
        [0, 1],
        [0, 1, 0, 1],  # two distinct vertices
        [0, 0, 0, 0],
        [(2, 3)] * 5,
        [0, 1, 1, 0],
    ],
)
def test_clean_rejects_fewer_than_three_distinct_vertices(bad):
    with pytest.raises(CurveError):
        clean(bad)


def test_clean_rejects_too_many_vertices():
    big = np.exp(2j * np.pi * np.arange(MAX_POINTS + 1) / (MAX_POINTS + 1))
    with pytest.raises(CurveError):
        clean(big)
    assert clean(big[:MAX_POINTS]).size == MAX_POINTS
    with pytest.raises(CurveError):
        clean(SQUARE, max_points=3)


@pytest.mark.parametrize("bad", [["a", "b", "c"], [[1, 2, 3]], np.zeros((3, 3)), [None, 1, 2]])
def test_clean_rejects_non_points(bad):
    with pytest.raises(CurveError):
        clean(bad)


def test_curve_error_is_a_value_error():
    assert issubclass(CurveError, ValueError)


def test_as_complex():
    np.testing.assert_array_equal(as_complex([(1, 2), (3, 4)]), [1 + 2j, 3 + 4j])
    np.testing.assert_array_equal(as_complex(np.array([1 + 2j, 3])), [1 + 2j, 3])
    with pytest.raises(CurveError):
        as_complex(np.ones((2, 2), dtype=complex))


# --------------------------------------------------------------------------- area, direction


def test_signed_area_orientation_reverse_on_the_unit_square():
    assert signed_area(SQUARE) == pytest.approx(1.0)
    assert orientation(SQUARE) == 1
    rev = reverse(SQUARE)
    np.testing.assert_array_equal(rev, [0, 1j, 1 + 1j, 1])  # vertex 0 stays first
    assert signed_area(rev) == pytest.approx(-1.0)
    assert orientation(rev) == -1
    assert orientation(np.array([0, 1, 2, 3], dtype=complex)) == 0  # collinear
    assert perimeter(SQUARE) == pytest.approx(4.0)


@settings(max_examples=60, deadline=None)
@given(seed=SEEDS, n=st.integers(3, 100), offset=st.complex_numbers(max_magnitude=100))
def test_area_and_reverse_properties(seed, n, offset):
    z = star_shaped(seed, n)
    area = signed_area(z)
    assert area > 0 and orientation(z) == 1
    assert signed_area(z + offset) == pytest.approx(area, rel=1e-9, abs=1e-9)
    rev = reverse(z)
    assert rev[0] == z[0]
    np.testing.assert_array_equal(reverse(rev), z)
    assert signed_area(rev) == pytest.approx(-area, rel=1e-12)
    assert orientation(rev) == -1
    assert perimeter(rev) == pytest.approx(perimeter(z), rel=1e-12)
    # a regular N-gon inscribed in a circle of radius 3: area (N/2)·9·sin(2π/N)
    circle = 3 * np.exp(2j * np.pi * np.arange(n) / n)
    assert signed_area(circle) == pytest.approx(0.5 * n * 9 * np.sin(2 * np.pi / n), rel=1e-12)
    # batched
    np.testing.assert_allclose(signed_area(np.stack([z, rev])), [area, -area], rtol=1e-12)


# --------------------------------------------------------------------------- resampling


@pytest.mark.parametrize("n", [4, 8, 40, 400])
def test_resample_square_is_equally_spaced(n):
    out = resample(SQUARE, n)
    assert out.size == n
    assert out[0] == SQUARE[0]
    steps = np.abs(np.roll(out, -1) - out)
    np.testing.assert_allclose(steps, 4 / n, rtol=1e-12)


@settings(max_examples=60, deadline=None)
@given(seed=SEEDS, m=st.integers(3, 40), n=st.integers(3, 300))
def test_resample_equal_arc_length(seed, m, n):
    z = star_shaped(seed, m)
    out = resample(z, n)
    assert out.shape == (n,)
    assert out[0] == pytest.approx(z[0], abs=1e-15)
    total = perimeter(z)
    for i, p in enumerate(out):
        dist, pos = arc_position(z, p)
        assert dist < 1e-9
        expected = i * total / n
        assert min(abs(pos - expected), total - abs(pos - expected)) < 1e-9 * total
    # chords are never longer than the arc-length step
    assert np.all(np.abs(np.roll(out, -1) - out) <= total / n * (1 + 1e-12))


def test_resample_limits():
    with pytest.raises(CurveError):
        resample(SQUARE, 2)
    with pytest.raises(CurveError):
        resample(SQUARE, MAX_POINTS + 1)
    with pytest.raises(CurveError):
        resample(np.zeros(4, dtype=complex), 8)


@settings(max_examples=60, deadline=None)
@given(seed=SEEDS, m=st.integers(3, 40), extra=st.integers(0, 200))
def test_insert_pseudo_vertices_keeps_originals_and_reaches_n(seed, m, extra):
    z = star_shaped(seed, m)
    n = m + extra
    out = insert_pseudo_vertices(z, n)
    assert out.shape == (n,)
    # every original vertex, in place and in order (out[0] = z[0])
    idx = [int(np.argmin(np.abs(out - v))) for v in z]
    assert idx[0] == 0
    assert all(b > a for a, b in zip(idx, idx[1:], strict=False))
    np.testing.assert_array_equal(out[idx], z)
    # the new vertices lie on the edges, so the outline is unchanged
    assert perimeter(out) == pytest.approx(perimeter(z), rel=1e-12)
    assert signed_area(out) == pytest.approx(signed_area(z), rel=1e-9)
    for p in out:
        assert arc_position(z, p)[0] < 1e-12
    # each edge is cut into equal parts, the longest pieces first (greedy): no piece is
    # longer than an edge's pieces would be with one cut fewer
    parts = np.diff(np.append(idx, n))
    length = np.abs(np.roll(z, -1) - z)
    worst = (length / parts).max()
    cut = parts > 1
    if cut.any():
        fewer = length[cut] / (parts[cut] - 1)
        assert worst <= fewer.min() * (1 + 1e-12)


def test_insert_pseudo_vertices_example_and_limits():
    out = insert_pseudo_vertices(np.array([0, 2, 2 + 1j, 1j]), 6)
    # the two edges of length 2 are split in half
    np.testing.assert_allclose(out, [0, 1, 2, 2 + 1j, 1 + 1j, 1j])
    np.testing.assert_array_equal(insert_pseudo_vertices(SQUARE, 4), SQUARE)
    with pytest.raises(CurveError):
        insert_pseudo_vertices(SQUARE, 3)
    with pytest.raises(CurveError):
        insert_pseudo_vertices(SQUARE, MAX_POINTS + 1)


def test_to_common_n():
    z = star_shaped(1, 10)
    np.testing.assert_array_equal(to_common_n(z, 10), z)
    np.testing.assert_allclose(to_common_n(z, 30), resample(z, 30))
    np.testing.assert_allclose(to_common_n(z, 30, "pseudo"), insert_pseudo_vertices(z, 30))
    np.testing.assert_allclose(to_common_n(z, 6, "pseudo"), resample(z, 6))  # can't go down
    with pytest.raises(CurveError):
        to_common_n(z, 30, "spline")


# --------------------------------------------------------------------------- correspondence


@settings(max_examples=100, deadline=None)
@given(
    seed=SEEDS,
    n=st.integers(3, 128),
    shift=st.integers(0, 10_000),
    offset=st.complex_numbers(max_magnitude=50),
    scale=st.floats(0.5, 2.0),
)
def test_align_recovers_a_known_cyclic_shift(seed, n, shift, offset, scale):
    z_ref = star_shaped(seed, n)
    z = scale * np.roll(z_ref, shift) + offset  # z[i] = z_ref[i − shift]
    al = align(z_ref, z)
    assert isinstance(al, Alignment)
    assert al.shift == shift % n
    assert al.reversed is False
    back = apply_alignment(z, al)
    np.testing.assert_allclose(back, scale * z_ref + offset, atol=1e-9)
    expected_cost = (1 - scale) ** 2 * np.sum(np.abs(z_ref - z_ref.mean()) ** 2)
    assert al.cost == pytest.approx(expected_cost, rel=1e-7, abs=1e-9)


@settings(max_examples=100, deadline=None)
@given(seed=SEEDS, n=st.integers(3, 128), shift=st.integers(0, 10_000))
def test_align_recovers_a_reversed_copy(seed, n, shift):
    z_ref = star_shaped(seed, n)
    z = reverse(np.roll(z_ref, shift)) + (3 - 2j)
    al = align(z_ref, z, allow_reverse=True)
    assert al.reversed is True
    assert al.cost == pytest.approx(0.0, abs=1e-9)
    np.testing.assert_allclose(apply_alignment(z, al), z_ref + (3 - 2j), atol=1e-9)
    # without the option the direction stays and the match is imperfect
    if n >= 4:
        assert align(z_ref, z).reversed is False
        assert align(z_ref, z).cost > 1e-6


def brute_force(a: np.ndarray, b: np.ndarray) -> tuple[int, float]:
    a = a - a.mean()
    b = b - b.mean()
    costs = [float(np.sum(np.abs(a - np.roll(b, -s)) ** 2)) for s in range(a.size)]
    s = int(np.argmin(costs))
    return s, costs[s]


@settings(max_examples=100, deadline=None)
@given(seed=SEEDS, n=st.integers(3, 128), allow_reverse=st.booleans())
def test_align_matches_brute_force_on_random_data(seed, n, allow_reverse):
    a, b = random_z(seed, n), random_z(seed + 1, n) + 7
    al = align(a, b, allow_reverse=allow_reverse)
    s, cost = brute_force(a, b)
    best_rev = False
    if allow_reverse:
        s2, cost2 = brute_force(a, reverse(b))
        if cost2 < cost:
            s, cost, best_rev = s2, cost2, True
    assert al.cost == pytest.approx(cost, rel=1e-9, abs=1e-9)
    assert al.reversed is best_rev
    assert al.shift == s
    aligned = apply_alignment(b, al)
    assert float(np.sum(np.abs((a - a.mean()) - (aligned - aligned.mean())) ** 2)) == pytest.approx(
        cost, rel=1e-9, abs=1e-9
    )


def test_align_needs_the_same_n():
    with pytest.raises(CurveError):
        align(SQUARE, resample(SQUARE, 8))


@settings(max_examples=50, deadline=None)
@given(
    seed=SEEDS,
    m0=st.integers(3, 60),
    m1=st.integers(3, 60),
    flip=st.booleans(),
    method=st.sampled_from(["arclength", "pseudo"]),
)
def test_match_pair_gives_one_n_and_one_direction(seed, m0, m1, flip, method):
    z0 = star_shaped(seed, m0)
    z1 = star_shaped(seed + 1, m1)
    if flip:
        z1 = reverse(z1)
    a, b = match_pair(z0, z1, method=method)
    n = max(m0, m1)
    assert a.size == b.size == n
    assert orientation(a) == orientation(b) == 1
    # b's start is the best cyclic match to a
    assert align(a, b).shift == 0
    if method == "pseudo":
        # no original vertex lost
        for v in z0:
            assert np.abs(a - v).min() == 0
    # an explicit N
    a2, b2 = match_pair(z0, z1, n=97, method=method)
    assert a2.size == b2.size == 97


def test_match_pair_recovers_a_shifted_reversed_copy():
    z0 = star_shaped(5, 50)
    z1 = reverse(np.roll(z0, 17)) * 1.2 + 4
    a, b = match_pair(z0, z1)
    np.testing.assert_allclose(b, z0 * 1.2 + 4, atol=1e-12)
    np.testing.assert_array_equal(a, z0)
    # and the options can turn both steps off
    _, b_raw = match_pair(z0, z1, align_start=False, match_orientation=False)
    np.testing.assert_array_equal(b_raw, z1)
    # matched shapes interpolate without the spectrum "turning inside out"
    out = interpolate(a, b, 10, "linear")
    assert np.all(signed_area(out) > 0)
    assert descriptors(out[5])[1] == pytest.approx(
        0.5 * (descriptors(a)[1] + descriptors(b)[1]), abs=1e-12
    )
