"""File ▸ Export…: choose a format and its options, then write with progress and cancel.

The formats, their suffixes and which options apply come from the format table
(:data:`fdstudio.io.formats.FORMATS`); the writing itself is
:func:`fdstudio.io.export.export_frames` (and ``export_pair``), the same code path as
``fdstudio export``. The file name and the format combo stay in sync both ways: picking
a format changes the name's suffix, typing a name with a known suffix picks its format,
so a GIF is never written under a ``.png`` name. Existing files are replaced only after
asking; a cancelled or failed export leaves no partial file.
"""

from __future__ import annotations

import dataclasses
import os
from collections.abc import Sequence
from pathlib import Path
from typing import TYPE_CHECKING, cast

from PySide6.QtCore import Qt, QUrl
from PySide6.QtGui import QColor, QDesktopServices, QStandardItemModel
from PySide6.QtWidgets import (
    QApplication,
    QCheckBox,
    QColorDialog,
    QComboBox,
    QDialog,
    QDialogButtonBox,
    QDoubleSpinBox,
    QFileDialog,
    QFormLayout,
    QHBoxLayout,
    QLabel,
    QLineEdit,
    QMessageBox,
    QProgressDialog,
    QPushButton,
    QSpinBox,
    QVBoxLayout,
    QWidget,
)

from fdstudio.io import export as ex
from fdstudio.io.formats import FORMATS, InputError, detect_format, suffixes
from fdstudio.io.frame_render import Style
from fdstudio.io.limits import MAX_SIDE
from fdstudio.io.reporting import os_problem, write_problem
from fdstudio.model.frames import frame_store
from fdstudio.ui.folders import default_save_folder, remember_folder

if TYPE_CHECKING:  # pragma: no cover
    import numpy as np

__all__ = ["ExportDialog", "run_export", "perform_export", "default_folder", "ask_replace",
           "show_written", "written_text", "last_notice", "open_folder"]

_PAIRS = tuple(k for k, f in FORMATS.items() if f.pair)

#: The last choices of this session, so a second export starts where the first ended.
_last: dict = {}


class _ColourButton(QPushButton):
    def __init__(self, colour: str, tip: str) -> None:
        super().__init__()
        self.setToolTip(tip)
        self.setFixedWidth(64)
        self.set_colour(colour)
        self.clicked.connect(self._pick)

    def set_colour(self, colour: str) -> None:
        self._colour = QColor(colour).name()
        self.setStyleSheet(f"background-color: {self._colour}; border: 1px solid gray;")

    def colour(self) -> str:
        return self._colour

    def _pick(self) -> None:
        c = QColorDialog.getColor(QColor(self._colour), self, self.toolTip())
        if c.isValid():
            self.set_colour(c.name())


