"""Undoable edits of the animation's keys and segments (issue 13), one undo step each.

Every command is built from the Document as it is: the value before is kept whole (a
frozen :class:`~fdstudio.model.keyframes.Keyframes`) and put back by undo, so do, undo
and redo are bit-exact. A command that cannot be done (delete below two keys, a move
across a neighbour, a split of a one-step segment …) raises :class:`KeyCommandError`
when it is built, with a message for the user; nothing has changed then.

Key frame numbers follow from the segments' Q (key ``i + 1`` sits ``Q_i`` after key
``i``); a command that changes a segment's length changes its Q, and a casting segment's
explicit Q1/Q2/Q3 that no longer add up go back to the default proportion.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import replace

import numpy as np
from PySide6.QtGui import QUndoCommand

from fdstudio import core
from fdstudio.core import MorphSettings, SettingsError
from fdstudio.io import limits

from .commands import _settings_text
from .document import Document
from .keyframes import Key, Keyframes, Segment

__all__ = [
    "KeyCommandError",
    "AddKeyCommand",
    "DeleteKeyCommand",
    "MoveKeyCommand",
    "ReorderKeysCommand",
    "DuplicateKeyCommand",
    "SetSegmentSettingsCommand",
    "SetSegmentCommand",
    "CopySettingsToAllCommand",
    "SetLoopCommand",
    "SetKeyCommand",
    "MERGE_SEGMENT_SETTINGS",
]

MERGE_SEGMENT_SETTINGS = 1101


class KeyCommandError(ValueError):
    """A key command that cannot be done; the message is one line for the user."""


def _with_frames(settings: MorphSettings, q: int, where: str) -> MorphSettings:
    """``settings`` over ``q`` steps (explicit casting phases that no longer add up to Q
    go back to the default proportion)."""
    phases = settings.phases if settings.phases is None or sum(settings.phases) == q else None
    try:
        return settings.replace(frames=int(q), phases=phases)
    except SettingsError as exc:
        raise KeyCommandError(f"{where}: {exc}") from None


def _as_key(shape: Key | core.Shape | np.ndarray) -> Key:
    if isinstance(shape, Key):
        return shape
    if isinstance(shape, core.Shape):
        return Key.from_shape(shape)
    try:
        return Key.single(core.clean(shape))
    except core.CurveError as exc:
        raise KeyCommandError(f"the new key: {exc}") from None


def _name(i: int) -> str:
    return f"key {i + 1}"


class _KeyframesCommand(QUndoCommand):
    """Replace the Document's keyframes by ``new``; undo puts back the old ones exactly."""

    def __init__(self, document: Document, new: Keyframes, text: str,
                 current_key: int | None = None) -> None:
        n = new.segments[0].settings.common_n or max(k.points.size for k in new.keys)
        problem = limits.frame_budget_problem(new.total_frames(), n)
        if problem:
            raise KeyCommandError(f"the whole animation: {problem}")
        super().__init__(text)
        self.document = document
        self.old = document.keyframes
        self.old_current = document.current_key
        self.old_active = document.active
        self.new = new
        self.new_current = current_key

    def redo(self) -> None:
        cur = self.new_current
        active = None
        if cur is not None:
            active = "start" if cur < self.new.segment_count else "end"
        self.document.apply_keyframes(self.new, current_key=cur, active=active)

    def undo(self) -> None:
        self.document.apply_keyframes(self.old, current_key=self.old_current,
                                      active=self.old_active)


def _split(kf: Keyframes, i: int, at: int, key: Key) -> Keyframes:
    """Segment i cut ``at`` steps after its start, ``key`` between the halves; both halves
    take segment i's settings (pairs and pins, which named the two old keys' contours,
    are dropped)."""
    seg = kf.segments[i]
    q = seg.settings.frames
    if not 0 < at < q:
        raise KeyCommandError(f"{_name(i)} → {_name((i + 1) % kf.count)} has {q} steps: "
                              f"it cannot be split {at} steps in")
    where = f"{_name(i)} → new key"
    first = Segment(_with_frames(seg.settings, at, where))
    second = Segment(_with_frames(seg.settings, q - at, f"new key → {_name(i + 1)}"))
    keys = kf.keys[: i + 1] + (key,) + kf.keys[i + 1:]
    segs = kf.segments[:i] + (first, second) + kf.segments[i + 1:]
    return replace(kf, keys=tuple(keys), segments=tuple(segs))


