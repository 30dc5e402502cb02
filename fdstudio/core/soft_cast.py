"""Soft casting (beyond the paper, docs/math.md §8): casting whose cut-off is Gaussian.

Today's casting (``cutoff="sharp"``) truncates both shapes to ``|k| <= ν``; a sharp
truncation rings (Gibbs), and the ringing folds thin shapes into loops. Soft casting
weights every component by

    g_ν(k) = exp(−max(k² − 1, 0) / (2ν²))

(the weights of interpolate's ``frame_nu``: c(0) and c(±1) are kept), and replaces the
side phases by the *heat flow* of the key shape — a continuous path through its scale
space, which does not jump where the sharp cut would:

- phase 1: c(u) = g_ν(k)^u · c_0(k), u = the phase's law value 0 … 1, so frame Q1 is
  exactly c'_0 = g_ν·c_0;
- phase 2: a fixed mode from c'_0 to c'_Q (``phase_modes[1]``; polar when the modes are
  not given: at ν ≈ 1 both smoothed shapes are nearly their ellipse term c(±1), and polar
  keeps |c(1)| > |c(−1)| all the way, so the ellipse cannot turn inside out);
- phase 3: c(u) = g_ν(k)^(1−u) · c_Q(k), the heat flow of the end shape backwards.

Under ``cutoff="soft"`` the side phases are always the heat flow: ``phase_modes[0]`` and
``phase_modes[2]`` are validated like any phase mode but not used (one ``phase_modes``
string picks the middle phase). Every phase keeps its own law (``phase_laws``,
``phase_ratios``); c(0) — position — does not move in a side phase (g_ν(0) = 1).

:data:`SOFT_CANDIDATES` is the family of soft casting settings measured on the icon pairs
(benchmarks/explore_soft_cast.py) for ``auto`` to try; :func:`soft_candidates` gives them
for one pair size and Q.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from . import valid
from .descriptors import frequencies
from .laws import progress

__all__ = ["CUTOFFS", "SOFT_CANDIDATES", "check_cutoff", "soft_exponents", "soft_weights",
           "heat_flow", "soft_candidates"]

#: The cut-offs casting may use: the paper's truncation or the Gaussian of soft casting.
CUTOFFS = ("sharp", "soft")

#: The soft casting candidates for ``auto`` (label, interpolate keywords, the phase
#: proportion as three weights scaled to Q by :func:`soft_candidates`), in a fixed order.
#: Measured on the 60 single icon pairs of the quality benchmark (N = 256, Q = 20, the
#: whole path on the 8·Q grid; benchmarks/explore_soft_cast.py): today's candidates
#: together are crossing-free on 33 pairs, the first of these alone on 60. Median area
#: deviation 0.233, 0.209, 0.186 (sharp casting ν = 6: 0.232); one call 0.55–0.8× as long
#: as sharp casting's.
SOFT_CANDIDATES: tuple[tuple[str, dict[str, Any], tuple[int, int, int]], ...] = (
    # 60 of 60 pairs crossing-free along the whole path, the end shape as given
    ("soft casting ν=1, phases 1:2:1",
     {"mode": "cast", "cutoff": "soft", "nu": 1, "phase_modes": ["hfs", "polar", "hfs"]},
     (1, 2, 1)),
    # 53 of 60, keeping more of the shapes' detail in the middle
    ("soft casting ν=2, phases 1:2:1",
     {"mode": "cast", "cutoff": "soft", "nu": 2, "phase_modes": ["hfs", "linear", "hfs"]},
     (1, 2, 1)),
    # 45 of 60, more detail still
    ("soft casting ν=3, phases 1:2:1",
     {"mode": "cast", "cutoff": "soft", "nu": 3, "phase_modes": ["hfs", "linear", "hfs"]},
     (1, 2, 1)),
)


def check_cutoff(value: Any) -> str:
    """``value`` if it is one of :data:`CUTOFFS`; ``ValueError`` naming it otherwise."""
    return valid.choice("cutoff", value, CUTOFFS)


def soft_exponents(n: int, nu: float) -> np.ndarray:
    """max(k² − 1, 0)/(2ν²) for the N frequencies k: g_ν = exp(−this)."""
    k2 = frequencies(n).astype(float) ** 2
    return np.maximum(k2 - 1.0, 0.0) / (2.0 * float(nu) ** 2)


def soft_weights(n: int, nu: float) -> np.ndarray:
    """g_ν(k) = exp(−max(k² − 1, 0)/(2ν²)), shape (N,): 1 at k = 0 and ±1."""
    return np.exp(-soft_exponents(n, nu))


def heat_flow(c: np.ndarray, nu: float, u: np.ndarray, scale: float = 1.0) -> np.ndarray:
    """scale · g_ν(k)^u · c(k) for every u, shape (len(u), N): the heat flow of ``c``.

    u = 0 is ``c`` itself and u = 1 is g_ν·c exactly (``exp(−1·e)`` is ``exp(−e)``)."""
    u = np.asarray(u, dtype=float)
    e = soft_exponents(c.shape[-1], nu)
    return np.exp(-u[:, None] * e[None, :]) * (scale * c)[None, :]


def side_spectra(c: np.ndarray, nu: float, frames: int, ph, backwards: bool,
                 scale: float = 1.0) -> np.ndarray:
    """A side phase of soft casting on its own law: (frames + 1, N) spectra.

    Phase 1 (``backwards`` False) runs c(u) = g_ν^u·c_0 from c_0 to g_ν·c_0; phase 3
    (``backwards`` True) runs c(u) = g_ν^(1−u)·c_Q from g_ν·c_Q to c_Q."""
    u = progress(frames, ph.law, ph.ratio, ph.points)
    return heat_flow(c, nu, 1.0 - u if backwards else u, scale)


def soft_candidates(n: int, frames: int) -> list[tuple[str, dict[str, Any]]]:
    """(label, interpolate keywords) of every soft casting candidate for N vertices and Q
    frames, in the order of :data:`SOFT_CANDIDATES` (none when Q < 3 or N < 3: casting
    needs three phases of at least one step)."""
    if frames < 3 or n < 3:
        return []
    out = []
    for label, kw, weights in SOFT_CANDIDATES:
        settings = dict(kw)
        settings["phase_modes"] = list(kw["phase_modes"])
        settings["phases"] = _proportion(frames, weights)
        out.append((label, settings))
    return out


def _proportion(frames: int, weights: tuple[int, int, int]) -> list[int]:
    """Three whole phase lengths ≥ 1 summing to Q in about the proportion ``weights``."""
    total = sum(weights)
    q1 = max(1, round(frames * weights[0] / total))
    q3 = max(1, round(frames * weights[2] / total))
    q2 = frames - q1 - q3
    if q2 < 1:
        q1, q2, q3 = 1, frames - 2, 1
    return [int(q1), int(q2), int(q3)]
