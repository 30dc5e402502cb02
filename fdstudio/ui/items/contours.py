"""Frames and keys of several contours, for every pane that draws them (issue 12 §3).

A compound shape is its vertices one contour after the other and the offsets where each
contour starts (``offsets[j]:offsets[j + 1]``); holes run clockwise, outers
counter-clockwise, so the non-zero winding rule leaves the holes empty. These helpers
turn that layout into what Qt and pyqtgraph draw: closed polylines kept apart, thinned
contour by contour, and one filled :class:`QPainterPath`.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from pyqtgraph import functions as fn
from PySide6.QtCore import Qt
from PySide6.QtGui import QPainterPath, QPolygonF

__all__ = ["closed_contours", "compound_path", "contour_polygon", "polygons_path", "thinned",
           "contour_layout"]


def contour_layout(offsets: Sequence[int] | None, size: int) -> tuple[int, ...]:
    """``offsets`` when they lay out ``size`` vertices, else one contour ``(0, size)``
    (a frame without a layout, or one that no longer matches it, is one outline)."""
    if offsets is not None and len(offsets) >= 2 and int(offsets[-1]) == size:
        return tuple(int(o) for o in offsets)
    return (0, int(size))


def closed_contours(z: np.ndarray, offsets: Sequence[int]) -> tuple[np.ndarray, np.ndarray]:
    """Every contour of ``z`` closed (its first vertex again at its end), one after the
    other, and pyqtgraph's ``connect`` array that joins each contour's vertices but not
    one contour to the next."""
    o = np.asarray(offsets, dtype=np.int64)
    z = np.asarray(z)
    # contour j's first vertex again before where contour j + 1 starts (at the end for
    # the last); in the result it lands at o[j + 1] + j, the one vertex not joined onward
    closed = np.insert(z[: o[-1]], o[1:], z[o[:-1]])
    connect = np.ones(closed.size, dtype=bool)
    connect[o[1:] + np.arange(o.size - 1)] = False
    return closed, connect


def thinned(z: np.ndarray, offsets: Sequence[int], most: int
            ) -> tuple[np.ndarray, tuple[int, ...]]:
    """At most about ``most`` vertices, each contour keeping its share (at least 4 of
    its own), and the offsets of the result.

    Contour j keeps every ``step``-th vertex from its first, ``step = ceil(size / keep)``
    with ``keep = max(4, most * size // n)`` — in one numpy pass over every contour (a
    Python loop cost ~3 ms a frame of 500 contours, for each onion-skin ghost)."""
    if z.size <= most:
        return z, tuple(int(v) for v in offsets)
    o = np.asarray(offsets, dtype=np.int64)
    n = max(int(z.size), 1)
    sizes = np.diff(o)
    keep = np.maximum(4, most * sizes // n)
    step = np.where(sizes > keep, -(-sizes // np.maximum(keep, 1)), 1)
    counts = -(-sizes // step)  # the vertices c[::step] has
    out = np.zeros(o.size, dtype=np.int64)
    np.cumsum(counts, out=out[1:])
    # vertex i of the result: contour j's first + (i - out[j]) * step[j]
    k = np.arange(int(out[-1]), dtype=np.int64) - np.repeat(out[:-1], counts)
    idx = np.repeat(o[:-1], counts) + k * np.repeat(step, counts)
    return z[idx], tuple(out.tolist())


def contour_polygon(c: np.ndarray) -> QPolygonF:
    """One contour's vertices as a :class:`QPolygonF`, written straight from numpy (a
    QPointF a vertex in Python costs ~1 µs each: 8 ms for 10 000 vertices, on every step
    of a drag)."""
    poly = fn.create_qpolygonf(c.size)
    xy = fn.ndarray_from_qpolygonf(poly)
    xy[:, 0] = c.real
    xy[:, 1] = c.imag
    return poly


def polygons_path(polygons: Sequence[QPolygonF]) -> QPainterPath:
    """One :class:`QPainterPath` of closed polygons, filled by the non-zero winding rule."""
    path = QPainterPath()
    path.setFillRule(Qt.FillRule.WindingFill)
    for poly in polygons:
        path.addPolygon(poly)
        path.closeSubpath()
    return path


def compound_path(z: np.ndarray, offsets: Sequence[int]) -> QPainterPath:
    """One :class:`QPainterPath` of every contour, filled by the non-zero winding rule
    (outers counter-clockwise, holes clockwise: the holes stay empty)."""
    o = [int(v) for v in offsets]
    z = np.asarray(z)
    return polygons_path([contour_polygon(z[a:b]) for a, b in zip(o[:-1], o[1:], strict=True)])
