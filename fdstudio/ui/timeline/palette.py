"""Colours of the timeline and the onion skin (UI.md: in-betweens blend the start hue into
the end hue; frames that cross themselves are flagged in one warning colour)."""

from __future__ import annotations

from PySide6.QtGui import QColor

__all__ = ["START_COLOR", "END_COLOR", "CROSSING_COLOR", "CURRENT_COLOR", "frame_color"]

try:  # the curve editor's hues, so the onion skin matches the shapes it sits on
    from fdstudio.ui.curve.style import END_COLOR as _END
    from fdstudio.ui.curve.style import START_COLOR as _START
except ImportError:  # pragma: no cover - the curve editor lands in its own issue
    _START, _END = QColor("#2f7fd8"), QColor("#e8650f")

START_COLOR = QColor(_START)
END_COLOR = QColor(_END)
#: Frames that cross themselves (scrubber ticks, bars, thumbnails).
CROSSING_COLOR = QColor("#d62728")
#: The current frame's box in the contact sheet and the line in the plots.
CURRENT_COLOR = QColor("#e6007e")


def frame_color(t: float, alpha: int = 255) -> QColor:
    """The colour of a frame at progress ``t = q/Q`` in [0, 1]: the start hue at 0, the end
    hue at 1, turning the short way round the colour wheel (blue → violet → red → orange
    for the default hues, never through grey)."""
    t = min(max(float(t), 0.0), 1.0)
    h0, s0, v0, _ = START_COLOR.getHsvF()
    h1, s1, v1, _ = END_COLOR.getHsvF()
    dh = h1 - h0
    if dh > 0.5:
        dh -= 1.0
    elif dh < -0.5:
        dh += 1.0
    h = (h0 + t * dh) % 1.0
    c = QColor.fromHsvF(h, s0 + t * (s1 - s0), v0 + t * (v1 - v0))
    c.setAlpha(alpha)
    return c


def plot_colors() -> tuple[QColor, QColor]:
    """(background, foreground) for plots, from the application palette (light or dark)."""
    from PySide6.QtGui import QGuiApplication, QPalette

    app = QGuiApplication.instance()
    pal = app.palette() if app is not None else QPalette()
    return pal.color(QPalette.ColorRole.Base), pal.color(QPalette.ColorRole.Text)


def style_plot(plot, foreground: QColor) -> None:
    """Axes and title of a pyqtgraph PlotItem in the palette's text colour."""
    for name in ("left", "bottom"):
        ax = plot.getAxis(name)
        ax.setPen(foreground)
        ax.setTextPen(foreground)
