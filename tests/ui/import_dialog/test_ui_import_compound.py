"""File ▸ Import / Import Letter… of a source with several contours or holes: "Every
contour (holes kept)" makes the key the compound shape the CLI reads (load_compound), in
one undoable step that undo reverts bit for bit (key and "restore" reference); "One
outline" keeps the single-outline picking; "Keep the source's units" keeps the drawing's
coordinates."""

from __future__ import annotations

import numpy as np
import pytest
from PySide6.QtGui import QColor

from fdstudio import core
from fdstudio.io.shapes import load_compound
from fdstudio.ui import import_dialog
from fdstudio.ui.import_dialog import run_glyph_import, run_import

# a square ring: outer 0..100, hole 25..75 (SVG y down)
RING = ('<svg xmlns="http://www.w3.org/2000/svg" width="100" height="100">'
        '<path fill-rule="evenodd" d="M0,0 H100 V100 H0 Z M25,25 H75 V75 H25 Z"/></svg>')


@pytest.fixture
def ring(tmp_path):
    p = tmp_path / "ring.svg"
    p.write_text(RING)
    return p


def _state(doc):
    kf = doc.keyframes
    return ([(k.points.tobytes(), k.offsets, k.holes) for k in kf.keys], kf.segments,
            [np.array(doc.reference_descriptors(w)).tobytes() for w in ("start", "end")],
            doc.undo_stack.count())


def test_letter_b_every_contour_is_one_undoable_step(document, answer, errors):
    def choose(d):
        assert d.several_contours and d.every_contour.isChecked()  # the default for B
        assert "Total vertices" in d.n_label.text()
        assert d.keep_units.isChecked() is False  # normalised by default
        d.n_spin.setValue(300)

    shown = answer(choose)
    before = _state(document)
    old_key = document.key(0)
    assert run_glyph_import(None, document, "B") is True
    assert errors == [] and len(shown) == 1
    key = document.key(document.key_index("start"))
    expected = load_compound("glyph:B", total_points=300)
    assert len(key.holes) == 3 and sum(key.holes) == 2 and len(key.offsets) == 4
    assert key.holes == expected.holes
    assert key.points.size == 300
    np.testing.assert_array_equal(key.points, expected.points)
    assert key.shape().filled_area == pytest.approx(expected.filled_area, rel=1e-12)
    assert 0 < key.shape().filled_area < sum(a for a in expected.areas if a > 0)
    stack = document.undo_stack
    assert stack.count() == 1 and stack.text(0) == "Import glyph:B"
    np.testing.assert_array_equal(document.reference_descriptors("start"),
                                  core.descriptors(key.points))
    stack.undo()
    assert _state(document)[:3] == before[:3]
    assert document.key(0).same(old_key)
    stack.redo()
    assert document.key(0).same(key)
    np.testing.assert_array_equal(document.reference_descriptors("start"),
                                  core.descriptors(key.points))


def test_every_contour_default_total_is_the_cli_default(document, answer, errors):
    def choose(d):
        assert d.n_spin.value() == 256  # load_compound's default for a drawing
        d.one_outline.setChecked(True)
        assert d.n_spin.value() == document.n("start")  # one outline: the target's N
        d.every_contour.setChecked(True)

    answer(choose)
    assert run_glyph_import(None, document, "B")
    key = document.key(0)
    np.testing.assert_array_equal(key.points, load_compound("glyph:B").points)


def test_every_contour_into_the_end_key(document, answer, errors):
    def choose(d):
        d.to_end.setChecked(True)
        d.n_spin.setValue(200)

    answer(choose)
    start = document.key(0)
    assert run_glyph_import(None, document, "B")
    assert document.key(0).same(start)
    end = document.key(document.key_index("end"))
    assert sorted(end.holes) == [False, True, True] and end.points.size == 200
    assert document.active == "end"


