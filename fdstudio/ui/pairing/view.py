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

This module builds the view and draws it (through
:class:`~fdstudio.ui.pairing.drawing.PairingDrawing`); what the clicks, drags and keys do
is :mod:`fdstudio.ui.pairing.gestures`.
"""

from __future__ import annotations

import numpy as np
import pyqtgraph as pg
from PySide6.QtCore import Qt, QTimer, Signal
from PySide6.QtWidgets import (
    QButtonGroup,
    QHBoxLayout,
    QLabel,
    QToolButton,
    QVBoxLayout,
    QWidget,
)

from fdstudio.ui.theme import (
    background_color,
    foreground_color,
    plot_colors,
    style_plot,
)

from . import edits
from .drawing import PairingDrawing
from .edits import PairingError, SegmentLayout
from .gestures import PairingGestures, PinDrag
from .items import NOTE_GROWS, NOTE_SHRINKS, PairingViewBox, box

__all__ = ["PairingView", "NOTE_SHRINKS", "NOTE_GROWS"]

#: While a drag elsewhere changes a key, the view redraws at most this often (ms).
DRAG_REDRAW_MS = 120

class PairingView(PairingGestures, QWidget):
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
        self._drag: PinDrag | None = None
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
        self.pair_button.toggled.connect(lambda on: self.set_tool("pair") if on else None)
        self.pin_button.toggled.connect(lambda on: self.set_tool("pin") if on else None)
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

