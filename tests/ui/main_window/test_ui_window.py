"""The main window: one Document shared by panes that never reference each other, menus,
shortcuts, status bar, title, settings, drops."""

from __future__ import annotations

import os
import subprocess
import sys

import numpy as np
import pytest
from PySide6.QtCore import QMimeData, QPoint, QPointF, Qt, QUrl
from PySide6.QtGui import QDropEvent, QKeySequence
from PySide6.QtTest import QTest
from PySide6.QtWidgets import QWidget

from fdstudio import core
from fdstudio.io.project import save_project
from fdstudio.model import SwapShapesCommand
from fdstudio.ui.main_window import MainWindow


def menu(window, title):
    for a in window.menuBar().actions():
        if a.text().replace("&", "") == title:
            return a.menu()
    raise KeyError(title)


def entries(m):
    return [a.text().replace("&", "") for a in m.actions() if not a.isSeparator()]


# -- the contract between panes ------------------------------------------------------------
def test_panes_share_one_document_and_hold_no_reference_to_each_other(window):
    panes = [window.curve_editor, window.spectrum, window.timeline]
    assert all(p.document is window.document for p in panes)

    def reachable(obj, depth=2, seen=None):
        """Objects reachable from ``obj``'s attributes (a couple of levels deep)."""
        seen = set() if seen is None else seen
        out = []
        for value in list(vars(obj).values()):
            items = value.values() if isinstance(value, dict) else (
                value if isinstance(value, list | tuple | set) else [value])
            for v in items:
                if id(v) in seen or v is window.document:
                    continue
                seen.add(id(v))
                out.append(v)
                if depth > 1 and hasattr(v, "__dict__") and not isinstance(v, type):
                    out.extend(reachable(v, depth - 1, seen))
        return out

    for p in panes:
        others = [q for q in panes if q is not p]
        found = reachable(p)
        assert not any(o is q for o in found for q in others), type(p).__name__
        assert not any(o is window for o in found)
        # and not as Qt children either
        for q in others:
            assert not p.isAncestorOf(q)


def test_panes_are_in_splitters(window):
    assert window.top_splitter.widget(0) is window.curve_editor
    assert window.top_splitter.widget(1) is window.spectrum
    assert window.outer_splitter.widget(1) is window.timeline
    left, right = window.top_splitter.sizes()
    assert left > 0 and right > 0
    top, bottom = window.outer_splitter.sizes()
    assert top > bottom > 0


def test_a_broken_pane_fails_loudly(qtbot, dialogs, settings, tmp_path, monkeypatch):
    """No placeholder hides a pane that cannot be built: its error reaches the caller."""
    import fdstudio.ui.main_window as mw

    class Broken(QWidget):
        def __init__(self, document):
            raise RuntimeError("the spectrum pane is broken")

    monkeypatch.setattr(mw, "SpectrumEditor", Broken)
    with pytest.raises(RuntimeError, match="spectrum pane is broken"):
        MainWindow(settings=settings, autosave_path=tmp_path / "a.fdstudio")


def test_a_pane_that_cannot_be_imported_fails_loudly(tmp_path):
    """An import error in a pane stops the window from being built (the panes are
    imported when the first window is built, not with the module: issue 15 §5)."""
    code = ("import sys; sys.modules['fdstudio.ui.timeline'] = None\n"
            "from PySide6.QtCore import QSettings\n"
            "from PySide6.QtWidgets import QApplication\n"
            "from fdstudio.ui.main_window import MainWindow\n"
            "app = QApplication([])\n"
            f"s = QSettings({str(tmp_path / 's.ini')!r}, QSettings.Format.IniFormat)\n"
            "try:\n"
            f"    MainWindow(settings=s, autosave_path={str(tmp_path / 'a.fdstudio')!r})\n"
            "except ImportError as exc:\n    print('ImportError', exc)\n")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         timeout=120, env={**os.environ, "QT_QPA_PLATFORM": "offscreen"})
    assert out.returncode == 0, out.stderr
    assert out.stdout.startswith("ImportError") and "fdstudio.ui.timeline" in out.stdout


