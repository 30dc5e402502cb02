"""The window fits a 1024×700 screen in every mode: minimum size, no overlapping widgets,
plots tall enough to read, the toolbar without an overflow, the timeline rows still."""

from __future__ import annotations

import pytest
from PySide6.QtCore import QSize, Qt
from PySide6.QtWidgets import QComboBox, QToolButton, QWidget

from fdstudio.core.modes import MODES
from fdstudio.io.project import load_project
from fdstudio.model import SetSettingsCommand
from fdstudio.resources import resource_path
from fdstudio.ui.main_window import DEFAULT_SIZE, FRAME_MARGIN, fitted_size

SMALL = QSize(1024, 700)


def _set_mode(window, mode: str, **more) -> None:
    doc = window.document
    doc.undo_stack.push(SetSettingsCommand(doc, doc.settings.replace(mode=mode, **more)))


@pytest.mark.parametrize("mode", MODES)
def test_every_mode_fits_1024_by_700(window, qtbot, mode, fits_small_screen, overlaps,
                                     readable_at_minimum):
    _set_mode(window, mode)
    qtbot.wait(10)
    hint = window.minimumSizeHint()
    assert fits_small_screen(hint), hint
    window.resize(SMALL)
    qtbot.wait(20)
    assert window.size() == SMALL
    assert overlaps(window) == []
    # the plots can be read at that size, and at the least size the window can have
    assert window.spectrum.plots.amp_vb.sceneBoundingRect().height() >= 120
    assert window.timeline.plots.view.height() >= 120
    assert window.curve_editor.height() >= 120
    readable_at_minimum(window, qtbot)


@pytest.mark.parametrize("example", ["letters-S-U-N", "compound-B-to-8", "fig3-casting"])
def test_several_and_compound_keys_fit_a_framed_1024_by_700_in_every_mode(window, qtbot, example,
                                                                          fits_small_screen,
                                                                          readable_at_minimum):
    """Several keys (the segment label), compound keys (the contour chooser): in every
    mode of every segment the window and its frame fit the screen, so the first start on
    a 1024×700 screen opens at its final size and never grows past the screen."""
    doc = window.document
    doc.load_state(load_project(resource_path("examples") / f"{example}.fdstudio"))
    qtbot.wait(10)
    for mode in MODES:
        for i in range(doc.segment_count()):
            doc.set_current_key(i)
            _set_mode(window, mode)
            qtbot.wait(1)
            hint = window.minimumSizeHint()
            assert fits_small_screen(hint), (mode, i, hint)
    readable_at_minimum(window, qtbot)


def test_casting_with_a_drawn_law_and_an_error_fits_too(window, qtbot, fits_small_screen, overlaps,
                                                        readable_at_minimum):
    _set_mode(window, "cast", law="curve", law_points=((0.3, 0.4), (0.7, 0.6)),
              phase_modes=("hfs", "linear", "polar"))
    c = window.timeline.controls
    c.message.setText("Q1 + Q2 + Q3 must be Q: a long message that once widened the window")
    qtbot.wait(10)
    hint = window.minimumSizeHint()
    assert fits_small_screen(hint), hint
    window.resize(SMALL)
    qtbot.wait(20)
    assert overlaps(window) == []
    readable_at_minimum(window, qtbot)


def test_timeline_rows_stay_still_when_the_mode_or_law_changes(window, qtbot):
    window.resize(SMALL)
    tl = window.timeline
    places = []
    for mode, law in (("linear", "uniform"), ("hfs", "linear"), ("cast", "curve"),
                      ("polar", "ease"), ("auto", "uniform")):
        more = {"law_points": ((0.3, 0.4), (0.7, 0.6))} if law == "curve" else {}
        _set_mode(window, mode, law=law, **more)
        qtbot.wait(10)
        places.append((tl.tabs.geometry(), tl.controls.mode.geometry(),
                       tl.controls.law.geometry(), tl.scrubber.mapTo(tl, tl.scrubber.pos())))
    assert all(p == places[0] for p in places), places


@pytest.mark.parametrize("width", [1024, 1280, 1600])
def test_toolbar_has_no_overflow_and_icons(window, qtbot, width):
    window.resize(width, 700)
    qtbot.wait(20)
    ext = [b for b in window.toolbar.findChildren(QToolButton)
           if b.objectName() == "qt_toolbar_ext_button"]
    assert not any(b.isVisible() for b in ext)
    actions = [a for a in window.toolbar.actions() if not a.isSeparator()]
    assert all(not a.icon().isNull() for a in actions)
    beside = [a for a in actions if window.toolbar.widgetForAction(a).toolButtonStyle()
              == Qt.ToolButtonStyle.ToolButtonTextBesideIcon]
    if width >= 1280:
        assert len(beside) >= 6  # the tools at least are named


