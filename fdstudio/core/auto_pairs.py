"""``auto`` on a compound shape under the path score (docs/math.md §21).

:func:`choose_path` is the whole-shape step of :func:`fdstudio.core.auto.choose_pairs`
with ``scoring="path"``: the assignments (a candidate per contour pair) that v0.2 scored
— each pair its own best, each mode candidate for every pair, a bounded repair of the
pairs a crossing involves — are ranked by the path score of the whole shape: the points
of the whole shape's fine path that cross (within a contour, or between two contours that
do not already meet in a key), then the penalty, then smoothness, then the order tried.

Each pair's fine path is computed once per candidate and put together per assignment;
its crossings are put together from parts — each contour alone, each two contours —
each part swept once for every assignment that shares it
(:class:`fdstudio.core.auto_cross.PartCrossings`), and the check stops once it has found
more crossing points than the best; E (shapely) is measured only where the area
deviation alone does not already lose. ``place`` (a function of whole-
shape frames) is applied to the frames and to the fine path before every score and to
the result.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from typing import Any, NamedTuple

import numpy as np

from . import auto_score as sc
from .area_ramp import ramp_areas
from .auto_cross import PartCrossings
from .auto_path import VARIANTS
from .compound_quality import contour_crossings
from .pacing import FINE, pace
from .quality import sequence_score

__all__ = ["REPAIR_SCORES", "STAGGER_SCORES", "WINDOWS", "choose_path"]

#: The most whole-shape path scores the repair may spend.
REPAIR_SCORES = 8
#: Rounds of the repair.
_ROUNDS = 2
#: The time windows a contour pair taking part in a crossing may move in (docs/math.md
#: §14, staggered contours), by kind: a contour that shrinks to its point leaves early,
#: one that grows from its point arrives late, a paired contour goes first or second.
WINDOWS: dict[str, tuple[tuple[float, float], ...]] = {
    "shrink": ((0.0, 0.5), (0.0, 0.25)),
    "grow": ((0.5, 1.0), (0.75, 1.0)),
    "pair": ((0.0, 0.6), (0.4, 1.0), (0.0, 0.75), (0.25, 1.0)),
}
#: The most whole-shape path scores the stagger may spend, and its rounds.
STAGGER_SCORES = 24
_STAGGER_ROUNDS = 3
#: The modes a window applies to (the others take it on linear).
_WINDOW_MODES = ("linear", "hfs", "polar")
#: A pair's law keywords, kept when it moves in a window.
_LAW_KEYS = ("law", "ratio", "points", "translation")

Place = Callable[[np.ndarray], np.ndarray]


class _Windowed(NamedTuple):
    """A contour pair's setting moved into a time window (an extra candidate)."""

    label: str
    settings: dict[str, Any]


def _kind(z0: np.ndarray, zq: np.ndarray) -> str:
    """Which windows a contour pair may take: ``shrink`` (its end is a point), ``grow``
    (its start is a point) or ``pair``."""
    if np.all(zq == zq[0]):
        return "shrink"
    if np.all(z0 == z0[0]):
        return "grow"
    return "pair"


def _in_window(settings: dict[str, Any], window: tuple[float, float]) -> dict[str, Any] | None:
    """``settings`` moving in ``window``: its own mode where a window applies to it, else
    linear with its law; None where the law's c(0) does not follow the law."""
    if settings.get("translation", "law") != "law":
        return None
    if settings.get("mode") in _WINDOW_MODES and "frame_nu" not in settings:
        out = {k: v for k, v in settings.items() if k != "window"}
    else:
        out = {"mode": "linear", **{k: settings[k] for k in _LAW_KEYS if k in settings}}
    out["window"] = [float(window[0]), float(window[1])]
    return out


def _cast_orders(settings: dict[str, Any], q: int) -> list[tuple[str, dict[str, Any]]]:
    """A casting pair going first or second: its middle phase (where it moves most,
    docs/math.md §8) early or late, ``Q/10 : Q/5 : rest`` and back (Q >= 10)."""
    if settings.get("mode") != "cast" or q < 10 or "frame_nu" in settings:
        return []
    side, mid = q // 10, q // 5
    return [(f"going {name}", dict(settings, phases=list(ph)))
            for name, ph in (("first", (side, mid, q - side - mid)),
                             ("second", (q - side - mid, mid, side)))]


