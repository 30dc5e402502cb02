"""Preset shapes: circle, polygon, star, heart and the spectra of the paper's Fig. 1.

Every preset is given as a spec string, as the CLI and the File ▸ New menu take it:
``circle``, ``polygon:6``, ``star:5``, ``star:5:0.4``, ``heart``, ``fig1a`` … ``fig1e``,
optionally with ``@N`` for the vertex count (``star:5@128``).
"""

from __future__ import annotations

import numpy as np

from .curves import MAX_POINTS, CurveError, resample
from .descriptors import synthesize

__all__ = ["PRESETS", "FIG1_C1", "circle", "polygon", "star", "heart", "fig1", "preset"]

#: The c(1) shared by every Fig. 1 shape. The paper gives no value; we take c(1) = 4
#: against |c(k)| = 1 for the extra harmonic, large enough that the base circle stays
#: plain and small enough that each push or pull is obvious at a glance. (a) and (b) are
#: simple curves; in (c) and (d) the harmonic is stronger than 1/|k| of c(1), so each
#: push or pull turns into a small loop, and (d) still runs
#: like the others counter-clockwise (area ∝ Σ k|c(k)|² = 16 − 13 > 0); (e) sums five
#: harmonics and crosses itself.
FIG1_C1 = 4.0

PRESETS = ("circle", "polygon", "star", "heart", "fig1a", "fig1b", "fig1c", "fig1d", "fig1e")

_FIG1 = {
    "a": {2: 1.0},
    "b": {2: np.exp(1j * np.pi / 3)},
    "c": {5: 1.0},
    "d": {-13: 1.0},
    # (e): the paper names the frequencies, not the values; these are ours
    "e": {2: 0.5, 3: 0.4 * np.exp(1j * np.pi / 4), -4: 0.6, 5: 0.3 * np.exp(-1j * np.pi / 2),
          11: 0.15},
}


def circle(n: int = 64, radius: float = 1.0) -> np.ndarray:
    """A circle of radius R sampled uniformly: c(1) = R, every other c(k) = 0 (§2)."""
    return radius * np.exp(2j * np.pi * np.arange(n) / n)


def polygon(sides: int = 6, n: int = 64, radius: float = 1.0) -> np.ndarray:
    """A regular polygon with ``sides`` corners, resampled to N by arc length."""
    if sides < 3:
        raise CurveError("a polygon needs at least 3 sides")
    corners = radius * np.exp(2j * np.pi * np.arange(sides) / sides)
    return resample(corners, n)


def star(points: int = 5, n: int = 64, inner: float = 0.45, radius: float = 1.0) -> np.ndarray:
    """A star with ``points`` tips, inner radius ``inner``·R, resampled by arc length."""
    if points < 2:
        raise CurveError("a star needs at least 2 points")
    if not 0 < inner < 1:
        raise CurveError("a star's inner radius must be between 0 and 1")
    ang = np.pi / 2 + np.pi * np.arange(2 * points) / points
    r = np.where(np.arange(2 * points) % 2 == 0, radius, inner * radius)
    return resample(r * np.exp(1j * ang), n)


def heart(n: int = 64, size: float = 1.0) -> np.ndarray:
    """The classic parametric heart, resampled by arc length, counter-clockwise."""
    t = np.linspace(0, 2 * np.pi, 2048, endpoint=False)
    x = 16 * np.sin(t) ** 3
    y = 13 * np.cos(t) - 5 * np.cos(2 * t) - 2 * np.cos(3 * t) - np.cos(4 * t)
    z = (x + 1j * y) * (size / 17.0)
    z = z[::-1]  # counter-clockwise
    return resample(np.roll(z, 1), n)


def fig1(letter: str, n: int = 64) -> np.ndarray:
    """The shapes of the paper's Fig. 1: c(1) = FIG1_C1 plus the listed harmonics."""
    letter = letter.lower()
    if letter not in _FIG1:
        raise CurveError(f"Fig. 1 has panels a-e, not {letter!r}")
    if n < 27:
        raise CurveError("Fig. 1 shapes need N >= 27 (they use c(−13))")
    c = np.zeros(n, dtype=complex)
    c[1] = FIG1_C1
    for k, v in _FIG1[letter].items():
        c[k] = v
    return synthesize(c)


def preset(spec: str, n: int | None = None) -> np.ndarray:
    """A preset shape from its spec string (see the module docstring)."""
    text = spec.strip().lower()
    if "@" in text:
        text, _, count = text.partition("@")
        try:
            n = int(count)
        except ValueError:
            raise CurveError(f"bad vertex count in {spec!r}") from None
    n = 64 if n is None else int(n)
    if n < 3:
        raise CurveError("N must be at least 3")
    if n > MAX_POINTS:
        raise CurveError(f"N = {n:,} is above the limit of {MAX_POINTS:,}")
    name, *args = text.split(":")
    try:
        nums = [float(a) for a in args]
    except ValueError:
        raise CurveError(f"bad preset parameters in {spec!r}") from None
    if not all(np.isfinite(nums)) or any(v <= 0 for v in nums):
        raise CurveError(f"preset parameters must be finite and positive in {spec!r}")
    if name == "circle":
        return circle(n, *(nums[:1] or [1.0]))
    if name == "polygon":
        return polygon(int(nums[0]) if nums else 6, n)
    if name == "star":
        return star(int(nums[0]) if nums else 5, n, *(nums[1:2] or [0.45]))
    if name == "heart":
        return heart(n)
    if name.startswith("fig1") and len(name) == 5:
        return fig1(name[4], n)
    raise CurveError(f"unknown shape {spec!r}; presets are {', '.join(PRESETS)}")
