"""The status bar: N, area and orientation of the shape being edited, D between the shapes,
the cursor position, and a slot for hover sentences (``showMessage``).

During a drag the shapes change at mouse rate. N, area and orientation are cheap (O(N))
and follow at most every :data:`SHAPE_REFRESH_MS`; D needs the matched pair (resampling
and aligning both shapes, ~8 ms at N = 65 536), so it is recomputed only once the
shapes have held still for :data:`DISTANCE_DEBOUNCE_MS` — after the drag, not during it.

A message longer than the room left of the labels is drawn elided ("…") rather than cut
mid-word under them; its tooltip is the whole sentence.
"""

from __future__ import annotations

from PySide6.QtCore import QEvent, QRect, Qt, QTimer
from PySide6.QtGui import QPainter
from PySide6.QtWidgets import QLabel, QStatusBar, QStyle, QStyleOption, QToolTip, QWidget

from fdstudio import core
from fdstudio.model import Document
from fdstudio.model.document import other

__all__ = ["StatusBar"]

_ORIENTATION = {1: "counter-clockwise", -1: "clockwise", 0: "no area"}
#: The shape label follows changes at most this often (ms).
SHAPE_REFRESH_MS = 60
#: D is recomputed this long (ms) after the last change.
DISTANCE_DEBOUNCE_MS = 200


