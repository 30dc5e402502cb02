"""The curve editor under real mouse gestures sent to its viewport (STYLE.md "Plot drags").

Positions are mapped from data coordinates to the viewport with ``mapViewToScene``;
results are compared within a pixel's worth in data units.
"""

from __future__ import annotations

import numpy as np
import pytest
from PySide6.QtCore import QPoint, QPointF, Qt
from PySide6.QtTest import QTest

from fdstudio import core
from fdstudio.model import Document
from fdstudio.ui.curve import CurveEditor
from fdstudio.ui.curve.dialogs import ResampleDialog

NoMod = Qt.KeyboardModifier.NoModifier
Shift = Qt.KeyboardModifier.ShiftModifier
Left = Qt.MouseButton.LeftButton


def vp(editor, z: complex) -> QPoint:
    """Data point → viewport pixel."""
    scene = editor.view_box.mapViewToScene(QPointF(z.real, z.imag))
    return editor.plot_widget.mapFromScene(scene)


def data(editor, p: QPoint) -> complex:
    """Viewport pixel → data point (what the editor sees for an event there)."""
    v = editor.view_box.mapSceneToView(editor.plot_widget.mapToScene(p))
    return complex(v.x(), v.y())


def pixel(editor) -> float:
    return max(editor.view_box.viewPixelSize())


def drag(editor, points, modifiers=NoMod, steps=6, release=True):
    """Press at points[0], move through the rest (with intermediate steps), release."""
    view = editor.plot_widget.viewport()
    QTest.mousePress(view, Left, modifiers, points[0])
    last = points[0]
    for p in points[1:]:
        for s in range(1, steps + 1):
            q = last + (p - last) * (s / steps)
            QTest.mouseMove(view, QPoint(round(q.x()), round(q.y())))
        last = p
    if release:
        QTest.mouseRelease(view, Left, modifiers, points[-1])


def click(editor, p, modifiers=NoMod):
    QTest.mouseClick(editor.plot_widget.viewport(), Left, modifiers, p)


def double_click(editor, p):
    view = editor.plot_widget.viewport()
    QTest.mouseClick(view, Left, NoMod, p)
    QTest.mouseDClick(view, Left, NoMod, p)
    QTest.mouseRelease(view, Left, NoMod, p)


def shape(document, which=None):
    return np.array(document.shape(which))


# -- vertex drags --------------------------------------------------------------------------
def test_vertex_drag_moves_exactly_that_vertex(editor, document):
    z0 = shape(document)
    i = 7
    p0 = vp(editor, z0[i])
    p1 = p0 + QPoint(60, -35)
    drag(editor, [p0, p0 + QPoint(20, 5), p1])
    z1 = shape(document)
    expected = z0[i] + (data(editor, p1) - data(editor, p0))
    assert abs(z1[i] - expected) <= pixel(editor)
    np.testing.assert_array_equal(np.delete(z1, i), np.delete(z0, i))
    stack = document.undo_stack
    assert stack.count() == 1 and stack.undoText() == "Move vertex"
    stack.undo()
    np.testing.assert_array_equal(shape(document), z0)


def test_drag_previews_live_and_pushes_once(editor, document, qtbot):
    z0 = shape(document)
    p0 = vp(editor, z0[3])
    drag(editor, [p0, p0 + QPoint(40, 0)], release=False)
    assert shape(document)[3] != z0[3]  # previewed
    assert document.undo_stack.count() == 0
    QTest.mouseRelease(editor.plot_widget.viewport(), Left, NoMod, p0 + QPoint(40, 0))
    assert document.undo_stack.count() == 1


def test_escape_cancels_a_drag(editor, document):
    z0 = shape(document)
    p0 = vp(editor, z0[10])
    drag(editor, [p0, p0 + QPoint(50, 50)], release=False)
    QTest.keyClick(editor.plot_widget, Qt.Key.Key_Escape)
    np.testing.assert_array_equal(shape(document), z0)
    QTest.mouseMove(editor.plot_widget.viewport(), p0 + QPoint(80, 50))
    QTest.mouseRelease(editor.plot_widget.viewport(), Left, NoMod, p0 + QPoint(80, 50))
    np.testing.assert_array_equal(shape(document), z0)
    assert document.undo_stack.count() == 0


