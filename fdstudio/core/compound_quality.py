"""Quality of compound frames: filled area with holes, perimeter, crossings, progress.

Frames are (F, N_total) complex with a layout ``offsets`` (C + 1 ints): contour j of a
frame is ``frame[offsets[j]:offsets[j + 1]]``. Crossings count within each contour and
between contours (a hole touching its outer counts), by the x-sweep of
:func:`fdstudio.core.quality.self_intersections` with adjacency taken per contour.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np
import shapely

from . import valid
from .crossing import _box_pairs
from .quality import FrameQuality, frame_quality, largest_share, measure_visual
from .quality import _frames as _frames2d
from .quality import crossing_counts as _sweep_counts

__all__ = [
    "CompoundQuality",
    "contour_areas",
    "filled_areas",
    "compound_perimeters",
    "crossings",
    "crossing_counts",
    "contour_crossings",
    "compound_quality",
]


def _next_index(offsets) -> np.ndarray:
    o = np.asarray(offsets, dtype=np.int64)
    nxt = np.arange(1, int(o[-1]) + 1)
    nxt[o[1:] - 1] = o[:-1]
    return nxt


def contour_areas(frames, offsets) -> np.ndarray:
    """Signed area of every contour of every frame, (F, C)."""
    z = _frames2d(frames)
    o = valid.layout("offsets", offsets, z.shape[1])
    cr = 0.5 * np.imag(np.conj(z) * z[:, _next_index(o)])
    return np.add.reduceat(cr, o[:-1], axis=1)


def filled_areas(frames, offsets, holes=None) -> np.ndarray:
    """Filled area of each frame, (F,): the area of the filled region, outers minus holes,
    an overlap of two outers counted once (docs/math.md §14).

    Where no two outers (nor two holes) overlap — the common case, decided on boxes
    first — that is the sum of the contours' signed areas (the integral of the winding
    number: outers run counter-clockwise, holes clockwise). Where two do, the contours
    whose boxes reach them (directly or through others) are measured as a region by
    shapely — the union, over those outers, of each outer minus its holes (a hole's
    outer: the smallest outer around it) — and the others are summed as before.

    ``holes`` says which contours are holes (by default those of negative area in the
    first frame).
    """
    z = _frames2d(frames)
    o = valid.layout("offsets", offsets, z.shape[1])
    signed = contour_areas(z, o)
    out = signed.sum(axis=1)
    if o.size < 3 or z.shape[0] == 0:
        return out
    hole = (np.asarray(holes, dtype=bool) if holes is not None else signed[0] < 0)
    for f, group in _overlap_groups(z, o, hole):
        out[f] += _region_area(z[f], o, hole, group) - signed[f, group].sum()
    return out


def _overlap_groups(z: np.ndarray, o: np.ndarray, hole: np.ndarray):
    """Per frame in which two outers, or two holes, overlap (or one holds the other):
    the contours whose boxes reach those (directly or through others), whose filled
    region is then apart from the rest's. Yields ``(frame, contours)``."""
    starts = o[:-1]
    c = starts.size
    box = [np.minimum.reduceat(z.real, starts, axis=1), np.maximum.reduceat(z.real, starts, axis=1),
           np.minimum.reduceat(z.imag, starts, axis=1), np.maximum.reduceat(z.imag, starts, axis=1)]
    swept = [box[0].min(axis=0), box[1].max(axis=0), box[2].min(axis=0), box[3].max(axis=0)]
    found = list(_box_pairs(*swept))
    if not found:
        return
    big = np.diff(o) >= 3  # fewer vertices bound no area
    ci = np.concatenate([p[0] for p in found])
    cj = np.concatenate([p[1] for p in found])
    keep = big[ci] & big[cj]
    ci, cj = ci[keep], cj[keep]
    # (frame, pair) where the two boxes meet in that frame
    meet = ((box[0][:, ci] <= box[1][:, cj]) & (box[0][:, cj] <= box[1][:, ci])
            & (box[2][:, ci] <= box[3][:, cj]) & (box[2][:, cj] <= box[3][:, ci]))
    same = hole[ci] == hole[cj]
    rows, k = np.nonzero(meet & same[None, :])
    if not rows.size:
        return
    hit = _regions_meet(z, o, rows, ci[k], cj[k])
    rows, k = rows[hit], k[hit]
    seed_rows = np.unique(rows)
    # in those frames, every pair of contours whose regions meet links the two (a hole
    # inside an outer, two overlapping outers …); the rest add their own areas
    sub = meet[seed_rows]
    fr, kk = np.nonzero(sub)
    linked = _regions_meet(z, o, seed_rows[fr], ci[kk], cj[kk])
    fr, kk = fr[linked], kk[linked]
    for n, f in enumerate(seed_rows.tolist()):
        seeds = np.unique(np.concatenate((ci[k[rows == f]], cj[k[rows == f]])))
        edges = kk[fr == n]
        yield f, _reached(c, ci[edges], cj[edges], seeds)


