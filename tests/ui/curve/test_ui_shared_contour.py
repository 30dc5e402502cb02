"""The curve editor and the spectrum editor show one selected contour (issue 15 §6, the
second review): opened on the B, the spectrum's picker said "3: outer" while the curve
editor had the lower hole selected, and Make Outer turned that hole into an outer."""

from __future__ import annotations

from PySide6.QtCore import Qt
from PySide6.QtTest import QTest

from fdstudio import core
from fdstudio.io.project import load_project
from fdstudio.model import Document
from fdstudio.resources import resource_path
from fdstudio.ui.curve import CurveEditor
from fdstudio.ui.spectrum import SpectrumEditor

B8 = resource_path("examples") / "compound-B-to-8.fdstudio"


def _pair(qtbot):
    doc = Document(core.preset("circle"), core.preset("heart"))
    ed = CurveEditor(doc)
    qtbot.addWidget(ed)
    sp = SpectrumEditor(doc)
    qtbot.addWidget(sp)
    # the wiring the main window is to make (one line each way)
    ed.contour_changed.connect(sp.set_contour)
    sp.contour_changed.connect(ed.set_contour)
    return doc, ed, sp


def test_opened_b_selects_its_outline_in_both(qtbot):
    doc, ed, sp = _pair(qtbot)
    said = []
    ed.contour_changed.connect(said.append)
    doc.load_state(load_project(B8), str(B8))
    assert doc.key(doc.key_index()).holes == (True, True, False)
    assert ed.contour == 2 == sp.contour
    assert said and said[-1] == 2
    assert not ed.contour_is_hole()


def test_tab_in_the_editor_moves_the_picker_and_the_picker_the_editor(qtbot):
    doc, ed, sp = _pair(qtbot)
    doc.load_state(load_project(B8), str(B8))
    ed.show()
    ed.plot_widget.setFocus()
    QTest.keyClick(ed.plot_widget, Qt.Key.Key_Backtab)  # Shift+Tab: contour 3 → 2
    assert ed.contour == 1 == sp.contour
    assert sp.contour_box.currentIndex() == 1
    sp.set_contour(0)  # the picker
    assert ed.contour == 0
    lo, hi = ed.contour_range()
    assert (lo, hi) == (0, doc.key(doc.key_index()).offsets[1])


def test_make_outer_acts_on_the_contour_the_picker_shows(qtbot):
    doc, ed, sp = _pair(qtbot)
    doc.load_state(load_project(B8), str(B8))
    sp.set_contour(1)  # the upper hole, picked in the spectrum's header
    assert ed.contour_is_hole()
    assert ed.make_outer()
    assert doc.key(doc.key_index()).holes == (True, False, False)
    doc.undo_stack.undo()
    assert doc.key(doc.key_index()).holes == (True, True, False)


def test_contour_added_then_undone_is_said_to_the_picker(qtbot):
    doc, ed, sp = _pair(qtbot)
    doc.load_state(load_project(B8), str(B8))
    assert ed.add_contour()
    assert ed.contour == 3 == sp.contour
    doc.undo_stack.undo()  # the added contour goes: both back on a contour that exists
    assert ed.contour < 3 and sp.contour == ed.contour
