"""``.fdstudio`` project files: readable, diff-able JSON, validated on the way in.

A project stores both shapes as ``[x, y]`` pairs (one per line, floats written with
``repr`` so a save → open round trip is bit-exact), the interpolation settings
(:meth:`MorphSettings.to_dict`), the shape being edited, the frame, the selected
frequency and the view state::

    {
      "format": "fdstudio",
      "version": 1,
      "active": "start",
      "frame": 0,
      "selected_k": 2,
      "settings": {"mode": "cast", "frames": 19, …},
      "view": {"grid": false, …},
      "shapes": {
        "start": [
          [0.0, 1.0],
          …
        ],
        "end": […]
      }
    }

Reading checks everything before anything reaches a Document: size, encoding, JSON
syntax, format name, schema version, every field's type, the shapes through
:func:`fdstudio.core.clean` and the settings through :meth:`MorphSettings.from_dict`.
Any problem raises :class:`ProjectError` with a one-line message for the user.

Saving goes through :class:`PySide6.QtCore.QSaveFile`: the text is streamed into a
temporary file that replaces the old one only when all of it is written (``commit``),
so a crash or a kill mid-save leaves the previous file intact.
"""

from __future__ import annotations

import hashlib
import itertools
import json
import math
import os
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import numpy as np
from PySide6.QtCore import QIODevice, QSaveFile

from fdstudio import core
from fdstudio.core import MorphSettings, SettingsError

from . import limits
from .reading import FileSignature, HugeInt, ReadError, find_huge_int, json_int, read_file_signed

__all__ = [
    "FORMAT",
    "VERSION",
    "SUFFIX",
    "MAX_PROJECT_BYTES",
    "MAX_PROJECT_ARRAYS",
    "SETTING_BOUNDS",
    "VIEW_BOUNDS",
    "ProjectError",
    "state_to_json",
    "state_from_json",
    "load_project",
    "read_project",
    "save_project",
]

FORMAT = "fdstudio"
VERSION = 1
SUFFIX = ".fdstudio"
#: The largest project file read. Two shapes at the vertex limit (2 × 262 144 points,
#: about 45 bytes each) take about 24 MiB.
MAX_PROJECT_BYTES = 64 * 1024 * 1024
#: The most JSON arrays (``[``) a project may hold: one per vertex of two shapes at the
#: vertex limit, and room for the settings and the view state.
MAX_PROJECT_ARRAYS = 2 * core.MAX_POINTS + 10_000

#: The range of every setting and view value that reaches a Qt widget: the widget's own
#: range (tests/io/test_io_project.py checks them against the widgets). A value outside
#: overflows the widget (``nu = 1e30``: OverflowError) or breaks a plot (``ratio =
#: 1e308``: "Cannot set range [nan, nan]"), so it is refused when the project is read.
SETTING_BOUNDS: dict[str, tuple[float, float]] = {
    "frames": (1, 100_000),
    "ratio": (0.05, 100.0),
    "nu": (1, 100_000),
    "phases": (1, 100_000),
    "common_n": (3, core.MAX_POINTS),
}
VIEW_BOUNDS: dict[str, tuple[float, float]] = {
    "fps": (0.5, 120.0),
    "onion": (0, 30),
    "compare_frames": (0, 100_000),
    "filter_preview_nu": (1, core.MAX_POINTS),
    "filter_preview_keep": (1, core.MAX_POINTS),
}
#: Any other number in the view state (plot ranges): finite and at most this in size.
VIEW_MAGNITUDE = core.MAX_COORDINATE

_SHAPES = ("start", "end")
_FIELDS = {"format", "version", "active", "frame", "selected_k", "settings", "view",
           "shapes", "origin"}
_CHUNK = 1 << 20


class ProjectError(ValueError):
    """A project that cannot be read or written; the message is one line for the user.

    Control characters taken from a damaged file (a newline in a key, say) are shown
    escaped, so the message stays one line whatever the file holds.
    """

    def __init__(self, message: str) -> None:
        text = str(message)
        if any(ch < " " for ch in text):
            text = "".join(ch if ch >= " " else repr(ch)[1:-1] for ch in text)
        super().__init__(text)


