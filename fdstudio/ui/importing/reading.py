"""Reading an import source: a file or a ``glyph:`` spec becomes the import dialog's
keyword arguments (its outlines, or its image, and the compound shape every contour
gives).

:func:`read_source` touches no Qt object for a file, so it runs in a worker thread
(:func:`fdstudio.ui.import_dialog.read_in_background`); glyphs are read on the GUI thread
(Qt's fonts belong to it).
"""

from __future__ import annotations

import threading
from pathlib import Path

import numpy as np

from fdstudio import core
from fdstudio.io import importers
from fdstudio.io.outline import Outline, ShapeImportError

__all__ = ["read_source", "POINT_SUFFIXES"]

#: The suffixes of points files (read by :func:`fdstudio.io.shapes.load_shape`).
POINT_SUFFIXES = (".csv", ".txt", ".npy", ".json", ".npz")


def read_source(path: str, cancel: threading.Event | None = None) -> tuple[str, dict]:
    """(display name, ImportDialog keyword arguments) for a file or glyph spec.

    Runs in a worker thread for files (no Qt object is touched), on the GUI thread for
    glyphs; ``cancel`` stops an SVG import between shapes."""
    from fdstudio.io import glyph, raster, svg

    if path.lower().startswith("glyph:"):
        family, text = glyph.parse_glyph_spec(path)
        return path, _with_compound({"outlines": glyph.glyph_outlines(text, family)}, path)
    name = Path(path).name
    kind = importers.file_kind(path)
    if kind == "svg":
        outlines = svg.read_svg_outlines(path, cancel=cancel)
        if cancel is not None and cancel.is_set():
            return name, {"outlines": outlines}
        return name, _with_compound({"outlines": outlines}, path)
    if kind == "image":
        image = raster.read_gray(path)
        raster.otsu(image)  # a single-colour image is refused here, before any dialog
        kwargs: dict = {"image": image}
        if cancel is not None and cancel.is_set():
            return name, kwargs
        try:  # every component with its holes, at Otsu's threshold (as the CLI reads it)
            outlines = raster.trace_compound(image)
            shape = core.Shape([o.points for o in outlines], [bool(o.hole) for o in outlines])
        except ValueError:
            return name, kwargs
        if len(shape) > 1 or any(shape.holes):
            kwargs.update(spec=path, compound=shape)
        return name, kwargs
    if Path(path).suffix.lower() in POINT_SUFFIXES:
        from fdstudio.io.shapes import load_shape

        try:
            z = load_shape(path)
        except ValueError as exc:  # a file of several contours ({"contours": …}) only
            kwargs = _with_compound({"normalize": False, "keep_units_fixed": True}, path)
            compound = kwargs.get("compound")
            if compound is None:
                raise exc from None
            kwargs["outlines"] = [
                Outline(np.array(c), f"contour {j + 1}{' (hole)' if h else ''}, "
                                     f"{c.size} points")
                for j, (c, h) in enumerate(zip(compound.contours, compound.holes, strict=True))]
            return name, kwargs
        kwargs = {"outlines": [Outline(z, f"{z.size} points")], "normalize": False,
                  "keep_units_fixed": True}
        return name, _with_compound(kwargs, path)
    raise ShapeImportError(f"{path}: cannot import {Path(path).suffix or 'extension-less'} "
                           "files (SVG, PNG, JPEG, BMP, TIFF, CSV, NPY, JSON)")


def _with_compound(kwargs: dict, spec: str) -> dict:
    """``kwargs`` with the compound shape ``spec`` gives (every contour and hole, as the
    CLI reads it), when it has several contours or a hole; a source whose compound read
    fails still imports one outline."""
    from fdstudio.io.shapes import load_compound

    try:
        shape = load_compound(spec)
    except ValueError:
        return kwargs
    if len(shape) > 1 or any(shape.holes):
        kwargs = dict(kwargs, spec=spec, compound=shape)
    return kwargs
