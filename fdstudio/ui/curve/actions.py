"""The curve editor's actions: tools, shape operations, view toggles, presets.

A mixin of :class:`fdstudio.ui.curve.editor.CurveEditor`; the slots it connects are the
editor's methods, the lists are what the main window puts in its menus and toolbar.
"""

from __future__ import annotations

from collections.abc import Callable
from functools import partial
from typing import TYPE_CHECKING

from PySide6.QtCore import Qt
from PySide6.QtGui import QAction, QActionGroup, QKeySequence

from fdstudio.model.curve_commands import PRESET_LABELS

from ..actions import readable

if TYPE_CHECKING:
    from .host import EditorHost as _Host  # the editor's members, for mypy (see host.py)
else:
    _Host = object

__all__ = ["TOOLS", "EditorActions"]

#: The editor's tools: (name, menu text, shortcut, tooltip).
TOOLS = (
    ("vertex", "Edit &Vertices", "V",
     "Drag a vertex to move it; Shift-click or Shift-drag to select several; "
     "double-click an edge to insert a vertex; drag empty space to pan"),
    ("select", "&Select", "S",
     "Drag a box to select vertices (Shift adds); drag a selected vertex to move them all"),
    ("sketch", "S&ketch", "D",
     "Press, draw and release: the stroke becomes the shape, closed and resampled to N "
     "by arc length"),
    ("move", "&Move Shape", "M", "Drag anywhere to move the whole shape"),
    ("rotate", "&Rotate Shape", "R", "Drag around the centre to rotate the whole shape"),
    ("scale", "S&cale Shape", "Shift+S",
     "Drag away from or towards the centre to scale the whole shape"),
)


