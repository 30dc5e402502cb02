"""The quality benchmark's pipeline (benchmarks/bench_quality.py) on synthetic pairs, no npm.

The icon set and flubber come from npm only in the benchmark itself; here the pairs are
presets, and the flubber check runs only where a previous benchmark run left flubber in
``benchmarks/.cache``.
"""

from __future__ import annotations

import importlib.util
import shutil
import sys
from pathlib import Path

import numpy as np
import pytest

from fdstudio import core
from fdstudio.core.auto import choose

ROOT = Path(__file__).resolve().parent.parent
BENCH = ROOT / "benchmarks" / "bench_quality.py"


def _load():
    spec = importlib.util.spec_from_file_location("bench_quality_under_test", BENCH)
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    sys.modules[spec.name] = module
    spec.loader.exec_module(module)
    return module


bq = _load()

SPECS = [("star:5", "heart"), ("polygon:3", "fig1b"), ("circle", "star:7:0.3")]


@pytest.fixture(scope="module")
def pairs():
    return [(bq.prepare(core.preset(a, 300)), bq.prepare(core.preset(b, 200)))
            for a, b in SPECS]


@pytest.fixture(scope="module")
def results(pairs):
    out: dict[str, list] = {}
    for a, b in pairs:
        for name, r in bq.evaluate_pair(a, b, repeats=1).items():
            out.setdefault(name, []).append(r)
    return out


def test_prepare_gives_n_points_centred_unit_rms():
    z = bq.prepare(core.preset("heart", 999) * 7 + (3 - 2j))
    assert z.shape == (bq.N,)
    assert abs(z.mean()) < 1e-12
    assert np.sqrt(np.mean(np.abs(z) ** 2)) == pytest.approx(1.0, abs=1e-12)
    # by arc length: every edge the same length, to the corner cutting of resampling
    edges = np.abs(np.diff(np.append(z, z[0])))
    assert edges.max() / edges.min() < 1.2


def test_read_ring_takes_the_largest_outline(tmp_path):
    svg = tmp_path / "two.svg"
    svg.write_text('<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 24 24">'
                   '<path d="M1,1H3V3H1Z M5,5H20V10H5Z"/></svg>', encoding="utf-8")
    z = bq.read_ring(svg)
    assert z.shape == (bq.N,)
    # the 15 × 5 rectangle, not the 2 × 2 square: width over height 3
    assert np.ptp(z.real) / np.ptp(z.imag) == pytest.approx(3.0, rel=1e-9)


def test_make_pairs_are_disjoint_and_consecutive():
    rings = [(f"r{i}", np.full(4, i, dtype=complex)) for i in range(7)]
    prs = bq.make_pairs(rings)
    assert [p[0] for p in prs] == ["r0 → r1", "r2 → r3", "r4 → r5"]
    assert all(p[1][0] == 2 * k and p[2][0] == 2 * k + 1 for k, p in enumerate(prs))


def test_frames_are_fd_studios_own(pairs):
    for a, b in pairs:
        got = bq.fd_frames(a, b, repeats=1)
        am, bm = core.match_pair(a, b, n=a.size)
        assert list(got) == [name for name, _ in bq.FIXED] + [name for name, _ in bq.AUTO]
        np.testing.assert_array_equal(got["linear"][0], core.interpolate(am, bm, bq.Q, "linear"))
        np.testing.assert_array_equal(got["casting ν=6"][0],
                                      core.interpolate(am, bm, bq.Q, "cast", nu=6))
        np.testing.assert_array_equal(got["auto"][0], choose(am, bm, bq.Q)[0])
        np.testing.assert_array_equal(got["auto, vary_nu=True"][0],
                                      choose(am, bm, bq.Q, vary_nu=True)[0])
        for z, seconds in got.values():
            assert z.shape == (bq.Q + 1, bq.N)
            assert seconds > 0


