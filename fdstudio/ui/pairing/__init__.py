"""The pairing view (issue 12 §3): contour pairs and pins of the current segment."""

from .edits import PairingError, layout
from .view import PairingView
from .window import SHORTCUT, PairingWindow, open_pairing_window

PAIRING_SHORTCUT = SHORTCUT  # the name the main window knows it by

__all__ = ["PairingView", "PairingWindow", "PairingError", "layout", "open_pairing_window",
           "SHORTCUT", "PAIRING_SHORTCUT"]
