"""What one frequency does to the circle, and epicycles: numpy helpers for the teaching views.

Paper §2, as pinned down by docs/math.md §2: a shape made of ``c(0)``, ``c(1) = R·e^{jφ₁}`` and one
more ``c(k) = a·e^{jθ}`` is

    z(s) = c(0) + c(1)·e^{is} + c(k)·e^{iks},    s ∈ [0, 2π),

and ``|z(s) − c(0)|² = R² + a² + 2Ra·cos((k − 1)s + θ − φ₁)``. The radius has exactly
``|k − 1|`` maxima — where c(k) *pushes the circle out* — and ``|k − 1|`` minima halfway
between them — where it *pulls it in*; the paper speaks of pushes for k ≥ 2 (at k − 1
points) and of pulls for k ≤ −1 (at 1 − k points), but both happen for every k ∉ {0, 1}.
Vertex ``i`` of an N-gon sits at ``s = 2π·i/N`` (counted from 0), so (p = 0 … |k−1|−1,
mod N)::

    maxima (pushed out):  i = N·(p + (φ₁ − θ)/2π) / (k − 1)
    minima (pulled in):   i = N·(p + ½ + (φ₁ − θ)/2π) / (k − 1)

The paper prints the positions as ``i = N/(2(k−1)) + p·N/(k−1) + θN/(2π)``: at θ = 0 (and a
real positive c(1)) those are the *minima*, and its θ term lacks the ``1/(k−1)`` and the
sign (the pattern turns by −θ/(k−1)). :func:`radius_extrema` gives both kinds from the
corrected formulas; :func:`push_pull_parameters` the maxima alone; :func:`paper_positions`
keeps the printed formula for comparison only. On the N vertices themselves the count can
differ from ``|k − 1|`` when ``|k − 1| > N/2`` (aliasing).

Epicycles: ``z(s) = Σ_k c(k)·e^{iks}`` (k over :func:`~fdstudio.core.frequencies`) is a
chain of phasors, one per k, turning at k turns per turn of s; at ``s = 2π·i/N`` the end
of the full chain is vertex ``z[i]`` exactly (eq. 2).

No Qt here.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

from .descriptors import frequencies, synthesize

__all__ = [
    "push_pull_count",
    "push_pull_kind",
    "push_pull_parameters",
    "push_pull_points",
    "RadiusExtrema",
    "radius_extrema",
    "extrema_vertices",
    "extrema_sentence",
    "paper_positions",
    "three_term_curve",
    "base_circle",
    "frequency_sentence",
    "epicycle_order",
    "epicycle_chain",
    "partial_curve",
    "energy_captured",
    "cumulative_energy",
    "format_k",
    "frequency_bounds",
]

_TAU = 2.0 * np.pi


def format_k(k: int) -> str:
    """``k`` as the docs write it, with a true minus sign: ``5``, ``−13``."""
    k = int(k)
    return f"−{-k}" if k < 0 else str(k)


def frequency_bounds(n: int) -> tuple[int, int]:
    """(lowest, highest) k of :func:`~fdstudio.core.frequencies` for N, without the array."""
    n = int(n)
    return -((n - 1) // 2), n // 2


def push_pull_count(k: int) -> int:
    """How many points c(k) pushes (k ≥ 2) or pulls (k ≤ −1) the circle at: ``|k − 1|``.

    0 for k = 0 (the position) and k = 1 (the circle itself).
    """
    k = int(k)
    return abs(k - 1) if k >= 2 or k <= -1 else 0


def push_pull_kind(k: int) -> str:
    """``"push"`` (k ≥ 2), ``"pull"`` (k ≤ −1), ``"size"`` (k = 1) or ``"position"`` (k = 0)."""
    k = int(k)
    if k >= 2:
        return "push"
    if k <= -1:
        return "pull"
    return "size" if k == 1 else "position"


def _phases(c1: complex, ck: complex) -> tuple[float, float]:
    # the phase of 0 is taken as 0 (the radius is then constant: no extremum is special)
    phi1 = float(np.angle(c1)) if c1 != 0 else 0.0
    theta = float(np.angle(ck)) if ck != 0 else 0.0
    return phi1, theta


def _extrema_s(c1: complex, ck: complex, k: int, half: float) -> np.ndarray:
    count = push_pull_count(k)
    if count == 0:
        return np.zeros(0)
    phi1, theta = _phases(c1, ck)
    m = np.arange(count) + half
    s = np.mod((phi1 - theta + _TAU * m) / (int(k) - 1), _TAU)
    s[s >= _TAU] = 0.0  # mod of a tiny negative value rounds up to 2π
    return np.sort(s)


def push_pull_parameters(c1: complex, ck: complex, k: int) -> np.ndarray:
    """The parameters s ∈ [0, 2π) where c(k) pushes the circle out (paper §2, docs/math.md §2).

    They are the maxima of ``|z(s) − c(0)|`` for ``z = c(0) + c(1)e^{is} + c(k)e^{iks}``:
    ``s_m = (arg c(1) − θ + 2πm) / (k − 1)``, m = 0 … |k − 1| − 1, θ = arg c(k); for the
    minima as well see :func:`radius_extrema`.

    Parameters
    ----------
    c1, ck : complex
        c(1) and c(k). When one of them is 0 the distance is constant; the positions are
        then where a real positive c(k) would act (the phase of 0 taken as 0).
    k : int
        The frequency; no points for k = 0 or 1.

    Returns
    -------
    s : float array (|k − 1|,), sorted, in [0, 2π).
    """
    return _extrema_s(c1, ck, k, 0.0)


def push_pull_points(c0: complex, c1: complex, ck: complex, k: int) -> np.ndarray:
    """The points of the three-term curve at :func:`push_pull_parameters` (the maxima)."""
    s = push_pull_parameters(c1, ck, k)
    return three_term_curve(c0, c1, ck, k, s=s)


class RadiusExtrema(NamedTuple):
    """Where c(k) pushes the circle out (maxima of the radius) and pulls it in (minima).

    ``pushed_s`` / ``pulled_s``: parameters in [0, 2π), sorted, ``|k − 1|`` each;
    ``pushed`` / ``pulled``: the points of the three-term curve there (complex).
    Vertex ``i`` is at ``s = 2π·i/N``; :func:`extrema_vertices` gives the indices.
    """

    pushed_s: np.ndarray
    pulled_s: np.ndarray
    pushed: np.ndarray
    pulled: np.ndarray


def radius_extrema(c0: complex, c1: complex, ck: complex, k: int) -> RadiusExtrema:
    """The maxima and minima of ``|z(s) − c(0)|`` for ``c(0) + c(1)e^{is} + c(k)e^{iks}``.

    docs/math.md §2, any sign of k, any ``φ₁ = arg c(1)``: maxima at
    ``s = (φ₁ − θ + 2πp)/(k − 1)`` (radius ``|c(1)| + |c(k)|``, the circle pushed out),
    minima at ``s = (φ₁ − θ + 2π(p + ½))/(k − 1)`` (radius ``||c(1)| − |c(k)||``, pulled
    in), p = 0 … |k − 1| − 1, θ = arg c(k). Empty for k = 0 and k = 1.

    Parameters
    ----------
    c0, c1, ck : complex
        c(0), c(1) and c(k). When c(1) or c(k) is 0 the radius is constant; the
        positions are then where a real positive one would act.
    k : int
        The frequency.
    """
    up = _extrema_s(c1, ck, k, 0.0)
    down = _extrema_s(c1, ck, k, 0.5)
    return RadiusExtrema(up, down, three_term_curve(c0, c1, ck, k, s=up),
                         three_term_curve(c0, c1, ck, k, s=down))


def extrema_vertices(n: int, c1: complex, ck: complex, k: int) -> tuple[np.ndarray, np.ndarray]:
    """(pushed, pulled) positions as 0-based vertex indices in [0, N), sorted (docs/math.md §2).

    ``i = N·(p + (φ₁ − θ)/2π)/(k − 1)`` for the maxima, ``p + ½`` for the minima, mod N.
    They are positions on the continuous curve, so in general not whole numbers; on the
    N vertices themselves the count can differ when ``|k − 1| > N/2`` (aliasing).
    """
    n = int(n)
    if n < 1:
        raise ValueError("N must be at least 1")
    count = push_pull_count(k)
    if count == 0:
        return np.zeros(0), np.zeros(0)
    phi1, theta = _phases(c1, ck)
    p = np.arange(count, dtype=float)
    out = []
    for half in (0.0, 0.5):
        i = np.mod(n * (p + half + (phi1 - theta) / _TAU) / (int(k) - 1), n)
        i[i >= n] = 0.0
        out.append(np.sort(i))
    return out[0], out[1]


def _vertex_list(i: np.ndarray, most: int = 6) -> str:
    words = [f"{round(float(v), 1):g}" for v in i[:most]]
    if i.size > most:
        words.append("…")
    return ", ".join(words)


def extrema_sentence(n: int, c1: complex, ck: complex, k: int) -> str:
    """One status-bar sentence saying where c(k) pushes the circle out and pulls it in.

    k ≥ 2 starts with the pushes and k ≤ −1 with the pulls (the paper's words for each);
    both are said, with the 0-based vertex indices of :func:`extrema_vertices`, e.g.
    ``"c(5) pushes the circle out at 4 points (vertices 0, 16, 32, 48) and pulls it in
    between them at 4 points (vertices 8, 24, 40, 56)."`` For k = 0 and 1 it is
    :func:`frequency_sentence`.
    """
    kind = push_pull_kind(k)
    if kind not in ("push", "pull"):
        return frequency_sentence(k)
    count = push_pull_count(k)
    pts = "point" if count == 1 else "points"
    vx = "vertex" if count == 1 else "vertices"
    up, down = extrema_vertices(n, c1, ck, k)
    name = f"c({format_k(k)})"
    push = f"at {count} {pts} ({vx} {_vertex_list(up)})"
    pull = f"at {count} {pts} ({vx} {_vertex_list(down)})"
    if kind == "push":
        other = (f"at the opposite point (vertex {_vertex_list(down)})" if count == 1
                 else f"between them {pull}")
        text = f"{name} pushes the circle out {push} and pulls it in {other}."
    else:
        other = f"between them {push}"  # k ≤ −1 has at least two points
        text = f"{name} pulls the circle in {pull} and pushes it out {other}."
    if ck == 0 or c1 == 0:
        text += f" Now {name if ck == 0 else 'c(1)'} = 0, so the radius is constant."
    return text


def paper_positions(n: int, k: int, theta: float) -> np.ndarray:
    """The paper's printed push/pull positions, as vertex indices counted from 1 (§2).

    ``i = N/(2|k−1|) + p·N/|k−1| + θN/(2π)``, p = 1 … |k − 1|, taken modulo N. Kept for
    comparison only (see the module docstring): at θ = 0 these are the minima, and the
    θ term is wrong; FD Studio marks the extrema of :func:`radius_extrema` instead.
    """
    count = push_pull_count(k)
    if count == 0:
        return np.zeros(0)
    p = np.arange(1, count + 1)
    i = n / (2 * count) + p * n / count + theta * n / _TAU
    return np.sort(np.mod(i, n))


def three_term_curve(c0: complex, c1: complex, ck: complex, k: int,
                     samples: int = 512, s: np.ndarray | None = None) -> np.ndarray:
    """The curve made of c(0), c(1) and c(k) alone: ``c0 + c1·e^{is} + ck·e^{iks}``.

    Parameters
    ----------
    samples : points over one turn (used when ``s`` is None), endpoint excluded.
    s : explicit parameters, e.g. ``2π·arange(N)/N`` for the N-gon's own vertices.
    """
    if s is None:
        s = np.arange(int(samples)) * (_TAU / int(samples))
    s = np.asarray(s, dtype=float)
    return c0 + c1 * np.exp(1j * s) + ck * np.exp(1j * int(k) * s)


def base_circle(c0: complex, c1: complex, samples: int = 256) -> np.ndarray:
    """The base circle ``c(0) + c(1)·e^{is}`` (the shape with every other c(k) zero)."""
    s = np.arange(int(samples)) * (_TAU / int(samples))
    return c0 + c1 * np.exp(1j * s)


def frequency_sentence(k: int) -> str:
    """One sentence saying what c(k) does (status bar, tooltips)."""
    k = int(k)
    kind = push_pull_kind(k)
    name = f"c({format_k(k)})"
    if kind == "position":
        return f"{name} is the position: the centroid of the vertices."
    if kind == "size":
        return f"{name} is the base circle: its size and rotation."
    count = push_pull_count(k)
    points = "point" if count == 1 else "points"
    verb = "pushes" if kind == "push" else "pulls"
    return (f"{name} {verb} the circle at {count} {points}, evenly spaced; "
            "its phase rotates them.")


def epicycle_order(c: np.ndarray, by: str = "magnitude") -> np.ndarray:
    """FFT-order indices of the phasors, c(0) excluded (it anchors the chain).

    ``by="magnitude"``: descending |c(k)| (ties by ascending |k|);
    ``by="frequency"``: ascending |k|, the positive one first (1, −1, 2, −2, …).
    """
    c = np.asarray(c, dtype=complex)
    n = c.shape[-1]
    k = frequencies(n)[1:]
    idx = np.arange(1, n)
    if by == "magnitude":
        order = np.lexsort((k < 0, np.abs(k), -np.abs(c[1:])))
    elif by == "frequency":
        order = np.lexsort((k < 0, np.abs(k)))
    else:
        raise ValueError(f"unknown epicycle order {by!r}; use 'magnitude' or 'frequency'")
    return idx[order]


def epicycle_chain(c: np.ndarray, s: float, order: np.ndarray | None = None,
                   count: int | None = None) -> np.ndarray:
    """The joints of the phasor chain at parameter ``s``.

    Parameters
    ----------
    c : descriptors (N,) in FFT order.
    s : the parameter (time), ``2π·i/N`` is vertex i.
    order : FFT-order indices of the phasors (default :func:`epicycle_order` by magnitude).
    count : how many phasors (default all N − 1).

    Returns
    -------
    joints : complex (count + 1,): c(0), then each partial sum; the last one is the pen.
    """
    c = np.asarray(c, dtype=complex)
    if order is None:
        order = epicycle_order(c)
    order = np.asarray(order)[: (len(order) if count is None else max(0, int(count)))]
    k = frequencies(c.size)[order]
    terms = c[order] * np.exp(1j * k * float(s))
    out = np.empty(order.size + 1, dtype=complex)
    out[0] = c[0]
    np.cumsum(terms, out=out[1:])
    out[1:] += c[0]
    return out


def partial_curve(c: np.ndarray, order: np.ndarray, count: int) -> np.ndarray:
    """The N-gon drawn by the first ``count`` phasors of ``order`` (plus c(0))."""
    c = np.asarray(c, dtype=complex)
    kept = np.zeros_like(c)
    kept[0] = c[0]
    sel = np.asarray(order)[: max(0, int(count))]
    kept[sel] = c[sel]
    return synthesize(kept)


def energy_captured(c: np.ndarray, indices: np.ndarray) -> float:
    """Share of the shape's energy ``Σ_{k≠0} |c(k)|²`` held by ``indices`` (c(0) left out).

    Returns 1.0 for a shape with no energy (a single point).
    """
    c = np.asarray(c, dtype=complex)
    power = np.abs(c) ** 2
    total = float(power[1:].sum())
    if total <= 0:
        return 1.0
    sel = np.asarray(indices, dtype=int)
    sel = np.unique(sel[sel != 0])
    return float(power[sel].sum() / total)


def cumulative_energy(c: np.ndarray, order: np.ndarray) -> np.ndarray:
    """``energy_captured`` for the first 1, 2, … len(order) phasors at once."""
    c = np.asarray(c, dtype=complex)
    power = np.abs(c) ** 2
    total = float(power[1:].sum())
    csum = np.cumsum(power[np.asarray(order, dtype=int)])
    if total <= 0:
        return np.ones_like(csum)
    return np.minimum(csum / total, 1.0)