def test_table_has_every_row_and_sane_values(results):
    rows = bq.summarise(results)
    assert [r["setting"] for r in rows] == [n for n in bq.LABELS if n != bq.FLUBBER]
    for r in rows:
        assert r["pairs"] == len(SPECS)
        assert 0.0 <= r["crossing_free"] <= 1.0
        assert 0.0 <= r["mean_crossing_frames"] <= bq.Q - 1
        assert 0.0 <= r["area_dev_median"] <= r["area_dev_p95"]
        if r["setting"] == bq.ORACLE:
            assert np.isnan(r["seconds"])
        else:
            assert r["seconds"] > 0
    by = {r["setting"]: r for r in rows}
    # the oracle is the best fixed setting of each pair; auto searches a superset
    for k in range(len(SPECS)):
        best = min(results[name][k].crossing_frames for name, _ in bq.FIXED)
        assert results[bq.ORACLE][k].crossing_frames == best
        assert results["auto"][k].crossing_frames <= best
    assert by[bq.ORACLE]["mean_crossing_frames"] <= min(
        by[name]["mean_crossing_frames"] for name, _ in bq.FIXED)
    table = bq.markdown(bq.display_rows(rows))
    lines = table.splitlines()
    assert len(lines) == 2 + len(rows)
    assert lines[0].startswith("| setting | crossing-free |")
    assert all(f"| {r['setting']} |" in table for r in rows)


def test_scores_match_sequence_score(pairs, results):
    a, b = pairs[0]
    z = core.interpolate(*core.match_pair(a, b, n=a.size), bq.Q, "hfs")
    sc = core.sequence_score(z)
    got = results["HFS (high-first)"][0]
    assert (got.crossing_frames, got.area_deviation) == (sc.crossing_frames,
                                                         sc.area_deviation)


def test_same_as_linear_reindexes_and_refuses_other_starts(pairs):
    a, b = pairs[0]
    lin = core.interpolate(*core.match_pair(a, b, n=a.size), bq.Q, "linear")
    perm = np.roll(np.arange(a.size)[::-1], 5)  # reversed and rotated, as flubber may
    assert bq.same_as_linear(lin[:, perm], a, lin) == 0.0
    assert bq.same_as_linear(lin[:, perm] * 1.5, a, lin) == np.inf


_CACHED = (bq.CACHE / "node_modules" / "flubber" / "package.json").exists()


@pytest.mark.skipif(shutil.which("node") is None or not _CACHED,
                    reason="needs node and flubber in benchmarks/.cache (run the benchmark)")
def test_flubber_is_linear_on_the_same_rings(pairs):
    seqs, version = bq.flubber_frames(pairs, bq.CACHE / "node_modules", repeats=1)
    assert version
    for (z, seconds), (a, b) in zip(seqs, pairs, strict=True):
        assert z.shape == (bq.Q + 1, bq.N)
        assert seconds > 0
        lin = core.interpolate(*core.match_pair(a, b, n=a.size), bq.Q, "linear")
        assert bq.same_as_linear(z, a, lin) < 1e-9


# ------------------------------------------------------------- the judged table (issue 25)
# The judge's pieces on constructed sequences: no npm, no browser.

qj = sys.modules["quality_judge"]
qf = sys.modules["quality_fd"]
qp = sys.modules["quality_peers"]
qi = sys.modules["quality_icons"]
qt = sys.modules["quality_table"]

_TH = np.linspace(0.0, 2.0 * np.pi, 257)[:-1]


def _circle(r, centre=0j, turn=1):
    return centre + r * np.exp(1j * turn * _TH)


def _grid(fn, q=bq.Q, k=qj.FINE):
    """Frames at t = q/Q and the fine grid at t = j/(kQ) of a path fn(t) -> (N,)."""
    return (np.array([fn(i / q) for i in range(q + 1)]),
            np.array([fn(j / (k * q)) for j in range(k * q + 1)]))