# -- menus and shortcuts ------------------------------------------------------------------
def test_menus(window):
    titles = [a.text().replace("&", "") for a in window.menuBar().actions()]
    assert titles == ["File", "Edit", "View", "Shape", "Frequency", "Timeline", "Help"]
    file_entries = entries(menu(window, "File"))
    for e in ("New", "New Shape from Preset", "Open…", "Open Recent", "Save", "Save As…",
              "Import…", "Import Letter…", "Export…", "Quit"):
        assert e in file_entries
    edit = entries(menu(window, "Edit"))
    assert edit[0].startswith("Undo") and edit[1].startswith("Redo")
    assert "Select Start Shape" in edit and "Select End Shape" in edit
    view = entries(menu(window, "View"))
    assert {"Fit to View", "Show Grid", "Show Ghost"} <= set(view)
    shape = entries(menu(window, "Shape"))
    assert {"Edit Vertices", "Sketch", "Reverse Direction", "Resample to N…",
            "Align to Other Shape", "Swap Start and End", "Delete Vertices"} <= set(shape)
    assert entries(menu(window, "Help")) == ["Guide", "About FD Studio", "The Paper…"]


def test_standard_shortcuts(window):
    by_text = {a.text().replace("&", ""): a for a in menu(window, "File").actions()}
    assert by_text["New"].shortcut() == QKeySequence(QKeySequence.StandardKey.New)
    assert by_text["Open…"].shortcut() == QKeySequence(QKeySequence.StandardKey.Open)
    assert by_text["Save"].shortcut() == QKeySequence(QKeySequence.StandardKey.Save)
    assert window.undo_action.shortcut() == QKeySequence(QKeySequence.StandardKey.Undo)
    assert window.redo_action.shortcuts()[0] == QKeySequence.keyBindings(
        QKeySequence.StandardKey.Redo)[0]


def test_space_and_arrows_are_not_grabbed(window):
    keys = {QKeySequence(Qt.Key.Key_Space), QKeySequence(Qt.Key.Key_Left),
            QKeySequence(Qt.Key.Key_Right)}
    for a in window.findChildren(type(window.undo_action)):
        for s in a.shortcuts():
            if s in keys:
                assert a.shortcutContext() != Qt.ShortcutContext.WindowShortcut, a.text()


def test_undo_redo_actions_follow_the_stack(window):
    doc = window.document
    assert not window.undo_action.isEnabled()
    doc.undo_stack.push(SwapShapesCommand(doc))
    assert window.undo_action.isEnabled()
    assert window.undo_action.text().replace("&", "") == "Undo Swap start and end"
    assert window.toolbar_undo_action.isEnabled()
    assert window.toolbar_undo_action.toolTip() == "Undo Swap start and end"
    assert window.toolbar_undo_action.text() == "Undo"
    window.toolbar_undo_action.trigger()
    assert window.redo_action.isEnabled() and window.toolbar_redo_action.isEnabled()
    assert doc.undo_stack.index() == 0


def test_select_start_and_end_shape(window):
    doc = window.document
    window.active_actions["end"].trigger()
    assert doc.active == "end"
    doc.set_active("start")
    assert window.active_actions["start"].isChecked()


def test_toolbar_has_the_curve_tools(window):
    texts = [a.text().replace("&", "") for a in window.toolbar.actions()]
    for t in ("Edit Vertices", "Select", "Sketch", "Move Shape", "Rotate Shape", "Scale Shape",
              "Reverse Direction", "Align to Other Shape"):
        assert t in texts


def test_help_dialogs(window, dialogs):
    window.show_about()
    window.show_paper()
    assert "Bertrand" in dialogs.calls[-2][2] and "Signal Processing" in dialogs.calls[-1][2]


def test_preset_from_file_menu_is_undoable(window):
    sub = next(a.menu() for a in menu(window, "File").actions()
               if a.text().replace("&", "") == "New Shape from Preset")
    next(a for a in sub.actions() if a.text() == "Heart").trigger()
    np.testing.assert_allclose(window.document.shape(), core.preset("heart", 64))
    assert window.document.undo_stack.undoText() == "New Heart shape"


# -- title, status bar -----------------------------------------------------------------------
def test_title_shows_unsaved_changes(window, tmp_path):
    assert window.windowTitle() == "Untitled — FD Studio"
    doc = window.document
    doc.undo_stack.push(SwapShapesCommand(doc))
    assert window.windowTitle() == "Untitled • — FD Studio"
    window.files.save_as(tmp_path / "work")
    assert window.windowTitle() == "work.fdstudio — FD Studio"
    doc.undo_stack.undo()
    assert window.windowTitle() == "work.fdstudio • — FD Studio"


