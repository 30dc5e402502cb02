"""The pairing view: which contour of one key becomes which of the next, and the pins.

The current segment's start key is drawn on the left and its end key on the right (moved
right so the two do not overlap, their centres level). Each contour pair has one colour,
on both sides, and a line joins the two partners' centroids (their c(0)); a contour
without a partner is drawn dashed with a note — "shrinks to a point" on the left, "grows
from a point" on the right — and a dashed line to the place it goes to or comes from
(docs/math.md §14).

Two tools: **Pair** — click a contour on one side, then one on the other: they become
partners (one undoable step); **Pin** — click a point on a left outline, then on its
partner's right outline: a pin, lettered a, b, c … the same on both (docs/math.md §16, Flash's
shape hints). In either tool a pin is dragged along its outline (snapped to the nearest
outline point, one undo step at release; Esc cancels), selected by a click and deleted
with Delete or from its right-click menu. Every refusal is one sentence under the plot;
the document is unchanged then.
"""

from __future__ import annotations

import numpy as np
import pyqtgraph as pg
from PySide6.QtCore import QPointF, Qt, QTimer, Signal
from PySide6.QtWidgets import (
    QButtonGroup,
    QHBoxLayout,
    QLabel,
    QMenu,
    QToolButton,
    QVBoxLayout,
    QWidget,
)

from fdstudio.core.pins import snap
from fdstudio.ui.theme import (
    HIT_RADIUS_PX,
    background_color,
    foreground_color,
    plot_colors,
    style_plot,
)

from . import edits
from .drawing import PairingDrawing
from .edits import PairingError, SegmentLayout
from .items import NOTE_GROWS, NOTE_SHRINKS, PairingViewBox, box, polygon

__all__ = ["PairingView", "NOTE_SHRINKS", "NOTE_GROWS"]

#: While a drag elsewhere changes a key, the view redraws at most this often (ms).
DRAG_REDRAW_MS = 120

Left = Qt.MouseButton.LeftButton
Right = Qt.MouseButton.RightButton


