"""Even pacing (docs/math.md §20): the visual clock of a segment, its ends exact, its stills
reported, the descriptor clock left as it was."""

from __future__ import annotations

import numpy as np
import pytest
import scipy.fft as sfft
import shapely

from fdstudio import core
from fdstudio.core import MorphSettings, SettingsError, pacing
from fdstudio.core import quality as qual
from fdstudio.core.compound_quality import compound_quality, sequence_quality
from fdstudio.core.matched import interpolate_matched
from fdstudio.core.matching import MatchedPair
from fdstudio.core.sequences import _frame_nu_weights, fixed_frames

Q = 20
CAST = {"mode": "cast", "law": "uniform", "nu": 4}


@pytest.fixture(scope="module")
def hold_then_snap():
    """A circle into a five-pointed star by casting (ν = 4): the circle has nothing above
    ν, so phase 1 holds it still for 8 frames, and phase 2's 3 frames do most of the rest."""
    za, zb = core.match_pair(core.preset("circle", 256), core.preset("star:5", 256))
    desc = fixed_frames(za, zb, Q, **CAST)
    return za, zb, desc


def _fine(za, zb, factor):
    opts = pacing.fine_options(CAST, Q, factor)
    mode = opts.pop("mode")
    return fixed_frames(za, zb, factor * Q, mode, **opts)


def _place_on(fine: np.ndarray, frame: np.ndarray) -> float:
    """Where ``frame`` lies on the chords of ``fine`` (in fine steps), found from the
    vertices alone: the chord it is nearest, and its fraction along it."""
    best = (np.inf, 0.0)
    for j in range(fine.shape[0] - 1):
        d = fine[j + 1] - fine[j]
        den = float(np.vdot(d, d).real)
        f = 0.0 if den == 0 else float(np.clip(np.vdot(d, frame - fine[j]).real / den, 0, 1))
        err = float(np.abs(fine[j] + f * d - frame).max())
        if err < best[0]:
            best = (err, j + f)
    assert best[0] < 1e-9  # the frame is a point of the fine path's chords
    return best[1]


def test_descriptor_pacing_holds_then_snaps(hold_then_snap):
    *_, desc = hold_then_snap
    share = pacing.visual_steps(desc) / pacing.visual_steps(desc).sum()
    assert share[:8].max() < 1e-3  # eight frames with nothing to see
    assert share.max() > 5 / Q  # then over a quarter of the change in one step


def test_visual_pacing_makes_every_step_even(hold_then_snap):
    za, zb, desc = hold_then_snap
    paced = pacing.pace([za], [zb], (0, za.size), (False,), Q, CAST, desc)
    assert not paced.still
    z = paced.frames
    # frames 0 and Q are the keys, bit for bit
    assert z[0].tobytes() == za.tobytes() and z[-1].tobytes() == zb.tobytes()
    # measured on the fine grid (8·Q points, recomputed here, each frame found on it from
    # its vertices): every step carries 1/Q of the change along the path
    fine = _fine(za, zb, pacing.FINE)
    cum = np.concatenate(([0.0], np.cumsum(pacing.visual_steps(fine))))
    at = np.array([_place_on(fine, f) for f in z])
    along = np.interp(at, np.arange(cum.size), cum)
    np.testing.assert_allclose(np.diff(along) / cum[-1], 1 / Q, atol=1e-9)
    np.testing.assert_allclose(at, paced.positions, atol=1e-9)
    # on a grid 4× finer still (the path wiggles: it measures more change), within half a
    # step of 1/Q; descriptor pacing is off by 4.5 steps there
    finer = _fine(za, zb, 4 * pacing.FINE)
    cum4 = np.concatenate(([0.0], np.cumsum(pacing.visual_steps(finer))))
    share4 = np.diff(np.interp(4 * at, np.arange(cum4.size), cum4)) / cum4[-1]
    assert np.abs(share4 - 1 / Q).max() <= 0.5 / Q, share4 * Q
    # and frame to frame, what the eye compares: the largest step at most 1.25/Q
    assert pacing.largest_step_share(z) <= 1.25 / Q
    assert pacing.largest_step_share(desc) > 4 * 1.25 / Q
    # the bound the placement states is small here
    assert 0 < paced.fine_share < 0.05