def _reached(c: int, ci: np.ndarray, cj: np.ndarray, seeds: np.ndarray) -> np.ndarray:
    """The nodes 0 … c − 1 linked to ``seeds`` through the edges (ci, cj), ascending (a
    union–find: a shape has a few contours, where scipy's graph set-up costs ~0.4 ms)."""
    root = list(range(c))

    def find(x: int) -> int:
        while root[x] != x:
            root[x] = root[root[x]]
            x = root[x]
        return x

    for a, b in zip(ci.tolist(), cj.tolist(), strict=True):
        ra, rb = find(a), find(b)
        if ra != rb:
            root[ra] = rb
    tops = {find(x) for x in seeds.tolist()}
    return np.array([x for x in range(c) if find(x) in tops], dtype=np.int64)


def _ring_points(z: np.ndarray, o: np.ndarray, rows: np.ndarray, cs: np.ndarray):
    """Coordinates and ids of contours ``cs`` of frames ``rows``, one ring each."""
    sizes = np.diff(o)[cs]
    first = np.cumsum(sizes) - sizes
    col = np.repeat(o[cs] - first, sizes) + np.arange(int(sizes.sum()))
    pts = z[np.repeat(rows, sizes), col]
    return np.stack((pts.real, pts.imag), axis=1), np.repeat(np.arange(cs.size), sizes)


def _regions_meet(z, o, rows, ci, cj) -> np.ndarray:
    """Whether contours ci and cj of each frame (rows) enclose a common point: their
    outlines meet, or a vertex of one lies inside the other."""
    xy_i, id_i = _ring_points(z, o, rows, ci)
    xy_j, id_j = _ring_points(z, o, rows, cj)
    li = shapely.linearrings(xy_i, indices=id_i)
    lj = shapely.linearrings(xy_j, indices=id_j)
    meet = shapely.intersects(li, lj)
    rest = np.flatnonzero(~meet)
    if rest.size:
        pi = shapely.polygons(li[rest])
        pj = shapely.polygons(lj[rest])
        vi = z[rows[rest], o[ci[rest]]]
        vj = z[rows[rest], o[cj[rest]]]
        inside = (shapely.contains_xy(pj, vi.real, vi.imag)
                  | shapely.contains_xy(pi, vj.real, vj.imag))
        meet[rest] = inside
    return meet


