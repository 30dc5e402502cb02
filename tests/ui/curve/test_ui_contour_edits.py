"""Contour editing in the curve editor on a compound example (issue 12 §3): the vertex
tools change the selected contour only; Add Contour, Delete Contour, Reverse Contour,
Make Hole and Make Outer are each one whole-key undo step, undone bit for bit; refusals
say why and leave the document as it was."""

from __future__ import annotations

import numpy as np
import pytest
from PySide6.QtCore import QPoint, QPointF, Qt
from PySide6.QtTest import QTest
from PySide6.QtWidgets import QApplication, QMenu

from fdstudio import core
from fdstudio.model import Document
from fdstudio.ui.curve import CurveEditor
from fdstudio.ui.curve.dialogs import ResampleDialog

Left = Qt.MouseButton.LeftButton


def doc_bytes(doc: Document) -> tuple:
    kf = doc.keyframes
    return (tuple((k.points.tobytes(), k.offsets, k.holes) for k in kf.keys),
            kf.segments, kf.loop)


def signs(doc: Document, i: int = 0) -> list[int]:
    return [int(np.sign(core.signed_area(c))) for c in doc.key(i).contours()]


def winding(z: np.ndarray, p: complex) -> int:
    a = np.angle((np.roll(z, -1) - p) / (z - p))
    return int(round(a.sum() / (2 * np.pi)))


@pytest.fixture
def editor(make_editor, b_doc, pg_fast_drags):
    return make_editor(b_doc, size=(700, 700))


@pytest.fixture
def said(editor):
    out: list[str] = []
    editor.status_message.connect(out.append)
    return out


def vp(editor, z: complex) -> QPoint:
    scene = editor.view_box.mapViewToScene(QPointF(z.real, z.imag))
    return editor.plot_widget.mapFromScene(scene)


def undo_redo_exact(doc: Document, before: tuple) -> None:
    after = doc_bytes(doc)
    doc.undo_stack.undo()
    assert doc_bytes(doc) == before
    doc.undo_stack.redo()
    assert doc_bytes(doc) == after


def edge_distance(z: np.ndarray, p: complex) -> float:
    """The distance from ``p`` to the closed polygon's outline."""
    d = np.roll(z, -1) - z
    t = np.clip(((p - z) * np.conj(d)).real / np.maximum(np.abs(d) ** 2, 1e-300), 0, 1)
    return float(np.abs(z + t * d - p).min())


def filled_point(doc: Document) -> tuple[complex, float]:
    """A point of the B's filled region and its distance to the outline."""
    key = doc.key(0)
    pts = key.points
    xs = np.linspace(pts.real.min(), pts.real.max(), 41)[:-1] + 0.0123
    ys = np.linspace(pts.imag.min(), pts.imag.max(), 41)[:-1] + 0.0117
    best, room = 0j, -1.0
    for x in xs:
        for y in ys:
            p = complex(x, y)
            if sum(winding(c, p) for c in key.contours()) == 0:
                continue
            d = min(edge_distance(c, p) for c in key.contours())
            if d > room:
                best, room = p, d
    return best, room


def test_actions_follow_the_selected_contour(editor, b_doc):
    editor.set_contour(0)  # a hole
    assert editor.make_outer_action.isEnabled() and not editor.make_hole_action.isEnabled()
    assert editor.delete_contour_action.isEnabled()
    editor.set_contour(2)  # the outer
    assert editor.make_hole_action.isEnabled() and not editor.make_outer_action.isEnabled()
    texts = [a.text().replace("&", "") for a in editor.contour_actions()]
    assert texts == ["Add Contour", "Delete Contour", "Reverse Contour", "Make Hole",
                     "Make Outer"]
    for a in editor.contour_actions():
        assert a.toolTip() and a.statusTip() == a.toolTip() and len(a.toolTip()) > 30
    shape_menu = [a for a in editor.menu_actions() if not a.isSeparator()]
    assert all(a in shape_menu for a in editor.contour_actions())


