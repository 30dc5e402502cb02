"""A small editable curve: the user-drawn progress law s(t) (docs/math.md §4, law "curve").

Drag a point to move it, double-click to add one, right-click a point to remove it;
Esc during a drag puts it back. The curve through the points is the monotone cubic the
law uses (``core.progress(…, "curve", points=…)``), so what is drawn is what plays.
One edit emits ``points_edited`` once (at release), which the controls turn into one
undoable command.
"""

from __future__ import annotations

import numpy as np
from PySide6.QtCore import QPointF, QRectF, Qt, Signal
from PySide6.QtGui import QColor, QMouseEvent, QPainter, QPainterPath, QPalette, QPen
from PySide6.QtWidgets import QSizePolicy, QWidget

from fdstudio import core

from ..theme import readable

__all__ = ["LawCurveEditor", "DEFAULT_POINTS"]

#: Where a new user-drawn law starts: a gentle ease in and out.
DEFAULT_POINTS: tuple[tuple[float, float], ...] = ((0.3, 0.15), (0.7, 0.85))

_PAD = 7.0
_HIT = 7.0
_EPS = 0.01
#: The editor's width (pixels): narrow, so the casting controls of several keys fit a
#: 1024 px window with a desktop's 10 pt font.
CURVE_WIDTH = 104


