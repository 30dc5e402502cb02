"""All frames in a grid, like the paper's Figs. 2–4; click a thumbnail to show that frame.

Thumbnails are drawn by the exporter's renderer (:mod:`fdstudio.io.frame_render`) in one fixed
view (the bounding box of every frame, so sizes compare as in the paper), cached, and
painted only where the widget is exposed: a frame change repaints two cells.

Frames of several contours are drawn as one path filled by the non-zero rule, so holes
stay empty; in an animation of more keys, the key frames' numbers are in the key colour
with a diamond ("◆ 24").
"""

from __future__ import annotations

import numpy as np
from PySide6.QtCore import QPoint, QRect, QRectF, QSize, Qt, QTimer
from PySide6.QtGui import QBrush, QColor, QPainter, QPainterPath, QPalette, QPen
from PySide6.QtWidgets import QScrollArea, QSizePolicy, QWidget

from fdstudio.io.frame_render import (
    FrameRenderer,
    Style,
    View,
    colour_hex,
    fit_view,
    polygon_from_points,
)
from fdstudio.model.frames import frame_store

from ..items.contours import contour_layout, thinned
from ..theme import CROSSING_COLOR, KEY_COLOR, frame_color, readable

__all__ = ["ContactSheet"]

_GAP = 6
_LABEL = 14
#: Most vertices a thumbnail is drawn with (a 92-pixel cell shows no more); exported
#: contact sheets draw every vertex.
THUMB_POINTS = 256
#: Thumbnails drawn per paint; the rest follow in the next event-loop turns, so a jump
#: to a far frame never stalls scrubbing.
_RENDERS_PER_PAINT = 4