# -- writing ---------------------------------------------------------------------------
def _points_lines(z: np.ndarray, last: bool) -> Iterator[str]:
    xs = z.real.tolist()
    ys = z.imag.tolist()
    n = len(xs)
    step = 4096
    for i in range(0, n, step):
        j = min(i + step, n)
        body = ",\n".join(f"      [{x!r}, {y!r}]" for x, y in zip(xs[i:j], ys[i:j], strict=True))
        yield body + (",\n" if j < n else "\n")
    yield "    ]\n" if last else "    ],\n"


def _json_chunks(state: dict[str, Any]) -> Iterator[str]:
    """The project text in pieces, so a large save streams instead of building one string."""
    shapes = {}
    for which in _SHAPES:
        try:
            z = core.as_complex(state[which])
        except KeyError:
            raise ProjectError(f"the {which} shape is missing") from None
        except (core.CurveError, TypeError, ValueError) as exc:
            raise ProjectError(f"the {which} shape cannot be saved: {exc}") from None
        if z.ndim != 1 or z.size < 3:
            raise ProjectError(f"the {which} shape needs at least 3 vertices")
        if not np.all(np.isfinite(z)):
            raise ProjectError(f"the {which} shape has coordinates that are not finite")
        shapes[which] = z
    settings = state.get("settings") or MorphSettings()
    if not isinstance(settings, MorphSettings):
        try:
            settings = MorphSettings.from_dict(settings)
        except SettingsError as exc:
            raise ProjectError(f"settings: {exc}") from None
    header: dict[str, Any] = {
        "format": FORMAT,
        "version": VERSION,
        "active": state.get("active", "start"),
        "frame": int(state.get("frame", 0)),
        "selected_k": int(state.get("selected_k", 2)),
        "settings": settings.to_dict(),
        "view": dict(state.get("view") or {}),
    }
    if header["active"] not in _SHAPES:
        raise ProjectError(f"\"active\" must be \"start\" or \"end\", not {header['active']!r}")
    if not 0 <= header["frame"] <= settings.frames:
        raise ProjectError(f"the frame must be from 0 to Q = {settings.frames}")
    ks = core.frequencies(shapes[header["active"]].size)
    if not int(ks.min()) <= header["selected_k"] <= int(ks.max()):
        raise ProjectError(f"the selected frequency must be from {int(ks.min())} to "
                           f"{int(ks.max())}")
    if state.get("origin"):
        header["origin"] = str(state["origin"])
    try:
        text = json.dumps(header, indent=2, ensure_ascii=False, allow_nan=False)
    except (TypeError, ValueError) as exc:
        raise ProjectError(f"the view state cannot be saved as JSON: {exc}") from None
    # the header ends with "\n}": the shapes go last so the settings read first
    yield text[:-2] + ',\n  "shapes": {\n'
    for which in _SHAPES:
        yield f'    "{which}": [\n'
        yield from _points_lines(shapes[which], last=which == _SHAPES[-1])
    yield "  }\n}\n"


def state_to_json(state: dict[str, Any]) -> str:
    """The project text of a document state (:meth:`Document.state`).

    Parameters
    ----------
    state : dict with ``start`` and ``end`` (complex arrays or (N, 2) reals),
        ``settings`` (MorphSettings or its dict), ``active``, ``frame``, ``selected_k``,
        ``view`` and optionally ``origin`` (the file an autosave was made from).

    Returns
    -------
    str
        Indented JSON, one ``[x, y]`` vertex per line.
    """
    return "".join(_json_chunks(state))