class ExportDialog(QDialog):
    """The export options; :meth:`request` reads them back."""

    def __init__(self, document, parent: QWidget | None = None, fmt: str | None = None) -> None:
        super().__init__(parent)
        self.document = document
        self.setWindowTitle("Export")
        # the whole animation: every segment of several keys, not only the current one
        frames = document.total_frames()
        self.format = QComboBox()
        video = ex.video_available()
        for key, row in FORMATS.items():
            self.format.addItem(f"{row.label} ({row.suffix})", key)
            if key == "mp4" and not video:
                i = self.format.count() - 1
                # a QComboBox's own model is a QStandardItemModel
                cast(QStandardItemModel, self.format.model()).item(i).setEnabled(False)
                self.format.setItemData(i, "Needs ffmpeg: install the optional extra "
                                           "(pip install fdstudio[video], imageio-ffmpeg) "
                                           "or an ffmpeg on PATH",
                                        Qt.ItemDataRole.ToolTipRole)
        self.path = QLineEdit()
        self.path.setToolTip("Where to write; a sequence writes NAME_0000.png … next to NAME")
        browse = QPushButton("Browse…")
        browse.clicked.connect(self._browse)
        self.width_ = self._spin(16, MAX_SIDE, 800, "Image width in pixels (a contact sheet's "
                                 "whole width)")
        self.height_ = self._spin(16, MAX_SIDE, 800, "Image height in pixels")
        self.margin = self._spin(0, 2000, 24, "Empty border around the drawing, pixels")
        self.stroke_width = QDoubleSpinBox()
        self.stroke_width.setRange(0, 100)
        self.stroke_width.setValue(2.0)
        self.stroke_width.setToolTip("Outline width in pixels (0: no outline)")
        self.stroke = _ColourButton("#1b1b1b", "Outline colour")
        self.fill_on = QCheckBox("fill")
        self.fill = _ColourButton("#f0a860", "Fill colour")
        self.background = _ColourButton("#ffffff", "Background colour")
        self.transparent = QCheckBox("transparent")
        self.transparent.setToolTip("No background (PNG, GIF and SVG keep the transparency)")
        self.first = self._spin(0, frames, 0, "First frame exported")
        self.last = self._spin(0, frames, frames, "Last frame exported")
        self.step = self._spin(1, max(frames, 1), 1, "Export every n-th frame")
        self.fps = QDoubleSpinBox()
        self.fps.setRange(0.5, 120)
        self.fps.setValue(document.view.fps)
        self.fps.setToolTip("Frames per second of the GIF or video")
        self.fixed_view = QCheckBox("one view for all frames")
        self.fixed_view.setChecked(True)
        self.fixed_view.setToolTip("Fit the bounding box of every frame, so nothing jumps")
        self.columns = self._spin(0, 1000, 0, "Contact sheet columns (0: a near-square grid)")
        self.columns.setSpecialValueText("auto")
        self.labels = QCheckBox("frame numbers")
        self.labels.setChecked(True)

        form = QFormLayout()
        form.addRow("Format", self.format)
        file_row = QHBoxLayout()
        file_row.addWidget(self.path, 1)
        file_row.addWidget(browse)
        form.addRow("File", file_row)
        form.addRow("Size", self._row(self.width_, QLabel("×"), self.height_, QLabel("px")))
        form.addRow("Margin", self._row(self.margin, QLabel("px")))
        form.addRow("Outline", self._row(self.stroke_width, QLabel("px"), self.stroke))
        form.addRow("Fill", self._row(self.fill_on, self.fill))
        form.addRow("Background", self._row(self.background, self.transparent))
        form.addRow("Frames", self._row(QLabel("from"), self.first, QLabel("to"), self.last,
                                        QLabel("every"), self.step))
        form.addRow("Speed", self._row(self.fps, QLabel("frames per second")))
        form.addRow("View", self.fixed_view)
        form.addRow("Contact sheet", self._row(self.columns, self.labels))
        buttons = QDialogButtonBox(QDialogButtonBox.StandardButton.Ok
                                   | QDialogButtonBox.StandardButton.Cancel)
        buttons.button(QDialogButtonBox.StandardButton.Ok).setText("Export")
        buttons.accepted.connect(self.accept)
        buttons.rejected.connect(self.reject)
        lay = QVBoxLayout(self)
        lay.addLayout(form)
        lay.addWidget(buttons)

        self._restore(fmt)
        self.format.currentIndexChanged.connect(self._on_format)
        self.path.textChanged.connect(self._on_path)
        self._on_format()

    @staticmethod
    def _spin(lo: int, hi: int, value: int, tip: str) -> QSpinBox:
        s = QSpinBox()
        s.setRange(lo, hi)
        s.setValue(value)
        s.setToolTip(tip)
        return s

    @staticmethod
    def _row(*widgets: QWidget) -> QHBoxLayout:
        row = QHBoxLayout()
        for w in widgets:
            row.addWidget(w)
        row.addStretch(1)
        return row

    def _restore(self, fmt: str | None) -> None:
        for key, value in _last.items():
            w = getattr(self, key, None)
            if isinstance(w, QSpinBox | QDoubleSpinBox) and key not in ("first", "last", "step"):
                w.setValue(value)
            elif isinstance(w, QCheckBox):
                w.setChecked(value)
            elif isinstance(w, _ColourButton):
                w.set_colour(value)
        key = fmt or _last.get("format", "png")
        i = self.format.findData(key)
        self.format.setCurrentIndex(max(i, 0))
        self.path.setText(_last.get("path_" + self.fmt()) or self._default_path())

    def fmt(self) -> str:
        return self.format.currentData()

    def _default_path(self) -> str:
        doc_path = self.document.path
        folder = default_folder(self.document)
        stem = Path(doc_path).stem if doc_path else "morph"
        row = FORMATS[self.fmt()]
        if row.kind == "sequence":
            return str(folder / f"{stem}-frames" / f"frame{row.suffix}")
        return str(folder / f"{stem}{row.suffix}")

    @staticmethod
    def _strip_suffix(name: str) -> str:
        for e in suffixes():
            if name.lower().endswith(e) and len(name) > len(e):
                return name[: -len(e)]
        return name

    def _on_format(self) -> None:
        """The format changed: give the file name its suffix; enable the options that apply."""
        fmt = self.fmt()
        row = FORMATS[fmt]
        text = self.path.text() or self._default_path()
        path = Path(text)
        try:
            matches = detect_format(text).key == fmt  # already its suffix (any case)
        except InputError:
            matches = False
        if not matches and not (row.kind == "sequence" and path.is_dir()):
            new = str(path.with_name(self._strip_suffix(path.name) + row.suffix))
            if new != text:
                self.path.blockSignals(True)
                self.path.setText(new)
                self.path.blockSignals(False)
        names = {o.name for o in row.options}
        for w in (self.width_, self.margin, self.stroke_width, self.stroke, self.fill_on,
                  self.fill, self.background, self.transparent, self.fixed_view):
            w.setEnabled("width" in names)
        # a contact sheet's height follows from its width and its grid
        self.height_.setEnabled("height" in names and "columns" not in names)
        self.fps.setEnabled("fps" in names)
        self.columns.setEnabled("columns" in names)
        self.labels.setEnabled("labels" in names)
        for w in (self.first, self.last, self.step):
            w.setEnabled("first" in names)

    def _on_path(self, text: str) -> None:
        """The file name changed: a known suffix picks its format (the combo follows)."""
        try:
            key = detect_format(text.strip()).key
        except InputError:
            return  # no suffix yet (still typing, or a folder): the format stays
        if key != self.fmt():
            i = self.format.findData(key)
            if i >= 0:
                self.format.setCurrentIndex(i)  # _on_format: the name has that suffix

    def choose_another_name(self) -> None:
        """After "Choose Another Name": propose a free name (``morph-2.gif``) and select
        its stem in the path field, ready to type over."""
        path = Path(self.path.text().strip())
        stem = self._strip_suffix(path.name)
        suffix = path.name[len(stem):]
        base = stem.rsplit("-", 1)[0] if stem.rsplit("-", 1)[-1].isdigit() else stem
        n = 2
        while True:
            candidate = path.with_name(f"{base}-{n}{suffix}")
            if not _name_taken(candidate.parent, f"{base}-{n}"):
                break
            n += 1
        self.path.setText(str(candidate))
        start = len(str(candidate)) - len(candidate.name)
        self.path.setFocus()
        self.path.setSelection(start, len(candidate.name) - len(suffix))

    def _browse(self) -> None:
        row = FORMATS[self.fmt()]
        pattern = " ".join(f"*{e}" for e in row.suffixes)
        name, _ = QFileDialog.getSaveFileName(self, "Export to", self.path.text(),
                                              f"{row.label} ({pattern})",
                                              options=QFileDialog.Option.DontConfirmOverwrite)
        if name:
            if not any(name.lower().endswith(e) for e in row.suffixes):
                name = self._strip_suffix(name) + row.suffix
            self.path.setText(name)

    def checked_path(self) -> str:
        """The file name, matching the chosen format (raises ValueError if it cannot)."""
        fmt = self.fmt()
        row = FORMATS[fmt]
        text = self.path.text().strip()
        if not text:
            return text
        if row.kind == "sequence" and Path(text).is_dir():
            return text
        try:
            key = detect_format(text).key
        except InputError:
            text += row.suffix  # no suffix: the format's
            key = fmt
        if key != fmt:
            raise ValueError(f"The file name {Path(text).name} is for {FORMATS[key].label}, "
                             f"but the format is {row.label}.")
        return text

    def request(self) -> tuple[str, str, ex.ExportOptions]:
        """(format, path, options) as chosen; raises ValueError for impossible choices."""
        style = Style(
            width=self.width_.value(), height=self.height_.value(),
            margin=float(self.margin.value()), stroke_width=self.stroke_width.value(),
            stroke=self.stroke.colour(), fill=self.fill.colour() if self.fill_on.isChecked()
            else None,
            background=None if self.transparent.isChecked() else self.background.colour(),
        )
        opts = ex.ExportOptions(
            style=style, first=self.first.value(), last=self.last.value(),
            step=self.step.value(), fps=self.fps.value(), fixed_view=self.fixed_view.isChecked(),
            columns=self.columns.value() or None, labels=self.labels.isChecked(),
            meta=_layout_meta(self.document),
        )
        return self.fmt(), self.checked_path(), opts

    def remember(self) -> None:
        text = self.path.text().strip()
        if text:
            p = Path(text)
            remember_folder(p / "_" if p.is_dir() else p)  # the folder of what was written
        for key in ("width_", "height_", "margin", "stroke_width", "fps", "columns"):
            _last[key] = getattr(self, key).value()
        for key in ("fill_on", "transparent", "fixed_view", "labels"):
            _last[key] = getattr(self, key).isChecked()
        for key in ("stroke", "fill", "background"):
            _last[key] = getattr(self, key).colour()
        _last["format"] = self.fmt()
        _last["path_" + self.fmt()] = self.path.text()


