"""Keyframes: chain matching, exact keys, independent segments, cached edits (docs/math.md §15)."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from fdstudio.core import align, circle, interpolate, preset
from fdstudio.core.compound import (
    Shape,
    interpolate_matched,
    interpolate_shapes,
)
from fdstudio.core.keyframes import KeyChain, choose_keys, interpolate_keys, match_chain
from fdstudio.core.matched import settings_frames, split_clock
from fdstudio.core.pins import snap

SETTINGS = [
    {"mode": "hfs", "law": "linear", "ratio": 3.0},
    {"mode": "cast", "nu": 4},
    {"mode": "polar", "law": "ease"},
    {"mode": "linear"},
]


def keys():
    """Four keys: a ring, a disc (its hole vanishes), two blobs, a star with a hole."""
    return [
        Shape([circle(64, 2.0), 0.3 + circle(40, 0.8)], [False, True]),
        Shape.single(preset("heart", 90) * 2),
        Shape([-2 + circle(48, 1.0), 2 + preset("star:5", 50)], [False, False]),
        Shape([preset("star:6", 80) * 2.5, circle(30, 0.5)], [False, True]),
    ]


def test_key_frames_are_the_matched_keys_exactly():
    ks = keys()
    frames, idx, offsets, holes = interpolate_keys(ks, [0, 10, 25, 31], SETTINGS[:3],
                                                   total_points=400)
    chain = match_chain(ks, 400)
    assert list(idx) == [0, 10, 25, 31]
    assert frames.shape == (32, 400) and offsets[-1] == 400
    np.testing.assert_array_equal(offsets, chain.offsets)
    assert holes == chain.holes
    for k, f in enumerate(idx):
        np.testing.assert_array_equal(frames[f], chain.key_points(k))


def test_segments_equal_two_key_interpolation_bit_for_bit():
    ks = keys()
    kf = [0, 10, 25, 31]
    frames, idx, _, _ = interpolate_keys(ks, kf, SETTINGS[:3], total_points=400)
    chain = match_chain(ks, 400)
    for i, opts in enumerate(SETTINGS[:3]):
        opts = dict(opts)
        mode = opts.pop("mode")
        seg = interpolate_matched(chain.pair(i), kf[i + 1] - kf[i], mode, **opts).frames
        np.testing.assert_array_equal(frames[kf[i] : kf[i + 1] + 1], seg)
        # a key is the same polygon at the end of one segment and the start of the next
        if i:
            np.testing.assert_array_equal(chain.pair(i - 1).end, chain.pair(i).start)


@pytest.mark.parametrize("opts", SETTINGS)
def test_two_keys_are_the_two_shape_interpolation(opts):
    a, b = keys()[0], keys()[2]
    opts = dict(opts)
    frames, _, offsets, holes = interpolate_keys([a, b], [0, 12], [opts], total_points=300)
    mode = opts.pop("mode")
    want = interpolate_shapes(a, b, 12, mode, total_points=300, **opts)
    np.testing.assert_array_equal(frames, want.frames)
    np.testing.assert_array_equal(offsets, want.offsets)
    assert holes == want.holes


def test_chain_matches_each_key_to_the_matched_one_before():
    ks = keys()
    chain = match_chain(ks, 400)
    for i in range(len(ks) - 1):
        pair = chain.pair(i)
        for t, (z0, zq) in enumerate(zip(pair.z0, pair.zq, strict=True)):
            a, b = pair.pairs[t]
            if a is None or b is None:
                continue
            assert align(z0, zq).shift == 0  # start vertex already best-aligned
    # the ring's hole vanishes at key 1 and stays a point (no later hole revives it: key 3's
    # heart); a contour appearing later starts its own track, degenerate before it
    assert chain.members == [[0, 0, 0, 0], [1, None, None, None], [None, None, 1, None],
                             [None, None, None, 1]]
    assert chain.holes == (False, True, False, True)
    for t, k in ((1, 1), (1, 2), (1, 3), (2, 0), (2, 1), (2, 3), (3, 0), (3, 2)):
        z = chain.key_points(k)[chain.offsets[t] : chain.offsets[t + 1]]
        assert np.all(z == z[0]), (t, k)


def test_tracks_keep_one_layout_through_the_chain():
    ks = keys()
    chain = match_chain(ks, 400)
    sizes = np.diff(chain.offsets)
    for i in range(chain.segments):
        p = chain.pair(i)
        assert [z.size for z in p.z0] == list(sizes) == [z.size for z in p.zq]
    # every contour of every key is on exactly one track
    for k, key in enumerate(ks):
        on = sorted(m[k] for m in chain.members if m[k] is not None)
        assert on == list(range(len(key)))


def test_loop_runs_back_to_the_first_key():
    ks = keys()[:3]
    frames, idx, _, _ = interpolate_keys(ks, [0, 8, 16, 30], {"mode": "hfs"}, loop=True,
                                         total_points=300)
    assert frames.shape[0] == 31
    np.testing.assert_array_equal(frames[30], frames[0])
    with pytest.raises(ValueError, match="need 4 key frames"):
        interpolate_keys(ks, [0, 8, 16], {"mode": "hfs"}, loop=True)


def test_replace_key_recomputes_only_its_two_segments():
    ks = keys()
    kc = KeyChain(ks, [0, 10, 20, 30], SETTINGS[:3], total_points=400)
    before = kc.frames()
    assert kc.computed == 3
    seg0 = kc.segment(0)
    edited = Shape([preset("star:7", 70) * 2.2, 0.5 + circle(24, 0.4)], [False, True])
    stale = kc.replace_key(3, edited)
    assert stale == [2]  # the last key touches one segment
    key3 = kc.chain.key_points(3)
    edited2 = Shape([-2 + circle(48, 1.3), 2.5 + preset("star:4", 50)], [False, False])
    stale = kc.replace_key(2, edited2)
    assert stale == [1, 2]
    after = kc.frames()
    assert kc.computed == 3 + 2  # segments 1 and 2, not all three
    assert kc.segment(0) is seg0
    np.testing.assert_array_equal(after[:11], before[:11])
    # the new key is exact, and the recomputed segments are their pairs' interpolation
    np.testing.assert_array_equal(after[20], kc.chain.key_points(2))
    for i in (1, 2):
        opts = dict(SETTINGS[i])
        mode = opts.pop("mode")
        seg = interpolate_matched(kc.chain.pair(i), 10, mode, **opts).frames
        np.testing.assert_array_equal(after[10 * i : 10 * i + 11], seg)
    # key 3 kept its matched polygons: it was not realigned to the new key 2
    np.testing.assert_array_equal(after[30], key3)
    # settings of one segment: only that one
    kc.set_segment_settings(0, {"mode": "linear"})
    kc.frames()
    assert kc.computed == 6


def test_replace_key_with_other_contours_rematches_everything():
    ks = keys()
    kc = KeyChain(ks, [0, 10, 20, 30], {"mode": "hfs"}, total_points=400)
    kc.frames()
    stale = kc.replace_key(1, Shape([circle(40), 4 + circle(40)], [False, False]))
    assert stale == [0, 1, 2]
    kc.frames()
    assert kc.computed == 6
    fresh = KeyChain([ks[0], Shape([circle(40), 4 + circle(40)], [False, False]), ks[2], ks[3]],
                     [0, 10, 20, 30], {"mode": "hfs"}, total_points=400)
    np.testing.assert_array_equal(kc.frames(), fresh.frames())


def test_replace_first_key_of_a_loop_touches_the_closing_segment():
    ks = keys()[:3]
    kc = KeyChain(ks, [0, 8, 16, 24], {"mode": "linear"}, loop=True, total_points=300)
    kc.frames()
    stale = kc.replace_key(0, Shape([circle(64, 2.5), circle(40, 1.0)], [False, True]))
    assert stale == [0, 2]
    f = kc.frames()
    np.testing.assert_array_equal(f[0], f[24])
    np.testing.assert_array_equal(f[0], kc.chain.key_points(0))


@given(st.integers(2, 5), st.integers(0, 2**32 - 1))
@settings(max_examples=15, deadline=None)
def test_random_chains_keep_keys_exact(count, seed):
    rng = np.random.default_rng(seed)
    pool = keys()
    ks = [pool[int(i)] for i in rng.integers(0, len(pool), count)]
    kf = np.concatenate(([0], np.cumsum(rng.integers(1, 9, count - 1))))
    sets = [SETTINGS[int(i)] for i in rng.integers(0, 4, count - 1)]
    # casting needs three steps
    sets = [s if s["mode"] != "cast" or q >= 3 else {"mode": "hfs"}
            for s, q in zip(sets, np.diff(kf), strict=True)]
    frames, idx, offsets, _ = interpolate_keys(ks, kf, sets, total_points=64 * 6)
    chain = match_chain(ks, 64 * 6)
    for k, f in enumerate(idx):
        np.testing.assert_array_equal(frames[f], chain.key_points(k))


def test_refusals():
    ks = keys()
    with pytest.raises(ValueError, match="at least two keys"):
        interpolate_keys(ks[:1], [0], [])
    with pytest.raises(ValueError, match="not a Shape"):
        interpolate_keys([circle(8), circle(8)], [0, 4], [{}])
    with pytest.raises(ValueError, match="increase"):
        interpolate_keys(ks[:3], [0, 5, 5], {"mode": "hfs"})
    with pytest.raises(ValueError, match="frame 0"):
        interpolate_keys(ks[:2], [1, 5], {"mode": "hfs"})
    with pytest.raises(ValueError, match="2 segments need 2 settings"):
        interpolate_keys(ks[:3], [0, 5, 9], [{"mode": "hfs"}])
    with pytest.raises(ValueError, match="frame count comes from the key frames"):
        interpolate_keys(ks[:2], [0, 5], [{"mode": "hfs", "frames": 5}])
    with pytest.raises(ValueError, match=r"segment 1 \(key 1 → key 2\): unknown mode"):
        interpolate_keys(ks[:3], [0, 5, 9], [{"mode": "hfs"}, {"mode": "warp"}])
    with pytest.raises(ValueError, match="segment 0 .*casting needs"):
        interpolate_keys(ks[:2], [0, 2], [{"mode": "cast"}])
    with pytest.raises(ValueError, match="closing segment"):
        match_chain(ks[:2], loop=True, pairs=[None, [(0, 0)]])


def test_pins_along_a_chain():
    a = Shape.single(preset("star:5", 64) * 2)
    b = Shape.single(preset("heart", 70) * 2)
    c = Shape.single(circle(50, 2.0))
    pa, pb, pc = a.contours[0][9], b.contours[0][30], c.contours[0][20]
    pin = lambda p, q: ((p.real, p.imag), (q.real, q.imag))  # noqa: E731
    chain = match_chain([a, b, c], 128, pins=[[pin(pa, pb)], [pin(pb, pc)]])
    k0, k1, k2 = (chain.key_points(k) for k in range(3))
    # segment 0: both keys resampled, the pin at vertex 0 of both
    assert k0[0] == pytest.approx(pa) and k1[0] == pytest.approx(pb)
    # segment 1: key 1 is fixed by segment 0; key 2's pin lands on key 1's pinned vertex
    i = int(np.argmin(np.abs(k1 - pb)))
    assert k2[i] == pytest.approx(pc)
    # and editing key 2 keeps honouring the pin against the fixed key 1
    kc = KeyChain([a, b, c], [0, 5, 10], {"mode": "hfs"}, total_points=128,
                  pins=[[pin(pa, pb)], [pin(pb, pc)]])
    c2 = Shape.single(1 + circle(40, 1.5))
    kc.replace_key(2, c2)
    k2 = kc.chain.key_points(2)
    assert np.min(np.abs(k2 - pc)) > 1e-3  # pc is not on the new outline
    # the pinned vertex is the new outline's point nearest the pin
    z = c2.contours[0]
    assert k2[i] == pytest.approx(snap(z, pc), abs=1e-12)
    np.testing.assert_array_equal(kc.chain.key_points(1), k1)


def test_replaced_key_is_aligned_to_its_predecessor():
    ks = keys()
    kc = KeyChain(ks, [0, 10, 20, 30], {"mode": "linear"}, total_points=400)
    rotated = Shape.single(np.roll(preset("heart", 90), 37) * 2)
    kc.replace_key(1, rotated)
    p = kc.chain.pair(0)
    assert align(p.z0[0], p.zq[0]).shift == 0


# -- auto per segment (issue 16) -----------------------------------------------------------


def test_auto_per_segment_and_pair_reports_what_it_chose():
    ks = keys()
    kf = [0, 8, 14, 20, 27]
    sets = [{"mode": "auto"}, {"mode": "hfs"}, {"mode": "auto", "law": "ease"},
            {"mode": "auto", "vary_nu": True}]
    kc = KeyChain(ks, kf, sets, total_points=320, loop=True)
    frames = kc.frames()
    chosen = kc.chosen_settings()
    assert kc.computed == 4  # reporting does not recompute
    assert chosen[1] is None
    for k in range(len(ks)):
        np.testing.assert_array_equal(frames[kf[k]], kc.chain.key_points(k))
    np.testing.assert_array_equal(frames[-1], frames[0])
    for i in (0, 2, 3):
        pair, q = kc.chain.pair(i), kf[i + 1] - kf[i]
        seg = frames[kf[i] : kf[i + 1] + 1]
        opts = {k: v for k, v in sets[i].items() if k != "mode"}
        np.testing.assert_array_equal(seg, interpolate_matched(pair, q, "auto", **opts).frames)
        assert chosen[i] is not None and len(chosen[i]) == len(pair.z0)
        # the settings reproduce the segment; on the paper's clock (the whole shape's clock
        # and area split off, docs/math.md §21) each pair's columns are interpolate()'s
        np.testing.assert_array_equal(seg, settings_frames(pair, q, chosen[i]))
        per = split_clock(chosen[i])[0]
        paper = settings_frames(pair, q, per)
        for j, kw in enumerate(per):
            assert "shift" not in kw and "reverse" not in kw
            if "law" in opts:
                assert kw["law"] == opts["law"]
            cols = paper[:, pair.offsets[j] : pair.offsets[j + 1]]
            np.testing.assert_array_equal(cols, interpolate(pair.z0[j], pair.zq[j], q, **kw))
    # choose_keys returns the same
    f2, idx, offsets, holes, chosen2 = choose_keys(ks, kf, sets, total_points=320, loop=True)
    np.testing.assert_array_equal(f2, frames)
    assert chosen2 == chosen


def test_auto_choices_follow_edits():
    ks = keys()
    kc = KeyChain(ks, [0, 8, 16, 24], {"mode": "auto"}, total_points=400)
    kc.frames()
    first = kc.chosen_settings()
    edited = Shape([-2 + circle(48, 1.3), 2.5 + preset("star:4", 50)], [False, False])
    assert kc.replace_key(2, edited) == [1, 2]
    assert kc.computed == 3
    again = kc.chosen_settings()  # computes the two stale segments, not the first
    assert kc.computed == 5
    assert again[0] == first[0]
    for i in (1, 2):
        pair = kc.chain.pair(i)
        want = interpolate_matched(pair, 8, "auto")
        assert again[i] == want.settings
    kc.set_segment_settings(0, {"mode": "linear"})
    assert kc.chosen(0) is None
    with pytest.raises(ValueError, match="segment 1 .*chooses nu itself"):
        kc.set_segment_settings(1, {"mode": "auto", "nu": 3})
        kc.segment(1)
    with pytest.raises(ValueError, match="segment 5 does not exist"):
        kc.chosen(5)


@given(st.integers(2, 4), st.integers(0, 2**32 - 1))
@settings(max_examples=10, deadline=None)
def test_random_auto_chains_keep_keys_exact_and_reproduce(count, seed):
    rng = np.random.default_rng(seed)
    pool = keys()
    ks = [pool[int(i)] for i in rng.integers(0, len(pool), count)]
    kf = np.concatenate(([0], np.cumsum(rng.integers(1, 7, count - 1))))
    sets = [{"mode": "auto"} if rng.random() < 0.7 else {"mode": "linear"}
            for _ in range(count - 1)]
    frames, idx, offsets, _, chosen = choose_keys(ks, kf, sets, total_points=48 * 6)
    chain = match_chain(ks, 48 * 6)
    for k, f in enumerate(idx):
        np.testing.assert_array_equal(frames[f], chain.key_points(k))
    for i, per_pair in enumerate(chosen):
        assert (per_pair is None) == (sets[i]["mode"] != "auto")
        if per_pair is None:
            continue
        pair, q = chain.pair(i), int(kf[i + 1] - kf[i])
        np.testing.assert_array_equal(frames[kf[i] : kf[i + 1] + 1],
                                      settings_frames(pair, q, per_pair))
        per = split_clock(per_pair)[0] if len(per_pair) > 1 else per_pair
        paper = settings_frames(pair, q, per)
        for j, kw in enumerate(per):
            cols = paper[:, offsets[j] : offsets[j + 1]]
            np.testing.assert_array_equal(cols, interpolate(pair.z0[j], pair.zq[j], q, **kw))
