"""Keyframes: an animation through many compound shapes, one setting per segment (docs/math.md §15).

Keys ``K_0 … K_m`` sit at frames ``0 = f_0 < f_1 < … < f_m``; segment i runs from ``K_i``
to ``K_{i+1}`` over ``Q_i = f_{i+1} − f_i`` steps with its own mode and law. Matching is
done once along the chain (:func:`match_chain`): the contours of ``K_{i+1}`` are paired with
those of ``K_i`` and each is resampled and aligned to its partner *as matched*, so a key
is the same polygon at the end of one segment and the start of the next. A contour that
lives through several keys is a *track*: one slot of the frames' layout, with one N for
the whole animation; where a track's contour is absent (before it appears, after it
vanishes) the track is the degenerate contour at the matching place.

:class:`KeyChain` caches each segment's frames, so editing one key recomputes only the
two segments that touch it.
"""

from __future__ import annotations

import copy
import hashlib
from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np

from . import valid
from .crossing_check import MatchRules, check_chain, segment_frames
from .curves import _to_common_n, as_complex, matched_ends
from .matched import interpolate_matched
from .matching import (
    MatchedPair,
    _assign_pins,
    _offsets,
    budget,
    carried_place,
    match_contours,
    matching_place,
)
from .pins import pin_resample
from .shape import MIN_CONTOUR_POINTS, Shape
from .valid_shapes import check_key_frames, check_keys, check_total_points, segment_list

__all__ = ["MatchedChain", "match_chain", "KeyChain", "interpolate_keys", "choose_keys"]


