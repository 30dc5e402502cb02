"""Font glyph outlines: a letter or a short word in an installed font (issue 6).

Qt does the font work: ``QPainterPath.addText`` lays the text out with the font's own
outlines, ``simplified()`` merges overlapping contours (many fonts draw a letter from
overlapping strokes) and ``toSubpathPolygons()`` flattens the Bézier curves — at
``limits.GLYPH_PIXEL_SIZE`` pixels, so finely. Each closed subpath is an outline, in
the order Qt gives them; the default is the largest by area (the outer outline of the
biggest letter; counters such as the hole of "o" are smaller and so never chosen).

Direction: the font's own (TrueType outlines usually run clockwise, CFF ones
counter-clockwise); ``Outline.orientation`` reports it after the y flip (Qt's y points
down, FD Studio's up, so the letter stands upright and the direction seen is kept).

QFont needs a QGuiApplication. The studio has one; on the command line we create one
on the ``offscreen`` platform (``-platform offscreen`` wins over QT_QPA_PLATFORM, so a
missing display can never abort the process) and keep it for the life of the process.
Without PySide6 (the engine alone) a glyph is refused with one :class:`GlyphError` line
naming what to install; the rest of this module (parsing the spec) needs no Qt.
"""

from __future__ import annotations

import numpy as np

from . import limits
from .outline import Outline, ShapeImportError, finish, pick

__all__ = ["GlyphError", "parse_glyph_spec", "parse_glyph_argument", "glyph_outlines",
           "glyph_contours", "glyph_shape", "load_glyph", "default_family", "ensure_gui_app"]

PREFIX = "glyph:"


class GlyphError(ShapeImportError):
    """Text that cannot be turned into an outline; one line."""


def ensure_gui_app(where: str = "glyph outlines"):
    """The running QGuiApplication, or a new offscreen one when there is none.

    Raises
    ------
    GlyphError
        PySide6 is not installed or does not load ("glyph:A needs PySide6 to read fonts;
        it is not installed here (pip install PySide6-Essentials)"), or a non-GUI Qt
        application is running.
    """
    from .qt_offscreen import NotAGuiApplication, qt_missing
    from .qt_offscreen import ensure_gui_app as _shared

    why = qt_missing(where, "to read fonts")
    if why is not None:
        raise GlyphError(why)
    try:
        return _shared()
    except NotAGuiApplication:
        raise GlyphError("glyph outlines need a GUI application (a QCoreApplication is "
                         "running)") from None


def parse_glyph_argument(argument: str) -> tuple[str | None, str]:
    """(family or None, text) from what follows ``glyph:``: ``TEXT`` or ``"Family":TEXT``.

    A family is given in double quotes; without quotes everything is the text (so
    ``glyph::`` is a colon and ``glyph:"`` a double quote).
    """
    family = None
    body = argument
    if body.startswith('"') and len(body) > 1:
        end = body.find('"', 1)
        if end < 0 or body[end + 1:end + 2] != ":":
            raise GlyphError(f"glyph:{argument}: write the font as glyph:\"Family Name\":TEXT")
        family = body[1:end].strip()
        body = body[end + 2:]
        if not family:
            raise GlyphError(f"glyph:{argument}: the font family is empty")
    return family, body


def parse_glyph_spec(spec: str) -> tuple[str | None, str]:
    """(family or None, text) from ``glyph:TEXT`` or ``glyph:"Family Name":TEXT``."""
    if not spec.lower().startswith(PREFIX):
        raise GlyphError(f"{spec}: a glyph is written glyph:TEXT or glyph:\"Family\":TEXT")
    return parse_glyph_argument(spec[len(PREFIX):])


def default_family() -> str:
    """DejaVu Sans when installed (it ships with most Linux desktops and CI), else Qt's
    default application font."""
    ensure_gui_app()
    from PySide6.QtGui import QFontDatabase, QGuiApplication

    families = QFontDatabase.families()
    for name in ("DejaVu Sans", "Noto Sans", "Liberation Sans", "Arial", "Helvetica"):
        if name in families:
            return name
    return QGuiApplication.font().family()


def _where(text: str, family: str | None) -> str:
    shown = text if text.isprintable() else ascii(text)[1:-1]
    return f'glyph:"{family}":{shown}' if family else f"glyph:{shown}"


