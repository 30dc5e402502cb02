"""Casting: each phase's own law from the timeline (docs/math.md §8), undoable."""

from __future__ import annotations

import numpy as np
import pytest
from PySide6.QtCore import Qt
from PySide6.QtTest import QTest

from fdstudio import core
from fdstudio.core import SettingsError
from fdstudio.model import SetSettingsCommand


@pytest.fixture
def pane(make_pane, document):
    document.undo_stack.push(SetSettingsCommand(document, document.settings.replace(
        mode="cast", frames=19, law="uniform")))
    return make_pane(document, size=None)


def _choose(box, key):
    box.setFocus()
    for _ in range(box.count() + 1):
        if box.currentData() == key:
            return
        QTest.keyClick(box, Qt.Key.Key_Down)
    raise AssertionError(f"{key!r} not reachable")


def test_phase_law_from_the_keyboard(pane, document):
    boxes = pane.controls.phase_laws
    assert all(b.isVisibleTo(pane) for b in boxes)
    assert [b.currentData() for b in boxes] == ["", "", ""]
    before = document.undo_stack.count()
    _choose(boxes[0], "ease")  # Down through uniform, linear, ease: one edit per choice
    assert document.settings.phase_laws == ("ease", "uniform", "uniform")
    assert document.undo_stack.undoText() == "Phase laws: ease/uniform/uniform"
    a, b = document.matched_pair()
    want = core.interpolate(a, b, 19, "cast", **document.settings.interpolation_options())
    np.testing.assert_allclose(pane.frames(), want, atol=1e-12)
    plain = core.interpolate(a, b, 19, "cast", nu=6, phases=document.settings.effective_phases())
    assert not np.allclose(want, plain)  # the law really changed the in-betweens
    assert document.undo_stack.count() - before == 3
    for _ in range(3):
        document.undo_stack.undo()
    assert document.settings.phase_laws is None
    assert [b.currentData() for b in boxes] == ["", "", ""]


def test_phase_law_curve_needs_points():
    with pytest.raises(SettingsError, match="phase law"):
        core.MorphSettings(mode="cast", phase_laws=("curve", "uniform", "uniform"))
