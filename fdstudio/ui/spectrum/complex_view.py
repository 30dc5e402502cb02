"""The selected c(k) as a point in the complex plane: amplitude and phase in one gesture.

The pane feeds it; dragging the point reports positions through the handle's signals.
"""

from __future__ import annotations

import numpy as np
import pyqtgraph as pg
from PySide6.QtCore import Qt
from PySide6.QtWidgets import QGraphicsView

from ..items.handles import DragHandles
from ..items.scatter import Spots, nearly_equal
from ..theme import ACCENT, GHOST_ALPHA, plot_colors, shape_color

__all__ = ["ComplexPlaneView"]

_CIRCLE = np.exp(2j * np.pi * np.linspace(0.0, 1.0, 129))


class ComplexPlaneView(pg.PlotWidget):
    """Re/Im plane with c(k) (draggable), the value it was loaded with and the other shape's."""

    def __init__(self, parent=None) -> None:
        bg, fg = plot_colors()
        super().__init__(parent, background=bg)
        # a solid background is one fill; pyqtgraph's background cache blits a pixmap
        # instead, which Qt's raster engine splits over its thread pool and waits for
        # (slower per repaint, and much slower when the cores are busy)
        self.setCacheMode(QGraphicsView.CacheModeFlag.CacheNone)
        self._frozen = False
        self._values: list[complex] = []
        plot = self.getPlotItem()
        plot.setMenuEnabled(False)
        plot.hideButtons()
        plot.setAspectLocked(True)
        plot.showGrid(x=True, y=True, alpha=0.15)
        for name in ("left", "bottom"):
            ax = plot.getAxis(name)
            ax.setPen(fg)
            ax.setTextPen(fg)
            ax.enableAutoSIPrefix(False)
        plot.setLabel("bottom", "Re c(k)")
        plot.setLabel("left", "Im c(k)")
        axis_pen = pg.mkPen(fg, width=1)
        axis_pen.setCosmetic(True)
        self.h_axis = pg.InfiniteLine(pos=0, angle=0, pen=axis_pen)
        self.v_axis = pg.InfiniteLine(pos=0, angle=90, pen=axis_pen)
        self.circle = pg.PlotCurveItem(pen=pg.mkPen(ACCENT, width=1, style=Qt.PenStyle.DashLine))
        self.ray = pg.PlotCurveItem(pen=pg.mkPen(ACCENT, width=2))
        self.reference = Spots(size=11, pen=pg.mkPen(fg, width=1.5), brush=None, symbol="s")
        self.other = Spots(size=11, pen=pg.mkPen(shape_color("end", 200), width=2), brush=None)
        self.handle = DragHandles(size=14, hit_radius=10, cursor=Qt.CursorShape.SizeAllCursor,
                                  pen=pg.mkPen(ACCENT, width=2), brush=pg.mkBrush(ACCENT))
        self.handle.setZValue(5)
        for item in (self.h_axis, self.v_axis):
            plot.addItem(item, ignoreBounds=True)
        for item in (self.circle, self.ray, self.reference, self.other, self.handle):
            plot.addItem(item)
        plot.getViewBox().enableAutoRange(enable=False)
        self.setToolTip("c(k) in the complex plane: drag the point to set amplitude and phase "
                        "at once (Esc cancels). Square: the value when the shape was loaded.")

    def set_other_color(self, which: str) -> None:
        self.other.setPen(pg.mkPen(shape_color(which, max(GHOST_ALPHA, 200)), width=2))

    def set_values(self, k: int, value: complex, reference: complex | None,
                   other: complex | None, scale: float = 0.0) -> None:
        """Show c(k) = ``value``, the loaded ``reference`` and the ``other`` shape's c(k).

        ``scale`` (the spectrum's largest |c(k)|) keeps the view at least a tenth of it
        wide, so a coefficient that is zero up to rounding is shown at a useful scale
        rather than magnified to 1e-17.
        """
        self._scale = float(scale)
        v = complex(value)
        self.handle.set_handles(np.array([v.real]), np.array([v.imag]), np.array([int(k)]))
        ray = np.array([0.0, v.real]), np.array([0.0, v.imag])
        ox, oy = self.ray.getData()
        if ox is None or not (nearly_equal(ox, ray[0]) and nearly_equal(oy, ray[1])):
            self.ray.setData(*ray)
            circ = abs(v) * _CIRCLE
            self.circle.setData(circ.real, circ.imag)
        for item, point in ((self.reference, reference), (self.other, other)):
            if point is None:
                item.set_points([], [])
            else:
                item.set_points([point.real], [point.imag])
        self._values = [v] + [x for x in (reference, other) if x is not None]
        if not self._frozen:
            self.fit()

    def fit(self) -> None:
        """Frame the origin and every value shown."""
        r = max((abs(x) for x in self._values), default=0.0)
        r = max(1.25 * r, 0.1 * getattr(self, "_scale", 0.0))
        r = r if r > 0 else 1.0
        self.getPlotItem().getViewBox().setRange(xRange=(-r, r), yRange=(-r, r), padding=0)

    def freeze(self, frozen: bool) -> None:
        """Hold the view still during a drag (the cursor maps steadily); refit afterwards."""
        self._frozen = bool(frozen)
        if not frozen:
            self.fit()
