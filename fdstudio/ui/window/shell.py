"""The window's shell: what a deferred :class:`~fdstudio.ui.main_window.MainWindow` shows
until its panes are built.

Imports nothing but Qt's widgets, and binds nothing of Qt's namespace (``Qt``): the shell
paints before numpy, scipy and pyqtgraph are imported (issue 15 §5).
"""

from __future__ import annotations

from PySide6.QtCore import QPoint, QRect, QRectF, Signal
from PySide6.QtGui import QColor, QPainter, QPainterPath, QPaintEvent, QPalette, QPen
from PySide6.QtWidgets import QWidget

__all__ = ["LoadingSkeleton"]


class LoadingSkeleton(QWidget):
    """What the window shows until its panes are built: their outlines and "Loading…".

    Drawn in the palette's colours where the built window will have them: a band for the
    menu bar and the toolbar, the curve editor and the spectrum side by side (plot
    background) over the timeline (its controls, then its plots), the status bar's band.
    ``painted`` is emitted after the first paint (the launcher then builds the panes).
    """

    painted = Signal()

    def __init__(self, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.setObjectName("loading_skeleton")
        self._painted = False

    def pane_rects(self) -> dict[str, QRect]:
        """Curve editor, spectrum, timeline and the timeline's plots, in this widget's
        coordinates (the proportions the window opens with)."""
        line = self.fontMetrics().height()
        top = line + 6 + 36  # the menu bar and the toolbar (20 px icons)
        bottom = line + 8  # the status bar
        r = self.rect().adjusted(2, top, -2, -bottom)
        gap = 4
        # the splitter's 600 : 300, but the timeline no lower than about its minimum
        top_h = r.height() - max(r.height() // 3, min(250, r.height() // 2))
        curve_w = round(r.width() * 700 / 1260)
        timeline = QRect(r.left(), r.top() + top_h + gap, r.width(), r.height() - top_h - gap)
        plots_h = round(timeline.height() * 0.55)
        return {
            "curve": QRect(r.left(), r.top(), curve_w - gap, top_h),
            "spectrum": QRect(r.left() + curve_w, r.top(), r.width() - curve_w, top_h),
            "timeline": timeline,
            "plots": timeline.adjusted(6, timeline.height() - plots_h, -6, -6),
        }

    def paintEvent(self, event: QPaintEvent) -> None:
        # QPainter's setPen/setBrush (and QColor(QColor)) are not called: resolving their
        # overloads binds Qt's whole namespace, 15-25 ms before the first paint
        p = QPainter(self)  # its pen: the palette's text colour, its font: the widget's
        p.setRenderHint(QPainter.RenderHint.Antialiasing)
        palette = self.palette()
        fill = palette.brush(QPalette.ColorRole.Base)  # theme.background_color
        line = QPen()
        line.setColor(QColor.fromRgba(palette.color(QPalette.ColorRole.Text).rgba()))
        line.setWidthF(1.0)
        rects = self.pane_rects()
        p.setOpacity(0.16)
        for name in ("curve", "spectrum", "plots", "timeline"):
            path = QPainterPath()
            path.addRoundedRect(QRectF(rects[name]).adjusted(0.5, 0.5, -0.5, -0.5), 3, 3)
            if name != "timeline":  # the timeline's controls are on the window's colour
                p.setOpacity(1.0)
                p.fillPath(path, fill)
                p.setOpacity(0.16)
            p.strokePath(path, line)
        p.setOpacity(0.6)
        font = p.font()
        font.setPointSizeF(font.pointSizeF() * 1.25)
        p.setFont(font)
        text, fm, curve = "Loading…", p.fontMetrics(), rects["curve"]
        p.drawText(curve.center() + QPoint(-fm.horizontalAdvance(text) // 2,
                                           (fm.ascent() - fm.descent()) // 2), text)
        p.end()
        if not self._painted:
            self._painted = True
            self.painted.emit()
