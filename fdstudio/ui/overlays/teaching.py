"""Teaching overlay over the curve editor: what the selected frequency does (paper §2).

For the selected k of the active shape it draws

- the base circle ``c(0) + c(1)·e^{is}``,
- the curve made of c(0), c(1) and c(k) alone,
- filled diamonds at the |k − 1| points where c(k) pushes the circle out (the maxima of
  |z − c(0)| of that three-term curve) and hollow squares where it pulls it in (the minima),
  from :func:`fdstudio.core.teaching.radius_extrema` (docs/math.md §2),
- a legend naming each of them (bottom left, apart from the shapes' legend),

thinned on screen: no two drawn push/pull markers have centres closer than
:data:`MARKER_SPACING_PX` (the diamond's size, so neighbours at most touch). At large |c(k)|
or large |k| the |k − 1| maxima and minima crowd together (all minima close on c(0) when
|c(k)| ≈ |c(1)|); then the pushed-out points are kept first, in order round the curve, each
only if it is that far from every marker kept before it, and the pulled-in points fill the
gaps the same way (:func:`thin_markers`). Zooming in brings the others back.

and, when the spectrum pane previews a filter through the document's view state
(``filter_preview_nu`` or ``filter_preview_keep``), the filtered shape as a dashed curve in
the palette's text colour (black on light, white on dark: in the shape's own hue it was lost
on the outline it lies on).
``set_visible(False)`` (the main window's View menu) hides the teaching items; the filter
preview follows the view state only (it shows while the spectrum pane's Filters tab is open).

On a compound key it teaches one contour's spectrum (``set_contour(j)``; the spectrum
pane's ``contour_changed`` says which one is shown there), by default contour 1, the
first outer contour.

During a drag this redraws on every step; what did not change (the base circle while c(0)
and c(1) stay put, the filter preview while none is shown) is left alone, so it is not
repainted.
"""

from __future__ import annotations

import numpy as np
import pyqtgraph as pg
from PySide6.QtCore import Qt

from fdstudio import core
from fdstudio.core import teaching
from fdstudio.model import Document
from fdstudio.ui.items.scatter import Spots, nearly_equal
from fdstudio.ui.theme import (
    ACCENT,
    background_color,
    foreground_color,
    is_dark,
)

__all__ = ["TeachingOverlay", "MARKER_SPACING_PX", "thin_markers"]

#: Samples of the drawn three-term curve: enough for |k| bumps, capped for huge k.
_MIN_SAMPLES, _PER_K, _MAX_SAMPLES = 256, 24, 16384
#: The pushed-out diamond's size and the pulled-in square's (pixels).
_PUSHED_PX, _PULLED_PX = 13, 9
#: Drawn push/pull markers are at least this far apart on screen (pixels, centre to centre).
MARKER_SPACING_PX = float(_PUSHED_PX)


def thin_markers(pushed: np.ndarray, pulled: np.ndarray, pixel: tuple[float, float],
                 spacing: float = MARKER_SPACING_PX) -> tuple[np.ndarray, np.ndarray]:
    """Which markers to draw: (mask of ``pushed``, mask of ``pulled``).

    ``pixel`` is the size of a screen pixel in data units (x, y). Greedy, pushed first and
    then pulled, each in its order: a marker is kept when its centre is at least
    ``spacing`` pixels from every marker kept so far, so no two kept markers are closer.
    Only the first marker in each screen square of side ``spacing/√2`` is tried (any two
    in one square are closer than ``spacing``).
    Without a usable pixel size (a view not laid out yet) every marker is kept.
    """
    pts = np.concatenate([np.asarray(pushed, dtype=complex).ravel(),
                          np.asarray(pulled, dtype=complex).ravel()])
    n_push = np.asarray(pushed).size
    keep = np.ones(pts.size, dtype=bool)
    px, py = (float(abs(v)) for v in pixel)
    if pts.size < 2 or not (np.isfinite(px) and np.isfinite(py) and px > 0 and py > 0):
        return keep[:n_push], keep[n_push:]
    sx, sy = pts.real / px, pts.imag / py  # screen pixels
    # two markers in one square of side spacing/√2 are closer than spacing, so only the
    # first of each square is tried (a large |k| has thousands of extrema, most of them on
    # top of each other: the greedy pass then stays a few hundred steps)
    side = spacing / np.sqrt(2.0)
    squares = np.floor(sx / side) + 1j * np.floor(sy / side)  # whole numbers: exact keys
    _, first = np.unique(squares, return_index=True)
    keep[:] = False
    cell: dict[tuple[int, int], list[int]] = {}
    d2 = spacing * spacing
    for i in np.sort(first):
        gx, gy = int(np.floor(sx[i] / spacing)), int(np.floor(sy[i] / spacing))
        near = False
        for cx in (gx - 1, gx, gx + 1):
            for cy in (gy - 1, gy, gy + 1):
                for j in cell.get((cx, cy), ()):
                    if (sx[i] - sx[j]) ** 2 + (sy[i] - sy[j]) ** 2 < d2:
                        near = True
                        break
                if near:
                    break
            if near:
                break
        if not near:
            keep[i] = True
            cell.setdefault((gx, gy), []).append(i)
    return keep[:n_push], keep[n_push:]


