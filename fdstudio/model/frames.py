"""The frames and their quality curves, computed once per change and off the GUI thread.

:class:`SequenceComputer` turns a matched pair and :class:`~fdstudio.core.MorphSettings`
into the Q + 1 frames (``core.interpolate``) and their :class:`~fdstudio.core.quality.
FrameQuality`. Small sequences are computed at once; large ones (N·(Q+1) above
:attr:`SequenceComputer.sync_samples`) in a worker thread (numpy and scipy release the
GIL, so the window keeps painting). Every request bumps a generation counter; a result
from an older generation is dropped, and a queued job whose generation is stale never
starts, so a stream of spin-box changes costs one computation, not one per step.

:func:`frame_store` is the one computer per Document that the timeline, the onion skin
and the contact sheet share (a data cache, not a pane): it recomputes only on
``sequence_changed`` and hands results computed off-thread back to the Document
(``Document.sequence_job()``'s ``offer``) so ``Document.sequence()`` returns them without
computing again. Its frames are the whole animation — every segment's frames one after
the other, key i at ``key_indices()[i]``; for an animation of more than two keys the
worker computes a copy of the Document's :class:`fdstudio.core.KeyChain`, and the
segments it computed become the chain's own, so a later edit of one key recomputes two.
That worker computes the segment under the playhead first and hands it over
(``first_frames_ready``; :meth:`SequenceComputer.frame` reads it) before the others: the
current frame of a large project is shown after one segment's work, not the whole
animation's (the same bytes: the chain caches the segment, ``frames()`` reuses it).

During a drag (between the Document's ``preview_started`` and ``preview_ended``, while a
shape changes at mouse rate), a large sequence (more than :data:`DRAG_LIVE_SAMPLES`
vertices in all) is recomputed only once the changes have stopped for
:data:`DRAG_DEBOUNCE_MS`: each recompute is an
interpolation plus quality curves (tens of milliseconds at N = 4096, a worker competing
for the cores at 65 536), which would otherwise run on every mouse move. Meanwhile the
previous frames stay shown; reading ``frames()``, ``bounds()`` or ``quality()`` brings
them up to date at once, and so does the end of the drag.

This is a data cache beside the Document (QtCore only, no widget): the timeline, the onion
skin, the contact sheet and the export dialog read the same frames from it.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
from PySide6.QtCore import (
    QCoreApplication,
    QDeadlineTimer,
    QObject,
    QRunnable,
    QThreadPool,
    QTimer,
    Signal,
)

from fdstudio import core
from fdstudio.core import MorphSettings
from fdstudio.core import quality as qual

from .document import Document

__all__ = ["SequenceComputer", "FrameStore", "frame_store", "interpolate_settings",
           "DRAG_DEBOUNCE_MS", "DRAG_LIVE_SAMPLES", "sequence_samples"]

#: During a drag, a large sequence is recomputed this long (ms) after the last change.
DRAG_DEBOUNCE_MS = 150
#: Sequences of at most this many vertices (N·(Q+1)) follow a drag live (~1 ms each).
DRAG_LIVE_SAMPLES = 20_000


def sequence_samples(document: Document) -> int:
    """Vertices in all the document's frames, N·(F+1), without matching the keys."""
    return document.sequence_samples()


def frame_bounds(frames: np.ndarray) -> tuple[float, float, float, float]:
    """(x0, y0, x1, y1) of all frames (reductions only: no large temporary)."""
    re, im = frames.real, frames.imag
    return float(re.min()), float(im.min()), float(re.max()), float(im.max())


def interpolate_settings(pair: tuple[np.ndarray, np.ndarray], settings: MorphSettings):
    """``core.interpolate`` of a matched pair under ``settings`` (what Document.sequence does)."""
    a, b = pair
    opts = settings.interpolation_options()
    return core.interpolate(a, b, settings.frames, settings.mode, **opts)


class _Relay(QObject):
    """Lives in the GUI thread; signals emitted from the worker arrive queued."""

    frames_done = Signal(int, object)
    first_done = Signal(int, object)
    quality_done = Signal(int, object)
    failed = Signal(int, str)


def sequence_quality(z: np.ndarray, layout=None, visual: bool = False):
    """The timeline's quality curves of frames ``z`` of ``layout`` (offsets, holes; None
    for one contour): :func:`fdstudio.core.compound_quality.sequence_quality` (with
    ``visual``, the visual steps too: docs/math.md §20)."""
    from fdstudio.core.compound_quality import sequence_quality as measure

    offsets, holes = (None, None) if layout is None else layout
    return measure(z, offsets, holes, visual=visual)


