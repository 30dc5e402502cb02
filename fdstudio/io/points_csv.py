"""Points from a CSV or whitespace-separated file (``.csv``, ``.txt``).

Two columns x, y; separated by commas or by whitespace; an optional header line (columns
named ``x`` and ``y`` are used wherever they are, otherwise the first two); ``#`` starts a
comment. A frames file (columns ``frame, vertex, x, y``) gives frame 0, or the frame named
by ``#INDEX``; a ``contour`` column makes it a compound shape (:func:`_csv_compound`).
"""

from __future__ import annotations

import re

import numpy as np

from fdstudio.core import MAX_POINTS

# MAX_CONTOURS is read from its module, so lowering it there (a test) lowers it for
# every reader
from . import points_layout as layout
from .points_common import PathLike, _fail, _finish, _frame_index, _no_fragment, _read_text
from .points_layout import Contours, _largest, _one_contour, _split_contours

__all__ = ["MAX_LINE_CHARS", "read_csv_points"]

#: Longest line of a CSV or whitespace-separated file: a row of a few numbers (or a
#: header) is far shorter.
MAX_LINE_CHARS = 4096

#: A line holding something other than blanks and a comment.
_CONTENT_LINE = re.compile(r"^[ \t\r\f\v]*[^#\s][^\n]*", re.MULTILINE)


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
        if int(c) not in groups and len(groups) >= layout.MAX_CONTOURS:
            raise _fail(path, f"too many contours (more than {layout.MAX_CONTOURS:,})")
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
    return _split_contours(path, np.concatenate(contours), offsets, None, notes,
                           sorted(groups))
