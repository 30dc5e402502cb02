"""The spectrum pane's edits: every one is one command on ``document.undo_stack``.

A mixin of :class:`~fdstudio.ui.spectrum.editor.SpectrumEditor` (it reads the pane's
``document``, ``selected_k()`` and ``_view_value()``): keyboard nudges (a stream on one k
merges into one undo step), the inspector's exact fields, zero / restore / copy, and the
filters (low-pass, keep the n largest). They act on the selected contour's spectrum
(``spectrum()``; a single outline's is the shape's) and write the key back with that
contour resynthesised and every other contour as it was (``spliced()``).
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

import numpy as np
from PySide6.QtWidgets import QMessageBox, QWidget

from fdstudio import core
from fdstudio.core.teaching import format_k, frequency_bounds
from fdstudio.model import SetShapeCommand
from fdstudio.model.document import other

if TYPE_CHECKING:
    from fdstudio.model import Document

    from .inspector import CoefficientInspector

__all__ = ["CoefficientEdits", "NUDGE_AMPLITUDE", "NUDGE_PHASE_DEG"]

#: Up/Down add this share of the largest |c(k)| (k ≠ 0); Shift+Up/Down turn θ by degrees.
NUDGE_AMPLITUDE = 0.02
NUDGE_PHASE_DEG = 5.0


class CoefficientEdits:
    """Edits of the selected c(k) and whole-spectrum filters (mixed into the pane)."""

    # the pane's state these read
    document: Document
    contour: int
    inspector: CoefficientInspector

    if TYPE_CHECKING:  # the pane's methods these call (ContourSpectra's and its own)
        def spectrum(self, which: str | None = None) -> np.ndarray: ...

        def reference_spectrum(self) -> np.ndarray: ...

        def spliced(self, contour: np.ndarray) -> np.ndarray: ...

        def selected_k(self) -> int: ...

        def _view_value(self, key: str) -> Any: ...

        def _update_selection(self) -> None: ...

    def _value(self, k: int | None = None) -> complex:
        return complex(self.spectrum()[self.selected_k() if k is None else k])

    def _phase_of(self, v: complex) -> float:
        """θ of ``v``, or 0 when |v| is rounding noise (its phase would be random): growing
        a coefficient from nothing starts it at θ = 0."""
        c = self.spectrum()
        top = float(np.abs(c[1:]).max()) if c.size > 1 else 0.0
        return float(np.angle(v)) if abs(v) > 1e-12 * top else 0.0

    def _reference_value(self, k: int) -> complex:
        ref = self.reference_spectrum()
        lo, hi = frequency_bounds(ref.size)
        return complex(ref[k]) if lo <= k <= hi else 0j

    def _other_value(self, k: int) -> complex | None:
        """The other shape's own c(k), None when k is beyond its frequencies.

        With c = fft(z)/N, c(k) means the same harmonic whatever N, so with different
        vertex counts the other shape's own coefficient is taken too (not the matched
        pair's, whose resampling and start-vertex alignment would change it unseen); it is
        exactly what the ghost shows.
        """
        c = self.spectrum(other(self.document.active))
        if not c.size:  # the selected contour has no partner there
            return None
        lo, hi = frequency_bounds(c.size)
        return complex(c[k]) if lo <= k <= hi else None

    def _push_value(self, value: complex, text: str, merge: bool = False,
                    k: int | None = None) -> None:
        doc = self.document
        k = self.selected_k() if k is None else k
        if complex(value) == self._value(k):
            return
        # the shown contour's c(k): that contour resynthesised, the others kept exactly (a
        # single outline: the shape, as SetCoefficientCommand makes it)
        c = np.array(self.spectrum(), dtype=complex)
        c[k] = complex(value)
        key = f"coeff:{self.contour}:{k}" if merge else ""
        try:  # the engine refuses what it cannot use (docs/math.md §1): say so, change nothing
            new = self.spliced(core.valid.coordinates("the edited shape", core.synthesize(c)))
        except ValueError as exc:
            QMessageBox.critical(self if isinstance(self, QWidget) else None,
                                 f"Cannot set c({format_k(k)})", str(exc))
            for edit in self.inspector.fields.values():
                edit.setModified(False)  # so the fields show the value kept, not the typed one
            return
        doc.undo_stack.push(SetShapeCommand(doc, doc.active, new, text, merge_key=key))

    def nudge_amplitude(self, steps: float = 1.0) -> None:
        """Up/Down: |c(k)| ± NUDGE_AMPLITUDE·max|c| (θ kept); a stream is one undo step."""
        c = self.spectrum()
        k = self.selected_k()
        v = complex(c[k])
        step = NUDGE_AMPLITUDE * float(np.abs(c[1:]).max() if c.size > 1 else 0.0)
        theta = self._phase_of(v)
        a = max(0.0, abs(v) + steps * step)
        self._push_value(a * np.exp(1j * theta), f"Nudge c({format_k(k)})", merge=True, k=k)

    def nudge_phase(self, degrees: float) -> None:
        """Shift+Up/Down: θ(k) ± degrees (|c| kept); a stream is one undo step."""
        k = self.selected_k()
        v = self._value(k)
        self._push_value(v * np.exp(1j * np.radians(degrees)), f"Nudge c({format_k(k)})",
                         merge=True, k=k)

    def _on_field_edited(self, field: str, number: float) -> None:
        k = self.selected_k()
        v = self._value(k)
        theta = self._phase_of(v)
        if field == "amplitude":
            value = max(number, 0.0) * np.exp(1j * theta)
        elif field == "phase":
            rad = np.radians(number) if self._view_value("spectrum_degrees") else number
            value = abs(v) * np.exp(1j * rad)
        elif field == "real":
            value = complex(number, v.imag)
        else:
            value = complex(v.real, number)
        self._push_value(value, f"Edit c({format_k(k)})", k=k)
        self._update_selection()

    def zero_selected(self) -> None:
        k = self.selected_k()
        self._push_value(0j, f"Zero c({format_k(k)})", k=k)

    def restore_selected(self) -> None:
        """c(k) back to its value when the shape was loaded (``reference_descriptors``)."""
        k = self.selected_k()
        self._push_value(self._reference_value(k), f"Restore c({format_k(k)})", k=k)

    def copy_selected(self) -> None:
        """c(k) from the other shape (its own with equal N, else the matched pair's)."""
        k = self.selected_k()
        value = self._other_value(k)
        if value is not None:
            name = other(self.document.active)
            self._push_value(value, f"Copy c({format_k(k)}) from {name}", k=k)

    def apply_lowpass(self, nu: int) -> None:
        """The cast replication as one command: ``synthesize(lowpass(c, ν))`` (§3.3)."""
        doc = self.document
        new = self.spliced(core.synthesize(core.lowpass(self.spectrum(), int(nu))))
        doc.undo_stack.push(SetShapeCommand(doc, doc.active, new, f"Low-pass ν = {int(nu)}"))

    def apply_keep_largest(self, count: int) -> None:
        """Keep the ``count`` largest |c(k)| (c(0) kept apart) as one command."""
        doc = self.document
        new = self.spliced(core.synthesize(core.keep_largest(self.spectrum(), int(count))))
        doc.undo_stack.push(SetShapeCommand(doc, doc.active, new,
                                            f"Keep the {int(count)} largest"))
