"""Drawing frames without widgets: QImage + QPainter (antialiased), PNG bytes.

The style, the view, the data → pixel mapping and the SVG text need no Qt and live in
:mod:`fdstudio.io.frame_style` (re-exported here); this module is the drawing, and the
only one of the frame writers that imports PySide6 — the raster formats, which refuse
with one line where it is missing (:func:`fdstudio.io.qt_offscreen.qt_missing`).

Display-safe: painting polygons on a QImage needs no application object; only text
(contact-sheet labels) needs Qt's font database, for which :func:`ensure_fonts` makes an
offscreen ``QGuiApplication`` when none exists (the CLI case).

Why QPainter: it is antialiased and draws a 4096-vertex filled, stroked polygon into a
1024² image in a few milliseconds; Pillow's ImageDraw is not antialiased.

PNG files are encoded by :func:`png_encode`: each row is stored with PNG's "Up" filter
(its difference from the row above, computed by numpy) and deflated at level 1 with the
run-length strategy — by zlib-ng (a dependency of the package: about 2 ms for a 1024²
frame; where it is missing, the standard zlib: 6 ms). For drawings — flat colours,
most rows equal to the one above — that is 2–8 times faster than libpng's adaptive
filters (Qt's writer: about 16 ms) and smaller (37 KB against 48 KB), with the very same
pixels; numpy and zlib release the GIL, so :mod:`fdstudio.io.image_sequence`
encodes frames in several threads while the next ones are drawn. Qt's writer
(:func:`png_from_qimage_qt`) stays for writing to a Qt device; the measurements are in
``benchmarks/bench_png_sequence.py``.
"""

from __future__ import annotations

import os
import struct
import types
import zlib

import numpy as np
import shiboken6
from PySide6.QtCore import QBuffer, QByteArray, QIODevice, Qt
from PySide6.QtGui import (
    QBrush,
    QColor,
    QImage,
    QImageWriter,
    QPainter,
    QPainterPath,
    QPen,
    QPolygonF,
)

# the Qt-free part, re-exported here under the names every caller has used
from .frame_style import (
    MITER_LIMIT,
    RGBA,
    FrameGeometry,
    Mapping,
    Style,
    View,
    colour_hex,
    contour_bounds,
    fit_view,
    parse_colour,
    svg_frame,
    svg_open,
    svg_path_data,
    svg_shape_data,
    svg_style_attrs,
)

_deflate: types.ModuleType
try:  # zlib-ng, when installed, deflates drawings several times faster (the same format)
    from zlib_ng import zlib_ng as _deflate
except ModuleNotFoundError as exc:  # a dependency; without it zlib gives the same pixels
    if exc.name not in ("zlib_ng", "zlib_ng.zlib_ng"):
        raise
    _deflate = zlib

__all__ = [
    "RGBA",
    "MITER_LIMIT",
    "Style",
    "View",
    "FrameGeometry",
    "parse_colour",
    "colour_hex",
    "fit_view",
    "Mapping",
    "polygon_from_points",
    "thin_points",
    "FrameRenderer",
    "qimage_to_array",
    "qimage_pixels",
    "png_from_qimage",
    "png_from_qimage_qt",
    "png_encode",
    "write_png",
    "png_quality",
    "svg_path_data",
    "svg_style_attrs",
    "svg_open",
    "svg_shape_data",
    "contour_bounds",
    "svg_frame",
    "ensure_fonts",
]


def _qcolor(rgba: RGBA) -> QColor:
    return QColor(rgba[0], rgba[1], rgba[2], rgba[3])


def thin_points(pts: np.ndarray, tol: float = 0.04, passes: int = 4) -> np.ndarray:
    """Drop vertices of a closed polygon that a raster cannot show (pixel units).

    A vertex goes when it lies within ``tol`` of the chord of its two neighbours (and
    between them); each pass removes only every other vertex, so the outline moves by at
    most ``tol`` a pass and ``passes·tol`` (0.16 px by default) in all — invisible, while
    a smooth 4096-vertex frame keeps a few hundred vertices and strokes several times
    faster. Corners, cusps and small loops are kept.
    """
    p = np.asarray(pts, dtype=float)
    for _ in range(passes):
        n = p.shape[0]
        if n < 16:
            break
        prev = np.roll(p, 1, axis=0)
        chord = np.roll(p, -1, axis=0) - prev
        rel = p - prev
        length2 = np.einsum("ij,ij->i", chord, chord)
        cross = np.abs(rel[:, 0] * chord[:, 1] - rel[:, 1] * chord[:, 0])
        along = np.einsum("ij,ij->i", rel, chord)
        with np.errstate(divide="ignore", invalid="ignore"):
            flat = (cross * cross <= tol * tol * length2) & (along >= 0) & (along <= length2)
        flat &= length2 > 0
        flat[::2] = False  # never two neighbours in one pass; vertex 0 stays
        if not flat.any():
            break
        p = p[~flat]
    return p


