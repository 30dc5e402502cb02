"""Scrubbing and playing: a slider with frame numbers and crossing flags, and a player.

:func:`next_frame` is the whole playback rule (loop, ping-pong), kept pure so tests can
walk it; :class:`Player` drives it from a QTimer at the chosen fps; :class:`Scrubber`
is a slider that marks the frames crossing themselves with coloured ticks.
"""

from __future__ import annotations

from collections.abc import Iterable

import numpy as np
from PySide6.QtCore import QLineF, QObject, QPoint, QPointF, QRect, Qt, QTimer, Signal
from PySide6.QtGui import QBrush, QPainter, QPainterPath, QPen, QPolygonF
from PySide6.QtWidgets import QApplication, QSlider, QStyle, QStyleOptionSlider, QWidget

from ..theme import CROSSING_COLOR, KEY_COLOR, KEY_MARKER_PX

__all__ = ["next_frame", "Player", "Scrubber"]


def next_frame(q: int, last: int, direction: int, loop: bool, pingpong: bool
               ) -> tuple[int, int, bool]:
    """The frame after ``q`` in a sequence 0 … ``last``.

    Returns ``(q_next, direction, keep_playing)``. Without loop or ping-pong, play stops
    on the last frame; loop wraps to 0; ping-pong turns round at each end (and, without
    loop, stops when it is back at frame 0).
    """
    if last <= 0:
        return 0, 1, False
    if not pingpong:
        if q >= last:
            return (0, 1, True) if loop else (last, 1, False)
        nq = q + 1
        return nq, 1, loop or nq < last
    d = 1 if direction >= 0 else -1
    nq = q + d
    if nq > last:
        d, nq = -1, last - 1
    elif nq < 0:
        if not loop:
            return 0, 1, False
        d, nq = 1, 1
    if d < 0 and nq == 0 and not loop:
        return 0, 1, False
    if d > 0 and nq == last:
        d = -1  # turn round on the next tick
    elif d < 0 and nq == 0:
        d = 1
    return nq, d, True


class Player(QObject):
    """Plays the document's frames at ``fps`` (a QTimer; the document keeps the frame)."""

    playing_changed = Signal(bool)

    def __init__(self, document, parent: QObject | None = None) -> None:
        super().__init__(parent)
        self.document = document
        self.loop = True
        self.pingpong = False
        self.direction = 1
        self._fps = 12.0
        self._timer = QTimer(self)
        self._timer.setTimerType(Qt.TimerType.PreciseTimer)
        self._timer.timeout.connect(self.step)
        self._timer.setInterval(round(1000 / self._fps))

    @property
    def fps(self) -> float:
        return self._fps

    def set_fps(self, fps: float) -> None:
        self._fps = min(max(float(fps), 0.5), 120.0)
        self._timer.setInterval(max(1, round(1000 / self._fps)))

    def is_playing(self) -> bool:
        return self._timer.isActive()

    def play(self) -> None:
        if self.is_playing():
            return
        doc = self.document
        last = doc.total_frames()  # the whole animation, every key
        if not self.pingpong and doc.frame >= last:
            doc.set_frame(0)  # play from the start again, as players do
        self.direction = -1 if (self.pingpong and doc.frame >= last) else 1
        self._timer.start()
        self.playing_changed.emit(True)

    def pause(self) -> None:
        if self.is_playing():
            self._timer.stop()
            self.playing_changed.emit(False)

    def toggle(self) -> None:
        self.pause() if self.is_playing() else self.play()

    def step(self) -> None:
        """One tick: move to the next frame by the loop/ping-pong rule."""
        doc = self.document
        q, self.direction, keep = next_frame(doc.frame, doc.total_frames(), self.direction,
                                             self.loop, self.pingpong)
        doc.set_frame(q)
        if not keep:
            self.pause()


