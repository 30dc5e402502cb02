"""Holes ride with their outer (``holes="relative"``, docs/math.md §14).

A paired hole whose outer is paired is interpolated in its outer's moving frame. ``T_q``
is the similarity (translation and uniform scale) that carries the outer's box at frame
0 to its box at frame q — a box is the bounding box, its centre and its larger side — so
``T_0`` is the identity and ``T_Q`` carries A's outer box to B's. The hole's pair is
interpolated as the *local pair* ``(h_A, T_Q⁻¹(h_B))`` with the pair's own mode and
settings (:func:`local_pairs`), and frame q is then mapped by ``T_q`` measured on the
outer's columns of that same frame (:func:`place`). In linear mode the hole's in-between
is ``T_q((1 − s)·h_A + s·T_Q⁻¹(h_B))``.

Because ``T_q`` is measured on the frame itself, :func:`place` works on any frames of the
segment's path — the frames, a visually paced path, a grid finer than the frames — and
the keys stay exact: frames 0 and Q of a riding hole are set back to its matched
contours bit for bit. A similarity never changes whether a contour crosses itself.

Which contour is a hole's outer (:func:`outers`): the innermost contour containing it
(the nesting of docs/math.md §14, :func:`fdstudio.core.shape._nesting`), found on each
key's matched polygons; a hole rides only where its outer is the same contour pair in
both keys, that pair is an outer with a partner on both sides, and the hole itself has a
partner. Every other contour — outers, unpaired contours, holes of unpaired outers — is
left as it is.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np

from . import valid
from .matching import MatchedPair
from .shape import _nesting, _parents

__all__ = ["HOLES", "check_holes", "pop_holes", "outers", "riding", "local_pairs", "place",
           "split_holes"]

#: ``holes``: ``"page"`` (every contour interpolated in the page's coordinates, the
#: paper's and the default) or ``"relative"`` (paired holes ride with their outer).
HOLES = ("page", "relative")


def check_holes(value: Any) -> str:
    """``value`` if it is one of :data:`HOLES`; ``ValueError`` naming it otherwise."""
    return valid.choice("holes", value, HOLES,
                        " (holes fixed on the page, or riding with their outer)")


def pop_holes(options: dict[str, Any]) -> str:
    """Take ``holes`` out of interpolate keywords (default ``"page"``), checked."""
    return check_holes(options.pop("holes", "page"))


def split_holes(settings: dict[str, Any]) -> tuple[str, dict[str, Any]]:
    """(``holes``, the other keywords) of one pair's settings (a copy; checked)."""
    rest = dict(settings)
    return pop_holes(rest), rest


def _side_parents(contours: Sequence[np.ndarray], present: list[int]
                  ) -> dict[int, int | None]:
    """Pair index → the pair index of its innermost containing contour, on one key
    (only the contours present on that key: a missing one is a point)."""
    if len(present) < 2:
        return {t: None for t in present}
    inside, _, area = _nesting([np.asarray(contours[t], dtype=complex) for t in present])
    par = _parents(inside, area)
    return {t: (None if p is None else present[p]) for t, p in zip(present, par, strict=True)}


def outers(matched: MatchedPair) -> tuple[int | None, ...]:
    """For each contour pair, the pair of the outer it rides with, or None.

    A pair rides when it is a hole with a partner on both keys, its innermost containing
    contour is the same pair on both keys, and that pair is an outer with a partner on
    both keys (docs/math.md §14). A shape without holes needs no nesting: every entry is
    None.
    """
    c = len(matched.z0)
    both = [i is not None and j is not None for i, j in matched.pairs]
    if not any(h and b for h, b in zip(matched.holes, both, strict=True)):
        return (None,) * c
    on_a = [t for t, (i, _) in enumerate(matched.pairs) if i is not None]
    on_b = [t for t, (_, j) in enumerate(matched.pairs) if j is not None]
    pa, pb = _side_parents(matched.z0, on_a), _side_parents(matched.zq, on_b)
    out: list[int | None] = []
    for t in range(c):
        u = pa.get(t)
        rides = (matched.holes[t] and both[t] and u is not None and pb.get(t) == u
                 and both[u] and not matched.holes[u])
        out.append(u if rides else None)
    return tuple(out)


def riding(matched: MatchedPair, ride: Sequence[int | None] | None = None) -> bool:
    """Whether any hole of ``matched`` rides with its outer (``ride``: :func:`outers`)."""
    ride = outers(matched) if ride is None else ride
    return any(u is not None for u in ride)


def _boxes(z: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Centre and larger side of the bounding box of each row of ``z`` (F, n)."""
    x0, x1 = z.real.min(axis=-1), z.real.max(axis=-1)
    y0, y1 = z.imag.min(axis=-1), z.imag.max(axis=-1)
    return 0.5 * (x0 + x1) + 0.5j * (y0 + y1), np.maximum(x1 - x0, y1 - y0)


def _scale(side: np.ndarray, base: float) -> np.ndarray:
    """``side / base``, 1 where the base box has no size (a degenerate outer)."""
    return side / base if base > 0 else np.ones_like(side)


def local_pairs(matched: MatchedPair, ride: Sequence[int | None] | None = None
                ) -> tuple[tuple[np.ndarray, ...], tuple[np.ndarray, ...]]:
    """The matched pairs with every riding hole's end replaced by ``T_Q⁻¹(h_B)``: its
    local pair ``(h_A, T_Q⁻¹(h_B))`` (``ride``: :func:`outers`, computed if None).

    Outers, unpaired contours and the holes that do not ride are the matched polygons
    themselves (the same arrays).
    """
    ride = outers(matched) if ride is None else ride
    z0s, zqs = tuple(matched.z0), list(matched.zq)
    for t, u in enumerate(ride):
        if u is None:
            continue
        (c0,), (l0,) = _boxes(np.asarray(matched.z0[u])[None, :])
        (cq,), (lq,) = _boxes(np.asarray(matched.zq[u])[None, :])
        inv = float(l0 / lq) if lq > 0 else 1.0
        zqs[t] = c0 + inv * (np.asarray(matched.zq[t], dtype=complex) - cq)
    return z0s, tuple(zqs)


def place(frames: np.ndarray, matched: MatchedPair,
          ride: Sequence[int | None] | None = None) -> np.ndarray:
    """Frames of the local pairs (:func:`local_pairs`) with each riding hole mapped into
    its outer's frame: row r's hole columns by ``T_r``, the similarity carrying the
    outer's box in A (``matched.z0``) to the outer's box in row r of ``frames``.

    ``frames`` is any path of the segment in its layout (F, N_total), rows 0 and F − 1
    its two ends: the frames, a paced path, a finer grid. Rows 0 and F − 1 of a riding
    hole are set back to its matched contours exactly. Columns that do not ride are
    returned unchanged; with no riding hole the frames are returned as given.
    """
    ride = outers(matched) if ride is None else ride
    if not riding(matched, ride):
        return frames
    z = np.asarray(frames, dtype=complex)
    o = np.asarray(matched.offsets, dtype=np.int64)
    out = np.array(z, dtype=complex, copy=True)
    for t, u in enumerate(ride):
        if u is None:
            continue
        (c0,), (l0,) = _boxes(np.asarray(matched.z0[u])[None, :])
        cq, lq = _boxes(z[:, o[u]:o[u + 1]])
        k = _scale(lq, float(l0))
        cols = slice(o[t], o[t + 1])
        out[:, cols] = cq[:, None] + k[:, None] * (z[:, cols] - c0)
        out[0, cols] = matched.z0[t]
        out[-1, cols] = matched.zq[t]
    return out