def test_right_click_cancels_a_drag(editor, document):
    z0 = shape(document)
    view = editor.plot_widget.viewport()
    p0 = vp(editor, z0[12])
    range_before = editor.view_box.viewRange()
    drag(editor, [p0, p0 + QPoint(-40, 30)], release=False)
    QTest.mousePress(view, Qt.MouseButton.RightButton, NoMod, p0 + QPoint(-40, 30))
    QTest.mouseRelease(view, Qt.MouseButton.RightButton, NoMod, p0 + QPoint(-40, 30))
    QTest.mouseMove(view, p0 + QPoint(-60, 30))
    QTest.mouseRelease(view, Left, NoMod, p0 + QPoint(-60, 30))
    np.testing.assert_array_equal(shape(document), z0)
    assert document.undo_stack.count() == 0
    assert editor.view_box.viewRange() == range_before  # the rest of the drag did not pan


def test_drag_on_empty_space_pans(editor, document):
    z0 = shape(document)
    before = editor.view_box.viewRange()
    p = vp(editor, 0.02 + 0.0j)  # the centre of the star is empty
    drag(editor, [p, p + QPoint(80, 0)])
    np.testing.assert_array_equal(shape(document), z0)
    assert document.undo_stack.count() == 0
    assert editor.view_box.viewRange()[0][0] < before[0][0]


def test_drag_at_n_4096(qtbot, pg_fast_drags):
    doc = Document(start=core.preset("circle@4096"), end=core.preset("heart@4096"))
    ed = CurveEditor(doc)
    qtbot.addWidget(ed)
    ed.resize(700, 600)
    ed.show()
    qtbot.waitExposed(ed)
    ed.fit()
    z0 = shape(doc)
    i = 1024  # at the top of the circle; neighbours are a fraction of a pixel away
    p0 = vp(ed, z0[i])
    p1 = p0 + QPoint(0, -40)
    drag(ed, [p0, p1])
    z1 = shape(doc)
    moved = np.flatnonzero(z1 != z0)
    assert moved.size == 1
    j = int(moved[0])
    assert abs(j - i) <= 3  # the nearest vertex under the pointer
    assert abs(z1[j] - (z0[j] + data(ed, p1) - data(ed, p0))) <= pixel(ed)


def test_grid_snaps_a_dragged_vertex(editor, document):
    document.set_view(grid=True)
    sx, sy = editor.grid_steps()
    z0 = shape(document)
    p0 = vp(editor, z0[5])
    drag(editor, [p0, p0 + QPoint(33, 21)])
    v = shape(document)[5]
    assert v.real / sx == pytest.approx(round(v.real / sx), abs=1e-9)
    assert v.imag / sy == pytest.approx(round(v.imag / sy), abs=1e-9)


# -- selection ------------------------------------------------------------------------------
def test_click_and_shift_click_select(editor, document):
    z = shape(document)
    click(editor, vp(editor, z[4]))
    assert editor.selection.tolist() == [4]
    click(editor, vp(editor, z[9]), Shift)
    assert editor.selection.tolist() == [4, 9]
    click(editor, vp(editor, z[4]), Shift)
    assert editor.selection.tolist() == [9]
    click(editor, vp(editor, 0j))
    assert editor.selection.tolist() == []
    assert document.undo_stack.count() == 0  # selecting is not an edit


def test_box_select_in_select_tool(editor, document):
    editor.set_tool("select")
    z = shape(document)
    lo, hi = complex(-0.2, 0.5), complex(0.2, 1.1)  # around the top tip
    drag(editor, [vp(editor, complex(lo.real, hi.imag)), vp(editor, complex(hi.real, lo.imag))])
    inside = np.flatnonzero((z.real >= lo.real) & (z.real <= hi.real)
                            & (z.imag >= lo.imag) & (z.imag <= hi.imag))
    assert inside.size > 3
    assert editor.selection.tolist() == inside.tolist()
    np.testing.assert_array_equal(shape(document), z)


def test_shift_drag_box_selects_in_vertex_tool_and_adds(editor, document):
    z = shape(document)
    click(editor, vp(editor, z[40]))
    lo, hi = complex(-0.2, 0.5), complex(0.2, 1.1)
    drag(editor, [vp(editor, complex(lo.real, hi.imag)), vp(editor, complex(hi.real, lo.imag))],
         Shift)
    assert 40 in editor.selection and 0 in editor.selection
    assert editor.selection.size > 4


