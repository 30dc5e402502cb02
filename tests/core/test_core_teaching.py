"""Push/pull positions, the three-term curve and epicycles (paper §2, docs/math.md §2). No Qt."""

from __future__ import annotations

import subprocess
import sys

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from fdstudio.core import descriptors, frequencies, preset, synthesize
from fdstudio.core import teaching as T

KS = [2, 3, 5, 11, -1, -4, -13]


def cyclic_maxima(r: np.ndarray) -> np.ndarray:
    return np.nonzero((r > np.roll(r, 1)) & (r > np.roll(r, -1)))[0]


def test_core_teaching_imports_without_qt():
    code = ("import sys, fdstudio.core.teaching; "
            "qt = ('PySide6', 'PyQt6', 'pyqtgraph'); "
            "sys.exit(any(m.split('.')[0] in qt for m in sys.modules))")
    assert subprocess.run([sys.executable, "-c", code], check=False).returncode == 0


@pytest.mark.parametrize("k", KS + [0, 1])
def test_count_is_abs_k_minus_1(k):
    expected = abs(k - 1) if k not in (0, 1) else 0
    assert T.push_pull_count(k) == expected
    assert T.push_pull_parameters(3.0, 0.5, k).size == expected


@pytest.mark.parametrize("k", KS)
@pytest.mark.parametrize("theta", [0.0, 0.7, -2.0, np.pi])
@pytest.mark.parametrize("phi1", [0.0, 1.1])
def test_positions_are_the_maxima_of_the_three_term_curve(k, theta, phi1):
    c0, c1, ck = 0.3 - 0.2j, 3.0 * np.exp(1j * phi1), 0.4 * np.exp(1j * theta)
    m = 20_000
    s = np.arange(m) * (2 * np.pi / m)
    r = np.abs(T.three_term_curve(c0, c1, ck, k, s=s) - c0)
    found = s[cyclic_maxima(r)]
    assert found.size == abs(k - 1)
    ours = T.push_pull_parameters(c1, ck, k)
    # each computed position is within one sample of a sampled maximum (cyclically)
    d = np.abs(np.angle(np.exp(1j * (ours[:, None] - found[None, :]))))
    assert np.all(d.min(axis=1) <= 2 * np.pi / m + 1e-12)
    # and they are maxima of the distance: the largest value the curve reaches
    pts = T.push_pull_points(c0, c1, ck, k)
    assert np.allclose(np.abs(pts - c0), abs(c1) + abs(ck))


@given(k=st.integers(-40, 40).filter(lambda v: v not in (0, 1)),
       a=st.floats(0.01, 5.0), theta=st.floats(-np.pi, np.pi), phi=st.floats(-np.pi, np.pi))
@settings(max_examples=60, deadline=None)
def test_count_holds_for_any_amplitude(k, a, theta, phi):
    """|z − c0|² = R² + a² + 2Ra·cos((k−1)s + …): |k − 1| maxima whatever a (not only small)."""
    c1, ck = 1.5 * np.exp(1j * phi), a * np.exp(1j * theta)
    s = T.push_pull_parameters(c1, ck, k)
    assert s.size == abs(k - 1)
    r = np.abs(T.three_term_curve(0, c1, ck, k, s=s))
    assert np.allclose(r, abs(c1) + a)
    assert np.all((s >= 0) & (s < 2 * np.pi))
    if s.size > 1:
        assert np.allclose(np.diff(s), 2 * np.pi / abs(k - 1))


@pytest.mark.parametrize("k", [2, 5, -13])
def test_paper_formula_lands_on_the_minima_at_zero_phase(k):
    """Documented reading: the paper's printed positions (θ = 0, c(1) > 0) are the minima."""
    n = 4096
    i = T.paper_positions(n, k, 0.0)
    assert i.size == abs(k - 1)
    s = 2 * np.pi * i / n
    r = np.abs(T.three_term_curve(0, 3.0, 1.0, k, s=s))
    assert np.allclose(r, 2.0)


def test_markers_on_the_fig1_shapes_match_the_vertices():
    z = preset("fig1c")  # c(1) = 3, c(5) = 1
    c = descriptors(z)
    pts = T.push_pull_points(c[0], c[1], c[5], 5)
    assert pts.size == 4
    # these are 4 of the 64 vertices (s = 2π·16m/64), the farthest from the centroid
    far = np.sort(np.argsort(-np.abs(z - c[0]))[:4])
    assert np.allclose(np.sort_complex(z[far]), np.sort_complex(pts))


