"""Quality curves along a morph: area, perimeter, self-intersections, progress (numpy only).

No morphing tool shows these; the timeline plots them per frame and flags the frames
that cross themselves. Everything works on a sequence ``frames`` of shape (F, N)
(complex vertices, one closed polygon a row) and is vectorised over frames where the
maths allows; :func:`self_intersections` is an x-sweep over segment bounding boxes, so
a smooth 4096-vertex frame costs a few milliseconds, not the N² of testing every pair.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

__all__ = [
    "FrameQuality",
    "areas",
    "perimeters",
    "self_intersections",
    "self_intersection_counts",
    "progress_distances",
    "step_distances",
    "frame_quality",
]

#: Candidate segment pairs tested at once (bounds memory: ~80 bytes a pair).
_CHUNK = 1 << 21
#: Frames processed at once by the vectorised per-frame measures.
_FRAME_CHUNK = 64


def _frames(frames) -> np.ndarray:
    z = np.asarray(frames, dtype=complex)
    if z.ndim == 1:
        z = z[None, :]
    if z.ndim != 2:
        raise ValueError(f"frames must be (F, N) complex, got shape {z.shape}")
    return z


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
    x (one ``searchsorted``); those are then filtered by y-overlap and tested exactly.
    """
    z = np.asarray(z, dtype=complex).ravel()
    n = z.size
    if n < 4:
        return 0
    a = z
    b = np.roll(z, -1)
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
        # take sorted positions [pos, stop) holding about _CHUNK candidate pairs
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
            d = np.abs(si - sj)
            keep &= (d != 1) & (d != n - 1)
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


def self_intersection_counts(frames, stride: int = 1) -> np.ndarray:
    """:func:`self_intersections` of every ``stride``-th frame, shape (F,).

    Frames skipped by ``stride`` are −1 (not computed); the first and last frames are
    always computed.
    """
    z = _frames(frames)
    f = z.shape[0]
    out = np.full(f, -1, dtype=np.int64)
    idx = set(range(0, f, max(int(stride), 1))) | {f - 1}
    for i in sorted(idx):
        out[i] = self_intersections(z[i])
    return out


def _variance_distance(dz: np.ndarray) -> np.ndarray:
    # d(c, c') over k ≠ 0 = (1/N) Σ|z − z'|² − |c(0) − c'(0)|² (Parseval, MATH.md §3):
    # the variance of the vertex differences, no FFT needed
    return np.mean(np.abs(dz) ** 2, axis=1) - np.abs(np.mean(dz, axis=1)) ** 2


def progress_distances(frames) -> tuple[np.ndarray, np.ndarray, float]:
    """``d(c_0, c_q)``, ``d(c_q, c_Q)`` for every frame, and ``D = d(c_0, c_Q)`` (k ≠ 0).

    For HFS with the complex α these are exactly ``S(q)`` and ``D − S(q)`` (MATH.md §7).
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
    """Per-frame measures of a sequence (all arrays of length F, ``step`` of F − 1)."""

    area: np.ndarray
    perimeter: np.ndarray
    crossings: np.ndarray
    from_start: np.ndarray
    to_end: np.ndarray
    total: float
    step: np.ndarray


def frame_quality(frames, crossings: bool = True, stride: int = 1) -> FrameQuality:
    """Everything the timeline plots, in one call (``crossings=False`` leaves them −1)."""
    z = _frames(frames)
    d0, d1, total = progress_distances(z)
    cross = (
        self_intersection_counts(z, stride)
        if crossings
        else np.full(z.shape[0], -1, dtype=np.int64)
    )
    return FrameQuality(areas(z), perimeters(z), cross, d0, d1, total, step_distances(z))
