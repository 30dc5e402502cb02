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
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from .glyph import GlyphError
from .raster import ImageError
from .svg import SvgError

__all__ = ["SVG_EXTENSIONS", "IMAGE_EXTENSIONS", "register_all", "svg_loader", "image_loader",
           "glyph_scheme", "parse_image_fragment", "file_kind"]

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
    threshold: float | None = None
    invert: bool | None = None
    if not fragment:
        return threshold, invert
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
        else:
            raise ImageError(f"{path}: '#{fragment}' is not understood (use e.g. "
                             f"{path.name}#t=0.5,invert)")
    return threshold, invert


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


def register_all() -> None:
    """Register the SVG and image loaders and the ``glyph`` scheme with io.shapes.

    Idempotent; lazy (the heavy libraries load on first use).
    """
    from . import shapes

    for ext in SVG_EXTENSIONS:
        shapes.register_loader(ext, "fdstudio.io.importers:svg_loader")
    for ext in IMAGE_EXTENSIONS:
        shapes.register_loader(ext, "fdstudio.io.importers:image_loader")
    shapes.register_scheme("glyph", "fdstudio.io.importers:glyph_scheme")


__all__ += ["GlyphError", "ImageError", "SvgError"]
