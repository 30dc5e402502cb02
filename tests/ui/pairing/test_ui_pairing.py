"""The pairing view (issue 12 §3): contours drawn in their pair's colour with a line to
their partner, unmatched ones dashed with a note; re-pairing by two clicks, unpairing and
going back to automatic pairs; pins placed by two clicks, dragged along their outline and
deleted — each one undoable step, every refusal a message with the document unchanged."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from PySide6.QtCore import QPoint, QPointF, Qt
from PySide6.QtGui import QKeySequence
from PySide6.QtTest import QTest

from fdstudio import core
from fdstudio.core.pins import snap
from fdstudio.io.project import load_project
from fdstudio.model.keyframes import Key
from fdstudio.ui.pairing import PairingView, PairingWindow, edits, open_pairing_window
from fdstudio.ui.pairing.edits import PairingError
from fdstudio.ui.pairing.view import NOTE_GROWS, NOTE_SHRINKS

EXAMPLES = Path(__file__).resolve().parents[3] / "resources" / "examples"
Left = Qt.MouseButton.LeftButton
Right = Qt.MouseButton.RightButton


def _open(document, name):
    document.load_state(load_project(EXAMPLES / name), str(EXAMPLES / name))
    return document


@pytest.fixture
def hi(document):
    return _open(document, "compound-Hi-to-Oh.fdstudio")


@pytest.fixture
def arrow(document):
    return _open(document, "compound-pins-untwist.fdstudio")


def _view(qtbot, document) -> PairingView:
    view = PairingView(document)
    qtbot.addWidget(view)
    view.resize(900, 520)
    view.show()
    qtbot.waitExposed(view)
    view.fit()
    QTest.qWait(20)
    return view


def vp(view, z: complex, side: str = "start") -> QPoint:
    """The viewport pixel of point z of ``side``'s key."""
    if side == "end":
        z = z + view.offset
    scene = view.view_box.mapViewToScene(QPointF(z.real, z.imag))
    return view.plot_widget.mapFromScene(scene)


def click(view, z, side="start", button=Left):
    QTest.mouseClick(view.plot_widget.viewport(), button, Qt.KeyboardModifier.NoModifier,
                     vp(view, z, side))
    view.flush()


def drag(view, z0, z1, side="start"):
    port = view.plot_widget.viewport()
    a, b = vp(view, z0, side), vp(view, z1, side)
    QTest.mousePress(port, Left, Qt.KeyboardModifier.NoModifier, a)
    for t in np.linspace(0, 1, 6)[1:]:
        QTest.mouseMove(port, QPoint(round(a.x() + t * (b.x() - a.x())),
                                     round(a.y() + t * (b.y() - a.y()))))
    QTest.mouseRelease(port, Left, Qt.KeyboardModifier.NoModifier, b)
    view.flush()


def _pen(item):
    return item.pen().color().name(), item.pen().style()


# -- drawing ----------------------------------------------------------------------------


def test_hi_to_oh_drawn_with_partners_in_one_colour(qtbot, hi):
    view = _view(qtbot, hi)
    lay = view.lay
    assert lay.name == "Key 1 → Key 2" and view.header.text() == "Key 1 → Key 2"
    assert set(lay.pairs) == {(0, 1), (1, 2), (2, None), (None, 0)}  # as matched
    assert len(view.contour_items["start"]) == 3 and len(view.contour_items["end"]) == 3
    for i, j in lay.pairs:
        if i is not None and j is not None:  # partners: one colour, solid outlines
            a, b = _pen(view.contour_items["start"][i]), _pen(view.contour_items["end"][j])
            assert a == b and a[1] == Qt.PenStyle.SolidLine
    colours = {_pen(view.contour_items["start"][i])[0] for i in range(3)}
    assert len(colours) == 3  # three pairs, three colours
    # the i's dot shrinks to a point, the O's counter grows from one: dashed and noted
    assert _pen(view.contour_items["start"][2])[1] == Qt.PenStyle.DashLine
    assert _pen(view.contour_items["end"][0])[1] == Qt.PenStyle.DashLine
    assert sorted(n.toPlainText() for n in view.note_items) == sorted([NOTE_SHRINKS,
                                                                        NOTE_GROWS])
    assert len(view.link_items) == 4 and len(view.place_items) == 2
    styles = sorted(int(link.opts["pen"].style().value) for link in view.link_items)
    assert styles == sorted([Qt.PenStyle.SolidLine.value] * 2 + [Qt.PenStyle.DashLine.value] * 2)
    # the solid link runs from the H's centroid to the O's (moved right)
    h = next(link for link in view.link_items
             if link.opts["pen"].color().name() == _pen(view.contour_items["start"][0])[0])
    x, y = h.getData()
    np.testing.assert_allclose([x[0], y[0]], [lay.start[0].mean().real, lay.start[0].mean().imag])
    end = lay.end[1].mean() + view.offset
    np.testing.assert_allclose([x[1], y[1]], [end.real, end.imag])


