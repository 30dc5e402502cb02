"""The amplitude and phase plots of the spectrum pane (one GraphicsLayoutWidget, shared k axis).

Drawing follows STYLE.md: one ``PlotCurveItem(connect="pairs")`` for every stem, one
scatter for the tips, data updated in place with ``setData``. Only the k inside the view
are handed to the items (clip to view), and when there are more of them than pixels the
largest amplitude of each pixel column is kept (peak downsampling) — all with numpy, no
per-point Python loop. The plots know nothing of the Document: the pane feeds them.
"""

from __future__ import annotations

import numpy as np
import pyqtgraph as pg
from PySide6.QtCore import Qt, Signal
from PySide6.QtGui import QFontMetrics
from PySide6.QtWidgets import QGraphicsView

from ..items.handles import DragHandles
from ..items.scatter import Spots, nearly_equal
from ..theme import ACCENT, GHOST_ALPHA, plot_colors, shape_color

__all__ = ["SpectrumPlots", "LOG_DECADES", "SPECTRUM_PLOTS_MIN_HEIGHT"]

#: How far below the largest |c(k)| the log scale reaches (smaller values sit on the floor).
LOG_DECADES = 12.0
#: the plots' least height: |c(k)| keeps 120 px of plot, θ(k) about 40 (a small screen)
SPECTRUM_PLOTS_MIN_HEIGHT = 215
#: the height of |c(k)|'s k axis, which draws the grid but no numbers
AMP_K_AXIS_PX = 4


def _set_curve(item: pg.PlotCurveItem, x: np.ndarray, y: np.ndarray) -> None:
    """``item.setData(x, y)`` unless it already shows that (up to rounding noise): an
    unchanged item is not repainted, so a drag that moves one stem leaves the other
    plot alone."""
    ox, oy = item.getData()
    if ox is not None and nearly_equal(ox, x) and nearly_equal(oy, y):
        return
    item.setData(x, y)


def _stems(x: np.ndarray, y: np.ndarray, base: float) -> tuple[np.ndarray, np.ndarray]:
    """x, y arrays of 2·n points drawing n vertical segments from ``base`` (connect='pairs')."""
    x2 = np.repeat(x, 2)
    y2 = np.empty(x2.size)
    y2[0::2] = base
    y2[1::2] = y
    return x2, y2