def save_project(path: str | os.PathLike[str], state: dict[str, Any]) -> FileSignature:
    """Write a project atomically: the old file is replaced only once all is written.

    Returns
    -------
    FileSignature
        Size, mtime and SHA-256 of the file just written (to notice, at the next save,
        that someone else wrote it meanwhile).

    Raises
    ------
    ProjectError
        The state cannot be saved, or the file cannot be written (the message says why;
        an existing file is then untouched).
    """
    path = os.fspath(path)
    chunks = _json_chunks(state)
    first = next(chunks)  # validates the state before any file is touched
    out = QSaveFile(path)
    if not out.open(QIODevice.OpenModeFlag.WriteOnly):
        raise ProjectError(f"cannot write {Path(path).name}: {out.errorString()}")
    digest = hashlib.sha256()
    try:
        pending = [first]
        size = len(first)
        for piece in chunks:
            pending.append(piece)
            size += len(piece)
            if size >= _CHUNK:
                _write(out, "".join(pending), path, digest)
                pending, size = [], 0
        _write(out, "".join(pending), path, digest)
    except BaseException:
        out.cancelWriting()
        raise
    if not out.commit():
        raise ProjectError(f"cannot write {Path(path).name}: {out.errorString()}")
    try:
        st = os.stat(path)
    except OSError as exc:
        raise ProjectError(f"cannot read {Path(path).name} back: {exc.strerror}") from None
    return FileSignature(st.st_size, st.st_mtime_ns, digest.hexdigest())


def _write(out: QSaveFile, text: str, path: str, digest: Any) -> None:
    data = text.encode("utf-8")
    digest.update(data)
    if data and out.write(data) != len(data):
        raise ProjectError(f"cannot write {Path(path).name}: {out.errorString()}")


# -- reading ---------------------------------------------------------------------------
def _refuse_constant(name: str) -> float:
    raise ProjectError(f"the file contains {name}, which is not a number FD Studio can use")


def _is_int(value: Any) -> bool:
    return isinstance(value, int) and not isinstance(value, bool)


def _shape(value: Any, which: str) -> np.ndarray:
    pairs = f"the {which} shape must be a list of [x, y] pairs of numbers"
    if not isinstance(value, list):
        raise ProjectError(pairs)
    if len(value) > core.MAX_POINTS:
        raise ProjectError(f"the {which} shape has {len(value):,} vertices "
                           f"(the limit is {core.MAX_POINTS:,})")
    if not all(type(p) is list and len(p) == 2 for p in value):
        raise ProjectError(pairs)
    try:
        xy = np.array(value)
    except (OverflowError, ValueError):
        raise ProjectError(pairs) from None
    # numpy turns true/false mixed with numbers into 1/0 silently: look for them
    if (xy.ndim != 2 or xy.dtype.kind not in "if"
            or any(type(v) is bool for v in itertools.chain.from_iterable(value))):
        raise ProjectError(pairs)
    try:
        return core.clean(xy)
    except core.CurveError as exc:
        raise ProjectError(f"the {which} shape: {exc}") from None


def _parse(data: str | bytes) -> Any:
    if isinstance(data, bytes | bytearray | memoryview):
        raw = bytes(data)
        if len(raw) > MAX_PROJECT_BYTES:
            raise ProjectError(f"the file is {len(raw) / 2**20:.0f} MiB; projects are at most "
                               f"{MAX_PROJECT_BYTES // 2**20} MiB")
        if raw.startswith(b"\xef\xbb\xbf"):
            raw = raw[3:]
        try:
            text = raw.decode("utf-8")
        except UnicodeDecodeError as exc:
            raise ProjectError(
                f"not an FD Studio project: the file is not UTF-8 text "
                f"(byte 0x{raw[exc.start]:02x} at offset {exc.start})"
            ) from None
    elif isinstance(data, str):
        if len(data) > MAX_PROJECT_BYTES:
            raise ProjectError(f"projects are at most {MAX_PROJECT_BYTES // 2**20} MiB")
        text = data.removeprefix("\ufeff")
    else:
        raise ProjectError("a project is text or bytes")
    if not text.strip():
        raise ProjectError("the file is empty")
    # every vertex is a JSON array: counted in C before json builds millions of lists
    # (64 MB of "[0,1]" pairs once took 1.3 GB and 13 s before the vertex cap refused it)
    arrays = text.count("[")
    if arrays > MAX_PROJECT_ARRAYS:
        raise ProjectError(f"the file holds {arrays:,} JSON arrays; a project holds at most "
                           f"two shapes of {core.MAX_POINTS:,} vertices")
    huge: list[HugeInt] = []

    def parse_int(digits: str) -> int | HugeInt:
        value = json_int(digits)
        if isinstance(value, HugeInt):
            huge.append(value)
        return value

    try:
        obj = json.loads(text, parse_constant=_refuse_constant, parse_int=parse_int)
    except ProjectError:
        raise
    except json.JSONDecodeError as exc:
        where = f"line {exc.lineno}, column {exc.colno}"
        if exc.pos >= len(text.rstrip()) - 1:
            raise ProjectError(f"the file is truncated or damaged (JSON ends early at {where})"
                               ) from None
        raise ProjectError(f"the file is damaged: {exc.msg} at {where}") from None
    except RecursionError:
        raise ProjectError("the file is damaged: JSON nested too deeply") from None
    except ValueError as exc:
        raise ProjectError(f"the file is damaged: {exc}") from None
    if huge:  # walked only when there is one to find: a project is large
        where, value = find_huge_int(obj) or ("a field", huge[0])
        raise ProjectError(f"{where}: a whole number of {value.digits:,} digits is far too "
                           f"large")
    return obj