def test_fine_grid_finds_a_fold_between_frames():
    # a square whose last vertex swings out through the opposite side and back between
    # every two frames: sin²(πQt) is 0 at each frame and 1 half way
    def square(t):
        s = np.sin(np.pi * bq.Q * t) ** 2
        return np.array([0, 2, 2 + 2j, 2j + s * (3 - 1j)])

    frames, fine = _grid(square)
    assert core.quality.self_intersections(square(0.5 / bq.Q)) == 1  # the fold is real
    j = qj.judge(frames, fine)
    assert (j.frame_within, j.frame_between) == (0, 0) and j.frames_free
    assert not j.path_free
    # every half-way point folds, and only those near it: 3 fine frames in each step of 8
    assert j.path_within == 3 * bq.Q
    # judged on the frames alone (the grid is the frames) the fold is invisible
    assert qj.judge(frames, frames).path_free


def test_between_contours_counts_only_what_the_morph_makes():
    # a hole that slides out through its outer's outline and back (a crossing between
    # contours the keys do not have) …
    def hole_out(t):
        return np.concatenate((_circle(1.0), _circle(0.3, 0.8 * np.sin(np.pi * t), -1)))

    frames, fine = _grid(hole_out)
    o = np.array([0, 256, 512])
    j = qj.judge(frames, fine, o)
    assert j.frame_within == 0 and j.frame_between > 0 and j.exempt == 0
    assert not j.frames_free
    # … and two outlines that already overlap in both keys: not the morph's doing
    def overlap(t):
        return np.concatenate((_circle(1.0), _circle(1.0, 1.0 + 0.2 * t)))

    frames, fine = _grid(overlap)
    j = qj.judge(frames, fine, o)
    assert j.exempt == 1 and j.path_free
    within, between, exempt = qj.crossings(frames, o)
    assert exempt == [(0, 1)] and not between.any() and not within.any()


def test_region_is_even_odd_over_contours():
    square = np.array([0, 4, 4 + 4j, 4j])
    hole = np.array([1 + 1j, 1 + 3j, 3 + 3j, 3 + 1j])  # either direction: still a hole
    z = np.concatenate((square, hole))[None, :]
    assert qj.regions(z, np.array([0, 4, 8]))[0].area == pytest.approx(12.0)
    # a figure eight bounds both lobes; a contour shrunk to a point bounds nothing
    eight = np.array([0, 2 + 2j, 4, 4 + 2j, 2, 2j])
    assert qj.regions(eight[None, :])[0].area == pytest.approx(4.0)
    z = np.concatenate((square, np.full(4, 2 + 2j)))[None, :]
    assert qj.regions(z, np.array([0, 4, 8]))[0].area == pytest.approx(16.0)


def test_evenness_of_hold_then_snap():
    # a disc that holds for 16 frames, then grows to twice its radius in 4
    radii = [1.0] * 17 + [1.25, 1.5, 1.75, 2.0]
    frames = np.array([_circle(r) for r in radii])
    st = qj.steps(qj.regions(frames))
    poly = qj.regions(frames[:1])[0].area  # the 256-gon of radius 1
    # the steps are the rings between the discs: area·(r1² − r0²)
    np.testing.assert_allclose(st[16:], poly * np.array([0.5625, 0.6875, 0.8125, 0.9375]),
                               rtol=1e-9)
    np.testing.assert_allclose(st[:16], 0.0, atol=1e-12)
    assert qj.evenness(st) == pytest.approx(0.9375 / (3.0 / 20), rel=1e-9)  # 6.25
    assert qj.snap_share(st) == pytest.approx(0.9375 / 3.0, rel=1e-9)  # 0.3125 > 25 %
    j = qj.judge(frames, frames)
    assert j.snap > qj.SNAP and j.evenness == pytest.approx(6.25, rel=1e-9)
    # the same growth paced evenly (area linear in q): every step equal
    even = np.array([_circle(np.sqrt(1.0 + 3.0 * q / 20)) for q in range(21)])
    st = qj.steps(qj.regions(even))
    assert qj.evenness(st) == pytest.approx(1.0, rel=1e-9)
    assert qj.snap_share(st) == pytest.approx(1 / 20, rel=1e-9)


