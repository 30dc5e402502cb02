"""``auto``: try a small, fixed set of settings and keep the best sequence (numpy only).

The paper's complaint about interpolation is in-betweens that fold over themselves. Which
fixed setting avoids that depends on the pair, so :func:`choose` searches:

- modes: linear, HFS high-first and low-first, casting at ν ∈ {2, 4, 6, 10} with the
  Fig. 3 phase proportion 8 : 3 : 8 and a long middle phase 1 : 2 : 1 (phases HFS, linear,
  HFS), and polar;
- correspondences: the end shape as given, its next best start shifts (the peaks of the
  cross-correlation of :func:`~fdstudio.core.align_candidates`), and the best shifts of
  the end shape run the other way — or the end shape as given only (``reindex=False``,
  what compound shapes and keyframes use: their correspondence belongs to the matching,
  its alignment and pins, and a key must stay the same polygon from one segment to the
  next);

and ranks every candidate by :meth:`Candidate.key`. Under ``scoring="path"`` (the default,
docs/math.md §21; :mod:`fdstudio.core.auto_path`): the points of its whole path on a
grid 8× finer than the frames that cross, then a penalty on unevenness and area deviation,
then smoothness — every candidate also on the visual clock (``pacing="visual"``).
Under ``scoring="frames"`` (v0.2, what old project files read): the number of in-between
frames that cross themselves, then the area deviation, then the smoothness (to 9 digits).
Ties go to the earlier candidate of the fixed order above, so the choice is deterministic.
The settings returned are plain ``interpolate`` keywords: passed back to
:func:`~fdstudio.core.interpolate` they give the same frames exactly.

Past the fixed settings (``vary_nu=True``, the default): where even the best candidates
still cross, a cut-off that varies along the sequence — interpolate's ``frame_nu`` — smooths
each crossing frame just enough (the weakest ν of a ladder that uncrosses it), spread
over its neighbours so the detail fades out and back in, the end frames untouched. The
result is one more candidate, ranked like the others.

Compound shapes (:func:`choose_pairs`, what ``mode="auto"`` runs on several contour
pairs): each pair ranks its candidates on its own contour, and then the whole shape
decides — the per-pair choices put together, each mode candidate used for every pair,
and a bounded repair of the pairs a crossing involves are scored with crossings within
and between contours; the best wins. So auto is never worse on the whole shape than any
one of its candidates for every pair. One contour pair is :func:`choose` alone.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any, NamedTuple

import numpy as np

from . import auto_pairs, auto_path, valid
from .auto_vary import VARY_NU_LADDER, fit_frame_nu, fit_path_frame_nu
from .compound_quality import contour_crossings
from .curves import Alignment, align_candidates
from .laws import check_ratio, progress
from .phase import default_phases
from .quality import crossing_counts, sequence_score
from .sequences import AUTO_OPTIONS
from .sequences import fixed_frames as interpolate  # auto picks among the fixed modes
from .soft_cast import soft_candidates

__all__ = ["Candidate", "ShapeCandidate", "AUTO_COST", "AUTO_NUS", "SCORINGS", "VARY_NU_LADDER",
           "candidate_settings", "choose", "choose_pairs"]

#: The cut-offs ν casting is tried at (those below N/2; a larger ν keeps every component).
AUTO_NUS = (2, 4, 6, 10)
#: Start shifts tried: the shape as given plus the next best peaks, and reversed ones.
_FORWARD_PEAKS = 3
_REVERSED_PEAKS = 2
#: ``vary_nu``: how many of the best candidates it tries to uncross.
_VARY_TRIES = 3
#: Compound shapes: rounds of the repair that re-chooses the pairs a crossing involves.
_REPAIR_ROUNDS = 2
#: Compound shapes: the most whole-shape sweeps the repair may spend (a score, or the
#: crossings of the other contours when a pair is re-chosen): about what the uniform
#: candidates cost.
_REPAIR_SWEEPS = 16


class Candidate(NamedTuple):
    """One row of the table :func:`choose` returns (best first)."""

    label: str
    settings: dict[str, Any]
    crossing_frames: int
    crossings: int
    area_deviation: float
    smoothness: float
    #: ``scoring="path"`` only (docs/math.md §21), None where the search did not need it
    #: (the candidate could not win): crossing points of the whole path, ``E``, ``D``
    #: (filled area) and the penalty.
    path_crossings: int | None = None
    evenness: float | None = None
    filled_deviation: float | None = None
    penalty: float | None = None
    scoring: str = "frames"

    def key(self) -> tuple[float, float, float]:
        """The ranking. ``scoring="frames"`` (v0.2): crossing frames, then area
        deviation, then smoothness. ``"path"``: path crossings, then the penalty, then
        smoothness (what was not measured ranks last).

        The measures are rounded to 9 significant digits, so candidates that differ
        only by rounding (linear and polar on some pairs) tie, and the fixed order decides.
        """
        if self.scoring == "frames":
            return (self.crossing_frames, _sig(self.area_deviation), _sig(self.smoothness))
        inf = float("inf")
        return (inf if self.path_crossings is None else self.path_crossings,
                inf if self.penalty is None else _sig(self.penalty), _sig(self.smoothness))


class ShapeCandidate(NamedTuple):
    """One row of the whole-shape table of :func:`choose_pairs` (best first): a setting
    for every contour pair, scored on the whole shape (crossings within and between
    contours, the area and the steps of every contour together)."""

    label: str
    settings: tuple[dict[str, Any], ...]
    crossing_frames: int
    crossings: int
    area_deviation: float
    smoothness: float
    path_crossings: int | None = None
    evenness: float | None = None
    filled_deviation: float | None = None
    penalty: float | None = None
    scoring: str = "frames"

    def key(self) -> tuple[float, float, float]:
        """The ranking of :meth:`Candidate.key`, on the whole shape."""
        return Candidate.key(self)  # type: ignore[arg-type]  # the same fields


def _sig(x: float) -> float:
    return float(f"{x:.9g}")


def _law_options(options: dict[str, Any]) -> dict[str, Any]:
    """The law options, validated and made JSON-friendly (lists, floats, str)."""
    extra = set(options) - AUTO_OPTIONS
    options = {k: v for k, v in options.items() if k not in ("vary_nu", "reindex", "scoring")}
    if extra:
        raise ValueError(
            f"mode 'auto' chooses {', '.join(sorted(extra))} itself; it takes only "
            f"{', '.join(sorted(AUTO_OPTIONS))}"
        )
    out: dict[str, Any] = {}
    if "law" in options:
        out["law"] = options["law"]
    if "ratio" in options:
        out["ratio"] = check_ratio(options["ratio"])
    if options.get("points") is not None:
        out["points"] = [[float(t), float(v)] for t, v in options["points"]]
    if "translation" in options:
        out["translation"] = options["translation"]
    return out


def _mode_candidates(n: int, frames: int, scoring: str = "frames"
                     ) -> list[tuple[str, dict[str, Any]]]:
    """(label, interpolate keywords) of every mode candidate, in the fixed order; under
    the path score (docs/math.md §21) soft casting's candidates come last (docs/math.md
    §8, :func:`fdstudio.core.soft_cast.soft_candidates`): the heat flow of each key down
    to its ellipse, which folds where today's candidates all do. v0.2's ranking keeps
    v0.2's candidates, so a saved file keeps its frames."""
    out: list[tuple[str, dict[str, Any]]] = [
        ("linear", {"mode": "linear"}),
        ("HFS high-first", {"mode": "hfs", "order": "high-first"}),
        ("HFS low-first", {"mode": "hfs", "order": "low-first"}),
    ]
    if frames >= 3:
        wide_end = max(1, frames // 4)
        proportions = [default_phases(frames), (wide_end, frames - 2 * wide_end, wide_end)]
        seen: set[tuple[int, tuple[int, int, int]]] = set()
        for nu in AUTO_NUS:
            if nu >= n // 2:
                continue  # nothing to low-pass: the same as a plain morph
            for ph in proportions:
                if (nu, ph) in seen or min(ph) < 1:
                    continue
                seen.add((nu, ph))
                out.append((f"casting ν={nu}, phases {ph[0]}:{ph[1]}:{ph[2]}",
                            {"mode": "cast", "nu": nu, "phases": [int(p) for p in ph],
                             "phase_modes": ["hfs", "linear", "hfs"]}))
    out.append(("polar", {"mode": "polar"}))
    if scoring == "path":
        out.extend(soft_candidates(n, frames))
    return out


#: What an auto segment costs, in frames of a fixed mode of the same segment: its ~90
#: candidates, their fine paths and the shapely steps of the finalists (benchmarks/
#: bench_auto.py: ~270× a linear interpolate and one crossing count at N = 256, Q = 20).
#: The Document counts it so such a segment is computed off the GUI thread.
AUTO_COST = 256

#: How auto ranks (docs/math.md §21): ``"path"`` (what a designer sees: crossings along
#: the whole path, then evenness and area; the default) or ``"frames"`` (v0.2's ranking,
#: crossings at the frames, then area: what a project file written before it reads).
SCORINGS = ("path", "frames")


def _scoring(options: dict[str, Any]) -> str:
    value = options.get("scoring", "path")
    if not isinstance(value, str) or value not in SCORINGS:
        raise ValueError(f"unknown scoring {valid.shown(value)}; choose one of "
                         f"{', '.join(SCORINGS)}")
    return value


def _flag(options: dict[str, Any], name: str, default: bool) -> bool:
    value = options.get(name, default)
    if not isinstance(value, bool | np.bool_):
        raise ValueError(f"{name} must be true or false, got {valid.shown(value)}")
    return bool(value)


def _alignments(z0: np.ndarray, zq: np.ndarray, reindex: bool = True) -> list[Alignment]:
    """The end shape as given first, then the next best forward and reversed shifts."""
    out = [Alignment(0, False, 0.0)]
    if not reindex:
        return out
    for al in align_candidates(z0, zq, _FORWARD_PEAKS):
        if al.shift != 0 and len(out) < _FORWARD_PEAKS:
            out.append(al)
    out.extend(align_candidates(z0, zq, _REVERSED_PEAKS, reversed_=True))
    return out


def _label(mode_label: str, al: Alignment) -> str:
    if al.reversed:
        return f"{mode_label}, reversed, start {al.shift:+d}"
    return mode_label if al.shift == 0 else f"{mode_label}, start {al.shift:+d}"


def candidate_settings(z0, zq, frames: int, **options) -> list[tuple[str, dict[str, Any]]]:
    """Every candidate :func:`choose` tries, as (label, ``interpolate`` keywords), in order."""
    z0 = valid.coordinates("z0", z0)
    zq = valid.coordinates("zq", zq)
    frames = valid.count("frames", frames, 1)
    law = _law_options(options)
    out = []
    for al in _alignments(z0, zq, _flag(options, "reindex", True)):
        for label, kw in _mode_candidates(z0.size, frames, _scoring(options)):
            settings = dict(kw)
            if al.shift or al.reversed:
                settings["shift"] = al.shift
                settings["reverse"] = al.reversed
            settings.update(law)
            out.append((_label(label, al), settings))
    return out


def _call(z0, zq, frames, settings: dict[str, Any]) -> np.ndarray:
    kw = dict(settings)
    mode = kw.pop("mode")
    return interpolate(z0, zq, frames, mode, **kw)


def choose(z0, zq, frames: int, **options) -> tuple[np.ndarray, dict[str, Any], list[Candidate]]:
    """The best sequence of the fixed candidate space, what it used, and every score.

    Parameters
    ----------
    z0, zq : complex arrays (N,), the matched start and end shapes (N >= 3).
    frames : Q, the number of steps.
    law, ratio, points, translation : the progress law every candidate uses (see
        :func:`~fdstudio.core.interpolate`); nothing else — auto chooses the rest.
    vary_nu : bool, default True. Past the fixed settings: when the best candidates
        still cross, also try each with a soft cut-off per frame (``frame_nu``) fitted to
        uncross it; those are extra rows, labelled "…, varying ν", ranked like the others.
    scoring : ``"path"`` (default; docs/math.md §21: crossing points of the whole fine
        path, then the penalty (evenness and area), then smoothness; every candidate
        on both clocks, ``settings["pacing"]`` saying which) or ``"frames"`` (v0.2's
        ranking exactly: crossing frames, then area deviation, then smoothness).
    reindex : bool, default True. Whether to try other start vertices and the reversed
        end shape (``shift`` / ``reverse``); False keeps the end shape's vertices as
        given, so frame Q is ``zq`` exactly.

    Returns
    -------
    frames : complex array (Q + 1, N), the chosen sequence. Frame 0 is ``z0``; frame Q is
        ``zq``, re-indexed when the chosen settings hold ``shift`` / ``reverse``.
    settings : dict, ``interpolate`` keywords (``mode`` included) that give ``frames``
        exactly: ``interpolate(z0, zq, Q, **settings)``. JSON-friendly.
    table : list of :class:`Candidate`, every candidate tried, best first.
    """
    z0 = valid.coordinates("z0", z0)
    zq = valid.coordinates("zq", zq)
    if z0.shape != zq.shape or z0.ndim != 1:
        raise ValueError(
            f"both shapes need the same number of vertices, got {z0.shape} and {zq.shape}"
        )
    if z0.size < 3:
        raise ValueError(f"the shapes need at least 3 vertices (N >= 3), got N = {z0.size}")
    q = valid.count("frames", frames)
    if q < 1:
        raise ValueError("Q (frames) must be at least 1")
    valid.frame_budget("frames", q, z0.size)
    k = valid.tiny_exponent(z0, zq)
    if k:  # docs/math.md §1: a tiny shape's squares would underflow; work in its units
        out, settings, table = choose(valid.scaled(z0, k), valid.scaled(zq, k), q, **options)
        return valid.scaled(out, -k), settings, table
    rows, outs, _ = _search(z0, zq, q, options, keep=False)
    best = rows[0]
    return outs[best[1]], dict(best[2].settings), [r[2] for r in rows]


def _search(z0: np.ndarray, zq: np.ndarray, q: int, options: dict[str, Any], keep: bool,
            variants: bool = True
            ) -> tuple[list[tuple[Any, int, Candidate]], dict[int, np.ndarray],
                       dict[int, np.ndarray]]:
    """Every candidate of :func:`choose` scored: rows ``(key, index, Candidate)`` sorted
    best first; the frames of the best row (``keep=False``) or of every row
    (``keep=True``), by index; and (``keep=True``) every row's crossings per frame.
    The ranking and the choice are :func:`choose`'s."""
    law = _law_options(options)
    vary = _flag(options, "vary_nu", True)
    _flag(options, "reindex", True)
    scoring = _scoring(options)
    s = progress(q, law.get("law", "uniform"), law.get("ratio", 3.0), law.get("points"))
    # the candidates of this ranking (v0.2's keeps v0.2's: no soft casting)
    fixed_options = {k: v for k, v in options.items() if k != "vary_nu"}
    fixed_options["scoring"] = scoring
    if scoring == "path":
        labelled = candidate_settings(z0, zq, q, **fixed_options)
        fit = None
        if vary:
            def fit(a, b, q_, st, rows):
                return fit_path_frame_nu(a, b, q_, st, rows, _call)
        return auto_path.search(z0, zq, q, labelled, s, _call, fit, Candidate, keep,
                                variants=variants)
    best = None
    outs: dict[int, np.ndarray] = {}
    per: dict[int, np.ndarray] = {}
    rows: list[tuple[tuple, int, Candidate]] = []
    for i, (label, settings) in enumerate(candidate_settings(z0, zq, q, **fixed_options)):
        out = _call(z0, zq, q, settings)
        sc = sequence_score(out, s=s)
        cand = Candidate(label, settings, sc.crossing_frames, sc.crossings,
                         sc.area_deviation, sc.smoothness)
        rank = (cand.key(), i)
        rows.append((cand.key(), i, cand))
        if keep:
            outs[i], per[i] = out, sc.frame_crossings
        if best is None or rank < best[0]:
            best = (rank, out)
    assert best is not None  # there is always the linear candidate
    rows.sort(key=lambda r: (r[0], r[1]))
    if vary and q >= 2 and rows[0][2].crossing_frames > 0:
        i = len(rows)
        for _, _, cand in [r for r in rows if r[2].crossing_frames > 0][:_VARY_TRIES]:
            nus = fit_frame_nu(z0, zq, q, cand.settings, _call)
            if nus is None:
                continue
            settings = dict(cand.settings, frame_nu=nus)
            out = _call(z0, zq, q, settings)
            sc = sequence_score(out, s=s)
            new = Candidate(f"{cand.label}, varying ν", settings, sc.crossing_frames,
                            sc.crossings, sc.area_deviation, sc.smoothness)
            rows.append((new.key(), i, new))
            if keep:
                outs[i], per[i] = out, sc.frame_crossings
            if (new.key(), i) < best[0]:
                best = ((new.key(), i), out)
            i += 1
        rows.sort(key=lambda r: (r[0], r[1]))
    if not keep:
        outs[best[0][1]] = best[1]
    return rows, outs, per


def choose_pairs(z0s, zqs, offsets, frames: int,
                 place: Callable[[np.ndarray], np.ndarray] | None = None,
                 holes: tuple[bool, ...] | None = None, **options
                 ) -> tuple[np.ndarray, tuple[dict[str, Any], ...], tuple[list[Candidate], ...],
                            list[ShapeCandidate]]:
    """``auto`` on a compound shape: a setting per contour pair, never worse on the whole
    shape than one setting for every pair.

    1. Each contour pair ranks its own candidates (:func:`choose` with ``reindex=False``:
       the matching owns the correspondence), scored on its contour alone.
    2. Those per-pair choices put together are scored on the whole shape
       (:func:`~fdstudio.core.quality.sequence_score` with the layout: crossings within
       and between contours, then area deviation, then smoothness), and so is every
       uniform candidate — one mode candidate (linear, HFS, each casting, polar) for
       every pair (a pair too small for a casting ν keeps its own choice). The best
       whole-shape row wins; ties go to the per-pair choice, then to the fixed order.
    3. Repair, while the winner still crosses (at most :data:`_REPAIR_ROUNDS` rounds and
       :data:`_REPAIR_SWEEPS` sweeps): each contour pair that takes part in a crossing
       (:func:`~fdstudio.core.compound_quality.contour_crossings`), in order, tries its
       candidates (its own ranking's order) with the other pairs kept, and keeps one
       that scores strictly better on the whole shape.

    A candidate is not scored when it provably cannot win: the frames its contours cross
    alone (and, in the repair, those the other contours cross among themselves) are
    more than the best's crossing frames, or as many with a larger area deviation — the
    shape's area is the sum of its contours', so that needs no sweep.

    Every step is in a fixed order, so the choice is deterministic; every pair's columns
    are its candidate's ``interpolate`` frames, so the settings reproduce them exactly.
    With one contour pair this is :func:`choose` (``reindex=False``) alone.

    Parameters
    ----------
    z0s, zqs : per contour pair, its matched start and end polygons (same N each).
    offsets : C + 1 ints, pair j's columns ``offsets[j]:offsets[j + 1]``.
    frames : Q.
    place : optional function of whole-shape frames (F, N_total) -> (F, N_total), applied
        to the frames (and, under the path score, the fine path) before every whole-shape
        score and to the result (e.g. one that moves holes with their outers); None
        changes nothing.
    law, ratio, points, translation, vary_nu, scoring : as :func:`choose`. Under
        ``scoring="path"`` each pair still ranks its own candidates by the frames (v0.2's
        score: cheap), and the whole shape decides by the path score of docs/math.md §21
        (core/auto_pairs.py), on the paper's clock, contours taking part in a crossing
        then tried in time windows (``window``, docs/math.md §14); one contour pair
        (without ``place``) is :func:`choose` alone, both clocks tried.
    holes : the layout's hole flags (``MatchedPair.holes``). Under the path score the
        whole-shape winner is then also tried on the visual clock and the area ramp of
        the whole shape (docs/math.md §20, §22), every pair's settings saying so
        (``"pacing": "visual"``, ``"area": "ramp"``: whole-shape keywords here, which
        :func:`fdstudio.core.matched.settings_frames` applies to the whole shape);
        None: the paper's clock only.

    Returns
    -------
    frames : (Q + 1, N_total) complex.
    settings : per pair, the ``interpolate`` keywords of its columns.
    tables : per pair, every candidate it tried, best first on its own contour (what a
        pair chose is ``tables[j][0]`` unless the whole shape overruled it).
    shape_table : the whole-shape rows scored, best first (the first is the result).
    """
    if _flag(options, "reindex", False):
        raise ValueError("compound shapes keep the matched correspondence: auto cannot "
                         "re-index their end contours (reindex must be false)")
    opts = dict(options, reindex=False)
    o = np.asarray(offsets, dtype=np.int64)
    c = len(z0s)
    if c < 1 or o.size != c + 1 or len(zqs) != c:
        raise ValueError("one start and one end polygon per contour pair, and C + 1 offsets")
    q = valid.count("frames", frames, 1)
    valid.frame_budget("frames", q, int(o[-1]))
    law = _law_options(opts)
    scoring = _scoring(opts)
    # each pair ranks its candidates on its own contour by the frames (cheap); under the
    # path score the whole shape then decides by the path score
    if c == 1 and place is None:
        # one pair: the whole shape is that pair, its choice stands
        out, settings, table = choose(z0s[0], zqs[0], q, **dict(opts, scoring=scoring))
        top = table[0]
        return out, (settings,), (table,), [ShapeCandidate(
            "each pair its best", (settings,), top.crossing_frames, top.crossings,
            top.area_deviation, top.smoothness)]
    opts["scoring"] = "frames"
    searches = []
    for j, (z0, zq) in enumerate(zip(z0s, zqs, strict=True)):
        z0 = np.asarray(z0, dtype=complex)
        zq = np.asarray(zq, dtype=complex)
        if z0.shape != zq.shape or z0.ndim != 1 or z0.size < 3 or q < 1:
            choose(z0, zq, q, **opts)  # raises choose's message
        if z0.size != o[j + 1] - o[j]:
            raise ValueError(f"contour pair {j} has {z0.size} vertices but its columns "
                             f"are {o[j]}:{o[j + 1]}")
        searches.append(_search(z0, zq, q, opts, keep=True))
    s = progress(q, law.get("law", "uniform"), law.get("ratio", 3.0), law.get("points"))
    tables = tuple([r[2] for r in rows] for rows, _, _ in searches)
    labels = [label for label, _ in _mode_candidates(max(int(n) for n in np.diff(o)), q,
                                                     scoring)]
    if scoring == "path":
        out, top, shape_table = auto_pairs.choose_path(
            [np.asarray(z, dtype=complex) for z in z0s],
            [np.asarray(z, dtype=complex) for z in zqs], o, q, s, searches, labels, _call,
            ShapeCandidate, place, holes)
        return out, top.settings, tables, shape_table
    cands = [{r[1]: r[2] for r in rows} for rows, _, _ in searches]
    work = np.empty((q + 1, int(o[-1])), dtype=complex)

    # what bounds a whole-shape score from below without a sweep: each pair's own
    # crossings per frame, and its signed areas (the shape's area is their sum)
    areas = [{i: 0.5 * np.imag(np.conj(z) * np.roll(z, -1, axis=1)).sum(axis=1)
              for i, z in outs.items()} for _, outs, _ in searches]
    lo = [min(min(z.real.min(), z.imag.min()) for z in outs.values()) for _, outs, _ in searches]
    hi = [max(max(z.real.max(), z.imag.max()) for z in outs.values()) for _, outs, _ in searches]
    first_areas = [areas[j][rows[0][1]] for j, (rows, _, _) in enumerate(searches)]
    a0 = float(sum(a[0] for a in first_areas))
    aq = float(sum(a[-1] for a in first_areas))
    # the largest scale any assignment can have (its extent is within every frame's box)
    scale = max(abs(a0), abs(aq), 1e-9 * (max(hi) - min(lo)) ** 2)

    def hopeless(assign: list[int], best_key: tuple, fixed: np.ndarray | None = None) -> bool:
        """Whether ``assign`` cannot score below ``best_key``: its in-between frames
        crossed within contours alone are more, or as many with a larger area deviation
        (its area deviation is exact but for rounding and the scale, bounded)."""
        if place is not None:  # placed contours may cross where their own did not
            return False
        hit = np.zeros(q + 1, dtype=bool) if fixed is None else fixed.copy()
        for j, i in enumerate(assign):
            hit |= searches[j][2][i] > 0
        frames_hit = int(np.count_nonzero(hit[1:-1]))
        if frames_hit != best_key[0]:
            return frames_hit > best_key[0]
        # summed from a zero row, not from the int 0: the same values, one type (an array)
        area = sum((areas[j][i] for j, i in enumerate(assign)), np.zeros(q + 1))
        blend = (1.0 - s) * area[0] + s * area[-1]
        size = sum(np.abs(areas[j][i]) for j, i in enumerate(assign))
        dev = float((np.abs(area - blend) - 1e-12 * (size + np.abs(blend))).max()) / scale
        return dev > best_key[1]

    def score(label: str, assign: list[int]) -> ShapeCandidate:
        for j, i in enumerate(assign):
            work[:, o[j] : o[j + 1]] = searches[j][1][i]
        sc = sequence_score(work if place is None else place(work), o, s=s)
        return ShapeCandidate(label, tuple(cands[j][i].settings for j, i in enumerate(assign)),
                              sc.crossing_frames, sc.crossings, sc.area_deviation, sc.smoothness)

    own = [rows[0][1] for rows, _, _ in searches]
    scored: list[tuple[tuple, int, ShapeCandidate, list[int]]] = []
    first = score("each pair its best", own)
    scored.append((first.key(), 0, first, own))
    best = scored[0]
    # the uniform candidates: one mode candidate's label for every pair
    by_label = [{cd.label: i for i, cd in cand.items()} for cand in cands]
    for label in labels:
        assign = [lab.get(label, own[j]) for j, lab in enumerate(by_label)]
        if assign == own or hopeless(assign, best[0]):
            continue
        row = score(f"every pair {label}", assign)
        scored.append((row.key(), len(scored), row, assign))
        if (row.key(), scored[-1][1]) < (best[0], best[1]):
            best = scored[-1]
    # repair: re-choose, one at a time, the pairs a crossing involves
    budget = _REPAIR_SWEEPS
    for _ in range(_REPAIR_ROUNDS):
        if best[2].crossing_frames == 0:
            break
        for j, i in enumerate(best[3]):
            work[:, o[j] : o[j + 1]] = searches[j][1][i]
        involved = contour_crossings(work[1:-1], o).any(axis=0)
        changed = False
        for j in np.flatnonzero(involved).tolist():
            if budget <= 0:
                break
            # the frames the other contours cross among themselves stay crossed whatever
            # pair j does: with its own crossings, a bound for each of its candidates
            for k, i in enumerate(best[3]):
                work[:, o[k] : o[k + 1]] = searches[k][1][i]
            others = np.ones(int(o[-1]), dtype=bool)
            others[o[j] : o[j + 1]] = False
            rest = crossing_counts(work[:, others],
                                   np.concatenate(([0], np.cumsum(np.delete(np.diff(o), j))))
                                   ) > 0
            budget -= 1
            for _key, i, cand in searches[j][0]:
                if budget <= 0:
                    break
                if i == best[3][j]:
                    continue
                assign = list(best[3])
                assign[j] = i
                if hopeless(assign, best[0], rest):
                    continue
                budget -= 1
                row = score(f"{best[2].label}; pair {j} {cand.label}", assign)
                if row.key() < best[0]:
                    scored.append((row.key(), len(scored), row, assign))
                    best = scored[-1]
                    changed = True
        if not changed:
            break
    for j, i in enumerate(best[3]):
        work[:, o[j] : o[j + 1]] = searches[j][1][i]
    scored.sort(key=lambda r: (r[0], r[1]))
    return (work if place is None else place(work)), best[2].settings, tables, [
        r[2] for r in scored]
