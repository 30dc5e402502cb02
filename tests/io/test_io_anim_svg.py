"""The animated-SVG writer (``OUT.anim.svg``): structure, geometry, options, errors.

The browser half (Chromium plays it, compared with the PNG export) is in
test_io_browser.py.
"""

from __future__ import annotations

import re
import xml.etree.ElementTree as ET

import numpy as np
import pytest

from fdstudio import core
from fdstudio.io import anim_svg
from fdstudio.io.export import ExportError

SVG = "{http://www.w3.org/2000/svg}"


def star_heart(q: int = 12) -> np.ndarray:
    a, b = core.match_pair(core.preset("star:5"), core.preset("heart"))
    return core.interpolate(a, b, q, "hfs")


def squares() -> np.ndarray:
    """Three frames of an axis-aligned square growing from side 2 to side 4 (centre 0)."""
    unit = np.array([1 + 1j, -1 + 1j, -1 - 1j, 1 - 1j])
    return np.stack([unit * s for s in (1.0, 1.5, 2.0)])


def expected_pixels(z: np.ndarray, all_frames: np.ndarray, w: int, h: int, m: float):
    """The PNG export's mapping worked out by hand: fit the bounding box of all frames,
    equal scale, centred, y up."""
    x0, x1 = all_frames.real.min(), all_frames.real.max()
    y0, y1 = all_frames.imag.min(), all_frames.imag.max()
    s = min((w - 2 * m) / (x1 - x0), (h - 2 * m) / (y1 - y0))
    px = w / 2 + s * (z.real - (x0 + x1) / 2)
    py = h / 2 - s * (z.imag - (y0 + y1) / 2)
    return np.column_stack([px, py])


def parse_d(d: str) -> list[np.ndarray]:
    """Contours of ``M x,y x,y … Z…`` as (n, 2) arrays."""
    out = []
    for part in re.findall(r"M([^MZ]*)Z", d):
        out.append(np.array([[float(v) for v in p.split(",")] for p in part.split()]))
    return out


def animations(text: str):
    root = ET.fromstring(text.encode())
    return root, root.findall(f"{SVG}path")


def test_one_path_with_discrete_frames_at_the_png_pixels():
    z = squares()
    text = anim_svg.build_anim_svg(z, {"width": 200, "height": 100, "margin": 10, "fps": 4})
    root, paths = animations(text)
    assert root.get("width") == "200" and root.get("viewBox") == "0 0 200 100"
    assert len(paths) == 1
    anim = paths[0].find(f"{SVG}animate")
    assert anim.get("attributeName") == "d"
    assert anim.get("calcMode") == "discrete"
    assert anim.get("repeatCount") == "indefinite"
    assert anim.get("dur") == "0.75s"  # 3 frames at 4 fps, each held 1/4 s
    assert anim.get("keyTimes") == "0;0.333333;0.666667"
    values = anim.get("values").split(";")
    assert len(values) == 3
    assert paths[0].get("d") == values[0]  # no SMIL: the first frame
    for k, d in enumerate(values):
        (pts,) = parse_d(d)
        assert np.abs(pts - expected_pixels(z[k], z, 200, 100, 10)).max() <= 0.05
    # the last frame fills the height between the margins: 10 … 90
    last = parse_d(values[-1])[0]
    assert last[:, 1].min() == 10 and last[:, 1].max() == 90


def test_drawing_options_are_the_png_exports():
    text = anim_svg.build_anim_svg(squares(), {"size": 64, "fill": "#ff000080",
                                               "stroke": "navy", "stroke_width": 3,
                                               "background": "none"})
    root, (path,) = animations(text)
    assert root.find(f"{SVG}rect") is None  # transparent
    assert path.get("fill") == "#ff0000" and path.get("fill-opacity") == "0.502"
    assert path.get("stroke") == "#000080" and path.get("stroke-width") == "3"
    assert path.get("stroke-linejoin") == "miter" and path.get("stroke-miterlimit") == "4"
    assert path.get("fill-rule") == "nonzero"
    root, _ = animations(anim_svg.build_anim_svg(squares(), {"size": 64}))
    assert root.find(f"{SVG}rect").get("fill") == "#ffffff"


def test_default_margin_and_size_are_the_png_exports():
    z = squares()
    _, (path,) = animations(anim_svg.build_anim_svg(z, {}))
    pts = parse_d(path.find(f"{SVG}animate").get("values").split(";")[-1])[0]
    assert pts[:, 0].min() == 24 and pts[:, 0].max() == 776  # 3 % of 800


