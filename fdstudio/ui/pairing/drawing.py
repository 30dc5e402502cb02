"""The items of one segment in the pairing view, rebuilt from its layout on every draw.

Contours are filled and outlined in their pair's colour (an outer's fill leaves its holes
empty); a solid line joins two partners' centroids (c(0)); a contour without a partner is
dashed, noted ("shrinks to a point" / "grows from a point") and joined by a dashed line
to a ring at the place it goes to or comes from; pins are dots lettered a, b, c … on both
sides; each key is named under it.
"""

from __future__ import annotations

import pyqtgraph as pg
from PySide6.QtCore import Qt
from PySide6.QtGui import QBrush, QColor, QPainterPath, QPen
from PySide6.QtWidgets import QGraphicsPathItem

from fdstudio.ui.theme import background_color, foreground_color

from .edits import SegmentLayout, pin_letter
from .items import (
    FILL_ALPHA,
    NOTE_GROWS,
    NOTE_SHRINKS,
    PIN_SELECTED,
    PIN_SIZE,
    Marks,
    box,
    pair_color,
    polygon,
)

__all__ = ["PairingDrawing"]


class PairingDrawing:
    """What is drawn on ``view_box`` for one segment.

    Attributes (after :meth:`draw`): ``contour_items[side][c]`` (a QGraphicsPathItem per
    contour), ``link_items`` (one per pair), ``place_items`` and ``note_items`` (one per
    contour without a partner), ``pin_scatter`` and ``pin_letters`` (two letters per pin).
    """

    def __init__(self, view_box: pg.ViewBox) -> None:
        self.view_box = view_box
        self._items: list = []
        self.clear()

    def clear(self) -> None:
        for item in self._items:
            self.view_box.removeItem(item)
        self._items = []
        self.contour_items: dict[str, list[QGraphicsPathItem]] = {"start": [], "end": []}
        self.link_items: list[pg.PlotDataItem] = []
        self.note_items: list[pg.TextItem] = []
        self.place_items: list[Marks] = []
        self.pin_letters: list[pg.TextItem] = []
        self.pin_scatter: Marks | None = None
        self.key_labels: list[pg.TextItem] = []
        self.divider_item: pg.InfiniteLine | None = None

    def _add(self, item):
        self.view_box.addItem(item)
        self._items.append(item)
        return item

    def draw(self, lay: SegmentLayout, offset: complex, chosen: tuple[str, int] | None,
             pins: list[tuple[complex, complex]], pending: complex | None,
             selected_pin: int | None, divider: float | None = None) -> None:
        """Draw ``lay`` with its end key moved by ``offset``; ``chosen`` is the contour
        picked by a tool, ``pins`` each pin's two plot points, ``pending`` the plot point
        of a half-made pin, ``divider`` the x where the start key's side ends (a faint
        line: "Hi" and "Oh" side by side otherwise read as one word)."""
        self.clear()
        if divider is not None:
            ink = foreground_color()
            ink.setAlpha(70)
            self.divider_item = self._add(pg.InfiniteLine(
                pos=divider, angle=90, movable=False,
                pen=pg.mkPen(ink, width=1, style=Qt.PenStyle.DashLine)))
            self.divider_item.setZValue(-1)
        self._contours(lay, offset, chosen)
        self._links(lay, offset)
        fg = foreground_color()
        ends = ((lay.start_key, box(lay.start), 0j), (lay.end_key, box(lay.end), offset))
        bottom = min(b[1] + shift.imag for _k, b, shift in ends)  # both names on one line
        for key, b, shift in ends:
            label = pg.TextItem(f"Key {key + 1}", color=fg, anchor=(0.5, -0.5))
            label.setPos((b[0] + b[2]) / 2 + shift.real, bottom)
            self._add(label)
            self.key_labels.append(label)
        self._pins(pins, pending, selected_pin)

    def _contours(self, lay: SegmentLayout, offset: complex,
                  chosen: tuple[str, int] | None) -> None:
        colour_of: dict[tuple[str, int], QColor] = {}
        for t, (i, j) in enumerate(lay.pairs):
            if i is not None:
                colour_of[("start", i)] = pair_color(t)
            if j is not None:
                colour_of[("end", j)] = pair_color(t)
        for side, shift in (("start", 0j), ("end", offset)):
            contours, holes, parents = lay.contours(side), lay.holes(side), lay.parents(side)
            for c, z in enumerate(contours):
                color = colour_of.get((side, c), QColor("#888888"))
                path = QPainterPath()
                path.setFillRule(Qt.FillRule.WindingFill)
                path.addPolygon(polygon(z, shift))
                path.closeSubpath()
                if not holes[c]:  # an outer's fill leaves its holes empty
                    for h, zh in enumerate(contours):
                        if holes[h] and parents[h] == c:
                            path.addPolygon(polygon(zh, shift))
                            path.closeSubpath()
                item = QGraphicsPathItem(path)
                unmatched = lay.partner(side, c) is None
                picked = chosen == (side, c)
                pen = QPen(color, 3.5 if picked else 2.0)
                pen.setCosmetic(True)
                if unmatched:
                    pen.setStyle(Qt.PenStyle.DashLine)
                item.setPen(pen)
                fill = QColor(color)
                fill.setAlpha(FILL_ALPHA // 2 if unmatched else
                              (FILL_ALPHA * 2 if picked else FILL_ALPHA))
                item.setBrush(QBrush(fill))
                item.setZValue(1 if holes[c] else 0)
                self._add(item)
                self.contour_items[side].append(item)

    def _links(self, lay: SegmentLayout, offset: complex) -> None:
        for t, (i, j) in enumerate(lay.pairs):
            color = pair_color(t)
            if i is not None and j is not None:
                a, b = lay.start[i].mean(), lay.end[j].mean() + offset
                style = Qt.PenStyle.SolidLine
            elif i is not None:
                a = lay.start[i].mean()
                b = lay.places.get(("start", i), a) + offset
                style = Qt.PenStyle.DashLine
            else:
                assert j is not None
                a = lay.places.get(("end", j), lay.end[j].mean())
                b = lay.end[j].mean() + offset
                style = Qt.PenStyle.DashLine
            pen = pg.mkPen(color, width=1.5, style=style)
            link = self._add(pg.PlotDataItem([a.real, b.real], [a.imag, b.imag], pen=pen))
            link.setZValue(3)
            self.link_items.append(link)
            if i is not None and j is not None:
                continue
            side, c = ("start", i) if j is None else ("end", j)
            assert c is not None
            where = b if side == "start" else a  # the point it goes to / comes from
            dot = self._add(Marks([where.real], [where.imag], size=8, symbol="o",
                                  pen=pg.mkPen(color, width=1.5),
                                  brush=pg.mkBrush(background_color())))
            dot.setZValue(4)
            self.place_items.append(dot)
            z = lay.contours(side)[c] + (offset if side == "end" else 0j)
            top = complex(float(z.real.mean()), float(z.imag.max()))
            bg = background_color()
            bg.setAlpha(210)
            note = pg.TextItem(NOTE_SHRINKS if side == "start" else NOTE_GROWS,
                               color=color, anchor=(0.5, 1.0), fill=pg.mkBrush(bg))
            note.setPos(top.real, top.imag)
            note.setZValue(5)
            self._add(note)
            self.note_items.append(note)

    def _pins(self, pins: list[tuple[complex, complex]], pending: complex | None,
              selected_pin: int | None) -> None:
        ink, rim = foreground_color(), background_color()
        xs, ys, brushes, pens = [], [], [], []
        for k, (a, b) in enumerate(pins):
            col = PIN_SELECTED if k == selected_pin else ink
            for p in (a, b):
                xs.append(p.real)
                ys.append(p.imag)
                brushes.append(pg.mkBrush(col))
                pens.append(pg.mkPen(rim, width=1.5))
        if pending is not None:  # a hollow dot: the first point of a pin being made
            xs.append(pending.real)
            ys.append(pending.imag)
            brushes.append(pg.mkBrush(rim))
            pens.append(pg.mkPen(ink, width=2))
        self.pin_scatter = self._add(Marks(xs, ys, size=PIN_SIZE, symbol="o",
                                           brush=brushes, pen=pens))
        self.pin_scatter.setZValue(10)
        for k, (a, b) in enumerate(pins):
            col = PIN_SELECTED if k == selected_pin else ink
            for p in (a, b):
                t = pg.TextItem(pin_letter(k), color=col, anchor=(-0.3, 1.1))
                font = t.textItem.font()
                font.setBold(True)
                t.setFont(font)
                t.setPos(p.real, p.imag)
                t.setZValue(11)
                self._add(t)
                self.pin_letters.append(t)
