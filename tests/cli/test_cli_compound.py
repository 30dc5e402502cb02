"""Compound shapes, pins and keys on the command line (issues 12 §4, 13 §3)."""

from __future__ import annotations

import json

import numpy as np
import pytest

from fdstudio import core
from fdstudio import io as fio
from fdstudio.cli import load_compound, run_cli
from fdstudio.core.matched import settings_frames, split_clock
from fdstudio.io.vertex_data import read_layout, write_frames_npz


def ring() -> core.Shape:
    t = np.linspace(0, 2 * np.pi, 40, endpoint=False)
    return core.Shape([2 * np.exp(1j * t), 0.8 * np.exp(-1j * t) + 0.1])


@pytest.fixture
def ring_file(tmp_path):
    s = ring()
    p = tmp_path / "ring.npz"
    write_frames_npz(p, s.points[None], options={"offsets": s.offsets.tolist(),
                                                  "holes": list(s.holes)})
    return p


def test_read_layout_and_load_compound(ring_file):
    lay = read_layout(ring_file)
    np.testing.assert_array_equal(lay.offsets, [0, 40, 80])  # (None would fail here)
    assert lay.holes == (False, True)
    s = load_compound(str(ring_file))
    assert len(s) == 2 and s.holes == (False, True)
    np.testing.assert_array_equal(s.points, ring().points)


def test_info_compound(capsys, ring_file, run):
    code, out, err = run(capsys, "info", ring_file)
    assert (code, err) == (0, "")
    lines = out.splitlines()
    assert lines[1].split() == ["contours", "2"]
    assert lines[2].split() == ["holes", "1"]
    s = ring()
    a0, a1 = s.areas
    c0, c1 = lines[3].split(), lines[4].split()
    assert c0[:4] == ["contour", "0", "N", "40"] and c0[-1] == "outer"
    assert c1[:4] == ["contour", "1", "N", "40"] and c1[-1] == "hole"
    assert float(c0[6]) == pytest.approx(a0, rel=1e-5) and a0 > 0
    assert float(c1[6]) == pytest.approx(a1, rel=1e-5) and a1 < 0
    assert float(lines[5].split()[2]) == pytest.approx(a0 + a1, rel=1e-5)
    code, out, _ = run(capsys, "info", ring_file, "--json")
    doc = json.loads(out)
    assert (doc["contours"], doc["holes"]) == (2, 1)
    assert doc["filled_area"] == pytest.approx(s.filled_area, rel=1e-12)
    assert [c["hole"] for c in doc["contour_list"]] == [False, True]


def test_info_single_outline_has_one_contour(capsys, run):
    code, out, _ = run(capsys, "info", "star:5", "--json")
    doc = json.loads(out)
    assert (doc["contours"], doc["holes"]) == (1, 0)
    assert doc["filled_area"] == pytest.approx(doc["signed_area"], rel=1e-12)


@pytest.mark.parametrize("mode", ["linear", "hfs", "cast"])
def test_export_compound_matches_core(tmp_path, capsys, ring_file, mode, run):
    out = tmp_path / "o.npz"
    code, stdout, err = run(capsys, "export", "--start", ring_file, "--end", "circle",
                            "--mode", mode, "-Q", 6, "--points", 128, "-o", out)
    assert (code, err) == (0, ""), err
    assert stdout == f"wrote {out}: 7 frames of 128 vertices in 2 contours ({mode})\n"
    extra = {"nu": 6} if mode == "cast" else {}
    want = core.interpolate_shapes(ring(), core.Shape.single(fio.load_shape("circle")), 6,
                                   mode, total_points=128, **extra)
    with np.load(out, allow_pickle=False) as z:
        frames, descs, offsets, holes = z["frames"], z["descriptors"], z["offsets"], z["holes"]
        np.testing.assert_array_equal(z["keys"], [0, 6])
        k = z["k"]
    np.testing.assert_array_equal(frames, want.frames)
    np.testing.assert_array_equal(offsets, want.offsets)
    assert offsets[-1] == 128 and offsets.size == 3  # the budget is the total
    np.testing.assert_array_equal(holes, [False, True])
    for j in range(2):
        block = slice(offsets[j], offsets[j + 1])
        np.testing.assert_allclose(descs[:, block], core.descriptors(frames[:, block]),
                                   atol=1e-12)
        np.testing.assert_array_equal(k[block], core.frequencies(offsets[j + 1] - offsets[j]))


