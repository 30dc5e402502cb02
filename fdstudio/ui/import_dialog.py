"""File ▸ Import…: an SVG, an image, a points file or a letter becomes the start or the
end shape, in one undoable step ("Import <name>").

:func:`run_import` asks for a file (unless given one, as drag and drop does), reads it
with the io layer, and shows :class:`ImportDialog`:

- a source of several contours or with a hole (an SVG of several filled shapes, the
  letter B, a compound points file): "Every contour (holes kept)" (the default: the key
  becomes the compound shape :func:`fdstudio.io.shapes.load_compound` reads, as the CLI
  does, N being the total vertex budget over its contours, "Keep the source's units"
  choosing its coordinates) or "One outline" (the picking below);
- SVG with several closed outlines: a list with a preview of each, the largest chosen;
- image: the threshold preview (Otsu's threshold to start, a slider, Invert);
- always: start or end shape, N, "centre and scale to unit size", and a preview of
  the result with its start vertex and direction (every contour filled, holes empty).

Either choice is one command (:class:`fdstudio.model.import_commands.ImportCommand`: the
key the dialog gives — every contour, or the one outline kept as drawn — replaces the
target key). A file that cannot be read gives one ``QMessageBox.critical`` and leaves
the document as it was. The widgets only ask :mod:`fdstudio.io` for outlines; no maths here.

Reading runs off the GUI thread (a worker thread of :mod:`concurrent.futures`, polled
by a QTimer) behind a progress dialog with a Cancel button, so a slow SVG never
freezes the window; Cancel stops an SVG import between shapes and leaves the document
untouched. The io caps bound the worker's time and memory either way. Glyphs are read
on the GUI thread (Qt's fonts belong to it; the text is at most a short word).
"""


from __future__ import annotations

import os
import threading
from concurrent.futures import Future, ThreadPoolExecutor
from pathlib import Path
from typing import cast

from PySide6.QtCore import QEventLoop, Qt, QTimer
from PySide6.QtWidgets import (
    QDialog,
    QFileDialog,
    QInputDialog,
    QMessageBox,
    QProgressDialog,
    QWidget,
)

from fdstudio.io import importers, limits
from fdstudio.model import Document
from fdstudio.model.import_commands import ImportCommand

from .importing.dialog import KEEP_UNITS_TIP, ImportDialog
from .importing.previews import draw_compound, draw_contours, draw_outline
from .importing.reading import POINT_SUFFIXES, read_source

__all__ = ["ImportDialog", "run_import", "run_glyph_import", "FILE_FILTER", "importable",
           "KEEP_UNITS_TIP", "draw_outline", "draw_contours", "draw_compound",
           "read_in_background"]

FILE_FILTER = ("Shapes (*.svg *.png *.jpg *.jpeg *.bmp *.tif *.tiff *.csv *.txt *.npy *.json);;"
               "SVG (*.svg);;Images (*.png *.jpg *.jpeg *.bmp *.tif *.tiff);;"
               "Points (*.csv *.txt *.npy *.json);;All files (*)")


def importable(path: str | os.PathLike) -> bool:
    """Whether :func:`run_import` knows the file's type (for drag and drop)."""
    p = str(path)
    return p.lower().startswith("glyph:") or importers.file_kind(p) is not None or \
        Path(p).suffix.lower() in POINT_SUFFIXES


def _read(path: str, cancel: threading.Event | None = None) -> tuple[str, dict]:
    """(display name, ImportDialog keyword arguments) for a file or glyph spec:
    :func:`~fdstudio.ui.importing.reading.read_source`, looked up here at every read (tests
    replace it)."""
    return read_source(path, cancel)


#: How long a read may take before its progress dialog appears (ms): quick reads show
#: nothing; and how often the GUI thread looks at the worker (ms).
PROGRESS_DELAY_MS = 400
POLL_MS = 20

_CANCELLED = object()


def _progress_dialog(parent: QWidget | None, name: str) -> QProgressDialog:
    """The "Reading …" dialog with its Cancel button (tests replace it)."""
    box = QProgressDialog(f"Reading “{name}”…", "Cancel", 0, 0, parent)
    box.setWindowTitle("Import shape")
    box.setWindowModality(Qt.WindowModality.WindowModal)
    box.setMinimumDuration(PROGRESS_DELAY_MS)
    box.setAutoClose(False)
    box.setAutoReset(False)
    return box


