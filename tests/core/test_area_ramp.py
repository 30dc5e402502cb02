"""Area-true in-betweens (docs/math.md §22): ``area="ramp"`` scales every in-between about
its area centroid onto the linear ramp of the keys' areas — the keys bit for bit, every
crossing kept, collapsed frames left alone — and ``"path"`` is today's frames."""

from __future__ import annotations

import numpy as np
import pytest

from fdstudio import core
from fdstudio.core import MorphSettings, SettingsError, area_ramp
from fdstudio.core.area_ramp import AREA_FLOOR, frame_areas, ramp_areas
from fdstudio.core.compound_quality import crossing_counts as compound_crossings
from fdstudio.core.compound_quality import filled_areas
from fdstudio.core.laws import progress
from fdstudio.core.matched import interpolate_matched
from fdstudio.core.quality import crossing_counts

Q = 20
T64 = np.linspace(0, 2 * np.pi, 64, endpoint=False)


def _shoelace(z: np.ndarray) -> float:
    x, y = z.real, z.imag
    return 0.5 * float(np.sum(x * np.roll(y, -1) - np.roll(x, -1) * y))


def _centroid(z: np.ndarray) -> complex:
    """The area centroid of one simple polygon (the textbook formula)."""
    x, y = z.real, z.imag
    x1, y1 = np.roll(x, -1), np.roll(y, -1)
    cr = x * y1 - x1 * y
    a = 0.5 * cr.sum()
    return complex(((x + x1) * cr).sum() / (6 * a), ((y + y1) * cr).sum() / (6 * a))


@pytest.fixture
def star_heart():
    return core.match_pair(core.preset("star", n=64), core.preset("heart", n=64))


def _ramp(a0: float, aq: float, s: np.ndarray) -> np.ndarray:
    return (1.0 - s) * a0 + s * aq


@pytest.mark.parametrize("mode", ["linear", "hfs", "cast", "polar"])
@pytest.mark.parametrize("law", ["uniform", "ease"])
def test_every_in_between_fills_the_ramp_about_its_own_centroid(star_heart, mode, law):
    a, b = star_heart
    path = core.interpolate(a, b, Q, mode, law=law)
    ramp = core.interpolate(a, b, Q, mode, law=law, area="ramp")
    s = progress(Q, law)
    want = _ramp(_shoelace(path[0]), _shoelace(path[-1]), s)
    for q in range(Q + 1):
        # the textbook shoelace, not the module's own sum
        assert _shoelace(ramp[q]) == pytest.approx(want[q], rel=1e-12, abs=0)
        assert abs(_centroid(ramp[q]) - _centroid(path[q])) <= 1e-12 * np.abs(path).max()
    # the same outline, scaled: every vertex on the ray from the centroid
    q = Q // 2
    g = _centroid(path[q])
    k = (ramp[q] - g) / (path[q] - g)
    np.testing.assert_allclose(k.imag, 0.0, atol=1e-12)
    np.testing.assert_allclose(k.real, np.sqrt(want[q] / _shoelace(path[q])), rtol=1e-12)
    assert mode == "linear" or not np.allclose(path[1:-1], ramp[1:-1])


def test_the_keys_stay_bit_for_bit_and_path_is_todays_frames(star_heart):
    a, b = star_heart
    for mode in ("linear", "hfs", "cast", "auto"):
        plain = core.interpolate(a, b, Q, mode)
        said = core.interpolate(a, b, Q, mode, area="path")
        ramp = core.interpolate(a, b, Q, mode, area="ramp")
        assert said.tobytes() == plain.tobytes()
        assert ramp[0].tobytes() == plain[0].tobytes()
        assert ramp[-1].tobytes() == plain[-1].tobytes()
    # the settings: "path" passes nothing, so the frames are today's
    s = MorphSettings(mode="cast", frames=Q)
    assert "area" not in s.interpolation_options()
    assert s.replace(area="ramp").interpolation_options()["area"] == "ramp"


