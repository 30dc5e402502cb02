"""A newcomer's first minutes: the example animates, every control explains itself."""

from __future__ import annotations

from pathlib import Path

from PySide6.QtWidgets import (
    QAbstractButton,
    QAbstractSpinBox,
    QComboBox,
    QLineEdit,
    QSlider,
    QToolButton,
    QWidget,
)

from fdstudio.launch import start_playing
from fdstudio.ui.main_window import MainWindow

EXAMPLE = Path(__file__).resolve().parents[3] / "resources" / "examples" / "fig3-casting.fdstudio"


def _window(qtbot):
    w = MainWindow()
    qtbot.addWidget(w)
    w.show()
    qtbot.waitExposed(w)
    return w


def test_make_run_example_opens_and_plays(qtbot):
    w = _window(qtbot)
    assert w.open_path(str(EXAMPLE))
    # a bundled example opens as an untitled copy (saving never writes into the install)
    assert w.document.path == ""
    assert "example copy" in w.windowTitle()
    assert w.document.settings.mode == "cast"
    assert start_playing(w)
    seen = {w.document.frame}
    qtbot.waitUntil(lambda: (seen.add(w.document.frame), len(seen) >= 3)[1], timeout=5000)
    w.timeline.player.pause()
    w.document.undo_stack.setClean()


def test_every_visible_control_has_a_tooltip_and_every_action_a_status_tip(qtbot):
    w = _window(qtbot)
    kinds = (QAbstractButton, QAbstractSpinBox, QComboBox, QLineEdit, QSlider)
    missing = []
    for x in w.findChildren(QWidget):
        if not isinstance(x, kinds) or not x.isVisibleTo(w) or x.toolTip():
            continue
        if x.objectName() in ("qt_spinbox_lineedit", "qt_toolbar_ext_button"):  # Qt's own
            continue
        if isinstance(x, QToolButton) and x.defaultAction() and x.defaultAction().toolTip():
            continue
        missing.append(type(x).__name__)
    assert missing == []
    actions = [a for m in w.menuBar().actions() if m.menu() for a in m.menu().actions()
               if not a.isSeparator() and not a.menu()]
    assert len(actions) > 30
    assert [a.text() for a in actions if not (a.statusTip() or a.toolTip())] == []
