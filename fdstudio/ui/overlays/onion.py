"""The current frame over the curve editor, with an onion skin of its neighbours.

Draws ``document.sequence()[document.frame]`` (through the shared frame store, so a large
sequence computed off-thread never blocks a repaint) in the frame's colour — the start
hue at q = 0 turning into the end hue at q = Q — and the ``n`` frames before and after
it, fading with their distance. ``n`` is ``document.view.onion`` (the timeline's
onion control sets it). A frame change only updates the data of a few curve items.

Cost during edits: a drag previews a new shape on every mouse move, and each new sequence
the frame store hands over would redraw the skin; new frames are therefore drawn at
once when none came in the last :data:`THROTTLE_MS`, else once when that time is up
(the latest frames, at most ~8 times a second while the drag lasts). A frame change
(scrubbing, playing) redraws at once. The current frame of a large shape is clipped to
the view and thinned on screen like the editor's own outline
(:func:`fdstudio.ui.items.screen.visible_polyline`), and what is left without the
vertices that lie within a quarter pixel of their neighbours' chord
(:func:`~fdstudio.ui.items.screen.drop_flat`, the line moved by at most half a pixel):
its 2.5-px pen costs ~25 ms a repaint over 65 536 segments, a few milliseconds over the
few thousand that show.

Frames of several contours (compound keys, docs/math.md §14) are drawn contour by contour,
none joined to the next, ghosts thinned contour by contour; the current frame is clipped
and thinned on screen as one outline is, each contour's first and last vertex kept (so no
chord joins two contours): 500 contours of 100 vertices took ~50 ms a repaint with every
vertex under the 2.5-px pen.

A scrub revisits frames, which never change: what is drawn of each frame (the current
frame on screen, a ghost's painter path) is remembered per frame index
(:class:`~fdstudio.ui.items.memo.FrameMemo`) until the frames, their layout or the view
change, and the vertices a frame is drawn with are taken by indices computed once per
layout.
"""

from __future__ import annotations

import time

import numpy as np
import pyqtgraph as pg
from PySide6.QtCore import QObject, QTimer

from fdstudio.model.frames import frame_store
from fdstudio.ui.items.contours import closed_contours, contour_layout, thinned
from fdstudio.ui.items.memo import FrameMemo, MemoPathCurve
from fdstudio.ui.items.screen import drop_flat, to_pixels, visible_polyline
from fdstudio.ui.theme import LARGE_N, frame_color

__all__ = ["OnionSkinOverlay", "THROTTLE_MS"]

_Z = 15
#: Most vertices an onion-skin ghost is drawn with: faint context needs no more at any
#: editor size, and it keeps scrubbing a 4096-vertex sequence cheap. The current frame
#: is drawn with every vertex that shows (see the module docstring).
GHOST_POINTS = 1024
#: New frames arriving faster than this (ms apart: a drag) are drawn at most this often.
THROTTLE_MS = 120
#: The current frame's pen (px) and its thinning cell: a wide pen needs no more than a
#: vertex or two per pixel.
CURRENT_WIDTH = 2.5
_CURRENT_CELL_PX = 1.0
#: Then the vertices within this many pixels of their neighbours' chord are dropped, in
#: two passes (:func:`~fdstudio.ui.items.screen.drop_flat`): the line moves by at most
#: 0.5 px under a 2.5-px pen, and strokes a third of the segments (a 500-contour frame:
#: ~46,000 → ~15,000, ~12 → ~4 ms a repaint).
_FLAT_TOL_PX = 0.25
_FLAT_PASSES = 2
#: Frames whose drawn data (the current frame's on-screen polyline, a ghost's painter
#: path) is remembered per frame index while the frames and the view stay: a scrub
#: revisits frames (a 500-contour current frame: ~2.5 ms of clipping and thinning).
MEMO_FRAMES = 96
#: Once the playhead has rested this long (ms), the memos are filled for the frames
#: nearest it, a slice of at most PREFILL_SLICE_MS at a time so that no input waits
#: behind it (a 500-contour project: 73 frames, ~3 ms each, filled in ~0.3 s of rest);
#: a scrub that starts later finds them made.
PREFILL_REST_MS = 250
PREFILL_SLICE_MS = 4.0


