"""The shared document model: the Document, its undoable commands, its typed view state
(QtCore/QtGui only, no widgets). The frames cache is :mod:`fdstudio.model.frames`."""

from .commands import (
    SetCoefficientCommand,
    SetSettingsCommand,
    SetShapeCommand,
    SwapShapesCommand,
)
from .document import SHAPES, Document
from .view_state import ViewState

__all__ = [
    "SHAPES",
    "Document",
    "SetCoefficientCommand",
    "SetSettingsCommand",
    "SetShapeCommand",
    "SwapShapesCommand",
    "ViewState",
]
