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

and ranks every candidate by :meth:`Candidate.key`: the number of in-between frames that
cross themselves, then the area deviation, then the smoothness (to 9 digits); ties go to
the earlier candidate of the fixed order above, so the choice is deterministic.
The settings returned are plain ``interpolate`` keywords: passed back to
:func:`~fdstudio.core.interpolate` they give the same frames exactly.

Past the fixed settings (``vary_nu=True``, off by default): where even the best candidates
still cross, a cut-off that varies along the sequence — interpolate's ``frame_nu`` — smooths
each crossing frame just enough (the weakest ν of a ladder that uncrosses it), spread
over its neighbours so the detail fades out and back in, the end frames untouched. The
result is one more candidate, ranked like the others.
"""

from __future__ import annotations

from typing import Any, NamedTuple

import numpy as np

from .curves import Alignment, align_candidates
from .descriptors import frequencies
from .interpolate import AUTO_OPTIONS, default_phases, interpolate
from .laws import check_ratio, progress
from .quality import crossing_counts, sequence_score

__all__ = ["Candidate", "AUTO_NUS", "VARY_NU_LADDER", "candidate_settings", "choose"]

#: The cut-offs ν casting is tried at (those below N/2; a larger ν keeps every component).
AUTO_NUS = (2, 4, 6, 10)
#: Start shifts tried: the shape as given plus the next best peaks, and reversed ones.
_FORWARD_PEAKS = 3
_REVERSED_PEAKS = 2
#: ``vary_nu``: the soft cut-offs tried on a crossing frame, weakest first.
VARY_NU_LADDER = (48.0, 32.0, 24.0, 16.0, 12.0, 8.0, 6.0, 4.0, 3.0, 2.0)
#: ``vary_nu``: how many of the best candidates it tries to uncross, and refinement rounds.
_VARY_TRIES = 3
_VARY_ROUNDS = 3


class Candidate(NamedTuple):
    """One row of the table :func:`choose` returns (best first)."""

    label: str
    settings: dict[str, Any]
    crossing_frames: int
    crossings: int
    area_deviation: float
    smoothness: float

    def key(self) -> tuple[int, float, float]:
        """The ranking: crossing frames, then area deviation, then smoothness.

        The two measures are rounded to 9 significant digits, so candidates that differ
        only by rounding (linear and polar on some pairs) tie, and the fixed order decides.
        """
        return (self.crossing_frames, _sig(self.area_deviation), _sig(self.smoothness))


def _sig(x: float) -> float:
    return float(f"{x:.9g}")


def _law_options(options: dict[str, Any]) -> dict[str, Any]:
    """The law options, validated and made JSON-friendly (lists, floats, str)."""
    extra = set(options) - AUTO_OPTIONS
    options = {k: v for k, v in options.items() if k not in ("vary_nu", "reindex")}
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


def _mode_candidates(n: int, frames: int) -> list[tuple[str, dict[str, Any]]]:
    """(label, interpolate keywords) of every mode candidate, in the fixed order."""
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
    return out


def _flag(options: dict[str, Any], name: str, default: bool) -> bool:
    value = options.get(name, default)
    if not isinstance(value, bool | np.bool_):
        raise ValueError(f"{name} must be true or false, got {value!r}")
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
    z0 = np.asarray(z0, dtype=complex)
    zq = np.asarray(zq, dtype=complex)
    law = _law_options(options)
    out = []
    for al in _alignments(z0, zq, _flag(options, "reindex", True)):
        for label, kw in _mode_candidates(z0.size, int(frames)):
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
    vary_nu : bool, default False. Past the fixed settings: when the best candidates
        still cross, also try each with a soft cut-off per frame (``frame_nu``) fitted to
        uncross it; those are extra rows, labelled "…, varying ν", ranked like the others.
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
    z0 = np.asarray(z0, dtype=complex)
    zq = np.asarray(zq, dtype=complex)
    if z0.shape != zq.shape or z0.ndim != 1:
        raise ValueError(
            f"both shapes need the same number of vertices, got {z0.shape} and {zq.shape}"
        )
    if z0.size < 3:
        raise ValueError(f"the shapes need at least 3 vertices (N >= 3), got N = {z0.size}")
    q = int(frames)
    if q < 1:
        raise ValueError("Q (frames) must be at least 1")
    law = _law_options(options)
    vary = _flag(options, "vary_nu", False)
    _flag(options, "reindex", True)
    s = progress(q, law.get("law", "uniform"), law.get("ratio", 3.0), law.get("points"))
    best = None
    rows: list[tuple[tuple, int, Candidate]] = []
    fixed_options = {k: v for k, v in options.items() if k != "vary_nu"}
    for i, (label, settings) in enumerate(candidate_settings(z0, zq, q, **fixed_options)):
        out = _call(z0, zq, q, settings)
        sc = sequence_score(out, s=s)
        cand = Candidate(label, settings, sc.crossing_frames, sc.crossings,
                         sc.area_deviation, sc.smoothness)
        rank = (cand.key(), i)
        rows.append((cand.key(), i, cand))
        if best is None or rank < best[0]:
            best = (rank, out, settings)
    assert best is not None  # there is always the linear candidate
    rows.sort(key=lambda r: (r[0], r[1]))
    if vary and q >= 2 and rows[0][2].crossing_frames > 0:
        i = len(rows)
        for _, _, cand in [r for r in rows if r[2].crossing_frames > 0][:_VARY_TRIES]:
            nus = _fit_frame_nu(z0, zq, q, cand.settings)
            if nus is None:
                continue
            settings = dict(cand.settings, frame_nu=nus)
            out = _call(z0, zq, q, settings)
            sc = sequence_score(out, s=s)
            new = Candidate(f"{cand.label}, varying ν", settings, sc.crossing_frames,
                            sc.crossings, sc.area_deviation, sc.smoothness)
            rows.append((new.key(), i, new))
            if (new.key(), i) < best[0]:
                best = ((new.key(), i), out, settings)
            i += 1
        rows.sort(key=lambda r: (r[0], r[1]))
    return best[1], dict(best[2]), [r[2] for r in rows]


def _smooth(spec: np.ndarray, nus: np.ndarray) -> np.ndarray:
    """Vertices of spectra ``spec`` (rows, N) smoothed as interpolate's ``frame_nu`` does."""
    k2 = frequencies(spec.shape[1]).astype(float) ** 2
    w = np.exp(-np.maximum(k2 - 1.0, 0.0)[None, :] / (2.0 * nus[:, None] ** 2))
    return np.fft.ifft(spec * w, axis=-1)


