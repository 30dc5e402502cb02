"""``auto``: a fixed candidate space, ranked by the sequence score; reproducible settings."""

from __future__ import annotations

import json

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from fdstudio.core import (
    Alignment,
    MorphSettings,
    align,
    align_candidates,
    apply_alignment,
    descriptors,
    frequencies,
    interpolate,
    interpolate_descriptors,
    match_pair,
    preset,
    progress,
    synthesize,
)
from fdstudio.core.auto import candidate_settings, choose
from fdstudio.core.quality import sequence_score

SEEDS = st.integers(0, 2**32 - 1)
#: v0.2's auto (crossing frames, then area; no varying cut-off): what these tests assert
#: (the path score of docs/math.md §21 is tests/core/test_auto_path.py's)
V02 = {"scoring": "frames", "vary_nu": False}


def blob(seed: int, n: int, wobble: float = 0.35) -> np.ndarray:
    """A random star-shaped outline with a decaying spectrum (like drawn shapes)."""
    rng = np.random.default_rng(seed)
    c = np.zeros(n, dtype=complex)
    c[1] = 1.0
    ks = np.arange(2, min(9, n // 2))
    for k in ks:
        amp = wobble * rng.random() / k
        c[k] += amp * np.exp(2j * np.pi * rng.random())
        c[-k] += amp * np.exp(2j * np.pi * rng.random()) * rng.random()
    c[0] = rng.normal() + 1j * rng.normal()
    return synthesize(c)


def call(z0, zq, q, s):
    kw = dict(s)
    return interpolate(z0, zq, q, kw.pop("mode"), **kw)


@pytest.mark.slow  # over 5 s on the 2-core machine (make test-fast skips it)
@settings(max_examples=25, deadline=None)
@given(seed=SEEDS, n=st.integers(8, 96), frames=st.integers(1, 24),
       law=st.sampled_from([{}, {"law": "linear", "ratio": 3.0}, {"law": "ease"},
                            {"law": "curve", "points": [[0.3, 0.1], [0.7, 0.8]]}]))
def test_auto_properties(seed, n, frames, law):
    z0, zq = match_pair(blob(seed, n), preset("star:5@64") * 1.3, n=n)
    out, chosen, table = choose(z0, zq, frames, **V02, **law)
    assert out.shape == (frames + 1, n)
    # never worse than the best of its own candidates: the chosen one is the first row
    keys = [c.key() for c in table]
    assert keys == sorted(keys)
    assert table[0].settings == chosen
    s = progress(frames, law.get("law", "uniform"), law.get("ratio", 3.0), law.get("points"))
    sc = sequence_score(out, s=s)
    assert (sc.crossing_frames, sc.area_deviation, sc.smoothness) == (
        table[0].crossing_frames, table[0].area_deviation, table[0].smoothness)
    # every candidate's score is the score of its own frames
    for cand in table[:: max(1, len(table) // 6)]:
        sc = sequence_score(call(z0, zq, frames, cand.settings), s=s)
        assert (sc.crossing_frames, sc.crossings, sc.area_deviation, sc.smoothness) == (
            cand.crossing_frames, cand.crossings, cand.area_deviation, cand.smoothness)
    # exact ends: frame 0 is z0, frame Q is zq re-indexed as the settings say
    assert np.array_equal(out[0], z0)
    al = Alignment(chosen.get("shift", 0), chosen.get("reverse", False), 0.0)
    assert np.array_equal(out[-1], apply_alignment(zq, al))
    # the settings reproduce the frames exactly, also through JSON and mode="auto"
    assert np.array_equal(call(z0, zq, frames, chosen), out)
    assert np.array_equal(call(z0, zq, frames, json.loads(json.dumps(chosen))), out)
    assert np.array_equal(interpolate(z0, zq, frames, "auto", **V02, **law), out)
    # deterministic
    again, chosen2, table2 = choose(z0, zq, frames, **V02, **law)
    assert np.array_equal(again, out) and chosen2 == chosen
    assert [c.label for c in table2] == [c.label for c in table]


def test_candidate_space():
    z0, zq = match_pair(preset("star:5@256"), preset("heart@256"))
    # the path score's space is v0.2's and soft casting's (docs/math.md §8, §21)
    soft = [s for _, s in candidate_settings(z0, zq, 20) if s.get("cutoff") == "soft"]
    assert {s["nu"] for s in soft} == {1, 2, 3}
    cands = candidate_settings(z0, zq, 20, scoring="frames")  # v0.2's
    assert not any(s.get("cutoff") for _, s in cands)
    labels = [lab for lab, _ in cands]
    modes = {(s["mode"], s.get("order"), s.get("nu")) for _, s in cands}
    assert {("linear", None, None), ("hfs", "high-first", None), ("hfs", "low-first", None),
            ("polar", None, None)} <= modes
    assert {nu for m, _, nu in modes if m == "cast"} == {2, 4, 6, 10}
    phases = {tuple(s["phases"]) for _, s in cands if s["mode"] == "cast"}
    assert phases == {(8, 3, 9), (5, 10, 5)}
    # the shape as given first, then other start shifts, then reversed ones
    assert labels[0] == "linear" and "shift" not in cands[0][1]
    shifts = {(s.get("shift", 0), s.get("reverse", False)) for _, s in cands}
    assert (0, False) in shifts
    assert 1 <= sum(1 for _, r in shifts if r) <= 2
    assert 1 <= sum(1 for _, r in shifts if not r) <= 3
    # a pair whose correlation has five peaks: the best three forward, two reversed
    a, b = match_pair(preset("fig1d"), preset("fig1d"))
    shifts = {(s.get("shift", 0), s.get("reverse", False)) for _, s in candidate_settings(a, b, 9)}
    assert sum(1 for _, r in shifts if r) == 2 and sum(1 for _, r in shifts if not r) == 3
    assert len(labels) == len(set(labels))
    # Q < 3: no casting; a small N: no ν at or above N/2
    assert all(s["mode"] != "cast" for _, s in candidate_settings(z0, zq, 2))
    small = candidate_settings(z0[::32], zq[::32], 10)
    assert {s["nu"] for _, s in small if s["mode"] == "cast" and "cutoff" not in s} == {2}


def test_auto_beats_a_crossing_fixed_setting():
    """A pair where HFS folds over itself: auto's pick has no crossing frame."""
    z0, zq = match_pair(preset("star:5@256"), preset("heart@256"))
    hfs = sequence_score(interpolate(z0, zq, 20, "hfs"))
    assert hfs.crossing_frames > 0
    out, chosen, table = choose(z0, zq, 20, **V02)
    assert sequence_score(out).crossing_frames == 0
    assert table[0].crossing_frames == 0 and table[-1].crossing_frames > 0


@pytest.mark.parametrize("bad", [{"order": "low-first"}, {"nu": 4}, {"mode": "hfs"},
                                 {"shift": 2}, {"synthesis": "incremental"}])
def test_auto_refuses_what_it_chooses(bad):
    z = preset("circle@32")
    with pytest.raises((ValueError, TypeError), match="auto|mode"):
        if "mode" in bad:
            choose(z, 2 * z, 5, **bad)
        else:
            interpolate(z, 2 * z, 5, "auto", **bad)


def test_auto_refuses_bad_input():
    z = preset("circle@32")
    with pytest.raises(ValueError, match="at least 3 vertices"):
        choose(z[:2], z[:2], 5)
    with pytest.raises(ValueError, match="same number"):
        choose(z, z[:16], 5)
    with pytest.raises(ValueError, match="ratio"):
        choose(z, 2 * z, 5, law="linear", ratio=float("nan"))
    with pytest.raises(ValueError, match="at least 1"):
        choose(z, 2 * z, 0)


def test_auto_through_settings_and_descriptors():
    z0, zq = match_pair(preset("star:5@64"), preset("heart@64"))
    ms = MorphSettings(mode="auto", frames=12)
    out = interpolate(z0, zq, 12, "auto", **ms.interpolation_options())
    assert np.array_equal(out, choose(z0, zq, 12, **ms.interpolation_options())[0])
    c0, cq = descriptors(z0), descriptors(zq)
    spec = interpolate_descriptors(c0, cq, 12, "auto")
    assert np.array_equal(spec[0], c0)
    # auto scores polygons: it chooses on the synthesised shapes, then runs its choice
    chosen = choose(synthesize(c0), synthesize(cq), 12)[1]
    assert np.array_equal(spec, interpolate_descriptors(c0, cq, 12, **chosen))
    if "shift" not in chosen:
        assert np.array_equal(spec[-1], cq)


# ------------------------------------------------------------- the options auto uses


@settings(max_examples=50, deadline=None)
@given(seed=SEEDS, n=st.integers(3, 64), shift=st.integers(-200, 200), rev=st.booleans(),
       mode=st.sampled_from(["linear", "hfs", "cast", "polar"]))
def test_shift_and_reverse_reindex_the_end_shape(seed, n, shift, rev, mode):
    rng = np.random.default_rng(seed)
    z0 = rng.normal(size=n) + 1j * rng.normal(size=n)
    zq = rng.normal(size=n) + 1j * rng.normal(size=n)
    if mode == "cast" and n < 3:
        return
    want_end = apply_alignment(zq, Alignment(shift, rev, 0.0))
    got = interpolate(z0, zq, 6, mode, shift=shift, reverse=rev)
    assert np.array_equal(got, interpolate(z0, want_end, 6, mode))
    assert np.array_equal(got[-1], want_end)
    spec = interpolate_descriptors(descriptors(z0), descriptors(zq), 6, mode,
                                   shift=shift, reverse=rev)
    np.testing.assert_allclose(synthesize(spec), got, atol=1e-9 * (1 + np.abs(zq).max()) * n)


@pytest.mark.parametrize(("name", "value"), [("shift", 1.5), ("shift", True), ("shift", "2"),
                                             ("reverse", 1), ("reverse", "yes")])
def test_bad_shift_or_reverse_is_refused(name, value):
    z = preset("circle@16")
    with pytest.raises(ValueError, match=name):
        interpolate(z, 2 * z, 4, "linear", **{name: value})


@settings(max_examples=60, deadline=None)
@given(seed=SEEDS, n=st.integers(3, 128), count=st.integers(1, 5), rev=st.booleans())
def test_align_candidates_are_the_cheapest_correlation_peaks(seed, n, count, rev):
    rng = np.random.default_rng(seed)
    a = rng.normal(size=n) + 1j * rng.normal(size=n)
    b = rng.normal(size=n) + 1j * rng.normal(size=n)
    cands = align_candidates(a, b, count, reversed_=rev)
    assert 1 <= len(cands) <= count
    ac = a - a.mean()
    bb = apply_alignment(b, Alignment(0, rev, 0.0))
    bc = bb - bb.mean()
    cost = np.array([np.sum(np.abs(ac - np.roll(bc, -s)) ** 2) for s in range(n)])
    for c in cands:
        assert c.reversed == rev
        assert c.cost == pytest.approx(cost[c.shift], rel=1e-9, abs=1e-9)
        if n > 2:  # a local minimum of the cost, cyclically
            assert cost[c.shift] <= cost[(c.shift - 1) % n] + 1e-9
            assert cost[c.shift] <= cost[(c.shift + 1) % n] + 1e-9
    assert [c.cost for c in cands] == sorted(c.cost for c in cands)
    if not rev:
        assert cands[0].shift == align(a, b).shift


# ------------------------------------------------------ past the fixed settings: frame_nu


def hard_blob(seed: int, n: int = 128) -> np.ndarray:
    """Wobbly outlines some of whose pairs cross in every fixed setting (seeds 7 and 18)."""
    rng = np.random.default_rng(seed)
    c = np.zeros(n, dtype=complex)
    c[1] = 1.0
    for k in range(2, 7):
        for kk in (k, -k):
            c[kk] = rng.uniform(0, 0.5) / k * np.exp(2j * np.pi * rng.random())
    return synthesize(c)


@settings(max_examples=40, deadline=None)
@given(seed=SEEDS, n=st.integers(3, 64), frames=st.integers(2, 12),
       mode=st.sampled_from(["linear", "hfs", "cast", "polar"]), data=st.data())
def test_frame_nu_smooths_exactly_the_frames_it_names(seed, n, frames, mode, data):
    if mode == "cast" and frames < 3:
        mode = "linear"
    rng = np.random.default_rng(seed)
    z0 = rng.normal(size=n) + 1j * rng.normal(size=n)
    zq = rng.normal(size=n) + 1j * rng.normal(size=n)
    inner = data.draw(st.lists(st.one_of(st.none(), st.floats(0.3, 50.0)),
                               min_size=frames - 1, max_size=frames - 1))
    nus = [None, *inner, None]
    plain = interpolate(z0, zq, frames, mode)
    got = interpolate(z0, zq, frames, mode, frame_nu=nus)
    k = frequencies(n)
    for q, nu in enumerate(nus):
        if nu is None:
            assert np.array_equal(got[q], plain[q])
            continue
        w = np.exp(-np.maximum(k.astype(float) ** 2 - 1, 0) / (2 * nu * nu))
        want = synthesize(descriptors(plain[q]) * w)
        np.testing.assert_allclose(got[q], want, atol=1e-10 * (1 + np.abs(plain).max()))
        # c(0) and c(±1) are kept: same centroid and base ellipse
        np.testing.assert_allclose(descriptors(got[q])[[0, 1, -1]],
                                   descriptors(plain[q])[[0, 1, -1]], atol=1e-10 * n)
    spec = interpolate_descriptors(descriptors(z0), descriptors(zq), frames, mode, frame_nu=nus)
    np.testing.assert_allclose(synthesize(spec), got, atol=1e-9 * (1 + np.abs(plain).max()) * n)
    # null survives JSON
    assert np.array_equal(interpolate(z0, zq, frames, mode,
                                      frame_nu=json.loads(json.dumps(nus))), got)


@pytest.mark.parametrize(("value", "match"), [
    ([None, 3.0, 2.0], "Q \\+ 1"),
    ([2.0, None, None, None], "end frames"),
    ([None, None, None, 1.0], "end frames"),
    ([None, 0.0, None, None], "frame_nu\\[1\\]"),
    ([None, float("nan"), None, None], "frame_nu\\[1\\]"),
    ([None, "4", None, None], "frame_nu\\[1\\]"),
    ([None, True, None, None], "frame_nu\\[1\\]"),
    (5, "list"),
])
def test_bad_frame_nu_is_refused(value, match):
    z = preset("circle@16")
    with pytest.raises(ValueError, match=match):
        interpolate(z, 2 * z, 3, "linear", frame_nu=value)


def test_vary_nu_uncrosses_where_no_fixed_setting_does():
    a, b = match_pair(hard_blob(7), hard_blob(18))
    out, chosen, table = choose(a, b, 12, **V02)
    assert table[0].crossing_frames > 0  # the oracle over the fixed candidates crosses
    out2, chosen2, table2 = choose(a, b, 12, scoring="frames", vary_nu=True)
    assert table2[0].crossing_frames == 0 and "frame_nu" in chosen2
    assert sequence_score(out2).crossing_frames == 0
    # end frames exact, every frame that is not smoothed is the fixed candidate's own
    base = dict(chosen2)
    nus = base.pop("frame_nu")
    assert nus[0] is None and nus[-1] is None
    plain = call(a, b, 12, base)
    for q, nu in enumerate(nus):
        if nu is None:
            assert np.array_equal(out2[q], plain[q])
    assert np.array_equal(out2[0], a) and np.array_equal(out2[-1], plain[-1])
    # reproducible, through JSON and mode="auto"
    assert np.array_equal(call(a, b, 12, json.loads(json.dumps(chosen2))), out2)
    assert np.array_equal(interpolate(a, b, 12, "auto", scoring="frames", vary_nu=True), out2)
    # and never worse than the fixed candidates
    assert table2[0].key() <= min(c.key() for c in table)


def test_vary_nu_changes_nothing_when_a_fixed_setting_is_clean():
    z0, zq = match_pair(preset("star:5@128"), preset("heart@128"))
    out, chosen, table = choose(z0, zq, 12, **V02)
    assert table[0].crossing_frames == 0
    out2, chosen2, table2 = choose(z0, zq, 12, scoring="frames", vary_nu=True)
    assert np.array_equal(out, out2) and chosen == chosen2 and len(table) == len(table2)


def test_vary_nu_is_auto_only():
    z = preset("circle@16")
    with pytest.raises(ValueError, match="vary_nu only applies to mode 'auto'"):
        interpolate(z, 2 * z, 4, "hfs", vary_nu=True)
    with pytest.raises(ValueError, match="vary_nu must be true or false"):
        choose(z, 2 * z, 4, vary_nu="yes")


@given(SEEDS, st.integers(16, 64), st.integers(3, 12))
@settings(max_examples=15, deadline=None)
def test_reindex_false_keeps_the_end_shape_as_given(seed, n, q):
    a, b = blob(seed, n), blob(seed + 1, n)
    every = candidate_settings(a, b, q, scoring="frames")
    given_only = candidate_settings(a, b, q, reindex=False, scoring="frames")
    # the candidates without a shift or reversal, in the same order
    assert given_only == [c for c in every if "shift" not in c[1] and "reverse" not in c[1]]
    out, chosen, table = choose(a, b, q, reindex=False, **V02)
    assert len(table) == len(given_only)
    np.testing.assert_array_equal(out[-1], b)
    np.testing.assert_array_equal(out[0], a)
    np.testing.assert_array_equal(interpolate(a, b, q, "auto", reindex=False, **V02), out)
    np.testing.assert_array_equal(interpolate(a, b, q, **chosen), out)
    # the path score (the default) keeps the end shape as given too
    out, chosen, table = choose(a, b, q, reindex=False)
    assert all("shift" not in c.settings and "reverse" not in c.settings for c in table)
    np.testing.assert_array_equal(out[-1], b)
    np.testing.assert_array_equal(out[0], a)
    np.testing.assert_array_equal(interpolate(a, b, q, **chosen), out)


def test_reindex_is_auto_only_and_a_flag():
    z = preset("circle@32")
    with pytest.raises(ValueError, match="reindex only applies to mode 'auto'"):
        interpolate(z, 2 * z, 4, "hfs", reindex=True)
    with pytest.raises(ValueError, match="reindex must be true or false"):
        choose(z, 2 * z, 4, reindex="no")
