"""Points in, frames out: plain-data readers and writers (.csv, .npy, .json, .npz).

Reading
-------
:func:`read_points` takes one closed polygon from

- ``.csv`` — two columns x, y; separated by commas or by whitespace; an optional
  header line (columns named ``x`` and ``y`` are used wherever they are, otherwise
  the first two); ``#`` starts a comment. A frames file written by
  :func:`write_frames_csv` (columns ``frame, vertex, x, y``) gives frame 0, or the
  frame named by ``#INDEX`` after the file name (see :mod:`fdstudio.io.shapes`).
- ``.npy`` — a complex array (N,) or a real array (N, 2); read with
  ``allow_pickle=False``, so object arrays are refused and nothing is executed.
- ``.json`` — a list of ``[x, y]`` pairs, or ``{"points": [[x, y], …]}``, or a frames
  file written by :func:`write_frames_json` (``{"frames": …}``, frame 0 or ``#INDEX``).
- ``.npz`` — a frames file written by :func:`write_frames_npz` (frame 0 or ``#INDEX``).

Every problem is one :class:`InputError` whose message is a single line naming the
file and the problem: missing file, not UTF-8, malformed, wrong shape, NaN or
infinity, fewer than 3 distinct points, more than :data:`fdstudio.core.MAX_POINTS`
points. Caps: a file larger than :data:`MAX_FILE_BYTES` (64 MiB) is refused before
it is parsed, and an ``.npz`` whose arrays unpack to more than
:data:`MAX_NPZ_UNPACKED` (256 MiB) before it is unpacked. Points go through
:func:`fdstudio.core.clean` (closing vertex and consecutive duplicates dropped).

The readers live in one module per format, under what they share: ``points_csv``,
``points_npy``, ``points_json`` and ``points_npz``, over ``points_layout`` (the compound
layout: offsets, holes, :class:`Contours`) and ``points_common`` (the file cap, the
error, reading). This module dispatches by extension and reads whole frames files; it
re-exports the names of those modules that callers have always imported from here. A cap
is changed (in a test) where it is defined: ``points_npz.MAX_NPZ_UNPACKED``,
``points_layout.MAX_CONTOURS``.

Writing
-------
The frame-sequence writers (``write_frames_npz/csv/json``) live in
:mod:`fdstudio.io.vertex_data`; they are re-exported here for existing callers.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

# the readers, one module per format; their names are re-exported from here
from .points_common import MAX_FILE_BYTES, InputError, PathLike, _fail, _read_bytes, read_once
from .points_csv import MAX_LINE_CHARS, _csv_compound, _field, _Table, read_csv_points
from .points_json import MAX_JSON_ARRAYS, _json_compound, _json_pairs, _load_json, read_json_points
from .points_layout import MAX_CONTOURS, Contours, _one_contour
from .points_npy import read_npy_points
from .points_npz import (
    MAX_NPZ_MEMBERS,
    MAX_NPZ_UNPACKED,
    _load_npz,
    _npz_compound,
    read_npz_points,
)

# the writers moved to vertex_data; re-exported so `points.write_frames_*` keeps working
from .vertex_data import write_frames_csv, write_frames_json, write_frames_npz

__all__ = [
    "MAX_FILE_BYTES",
    "MAX_NPZ_UNPACKED",
    "MAX_LINE_CHARS",
    "MAX_JSON_ARRAYS",
    "MAX_NPZ_MEMBERS",
    "InputError",
    "read_points",
    "read_csv_points",
    "read_npy_points",
    "read_json_points",
    "read_npz_points",
    "read_frames",
    "read_compound_points",
    "read_points_source",
    "Contours",
    "MAX_CONTOURS",
    "write_frames_npz",
    "write_frames_csv",
    "write_frames_json",
]


def read_frames(path: PathLike) -> np.ndarray:
    """Every frame of a frames file (.npz, .json or .csv), complex (Q+1, N), as written.

    Frames are returned as stored, not cleaned.

    Raises
    ------
    InputError
    """
    ext = Path(path).suffix.lower()
    if ext == ".npz":
        frames = _load_npz(path)["frames"]
        if frames.ndim != 2:
            raise _fail(path, f"'frames' must have shape (Q+1, N), got {frames.shape}")
        return np.asarray(frames, dtype=complex)
    if ext == ".json":
        doc = _load_json(path)
        if not isinstance(doc, dict) or not isinstance(doc.get("frames"), list):
            raise _fail(path, 'has no "frames" list (not an FD Studio export)')
        rows = [_json_pairs(path, f, f"frames[{q}]") for q, f in enumerate(doc["frames"])]
        if not rows or len({r.shape for r in rows}) != 1:
            raise _fail(path, "frames must all have the same number of vertices")
        a = np.stack(rows)
        return a[..., 0] + 1j * a[..., 1]
    if ext == ".csv":
        table = _Table(path)
        found = [table.column(c) for c in ("frame", "vertex", "x", "y")]
        cols = [c for c in found if c is not None]
        if len(cols) != len(found):
            raise _fail(path, "expected the header frame,vertex,x,y")
        ccol = table.column("contour")
        data = [[_field(path, ln, f, c) for c in cols] for ln, f in table.rows()]
        if not data:
            raise _fail(path, "no frames found")
        arr = np.asarray(data)
        if ccol is not None:  # vertex counts within its contour: make it the column
            cn = np.asarray([_field(path, ln, f, ccol) for ln, f in table.rows()], np.int64)
            v = arr[:, 1].astype(np.int64)
            if cn.min() < 0 or v.min() < 0:
                raise _fail(path, "frame, contour and vertex numbers do not form a full table")
            sizes = np.zeros(int(cn.max()) + 1, np.int64)
            np.maximum.at(sizes, cn, v + 1)
            start = np.concatenate(([0], np.cumsum(sizes)[:-1]))
            arr[:, 1] = start[cn] + v
        q = arr[:, 0].astype(np.int64)
        v = arr[:, 1].astype(np.int64)
        nq, nv = int(q.max()) + 1, int(v.max()) + 1
        if q.min() < 0 or v.min() < 0 or nq * nv != len(arr):
            raise _fail(path, "frame and vertex numbers do not form a full table")
        out = np.full((nq, nv), np.nan + 0j)
        out[q, v] = arr[:, 2] + 1j * arr[:, 3]
        if np.isnan(out.real).any():
            raise _fail(path, "frame and vertex numbers do not form a full table")
        return out
    raise _fail(path, f"unknown frames file type {ext or '(none)'!r}; use .npz, .json or .csv")


def read_compound_points(path: PathLike, fragment: str | None = None,
                         notes: list[str] | None = None) -> Contours:
    """Every contour of a points or frames file (the layout the exporters write).

    - ``.csv``/``.txt`` with a ``contour`` column (and ``x``, ``y``; optionally ``frame``,
      picked by ``#INDEX``, and ``vertex``, the order within a contour): one contour per
      contour number, in increasing order; holes by nesting;
    - ``.npz`` with ``offsets`` (C + 1 ints: contour j is ``frames[q,
      offsets[j]:offsets[j+1]]``) and ``holes`` (C bools); frame ``#INDEX`` (default 0);
    - ``.json``: a frames file with ``offsets``/``holes``, or a list per contour —
      ``[[[x, y], …], [[x, y], …]]`` or ``{"contours": [...], "holes": [...]}`` (holes
      optional: by nesting).

    A file without a layout is one contour, as :func:`read_points` reads it. In a frames
    file a contour shrunk to a single point (unmatched, at the end of a morph) is left out
    with a note. Every cap of the single readers applies (bytes, points in all, lines,
    JSON arrays, ``.npz`` members and unpacked size), and at most :data:`MAX_CONTOURS`.

    Returns
    -------
    :class:`Contours` (``imported`` False: vertices and coordinates are kept).

    Raises
    ------
    InputError
    """
    ext = Path(path).suffix.lower()
    if ext in (".csv", ".txt"):
        return _csv_compound(path, fragment, notes)
    if ext == ".json":
        return _json_compound(path, fragment, notes)
    if ext == ".npz":
        return _npz_compound(path, fragment, notes)
    return _one_contour(path, read_points(path, fragment))


def read_points(
    path: PathLike, fragment: str | None = None, n: int | None = None
) -> np.ndarray:
    """One polygon from a ``.csv``, ``.npy``, ``.json`` or ``.npz`` file, by extension.

    Parameters
    ----------
    path : the file.
    fragment : the text after ``#`` in ``file.ext#INDEX`` (frames files only).
    n : ignored (the points are returned as stored; the loader interface passes it).

    Returns
    -------
    complex array (N,), cleaned (:func:`fdstudio.core.clean`), 3 <= N <= MAX_POINTS.

    Raises
    ------
    InputError
        One line naming the file and the problem.
    """
    readers = {
        ".csv": read_csv_points,
        ".txt": read_csv_points,
        ".npy": read_npy_points,
        ".json": read_json_points,
        ".npz": read_npz_points,
    }
    ext = Path(path).suffix.lower()
    if ext not in readers:
        known = ", ".join(readers)
        raise _fail(path, f"unknown points file type {ext or '(none)'!r}; use {known}")
    return readers[ext](path, fragment)


def read_points_source(path: PathLike, fragment: str | None = None, cancel: object = None):
    """The :mod:`fdstudio.io.registry` reader of points files: the file is read once
    (every cap and refusal of :func:`read_points`), then its one outline
    (:func:`read_points`) and, but for ``.npy``, its contours
    (:func:`read_compound_points`) are parsed from those bytes."""
    from .registry import ShapeSource

    data = _read_bytes(path)

    def outline(_n: int | None) -> np.ndarray:
        with read_once(path, data):
            return read_points(path, fragment)

    def contours(notes: list[str]) -> Contours:
        with read_once(path, data):
            return read_compound_points(path, fragment, notes)

    compound = Path(path).suffix.lower() in (".csv", ".txt", ".json", ".npz")
    return ShapeSource(str(path), outline, contours if compound else None)
