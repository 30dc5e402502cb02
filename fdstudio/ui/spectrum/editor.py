"""The spectrum pane: grab a frequency, push or pull the circle (paper §2).

``SpectrumEditor(document)`` shows the active shape's |c(k)| and θ(k), the selected c(k)
in the complex plane with exact fields, filters and epicycles. Gestures become commands
on ``document.undo_stack``; drags preview through ``document.preview_shape`` and push one
command at release (architecture.md). It redraws only from the Document's signals and
never talks to another pane; its display choices live in ``document.view`` (a
:class:`~fdstudio.model.view_state.ViewState`), its filter preview in
``document.filter_preview`` (transient, not saved).

On a key of several contours (issue 12 §3) a contour picker in the header chooses the one whose
c(k) is shown and edited (each contour has its own spectrum, at its own N); edits
resynthesise that contour only. The other shape's ghost is its contour at the same place
(its last when it has fewer).

This module builds the pane and redraws it; the shown contour and its spectrum are
:mod:`fdstudio.ui.spectrum.contours`, the gestures :mod:`fdstudio.ui.spectrum.gestures`,
the edits :mod:`fdstudio.ui.spectrum.edits`, the menu :mod:`fdstudio.ui.spectrum.menu`.
"""

from __future__ import annotations

import numpy as np
from PySide6.QtCore import Qt, Signal
from PySide6.QtWidgets import (
    QCheckBox,
    QComboBox,
    QFrame,
    QHBoxLayout,
    QLabel,
    QScrollArea,
    QSizePolicy,
    QSplitter,
    QTabWidget,
    QVBoxLayout,
    QWidget,
)

from fdstudio.core.teaching import (
    extrema_sentence,
    format_k,
    frequency_bounds,
    frequency_sentence,
)
from fdstudio.model import Document
from fdstudio.model.document import other
from fdstudio.model.view_state import SPECTRUM_RANGES

from . import menu
from .complex_view import ComplexPlaneView
from .contours import ContourSpectra
from .drag import CoefficientDrag
from .edits import NUDGE_AMPLITUDE, NUDGE_PHASE_DEG, CoefficientEdits
from .epicycles import EpicycleView
from .filters import FilterPanel
from .gestures import SpectrumGestures
from .inspector import CoefficientInspector
from .plots import SpectrumPlots

__all__ = ["SpectrumEditor", "VIEW_FIELDS", "NUDGE_AMPLITUDE", "NUDGE_PHASE_DEG"]

#: The pane's display choices: fields of the document's saved view state.
VIEW_FIELDS = ("spectrum_log", "spectrum_degrees", "spectrum_show_c0", "spectrum_ghost",
               "spectrum_range")

PUSH_PULL_HELP = (
    "<b>Spectrum: push and pull the circle.</b><br>Each stem is one Fourier descriptor "
    "c(k) = (1/N)·Σ z[i]·e<sup>−2πi·ik/N</sup> of the active shape (vertices counted from "
    "0). c(1) alone is a circle. Adding c(k) for k ≥ 2 <i>pushes</i> the circle at k − 1 "
    "points; c(k) for k ≤ −1 <i>pulls</i> it at 1 − k points, evenly spaced (Bertrand, "
    "Queval &amp; Maître 1981, section 2). Its phase θ(k) rotates the pattern. The markers of the "
    "teaching overlay in the curve editor sit where |z − c(0)| is largest.<br>Drag a stem "
    "tip up or down to set |c(k)| (θ kept), a phase point to set θ(k) (|c| kept). Click "
    "selects k; ←/→ step k, ↑/↓ nudge |c(k)|, Shift+↑/↓ nudge θ(k); Esc cancels a drag.")


def _complex_text(v: complex, scale: float) -> str:
    """``a + bi`` with parts below rounding noise of the shape's scale shown as 0."""
    scale = max(scale, abs(v))
    re = 0.0 if abs(v.real) < 1e-12 * scale else v.real
    im = 0.0 if abs(v.imag) < 1e-12 * scale else v.imag
    return f"{re:.4g} {'−' if im < 0 else '+'} {abs(im):.4g}i"