def test_compound_round_trip(tmp_path, capsys, ring_file, run):
    out = tmp_path / "o.npz"
    assert run(capsys, "export", "--start", ring_file, "--end", "star:5", "--mode", "hfs",
               "-Q", 4, "--points", 96, "-o", out)[0] == 0
    with np.load(out) as z:
        frames, offsets = z["frames"], z["offsets"]
    back = load_compound(f"{out}#0")
    assert len(back) == 2 and back.holes == (False, True)
    np.testing.assert_array_equal(back.points, frames[0])
    np.testing.assert_array_equal(back.offsets, offsets)
    # and it is a start shape again
    again = tmp_path / "again.npz"
    code, _, err = run(capsys, "export", "--start", f"{out}#0", "--end", ring_file, "--mode",
                       "linear", "-Q", 2, "-o", again)
    assert (code, err) == (0, "")
    with np.load(again) as z:
        np.testing.assert_array_equal(z["holes"], [False, True])


def test_single_exports_keep_their_arrays_with_a_layout(tmp_path, capsys, run):
    out = tmp_path / "s.npz"
    assert run(capsys, "export", "--start", "circle", "--end", "star:5", "--mode", "linear",
               "-Q", 3, "-o", out)[0] == 0
    with np.load(out) as z:
        assert z["frames"].shape == (4, 64)
        np.testing.assert_array_equal(z["offsets"], [0, 64])
        np.testing.assert_array_equal(z["holes"], [False])
        np.testing.assert_array_equal(z["k"], core.frequencies(64))


def test_compound_csv_and_json(tmp_path, capsys, ring_file, run):
    csv, js = tmp_path / "o.csv", tmp_path / "o.json"
    for p in (csv, js):
        assert run(capsys, "export", "--start", ring_file, "--end", "circle", "--mode",
                   "linear", "-Q", 2, "--points", 64, "-o", p)[0] == 0
    want = core.interpolate_shapes(ring(), core.Shape.single(fio.load_shape("circle")), 2,
                                   "linear", total_points=64)
    o = want.offsets
    lines = csv.read_text().splitlines()
    assert lines[0] == "frame,contour,vertex,x,y"
    rows = [r.split(",") for r in lines[1:]]
    assert len(rows) == 3 * 64
    expect = [(q, j, v) for q in range(3) for j in range(2) for v in range(o[j + 1] - o[j])]
    assert [(int(r[0]), int(r[1]), int(r[2])) for r in rows] == expect
    got = np.array([complex(float(r[3]), float(r[4])) for r in rows]).reshape(3, 64)
    np.testing.assert_array_equal(got, want.frames)
    doc = json.loads(js.read_text())
    assert doc["offsets"] == o.tolist() and doc["holes"] == [False, True]
    assert [c["hole"] for c in doc["contours"]] == [False, True]
    assert [c["offset"] for c in doc["contours"]] == [[int(o[0]), int(o[1])],
                                                      [int(o[1]), int(o[2])]]


def test_compound_animated_svg_has_its_hole(tmp_path, capsys, ring_file, run):
    out = tmp_path / "r.anim.svg"
    code, _, err = run(capsys, "export", "--start", ring_file, "--end", "circle", "--mode",
                       "linear", "-Q", 3, "-o", out)
    assert (code, err) == (0, "")
    text = out.read_text()
    # one path for the outer contour with its hole: two subpaths in its d
    d = text.split('<path d="', 1)[1].split('"', 1)[0]
    assert d.count("M") == 2