def test_the_law_runs_on_the_visual_clock(hold_then_snap):
    za, zb, desc = hold_then_snap
    ease = dict(CAST, law="ease")
    z = pacing.pace([za], [zb], (0, za.size), (False,), Q, ease, fixed_frames(za, zb, Q, **ease))
    fine = _fine(za, zb, pacing.FINE)
    cum = np.concatenate(([0.0], np.cumsum(pacing.visual_steps(fine))))
    at = np.array([_place_on(fine, f) for f in z.frames])
    s = core.progress(Q, "ease")
    np.testing.assert_allclose(np.interp(at, np.arange(cum.size), cum) / cum[-1], s, atol=1e-9)


def test_interpolate_paces_through_the_same_code_for_one_contour_or_many(hold_then_snap):
    za, zb, desc = hold_then_snap
    z = core.interpolate(za, zb, Q, "cast", law="uniform", nu=4, pacing="visual")
    want = pacing.pace([za], [zb], (0, za.size), (False,), Q, CAST, desc).frames
    assert z.tobytes() == want.tobytes()
    pair = MatchedPair((za,), (zb,), ((0, 0),), np.array([0, za.size]), (False,))
    m = interpolate_matched(pair, Q, "cast", law="uniform", nu=4, pacing="visual")
    assert m.frames.tobytes() == z.tobytes()


def test_descriptor_pacing_is_the_default_bit_for_bit(hold_then_snap):
    za, zb, desc = hold_then_snap
    for mode, opts in (("cast", {"law": "uniform", "nu": 4}), ("hfs", {"law": "linear"}),
                       ("linear", {"law": "ease"}), ("polar", {})):
        plain = core.interpolate(za, zb, Q, mode, **opts)
        said = core.interpolate(za, zb, Q, mode, pacing="descriptor", **opts)
        assert plain.tobytes() == said.tobytes()
    # the settings of the paper's clock pass interpolate nothing new
    assert "pacing" not in MorphSettings(mode="cast").interpolation_options()
    assert MorphSettings(mode="cast", pacing="visual").interpolation_options()["pacing"] \
        == "visual"
    # the descriptor descriptors are unchanged too
    c0, cq = core.descriptors(za), core.descriptors(zb)
    assert core.interpolate_descriptors(c0, cq, Q, "hfs").tobytes() == \
        core.interpolate_descriptors(c0, cq, Q, "hfs", pacing="descriptor").tobytes()


def test_paced_descriptors_are_those_of_the_paced_frames(hold_then_snap):
    za, zb, _ = hold_then_snap
    c0, cq = core.descriptors(za), core.descriptors(zb)
    got = core.interpolate_descriptors(c0, cq, Q, "cast", law="uniform", nu=4, pacing="visual")
    want = core.descriptors(core.interpolate(za, zb, Q, "cast", law="uniform", nu=4,
                                             pacing="visual"))
    np.testing.assert_allclose(got, want, atol=1e-12)
    assert got[0].tobytes() == c0.tobytes() and got[-1].tobytes() == cq.tobytes()


def test_auto_paces_its_choice():
    za, zb = core.match_pair(core.preset("star:5", 64), core.preset("heart", 64))
    z, chosen, _ = core.auto.choose(za, zb, 12, scoring="frames")  # v0.2's choice
    paced = core.interpolate(za, zb, 12, "auto", pacing="visual", scoring="frames")
    again = core.interpolate(za, zb, 12, pacing="visual", **chosen)
    assert paced.tobytes() == again.tobytes()
    assert paced[0].tobytes() == z[0].tobytes() and paced[-1].tobytes() == z[-1].tobytes()
    # the path score chooses the clock itself; pacing="visual" puts its path on the eye's
    z, chosen, _ = core.auto.choose(za, zb, 12)
    paced = core.interpolate(za, zb, 12, "auto", pacing="visual")
    again = core.interpolate(za, zb, 12, **{**chosen, "pacing": "visual"})
    assert paced.tobytes() == again.tobytes()


def test_a_path_with_no_visual_change_is_a_still():
    z = core.preset("star:5", 64)
    desc = fixed_frames(z, z, 10, "hfs")
    paced = pacing.pace([z], [z], (0, 64), (False,), 10, {"mode": "hfs"}, desc)
    assert paced.still and paced.total == 0.0 and paced.fine_share == 0.0
    assert paced.frames.tobytes() == desc.tobytes()
    assert np.isnan(paced.positions).all()
    # through interpolate: the descriptor frames, unchanged
    assert core.interpolate(z, z, 10, "hfs", pacing="visual").tobytes() == desc.tobytes()