def test_auto_and_pacing_then_the_ramp(star_heart):
    a, b = star_heart
    frames, chosen, _ = core.choose(a, b, Q)
    kw = dict(chosen)
    mode = kw.pop("mode")
    s = progress(Q)
    # auto's frames on the ramp once: scaled here unless auto chose the ramp itself
    want = frames if kw.pop("area", "path") == "ramp" else ramp_areas(frames, s)
    np.testing.assert_array_equal(core.interpolate(a, b, Q, "auto", area="ramp"), want)
    np.testing.assert_array_equal(core.interpolate(a, b, Q, mode, area="ramp", **kw), want)
    v02, _, _ = core.choose(a, b, Q, scoring="frames")  # v0.2's choice has no ramp
    np.testing.assert_array_equal(core.interpolate(a, b, Q, "auto", area="ramp",
                                                   scoring="frames"), ramp_areas(v02, s))
    # after visual pacing (docs/math.md §20): the paced frames, scaled
    paced = core.interpolate(a, b, Q, "cast", nu=3, pacing="visual")
    np.testing.assert_array_equal(
        core.interpolate(a, b, Q, "cast", nu=3, pacing="visual", area="ramp"),
        ramp_areas(paced, s))


def test_crossings_are_the_same_in_every_frame(star_heart):
    a, b = star_heart
    # a start vertex a quarter round: a sequence that crosses itself in nine frames
    path = core.interpolate(a, np.roll(b, 24), Q, "linear")
    ramp = core.interpolate(a, np.roll(b, 24), Q, "linear", area="ramp")
    before = crossing_counts(path)
    assert np.count_nonzero(before) == 9
    scaled = [q for q in range(Q + 1) if ramp[q].tobytes() != path[q].tobytes()]
    assert set(np.flatnonzero(before)) <= set(scaled)  # the crossing frames were scaled
    np.testing.assert_array_equal(crossing_counts(ramp), before)


def _two_discs(r0=1.0, r1=0.6):
    """Two discs trading places (they run through each other: crossings between
    contours), frames (Q + 1, 128) and offsets."""
    s = progress(Q)[:, None]
    a0, a1 = r0 * np.exp(1j * T64) - 1.2, r1 * np.exp(1j * T64) + 1.2
    b0, b1 = r0 * np.exp(1j * T64) + 1.2, 1.4 * r1 * np.exp(1j * T64) - 1.2
    z = np.concatenate((a0 + s * (b0 - a0), a1 + s * (b1 - a1)), axis=1)
    return z, np.array([0, 64, 128])


def test_a_compound_frame_is_scaled_as_one_and_keeps_its_crossings_between_contours():
    z, o = _two_discs()
    before = compound_crossings(z, o)
    assert before[[0, -1]].tolist() == [0, 0] and np.count_nonzero(before) >= 4
    out = ramp_areas(z, progress(Q), o)
    np.testing.assert_array_equal(compound_crossings(out, o), before)
    # frames where the discs are apart (one inside the other crosses nothing, but its
    # area counts twice, docs/math.md §22): the filled area (the quality code's) on the ramp
    apart = np.flatnonzero((z[:, :64].real.max(axis=1) < z[:, 64:].real.min(axis=1))
                           | (z[:, 64:].real.max(axis=1) < z[:, :64].real.min(axis=1)))
    assert apart.size >= 6
    got = filled_areas(out, o)
    want = _ramp(got[0], got[-1], progress(Q))
    np.testing.assert_allclose(got[apart], want[apart], rtol=1e-12)
    # one factor for the whole frame: the discs' centres keep their place relative to g
    q = int(apart[1])
    k = np.sqrt(want[q] / filled_areas(z, o)[q])
    ca, cb = z[q, :64].mean(), z[q, 64:].mean()
    na, nb = out[q, :64].mean(), out[q, 64:].mean()
    assert abs((na - nb) - k * (ca - cb)) <= 1e-12 * abs(ca - cb)


def test_holes_are_taken_away_whichever_way_they_run():
    s = progress(Q)[:, None]
    outer = (2 + s) * np.exp(1j * T64)
    hole = (1 - 0.5 * s) * np.exp(-1j * T64) + 0.3  # clockwise, as a Shape keeps it
    z = np.concatenate((outer, hole), axis=1)
    o, h = np.array([0, 64, 128]), (False, True)
    np.testing.assert_allclose(frame_areas(z, o, h), filled_areas(z, o, h), rtol=1e-12)
    flipped = np.concatenate((outer, hole[:, ::-1]), axis=1)  # the hole counter-clockwise
    np.testing.assert_allclose(frame_areas(flipped, o, h), frame_areas(z, o, h), rtol=1e-12)
    out = ramp_areas(z, progress(Q), o, h)
    got = filled_areas(out, o, h)
    np.testing.assert_allclose(got, _ramp(got[0], got[-1], progress(Q)), rtol=1e-12)
    # read as an outer, the second disc adds instead: another area, another scaling
    assert not np.allclose(ramp_areas(z, progress(Q), o), out)