class _InertScatter(Spots):
    """A scatter that never takes a click (pyqtgraph's scene ignores acceptedMouseButtons),
    so the curve editor's vertices under a marker stay clickable."""

    def mouseClickEvent(self, ev) -> None:
        ev.ignore()


class _Sample(pg.ItemSample):
    """A legend sample that is only a picture: a click does not hide the item (the View
    menu does), and it is drawn from a stand-in, so a scatter thinned to nothing still
    shows its symbol (pyqtgraph draws an eye for a hidden item)."""

    def mouseClickEvent(self, event) -> None:
        event.ignore()


def _stand_in(item):
    """An item never added to the plot, drawn like ``item``, for the legend."""
    if isinstance(item, pg.ScatterPlotItem):
        o = item.opts
        return pg.ScatterPlotItem(size=o["size"], symbol=o["symbol"], pen=o["pen"],
                                  brush=o["brush"])
    return pg.PlotCurveItem(pen=item.opts["pen"])


class TeachingOverlay:
    """Items added to the curve editor's ``plot_item``; redrawn from the Document."""

    def __init__(self, document: Document, plot_item: pg.PlotItem) -> None:
        self.document = document
        self.plot_item = plot_item
        self._visible = True
        accent = pg.mkColor(ACCENT)
        faint = pg.mkColor(ACCENT)
        faint.setAlpha(200 if is_dark() else 120)  # a dashed accent reads less on dark
        # 1 px: Qt strokes 1-px cosmetic lines on a fast path (a 1.5-px dashed circle
        # costs ~0.5 ms in every repaint of the curve editor, 1 px some 15 µs)
        self.circle = pg.PlotCurveItem(pen=pg.mkPen(faint, width=1, style=Qt.PenStyle.DashLine))
        self.curve = pg.PlotCurveItem(pen=pg.mkPen(accent, width=2))
        # pushed out and pulled in drawn differently, and neither as a circle: the vertex
        # handles and the base circle are circles already
        self.markers = _InertScatter(size=_PUSHED_PX, symbol="d", pen=pg.mkPen("w", width=1.2),
                                     brush=pg.mkBrush(accent))
        self.pulled = _InertScatter(size=_PULLED_PX, symbol="s", pen=pg.mkPen(accent, width=1.8),
                                    brush=pg.mkBrush(0, 0, 0, 0))
        self.centre = _InertScatter(size=9, symbol="+", pen=pg.mkPen(accent, width=2))
        self.preview = pg.PlotCurveItem(pen=self.preview_pen())
        self._teaching_items = (self.circle, self.curve, self.centre, self.markers,
                                self.pulled)
        for z, item in enumerate((self.preview, self.circle, self.curve, self.centre,
                                  self.pulled, self.markers)):
            item.setZValue(50 + z)
            item.setAcceptedMouseButtons(Qt.MouseButton.NoButton)
            item.setAcceptHoverEvents(False)
            plot_item.addItem(item, ignoreBounds=True)
        self.contour = 0
        self._points = np.zeros(0, dtype=complex)
        self._pulled = np.zeros(0, dtype=complex)
        self._drawn = (np.zeros(0, dtype=complex), np.zeros(0, dtype=complex))
        self._circle_for: tuple[complex, complex] | None = None
        # on a translucent ground: it may lie over the shape
        ground = background_color()
        ground.setAlpha(170)
        # two columns (the curves, then the points beside them): half as tall, so on a
        # 1024 × 700 screen it no longer hides the lower part of the curve it explains
        self.legend = pg.LegendItem(offset=(10, -10), labelTextSize="8pt", colCount=2,
                                    brush=pg.mkBrush(ground), sampleType=_Sample)
        self._samples = {id(item): _stand_in(item) for item in
                         (self.circle, self.curve, self.markers, self.pulled)}
        self.legend.setParentItem(plot_item.getViewBox())
        self.legend.setLabelTextColor(foreground_color())
        self._legend_k: int | None = None

        # zooming or resizing the view changes which markers crowd together
        view = plot_item.getViewBox()
        view.sigRangeChanged.connect(self._draw_markers)
        view.sigResized.connect(self._draw_markers)

        document.shape_changed.connect(self._on_shape_changed)
        document.active_changed.connect(self._redraw)
        document.selected_k_changed.connect(self._redraw)
        document.document_reset.connect(self._redraw)
        document.filter_preview_changed.connect(self._redraw)
        self._redraw()

    # -- public ---------------------------------------------------------------------
    def set_visible(self, visible: bool) -> None:
        """Show or hide the teaching items (the main window's View menu)."""
        self._visible = bool(visible)
        self._redraw()

    def is_visible(self) -> bool:
        return self._visible

    def set_contour(self, j: int) -> None:
        """Teach contour j of the key (the spectrum pane's choice; 0 of a single outline)."""
        if int(j) != self.contour:
            self.contour = int(j)
            self._circle_for = None
            self._redraw()

    def descriptors(self) -> np.ndarray:
        """The spectrum taught: the active shape's, or its chosen contour's."""
        doc = self.document
        key = doc.key(doc.key_index())
        j = min(self.contour, len(key.holes) - 1)
        lo, hi = key.offsets[j], key.offsets[j + 1]
        if hi - lo == key.points.size:  # all of the shape: its c(k), cached by the document
            return doc.descriptors()
        return core.descriptors(key.points[lo:hi])

    def marker_positions(self) -> np.ndarray:
        """The pushed-out points taught (complex; the maxima of |z − c(0)|), empty when
        hidden or k ∈ {0, 1}: all of them, drawn or thinned out (:meth:`drawn_markers`)."""
        return self._points.copy() if self.is_visible() else np.zeros(0, dtype=complex)

    def marker_count(self) -> int:
        return int(self.marker_positions().size)

    def pulled_positions(self) -> np.ndarray:
        """The pulled-in points taught (complex; the minima of |z − c(0)|), all of them."""
        return self._pulled.copy() if self.is_visible() else np.zeros(0, dtype=complex)

    def drawn_markers(self) -> tuple[np.ndarray, np.ndarray]:
        """(pushed, pulled) markers drawn now, after thinning (complex; empty when hidden)."""
        if not self.is_visible():
            return np.zeros(0, dtype=complex), np.zeros(0, dtype=complex)
        return self._drawn[0].copy(), self._drawn[1].copy()

    def legend_entries(self) -> list[str]:
        """The legend's texts, in order (empty while hidden)."""
        return [label.text for _sample, label in self.legend.items]

    def explanation(self) -> str:
        """Which points c(k) pushes out and which it pulls in (the status-bar sentence)."""
        c = self.descriptors()
        k = self._k()
        return teaching.extrema_sentence(c.size, complex(c[1]), complex(c[k]), k)

    # -- drawing -----------------------------------------------------------------------
    def _k(self) -> int:
        lo, hi = teaching.frequency_bounds(self.descriptors().size)
        return int(min(max(self.document.selected_k, lo), hi))

    def _on_shape_changed(self, which: str) -> None:
        if which == self.document.active:
            self._redraw()

    def _redraw(self, *args) -> None:
        self._draw_preview()
        show = self.is_visible()
        for item in self._teaching_items:
            if isinstance(item, Spots):
                item.set_shown(show)
            else:
                item.setVisible(show)
        if not show:
            self._set_legend(None)
            return
        c = self.descriptors()
        k = self._k()
        self._set_legend(k)
        c0, c1, ck = complex(c[0]), complex(c[1]), complex(c[k])
        last = self._circle_for
        if last is None or not nearly_equal(np.array(last), np.array([c0, c1])):
            self._circle_for = (c0, c1)
            circ = teaching.base_circle(c0, c1, 256)
            circ = np.append(circ, circ[:1])
            self.circle.setData(circ.real, circ.imag)
            self.centre.set_points([c0.real], [c0.imag])
        if k in (0, 1):
            if self.curve.xData is None or self.curve.xData.size:
                self.curve.setData([], [])
            self._points = np.zeros(0, dtype=complex)
            self._pulled = np.zeros(0, dtype=complex)
            self._draw_markers()
            return
        m = int(np.clip(_PER_K * abs(k - 1), _MIN_SAMPLES, _MAX_SAMPLES))
        z3 = teaching.three_term_curve(c0, c1, ck, k, samples=m)
        z3 = np.append(z3, z3[:1])
        self.curve.setData(z3.real, z3.imag)
        ext = teaching.radius_extrema(c0, c1, ck, k)
        self._points = np.asarray(ext.pushed, dtype=complex)
        self._pulled = np.asarray(ext.pulled, dtype=complex)
        self._draw_markers()

    def _draw_markers(self, *args) -> None:
        """Draw the push/pull points, thinned so none crowds another on screen."""
        try:
            pixel = self.plot_item.getViewBox().viewPixelSize()
        except (ZeroDivisionError, ValueError, TypeError):
            pixel = (0.0, 0.0)  # not laid out yet: draw them all
        up, down = thin_markers(self._points, self._pulled, pixel)
        pushed, pulled = self._points[up], self._pulled[down]
        old = self._drawn
        if (old[0].size == pushed.size and old[1].size == pulled.size
                and np.array_equal(old[0], pushed) and np.array_equal(old[1], pulled)):
            return  # a zoom that keeps the same markers: nothing to repaint
        self._drawn = (pushed, pulled)
        self.markers.set_points(pushed.real, pushed.imag)
        self.pulled.set_points(pulled.real, pulled.imag)

    def _set_legend(self, k: int | None) -> None:
        """One entry per drawn item; rebuilt only when k changes (not on every drag step)."""
        if k == self._legend_k:
            return
        self._legend_k = k
        self.legend.clear()
        self.legend.setVisible(k is not None)
        if k is None:
            return
        name = f"c({teaching.format_k(k)})"
        sample = self._samples
        self.legend.addItem(sample[id(self.circle)], "base circle c(0) + c(1)·e^(is)")
        if k not in (0, 1):  # row by row: circle | pushed out, curve | pulled in
            self.legend.addItem(sample[id(self.markers)], f"pushed out by {name}")
            self.legend.addItem(sample[id(self.curve)], f"curve of c(0), c(1), {name} alone")
            self.legend.addItem(sample[id(self.pulled)], f"pulled in by {name}")

    @staticmethod
    def preview_pen():
        """The filter preview's pen: dashed, in the palette's text colour, apart from both
        shape hues and the accent on a light or a dark background."""
        return pg.mkPen(foreground_color(), width=2, style=Qt.PenStyle.DashLine)

    def _draw_preview(self) -> None:
        preview = self.document.filter_preview
        if preview is None:
            if self.preview.isVisible() or self.preview.xData is None or self.preview.xData.size:
                self.preview.setData([], [])
                self.preview.hide()
            return
        c = self.descriptors()
        kind, value = preview
        kept = core.lowpass(c, value) if kind == "nu" else core.keep_largest(c, value)
        z = core.synthesize(kept)
        z = np.append(z, z[:1])
        self.preview.setPen(self.preview_pen())
        self.preview.setData(z.real, z.imag)
        self.preview.show()
