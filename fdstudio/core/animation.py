"""The one animation type: keys × contours, per-segment settings, pins, pairs and a loop
(docs/math.md §14-16), and the frames it gives (:class:`FrameSet`).

Each key is a :class:`~fdstudio.core.shape.Shape` (a single outline being a one-contour
shape). :class:`Animation` is plain values, with no Qt: the project files, the CLI's
``render`` and scripts read it, and its :meth:`Animation.frames` are the studio's.
"""

from __future__ import annotations

from collections.abc import Iterator, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from .curves import match_pair
from .interpolate import interpolate
from .keyframes import KeyChain
from .settings import MorphSettings
from .shape import MIN_CONTOUR_POINTS, Shape

__all__ = ["Animation", "FrameSet", "animation_chain", "is_two_shapes", "pair_of",
           "segment_options", "two_shape_frames"]


@dataclass(frozen=True, eq=False)
class FrameSet:
    """The frames of an animation, with the layout of their contours.

    Attributes
    ----------
    frames : (F, N_total) complex; contour j of frame q is
        ``frames[q, offsets[j]:offsets[j + 1]]``.
    key_frames : the frame of each key (int array; with a loop, one more: the frame where
        key 0 returns).
    offsets : C + 1 ints.
    holes : C bools, whether each contour is a hole.
    styles : per contour, its colour and stroke — None until style is a field of the
        animation (the animator-ready issue); every writer reads it from here.

    It unpacks as ``frames, key_frames, offsets, holes``, as ``Animation.frames()``'s
    4-tuple did.
    """

    frames: np.ndarray
    key_frames: np.ndarray
    offsets: np.ndarray
    holes: tuple[bool, ...]
    styles: tuple[Any, ...] | None = None

    def __iter__(self) -> Iterator[Any]:
        return iter((self.frames, self.key_frames, self.offsets, self.holes))

    def __len__(self) -> int:
        return 4

    def __getitem__(self, i: int) -> Any:
        return (self.frames, self.key_frames, self.offsets, self.holes)[i]

    @property
    def contours(self) -> int:
        """How many contours each frame has."""
        return len(self.holes)


def pair_of(current_key: int, active: str, keys: int, loop: bool) -> int | None:
    """The segment whose ``active`` end is key ``current_key`` (None if there is none)."""
    segs = keys - 1 + int(loop)
    seg = current_key if active == "start" else current_key - 1
    if loop:
        seg %= keys
    return seg if 0 <= seg < segs else None


def segment_options(settings: MorphSettings) -> dict[str, Any]:
    """A segment's :class:`MorphSettings` as :class:`fdstudio.core.KeyChain` takes them:
    ``{"mode": …, **settings.interpolation_options()}`` (its Q comes from the key frames),
    with ``holes`` where they ride with their outer (compound shapes only: a lone
    outline has none, so ``interpolate`` never sees it)."""
    out = {"mode": settings.mode, **settings.interpolation_options()}
    if settings.holes != "page":  # the page's frame is interpolate_matched's default
        out["holes"] = settings.holes
    return out


def is_two_shapes(contour_counts: Sequence[int], holes: Sequence[Sequence[bool]], loop: bool,
                  pairs: Sequence, pins: Sequence) -> bool:
    """Whether an animation is two single-contour keys, no loop, no pairs or pins: what a
    project file of version 2 (which does not say) means by the paper's rules — the
    version-2 reader sets ``as_drawn`` from it, so such a file keeps its frames. Nothing
    else asks it: from version 3 the rules are saved with the animation."""
    return (len(contour_counts) == 2 and all(c == 1 for c in contour_counts)
            and not any(h[0] for h in holes) and not loop
            and not any(pairs) and not any(pins))


def two_shape_frames(a: np.ndarray, b: np.ndarray, settings: MorphSettings
                     ) -> tuple[tuple[np.ndarray, np.ndarray], np.ndarray]:
    """The matched pair and the Q + 1 frames of a two-shape document (version 1)."""
    s = settings
    pair = match_pair(a, b, n=s.common_n, method=s.resample_method, align_start=s.align,
                           match_orientation=s.align)
    return pair, interpolate(pair[0], pair[1], s.frames, s.mode,
                                  **s.interpolation_options())