class MatchedChain:
    """Keys matched once along the chain: one polygon per track per key (docs/math.md §15).

    Attributes
    ----------
    keys : the shapes as given.
    members : ``members[t][k]``, the contour of key k on track t, or None.
    holes : whether each track is a hole.
    ns : the vertex count of each track.
    offsets : C + 1 ints, the layout of every key and frame.
    loop : whether the last key runs back into the first (one more segment).
    """

    def __init__(self, keys, members, holes, ns, realised, loop, pins, align, method,
                 orient=True, drawn=None):
        self.keys: tuple[Shape, ...] = tuple(keys)
        self.members: list[list[int | None]] = members
        self.holes: tuple[bool, ...] = tuple(holes)
        self.ns = np.asarray(ns, dtype=np.int64)
        self.offsets = _offsets(self.ns)
        self.loop = bool(loop)
        self._real: list[list[np.ndarray]] = realised
        self._pins = pins
        self._align = align
        self._method = method
        self._orient = bool(orient)
        if drawn is not None:
            drawn = [None if d is None else tuple(as_complex(z) for z in d) for d in drawn]
            if len(drawn) != len(self.keys) or any(
                    d is not None and [z.size for z in d] != [z.size for z in key.contours]
                    for d, key in zip(drawn, self.keys, strict=True)):
                raise ValueError("drawn takes, per key, its contours as drawn (or None)")
        self._drawn: list[tuple[np.ndarray, ...] | None] | None = drawn

    def contour(self, k: int, c: int) -> np.ndarray:
        """Contour c of key k as the chain starts from it: as drawn where given, else in
        normal form."""
        if self._drawn is not None and (d := self._drawn[k]) is not None:
            return d[c]
        return self.keys[k].contours[c]

    @property
    def segments(self) -> int:
        """The number of segments: m, or m + 1 with ``loop``."""
        return len(self.keys) - 1 + int(self.loop)

    def key_points(self, k: int) -> np.ndarray:
        """Key k as matched: every track's polygon, concatenated (N_total,)."""
        return np.concatenate(self._real[k])

    def pair(self, i: int) -> MatchedPair:
        """Segment i's matched pair (key i → key i + 1, or the last key → key 0)."""
        i = valid.count("i", i)
        if not 0 <= i < self.segments:
            raise ValueError(f"segment {i} does not exist (there are {self.segments})")
        j = (i + 1) % len(self.keys)
        pairs = tuple((m[i], m[j]) for m in self.members)
        return MatchedPair(tuple(self._real[i]), tuple(self._real[j]), pairs, self.offsets,
                           self.holes)

    def polygons(self, k: int) -> tuple[np.ndarray, ...]:
        """Key k as matched, track by track (the arrays themselves: never change them)."""
        return tuple(self._real[k])

    def intern(self, table: dict[bytes, np.ndarray], known: set[int]) -> None:
        """Share realised polygons equal bit for bit through ``table`` (digest → array,
        kept by the caller, with ``known`` the ids of its arrays): where ``table`` holds
        the same bytes, this chain takes that array; the others are frozen and added.
        Nothing changes but the arrays' identity."""
        for per_key in self._real:
            for t, a in enumerate(per_key):
                if id(a) in known:
                    continue
                d = hashlib.blake2b(a.tobytes(), digest_size=16)
                d.update(str(a.shape).encode())
                digest = d.digest()
                kept = table.get(digest)
                if kept is None:
                    a.setflags(write=False)
                    table[digest] = a
                    known.add(id(a))
                else:
                    per_key[t] = kept

    def track_of(self, k: int) -> dict[int, int]:
        """Contour of key k → its track."""
        return {c: t for t, m in enumerate(self.members) if (c := m[k]) is not None}

    # -- realisation of one key ---------------------------------------------------------
    def _place(self, t: int, k: int) -> complex:
        """The matching place of track t at key k, where its contour is absent."""
        m = self.members[t]
        present = [x for x in range(len(self.keys)) if m[x] is not None]
        src = max((x for x in present if x < k), default=None)
        step = -1
        if src is None:
            src, step = min(x for x in present if x > k), 1
        near = k + step  # the neighbour on the side the contour comes from
        key, c = self.keys[src], m[src]
        assert c is not None
        parent = key.parents()[c]
        partner = None
        if parent is not None:
            partner = self.members[self.track_of(src)[parent]][k]
        if near == src:
            return matching_place(key, c, self.keys[k], partner)
        return carried_place(complex(self._real[near][t][0]), self.keys[near], self.keys[k],
                             partner, key.holes[c])

    def _realise_key(self, k: int, reference: int | None, pins_seg: int | None,
                     fixed: str) -> None:
        """Key k's polygons: resampled, and aligned to (or pinned on) key ``reference``."""
        pins = {}
        if pins_seg is not None and self._pins[pins_seg] is not None:
            a_key, b_key = pins_seg, (pins_seg + 1) % len(self.keys)
            pairs = [(m[a_key], m[b_key]) for m in self.members]
            pins = _assign_pins(self.keys[a_key], pairs, self._pins[pins_seg])
        aligned: list[tuple[int, np.ndarray, np.ndarray, int]] = []  # aligned together
        for t, m in enumerate(self.members):
            c = m[k]
            if c is None:
                continue
            z, n = self.contour(k, c), int(self.ns[t])
            ref = None
            if reference is not None and self.members[t][reference] is not None:
                ref = self._real[reference][t]
            if t in pins and ref is not None:
                pa, pb = (ref, z) if fixed == "a" else (z, ref)
                out = pin_resample(pa, pb, n, pins[t], fixed=fixed)
                self._real[k][t] = out[1] if fixed == "a" else out[0]
            elif ref is not None:
                aligned.append((t, ref, z, n))
            else:
                self._real[k][t] = _to_common_n(z, n, self._method)  # a Shape's: checked
        if aligned:
            ends = matched_ends([r for _, r, _, _ in aligned], [z for _, _, z, _ in aligned],
                                [n for _, _, _, n in aligned], self._method,
                                align_start=self._align, match_orientation=self._orient)
            for (t, _, _, _), end in zip(aligned, ends, strict=True):
                self._real[k][t] = end

    def _realise_absent(self, ks) -> None:
        # forward for contours that vanished, backward for those not yet born: each place
        # derives from its neighbour on the side the contour comes from
        for t, m in enumerate(self.members):
            present = [x for x in range(len(self.keys)) if m[x] is not None]
            after = [k for k in ks if k > present[-1]]
            before = [k for k in ks if k < present[0]]
            for k in sorted(after) + sorted(before, reverse=True):
                self._real[k][t] = np.full(int(self.ns[t]), self._place(t, k))

    def replace_key(self, k: int, shape: Shape) -> MatchedChain | None:
        """This chain with key k replaced, every other key's polygons kept as they are.

        When ``shape`` has as many contours as the old key with the same hole flags,
        contour c keeps the old contour c's track and N; key k is resampled and aligned
        to its predecessor (to its successor for key 0; pins of the segment before it,
        else of the one after, are honoured against that fixed neighbour); its absent
        tracks' points are placed again. The other keys — including later keys'
        alignment, which the chain derived from the old key — stay fixed, so only the
        two segments touching key k change. Returns None when the contour count or hole
        flags differ: the chain must then be matched again (:func:`match_chain`).
        """
        old = self.keys[k]
        if len(shape) != len(old) or tuple(shape.holes) != tuple(old.holes):
            return None
        keys = list(self.keys)
        keys[k] = shape
        real = [list(r) for r in self._real]
        new = MatchedChain(keys, self.members, self.holes, self.ns, real, self.loop,
                           self._pins, self._align, self._method, self._orient,
                           None if self._drawn is None else
                           [d if i != k else None for i, d in enumerate(self._drawn)])
        last = len(keys) - 1
        if k > 0:
            ref, seg = k - 1, k - 1
            fixed = "a"
            if self._pins[seg] is None and k < self.segments and self._pins[k] is not None:
                ref, seg, fixed = (k + 1) % len(keys), k, "b"
        else:
            ref, seg, fixed = 1, 0, "b"
            if self.loop and self._pins[self.segments - 1] is not None:
                ref, seg, fixed = last, self.segments - 1, "a"
        new._realise_key(k, ref, seg, fixed)
        new._realise_absent([k])
        return new


