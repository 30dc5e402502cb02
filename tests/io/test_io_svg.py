"""SVG import: every shape and path command, transforms, picking, orientation, safety."""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np
import pytest

from fdstudio import core
from fdstudio.io import limits, svg
from fdstudio.io.points import InputError
from fdstudio.io.svg import SvgError, load_svg, read_svg_outlines

DATA = Path(__file__).resolve().parent.parent / "data"
VALID = DATA / "valid"
NS = 'xmlns="http://www.w3.org/2000/svg"'


def _svg(body: str, attrs: str = "") -> bytes:
    return f"<svg {NS} {attrs}>{body}</svg>".encode()


def _area(body: str) -> float:
    (o,) = read_svg_outlines(_svg(body))
    return o.area


@pytest.mark.parametrize(
    ("body", "area"),
    [
        ('<rect x="1" y="2" width="10" height="4"/>', -40.0),
        ('<circle cx="5" cy="5" r="3"/>', -np.pi * 9),
        ('<ellipse cx="5" cy="5" rx="4" ry="2"/>', -np.pi * 8),
        ('<polygon points="0,0 10,0 10,10"/>', -50.0),
        ('<polyline points="0,0 10,0 10,10 0,0"/>', -50.0),
        ('<path d="M0 0 H10 V10 Z"/>', -50.0),
        ('<path d="m0 0 h10 v10 z"/>', -50.0),
        # a half-disc: a line and an arc, radius 5
        ('<path d="M0 0 L10 0 A5 5 0 0 1 0 0 Z"/>', -np.pi * 25 / 2),
        # a quadratic and a cubic closing shapes (area by Green's theorem)
        ('<path d="M0 0 L10 0 Q5 10 0 0 Z"/>', -10 * 10 * 2 / 3 / 2),
        ('<path d="M0 0 L10 0 C10 10 0 10 0 0 Z"/>', -60.0),  # 3/5 of the box
        ('<path d="M0 0 L10 0 C10 10 0 10 0 0 Z" transform="scale(2 3)"/>', -360.0),
        ('<g transform="translate(5 5) rotate(30)"><rect width="4" height="5"/></g>', -20.0),
    ],
)
def test_shapes_and_commands_give_exact_areas(body, area):
    assert _area(body) == pytest.approx(area, rel=2e-3)


def test_smooth_commands_and_rounded_rect_are_read():
    a = _area('<path d="M0 0 C 0 -5 10 -5 10 0 S 0 5 0 0 Z"/>')
    b = _area('<path d="M0 0 Q 5 -6 10 0 T 0 0 Z"/>')
    r = _area('<rect width="10" height="10" rx="2"/>')
    assert a != 0 and b != 0
    assert r == pytest.approx(-(100 - (4 - np.pi) * 4), rel=1e-3)


def test_y_axis_flipped_and_direction_seen_on_screen_kept():
    # drawn right then down on screen: clockwise to the eye, so clockwise here
    (cw,) = read_svg_outlines(VALID / "square_cw.svg")
    (ccw,) = read_svg_outlines(VALID / "square_ccw.svg")
    assert cw.orientation == -1 and cw.direction == "clockwise"
    assert ccw.orientation == 1
    # y up: the point drawn at the top of the picture (y = 0 in SVG) has the largest y
    (tri,) = read_svg_outlines(_svg('<polygon points="0,10 10,10 5,0"/>'))
    top = tri.points[np.argmax(tri.points.imag)]
    assert top.real == pytest.approx(5.0)


def test_every_closed_outline_in_document_order_largest_by_default():
    outlines = read_svg_outlines(VALID / "shapes.svg")
    labels = [o.label for o in outlines]
    assert labels[0].startswith("#0: path #big")
    assert any("rect" in s for s in labels) and any("circle" in s for s in labels)
    assert any("ellipse" in s for s in labels) and any("polygon" in s for s in labels)
    assert any("#tri" in s for s in labels)  # <use> is expanded
    assert sum("polyline" in s for s in labels) == 1  # the open stroke polyline is skipped
    assert all("line" != s.split(": ")[1] for s in labels)
    # display:none hides the huge circle
    largest = max(outlines, key=lambda o: abs(o.area))
    assert largest is outlines[0]
    z = load_svg(VALID / "shapes.svg", 64, normalize=False)
    ref = core.resample(core.clean(outlines[0].points), 64)
    np.testing.assert_allclose(z, ref)


def test_index_picks_an_outline_and_bad_index_is_clear():
    ring = read_svg_outlines(VALID / "ring.svg")
    assert len(ring) == 2
    outer = load_svg(VALID / "ring.svg", 64, normalize=False)
    inner = load_svg(VALID / "ring.svg", 64, index=1, normalize=False)
    assert abs(core.signed_area(outer)) > abs(core.signed_area(inner))
    with pytest.raises(SvgError, match=r"no outline #2; the file has 2 \(#0-#1\)"):
        load_svg(VALID / "ring.svg", index=2)


def test_resampled_to_n_by_arc_length_and_normalised():
    z = load_svg(VALID / "shapes.svg", 200)
    assert z.size == 200 and z.dtype == complex
    steps = np.abs(np.diff(np.append(z, z[0])))
    assert steps.std() / steps.mean() < 0.05  # equal arc length (chords of a curved path)
    assert np.abs(z).max() == pytest.approx(1.0, rel=0.02)
    assert abs(z.mean()) < 1e-12
    assert load_svg(VALID / "shapes.svg").size == limits.DEFAULT_IMPORT_N


