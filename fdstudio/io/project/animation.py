"""A project's state as the engine's one animation type (:class:`fdstudio.core.Animation`).
"""

from __future__ import annotations

import os
from collections.abc import Mapping
from typing import Any

from fdstudio.core.animation import Animation

from .files import load_project
from .state import DocumentState


# -- animations: the state's keys and segments as the engine's one animation type ------
def animation_from_state(state: DocumentState | Mapping[str, Any]) -> Animation:
    """The :class:`Animation` of a state read by :func:`load_project` (any version) or
    made by ``Document.state()`` (a 0.2 state dict is read by
    :meth:`DocumentState.from_dict`).

    Raises
    ------
    ProjectError
        A key is not a valid shape.
    """
    return DocumentState.from_dict(state).animation()


def read_animation(path: str | os.PathLike[str]) -> Animation:
    """Read a project file (any version) as an :class:`Animation`; no Qt application is
    needed. A version-1 file is two keys (at frames 0 and Q) and one segment.

    Raises
    ------
    ProjectError
        The file cannot be read or is not a valid project (the message names the field).
    """
    return animation_from_state(load_project(path))
