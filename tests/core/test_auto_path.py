"""``auto``'s path score (docs/math.md §21): crossings along the whole fine path, then
W_EVEN·max(E − 1, 0) + W_SNAP·max(E − 2, 0) + W_AREA·D, then smoothness; both clocks;
reproducible settings."""

from __future__ import annotations

import json

import numpy as np
import pytest
import shapely

from fdstudio.core import MorphSettings, interpolate, match_pair, preset, progress, synthesize
from fdstudio.core.auto import SCORINGS, candidate_settings, choose
from fdstudio.core.auto_score import W_AREA, W_EVEN, W_SNAP, fine_settings
from fdstudio.core.pacing import FINE, largest_step_share, regions
from fdstudio.core.quality import crossing_counts, sequence_score
from fdstudio.core.settings import SettingsError


def blob(seed: int, n: int) -> np.ndarray:
    """A random star-shaped outline with a decaying spectrum."""
    rng = np.random.default_rng(seed)
    c = np.zeros(n, dtype=complex)
    c[1] = 1.0
    for k in range(2, min(9, n // 2)):
        c[k] += 0.35 * rng.random() / k * np.exp(2j * np.pi * rng.random())
        c[-k] += 0.35 * rng.random() / k * np.exp(2j * np.pi * rng.random())
    return synthesize(c)


def hard_blob(seed: int, n: int = 128) -> np.ndarray:
    """Wobbly outlines some of whose pairs cross in every fixed setting (seeds 7, 18)."""
    rng = np.random.default_rng(seed)
    c = np.zeros(n, dtype=complex)
    c[1] = 1.0
    for k in range(2, 7):
        for kk in (k, -k):
            c[kk] = rng.uniform(0, 0.5) / k * np.exp(2j * np.pi * rng.random())
    return synthesize(c)


def call(z0, zq, q, s):
    kw = dict(s)
    return interpolate(z0, zq, q, kw.pop("mode"), **kw)


def fine_path(z0, zq, q, s):
    """The path of settings ``s`` at FINE·Q steps, built here from the rule of
    docs/math.md §21 (casting's phases × FINE; 1/ν² interpolated between frames)."""
    kw = {k: v for k, v in s.items() if k not in ("pacing", "phases", "frame_nu")}
    if "phases" in s:
        kw["phases"] = [FINE * p for p in s["phases"]]
    if s.get("frame_nu") is not None:
        beta = [0.0 if v is None else v ** -2.0 for v in s["frame_nu"]]
        fine = np.interp(np.arange(FINE * q + 1) / FINE, np.arange(q + 1), beta)
        kw["frame_nu"] = [None if b == 0 else b ** -0.5 for b in fine]
        kw["frame_nu"][0] = kw["frame_nu"][-1] = None
    return call(z0, zq, FINE * q, kw)


def full_score(z0, zq, q, s, frames):
    """(path crossings, E, D) measured from scratch."""
    fine = fine_path(z0, zq, q, s)
    path = int(np.count_nonzero(crossing_counts(fine)[1:-1]))
    if s.get("pacing") == "visual":
        path += int(np.count_nonzero(crossing_counts(frames)[1:-1]))
    area = shapely.area(regions(frames))
    t = progress(q, s.get("law", "uniform"))
    ramp = (1 - t) * area[0] + t * area[-1]
    d = float(np.abs(area - ramp)[1:-1].max() / max(area[0], area[-1]))
    e = q * largest_step_share(frames)
    return path, e, d


PAIRS = [("star:5@128", "heart@128"), ("fig1a@128", "fig1b@128")]


@pytest.mark.parametrize("pair", PAIRS)
def test_the_choice_is_the_best_score_and_reproduces_exactly(pair):
    z0, zq = match_pair(preset(pair[0]), preset(pair[1]))
    q = 12
    out, chosen, table = choose(z0, zq, q)
    assert table[0].settings == chosen and table[0].scoring == "path"
    keys = [c.key() for c in table]
    assert keys == sorted(keys)
    # the settings (the clock included) give the very frames, also through JSON / "auto"
    assert np.array_equal(call(z0, zq, q, chosen), out)
    assert np.array_equal(call(z0, zq, q, json.loads(json.dumps(chosen))), out)
    assert np.array_equal(interpolate(z0, zq, q, "auto"), out)
    assert np.array_equal(out[0], z0)
    # the table's score is the score of those frames, measured from scratch
    path, e, d = full_score(z0, zq, q, chosen, out)
    top = table[0]
    assert top.path_crossings == path
    assert top.evenness == pytest.approx(e, rel=1e-9)
    assert top.filled_deviation == pytest.approx(d, rel=1e-6, abs=1e-12)
    assert top.penalty == pytest.approx(W_EVEN * max(e - 1, 0) + W_SNAP * max(e - 2, 0)
                                        + W_AREA * d, rel=1e-6)
    # no candidate on the paper's clock scores better, the ones it skipped included
    for label, s in candidate_settings(z0, zq, q):
        frames = call(z0, zq, q, s)
        p, e2, d2 = full_score(z0, zq, q, s, frames)
        pen = W_EVEN * max(e2 - 1, 0) + W_SNAP * max(e2 - 2, 0) + W_AREA * d2
        assert (p, pen) >= (top.path_crossings, top.penalty * (1 - 1e-7)), label


def test_path_crossings_see_folds_between_frames():
    """A pair whose best candidate at the frames folds between two of them: the path
    score counts those points, and the frame score does not."""
    found = False
    for seed in range(8):
        a, b = match_pair(hard_blob(seed, 96), hard_blob(seed + 40, 96))
        _, _, table = choose(a, b, 10, vary_nu=False)
        for c in table:
            if c.path_crossings is None:
                continue
            fine = fine_path(a, b, 10, c.settings)
            assert c.path_crossings >= (c.crossing_frames if "pacing" not in c.settings else 0)
            if c.crossing_frames == 0 and c.path_crossings > 0:
                direct = np.count_nonzero(crossing_counts(fine)[1:-1])
                if c.penalty is not None:  # scored in full: its exact count
                    assert direct == c.path_crossings
                    found = True
                else:  # stopped once past the best: a lower bound, already beaten
                    assert direct >= c.path_crossings > table[0].path_crossings
    assert found


def test_even_pacing_is_chosen_where_a_path_holds_then_snaps():
    """Casting keeps the start nearly still, then snaps: the same path on the visual
    clock is far more even, so auto takes it — and says so in its settings."""
    z0, zq = match_pair(preset("star:7:0.3@128"), preset("circle@128") * 0.6)
    out, chosen, table = choose(z0, zq, 20, vary_nu=False)
    clocks = {c.settings.get("pacing", "descriptor") for c in table if c.penalty is not None}
    assert clocks == {"descriptor", "visual"}
    # (rows on the area ramp too are rescaled after pacing, docs/math.md §22: left out)
    paced = [c for c in table if c.settings.get("pacing") == "visual" and c.penalty is not None
             and "area" not in c.settings]
    assert paced
    for c in paced:  # the visual row of a candidate is more even than its own frames
        plain = {k: v for k, v in c.settings.items() if k != "pacing"}
        own = next(r for r in table if r.settings == plain)
        if own.evenness is not None:
            assert c.evenness <= own.evenness + 1e-9
    assert np.array_equal(call(z0, zq, 20, chosen), out)


def test_vary_nu_on_by_default_and_fitted_to_the_path():
    a, b = match_pair(hard_blob(7), hard_blob(18))
    out, chosen, table = choose(a, b, 12)
    fixed = choose(a, b, 12, vary_nu=False)[2]
    assert table[0].key() <= fixed[0].key()
    if "frame_nu" in chosen:
        nus = chosen["frame_nu"]
        assert nus[0] is None and nus[-1] is None
        assert table[0].path_crossings < fixed[0].path_crossings
        assert table[0].path_crossings == np.count_nonzero(
            crossing_counts(fine_path(a, b, 12, chosen))[1:-1])
    assert np.array_equal(call(a, b, 12, chosen), out)
    assert np.array_equal(interpolate(a, b, 12, "auto"), out)


def test_frames_scoring_is_v02_and_refusals():
    z0, zq = match_pair(preset("star:5@64"), preset("heart@64"))
    out, chosen, table = choose(z0, zq, 12, scoring="frames", vary_nu=False)
    assert all(c.scoring == "frames" and c.path_crossings is None for c in table)
    assert "pacing" not in chosen
    s = progress(12, "uniform")
    sc = sequence_score(out, s=s)
    assert (sc.crossing_frames, sc.area_deviation) == (table[0].crossing_frames,
                                                       table[0].area_deviation)
    assert SCORINGS == ("path", "frames")
    with pytest.raises(ValueError, match="unknown scoring 'best'"):
        choose(z0, zq, 12, scoring="best")
    with pytest.raises(ValueError, match="scoring only applies to mode 'auto'"):
        interpolate(z0, zq, 12, "hfs", scoring="path")


def test_settings_scoring_and_vary_nu_defaults():
    # a file written before the path score keeps v0.2's ranking and its vary_nu
    old = MorphSettings.from_dict({"mode": "auto", "frames": 12})
    assert old.scoring == "frames" and old.vary_nu is False
    assert MorphSettings.from_dict(old.to_dict()) == old
    z0, zq = match_pair(preset("star:5@64"), preset("heart@64"))
    got = interpolate(z0, zq, 12, "auto", **old.interpolation_options())
    assert np.array_equal(got, choose(z0, zq, 12, law="linear", ratio=3.0,
                                      scoring="frames", vary_nu=False)[0])
    # new settings: the path score; into auto from another mode: vary_nu on
    new = MorphSettings().replace(mode="auto")
    assert new.scoring == "path" and new.vary_nu is True
    assert MorphSettings().replace(mode="auto", vary_nu=False).vary_nu is False
    assert MorphSettings(mode="auto").scoring == "path"
    assert old.replace(frames=10).scoring == "frames"  # staying in auto keeps the file's
    assert new.interpolation_options()["scoring"] == "path"
    with pytest.raises(SettingsError, match="unknown scoring"):
        MorphSettings(mode="auto", scoring="best")


@pytest.mark.parametrize("q", [1, 2, 3])
def test_small_q(q):
    a, b = blob(3, 32), blob(4, 32)
    out, chosen, table = choose(a, b, q)
    assert out.shape == (q + 1, 32)
    assert np.array_equal(call(a, b, q, chosen), out)


def test_fine_settings_hold_the_frames():
    z0, zq = match_pair(preset("star:5@64"), preset("heart@64"))
    for _, s in candidate_settings(z0, zq, 10)[:12]:
        fine = call(z0, zq, FINE * 10, fine_settings(s, 10))
        np.testing.assert_allclose(fine[::FINE], call(z0, zq, 10, s), atol=1e-12)


# ------------------------------------------------------------------ compound shapes


def _two_contours():
    from fdstudio.core import Shape
    from fdstudio.core.compound import match_shapes

    a = Shape([preset("star:5@64"), preset("circle@48") * 0.3 + 2.5], [False, False])
    b = Shape([preset("heart@64"), preset("polygon:4@48") * 0.3 + 2.2], [False, False])
    return match_shapes(a, b)


def test_compound_path_score_is_the_whole_shapes():
    from fdstudio.core.auto import choose_pairs
    from fdstudio.core.compound import choose_matched

    m = _two_contours()
    q = 10
    out, chosen, tables, shape_table = choose_pairs(m.z0, m.zq, m.offsets, q)
    o = np.asarray(m.offsets)
    top = shape_table[0]
    assert top.settings == chosen and top.scoring == "path"
    assert [r.key() for r in shape_table] == sorted(r.key() for r in shape_table)
    fine = np.empty((FINE * q + 1, int(o[-1])), dtype=complex)
    for j, kw in enumerate(chosen):
        assert "pacing" not in kw  # without the layout's holes: the paper's clock only
        np.testing.assert_array_equal(out[:, o[j]:o[j + 1]], interpolate(m.z0[j], m.zq[j], q,
                                                                          **kw))
        fine[:, o[j]:o[j + 1]] = fine_path(m.z0[j], m.zq[j], q, kw)
    # the keys do not touch: every crossing within or between contours counts
    assert not crossing_counts(out[[0, -1]], o).any()
    assert top.path_crossings == np.count_nonzero(crossing_counts(fine, o)[1:-1])
    # with the holes, the same path, then the whole shape's clock and area on top
    # (tests/core/test_stagger.py): the paper-clock settings are the chosen ones
    via = choose_matched(m, q)
    assert [{k: v for k, v in c.items() if k not in ("pacing", "area")} for c in via[1]] \
        == list(chosen)
    assert choose_pairs(m.z0, m.zq, m.offsets, q, holes=m.holes)[1] == via[1]


def test_place_is_applied_before_every_score_and_to_the_result():
    from fdstudio.core.auto import choose_pairs

    m = _two_contours()
    q = 10
    o = np.asarray(m.offsets)
    plain = choose_pairs(m.z0, m.zq, m.offsets, q)
    same = choose_pairs(m.z0, m.zq, m.offsets, q, place=lambda z: z.copy())
    np.testing.assert_array_equal(same[0], plain[0])
    assert same[1] == plain[1]
    calls = []

    def place(z):  # the second contour moved onto the first in the in-betweens
        calls.append(z.shape[0])
        out = z.copy()
        t = np.linspace(0.0, 1.0, z.shape[0])
        bump = np.sin(np.pi * t)[:, None]
        out[:, o[1]:] -= 2.4 * bump
        return out

    out, chosen, _, table = choose_pairs(m.z0, m.zq, m.offsets, q, place=place)
    assert FINE * q + 1 in calls and q + 1 in calls
    frames = np.empty_like(out)
    for j, kw in enumerate(chosen):
        frames[:, o[j]:o[j + 1]] = interpolate(m.z0[j], m.zq[j], q, **kw)
    np.testing.assert_array_equal(out, place(frames))
    # the placed contours run over each other: the score sees it
    assert table[0].path_crossings > 0
