"""Mouse gestures of the curve editor, following pyqtgraph's drag protocol.

:class:`EditorViewBox` hands left-button drags and clicks to a :class:`GestureController`,
which decides at drag start what the drag is — a vertex drag, a box selection, a
freehand sketch, a move/rotate/scale of the whole shape — or declines it so the view
pans. A gesture previews through ``Document.preview_shape`` and pushes one command at
release; :meth:`GestureController.cancel` (Esc, right-click) restores the value at drag
start and pushes nothing (STYLE.md "A drag is one undo step").

The gestures ask the editor for what they need through :class:`GestureEditor`, a
protocol the curve editor implements: this module does not import the editor (which
imports it).
"""

from __future__ import annotations

import cmath
import math
from collections.abc import Callable
from typing import TYPE_CHECKING, Protocol

import numpy as np
import pyqtgraph as pg
from PySide6.QtCore import QPointF, QRectF, Qt, SignalInstance
from PySide6.QtGui import QPen
from PySide6.QtWidgets import QGraphicsRectItem, QMenu

from fdstudio import core
from fdstudio.model.curve_commands import (
    MoveShapeCommand,
    MoveVerticesCommand,
    RotateShapeCommand,
    ScaleShapeCommand,
    moved,
    similarity,
    sketched,
)

from ..theme import foreground_color, shape_color

if TYPE_CHECKING:
    from fdstudio.model import Document
    from fdstudio.model.keyframes import Key

__all__ = ["EditorViewBox", "GestureController", "GestureEditor", "BoxSelect", "Sketch",
           "ShapeTransform", "VertexDrag", "make_box_item", "make_stroke_item"]


class GestureEditor(Protocol):
    """What the gestures, their controller and the ViewBox ask of the curve editor
    (:class:`fdstudio.ui.curve.editor.CurveEditor` is one)."""

    document: Document
    selection: np.ndarray
    press_modifiers: Qt.KeyboardModifier
    box_item: QGraphicsRectItem
    stroke_item: pg.PlotCurveItem
    status_message: SignalInstance

    @property
    def contour(self) -> int: ...

    def snap(self, p: complex) -> complex: ...

    def snap_delta(self, d: complex) -> complex: ...

    def set_selection(self, indices) -> None: ...

    def contour_range(self) -> tuple[int, int]: ...

    def contour_is_hole(self) -> bool: ...

    def _contour_name(self, j: int | None = None) -> str: ...

    def _push_key(self, build: Callable[[Key], Key], text: str) -> bool: ...

    def _push_contour(self, j: int, z: np.ndarray, text: str) -> bool: ...

    def _contour_label(self, j: int | None = None) -> str | None: ...

    def begin_gesture(self, pos: QPointF, p: complex, modifiers) -> _Gesture | None: ...

    def click(self, pos: QPointF, modifiers) -> None: ...

    def context_menu(self, pos: QPointF, screen_pos) -> QMenu: ...


def _c(p: QPointF) -> complex:
    return complex(p.x(), p.y())


# -- gestures -----------------------------------------------------------------------------
class _Gesture:
    """One drag from press to release (or cancel)."""

    def __init__(self, editor: GestureEditor, p0: complex) -> None:
        self.editor = editor
        self.document = editor.document
        self.which = editor.document.active
        self.start = np.array(editor.document.shape(self.which))
        self.p0 = p0

    def update(self, p: complex) -> None:  # pragma: no cover - overridden
        pass

    def finish(self, p: complex) -> None:
        self.update(p)

    def cancel(self) -> None:
        self.document.preview_shape(self.which, self.start)

    def _preview(self, z: np.ndarray) -> None:
        self.document.preview_shape(self.which, z)


class VertexDrag(_Gesture):
    """Move one vertex, or every selected vertex, by the pointer's offset."""

    def __init__(self, editor: GestureEditor, p0: complex, indices: np.ndarray, grab: int) -> None:
        super().__init__(editor, p0)
        self.indices = indices
        self.grab = grab

    def _delta(self, p: complex) -> complex:
        target = self.editor.snap(self.start[self.grab] + (p - self.p0))
        return target - self.start[self.grab]

    def update(self, p: complex) -> None:
        delta = self._delta(p)
        self._preview(moved(self.start, self.indices, delta))
        v = self.start[self.grab] + delta
        what = "vertex" if self.indices.size == 1 else f"{self.indices.size} vertices"
        self.editor.status_message.emit(
            f"Moving {what}: vertex {self.grab} at x {v.real:.4g}, y {v.imag:.4g} "
            f"(Esc or right-click cancels)")

    def finish(self, p: complex) -> None:
        delta = self._delta(p)
        if delta == 0:
            self.cancel()
            return
        self.document.undo_stack.push(MoveVerticesCommand(
            self.document, self.which, self.indices, delta, old=self.start))
        self.editor.status_message.emit("")