def read_in_background(parent: QWidget | None, path: str) -> tuple[str, dict] | object:
    """:func:`_read` in a worker thread while the GUI stays live; the result, or
    ``_CANCELLED`` when the user pressed Cancel. The worker's exception is re-raised
    here, on the GUI thread."""
    if path.lower().startswith("glyph:"):
        return _read(path)
    cancel = threading.Event()
    pool = ThreadPoolExecutor(max_workers=1, thread_name_prefix="fdstudio-import")
    future: Future = pool.submit(_read, path, cancel)
    pool.shutdown(wait=False)  # the thread ends with its read; nothing waits for it
    progress = _progress_dialog(parent, Path(path).name)
    loop = QEventLoop()
    timer = QTimer()
    timer.setInterval(POLL_MS)

    def poll() -> None:
        if future.done() or progress.wasCanceled():
            loop.quit()

    timer.timeout.connect(poll)
    progress.canceled.connect(loop.quit)
    timer.start()
    progress.setValue(0)  # starts the minimum-duration clock
    if not future.done():
        loop.exec()
    timer.stop()
    cancelled = progress.wasCanceled()
    progress.reset()
    progress.deleteLater()
    if cancelled:
        cancel.set()  # an SVG stops between shapes; anything else just finishes unseen
        return _CANCELLED
    return future.result()


def _over_budget(document: Document, dialog: ImportDialog, n_new: int, parent) -> bool:
    """Whether the sequence the document would then hold (``n_new`` vertices in the
    imported shape) breaks the one frame budget; if so the user is told why."""
    other = "end" if dialog.which == "start" else "start"
    s = document.settings
    n = s.common_n or max(n_new, document.n(other))
    problem = limits.frame_budget_problem(s.frames, n)
    if problem:
        QMessageBox.critical(parent, "Import refused",
                             f"{dialog.name}: with this shape, {problem}. Choose a smaller "
                             f"N or fewer frames.")
    return bool(problem)


def _push(document: Document, dialog: ImportDialog, parent) -> bool:
    """The chosen shape (every contour, or one outline) becomes the target key, in one
    undoable step ("Import B"); a shape that cannot be made or would break a budget is
    one message, and the document stays as it was."""
    try:
        key = dialog.key()
    except ValueError as exc:
        QMessageBox.critical(parent, "Import failed", str(exc))
        return False
    if _over_budget(document, dialog, key.points.size, parent):
        return False
    try:
        command = ImportCommand(document, dialog.which, key, dialog.name)
    except ValueError as exc:  # KeyCommandError: not a valid key, the whole budget
        QMessageBox.critical(parent, "Import refused", f"{dialog.name}: {exc}")
        return False
    document.undo_stack.push(command)
    document.set_active(dialog.which)
    return True


def run_import(parent: QWidget | None, document: Document, path: str | None = None) -> bool:
    """Import a shape into ``document`` as one undoable command.

    Parameters
    ----------
    parent : the dialogs' parent (the main window).
    document : the Document to change.
    path : the file (or a ``glyph:`` spec); None asks with a file dialog.

    Returns
    -------
    True when a shape was imported; False when cancelled or refused (a refused file
    shows one critical message and leaves the document untouched).
    """
    if path is None:
        start = str(Path(document.path).parent) if document.path else ""
        path, _ = QFileDialog.getOpenFileName(parent, "Import shape", start, FILE_FILTER)
        if not path:
            return False
    path = str(path)
    try:
        result = read_in_background(parent, path)
        if result is _CANCELLED:
            return False
        name, kwargs = cast("tuple[str, dict]", result)  # anything but _CANCELLED is _read's
    except ValueError as exc:  # InputError and its subclasses, CurveError, SettingsError
        QMessageBox.critical(parent, "Import failed", str(exc))
        return False
    except Exception as exc:  # a loader bug must not take the window down
        QMessageBox.critical(parent, "Import failed",
                             f"{path}: unexpected error ({type(exc).__name__}: {exc})")
        return False
    dialog = ImportDialog(document, name, parent=parent, **kwargs)
    try:
        if dialog.exec() != QDialog.DialogCode.Accepted:
            return False
        return _push(document, dialog, parent)
    finally:
        dialog.deleteLater()


def run_glyph_import(parent: QWidget | None, document: Document, text: str | None = None
                     ) -> bool:
    """File ▸ Import Letter…: ask for a letter or short word, then as :func:`run_import`."""
    if text is None:
        text, ok = QInputDialog.getText(parent, "Import letter",
                                        f"Letter or short word (up to {limits.MAX_GLYPH_CHARS}"
                                        " characters); a font as \"Family\":text")
        if not ok or not text:
            return False
    spec = text if text.lower().startswith("glyph:") else f"glyph:{text}"
    return run_import(parent, document, spec)
