"""The key frames marked across a timeline plot: one item for every key's line.

An animation of 100 keys marks 98 inner key frames in each of the timeline's four plots.
As one ``pg.InfiniteLine`` each, every repaint near the playhead ran one Python ``paint``
per line (~20 ms a frame step over 4 × 98 lines, which a cache does not stop); this item
draws all of a plot's key lines in one ``paint`` (one ``drawLines`` call).
"""

from __future__ import annotations

import numpy as np
import pyqtgraph as pg
from PySide6.QtCore import QLineF, QRectF

__all__ = ["KeyLines"]


class KeyLines(pg.GraphicsObject):
    """Vertical lines at ``frames`` across the whole height of the plot's view.

    Like ``pg.InfiniteLine(angle=90)``: the lines span whatever y range is shown and take
    no part in the plot's auto-range (add it with ``ignoreBounds=True``).
    """

    def __init__(self, pen) -> None:
        super().__init__()
        self._pen = pg.mkPen(pen)
        self._x = np.zeros(0)
        self._rect: QRectF | None = None

    def set_frames(self, frames) -> None:
        """Mark ``frames`` (a line each)."""
        x = np.asarray(frames, dtype=float).ravel()
        if x.shape == self._x.shape and np.array_equal(x, self._x):
            return
        self.prepareGeometryChange()
        self._x = x
        self._rect = None
        self.update()

    def frames(self) -> list[float]:
        """The frames marked, in order given."""
        return self._x.tolist()

    def viewRangeChanged(self) -> None:
        self.prepareGeometryChange()
        self._rect = None

    def boundingRect(self) -> QRectF:
        if self._rect is None:
            vb = self.getViewBox()
            if vb is None or not self._x.size:
                self._rect = QRectF()
            else:
                (_x0, _x1), (y0, y1) = vb.viewRange()
                px = self.pixelWidth() or 0.0  # the pen's width and a pixel to spare
                pad = px * (self._pen.widthF() + 2.0)
                lo, hi = float(self._x.min()), float(self._x.max())
                self._rect = QRectF(lo - pad, y0, hi - lo + 2 * pad, y1 - y0)
        return self._rect

    def paint(self, p, *args) -> None:
        if not self._x.size:
            return
        vb = self.getViewBox()
        if vb is None:
            return
        _, (y0, y1) = vb.viewRange()
        p.setPen(self._pen)
        p.drawLines([QLineF(x, y0, x, y1) for x in self._x.tolist()])