def test_area_deviation_from_the_linear_ramp():
    # area from 1 to 4 (× the 256-gon's), dipping by sin(πq/Q) below the ramp: the
    # largest dip, at q = Q/2, is 1 against the larger key's 4
    q = np.arange(21) / 20
    r2 = 1.0 + 3.0 * q - np.sin(np.pi * q)
    frames = np.array([_circle(np.sqrt(v)) for v in r2])
    assert qj.area_deviation(qj.regions(frames)) == pytest.approx(0.25, rel=1e-9)
    # on the ramp exactly: no deviation
    frames = np.array([_circle(np.sqrt(1.0 + 3.0 * v)) for v in q])
    assert qj.area_deviation(qj.regions(frames)) == pytest.approx(0.0, abs=1e-12)


def test_layout_of_refuses_a_changing_layout():
    z, o = qj.layout_of([[np.zeros(3), np.ones(4)], [np.ones(3), np.zeros(4)]])
    assert z.shape == (2, 7) and o.tolist() == [0, 3, 7]
    with pytest.raises(ValueError, match="layout must not change"):
        qj.layout_of([[np.zeros(3)], [np.zeros(4)]])


def test_fine_settings_reproduce_the_frames(pairs):
    from fdstudio.core.auto import candidate_settings

    a, b = pairs[0]
    am, bm = core.match_pair(a, b, n=a.size)
    settings = [s for _, s in candidate_settings(am, bm, bq.Q)]
    # a varying cut-off too, as vary_nu writes it (ends untouched)
    settings.append({"mode": "hfs", "frame_nu": [None] + [8.0, 4.0, 3.0] * 6 + [6.0, None]})
    for s in settings:
        z = qf._call(am, bm, bq.Q, s)
        fine = qf._call(am, bm, qj.FINE * bq.Q, qf.fine_settings(s))
        assert fine.shape == (qj.FINE * bq.Q + 1, a.size)
        np.testing.assert_allclose(fine[::qj.FINE], z, atol=1e-12, err_msg=str(s))
    fine_nu = qf.fine_settings(settings[-1])["frame_nu"]
    # between frames 1 (ν 8) and 2 (ν 4) the strength 1/ν² is interpolated linearly
    assert fine_nu[12] == pytest.approx(1 / np.sqrt(0.5 / 64 + 0.5 / 16))
    with pytest.raises(ValueError, match="no fine-grid rule"):
        qf.fine_settings({"mode": "linear", "unknown": 1})


def test_fd_sequences_single_and_compound(pairs):
    a, b = pairs[1]
    got = qf.single_sequences(a, b, bq.Q, repeats=1)
    assert list(got) == qt.TOOLS[2:]
    for s in got.values():
        assert s.frames.shape == (bq.Q + 1, a.size) and s.mismatch < 1e-12
        assert s.fine.shape == (qj.FINE * bq.Q + 1, a.size) and s.seconds > 0
    ring = qi.prepare_icon("ring", [_circle(0.4, 0.5 + 0.5j), _circle(0.2, 0.5 + 0.5j, -1)],
                           [False, True], (0, 0, 1, 1))
    oval = qi.prepare_icon("oval", [_circle(0.3, 0.4 + 0.5j) * (1 + 0.3j),
                                    _circle(0.1, 0.4 + 0.5j, -1)], [False, True], (0, 0, 1, 1))
    dots = qi.prepare_icon("dots", [_circle(0.2, 0.3 + 0.5j), _circle(0.15, 0.7 + 0.5j)],
                           [False, False], (0, 0, 1, 1))
    # every row on a pair whose contours pair up; linear where the hole has no partner
    # (auto's scoring is slow on a contour grown from a point: see the report)
    for end, rows, areas in ((oval, qf.ROWS, None), (dots, qf.ROWS[:1], 0.04 + 0.0225)):
        got = qf.compound_sequences(ring, end, bq.Q, repeats=1, rows=rows)
        assert list(got) == [label for label, _ in rows]
        for s in got.values():
            assert s.offsets[-1] == s.frames.shape[1] == s.fine.shape[1]
            assert s.mismatch < 1e-12
            # the keys are the two icons: the filled areas of frame 0 and Q
            reg = qj.regions(s.frames[[0, -1]], s.offsets)
            assert reg[0].area == pytest.approx(np.pi * (0.16 - 0.04), rel=1e-3)
            if areas is not None:
                assert reg[1].area == pytest.approx(np.pi * areas, rel=1e-3)