def match_chain(
    keys: Sequence[Shape],
    total_points: int | None = None,
    loop: bool = False,
    pairs: Sequence | None = None,
    pins: Sequence | None = None,
    align: bool = True,
    method: str = "arclength",
    drawn: Sequence[Sequence[np.ndarray] | None] | None = None,
    orient: bool = True,
    minimum: int = MIN_CONTOUR_POINTS,
    frames: Sequence[int] | None = None,
    check: bool = True,
) -> MatchedChain:
    """Match keys once along the chain: ``K_{i+1}`` to the matched ``K_i`` (docs/math.md §15).

    Parameters
    ----------
    keys : two or more shapes.
    total_points : the total vertex budget, split over the tracks in proportion to their
        mean share of each key's perimeter (each ≥ 16); by default each track takes the
        largest vertex count of its contours.
    loop : the last key runs back into the first: one more segment, whose pairing and
        start vertices follow from the chain (key 0 is fixed by frame 0).
    pairs, pins : one entry per segment (None for none): the contour pairs the user fixed
        (:func:`fdstudio.core.compound.match_contours`) and the pins
        (:func:`fdstudio.core.compound.match_shapes`). The closing segment of a loop
        takes neither (both of its keys are fixed by the others). Segment 0's pins
        resample both keys (docs/math.md §16); a later segment's resample only its end key,
        its start key being fixed by the segment before.
    align, method : start-vertex alignment and resampling, as in
        :func:`fdstudio.core.match_pair`.
    drawn : per key, its contours as drawn (the same polygons as the key's, in either
        direction), or None for a key in normal form: the chain then starts from them as
        drawn — a track runs the way key 0 drew it, every later key's contour turned to
        run with it (with ``orient``) — instead of from the normal form
        (docs/math.md §14). The paper's two-outline morph keeps its shapes as drawn
        (:func:`match_pair`).
    orient : turn each later key's contour to run with the one before it; with False it
        is only aligned (``match_pair``'s ``match_orientation``).
    minimum : the fewest vertices a track takes from ``total_points`` (:func:`budget`).
    frames, check : per segment, its frame count Q (the crossing check's grid is 8·Q, Q =
        24 when not given); whether to run that check (:mod:`.crossing_check`, §14).
    """
    keys = check_keys(keys)
    total_points = check_total_points(total_points)
    minimum = valid.count("minimum", minimum, 3, valid.MAX_POINTS)
    segs = len(keys) - 1 + int(loop)
    pairs = list(pairs) if pairs is not None else [None] * segs
    pins = list(pins) if pins is not None else [None] * segs
    if len(pairs) < segs:
        pairs += [None] * (segs - len(pairs))
    if len(pins) < segs:
        pins += [None] * (segs - len(pins))
    if len(pairs) != segs or len(pins) != segs:
        raise ValueError(f"pairs and pins take one entry per segment ({segs})")
    for i, p in enumerate(pins):
        valid.pin_points(f"pins[{i}]", p)
    if loop and (pairs[-1] or pins[-1]):
        raise ValueError("the closing segment of a loop follows the chain: it takes no "
                         "pairs or pins of its own")
    # tracks: K_0's contours, then each new contour of K_{i+1} starts one
    members: list[list[int | None]] = [[c] for c in range(len(keys[0]))]
    holes = list(keys[0].holes)
    track_of = list(range(len(keys[0])))
    for i in range(len(keys) - 1):
        for m in members:
            m.append(None)
        new_track_of: list[int] = [0] * len(keys[i + 1])
        for a, b in match_contours(keys[i], keys[i + 1], pairs[i]):
            if b is None:
                continue
            if a is not None:
                t = track_of[a]
            else:
                t = len(members)
                fresh: list[int | None] = [None] * (i + 2)
                members.append(fresh)
                holes.append(keys[i + 1].holes[b])
            members[t][i + 1] = b
            new_track_of[b] = t
        track_of = new_track_of
    # the vertex count of each track
    if total_points is None:
        ns = [max(keys[k].contours[c].size for k, c in enumerate(m) if c is not None)
              for m in members]
    else:
        share = np.zeros(len(members))
        for k, key in enumerate(keys):
            per = key.perimeters
            per = per / per.sum()
            for t, m in enumerate(members):
                if m[k] is not None:
                    share[t] += per[m[k]]
        ns = list(budget(share / len(keys), total_points, minimum))
    real: list[list[np.ndarray]] = [[np.empty(0, complex)] * len(members) for _ in keys]
    chain = MatchedChain(keys, members, holes, ns, real, loop, pins, align, method, orient,
                         drawn)
    # key 0, then each key against the one before (segment 0's pins resample both)
    if pins[0] is not None:
        pin_pairs = [(m[0], m[1]) for m in members]
        pin_map = _assign_pins(keys[0], pin_pairs, pins[0])
    else:
        pin_map = {}
    for t, m in enumerate(members):
        if m[0] is None:
            continue
        z0 = chain.contour(0, m[0])
        c1 = m[1]
        if t in pin_map and c1 is not None:
            real[0][t], real[1][t] = pin_resample(z0, chain.contour(1, c1), int(ns[t]),
                                                  pin_map[t])
        else:
            real[0][t] = _to_common_n(z0, int(ns[t]), method)  # a Shape's: checked
    pinned0 = set(pin_map)
    for i in range(len(keys) - 1):
        saved = {t: real[1][t] for t in pinned0} if i == 0 else {}
        chain._realise_key(i + 1, i, i if i > 0 else None, "a")
        for t, z in saved.items():
            real[1][t] = z
    chain._realise_absent(range(len(keys)))
    if check:
        chain = check_chain(
            chain, pairs, pins, frames, MatchRules(total_points, method, align, orient, minimum),
            lambda new: match_chain(keys, total_points, loop, new, pins, align, method, drawn,
                                    orient, minimum, frames, check=False))
    return chain


