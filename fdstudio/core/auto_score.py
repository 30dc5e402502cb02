"""``auto``'s score of what a designer sees (docs/math.md §21), numpy and shapely.

A candidate (a setting and a clock) is ranked by

1. its *path crossing frames*: the in-between points ``j = 1 … FINE·Q − 1`` of its fine
   path (:func:`fine_settings`: the same mode at ``FINE·Q`` steps, so every frame is
   one of its points) that cross — within a contour, or between two contours that do
   not already meet in a key (:func:`meeting_pairs`) — plus, on the visual clock,
   the in-between frames that cross (those are not points of the fine grid);
2. then its penalty ``W_EVEN·max(E − 1, 0) + W_SNAP·max(E − 2, 0) + W_AREA·D``
   (:func:`penalty`): ``E`` is Q ×
   the largest step's share of the whole visual change (1: perfectly even), ``D`` the
   largest distance of a frame's filled area from the straight blend of the keys' areas,
   over the larger key area;
3. then the smoothness, then the fixed order of the candidates.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any, NamedTuple

import numpy as np

from .auto_cross import _BLOCK, block_order
from .compound_quality import filled_areas
from .pacing import FINE, largest_step_share, regions
from .phase import default_phases
from .quality import crossing_counts
from .quality import crossing_rows as quality_rows

__all__ = ["W_EVEN", "W_SNAP", "W_AREA", "PathScore", "fine_settings", "meeting_pairs",
           "crossing_rows", "bounded_rows", "area_deviation", "evenness", "penalty", "path_score"]

#: The penalty's weight on unevenness ``max(E − 1, 0)`` (docs/math.md §21).
W_EVEN = 1.0
#: The penalty's weight on unevenness past the target, ``max(E − 2, 0)`` (docs/math.md
#: §21): a largest step more than twice the mean reads as a snap.
W_SNAP = 4.0
#: The penalty's weight on the area deviation ``D`` (docs/math.md §21): a 25 % deviation
#: costs as much as a largest step twice the mean (E = 2).
W_AREA = 4.0


class PathScore(NamedTuple):
    """What :func:`path_score` measures of one candidate's frames and fine path."""

    path_crossings: int
    evenness: float
    area_deviation: float
    penalty: float


def fine_settings(settings: Mapping[str, Any], frames: int, k: int = FINE) -> dict[str, Any]:
    """``interpolate`` keywords for ``k·Q`` steps giving, at every k-th point, the frames
    of ``settings`` at Q steps (to rounding) and in between the same path: casting's
    phases scaled by k; ``frame_nu``'s strength 1/ν² interpolated linearly between the
    frames (the ends untouched); the clock (``pacing``) and the area ramp (``area``, a
    similarity of each frame: docs/math.md §22) left out — they re-time and rescale the
    path's points, they do not change which of them cross."""
    out = {key: v for key, v in settings.items()
           if key not in ("phases", "frame_nu", "pacing", "area")}
    if out.get("mode") == "cast":
        phases = settings.get("phases")
        phases = default_phases(frames) if phases is None else phases
        out["phases"] = [int(p) * k for p in phases]
    elif "phases" in settings:
        out["phases"] = settings["phases"]
    nus = settings.get("frame_nu")
    if nus is not None:
        beta = np.array([0.0 if v is None else 1.0 / float(v) ** 2 for v in nus])
        fine = np.interp(np.arange(k * (len(nus) - 1) + 1) / k, np.arange(len(nus)), beta)
        out["frame_nu"] = [None if b <= 0 else float(1.0 / np.sqrt(b)) for b in fine]
        out["frame_nu"][0] = out["frame_nu"][-1] = None
    return out


def _pair_between(z: np.ndarray, o: np.ndarray, j: int, k: int) -> np.ndarray:
    a, b = z[:, o[j]:o[j + 1]], z[:, o[k]:o[k + 1]]
    both = crossing_counts(np.concatenate((a, b), axis=1),
                           np.array([0, a.shape[1], a.shape[1] + b.shape[1]]))
    return both - crossing_counts(a) - crossing_counts(b)


def meeting_pairs(keys: np.ndarray, offsets) -> list[tuple[int, int]]:
    """The contour pairs whose crossings do not count: those that already meet in a key
    (``keys``: the two key frames), as the benchmark's judge leaves them out."""
    if offsets is None or len(offsets) < 3:
        return []
    o = np.asarray(offsets, dtype=np.int64)
    z = np.asarray(keys, dtype=complex)
    c = o.size - 1
    total = crossing_counts(z, o)
    if not total.any():
        return []
    return [(j, k) for j in range(c) for k in range(j + 1, c) if _pair_between(z, o, j, k).any()]


def bounded_rows(frames: np.ndarray, limit: int | None, offsets=None,
                 exempt: list[tuple[int, int]] | None = None) -> tuple[np.ndarray, bool]:
    """:func:`crossing_rows` of a sequence, block by block, stopping once more than
    ``limit`` in-between rows cross (None: no limit). Returns the rows (those past the
    stop read False) and whether every row was checked."""
    z = np.asarray(frames, dtype=complex)
    if limit is None:
        return crossing_rows(z, offsets, exempt), True
    out = np.zeros(z.shape[0], dtype=bool)
    starts = block_order(z.shape[0])
    for n, a in enumerate(starts):
        out[a:a + _BLOCK] = crossing_rows(z[a:a + _BLOCK], offsets, exempt)
        if np.count_nonzero(out[1:-1]) > limit and n + 1 < len(starts):
            return out, False
    return out, True


