"""The keys next to the current pair, ghosted in the curve editor (issue 13 §2).

The curve editor draws the current pair (the key being edited and the other end of its
segment). In an animation of more keys, the key before the pair's start and the key
after its end are drawn too, faint and dotted, every contour, so the key being edited is
seen between its neighbours. One curve item for both (contours kept apart by its
``connect`` array), redrawn when the keys, the current pair or a key's shape change.
"""

from __future__ import annotations

import numpy as np
import pyqtgraph as pg
from PySide6.QtCore import Qt
from PySide6.QtGui import QColor, QPen
from PySide6.QtWidgets import QGraphicsItem

from ..items.contours import closed_contours
from ..theme import KEY_GHOST_ALPHA, foreground_color

__all__ = ["NeighbourKeys", "neighbour_keys"]

_Z = 3  # under both shapes of the pair


def neighbour_keys(document) -> tuple[int, ...]:
    """The keys ghosted beside the current pair: the one before its start and the one
    after its end (with a loop, wrapping round), none that is in the pair."""
    count = document.key_count()
    if count <= 2:
        return ()
    start, end = document.key_index("start"), document.key_index("end")
    out = []
    before, after = start - 1, end + 1
    if document.loop:
        before, after = before % count, after % count
    for i in (before, after):
        if 0 <= i < count and i not in (start, end) and i not in out:
            out.append(i)
    return tuple(out)


class NeighbourKeys:
    """The previous and next keys as one faint, dotted curve item on ``plot_item``."""

    def __init__(self, plot_item: pg.PlotItem, document) -> None:
        self.document = document
        self.shown = True
        self.keys: tuple[int, ...] = ()
        self._drawn: tuple | None = None  # (key, digest) of each key drawn
        self.curve = pg.PlotCurveItem(skipFiniteCheck=True, antialias=True)
        self.curve.setZValue(_Z)
        # drawn from a pixmap while its data and the view stay (scrubbing repaints the
        # whole view under the current frame: a dotted, antialiased stroke of every
        # contour of two 500-contour keys took ~90 ms a repaint)
        self.curve.setCacheMode(QGraphicsItem.CacheMode.DeviceCoordinateCache)
        plot_item.addItem(self.curve, ignoreBounds=True)
        self.restyle()
        for sig in (document.keys_changed, document.current_key_changed,
                    document.key_shape_changed, document.document_reset):
            sig.connect(self.refresh)
        self.refresh()

    def restyle(self) -> None:
        color = QColor(foreground_color())
        color.setAlpha(KEY_GHOST_ALPHA)
        pen = QPen(color)
        pen.setWidthF(1.2)
        pen.setCosmetic(True)
        pen.setStyle(Qt.PenStyle.DotLine)
        self.curve.setPen(pen)

    def set_shown(self, shown: bool) -> None:
        self.shown = bool(shown)
        self.refresh()

    def refresh(self, *_args) -> None:
        self.keys = neighbour_keys(self.document) if self.shown else ()
        # what is drawn: a drag of the current key leaves it as it was, and setting the
        # same data again would repaint the whole curve on every step of the drag
        drawn = tuple((i, self.document.key(i).digest) for i in self.keys)
        if drawn == self._drawn and self.curve.xData is not None:
            return
        self._drawn = drawn
        if not self.keys:
            self.curve.setData([], [], connect="all")
            self.curve.setVisible(False)
            return
        xs, links = [], []
        for i in self.keys:
            key = self.document.key(i)
            z, connect = closed_contours(key.points, key.offsets)
            xs.append(z)
            links.append(connect)
        z, connect = np.concatenate(xs), np.concatenate(links)
        self.curve.setData(z.real, z.imag, connect=connect)
        self.curve.setVisible(True)
