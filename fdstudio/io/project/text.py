"""A state as project text and back: the version-1 writer and reader, and the dispatch to
version 2 (:mod:`.version2`) for an animation of more than two outlines.
"""

from __future__ import annotations

from collections.abc import Iterator
from typing import Any

import numpy as np

from fdstudio import core
from fdstudio.core import MorphSettings, SettingsError
from fdstudio.core.animation import (  # the animation logic lives in core; named here too
    is_two_shapes,
    pair_of,
)

from .. import limits
from .schema import (
    _FIELDS,
    _SHAPES,
    FORMAT,
    VERSION,
    ProjectError,
    _check_finite,
    _check_setting_bounds,
    _is_int,
    _parse,
    _shape,
    _view_fields,
    header_text,
    refuse_unknown_fields,
)
from .version2 import json_chunks_v2, state_v2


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
