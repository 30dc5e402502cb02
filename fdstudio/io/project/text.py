"""A state as project text and back: the writer (the current version, :mod:`.version2`),
the reader of every version, and the upgrade of version 1 (two shapes) into the state.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from fdstudio.core import MorphSettings, SettingsError
from fdstudio.core.keys import Key, Keyframes, Segment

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
    refuse_unknown_fields,
)
from .state import DocumentState
from .version2 import json_chunks, state_v2


# -- writing ---------------------------------------------------------------------------
def state_to_json(state: DocumentState | Mapping[str, Any]) -> str:
    """The project text of a document state, in the current version (3).

    Parameters
    ----------
    state : a :class:`DocumentState` (``Document.state()``), or the state dict of 0.2
        (:meth:`DocumentState.from_dict`: two shapes ``start``/``end``/``settings``, or
        ``keys`` and ``segments``).

    Returns
    -------
    str
        Indented JSON, one ``[x, y]`` vertex per line.
    """
    return "".join(json_chunks(DocumentState.from_dict(state)))


# -- reading ---------------------------------------------------------------------------
def state_from_json(data: str | bytes) -> DocumentState:
    """Parse and validate a project of any version; nothing is trusted.

    Returns
    -------
    DocumentState
        What :meth:`Document.load_state` takes. A version-1 file (two shapes) is upgraded
        (:func:`upgrade_v1`); a version-2 file keeps the frames it had.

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
    if version >= 2:
        return state_v2(obj)
    return upgrade_v1(obj)


def upgrade_v1(obj: dict[str, Any]) -> DocumentState:
    """A version-1 project (two shapes and their settings), checked, as the animation of
    two keys at frames 0 and Q under the paper's rules (``as_drawn``), so it opens to the
    frames it always had."""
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
    keyframes = Keyframes((Key.single(start), Key.single(end)), (Segment(settings),),
                          as_drawn=True)
    return DocumentState(keyframes, 0 if active == "start" else 1, active, frame, selected_k,
                         view, origin)
