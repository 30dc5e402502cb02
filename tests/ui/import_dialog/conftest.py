"""Fixtures of the import dialog's tests: the dialog answered without being shown."""

from __future__ import annotations

import pytest
from PySide6.QtWidgets import QDialog

from fdstudio.ui.import_dialog import ImportDialog


@pytest.fixture
def answer(monkeypatch):
    """``answer(choose=None, accept=True)``: ImportDialog.exec runs ``choose(dialog)`` and
    accepts (rejects if ``accept`` is false); returns the list of the dialogs so shown."""
    shown = []

    def install(choose=None, accept=True):
        def exec_(self):
            shown.append(self)
            if choose is not None:
                choose(self)
            return QDialog.DialogCode.Accepted if accept else QDialog.DialogCode.Rejected

        monkeypatch.setattr(ImportDialog, "exec", exec_)
        return shown

    return install