def _check_finite(value: Any, where: str) -> None:
    """Refuse 1e999-style numbers (JSON reads them as infinity) outside the shapes."""
    if isinstance(value, float) and not math.isfinite(value):
        raise ProjectError(f"{where}: a number is too large")
    if isinstance(value, dict):
        for v in value.values():
            _check_finite(v, where)
    elif isinstance(value, list):
        for v in value:
            _check_finite(v, where)


def _number_in(value: Any, lo: float, hi: float, where: str) -> None:
    if isinstance(value, bool) or not isinstance(value, int | float):
        return  # the type is the settings' or the pane's business
    if not lo <= value <= hi:
        shown = f"{value:.6g}" if isinstance(value, float) else f"{value:,}"
        raise ProjectError(f"{where} = {shown} is out of range (from {lo:g} to {hi:g})")


def _check_setting_bounds(raw: dict[str, Any]) -> None:
    for key, (lo, hi) in SETTING_BOUNDS.items():
        value = raw.get(key)
        if key == "phases" and isinstance(value, list):
            for i, v in enumerate(value):
                _number_in(v, lo, hi, f"settings: phases[{i}]")
        elif value is not None:
            _number_in(value, lo, hi, f"settings: {key}")


def _check_view_bounds(view: dict[str, Any]) -> None:
    for key, (lo, hi) in VIEW_BOUNDS.items():
        if view.get(key) is not None:
            _number_in(view[key], lo, hi, f"the view state: {key}")
    stack = [(str(k), v) for k, v in reversed(view.items())]
    while stack:  # depth first, in the file's order
        where, v = stack.pop()
        if isinstance(v, float | int) and not isinstance(v, bool) and abs(v) > VIEW_MAGNITUDE:
            raise ProjectError(f"the view state: {where} holds {v:.3g}, beyond ±"
                               f"{VIEW_MAGNITUDE:.0e}")
        if isinstance(v, list):
            stack.extend((f"{where}[{i}]", x) for i, x in reversed(list(enumerate(v))))
        elif isinstance(v, dict):
            stack.extend((f"{where}.{k}", x) for k, x in reversed(v.items()))