def test_opens_at_a_size_that_fits_the_screen():
    assert fitted_size(QSize(2560, 1440), QSize(800, 600)) == DEFAULT_SIZE
    small = fitted_size(SMALL, QSize(843, 690))
    assert small.width() <= 1024 and small.height() <= 700
    assert small.width() >= 843 and small.height() >= 660 - 40
    # a window whose minimum fits inside the frame opens at 1008×660: framed, the screen
    assert fitted_size(SMALL, QSize(941, 650)) == SMALL - FRAME_MARGIN


def test_a_saved_size_larger_than_the_screen_is_not_restored(make_main_window, tmp_path):
    big = make_main_window(show=False, autosave_path=tmp_path / "a.fdstudio")
    screen = big.screen().availableGeometry()
    big.resize(screen.width() + 600, screen.height() + 400)
    big.save_settings()
    again = make_main_window(show=False, autosave_path=tmp_path / "b.fdstudio")
    assert again.width() <= max(screen.width(), again.minimumSizeHint().width())
    assert again.height() <= max(screen.height(), again.minimumSizeHint().height())


def test_compare_view_has_room_for_both_sides(window, qtbot):
    window.document.set_view(compare=True)
    tl = window.timeline
    qtbot.waitUntil(tl.compare_window.isVisible)
    assert tl.compare.isVisible()
    left = tl.compare.left.plot.sceneBoundingRect()
    right = tl.compare.right.plot.sceneBoundingRect()
    assert min(left.width(), right.width()) >= 300 and min(left.height(), right.height()) >= 300
    tl.compare_window.close()
    assert window.document.view.compare is False


def _texts(window):
    from PySide6.QtGui import QAction

    for a in window.findChildren(QAction):
        yield f"action {a.text()!r}", (a.text(), a.toolTip(), a.statusTip(), a.whatsThis())
    for w in window.findChildren(QWidget):
        yield type(w).__name__, (w.toolTip(), w.whatsThis(), getattr(w, "text", lambda: "")())
    for box in window.findChildren(QComboBox):
        for i in range(box.count()):
            yield "combo item", (box.itemText(i), str(box.itemData(i, Qt.ItemDataRole.ToolTipRole)
                                                      or ""))


def test_what_users_read_has_no_raw_notation_or_doc_references(window):
    """Unicode math, not TeX (“e^{jπ/3}”); words, not “docs/math.md §10”."""
    bad = []
    for where, texts in _texts(window):
        for t in texts:
            if "math.md" in t.lower() or any(s in t for s in ("§", "^{", "_{", "\\frac",
                                                                "\\sum")):
                bad.append((where, t))
    assert bad == []


# -- readable: the curve editor follows the shape; the status bar forgets a drag ---------------
def test_curve_editor_refits_after_a_drag_takes_the_shape_out_of_view(window, qtbot):
    import numpy as np

    from fdstudio.model.commands import SetShapeCommand

    doc, ed = window.document, window.curve_editor
    assert "Ctrl+0" in ed.fit_action.statusTip()
    assert ed.follow_action in window.view_menu.actions()
    ed.fit()
    z = np.asarray(doc.shape()).copy()
    doc.begin_preview("start")
    doc.preview_shape("start", z * 4)
    qtbot.wait(10)
    assert not ed.shape_in_view()  # held still under the mouse during the drag
    doc.end_preview("start")
    doc.undo_stack.push(SetShapeCommand(doc, "start", z * 4, "grow", old=z))
    qtbot.waitUntil(ed.shape_in_view, timeout=1000)
    # with Follow off the view is left as the user set it
    ed.follow_action.setChecked(False)
    ed.fit()
    doc.undo_stack.push(SetShapeCommand(doc, "start", z * 16, "grow more"))
    qtbot.wait(20)
    assert not ed.shape_in_view()
    window.curve_editor.fit_action.trigger()
    assert ed.shape_in_view()


def test_status_bar_is_reset_when_the_drag_ends(window, qtbot):
    doc, status = window.document, window.status
    doc.begin_preview("start")
    status.show_hover("Dragging c(6): |c| = 0.55 — Esc cancels")
    assert "Esc cancels" in status.currentMessage()
    doc.end_preview("start")
    assert "Esc" not in status.currentMessage()


@pytest.mark.parametrize("width, least", [(1024, 180), (1600, 700)])
def test_the_scrubber_takes_the_free_width(window, qtbot, width, least, overlaps):
    window.resize(width, 700)
    qtbot.wait(30)
    assert window.timeline.scrubber.width() >= least
    assert overlaps(window) == []
