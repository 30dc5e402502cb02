"""Compound imports (issue 12 §2): every contour with its holes, from real files.

Each filled area is checked against an independent rasterised reference: SVGs rendered by
Qt's own SVG renderer (QtSvg, not svgelements), glyphs drawn by QPainter.drawText (Qt's
font rasteriser, not the flattened path), images against their own pixels — the area in
the source's units within a few per cent, and the filled pixels (our polygons filled by
the non-zero rule) against the reference's (intersection over union).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from fdstudio import core
from fdstudio.io import limits
from fdstudio.io.points import InputError
from fdstudio.io.shapes import load_compound, load_shape

ROOT = Path(__file__).resolve().parents[2]
DATA = ROOT / "tests" / "data" / "compound"


# -- references ---------------------------------------------------------------------------


def filled_mask(shape: core.Shape, width: int, height: int, scale: float,
                origin: complex = 0, centre: float = 0.5) -> np.ndarray:
    """The pixels whose centres ``shape`` fills, each contour scan-filled
    (``skimage.draw.polygon2mask``) and combined by exclusive or — the non-zero fill for
    these shapes, whose contours nest without overlapping (checked by the caller's
    reference). Pixel (row, col) has its centre at x = (col + centre − origin.x)/scale,
    y = −(row + centre − origin.y)/scale; ``centre=0`` is the traced-image convention."""
    from skimage.draw import polygon2mask

    out = np.zeros((height, width), dtype=bool)
    for z in shape.contours:
        rows = -z.imag * scale + origin.imag - centre
        cols = z.real * scale + origin.real - centre
        out ^= polygon2mask((height, width), np.column_stack((rows, cols)))
    return out


def qt_coverage(image) -> np.ndarray:
    """Alpha coverage in [0, 1] of a QImage (ARGB32 premultiplied), rows top down."""
    from PySide6.QtGui import QImage

    img = image.convertToFormat(QImage.Format.Format_ARGB32)
    h, w, stride = img.height(), img.width(), img.bytesPerLine()
    a = np.frombuffer(img.constBits(), np.uint8).reshape(h, stride)[:, : 4 * w]
    return a.reshape(h, w, 4)[..., 3] / 255.0


def render_svg(path: Path, width: int, height: int) -> np.ndarray:
    from PySide6.QtCore import QRectF
    from PySide6.QtGui import QImage, QPainter
    from PySide6.QtSvg import QSvgRenderer

    img = QImage(width, height, QImage.Format.Format_ARGB32_Premultiplied)
    img.fill(0)
    painter = QPainter(img)
    painter.setRenderHint(QPainter.RenderHint.Antialiasing)
    QSvgRenderer(str(path)).render(painter, QRectF(0, 0, width, height))
    painter.end()
    return qt_coverage(img)


def iou(a: np.ndarray, b: np.ndarray) -> float:
    return float((a & b).sum() / (a | b).sum())


# -- SVG ------------------------------------------------------------------------------------


@pytest.mark.parametrize(("name", "outers", "holes", "exact"), [
    ("ring.svg", 1, 1, np.pi * (40**2 - 20**2)),
    ("donut_evenodd.svg", 1, 1, np.pi * (40**2 - 25**2)),
    ("letter_b.svg", 1, 2, None),
    ("octagon_no_z.svg", 1, 0, None),
])
def test_svg_icons_with_holes_fill_as_qt_renders_them(qapp, name, outers, holes, exact):
    path = DATA / name
    s = load_compound(str(path), 512, keep_units=True)
    assert sum(not h for h in s.holes) == outers and sum(s.holes) == holes
    for z, h in zip(s.contours, s.holes, strict=True):
        assert (core.signed_area(z) < 0) == h  # outers counter-clockwise, holes clockwise
    scale = 4  # the 100-unit (or 24-unit) view box rendered at 4 pixels a unit
    size = 400 if name != "octagon_no_z.svg" else 96
    ref = render_svg(path, size, size)
    ref_area = ref.sum() / scale**2
    assert s.filled_area == pytest.approx(ref_area, rel=0.01)
    if exact is not None:
        assert s.filled_area == pytest.approx(exact, rel=0.005)
    ours = filled_mask(s, size, size, scale)
    assert iou(ours, ref > 0.5) > 0.98


def test_the_fill_rule_decides_what_is_a_hole():
    text = (DATA / "donut_evenodd.svg").read_text().replace('fill-rule="evenodd" ', "")
    # the same two subpaths under the default non-zero rule: one disc, no hole
    from fdstudio.io.svg import read_svg_shape

    contours, holes = read_svg_shape(text.encode(), name="nonzero.svg")
    assert holes == [False] and len(contours) == 1
    contours, holes = read_svg_shape((DATA / "donut_evenodd.svg").read_bytes())
    assert holes == [False, True]


def test_open_filled_path_is_closed_implicitly():
    # as SVG fills it: the octagon without Z is read by the single-outline import too
    z = load_shape(str(DATA / "octagon_no_z.svg"), 64)
    assert z.size == 64
    corners = np.array([15.73 + 3j, 8.27 + 3j, 3 + 8.27j, 3 + 15.73j, 8.27 + 21j, 15.73 + 21j,
                        21 + 15.73j, 21 + 8.27j]).conj()
    s = load_compound(str(DATA / "octagon_no_z.svg"), 64, keep_units=True)
    assert s.filled_area == pytest.approx(abs(core.signed_area(corners)), rel=1e-3)
    # one contour: load_compound is load_shape's outline (counter-clockwise as drawn)
    np.testing.assert_allclose(load_compound(str(DATA / "octagon_no_z.svg"), 64).contours[0],
                               z, atol=1e-12)


def test_every_filled_element_with_transforms_strokes_noted():
    notes: list[str] = []
    s = load_compound(str(DATA / "drawing.svg"), 256, keep_units=True, notes=notes)
    assert s.holes == (False, False, False, True)
    box, dot, frame, window = s.contours
    # the rect: 20 x 30 at translate(10 20); y up
    assert box.real.min() == pytest.approx(10) and box.real.max() == pytest.approx(30)
    assert box.imag.max() == pytest.approx(-20) and box.imag.min() == pytest.approx(-50)
    # the circle: r = 10 scaled by 2 about (100, 50)
    assert np.abs(dot - (100 - 50j)).max() == pytest.approx(20, rel=1e-3)
    # arc-length resampling cuts the corners a little
    assert core.signed_area(frame) == pytest.approx(55 * 90, rel=1e-3)
    assert core.signed_area(window) == pytest.approx(-35 * 70, rel=1e-3)
    assert any("element #2 (circle #outline) is a stroke without fill; skipped" in n
               for n in notes)
    assert any("1 open stroke(s) without fill skipped" in n for n in notes)


def test_one_element_by_index():
    path = str(DATA / "drawing.svg")
    dot = load_compound(path + "#1", keep_units=True)
    assert len(dot) == 1 and np.abs(dot.contours[0] - (100 - 50j)).max() == pytest.approx(20)
    frame = load_compound(path + "#3", keep_units=True)
    assert frame.holes == (False, True)
    # asked for by number, the stroke's closed outline is taken
    outline = load_compound(path + "#2", keep_units=True)
    assert np.abs(outline.contours[0] - (160 - 50j)).max() == pytest.approx(15)
    with pytest.raises(InputError, match=r"no element #9; the drawing has 4 \(#0-#3\)"):
        load_compound(path + "#9")
    with pytest.raises(InputError, match="not an outline number"):
        load_compound(path + "#dot")


def test_line_art_without_fill_is_used_as_filled_with_a_note(tmp_path):
    p = tmp_path / "lineart.svg"
    p.write_text('<svg xmlns="http://www.w3.org/2000/svg"><g fill="none" stroke="#000">'
                 '<rect width="10" height="10"/><circle cx="30" cy="5" r="4"/></g></svg>')
    notes: list[str] = []
    s = load_compound(str(p), keep_units=True, notes=notes)
    assert len(s) == 2 and not any(s.holes)
    assert any("no element is filled" in n for n in notes)


def test_keep_units_keeps_two_drawings_of_one_artboard_in_place():
    a = load_compound(str(DATA / "artboard_a.svg"), 64, keep_units=True)
    b = load_compound(str(DATA / "artboard_b.svg"), 64, keep_units=True)
    assert a.contours[0].mean() == pytest.approx(20 - 20j)
    assert b.contours[0].mean() == pytest.approx(70 - 60j, abs=1e-3)
    assert a.filled_area == pytest.approx(400)
    assert b.filled_area == pytest.approx(np.pi * 100, rel=2e-3)
    # the default is normalised: centred on the mean vertex, farthest vertex at 1
    for spec in ("artboard_a.svg", "ring.svg", "letter_b.svg"):
        s = load_compound(str(DATA / spec))
        assert abs(s.points.mean()) < 1e-12
        assert np.abs(s.points).max() == pytest.approx(1.0)


def test_total_budget_is_split_by_perimeter():
    s = load_compound(str(DATA / "letter_b.svg"), 300)
    sizes = np.diff(s.offsets)
    assert sizes.sum() == 300 and sizes.min() >= 16
    assert sizes[np.argmax(s.perimeters)] == sizes.max()
    # default: DEFAULT_COMPOUND_POINTS in all
    assert load_compound(str(DATA / "letter_b.svg")).offsets[-1] == 256
    with pytest.raises(InputError, match="too few for 3"):
        load_compound(str(DATA / "letter_b.svg"), 40)


def test_presets_and_plain_points_are_one_contour(tmp_path):
    s = load_compound("star:5", 64)
    assert len(s) == 1 and s.holes == (False,)
    np.testing.assert_allclose(s.contours[0], load_shape("star:5", 64))
    with pytest.raises(InputError, match="unknown shape"):
        load_compound("no-such-preset")


# -- glyphs ---------------------------------------------------------------------------------


def render_text(text: str, family: str, width: int, height: int, origin: complex):
    from PySide6.QtCore import QPointF
    from PySide6.QtGui import QColor, QFont, QImage, QPainter

    img = QImage(width, height, QImage.Format.Format_ARGB32_Premultiplied)
    img.fill(0)
    font = QFont(family)
    font.setPixelSize(limits.GLYPH_PIXEL_SIZE)
    painter = QPainter(img)
    painter.setRenderHint(QPainter.RenderHint.Antialiasing)
    painter.setRenderHint(QPainter.RenderHint.TextAntialiasing)
    painter.setFont(font)
    painter.setPen(QColor(0, 0, 0))
    painter.drawText(QPointF(origin.real, origin.imag), text)
    painter.end()
    return qt_coverage(img)


# (text, outers, holes) as DejaVu Sans draws them
GLYPHS = [("B", 1, 2), ("8", 1, 2), ("%", 3, 2), ("i", 2, 0), ("Hi", 3, 0), ("o", 1, 1),
          ("Oh", 2, 1)]


@pytest.mark.parametrize(("text", "outers", "holes"), GLYPHS)
def test_glyph_contours_and_holes_against_qt_text_raster(family, text, outers, holes):
    spec = f'glyph:"{family}":{text}'
    s = load_compound(spec, 1024, keep_units=True)
    assert sum(not h for h in s.holes) == outers and sum(s.holes) == holes
    for z, h in zip(s.contours, s.holes, strict=True):
        assert (core.signed_area(z) < 0) == h
    width, height = 400 * len(text) + 100, 600  # wide enough for the widest glyph
    origin = 50 + 480j  # the baseline's start, in pixels (y down)
    ref = render_text(text, family, width, height, origin)
    assert s.filled_area == pytest.approx(ref.sum(), rel=0.01)
    ours = filled_mask(s, width, height, 1.0, origin)
    assert iou(ours, ref > 0.5) > 0.98


def test_glyph_dot_of_i_is_its_own_contour(family):
    s = load_compound(f'glyph:"{family}":i', 256, keep_units=True)
    stem, dot = sorted(s.contours, key=lambda z: -abs(core.signed_area(z)))
    assert dot.imag.min() > stem.imag.max()  # the dot floats above the stem
    # the single-outline import is still the largest contour, the stem
    z = load_shape(f'glyph:"{family}":i', 64)
    assert z.size == 64


# -- images ---------------------------------------------------------------------------------


def _blobs():
    from PIL import Image

    return np.asarray(Image.open(DATA / "two_blobs.png").convert("L")) < 128


def test_image_components_with_holes_against_the_pixels():
    notes: list[str] = []
    s = load_compound(str(DATA / "two_blobs.png"), 1024, keep_units=True, notes=notes)
    # ring + its hole + the dot in the hole + rectangle + its square hole; the speck is out
    assert len(s) == 5 and sum(s.holes) == 2
    assert any("1 shape(s) and 0 hole(s) below the minimum area" in n for n in notes)
    ink = _blobs()
    ink[150, 5] = False  # the speck left out
    assert s.filled_area == pytest.approx(ink.sum(), rel=0.01)
    h, w = ink.shape
    assert iou(filled_mask(s, w, h, 1.0, centre=0.0), ink) > 0.98
    for z, hole in zip(s.contours, s.holes, strict=True):
        assert (core.signed_area(z) < 0) == hole


def test_image_minimum_area_and_largest_outline_options():
    path = str(DATA / "two_blobs.png")
    # 5 % of 240 x 160 = 1,920 px: the dot (~200 px) and the square hole (1,600 px) go
    s = load_compound(path + "#min=5%", keep_units=True)
    assert len(s) == 3 and sum(s.holes) == 1
    s = load_compound(path + "#min=250", keep_units=True)
    assert len(s) == 4  # the dot (~200 px) goes
    largest = load_compound(path + "#largest", 64)
    assert len(largest) == 1
    np.testing.assert_allclose(largest.contours[0], load_shape(path, 64), atol=1e-12)
    with pytest.raises(InputError, match="minimum area 'abc' is not a number"):
        load_compound(path + "#min=abc")
    with pytest.raises(InputError, match="no shape reaches the minimum area"):
        load_compound(path + "#min=90%")


def test_image_contour_cap(monkeypatch, tmp_path):
    from PIL import Image

    a = np.full((64, 64), 255, np.uint8)
    for r in (1, 2):
        for c in (1, 2):
            a[r::4, c::4] = 0  # 2 x 2 dots, 256 of them
    Image.fromarray(a).save(tmp_path / "dots.png")
    monkeypatch.setattr(limits, "MAX_IMAGE_CONTOURS", 100)
    with pytest.raises(InputError, match="more than the 100 traced"):
        load_compound(str(tmp_path / "dots.png") + "#min=4")


def test_nested_rings_are_traced_within_the_work_cap(monkeypatch, tmp_path):
    from PIL import Image

    n = 300
    y, x = np.mgrid[:n, :n]
    r = np.hypot(x - n / 2, y - n / 2)
    ink = ((r // 10) % 2 == 0) & (r < n / 2 - 5)  # a disc in 7 rings: 8 outers, 7 holes
    Image.fromarray(np.where(ink, 0, 255).astype(np.uint8)).save(tmp_path / "rings.png")
    s = load_compound(str(tmp_path / "rings.png") + "#min=4", 2048, keep_units=True)
    assert sum(not h for h in s.holes) == 8 and sum(s.holes) == 7
    assert s.filled_area == pytest.approx(ink.sum(), rel=0.02)
    monkeypatch.setattr(limits, "MAX_IMAGE_TRACE_PIXELS", 100_000)
    with pytest.raises(InputError, match="nested too deeply to trace"):
        load_compound(str(tmp_path / "rings.png") + "#min=4")
