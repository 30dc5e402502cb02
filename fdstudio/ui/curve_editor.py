"""The curve editor pane, where the contract (docs/architecture.md) looks for it.

The implementation lives in :mod:`fdstudio.ui.curve` (editor, gestures, items, dialogs).
"""

from fdstudio.ui.curve import TOOLS, CurveEditor

__all__ = ["CurveEditor", "TOOLS"]