def test_interpolate_matched_and_keyframe_segments_ramp_the_whole_shape():
    ring = core.Shape([np.exp(1j * T64), 0.5 * np.exp(-1j * T64) + 0.1], [False, True])
    blob = core.Shape([1.3 * np.exp(1j * T64) * (1 + 0.2 * np.cos(3 * T64)),
                       0.3 * np.exp(-1j * T64) - 0.2], [False, True])
    pair = core.compound.match_shapes(ring, blob)
    o, h = pair.offsets, pair.holes
    for mode in ("hfs", "cast", "auto"):
        plain = interpolate_matched(pair, Q, mode)
        got = interpolate_matched(pair, Q, mode, area="ramp")
        assert got.frames[0].tobytes() == plain.frames[0].tobytes()
        assert got.frames[-1].tobytes() == plain.frames[-1].tobytes()
        np.testing.assert_array_equal(got.frames, ramp_areas(plain.frames, progress(Q), o, h))
        a = filled_areas(got.frames, o, h)
        np.testing.assert_allclose(a, _ramp(a[0], a[-1], progress(Q)), rtol=1e-12)
        assert got.settings == plain.settings
    # one contour pair: interpolate's frames exactly
    a, b = core.match_pair(core.preset("star", n=64), core.preset("heart", n=64))
    single = core.compound.match_shapes(core.Shape([a]), core.Shape([b]))
    np.testing.assert_array_equal(
        interpolate_matched(single, Q, "hfs", area="ramp").frames,
        core.interpolate(single.z0[0], single.zq[0], Q, "hfs", area="ramp"))
    # keyframes: each segment on its own ramp, through its settings
    keys = [ring, blob, core.Shape([np.exp(1j * T64)])]
    frames, kf, offs, holes = core.interpolate_keys(keys, [0, 10, 25],
                                                    {"mode": "hfs", "area": "ramp"})
    plain, *_ = core.interpolate_keys(keys, [0, 10, 25], {"mode": "hfs"})
    area = filled_areas(frames, offs, holes)
    for lo, hi in ((0, 10), (10, 25)):
        assert frames[lo].tobytes() == plain[lo].tobytes()
        np.testing.assert_allclose(area[lo:hi + 1],
                                   _ramp(area[lo], area[hi], progress(hi - lo)), rtol=1e-12)
    assert not np.allclose(frames, plain)


def test_descriptors_of_the_scaled_frames(star_heart):
    a, b = star_heart
    ca, cb = core.descriptors(a), core.descriptors(b)
    s = progress(Q)
    for mode in ("linear", "hfs", "auto"):
        got = core.interpolate_descriptors(ca, cb, Q, mode, area="ramp")
        assert got[0].tobytes() == ca.tobytes()
        if mode != "auto":  # (auto may re-index the end)
            assert got[-1].tobytes() == cb.tobytes()
        z = core.synthesize(got)
        area = [_shoelace(f) for f in z]
        np.testing.assert_allclose(area, _ramp(area[0], area[-1], s), rtol=1e-12)
    np.testing.assert_allclose(
        core.interpolate_descriptors(ca, cb, Q, "linear", area="ramp"),
        core.descriptors(core.interpolate(a, b, Q, "linear", area="ramp")), atol=1e-12)
    assert core.interpolate_descriptors(ca, cb, Q, "hfs", area="path").tobytes() == \
        core.interpolate_descriptors(ca, cb, Q, "hfs").tobytes()


def test_a_frame_at_or_below_the_floor_is_left_as_it_is():
    # a square whose in-between q has area share f of the larger key: scaled only above
    # AREA_FLOOR, a frame at or under it (a sliver, a collapse) copied as it is
    sq = np.array([0, 1, 1 + 1j, 1j]) - (0.5 + 0.5j)
    above, at, below = 1.001 * AREA_FLOOR, AREA_FLOOR, 0.999 * AREA_FLOOR
    z = np.array([sq, np.sqrt(above) * sq, np.sqrt(at) * sq, np.sqrt(below) * sq,
                  0 * sq + 0.1, sq])
    s = np.array([0.0, 0.2, 0.4, 0.6, 0.8, 1.0])
    out = ramp_areas(z, s)
    assert _shoelace(out[1]) == pytest.approx(1.0, rel=1e-12)  # the ramp is 1 all along
    for q in (2, 3, 4):  # at the floor, under it, collapsed to a point
        assert out[q].tobytes() == z[q].tobytes()
    # a target at or below the floor: the keys' ramp passes near zero
    tiny = np.array([sq, 0.5 * sq, 0.01 * sq])
    np.testing.assert_array_equal(ramp_areas(tiny, np.array([0.0, 0.999, 1.0])), tiny)
    # a figure-eight whose lobes cancel: its signed area is 0, it is left
    eight = np.array([0, 1 + 1j, 1, 1j]) - (0.5 + 0.5j)
    z8 = np.array([sq, eight, sq])
    assert frame_areas(z8)[1] == pytest.approx(0.0, abs=1e-15)
    np.testing.assert_array_equal(ramp_areas(z8, np.array([0.0, 0.5, 1.0])), z8)
    # keys without area, or fewer than three frames: nothing to do
    flat = np.array([[0, 1, 2], [0, 1 + 1j, 2], [0, 1, 2]], dtype=complex)
    np.testing.assert_array_equal(ramp_areas(flat, np.array([0.0, 0.5, 1.0])), flat)
    np.testing.assert_array_equal(ramp_areas(z[[0, -1]], np.array([0.0, 1.0])), z[[0, -1]])