def test_moving_a_selection(editor, document):
    z0 = shape(document)
    for i, mod in ((2, NoMod), (3, Shift), (20, Shift)):
        click(editor, vp(editor, z0[i]), mod)
    p0 = vp(editor, z0[3])
    p1 = p0 + QPoint(-30, 45)
    drag(editor, [p0, p1])
    z1 = shape(document)
    delta = data(editor, p1) - data(editor, p0)
    for i in (2, 3, 20):
        assert abs(z1[i] - (z0[i] + delta)) <= pixel(editor)
    assert z1[2] - z0[2] == pytest.approx(z1[20] - z0[20], abs=1e-12)
    np.testing.assert_array_equal(np.delete(z1, [2, 3, 20]), np.delete(z0, [2, 3, 20]))
    assert document.undo_stack.undoText() == "Move 3 vertices"


# -- insert / delete ------------------------------------------------------------------------
def test_double_click_an_edge_inserts_a_vertex(editor, document):
    z0 = shape(document)
    mid = 0.5 * (z0[5] + z0[6])
    double_click(editor, vp(editor, mid))
    z1 = shape(document)
    assert z1.size == 65
    assert abs(z1[6] - mid) <= 2 * pixel(editor)
    np.testing.assert_array_equal(np.delete(z1, 6), z0)
    assert document.undo_stack.count() == 1
    assert document.undo_stack.undoText() == "Insert vertex"
    assert editor.selection.tolist() == [6]


def test_double_click_far_from_edges_does_nothing(editor, document):
    double_click(editor, vp(editor, 0j))
    assert document.undo_stack.count() == 0


def test_delete_key_deletes_selected(editor, document):
    z0 = shape(document)
    click(editor, vp(editor, z0[4]))
    click(editor, vp(editor, z0[30]), Shift)
    editor.plot_widget.setFocus()
    QTest.keyClick(editor.plot_widget, Qt.Key.Key_Delete)
    z1 = shape(document)
    np.testing.assert_array_equal(z1, np.delete(z0, [4, 30]))
    assert document.undo_stack.undoText() == "Delete 2 vertices"
    assert editor.selection.size == 0


def test_delete_refused_below_three(qtbot, pg_fast_drags):
    doc = Document(start=np.array([0, 1, 1j]))
    ed = CurveEditor(doc)
    qtbot.addWidget(ed)
    ed.select_all()
    with qtbot.waitSignal(ed.status_message) as msg:
        assert not ed.delete_selected()
    assert "at least 3" in msg.args[0]
    assert doc.n() == 3 and doc.undo_stack.count() == 0


# -- sketch -----------------------------------------------------------------------------------
def test_freehand_sketch_yields_a_closed_n_vertex_curve(editor, document):
    editor.set_tool("sketch")
    t = np.linspace(0, 2 * np.pi, 50)[:-3]  # not quite closed: closing is the editor's job
    stroke = [vp(editor, 0.6 * np.exp(1j * a)) for a in t]
    drag(editor, stroke, steps=2)
    z = shape(document)
    assert z.size == 64
    assert document.undo_stack.undoText() == "Sketch shape"
    r = np.abs(z)
    assert r.min() > 0.6 - 4 * pixel(editor) and r.max() < 0.6 + 4 * pixel(editor)
    assert abs(z[0] - data(editor, stroke[0])) <= pixel(editor)
    step = np.abs(np.diff(np.append(z, z[0])))
    assert step.max() < 2 * step.mean()  # the closing edge is no gap


def test_sketch_escape_cancels(editor, document):
    editor.set_tool("sketch")
    z0 = shape(document)
    drag(editor, [vp(editor, 0j), vp(editor, 0.5 + 0j), vp(editor, 0.5j)], release=False)
    QTest.keyClick(editor.plot_widget, Qt.Key.Key_Escape)
    QTest.mouseRelease(editor.plot_widget.viewport(), Left, NoMod, vp(editor, 0.5j))
    np.testing.assert_array_equal(shape(document), z0)
    assert not editor.stroke_item.isVisible()


