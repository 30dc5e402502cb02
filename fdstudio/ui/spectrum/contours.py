"""Which contour the spectrum pane shows, and its spectrum (issue 12 §3).

A mixin of :class:`fdstudio.ui.spectrum.editor.SpectrumEditor` (as
:class:`~fdstudio.ui.spectrum.edits.CoefficientEdits` is), reading its ``document`` and
``contour`` (the selected contour of the active shape). Every contour has its own
spectrum, at its own N (a single outline's is the shape's): the active shape shows its
selected contour, the other shape (the ghost, the "copy from" value) that contour's
partner in the current segment's matching (docs/math.md §14). The pane's edits write the
active shape back through :meth:`ContourSpectra.spliced`.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from fdstudio import core

if TYPE_CHECKING:
    from fdstudio.model import Document

__all__ = ["ContourSpectra"]


class ContourSpectra:
    """The shown contour and its c(k) (mixed into the pane; the pane sets ``contour``,
    ``_tracks_cache`` and ``_spectra`` in its ``__init__``)."""

    # the pane's state these read and set
    document: Document
    contour: int
    _tracks_cache: tuple | None
    _spectra: dict[tuple, np.ndarray]
    #: (reference descriptors, (lo, hi, n), the shown contour's reference spectrum)
    _reference_memo: tuple | None = None

    def _shape_key(self, which: str | None = None):
        return self.document.key(self.document.key_index(which))

    def shown_contour(self, which: str | None = None) -> int | None:
        """The contour of ``which`` (default the active shape) shown here: the active
        shape's selected contour, and for the other shape its partner in the current
        segment's matching (docs/math.md §14) — None when the selected contour has none (it
        grows from or shrinks to a point)."""
        doc = self.document
        active = doc.active
        which = which or active
        count = len(self._shape_key(active).holes)
        mine = min(self.contour, count - 1)
        if which == active:
            return mine
        if count == len(self._shape_key(which).holes) == 1:
            return 0  # one contour each: one track, no matching to ask the chain for
        tracks = self._tracks()
        ka, kb = doc.key_index(active), doc.key_index(which)
        for members in tracks:
            if members[ka] == mine:
                partner = members[kb]
                return None if partner is None else int(partner)
        return None

    def _tracks(self) -> list:
        """The chain's tracks (``members[t][k]``: the contour of key k on track t). Kept
        while the keys' contour roles, the pairs and the loop stay the same — the only
        changes that re-pair contours — so a drag does not match the chain again at every
        step."""
        doc = self.document
        kf = doc.keyframes
        sig = (tuple(k.holes for k in kf.keys), tuple(sg.pairs for sg in kf.segments),
               kf.loop)
        if self._tracks_cache is None or self._tracks_cache[0] != sig:
            self._tracks_cache = (sig, [tuple(m) for m in doc.key_chain().chain.members])
        return self._tracks_cache[1]

    def contour_range(self, which: str | None = None) -> tuple[int, int]:
        """(first, last + 1) vertex of the shown contour of ``which`` (for the other shape,
        the selected contour's partner; an empty range when it has none)."""
        key = self._shape_key(which)
        j = self.shown_contour(which)
        if j is None:
            return 0, 0
        return int(key.offsets[j]), int(key.offsets[j + 1])

    def spectrum(self, which: str | None = None) -> np.ndarray:
        """c = fft(z)/N of the shown contour of ``which`` (empty when the other shape has
        no partner for the selected contour)."""
        key = self._shape_key(which)
        lo, hi = self.contour_range(which)
        if hi == lo:
            return np.zeros(0, dtype=complex)
        if hi - lo == key.points.size:  # all of the shape: its c(k), cached by the document
            return self.document.descriptors(which)
        tag = (key.digest, lo, hi)
        c = self._spectra.get(tag)
        if c is None:
            if len(self._spectra) > 8:
                self._spectra.clear()
            c = core.descriptors(key.points[lo:hi])
            c.setflags(write=False)
            self._spectra[tag] = c
        return c

    def spectrum_n(self) -> int:
        """Vertices of the shown contour (a single outline's: the shape's N)."""
        lo, hi = self.contour_range()
        return hi - lo

    def contour_points(self) -> np.ndarray:
        """The shown contour's vertices."""
        lo, hi = self.contour_range()
        return np.asarray(self.document.shape())[lo:hi]

    def reference_spectrum(self) -> np.ndarray:
        """What "restore" goes back to: the shape's reference when the shown contour is all
        of it (a single outline, at whatever N it was loaded), else the shown contour as
        it was loaded (when the key still has that many vertices), else as it is."""
        ref = self.document.reference_descriptors()
        lo, hi = self.contour_range()
        n = self.document.n()
        if hi - lo == n:
            return ref
        if ref.size != n:  # the synthesised reference would not be the key's size
            return core.descriptors(self.contour_points())
        # kept for this reference (read-only, replaced when the document marks another)
        # and contour: every refresh asks again, and synthesising a 50 000-vertex key is
        # ~5 ms
        tag = (lo, hi, n)
        memo = self._reference_memo
        if memo is not None and memo[0] is ref and memo[1] == tag:
            return memo[2]
        c = core.descriptors(core.synthesize(np.asarray(ref))[lo:hi])
        if not ref.flags.writeable:
            c.setflags(write=False)
            self._reference_memo = (ref, tag, c)
        return c

    def spliced(self, contour: np.ndarray) -> np.ndarray:
        """The active shape with the shown contour replaced by ``contour`` (as many
        vertices): what an edit of one contour's spectrum writes."""
        z = np.array(self.document.shape(), dtype=complex)
        lo, hi = self.contour_range()
        z[lo:hi] = contour
        return z

    def first_outer_contour(self) -> int:
        """The first contour of the active key that is not a hole (0 for a single outline)."""
        key = self._shape_key()
        return next((j for j, hole in enumerate(key.holes) if not hole), 0)