def _staggered(settings: dict[str, Any], kind: str, q: int) -> list[tuple[str, dict[str, Any]]]:
    """(label, settings) of every staggered alternative of a pair's setting: its time
    windows (:data:`WINDOWS`), and a casting pair's early and late middle phase."""
    out = _cast_orders(settings, q) if kind == "pair" else []
    for window in WINDOWS[kind]:
        new = _in_window(settings, window)
        if new is not None and new.get("window") != settings.get("window"):
            out.append((f"moving in {window[0]:g}–{window[1]:g}", new))
    return out


def choose_path(z0s: Sequence[np.ndarray], zqs: Sequence[np.ndarray], o: np.ndarray, q: int,
                s: np.ndarray, searches: list, labels: list[str], call: Callable[..., Any],
                make: Callable[..., Any], place: Place | None,
                holes: Sequence[bool] | None = None):
    """(frames, the winner's row, every whole-shape row scored best first).

    ``searches``: per pair, :func:`fdstudio.core.auto._search`'s rows, frames and
    crossings; ``labels``: the mode candidates' labels (the uniform assignments);
    ``call``: a fixed mode's frames; ``make``: builds a ShapeCandidate."""
    cands = [{r[1]: r[2] for r in rows} for rows, _, _ in searches]
    own = [rows[0][1] for rows, _, _ in searches]
    fines: dict[tuple[int, int], np.ndarray] = {}
    nt = int(o[-1])

    def frames_of(assign: list[int]) -> np.ndarray:
        out = np.empty((q + 1, nt), dtype=complex)
        for j, i in enumerate(assign):
            out[:, o[j]:o[j + 1]] = searches[j][1][i]
        return out if place is None else place(out)

    def part(grid: str, j: int, i: int) -> np.ndarray:
        if grid == "frames":
            return searches[j][1][i]
        if (j, i) not in fines:
            fines[(j, i)] = call(z0s[j], zqs[j], FINE * q,
                                 sc.fine_settings(cands[j][i].settings, q))
        return fines[(j, i)]

    def fine_of(assign: list[int]) -> np.ndarray:
        out = np.empty((FINE * q + 1, nt), dtype=complex)
        for j, i in enumerate(assign):
            out[:, o[j]:o[j + 1]] = part("fine", j, i)
        return out if place is None else place(out)

    exempt = sc.meeting_pairs(frames_of(own)[[0, -1]], o)

    # each pair's crossings, alone and with each other pair, computed once (a placed
    # shape's contours move with others: there the whole shape is checked every time)
    parts = (PartCrossings(o, exempt, part)
             if place is None and o.size > 2 and np.diff(o).min() >= 3 else None)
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
        most = None if limit is None else int(limit[0])
        if parts is None:
            fine = fine_of(assign)
            rows, whole = sc.bounded_rows(fine, most, o, exempt)
        else:
            rows, whole = parts.rows(assign, most)
        if not whole:
            return
        frames = frames_of(assign)
        ps = sc.path_score(frames, None, s, o, exempt, fine_rows=rows,
                           limit=None if limit is None else limit[:2])
        if np.isnan(ps.penalty):
            return
        base = sequence_score(frames, o, s=s, crossings=None if parts is None
                              else parts.counts(assign, frames))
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
    def involved() -> list[int]:
        """The contour pairs taking part in a crossing of the best's fine path."""
        crossing = np.flatnonzero(best[0][4])
        if not crossing.size:
            return []
        fine = fine_of(best[0][3])[crossing]
        return np.flatnonzero(contour_crossings(fine, o).any(axis=0)).tolist()

    def improve(budget: int, rounds: int, alternatives) -> None:
        """While the best crosses: each pair a crossing involves tries its
        ``alternatives(j)`` ((label, the candidate's index, made when tried)), the other
        pairs kept; a strictly better whole-shape score is kept."""
        for _ in range(rounds):
            if best[0][0][0] == 0 or budget <= 0:
                break
            changed = False
            for j in involved():
                for label, index in alternatives(j):
                    if budget <= 0:
                        break
                    assign = list(best[0][3])
                    assign[j] = index()
                    before = best[0]
                    budget -= 1
                    score(f"{best[0][2].label}; pair {j} {label}", assign)
                    changed |= best[0] is not before
            if not changed:
                break

    def repairs(j: int):
        """Pair j's own ranked candidates (the repair)."""
        for _key, i, cand in searches[j][0]:
            if i != best[0][3][j]:
                yield cand.label, (lambda i=i: i)

    def staggers(j: int):
        """Pair j's setting staggered in time (docs/math.md §14), each a new candidate."""
        now = cands[j][best[0][3][j]]

        def add(settings: dict[str, Any], label: str) -> int:
            i = max(cands[j]) + 1
            frames_j = call(z0s[j], zqs[j], q, settings)
            cands[j][i] = _Windowed(label, settings)
            searches[j][1][i] = frames_j
            searches[j][2][i] = sc.crossing_rows(frames_j).astype(np.int64)
            return i

        for how, settings in _staggered(now.settings, _kind(z0s[j], zqs[j]), q):
            label = f"{now.label}, {how}"
            yield label, (lambda settings=settings, label=label: add(settings, label))

    improve(REPAIR_SCORES, _ROUNDS, repairs)
    improve(STAGGER_SCORES, _STAGGER_ROUNDS, staggers)
    winner = best[0]
    frames = frames_of(winner[3])
    if holes is not None:
        frames = _clocks(frames, fine_of(winner[3]), winner, scored, z0s, zqs, o, holes, q,
                         s, exempt, make, place)
        winner = min(scored, key=lambda r: (r[0], r[1]))
    scored.sort(key=lambda r: (r[0], r[1]))
    return frames, winner[2], [r[2] for r in scored]


