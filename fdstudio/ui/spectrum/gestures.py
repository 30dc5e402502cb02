"""The spectrum pane's gestures: click and hover select k, drags set |c(k)| or θ(k), keys.

A mixin of :class:`fdstudio.ui.spectrum.editor.SpectrumEditor`. A drag of a stem tip
(|c(k)|, θ kept), a phase point (θ(k), |c| kept) or the complex plane's handle (both)
previews through :class:`~fdstudio.ui.spectrum.drag.CoefficientDrag` and pushes one
command at release; Esc or the right button cancels it. ←/→ step k, ↑/↓ nudge |c(k)|,
Shift+↑/↓ nudge θ(k) (the edits of :class:`~fdstudio.ui.spectrum.edits.CoefficientEdits`).
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any, cast

import numpy as np
from PySide6.QtCore import QEvent, QObject, Qt, SignalInstance
from PySide6.QtGui import QMouseEvent
from PySide6.QtWidgets import QWidget

from fdstudio.core.teaching import format_k, frequency_bounds

from .edits import NUDGE_PHASE_DEG

if TYPE_CHECKING:
    from fdstudio.model import Document

    from .complex_view import ComplexPlaneView
    from .drag import CoefficientDrag
    from .plots import SpectrumPlots

    _MixinBase = QWidget  # the pane it is mixed into: its Qt methods and super() calls
else:
    _MixinBase = object

__all__ = ["SpectrumGestures"]


class SpectrumGestures(_MixinBase):
    """Mouse and keyboard gestures of the pane (mixed into it; the pane sets the drag's
    state — ``_drag``, ``_drag_kind``, ``_press``, ``_start_theta``, ``_start_y``,
    ``_restore_auto_y``, ``_hover_k`` — in its ``__init__``)."""

    # the pane's state and widgets these read and set
    document: Document
    plots: SpectrumPlots
    complex_view: ComplexPlaneView
    status_message: SignalInstance
    _drag: CoefficientDrag
    _drag_kind: str
    _press: tuple[float, float]
    _start_theta: float
    _start_y: float
    _restore_auto_y: bool
    _hover_k: int | None

    if TYPE_CHECKING:  # the pane's methods these call (its own and the other mixins')
        def spectrum_n(self) -> int: ...

        def contour_range(self, which: str | None = None) -> tuple[int, int]: ...

        def selected_k(self) -> int: ...

        def _phase_of(self, v: complex) -> float: ...

        def _sentence(self, k: int) -> str: ...

        def _view_value(self, key: str) -> Any: ...

        def _update_selection(self) -> None: ...

        def nudge_amplitude(self, steps: float = 1.0) -> None: ...

        def nudge_phase(self, degrees: float) -> None: ...

    # == selection, hover ===============================================================
    def _k_at_scene(self, pos) -> int | None:
        for vb in (self.plots.amp_vb, self.plots.phase_vb):
            if vb.sceneBoundingRect().contains(pos):
                x = vb.mapSceneToView(pos).x()
                lo, hi = frequency_bounds(self.spectrum_n())
                return int(min(max(round(x), lo), hi))
        return None

    def _on_plot_clicked(self, ev) -> None:
        if ev.button() != Qt.MouseButton.LeftButton or self._drag.active:
            return
        k = self._k_at_scene(ev.scenePos())
        if k is not None:
            self.plots.setFocus(Qt.FocusReason.MouseFocusReason)
            self.document.set_selected_k(k)

    def _on_plot_hover(self, pos) -> None:
        if self._drag.active:
            return
        k = self._k_at_scene(pos)
        if k is not None and k != self._hover_k:
            self._hover_k = k
            self.status_message.emit(self._sentence(k))

    # == drags ==========================================================================
    def _begin_drag(self, kind: str, k: int, pos) -> None:
        doc = self.document
        self._drag_kind = kind
        self._press = (float(pos.x()), float(pos.y()))
        self._restore_auto_y = self.plots.freeze_y(True)
        self.complex_view.freeze(True)
        doc.set_selected_k(k)
        self._drag.start(doc.active, k, self.contour_range())
        v = self._drag.start_value
        self._start_theta = self._phase_of(v)
        self._start_y = float(self.plots.amp_to_y(abs(v)))

    def _drag_to(self, pos) -> None:
        if not self._drag.active or self._drag.cancelled:
            return
        v0 = self._drag.start_value
        dy = float(pos.y()) - self._press[1]
        if self._drag_kind == "amp":
            a = float(self.plots.y_to_amp(self._start_y + dy))
            value = a * np.exp(1j * self._start_theta)
        elif self._drag_kind == "phase":
            value = abs(v0) * np.exp(1j * (self._start_theta + float(self.plots.y_to_phase(dy))))
        else:
            value = v0 + complex(float(pos.x()) - self._press[0], dy)
        self._drag.move(value)
        deg = bool(self._view_value("spectrum_degrees"))
        amp = abs(value)
        if amp < 1e-12 * max(self.plots.top(), amp):
            amp, value = 0.0, 0j  # rounding noise reads 0 (as in the inspector)
        th = np.degrees(np.angle(value)) if deg else np.angle(value)
        self.status_message.emit(
            f"Dragging c({format_k(self._drag.k)}): |c| = {amp:.4g}, θ = {th:.4g}"
            f"{'°' if deg else ' rad'} — Esc cancels")

    def _end_drag(self) -> None:
        if not self._drag.active:
            return
        cancelled = self._drag.cancelled
        self._drag.finish()
        self.plots.set_auto_y(self._restore_auto_y)
        self.complex_view.freeze(False)
        self._update_selection()
        if cancelled:
            self.status_message.emit("Drag cancelled: nothing changed.")
        else:  # the sentence of the new value, not the drag's "Esc cancels"
            self.status_message.emit(self._sentence(self._drag.k))

    def cancel_drag(self) -> None:
        """Esc or right button during a drag: back to the start shape, nothing pushed."""
        if self._drag.active:
            self._drag.cancel()

    def is_dragging(self) -> bool:
        return self._drag.active

    # == keyboard =======================================================================
    def eventFilter(self, obj: QObject, ev: QEvent) -> bool:
        t = ev.type()
        if t == QEvent.Type.KeyPress and self._key(ev):
            return True
        if (t == QEvent.Type.MouseButtonPress and self._drag.active
                # a MouseButtonPress event is a QMouseEvent
                and cast(QMouseEvent, ev).button() == Qt.MouseButton.RightButton):
            self.cancel_drag()
            return True
        return super().eventFilter(obj, ev)

    def keyPressEvent(self, ev) -> None:
        if not self._key(ev):
            super().keyPressEvent(ev)

    def _key(self, ev) -> bool:
        key, mods = ev.key(), ev.modifiers()
        shift = bool(mods & Qt.KeyboardModifier.ShiftModifier)
        if key == Qt.Key.Key_Escape:
            if self._drag.active:
                self.cancel_drag()
                return True
            return False
        if self._drag.active:
            return False
        if key in (Qt.Key.Key_Left, Qt.Key.Key_Right) and not shift:
            self.document.set_selected_k(self.selected_k() + (1 if key == Qt.Key.Key_Right
                                                              else -1))
            return True
        if key in (Qt.Key.Key_Up, Qt.Key.Key_Down):
            sign = 1.0 if key == Qt.Key.Key_Up else -1.0
            if shift:
                self.nudge_phase(sign * NUDGE_PHASE_DEG)
            else:
                self.nudge_amplitude(sign)
            return True
        return False
