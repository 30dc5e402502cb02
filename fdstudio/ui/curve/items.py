"""The pyqtgraph items one shape of the curve editor is drawn with;
:class:`~fdstudio.ui.curve.graphics.ShapeGraphics` puts them together, one per shape.

:class:`Outline` (the outline), :class:`ContourFill` (a compound key's fill) and
:class:`Markers` (handles, start mark, selection) can repaint just the part of them a drag
moved; the outline and the fill draw only the contours that meet the rectangle being
repainted. :class:`DirectionArrow` shows which way the shape runs.
"""
from __future__ import annotations

import math
from typing import cast

import numpy as np
import pyqtgraph as pg
from pyqtgraph.Qt import OpenGLHelpers
from PySide6.QtCore import QRectF, Qt
from PySide6.QtGui import QBrush, QPainterPath, QPen, QTransform
from PySide6.QtWidgets import QGraphicsItem

from ..items.contours import closed_contours, compound_path, polygons_path
from ..items.scatter import LeanScatter

__all__ = ["Outline", "ContourFill", "Markers", "DirectionArrow", "arrow_angle",
           "compound_path", "closed_contours"]

#: Pixels around the exposed rectangle in which a contour is still drawn (pen, AA).
_CULL_PAD_PX = 4.0


def arrow_angle(dx: float, dy: float) -> float:
    """The :class:`pyqtgraph.ArrowItem` angle (degrees) pointing along data direction
    (dx, dy) with the y axis up: the arrow points left at 0° and turns clockwise on
    screen, where y runs down."""
    return math.degrees(math.atan2(dy, -dx))


class _Partial:
    """Mixin for a pyqtgraph item that can repaint just the part of it that moved.

    While :attr:`partial` is a rectangle (item coordinates), a data change repaints only
    that rectangle. It is set only when the change leaves the item's bounding rectangle
    as it was (so Qt's geometry bookkeeping, which ``prepareGeometryChange`` would redo,
    still holds) and everything that moved lies inside it. :meth:`set_grown` widens the
    bounding rectangle to a given one, so that a drag whose contour pokes out of the
    shape's rectangle keeps it as it was for the next steps.
    """

    partial: QRectF | None = None
    _grown: QRectF | None = None

    def prepareGeometryChange(self) -> None:
        if self.partial is None:
            super().prepareGeometryChange()  # type: ignore[misc]

    def update(self, *args) -> None:
        if self.partial is not None and not args:
            super().update(self.partial)  # type: ignore[misc]
        else:
            super().update(*args)  # type: ignore[misc]

    def set_grown(self, rect: QRectF | None) -> None:
        """Let the bounding rectangle be at least ``rect`` (None: the item's own)."""
        if rect != self._grown:
            super().prepareGeometryChange()  # type: ignore[misc]
            self._grown = None if rect is None else QRectF(rect)

    def boundingRect(self) -> QRectF:
        rect = super().boundingRect()  # type: ignore[misc]
        return rect if self._grown is None else rect.united(self._grown)


class Outline(_Partial, pg.PlotCurveItem):
    """The outline: a PlotCurveItem that can repaint just the part that moved, and whose
    path, for a compound key, is made of the contours' polygons (:attr:`polygons`, each
    closed on itself: the same moveTo/lineTo elements pyqtgraph makes from the data and
    its ``connect`` array), so a drag converts only the moved contours' vertices."""

    polygons: list | None = None
    boxes: np.ndarray | None = None  # each polygon's (xmin, ymin, xmax, ymax)

    def __init__(self, *args, **kwargs) -> None:
        super().__init__(*args, **kwargs)
        self.setFlag(QGraphicsItem.GraphicsItemFlag.ItemUsesExtendedStyleOption)

    def paint(self, p, opt, widget) -> None:
        """As PlotCurveItem paints, but a repaint of a small rectangle strokes only the
        contours that reach it (the others leave no pixel there)."""
        pen = self.opts["pen"]
        polys, shadow = self.polygons, self.opts["shadowPen"]
        if (polys is None or self._exportOpts is not False or self.xData is None
                or not len(self.xData) or self.opts["fillLevel"] is not None
                or self.opts["compositionMode"] is not None
                or (shadow is not None and shadow.style() != Qt.PenStyle.NoPen)
                or pen is None or pen.style() != Qt.PenStyle.SolidLine
                or self._shouldUseDrawLineSegments(pen)
                or isinstance(widget, OpenGLHelpers.GraphicsViewGLWidget)):
            super().paint(p, opt, widget)
            return
        keep = _meeting(self.boxes, opt.exposedRect, p)
        if keep is None:
            super().paint(p, opt, widget)
            return
        if not keep.size:
            return
        path = QPainterPath()
        for j in keep.tolist():
            path.addPolygon(polys[j])
        p.setRenderHint(p.RenderHint.Antialiasing, bool(self.opts["antialias"]))
        p.setPen(pen)
        p.drawPath(path)

    def invalidateBounds(self) -> None:
        if self.partial is None:
            super().invalidateBounds()
        else:  # the rectangle is the widened one, as it was; the data bounds are asked anew
            self._boundsCache = [None, None]

    def getPath(self):
        if self.polygons is None:
            return super().getPath()
        if self.path is None:
            path = QPainterPath()
            for poly in self.polygons:
                path.addPolygon(poly)
            self.path = path
            self.fillPath = None
            self._fillPathList = None
            self._mouseShape = None
        return self.path


