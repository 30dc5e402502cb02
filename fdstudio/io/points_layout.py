"""The compound layout of a points file (issue 12): its contours, which are holes.

An exporter writes the contours of a frame one after the other, with ``offsets`` (C + 1
whole numbers: contour j is ``frames[:, offsets[j]:offsets[j+1]]``) and ``holes`` (C
bools) beside them (:mod:`fdstudio.io.vertex_data`). The format readers check that layout
here and split a frame into :class:`Contours`; the single-outline readers take the
largest contour (:func:`_largest`).
"""

from __future__ import annotations

from typing import Any, NamedTuple

import numpy as np

from fdstudio.core import CurveError, clean

from .points_common import InputError, PathLike, _check_extent, _fail, _finish

__all__ = ["MAX_CONTOURS", "Contours"]

#: Most contours a points file may hold (a compound shape's contours, issue 12).
MAX_CONTOURS = 10_000


class Contours(NamedTuple):
    """What a compound reader gives :func:`fdstudio.io.shapes.load_compound`.

    ``contours``: closed polygons (complex (N_j,)), in the source's units; ``holes``: which
    are holes, or None to decide by nesting (a contour inside an odd number of others);
    ``imported``: True for drawings sampled densely (SVG, images, glyphs), which are
    brought to a vertex budget and normalised unless ``keep_units``; False for points
    files, whose vertices and coordinates are kept as stored (as ``load_shape`` does).
    """

    contours: list
    holes: list | None
    imported: bool = True


def _check_layout(path: PathLike, n: int, offsets: Any, holes: Any
                  ) -> tuple[np.ndarray, list[bool] | None]:
    """``offsets`` (C + 1 whole numbers rising from 0 to ``n``) and ``holes`` (C bools or
    None) checked, as :mod:`fdstudio.io.vertex_data` writes them."""
    o = np.asarray(offsets)
    if o.ndim != 1 or o.size < 2 or o.dtype.kind not in "iuf" or not np.all(np.isfinite(o)) \
            or np.any(o != np.round(o)):
        raise _fail(path, "'offsets' must be C + 1 whole numbers (contour j is "
                          "frames[:, offsets[j]:offsets[j+1]])")
    if o.size - 1 > MAX_CONTOURS:
        raise _fail(path, f"too many contours: {o.size - 1:,} (the limit is {MAX_CONTOURS:,})")
    o = o.astype(np.int64)
    if o[0] != 0 or o[-1] != n or np.any(np.diff(o) < 1):
        raise _fail(path, f"'offsets' must rise from 0 to N = {n}, got "
                          f"{o[:6].tolist()}{' …' if o.size > 6 else ''}")
    if holes is None:
        return o, None
    h = np.asarray(holes)
    if h.shape != (o.size - 1,) or not (h.dtype == bool or (h.dtype.kind in "iu"
                                                           and np.isin(h, (0, 1)).all())):
        raise _fail(path, f"'holes' must be {o.size - 1} true/false values, one per contour")
    return o, [bool(x) for x in h]


def _too_few(path: PathLike, label: object, z: np.ndarray) -> InputError:
    """The refusal of a contour of fewer than 3 vertices, in every points reader the same
    words as a project's (:func:`fdstudio.core.clean`'s, the contour named)."""
    try:
        clean(z)
    except CurveError as exc:
        return _fail(path, f"contour {label}: {exc}")
    return _fail(path, f"contour {label}: a closed curve needs at least 3 vertices, "
                       f"got {z.size}")


def _split_contours(path: PathLike, row: np.ndarray, offsets: np.ndarray,
                    holes: list[bool] | None, notes: list[str] | None,
                    labels: list[int] | None = None) -> Contours:
    """Contour j of a frame row; those shrunk to a point (an unmatched contour at the end
    of a morph: 3 or more vertices, all at one place) are left out with a note. A contour
    of fewer than 3 vertices is never a frame's (every writer needs 3): a hand-made file's
    mistake, refused naming it (``labels``: the contours' numbers in the file, default
    0, 1, …) before anything is left out."""
    counts = np.diff(offsets)
    short = np.flatnonzero(counts < 3)
    if short.size:
        j = int(short[0])
        label = j if labels is None else labels[j]
        raise _too_few(path, label, np.asarray(row[offsets[j]:offsets[j + 1]], dtype=complex))
    contours, kept = [], []
    for j in range(offsets.size - 1):
        z = np.asarray(row[offsets[j]:offsets[j + 1]], dtype=complex)
        name = j if labels is None else labels[j]
        if not np.all(np.isfinite(z)):
            raise _fail(path, f"contour {name} has coordinates that are not finite")
        if np.ptp(z.real) == 0 and np.ptp(z.imag) == 0:
            if notes is not None:
                notes.append(f"{path}: contour {name} is a single point in this frame; left out")
            continue
        contours.append(z)
        kept.append(j)
    if not contours:
        raise _fail(path, "every contour is a single point in this frame")
    _check_extent(path, np.concatenate(contours))
    h = None if holes is None else [holes[j] for j in kept]
    if h is not None and all(h):
        raise _fail(path, "this frame has no outer contour (every contour is a hole)")
    return Contours(contours, h, False)


def _largest(path: PathLike, got: Contours) -> np.ndarray:
    """The contour of largest area (what the single-outline readers give, as the SVG and
    glyph imports do)."""
    from fdstudio.core import signed_area

    return _finish(path, max(got.contours, key=lambda z: abs(float(signed_area(z)))))


def _one_contour(path: PathLike, z: np.ndarray) -> Contours:
    return Contours([_finish(path, z)], [False], False)
