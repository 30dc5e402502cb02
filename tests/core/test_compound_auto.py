"""``auto`` on compound shapes chooses for the whole shape (crossings between contours too).

Each contour pair ranks its own candidates; the assembled per-pair choice, every uniform
candidate (one mode candidate for every pair) and a bounded repair are then scored on the
whole shape, so auto is never worse than any of its candidates applied to every pair.
Measured on real compound shapes: the bundled examples and glyph outlines stored in
``data/auto_glyph_pairs.npz`` (DejaVu Sans, see ``data/make_auto_glyphs.py``).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from fdstudio.core import KeyChain, Shape, interpolate, preset
from fdstudio.core.auto import _mode_candidates, _sig, choose, choose_pairs
from fdstudio.core.compound import choose_matched, interpolate_matched, match_shapes
from fdstudio.core.compound_quality import contour_crossings, crossing_counts
from fdstudio.core.laws import progress
from fdstudio.core.quality import crossing_counts as sweep_counts
from fdstudio.core.quality import self_intersections, sequence_score
from fdstudio.io.project import read_animation

#: v0.2's auto, what these tests assert (the path score: tests/core/test_auto_path.py)
V02 = {"scoring": "frames", "vary_nu": False}

ROOT = Path(__file__).resolve().parents[2]
GLYPHS = np.load(Path(__file__).with_name("data") / "auto_glyph_pairs.npz")
Q = 24
LAW = "ease"


def glyph(text: str) -> Shape:
    return Shape.from_layout(GLYPHS[f"{text}/points"], GLYPHS[f"{text}/offsets"],
                             [bool(h) for h in GLYPHS[f"{text}/holes"]])


def example(name: str) -> tuple[Shape, Shape, int, str]:
    an = read_animation(ROOT / "resources" / "examples" / f"{name}.fdstudio")
    seg = an.segments[0]
    return an.keys[0], an.keys[1], seg.frames, seg.law


def whole_key(frames, offsets, q, law) -> tuple[int, float, float]:
    sc = sequence_score(frames, offsets, s=progress(q, law))
    return sc.crossing_frames, _sig(sc.area_deviation), _sig(sc.smoothness)


def inner_crossing_frames(frames, offsets) -> int:
    return int(np.count_nonzero(crossing_counts(frames, offsets)[1:-1]))


# name: (start, end, Q, law), and the whole-shape crossing frames of auto on it now,
# of each pair's own choice put together (auto before it looked at the whole shape),
# and of the best fixed mode (linear, hfs, polar, cast at the studio's defaults). The
# glyph rows with an unpaired contour were measured again when matching places became
# poles of inaccessibility (issue 23): $ → S 13 → 11 own, 9 → 4 fixed, ox → yz 7 → 1
# auto, 12 → 9 own, 10 → 5 fixed, ab → cd 12 → 11 own, fi → ol 4 → 5 fixed (same pairs).
CASES = {
    "Hi→Oh (example)": (lambda: example("compound-Hi-to-Oh"), 0, 10, 0),
    "two blobs → one (example)": (lambda: example("compound-two-blobs-to-one"), 0, 5, 1),
    "glyph $ → S": (lambda: (glyph("$"), glyph("S"), Q, LAW), 0, 11, 4),
    "glyph ox → yz": (lambda: (glyph("ox"), glyph("yz"), Q, LAW), 1, 9, 5),
    "glyph ab → cd": (lambda: (glyph("ab"), glyph("cd"), Q, LAW), 1, 11, 1),
    "glyph fi → ol": (lambda: (glyph("fi"), glyph("ol"), Q, LAW), 0, 13, 5),
    "glyph B → 8": (lambda: (glyph("B"), glyph("8"), Q, LAW), 0, 0, 0),
}


@pytest.fixture(scope="module", params=list(CASES))
def case(request):
    make, want_auto, want_own, want_fixed = CASES[request.param]
    a, b, q, law = make()
    m = match_shapes(a, b)
    out, chosen, tables, shape_table = choose_pairs(m.z0, m.zq, m.offsets, q, law=law, **V02)
    return {"m": m, "q": q, "law": law, "out": out, "chosen": chosen, "tables": tables,
            "shape_table": shape_table, "want": (want_auto, want_own, want_fixed)}


def test_auto_is_never_worse_than_a_candidate_for_every_pair(case):
    m, q, law, out = case["m"], case["q"], case["law"], case["out"]
    o = m.offsets
    got = whole_key(out, o, q, law)
    want_auto, want_own, want_fixed = case["want"]
    assert got[0] == want_auto
    # every uniform candidate, each pair's columns from interpolate() with it (a casting
    # ν a pair is too small for: that pair's own choice, as auto does)
    own = np.empty_like(out)
    for j in range(len(m.z0)):
        own[:, o[j] : o[j + 1]] = choose(m.z0[j], m.zq[j], q, law=law, reindex=False,
                                            **V02)[0]
    assert inner_crossing_frames(own, o) == want_own
    assert got <= whole_key(own, o, q, law)
    tried = 0
    for label, kw in _mode_candidates(int(np.diff(o).max()), q):
        frames = own.copy()
        for j in range(len(m.z0)):
            if kw["mode"] == "cast" and kw["nu"] >= m.z0[j].size // 2:
                continue
            frames[:, o[j] : o[j + 1]] = interpolate(m.z0[j], m.zq[j], q, law=law, **kw)
        assert got <= whole_key(frames, o, q, law), label
        tried += 1
    assert tried >= 10
    # the studio's fixed modes through the compound path (HFS batched: to rounding)
    fixed = [inner_crossing_frames(interpolate_matched(m, q, mode, law=law).frames, o)
             for mode in ("linear", "hfs", "polar", "cast")]
    assert min(fixed) == want_fixed
    assert got[0] <= min(fixed)


def test_settings_reproduce_the_frames_and_ends_are_exact(case):
    m, q, law, out, chosen = case["m"], case["q"], case["law"], case["out"], case["chosen"]
    np.testing.assert_array_equal(out[0], m.start)
    np.testing.assert_array_equal(out[-1], m.end)
    for j, kw in enumerate(chosen):
        assert kw in [c.settings for c in case["tables"][j]]
        assert kw["law"] == law and "shift" not in kw and "reverse" not in kw
        np.testing.assert_array_equal(out[:, m.offsets[j] : m.offsets[j + 1]],
                                      interpolate(m.z0[j], m.zq[j], q, **kw))
    # the whole-shape table: best first, its first row the result, its scores true
    table = case["shape_table"]
    assert table[0].settings == chosen
    assert [r.key() for r in table] == sorted(r.key() for r in table)
    assert table[0].key() == whole_key(out, m.offsets, q, law)
    assert table[0].crossings == int(crossing_counts(out, m.offsets)[1:-1].sum())
    assert any(r.label == "each pair its best" for r in table)


def test_deterministic_and_the_same_through_every_path(case):
    m, q, law = case["m"], case["q"], case["law"]
    again = choose_pairs(m.z0, m.zq, m.offsets, q, law=law, **V02)
    np.testing.assert_array_equal(again[0], case["out"])
    assert again[1] == case["chosen"]
    assert [r.key() for r in again[3]] == [r.key() for r in case["shape_table"]]
    via = choose_matched(m, q, law=law, **V02)
    np.testing.assert_array_equal(via[0].frames, case["out"])
    assert via[1] == case["chosen"] == via[0].settings
    fr = interpolate_matched(m, q, "auto", law=law, **V02)
    np.testing.assert_array_equal(fr.frames, case["out"])


def test_key_chain_reports_the_whole_shape_choice():
    a, b, q, law = example("compound-Hi-to-Oh")
    kc = KeyChain([a, b], [0, q], {"mode": "auto", "law": law, **V02})
    frames = kc.frames()
    chosen = kc.chosen(0)
    pair = kc.chain.pair(0)
    want = choose_matched(pair, q, law=law, **V02)[0]
    np.testing.assert_array_equal(frames, want.frames)
    assert chosen == want.settings
    assert inner_crossing_frames(frames, kc.offsets) == 0
    for j, kw in enumerate(chosen):
        np.testing.assert_array_equal(frames[:, kc.offsets[j] : kc.offsets[j + 1]],
                                      interpolate(pair.z0[j], pair.zq[j], q, **kw))


def test_one_contour_pair_is_single_contour_auto_bit_for_bit():
    z0 = preset("star:5", 96)
    zq = preset("heart", 96)
    for opts in (V02, {"law": "ease", **V02}, {"scoring": "frames", "vary_nu": True}):
        out, chosen, tables, shape_table = choose_pairs([z0], [zq], [0, 96], 12, **opts)
        f, s, t = choose(z0, zq, 12, reindex=False, **opts)
        np.testing.assert_array_equal(out, f)
        assert chosen == (s,)
        assert [c.key() for c in tables[0]] == [c.key() for c in t]
        assert len(shape_table) == 1 and shape_table[0].key() == t[0].key()


def test_choose_pairs_refusals():
    z0, zq = preset("circle", 32), preset("star:5", 32)
    with pytest.raises(ValueError, match="cannot re-index"):
        choose_pairs([z0, z0], [zq, zq], [0, 32, 64], 8, reindex=True)
    with pytest.raises(ValueError, match="chooses nu itself"):
        choose_pairs([z0, z0], [zq, zq], [0, 32, 64], 8, nu=3)
    with pytest.raises(ValueError, match="columns are 32:48"):
        choose_pairs([z0, z0], [zq, zq], [0, 32, 48], 8)
    with pytest.raises(ValueError, match="same number of vertices"):
        choose_pairs([z0, z0], [zq, zq[:20]], [0, 32, 64], 8)
    with pytest.raises(ValueError, match="at least 1"):
        choose_pairs([z0, z0], [zq, zq], [0, 32, 64], 0)


# -- contour_crossings --------------------------------------------------------------------


def square(cx: float, cy: float, r: float, n: int) -> np.ndarray:
    t = np.linspace(0.0, 4.0, n, endpoint=False)
    side = np.floor(t).astype(int)
    u = t - side
    corners = np.array([1 + 1j, -1 + 1j, -1 - 1j, 1 - 1j, 1 + 1j]) * r
    return complex(cx, cy) + corners[side] + u * (corners[side + 1] - corners[side])


def test_contour_crossings_attributes_each_crossing():
    eight = np.array([0, 2 + 2j, 2, 0 + 2j]) + 10  # a bow tie: 1 crossing with itself
    a = square(0, 0, 1, 16)
    b = square(1, 1, 1, 16)  # a square overlapping a: their outlines cross twice
    c = square(5, 5, 0.5, 8)  # far away: crosses nothing
    frame = np.concatenate((a, b, c, eight))
    o = np.array([0, 16, 32, 40, 44])
    got = contour_crossings(frame[None, :], o)
    np.testing.assert_array_equal(got, [[2, 2, 0, 1]])
    assert self_intersections(eight) == 1
    assert crossing_counts(frame[None, :], o)[0] == 3  # 1 within, 2 between


@pytest.mark.parametrize("seed", range(6))
def test_contour_crossings_sum_to_within_plus_twice_between(seed):
    rng = np.random.default_rng(seed)
    sizes = rng.integers(5, 20, 4)
    o = np.concatenate(([0], np.cumsum(sizes)))
    frames = rng.normal(size=(5, o[-1])) + 1j * rng.normal(size=(5, o[-1]))
    frames[:, o[2] : o[3]] += 40  # one contour far from the others
    got = contour_crossings(frames, o)
    within = np.stack([sweep_counts(frames[:, o[j] : o[j + 1]]) for j in range(4)], axis=1)
    total = crossing_counts(frames, o)
    between = total - within.sum(axis=1)
    np.testing.assert_array_equal(got.sum(axis=1), within.sum(axis=1) + 2 * between)
    np.testing.assert_array_equal(got[:, 2], within[:, 2])
    # brute force per pair of contours: the two alone, less each one's own
    for j in range(4):
        want = within[:, j].copy()
        for k in range(4):
            if k != j:
                sub = np.concatenate((frames[:, o[j] : o[j + 1]], frames[:, o[k] : o[k + 1]]),
                                     axis=1)
                both = sweep_counts(sub, [0, sizes[j], sizes[j] + sizes[k]])
                want += both - within[:, j] - within[:, k]
        np.testing.assert_array_equal(got[:, j], want)