def _layout_meta(document) -> dict:
    """How the frames were made, and a compound animation's layout (so every format
    draws the contours with their holes, and the data files keep them)."""
    meta: dict = {"settings": document.settings.to_dict()}
    if document.key_count() > 2 or document.loop:
        # several keys: every segment's settings and where each key is (as the CLI writes
        # them), not only the segment under the playhead
        count = document.segment_count()
        meta.update(keys=[int(f) for f in document.key_frames()],
                    segments=[document.segment(i).settings.to_dict() for i in range(count)],
                    segment_frames=[document.segment(i).settings.frames for i in range(count)],
                    loop=bool(document.loop))
    offsets, holes = document.sequence_layout()
    if len(offsets) > 2:
        meta.update(offsets=[int(x) for x in offsets], holes=[bool(h) for h in holes])
    return meta


def default_folder(document) -> Path:
    """Where a new export goes: never into FD Studio's install (see :mod:`fdstudio.ui.folders`)."""
    return Path(default_save_folder(document.path or ""))


def _frames(document):
    z = frame_store(document).frames()  # the sequence the timeline already holds, if any
    return document.sequence() if z is None else z


#: outcomes of one export attempt
WRITTEN, FAILED, REPLACE, RENAME, CANCEL = "written", "failed", "replace", "rename", "cancel"