def test_end_key_drawn_to_the_right_without_overlap(qtbot, hi):
    view = _view(qtbot, hi)
    right_of_start = max(float(z.real.max()) for z in view.lay.start)
    left_of_end = min(float((z + view.offset).real.min()) for z in view.lay.end)
    assert left_of_end > right_of_start
    assert right_of_start < view.divider < left_of_end


def test_a_hole_stays_empty_in_its_outer_fill(qtbot, document):
    view = _view(qtbot, _open(document, "compound-B-to-8.fdstudio"))
    lay = view.lay
    outer = lay.start_holes.index(False)
    hole = lay.start_holes.index(True)
    path = view.contour_items["start"][outer].path()
    inside_hole = lay.start[hole].mean()
    assert not path.contains(QPointF(inside_hole.real, inside_hole.imag))
    assert view.contour_items["start"][hole].path().contains(
        QPointF(inside_hole.real, inside_hole.imag))


# -- pairs ------------------------------------------------------------------------------


def test_repair_by_two_clicks_is_one_undoable_step(qtbot, hi):
    view = _view(qtbot, hi)
    before = hi.keyframes
    count = hi.undo_stack.count()
    click(view, view.lay.start[0].mean())  # the H (its crossbar)
    assert view.selected == ("start", 0)
    h = view.lay.end[2]  # the h, on the right
    click(view, h[int(np.argmin(h.real))], "end")
    assert hi.undo_stack.count() == count + 1
    assert hi.segment(0).pairs == ((0, 2),)
    assert view.lay.partner("start", 0) == 2
    assert _pen(view.contour_items["start"][0])[0] == _pen(view.contour_items["end"][2])[0]
    hi.undo_stack.undo()
    view.flush()
    assert hi.keyframes == before and view.lay.partner("start", 0) == 1
    hi.undo_stack.redo()
    view.flush()
    assert hi.segment(0).pairs == ((0, 2),) and view.lay.partner("start", 0) == 2


def test_outer_with_hole_refused_and_nothing_changes(qtbot, hi):
    view = _view(qtbot, hi)
    before, count = hi.keyframes, hi.undo_stack.count()
    dot = view.lay.start[2]
    click(view, dot.mean())
    click(view, view.lay.end[0][0], "end")  # the O's counter: a hole
    assert "holes pair with holes" in view.message.text()
    assert hi.keyframes == before and hi.undo_stack.count() == count
    with pytest.raises(PairingError, match="holes pair with holes"):
        edits.pair_contours(hi, 2, 0)


def test_unpair_then_automatic_again(qtbot, hi):
    view = _view(qtbot, hi)
    click(view, view.lay.start[1].mean())  # the i's stem
    view.unpair_button.click()
    view.flush()
    assert hi.segment(0).pairs == ((1, None),)
    assert view.lay.partner("start", 1) is None
    assert _pen(view.contour_items["start"][1])[1] == Qt.PenStyle.DashLine
    assert view.auto_button.isEnabled()
    view.auto_button.click()
    view.flush()
    assert hi.segment(0).pairs == () and view.lay.partner("start", 1) == 2
    assert hi.undo_stack.count() == 2
    hi.undo_stack.undo()
    assert hi.segment(0).pairs == ((1, None),)
    with pytest.raises(PairingError, match="no partner already"):
        edits.unpair_contour(hi, "start", 1)


