"""Two modes side by side on the same shapes, playing in sync (e.g. HFS against casting,
the paper's Fig. 4 against Fig. 3).

The left view shows the document's own frames, the right one the same matched pair under
the same settings in another mode (and optionally another Q). Both follow
``document.frame``; with a different Q the other side shows the frame at the same
progress, ``q' = round(q · Q'/Q)``. The other sequence is computed only while the view
is shown, off the GUI thread when large, and during a drag only once it holds still (as
the document's own frames, :mod:`fdstudio.model.frames`).

In an animation of more keys both sides run over the whole animation (issue 13 §2): the
left the document's frames, the right every segment in the other mode — each segment
with its own settings, only the mode (and, if set, Q) changed, on the keys as matched
along the chain, so both sides pass through the very same key polygons at the key
frames. With no mode chosen, each segment is compared with its own partner (casting with
HFS, any other mode with casting), so a sequence of modes is compared with its
counterpart as a whole; a mode chosen applies to every segment ("what if it were all
casting?"). With another Q each segment takes Q' steps and the right shows the frame at
the same progress through the segment under the playhead. A scrubber below runs over
the whole animation with the keys marked (a click on a marker goes to that key; the
markers do not move keys here) and a line names the frame, its segment and its key.
Frames of several contours are drawn contour by contour.
"""

from __future__ import annotations

import numpy as np
import pyqtgraph as pg
from PySide6.QtCore import QTimer
from PySide6.QtWidgets import QHBoxLayout, QLabel, QSpinBox, QVBoxLayout, QWidget

from fdstudio.core import SettingsError
from fdstudio.core.animation import segment_options
from fdstudio.core.modes import mode_spec
from fdstudio.io.limits import frame_budget_problem
from fdstudio.model.frames import (
    DRAG_DEBOUNCE_MS,
    DRAG_LIVE_SAMPLES,
    SequenceComputer,
    frame_store,
    sequence_samples,
)
from fdstudio.model.keyframes import fork
from fdstudio.model.view_state import MAX_COMPARE_FRAMES

from ..items.contours import closed_contours, contour_layout, thinned
from ..theme import CROSSING_COLOR, frame_color, plot_colors
from .controls import mode_combo
from .player import Scrubber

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
        self._title: tuple[str, str] | None = None

    def show_frame(self, z: np.ndarray | None, t: float, title: str, crosses: bool,
                   offsets: tuple[int, ...] | None = None) -> None:
        """Draw frame ``z`` (its contours kept apart when ``offsets`` names several)."""
        if z is None:
            self.curve.setData([], [], connect="all")
        else:
            col = frame_color(t)
            # each contour thinned to its share and closed on itself (one outline: the
            # frame every so many vertices, closed)
            zt, o = thinned(z, contour_layout(offsets, z.size), _POINTS)
            closed, connect = closed_contours(zt, o)
            self.curve.setData(closed.real, closed.imag, pen=pg.mkPen(col, width=2),
                               connect=connect)
        colour = CROSSING_COLOR.name() if crosses else self._fg.name()
        if crosses:  # red alone says nothing to a new user: say why
            title += " · crosses itself"
        if (title, colour) != self._title:  # laying out the title text costs; skip repeats
            self._title = (title, colour)
            self.plot.setTitle(title, size="9pt", color=colour)


#: the least width and height of each side
MIN_SIDE = 300


