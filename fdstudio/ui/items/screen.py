"""Screen-space level of detail for large shapes: what of N vertices is worth drawing.

An outline of 65 536 vertices in a plot a few hundred pixels wide puts dozens of vertices
in every pixel; building and stroking a path through all of them costs ~10 ms a repaint
and draws nothing a path through one or two vertices per half-pixel would not. These
helpers (pure numpy, no per-point Python loop) pick the vertices to hand to pyqtgraph:

- :func:`visible_polyline` clips runs of vertices outside the view (a run beyond one
  edge of the view becomes the chord between its ends, which lies beyond that edge
  too, so nothing visible changes) and thins what is left to the first and last vertex
  of each run inside one ``cell``-sized square of screen pixels; the drawn line moves
  by less than a cell's diagonal, half a pixel by default;
- :func:`drop_flat` drops, in a pass or two, the vertices that lie within ``tol`` pixels
  of the chord between their neighbours (never two neighbours in one pass), so a wide
  pen strokes a fraction of the segments and the line moves by at most ``passes × tol``;
- :func:`handle_layout` says whether vertex handles can be told apart at this zoom
  (their spacing on screen) and which of them are inside the view;
- :func:`thin_markers` keeps one marker per ``cell`` of screen pixels (for large
  selections, whose markers would otherwise be drawn on top of each other).

Coordinates are the ViewBox's local pixels (``to_pixels`` with ``childTransform()``).
"""

from __future__ import annotations

import numpy as np
from PySide6.QtGui import QTransform

__all__ = [
    "ScreenRect",
    "to_pixels",
    "visible_polyline",
    "drop_flat",
    "handle_layout",
    "thin_markers",
    "CELL_PX",
    "CLIP_MARGIN_PX",
]

#: Thinning cell (screen pixels): the drawn outline moves by under 0.71 px.
CELL_PX = 0.5
#: How far outside the view vertices are still drawn (wide pens, line joins).
CLIP_MARGIN_PX = 8.0

ScreenRect = tuple[float, float, float, float]  # x0, y0, x1, y1 (pixels, x0 < x1, y0 < y1)


def to_pixels(z: np.ndarray, transform: QTransform) -> tuple[np.ndarray, np.ndarray]:
    """Data points → the ViewBox's local (pixel) coordinates under ``transform``."""
    x, y = z.real, z.imag
    if transform.m21() == 0.0 and transform.m12() == 0.0:
        # a view that does not rotate (every plot's): half the products, the same values
        # for finite coordinates (m21 * y only adds a signed zero)
        px = np.multiply(x, transform.m11())
        px += transform.dx()
        py = np.multiply(y, transform.m22())
        py += transform.dy()
        return px, py
    px = transform.m11() * x + transform.m21() * y + transform.dx()
    py = transform.m12() * x + transform.m22() * y + transform.dy()
    return px, py


def _grow(rect: ScreenRect, margin: float) -> ScreenRect:
    x0, y0, x1, y1 = rect
    return x0 - margin, y0 - margin, x1 + margin, y1 + margin


def visible_polyline(px: np.ndarray, py: np.ndarray, rect: ScreenRect,
                     cell: float = CELL_PX, margin: float = CLIP_MARGIN_PX,
                     fixed: np.ndarray | None = None) -> np.ndarray:
    """Indices of the vertices of the polyline (px, py) worth drawing in ``rect``.

    The first and last vertices are always kept (a closed outline passes its first vertex
    again at the end). Every vertex whose neighbours lie beyond the same edge of ``rect``
    (grown by ``margin``) as itself is dropped, edge by edge, so each chord that replaces
    dropped vertices lies beyond that edge; then of each run of consecutive vertices in
    one ``cell`` × ``cell`` pixel square only the first and last are kept. ``fixed``
    (bools, one per vertex) marks vertices always kept besides: where several contours
    are drawn as one polyline, each contour's first and last vertex, so nothing dropped
    joins one contour to the next.

    Returns
    -------
    numpy.ndarray of int, increasing.
    """
    n = px.size
    idx = np.arange(n)
    if n <= 3 or not cell > 0:
        return idx
    x0, y0, x1, y1 = _grow(rect, margin)
    with np.errstate(invalid="ignore"):
        # an edge nothing lies beyond is skipped without a pass (the whole frame in view)
        edges = [(px, lambda v: v < x0) if px.min() < x0 else None,
                 (px, lambda v: v > x1) if px.max() > x1 else None,
                 (py, lambda v: v < y0) if py.min() < y0 else None,
                 (py, lambda v: v > y1) if py.max() > y1 else None]
    clipped = False  # idx is still every vertex: px, py and fixed are used as they are
    for edge in edges:
        if edge is None:
            continue
        coord, beyond = edge
        out = beyond(coord[idx] if clipped else coord)
        if idx.size <= 3 or not out.any():
            continue
        keep = np.ones(idx.size, dtype=bool)
        keep[1:-1] = ~(out[:-2] & out[1:-1] & out[2:])
        if fixed is not None:
            keep |= fixed[idx] if clipped else fixed
        idx = np.compress(keep, idx)  # (a boolean index into idx is ~3x slower)
        clipped = True
    if idx.size <= 3:
        return idx
    x, y = (px[idx], py[idx]) if clipped else (px, py)
    with np.errstate(invalid="ignore"):
        if cell != 1.0:
            x, y = x / cell, y / cell
        qx = np.floor(x)
        qy = np.floor(y)
    same = qx[1:] == qx[:-1]  # vertex j+1 in vertex j's cell
    same &= qy[1:] == qy[:-1]
    keep = np.ones(idx.size, dtype=bool)
    inner = keep[1:-1]
    np.logical_and(same[:-1], same[1:], out=inner)  # inside a run: neither its first
    np.logical_not(inner, out=inner)  # nor its last vertex
    if fixed is not None:
        keep |= fixed[idx] if clipped else fixed
    return np.compress(keep, idx) if clipped else np.flatnonzero(keep)