def crossing_rows(frames: np.ndarray, offsets=None,
                  exempt: list[tuple[int, int]] | None = None) -> np.ndarray:
    """Whether each frame crosses (within a contour, or between two contours not in
    ``exempt``), shape (F,)."""
    z = np.asarray(frames, dtype=complex)
    if offsets is None or len(offsets) < 3:
        return crossing_counts(z) > 0
    o = np.asarray(offsets, dtype=np.int64)
    if np.diff(o).min() >= 3:  # each part swept only where GEOS cannot clear it
        return quality_rows(z, o, exempt or ())
    total = crossing_counts(z, o)
    for j, k in exempt or ():
        total = total - _pair_between(z, o, j, k)
    return total > 0


def _holes(z: np.ndarray, o: np.ndarray | None) -> np.ndarray | None:
    if o is None or o.size < 3:
        return None
    nxt = np.arange(1, z.shape[1] + 1)
    nxt[o[1:] - 1] = o[:-1]
    cr = 0.5 * np.imag(np.conj(z[0]) * z[0, nxt])
    return np.add.reduceat(cr, o[:-1]) < 0


def filled(frames: np.ndarray, offsets=None, crossing: np.ndarray | None = None) -> np.ndarray:
    """The filled area of every frame: the shoelace (compound: :func:`filled_areas`) where
    a frame does not cross, shapely's region (:func:`fdstudio.core.pacing.regions`) where
    it does (``crossing``: per frame; None: every frame as if it did not)."""
    z = np.asarray(frames, dtype=complex)
    o = None if offsets is None else np.asarray(offsets, dtype=np.int64)
    if o is None or o.size < 3:
        w = np.roll(z, -1, axis=1)
        out = np.abs(0.5 * (z.real * w.imag - w.real * z.imag).sum(axis=1))
    else:
        out = np.abs(filled_areas(z, o, _holes(z, o)))
    rows = np.zeros(0, dtype=np.int64) if crossing is None else np.flatnonzero(crossing)
    if rows.size:
        import shapely

        x0, x1, y0, y1 = z.real.min(), z.real.max(), z.imag.min(), z.imag.max()
        side = float(max(x1 - x0, y1 - y0)) or 1.0
        box = (complex(0.5 * (x0 + x1), 0.5 * (y0 + y1)), side)
        reg = regions(z[rows], o, _holes(z, o) if o is not None else None, box)
        out[rows] = shapely.area(reg) * side * side
    return out


def area_deviation(areas: np.ndarray, s: np.ndarray) -> float:
    """``D``: the largest |A(q) − ((1 − s)·A(0) + s·A(Q))| over the in-between frames, over
    the larger key area (0 for a sequence without in-betweens or without area)."""
    a = np.asarray(areas, dtype=float)
    scale = max(a[0], a[-1])
    if a.size < 3 or scale <= 0:
        return 0.0
    ramp = (1.0 - s) * a[0] + s * a[-1]
    return float(np.abs(a - ramp)[1:-1].max() / scale)


def evenness(frames: np.ndarray, offsets=None) -> float:
    """``E``: Q × the largest step's share of the whole visual change
    (:func:`fdstudio.core.pacing.largest_step_share`); 1 is perfectly even."""
    z = np.asarray(frames, dtype=complex)
    o = None if offsets is None else np.asarray(offsets, dtype=np.int64)
    return (z.shape[0] - 1) * largest_step_share(z, o, _holes(z, o))


def penalty(even: float, deviation: float) -> float:
    """``W_EVEN·max(E − 1, 0) + W_SNAP·max(E − 2, 0) + W_AREA·D`` (docs/math.md §21)."""
    return (W_EVEN * max(even - 1.0, 0.0) + W_SNAP * max(even - 2.0, 0.0)
            + W_AREA * deviation)


def path_score(frames: np.ndarray, fine: np.ndarray | None, s: np.ndarray, offsets=None,
               exempt: list[tuple[int, int]] | None = None, on_grid: bool = True,
               fine_rows: np.ndarray | None = None,
               limit: tuple[float, float] | None = None) -> PathScore:
    """The whole score of one candidate: ``frames`` (Q + 1, N) as shown, ``fine`` its
    path at ``FINE·Q`` steps. ``on_grid``: the frames are points of the fine grid (the
    paper's clock); otherwise (the visual clock) their own crossings count as well.
    ``fine_rows``: the fine path's crossing rows when already known (``fine`` may then
    be None). ``limit``: the best (path crossings, penalty) found so far; a candidate
    with more path crossings, or as many and ``W_AREA·D`` alone above that penalty,
    cannot win, and its ``E`` (shapely on every step) is not measured: evenness and
    penalty are then NaN."""
    if fine_rows is None:
        if fine is None:
            raise ValueError("path_score needs the fine path or its crossing rows")
        rows = crossing_rows(fine, offsets, exempt)
    else:
        rows = fine_rows
    path = int(np.count_nonzero(rows[1:-1]))
    f = np.asarray(frames).shape[0]
    if on_grid and rows.size == FINE * (f - 1) + 1:
        own = rows[::FINE]  # the frames are those fine points (to rounding)
    else:
        own = crossing_rows(frames, offsets, exempt)
    if not on_grid:
        path += int(np.count_nonzero(own[1:-1]))
    dev = area_deviation(filled(frames, offsets, own), s)
    if limit is not None and (path > limit[0] or (
            path == limit[0] and W_AREA * dev > limit[1] * (1 + 1e-9) + 1e-12)):
        return PathScore(path, float("nan"), dev, float("nan"))
    even = evenness(frames, offsets)
    return PathScore(path, even, dev, penalty(even, dev))
