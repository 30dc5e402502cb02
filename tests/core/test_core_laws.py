"""Progress laws s(q) and increments δ(q) (docs/math.md §4)."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st

from fdstudio.core import LAWS, MorphSettings, SettingsError, increments, interpolate, progress

POINTS = ((0.3, 0.1), (0.7, 0.8))


def law_kwargs(law: str, ratio: float = 3.0) -> dict:
    return {"points": POINTS} if law == "curve" else {"ratio": ratio}


def test_laws_listed():
    assert set(LAWS) == {"uniform", "linear", "ease", "ease-in", "ease-out", "curve"}


@settings(max_examples=100, deadline=None)
@given(
    law=st.sampled_from(LAWS),
    frames=st.integers(1, 200),
    ratio=st.floats(0.01, 100.0),
)
def test_every_law_starts_at_0_ends_at_1_and_never_goes_back(law, frames, ratio):
    s = progress(frames, law, **law_kwargs(law, ratio))
    assert s.shape == (frames + 1,)
    assert s[0] == 0.0
    assert s[-1] == 1.0
    assert np.all(np.diff(s) >= 0)
    assert np.all((s >= 0) & (s <= 1))


@pytest.mark.parametrize("frames", [1, 2, 7, 19, 100])
def test_uniform_is_q_over_Q(frames):
    s = progress(frames, "uniform")
    np.testing.assert_allclose(s, np.arange(frames + 1) / frames, atol=1e-15)
    np.testing.assert_allclose(increments(s, 6.0), np.full(frames, 6.0 / frames), atol=1e-14)


@settings(max_examples=100, deadline=None)
@given(frames=st.integers(2, 200), ratio=st.floats(0.05, 50.0), total=st.floats(0.01, 1e4))
def test_linear_law_ratio_is_exact_and_increments_are_affine(frames, ratio, total):
    s = progress(frames, "linear", ratio=ratio)
    d = increments(s, total)
    assert d.shape == (frames,)
    assert np.all(d > 0)
    assert d.sum() == pytest.approx(total, rel=1e-12)
    assert d[-1] / d[0] == pytest.approx(ratio, rel=1e-9)
    # δ(q) = δ0 + q·δ': constant second difference zero
    if frames >= 3:
        np.testing.assert_allclose(np.diff(d, 2), 0.0, atol=1e-9 * total / frames)
    # closed form: δ(q) ∝ 1 + (r − 1)(q − 1)/(Q − 1)
    q = np.arange(1, frames + 1)
    w = 1 + (ratio - 1) * (q - 1) / (frames - 1)
    np.testing.assert_allclose(d, total * w / w.sum(), rtol=1e-9)


def test_linear_law_paper_example_values():
    # Q = 3, r = 3: δ ∝ 1, 2, 3 → s = 0, 1/6, 1/2, 1
    np.testing.assert_allclose(progress(3, "linear", ratio=3.0), [0, 1 / 6, 1 / 2, 1], atol=1e-15)
    # r < 1 is a decreasing law: δ ∝ 2, 1 → s = 0, 2/3, 1
    np.testing.assert_allclose(progress(2, "linear", ratio=0.5), [0, 2 / 3, 1], atol=1e-15)


@pytest.mark.parametrize("frames", [1, 2, 5, 19, 64])
def test_linear_with_ratio_1_is_uniform(frames):
    np.testing.assert_allclose(
        progress(frames, "linear", ratio=1.0), progress(frames, "uniform"), atol=1e-15
    )


def test_linear_with_one_step_is_a_single_jump():
    np.testing.assert_array_equal(progress(1, "linear", ratio=5.0), [0.0, 1.0])


@pytest.mark.parametrize("frames", [2, 9, 20])
def test_ease_laws_closed_forms(frames):
    t = np.arange(frames + 1) / frames
    np.testing.assert_allclose(progress(frames, "ease"), 0.5 - 0.5 * np.cos(np.pi * t), atol=1e-15)
    np.testing.assert_allclose(progress(frames, "ease-in"), t**2, atol=1e-15)
    np.testing.assert_allclose(progress(frames, "ease-out"), 1 - (1 - t) ** 2, atol=1e-15)
    # ease is symmetric; ease-in and ease-out are mirror images
    s = progress(frames, "ease")
    np.testing.assert_allclose(s + s[::-1], 1.0, atol=1e-15)
    np.testing.assert_allclose(
        progress(frames, "ease-in") + progress(frames, "ease-out")[::-1], 1.0, atol=1e-15
    )
    # ease-in accelerates, ease-out decelerates
    assert np.all(np.diff(increments(progress(frames, "ease-in"))) > 0)
    assert np.all(np.diff(increments(progress(frames, "ease-out"))) < 0)


def test_curve_law_passes_through_its_points():
    s = progress(10, "curve", points=POINTS)
    assert s[3] == pytest.approx(0.1, abs=1e-12)
    assert s[7] == pytest.approx(0.8, abs=1e-12)
    assert s[0] == 0 and s[-1] == 1
    assert np.all(np.diff(s) >= 0)


def test_curve_law_through_the_diagonal_is_uniform():
    np.testing.assert_allclose(
        progress(12, "curve", points=[(0, 0), (1, 1)]), progress(12, "uniform"), atol=1e-14
    )
    np.testing.assert_allclose(
        progress(12, "curve", points=[(0.25, 0.25), (0.5, 0.5)]), progress(12, "uniform"),
        atol=1e-14,
    )


def test_curve_law_with_a_flat_part_holds_still():
    s = progress(10, "curve", points=[(0.2, 0.5), (0.8, 0.5)])
    np.testing.assert_allclose(s[2:9], 0.5, atol=1e-12)
    assert np.all(np.diff(s) >= 0)


@settings(max_examples=60, deadline=None)
@given(
    raw=st.lists(
        st.tuples(st.floats(0.01, 0.99), st.floats(0.0, 1.0)), min_size=2, max_size=6
    ),
    frames=st.integers(1, 60),
)
def test_curve_law_monotone_for_any_monotone_points(raw, frames):
    ts = sorted({round(t, 6) for t, _ in raw})
    assume(len(ts) >= 2)  # a drawn law takes at least two points
    ss = sorted(round(s, 6) for _, s in raw)[: len(ts)]
    points = list(zip(ts, ss, strict=True))
    s = progress(frames, "curve", points=points)
    assert s[0] == 0 and s[-1] == 1
    assert np.all(np.diff(s) >= 0)
    # the law goes through its knots where a frame falls on one
    for t, v in points:
        q = t * frames
        if abs(q - round(q)) < 1e-12:
            assert s[round(q)] == pytest.approx(v, abs=1e-9) or round(q) in (0, frames)


@pytest.mark.parametrize(
    "points",
    [
        None,
        [],
        [(0.5, 0.5)],  # one point only
        [(0.2, 0.5), (0.6, 0.3)],  # goes backwards
        [(0.4, 0.2), (0.4, 0.6)],  # two s for one t
        [(0.5, float("nan")), (0.7, 0.8)],
        [(0.5, 0.2, 0.1), (0.7, 0.8, 0.1)],  # not pairs
    ],
)
def test_curve_law_rejects_bad_points(points):
    with pytest.raises(ValueError):
        progress(10, "curve", points=points)


@pytest.mark.parametrize("law", ["", "Uniform", "cubic", "ease_in", None])
def test_unknown_law_raises(law):
    with pytest.raises(ValueError):
        progress(10, law)


@pytest.mark.parametrize("ratio", [0.0, -1.0, float("nan"), float("inf")])
def test_linear_law_rejects_bad_ratio(ratio):
    with pytest.raises(ValueError):
        progress(10, "linear", ratio=ratio)


@pytest.mark.parametrize("frames", [0, -3])
def test_progress_needs_at_least_one_step(frames):
    with pytest.raises(ValueError):
        progress(frames)


@pytest.mark.parametrize("mode", ["linear", "hfs", "cast", "polar"])
def test_interpolate_rejects_invalid_laws(mode):
    z = np.exp(2j * np.pi * np.arange(16) / 16)
    with pytest.raises(ValueError):
        interpolate(z, 2 * z, 6, mode, law="bogus")
    with pytest.raises(ValueError):
        interpolate(z, 2 * z, 6, mode, law="linear", ratio=-2)
    with pytest.raises(ValueError):
        interpolate(z, 2 * z, 6, mode, law="curve")  # no points


def test_increments_scale():
    s = np.array([0.0, 0.25, 0.5, 1.0])
    np.testing.assert_allclose(increments(s, 8.0), [2.0, 2.0, 4.0])
    np.testing.assert_allclose(increments(s), [0.25, 0.25, 0.5])


# ------------------------------------------------------------- no overflow (docs/math.md §4)


def _exact_linear(frames: int, ratio: float) -> np.ndarray:
    """s(q) in exact rational arithmetic from δ(q) ∝ 1 + (r − 1)(q − 1)/(Q − 1)."""
    from fractions import Fraction

    r = Fraction(ratio)
    w = [1 + (r - 1) * Fraction(q, frames - 1) for q in range(frames)]
    total = sum(w)
    acc, out = Fraction(0), [0.0]
    for v in w:
        acc += v
        out.append(float(acc / total))
    return np.array(out)


@settings(max_examples=150, deadline=None)
@given(frames=st.integers(2, 60),
       ratio=st.floats(min_value=5e-324, max_value=1.7976931348623157e308,
                       allow_nan=False, allow_infinity=False))
def test_linear_law_never_overflows(frames, ratio):
    s = progress(frames, "linear", ratio=ratio)
    assert np.all(np.isfinite(s))
    assert s[0] == 0.0 and s[-1] == 1.0
    assert np.all(np.diff(s) >= 0)
    np.testing.assert_allclose(s, _exact_linear(frames, ratio), rtol=1e-12, atol=1e-15)


def test_huge_ratio_gives_the_right_progress():
    s = progress(5, "linear", ratio=1.7e308)
    assert not np.array_equal(s, [0, 0, 0, 0, 0, 1])
    # δ(1) ≈ 0 and δ(q) ∝ q − 1 beyond: s = [0, 0, 0.1, 0.3, 0.6, 1] to rounding
    np.testing.assert_allclose(s, [0.0, 0.0, 0.1, 0.3, 0.6, 1.0], atol=1e-15)
    np.testing.assert_allclose(progress(5, "linear", ratio=1.7e308), _exact_linear(5, 1.7e308))


@pytest.mark.parametrize("ratio", [0.0, -1.0, -0.0, float("nan"), float("inf"),
                                   float("-inf"), "abc", None, True])
@pytest.mark.parametrize("law", ["linear", "uniform", "ease"])
def test_bad_ratio_is_refused_whatever_the_law(ratio, law):
    with pytest.raises(ValueError, match="ratio"):
        progress(10, law, ratio=ratio)
    z = np.exp(2j * np.pi * np.arange(16) / 16)
    with pytest.raises(ValueError, match="ratio"):
        interpolate(z, 2 * z, 6, "hfs", law=law, ratio=ratio)
    with pytest.raises(ValueError, match="ratio"):
        interpolate(z, 2 * z, 6, "cast", law=law, phase_ratios=(1.0, ratio, 1.0))
    with pytest.raises(SettingsError, match="ratio"):
        MorphSettings(law=law, ratio=ratio)
