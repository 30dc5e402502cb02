"""The curve editor on compound keys (issue 12 §3, 13 §2): every contour drawn and filled
with its hole empty, a contour selected by click or Tab with the vertex tools acting on
it, vertex edits keeping the other contours, the neighbouring keys ghosted."""

from __future__ import annotations

import numpy as np
import pytest
from PySide6.QtCore import QPoint, QPointF, Qt
from PySide6.QtGui import QImage
from PySide6.QtTest import QTest

from fdstudio import core
from fdstudio.model.key_commands import AddKeyCommand
from fdstudio.model.keyframes import Key
from fdstudio.ui.curve import CurveEditor

Left = Qt.MouseButton.LeftButton


def ring(n_out: int = 24, n_in: int = 16) -> core.Shape:
    t = np.linspace(0, 2 * np.pi, n_out, endpoint=False)
    u = np.linspace(0, 2 * np.pi, n_in, endpoint=False)
    return core.Shape([np.exp(1j * t), 0.45 * np.exp(-1j * u)], [False, True])


@pytest.fixture
def ring_doc(document):
    document.apply_key(0, Key.from_shape(ring()))
    document.undo_stack.clear()
    assert document.key(0).compound and len(document.key(0).holes) == 2
    return document


@pytest.fixture
def editor(make_editor, ring_doc, pg_fast_drags):
    return make_editor(ring_doc, size=(600, 600))


def vp(editor, z: complex) -> QPoint:
    scene = editor.view_box.mapViewToScene(QPointF(z.real, z.imag))
    return editor.plot_widget.mapFromScene(scene)


def grab(editor) -> QImage:
    return editor.plot_widget.viewport().grab().toImage()


def test_contours_drawn_apart_and_filled_with_the_hole_empty(editor, ring_doc):
    g = editor.shapes["start"]
    assert g.several and g.offsets == ring_doc.key(0).offsets
    x, _ = g.curve.getData()
    assert len(x) == ring_doc.n() + 2  # each contour closed on itself, none joined
    assert g.fill.isVisible()
    path = g.fill.path()
    assert path.fillRule() == Qt.FillRule.WindingFill
    assert path.contains(QPointF(0.7, 0.0))  # between the outline and the hole
    assert not path.contains(QPointF(0.0, 0.0))  # inside the hole
    assert not path.contains(QPointF(1.5, 0.0))
    # on screen: the ring is tinted, its hole is background
    img = grab(editor)
    bg = img.pixelColor(vp(editor, 0j))
    ringc = img.pixelColor(vp(editor, 0.72 + 0j))
    far = img.pixelColor(vp(editor, 1.05 + 1.05j))
    assert bg == far
    assert ringc != bg


def test_click_and_tab_select_a_contour_the_tools_act_on(qtbot, editor, ring_doc):
    n_out = ring_doc.key(0).offsets[1]
    assert editor.contour == 0 and editor.contour_range() == (0, n_out)
    editor.select_all()
    assert editor.selection.tolist() == list(range(n_out))
    # a click on a vertex of the hole selects the hole and that vertex
    hole_v = complex(ring_doc.shape()[n_out + 3])
    QTest.mouseClick(editor.plot_widget.viewport(), Left, Qt.KeyboardModifier.NoModifier,
                     vp(editor, hole_v))
    assert editor.contour == 1
    assert editor.selection.tolist() == [n_out + 3]
    # handles only on the selected contour
    hx = editor.shapes["start"].handles.data["x"]
    assert len(hx) == ring_doc.n() - n_out
    # Tab walks back to the outer contour (Shift+Tab), then on
    editor.plot_widget.setFocus()
    QTest.keyClick(editor.plot_widget, Qt.Key.Key_Backtab)
    assert editor.contour == 0
    QTest.keyClick(editor.plot_widget, Qt.Key.Key_Tab)
    assert editor.contour == 1
    # the selection never leaves the contour
    editor.set_selection([0, 1, n_out, n_out + 1])
    assert editor.selection.tolist() == [n_out, n_out + 1]


