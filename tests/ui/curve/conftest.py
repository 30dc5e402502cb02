"""Fixtures of the curve editor's tests: the editor, shown and fitted to its shapes."""

from __future__ import annotations

import pytest
from PySide6.QtTest import QTest


@pytest.fixture
def make_editor(qtbot):
    """``make_editor(doc, size=(700, 600))``: a CurveEditor over ``doc``, resized, shown,
    exposed and fitted to the shapes, 20 ms given to its first paint."""
    from fdstudio.ui.curve import CurveEditor

    def make(doc, size: tuple[int, int] = (700, 600)):
        ed = CurveEditor(doc)
        qtbot.addWidget(ed)
        ed.resize(*size)
        ed.show()
        qtbot.waitExposed(ed)
        ed.fit()
        QTest.qWait(20)
        return ed
    return make


@pytest.fixture
def editor(make_editor, document, pg_fast_drags):
    """The curve editor over ``document``, 700×600, with fast synthetic drags; a module over
    another document or size overrides it with ``make_editor``."""
    return make_editor(document)
