"""The crossing check of matching (docs/math.md §14, "Crossing check").

Every automatic pairing of a segment is checked on its *linear* path: if the pairing the
cost chose (:func:`fdstudio.core.matching.match_contours`) has crossing frames on the
check's grid — ``GRID_FACTOR`` (8) times finer than the segment's frames — the pairings
by place alone and by form alone are tried too, and the one with the fewest crossing
frames is kept (ties: the lower cost; the pairing the cost chose wins its ties, being the
cheapest). Pairs fixed by hand, and the pairs that carry pins, never change.

The comparison is made on each candidate's two-key path: ``K_i → K_{i+1}`` matched as a
pair of shapes on their own (:func:`realise`, which is :func:`fdstudio.core.match_chain`
of those two keys, bit for bit, reusing the polygons of the tracks that do not change).
For a two-key animation that is the segment's path itself; in a longer chain a key's
start vertices follow the key before, so the segment's path differs from it by that
alignment only. Whether the chosen pairing crosses at all is decided on the chain's own
segment, which is already matched: the check costs one run of
:func:`fdstudio.core.crossing.linear_crossings` a segment when nothing crosses.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from typing import Any, NamedTuple

import numpy as np

from .crossing import GRID_FACTOR, frame_crossings, key_contacts, linear_crossings
from .curves import _to_common_n, matched_ends
from .laws import progress
from .matched import choose_matched, interpolate_matched, settings_frames
from .matching import (
    COST_WEIGHTS,
    MatchedPair,
    _assign_pins,
    _offsets,
    budget,
    match_contours,
    matching_place,
)
from .modes import mode_spec
from .pairing import UNPAIRED, form_distance
from .phase import default_phases
from .pins import pin_resample
from .shape import Shape

__all__ = ["CHECK_FRAMES", "MatchRules", "check_grid", "segment_frames", "crossing_frames",
           "path_crossing_frames", "realise", "check_chain"]

#: The frames of a segment whose frame count the caller does not give (the check's grid
#: is then 8 × 24 = 192 steps).
CHECK_FRAMES = 24
#: Keys of at most this many contours each: the other pairings (by place, by form) are
#: found before the path is counted, and a segment where both are the chosen one is not
#: counted at all (its count costs minutes on a 65,536-vertex outline; those assignments
#: cost microseconds).
FEW_CONTOURS = 8
#: A segment with a contour of more vertices is not checked (docs/math.md §14): the swept
#: edges of a huge outline can make the count quadratic (minutes for a 65,536-vertex
#: outline with one vertex dragged out); the cost's pairing stands.
CHECK_MAX_VERTICES = 16_384

Pair = tuple[int | None, int | None]


class MatchRules(NamedTuple):
    """How a chain matches its keys (the options of :func:`fdstudio.core.match_chain`)."""

    total_points: int | None
    method: str
    align: bool
    orient: bool
    minimum: int


def check_grid(frames: int | None = None) -> np.ndarray:
    """The check's in-betweens ``s = k / (8·Q)``, k = 1 … 8Q − 1 (Q = ``frames``, or
    :data:`CHECK_FRAMES` when not given)."""
    q = CHECK_FRAMES if frames is None else max(int(frames), 1)
    g = GRID_FACTOR * q
    return np.arange(1, g) / g


def segment_frames(key_frames) -> list[int] | None:
    """Each segment's frame count from key frames ``f_0 < f_1 < …`` (None where they are
    not whole numbers that increase: the caller refuses them)."""
    try:
        f = [int(x) for x in key_frames]
    except (TypeError, ValueError):
        return None
    q = [b - a for a, b in zip(f, f[1:], strict=False)]
    return q if all(x >= 1 for x in q) else None


def crossing_frames(pair: MatchedPair, frames: int | None = None, stop: int | None = None,
                    unit: bool = True) -> int:
    """Crossing frames of the linear path of a matched pair on the check's grid
    (:func:`check_grid`); contours that meet in a key do not count as crossing each
    other. With ``unit`` (the default), the path is that of the two ends in *box units*
    — each end carried by the similarity that takes its bounding box to the one centred
    at 0 with its larger side 1 — as the crossing check measures it: the same for either
    key translated or scaled; without, the ends as they are. With ``stop``, counting ends
    once more than ``stop`` are found.
    """
    return _count(pair, check_grid(frames), stop, unit)


def _finer(options: dict, mode: str, frames: int, factor: int) -> dict:
    """A mode's options on a grid ``factor`` times finer: its casting phases scaled."""
    out = dict(options)
    if "frame_nu" in out:
        raise ValueError("frame_nu sets ν frame by frame: a finer grid has no such frames")
    if "phases" in mode_spec(mode).params:
        phases = out.get("phases") or default_phases(frames)
        out["phases"] = tuple(factor * int(p) for p in phases)
    return out