class LawCurveEditor(QWidget):
    """Edits interior points (t, s) in (0, 1) × [0, 1]; (0, 0) and (1, 1) are fixed."""

    points_edited = Signal(object)

    def __init__(self, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self._points: list[list[float]] = [list(p) for p in DEFAULT_POINTS]
        self._drag: int | None = None
        self._drag_start: list[list[float]] | None = None
        self.setMinimumSize(96, 64)
        self.setSizePolicy(QSizePolicy.Policy.Fixed, QSizePolicy.Policy.Preferred)
        self.setFixedWidth(CURVE_WIDTH)
        self.setMouseTracking(True)
        self.setFocusPolicy(Qt.FocusPolicy.ClickFocus)
        self.setToolTip(
            "User-drawn progress law s(t): drag a point, double-click to add one, "
            "right-click a point to remove it (s never goes back)."
        )

    # -- model side ---------------------------------------------------------------
    def set_points(self, points) -> None:
        """Show ``points`` (from the settings); emits nothing."""
        if points:
            pts = sorted([float(t), float(s)] for t, s in points)
            self._points = [p for p in pts if 0.0 < p[0] < 1.0] or [list(DEFAULT_POINTS[0])]
        self._drag = None
        self.update()

    def points(self) -> tuple[tuple[float, float], ...]:
        return tuple((round(t, 4), round(s, 4)) for t, s in self._points)

    # -- geometry -----------------------------------------------------------------
    def _box(self) -> QRectF:
        return QRectF(self.rect()).adjusted(_PAD, _PAD, -_PAD, -_PAD)

    def _to_px(self, t: float, s: float) -> QPointF:
        b = self._box()
        return QPointF(b.left() + t * b.width(), b.bottom() - s * b.height())

    def _to_ts(self, pos: QPointF) -> tuple[float, float]:
        b = self._box()
        t = (pos.x() - b.left()) / max(b.width(), 1.0)
        s = (b.bottom() - pos.y()) / max(b.height(), 1.0)
        return t, s

    def _hit(self, pos: QPointF) -> int | None:
        best, best_d = None, _HIT
        for i, (t, s) in enumerate(self._points):
            p = self._to_px(t, s)
            d = float(np.hypot(p.x() - pos.x(), p.y() - pos.y()))
            if d <= best_d:
                best, best_d = i, d
        return best

    def _clamp(self, i: int, t: float, s: float) -> list[float]:
        lo_t = self._points[i - 1][0] if i > 0 else 0.0
        hi_t = self._points[i + 1][0] if i + 1 < len(self._points) else 1.0
        lo_s = self._points[i - 1][1] if i > 0 else 0.0
        hi_s = self._points[i + 1][1] if i + 1 < len(self._points) else 1.0
        t = min(max(t, lo_t + _EPS), hi_t - _EPS)
        s = min(max(s, lo_s), hi_s)
        return [t, s]

    # -- painting -----------------------------------------------------------------
    def curve_color(self) -> QColor:
        """The curve's colour: the palette's highlight, lightened or darkened until it
        stands 3 : 1 against the background (a dark desktop's highlight is a dark blue)."""
        pal = self.palette()
        return readable(pal.color(QPalette.ColorRole.Highlight),
                        pal.color(QPalette.ColorRole.Base))

    def paintEvent(self, event) -> None:
        p = QPainter(self)
        p.setRenderHint(QPainter.RenderHint.Antialiasing)
        pal = self.palette()
        box = self._box()
        p.fillRect(self.rect(), pal.color(QPalette.ColorRole.Base))
        text = pal.color(QPalette.ColorRole.Text)
        grid = QColor(text)
        grid.setAlpha(60)
        p.setPen(QPen(grid, 1))
        p.drawRect(box)
        p.setPen(QPen(grid, 1, Qt.PenStyle.DashLine))
        p.drawLine(self._to_px(0, 0), self._to_px(1, 1))  # the uniform law
        try:
            s = core.progress(64, "curve", points=self._points)
        except ValueError:
            s = np.linspace(0, 1, 65)
        path = QPainterPath(self._to_px(0, 0))
        for j, sv in enumerate(s):
            path.lineTo(self._to_px(j / 64, float(sv)))
        accent = self.curve_color()
        p.setPen(QPen(accent, 2))
        p.drawPath(path)
        p.setPen(QPen(text, 1))
        p.setBrush(accent)
        for i, (t, sv) in enumerate(self._points):
            r = 4.5 if i == self._drag else 3.5
            p.drawEllipse(self._to_px(t, sv), r, r)
        p.end()

    # -- gestures -----------------------------------------------------------------
    def mousePressEvent(self, event: QMouseEvent) -> None:
        i = self._hit(event.position())
        if event.button() == Qt.MouseButton.LeftButton and i is not None:
            self._drag = i
            self._drag_start = [list(p) for p in self._points]
            event.accept()
            self.update()
            return
        if event.button() == Qt.MouseButton.RightButton and i is not None:
            if len(self._points) > 1:
                del self._points[i]
                self.update()
                self.points_edited.emit(self.points())
            event.accept()
            return
        event.ignore()

    def mouseMoveEvent(self, event: QMouseEvent) -> None:
        if self._drag is None:
            hit = self._hit(event.position()) is not None
            self.setCursor(Qt.CursorShape.PointingHandCursor if hit else Qt.CursorShape.ArrowCursor)
            return
        t, s = self._to_ts(event.position())
        self._points[self._drag] = self._clamp(self._drag, t, s)
        self.update()

    def mouseReleaseEvent(self, event: QMouseEvent) -> None:
        if self._drag is None or event.button() != Qt.MouseButton.LeftButton:
            return
        changed = self._drag_start != self._points
        self._drag = None
        self._drag_start = None
        self.update()
        if changed:
            self.points_edited.emit(self.points())

    def mouseDoubleClickEvent(self, event: QMouseEvent) -> None:
        if event.button() != Qt.MouseButton.LeftButton or self._hit(event.position()) is not None:
            return
        t, s = self._to_ts(event.position())
        if not _EPS < t < 1 - _EPS:
            return
        i = int(np.searchsorted([p[0] for p in self._points], t))
        if any(abs(p[0] - t) < _EPS for p in self._points):
            return
        self._points.insert(i, [t, s])
        self._points[i] = self._clamp(i, t, s)
        self.update()
        self.points_edited.emit(self.points())

    def keyPressEvent(self, event) -> None:
        if event.key() == Qt.Key.Key_Escape and self._drag is not None:
            self._points = self._drag_start or self._points
            self._drag = None
            self._drag_start = None
            self.update()
            return
        super().keyPressEvent(event)