def polygon_from_points(pts: np.ndarray, poly: QPolygonF | None = None) -> QPolygonF:
    """A QPolygonF filled straight from an (N, 2) array (no per-point Python objects)."""
    pts = np.asarray(pts, dtype=np.float64)
    n = pts.shape[0]
    if poly is None:
        poly = QPolygonF()
    poly.resize(n)
    if n:
        buf = shiboken6.VoidPtr(poly.data(), n * 16, True)  # type: ignore[call-arg, arg-type]  # shiboken6 stubs lack VoidPtr(obj, size, writable)
        np.frombuffer(buf, np.float64).reshape(n, 2)[:] = pts  # type: ignore[call-overload]  # shiboken6 stubs lack VoidPtr's buffer protocol
    return poly


def qimage_pixels(img: QImage, alpha: bool = True) -> tuple[np.ndarray, QImage]:
    """(H, W, 4) straight-alpha RGBA or (H, W, 3) RGB uint8 *view* of a QImage's pixels.

    Returns the view and the (converted) image that owns the memory: keep the image
    alive as long as the view is used.
    """
    fmt = QImage.Format.Format_RGBA8888 if alpha else QImage.Format.Format_RGB888
    if img.format() != fmt:
        img = img.convertToFormat(fmt)
    h, w = img.height(), img.width()
    c = 4 if alpha else 3
    a = np.frombuffer(img.constBits(), np.uint8).reshape(h, img.bytesPerLine())[:, : c * w]
    return a.reshape(h, w, c), img


def qimage_to_array(img: QImage, alpha: bool = True) -> np.ndarray:
    """(H, W, 4) straight-alpha RGBA or (H, W, 3) RGB uint8 copy of a QImage."""
    view, _owner = qimage_pixels(img, alpha)
    return view.copy()


def png_quality(level: int) -> int:
    """Qt's PNG "quality" (0-100) that makes it deflate at zlib level ``level`` (0-9).

    Qt's PNG handler turns quality q into the zlib level ``(100 - q) * 9 // 91`` (100:
    stored, 0: level 9; -1, its default, is level 6); this is the largest q giving
    ``level``.
    """
    if not (isinstance(level, int) and 0 <= level <= 9):
        raise ValueError(f"the PNG compression level must be 0-9, got {level!r}")
    return 100 - (91 * level + 8) // 9


#: Pixel bytes of the rows a PNG is filtered and deflated in at once (a band): a big frame
#: is encoded without a converted or filtered copy of the whole image (a 16384² frame is
#: 1 GiB of pixels; whole copies took 2.75 GB at its peak, bands 1.2 GB).
_BAND_BYTES = 16 << 20
#: Deflated bytes gathered into one IDAT chunk (a frame of less has exactly one).
_IDAT_BYTES = 1 << 20


def _chunk(kind: bytes, body: bytes) -> bytes:
    return (struct.pack(">I", len(body)) + kind + body
            + struct.pack(">I", zlib.crc32(body, zlib.crc32(kind))))


