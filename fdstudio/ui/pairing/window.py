"""Pairs and Pins in a window of its own (non-modal), following the current segment."""

from __future__ import annotations

from collections.abc import Callable

from PySide6.QtCore import Qt
from PySide6.QtGui import QKeySequence
from PySide6.QtWidgets import QToolBar, QVBoxLayout, QWidget

from .view import PairingView

__all__ = ["PairingWindow", "open_pairing_window", "SHORTCUT"]

#: The shortcut proposed for View ▸ Pairs and Pins… in the main window.
SHORTCUT = "Ctrl+Shift+P"


class PairingWindow(QWidget):
    """The :class:`PairingView` in a window, with Undo and Redo of the document.

    A child of ``parent`` (so it goes with the main window and stays on top of it), titled
    with the segment it shows ("Pairs and Pins — Key 1 → Key 2"); Ctrl+Z / Ctrl+Shift+Z
    work here too, on the document's undo stack.
    """

    def __init__(self, document, parent: QWidget | None = None) -> None:
        super().__init__(parent, Qt.WindowType.Window)
        self.document = document
        self.view = PairingView(document, self)
        bar = QToolBar()
        bar.setToolButtonStyle(Qt.ToolButtonStyle.ToolButtonTextOnly)
        stack = document.undo_stack
        self.undo_action = stack.createUndoAction(self, "Undo")
        self.undo_action.setShortcuts(QKeySequence.keyBindings(QKeySequence.StandardKey.Undo))
        self.redo_action = stack.createRedoAction(self, "Redo")
        redo = QKeySequence.keyBindings(QKeySequence.StandardKey.Redo)
        if QKeySequence("Ctrl+Shift+Z") not in redo:
            redo.append(QKeySequence("Ctrl+Shift+Z"))
        self.redo_action.setShortcuts(redo)
        for a in (self.undo_action, self.redo_action):
            a.setShortcutContext(Qt.ShortcutContext.WindowShortcut)
            self.addAction(a)
            bar.addAction(a)
        bar.addSeparator()
        fit = bar.addAction("Fit", self.view.fit)
        fit.setToolTip("Show both keys whole")
        lay = QVBoxLayout(self)
        lay.setContentsMargins(6, 4, 6, 6)
        lay.setSpacing(2)
        lay.addWidget(bar)
        lay.addWidget(self.view, 1)
        self.resize(900, 560)
        document.current_key_changed.connect(self._update_title)
        document.keys_changed.connect(self._update_title)
        document.document_reset.connect(self._update_title)
        self._update_title()

    def _update_title(self, *_args) -> None:
        name = self.document.segment_name(self.document.current_segment)
        self.setWindowTitle(f"FD Studio — Pairs and Pins: {name}")


def open_pairing_window(parent: QWidget, document,
                        on_message: Callable[[str], object] | None = None) -> PairingWindow:
    """Show the Pairs and Pins window of ``parent`` (made on first use, then raised).

    ``on_message`` (say the main window's status bar) gets the view's hints and refusals,
    connected once when the window is made.
    """
    win = parent.findChild(PairingWindow)
    if win is None or win.document is not document:
        win = PairingWindow(document, parent)
        if on_message is not None:
            win.view.status_message.connect(on_message)
    win.show()
    win.raise_()
    win.activateWindow()
    win.view.flush()
    return win
