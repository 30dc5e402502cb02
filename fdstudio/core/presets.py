"""Preset shapes: circle, polygon, star, heart and the spectra of the paper's Fig. 1.

Every preset is given as a spec string, as the CLI and the File ▸ New menu take it:
``circle``, ``polygon:6``, ``star:5``, ``star:5:0.4``, ``heart``, ``fig1a`` … ``fig1e``,
optionally with ``@N`` for the vertex count (``star:5@128``).
"""

from __future__ import annotations

import numpy as np

from . import valid
from .curves import MAX_POINTS, CurveError, _count_n, resample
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
    n = _count_n(n)
    radius = _size("radius", radius)
    return radius * np.exp(2j * np.pi * np.arange(n) / n)


def _size(name: str, value) -> float:
    """A radius or size: finite, not 0 (a point has zero extent), |value| within
    ``MAX_COORDINATE`` (docs/math.md §1)."""
    v = valid.number(name, value, -valid.MAX_COORDINATE, valid.MAX_COORDINATE, CurveError)
    if v == 0:
        raise CurveError(f"{name} must not be 0 (the shape would be a point)")
    return v


def polygon(sides: int = 6, n: int = 64, radius: float = 1.0) -> np.ndarray:
    """A regular polygon with ``sides`` corners, resampled to N by arc length."""
    sides = valid.count("sides", sides, hi=MAX_POINTS, error=CurveError)
    n = _count_n(n)
    radius = _size("radius", radius)
    if sides < 3:
        raise CurveError("a polygon needs at least 3 sides")
    corners = radius * np.exp(2j * np.pi * np.arange(sides) / sides)
    return resample(corners, n)


def star(points: int = 5, n: int = 64, inner: float = 0.45, radius: float = 1.0) -> np.ndarray:
    """A star with ``points`` tips, inner radius ``inner``·R, resampled by arc length."""
    points = valid.count("points", points, hi=MAX_POINTS // 2, error=CurveError)
    n = _count_n(n)
    radius = _size("radius", radius)
    inner = valid.number("inner", inner, error=CurveError)
    if points < 2:
        raise CurveError("a star needs at least 2 points")
    if not 0 < inner < 1:
        raise CurveError("a star's inner radius must be between 0 and 1")
    ang = np.pi / 2 + np.pi * np.arange(2 * points) / points
    r = np.where(np.arange(2 * points) % 2 == 0, radius, inner * radius)
    return resample(r * np.exp(1j * ang), n)


def heart(n: int = 64, size: float = 1.0) -> np.ndarray:
    """The classic parametric heart, resampled by arc length, counter-clockwise."""
    n = _count_n(n)
    size = _size("size", size)
    t = np.linspace(0, 2 * np.pi, 2048, endpoint=False)
    x = 16 * np.sin(t) ** 3
    y = 13 * np.cos(t) - 5 * np.cos(2 * t) - 2 * np.cos(3 * t) - np.cos(4 * t)
    z = (x + 1j * y) * (size / 17.0)
    z = z[::-1]  # counter-clockwise
    return resample(np.roll(z, 1), n)


def fig1(letter: str, n: int = 64) -> np.ndarray:
    """The shapes of the paper's Fig. 1: c(1) = FIG1_C1 plus the listed harmonics."""
    n = _count_n(n)
    if not isinstance(letter, str):
        raise CurveError(f"letter must be one of a-e, got {valid.shown(letter)}")
    letter = letter.lower()
    if letter not in _FIG1:
        raise CurveError(f"Fig. 1 has panels a-e, not {valid.shown(letter)}")
    if n < 27:
        raise CurveError("Fig. 1 shapes need N >= 27 (they use c(−13))")
    c = np.zeros(n, dtype=complex)
    c[1] = FIG1_C1
    for k, v in _FIG1[letter].items():
        c[k] = v
    return synthesize(c)


def preset(spec: str, n: int | None = None) -> np.ndarray:
    """A preset shape from its spec string (see the module docstring)."""
    if not isinstance(spec, str):
        raise CurveError(f"spec must be a preset's name (a string), got {valid.shown(spec)}")
    text = spec.strip().lower()
    if "@" in text:
        text, _, count = text.partition("@")
        try:
            n = int(count)
        except ValueError:
            raise CurveError(f"bad vertex count in {valid.shown(spec)}") from None
    n = 64 if n is None else _count_n(n)
    name, *args = text.split(":")
    try:
        nums = [float(a) for a in args]
    except ValueError:
        raise CurveError(f"bad preset parameters in {valid.shown(spec)}") from None
    if not all(np.isfinite(nums)) or any(v <= 0 for v in nums):
        raise CurveError(f"preset parameters must be finite and positive in {valid.shown(spec)}")
    if name == "circle":
        return circle(n, *(nums[:1] or [1.0]))
    if name == "polygon":
        return polygon(_whole(spec, "sides", nums[0]) if nums else 6, n)
    if name == "star":
        return star(_whole(spec, "points", nums[0]) if nums else 5, n, *(nums[1:2] or [0.45]))
    if name == "heart":
        return heart(n)
    if name.startswith("fig1") and len(name) == 5:
        return fig1(name[4], n)
    raise CurveError(f"unknown shape {valid.shown(spec)}; presets are {', '.join(PRESETS)}")


def _whole(spec: str, name: str, value: float) -> int:
    """A count given in a spec's text (``polygon:6``): 6.5 is not one."""
    if not float(value).is_integer():
        raise CurveError(f"{name} must be a whole number in {valid.shown(spec)}, got {value:g}")
    if value > MAX_POINTS:
        raise CurveError(f"{name} must be at most {MAX_POINTS:,} in {valid.shown(spec)}, got "
                         f"{value:g}")
    return int(value)