def test_status_bar_numbers(window, qtbot):
    st = window.status
    assert st.shape_label.text().startswith("N 64 · start: counter-clockwise, area ")
    d = window.document.distance_between_shapes()
    assert st.distance_label.text() == f"D {d:.4g}"
    window.document.apply_shape("start", core.reverse(core.preset("circle@16")))
    qtbot.waitUntil(lambda: "clockwise" in st.shape_label.text()
                    and "counter" not in st.shape_label.text())
    assert st.shape_label.text().startswith("N 16 (end: 64)")


def test_status_bar_cursor_and_hover(window, qtbot):
    ed = window.curve_editor
    z = window.document.shape()
    scene = ed.view_box.mapViewToScene(QPointF(z[3].real, z[3].imag))
    QTest.mouseMove(ed.plot_widget.viewport(), ed.plot_widget.mapFromScene(scene) + QPoint(1, 0))
    QTest.mouseMove(ed.plot_widget.viewport(), ed.plot_widget.mapFromScene(scene))
    assert window.status.cursor_label.text().startswith("x ")
    assert window.status.currentMessage().startswith("Vertex 3 of 64")


# -- settings ---------------------------------------------------------------------------------
def test_geometry_and_splitters_remembered(qtbot, dialogs, settings, tmp_path):
    w = MainWindow(settings=settings, autosave_path=tmp_path / "a.fdstudio")
    qtbot.addWidget(w)
    w.show()
    w.resize(700, 500)  # within the offscreen screen (800 × 600)
    w.top_splitter.setSizes([300, 700])
    sizes = w.top_splitter.sizes()
    size = w.size()
    w.close()
    w2 = MainWindow(settings=settings, autosave_path=tmp_path / "a.fdstudio")
    qtbot.addWidget(w2)
    w2.show()
    assert w2.size() == size
    assert w2.top_splitter.sizes() == sizes


# -- drops -------------------------------------------------------------------------------------
def _drop(window, path):
    mime = QMimeData()
    mime.setUrls([QUrl.fromLocalFile(str(path))])
    ev = QDropEvent(QPointF(50, 50), Qt.DropAction.CopyAction, mime,
                    Qt.MouseButton.NoButton, Qt.KeyboardModifier.NoModifier)
    window.dropEvent(ev)
    return ev


def test_dropping_a_project_opens_it(window, tmp_path):
    path = tmp_path / "dropped.fdstudio"
    state = window.document.state()
    state = state.with_pair(start=core.preset("circle@40"))
    save_project(path, state)
    _drop(window, path)
    assert window.document.n() == 40
    assert window.document.path == str(path)


def test_dropping_another_file_goes_to_the_importer(window, tmp_path, monkeypatch):
    import fdstudio.ui.main_window as mw

    seen = []
    monkeypatch.setattr(mw, "run_import",
                        lambda parent, doc, path=None: seen.append((parent, doc, path)) or True)
    img = tmp_path / "shape.svg"
    img.write_text("<svg/>")
    _drop(window, img)
    assert seen == [(window, window.document, str(img))]


def test_dropping_an_unreadable_file_says_so(window, tmp_path, dialogs):
    before = np.array(window.document.shape())
    img = tmp_path / "shape.png"
    img.write_bytes(b"x")
    _drop(window, img)
    [(kind, title, text)] = dialogs.calls  # the importer says why, once
    assert kind == "critical" and "shape.png" in text and "not an image" in text
    np.testing.assert_array_equal(window.document.shape(), before)
    assert window.document.undo_stack.count() == 0


def test_window_is_a_qwidget(window):
    assert isinstance(window.curve_editor, QWidget)
    assert window.acceptDrops()


def test_timeline_messages_reach_the_status_bar(window):
    """A refused key move says why in the status bar (the timeline's status_message)."""
    window.timeline.status_message.emit("Not done: a key cannot pass its neighbour")
    assert window.status.currentMessage() == "Not done: a key cannot pass its neighbour"


def test_teaching_overlay_follows_the_spectrum_contour(window):
    window.spectrum.contour_changed.emit(1)
    assert window.overlays["teaching"].contour == 1