def test_repair_drops_pins_whose_pair_changed(hi):
    lay = edits.layout(hi)
    stem, h = lay.start[1], lay.end[2]
    hi.undo_stack.push(edits.add_pin(hi, stem[0], h[0]))
    assert len(hi.segment(0).pins) == 1
    cmd = edits.pair_contours(hi, 1, 1)  # the stem now becomes the O
    assert "pin a removed" in cmd.text()
    hi.undo_stack.push(cmd)
    assert hi.segment(0).pins == () and hi.segment(0).pairs == ((1, 1),)
    hi.undo_stack.undo()
    assert len(hi.segment(0).pins) == 1 and hi.segment(0).pairs == ()


# -- pins -------------------------------------------------------------------------------


def test_pin_placed_by_two_clicks_snapped_and_lettered(qtbot, document):
    view = _view(qtbot, document)  # star → heart, a version-1 document
    assert document.keyframes.as_drawn
    view.pin_button.click()
    assert view.tool == "pin"
    a = document.key(0).points
    b = document.key(1).points
    click(view, a[3] + 0.002)
    assert view.pending is not None and view.pending[0] == "start"
    click(view, b[10] - 0.002, "end")
    pins = document.segment(0).pins
    assert len(pins) == 1 and document.undo_stack.count() == 1
    (x0, y0), (x1, y1) = pins[0]
    pa, pb = complex(x0, y0), complex(x1, y1)
    assert abs(pa - snap(a, pa)) < 1e-12 and abs(pb - snap(b, pb)) < 1e-12  # on the outlines
    px = 2 * view._radius() / 8  # two pixels, in data units (the click is a pixel)
    assert abs(pa - snap(a, a[3] + 0.002)) < px and abs(pb - snap(b, b[10] - 0.002)) < px
    assert [t.toPlainText() for t in view.pin_letters] == ["a", "a"]
    # the matching honours it: the pinned points are one vertex of both (docs/math.md §16)
    za, zb = document.matched_pair()
    k = int(np.argmin(np.abs(za - complex(x0, y0))))
    assert abs(za[k] - complex(x0, y0)) < 1e-9 and abs(zb[k] - complex(x1, y1)) < 1e-9
    document.undo_stack.undo()
    view.flush()
    assert document.segment(0).pins == () and view.pin_letters == []


def test_crossed_pin_refused_with_the_core_message(qtbot, arrow):
    view = _view(qtbot, arrow)
    before, count = arrow.keyframes, arrow.undo_stack.count()
    assert [t.toPlainText() for t in view.pin_letters] == ["a", "a", "b", "b", "c", "c"]
    view.set_tool("pin")
    # a point on the shaft's lower edge, sent to the shaft's other edge: crosses b/c
    start, end = view.lay.start[0], view.lay.end[0]
    click(view, snap(start, -0.3 - 0.15j))
    click(view, snap(end, -0.15 - 0.3j), "end")
    assert "crossed" in view.message.text()
    assert arrow.keyframes == before and arrow.undo_stack.count() == count
    assert len(view.lay.pins) == 3


def test_pin_dragged_along_its_outline_is_one_step(qtbot, arrow, pg_fast_drags):
    view = _view(qtbot, arrow)
    before = arrow.segment(0).pins
    tip = view.lay.pins[0].a
    target = 0.75 + 0.45j  # off the outline, near the head's upper edge
    drag(view, tip, target)
    pins = arrow.segment(0).pins
    assert arrow.undo_stack.count() == 1
    moved = complex(*pins[0][0])
    assert abs(moved - tip) > 0.1
    assert abs(moved - snap(view.lay.start[0], moved)) < 1e-12  # on the outline
    px = view._radius() / 8 * 3  # a few pixels, in data units
    assert abs(moved - snap(view.lay.start[0], target)) < px
    assert pins[1:] == before[1:] and pins[0][1] == before[0][1]
    arrow.undo_stack.undo()
    assert arrow.segment(0).pins == before