#: The most samples (vertices × frames) whose visual steps the quality curves measure:
#: shapely's symmetric differences cost ~2 µs a vertex a frame for one outline but grow
#: with the number of contours (500 separate contours × 100 vertices × 73 frames took
#: minutes of the worker, benchmarks/bench_scale.py); beyond this the step plot shows
#: the descriptor steps alone, as during a drag.
VISUAL_QUALITY_SAMPLES = 1_000_000


def measures_visual(wanted: bool, z: np.ndarray) -> bool:
    """Whether the quality of frames ``z`` measures the visual steps: ``wanted`` (not
    during a drag) and ``z`` within :data:`VISUAL_QUALITY_SAMPLES`."""
    return wanted and np.asarray(z).size <= VISUAL_QUALITY_SAMPLES


#: What a job computes first, before the whole animation: (first frame, frames).
FirstWork = Callable[[], tuple[int, np.ndarray]]


class _Generation:
    """A computer's generation counter, shared with its jobs. A worker asks this plain
    object whether its job is still wanted — never the QObject, which may be gone when a
    job runs on after the window (or a test) has dropped the computer."""

    __slots__ = ("value",)

    def __init__(self) -> None:
        self.value = 0

    def current(self, gen: int) -> bool:
        return gen == self.value


class _Job(QRunnable):
    def __init__(self, gen: int, work: Callable[[], np.ndarray], frames, relay: _Relay,
                 current: Callable[[int], bool], layout=None,
                 first: FirstWork | None = None, visual: bool = False) -> None:
        super().__init__()
        self.layout = layout
        self.visual = visual
        self.gen = gen
        self.work = work
        self.frames = frames
        self.relay = relay
        self.current = current
        self.first = first

    def _emit(self, name: str, *args) -> None:
        try:
            getattr(self.relay, name).emit(*args)
        except RuntimeError:  # the receiver is gone (window closed): nothing to tell
            pass

    def run(self) -> None:
        if not self.current(self.gen):
            return
        z = self.frames
        if z is None:
            try:
                if self.first is not None:  # the segment under the playhead, shown first
                    self._emit("first_done", self.gen, self.first())
                    if not self.current(self.gen):
                        return
                z = self.work()
            except (ValueError, TypeError) as exc:
                self._emit("failed", self.gen, str(exc))
                return
            self._emit("frames_done", self.gen, (z, frame_bounds(z)))
        if not self.current(self.gen):
            return
        self._emit("quality_done", self.gen,
                   sequence_quality(z, self.layout, measures_visual(self.visual, z)))


