"""The cache of the Document's key chain.

The animation's values — :class:`Key`, :class:`Segment`, :class:`Keyframes` — live in
:mod:`fdstudio.core.keys` (the project files read and write them too) and are named here
as before.

:class:`ChainCache` holds the :class:`fdstudio.core.KeyChain` of the current keys: one
key edited is :meth:`fdstudio.core.KeyChain.replace_key` on a copy (only its two segments
are recomputed), a segment's settings changed is ``set_segment_settings`` (only that
segment), and every key state's matching is kept so an undo, at any depth, finds the
chain it had — the matching is path dependent (a key replaced keeps its neighbours'
alignment), so matching it again would not always give back the same bits. Only the
frames of old states are dropped (they come back, the same bytes, from the kept matching).
"""

from __future__ import annotations

from collections import OrderedDict

import numpy as np

from fdstudio import core
from fdstudio.core.animation import animation_chain, segment_options
from fdstudio.core.keys import MATCHING_FIELDS, Key, Keyframes, Segment

__all__ = ["Key", "Segment", "Keyframes", "ChainCache", "MATCHING_FIELDS", "fork"]


def fork(chain: core.KeyChain) -> core.KeyChain:
    """:meth:`fdstudio.core.KeyChain.fork` (named here as before)."""
    return chain.fork()


class _Entry:
    def __init__(self, chain: core.KeyChain, keyframes: Keyframes) -> None:
        self.chain = chain
        self.settings = [s.settings for s in keyframes.segments]
        self.keys = keyframes.keys
        self.signature = keyframes.matching_signature()

    def drop_frames(self) -> None:
        """Forget the cached frames; the matching stays (frames come back from it)."""
        self.chain.drop_frames()


