"""The shared document model and its undoable commands (QtCore/QtGui only, no widgets)."""

from .commands import (
    SetCoefficientCommand,
    SetSettingsCommand,
    SetShapeCommand,
    SwapShapesCommand,
)
from .document import SHAPES, Document

__all__ = [
    "SHAPES",
    "Document",
    "SetCoefficientCommand",
    "SetSettingsCommand",
    "SetShapeCommand",
    "SwapShapesCommand",
]
