"""Push/pull positions, the three-term curve and epicycles (paper §2, MATH.md §2). No Qt."""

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