def test_make_outer_and_make_hole_flip_orientation_one_step_each(editor, b_doc, said):
    before = doc_bytes(b_doc)
    editor.set_contour(0)
    editor.make_outer_action.trigger()
    assert b_doc.key(0).holes == (False, True, False)
    assert signs(b_doc) == [1, -1, 1]
    assert b_doc.undo_stack.count() == 1
    assert b_doc.undo_stack.undoText() == "Make contour 1 an outer"
    assert editor.make_hole_action.isEnabled()  # the actions follow the new role
    undo_redo_exact(b_doc, before)
    # and back: a hole again (it lies inside the outer 3)
    editor.make_hole_action.trigger()
    assert b_doc.key(0).holes == (True, True, False) and signs(b_doc) == [-1, -1, 1]
    assert np.array_equal(b_doc.key(0).points, np.frombuffer(before[0][0][0], complex))
    assert b_doc.undo_stack.count() == 2


def test_refusals_leave_the_document_and_say_why(editor, b_doc, said):
    before = doc_bytes(b_doc)
    editor.set_contour(2)  # the outer holds both holes
    editor.make_hole_action.trigger()
    assert said[-1].startswith("Not done") and "inside no other contour" in said[-1]
    editor.delete_contour_action.trigger()  # would take its holes: nothing left
    assert said[-1].startswith("Not done") and "at least one contour" in said[-1]
    assert doc_bytes(b_doc) == before and b_doc.undo_stack.count() == 0
    editor.make_outer()  # already an outer (the action is disabled; the slot refuses)
    assert said[-1].startswith("Not done") and "already an outer" in said[-1]
    editor.set_contour(0)
    editor.make_hole()
    assert "already a hole" in said[-1]
    # a contour of 3 vertices left: refused, Delete Contour named instead
    lo, hi = b_doc.key(0).offsets[:2]
    editor.set_selection(range(lo, hi - 2))
    assert not editor.delete_selected()
    assert "at least 3 vertices" in said[-1] and "Delete Contour" in said[-1]
    assert doc_bytes(b_doc) == before and b_doc.undo_stack.count() == 0


def test_reverse_contour_turns_a_hole_into_an_outer(editor, b_doc):
    before = doc_bytes(b_doc)
    lo, hi = b_doc.key(0).offsets[1:3]
    editor.set_contour(1)
    editor.set_selection([lo + 3])
    editor.reverse_contour_action.trigger()
    assert b_doc.key(0).holes == (True, False, False) and signs(b_doc) == [-1, 1, 1]
    # vertex 0 kept, the selection follows its vertex
    new = b_doc.key(0).contours()[1]
    old = np.frombuffer(before[0][0][0], complex)[lo:hi]
    assert np.array_equal(new, core.reverse(old))
    assert editor.selection.tolist() == [lo + (hi - lo) - 3]
    assert new[editor.selection[0] - lo] == old[3]
    undo_redo_exact(b_doc, before)
    # the Shape menu's Reverse Direction does the same on a compound key
    b_doc.undo_stack.undo()
    editor.reverse_action.trigger()
    assert b_doc.key(0).holes == (True, False, False)


def test_delete_contour_and_add_contour(editor, b_doc, said):
    before = doc_bytes(b_doc)
    sizes = np.diff(b_doc.key(0).offsets).tolist()
    editor.set_contour(0)
    editor.delete_contour_action.trigger()
    assert b_doc.key(0).holes == (True, False)
    assert np.diff(b_doc.key(0).offsets).tolist() == sizes[1:]
    assert b_doc.undo_stack.undoText() == "Delete contour 1"
    assert said[-1].startswith("Delete contour 1 — Ctrl+Z brings it back")  # said so
    undo_redo_exact(b_doc, before)
    b_doc.undo_stack.undo()
    # a circle at the centre of the view, selected: an outer
    p, room = filled_point(b_doc)
    assert room > 0.02
    half = room * 4  # the circle is 1/16 of the view across: well clear of the outline
    editor.view_box.setRange(xRange=(p.real - half, p.real + half),
                             yRange=(p.imag - half, p.imag + half), padding=0)
    (x0, x1), (y0, y1) = editor.view_box.viewRange()
    centre = complex((x0 + x1) / 2, (y0 + y1) / 2)
    editor.add_contour_action.trigger()
    key = b_doc.key(0)
    assert key.holes == (True, True, False, False) and len(key.offsets) == 5
    circle = key.contours()[3]
    assert circle.size == 32 and signs(b_doc)[3] == 1
    assert abs(circle.mean() - centre) < 1e-9
    assert np.allclose(np.abs(circle - centre), min(x1 - x0, y1 - y0) / 16)
    assert editor.contour == 3 and editor.selection.tolist() == list(range(key.offsets[3],
                                                                           key.offsets[4]))
    assert "Contour 4 added" in said[-1]
    # it lies in the B's filled part: Make Hole cuts it out
    area = key.shape().filled_area
    editor.make_hole_action.trigger()
    assert b_doc.key(0).holes == (True, True, False, True) and signs(b_doc)[3] == -1
    r = min(x1 - x0, y1 - y0) / 16
    hole_area = 32 / 2 * r * r * np.sin(2 * np.pi / 32)
    assert b_doc.key(0).shape().filled_area == pytest.approx(area - 2 * hole_area, rel=1e-9)
    assert b_doc.undo_stack.count() == 2
    b_doc.undo_stack.undo()
    b_doc.undo_stack.undo()
    assert doc_bytes(b_doc) == before
    # far outside the B: it cannot be a hole
    editor.view_box.setRange(xRange=(20, 22), yRange=(20, 22), padding=0)
    editor.add_contour_action.trigger()
    editor.make_hole_action.trigger()
    assert said[-1].startswith("Not done") and "inside no other contour" in said[-1]
    assert b_doc.key(0).holes == (True, True, False, False)


