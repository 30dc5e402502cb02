"""Quality of compound frames: filled area with holes, perimeter, crossings, progress.

Frames are (F, N_total) complex with a layout ``offsets`` (C + 1 ints): contour j of a
frame is ``frame[offsets[j]:offsets[j + 1]]``. Crossings count within each contour and
between contours (a hole touching its outer counts), by the x-sweep of
:func:`fdstudio.core.quality.self_intersections` with adjacency taken per contour.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

__all__ = [
    "CompoundQuality",
    "contour_areas",
    "filled_areas",
    "compound_perimeters",
    "crossings",
    "crossing_counts",
    "compound_quality",
]


def _frames2d(frames) -> np.ndarray:
    z = np.asarray(frames, dtype=complex)
    if z.ndim == 1:
        z = z[None, :]
    if z.ndim != 2:
        raise ValueError(f"frames must be (F, N) complex, got shape {z.shape}")
    return z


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


def _cross(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    return a.real * b.imag - a.imag * b.real


_CHUNK = 1 << 21


def crossings(z, offsets) -> int:
    """Crossings of a compound frame: within each contour and between contours.

    Every pair of edges that meet counts once, edges of one contour that are neighbours
    excepted; edges are half-open ``[z_i, z_{i+1})`` as in
    :func:`fdstudio.core.quality.self_intersections`, so a hole touching its outer at one
    point counts 1. The candidates come from the same x-sweep over bounding boxes.
    """
    z = np.asarray(z, dtype=complex).ravel()
    o = np.asarray(offsets, dtype=np.int64)
    n = z.size
    if n < 2:
        return 0
    sizes = np.diff(o)
    cid = np.repeat(np.arange(sizes.size), sizes)
    local = np.arange(n) - o[cid]
    csize = sizes[cid]
    a = z
    b = z[_next_index(o)]
    x0 = np.minimum(a.real, b.real)
    x1 = np.maximum(a.real, b.real)
    y0 = np.minimum(a.imag, b.imag)
    y1 = np.maximum(a.imag, b.imag)
    order = np.argsort(x0, kind="stable")
    xs = x0[order]
    end = np.searchsorted(xs, x1[order], side="right")
    counts = np.maximum(end - np.arange(1, n + 1), 0)
    if not counts.any():
        return 0
    cum = np.cumsum(counts)
    total = 0
    pos = 0
    while pos < n:
        base = cum[pos - 1] if pos else 0
        stop = int(np.searchsorted(cum, base + _CHUNK, side="right"))
        stop = min(max(stop, pos + 1), n)
        c = counts[pos:stop]
        m = int(c.sum())
        if m:
            p_pos = np.repeat(np.arange(pos, stop), c)
            offs = np.arange(m) - np.repeat(np.cumsum(c) - c, c)
            si = order[p_pos]
            sj = order[p_pos + 1 + offs]
            keep = (y0[si] <= y1[sj]) & (y0[sj] <= y1[si])
            d = np.abs(local[si] - local[sj])
            same = cid[si] == cid[sj]
            keep &= ~(same & ((d == 1) | (d == csize[si] - 1)))
            si, sj = si[keep], sj[keep]
            if si.size:
                p, r = a[si], b[si] - a[si]
                q, s = a[sj], b[sj] - a[sj]
                den = _cross(r, s)
                qp = q - p
                with np.errstate(divide="ignore", invalid="ignore"):
                    t = _cross(qp, s) / den
                    u = _cross(qp, r) / den
                hit = (den != 0) & (t >= 0) & (t < 1) & (u >= 0) & (u < 1)
                total += int(np.count_nonzero(hit))
        pos = stop
    return total


def crossing_counts(frames, offsets, stride: int = 1) -> np.ndarray:
    """:func:`crossings` of every ``stride``-th frame (others −1; first and last always)."""
    z = _frames2d(frames)
    f = z.shape[0]
    out = np.full(f, -1, dtype=np.int64)
    for i in sorted(set(range(0, f, max(int(stride), 1))) | {f - 1}):
        out[i] = crossings(z[i], offsets)
    return out


def _contour_distance(dz: np.ndarray, o: np.ndarray) -> np.ndarray:
    # per contour d (k ≠ 0) = mean |Δz|² − |mean Δz|² (Parseval, MATH.md §3), summed
    sizes = np.diff(o)
    ms = np.add.reduceat(np.abs(dz) ** 2, o[:-1], axis=1) / sizes
    mean = np.add.reduceat(dz, o[:-1], axis=1) / sizes
    return np.maximum(ms - np.abs(mean) ** 2, 0.0).sum(axis=1)


class CompoundQuality(NamedTuple):
    """Per-frame measures of a compound sequence (F each, ``step`` F − 1)."""

    area: np.ndarray
    perimeter: np.ndarray
    crossings: np.ndarray
    from_start: np.ndarray
    to_end: np.ndarray
    total: float
    step: np.ndarray


def compound_quality(frames, offsets, holes=None, crossings: bool = True,
                     stride: int = 1) -> CompoundQuality:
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
    return CompoundQuality(filled_areas(z, o), compound_perimeters(z, o), cross, d0, d1,
                           float(d0[-1]), step)