def test_linear_calc_reaches_frame_k_at_k_over_fps():
    text = anim_svg.build_anim_svg(squares(), {"calc": "linear", "fps": 10})
    anim = animations(text)[1][0].find(f"{SVG}animate")
    assert anim.get("calcMode") == "linear"
    assert anim.get("keyTimes") == "0;0.5;1"
    assert anim.get("dur") == "0.2s"
    # every frame has the same commands, so SMIL can interpolate them
    commands = {re.sub(r"[-0-9.,]+", "#", v) for v in anim.get("values").split(";")}
    assert len(commands) == 1


def test_play_once_holds_the_last_frame():
    anim = animations(anim_svg.build_anim_svg(squares(), {"loop": False}))[1][0][0]
    assert anim.get("repeatCount") == "1" and anim.get("fill") == "freeze"


def test_frame_range_and_single_frame():
    z = star_heart(12)
    anim = animations(anim_svg.build_anim_svg(z, {"first": 2, "last": 10, "step": 4}))[1][0][0]
    assert len(anim.get("values").split(";")) == 3  # frames 2, 6, 10
    _, (path,) = animations(anim_svg.build_anim_svg(z, {"first": 3, "last": 3}))
    assert path.find(f"{SVG}animate") is None and len(parse_d(path.get("d"))[0]) == z.shape[1]


def test_compound_layout_one_path_per_group_holes_inside():
    outer = np.exp(2j * np.pi * np.arange(8) / 8) * 2
    hole = np.exp(-2j * np.pi * np.arange(6) / 6) * 0.5  # clockwise
    other = outer / 2 + 6
    frame = np.concatenate([outer, hole, other])
    z = np.stack([frame, frame * 1.1])
    text = anim_svg.build_anim_svg(z, {"offsets": [0, 8, 14, 22],
                                       "holes": [False, True, False]})
    _, paths = animations(text)
    assert len(paths) == 2
    first = [parse_d(v) for v in paths[0][0].get("values").split(";")]
    assert [len(c) for c in first[0]] == [8, 6]
    assert [len(c) for c in parse_d(paths[1].get("d"))] == [8]


def test_precision_compact_numbers():
    z = star_heart(12)
    exact = anim_svg.build_anim_svg(z, {"size": 256, "precision": 3})
    default = anim_svg.build_anim_svg(z, {"size": 256})
    coarse = anim_svg.build_anim_svg(z, {"size": 256, "precision": 0})
    assert len(coarse) < len(default) < len(exact)
    values = animations(default)[1][0][0].get("values")
    numbers = re.findall(r"-?\d+(?:\.\d+)?", values)
    assert all(len(n.partition(".")[2]) <= 1 for n in numbers)
    assert not re.search(r"-0[ ,;Z]|\.\d*0[ ,;Z]", values)  # no -0, no trailing zeros
    # the 13-frame star → heart at 256 px: a few tens of kB at most (measured 10.2 kB)
    assert len(default.encode()) < 30_000


@pytest.mark.parametrize("options, message", [
    ({"calc": "cubic"}, "calc"),
    ({"loop": "yes"}, "loop"),
    ({"precision": 9}, "precision"),
    ({"precision": 1.5}, "precision"),
    ({"offsets": [0, 10]}, "offsets"),
    ({"offsets": [0, 2, 64]}, "at least 3"),
    ({"offsets": [0, 32, 64], "holes": [True]}, "holes"),
    ({"size": 0}, "between 1 and 16384"),
    ({"fill": "nocolour"}, "colour"),
    ({"first": 40}, "outside"),
])
def test_bad_options_one_clear_error(options, message, tmp_path):
    with pytest.raises(ExportError, match=message):
        anim_svg.write_anim_svg(tmp_path / "x.anim.svg", star_heart(12), None, options)
    assert list(tmp_path.iterdir()) == []


def test_writer_takes_cli_options_and_writes_atomically(tmp_path):
    out = tmp_path / "m.anim.svg"
    anim_svg.write_anim_svg(out, star_heart(4), None,
                            {"mode": "hfs", "writer_options": {"size": 128, "fps": 24}})
    root, (path,) = animations(out.read_text())
    assert root.get("width") == "128"
    assert path[0].get("dur") == f"{5 / 24:.6g}s"
    assert [p.name for p in tmp_path.iterdir()] == ["m.anim.svg"]


def test_options_table():
    names = [o.name for o in anim_svg.OPTIONS]
    for name in ("size", "margin", "fill", "stroke", "stroke_width", "background", "fps",
                 "precision", "calc", "offsets", "holes"):
        assert name in names
    assert all(o.help and o.type for o in anim_svg.OPTIONS)
