"""The one judge of the quality benchmark (benchmarks/bench_quality.py, issue 25 item 5).

Every tool's sequence — FD Studio's, flubber's, GSAP MorphSVG's — is judged here the same
way, from its frames alone: a complex array ``(F, N)`` with a layout ``offsets`` (C + 1
ints; contour j of every frame is ``frames[:, offsets[j]:offsets[j + 1]]``), the first
and last frames the two keys.

- **Crossings** are FD Studio's own counter, :func:`fdstudio.core.quality.crossing_counts`
  (every pair of edges that meet; neighbours within a contour excepted; a zero-length
  edge meets nothing), split into crossings *within* contours and *between* contours.
  A pair of contours that already meet in a key (frame 0 or the last frame, in the tool's
  own layout) is left out of the between count: only crossings the morph makes count.
- **Regions** are shapely's: a frame's filled region is the even-odd rule of all its
  contours (each ring made valid by shapely's ``make_valid``, the rings combined by
  symmetric difference). A *step* is the area of the symmetric difference of two
  consecutive frames' regions, in box units (the artboard's height is 1).
- **Evenness**: the largest step over the mean step; the *snap share* the largest step
  over their sum (a morph whose every step is equal has 1 and 1/Q).
- **Area deviation**: the largest |A(q) − ((1 − q/Q)·A(0) + q/Q·A(Q))| over the in-between
  frames, over max(A(0), A(Q)), with A the area of the region.
"""

from __future__ import annotations

from functools import reduce
from typing import NamedTuple

import numpy as np
import shapely

from fdstudio.core.quality import crossing_counts

__all__ = ["FINE", "Judged", "crossings", "regions", "steps", "evenness", "snap_share",
           "area_deviation", "judge", "layout_of"]

#: The fine grid: this many times as many steps as the frames (t = j / (FINE·Q)).
FINE = 8
#: A step carrying more than this share of the whole change is a snap.
SNAP = 0.25


def layout_of(contours_per_frame) -> tuple[np.ndarray, np.ndarray]:
    """(frames (F, N), offsets (C + 1)) from F frames of C contours each (complex arrays,
    contour j the same length in every frame)."""
    frames = [list(f) for f in contours_per_frame]
    if not frames or not frames[0]:
        raise ValueError("no frames, or a frame without contours")
    sizes = [np.asarray(z).size for z in frames[0]]
    for k, f in enumerate(frames):
        if [np.asarray(z).size for z in f] != sizes:
            raise ValueError(f"frame {k} has contours of {[np.asarray(z).size for z in f]} "
                             f"vertices, frame 0 of {sizes}: the layout must not change")
    z = np.array([np.concatenate([np.asarray(c, dtype=complex) for c in f]) for f in frames])
    return z, np.concatenate(([0], np.cumsum(sizes))).astype(np.int64)


def _contour(z: np.ndarray, o: np.ndarray, j: int) -> np.ndarray:
    return z[:, o[j]:o[j + 1]]


def _pair_between(z: np.ndarray, o: np.ndarray, j: int, k: int,
                  own: list[np.ndarray]) -> np.ndarray:
    """Crossings between contours j and k in every frame of ``z``."""
    a, b = _contour(z, o, j), _contour(z, o, k)
    both = crossing_counts(np.concatenate((a, b), axis=1),
                           np.array([0, a.shape[1], a.shape[1] + b.shape[1]]))
    return both - own[j] - own[k]


def crossings(frames, offsets=None) -> tuple[np.ndarray, np.ndarray, list[tuple[int, int]]]:
    """Crossings within contours and between contours of every frame, (F,) each, and the
    contour pairs left out of the between count because they meet in a key already."""
    z = np.asarray(frames, dtype=complex)
    if z.ndim != 2:
        raise ValueError(f"frames must be (F, N), got {z.shape}")
    o = (np.array([0, z.shape[1]]) if offsets is None
         else np.asarray(offsets, dtype=np.int64))
    c = o.size - 1
    own = [crossing_counts(_contour(z, o, j)) for j in range(c)]
    within = np.sum(own, axis=0) if own else np.zeros(z.shape[0], dtype=np.int64)
    if c < 2:
        return within, np.zeros_like(within), []
    between = crossing_counts(z, o) - within
    keys = z[[0, -1]]
    key_own = [crossing_counts(_contour(keys, o, j)) for j in range(c)]
    exempt = [(j, k) for j in range(c) for k in range(j + 1, c)
              if _pair_between(keys, o, j, k, key_own).any()]
    for j, k in exempt:
        between = between - _pair_between(z, o, j, k, own)
    return within, between, exempt


