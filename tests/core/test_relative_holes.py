"""Holes ride with their outer (``holes="relative"``, docs/math.md §14).

A paired hole whose outer is paired is interpolated as its local pair
``(h_A, T_Q⁻¹(h_B))`` and each frame is mapped by ``T_q``, the similarity carrying the
outer's box at frame 0 to its box at frame q. The real case: an arrow-shaped hole near
the left side of a square that moves far and shrinks tenfold, the hole near the right
side of the small square; the shape runs ahead of the position (a linear law whose steps
shrink, ratio 0.1, translation uniform), so on the page the hole is left behind and
slides out through the outline, while riding with its outer it stays inside.
"""

from __future__ import annotations

import numpy as np
import pytest
import shapely

from fdstudio.core import Shape
from fdstudio.core import matched as matched_module
from fdstudio.core.auto import choose_pairs
from fdstudio.core.compound import choose_matched, interpolate_matched, match_shapes
from fdstudio.core.crossing_check import path_crossing_frames
from fdstudio.core.laws import progress
from fdstudio.core.matched import settings_frames
from fdstudio.core.pacing import pace
from fdstudio.core.relative_holes import local_pairs, outers, place
from fdstudio.core.settings import MorphSettings, SettingsError

Q = 10
FINE = 8
#: the shape runs ahead of the position: the hole left behind on the page
AHEAD = {"law": "linear", "ratio": 0.1, "translation": "uniform"}


def square(centre: complex, side: float, n: int = 64) -> np.ndarray:
    """A counter-clockwise square of ``n`` vertices, evenly spaced along its outline."""
    u = 4.0 * np.arange(n) / n
    k = np.floor(u).astype(int)
    corners = np.array([-1 - 1j, 1 - 1j, 1 + 1j, -1 + 1j]) * side / 2
    return centre + corners[k] + (corners[(k + 1) % 4] - corners[k]) * (u - k)


def arrow(centre: complex, size: float, n: int = 64) -> np.ndarray:
    """A clockwise arrow pointing right, ``size`` long, ``n`` vertices by arc length."""
    p = np.array([-1 - 0.3j, 0.2 - 0.3j, 0.2 - 0.7j, 1, 0.2 + 0.7j, 0.2 + 0.3j, -1 + 0.3j])
    p = p * size / 2
    seg = np.abs(np.roll(p, -1) - p)
    cum = np.concatenate(([0.0], np.cumsum(seg)))
    s = np.arange(n) / n * cum[-1]
    i = np.searchsorted(cum, s, side="right") - 1
    z = p[i] + (np.roll(p, -1)[i] - p[i]) * (s - cum[i]) / seg[i]
    return (centre + z)[::-1]


def sliding_arrow():
    """The square moves from 0 to 20 + 3i and shrinks from side 10 to 1; its arrow hole
    is near the left side in A and near the right side in B."""
    a = Shape([square(0j, 10.0), arrow(-3.5 + 0j, 2.0)])
    b = Shape([square(20 + 3j, 1.0), arrow(20.35 + 3j, 0.2)])
    return match_shapes(a, b)


def box(z: np.ndarray) -> tuple[complex, float]:
    x0, x1, y0, y1 = z.real.min(), z.real.max(), z.imag.min(), z.imag.max()
    return complex((x0 + x1) / 2, (y0 + y1) / 2), max(x1 - x0, y1 - y0)


def strictly_inside(frames: np.ndarray, o: np.ndarray) -> np.ndarray:
    """Per frame: whether the hole (contour 1) lies strictly inside the outer (contour 0)."""
    def poly(z):
        return shapely.Polygon(np.c_[z.real, z.imag])

    return np.array([poly(f[o[0]:o[1]]).contains_properly(poly(f[o[1]:o[2]]))
                     for f in frames])


def test_the_hole_rides_with_its_paired_outer():
    m = sliding_arrow()
    assert m.holes == (False, True)
    assert outers(m) == (None, 0)


