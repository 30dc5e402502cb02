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

Writing
-------
The frame-sequence writers (``write_frames_npz/csv/json``) live in
:mod:`fdstudio.io.vertex_data`; they are re-exported here for existing callers.
"""

from __future__ import annotations

import io
import json
import math
import os
import re
import zipfile
from pathlib import Path
from typing import Any, NamedTuple

import numpy as np

from fdstudio.core import MAX_POINTS, CurveError, clean

from .reading import HugeInt, json_int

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
    "Contours",
    "MAX_CONTOURS",
    "write_frames_npz",
    "write_frames_csv",
    "write_frames_json",
]

#: Largest points or frames file read (bytes): 64 MiB. A CSV of MAX_POINTS vertices
#: with full-precision coordinates is about 11 MiB.
MAX_FILE_BYTES = 64 * 1024 * 1024

#: Largest total size the arrays of an ``.npz`` may unpack to (a compressed archive
#: under 64 MiB could otherwise expand to gigabytes).
MAX_NPZ_UNPACKED = 256 * 1024 * 1024

#: Most members an ``.npz`` may have (ours have frames, descriptors, k and meta).
MAX_NPZ_MEMBERS = 64

#: Longest line of a CSV or whitespace-separated file: a row of a few numbers (or a
#: header) is far shorter.
MAX_LINE_CHARS = 4096

#: Most JSON arrays (``[``, one per point) a points or frames JSON file may hold: about
#: four shapes at the vertex limit; past it, json.loads alone would take gigabytes.
MAX_JSON_ARRAYS = 4 * MAX_POINTS + 10_000

#: Most contours a points file may hold (a compound shape's contours, issue 12).
MAX_CONTOURS = 10_000

#: A line holding something other than blanks and a comment.
_CONTENT_LINE = re.compile(r"^[ \t\r\f\v]*[^#\s][^\n]*", re.MULTILINE)

PathLike = str | os.PathLike[str]


class InputError(ValueError):
    """A file or shape spec that cannot be used; ``str(error)`` is one line for the user."""

    def __init__(self, message: str) -> None:
        super().__init__(" ".join(str(message).split()))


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


def _fail(path: PathLike, problem: str) -> InputError:
    return InputError(f"{path}: {problem}")


# -- reading -----------------------------------------------------------------------


def _read_bytes(path: PathLike, limit: int | None = None) -> bytes:
    """The file's bytes through the one capped reader (regular files only, see
    :mod:`fdstudio.io.reading`): a FIFO or a device is refused before it is opened."""
    from .reading import ReadError, read_file

    try:
        return read_file(path, MAX_FILE_BYTES if limit is None else limit)
    except ReadError as exc:
        raise _fail(path, exc.problem) from None


def _read_text(path: PathLike) -> str:
    data = _read_bytes(path)
    try:
        return data.decode("utf-8-sig")
    except UnicodeDecodeError as exc:
        raise _fail(path, f"is not UTF-8 text (invalid byte at offset {exc.start})") from None


def _finish(path: PathLike, points: Any) -> np.ndarray:
    try:
        return clean(points)
    except CurveError as exc:
        raise _fail(path, str(exc)) from None


def _no_fragment(path: PathLike, fragment: str | None) -> None:
    if fragment is not None:
        raise _fail(path, f"this kind of file holds one shape; '#{fragment}' is not understood")


def _frame_index(path: PathLike, fragment: str | None, count: int) -> int:
    if fragment is None or fragment == "":
        return 0
    try:
        q = int(fragment)
    except ValueError:
        raise _fail(path, f"'#{fragment}' is not a frame number") from None
    if not -count <= q < count:
        raise _fail(path, f"frame {q} does not exist (the file has frames 0 to {count - 1})")
    return q % count


def _split(line: str) -> list[str]:
    if "," in line:
        return [f.strip() for f in line.split(",")]
    return line.split()


def _number(path: PathLike, lineno: int, text: str) -> float:
    try:
        v = float(text)
    except ValueError:
        shown = text if len(text) <= 20 else text[:20] + "…"
        raise _fail(path, f"line {lineno}: {shown!r} is not a number") from None
    if not np.isfinite(v):
        raise _fail(path, f"line {lineno}: coordinate {text!r} is not finite")
    return v


def _is_number(text: str) -> bool:
    try:
        float(text)
    except ValueError:
        return False
    return True


class _Table:
    """The header (or None) and a fresh iterator of data rows of a CSV/whitespace file.

    Rows are produced lazily as ``(line number, fields)``, so a large file is never
    held as millions of small lists.
    """

    def __init__(self, path: PathLike) -> None:
        self.path = path
        self.text = _read_text(path)
        self.header: list[str] | None = None
        self._skip = 0  # line number of the header, if any
        for lineno, fields in self._lines():
            numeric = [_is_number(f) for f in fields]
            if not any(numeric):  # a header names columns; a data line with a typo is an error
                self.header = [f.strip().strip("\"'").lower() for f in fields]
                self._skip = lineno
            break

    def _lines(self):
        # Lines with content are found by one regular expression over the text (blank
        # and comment-only lines are skipped in C: 64 MB of them took 20 s line by line),
        # without copying the file; a line longer than any row of numbers is refused
        # before it is split (a 63 MB line of commas once became 63 million strings).
        text = self.text
        lineno, last = 1, 0
        for m in _CONTENT_LINE.finditer(text):
            start = m.start()
            lineno += text.count("\n", last, start)
            last = start
            if m.end() - start > MAX_LINE_CHARS:
                raise _fail(self.path, f"line {lineno} is {m.end() - start:,} characters long "
                                       f"(the limit is {MAX_LINE_CHARS:,})")
            line = m.group().split("#", 1)[0].strip()
            if line:
                yield lineno, _split(line)

    def rows(self):
        for lineno, fields in self._lines():
            if lineno > self._skip:
                yield lineno, fields

    def column(self, name: str) -> int | None:
        return self.header.index(name) if self.header and name in self.header else None


def _field(path: PathLike, lineno: int, fields: list[str], col: int) -> float:
    if col >= len(fields):
        raise _fail(path, f"line {lineno}: expected at least {col + 1} columns, got {len(fields)}")
    return _number(path, lineno, fields[col])


def read_csv_points(
    path: PathLike, fragment: str | None = None, n: int | None = None
) -> np.ndarray:
    """One polygon from a CSV or whitespace-separated file (see the module docstring).

    Parameters
    ----------
    path : the file.
    fragment : for a frames file (columns ``frame, vertex, x, y``), the frame number
        (negative counts from the end); default the first frame.
    n : unused (the loader interface passes it; :func:`~fdstudio.io.load_shape`
        resamples).

    Returns
    -------
    complex array (N,), cleaned.

    Raises
    ------
    InputError
    """
    table = _Table(path)
    if table.column("contour") is not None:  # a compound export: its largest contour
        return _largest(path, _csv_compound(path, fragment, None))
    xcol, ycol = 0, 1
    if table.header is not None:
        if "x" in table.header and "y" in table.header:
            xcol, ycol = table.header.index("x"), table.header.index("y")
        elif len(table.header) < 2:
            raise _fail(path, "the header names fewer than two columns")
    fcol = table.column("frame")
    want: int | None = None
    if fcol is None:
        _no_fragment(path, fragment)
    else:
        ids: set[int] = set()
        for lineno, fields in table.rows():
            ids.add(int(_field(path, lineno, fields, fcol)))
        order = sorted(ids)
        if order:
            want = order[_frame_index(path, fragment, len(order))]
    xs: list[float] = []
    ys: list[float] = []
    for lineno, fields in table.rows():
        if (want is not None and fcol is not None
                and int(_field(path, lineno, fields, fcol)) != want):
            continue
        if len(xs) >= MAX_POINTS:
            raise _fail(path, f"too many points: more than {MAX_POINTS:,} (the limit)")
        xs.append(_field(path, lineno, fields, xcol))
        ys.append(_field(path, lineno, fields, ycol))
    if not xs:
        raise _fail(path, "no points found")
    return _finish(path, np.column_stack((xs, ys)))


def _array_points(path: PathLike, arr: np.ndarray) -> np.ndarray:
    if arr.dtype.fields is not None or arr.dtype.kind not in "iufc":
        raise _fail(path, f"holds {arr.dtype} values, not numbers")
    if arr.dtype.kind == "c":
        if arr.ndim != 1:
            raise _fail(path, f"a complex array must have shape (N,), got {arr.shape}")
    elif arr.ndim != 2 or arr.shape[1] != 2:
        raise _fail(path, f"expected a complex (N,) or real (N, 2) array, got shape {arr.shape}")
    if arr.shape[0] > MAX_POINTS:
        raise _fail(path, f"too many points: {arr.shape[0]:,} (the limit is {MAX_POINTS:,})")
    return _finish(path, arr)


def _npy_header(path: PathLike, data: bytes) -> tuple[tuple[int, ...], np.dtype]:
    """Shape and dtype from an .npy header, without allocating the data."""
    fmt = np.lib.format
    try:
        with io.BytesIO(data) as fh:
            magic = fh.read(6)
            if magic.startswith(b"PK"):
                raise _fail(path, "is an .npz archive, not a .npy array")
            if magic != b"\x93NUMPY":
                raise _fail(path, "is not a valid .npy file (no NumPy header)")
            fh.seek(0)
            version = fmt.read_magic(fh)
            if version == (1, 0):
                shape, _, dtype = fmt.read_array_header_1_0(fh)
            elif version == (2, 0):
                shape, _, dtype = fmt.read_array_header_2_0(fh)
            else:
                raise _fail(path, f"is a .npy file of version {version}, not 1.0 or 2.0")
    except InputError:
        raise
    except OSError as exc:
        raise _fail(path, f"cannot read it ({exc.strerror or exc})") from None
    except Exception as exc:  # a damaged header: ValueError, SyntaxError, TokenError …
        raise _fail(path, f"is not a valid .npy file ({type(exc).__name__}: {exc})") from None
    return tuple(int(d) for d in shape), np.dtype(dtype)


def read_npy_points(
    path: PathLike, fragment: str | None = None, n: int | None = None
) -> np.ndarray:
    """One polygon from a ``.npy`` array: complex (N,) or real (N, 2), no pickles.

    ``fragment`` must be None (one shape a file); ``n`` is unused (loader interface).

    Raises
    ------
    InputError
    """
    _no_fragment(path, fragment)
    data = _read_bytes(path)
    shape, dtype = _npy_header(path, data)
    if dtype.hasobject:
        raise _fail(path, "holds Python objects, which are refused (plain numbers only)")
    if dtype.fields is not None or dtype.kind not in "iufc":
        raise _fail(path, f"holds {dtype} values, not numbers")
    count = math.prod(shape)
    if count > 2 * MAX_POINTS:  # refused before any data is read or allocated
        raise _fail(path, f"too many values: shape {shape} (the limit is {MAX_POINTS:,} points)")
    try:
        arr = np.load(io.BytesIO(data), allow_pickle=False)
    except Exception as exc:  # ValueError, EOFError, OSError, SyntaxError from the header …
        raise _fail(path, f"is not a valid .npy file ({type(exc).__name__}: {exc})") from None
    if not isinstance(arr, np.ndarray):  # an .npz archive under a .npy name
        arr.close()
        raise _fail(path, "is an .npz archive, not a .npy array")
    return _array_points(path, arr)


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


def _load_npz(path: PathLike) -> dict[str, np.ndarray]:
    data = _read_bytes(path)
    # an FD Studio .npz has four members; zipfile would build an object for each of a
    # hostile archive's hundreds of thousands (200,000 empty members: 300 MB, 3.5 s)
    members = data.count(b"PK\x01\x02")  # central-directory entries, counted in C
    if members > MAX_NPZ_MEMBERS:
        raise _fail(path, f"is an archive of {members:,} members; an .npz frames file has "
                          f"at most {MAX_NPZ_MEMBERS}")
    try:
        with zipfile.ZipFile(io.BytesIO(data)) as zf:
            unpacked = sum(info.file_size for info in zf.infolist())
    except (zipfile.BadZipFile, OSError, EOFError) as exc:
        raise _fail(path, f"is not a valid .npz file ({exc})") from None
    if unpacked > MAX_NPZ_UNPACKED:
        raise _fail(
            path,
            f"unpacks to {unpacked / 2**20:.0f} MiB; the limit is "
            f"{MAX_NPZ_UNPACKED / 2**20:.0f} MiB",
        )
    try:
        with np.load(io.BytesIO(data), allow_pickle=False) as z:
            if not hasattr(z, "files"):
                raise _fail(path, "is a .npy array, not an .npz archive")
            if "frames" not in z.files:
                raise _fail(path, "has no 'frames' array (not an FD Studio export)")
            out = {"frames": z["frames"]}
            for extra in ("descriptors", "offsets", "holes"):
                if extra in z.files:
                    out[extra] = z[extra]
            return out
    except InputError:
        raise
    except ValueError as exc:
        if "pickle" in str(exc).lower() or "object" in str(exc).lower():
            raise _fail(
                path, "holds Python objects, which are refused (plain numbers only)"
            ) from None
        raise _fail(path, f"is not a valid .npz file ({exc})") from None
    except Exception as exc:  # zipfile.BadZipFile, EOFError, OSError, KeyError …
        raise _fail(path, f"is not a valid .npz file ({type(exc).__name__}: {exc})") from None


def read_npz_points(
    path: PathLike, fragment: str | None = None, n: int | None = None
) -> np.ndarray:
    """One frame (``#INDEX``, default 0) of an ``.npz`` frames file.

    ``fragment`` is the frame number; ``n`` is unused (loader interface).

    Raises
    ------
    InputError
    """
    arrays = _load_npz(path)
    if np.size(arrays.get("offsets", ())) > 2:  # a compound export: its largest contour
        return _largest(path, _npz_compound(path, fragment, None))
    return _array_points(path, _npz_frame(path, fragment, arrays))


def _npz_frame(path: PathLike, fragment: str | None, arrays) -> np.ndarray:
    """The frame ``fragment`` picks (FILE.npz#FRAME) of an export's (Q+1, N) complex
    ``frames``."""
    frames = arrays["frames"]
    if frames.ndim != 2 or frames.shape[0] < 1:
        raise _fail(path, f"'frames' must have shape (Q+1, N), got {frames.shape}")
    row = frames[_frame_index(path, fragment, frames.shape[0])]
    if not np.iscomplexobj(row):
        raise _fail(path, "'frames' must be complex")
    return row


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


# -- compound shapes (issue 12): every contour of a points file --------------------------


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


def _split_contours(path: PathLike, row: np.ndarray, offsets: np.ndarray,
                    holes: list[bool] | None, notes: list[str] | None) -> Contours:
    """Contour j of a frame row; those shrunk to a point (an unmatched contour at the end
    of a morph) are left out with a note."""
    contours, kept = [], []
    for j in range(offsets.size - 1):
        z = np.asarray(row[offsets[j]:offsets[j + 1]], dtype=complex)
        if not np.all(np.isfinite(z)):
            raise _fail(path, f"contour {j} has coordinates that are not finite")
        if np.ptp(z.real) == 0 and np.ptp(z.imag) == 0:
            if notes is not None:
                notes.append(f"{path}: contour {j} is a single point in this frame; left out")
            continue
        contours.append(z)
        kept.append(j)
    if not contours:
        raise _fail(path, "every contour is a single point in this frame")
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


def _csv_compound(path: PathLike, fragment: str | None, notes: list[str] | None) -> Contours:
    table = _Table(path)
    ccol = table.column("contour")
    if ccol is None:
        return _one_contour(path, read_csv_points(path, fragment))
    xcol, ycol = table.column("x"), table.column("y")
    if xcol is None or ycol is None:
        raise _fail(path, "a file with a 'contour' column needs columns named x and y")
    fcol, vcol = table.column("frame"), table.column("vertex")
    want: int | None = None
    if fcol is None:
        _no_fragment(path, fragment)
    else:
        ids = sorted({int(_field(path, ln, f, fcol)) for ln, f in table.rows()})
        if ids:
            want = ids[_frame_index(path, fragment, len(ids))]
    groups: dict[int, list[tuple[float, float, float]]] = {}
    count = 0
    for lineno, fields in table.rows():
        if (want is not None and fcol is not None
                and int(_field(path, lineno, fields, fcol)) != want):
            continue
        count += 1
        if count > MAX_POINTS:
            raise _fail(path, f"too many points: more than {MAX_POINTS:,} (the limit)")
        c = _field(path, lineno, fields, ccol)
        if c != int(c) or c < 0:
            raise _fail(path, f"line {lineno}: the contour number must be a whole number >= 0")
        if int(c) not in groups and len(groups) >= MAX_CONTOURS:
            raise _fail(path, f"too many contours (more than {MAX_CONTOURS:,})")
        v = _field(path, lineno, fields, vcol) if vcol is not None else float(count)
        groups.setdefault(int(c), []).append(
            (v, _field(path, lineno, fields, xcol), _field(path, lineno, fields, ycol)))
    if not groups:
        raise _fail(path, "no points found")
    contours = []
    for c in sorted(groups):
        rows = np.asarray(sorted(groups[c], key=lambda r: r[0]))  # vertex order
        contours.append(rows[:, 1] + 1j * rows[:, 2])
    offsets = np.concatenate(([0], np.cumsum([z.size for z in contours])))
    return _split_contours(path, np.concatenate(contours), offsets, None, notes)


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
    if len(items) > MAX_CONTOURS:
        raise _fail(path, f"too many contours: {len(items):,} (the limit is {MAX_CONTOURS:,})")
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


def _npz_compound(path: PathLike, fragment: str | None, notes: list[str] | None) -> Contours:
    arrays = _load_npz(path)
    row = _npz_frame(path, fragment, arrays)
    if "offsets" not in arrays:
        return _one_contour(path, _array_points(path, row))
    if row.size > MAX_POINTS:
        raise _fail(path, f"too many points: {row.size:,} (the limit is {MAX_POINTS:,})")
    o, h = _check_layout(path, row.size, arrays["offsets"], arrays.get("holes"))
    return _split_contours(path, row, o, h, notes)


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