class SequenceComputer(QObject):
    """Frames and quality of one (pair, settings), in the background when large.

    Signals: ``frames_ready()`` (``frames()`` is the current sequence),
    ``first_frames_ready()`` (in the worker, the segment under the playhead was computed
    first: :meth:`frame` gives its frames, :meth:`frames` is still None),
    ``quality_ready()``, ``busy_changed(bool)``, ``failed(str)`` (settings the shapes
    cannot take).
    """

    frames_ready = Signal()
    first_frames_ready = Signal()
    quality_ready = Signal()
    busy_changed = Signal(bool)
    failed = Signal(str)

    #: Largest N·(Q+1) computed at once in the GUI thread (~1 ms of work).
    sync_samples = 200_000
    #: Largest N·(Q+1) whose quality curves are computed at once.
    sync_quality_samples = 20_000
    #: Whether the quality measures the visual steps (shapely, ~2 µs a vertex a frame):
    #: the FrameStore leaves them out while a drag is under way.
    measure_visual = True

    def __init__(self, parent: QObject | None = None) -> None:
        super().__init__(parent)
        self._generation = _Generation()
        self._frames: np.ndarray | None = None
        #: (first frame, frames): the segment computed first, until every frame is
        self._first: tuple[int, np.ndarray] | None = None
        self._bounds: tuple[float, float, float, float] | None = None
        self._quality: qual.FrameQuality | None = None
        #: (offsets, holes) of the frames being computed; None: one outline
        self.layout: tuple[np.ndarray, tuple[bool, ...]] | None = None
        self._accept: Callable[[np.ndarray], object] | None = None
        self._error = ""
        self._busy = False
        self._pool = QThreadPool(self)
        self._pool.setMaxThreadCount(1)
        self._relay = _Relay(self)
        self._relay.frames_done.connect(self._on_frames_done)
        self._relay.first_done.connect(self._on_first_done)
        self._relay.quality_done.connect(self._on_quality_done)
        self._relay.failed.connect(self._on_failed)

    # -- reading ------------------------------------------------------------------
    @property
    def generation(self) -> int:
        return self._gen

    def frames(self) -> np.ndarray | None:
        """The current frames (Q+1, N), or None while they are being computed."""
        return self._frames

    def frame(self, q: int) -> np.ndarray | None:
        """Frame ``q`` of the current frames, or of the segment computed first while the
        others are computed (``first_frames_ready``); None while neither holds it."""
        frames = self.frames()
        if frames is not None:
            return frames[q] if 0 <= q < frames.shape[0] else None
        if self._first is not None:
            a, z = self._first
            if 0 <= q - a < z.shape[0]:
                return z[q - a]
        return None

    def first_frames(self) -> tuple[int, np.ndarray] | None:
        """(a, z): frames a … a + len(z) − 1 of the animation, the segment under the
        playhead, computed before the others; None once every frame is ready (or when
        none is)."""
        return None if self._frames is not None else self._first

    def bounds(self) -> tuple[float, float, float, float] | None:
        """(x0, y0, x1, y1): the bounding box of every frame (None with no frames)."""
        return self._bounds

    def quality(self) -> qual.FrameQuality | None:
        """Area, perimeter, self-crossings, progress of the current frames, or None."""
        return self._quality

    def error(self) -> str:
        """Why the last request gave no frames ("" if it did)."""
        return self._error

    def busy(self) -> bool:
        return self._busy

    def wait(self, timeout: float = 30.0) -> bool:
        """Process events until frames and quality are ready (tests, benchmarks, scripts)."""
        deadline = QDeadlineTimer(int(timeout * 1000))
        while (self._busy or self._frames is None or self._quality is None) and not self._error:
            if deadline.hasExpired():
                return False
            self._pool.waitForDone(5)
            QCoreApplication.processEvents()
        return not self._error

    # -- computing ----------------------------------------------------------------
    @property
    def _gen(self) -> int:
        return self._generation.value

    @_gen.setter
    def _gen(self, value: int) -> None:
        self._generation.value = value

    def _is_current(self, gen: int) -> bool:
        return self._generation.current(gen)

    def _set_busy(self, busy: bool) -> None:
        if busy != self._busy:
            self._busy = busy
            self.busy_changed.emit(busy)

    def request(self, pair: tuple[np.ndarray, np.ndarray], settings: MorphSettings,
                compute: Callable[[], np.ndarray] | None = None,
                known: np.ndarray | None = None) -> None:
        """Compute the frames of ``pair`` under ``settings``.

        ``compute`` replaces how the frames are computed when that is done at once (small
        sequences); ``known`` gives frames already computed (only quality is left).
        """
        samples = int(pair[0].size) * (settings.frames + 1)
        self.request_work(samples, lambda: interpolate_settings(pair, settings),
                          compute=compute, known=known)

    def request_work(self, samples: int, work: Callable[[], np.ndarray],
                     compute: Callable[[], np.ndarray] | None = None,
                     known: np.ndarray | None = None,
                     accept: Callable[[np.ndarray], object] | None = None,
                     first: FirstWork | None = None) -> None:
        """Compute frames by ``work()`` — in the worker thread when ``samples`` is large,
        so ``work`` must read only a snapshot; ``compute`` is used instead when done at
        once, ``known`` gives frames already computed, and ``accept(frames)`` hears of
        frames computed in the worker and accepted. ``first()``, run in the worker before
        ``work()`` (the same snapshot), gives (a, z): frames a … of the animation to show
        before the others (``first_frames_ready``)."""
        self._gen += 1
        self._frames = None
        self._first = None
        self._bounds = None
        self._quality = None
        self._error = ""
        self._accept = accept
        z = known
        if z is None:
            if samples > self.sync_samples:
                self._set_busy(True)
                self._pool.start(_Job(self._gen, work, None, self._relay, self._generation.current,
                                      self.layout, first, self.measure_visual))
                return
            try:
                z = compute() if compute is not None else work()
            except (ValueError, TypeError) as exc:
                self._on_failed(self._gen, str(exc))
                return
        self._frames = np.asarray(z)
        self._bounds = frame_bounds(self._frames)
        if self._frames.size <= self.sync_quality_samples:
            self._quality = sequence_quality(self._frames, self.layout,
                                             measures_visual(self.measure_visual, self._frames))
            self._set_busy(False)
            self.frames_ready.emit()
            self.quality_ready.emit()
        else:
            self._set_busy(True)
            self.frames_ready.emit()
            self._pool.start(_Job(self._gen, work, self._frames, self._relay,
                                  self._generation.current, self.layout,
                                  visual=self.measure_visual))

    def clear(self) -> None:
        """Forget the frames (and drop every result still on its way)."""
        self._gen += 1
        self._frames = None
        self._first = None
        self._bounds = None
        self._quality = None
        self._accept = None
        self._set_busy(False)

    def _accepted(self, frames: np.ndarray) -> None:
        """Frames computed in the worker were accepted: tell whoever asked for them (the
        FrameStore hands them to the Document)."""
        if self._accept is not None:
            self._accept(frames)

    def _on_frames_done(self, gen: int, result) -> None:
        if gen != self._gen:
            return
        frames, self._bounds = result
        self._frames = frames
        self._accepted(frames)
        self.frames_ready.emit()

    def _on_first_done(self, gen: int, result) -> None:
        if gen != self._gen or self._frames is not None:
            return
        self._first = result
        self.first_frames_ready.emit()

    def _on_quality_done(self, gen: int, q) -> None:
        if gen != self._gen:
            return
        self._quality = q
        self._set_busy(False)
        self.quality_ready.emit()

    def _on_failed(self, gen: int, message: str) -> None:
        if gen != self._gen:
            return
        self._error = message or "these settings give no frames"
        self._set_busy(False)
        self.failed.emit(self._error)


