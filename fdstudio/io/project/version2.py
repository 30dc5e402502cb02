"""Versions 2 and 3 of the project files: keys and segments, written and checked.

Version 2 (issue 13) holds keys and segments; version 3, the current one, adds
``as_drawn`` (the paper's rules, saved instead of inferred). Every document is written as
version 3 (:func:`json_chunks`); :func:`state_v2` reads both. :mod:`fdstudio.io.project`
describes the format; the checks shared by every version live in :mod:`.schema`.
"""

from __future__ import annotations

import json
import math
from collections.abc import Iterator, Sequence
from typing import Any

import numpy as np

from fdstudio import core
from fdstudio.core import MorphSettings, SettingsError
from fdstudio.core.animation import pair_of
from fdstudio.core.keys import Key, Keyframes, Segment

from .. import limits
from .schema import (
    _FIELDS_V2,
    _FIELDS_V3,
    _SHAPES,
    FORMAT,
    MAX_CONTOURS,
    MAX_KEYS,
    MAX_PINS,
    VERSION,
    ProjectError,
    _check_finite,
    _check_setting_bounds,
    _is_int,
    _shapes,
    _view_fields,
    header_text,
    refuse_unknown_fields,
)
from .state import DocumentState, unsaid_rules

__all__ = ["json_chunks", "state_v2"]


def _key_contours(key: Key, i: int) -> list[np.ndarray]:
    """A key's contours checked for saving."""
    contours = key.contours()
    if len(contours) > MAX_CONTOURS:
        raise ProjectError(f"key {i} has {len(contours):,} contours (at most {MAX_CONTOURS:,})")
    for j, z in enumerate(contours):
        where = f"key {i} contour {j}"
        if z.ndim != 1 or z.size < 3:
            raise ProjectError(f"{where} needs at least 3 vertices")
        if not np.all(np.isfinite(z)):
            raise ProjectError(f"{where} has coordinates that are not finite")
    return contours


def _pairs_json(pairs: Any, where: str) -> list:
    out = []
    for p in pairs or ():
        a, b = p
        out.append([None if a is None else int(a), None if b is None else int(b)])
    return out


def _pins_json(pins: Any, where: str) -> list:
    out = []
    for p in pins or ():
        (x0, y0), (x1, y1) = p
        vals = [float(x0), float(y0), float(x1), float(y1)]
        if not all(math.isfinite(v) for v in vals):
            raise ProjectError(f"{where}: a pin's coordinates are not finite")
        out.append([vals[:2], vals[2:]])
    return out


def _contour_lines(z: np.ndarray, indent: str, last: bool) -> Iterator[str]:
    xs = z.real.tolist()
    ys = z.imag.tolist()
    n = len(xs)
    yield f"{indent}[\n"
    for i in range(0, n, 4096):
        j = min(i + 4096, n)
        body = ",\n".join(f"{indent}  [{x!r}, {y!r}]"
                           for x, y in zip(xs[i:j], ys[i:j], strict=True))
        yield body + (",\n" if j < n else "\n")
    yield f"{indent}]\n" if last else f"{indent}],\n"


def json_chunks(state: DocumentState) -> Iterator[str]:
    """The current version: keys (compound shapes at frame numbers), one record per
    segment, the loop and the paper's-rules flag."""
    kf = state.keyframes
    if kf.count > MAX_KEYS:
        raise ProjectError(f"{kf.count:,} keys; a project holds at most {MAX_KEYS:,}")
    parsed = [_key_contours(k, i) for i, k in enumerate(kf.keys)]
    frames = kf.key_frames()
    seg_json = [{"settings": seg.settings.to_dict(),
                 "pairs": _pairs_json(seg.pairs, f"segment {i}"),
                 "pins": _pins_json(seg.pins, f"segment {i}")}
                for i, seg in enumerate(kf.segments)]
    total = kf.total_frames()
    current = int(state.current_key)
    if not 0 <= current < kf.count:
        raise ProjectError(f"the current key must be from 0 to {kf.count - 1}")
    header: dict[str, Any] = {
        "format": FORMAT,
        "version": VERSION,
        "current_key": current,
        "active": state.active,
        "frame": int(state.frame),
        "selected_k": int(state.selected_k),
        "loop": kf.loop,
        "as_drawn": kf.as_drawn,
        "view": dict(state.view),
        "segments": seg_json,
    }
    text = header_text(header, {"origin": state.origin}, total, str(total),
                       lambda: sum(z.size for z in parsed[current]))
    yield text[:-2] + ',\n  "keys": [\n'
    for i, (contours, key) in enumerate(zip(parsed, kf.keys, strict=True)):
        yield (f'    {{\n      "frame": {frames[i]},\n      "holes": '
               f'{json.dumps([bool(h) for h in key.holes])},\n      "contours": [\n')
        for j, z in enumerate(contours):
            yield from _contour_lines(z, "        ", last=j == len(contours) - 1)
        yield "      ]\n    }\n" if i == len(parsed) - 1 else "      ]\n    },\n"
    yield "  ]\n}\n"


