"""File ▸ New / Open / Save / Save As, recent files, the save prompt, autosave and recovery.

One :class:`ProjectFiles` per window. It talks to the Document only through
``load_state``/``state``/``set_path`` and the undo stack's clean state, and to the user
through QMessageBox/QFileDialog static calls (tests patch them) and
:meth:`ProjectFiles.ask_changed_on_disk`.

Never losing work:

- **Lost update.** The file's :class:`~fdstudio.io.reading.FileSignature` (size, mtime,
  SHA-256) is kept from the moment it is opened or saved. Before Save writes over it, a
  file that changed meanwhile (another window, another program) makes the window ask:
  overwrite it, save elsewhere, or reload it (dropping this window's changes).
- **Save As** adds ``.fdstudio`` to a name typed without one and then asks before
  replacing an existing ``name.fdstudio`` (the file dialog asked about ``name`` only).
- **Permissions** are the CLI's: one writer (:func:`~fdstudio.io.project.save_project`,
  through :mod:`fdstudio.io.atomic`) for Save, Save As, autosave and the API, so a file
  replaced keeps its permission bits (a ``0444`` project stays ``0444``). A read-only
  file is replaced only after asking (the window's ``--force``).
- **Examples** (anything inside the install, see :mod:`fdstudio.ui.folders`) open as
  untitled copies: Save asks where, starting in the user's documents folder, and no
  dialog ever suggests the install.
- **Autosave** is per window and per running instance (:mod:`fdstudio.model.autosave`):
  recovery is offered only for autosaves whose owner is dead, and a clean quit removes
  this window's autosave only.
"""

from __future__ import annotations

import os
from collections.abc import Callable
from datetime import datetime
from pathlib import Path

from PySide6.QtCore import QObject, QSettings, Signal
from PySide6.QtWidgets import QAbstractButton, QFileDialog, QMessageBox, QWidget

from fdstudio.io.project import (
    MAX_PROJECT_BYTES,
    SUFFIX,
    DocumentState,
    ProjectError,
    read_project,
    save_project,
)
from fdstudio.io.project.files import read_only
from fdstudio.io.reading import FileSignature, signature_of
from fdstudio.model import Document
from fdstudio.model.autosave import AUTOSAVE_INTERVAL_MS, Autosaver