def test_compound_drawn_with_its_hole_in_image_formats(tmp_path, capsys, ring_file, run):
    from PIL import Image

    code, _, err = run(capsys, "export", "--start", ring_file, "--end", ring_file, "--mode",
                       "linear", "-Q", 1, "-O", "size=96", "-O", "fill=#ff0000",
                       "-O", "stroke=none", "-o", tmp_path / "r.png")
    assert code == 0, err
    img = np.asarray(Image.open(tmp_path / "r_0000.png").convert("RGB"))
    red = (img[..., 0] > 200) & (img[..., 1] < 80)
    ys, xs = np.nonzero(red)
    assert red.any() and not red[int(ys.mean()), int(xs.mean())]  # the hole stays empty


# -- pins -------------------------------------------------------------------------------


def test_pins_land_on_one_vertex(tmp_path, capsys, run):
    out = tmp_path / "p.npz"
    code, _, err = run(capsys, "export", "--start", "circle", "--end", "star:5", "--mode",
                       "linear", "-Q", 4, "--pin", "1,0:0,1", "--pin=-1,0:0,-1", "-o", out)
    assert (code, err) == (0, ""), err
    a = core.Shape.single(fio.load_shape("circle"))
    b = core.Shape.single(fio.load_shape("star:5"))
    pins = [((1, 0), (0, 1)), ((-1, 0), (0, -1))]
    want = core.interpolate_shapes(a, b, 4, "linear", pins=pins)
    with np.load(out) as z:
        frames = z["frames"]
        meta = json.loads(str(z["meta"]))
    np.testing.assert_array_equal(frames, want.frames)
    assert meta["pins"] == [[[1.0, 0.0], [0.0, 1.0]], [[-1.0, 0.0], [0.0, -1.0]]]
    # pin 0 is vertex 0 of both: the nearest outline points to (1, 0) and (0, 1)
    za, zb = fio.load_shape("circle"), fio.load_shape("star:5")
    assert abs(frames[0, 0] - 1) <= np.abs(za - 1).min() + 1e-9
    assert abs(frames[-1, 0] - 1j) <= np.abs(zb - 1j).min() + 1e-9


@pytest.mark.parametrize(("pin", "needle"), [
    ("1,0", "a pin is X0,Y0:X1,Y1"),
    ("1,0:0", "a pin is X0,Y0:X1,Y1"),
    ("a,b:c,d", "a pin is X0,Y0:X1,Y1"),
    ("1,0:0,1:2,2", "a pin is X0,Y0:X1,Y1"),
    ("nan,0:0,1", "a pin is X0,Y0:X1,Y1"),
])
def test_bad_pin_syntax(tmp_path, capsys, pin, needle, refuse):
    refuse(capsys, ["export", "--start", "circle", "--end", "star:5", "--mode", "linear",
                    "-Q", 4, f"--pin={pin}", "-o", tmp_path / "p.npz"], needle)


def test_crossed_pins_refused(tmp_path, capsys, refuse):
    refuse(capsys, ["export", "--start", "circle", "--end", "star:5", "--mode", "linear",
                    "-Q", 4, "--pin", "1,0:0,1", "--pin", "0,1:1,0", "--pin=-1,0:0,-1",
                    "-o", tmp_path / "p.npz"], "pins are crossed")
    assert not (tmp_path / "p.npz").exists()


def test_pins_need_one_segment(tmp_path, capsys, refuse):
    refuse(capsys, ["export", "--key", "circle", "--key", "heart", "--key", "star:5",
                    "--mode", "linear", "-Q", 4, "--pin", "1,0:0,1", "-o", tmp_path / "p.npz"],
           "--pin applies to an export of two shapes")


# -- keys -------------------------------------------------------------------------------


