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

Version 2 (issue 13) holds an animation: keys, each a compound shape at a frame number,
and one record per segment (the settings, the contour pairs and the pins the user fixed),
with the loop flag and the key being edited::

    {
      "format": "fdstudio",
      "version": 2,
      "current_key": 1, "active": "start", "frame": 20, "selected_k": 2,
      "loop": true,
      "view": {…},
      "segments": [
        {"settings": {"mode": "linear", "frames": 12, …}, "pairs": [[0, 0], [null, 1]],
         "pins": [[[x0, y0], [x1, y1]]]},
        …
      ],
      "keys": [
        {"frame": 0, "holes": [false], "contours": [[[x, y], …]]},
        {"frame": 12, "holes": [false, true], "contours": [[…], […]]},
        …
      ]
    }

``segments[i].settings.frames`` is the distance from key i to key i + 1 (the closing
segment of a loop: from the last key back to key 0). Every version-1 file reads as two
keys; a document of two single-contour keys without loop, pairs or pins is still written
as version 1, so every FD Studio opens it. :func:`read_animation` gives the animation as
plain values (:class:`Animation`) for the command line.

Reading checks everything before anything reaches a Document: size, encoding, JSON
syntax, format name, schema version, every field's type, the shapes through
:func:`fdstudio.core.clean` (compound keys through :class:`fdstudio.core.Shape`), the
settings through :meth:`MorphSettings.from_dict`, and for version 2 the key count
(:data:`MAX_KEYS`), increasing whole key frames that agree with each segment's Q, pins
(:data:`MAX_PINS`), contour pairs, and the frame budget of the whole animation.
Any problem raises :class:`ProjectError` with a one-line message for the user.

Saving goes through :func:`fdstudio.io.atomic.atomic_write`, as every file FD Studio
writes: the text is streamed into a temporary file beside the project
(``.fdstudio-tmp-PID-…``), synced, and renamed over the old one only when all of it is
written, so a crash or a kill mid-save leaves the previous file intact (the next save
into that folder removes the leftover). A symbolic link is saved through, as Qt's
QSaveFile (used until 0.1) did: the file it points to is replaced and the link stays.
"""

from __future__ import annotations

import hashlib
import itertools
import json
import math
import os
from collections.abc import Callable, Iterator
from pathlib import Path
from typing import Any, BinaryIO, TypeGuard

import numpy as np

from fdstudio import core
from fdstudio.core import MorphSettings, SettingsError
from fdstudio.core.animation import (  # the animation logic lives in core; named here too
    Animation,
    animation_chain,
    is_two_shapes,
    pair_of,
    segment_options,
    two_shape_frames,
)

from . import limits
from .atomic import atomic_write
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
    "MAX_KEYS",
    "MAX_PINS",
    "Animation",
    "animation_from_state",
    "read_animation",
    "segment_options",
    "animation_chain",
    "is_two_shapes",
    "two_shape_frames",
    "pair_of",
    "reconcile_pair",
]

FORMAT = "fdstudio"
#: The newest schema: version 2 holds keys and segments; version 1 (two shapes) is still
#: read (as two keys) and written for a state without keys.
VERSION = 2
#: The most keys a project holds (a 50-key project loads and saves in a few ms).
MAX_KEYS = 1000
#: The most pins a segment holds.
MAX_PINS = 1000
#: The most contours a key holds.
MAX_CONTOURS = 10_000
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
_FIELDS_V2 = {"format", "version", "active", "current_key", "frame", "selected_k", "loop",
              "view", "segments", "keys", "origin"}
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
        "version": 1,
        "active": state.get("active", "start"),
        "frame": int(state.get("frame", 0)),
        "selected_k": int(state.get("selected_k", 2)),
        "settings": settings.to_dict(),
        "view": dict(state.get("view") or {}),
    }
    text = header_text(header, state, settings.frames, f"Q = {settings.frames}",
                       lambda: shapes[header["active"]].size)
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
        ``view`` and optionally ``origin`` (the file an autosave was made from) — written
        as version 1; or, with ``keys`` (each ``{"contours": [z, …], "holes": [bool, …],
        "frame": f}``), ``segments`` (each ``{"settings", "pairs", "pins"}``), ``loop``
        and ``current_key`` — written as version 2 (``start``/``end``/``settings``, the
        current pair, update the keys where they differ: :func:`reconcile_pair`), unless
        it is two single-contour keys without loop, pairs or pins: that is version 1,
        as FD Studio always wrote it.

    Returns
    -------
    str
        Indented JSON, one ``[x, y]`` vertex per line.
    """
    return "".join(_chunks(state))


