"""Plug the SVG, image and glyph importers into :mod:`fdstudio.io.shapes`.

After :func:`register_all`, ``load_shape`` (and so every SHAPE on the CLI) reads:

- ``icon.svg`` — the largest closed outline; ``icon.svg#INDEX`` the outline INDEX
  (0-based, document order);
- ``scan.png`` (also ``.jpg``, ``.jpeg``, ``.bmp``, ``.tif``, ``.tiff``) — the outer
  contour of the largest component at Otsu's threshold; the fragment takes options
  separated by commas: ``scan.png#invert``, ``scan.png#t=0.4``, ``scan.png#t=0.4,dark``
  (``invert``/``light``: the light side is the shape; ``dark``: the dark side; default:
  decided from the border);
- ``glyph:A``, ``glyph:Hi``, ``glyph:"DejaVu Serif":g`` — a letter or short word.

Every outline is centred, scaled to unit size and resampled to N by arc length
(``limits.DEFAULT_IMPORT_N`` when no N reaches the loader). Loaders are registered by
name, so Pillow, scikit-image, svgelements and Qt are imported only when first used.

:func:`fdstudio.io.shapes.load_compound` reads the same specs with every contour (issue
12): ``icon.svg`` every filled element (``icon.svg#INDEX``: element INDEX), ``scan.png``
every component above the minimum area with its holes (``#min=0.5%``, ``#min=200`` (px),
``#largest``: the largest outline only), ``glyph:B`` every contour with its holes.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from .glyph import GlyphError
from .raster import ImageError
from .svg import SvgError

__all__ = ["SVG_EXTENSIONS", "IMAGE_EXTENSIONS", "register_all", "svg_loader", "image_loader",
           "glyph_scheme", "parse_image_fragment", "parse_image_options", "file_kind",
           "svg_compound", "image_compound", "glyph_compound"]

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


def svg_loader(path: Path, fragment: str | None = None, n: int | None = None) -> np.ndarray:
    """``shapes`` loader for ``.svg``: ``#INDEX`` picks an outline (default: the largest)."""
    from .svg import load_svg

    path = Path(path)
    return load_svg(path, n, _index(path, fragment, SvgError))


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


def image_loader(path: Path, fragment: str | None = None, n: int | None = None) -> np.ndarray:
    """``shapes`` loader for raster images (see :func:`parse_image_fragment`)."""
    from .raster import load_image

    path = Path(path)
    threshold, invert = parse_image_fragment(path, fragment)
    return load_image(path, n, threshold, invert)


def glyph_scheme(argument: str, n: int | None = None) -> np.ndarray:
    """``shapes`` scheme loader for ``glyph:TEXT`` / ``glyph:"Family":TEXT``."""
    from .glyph import load_glyph, parse_glyph_argument

    family, text = parse_glyph_argument(argument)
    return load_glyph(text, family, n)


def svg_compound(path: Path, fragment: str | None = None, notes: list[str] | None = None):
    """``load_compound`` reader for ``.svg``: every filled element, ``#INDEX`` one."""
    from .points import Contours
    from .svg import read_svg_shape

    path = Path(path)
    contours, holes = read_svg_shape(path, _index(path, fragment, SvgError), notes=notes)
    return Contours(contours, holes, True)


def image_compound(path: Path, fragment: str | None = None, notes: list[str] | None = None):
    """``load_compound`` reader for images (see :func:`parse_image_options`)."""
    from .points import Contours
    from .raster import read_gray, trace, trace_compound

    path = Path(path)
    opts = parse_image_options(path, fragment)
    image = read_gray(path)
    if opts["largest"]:
        return Contours([trace(image, opts["threshold"], opts["invert"]).points], [False], True)
    outlines = trace_compound(image, opts["threshold"], opts["invert"], opts["min_area"],
                              notes=notes)
    return Contours([o.points for o in outlines], [bool(o.hole) for o in outlines], True)


def glyph_compound(argument: str, notes: list[str] | None = None):
    """``load_compound`` reader for ``glyph:TEXT``: every contour with its holes."""
    from .glyph import glyph_contours, parse_glyph_argument
    from .points import Contours

    family, text = parse_glyph_argument(argument)
    contours, holes = glyph_contours(text, family)
    return Contours(contours, holes, True)


def register_all() -> None:
    """Register the SVG and image loaders and the ``glyph`` scheme with io.shapes.

    Idempotent; lazy (the heavy libraries load on first use).
    """
    from . import shapes

    for ext in SVG_EXTENSIONS:
        shapes.register_loader(ext, "fdstudio.io.importers:svg_loader")
        shapes.register_compound_loader(ext, "fdstudio.io.importers:svg_compound")
    for ext in IMAGE_EXTENSIONS:
        shapes.register_loader(ext, "fdstudio.io.importers:image_loader")
        shapes.register_compound_loader(ext, "fdstudio.io.importers:image_compound")
    shapes.register_scheme("glyph", "fdstudio.io.importers:glyph_scheme")
    shapes.register_compound_scheme("glyph", "fdstudio.io.importers:glyph_compound")


__all__ += ["GlyphError", "ImageError", "SvgError"]