def _segment_options(settings, i: int) -> tuple[str, dict]:
    if not isinstance(settings, Mapping):
        raise ValueError(f"segment {i}: settings must be a dict of interpolate options")
    opts = dict(settings)
    if "frames" in opts:
        raise ValueError(f"segment {i}: its frame count comes from the key frames")
    return opts.pop("mode", "linear"), opts


class KeyChain:
    """An animation through keys, each segment's frames cached (docs/math.md §15).

    Parameters
    ----------
    keys : two or more :class:`Shape`.
    key_frames : ``0 = f_0 < f_1 < …``, one per key, plus the frame where key 0 returns
        when ``loop`` (so the last frame of a loop is key 0 again).
    segment_settings : one dict per segment of :func:`fdstudio.core.interpolate` options
        with its ``mode`` (default ``"linear"``), e.g. ``{"mode": "hfs", "law": "linear",
        "ratio": 3}``; one dict is used for every segment. ``{"mode": "auto", …}`` (with
        only auto's options: law, ratio, points, translation, vary_nu) lets each contour
        pair of that segment choose its settings
        (:func:`fdstudio.core.compound.choose_matched`: the keys stay exact); what they
        chose is :meth:`chosen`.
    total_points, loop, pairs, pins, align, method, drawn, orient, minimum : as
        :func:`match_chain`.
    free_end : ``auto`` in the last segment may re-index the end key's contours, each
        pair choosing alone (:func:`fdstudio.core.interpolate` with ``"auto"``); the
        key frame is then the end as ``auto`` re-indexed it. Ignored for a loop.

    ``computed`` counts the segments interpolated so far (a test and a benchmark read it).
    """

    def __init__(self, keys, key_frames, segment_settings, total_points=None, loop=False,
                 pairs=None, pins=None, align=True, method="arclength", drawn=None,
                 orient=True, free_end=False, minimum=MIN_CONTOUR_POINTS):
        keys = check_keys(keys)
        f = check_key_frames(keys, key_frames, total_points)  # docs/math.md §1
        self._args = {"total_points": total_points, "loop": loop, "align": align,
                      "method": method, "drawn": drawn, "orient": orient, "minimum": minimum}
        self._pairs = pairs
        self._pins = pins
        self.chain = match_chain(keys, total_points, loop, pairs, pins, align, method,
                                 drawn, orient, minimum, segment_frames(f))
        #: ``auto`` in the last segment of an open chain may re-index its end key's
        #: contours (no later segment shares that key): the paper's two-outline ``auto``
        self.free_end = bool(free_end) and not loop
        segs = self.chain.segments
        if len(f) != segs + 1:
            raise ValueError(f"{len(keys)} keys{' in a loop' if loop else ''} need "
                             f"{segs + 1} key frames, got {len(f)}")
        if f[0] != 0:
            raise ValueError("the first key is at frame 0")
        if any(b <= a for a, b in zip(f, f[1:], strict=False)):
            raise ValueError("key frames must increase: each segment has at least one step")
        self.key_frames = np.array(f, dtype=np.int64)
        self._settings = [_segment_options(s, i)
                          for i, s in enumerate(segment_list(segment_settings, segs))]
        self._cache: list[np.ndarray | None] = [None] * segs
        self._chosen: list[tuple[dict[str, Any], ...] | None] = [None] * segs
        self.computed = 0

    @property
    def segments(self) -> int:
        return self.chain.segments

    @property
    def offsets(self) -> np.ndarray:
        return self.chain.offsets

    @property
    def holes(self) -> tuple[bool, ...]:
        return self.chain.holes

    def _segment_index(self, i) -> int:
        i = valid.count("i", i)
        if not 0 <= i < self.segments:
            raise ValueError(f"segment {i} does not exist (there are {self.segments})")
        return i

    def segment(self, i: int) -> np.ndarray:
        """Segment i's frames (Q_i + 1, N_total): the interpolation of its matched pair."""
        i = self._segment_index(i)
        if self._cache[i] is None:
            pair = self.chain.pair(i)
            mode, opts = self._settings[i]
            q = int(self.key_frames[i + 1] - self.key_frames[i])
            try:
                free = self.free_end and mode == "auto" and i == self.segments - 1
                fresh = interpolate_matched(pair, q, mode, reindex_end=free, **opts)
            except (TypeError, ValueError) as exc:
                raise ValueError(f"segment {i} (key {i} → key "
                                 f"{(i + 1) % len(self.chain.keys)}): {exc}") from None
            self._cache[i] = fresh.frames
            self._chosen[i] = fresh.settings
            self.computed += 1
        out = self._cache[i]
        assert out is not None
        return out

    def chosen(self, i: int) -> tuple[dict[str, Any], ...] | None:
        """What segment i's ``auto`` chose, per contour pair: ``settings_frames`` of them
        (core.matched) is the segment bit for bit, unless a pacing or area asked on top
        re-timed it (docs/math.md §21). None for a fixed mode. Computes the segment."""
        i = self._segment_index(i)
        self.segment(i)
        return self._chosen[i]

    def chosen_settings(self) -> list[tuple[dict[str, Any], ...] | None]:
        """:meth:`chosen` of every segment, in order."""
        return [self.chosen(i) for i in range(self.segments)]

    def frames(self) -> np.ndarray:
        """Every frame of the animation, (f_last + 1, N_total); frame f_i is key i exactly."""
        valid.frame_budget("key_frames", int(self.key_frames[-1]), int(self.offsets[-1]))
        out = np.empty((int(self.key_frames[-1]) + 1, int(self.offsets[-1])), dtype=complex)
        for i in range(self.segments):
            out[self.key_frames[i] : self.key_frames[i + 1] + 1] = self.segment(i)
        return out

    def replace_key(self, k: int, shape: Shape) -> list[int]:
        """Replace key k; returns the segments recomputed on the next :meth:`frames`.

        With the same contour count and hole flags only key k is matched again (see
        :meth:`MatchedChain.replace_key`): its two segments are invalidated. Otherwise the
        whole chain is matched again — the user's contour pairs of key k's two segments
        are dropped, as they named the old contours — and every segment is invalidated.
        """
        k = valid.count("k", k)
        if not 0 <= k < len(self.chain.keys):
            raise ValueError(f"key {k} does not exist")
        if not isinstance(shape, Shape):
            raise ValueError("shape is not a Shape (use Shape.single(z) for one contour)")
        new = self.chain.replace_key(k, shape)
        segs = self.segments
        if new is None:
            keys = list(self.chain.keys)
            keys[k] = shape
            pairs = list(self._pairs) if self._pairs is not None else [None] * segs
            for s in (k - 1, k):
                if 0 <= s < len(pairs):
                    pairs[s] = None
            if self.chain.loop and k == 0:
                pairs[segs - 1] = None
            self._pairs = pairs
            a = self._args
            drawn = a["drawn"]
            if drawn is not None:  # the new key's contours are in normal form
                drawn = [None if j == k else d for j, d in enumerate(drawn)]
            self.chain = match_chain(keys, a["total_points"], a["loop"], pairs, self._pins,
                                     a["align"], a["method"], drawn, a["orient"],
                                     a["minimum"], segment_frames(self.key_frames))
            stale = list(range(segs))
        else:
            self.chain = new
            stale = sorted({s % segs for s in (k - 1, k) if self.chain.loop or 0 <= s < segs})
        for s in stale:
            self._cache[s] = None
            self._chosen[s] = None
        return stale

    def fork(self) -> KeyChain:
        """A copy sharing this chain's matching and cached frames (both are only ever
        replaced, never changed in place), whose changes leave this chain as it was."""
        new = copy.copy(self)
        new._cache = list(self._cache)
        new._chosen = list(self._chosen)
        new._settings = list(self._settings)
        new.key_frames = self.key_frames.copy()
        return new

    def drop_frames(self) -> None:
        """Forget the cached frames; the matching stays (the frames come back from it,
        the same bytes)."""
        self._cache = [None] * len(self._cache)
        self._chosen = [None] * len(self._chosen)

    def cached(self, i: int) -> bool:
        """Whether segment i's frames are cached."""
        return self._cache[i] is not None

    def borrow(self, donor: KeyChain, i: int) -> None:
        """Take segment i's frames (and what ``auto`` chose) from ``donor``: the caller
        knows they are the same inputs (the same polygons at both ends, settings and Q),
        so this is what computing them would give."""
        self._cache[i] = donor._cache[i]
        self._chosen[i] = donor._chosen[i]

    def set_segment_settings(self, i: int, settings: Mapping) -> None:
        """Change segment i's settings; only that segment is recomputed."""
        i = self._segment_index(i)
        self._settings[i] = _segment_options(settings, i)
        self._cache[i] = None
        self._chosen[i] = None