def test_vertex_tools_act_on_the_selected_contour(editor, b_doc, monkeypatch):
    before = doc_bytes(b_doc)
    key = b_doc.key(0)
    lo, hi = key.offsets[1:3]
    hole = key.contours()[1]
    # a double-click on an edge of hole 2 inserts a vertex in it
    mid = 0.5 * (hole[4] + hole[5])
    half = 6 * abs(hole[5] - hole[4])  # zoomed in: the edge is long on screen
    editor.view_box.setRange(xRange=(mid.real - half, mid.real + half),
                             yRange=(mid.imag - half, mid.imag + half), padding=0)
    QTest.qWait(10)
    QTest.mouseDClick(editor.plot_widget.viewport(), Left, Qt.KeyboardModifier.NoModifier,
                      vp(editor, mid))
    after = b_doc.key(0)
    assert np.diff(after.offsets).tolist() == [lo, hi - lo + 1, key.offsets[3] - hi]
    assert after.holes == key.holes
    assert abs(after.points[lo + 5] - mid) < 3 * max(editor.view_box.viewPixelSize())
    assert np.array_equal(after.points[:lo], key.points[:lo])
    assert np.array_equal(after.points[hi + 1:], key.points[hi:])
    assert editor.contour == 1 and editor.selection.tolist() == [lo + 5]
    assert b_doc.undo_stack.count() == 1
    undo_redo_exact(b_doc, before)
    b_doc.undo_stack.undo()
    # delete two vertices of the outer
    editor.set_contour(2)
    editor.set_selection([hi + 1, hi + 2])
    editor.delete_action.trigger()
    assert np.diff(b_doc.key(0).offsets).tolist() == [lo, hi - lo, key.offsets[3] - hi - 2]
    assert b_doc.undo_stack.undoText() == "Delete 2 vertices"
    b_doc.undo_stack.undo()
    # resample hole 1 to 40 by the dialog
    asked = {}

    def ask(parent, n, method="arclength", subject=""):
        asked.update(n=n, subject=subject)
        return 40, "arclength"

    monkeypatch.setattr(ResampleDialog, "ask", staticmethod(ask))
    editor.set_contour(0)
    editor.resample_action.trigger()
    assert asked == {"n": lo, "subject": "Contour 1 has"}
    assert np.diff(b_doc.key(0).offsets).tolist()[0] == 40
    assert signs(b_doc) == [-1, -1, 1]
    assert b_doc.undo_stack.undoText() == "Resample contour 1 to 40"
    b_doc.undo_stack.undo()
    assert doc_bytes(b_doc) == before


def test_align_contour_moves_only_its_start_vertex(editor, b_doc):
    key = b_doc.key(0)
    editor.set_contour(2)  # the B's outer: partner the 8's outer
    told = []
    editor.status_message.connect(told.append)
    assert editor.align_to_other()
    assert b_doc.undo_stack.undoText() == "Align contour 3 to contour 2 of the end shape"
    assert told[-1].startswith("Align contour 3 to contour 2 of the end shape: it now starts")
    new = b_doc.key(0)
    assert new.offsets == key.offsets and new.holes == key.holes
    lo, hi = key.offsets[2:4]
    old_c, new_c = key.points[lo:hi], new.points[lo:hi]
    # the same vertices counted from another start
    s = int(np.nonzero(old_c == new_c[0])[0][0])
    assert np.array_equal(new_c, np.roll(old_c, -s))
    assert np.array_equal(new.points[:lo], key.points[:lo])
    assert s != 0
    # aligned already: nothing pushed, and it says so
    said = []
    editor.status_message.connect(said.append)
    assert not editor.align_to_other()
    assert "already starts where it best matches" in said[-1]
    assert b_doc.undo_stack.count() == 1


