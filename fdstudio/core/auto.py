"""``auto``: try a small, fixed set of settings and keep the best sequence (numpy only).

The paper's complaint about interpolation is in-betweens that fold over themselves. Which
fixed setting avoids that depends on the pair, so :func:`choose` searches:

- modes: linear, HFS high-first and low-first, casting at ν ∈ {2, 4, 6, 10} with the
  Fig. 3 phase proportion 8 : 3 : 8 and a long middle phase 1 : 2 : 1 (phases HFS, linear,
  HFS), and polar;
- correspondences: the end shape as given, its next best start shifts (the peaks of the
  cross-correlation of :func:`~fdstudio.core.align_candidates`), and the best shifts of
  the end shape run the other way;

and ranks every candidate by :meth:`Candidate.key`: the number of in-between frames that
cross themselves, then the area deviation, then the smoothness (to 9 digits); ties go to
the earlier candidate of the fixed order above, so the choice is deterministic.
The settings returned are plain ``interpolate`` keywords: passed back to
:func:`~fdstudio.core.interpolate` they give the same frames exactly.
"""

from __future__ import annotations

from typing import Any, NamedTuple

import numpy as np

from .curves import Alignment, align_candidates
from .interpolate import AUTO_OPTIONS, default_phases, interpolate
from .laws import check_ratio, progress
from .quality import sequence_score

__all__ = ["Candidate", "AUTO_NUS", "candidate_settings", "choose"]

#: The cut-offs ν casting is tried at (those below N/2; a larger ν keeps every component).
AUTO_NUS = (2, 4, 6, 10)
#: Start shifts tried: the shape as given plus the next best peaks, and reversed ones.
_FORWARD_PEAKS = 3
_REVERSED_PEAKS = 2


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
        seen = set()
        for nu in AUTO_NUS:
            if nu >= n // 2:
                continue  # nothing to low-pass: the same as a plain morph
            for ph in proportions:
                ph = tuple(int(p) for p in ph)
                if (nu, ph) in seen or min(ph) < 1:
                    continue
                seen.add((nu, ph))
                out.append((f"casting ν={nu}, phases {ph[0]}:{ph[1]}:{ph[2]}",
                            {"mode": "cast", "nu": nu, "phases": list(ph),
                             "phase_modes": ["hfs", "linear", "hfs"]}))
    out.append(("polar", {"mode": "polar"}))
    return out


def _alignments(z0: np.ndarray, zq: np.ndarray) -> list[Alignment]:
    """The end shape as given first, then the next best forward and reversed shifts."""
    out = [Alignment(0, False, 0.0)]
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
    for al in _alignments(z0, zq):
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
    s = progress(q, law.get("law", "uniform"), law.get("ratio", 3.0), law.get("points"))
    best = None
    rows: list[tuple[tuple, int, Candidate]] = []
    for i, (label, settings) in enumerate(candidate_settings(z0, zq, q, **options)):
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
    return best[1], dict(best[2]), [r[2] for r in rows]