def test_sentence():
    assert T.frequency_sentence(-13).startswith("c(−13) pulls the circle at 14 points")
    assert T.frequency_sentence(5).startswith("c(5) pushes the circle at 4 points")
    assert T.frequency_sentence(2).startswith("c(2) pushes the circle at 1 point,")
    assert "position" in T.frequency_sentence(0)
    assert "circle" in T.frequency_sentence(1)
    assert T.format_k(-3) == "−3" and T.format_k(4) == "4"


@pytest.mark.parametrize("n", [7, 64, 65])
@pytest.mark.parametrize("by", ["magnitude", "frequency"])
def test_epicycle_chain_end_traces_the_vertices(n, by):
    rng = np.random.default_rng(n)
    z = rng.normal(size=n) + 1j * rng.normal(size=n)
    c = descriptors(z)
    order = T.epicycle_order(c, by)
    assert sorted(order.tolist()) == list(range(1, n))
    for i in range(n):
        joints = T.epicycle_chain(c, 2 * np.pi * i / n, order)
        assert joints.size == n
        assert joints[0] == c[0]
        assert abs(joints[-1] - z[i]) < 1e-12 * max(1.0, np.abs(z).max()) * n


def test_epicycle_orders():
    c = np.zeros(8, dtype=complex)
    c[1], c[-1], c[3], c[2] = 1.0, 3.0, 2.0, 0.5
    k = frequencies(8)
    assert k[T.epicycle_order(c, "magnitude")][:4].tolist() == [-1, 3, 1, 2]
    assert k[T.epicycle_order(c, "frequency")].tolist() == [1, -1, 2, -2, 3, -3, 4]
    with pytest.raises(ValueError):
        T.epicycle_order(c, "nope")


def test_partial_curve_and_energy():
    z = preset("fig1e")
    c = descriptors(z)
    order = T.epicycle_order(c)
    full = T.partial_curve(c, order, c.size - 1)
    assert np.allclose(full, z)
    assert np.allclose(T.partial_curve(c, order, 1), c[0] + c[1] * np.exp(
        2j * np.pi * np.arange(64) / 64))
    cum = T.cumulative_energy(c, order)
    assert cum[-1] == pytest.approx(1.0)
    assert np.all(np.diff(cum) >= -1e-15)
    # six nonzero harmonics hold everything
    assert cum[5] == pytest.approx(1.0)
    assert T.energy_captured(c, order[:1]) == pytest.approx(cum[0])
    assert T.energy_captured(c, [0]) == 0.0
    assert T.energy_captured(np.ones(1, dtype=complex) * 2, []) == 1.0


def test_three_term_curve_on_vertices_is_the_synthesised_polygon():
    n, k = 64, -4
    c = np.zeros(n, dtype=complex)
    c[0], c[1], c[k] = 1 + 1j, 2.0, 0.3j
    s = 2 * np.pi * np.arange(n) / n
    assert np.allclose(T.three_term_curve(c[0], c[1], c[k], k, s=s), synthesize(c))
    circ = T.base_circle(c[0], c[1], 100)
    assert np.allclose(np.abs(circ - c[0]), 2.0)


# ----------------------------------------------------------- maxima and minima (docs/math.md §2)

NONTRIVIAL_K = st.integers(-40, 40).filter(lambda v: v not in (0, 1))


@given(k=NONTRIVIAL_K, r=st.floats(0.5, 5.0), a=st.floats(0.01, 0.45),
       theta=st.floats(-np.pi, np.pi), phi1=st.floats(-np.pi, np.pi),
       c0=st.complex_numbers(max_magnitude=10))
@settings(max_examples=120, deadline=None)
def test_extrema_are_the_radius_maxima_and_minima(k, r, a, theta, phi1, c0):
    """Both signs of k, any φ₁: |k−1| maxima at R + a and |k−1| minima at R − a."""
    c1, ck = r * np.exp(1j * phi1), a * r * np.exp(1j * theta)
    ex = T.radius_extrema(c0, c1, ck, k)
    m = abs(k - 1)
    assert ex.pushed_s.size == ex.pulled_s.size == m
    for s in (ex.pushed_s, ex.pulled_s):
        assert np.all((s >= 0) & (s < 2 * np.pi))
        assert np.all(np.diff(s) > 0)
    tol = 1e-9 * r
    assert np.allclose(np.abs(ex.pushed - c0), r + abs(ck), atol=tol)
    assert np.allclose(np.abs(ex.pulled - c0), r - abs(ck), atol=tol)
    # each is a stationary point: the radius is flat there to second order
    h = 1e-5
    for s0 in np.concatenate((ex.pushed_s, ex.pulled_s)):
        rad = np.abs(T.three_term_curve(c0, c1, ck, k, s=np.array([s0 - h, s0, s0 + h])) - c0)
        assert abs(rad[2] - rad[0]) <= 1e-6 * r * a
    # the maxima and minima alternate, half a spacing apart
    both = np.sort(np.concatenate((ex.pushed_s, ex.pulled_s)))
    if m > 1:
        assert np.allclose(np.diff(both), np.pi / m, atol=1e-9)
    assert np.array_equal(ex.pushed_s, T.push_pull_parameters(c1, ck, k))


