"""Issue 24: the window's widgets take their ranges from fdstudio.io.limits, and an export
past a format's budget is refused by the dialog with one message, nothing written."""

from __future__ import annotations

import os

import pytest
from PySide6.QtWidgets import QDialog, QMessageBox

from fdstudio.io import limits
from fdstudio.ui import export_dialog
from fdstudio.ui.export_dialog import ExportDialog, run_export


def test_size_spin_boxes_stop_at_the_one_side_limit(document):
    dlg = ExportDialog(document)
    assert dlg.width_.maximum() == dlg.height_.maximum() == limits.MAX_SIDE


@pytest.mark.parametrize(("fmt", "name", "side", "needle"), [
    ("gif", "a.gif", 8200, "GIF frames are at most 67,108,864 pixels (8192 × 8192)"),
    ("mp4", "a.mp4", 2050, "MP4 frames are at most 4,194,304 pixels (2048 × 2048)"),
])
def test_export_past_a_formats_budget_is_one_message(document, tmp_path, monkeypatch, fmt,
                                                     name, side, needle):
    from fdstudio.io.formats import FORMATS

    if FORMATS[fmt].available() is not None:
        pytest.skip(f"{fmt} cannot be written here")
    export_dialog._last.clear()
    said = []
    monkeypatch.setattr(QMessageBox, "warning", staticmethod(
        lambda *a, **k: said.append(str(a[2]))))
    monkeypatch.setattr(QMessageBox, "critical", staticmethod(
        lambda *a, **k: said.append(str(a[2]))))
    runs = []

    def fake_exec(self):
        if runs:  # the dialog comes back after the message: close it
            return QDialog.DialogCode.Rejected
        runs.append(1)
        self.format.setCurrentIndex(self.format.findData(fmt))
        self.path.setText(str(tmp_path / name))
        self.width_.setValue(side)
        self.height_.setValue(side)
        return QDialog.DialogCode.Accepted

    monkeypatch.setattr(ExportDialog, "exec", fake_exec)
    assert not run_export(None, document)
    assert len(said) == 1 and needle in said[0], said
    assert os.listdir(tmp_path) == []