def path_crossing_frames(matched: MatchedPair, frames: int, mode: str = "linear",
                         factor: int = GRID_FACTOR, **options) -> np.ndarray:
    """Crossing frames of a segment's path on a grid ``factor`` times finer than its
    frames (docs/math.md §14): the path recomputed at ``factor·Q`` steps with the same
    mode and law (casting's phases scaled with it; ``auto``: the settings each pair
    chose at Q), each in-between tested as :func:`fdstudio.core.crossing.frame_crossings`
    does, contours that meet in a key not counting as crossing each other. A linear
    path (translation by the law) is not computed: its crossings are found in ``s``
    (:func:`fdstudio.core.crossing.linear_crossings`).

    Returns
    -------
    bool array (factor·Q + 1,): the fine frames that cross (the two keys: False).
    ``.sum()`` is the number of crossing frames.
    """
    q = int(frames)
    if q < 1:
        raise ValueError("Q (frames) must be at least 1")
    factor = int(factor)
    if factor < 1:
        raise ValueError("the grid factor must be a whole number >= 1")
    g = factor * q
    out = np.zeros(g + 1, dtype=bool)
    exempt = key_contacts(matched.start, matched.end, matched.offsets)
    if g < 2:
        return out
    linear_opts = {"law", "ratio", "points", "translation"}
    if mode == "linear" and set(options) <= linear_opts and \
            options.get("translation", "law") == "law":
        interpolate_matched(matched, q, mode, **options)  # the same refusals as the frames
        s = progress(g, options.get("law", "uniform"), options.get("ratio", 3.0),
                     options.get("points"))
        out[1:-1] = linear_crossings(matched.start, matched.end, matched.offsets, s[1:-1],
                                     exempt)
        return out
    if mode == "auto":
        chosen = choose_matched(matched, q, **options)[1]
        # its settings' own path (holes riding with their outer where auto chose that),
        # without the clock and the area ramp, which re-time and rescale it (§20, §22)
        fine = settings_frames(matched, g, [
            _finer({k: v for k, v in c.items() if k not in ("pacing", "area")},
                   str(c["mode"]), q, factor) for c in chosen])
    else:
        fine = interpolate_matched(matched, g, mode, **_finer(options, mode, q, factor)).frames
    out[1:-1] = frame_crossings(fine[1:-1], matched.offsets, exempt)
    return out


def _unit(z: np.ndarray) -> np.ndarray:
    """``z`` in the units of its own bounding box (centred at 0, larger side 1)."""
    x0, x1 = float(z.real.min()), float(z.real.max())
    y0, y1 = float(z.imag.min()), float(z.imag.max())
    size = max(x1 - x0, y1 - y0)
    return (z - complex(0.5 * (x0 + x1), 0.5 * (y0 + y1))) / (size if size > 0 else 1.0)


def _count(pair: MatchedPair, s: np.ndarray, stop: int | None = None,
           unit: bool = False) -> int:
    z0, z1 = pair.start, pair.end
    if unit:
        z0, z1 = _unit(z0), _unit(z1)
    exempt = key_contacts(z0, z1, pair.offsets)
    return int(linear_crossings(z0, z1, pair.offsets, s, exempt, stop).sum())


def _canonical(pairs) -> list[Pair]:
    """A pairing in the order :func:`match_contours` gives it (and a chain's tracks
    follow): the start contours in order, then the end contours without a partner."""
    pairs = [(a, b) for a, b in pairs if a is not None or b is not None]
    firsts = sorted((p for p in pairs if p[0] is not None), key=lambda p: p[0])
    rest = sorted((p for p in pairs if p[0] is None), key=lambda p: p[1])
    return firsts + rest