def test_a_contour_that_turns_inside_out_counts_its_own_way():
    # the end run backwards (auto may reverse it): the in-betweens' area is |a| each
    sq = np.array([0, 1, 1 + 1j, 1j]) - (0.5 + 0.5j)
    z = np.array([sq, 1.2 * sq, 1.5 * sq[::-1], 2 * sq[::-1]])
    out = ramp_areas(z, np.array([0.0, 1 / 3, 2 / 3, 1.0]))
    got = [abs(_shoelace(f)) for f in out]
    np.testing.assert_allclose(got, [1.0, 2.0, 3.0, 4.0], rtol=1e-12)


def test_tiny_and_huge_shapes_scale_the_same(star_heart):
    a, b = star_heart
    ref = core.interpolate(a, b, Q, "hfs", area="ramp")
    for k in (-600, 40):  # tiny (docs/math.md §1) and near MAX_COORDINATE
        got = core.interpolate(np.ldexp(a.real, k) + 1j * np.ldexp(a.imag, k),
                               np.ldexp(b.real, k) + 1j * np.ldexp(b.imag, k), Q, "hfs",
                               area="ramp")
        np.testing.assert_allclose(np.ldexp(got.real, -k) + 1j * np.ldexp(got.imag, -k),
                                   ref, rtol=0, atol=1e-12 * np.abs(ref).max())


@pytest.mark.parametrize("value", ["true", "Ramp", "", None, 1])
def test_a_bad_area_is_refused_with_one_message(star_heart, value):
    a, b = star_heart
    with pytest.raises(ValueError, match=r"^unknown area .*; choose one of path, ramp$"):
        core.interpolate(a, b, Q, "hfs", area=value)
    with pytest.raises(ValueError, match=r"^unknown area "):
        core.interpolate_descriptors(core.descriptors(a), core.descriptors(b), Q, "hfs",
                                     area=value)
    pair = core.compound.match_shapes(core.Shape([a]), core.Shape([b]))
    with pytest.raises(ValueError, match=r"^unknown area "):
        interpolate_matched(pair, Q, "auto", area=value)
    with pytest.raises(SettingsError, match=r"^unknown area .*; choose one of path, ramp$"):
        MorphSettings(area=value)
    assert area_ramp.check_area("ramp") == "ramp"


def test_ramp_areas_refuses_a_law_or_layout_that_does_not_fit():
    z = np.exp(1j * T64)[None, :].repeat(3, axis=0)
    with pytest.raises(ValueError, match="the law has 2 values for 3 frames"):
        ramp_areas(z, [0.0, 1.0])
    with pytest.raises(ValueError, match="offsets must rise from 0 to N = 64"):
        ramp_areas(z, [0.0, 0.5, 1.0], [0, 32, 60])
    with pytest.raises(ValueError, match=r"holes takes one flag a contour \(2\), got 1"):
        ramp_areas(z, [0.0, 0.5, 1.0], [0, 32, 64], [True])


def test_the_setting_round_trips_and_an_old_dict_reads_path():
    s = MorphSettings(mode="hfs", area="ramp")
    assert s.to_dict()["area"] == "ramp"
    assert MorphSettings.from_dict(s.to_dict()) == s
    old = MorphSettings(mode="hfs").to_dict()
    del old["area"]  # written before the field existed
    assert MorphSettings.from_dict(old).area == "path"
    with pytest.raises(SettingsError, match=r"^unknown area 'keep'; choose one of path, ramp$"):
        MorphSettings.from_dict(dict(old, area="keep"))
