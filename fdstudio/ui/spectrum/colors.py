"""Colours shared by the spectrum pane and the teaching overlay (UI.md: one accent for the
selected frequency, used in the spectrum and in the overlay alike)."""

from __future__ import annotations

from PySide6.QtGui import QColor, QPalette
from PySide6.QtWidgets import QApplication

__all__ = ["ACCENT", "SHAPE_COLORS", "GHOST_ALPHA", "shape_color", "palette_colors"]

#: The selected frequency, everywhere (readable on light and dark backgrounds).
ACCENT = "#e6007e"
#: Start and end shapes: the curve editor's hues (fdstudio/ui/curve/style.py), repeated here
#: so the spectrum does not depend on another pane's module.
SHAPE_COLORS = {"start": "#2f7fd8", "end": "#e8650f"}
#: Opacity (0-255) of the other shape's ghosted spectrum.
GHOST_ALPHA = 110


def shape_color(which: str, alpha: int = 255) -> QColor:
    """The hue of ``which`` ("start"/"end") with the given opacity."""
    c = QColor(SHAPE_COLORS.get(which, "#888888"))
    c.setAlpha(alpha)
    return c


def palette_colors() -> tuple[QColor, QColor]:
    """(background, foreground) for plots, from the application palette (light or dark)."""
    app = QApplication.instance()
    pal = app.palette() if isinstance(app, QApplication) else QPalette()
    return pal.color(QPalette.ColorRole.Base), pal.color(QPalette.ColorRole.Text)