def _check_key_frames(frames: Sequence[int]) -> None:
    if frames[0] != 0:
        raise ProjectError(f"keys[0].frame must be 0 (the first key starts the animation), "
                           f"not {frames[0]}")
    for i in range(1, len(frames)):
        if frames[i] <= frames[i - 1]:
            raise ProjectError(f"keys[{i}].frame = {frames[i]} must be after keys[{i - 1}]"
                               f".frame = {frames[i - 1]} (key frames increase)")


def _parse_settings(raw: Any, where: str) -> MorphSettings:
    if not isinstance(raw, dict):
        raise ProjectError(f"{where}: must be an object")
    _check_finite(raw, where)
    try:
        _check_setting_bounds(raw)
    except ProjectError as exc:
        raise ProjectError(f"{where}{str(exc).removeprefix('settings')}") from None
    try:
        return MorphSettings.from_dict(raw)
    except (SettingsError, TypeError, ValueError, KeyError, AttributeError) as exc:
        raise ProjectError(f"{where}: {exc}") from None


def _parse_key(raw: Any, i: int) -> dict[str, Any]:
    where = f"keys[{i}]"
    if not isinstance(raw, dict):
        raise ProjectError(f"{where} must be an object with frame, holes and contours")
    extra = set(raw) - {"frame", "holes", "contours"}
    if extra:
        raise ProjectError(f"{where}: unknown field(s) {', '.join(sorted(map(str, extra)))[:60]}")
    frame = raw.get("frame")
    if not _is_int(frame):
        raise ProjectError(f"{where}.frame must be a whole number")
    contours = raw.get("contours")
    if not isinstance(contours, list) or not contours:
        raise ProjectError(f"{where}.contours must be a list of one or more contours")
    if len(contours) > MAX_CONTOURS:
        raise ProjectError(f"{where}.contours: {len(contours):,} contours (at most "
                           f"{MAX_CONTOURS:,})")
    holes = raw.get("holes", [False] * len(contours))
    if (not isinstance(holes, list) or len(holes) != len(contours)
            or not all(isinstance(h, bool) for h in holes)):
        raise ProjectError(f"{where}.holes must be one true/false per contour "
                           f"({len(contours)})")
    zs = _shapes(contours, f"{where}.contours[{{}}]")
    total = sum(z.size for z in zs)
    if total > core.MAX_POINTS:
        raise ProjectError(f"{where} has {total:,} vertices (the limit is "
                           f"{core.MAX_POINTS:,})")
    if len(zs) > 1 or holes[0]:
        # a compound key is kept in the normal form of core.Shape (outers counter-clockwise,
        # holes clockwise); a single contour is kept as drawn, as version 1 keeps it
        try:
            shape = core.Shape(zs, holes)
        except core.CurveError as exc:
            raise ProjectError(f"{where}: {exc}") from None
        key = Key.from_shape(shape)  # the shape kept: its contours are not cleaned again
    else:
        key = Key.single(zs[0])
    return {"contours": key.contours(), "holes": tuple(holes), "frame": frame, "key": key}


def _parse_pairs(raw: Any, where: str, a: dict[str, Any], b: dict[str, Any]) -> list:
    if not isinstance(raw, list):
        raise ProjectError(f"{where} must be a list of [i, j] contour pairs")
    out = []
    for p in raw:
        if not isinstance(p, list) or len(p) != 2:
            raise ProjectError(f"{where} must be a list of [i, j] contour pairs")
        for v, key, side in ((p[0], a, "first"), (p[1], b, "second")):
            if v is not None and (not _is_int(v) or not 0 <= v < len(key["contours"])):
                raise ProjectError(f"{where}: {str(v)[:20]} is not a contour of the {side} key")
        out.append((p[0], p[1]))
    return out


def _parse_pins(raw: Any, where: str) -> list:
    bad = f"{where} must be a list of [[x0, y0], [x1, y1]] pins"
    if not isinstance(raw, list):
        raise ProjectError(bad)
    if len(raw) > MAX_PINS:
        raise ProjectError(f"{where}: {len(raw):,} pins (at most {MAX_PINS:,})")
    out = []
    for p in raw:
        if (not isinstance(p, list) or len(p) != 2
                or not all(isinstance(q, list) and len(q) == 2 for q in p)):
            raise ProjectError(bad)
        vals = [v for q in p for v in q]
        if not all(isinstance(v, int | float) and not isinstance(v, bool) for v in vals):
            raise ProjectError(bad)
        if not all(math.isfinite(v) and abs(v) <= core.MAX_COORDINATE for v in vals):
            raise ProjectError(f"{where}: a pin's coordinates are not finite numbers")
        out.append(((float(vals[0]), float(vals[1])), (float(vals[2]), float(vals[3]))))
    return out