from .actions import RecentFiles
from .folders import default_save_folder, is_in_install, remember_folder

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
        self.settings = settings
        self.recent = RecentFiles(settings, parent=self)
        #: the document's file as last opened or saved (None: untitled or unknown)
        self.signature: FileSignature | None = None
        #: the example (a file inside the install) the untitled document was copied from
        self.example_name = ""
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
        if self.document.path:
            return Path(self.document.path).name
        if self.example_name:
            return f"{Path(self.example_name).stem} (example copy)"
        return "Untitled"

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
    def _load(self, state: DocumentState, path: str, recovered: bool = False,
              signature: FileSignature | None = None, example: str = "") -> None:
        self._recovered = recovered
        self.signature = signature
        self.example_name = example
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
        document is left untouched; the save prompt comes only for a file that opens.

        A file inside the install (a bundled example) opens as an untitled copy."""
        path = os.path.abspath(os.fspath(path))
        try:
            state, signature = read_project(path)
        except ProjectError as exc:
            QMessageBox.critical(self.window, "Cannot open project",
                                 f"“{Path(path).name}” could not be opened: {exc}.")
            if not Path(path).exists():
                self.recent.remove(path)
            return False
        if ask and not self.maybe_save():
            return False
        if is_in_install(path):
            self._load(state, "", example=Path(path).name)
            return True
        self._load(state, path, signature=signature)
        self.recent.add(path)
        return True

    def reload(self) -> bool:
        """Read the document's file again, dropping unsaved changes (no prompt)."""
        return bool(self.document.path) and self.open_path(self.document.path, ask=False)

    # -- save ------------------------------------------------------------------------
    def save(self) -> bool:
        """File ▸ Save (Save As… for an untitled document or an example copy)."""
        if not self.document.path:
            return self.save_as()
        return self.write(self.document.path)

    def suggested_path(self) -> str:
        """Where Save As proposes to write: the document's file, else a name in
        :func:`~fdstudio.ui.folders.default_save_folder` (never the install)."""
        if self.document.path and not is_in_install(self.document.path):
            return self.document.path
        name = Path(self.example_name).stem if self.example_name else "Untitled"
        return str(Path(default_save_folder(self.document.path, self.settings))
                   / f"{name}{SUFFIX}")

    def save_as(self, path: str | os.PathLike[str] | None = None) -> bool:
        """File ▸ Save As…: choose a file (``.fdstudio`` added when no suffix is typed).

        When the suffix is added and ``name.fdstudio`` exists, the user is asked before
        it is replaced: the file dialog's own check only saw ``name``."""
        if path is None:
            path, _ = QFileDialog.getSaveFileName(self.window, "Save project as",
                                                  self.suggested_path(), FILE_FILTER)
            if not path:
                return False
        path = os.fspath(path)
        if not Path(path).suffix:
            path += SUFFIX
            if Path(path).exists() and not self._confirm_replace(path):
                return False
        if is_in_install(path):
            QMessageBox.warning(self.window, "Choose another folder",
                                f"“{Path(path).name}” would be saved among FD Studio's own "
                                f"files. Save it in a folder of yours instead.")
            return False
        return self.write(path)

    def _confirm_replace(self, path: str) -> bool:
        answer = QMessageBox.question(
            self.window, "Replace file?",
            f"“{Path(path).name}” already exists in “{Path(path).parent}”. Replace it?",
            _Btn.Yes | _Btn.Cancel, _Btn.Cancel)
        return answer == _Btn.Yes

    def _confirm_read_only(self, path: str) -> bool:
        """Replace a file marked read-only? The CLI's ``--force``: the same writer then
        replaces it, keeping its permissions (it stays read-only)."""
        answer = QMessageBox.question(
            self.window, "Replace read-only file?",
            f"“{Path(path).name}” is read-only. Replace it anyway? It keeps its "
            f"permissions (it stays read-only).", _Btn.Yes | _Btn.Cancel, _Btn.Cancel)
        return answer == _Btn.Yes

    def changed_on_disk(self) -> bool:
        """True when the document's file is not what it was when opened or last saved.

        Size and mtime are compared first; when they differ the content's hash decides,
        so a ``touch`` or a byte-identical copy is not a change. A file that is gone is
        not a lost update (saving recreates it)."""
        path = self.document.path
        sig = self.signature
        if not path or sig is None:
            return False
        try:
            st = os.stat(path)
        except FileNotFoundError:
            return False
        except OSError:
            return True
        if st.st_size == sig.size and st.st_mtime_ns == sig.mtime_ns:
            return False
        now = signature_of(path, MAX_PROJECT_BYTES)
        if now is not None and now.sha256 == sig.sha256:
            self.signature = now
            return False
        return True

    def ask_changed_on_disk(self) -> str:
        """Ask what to do with a file changed on disk: ``"overwrite"``, ``"save_as"``,
        ``"reload"`` or ``"cancel"`` (tests patch this method)."""
        box = QMessageBox(QMessageBox.Icon.Warning, "File changed on disk",
                          f"“{self.display_name()}” was changed by another window or "
                          f"program since it was opened or saved here. Saving now would "
                          f"replace those changes.", QMessageBox.StandardButton.NoButton,
                          self.window)
        overwrite = box.addButton("Overwrite", QMessageBox.ButtonRole.DestructiveRole)
        elsewhere = box.addButton("Save As…", QMessageBox.ButtonRole.AcceptRole)
        reload = box.addButton("Reload (drop my changes)", QMessageBox.ButtonRole.ResetRole)
        cancel = box.addButton(_Btn.Cancel)
        box.setDefaultButton(elsewhere)
        box.setEscapeButton(cancel)
        box.exec()
        answers: dict[QAbstractButton, str] = {overwrite: "overwrite", elsewhere: "save_as",
                                               reload: "reload"}
        return answers.get(box.clickedButton(), "cancel")

    def write(self, path: str) -> bool:
        """Save to ``path`` atomically; on success the document is clean and named so.

        Writing over the document's own file first checks it was not changed on disk
        meanwhile (:meth:`changed_on_disk`) and asks what to do if it was."""
        path = os.path.abspath(path)
        if self.document.path and path == os.path.abspath(self.document.path) \
                and self.changed_on_disk():
            choice = self.ask_changed_on_disk()
            if choice == "save_as":
                return self.save_as()
            if choice == "reload":
                return self.reload()
            if choice != "overwrite":
                return False
        if read_only(path) and not self._confirm_read_only(path):
            return False
        if self.before_save is not None:
            self.before_save()
        try:
            signature = save_project(path, self.document.state())
        except ProjectError as exc:
            QMessageBox.critical(self.window, "Cannot save project",
                                 f"“{Path(path).name}” could not be saved: {exc}. "
                                 f"Any previous version of the file is unchanged.")
            return False
        self._recovered = False
        self.signature = signature
        self.example_name = ""
        self.document.set_path(path)
        self.document.undo_stack.setClean()
        self.autosaver.discard()
        self.recent.add(path)
        remember_folder(path, self.settings)
        self._emit_modified(force=True)
        return True

    # -- recovery and quitting ---------------------------------------------------------
    def offer_recovery(self) -> bool:
        """At start: offer the newest autosave whose owner is dead (a crash, a kill).

        Autosaves of running windows and instances are never offered nor touched.
        Recover loads it (unsaved, protected at once by this window's own autosave)
        and removes the old file; Discard removes it; Cancel keeps it for a later
        start. Other orphans are kept for later starts."""
        orphans = self.autosaver.orphans()
        if not orphans:
            return False
        orphan, rest = orphans[0], orphans[1:]
        for other in rest:
            other.release()
        when = datetime.fromtimestamp(orphan.mtime).strftime("%Y-%m-%d %H:%M")
        more = (f" ({len(rest)} older autosave(s) will be offered at the next start.)"
                if rest else "")
        answer = QMessageBox.question(
            self.window, "Recover unsaved work?",
            f"FD Studio did not quit normally. Unsaved work from {when} was autosaved. "
            f"Recover it?{more}",
            _Btn.Yes | _Btn.Discard | _Btn.Cancel, _Btn.Yes)
        if answer == _Btn.Cancel:
            orphan.release()
            return False
        if answer != _Btn.Yes:
            orphan.discard()
            return False
        try:
            state = orphan.load()
        except ProjectError as exc:
            QMessageBox.critical(self.window, "Cannot recover",
                                 f"The autosaved work could not be read: {exc}.")
            orphan.discard()
            return False
        origin = state.origin
        keep = bool(origin) and Path(origin).parent.is_dir() and not is_in_install(origin)
        self._load(state, origin if keep else "", recovered=True,
                   signature=self._origin_signature(origin, orphan.mtime) if keep else None)
        # this window's own autosave takes over before the old one goes
        if self.autosaver.write_now():
            orphan.discard()
        else:
            orphan.release()
        return True

    @staticmethod
    def _origin_signature(origin: str, autosaved: float) -> FileSignature | None:
        """What the recovered work's file is taken to be: as it is now, unless it was
        written after the last autosave (another window saved it since the crash) —
        then a signature that matches nothing, so the next Save asks first."""
        now = signature_of(origin, MAX_PROJECT_BYTES)
        if now is None:
            return None
        if now.mtime_ns > int(autosaved * 1e9):
            return FileSignature(-1, -1, "")
        return now

    def shutdown(self) -> None:
        """A clean quit: stop autosaving and remove this window's autosave (only)."""
        self.autosaver.shutdown()
