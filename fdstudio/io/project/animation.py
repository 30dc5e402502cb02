"""A project's state as the engine's one animation type (:class:`fdstudio.core.Animation`).
"""

from __future__ import annotations

import os
from typing import Any

from fdstudio import core
from fdstudio.core import MorphSettings
from fdstudio.core.animation import (  # the animation logic lives in core; named here too
    Animation,
    is_two_shapes,
)

from .files import load_project
from .schema import ProjectError
from .text import state_from_json, state_to_json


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