def _fit_frame_nu(z0, zq, q: int, settings: dict[str, Any]) -> list[float | None] | None:
    """A ``frame_nu`` list that uncrosses the frames of ``settings``, or None if none helps.

    Each crossing in-between frame gets the weakest ν of :data:`VARY_NU_LADDER` that leaves
    it crossing-free (the strongest if none does); the strength 1/ν² is then spread over
    the neighbouring frames, falling linearly to 0 over ``max(1, Q // 6)`` frames, so the
    detail fades out and back in; the end frames stay untouched. Frames that still cross
    are pushed one step down the ladder, for a few rounds.
    """
    base = _call(z0, zq, q, settings)
    per = crossing_counts(base)
    bad = [int(f) for f in np.flatnonzero(per[1:-1]) + 1]
    if not bad:
        return None
    spec = np.fft.fft(base, axis=-1)
    ladder = np.asarray(VARY_NU_LADDER)
    step = {}
    remaining = list(bad)
    for j, nu in enumerate(ladder):
        if not remaining:
            break
        trial = _smooth(spec[remaining], np.full(len(remaining), nu))
        ok = crossing_counts(trial) == 0
        for f, good in zip(list(remaining), ok, strict=True):
            if good:
                step[f] = j
                remaining.remove(f)
    for f in remaining:
        step[f] = ladder.size - 1
    width = max(1, q // 6)
    frames_idx = np.arange(q + 1)

    def spread() -> np.ndarray:
        beta = np.zeros(q + 1)
        for f, j in step.items():
            bump = np.maximum(0.0, 1.0 - np.abs(frames_idx - f) / (width + 1))
            beta = np.maximum(beta, bump / ladder[j] ** 2)
        beta[0] = beta[-1] = 0.0
        return beta

    nus: list[float | None] = []
    for _ in range(_VARY_ROUNDS):
        beta = spread()
        nus = [None if b == 0 else float(1.0 / np.sqrt(b)) for b in beta]
        out = _call(z0, zq, q, dict(settings, frame_nu=nus))
        still = np.flatnonzero(crossing_counts(out)[1:-1]) + 1
        movable = [int(f) for f in still if step.get(int(f), -1) < ladder.size - 1]
        if not movable:
            break
        for f in movable:
            step[f] = step.get(f, -1) + 1
    return nus
