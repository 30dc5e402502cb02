"""What the main window joins between panes (issues 12, 13, 15): one selected contour for
the curve and spectrum editors, View ▸ Pairs and Pins…, and Timeline ▸ Keys."""

from __future__ import annotations

from PySide6.QtCore import Qt
from PySide6.QtTest import QTest

from fdstudio.io.project import load_project
from fdstudio.resources import resource_path

EXAMPLES = resource_path("examples")


def _open(window, name):
    window.document.load_state(load_project(EXAMPLES / name), str(EXAMPLES / name))
    return window.document


def _menu(window, *path):
    actions = window.menuBar().actions()
    found = None
    for step in path:
        found = next(a for a in actions if a.text().replace("&", "") == step)
        if found.menu() is not None:
            found.menu().aboutToShow.emit()
            actions = found.menu().actions()
    return found


def test_the_two_editors_show_one_contour(window):
    doc = _open(window, "compound-B-to-8.fdstudio")
    holes = doc.key(doc.key_index()).holes
    outer = holes.index(False)
    # a B's holes come first: both editors open on its outer contour
    assert window.spectrum.contour == outer
    assert window.curve_editor.contour == outer
    # Shift+Tab in the curve editor (the outer is the last contour, where Tab would move
    # the focus on): the spectrum and the teaching overlay follow
    window.curve_editor.plot_widget.setFocus()
    QTest.keyClick(window.curve_editor.plot_widget, Qt.Key.Key_Backtab,
                   Qt.KeyboardModifier.ShiftModifier)
    j = window.curve_editor.contour
    assert j != outer
    assert window.spectrum.contour == j
    assert window.overlays["teaching"].contour == j
    assert window.spectrum.contour_box.currentIndex() == j
    # the spectrum's contour picker (a user's choice: activated) selects the curve
    # editor's contour
    window.spectrum.contour_box.setCurrentIndex(outer)
    window.spectrum.contour_box.activated.emit(outer)
    assert window.spectrum.contour == outer
    assert window.curve_editor.contour == outer


def test_pairs_and_pins_opens_on_the_current_segment(window, qtbot):
    _open(window, "compound-Hi-to-Oh.fdstudio")
    act = _menu(window, "View", "Pairs and Pins…")
    assert act.shortcut().toString() == "Ctrl+Shift+P"
    act.trigger()
    from fdstudio.ui.pairing import PairingWindow

    wins = [w for w in window.findChildren(PairingWindow) if w.isVisible()]
    assert len(wins) == 1
    assert "Key 1 → Key 2" in wins[0].windowTitle()
    act.trigger()  # a second time brings the same window forward
    assert len(window.findChildren(PairingWindow)) == 1


def test_timeline_keys_menu_acts_at_the_playhead(window):
    doc = _open(window, "cycle-circle-star-heart.fdstudio")
    frames = doc.key_frames()
    q = (frames[0] + frames[1]) // 2
    doc.set_frame(q)
    keys = _menu(window, "Timeline", "Keys").menu()
    texts = [a.text() for a in keys.actions() if not a.isSeparator()]
    assert texts[0] == f"Add Key Here (frame {q})"
    before = doc.key_count()
    keys.actions()[0].trigger()
    assert doc.key_count() == before + 1
    assert doc.key_frames()[1] == q
    doc.undo_stack.undo()
    assert doc.key_frames() == frames
    # on a key frame there is nothing to add, and the entries name that key
    doc.set_frame(frames[1])
    keys.aboutToShow.emit()
    entries = {a.text(): a for a in keys.actions() if not a.isSeparator()}
    assert not entries[f"Add Key Here (frame {frames[1]})"].isEnabled()
    assert "Duplicate Key 2" in entries and "Delete Key 2" in entries


def test_the_status_bar_counts_contours_and_the_filled_area(window, qtbot):
    doc = _open(window, "compound-B-to-8.fdstudio")
    key = doc.key(doc.key_index())
    want = f"{doc.active}: 3 contours, 2 holes, filled area {key.shape().filled_area:.4g}"
    qtbot.waitUntil(lambda: want in window.status.shape_label.text(), timeout=2000)
    assert key.shape().filled_area < float(key.shape().areas[key.holes.index(False)])


def test_an_imported_compound_shape_opens_on_its_first_outer(window, monkeypatch):
    from PySide6.QtWidgets import QDialog, QInputDialog

    from fdstudio.ui.import_dialog import ImportDialog

    monkeypatch.setattr(ImportDialog, "exec", lambda self: QDialog.DialogCode.Accepted)
    monkeypatch.setattr(QInputDialog, "getText", staticmethod(lambda *a, **k: ("B", True)))
    assert window.spectrum.contour == 0
    assert window.run_glyph_import()
    key = window.document.key(window.document.key_index())
    assert key.holes == (True, True, False)  # a B: its holes come first
    assert window.spectrum.contour == 2 == window.curve_editor.contour
    assert window.overlays["teaching"].contour == 2