@pytest.mark.parametrize(("frames", "loop"), [("5", False), ("4,7", False), ("3,4,5", True)])
def test_keys_export(tmp_path, capsys, frames, loop, run):
    out = tmp_path / "k.npz"
    specs = ["circle", "star:5", "heart"]
    flags = ["--loop"] if loop else []
    code, stdout, err = run(capsys, "export", *[x for s in specs for x in ("--key", s)],
                            "--mode", "hfs", "--law", "linear", "-Q", frames, *flags, "-o", out)
    assert (code, err) == (0, ""), err
    counts = [int(q) for q in frames.split(",")]
    segs = 3 if loop else 2
    counts = counts * segs if len(counts) == 1 else counts
    key_frames = np.concatenate(([0], np.cumsum(counts)))
    keys = [core.Shape.single(fio.load_shape(s)) for s in specs]
    want, kf, offsets, holes = core.interpolate_keys(
        keys, key_frames, {"mode": "hfs", "law": "linear", "ratio": 3.0,
                           "translation": "law", "order": "high-first", "alpha": "complex"},
        loop=loop)
    with np.load(out) as z:
        got, stored_keys = z["frames"], z["keys"]
    np.testing.assert_array_equal(got, want)
    np.testing.assert_array_equal(stored_keys, key_frames)
    # the frames at the key indices are the matched keys exactly
    chain = core.match_chain(keys, loop=loop)
    for i, f in enumerate(stored_keys[: len(specs)]):
        np.testing.assert_array_equal(got[f], chain.key_points(i))
    if loop:
        np.testing.assert_array_equal(got[stored_keys[-1]], chain.key_points(0))
    assert f"{len(key_frames)} keys" in stdout


def test_two_keys_equal_start_end(tmp_path, capsys, run):
    a, b = tmp_path / "a.npz", tmp_path / "b.npz"
    run(capsys, "export", "--key", "fig1c", "--key", "star:5", "--mode", "hfs", "-Q", 9, "-o", a)
    run(capsys, "export", "--start", "fig1c", "--end", "star:5", "--mode", "hfs", "-Q", 9,
        "-o", b)
    with np.load(a) as za, np.load(b) as zb:
        np.testing.assert_array_equal(za["frames"], zb["frames"])
        np.testing.assert_array_equal(za["keys"], [0, 9])


def test_keys_auto_reports_per_segment(tmp_path, capsys, run):
    out = tmp_path / "k.npz"
    code, stdout, err = run(capsys, "export", "--key", "circle", "--key", "star:5", "--key",
                            "heart", "--mode", "auto", "-Q", 6, "-o", out)
    assert (code, err) == (0, ""), err
    chosen = json.loads(stdout.splitlines()[0][len("auto chose "):])
    with np.load(out) as z:
        assert json.loads(str(z["settings"])) == chosen
        frames, kf = z["frames"], z["keys"]
    assert len(chosen) == 2 and all(len(seg) == 1 for seg in chosen)
    keys = [core.Shape.single(fio.load_shape(s)) for s in ("circle", "star:5", "heart")]
    chain = core.match_chain(keys)
    for i in range(2):
        settings = dict(chosen[i][0])
        mode = settings.pop("mode")
        pair = chain.pair(i)
        seg = core.interpolate(pair.z0[0], pair.zq[0], 6, mode, **settings)
        np.testing.assert_array_equal(frames[kf[i]: kf[i + 1] + 1], seg)


