"""Two modes side by side on the same shapes, playing in sync (e.g. HFS against casting,
the paper's Fig. 4 against Fig. 3).

The left view shows the document's own frames, the right one the same matched pair under
the same settings in another mode (and optionally another Q). Both follow
``document.frame``; with a different Q the other side shows the frame at the same
progress, ``q' = round(q · Q'/Q)``. The other sequence is computed only while the view
is shown, off the GUI thread when large, and during a drag only once it holds still (as
the document's own frames, :mod:`fdstudio.model.frames`).

In an animation of more keys both sides compare the segment under the playhead (its
matched pair, its settings; the other mode over that segment only, not the whole
animation); frames of several contours are drawn contour by contour.
"""

from __future__ import annotations

import numpy as np
import pyqtgraph as pg
from PySide6.QtCore import QTimer
from PySide6.QtWidgets import QHBoxLayout, QLabel, QSpinBox, QVBoxLayout, QWidget

from fdstudio.core import SettingsError
from fdstudio.core.modes import mode_spec
from fdstudio.model.frames import (
    DRAG_DEBOUNCE_MS,
    DRAG_LIVE_SAMPLES,
    SequenceComputer,
    frame_store,
    sequence_samples,
)
from fdstudio.model.view_state import MAX_COMPARE_FRAMES

from ..items.contours import closed_contours, is_compound, thinned
from ..theme import CROSSING_COLOR, frame_color, plot_colors
from .controls import mode_combo

__all__ = ["CompareView", "mapped_frame", "default_compare_mode"]

#: Most vertices drawn in each small compare view.
_POINTS = 1024


def mapped_frame(q: int, frames: int, other_frames: int) -> int:
    """The frame of a Q'-step sequence at the progress of frame q of a Q-step one."""
    if frames <= 0:
        return 0
    return int(min(max(round(q * other_frames / frames), 0), other_frames))


def default_compare_mode(mode: str) -> str:
    """What to compare a mode with by default: casting against HFS, anything else
    against casting (the paper's Figs. 3 and 4)."""
    return "hfs" if mode == "cast" else "cast"