def test_context_menu_offers_the_contour_actions(qtbot, editor, b_doc):
    key = b_doc.key(0)
    v = complex(key.points[key.offsets[1] + 2])  # a vertex of hole 2
    editor.set_contour(2)
    view = editor.plot_widget.viewport()
    QTest.mouseClick(view, Qt.MouseButton.RightButton, Qt.KeyboardModifier.NoModifier,
                     vp(editor, v))
    menu = getattr(editor, "_menu", None)
    qtbot.waitUntil(lambda: isinstance(menu, QMenu) and menu.isVisible(), timeout=2000)
    assert editor.contour == 1  # the right click chose the contour under it
    texts = [a.text().replace("&", "") for a in menu.actions() if not a.isSeparator()]
    for t in ("Add Contour", "Delete Contour", "Reverse Contour", "Make Hole",
              "Make Outer", "Delete Vertices"):
        assert t in texts
    menu.close()
    QApplication.processEvents()
    assert doc_bytes(b_doc)[0][0][2] == key.holes and b_doc.undo_stack.count() == 0


def test_single_contour_shape_add_contour_makes_it_compound(qtbot, document, pg_fast_drags):
    ed = CurveEditor(document)
    qtbot.addWidget(ed)
    ed.resize(500, 500)
    ed.show()
    ed.fit()
    assert ed.contour_count() == 1
    assert not ed.make_hole_action.isEnabled() and not ed.delete_contour_action.isEnabled()
    assert not ed.make_outer_action.isEnabled()
    n = document.n()
    before = doc_bytes(document)
    ed.add_contour_action.trigger()
    assert ed.contour_count() == 2 and document.key(0).holes == (False, False)
    assert np.diff(document.key(0).offsets).tolist() == [n, 32]
    assert ed.delete_contour_action.isEnabled()
    ed.delete_contour_action.trigger()  # the selected, new contour
    assert ed.contour_count() == 1 and document.n() == n
    document.undo_stack.undo()
    document.undo_stack.undo()
    assert doc_bytes(document) == before


def test_hovering_a_vertex_names_its_contour(qtbot, editor, b_doc, said):
    key = b_doc.key(0)
    lo = key.offsets[1]
    v = complex(key.points[lo + 7])
    view = editor.plot_widget.viewport()
    QTest.mouseMove(view, vp(editor, v + 0.3))
    QTest.mouseMove(view, vp(editor, v))
    qtbot.waitUntil(lambda: any(m.startswith("Vertex 7 of ") for m in said), timeout=2000)
    msg = next(m for m in said if m.startswith("Vertex 7 of "))
    assert msg.startswith(f"Vertex 7 of {key.offsets[2] - lo} of contour 2 (a hole)")


