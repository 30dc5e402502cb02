"""A document's animation as plain values: keys, segments, the loop and the rules.

A :class:`Keyframes` is frozen: every change builds a new one, so an editor keeps the
value before and after and undo puts back exactly what was there. Key frame numbers are
not stored: key ``i + 1`` sits ``segments[i].settings.frames`` after key ``i``
(docs/math.md §15's ``Q_i = f_{i+1} − f_i``), so a key moved in time is two segments' Q
changed. :meth:`Keyframes.animation` is the same animation as the engine's
:class:`~fdstudio.core.animation.Animation`, whose frames it gives.

The Document (``fdstudio.model``) holds one; the project files (``fdstudio.io.project``)
read and write it, so it lives here, below both.
"""

from __future__ import annotations

import hashlib
from collections.abc import Sequence
from dataclasses import dataclass, field, replace
from typing import Any

import numpy as np

from .animation import Animation
from .settings import MorphSettings
from .shape import Shape

__all__ = ["Key", "Segment", "Keyframes", "MATCHING_FIELDS"]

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
    :class:`fdstudio.Shape`.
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
    def from_shape(cls, shape: Shape) -> Key:
        """A key of a compound shape (its normal form); one outer contour stays as drawn.

        The key keeps ``shape`` as its :meth:`shape` (the one its vertices were read
        from: building it again from them would give the same contours)."""
        key = cls(shape.points, tuple(int(o) for o in shape.offsets), tuple(shape.holes))
        key._shape.append(shape)
        return key

    @classmethod
    def from_contours(cls, contours: Sequence, holes: Sequence[bool]) -> Key:
        """A key from a state's ``contours`` and ``holes`` (as io.project reads them)."""
        zs = [np.asarray(z, dtype=complex) for z in contours]
        if len(zs) == 1 and not holes[0]:
            return cls.single(zs[0])
        return cls.from_shape(Shape(zs, holes))

    @property
    def free_direction(self) -> bool:
        """Whether the key's direction is free: one outer contour, kept as drawn. Otherwise
        each contour's direction is its role (the normal form of :class:`Shape`: outers
        counter-clockwise, holes clockwise)."""
        return len(self.holes) == 1 and not self.holes[0]

    @property
    def compound(self) -> bool:
        """More than one contour, or a hole (the opposite of :attr:`free_direction`)."""
        return not self.free_direction

    def contours(self) -> list[np.ndarray]:
        o = self.offsets
        return [self.points[o[j]:o[j + 1]] for j in range(len(o) - 1)]

    def shape(self) -> Shape:
        """The :class:`fdstudio.Shape` of this key (made once)."""
        if not self._shape:
            if self.free_direction:
                self._shape.append(Shape.single(self.points))
            else:
                self._shape.append(Shape.from_layout(self.points, self.offsets,
                                                          self.holes))
        return self._shape[0]

    def with_points(self, z: np.ndarray) -> Key:
        """This key's layout with new vertices (as many), or one contour of ``z``."""
        z = np.asarray(z, dtype=complex)
        if z.size == self.points.size:
            return Key(z, self.offsets, self.holes)
        return Key.single(z)

    def drawn(self) -> np.ndarray | None:
        """This key's polygon as drawn when its direction is free (one outer contour),
        else None (kept in normal form)."""
        return self.points if self.free_direction else None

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
    """Keys, one :class:`Segment` per segment (one more with ``loop``), the loop flag, and
    ``as_drawn``: the paper's rules for outlines (:func:`fdstudio.core.animation_chain`) —
    each single-contour key runs as drawn, a later key is turned to run with the one before
    only when ``align``, a lone contour takes any N ≥ 3 and ``auto`` may re-index the end
    key. File ▸ New and every version-1 file set it; it is saved with the project."""

    keys: tuple[Key, ...]
    segments: tuple[Segment, ...]
    loop: bool = False
    as_drawn: bool = False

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
        return (self.loop == other.loop and self.as_drawn == other.as_drawn
                and self.segments == other.segments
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

    def animation(self) -> Animation:
        """These keys and segments as the engine's one animation type."""
        return Animation(tuple(k.shape() for k in self.keys), self.key_frames(),
                         tuple(s.settings for s in self.segments), self.loop,
                         tuple(s.pairs for s in self.segments),
                         tuple(s.pins for s in self.segments),
                         tuple(k.drawn() for k in self.keys), self.as_drawn)

    def matching_signature(self) -> tuple:
        """What decides the chain's matching (the keys, loop, pairs, pins, N, alignment)."""
        s0 = self.segments[0].settings
        return (tuple(k.digest for k in self.keys), self.loop, self.as_drawn,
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