def test_prepare_icon_places_it_in_its_artboard():
    # a 24 × 24 artboard: the reader's y is the file's negated, the box's height is 1
    square = np.array([2 - 2j, 22 - 2j, 22 - 22j, 2 - 22j])
    icon = qi.prepare_icon("sq", [square], [False], (0, 0, 24, 24))
    z = icon.contours[0]
    assert z.size == qi.N and not icon.compound
    assert z.real.min() == pytest.approx(2 / 24) and z.real.max() == pytest.approx(22 / 24)
    assert z.imag.min() == pytest.approx(2 / 24) and z.imag.max() == pytest.approx(22 / 24)
    # contours that cross each other are refused
    assert qi.prepare_icon("x", [square, square + 5], [False, False], (0, 0, 24, 24)) is None


def test_page_units_round_trip_and_morph_paths_parse():
    z = _circle(0.3, 0.5 + 0.5j)
    np.testing.assert_allclose(qp.from_page(qp.to_page(z)), z, atol=1e-15)
    p = qp.to_page(z)
    assert p.imag.min() > 0 and p.imag.max() < qp.PAGE  # y down, inside the artboard
    # a MorphSVG-style string: straight cubics (control points at thirds), closed, twice
    def cubic_path(w):
        nxt = np.roll(w, -1)
        c1, c2 = w + (nxt - w) / 3, w + 2 * (nxt - w) / 3
        nums = " ".join(f"{u.real:.6f} {u.imag:.6f} {v.real:.6f} {v.imag:.6f} "
                        f"{e.real:.6f} {e.imag:.6f}" for u, v, e in zip(c1, c2, nxt, strict=True))
        return f"M{w[0].real:.6f} {w[0].imag:.6f} C{nums} z"

    d = cubic_path(p) + cubic_path(p[:64] + 10)
    contours, bend, gap = qp.parse_morph_path(d)
    assert [c.size for c in contours] == [256, 64]
    np.testing.assert_allclose(contours[0], p, atol=1e-6)
    assert bend < 1e-5 and gap == 0.0
    # FD Studio's reader of the same string puts its outline on those polygons
    assert qp.reader_check(d, contours) < 1e-5
    with pytest.raises(ValueError, match="not a MorphSVG path"):
        qp.parse_morph_path("M0 0 L1 1 z")


def test_judged_summary_and_table():
    free = qj.Judged(0, 0, 0, 0, 1.1, 0.06, 0.02, 0)
    fold = qj.Judged(0, 0, 3, 0, 2.5, 0.3, 0.2, 0)
    cross = qj.Judged(0, 2, 0, 9, 1.3, 0.07, 0.1, 0)
    results = [qt.Result("p1", False, "FD auto", free, 0.01, "polar"),
               qt.Result("p2", False, "FD auto", fold, 0.03, "cast"),
               qt.Result("p3", True, "FD auto", cross, 0.5, "linear")]
    (row,) = qt.summarise_judged(results)
    assert (row["single_frames_free"], row["single_path_free"]) == (2, 1)
    assert (row["compound_frames_free"], row["compound_path_free"]) == (0, 0)
    assert row["compound_path_between"] == 1 and row["compound_path_within"] == 0
    assert row["snaps_single"] == 1 and row["even_2x_single"] == 1
    assert row["evenness_single"] == pytest.approx(1.8)
    assert row["ms_compound"] == pytest.approx(500.0)
    (cells,) = qt.judged_display([row])
    assert cells["single crossing-free: frames"] == "2/2"
    assert cells["single: whole path"] == "1/2"
    assert cells["pairs where one step carries > 25 %"] == "1 of 2 single, 0 of 1 compound"
    details = qt.pair_details(results)
    assert "| p2 | fold |" in details and "| p3 | ✗ |" in details and "| p1 | ✓ |" in details


