"""What the pairing view shows of a segment, and its edits as ready-to-push commands.

No widgets here: :func:`layout` reads the Document's current segment (its two keys'
contours, which contour pairs with which — docs/math.md §14 — and its pins, §16), and each
edit (:func:`pair_contours`, :func:`unpair_contour`, :func:`reset_pairs`,
:func:`add_pin`, :func:`move_pin`, :func:`delete_pin`, :func:`clear_pins`) returns one
:class:`~fdstudio.model.key_commands.SetSegmentCommand` for the undo stack, or raises
:class:`PairingError` with one sentence for the user. An edit is checked by matching the
whole chain as it would be (:func:`fdstudio.core.animation.animation_chain`, the Document's
own path): what the core refuses (crossed pins, two pins at one point, a pin on a
contour without a partner) is refused here, before anything changes.

A pin belongs to the contour pair whose start contour passes nearest its first point
(as :func:`fdstudio.core.match_shapes` assigns a flat list); pins are lettered a, b, c …
in the order of the segment's list, the same letter on both shapes.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

from fdstudio import core
from fdstudio.core.animation import animation_chain
from fdstudio.core.pins import snap
from fdstudio.model.key_commands import KeyCommandError, SetSegmentCommand
from fdstudio.model.keyframes import Segment

__all__ = [
    "PairingError",
    "Pin",
    "SegmentLayout",
    "layout",
    "pin_letter",
    "pair_contours",
    "unpair_contour",
    "reset_pairs",
    "add_pin",
    "move_pin",
    "delete_pin",
    "clear_pins",
]

Pair = tuple[int | None, int | None]


class PairingError(ValueError):
    """An edit of the pairs or pins that cannot be made; the message is for the user."""


def pin_letter(k: int) -> str:
    """a, b, … z, then a2, b2, … (Flash's shape hints are lettered the same way)."""
    return chr(ord("a") + k % 26) + (str(k // 26 + 1) if k >= 26 else "")


@dataclass(frozen=True)
class Pin:
    """Pin ``index`` of the segment: a point on the start outline and one on the end."""

    index: int
    a: complex
    b: complex
    start_contour: int | None  # the start contour it belongs to (None: no pair holds it)

    @property
    def letter(self) -> str:
        return pin_letter(self.index)


@dataclass(frozen=True)
class SegmentLayout:
    """One segment as the pairing view draws it.

    Attributes
    ----------
    segment, name : the segment index and its name ("Key 1 → Key 2").
    start_key, end_key : the key indices of its two ends.
    start, end : each key's contours (complex arrays, in the key's own coordinates).
    start_holes, end_holes : hole flags of each.
    pairs : the contour pairs as matched, ``(i or None, j or None)`` (a contour without a
        partner grows from or shrinks to a point).
    fixed : the pairs the user fixed (the segment's record).
    places : for an unmatched contour, keyed ``("start", i)`` / ``("end", j)``, the point
        of the other key it shrinks to or grows from.
    pins : the segment's pins.
    start_parents, end_parents : each contour's innermost containing contour (or None).
    editable : False for the closing segment of a loop (it follows the chain).
    """

    segment: int
    name: str
    start_key: int
    end_key: int
    start: tuple[np.ndarray, ...]
    end: tuple[np.ndarray, ...]
    start_holes: tuple[bool, ...]
    end_holes: tuple[bool, ...]
    pairs: tuple[Pair, ...]
    fixed: tuple[Pair, ...]
    places: dict[tuple[str, int], complex]
    pins: tuple[Pin, ...]
    editable: bool
    start_parents: tuple[int | None, ...] = ()
    end_parents: tuple[int | None, ...] = ()

    def partner(self, side: str, c: int) -> int | None:
        """The partner of contour ``c`` of ``side`` ("start" or "end"), or None."""
        for i, j in self.pairs:
            if side == "start" and i == c:
                return j
            if side == "end" and j == c:
                return i
        return None

    def pair_index(self, side: str, c: int) -> int | None:
        """The index in :attr:`pairs` of the pair holding contour ``c`` of ``side``."""
        for t, (i, j) in enumerate(self.pairs):
            if (i if side == "start" else j) == c:
                return t
        return None

    def contours(self, side: str) -> tuple[np.ndarray, ...]:
        return self.start if side == "start" else self.end

    def holes(self, side: str) -> tuple[bool, ...]:
        return self.start_holes if side == "start" else self.end_holes

    def parents(self, side: str) -> tuple[int | None, ...]:
        return self.start_parents if side == "start" else self.end_parents


def _contour_name(side: str, c: int, holes: tuple[bool, ...]) -> str:
    kind = "hole" if holes[c] else "contour"
    return f"{side} {kind} {c + 1}"


def _nearest_contour(contours, candidates, p: complex) -> int | None:
    best, where = np.inf, None
    for c in candidates:
        d = abs(snap(contours[c], p) - p)
        if d < best:
            best, where = d, c
    return where


def _pin_owners(start: tuple[np.ndarray, ...], pairs, pins) -> list[int | None]:
    """Each pin's start contour, as :func:`fdstudio.core.match_shapes` assigns a flat list."""
    cands = [i for i, _j in pairs if i is not None]
    return [_nearest_contour(start, cands, complex(*a)) for a, _b in pins]


def layout(document) -> SegmentLayout:
    """The Document's current segment as the pairing view draws it."""
    seg_i = document.current_segment
    kf = document.keyframes
    a_key, b_key = seg_i, (seg_i + 1) % kf.count
    sa, sb = document.key_shape(a_key), document.key_shape(b_key)
    seg = document.segment(seg_i)
    chain = document.key_chain()
    places: dict[tuple[str, int], complex] = {}
    pair = chain.chain.pair(seg_i)
    pairs: list[Pair] = []
    for t, (i, j) in enumerate(pair.pairs):
        if i is None and j is None:
            continue  # a track absent from both keys of this segment
        pairs.append((i, j))
        if j is None:
            places[("start", i)] = complex(pair.zq[t][0])
        elif i is None:
            places[("end", j)] = complex(pair.z0[t][0])
    owners = _pin_owners(sa.contours, pairs, seg.pins)
    pins = tuple(Pin(k, complex(*a), complex(*b), owners[k])
                 for k, (a, b) in enumerate(seg.pins))
    editable = not (kf.loop and seg_i == kf.segment_count - 1)
    return SegmentLayout(seg_i, document.segment_name(seg_i), a_key, b_key, sa.contours,
                         sb.contours, sa.holes, sb.holes, tuple(pairs), tuple(seg.pairs),
                         places, pins, editable, sa.parents(), sb.parents())


# -- edits --------------------------------------------------------------------------------


def _command(document, segment: Segment, text: str) -> SetSegmentCommand:
    """``segment`` as the current segment's record, checked by matching the chain."""
    i = document.current_segment
    kf = document.keyframes
    if kf.loop and i == kf.segment_count - 1:
        raise PairingError("the loop's closing segment follows the chain: its pairs and "
                           "pins are those of the other segments")
    new = kf.replace_segment(i, segment)
    try:
        animation_chain([k.shape() for k in new.keys], new.key_frames(),
                        [s.settings for s in new.segments], new.loop,
                        [s.pairs for s in new.segments], [s.pins for s in new.segments])
    except ValueError as exc:
        raise PairingError(str(exc)) from None
    try:
        return SetSegmentCommand(document, i, segment, text)
    except KeyCommandError as exc:
        raise PairingError(str(exc)) from None


def _editable(lay: SegmentLayout) -> None:
    if not lay.editable:
        raise PairingError("the loop's closing segment follows the chain: its pairs and "
                           "pins are those of the other segments")


def _kept_pins(document, lay: SegmentLayout, pairs: tuple[Pair, ...]) -> tuple[tuple, list]:
    """The pins that keep their meaning under the new user pairs (their start contour has
    the same partner as before), and the letters of those dropped."""
    new_match = core.match_contours(document.key_shape(lay.start_key),
                                    document.key_shape(lay.end_key), list(pairs))
    new_partner = {i: j for i, j in new_match if i is not None}
    seg = document.segment(lay.segment)
    kept, dropped = [], []
    for pin, raw in zip(lay.pins, seg.pins, strict=True):
        c = pin.start_contour
        if c is not None and new_partner.get(c) is not None and \
                new_partner.get(c) == lay.partner("start", c):
            kept.append(raw)
        else:
            dropped.append(pin.letter)
    return tuple(kept), dropped


def _dropped_text(dropped: list) -> str:
    if not dropped:
        return ""
    return f" (pin{'s' if len(dropped) > 1 else ''} {', '.join(dropped)} removed)"


def _with_pairs(document, lay: SegmentLayout, pairs: tuple[Pair, ...], text: str
                ) -> SetSegmentCommand:
    pins, dropped = _kept_pins(document, lay, pairs)
    seg = replace(document.segment(lay.segment), pairs=pairs, pins=pins)
    return _command(document, seg, f"{lay.name}: {text}{_dropped_text(dropped)}")


def pair_contours(document, i: int, j: int) -> SetSegmentCommand:
    """Pair start contour ``i`` with end contour ``j`` (outers with outers, holes with
    holes); each one's former partner is matched again automatically."""
    lay = layout(document)
    _editable(lay)
    if not (0 <= i < len(lay.start) and 0 <= j < len(lay.end)):
        raise PairingError("there is no such contour")
    if lay.start_holes[i] != lay.end_holes[j]:
        a = _contour_name("start", i, lay.start_holes)
        b = _contour_name("end", j, lay.end_holes)
        raise PairingError(f"cannot pair the {a} with the {b}: holes pair with holes, "
                           "outer contours with outer contours")
    if lay.partner("start", i) == j:
        raise PairingError(f"start contour {i + 1} and end contour {j + 1} are partners "
                           "already")
    pairs = tuple(p for p in lay.fixed if p[0] != i and p[1] != j) + ((i, j),)
    return _with_pairs(document, lay, pairs, f"pair start contour {i + 1} with end contour {j + 1}")


def unpair_contour(document, side: str, c: int) -> SetSegmentCommand:
    """Leave contour ``c`` of ``side`` without a partner: it shrinks to (start) or grows
    from (end) a point."""
    lay = layout(document)
    _editable(lay)
    if side not in ("start", "end") or not 0 <= c < len(lay.contours(side)):
        raise PairingError("there is no such contour")
    if lay.partner(side, c) is None:
        raise PairingError(f"{side} contour {c + 1} has no partner already")
    k = 0 if side == "start" else 1
    pairs = tuple(p for p in lay.fixed if p[k] != c)
    pairs += ((c, None),) if side == "start" else ((None, c),)
    return _with_pairs(document, lay, pairs, f"unpair {side} contour {c + 1}")


def reset_pairs(document) -> SetSegmentCommand:
    """Forget the pairs the user fixed: every contour matched automatically again."""
    lay = layout(document)
    _editable(lay)
    if not lay.fixed:
        raise PairingError("the contours are paired automatically already")
    return _with_pairs(document, lay, (), "automatic pairs")


def _point(z: complex) -> tuple[float, float]:
    return (float(z.real), float(z.imag))


def add_pin(document, a: complex, b: complex) -> SetSegmentCommand:
    """A new pin from point ``a`` of the start key's outline to ``b`` of the end key's
    (both in their key's coordinates; the view snaps them on the outlines)."""
    lay = layout(document)
    _editable(lay)
    seg = document.segment(lay.segment)
    pins = seg.pins + ((_point(a), _point(b)),)
    letter = pin_letter(len(seg.pins))
    return _command(document, replace(seg, pins=pins), f"{lay.name}: add pin {letter}")


def move_pin(document, k: int, a: complex | None = None, b: complex | None = None
             ) -> SetSegmentCommand:
    """Move pin ``k``'s start point to ``a`` and/or its end point to ``b``."""
    lay = layout(document)
    _editable(lay)
    seg = document.segment(lay.segment)
    if not 0 <= k < len(seg.pins):
        raise PairingError(f"there is no pin {pin_letter(k)}")
    pa, pb = seg.pins[k]
    new = (_point(a) if a is not None else pa, _point(b) if b is not None else pb)
    if new == seg.pins[k]:
        raise PairingError(f"pin {pin_letter(k)} is there already")
    pins = seg.pins[:k] + (new,) + seg.pins[k + 1:]
    return _command(document, replace(seg, pins=pins), f"{lay.name}: move pin {pin_letter(k)}")


def delete_pin(document, k: int) -> SetSegmentCommand:
    """Delete pin ``k`` (the later pins take the letters before them)."""
    lay = layout(document)
    _editable(lay)
    seg = document.segment(lay.segment)
    if not 0 <= k < len(seg.pins):
        raise PairingError(f"there is no pin {pin_letter(k)}")
    pins = seg.pins[:k] + seg.pins[k + 1:]
    return _command(document, replace(seg, pins=pins),
                    f"{lay.name}: delete pin {pin_letter(k)}")


def clear_pins(document) -> SetSegmentCommand:
    """Delete every pin of the segment."""
    lay = layout(document)
    _editable(lay)
    seg = document.segment(lay.segment)
    if not seg.pins:
        raise PairingError("this segment has no pins")
    return _command(document, replace(seg, pins=()), f"{lay.name}: delete every pin")
