"""The import dialog: the options of one import, with a preview of the result.

:class:`ImportDialog` offers, for the source :func:`fdstudio.ui.import_dialog.run_import`
read: every contour with its holes, or one outline (picked from a list, or traced from an
image at a threshold); the target shape; N; "centre and scale to unit size" or "keep the
source's units". It asks :mod:`fdstudio.io` for outlines and does no maths itself.
"""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np
from PySide6.QtCore import QPointF, QSize, Qt, QTimer
from PySide6.QtGui import QColor, QIcon, QPainter, QPen
from PySide6.QtWidgets import (
    QButtonGroup,
    QCheckBox,
    QDialog,
    QDialogButtonBox,
    QFormLayout,
    QHBoxLayout,
    QLabel,
    QListWidget,
    QListWidgetItem,
    QPushButton,
    QRadioButton,
    QSlider,
    QSpinBox,
    QVBoxLayout,
    QWidget,
)

from fdstudio import core
from fdstudio.core import MAX_POINTS
from fdstudio.core.compound import MIN_CONTOUR_POINTS
from fdstudio.io.outline import Outline, ShapeImportError, finish
from fdstudio.io.registry import ShapeSource
from fdstudio.io.shapes import DEFAULT_COMPOUND_POINTS
from fdstudio.model import Document
from fdstudio.model.keyframes import Key

from .previews import draw_contours, draw_outline, mask_pixmap
from .reading import several_contours

if TYPE_CHECKING:  # pragma: no cover
    from fdstudio.io.raster import GrayImage

__all__ = ["ImportDialog", "KEEP_UNITS_TIP"]

_PREVIEW = 220
_THUMB = 56
_SLIDER_STEPS = 1000
KEEP_UNITS_TIP = ("Keep the drawing in its own coordinates (SVG user units, image or glyph "
                  "pixels, y up), so two drawings of one artboard keep their relative place "
                  "and size. Off (the default): every contour is centred and scaled to "
                  "radius 1 as a whole — as the CLI's --keep-units.")