def test_dragging_a_hole_vertex_moves_only_it_and_keeps_the_layout(editor, ring_doc):
    key0 = ring_doc.key(0)
    n_out = key0.offsets[1]
    i = n_out + 5
    z0 = np.array(ring_doc.shape())
    a = complex(z0[i])
    b = a + 0.1 + 0.05j
    view = editor.plot_widget.viewport()
    QTest.mousePress(view, Left, Qt.KeyboardModifier.NoModifier, vp(editor, a))
    for s in range(1, 7):
        QTest.mouseMove(view, vp(editor, a + (b - a) * s / 6))
    QTest.mouseRelease(view, Left, Qt.KeyboardModifier.NoModifier, vp(editor, b))
    z1 = np.array(ring_doc.shape())
    moved = np.nonzero(np.abs(z1 - z0) > 1e-12)[0]
    assert moved.tolist() == [i]
    assert abs(z1[i] - b) < 2 * max(editor.view_box.viewPixelSize())
    assert ring_doc.key(0).offsets == key0.offsets and ring_doc.key(0).holes == key0.holes
    assert ring_doc.undo_stack.count() == 1
    ring_doc.undo_stack.undo()
    assert ring_doc.key(0).same(key0)


def test_vertex_edits_change_the_selected_contour_and_never_merge_contours(editor, ring_doc):
    # (these were refused before SetKeyCommand; the contour edits have their own tests in
    # test_ui_contour_edits.py)
    before = ring_doc.key(0)
    editor.set_selection([2])
    assert editor.delete_selected()
    assert ring_doc.key(0).offsets == (0, 23, 39) and ring_doc.key(0).holes == before.holes
    assert editor.resample(40)
    assert ring_doc.key(0).offsets == (0, 40, 56)
    assert ring_doc.undo_stack.count() == 2
    ring_doc.undo_stack.undo()
    ring_doc.undo_stack.undo()
    assert ring_doc.key(0).same(before)


def test_start_vertex_rolls_only_its_contour(editor, ring_doc):
    before = ring_doc.key(0)
    outer, hole = before.contours()
    lo = before.offsets[1]
    assert editor.set_start_vertex(lo + 4)
    after = ring_doc.key(0)
    assert after.offsets == before.offsets and after.holes == before.holes
    np.testing.assert_array_equal(after.contours()[0], outer)
    np.testing.assert_array_equal(after.contours()[1], np.roll(hole, -4))
    assert editor.contour == 1 and editor.selection.tolist() == [lo]
    ring_doc.undo_stack.undo()
    assert ring_doc.key(0).same(before)


def test_neighbour_keys_are_ghosted(qtbot, document):
    document.undo_stack.push(AddKeyCommand(document, ring()))  # key 3: the ring
    document.undo_stack.push(AddKeyCommand(document, core.preset("circle")))  # key 4
    ed = CurveEditor(document)
    qtbot.addWidget(ed)
    ed.show()
    document.set_current_key(1)  # pair 1: keys 2 → 3; key 1 before, key 4 after
    assert ed.neighbours.keys == (0, 3)
    x, _ = ed.neighbours.curve.getData()
    assert len(x) == document.key(0).points.size + document.key(3).points.size + 2
    # the end of pair 1 is the compound ring: drawn with its two contours
    g = ed.shapes["end"]
    assert g.several and g.fill.isVisible() is ed.ghost_shown()
    document.set_current_key(0)
    assert ed.neighbours.keys == (2,)
    document.set_view(ghost=False)
    assert not ed.neighbours.curve.isVisible()