class Scrubber(QSlider):
    """A frame slider (0 … Q) with tick marks, red ticks on frames that cross themselves,
    and a marker per key along its bottom edge.

    A click on a key marker emits ``key_clicked(i)``; a drag of it shows the marker at
    the frame under the pointer and, at release on another frame, emits
    ``key_moved(i, frame)`` once (the pane turns it into one command). A right click
    emits ``menu_requested(frame, key, global_pos)`` (``key`` is -1 off the markers).
    With ``keys_movable`` False (a viewer's scrubber) a marker only takes clicks.
    """

    key_clicked = Signal(int)
    key_moved = Signal(int, int)
    menu_requested = Signal(int, int, QPoint)

    def __init__(self, parent: QWidget | None = None) -> None:
        super().__init__(Qt.Orientation.Horizontal, parent)
        self._keys: list[int] = []
        self.keys_movable = True
        self._loop_end: int | None = None
        self._drag: tuple[int, int] | None = None  # (key index, frame shown now)
        self._press_x = 0.0  # where a press on a key marker was; a move needs to leave it
        self._dragging = False  # the pointer has gone past the drag distance since
        self._flags: list[int] = []
        self._flag_key: tuple | None = None
        self._lines: list[QLineF] = []
        self._marker_key: tuple | None = None
        self._markers = QPainterPath()
        self.setTickPosition(QSlider.TickPosition.TicksBelow)
        self.setPageStep(1)
        self.setSingleStep(1)
        self.setMinimumHeight(30)
        self.setFocusPolicy(Qt.FocusPolicy.StrongFocus)
        self.setToolTip("Scrub the frames (←/→ step, Space play/pause); red ticks mark "
                        "frames that cross themselves")

    def set_last(self, last: int) -> None:
        self.setRange(0, max(int(last), 0))
        self.setTickInterval(max(1, round(max(last, 1) / 20)))

    def set_flags(self, frames: Iterable[int]) -> None:
        flags = sorted(int(q) for q in frames)
        if flags != self._flags:
            self._flags = flags
            self.update()

    def flags(self) -> list[int]:
        return list(self._flags)

    # -- key markers ----------------------------------------------------------------------
    def set_keys(self, frames: Iterable[int], loop_end: int | None = None) -> None:
        """Mark a key at each of ``frames`` (key i at ``frames[i]``); ``loop_end`` is where
        a looping animation returns to key 1 (drawn hollow, not draggable)."""
        keys = [int(q) for q in frames]
        if keys != self._keys or loop_end != self._loop_end:
            self._keys = keys
            self._loop_end = None if loop_end is None else int(loop_end)
            self._drag = None
            self.update()

    def shows_keys(self) -> bool:
        """Whether the key markers are drawn (and take clicks): two keys are frame 0 and
        Q, the slider's own ends, so markers show for more keys or a loop."""
        return len(self._keys) > 2 or self._loop_end is not None

    def keys(self) -> list[int]:
        return list(self._keys)

    def dragging_key(self) -> tuple[int, int] | None:
        """(key, frame shown) while a key marker is dragged, else None."""
        return self._drag

    def key_point(self, i: int) -> QPoint:
        """The centre of key i's marker (widget pixels)."""
        return QPoint(self.flag_x(self._keys[i]), self._marker_y())

    def _marker_y(self) -> int:
        # on the groove itself: the scrubber sits in the tab bar's row, which clips
        # anything drawn below the groove
        opt = QStyleOptionSlider()
        self.initStyleOption(opt)
        groove = self.style().subControlRect(QStyle.ComplexControl.CC_Slider, opt,
                                             QStyle.SubControl.SC_SliderGroove, self)
        return groove.center().y()

    def _on_handle(self, pos: QPointF | QPoint) -> bool:
        opt = QStyleOptionSlider()
        self.initStyleOption(opt)
        hit = self.style().hitTestComplexControl(QStyle.ComplexControl.CC_Slider, opt,
                                                 QPoint(round(pos.x()), round(pos.y())), self)
        return hit == QStyle.SubControl.SC_SliderHandle

    def key_near(self, pos: QPointF | QPoint) -> int:
        """The key whose marker is under ``pos`` (the nearest one), or -1. The slider's
        handle comes first: a press on it scrubs, even over a key."""
        if (not self.shows_keys() or abs(pos.y() - self._marker_y()) > KEY_MARKER_PX
                or self._on_handle(pos)):
            return -1
        xs = [self.flag_x(q) for q in self._keys]
        i = min(range(len(xs)), key=lambda j: abs(xs[j] - pos.x()))
        return i if abs(xs[i] - pos.x()) <= KEY_MARKER_PX else -1

    def _geometry(self) -> tuple[int, int]:
        """(x of frame 0's position, pixels from frame 0 to frame Q) on the groove."""
        opt = QStyleOptionSlider()
        self.initStyleOption(opt)
        style = self.style()
        groove = style.subControlRect(QStyle.ComplexControl.CC_Slider, opt,
                                      QStyle.SubControl.SC_SliderGroove, self)
        handle = style.subControlRect(QStyle.ComplexControl.CC_Slider, opt,
                                      QStyle.SubControl.SC_SliderHandle, self)
        return groove.x() + handle.width() // 2, max(groove.width() - handle.width(), 1)

    def frame_at(self, x: float) -> int:
        """The frame whose position on the groove is nearest to ``x`` (widget pixels)."""
        x0, span = self._geometry()
        q = round((float(x) - x0) / span * (self.maximum() - self.minimum())) + self.minimum()
        return int(min(max(q, self.minimum()), self.maximum()))

    def mousePressEvent(self, ev) -> None:
        if ev.button() == Qt.MouseButton.LeftButton:
            i = self.key_near(ev.position())
            if i >= 0:
                self._drag = (i, self._keys[i])
                self._press_x = ev.position().x()
                self._dragging = False
                ev.accept()
                return
        # a click on the trough jumps to that frame (Qt's default steps one page towards it)
        if ev.button() == Qt.MouseButton.LeftButton:
            opt = QStyleOptionSlider()
            self.initStyleOption(opt)
            hit = self.style().hitTestComplexControl(QStyle.ComplexControl.CC_Slider, opt,
                                                     ev.position().toPoint(), self)
            if hit != QStyle.SubControl.SC_SliderHandle:
                # the handle is now under the pointer, so the press below starts a drag
                self.setValue(self.frame_at(ev.position().x()))
        super().mousePressEvent(ev)

    def mouseMoveEvent(self, ev) -> None:
        if self._drag is not None:
            # a click a few pixels off the marker's centre is a click, not a move
            if abs(ev.position().x() - self._press_x) >= QApplication.startDragDistance():
                self._dragging = True
            if self.keys_movable and self._dragging:
                self._drag = (self._drag[0], self.frame_at(ev.position().x()))
            self.update()
            ev.accept()
            return
        super().mouseMoveEvent(ev)

    def mouseReleaseEvent(self, ev) -> None:
        if self._drag is not None and ev.button() == Qt.MouseButton.LeftButton:
            i, _ = self._drag
            moved = (self._dragging or abs(ev.position().x() - self._press_x)
                     >= QApplication.startDragDistance())
            q = self.frame_at(ev.position().x()) if moved else self._keys[i]
            self._drag = None
            self._dragging = False
            self.update()
            ev.accept()
            if q == self._keys[i] or not self.keys_movable:
                self.key_clicked.emit(i)
            else:
                self.key_moved.emit(i, q)
            return
        super().mouseReleaseEvent(ev)

    def keyPressEvent(self, ev) -> None:
        if self._drag is not None and ev.key() == Qt.Key.Key_Escape:
            self._drag = None  # a cancelled drag moves nothing
            self.update()
            ev.accept()
            return
        super().keyPressEvent(ev)

    def contextMenuEvent(self, ev) -> None:
        self.menu_requested.emit(self.frame_at(ev.pos().x()), self.key_near(ev.pos()),
                                 ev.globalPos())
        ev.accept()

    def flag_x(self, q: int) -> int:
        """The x pixel of frame q's position on the groove."""
        x0, span = self._geometry()
        lo, hi = self.minimum(), self.maximum()
        return x0 + QStyle.sliderPositionFromValue(lo, hi, int(q), span, False)

    def _flag_lines(self) -> list[QLineF]:
        key = (self.width(), self.height(), self.minimum(), self.maximum(), id(self._flags))
        if key != self._flag_key:
            x0, span = self._geometry()
            lo, hi = self.minimum(), self.maximum()
            q = np.asarray([f for f in self._flags if lo <= f <= hi], dtype=float)
            xs = x0 + np.floor((q - lo) * span / max(hi - lo, 1) + 0.5)
            top, bottom = 1.0, 1.0 + max(self.height() // 4, 4)
            self._lines = [QLineF(x, top, x, bottom) for x in xs.tolist()]
            self._flag_key = key
        return self._lines

    def paintEvent(self, event) -> None:
        super().paintEvent(event)
        if not self._flags and not self._keys:
            return
        p = QPainter(self)
        if self._flags:
            p.setPen(QPen(CROSSING_COLOR, 2))
            p.drawLines(self._flag_lines())  # one call, positions cached per size and flags
        if self.shows_keys():
            self._paint_keys(p)
        p.end()

    def _key_markers(self) -> QPainterPath:
        """Every key's diamond as one path, kept while the size, range, keys and drag
        stay (the groove's geometry asked once, not once a key: ~15 ms a paint for 100
        keys)."""
        key = (self.width(), self.height(), self.minimum(), self.maximum(), tuple(self._keys),
               self._drag)
        if key != self._marker_key:
            x0, span = self._geometry()
            lo, hi = self.minimum(), self.maximum()
            y, h = self._marker_y(), KEY_MARKER_PX / 2
            path = QPainterPath()
            for i, q in enumerate(self._keys):
                if self._drag is not None and self._drag[0] == i:
                    q = self._drag[1]
                x = x0 + QStyle.sliderPositionFromValue(lo, hi, int(q), span, False)
                path.addPolygon(QPolygonF([QPointF(x, y - h), QPointF(x + h, y),
                                           QPointF(x, y + h), QPointF(x - h, y)]))
                path.closeSubpath()
            path.setFillRule(Qt.FillRule.WindingFill)
            self._markers = path
            self._marker_key = key
        return self._markers

    def _paint_keys(self, p: QPainter) -> None:
        p.setRenderHint(QPainter.RenderHint.Antialiasing)
        y, h = self._marker_y(), KEY_MARKER_PX / 2
        p.setPen(QPen(KEY_COLOR.darker(140), 1))
        p.setBrush(QBrush(KEY_COLOR))
        p.drawPath(self._key_markers())  # one call for every key
        if self._loop_end is not None:
            x = self.flag_x(self._loop_end)
            p.setBrush(Qt.BrushStyle.NoBrush)
            p.drawPolygon(QPolygonF([QPointF(x, y - h), QPointF(x + h, y), QPointF(x, y + h),
                                     QPointF(x - h, y)]))

    def flag_rect(self) -> QRect:
        return QRect(0, 0, self.width(), max(self.height() // 4, 4) + 2)
