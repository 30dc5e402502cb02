"""Quality curves along a morph: area, perimeter, self-intersections, distances (no Qt)."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from fdstudio.core import descriptors, distance, interpolate, match_pair, preset, progress
from fdstudio.core import quality as qual


def _brute_crossings(z: np.ndarray) -> int:
    """Every pair of non-adjacent edges, half-open, tested one by one."""
    n = z.size
    a, b = z, np.roll(z, -1)
    count = 0
    for i in range(n):
        for j in range(i + 2, n):
            if i == 0 and j == n - 1:
                continue
            r, s = b[i] - a[i], b[j] - a[j]
            den = r.real * s.imag - r.imag * s.real
            if den == 0:
                continue
            qp = a[j] - a[i]
            t = (qp.real * s.imag - qp.imag * s.real) / den
            u = (qp.real * r.imag - qp.imag * r.real) / den
            count += 0 <= t < 1 and 0 <= u < 1
    return count


def figure_eight(n: int = 200) -> np.ndarray:
    t = np.linspace(0, 2 * np.pi, n, endpoint=False) + 0.013  # no vertex on the crossing
    return np.sin(t) + 1j * np.sin(t) * np.cos(t)


def test_figure_eight_crosses_once():
    assert qual.self_intersections(figure_eight()) == 1


@pytest.mark.parametrize("p, q, expected", [(5, 2, 5), (7, 2, 7), (7, 3, 14), (8, 3, 16)])
def test_star_polygons(p, q, expected):
    # {p/q}: each edge crosses 2(q−1) others, p(q−1) crossings in all
    z = np.exp(2j * np.pi * q * np.arange(p) / p)
    assert qual.self_intersections(z) == expected


@pytest.mark.parametrize("spec", ["circle@64", "polygon:6@60", "circle@4096"])
def test_convex_polygons_do_not_cross(spec):
    assert qual.self_intersections(preset(spec)) == 0


def test_simple_star_and_heart_do_not_cross():
    assert qual.self_intersections(preset("star:5@256")) == 0
    assert qual.self_intersections(preset("heart@256")) == 0


def test_tiny_polygons():
    assert qual.self_intersections(np.array([0, 1, 1j])) == 0
    # a bow tie: 4 vertices, one crossing
    assert qual.self_intersections(np.array([0, 1 + 1j, 1, 1j])) == 1


def test_crossing_at_a_vertex_counts_once():
    # the vertex 0.5+0.5j lies exactly on the edge from 1 to 1j... of the other loop
    z = np.array([0, 1, 0.5 + 0.5j, 1 + 1j, 0, 0.5 - 0.5j]) * 1.0
    assert qual.self_intersections(z) == _brute_crossings(z)


@settings(max_examples=60, deadline=None)
@given(st.integers(4, 30), st.integers(0, 2**31 - 1))
def test_sweep_agrees_with_brute_force(n, seed):
    rng = np.random.default_rng(seed)
    z = rng.normal(size=n) + 1j * rng.normal(size=n)
    assert qual.self_intersections(z) == _brute_crossings(z)


def test_sweep_agrees_on_grid_aligned_vertices():
    # many equal x values: ties in the sort must not lose pairs
    rng = np.random.default_rng(7)
    z = rng.integers(0, 4, 24) + 1j * rng.integers(0, 4, 24) + 0.1 * np.arange(24) * 1j
    assert qual.self_intersections(z) == _brute_crossings(z)


def test_chunked_sweep_matches(monkeypatch):
    rng = np.random.default_rng(3)
    z = rng.normal(size=80) + 1j * rng.normal(size=80)
    expected = qual.self_intersections(z)
    monkeypatch.setattr(qual, "_CHUNK", 7)
    assert qual.self_intersections(z) == expected
    assert expected > 0


def test_square_area_and_perimeter():
    sq = np.array([0, 2, 2 + 2j, 2j])
    assert qual.areas(sq)[0] == pytest.approx(4.0)
    assert qual.perimeters(sq)[0] == pytest.approx(8.0)
    assert qual.areas(sq[::-1])[0] == pytest.approx(-4.0)  # clockwise is negative


def test_per_frame_measures_are_vectorised_over_frames():
    frames = np.stack([k * preset("circle@128") for k in (1.0, 2.0, 3.0)])
    a = qual.areas(frames)
    p = qual.perimeters(frames)
    np.testing.assert_allclose(a / a[0], [1, 4, 9])
    np.testing.assert_allclose(p / p[0], [1, 2, 3])
    np.testing.assert_array_equal(qual.self_intersection_counts(frames), [0, 0, 0])


def test_stride_marks_skipped_frames():
    frames = np.stack([figure_eight(64)] * 7)
    c = qual.self_intersection_counts(frames, stride=3)
    np.testing.assert_array_equal(c, [1, -1, -1, 1, -1, -1, 1])


def test_progress_distances_match_descriptor_distance():
    a, b = match_pair(preset("star:5@64"), preset("heart@64"))
    z = interpolate(a, b, 19, "hfs", law="linear", ratio=3.0)
    d0, d1, total = qual.progress_distances(z)
    c = descriptors(z)
    np.testing.assert_allclose(d0, distance(c, c[0]), atol=1e-12)
    np.testing.assert_allclose(d1, distance(c, c[-1]), atol=1e-12)
    assert total == pytest.approx(float(distance(c[0], c[-1])))
    # HFS with the complex α: progress is exactly the law (MATH.md §7)
    np.testing.assert_allclose(d0 / total, progress(19, "linear", 3.0), atol=1e-9)
    np.testing.assert_allclose((d0 + d1) / total, 1.0, atol=1e-9)


def test_step_distances():
    a, b = match_pair(preset("circle@64"), preset("polygon:4@64"))
    z = interpolate(a, b, 10, "linear")
    step = qual.step_distances(z)
    assert step.shape == (10,)
    c = descriptors(z)
    np.testing.assert_allclose(step, distance(c[1:], c[:-1]), atol=1e-12)
    assert qual.step_distances(z[:1]).shape == (0,)


def test_frame_quality_bundle():
    a, b = match_pair(preset("star:5@64"), figure_eight(64))
    z = interpolate(a, b, 12, "hfs")
    fq = qual.frame_quality(z)
    assert fq.area.shape == fq.perimeter.shape == fq.crossings.shape == (13,)
    assert fq.step.shape == (12,)
    assert fq.crossings[0] == 0 and fq.crossings[-1] > 0
    lazy = qual.frame_quality(z, crossings=False)
    assert np.all(lazy.crossings == -1)


def test_rejects_bad_shapes():
    with pytest.raises(ValueError):
        qual.areas(np.zeros((2, 3, 4), dtype=complex))
