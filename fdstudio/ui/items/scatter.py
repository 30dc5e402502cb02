"""Lean pyqtgraph scatters, shared by the curve editor's markers, the spectrum's spots and
the teaching overlay.

pyqtgraph's ScatterPlotItem recomputes its bounding rectangle in Python each time Qt
asks (several times a repaint), costs a fraction of a millisecond even when empty, and
paints a handful of spots through its symbol atlas machinery. During a drag those add
up, so :class:`LeanScatter` caches the rectangle until the data or the view changes, hides
itself while empty, and paints up to :data:`FEW_SPOTS` uniformly styled spots directly.

:class:`Spots` is a LeanScatter with one style for all its spots that is cheap to update
many times a second: positions are written in place (pyqtgraph's ``setData`` rebuilds
every spot's style), and a change below rounding noise is no change (:func:`nearly_equal`),
so the item is not repainted.
"""

from __future__ import annotations

import numpy as np
import pyqtgraph as pg
from pyqtgraph.graphicsItems.ScatterPlotItem import drawSymbol
from PySide6.QtCore import QPointF, QRectF
from PySide6.QtGui import QPainter, QTransform

__all__ = ["FEW_SPOTS", "LeanScatter", "Spots", "nearly_equal"]

#: Up to this many spots sharing the item's style are painted directly.
FEW_SPOTS = 8


class LeanScatter(pg.ScatterPlotItem):
    """ScatterPlotItem with a cached bounding rectangle, hidden while empty, and a direct
    paint for a few uniformly styled spots."""

    _view_generation = 0
    _rect_cache: tuple | None = None

    def _rect_key(self) -> tuple:
        return (self._view_generation, self.bounds[0], self.bounds[1],
                self._maxSpotPxWidth, self._maxSpotWidth)

    def boundingRect(self):
        cache = self._rect_cache
        if (cache is not None and self._exportOpts is False and self.bounds[0] is not None
                and self.bounds[1] is not None and cache[0] == self._rect_key()):
            return QRectF(cache[1])
        rect = super().boundingRect()
        self._rect_cache = (self._rect_key(), QRectF(rect)) if self._exportOpts is False else None
        return rect

    def viewTransformChanged(self):
        self._view_generation += 1
        self._rect_cache = None
        super().viewTransformChanged()

    def set_shown(self, shown: bool) -> None:
        """Whether the spots are wanted; they are visible when wanted and not empty."""
        self._wanted = bool(shown)
        self._sync_visible()

    def is_shown(self) -> bool:
        return getattr(self, "_wanted", True)

    def _sync_visible(self) -> None:
        data = getattr(self, "data", None)
        visible = self.is_shown() and data is not None and len(data) > 0
        if visible != self.isVisible():
            self.setVisible(visible)

    def setData(self, *args, **kwargs):
        super().setData(*args, **kwargs)
        self._sync_visible()

    def _moved_in_place(self) -> None:
        """What ``addPoints`` does after filling in positions (styles unchanged)."""
        self.prepareGeometryChange()
        self.informViewBoundsChanged()
        self.bounds = [None, None]
        self.invalidate()
        self.sigPlotChanged.emit(self)

    def _uniform(self) -> bool:
        data = self.data
        return (bool((data["size"] < 0).all())
                and all(v is None for f in ("symbol", "pen", "brush") for v in data[f]))

    def paint(self, p, option, widget) -> None:
        data = self.data
        opts = self.opts
        if (len(data) > FEW_SPOTS or opts["pxMode"] is not True
                or self._exportOpts is not False or not self._uniform()):
            super().paint(p, option, widget)
            return
        tr = p.transform()
        p.setRenderHint(QPainter.RenderHint.Antialiasing, bool(opts["antialias"]))
        for x, y in zip(data["x"].tolist(), data["y"].tolist(), strict=True):
            q = tr.map(QPointF(x, y))
            p.setTransform(QTransform.fromTranslate(q.x(), q.y()))
            drawSymbol(p, opts["symbol"], opts["size"], opts["pen"], opts["brush"])
        p.setTransform(tr)


#: Relative change below which new values are the old ones (FFT rounding is ~1e-16).
RTOL = 1e-12


def nearly_equal(old: np.ndarray, new: np.ndarray, rtol: float = RTOL) -> bool:
    """Whether ``new`` is ``old`` up to rounding noise (same shape, every difference at
    most ``rtol`` times the largest magnitude in ``new``)."""
    old = np.asarray(old)
    new = np.asarray(new)
    if old.shape != new.shape:
        return False
    if old.size == 0:
        return True
    if old.size <= 4 and old.dtype.kind == new.dtype.kind == "f":  # a spot or two: no numpy
        a, b = old.ravel().tolist(), new.ravel().tolist()
        scale = max(abs(v) for v in b)
        diff = max(abs(u - v) for u, v in zip(a, b, strict=True))
        if diff == diff and scale == scale and scale != float("inf"):  # finite
            return diff <= rtol * scale
    with np.errstate(invalid="ignore", over="ignore"):
        diff = float(np.abs(new - old).max())
        scale = float(np.abs(new).max())
    if not (np.isfinite(diff) and np.isfinite(scale)):
        return bool(np.array_equal(old, new, equal_nan=True))
    return diff <= rtol * scale


class Spots(LeanScatter):
    """A scatter whose spots all share the item's style, updated by :meth:`set_points`."""

    def set_points(self, x, y) -> bool:
        """Show spots at (x, y). Returns False when nothing visible changed (the same
        number of spots at the same places, up to rounding), so nothing is repainted."""
        x = np.asarray(x, dtype=float)
        y = np.asarray(y, dtype=float)
        data = self.data
        if len(data) != x.size:
            self.setData(x=x, y=y)
            return True
        if x.size == 0 or (nearly_equal(data["x"], x) and nearly_equal(data["y"], y)):
            return False
        data["x"] = x
        data["y"] = y
        self._moved_in_place()
        return True
