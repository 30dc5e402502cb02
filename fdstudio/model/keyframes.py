"""The Document's animation as plain values: keys, segments, and the cache of their chain.

A :class:`Keyframes` is frozen: every change builds a new one, so a command keeps the
value before and after and undo puts back exactly what was there. Key frame numbers are
not stored: key ``i + 1`` sits ``segments[i].settings.frames`` after key ``i``
(docs/math.md §15's ``Q_i = f_{i+1} − f_i``), so a key moved in time is two segments' Q changed.

:class:`ChainCache` holds the :class:`fdstudio.core.KeyChain` of the current keys: one
key edited is :meth:`fdstudio.core.KeyChain.replace_key` on a copy (only its two segments
are recomputed), a segment's settings changed is ``set_segment_settings`` (only that
segment), and every key state's matching is kept so an undo, at any depth, finds the
chain it had — the matching is path dependent (a key replaced keeps its neighbours'
alignment), so matching it again would not always give back the same bits. Only the
frames of old states are dropped (they come back, the same bytes, from the kept matching).
"""

from __future__ import annotations

import copy
import hashlib
from collections import OrderedDict
from collections.abc import Sequence
from dataclasses import dataclass, field, replace
from typing import Any

import numpy as np

from fdstudio import core
from fdstudio.core import MorphSettings
from fdstudio.core.animation import animation_chain, is_two_shapes, segment_options

__all__ = ["Key", "Segment", "Keyframes", "ChainCache", "MATCHING_FIELDS"]

#: Settings that decide the matching, done once along the chain: the same in every
#: segment (a change to one is made to all).
MATCHING_FIELDS = ("common_n", "resample_method", "align")


def _frozen(z: Any) -> np.ndarray:
    a = np.array(z, dtype=complex, copy=True)
    a.setflags(write=False)
    return a


@dataclass(frozen=True, eq=False)
class Key:
    """One key: its vertices (every contour, one after the other), layout and hole flags.

    A single contour is kept as drawn; a compound key is kept in the normal form of
    :class:`fdstudio.core.Shape`.
    """

    points: np.ndarray
    offsets: tuple[int, ...]
    holes: tuple[bool, ...]
    digest: bytes = field(init=False, repr=False)
    _shape: list = field(init=False, repr=False, default_factory=list)

    def __post_init__(self) -> None:
        object.__setattr__(self, "points", _frozen(self.points))
        h = hashlib.blake2b(self.points.tobytes(), digest_size=16)
        h.update(repr((self.offsets, self.holes)).encode())
        object.__setattr__(self, "digest", h.digest())

    @classmethod
    def single(cls, z: np.ndarray) -> Key:
        """A key of one outer contour, as drawn (cleaned by the caller)."""
        z = np.asarray(z, dtype=complex)
        return cls(z, (0, int(z.size)), (False,))

    @classmethod
    def from_shape(cls, shape: core.Shape) -> Key:
        """A key of a compound shape (its normal form); one outer contour stays as drawn."""
        return cls(shape.points, tuple(int(o) for o in shape.offsets), tuple(shape.holes))

    @classmethod
    def from_contours(cls, contours: Sequence, holes: Sequence[bool]) -> Key:
        """A key from a state's ``contours`` and ``holes`` (as io.project reads them)."""
        zs = [np.asarray(z, dtype=complex) for z in contours]
        if len(zs) == 1 and not holes[0]:
            return cls.single(zs[0])
        return cls.from_shape(core.Shape(zs, holes))

    @property
    def compound(self) -> bool:
        return len(self.holes) > 1 or self.holes[0]

    def contours(self) -> list[np.ndarray]:
        o = self.offsets
        return [self.points[o[j]:o[j + 1]] for j in range(len(o) - 1)]

    def shape(self) -> core.Shape:
        """The :class:`fdstudio.core.Shape` of this key (made once)."""
        if not self._shape:
            if not self.compound:
                self._shape.append(core.Shape.single(self.points))
            else:
                self._shape.append(core.Shape.from_layout(self.points, self.offsets,
                                                          self.holes))
        return self._shape[0]

    def with_points(self, z: np.ndarray) -> Key:
        """This key's layout with new vertices (as many), or one contour of ``z``."""
        z = np.asarray(z, dtype=complex)
        if self.compound and z.size == self.points.size:
            return Key(z, self.offsets, self.holes)
        return Key.single(z)

    def same(self, other: Key) -> bool:
        return self.digest == other.digest

    def state(self, frame: int) -> dict[str, Any]:
        return {"contours": [np.array(c) for c in self.contours()], "holes": self.holes,
                "frame": int(frame)}


