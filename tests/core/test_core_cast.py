"""Casting through low-passed replications (paper §3.3, docs/math.md §8)."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from fdstudio.core import (
    default_phases,
    descriptors,
    distance,
    interpolate,
    interpolate_descriptors,
    lowpass,
    match_pair,
    preset,
    progress,
    synthesize,
)

SEEDS = st.integers(0, 2**32 - 1)


def random_z(seed: int, n: int) -> np.ndarray:
    rng = np.random.default_rng(seed)
    return rng.normal(size=n) + 1j * rng.normal(size=n) + 5 * (rng.normal() + 1j * rng.normal())


@st.composite
def cast_setup(draw):
    n = draw(st.integers(8, 72))
    q1, q2, q3 = (draw(st.integers(1, 10)) for _ in range(3))
    nu = draw(st.integers(1, n // 2))
    modes = tuple(draw(st.sampled_from(["hfs", "linear", "polar"])) for _ in range(3))
    laws = tuple(draw(st.sampled_from(["uniform", "ease", "ease-in", "linear"])) for _ in range(3))
    return n, (q1, q2, q3), nu, modes, laws


# --------------------------------------------------------------------------- Fig. 3


def fig3_pair():
    z0 = preset("fig1e", 64) + (1.5 + 2j)
    zq = 0.8 * preset("star:5", 64) - (3 - 1j)
    return match_pair(z0, zq)


def test_fig3_settings_cast_replications_exact():
    z0, zq = fig3_pair()
    assert z0.size == zq.size == 64
    out = interpolate(z0, zq, 19, "cast", nu=6, phases=(8, 3, 8))
    assert out.shape == (20, 64)
    c0, cq = descriptors(z0), descriptors(zq)
    z0c, zqc = synthesize(lowpass(c0, 6)), synthesize(lowpass(cq, 6))
    np.testing.assert_allclose(out[8], z0c, rtol=0, atol=1e-12)
    np.testing.assert_allclose(out[11], zqc, rtol=0, atol=1e-12)
    assert np.array_equal(out[0], z0) and np.array_equal(out[-1], zq)
    # the casts really are smoother shapes: only |k| <= 6 left
    assert np.abs(descriptors(out[8])[7:-6]).max() < 1e-12
    assert np.abs(descriptors(out[11])[7:-6]).max() < 1e-12
    # phase 2 is classical linear interpolation between the two casts (Fig. 3)
    for j in range(4):
        np.testing.assert_allclose(out[8 + j], z0c + (j / 3) * (zqc - z0c), atol=1e-12)
    # the default phases for Q = 19 are the paper's 8, 3, 8
    np.testing.assert_allclose(interpolate(z0, zq, 19, "cast", nu=6), out, atol=0)


def test_fig3_descriptor_sequence():
    z0, zq = fig3_pair()
    c0, cq = descriptors(z0), descriptors(zq)
    spec = interpolate_descriptors(c0, cq, 19, "cast", nu=6, phases=(8, 3, 8))
    np.testing.assert_allclose(spec[8], lowpass(c0, 6), atol=1e-15)
    np.testing.assert_allclose(spec[11], lowpass(cq, 6), atol=1e-15)
    # phase 1 (HFS): the distance law from z0 toward z'0, uniform law
    d1 = distance(c0, lowpass(c0, 6))
    for q in range(9):
        assert distance(c0, spec[q]) == pytest.approx(d1 * q / 8, abs=1e-10 * d1)
    # phase 3 (HFS): from z'Q to zQ
    d3 = distance(lowpass(cq, 6), cq)
    for j in range(9):
        assert distance(lowpass(cq, 6), spec[11 + j]) == pytest.approx(d3 * j / 8, abs=1e-10 * d3)


# --------------------------------------------------------------------------- any setup


@settings(max_examples=80, deadline=None)
@given(seed=SEEDS, setup=cast_setup(), translation=st.sampled_from(["law", "uniform"]))
def test_cast_frames_and_centroid_per_phase(seed, setup, translation):
    n, (q1, q2, q3), nu, modes, laws = setup
    frames = q1 + q2 + q3
    z0, zq = random_z(seed, n), random_z(seed + 1, n)
    c0, cq = descriptors(z0), descriptors(zq)
    kw = dict(nu=nu, phases=(q1, q2, q3), phase_modes=modes, phase_laws=laws,
              translation=translation)
    out = interpolate(z0, zq, frames, "cast", **kw)
    assert out.shape == (frames + 1, n)
    assert np.array_equal(out[0], z0) and np.array_equal(out[-1], zq)
    np.testing.assert_allclose(out[q1], synthesize(lowpass(c0, nu)), rtol=0, atol=1e-12)
    np.testing.assert_allclose(out[q1 + q2], synthesize(lowpass(cq, nu)), rtol=0, atol=1e-12)
    tol = 1e-11 * (np.abs(z0).max() + np.abs(zq).max())
    centroids = out.mean(axis=1)
    # phases 1 and 3 keep the centroid fixed
    np.testing.assert_allclose(centroids[: q1 + 1], c0[0], atol=tol)
    np.testing.assert_allclose(centroids[q1 + q2 :], cq[0], atol=tol)
    # phase 2 carries it, with its own law (or uniformly)
    s2 = progress(q2, laws[1]) if translation == "law" else np.arange(q2 + 1) / q2
    np.testing.assert_allclose(
        centroids[q1 : q1 + q2 + 1], c0[0] + s2 * (cq[0] - c0[0]), atol=tol
    )
    # the descriptor sequence is the same sequence
    spec = interpolate_descriptors(c0, cq, frames, "cast", **kw)
    np.testing.assert_allclose(synthesize(spec), out, rtol=0, atol=1e-9 * (1 + np.abs(out).max()))


@settings(max_examples=50, deadline=None)
@given(seed=SEEDS, setup=cast_setup())
def test_each_phase_is_an_interpolation_of_its_own(seed, setup):
    n, (q1, q2, q3), nu, modes, laws = setup
    frames = q1 + q2 + q3
    c0 = descriptors(random_z(seed, n))
    cq = descriptors(random_z(seed + 1, n))
    c0c, cqc = lowpass(c0, nu), lowpass(cq, nu)
    spec = interpolate_descriptors(
        c0, cq, frames, "cast", nu=nu, phases=(q1, q2, q3), phase_modes=modes, phase_laws=laws
    )
    pieces = [spec[: q1 + 1], spec[q1 : q1 + q2 + 1], spec[q1 + q2 :]]
    ends = [(c0, c0c), (c0c, cqc), (cqc, cq)]
    for piece, (a, b), mode, law, q in zip(pieces, ends, modes, laws, (q1, q2, q3), strict=True):
        alone = interpolate_descriptors(a, b, q, mode, law=law)
        np.testing.assert_allclose(piece, alone, rtol=0, atol=1e-12 * (1 + np.abs(alone).max()))


@pytest.mark.parametrize("frames", range(3, 120))
def test_default_phases_split(frames):
    q1, q2, q3 = default_phases(frames)
    assert q1 + q2 + q3 == frames
    assert min(q1, q2, q3) >= 1
    assert abs(q1 - q3) <= 1


def test_default_phases_paper_values():
    assert default_phases(19) == (8, 3, 8)
    assert default_phases(3) == (1, 1, 1)
    with pytest.raises(ValueError):
        default_phases(2)


# --------------------------------------------------------------------------- validation


@pytest.mark.parametrize(
    "options",
    [
        {"phases": (8, 3, 7)},  # sums to 18
        {"phases": (8, 3, 9)},
        {"phases": (19, 0, 0)},
        {"phases": (10, -1, 10)},
        {"phases": (9, 10)},
        {"nu": 0},
        {"nu": -3},
        {"phase_modes": ("hfs", "cast", "hfs")},
        {"phase_modes": ("hfs", "linear")},
        {"phase_laws": ("uniform", "nope", "uniform")},
    ],
)
def test_cast_rejects_bad_settings(options):
    z0, zq = random_z(0, 64), random_z(1, 64)
    with pytest.raises(ValueError):
        interpolate(z0, zq, 19, "cast", **options)
    with pytest.raises(ValueError):
        interpolate_descriptors(descriptors(z0), descriptors(zq), 19, "cast", **options)


def test_cast_needs_three_steps_by_default():
    z = random_z(0, 16)
    with pytest.raises(ValueError):
        interpolate(z, 2 * z, 2, "cast")