# -- whole-shape tools ------------------------------------------------------------------------
def test_move_tool(editor, document):
    editor.set_tool("move")
    z0 = shape(document)
    p0, p1 = vp(editor, 0.1 + 0.1j), vp(editor, 0.6 - 0.2j)
    drag(editor, [p0, p1])
    delta = data(editor, p1) - data(editor, p0)
    np.testing.assert_allclose(shape(document), z0 + delta, atol=1e-12)
    assert document.undo_stack.undoText() == "Move shape"


def test_rotate_tool(editor, document):
    editor.set_tool("rotate")
    z0 = shape(document)
    c = z0.mean()
    p0 = vp(editor, c + 0.8)
    p1 = vp(editor, c + 0.8j)
    drag(editor, [p0, vp(editor, c + 0.6 + 0.6j), p1])
    angle = np.angle((data(editor, p1) - c) / (data(editor, p0) - c))
    np.testing.assert_allclose(shape(document), c + (z0 - c) * np.exp(1j * angle), atol=1e-9)
    assert np.degrees(angle) == pytest.approx(90, abs=1)
    assert document.undo_stack.count() == 1
    assert document.undo_stack.undoText().startswith("Rotate shape by")


def test_scale_tool(editor, document):
    editor.set_tool("scale")
    z0 = shape(document)
    c = z0.mean()
    p0, p1 = vp(editor, c + 0.4), vp(editor, c + 0.8)
    drag(editor, [p0, p1])
    s = abs(data(editor, p1) - c) / abs(data(editor, p0) - c)
    assert s == pytest.approx(2, rel=0.02)
    assert core.signed_area(shape(document)) == pytest.approx(s * s * core.signed_area(z0))
    assert document.undo_stack.undoText().startswith("Scale shape by")


def test_transform_cancel(editor, document):
    editor.set_tool("rotate")
    z0 = shape(document)
    drag(editor, [vp(editor, 0.8 + 0j), vp(editor, 0.8j)], release=False)
    QTest.keyClick(editor.plot_widget, Qt.Key.Key_Escape)
    QTest.mouseRelease(editor.plot_widget.viewport(), Left, NoMod, vp(editor, 0.8j))
    np.testing.assert_array_equal(shape(document), z0)
    assert document.undo_stack.count() == 0


# -- tools through their commands -------------------------------------------------------------
def test_reverse_action(editor, document):
    z0 = shape(document)
    editor.reverse_action.trigger()
    np.testing.assert_array_equal(shape(document), core.reverse(z0))
    assert document.undo_stack.undoText() == "Reverse direction"


def test_set_start_vertex_action(editor, document):
    z0 = shape(document)
    assert not editor.start_action.isEnabled()
    click(editor, vp(editor, z0[9]))
    assert editor.start_action.isEnabled()
    editor.start_action.trigger()
    assert shape(document)[0] == z0[9]
    assert editor.selection.tolist() == [0]
    assert document.undo_stack.undoText() == "Set start vertex"


def test_resample_action_uses_the_dialog(editor, document, monkeypatch):
    monkeypatch.setattr(ResampleDialog, "ask", staticmethod(lambda *a, **k: (128, "arclength")))
    editor.resample_action.trigger()
    assert document.n() == 128
    assert document.undo_stack.undoText() == "Resample to 128"
    monkeypatch.setattr(ResampleDialog, "ask", staticmethod(lambda *a, **k: None))
    editor.resample_action.trigger()
    assert document.undo_stack.count() == 1


def test_resample_dialog_values(qtbot):
    dlg = ResampleDialog(64, "pseudo")
    qtbot.addWidget(dlg)
    dlg.n_box.setValue(200)
    assert dlg.values() == (200, "pseudo")


def test_align_action(editor, document):
    end = shape(document, "end")
    document.apply_shape("start", core.reverse(np.roll(end, 11)))
    editor.align_action.trigger()
    np.testing.assert_allclose(shape(document), end, atol=1e-12)
    assert document.undo_stack.undoText() == "Align to end shape"


def test_swap_action(editor, document):
    a, b = shape(document, "start"), shape(document, "end")
    editor.swap_action.trigger()
    np.testing.assert_array_equal(shape(document, "start"), b)
    np.testing.assert_array_equal(shape(document, "end"), a)