def _chunks(state: dict[str, Any]) -> Iterator[str]:
    if state.get("keys") is not None:
        state = reconcile_pair(state)
        v1 = _as_two_shapes(state)
        if v1 is None:
            from .project_v2 import json_chunks_v2  # the module imports this one

            return json_chunks_v2(state)
        return _json_chunks(v1)
    return _json_chunks(state)


def _as_two_shapes(state: dict[str, Any]) -> dict[str, Any] | None:
    """The version-1 state of an animation that is two shapes (see :func:`is_two_shapes`):
    such a project is written as FD Studio always wrote it, so any version opens it."""
    keys, segs = state["keys"], state.get("segments") or []
    try:
        counts = [len(k["contours"]) for k in keys]
        holes = [tuple(k.get("holes", (False,) * len(k["contours"]))) for k in keys]
        loop = bool(state.get("loop", False))
        if len(segs) != 1 or not is_two_shapes(counts, holes, loop,
                                                 [s.get("pairs") for s in segs],
                                                 [s.get("pins") for s in segs]):
            return None
        if int(keys[0]["frame"]) != 0:
            return None
        settings = segs[0].get("settings") or MorphSettings()
        if not isinstance(settings, MorphSettings):
            settings = MorphSettings.from_dict(settings)
        if int(keys[1]["frame"]) != settings.frames:
            return None  # the v2 writer names the disagreement
    except (KeyError, TypeError, AttributeError, SettingsError):
        return None
    return {**state, "start": keys[0]["contours"][0], "end": keys[1]["contours"][0],
            "settings": settings, "active": "start" if int(state.get("current_key", 0)) == 0
            else "end"}


def reconcile_pair(state: dict[str, Any]) -> dict[str, Any]:
    """A state whose keys follow its ``start``, ``end`` and ``settings``.

    A state with keys also carries its current pair as the two-shape fields (for code
    written for version 1); where a caller changed those (``state["start"] = …``), the
    pair's keys and segment take the change — a segment's new Q moves the later keys.
    Returns ``state`` itself when nothing differs.
    """
    keys = state["keys"]
    if not isinstance(keys, list | tuple) or len(keys) < 2:
        return state
    loop = bool(state.get("loop", False))
    pair = pair_of(int(state.get("current_key", 0)), state.get("active", "start"), len(keys),
                   loop)
    if pair is None:
        return state
    new_keys, new_segments = list(keys), list(state.get("segments") or [])
    changed = False
    for which, idx in (("start", pair), ("end", (pair + 1) % len(keys))):
        if which not in state or not isinstance(keys[idx], dict):
            continue
        try:
            z = core.as_complex(state[which])
            contours = [core.as_complex(c) for c in keys[idx]["contours"]]
        except (core.CurveError, TypeError, ValueError, KeyError):
            continue  # the save's own checks name the problem
        points = np.concatenate(contours)
        if z.shape == points.shape and np.array_equal(z, points):
            continue
        changed = True
        if len(contours) > 1 and z.size == points.size:
            cuts = np.cumsum([c.size for c in contours])[:-1]
            new_keys[idx] = {**keys[idx], "contours": np.split(z, cuts)}
        else:
            new_keys[idx] = {**keys[idx], "contours": [z], "holes": (False,)}
    settings = state.get("settings")
    if settings is not None and pair < len(new_segments):
        if not isinstance(settings, MorphSettings):
            try:
                settings = MorphSettings.from_dict(settings)
            except SettingsError as exc:
                raise ProjectError(f"settings: {exc}") from None
        seg = new_segments[pair]
        old = seg.get("settings") if isinstance(seg, dict) else None
        if isinstance(old, dict):
            old = MorphSettings.from_dict(old)
        if old is not None and settings != old:
            changed = True
            new_segments[pair] = {**seg, "settings": settings}
            delta = settings.frames - old.frames
            for j in range(pair + 1, len(new_keys)):
                new_keys[j] = {**new_keys[j], "frame": int(new_keys[j]["frame"]) + delta}
    if not changed:
        return state
    return {**state, "keys": new_keys, "segments": new_segments}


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
    name = Path(path).name
    chunks = _chunks(state)
    first = next(chunks)  # validates the state before any file is touched
    # a link is saved through (the file it names is replaced, the link stays); a file
    # the user may not write is refused, not replaced behind its permissions' back
    target = os.path.realpath(path) if os.path.islink(path) else path
    if os.path.isdir(target):
        raise ProjectError(f"cannot write {name}: it is a folder")
    if os.path.exists(target) and not os.access(target, os.W_OK):
        raise ProjectError(f"cannot write {name}: the file is read-only")
    digest = hashlib.sha256()

    def stream(out: BinaryIO) -> None:
        pending = [first]
        size = len(first)
        for piece in chunks:
            pending.append(piece)
            size += len(piece)
            if size >= _CHUNK:
                _write(out, "".join(pending), path, digest)
                pending, size = [], 0
        _write(out, "".join(pending), path, digest)

    try:
        atomic_write(target, stream)
    except OSError as exc:
        raise ProjectError(f"cannot write {name}: {exc.strerror or exc}") from None
    try:
        st = os.stat(target)
    except OSError as exc:
        raise ProjectError(f"cannot read {name} back: {exc.strerror}") from None
    return FileSignature(st.st_size, st.st_mtime_ns, digest.hexdigest())


