"""Exact numeric fields for the selected c(k): amplitude, phase, real and imaginary parts.

The inspector only reports what the user typed (``value_edited(field, number)``) and which
button was pressed; the pane turns that into commands. Every field edits one quantity and
keeps the others at the document's exact values (not the rounded text).
"""

from __future__ import annotations

from PySide6.QtCore import QLocale, Signal
from PySide6.QtGui import QDoubleValidator
from PySide6.QtWidgets import (
    QGridLayout,
    QGroupBox,
    QHBoxLayout,
    QLabel,
    QLineEdit,
    QPushButton,
    QVBoxLayout,
    QWidget,
)

from fdstudio.core.teaching import format_k

__all__ = ["CoefficientInspector", "FIELDS"]

FIELDS = ("amplitude", "phase", "real", "imag")

_TIPS = {
    "amplitude": ("|c(k)|, the amplitude (keeps the phase). Press Enter to apply.",
                  "The amplitude |c(k)| of the selected frequency. For k ≥ 2 it sets how hard "
                  "c(k) pushes the circle at k − 1 points; for k ≤ −1 how hard it pulls it at "
                  "1 − k points. Editing it keeps the phase θ(k)."),
    "phase": ("θ(k), the phase (keeps the amplitude). Press Enter to apply.",
              "The phase θ(k) of the selected frequency, in the unit chosen for the phase "
              "plot. It rotates the pattern of pushes or pulls. Editing it keeps |c(k)|."),
    "real": ("Re c(k). Press Enter to apply.",
             "The real part of c(k) (keeps the imaginary part)."),
    "imag": ("Im c(k). Press Enter to apply.",
             "The imaginary part of c(k) (keeps the real part)."),
}


def _fmt(v: float) -> str:
    return f"{v:.10g}"


def fitted_text(v: float, room: int, width) -> str:
    """``v`` with as many significant digits (10 down to 3) as fit in ``room`` pixels,
    ``width(text)`` measuring a text: a field never shows "6.757558711e-0" for 6.758e-05,
    its exponent cut off."""
    text = _fmt(v)
    for digits in (10, 8, 7, 6, 5, 4, 3):
        text = f"{v:.{digits}g}"
        if width(text) <= room:
            return text
    return text