def test_added_contour_dragged_whole_where_it_lies_on_another(qtbot, editor, b_doc):
    """Second review (issue 15 §6): the contour Add Contour put at the centre of the view
    lay on the B's crossbar; pressing one of its selected vertices there grabbed the
    hole's vertex beneath (nearer by a pixel) and pulled it into a spike."""
    from fdstudio.model import curve_commands as cc
    from fdstudio.model.key_commands import SetKeyCommand
    from fdstudio.ui.theme import HIT_RADIUS_PX

    # a circle where Add Contour used to put it: the view's centre, on the crossbar
    (x0, x1), (y0, y1) = editor.view_box.viewRange()
    middle = complex((x0 + x1) / 2, (y0 + y1) / 2)
    circle = cc.circle_contour(middle, min(x1 - x0, y1 - y0) / 16)
    b_doc.undo_stack.push(SetKeyCommand(b_doc, 0, cc.with_added_contour(b_doc.key(0), circle),
                                        "Add contour"))
    editor.set_contour(3)
    editor.select_all()
    j = editor.contour
    key = b_doc.key(0)
    lo, hi = key.offsets[j], key.offsets[j + 1]
    assert list(editor.selection) == list(range(lo, hi))
    z = np.asarray(b_doc.shape())
    px = np.array([[vp(editor, p).x(), vp(editor, p).y()] for p in z], dtype=float)
    mine, others = np.arange(lo, hi), np.setdiff1d(np.arange(z.size), np.arange(lo, hi))
    d = np.hypot(*(px[mine][:, None, :] - px[others][None, :, :]).transpose(2, 0, 1))
    a, b = np.unravel_index(np.argmin(d), d.shape)
    assert d[a, b] < HIT_RADIUS_PX  # a vertex of the B within reach of the new circle's
    grab = px[others[b]]  # press right on the B's vertex: the circle's is a pixel away
    start = QPoint(round(grab[0]), round(grab[1]))
    q = z[others[b]]
    assert editor.vertex_at(editor.data_to_local(q.real, q.imag)) in set(mine.tolist())
    before = z.copy()
    port = editor.plot_widget.viewport()
    QTest.mousePress(port, Left, Qt.KeyboardModifier.NoModifier, start)
    for k in range(1, 6):
        QTest.mouseMove(port, start + QPoint(0, 12 * k))
    QTest.mouseRelease(port, Left, Qt.KeyboardModifier.NoModifier, start + QPoint(0, 60))
    after = np.asarray(b_doc.shape())
    np.testing.assert_array_equal(after[others], before[others])  # the B untouched
    moved = after[mine] - before[mine]
    np.testing.assert_allclose(moved, moved[0], atol=1e-9)  # the circle moved whole
    assert abs(moved[0]) > 0.05
    assert editor.contour == j and b_doc.undo_stack.count() == 2


def test_double_click_inserts_where_vertices_are_close(qtbot, editor, b_doc, said):
    """Second review: in the window at 1024×700 the curve pane is about 420×350 and the
    B's outline has a vertex every 3 pixels; every point of an edge was within the hit
    radius of a vertex, and each double-click said "Double-click an edge, between
    vertices" — nothing could be inserted on the B at all."""
    editor.resize(420, 350)
    QTest.qWait(20)
    editor.fit()
    QTest.qWait(20)
    key = b_doc.key(0)
    lo, hi = key.offsets[2:4]
    outer = key.contours()[2]
    px = np.array([[vp(editor, p).x(), vp(editor, p).y()] for p in outer], dtype=float)
    edge = np.hypot(*(np.roll(px, -1, axis=0) - px).T)
    assert np.median(edge) < 4  # dense on screen, as in the window
    k = int(np.argmax(edge < 4))
    mid = 0.5 * (outer[k] + outer[(k + 1) % outer.size])
    QTest.mouseDClick(editor.plot_widget.viewport(), Left, Qt.KeyboardModifier.NoModifier,
                      vp(editor, mid))
    after = b_doc.key(0)
    assert after.offsets[3] - after.offsets[2] == hi - lo + 1
    new = after.points[lo:lo + hi - lo + 1]
    assert np.min(np.abs(new - mid)) < 2 * max(editor.view_box.viewPixelSize())
    assert b_doc.undo_stack.undoText() == "Insert vertex"
    assert said[-1] == (f"Vertex inserted: {k + 2} of {hi - lo + 1} of contour 3 — Ctrl+Z "
                        "removes it")
    # zoomed in, the edges are long: right on a vertex it says to aim beside it
    QTest.qWait(10)  # the edit's follow-the-shape look is over
    v = outer[40]
    half = 3 * abs(outer[41] - outer[40])
    editor.view_box.setRange(xRange=(v.real - half, v.real + half),
                             yRange=(v.imag - half, v.imag + half), padding=0)
    QTest.qWait(10)
    v = b_doc.key(0).contours()[2][41 if k < 40 else 40]  # the same vertex
    QTest.mouseDClick(editor.plot_widget.viewport(), Left, Qt.KeyboardModifier.NoModifier,
                      vp(editor, v))
    assert b_doc.undo_stack.count() == 1
    assert "beside a vertex" in said[-1]