class ShapeTransform(_Gesture):
    """Move, rotate or scale the whole shape about its centroid c(0)."""

    def __init__(self, editor: GestureEditor, p0: complex, kind: str) -> None:
        super().__init__(editor, p0)
        self.kind = kind
        self.pivot = complex(np.mean(self.start))

    def _params(self, p: complex) -> tuple[complex, complex]:
        """(factor, offset) of the similarity for pointer position ``p``."""
        if self.kind == "move":
            return 1.0, self.editor.snap_delta(p - self.p0)
        v0, v = self.p0 - self.pivot, p - self.pivot
        if abs(v0) < 1e-12 or abs(v) < 1e-12:
            return 1.0, 0.0
        if self.kind == "rotate":
            return cmath.exp(1j * cmath.phase(v / v0)), 0.0
        return min(max(abs(v) / abs(v0), 1e-3), 1e3), 0.0

    def update(self, p: complex) -> None:
        factor, offset = self._params(p)
        self._preview(similarity(self.start, factor, offset, self.pivot))
        if self.kind == "move":
            text = f"Moving the shape by ({offset.real:.4g}, {offset.imag:.4g})"
        elif self.kind == "rotate":
            text = f"Rotating the shape by {math.degrees(cmath.phase(factor)):.1f}°"
        else:
            text = f"Scaling the shape by {abs(factor):.3g}×"
        self.editor.status_message.emit(text + " (Esc or right-click cancels)")

    def finish(self, p: complex) -> None:
        factor, offset = self._params(p)
        doc, which, old = self.document, self.which, self.start
        if factor == 1 and offset == 0:
            self.cancel()
            return
        cmd: MoveShapeCommand | RotateShapeCommand | ScaleShapeCommand
        if self.kind == "move":
            cmd = MoveShapeCommand(doc, which, offset, old=old)
        elif self.kind == "rotate":
            cmd = RotateShapeCommand(doc, which, math.degrees(cmath.phase(factor)),
                                     pivot=self.pivot, old=old)
        else:
            cmd = ScaleShapeCommand(doc, which, abs(factor), pivot=self.pivot, old=old)
        doc.undo_stack.push(cmd)
        self.editor.status_message.emit("")


class BoxSelect(_Gesture):
    """Drag a rectangle; the vertices inside become the selection (added with Shift)."""

    def __init__(self, editor: GestureEditor, p0: complex, add: bool) -> None:
        super().__init__(editor, p0)
        self.add = add
        self.box = editor.box_item
        self.box.setRect(QRectF(p0.real, p0.imag, 0, 0))
        self.box.show()

    def _rect(self, p: complex) -> QRectF:
        return QRectF(QPointF(self.p0.real, self.p0.imag), QPointF(p.real, p.imag)).normalized()

    def update(self, p: complex) -> None:
        self.box.setRect(self._rect(p))

    def finish(self, p: complex) -> None:
        r = self._rect(p)
        self.box.hide()
        z = self.start
        inside = np.flatnonzero((z.real >= r.left()) & (z.real <= r.right())
                                & (z.imag >= r.top()) & (z.imag <= r.bottom()))
        if self.add:
            inside = np.union1d(self.editor.selection, inside)
        self.editor.set_selection(inside)

    def cancel(self) -> None:
        self.box.hide()


class Sketch(_Gesture):
    """Freehand: the stroke from press to release becomes the shape (closed, N by arc length)."""

    def __init__(self, editor: GestureEditor, p0: complex) -> None:
        super().__init__(editor, p0)
        self.points = [p0]
        self.stroke = editor.stroke_item
        self.stroke.setData([p0.real], [p0.imag])
        self.stroke.show()

    def update(self, p: complex) -> None:
        if p != self.points[-1]:
            self.points.append(p)
            z = np.asarray(self.points)
            self.stroke.setData(z.real, z.imag)
        self.editor.status_message.emit(
            f"Sketching: {len(self.points)} points; release to close the curve (Esc cancels)")

    def finish(self, p: complex) -> None:
        self.update(p)
        self.stroke.hide()
        self._finish_contour()

    def _finish_contour(self) -> None:
        """The stroke becomes the selected contour (as many vertices, its role kept; a
        single outline: the shape), as every vertex tool acts on that contour: the whole
        key's vertices cut at its old contours' lengths made three arcs of one stroke."""
        ed = self.editor
        j = ed.contour
        lo, hi = ed.contour_range()
        label = ed._contour_label(j)
        try:
            z = sketched(self.points, hi - lo)
        except core.CurveError as exc:
            ed.status_message.emit(f"Sketch ignored: {exc}")
            return
        if not ed._push_contour(j, z, f"Sketch {label or 'shape'}"):
            return
        ed.set_selection(np.zeros(0, dtype=np.int64))
        if label:
            kind = "a hole" if ed.contour_is_hole() else "an outer"
            ed.status_message.emit(f"Sketched {label}: a closed curve of {hi - lo} vertices, "
                                   f"still {kind} — Ctrl+Z undoes it")
        else:
            ed.status_message.emit(f"Sketched a closed curve of {hi - lo} vertices")

    def cancel(self) -> None:
        self.stroke.hide()


