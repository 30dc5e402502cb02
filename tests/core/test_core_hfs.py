"""High-frequency substitution (paper §3.2, docs/math.md §7 and §9)."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from fdstudio.core import (
    descriptors,
    distance,
    hfs_frame,
    hfs_order,
    interpolate,
    interpolate_descriptors,
    progress,
    synthesize,
)

SEEDS = st.integers(0, 2**32 - 1)

CURVE_POINTS = ((0.2, 0.05), (0.5, 0.3), (0.8, 0.9))


def random_z(seed: int, n: int, scale: float = 1.0) -> np.ndarray:
    rng = np.random.default_rng(seed)
    # a random closed polygon with a decaying spectrum, as drawn shapes have
    k = np.arange(n)
    k = np.where(k > n // 2, k - n, k)
    c = (rng.normal(size=n) + 1j * rng.normal(size=n)) / (1 + np.abs(k)) ** rng.uniform(0, 1.5)
    c[0] = 3 * (rng.normal() + 1j * rng.normal())
    return scale * synthesize(c)


@st.composite
def laws(draw):
    """(law, options) for every law the app offers."""
    name = draw(st.sampled_from(["uniform", "linear", "ease", "ease-in", "ease-out", "curve"]))
    opts: dict = {"law": name}
    if name == "linear":
        opts["ratio"] = draw(st.floats(0.1, 10.0))
    if name == "curve":
        opts["points"] = CURVE_POINTS
    return opts


def s_of(frames: int, opts: dict) -> np.ndarray:
    return progress(
        frames, opts.get("law", "uniform"), opts.get("ratio", 3.0), opts.get("points")
    )


def status(frame: np.ndarray, c0: np.ndarray, cq: np.ndarray, order: np.ndarray) -> str:
    """One letter per component of the order with D_k > 0: 0 (= c0), Q (= cQ), P (neither)."""
    out = []
    for k in order:
        if c0[k] == cq[k]:
            continue
        if frame[k] == cq[k]:
            out.append("Q")
        elif frame[k] == c0[k]:
            out.append("0")
        else:
            out.append("P")
    return "".join(out)


# --------------------------------------------------------------------------- the distance law


@settings(max_examples=100, deadline=None)
@given(
    seed=SEEDS,
    n=st.integers(3, 64),
    frames=st.integers(1, 30),
    opts=laws(),
    low_first=st.booleans(),
)
def test_distance_law_for_every_law(seed, n, frames, opts, low_first):
    """d(c0, cq) = S(q) and d(cq, cQ) = D − S(q), every q, every law (docs/math.md §7)."""
    c0 = descriptors(random_z(seed, n))
    cq = descriptors(random_z(seed + 1, n))
    order = "low-first" if low_first else "high-first"
    seq = interpolate_descriptors(c0, cq, frames, "hfs", order=order, **opts)
    assert seq.shape == (frames + 1, n)
    d_total = distance(c0, cq)
    s_cum = s_of(frames, opts) * d_total
    tol = 1e-9 * d_total
    for q in range(frames + 1):
        assert distance(c0, seq[q]) == pytest.approx(s_cum[q], abs=tol)
        assert distance(seq[q], cq) == pytest.approx(d_total - s_cum[q], abs=tol)


@settings(max_examples=80, deadline=None)
@given(seed=SEEDS, n=st.integers(3, 64), frames=st.integers(1, 30), opts=laws())
def test_partial_component_lies_on_the_semicircle(seed, n, frames, opts):
    """The partial c(k) sees [c0(k), cQ(k)] at a right angle, with |c − c0|² = λ·D_k."""
    c0 = descriptors(random_z(seed, n))
    cq = descriptors(random_z(seed + 1, n))
    seq = interpolate_descriptors(c0, cq, frames, "hfs", **opts)
    for frame in seq:
        for k in range(1, n):
            if frame[k] in (c0[k], cq[k]):
                continue
            delta = cq[k] - c0[k]
            t = (frame[k] - c0[k]) / delta
            tol = 1e-12 * (np.abs(c0).max() + np.abs(cq).max()) / abs(delta)
            assert abs(t - 0.5) == pytest.approx(0.5, abs=tol)


@settings(max_examples=80, deadline=None)
@given(seed=SEEDS, n=st.integers(3, 64), frames=st.integers(1, 30), opts=laws())
def test_real_alpha_gives_straight_line_partials(seed, n, frames, opts):
    c0 = descriptors(random_z(seed, n))
    cq = descriptors(random_z(seed + 1, n))
    seq = interpolate_descriptors(c0, cq, frames, "hfs", alpha="real", **opts)
    s_cum = s_of(frames, opts) * distance(c0, cq)
    order = hfs_order(n)
    for q, frame in enumerate(seq):
        st_ = status(frame, c0, cq, order)
        assert st_.count("P") <= 1
        partial = [k for k in range(1, n) if frame[k] not in (c0[k], cq[k])]
        dist = distance(c0, frame)
        assert dist <= s_cum[q] + 1e-9 * (1 + s_cum[q])  # λ² D_k <= λ D_k
        scale = np.abs(c0).max() + np.abs(cq).max()
        for k in partial:
            delta = cq[k] - c0[k]
            t = (frame[k] - c0[k]) / delta
            tol = 1e-12 * scale / abs(delta)
            assert abs(t.imag) < tol
            assert -tol <= t.real <= 1 + tol
            # the same λ as the complex alpha: budget left over by the whole components
            whole = sum(abs(c0[j] - cq[j]) ** 2 for j in range(1, n) if frame[j] == cq[j])
            lam = (s_cum[q] - whole) / abs(delta) ** 2
            assert t.real == pytest.approx(lam, abs=1e-9 * (1 + s_cum[-1] / abs(delta) ** 2))


def test_real_alpha_example_value():
    """One component, half the budget: complex α goes to c0 + (1 − j)/2 · Δ, real α to Δ/2."""
    c0 = np.zeros(4, dtype=complex)
    cq = np.zeros(4, dtype=complex)
    c0[1], cq[1] = 1.0, 3.0  # D = 4, only k = 1 differs
    cplx = interpolate_descriptors(c0, cq, 2, "hfs")
    real = interpolate_descriptors(c0, cq, 2, "hfs", alpha="real")
    # λ = 1/2: α = 1/2 + j/2, c = α·1 + (1 − α)·3 = 2 − j
    assert cplx[1][1] == pytest.approx(2 - 1j, abs=1e-14)
    assert real[1][1] == pytest.approx(2.0, abs=1e-14)
    assert distance(c0, cplx[1]) == pytest.approx(2.0)
    assert distance(c0, real[1]) == pytest.approx(1.0)


# --------------------------------------------------------------------------- structure


@settings(max_examples=80, deadline=None)
@given(
    seed=SEEDS,
    n=st.integers(3, 64),
    frames=st.integers(1, 40),
    opts=laws(),
    low_first=st.booleans(),
    alpha=st.sampled_from(["complex", "real"]),
)
def test_at_most_one_partial_and_substitution_is_a_growing_prefix(
    seed, n, frames, opts, low_first, alpha
):
    c0 = descriptors(random_z(seed, n))
    cq = descriptors(random_z(seed + 1, n))
    order_name = "low-first" if low_first else "high-first"
    seq = interpolate_descriptors(c0, cq, frames, "hfs", order=order_name, alpha=alpha, **opts)
    order = hfs_order(n, low_first=low_first)
    prev_q = -1
    substituted_before = np.zeros(n, dtype=bool)
    for frame in seq:
        partial = [k for k in range(1, n) if frame[k] != c0[k] and frame[k] != cq[k]]
        assert len(partial) <= 1
        st_ = status(frame, c0, cq, order)
        # walking the order: whole substitutions, at most one partial, then untouched
        assert st_ == "Q" * st_.count("Q") + "P" * st_.count("P") + "0" * st_.count("0")
        nq = st_.count("Q")
        assert nq >= prev_q
        prev_q = nq
        # a substituted component keeps cQ(k) in every later frame
        is_q = (frame == cq) & (c0 != cq)
        is_q[0] = False
        assert np.all(is_q[substituted_before])
        substituted_before |= is_q
    assert status(seq[-1], c0, cq, order) == "Q" * len(status(seq[-1], c0, cq, order))


def test_high_first_changes_the_highest_frequency_first_and_low_first_the_lowest():
    n = 16
    c0 = np.zeros(n, dtype=complex)
    cq = np.zeros(n, dtype=complex)
    c0[1], cq[1] = 1.0, 2.0  # D_1 = 1
    cq[8] = 0.3  # k = N/2, D = 0.09
    cq[-3] = 0.4j  # k = −3, D = 0.16
    frames = 10  # δ = 0.125 per frame (D = 1.25)
    hi = interpolate_descriptors(c0, cq, frames, "hfs")
    lo = interpolate_descriptors(c0, cq, frames, "hfs", order="low-first")
    changed_hi = [k for k in range(1, n) if hi[1][k] != c0[k]]
    changed_lo = [k for k in range(1, n) if lo[1][k] != c0[k]]
    # high first: k = 8 whole (0.09), then k = −3 partial with λ = 0.035/0.16
    assert changed_hi == [8, n - 3]
    assert hi[1][8] == cq[8]
    lam = (0.125 - 0.09) / 0.16
    alpha = (1 - lam) + 1j * np.sqrt(lam * (1 - lam))
    assert hi[1][n - 3] == pytest.approx(alpha * c0[n - 3] + (1 - alpha) * cq[n - 3], abs=1e-14)
    # low first: only k = 1, partial, λ = 0.125
    assert changed_lo == [1]
    lam = 0.125
    alpha = (1 - lam) + 1j * np.sqrt(lam * (1 - lam))
    assert lo[1][1] == pytest.approx(alpha * 1.0 + (1 - alpha) * 2.0, abs=1e-14)
    # distance law holds in both orders
    for q in range(frames + 1):
        assert distance(c0, hi[q]) == pytest.approx(1.25 * q / frames, abs=1e-12)
        assert distance(c0, lo[q]) == pytest.approx(1.25 * q / frames, abs=1e-12)


def test_large_component_spans_several_frames_on_one_semicircle():
    n = 8
    c0 = np.zeros(n, dtype=complex)
    cq = np.zeros(n, dtype=complex)
    c0[2], cq[2] = -1.0, 1.0  # D_2 = 4, the only change
    seq = interpolate_descriptors(c0, cq, 4, "hfs")
    for q in range(5):
        lam = q / 4
        assert distance(c0, seq[q]) == pytest.approx(4 * lam, abs=1e-12)
        # on the circle of diameter [−1, 1], i.e. the unit circle
        assert abs(seq[q][2]) == pytest.approx(1.0, abs=1e-12)
    # successive frames are then not δ = 1 apart: λ 1/4 → 1/2 moves by 2 − √3 only
    steps = [distance(seq[q], seq[q + 1]) for q in range(4)]
    assert steps[0] == pytest.approx(1.0, abs=1e-12)
    assert steps[1] == pytest.approx(2 - np.sqrt(3), abs=1e-12)


# --------------------------------------------------------------------------- references


@settings(max_examples=80, deadline=None)
@given(
    seed=SEEDS,
    n=st.integers(3, 64),
    frames=st.integers(1, 30),
    opts=laws(),
    low_first=st.booleans(),
    alpha=st.sampled_from(["complex", "real"]),
)
def test_hfs_frame_reference_agrees_with_the_sequence(seed, n, frames, opts, low_first, alpha):
    c0 = descriptors(random_z(seed, n))
    cq = descriptors(random_z(seed + 1, n))
    order = "low-first" if low_first else "high-first"
    seq = interpolate_descriptors(c0, cq, frames, "hfs", order=order, alpha=alpha, **opts)
    s_cum = s_of(frames, opts) * distance(c0, cq)
    scale = np.abs(c0).max() + np.abs(cq).max()
    for q in range(frames + 1):
        ref = hfs_frame(c0, cq, s_cum[q], order=order, alpha=alpha)
        assert ref[0] == c0[0]  # hfs_frame keeps c(0): translation is applied apart
        np.testing.assert_allclose(seq[q][1:], ref[1:], rtol=0, atol=1e-6 * scale)


def test_hfs_frame_explicit():
    c0 = np.array([0, 1, 0, 0, 0], dtype=complex)
    cq = np.array([0, 2, 0.5, 1.0, 0], dtype=complex)
    # order for N = 5: k = −2 (slot 3), 2 (slot 2), −1 (slot 4), 1 (slot 1)
    ref = hfs_frame(c0, cq, 1.0)  # k = −2: D = 1 fits exactly, then k = 2 gets λ = 0
    assert ref.tolist() == [0, 1, 0, 1.0, 0]
    ref = hfs_frame(c0, cq, 1.125)  # k = 2: λ = 0.125/0.25 = 1/2
    assert ref[3] == 1.0
    assert ref[2] == pytest.approx(0.5 * (0.5 - 0.5j), abs=1e-15)
    assert ref[1] == 1.0


@settings(max_examples=60, deadline=None)
@given(
    seed=SEEDS,
    n=st.integers(3, 64),
    frames=st.integers(1, 30),
    opts=laws(),
    low_first=st.booleans(),
    alpha=st.sampled_from(["complex", "real"]),
    translation=st.sampled_from(["law", "uniform"]),
)
def test_incremental_synthesis_equals_batched(seed, n, frames, opts, low_first, alpha, translation):
    z0 = random_z(seed, n)
    zq = random_z(seed + 1, n)
    kw = dict(opts, order="low-first" if low_first else "high-first", alpha=alpha,
              translation=translation)
    batched = interpolate(z0, zq, frames, "hfs", **kw)
    incremental = interpolate(z0, zq, frames, "hfs", synthesis="incremental", **kw)
    scale = np.abs(z0).max() + np.abs(zq).max()
    np.testing.assert_allclose(incremental, batched, rtol=0, atol=1e-9 * scale)
    # and both are the synthesis of the descriptor sequence
    spec = interpolate_descriptors(descriptors(z0), descriptors(zq), frames, "hfs", **kw)
    np.testing.assert_allclose(batched, synthesize(spec), rtol=0, atol=1e-9 * scale)
    assert np.array_equal(incremental[0], z0) and np.array_equal(incremental[-1], zq)


def test_paper_fig2_settings():
    """Fig. 2: N = 64, Q = 19, increasing linear law; δ(q) grows, the distance law holds."""
    from fdstudio.core import preset

    z0, zq = preset("fig1e"), preset("star:5")
    frames = 19
    c0, cq = descriptors(z0), descriptors(zq)
    seq = interpolate_descriptors(c0, cq, frames, "hfs", law="linear", ratio=3.0)
    d_total = distance(c0, cq)
    cum = np.array([distance(c0, f) for f in seq])
    inc = np.diff(cum)
    assert np.all(np.diff(inc) > 0)  # increasing law
    assert inc[-1] / inc[0] == pytest.approx(3.0, rel=1e-9)
    assert cum[-1] == pytest.approx(d_total, rel=1e-12)


@settings(max_examples=60, deadline=None)
@given(
    seed=SEEDS,
    n=st.integers(3, 12),
    frames=st.integers(24, 120),
    opts=laws(),
    low_first=st.booleans(),
    alpha=st.sampled_from(["complex", "real"]),
    translation=st.sampled_from(["law", "uniform"]),
)
def test_many_frames_per_component_vertices_equal_the_spectra(
    seed, n, frames, opts, low_first, alpha, translation
):
    """Q well above N: many frames share their substituted set (the grouped synthesis);
    the vertices are still exactly the synthesis of the HFS spectra."""
    z0 = random_z(seed, n)
    zq = random_z(seed + 1, n)
    kw = dict(opts, order="low-first" if low_first else "high-first", alpha=alpha,
              translation=translation)
    out = interpolate(z0, zq, frames, "hfs", **kw)
    spec = interpolate_descriptors(descriptors(z0), descriptors(zq), frames, "hfs", **kw)
    scale = np.abs(z0).max() + np.abs(zq).max()
    np.testing.assert_allclose(out, synthesize(spec), rtol=0, atol=1e-9 * scale)
    incremental = interpolate(z0, zq, frames, "hfs", synthesis="incremental", **kw)
    np.testing.assert_allclose(out, incremental, rtol=0, atol=1e-9 * scale)
    assert np.array_equal(out[0], z0) and np.array_equal(out[-1], zq)
    if alpha == "real":
        return  # the straight-line partial does not keep the distance law
    # and the distance law on the vertices: Σ|z_q − z0|² − N|Δc(0)|² = N·S(q)
    d_total = distance(descriptors(z0), descriptors(zq))
    s_cum = s_of(frames, opts) * d_total
    dc0 = spec[:, 0] - descriptors(z0)[0]
    lhs = np.sum(np.abs(out - z0[None, :]) ** 2, axis=1) - n * np.abs(dc0) ** 2
    np.testing.assert_allclose(lhs, n * s_cum, rtol=0, atol=1e-8 * n * (1 + d_total))


@pytest.mark.parametrize("frames", [1, 2, 7, 40, 200])
def test_hfs_vertices_for_a_simple_pair_any_q(frames):
    """A circle growing into a bigger one with a high harmonic, Q from 1 to 200."""
    n = 16
    z0 = np.exp(2j * np.pi * np.arange(n) / n)
    cq = np.zeros(n, dtype=complex)
    cq[1], cq[5], cq[-3] = 2.0, 0.3j, -0.2
    zq = synthesize(cq) + 1j
    out = interpolate(z0, zq, frames, "hfs", law="ease")
    spec = interpolate_descriptors(descriptors(z0), cq + np.eye(n)[0] * 1j, frames, "hfs",
                                   law="ease")
    np.testing.assert_allclose(out, synthesize(spec), rtol=0, atol=1e-12)


# ------------------------------------------------------- budgets on a boundary (docs/math.md §7)


@settings(max_examples=150, deadline=None)
@given(
    seed=SEEDS,
    n=st.integers(3, 96),
    per=st.integers(1, 4),
    low_first=st.booleans(),
    alpha=st.sampled_from(["complex", "real"]),
    synthesis=st.sampled_from(["batched", "incremental"]),
)
def test_budget_on_a_component_boundary_substitutes_exactly(
    seed, n, per, low_first, alpha, synthesis
):
    """Q steps of equal D_k, ``per`` components a step: every uniform budget S(q) lands on a
    boundary to rounding, so each component is exactly c_0(k) or exactly c_Q(k)."""
    rng = np.random.default_rng(seed)
    order_name = "low-first" if low_first else "high-first"
    order = hfs_order(n, low_first=low_first)
    frames = max(1, (n - 1) // per)
    used = order[: frames * per]
    c0 = descriptors(random_z(seed, n))
    cq = c0.copy()
    # |c_Q(k) − c_0(k)| the same for every used k, in random directions: equal D_k only
    # to rounding, as on real shapes
    cq[used] += rng.uniform(0.1, 3.0) * np.exp(2j * np.pi * rng.uniform(size=used.size))
    seq = interpolate_descriptors(c0, cq, frames, "hfs", order=order_name, alpha=alpha)
    for q in range(frames + 1):
        done = used[: q * per]
        rest = used[q * per:]
        assert np.array_equal(seq[q][done], cq[done])
        assert np.array_equal(seq[q][rest], c0[rest])
        ref = hfs_frame(c0, cq, q / frames * distance(c0, cq), order=order_name, alpha=alpha)
        assert np.array_equal(ref[used], seq[q][used])
    # the vertex path plans on the descriptors of the vertices (one FFT round trip away)
    z0, zq = synthesize(c0), synthesize(cq)
    out = interpolate(z0, zq, frames, "hfs", order=order_name, alpha=alpha, synthesis=synthesis)
    spec = interpolate_descriptors(descriptors(z0), descriptors(zq), frames, "hfs",
                                   order=order_name, alpha=alpha)
    scale = np.abs(z0).max() + np.abs(zq).max()
    np.testing.assert_allclose(out, synthesize(spec), rtol=0, atol=1e-12 * scale * n)


def test_snap_only_within_rounding():
    """A budget one part in 1e9 short of a boundary is still a partial component."""
    c0 = np.array([0, 1, 0, 0, 0], dtype=complex)
    cq = np.array([0, 2, 0.5, 1.0, 0], dtype=complex)
    d = distance(c0, cq)
    ref = hfs_frame(c0, cq, 1.0 * (1 - 1e-9 / d))
    assert ref[3] != cq[3] and abs(ref[3] - cq[3]) < 1e-4
    ref = hfs_frame(c0, cq, 1.0 * (1 - 1e-16))
    assert ref[3] == cq[3] and ref[2] == c0[2]
