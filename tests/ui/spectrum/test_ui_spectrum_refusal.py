"""A value the engine refuses (docs/math.md §1), typed into the spectrum's inspector, is
one critical dialog with the engine's one line; the document and its undo stack stay as
they were."""

from __future__ import annotations

import numpy as np
import pytest
from PySide6.QtCore import Qt
from PySide6.QtTest import QTest
from PySide6.QtWidgets import QMessageBox

from fdstudio import core
from fdstudio.model import Document


@pytest.fixture
def pane(qtbot, pg_fast_drags, settle):
    from fdstudio.ui.spectrum import SpectrumEditor

    doc = Document(core.preset("fig1e"), core.preset("heart"))
    doc.set_selected_k(5)
    w = SpectrumEditor(doc)
    qtbot.addWidget(w)
    w.resize(700, 800)
    w.show()
    qtbot.waitExposed(w)
    settle()
    return w


@pytest.fixture
def dialogs(monkeypatch):
    seen: list[tuple[str, str]] = []
    monkeypatch.setattr(QMessageBox, "critical", staticmethod(
        lambda parent, title, text, *a, **k: seen.append((title, text))))
    return seen


@pytest.mark.parametrize(("field", "text", "words"), [
    ("real", "1e300", "c: descriptors too large: 1e+300 (the limit is 4e+15)"),
    ("amplitude", "3e15", "the edited shape: coordinates too large"),
    ("imag", "-2e18", "c: descriptors too large"),
])
def test_a_refused_coefficient_is_one_dialog_and_nothing_changes(pane, dialogs, settle, field,
                                                                 text, words):
    doc = pane.document
    before = np.array(doc.shape("start"))
    edit = pane.inspector.fields[field]
    edit.setFocus()
    edit.selectAll()
    QTest.keyClicks(edit, text)
    QTest.keyClick(edit, Qt.Key.Key_Return)
    settle()
    assert len(dialogs) == 1, dialogs
    title, message = dialogs[0]
    assert title == "Cannot set c(5)"
    assert words in message and "\n" not in message
    assert np.array_equal(doc.shape("start"), before)
    assert doc.undo_stack.count() == 0
    # the field shows the document's value again, not what was refused
    assert float(pane.inspector.fields["amplitude"].text()) == pytest.approx(
        abs(core.descriptors(before)[5]), rel=1e-3)