def _ring_region(xy: np.ndarray):
    """The region a closed ring bounds under the even-odd rule (empty if degenerate)."""
    if np.unique(xy, axis=0).shape[0] < 3:
        return shapely.Polygon()
    g = shapely.make_valid(shapely.Polygon(xy))
    parts = [p for p in shapely.get_parts(g)
             if p.geom_type in ("Polygon", "MultiPolygon") and not p.is_empty]
    return shapely.union_all(parts) if parts else shapely.Polygon()


def regions(frames, offsets=None) -> np.ndarray:
    """Each frame's filled region (even-odd over all contours), shapely geometries (F,)."""
    z = np.asarray(frames, dtype=complex)
    o = (np.array([0, z.shape[1]]) if offsets is None
         else np.asarray(offsets, dtype=np.int64))
    out = np.empty(z.shape[0], dtype=object)
    for f in range(z.shape[0]):
        rings = [_ring_region(np.column_stack([z[f, a:b].real, z[f, a:b].imag]))
                 for a, b in zip(o[:-1], o[1:], strict=True)]
        out[f] = reduce(shapely.symmetric_difference, rings)
    return out


def steps(regions_: np.ndarray) -> np.ndarray:
    """Area of the symmetric difference of consecutive regions, (F − 1,)."""
    r = np.asarray(regions_, dtype=object)
    return shapely.area(shapely.symmetric_difference(r[:-1], r[1:])).astype(float)


def evenness(step: np.ndarray) -> float:
    """Largest step over the mean step (1: perfectly even; Q: everything in one step)."""
    s = np.asarray(step, dtype=float)
    mean = float(s.mean())
    return float(s.max() / mean) if mean > 0 else 1.0


def snap_share(step: np.ndarray) -> float:
    """The largest step's share of all the steps (1/Q: perfectly even)."""
    s = np.asarray(step, dtype=float)
    total = float(s.sum())
    return float(s.max() / total) if total > 0 else 0.0


def area_deviation(regions_: np.ndarray) -> float:
    """Largest distance of an in-between frame's area from the linear ramp of the keys'
    areas, over the larger key area."""
    a = shapely.area(np.asarray(regions_, dtype=object)).astype(float)
    t = np.linspace(0.0, 1.0, a.size)
    ramp = (1.0 - t) * a[0] + t * a[-1]
    scale = max(a[0], a[-1])
    if a.size < 3 or scale <= 0:
        return 0.0
    return float(np.abs(a - ramp)[1:-1].max() / scale)


class Judged(NamedTuple):
    """One tool's sequence of one pair, judged."""

    frame_within: int      # frames 1 … Q − 1 with a crossing within a contour
    frame_between: int     # … with a crossing between contours (not meeting in the keys)
    path_within: int       # fine-grid frames 1 … FINE·Q − 1 with a crossing within
    path_between: int      # … between contours
    evenness: float        # largest step / mean step (frames)
    snap: float            # largest step / all steps
    area_deviation: float  # from the linear ramp (frames)
    exempt: int            # contour pairs that meet in a key already

    @property
    def frames_free(self) -> bool:
        return self.frame_within == 0 and self.frame_between == 0

    @property
    def path_free(self) -> bool:
        return self.path_within == 0 and self.path_between == 0


def judge(frames, fine, offsets=None) -> Judged:
    """Judge a sequence: ``frames`` (Q + 1, N) at t = q/Q and ``fine`` (FINE·Q + 1, N) at
    t = j/(FINE·Q), one layout ``offsets``. Crossings of the frames come from ``frames``,
    those of the whole path from ``fine``; evenness and area from ``frames``."""
    z = np.asarray(frames, dtype=complex)
    zf = np.asarray(fine, dtype=complex)
    if z.shape[1] != zf.shape[1]:
        raise ValueError(f"frames and fine grid differ in layout: {z.shape} and {zf.shape}")
    w, b, exempt = crossings(z, offsets)
    fw, fb, _ = crossings(zf, offsets)
    reg = regions(z, offsets)
    st = steps(reg)
    return Judged(int(np.count_nonzero(w[1:-1])), int(np.count_nonzero(b[1:-1] > 0)),
                  int(np.count_nonzero(fw[1:-1])), int(np.count_nonzero(fb[1:-1] > 0)),
                  evenness(st), snap_share(st), area_deviation(reg), len(exempt))
