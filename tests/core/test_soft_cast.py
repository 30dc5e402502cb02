"""Soft casting (docs/math.md §8, "Soft casting (beyond the paper)"): casting with a
Gaussian cut-off g_ν whose side phases are the heat flow of the key shapes."""

from __future__ import annotations

import numpy as np
import pytest
import scipy.fft as sfft

from fdstudio import core
from fdstudio.core import pacing, quality, soft_cast
from fdstudio.core.sequences import fixed_descriptors, fixed_frames

ROOT = __import__("pathlib").Path(__file__).resolve().parents[1]
#: A real pair of the quality benchmark (Material Design Icons, Apache-2.0: arrow-left →
#: arrow-right-thick, matched by core.match_pair at N = 256): thin and non-convex, every
#: sharp casting of it folds between the frames.
PAIR = ROOT / "data" / "soft_cast" / "arrow-left-to-arrow-right-thick.npz"


@pytest.fixture(scope="module")
def pair():
    with np.load(PAIR, allow_pickle=False) as z:
        return z["a"], z["b"]


@pytest.fixture(scope="module")
def shapes():
    return core.match_pair(core.star(5, 96, 0.45), core.heart(96))


def _g(n: int, nu: float) -> np.ndarray:
    """g_ν(k) written out from the formula (not the module's code)."""
    k = np.fft.fftfreq(n, 1.0 / n)
    return np.exp(-np.maximum(k * k - 1.0, 0.0) / (2.0 * nu * nu))


def _fine_crossing_frames(a, b, settings, q: int = 20) -> int:
    opts = pacing.fine_options(settings, q)
    mode = opts.pop("mode")
    fine = fixed_frames(a, b, pacing.FINE * q, mode, **opts)
    return int((quality.crossing_counts(fine)[1:-1] > 0).sum())


@pytest.mark.parametrize("nu", [1, 2, 5])
def test_the_keys_are_exact_and_the_casts_are_the_gaussian_replications(shapes, nu):
    a, b = shapes
    n = a.size
    out = fixed_frames(a, b, 12, "cast", cutoff="soft", nu=nu, phases=(3, 6, 3))
    assert out[0].tobytes() == a.tobytes() and out[-1].tobytes() == b.tobytes()
    g = soft_cast.soft_weights(n, nu)
    np.testing.assert_allclose(g, _g(n, nu), rtol=1e-15, atol=0)
    c0, cq = core.descriptors(a), core.descriptors(b)
    # frames Q1 and Q1 + Q2 are g_ν·c synthesised, exactly
    assert out[3].tobytes() == sfft.ifft(g * c0 * n).tobytes()
    assert out[9].tobytes() == sfft.ifft(g * cq * n).tobytes()
    # and so under descriptor output
    spec = fixed_descriptors(c0, cq, 12, "cast", cutoff="soft", nu=nu, phases=(3, 6, 3))
    assert spec[0].tobytes() == c0.tobytes() and spec[-1].tobytes() == cq.tobytes()
    assert spec[3].tobytes() == (g * c0).tobytes()
    assert spec[9].tobytes() == (g * cq).tobytes()
    np.testing.assert_allclose(core.synthesize(spec), out, atol=1e-12)


def test_the_side_phases_are_the_heat_flow_of_the_keys(shapes):
    a, b = shapes
    n, nu = a.size, 2
    c0, cq = core.descriptors(a), core.descriptors(b)
    out = fixed_frames(a, b, 16, "cast", cutoff="soft", nu=nu, phases=(4, 8, 4),
                       law="uniform")
    g = _g(n, nu)
    for q in range(5):  # phase 1: u = q/4
        u = q / 4
        want = np.fft.ifft(g ** u * c0) * n
        np.testing.assert_allclose(out[q], want, atol=1e-12)
    for q in range(12, 17):  # phase 3: u = (q − 12)/4, c = g^(1−u)·c_Q
        u = (q - 12) / 4
        want = np.fft.ifft(g ** (1 - u) * cq) * n
        np.testing.assert_allclose(out[q], want, atol=1e-12)
    # position stays in a side phase: c(0) of every frame of phase 1 is c_0(0)
    spec = core.descriptors(out)
    np.testing.assert_allclose(spec[:5, 0], c0[0], atol=1e-14)
    # the side phase follows its own law: ease-in puts u = (q/4)² on phase 1
    eased = fixed_frames(a, b, 16, "cast", cutoff="soft", nu=nu, phases=(4, 8, 4),
                         phase_laws=("ease-in", "uniform", "uniform"))
    s = core.progress(4, "ease-in")
    np.testing.assert_allclose(eased[2], np.fft.ifft(g ** s[2] * c0) * n, atol=1e-12)


@pytest.mark.parametrize("middle", ["polar", "linear"])
def test_the_middle_phase_morphs_the_two_casts(shapes, middle):
    a, b = shapes
    n = a.size
    c0, cq = core.descriptors(a), core.descriptors(b)
    g = _g(n, 3)
    kw = {} if middle == "polar" else {"phase_modes": ("hfs", "linear", "hfs")}
    out = fixed_frames(a, b, 14, "cast", cutoff="soft", nu=3, phases=(4, 6, 4), **kw)
    mid = fixed_descriptors(g * c0, g * cq, 6, middle)
    np.testing.assert_allclose(out[4:11], core.synthesize(mid), atol=1e-12)
    # the side entries of phase_modes are not read: hfs or linear there, the same frames
    other = fixed_frames(a, b, 14, "cast", cutoff="soft", nu=3, phases=(4, 6, 4),
                         phase_modes=("linear", middle, "polar"))
    assert other.tobytes() == out.tobytes()


