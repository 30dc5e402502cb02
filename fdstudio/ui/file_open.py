"""macOS "Open With" and double-clicked ``.fdstudio`` files: Qt's ``QFileOpenEvent``.

On macOS the Finder does not pass a double-clicked document on the command line; it
sends the running application an open-document Apple event, which Qt delivers to the
``QApplication`` as a ``QEvent.FileOpen`` (also when the app is started by the
double-click, just after the event loop starts). :func:`install_file_open_handler`
puts an event filter on the application that hands each such file to a callback
(the main window's ``open_path``). On Linux and Windows the file arrives on the command
line (``Exec=fdstudio %f`` in the desktop file) and this filter never fires.
"""

from __future__ import annotations

from collections.abc import Callable

from PySide6.QtCore import QEvent, QObject
from PySide6.QtGui import QFileOpenEvent

__all__ = ["FileOpenHandler", "install_file_open_handler"]


class FileOpenHandler(QObject):
    """An event filter that opens the file of every ``QFileOpenEvent`` with a callback.

    Parameters
    ----------
    open_callback : called with the local path of the file; its result is ignored.
    parent : the owner (the application), which keeps the filter alive.
    """

    def __init__(self, open_callback: Callable[[str], object],
                 parent: QObject | None = None) -> None:
        super().__init__(parent)
        self._open = open_callback
        #: The paths handed on, in order (what a test or the log can check).
        self.opened: list[str] = []

    def eventFilter(self, watched: QObject, event: QEvent) -> bool:
        if event.type() == QEvent.Type.FileOpen and isinstance(event, QFileOpenEvent):
            path = event.file() or event.url().toLocalFile()
            if path:
                self.opened.append(path)
                self._open(path)
                return True  # handled: Qt has nothing else to do with it
        return super().eventFilter(watched, event)


def install_file_open_handler(app: QObject,
                              open_callback: Callable[[str], object]) -> FileOpenHandler:
    """Open files the OS sends the running ``app`` (macOS ``QFileOpenEvent``).

    Parameters
    ----------
    app : the ``QApplication``.
    open_callback : ``open_callback(path)``, e.g. ``MainWindow.open_path``.

    Returns
    -------
    The installed filter (a child of ``app``, so it lives as long as the application).
    """
    handler = FileOpenHandler(open_callback, app)
    app.installEventFilter(handler)
    return handler
