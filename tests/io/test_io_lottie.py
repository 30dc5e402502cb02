"""The Lottie writer (``OUT.lottie.json``): valid against the Lottie specification's
schema, read back by the ``lottie`` package, geometry at the PNG export's pixels.

lottie-web playing it in Chromium is in test_io_browser.py.
"""

from __future__ import annotations

import json

import numpy as np
import pytest

from fdstudio import core
from fdstudio.io import lottie as lottie_writer
from fdstudio.io.export import ExportError


def star_heart(q: int = 12) -> np.ndarray:
    a, b = core.match_pair(core.preset("star:5"), core.preset("heart"))
    return core.interpolate(a, b, q, "hfs")


def squares() -> np.ndarray:
    unit = np.array([1 + 1j, -1 + 1j, -1 - 1j, 1 - 1j])
    return np.stack([unit * s for s in (1.0, 1.5, 2.0)])


def expected_pixels(z, all_frames, w, h, m):
    """The PNG export's mapping worked out by hand (bounding box of all frames)."""
    x0, x1 = all_frames.real.min(), all_frames.real.max()
    y0, y1 = all_frames.imag.min(), all_frames.imag.max()
    s = min((w - 2 * m) / (x1 - x0), (h - 2 * m) / (y1 - y0))
    return np.column_stack([w / 2 + s * (z.real - (x0 + x1) / 2),
                            h / 2 - s * (z.imag - (y0 + y1) / 2)])


@pytest.fixture(scope="module")
def validator():
    jsonschema = pytest.importorskip("jsonschema")
    specs = pytest.importorskip("lottie_specs", reason="lottie-specs (test extra) is missing")
    schema = specs.load_specs()
    return jsonschema.validators.validator_for(schema)(schema)


def errors(validator, doc) -> list[str]:
    return [f"{e.json_path}: {e.message[:200]}" for e in validator.iter_errors(doc)]


@pytest.mark.parametrize("options", [
    {"size": 256, "fill": "#4682b4"},
    {"size": 64, "background": "none", "stroke": "none", "fill": "red"},
    {"width": 300, "height": 200, "stroke_width": 0, "fill_rule": "evenodd", "fps": 30},
    {"first": 4, "last": 4},
])
def test_valid_against_the_lottie_schema(validator, options):
    doc = lottie_writer.build_lottie(star_heart(), options)
    assert errors(validator, doc) == []


def test_schema_check_is_not_vacuous(validator):
    doc = lottie_writer.build_lottie(squares(), {})
    bad = json.loads(json.dumps(doc))
    del bad["w"]
    assert errors(validator, bad)
    bad = json.loads(json.dumps(doc))
    bad["layers"][0]["shapes"][0]["it"][0]["ks"]["k"][0]["s"] = "not a path"
    assert errors(validator, bad)


def test_timing_and_size():
    doc = lottie_writer.build_lottie(star_heart(12), {"width": 320, "height": 240, "fps": 8})
    assert (doc["fr"], doc["ip"], doc["op"], doc["w"], doc["h"]) == (8, 0, 13, 320, 240)
    assert all(layer["ip"] == 0 and layer["op"] == 13 for layer in doc["layers"])


def test_held_keyframes_at_the_png_pixels():
    z = squares()
    doc = lottie_writer.build_lottie(z, {"width": 200, "height": 100, "margin": 10})
    (group,) = doc["layers"][0]["shapes"]
    path = group["it"][0]
    assert path["ty"] == "sh" and path["ks"]["a"] == 1
    keys = path["ks"]["k"]
    assert [k["t"] for k in keys] == [0, 1, 2]
    assert all(k["h"] == 1 for k in keys)
    for q, key in enumerate(keys):
        (bez,) = key["s"]
        assert bez["c"] is True and len(bez["v"]) == 4
        assert np.abs(np.array(bez["v"]) - expected_pixels(z[q], z, 200, 100, 10)).max() <= 0.05
        assert np.all(np.array(bez["i"]) == 0) and np.all(np.array(bez["o"]) == 0)


