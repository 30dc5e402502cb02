"""Draggable points following pyqtgraph's drag protocol (STYLE.md, TargetItem, CustomGraphItem).

One :class:`DragHandles` item holds every handle of a plot (stem tips, phase points, the
complex-plane point). A drag that starts on a handle is accepted and reported through
signals; a drag that starts elsewhere is ignored, so the ViewBox pans as usual.
Hit-testing is vectorised in pixel space: no per-point Python loop. The handles are
:class:`~fdstudio.ui.items.scatter.Spots` (cheap to move many times a second).
"""

from __future__ import annotations

import numpy as np
from PySide6.QtCore import QPointF, Qt, Signal

from .scatter import Spots

__all__ = ["DragHandles"]


class DragHandles(Spots):
    """A scatter of handles, each tagged with a key (the frequency k).

    Signals
    -------
    sigHandleDragStarted(key, pos) : a drag began on the handle ``key`` at ``pos``.
    sigHandleDragged(pos) : the cursor moved to ``pos`` (view coordinates) while dragging;
        also sent once at release, just before ``sigHandleDragFinished``.
    sigHandleDragFinished() : the button was released.
    sigHandleHovered(key) : the handle under the cursor changed (None: none).
    """

    sigHandleDragStarted = Signal(object, object)
    sigHandleDragged = Signal(object)
    sigHandleDragFinished = Signal()
    sigHandleHovered = Signal(object)

    def __init__(self, *, size: float = 9.0, hit_radius: float = 7.0, cursor=None,
                 **kwargs) -> None:
        kwargs.setdefault("pxMode", True)
        kwargs.setdefault("size", size)
        super().__init__(**kwargs)
        self._hx = np.zeros(0)
        self._hy = np.zeros(0)
        self._keys = np.zeros(0, dtype=int)
        self._hit_radius = float(hit_radius)
        self._cursor = cursor or Qt.CursorShape.SizeVerCursor
        self._drag_key = None
        self._hover_key = None
        self.setAcceptHoverEvents(True)

    # -- data ---------------------------------------------------------------------
    def set_handles(self, x: np.ndarray, y: np.ndarray, keys: np.ndarray, **kwargs) -> None:
        """Replace the handles: positions in view coordinates and their keys."""
        self._hx = np.asarray(x, dtype=float)
        self._hy = np.asarray(y, dtype=float)
        self._keys = np.asarray(keys)
        if kwargs:
            self.setData(x=self._hx, y=self._hy, **kwargs)
        else:
            self.set_points(self._hx, self._hy)

    def handle_keys(self) -> np.ndarray:
        return self._keys

    def handle_position(self, key) -> tuple[float, float] | None:
        """The (x, y) of the handle tagged ``key``, or None when it is not shown."""
        hit = np.nonzero(self._keys == key)[0]
        if hit.size == 0:
            return None
        i = int(hit[0])
        return float(self._hx[i]), float(self._hy[i])

    def is_dragging(self) -> bool:
        return self._drag_key is not None

    # -- hit testing --------------------------------------------------------------
    def key_at(self, pos: QPointF):
        """The key of the handle under ``pos`` (item coordinates), or None."""
        if self._hx.size == 0:
            return None
        vb = self.getViewBox()
        if vb is None:
            return None
        pw, ph = vb.viewPixelSize()
        if not (pw > 0 and ph > 0):
            return None
        dx = (self._hx - pos.x()) / pw
        dy = (self._hy - pos.y()) / ph
        d2 = dx * dx + dy * dy
        d2[~np.isfinite(d2)] = np.inf
        i = int(np.argmin(d2))
        return self._keys[i].item() if d2[i] <= self._hit_radius ** 2 else None

    # -- pyqtgraph's mouse protocol ----------------------------------------------
    def mouseDragEvent(self, ev) -> None:
        if ev.button() != Qt.MouseButton.LeftButton:
            ev.ignore()
            return
        if ev.isStart():
            key = self.key_at(ev.buttonDownPos())
            if key is None:
                ev.ignore()  # not on a handle: let the view pan
                return
            self._drag_key = key
            ev.accept()
            self.sigHandleDragStarted.emit(key, QPointF(ev.buttonDownPos()))
            self.sigHandleDragged.emit(QPointF(ev.pos()))
            return
        if self._drag_key is None:
            ev.ignore()
            return
        ev.accept()
        self.sigHandleDragged.emit(QPointF(ev.pos()))
        if ev.isFinish():
            self._drag_key = None
            self.sigHandleDragFinished.emit()

    def mouseClickEvent(self, ev) -> None:
        # Selection by click is handled by the pane over the whole plot (by x).
        ev.ignore()

    def hoverEvent(self, ev) -> None:
        key = None
        if not ev.isExit():
            key = self.key_at(ev.pos())
            if key is not None and not ev.acceptDrags(Qt.MouseButton.LeftButton):
                key = None
        if key is None:
            self.unsetCursor()
        else:
            self.setCursor(self._cursor)
        if key != self._hover_key:
            self._hover_key = key
            self.sigHandleHovered.emit(key)
