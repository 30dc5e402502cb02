"""Reading an import source: a file or a ``glyph:`` spec becomes the import dialog's
keyword arguments (its outlines, or its image, and the shape every contour gives when
there are several, or a hole).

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
from fdstudio.io.registry import ShapeSource

__all__ = ["read_source", "several_contours", "POINT_SUFFIXES"]

#: The suffixes of points files (read by :func:`fdstudio.io.shapes.load_shape`).
POINT_SUFFIXES = (".csv", ".txt", ".npy", ".json", ".npz")


def several_contours(shape: core.Shape) -> bool:
    """Whether ``shape`` is more than one outline: several contours, or a hole — what
    makes "Every contour (holes kept)" a choice of its own."""
    return len(shape) > 1 or any(shape.holes)


def read_source(path: str, cancel: threading.Event | None = None) -> tuple[str, dict]:
    """(display name, ImportDialog keyword arguments) for a file or glyph spec.

    The source is read once (:func:`fdstudio.io.shapes.read_source`); the outlines to pick
    from, the image and the shape of every contour all come from that read, and so does
    what the dialog imports (its ``source``). Runs in a worker thread for files (no Qt
    object is touched), on the GUI thread for glyphs; ``cancel`` stops an SVG import
    between shapes."""
    from fdstudio.io import raster
    from fdstudio.io.shapes import outline_of
    from fdstudio.io.shapes import read_source as read

    if path.lower().startswith("glyph:"):
        source = read(path)
        return path, _with_shape({"outlines": list(source.outlines)}, source)
    name = Path(path).name
    kind = importers.file_kind(path)
    if kind == "svg":
        source = read(path, cancel)
        outlines = list(source.outlines)
        if cancel is not None and cancel.is_set():
            return name, {"outlines": outlines}
        return name, _with_shape({"outlines": outlines}, source)
    if kind == "image":
        source = read(path, cancel)
        image = source.image
        raster.otsu(image)  # a single-colour image is refused here, before any dialog
        kwargs: dict = {"image": image}
        if cancel is not None and cancel.is_set():
            return name, kwargs
        try:  # every component with its holes, at Otsu's threshold (as the CLI reads it)
            got = source.contours()
            shape = core.Shape(got.contours, got.holes)
        except ValueError:
            return name, kwargs
        if several_contours(shape):
            kwargs.update(spec=path, whole=shape, source=source)
        return name, kwargs
    if Path(path).suffix.lower() in POINT_SUFFIXES:
        source = read(path, cancel)
        try:
            z = outline_of(source)
        except ValueError as exc:  # a file of several contours ({"contours": …}) only
            kwargs = _with_shape({"normalize": False, "keep_units_fixed": True}, source)
            every = kwargs.get("whole")
            if every is None:
                raise exc from None
            kwargs["outlines"] = [
                Outline(np.array(c), f"contour {j + 1}{' (hole)' if h else ''}, "
                                     f"{c.size} points")
                for j, (c, h) in enumerate(zip(every.contours, every.holes, strict=True))]
            return name, kwargs
        kwargs = {"outlines": [Outline(z, f"{z.size} points")], "normalize": False,
                  "keep_units_fixed": True}
        return name, _with_shape(kwargs, source)
    raise ShapeImportError(f"{path}: cannot import {Path(path).suffix or 'extension-less'} "
                           "files (SVG, PNG, JPEG, BMP, TIFF, CSV, NPY, JSON)")


def _with_shape(kwargs: dict, source: ShapeSource) -> dict:
    """``kwargs`` with the shape of every contour and hole of ``source`` (as the CLI
    reads it), when it has several contours or a hole; a source whose every-contour view
    fails still imports one outline."""
    from fdstudio.io.shapes import compound_of

    try:
        shape = compound_of(source)
    except ValueError:
        return kwargs
    if several_contours(shape):
        kwargs = dict(kwargs, spec=source.where, whole=shape, source=source)
    return kwargs
