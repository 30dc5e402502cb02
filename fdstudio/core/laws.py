"""Progress laws (docs/math.md §4): every law reduces to ``s(q)``, ``s(0) = 0``, ``s(Q) = 1``.

The paper's distance increments are ``δ(q) = D·(s(q) − s(q−1))``; its Fig. 2 uses the
increasing linear law ``δ(q) = δ0 + q·δ'``, which we set by ``r = δ(Q)/δ(1)``.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from . import valid

__all__ = ["LAWS", "progress", "increments", "check_ratio"]

#: Law names accepted everywhere (CLI, project files, timeline).
LAWS = ("uniform", "linear", "ease", "ease-in", "ease-out", "curve")


def check_ratio(ratio) -> float:
    """The linear law's ratio ``r = δ(Q)/δ(1)`` as a float; ``ValueError`` unless finite, > 0.

    Checked whatever the law, so a stored ratio is always usable (docs/math.md §4).
    """
    if isinstance(ratio, bool):
        raise ValueError("the linear law's ratio r = δ(Q)/δ(1) must be a number, not true/false")
    try:
        r = float(ratio)
    except (TypeError, ValueError, OverflowError):
        raise ValueError(
            f"the linear law's ratio r = δ(Q)/δ(1) must be a number, got {valid.shown(ratio)}"
        ) from None
    if not np.isfinite(r) or r <= 0:
        raise ValueError(
            "the linear law's ratio r = δ(Q)/δ(1) must be a finite number > 0, got "
            f"{valid.shown(ratio)}"
        )
    return r


def _linear_weights(q_total: int, r: float) -> np.ndarray:
    """δ(q) ∝ 1 + (r − 1)(q − 1)/(Q − 1), divided by max(1, r) so no sum overflows.

    For r ≥ 1 that is ``1/r + (1 − 1/r)·t`` (every weight in (0, 1]); for r < 1 the plain
    ``1 + (r − 1)·t`` is already in (0, 1]. A sum of Q of them cannot overflow.
    """
    t = np.arange(q_total) / (q_total - 1)
    if r >= 1.0:
        inv = 1.0 / r
        return inv + (1.0 - inv) * t
    return 1.0 + (r - 1.0) * t


def _from_increments(w: np.ndarray) -> np.ndarray:
    s = np.concatenate(([0.0], np.cumsum(w)))
    s /= s[-1]
    s[-1] = 1.0
    return s


def progress(
    frames: int,
    law: str = "uniform",
    ratio: float = 3.0,
    points: Sequence[Sequence[float]] | None = None,
) -> np.ndarray:
    """Normalised progress ``s(q)`` for ``q = 0 … Q``.

    Parameters
    ----------
    frames : Q >= 1.
    law : ``"uniform"`` (δ = D/Q); ``"linear"``, the paper's δ(q) = δ0 + q·δ' with
        ``ratio = δ(Q)/δ(1)``, finite and > 0 (checked whatever the law; r = 1 is
        uniform; any finite r works, 1.7e308 too, without overflow); ``"ease"`` (sine
        ease in and out);
        ``"ease-in"`` / ``"ease-out"`` (quadratic); ``"curve"``, a user-drawn law given by
        ``points`` ``[(t, s), …]`` in [0, 1]², non-decreasing in s, joined by a monotone
        cubic (PCHIP), so every δ(q) >= 0.

    Returns
    -------
    s : float array (Q + 1,), non-decreasing, s[0] = 0, s[Q] = 1.
    """
    q_total = valid.count("frames", frames)
    if q_total < 1:
        raise ValueError("Q (the number of steps) must be at least 1")
    valid.frame_budget("frames", q_total, 1)
    r = check_ratio(ratio)
    q = np.arange(q_total + 1, dtype=float)
    t = q / q_total
    if law == "uniform":
        s = t.copy()
    elif law == "linear":
        s = t.copy() if q_total == 1 else _from_increments(_linear_weights(q_total, r))
    elif law == "ease":
        s = 0.5 - 0.5 * np.cos(np.pi * t)
    elif law == "ease-in":
        s = t * t
    elif law == "ease-out":
        s = 1.0 - (1.0 - t) ** 2
    elif law == "curve":
        s = _curve(points, t)
    else:
        raise ValueError(f"unknown law {valid.shown(law)}; choose one of {', '.join(LAWS)}")
    s[0], s[-1] = 0.0, 1.0
    return s


def _curve(points, t: np.ndarray) -> np.ndarray:
    from scipy.interpolate import PchipInterpolator

    if points is None:
        raise ValueError("a user-drawn law needs its points [(t, s), …]")
    try:
        p = np.array([[float(t), float(v)] for t, v in points])
    except (TypeError, ValueError, OverflowError):
        raise ValueError("a user-drawn law's points must be (t, s) pairs of numbers") from None
    if p.ndim != 2 or p.shape[1] != 2 or len(p) < 2:
        raise ValueError("a user-drawn law needs at least two (t, s) points")
    if not np.all(np.isfinite(p)):
        raise ValueError("a user-drawn law's points must be finite")
    p = p[np.argsort(p[:, 0], kind="stable")]
    if p[0, 0] > 0:
        p = np.vstack(([0.0, 0.0], p))
    if p[-1, 0] < 1:
        p = np.vstack((p, [1.0, 1.0]))
    p[0] = (0.0, 0.0)
    p[-1] = (1.0, 1.0)
    if np.any(np.diff(p[:, 0]) <= 0):
        raise ValueError("a user-drawn law's t values must be distinct")
    if np.any(np.diff(p[:, 1]) < 0):
        raise ValueError("a user-drawn law must not go backwards (s must not decrease)")
    s = PchipInterpolator(p[:, 0], p[:, 1])(t)
    return np.maximum.accumulate(np.clip(s, 0.0, 1.0))


def increments(s: np.ndarray, total: float = 1.0) -> np.ndarray:
    """The per-step distance increments ``δ(1..Q) = total · diff(s)``."""
    total = valid.number("total", total)
    try:
        if np.iscomplexobj(s):
            raise TypeError
        s = np.asarray(s, dtype=float)
    except (TypeError, ValueError, OverflowError):
        raise ValueError("s must be real numbers (the progress s(q))") from None
    if not np.all(np.isfinite(s)):
        raise ValueError("s must be finite (the progress s(q))")
    return total * np.diff(s)