class ContourFill(QGraphicsItem):
    """The fill of a compound shape (non-zero winding: holes stay empty), painted as
    :class:`QGraphicsPathItem` paints a pen-less path, but with its bounding rectangle
    given by :meth:`setPath`'s caller, so an edit of one contour that leaves it as it
    was repaints that contour's rectangle only (``partial``) instead of the whole shape."""

    def __init__(self) -> None:
        super().__init__()
        self._path = QPainterPath()
        self._rect = QRectF()
        self._brush = QBrush()
        self._pen = QPen(Qt.PenStyle.NoPen)
        self.polygons: list | None = None  # the path's polygons, one a contour
        self.boxes: np.ndarray | None = None  # each polygon's (xmin, ymin, xmax, ymax)
        self.setAcceptedMouseButtons(Qt.MouseButton.NoButton)
        self.setFlag(QGraphicsItem.GraphicsItemFlag.ItemUsesExtendedStyleOption)

    def setPath(self, path: QPainterPath, rect: QRectF | None = None,
                partial: QRectF | None = None) -> None:
        """Show ``path``; ``rect`` its bounding rectangle (default: computed); with
        ``partial``, and ``rect`` as before, only ``partial`` is repainted. Set
        :attr:`polygons` and :attr:`boxes` (or None) with it."""
        rect = QRectF(path.controlPointRect()) if rect is None else QRectF(rect)
        if partial is not None and rect == self._rect:
            self._path = path
            self.update(partial)
            return
        self.prepareGeometryChange()
        self._path = path
        self._rect = rect
        self.update()

    def path(self) -> QPainterPath:
        return QPainterPath(self._path)

    def setBrush(self, brush: QBrush) -> None:
        self._brush = QBrush(brush)
        self.update()

    def brush(self) -> QBrush:
        return QBrush(self._brush)

    def setPen(self, pen: QPen) -> None:
        self._pen = QPen(pen)
        self.update()

    def boundingRect(self) -> QRectF:
        return QRectF(self._rect)

    def shape(self) -> QPainterPath:
        return QPainterPath(self._path)

    def paint(self, painter, option, widget=None) -> None:
        path = self._path
        keep = None
        if self.polygons is not None and self._pen.style() == Qt.PenStyle.NoPen:
            # a small repaint fills only the contours that reach it: the others add no
            # winding there (a hole lies inside its outer, so that is drawn too)
            keep = _meeting(self.boxes, option.exposedRect, painter)
        if keep is not None:
            if not keep.size:
                return
            polygons = cast(list, self.polygons)  # keep is set only when polygons is not None
            path = polygons_path([polygons[j] for j in keep.tolist()])
        painter.setPen(self._pen)
        painter.setBrush(self._brush)
        painter.drawPath(path)


class Markers(_Partial, LeanScatter):
    """A scatter that leaves clicks to the editor's ViewBox (pyqtgraph's own one accepts a
    click on a spot, so the editor would never see it); see :class:`LeanScatter` for
    what else it saves."""

    def mouseClickEvent(self, ev):
        ev.ignore()

    def set_points(self, x: np.ndarray, y: np.ndarray) -> None:
        """Move the spots in place when their number is unchanged.

        ``setData`` rebuilds every spot's style (Python work per spot, ~1 µs each);
        moving vertices changes only positions, so write those into pyqtgraph's record
        array and redo just the geometry bookkeeping ``addPoints`` does after it. Spots
        that did not move are left alone (and so not repainted).
        """
        data = getattr(self, "data", None)
        if data is None or len(data) != len(x) or len(x) == 0:
            if data is None or len(data) or len(x):
                self.setData(x, y)
            return
        if np.array_equal(data["x"], x) and np.array_equal(data["y"], y):
            return  # nothing moved: nothing to repaint
        data["x"] = x
        data["y"] = y
        self._moved_in_place()
        self._sync_visible()


class DirectionArrow(pg.ArrowItem):
    """An arrow in screen pixels, beside the curve (to the right of the way it runs), so
    the curve's own line does not hide it."""

    OFFSET_PX = 9.0
    SHAPE = {"headLen": 13, "tipAngle": 34, "tailLen": 9, "tailWidth": 3}

    def point(self, dx: float, dy: float) -> None:
        """Point along the data direction (dx, dy)."""
        norm = math.hypot(dx, dy)
        if norm == 0 or (dx, dy) == getattr(self, "_pointing", None):
            return
        self._pointing = (dx, dy)
        tr = QTransform()
        tr.rotate(arrow_angle(dx, dy))
        path = tr.map(pg.functions.makeArrowPath(**self.SHAPE))
        # right of travel in data is (dy, −dx); on screen, where y runs down, (dy, dx)
        path.translate(dy / norm * self.OFFSET_PX, dx / norm * self.OFFSET_PX)
        self.opts["angle"] = arrow_angle(dx, dy)
        self.path = path
        self.setPath(path)


def _meeting(boxes: np.ndarray | None, rect: QRectF, painter) -> np.ndarray | None:
    """Indices of the contours whose box (rows of xmin, ymin, xmax, ymax) meets ``rect``
    (item coordinates) grown by a few pixels of ``painter`` (pen, antialiasing), or None
    when most do (then the whole path is drawn as it is)."""
    if boxes is None or not len(boxes):
        return None
    tr = painter.transform()
    sx, sy = math.hypot(tr.m11(), tr.m12()), math.hypot(tr.m21(), tr.m22())
    if not (sx > 0 and sy > 0):
        return None
    mx, my = _CULL_PAD_PX / sx, _CULL_PAD_PX / sy
    keep = np.flatnonzero((boxes[:, 0] <= rect.right() + mx) & (boxes[:, 2] >= rect.left() - mx)
                          & (boxes[:, 1] <= rect.bottom() + my)
                          & (boxes[:, 3] >= rect.top() - my))
    return None if keep.size > len(boxes) // 2 else keep
