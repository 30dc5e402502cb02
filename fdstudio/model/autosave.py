"""The safety net: a modified document is written to the app-data folder every 30 s.

One autosave file per document per running instance. Each :class:`Autosaver` owns a
file of its own (``autosave.fdstudio``, or ``autosave-<pid>-<n>.fdstudio`` when that name
is taken) and holds a :class:`PySide6.QtCore.QLockFile` beside it (``….fdstudio.lock``,
holding the PID, the host and the program name) for as long as it lives. So:

- the file exists only while there is unsaved work: it is written on a timer while the
  document is modified and has changed since the last write, removed when the document
  becomes clean again (saved, or undone back to the saved state), and removed by a clean
  quit — which removes this instance's file only;
- an autosave whose lock is *stale* (its owner's PID is dead — a crash, a kill — or
  there is no lock at all) is an :class:`Orphan`: it is what recovery offers at start-up,
  and the lock is taken over while the user decides, so two starting instances never
  both offer the same work;
- an autosave whose owner is alive (another window, another instance) is never offered
  and never deleted.

Stale-lock detection is Qt's: ``setStaleLockTime(0)`` (a long-lived lock never goes
stale by age) and ``tryLock(0)``, which removes a lock whose PID is dead on this host.

QtCore only; the file is a normal project (:mod:`fdstudio.io.project`) with an ``origin``
field naming the file the work belonged to, read back through the same validating
reader as any project (size caps, budgets, regular files only).
"""

from __future__ import annotations

import itertools
import os
import re
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from PySide6.QtCore import QLockFile, QObject, QStandardPaths, QTimer, Signal

from fdstudio.io.project import DocumentState, ProjectError, read_project, save_project
from fdstudio.io.reporting import os_problem, shown_path

from .document import Document

__all__ = ["AUTOSAVE_INTERVAL_MS", "AUTOSAVE_NAME", "LOCK_SUFFIX", "Autosaver", "Orphan",
           "default_autosave_path", "find_orphans"]

AUTOSAVE_INTERVAL_MS = 30_000
AUTOSAVE_NAME = "autosave.fdstudio"
LOCK_SUFFIX = ".lock"

_serial = itertools.count(1)


def default_autosave_path() -> str:
    """``<AppDataLocation>/autosave/autosave.fdstudio`` (per user, per application).

    The name is where the first instance's autosave goes; the others use numbered
    names beside it (see :class:`Autosaver`)."""
    folder = QStandardPaths.writableLocation(QStandardPaths.StandardLocation.AppDataLocation)
    return str(Path(folder) / "autosave" / AUTOSAVE_NAME)


def _lock_for(path: str | os.PathLike[str]) -> QLockFile:
    lock = QLockFile(os.fspath(path) + LOCK_SUFFIX)
    lock.setStaleLockTime(0)  # held for hours by a live instance: never stale by age
    return lock


@dataclass
class Orphan:
    """An autosave whose owner is gone, locked by this process while the user decides.

    Call :meth:`load` to read it, then :meth:`discard` (recovered or declined) or
    :meth:`release` (keep it for a later start).
    """

    path: str
    mtime: float
    _lock: QLockFile = field(repr=False)

    def load(self) -> DocumentState:
        """The state, validated like any project (raises ProjectError)."""
        return read_project(self.path)[0]

    def discard(self) -> None:
        """Remove the file, then the lock (we hold it, so no one else is using it)."""
        try:
            Path(self.path).unlink()
        except FileNotFoundError:
            pass
        self._lock.unlock()

    def release(self) -> None:
        """Keep the file and let the lock go: a later start offers it again."""
        self._lock.unlock()


def _is_autosave_name(name: str, stem: str, suffix: str) -> bool:
    """``<stem><suffix>`` or ``<stem>-<pid>-<n><suffix>``: an autosave, not a project the
    user happened to save in the same folder."""
    if name == stem + suffix:
        return True
    return re.fullmatch(re.escape(stem) + r"-\d+-\d+" + re.escape(suffix), name) is not None


def find_orphans(folder: str | os.PathLike[str], stem: str = "autosave",
                 suffix: str = ".fdstudio", exclude: str | None = None) -> list[Orphan]:
    """The autosaves in ``folder`` whose owner is dead, newest first, each locked by us.

    Files named ``<stem><suffix>`` or ``<stem>-<pid>-<n><suffix>`` are considered; one
    whose lock is held by a live process is skipped (and left alone), as is ``exclude``
    (the caller's own file).
    Stale locks left without a file are removed on the way.
    """
    found: list[Orphan] = []
    base = Path(folder)
    if not base.is_dir():
        return found
    for entry in sorted(base.iterdir()):
        name = entry.name
        if name.endswith(LOCK_SUFFIX):
            target = entry.with_name(name[: -len(LOCK_SUFFIX)])
            if not _is_autosave_name(target.name, stem, suffix):
                continue
            if not target.exists():  # a lock left by a clean-but-killed session
                stale = _lock_for(target)
                if stale.tryLock(0):
                    stale.unlock()
            continue
        if not _is_autosave_name(name, stem, suffix):
            continue
        if exclude is not None and os.path.abspath(entry) == os.path.abspath(exclude):
            continue
        if not entry.is_file():
            continue
        lock = _lock_for(entry)
        if not lock.tryLock(0):  # a live owner (or a lock we cannot take): not ours
            continue
        try:
            mtime = entry.stat().st_mtime
        except OSError:
            lock.unlock()
            continue
        found.append(Orphan(str(entry), mtime, lock))
    found.sort(key=lambda o: o.mtime, reverse=True)
    return found


