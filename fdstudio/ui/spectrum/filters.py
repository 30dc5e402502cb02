"""Filters: the cast replication (low-pass |k| ≤ ν, paper §3.3) and "keep the n largest".

The panel reports choices; the pane previews them through the document's view state
(``filter_preview_nu`` / ``filter_preview_keep``, drawn by the teaching overlay in the
curve editor, never changing the shape) and applies them as one command.
"""

from __future__ import annotations

import numpy as np
from PySide6.QtCore import Qt, Signal
from PySide6.QtWidgets import (
    QCheckBox,
    QGridLayout,
    QLabel,
    QPushButton,
    QSlider,
    QSpinBox,
    QWidget,
)

from fdstudio import core
from fdstudio.core.teaching import energy_captured

__all__ = ["FilterPanel"]


def _slider_spin(lo: int, hi: int, value: int) -> tuple[QSlider, QSpinBox]:
    slider = QSlider(Qt.Orientation.Horizontal)
    spin = QSpinBox()
    for w in (slider, spin):
        w.setRange(lo, hi)
        w.setValue(value)
    slider.valueChanged.connect(spin.setValue)
    spin.valueChanged.connect(slider.setValue)
    return slider, spin


class FilterPanel(QWidget):
    """ν slider and n-largest spin box, each with Apply; a preview switch.

    Signals
    -------
    preview_changed() : the previewed filter changed (read :meth:`preview`).
    apply_lowpass(int nu), apply_keep(int n) : the Apply buttons.
    """

    preview_changed = Signal()
    apply_lowpass = Signal(int)
    apply_keep = Signal(int)

    def __init__(self, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self._c = np.zeros(3, dtype=complex)
        self._last = "nu"
        grid = QGridLayout(self)
        grid.setContentsMargins(6, 6, 6, 6)
        self.nu_slider, self.nu_spin = _slider_spin(1, 32, 6)
        self.nu_apply = QPushButton("Apply low-pass")
        self.nu_info = QLabel()
        self.keep_slider, self.keep_spin = _slider_spin(1, 63, 8)
        self.keep_apply = QPushButton("Apply keep")
        self.keep_info = QLabel()
        self.preview_box = QCheckBox("Preview over the shape")
        self.preview_box.setChecked(True)
        grid.addWidget(QLabel("Low-pass ν"), 0, 0)
        grid.addWidget(self.nu_slider, 0, 1)
        grid.addWidget(self.nu_spin, 0, 2)
        grid.addWidget(self.nu_apply, 0, 3)
        grid.addWidget(self.nu_info, 1, 1, 1, 3)
        grid.addWidget(QLabel("Keep n largest"), 2, 0)
        grid.addWidget(self.keep_slider, 2, 1)
        grid.addWidget(self.keep_spin, 2, 2)
        grid.addWidget(self.keep_apply, 2, 3)
        grid.addWidget(self.keep_info, 3, 1, 1, 3)
        grid.addWidget(self.preview_box, 4, 0, 1, 4)
        grid.setRowStretch(5, 1)
        grid.setColumnStretch(1, 1)

        nu_tip = ("Cut-off ν of the cast replication (section 3.3 of the paper): keep |k| ≤ ν, "
                  "zero the rest. "
                  "The dashed curve in the curve editor previews it.")
        nu_what = ("Low-pass, the paper's cast replication: every c(k) with |k| > ν is set to "
                   "0 and c(0) is kept. A small ν keeps the coarse outline (ν = 1 leaves the "
                   "base circle); Apply makes it one undo step (\"Low-pass ν = 6\").")
        for w in (self.nu_slider, self.nu_spin):
            w.setToolTip(nu_tip)
            w.setWhatsThis(nu_what)
        self.nu_apply.setToolTip("Replace the shape by its low-passed version (one undo step).")
        self.nu_apply.setWhatsThis(nu_what)
        keep_tip = ("Keep the n coefficients of largest |c(k)| (c(0), the position, is kept "
                    "apart); the dashed curve previews it.")
        keep_what = ("Keep the n largest: a compression of the shape to its n strongest "
                     "frequencies, whatever k they sit at. Apply makes it one undo step.")
        for w in (self.keep_slider, self.keep_spin):
            w.setToolTip(keep_tip)
            w.setWhatsThis(keep_what)
        self.keep_apply.setToolTip("Replace the shape by its n largest frequencies (one undo "
                                   "step).")
        self.keep_apply.setWhatsThis(keep_what)
        self.preview_box.setToolTip("Draw the filtered shape, dashed, over the curve editor "
                                    "while this tab is open (the shape itself is untouched).")
        self.preview_box.setWhatsThis("The preview is drawn by the teaching overlay from the "
                                      "document's view state; nothing is changed until Apply.")
        for name, label in (("ν", self.nu_info), ("n", self.keep_info)):
            label.setToolTip(f"Share of the shape's energy Σ|c(k)|² (k ≠ 0) the filter with "
                             f"this {name} keeps.")

        self.nu_spin.valueChanged.connect(lambda *_: self._touched("nu"))
        self.keep_spin.valueChanged.connect(lambda *_: self._touched("keep"))
        self.preview_box.toggled.connect(lambda *_: self.preview_changed.emit())
        self.nu_apply.clicked.connect(lambda: self.apply_lowpass.emit(self.nu_spin.value()))
        self.keep_apply.clicked.connect(lambda: self.apply_keep.emit(self.keep_spin.value()))

    def _touched(self, which: str) -> None:
        self._last = which
        self._update_info()
        self.preview_changed.emit()

    def set_spectrum(self, c: np.ndarray) -> None:
        """The active shape's descriptors (sets the ranges and the energy shown)."""
        self._c = np.asarray(c)
        n = self._c.size
        kmax = int(np.abs(core.frequencies(n)).max())
        for w in (self.nu_slider, self.nu_spin, self.keep_slider, self.keep_spin):
            w.blockSignals(True)
        self.nu_slider.setRange(1, max(1, kmax))
        self.nu_spin.setRange(1, max(1, kmax))
        self.keep_slider.setRange(1, max(1, n - 1))
        self.keep_spin.setRange(1, max(1, n - 1))
        self.nu_slider.setValue(self.nu_spin.value())
        self.keep_slider.setValue(self.keep_spin.value())
        for w in (self.nu_slider, self.nu_spin, self.keep_slider, self.keep_spin):
            w.blockSignals(False)
        self._update_info()

    def preview(self) -> tuple[str, int] | None:
        """("nu", ν) or ("keep", n) to preview, None when the preview is off."""
        if not self.preview_box.isChecked():
            return None
        value = self.nu_spin.value() if self._last == "nu" else self.keep_spin.value()
        return self._last, int(value)

    def _update_info(self) -> None:
        c = self._c
        k = core.frequencies(c.size)
        nu = self.nu_spin.value()
        kept = np.nonzero((np.abs(k) <= nu) & (k != 0))[0]
        self.nu_info.setText(f"|k| ≤ {nu}: {kept.size} terms, "
                             f"{100 * energy_captured(c, kept):.2f} % of the energy")
        n = self.keep_spin.value()
        kept = np.nonzero(core.keep_largest(c, n))[0]
        self.keep_info.setText(f"{n} largest: {100 * energy_captured(c, kept):.2f} % of the "
                               "energy")