class CoefficientInspector(QGroupBox):
    """Fields and buttons for one coefficient.

    Signals
    -------
    value_edited(str field, float value) : the user entered a number in a field.
    zero_requested(), restore_requested(), copy_requested() : the buttons.
    """

    value_edited = Signal(str, float)
    zero_requested = Signal()
    restore_requested = Signal()
    copy_requested = Signal()

    def __init__(self, parent: QWidget | None = None) -> None:
        super().__init__("c(k)", parent)
        self._degrees = True
        self._shown: dict[str, str] = {}
        self._values: tuple[float, float, float, float] = (0.0, 0.0, 0.0, 0.0)
        self._rest: tuple | None = None  # the rest of the last set_values call
        # two fields a row (|c| θ, Re Im): on a 1024 × 700 screen the tab shows all four
        # without scrolling
        form = QGridLayout()
        form.setContentsMargins(4, 2, 4, 2)
        form.setHorizontalSpacing(4)
        form.setVerticalSpacing(1)
        self.fields: dict[str, QLineEdit] = {}
        self._phase_label: QLabel | None = None
        labels = {"amplitude": "|c|", "phase": "θ (°)", "real": "Re", "imag": "Im"}
        locale = QLocale.c()
        locale.setNumberOptions(QLocale.NumberOption.RejectGroupSeparator)
        for name in FIELDS:
            edit = QLineEdit()
            edit.setMaximumHeight(edit.fontMetrics().height() + 8)  # compact rows
            validator = QDoubleValidator(edit)
            validator.setLocale(locale)
            validator.setNotation(QDoubleValidator.Notation.ScientificNotation)
            if name == "amplitude":
                validator.setBottom(0.0)
            edit.setValidator(validator)
            tip, what = _TIPS[name]
            edit.setToolTip(tip)
            edit.setWhatsThis(what)
            edit.editingFinished.connect(lambda n=name: self._on_edited(n))
            self.fields[name] = edit
            i = len(self.fields) - 1
            label = QLabel(labels[name])
            label.setBuddy(edit)
            form.addWidget(label, i // 2, 2 * (i % 2))
            form.addWidget(edit, i // 2, 2 * (i % 2) + 1)
            if name == "phase":
                self._phase_label = label
        form.setColumnStretch(1, 1)
        form.setColumnStretch(3, 1)
        self.zero_button = QPushButton("Zero")
        self.restore_button = QPushButton("Restore")
        self.copy_button = QPushButton("Copy from end")
        self.zero_button.setToolTip("Set c(k) to 0: remove this frequency from the shape.")
        self.zero_button.setWhatsThis("Zero: removes the selected frequency; the vertices move "
                                      "by −c(k)·e^(2πi·kn/N). One undo step.")
        self.restore_button.setToolTip("Set c(k) back to its value when the shape was loaded.")
        self.restore_button.setWhatsThis("Restore: c(k) goes back to the value it had when the "
                                         "shape was opened, imported or created.")
        self.copy_button.setToolTip("Take c(k) from the other shape.")
        self.copy_button.setWhatsThis(
            "Copy: c(k) becomes the other shape's c(k), the value its ghost shows. With "
            "c = fft(z)/N a coefficient means the same harmonic whatever the vertex count, so "
            "with different counts it is still the other shape's own c(k) (disabled when k is "
            "beyond its frequencies).")
        self.zero_button.clicked.connect(self.zero_requested)
        self.restore_button.clicked.connect(self.restore_requested)
        self.copy_button.clicked.connect(self.copy_requested)
        buttons = QHBoxLayout()
        for b in (self.zero_button, self.restore_button, self.copy_button):
            buttons.addWidget(b)
        outer = QVBoxLayout(self)
        outer.setContentsMargins(4, 2, 4, 2)
        outer.addLayout(form)
        outer.addLayout(buttons)
        outer.addStretch(1)
        self.setToolTip("The selected coefficient c(k), exactly.")

    def set_degrees(self, on: bool) -> None:
        self._degrees = bool(on)
        if self._phase_label is not None:
            self._phase_label.setText("θ (°)" if on else "θ (rad)")

    def set_values(self, k: int, amplitude: float, phase: float, real: float, imag: float,
                   other_name: str, can_copy: bool) -> None:
        """Show c(k); ``phase`` in the current unit."""
        self.setTitle(f"c({format_k(k)})")
        self._values = (amplitude, phase, real, imag)
        for name, v in zip(FIELDS, self._values, strict=True):
            edit = self.fields[name]
            if edit.hasFocus() and edit.isModified():
                continue  # do not overwrite what the user is typing
            room = edit.contentsRect().width() - 8  # the line edit's own text margins
            text = fitted_text(v, room, edit.fontMetrics().horizontalAdvance)
            self._shown[name] = text
            if edit.text() == text and not edit.isModified():
                continue  # unchanged: no repaint
            edit.blockSignals(True)
            edit.setText(text)
            edit.setModified(False)
            edit.setCursorPosition(0)
            edit.blockSignals(False)
        self.copy_button.setText(f"Copy from {other_name}")
        self.copy_button.setEnabled(can_copy)
        self._rest = (k, other_name, can_copy)

    def resizeEvent(self, event) -> None:
        super().resizeEvent(event)
        rest = getattr(self, "_rest", None)
        if rest is not None:  # refit the digits to the new width
            k, other_name, can_copy = rest
            self.set_values(k, *self._values, other_name, can_copy)

    def _on_edited(self, name: str) -> None:
        edit = self.fields[name]
        text = edit.text().strip()
        if text == self._shown.get(name):
            return
        try:
            value = float(text)
        except ValueError:
            edit.setText(self._shown.get(name, ""))
            return
        self._shown[name] = text
        self.value_edited.emit(name, value)
