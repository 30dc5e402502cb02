"""The one undoable step an import is: "Import <name>".

It sets the start or the end shape like :class:`SetShapeCommand` and also takes the
imported spectrum as the reference that "restore" goes back to, as opening a file does;
undo puts back the previous shape *and* the previous reference, bit for bit.
"""

from __future__ import annotations

import numpy as np

from .commands import SetShapeCommand
from .document import Document

__all__ = ["ImportShapeCommand"]


class ImportShapeCommand(SetShapeCommand):
    """Replace ``which`` by an imported outline ("Import star.svg").

    Parameters
    ----------
    document, which : the shape to replace ("start" or "end").
    new : the imported vertices (already sampled to N).
    name : the file or glyph name shown in the Edit menu.
    """

    def __init__(self, document: Document, which: str, new: np.ndarray, name: str) -> None:
        super().__init__(document, which, new, f"Import {name}")
        self.name = name
        self.old_reference = np.array(document.reference_descriptors(which), dtype=complex)

    def redo(self) -> None:
        super().redo()
        self.document.mark_key_reference(self.key_index)

    def undo(self) -> None:
        super().undo()
        self.document.apply_key_reference(self.key_index, self.old_reference)

    def mergeWith(self, other_cmd) -> bool:
        return False