def _append(kf: Keyframes, key: Key, frames: int | None) -> Keyframes:
    """``key`` after the last key (before the loop's return to key 0)."""
    last = kf.count - 2  # the segment into the last key
    base = kf.segments[last].settings
    q = int(frames) if frames is not None else base.frames
    seg = Segment(_with_frames(base, q, f"{_name(kf.count - 1)} → new key"))
    if kf.loop:  # the closing segment now starts at the new key: it keeps its settings
        segs = kf.segments[:-1] + (seg, Segment(kf.segments[-1].settings))
    else:
        segs = kf.segments + (seg,)
    return replace(kf, keys=kf.keys + (key,), segments=tuple(segs))


class AddKeyCommand(_KeyframesCommand):
    """Add a key: a new shape, a copy of a key, or the in-between at a frame.

    Parameters
    ----------
    document : the Document.
    shape : the new key (a :class:`Key`, a :class:`fdstudio.core.Shape` or vertices);
        ``document.key(j)`` adds a copy of key j.
    after : the key it follows (default the last). After the last key it gets a segment
        of ``frames`` steps (default: the Q of the segment before it, with that segment's
        settings); between two keys, their segment is split in two at its middle step
        (later keys keep their frames).
    at_frame : instead of ``shape``: "make key from this frame" — the in-between at frame
        q becomes a key (its matched polygon exactly, every contour the frames hold) and
        the segment holding q is split there; the frames of every other segment stay
        what they were.
    """

    def __init__(self, document: Document, shape: Key | core.Shape | np.ndarray | None = None,
                 after: int | None = None, frames: int | None = None,
                 at_frame: int | None = None) -> None:
        kf = document.keyframes
        if at_frame is not None:
            q = int(at_frame)
            key_frames = kf.key_frames()
            if not 0 < q < kf.total_frames():
                raise KeyCommandError(f"frame {q} is not inside the animation (1 to "
                                      f"{kf.total_frames() - 1})")
            if q in key_frames:
                raise KeyCommandError(f"frame {q} is already {_name(key_frames.index(q))}")
            i = document.segment_at(q)
            new = _split(kf, i, q - key_frames[i], self._frame_key(document, q))
            super().__init__(document, new, f"Make key from frame {q}", current_key=i + 1)
            return
        if shape is None:
            raise KeyCommandError("a new key needs a shape (or a frame to make it from)")
        key = _as_key(shape)
        after = kf.count - 1 if after is None else int(after)
        if not 0 <= after < kf.count:
            raise KeyCommandError(f"there is no {_name(after)}")
        if after == kf.count - 1:
            new = _append(kf, key, frames)
        else:
            q = kf.segments[after].settings.frames
            new = _split(kf, after, q // 2, key)
        super().__init__(document, new, f"Add key {after + 2}", current_key=after + 1)

    @staticmethod
    def _frame_key(document: Document, q: int) -> Key:
        z = np.array(document.sequence()[q])
        offsets, holes = document.sequence_layout()
        if len(holes) == 1:
            return _as_key(z)
        # a contour that is a point at this frame (absent from both keys of the segment)
        # is not part of the drawing
        parts, flags = [], []
        for j in range(len(holes)):
            c = z[offsets[j]:offsets[j + 1]]
            if np.ptp(c.real) + np.ptp(c.imag) > 0:
                parts.append(c)
                flags.append(holes[j])
        try:
            return Key.from_shape(core.Shape(parts, flags))
        except core.CurveError as exc:
            raise KeyCommandError(f"frame {q} cannot be a key: {exc}") from None


class DuplicateKeyCommand(_KeyframesCommand):
    """Duplicate key i: the copy follows it (a hold), splitting its segment at the middle
    step — or, after the last key, over a segment as long as the one before."""

    def __init__(self, document: Document, i: int) -> None:
        kf = document.keyframes
        if not 0 <= i < kf.count:
            raise KeyCommandError(f"there is no {_name(i)}")
        if i == kf.count - 1:
            new = _append(kf, kf.keys[i], None)
        else:
            new = _split(kf, i, kf.segments[i].settings.frames // 2, kf.keys[i])
        super().__init__(document, new, f"Duplicate key {i + 1}", current_key=i + 1)


class DeleteKeyCommand(_KeyframesCommand):
    """Delete key i; its two segments become one as long as both, with the settings of
    the one before (refused below two keys)."""

    def __init__(self, document: Document, i: int) -> None:
        kf = document.keyframes
        if kf.count <= 2:
            raise KeyCommandError("an animation needs at least two keys: this one cannot "
                                  "be deleted")
        if not 0 <= i < kf.count:
            raise KeyCommandError(f"there is no {_name(i)}")
        keys = kf.keys[:i] + kf.keys[i + 1:]
        segs = list(kf.segments)
        if i == 0:
            if kf.loop:  # the closing segment runs on to the new first key
                last = segs[-1].settings
                q = last.frames + segs[0].settings.frames
                segs = segs[1:-1] + [Segment(_with_frames(last, q, "the loop's closing "
                                                                   "segment"))]
            else:
                segs = segs[1:]
        elif i == kf.count - 1 and not kf.loop:
            segs = segs[:-1]
        else:
            before, after = segs[i - 1].settings, segs[i].settings
            q = before.frames + after.frames
            merged = Segment(_with_frames(before, q, f"{_name(i - 1)} → {_name(i + 1)}"))
            segs = segs[: i - 1] + [merged] + segs[i + 1:]
        new = replace(kf, keys=tuple(keys), segments=tuple(segs))
        super().__init__(document, new, f"Delete key {i + 1}", current_key=max(i - 1, 0))


class MoveKeyCommand(_KeyframesCommand):
    """Move key i to ``frame``: the segments before and after it change length (refused
    for key 0, which starts the animation, and across a neighbour)."""

    def __init__(self, document: Document, i: int, frame: int) -> None:
        kf = document.keyframes
        if not 0 <= i < kf.count:
            raise KeyCommandError(f"there is no {_name(i)}")
        frames = kf.key_frames()
        frame = int(frame)
        if i == 0:
            raise KeyCommandError("key 1 starts the animation at frame 0; it cannot move")
        lo = frames[i - 1]
        hi = frames[i + 1] if i + 1 < len(frames) else None
        if frame <= lo or (hi is not None and frame >= hi):
            span = f"after frame {lo}" + (f" and before frame {hi}" if hi is not None else "")
            raise KeyCommandError(f"{_name(i)} can move only {span} (keys keep their order)")
        segs = list(kf.segments)
        segs[i - 1] = replace(segs[i - 1], settings=_with_frames(
            segs[i - 1].settings, frame - lo, f"{_name(i - 1)} → {_name(i)}"))
        if hi is not None:
            segs[i] = replace(segs[i], settings=_with_frames(
                segs[i].settings, hi - frame, f"{_name(i)} → {_name((i + 1) % kf.count)}"))
        super().__init__(document, replace(kf, segments=tuple(segs)),
                         f"Move key {i + 1} to frame {frame}")
        self.key_index = i

    def id(self) -> int:
        return -1


class ReorderKeysCommand(_KeyframesCommand):
    """Put the keys in a new order: ``order[p]`` is the old index of the key at place p.

    The segments stay where they are in time (segment i still runs from the key at place
    i to the next, with its settings); a segment whose keys changed loses its contour
    pairs and pins, which named the old keys' contours.
    """

    def __init__(self, document: Document, order: Sequence[int]) -> None:
        kf = document.keyframes
        order = [int(o) for o in order]
        if sorted(order) != list(range(kf.count)):
            raise KeyCommandError(f"a new order names every key once (0 to {kf.count - 1})")
        keys = tuple(kf.keys[o] for o in order)
        segs = []
        for i, seg in enumerate(kf.segments):
            j = (i + 1) % kf.count
            same = order[i] == i and order[j] == j
            segs.append(seg if same else Segment(seg.settings))
        cur = order.index(document.current_key)
        super().__init__(document, replace(kf, keys=tuple(keys), segments=tuple(segs)),
                         "Reorder keys", current_key=cur)


class SetSegmentCommand(_KeyframesCommand):
    """Replace segment i's record (settings, contour pairs, pins) — "Pair contours",
    "Add pin" … A change of the matching settings is made to every segment."""

    def __init__(self, document: Document, i: int, segment: Segment,
                 text: str | None = None) -> None:
        kf = document.keyframes
        if not 0 <= i < kf.segment_count:
            raise KeyCommandError(f"there is no segment {i + 1}")
        if kf.loop and i == kf.segment_count - 1 and (segment.pairs or segment.pins):
            raise KeyCommandError("the loop's closing segment follows the chain: it takes no "
                                  "contour pairs or pins")
        super().__init__(document, kf.replace_segment(i, segment),
                         text or f"Edit {document.segment_name(i)}")


class SetSegmentSettingsCommand(_KeyframesCommand):
    """Change segment i's settings ("Key 2 → Key 3: set mode to cast"); a stream on the
    same segment and fields merges into one step when ``merge``."""

    def __init__(self, document: Document, i: int, settings: MorphSettings,
                 text: str | None = None, merge: bool = False) -> None:
        kf = document.keyframes
        if not 0 <= i < kf.segment_count:
            raise KeyCommandError(f"there is no segment {i + 1}")
        old = kf.segments[i].settings
        self.segment_index = i
        self.fields = tuple(f for f in settings.__dataclass_fields__
                            if getattr(settings, f) != getattr(old, f))
        self.merge = merge
        new = kf.replace_segment(i, replace(kf.segments[i], settings=settings))
        super().__init__(document, new, text or f"{document.segment_name(i)}: "
                         f"{_settings_text(old, settings, self.fields)}")

    def id(self) -> int:
        return MERGE_SEGMENT_SETTINGS if self.merge else -1

    def mergeWith(self, other: QUndoCommand) -> bool:
        if (not isinstance(other, SetSegmentSettingsCommand) or not other.merge
                or other.segment_index != self.segment_index or other.fields != self.fields):
            return False
        self.new = other.new
        self.setText(other.text())
        return True


class CopySettingsToAllCommand(_KeyframesCommand):
    """Give every segment segment i's settings, each keeping its own length (Q)."""

    def __init__(self, document: Document, i: int) -> None:
        kf = document.keyframes
        if not 0 <= i < kf.segment_count:
            raise KeyCommandError(f"there is no segment {i + 1}")
        base = kf.segments[i].settings
        segs = tuple(replace(s, settings=_with_frames(base, s.settings.frames,
                                                      document.segment_name(j)))
                     for j, s in enumerate(kf.segments))
        super().__init__(document, replace(kf, segments=tuple(segs)),
                         f"Copy {document.segment_name(i)}'s settings to all segments")


class SetLoopCommand(_KeyframesCommand):
    """Close the animation (the last key runs back into key 1 over ``frames`` steps,
    default the last segment's Q, with its settings) or open it again."""

    def __init__(self, document: Document, loop: bool, frames: int | None = None) -> None:
        kf = document.keyframes
        loop = bool(loop)
        if loop == kf.loop:
            raise KeyCommandError("the animation already loops" if loop
                                  else "the animation does not loop")
        if loop:
            base = kf.segments[-1].settings
            q = int(frames) if frames is not None else base.frames
            segs = kf.segments + (Segment(_with_frames(base, q, "the closing segment")),)
            text = "Loop the animation"
        else:
            segs = kf.segments[:-1]
            text = "Stop looping"
        super().__init__(document, replace(kf, segments=tuple(segs), loop=loop), text)


def _touching(kf: Keyframes, i: int) -> list[int]:
    """The segments that start or end at key i."""
    segs = {(i - 1) % kf.count if kf.loop else i - 1, i}
    return sorted(s for s in segs if 0 <= s < kf.segment_count)


class SetKeyCommand(_KeyframesCommand):
    """Replace key i whole — its vertices, contour layout and hole flags ("Add contour",
    "Make contour 2 a hole" …); undo puts back the keys and segments exactly.

    A key whose contours are not the same list of roles as before (a contour added,
    deleted, made a hole or an outer) drops the contour pairs and pins of the segments
    starting and ending at it, which named its old contours; the chain matches those
    segments afresh.
    """

    def __init__(self, document: Document, i: int, key: Key, text: str) -> None:
        kf = document.keyframes
        i = int(i)
        if not 0 <= i < kf.count:
            raise KeyCommandError(f"there is no {_name(i)}")
        try:
            key.shape()
        except core.CurveError as exc:
            raise KeyCommandError(f"{_name(i)}: {exc}") from None
        old = kf.keys[i]
        if key.same(old):
            raise KeyCommandError(f"{text}: nothing would change")
        new = kf.replace_key(i, key)
        if key.holes != old.holes:
            segs = list(new.segments)
            for s in _touching(kf, i):
                segs[s] = Segment(segs[s].settings)
            new = replace(new, segments=tuple(segs))
        super().__init__(document, new, text)
        self.key_index = i

    def redo(self) -> None:
        self.document.focus_key(self.key_index)  # the panes show the key that changes
        super().redo()
