"""Every colour, pen and marker size of the studio, in one place (UI.md).

The start shape has one hue and the end shape another, in every pane; in-betweens blend
the start hue into the end hue the way round the colour wheel that keeps clear of the
accent; the accent marks the selected frequency everywhere (spectrum, teaching overlay);
frames that cross themselves are flagged in one warning colour. Plot backgrounds and axes
follow the application palette, so the panes match a light or dark desktop theme.

Panes import their colours from here and never from another pane.
"""

from __future__ import annotations

from typing import cast

from PySide6.QtGui import QColor, QGuiApplication, QPalette

__all__ = [
    "START_COLOR",
    "END_COLOR",
    "SHAPE_COLORS",
    "ACCENT",
    "ACCENT_COLOR",
    "CROSSING_COLOR",
    "CURRENT_COLOR",
    "GHOST_ALPHA",
    "KEY_COLOR",
    "KEY_MARKER_PX",
    "KEY_GHOST_ALPHA",
    "HANDLE_SIZE",
    "SELECTED_SIZE",
    "HIT_RADIUS_PX",
    "LARGE_N",
    "MIN_HANDLE_SPACING_PX",
    "MAX_HANDLES",
    "SELECTED_CELL_PX",
    "shape_color",
    "frame_color",
    "background_color",
    "foreground_color",
    "plot_colors",
    "is_dark",
    "contrast",
    "readable",
    "current_color",
    "blend",
    "style_plot",
]

# -- hues ---------------------------------------------------------------------------------
#: The start shape's hue (blue) and the end shape's (orange), by name.
SHAPE_COLORS = {"start": "#2f7fd8", "end": "#e8650f"}
START_COLOR = QColor(SHAPE_COLORS["start"])
END_COLOR = QColor(SHAPE_COLORS["end"])
#: The selected frequency, everywhere (readable on light and dark backgrounds).
ACCENT = "#e6007e"
#: The accent as a colour: frame colours keep clear of it, so an in-between is never
#: mistaken for the teaching circle.
ACCENT_COLOR = QColor(ACCENT)
#: Frames that cross themselves (scrubber ticks, bars, thumbnails, compare view).
CROSSING_COLOR = QColor("#d62728")
#: The current frame's marker in the plots and the contact sheet (neutral, not a hue the
#: shapes or the accent use).
CURRENT_COLOR = QColor("#555555")
#: Key markers on the scrubber and key frames marked in the plots and the contact sheet
#: (a gold apart from both shape hues, the accent and the warning red).
KEY_COLOR = QColor("#c9a227")
#: The size of a key marker on the scrubber (pixels, corner to corner).
KEY_MARKER_PX = 10
#: Opacity (0-255) of the previous and next keys ghosted in the curve editor.
KEY_GHOST_ALPHA = 70
#: Opacity (0-255) of the other shape's ghosted spectrum.
GHOST_ALPHA = 110

# -- marker sizes and level of detail (curve editor, onion skin) -------------------------
HANDLE_SIZE = 7
SELECTED_SIZE = 11
#: Above this vertex count outlines are drawn with thin solid pens (fast to repaint),
#: clipped to the view and thinned on screen (:mod:`fdstudio.ui.items.screen`).
LARGE_N = 512
#: Handles are drawn while neighbouring vertices are at least this far apart on screen
#: (median, pixels): closer, they overlap into a band nobody can grab one from.
MIN_HANDLE_SPACING_PX = 3.0
#: At most this many handles are drawn (those in view); more means zooming in.
MAX_HANDLES = 2048
#: A large selection is marked once per cell of this size (pixels).
SELECTED_CELL_PX = 1.0
#: How near (in screen pixels) the pointer must be to grab a vertex or an edge.
HIT_RADIUS_PX = 8.0


