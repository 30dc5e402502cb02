"""The timeline's mode combos come from the table of modes (fdstudio.core.modes)."""

from __future__ import annotations

import pytest
from PySide6.QtCore import Qt

from fdstudio.core import modes
from fdstudio.core.modes import MODE_TABLE, PHASE_MODES, ModeSpec
from fdstudio.model import SetSettingsCommand
from fdstudio.ui.timeline import controls as ctl


def _entries(box) -> list[tuple[str, str, str]]:
    return [(box.itemData(i), box.itemText(i), box.itemData(i, Qt.ItemDataRole.ToolTipRole))
            for i in range(box.count())]


def test_every_mode_has_a_combo_entry_with_its_tooltip(pane):
    want = [(m.name, m.label, m.tooltip) for m in MODE_TABLE]
    assert _entries(pane.controls.mode) == want
    assert _entries(pane.compare.mode) == want
    phase = [(m.name, m.label, m.tooltip) for m in MODE_TABLE if m.casting_phase]
    assert [e[0] for e in phase] == list(PHASE_MODES)
    for box in pane.controls.phase_modes:
        assert _entries(box) == phase


@pytest.mark.parametrize("spec", MODE_TABLE, ids=lambda m: m.name)
def test_choosing_a_mode_shows_its_tooltip_and_only_its_parameters(pane, document, spec):
    c = pane.controls
    c.mode.setCurrentIndex(c.mode.findData(spec.name))
    c.mode.activated.emit(c.mode.currentIndex())
    assert document.settings.mode == spec.name
    assert c.mode.toolTip() == spec.tooltip
    assert document.undo_stack.undoText() in ("", f"Mode: {spec.label}")
    fields = {"order": c._f_order, "alpha": c._f_alpha, "nu": c._f_nu, "phases": c._f_phases,
              "phase_modes": c._f_phase_modes, "phase_laws": c._f_phase_laws}
    shown = ctl.shown_params(spec.name, document.settings.phase_modes)
    for name, field in fields.items():
        assert field.isVisibleTo(pane) == (name in shown), name
    assert shown <= set(spec.params)


def test_phase_parameters_follow_the_phase_modes(pane, document):
    cast = document.settings.replace(mode="cast", phase_modes=("linear", "linear", "linear"))
    document.undo_stack.push(SetSettingsCommand(document, cast))
    assert not pane.controls._f_order.isVisibleTo(pane)
    document.undo_stack.push(SetSettingsCommand(
        document, cast.replace(phase_modes=("linear", "hfs", "linear"))))
    assert pane.controls._f_order.isVisibleTo(pane)
    assert pane.controls._f_alpha.isVisibleTo(pane)


def test_a_mode_without_a_tooltip_gets_its_label(monkeypatch, qtbot):
    """A row added to the table without a tooltip cannot break the controls."""
    bare = ModeSpec("bare", "bare mode", "", (), True)
    monkeypatch.setitem(modes._BY_NAME, "bare", bare)
    box = ctl.mode_combo("modes", ("linear", "bare"))
    assert _entries(box)[1] == ("bare", "bare mode", "bare mode")
    assert ctl.mode_tooltip("bare") == "bare mode"
    assert ctl.shown_params("bare") == frozenset()