def test_svg_ring_normalised_and_keep_units(document, answer, errors, ring):
    answer(lambda d: d.n_spin.setValue(128))
    assert run_import(None, document, str(ring))
    key = document.key(0)
    assert key.holes == (False, True) and key.points.size == 128
    z = key.points
    assert np.abs(z - z.mean()).max() == pytest.approx(1.0)  # centred, radius 1

    def keep(d):
        d.n_spin.setValue(128)
        d.keep_units.setChecked(True)

    answer(keep)
    assert run_import(None, document, str(ring))
    key = document.key(0)
    z = key.points
    # SVG user units, y up (negated)
    assert (z.real.min(), z.real.max()) == (pytest.approx(0.0), pytest.approx(100.0))
    assert (z.imag.min(), z.imag.max()) == (pytest.approx(-100.0), pytest.approx(0.0))
    expected = load_compound(str(ring), total_points=128, keep_units=True)
    np.testing.assert_array_equal(z, expected.points)
    # the ring's 7,500 square units, up to the corners the arc-length sampling cuts
    assert key.shape().filled_area == pytest.approx(expected.filled_area, rel=1e-12)
    assert key.shape().filled_area == pytest.approx(100 * 100 - 50 * 50, rel=1e-4)
    assert document.undo_stack.count() == 2


def test_keep_units_tooltip_says_the_default(document, ring):
    assert "--keep-units" in import_dialog.KEEP_UNITS_TIP
    assert "default" in import_dialog.KEEP_UNITS_TIP and "radius 1" in \
        import_dialog.KEEP_UNITS_TIP


def test_preview_draws_every_contour_with_the_hole_empty(document, answer, ring, qtbot):
    shown = answer(lambda d: None)
    run_import(None, document, str(ring))
    d = shown[0]
    img = d.result_label.pixmap().toImage()
    size = img.width()
    white = QColor("white").rgb()
    c = size // 2
    assert img.pixel(c, c) == white  # the hole
    band = int(round(37.5 * 0.9 * size / 100))  # mid-way across the ring's band
    assert img.pixel(c + band, c) != white and img.pixel(c, c - band) != white
    assert "2 contours (1 hole)" in d.info.text()
    # one outline: the outer square only, filled through the middle
    d.one_outline.setChecked(True)
    img = d.result_label.pixmap().toImage()
    assert img.pixel(c, c) != white


def test_one_outline_still_gives_one_contour(document, answer, errors):
    def choose(d):
        d.one_outline.setChecked(True)
        assert "Total" not in d.n_label.text() and not d.normalize.isHidden()
        d.n_spin.setValue(90)

    answer(choose)
    assert run_glyph_import(None, document, "B")
    key = document.key(0)
    assert key.holes == (False,) and key.points.size == 90


def test_a_single_contour_source_offers_no_choice(document, answer, errors):
    shown = answer()
    assert run_glyph_import(None, document, "S")
    assert not shown[0].several_contours and document.key(0).holes == (False,)


def test_unreadable_file_leaves_the_document_unchanged(document, answer, errors, tmp_path):
    shown = answer()
    bad = tmp_path / "broken.svg"
    bad.write_text("<svg><path d='M0,0 L")
    before = _state(document)
    assert run_import(None, document, str(bad)) is False
    assert len(errors) == 1 and shown == []
    assert _state(document) == before


def test_too_small_a_total_budget_is_one_message(document, answer, errors):
    answer(lambda d: d.n_spin.setValue(30))  # 3 contours need 48
    before = _state(document)
    assert run_glyph_import(None, document, "B") is False
    assert len(errors) == 1 and "too few" in errors[0][1]
    assert _state(document) == before


def test_frame_budget_counts_the_total_n(document, answer, errors):
    from fdstudio.io import limits

    document.apply_settings(document.settings.replace(frames=100_000))
    answer(lambda d: d.n_spin.setValue(4096))
    before = _state(document)
    assert run_glyph_import(None, document, "B") is False
    assert len(errors) == 1 and f"budget of {limits.MAX_SAMPLES:,}" in errors[0][1]
    assert _state(document) == before


