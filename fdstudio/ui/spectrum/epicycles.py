"""The epicycle view: the chain of rotating phasors c(k)·e^(iks) drawing the active shape.

A standalone widget (``EpicycleView(document)``), shown as a tab of the spectrum pane and
ready for a QDockWidget. It redraws from the Document only while visible, and its QTimer
runs only while it is shown and playing.
"""

from __future__ import annotations

import time
from typing import Protocol

import numpy as np
import pyqtgraph as pg
from PySide6.QtCore import Qt, QTimer
from PySide6.QtWidgets import (
    QComboBox,
    QDoubleSpinBox,
    QHBoxLayout,
    QLabel,
    QSlider,
    QToolButton,
    QVBoxLayout,
    QWidget,
)

from fdstudio.core import teaching
from fdstudio.model import Document

from ..theme import ACCENT, plot_colors, shape_color

__all__ = ["EpicycleView", "MAX_CIRCLES"]

#: Circles drawn for the first phasors only; later ones are too small to see.
MAX_CIRCLES = 200
_SEG = 48
_UNIT = np.append(np.exp(2j * np.pi * np.arange(_SEG + 1) / _SEG), np.nan)


class SpectrumSource(Protocol):
    """What the view draws instead of the whole active shape when given one (the spectrum
    pane: its selected contour)."""

    def spectrum(self, which: str | None = None) -> np.ndarray: ...

    def contour_points(self) -> np.ndarray: ...