class _SheetCanvas(QWidget):
    def __init__(self, sheet: ContactSheet) -> None:
        super().__init__()
        self.sheet = sheet
        self.document = sheet.document
        self.store = sheet.store
        self.cell = 92
        self._cache: dict[int, object] = {}
        self._view: View | None = None
        self._offsets: tuple[int, ...] | None = None
        self.key_frames: set[int] = set()
        self.setSizePolicy(QSizePolicy.Policy.Expanding, QSizePolicy.Policy.Minimum)
        self.setToolTip("Every frame, like the paper's figures; click one to show it "
                        "(red number: the frame crosses itself)")

    # -- layout -------------------------------------------------------------------
    def count(self) -> int:
        z = self.store.frames()
        return 0 if z is None else int(z.shape[0])

    def columns(self) -> int:
        return max(1, (self.width() - _GAP) // (self.cell + _GAP))

    def cell_rect(self, q: int) -> QRect:
        r, c = divmod(int(q), self.columns())
        return QRect(_GAP + c * (self.cell + _GAP), _GAP + r * (self.cell + _LABEL + _GAP),
                     self.cell, self.cell + _LABEL)

    def cell_at(self, pos: QPoint) -> int | None:
        cols = self.columns()
        c = (pos.x() - _GAP) // (self.cell + _GAP)
        r = (pos.y() - _GAP) // (self.cell + _LABEL + _GAP)
        if c < 0 or c >= cols or r < 0:
            return None
        q = int(r * cols + c)
        if q >= self.count() or not self.cell_rect(q).contains(pos):
            return None
        return q

    def needed_height(self, width: int | None = None) -> int:
        w = self.width() if width is None else width
        cols = max(1, (w - _GAP) // (self.cell + _GAP))
        rows = -(-max(self.count(), 1) // cols)
        return _GAP + rows * (self.cell + _LABEL + _GAP)

    def sizeHint(self) -> QSize:
        return QSize(5 * (self.cell + _GAP) + _GAP, self.needed_height(5 * (self.cell + _GAP)))

    def relayout(self) -> None:
        self.setMinimumHeight(self.needed_height())
        self.update()

    def resizeEvent(self, event) -> None:
        super().resizeEvent(event)
        if event.oldSize().width() != event.size().width():
            self.setMinimumHeight(self.needed_height())

    # -- data ---------------------------------------------------------------------
    def invalidate(self) -> None:
        self._cache.clear()
        self._offsets = None
        z = self.store.frames()
        if z is not None:
            o = contour_layout(self.document.sequence_layout()[0], z.shape[1])
            if len(o) > 2:  # several contours: drawn as one filled path (holes empty)
                self._offsets = o
        doc = self.document
        self.key_frames = (set(doc.key_frames()) if doc.key_count() > 2 or doc.loop
                           else set())
        b = self.store.bounds()
        self._view = None if b is None else fit_view(np.array([complex(b[0], b[1]),
                                                               complex(b[2], b[3])]))
        self.relayout()

    def thumbnail(self, q: int):
        img = self._cache.get(q)
        if img is None:
            z = self.store.frames()
            assert z is not None  # (thumbnails are of the frames there are)
            last = max(z.shape[0] - 1, 1)
            col = frame_color(q / last)
            style = Style(width=self.cell, height=self.cell, margin=5, stroke_width=1.5,
                          # PySide6's stub has QColor.getRgb() -> object (it is (r, g, b, a))
                          stroke=colour_hex(col.getRgb()),  # type: ignore[arg-type]  # stub gap
                          fill=colour_hex(col.getRgb()) + "32",  # type: ignore[arg-type]  # (above)
                          background=None)
            zq = np.asarray(z[q])
            if self._offsets is not None:
                img = self._compound(style, col, *thinned(zq, self._offsets, THUMB_POINTS))
            else:
                if zq.size > THUMB_POINTS:
                    zq = zq[:: -(-zq.size // THUMB_POINTS)]
                img = FrameRenderer(style, self._view).render(zq)
            self._cache[q] = img
        return img

    def _compound(self, style: Style, col: QColor, z: np.ndarray, offsets) -> object:
        """A thumbnail of every contour, one path: the holes stay empty."""
        renderer = FrameRenderer(style, self._view)
        mapping = renderer.mapping(z)
        img = renderer.new_image()
        path = QPainterPath()
        path.setFillRule(Qt.FillRule.WindingFill)
        for a, b in zip(offsets[:-1], offsets[1:], strict=True):
            path.addPolygon(polygon_from_points(mapping.points(z[a:b])))
            path.closeSubpath()
        fill = QColor(col)
        fill.setAlpha(0x32)
        p = QPainter(img)
        try:
            p.setRenderHint(QPainter.RenderHint.Antialiasing)
            p.setPen(QPen(col, style.stroke_width))
            p.setBrush(QBrush(fill))
            p.drawPath(path)
        finally:
            p.end()
        return img

    # -- painting and clicks ------------------------------------------------------
    def paintEvent(self, event) -> None:
        p = QPainter(self)
        pal = self.palette()
        p.fillRect(event.rect(), pal.color(QPalette.ColorRole.Base))
        n = self.count()
        if n == 0:
            p.setPen(pal.color(QPalette.ColorRole.PlaceholderText))
            p.drawText(self.rect(), int(Qt.AlignmentFlag.AlignCenter),
                       self.store.error() or "computing frames…")
            p.end()
            return
        quality = self.store.quality()
        crossings = quality.crossings if quality is not None else None
        cols = self.columns()
        exposed = event.rect()
        row_h = self.cell + _LABEL + _GAP
        r0 = max((exposed.top() - _GAP) // row_h, 0)
        r1 = (exposed.bottom() - _GAP) // row_h
        current = self.document.frame
        text = pal.color(QPalette.ColorRole.Text)
        budget = _RENDERS_PER_PAINT
        deferred = False
        font = p.font()
        font.setPixelSize(11)
        p.setFont(font)
        for r in range(r0, r1 + 1):
            for c in range(cols):
                q = r * cols + c
                if q >= n:
                    break
                rect = self.cell_rect(q)
                if not rect.intersects(exposed):
                    continue
                if q in self._cache or budget > 0:
                    budget -= q not in self._cache
                    p.drawImage(rect.topLeft(), self.thumbnail(q))
                else:
                    deferred = True
                    p.fillRect(rect.adjusted(4, 4, -4, -_LABEL - 4),
                               pal.color(QPalette.ColorRole.AlternateBase))
                crosses = crossings is not None and q < crossings.size and crossings[q] > 0
                key = q in self.key_frames
                p.setPen(CROSSING_COLOR if crosses else KEY_COLOR if key else text)
                label = QRectF(rect.left(), rect.top() + self.cell, rect.width(), _LABEL)
                p.drawText(label, int(Qt.AlignmentFlag.AlignCenter),
                           self.label(q, int(crossings[q])
                                      if crosses and crossings is not None else 0))
                if q == current:
                    p.setPen(QPen(self.current_frame_color(), 2.5))
                    p.setBrush(Qt.BrushStyle.NoBrush)
                    p.drawRoundedRect(QRectF(rect).adjusted(1, 1, -1, -1), 4, 4)
        p.end()
        if deferred:
            QTimer.singleShot(0, self.update)

    def current_frame_color(self) -> QColor:
        """The current thumbnail's outline: the highlight, kept 3 : 1 against the ground."""
        pal = self.palette()
        return readable(pal.color(QPalette.ColorRole.Highlight),
                        pal.color(QPalette.ColorRole.Base))

    def label(self, q: int, crossings: int = 0) -> str:
        """The number under thumbnail q ("◆ 24" for a key, "7  ×2" if it crosses)."""
        text = f"◆ {q}" if q in self.key_frames else str(q)
        return f"{text}  ×{crossings}" if crossings else text

    def mousePressEvent(self, event) -> None:
        q = self.cell_at(event.position().toPoint())
        if q is not None and event.button() == Qt.MouseButton.LeftButton:
            self.document.set_frame(q)
            event.accept()
        else:
            event.ignore()

    def wheelEvent(self, event) -> None:
        if event.modifiers() & Qt.KeyboardModifier.ControlModifier:
            step = 12 if event.angleDelta().y() > 0 else -12
            self.sheet.set_cell_size(self.cell + step)
            event.accept()
        else:
            event.ignore()


class ContactSheet(QScrollArea):
    """A scrollable grid of every frame (Ctrl+wheel changes the thumbnail size)."""

    def __init__(self, document, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.document = document
        self.store = frame_store(document)
        self.canvas = _SheetCanvas(self)
        self.setWidget(self.canvas)
        self.setWidgetResizable(True)
        self.setHorizontalScrollBarPolicy(Qt.ScrollBarPolicy.ScrollBarAlwaysOff)
        self._shown = document.frame
        self.store.frames_ready.connect(self.canvas.invalidate)
        self.store.quality_ready.connect(self.canvas.update)
        self.store.failed.connect(lambda _m: self.canvas.invalidate())
        document.frame_changed.connect(self._on_frame_changed)
        self.canvas.invalidate()

    def set_cell_size(self, px: int) -> None:
        px = int(min(max(px, 40), 320))
        if px != self.canvas.cell:
            self.canvas.cell = px
            self.canvas.invalidate()

    def cell_size(self) -> int:
        return self.canvas.cell

    def _on_frame_changed(self, q: int) -> None:
        old, self._shown = self._shown, q
        self.canvas.update(self.canvas.cell_rect(old))
        rect = self.canvas.cell_rect(q)
        self.canvas.update(rect)
        if self.isVisible():
            self.ensureVisible(rect.center().x(), rect.center().y(), 0, rect.height() // 2 + _GAP)