def interpolate_keys(
    keys: Sequence[Shape],
    key_frames: Sequence[int],
    segment_settings,
    loop: bool = False,
    total_points: int | None = None,
    **match_options,
) -> tuple[np.ndarray, np.ndarray, np.ndarray, tuple[bool, ...]]:
    """An animation through keys, each segment with its own settings (docs/math.md §15).

    Parameters
    ----------
    keys, key_frames, segment_settings, loop, total_points : see :class:`KeyChain`.
    match_options : ``pairs``, ``pins``, ``align``, ``method`` of :func:`match_chain`.
    Returns ``(frames, key_indices, offsets, holes)``: (f_last + 1, N_total) complex frames
    (frame ``f_i`` is key i as matched, exactly), the key frames, C + 1 offsets (contour j
    is ``frames[:, offsets[j]:offsets[j + 1]]``) and C hole flags. An ``"auto"`` segment
    chooses per contour pair; :func:`choose_keys` (or :meth:`KeyChain.chosen`) says what.
    """
    chain = KeyChain(keys, key_frames, segment_settings, total_points=total_points, loop=loop,
                     **match_options)
    return chain.frames(), chain.key_frames.copy(), chain.offsets.copy(), chain.holes


def choose_keys(
    keys: Sequence[Shape],
    key_frames: Sequence[int],
    segment_settings,
    loop: bool = False,
    total_points: int | None = None,
    **match_options,
) -> tuple[np.ndarray, np.ndarray, np.ndarray, tuple[bool, ...],
           list[tuple[dict[str, Any], ...] | None]]:
    """:func:`interpolate_keys`, and what each ``auto`` segment chose.

    Returns the four values of :func:`interpolate_keys` and, per segment, the settings
    each contour pair chose (:meth:`KeyChain.chosen`; None for a fixed-mode segment).
    """
    chain = KeyChain(keys, key_frames, segment_settings, total_points=total_points, loop=loop,
                     **match_options)
    return (chain.frames(), chain.key_frames.copy(), chain.offsets.copy(), chain.holes,
            chain.chosen_settings())
