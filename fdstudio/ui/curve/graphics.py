"""The graphics of one shape in the curve editor: outline, handles, start mark, arrow.

One :class:`pyqtgraph.PlotCurveItem` for the outline and one
:class:`pyqtgraph.ScatterPlotItem` for all the handles (never one item per vertex); data
is updated in place. What is drawn follows the view (:mod:`fdstudio.ui.items.screen`):
above :data:`~fdstudio.ui.theme.LARGE_N` vertices the outline is clipped to the view and
thinned to a vertex or two per half pixel, and handles are drawn only while they can be
told apart (their median spacing on screen at least
:data:`~fdstudio.ui.theme.MIN_HANDLE_SPACING_PX`, at most
:data:`~fdstudio.ui.theme.MAX_HANDLES` in view) — zoom in to see them. Vertices are grabbed by a
hit test on the shape itself, so a drag works whether or not its handle is drawn, and
the hovered and the selected vertices are always marked. Markers with nothing to show
are hidden, so a repaint skips them.
"""

from __future__ import annotations

from typing import cast

import numpy as np
import pyqtgraph as pg
from PySide6.QtCore import QRectF, Qt
from PySide6.QtGui import QBrush, QColor, QPen, QTransform
from PySide6.QtWidgets import QGraphicsItem

from ..items.contours import closed_contours, contour_polygon, polygons_path
from ..items.screen import (
    CELL_PX,
    ScreenRect,
    handle_layout,
    thin_markers,
    to_pixels,
    visible_polyline,
)
from ..theme import (
    HANDLE_SIZE,
    LARGE_N,
    MAX_HANDLES,
    MIN_HANDLE_SPACING_PX,
    SELECTED_CELL_PX,
    SELECTED_SIZE,
    background_color,
    blend,
    foreground_color,
    shape_color,
)
from .items import ContourFill, DirectionArrow, Markers, Outline

__all__ = ["ShapeGraphics"]

_ACTIVE_Z = 20
_GHOST_Z = 5
#: Pixels around a moved contour that an edit repaints: the start mark (15 px) with its
#: pen, the outline's pen and antialiasing.
_PARTIAL_PAD_PX = 16.0
#: An edit moving at most this share of a compound key's vertices repaints only around
#: the contours it moved.
_PARTIAL_SHARE = 0.25


def _cosmetic(color, width: float = 1.0, style=Qt.PenStyle.SolidLine) -> QPen:
    pen = QPen(color)
    pen.setWidthF(width)
    pen.setCosmetic(True)
    pen.setStyle(style)
    return pen


def _boxes(z: np.ndarray, offsets) -> np.ndarray:
    """Each contour's (xmin, ymin, xmax, ymax)."""
    o = np.asarray(offsets[:-1])
    x, y = z.real, z.imag
    return np.stack([np.minimum.reduceat(x, o), np.minimum.reduceat(y, o),
                     np.maximum.reduceat(x, o), np.maximum.reduceat(y, o)], axis=1)


def _same(old: np.ndarray, z: np.ndarray) -> bool:
    """Whether ``z`` holds the vertices ``old`` held (an array given again is the same
    only when read-only: one written in place may have moved)."""
    if old is z:
        return not z.flags.writeable
    return old.shape == z.shape and bool(np.array_equal(old, z))


def _closed_polygon(c: np.ndarray):
    """One contour's outline polygon: its vertices and the first again."""
    return contour_polygon(np.append(c, c[:1]))