_notice: list[QMessageBox] = []  # the last "written" message, kept alive while shown


def ask_replace(parent: QWidget | None, what: str, count: int) -> str:
    """Ask what to do about files that exist: :data:`REPLACE`, :data:`RENAME` (choose
    another name) or :data:`CANCEL`. Choosing another name is the default."""
    box = QMessageBox(QMessageBox.Icon.Question, "Replace files?",
                      f"{what}\nReplace {'it' if count == 1 else 'them'}?",
                      QMessageBox.StandardButton.NoButton, parent)
    replace = box.addButton("Replace", QMessageBox.ButtonRole.DestructiveRole)
    rename = box.addButton("Choose Another Name", QMessageBox.ButtonRole.ActionRole)
    cancel = box.addButton(QMessageBox.StandardButton.Cancel)
    box.setDefaultButton(rename)
    box.setEscapeButton(cancel)
    box.exec()
    clicked = box.clickedButton()
    box.deleteLater()
    if clicked is replace:
        return REPLACE
    return RENAME if clicked is rename else CANCEL


def _name_taken(folder: Path, stem: str) -> bool:
    """Whether a file of an output named ``stem`` is there: ``stem.gif``, its companion
    ``stem.sprites.json``, a frame ``stem_0000.png`` …"""
    try:
        return any(e.name.startswith((stem + ".", stem + "_")) for e in os.scandir(folder))
    except OSError:
        return False