def state_v2(obj: dict[str, Any]) -> DocumentState:
    """A file of version 2 or 3, checked, as a :class:`DocumentState`. Version 3 says
    whether the paper's rules hold (``as_drawn``); a version-2 file has them when it is
    two outlines without loop, pairs or pins (:func:`.state.unsaid_rules`), which is how
    version 2 computed such a file."""
    version = obj.get("version")
    refuse_unknown_fields(obj, _FIELDS_V2 if version == 2 else _FIELDS_V3)
    as_drawn = obj.get("as_drawn", False)
    if not isinstance(as_drawn, bool):
        raise ProjectError("\"as_drawn\" must be true or false")
    raw_keys = obj.get("keys")
    if not isinstance(raw_keys, list):
        raise ProjectError("the project has no \"keys\" list")
    if not 2 <= len(raw_keys) <= MAX_KEYS:
        raise ProjectError(f"keys: {len(raw_keys):,} keys; a project holds from 2 to "
                           f"{MAX_KEYS:,}")
    loop = obj.get("loop", False)
    if not isinstance(loop, bool):
        raise ProjectError("\"loop\" must be true or false")
    raw_segments = obj.get("segments")
    count = len(raw_keys) - 1 + int(loop)
    if not isinstance(raw_segments, list) or len(raw_segments) != count:
        raise ProjectError(f"segments: {len(raw_keys)} keys{' in a loop' if loop else ''} "
                           f"need a list of {count} segments")
    # the cheap checks first: frames and settings, before any vertex is converted
    frames: list[int] = []
    for i, k in enumerate(raw_keys):
        f = k.get("frame") if isinstance(k, dict) else None
        if not _is_int(f):
            raise ProjectError(f"keys[{i}].frame must be a whole number")
        frames.append(f)
    _check_key_frames(frames)
    settings = []
    for i, seg in enumerate(raw_segments):
        where = f"segments[{i}]"
        if not isinstance(seg, dict):
            raise ProjectError(f"{where} must be an object with settings, pairs and pins")
        extra = set(seg) - {"settings", "pairs", "pins"}
        if extra:
            raise ProjectError(f"{where}: unknown field(s) "
                               f"{', '.join(sorted(map(str, extra)))[:60]}")
        s = _parse_settings(seg.get("settings", {}), f"{where}.settings")
        if i < len(frames) - 1 and s.frames != frames[i + 1] - frames[i]:
            raise ProjectError(f"{where}.settings: Q = {s.frames} but keys {i} and {i + 1} "
                               f"are {frames[i + 1] - frames[i]} frames apart")
        settings.append(s)
    total = frames[-1] + (settings[-1].frames if loop else 0)
    keys = [_parse_key(k, i) for i, k in enumerate(raw_keys)]
    n = settings[0].common_n or max(sum(z.size for z in k["contours"]) for k in keys)
    problem = limits.frame_budget_problem(total, n)
    if problem:
        raise ProjectError(f"keys and segments: the whole animation: {problem}")
    segments = []
    for i, seg in enumerate(raw_segments):
        a, b = keys[i], keys[(i + 1) % len(keys)]
        pairs = _parse_pairs(seg.get("pairs", []), f"segments[{i}].pairs", a, b)
        pins = _parse_pins(seg.get("pins", []), f"segments[{i}].pins")
        if loop and i == count - 1 and (pairs or pins):
            raise ProjectError(f"segments[{i}]: the closing segment of a loop follows the "
                               f"chain and takes no pairs or pins")
        segments.append(Segment(settings[i], tuple(pairs), tuple(pins)))
    current = obj.get("current_key", 0)
    if not _is_int(current) or not 0 <= current < len(keys):
        raise ProjectError(f"\"current_key\" must be a whole number from 0 to {len(keys) - 1}")
    active = obj.get("active", "start")
    if active not in _SHAPES:
        raise ProjectError(f"\"active\" must be \"start\" or \"end\", not {str(active)[:20]!r}")
    pair = pair_of(current, active, len(keys), loop)
    if pair is None:
        raise ProjectError(f"key {current} is not the {active} of a segment")
    frame, selected_k, view, origin = _view_fields(
        obj, total, str(total), sum(z.size for z in keys[current]["contours"]))
    built = tuple(k["key"] for k in keys)
    segs = tuple(segments)
    if version == 2:
        as_drawn = unsaid_rules(built, segs, loop)
    return DocumentState(Keyframes(built, segs, loop, as_drawn), current, active, frame,
                         selected_k, view, origin)
