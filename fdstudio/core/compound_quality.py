"""Quality of compound frames: filled area with holes, perimeter, crossings, progress.

Frames are (F, N_total) complex with a layout ``offsets`` (C + 1 ints): contour j of a
frame is ``frame[offsets[j]:offsets[j + 1]]``. Crossings count within each contour and
between contours (a hole touching its outer counts), by the x-sweep of
:func:`fdstudio.core.quality.self_intersections` with adjacency taken per contour.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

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
    o = np.asarray(offsets, dtype=np.int64)
    cr = 0.5 * np.imag(np.conj(z) * z[:, _next_index(o)])
    return np.add.reduceat(cr, o[:-1], axis=1)


def filled_areas(frames, offsets, holes=None) -> np.ndarray:
    """Filled area of each frame, (F,): outers minus holes.

    The sum of the contours' signed areas — the integral of the winding number — which
    is outers minus holes while outers run counter-clockwise and holes clockwise.
    ``holes`` is accepted for symmetry and not needed.
    """
    return contour_areas(frames, offsets).sum(axis=1)


def compound_perimeters(frames, offsets) -> np.ndarray:
    """Total length of every contour of each frame, (F,)."""
    z = _frames2d(frames)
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
    o = np.asarray(offsets, dtype=np.int64)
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
    o = np.asarray(offsets, dtype=np.int64)
    if o[-1] != z.shape[1]:
        raise ValueError(f"offsets end at {o[-1]} but frames have {z.shape[1]} vertices")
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
    o = None if offsets is None else np.asarray(offsets, dtype=np.int64)
    if o is None or o.size <= 2:
        return frame_quality(frames, crossings=crossings, stride=stride, visual=visual)
    return compound_quality(frames, o, holes, crossings=crossings, stride=stride, visual=visual)