def replace_question(existing: list[Path], old: list[Path]) -> str:
    """What Replace would replace (every file named, up to four) and remove:
    "a.sprites.png and a.sprites.json already exist." …"""
    def names(paths: list[Path]) -> str:
        shown = [p.name for p in paths]
        return shown[0] if len(shown) == 1 else ", ".join(shown[:-1]) + " and " + shown[-1]

    parts = []
    if len(existing) == 1:
        parts.append(f"{existing[0].name} already exists.")
    elif 1 < len(existing) <= 4:
        parts.append(f"{names(existing)} already exist.")
    elif existing:
        parts.append(f"{len(existing)} of the files (such as {existing[0].name}) already "
                     "exist.")
    if old:
        which = names(old) if len(old) <= 4 else f"{old[0].name} … {old[-1].name}"
        frames = "frame" if len(old) == 1 else f"{len(old)} frames"
        parts.append(f"Replacing also removes the earlier {frames} of this sequence that "
                     f"this export does not write ({which}).")
    return " ".join(parts)


def written_text(paths: list[Path]) -> str:
    """"Wrote morph.gif (1.2 MB) in /home/me/Documents." or "Wrote 20 files, frame_0000.png
    … frame_0019.png, in …"."""
    folder = paths[0].parent
    if len(paths) == 1:
        size = paths[0].stat().st_size if paths[0].exists() else 0
        return f"Wrote {paths[0].name} ({_size(size)}) in {folder}."
    total = sum(p.stat().st_size for p in paths if p.exists())
    return (f"Wrote {len(paths)} files, {paths[0].name} … {paths[-1].name} ({_size(total)}), "
            f"in {folder}.")


def _size(n: float) -> str:
    for unit in ("bytes", "kB", "MB", "GB"):
        if n < 1000 or unit == "GB":
            return f"{n:.0f} {unit}" if unit == "bytes" else f"{n:.1f} {unit}"
        n /= 1000
    return f"{n} bytes"


def open_folder(folder: Path) -> bool:
    """Show ``folder`` in the system's file manager."""
    return QDesktopServices.openUrl(QUrl.fromLocalFile(str(folder)))


def show_written(parent: QWidget | None, paths: list[Path]) -> QMessageBox:
    """Say what was written, with an "Open Folder" button; not modal (the work goes on)."""
    box = QMessageBox(QMessageBox.Icon.Information, "Export finished", written_text(paths),
                      QMessageBox.StandardButton.Ok, parent)
    box.setObjectName("export_written")
    button = box.addButton("Open Folder", QMessageBox.ButtonRole.ActionRole)
    folder = paths[0].parent
    # ActionRole closes the box too; the folder opens on the click
    button.clicked.connect(lambda: open_folder(folder))
    box.setModal(False)
    box.setAttribute(Qt.WidgetAttribute.WA_DeleteOnClose)
    _notice[:] = [box]
    box.show()
    return box


def last_notice() -> QMessageBox | None:
    """The last "Export finished" message (tests, scripts)."""
    return _notice[-1] if _notice else None


def perform_export(parent: QWidget | None, document, fmt: str, path: str,
                   options: ex.ExportOptions) -> bool:
    """Write with a progress dialog; ask before replacing files. Returns True if written
    (and then says so, with an "Open Folder" button: :func:`show_written`)."""
    return _perform(parent, document, fmt, path, options) == WRITTEN


