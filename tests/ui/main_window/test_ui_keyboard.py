"""Keyboard and focus: the focused pane is outlined and named, Tab order, one exclusive
start/end choice, Ctrl+Y redoes, a click on the scrubber's trough jumps there."""

from __future__ import annotations

import pytest
from PySide6.QtCore import QPoint, Qt
from PySide6.QtGui import QKeySequence
from PySide6.QtTest import QTest

from fdstudio.model import SetSettingsCommand


@pytest.fixture
def window(make_main_window):
    """Here the window is 1100×700, and active (for the focus and the keys)."""
    w = make_main_window(size=(1100, 700))
    w.activateWindow()
    return w


def test_focused_pane_is_outlined_and_named(window, qtbot):
    frame = window.focus_frame
    for pane, widget, name in ((window.curve_editor, window.curve_editor.plot_widget,
                                "curve editor"),
                               (window.spectrum, window.spectrum.plots, "spectrum"),
                               (window.timeline, window.timeline.scrubber, "timeline")):
        widget.setFocus(Qt.FocusReason.TabFocusReason)
        qtbot.waitUntil(lambda n=name: frame.current() == n, timeout=1000)
        assert frame.isVisible()
        top_left = pane.mapTo(window, pane.rect().topLeft())
        assert frame.geometry().topLeft() == top_left and frame.size() == pane.size()
        assert window.status.keys_label.text() == f"keys: {name}"
        # the outline is drawn: an accent pixel on the frame's edge
        img = frame.grab().toImage()
        assert img.pixelColor(1, frame.height() // 2).name() == "#e6007e"


def test_tab_goes_curve_spectrum_timeline(window):
    curve, spec, scrub = (window.curve_editor.plot_widget, window.spectrum.plots,
                          window.timeline.scrubber)

    def next_tab_stop(w):
        n = w.nextInFocusChain()
        while w.isAncestorOf(n) or not (n.focusPolicy() & Qt.FocusPolicy.TabFocus
                                        and n.isVisible() and n.isEnabled()):
            n = n.nextInFocusChain()
        return n

    assert next_tab_stop(curve) is spec
    assert next_tab_stop(spec) is scrub



def test_start_and_end_are_one_exclusive_choice(window):
    a = window.active_actions
    assert window.active_group.isExclusive()
    window.document.set_active("end")
    assert a["end"].isChecked() and not a["start"].isChecked()
    window.document.set_active("start")
    assert a["start"].isChecked() and not a["end"].isChecked()
    a["end"].trigger()
    assert window.document.active == "end" and not a["start"].isChecked()


def test_ctrl_y_and_ctrl_shift_z_redo(window):
    keys = window.redo_action.shortcuts()
    assert QKeySequence("Ctrl+Y") in keys and QKeySequence("Ctrl+Shift+Z") in keys
    doc = window.document
    doc.undo_stack.push(SetSettingsCommand(doc, doc.settings.replace(frames=25), text="Q"))
    doc.undo_stack.undo()
    assert doc.settings.frames != 25
    window.curve_editor.plot_widget.setFocus()
    QTest.keyClick(window, Qt.Key.Key_Y, Qt.KeyboardModifier.ControlModifier)
    assert doc.settings.frames == 25


def test_click_on_the_trough_jumps_to_that_frame(window, qtbot):
    sc = window.timeline.scrubber
    doc = window.document
    doc.set_frame(0)
    last = doc.settings.frames
    target = round(last * 0.75)
    x = sc.flag_x(target)
    QTest.mouseClick(sc, Qt.MouseButton.LeftButton, Qt.KeyboardModifier.NoModifier,
                     QPoint(x, sc.height() // 2))
    assert doc.frame == target
    assert sc.frame_at(sc.flag_x(3)) == 3
