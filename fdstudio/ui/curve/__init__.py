"""The curve editor pane (see :class:`CurveEditor`)."""

from .editor import TOOLS, CurveEditor

__all__ = ["CurveEditor", "TOOLS"]
