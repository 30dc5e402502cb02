"""Undoable edits (QUndoCommand lives in QtGui in Qt 6: no widgets here).

Each captures the old value when built, so undo restores it bit for bit.
"""

from __future__ import annotations

import numpy as np
from PySide6.QtGui import QUndoCommand

from fdstudio import core
from fdstudio.core import MorphSettings

from .document import Document, other

__all__ = [
    "SetShapeCommand",
    "SetCoefficientCommand",
    "SetSettingsCommand",
    "SwapShapesCommand",
    "MERGE_SHAPE",
    "MERGE_COEFF",
    "MERGE_SETTINGS",
]

MERGE_SHAPE = 1001
MERGE_COEFF = 1002
MERGE_SETTINGS = 1003


class SetShapeCommand(QUndoCommand):
    """Replace one shape's vertices ("Move vertex", "Resample to 128", "Reverse" …).

    Parameters
    ----------
    document, which : the shape to change.
    new : its new vertices.
    text : the menu text.
    old : the value before (default: the document's now) — a drag passes the value at
        drag start, since the preview has already changed the document.
    merge_key : commands with the same non-empty key on the same shape merge (slider or
        nudge streams become one undo step).
    """

    def __init__(self, document: Document, which: str, new: np.ndarray, text: str,
                 old: np.ndarray | None = None, merge_key: str = "") -> None:
        super().__init__(text)
        self.document = document
        self.which = which
        #: the key edited (``which`` of the pair current when the command was made)
        self.key_index = document.key_index(which)
        self.old = np.array(document.shape(which) if old is None else old, dtype=complex)
        self.new = np.array(new, dtype=complex)
        self.merge_key = merge_key

    def redo(self) -> None:
        self.document.apply_key_points(self.key_index, self.new)

    def undo(self) -> None:
        self.document.apply_key_points(self.key_index, self.old)

    def id(self) -> int:
        return MERGE_SHAPE if self.merge_key else -1

    def mergeWith(self, other_cmd: QUndoCommand) -> bool:
        if not isinstance(other_cmd, SetShapeCommand):
            return False
        if (other_cmd.key_index != self.key_index or other_cmd.which != self.which
                or other_cmd.merge_key != self.merge_key):
            return False
        self.new = other_cmd.new
        return True


class SetCoefficientCommand(SetShapeCommand):
    """Set one descriptor c(k) of a shape ("Edit c(5)"): every vertex moves by
    ``(value − c(k))·e^{2πi·kn/N}``. A stream on the same k merges when ``merge``."""

    def __init__(self, document: Document, which: str, k: int, value: complex,
                 text: str | None = None, old: np.ndarray | None = None,
                 merge: bool = False) -> None:
        base = np.array(document.shape(which) if old is None else old, dtype=complex)
        c = core.descriptors(base)
        c[k] = complex(value)
        super().__init__(document, which, core.synthesize(c), text or f"Edit c({k})",
                         old=base, merge_key=f"coeff:{k}" if merge else "")
        self.k = int(k)
        self.value = complex(value)

    def id(self) -> int:
        return MERGE_COEFF if self.merge_key else -1


class SetSettingsCommand(QUndoCommand):
    """Change interpolation settings ("Set Q to 24", "Mode: HFS"). Commands changing the
    same fields in a row merge, so a spin-box stream is one undo step."""

    def __init__(self, document: Document, new: MorphSettings, text: str | None = None,
                 merge: bool = True) -> None:
        self.document = document
        #: the segment changed (the one current when the command was made)
        self.segment = document.current_segment
        self.old = document.settings
        self.new = new
        self.fields = tuple(
            f for f in new.__dataclass_fields__ if getattr(new, f) != getattr(self.old, f)
        )
        super().__init__(text or _settings_text(self.old, new, self.fields))
        self.merge = merge

    def redo(self) -> None:
        self._focus()
        self.document.apply_segment_settings(self.segment, self.new)

    def undo(self) -> None:
        self._focus()
        self.document.apply_segment_settings(self.segment, self.old)

    def _focus(self) -> None:
        # the settings shown are the current segment's: show the one that changes
        if self.document.current_segment != self.segment:
            self.document.set_current_key(self.segment)

    def id(self) -> int:
        return MERGE_SETTINGS if self.merge else -1

    def mergeWith(self, other_cmd: QUndoCommand) -> bool:
        if (not isinstance(other_cmd, SetSettingsCommand) or other_cmd.fields != self.fields
                or other_cmd.segment != self.segment):
            return False
        self.new = other_cmd.new
        self.setText(other_cmd.text())
        return True


_LABELS = {
    "mode": "mode", "frames": "Q", "law": "law", "ratio": "ratio r", "law_points": "law curve",
    "order": "substitution order", "alpha": "α", "translation": "translation", "nu": "ν",
    "phases": "Q1/Q2/Q3", "phase_modes": "phase modes", "phase_laws": "phase laws",
    "cutoff": "cut-off",
    "common_n": "common N", "resample_method": "resampling", "align": "alignment",
}


def _settings_text(old: MorphSettings, new: MorphSettings, changed: tuple[str, ...]) -> str:
    if len(changed) == 1:
        f = changed[0]
        value = getattr(new, f)
        if isinstance(value, float):
            value = f"{value:g}"
        elif isinstance(value, tuple):
            value = "/".join(str(v) for v in value)
        return f"Set {_LABELS.get(f, f)} to {value}"
    return "Change settings"


class SwapShapesCommand(QUndoCommand):
    """Swap the start and end shapes ("Swap start and end")."""

    def __init__(self, document: Document) -> None:
        super().__init__("Swap start and end")
        self.document = document
        self.keys = (document.key_index("start"), document.key_index("end"))

    def _swap(self) -> None:
        i, j = self.keys
        a, b = self.document.key(i), self.document.key(j)
        self.document.focus_key(i)
        self.document.apply_key(i, b)  # whole keys: a compound key keeps its contours
        self.document.apply_key(j, a)

    def redo(self) -> None:
        self._swap()

    def undo(self) -> None:
        self._swap()


def shape_command(document: Document, new: np.ndarray, text: str,
                  which: str | None = None) -> SetShapeCommand:
    """Convenience: a :class:`SetShapeCommand` on the active shape."""
    return SetShapeCommand(document, which or document.active, new, text)


__all__ += ["shape_command", "other"]