def test_pin_dragged_across_another_refused(qtbot, arrow, pg_fast_drags):
    view = _view(qtbot, arrow)
    before = arrow.keyframes
    b = view.lay.pins[1].b  # the end tail's corner b
    # dragged from the tail's corner, up the shaft and over the tip, to the shaft's other
    # edge: a now comes between b and c on the end outline, not on the start one
    drag(view, b, -0.15 + 0.0j, "end")
    assert arrow.keyframes == before and arrow.undo_stack.count() == 0
    assert "crossed" in view.message.text()
    assert [complex(*p[1]) for p in arrow.segment(0).pins][1] == b


def test_pin_deleted_by_delete_key_and_menu(qtbot, arrow):
    view = _view(qtbot, arrow)
    c = view.lay.pins[2].a
    click(view, c)
    assert view.selected_pin == 2
    QTest.keyClick(view, Qt.Key.Key_Delete)
    view.flush()
    assert len(arrow.segment(0).pins) == 2 and arrow.undo_stack.count() == 1
    menu = view.pin_menu(0)
    menu.actions()[0].trigger()
    view.flush()
    assert len(arrow.segment(0).pins) == 1 and arrow.undo_stack.count() == 2
    assert [t.toPlainText() for t in view.pin_letters] == ["a", "a"]  # b is now a
    arrow.undo_stack.undo()
    arrow.undo_stack.undo()
    assert len(arrow.segment(0).pins) == 3


def test_cancelled_drag_pushes_nothing(qtbot, arrow, pg_fast_drags):
    view = _view(qtbot, arrow)
    before = arrow.keyframes
    port = view.plot_widget.viewport()
    a = vp(view, view.lay.pins[0].a)
    QTest.mousePress(port, Left, Qt.KeyboardModifier.NoModifier, a)
    QTest.mouseMove(port, a + QPoint(30, -20))
    QTest.mouseMove(port, a + QPoint(40, -30))
    view.cancel()
    QTest.mouseRelease(port, Left, Qt.KeyboardModifier.NoModifier, a + QPoint(40, -30))
    assert arrow.keyframes == before and arrow.undo_stack.count() == 0


# -- the window -------------------------------------------------------------------------


def test_window_follows_the_current_segment_and_fits(qtbot, document):
    _open(document, "cycle-circle-star-heart.fdstudio")
    win = PairingWindow(document)
    qtbot.addWidget(win)
    win.show()
    assert win.windowTitle().endswith("Key 1 → Key 2")
    assert win.width() <= 1024 and win.height() <= 700
    hint = win.minimumSizeHint()
    assert hint.width() <= 1024 and hint.height() <= 700
    document.set_current_key(1)
    win.view.flush()
    assert win.windowTitle().endswith("Key 2 → Key 3")
    assert win.view.header.text() == "Key 2 → Key 3"
    document.set_current_key(2)  # the loop's closing segment: shown, not edited
    win.view.flush()
    assert win.view.lay.name == "Key 3 → Key 1" and not win.view.lay.editable
    with pytest.raises(PairingError, match="closing segment"):
        edits.add_pin(document, 1 + 0j, 1 + 0j)


def test_ctrl_z_in_the_window_undoes(qtbot, arrow):
    parent = _parent(qtbot)
    said = []
    win = open_pairing_window(parent, arrow, said.append)
    win.view.delete_selected_pin()  # nothing selected: a message, nothing else
    assert said == ["Click a pin to select it first."] and arrow.undo_stack.count() == 0
    arrow.undo_stack.push(edits.delete_pin(arrow, 0))
    assert len(arrow.segment(0).pins) == 2
    assert QKeySequence(QKeySequence.StandardKey.Undo) in win.undo_action.shortcuts()
    assert win.undo_action.toolTip() == "Undo " + arrow.undo_stack.undoText()
    win.undo_action.trigger()
    assert len(arrow.segment(0).pins) == 3
    assert open_pairing_window(parent, arrow) is win  # one window per parent


def _parent(qtbot):
    from PySide6.QtWidgets import QWidget

    w = QWidget()
    qtbot.addWidget(w)
    return w


