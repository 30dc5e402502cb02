"""The SVG, image and glyph readers of :mod:`fdstudio.io.registry`: one each, one read.

Each reads its source once into a :class:`~fdstudio.io.registry.ShapeSource`, whose two
views are what ``load_shape`` and ``load_compound`` give. ``load_shape`` (and so every
SHAPE on the CLI) reads:

- ``icon.svg`` — the largest closed outline; ``icon.svg#INDEX`` the outline INDEX
  (0-based, document order);
- ``scan.png`` (also ``.jpg``, ``.jpeg``, ``.bmp``, ``.tif``, ``.tiff``) — the outer
  contour of the largest component at Otsu's threshold; the fragment takes options
  separated by commas: ``scan.png#invert``, ``scan.png#t=0.4``, ``scan.png#t=0.4,dark``
  (``invert``/``light``: the light side is the shape; ``dark``: the dark side; default:
  decided from the border);
- ``glyph:A``, ``glyph:Hi``, ``glyph:"DejaVu Serif":g`` — a letter or short word.

Every outline is centred, scaled to unit size and resampled to N by arc length
(``limits.DEFAULT_IMPORT_N`` when no N reaches the loader). The registry names these
readers as ``"fdstudio.io.importers:read_svg"`` …, so Pillow, scikit-image, svgelements
and Qt are imported only when first used.

:func:`fdstudio.io.shapes.load_compound` reads the same specs with every contour (issue
12): ``icon.svg`` every filled element (``icon.svg#INDEX``: element INDEX), ``scan.png``
every component above the minimum area with its holes (``#min=0.5%``, ``#min=200`` (px),
``#largest``: the largest outline only), ``glyph:B`` every contour with its holes.
"""

from __future__ import annotations

import threading
from pathlib import Path
from typing import Any

from .glyph import GlyphError
from .outline import finish, pick
from .points_layout import Contours
from .raster import GrayImage, ImageError
from .registry import ShapeSource
from .svg import SvgError

__all__ = ["SVG_EXTENSIONS", "IMAGE_EXTENSIONS", "register_all", "read_svg", "read_image",
           "read_glyph", "image_source", "parse_image_fragment", "parse_image_options",
           "file_kind"]

SVG_EXTENSIONS = (".svg",)
IMAGE_EXTENSIONS = (".png", ".jpg", ".jpeg", ".bmp", ".tif", ".tiff")


def file_kind(path: str | Path) -> str | None:
    """``"svg"``, ``"image"`` or None, from the file's extension."""
    ext = Path(path).suffix.lower()
    if ext in SVG_EXTENSIONS:
        return "svg"
    if ext in IMAGE_EXTENSIONS:
        return "image"
    return None


def _index(path: Path, fragment: str | None, error) -> int | None:
    if fragment is None or fragment.strip() == "":
        return None
    text = fragment.strip()
    if not text.isdigit():
        raise error(f"{path}: '#{fragment}' is not an outline number (write e.g. {path.name}#0)")
    return int(text)


def parse_image_fragment(path: Path, fragment: str | None) -> tuple[float | None, bool | None]:
    """(threshold, invert) from ``t=0.4,invert``-style fragments (see the module docstring)."""
    opts = parse_image_options(path, fragment)
    return opts["threshold"], opts["invert"]


def parse_image_options(path: Path, fragment: str | None) -> dict:
    """Every image option of a fragment: ``threshold``, ``invert`` (see the module
    docstring), ``largest`` (bool) and ``min_area`` (None, ``("px", n)`` or
    ``("fraction", f)`` from ``min=200`` / ``min=0.5%``)."""
    threshold: float | None = None
    invert: bool | None = None
    largest = False
    min_area: tuple[str, float] | None = None
    if not fragment:
        return {"threshold": None, "invert": None, "largest": False, "min_area": None}
    for raw in fragment.split(","):
        tok = raw.strip().lower()
        if not tok:
            continue
        if tok in ("invert", "light"):
            invert = True
        elif tok == "dark":
            invert = False
        elif tok.startswith(("t=", "threshold=")):
            value = tok.partition("=")[2]
            try:
                threshold = float(value)
            except ValueError:
                raise ImageError(f"{path}: threshold {value!r} is not a number") from None
            if not 0.0 <= threshold <= 1.0:
                raise ImageError(f"{path}: the threshold must be between 0 and 1, got {value}")
        elif tok in ("largest", "outline"):
            largest = True
        elif tok.startswith(("min=", "min-area=")):
            value = tok.partition("=")[2].strip()
            pct = value.endswith("%")
            try:
                amount = float(value[:-1] if pct else value)
            except ValueError:
                raise ImageError(f"{path}: minimum area {value!r} is not a number (write "
                                 "min=0.5% of the image or min=200 pixels)") from None
            if not (0.0 <= amount <= (100.0 if pct else 1e12)):
                raise ImageError(f"{path}: the minimum area must be from 0 to "
                                 f"{'100%' if pct else '1e12 pixels'}, got {value}")
            min_area = ("fraction", amount / 100.0) if pct else ("px", amount)
        else:
            raise ImageError(f"{path}: '#{fragment}' is not understood (use e.g. "
                             f"{path.name}#t=0.5,invert or {path.name}#min=0.5%,largest)")
    return {"threshold": threshold, "invert": invert, "largest": largest, "min_area": min_area}