def realise(a: Shape, b: Shape, pairs: Sequence[Pair], rules: MatchRules,
            contour_a: Callable[[int], np.ndarray] | None = None,
            contour_b: Callable[[int], np.ndarray] | None = None,
            pins: Sequence | None = None,
            reference: MatchedPair | None = None) -> MatchedPair:
    """The matched pair of two keys with the given pairing, as
    ``match_chain([a, b], pairs=[pairs], pins=[pins], …).pair(0)`` gives it.

    ``contour_a`` / ``contour_b`` give contour c of each key as the chain starts from it
    (as drawn, or in normal form: the default). A track of ``reference`` (a realisation
    of the same two keys) with the same two contours and vertex count is taken from it.
    """
    pairs = _canonical(pairs)
    ca = contour_a or (lambda c: a.contours[c])
    cb = contour_b or (lambda c: b.contours[c])
    if rules.total_points is None:
        ns = [max(a.contours[i].size if i is not None else 0,
                  b.contours[j].size if j is not None else 0) for i, j in pairs]
    else:
        pa, pb = a.perimeters, b.perimeters
        pa, pb = pa / pa.sum(), pb / pb.sum()
        share = np.array([(pa[i] if i is not None else 0.0) + (pb[j] if j is not None else 0.0)
                          for i, j in pairs])
        ns = [int(n) for n in budget(share / 2, rules.total_points, rules.minimum)]
    known: dict[tuple[Pair, int], tuple[np.ndarray, np.ndarray]] = {}
    if reference is not None:
        for (i, j), z0, zq in zip(reference.pairs, reference.z0, reference.zq, strict=True):
            if i is not None and j is not None:
                known[((i, j), z0.size)] = (z0, zq)
    pin_map = _assign_pins(a, pairs, pins) if pins else {}
    partner_a = {i: j for i, j in pairs if i is not None}
    partner_b = {j: i for i, j in pairs if j is not None}
    pa_par, pb_par = a.parents(), b.parents()
    z0s: list[np.ndarray | None] = [None] * len(pairs)
    zqs: list[np.ndarray | None] = [None] * len(pairs)
    aligned: list[tuple[int, np.ndarray, np.ndarray]] = []  # (track, start, end contour)
    for t, ((i, j), n) in enumerate(zip(pairs, ns, strict=True)):
        if i is not None and j is not None:
            hit = known.get(((i, j), n))
            if hit is not None:
                z0s[t], zqs[t] = hit
            elif t in pin_map:
                z0s[t], zqs[t] = pin_resample(ca(i), cb(j), n, pin_map[t])
            else:
                z0s[t] = start = _to_common_n(ca(i), n, rules.method)
                aligned.append((t, start, cb(j)))
        elif j is None:
            assert i is not None
            z0s[t] = _to_common_n(ca(i), n, rules.method)
            parent = pa_par[i]
            place = matching_place(a, i, b, None if parent is None else partner_a.get(parent))
            zqs[t] = np.full(n, place)
        else:
            zqs[t] = _to_common_n(cb(j), n, rules.method)
            parent = pb_par[j]
            place = matching_place(b, j, a, None if parent is None else partner_b.get(parent))
            z0s[t] = np.full(n, place)
    if aligned:
        ends = matched_ends([r for _, r, _ in aligned], [z for _, _, z in aligned],
                            [ns[t] for t, _, _ in aligned], rules.method,
                            align_start=rules.align, match_orientation=rules.orient)
        for (t, _, _), end in zip(aligned, ends, strict=True):
            zqs[t] = end
    holes = tuple(a.holes[i] if i is not None else b.holes[j] for i, j in pairs)  # type: ignore[index]
    return MatchedPair(tuple(z0s), tuple(zqs), tuple(pairs), _offsets(ns),  # type: ignore[arg-type]
                       holes)


def _pairing_cost(a: Shape, b: Shape, pairs: Sequence[Pair]) -> float:
    """The total cost of a pairing (docs/math.md §14): its pairs' costs plus U for every
    contour left without a partner."""
    both = [(i, j) for i, j in pairs if i is not None and j is not None]
    single = sum(1 for i, j in pairs if i is None or j is None)
    total = UNPAIRED * single
    if both:
        ia = np.array([i for i, _ in both], dtype=np.int64)
        ib = np.array([j for _, j in both], dtype=np.int64)
        fa, fb = a._features(), b._features()
        wp, ws, wf = COST_WEIGHTS["cost"]
        with np.errstate(divide="ignore", invalid="ignore"):
            ratio = np.abs(np.log(fa.areas[ia]) - np.log(fb.areas[ib]))
        size = np.minimum(np.nan_to_num(ratio, nan=0.0), np.log(4.0)) / np.log(4.0)
        cost = (wp * np.abs(fa.places[ia] - fb.places[ib]) + ws * size
                + wf * form_distance(fa.forms, fb.forms, ia, ib))
        total += float(cost.sum())
    return total


