"""The safety net: a modified document is written to the app-data folder every 30 s.

The autosave file exists only while there is unsaved work: it is written on a timer
while the document is modified and has changed since the last write, removed when the
document becomes clean again (saved, or undone back to the saved state), and removed by
a clean quit. So an autosave found at start-up means the last session ended without
quitting — a crash — and the window offers to recover it.

QtCore only; the file is a normal project (:mod:`fdstudio.io.project`) with an
``origin`` field naming the file the work belonged to.
"""

from __future__ import annotations

import os
from collections.abc import Callable
from pathlib import Path
from typing import Any

from PySide6.QtCore import QObject, QStandardPaths, QTimer, Signal

from fdstudio.io.project import ProjectError, load_project, save_project

from .document import Document

__all__ = ["AUTOSAVE_INTERVAL_MS", "AUTOSAVE_NAME", "Autosaver", "default_autosave_path"]

AUTOSAVE_INTERVAL_MS = 30_000
AUTOSAVE_NAME = "autosave.fdstudio"


def default_autosave_path() -> str:
    """``<AppDataLocation>/autosave.fdstudio`` (per user, per application)."""
    folder = QStandardPaths.writableLocation(QStandardPaths.StandardLocation.AppDataLocation)
    return str(Path(folder) / AUTOSAVE_NAME)


class Autosaver(QObject):
    """Write ``document`` to ``path`` every ``interval_ms`` while it is modified.

    Parameters
    ----------
    document : the Document to protect.
    path : the autosave file (default :func:`default_autosave_path`).
    interval_ms : the timer period (30 s; tests use a few milliseconds).
    is_modified : what "modified" means (default: the undo stack is not clean); the
        window passes its own test, which also counts a recovered, unsaved document.

    Signals
    -------
    written(path) : an autosave was written.
    failed(message) : an autosave could not be written (disk full, no permission …).
    """

    written = Signal(str)
    failed = Signal(str)

    def __init__(self, document: Document, path: str | os.PathLike[str] | None = None,
                 interval_ms: int = AUTOSAVE_INTERVAL_MS,
                 is_modified: Callable[[], bool] | None = None,
                 parent: QObject | None = None) -> None:
        super().__init__(parent)
        self.document = document
        self.path = os.fspath(path) if path is not None else default_autosave_path()
        self._is_modified = is_modified or (lambda: not document.undo_stack.isClean())
        self._changes = 0
        self._written_changes = -1
        self.timer = QTimer(self)
        self.timer.setInterval(int(interval_ms))
        self.timer.timeout.connect(self._on_timeout)
        self._alive = True
        document.destroyed.connect(self._on_document_destroyed)
        stack = document.undo_stack
        stack.indexChanged.connect(self._on_changed)
        stack.cleanChanged.connect(self._on_clean_changed)
        document.document_reset.connect(self._on_changed)

    # -- the timer -----------------------------------------------------------------
    def start(self) -> None:
        self.timer.start()

    def stop(self) -> None:
        self.timer.stop()

    def _on_document_destroyed(self, *_: Any) -> None:
        # the undo stack emits cleanChanged while it is destroyed with the document
        self._alive = False
        self.timer.stop()

    def _on_changed(self, *_: Any) -> None:
        self._changes += 1

    def _on_clean_changed(self, clean: bool) -> None:
        if self._alive and clean and not self._is_modified():
            self.discard()

    def _on_timeout(self) -> None:
        if self._alive and self._is_modified() and self._changes != self._written_changes:
            self.write_now()

    def write_now(self) -> bool:
        """Write the autosave now; False (and ``failed`` emitted) if it could not be."""
        state = self.document.state()
        state["origin"] = self.document.path
        try:
            Path(self.path).parent.mkdir(parents=True, exist_ok=True)
            save_project(self.path, state)
        except (ProjectError, OSError) as exc:
            self.failed.emit(f"Autosave failed: {exc}")
            return False
        self._written_changes = self._changes
        self.written.emit(self.path)
        return True

    # -- recovery ------------------------------------------------------------------
    def exists(self) -> bool:
        """True when an autosave is waiting (the last session did not quit cleanly)."""
        return Path(self.path).is_file()

    def recover(self) -> dict[str, Any]:
        """The autosaved state (validated like any project; raises ProjectError)."""
        return load_project(self.path)

    def modified_time(self) -> float | None:
        try:
            return Path(self.path).stat().st_mtime
        except OSError:
            return None

    def discard(self) -> None:
        """Remove the autosave (clean quit, saved document, recovery declined)."""
        try:
            Path(self.path).unlink()
        except FileNotFoundError:
            pass
        except OSError as exc:
            self.failed.emit(f"Could not remove the autosave: {exc}")
        self._written_changes = -1