class EditorActions(_Host):
    """The QActions of the curve editor (built once, in :meth:`_make_actions`)."""

    def _action(self, text: str, slot: Callable[[], object], tip: str,
                shortcut: str | QKeySequence | QKeySequence.StandardKey | None = None,
                local: bool = True) -> QAction:
        a = QAction(text, self)
        a.setToolTip(tip)
        a.setStatusTip(tip)
        if shortcut is not None:
            a.setShortcut(QKeySequence(shortcut))
            if local:
                # only while the editor has focus: Space, arrows and letters stay free
                # for the spectrum and the timeline
                a.setShortcutContext(Qt.ShortcutContext.WidgetWithChildrenShortcut)
        a.triggered.connect(lambda _checked=False: slot())
        self.addAction(a)
        return a

    def _make_actions(self) -> None:
        self.tool_group = QActionGroup(self)
        self.tool_actions: dict[str, QAction] = {}
        for name, text, key, tip in TOOLS:
            a = self._action(text, partial(self.set_tool, name), tip, key)
            a.setCheckable(True)
            a.setData(name)
            self.tool_group.addAction(a)
            self.tool_actions[name] = a
        self.tool_actions[self.tool].setChecked(True)

        act = self._action
        self.reverse_action = act("Re&verse Direction", self.reverse_direction,
                                  "Run the shape the other way (its start vertex stays); on "
                                  "a shape of several contours, the selected contour (which "
                                  "turns an outer into a hole and a hole into an outer)")
        self.start_action = act("Set S&tart Vertex", self.set_start_vertex,
                                "Make the selected vertex the start vertex 0")
        self.resample_action = act("Resample to &N…", self.resample,
                                   "Bring the shape to N vertices by arc length or "
                                   "pseudo-vertices (points added along the longest edges, so "
                                   "the outline keeps its corners)")
        self.align_action = act("&Align to Other Shape", self.align_to_other,
                                "Run the same way as the other shape and start where it "
                                "matches it best (FFT start-point alignment)")
        self.swap_action = act("S&wap Start and End", self.swap_shapes,
                               "Exchange the start and end shapes")
        self.delete_action = act("&Delete Vertices", self.delete_selected,
                                 "Delete the selected vertices (a curve keeps at least 3)",
                                 QKeySequence.StandardKey.Delete)
        self.delete_action.setShortcuts([QKeySequence(QKeySequence.StandardKey.Delete),
                                         QKeySequence(Qt.Key.Key_Backspace)])
        self.select_all_action = act("Select &All Vertices", self.select_all,
                                     "Select every vertex of the shape",
                                     QKeySequence.StandardKey.SelectAll)
        self.clear_selection_action = act("Clear Selection", self.clear_selection,
                                          "Select no vertex")
        # contours of a compound key (issue 12 §3)
        self.add_contour_action = act(
            "Add &Contour", self.add_contour,
            "Add a contour to the shape being edited: a circle at the centre of the view, "
            "selected so a drag moves it (Make Hole cuts it out of the contour around it)")
        self.delete_contour_action = act(
            "Delete C&ontour", self.delete_contour,
            "Delete the selected contour and any holes inside it (a shape keeps at least "
            "one outer contour)", "Shift+Delete")
        self.reverse_contour_action = act(
            "Reverse Co&ntour", self.reverse_contour,
            "Run the selected contour the other way, keeping its start vertex; outer "
            "contours run counter-clockwise and holes clockwise, so this turns an outer into "
            "a hole or a hole into an outer")
        self.make_hole_action = act(
            "Make &Hole", self.make_hole,
            "Make the selected contour a hole: it runs clockwise and cuts its area out of "
            "the outer contour it lies in (it must lie inside one)")
        self.make_outer_action = act(
            "Make O&uter", self.make_outer,
            "Make the selected hole an outer contour: it runs counter-clockwise and is "
            "filled")
        self.preset_action_list = [
            act(readable(label), partial(self.apply_preset, spec),
                f"Replace the shape being edited by: {readable(label)} (undoable)")
            for spec, label in PRESET_LABELS.items()
        ]
        self.fit_action = act("&Fit to View", self.fit,
                              "Zoom so the shape being edited (and the ghost) is seen whole "
                              "(Ctrl+0)", "Ctrl+0", local=False)
        self.follow_action = act("F&ollow the Shape", lambda: None,
                                 "Zoom out again whenever an edit (a spectrum drag, an undo, "
                                 "a filter) takes the shape out of view", local=False)
        self.follow_action.setCheckable(True)
        self.follow_action.setChecked(True)
        self.grid_action = act("Show &Grid", lambda: None,
                               "Show a grid; dragged vertices snap to it", "Ctrl+G",
                               local=False)
        self.grid_action.setCheckable(True)
        self.grid_action.toggled.connect(lambda on: self.document.set_view(grid=on))
        self.ghost_action = act("Show G&host", lambda: None,
                                "Show the other shape, dashed, behind the one being edited",
                                "Ctrl+H", local=False)
        self.ghost_action.setCheckable(True)
        self.ghost_action.toggled.connect(lambda on: self.document.set_view(ghost=on))
        self._update_actions()

    def _separator(self) -> QAction:
        a = QAction(self)
        a.setSeparator(True)
        return a

    def menu_actions(self) -> list[QAction]:
        """The "Shape" menu."""
        return [*self.tool_actions.values(), self._separator(), self.reverse_action,
                self.start_action, self.resample_action, self.align_action,
                self.swap_action, self._separator(), *self.contour_actions(),
                self._separator(), self.select_all_action,
                self.clear_selection_action, self.delete_action]

    def contour_actions(self) -> list[QAction]:
        """Add, delete and reverse a contour, make it a hole or an outer."""
        return [self.add_contour_action, self.delete_contour_action,
                self.reverse_contour_action, self.make_hole_action, self.make_outer_action]

    def context_menu_actions(self) -> list[QAction]:
        """The editor's right-click menu."""
        return [self.delete_action, self.start_action, self._separator(),
                *self.contour_actions(), self._separator(), self.reverse_action,
                self.resample_action, self.align_action, self._separator(),
                self.select_all_action, self.fit_action]

    def toolbar_actions(self) -> list[QAction]:
        return [*self.tool_actions.values(), self._separator(), self.reverse_action,
                self.start_action, self.resample_action, self.align_action,
                self.swap_action]

    def view_actions(self) -> list[QAction]:
        """Entries for the window's "View" menu."""
        return [self.fit_action, self.follow_action, self.grid_action, self.ghost_action]

    def preset_actions(self) -> list[QAction]:
        """"New shape from preset" entries (they replace the shape being edited)."""
        return list(self.preset_action_list)

    def _update_actions(self) -> None:
        sel = self.selection.size
        self.delete_action.setEnabled(sel > 0)
        self.start_action.setEnabled(sel == 1 and int(self.selection[0]) != 0)
        self.clear_selection_action.setEnabled(sel > 0)
        several = self.contour_count() > 1
        hole = self.contour_is_hole()
        self.delete_contour_action.setEnabled(several)
        self.make_hole_action.setEnabled(several and not hole)
        self.make_outer_action.setEnabled(hole)