@pytest.mark.parametrize("k", [2, 3, 5, -1, -4, -13])
@pytest.mark.parametrize("phi1", [0.0, 1.1, -2.5])
def test_extrema_found_by_sampling_the_curve(k, phi1):
    """Against a dense sampling: the sampled maxima and minima, one sample apart at most."""
    c0, c1, ck = 0.3 - 0.2j, 3.0 * np.exp(1j * phi1), 0.4 * np.exp(0.7j)
    m = 20_000
    s = np.arange(m) * (2 * np.pi / m)
    rad = np.abs(T.three_term_curve(c0, c1, ck, k, s=s) - c0)
    ex = T.radius_extrema(c0, c1, ck, k)
    sampled = ((ex.pushed_s, s[cyclic_maxima(rad)]), (ex.pulled_s, s[cyclic_maxima(-rad)]))
    for ours, found in sampled:
        assert found.size == abs(k - 1)
        d = np.abs(np.angle(np.exp(1j * (ours[:, None] - found[None, :]))))
        assert np.all(d.min(axis=1) <= 2 * np.pi / m + 1e-12)


@given(n=st.integers(3, 512), k=NONTRIVIAL_K, theta=st.floats(-np.pi, np.pi),
       phi1=st.floats(-np.pi, np.pi))
@settings(max_examples=100, deadline=None)
def test_extrema_vertices_are_the_math_md_formulas(n, k, theta, phi1):
    c1, ck = 2.0 * np.exp(1j * phi1), 0.3 * np.exp(1j * theta)
    up, down = T.extrema_vertices(n, c1, ck, k)
    p = np.arange(abs(k - 1))
    want_up = np.mod(n * (p + (phi1 - theta) / (2 * np.pi)) / (k - 1), n)
    want_down = np.mod(n * (p + 0.5 + (phi1 - theta) / (2 * np.pi)) / (k - 1), n)
    for got, want in ((up, want_up), (down, want_down)):
        assert np.all((got >= 0) & (got < n))
        d = np.abs(np.angle(np.exp(2j * np.pi * (got[:, None] - np.sort(want)[None, :]) / n)))
        assert np.all(d.min(axis=1) * n / (2 * np.pi) < 1e-9 * n)
    ex = T.radius_extrema(0, c1, ck, k)
    d = np.abs(np.angle(np.exp(1j * (2 * np.pi * up / n - ex.pushed_s))))
    assert np.all(d < 1e-9)


@pytest.mark.parametrize("letter, k", [("c", 5), ("d", -13)])
def test_extrema_on_the_fig1_vertices(letter, k):
    """On Fig. 1 (c) and (d), the farthest and nearest vertices are the pushed/pulled ones."""
    z = preset(f"fig1{letter}")
    c = descriptors(z)
    n, m = z.size, abs(k - 1)
    up, down = T.extrema_vertices(n, c[1], c[k], k)
    rad = np.abs(z - c[0])
    far = np.sort(np.argsort(-rad)[:m])
    near = np.sort(np.argsort(rad)[:m])
    # each marked position is within half a vertex of one of those vertices
    for marks, verts in ((up, far), (down, near)):
        d = np.abs((marks[:, None] - verts[None, :] + n / 2) % n - n / 2)
        assert np.all(d.min(axis=1) <= 0.5 + 1e-9)


def test_extrema_sentence_says_both():
    t = T.extrema_sentence(64, 3.0, 1.0, 5)
    assert t == ("c(5) pushes the circle out at 4 points (vertices 0, 16, 32, 48) and pulls it "
                 "in between them at 4 points (vertices 8, 24, 40, 56).")
    t = T.extrema_sentence(64, 3.0, 1.0, -1)
    assert t == ("c(−1) pulls the circle in at 2 points (vertices 16, 48) and pushes it out "
                 "between them at 2 points (vertices 0, 32).")
    assert T.extrema_sentence(64, 3.0, 1.0, 2).endswith("at the opposite point (vertex 32).")
    assert "…" in T.extrema_sentence(64, 3.0, 1.0, -13)
    assert "radius is constant" in T.extrema_sentence(64, 3.0, 0.0, 4)
    assert T.extrema_sentence(64, 3.0, 1.0, 0) == T.frequency_sentence(0)
    assert T.radius_extrema(0, 1, 1, 1).pushed.size == 0
    assert T.extrema_vertices(8, 1, 1, 0)[0].size == 0