def _perform(parent: QWidget | None, document, fmt: str, path: str,
             options: ex.ExportOptions) -> str:
    """:data:`WRITTEN`, :data:`FAILED`, or the user's :data:`RENAME` / :data:`CANCEL` at
    the replace question (the export dialog then stays open)."""
    if not path:
        QMessageBox.warning(parent, "Export", "Choose a file to export to.")
        return FAILED
    frames: np.ndarray | None = None
    try:
        if fmt in _PAIRS:
            indices: Sequence[int] = [0, 1]
        else:
            frames = _frames(document)
            indices = ex.frame_indices(frames.shape[0], options)
            # every budget (io.limits) before a file name is made: a sequence is one a frame
            ex.check_request(FORMATS[fmt], frames.shape[0], options, frames.shape[1])
        # every file of the output (companions such as a sprite atlas too), and the
        # earlier frames of a sequence that Replace removes: the same rule as the CLI's
        targets = ex.planned_outputs(path, fmt, indices, options)
        old = ex.old_frames(path, fmt, indices)
    except (ex.ExportError, ValueError) as exc:
        QMessageBox.warning(parent, "Export", str(exc))
        return FAILED
    existing = [p for p in targets if p.is_symlink() or p.exists()]
    if existing or old:
        choice = ask_replace(parent, replace_question(existing, old), len(existing) + len(old))
        if choice != REPLACE:
            return choice  # RENAME or CANCEL: back to the export dialog
        options = dataclasses.replace(options, overwrite=True)
    folder = targets[0].parent
    made_folder = not folder.exists()
    if made_folder:
        try:
            folder.mkdir(parents=True)
        except OSError as exc:
            QMessageBox.warning(parent, "Export",
                                f"Cannot make the folder {folder}: {os_problem(exc)}")
            return FAILED
    dialog = QProgressDialog("Exporting…", "Cancel", 0, 100, parent)
    dialog.setWindowTitle("Export")
    dialog.setWindowModality(Qt.WindowModality.WindowModal)
    dialog.setMinimumDuration(300)
    dialog.setAutoClose(False)
    dialog.setAutoReset(False)

    def progress(done: int, total: int) -> bool:
        dialog.setMaximum(max(total, 1))
        dialog.setValue(min(done, total))
        dialog.setLabelText(f"Exporting {done}/{total}…")
        QApplication.processEvents()
        return not dialog.wasCanceled()

    ok = False
    try:
        if fmt in _PAIRS:
            a, b = document.matched_pair()
            ex.export_pair(a, b, path, fmt, overwrite=options.overwrite, meta=options.meta)
        else:
            assert frames is not None  # (not a pair: read above)
            ex.export_frames(frames, path, fmt, options, progress)
        ok = True
    except ex.ExportCancelled:
        ok = False
    except (ex.ExportError, ValueError, OSError) as exc:
        # a system error in words, naming the file it is about (the atlas, not the sheet)
        words = (write_problem(exc, path) if isinstance(exc, OSError) and exc.errno is not None
                 else str(exc))
        QMessageBox.warning(parent, "Export failed", words)
    finally:
        dialog.close()
        dialog.deleteLater()
        if not ok and made_folder:
            try:
                os.rmdir(folder)  # only if still empty
            except OSError:
                pass
    if not ok:
        return FAILED
    written = [t for t in targets if t.exists()]
    show_written(parent, written or targets)
    return WRITTEN


def run_export(parent: QWidget | None, document, fmt: str | None = None) -> bool:
    """Show the export dialog and write what it asks for.

    Parameters
    ----------
    parent : the window the dialogs belong to.
    document : the Document whose frames (or matched pair) are written.
    fmt : a format key of :data:`fdstudio.io.export.FORMATS` to start with.

    Returns
    -------
    True when files were written.
    """
    dlg = ExportDialog(document, parent, fmt)
    try:
        while dlg.exec() == QDialog.DialogCode.Accepted:
            try:
                fmt_, path, options = dlg.request()
            except ValueError as exc:
                QMessageBox.warning(dlg, "Export", str(exc))
                continue
            dlg.remember()
            result = _perform(parent, document, fmt_, path, options)
            if result == RENAME:
                dlg.choose_another_name()
                continue
            if result == CANCEL:
                continue  # the dialog again, as it was
            return result == WRITTEN
        return False
    finally:
        dlg.deleteLater()
