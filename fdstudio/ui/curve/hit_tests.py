"""Hit tests of the curve editor: which vertex or edge is under the pointer.

Pure numpy over the vertices mapped to the ViewBox's pixel coordinates
(:func:`~fdstudio.ui.items.screen.to_pixels`); the gestures, the double-click insert and the
hover all ask these.
"""

from __future__ import annotations

import numpy as np
from PySide6.QtCore import QPointF
from PySide6.QtGui import QTransform

from ..items.screen import to_pixels

__all__ = ["nearest_vertex", "nearest_edge", "nearest_contour_edge", "to_pixels"]


def nearest_vertex(z: np.ndarray, transform: QTransform, pos: QPointF,
                   radius: float) -> int | None:
    """The vertex nearest to ``pos`` within ``radius`` pixels, or None."""
    if z.size == 0:
        return None
    px, py = to_pixels(z, transform)
    d2 = (px - pos.x()) ** 2 + (py - pos.y()) ** 2
    i = int(np.argmin(d2))
    return i if d2[i] <= radius * radius else None


def nearest_edge(z: np.ndarray, transform: QTransform, pos: QPointF,
                 radius: float) -> tuple[int, float] | None:
    """The closed polygon's edge nearest to ``pos`` within ``radius`` pixels.

    Returns ``(i, t)``: the edge from vertex i to vertex i + 1 (mod N), and where along
    it (0 … 1) the nearest point lies; None if no edge is that near.
    """
    if z.size < 2:
        return None
    px, py = to_pixels(z, transform)
    ax, ay = px, py
    bx, by = np.roll(px, -1), np.roll(py, -1)
    dx, dy = bx - ax, by - ay
    len2 = dx * dx + dy * dy
    with np.errstate(invalid="ignore", divide="ignore"):
        t = ((pos.x() - ax) * dx + (pos.y() - ay) * dy) / len2
    t = np.clip(np.nan_to_num(t), 0.0, 1.0)
    d2 = (ax + t * dx - pos.x()) ** 2 + (ay + t * dy - pos.y()) ** 2
    i = int(np.argmin(d2))
    return (i, float(t[i])) if d2[i] <= radius * radius else None


def nearest_contour_edge(z: np.ndarray, offsets, transform: QTransform, pos: QPointF,
                         radius: float) -> tuple[int, int, float] | None:
    """The edge nearest to ``pos`` within ``radius`` pixels among the closed contours
    ``z[offsets[j]:offsets[j + 1]]`` (none is joined to the next).

    Returns ``(j, i, t)``: contour j's edge from its vertex i (counted inside the contour)
    to vertex i + 1 (mod N_j), ``t`` along it (0 … 1); None if no edge is that near.
    """
    best: tuple[float, int, int, float] | None = None
    for j in range(len(offsets) - 1):
        c = z[offsets[j]:offsets[j + 1]]
        hit = nearest_edge(c, transform, pos, radius)
        if hit is None:
            continue
        i, t = hit
        px, py = to_pixels(c[[i, (i + 1) % c.size]], transform)
        d2 = ((px[0] + t * (px[1] - px[0]) - pos.x()) ** 2
              + (py[0] + t * (py[1] - py[0]) - pos.y()) ** 2)
        if best is None or d2 < best[0]:
            best = (float(d2), j, i, t)
    return None if best is None else best[1:]
