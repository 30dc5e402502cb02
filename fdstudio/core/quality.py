"""Quality curves along a morph: area, perimeter, self-intersections, progress (numpy only).

No morphing tool shows these; the timeline plots them per frame and flags the frames
that cross themselves. Everything works on a sequence ``frames`` of shape (F, N)
(complex vertices, one closed polygon a row) and is vectorised over frames where the
maths allows; :func:`self_intersections` is an x-sweep over segment bounding boxes, so
a smooth 4096-vertex frame costs a few milliseconds, not the N² of testing every pair.

:func:`sequence_score` rates a whole sequence in one number set (crossing frames, total
crossings, area deviation, smoothness) — what ``auto`` ranks candidates by. It takes a
compound layout too: ``offsets`` splits the N columns into contours, and crossings
between contours count.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np
import shapely

from . import valid
from .pacing import step_share, visual_steps

__all__ = [
    "FrameQuality",
    "areas",
    "perimeters",
    "self_intersections",
    "self_intersection_counts",
    "progress_distances",
    "step_distances",
    "frame_quality",
    "largest_share",
    "measure_visual",
    "SequenceScore",
    "crossing_counts",
    "sequence_score",
]

#: Candidate segment pairs tested at once (bounds memory: ~80 bytes a pair).
_CHUNK = 1 << 21
#: Frames processed at once by the vectorised per-frame measures.
_FRAME_CHUNK = 64
#: Edges of one sweep of :func:`crossing_counts`: small frames are grouped up to this many.
_GROUP_EDGES = 4096


def _frames(frames) -> np.ndarray:
    """Frames as a complex (F, N) array, checked once (docs/math.md §1): finite, within
    ``MAX_FRAME_COORDINATE`` (every frame the engine makes)."""
    if isinstance(frames, _Checked):
        return frames.z
    z = valid.frame_coordinates("frames", frames)
    if z.ndim == 1:
        z = z[None, :]
    if z.ndim != 2:
        raise ValueError(f"frames must be (F, N) complex, got shape {z.shape}")
    return z


class _Checked:
    """Frames :func:`_frames` has already checked, passed on to the measures one call
    runs (:func:`frame_quality`) so 1 GiB of frames is read once, not once a measure."""

    __slots__ = ("z",)

    def __init__(self, z: np.ndarray) -> None:
        self.z = z


def _by_chunks(z: np.ndarray, fn) -> np.ndarray:
    out = np.empty(z.shape[0], dtype=float)
    for a in range(0, z.shape[0], _FRAME_CHUNK):
        out[a : a + _FRAME_CHUNK] = fn(z[a : a + _FRAME_CHUNK])
    return out


def areas(frames) -> np.ndarray:
    """Signed area of each frame (shoelace; positive counter-clockwise), shape (F,)."""
    z = _frames(frames)
    return _by_chunks(z, lambda c: 0.5 * np.imag(np.conj(c) * np.roll(c, -1, axis=1)).sum(axis=1))


def perimeters(frames) -> np.ndarray:
    """Length of each closed polygon, shape (F,)."""
    z = _frames(frames)
    return _by_chunks(z, lambda c: np.abs(np.roll(c, -1, axis=1) - c).sum(axis=1))


def _cross(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    return a.real * b.imag - a.imag * b.real


def self_intersections(z) -> int:
    """Number of crossings of a closed polygon with itself.

    Each pair of non-adjacent edges that meet counts once (a figure-eight has 1, the
    star polygon {5/2} has 5, a convex polygon 0). Edges are half-open, ``[z_i, z_{i+1})``,
    so a crossing exactly at a vertex is counted once, not twice; collinear overlaps
    are not counted.

    Candidate pairs come from a sweep along x: with edges sorted by their smallest x,
    edge p can only meet the edges after it whose smallest x does not pass p's largest
    x (one ``searchsorted``); those are then filtered by y-overlap and tested exactly
    (:func:`crossing_counts` of one frame).
    """
    z = valid.frame_coordinates("z", z).ravel()
    if z.size < 4:
        return 0
    return int(crossing_counts(_Checked(z[None, :]))[0])


def self_intersection_counts(frames, stride: int = 1) -> np.ndarray:
    """:func:`self_intersections` of every ``stride``-th frame, shape (F,).

    Frames skipped by ``stride`` are −1 (not computed); the first and last frames are
    always computed.
    """
    z = _frames(frames)
    stride = valid.count("stride", stride)
    f = z.shape[0]
    out = np.full(f, -1, dtype=np.int64)
    if f == 0:
        return out
    idx = np.array(sorted(set(range(0, f, max(stride, 1))) | {f - 1}))
    if z.shape[1] < 4:
        out[idx] = 0
        return out
    out[idx] = crossing_counts(_Checked(z[idx]))
    return out


def _variance_distance(dz: np.ndarray) -> np.ndarray:
    # d(c, c') over k ≠ 0 = (1/N) Σ|z − z'|² − |c(0) − c'(0)|² (Parseval, docs/math.md §3):
    # the variance of the vertex differences, no FFT needed
    return np.mean(np.abs(dz) ** 2, axis=1) - np.abs(np.mean(dz, axis=1)) ** 2


def progress_distances(frames) -> tuple[np.ndarray, np.ndarray, float]:
    """``d(c_0, c_q)``, ``d(c_q, c_Q)`` for every frame, and ``D = d(c_0, c_Q)`` (k ≠ 0).

    For HFS with the complex α these are exactly ``S(q)`` and ``D − S(q)`` (docs/math.md §7).
    """
    z = _frames(frames)
    first, last = z[0], z[-1]
    d0 = _by_chunks(z, lambda c: _variance_distance(c - first[None, :]))
    d1 = _by_chunks(z, lambda c: _variance_distance(c - last[None, :]))
    total = float(_variance_distance((last - first)[None, :])[0])
    return np.maximum(d0, 0.0), np.maximum(d1, 0.0), max(total, 0.0)


def step_distances(frames) -> np.ndarray:
    """The per-frame step ``d(c_{q−1}, c_q)`` for q = 1 … Q, shape (F − 1,)."""
    z = _frames(frames)
    if z.shape[0] < 2:
        return np.zeros(0)
    out = np.empty(z.shape[0] - 1)
    for a in range(0, out.size, _FRAME_CHUNK):
        b = min(a + _FRAME_CHUNK, out.size)
        out[a:b] = _variance_distance(z[a + 1 : b + 1] - z[a:b])
    return np.maximum(out, 0.0)


class FrameQuality(NamedTuple):
    """Per-frame measures of a sequence (all arrays of length F, ``step`` of F − 1).

    ``visual_step`` (F − 1, or None when not measured) is the visual change of each step,
    the area of the symmetric difference of the filled regions in box units
    (:func:`fdstudio.core.pacing.visual_steps`, docs/math.md §20); :meth:`largest_share`
    the largest of them as a share of the whole change.
    """

    area: np.ndarray
    perimeter: np.ndarray
    crossings: np.ndarray
    from_start: np.ndarray
    to_end: np.ndarray
    total: float
    step: np.ndarray
    visual_step: np.ndarray | None = None

    def largest_share(self) -> float | None:
        """The largest visual step over the whole change (1/Q: even; None: not measured)."""
        return largest_share(self.visual_step)


def largest_share(visual_step: np.ndarray | None) -> float | None:
    """The quality figure of docs/math.md §20: the largest of the visual steps as a share
    of their sum (:func:`fdstudio.core.pacing.step_share`); None when they were not
    measured (or there is no step)."""
    if visual_step is None or np.size(visual_step) == 0:
        return None
    return step_share(visual_step)


def measure_visual(frames, offsets=None, holes=None) -> np.ndarray:
    """The visual step of every frame (:func:`fdstudio.core.pacing.visual_steps`) — what
    the quality figures of both layouts take as ``visual_step``. Without ``holes``, a
    contour of several is a hole where it runs clockwise in frame 0 (the normal form of
    docs/math.md §14); one contour is an outer whichever way it runs."""
    z = _frames(frames)
    if holes is None and offsets is not None and np.size(offsets) > 2:
        o = np.asarray(offsets, dtype=np.int64)
        first = z[0]
        holes = tuple(bool(areas(first[o[j]:o[j + 1]])[0] < 0) for j in range(o.size - 1))
    return visual_steps(z, offsets, holes)


def frame_quality(frames, crossings: bool = True, stride: int = 1,
                  visual: bool = False) -> FrameQuality:
    """Everything the timeline plots, in one call (``crossings=False`` leaves them −1;
    ``visual=True`` measures the visual steps too, :func:`measure_visual`)."""
    z = _frames(frames)
    stride = valid.count("stride", stride)
    checked = _Checked(z)
    d0, d1, total = progress_distances(checked)
    cross = (
        self_intersection_counts(checked, stride)
        if crossings
        else np.full(z.shape[0], -1, dtype=np.int64)
    )
    seen = measure_visual(z) if visual else None
    return FrameQuality(areas(checked), perimeters(checked), cross, d0, d1, total,
                        step_distances(checked), seen)


# --------------------------------------------------------------------- whole sequences


def _layout(n: int, offsets) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """(offsets, next vertex, contour of each vertex, contour length of each vertex)."""
    if offsets is None:
        off = np.array([0, n], dtype=np.int64)
    else:
        raw = np.asarray(offsets)
        if raw.ndim != 1 or raw.size < 2 or not np.issubdtype(raw.dtype, np.integer):
            raise ValueError("offsets must be a 1-D array of whole numbers [0, …, N]")
        off = raw.astype(np.int64)
        if off[0] != 0 or off[-1] != n or np.any(np.diff(off) < 1):
            raise ValueError(
                f"offsets must rise from 0 to N = {n}, each contour at least one vertex"
            )
    sizes = np.diff(off)
    contour = np.repeat(np.arange(sizes.size), sizes)
    nxt = np.arange(1, n + 1)
    nxt[off[1:] - 1] = off[:-1]
    return off, nxt, contour, sizes[contour]


#: Contours of fewer vertices skip the GEOS prefilter (:func:`_suspect_rows`).
_RING_MIN = 3


def _suspect_parts(z: np.ndarray, off: np.ndarray,
                   skip: frozenset[tuple[int, int]] = frozenset()):
    """Where a crossing may be, part by part: (per contour, the frames GEOS finds it not
    simple; per pair of contours ``(j, k)``, j < k, not in ``skip``, the frames their rings
    meet), (F,) bools each — GEOS (shapely, in C). A proper crossing of two edges is a
    self-intersection of their contour, or a meeting of their two contours, so every
    crossing the exact sweep counts is in one of these parts (they also hold touching and
    overlapping edges, which the sweep then does not count). None where a contour has
    fewer than three vertices."""
    if np.diff(off).min() < _RING_MIN or z.shape[0] == 0:
        return None
    rings = [shapely.linearrings(np.stack((z[:, a:b].real, z[:, a:b].imag), axis=-1))
             for a, b in zip(off[:-1].tolist(), off[1:].tolist(), strict=True)]
    own = [~shapely.is_simple(ring) for ring in rings]
    pairs = [((j, k), shapely.intersects(rings[j], rings[k]))
             for j in range(len(rings)) for k in range(j + 1, len(rings))
             if (j, k) not in skip]
    return own, pairs


def _suspect_rows(z: np.ndarray, off: np.ndarray) -> np.ndarray | None:
    """The frames that may hold a crossing (:func:`_suspect_parts`, every part), (F,)
    bools; None where it does not apply."""
    parts = _suspect_parts(z, off)
    if parts is None:
        return None
    out = np.zeros(z.shape[0], dtype=bool)
    for rows in parts[0]:
        out |= rows
    for _, rows in parts[1]:
        out |= rows
    return out


def crossing_rows(frames, offsets, skip=()) -> np.ndarray:
    """Whether each frame has a proper crossing (:func:`crossing_counts`' sense) within a
    contour or between two contours not in ``skip``, (F,) bools — exactly the sweep's,
    each part swept only where GEOS cannot clear it (:func:`_suspect_parts`) and the frame
    is not already known to cross: a contour alone, two contours together."""
    z = _frames(frames)
    off = _layout(z.shape[1], offsets)[0]
    z = valid.scaled(z, valid.tiny_exponent(z))
    nf = z.shape[0]
    parts = _suspect_parts(z, off, frozenset((min(a, b), max(a, b)) for a, b in skip))
    if parts is None:
        raise ValueError("crossing_rows needs contours of at least three vertices")
    out = np.zeros(nf, dtype=bool)
    for j, maybe in enumerate(parts[0]):
        rows = np.flatnonzero(maybe & ~out)
        if rows.size:
            out[rows] = _counts(z[rows, off[j]:off[j + 1]], None, False) > 0
    for (j, k), maybe in parts[1]:
        rows = np.flatnonzero(maybe & ~out)
        if rows.size:
            both = np.concatenate((z[rows, off[j]:off[j + 1]], z[rows, off[k]:off[k + 1]]),
                                  axis=1)
            out[rows] = between_counts(both, int(off[j + 1] - off[j])) > 0
    return out


def crossing_counts(frames, offsets=None) -> np.ndarray:
    """Proper crossings of every frame, shape (F,), several frames a sweep.

    A crossing is a pair of edges that meet, edges half-open ``[z_i, z_next(i))`` as in
    :func:`self_intersections` (a crossing at a vertex counts once, collinear overlaps and
    two edges sharing a vertex do not count). Within a contour the two edges must not be
    neighbours; edges of two different contours (``offsets``, see :func:`sequence_score`)
    always count. With ``offsets`` None, row ``f`` gives ``self_intersections(frames[f])``.

    An x-sweep over the bounding boxes of the edges of a group of frames: each frame's
    boxes are moved to their own slot of the sweep axis (only to find candidate pairs; the
    exact test uses the vertices themselves), so a group costs one pass of numpy calls.
    Groups hold about :data:`_GROUP_EDGES` edges: small frames share a sweep (per-call
    overhead dominates them), large ones go alone (their arrays then stay in cache).
    Only the frames GEOS cannot clear are swept (:func:`_suspect_rows`: every frame with
    a crossing is among them), so a frame without one costs a GEOS check, not a sweep;
    the counts are the sweep's, exactly.
    """
    return _counts(_frames(frames), offsets, True)


def _counts(z: np.ndarray, offsets, prefilter: bool) -> np.ndarray:
    """:func:`crossing_counts` of checked frames; ``prefilter`` False: every frame swept
    (frames GEOS has already flagged)."""
    nf, n = z.shape
    out = np.zeros(nf, dtype=np.int64)
    if n < 2 or nf == 0:
        return out
    off, nxt, contour, length = _layout(n, offsets)
    # docs/math.md §1: the exact test multiplies differences of coordinates, which for a
    # tiny frame would underflow: such frames are tested in their own units (exactly)
    z = valid.scaled(z, valid.tiny_exponent(z))
    suspects = _suspect_rows(z, off) if prefilter else None
    # only the frames that may cross are swept (every frame where the prefilter is off)
    rows = np.arange(nf) if suspects is None else np.flatnonzero(suspects)
    per = max(1, _GROUP_EDGES // n)
    for a in range(0, rows.size, per):
        at = rows[a : a + per]
        out[at] = _sweep(z[at], nxt, contour, length, off.size == 2)
    return out


def _edge_keys(z: np.ndarray, nxt: np.ndarray):
    """The edges of frames (F, N) for the sweep: their starts and ends (flat), the
    smallest x of each (F, N), the y range of each (flat), and the sweep keys of their x
    ranges (flat): each frame's boxes moved to a slot of its own."""
    nf = z.shape[0]
    a = z
    b = z[:, nxt]
    x0 = np.minimum(a.real, b.real)
    x1 = np.maximum(a.real, b.real)
    y0 = np.minimum(a.imag, b.imag).ravel()
    y1 = np.maximum(a.imag, b.imag).ravel()
    lo = x0.min(axis=1, keepdims=True)
    span = float((x1 - lo).max())
    # each frame's slot is 3 spans wide (in the frames' own units: a tiny frame's keys are
    # not lost to rounding against a unit gap), 1 when every edge is vertical at one x
    width = 3.0 * span if span > 0 else 1.0
    slot = np.arange(nf, dtype=float)[:, None] * width
    # the sweep keys carry rounding of about ε·F·width; widen each box by far more, so no
    # candidate pair is lost (extra candidates are filtered by the exact test)
    pad = 1e-12 * nf * width
    k0 = ((x0 - lo) + slot).ravel()
    k1 = ((x1 - lo) + slot).ravel() + pad
    return a.ravel(), b.ravel(), x0, y0, y1, k0, k1


def _hits(af: np.ndarray, bf: np.ndarray, gi: np.ndarray, gj: np.ndarray) -> np.ndarray:
    """The exact test: whether edges gi and gj (flat indices) properly cross, half-open
    (the same answer with the two swapped)."""
    p, r = af[gi], bf[gi] - af[gi]
    q, sv = af[gj], bf[gj] - af[gj]
    den = _cross(r, sv)
    qp = q - p
    with np.errstate(divide="ignore", invalid="ignore"):
        t = _cross(qp, sv) / den
        u = _cross(qp, r) / den
    return (den != 0) & (t >= 0) & (t < 1) & (u >= 0) & (u < 1)


def _sweep(z, nxt, contour, length, single: bool) -> np.ndarray:
    nf, n = z.shape
    out = np.zeros(nf, dtype=np.int64)
    af, bf, x0, y0, y1, k0, k1 = _edge_keys(z, nxt)
    total = nf * n
    # each frame sorted on its own; with the slots the rows in order are one sorted run
    order = (np.argsort(x0, axis=1, kind="stable") + (np.arange(nf) * n)[:, None]).ravel()
    xs = k0[order]
    end = np.searchsorted(xs, k1[order], side="right")
    counts = np.maximum(end - np.arange(1, total + 1), 0)
    if not counts.any():
        return out
    cum = np.cumsum(counts)
    pos = 0
    while pos < total:
        base = cum[pos - 1] if pos else 0
        stop = int(np.searchsorted(cum, base + _CHUNK, side="right"))
        stop = min(max(stop, pos + 1), total)
        c = counts[pos:stop]
        m = int(c.sum())
        if m:
            p_pos = np.repeat(np.arange(pos, stop), c)
            offs = np.arange(m) - np.repeat(np.cumsum(c) - c, c)
            gi = order[p_pos]
            gj = order[p_pos + 1 + offs]
            # the slots keep frames apart, so both edges are of one frame and gi − gj is
            # the difference of their indices in it
            d = np.abs(gi - gj)
            keep = (y0[gi] <= y1[gj]) & (y0[gj] <= y1[gi])
            if single:
                keep &= (d != 1) & (d != n - 1)
            else:
                ei = gi % n
                ej = gj % n
                keep &= ~((contour[ei] == contour[ej]) & ((d == 1) | (d == length[ei] - 1)))
            gi, gj = gi[keep], gj[keep]
            if gi.size:
                hit = _hits(af, bf, gi, gj)
                if nf == 1:
                    out[0] += int(np.count_nonzero(hit))
                else:
                    out += np.bincount(gi[hit] // n, minlength=nf)
        pos = stop
    return out


def between_counts(z: np.ndarray, nj: int) -> np.ndarray:
    """The crossings between two contours of every frame, (F,): ``z`` (F, N) holds the
    first in columns ``:nj`` and the second in ``nj:``. The same count, frame by frame,
    as :func:`crossing_counts` of the two together less each one's own, but only edge
    pairs of the two contours are tested: frames are grouped and keyed as that sweep
    groups and keys them (so the same pairs meet its padded boxes), and each edge of one
    contour looks along the sorted edges of the other (a pair whose boxes start at the
    same x, from the first contour's side only)."""
    z = np.asarray(z, dtype=complex)
    nf, n = z.shape
    out = np.zeros(nf, dtype=np.int64)
    if nf == 0 or not 0 < nj < n:
        return out
    z = valid.scaled(z, valid.tiny_exponent(z))
    nxt = _layout(n, np.array([0, nj, n]))[1]
    per = max(1, _GROUP_EDGES // n)
    for a in range(0, nf, per):
        out[a:a + per] = _sweep_between(z[a:a + per], nxt, nj)
    return out


def _sweep_between(z: np.ndarray, nxt: np.ndarray, nj: int) -> np.ndarray:
    nf, n = z.shape
    out = np.zeros(nf, dtype=np.int64)
    af, bf, x0, y0, y1, k0, k1 = _edge_keys(z, nxt)  # _sweep's keys, exactly
    rows = (np.arange(nf) * n)[:, None]
    # each contour's edges in key order (global indices f·n + column), one sorted run
    sides = []
    for cols in (slice(0, nj), slice(nj, n)):
        o = (np.argsort(x0[:, cols], axis=1, kind="stable") + rows + cols.start).ravel()
        sides.append((o, k0[o]))
    (oj, xj), (ok, xk) = sides
    # an edge of the first contour meets the second's that start at or after it (up to
    # its end); one of the second, the first's that start after it
    for mine, theirs, xs, first in ((oj, ok, xk, True), (ok, oj, xj, False)):
        start = np.searchsorted(xs, k0[mine], side="left" if first else "right")
        counts = np.maximum(np.searchsorted(xs, k1[mine], side="right") - start, 0)
        m = int(counts.sum())
        if not m:
            continue
        gi = np.repeat(mine, counts)
        gj = theirs[np.repeat(start, counts) + (np.arange(m) - np.repeat(np.cumsum(counts)
                                                                          - counts, counts))]
        keep = (y0[gi] <= y1[gj]) & (y0[gj] <= y1[gi])
        gi, gj = gi[keep], gj[keep]
        if gi.size:
            out += np.bincount(gi[_hits(af, bf, gi, gj)] // n, minlength=nf)
    return out


class SequenceScore(NamedTuple):
    """How good a sequence of frames is, as ``auto`` ranks it (smaller is better in all).

    crossing_frames : in-between frames (1 … Q − 1) with at least one proper crossing.
    crossings : the crossings of those in-between frames, summed.
    area_deviation : ``max_q |A(q) − A_blend(q)| / max(|A(0)|, |A(Q)|, 1e-9·L²)``, where
        ``A`` is the signed area (all contours summed), ``A_blend(q) = (1 − s)·A(0) +
        s·A(Q)`` the straight blend of the end areas at the progress ``s`` (q/Q unless
        given), and ``L`` the largest width or height of any frame (so flat ends, of
        area 0 to rounding, do not divide by rounding).
    smoothness : the largest mean vertex step ``mean_i |z_q[i] − z_{q−1}[i]|`` over the
        mean of those steps; 1 is perfectly even, and 1 when nothing moves.
    frame_crossings : crossings of every frame, shape (Q + 1,), the ends included.
    """

    crossing_frames: int
    crossings: int
    area_deviation: float
    smoothness: float
    frame_crossings: np.ndarray

    def key(self) -> tuple[int, float, float]:
        """The ranking: crossing frames, then area deviation, then smoothness."""
        return (self.crossing_frames, self.area_deviation, self.smoothness)


def sequence_score(frames, offsets=None, s=None, crossings=None) -> SequenceScore:
    """Score a sequence of frames (Q + 1, N): crossings, area deviation, smoothness.

    Parameters
    ----------
    frames : complex array (Q + 1, N), frame 0 and frame Q the two end shapes.
    offsets : optional int array ``[0, …, N]``: contour j is columns
        ``offsets[j]:offsets[j + 1]`` (a compound shape, every frame the same layout).
        None is one contour. Crossings between contours count as crossings.
    s : optional progress ``s(q)`` (Q + 1,) for the blend of the end areas; q/Q if None.
    crossings : optional, the frames' :func:`crossing_counts` (Q + 1,) when already known
        (compound ``auto`` puts them together from its parts, :mod:`fdstudio.core.auto_cross`).

    Returns
    -------
    SequenceScore ; see its fields. :func:`crossing_counts` does the crossings.
    """
    z = _frames(frames)
    nf, n = z.shape
    if nf < 2:
        raise ValueError("a sequence needs at least two frames (Q >= 1)")
    # every measure here is relative: a tiny sequence is scored in its own units, exactly
    # (docs/math.md §1: its areas and steps would underflow)
    z = valid.scaled(z, valid.tiny_exponent(z))
    _, nxt, _, _ = _layout(n, offsets)
    if crossings is None:
        per = crossing_counts(_Checked(z), offsets)
    else:
        per = np.asarray(crossings, dtype=np.int64)
        if per.shape != (nf,):
            raise ValueError(f"crossings must have one count a frame ({nf}), got shape "
                             f"{per.shape}")
    inner = per[1:-1]
    w = z[:, nxt]
    area = 0.5 * (z.real * w.imag - w.real * z.imag).sum(axis=1)
    if s is None:
        t = np.linspace(0.0, 1.0, nf)
    else:
        try:
            if np.iscomplexobj(s):
                raise TypeError
            t = np.asarray(s, dtype=float)
        except (TypeError, ValueError, OverflowError):
            raise ValueError("s must be real numbers (the progress s(q))") from None
        if t.shape != (nf,):
            raise ValueError(f"s must have one value a frame ({nf}), got shape {t.shape}")
        if not np.all(np.isfinite(t)):
            raise ValueError("s must be finite (the progress s(q))")
    blend = (1.0 - t) * area[0] + t * area[-1]
    extent = max(float(np.ptp(z.real)), float(np.ptp(z.imag)))
    scale = max(abs(area[0]), abs(area[-1]), 1e-9 * extent * extent)
    dev = float(np.abs(area - blend).max())
    if scale > 0:
        dev /= scale
    step = np.abs(np.diff(z, axis=0)).mean(axis=1)
    mean_step = float(step.mean())
    smooth = float(step.max() / mean_step) if mean_step > 0 else 1.0
    return SequenceScore(int(np.count_nonzero(inner)), int(inner.sum()), dev, smooth, per)
