"""Toolbar icons, drawn with QPainter in the palette's text colour (light and dark alike).

Each icon is a few strokes on a 24-unit grid, drawn at 16, 24 and 32 px (and at twice that
for high-DPI screens), so no image files ship and the icons follow the theme. The app icon
itself is made by ``resources/icons/make_icons.py``.
"""

from __future__ import annotations

import math
from collections.abc import Callable

from PySide6.QtCore import QPointF, QRectF, Qt
from PySide6.QtGui import (
    QBrush,
    QColor,
    QGuiApplication,
    QIcon,
    QPainter,
    QPainterPath,
    QPalette,
    QPen,
    QPixmap,
    QPolygonF,
)

__all__ = ["ICON_NAMES", "icon"]

_Draw = Callable[[QPainter], None]


def _arrow_head(p: QPainter, tip: QPointF, angle_deg: float, size: float = 5.0) -> None:
    a = math.radians(angle_deg)
    left = QPointF(tip.x() - size * math.cos(a - 0.5), tip.y() - size * math.sin(a - 0.5))
    right = QPointF(tip.x() - size * math.cos(a + 0.5), tip.y() - size * math.sin(a + 0.5))
    p.save()
    p.setBrush(p.pen().color())
    p.drawPolygon(QPolygonF([tip, left, right]))
    p.restore()


def _undo(p: QPainter, mirror: bool = False) -> None:
    if mirror:
        p.translate(24, 0)
        p.scale(-1, 1)
    path = QPainterPath(QPointF(6, 10))
    path.lineTo(15, 10)
    path.cubicTo(21, 10, 21, 19, 15, 19)
    path.lineTo(9, 19)
    p.drawPath(path)
    _arrow_head(p, QPointF(4, 10), 180, 6)


def _vertex(p: QPainter) -> None:
    pts = [QPointF(4, 18), QPointF(10, 6), QPointF(20, 10), QPointF(16, 20)]
    p.drawPolygon(QPolygonF(pts))
    p.save()
    p.setBrush(p.pen().color())
    for q in pts:
        p.drawEllipse(q, 2.2, 2.2)
    p.restore()


def _select(p: QPainter) -> None:
    p.save()
    pen = QPen(p.pen())
    pen.setStyle(Qt.PenStyle.DashLine)
    pen.setWidthF(1.4)
    p.setPen(pen)
    p.drawRect(QRectF(3, 3, 14, 14))
    p.restore()
    p.setBrush(p.pen().color())
    p.drawPolygon(QPolygonF([QPointF(11, 11), QPointF(21, 15), QPointF(16, 16),
                             QPointF(15, 21)]))


def _sketch(p: QPainter) -> None:
    path = QPainterPath(QPointF(3, 18))
    path.cubicTo(7, 4, 12, 22, 15, 10)
    path.cubicTo(17, 4, 20, 8, 21, 5)
    p.drawPath(path)


def _move(p: QPainter) -> None:
    p.drawLine(QPointF(12, 4), QPointF(12, 20))
    p.drawLine(QPointF(4, 12), QPointF(20, 12))
    for tip, ang in ((QPointF(12, 2.5), -90), (QPointF(12, 21.5), 90), (QPointF(2.5, 12), 180),
                     (QPointF(21.5, 12), 0)):
        _arrow_head(p, tip, ang, 4.5)


def _rotate(p: QPainter) -> None:
    p.drawArc(QRectF(4, 4, 16, 16), 90 * 16, 270 * 16)
    _arrow_head(p, QPointF(12, 4), 0, 5)


def _scale(p: QPainter) -> None:
    p.drawRect(QRectF(3, 11, 10, 10))
    p.drawLine(QPointF(11, 13), QPointF(20, 4))
    _arrow_head(p, QPointF(21, 3), -45, 5.5)


def _reverse(p: QPainter) -> None:
    p.drawLine(QPointF(4, 8), QPointF(19, 8))
    _arrow_head(p, QPointF(21, 8), 0, 5)
    p.drawLine(QPointF(20, 16), QPointF(5, 16))
    _arrow_head(p, QPointF(3, 16), 180, 5)


def _start(p: QPainter) -> None:
    p.drawEllipse(QRectF(4, 4, 16, 16))
    p.save()
    p.setBrush(p.pen().color())
    p.drawEllipse(QPointF(20, 12), 3, 3)
    p.restore()


def _resample(p: QPainter) -> None:
    p.drawEllipse(QRectF(4, 4, 16, 16))
    p.save()
    p.setBrush(p.pen().color())
    for i in range(8):
        a = 2 * math.pi * i / 8
        p.drawEllipse(QPointF(12 + 8 * math.cos(a), 12 + 8 * math.sin(a)), 1.6, 1.6)
    p.restore()


