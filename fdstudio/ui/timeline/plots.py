"""Curves along q: progress, per-frame step, area and perimeter, self-crossings.

- progress: ``d(c_0, c_q)/D`` and ``d(c_q, c_Q)/D`` (for HFS exactly ``s(q)`` and
  ``1 − s(q)``, docs/math.md §7), with the law's ``s(q)`` dashed, so the law is visible;
- step: ``d(c_{q−1}, c_q)/D`` as bars (the paper's δ(q)/D);
- shape: area and perimeter relative to frame 0;
- self-crossings per frame, red where a frame crosses itself.

A vertical line marks the current frame in each; moving it is all a frame change costs.
In an animation of more keys the plots run over the whole animation, the key frames
marked by thin lines in the key colour, and progress and step are measured segment by
segment like the dashed law: ``d(c_a, c_q)/D_i`` and ``d(c_q, c_b)/D_i`` between the
segment's keys a and b, ``D_i = d(c_a, c_b)``, each from 0 to 1 (a distance from the
animation's first frame over the first-to-last D means nothing there, and in a loop, whose
last frame is its first, D is 0).
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np
import pyqtgraph as pg
from PySide6.QtCore import Qt
from PySide6.QtGui import QFont
from PySide6.QtWidgets import QGraphicsItem, QVBoxLayout, QWidget

from fdstudio import core
from fdstudio.core.compound_quality import sequence_quality
from fdstudio.model.frames import frame_store

from ..theme import (
    CROSSING_COLOR,
    END_COLOR,
    KEY_COLOR,
    START_COLOR,
    current_color,
    plot_colors,
    style_plot,
)
from .key_lines import KeyLines

if TYPE_CHECKING:  # pragma: no cover
    from fdstudio.core.compound_quality import CompoundQuality
    from fdstudio.core.quality import FrameQuality

__all__ = ["TimelinePlots", "PLOTS_MIN_HEIGHT", "segment_progress"]

#: the least height of the plots along q, titles and axes included
PLOTS_MIN_HEIGHT = 120


def _relative(values: np.ndarray) -> np.ndarray:
    ref = values[0] if values.size and abs(values[0]) > 1e-300 else (
        np.max(np.abs(values)) if values.size else 1.0)
    return values / (ref if ref else 1.0)


def segment_progress(frames: np.ndarray, key_frames, layout=None
                     ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Progress measured within each segment: (x, from_start, to_end, step).

    ``x``, ``from_start`` and ``to_end`` run over every segment's frames a … b, a NaN
    between segments (the key frame ends one and starts the next); ``step`` has one value
    per frame q = 1 … Q, ``d(c_{q−1}, c_q)`` over the D of the segment it lies in. A
    compound ``layout`` (offsets, holes) measures as the timeline's quality does.
    """
    keys = [int(f) for f in key_frames]
    xs, d0s, d1s = [], [], []
    step = np.zeros(max(frames.shape[0] - 1, 0))
    for i, (a, b) in enumerate(zip(keys[:-1], keys[1:], strict=True)):
        seg = frames[a:b + 1]
        q: FrameQuality | CompoundQuality
        offsets, holes = layout or (None, None)
        q = sequence_quality(seg, offsets, holes, crossings=False)
        total = q.total if q.total > 0 else 1.0
        xs.append(np.arange(a, b + 1, dtype=float))
        d0s.append(q.from_start / total)
        d1s.append(q.to_end / total)
        step[a:b] = q.step / total
        if i + 2 < len(keys):
            for part in (xs, d0s, d1s):
                part.append(np.array([np.nan]))
    if not xs:
        return np.zeros(0), np.zeros(0), np.zeros(0), step
    return np.concatenate(xs), np.concatenate(d0s), np.concatenate(d1s), step