class ShapeGraphics:
    """Everything drawn for one shape ("start" or "end") on ``plot_item``.

    The active shape shows handles; the other one is a ghost (dashed, translucent,
    no handles). Both show their start vertex and their direction, since the
    correspondence decides the morph. What depends on the zoom (the thinned outline,
    which handles are drawn) is redone when the view changes.
    """

    def __init__(self, plot_item: pg.PlotItem, which: str) -> None:
        self.which = which
        self.active = False
        self._visible = True
        self._styled_large = False
        self.z = np.zeros(0, dtype=complex)
        self.offsets: tuple[int, ...] = (0, 0)
        self.holes: tuple[bool, ...] = (False,)
        self.contour = 0  # the selected contour: its vertices have handles
        self._selection = np.zeros(0, dtype=np.int64)
        # while a drag moves a few contours: the data rectangle the items' bounding
        # rectangles are widened to (None: their own), and what a step repaints
        self._grown_data: tuple[float, float, float, float] | None = None
        self._partial: QRectF | None = None
        # each contour's QPolygonF, closed on itself: the outline's and the fill's (one list)
        self._polygons: list = []
        self._outlines: list = self._polygons
        self._boxes = np.zeros((0, 4))  # each contour's (xmin, ymin, xmax, ymax)
        # the (vertices, offsets) of a compound key's outline as last given to it
        self._drawn: tuple[np.ndarray, tuple[int, ...]] | None = None
        self.view_box: pg.ViewBox = plot_item.getViewBox()
        # a key of several contours is filled, holes left empty, as one path item
        self.fill = ContourFill()
        self.fill.setPen(QPen(Qt.PenStyle.NoPen))
        self.fill.setVisible(False)
        plot_item.addItem(self.fill, ignoreBounds=True)
        # the selected contour of several, drawn over the others
        self.contour_curve = pg.PlotCurveItem(skipFiniteCheck=True, antialias=True)
        self.contour_curve.setVisible(False)
        plot_item.addItem(self.contour_curve, ignoreBounds=True)
        self.curve = Outline(skipFiniteCheck=True, antialias=True)
        self.handles = Markers(pxMode=True, symbol="o", size=HANDLE_SIZE, hoverable=False)
        self.selected = Markers(pxMode=True, symbol="o", size=SELECTED_SIZE)
        self.start_mark = Markers(pxMode=True, symbol="o", size=15)
        # a slim head with a tail, so which way it points reads at a glance
        self.arrow = DirectionArrow(angle=0, pxMode=True, **DirectionArrow.SHAPE)
        self._items: tuple[QGraphicsItem, ...] = (
            self.curve, self.handles, self.selected, self.start_mark, self.arrow)
        for item in self._items:
            plot_item.addItem(item, ignoreBounds=item is not self.curve)
        self._items = (*self._items, self.contour_curve)
        # the outline, fill and markers of a large shape come from a pixmap while the view and
        # the shape stay: a scrub repaints the whole view under the current frame, and
        # stroking and filling 50 000 vertices again cost ~10 ms a frame. While the shape is
        # dragged (set_editing) they are drawn directly: an item that changes at every step
        # would be re-rendered into its pixmap and then blitted, ~3x a drag step
        # (benchmarks/bench_ui_curve.py)
        self._cached: tuple[QGraphicsItem, ...] = (self.curve, self.fill, self.handles,
                                                   self.selected, self.start_mark)
        self.editing = False
        self._set_cache(True)
        self.view_box.sigRangeChanged.connect(self._on_view_changed)
        self.view_box.sigResized.connect(self._on_view_changed)
        self.restyle()

    # -- cache ---------------------------------------------------------------------
    def _set_cache(self, cached: bool) -> None:
        mode = (QGraphicsItem.CacheMode.DeviceCoordinateCache if cached
                else QGraphicsItem.CacheMode.NoCache)
        for item in self._cached:
            if item.cacheMode() != mode:
                item.setCacheMode(mode)

    def set_editing(self, editing: bool) -> None:
        """A drag of this shape starts (True) or ends (False): while it lasts its items
        are painted directly, not from their device-coordinate cache (it would be
        re-rendered at every step); the cache is back once the drag ends."""
        editing = bool(editing)
        if editing != self.editing:
            self.editing = editing
            self._set_cache(not editing)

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
        fill = QColor(color)
        fill.setAlpha(60 if self.active else 28)
        self.fill.setBrush(QBrush(fill))
        self.contour_curve.setPen(_cosmetic(color, 3.2))
        for item in self._items:
            item.setZValue((_ACTIVE_Z if self.active else _GHOST_Z) + (item is not self.curve))
        self.fill.setZValue((_ACTIVE_Z if self.active else _GHOST_Z) - 1)
        self.handles.setSize(HANDLE_SIZE if not large else HANDLE_SIZE - 2)
        self.selected.set_shown(self.active and self._visible)
        if not self.active:
            self.handles.set_shown(False)
        self._styled_large = large

    def set_active(self, active: bool) -> None:
        if active != self.active:
            self.active = active
            self.restyle()
            self.set_shape(self.z, (self.offsets, self.holes))

    def set_visible(self, visible: bool) -> None:
        self._visible = visible
        for item in (self.curve, self.start_mark, self.arrow):
            item.setVisible(visible)
        self.fill.setVisible(visible and self.several)
        self.contour_curve.setVisible(visible and self.several and self.active)
        self._draw_handles()
        self.selected.set_shown(visible and self.active)

    def handles_drawn(self) -> bool:
        """Whether vertex handles are drawn now (they are not while they would overlap)."""
        return self.handles.isVisible()

    # -- data ----------------------------------------------------------------------
    @property
    def several(self) -> bool:
        """Whether the shape has more than one contour: then it is drawn filled (the fill
        tells which contour lies inside which), contour by contour with the selected one
        over the others, repainting only around the contours a drag moves. One contour
        alone is its outline (clipped to the view when large), unfilled, as drawn since
        0.1 (a contour alone is never a hole: a shape keeps an outer contour)."""
        return len(self.offsets) > 2

    def contour_range(self) -> tuple[int, int]:
        """(first, last + 1) vertex index of the selected contour (all of a single outline)."""
        j = min(self.contour, len(self.offsets) - 2)
        return int(self.offsets[j]), int(self.offsets[j + 1])

    def set_contour(self, j: int) -> None:
        """Select contour j: it gets the handles, the arrow and a thicker outline."""
        j = int(min(max(j, 0), len(self.offsets) - 2))
        if j != self.contour:
            self.contour = j
            self.set_shape(self.z, (self.offsets, self.holes))

    def set_shape(self, z: np.ndarray, layout: tuple | None = None) -> None:
        """Redraw from the vertices ``z``; ``layout`` is its ``(offsets, holes)`` (default:
        one contour)."""
        old, old_offsets = self.z, self.offsets
        self.z = z
        n = z.size
        if n == 0:
            return
        if layout is None:
            self.offsets, self.holes = (0, n), (False,)
        else:
            self.offsets = tuple(int(o) for o in layout[0])
            self.holes = tuple(bool(h) for h in layout[1])
        if self.contour > len(self.offsets) - 2:
            self.contour = 0
        if self._large() != self._styled_large:
            self.restyle()
        several = self.several
        # the same vertices and contours again (a role or contour switch, the handlers of
        # one load each redrawing): the polygons, fill and start marks stand as they are
        same = (several and self.offsets == old_offsets
                and len(self._polygons) == len(self.offsets) - 1 and _same(old, z))
        if same:
            self._set_grown(None)
            self._partial = None
        elif several:
            x, y = z.real, z.imag
            bounds = (float(x.min()), float(x.max()), float(y.min()), float(y.max()))
            moved = self._moved(old, z) if self.offsets == old_offsets else None
            partial = None if moved is None else self._moved_rect(old, z, moved)
            if partial is None:
                self._set_grown(None)
            elif not self._within_grown(bounds):
                # one whole repaint with room around the shape; the next steps of the
                # drag fit in it and repaint only around what they move
                self._set_grown(self._grow(bounds))
                partial = None
            self._partial = partial
            starts = np.asarray(self.offsets[:-1])
            self.start_mark.partial = partial
            try:
                self.start_mark.set_points(z.real[starts], z.imag[starts])
            finally:
                self.start_mark.partial = None
            xmin, xmax, ymin, ymax = self._grown_data or bounds
            o = self.offsets
            if moved is None or len(self._polygons) != len(o) - 1:
                # each contour closed on itself, sliced from every contour closed at once;
                # the fill shares them (a closed polygon's subpath is the same path)
                closed, _ = closed_contours(z, o)
                cut = (np.asarray(o) + np.arange(len(o))).tolist()
                self._outlines = [contour_polygon(closed[cut[j]:cut[j + 1]])
                                  for j in range(len(o) - 1)]
                self._polygons = self._outlines
                self._boxes = _boxes(z, o)
            else:  # only the moved contours' polygons are new
                self._boxes = self._boxes.copy()  # the items may be painting the old one
                for j in moved:
                    c = z[o[j]:o[j + 1]]
                    self._outlines[j] = _closed_polygon(c)  # the fill's too
                    self._boxes[j] = (c.real.min(), c.imag.min(), c.real.max(), c.imag.max())
            self.fill.polygons, self.fill.boxes = self._polygons, self._boxes
            self.fill.setPath(polygons_path(self._polygons),
                              QRectF(xmin, ymin, xmax - xmin, ymax - ymin), partial)
        else:
            self._set_grown(None)
            self._polygons = self._outlines = []
            self.fill.polygons = self.fill.boxes = None
            self.start_mark.set_points(z.real[:1], z.imag[:1])
        self.fill.setVisible(several and self._visible)
        # the arrow sits a little way along the (selected) contour, pointing the way it
        # runs (its tip halfway along an edge, so it hides no handle)
        lo, hi = self.contour_range()
        c = z[lo:hi]
        m = c.size
        i = min(max(1, round(m / 16)), m - 1)
        a, b = c[i], c[(i + 1) % m]
        d = b - c[i - 1]
        tip = 0.5 * (a + b)
        self.arrow.setPos(float(tip.real), float(tip.imag))
        self.arrow.point(d.real, d.imag)
        try:
            self._draw_screen()
        finally:
            self._partial = None

    def _within_grown(self, bounds: tuple[float, float, float, float]) -> bool:
        g = self._grown_data
        return (g is not None and g[0] <= bounds[0] and bounds[1] <= g[1]
                and g[2] <= bounds[2] and bounds[3] <= g[3])

    @staticmethod
    def _grow(bounds: tuple[float, float, float, float]) -> tuple[float, float, float, float]:
        xmin, xmax, ymin, ymax = bounds
        m = 0.1 * max(xmax - xmin, ymax - ymin, 1e-12)
        return (xmin - m, xmax + m, ymin - m, ymax + m)

    def _set_grown(self, data: tuple[float, float, float, float] | None) -> None:
        """Widen the outline's and start marks' bounding rectangles to the data rectangle
        ``data`` plus :data:`_PARTIAL_PAD_PX` (None: back to their own)."""
        if data == self._grown_data:
            return
        self._grown_data = data
        rect = None
        if data is not None:
            px, py = self.view_box.viewPixelSize()
            pad_x, pad_y = _PARTIAL_PAD_PX * px, _PARTIAL_PAD_PX * py
            rect = QRectF(data[0] - pad_x, data[2] - pad_y, data[1] - data[0] + 2 * pad_x,
                          data[3] - data[2] + 2 * pad_y)
        for item in (self.curve, self.start_mark):
            item.set_grown(rect)

    def _with_dashes(self, rect: QRectF) -> QRectF:
        """``rect`` (data coordinates) grown to hold every dashed curve shown in the view
        that crosses it (the other shape's outline when small, the neighbour keys, the
        teaching overlay's base circle …) whole: Qt restarts a dash pattern where a
        repaint's clip cuts the line, so a curve cut by the rectangle would have its
        dashes shifted there."""
        dashed = []
        for item in self.view_box.addedItems:
            if isinstance(item, pg.PlotCurveItem) and item.isVisible():
                pen = item.opts["pen"]
                if pen is not None and pen.style() not in (Qt.PenStyle.SolidLine,
                                                           Qt.PenStyle.NoPen):
                    dashed.append(item.mapRectToItem(self.curve, item.boundingRect()))
        grown = True
        while grown:  # holding one may reach another
            grown = False
            for box in dashed:
                if box.intersects(rect) and not rect.contains(box):
                    rect = rect.united(box)
                    grown = True
        return rect

    def _moved(self, old: np.ndarray, z: np.ndarray) -> list[int] | None:
        """The contours that moved from ``old`` to ``z`` (same layout), or None when none
        did or a large share of the vertices did (then everything is redone)."""
        if old.shape != z.shape:
            return None
        moved = old != z
        count = int(np.count_nonzero(moved))
        if count == 0 or count > _PARTIAL_SHARE * z.size:
            return None
        return np.flatnonzero(np.add.reduceat(moved, np.asarray(self.offsets[:-1]))).tolist()

    def _moved_rect(self, old: np.ndarray, z: np.ndarray, moved: list[int]) -> QRectF | None:
        """The data rectangle around the contours ``moved`` from ``old`` to ``z`` (both
        positions, padded by :data:`_PARTIAL_PAD_PX`, and holding whole any dashed curve
        that crosses it), or None before the view has a size (then everything is
        repainted)."""
        if not self.view_box.width() or not self.view_box.height():
            return None
        o = self.offsets
        lo = hi = None
        for j in moved:
            for c in (old[o[j]:o[j + 1]], z[o[j]:o[j + 1]]):
                box = np.array([c.real.min(), c.imag.min(), c.real.max(), c.imag.max()])
                lo = box[:2] if lo is None else np.minimum(lo, box[:2])
                hi = box[2:] if hi is None else np.maximum(hi, box[2:])
        try:
            px, py = self.view_box.viewPixelSize()
        except Exception:  # no view yet
            return None
        if not (np.isfinite(px) and np.isfinite(py)) or px <= 0 or py <= 0:
            return None
        pad_x, pad_y = _PARTIAL_PAD_PX * px, _PARTIAL_PAD_PX * py
        # set by the loop: ``moved`` is never empty (_moved gives None when no contour moved)
        lo, hi = cast(np.ndarray, lo), cast(np.ndarray, hi)
        rect = QRectF(float(lo[0] - pad_x), float(lo[1] - pad_y),
                      float(hi[0] - lo[0] + 2 * pad_x), float(hi[1] - lo[1] + 2 * pad_y))
        return self._with_dashes(rect)

    def set_selection(self, indices: np.ndarray) -> None:
        indices = np.asarray(indices, dtype=np.int64)
        if indices.shape == self._selection.shape and np.array_equal(indices, self._selection):
            return  # drawn with the shape already
        self._selection = indices
        self._draw_selection(self._pixels())

    # -- what the view shows --------------------------------------------------------
    def _screen(self) -> tuple[QTransform, ScreenRect, float] | None:
        """(data → ViewBox pixels, the view's pixel rectangle, thinning cell), or None
        before the view has a size."""
        vb = self.view_box
        w, h = float(vb.width()), float(vb.height())
        if not (w >= 2 and h >= 2):
            return None
        tr = vb.childTransform()
        if not tr.isInvertible():
            return None
        scene = vb.scene()
        views = scene.views() if scene is not None else []
        dpr = max(float(views[0].devicePixelRatioF()), 1.0) if views else 1.0
        return tr, (0.0, 0.0, w, h), CELL_PX / dpr

    def _pixels(self):
        """(px, py, rect, cell) of the vertices on screen, or None (no view yet)."""
        screen = self._screen()
        if screen is None or self.z.size == 0:
            return None
        tr, rect, cell = screen
        px, py = to_pixels(self.z, tr)
        return px, py, rect, cell

    def _on_view_changed(self, *_args) -> None:
        self._set_grown(None)  # its padding was in pixels of the view before
        if self.z.size > LARGE_N or self.active:
            self._draw_screen()

    def _draw_screen(self) -> None:
        """The outline, handles and selection as the view shows them."""
        z = self.z
        n = z.size
        if n == 0:
            return
        pixels = self._pixels() if (n > LARGE_N or self.active) else None
        if self.several:
            # each contour closed on itself, none joined to the next; the selected one
            # drawn again, thicker, for the active shape
            drawn = (z, self.offsets)
            if self._drawn is None or self._drawn[1] != drawn[1] or not _same(self._drawn[0], z):
                closed, connect = closed_contours(z, self.offsets)
                self.curve.partial = self._partial  # the outline's rectangle is as it was
                self.curve.polygons, self.curve.boxes = self._outlines, self._boxes
                try:
                    self.curve.setData(closed.real, closed.imag, connect=connect)
                finally:
                    self.curve.partial = None
                self._drawn = drawn
            else:  # the outline's data is the one given; its cached pixmap is redrawn
                self.curve.update()
            lo, hi = self.contour_range()
            sel = np.append(z[lo:hi], z[lo])
            cx, cy = self.contour_curve.getData()
            if cx is None or cx.size != sel.size or not (
                    np.array_equal(cx, sel.real) and np.array_equal(cy, sel.imag)):
                self.contour_curve.setData(sel.real, sel.imag)  # else: not repainted
            self.contour_curve.setVisible(self.active and self._visible)
            self._draw_handles(pixels)
            self._draw_selection(pixels)
            return
        self.contour_curve.setVisible(False)
        self._drawn = None
        self.curve.polygons = self.curve.boxes = None
        closed = np.empty(n + 1, dtype=complex)
        closed[:n] = z
        closed[n] = z[0]
        if pixels is not None and n > LARGE_N:
            px, py, rect, cell = pixels
            keep = visible_polyline(np.append(px, px[:1]), np.append(py, py[:1]), rect, cell)
            if keep.size < closed.size:
                closed = closed[keep]
        self.curve.setData(closed.real, closed.imag, connect="all")
        self._draw_handles(pixels)
        self._draw_selection(pixels)

    def _draw_handles(self, pixels=False) -> None:
        if not (self.active and self._visible) or self.z.size == 0:
            self.handles.set_shown(False)
            return
        if pixels is False:
            pixels = self._pixels()
        lo, hi = self.contour_range()  # handles on the selected contour only
        z = self.z[lo:hi] if (lo, hi) != (0, self.z.size) else self.z
        if pixels is None:
            idx = None if z.size > MAX_HANDLES else np.arange(z.size)
        else:
            px, py, rect, _cell = pixels
            if z.size != self.z.size:
                px, py = px[lo:hi], py[lo:hi]
            idx = handle_layout(px, py, rect, MIN_HANDLE_SPACING_PX, MAX_HANDLES, HANDLE_SIZE)
        if idx is None:  # they would overlap: none drawn (the data is left as it was)
            self.handles.set_shown(False)
            return
        pts = z if idx.size == z.size else z[idx]
        self.handles.set_points(pts.real, pts.imag)
        self.handles.set_shown(True)

    def _draw_selection(self, pixels) -> None:
        sel = self._selection
        z = self.z
        sel = sel[sel < z.size] if z.size else sel[:0]
        if sel.size > LARGE_N and pixels is not None:
            # thousands of markers on top of each other: one per pixel shows the same
            px, py, rect, _cell = pixels
            sel = sel[thin_markers(px[sel], py[sel], rect, SELECTED_CELL_PX, SELECTED_SIZE)]
        pts = z[sel]
        if pts.size or len(self.selected.data):
            self.selected.set_points(pts.real, pts.imag)
