"""The one offscreen Qt bootstrap of ``fdstudio.io``: a GUI application when none runs.

Drawing text (contact-sheet labels), fonts (``glyph:`` outlines) and a PDF page need
Qt's font database, which needs a ``QGuiApplication``; without one Qt aborts the whole
process. The studio has its application; on the command line and in scripts
:func:`ensure_gui_app` makes one on the ``offscreen`` platform (``-platform offscreen``
wins over ``QT_QPA_PLATFORM``, so no display is needed and none is opened).

It makes a ``QApplication`` rather than a bare ``QGuiApplication``: Qt allows one
application object per process, so widgets made later in the same process (tests,
scripts that open a window after an export) need it to be the widgets kind. That is
this module's only use of QtWidgets.
"""

from __future__ import annotations

__all__ = ["NotAGuiApplication", "ensure_gui_app"]

_app = None  # the application we created, kept alive for the life of the process


class NotAGuiApplication(RuntimeError):
    """A ``QCoreApplication`` (no GUI) is running: fonts and text cannot be used."""


def ensure_gui_app():
    """The running ``QGuiApplication``, or a new offscreen ``QApplication`` if there is none.

    Returns
    -------
    PySide6.QtGui.QGuiApplication

    Raises
    ------
    NotAGuiApplication
        A non-GUI ``QCoreApplication`` is already running (one application a process).
    """
    global _app
    from PySide6.QtCore import QCoreApplication
    from PySide6.QtGui import QGuiApplication

    inst = QCoreApplication.instance()
    if inst is not None:
        if not isinstance(inst, QGuiApplication):
            raise NotAGuiApplication("drawing text needs a QGuiApplication, but a "
                                     "QCoreApplication is running")
        return inst
    from PySide6.QtWidgets import QApplication

    _app = QApplication(["fdstudio", "-platform", "offscreen"])
    return _app