class CompareView(QWidget):
    """The document's mode and another one, at the same frame (or the same progress), over
    the whole animation."""

    def __init__(self, document, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.document = document
        self.store = frame_store(document)
        self.other = SequenceComputer(self)
        self.mode = mode_combo("The mode shown on the right, on the same shapes and settings "
                               "(in an animation: in every segment; by default each segment's "
                               "partner, casting against HFS, anything else against casting)")
        self.frames = QSpinBox()
        self.frames.setRange(0, MAX_COMPARE_FRAMES)
        self.frames.setSpecialValueText("same Q")
        self.frames.setKeyboardTracking(False)
        self.frames.setToolTip("Q of the right-hand sequence, of each segment in an animation "
                               "(same Q: frame for frame; otherwise the frame at the same "
                               "progress q/Q)")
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
        # the whole animation, its keys marked: scrub here too, a marker goes to its key
        self.scrubber = Scrubber()
        self.scrubber.keys_movable = False
        self.scrubber.setToolTip("Scrub the whole animation; a diamond is a key (click it to "
                                 "go there)")
        self.position = QLabel()
        # as wide as its longest text, so the scrubber keeps its length as the text changes
        self.position.setMinimumWidth(self.position.fontMetrics().horizontalAdvance(
            "frame 00000/00000 · Key 00 → Key 00 · key 00"))
        self.position.setToolTip("The frame shown, the segment it is in and, at a key, which")
        head = QHBoxLayout()
        head.addWidget(QLabel("compare with"))
        head.addWidget(self.mode)
        head.addWidget(QLabel("Q"))
        head.addWidget(self.frames)
        head.addWidget(self.note, 1)
        foot = QHBoxLayout()
        foot.addWidget(self.scrubber, 1)
        foot.addWidget(self.position)
        lay = QVBoxLayout(self)
        lay.setContentsMargins(0, 0, 0, 0)
        lay.addLayout(head)
        lay.addWidget(self.view, 1)
        lay.addLayout(foot)
        self.mode.activated.connect(
            lambda _i: document.set_view(compare_mode=self.mode.currentData()))
        self.frames.valueChanged.connect(lambda v: document.set_view(compare_frames=int(v)))
        self.scrubber.valueChanged.connect(document.set_frame)
        self.scrubber.key_clicked.connect(
            lambda i: document.set_frame(document.key_frames()[i]))
        self.store.frames_ready.connect(self._on_own_frames)
        self.store.quality_ready.connect(self._on_own_quality)
        self.other.frames_ready.connect(self._on_other_frames)
        self.other.quality_ready.connect(self._redraw)
        self.other.failed.connect(self._on_failed)
        self.store.failed.connect(self._redraw)  # no frames of the document's own: none shown
        document.frame_changed.connect(self._on_frame_changed)
        document.view_changed.connect(self._on_view_changed)
        document.keys_changed.connect(self._show_keys)
        document.settings_changed.connect(self._show_keys)
        document.document_reset.connect(self._show_keys)
        self._pending = QTimer(self)
        self._pending.setSingleShot(True)
        self._pending.setInterval(DRAG_DEBOUNCE_MS)
        self._pending.timeout.connect(self._recompute)
        document.sequence_changed.connect(self._on_sequence_changed)
        document.preview_ended.connect(self._on_preview_ended)
        # what the right side was computed from: the matching (by identity), the settings
        self._key: tuple[object, tuple[object, ...]] | None = None
        self._segment = -1  # the segment whose mode the combo shows
        self._show_keys()
        self._on_view_changed()

    # -- settings of the right-hand side -----------------------------------------
    def _segment_at_playhead(self) -> int:
        return self.document.segment_at(self.document.frame)

    def other_mode(self, i: int | None = None) -> str:
        """The mode on the right for segment i (default: the one under the playhead)."""
        doc = self.document
        s = doc.segment(self._segment_at_playhead() if i is None else i).settings
        return doc.view.compare_mode or default_compare_mode(s.mode)

    def other_frames(self, i: int | None = None) -> int:
        """Q' of segment i on the right (default: the one under the playhead)."""
        doc = self.document
        q = doc.view.compare_frames
        if q > 0:
            return q
        return doc.segment(self._segment_at_playhead() if i is None else i).settings.frames

    def other_settings(self, i: int | None = None):
        """Segment i's settings with the other mode (and Q'): what the right side shows."""
        doc = self.document
        s = doc.segment(self._segment_at_playhead() if i is None else i).settings
        q = self.other_frames(i)
        changes = {"mode": self.other_mode(i), "frames": q}
        if q != s.frames:
            changes["phases"] = None
        return s.replace(**changes)

    def other_key_frames(self) -> tuple[int, ...]:
        """Where each key is on the right (and, in a loop, where key 1 returns)."""
        f = [0]
        for i in range(self.document.segment_count()):
            f.append(f[-1] + self.other_frames(i))
        return tuple(f)

    def _on_view_changed(self, _name: str = "") -> None:
        self._show_mode()
        self.frames.blockSignals(True)
        self.frames.setValue(self.document.view.compare_frames)
        self.frames.blockSignals(False)
        self._recompute()

    def _show_mode(self) -> None:
        self._segment = self._segment_at_playhead()
        self.mode.blockSignals(True)
        self.mode.setCurrentIndex(max(self.mode.findData(self.other_mode()), 0))
        self.mode.blockSignals(False)

    def _show_keys(self, *_args) -> None:
        doc = self.document
        s = self.scrubber
        s.blockSignals(True)
        s.set_last(doc.total_frames())
        s.setValue(doc.frame)
        s.blockSignals(False)
        frames = doc.key_frames()
        s.set_keys(frames[: doc.key_count()], frames[-1] if doc.loop else None)
        self._show_position()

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
        doc = self.document
        try:
            self._request_animation(doc.key_chain())
        except (SettingsError, ValueError) as exc:
            self._key = None
            self.other.clear()
            self._on_failed(str(exc))

    def _request_animation(self, chain) -> None:
        """A copy of the document's chain (the same matching, so the same key polygons),
        every segment under its other settings; segments whose settings do not change
        keep the frames the document computed. A pair of outlines is a two-key chain."""
        doc = self.document
        count = doc.segment_count()
        settings = []
        for i in range(count):
            try:
                settings.append(self.other_settings(i))
            except SettingsError as exc:
                raise SettingsError(f"{doc.segment_name(i)}: {exc}") from None
        key = (chain.chain, tuple(settings))
        if self._key is not None and self._key[0] is key[0] and self._key[1] == key[1]:
            return
        frames = self.other_key_frames()
        n = int(chain.offsets[-1])
        problem = frame_budget_problem(frames[-1], n)
        if problem:
            raise ValueError(problem)
        self._key = key
        copy = fork(chain)
        copy.key_frames = np.array(frames, dtype=np.int64)
        for i, s in enumerate(settings):
            if s != doc.segment(i).settings:
                copy.set_segment_settings(i, segment_options(s))
        self.note.setText("")
        self.other.layout = doc.sequence_layout()
        self.other.request_work(n * (frames[-1] + 1), copy.frames)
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

    def _on_own_quality(self) -> None:
        q = self.store.quality()
        self.scrubber.set_flags([] if q is None else
                                [int(i) for i in (q.crossings > 0).nonzero()[0]])
        self._redraw()

    def _on_other_frames(self) -> None:
        self._fit()
        self._redraw()

    def _on_frame_changed(self, q: int) -> None:
        self.scrubber.blockSignals(True)
        self.scrubber.setValue(q)
        self.scrubber.blockSignals(False)
        if self._segment_at_playhead() != self._segment:
            self._show_mode()  # the combo names the mode of the segment under the playhead
        self._show_position()
        self._redraw()

    def local_frame(self) -> int:
        """The playhead's step inside the segment under it (the frame for two keys)."""
        doc = self.document
        i = self._segment_at_playhead()
        start = doc.key_frames()[i]
        return int(min(max(doc.frame - start, 0), doc.segment(i).settings.frames))

    def frame_pair(self) -> tuple[int, int]:
        """(q, q'): the frames shown left and right, both of the whole animation (q' at the
        same progress through the segment under the playhead when Q' differs)."""
        doc = self.document
        i = self._segment_at_playhead()
        q2 = self.other_key_frames()[i] + mapped_frame(
            self.local_frame(), doc.segment(i).settings.frames, self.other_frames(i))
        return doc.frame, q2

    def key_at_frame(self) -> int | None:
        """The key shown now (the playhead on a key frame), or None."""
        doc = self.document
        frames = doc.key_frames()
        q = doc.frame
        if q not in frames:
            return None
        return frames.index(q) % doc.key_count()

    def _show_position(self) -> None:
        doc = self.document
        text = f"frame {doc.frame}/{doc.total_frames()}"
        if doc.key_count() > 2 or doc.loop:
            text += f" · {doc.segment_name(self._segment_at_playhead())}"
        k = self.key_at_frame()
        if k is not None:
            text += f" · key {k + 1}"
        self.position.setText(text)

    def _redraw(self, *_args) -> None:
        if not self.isVisible():
            return
        doc = self.document
        i = self._segment_at_playhead()
        s = doc.segment(i).settings
        q, q2 = self.frame_pair()
        own, other = self.store.frames(), self.other.frames()
        qa, qb = self.store.quality(), self.other.quality()
        z = own[q] if own is not None and q < own.shape[0] else None
        z2 = other[q2] if other is not None and q2 < other.shape[0] else None
        c1 = qa is not None and q < qa.crossings.size and qa.crossings[q] > 0
        c2 = qb is not None and q2 < qb.crossings.size and qb.crossings[q2] > 0
        qq = self.other_frames(i)
        ql = self.local_frame()
        l2 = q2 - self.other_key_frames()[i]
        k = self.key_at_frame()
        at_key = "" if k is None or not (doc.key_count() > 2 or doc.loop) else f" · key {k + 1}"
        offsets = tuple(int(o) for o in doc.sequence_layout()[0])
        self.left.show_frame(z, ql / max(s.frames, 1),
                             f"{mode_spec(s.mode).label} · {ql}/{s.frames}{at_key}", bool(c1),
                             offsets)
        busy = " (computing…)" if other is None and not self.other.error() else ""
        self.right.show_frame(z2, l2 / max(qq, 1),
                              f"{mode_spec(self.other_mode(i)).label} · {l2}/{qq}{at_key}{busy}",
                              bool(c2), offsets)