def test_contact_sheet_and_onion_draw_every_contour(qtbot, ring_doc):
    from fdstudio.model.frames import frame_store
    from fdstudio.ui.overlays.onion import OnionSkinOverlay
    from fdstudio.ui.timeline.contact_sheet import ContactSheet

    # ring → ring: every frame a ring with its hole
    ring_doc.apply_key(1, Key.from_shape(ring()))
    store = frame_store(ring_doc)
    assert store.wait()
    offsets, holes = ring_doc.sequence_layout()
    assert len(holes) == 2 and list(holes) == [False, True]
    sheet = ContactSheet(ring_doc)
    qtbot.addWidget(sheet)
    sheet.resize(600, 400)
    sheet.show()
    sheet.canvas.invalidate()
    img = sheet.canvas.thumbnail(0)
    w, h = img.width(), img.height()
    # frame 0 fills the cell's view: its centre is the hole, a point at 0.72 the ring
    centre = img.pixelColor(w // 2, h // 2)
    view = sheet.canvas._view
    scale = (w - 10) / max(view.x1 - view.x0, view.y1 - view.y0)
    on_ring = img.pixelColor(round(w / 2 + 0.72 * scale), h // 2)
    assert centre.alpha() == 0  # the hole: nothing drawn
    assert on_ring.alpha() > 0

    ed = CurveEditor(ring_doc)
    qtbot.addWidget(ed)
    onion = OnionSkinOverlay(ring_doc, ed.plot_item)
    ring_doc.set_view(onion=1)
    ring_doc.set_frame(3)
    assert onion.offsets() == tuple(int(o) for o in offsets)
    x, _ = onion.current.getData()
    assert len(x) == int(offsets[-1]) + 2  # two contours, each closed on itself


def test_contact_sheet_marks_key_frames(qtbot, document):
    document.apply_settings(document.settings.replace(frames=10))
    document.undo_stack.push(AddKeyCommand(document, core.preset("circle"), frames=10))
    from fdstudio.model.frames import frame_store
    from fdstudio.ui.timeline.contact_sheet import ContactSheet

    assert frame_store(document).wait()
    sheet = ContactSheet(document)
    qtbot.addWidget(sheet)
    sheet.canvas.invalidate()
    assert sheet.canvas.key_frames == {0, 10, 20}
    assert sheet.canvas.label(10) == "◆ 10" and sheet.canvas.label(11) == "11"


def test_spectrum_shows_and_edits_the_picked_contour(qtbot, ring_doc):
    from fdstudio.ui.spectrum import SpectrumEditor

    sp = SpectrumEditor(ring_doc)
    qtbot.addWidget(sp)
    sp.resize(700, 600)
    sp.show()
    qtbot.waitExposed(sp)
    box = sp.contour_box
    assert box.isVisible() and box.count() == 2
    assert "hole" in box.itemText(1) and "outer" in box.itemText(0)
    key = ring_doc.key(0)
    outer, hole = key.contours()
    np.testing.assert_array_equal(sp.spectrum(), core.descriptors(outer))
    # pick the hole in the header: its c(k) is shown, at its own N
    box.setCurrentIndex(1)
    box.activated.emit(1)
    assert sp.contour == 1 and sp.spectrum_n() == hole.size
    np.testing.assert_array_equal(sp.spectrum(), core.descriptors(hole))
    # ↑ on k = 2 nudges the hole's c(2) only: the outer contour does not move
    ring_doc.set_selected_k(2)
    sp.plots.setFocus()
    QTest.keyClick(sp.plots, Qt.Key.Key_Up)
    after = ring_doc.key(0)
    assert after.offsets == key.offsets and after.holes == key.holes
    np.testing.assert_array_equal(after.contours()[0], outer)
    c_new = core.descriptors(after.contours()[1])
    c_old = core.descriptors(hole)
    assert abs(c_new[2]) > abs(c_old[2])
    others = np.delete(np.arange(hole.size), 2)
    np.testing.assert_allclose(c_new[others], c_old[others], atol=1e-12)
    assert ring_doc.undo_stack.count() == 1
    ring_doc.undo_stack.undo()
    assert ring_doc.key(0).same(key)


def test_spectrum_has_no_picker_for_one_contour(qtbot, document):
    from fdstudio.ui.spectrum import SpectrumEditor

    sp = SpectrumEditor(document)
    qtbot.addWidget(sp)
    sp.show()
    assert not sp.contour_box.isVisible()
    np.testing.assert_array_equal(sp.spectrum(), document.descriptors())


def test_teaching_overlay_follows_the_spectrum_contour(qtbot, ring_doc):
    from fdstudio.ui.overlays.teaching import TeachingOverlay
    from fdstudio.ui.spectrum import SpectrumEditor

    ed = CurveEditor(ring_doc)
    qtbot.addWidget(ed)
    overlay = TeachingOverlay(ring_doc, ed.plot_item)
    sp = SpectrumEditor(ring_doc)
    qtbot.addWidget(sp)
    sp.contour_changed.connect(overlay.set_contour)  # the main window's wiring
    ring_doc.set_selected_k(3)

    def radius() -> float:
        x, y = overlay.circle.getData()
        return float(np.max(np.hypot(x, y)))

    # the outer contour: the unit circle's c(1) = 1 gives the base circle of radius 1
    assert radius() == pytest.approx(1.0, abs=1e-9)
    sp.set_contour(1)  # the hole runs clockwise: its c(1) is 0, its base circle a point
    assert overlay.contour == 1
    assert radius() == pytest.approx(0.0, abs=1e-9)


def test_compare_view_draws_every_contour(qtbot, ring_doc):
    from fdstudio.model.frames import frame_store
    from fdstudio.ui.timeline.compare import CompareView

    ring_doc.apply_key(1, Key.from_shape(ring()))
    view = CompareView(ring_doc)
    qtbot.addWidget(view)
    view.show()
    qtbot.waitExposed(view)
    assert frame_store(ring_doc).wait() and view.other.wait()
    view._redraw()
    offsets, _ = ring_doc.sequence_layout()
    x, _ = view.left.curve.getData()
    assert len(x) == int(offsets[-1]) + 2  # two contours, each closed on itself
    x2, _ = view.right.curve.getData()
    assert len(x2) == int(offsets[-1]) + 2