class Autosaver(QObject):
    """Write ``document`` to this instance's own autosave file while it is modified.

    Parameters
    ----------
    document : the Document to protect.
    path : where the autosave should go (default :func:`default_autosave_path`). If that
        file exists (another instance's, or a crash's) or its lock is held, a free name
        ``<stem>-<pid>-<n><suffix>`` beside it is used; :attr:`path` is the one chosen.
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
        wanted = Path(os.fspath(path) if path is not None else default_autosave_path())
        self.folder = str(wanted.parent)
        # FD Studio 0.1 kept one autosave.fdstudio directly in the app-data folder
        self._legacy_folder = str(wanted.parent.parent) if path is None else None
        self._stem, self._suffix = wanted.stem, wanted.suffix or ".fdstudio"
        self._lock: QLockFile | None = None
        self.path = self._claim(wanted)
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

    # -- the own file and its lock -------------------------------------------------------
    def _claim(self, wanted: Path) -> str:
        """A name no one else uses, locked by us; the lock is taken before the file
        exists, so two instances starting together never pick the same name."""
        try:
            wanted.parent.mkdir(parents=True, exist_ok=True)
        except OSError:
            pass  # write_now reports the failure when there is work to save
        candidates = itertools.chain(
            [wanted],
            (wanted.with_name(f"{self._stem}-{os.getpid()}-{next(_serial)}{self._suffix}")
             for _ in range(1000)))
        for candidate in candidates:
            if candidate.exists():
                continue  # someone's autosave (live or orphaned): never ours to overwrite
            lock = _lock_for(candidate)
            if lock.tryLock(0):
                if candidate.exists():  # appeared meanwhile
                    lock.unlock()
                    continue
                self._lock = lock
                return str(candidate)
            if lock.error() != QLockFile.LockError.LockFailedError:
                break  # cannot create locks here (read-only folder …): work without one
        return str(wanted.with_name(f"{self._stem}-{os.getpid()}-{next(_serial)}"
                                    f"{self._suffix}"))

    def holds_lock(self) -> bool:
        """True while this instance holds the lock on :attr:`path`."""
        return self._lock is not None and self._lock.isLocked()

    def orphans(self) -> list[Orphan]:
        """Autosaves beside ours whose owner is dead, newest first, locked by us (and,
        for the default location, one left by FD Studio 0.1 in the app-data folder)."""
        found = find_orphans(self.folder, self._stem, self._suffix, exclude=self.path)
        if self._legacy_folder is not None:
            legacy = Path(self._legacy_folder) / AUTOSAVE_NAME
            found += [o for o in find_orphans(self._legacy_folder) if o.path == str(legacy)]
            found.sort(key=lambda o: o.mtime, reverse=True)
        return found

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
        state = self.document.state().replace(origin=self.document.path)
        folder = Path(self.path).parent
        try:
            folder.mkdir(parents=True, exist_ok=True)
        except OSError as exc:
            self.failed.emit(f"Autosave failed: cannot make the folder {shown_path(folder)}: "
                             f"{os_problem(exc)}")
            return False
        try:
            save_project(self.path, state)  # the one writer, as Save and the CLI
        except (ProjectError, OSError) as exc:
            why = os_problem(exc) if isinstance(exc, OSError) else str(exc)
            self.failed.emit(f"Autosave failed: {why}")
            return False
        self._written_changes = self._changes
        self.written.emit(self.path)
        return True

    # -- recovery ------------------------------------------------------------------
    def exists(self) -> bool:
        """True when this instance's autosave file is on disk (there is unsaved work),
        or, for a fresh instance, when a dead session left work to recover."""
        if Path(self.path).is_file():
            return True
        found = self.orphans()
        for o in found:
            o.release()
        return bool(found)

    def recover(self) -> DocumentState:
        """This instance's autosave if written, else the newest orphan's state (validated
        like any project; raises ProjectError). The orphan is left on disk."""
        if Path(self.path).is_file():
            return read_project(self.path)[0]
        found = self.orphans()
        try:
            if not found:
                raise ProjectError("there is no autosave to recover")
            return found[0].load()
        finally:
            for o in found:
                o.release()

    def modified_time(self) -> float | None:
        try:
            return Path(self.path).stat().st_mtime
        except OSError:
            return None

    def discard(self) -> None:
        """Remove this instance's autosave (saved document, recovery done, clean quit)."""
        try:
            Path(self.path).unlink()
        except (FileNotFoundError, NotADirectoryError):  # there is none to remove
            pass
        except OSError as exc:
            self.failed.emit(f"Could not remove the autosave: {os_problem(exc)}")
        self._written_changes = -1

    def shutdown(self) -> None:
        """A clean quit: stop, remove this instance's file (only), then its lock."""
        self.stop()
        self.discard()
        if self._lock is not None:
            self._lock.unlock()

    def abandon(self) -> None:
        """Stop and let the lock go, keeping the file: what a crash leaves behind (the
        file becomes an orphan another instance may recover). For tests and for a
        window torn down without a clean quit."""
        self.stop()
        if self._lock is not None:
            self._lock.unlock()
