"""Pins: correspondence hints that land on one vertex index of both contours (docs/math.md §16).

A pin pairs a point of one outline with a point of the other (Flash's "shape hints"). Both
contours are resampled so that the arcs between consecutive pins get the same vertex
count on both, and pin a is vertex 0 of both — alignment then leaves the start alone.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np

from . import valid

__all__ = ["pin_resample", "snap", "point_at"]


def _arc(z: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    closed = np.append(z, z[0])
    cum = np.concatenate(([0.0], np.cumsum(np.abs(np.diff(closed)))))
    return closed, cum


def _snap(z: np.ndarray, p: complex) -> float:
    """Arc-length position of the point of closed polygon ``z`` nearest ``p``."""
    closed, cum = _arc(z)
    a, d = closed[:-1], np.diff(closed)
    den = np.abs(d) ** 2
    with np.errstate(divide="ignore", invalid="ignore"):
        t = np.where(den > 0, np.real(np.conj(d) * (p - a)) / den, 0.0)
    t = np.clip(t, 0.0, 1.0)
    e = int(np.argmin(np.abs(a + t * d - p)))
    return float(cum[e] + t[e] * np.sqrt(den[e]))


def _at(z: np.ndarray, t: np.ndarray) -> np.ndarray:
    closed, cum = _arc(z)
    t = np.mod(t, cum[-1])
    return np.interp(t, cum, closed.real) + 1j * np.interp(t, cum, closed.imag)


def _point(p) -> complex:
    try:
        x, y = p
        out = complex(float(x), float(y))
    except (TypeError, ValueError, OverflowError):
        raise ValueError(f"a pin point is (x, y), got {valid.shown(p)}") from None
    if not (abs(out.real) <= valid.MAX_COORDINATE and abs(out.imag) <= valid.MAX_COORDINATE):
        raise ValueError(f"a pin point must be finite and within ±{valid.MAX_COORDINATE:.0e}, "
                         f"got {valid.shown(p)}")
    return out


def _scaled_point(p, k: int) -> tuple[float, float]:
    """Pin point ``p`` times 2**k, exactly (in a tiny pair's units)."""
    z = _point(p)
    try:
        return math.ldexp(z.real, k), math.ldexp(z.imag, k)
    except OverflowError:
        raise ValueError(f"a pin point {valid.shown(p)} is too far from the contours, "
                         "which are below 1e-120 in size") from None


def _pin_pairs(pins) -> list:
    """The pins as a list of ``(p, q)`` pairs (each point is checked by :func:`_point`)."""
    try:
        items = list(pins)
    except TypeError:
        raise ValueError(f"pins are a list of ((x0, y0), (x1, y1)), got {valid.shown(pins)}"
                         ) from None
    out = []
    for pin in items:
        try:
            p, q = pin
        except (TypeError, ValueError):
            raise ValueError(f"a pin is ((x0, y0), (x1, y1)), got {valid.shown(pin)}"
                             ) from None
        out.append((p, q))
    return out


def _check_cyclic(first: np.ndarray, second: np.ndarray) -> np.ndarray:
    """The pins sorted along ``first``, refused when ``second`` does not keep that order."""
    order = np.argsort(first, kind="stable")
    for pos, name in ((first[order], "start"), (np.sort(second), "end")):
        if pos.size > 1 and np.any(np.diff(pos) <= 0):
            raise ValueError(f"two pins are at the same point of the {name} outline")
    seq = second[order]
    if seq.size > 2:
        descents = int(np.count_nonzero(np.diff(seq) < 0)) + int(seq[0] < seq[-1])
        if descents != 1:
            raise ValueError("pins are crossed: they must keep the same order along both "
                             "outlines (a, b, c … the same way round on both)")
    return order


def _largest_remainder(share: np.ndarray, n: int, minimum: int = 1) -> np.ndarray:
    m = share.size
    if n < minimum * m:
        raise ValueError(f"{n} vertices are too few for {m} pins")
    extra = share / share.sum() * (n - minimum * m)
    counts = np.floor(extra).astype(np.int64) + minimum
    rest = n - int(counts.sum())
    if rest:
        counts[np.argsort(-(extra - np.floor(extra)), kind="stable")[:rest]] += 1
    return counts


def pin_resample(
    za: np.ndarray,
    zb: np.ndarray,
    n: int,
    pins: Sequence,
    fixed: str | None = None,
) -> tuple[np.ndarray, np.ndarray]:
    """Resample a contour pair so each pin lands on the same vertex index (docs/math.md §16).

    Parameters
    ----------
    za, zb : the two contours, running the same way.
    n : the vertex count of both results.
    pins : ``[((x0, y0), (x1, y1)), …]``, a point near each outline (snapped to the
        nearest point of it). Pin 0 becomes vertex 0 of both.
    fixed : ``None`` (both are resampled: the arcs between consecutive pins get the same
        vertex count on both, in proportion to the arc's mean share of the perimeter, and
        vertices are spread by arc length within each arc); ``"a"`` or ``"b"``: that
        contour already has ``n`` vertices and is kept as it is (a key fixed by its other
        segment, docs/math.md §15) — its pins snap to its nearest vertices and the other contour
        is resampled to land on them.

    Raises
    ------
    ValueError when the pins are crossed (not in the same cyclic order on both), two
    pins share a point, or there are more pins than vertices.
    """
    za = valid.coordinates("za", za)
    zb = valid.coordinates("zb", zb)
    for name, z in (("za", za), ("zb", zb)):
        if z.ndim != 1:
            raise ValueError(f"{name} must be one curve, complex (N,), got shape {z.shape}")
        valid.extent(name, z)
    n = valid.count("n", n, 3, valid.MAX_POINTS)
    valid.pin_points("pins", pins)
    pins = _pin_pairs(pins)
    k = valid.tiny_exponent(za, zb)
    if k:  # docs/math.md §1: a tiny pair's squares would underflow; work in its units
        a2, b2 = pin_resample(valid.scaled(za, k), valid.scaled(zb, k), n,
                              [(_scaled_point(p, k), _scaled_point(q, k)) for p, q in pins],
                              fixed)
        return valid.scaled(a2, -k), valid.scaled(b2, -k)
    if fixed == "b":
        b2, a2 = pin_resample(zb, za, n, [(q, p) for p, q in pins], fixed="a")
        return a2, b2
    pts = [(_point(p), _point(q)) for p, q in pins]
    if not pts:
        raise ValueError("no pins given")
    if len(pts) > n:
        raise ValueError(f"{len(pts)} pins are more than the {n} vertices")
    tb = np.array([_snap(zb, q) for _, q in pts])
    lb = float(_arc(zb)[1][-1])
    if fixed == "a":
        if za.size != n:
            raise ValueError(f"the fixed contour has {za.size} vertices, not {n}")
        ia = np.array([int(np.argmin(np.abs(za - p))) for p, _ in pts])
        order = _check_cyclic(ia.astype(float), tb)
        order = np.roll(order, -int(np.flatnonzero(order == 0)[0]))
        nxt = np.roll(order, -1)
        counts = np.mod(ia[nxt] - ia[order], n)
        counts[counts == 0] = n  # one pin: the whole curve
        out_b = np.empty(n, dtype=complex)
        for k, kn, c in zip(order, nxt, counts, strict=True):
            arc_b = float(np.mod(tb[kn] - tb[k], lb)) if len(pts) > 1 else lb
            out_b[np.mod(ia[k] + np.arange(c), n)] = _at(zb, tb[k] + np.arange(c) * (arc_b / c))
        return za.copy(), out_b
    if fixed is not None:
        raise ValueError(f"fixed must be None, 'a' or 'b', got {valid.shown(fixed)}")
    ta = np.array([_snap(za, p) for p, _ in pts])
    la = float(_arc(za)[1][-1])
    order = _check_cyclic(ta, tb)
    order = np.roll(order, -int(np.flatnonzero(order == 0)[0]))
    nxt = np.roll(order, -1)
    arc_a = np.mod(ta[nxt] - ta[order], la)
    arc_b = np.mod(tb[nxt] - tb[order], lb)
    if len(pts) == 1:
        arc_a[:], arc_b[:] = la, lb
    counts = _largest_remainder(arc_a / la + arc_b / lb, n)
    out_a = np.empty(n, dtype=complex)
    out_b = np.empty(n, dtype=complex)
    row = 0
    for k, c, sa, sb in zip(order, counts, arc_a, arc_b, strict=True):
        j = np.arange(c)
        out_a[row : row + c] = _at(za, ta[k] + j * (sa / c))
        out_b[row : row + c] = _at(zb, tb[k] + j * (sb / c))
        row += c
    return out_a, out_b


def snap(z: np.ndarray, p) -> complex:
    """The point of closed polygon ``z`` nearest ``p`` (a complex or an (x, y) pair)."""
    p = _point(p) if isinstance(p, tuple | list | np.ndarray) else complex(p)
    z = np.asarray(z, dtype=complex)
    return complex(_at(z, np.array([_snap(z, p)]))[0])


def point_at(z: np.ndarray, t) -> np.ndarray:
    """Points of closed polygon ``z`` at arc lengths ``t`` from vertex 0 (taken mod the
    perimeter)."""
    return _at(np.asarray(z, dtype=complex), np.atleast_1d(np.asarray(t, dtype=float)))
