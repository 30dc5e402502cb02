"""``auto``'s search under the path score (``scoring="path"``, docs/math.md §21).

:func:`search` ranks the candidates of :func:`fdstudio.core.auto.candidate_settings`
on one contour pair, each under every clock of :data:`VARIANTS`, with
:mod:`fdstudio.core.auto_score`, and stops early where a candidate cannot win:

- every candidate's frames are computed and scored as v0.2 did (crossings per frame,
  signed area, smoothness: cheap); the fine grid holds the frames, so a candidate's
  crossing frames bound its path crossings from below, and the shoelace area deviation
  of crossing-free frames is its exact ``D``, so ``W_AREA·D`` bounds its penalty;
- candidates go in the order of those bounds; one whose bound is already worse than
  the best found is not computed further (no fine path, no shapely);
- the visual clock (:func:`fdstudio.core.pacing.pace`, the expensive part: shapely on
  the whole fine path) is tried for the :data:`VISUAL_TRIES` best candidates of the
  paper's clock at the fewest path crossings (its evenness is then about 1, so what
  decides between them is their path and area).

Variants: each candidate's settings get the keywords of each variant in turn
(:data:`VARIANTS`, the paper's clock first); another dimension (a way of keeping the
area, say) is one more entry there and in :func:`_variant`.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import numpy as np

from . import auto_score as sc
from .area_ramp import ramp_areas
from .pacing import FINE, pace
from .quality import sequence_score

__all__ = ["VARIANTS", "VISUAL_TRIES", "search"]

#: The variants every candidate is considered under, as extra interpolate keywords,
#: in the fixed order (ties go to the earlier): the paper's clock, then the eye's.
VARIANTS: tuple[tuple[str, dict[str, Any]], ...] = (
    ("", {}),
    ("even pacing", {"pacing": "visual"}),
    ("true area", {"area": "ramp"}),
    ("even pacing, true area", {"pacing": "visual", "area": "ramp"}),
)
#: How many of the best candidates on the paper's clock are also paced evenly.
VISUAL_TRIES = 2
#: ``vary_nu``: how many candidates get a varying cut-off fitted to their path.
VARY_TRIES = 3

Call = Callable[[np.ndarray, np.ndarray, int, dict[str, Any]], np.ndarray]


def _sig(x: float) -> float:
    return float(f"{x:.9g}")


def _variant(z0: np.ndarray, zq: np.ndarray, q: int, settings: dict[str, Any],
             extra: dict[str, Any], frames: np.ndarray, s: np.ndarray
             ) -> tuple[np.ndarray, bool]:
    """The frames of ``settings`` under variant ``extra`` (from its paper-clock frames),
    exactly as ``interpolate(z0, zq, q, **settings, **extra)`` computes them (pacing, then
    the area ramp on the law ``s``, docs/math.md §22: a similarity of each frame, so its
    crossings are the path's), and whether they are points of the fine grid."""
    out, on_grid = frames, True
    if extra.get("pacing") == "visual":
        out = pace([z0], [zq], (0, z0.size), (False,), q, settings, frames,
                   law=settings).frames
        on_grid = False
    if extra.get("area") == "ramp":
        out, on_grid = ramp_areas(out, s), False
    return out, on_grid


def search(z0: np.ndarray, zq: np.ndarray, q: int, labelled: list[tuple[str, dict[str, Any]]],
           s: np.ndarray, call: Call, fit: Callable[..., list | None] | None,
           make: Callable[..., Any], keep: bool, variants: bool = True):
    """Rows ``(key, index, Candidate)`` best first, frames by index (the best's, or every
    row's with ``keep``) and, with ``keep``, each row's crossing rows of its frames.

    ``call(z0, zq, Q, settings)`` computes a fixed mode's frames; ``fit(z0, zq, Q,
    settings, fine_rows)`` returns a ``frame_nu`` list for ``vary_nu`` (None: off);
    ``make(**fields)`` builds a :class:`~fdstudio.core.auto.Candidate`; ``variants``
    False: the paper's clock only (a contour pair of a compound shape, whose clock is
    the whole shape's).
    """
    n = len(labelled)
    outs: list[np.ndarray] = []
    base: list[Any] = []
    for _, settings in labelled:
        out = call(z0, zq, q, settings)
        outs.append(out)
        base.append(sequence_score(out, s=s))
    bound = []
    for i, b in enumerate(base):
        d = sc.area_deviation(sc.filled(outs[i]), s) if b.crossing_frames == 0 else 0.0
        bound.append((b.crossing_frames, sc.W_AREA * d))
    order = sorted(range(n), key=lambda i: (bound[i], i))
    rows: dict[int, tuple[Any, Any]] = {}
    fine_rows: dict[int, np.ndarray] = {}
    best: tuple | None = None
    best_i = -1

    def beaten(lo: tuple[int, float]) -> bool:
        if best is None:
            return False
        if lo[0] != best[0]:
            return lo[0] > best[0]
        return lo[1] > best[1] * (1 + 1e-9) + 1e-12

    def scored(i: int, label: str, settings: dict[str, Any], frames: np.ndarray,
               ps: sc.PathScore, b) -> tuple[tuple | None, Any]:
        whole = not np.isnan(ps.penalty)
        cand = make(label=label, settings=settings, crossing_frames=b.crossing_frames,
                    crossings=b.crossings, area_deviation=b.area_deviation,
                    smoothness=b.smoothness, path_crossings=ps.path_crossings,
                    evenness=ps.evenness if whole else None,
                    filled_deviation=ps.area_deviation,
                    penalty=ps.penalty if whole else None, scoring="path")
        return (cand.key() if whole else None), cand


    for i in order:
        label, settings = labelled[i]
        b = base[i]
        if beaten(bound[i]):
            rows[i] = (None, make(label=label, settings=settings,
                                  crossing_frames=b.crossing_frames, crossings=b.crossings,
                                  area_deviation=b.area_deviation, smoothness=b.smoothness,
                                  scoring="path"))
            continue
        fine = call(z0, zq, FINE * q, sc.fine_settings(settings, q))
        fr, whole = sc.bounded_rows(fine, None if best is None else int(best[0]))
        path = int(np.count_nonzero(fr[1:-1]))
        if whole:
            fine_rows[i] = fr
        if not whole or beaten((path, 0.0)):
            rows[i] = (None, make(label=label, settings=settings,
                                  crossing_frames=b.crossing_frames, crossings=b.crossings,
                                  area_deviation=b.area_deviation, smoothness=b.smoothness,
                                  path_crossings=path, scoring="path"))
            continue
        ps = sc.path_score(outs[i], fine, s, fine_rows=fr, limit=None if best is None else best[:2])
        rows[i] = scored(i, label, settings, outs[i], ps, b)
        key = rows[i][0]
        if key is not None and (best is None or (key, i) < (best, best_i)):
            best, best_i = key, i
    # the other variants, for the best few on the paper's clock
    assert best is not None
    top = sorted((r[0], i) for i, r in rows.items() if r[0] is not None and r[0][0] == best[0])
    extra_rows: list[tuple[Any, Any, np.ndarray]] = []
    for _, i in top[:VISUAL_TRIES if variants else 0]:
        label, settings = labelled[i]
        for vlabel, extra in VARIANTS[1:]:
            frames, on_grid = _variant(z0, zq, q, settings, extra, outs[i], s)
            ps = sc.path_score(frames, np.zeros((0, z0.size), dtype=complex), s,
                               on_grid=on_grid, fine_rows=fine_rows[i],
                               limit=_limit_of(extra_rows, best))
            b = sequence_score(frames, s=s)
            key, cand = scored(i, f"{label}, {vlabel}", dict(settings, **extra), frames, ps, b)
            extra_rows.append((key, cand, frames))
    table: list[tuple[Any, int, Any]] = []
    frames_of: dict[int, np.ndarray] = {}
    for i in range(n):
        key, cand = rows[i]
        table.append((key, i, cand))
        frames_of[i] = outs[i]
    for key, cand, frames in extra_rows:
        frames_of[len(table)] = frames
        table.append((key, len(table), cand))
    # vary_nu: a varying cut-off fitted along the path, for the best that still cross
    if fit is not None and q >= 2 and _best(table)[0][0] > 0:
        # the best two that cross, and the first candidate (linear on the shape as
        # given: even and area-true where a fit uncrosses it)
        crossing = [r for r in sorted(_scored_rows(table))
                    if r[0][0] > 0 and "pacing" not in r[2].settings
                    and "area" not in r[2].settings][:VARY_TRIES - 1]
        first = table[0]
        if first[1] not in [r[1] for r in crossing] and (
                first[2].path_crossings is None or first[2].path_crossings > 0):
            crossing.append(first)
        for _key, i, cand in crossing:
            fitted = fit(z0, zq, q, cand.settings, fine_rows.get(i))
            if fitted is None:
                continue
            settings = dict(cand.settings, frame_nu=fitted[0])
            frames = call(z0, zq, q, settings)
            ps = sc.path_score(frames, np.zeros((0, z0.size), dtype=complex), s,
                               fine_rows=fitted[1], limit=_limit_of(table, None))
            b = sequence_score(frames, s=s)
            key, new = scored(len(table), f"{cand.label}, varying ν", settings, frames, ps, b)
            frames_of[len(table)] = frames
            table.append((key, len(table), new))
    # every row by its key (what was not measured ranks after what was), then the order
    ordered = sorted(((r[2].key(), r[1], r[2]) for r in table), key=lambda r: (r[0], r[1]))
    per = {}
    if keep:
        per = {i: sc.crossing_rows(z).astype(np.int64) for i, z in frames_of.items()}
        return ordered, frames_of, per
    top_i = ordered[0][1]
    return ordered, {top_i: frames_of[top_i]}, per


def _limit_of(rows, best: tuple | None) -> tuple[float, float] | None:
    """The best (path crossings, penalty) among ``rows`` (and ``best``)."""
    keys = [r[0] for r in rows if r[0] is not None] + ([best] if best is not None else [])
    if not keys:
        return None
    top = min(keys)
    return (top[0], top[1])


def _scored_rows(table):
    return [r for r in table if r[0] is not None]


def _best(table):
    return min(_scored_rows(table))