def test_filled_open_subpaths_are_closed_implicitly():
    # SVG fills an open subpath as if closed: a filled path or polyline without Z is an
    # outline (Material Design Icons' octagon.svg ends without Z); a stroke is not
    (tri,) = read_svg_outlines(_svg('<path d="M0 0 L10 0 L10 10"/>'))
    assert abs(tri.area) == pytest.approx(50.0) and tri.filled
    (poly,) = read_svg_outlines(_svg('<polyline points="0,0 10,0 10,10" fill="red"/>'
                                     '<polyline points="0,0 5,5 9,0" fill="none"/>'))
    assert abs(poly.area) == pytest.approx(50.0)


def test_units_and_viewbox_transforms_apply():
    a = read_svg_outlines(_svg('<rect width="10" height="10"/>', 'width="20" height="20" '
                                                                 'viewBox="0 0 10 10"'))[0]
    assert a.area == pytest.approx(-400.0)


def test_errors_are_svg_errors_and_input_errors():
    assert issubclass(SvgError, InputError) and issubclass(SvgError, ValueError)
    with pytest.raises(SvgError, match="are open"):
        read_svg_outlines(_svg('<path fill="none" stroke="red" d="M0 0 L1 1 L2 0"/>'))
    with pytest.raises(SvgError, match="no closed outline found"):
        read_svg_outlines(_svg("<text>hi</text>"))
    with pytest.raises(SvgError, match="no such file"):
        read_svg_outlines(DATA / "does-not-exist.svg")
    with pytest.raises(SvgError, match="is a folder"):
        read_svg_outlines(DATA)


def test_messages_name_the_file_and_are_one_line(tmp_path):
    p = tmp_path / "bad name.svg"
    p.write_bytes(b"<svg\n\n")
    with pytest.raises(SvgError) as info:
        read_svg_outlines(p)
    msg = str(info.value)
    assert msg.startswith(str(p)) and "\n" not in msg


@pytest.mark.parametrize("dtd", [
    '<!DOCTYPE svg [<!ENTITY a "b">]>',
    '<!doctype svg>',
    '<!DOCTYPE svg PUBLIC "-//W3C//DTD SVG 1.1//EN" "x.dtd">',
])
def test_dtds_refused_before_parsing(dtd):
    data = f'<?xml version="1.0"?>{dtd}<svg {NS}><rect width="1" height="1"/></svg>'.encode()
    with pytest.raises(SvgError, match="DTD or entities"):
        read_svg_outlines(data)


def test_dtd_hidden_in_another_encoding_is_refused():
    text = f'<?xml version="1.0" encoding="UTF-16"?><!DOCTYPE s [<!ENTITY a "b">]><svg {NS}/>'
    with pytest.raises(SvgError, match="DTD or entities"):
        svg.check_xml_safe(text.encode("utf-16"), "f.svg")
    # and the expat pass alone catches it, whatever the byte scan sees
    with pytest.raises(SvgError, match="DTD or entities"):
        svg.check_xml_safe(text.encode("utf-16-be"), "f.svg")


def test_use_references_count_towards_the_element_cap(monkeypatch):
    body = '<defs><rect id="r" width="1" height="1"/></defs>' + '<use href="#r"/>' * 50
    assert len(read_svg_outlines(_svg(body))) == 50  # <defs> itself is not drawn
    monkeypatch.setattr(limits, "MAX_SVG_ELEMENTS", 40)
    with pytest.raises(SvgError, match="too many elements"):
        read_svg_outlines(_svg(body))


def test_size_cap_checked_before_reading(tmp_path):
    p = tmp_path / "huge.svg"
    with p.open("wb") as fh:
        fh.truncate(limits.MAX_SVG_BYTES + 1)  # sparse: no real bytes written
    with pytest.raises(SvgError, match="file too large"):
        read_svg_outlines(p)


def test_segment_cap(monkeypatch):
    monkeypatch.setattr(limits, "MAX_SVG_SEGMENTS", 10)
    d = "M0 0 " + " ".join(f"L{i} {i % 3}" for i in range(1, 20)) + " Z"
    with pytest.raises(SvgError, match="too many path segments"):
        read_svg_outlines(_svg(f'<path d="{d}"/>'))


def test_million_vertex_polygon_is_refused_quickly(tmp_path):
    pts = " ".join(f"{np.cos(t):.4f},{np.sin(t):.4f}"
                   for t in np.linspace(0, 2 * np.pi, 300_000, endpoint=False))
    p = tmp_path / "many.svg"
    p.write_bytes(_svg(f'<polygon points="{pts}"/>'))
    with pytest.raises(SvgError, match="too many path segments"):
        read_svg_outlines(p)


def test_shape_specs_on_the_cli(capsys):
    import json

    from fdstudio.cli import run_cli

    assert run_cli(["info", "--json", "-n", "64", f"{VALID / 'shapes.svg'}#4"]) == 0
    polygon = json.loads(capsys.readouterr().out)
    assert polygon["N"] == 64 and polygon["orientation"] == "CCW"
    assert run_cli(["info", "--json", f"{VALID / 'square_cw.svg'}"]) == 0
    assert json.loads(capsys.readouterr().out)["orientation"] == "CW"
    assert run_cli(["info", f"{VALID / 'shapes.svg'}#99"]) == 2
    err = capsys.readouterr().err.strip()
    # "outline" through load_shape, "element" once the CLI reads every contour
    # (load_compound: #INDEX is an element of the drawing)
    assert err.startswith("fdstudio: error:") and re.search(r"no (outline|element) #99", err)
    assert run_cli(["info", "--json", f"{VALID / 'silhouette_light_on_dark.png'}#t=0.5,light"]) == 0
    assert json.loads(capsys.readouterr().out)["orientation"] == "CCW"
    assert run_cli(["info", f"{VALID / 'silhouette.png'}#sideways"]) == 2
    assert "is not understood" in capsys.readouterr().err