def test_sharp_is_todays_casting_bit_for_bit(shapes):
    a, b = shapes
    for kw in ({}, {"nu": 4, "phases": (5, 3, 6)},
               {"nu": 2, "phase_modes": ("polar", "hfs", "linear"), "law": "ease"}):
        plain = fixed_frames(a, b, 14, "cast", **kw)
        sharp = fixed_frames(a, b, 14, "cast", cutoff="sharp", **kw)
        assert sharp.tobytes() == plain.tobytes()
        c0, cq = core.descriptors(a), core.descriptors(b)
        assert fixed_descriptors(c0, cq, 14, "cast", cutoff="sharp", **kw).tobytes() == \
            fixed_descriptors(c0, cq, 14, "cast", **kw).tobytes()
        # today's casting: frame Q1 is the truncation's synthesis
        q1 = kw.get("phases", core.default_phases(14))[0]
        nu = kw.get("nu", 6)
        assert sharp[q1].tobytes() == sfft.ifft(core.lowpass(c0, nu) * a.size).tobytes()
    soft = fixed_frames(a, b, 14, "cast", cutoff="soft")
    assert not np.allclose(soft[1:-1], fixed_frames(a, b, 14, "cast")[1:-1])


def test_soft_casting_uncrosses_a_thin_pair_that_sharp_casting_folds(pair):
    a, b = pair
    assert quality.crossing_counts(np.array([a, b])).tolist() == [0, 0]
    for nu in (1, 2, 4, 6, 10):
        for ph in ((5, 10, 5), (8, 3, 9)):
            sharp = {"mode": "cast", "nu": nu, "phases": list(ph)}
            assert _fine_crossing_frames(a, b, sharp) > 0, (nu, ph)
    soft = {"mode": "cast", "cutoff": "soft", "nu": 1, "phases": [5, 10, 5]}
    assert _fine_crossing_frames(a, b, soft) == 0
    # and at the frames themselves, the keys exact
    out = fixed_frames(a, b, 20, "cast", cutoff="soft", nu=1, phases=(5, 10, 5))
    assert quality.crossing_counts(out).sum() == 0
    assert out[0].tobytes() == a.tobytes() and out[-1].tobytes() == b.tobytes()


def test_the_fine_path_is_the_same_path(shapes):
    a, b = shapes
    settings = {"mode": "cast", "cutoff": "soft", "nu": 2, "phases": [4, 8, 4]}
    opts = pacing.fine_options(settings, 16)
    assert opts["cutoff"] == "soft" and opts["phases"] == (32, 64, 32)
    mode = opts.pop("mode")
    fine = fixed_frames(a, b, 128, mode, **opts)
    coarse = fixed_frames(a, b, 16, "cast", cutoff="soft", nu=2, phases=(4, 8, 4),
                          law="uniform")
    np.testing.assert_allclose(fine[::8], coarse, atol=1e-12)
    # and visual pacing runs on it: the keys exact
    paced = core.interpolate(a, b, 16, "cast", cutoff="soft", nu=2, pacing="visual")
    assert paced[0].tobytes() == a.tobytes() and paced[-1].tobytes() == b.tobytes()


@pytest.mark.parametrize("value", ["round", "", 1, None, "SOFT"])
def test_a_bad_cutoff_is_refused(shapes, value):
    a, b = shapes
    with pytest.raises(ValueError, match=r"unknown cutoff .*; choose one of sharp, soft"):
        fixed_frames(a, b, 9, "cast", cutoff=value)
    with pytest.raises(ValueError, match="unknown cutoff"):
        fixed_descriptors(core.descriptors(a), core.descriptors(b), 9, "cast", cutoff=value)


@pytest.mark.parametrize("mode", ["linear", "hfs", "polar"])
def test_cutoff_is_refused_outside_casting(shapes, mode):
    a, b = shapes
    with pytest.raises(ValueError, match=f"cutoff only applies to mode 'cast', not '{mode}'"):
        core.interpolate(a, b, 9, mode, cutoff="soft")
    with pytest.raises(ValueError, match="cutoff only applies to mode 'cast'"):
        core.interpolate_descriptors(core.descriptors(a), core.descriptors(b), 9, mode,
                                     cutoff="sharp")


def test_auto_takes_no_cutoff(shapes):
    a, b = shapes
    with pytest.raises(ValueError, match="cutoff only applies to mode 'cast', not 'auto'"):
        core.interpolate(a, b, 9, "auto", cutoff="soft")


def test_soft_candidates_are_interpolate_settings_in_a_fixed_order(pair):
    a, b = pair
    got = soft_cast.soft_candidates(a.size, 20)
    assert [label for label, _ in got] == [label for label, *_ in soft_cast.SOFT_CANDIDATES]
    assert [s["nu"] for _, s in got] == [1, 2, 3]
    for _, s in got:
        assert s["cutoff"] == "soft" and s["mode"] == "cast" and s["phases"] == [5, 10, 5]
        kw = dict(s)
        frames = fixed_frames(a, b, 20, kw.pop("mode"), **kw)
        assert frames[0].tobytes() == a.tobytes() and frames[-1].tobytes() == b.tobytes()
    # the first is the measured one that never folded: crossing-free on this pair too
    assert _fine_crossing_frames(a, b, got[0][1]) == 0
    assert soft_cast.soft_candidates(a.size, 2) == []
    assert [s["phases"] for _, s in soft_cast.soft_candidates(a.size, 3)] == [[1, 1, 1]] * 3
    # the table is not changed by a caller's edits
    got[0][1]["phase_modes"][1] = "hfs"
    assert soft_cast.soft_candidates(a.size, 20)[0][1]["phase_modes"][1] == "polar"