def test_compound_shapes_pace_on_one_clock():
    t = np.linspace(0, 2 * np.pi, 48, endpoint=False)
    ring = core.Shape([np.exp(1j * t), 0.5 * np.exp(-1j * t) + 0.1], [False, True])
    blob = core.Shape([1.3 * np.exp(1j * t) * (1 + 0.2 * np.cos(3 * t)),
                       0.3 * np.exp(-1j * t) - 0.2], [False, True])
    pair = core.compound.match_shapes(ring, blob)
    desc = interpolate_matched(pair, Q, "cast", law="uniform", nu=2)
    paced = interpolate_matched(pair, Q, "cast", law="uniform", nu=2, pacing="visual")
    o, h = pair.offsets, pair.holes
    assert paced.frames[0].tobytes() == desc.frames[0].tobytes()
    assert paced.frames[-1].tobytes() == desc.frames[-1].tobytes()
    assert not np.allclose(paced.frames[1:-1], desc.frames[1:-1])
    d_share = pacing.largest_step_share(desc.frames, o, h)
    v_share = pacing.largest_step_share(paced.frames, o, h)
    assert v_share <= 1.5 / Q < d_share
    # the region is outers minus holes: the hole's change counts
    outer = int(np.flatnonzero(~np.array(h))[0])
    steps = pacing.visual_steps(paced.frames, o, h)
    alone = pacing.visual_steps(paced.frames[:, o[outer]:o[outer + 1]])
    assert not np.allclose(steps, alone, rtol=1e-3)


def test_a_varying_cut_off_smooths_the_paced_frames_by_frame_number(hold_then_snap):
    za, zb, _ = hold_then_snap
    nu = [None] * (Q + 1)
    nu[5], nu[12] = 3.0, 8.0
    soft = dict(CAST, frame_nu=nu)
    desc = fixed_frames(za, zb, Q, **soft)
    got = pacing.pace([za], [zb], (0, za.size), (False,), Q, soft, desc).frames
    plain = pacing.pace([za], [zb], (0, za.size), (False,), Q, CAST, desc).frames
    for q in range(Q + 1):
        if nu[q] is None:
            np.testing.assert_array_equal(got[q], plain[q])
        else:
            w = _frame_nu_weights(za.size, np.array([nu[q]]))[0]
            np.testing.assert_allclose(got[q], sfft.ifft(sfft.fft(plain[q]) * w), atol=1e-12)


def test_regions_fill_by_the_non_zero_rule():
    # a figure-eight: both lobes filled (a square of side 2 cut along a diagonal cross)
    eight = np.array([0, 2 + 2j, 2, 2j])
    r = pacing.regions(eight[None, :], box=(0j, 1.0))
    assert shapely.area(r[0]) == pytest.approx(2.0)
    # a ring: the outer minus the hole
    t = np.linspace(0, 2 * np.pi, 64, endpoint=False)
    ring = np.concatenate([np.exp(1j * t), 0.5 * np.exp(-1j * t)])
    r = pacing.regions(ring[None, :], [0, 64, 128], (False, True), box=(0j, 1.0))
    outer = 0.5 * 64 * np.sin(2 * np.pi / 64)
    assert shapely.area(r[0]) == pytest.approx(outer * 0.75, rel=1e-12)
    # an unborn contour (every vertex at one point) has no area
    dot = np.concatenate([np.exp(1j * t), np.full(64, 0.2)])
    r = pacing.regions(dot[None, :], [0, 64, 128], (False, False), box=(0j, 1.0))
    assert shapely.area(r[0]) == pytest.approx(outer, rel=1e-12)


def test_visual_steps_are_in_box_units():
    t = np.linspace(0, 2 * np.pi, 32, endpoint=False)
    z = np.stack([np.exp(1j * t), 1.1 * np.exp(1j * t)])
    steps = pacing.visual_steps(z)
    again = pacing.visual_steps(1e6 * z + (3 - 4j) * 1e6)  # scaled and moved: the same
    np.testing.assert_allclose(again, steps, rtol=1e-9)
    # the box is 2.2 wide: the annulus between the two, over 2.2²
    a = 0.5 * 32 * np.sin(2 * np.pi / 32)
    assert steps[0] == pytest.approx(a * (1.1 ** 2 - 1) / 2.2 ** 2, rel=1e-12)
    # rounding is no change
    assert pacing.visual_steps(np.stack([z[0], z[0] * (1 + 1e-17)])).tolist() == [0.0]