def test_hovering_a_pin_shows_a_hand(qtbot, arrow, pg_fast_drags):
    view = _view(qtbot, arrow)
    port = view.plot_widget.viewport()
    QTest.mouseMove(port, vp(view, -0.3 + 0j))
    QTest.qWait(30)
    assert view.view_box.cursor().shape() != Qt.CursorShape.OpenHandCursor
    QTest.mouseMove(port, vp(view, view.lay.pins[0].b, "end"))
    QTest.qWait(30)
    assert view.view_box.cursor().shape() == Qt.CursorShape.OpenHandCursor


def test_window_shows_the_document_opened_next(qtbot, arrow):
    win = PairingWindow(arrow)
    qtbot.addWidget(win)
    win.show()
    assert len(win.view.lay.pins) == 3
    _open(arrow, "compound-B-to-8.fdstudio")  # File ▸ Open into the same document
    win.view.flush()
    assert win.view.lay.pins == () and len(win.view.contour_items["start"]) == 3
    assert win.windowTitle().endswith("Key 1 → Key 2")


def test_follows_a_key_edited_elsewhere(qtbot, hi):
    view = _view(qtbot, hi)
    shape = hi.key_shape(1)
    moved = [z + 0.5 for z in shape.contours]  # the end key moved right, as in the editor
    hi.apply_key(1, Key.from_shape(core.Shape(moved, shape.holes)))
    qtbot.waitUntil(lambda: not view._dirty, timeout=1000)
    np.testing.assert_allclose(view.lay.end[0], moved[0])
    hi.begin_preview("end")  # a drag: redraws come a few times a second, and at its end
    hi.apply_key(1, Key.from_shape(shape))
    assert view._dirty
    hi.end_preview("end")
    qtbot.waitUntil(lambda: not view._dirty, timeout=1000)
    np.testing.assert_allclose(view.lay.end[0], shape.contours[0])


def test_either_side_first_and_esc(qtbot, hi):
    view = _view(qtbot, hi)
    h = view.lay.end[2]
    click(view, h[int(np.argmin(h.real))], "end")  # the h first, then the H
    assert view.selected == ("end", 2)
    QTest.keyClick(view, Qt.Key.Key_Escape)
    assert view.selected is None and hi.undo_stack.count() == 0
    click(view, h[int(np.argmin(h.real))], "end")
    click(view, view.lay.start[0].mean())
    assert hi.segment(0).pairs == ((0, 2),)
    # a pin begun on the right, finished on the left
    view.set_tool("pin")
    lay = view.lay
    click(view, lay.end[2][5], "end")
    assert view.pending is not None and view.pending[:2] == ("end", 2)
    click(view, lay.start[1][0])  # not the h's partner now (that is the H): refused
    assert "partner" in view.message.text() and len(hi.segment(0).pins) == 0
    click(view, lay.start[0][3])
    pins = hi.segment(0).pins
    assert len(pins) == 1 and hi.undo_stack.count() == 2
    a, b = (complex(*p) for p in pins[0])
    px = 2 * view._radius() / 8
    assert abs(a - lay.start[0][3]) < px and abs(b - lay.end[2][5]) < px


# -- second review (issue 15 §6): what a new user met in the window ------------------------


def test_window_undo_buttons_keep_their_labels(qtbot, arrow):
    """The toolbar's Undo/Redo say the command in their tooltip, not on the button (a
    label "Undo Key 1 → Key 2: delete pin a" pushed Redo and Fit sideways)."""
    win = PairingWindow(arrow)
    qtbot.addWidget(win)
    win.show()
    assert not win.undo_action.isEnabled() and not win.redo_action.isEnabled()
    arrow.undo_stack.push(edits.delete_pin(arrow, 0))
    assert win.undo_action.text() == "Undo" and win.undo_action.isEnabled()
    assert win.undo_action.toolTip() == "Undo " + arrow.undo_stack.undoText()
    assert "delete pin a" in win.undo_action.toolTip()
    win.undo_action.trigger()
    assert len(arrow.segment(0).pins) == 3
    assert win.redo_action.text() == "Redo" and win.redo_action.isEnabled()
    assert QKeySequence("Ctrl+Y") in win.redo_action.shortcuts()
    win.redo_action.trigger()
    assert len(arrow.segment(0).pins) == 2


