"""The one undoable step an import is: "Import <name>".

:class:`ImportShapeCommand` sets the start or the end shape to one outline like
:class:`SetShapeCommand`; :class:`ImportKeyCommand` replaces the key whole by a compound
shape (every contour, its holes) like :class:`SetKeyCommand`. Both also take the
imported spectrum as the reference that "restore" goes back to, as opening a file does;
undo puts back the previous shape or key *and* the previous reference, bit for bit.
"""

from __future__ import annotations

import numpy as np

from .commands import SetShapeCommand
from .document import Document
from .key_commands import SetKeyCommand
from .keyframes import Key

__all__ = ["ImportShapeCommand", "ImportKeyCommand"]


class _ImportReference:
    """What both imports add to their command: the imported spectrum becomes the key's
    reference ("restore" goes back to it); undo puts the old reference back, bit for bit.
    Mixed in before the command class, whose ``redo``/``undo`` it extends."""

    document: Document
    key_index: int
    old_reference: np.ndarray

    def _keep_reference(self, document: Document, which: str, name: str) -> None:
        self.name = name
        self.old_reference = np.array(document.reference_descriptors(which), dtype=complex)

    def redo(self) -> None:
        super().redo()  # type: ignore[misc]
        self.document.mark_key_reference(self.key_index)

    def undo(self) -> None:
        super().undo()  # type: ignore[misc]
        self.document.apply_key_reference(self.key_index, self.old_reference)

    def mergeWith(self, other_cmd) -> bool:
        return False


class ImportShapeCommand(_ImportReference, SetShapeCommand):
    """Replace ``which`` by an imported outline ("Import star.svg").

    Parameters
    ----------
    document, which : the shape to replace ("start" or "end").
    new : the imported vertices (already sampled to N).
    name : the file or glyph name shown in the Edit menu.
    """

    def __init__(self, document: Document, which: str, new: np.ndarray, name: str) -> None:
        super().__init__(document, which, new, f"Import {name}")
        self._keep_reference(document, which, name)


class ImportKeyCommand(_ImportReference, SetKeyCommand):
    """Replace the key ``which`` is by an imported compound shape ("Import B").

    Parameters
    ----------
    document, which : the key to replace ("start" or "end" of the current pair; the
        command keeps the key's index, so undo changes that key whatever pair is current).
    key : the imported key (``Key.from_shape(shape)``: every contour, its hole flags).
    name : the file or glyph name shown in the Edit menu.

    Raises
    ------
    KeyCommandError (a ValueError) when the key would not change or the animation would
    exceed the frame budget; nothing has changed then.
    """

    def __init__(self, document: Document, which: str, key: Key, name: str) -> None:
        super().__init__(document, document.key_index(which), key, f"Import {name}")
        self._keep_reference(document, which, name)
