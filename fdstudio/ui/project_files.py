"""File ▸ New / Open / Save / Save As, recent files, the save prompt, autosave and recovery.

One :class:`ProjectFiles` per window. It talks to the Document only through
``load_state``/``state``/``set_path`` and the undo stack's clean state, and to the user
through QMessageBox/QFileDialog static calls (tests patch them).
"""

from __future__ import annotations

import os
from collections.abc import Callable
from datetime import datetime
from pathlib import Path

from PySide6.QtCore import QObject, QSettings, Signal
from PySide6.QtWidgets import QFileDialog, QMessageBox, QWidget

from fdstudio.io.project import SUFFIX, ProjectError, load_project, save_project
from fdstudio.model import Document
from fdstudio.model.autosave import AUTOSAVE_INTERVAL_MS, Autosaver

from .actions import RecentFiles

__all__ = ["ProjectFiles", "FILE_FILTER"]

FILE_FILTER = f"FD Studio projects (*{SUFFIX});;All files (*)"
_Btn = QMessageBox.StandardButton


class ProjectFiles(QObject):
    """Opening and saving the window's one Document without ever losing work.

    Parameters
    ----------
    window : parent of the dialogs.
    document : the Document.
    settings : where recent files are kept.
    autosave_path, autosave_interval_ms : passed to :class:`Autosaver`.
    before_save : called before each save (panes store their view state).

    Signals
    -------
    modified_changed(bool) : the unsaved-changes state changed.
    """

    modified_changed = Signal(bool)

    def __init__(self, window: QWidget, document: Document, settings: QSettings, *,
                 autosave_path: str | os.PathLike[str] | None = None,
                 autosave_interval_ms: int = AUTOSAVE_INTERVAL_MS,
                 before_save: Callable[[], None] | None = None) -> None:
        super().__init__(window)
        self.window = window
        self.document = document
        self.before_save = before_save
        self.recent = RecentFiles(settings, parent=self)
        self._recovered = False  # a recovered document is unsaved work until saved
        self._last_modified = False
        self.autosaver = Autosaver(document, autosave_path, autosave_interval_ms,
                                   is_modified=self.is_modified, parent=self)
        self._alive = True
        # the stack emits cleanChanged while the document is being destroyed: stop first
        document.destroyed.connect(self._on_document_destroyed)
        document.undo_stack.cleanChanged.connect(self._on_clean_changed)
        document.path_changed.connect(self._on_path_changed)
        self.autosaver.start()

    def _on_document_destroyed(self, *_args) -> None:
        self._alive = False
        self.autosaver.stop()

    def _on_clean_changed(self, _clean: bool) -> None:
        self._emit_modified()

    def _on_path_changed(self, _path: str) -> None:
        self._emit_modified(force=True)

    # -- state -----------------------------------------------------------------------
    def is_modified(self) -> bool:
        if not self._alive:
            return False
        return self._recovered or not self.document.undo_stack.isClean()

    def display_name(self) -> str:
        return Path(self.document.path).name if self.document.path else "Untitled"

    def title(self) -> str:
        """The window title: "name • — FD Studio" while there are unsaved changes."""
        mark = " •" if self.is_modified() else ""
        return f"{self.display_name()}{mark} — FD Studio"

    def _emit_modified(self, force: bool = False) -> None:
        if not self._alive:
            return
        m = self.is_modified()
        if force or m != self._last_modified:
            self._last_modified = m
            self.modified_changed.emit(m)

    # -- prompts ---------------------------------------------------------------------
    def maybe_save(self) -> bool:
        """Ask to save unsaved changes; False if the user cancels (or the save fails)."""
        if not self.is_modified():
            return True
        answer = QMessageBox.question(
            self.window, "Save changes?",
            f"“{self.display_name()}” has unsaved changes. Save them first?",
            _Btn.Save | _Btn.Discard | _Btn.Cancel, _Btn.Save)
        if answer == _Btn.Save:
            return self.save()
        return answer == _Btn.Discard

    # -- new / open ------------------------------------------------------------------
    def _load(self, state: dict, path: str, recovered: bool = False) -> None:
        self._recovered = recovered
        self.document.load_state(state, path)
        if not recovered:
            self.autosaver.discard()
        self._emit_modified(force=True)

    def new(self) -> bool:
        """A fresh document (star → heart, default settings) after the save prompt."""
        if not self.maybe_save():
            return False
        fresh = Document()
        state = fresh.state()
        fresh.deleteLater()
        self._load(state, "")
        return True

    def open(self) -> bool:
        """File ▸ Open…: choose a project and open it."""
        start = str(Path(self.document.path).parent) if self.document.path else ""
        path, _ = QFileDialog.getOpenFileName(self.window, "Open project", start, FILE_FILTER)
        return bool(path) and self.open_path(path)

    def open_path(self, path: str | os.PathLike[str], ask: bool = True) -> bool:
        """Open ``path``. A bad file gets one dialog saying what is wrong and the
        document is left untouched; the save prompt comes only for a file that opens."""
        path = os.path.abspath(os.fspath(path))
        try:
            state = load_project(path)
        except ProjectError as exc:
            QMessageBox.critical(self.window, "Cannot open project",
                                 f"“{Path(path).name}” could not be opened: {exc}.")
            if not Path(path).exists():
                self.recent.remove(path)
            return False
        if ask and not self.maybe_save():
            return False
        self._load(state, path)
        self.recent.add(path)
        return True

    # -- save ------------------------------------------------------------------------
    def save(self) -> bool:
        """File ▸ Save (Save As… for an untitled document)."""
        if not self.document.path:
            return self.save_as()
        return self.write(self.document.path)

    def save_as(self, path: str | os.PathLike[str] | None = None) -> bool:
        """File ▸ Save As…: choose a file (``.fdstudio`` added when no suffix is typed)."""
        if path is None:
            suggested = self.document.path or f"Untitled{SUFFIX}"
            path, _ = QFileDialog.getSaveFileName(self.window, "Save project as", suggested,
                                                  FILE_FILTER)
            if not path:
                return False
        path = os.fspath(path)
        if not Path(path).suffix:
            path += SUFFIX
        return self.write(path)

    def write(self, path: str) -> bool:
        """Save to ``path`` atomically; on success the document is clean and named so."""
        if self.before_save is not None:
            self.before_save()
        path = os.path.abspath(path)
        try:
            save_project(path, self.document.state())
        except ProjectError as exc:
            QMessageBox.critical(self.window, "Cannot save project",
                                 f"“{Path(path).name}” could not be saved: {exc}. "
                                 f"Any previous version of the file is unchanged.")
            return False
        self._recovered = False
        self.document.set_path(path)
        self.document.undo_stack.setClean()
        self.autosaver.discard()
        self.recent.add(path)
        self._emit_modified(force=True)
        return True

    # -- recovery and quitting ---------------------------------------------------------
    def offer_recovery(self) -> bool:
        """At start: if an autosave survived a crash, offer to recover it."""
        if not self.autosaver.exists():
            return False
        mtime = self.autosaver.modified_time()
        when = datetime.fromtimestamp(mtime).strftime("%Y-%m-%d %H:%M") if mtime else "earlier"
        answer = QMessageBox.question(
            self.window, "Recover unsaved work?",
            f"FD Studio did not quit normally last time. Unsaved work from {when} was "
            f"autosaved. Recover it?",
            _Btn.Yes | _Btn.Discard, _Btn.Yes)
        if answer != _Btn.Yes:
            self.autosaver.discard()
            return False
        try:
            state = self.autosaver.recover()
        except ProjectError as exc:
            QMessageBox.critical(self.window, "Cannot recover",
                                 f"The autosaved work could not be read: {exc}.")
            self.autosaver.discard()
            return False
        origin = state.get("origin", "")
        self._load(state, origin if origin and Path(origin).parent.is_dir() else "",
                   recovered=True)
        return True

    def shutdown(self) -> None:
        """A clean quit: stop autosaving and remove the autosave."""
        self.autosaver.stop()
        self.autosaver.discard()
