"""Interpolation in general: exact ends, linear = eq. (4), translation, polar
(docs/math.md §5-6)."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from fdstudio.core import (
    MODES,
    Alignment,
    apply_alignment,
    descriptors,
    interpolate,
    interpolate_descriptors,
    lowpass,
    preset,
    progress,
    signed_area,
    synthesize,
)
from fdstudio.core.auto import choose

SEEDS = st.integers(0, 2**32 - 1)
CURVE_POINTS = ((0.25, 0.1), (0.6, 0.7))


def random_z(seed: int, n: int) -> np.ndarray:
    rng = np.random.default_rng(seed)
    return rng.normal(size=n) + 1j * rng.normal(size=n) + 4 * (rng.normal() + 1j * rng.normal())


@st.composite
def laws(draw):
    name = draw(st.sampled_from(["uniform", "linear", "ease", "ease-in", "ease-out", "curve"]))
    opts: dict = {"law": name}
    if name == "linear":
        opts["ratio"] = draw(st.floats(0.1, 10.0))
    if name == "curve":
        opts["points"] = CURVE_POINTS
    return opts


def s_of(frames, opts):
    return progress(frames, opts.get("law", "uniform"), opts.get("ratio", 3.0), opts.get("points"))


def test_modes():
    assert {"linear", "hfs", "cast", "polar"} <= set(MODES)


# --------------------------------------------------------------------------- exact ends


@settings(max_examples=100, deadline=None)
@given(
    seed=SEEDS,
    n=st.integers(3, 80),
    frames=st.integers(3, 25),
    mode=st.sampled_from(MODES),
    opts=laws(),
    translation=st.sampled_from(["law", "uniform"]),
    synthesis=st.sampled_from(["batched", "incremental"]),
)
def test_first_and_last_frames_are_the_key_shapes_exactly(
    seed, n, frames, mode, opts, translation, synthesis
):
    z0, zq = random_z(seed, n), random_z(seed + 1, n)
    # the incremental update is HFS's own
    synth = {"synthesis": synthesis} if mode == "hfs" else {}
    out = interpolate(z0, zq, frames, mode, translation=translation, **synth, **opts)
    assert out.shape == (frames + 1, n)
    assert np.array_equal(out[0], z0)
    if mode == "auto":  # auto may re-index the end shape: the same polygon, another start
        chosen = choose(z0, zq, frames, translation=translation, **opts)[1]
        al = Alignment(chosen.get("shift", 0), chosen.get("reverse", False), 0.0)
        zq = apply_alignment(zq, al)
    assert np.array_equal(out[-1], zq)
    assert np.all(np.isfinite(out))
    if mode == "auto":
        return  # auto's descriptor path: tests/core/test_core_auto.py
    c0, cq = descriptors(z0), descriptors(zq)
    spec = interpolate_descriptors(c0, cq, frames, mode, translation=translation, **opts)
    assert np.array_equal(spec[0], c0)
    assert np.array_equal(spec[-1], cq)


@pytest.mark.parametrize("mode", ["linear", "hfs", "polar"])
def test_one_step_gives_just_the_two_shapes(mode):
    z0, zq = random_z(1, 12), random_z(2, 12)
    out = interpolate(z0, zq, 1, mode)
    assert out.shape == (2, 12)
    assert np.array_equal(out[0], z0) and np.array_equal(out[1], zq)


# --------------------------------------------------------------------------- linear


@settings(max_examples=80, deadline=None)
@given(seed=SEEDS, n=st.integers(3, 80), frames=st.integers(1, 30), opts=laws())
def test_linear_mode_is_eq4_for_every_law(seed, n, frames, opts):
    z0, zq = random_z(seed, n), random_z(seed + 1, n)
    s = s_of(frames, opts)
    expected = (1 - s)[:, None] * z0[None, :] + s[:, None] * zq[None, :]
    out = interpolate(z0, zq, frames, "linear", **opts)
    np.testing.assert_allclose(out, expected, rtol=0, atol=1e-12 * np.abs(expected).max())
    # eq. (3) on the descriptors is the same sequence (linearity of the transform)
    spec = interpolate_descriptors(descriptors(z0), descriptors(zq), frames, "linear", **opts)
    c0, cq = descriptors(z0), descriptors(zq)
    c_expected = (1 - s)[:, None] * c0[None, :] + s[:, None] * cq[None, :]
    scale = np.abs(expected).max()
    np.testing.assert_allclose(spec, c_expected, rtol=0, atol=1e-12 * scale)
    np.testing.assert_allclose(synthesize(spec), expected, rtol=0, atol=1e-10 * scale)
    # the spectral path (translation "uniform" with the uniform law) gives eq. (4) too
    if opts["law"] == "uniform":
        alt = interpolate(z0, zq, frames, "linear", translation="uniform")
        np.testing.assert_allclose(alt, expected, rtol=0, atol=1e-10 * np.abs(expected).max())


# --------------------------------------------------------------------------- translation


@settings(max_examples=60, deadline=None)
@given(
    seed=SEEDS,
    n=st.integers(3, 64),
    frames=st.integers(2, 20),
    mode=st.sampled_from(["linear", "hfs", "polar"]),
    law=st.sampled_from(["ease-in", "ease-out", "ease", "linear"]),
)
def test_translation_law_vs_uniform(seed, n, frames, mode, law):
    z0, zq = random_z(seed, n), random_z(seed + 1, n)
    c0, cq = descriptors(z0), descriptors(zq)
    s = progress(frames, law, 5.0)
    t = np.arange(frames + 1) / frames
    with_law = interpolate(z0, zq, frames, mode, law=law, ratio=5.0, translation="law")
    uniform = interpolate(z0, zq, frames, mode, law=law, ratio=5.0, translation="uniform")
    tol = 1e-10 * (np.abs(z0).max() + np.abs(zq).max())
    np.testing.assert_allclose(with_law.mean(axis=1), c0[0] + s * (cq[0] - c0[0]), atol=tol)
    np.testing.assert_allclose(uniform.mean(axis=1), c0[0] + t * (cq[0] - c0[0]), atol=tol)
    # the translation option moves the centroid only: the shapes about it are the same
    np.testing.assert_allclose(
        with_law - with_law.mean(axis=1, keepdims=True),
        uniform - uniform.mean(axis=1, keepdims=True),
        atol=tol,
    )
    spec = interpolate_descriptors(c0, cq, frames, mode, law=law, ratio=5.0, translation="uniform")
    np.testing.assert_allclose(spec[:, 0], c0[0] + t * (cq[0] - c0[0]), atol=tol)


# --------------------------------------------------------------------------- polar


def rotated_about_centroid(z: np.ndarray, degrees: float) -> np.ndarray:
    c = z.mean()
    return c + np.exp(1j * np.deg2rad(degrees)) * (z - c)


@pytest.mark.parametrize("spec", ["heart", "fig1e", "star:5:0.4"])
@pytest.mark.parametrize("degrees", [170.0, -170.0, 120.0])
def test_polar_keeps_the_area_of_a_rotating_shape_linear_collapses_it(spec, degrees):
    z0 = preset(spec) + (2.0 - 1.0j)  # off the origin: rotation about the centroid
    zq = rotated_about_centroid(z0, degrees)
    frames = 20
    area0 = signed_area(z0)
    polar = interpolate(z0, zq, frames, "polar")
    areas = signed_area(polar)
    assert np.all(np.abs(np.abs(areas) - abs(area0)) <= 0.01 * abs(area0))
    # in fact each frame is z0 turned by s(q)·angle about the fixed centroid
    for q, frame in enumerate(polar):
        np.testing.assert_allclose(
            frame, rotated_about_centroid(z0, degrees * q / frames), atol=1e-10
        )
    if abs(degrees) == 170.0:
        linear = interpolate(z0, zq, frames, "linear")
        assert abs(signed_area(linear[frames // 2])) < 0.05 * abs(area0)


@settings(max_examples=60, deadline=None)
@given(seed=SEEDS, n=st.integers(3, 64), frames=st.integers(1, 20), opts=laws())
def test_polar_interpolates_every_amplitude_linearly(seed, n, frames, opts):
    c0 = descriptors(random_z(seed, n))
    cq = descriptors(random_z(seed + 1, n))
    s = s_of(frames, opts)
    spec = interpolate_descriptors(c0, cq, frames, "polar", **opts)
    amp = (1 - s)[:, None] * np.abs(c0)[None, :] + s[:, None] * np.abs(cq)[None, :]
    np.testing.assert_allclose(np.abs(spec[:, 1:]), amp[:, 1:], atol=1e-12 * amp.max())
    np.testing.assert_allclose(spec[:, 0], c0[0] + s * (cq[0] - c0[0]), atol=1e-12 * amp.max())
    # each phase turns by at most half a turn away from the overall rotation φ
    phi = np.angle(np.sum(np.conj(c0[1:]) * cq[1:]))
    both = (np.abs(c0) > 0) & (np.abs(cq) > 0)
    both[0] = False
    if frames >= 2:
        turn = np.angle(spec[1][both] / c0[both]) if s[1] > 0 else np.zeros(both.sum())
        assert np.all(np.abs(np.angle(np.exp(1j * (turn - s[1] * phi)))) <= s[1] * np.pi + 1e-9)


def test_polar_with_a_zero_component_keeps_the_other_phase():
    c0 = np.array([0, 1, 0, 0], dtype=complex)
    cq = np.array([0, 1, 0.5j, 0], dtype=complex)
    spec = interpolate_descriptors(c0, cq, 4, "polar")
    # c(2) grows from 0 along the phase of its end value
    np.testing.assert_allclose(spec[:, 2], 0.5j * np.arange(5) / 4, atol=1e-15)
    np.testing.assert_allclose(spec[:, 1], 1.0, atol=1e-15)


# --------------------------------------------------------------------------- validation


def test_interpolate_rejects_mismatched_shapes_and_bad_options():
    z = random_z(0, 16)
    with pytest.raises(ValueError):
        interpolate(z, random_z(1, 17), 5)
    with pytest.raises(ValueError):
        interpolate(z[None, :], z[None, :], 5)
    with pytest.raises(ValueError):
        interpolate_descriptors(descriptors(z), descriptors(z)[:8], 5)
    with pytest.raises(ValueError):
        interpolate(z, z, 5, "morph")
    with pytest.raises(ValueError):
        interpolate(z, z, 0)
    with pytest.raises(TypeError):
        interpolate(z, z, 5, "hfs", speed=2)
    for name, bad in [
        ("translation", "none"),
        ("order", "random"),
        ("alpha", "imaginary"),
        ("synthesis", "gpu"),
    ]:
        with pytest.raises(ValueError):
            interpolate(z, z, 5, "hfs", **{name: bad})


@pytest.mark.parametrize(("mode", "synthesis"), [("linear", "batched"), ("hfs", "batched"),
                                                  ("hfs", "incremental"), ("polar", "batched")])
def test_a_pure_translation_moves_the_shape_rigidly(mode, synthesis):
    """D = 0 (the same shape elsewhere): every frame is the shape, moved by s(q)·Δ."""
    z0 = preset("heart", 32)
    move = 3 - 4j
    frames = 6
    out = interpolate(z0, z0 + move, frames, mode, law="ease-in", synthesis=synthesis)
    s = progress(frames, "ease-in")
    np.testing.assert_allclose(out, z0[None, :] + s[:, None] * move, atol=1e-12)


def test_cast_of_a_pure_translation():
    """Casting the same shape: phase 1 smooths it in place, phase 2 moves the cast rigidly,
    phase 3 sharpens it again at the end position."""
    z0 = preset("heart", 32)
    move = 3 - 4j
    out = interpolate(z0, z0 + move, 6, "cast", law="ease-in", phases=(2, 1, 3), nu=3)
    cast = synthesize(lowpass(descriptors(z0), 3))
    np.testing.assert_allclose(out[2], cast, atol=1e-12)
    np.testing.assert_allclose(out[3], cast + move, atol=1e-12)
    s = np.array([0, 0, 0, 1, 1, 1, 1])
    np.testing.assert_allclose(out.mean(axis=1), z0.mean() + s * move, atol=1e-12)


# ----------------------------------------------------- polar: negligible components (§13)


@st.composite
def sparse_shape(draw, n):
    """A shape whose spectrum has exact zeros (as presets and low-passed shapes do)."""
    rng = np.random.default_rng(draw(SEEDS))
    c = np.zeros(n, dtype=complex)
    live = rng.random(n) < draw(st.floats(0.05, 0.6))
    live[1] = True
    c[live] = rng.uniform(0.1, 3.0, live.sum()) * np.exp(2j * np.pi * rng.random(live.sum()))
    c[0] = 2 * (rng.normal() + 1j * rng.normal())
    return synthesize(c)


@settings(max_examples=100, deadline=None)
@given(data=st.data(), n=st.integers(3, 128), frames=st.integers(1, 20),
       shift=st.complex_numbers(max_magnitude=1e-15), which=st.sampled_from([0, 1]))
def test_polar_translation_by_1e15_moves_no_frame(data, n, frames, shift, which):
    z0, zq = data.draw(sparse_shape(n)), data.draw(sparse_shape(n))
    base = interpolate(z0, zq, frames, "polar")
    moved = (interpolate(z0 + shift, zq, frames, "polar") if which == 0
             else interpolate(z0, zq + shift, frames, "polar"))
    assert np.abs(moved - base).max() <= 1e-12


@pytest.mark.parametrize(("a", "b"), [("circle@64", "star:5@64"), ("heart@64", "circle@64"),
                                      ("polygon:6@64", "star:5@64")])
def test_polar_presets_ignore_a_tiny_translation(a, b):
    z0, zq = preset(a), preset(b)
    base = interpolate(z0, zq, 10, "polar")
    assert np.abs(interpolate(z0 + 1e-15, zq, 10, "polar") - base).max() <= 1e-12
    assert np.abs(interpolate(z0, zq + 1e-15j, 10, "polar") - base).max() <= 1e-12


def test_polar_negligible_component_takes_the_other_ends_phase():
    n = 16
    c0 = np.zeros(n, dtype=complex)
    cq = np.zeros(n, dtype=complex)
    c0[1] = cq[1] = 2.0
    c0[3] = 1e-12 * np.exp(2.0j)  # below τ·max|c0| = 2e-9: no phase of its own
    cq[3] = 0.5 * np.exp(-1.0j)
    c0[5] = 0.4 * np.exp(0.3j)  # and this one shrinks to (near) nothing without spinning
    cq[5] = 1e-13 * np.exp(-2.5j)
    seq = interpolate_descriptors(c0, cq, 8, "polar")
    np.testing.assert_allclose(np.angle(seq[1:, 3]), -1.0, atol=1e-12)
    np.testing.assert_allclose(np.angle(seq[:-1, 5]), 0.3, atol=1e-12)
    np.testing.assert_allclose(np.abs(seq[:, 3]),
                               np.abs(c0[3]) + np.linspace(0, 1, 9) * (0.5 - np.abs(c0[3])))


# ------------------------------------------------------------------ refused input (§1, §9)


@pytest.mark.parametrize("n", [0, 1, 2])
@pytest.mark.parametrize("mode", ["linear", "hfs", "cast", "polar"])
def test_fewer_than_three_vertices_are_refused(n, mode):
    z = np.exp(2j * np.pi * np.arange(n) / max(n, 1))
    with pytest.raises(ValueError, match="at least 3 vertices"):
        interpolate(z, 2 * z, 6, mode)
    with pytest.raises(ValueError, match="at least 3 vertices"):
        interpolate_descriptors(z, 2 * z, 6, mode)


@given(n=st.integers(3, 40), mode=st.sampled_from(["linear", "hfs", "cast", "polar"]))
@settings(max_examples=30, deadline=None)
def test_three_vertices_and_more_are_accepted(n, mode):
    z = np.exp(2j * np.pi * np.arange(n) / n)
    out = interpolate(z, 2 * z + 1, 6, mode)
    assert out.shape == (7, n) and np.array_equal(out[-1], 2 * z + 1)


@pytest.mark.parametrize("mode", ["linear", "cast", "polar"])
def test_incremental_synthesis_is_hfs_only(mode):
    z = preset("circle@16")
    with pytest.raises(ValueError, match="only applies to mode 'hfs'"):
        interpolate(z, 2 * z, 6, mode, synthesis="incremental")
    # the default is accepted everywhere
    assert interpolate(z, 2 * z, 6, mode, synthesis="batched").shape == (7, 16)
    assert interpolate(z, 2 * z, 6, "hfs", synthesis="incremental").shape == (7, 16)