_JUDGED_PEERS = (bq.CACHE / "node_modules" / "gsap" / "package.json").exists()


@pytest.mark.skipif(shutil.which("node") is None or not _JUDGED_PEERS,
                    reason="needs node and the npm packages in benchmarks/.cache "
                           "(run the benchmark)")
def test_flubber_judged_morphs_single_and_compound():
    ring = [_circle(0.4, 0.5 + 0.5j), _circle(0.2, 0.5 + 0.5j, -1)]
    dots = [_circle(0.2, 0.3 + 0.5j), _circle(0.15, 0.7 + 0.5j), _circle(0.05, 0.7 + 0.5j, -1)]
    single = ([_circle(0.3, 0.5 + 0.5j)], [_circle(0.2, 0.4 + 0.5j)])
    times = np.arange(qj.FINE * bq.Q + 1) / (qj.FINE * bq.Q)
    got, version = qp.flubber_morphs([single, (ring, dots)], bq.CACHE / "node_modules",
                                     bq.Q, times, repeats=1)
    assert version
    (fine1, t1), (fine2, t2) = got
    assert t1 > 0 and t2 > 0 and len(fine1) == len(fine2) == times.size
    z, o = qj.layout_of(fine1)
    # one ring to one: its vertices blended linearly
    np.testing.assert_allclose(z[80], 0.5 * (z[0] + z[-1]), atol=1e-9)
    z, o = qj.layout_of(fine2)
    assert o.size - 1 == 3  # the hole separated into the second dot and its hole
    reg = qj.regions(z[[0, -1]], o)
    assert reg[0].area == pytest.approx(np.pi * (0.16 - 0.04), rel=1e-2)
    assert reg[1].area == pytest.approx(np.pi * (0.04 + 0.0225 - 0.0025), rel=1e-2)


@pytest.mark.slow  # starts Chromium (over 5 s on the 2-core machine)
@pytest.mark.skipif(qp.browser() is None or not _JUDGED_PEERS,
                    reason="needs chromium and the npm packages in benchmarks/.cache "
                           "(run the benchmark; .ci/run installs chromium)")
def test_gsap_morphs_in_chromium():
    ring = [_circle(0.4, 0.5 + 0.5j), _circle(0.2, 0.5 + 0.5j, -1)]
    disc = [_circle(0.3, 0.45 + 0.5j)]
    times = np.arange(qj.FINE * bq.Q + 1) / (qj.FINE * bq.Q)
    got, version, checks = qp.gsap_morphs([(ring, disc)], bq.CACHE / "node_modules", bq.Q,
                                          times, repeats=1)
    assert version.startswith("3.")
    ((fine, seconds),) = got
    assert seconds > 0 and len(fine) == times.size
    assert checks["bend"] < 1e-6 and checks["reader"] < 1e-6
    z, o = qj.layout_of(fine)
    assert o.size - 1 == 2  # the hole kept, collapsing into the disc at the end
    # type "linear": every anchor moves on a straight line at constant speed
    np.testing.assert_allclose(z[40], 0.75 * z[0] + 0.25 * z[-1], atol=1e-6)
    reg = qj.regions(z[[0, -1]], o)
    assert reg[0].area == pytest.approx(np.pi * (0.16 - 0.04), rel=1e-3)
    assert reg[1].area == pytest.approx(np.pi * 0.09, rel=1e-3)


@pytest.mark.parametrize("argv", [["--single", "-1"], ["--compound", "-2"],
                                  ["--single", "0", "--compound", "0"], ["--pairs", "0"]])
def test_command_line_refuses_bad_counts(argv, capsys):
    with pytest.raises(SystemExit) as exc:
        bq.main(argv)
    assert exc.value.code == 2
    assert "must be at least" in capsys.readouterr().err