def _best(a: Shape, b: Shape, chosen: list[Pair], reference: MatchedPair | None,
          fixed: list[Pair], s: np.ndarray, rules: MatchRules, contour_a, contour_b,
          pins) -> list[Pair] | None:
    """Among the chosen pairing (whose path crosses) and the pairings by place alone and
    by form alone, the one with the fewest crossing frames (ties: the lower cost); None
    when that is the chosen one. ``reference``: the chosen pairing's two-key path where
    it is at hand (realised here only if its count is needed).

    Place alone is tried first; when it leaves no crossing frame, nothing can have
    fewer and form alone is not tried (it could only tie, winning at a lower cost: the
    form-only assignment is the costly one on large shapes, so it is left out then).
    """
    chosen = _canonical(chosen)
    cands: list[list[Pair]] = [chosen]
    counts: list[int | None] = [None]  # None: more than the bound at the time
    bound = s.size  # no candidate has more crossing frames than the grid has frames
    for by in ("place", "form"):
        if by == "form" and 0 in counts:
            break
        alt = _canonical(match_contours(a, b, fixed or None, by=by))
        if any(alt == c for c in cands):
            continue
        path = realise(a, b, alt, rules, contour_a, contour_b, pins, reference)
        reference = reference or path  # its tracks serve the next realisation too
        n = _count(path, s, bound, True)
        cands.append(alt)
        counts.append(n if n <= bound else None)
        bound = min(bound, n)
    if len(cands) == 1:
        return None
    if bound > 0:  # the chosen one crosses: with no frame at all it is beaten already
        if reference is None or reference.pairs != tuple(chosen):
            reference = realise(a, b, chosen, rules, contour_a, contour_b, pins, reference)
        n = _count(reference, s, bound, True)
        counts[0] = n if n <= bound else None
        bound = min(bound, n)
    tied = [k for k, n in enumerate(counts) if n == bound]
    if 0 in tied:
        return None  # the cheapest of all wins its ties
    if len(tied) > 1:
        costs = {k: _pairing_cost(a, b, cands[k]) for k in tied}
        return cands[min(tied, key=lambda k: (costs[k], k))]
    return cands[tied[0]]


def check_chain(chain: Any, pairs: Sequence, pins: Sequence, frames: Sequence[int] | None,
                rules: MatchRules, rebuild: Callable[[list], Any]) -> Any:
    """The crossing check of every segment of a matched chain (its loop's closing
    segment excepted: its pairing follows the chain).

    Parameters
    ----------
    chain : the :class:`fdstudio.core.MatchedChain` matched by cost.
    pairs, pins : per segment, the pairs fixed by hand and the pins (a segment whose
        pins are given per pair index, a mapping, is not checked: the indices name the
        pairs as matched).
    frames : per segment, its frame count Q (the grid is 8·Q), or None (Q = 24).
    rules : the chain's matching options.
    rebuild : ``rebuild(pairs)`` matches the chain again with these pairs per segment.

    Returns the chain, matched again (once) where a segment's pairing changed. Each
    segment is decided on the chain as the cost matched it: a change in one segment
    does not feed the check of the next (their two-key paths do not depend on each
    other; only whether the chosen pairing crosses at all is read on the chain).
    """
    keys = chain.keys
    new = list(pairs)
    for i in range(len(keys) - 1):
        seg_pins = pins[i] if i < len(pins) else None
        if isinstance(seg_pins, Mapping):
            continue
        a, b = keys[i], keys[i + 1]
        if len(a) == 1 and len(b) == 1:
            continue  # one contour each: there is no other pairing to try (nor to count)
        if max(max(len(z) for z in k.contours) for k in (a, b)) > CHECK_MAX_VERTICES:
            continue  # too large to count in time: the cost's pairing stands
        current = chain.pair(i)
        chosen = _canonical(current.pairs)
        fixed = [tuple(p) for p in (pairs[i] or [])]
        if seg_pins:
            pinned = _assign_pins(a, chosen, seg_pins)
            fixed += [chosen[t] for t in sorted(pinned) if chosen[t] not in fixed]
        if max(len(a), len(b)) <= FEW_CONTOURS and all(
                _canonical(match_contours(a, b, fixed or None, by=by)) == chosen
                for by in ("place", "form")):
            continue  # no other pairing to try: nothing to count (cheap to know here)
        s = check_grid(None if frames is None or i >= len(frames) else frames[i])
        if _count(current, s, 0, True) == 0:
            continue

        def contour_a(c, k=i, ch=chain):
            return ch.contour(k, c)

        def contour_b(c, k=i + 1, ch=chain):
            return ch.contour(k, c)

        # a two-key chain's segment is its two-key path; a longer chain's is realised
        # only if needed
        reference = current if len(keys) == 2 else None
        winner = _best(a, b, chosen, reference, fixed, s, rules, contour_a, contour_b,
                       seg_pins)
        if winner is not None:
            new[i] = winner
    if new == list(pairs):
        return chain
    # every segment decided on the chain as matched by cost, then matched again once,
    # each segment's pairing given (those the cost chose too: nothing is matched twice)
    for i in range(len(keys) - 1):
        if new[i] is pairs[i]:
            new[i] = [p for p in _canonical(chain.pair(i).pairs)]
    return rebuild(new)
