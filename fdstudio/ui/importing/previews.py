"""The import dialog's pictures: an outline, every contour of a shape, what a threshold
selects.

Plain QPixmaps drawn with QPainter, y up, fitted into a square of ``size`` pixels.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
from PySide6.QtCore import QPointF, QRectF, Qt
from PySide6.QtGui import QColor, QImage, QPainter, QPainterPath, QPen, QPixmap

from fdstudio import core

__all__ = ["draw_outline", "draw_contours", "draw_compound", "mask_pixmap"]


def _outline_path(z: np.ndarray, rect: QRectF) -> tuple[QPainterPath, Callable[[complex], QPointF]]:
    """A closed QPainterPath of ``z`` fitted into ``rect`` (y up), and the mapping."""
    x, y = z.real, z.imag
    span = max(float(x.max() - x.min()), float(y.max() - y.min()), 1e-12)
    s = 0.9 * min(rect.width(), rect.height()) / span
    cx, cy = float(x.max() + x.min()) / 2, float(y.max() + y.min()) / 2

    def to_px(p: complex) -> QPointF:
        return QPointF(rect.center().x() + (p.real - cx) * s,
                       rect.center().y() - (p.imag - cy) * s)

    step = max(1, z.size // 2000)
    pts = z[::step]
    path = QPainterPath(to_px(pts[0]))
    for p in pts[1:]:
        path.lineTo(to_px(p))
    path.closeSubpath()
    return path, to_px


def draw_outline(z: np.ndarray | None, size: int, marks: bool = True) -> QPixmap:
    """A preview of a closed outline: filled, with its start vertex and direction."""
    pix = QPixmap(size, size)
    pix.fill(QColor("white"))
    if z is None or len(z) < 3:
        return pix
    painter = QPainter(pix)
    painter.setRenderHint(QPainter.RenderHint.Antialiasing)
    path, to_px = _outline_path(np.asarray(z), QRectF(0, 0, size, size))
    painter.setPen(QPen(QColor(30, 60, 140), 1.5))
    painter.setBrush(QColor(120, 150, 220, 90))
    painter.drawPath(path)
    if marks and size >= 100:
        a, b = to_px(z[0]), to_px(z[max(1, len(z) // 16)])
        painter.setBrush(QColor(200, 40, 40))
        painter.setPen(Qt.PenStyle.NoPen)
        painter.drawEllipse(a, 4.0, 4.0)
        painter.setPen(QPen(QColor(200, 40, 40), 2.0))
        painter.drawLine(a, b)
        d = b - a
        length = max((d.x() ** 2 + d.y() ** 2) ** 0.5, 1e-9)
        u = QPointF(d.x() / length, d.y() / length)
        nrm = QPointF(-u.y(), u.x())
        painter.drawLine(b, b - u * 8 + nrm * 5)
        painter.drawLine(b, b - u * 8 - nrm * 5)
    painter.end()
    return pix


def draw_contours(shape: core.Shape | None, size: int) -> QPixmap:
    """A preview of a shape of one or more contours: every contour a subpath of one path,
    filled by the non-zero winding rule (holes run clockwise: they stay empty), each
    contour's start vertex marked."""
    pix = QPixmap(size, size)
    pix.fill(QColor("white"))
    if shape is None:
        return pix
    pts = np.asarray(shape.points)
    x, y = pts.real, pts.imag
    span = max(float(x.max() - x.min()), float(y.max() - y.min()), 1e-12)
    s = 0.9 * size / span
    cx, cy = float(x.max() + x.min()) / 2, float(y.max() + y.min()) / 2

    def to_px(p: complex) -> QPointF:
        return QPointF(size / 2 + (p.real - cx) * s, size / 2 - (p.imag - cy) * s)

    path = QPainterPath()
    path.setFillRule(Qt.FillRule.WindingFill)
    for z in shape.contours:
        step = max(1, z.size // 2000)
        c = z[::step]
        path.moveTo(to_px(c[0]))
        for p in c[1:]:
            path.lineTo(to_px(p))
        path.closeSubpath()
    painter = QPainter(pix)
    painter.setRenderHint(QPainter.RenderHint.Antialiasing)
    painter.setPen(QPen(QColor(30, 60, 140), 1.5))
    painter.setBrush(QColor(120, 150, 220, 90))
    painter.drawPath(path)
    if size >= 100:
        painter.setPen(Qt.PenStyle.NoPen)
        painter.setBrush(QColor(200, 40, 40))
        for z in shape.contours:
            painter.drawEllipse(to_px(z[0]), 3.0, 3.0)
    painter.end()
    return pix


#: The former name of :func:`draw_contours`.
draw_compound = draw_contours


def mask_pixmap(mask: np.ndarray, gray: np.ndarray, size: int) -> QPixmap:
    """The image dimmed, with the foreground tinted: what the threshold selects."""
    h, w = gray.shape
    rgb = np.empty((h, w, 3), dtype=np.uint8)
    g = (gray * 255).astype(np.uint8)
    rgb[...] = (g // 2 + 127)[..., None]
    rgb[mask] = (40, 90, 200)
    rgb = np.ascontiguousarray(rgb)
    img = QImage(rgb.data, w, h, 3 * w, QImage.Format.Format_RGB888).copy()
    return QPixmap.fromImage(img).scaled(size, size, Qt.AspectRatioMode.KeepAspectRatio,
                                         Qt.TransformationMode.SmoothTransformation)