class ImportDialog(QDialog):
    """Options for one import; :meth:`key` gives the key to import (every contour, or one
    outline: :meth:`shape` gives its vertices).

    Parameters
    ----------
    document : where the shape will go (its active shape is the default target and its
        N the default vertex count).
    name : the file or glyph name (dialog title, undo text).
    outlines : the candidate outlines (SVG, glyph, points file); or
    image : a :class:`fdstudio.io.raster.GrayImage` for the threshold preview.
    normalize : the initial state of "centre and scale to unit size".
    spec, whole : the spec :func:`fdstudio.io.shapes.load_compound` reads and the shape
        of every contour it gave (at its default budget); when that has several contours
        or a hole (:attr:`several_contours`), the dialog offers "Every contour (holes
        kept)" (chosen) or "One outline", and :meth:`every_contour_shape` reads ``spec``
        at the chosen total N.
    keep_units_fixed : the source always keeps its coordinates (a points file): "Keep
        the source's units" is checked and cannot be changed.
    source : the one read of ``spec`` (:func:`fdstudio.io.shapes.read_source`); every
        contour is taken from it at the chosen N, without reading the file again.
    """

    def __init__(self, document: Document, name: str, outlines: list[Outline] | None = None,
                 image=None, normalize: bool = True, parent: QWidget | None = None,
                 spec: str | None = None, whole: core.Shape | None = None,
                 keep_units_fixed: bool = False, source: ShapeSource | None = None) -> None:
        super().__init__(parent)
        self.document = document
        self.name = name
        self.outlines = list(outlines or [])
        self.image = image
        self.spec = spec
        self.source = source  # the one read of the source (None: read ``spec`` when asked)
        self._keep_units_fixed = keep_units_fixed
        self.whole = whole  # every contour at the default budget (None: one outline only)
        self._whole_cache: dict[tuple[str, int, bool], core.Shape | ValueError] = {}
        #: whether "Every contour (holes kept)" is offered: the source has several
        #: contours or a hole, and a spec to read them at the chosen N
        self.several_contours = (spec is not None and whole is not None
                                 and several_contours(whole))
        self._preview_image: GrayImage | None = None  # the image's, by _setup_image
        self._traced: Outline | None = None
        self.setWindowTitle(f"Import {name}")
        self._error = QLabel()
        self._error.setStyleSheet("color: #b00")
        self._error.setWordWrap(True)

        layout = QVBoxLayout(self)
        body = QHBoxLayout()
        layout.addLayout(body)
        self.source_label = QLabel()
        self.source_label.setMinimumSize(_PREVIEW, _PREVIEW)
        self.source_label.setAlignment(Qt.AlignmentFlag.AlignCenter)
        self.list = QListWidget()
        self.list.setIconSize(QSize(_THUMB, _THUMB))
        self.list.setMinimumWidth(240)
        self.threshold = QSlider(Qt.Orientation.Horizontal)
        self.threshold.setRange(0, _SLIDER_STEPS)
        self.threshold.setMinimumWidth(160)
        self.threshold_label = QLabel()
        self.otsu_button = QPushButton("Otsu")
        self.invert = QCheckBox("Invert (the light side is the shape)")
        left = QVBoxLayout()
        body.addLayout(left)
        self.every_contour = QRadioButton("Every contour (holes kept)")
        self.one_outline = QRadioButton("One outline")
        mode = QButtonGroup(self)
        mode.addButton(self.every_contour)
        mode.addButton(self.one_outline)
        if self.several_contours:
            assert whole is not None  # (several_contours: there is the whole shape)
            n_holes = sum(whole.holes)
            self.every_contour.setText(
                f"Every contour (holes kept): {len(whole)} contours, "
                f"{n_holes} hole{'s' if n_holes != 1 else ''}")
            self.every_contour.setChecked(True)
            left.addWidget(self.every_contour)
            left.addWidget(self.one_outline)
        else:
            self.one_outline.setChecked(True)
        if image is not None:
            left.addWidget(self.source_label)
            row = QHBoxLayout()
            row.addWidget(QLabel("Threshold"))
            row.addWidget(self.threshold, 1)
            row.addWidget(self.threshold_label)
            row.addWidget(self.otsu_button)
            left.addLayout(row)
            left.addWidget(self.invert)
        elif len(self.outlines) > 1:
            left.addWidget(QLabel(f"{len(self.outlines)} closed outlines — pick one:"))
            left.addWidget(self.list)

        right = QVBoxLayout()
        body.addLayout(right)
        self.result_label = QLabel()
        self.result_label.setMinimumSize(_PREVIEW, _PREVIEW)
        self.result_label.setAlignment(Qt.AlignmentFlag.AlignCenter)
        right.addWidget(self.result_label)
        self.info = QLabel()
        right.addWidget(self.info)
        form = QFormLayout()
        right.addLayout(form)
        self.to_start = QRadioButton("Start shape")
        self.to_end = QRadioButton("End shape")
        if document.key_count() > 2 or document.loop:
            # several keys: say which key each choice replaces (the current segment's ends)
            self.to_start.setText(f"Key {document.key_index('start') + 1} (start)")
            self.to_end.setText(f"Key {document.key_index('end') + 1} (end)")
        group = QButtonGroup(self)
        group.addButton(self.to_start)
        group.addButton(self.to_end)
        (self.to_start if document.active == "start" else self.to_end).setChecked(True)
        target = QHBoxLayout()
        target.addWidget(self.to_start)
        target.addWidget(self.to_end)
        form.addRow("Becomes the", target)
        self.n_spin = QSpinBox()
        self.n_spin.setRange(3, MAX_POINTS)
        self.n_label = QLabel("Vertices N")
        form.addRow(self.n_label, self.n_spin)
        self.normalize = QCheckBox("Centre and scale to unit size")
        self.normalize.setChecked(normalize)
        form.addRow("", self.normalize)
        self.keep_units = QCheckBox("Keep the source's units")
        self.keep_units.setToolTip(KEEP_UNITS_TIP)
        if keep_units_fixed:
            self.keep_units.setChecked(True)
            self.keep_units.setEnabled(False)
            self.keep_units.setToolTip("A points file always keeps its coordinates.")
        form.addRow("", self.keep_units)
        self._show_mode()
        self.n_spin.setValue(self._default_n(document.active))
        layout.addWidget(self._error)
        self.buttons = QDialogButtonBox(QDialogButtonBox.StandardButton.Ok
                                        | QDialogButtonBox.StandardButton.Cancel)
        self.buttons.accepted.connect(self.accept)
        self.buttons.rejected.connect(self.reject)
        layout.addWidget(self.buttons)

        self._timer = QTimer(self)
        self._timer.setSingleShot(True)
        self._timer.setInterval(60)
        self._timer.timeout.connect(self._retrace)
        if image is not None:
            self._setup_image()
        else:
            self._setup_outlines()
        self.n_spin.valueChanged.connect(self._update_result)
        self.normalize.toggled.connect(self._update_result)
        self.keep_units.toggled.connect(self._update_result)
        self.every_contour.toggled.connect(self._on_mode)
        self.to_start.toggled.connect(self._on_target)
        self._update_result()

    # -- set-up -----------------------------------------------------------------
    def _setup_outlines(self) -> None:
        for o in self.outlines:
            item = QListWidgetItem(QIcon(draw_outline(o.points, _THUMB, marks=False)),
                                   f"{o.label}\n{o.direction}, area {abs(o.area):.4g}")
            self.list.addItem(item)
        if self.outlines:
            best = max(range(len(self.outlines)), key=lambda i: abs(self.outlines[i].area))
            self.list.setCurrentRow(best)
        self.list.currentRowChanged.connect(self._update_result)

    def _setup_image(self) -> None:
        from fdstudio.io import raster

        img = self.image
        factor = max(1, int(np.ceil(np.sqrt(img.gray.size / 250_000))))
        self._preview_image = img if factor == 1 else raster.GrayImage(
            img.gray[::factor, ::factor], img.size, img.scale * factor, img.name, img.format)
        try:
            self._otsu = raster.otsu(img)
        except ShapeImportError as exc:
            self._otsu = 0.5
            self._error.setText(str(exc))
        self.set_threshold(self._otsu)
        self.invert.setChecked(raster.auto_invert(img, self._otsu))
        self.threshold.valueChanged.connect(self._on_threshold)
        self.invert.toggled.connect(lambda _: self._timer.start())
        self.otsu_button.clicked.connect(lambda: self.set_threshold(self._otsu))
        self._retrace()

    # -- reading the options ----------------------------------------------------
    @property
    def which(self) -> str:
        return "start" if self.to_start.isChecked() else "end"

    @property
    def offers_compound(self) -> bool:
        """:attr:`several_contours`, under its former name."""
        return self.several_contours

    @property
    def every(self) -> bool:
        """Whether the user chose every contour of the source (not one outline)."""
        return self.several_contours and self.every_contour.isChecked()

    def key(self) -> Key:
        """The key to import, in the mode chosen: every contour with its holes
        (:meth:`every_contour_shape`), or the one outline picked or traced, kept as drawn
        (:meth:`shape`).

        Raises
        ------
        ValueError (ShapeImportError, InputError) when the chosen options give no shape.
        """
        if self.every:
            return Key.from_shape(self.every_contour_shape())
        return Key.single(self.shape())

    def every_contour_shape(self) -> core.Shape:
        """Every contour to import: ``load_compound(spec)`` at the chosen total N and
        units (read once per choice; a points file at its own N: its vertices).

        Raises
        ------
        ValueError (InputError) when the source cannot give it (a budget too small …).
        """
        if self.spec is None:
            raise ShapeImportError(f"{self.name}: no compound shape to import")
        from fdstudio.io import importers
        from fdstudio.io.shapes import compound_of, read_source

        if self.source is None:
            self.source = read_source(self.spec)
        source = self.source
        side = ""
        if self.image is not None:  # the image at the dialog's threshold and side
            side = (f"threshold={self.threshold_value()!r},"
                    f"{'light' if self.invert.isChecked() else 'dark'}")
        choice = (side, self.n_spin.value(), self.keep_units.isChecked())
        got = self._whole_cache.get(choice)
        if got is None:
            total: int | None = choice[1]
            if self._keep_units_fixed and self.whole is not None and \
                    total == self.whole.points.size:
                total = None  # a points file at its own N keeps its vertices
            try:
                if side:  # the decoded image traced again, not the file read again
                    source = importers.image_source(
                        self.image, source.where,
                        importers.parse_image_options(Path(source.where), side))
                got = compound_of(source, total_points=total, keep_units=choice[2])
            except ValueError as exc:
                got = exc
            self._whole_cache[choice] = got
        if isinstance(got, ValueError):
            raise got
        return got

    def _preview_every_contour(self) -> core.Shape:
        """What the preview draws: :meth:`every_contour_shape`; for an image, every component
        and hole traced on the preview image at the threshold (reading the full image on
        every slider step would stall the window; OK reads it)."""
        if self.image is None:
            return self.every_contour_shape()
        from fdstudio.io import raster

        assert self._preview_image is not None  # an image's dialog: _setup_image set it
        outlines = raster.trace_compound(self._preview_image, self.threshold_value(),
                                         self.invert.isChecked())
        contours = [core.clean(o.points) for o in outlines]
        least = MIN_CONTOUR_POINTS * len(contours)
        total = self.n_spin.value()
        if total < least:
            raise ShapeImportError(f"{self.name}: {total} vertices are too few "
                                   f"for {len(contours)} contours (at least "
                                   f"{MIN_CONTOUR_POINTS} each: {least})")
        # the N vertices split over the contours by perimeter, as load_compound does
        counts = core.budget([core.perimeter(z) for z in contours], total)
        return core.Shape([core.to_common_n(z, int(k)) for z, k in
                           zip(contours, counts, strict=True)],
                          [bool(o.hole) for o in outlines])

    def _default_n(self, which: str) -> int:
        """The target's N; every contour: the CLI's default total (what ``load_compound``
        gives without a budget: 256 for a drawing, at least 16 a contour; a points file's
        own vertices), or the target's N if that is more (a drawing)."""
        n = self.document.n(which)
        if self.every and self.whole is not None:
            if self._keep_units_fixed:
                n = int(self.whole.points.size)
            else:
                n = max(n, DEFAULT_COMPOUND_POINTS, MIN_CONTOUR_POINTS * len(self.whole))
        return min(n, MAX_POINTS)

    def threshold_value(self) -> float:
        return self.threshold.value() / _SLIDER_STEPS

    def set_threshold(self, t: float) -> None:
        self.threshold.setValue(int(round(min(max(t, 0.0), 1.0) * _SLIDER_STEPS)))
        self._show_threshold()

    def selected_outline(self) -> Outline | None:
        if self.image is not None:
            return self._traced
        if not self.outlines:
            return None
        row = self.list.currentRow() if len(self.outlines) > 1 else 0
        return self.outlines[max(row, 0)]

    def shape(self) -> np.ndarray:
        """The vertices to import (N by arc length), tracing the full image if needed.

        Raises
        ------
        ShapeImportError when the chosen options give no usable outline.
        """
        outline = self.selected_outline()
        if self.image is not None:
            from fdstudio.io import raster

            outline = raster.trace(self.image, self.threshold_value(), self.invert.isChecked())
        if outline is None:
            raise ShapeImportError(f"{self.name}: no outline to import")
        return finish(outline.points, self.n_spin.value(), self.name, ShapeImportError,
                      self.normalize.isChecked())

    # -- reacting ---------------------------------------------------------------
    def _on_target(self) -> None:
        self.n_spin.setValue(self._default_n(self.which))

    def _show_mode(self) -> None:
        every = self.every
        self.n_label.setText("Total vertices N (all contours)" if every else "Vertices N")
        self.list.setEnabled(not every)
        self.normalize.setVisible(not every)
        self.keep_units.setVisible(every)

    def _on_mode(self, *_args) -> None:
        self._error.setText("")
        self._show_mode()
        self.n_spin.setValue(max(self.n_spin.value(), self._default_n(self.which))
                             if self.every else self._default_n(self.which))
        self._update_result()

    def _show_threshold(self) -> None:
        t = self.threshold_value()
        otsu = getattr(self, "_otsu", None)
        mark = " (Otsu)" if otsu is not None and abs(t - otsu) < 0.6 / _SLIDER_STEPS else ""
        self.threshold_label.setText(f"{t:.3f}{mark}")

    def _on_threshold(self, _value: int) -> None:
        self._show_threshold()
        self._timer.start()

    def _retrace(self) -> None:
        from fdstudio.io import raster

        img = self._preview_image
        assert img is not None  # (an image's dialog only: _setup_image set it)
        t, inv = self.threshold_value(), self.invert.isChecked()
        pix = mask_pixmap(raster.foreground(img, t, inv), img.gray, _PREVIEW)
        try:
            self._traced = raster.trace(img, t, inv)
            self._error.setText("")
        except ShapeImportError as exc:
            self._traced = None
            self._error.setText(str(exc))
        if self._traced is not None:  # the traced contour over the mask, in red
            z = self._traced.points
            s = pix.width() / (img.gray.shape[1] * img.scale)
            painter = QPainter(pix)
            painter.setRenderHint(QPainter.RenderHint.Antialiasing)
            painter.setPen(QPen(QColor(220, 30, 30), 1.5))
            step = max(1, z.size // 2000)
            pts = [QPointF(p.real * s, -p.imag * s) for p in z[::step]]
            painter.drawPolygon(pts)
            painter.end()
        self.source_label.setPixmap(pix)
        self._update_result()

    def _update_result(self, *_args) -> None:
        ok = self.buttons.button(QDialogButtonBox.StandardButton.Ok)
        if self.every:
            try:
                shape = self._preview_every_contour()
            except ValueError as exc:
                self._error.setText(str(exc))
                self.result_label.setPixmap(draw_contours(None, _PREVIEW))
                self.info.setText("no shape")
                ok.setEnabled(False)
                return
            self._error.setText("")
            ok.setEnabled(True)
            self.result_label.setPixmap(draw_contours(shape, _PREVIEW))
            n_holes = sum(shape.holes)
            self.info.setText(f"{len(shape)} contours ({n_holes} hole"
                              f"{'s' if n_holes != 1 else ''}), {shape.points.size} vertices"
                              + (" (preview of a reduced image)"
                                 if self._preview_image is not self.image else ""))
            return
        outline = self.selected_outline()
        if outline is None:
            self.result_label.setPixmap(draw_outline(None, _PREVIEW))
            self.info.setText("no outline")
            ok.setEnabled(False)
            return
        try:
            z = finish(outline.points, self.n_spin.value(), self.name, ShapeImportError,
                       self.normalize.isChecked())
        except ShapeImportError as exc:
            self._error.setText(str(exc))
            ok.setEnabled(False)
            return
        ok.setEnabled(True)
        self.result_label.setPixmap(draw_outline(z, _PREVIEW))
        self.info.setText(f"{z.size} vertices, {outline.direction}")