class FrameStore(SequenceComputer):
    """The Document's frames, shared by every view of them; see :func:`frame_store`."""

    def __init__(self, document: Document) -> None:
        super().__init__(document)
        self.document = document
        self._pending = QTimer(self)
        self._pending.setSingleShot(True)
        self._pending.setInterval(DRAG_DEBOUNCE_MS)
        self._pending.timeout.connect(self.refresh)
        self._keys: tuple[int, ...] = document.key_frames()
        document.sequence_changed.connect(self._on_sequence_changed)
        document.preview_ended.connect(self._on_preview_ended)
        self.refresh()

    def _on_sequence_changed(self) -> None:
        if self.document.previewing and sequence_samples(self.document) > DRAG_LIVE_SAMPLES:
            self._pending.start()  # (re)start: once the drag holds still
            return
        self.refresh()

    def _on_preview_ended(self, _which: str) -> None:
        self._catch_up()  # the drag is over: its last position is shown at once
        if not self.measure_visual:  # the visual steps, unless the drag's command does it
            QTimer.singleShot(0, self._measure_visual_after_drag)

    def _measure_visual_after_drag(self) -> None:
        if not self.measure_visual and not self.document.previewing:
            self.refresh()

    def pending(self) -> bool:
        """Whether a recompute waits for a drag to hold still."""
        return self._pending.isActive()

    def _catch_up(self) -> None:
        if self._pending.isActive():
            self.refresh()

    def frames(self) -> np.ndarray | None:
        self._catch_up()
        return super().frames()

    def bounds(self) -> tuple[float, float, float, float] | None:
        self._catch_up()
        return super().bounds()

    def quality(self) -> qual.FrameQuality | None:
        self._catch_up()
        return super().quality()

    def wait(self, timeout: float = 30.0) -> bool:
        self._catch_up()
        return super().wait(timeout)

    def refresh(self) -> None:
        """Recompute after ``sequence_changed`` (keys, shapes or settings changed): the
        whole animation, every segment's frames one after the other."""
        self._pending.stop()
        doc = self.document
        self._keys = doc.key_frames()  # the document's, also when its frames fail
        try:
            job = doc.sequence_job()
        except ValueError as exc:
            self.clear()
            self._on_failed(self._gen, str(exc))
            return
        self.layout = doc.sequence_layout()
        self.measure_visual = not doc.previewing
        self.request_work(job.samples, job.work, compute=doc.sequence,
                          known=doc.cached_sequence(), accept=job.offer,
                          first=_current_segment_first(job.chain, doc.frame))

    def key_indices(self) -> tuple[int, ...]:
        """The frame of each key in :meth:`frames` (and, in a loop, where key 0 returns)."""
        self._catch_up()
        return self._keys


def _current_segment_first(chain: core.KeyChain | None, q: int) -> FirstWork | None:
    """What the worker computes first of ``chain`` (the snapshot ``Document.sequence_job``
    forks, :attr:`SequenceJob.chain`): the segment holding frame ``q``, its frames up to
    the next key's excluded (that one is the next segment's first frame in ``frames()``),
    all of them for the last segment. The chain caches the segment, so ``frames()``
    computes it only once: the same bytes, sooner. None for one segment (nothing to show
    sooner) or no chain."""
    if chain is None or chain.segments < 2:
        return None
    keys = [int(f) for f in chain.key_frames]
    s = min(max(int(np.searchsorted(keys, q, side="right")) - 1, 0), chain.segments - 1)
    last = s == chain.segments - 1

    def first() -> tuple[int, np.ndarray]:
        z = chain.segment(s)
        return keys[s], (z if last else z[:-1])

    return first


def frame_store(document: Document) -> FrameStore:
    """The one :class:`FrameStore` of ``document`` (made on first use, lives with it)."""
    store = document.findChild(FrameStore)
    if store is None:
        store = FrameStore(document)
    return store