@pytest.mark.parametrize(("args", "needle"), [
    (["--key", "circle"], "--key needs two or more shapes"),
    (["--key", "circle", "--key", "heart", "--start", "star:5"], "not both"),
    (["--key", "circle", "--key", "heart", "--key", "star:5", "-Q", "3,4,5"],
     "--frames gives 3 counts, but there are 2 segments"),
    (["--start", "circle", "--end", "heart", "-Q", "3,4"],
     "--frames gives 2 counts, but there is 1 segment"),
    (["--key", "circle", "--key", "heart", "-Q", "3,x"], "--frames must be a whole number"),
    (["--key", "circle", "--key", "heart", "-Q", "3,0"], "--frames must be at least 1"),
])
def test_key_refusals(tmp_path, capsys, args, needle, refuse):
    if "-Q" not in args:
        args = [*args, "-Q", "4"]
    refuse(capsys, ["export", *args, "--mode", "linear", "-o", tmp_path / "k.npz"], needle)
    assert not (tmp_path / "k.npz").exists()


def test_a_contour_shrunk_to_a_point_is_left_out(tmp_path, capsys, ring_file, run, refuse):
    out = tmp_path / "o.npz"
    # the ring's hole has no partner in a disc: it shrinks to a point at the last frame
    assert run(capsys, "export", "--start", ring_file, "--end", "circle", "--mode", "linear",
               "-Q", 3, "-o", out)[0] == 0
    first, last = load_compound(f"{out}#0"), load_compound(f"{out}#-1")
    assert len(first) == 2 and len(last) == 1 and last.holes == (False,)
    refuse(capsys, ["info", f"{out}#9"], "frame 9 does not exist (the file has frames 0 to 3)")
    refuse(capsys, ["info", f"{out}#x"], "'#x' is not a frame number")


def test_info_points_refused_for_compound(capsys, ring_file, refuse):
    refuse(capsys, ["info", ring_file, "--points", 64], "--points resamples one outline")


def test_help_names_the_new_options(capsys):
    assert run_cli(["export", "--help"]) == 0
    text = capsys.readouterr().out
    for needle in ("--key SHAPE", "--loop", "--pin X0,Y0:X1,Y1", "--vary-nu",
                   "Q1,Q2,… one per segment", "total budget", "--pin=-1,0:0,1",
                   "compound shapes (several contours, holes) are written by every format"):
        assert needle in " ".join(text.split()) or needle in text, needle
    assert run_cli(["render", "--help"]) == 0
    text = capsys.readouterr().out
    assert "example:NAME" in text and "fig3-casting" in text
    assert run_cli(["--help"]) == 0
    assert "render" in capsys.readouterr().out


def test_compound_auto_settings_reproduce_each_pair(tmp_path, capsys, ring_file, run):
    out = tmp_path / "a.npz"
    code, stdout, err = run(capsys, "export", "--start", ring_file, "--end", "star:5",
                            "--mode", "auto", "-Q", 6, "--points", 96, "-o", out)
    assert (code, err) == (0, ""), err
    with np.load(out) as z:
        frames, offsets = z["frames"], z["offsets"]
        chosen = json.loads(str(z["settings"]))
    assert chosen == json.loads(stdout.splitlines()[0][len("auto chose "):])
    assert len(chosen) == 1 and len(chosen[0]) == offsets.size - 1  # one segment, per pair
    matched = core.match_shapes(ring(), core.Shape.single(fio.load_shape("star:5")), 96)
    # the settings give the frames (a compound choice's clock and area are the whole
    # shape's, docs/math.md §21), and on the paper's clock each pair is interpolate()'s
    np.testing.assert_array_equal(frames, settings_frames(matched, 6, chosen[0]))
    per = split_clock(chosen[0])[0]
    paper = settings_frames(matched, 6, per)
    for j, settings in enumerate(per):
        settings = dict(settings)
        mode = settings.pop("mode")
        want = core.interpolate(matched.z0[j], matched.zq[j], 6, mode, **settings)
        np.testing.assert_array_equal(paper[:, offsets[j]:offsets[j + 1]], want)


def test_pair_refuses_compound_shapes(tmp_path, capsys, ring_file, refuse):
    refuse(capsys, ["pair", "--start", ring_file, "--end", "circle", "-o",
                    tmp_path / "p.pair.npz"], "has 2 contours; 'fdstudio pair' writes two")


