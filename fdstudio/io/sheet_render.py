"""Contact sheets: every frame in a grid with its number, like the paper's Figs. 2–4.

One layout (:func:`sheet_layout`) and one drawing routine (:func:`draw_sheet`) serve the
PNG and the PDF page; the SVG is written from the same layout as text. Every cell shows
its frame in one fixed view (the bounding box of all frames) so sizes compare. These are
the ``sheet-*`` rows of :data:`fdstudio.io.formats.FORMATS` (at most
:data:`~fdstudio.io.formats.MAX_SHEET_CELLS` frames, and a page of at most
:data:`MAX_SHEET_PIXELS`), written by :func:`fdstudio.io.export.export_frames`. (The
timeline's contact-sheet widget is :mod:`fdstudio.ui.timeline.contact_sheet`.)

The SVG sheet needs no Qt (its numbers are ``<text>``); the PNG and the PDF are drawn
with QPainter, imported when they are written.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, TypeVar

import numpy as np

from . import frame_style as render
from . import limits
from .frame_style import RGBA, FrameGeometry, Style, View

if TYPE_CHECKING:
    from PySide6.QtGui import QPainter

    from .frame_render import FrameRenderer

__all__ = ["SheetLayout", "sheet_layout", "draw_sheet", "GAP", "MAX_SHEET_PIXELS", "write_png",
           "write_svg", "write_pdf", "verify_png", "verify_pdf"]

_Geometry = TypeVar("_Geometry", bound=FrameGeometry)  # what _sheet makes for each cell

#: Largest contact-sheet page, in pixels (:data:`fdstudio.io.limits.MAX_PAGE_PIXELS`, as
#: the largest single frame, 16384²: 1 GiB; its PNG is encoded in bands of rows).
MAX_SHEET_PIXELS = limits.MAX_PAGE_PIXELS

#: Pixels between cells and around the grid.
GAP = 8


@dataclass(frozen=True)
class SheetLayout:
    """A grid of cells: ``cells`` boxes (x, y, w, h), each with ``label_h`` for its number."""

    width: int
    height: int
    columns: int
    rows: int
    cell_w: float
    cell_h: float
    label_h: float
    cells: list[tuple[float, float, float, float]] = field(default_factory=list)


def sheet_layout(count: int, cell: float, columns: int | None = None, labels: bool = True,
                 gap: int = GAP) -> SheetLayout:
    """Grid geometry for ``count`` thumbnails of ``cell`` pixels.

    ``columns`` None picks a near-square grid (20 frames → 5 × 4).
    """
    count = max(int(count), 1)
    cols = int(columns) if columns else int(np.ceil(np.sqrt(count)))
    cols = min(max(cols, 1), count)
    rows = int(np.ceil(count / cols))
    label_h = max(12.0, cell * 0.14) if labels else 0.0
    cw, ch = float(cell), float(cell) + label_h
    width = int(round(gap + cols * (cw + gap)))
    height = int(round(gap + rows * (ch + gap)))
    cells = []
    for i in range(count):
        r, c = divmod(i, cols)
        cells.append((gap + c * (cw + gap), gap + r * (ch + gap), cw, ch))
    return SheetLayout(width, height, cols, rows, cw, ch, label_h, cells)


def draw_sheet(painter: QPainter, frames: np.ndarray, indices: Sequence[int],
               layout: SheetLayout, renderer: FrameRenderer, label_colour: RGBA) -> None:
    """Draw thumbnails (and frame-number labels) with ``painter`` on any paint device."""
    from PySide6.QtCore import QRectF, Qt
    from PySide6.QtGui import QColor

    margin = renderer.style.margin
    if layout.label_h:
        font = painter.font()
        font.setPixelSize(max(int(layout.label_h * 0.75), 8))
        painter.setFont(font)
    for q, (x, y, w, h) in zip(indices, layout.cells, strict=False):
        z = frames[q]
        m = renderer.mapping(z, left=x, top=y, width=w, height=h - layout.label_h,
                             margin=margin)
        renderer.draw(painter, z, m)
        if layout.label_h:
            painter.setPen(QColor(*label_colour))
            painter.drawText(QRectF(x, y + h - layout.label_h, w, layout.label_h),
                             int(Qt.AlignmentFlag.AlignCenter), str(q))


def _sheet(indices: Sequence[int], options, view: View | None, kind: type[_Geometry]
           ) -> tuple[SheetLayout, _Geometry]:
    """The layout for ``options.style.width`` and the geometry of one cell (a ``kind``:
    :class:`FrameGeometry` for the SVG, a ``FrameRenderer`` to draw).

    Raises
    ------
    ValueError
        The page would be larger than :data:`MAX_SHEET_PIXELS`.
    """
    st = options.style
    count = len(indices)
    cols = options.columns or int(np.ceil(np.sqrt(count)))
    cols = min(max(cols, 1), count)
    cell = max((st.width - GAP * (cols + 1)) / cols, 16.0)
    layout = sheet_layout(count, cell, cols, options.labels, GAP)
    # a page of at most MAX_SIDE a side (the PNG page is an image of that style) and
    # MAX_SHEET_PIXELS in all
    if layout.width * layout.height > MAX_SHEET_PIXELS or layout.height > limits.MAX_SIDE:
        raise ValueError(f"the contact sheet would be {layout.width:,} × {layout.height:,} "
                         "pixels, too large; use fewer frames, more columns or a smaller "
                         "width")
    side = max(int(cell), 1)
    cell_style = Style(width=side, height=side, margin=min(st.margin, cell * 0.08),
                       stroke_width=st.stroke_width, stroke=st.stroke, fill=st.fill,
                       background=None, fill_rule=st.fill_rule, antialias=st.antialias)
    return layout, kind(cell_style, view, options.offsets())


def check(indices: Sequence[int], options) -> None:
    """Refuse, before any work, a sheet whose page would be too large (ValueError)."""
    _sheet(indices, options, None, FrameGeometry)


def _label_colour(style: Style) -> RGBA:
    bg = style.rgba("background")
    if bg is not None and bg[3] > 128 and sum(bg[:3]) < 3 * 110:
        return (220, 220, 220, 255)  # a dark background: light numbers
    return (40, 40, 40, 255)


def write_png(job) -> None:
    """The contact sheet as one PNG (transparent where the background is none)."""
    from PySide6.QtGui import QPainter

    from . import frame_render
    from .frame_render import FrameRenderer

    frames, indices, options, tick = job.frames, job.indices, job.options, job.tick
    view = job.view()
    if options.labels:
        frame_render.ensure_fonts()
    layout, renderer = _sheet(indices, options, view, FrameRenderer)
    page = FrameRenderer(options.style.resized(layout.width, layout.height, 0))
    img = page.new_image()
    p = QPainter(img)
    try:
        if options.style.antialias:
            p.setRenderHint(QPainter.RenderHint.Antialiasing)
            p.setRenderHint(QPainter.RenderHint.TextAntialiasing)
        draw_sheet(p, frames, indices, layout, renderer, _label_colour(options.style))
    finally:
        p.end()
    tick(len(indices))
    frame_render.write_png(img, job.paths[0], alpha=page.transparent, level=6)


def write_svg(job) -> None:
    """The contact sheet as SVG: one ``<g id="frame-q">`` (path and number) per frame."""
    frames, indices, options, tick = job.frames, job.indices, job.options, job.tick
    view = job.view()
    layout, renderer = _sheet(indices, options, view, FrameGeometry)
    st = options.style
    lines = render.svg_open(layout.width, layout.height, st.rgba("background"))
    attrs = render.svg_style_attrs(renderer.style)
    label = render.colour_hex(_label_colour(st))
    font = max(int(layout.label_h * 0.75), 8)
    for q, (x, y, w, h) in zip(indices, layout.cells, strict=False):
        z = frames[q]
        m = renderer.mapping(z, left=x, top=y, width=w, height=h - layout.label_h)
        d = render.svg_shape_data(m.points(z), renderer.offsets)
        lines.append(f'<g id="frame-{q}"><path d="{d}" {attrs}/>')
        if layout.label_h:
            lines.append(f'<text x="{x + w / 2:g}" y="{y + h - layout.label_h * 0.25:g}" '
                         f'font-family="sans-serif" font-size="{font}" text-anchor="middle" '
                         f'fill="{label}">{q}</text>')
        lines.append("</g>")
        tick(1)
    lines.append("</svg>")
    with open(job.paths[0], "w", encoding="utf-8") as fh:
        fh.write("\n".join(lines) + "\n")


def write_pdf(job) -> None:
    """The contact sheet as one vector PDF page (1 layout pixel = 1 point)."""
    from PySide6.QtCore import QBuffer, QByteArray, QIODevice, QMarginsF, QSizeF
    from PySide6.QtGui import QColor, QPageLayout, QPageSize, QPainter, QPdfWriter

    from . import frame_render
    from .frame_render import FrameRenderer

    frames, indices, options, tick = job.frames, job.indices, job.options, job.tick
    view = job.view()
    frame_render.ensure_fonts()
    layout, renderer = _sheet(indices, options, view, FrameRenderer)
    data = QByteArray()
    buf = QBuffer(data)
    buf.open(QIODevice.OpenModeFlag.WriteOnly)
    pdf = QPdfWriter(buf)
    pdf.setResolution(72)
    size = QPageSize(QSizeF(layout.width, layout.height), QPageSize.Unit.Point, "sheet",
                     QPageSize.SizeMatchPolicy.ExactMatch)
    pdf.setPageLayout(QPageLayout(size, QPageLayout.Orientation.Portrait, QMarginsF(0, 0, 0, 0)))
    pdf.setTitle("FD Studio contact sheet")
    pdf.setCreator("FD Studio")
    bg = options.style.rgba("background")
    p = QPainter(pdf)
    try:
        if bg is not None:
            p.fillRect(0, 0, layout.width, layout.height, QColor(*bg))
        p.setRenderHint(QPainter.RenderHint.Antialiasing)
        draw_sheet(p, frames, indices, layout, renderer, _label_colour(options.style))
    finally:
        p.end()
    buf.close()
    tick(len(indices))
    with open(job.paths[0], "wb") as fh:
        fh.write(bytes(data.data()))


def verify_png(path: Path, job) -> None:
    """The finished PNG is whole: the signature first, the IEND chunk last."""
    with open(path, "rb") as fh:
        head = fh.read(8)
        fh.seek(0, 2)
        size = fh.tell()
        fh.seek(max(0, size - 12))
        tail = fh.read()
    if head != b"\x89PNG\r\n\x1a\n" or tail[-8:-4] != b"IEND":
        raise OSError(f"the PNG written is incomplete ({size:,} bytes)")


def verify_pdf(path: Path, job) -> None:
    """The finished PDF is whole: ``%PDF-`` first, ``%%EOF`` at the end."""
    with open(path, "rb") as fh:
        head = fh.read(5)
        fh.seek(0, 2)
        size = fh.tell()
        fh.seek(max(0, size - 64))
        tail = fh.read()
    if head != b"%PDF-" or b"%%EOF" not in tail:
        raise OSError(f"the PDF written is incomplete ({size:,} bytes)")
