"""The one undoable step an import is: "Import <name>".

:class:`ImportCommand` replaces the key ``which`` is by an imported shape — one outline
(a one-contour :class:`~fdstudio.model.keyframes.Key`, kept as drawn) or every contour of
a source with its holes — and takes the imported spectrum as the key's reference, which
"restore" goes back to, as opening a file does. Undo puts back the previous keys and
segments *and* the previous reference, bit for bit.

:class:`ImportShapeCommand` (one outline from its vertices) and :class:`ImportKeyCommand`
(a key) are the same command under the names scripts and tests know.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from fdstudio import core

from .document import Document
from .key_commands import KeyCommandError, _KeyframesCommand, _touching
from .keyframes import Key, Segment

__all__ = ["ImportCommand", "ImportShapeCommand", "ImportKeyCommand"]


class ImportCommand(_KeyframesCommand):
    """Replace the key ``which`` is by an imported shape ("Import star.svg").

    Parameters
    ----------
    document, which : the key to replace ("start" or "end" of the current pair; the
        command keeps the key's index, so undo changes that key whatever pair is current).
    shape : what the key becomes: a :class:`~fdstudio.model.keyframes.Key` as it is
        (``Key.single(z)``: one outline kept as drawn), or a :class:`fdstudio.core.Shape`
        (``Key.from_shape``: every contour in normal form, its hole flags).
    name : the file or glyph name shown in the Edit menu ("Import <name>").

    A key whose contours are not the same list of roles as before (a hole more or less)
    drops the contour pairs and pins of the segments touching it, which named its old
    contours, as :class:`~fdstudio.model.key_commands.SetKeyCommand` does.

    Raises
    ------
    KeyCommandError (a ValueError) when the shape is not a valid key or the animation
    would exceed the frame budget; nothing has changed then.
    """

    def __init__(self, document: Document, which: str, shape: core.Shape | Key,
                 name: str) -> None:
        key = shape if isinstance(shape, Key) else Key.from_shape(shape)
        i = document.key_index(which)
        try:
            key.shape()
        except core.CurveError as exc:
            raise KeyCommandError(f"key {i + 1}: {exc}") from None
        kf = document.keyframes
        new = kf.replace_key(i, key)
        if key.holes != kf.keys[i].holes:
            segs = list(new.segments)
            for s in _touching(kf, i):
                segs[s] = Segment(segs[s].settings)
            new = replace(new, segments=tuple(segs))
        super().__init__(document, new, f"Import {name}")
        self.which = which
        self.name = name
        self.key = key
        self.key_index = i
        self.old_reference = np.array(document.reference_descriptors(which), dtype=complex)

    def redo(self) -> None:
        self.document.focus_key(self.key_index)  # the panes show the key that changes
        super().redo()
        self.document.mark_key_reference(self.key_index)

    def undo(self) -> None:
        super().undo()
        self.document.apply_key_reference(self.key_index, self.old_reference)

    def mergeWith(self, other_cmd) -> bool:
        return False


class ImportShapeCommand(ImportCommand):
    """:class:`ImportCommand` of one outline given by its vertices (already sampled to
    N), kept as drawn: ``ImportCommand(document, which, Key.single(new), name)``."""

    def __init__(self, document: Document, which: str, new: np.ndarray, name: str) -> None:
        super().__init__(document, which, Key.single(np.array(new, dtype=complex)), name)


class ImportKeyCommand(ImportCommand):
    """:class:`ImportCommand` of a key (``Key.from_shape(shape)``: every contour, its
    hole flags) — the same command, under its former name."""