def test_resample_says_what_it_did(editor, b_doc, said):
    """Second review: Resample to N… closed without a word (and an unchanged N did nothing
    silently)."""
    editor.set_contour(2)
    assert not editor.resample(282)
    assert said[-1] == "Not done: contour 3 has 282 vertices already"
    assert b_doc.undo_stack.count() == 0
    assert editor.resample(64)
    assert np.diff(b_doc.key(0).offsets).tolist()[2] == 64
    assert said[-1] == "Contour 3 resampled to 64 vertices (it had 282) — Ctrl+Z undoes it"


def test_sketch_on_a_compound_key_redraws_the_selected_contour(editor, b_doc, said):
    """Second review: Sketch (D) on the B cut the one stroke at the old contours' lengths —
    the first 123 stroke points became hole 1, the next 107 hole 2, the rest the outer."""
    before = b_doc.key(0)
    editor.set_contour(1)  # the upper hole
    lo, hi = before.offsets[1:3]
    c = before.contours()[1].mean()
    r = 0.6 * float(np.min(np.abs(before.contours()[1] - c)))  # well inside the old hole
    editor.set_tool("sketch")
    t = np.linspace(0, 2 * np.pi, 40)[:-2]
    stroke = [vp(editor, c + r * np.exp(1j * a)) for a in t]
    port = editor.plot_widget.viewport()
    QTest.mousePress(port, Left, Qt.KeyboardModifier.NoModifier, stroke[0])
    for p in stroke[1:]:
        QTest.mouseMove(port, p)
    QTest.mouseRelease(port, Left, Qt.KeyboardModifier.NoModifier, stroke[-1])
    after = b_doc.key(0)
    assert after.offsets == before.offsets and after.holes == before.holes
    for j in (0, 2):  # the other contours untouched
        np.testing.assert_array_equal(after.contours()[j], before.contours()[j])
    hole = after.contours()[1]
    pix = max(editor.view_box.viewPixelSize())
    assert np.abs(np.abs(hole - c) - r).max() < 4 * pix  # the stroke, whole
    assert signs(b_doc)[1] == -1  # still a hole: clockwise
    assert b_doc.undo_stack.count() == 1 and b_doc.undo_stack.undoText() == "Sketch contour 2"
    assert said[-1].startswith("Sketched contour 2: a closed curve of 107 vertices, still a hole")
    b_doc.undo_stack.undo()
    assert doc_bytes(b_doc)[0][0][0] == before.points.tobytes()


def test_add_contour_lands_clear_of_the_outlines(editor, b_doc, said):
    """Second review: at the default view the circle landed on the B's crossbar, crossing
    its outline (the animation crossed itself from frame 0); it goes to the nearest place
    clear of every outline, in view."""
    (x0, x1), (y0, y1) = editor.view_box.viewRange()
    middle = complex((x0 + x1) / 2, (y0 + y1) / 2)
    r = min(x1 - x0, y1 - y0) / 16
    outlines = np.asarray(b_doc.shape())
    assert np.min(np.abs(outlines - middle)) < r  # the view's centre is on the B
    assert editor.add_contour()
    key = b_doc.key(0)
    circle = key.contours()[3]
    c = circle.mean()
    assert np.min(np.abs(outlines - c)) >= 1.5 * r - 1e-9  # clear of every old vertex
    assert x0 < circle.real.min() and circle.real.max() < x1
    assert y0 < circle.imag.min() and circle.imag.max() < y1
    assert abs(c - middle) < 8 * 1.25 * r * 1.5
    assert "clear of the other outlines" in said[-1]
    # the key's contours do not cross one another
    from fdstudio.core.compound_quality import contour_crossings

    assert int(contour_crossings(np.asarray(b_doc.shape())[None, :], key.offsets).sum()) == 0


def test_a_preset_on_a_compound_key_is_one_contour(editor, b_doc):
    """Second review: Shape ▸ Preset ▸ Circle on the B kept the B's three contours and cut
    the circle's 512 vertices into them (three arcs, two of them 'holes')."""
    before = doc_bytes(b_doc)
    assert editor.apply_preset("circle")
    key = b_doc.key(0)
    assert key.holes == (False,) and key.offsets == (0, 512)
    np.testing.assert_allclose(key.points, core.preset("circle", 512))
    assert b_doc.undo_stack.undoText() == "New Circle shape"
    assert b_doc.key(1).holes == before[0][1][2]  # the 8 is as it was
    assert editor.contour == 0 and editor.contour_count() == 1
    b_doc.undo_stack.undo()
    assert doc_bytes(b_doc) == before