def _region_area(zf: np.ndarray, o: np.ndarray, hole: np.ndarray, cs: np.ndarray) -> float:
    """Area of the filled region of contours ``cs`` of one frame: the union of each outer
    minus its holes."""
    xy, ids = _ring_points(zf[None, :], o, np.zeros(cs.size, dtype=np.int64), cs)
    polys = shapely.make_valid(shapely.polygons(shapely.linearrings(xy, indices=ids)))
    is_hole = hole[cs]
    outers = np.flatnonzero(~is_hole)
    parts = list(polys[outers])
    area = shapely.area(polys[outers])
    for h in np.flatnonzero(is_hole):
        # its outer: the smallest around it (in an in-between where it sticks out of
        # every outer, the one it overlaps most)
        around = np.flatnonzero(shapely.covers(polys[outers], polys[h]))
        if around.size:
            k = int(around[np.argmin(area[around])])
        else:
            common = shapely.area(shapely.intersection(polys[outers], polys[h]))
            if not common.size or common.max() <= 0:
                continue
            k = int(np.argmax(common))
        parts[k] = shapely.difference(parts[k], polys[h])
    return float(shapely.area(shapely.union_all(parts))) if parts else 0.0


def compound_perimeters(frames, offsets) -> np.ndarray:
    """Total length of every contour of each frame, (F,)."""
    z = _frames2d(frames)
    offsets = valid.layout("offsets", offsets, z.shape[1])
    return np.abs(z[:, _next_index(offsets)] - z).sum(axis=1)


def crossings(z, offsets) -> int:
    """Crossings of a compound frame: within each contour and between contours.

    Every pair of edges that meet counts once, edges of one contour that are neighbours
    excepted; edges are half-open ``[z_i, z_{i+1})`` as in
    :func:`fdstudio.core.quality.self_intersections`, so a hole touching its outer at one
    point counts 1. One sweep serves both: :func:`fdstudio.core.quality.crossing_counts`.
    """
    z = np.asarray(z, dtype=complex).ravel()
    if z.size < 2:
        return 0
    return int(_sweep_counts(z[None, :], np.asarray(offsets, dtype=np.int64))[0])


def crossing_counts(frames, offsets, stride: int = 1) -> np.ndarray:
    """:func:`crossings` of every ``stride``-th frame (others −1; first and last always)."""
    z = _frames2d(frames)
    stride = valid.count("stride", stride)
    f = z.shape[0]
    out = np.full(f, -1, dtype=np.int64)
    rows = sorted(set(range(0, f, max(int(stride), 1))) | {f - 1})
    if z.shape[1] >= 2:
        out[rows] = _sweep_counts(z[rows], np.asarray(offsets, dtype=np.int64))
    else:
        out[rows] = 0
    return out


def contour_crossings(frames, offsets) -> np.ndarray:
    """Crossings each contour takes part in, per frame, shape (F, C).

    Column j is contour j's crossings with itself plus its crossings with every other
    contour, so a crossing between two contours counts in both columns (and the row sums
    exceed :func:`crossing_counts` by the between-contour crossings). Contour j's own
    crossings are one sweep of its columns; those of two contours are a sweep of the two
    (minus each one's own), run only on the frames where their bounding boxes meet.
    ``auto`` on compound shapes uses it to find the contour pairs a crossing involves.
    """
    z = _frames2d(frames)
    o = valid.offsets("offsets", offsets)
    if o[-1] != z.shape[1]:
        raise ValueError(f"offsets end at {o[-1]} but frames have {z.shape[1]} vertices")
    c = o.size - 1
    f = z.shape[0]
    out = np.zeros((f, c), dtype=np.int64)
    if f == 0:
        return out
    for j in range(c):
        if o[j + 1] - o[j] >= 2:
            out[:, j] = _sweep_counts(z[:, o[j] : o[j + 1]])
    own = out.copy()
    if c < 2:
        return out
    starts = o[:-1]
    x0 = np.minimum.reduceat(z.real, starts, axis=1)
    x1 = np.maximum.reduceat(z.real, starts, axis=1)
    y0 = np.minimum.reduceat(z.imag, starts, axis=1)
    y1 = np.maximum.reduceat(z.imag, starts, axis=1)
    # meet[f, j, k]: the boxes of contours j and k meet in frame f
    meet = ((x0[:, :, None] <= x1[:, None, :]) & (x0[:, None, :] <= x1[:, :, None])
            & (y0[:, :, None] <= y1[:, None, :]) & (y0[:, None, :] <= y1[:, :, None]))
    jj, kk = np.nonzero(np.triu(meet.any(axis=0), 1))
    for j, k in zip(jj.tolist(), kk.tolist(), strict=True):
        rows = np.flatnonzero(meet[:, j, k])
        nj, nk = int(o[j + 1] - o[j]), int(o[k + 1] - o[k])
        sub = np.concatenate((z[rows, o[j] : o[j + 1]], z[rows, o[k] : o[k + 1]]), axis=1)
        both = _sweep_counts(sub, np.array([0, nj, nj + nk], dtype=np.int64))
        between = both - own[rows, j] - own[rows, k]
        out[rows, j] += between
        out[rows, k] += between
    return out


