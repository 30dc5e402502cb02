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

PySide6 is a dependency of the app but not of the engine (README, "Installing"): where
it is missing, or installed but unable to load (a server without Qt's system libraries),
what needs Qt refuses with the one sentence of :func:`qt_missing`.
"""

from __future__ import annotations

__all__ = ["NotAGuiApplication", "QT_INSTALL", "qt_missing", "ensure_gui_app"]

#: What to install for the parts of FD Studio that draw with Qt.
QT_INSTALL = "pip install PySide6-Essentials"

_app = None  # the application we created, kept alive for the life of the process


class NotAGuiApplication(RuntimeError):
    """A ``QCoreApplication`` (no GUI) is running: fonts and text cannot be used."""


def qt_missing(what: str, purpose: str = "") -> str | None:
    """None when Qt's GUI module loads here, else one sentence: ``what`` needs PySide6.

    Parameters
    ----------
    what : the subject of the sentence ("PNG sequence export", "glyph:A").
    purpose : what Qt is for ("to draw the frames", "to read fonts").

    Returns
    -------
    str or None
        ``"glyph:A needs PySide6 to read fonts; it is not installed here (pip install
        PySide6-Essentials)"``; for a PySide6 that is installed but does not load (a
        system library missing), the loader's reason instead of the advice to install.
    """
    needs = f"{what} needs PySide6 {purpose}".rstrip()
    try:
        import PySide6.QtGui  # noqa: F401
    except ModuleNotFoundError as exc:
        if (exc.name or "").split(".")[0] in ("PySide6", "shiboken6"):
            return f"{needs}; it is not installed here ({QT_INSTALL})"
        return f"{needs}; it does not load here ({_reason(exc)})"
    except ImportError as exc:  # installed, but e.g. libEGL or libfontconfig is missing
        return f"{needs}; it does not load here ({_reason(exc)})"
    return None


def _reason(exc: BaseException) -> str:
    text = " ".join(str(exc).split()) or type(exc).__name__
    return text if len(text) <= 200 else text[:199] + "…"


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
