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
    # HFS with the complex α: progress is exactly the law (docs/math.md §7)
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


# ------------------------------------------------------------- whole-sequence score


def _brute_layout_crossings(z: np.ndarray, offsets) -> int:
    """Every pair of edges of a (compound) frame, one by one; neighbours in a contour skipped."""
    edges = []
    for j in range(len(offsets) - 1):
        lo, hi = offsets[j], offsets[j + 1]
        m = hi - lo
        for i in range(m):
            edges.append((j, i, m, z[lo + i], z[lo + (i + 1) % m]))
    count = 0
    for x in range(len(edges)):
        for y in range(x + 1, len(edges)):
            ca, ia, ma, pa, pb = edges[x]
            cb, ib, _, qa, qb = edges[y]
            if ca == cb and (abs(ia - ib) == 1 or abs(ia - ib) == ma - 1):
                continue
            r, s = pb - pa, qb - qa
            den = r.real * s.imag - r.imag * s.real
            if den == 0:
                continue
            qp = qa - pa
            t = (qp.real * s.imag - qp.imag * s.real) / den
            u = (qp.real * r.imag - qp.imag * r.real) / den
            count += 0 <= t < 1 and 0 <= u < 1
    return count


@st.composite
def compound_frames(draw):
    sizes = draw(st.lists(st.integers(1, 12), min_size=1, max_size=4))
    offsets = np.concatenate(([0], np.cumsum(sizes)))
    n = int(offsets[-1])
    nf = draw(st.integers(2, 6))
    rng = np.random.default_rng(draw(st.integers(0, 2**32 - 1)))
    if draw(st.booleans()):
        z = rng.normal(size=(nf, n)) + 1j * rng.normal(size=(nf, n))
    else:  # small integer grid: ties, touching vertices, collinear edges
        z = rng.integers(0, 4, (nf, n)) + 1j * rng.integers(0, 4, (nf, n)) + 0.0j
    return z, offsets


@settings(max_examples=200, deadline=None)
@given(compound_frames())
def test_crossing_counts_agree_with_brute_force(case):
    z, offsets = case
    got = qual.crossing_counts(z, offsets)
    want = [_brute_layout_crossings(f, offsets) for f in z]
    np.testing.assert_array_equal(got, want)


@settings(max_examples=100, deadline=None)
@given(st.integers(2, 8), st.integers(3, 40), st.integers(0, 2**31 - 1))
def test_one_contour_is_self_intersections(nf, n, seed):
    rng = np.random.default_rng(seed)
    z = rng.normal(size=(nf, n)) + 1j * rng.normal(size=(nf, n))
    want = [qual.self_intersections(f) for f in z]
    np.testing.assert_array_equal(qual.crossing_counts(z), want)
    np.testing.assert_array_equal(qual.crossing_counts(z, [0, n]), want)


@settings(max_examples=100, deadline=None)
@given(compound_frames(), st.booleans())
def test_sequence_score_against_plain_loops(case, with_s):
    z, offsets = case
    nf = z.shape[0]
    s = np.sort(np.random.default_rng(nf).random(nf)) if with_s else None
    sc = qual.sequence_score(z, offsets, s=s)
    per = [_brute_layout_crossings(f, offsets) for f in z]
    assert sc.crossing_frames == sum(1 for c in per[1:-1] if c > 0)
    assert sc.crossings == sum(per[1:-1])
    area = []
    for f in z:
        tot = 0.0
        for j in range(len(offsets) - 1):
            c = f[offsets[j]:offsets[j + 1]]
            nx = np.roll(c, -1)
            tot += 0.5 * sum(c[i].real * nx[i].imag - nx[i].real * c[i].imag
                             for i in range(c.size))
        area.append(tot)
    t = np.linspace(0, 1, nf) if s is None else s
    dev = max(abs(area[q] - ((1 - t[q]) * area[0] + t[q] * area[-1])) for q in range(nf))
    extent = max(z.real.max() - z.real.min(), z.imag.max() - z.imag.min())
    scale = max(abs(area[0]), abs(area[-1]), 1e-9 * extent**2)
    assert sc.area_deviation == pytest.approx(dev / scale if scale > 0 else dev,
                                              rel=1e-6, abs=1e-9)
    steps = [np.mean([abs(z[q, i] - z[q - 1, i]) for i in range(z.shape[1])])
             for q in range(1, nf)]
    want = max(steps) / np.mean(steps) if np.mean(steps) > 0 else 1.0
    assert sc.smoothness == pytest.approx(want, rel=1e-9)
    assert sc.key() == (sc.crossing_frames, sc.area_deviation, sc.smoothness)


def _square(centre, half=1.0):
    return centre + half * np.array([-1 - 1j, 1 - 1j, 1 + 1j, -1 + 1j])


def test_crossings_between_contours_count():
    off = [0, 4, 8]
    overlapping = np.concatenate((_square(0), _square(1 + 1j)))
    disjoint = np.concatenate((_square(0), _square(5)))
    nested = np.concatenate((_square(0, 2.0), _square(0, 1.0)[::-1]))
    frames = np.stack((disjoint, overlapping, nested, disjoint))
    np.testing.assert_array_equal(qual.crossing_counts(frames, off), [0, 2, 0, 0])
    sc = qual.sequence_score(frames, off)
    assert sc.crossing_frames == 1 and sc.crossings == 2
    # as one contour the same vertices are a different polygon
    assert qual.crossing_counts(frames[1:2])[0] == _brute_crossings(overlapping)


def test_linear_blend_of_a_scaled_shape_has_the_area_of_the_law():
    z0 = preset("circle@64")
    frames = interpolate(z0, 2 * z0, 10, "linear")
    sc = qual.sequence_score(frames)
    # areas go as (1 + s)², not straight: the deviation is the known quadratic bump
    s = np.linspace(0, 1, 11)
    a0 = qual.areas(z0)[0]
    want = np.max(np.abs((1 + s) ** 2 * a0 - ((1 - s) * a0 + s * 4 * a0))) / (4 * a0)
    assert sc.area_deviation == pytest.approx(want, rel=1e-9)
    assert sc.smoothness == pytest.approx(1.0)
    assert sc.crossing_frames == 0


@pytest.mark.parametrize("offsets", [[0, 5], [1, 8], [0, 4, 3, 8], [0.0, 8.0], [[0, 8]], [0]])
def test_bad_offsets_are_refused(offsets):
    with pytest.raises(ValueError, match="offsets"):
        qual.sequence_score(np.zeros((3, 8), dtype=complex), offsets)


def test_score_needs_two_frames():
    with pytest.raises(ValueError, match="two frames"):
        qual.sequence_score(np.zeros((1, 8), dtype=complex))


@pytest.mark.parametrize("group", [1, 7, 64, 1 << 20])
def test_grouping_of_frames_does_not_change_the_counts(monkeypatch, group):
    rng = np.random.default_rng(11)
    z = rng.normal(size=(9, 12)) + 1j * rng.normal(size=(9, 12))
    want = [_brute_crossings(f) for f in z]
    monkeypatch.setattr(qual, "_GROUP_EDGES", group)
    np.testing.assert_array_equal(qual.crossing_counts(z), want)
    np.testing.assert_array_equal(qual.self_intersection_counts(z), want)
    np.testing.assert_array_equal(qual.crossing_counts(z, [0, 5, 12]),
                                  [_brute_layout_crossings(f, [0, 5, 12]) for f in z])


def test_crossing_counts_refuse_non_finite_frames():
    z = np.zeros((3, 8), dtype=complex)
    z[1, 2] = np.nan
    with pytest.raises(ValueError, match="finite"):
        qual.crossing_counts(z)