def _png_pieces(rows_of, h: int, w: int, c: int, level: int):
    """The bytes of a PNG file, piece by piece: ``rows_of(a, b)`` gives rows ``a:b`` as
    uint8 (b - a, w * c) pixels (and what owns them), one band of about
    :data:`_BAND_BYTES` at a time."""
    yield b"\x89PNG\r\n\x1a\n" + _chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8,
                                                              6 if c == 4 else 2, 0, 0, 0))
    deflate = _deflate.compressobj(level, _deflate.DEFLATED, 15, 9, _deflate.Z_RLE)
    band = max(1, _BAND_BYTES // (w * c))
    previous = None
    out: list[bytes] = []
    size = 0
    for a in range(0, h, band):
        b = min(h, a + band)
        rows, _owner = rows_of(a, b)
        filtered = np.empty((b - a, w * c + 1), np.uint8)
        if previous is None:
            filtered[0, 0] = 0
            filtered[0, 1:] = rows[0]
        else:
            filtered[0, 0] = 2
            np.subtract(rows[0], previous, out=filtered[0, 1:])
        filtered[1:, 0] = 2  # Up: each byte minus the one above, modulo 256
        np.subtract(rows[1:], rows[:-1], out=filtered[1:, 1:])
        previous = rows[-1].copy()
        del rows, _owner
        data = deflate.compress(filtered.data.cast("B"))
        del filtered
        if data:
            out.append(data)
            size += len(data)
        if size >= _IDAT_BYTES:
            yield _chunk(b"IDAT", b"".join(out))
            out, size = [], 0
    out.append(deflate.flush())
    yield _chunk(b"IDAT", b"".join(out)) + _chunk(b"IEND", b"")


def _check_level(level: int) -> None:
    if not (isinstance(level, int) and 0 <= level <= 9):
        raise ValueError(f"the PNG compression level must be 0-9, got {level!r}")


def png_encode(pixels: np.ndarray, level: int = 1) -> bytes:
    """PNG bytes of (H, W, 3) RGB or (H, W, 4) straight-alpha RGBA uint8 pixels, lossless.

    Rows use the "Up" filter (row 0: none) and zlib's run-length strategy at ``level``
    (0: stored, 9: smallest); see the module docstring for why. They are filtered and
    deflated in bands (:data:`_BAND_BYTES`), one deflate stream.

    Raises
    ------
    ValueError
        Pixels of another shape or type, or a level outside 0-9.
    """
    _check_level(level)
    a = np.asarray(pixels)
    if a.dtype != np.uint8 or a.ndim != 3 or a.shape[2] not in (3, 4) or 0 in a.shape:
        raise ValueError(f"PNG pixels must be uint8 (H, W, 3 or 4), got {a.dtype} {a.shape}")
    h, w, c = a.shape
    rows = a.reshape(h, w * c)
    return b"".join(_png_pieces(lambda y0, y1: (rows[y0:y1], None), h, w, c, level))


def _qimage_pieces(img: QImage, alpha: bool, level: int):
    """:func:`_png_pieces` of a QImage: each band copied and converted on its own (the
    same per-pixel conversion as the whole image's), never the whole image at once."""
    _check_level(level)
    h, w = img.height(), img.width()
    c = 4 if alpha else 3

    def rows_of(y0: int, y1: int) -> tuple[np.ndarray, QImage]:
        part = img if (y0, y1) == (0, h) else img.copy(0, y0, w, y1 - y0)
        view, owner = qimage_pixels(part, alpha)
        return view.reshape(y1 - y0, w * c), owner

    return _png_pieces(rows_of, h, w, c, level)


def write_png(img: QImage, target: str | os.PathLike[str] | QIODevice, alpha: bool = True,
              level: int = 1) -> None:
    """Write a QImage as a PNG file (8-bit RGBA if ``alpha``, else RGB).

    ``target`` is a file name (encoded by :func:`png_encode`'s encoder) or an open
    QIODevice (Qt's writer). ``level`` is zlib's (0-9): 1 is fast and small for
    flat-coloured drawings (about 40 KB for a 1024² frame). Safe in worker threads: the
    encoding and the writing release the GIL. A frame of up to :data:`_BAND_BYTES` of
    pixels is encoded in memory, then written; a bigger one is written band by band as it
    is encoded, so its memory is the QImage and one band (the export driver writes into a
    staged name and removes it on an error, so no half-written file is left).

    Raises
    ------
    OSError when the file cannot be written (with its errno: a full disk, …).
    """
    if isinstance(target, QIODevice):
        _encode_png(img, target, alpha, level)
        return
    if img.height() * img.width() * (4 if alpha else 3) <= _BAND_BYTES:
        data = png_from_qimage(img, alpha, level)
        with open(target, "wb") as fh:
            fh.write(data)
        return
    pieces = _qimage_pieces(img, alpha, level)
    with open(target, "wb") as fh:
        for piece in pieces:
            fh.write(piece)


def _encode_png(img: QImage, device: QIODevice, alpha: bool, level: int) -> None:
    quality = png_quality(level)
    if alpha != img.hasAlphaChannel():
        img = img.convertToFormat(QImage.Format.Format_ARGB32_Premultiplied if alpha
                                  else QImage.Format.Format_RGB32)
    writer = QImageWriter(device, QByteArray(b"png"))
    writer.setQuality(quality)
    if not writer.write(img):
        raise OSError(f"cannot encode PNG data: {writer.errorString()}")


def png_from_qimage(img: QImage, alpha: bool = True, level: int = 1) -> bytes:
    """PNG bytes of a QImage (RGBA if ``alpha``, else RGB): :func:`png_encode` of its
    pixels, converted band by band."""
    return b"".join(_qimage_pieces(img, alpha, level))


def png_from_qimage_qt(img: QImage, alpha: bool = True, level: int = 1) -> bytes:
    """The same PNG image by Qt's writer (libpng, adaptive filters): for comparison."""
    data = QByteArray()
    buf = QBuffer(data)
    buf.open(QIODevice.OpenModeFlag.WriteOnly)
    try:
        _encode_png(img, buf, alpha, level)
    finally:
        buf.close()
    return bytes(data.data())


class FrameRenderer(FrameGeometry):
    """Draws frames with one :class:`Style` and one fixed :class:`View` (QPainter).

    Parameters
    ----------
    style : the drawing options.
    view : the data box every frame is fitted into (:func:`fit_view` of all frames
        for a fixed view); None fits each frame on its own.
    offsets : a compound shape's layout (C + 1 ints: contour j is ``z[offsets[j]:
        offsets[j + 1]]``); the contours are drawn as the subpaths of one path, filled by
        the style's rule, so holes (clockwise) stay empty. None: one outline.

    The mapping (:meth:`mapping`) is :class:`~fdstudio.io.frame_style.FrameGeometry`'s,
    the one the SVG writers use without Qt.
    """

    def __init__(self, style: Style, view: View | None = None, offsets=None) -> None:
        super().__init__(style, view, offsets)
        self._poly = QPolygonF()
        if self._stroke is not None and style.stroke_width > 0:
            # mitred joins with SVG's default limit, as the SVG files say: the same look in
            # both, and about twice as fast as round joins on thousands of short edges
            self._pen = QPen(_qcolor(self._stroke), style.stroke_width, Qt.PenStyle.SolidLine,
                             Qt.PenCapStyle.FlatCap, Qt.PenJoinStyle.MiterJoin)
            # Qt measures the miter from the join point, SVG across the whole corner
            self._pen.setMiterLimit(MITER_LIMIT / 2)
        else:
            self._pen = QPen(Qt.PenStyle.NoPen)
        self._brush = (
            QBrush(_qcolor(self._fill)) if self._fill is not None else QBrush(Qt.BrushStyle.NoBrush)
        )
        self._rule = (
            Qt.FillRule.OddEvenFill if style.fill_rule == "evenodd" else Qt.FillRule.WindingFill
        )

    def new_image(self, width: int | None = None, height: int | None = None) -> QImage:
        # the formats QPainter draws fastest into (converted once for writing)
        fmt = (QImage.Format.Format_ARGB32_Premultiplied if self.transparent
               else QImage.Format.Format_RGB32)
        img = QImage(width or self.style.width, height or self.style.height, fmt)
        bg = self._background
        img.fill(_qcolor(bg) if bg is not None else QColor(0, 0, 0, 0))
        return img

    def draw(self, painter: QPainter, z: np.ndarray, mapping: Mapping) -> None:
        """Draw one frame with ``painter`` (already set up) at ``mapping``."""
        painter.setPen(self._pen)
        painter.setBrush(self._brush)
        if self.offsets is None:
            poly = polygon_from_points(thin_points(mapping.points(z)), self._poly)
            painter.drawPolygon(poly, self._rule)
            return
        pts = mapping.points(z)
        path = QPainterPath()
        path.setFillRule(self._rule)
        for a, b in self.offsets:
            path.addPolygon(polygon_from_points(thin_points(pts[a:b])))
            path.closeSubpath()
        painter.drawPath(path)

    def render(self, z: np.ndarray) -> QImage:
        """One frame as a QImage of the style's size."""
        img = self.new_image()
        p = QPainter()
        try:
            p.begin(img)
            if self.style.antialias:
                p.setRenderHint(QPainter.RenderHint.Antialiasing)
            self.draw(p, z, self.mapping(z))
        finally:
            # always ended, also when Ctrl-C or SIGTERM interrupts the drawing: a QImage
            # freed while a painter is still active on it crashes the process
            if p.isActive():
                p.end()
        return img

    def render_array(self, z: np.ndarray) -> np.ndarray:
        """One frame as RGBA (transparent background) or RGB uint8 pixels."""
        return qimage_to_array(self.render(z), alpha=self.transparent)


def ensure_fonts() -> None:
    """Make text drawable: an offscreen Qt application when none exists (the CLI case).

    See :mod:`fdstudio.io.qt_offscreen`.
    """
    from .qt_offscreen import ensure_gui_app

    ensure_gui_app()