def test_paints_follow_the_drawing_options():
    doc = lottie_writer.build_lottie(squares(), {"fill": "#ff000080", "stroke": "#00ff00",
                                                 "stroke_width": 3})
    items = doc["layers"][0]["shapes"][0]["it"]
    kinds = [i["ty"] for i in items]
    assert kinds == ["sh", "st", "fl", "tr"]  # stroke above fill, as the PNG export paints
    stroke, fill = items[1], items[2]
    assert stroke["c"]["k"] == [0, 1, 0, 1] and stroke["w"]["k"] == 3
    assert (stroke["lc"], stroke["lj"], stroke["ml"]) == (1, 1, 4)  # butt, miter, SVG's 4
    assert fill["c"]["k"] == [1, 0, 0, 1] and fill["o"]["k"] == pytest.approx(50.2, abs=0.01)
    assert fill["r"] == 1  # nonzero
    # background: a full-size white rectangle in the bottom layer
    bg = doc["layers"][-1]["shapes"][0]["it"]
    assert bg[0]["ty"] == "rc" and bg[0]["s"]["k"] == [800, 800]
    assert bg[1]["c"]["k"] == [1, 1, 1, 1]
    doc = lottie_writer.build_lottie(squares(), {"background": "none", "stroke": "none"})
    assert len(doc["layers"]) == 1
    assert [i["ty"] for i in doc["layers"][0]["shapes"][0]["it"]] == ["sh", "tr"]


def test_compound_groups_share_one_fill(validator):
    outer = np.exp(2j * np.pi * np.arange(8) / 8) * 2
    hole = np.exp(-2j * np.pi * np.arange(6) / 6) * 0.5
    frame = np.concatenate([outer, hole, outer / 2 + 6])
    z = np.stack([frame, frame * 1.1])
    doc = lottie_writer.build_lottie(z, {"offsets": [0, 8, 14, 22],
                                         "holes": [False, True, False], "fill": "black"})
    groups = doc["layers"][0]["shapes"]
    assert len(groups) == 2
    assert [i["ty"] for i in groups[0]["it"]] == ["sh", "sh", "st", "fl", "tr"]
    assert len(groups[0]["it"][1]["ks"]["k"][0]["s"][0]["v"]) == 6
    assert errors(validator, doc) == []


def test_read_back_by_the_lottie_package(tmp_path):
    lottie = pytest.importorskip("lottie", reason="the lottie package (test extra) is missing")
    from lottie.objects import Animation

    z = star_heart(12)
    out = tmp_path / "m.lottie.json"
    lottie_writer.write_lottie(out, z, None, {"writer_options": {"size": 256,
                                                                 "fill": "#4682b4"}})
    anim = Animation.load(json.loads(out.read_text()))
    assert (anim.frame_rate, anim.in_point, anim.out_point) == (12, 0, 13)
    assert (anim.width, anim.height) == (256, 256)
    path = anim.layers[0].shapes[0].shapes[0]
    assert isinstance(path, lottie.objects.shapes.Path)
    assert len(path.shape.keyframes) == 13 and all(k.hold for k in path.shape.keyframes)
    # frame 7 read back by the package is frame 7's vertices, to the precision (0.05 px);
    # its value held through frame 7 (the package itself takes t = 7 for the hold of the
    # keyframe before, so sample inside the frame; lottie-web's frame 7 is in the
    # browser test)
    for bez in (path.shape.keyframes[7].start, path.shape.get_value(7.5)):
        got = np.array([[v.x, v.y] for v in bez.vertices])
        assert np.abs(got - expected_pixels(z[7], z, 256, 256, 8)).max() <= 0.05


def test_size_of_the_star_heart_file():
    # measured: 22.7 kB for 13 frames of 64 vertices at 256 px (precision 1)
    text = lottie_writer.lottie_text(star_heart(12), {"size": 256, "fill": "#4682b4"})
    assert len(text.encode()) < 40_000
    assert ".0," not in text and ".0]" not in text  # whole numbers written as ints


@pytest.mark.parametrize("options, message", [
    ({"precision": -1}, "precision"),
    ({"offsets": [0, 64], "holes": [True, False]}, "holes"),
    ({"stroke_width": -2}, "stroke width"),
    ({"fps": 0}, "fps"),
])
def test_bad_options(options, message, tmp_path):
    with pytest.raises(ExportError, match=message):
        lottie_writer.write_lottie(tmp_path / "x.lottie.json", star_heart(4), None, options)
    assert list(tmp_path.iterdir()) == []


def test_bad_frames():
    with pytest.raises(ExportError, match="non-finite"):
        lottie_writer.build_lottie(np.full((2, 5), np.nan + 0j))
    with pytest.raises(ExportError, match="shape"):
        lottie_writer.build_lottie(np.zeros(5, complex))