class SpectrumPlots(pg.GraphicsLayoutWidget):
    """|c(k)| stems over θ(k) points, with the selected k highlighted in both.

    Signals
    -------
    sigViewChanged() : the visible k range changed (pan, zoom, quick range).
    """

    sigViewChanged = Signal()

    def __init__(self, parent=None) -> None:
        bg, fg = plot_colors()
        super().__init__(parent, show=False)
        # a solid background is one fill; pyqtgraph's background cache blits a pixmap
        # instead, which Qt's raster engine splits over its thread pool and waits for
        # (slower per repaint, and much slower when the cores are busy)
        self.setCacheMode(QGraphicsView.CacheModeFlag.CacheNone)
        self.setBackground(bg)
        # |c(k)| gets 3/5 of it: at least 120 px of plot once the axes are drawn (k is
        # labelled once, under θ), θ(k) the rest: short on a 1024×700 screen
        self.setMinimumHeight(SPECTRUM_PLOTS_MIN_HEIGHT)
        self.ci.setContentsMargins(2, 2, 2, 2)
        self._log = False
        self._degrees = True
        self._which_color = shape_color("start")
        self._c = np.zeros(0, dtype=complex)
        self._amp = np.zeros(0)
        self._ghost_c: np.ndarray | None = None
        self._auto_y = True
        self._top = 0.0
        self._y_range = (0.0, 0.0)
        self._shown_top = 1.0
        self._ghost_top = -np.inf
        self._selected = 1
        self._floor = 1e-12
        self._shown_k = np.zeros(0, dtype=int)
        self._selection_drawn: tuple | None = None

        self.amp_plot = self.addPlot(row=0, col=0)
        self.phase_plot = self.addPlot(row=1, col=0)
        self.ci.layout.setRowStretchFactor(0, 3)
        self.ci.layout.setRowStretchFactor(1, 2)
        self.phase_plot.setXLink(self.amp_plot)
        for plot in (self.amp_plot, self.phase_plot):
            plot.showGrid(x=True, y=True, alpha=0.15)
            plot.setMenuEnabled(False)
            plot.hideButtons()
            for name in ("left", "bottom"):
                ax = plot.getAxis(name)
                ax.setPen(fg)
                ax.setTextPen(fg)
                ax.enableAutoSIPrefix(False)
        self.amp_plot.setLabel("left", "|c(k)|")
        self.phase_plot.setLabel("left", "θ(k)", units="°")
        self.phase_plot.setLabel("bottom", "k")
        # the two plots share k: its numbers under θ(k) only, |c(k)| keeps the grid
        amp_k = self.amp_plot.getAxis("bottom")
        amp_k.setStyle(showValues=False)
        amp_k.setHeight(AMP_K_AXIS_PX)
        self.amp_plot.getAxis("left").setWidth(52)
        self.phase_plot.getAxis("left").setWidth(52)
        # wheel and drag zoom/pan k; |c| is fitted to the visible stems (log scale for small
        # ones), θ spans one turn
        self.amp_plot.setMouseEnabled(x=True, y=False)
        self.phase_plot.setMouseEnabled(x=True, y=False)
        self.amp_vb = self.amp_plot.getViewBox()
        self.amp_vb.setMinimumHeight(120)  # the stems stay readable on a small screen
        self.phase_vb = self.phase_plot.getViewBox()
        # y is fitted here (cheaper than pyqtgraph's auto-range over every item's bounds)
        self.amp_vb.enableAutoRange(enable=False)
        self.phase_vb.enableAutoRange(enable=False)
        self.phase_vb.sigResized.connect(self._phase_ticks)  # fewer ticks when short

        ghost = shape_color("end", GHOST_ALPHA)
        self.ghost_stems = pg.PlotCurveItem(connect="pairs", pen=pg.mkPen(ghost, width=3),
                                            skipFiniteCheck=True)
        self.ghost_tips = pg.ScatterPlotItem(size=7, pen=pg.mkPen(ghost), brush=None)
        self.ghost_phase = pg.ScatterPlotItem(size=7, pen=pg.mkPen(ghost), brush=None)
        self.stems = pg.PlotCurveItem(connect="pairs", pen=pg.mkPen(self._which_color, width=1.5),
                                      skipFiniteCheck=True)
        self.tips = DragHandles(size=8, pen=pg.mkPen(self._which_color),
                                brush=pg.mkBrush(self._which_color))
        self.phase_points = DragHandles(size=8, pen=pg.mkPen(self._which_color),
                                        brush=pg.mkBrush(self._which_color))
        accent = pg.mkPen(ACCENT, width=2.5)
        self.sel_stem = pg.PlotCurveItem(connect="pairs", pen=accent)
        self.sel_tip = Spots(size=12, pen=pg.mkPen(ACCENT, width=2), brush=pg.mkBrush(ACCENT))
        self.sel_phase = Spots(size=12, pen=pg.mkPen(ACCENT, width=2), brush=pg.mkBrush(ACCENT))
        band = pg.mkPen(ACCENT, width=1, style=Qt.PenStyle.DotLine)
        self.sel_line_amp = pg.InfiniteLine(angle=90, movable=False, pen=band)
        self.sel_line_phase = pg.InfiniteLine(angle=90, movable=False, pen=band)
        nu_pen = pg.mkPen(fg, width=1, style=Qt.PenStyle.DashLine)
        self.nu_lines = [pg.InfiniteLine(angle=90, movable=False, pen=nu_pen) for _ in range(2)]
        for item in (self.ghost_stems, self.ghost_tips, self.stems, self.sel_line_amp,
                     self.sel_stem, self.tips, self.sel_tip, *self.nu_lines):
            self.amp_plot.addItem(item, ignoreBounds=item in (self.sel_line_amp, *self.nu_lines))
        for item in (self.ghost_phase, self.sel_line_phase, self.phase_points, self.sel_phase):
            self.phase_plot.addItem(item, ignoreBounds=item is self.sel_line_phase)
        # the selection marks sit above the handles but let the drags through
        for item in (self.sel_tip, self.sel_phase):
            item.setZValue(5)
            item.setAcceptedMouseButtons(Qt.MouseButton.NoButton)
            item.setAcceptHoverEvents(False)
        self.tips.setZValue(4)
        self.phase_points.setZValue(4)
        for line in self.nu_lines:
            line.hide()
        self.set_degrees(True)
        self.amp_vb.sigXRangeChanged.connect(self._on_range)
        self.amp_vb.sigResized.connect(self._on_range)


    # -- coordinates -----------------------------------------------------------------
    def amp_to_y(self, a):
        """View y of an amplitude (log10 on the log scale, clipped to the floor)."""
        if self._log:
            return np.log10(np.maximum(a, self._floor))
        return a

    def y_to_amp(self, y):
        return 10.0 ** np.asarray(y) if self._log else np.maximum(np.asarray(y), 0.0)

    def phase_to_y(self, theta):
        return np.degrees(theta) if self._degrees else theta

    def y_to_phase(self, y):
        return np.radians(y) if self._degrees else np.asarray(y, dtype=float)

    @property
    def log_scale(self) -> bool:
        return self._log

    @property
    def degrees(self) -> bool:
        return self._degrees

    # -- settings ----------------------------------------------------------------------
    def set_shape_color(self, which: str) -> None:
        col = shape_color(which)
        self.stems.setPen(pg.mkPen(col, width=1.5))
        for item in (self.tips, self.phase_points):
            item.setPen(pg.mkPen(col))
            item.setBrush(pg.mkBrush(col))
        ghost = shape_color("end" if which == "start" else "start", GHOST_ALPHA)
        self.ghost_stems.setPen(pg.mkPen(ghost, width=3))
        self.ghost_tips.setPen(pg.mkPen(ghost))
        self.ghost_phase.setPen(pg.mkPen(ghost))

    def set_log(self, on: bool) -> None:
        if bool(on) == self._log:
            return
        self._log = bool(on)
        self.amp_plot.getAxis("left").setLogMode(self._log)
        self._auto_y = True
        self.redraw()

    def set_degrees(self, on: bool) -> None:
        self._degrees = bool(on)
        half = 180.0 if self._degrees else np.pi
        self.phase_plot.setLabel("left", "θ(k)", units="°" if self._degrees else "rad")
        self.phase_vb.setYRange(-half * 1.06, half * 1.06, padding=0)
        self._phase_ticks()
        self.redraw()

    def _phase_ticks(self, *_args) -> None:
        """θ's ticks, as many as fit: every quarter turn when the plot is tall enough for
        their labels not to touch, else ±half and 0, else 0 alone (a small screen)."""
        quarter = np.pi / 2 if not self._degrees else 90.0
        labels = ({-180.0: "−180", -90.0: "−90", 0.0: "0", 90.0: "90", 180.0: "180"}
                  if self._degrees else
                  {-np.pi: "−π", -np.pi / 2: "−π/2", 0.0: "0", np.pi / 2: "π/2", np.pi: "π"})
        height = self.phase_vb.height()
        span = 2 * (2 * quarter) * 1.06  # the y range shown
        px_per_quarter = height / span * quarter if height > 0 else np.inf
        ax = self.phase_plot.getAxis("left")
        need = QFontMetrics(ax.style.get("tickFont") or ax.font()).height() + 2
        step = 1 if px_per_quarter >= need else (2 if 2 * px_per_quarter >= need else 4)
        values = [v for i, v in enumerate(sorted(labels)) if (i - 2) % step == 0]
        ticks = [(v, labels[v]) for v in values]
        if ticks != getattr(self, "_ticks_shown", None):
            self._ticks_shown = ticks
            self.phase_plot.getAxis("left").setTicks([ticks])

    def phase_tick_values(self) -> list[float]:
        """The θ values labelled on the phase axis now."""
        return [v for v, _ in getattr(self, "_ticks_shown", [])]

    def set_x_range(self, lo: float, hi: float) -> None:
        self.amp_vb.setXRange(lo, hi, padding=0)

    def set_x_limits(self, lo: float, hi: float) -> None:
        for vb in (self.amp_vb, self.phase_vb):
            vb.setLimits(xMin=lo, xMax=hi)

    def set_filter_nu(self, nu: int | None) -> None:
        """Mark the low-pass cut-off ±ν (None hides the marks)."""
        for line, x in zip(self.nu_lines, (-1, 1), strict=True):
            if nu is None:
                line.hide()
            else:
                line.setValue(x * (nu + 0.5))
                line.show()

    def freeze_y(self, frozen: bool) -> bool:
        """Stop (or resume) fitting y so a drag maps the cursor steadily.

        Returns whether fitting was on before (pass it back to resume after the drag)."""
        was = self._auto_y
        self._auto_y = False if frozen else was
        return was

    # -- data ---------------------------------------------------------------------------
    def set_spectrum(self, c: np.ndarray) -> None:
        """The spectrum to show, in FFT order (``c[k]`` is c(k)); not copied."""
        self._c = c
        self._amp = np.abs(c)
        top = float(self._amp[1:].max()) if c.size > 1 else 0.0
        self._top = top
        self._floor = top * 10.0 ** (-LOG_DECADES) if top > 0 else 1e-300
        self.redraw()

    def set_ghost(self, c: np.ndarray | None) -> None:
        """The other shape's spectrum (FFT order), or None for no ghost."""
        self._ghost_c = c
        self._draw_ghost()

    def set_selected(self, k: int) -> None:
        if int(k) == self._selected and self._selection_drawn == self._selection_state():
            return  # drawn with the spectrum already
        self._selected = int(k)
        self._draw_selection()

    def _selection_state(self) -> tuple:
        return (self._selected, id(self._c), self._log, self._degrees)

    def top(self) -> float:
        """The largest |c(k)|, k ≠ 0, of the spectrum shown."""
        return self._top

    def shown_keys(self) -> np.ndarray:
        """The k currently drawn (after clipping and downsampling)."""
        return self._shown_k

    def set_auto_y(self, on: bool) -> None:
        """Fit the amplitude axis to the visible stems after each change (off during a
        drag, so the cursor maps steadily)."""
        self._auto_y = bool(on)
        if on:
            self._fit_y()

    # -- drawing ------------------------------------------------------------------------
    def _on_range(self, *args) -> None:
        self.redraw()
        self.sigViewChanged.emit()

    def _visible(self, amp: np.ndarray) -> np.ndarray:
        """The k to draw (sorted): those in view, k = 0 left out, peak-downsampled to the
        pixel width when there are more than twice as many as pixels."""
        n = amp.size
        if n == 0:
            return np.zeros(0, dtype=int)
        kmin, kmax = -((n - 1) // 2), n // 2
        (x0, x1), _ = self.amp_vb.viewRange()
        lo = int(max(np.ceil(x0), kmin))
        hi = int(min(np.floor(x1), kmax))
        ks = np.arange(lo, hi + 1)
        if lo <= 0 <= hi:
            ks = np.delete(ks, -lo)
        width = max(64, int(self.amp_vb.width()))
        if ks.size > 2 * width:
            per = int(np.ceil(ks.size / width))
            pad = (-ks.size) % per
            a = np.concatenate([amp[ks % n], np.full(pad, -1.0)]).reshape(-1, per)
            pick = np.argmax(a, axis=1) + np.arange(a.shape[0]) * per
            ks = np.concatenate([ks, np.zeros(pad, dtype=int)])[pick]
            k = self._selected
            if lo <= k <= hi and k != 0 and k not in ks:  # the selection stays grabbable
                ks = np.insert(ks, np.searchsorted(ks, k), k)
        return ks

    def _base(self) -> float:
        return float(np.log10(self._floor)) if self._log else 0.0

    def redraw(self) -> None:
        """Redraw stems, tips and phase points from the stored spectrum."""
        ks = self._visible(self._amp)
        idx = ks % max(self._c.size, 1)
        amp = self._amp[idx]
        kx = ks.astype(float)
        ya = self.amp_to_y(amp)
        _set_curve(self.stems, *_stems(kx, ya, self._base()))
        self.tips.set_handles(kx, ya, ks)
        # phases of negligible coefficients are rounding noise: not drawn
        sig = amp > self._floor * 1e3
        self.phase_points.set_handles(kx[sig], self.phase_to_y(np.angle(self._c[idx[sig]])),
                                      ks[sig])
        self._shown_k = ks
        self._shown_top = float(ya.max()) if ya.size else 1.0
        self._draw_ghost()
        self._draw_selection()
        if self._auto_y:
            self._fit_y()

    def _fit_y(self) -> None:
        """Amplitude axis from the floor (or 0) to the tallest visible stem, ghost included."""
        top = max(self._shown_top, self._ghost_top if self._ghost_c is not None else -np.inf)
        base = self._base()
        if not np.isfinite(top) or top <= base:
            top = base + 1.0
        pad = 0.08 * (top - base)
        lo, hi = base - (0.02 * (top - base) if not self._log else 0.0), top + pad
        if (lo, hi) != self._y_range:
            self._y_range = (lo, hi)
            self.amp_vb.setYRange(lo, hi, padding=0)

    def _draw_ghost(self) -> None:
        items = (self.ghost_stems, self.ghost_tips, self.ghost_phase)
        if self._ghost_c is None:
            if self.ghost_stems.isVisible():
                for item in items:
                    item.setData([], [])
                    item.hide()
            return
        amp_all = np.abs(self._ghost_c)
        ks = self._visible(amp_all)
        idx = ks % self._ghost_c.size
        amp = amp_all[idx]
        kx = ks.astype(float)
        ya = self.amp_to_y(amp)
        self.ghost_stems.setData(*_stems(kx, ya, self._base()))
        self.ghost_tips.setData(kx, ya)
        sig = amp > self._floor * 1e3
        self.ghost_phase.setData(kx[sig], self.phase_to_y(np.angle(self._ghost_c[idx[sig]])))
        self._ghost_top = float(ya.max()) if ya.size else -np.inf
        for item in items:
            item.show()

    def _draw_selection(self) -> None:
        self._selection_drawn = self._selection_state()
        k = self._selected
        self.sel_line_amp.setValue(k)
        self.sel_line_phase.setValue(k)
        n = self._c.size
        empty = np.zeros(0)
        if n == 0 or not (-((n - 1) // 2) <= k <= n // 2) or k == 0:
            _set_curve(self.sel_stem, empty, empty)
            self.sel_tip.set_points(empty, empty)
            self.sel_phase.set_points(empty, empty)
            return
        a = float(self._amp[k])
        y = float(self.amp_to_y(a))
        _set_curve(self.sel_stem, np.array([k, k], dtype=float), np.array([self._base(), y]))
        self.sel_tip.set_points([k], [y])
        if a > self._floor * 1e3:
            self.sel_phase.set_points([k], [float(self.phase_to_y(np.angle(self._c[k])))])
        else:
            self.sel_phase.set_points(empty, empty)