def drop_flat(px: np.ndarray, py: np.ndarray, idx: np.ndarray, tol: float,
              passes: int = 2, fixed: np.ndarray | None = None) -> np.ndarray:
    """The vertices ``idx`` of the polyline (px, py) without those that lie within ``tol``
    pixels of the segment joining their neighbours.

    Each pass looks at every other vertex of what is left (alternately the even and the
    odd places), so both neighbours of a dropped vertex stay in that pass and it lies
    within ``tol`` of the line drawn instead; after ``passes`` passes every dropped
    vertex lies within ``passes * tol`` of the drawn polyline. The first and last
    vertices, and those marked in ``fixed`` (bools, one per vertex of px), are kept. A
    vertex beyond either end of its neighbours' segment (a turn back) is kept.

    Returns
    -------
    numpy.ndarray of int, increasing: a subset of ``idx``.
    """
    tt = tol * tol
    for k in range(passes):
        m = idx.size
        if m <= 3:
            break
        x, y = px[idx], py[idx]
        # the places looked at this pass, every other one of the m - 2 inner places
        # (1, 3, … then 2, 4, …): only those are computed, each from its two neighbours
        s = 1 if k % 2 == 0 else 0
        mid = slice(s + 1, m - 1, 2)
        ax, ay = x[s:m - 2:2], y[s:m - 2:2]
        dx = x[s + 2::2] - ax
        dy = y[s + 2::2] - ay
        cx = x[mid] - ax
        cy = y[mid] - ay
        l2 = dx * dx
        l2 += dy * dy
        dot = cx * dx
        dot += cy * dy
        cross = dx * cy
        cross -= dy * cx
        with np.errstate(invalid="ignore"):
            flat = l2 > 0
            flat &= dot >= 0
            flat &= dot <= l2
            cross *= cross
            flat &= cross <= tt * l2
        if fixed is not None:
            flat &= ~fixed[idx[mid]]
        keep = np.ones(m, dtype=bool)
        keep[mid] = ~flat
        idx = np.compress(keep, idx)
    return idx


def handle_layout(px: np.ndarray, py: np.ndarray, rect: ScreenRect, min_spacing: float,
                  most: int, margin: float) -> np.ndarray | None:
    """The handles to draw for a closed outline's vertices (px, py), or None for none.

    Handles are drawn only where they can be told apart and grabbed one by one: when
    the median on-screen distance between neighbouring vertices in view is at least
    ``min_spacing`` pixels and at most ``most`` of them are in view. Returns the indices
    of the vertices inside ``rect`` grown by ``margin`` (possibly empty), or None when
    the handles would overlap (zoom in to see them).
    """
    x0, y0, x1, y1 = _grow(rect, margin)
    inside = np.flatnonzero((px >= x0) & (px <= x1) & (py >= y0) & (py <= y1))
    if inside.size > most:
        return None
    if inside.size < 2:
        return inside
    a, b = inside[:-1], inside[1:]
    neighbours = b - a == 1
    if inside[0] == 0 and inside[-1] == px.size - 1:  # the closing edge
        a = np.append(a[neighbours], inside[-1])
        b = np.append(b[neighbours], 0)
    else:
        a, b = a[neighbours], b[neighbours]
    if a.size == 0:
        return inside
    spacing = float(np.median(np.hypot(px[b] - px[a], py[b] - py[a])))
    return inside if spacing >= min_spacing else None


def thin_markers(px: np.ndarray, py: np.ndarray, rect: ScreenRect, cell: float,
                 margin: float) -> np.ndarray:
    """Indices of the markers inside ``rect`` (grown by ``margin``), one per ``cell``
    × ``cell`` square of pixels (the first in each), in increasing order."""
    x0, y0, x1, y1 = _grow(rect, margin)
    inside = np.flatnonzero((px >= x0) & (px <= x1) & (py >= y0) & (py <= y1))
    if inside.size <= 1 or not cell > 0:
        return inside
    qx = np.floor((px[inside] - x0) / cell).astype(np.int64)
    qy = np.floor((py[inside] - y0) / cell).astype(np.int64)
    width = int(qx.max()) + 1
    _, first = np.unique(qy * width + qx, return_index=True)
    return inside[np.sort(first)]
