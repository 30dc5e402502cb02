"""The curve editor pane: the shape being edited with its handles, the other one ghosted.

Built as ``CurveEditor(document)``; it redraws from the Document's signals and changes
the document only by pushing commands (:mod:`fdstudio.model.curve_commands`) or by
previewing during a drag. It never references another pane; overlays add their items
to :attr:`CurveEditor.plot_item`.

Contours (issue 12 §3; a single outline is contour 1 of 1): every contour is drawn, and a
key of several filled with its holes empty; one contour is selected (a click on its
vertices, Tab / Shift+Tab) and has the handles, and the vertex tools act on it:
selection, box selection and drags stay inside it; "make start vertex" rolls the selected
contour only, and insert, delete, resample and align change the selected contour only,
each one undo step (see :meth:`~fdstudio.ui.curve.edits.CurveEdits._push_contour`). The
contour actions add a contour (a circle at the centre of the view), delete one (with the
holes inside it), and make it a hole or an outer. A key of several contours keeps the normal form of
:class:`fdstudio.core.Shape` (outer contours counter-clockwise, holes clockwise;
docs/math.md §14), so there "reverse" runs the selected contour the other way, which is the
same as flipping its role (an outer becomes a hole, a hole an outer); a single outline is
kept as drawn, and "reverse" runs it the other way.
In an animation of more keys, the keys before and after the current pair are ghosted
too (:class:`~fdstudio.ui.curve.ghosts.NeighbourKeys`).

This module is the view: the selection, the selected contour, the zoom, the redraws and
where a gesture starts. The edits are :mod:`fdstudio.ui.curve.edits`, the actions
:mod:`fdstudio.ui.curve.actions`, the drags :mod:`fdstudio.ui.curve.gestures`, the
graphics of a shape :mod:`fdstudio.ui.curve.graphics`.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np
import pyqtgraph as pg
from PySide6.QtCore import QEvent, QPointF, Qt, QTimer, Signal
from PySide6.QtGui import QPen
from PySide6.QtWidgets import QGraphicsView, QMenu, QVBoxLayout, QWidget

from fdstudio.model import SHAPES, Document
from fdstudio.model.document import other

from ..theme import HIT_RADIUS_PX, background_color, foreground_color
from .actions import TOOLS, EditorActions
from .edits import CurveEdits
from .events import EditorEventFilter
from .gestures import (
    BoxSelect,
    EditorViewBox,
    GestureController,
    ShapeTransform,
    Sketch,
    VertexDrag,
    make_box_item,
    make_stroke_item,
)
from .ghosts import NeighbourKeys
from .graphics import ShapeGraphics
from .hit_tests import nearest_vertex
from .items import Markers

if TYPE_CHECKING:
    from .gestures import _Gesture

__all__ = ["CurveEditor", "TOOLS"]


class CurveEditor(CurveEdits, EditorActions, QWidget):
    """Edit the active shape with the mouse; see the other shape as a ghost.

    Signals
    -------
    status_message(str) : a sentence for the status bar (hovered vertex, refusals,
        progress of a drag); "" clears it.
    cursor_moved(x, y) : the pointer's data coordinates.
    contour_changed(j) : the selected contour of the shape being edited is now j (a click
        on another contour's vertex, Tab, an added or deleted contour, another shape or
        document); the spectrum editor's contour picker follows it, and
        :meth:`set_contour` follows the picker, so the two show one contour.
    """

    status_message = Signal(str)
    cursor_moved = Signal(float, float)
    contour_changed = Signal(int)

    def __init__(self, document: Document, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.document = document
        self.selection = np.zeros(0, dtype=np.int64)
        self.tool = "vertex"
        self.press_modifiers = Qt.KeyboardModifier.NoModifier
        self._hover: int | None = None
        self._menu: QMenu | None = None

        self.view_box = EditorViewBox()
        self.plot_widget = pg.PlotWidget(viewBox=self.view_box)
        # a solid background is one fill; pyqtgraph's background cache blits a pixmap
        # instead, which Qt's raster engine splits over its thread pool and waits for
        # (slower per repaint, and much slower when the cores are busy)
        self.plot_widget.setCacheMode(QGraphicsView.CacheModeFlag.CacheNone)
        # one bounding rectangle a repaint: pyqtgraph repaints the exact union of the
        # changed items' rectangles, which differ by a few pixels of pen and symbol
        # padding during a drag, and Qt's raster engine clips every stroke and fill to
        # that ragged region span by span (2 of a 6.4 ms step on a 50-contour key of
        # 10 000 vertices, benchmarks/bench_ui_curve.py); a rectangle paints a few pixels
        # more and clips cheaply
        self.plot_widget.setViewportUpdateMode(
            QGraphicsView.ViewportUpdateMode.BoundingRectViewportUpdate)
        self.plot_widget.setFocusPolicy(Qt.FocusPolicy.StrongFocus)
        self.plot_widget.setToolTip("")
        self.plot_item: pg.PlotItem = self.plot_widget.getPlotItem()
        self.plot_item.setAspectLocked(True, ratio=1.0)
        self.plot_item.setMenuEnabled(False)
        self.plot_item.hideButtons()
        self.view_box.disableAutoRange()
        self.legend = self.plot_item.addLegend(offset=(10, 10))

        self.shapes = {w: ShapeGraphics(self.plot_item, w) for w in SHAPES}
        self.neighbours = NeighbourKeys(self.plot_item, document)
        self.hover_item = Markers(pxMode=True, symbol="o", size=17)
        self.hover_item.setZValue(50)
        self.plot_item.addItem(self.hover_item, ignoreBounds=True)
        self.box_item = make_box_item(self.view_box)
        self.stroke_item = make_stroke_item(self.view_box, document.active)
        self.gestures = GestureController(self)
        self.view_box.controller = self.gestures

        layout = QVBoxLayout(self)
        layout.setContentsMargins(0, 0, 0, 0)
        layout.addWidget(self.plot_widget)

        self._make_actions()
        self._filter = EditorEventFilter(self)
        self.plot_widget.viewport().installEventFilter(self._filter)
        self.plot_widget.installEventFilter(self._filter)
        self.plot_widget.scene().sigMouseMoved.connect(self._on_mouse_moved)

        document.shape_changed.connect(self._on_shape_changed)
        document.active_changed.connect(self._on_active_changed)
        document.view_changed.connect(self._on_view_changed)
        document.document_reset.connect(self._on_document_reset)
        document.preview_started.connect(self._on_preview_started)
        document.preview_ended.connect(self._on_preview_ended)
        # after an edit the shape may have left the view: look once the edit is over
        self._follow: QTimer = QTimer(self)
        self._follow.setSingleShot(True)
        self._follow.setInterval(0)
        self._follow.timeout.connect(self.follow)
        self._restyle()
        self._on_active_changed(document.active)
        self._on_view_changed()
        self.fit()

    # -- state ---------------------------------------------------------------------
    @property
    def which(self) -> str:
        return self.document.active

    def set_tool(self, name: str) -> None:
        """Choose the tool the left button uses (see :data:`TOOLS`)."""
        if name not in self.tool_actions:
            raise ValueError(f"unknown tool {name!r}")
        self.gestures.cancel()
        self.tool = name
        action = self.tool_actions[name]
        if not action.isChecked():
            action.setChecked(True)
        self.status_message.emit(action.toolTip())

    def set_selection(self, indices) -> None:
        """Select vertices of the active shape (not an edit: nothing is pushed): only those
        of the selected contour (all of a single outline)."""
        lo, hi = self.contour_range()
        idx = np.unique(np.asarray(indices, dtype=np.int64))
        self.selection = idx[(idx >= lo) & (idx < hi)]
        self.shapes[self.which].set_selection(self.selection)
        self._update_actions()

    def select_all(self) -> None:
        lo, hi = self.contour_range()
        self.set_selection(np.arange(lo, hi))

    # -- contours (a single outline: contour 0 of 1) --------------------------------
    def layout(self, which: str | None = None) -> tuple[tuple[int, ...], tuple[bool, ...]]:  # type: ignore[override]  # hides QWidget.layout() by design (a public name, kept)
        """(offsets, holes) of ``which`` (default the active shape)."""
        key = self.document.key(self.document.key_index(which))
        return key.offsets, key.holes

    def contour_count(self) -> int:
        return len(self.layout()[1])

    @property
    def contour(self) -> int:
        """The selected contour of the shape being edited (0 for a single outline)."""
        return self.shapes[self.which].contour

    def contour_range(self) -> tuple[int, int]:
        """(first, last + 1) vertex index of the selected contour."""
        offsets, _ = self.layout()
        j = min(self.contour, len(offsets) - 2)
        return int(offsets[j]), int(offsets[j + 1])

    def contour_of(self, i: int) -> int:
        """The contour vertex i belongs to."""
        offsets, _ = self.layout()
        return int(np.searchsorted(np.asarray(offsets), int(i), side="right") - 1)

    def set_contour(self, j: int) -> None:
        """Select contour j of the shape being edited: the vertex tools act on it."""
        offsets, holes = self.layout()
        j = int(min(max(j, 0), len(holes) - 1))
        if j == self.contour:
            return
        self.shapes[self.which].set_contour(j)
        self.set_selection(self.selection)  # what was selected elsewhere is dropped
        self._update_actions()  # Make Hole / Make Outer follow the contour's kind
        self._emit_contour()
        kind = "a hole" if holes[j] else "an outer contour"
        self.status_message.emit(
            f"Contour {j + 1} of {len(holes)} ({kind}, {offsets[j + 1] - offsets[j]} "
            f"vertices): the vertex tools act on it — Tab for the next")

    def next_contour(self, step: int = 1) -> bool:
        """Tab / Shift+Tab: select the next (previous) contour; False past the last (first)
        one, so Tab then moves the focus on as usual."""
        j = self.contour + (1 if step > 0 else -1)
        if not 0 <= j < self.contour_count():
            return False
        self.set_contour(j)
        return True

    def contour_is_hole(self) -> bool:
        """Whether the selected contour is a hole."""
        _, holes = self.layout()
        return bool(holes[min(self.contour, len(holes) - 1)])

    def _contour_name(self, j: int | None = None) -> str:
        j = self.contour if j is None else j
        return f"contour {j + 1}" if self.contour_count() > 1 else "the contour"

    def clear_selection(self) -> None:
        self.set_selection(np.zeros(0, dtype=np.int64))

    def grid_shown(self) -> bool:
        return self.document.view.grid

    def ghost_shown(self) -> bool:
        return self.document.view.ghost

    # -- snapping ------------------------------------------------------------------
    def grid_steps(self) -> tuple[float, float]:
        """The spacing of the finest grid lines drawn now (x, y), from the axes' ticks."""
        (x0, x1), (y0, y1) = self.view_box.viewRange()
        steps = []
        for name, lo, hi, size in (("bottom", x0, x1, self.view_box.width()),
                                   ("left", y0, y1, self.view_box.height())):
            levels = self.plot_item.getAxis(name).tickSpacing(lo, hi, max(size, 1.0))
            steps.append(float(levels[min(1, len(levels) - 1)][0]))
        return steps[0], steps[1]

    def snap(self, p: complex) -> complex:
        """``p`` on the nearest grid crossing when the grid is shown."""
        if not self.grid_shown():
            return p
        sx, sy = self.grid_steps()
        return complex(round(p.real / sx) * sx, round(p.imag / sy) * sy)

    def snap_delta(self, d: complex) -> complex:
        """An offset in whole grid steps when the grid is shown."""
        return self.snap(d)

    # -- hit tests -----------------------------------------------------------------
    def vertex_at(self, pos: QPointF) -> int | None:
        """The active shape's vertex under ``pos`` (ViewBox pixels), or None.

        Where contours lie within a few pixels of each other (a contour just added at the
        centre of the view, on the B's crossbar), a selected vertex under the pointer
        comes first, then one of the selected contour, then any: a drag of the selection
        moves it, and does not pull one vertex of the contour beneath."""
        z = np.asarray(self.document.shape())
        t = self.view_box.childTransform()
        sel = self.selection[(self.selection >= 0) & (self.selection < z.size)]
        if sel.size:
            i = nearest_vertex(z[sel], t, pos, HIT_RADIUS_PX)
            if i is not None:
                return int(sel[i])
        lo, hi = self.contour_range()
        if hi - lo < z.size:  # the selected contour first, then any
            i = nearest_vertex(z[lo:hi], t, pos, HIT_RADIUS_PX)
            if i is not None:
                return lo + i
        return nearest_vertex(z, t, pos, HIT_RADIUS_PX)

    def data_to_local(self, x: float, y: float) -> QPointF:
        return self.view_box.mapFromView(QPointF(x, y))

    # -- gestures (called by the controller and the event filter) -------------------
    def begin_gesture(self, pos: QPointF, p: complex, modifiers) -> _Gesture | None:
        """What a left drag starting at ``pos`` does; None lets the view pan."""
        if self.tool == "sketch":
            return Sketch(self, p)
        if self.tool in ("move", "rotate", "scale"):
            return ShapeTransform(self, p, self.tool)
        add = bool(modifiers & (Qt.KeyboardModifier.ShiftModifier
                                | Qt.KeyboardModifier.ControlModifier))
        i = self.vertex_at(pos)
        if i is not None:
            if self.contour_of(i) != self.contour:
                self.set_contour(self.contour_of(i))  # a vertex of another contour
            if i in self.selection:
                indices = self.selection
            elif add:
                indices = np.union1d(self.selection, [i])
            else:
                indices = np.array([i])
            self.set_selection(indices)
            return VertexDrag(self, p, self.selection.copy(), i)
        if self.tool == "select" or add:
            return BoxSelect(self, p, add)
        return None

    def click(self, pos: QPointF, modifiers) -> None:
        """A left click: select the vertex under the pointer (Shift/Ctrl toggles)."""
        if self.tool not in ("vertex", "select"):
            return
        toggle = bool(modifiers & (Qt.KeyboardModifier.ShiftModifier
                                   | Qt.KeyboardModifier.ControlModifier))
        i = self.vertex_at(pos)
        if i is None:
            if not toggle:
                self.clear_selection()
            return
        if self.contour_of(i) != self.contour:
            self.set_contour(self.contour_of(i))
            toggle = False
        if toggle:
            sel = (np.setdiff1d(self.selection, [i]) if i in self.selection
                   else np.union1d(self.selection, [i]))
            self.set_selection(sel)
        else:
            self.set_selection([i])

    def cancel_gesture(self) -> bool:
        """Esc / right-click during a drag: restore and push nothing."""
        return self.gestures.cancel()

    def context_menu(self, pos: QPointF, screen_pos) -> QMenu:
        """The right-click menu (a right click on a vertex of another contour selects
        that contour first). Returns the menu, shown at ``screen_pos``."""
        i = self.vertex_at(pos)
        if i is not None and self.contour_of(i) != self.contour:
            self.set_contour(self.contour_of(i))
        if self._menu is None:  # built once: its actions enable themselves as things change
            self._menu = QMenu(self)
            self._menu.setToolTipsVisible(True)
            for a in self.context_menu_actions():
                self._menu.addAction(a)
        self._menu.popup(screen_pos)
        return self._menu

    # -- view ----------------------------------------------------------------------
    def fit(self) -> None:
        """Show the shape being edited (and the ghost, when shown) whole."""
        zs = [np.asarray(self.document.shape())]
        if self.ghost_shown():
            zs.append(np.asarray(self.document.shape(other(self.which))))
        z = np.concatenate(zs)
        x0, x1 = float(z.real.min()), float(z.real.max())
        y0, y1 = float(z.imag.min()), float(z.imag.max())
        pad = 0.06 * max(x1 - x0, y1 - y0, 1e-9)
        self.view_box.setRange(xRange=(x0 - pad, x1 + pad), yRange=(y0 - pad, y1 + pad),
                               padding=0)

    def shape_in_view(self) -> bool:
        """Whether the shape being edited lies wholly inside the visible range."""
        z = np.asarray(self.document.shape())
        (x0, x1), (y0, y1) = self.view_box.viewRange()
        return bool(z.size == 0 or (z.real.min() >= x0 and z.real.max() <= x1
                                    and z.imag.min() >= y0 and z.imag.max() <= y1))

    def follow(self) -> None:
        """Refit when View ▸ Follow the Shape is on and an edit took the shape out of view
        (never during a drag: the view holds still under the mouse)."""
        if (self.follow_action.isChecked() and not self.document.previewing
                and not self.shape_in_view()):
            self.fit()

    def store_view(self) -> None:
        """Save the visible range into the document's view state (before a save)."""
        (x0, x1), (y0, y1) = self.view_box.viewRange()
        if x1 > x0 and y1 > y0 and np.isfinite([x0, x1, y0, y1]).all():
            self.document.set_view(curve_range=((float(x0), float(x1)), (float(y0), float(y1))))

    def _restore_range(self) -> None:
        r = self.document.view.curve_range
        if r is None:  # no range saved
            self.fit()
            return
        try:
            (x0, x1), (y0, y1) = r
            if not all(np.isfinite([x0, x1, y0, y1])) or x1 <= x0 or y1 <= y0:
                raise ValueError
        except (TypeError, ValueError):
            self.fit()
            return
        self.view_box.setRange(xRange=(x0, x1), yRange=(y0, y1), padding=0)

    def _restyle(self) -> None:
        self.plot_widget.setBackground(background_color())
        for name in ("left", "bottom"):
            axis = self.plot_item.getAxis(name)
            axis.setPen(foreground_color(110))
            axis.setTextPen(foreground_color(200))
        self.legend.setLabelTextColor(foreground_color())
        pen = QPen(foreground_color(220))
        pen.setWidthF(1.5)
        pen.setCosmetic(True)
        self.hover_item.setPen(pen)
        self.hover_item.setBrush(None)
        for g in self.shapes.values():
            g.restyle()

    def changeEvent(self, ev: QEvent) -> None:
        if ev.type() == QEvent.Type.PaletteChange:
            self._restyle()
        super().changeEvent(ev)

    # -- document → view -----------------------------------------------------------
    def _on_shape_changed(self, which: str) -> None:
        self.shapes[which].set_shape(np.asarray(self.document.shape(which)),
                                     self.layout(which))
        if which == self.which:
            if not self.document.previewing:
                self._follow.start()
            lo, hi = self.contour_range()
            if self.selection.size and (self.selection[-1] >= hi or self.selection[0] < lo):
                self.selection = self.selection[(self.selection >= lo) & (self.selection < hi)]
                self._update_actions()
            self.shapes[which].set_selection(self.selection)
            self._update_actions()  # the contours may be others (added, deleted, a hole)
            if self._hover is not None:
                self._set_hover(None)
            self._emit_contour()  # clamped when the key lost contours (undo of an add)

    def _on_preview_started(self, which: str) -> None:
        self.shapes[which].set_editing(True)

    def _on_preview_ended(self, which: str) -> None:
        self.shapes[which].set_editing(False)
        self._follow.start()

    def _on_active_changed(self, which: str) -> None:
        self.gestures.abandon()
        for w, g in self.shapes.items():
            g.set_active(w == which)
            g.set_shape(np.asarray(self.document.shape(w)), self.layout(w))
        self.selection = np.zeros(0, dtype=np.int64)
        for g in self.shapes.values():
            g.set_selection(self.selection)
        self.stroke_item.setPen(self.shapes[which].curve.opts["pen"])
        self._update_actions()
        self._update_ghost()
        self._update_legend()
        self._emit_contour()

    def _emit_contour(self) -> None:
        """Say the selected contour if it is not the one last said (another shape or key
        shown, a contour added or deleted)."""
        j = self.contour
        if j != getattr(self, "_said_contour", None):
            self._said_contour = j
            self.contour_changed.emit(j)

    def _on_view_changed(self, _name: str = "") -> None:
        grid = self.grid_shown()
        self.plot_item.showGrid(x=grid, y=grid, alpha=0.25)
        for a, on in ((self.grid_action, grid), (self.ghost_action, self.ghost_shown())):
            a.blockSignals(True)
            a.setChecked(on)
            a.blockSignals(False)
        self._update_ghost()

    def _on_document_reset(self) -> None:
        self.gestures.abandon()
        # a new or opened document shows each key's first outer contour, as the spectrum
        # editor does (a "B" whose holes come first opens on its outline)
        for w, g in self.shapes.items():
            _, holes = self.layout(w)
            g.set_contour(next((j for j, h in enumerate(holes) if not h), 0))
        self._on_active_changed(self.document.active)
        self._on_view_changed()
        self._restore_range()

    def _update_ghost(self) -> None:
        self.shapes[other(self.which)].set_visible(self.ghost_shown())
        self.shapes[self.which].set_visible(True)
        self.neighbours.set_shown(self.ghost_shown())

    def _update_legend(self) -> None:
        self.legend.clear()
        for w in SHAPES:
            role = "editing" if w == self.which else "ghost"
            self.legend.addItem(self.shapes[w].curve, f"{w} shape ({role})")

    # -- hover ---------------------------------------------------------------------
    def _set_hover(self, i: int | None) -> None:
        self._hover = i
        if i is None:
            self.hover_item.setData([], [])
        else:
            v = self.document.shape()[i]
            self.hover_item.setData([v.real], [v.imag])

    def _on_mouse_moved(self, scene_pos: QPointF) -> None:
        vb = self.view_box
        if not vb.sceneBoundingRect().contains(scene_pos):
            if self._hover is not None:
                self._set_hover(None)
                self.status_message.emit("")
            return
        p = vb.mapSceneToView(scene_pos)
        self.cursor_moved.emit(p.x(), p.y())
        if self.gestures.busy:
            return
        i = self.vertex_at(vb.mapFromScene(scene_pos))
        if i == self._hover:
            return
        self._set_hover(i)
        if i is None:
            self.status_message.emit("")
            return
        v = self.document.shape()[i]
        j = self.contour_of(i)
        offsets, holes = self.layout()
        k, n = i - offsets[j], offsets[j + 1] - offsets[j]
        if len(holes) > 1:  # which contour, and its role, is worth saying
            where = f" of contour {j + 1} ({'a hole' if holes[j] else 'an outer'})"
            start, hint = " (its start vertex)", "right-click for the contour menu"
        else:
            where, start, hint = "", " (the start vertex)", "Shift-click to add to the selection"
        self.status_message.emit(
            f"Vertex {k} of {n}{where}{start if k == 0 else ''}: x {v.real:.4g}, "
            f"y {v.imag:.4g} — drag to move, {hint}")