class PairingView(QWidget):
    """Contour pairs and pins of the Document's current segment (issue 12 §3).

    Parameters
    ----------
    document : the shared :class:`~fdstudio.model.Document`; every edit is one
        :class:`~fdstudio.model.key_commands.SetSegmentCommand` on its undo stack.

    Signals
    -------
    status_message(str) : the sentence shown under the plot (a hint or a refusal).
    """

    status_message = Signal(str)

    def __init__(self, document, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.document = document
        self.setFocusPolicy(Qt.FocusPolicy.StrongFocus)
        self.tool = "pair"
        self.selected: tuple[str, int] | None = None  # a contour picked by the pair tool
        self.pending: tuple[str, int, complex] | None = None  # a pin's first point
        self.selected_pin: int | None = None
        self.lay: SegmentLayout | None = None
        self.offset = 0j
        self.divider = 0.0
        self._drag: dict | None = None
        self._dirty = True

        self.header = QLabel()
        font = self.header.font()
        font.setBold(True)
        self.header.setFont(font)
        self.pair_button = self._tool_button(
            "Pair", "Pair tool: click a contour on the left, then the one it should "
                    "become on the right")
        self.pin_button = self._tool_button(
            "Pin", "Pin tool: click a point on a left outline, then the point of its "
                   "partner (same colour) it should go to — as Flash's shape hints")
        self.tools = QButtonGroup(self)
        self.tools.setExclusive(True)
        self.tools.addButton(self.pair_button)
        self.tools.addButton(self.pin_button)
        self.pair_button.setChecked(True)
        self.pair_button.toggled.connect(lambda on: on and self.set_tool("pair"))
        self.pin_button.toggled.connect(lambda on: on and self.set_tool("pin"))
        self.unpair_button = self._button("Unpair", "Leave the selected contour without "
                                          "a partner: it grows from or shrinks to a point",
                                          self.unpair_selected)
        self.auto_button = self._button("Automatic Pairs", "Forget the pairs you fixed: "
                                        "match every contour automatically again",
                                        lambda: self._push(lambda: edits.reset_pairs(
                                            self.document)))
        self.delete_pin_button = self._button("Delete Pin", "Delete the selected pin "
                                              "(Delete)", self.delete_selected_pin)
        self.clear_pins_button = self._button("Clear Pins", "Delete every pin of this "
                                              "segment", lambda: self._push(
                                                  lambda: edits.clear_pins(self.document)))
        bar = QHBoxLayout()
        bar.setSpacing(4)
        bar.addWidget(self.header)
        bar.addStretch(1)
        for b in (self.pair_button, self.pin_button):
            bar.addWidget(b)
        bar.addSpacing(10)
        for b in (self.unpair_button, self.auto_button, self.delete_pin_button,
                  self.clear_pins_button):
            bar.addWidget(b)

        self.view_box = PairingViewBox()
        self.view_box.grab = self._grab_pin
        self.view_box.sigClicked.connect(self._on_click)
        self.view_box.sigPinDragStarted.connect(self._drag_start)
        self.view_box.sigPinDragged.connect(self._drag_move)
        self.view_box.sigPinDragFinished.connect(self._drag_finish)
        self.plot_widget = pg.PlotWidget(viewBox=self.view_box)
        self.drawing = PairingDrawing(self.view_box)
        self.plot_item = self.plot_widget.getPlotItem()
        self.plot_item.hideButtons()
        self.plot_item.setMenuEnabled(False)
        self.plot_item.hideAxis("left")
        self.plot_item.hideAxis("bottom")
        self.plot_widget.setBackground(background_color())
        style_plot(self.plot_item, plot_colors()[1])
        self.plot_widget.setMinimumSize(320, 220)

        self.message = QLabel()
        self.message.setWordWrap(True)
        self.message.setMinimumHeight(self.message.fontMetrics().height() * 2 + 4)
        lay = QVBoxLayout(self)
        lay.setContentsMargins(4, 4, 4, 4)
        lay.setSpacing(4)
        lay.addLayout(bar)
        lay.addWidget(self.plot_widget, 1)
        lay.addWidget(self.message)

        self._timer = QTimer(self)
        self._timer.setSingleShot(True)
        self._timer.setInterval(0)
        self._timer.timeout.connect(self.flush)
        d = document
        d.segment_changed.connect(self._schedule)
        d.key_shape_changed.connect(self._schedule)
        d.keys_changed.connect(self._schedule)
        d.current_key_changed.connect(self._schedule)
        d.document_reset.connect(self._on_reset)
        d.preview_ended.connect(lambda _w: self._dirty and self._timer.start(0))
        self._pushing = False
        self._undo_index = d.undo_stack.index()
        d.undo_stack.indexChanged.connect(self._on_undo_index)
        self.refresh()
        self.fit()
        self._hint()

    # -- widgets ------------------------------------------------------------------------
    def _tool_button(self, text: str, tip: str) -> QToolButton:
        b = QToolButton()
        b.setText(text)
        b.setToolTip(tip)
        b.setCheckable(True)
        b.setAutoRaise(True)
        b.setToolButtonStyle(Qt.ToolButtonStyle.ToolButtonTextOnly)
        return b

    def _button(self, text: str, tip: str, slot) -> QToolButton:
        b = QToolButton()
        b.setText(text)
        b.setToolTip(tip)
        b.setAutoRaise(True)
        b.setToolButtonStyle(Qt.ToolButtonStyle.ToolButtonTextOnly)
        b.clicked.connect(lambda _c=False: slot())
        return b

    def set_tool(self, tool: str) -> None:
        """"pair" or "pin"."""
        if tool not in ("pair", "pin"):
            raise ValueError(f"unknown tool {tool!r}")
        self.tool = tool
        for b, name in ((self.pair_button, "pair"), (self.pin_button, "pin")):
            b.blockSignals(True)
            b.setChecked(name == tool)
            b.blockSignals(False)
        self.selected = None
        self.pending = None
        self._draw()
        self._hint()

    # -- messages -----------------------------------------------------------------------
    def say(self, text: str, error: bool = False) -> None:
        text = text[:1].upper() + text[1:] if text else text
        self.message.setText(text)
        color = "#c0392b" if error else foreground_color(200).name()
        self.message.setStyleSheet(f"color: {color}")
        self.status_message.emit(text)

    def _hint(self) -> None:
        lay = self.lay
        if lay is not None and not lay.editable:
            self.say("The loop's closing segment follows the chain: its pairs and pins are "
                     "those of the other segments (shown, not edited here).")
        elif self.tool == "pair" and lay is not None and len(lay.start) == len(lay.end) == 1:
            self.say("Each key has one contour: they are partners, there is nothing to pair. "
                     "Pin says which point of one becomes which of the other.")
        elif self.tool == "pair":
            self.say("Pair: click a contour on the left, then the one on the right it "
                     "should become. Same colour = partners; dashed = no partner.")
        else:
            self.say("Pin: click a point on a left outline, then where it should go on "
                     "its partner (same colour) on the right. Drag a pin along its outline; "
                     "Delete removes the selected one.")

    def _push(self, build) -> bool:
        """Build one edit and push it; a refusal is said and changes nothing."""
        try:
            cmd = build()
        except PairingError as exc:
            self.say(str(exc), error=True)
            return False
        self._pushing = True
        try:
            self.document.undo_stack.push(cmd)
        finally:
            self._pushing = False
        self.selected = None
        self.pending = None
        self.flush()
        self.say(cmd.text().split(": ", 1)[-1] + " — Ctrl+Z undoes it.")
        return True

    def _on_undo_index(self, index: int) -> None:
        """An undo, a redo or another pane's edit: "… — Ctrl+Z undoes it." would be stale."""
        before, self._undo_index = self._undo_index, index
        if self._pushing:
            return
        try:
            stack = self.document.undo_stack
            cmd = stack.command(index) if index < before else None  # None: cleared
            undone = cmd.text() if cmd is not None else None
        except RuntimeError:  # the stack being deleted (the document going) still emits
            return
        if undone:
            self.say(f"Undone: {undone} — Ctrl+Shift+Z redoes it.")
        else:
            self._hint()

    # -- model → view -------------------------------------------------------------------
    def _on_reset(self) -> None:
        self.selected = self.pending = self.selected_pin = None
        self._drag = None
        self.refresh()
        self.fit()

    def _schedule(self, *_args) -> None:
        # during another pane's drag the keys change at mouse rate: follow, a few times
        # a second (a redraw of 50 contours costs tens of ms)
        self._dirty = True
        if self.isVisible() and not self._timer.isActive():
            self._timer.start(DRAG_REDRAW_MS if self.document.previewing else 0)

    def showEvent(self, event) -> None:
        super().showEvent(event)
        if self._dirty:
            self.flush()

    def flush(self) -> None:
        """Redraw now if the document changed since the last drawing."""
        if self._dirty:
            self.refresh()

    def refresh(self) -> None:
        """Read the current segment from the document and draw it."""
        self._dirty = False
        old = self.lay
        self.lay = edits.layout(self.document)
        lay = self.lay
        moved_on = old is None or old.segment != lay.segment or old.start_key != lay.start_key
        if moved_on:
            self.selected = self.pending = self.selected_pin = None
        if self.selected_pin is not None and self.selected_pin >= len(lay.pins):
            self.selected_pin = None
        if self.selected is not None and self.selected[1] >= len(lay.contours(self.selected[0])):
            self.selected = None
        sx0, sy0, sx1, sy1 = box(lay.start)
        ex0, ey0, ex1, ey1 = box(lay.end)
        gap = 0.35 * max(sx1 - sx0, sy1 - sy0, ex1 - ex0, ey1 - ey0, 1e-9)
        self.offset = complex(sx1 + gap - ex0, (sy0 + sy1) / 2 - (ey0 + ey1) / 2)
        self.divider = sx1 + gap / 2
        self.header.setText(lay.name)
        self.unpair_button.setEnabled(lay.editable)
        self.auto_button.setEnabled(lay.editable and bool(lay.fixed))
        self.clear_pins_button.setEnabled(lay.editable and bool(lay.pins))
        self._draw()
        if moved_on and old is not None:
            self._hint()  # the closing segment of a loop says it is not edited here

    def fit(self) -> None:
        """Show both keys whole."""
        lay = self.lay
        if lay is None:
            return
        z = np.concatenate([*lay.start, *(c + self.offset for c in lay.end)])
        x0, x1 = float(z.real.min()), float(z.real.max())
        y0, y1 = float(z.imag.min()), float(z.imag.max())
        pad = 0.08 * max(x1 - x0, y1 - y0)
        self.view_box.setRange(xRange=(x0 - pad, x1 + pad), yRange=(y0 - 2 * pad, y1 + 2 * pad),
                               padding=0)

    def _draw(self) -> None:
        lay = self.lay
        if lay is None:
            return
        chosen = self.selected
        pending = None
        if self.pending is not None:
            side, c, p = self.pending
            chosen = (side, c)
            pending = p + (self.offset if side == "end" else 0j)
        self.drawing.draw(lay, self.offset, chosen, self._pin_points(), pending,
                          self.selected_pin, self.divider)
        self.delete_pin_button.setEnabled(lay.editable and self.selected_pin is not None)

    # what is drawn (tests read it)
    @property
    def contour_items(self):
        return self.drawing.contour_items

    @property
    def link_items(self):
        return self.drawing.link_items

    @property
    def note_items(self):
        return self.drawing.note_items

    @property
    def place_items(self):
        return self.drawing.place_items

    @property
    def pin_letters(self):
        return self.drawing.pin_letters

    def _pin_points(self) -> list[tuple[complex, complex]]:
        """Each pin's two points in the plot (the end one moved right), with a pin being
        dragged at its preview place."""
        assert self.lay is not None
        out = [(p.a, p.b + self.offset) for p in self.lay.pins]
        d = self._drag
        if d is not None and d.get("preview") is not None:
            a, b = out[d["pin"]]
            if d["side"] == "start":
                out[d["pin"]] = (d["preview"], b)
            else:
                out[d["pin"]] = (a, d["preview"] + self.offset)
        return out

    # -- hit tests ----------------------------------------------------------------------
    def _radius(self) -> float:
        w, h = self.view_box.viewPixelSize()
        return HIT_RADIUS_PX * max(abs(w), abs(h), 1e-12)

    def side_at(self, p: QPointF) -> tuple[str, complex]:
        """The side a view point is on, and the point in that key's coordinates."""
        z = complex(p.x(), p.y())
        if z.real < self.divider:
            return "start", z
        return "end", z - self.offset

    def contour_at(self, side: str, z: complex) -> int | None:
        """The contour under ``z`` (its key's coordinates): the one whose outline is within
        a few pixels, else the innermost one containing it."""
        assert self.lay is not None
        contours = self.lay.contours(side)
        dist = [abs(snap(c, z) - z) for c in contours]
        best = int(np.argmin(dist))
        if dist[best] <= self._radius():
            return best
        inside = [c for c, w in enumerate(contours)
                  if polygon(w).containsPoint(QPointF(z.real, z.imag),
                                               Qt.FillRule.WindingFill)]
        if not inside:
            return None
        return min(inside, key=lambda c: abs(polygon(contours[c]).boundingRect().width()
                                              * polygon(contours[c]).boundingRect().height()))

    def outline_at(self, side: str, z: complex) -> tuple[int, complex] | None:
        """The contour whose outline is within a few pixels of ``z``, and its nearest
        point."""
        assert self.lay is not None
        contours = self.lay.contours(side)
        snaps = [snap(c, z) for c in contours]
        best = int(np.argmin([abs(s - z) for s in snaps]))
        if abs(snaps[best] - z) > self._radius() * 1.5:
            return None
        return best, snaps[best]

    def pin_at(self, p: QPointF) -> tuple[int, str] | None:
        """The pin marker under a view point: (pin index, side)."""
        if self.lay is None:
            return None
        z = complex(p.x(), p.y())
        best, where = self._radius(), None
        for k, (a, b) in enumerate(self._pin_points()):
            for side, q in (("start", a), ("end", b)):
                if abs(q - z) <= best:
                    best, where = abs(q - z), (k, side)
        return where

    # -- gestures -----------------------------------------------------------------------
    def _on_click(self, p: QPointF, button, screen_pos) -> None:
        self.setFocus()
        hit = self.pin_at(p)
        if button == Right:
            if hit is not None:
                self.selected_pin = hit[0]
                self._draw()
                self.pin_menu(hit[0]).popup(screen_pos.toPoint())
            return
        if hit is not None:
            self.selected_pin = hit[0]
            self.pending = None
            self._draw()
            self.say(f"Pin {edits.pin_letter(hit[0])} selected: drag it along its outline, "
                     "or Delete removes it.")
            return
        if self.selected_pin is not None:
            self.selected_pin = None
        side, z = self.side_at(p)
        if self.tool == "pair":
            self.click_pair(side, z)
        else:
            self.click_pin(side, z)

    def click_pair(self, side: str, z: complex) -> None:
        """The pair tool at ``z`` of ``side`` (in that key's coordinates)."""
        assert self.lay is not None
        if not self.lay.editable:
            self._hint()
            return
        c = self.contour_at(side, z)
        if c is None:
            self.selected = None
            self._draw()
            self._hint()
            return
        sel = self.selected
        if sel is not None and sel[0] != side:
            i, j = (sel[1], c) if side == "end" else (c, sel[1])
            if not self._push(lambda: edits.pair_contours(self.document, i, j)):
                self.selected = None
                self._draw()
            return
        self.selected = (side, c)
        self._draw()
        other = "right" if side == "start" else "left"
        kind = "hole" if self.lay.holes(side)[c] else "outer contour"  # as the picker says
        self.say(f"{side.title()} {kind} {c + 1} selected: click its new partner on the "
                 f"{other}, or Unpair.")

    def click_pin(self, side: str, z: complex) -> None:
        """The pin tool at ``z`` of ``side``: the first point of a pin, or its second."""
        lay = self.lay
        assert lay is not None
        if not lay.editable:
            self._hint()
            return
        pend = self.pending
        if pend is not None and pend[0] != side:
            partner = lay.partner(pend[0], pend[1])
            assert partner is not None
            target = lay.contours(side)[partner]
            q = snap(target, z)
            if abs(q - z) > self._radius() * 1.5:
                self.say(f"Click on the outline of {side} contour {partner + 1}, the partner "
                         "(same colour) of the first point's contour.", error=True)
                return
            a, b = (pend[2], q) if side == "end" else (q, pend[2])
            if not self._push(lambda: edits.add_pin(self.document, a, b)):
                self.pending = None
                self._draw()
            return
        hit = self.outline_at(side, z)
        if hit is None:
            self.say("Click on an outline to place a pin.", error=True)
            return
        c, q = hit
        partner = lay.partner(side, c)
        if partner is None:
            what = NOTE_SHRINKS if side == "start" else NOTE_GROWS
            self.say(f"{side.title()} contour {c + 1} has no partner (it {what}): a pin joins "
                     "two partners.", error=True)
            return
        self.pending = (side, c, q)
        self._draw()
        other = "right" if side == "start" else "left"
        self.say(f"Pin {edits.pin_letter(len(lay.pins))}: now click where it goes on the "
                 f"{other}, on contour {partner + 1} (same colour). Esc cancels.")

    def unpair_selected(self) -> None:
        if self.selected is None:
            self.say("Select a contour first (Pair tool: click it), then Unpair.", error=True)
            return
        side, c = self.selected
        self._push(lambda: edits.unpair_contour(self.document, side, c))

    def delete_selected_pin(self) -> None:
        if self.selected_pin is None:
            self.say("Click a pin to select it first.", error=True)
            return
        self._delete_pin(self.selected_pin)

    def _delete_pin(self, k: int) -> None:
        """Delete pin ``k``; no pin is selected after it (the next pin takes its letter,
        and a second Delete would take that one too)."""
        if self._push(lambda: edits.delete_pin(self.document, k)):
            self.selected_pin = None
            self._draw()

    def pin_menu(self, k: int) -> QMenu:
        """The right-click menu of pin ``k``."""
        menu = QMenu(self)
        editable = self.lay is not None and self.lay.editable
        act = menu.addAction(f"Delete Pin {edits.pin_letter(k)}")
        act.triggered.connect(lambda _c=False: self._delete_pin(k))
        act.setEnabled(editable)
        clear = menu.addAction("Clear Pins")  # as the button
        clear.setToolTip(self.clear_pins_button.toolTip())
        clear.triggered.connect(lambda _c=False: self._push(
            lambda: edits.clear_pins(self.document)))
        clear.setEnabled(editable)
        return menu

    # -- dragging a pin -----------------------------------------------------------------
    def _grab_pin(self, p: QPointF) -> bool:
        return (self.lay is not None and self.lay.editable and self.pin_at(p) is not None)

    def _drag_contour(self, k: int, side: str) -> np.ndarray | None:
        lay = self.lay
        assert lay is not None
        c = lay.pins[k].start_contour
        if c is None:
            return None
        if side == "start":
            return lay.start[c]
        j = lay.partner("start", c)
        return None if j is None else lay.end[j]

    def _drag_start(self, p: QPointF) -> None:
        hit = self.pin_at(p)
        if hit is None:
            return
        k, side = hit
        z = self._drag_contour(k, side)
        if z is None:
            return
        self._drag = {"pin": k, "side": side, "contour": z, "preview": None}
        self.selected_pin = k
        self.pending = None

    def _drag_move(self, p: QPointF) -> None:
        d = self._drag
        if d is None:
            return
        z = complex(p.x(), p.y()) - (self.offset if d["side"] == "end" else 0j)
        d["preview"] = snap(d["contour"], z)
        self._draw()

    def _drag_finish(self, p: QPointF) -> None:
        d = self._drag
        if d is None:
            return
        self._drag_move(p)
        self._drag = None
        q = d["preview"]
        k, side = d["pin"], d["side"]
        pin = self.lay.pins[k] if self.lay is not None else None
        if pin is None or q == (pin.a if side == "start" else pin.b):
            self._draw()  # dropped where it was: nothing to undo
            return
        moved = self._push(lambda: edits.move_pin(
            self.document, k, a=q if side == "start" else None, b=q if side == "end" else None))
        if moved:
            self.selected_pin = k
        self._draw()

    def cancel(self) -> None:
        """Esc: a drag goes back (nothing pushed), a half-made pin or a selection is
        dropped."""
        if self._drag is not None:
            self._drag = None  # the rest of the drag's events are swallowed
            self.say("Drag cancelled.")
        self.pending = None
        self.selected = None
        self._draw()

    def keyPressEvent(self, event) -> None:
        key = event.key()
        if key in (Qt.Key.Key_Delete, Qt.Key.Key_Backspace) and self.selected_pin is not None:
            self.delete_selected_pin()
            event.accept()
            return
        if key == Qt.Key.Key_Escape:
            self.cancel()
            event.accept()
            return
        super().keyPressEvent(event)