def _closed_index(n: int, most: int | None = None) -> np.ndarray:
    """The vertices :func:`_closed` takes of a frame of ``n`` (its gather indices)."""
    idx = np.arange(n, dtype=np.int64)
    if most is not None and n > most:
        idx = idx[:: -(-n // most)]
    return np.append(idx, idx[:1])


def _closed(z: np.ndarray, most: int | None = None) -> np.ndarray:
    if most is not None and z.size > most:
        z = z[:: -(-z.size // most)]
    out = np.empty(z.size + 1, dtype=complex)
    out[:-1] = z
    out[-1] = z[0]
    return out


class OnionSkinOverlay(QObject):
    """The current frame and its onion skin, drawn into ``plot_item``.

    Parameters
    ----------
    document : the shared Document.
    plot_item : the curve editor's ``pyqtgraph.PlotItem``.
    """

    def __init__(self, document, plot_item: pg.PlotItem, parent: QObject | None = None) -> None:
        super().__init__(parent)
        self.document = document
        self.plot_item = plot_item
        self.store = frame_store(document)
        self._visible = True
        self.current = self._curve(_Z + 1)
        self.ghosts: list[MemoPathCurve] = []
        self._current_z: np.ndarray | None = None  # the frame the current curve shows
        self._current_key: object = None  # its index in the frames memoised (or None)
        self._layout_for: np.ndarray | None = None  # the frames the layout was read for
        self._offsets: tuple[int, ...] | None = None
        # per layout: the gather indices (and connect arrays) of what is drawn of a frame
        self._gather_for: tuple[int, tuple[int, ...] | None] | None = None
        self._current_gather: tuple[np.ndarray, np.ndarray | str, np.ndarray | None]
        self._ghost_gather: tuple[np.ndarray, np.ndarray | str]
        # per frame index: the current frame on screen, the ghosts' painter paths
        self._current_memo: FrameMemo[tuple[np.ndarray, np.ndarray | str]] = \
            FrameMemo(MEMO_FRAMES)
        self._ghost_memo: FrameMemo = FrameMemo(MEMO_FRAMES)
        self._last_data_redraw = -np.inf
        self._data_timer = QTimer(self)
        self._data_timer.setSingleShot(True)
        self._data_timer.setInterval(THROTTLE_MS)
        self._data_timer.timeout.connect(self._redraw_new_frames)
        self._prefill = QTimer(self)
        self._prefill.setSingleShot(True)
        self._prefill.timeout.connect(self._prefill_step)
        self.store.frames_ready.connect(self._on_frames_ready)
        # a large project's current segment, computed before the others: shown at once
        self.store.first_frames_ready.connect(self.redraw)
        self.store.failed.connect(lambda _m: self.redraw())
        document.frame_changed.connect(self.redraw)
        document.view_changed.connect(self._on_view_changed)
        vb = plot_item.getViewBox()
        vb.sigRangeChanged.connect(self._on_range_changed)
        vb.sigResized.connect(self._on_range_changed)
        self._count = self.onion_count()
        self.redraw()

    def _curve(self, z: float) -> MemoPathCurve:
        item = MemoPathCurve(skipFiniteCheck=True)
        item.setZValue(z)
        self.plot_item.addItem(item, ignoreBounds=True)
        return item

    def onion_count(self) -> int:
        """Frames drawn before and after the current one."""
        return self.document.view.onion

    def set_visible(self, visible: bool) -> None:
        """Show or hide the current frame and its onion skin."""
        self._visible = bool(visible)
        self.redraw()

    def is_visible(self) -> bool:
        return self._visible

    def forget(self) -> None:
        """Forget what was drawn of every frame (the next visits make it again)."""
        self._prefill.stop()
        self._current_memo.clear()
        self._ghost_memo.clear()

    def remembered(self) -> int:
        """How many frames' current-frame polylines are remembered."""
        return len(self._current_memo)

    def detach(self) -> None:
        """Take every item off the plot (the overlay draws nothing more)."""
        self._visible = False
        self._data_timer.stop()
        self._prefill.stop()
        for item in [self.current, *self.ghosts]:
            self.plot_item.removeItem(item)
        self.ghosts = []

    def _on_view_changed(self, _name: str = "") -> None:
        count = self.onion_count()
        if count != self._count:
            self._count = count
            self.redraw()

    def _on_frames_ready(self) -> None:
        if self._data_timer.isActive():
            return  # drawn when the timer is up, with whatever frames are current then
        if (time.monotonic() - self._last_data_redraw) * 1000.0 >= THROTTLE_MS:
            self._redraw_new_frames()
        else:
            self._data_timer.start()

    def _redraw_new_frames(self) -> None:
        self._last_data_redraw = time.monotonic()
        self.redraw()

    def _on_range_changed(self, *_args) -> None:
        z = self._current_z
        if z is not None and z.size > LARGE_N and self.current.isVisible():
            self._set_current(z, self.current.opts["pen"], self._current_key)

    def offsets(self, frames: np.ndarray | None = None) -> tuple[int, ...] | None:
        """Where each contour of the frames starts (None: one contour)."""
        frames = self.store.frames() if frames is None else frames
        if frames is None:
            return None
        if self._layout_for is not frames:
            o = contour_layout(self.document.sequence_layout()[0], frames.shape[1])
            # one contour is drawn as a polyline clipped to the view (a 65,536-vertex
            # outline scrubs); several, contour by contour
            self._offsets = o if len(o) > 2 else None
            self._layout_for = frames
        return self._offsets

    def _gathers(self, frames: np.ndarray) -> None:
        """The gather indices of what is drawn of a frame of ``n`` vertices under the
        current layout: the same for every frame, so computed once (``closed_contours``
        and ``thinned`` of a 500-contour frame, ~1 ms a step, become one ``take``)."""
        n = int(frames.shape[1])
        offsets = self.offsets(frames)
        if self._gather_for == (n, offsets):
            return
        fixed = None
        if offsets is not None:
            ci, connect = closed_contours(np.arange(n, dtype=np.int64), offsets)
            # each contour's first and last vertex stay: no chord joins two contours
            fixed = ~connect
            fixed[np.flatnonzero(fixed)[:-1] + 1] = True
            fixed[0] = True
            gi, go = thinned(np.arange(n, dtype=np.int64), offsets, GHOST_POINTS)
            gi, gconnect = closed_contours(gi, go)
            self._current_gather = (ci, connect, fixed)
            self._ghost_gather = (gi, gconnect)
        else:
            self._current_gather = (_closed_index(n), "all", None)
            self._ghost_gather = (_closed_index(n, GHOST_POINTS), "all")
        self._gather_for = (n, offsets)

    def _view(self) -> tuple[float, ...] | None:
        """The view a large current frame is clipped to: (w, h, transform…), or None."""
        vb = self.plot_item.getViewBox()
        if vb is None:
            return None
        w, h = float(vb.width()), float(vb.height())
        tr = vb.childTransform()
        if w >= 2 and h >= 2 and tr.isInvertible():
            return (w, h, tr.m11(), tr.m12(), tr.m21(), tr.m22(), tr.dx(), tr.dy())
        return None

    def _prefill_step(self) -> None:
        """Fill the memos for the frames nearest the playhead, for one slice of time; go
        on at the next turn of the event loop while some are missing."""
        frames, z = self.store.frames(), self._current_z
        try:
            view = self._view()
        except RuntimeError:  # the plot was deleted (the overlay outlived its window)
            return
        if (not self._visible or frames is None or z is None or z.size <= LARGE_N
                or view is None or frames is not self._layout_for
                or not self._current_memo.depends(self._layout_for, self._gather_for, view)
                or not self._ghost_memo.depends(frames, 0, self._gather_for)):
            return  # nothing memoised for these frames and this view (yet)
        tr = self.plot_item.getViewBox().childTransform()
        w, h = view[0], view[1]
        ghost = next((g for g in self.ghosts if g.isVisible()), None)
        gi, _connect = self._ghost_gather
        q = min(max(self.document.frame, 0), frames.shape[0] - 1)
        nearest = sorted(range(frames.shape[0]), key=lambda j: (abs(j - q), j))
        t_end = time.perf_counter() + PREFILL_SLICE_MS / 1000.0
        for j in nearest[:MEMO_FRAMES]:
            made = False
            if j not in self._current_memo:
                frame = np.asarray(frames[j])

                def make(f: np.ndarray = frame) -> tuple[np.ndarray, np.ndarray | str]:
                    return self._on_screen(f, tr, w, h)

                self._current_memo.get(j, make)
                made = True
            if ghost is not None and j not in self._ghost_memo:
                g = frames[j][gi]
                ghost.remember(self._ghost_memo, j, g.real, g.imag)
                made = True
            if made and time.perf_counter() > t_end:
                self._prefill.start(0)
                return

    def _set_current(self, frame: np.ndarray, pen, key: object = None) -> None:
        """The current frame, clipped and thinned to what the view shows when large.

        ``key`` (the frame's index, None: not memoised): what a large frame leaves on
        screen is remembered for that key while the frames and the view stay."""
        self._current_z, self._current_key = frame, key
        if frame.size > LARGE_N:
            view = self._view()
            if view is not None:
                tr = self.plot_item.getViewBox().childTransform()
                w, h = view[0], view[1]
                self._current_memo.depends_on(self._layout_for, self._gather_for, view)
                if key is None:
                    z, connect = self._on_screen(frame, tr, w, h)
                else:
                    z, connect = self._current_memo.get(
                        key, lambda: self._on_screen(frame, tr, w, h))
                self.current.setData(z.real, z.imag, pen=pen, connect=connect)
                return
        ci, connect, _fixed = self._current_gather
        z = frame[ci]
        self.current.setData(z.real, z.imag, pen=pen, connect=connect)

    def _on_screen(self, frame: np.ndarray, tr, w: float, h: float
                   ) -> tuple[np.ndarray, np.ndarray | str]:
        """The frame closed, clipped to the view (w × h px under ``tr``) and thinned."""
        ci, connect, fixed = self._current_gather
        z = frame[ci]
        px, py = to_pixels(z, tr)
        keep = visible_polyline(px, py, (0.0, 0.0, w, h), _CURRENT_CELL_PX, fixed=fixed)
        keep = drop_flat(px, py, keep, _FLAT_TOL_PX, _FLAT_PASSES, fixed)
        if keep.size < z.size:
            z = z[keep]
            if not isinstance(connect, str):
                connect = connect[keep]
        return z, connect

    def _hide_all(self) -> None:
        for item in [self.current, *self.ghosts]:
            if item.isVisible():
                item.setVisible(False)

    def redraw(self, *_args) -> None:
        frames = self.store.frames()
        first = 0  # the animation's frame frames[0] is
        part = self.store.first_frames() if frames is None and self._visible else None
        if part is not None:  # the current segment, the others to come
            first, frames = part
            if not first <= self.document.frame < first + frames.shape[0]:
                frames = None  # the playhead left it: the whole animation is shown soon
        if not self._visible or frames is None or frames.shape[0] == 0:
            self._hide_all()
            return
        last = first + frames.shape[0] - 1
        q = min(max(self.document.frame, first), last)
        span = max(self.document.total_frames() if part is not None else last, 1)
        n = self._count
        self._gathers(frames)  # the layout of these frames (a ghost's, the current frame's)
        self._ghost_memo.depends_on(frames, first, self._gather_for)
        offsets = [d for d in range(-n, n + 1) if d != 0]
        while len(self.ghosts) < len(offsets):
            self.ghosts.append(self._curve(_Z))
        for item, d in zip(self.ghosts, offsets + [None] * (len(self.ghosts) - len(offsets)),
                           strict=True):
            if d is None or not first <= q + d <= last:
                if item.isVisible():
                    item.setVisible(False)
                continue
            j = q + d
            fade = 1.0 - abs(d) / (n + 1)
            pen = pg.mkPen(frame_color(j / span, int(40 + 150 * fade)), width=1)
            gi, connect = self._ghost_gather
            z = frames[j - first][gi]
            item.set_memo_key(self._ghost_memo, j)
            item.setData(z.real, z.imag, pen=pen, connect=connect)
            item.setVisible(True)
        self._set_current(np.asarray(frames[q - first]),
                          pg.mkPen(frame_color(q / span), width=CURRENT_WIDTH), q)
        self.current.setVisible(True)
        if part is None and frames.shape[1] > LARGE_N:
            self._prefill.start(PREFILL_REST_MS)  # (again): once the playhead rests
