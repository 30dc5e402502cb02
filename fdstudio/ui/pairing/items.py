"""The pairing view's colours and plot items: its ViewBox (clicks, pin drags, hover) and
markers that leave clicks to it."""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
import pyqtgraph as pg
from PySide6.QtCore import QPointF, Qt, Signal
from PySide6.QtGui import QColor, QPolygonF

__all__ = ["PAIR_COLORS", "NOTE_SHRINKS", "NOTE_GROWS", "FILL_ALPHA", "PIN_SELECTED",
           "PIN_SIZE", "pair_color", "polygon", "box", "Marks", "PairingViewBox"]

#: One colour per contour pair (cycled): distinct hues, readable on light and dark
#: backgrounds, apart from the accent's magenta (the selected pin's).
PAIR_COLORS = ("#1f77b4", "#ff7f0e", "#2ca02c", "#9467bd", "#8c564b", "#17becf",
               "#bcbd22", "#d62728", "#7f7f7f", "#393b79")
NOTE_SHRINKS = "shrinks to a point"
NOTE_GROWS = "grows from a point"
#: Opacity (0-255) of a contour's fill in its pair's colour.
FILL_ALPHA = 55
#: The selected pin (the others take the palette's text colour, rimmed with its base).
PIN_SELECTED = QColor("#e6007e")
PIN_SIZE = 11

Left = Qt.MouseButton.LeftButton
Right = Qt.MouseButton.RightButton


def pair_color(t: int, alpha: int = 255) -> QColor:
    """The colour of contour pair ``t``."""
    c = QColor(PAIR_COLORS[t % len(PAIR_COLORS)])
    c.setAlpha(alpha)
    return c


def polygon(z: np.ndarray, offset: complex = 0j) -> QPolygonF:
    """A closed polygon ``z`` (complex), moved by ``offset``, as a QPolygonF."""
    w = np.asarray(z) + offset
    return QPolygonF([QPointF(float(v.real), float(v.imag)) for v in w])


def box(contours) -> tuple[float, float, float, float]:
    """(x0, y0, x1, y1) of every contour."""
    z = np.concatenate(contours)
    return float(z.real.min()), float(z.imag.min()), float(z.real.max()), float(z.imag.max())


class Marks(pg.ScatterPlotItem):
    """Markers that leave clicks to the view (a plain scatter takes those on its points,
    before the ViewBox sees them)."""

    def mouseClickEvent(self, ev):
        ev.ignore()


class PairingViewBox(pg.ViewBox):
    """A ViewBox that hands clicks to the view and drags a pin when one is under the
    button (otherwise it pans, as pyqtgraph's drag protocol has it); the cursor is an open
    hand over a pin.

    ``grab(point) -> bool`` says whether a pin is under a view point (set by the view).
    """

    sigClicked = Signal(object, object, object)  # view point, button, screen point
    sigPinDragStarted = Signal(object)
    sigPinDragged = Signal(object)
    sigPinDragFinished = Signal(object)

    def __init__(self) -> None:
        super().__init__(lockAspect=True)
        self.grab: Callable[[QPointF], bool] | None = None
        self._dragging = False

    def mouseDragEvent(self, ev, axis=None):
        if ev.button() == Left:
            if ev.isStart():
                p = self.mapSceneToView(ev.buttonDownScenePos())
                self._dragging = bool(self.grab is not None and self.grab(p))
                if self._dragging:
                    self.sigPinDragStarted.emit(p)
            if self._dragging:
                ev.accept()
                p = self.mapSceneToView(ev.scenePos())
                if ev.isFinish():
                    self._dragging = False
                    self.sigPinDragFinished.emit(p)
                else:
                    self.sigPinDragged.emit(p)
                return
        super().mouseDragEvent(ev, axis)

    def hoverEvent(self, ev):
        over = False
        if not ev.isExit() and self.grab is not None:
            over = self.grab(self.mapSceneToView(ev.scenePos()))
        if over:
            self.setCursor(Qt.CursorShape.OpenHandCursor)
        else:
            self.unsetCursor()

    def mouseClickEvent(self, ev):
        if ev.button() in (Left, Right) and not ev.double():
            ev.accept()
            self.sigClicked.emit(self.mapSceneToView(ev.scenePos()), ev.button(),
                                 ev.screenPos())
            return
        super().mouseClickEvent(ev)