#: the lower tabs, in order (each page is a scroll area around the named widget)
_TABS = ("coefficient", "filters", "epicycles")
#: a lower tab's least height: two rows of fields, the rest scrolls (a 1024×700 screen)
SCROLL_MIN_HEIGHT = 48


def _scrolled(widget: QWidget) -> QScrollArea:
    area = QScrollArea()
    area.setWidget(widget)
    area.setWidgetResizable(True)
    area.setFrameShape(QFrame.Shape.NoFrame)
    area.setMinimumHeight(SCROLL_MIN_HEIGHT)
    return area


class SpectrumEditor(SpectrumGestures, ContourSpectra, CoefficientEdits, QWidget):
    """The spectrum pane (menu "Frequency").

    Signals
    -------
    status_message(str) : a sentence for the status bar (selection, hover, drags).
    contour_changed(j) : the contour of a compound key shown here changed (the teaching
        overlay can follow it).
    """

    status_message = Signal(str)
    contour_changed = Signal(int)

    def __init__(self, document: Document, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.document = document
        self._drag = CoefficientDrag(document)
        self._drag_kind = ""
        self._press = (0.0, 0.0)
        self._start_theta = 0.0
        self._start_y = 0.0
        self._restore_auto_y = True
        self._applied: dict[str, object] = {}
        self._n = 0
        self._hover_k: int | None = None
        self.contour = 0  # the contour of a compound key whose c(k) is shown
        self._tracks_cache: tuple | None = None  # see _tracks
        self._spectra: dict[tuple, np.ndarray] = {}
        self.setFocusPolicy(Qt.FocusPolicy.StrongFocus)
        self.setWhatsThis(PUSH_PULL_HELP)

        # -- controls row
        self.range_box = QComboBox()
        for r in SPECTRUM_RANGES:
            self.range_box.addItem("all" if r == "all" else f"±{r}", r)
        self.range_box.setToolTip("Quick k range of the plots (wheel zooms, drag pans).")
        self.range_box.setWhatsThis("Range: show k from −r to r, or every frequency of the "
                                    "shape (−N/2+1 … N/2). Zoom with the wheel, pan by dragging "
                                    "the background.")
        self.log_box = QCheckBox("log")
        self.log_box.setToolTip("Logarithmic amplitude axis (small harmonics become visible).")
        self.log_box.setWhatsThis("Log scale: |c(k)| on a log axis, down to 10⁻¹² of the "
                                  "largest; dragging a tip then scales |c(k)| by decades.")
        self.unit_box = QComboBox()
        self.unit_box.addItem("degrees", True)
        self.unit_box.addItem("radians", False)
        self.unit_box.setToolTip("Unit of the phase θ(k), in the plot and the inspector.")
        self.unit_box.setWhatsThis(self.unit_box.toolTip())
        self.c0_box = QCheckBox("c(0)")
        self.c0_box.setToolTip("Show c(0), the position (centroid), apart from the plots.")
        self.c0_box.setWhatsThis("c(0) is the centroid of the vertices; the interpolation "
                                 "moves it apart from the shape, so it is not a "
                                 "stem. Select k = 0 (click at 0 or ←/→) to edit it.")
        self.ghost_box = QCheckBox("ghost other")
        self.ghost_box.setToolTip("Ghost the other shape's spectrum behind this one.")
        self.ghost_box.setWhatsThis("Ghost: the other shape's |c(k)| and θ(k), faint, for "
                                    "comparison; in the complex plane its c(k) is a ring.")
        self.c0_label = QLabel()
        self.c0_label.setToolTip("c(0): the position of the shape (its centroid).")
        self.c0_label.setTextInteractionFlags(Qt.TextInteractionFlag.TextSelectableByMouse)
        # its text grows with the digits of c(0): it may be cut, never widen the pane
        self.c0_label.setSizePolicy(QSizePolicy.Policy.Ignored, QSizePolicy.Policy.Preferred)
        self.contour_box = QComboBox()
        self.contour_box.setToolTip("The contour whose c(k) is shown and edited (a shape of "
                                    "several contours: each has its own spectrum)")
        self.contour_box.setWhatsThis("Contour: a shape of several contours (a letter with "
                                      "holes, a logo) has one spectrum per contour; choose "
                                      "the one shown and edited here. Its N is its own "
                                      "vertex count.")
        self.contour_box.setVisible(False)
        # a narrow picker: the header must not widen the pane (the window fits 1024 px)
        self.contour_box.setSizeAdjustPolicy(
            QComboBox.SizeAdjustPolicy.AdjustToMinimumContentsLengthWithIcon)
        self.contour_box.setMinimumContentsLength(9)
        top = QHBoxLayout()
        top.setContentsMargins(2, 2, 2, 0)
        for w in (self.contour_box, QLabel("range"), self.range_box, self.log_box,
                  QLabel("θ in"), self.unit_box, self.ghost_box, self.c0_box):
            top.addWidget(w)
        top.addStretch(1)
        top.addWidget(self.c0_label)

        # -- plots, complex plane, inspector, filters, epicycles
        self.plots = SpectrumPlots()
        self.plots.setFocusPolicy(Qt.FocusPolicy.StrongFocus)
        self.plots.setWhatsThis(PUSH_PULL_HELP)
        self.plots.setToolTip("Drag a tip (|c(k)|) or a phase point (θ(k)); click selects k; "
                              "Shift+F1 for more.")
        self.complex_view = ComplexPlaneView()
        self.complex_view.setFocusPolicy(Qt.FocusPolicy.StrongFocus)
        self.complex_view.setWhatsThis(
            "The selected c(k) as a point of the complex plane: its distance to the origin is "
            "|c(k)|, its angle θ(k). Drag it to set both at once (one undo step, Esc cancels). "
            "The square is the value when the shape was loaded (Restore).")
        self.inspector = CoefficientInspector()
        self.filters = FilterPanel()
        self.epicycles = EpicycleView(document)
        self.epicycles.source = self  # draws the selected contour
        coeff = QWidget()
        row = QHBoxLayout(coeff)
        row.setContentsMargins(0, 0, 0, 0)
        row.addWidget(self.complex_view, 1)
        row.addWidget(self.inspector, 1)
        self.tabs = QTabWidget()
        # on a small screen the tabs scroll rather than push the window past it
        self.tabs.addTab(_scrolled(coeff), "c(k)")
        self.tabs.addTab(_scrolled(self.filters), "Filters")
        self.tabs.addTab(_scrolled(self.epicycles), "Epicycles")
        self.tabs.setTabToolTip(0, "The selected coefficient: complex plane and exact fields.")
        self.tabs.setTabToolTip(1, "Low-pass (cast replication) and keep-the-n-largest.")
        self.tabs.setTabToolTip(2, "The shape drawn by rotating phasors.")
        self.tabs.setToolTip("The selected c(k), filters and epicycles.")
        self.tabs.setWhatsThis("c(k): the selected coefficient in the complex plane, with exact "
                               "fields and Zero / Restore / Copy. Filters: low-pass (the "
                               "paper's cast replication) and keep the n largest, previewed "
                               "dashed in the curve editor. Epicycles: the shape drawn by a "
                               "chain of rotating phasors.")
        split = QSplitter(Qt.Orientation.Vertical)
        split.addWidget(self.plots)
        split.addWidget(self.tabs)
        split.setStretchFactor(0, 3)
        split.setStretchFactor(1, 2)
        split.setChildrenCollapsible(False)
        lay = QVBoxLayout(self)
        lay.setContentsMargins(0, 0, 0, 0)
        lay.addLayout(top)
        lay.addWidget(split, 1)

        self._actions = menu.build_actions(self)

        # -- wiring: widgets → intents
        self.range_box.currentIndexChanged.connect(
            lambda *_: document.set_view(spectrum_range=self.range_box.currentData()))
        self.contour_box.activated.connect(lambda i: self.set_contour(i))
        self.log_box.toggled.connect(lambda on: document.set_view(spectrum_log=on))
        self.unit_box.currentIndexChanged.connect(
            lambda *_: document.set_view(spectrum_degrees=bool(self.unit_box.currentData())))
        self.c0_box.toggled.connect(lambda on: document.set_view(spectrum_show_c0=on))
        self.ghost_box.toggled.connect(lambda on: document.set_view(spectrum_ghost=on))
        for kind, item in (("amp", self.plots.tips), ("phase", self.plots.phase_points),
                           ("complex", self.complex_view.handle)):
            item.sigHandleDragStarted.connect(lambda k, p, kind=kind: self._begin_drag(kind, k, p))
            item.sigHandleDragged.connect(self._drag_to)
            item.sigHandleDragFinished.connect(self._end_drag)
        self.plots.scene().sigMouseClicked.connect(self._on_plot_clicked)
        self.plots.scene().sigMouseMoved.connect(self._on_plot_hover)
        self.inspector.value_edited.connect(self._on_field_edited)
        self.inspector.zero_requested.connect(self.zero_selected)
        self.inspector.restore_requested.connect(self.restore_selected)
        self.inspector.copy_requested.connect(self.copy_selected)
        self.filters.preview_changed.connect(self._sync_filter_preview)
        self.filters.apply_lowpass.connect(self.apply_lowpass)
        self.filters.apply_keep.connect(self.apply_keep_largest)
        self.tabs.currentChanged.connect(self._on_tab_changed)
        for w in (self.plots, self.complex_view):
            w.installEventFilter(self)
            w.viewport().installEventFilter(self)

        # -- wiring: document → redraw
        document.shape_changed.connect(self._on_shape_changed)
        document.active_changed.connect(self._on_active_changed)
        document.selected_k_changed.connect(self._on_selected_k_changed)
        document.document_reset.connect(self._on_document_reset)
        # another key edited: its c(k), not the last key's, is said in the status bar
        document.current_key_changed.connect(self._on_current_key_changed)
        document.view_changed.connect(self._on_view_changed)
        document.filter_preview_changed.connect(self._on_filter_preview_changed)
        self._apply_view(force=True)
        self._on_filter_preview_changed()
        self._refresh_all()

    # == reading =====================================================================
    def menu_actions(self) -> list:
        """The "Frequency" menu (separators included as separator actions)."""
        return list(self._actions.values())

    def action(self, name: str):
        """One menu action by name (``log``, ``show_c0``, ``ghost``, ``range_16``, ``zero``,
        ``restore``, ``copy``, ``lowpass``, ``keep``, ``epicycles``)."""
        return self._actions[name]

    def selected_k(self) -> int:
        """The document's selected k, clamped to the shown spectrum's frequencies."""
        lo, hi = frequency_bounds(self.spectrum_n())
        return int(min(max(self.document.selected_k, lo), hi))

    # == the contour picker (shown for a key of several contours) ========================
    def set_contour(self, j: int) -> None:
        """Show (and edit) contour j of the active shape."""
        key = self._shape_key()
        j = int(min(max(j, 0), len(key.holes) - 1))
        if j != self.contour:
            self.contour = j
            self._refresh_all()
            self.contour_changed.emit(j)
        self._sync_contour_box()

    def _contour_labels(self) -> list[str]:
        """The contour picker's entries for the active key ("2: hole, N 64"); none when it
        has one contour (there is nothing to pick)."""
        key = self._shape_key()
        if len(key.holes) < 2:
            return []
        return [f"{j + 1}: {'hole' if hole else 'outer'}, N {key.offsets[j + 1] - key.offsets[j]}"
                for j, hole in enumerate(key.holes)]

    def _sync_contour_box(self) -> None:
        key = self._shape_key()
        box = self.contour_box
        box.blockSignals(True)
        box.clear()
        if self.contour >= len(key.holes):
            self.contour = 0
        labels = self._contour_labels()
        for j, text in enumerate(labels):
            box.addItem(text, j)
        box.setCurrentIndex(self.contour if labels else -1)
        box.setVisible(bool(labels))
        box.blockSignals(False)

    def _view_value(self, key: str):
        return getattr(self.document.view, key)

    # == document → view ================================================================
    def _on_shape_changed(self, which: str) -> None:
        if which == self.document.active:
            box = self.contour_box
            if [box.itemText(j) for j in range(box.count())] != self._contour_labels():
                self._sync_contour_box()  # the key's contours, roles or vertex counts changed
            self._update_spectrum()
        else:
            if self._view_value("spectrum_ghost"):
                self._update_ghost()
            self._update_selection()

    def _on_active_changed(self, which: str) -> None:
        self._refresh_all()

    def _on_current_key_changed(self, _i: int) -> None:
        self._refresh_all()

    def _on_selected_k_changed(self, k: int) -> None:
        self._update_selection()
        self.status_message.emit(self._sentence(self.selected_k()))

    def _on_document_reset(self) -> None:
        self._n = 0
        self._sync_filter_preview()  # a preview saved with a project is not shown by itself
        self._apply_view(force=True)
        # a new or opened document shows its first outer contour (a "B" whose holes come
        # first opens on its outline, not on a small hole)
        self.contour = self.first_outer_contour()
        self._refresh_all()
        self.contour_changed.emit(self.contour)

    def _on_view_changed(self, _name: str = "") -> None:
        self._apply_view()

    def _on_filter_preview_changed(self) -> None:
        preview = self.document.filter_preview
        nu = preview[1] if preview is not None and preview[0] == "nu" else None
        if ("filter_nu", nu) not in self._applied.items():
            self._applied["filter_nu"] = nu
            self.plots.set_filter_nu(nu)

    def _apply_view(self, force: bool = False) -> None:
        """Apply the display choices stored in ``document.view`` (only those that changed)."""
        view = {key: self._view_value(key) for key in VIEW_FIELDS}
        changed = {k: v for k, v in view.items() if force or self._applied.get(k) != v}
        if not changed:
            return
        self._applied.update(changed)
        # the range actions are left unblocked: their exclusive group needs the signals
        # (they act on ``triggered``, which setChecked does not send)
        widgets = (self.range_box, self.log_box, self.unit_box, self.c0_box, self.ghost_box,
                   *(a for name, a in self._actions.items() if not name.startswith("range_")))
        for w in widgets:
            w.blockSignals(True)
        self.log_box.setChecked(bool(view["spectrum_log"]))
        self.unit_box.setCurrentIndex(0 if view["spectrum_degrees"] else 1)
        self.c0_box.setChecked(bool(view["spectrum_show_c0"]))
        self.ghost_box.setChecked(bool(view["spectrum_ghost"]))
        i = self.range_box.findData(str(view["spectrum_range"]))
        self.range_box.setCurrentIndex(i if i >= 0 else 1)
        menu.sync_actions(self._actions, view)
        for w in widgets:
            w.blockSignals(False)
        if "spectrum_log" in changed:
            self.plots.set_log(bool(view["spectrum_log"]))
        if "spectrum_degrees" in changed:
            self.plots.set_degrees(bool(view["spectrum_degrees"]))
            self.inspector.set_degrees(bool(view["spectrum_degrees"]))
        if "spectrum_show_c0" in changed:
            self.c0_label.setVisible(bool(view["spectrum_show_c0"]))
        if "spectrum_ghost" in changed:
            self._update_ghost()
        if "spectrum_range" in changed:
            self._apply_range()
        if not force:
            self._update_selection()

    def _apply_range(self) -> None:
        kmin, kmax = frequency_bounds(self.spectrum_n())
        lo, hi = kmin - 0.5, kmax + 0.5
        r = str(self._view_value("spectrum_range"))
        if r != "all":
            half = float(r) + 0.5
            lo, hi = max(lo, -half), min(hi, half)
        self.plots.set_x_range(lo, hi)
        self.plots.set_auto_y(True)

    def _refresh_all(self) -> None:
        self._sync_contour_box()
        self.plots.set_shape_color(self.document.active)
        self.complex_view.set_other_color(other(self.document.active))
        self._update_spectrum()
        self._update_ghost()
        self.status_message.emit(self._sentence(self.selected_k()))

    def _update_spectrum(self) -> None:
        c = self.spectrum()
        n = c.size
        kmin, kmax = frequency_bounds(n)
        if n != self._n:
            self._n = n
            self.plots.set_x_limits(kmin - 1.0, kmax + 1.0)
            self._apply_range()
        self.plots.set_spectrum(c)
        self.c0_label.setText(f"c(0) = {_complex_text(complex(c[0]), float(self.plots.top()))}")
        if self.current_tab() == "filters":
            self.filters.set_spectrum(c)
        self._update_selection()

    def _update_ghost(self) -> None:
        if not self._view_value("spectrum_ghost"):
            self.plots.set_ghost(None)
            return
        c = self.spectrum(other(self.document.active))
        self.plots.set_ghost(c if c.size else None)

    def _update_selection(self) -> None:
        k = self.selected_k()
        v = self._value(k)
        self.plots.set_selected(k)
        ghost = bool(self._view_value("spectrum_ghost"))
        other_v = self._other_value(k)
        self.complex_view.set_values(k, v, self._reference_value(k), other_v if ghost else None,
                                     scale=float(self.plots.top()))
        deg = bool(self._view_value("spectrum_degrees"))
        shown = self._shown_value(v)
        re, im = shown.real, shown.imag
        amp = abs(v) if shown else 0.0
        # the phase of rounding noise means nothing, nor does a part that is noise: 0.15 +
        # 2e-17i reads θ = 0, not 1.3e-14°
        theta = float(np.angle(shown)) if amp else 0.0
        self.inspector.set_values(k, amp, np.degrees(theta) if deg else theta, re, im,
                                  other(self.document.active), other_v is not None)
        menu.update_texts(self._actions, format_k(k), other(self.document.active))

    def _shown_value(self, v: complex) -> complex:
        """``v`` as shown: a part below FFT rounding of the shape's scale reads 0 (the
        document keeps it exact)."""
        noise = 1e-12 * max(self.plots.top(), abs(v))
        re, im = (0.0 if abs(x) < noise else x for x in (v.real, v.imag))
        return complex(re, im)

    def _sentence(self, k: int) -> str:
        v = self._value(k)
        c = self.spectrum()
        if k in (0, 1) or abs(k) >= c.size:
            said = frequency_sentence(k)
        else:  # where c(k) pushes the circle out and where it pulls it in (docs/math.md §2)
            said = extrema_sentence(c.size, complex(c[1]), complex(c[k]), k)
        shown = self._shown_value(v)
        if not shown:
            return f"{said}  c({format_k(k)}) = 0 (drag its tip up to add it)"
        deg = bool(self._view_value("spectrum_degrees"))
        th = np.degrees(np.angle(shown)) if deg else np.angle(shown)
        unit = "°" if deg else " rad"
        return f"{said}  |c({format_k(k)})| = {abs(v):.4g}, θ = {th:.4g}{unit}"

    # == filters preview, tabs, visibility ==================================================
    def _on_tab_changed(self, *args) -> None:
        if self.current_tab() == "filters":
            self.filters.set_spectrum(self.spectrum())
        self._sync_filter_preview()

    def _sync_filter_preview(self) -> None:
        choice = None
        if self.isVisible() and self.current_tab() == "filters":
            choice = self.filters.preview()
        self.document.set_filter_preview(choice)

    def show_tab(self, name: str) -> None:
        """Bring a tab forward: ``"coefficient"``, ``"filters"`` or ``"epicycles"``."""
        self.tabs.setCurrentIndex(_TABS.index(name))

    def current_tab(self) -> str:
        """The tab in front: ``"coefficient"``, ``"filters"`` or ``"epicycles"``."""
        return _TABS[max(self.tabs.currentIndex(), 0)]

    def showEvent(self, ev) -> None:
        super().showEvent(ev)
        self._sync_filter_preview()

    def hideEvent(self, ev) -> None:
        super().hideEvent(ev)
        self.document.set_filter_preview(None)