def state_from_json(data: str | bytes) -> dict[str, Any]:
    """Parse and validate a project; nothing is trusted.

    Returns
    -------
    dict
        ``start``, ``end`` (complex arrays, cleaned), ``settings`` (MorphSettings),
        ``active``, ``frame``, ``selected_k``, ``view`` and ``origin`` (``""`` unless
        the file is an autosave) — what :meth:`Document.load_state` takes.

    Raises
    ------
    ProjectError
        With a one-line message naming the first problem found.
    """
    obj = _parse(data)
    if not isinstance(obj, dict):
        raise ProjectError("not an FD Studio project (the file is not a JSON object)")
    fmt = obj.get("format")
    if fmt != FORMAT:
        if fmt is None:
            raise ProjectError("not an FD Studio project (no \"format\" field)")
        raise ProjectError(f"not an FD Studio project (format {str(fmt)[:40]!r}, "
                           f"expected {FORMAT!r})")
    version = obj.get("version")
    if not _is_int(version) or version < 1:
        raise ProjectError(f"the schema version must be a whole number >= 1, "
                           f"not {str(version)[:20]!r}")
    if version > VERSION:
        raise ProjectError(f"made by a newer FD Studio (schema v{version}); this version "
                           f"reads schema v{VERSION} — update FD Studio to open it")
    unknown = set(obj) - _FIELDS
    if unknown:
        names = ", ".join(sorted(str(u)[:30] for u in unknown)[:5])
        raise ProjectError(f"unknown field(s) in the project: {names}")

    shapes = obj.get("shapes")
    if not isinstance(shapes, dict):
        raise ProjectError("the project has no \"shapes\" object")
    extra = set(shapes) - set(_SHAPES)
    if extra:
        raise ProjectError(f"unknown shape(s): {', '.join(sorted(extra))[:60]}")
    for which in _SHAPES:
        if which not in shapes:
            raise ProjectError(f"the {which} shape is missing")
    start = _shape(shapes["start"], "start")
    end = _shape(shapes["end"], "end")

    raw_settings = obj.get("settings", {})
    if not isinstance(raw_settings, dict):
        raise ProjectError("settings: must be an object")
    _check_finite(raw_settings, "settings")
    _check_setting_bounds(raw_settings)
    try:
        settings = MorphSettings.from_dict(raw_settings)
    except (SettingsError, TypeError, ValueError, KeyError, AttributeError) as exc:
        raise ProjectError(f"settings: {exc}") from None
    # the frames the document will allocate: refused here, before anything is built
    n = settings.common_n or max(start.size, end.size)
    problem = limits.frame_budget_problem(settings.frames, n)
    if problem:
        fields = "frames and common_n" if settings.common_n else "frames (and the shapes' N)"
        raise ProjectError(f"settings: {fields}: {problem}")

    active = obj.get("active", "start")
    if active not in _SHAPES:
        raise ProjectError(f"\"active\" must be \"start\" or \"end\", not {str(active)[:20]!r}")
    frame = obj.get("frame", 0)
    if not _is_int(frame) or not 0 <= frame <= settings.frames:
        raise ProjectError(f"the frame must be a whole number from 0 to Q = {settings.frames}")
    selected_k = obj.get("selected_k", 2)
    ks = core.frequencies(start.size if active == "start" else end.size)
    if not _is_int(selected_k) or not int(ks.min()) <= selected_k <= int(ks.max()):
        raise ProjectError(f"the selected frequency must be a whole number from "
                           f"{int(ks.min())} to {int(ks.max())}")
    view = obj.get("view", {})
    if not isinstance(view, dict):
        raise ProjectError("the view state must be an object")
    _check_finite(view, "the view state")
    _check_view_bounds(view)
    origin = obj.get("origin", "")
    if not isinstance(origin, str):
        raise ProjectError("\"origin\" must be a file path")
    return {
        "start": start,
        "end": end,
        "settings": settings,
        "active": active,
        "frame": frame,
        "selected_k": selected_k,
        "view": view,
        "origin": origin,
    }


def load_project(path: str | os.PathLike[str]) -> dict[str, Any]:
    """Read and validate a project file (see :func:`state_from_json`).

    Raises
    ------
    ProjectError
        The file cannot be read or is not a valid project.
    """
    return read_project(path)[0]


def read_project(path: str | os.PathLike[str]) -> tuple[dict[str, Any], FileSignature]:
    """:func:`load_project`, with the :class:`~fdstudio.io.reading.FileSignature` of the
    bytes read (the window compares it before saving, to notice a lost update).

    The file goes through :func:`fdstudio.io.reading.read_file`: a FIFO, a device or a
    socket is refused before it is opened (nothing blocks), and so is a file past
    :data:`MAX_PROJECT_BYTES`.

    Raises
    ------
    ProjectError
    """
    p = Path(path)
    try:
        data, signature = read_file_signed(p, MAX_PROJECT_BYTES)
    except ReadError as exc:
        if exc.kind == "folder":
            raise ProjectError(f"{p.name} is a folder, not a project file") from None
        if exc.kind == "too-large":
            raise ProjectError(f"{p.name}: {exc.problem}; projects are at most "
                               f"{MAX_PROJECT_BYTES // 2**20} MiB") from None
        raise ProjectError(f"cannot read {p.name}: {exc.problem}") from None
    try:
        return state_from_json(data), signature
    except ProjectError as exc:
        raise ProjectError(f"{p.name}: {exc}") from None
