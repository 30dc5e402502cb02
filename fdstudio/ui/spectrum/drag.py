"""One coefficient drag = one undo step (architecture.md "Drags").

Remember the shape at drag start, preview every move through ``Document.preview_shape``
(every vertex moves by ``(value − c(k))·e^{2πi·kn/N}``, O(N), the basis computed once), and
push one :class:`~fdstudio.model.SetShapeCommand` with ``old=`` the start shape at
release. A cancelled drag previews the start shape again and pushes nothing. The drag is
bracketed by ``Document.begin_preview``/``end_preview`` so that costly caches (the frame
store) wait for it to hold still.

The drag is of one contour's c(k) (``contour=(lo, hi)``, its vertex range; all of a
single outline): the basis is that contour's own, zero elsewhere, so the other contours do
not move, and the release pushes that contour resynthesised from its c(k) with c(k) set
(as :class:`~fdstudio.model.SetCoefficientCommand` does for a whole shape), the other
contours exactly as they were.
"""

from __future__ import annotations

import numpy as np

from fdstudio import core
from fdstudio.core.teaching import format_k
from fdstudio.model import Document, SetShapeCommand

__all__ = ["CoefficientDrag"]


class CoefficientDrag:
    """The state of a drag of c(k) on one shape."""

    def __init__(self, document: Document) -> None:
        self.document = document
        self.active = False
        self.cancelled = False
        self.which = "start"
        self.k = 0
        self.start_shape = np.zeros(0, dtype=complex)
        self.start_value = 0j
        self.value = 0j
        self._basis = np.zeros(0, dtype=complex)
        self.contour: tuple[int, int] = (0, 0)

    def start(self, which: str, k: int, contour: tuple[int, int] | None = None) -> None:
        """Start dragging c(k) of ``which``, of its vertices ``contour = (lo, hi)`` only
        (default: all of them)."""
        doc = self.document
        self.which = which
        self.k = int(k)
        self.start_shape = np.array(doc.shape(which))
        n = self.start_shape.size
        lo, hi = (0, n) if contour is None else contour
        self.contour = (int(lo), int(hi))
        m = hi - lo
        self.start_value = complex(core.descriptors(self.start_shape[lo:hi])[self.k])
        self._basis = np.zeros(n, dtype=complex)
        self._basis[lo:hi] = np.exp(2j * np.pi * (self.k * np.arange(m) % m) / m)
        self.value = self.start_value
        self.active = True
        self.cancelled = False
        doc.begin_preview(which)

    def move(self, value: complex) -> None:
        """Preview c(k) = ``value`` (ignored once cancelled)."""
        if not self.active or self.cancelled:
            return
        self.value = complex(value)
        delta = self.value - self.start_value
        self.document.preview_shape(self.which, self.start_shape + delta * self._basis)

    def cancel(self) -> None:
        """Esc: show the start shape again; the release will push nothing."""
        if self.active and not self.cancelled:
            self.cancelled = True
            self.document.preview_shape(self.which, self.start_shape)

    def finish(self) -> bool:
        """Release: push one command (True) unless cancelled or unchanged."""
        if not self.active:
            return False
        self.active = False
        if self.cancelled or self.value == self.start_value:
            self.document.preview_shape(self.which, self.start_shape)
            self.document.end_preview(self.which)
            return False
        self.document.end_preview(self.which)
        lo, hi = self.contour
        c = core.descriptors(self.start_shape[lo:hi])
        c[self.k] = self.value
        new = self.start_shape.copy()
        new[lo:hi] = core.synthesize(c)
        self.document.undo_stack.push(SetShapeCommand(
            self.document, self.which, new, f"Drag c({format_k(self.k)})",
            old=self.start_shape))
        return True
