"""``auto`` on a compound shape under the path score (docs/math.md §21).

:func:`choose_path` is the whole-shape step of :func:`fdstudio.core.auto.choose_pairs`
with ``scoring="path"``: the assignments (a candidate per contour pair) that v0.2 scored
— each pair its own best, each mode candidate for every pair, a bounded repair of the
pairs a crossing involves — are ranked by the path score of the whole shape: the points
of the whole shape's fine path that cross (within a contour, or between two contours that
do not already meet in a key), then the penalty, then smoothness, then the order tried.

Each pair's fine path is computed once per candidate and put together per assignment;
the whole shape's crossing check stops once it has found more crossing points than the
best (:func:`fdstudio.core.auto_score.bounded_rows`), and E (shapely) is measured only
where the area deviation alone does not already lose. ``place`` (a function of whole-
shape frames) is applied to the frames and to the fine path before every score and to
the result.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from typing import Any

import numpy as np

from . import auto_score as sc
from .compound_quality import contour_crossings
from .pacing import FINE
from .quality import sequence_score

__all__ = ["REPAIR_SCORES", "choose_path"]

#: The most whole-shape path scores the repair may spend.
REPAIR_SCORES = 8
#: Rounds of the repair.
_ROUNDS = 2

Place = Callable[[np.ndarray], np.ndarray]


def choose_path(z0s: Sequence[np.ndarray], zqs: Sequence[np.ndarray], o: np.ndarray, q: int,
                s: np.ndarray, searches: list, labels: list[str], call: Callable[..., Any],
                make: Callable[..., Any], place: Place | None):
    """(frames, the winner's row, every whole-shape row scored best first).

    ``searches``: per pair, :func:`fdstudio.core.auto._search`'s rows, frames and
    crossings; ``labels``: the mode candidates' labels (the uniform assignments);
    ``call``: a fixed mode's frames; ``make``: builds a ShapeCandidate."""
    c = len(searches)
    cands = [{r[1]: r[2] for r in rows} for rows, _, _ in searches]
    own = [rows[0][1] for rows, _, _ in searches]
    fines: dict[tuple[int, int], np.ndarray] = {}
    nt = int(o[-1])

    def frames_of(assign: list[int]) -> np.ndarray:
        out = np.empty((q + 1, nt), dtype=complex)
        for j, i in enumerate(assign):
            out[:, o[j]:o[j + 1]] = searches[j][1][i]
        return out if place is None else place(out)

    def fine_of(assign: list[int]) -> np.ndarray:
        out = np.empty((FINE * q + 1, nt), dtype=complex)
        for j, i in enumerate(assign):
            if (j, i) not in fines:
                fines[(j, i)] = call(z0s[j], zqs[j], FINE * q,
                                     sc.fine_settings(cands[j][i].settings, q))
            out[:, o[j]:o[j + 1]] = fines[(j, i)]
        return out if place is None else place(out)

    exempt = sc.meeting_pairs(frames_of(own)[[0, -1]], o)
    scored: list[tuple[tuple, int, Any, list[int], np.ndarray | None]] = []
    best: list[Any] = [None]  # (key, index, row, assign, fine crossing rows)

    def bound(assign: list[int]) -> int:
        """In-between frames some pair crosses alone: a lower bound of the path
        crossings (the frames are fine points), without ``place`` (which may move a
        contour against itself)."""
        if place is not None:
            return 0
        hit = np.zeros(q + 1, dtype=bool)
        for j, i in enumerate(assign):
            hit |= searches[j][2][i] > 0
        return int(np.count_nonzero(hit[1:-1]))

    def score(label: str, assign: list[int]) -> None:
        top = best[0]
        limit = None if top is None else top[0]
        if limit is not None and bound(assign) > limit[0]:
            return
        fine = fine_of(assign)
        rows, whole = sc.bounded_rows(fine, None if limit is None else int(limit[0]), o, exempt)
        if not whole:
            return
        frames = frames_of(assign)
        ps = sc.path_score(frames, fine, s, o, exempt, fine_rows=rows,
                           limit=None if limit is None else limit[:2])
        if np.isnan(ps.penalty):
            return
        base = sequence_score(frames, o, s=s)
        row = make(label, tuple(cands[j][i].settings for j, i in enumerate(assign)),
                   base.crossing_frames, base.crossings, base.area_deviation, base.smoothness,
                   ps.path_crossings, ps.evenness, ps.area_deviation, ps.penalty, "path")
        entry = (row.key(), len(scored), row, list(assign), rows)
        scored.append(entry)
        if top is None or entry[:2] < top[:2]:
            best[0] = entry

    score("each pair its best", own)
    by_label = [{cd.label: i for i, cd in cand.items()} for cand in cands]
    for label in labels:
        assign = [lab.get(label, own[j]) for j, lab in enumerate(by_label)]
        if assign != own:
            score(f"every pair {label}", assign)
    budget = REPAIR_SCORES
    for _ in range(_ROUNDS):
        top = best[0]
        if top[0][0] == 0 or budget <= 0:
            break
        fine = fine_of(top[3])
        crossing = np.flatnonzero(top[4])
        involved = contour_crossings(fine[crossing], o).any(axis=0) if crossing.size else \
            np.zeros(c, dtype=bool)
        changed = False
        for j in np.flatnonzero(involved).tolist():
            for _key, i, cand in searches[j][0]:
                if budget <= 0:
                    break
                if i == best[0][3][j]:
                    continue
                assign = list(best[0][3])
                assign[j] = i
                before = best[0]
                budget -= 1
                score(f"{best[0][2].label}; pair {j} {cand.label}", assign)
                changed |= best[0] is not before
        if not changed:
            break
    winner = best[0]
    frames = frames_of(winner[3])
    scored.sort(key=lambda r: (r[0], r[1]))
    return frames, winner[2], [r[2] for r in scored]