@dataclass(frozen=True)
class Segment:
    """One segment's record: its settings (Q included), contour pairs and pins."""

    settings: MorphSettings
    pairs: tuple[tuple[int | None, int | None], ...] = ()
    pins: tuple[tuple[tuple[float, float], tuple[float, float]], ...] = ()

    def state(self) -> dict[str, Any]:
        return {"settings": self.settings, "pairs": list(self.pairs), "pins": list(self.pins)}


@dataclass(frozen=True, eq=False)
class Keyframes:
    """Keys, one :class:`Segment` per segment (one more with ``loop``), and the loop flag."""

    keys: tuple[Key, ...]
    segments: tuple[Segment, ...]
    loop: bool = False

    def __post_init__(self) -> None:
        if len(self.keys) < 2:
            raise ValueError("an animation needs at least two keys")
        want = len(self.keys) - 1 + int(self.loop)
        if len(self.segments) != want:
            raise ValueError(f"{len(self.keys)} keys{' in a loop' if self.loop else ''} "
                             f"need {want} segments, not {len(self.segments)}")

    def __eq__(self, other: object) -> bool:
        if not isinstance(other, Keyframes):
            return NotImplemented
        return (self.loop == other.loop and self.segments == other.segments
                and len(self.keys) == len(other.keys)
                and all(a.same(b) for a, b in zip(self.keys, other.keys, strict=True)))

    __hash__ = None  # type: ignore[assignment]

    @property
    def count(self) -> int:
        return len(self.keys)

    @property
    def segment_count(self) -> int:
        return len(self.segments)

    def key_frames(self) -> tuple[int, ...]:
        """The frame of each key and, with ``loop``, where key 0 returns."""
        f = [0]
        for s in self.segments:
            f.append(f[-1] + s.settings.frames)
        return tuple(f if self.loop else f[: len(self.keys)])

    def total_frames(self) -> int:
        """The last frame (the animation has ``total_frames() + 1`` frames)."""
        return sum(s.settings.frames for s in self.segments)

    def two_shapes(self) -> bool:
        """Whether this is a version-1 document (see
        :func:`fdstudio.core.animation.is_two_shapes`)."""
        return is_two_shapes([len(k.holes) for k in self.keys], [k.holes for k in self.keys],
                             self.loop, [s.pairs for s in self.segments],
                             [s.pins for s in self.segments])

    def matching_signature(self) -> tuple:
        """What decides the chain's matching (the keys, loop, pairs, pins, N, alignment)."""
        s0 = self.segments[0].settings
        return (tuple(k.digest for k in self.keys), self.loop,
                tuple((s.pairs, s.pins) for s in self.segments),
                tuple(getattr(s0, f) for f in MATCHING_FIELDS))

    def replace_key(self, i: int, key: Key) -> Keyframes:
        keys = list(self.keys)
        keys[i] = key
        return replace(self, keys=tuple(keys))

    def replace_segment(self, i: int, segment: Segment) -> Keyframes:
        """Segment i replaced; a change of a matching field is made to every segment."""
        segs = list(self.segments)
        old = segs[i].settings
        new = segment.settings
        segs[i] = segment
        changed = {f: getattr(new, f) for f in MATCHING_FIELDS
                   if getattr(new, f) != getattr(old, f)}
        if changed:
            segs = [s if j == i else replace(s, settings=s.settings.replace(**changed))
                    for j, s in enumerate(segs)]
        return replace(self, segments=tuple(segs))

    def state(self) -> dict[str, Any]:
        frames = self.key_frames()
        return {"keys": [k.state(f) for k, f in zip(self.keys, frames, strict=False)],
                "segments": [s.state() for s in self.segments], "loop": self.loop}