def _write(out: BinaryIO, text: str, path: str, digest: Any) -> None:
    data = text.encode("utf-8")
    digest.update(data)
    if data and out.write(data) != len(data):
        raise ProjectError(f"cannot write {Path(path).name}: the data was not all written")


# -- reading ---------------------------------------------------------------------------
def _refuse_constant(name: str) -> float:
    raise ProjectError(f"the file contains {name}, which is not a number FD Studio can use")


def header_text(header: dict, state: dict, last_frame: int, last_name: str,
                n_of: Callable[[], int]) -> str:
    """A project's header (every version) checked and as JSON: the edited end, the
    playhead in 0 … ``last_frame``, the selected frequency among the frequencies of the
    edited shape's ``n_of()`` vertices (asked once the edited end is known), the origin
    from ``state``."""
    if header["active"] not in _SHAPES:
        raise ProjectError(f"\"active\" must be \"start\" or \"end\", not {header['active']!r}")
    if not 0 <= header["frame"] <= last_frame:
        raise ProjectError(f"the frame must be from 0 to {last_name}")
    ks = core.frequencies(n_of())
    if not int(ks.min()) <= header["selected_k"] <= int(ks.max()):
        raise ProjectError(f"the selected frequency must be from {int(ks.min())} to "
                           f"{int(ks.max())}")
    if state.get("origin"):
        header["origin"] = str(state["origin"])
    try:
        return json.dumps(header, indent=2, ensure_ascii=False, allow_nan=False)
    except (TypeError, ValueError) as exc:
        raise ProjectError(f"the view state cannot be saved as JSON: {exc}") from None


def _view_fields(obj: dict, last_frame: int, last_name: str,
                 n: int) -> tuple[int, int, dict, str]:
    """The playhead, the selected frequency, the view and the origin of a project (every
    version), checked: frame in 0 … ``last_frame``, k among the ``n`` frequencies."""
    frame = obj.get("frame", 0)
    if not _is_int(frame) or not 0 <= frame <= last_frame:
        raise ProjectError(f"the frame must be a whole number from 0 to {last_name}")
    selected_k = obj.get("selected_k", 2)
    ks = core.frequencies(n)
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
    return frame, selected_k, view, origin


def _is_int(value: Any) -> TypeGuard[int]:
    return isinstance(value, int) and not isinstance(value, bool)


