"""The shared document model: the Document (an animation through keys), its undoable
commands (:mod:`.commands`, :mod:`.key_commands`), its typed view state (QtCore/QtGui only,
no widgets). The frames cache is :mod:`fdstudio.model.frames`."""

from .commands import (
    SetCoefficientCommand,
    SetSettingsCommand,
    SetShapeCommand,
    SwapShapesCommand,
)
from .document import SHAPES, Document
from .key_commands import (
    AddKeyCommand,
    CopySettingsToAllCommand,
    DeleteKeyCommand,
    DuplicateKeyCommand,
    KeyCommandError,
    MoveKeyCommand,
    ReorderKeysCommand,
    SetLoopCommand,
    SetSegmentCommand,
    SetSegmentSettingsCommand,
)
from .keyframes import Key, Keyframes, Segment
from .view_state import ViewState

__all__ = [
    "SHAPES",
    "Document",
    "SetCoefficientCommand",
    "SetSettingsCommand",
    "SetShapeCommand",
    "SwapShapesCommand",
    "ViewState",
    "Key",
    "Keyframes",
    "Segment",
    "AddKeyCommand",
    "CopySettingsToAllCommand",
    "DeleteKeyCommand",
    "DuplicateKeyCommand",
    "KeyCommandError",
    "MoveKeyCommand",
    "ReorderKeysCommand",
    "SetLoopCommand",
    "SetSegmentCommand",
    "SetSegmentSettingsCommand",
]
