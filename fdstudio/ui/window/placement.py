"""Where the main window opens, and what of it is remembered between sessions.

:class:`WindowPlacement` sizes the window to fit its screen (:func:`fitted_size`), restores
the last geometry when it still fits, refits at the first show once every pane's minimum
size is known, and saves and restores the window's state and splitters in its QSettings.
Imported when the first window is made, before its shell paints: Qt's widgets only, and
nothing of Qt's namespace (``Qt``) at import.
"""

from __future__ import annotations

from collections.abc import Iterable

from PySide6.QtCore import QSettings, QSize
from PySide6.QtWidgets import QMainWindow, QSplitter

__all__ = ["WindowPlacement", "fitted_size", "DEFAULT_SIZE", "FRAME_MARGIN"]

#: the size the window opens at on a screen with room for it
DEFAULT_SIZE = QSize(1400, 950)
#: what a window manager adds around the window (title bar and borders): the window's
#: minimum size plus this fits a 1024×700 screen in every mode
FRAME_MARGIN = QSize(16, 40)


def fitted_size(available: QSize, minimum: QSize, preferred: QSize = DEFAULT_SIZE) -> QSize:
    """The size to open at: ``preferred``, shrunk to the available screen area (less a
    margin for the window frame), never below ``minimum``.

    Parameters
    ----------
    available : the screen's available geometry (without panels and docks).
    minimum : the window's minimum size hint.
    preferred : the size wanted on a large screen.
    """
    room = (available - FRAME_MARGIN).expandedTo(QSize(1, 1))
    return preferred.boundedTo(room).expandedTo(minimum.boundedTo(available))


class WindowPlacement:
    """The size and place of ``window``, and its geometry, state and splitters kept in
    ``settings`` (``window/…`` keys).

    Parameters
    ----------
    window : the main window.
    settings : where the geometry, the state and the splitters' sizes are kept.
    """

    def __init__(self, window: QMainWindow, settings: QSettings) -> None:
        self.window = window
        self.settings = settings
        self._fitted = QSize()
        self._restored = False
        self._shown = False

    def place(self, shell: bool = False) -> None:
        """Open at a size that fits the screen, or at the last one if it still fits.

        Called by the shell and again by :meth:`MainWindow.finish
        <fdstudio.ui.main_window.MainWindow.finish>`, once every pane's minimum size is
        known: a shown window is then only refitted if the panes need more room. The shell
        takes the built window's minimum size from the last session (so it opens at its
        final size); the very first start may grow once the panes are built.
        """
        w = self.window
        if shell:  # the built window's minimum, as last time
            last = self.settings.value("window/minimum_size")
            if isinstance(last, QSize):
                w.setMinimumSize(last)  # finish() lets the panes' minimum rule again
        self._fitted = fitted_size(w.screen().availableGeometry().size(), self.minimum())
        if w.isVisible():
            if not self._restored and w.size() != self._fitted:
                w.resize(self._fitted)
            elif not self.fits():
                self.refit()
            return
        w.resize(self._fitted)
        geometry = self.settings.value("window/geometry")
        if geometry is not None:
            self._restored = True
            # the last size only if it still fits (a smaller screen, a projector …): checked
            # again at the first show, once every pane's minimum size is known
            if not w.restoreGeometry(geometry) or not self.fits():
                self.refit()

    def restore(self, splitters: Iterable[QSplitter]) -> None:
        """The window's state (toolbar) and the splitters' sizes, as last saved."""
        s = self.settings
        state = s.value("window/state")
        if state is not None:
            self.window.restoreState(state)
        for splitter in splitters:
            value = s.value(f"window/{splitter.objectName()}")
            if value is not None:
                splitter.restoreState(value)

    def refit(self) -> None:
        """Back to the fitted size, at the top left of the screen (not maximised)."""
        from PySide6.QtCore import Qt  # (not at import: see fdstudio.ui.main_window._PANES)

        w = self.window
        w.setWindowState(Qt.WindowState.WindowNoState)
        w.resize(self._fitted)
        w.move(w.screen().availableGeometry().topLeft())

    def shown(self) -> None:
        """The window's show event: the first time, refit if it does not fit its screen."""
        if not self._shown:
            self._shown = True
            if not self.fits():
                self._fitted = fitted_size(self.window.screen().availableGeometry().size(),
                                           self.minimum())
                self.refit()

    def minimum(self) -> QSize:
        """The least size the window can have (the shell's: the built window's, last time)."""
        w = self.window
        return w.minimumSizeHint().expandedTo(w.minimumSize())

    def fits(self) -> bool:
        """Whether the window's size fits the available geometry of its screen (or is no
        larger than the window can be made)."""
        w = self.window
        room = w.screen().availableGeometry().size().expandedTo(self.minimum())
        return w.width() <= room.width() and w.height() <= room.height()

    def save(self, splitters: Iterable[QSplitter]) -> None:
        """Keep the geometry, the state, the minimum size (for the next shell) and the
        splitters' sizes."""
        s, w = self.settings, self.window
        s.setValue("window/geometry", w.saveGeometry())
        s.setValue("window/state", w.saveState())
        s.setValue("window/minimum_size", w.minimumSizeHint())  # for the next shell
        for splitter in splitters:
            s.setValue(f"window/{splitter.objectName()}", splitter.saveState())
        s.sync()
