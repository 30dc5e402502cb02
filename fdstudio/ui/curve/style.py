"""Colours and sizes of the curve editor (UI.md: the start shape one hue, the end another).

Both hues read on light and dark backgrounds; the plot's background and axes follow the
application palette, so the editor matches the desktop theme.
"""

from __future__ import annotations

from PySide6.QtGui import QColor, QGuiApplication, QPalette

__all__ = [
    "START_COLOR",
    "END_COLOR",
    "shape_color",
    "background_color",
    "foreground_color",
    "is_dark",
    "HANDLE_SIZE",
    "SELECTED_SIZE",
    "HIT_RADIUS_PX",
    "LARGE_N",
    "MIN_HANDLE_SPACING_PX",
    "MAX_HANDLES",
    "SELECTED_CELL_PX",
    "blend",
]

#: The start shape's hue (blue) and the end shape's (orange); in-betweens blend them.
START_COLOR = QColor("#2f7fd8")
END_COLOR = QColor("#e8650f")

HANDLE_SIZE = 7
#: Above this vertex count outlines are drawn with thin solid pens (fast to repaint),
#: clipped to the view and thinned on screen (:mod:`fdstudio.ui.curve.screen`).
LARGE_N = 512
#: Handles are drawn while neighbouring vertices are at least this far apart on screen
#: (median, pixels): closer, they overlap into a band nobody can grab one from.
MIN_HANDLE_SPACING_PX = 3.0
#: At most this many handles are drawn (those in view); more means zooming in.
MAX_HANDLES = 2048
#: A large selection is marked once per cell of this size (pixels).
SELECTED_CELL_PX = 1.0
SELECTED_SIZE = 11
#: How near (in screen pixels) the pointer must be to grab a vertex or an edge.
HIT_RADIUS_PX = 8.0


def shape_color(which: str, alpha: int = 255) -> QColor:
    """The colour of ``which`` ("start" or "end"), optionally translucent."""
    c = QColor(START_COLOR if which == "start" else END_COLOR)
    c.setAlpha(alpha)
    return c


def _palette() -> QPalette:
    app = QGuiApplication.instance()
    return app.palette() if app is not None else QPalette()


def is_dark() -> bool:
    """True when the application palette is a dark theme."""
    return _palette().color(QPalette.ColorRole.Window).lightness() < 128


def background_color() -> QColor:
    return _palette().color(QPalette.ColorRole.Base)


def foreground_color(alpha: int = 255) -> QColor:
    c = QColor(_palette().color(QPalette.ColorRole.Text))
    c.setAlpha(alpha)
    return c


def blend(a: QColor, b: QColor, t: float) -> QColor:
    """The opaque colour ``t`` of the way from ``a`` to ``b``."""
    return QColor.fromRgbF(a.redF() + (b.redF() - a.redF()) * t,
                           a.greenF() + (b.greenF() - a.greenF()) * t,
                           a.blueF() + (b.blueF() - a.blueF()) * t)
