"""Staggered contours (docs/math.md §14, §21): a contour pair's time window, auto choosing
windows where contours would run into each other, and the whole shape's clock and area
chosen on top (every contour together)."""

from __future__ import annotations

import numpy as np
import pytest

from fdstudio.core import Shape, interpolate, preset, progress
from fdstudio.core.area_ramp import ramp_areas
from fdstudio.core.auto_pairs import WINDOWS, _staggered
from fdstudio.core.auto_score import crossing_rows, fine_settings, meeting_pairs
from fdstudio.core.compound import choose_matched, interpolate_matched, match_shapes
from fdstudio.core.matched import settings_frames
from fdstudio.core.pacing import pace

DISC = preset("circle@48")
Q = 10


def runs_over() -> Shape:
    """A big disc that slides and grows over the place of a small disc, which has no
    partner: on the linear path the disc runs over it before it has shrunk away."""
    a = Shape([DISC, 0.3 * DISC + 2.0], [False, False])
    b = Shape([1.2 * DISC + 2.2], [False])
    return match_shapes(a, b)


def path_crossings(m, settings, q: int = Q) -> int:
    o = np.asarray(m.offsets)
    fine = settings_frames(m, 8 * q, [fine_settings(s, q) for s in settings])
    return int(crossing_rows(fine, o, meeting_pairs(fine[[0, -1]], o))[1:-1].sum())


@pytest.mark.parametrize("mode", ["linear", "hfs", "polar"])
def test_a_window_holds_then_moves_then_holds(mode):
    z0, zq = preset("star:5@32"), 1.5 * preset("heart@32") + 0.4
    out = interpolate(z0, zq, 10, mode, window=(0.2, 0.6))
    whole = interpolate(z0, zq, 2, mode)  # its frame 1 is the move's middle
    np.testing.assert_array_equal(out[0], z0)
    np.testing.assert_array_equal(out[-1], zq)
    for q in (1, 2):
        np.testing.assert_allclose(out[q], z0, atol=1e-12)
    for q in (6, 7, 8, 9):
        np.testing.assert_allclose(out[q], zq, atol=1e-12)
    np.testing.assert_allclose(out[4], whole[1], atol=1e-12)


def test_a_window_runs_on_the_law_and_keeps_its_path():
    z0, zq = preset("star:5@32"), preset("heart@32") + 1.0
    eased = interpolate(z0, zq, 12, "linear", law="ease", window=(0.25, 0.75))
    s = progress(12, "ease")
    w = np.clip((s - 0.25) / 0.5, 0.0, 1.0)
    np.testing.assert_allclose(eased, z0[None] + w[:, None] * (zq - z0)[None], atol=1e-14)
    # the whole window is (0, 1): the plain frames, bit for bit
    np.testing.assert_array_equal(interpolate(z0, zq, 12, "hfs", window=(0, 1)),
                                  interpolate(z0, zq, 12, "hfs"))


@pytest.mark.parametrize("bad", [(0.5, 0.5), (0.6, 0.2), (-0.1, 0.5), (0.2, 1.5), (0, 1, 2),
                                 "ab", (True, 1), None.__class__, (float("nan"), 1)])
def test_window_refusals(bad):
    z0, zq = preset("circle@16"), preset("polygon:4@16")
    with pytest.raises(ValueError, match="window must be two numbers"):
        interpolate(z0, zq, 4, "linear", window=bad)


def test_window_refuses_modes_and_translations_it_cannot_time():
    z0, zq = preset("circle@16"), preset("polygon:4@16")
    with pytest.raises(ValueError, match="applies to modes 'linear', 'hfs' and 'polar'"):
        interpolate(z0, zq, 10, "cast", window=(0, 0.5))
    with pytest.raises(ValueError, match="chooses window itself"):
        interpolate(z0, zq, 10, "auto", window=(0, 0.5))
    with pytest.raises(ValueError, match="takes translation 'law'"):
        interpolate(z0, zq, 10, "linear", window=(0, 0.5), translation="uniform")


def test_staggered_alternatives_by_kind():
    cast = {"mode": "cast", "nu": 4, "phases": [8, 3, 9], "law": "ease"}
    got = dict(_staggered(cast, "pair", 20))
    assert got["going first"]["phases"] == [2, 4, 14]
    assert got["going second"]["phases"] == [14, 4, 2]
    # a mode without a window moves in it as linear, with its law
    assert got["moving in 0–0.6"] == {"mode": "linear", "law": "ease", "window": [0.0, 0.6]}
    assert len(got) == 2 + len(WINDOWS["pair"])
    shrink = dict(_staggered({"mode": "hfs", "order": "low-first"}, "shrink", 20))
    assert shrink == {"moving in 0–0.5": {"mode": "hfs", "order": "low-first",
                                          "window": [0.0, 0.5]},
                      "moving in 0–0.25": {"mode": "hfs", "order": "low-first",
                                           "window": [0.0, 0.25]}}
    # c(0) not on the law: no window; a short segment: no casting order
    assert _staggered({"mode": "linear", "translation": "uniform"}, "grow", 20) == []
    assert _staggered(cast, "pair", 9)[0][0].startswith("moving in")


def test_auto_staggers_contours_that_would_run_into_each_other():
    m = runs_over()
    lin = interpolate_matched(m, 8 * Q, "linear").frames
    o = np.asarray(m.offsets)
    assert crossing_rows(lin, o, meeting_pairs(lin[[0, -1]], o))[1:-1].sum() > 0
    cf, settings, _ = choose_matched(m, Q)
    assert m.pairs[1][1] is None  # the small disc shrinks to its place
    assert settings[1]["window"][0] == 0.0 and settings[1]["window"][1] < 1.0
    assert path_crossings(m, settings) == 0
    np.testing.assert_array_equal(cf.frames[0], m.start)
    np.testing.assert_array_equal(cf.frames[-1], m.end)


def test_the_whole_shape_clock_and_area_reproduce_exactly():
    m = runs_over()
    cf, settings, _ = choose_matched(m, Q)
    assert {s.get("pacing") for s in settings} == {"visual"}
    np.testing.assert_array_equal(settings_frames(m, Q, settings), cf.frames)
    # what settings_frames does: every pair on the paper's clock, the whole shape paced by
    # its filled area (every contour together), then scaled onto the area ramp
    per = [{k: v for k, v in s.items() if k not in ("pacing", "area")} for s in settings]
    paper = settings_frames(m, Q, per)
    o = np.asarray(m.offsets)
    paced = pace(m.z0, m.zq, o, m.holes, Q, per, paper, law=per[0]).frames
    if settings[0].get("area") == "ramp":
        paced = ramp_areas(paced, progress(Q), o, m.holes)
    np.testing.assert_array_equal(paced, cf.frames)
    # interpolate_matched's auto is that choice; a visual clock asked on top re-times
    # the same path (nothing applied twice)
    np.testing.assert_array_equal(interpolate_matched(m, Q, "auto").frames, cf.frames)
    np.testing.assert_allclose(interpolate_matched(m, Q, "auto", pacing="visual").frames,
                               cf.frames, atol=1e-12)


def test_settings_frames_refuses_pairs_on_two_clocks():
    m = runs_over()
    with pytest.raises(ValueError, match="one clock and one area"):
        settings_frames(m, Q, [{"mode": "linear", "pacing": "visual"}, {"mode": "linear"}])