class _Side:
    """One side of the compare view: a PlotItem with the frame's curve."""

    def __init__(self, plot: pg.PlotItem, foreground) -> None:
        self.plot = plot
        self._fg = foreground
        plot.setMenuEnabled(False)
        plot.hideButtons()
        plot.setAspectLocked(True)
        plot.hideAxis("left")
        plot.hideAxis("bottom")
        plot.setMouseEnabled(x=False, y=False)
        self.curve = pg.PlotCurveItem(skipFiniteCheck=True, antialias=True)
        plot.addItem(self.curve)
        self._title = None

    def show_frame(self, z: np.ndarray | None, t: float, title: str, crosses: bool,
                   offsets: tuple[int, ...] | None = None) -> None:
        """Draw frame ``z`` (its contours kept apart when ``offsets`` names several)."""
        if z is None:
            self.curve.setData([], [], connect="all")
        else:
            col = frame_color(t)
            if offsets is not None and is_compound(offsets) and offsets[-1] == z.size:
                zt, o = thinned(z, offsets, _POINTS)
                closed, connect = closed_contours(zt, o)
                self.curve.setData(closed.real, closed.imag, pen=pg.mkPen(col, width=2),
                                   connect=connect)
            else:
                if z.size > _POINTS:
                    z = z[:: -(-z.size // _POINTS)]
                closed = np.concatenate((z, z[:1]))
                self.curve.setData(closed.real, closed.imag, pen=pg.mkPen(col, width=2),
                                   connect="all")
        colour = CROSSING_COLOR.name() if crosses else self._fg.name()
        if (title, colour) != self._title:  # laying out the title text costs; skip repeats
            self._title = (title, colour)
            self.plot.setTitle(title, size="9pt", color=colour)


#: the least width and height of each side
MIN_SIDE = 300


class CompareView(QWidget):
    """The document's mode and another one, at the same frame (or the same progress)."""

    def __init__(self, document, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.document = document
        self.store = frame_store(document)
        self.other = SequenceComputer(self)
        self.mode = mode_combo("The mode shown on the right, on the same shapes and settings")
        self.frames = QSpinBox()
        self.frames.setRange(0, MAX_COMPARE_FRAMES)
        self.frames.setSpecialValueText("same Q")
        self.frames.setKeyboardTracking(False)
        self.frames.setToolTip("Q of the right-hand sequence (same Q: frame for frame; "
                               "otherwise the frame at the same progress q/Q)")
        self.note = QLabel()
        bg, fg = plot_colors()
        # one view for both sides: one scene to paint per frame, not two
        self.view = pg.GraphicsLayoutWidget()
        self.view.setBackground(bg)
        # two sides of at least 300 px each (it has a window of its own)
        self.view.setMinimumSize(2 * MIN_SIDE + 20, MIN_SIDE)
        self.left = _Side(self.view.addPlot(row=0, col=0), fg)
        self.right = _Side(self.view.addPlot(row=0, col=1), fg)
        self.right.plot.setXLink(self.left.plot)
        self.right.plot.setYLink(self.left.plot)
        head = QHBoxLayout()
        head.addWidget(QLabel("compare with"))
        head.addWidget(self.mode)
        head.addWidget(QLabel("Q"))
        head.addWidget(self.frames)
        head.addWidget(self.note, 1)
        lay = QVBoxLayout(self)
        lay.setContentsMargins(0, 0, 0, 0)
        lay.addLayout(head)
        lay.addWidget(self.view, 1)
        self.mode.activated.connect(
            lambda _i: document.set_view(compare_mode=self.mode.currentData()))
        self.frames.valueChanged.connect(lambda v: document.set_view(compare_frames=int(v)))
        self.store.frames_ready.connect(self._on_own_frames)
        self.store.quality_ready.connect(self._redraw)
        self.other.frames_ready.connect(self._on_other_frames)
        self.other.quality_ready.connect(self._redraw)
        self.other.failed.connect(self._on_failed)
        document.frame_changed.connect(self._redraw)
        document.view_changed.connect(self._on_view_changed)
        self._pending = QTimer(self)
        self._pending.setSingleShot(True)
        self._pending.setInterval(DRAG_DEBOUNCE_MS)
        self._pending.timeout.connect(self._recompute)
        document.sequence_changed.connect(self._on_sequence_changed)
        document.preview_ended.connect(self._on_preview_ended)
        self._key = None
        self._on_view_changed()

    # -- settings of the right-hand side -----------------------------------------
    def other_mode(self) -> str:
        return self.document.view.compare_mode or default_compare_mode(self.document.settings.mode)

    def other_frames(self) -> int:
        q = self.document.view.compare_frames
        return q if q > 0 else self.document.settings.frames

    def other_settings(self):
        s = self.document.settings
        q = self.other_frames()
        changes = {"mode": self.other_mode(), "frames": q}
        if q != s.frames:
            changes["phases"] = None
        return s.replace(**changes)

    def _on_view_changed(self, _name: str = "") -> None:
        for w in (self.mode, self.frames):
            w.blockSignals(True)
        i = self.mode.findData(self.other_mode())
        self.mode.setCurrentIndex(max(i, 0))
        self.frames.setValue(self.document.view.compare_frames)
        for w in (self.mode, self.frames):
            w.blockSignals(False)
        self._recompute()

    def showEvent(self, event) -> None:
        super().showEvent(event)
        self._recompute()

    def _on_sequence_changed(self) -> None:
        if (self.isVisible() and self.document.previewing
                and sequence_samples(self.document) > DRAG_LIVE_SAMPLES):
            self._pending.start()  # (re)start: once the drag holds still
            return
        self._recompute()

    def _on_preview_ended(self, _which: str) -> None:
        if self._pending.isActive():
            self._recompute()

    def _recompute(self) -> None:
        self._pending.stop()
        if not self.isVisible():
            self._key = None  # recompute when shown
            return
        try:
            settings = self.other_settings()
        except SettingsError as exc:
            self.other.clear()
            self._on_failed(str(exc))
            return
        pair = self.document.matched_pair()
        if self._key is not None and self._key[0] is pair and self._key[1] == settings:
            return
        self._key = (pair, settings)
        self.note.setText("")
        self.other.request(pair, settings)
        self._fit()
        self._redraw()

    def _on_failed(self, message: str) -> None:
        self.note.setText(message)
        self.note.setStyleSheet("color: #d62728;")
        self._redraw()

    # -- drawing ------------------------------------------------------------------
    def _fit(self) -> None:
        boxes = [b for b in (self.store.bounds(), self.other.bounds()) if b is not None]
        if not boxes:
            return
        x0 = min(b[0] for b in boxes)
        y0 = min(b[1] for b in boxes)
        x1 = max(b[2] for b in boxes)
        y1 = max(b[3] for b in boxes)
        self.left.plot.setRange(xRange=(x0, x1), yRange=(y0, y1), padding=0.06)

    def _on_own_frames(self) -> None:
        self._fit()
        self._redraw()

    def _on_other_frames(self) -> None:
        self._fit()
        self._redraw()

    def local_frame(self) -> int:
        """The playhead's step inside the current segment (the frame for two keys): both
        sides compare that segment."""
        doc = self.document
        start = doc.key_frames()[doc.current_segment]
        return int(min(max(doc.frame - start, 0), doc.settings.frames))

    def frame_pair(self) -> tuple[int, int]:
        """(q, q'): the frames shown left (of the whole animation) and right (of the
        current segment in the other mode)."""
        q = self.document.frame
        return q, mapped_frame(self.local_frame(), self.document.settings.frames,
                               self.other_frames())

    def _redraw(self, *_args) -> None:
        if not self.isVisible():
            return
        s = self.document.settings
        q, q2 = self.frame_pair()
        own, other = self.store.frames(), self.other.frames()
        qa, qb = self.store.quality(), self.other.quality()
        z = own[q] if own is not None and q < own.shape[0] else None
        z2 = other[q2] if other is not None and q2 < other.shape[0] else None
        c1 = qa is not None and q < qa.crossings.size and qa.crossings[q] > 0
        c2 = qb is not None and q2 < qb.crossings.size and qb.crossings[q2] > 0
        qq = self.other_frames()
        ql = self.local_frame()
        offsets = tuple(int(o) for o in self.document.sequence_layout()[0])
        self.left.show_frame(z, ql / max(s.frames, 1),
                             f"{mode_spec(s.mode).label} · {ql}/{s.frames}", bool(c1), offsets)
        busy = " (computing…)" if other is None and not self.other.error() else ""
        self.right.show_frame(z2, q2 / max(qq, 1),
                              f"{mode_spec(self.other_mode()).label} · {q2}/{qq}{busy}", bool(c2),
                              offsets)
