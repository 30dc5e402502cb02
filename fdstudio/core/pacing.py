"""Even pacing: the visual clock of a segment (docs/math.md §20).

A progress law spends *descriptor distance* (§4, §7); the eye sees *area changing*.
Under ``pacing="visual"`` a segment keeps its path — the shapes its mode passes through —
and is re-timed on a visual clock:

1. the path on a fine grid: the segment's own frame computation
   (:func:`fdstudio.core.sequences.fixed_frames`, per contour pair) with the same mode and
   parameters, ``M = FINE·Q`` steps and the uniform law in every phase (casting's phases
   scaled by ``FINE``, so each keeps its share of the path);
2. the visual change of each fine step: the area of the symmetric difference of the two
   filled regions (:func:`visual_steps`, in box units);
3. frame q where the cumulative change reaches ``s(q)`` of the total (s: the segment's
   law, now on the visual clock; :func:`pace_path`). Frames 0 and Q are the descriptor
   frames' ends, bit for bit.

A path with no visual change at all (total below :data:`STILL_AREA`) is a still (§17):
its descriptor frames are returned, flagged ``still``. :func:`largest_step_share` is the
evenness figure of any sequence (the quality plots; ``auto`` later).

shapely (an engine dependency) is imported on first use, not with the package: a
document that never paces or measures pays nothing for it.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from typing import Any, NamedTuple

import numpy as np

from . import valid
from .laws import progress
from .phase import default_phases
from .sequences import _frame_nu, _frame_nu_weights, fixed_frames
from .two_cores import halves

__all__ = ["PACINGS", "FINE", "STILL_AREA", "VISUAL_COST", "PacedFrames", "check_pacing",
           "pop_pacing", "fine_options", "regions", "visual_steps", "step_share",
           "largest_step_share", "pace_path", "pace"]

#: The clocks a segment's law may run on: the paper's (descriptor distance) or the eye's.
PACINGS = ("descriptor", "visual")
#: Fine path points per frame: the path is computed at ``FINE·Q`` steps (at least 8: a
#: coarser grid misses what happens between frames, docs/math.md §20).
FINE = 8
#: A path whose whole visual change is at most this (box units², the larger side of the
#: frames' box = 1) has no visual clock: a still (§17).
STILL_AREA = 1e-12
#: What a segment on the visual clock costs, in descriptor-paced frames of the same
#: segment (benchmarks/bench_pacing.py: 15–600× at N = 256, Q = 20; the overlays dominate):
#: what the Document counts so such a segment is computed off the GUI thread.
VISUAL_COST = 64
#: A step that can change at most this much (box units², from how far its vertices move)
#: is rounding: measured as 0 (:func:`visual_steps`).
_NOISE = 1e-14
#: Options of a fixed mode that the fine path leaves out: the law (uniform on the fine
#: grid), casting's per-phase laws, auto's varying cut-off (re-applied to the paced
#: frames by frame number, as under descriptor pacing), and the area ramp (a similarity
#: of each frame applied after pacing, docs/math.md §22).
_DROPPED = ("law", "ratio", "points", "phase_laws", "phase_ratios", "frame_nu", "pacing",
            "area")


class PacedFrames(NamedTuple):
    """A segment re-timed on the visual clock (:func:`pace`).

    frames : (Q + 1, N_total); frames 0 and Q are the descriptor frames' ends exactly.
    still : the path has no visual change (``total <= STILL_AREA``): ``frames`` are the
        descriptor-paced frames, unchanged.
    total : the visual change along the fine path (sum of its steps, box units²).
    fine_share : the largest fine step over ``total`` — the bound on each frame's place
        on the clock (see :func:`pace_path`); 0 for a still.
    positions : (Q + 1,) where each frame sits on the fine path, in fine steps (0 … M);
        NaN for a still.
    """

    frames: np.ndarray
    still: bool
    total: float
    fine_share: float
    positions: np.ndarray


def check_pacing(value: Any) -> str:
    """``value`` if it is one of :data:`PACINGS`; ``ValueError`` naming it otherwise."""
    return valid.choice("pacing", value, PACINGS)


def pop_pacing(options: dict[str, Any]) -> str:
    """Take ``pacing`` out of interpolate keywords (default ``"descriptor"``), checked."""
    return check_pacing(options.pop("pacing", "descriptor"))


def fine_options(settings: Mapping[str, Any], frames: int, factor: int = FINE) -> dict[str, Any]:
    """The interpolate keywords (``mode`` included) of a segment's fine path.

    The same mode and parameters at ``factor·Q`` steps, the uniform law in every phase
    (the path of linear, HFS and polar does not depend on the law; casting's three phases
    are scaled by ``factor``, so each keeps its part of the path and of the fine points).
    With the uniform law, translation ``"law"`` and ``"uniform"`` coincide: under visual
    pacing position moves with the path like the rest of the shape.
    """
    opts = {k: v for k, v in settings.items() if k not in _DROPPED}
    opts["law"] = "uniform"
    if opts.get("mode") == "cast":
        phases = opts.get("phases")
        phases = default_phases(frames) if phases is None else tuple(phases)
        opts["phases"] = tuple(factor * int(p) for p in phases)
    return opts


# --------------------------------------------------------------------- the visual measure


def _box(z: np.ndarray) -> tuple[complex, float]:
    """Centre and larger side of the bounding box of every vertex of ``z``."""
    x0, x1 = float(z.real.min()), float(z.real.max())
    y0, y1 = float(z.imag.min()), float(z.imag.max())
    side = max(x1 - x0, y1 - y0)
    return complex(0.5 * (x0 + x1), 0.5 * (y0 + y1)), (side if side > 0 else 1.0)


def _layout(n: int, offsets, holes) -> tuple[np.ndarray, tuple[bool, ...]]:
    o = np.array([0, n], dtype=np.int64) if offsets is None else np.asarray(offsets, np.int64)
    if o.ndim != 1 or o.size < 2 or o[0] != 0 or o[-1] != n or np.any(np.diff(o) < 1):
        raise ValueError(f"offsets must rise from 0 to N = {n}, each contour at least one "
                         "vertex")
    h = (False,) * (o.size - 1) if holes is None else tuple(bool(x) for x in holes)
    if len(h) != o.size - 1:
        raise ValueError(f"holes takes one flag a contour ({o.size - 1}), got {len(h)}")
    return o, h


def _union(columns: list[np.ndarray], count: int) -> np.ndarray:
    import shapely

    if not columns:
        return np.array([shapely.Polygon()] * count, dtype=object)
    # column by column, each union over every frame at once: a tenth of union_all(axis=1)
    # on disjoint contours (benchmarks/bench_pacing.py)
    out = columns[0]
    for col in columns[1:]:
        out = shapely.union(out, col)
    return out


def regions(frames, offsets=None, holes=None, box: tuple[complex, float] | None = None
            ) -> np.ndarray:
    """The filled region of every frame, as shapely geometries in box units, shape (F,).

    Each contour is a polygon; a contour that is not a valid polygon — a self-intersecting
    in-between, or the degenerate contour an unpaired one grows from — is made valid by
    ``shapely.make_valid(method="structure")``: every area its ring encloses is filled (a
    figure-eight's two lobes, a curl's inner loop, as the non-zero rule fills them; a
    region wound round equally both ways, winding 0, is filled too — a fold either way),
    and what collapses to a line or a point is dropped (an unborn contour has no area).
    The region is then the union of the outers minus the union of the holes: the non-zero
    rule while holes lie inside outers (a hole that has slid out over another outer
    empties that part instead). ``box`` (centre, larger side) sets the units; by default
    the bounding box of every frame given.
    """
    import shapely

    z = np.asarray(frames, dtype=complex)
    if z.ndim == 1:
        z = z[None, :]
    if z.ndim != 2 or z.shape[1] < 1:
        raise ValueError(f"frames must be (F, N) complex, got shape {z.shape}")
    if not np.all(np.isfinite(z)):
        raise ValueError("frames must be finite")
    o, h = _layout(z.shape[1], offsets, holes)
    centre, side = _box(z) if box is None else box
    u = (z - centre) / side
    outers: list[np.ndarray] = []
    inner: list[np.ndarray] = []
    for j in range(o.size - 1):
        ring = u[:, o[j]:o[j + 1]]
        if ring.shape[1] < 3:  # a point or a line: no area
            (inner if h[j] else outers).append(np.array([shapely.Polygon()] * z.shape[0]))
            continue
        polys = shapely.polygons(np.stack((ring.real, ring.imag), axis=-1))
        bad = ~shapely.is_valid(polys)
        if bad.any():
            polys[bad] = shapely.make_valid(polys[bad], method="structure",
                                            keep_collapsed=False)
        (inner if h[j] else outers).append(polys)
    filled = _union(outers, z.shape[0])
    if inner:
        filled = shapely.difference(filled, _union(inner, z.shape[0]))
    return filled


def _symmetric_areas(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    import shapely
    from shapely.errors import GEOSException

    try:
        return shapely.area(shapely.symmetric_difference(a, b))
    except GEOSException:
        # a topology GEOS cannot overlay exactly: those pairs again, one by one, snapped
        # to a grid of 1e-9 of the box where they still fail (far below anything seen)
        out = np.empty(a.size)
        for i, (p, q) in enumerate(zip(a, b, strict=True)):
            try:
                out[i] = shapely.area(shapely.symmetric_difference(p, q))
            except GEOSException:
                out[i] = shapely.area(shapely.symmetric_difference(p, q, grid_size=1e-9))
        return out


def visual_steps(frames, offsets=None, holes=None,
                 box: tuple[complex, float] | None = None) -> np.ndarray:
    """The visual change of each step, shape (F − 1,): the area of the symmetric
    difference of the filled regions (:func:`regions`) of frames q − 1 and q, in box
    units (the larger side of the frames' bounding box is 1, unless ``box`` is given).

    A step whose vertices all move by at most δ changes at most the δ-band about the
    outlines, area ``2·δ·P + π·δ²`` (P: the total perimeter); where that bound is below
    :data:`_NOISE` (rounding: a casting phase that keeps a shape as it is) the step is 0
    without asking GEOS, for which two coincident outlines are the slowest case."""
    z = np.asarray(frames, dtype=complex)
    if z.ndim == 1:
        z = z[None, :]
    box = _box(z) if box is None and z.size else box
    # frame by frame, in two halves on two cores (fdstudio.core.two_cores)
    r = np.concatenate(halves(lambda a, b: regions(z[a:b], offsets, holes, box), z.shape[0]))
    if r.size < 2:
        return np.zeros(0)
    assert box is not None
    o, _ = _layout(z.shape[1], offsets, holes)
    side = box[1]
    move = np.abs(np.diff(z, axis=0)).max(axis=1) / side
    nxt = np.arange(1, z.shape[1] + 1)
    nxt[o[1:] - 1] = o[:-1]
    perim = np.abs(z[:, nxt] - z).sum(axis=1) / side
    bound = 2.0 * move * np.maximum(perim[:-1], perim[1:]) + np.pi * move * move
    out = np.zeros(r.size - 1)
    live = np.flatnonzero(bound > _NOISE)
    if live.size:
        out[live] = np.concatenate(halves(
            lambda a, b: _symmetric_areas(r[live[a:b]], r[live[a:b] + 1]), live.size))
    return out


def step_share(steps) -> float:
    """The largest of ``steps`` over their sum: 1/Q is perfectly even, 1 all in one
    step. A sequence that does not change (sum at most :data:`STILL_AREA`) is even:
    1/Q. NaN for no steps."""
    d = np.asarray(steps, dtype=float)
    if d.size == 0:
        return float("nan")
    total = float(d.sum())
    if total <= STILL_AREA:
        return 1.0 / d.size
    return float(d.max()) / total


def largest_step_share(frames, offsets=None, holes=None) -> float:
    """The largest step as a share of the whole change of a sequence (Q + 1, N): the
    evenness figure of docs/math.md §20, measured between the frames themselves
    (:func:`visual_steps`, :func:`step_share`)."""
    return step_share(visual_steps(frames, offsets, holes))


# --------------------------------------------------------------------- re-timing


def pace_path(fine: np.ndarray, s: np.ndarray, offsets=None, holes=None,
              ends: np.ndarray | None = None) -> PacedFrames:
    """Place frame q on a fine path where its cumulative visual change reaches ``s(q)``.

    Parameters
    ----------
    fine : (M + 1, N_total), the path at M fine steps.
    s : (Q + 1,) the law, non-decreasing from 0 to 1.
    offsets, holes : the layout (None: one outer contour).
    ends : the frames whose rows 0 and Q the result takes bit for bit (the descriptor
        frames; default ``fine``'s ends). With a still they are returned as given.

    The target ``s(q)·total`` falls in a fine step j (cumulative change ``C_j ≤ target ≤
    C_{j+1}``); the frame is the vertex-wise chord ``(1 − f)·P_j + f·P_{j+1}`` with
    ``f = (target − C_j)/(C_{j+1} − C_j)``. Linear mode's path is straight in every vertex,
    so there the chord is on the path; elsewhere each vertex lies within that fine step's
    own move of both neighbours. The frame's change from frame 0 along the path is within
    one fine step of ``s(q)·total``, so each frame's place on the clock is ``s(q)`` to
    within ``fine_share`` (the largest fine step over the total) and each step carries
    its ``s(q) − s(q − 1)`` to within twice that.
    """
    z = np.asarray(fine, dtype=complex)
    law = np.asarray(s, dtype=float)
    q = law.size - 1
    d = visual_steps(z, offsets, holes)
    total = float(d.sum())
    if ends is None:
        ends = z[[0, -1]]
    if total <= STILL_AREA:
        if ends.shape[0] != q + 1:
            raise ValueError("a still returns the descriptor frames: pass them as ends")
        return PacedFrames(np.array(ends), True, total, 0.0, np.full(q + 1, np.nan))
    cum = np.concatenate(([0.0], np.cumsum(d)))
    m = d.size
    target = law * total
    j = np.clip(np.searchsorted(cum, target, side="right") - 1, 0, m - 1)
    width = d[j]
    with np.errstate(divide="ignore", invalid="ignore"):
        f = np.where(width > 0, (target - cum[j]) / width, 0.0)
    f = np.clip(f, 0.0, 1.0)
    out = z[j] + f[:, None] * (z[j + 1] - z[j])
    out[0] = ends[0]
    out[-1] = ends[-1]
    at = j + f
    at[0], at[-1] = 0.0, float(m)  # the keys themselves
    return PacedFrames(out, False, total, float(d.max()) / total, at)


def _per_pair(settings: Mapping[str, Any] | Sequence[Mapping[str, Any]], pairs: int
              ) -> list[Mapping[str, Any]]:
    if isinstance(settings, Mapping):
        return [settings] * pairs
    out = list(settings)
    if len(out) != pairs:
        raise ValueError(f"pacing takes one setting a contour pair ({pairs}), got {len(out)}")
    return out


def pace(z0s: Sequence[np.ndarray], zqs: Sequence[np.ndarray], offsets, holes, frames: int,
         settings: Mapping[str, Any] | Sequence[Mapping[str, Any]], descriptor: np.ndarray,
         law: Mapping[str, Any] | None = None, factor: int = FINE,
         place: Callable[[np.ndarray], np.ndarray] | None = None) -> PacedFrames:
    """A segment's frames on the visual clock (docs/math.md §20): one code path for one
    contour pair or many.

    Parameters
    ----------
    z0s, zqs : each contour pair's start and end polygons (a matched pair).
    offsets, holes : the frames' layout.
    frames : Q.
    settings : the interpolate keywords (with ``mode``) of the fixed mode every pair
        runs, or one such dict per pair (what ``auto`` chose).
    descriptor : (Q + 1, N_total), the descriptor-paced frames: their ends are kept bit
        for bit, and a still returns them.
    law : where the segment's law is read (``law``, ``ratio``, ``points``; default the
        first pair's settings); it runs on the visual clock.
    factor : fine points per frame (at least :data:`FINE`).
    place : applied to the whole fine path before it is paced: holes riding with their
        outer (:func:`fdstudio.core.relative_holes.place`, with ``z0s, zqs`` the local
        pairs), so the frames are chords of the path the shape really takes.

    Auto's varying cut-off (``frame_nu``) smooths frames, it is not a path: the path is
    paced without it, then frame q of a pair that has one is smoothed by its ν_q.
    """
    if int(factor) < FINE:
        raise ValueError(f"the fine grid needs at least {FINE} points a frame, got {factor}")
    per = _per_pair(settings, len(z0s))
    o = np.asarray(offsets, dtype=np.int64)
    m = int(factor) * int(frames)
    fine = np.empty((m + 1, int(o[-1])), dtype=complex)
    for j, (a, b) in enumerate(zip(z0s, zqs, strict=True)):
        opts = fine_options(per[j], frames, int(factor))
        mode = opts.pop("mode", "linear")
        fine[:, o[j]:o[j + 1]] = fixed_frames(a, b, m, mode, **opts)
    if place is not None:
        fine = place(fine)
    src = per[0] if law is None else law
    s = progress(frames, src.get("law", "uniform"), src.get("ratio", 3.0), src.get("points"))
    paced = pace_path(fine, s, o, holes, np.asarray(descriptor))
    if paced.still:
        return paced
    out = paced.frames
    for j, given in enumerate(per):
        soft = _frame_nu(frames, given)
        if soft is not None and soft[0].size:
            import scipy.fft as sfft

            rows, cols = soft[0], slice(o[j], o[j + 1])
            spec = sfft.fft(out[rows, cols], axis=-1)
            spec *= _frame_nu_weights(int(o[j + 1] - o[j]), soft[1])
            out[rows, cols] = sfft.ifft(spec, axis=-1)
    return paced