def animation_chain(keys: Sequence[Shape], key_frames: Sequence[int],
                    segments: Sequence[MorphSettings], loop: bool = False,
                    pairs: Sequence | None = None, pins: Sequence | None = None,
                    as_drawn: bool = False, drawn: Sequence[np.ndarray | None] | None = None
                    ) -> KeyChain:
    """The :class:`fdstudio.core.KeyChain` of an animation.

    The matching options (``common_n`` as the total vertex budget, ``resample_method``,
    ``align``) are the animation's, read from segment 0: matching is done once along the
    chain (docs/math.md §15), so they cannot differ between segments.

    ``as_drawn`` takes the paper's rules for outlines (``match_pair`` then
    ``interpolate``, docs/math.md §10-11) instead of the compound ones (§14): the keys
    as drawn (``drawn``: per key, its single contour's polygon as drawn, or None for a
    key kept in normal form), each later key turned to run with the one before only when
    ``align``, any N ≥ 3 when every key is one contour (else 16 a contour, §14), and
    ``auto`` free to re-index the end key. For two single-contour keys the frames are
    ``match_pair`` then ``interpolate``, bit for bit.
    """
    s0 = segments[0]
    count = len(segments)
    pairs = [list(p) or None for p in pairs] if pairs else [None] * count
    pins = [list(p) or None for p in pins] if pins else [None] * count
    rules: dict[str, Any] = {}
    if as_drawn:
        # a lone outline takes any N >= 3 (§10); contours sharing a budget 16 each (§14)
        lone = all(len(k) == 1 for k in keys)
        rules = {"orient": s0.align, "free_end": True,
                 "minimum": 3 if lone else MIN_CONTOUR_POINTS,
                 "drawn": None if drawn is None
                 else [None if z is None else [z] for z in drawn]}
    return KeyChain(list(keys), list(key_frames), [segment_options(s) for s in segments],
                    total_points=s0.common_n, loop=loop, pairs=pairs, pins=pins,
                    align=s0.align, method=s0.resample_method, **rules)


@dataclass(frozen=True)
class Animation:
    """A project's animation, as plain values (no Qt): what ``fdstudio render`` plays.

    Attributes
    ----------
    keys : the key shapes, in order (compound allowed; a single contour is
        ``Shape.single``).
    key_frames : ``0 = f_0 < f_1 < …``, one per key and, with ``loop``, one more: the frame
        where key 0 returns — what :class:`fdstudio.core.KeyChain` and
        :func:`fdstudio.core.interpolate_keys` take.
    segments : one :class:`MorphSettings` per segment (``segments[i].frames`` is
        ``key_frames[i + 1] − key_frames[i]``).
    loop : whether the last key runs back into the first.
    pairs, pins : per segment, the contour pairs and pins the user fixed (empty tuples
        for none).
    drawn : per key, its single contour as drawn, or None for a compound key
        (``Shape.single`` turns a clockwise contour counter-clockwise).
    as_drawn : the paper's rules for outlines (see :func:`animation_chain`): saved with
        the project (File ▸ New and every version-1 file set it).
    """

    keys: tuple[Shape, ...]
    key_frames: tuple[int, ...]
    segments: tuple[MorphSettings, ...]
    loop: bool
    pairs: tuple[tuple, ...] = ()
    pins: tuple[tuple, ...] = ()
    drawn: tuple[np.ndarray | None, ...] | None = field(default=None, compare=False, repr=False)
    as_drawn: bool = False

    def frames(self) -> FrameSet:
        """Every frame, as the studio computes them.

        Returns
        -------
        The :class:`FrameSet`; it unpacks as ``frames, key_indices, offsets, holes``.
        """
        kf = np.array(self.key_frames, dtype=np.int64)
        chain = animation_chain(self.keys, self.key_frames, self.segments, self.loop,
                                self.pairs, self.pins, self.as_drawn, self.drawn)
        return FrameSet(chain.frames(), kf, chain.offsets.copy(), chain.holes)
