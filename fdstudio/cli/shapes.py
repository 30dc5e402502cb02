"""Loading the shapes of ``export``, ``pair`` and ``info``: matched pairs, compound shapes."""

from __future__ import annotations

import argparse
import os
from collections.abc import Sequence
from typing import Any

import numpy as np

from fdstudio.core import Shape, match_pair
from fdstudio.io import InputError, load_shape, spec_kind


def load_pair(ns: argparse.Namespace, specs: Sequence[str] | None = None
              ) -> tuple[np.ndarray, np.ndarray]:
    """Both shapes, matched (one N, one direction, aligned start) as ``match_pair`` does."""
    specs = tuple(specs) if specs is not None else (ns.start, ns.end)
    if ns.points is not None:
        z = [load_shape(s, ns.points, ns.resample) for s in specs]
    else:
        # files keep their vertices; a preset is generated at the other shape's N, which
        # is kinder than resampling a 64-gon
        native = {s: load_shape(s) for s in specs if spec_kind(s) != "preset" or "@" in s}
        n = max((a.size for a in native.values()), default=None)
        z = [native[s] if s in native else load_shape(s, n) for s in specs]
    return match_pair(
        z[0], z[1], n=ns.points, method=ns.resample,
        align_start=ns.align, match_orientation=ns.align,
    )


def layout_file(spec: str) -> tuple[Any, int] | None:
    """An ``.npz`` frames file of several contours named by ``spec`` (``FILE#INDEX``):
    its :class:`~fdstudio.io.vertex_data.Layout` and the frame index; None otherwise."""
    from fdstudio.io.vertex_data import read_layout

    path, sep, part = spec.strip().rpartition("#")
    if not sep:
        path, part = spec.strip(), ""
    if not path.lower().endswith(".npz") or not os.path.isfile(path):
        return None
    try:
        layout = read_layout(path)
    except ValueError as exc:
        raise InputError(str(exc)) from None
    if layout is None or layout.offsets.size <= 2:
        return None  # one contour: the plain loader reads it as today
    count = layout.frames.shape[0]
    try:
        q = int(part) if part.strip() else 0
    except ValueError:
        raise InputError(f"{spec}: #{part} is not a frame number") from None
    if not -count <= q < count:
        raise InputError(f"{spec}: frame {q} is outside 0–{count - 1}")
    return layout, q % count


def load_compound(spec: str, n: int | None = None, method: str = "arclength",
                  keep_units: bool = False, notes: list[str] | None = None) -> Shape:
    """The :class:`~fdstudio.core.Shape` a spec names, every contour kept.

    :func:`fdstudio.io.shapes.load_compound`: every filled element of an SVG, every
    component of an image with its holes, every contour of a glyph, every contour of a
    compound points file (an ``.npz``/``.csv``/``.json`` as ``fdstudio export`` writes it;
    contours shrunk to a point in that frame are left out); a preset is one outline.
    ``n`` is the total vertex budget (None: the reader's default).
    """
    from fdstudio.io.shapes import load_compound as read

    return read(spec, n, method, keep_units=keep_units, notes=notes)

