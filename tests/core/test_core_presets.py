"""Preset shapes and the spectra of the paper's Fig. 1 (docs/math.md §2, §12)."""

from __future__ import annotations

import numpy as np
import pytest

from fdstudio.core import (
    FIG1_C1,
    MAX_POINTS,
    PRESETS,
    CurveError,
    circle,
    clean,
    descriptors,
    fig1,
    frequencies,
    heart,
    orientation,
    perimeter,
    polygon,
    preset,
    signed_area,
    star,
)

FIG1_SPEC = {
    "a": {2: 1.0},
    "b": {2: np.exp(1j * np.pi / 3)},
    "c": {5: 1.0},
    "d": {-13: 1.0},
}


@pytest.mark.parametrize("name", PRESETS)
def test_every_preset_builds(name):
    z = preset(name)
    assert z.shape == (64,)
    assert z.dtype == complex
    assert np.all(np.isfinite(z))
    np.testing.assert_array_equal(clean(z), z)  # a valid curve, nothing to clean
    # not degenerate: a non-negligible isoperimetric ratio 4π|A|/P²
    assert 4 * np.pi * abs(signed_area(z)) / perimeter(z) ** 2 > 1e-3
    z2 = preset(f"{name}@100")
    assert z2.shape == (100,)
    np.testing.assert_array_equal(preset(name, n=100), z2)


@pytest.mark.parametrize("name", ["circle", "polygon", "star", "heart", "fig1a", "fig1b"])
def test_simple_presets_run_counter_clockwise(name):
    assert orientation(preset(name)) == 1


def test_spec_vertex_count():
    assert preset("star:5@128").shape == (128,)
    assert preset("Star:5@128 ").shape == (128,)
    assert preset("polygon:6", n=90).shape == (90,)
    assert preset("circle@3").shape == (3,)
    assert preset("heart@333").shape == (333,)


def test_preset_parameters_are_used():
    np.testing.assert_allclose(preset("circle:2.5@32"), circle(32, 2.5))
    np.testing.assert_allclose(preset("polygon:5@50"), polygon(5, 50))
    np.testing.assert_allclose(preset("star:7:0.3@70"), star(7, 70, 0.3))
    np.testing.assert_allclose(preset("star@70"), star(5, 70, 0.45))
    np.testing.assert_allclose(preset("heart@70"), heart(70))


def test_circle_descriptors():
    c = descriptors(circle(48, 2.0))
    assert c[1] == pytest.approx(2.0, abs=1e-14)
    assert np.abs(np.delete(c, 1)).max() < 1e-14


@pytest.mark.parametrize("sides", [3, 4, 6, 9])
def test_polygon_has_its_corners_and_equal_spacing(sides):
    n = sides * 10
    z = polygon(sides, n)
    corners = np.exp(2j * np.pi * np.arange(sides) / sides)
    np.testing.assert_allclose(z[::10], corners, atol=1e-12)
    steps = np.abs(np.roll(z, -1) - z)
    np.testing.assert_allclose(steps, steps[0], rtol=1e-9)


def test_star_radii():
    z = star(5, 100, inner=0.4)
    r = np.abs(z)
    assert r.max() == pytest.approx(1.0, abs=1e-12)
    assert r.min() == pytest.approx(0.4, abs=1e-12)
    # the five tips, one every 72° starting at the top
    tips = z[r > 1 - 1e-9]
    np.testing.assert_allclose(
        np.sort(np.angle(tips) % (2 * np.pi)),
        np.sort((np.pi / 2 + 2 * np.pi * np.arange(5) / 5) % (2 * np.pi)),
        atol=1e-9,
    )


@pytest.mark.parametrize("n", [27, 33, 64, 128])
@pytest.mark.parametrize("letter", sorted(FIG1_SPEC))
def test_fig1_shapes_have_exactly_the_specified_descriptors(letter, n):
    c = descriptors(fig1(letter, n))
    expected = np.zeros(n, dtype=complex)
    expected[1] = FIG1_C1
    for k, v in FIG1_SPEC[letter].items():
        expected[k] = v
    np.testing.assert_allclose(c, expected, rtol=0, atol=1e-13)
    np.testing.assert_allclose(descriptors(preset(f"fig1{letter}@{n}")), expected, atol=1e-13)


@pytest.mark.parametrize("n", [27, 64, 101])
def test_fig1e_has_only_the_named_frequencies(n):
    c = descriptors(fig1("e", n))
    k = frequencies(n)
    nonzero = set(k[np.abs(c) > 1e-12].tolist())
    assert nonzero == {1, 2, 3, -4, 5, 11}
    assert c[1] == pytest.approx(FIG1_C1, abs=1e-13)


def test_fig1_lobes_for_a_c_d():
    """Fig. 1 (a), (c), (d) show the §2 rule: |k − 1| maxima of |z − c(0)|."""
    for letter, k in [("a", 2), ("c", 5), ("d", -13)]:
        z = fig1(letter, 512)
        r = np.abs(z - z.mean())
        maxima = np.nonzero((r > np.roll(r, 1)) & (r > np.roll(r, -1)))[0]
        assert maxima.size == abs(k - 1)


def test_fig1_b_is_a_turned_copy_of_a():
    """θ(2) = π/3 turns the pattern of (a) by θ/(1 − k) = −π/3 (docs/math.md §2)."""
    n = 6 * 20
    a, b = fig1("a", n), fig1("b", n)
    shift = -n // 6  # −π/3 is −N/6 vertices
    np.testing.assert_allclose(b, np.exp(-1j * np.pi / 3) * np.roll(a, shift), atol=1e-12)


@pytest.mark.parametrize(
    "spec",
    [
        "blob",
        "",
        "fig1",
        "fig1z",
        "fig1ab",
        "star:x",
        "polygon:six",
        "circle@abc",
        "circle@",
        "circle@2",
        "circle@-5",
        "polygon:2",
        "star:1",
        "star:5:1.5",
        "star:5:0",
        "fig1a@20",
        "polygon:nan",
        "polygon:inf",
        "circle:nan",
        "circle:0",
        "circle:-1",
        f"circle@{MAX_POINTS + 1}",
        f"fig1a@{MAX_POINTS + 1}",
    ],
)
def test_bad_specs_raise_curve_error(spec):
    with pytest.raises(CurveError):
        preset(spec)


def test_bad_builder_arguments():
    with pytest.raises(CurveError):
        polygon(2)
    with pytest.raises(CurveError):
        star(1)
    with pytest.raises(CurveError):
        star(5, inner=1.0)
    with pytest.raises(CurveError):
        fig1("f")
    with pytest.raises(CurveError):
        fig1("a", 26)
    with pytest.raises(CurveError):
        preset("circle", n=2)