class EpicycleView(QWidget):
    """Chain of phasors, its trail (the shape drawn by the chosen terms) and the full shape."""

    #: set by the owner, when it has one (read with getattr: it may be unset)
    source: SpectrumSource | None

    def __init__(self, document: Document, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.document = document
        self._t = 0.0
        self._c = np.zeros(3, dtype=complex)
        self._order = np.arange(1, 3)
        self._cum = np.ones(2)
        self._dirty = True
        self._last_tick = 0.0
        bg, fg = plot_colors()

        self.plot = pg.PlotWidget(background=bg)
        pi = self.plot.getPlotItem()
        pi.setAspectLocked(True)
        pi.setMenuEnabled(False)
        pi.hideButtons()
        pi.showGrid(x=True, y=True, alpha=0.1)
        for name in ("left", "bottom"):
            pi.getAxis(name).setPen(fg)
            pi.getAxis(name).setTextPen(fg)
        self.shape_item = pg.PlotCurveItem(pen=pg.mkPen(shape_color("start", 90), width=1))
        self.trail = pg.PlotCurveItem(pen=pg.mkPen(shape_color("start"), width=2))
        circle_col = pg.mkColor(fg)
        circle_col.setAlpha(70)
        self.circles = pg.PlotCurveItem(pen=pg.mkPen(circle_col, width=1), connect="finite")
        self.chain = pg.PlotCurveItem(pen=pg.mkPen(fg, width=1.5))
        self.pen_tip = pg.ScatterPlotItem(size=9, pen=pg.mkPen(ACCENT), brush=pg.mkBrush(ACCENT))
        for item in (self.shape_item, self.trail, self.circles, self.chain, self.pen_tip):
            pi.addItem(item)

        self.order_box = QComboBox()
        self.order_box.addItem("by magnitude", "magnitude")
        self.order_box.addItem("by |k|", "frequency")
        self.order_box.setToolTip("Order of the phasors along the chain: largest first, or "
                                  "lowest frequency first (1, −1, 2, −2, …).")
        self.terms = QSlider(Qt.Orientation.Horizontal)
        self.terms.setRange(1, 2)
        self.terms.setValue(2)  # start with every term (follows the shape's N)
        self.terms.setToolTip("How many phasors the chain has (c(0) anchors it).")
        self.terms.setWhatsThis("Terms: the chain keeps the first n phasors in the chosen "
                                "order. The label shows the share of the energy Σ|c(k)|² "
                                "(k ≠ 0) they hold; the trail is the shape they draw.")
        self.energy = QLabel()
        self.energy.setToolTip("Terms in the chain and the share of the shape's energy they "
                               "capture.")
        self.speed = QDoubleSpinBox()
        self.speed.setRange(1.0, 120.0)
        self.speed.setValue(10.0)
        self.speed.setSuffix(" s/turn")
        self.speed.setToolTip("Speed: seconds for the pen to go once around the shape.")
        self.play = QToolButton()
        self.play.setCheckable(True)
        self.play.setText("▶ Play")
        self.play.setToolTip("Play or pause the epicycles.")
        for w in (self.order_box, self.speed, self.play, self.energy):
            w.setWhatsThis(self.terms.whatsThis())
        self.setWhatsThis("Epicycles: the shape as a sum of rotating phasors c(k)·e^(iks), one "
                          "per frequency; c(k) turns k times per turn, clockwise for k < 0. "
                          "At s = 2π·i/N the end of the full chain is exactly vertex i.")

        row = QHBoxLayout()
        row.addWidget(self.play)
        row.addWidget(self.order_box)
        row.addWidget(QLabel("terms"))
        row.addWidget(self.terms, 1)
        row.addWidget(self.energy)
        row.addWidget(self.speed)
        lay = QVBoxLayout(self)
        lay.setContentsMargins(2, 2, 2, 2)
        lay.addWidget(self.plot, 1)
        lay.addLayout(row)

        self.timer = QTimer(self)
        self.timer.setInterval(33)
        self.timer.timeout.connect(self._tick)
        self.play.toggled.connect(self._on_play)
        self.order_box.currentIndexChanged.connect(self._on_order)
        self.terms.valueChanged.connect(self._on_terms)

        document.shape_changed.connect(self._on_shape_changed)
        document.active_changed.connect(self._mark_dirty)
        document.document_reset.connect(self._mark_dirty)
        self._refresh()

    # -- public --------------------------------------------------------------------
    def set_time(self, s: float) -> None:
        """Put the pen at parameter ``s`` (2π·i/N is vertex i)."""
        self._t = float(s) % (2 * np.pi)
        self._draw_chain()

    def time(self) -> float:
        return self._t

    def set_terms(self, count: int) -> None:
        self.terms.setValue(int(count))

    def set_order(self, by: str) -> None:
        self.order_box.setCurrentIndex(max(0, self.order_box.findData(by)))

    def chain_points(self) -> np.ndarray:
        """The joints of the chain now: c(0) first, the pen last."""
        self._ensure()
        return teaching.epicycle_chain(self._c, self._t, self._order, self.terms.value())

    def energy_fraction(self) -> float:
        self._ensure()
        return float(self._cum[self.terms.value() - 1])

    def is_playing(self) -> bool:
        return self.timer.isActive()

    # -- document ---------------------------------------------------------------------
    def _on_shape_changed(self, which: str) -> None:
        if which == self.document.active:
            self._mark_dirty()

    def _mark_dirty(self, *args) -> None:
        self._dirty = True
        if self.isVisible():
            self._refresh()

    def _ensure(self) -> None:
        if self._dirty:
            self._refresh()

    def _refresh(self) -> None:
        doc = self.document
        source = getattr(self, "source", None)  # the spectrum pane: the selected contour
        self._c = np.asarray(doc.descriptors() if source is None else source.spectrum())
        n = self._c.size
        by = self.order_box.currentData() or "magnitude"
        self._order = teaching.epicycle_order(self._c, by)
        self._cum = teaching.cumulative_energy(self._c, self._order)
        col = shape_color(doc.active)
        self.trail.setPen(pg.mkPen(col, width=2))
        self.shape_item.setPen(pg.mkPen(shape_color(doc.active, 90), width=1))
        count = self.terms.value()
        at_max = count >= self.terms.maximum()
        self.terms.blockSignals(True)
        self.terms.setRange(1, max(1, n - 1))
        if at_max or count > n - 1:
            self.terms.setValue(n - 1)
        self.terms.blockSignals(False)
        z = np.asarray(doc.shape() if source is None else source.contour_points())
        closed = np.append(z, z[:1])
        self.shape_item.setData(closed.real, closed.imag)
        self._dirty = False
        self._draw_trail()
        self._draw_chain()

    def _draw_trail(self) -> None:
        count = self.terms.value()
        tr = teaching.partial_curve(self._c, self._order, count)
        tr = np.append(tr, tr[:1])
        self.trail.setData(tr.real, tr.imag)
        self.energy.setText(f"{count} of {self._order.size} · "
                            f"{100 * self._cum[count - 1]:.2f} % energy")

    def _draw_chain(self) -> None:
        joints = teaching.epicycle_chain(self._c, self._t, self._order, self.terms.value())
        self.chain.setData(joints.real, joints.imag)
        self.pen_tip.setData([joints[-1].real], [joints[-1].imag])
        m = min(MAX_CIRCLES, joints.size - 1)
        radii = np.abs(self._c[self._order[:m]])
        circ = (joints[:m, None] + radii[:, None] * _UNIT[None, :]).ravel()
        self.circles.setData(circ.real, circ.imag)

    # -- controls -------------------------------------------------------------------
    def _on_order(self, *args) -> None:
        self._dirty = True
        self._refresh()

    def _on_terms(self, *args) -> None:
        self._ensure()
        self._draw_trail()
        self._draw_chain()

    def _on_play(self, on: bool) -> None:
        self.play.setText("⏸ Pause" if on else "▶ Play")
        if on and self.isVisible():
            self._last_tick = time.perf_counter()
            self.timer.start()
        else:
            self.timer.stop()

    def _tick(self) -> None:
        now = time.perf_counter()
        dt = min(now - self._last_tick, 0.2)
        self._last_tick = now
        self._t = (self._t + 2 * np.pi * dt / self.speed.value()) % (2 * np.pi)
        self._draw_chain()

    # -- visibility: no work while hidden ----------------------------------------------
    def showEvent(self, ev) -> None:
        super().showEvent(ev)
        if self._dirty:
            self._refresh()
        if self.play.isChecked():
            self._last_tick = time.perf_counter()
            self.timer.start()

    def hideEvent(self, ev) -> None:
        self.timer.stop()
        super().hideEvent(ev)