def _align(p: QPainter) -> None:
    p.drawEllipse(QRectF(3, 5, 12, 12))
    p.save()
    pen = QPen(p.pen())
    pen.setStyle(Qt.PenStyle.DashLine)
    p.setPen(pen)
    p.drawEllipse(QRectF(9, 7, 12, 12))
    p.restore()


def _swap(p: QPainter) -> None:
    p.drawLine(QPointF(4, 8), QPointF(18, 8))
    _arrow_head(p, QPointF(20, 8), 0, 5)
    p.drawLine(QPointF(20, 16), QPointF(6, 16))
    _arrow_head(p, QPointF(4, 16), 180, 5)
    p.drawEllipse(QPointF(4, 8), 1.5, 1.5)
    p.drawEllipse(QPointF(20, 16), 1.5, 1.5)


def _play(p: QPainter) -> None:
    p.setBrush(p.pen().color())
    p.drawPolygon(QPolygonF([QPointF(7, 4), QPointF(20, 12), QPointF(7, 20)]))


def _pause(p: QPainter) -> None:
    p.setBrush(p.pen().color())
    p.drawRect(QRectF(6, 5, 4, 14))
    p.drawRect(QRectF(14, 5, 4, 14))


def _export(p: QPainter) -> None:
    p.drawPolyline(QPolygonF([QPointF(4, 13), QPointF(4, 20), QPointF(20, 20),
                              QPointF(20, 13)]))
    p.drawLine(QPointF(12, 15), QPointF(12, 5))
    _arrow_head(p, QPointF(12, 3), -90, 5.5)


def _loop(p: QPainter) -> None:
    p.drawArc(QRectF(3, 5, 18, 14), 30 * 16, 300 * 16)
    _arrow_head(p, QPointF(20, 8), -60, 5)


def _pingpong(p: QPainter) -> None:
    p.drawLine(QPointF(5, 12), QPointF(19, 12))
    _arrow_head(p, QPointF(21, 12), 0, 5)
    _arrow_head(p, QPointF(3, 12), 180, 5)
    p.drawLine(QPointF(12, 6), QPointF(12, 18))


_DRAW: dict[str, _Draw] = {
    "loop": _loop, "pingpong": _pingpong,
    "undo": _undo, "redo": lambda p: _undo(p, mirror=True), "vertex": _vertex,
    "select": _select, "sketch": _sketch, "move": _move, "rotate": _rotate, "scale": _scale,
    "reverse": _reverse, "start": _start, "resample": _resample, "align": _align,
    "swap": _swap, "play": _play, "pause": _pause, "export": _export,
}

#: the names :func:`icon` draws
ICON_NAMES: tuple[str, ...] = tuple(_DRAW)

_CACHE: dict[tuple[str, str], QIcon] = {}


def _pixmap(draw: _Draw, size: int, colour: QColor, ratio: float) -> QPixmap:
    pm = QPixmap(round(size * ratio), round(size * ratio))
    pm.setDevicePixelRatio(ratio)
    pm.fill(Qt.GlobalColor.transparent)
    p = QPainter(pm)
    p.setRenderHint(QPainter.RenderHint.Antialiasing)
    p.scale(size / 24.0, size / 24.0)
    pen = QPen(colour, 1.8)
    pen.setCapStyle(Qt.PenCapStyle.RoundCap)
    pen.setJoinStyle(Qt.PenJoinStyle.RoundJoin)
    p.setPen(pen)
    p.setBrush(QBrush(Qt.BrushStyle.NoBrush))
    draw(p)
    p.end()
    return pm


def icon(name: str) -> QIcon:
    """The toolbar icon ``name`` (one of :data:`ICON_NAMES`), in the palette's text colour,
    with a greyed variant for disabled actions.

    Raises
    ------
    KeyError : for a name not in :data:`ICON_NAMES`.
    """
    draw = _DRAW[name]
    app = QGuiApplication.instance()
    palette = QGuiApplication.palette() if app is not None else QPalette()
    colour = palette.color(QPalette.ColorGroup.Active, QPalette.ColorRole.WindowText)
    key = (name, colour.name())
    if key in _CACHE:
        return _CACHE[key]
    disabled = palette.color(QPalette.ColorGroup.Disabled, QPalette.ColorRole.WindowText)
    if disabled == colour:
        disabled = QColor(colour)
        disabled.setAlphaF(0.4)
    ic = QIcon()
    for size in (16, 24, 32):
        for ratio in (1.0, 2.0):
            ic.addPixmap(_pixmap(draw, size, colour, ratio), QIcon.Mode.Normal)
            ic.addPixmap(_pixmap(draw, size, disabled, ratio), QIcon.Mode.Disabled)
    _CACHE[key] = ic
    return ic
