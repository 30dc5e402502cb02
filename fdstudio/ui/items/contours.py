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
from PySide6.QtCore import QPointF, Qt
from PySide6.QtGui import QPainterPath, QPolygonF

__all__ = ["closed_contours", "compound_path", "thinned", "is_compound"]


def is_compound(offsets: Sequence[int] | None) -> bool:
    """Whether ``offsets`` names more than one contour."""
    return offsets is not None and len(offsets) > 2


def closed_contours(z: np.ndarray, offsets: Sequence[int]) -> tuple[np.ndarray, np.ndarray]:
    """Every contour of ``z`` closed (its first vertex again at its end), one after the
    other, and pyqtgraph's ``connect`` array that joins each contour's vertices but not
    one contour to the next."""
    o = [int(v) for v in offsets]
    parts, connect = [], []
    for a, b in zip(o[:-1], o[1:], strict=True):
        c = z[a:b]
        parts.append(np.append(c, c[:1]))
        link = np.ones(b - a + 1, dtype=bool)
        link[-1] = False
        connect.append(link)
    return np.concatenate(parts), np.concatenate(connect)


def thinned(z: np.ndarray, offsets: Sequence[int], most: int
            ) -> tuple[np.ndarray, tuple[int, ...]]:
    """At most about ``most`` vertices, each contour keeping its share (at least 4 of
    its own), and the offsets of the result."""
    o = [int(v) for v in offsets]
    n = max(int(z.size), 1)
    if z.size <= most:
        return z, tuple(o)
    parts, out = [], [0]
    for a, b in zip(o[:-1], o[1:], strict=True):
        c = z[a:b]
        keep = max(4, most * c.size // n)
        if c.size > keep:
            c = c[:: -(-c.size // keep)]
        parts.append(c)
        out.append(out[-1] + c.size)
    return np.concatenate(parts), tuple(out)


def compound_path(z: np.ndarray, offsets: Sequence[int]) -> QPainterPath:
    """One :class:`QPainterPath` of every contour, filled by the non-zero winding rule
    (outers counter-clockwise, holes clockwise: the holes stay empty)."""
    path = QPainterPath()
    path.setFillRule(Qt.FillRule.WindingFill)
    o = [int(v) for v in offsets]
    for a, b in zip(o[:-1], o[1:], strict=True):
        c = z[a:b]
        path.addPolygon(QPolygonF([QPointF(float(v.real), float(v.imag)) for v in c]))
        path.closeSubpath()
    return path