def shape_color(which: str, alpha: int = 255) -> QColor:
    """The hue of ``which`` ("start" or "end"; grey otherwise) with the given opacity."""
    c = QColor(SHAPE_COLORS.get(which, "#888888"))
    c.setAlpha(alpha)
    return c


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
    # the stubs say getHsvF() -> object; it returns (h, s, v, a), floats
    h0, s0, v0, _ = cast(tuple[float, float, float, float], START_COLOR.getHsvF())
    h1, s1, v1, _ = cast(tuple[float, float, float, float], END_COLOR.getHsvF())
    short, long = _arc(h0, h1)
    dh = long if _passes(h0, short, ACCENT_COLOR.hueF()) else short
    h = (h0 + t * dh) % 1.0
    # a little darker mid-way, so yellow-green in-betweens read on white
    dip = 0.18 * (1.0 - abs(2.0 * t - 1.0))
    c = QColor.fromHsvF(h, s0 + t * (s1 - s0), max(0.0, v0 + t * (v1 - v0) - dip))
    c.setAlpha(alpha)
    return c


def blend(a: QColor, b: QColor, t: float) -> QColor:
    """The opaque colour ``t`` of the way from ``a`` to ``b``."""
    return QColor.fromRgbF(a.redF() + (b.redF() - a.redF()) * t,
                           a.greenF() + (b.greenF() - a.greenF()) * t,
                           a.blueF() + (b.blueF() - a.blueF()) * t)


# -- the application palette --------------------------------------------------------------
def _palette() -> QPalette:
    app = QGuiApplication.instance()
    return app.palette() if isinstance(app, QGuiApplication) else QPalette()


def is_dark() -> bool:
    """True when the application palette is a dark theme."""
    return _palette().color(QPalette.ColorRole.Window).lightness() < 128


def _luminance(c: QColor) -> float:
    def lin(v: float) -> float:
        return v / 12.92 if v <= 0.04045 else ((v + 0.055) / 1.055) ** 2.4
    return 0.2126 * lin(c.redF()) + 0.7152 * lin(c.greenF()) + 0.0722 * lin(c.blueF())


def contrast(a: QColor, b: QColor) -> float:
    """The WCAG contrast ratio of two colours (1 … 21; 3 is enough for lines and marks)."""
    la, lb = sorted((_luminance(a), _luminance(b)), reverse=True)
    return (la + 0.05) / (lb + 0.05)


def readable(colour: QColor, base: QColor, ratio: float = 3.0) -> QColor:
    """``colour``, lightened (on a dark ``base``) or darkened (on a light one) until it
    stands ``ratio`` : 1 against ``base`` (a dark desktop's highlight is a dark blue)."""
    c = QColor(colour)
    lighten = base.lightnessF() < 0.5
    for _ in range(12):
        if contrast(c, base) >= ratio:
            break
        c = c.lighter(125) if lighten else c.darker(125)
    return c


def current_color() -> QColor:
    """The current frame's marker: :data:`CURRENT_COLOR` on a light background, a light
    grey on a dark one (the dark grey all but vanished there)."""
    return QColor(CURRENT_COLOR) if not is_dark() else QColor("#b4b4b4")


def background_color() -> QColor:
    """The plots' background: the palette's base colour."""
    return _palette().color(QPalette.ColorRole.Base)


def foreground_color(alpha: int = 255) -> QColor:
    """The palette's text colour, optionally translucent (axes, grid, rubber band)."""
    c = QColor(_palette().color(QPalette.ColorRole.Text))
    c.setAlpha(alpha)
    return c


def plot_colors() -> tuple[QColor, QColor]:
    """(background, foreground) for plots, from the application palette (light or dark)."""
    pal = _palette()
    return pal.color(QPalette.ColorRole.Base), pal.color(QPalette.ColorRole.Text)


def style_plot(plot, foreground: QColor) -> None:
    """Axes of a pyqtgraph PlotItem in the palette's text colour."""
    for name in ("left", "bottom"):
        ax = plot.getAxis(name)
        ax.setPen(foreground)
        ax.setTextPen(foreground)