class TimelinePlots(QWidget):
    """Four small plots over q = 0 … Q sharing one x axis."""

    def __init__(self, document, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.document = document
        self.store = frame_store(document)
        self.view = pg.GraphicsLayoutWidget()
        self._bg, self._fg = plot_colors()
        self.view.setBackground(self._bg)
        # the four plots stay readable however small the window (UI review: >= 120 px)
        self.view.setMinimumHeight(PLOTS_MIN_HEIGHT)
        self.view.setToolTip(
            "Along the frames: progress d(c0,cq)/D and d(cq,cQ)/D (dashed: the law s(q)), "
            "the step d(c(q−1),cq)/D (and the largest visual step: the area changed "
            "between two frames, as a share of the whole change), area and perimeter "
            "relative to frame 0, and self-crossings per frame"
        )
        lay = QVBoxLayout(self)
        lay.setContentsMargins(0, 0, 0, 0)
        lay.addWidget(self.view)
        s0, s1 = START_COLOR.name(), END_COLOR.name()
        self.progress = self._plot(
            f'<span style="color:{s0}">d(c<sub>0</sub>,c<sub>q</sub>)/D</span> · '
            f'<span style="color:{s1}">d(c<sub>q</sub>,c<sub>Q</sub>)/D</span> · '
            "s(q) dashed", 0)
        self._step_title = (f'<span style="color:{s0}">step d(c<sub>q−1</sub>,c<sub>q</sub>)'
                            '/D</span>')
        self.step = self._plot(self._step_title, 1)
        self.shape = self._plot(f'<span style="color:{s0}">area</span> · '
                                f'<span style="color:{s1}">perimeter</span> (÷ frame 0)', 2)
        self.crossings = self._plot(f'<span style="color:{CROSSING_COLOR.name()}">'
                                    "self-crossings</span>", 3)
        for p in (self.step, self.shape, self.crossings):
            p.setXLink(self.progress)
        pen0 = pg.mkPen(START_COLOR, width=2)
        pen1 = pg.mkPen(END_COLOR, width=2)
        self.from_start = self.progress.plot(pen=pen0, name="d(c0,cq)/D")
        self.to_end = self.progress.plot(pen=pen1, name="d(cq,cQ)/D")
        dashed = pg.mkPen((128, 128, 128), width=1, style=Qt.PenStyle.DashLine)
        self.law = self.progress.plot(pen=dashed, name="s(q)")
        self.step_bars = pg.BarGraphItem(x=[0], height=[0], width=0.8,
                                         brush=pg.mkBrush(START_COLOR))
        self.step.addItem(self.step_bars)
        self.area = self.shape.plot(pen=pg.mkPen(START_COLOR, width=2), name="area")
        self.perimeter = self.shape.plot(pen=pg.mkPen(END_COLOR, width=2), name="perimeter")
        self.cross_bars = pg.BarGraphItem(x=[0], height=[0], width=0.8,
                                          brush=pg.mkBrush(CROSSING_COLOR))
        self.crossings.addItem(self.cross_bars)
        # the crossings a Suggest replaced, outlined, while its settings stay applied
        self.fixed_bars = pg.BarGraphItem(x=[0], height=[0], width=0.8, brush=pg.mkBrush(None),
                                          pen=pg.mkPen(CROSSING_COLOR, width=1,
                                                       style=Qt.PenStyle.DotLine))
        self.fixed_bars.setZValue(-1)
        self.crossings.addItem(self.fixed_bars)
        self._fixed: tuple[object, np.ndarray] | None = None
        self.lines = []
        for p in (self.progress, self.step, self.shape, self.crossings):
            line = pg.InfiniteLine(angle=90, movable=False,
                                   pen=pg.mkPen(current_color(), width=1.5,
                                                style=Qt.PenStyle.DashLine))
            p.addItem(line, ignoreBounds=True)
            self.lines.append(line)
        # every inner key frame marked in each plot, one item a plot (one paint for all)
        self.key_lines: list[KeyLines] = []
        for p in (self.progress, self.step, self.shape, self.crossings):
            marks = KeyLines(pg.mkPen(KEY_COLOR, width=1))
            marks.setZValue(-5)
            p.addItem(marks, ignoreBounds=True)
            self.key_lines.append(marks)
        # what stays put while the playhead moves is painted once: each move repaints the
        # strips its dashed lines leave and enter, and every item crossing them painted
        # all of itself again (2 px curves of a 100-key animation are thousands of line
        # segments: ~2 ms each of a dozen a step)
        # (a PlotDataItem paints nothing itself: the cache goes on its curve)
        curves = [c.curve for c in (self.from_start, self.to_end, self.law, self.area,
                                    self.perimeter)]
        for item in (*curves, self.step_bars, self.cross_bars, self.fixed_bars,
                     *self.key_lines):
            item.setCacheMode(QGraphicsItem.CacheMode.DeviceCoordinateCache)
        self.store.frames_ready.connect(self._on_data)
        self.store.quality_ready.connect(self._on_data)
        self.store.failed.connect(self._on_data)  # no frames: no chart of the ones before
        document.frame_changed.connect(self._on_frame_changed)
        self._on_data()
        self._on_frame_changed(document.frame)

    def _plot(self, title: str, col: int) -> pg.PlotItem:
        p = self.view.addPlot(row=0, col=col)
        p.setTitle(title, size="8pt", color=self._fg.name())
        style_plot(p, self._fg)
        p.setMenuEnabled(False)
        p.setMouseEnabled(x=False, y=False)
        p.hideButtons()
        p.showGrid(x=False, y=True, alpha=0.25)
        p.getAxis("left").setWidth(34)
        p.getAxis("bottom").setHeight(18)
        for ax in ("left", "bottom"):
            p.getAxis(ax).setStyle(tickFont=QFont("", 7))
            # the left axis draws the grid across the plot: without a cache every move of
            # the playhead replayed all eight axes' pictures (~6-15 ms a frame)
            p.getAxis(ax).setCacheMode(QGraphicsItem.CacheMode.DeviceCoordinateCache)
        return p

    def _law(self) -> tuple[np.ndarray, np.ndarray]:
        """(x, s) of the dashed law: each segment's s(q) between its keys."""
        doc = self.document
        frames = doc.key_frames()
        xs, ys = [], []
        for i in range(doc.segment_count()):
            s = doc.segment(i).settings
            x = np.arange(s.frames + 1, dtype=float)
            try:
                law = core.progress(s.frames, s.law, s.ratio, s.law_points)
            except ValueError:
                law = x / max(s.frames, 1)
            xs.append(x + frames[i])
            ys.append(np.asarray(law, dtype=float))
            if i + 1 < doc.segment_count():  # a break between segments
                xs.append(np.array([np.nan]))
                ys.append(np.array([np.nan]))
        return np.concatenate(xs), np.concatenate(ys)

    def key_frames_marked(self) -> list[float]:
        """The frames marked as keys in the plots (tests)."""
        return self.key_lines[0].frames()

    def _mark_keys(self) -> None:
        doc = self.document
        inner = list(doc.key_frames()[1:-1]) if doc.key_count() > 2 or doc.loop else []
        for marks in self.key_lines:
            marks.set_frames(inner)

    def mark_fixed(self, settings, before: np.ndarray | None) -> None:
        """Outline ``before`` (the per-frame crossings of the setting a Suggest replaced)
        behind the bars while the document's settings are ``settings``."""
        self._fixed = None if before is None else (settings, np.asarray(before))
        self._on_data()

    def fixed_crossings(self) -> np.ndarray | None:
        """The outlined crossings shown now (None when nothing is marked)."""
        return None if self._fixed is None else self._fixed[1]

    def _draw_fixed(self, qmax: int) -> None:
        fixed = self._fixed
        if fixed is not None and (fixed[0] != self.document.settings
                                  or fixed[1].size != qmax + 1):
            self._fixed = fixed = None  # another edit since: the marks no longer apply
        if fixed is None:
            self.fixed_bars.setOpts(x=[0], height=[0])
            return
        before = np.maximum(fixed[1], 0)
        self.fixed_bars.setOpts(x=np.arange(before.size, dtype=float), height=before)

    def _on_data(self) -> None:
        qmax = self.document.total_frames()  # the whole animation (Q for two keys)
        self._draw_fixed(qmax)
        q = self.store.quality()
        x = np.arange(qmax + 1, dtype=float)
        self.law.setData(*self._law(), connect="finite")
        self._mark_keys()
        if q is None or q.area.size != qmax + 1:
            for item in (self.from_start, self.to_end, self.area, self.perimeter):
                item.setData([], [])
            self.step_bars.setOpts(x=[0], height=[0])
            self.cross_bars.setOpts(x=[0], height=[0])
            self._show_largest(None)
        else:
            frames = self.store.frames()
            keys = self.document.key_frames()
            if len(keys) > 2 and frames is not None and frames.shape[0] == qmax + 1:
                xs, d0, d1, step = segment_progress(frames, keys, self.store.layout)
                self.from_start.setData(xs, d0, connect="finite")
                self.to_end.setData(xs, d1, connect="finite")
            else:
                total = q.total if q.total > 0 else 1.0
                self.from_start.setData(x, q.from_start / total)
                self.to_end.setData(x, q.to_end / total)
                step = q.step / total
            self.step_bars.setOpts(x=x[1:], height=step, width=0.8)
            self._show_largest(q.largest_share())
            self.area.setData(x, _relative(q.area))
            self.perimeter.setData(x, _relative(q.perimeter))
            cross = np.maximum(q.crossings, 0)
            self.cross_bars.setOpts(x=x, height=cross, width=0.8)
            fixed = self.fixed_crossings()
            top = max(int(cross.max(initial=0)),
                      0 if fixed is None else int(np.max(fixed, initial=0)))
            self.crossings.setYRange(0, max(1, top), padding=0.1)
        for p in (self.progress, self.step, self.shape, self.crossings):
            p.setXRange(-0.5, qmax + 0.5, padding=0)
        self.progress.setYRange(0, 1, padding=0.05)

    def _show_largest(self, share: float | None) -> None:
        """The largest visual step as a share of the whole change (docs/math.md §20) in
        the step plot's title, while it is measured."""
        text = self._step_title
        if share is not None:
            text += f" · largest {100 * share:.0f} %"
        self.step.setTitle(text, size="8pt", color=self._fg.name())

    def largest_shown(self) -> str:
        """The step plot's title as shown (tests)."""
        return self.step.titleLabel.text

    def _on_frame_changed(self, q: int) -> None:
        for line in self.lines:
            line.setValue(q)