def _clocks(frames: np.ndarray, fine: np.ndarray, winner, scored: list, z0s, zqs,
            o: np.ndarray, holes: Sequence[bool], q: int, s: np.ndarray, exempt, make,
            place: Place | None) -> np.ndarray:
    """The winner on every clock and area of :data:`fdstudio.core.auto_path.VARIANTS`,
    for the whole shape at once (docs/math.md §20, §22): its path re-timed by the whole
    shape's filled area (:func:`fdstudio.core.pacing.pace`) and each in-between scaled
    onto the area ramp. The path is the winner's, so are its path crossings: each
    variant ranks by them, then by its own penalty (its frames are not fine points) and
    smoothness; it is appended to ``scored``; returns the frames of the best (ties: the
    paper's clock)."""
    row = winner[2]
    per = [dict(st) for st in row.settings]
    best = (winner[0], winner[1], frames)
    paced = None
    for vlabel, extra in VARIANTS[1:]:
        out = frames
        if extra.get("pacing") == "visual":
            if paced is None:
                paced = pace(z0s, zqs, o, holes, q, per, frames, law=per[0], place=place).frames
            out = paced
        if extra.get("area") == "ramp":
            out = ramp_areas(out, s, o, holes)
        ps = sc.path_score(out, fine, s, o, exempt, on_grid=False, fine_rows=winner[4])
        if np.isnan(ps.penalty):
            continue
        base = sequence_score(out, o, s=s)
        settings = tuple(dict(st, **extra) for st in per)
        # the winner's path, so its path crossings: a clock that shows more of a crossing
        # the path already has is not a new one, and evenness may still win
        new = make(f"{row.label}, {vlabel}", settings, base.crossing_frames, base.crossings,
                   base.area_deviation, base.smoothness, row.path_crossings, ps.evenness,
                   ps.area_deviation, ps.penalty, "path")
        entry = (new.key(), len(scored), new, winner[3], winner[4])
        scored.append(entry)
        if entry[:2] < best[:2]:
            best = (entry[0], entry[1], out)
    return best[2]
