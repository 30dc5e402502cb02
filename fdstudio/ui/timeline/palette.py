"""Colours of the timeline and the onion skin (UI.md: in-betweens blend the start hue into
the end hue; frames that cross themselves are flagged in one warning colour)."""

from __future__ import annotations

from PySide6.QtGui import QColor

__all__ = ["START_COLOR", "END_COLOR", "CROSSING_COLOR", "CURRENT_COLOR", "ACCENT_COLOR",
           "frame_color", "plot_colors", "style_plot"]

try:  # the curve editor's hues, so the onion skin matches the shapes it sits on
    from fdstudio.ui.curve.style import END_COLOR as _END
    from fdstudio.ui.curve.style import START_COLOR as _START
except ImportError:  # pragma: no cover - the curve editor lands in its own issue
    _START, _END = QColor("#2f7fd8"), QColor("#e8650f")

START_COLOR = QColor(_START)
END_COLOR = QColor(_END)
#: Frames that cross themselves (scrubber ticks, bars, thumbnails).
CROSSING_COLOR = QColor("#d62728")
#: The selected-frequency accent of the spectrum and teaching overlay: frame colours keep
#: clear of it, so an in-between is never mistaken for the teaching circle.
ACCENT_COLOR = QColor("#e6007e")
#: The current frame's marker in the plots and the contact sheet (neutral, not a hue the
#: shapes or the accent use).
CURRENT_COLOR = QColor("#555555")


def _arc(h0: float, h1: float) -> tuple[float, float]:
    """Both ways round the hue circle from h0 to h1: (short delta, long delta)."""
    dh = (h1 - h0) % 1.0
    short = dh if dh <= 0.5 else dh - 1.0
    long = short - 1.0 if short > 0 else short + 1.0
    return short, long


def _passes(h0: float, dh: float, h: float, margin: float = 0.09) -> bool:
    """Whether going from h0 by dh passes within ``margin`` of hue h."""
    for k in range(65):
        if abs(((h0 + dh * k / 64) - h + 0.5) % 1.0 - 0.5) < margin:
            return True
    return False


def frame_color(t: float, alpha: int = 255) -> QColor:
    """The colour of a frame at progress ``t = q/Q`` in [0, 1]: the start hue at 0, the end
    hue at 1, turning round the colour wheel the way that keeps clear of the accent
    (blue → cyan → green → yellow → orange for the default hues)."""
    t = min(max(float(t), 0.0), 1.0)
    h0, s0, v0, _ = START_COLOR.getHsvF()
    h1, s1, v1, _ = END_COLOR.getHsvF()
    short, long = _arc(h0, h1)
    dh = long if _passes(h0, short, ACCENT_COLOR.hueF()) else short
    h = (h0 + t * dh) % 1.0
    # a little darker mid-way, so yellow-green in-betweens read on white
    dip = 0.18 * (1.0 - abs(2.0 * t - 1.0))
    c = QColor.fromHsvF(h, s0 + t * (s1 - s0), max(0.0, v0 + t * (v1 - v0) - dip))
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
