"""Keyboard and mouse events the curve editor takes before pyqtgraph sees them.

The filter asks the editor through :class:`FilteredEditor`, a protocol the curve editor
implements, so this module does not import the editor (which imports it).
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Protocol, cast

from PySide6.QtCore import QEvent, QObject, QPointF, Qt
from PySide6.QtGui import QKeyEvent, QMouseEvent

if TYPE_CHECKING:
    import numpy as np
    import pyqtgraph as pg

    from .gestures import GestureController

__all__ = ["EditorEventFilter", "FilteredEditor"]


class FilteredEditor(Protocol):
    """What :class:`EditorEventFilter` asks of the curve editor (a QObject: the filter's
    parent)."""

    gestures: GestureController
    selection: np.ndarray
    press_modifiers: Qt.KeyboardModifier
    plot_widget: pg.PlotWidget
    view_box: pg.ViewBox

    def next_contour(self, step: int = 1) -> bool: ...

    def cancel_gesture(self) -> bool: ...

    def clear_selection(self) -> None: ...

    def double_click(self, pos: QPointF) -> bool: ...


class EditorEventFilter(QObject):
    """Esc and right-click cancel a drag; a double-click on an edge inserts a vertex; Tab
    selects the next contour of a compound key."""

    def __init__(self, editor: FilteredEditor) -> None:
        super().__init__(cast(QObject, editor))  # the editor is a QObject (a QWidget)
        self.editor = editor

    def eventFilter(self, obj: QObject, ev: QEvent) -> bool:
        t = ev.type()
        editor = self.editor
        # each is read only under a test of t that says the event is of that class
        key = cast(QKeyEvent, ev)
        mouse = cast(QMouseEvent, ev)
        if (t == QEvent.Type.KeyPress and key.key() in (Qt.Key.Key_Tab, Qt.Key.Key_Backtab)
                and not editor.gestures.busy):
            # Tab walks the contours of a compound key, then moves the focus on
            back = (key.key() == Qt.Key.Key_Backtab
                    or bool(key.modifiers() & Qt.KeyboardModifier.ShiftModifier))
            return editor.next_contour(-1 if back else 1)
        if t == QEvent.Type.KeyPress and key.key() == Qt.Key.Key_Escape:
            if editor.cancel_gesture():
                return True
            if editor.selection.size:
                editor.clear_selection()
                return True
            return False
        if t == QEvent.Type.MouseButtonPress and mouse.button() == Qt.MouseButton.RightButton:
            return editor.cancel_gesture()
        if t == QEvent.Type.MouseButtonPress and mouse.button() == Qt.MouseButton.LeftButton:
            # a drag is decided by the keys held when the button went down
            editor.press_modifiers = mouse.modifiers()
            return False
        if (t == QEvent.Type.MouseButtonDblClick and mouse.button() == Qt.MouseButton.LeftButton
                and not editor.gestures.busy):
            scene_pos = editor.plot_widget.mapToScene(mouse.position().toPoint())
            return editor.double_click(editor.view_box.mapFromScene(scene_pos))
        return False
