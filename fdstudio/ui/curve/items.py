"""The graphics of one shape in the curve editor: outline, handles, start mark, arrow.

One :class:`pyqtgraph.PlotCurveItem` for the outline and one
:class:`pyqtgraph.ScatterPlotItem` for all the handles (never one item per vertex), so
N = 4096 redraws in a few milliseconds; data is updated in place with ``setData``.
"""

from __future__ import annotations

import math

import numpy as np
import pyqtgraph as pg
from PySide6.QtCore import Qt
from PySide6.QtGui import QBrush, QPen, QTransform

from .style import (
    HANDLE_SIZE,
    LARGE_N,
    SELECTED_SIZE,
    background_color,
    blend,
    foreground_color,
    shape_color,
)

__all__ = ["ShapeGraphics", "Markers", "DirectionArrow", "arrow_angle"]

_ACTIVE_Z = 20
_GHOST_Z = 5


def arrow_angle(dx: float, dy: float) -> float:
    """The :class:`pyqtgraph.ArrowItem` angle (degrees) pointing along data direction
    (dx, dy) with the y axis up: the arrow points left at 0° and turns clockwise on
    screen, where y runs down."""
    return math.degrees(math.atan2(dy, -dx))


class Markers(pg.ScatterPlotItem):
    """A ScatterPlotItem that leaves clicks to the editor's ViewBox (pyqtgraph's own one
    accepts a click on a spot, so the editor would never see it)."""

    def mouseClickEvent(self, ev):  # noqa: N802 - pyqtgraph's name
        ev.ignore()

    def set_points(self, x: np.ndarray, y: np.ndarray) -> None:
        """Move the spots in place when their number is unchanged.

        ``setData`` rebuilds every spot's style (Python work per spot, ~10 ms at
        N = 4096); moving vertices changes only positions, so write those into
        pyqtgraph's record array and redo just the geometry bookkeeping ``addPoints``
        does after it.
        """
        data = getattr(self, "data", None)
        if data is None or len(data) != len(x) or len(x) == 0:
            self.setData(x, y)
            return
        data["x"] = x
        data["y"] = y
        self.prepareGeometryChange()
        self.informViewBoundsChanged()
        self.bounds = [None, None]
        self.invalidate()
        self.sigPlotChanged.emit(self)


class DirectionArrow(pg.ArrowItem):
    """An arrow in screen pixels, beside the curve (to the right of the way it runs), so
    the curve's own line does not hide it."""

    OFFSET_PX = 9.0
    SHAPE = {"headLen": 13, "tipAngle": 34, "tailLen": 9, "tailWidth": 3}

    def point(self, dx: float, dy: float) -> None:
        """Point along the data direction (dx, dy)."""
        norm = math.hypot(dx, dy)
        if norm == 0:
            return
        tr = QTransform()
        tr.rotate(arrow_angle(dx, dy))
        path = tr.map(pg.functions.makeArrowPath(**self.SHAPE))
        # right of travel in data is (dy, −dx); on screen, where y runs down, (dy, dx)
        path.translate(dy / norm * self.OFFSET_PX, dx / norm * self.OFFSET_PX)
        self.opts["angle"] = arrow_angle(dx, dy)
        self.path = path
        self.setPath(path)


def _cosmetic(color, width: float = 1.0, style=Qt.PenStyle.SolidLine) -> QPen:
    pen = QPen(color)
    pen.setWidthF(width)
    pen.setCosmetic(True)
    pen.setStyle(style)
    return pen


