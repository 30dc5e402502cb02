"""Small dialogs of the curve editor (patched in tests: see :meth:`ResampleDialog.ask`)."""

from __future__ import annotations

from PySide6.QtWidgets import (
    QComboBox,
    QDialog,
    QDialogButtonBox,
    QFormLayout,
    QLabel,
    QSpinBox,
    QWidget,
)

from fdstudio import core

__all__ = ["ResampleDialog"]

METHODS = (
    ("arclength", "Arc length (equal spacing)"),
    ("pseudo", "Pseudo-vertices (keep every vertex)"),
)


class ResampleDialog(QDialog):
    """Choose N and the method that brings the shape to it (docs/math.md §10)."""

    def __init__(self, n: int, method: str = "arclength", parent: QWidget | None = None,
                 subject: str = "The shape has") -> None:
        super().__init__(parent)
        self.setWindowTitle("Resample")
        form = QFormLayout(self)
        self.n_box = QSpinBox()
        self.n_box.setRange(3, core.MAX_POINTS)
        self.n_box.setValue(n)
        self.n_box.setToolTip("The number of vertices N after resampling")
        self.method_box = QComboBox()
        for key, label in METHODS:
            self.method_box.addItem(label, key)
        self.method_box.setCurrentIndex(max(0, [k for k, _ in METHODS].index(method)))
        self.method_box.setToolTip(
            "Arc length places N vertices at equal distances along the outline; "
            "pseudo-vertices keep every vertex and split the longest edges (it can only "
            "add vertices: fewer falls back to arc length)")
        form.addRow("N", self.n_box)
        form.addRow("Method", self.method_box)
        note = QLabel(f"{subject} {n} vertices now.")
        note.setEnabled(False)
        form.addRow(note)
        buttons = QDialogButtonBox(QDialogButtonBox.StandardButton.Ok
                                   | QDialogButtonBox.StandardButton.Cancel)
        buttons.accepted.connect(self.accept)
        buttons.rejected.connect(self.reject)
        form.addRow(buttons)

    def values(self) -> tuple[int, str]:
        return self.n_box.value(), self.method_box.currentData()

    @staticmethod
    def ask(parent: QWidget | None, n: int, method: str = "arclength",
            subject: str = "The shape has") -> tuple[int, str] | None:
        """Show the dialog; (N, method) if accepted, None if cancelled. ``subject`` names
        what is resampled ("Contour 2 has")."""
        dlg = ResampleDialog(n, method, parent, subject)
        if dlg.exec() == QDialog.DialogCode.Accepted:
            return dlg.values()
        return None
