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
segment of a loop: from the last key back to key 0).

Version 3, the one written today, is version 2 with ``"as_drawn": true|false``: whether the
paper's rules for outlines hold (:func:`fdstudio.core.animation_chain`) — saved, not
inferred from the kind of shapes. Every document is written as version 3
(:class:`DocumentState`, one writer). Older files are read into the same state: version 1
by :func:`upgrade_v1` (two keys at frames 0 and Q, ``as_drawn``), version 2 with
``as_drawn`` where it is two outlines without loop, pairs or pins — the rule version 2
computed by — so every old file opens to the frames it had. :func:`read_animation` gives
the animation as plain values (:class:`Animation`) for the command line.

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

# the animation logic lives in core; named here too, as before
from fdstudio.core.animation import (
    Animation,
    animation_chain,
    is_two_shapes,
    pair_of,
    segment_options,
    two_shape_frames,
)

from .animation import animation_from_state, read_animation
from .files import load_project, read_project, save_project
from .schema import (
    FORMAT,
    MAX_CONTOURS,
    MAX_KEYS,
    MAX_PINS,
    MAX_PROJECT_ARRAYS,
    MAX_PROJECT_BYTES,
    SETTING_BOUNDS,
    SUFFIX,
    VERSION,
    VIEW_BOUNDS,
    ProjectError,
    refuse_unknown_fields,
)
from .state import DocumentState
from .text import state_from_json, state_to_json, upgrade_v1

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
    "DocumentState",
    "upgrade_v1",
    "MAX_CONTOURS",
    "refuse_unknown_fields",
]
