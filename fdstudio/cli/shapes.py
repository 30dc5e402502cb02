"""Loading the shapes of ``export``, ``pair`` and ``info``: matched pairs, compound shapes.

Each spec is read once (:func:`fdstudio.io.shapes.read_source`); its compound shape and
its one outline both come from that read (:class:`Sources`)."""

from __future__ import annotations

import argparse
import os
from collections.abc import Sequence
from typing import Any

import numpy as np

from fdstudio.core import Shape, match_pair
from fdstudio.io import InputError, spec_kind
from fdstudio.io.shapes import ShapeSource, compound_of, outline_of, read_source


class Sources:
    """The specs of one command, each read once, on first use (so the first spec that
    cannot be read is the one named, in the order the command needs them)."""

    def __init__(self) -> None:
        self._read: dict[str, ShapeSource] = {}

    def __call__(self, spec: str) -> ShapeSource:
        if spec not in self._read:
            self._read[spec] = read_source(spec)
        return self._read[spec]


def load_pair(ns: argparse.Namespace, specs: Sequence[str] | None = None,
              sources: Sources | None = None) -> tuple[np.ndarray, np.ndarray]:
    """Both shapes, matched (one N, one direction, aligned start) as ``match_pair`` does.

    ``sources``: the specs as already read (their one outline is taken from that read)."""
    specs = tuple(specs) if specs is not None else (ns.start, ns.end)
    source = sources if sources is not None else Sources()
    if ns.points is not None:
        z = [outline_of(source(s), ns.points, ns.resample) for s in specs]
    else:
        # files keep their vertices; a preset is generated at the other shape's N, which
        # is kinder than resampling a 64-gon
        native = {s: outline_of(source(s)) for s in specs
                  if spec_kind(s) != "preset" or "@" in s}
        n = max((a.size for a in native.values()), default=None)
        z = [native[s] if s in native else outline_of(source(s), n) for s in specs]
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


def load_compound(spec: str | ShapeSource, n: int | None = None, method: str = "arclength",
                  keep_units: bool = False, notes: list[str] | None = None) -> Shape:
    """The :class:`~fdstudio.core.Shape` a spec names, every contour kept.

    :func:`fdstudio.io.shapes.load_compound`: every filled element of an SVG, every
    component of an image with its holes, every contour of a glyph, every contour of a
    compound points file (an ``.npz``/``.csv``/``.json`` as ``fdstudio export`` writes it;
    contours shrunk to a point in that frame are left out); a preset is one outline.
    ``n`` is the total vertex budget (None: the reader's default). ``spec`` may be a
    source already read (:class:`Sources`).
    """
    if isinstance(spec, str):
        from fdstudio.io.registry import check_n

        check_n(n)  # before the read, as fdstudio.io.shapes.load_compound
        spec = read_source(spec)
    return compound_of(spec, n, method, keep_units=keep_units, notes=notes)