def _contour_distance(dz: np.ndarray, o: np.ndarray) -> np.ndarray:
    # per contour d (k ≠ 0) = mean |Δz|² − |mean Δz|² (Parseval, docs/math.md §3), summed
    sizes = np.diff(o)
    ms = np.add.reduceat(np.abs(dz) ** 2, o[:-1], axis=1) / sizes
    mean = np.add.reduceat(dz, o[:-1], axis=1) / sizes
    return np.maximum(ms - np.abs(mean) ** 2, 0.0).sum(axis=1)


class CompoundQuality(NamedTuple):
    """Per-frame measures of a compound sequence (F each, ``step`` F − 1); ``visual_step``
    and :meth:`largest_share` as :class:`fdstudio.core.quality.FrameQuality`'s."""

    area: np.ndarray
    perimeter: np.ndarray
    crossings: np.ndarray
    from_start: np.ndarray
    to_end: np.ndarray
    total: float
    step: np.ndarray
    visual_step: np.ndarray | None = None

    def largest_share(self) -> float | None:
        return largest_share(self.visual_step)


def compound_quality(frames, offsets, holes=None, crossings: bool = True,
                     stride: int = 1, visual: bool = False) -> CompoundQuality:
    """Filled area, perimeter, crossings and progress of a compound sequence.

    The distances are the sums over contour pairs of each pair's ``d`` (k ≠ 0, its own
    c(0) left out), so with HFS they follow the law exactly as for one contour.
    """
    z = _frames2d(frames)
    o = valid.layout("offsets", offsets, z.shape[1])
    stride = valid.count("stride", stride)
    d0 = _contour_distance(z - z[0][None, :], o)
    d1 = _contour_distance(z - z[-1][None, :], o)
    step = _contour_distance(z[1:] - z[:-1], o) if z.shape[0] > 1 else np.zeros(0)
    cross = (crossing_counts(z, o, stride) if crossings
             else np.full(z.shape[0], -1, dtype=np.int64))
    seen = measure_visual(z, o, holes) if visual else None
    return CompoundQuality(filled_areas(z, o), compound_perimeters(z, o), cross, d0, d1,
                           float(d0[-1]), step, seen)


def sequence_quality(frames, offsets=None, holes=None, crossings: bool = True,
                     stride: int = 1, visual: bool = False) -> FrameQuality | CompoundQuality:
    """The timeline's measures of a sequence of any layout, one call for every caller.

    ``offsets`` (C + 1 ints, or None for one contour) and ``holes`` are the frames'
    layout. One contour is measured by :func:`fdstudio.core.quality.frame_quality`
    (its signed area, the paper's distances), several by :func:`compound_quality` (the
    filled area with holes, every contour's perimeter, crossings between contours too).
    """
    o = None if offsets is None else valid.offsets("offsets", offsets)
    if o is None or o.size <= 2:
        return frame_quality(frames, crossings=crossings, stride=stride, visual=visual)
    return compound_quality(frames, o, holes, crossings=crossings, stride=stride, visual=visual)