def test_largest_step_share():
    t = np.linspace(0, 2 * np.pi, 32, endpoint=False)
    c = np.exp(1j * t)
    assert pacing.largest_step_share(np.stack([c, c, 1.5 * c])) == pytest.approx(1.0)
    assert pacing.largest_step_share(np.stack([c, c, c, c])) == pytest.approx(1 / 3)  # a still
    assert pacing.step_share([1.0, 1.0, 2.0]) == pytest.approx(0.5)
    assert np.isnan(pacing.step_share([]))


def test_the_quality_figures_report_the_largest_step_share(hold_then_snap):
    *_, desc = hold_then_snap
    q = qual.frame_quality(desc, visual=True)
    assert q.largest_share() == pytest.approx(pacing.largest_step_share(desc))
    np.testing.assert_array_equal(q.visual_step, pacing.visual_steps(desc))
    assert qual.frame_quality(desc).largest_share() is None  # not measured: none
    t = np.linspace(0, 2 * np.pi, 32, endpoint=False)
    frames = np.stack([np.concatenate([s * np.exp(1j * t), 0.4 * np.exp(-1j * t)])
                       for s in (1.0, 1.2, 1.3)])
    cq = compound_quality(frames, [0, 32, 64], (False, True), visual=True)
    want = pacing.largest_step_share(frames, [0, 32, 64], (False, True))
    assert cq.largest_share() == pytest.approx(want)
    # without hole flags, a clockwise contour of several is a hole
    assert compound_quality(frames, [0, 32, 64], visual=True).largest_share() == \
        pytest.approx(want)
    assert sequence_quality(frames, [0, 32, 64], (False, True), visual=True) \
        .largest_share() == pytest.approx(want)


def test_a_bad_pacing_is_refused_naming_it():
    z = core.preset("star:5", 32)
    with pytest.raises(ValueError, match="unknown pacing 'even'; choose one of descriptor, "
                                         "visual"):
        core.interpolate(z, z * 1.1, 5, "linear", pacing="even")
    with pytest.raises(SettingsError, match="unknown pacing 'fast'"):
        MorphSettings(pacing="fast")
    with pytest.raises(SettingsError, match="unknown pacing 3"):
        MorphSettings.from_dict({"pacing": 3})
    with pytest.raises(ValueError, match="at least 8"):
        pacing.pace([z], [z], (0, 32), (False,), 4, {"mode": "linear"},
                    fixed_frames(z, z, 4), factor=4)


def test_settings_keep_pacing_through_replace_and_files():
    s = MorphSettings(mode="hfs", pacing="visual")
    assert s.replace(mode="cast").pacing == "visual"
    assert MorphSettings.from_dict(s.to_dict()) == s
    old = s.to_dict()
    del old["pacing"]  # a file written before pacing existed
    assert MorphSettings.from_dict(old).pacing == "descriptor"


def test_a_contour_of_fewer_than_three_vertices_has_no_area():
    t = np.linspace(0, 2 * np.pi, 16, endpoint=False)
    z = np.concatenate([np.exp(1j * t), [0.1, 0.2]])
    r = pacing.regions(z[None, :], [0, 16, 18], (False, False), box=(0j, 1.0))
    assert shapely.area(r[0]) == pytest.approx(0.5 * 16 * np.sin(2 * np.pi / 16))
    assert qual.frame_quality(np.stack([[0, 1, 1j], [0, 1, 1j]]), visual=True) \
        .largest_share() == pytest.approx(1.0)  # nothing changes: even


def test_paced_descriptors_of_a_reindexed_end_end_on_it(hold_then_snap):
    za, zb, _ = hold_then_snap
    c0, cq = core.descriptors(za), core.descriptors(zb)
    got = core.interpolate_descriptors(c0, cq, Q, "linear", shift=5, pacing="visual")
    frames = core.interpolate(core.synthesize(c0), core.synthesize(cq), Q, "linear", shift=5,
                              pacing="visual")
    np.testing.assert_allclose(got[-1], core.descriptors(np.roll(core.synthesize(cq), -5)),
                               atol=1e-12)
    np.testing.assert_allclose(got, core.descriptors(frames), atol=1e-12)