def test_compound_points_file_keeps_its_vertices(document, answer, errors, tmp_path):
    import json

    def sq(a, b):
        return [[a, a], [b, a], [b, b], [a, b]]

    p = tmp_path / "ring.json"
    p.write_text(json.dumps({"contours": [sq(0, 10), sq(3, 7)[::-1]],
                             "holes": [False, True]}))

    def choose(d):
        assert d.several_contours and d.keep_units.isChecked() and \
            not d.keep_units.isEnabled()  # a points file always keeps its coordinates
        assert d.n_spin.value() == 8  # its own vertices

    answer(choose)
    assert run_import(None, document, str(p))
    key = document.key(0)
    assert key.holes == (False, True)
    expected = load_compound(str(p))
    np.testing.assert_array_equal(key.points, expected.points)
    assert key.shape().filled_area == pytest.approx(100 - 16)
    # one outline of the same file: the largest, the outer square
    answer(lambda d: (d.one_outline.setChecked(True), d.n_spin.setValue(40)))
    assert run_import(None, document, str(p))
    key = document.key(0)
    assert key.holes == (False,) and key.points.size == 40
    assert abs(core.signed_area(key.points)) == pytest.approx(100, rel=1e-9)


def test_image_every_component_and_hole_at_the_dialogs_threshold(document, answer, errors,
                                                                  tmp_path):
    from PIL import Image, ImageDraw

    p = tmp_path / "ring.png"
    im = Image.new("L", (200, 200), 255)
    draw = ImageDraw.Draw(im)
    draw.ellipse((20, 20, 180, 180), fill=0)
    draw.ellipse((70, 70, 130, 130), fill=255)
    im.save(p)
    seen = {}

    def choose(d):
        assert d.several_contours and d.every_contour.isChecked()
        d.set_threshold(0.5)
        d.n_spin.setValue(200)
        seen["t"], seen["inv"] = d.threshold_value(), d.invert.isChecked()
        assert "2 contours (1 hole), 200 vertices" in d.info.text()

    answer(choose)
    assert run_import(None, document, str(p))
    assert errors == []
    key = document.key(0)
    assert key.holes == (False, True) and key.points.size == 200
    side = "light" if seen["inv"] else "dark"
    expected = load_compound(f"{p}#threshold={seen['t']!r},{side}", total_points=200)
    np.testing.assert_array_equal(key.points, expected.points)
    # normalised as a whole: the outer circle at radius 1, the hole at 30/80 of it
    r = np.abs(key.contours()[1] - key.points.mean()).mean()
    assert r == pytest.approx(30 / 80, rel=0.02)


def test_former_name_of_the_choice_still_answers(document, answer, errors):
    """``offers_compound`` (read by the end-to-end driver) is ``several_contours``."""
    shown = answer(accept=False)
    run_glyph_import(None, document, "B")
    run_glyph_import(None, document, "S")
    assert [(d.several_contours, d.offers_compound) for d in shown] == [(True, True),
                                                                      (False, False)]


def test_one_outline_over_every_contour_undoes_to_the_holes(document, answer, errors):
    """Both modes are one command: one outline over a key of several contours (even at
    the same total N) becomes one contour, and undo brings every contour back."""
    answer(lambda d: d.n_spin.setValue(300))
    assert run_glyph_import(None, document, "B")
    with_b = _state(document)
    b = document.key(0)

    def one(d):
        d.one_outline.setChecked(True)
        d.n_spin.setValue(300)  # as many vertices as B's three contours

    answer(one)
    assert run_glyph_import(None, document, "B")
    key = document.key(0)
    assert key.holes == (False,) and key.offsets == (0, 300)
    assert document.undo_stack.text(1) == "Import glyph:B"
    document.undo_stack.undo()
    assert _state(document)[:3] == with_b[:3] and document.key(0).same(b)
