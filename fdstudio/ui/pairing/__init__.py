"""The pairing view (issue 12 §3): contour pairs and pins of the current segment."""

from .edits import PairingError, layout
from .view import PairingView
from .window import SHORTCUT, PairingWindow, open_pairing_window

__all__ = ["PairingView", "PairingWindow", "PairingError", "layout", "open_pairing_window",
           "SHORTCUT"]
