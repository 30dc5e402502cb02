"""The pairing view's gestures: clicks of the pair and pin tools, pin drags, keys.

A mixin of :class:`fdstudio.ui.pairing.view.PairingView`, which draws and owns the state
these read and set: the current segment's layout ``lay`` (its contours, pairs and pins),
the ``tool``, the ``selected`` contour, the ``pending`` first point of a pin, the
``selected_pin`` and the pin ``_drag`` under way; every edit goes through the view's
``_push`` (one :class:`~fdstudio.model.key_commands.SetSegmentCommand`, or a sentence
saying why not).
"""

from __future__ import annotations

from collections.abc import Callable
from typing import TYPE_CHECKING, TypedDict

import numpy as np
from PySide6.QtCore import QPointF, Qt
from PySide6.QtWidgets import QMenu, QToolButton, QWidget

from fdstudio.core.pins import snap
from fdstudio.ui.theme import HIT_RADIUS_PX

from . import edits
from .items import NOTE_GROWS, NOTE_SHRINKS, PairingViewBox, Right, polygon

if TYPE_CHECKING:
    from fdstudio.model import Document
    from fdstudio.model.key_commands import SetSegmentCommand

    _MixinBase = QWidget  # the view it is mixed into: its Qt methods and super() calls
else:
    _MixinBase = object

__all__ = ["PairingGestures"]


class PinDrag(TypedDict):
    """A pin drag under way (``_drag``): the pin, which of its points, the outline it
    slides on, and where it is previewed (None before the first move)."""

    pin: int
    side: str
    contour: np.ndarray
    preview: complex | None


class PairingGestures(_MixinBase):
    """What a click, a drag or a key does in the pairing view (mixed into it)."""

    # the view's state these read and set (PairingView sets it in its __init__)
    document: Document
    lay: edits.SegmentLayout | None
    tool: str
    selected: tuple[str, int] | None
    pending: tuple[str, int, complex] | None
    selected_pin: int | None
    offset: complex
    divider: float
    _drag: PinDrag | None
    view_box: PairingViewBox
    clear_pins_button: QToolButton

    if TYPE_CHECKING:  # the view's methods these call
        def _draw(self) -> None: ...

        def _hint(self) -> None: ...

        def say(self, text: str, error: bool = False) -> None: ...

        def _push(self, build: Callable[[], SetSegmentCommand]) -> bool: ...

    def _pin_points(self) -> list[tuple[complex, complex]]:
        """Each pin's two points in the plot (the end one moved right), with a pin being
        dragged at its preview place."""
        assert self.lay is not None
        out = [(p.a, p.b + self.offset) for p in self.lay.pins]
        d = self._drag
        if d is not None and d["preview"] is not None:  # _drag_start sets every key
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

    # -- clicks: the pair and pin tools -------------------------------------------------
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

    # -- keys ---------------------------------------------------------------------------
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