class StatusBar(QStatusBar):
    """Reads the Document; the panes' sentences arrive through :meth:`show_hover`."""

    def __init__(self, document: Document, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.document = document
        self.shape_label = QLabel()
        self.shape_label.setToolTip("The shape being edited: its vertex count N, the way it "
                                    "runs (sign of its area) and its area")
        self.distance_label = QLabel()
        self._distance_tip = (
            "D = d(c0, cQ) = Σ|c0(k) − cQ(k)|² over k ≠ 0: the distance between the matched "
            "start and end shapes that the progress law spends over Q frames")
        self.distance_label.setToolTip(self._distance_tip)
        self.cursor_label = QLabel()
        self.cursor_label.setToolTip("The pointer's position in the curve editor")
        self.cursor_label.setMinimumWidth(150)
        self.keys_label = QLabel()
        self.keys_label.setToolTip("The pane that the keys (←/→, ↑/↓, Space) act on; Tab "
                                   "moves on (curve editor → spectrum → timeline)")
        self._permanent = (self.keys_label, self.shape_label, self.distance_label,
                           self.cursor_label)
        for w in self._permanent:
            self.addPermanentWidget(w)
        # a throttle for the cheap label, a debounce for D (see the module docstring)
        self._timer = QTimer(self)
        self._timer.setSingleShot(True)
        self._timer.setInterval(SHAPE_REFRESH_MS)
        self._timer.timeout.connect(self.refresh_shape)
        self._distance_timer = QTimer(self)
        self._distance_timer.setSingleShot(True)
        self._distance_timer.setInterval(DISTANCE_DEBOUNCE_MS)
        self._distance_timer.timeout.connect(self.refresh_distance)
        for sig in (document.shape_changed, document.active_changed, document.settings_changed):
            sig.connect(self._schedule)
        # a new or opened document is no drag: its numbers are shown at once, never the
        # previous document's D
        document.document_reset.connect(self._on_reset)
        # a sentence said during a drag ("Dragging c(6)… Esc cancels") ends with the drag
        self._drag_message = False
        document.preview_ended.connect(self._on_preview_ended)
        self.refresh()

    # -- the message, elided to its room -------------------------------------------------
    def message_rect(self) -> QRect:
        """Where the message is drawn: from the left edge to the first visible label."""
        left, right = 6, self.width() - 12
        shown = [w.x() for w in self._permanent if w.isVisible()]
        if shown:
            right = min(right, min(shown) - 2)
        return QRect(left, 0, max(0, right - left), self.height())

    def shown_message(self) -> str:
        """The message as drawn: elided with "…" when it does not fit its room."""
        text = self.currentMessage()
        if not text:
            return ""
        return self.fontMetrics().elidedText(text, Qt.TextElideMode.ElideRight,
                                             self.message_rect().width())

    def paintEvent(self, event) -> None:
        if not self.currentMessage():
            super().paintEvent(event)
            return
        # as QStatusBar paints a message, but elided (it would run on under the labels)
        p = QPainter(self)
        opt = QStyleOption()
        opt.initFrom(self)
        self.style().drawPrimitive(QStyle.PrimitiveElement.PE_PanelStatusBar, opt, p, self)
        for w in self._permanent:
            if w.isVisible():
                item = QStyleOption()
                item.rect = w.geometry().adjusted(-2, -1, 2, 1)
                item.palette = self.palette()
                item.state = QStyle.StateFlag.State_None
                self.style().drawPrimitive(QStyle.PrimitiveElement.PE_FrameStatusBarItem,
                                           item, p, w)
        p.setPen(self.palette().windowText().color())
        p.drawText(self.message_rect(), int(Qt.AlignmentFlag.AlignLeading
                                            | Qt.AlignmentFlag.AlignVCenter
                                            | Qt.TextFlag.TextSingleLine),
                   self.shown_message())
        p.end()

    def event(self, ev) -> bool:
        if ev.type() == QEvent.Type.ToolTip:
            text = self.currentMessage()
            if text and self.message_rect().contains(ev.pos()) and text != self.shown_message():
                QToolTip.showText(ev.globalPos(), text, self)
                return True
        return super().event(ev)

    def _on_preview_ended(self, _which: str) -> None:
        if self._drag_message:
            self._drag_message = False
            self.clearMessage()

    def _on_reset(self) -> None:
        self._timer.stop()
        self._distance_timer.stop()
        self.refresh()

    def _schedule(self, *_args) -> None:
        if not self._timer.isActive():
            self._timer.start()
        self._distance_timer.start()  # (re)start: D waits until the changes stop

    def refresh(self) -> None:
        """Recompute every number now."""
        self.refresh_shape()
        self.refresh_distance()

    def refresh_shape(self) -> None:
        doc = self.document
        which = doc.active
        z = doc.shape()
        n, n_other = z.size, doc.n(other(which))
        count = f"N {n}" if n == n_other else f"N {n} ({other(which)}: {n_other})"
        key = doc.key(doc.key_index())
        if len(key.holes) > 1:  # the orientation and area of all contours end to end mean nothing
            holes = sum(key.holes)
            self.shape_label.setText(
                f"{count} · {which}: {len(key.holes)} contours, {holes} "
                f"hole{'' if holes == 1 else 's'}, filled area "
                f"{key.shape().filled_area:.4g}")
            return
        orient = _ORIENTATION[core.orientation(z)]
        area = abs(float(core.signed_area(z)))
        self.shape_label.setText(f"{count} · {which}: {orient}, area {area:.4g}")

    def refresh_distance(self) -> None:
        doc = self.document
        try:
            d = doc.distance_between_shapes()
            self.distance_label.setText(f"D {d:.4g}")
            self.distance_label.setToolTip(self._distance_tip)
        except (core.CurveError, ValueError) as exc:
            self.distance_label.setText("D —")
            self.distance_label.setToolTip(str(exc))

    def show_keys(self, pane: str) -> None:
        """Name the pane that has the keyboard ("" when none has it)."""
        self.keys_label.setText(f"keys: {pane}" if pane else "")

    def show_cursor(self, x: float, y: float) -> None:
        self.cursor_label.setText(f"x {x:.4g}  y {y:.4g}")

    def show_hover(self, text: str) -> None:
        """A sentence about what is under the mouse; "" clears it."""
        self._drag_message = bool(text) and self.document.previewing
        if text:
            self.showMessage(text)
        else:
            self.clearMessage()