@pytest.mark.parametrize("law", ["uniform", "ease"])
def test_linear_is_the_local_pair_blended_then_carried_by_t_q(law):
    m = sliding_arrow()
    o = m.offsets
    got = interpolate_matched(m, Q, "linear", law=law, holes="relative").frames
    page = interpolate_matched(m, Q, "linear", law=law).frames
    s = progress(Q, law)
    ca, la = box(m.z0[0])
    cb, lb = box(m.zq[0])
    hb_local = ca + (la / lb) * (m.zq[1] - cb)  # T_Q⁻¹(h_B)
    scale = max(la, lb, 20.0)
    for q in (1, 3, 6, 9):
        outer = (1 - s[q]) * m.z0[0] + s[q] * m.zq[0]  # eq. (4): the outer as on the page
        cq, lq = box(outer)
        hole = cq + (lq / la) * ((1 - s[q]) * m.z0[1] + s[q] * hb_local - ca)
        assert np.abs(got[q, o[1]:o[2]] - hole).max() <= 1e-12 * scale
        # the outer itself is not moved
        assert got[q, o[0]:o[1]].tobytes() == page[q, o[0]:o[1]].tobytes()
    # the hole did move: riding differs from the page's frame
    assert np.abs(got[Q // 2, o[1]:] - page[Q // 2, o[1]:]).max() > 0.1


@pytest.mark.parametrize("mode,options", [
    ("linear", {}), ("linear", AHEAD), ("hfs", {"order": "low-first"}),
    ("cast", {"nu": 4}), ("polar", {}), ("linear", {"pacing": "visual"}),
    ("hfs", {"pacing": "visual"}), ("auto", {"holes": "relative"}),
])
def test_keys_stay_exact(mode, options):
    m = sliding_arrow()
    opts = {"holes": "relative", **options}
    z = interpolate_matched(m, Q, mode, **opts).frames
    assert z[0].tobytes() == m.start.tobytes()
    assert z[-1].tobytes() == m.end.tobytes()


def test_a_hole_stays_strictly_inside_its_moving_shrinking_outer_on_the_whole_path():
    m = sliding_arrow()
    o = m.offsets
    fine_page = interpolate_matched(m, FINE * Q, "linear", **AHEAD).frames
    fine_rel = interpolate_matched(m, FINE * Q, "linear", holes="relative", **AHEAD).frames
    page_in = strictly_inside(fine_page, o)
    rel_in = strictly_inside(fine_rel, o)
    assert page_in[0] and page_in[-1]  # the keys: inside
    assert np.count_nonzero(~page_in) >= 20  # the page-fixed hole slides out
    assert rel_in.all()
    # the engine's own whole-path check agrees
    assert path_crossing_frames(m, Q, "linear", **AHEAD).sum() > 0
    assert path_crossing_frames(m, Q, "linear", holes="relative", **AHEAD).sum() == 0


@pytest.mark.parametrize("mode", ["linear", "hfs"])
def test_visual_pacing_places_the_fine_path(mode):
    m = sliding_arrow()
    z = interpolate_matched(m, Q, mode, holes="relative", pacing="visual", **AHEAD).frames
    assert strictly_inside(z, m.offsets).all()
    page = interpolate_matched(m, Q, mode, pacing="visual", **AHEAD).frames
    assert np.abs(z[1:-1, m.offsets[1]:] - page[1:-1, m.offsets[1]:]).max() > 1e-3
    # the fine path itself is placed before it is paced: pace() on the local pairs with
    # place applied to the whole 8·Q path gives the frames
    seen = []

    def put(fine):
        seen.append(fine.shape)
        return place(fine, m)

    z0s, zqs = local_pairs(m)
    descriptor = interpolate_matched(m, Q, mode, holes="relative", **AHEAD).frames
    again = pace(z0s, zqs, m.offsets, m.holes, Q, {"mode": mode, **AHEAD}, descriptor,
                 law=AHEAD, place=put).frames
    assert seen == [(FINE * Q + 1, int(m.offsets[-1]))]
    assert again.tobytes() == z.tobytes()


def test_place_works_on_any_frames_of_the_path():
    m = sliding_arrow()
    z0s, zqs = local_pairs(m)
    assert zqs[0] is m.zq[0] and z0s[1] is m.z0[1]  # only the hole's end changes
    local = m._replace(zq=zqs)
    for steps in (Q, FINE * Q, 7):
        raw = interpolate_matched(local, steps, "hfs").frames
        placed = place(raw, m)
        want = interpolate_matched(m, steps, "hfs", holes="relative").frames
        assert placed.tobytes() == want.tobytes()
        assert placed[0].tobytes() == m.start.tobytes()
        assert placed[-1].tobytes() == m.end.tobytes()


def test_shapes_without_riding_holes_give_identical_frames():
    lone = match_shapes(Shape([square(0j, 4.0)]), Shape([square(3 + 1j, 2.0)]))
    two = match_shapes(Shape([square(0j, 4.0), square(9j, 2.0)]),
                       Shape([square(3 + 1j, 2.0), square(5 + 9j, 3.0)]))
    # a hole whose outer has no partner does not ride
    orphan = match_shapes(Shape([square(0j, 10.0), arrow(0j, 2.0)]),
                          Shape([square(50j, 1.0)]))
    for m in (lone, two, orphan):
        assert all(u is None for u in outers(m))
        for mode, options in (("linear", {}), ("hfs", {}), ("cast", {"nu": 4}),
                              ("linear", {"pacing": "visual"}), ("auto", {})):
            page = interpolate_matched(m, Q, mode, **options)
            rel = interpolate_matched(m, Q, mode, holes="relative", **options)
            assert rel.frames.tobytes() == page.frames.tobytes()
            assert rel.settings == page.settings
        z = interpolate_matched(m, Q, "linear").frames
        assert place(z, m) is z


def test_auto_records_riding_holes_and_they_reproduce_its_frames():
    m = sliding_arrow()
    cf, chosen, _ = choose_matched(m, Q, holes="relative", **AHEAD)
    assert all(c["holes"] == "relative" for c in chosen)
    assert settings_frames(m, Q, chosen).tobytes() == cf.frames.tobytes()
    assert strictly_inside(cf.frames, m.offsets).all()
    # the whole-path check reads the recorded holes
    assert path_crossing_frames(m, Q, "auto", holes="relative", **AHEAD).shape == (FINE * Q + 1,)


def _crossing_page_stand_in(monkeypatch, calls):
    """``choose_pairs`` as the ``score`` helper makes it (``place`` applied to the
    whole-shape frames before they are scored), with the page-fixed choice made to
    cross: its first row says 3 crossing frames (at the frames and along the path)."""
    def stand_in(z0s, zqs, offsets, frames, place=None, **options):
        out, settings, tables, table = choose_pairs(z0s, zqs, offsets, frames, **options)
        calls.append(place)
        if place is None:
            table = [table[0]._replace(crossing_frames=3, path_crossings=3)] + table[1:]
        else:
            placed = place(out)
            assert placed[0].tobytes() == np.concatenate(z0s).tobytes()
        return out, settings, tables, table

    monkeypatch.setattr(matched_module, "choose_pairs", stand_in)
    monkeypatch.setattr(matched_module, "_CHOOSE_PLACES", True)


def test_auto_tries_riding_holes_where_the_page_fixed_choice_crosses(monkeypatch):
    m = sliding_arrow()
    calls: list = []
    _crossing_page_stand_in(monkeypatch, calls)
    cf, chosen, _ = choose_matched(m, Q, **AHEAD)
    assert calls[0] is None and callable(calls[1])  # page first, then riding holes
    assert all(c["holes"] == "relative" for c in chosen)
    assert settings_frames(m, Q, chosen).tobytes() == cf.frames.tobytes()
    assert cf.frames[0].tobytes() == m.start.tobytes()
    assert cf.frames[-1].tobytes() == m.end.tobytes()


def test_auto_keeps_the_page_where_it_does_not_cross():
    m = sliding_arrow()
    page = choose_pairs(m.z0, m.zq, m.offsets, Q, reindex=False, holes=m.holes, **AHEAD)
    assert page[3][0].crossing_frames == 0
    cf, chosen, _ = choose_matched(m, Q, **AHEAD)
    assert cf.frames.tobytes() == page[0].tobytes()
    assert all("holes" not in c for c in chosen)


def test_auto_compares_finished_results_without_a_place_parameter(monkeypatch):
    """Before ``choose_pairs`` takes ``place``: both finished results are scored with
    ``sequence_score`` and the strictly better kept (a tie keeps the page)."""
    m = sliding_arrow()
    monkeypatch.setattr(matched_module, "_CHOOSE_PLACES", False)
    rel = matched_module._choose_relative(m, Q, dict(AHEAD, reindex=False), outers(m))
    assert strictly_inside(rel[0], m.offsets).all()
    # a page-fixed result whose frames cross: the linear path, the hole left behind
    crossing = (interpolate_matched(m, Q, "linear", **AHEAD).frames,)
    assert not strictly_inside(crossing[0], m.offsets).all()
    assert matched_module._better(rel, crossing, m, Q, AHEAD)
    assert not matched_module._better(crossing, rel, m, Q, AHEAD)
    assert not matched_module._better(rel, rel, m, Q, AHEAD)


@pytest.mark.parametrize("bad", ["sideways", "", 1, None])
def test_bad_holes_are_refused_with_one_message(bad):
    m = sliding_arrow()
    with pytest.raises(ValueError, match="unknown holes .*choose one of page, relative"):
        interpolate_matched(m, Q, "linear", holes=bad)
    with pytest.raises(SettingsError, match="unknown holes"):
        MorphSettings(holes=bad)


def test_settings_holes_round_trip_and_default():
    s = MorphSettings(mode="linear", holes="relative")
    assert MorphSettings.from_dict(s.to_dict()) == s
    old = MorphSettings(mode="linear").to_dict()
    del old["holes"]  # a project file written before the field
    assert MorphSettings.from_dict(old).holes == "page"