# -- the controller and the ViewBox -------------------------------------------------------
class GestureController:
    """Turns pyqtgraph drag and click events into gestures of the curve editor."""

    def __init__(self, editor: GestureEditor) -> None:
        self.editor = editor
        self.gesture: _Gesture | None = None
        self._swallow = False  # a cancelled drag eats its remaining events

    @property
    def busy(self) -> bool:
        return self.gesture is not None

    def drag_event(self, ev, vb: pg.ViewBox) -> bool:
        """Handle one MouseDragEvent; False lets the ViewBox pan."""
        if ev.isStart():
            self._swallow = False
            modifiers = ev.modifiers() | self.editor.press_modifiers
            self.gesture = self.editor.begin_gesture(
                ev.buttonDownPos(), _c(vb.mapToView(ev.buttonDownPos())), modifiers)
            if self.gesture is None:
                return False
            self.editor.document.begin_preview(self.gesture.which)
        if self.gesture is None:
            if ev.isFinish():
                swallow, self._swallow = self._swallow, False
                return swallow
            return self._swallow
        p = _c(vb.mapToView(ev.pos()))
        if ev.isFinish():
            gesture, self.gesture = self.gesture, None
            # the drag is over before its command: the command's change is shown at once
            self.editor.document.end_preview(gesture.which)
            gesture.finish(p)
        else:
            self.gesture.update(p)
        return True

    def cancel(self) -> bool:
        """Abandon the gesture under way (restoring the shape); True if there was one."""
        if self.gesture is None:
            return False
        gesture, self.gesture = self.gesture, None
        self._swallow = True
        gesture.cancel()
        self.editor.document.end_preview(gesture.which)
        self.editor.status_message.emit("Cancelled")
        return True

    def abandon(self) -> None:
        """Forget the gesture without restoring (the document was replaced under it)."""
        if self.gesture is not None:
            gesture, self.gesture = self.gesture, None
            self._swallow = True
            if isinstance(gesture, BoxSelect | Sketch):
                gesture.cancel()
            self.editor.document.end_preview(gesture.which)


class EditorViewBox(pg.ViewBox):
    """A ViewBox that offers left drags and clicks to the curve editor's gestures first."""

    def __init__(self, **kwargs) -> None:
        super().__init__(**kwargs)
        self.controller: GestureController | None = None

    def mouseDragEvent(self, ev, axis=None):
        if (self.controller is not None and axis is None
                and ev.button() == Qt.MouseButton.LeftButton
                and self.controller.drag_event(ev, self)):
            ev.accept()
            return
        super().mouseDragEvent(ev, axis)

    def mouseClickEvent(self, ev):
        if (self.controller is not None and ev.button() == Qt.MouseButton.LeftButton):
            ev.accept()
            if not ev.double():  # double-clicks arrive through the editor's event filter
                self.controller.editor.click(ev.pos(), ev.modifiers())
            return
        if (self.controller is not None and ev.button() == Qt.MouseButton.RightButton
                and not self.controller.busy):
            # a right click (a right drag still zooms): the editor's context menu
            ev.accept()
            self.controller.editor.context_menu(ev.pos(), ev.screenPos().toPoint())
            return
        super().mouseClickEvent(ev)


def make_box_item(vb: pg.ViewBox) -> QGraphicsRectItem:
    """The rubber band of box selection, in data coordinates."""
    box = QGraphicsRectItem(0, 0, 0, 0)
    pen = QPen(foreground_color(200))
    pen.setCosmetic(True)
    pen.setStyle(Qt.PenStyle.DashLine)
    box.setPen(pen)
    box.setBrush(foreground_color(30))
    box.setZValue(100)
    box.hide()
    vb.addItem(box, ignoreBounds=True)
    return box


def make_stroke_item(vb: pg.ViewBox, which: str) -> pg.PlotCurveItem:
    """The freehand stroke being drawn."""
    pen = QPen(shape_color(which))
    pen.setWidthF(2)
    pen.setCosmetic(True)
    stroke = pg.PlotCurveItem(pen=pen, skipFiniteCheck=True)
    stroke.setZValue(100)
    stroke.hide()
    vb.addItem(stroke, ignoreBounds=True)
    return stroke