def _shape(value: Any, which: str) -> np.ndarray:
    pairs = f"the {which} shape must be a list of [x, y] pairs of numbers"
    if not isinstance(value, list):
        raise ProjectError(pairs)
    if len(value) > core.MAX_POINTS:
        raise ProjectError(f"the {which} shape has {len(value):,} vertices "
                           f"(the limit is {core.MAX_POINTS:,})")
    # map() runs these checks in C: a 50-key project of 1024 vertices a key took 80 ms in
    # generator expressions
    if value and (set(map(type, value)) != {list} or set(map(len, value)) != {2}):
        raise ProjectError(pairs)
    try:
        xy = np.array(value)
    except (OverflowError, ValueError):
        raise ProjectError(pairs) from None
    # numpy turns true/false mixed with numbers into 1/0 silently: look for them
    if (xy.ndim != 2 or xy.dtype.kind not in "if"
            or bool in set(map(type, itertools.chain.from_iterable(value)))):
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


def refuse_unknown_fields(obj: dict[str, Any], fields) -> None:
    """A project's top level holds only ``fields``; otherwise one line naming (up to five
    of) the others."""
    unknown = set(obj) - set(fields)
    if unknown:
        names = ", ".join(sorted(str(u)[:30] for u in unknown)[:5])
        raise ProjectError(f"unknown field(s) in the project: {names}")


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
    if version == 2:
        from .project_v2 import state_v2  # the module imports this one

        return state_v2(obj)
    refuse_unknown_fields(obj, _FIELDS)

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
    frame, selected_k, view, origin = _view_fields(
        obj, settings.frames, f"Q = {settings.frames}",
        start.size if active == "start" else end.size)
    return {
        "start": start,
        "end": end,
        "settings": settings,
        "active": active,
        "frame": frame,
        "selected_k": selected_k,
        "view": view,
        "origin": origin,
        # the same project as an animation of two keys (what the Document holds)
        "keys": [{"contours": [start], "holes": (False,), "frame": 0},
                 {"contours": [end], "holes": (False,), "frame": settings.frames}],
        "segments": [{"settings": settings, "pairs": [], "pins": []}],
        "loop": False,
        "current_key": 0 if active == "start" else 1,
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


# -- animations: the state's keys and segments as the engine's one animation type ------
def animation_from_state(state: dict[str, Any]) -> Animation:
    """The :class:`Animation` of a state read by :func:`load_project` (either version) or
    made by ``Document.state()``.

    Raises
    ------
    ProjectError
        A key is not a valid shape.
    """
    if state.get("keys") is None:  # a bare two-shape state
        state = {**state, **state_from_json(state_to_json(state))}
    keys = []
    for i, k in enumerate(state["keys"]):
        try:
            contours = k["contours"]
            shape = (core.Shape.single(contours[0]) if len(contours) == 1 and not k["holes"][0]
                     else core.Shape(contours, k["holes"]))
        except core.CurveError as exc:
            raise ProjectError(f"key {i}: {exc}") from None
        keys.append(shape)
    segments = []
    for seg in state["segments"]:
        s = seg["settings"]
        segments.append(s if isinstance(s, MorphSettings) else MorphSettings.from_dict(s))
    loop = bool(state.get("loop", False))
    frames = [int(k["frame"]) for k in state["keys"]]
    if loop:
        frames.append(frames[-1] + segments[-1].frames)
    drawn = None
    if all(len(k["contours"]) == 1 for k in state["keys"]):
        drawn = tuple(core.as_complex(k["contours"][0]) for k in state["keys"])
    pairs = tuple(tuple(s.get("pairs") or ()) for s in state["segments"])
    pins = tuple(tuple(s.get("pins") or ()) for s in state["segments"])
    # a version-1 document (two outlines, nothing fixed) keeps the paper's rules for a pair
    as_drawn = is_two_shapes([len(k) for k in keys], [k.holes for k in keys], loop, pairs,
                             pins)
    return Animation(tuple(keys), tuple(frames), tuple(segments), loop, pairs, pins, drawn,
                     as_drawn)


def read_animation(path: str | os.PathLike[str]) -> Animation:
    """Read a project file (any version) as an :class:`Animation`; no Qt application is
    needed. A version-1 file is two keys (at frames 0 and Q) and one segment.

    Raises
    ------
    ProjectError
        The file cannot be read or is not a valid project (the message names the field).
    """
    return animation_from_state(load_project(path))
