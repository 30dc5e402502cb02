"""The current frame over the curve editor, with an onion skin of its neighbours.

Draws ``document.sequence()[document.frame]`` (through the shared frame store, so a large
sequence computed off-thread never blocks a repaint) in the frame's colour — the start
hue at q = 0 turning into the end hue at q = Q — and the ``n`` frames before and after
it, fading with their distance. ``n`` is ``document.view["onion"]`` (the timeline's
onion control sets it). A frame change only updates the data of a few curve items.
"""

from __future__ import annotations

import numpy as np
import pyqtgraph as pg
from PySide6.QtCore import QObject

from fdstudio.ui.timeline.frames import frame_store
from fdstudio.ui.timeline.palette import frame_color

__all__ = ["OnionSkinOverlay", "DEFAULT_ONION"]

DEFAULT_ONION = 2
_Z = 15
#: Most vertices an onion-skin ghost is drawn with: faint context needs no more at any
#: editor size, and it keeps scrubbing a 4096-vertex sequence cheap. The current frame
#: is always drawn with every vertex.
GHOST_POINTS = 1024


def _closed(z: np.ndarray, most: int | None = None) -> np.ndarray:
    if most is not None and z.size > most:
        z = z[:: -(-z.size // most)]
    out = np.empty(z.size + 1, dtype=complex)
    out[:-1] = z
    out[-1] = z[0]
    return out


class OnionSkinOverlay(QObject):
    """The current frame and its onion skin, drawn into ``plot_item``.

    Parameters
    ----------
    document : the shared Document.
    plot_item : the curve editor's ``pyqtgraph.PlotItem``.
    """

    def __init__(self, document, plot_item: pg.PlotItem, parent: QObject | None = None) -> None:
        super().__init__(parent)
        self.document = document
        self.plot_item = plot_item
        self.store = frame_store(document)
        self._visible = True
        self.current = self._curve(_Z + 1)
        self.ghosts: list[pg.PlotCurveItem] = []
        self.store.frames_ready.connect(self.redraw)
        self.store.failed.connect(lambda _m: self.redraw())
        document.frame_changed.connect(self.redraw)
        document.view_changed.connect(self._on_view_changed)
        self._count = self.onion_count()
        self.redraw()

    def _curve(self, z: float) -> pg.PlotCurveItem:
        item = pg.PlotCurveItem(skipFiniteCheck=True)
        item.setZValue(z)
        self.plot_item.addItem(item, ignoreBounds=True)
        return item

    def onion_count(self) -> int:
        """Frames drawn before and after the current one."""
        return max(int(self.document.view.get("onion", DEFAULT_ONION)), 0)

    def set_visible(self, visible: bool) -> None:
        """Show or hide the current frame and its onion skin."""
        self._visible = bool(visible)
        self.redraw()

    def is_visible(self) -> bool:
        return self._visible

    def detach(self) -> None:
        """Take every item off the plot (the overlay draws nothing more)."""
        self._visible = False
        for item in [self.current, *self.ghosts]:
            self.plot_item.removeItem(item)
        self.ghosts = []

    def _on_view_changed(self) -> None:
        count = self.onion_count()
        if count != self._count:
            self._count = count
            self.redraw()

    def _hide_all(self) -> None:
        for item in [self.current, *self.ghosts]:
            if item.isVisible():
                item.setVisible(False)

    def redraw(self, *_args) -> None:
        frames = self.store.frames()
        if not self._visible or frames is None or frames.shape[0] == 0:
            self._hide_all()
            return
        last = frames.shape[0] - 1
        q = min(max(self.document.frame, 0), last)
        span = max(last, 1)
        n = self._count
        offsets = [d for d in range(-n, n + 1) if d != 0]
        while len(self.ghosts) < len(offsets):
            self.ghosts.append(self._curve(_Z))
        for item, d in zip(self.ghosts, offsets + [None] * (len(self.ghosts) - len(offsets)),
                           strict=True):
            j = None if d is None else q + d
            if j is None or not 0 <= j <= last:
                if item.isVisible():
                    item.setVisible(False)
                continue
            fade = 1.0 - abs(d) / (n + 1)
            z = _closed(frames[j], GHOST_POINTS)
            item.setData(z.real, z.imag, pen=pg.mkPen(frame_color(j / span, int(40 + 150 * fade)),
                                                      width=1))
            item.setVisible(True)
        z = _closed(frames[q])
        self.current.setData(z.real, z.imag, pen=pg.mkPen(frame_color(q / span), width=2.5))
        self.current.setVisible(True)