def test_message_after_undo_is_not_the_stale_one(qtbot, hi):
    view = _view(qtbot, hi)
    click(view, view.lay.start[0].mean())  # the H, then the h
    h = view.lay.end[2]
    click(view, h[int(np.argmin(h.real))], "end")
    assert "Ctrl+Z undoes it" in view.message.text()
    hi.undo_stack.undo()
    view.flush()
    assert view.message.text().startswith("Undone: ")
    assert "Ctrl+Z undoes it" not in view.message.text()
    hi.undo_stack.redo()
    view.flush()
    assert "Ctrl+Z undoes it" not in view.message.text()


def test_pin_deleted_from_its_menu_leaves_no_pin_selected(qtbot, arrow):
    """Deleting pin a from its menu once left index 0 selected: pin b, now lettered a,
    showed selected and a Delete took it too."""
    view = _view(qtbot, arrow)
    click(view, view.lay.pins[0].a, button=Right)  # selects a, would open its menu
    QTest.qWait(10)
    for m in view.findChildren(type(view.pin_menu(0))):
        m.close()
    assert view.selected_pin == 0
    menu = view.pin_menu(0)
    assert [a.text() for a in menu.actions()] == ["Delete Pin a", "Clear Pins"]
    menu.actions()[0].trigger()
    view.flush()
    assert len(arrow.segment(0).pins) == 2
    assert view.selected_pin is None and not view.delete_pin_button.isEnabled()
    QTest.keyClick(view, Qt.Key.Key_Delete)
    assert len(arrow.segment(0).pins) == 2 and arrow.undo_stack.count() == 1


def test_closing_segment_says_so_and_the_pair_tool_picks_nothing(qtbot, document):
    _open(document, "cycle-circle-star-heart.fdstudio")
    view = _view(qtbot, document)
    assert "closing segment" not in view.message.text()
    document.set_current_key(2)  # Key 3 → Key 1, the loop's closing segment
    view.flush()
    assert "closing segment" in view.message.text()
    click(view, view.lay.start[0].mean())
    assert view.selected is None and "closing segment" in view.message.text()
    assert document.undo_stack.count() == 0


def test_key_names_on_one_line(qtbot, document):
    _open(document, "compound-B-to-8.fdstudio")  # the 8 is taller than the B
    view = _view(qtbot, document)
    a, b = (t.pos() for t in view.drawing.key_labels)
    assert a.y() == b.y() and a.x() < b.x()


def test_a_faint_line_divides_the_two_keys(qtbot, hi):
    view = _view(qtbot, hi)
    line = view.drawing.divider_item
    assert line is not None and line.value() == pytest.approx(view.divider)
    start_right = max(float(c.real.max()) for c in view.lay.start)
    end_left = min(float((c + view.offset).real.min()) for c in view.lay.end)
    assert start_right < line.value() < end_left
    assert line.pen.style() == Qt.PenStyle.DashLine and line.pen.color().alpha() < 128


def test_one_contour_each_says_there_is_nothing_to_pair(qtbot, arrow):
    view = _view(qtbot, arrow)
    assert "nothing to pair" in view.message.text()
    view.set_tool("pin")
    assert view.message.text().startswith("Pin: click")
    view.set_tool("pair")
    assert "nothing to pair" in view.message.text()


def test_opening_another_document_clears_the_stack_quietly(qtbot, hi):
    view = _view(qtbot, hi)
    click(view, view.lay.start[0].mean())
    h = view.lay.end[2]
    click(view, h[int(np.argmin(h.real))], "end")
    assert hi.undo_stack.count() == 1
    _open(hi, "compound-B-to-8.fdstudio")  # the stack is cleared: index 1 → 0, no command
    view.flush()
    assert hi.undo_stack.count() == 0
    assert not view.message.text().startswith("Undone")


def test_a_picked_hole_is_called_a_hole(qtbot, document):
    _open(document, "compound-B-to-8.fdstudio")  # holes 1 and 2, outer 3
    view = _view(qtbot, document)
    hole = view.lay.start[1]
    click(view, hole[int(np.argmin(hole.real))])
    assert view.selected == ("start", 1)
    assert view.message.text().startswith("Start hole 2 selected")
