"""What a project file may hold: the format's constants and limits, :class:`ProjectError`,
and the checks every field goes through on the way in (docs/robustness.md).
"""

from __future__ import annotations

import itertools
import json
import math
from collections.abc import Callable
from typing import Any, TypeGuard

import numpy as np
import orjson

from fdstudio import core
from fdstudio.core.shape import is_clean

from .. import limits
from ..reading import HugeInt, find_huge_int, json_int

FORMAT = "fdstudio"
#: The newest schema: version 2 holds keys and segments; version 1 (two shapes) is still
#: read (as two keys) and written for a state without keys.
VERSION = 3
#: The most keys a project holds (a 50-key project loads and saves in a few ms): the
#: one budget of every animation, :data:`fdstudio.io.limits.MAX_KEYS`.
MAX_KEYS = limits.MAX_KEYS
#: The most pins a segment holds.
MAX_PINS = 1000
#: The most contours a key holds: what an interpolation takes,
#: :data:`fdstudio.io.limits.MAX_CONTOURS` (matching compares every pair of contours).
MAX_CONTOURS = limits.MAX_CONTOURS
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
    "frames": (1, limits.MAX_FRAMES),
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
_FIELDS_V3 = _FIELDS_V2 | {"as_drawn"}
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


def _shapes(values: list, which: str) -> list[np.ndarray]:
    """:func:`_shape` of each of ``values`` (``which`` formats with the index), as one
    array: every vertex of every contour checked at once. Anything unusual — a number
    that is not a float, a vertex that is not a pair, a contour :func:`fdstudio.core.clean`
    would change or refuse — goes through :func:`_shape` contour by contour instead, so
    what is refused is refused with the same message."""
    def one_by_one() -> list[np.ndarray]:
        return [_shape(c, which.format(j)) for j, c in enumerate(values)]

    if not values or set(map(type, values)) != {list}:
        return one_by_one()
    sizes = list(map(len, values))
    flat = list(itertools.chain.from_iterable(values))
    if (not flat or set(map(type, flat)) != {list} or set(map(len, flat)) != {2}
            or set(map(type, itertools.chain.from_iterable(flat))) != {float}):
        return one_by_one()  # ints (maybe beyond int64), bools, other types: as before
    xy = np.array(flat)
    z = xy[:, 0] + 1j * xy[:, 1]  # what core.clean's as_complex makes of each
    zs = np.split(z, np.cumsum(sizes)[:-1])
    if not is_clean(zs):
        return one_by_one()
    return zs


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

    fast = _fast_loads(text)
    if fast is not None:
        return fast[0]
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


#: bytes → b"d" for a digit, b"f" for what continues a number as a float, b" " otherwise
_NUMBER_CLASSES = bytes(
    ord("d") if chr(i).isdigit() and i < 128 else ord("f") if chr(i) in ".eE+" else ord(" ")
    for i in range(256))
#: orjson reads a whole number of 19 or more digits as a float where json reads an int
_LONG_INT = b" " + b"d" * 19


def _fast_loads(text: str) -> tuple[Any] | None:
    """The parsed JSON from orjson (~4× faster than json for a large project), or None for
    json to read it as before: where orjson refuses (json then gives every refusal's
    message: NaN, nesting, truncation …) or where a whole number of 19 or more digits may
    stand (orjson would read it as a float; json gives an int, or the huge-number refusal).
    What orjson accepts, json reads the same (strict RFC 8259 against json's superset;
    tests/io/test_io_project.py compares them)."""
    if _LONG_INT in text.encode("utf-8", "surrogatepass").translate(_NUMBER_CLASSES):
        return None
    try:
        return (orjson.loads(text),)
    except orjson.JSONDecodeError:
        return None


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
