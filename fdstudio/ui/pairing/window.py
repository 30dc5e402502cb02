"""Pairs and Pins in a window of its own (non-modal), following the current segment."""

from __future__ import annotations

from collections.abc import Callable

from PySide6.QtCore import Qt
from PySide6.QtGui import QAction, QKeySequence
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
        # fixed labels, the command in the tooltip: "Undo Key 1 → Key 2: pair start contour 2
        # with end contour 1" on the button would push Redo and Fit sideways at every edit
        self.undo_action = QAction("Undo", self)
        self.undo_action.triggered.connect(stack.undo)
        self.undo_action.setShortcuts(QKeySequence.keyBindings(QKeySequence.StandardKey.Undo))
        self.redo_action = QAction("Redo", self)
        self.redo_action.triggered.connect(stack.redo)
        redo = QKeySequence.keyBindings(QKeySequence.StandardKey.Redo)
        for extra in ("Ctrl+Shift+Z", "Ctrl+Y"):  # as the main window's Redo
            if QKeySequence(extra) not in redo:
                redo.append(QKeySequence(extra))
        self.redo_action.setShortcuts(redo)
        # kept from the signals' own arguments (a stack being deleted still emits them,
        # and can no longer be asked)
        self._undo = {"Undo": [stack.canUndo(), stack.undoText()],
                      "Redo": [stack.canRedo(), stack.redoText()]}
        # bound methods: disconnected when this window goes (lambdas would outlive it)
        stack.canUndoChanged.connect(self._can_undo)
        stack.undoTextChanged.connect(self._undo_text)
        stack.canRedoChanged.connect(self._can_redo)
        stack.redoTextChanged.connect(self._redo_text)
        self._update_undo("Undo", 0, stack.canUndo())
        self._update_undo("Redo", 0, stack.canRedo())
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

    def _can_undo(self, on: bool) -> None:
        self._update_undo("Undo", 0, on)

    def _undo_text(self, text: str) -> None:
        self._update_undo("Undo", 1, text)

    def _can_redo(self, on: bool) -> None:
        self._update_undo("Redo", 0, on)

    def _redo_text(self, text: str) -> None:
        self._update_undo("Redo", 1, text)

    def _update_undo(self, verb: str, field: int, value) -> None:
        state = self._undo[verb]
        state[field] = value
        can, what = state
        action = self.undo_action if verb == "Undo" else self.redo_action
        action.setEnabled(bool(can))
        tip = f"{verb} {what}" if can and what else verb
        action.setToolTip(tip)
        action.setStatusTip(tip)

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
