"""``vary_nu``: a cut-off varying along the sequence, fitted to uncross it (numpy only).

:func:`fit_frame_nu` is v0.2's fit on the frames (``scoring="frames"``);
:func:`fit_path_frame_nu` fits the same kind of ``frame_nu`` list to the whole path
(``scoring="path"``, docs/math.md §21): a crossing point of the fine grid names the two
frames about it, which get the weakest ν of :data:`VARY_NU_LADDER` that uncrosses the
point, spread and pushed down the ladder as long as points of the path still cross.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import numpy as np

from .auto_score import crossing_rows, fine_settings
from .descriptors import frequencies
from .pacing import FINE
from .quality import crossing_counts

__all__ = ["VARY_NU_LADDER", "fit_frame_nu", "fit_path_frame_nu"]

#: ``vary_nu``: the soft cut-offs tried on a crossing frame, weakest first.
VARY_NU_LADDER = (48.0, 32.0, 24.0, 16.0, 12.0, 8.0, 6.0, 4.0, 3.0, 2.0)
#: ``vary_nu``: refinement rounds (the frames' fit, the path's).
_VARY_ROUNDS = 3
_PATH_ROUNDS = 6

Call = Callable[[np.ndarray, np.ndarray, int, dict[str, Any]], np.ndarray]


def _smooth(spec: np.ndarray, nus: np.ndarray) -> np.ndarray:
    """Vertices of spectra ``spec`` (rows, N) smoothed as interpolate's ``frame_nu`` does."""
    k2 = frequencies(spec.shape[1]).astype(float) ** 2
    w = np.exp(-np.maximum(k2 - 1.0, 0.0)[None, :] / (2.0 * nus[:, None] ** 2))
    return np.fft.ifft(spec * w, axis=-1)


def fit_frame_nu(z0, zq, q: int, settings: dict[str, Any], call: Call
                 ) -> list[float | None] | None:
    """A ``frame_nu`` list that uncrosses the frames of ``settings``, or None if none helps.

    Each crossing in-between frame gets the weakest ν of :data:`VARY_NU_LADDER` that leaves
    it crossing-free (the strongest if none does); the strength 1/ν² is then spread over
    the neighbouring frames, falling linearly to 0 over ``max(1, Q // 6)`` frames, so the
    detail fades out and back in; the end frames stay untouched. Frames that still cross
    are pushed one step down the ladder, for a few rounds.
    """
    base = call(z0, zq, q, settings)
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
        out = call(z0, zq, q, dict(settings, frame_nu=nus))
        still = np.flatnonzero(crossing_counts(out)[1:-1]) + 1
        movable = [int(f) for f in still if step.get(int(f), -1) < ladder.size - 1]
        if not movable:
            break
        for f in movable:
            step[f] = step.get(f, -1) + 1
    return nus


def _spread(step: dict[int, int], q: int) -> list[float | None]:
    """``frame_nu`` of the ladder steps ``step`` (frame -> index), spread as
    :func:`fit_frame_nu` spreads them; the end frames untouched."""
    ladder = np.asarray(VARY_NU_LADDER)
    width = max(1, q // 6)
    idx = np.arange(q + 1)
    beta = np.zeros(q + 1)
    for f, j in step.items():
        bump = np.maximum(0.0, 1.0 - np.abs(idx - f) / (width + 1))
        beta = np.maximum(beta, bump / ladder[j] ** 2)
    beta[0] = beta[-1] = 0.0
    return [None if b == 0 else float(1.0 / np.sqrt(b)) for b in beta]


def _near(points: np.ndarray, q: int, k: int) -> set[int]:
    """The in-between frames about fine points ``points``."""
    out: set[int] = set()
    for j in points.tolist():
        for f in (j // k, -(-j // k)):
            if 1 <= f <= q - 1:
                out.add(int(f))
    return out


def fit_path_frame_nu(z0, zq, q: int, settings: dict[str, Any], fine_rows: np.ndarray | None,
                      call: Call, k: int = FINE
                      ) -> tuple[list[float | None], np.ndarray] | None:
    """A ``frame_nu`` list under which fewer points of the whole path cross, and the
    crossing points of the path under it; None when none of the path crosses
    (``fine_rows``: its crossing points, when known)."""
    fine = call(z0, zq, k * q, fine_settings(settings, q, k))
    rows = crossing_rows(fine) if fine_rows is None else fine_rows
    bad = np.flatnonzero(rows[1:-1]) + 1
    if not bad.size:
        return None
    ladder = np.asarray(VARY_NU_LADDER)
    spec = np.fft.fft(fine[bad], axis=-1)
    need = np.full(bad.size, ladder.size - 1)
    open_ = np.ones(bad.size, dtype=bool)
    for j, nu in enumerate(ladder):
        if not open_.any():
            break
        live = np.flatnonzero(open_)
        ok = crossing_counts(_smooth(spec[live], np.full(live.size, nu))) == 0
        need[live[ok]] = j
        open_[live[ok]] = False
    step: dict[int, int] = {}
    for j, n in zip(bad.tolist(), need.tolist(), strict=True):
        for f in _near(np.array([j]), q, k):
            step[f] = max(step.get(f, 0), int(n))
    base = rows.copy()

    def check(nus: list[float | None]) -> np.ndarray:
        # only the points a cut-off touches can change: the rest keep the base's rows
        fs = fine_settings(dict(settings, frame_nu=nus), q, k)
        live = np.flatnonzero([v is not None for v in fs["frame_nu"]])
        out = base.copy()
        if live.size:
            out[live] = crossing_rows(call(z0, zq, k * q, fs)[live])
        return out

    nus = _spread(step, q)
    rows = check(nus)
    for _ in range(_PATH_ROUNDS):
        still = np.flatnonzero(rows[1:-1]) + 1
        moved = False
        for f in _near(still, q, k):
            if step.get(f, -1) < ladder.size - 1:
                step[f] = step.get(f, -1) + 1
                moved = True
        if not moved:
            break
        nus = _spread(step, q)
        rows = check(nus)
    return nus, rows