class ShapeGraphics:
    """Everything drawn for one shape ("start" or "end") on ``plot_item``.

    The active shape shows handles; the other one is a ghost (dashed, translucent,
    no handles). Both show their start vertex and their direction, since the
    correspondence decides the morph.
    """

    def __init__(self, plot_item: pg.PlotItem, which: str) -> None:
        self.which = which
        self.active = False
        self._visible = True
        self._styled_large = False
        self.z = np.zeros(0, dtype=complex)
        self.curve = pg.PlotCurveItem(skipFiniteCheck=True, antialias=True)
        self.handles = Markers(pxMode=True, symbol="o", size=HANDLE_SIZE, hoverable=False)
        self.selected = Markers(pxMode=True, symbol="o", size=SELECTED_SIZE)
        self.start_mark = Markers(pxMode=True, symbol="o", size=15)
        # a slim head with a tail, so which way it points reads at a glance
        self.arrow = DirectionArrow(angle=0, pxMode=True, **DirectionArrow.SHAPE)
        self._items = (self.curve, self.handles, self.selected, self.start_mark, self.arrow)
        for item in self._items:
            plot_item.addItem(item, ignoreBounds=item is not self.curve)
        self.restyle()

    # -- style ---------------------------------------------------------------------
    def _large(self) -> bool:
        # Qt's raster engine strokes width-1 cosmetic pens on a fast path; wide, dashed or
        # translucent strokes of thousands of segments cost several ms per repaint
        return self.z.size > LARGE_N

    def restyle(self) -> None:
        """Apply the colours for the current role, vertex count and palette."""
        color = shape_color(self.which)
        back = background_color()
        fore = foreground_color()
        large = self._large()
        if self.active:
            self.curve.setPen(_cosmetic(color, 1.0 if large else 2.2))
            self.handles.setPen(_cosmetic(color, 1.2))
            self.handles.setBrush(back)
            self.selected.setPen(_cosmetic(fore, 1.6))
            self.selected.setBrush(color)
            self.start_mark.setPen(_cosmetic(color, 2.5))
            self.start_mark.setBrush(blend(color, back, 0.35))
            self.arrow.setPen(_cosmetic(color, 1))
            self.arrow.setBrush(QBrush(color))
        else:
            faded = blend(color, back, 0.45)  # opaque: translucent strokes are slower
            if large:
                self.curve.setPen(_cosmetic(faded, 1.0))
            else:
                self.curve.setPen(_cosmetic(faded, 1.6, Qt.PenStyle.DashLine))
            self.start_mark.setPen(_cosmetic(faded, 2))
            self.start_mark.setBrush(blend(color, back, 0.2))
            self.arrow.setPen(_cosmetic(faded, 1))
            self.arrow.setBrush(QBrush(faded))
        for item in self._items:
            item.setZValue((_ACTIVE_Z if self.active else _GHOST_Z) + (item is not self.curve))
        self.handles.setSize(HANDLE_SIZE if not large else HANDLE_SIZE - 2)
        self.handles.setVisible(self.active and self._visible)
        self.selected.setVisible(self.active and self._visible)
        self._styled_large = large

    def set_active(self, active: bool) -> None:
        if active != self.active:
            self.active = active
            self.restyle()
            self.set_shape(self.z)

    def set_visible(self, visible: bool) -> None:
        self._visible = visible
        for item in (self.curve, self.start_mark, self.arrow):
            item.setVisible(visible)
        self.handles.setVisible(visible and self.active)
        self.selected.setVisible(visible and self.active)

    # -- data ----------------------------------------------------------------------
    def set_shape(self, z: np.ndarray) -> None:
        """Redraw from the vertices ``z``."""
        self.z = z
        n = z.size
        if n == 0:
            return
        closed = np.empty(n + 1, dtype=complex)
        closed[:n] = z
        closed[n] = z[0]
        self.curve.setData(closed.real, closed.imag)
        if self._large() != self._styled_large:
            self.restyle()
        if self.active:
            self.handles.set_points(z.real, z.imag)
        self.start_mark.set_points(z.real[:1], z.imag[:1])
        # the arrow sits a little way along the curve, pointing the way it runs
        # (its tip halfway along an edge, so it hides no handle)
        i = min(max(1, round(n / 16)), n - 1)
        a, b = z[i], z[(i + 1) % n]
        d = b - z[i - 1]
        tip = 0.5 * (a + b)
        self.arrow.setPos(float(tip.real), float(tip.imag))
        self.arrow.point(d.real, d.imag)

    def set_selection(self, indices: np.ndarray) -> None:
        pts = self.z[indices[indices < self.z.size]] if self.z.size else self.z
        if pts.size or len(self.selected.data):
            self.selected.set_points(pts.real, pts.imag)