def fork(chain: core.KeyChain) -> core.KeyChain:
    """A copy of ``chain`` sharing its matching and cached frames (both are only ever
    replaced, never changed in place), whose changes leave ``chain`` as it was."""
    new = copy.copy(chain)
    new._cache = list(chain._cache)
    new._chosen = list(chain._chosen)
    new._settings = list(chain._settings)
    new.key_frames = chain.key_frames.copy()
    return new


class _Entry:
    def __init__(self, chain: core.KeyChain, keyframes: Keyframes) -> None:
        self.chain = chain
        self.settings = [s.settings for s in keyframes.segments]
        self.keys = keyframes.keys
        self.signature = keyframes.matching_signature()

    def drop_frames(self) -> None:
        """Forget the cached frames; the matching stays (frames come back from it)."""
        n = len(self.chain._cache)
        self.chain._cache = [None] * n
        self.chain._chosen = [None] * n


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
            for per_key in e.chain.chain._real:
                for a in per_key:
                    arrays[id(a)] = a
        framed = sum(1 for e in self._entries.values()
                     if any(c is not None for c in e.chain._cache))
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
        if (len(a._cache) != len(b._cache) or a.chain.members != b.chain.members
                or a.chain.holes != b.chain.holes):
            return
        ra, rb = a.chain._real, b.chain._real
        count = len(ra)
        qa, qb = np.diff(a.key_frames), np.diff(b.key_frames)
        for i in range(len(a._cache)):
            if a._cache[i] is not None or b._cache[i] is None:
                continue
            j = (i + 1) % count
            if (qa[i] == qb[i] and entry.settings[i] == donor.settings[i]
                    and all(x is y for x, y in zip(ra[i], rb[i], strict=True))
                    and all(x is y for x, y in zip(ra[j], rb[j], strict=True))):
                a._cache[i] = b._cache[i]
                a._chosen[i] = b._chosen[i]

    def _share(self, entry: _Entry) -> None:
        """Intern the entry's realised polygons: one array for equal bytes."""
        real = entry.chain.chain._real
        for per_key in real:
            for t, a in enumerate(per_key):
                if id(a) in self._interned:
                    continue
                d = hashlib.blake2b(a.tobytes(), digest_size=16)
                d.update(str(a.shape).encode())
                digest = d.digest()
                kept = self._polygons.get(digest)
                if kept is None:
                    a.setflags(write=False)
                    self._polygons[digest] = a
                    self._interned.add(id(a))
                else:
                    per_key[t] = kept  # the same bytes: the matching is unchanged

    def _fresh(self, kf: Keyframes) -> _Entry:
        paper = kf.two_shapes()  # a pair of outlines keeps the paper's rules (as drawn)
        chain = animation_chain([k.shape() for k in kf.keys], kf.key_frames(),
                                [s.settings for s in kf.segments], kf.loop,
                                [s.pairs for s in kf.segments], [s.pins for s in kf.segments],
                                as_drawn=paper,
                                drawn=[k.points for k in kf.keys] if paper else None)
        return _Entry(chain, kf)

    def _derive(self, kf: Keyframes) -> _Entry | None:
        """One key edited since the current chain: replace it in a copy."""
        cur = self._current
        if cur is None or len(cur.keys) != len(kf.keys) or kf.two_shapes():
            return None  # a pair of outlines is matched afresh from the shapes as drawn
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