def test_preset_actions(editor, document):
    texts = [a.text() for a in editor.preset_actions()]
    assert texts[:4] == ["Circle", "Hexagon", "Star", "Heart"]
    assert sum(t.startswith("Fig. 1") for t in texts) == 5
    editor.preset_actions()[0].trigger()
    np.testing.assert_allclose(shape(document), core.preset("circle", 64))
    assert document.undo_stack.undoText() == "New Circle shape"


def test_tool_actions_are_exclusive(editor):
    editor.tool_actions["sketch"].trigger()
    assert editor.tool == "sketch"
    assert [n for n, a in editor.tool_actions.items() if a.isChecked()] == ["sketch"]
    with pytest.raises(ValueError):
        editor.set_tool("spray")


# -- model → view ----------------------------------------------------------------------------
def test_view_follows_the_document(editor, document):
    z = core.preset("circle@32")
    document.apply_shape("start", z)
    x, y = editor.shapes["start"].curve.getData()
    assert x.size == 33 and x[0] == x[-1]  # closed
    hx, hy = editor.shapes["start"].handles.getData()
    np.testing.assert_allclose(hx + 1j * hy, z)


def test_active_shape_has_the_handles(editor, document):
    assert editor.shapes["start"].handles.isVisible()
    assert not editor.shapes["end"].handles.isVisible()
    document.set_active("end")
    assert editor.shapes["end"].handles.isVisible()
    assert not editor.shapes["start"].handles.isVisible()
    z = shape(document, "end")
    click(editor, vp(editor, z[3]))
    assert editor.selection.tolist() == [3]


def test_ghost_and_grid_follow_the_view_state(editor, document):
    assert editor.shapes["end"].curve.isVisible()
    editor.ghost_action.trigger()
    assert document.view.ghost is False
    assert not editor.shapes["end"].curve.isVisible()
    document.set_view(ghost=True, grid=True)
    assert editor.shapes["end"].curve.isVisible()
    assert editor.grid_action.isChecked()


def test_selection_trimmed_when_vertices_disappear(editor, document):
    editor.set_selection([1, 60])
    document.apply_shape("start", core.preset("circle@32"))
    assert editor.selection.tolist() == [1]


def test_hover_reports_the_vertex(editor, document, qtbot):
    z = shape(document)
    messages = []
    editor.status_message.connect(messages.append)
    positions = []
    editor.cursor_moved.connect(lambda x, y: positions.append(complex(x, y)))
    QTest.mouseMove(editor.plot_widget.viewport(), vp(editor, 0.05 + 0.05j))
    QTest.mouseMove(editor.plot_widget.viewport(), vp(editor, z[6]))
    assert any(m.startswith("Vertex 6 of 64") for m in messages)
    assert abs(positions[-1] - z[6]) <= pixel(editor)


def test_store_and_restore_view_range(editor, document):
    editor.view_box.setRange(xRange=(-3, 3), yRange=(-3, 3), padding=0)
    editor.store_view()
    r = document.view.curve_range
    state = document.state()
    editor.fit()
    document.load_state(state)
    (x0, x1), (y0, y1) = editor.view_box.viewRange()
    assert x0 <= r[0][0] + 1e-9 and x1 >= r[0][1] - 1e-9


@pytest.mark.parametrize("which", ["start", "end"])
def test_direction_arrows_point_the_way_the_shape_runs(editor, document, which):
    g = editor.shapes[which]
    z = shape(document, which)
    path = g.arrow.path  # device-aligned (y down), tip at the item's position
    pts = np.array([(path.elementAt(k).x, path.elementAt(k).y)
                    for k in range(path.elementCount())])
    tip_px, body = pts[0], pts.mean(axis=0)
    pointing = complex(tip_px[0] - body[0], body[1] - tip_px[1])  # y flipped to data
    i = min(max(1, round(z.size / 16)), z.size - 1)
    run = z[i + 1] - z[i - 1]
    assert np.cos(np.angle(pointing / run)) > 0.95
    beside = complex(tip_px[0], -tip_px[1])  # the arrow sits to the right of travel
    assert abs(beside) == pytest.approx(9.0)
    assert np.angle(beside / run) == pytest.approx(-np.pi / 2, abs=0.05)
    tip = complex(g.arrow.pos().x(), g.arrow.pos().y())
    assert abs(tip - 0.5 * (z[i] + z[i + 1])) < 1e-12
    sx, sy = g.start_mark.getData()
    assert complex(sx[0], sy[0]) == z[0]  # the start vertex is marked