class ChainCache:
    """The :class:`fdstudio.core.KeyChain` of a :class:`Keyframes`, updated incrementally.

    The matching is path dependent: one key edited is matched again against its
    neighbour and the other keys keep their alignment, so a state reached by editing can
    differ from the same keys matched afresh. So that undo and redo at any depth give
    back the frames first seen, bit for bit, every key state's matching (its
    :class:`fdstudio.core.MatchedChain`) is kept, without limit, from the first time the
    state is seen until :meth:`clear` (a document loaded). That is small: a state derived
    by one key edit shares every other key's realised polygons with the state it came
    from (one key's polygons, N complex numbers, per edit), and polygons equal bit for
    bit are shared between matchings made afresh too (interned by their bytes).

    The frames are the large part (Q + 1 frames of N vertices per segment): only the
    ``size`` states used last keep theirs (each sharing the segments it did not
    recompute with the one it came from); an older state revisited recomputes them from
    its kept matching and settings, deterministically, so they are the same bytes.
    """

    def __init__(self, size: int = 32) -> None:
        self._entries: dict[tuple, _Entry] = {}  # every state's matching, no limit
        self._framed: OrderedDict[tuple, None] = OrderedDict()  # states keeping frames
        self._polygons: dict[bytes, np.ndarray] = {}  # realised polygons, by their bytes
        self._interned: set[int] = set()  # ids of the arrays in _polygons (kept alive)
        self._current: _Entry | None = None
        self.size = size

    def clear(self) -> None:
        self._entries.clear()
        self._framed.clear()
        self._polygons.clear()
        self._interned.clear()
        self._current = None

    def stats(self) -> dict[str, int]:
        """How much is kept: ``states`` (matchings), ``with_frames`` (states whose frames
        are cached), ``polygons`` (distinct realised polygon arrays in all matchings) and
        their ``polygon_bytes``."""
        arrays: dict[int, np.ndarray] = {}
        for e in self._entries.values():
            m = e.chain.chain
            for k in range(len(m.keys)):
                for a in m.polygons(k):
                    arrays[id(a)] = a
        framed = sum(1 for e in self._entries.values()
                     if any(e.chain.cached(i) for i in range(e.chain.segments)))
        return {"states": len(self._entries), "with_frames": framed,
                "polygons": len(arrays),
                "polygon_bytes": int(sum(a.nbytes for a in arrays.values()))}

    def chain(self, kf: Keyframes, transient: bool = False) -> core.KeyChain:
        """The chain of ``kf``, its settings and key frames brought up to date.

        ``transient``: a state seen during a drag, not kept among the remembered ones
        (a drag's hundred moves are no undo step); it is remembered if it is asked for
        again once the drag is over.
        """
        sig = kf.matching_signature()
        entry = self._entries.get(sig)
        if entry is None:
            cur = self._current
            if cur is not None and cur.signature == sig:
                entry = cur
            else:
                entry = self._derive(kf) or self._fresh(kf)
            if not transient:
                self._entries[sig] = entry
                self._share(entry)
        if sig in self._entries:
            self._framed[sig] = None
            self._framed.move_to_end(sig)
            while len(self._framed) > self.size:
                old, _ = self._framed.popitem(last=False)
                self._entries[old].drop_frames()
        chain = entry.chain
        chain.key_frames = np.array(kf.key_frames(), dtype=np.int64)
        for i, seg in enumerate(kf.segments):
            if entry.settings[i] != seg.settings:
                chain.set_segment_settings(i, segment_options(seg.settings))
                entry.settings[i] = seg.settings
        if self._current is not None and self._current is not entry:
            self._borrow(entry, self._current)
        self._current = entry
        return chain

    @staticmethod
    def _borrow(entry: _Entry, donor: _Entry) -> None:
        """Frames ``entry`` lacks that ``donor`` has for the very same segment: the same
        polygon arrays at both ends, settings and Q (an undo to a state whose frames were
        dropped recomputes only the segments the undo changed). The same inputs give the
        same bytes, so this is what recomputing them would give."""
        a, b = entry.chain, donor.chain
        if (a.segments != b.segments or a.chain.members != b.chain.members
                or a.chain.holes != b.chain.holes):
            return
        count = len(a.chain.keys)
        qa, qb = np.diff(a.key_frames), np.diff(b.key_frames)
        for i in range(a.segments):
            if a.cached(i) or not b.cached(i):
                continue
            j = (i + 1) % count
            if (qa[i] == qb[i] and entry.settings[i] == donor.settings[i]
                    and all(x is y for x, y in zip(a.chain.polygons(i), b.chain.polygons(i),
                                                   strict=True))
                    and all(x is y for x, y in zip(a.chain.polygons(j), b.chain.polygons(j),
                                                   strict=True))):
                a.borrow(b, i)

    def _share(self, entry: _Entry) -> None:
        """Intern the entry's realised polygons: one array for equal bytes."""
        entry.chain.chain.intern(self._polygons, self._interned)

    def _fresh(self, kf: Keyframes) -> _Entry:
        a = kf.animation()
        chain = animation_chain(a.keys, a.key_frames, a.segments, a.loop, a.pairs, a.pins,
                                as_drawn=a.as_drawn, drawn=a.drawn)
        return _Entry(chain, kf)

    def _derive(self, kf: Keyframes) -> _Entry | None:
        """One key edited since the current chain: replace it in a copy."""
        cur = self._current
        if cur is None or len(cur.keys) != len(kf.keys) or kf.as_drawn:
            return None  # the paper's rules: every key matched afresh from key 0 as drawn
        if cur.signature[1:] != kf.matching_signature()[1:]:
            return None  # the loop, pairs, pins or matching settings changed too
        changed = [i for i, (a, b) in enumerate(zip(cur.keys, kf.keys, strict=True))
                   if not a.same(b)]
        if len(changed) != 1:
            return None
        i = changed[0]
        if cur.keys[i].holes != kf.keys[i].holes:
            return None  # another contour layout: the chain is matched again
        new = fork(cur.chain)
        new.replace_key(i, kf.keys[i].shape())
        entry = _Entry(new, kf)
        entry.settings = list(cur.settings)
        return entry