def _check_text(text: str, where: str) -> None:
    if not isinstance(text, str) or not text.strip():
        raise GlyphError(f"{where}: no text given (write e.g. glyph:A)")
    if len(text) > limits.MAX_GLYPH_CHARS:
        raise GlyphError(f"{where}: text too long ({len(text)} characters; the limit is "
                         f"{limits.MAX_GLYPH_CHARS})")
    if any(not ch.isprintable() for ch in text):
        raise GlyphError(f"{where}: the text has control characters")


def glyph_outlines(text: str, family: str | None = None) -> list[Outline]:
    """Every closed outline of ``text`` drawn in ``family`` (y up, font units scaled to
    ``GLYPH_PIXEL_SIZE`` pixels per em).

    Raises
    ------
    GlyphError when the text is empty, too long, the font is not installed, or the
    text has no outline in it (spaces, a missing glyph).
    """
    where = _where(text, family)
    _check_text(text, where)
    ensure_gui_app(where)
    from PySide6.QtCore import QPointF
    from PySide6.QtGui import QFont, QFontDatabase, QPainterPath

    if family is None:
        family = default_family()
    elif family not in QFontDatabase.families():
        raise GlyphError(f"{where}: the font {family!r} is not installed")
    font = QFont(family)
    font.setPixelSize(limits.GLYPH_PIXEL_SIZE)
    path = QPainterPath()
    path.addText(QPointF(0.0, 0.0), font, text)
    path = path.simplified()
    outlines: list[Outline] = []
    for poly in path.toSubpathPolygons():
        z = np.array([complex(p.x(), -p.y()) for p in poly], dtype=np.complex128)  # type: ignore[attr-defined]  # PySide6 stubs lack QPolygonF.__iter__
        if z.size > 1 and z[-1] == z[0]:
            z = z[:-1]
        if z.size < 3 or not np.all(np.isfinite(z)) or np.unique(z).size < 3:
            continue
        o = Outline(z)
        if o.orientation == 0:
            continue
        outlines.append(Outline(z, f"#{len(outlines)}: outline of {len(z)} points"))
    if not outlines:
        raise GlyphError(f"{where}: the text has no outline in the font {family!r}")
    return outlines


def glyph_contours(text: str, family: str | None = None
                   ) -> tuple[list[np.ndarray], list[bool]]:
    """Every contour of ``text`` with its holes (issue 12): "B" is one outer and two holes,
    "i" the stem and the dot, "Hi" three outers.

    ``QPainterPath.simplified()`` merges overlapping contours and gives a path filled by
    the odd-even rule, so holes are decided by nesting depth
    (:meth:`fdstudio.core.Shape.from_contours` with ``fill_rule="evenodd"``), whatever
    direction the font draws them in.

    Returns
    -------
    (contours, holes): complex arrays in glyph pixels (y up), outers counter-clockwise,
    holes clockwise.

    Raises
    ------
    GlyphError as :func:`glyph_outlines`.
    """
    where = _where(text, family)
    return glyph_shape(glyph_outlines(text, family), where)


def glyph_shape(outlines: list[Outline], where: str) -> tuple[list[np.ndarray], list[bool]]:
    """(contours, holes) of a text's outlines (:func:`glyph_outlines`), holes by nesting
    (see :func:`glyph_contours`)."""
    from fdstudio.core import CurveError, Shape

    try:
        shape = Shape.from_contours([o.points for o in outlines], "evenodd")
    except CurveError as exc:
        raise GlyphError(f"{where}: {exc}") from None
    return list(shape.contours), list(shape.holes)


def load_glyph(text: str, family: str | None = None, n: int | None = None,
               index: int | None = None, normalize: bool = True) -> np.ndarray:
    """The outer outline of ``text`` (its largest by default) as N vertices by arc length.

    Parameters
    ----------
    text : a letter or a short word.
    family : an installed font family; None: :func:`default_family`.
    n : the vertex count (default ``limits.DEFAULT_IMPORT_N``).
    index : which outline (0-based, Qt's order); None: the largest by area.
    normalize : centre and scale to unit size.
    """
    where = _where(text, family)
    outline = pick(glyph_outlines(text, family), index, where, GlyphError)
    return finish(outline.points, n, where, GlyphError, normalize)


def load_glyph_spec(spec: str, n: int | None = None) -> np.ndarray:
    """:func:`load_glyph` from a CLI spec such as ``glyph:A`` or ``glyph:"DejaVu Sans":g``."""
    family, text = parse_glyph_spec(spec)
    return load_glyph(text, family, n)


__all__ += ["load_glyph_spec", "PREFIX"]
