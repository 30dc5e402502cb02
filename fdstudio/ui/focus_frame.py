"""A frame drawn around the pane that has the keyboard, and its name for the status bar.

←/→ step a frame in the timeline, step k in the spectrum and nudge vertices in the curve
editor: which one depends on focus, so the focused pane is outlined in the accent colour
and named in the status bar ("keys: spectrum").
"""

from __future__ import annotations

from PySide6.QtCore import QEvent, QObject, QRect, Qt, Signal
from PySide6.QtGui import QPainter, QPaintEvent, QPen
from PySide6.QtWidgets import QApplication, QWidget

from .theme import ACCENT_COLOR

__all__ = ["PaneFocusFrame"]


class PaneFocusFrame(QWidget):
    """A mouse-transparent outline over whichever of ``panes`` holds the focus widget.

    Parameters
    ----------
    host : the widget the frame is drawn in (the main window; not a splitter, which
        would take it for a pane).
    panes : name → pane; a pane "has the keys" when the focus widget is it or inside it.

    Signals
    -------
    pane_changed(str) : the name of the pane with the keys ("" for none).
    """

    pane_changed = Signal(str)

    def __init__(self, host: QWidget, panes: dict[str, QWidget]) -> None:
        super().__init__(host)
        self.host = host
        self.panes = dict(panes)
        self._current = ""
        self.setAttribute(Qt.WidgetAttribute.WA_TransparentForMouseEvents)
        self.setAttribute(Qt.WidgetAttribute.WA_NoSystemBackground)
        self.setFocusPolicy(Qt.FocusPolicy.NoFocus)
        self.hide()
        for pane in self.panes.values():
            pane.installEventFilter(self)
        app = QApplication.instance()
        if isinstance(app, QApplication):
            app.focusChanged.connect(self._on_focus_changed)

    def current(self) -> str:
        """The name of the pane with the keys ("" when none has them)."""
        return self._current

    def _on_focus_changed(self, _old: QWidget | None, now: QWidget | None) -> None:
        name = ""
        if now is not None:
            for key, pane in self.panes.items():
                if now is pane or pane.isAncestorOf(now):
                    name = key
                    break
        if name == self._current and (not name or self.isVisible()):
            return
        self._current = name
        self._place()
        self.pane_changed.emit(name)

    def _place(self) -> None:
        pane = self.panes.get(self._current)
        if pane is None or not pane.isVisible():
            self.hide()
            return
        top_left = pane.mapTo(self.host, pane.rect().topLeft())
        self.setGeometry(QRect(top_left, pane.size()))
        self.show()
        self.raise_()

    def eventFilter(self, obj: QObject, ev: QEvent) -> bool:
        if ev.type() in (QEvent.Type.Resize, QEvent.Type.Move, QEvent.Type.Show,
                         QEvent.Type.Hide) and obj is self.panes.get(self._current):
            self._place()
        return False

    def paintEvent(self, _ev: QPaintEvent) -> None:
        p = QPainter(self)
        pen = QPen(ACCENT_COLOR, 2)
        p.setPen(pen)
        p.drawRect(self.rect().adjusted(1, 1, -1, -1))
        p.end()
