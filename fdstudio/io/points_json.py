"""Points from JSON: ``[[x, y], …]``, ``{"points": …}``, a frames file or a compound shape.

The JSON arrays are counted before the text is parsed (:data:`MAX_JSON_ARRAYS`), and
whole numbers too long for Python's digit limit are named with their field
(:class:`fdstudio.io.reading.HugeInt`).
"""

from __future__ import annotations

import json
from typing import Any

import numpy as np

from fdstudio.core import MAX_POINTS

# MAX_CONTOURS is read from its module, so lowering it there (a test) lowers it for
# every reader
from . import points_layout as layout
from .points_common import PathLike, _fail, _finish, _frame_index, _no_fragment, _read_text
from .points_layout import Contours, _check_layout, _largest, _one_contour, _split_contours
from .reading import HugeInt, json_int

__all__ = ["MAX_JSON_ARRAYS", "read_json_points"]

#: Most JSON arrays (``[``, one per point) a points or frames JSON file may hold: about
#: four shapes at the vertex limit; past it, json.loads alone would take gigabytes.
MAX_JSON_ARRAYS = 4 * MAX_POINTS + 10_000


def _json_pairs(path: PathLike, items: Any, what: str) -> np.ndarray:
    if not isinstance(items, list):
        raise _fail(path, f"{what} must be a list of [x, y] pairs")
    if len(items) > MAX_POINTS:
        raise _fail(path, f"too many points: {len(items):,} (the limit is {MAX_POINTS:,})")
    pts = np.empty((len(items), 2))
    for i, item in enumerate(items):
        if isinstance(item, list) and any(isinstance(v, HugeInt) for v in item):
            big = next(v for v in item if isinstance(v, HugeInt))
            raise _fail(path, f"{what}[{i}] holds a whole number of {big.digits:,} digits "
                              "(far too large)")
        if (
            not isinstance(item, list | tuple)
            or len(item) != 2
            or not all(isinstance(v, int | float) and not isinstance(v, bool) for v in item)
        ):
            shown = json.dumps(item)
            shown = shown if len(shown) <= 30 else shown[:30] + "…"
            raise _fail(path, f"{what}[{i}] is {shown}, expected [x, y] with two numbers")
        try:
            pts[i] = item
        except OverflowError:
            raise _fail(path, f"{what}[{i}] is too large") from None
        if not np.all(np.isfinite(pts[i])):
            raise _fail(path, f"{what}[{i}] is not finite (NaN or infinity)")
    return pts


def _load_json(path: PathLike) -> Any:
    text = _read_text(path)
    # every point is a JSON array: counted in C before json builds millions of lists
    # (64 MB of "[0,1]" pairs once took 1.2 GB and 12 s before the point cap refused it)
    arrays = text.count("[")
    if arrays > MAX_JSON_ARRAYS:
        raise _fail(path, f"holds {arrays:,} JSON arrays, more than the {MAX_JSON_ARRAYS:,} "
                          f"read (a shape has at most {MAX_POINTS:,} points; use .npz for "
                          "large frame files)")
    try:
        # long integers become HugeInt markers, named with their field by _json_pairs,
        # instead of Python's digit-limit ValueError
        return json.loads(text, parse_int=json_int)
    except json.JSONDecodeError as exc:
        raise _fail(
            path, f"is not valid JSON ({exc.msg} at line {exc.lineno}, column {exc.colno})"
        ) from None
    except RecursionError:
        raise _fail(path, "is not usable JSON (nested too deeply)") from None


def read_json_points(
    path: PathLike, fragment: str | None = None, n: int | None = None
) -> np.ndarray:
    """One polygon from JSON: ``[[x, y], …]``, ``{"points": …}`` or a frames file.

    Parameters
    ----------
    path : the file.
    fragment : for a frames file (``{"frames": …}``), the frame number.
    n : unused (the loader interface passes it).

    Raises
    ------
    InputError
    """
    doc = _load_json(path)
    if isinstance(doc, dict) and "frames" in doc and "points" not in doc:
        frames = doc["frames"]
        if not isinstance(frames, list) or not frames:
            raise _fail(path, '"frames" must be a non-empty list of shapes')
        if doc.get("offsets") is not None and len(doc["offsets"]) > 2:
            return _largest(path, _json_compound(path, fragment, None))
        q = _frame_index(path, fragment, len(frames))
        return _finish(path, _json_pairs(path, frames[q], f"frames[{q}]"))
    _no_fragment(path, fragment)
    if isinstance(doc, dict):
        if "points" not in doc:
            raise _fail(path, 'expected a list of [x, y] pairs or an object with "points"')
        return _finish(path, _json_pairs(path, doc["points"], "points"))
    return _finish(path, _json_pairs(path, doc, "item"))


def _json_compound(path: PathLike, fragment: str | None, notes: list[str] | None) -> Contours:
    doc = _load_json(path)
    if isinstance(doc, dict) and "frames" in doc and "points" not in doc:
        frames = doc["frames"]
        if not isinstance(frames, list) or not frames:
            raise _fail(path, '"frames" must be a non-empty list of shapes')
        q = _frame_index(path, fragment, len(frames))
        pts = _json_pairs(path, frames[q], f"frames[{q}]")
        row = pts[:, 0] + 1j * pts[:, 1]
        if doc.get("offsets") is None:
            return _one_contour(path, row)
        o, h = _check_layout(path, row.size, doc["offsets"], doc.get("holes"))
        return _split_contours(path, row, o, h, notes)
    _no_fragment(path, fragment)
    items = doc.get("contours") if isinstance(doc, dict) else doc
    if not (isinstance(items, list) and items and isinstance(items[0], list)
            and items[0] and isinstance(items[0][0], list)):
        return _one_contour(path, read_json_points(path))
    if len(items) > layout.MAX_CONTOURS:
        raise _fail(path, f"too many contours: {len(items):,} "
                          f"(the limit is {layout.MAX_CONTOURS:,})")
    contours, total = [], 0
    for j, item in enumerate(items):
        pts = _json_pairs(path, item, f"contours[{j}]")
        total += len(pts)
        if total > MAX_POINTS:
            raise _fail(path, f"too many points: more than {MAX_POINTS:,} (the limit)")
        contours.append(pts[:, 0] + 1j * pts[:, 1])
    holes = doc.get("holes") if isinstance(doc, dict) else None
    offsets = np.concatenate(([0], np.cumsum([z.size for z in contours])))
    o, h = _check_layout(path, int(offsets[-1]), offsets, holes)
    return _split_contours(path, np.concatenate(contours), o, h, notes)