# -- real compound inputs (fdstudio.io.shapes.load_compound) -----------------------------


def test_glyph_b_info_and_units(capsys, run):
    code, out, _ = run(capsys, "info", "glyph:B", "--json")
    doc = json.loads(out)
    assert (doc["contours"], doc["holes"]) == (3, 2)
    areas = [c["signed_area"] for c in doc["contour_list"]]
    holes = [c["hole"] for c in doc["contour_list"]]
    assert all((a < 0) == h for a, h in zip(areas, holes, strict=True))
    assert doc["filled_area"] == pytest.approx(sum(areas), rel=1e-12)
    assert 0 < doc["filled_area"] < sum(a for a in areas if a > 0)
    code, out, _ = run(capsys, "info", "glyph:B", "--json", "--keep-units")
    kept = json.loads(out)
    assert kept["contours"] == 3
    # the same drawing in glyph pixels: every area scaled by one factor
    ratio = np.array([c["signed_area"] for c in kept["contour_list"]]) / np.array(areas)
    assert ratio.min() > 100 and np.ptp(ratio) < 1e-6 * ratio.mean()


def test_glyph_b_to_8_round_trips_and_draws_its_holes(tmp_path, capsys, run):
    npz, svg = tmp_path / "b8.npz", tmp_path / "b8.anim.svg"
    for out in (npz, svg):
        code, _, err = run(capsys, "export", "--start", "glyph:B", "--end", "glyph:8", "--mode",
                           "hfs", "-Q", 6, "--points", 240, "-o", out)
        assert (code, err) == (0, ""), err
    want = core.interpolate_shapes(load_compound("glyph:B"), load_compound("glyph:8"),
                                   6, "hfs", total_points=240)
    with np.load(npz) as z:
        np.testing.assert_array_equal(z["frames"], want.frames)
        np.testing.assert_array_equal(z["offsets"], want.offsets)
        assert z["holes"].tolist() == list(want.holes) and sum(want.holes) == 2
    # the glyph's holes come before its outer contour: the animated SVG still fills the
    # outer with both holes in one path (three subpaths), not the holes on their own
    assert want.holes[0]
    text = svg.read_text()
    assert text.count("<path") == 1
    d = text.split('<path d="', 1)[1].split('"', 1)[0]
    assert d.count("M") == 3


def test_a_pin_goes_to_the_contour_pair_that_holds_it(tmp_path, capsys, ring_file, run):
    out = tmp_path / "p.npz"
    # the ring into itself turned: a pin on the hole (radius 0.8 around 0.1) only
    code, _, err = run(capsys, "export", "--start", ring_file, "--end", ring_file, "--mode",
                       "linear", "-Q", 4, "--pin=-0.7,0:0.1,0.8", "-o", out)
    assert (code, err) == (0, ""), err
    with np.load(out) as z:
        frames, o = z["frames"], z["offsets"]
    want = core.interpolate_shapes(ring(), ring(), 4, "linear", pins=[((-0.7, 0), (0.1, 0.8))])
    np.testing.assert_array_equal(frames, want.frames)
    j = 1  # the hole: its vertex 0 is the pin on both ends, snapped onto its outline
    assert abs(frames[0, o[j]] - (-0.7)) < 0.05
    assert abs(frames[-1, o[j]] - (0.1 + 0.8j)) < 0.05
    # the outer contour is not pinned: its start vertex stays where alignment put it
    assert abs(frames[0, 0] - 2) < 1e-9


def test_a_pin_on_a_contour_without_partner_is_refused(tmp_path, capsys, ring_file, refuse):
    refuse(capsys, ["export", "--start", ring_file, "--end", "circle", "--mode", "linear",
                    "-Q", 4, "--pin=-0.7,0:0,0.1", "-o", tmp_path / "p.npz"],
           "which has no partner")