def read_svg(path: Path, fragment: str | None = None,
             cancel: threading.Event | None = None) -> ShapeSource:
    """An SVG read once: its outline (``#INDEX`` the outline INDEX, default the largest,
    as drawn) and its contours (``#INDEX`` the element INDEX, default every filled one)."""
    from .svg import _read_outlines, svg_contours

    path = Path(path)
    index = _index(path, fragment, SvgError)
    where = str(path)
    outlines, open_strokes = _read_outlines(path, None, cancel)

    def outline(n: int | None) -> Any:
        return finish(pick(outlines, index, where, SvgError).points, n, where, SvgError)

    def contours(notes: list[str]) -> Contours:
        found, holes = svg_contours(outlines, index, where, notes, open_strokes)
        return Contours(found, holes, True)

    return ShapeSource(where, outline, contours, outlines=outlines)


def image_source(image: GrayImage, where: str, options: dict) -> ShapeSource:
    """The views of a decoded image at the options of :func:`parse_image_options`: the
    silhouette (the outer contour of the largest component) and every component above
    the minimum area with its holes (``largest``: the silhouette only)."""
    from .raster import trace, trace_compound

    threshold, invert = options["threshold"], options["invert"]

    def outline(n: int | None) -> Any:
        return finish(trace(image, threshold, invert).points, n, where, ImageError)

    def contours(notes: list[str]) -> Contours:
        if options["largest"]:
            return Contours([trace(image, threshold, invert).points], [False], True)
        found = trace_compound(image, threshold, invert, options["min_area"], notes=notes)
        return Contours([o.points for o in found], [bool(o.hole) for o in found], True)

    return ShapeSource(where, outline, contours, image=image)


def read_image(path: Path, fragment: str | None = None,
               cancel: threading.Event | None = None) -> ShapeSource:
    """A raster image read once (options in the fragment: :func:`parse_image_options`)."""
    from .raster import read_gray

    path = Path(path)
    options = parse_image_options(path, fragment)
    return image_source(read_gray(path), str(path), options)


def read_glyph(argument: str) -> ShapeSource:
    """``glyph:TEXT`` / ``glyph:"Family":TEXT`` read once: its largest outline and
    every contour with its holes."""
    from .glyph import _where, glyph_outlines, glyph_shape, parse_glyph_argument

    family, text = parse_glyph_argument(argument)
    where = _where(text, family)
    outlines = glyph_outlines(text, family)

    def outline(n: int | None) -> Any:
        return finish(pick(outlines, None, where, GlyphError).points, n, where, GlyphError)

    def contours(notes: list[str]) -> Contours:
        found, holes = glyph_shape(outlines, where)
        return Contours(found, holes, True)

    return ShapeSource(where, outline, contours, outlines=outlines)


def register_all() -> None:
    """Put the SVG, image and glyph rows in the one registry (they are there from the
    start; kept for callers that re-register them). Idempotent; lazy."""
    from . import registry

    for ext in SVG_EXTENSIONS:
        registry.register_reader(ext, "fdstudio.io.importers:read_svg")
    for ext in IMAGE_EXTENSIONS:
        registry.register_reader(ext, "fdstudio.io.importers:read_image")
    registry.register_scheme_reader("glyph", "fdstudio.io.importers:read_glyph")


__all__ += ["GlyphError", "ImageError", "SvgError"]
