"""The read side of the Document: the current pair, the animation, the cached spectra and frames.

:class:`DocumentReading` is the half of :class:`fdstudio.model.document.Document` that
changes nothing: the accessors the panes read (:meth:`~DocumentReading.shape`,
:attr:`~DocumentReading.settings`, :meth:`~DocumentReading.key`, …) and the caches they
fill (descriptors, the matched pair, the frames, the frames computed in another thread).
It holds no state of its own and emits nothing: the fields it reads are the Document's,
set in ``Document.__init__`` and changed only by the Document's ``apply_*``/``set_*``
methods and ``load_state``, which also emit the signals.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any, NamedTuple

import numpy as np

from fdstudio import core
from fdstudio.core import MorphSettings
from fdstudio.core.auto import AUTO_COST
from fdstudio.core.pacing import VISUAL_COST

from .keyframes import ChainCache, Key, Keyframes, Segment
from .view_state import ViewState

__all__ = ["DocumentReading", "SequenceJob"]


def _frozen(z: np.ndarray) -> np.ndarray:
    a = np.array(z, dtype=complex, copy=True)
    a.setflags(write=False)
    return a


class SequenceJob(NamedTuple):
    """How to compute the document's frames elsewhere (the frame store's worker).

    ``work()`` is safe to run in another thread (it reads a snapshot); ``offer(frames)``,
    called back in the GUI thread, caches the result if the document has not changed.
    ``chain`` is that snapshot (``work`` is its ``frames``): the worker may compute one
    segment of it first.
    """

    samples: int
    work: Callable[[], np.ndarray]
    offer: Callable[[np.ndarray], bool]
    chain: core.KeyChain | None = None


class DocumentReading:
    """The read-only accessors and caches of :class:`~fdstudio.model.document.Document`
    (its base; see the module docstring)."""

    # the Document's fields, set in Document.__init__
    _kf: Keyframes
    _cache: dict[Any, Any]
    _chains: ChainCache
    _generation: int
    _active: str
    _pair: int
    _frame: int
    _selected_k: int
    _view: ViewState
    _filter_preview: tuple[str, int] | None
    _path: str
    _previews: set[str]
    _reference: list[np.ndarray]

    # -- the current pair ---------------------------------------------------------------
    def _index(self, which: str) -> int:
        """The key index of ``which`` in the current pair."""
        if which == "start":
            return self._pair
        if which == "end":
            return (self._pair + 1) % self._kf.count
        raise ValueError(f"unknown shape {which!r}")

    def key_index(self, which: str | None = None) -> int:
        """The key ``which`` ("start" or "end"; default the active one) is now. Commands
        keep it, so an undo changes the key that was edited even if another pair became
        current meanwhile."""
        return self._index(which or self._active)

    # -- reading ----------------------------------------------------------------
    def shape(self, which: str | None = None) -> np.ndarray:
        """The vertices of ``which`` (default: the active shape), read-only: a key of the
        current pair (a compound key: every contour, one after the other)."""
        return self._kf.keys[self._index(which or self._active)].points

    def n(self, which: str | None = None) -> int:
        return int(self.shape(which).size)

    @property
    def active(self) -> str:
        return self._active

    @property
    def settings(self) -> MorphSettings:
        """The current segment's settings (the only segment of a two-key document)."""
        return self._kf.segments[self._pair].settings

    @property
    def frame(self) -> int:
        return self._frame

    @property
    def selected_k(self) -> int:
        return self._selected_k

    @property
    def path(self) -> str:
        return self._path

    @property
    def previewing(self) -> bool:
        """Whether a drag is under way (between ``begin_preview`` and ``end_preview``)."""
        return bool(self._previews)

    @property
    def view(self) -> ViewState:
        """The view choices saved with the project (grid, ghost, onion, compare …)."""
        return self._view

    @property
    def filter_preview(self) -> tuple[str, int] | None:
        """The filter previewed now, ``("nu", ν)`` or ``("keep", n)``, or None. Transient:
        never saved, cleared when the document is replaced."""
        return self._filter_preview

    # -- the animation ------------------------------------------------------------------
    @property
    def keyframes(self) -> Keyframes:
        """Every key and segment, as one frozen value (commands keep it to undo)."""
        return self._kf

    def key_count(self) -> int:
        return self._kf.count

    def key(self, i: int) -> Key:
        """Key i (vertices, contour layout, hole flags)."""
        return self._kf.keys[i]

    def key_shape(self, i: int) -> core.Shape:
        """Key i as a :class:`fdstudio.core.Shape`."""
        return self._kf.keys[i].shape()

    def key_frames(self) -> tuple[int, ...]:
        """The frame of each key and, with a loop, where key 0 returns."""
        return self._kf.key_frames()

    def total_frames(self) -> int:
        """The last frame of the whole animation (Q for two keys)."""
        return self._kf.total_frames()

    def segment_count(self) -> int:
        return self._kf.segment_count

    def segment(self, i: int) -> Segment:
        return self._kf.segments[i]

    @property
    def loop(self) -> bool:
        """Whether the last key runs back into the first."""
        return self._kf.loop

    @property
    def current_segment(self) -> int:
        """The segment whose keys are the ``"start"`` and ``"end"`` shapes."""
        return self._pair

    @property
    def current_key(self) -> int:
        """The key being edited: the active end of the current pair."""
        return self._index(self._active)

    def segment_at(self, q: int) -> int:
        """The segment frame q belongs to (at a key, the one starting there)."""
        frames = self._kf.key_frames()  # segment_count + 1 entries, loop or not
        for i in range(self._kf.segment_count):
            if q < frames[i + 1]:
                return i
        return self._kf.segment_count - 1

    def key_at(self, q: int) -> int:
        """The key at or before frame q."""
        frames = self._kf.key_frames()[: self._kf.count]
        return max(i for i, f in enumerate(frames) if f <= max(q, 0))

    def segment_name(self, i: int) -> str:
        """"Key 2 → Key 3" (keys counted from 1, as shown to the user)."""
        return f"Key {i + 1} → Key {(i + 1) % self._kf.count + 1}"

    def key_chain(self) -> core.KeyChain:
        """The :class:`fdstudio.core.KeyChain` every frame comes from (a pair of outlines
        under the paper's rules, :func:`fdstudio.core.animation.animation_chain`)."""
        return self._chains.chain(self._kf, transient=self.previewing)

    def descriptors(self, which: str | None = None) -> np.ndarray:
        """c = fft(z)/N of ``which`` (cached, read-only)."""
        i = self._index(which or self._active)
        key = ("c", self._kf.keys[i].digest)
        if key not in self._cache:
            self._cache[key] = _frozen(core.descriptors(self._kf.keys[i].points))
        return self._cache[key]

    def reference_descriptors(self, which: str | None = None) -> np.ndarray:
        """The spectrum of ``which`` as it was loaded (what "restore" goes back to)."""
        return self._reference[self._index(which or self._active)]

    def matched_pair(self) -> tuple[np.ndarray, np.ndarray]:
        """Both shapes of the current pair at one N, one direction and matched start
        vertices (§10-11); for an animation of more keys, as matched along the chain."""
        if "pair" not in self._cache:
            pair = self.key_chain().chain.pair(self._pair)
            self._cache["pair"] = (_frozen(pair.start), _frozen(pair.end))
        return self._cache["pair"]

    def sequence(self) -> np.ndarray:
        """Every frame of the animation (the Q + 1 frames of two keys), cached until a
        change; frame ``key_frames()[i]`` is key i as matched."""
        if "seq" not in self._cache:
            self._cache["seq"] = _frozen(self.key_chain().frames())
        return self._cache["seq"]

    def sequence_layout(self) -> tuple[np.ndarray, tuple[bool, ...]]:
        """(offsets, holes) of the frames: contour j of every frame is
        ``frames[:, offsets[j]:offsets[j + 1]]``."""
        chain = self.key_chain()
        return chain.offsets.copy(), chain.holes

    def cached_sequence(self) -> np.ndarray | None:
        """The frames if :meth:`sequence` would return them without computing, else None."""
        return self._cache.get("seq")

    def sequence_job(self) -> SequenceJob:
        """The frames to compute in another thread (see :class:`SequenceJob`)."""
        chain = self.key_chain()
        samples = self.sequence_samples()
        copy, generation = chain.fork(), self._generation
        return SequenceJob(samples, copy.frames,
                           lambda z: self._offer_chain(generation, chain, copy, z), copy)

    def sequence_samples(self) -> int:
        """Vertices in all the frames, about N·(F + 1), without matching — what the work
        costs: a segment on the visual clock counts its frames
        :data:`~fdstudio.core.pacing.VISUAL_COST` times (its fine path and the overlays
        that measure it, docs/math.md §20), and one that ``auto`` chooses
        :data:`~fdstudio.core.auto.AUTO_COST` times (its candidates and their fine paths,
        docs/math.md §21): computed in the worker, never on the GUI thread."""
        s = self._kf.segments[0].settings
        n = s.common_n or max(k.points.size for k in self._kf.keys)
        paced = sum(g.settings.frames for g in self._kf.segments
                    if g.settings.pacing == "visual")
        chosen = sum(g.settings.frames for g in self._kf.segments if g.settings.mode == "auto")
        return int(n) * (self.total_frames() + 1 + (VISUAL_COST - 1) * paced
                         + (AUTO_COST - 1) * chosen)

    def _offer_chain(self, generation: int, chain: core.KeyChain, copy: core.KeyChain,
                     frames: np.ndarray) -> bool:
        if generation != self._generation or "seq" in self._cache:
            return False
        if self.key_chain() is not chain:
            return False
        # the segments the worker computed are the chain's own from now on
        for i in range(copy.segments):
            if not chain.cached(i) and copy.cached(i):
                chain.borrow(copy, i)
                chain.computed += 1
        z = np.asarray(frames, dtype=complex)
        z.setflags(write=False)
        self._cache["seq"] = z
        return True

    def distance_between_shapes(self) -> float:
        """D = d(c0, cQ) of the matched pair (k ≠ 0)."""
        a, b = self.matched_pair()
        return float(core.distance(core.descriptors(a), core.descriptors(b)))
