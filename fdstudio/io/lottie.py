"""Lottie: ``OUT.lottie.json``, the animation format of lottie-web, Lottie on iOS and
Android, After Effects' Bodymovin, Synfig, enve and Motion Canvas.

Written by hand against the Lottie specification's JSON schema (the tests validate
every file with that schema, from the ``lottie-specs`` package, and load it with the
``lottie`` package and lottie-web): the structure is small and fixed, so a library
would add a dependency and no checking we do not do.

- One shape layer; in it one group per contour group (an outer contour and its holes,
  so the group's fill has the holes; holes turn the other way, so the non-zero rule
  leaves them empty), each with its stroke above its fill, as the PNG export draws them.
- Each contour is a path (``sh``) with one keyframe per exported frame, at frame k, held
  (``h: 1``): frame k is exactly frame k of the sequence, with no in-betweening by the
  player. Every frame has the same vertex count, as Lottie's path keyframes need.
  Straight edges: every in and out tangent is (0, 0).
- ``fr`` = fps, ``ip`` = 0, ``op`` = the number of frames (Q + 1), ``w``/``h`` the size.
  Coordinates are the PNG export's pixels (same margin and fixed view), ``precision``
  decimals (default 1: exact to a tenth of a pixel).
- The background, when not transparent, is a full-size rectangle in a layer below.
"""

from __future__ import annotations

import json
import os
from collections.abc import Mapping
from typing import Any

import numpy as np

from .anim_common import DRAWING_OPTIONS, LAYOUT_OPTIONS, PRECISION_OPTION, WriterOption

__all__ = ["OPTIONS", "FORMAT_OPTIONS", "ENDING", "LOTTIE_VERSION", "build_lottie", "lottie_text",
           "write_lottie", "write_job"]

#: The file name ending this writer is for.
ENDING = ".lottie.json"

#: The Bodymovin version the files declare (the features used are all older than it).
LOTTIE_VERSION = "5.7.0"

#: This format's own options (beyond the drawing options and the layout).
FORMAT_OPTIONS: tuple[WriterOption, ...] = (PRECISION_OPTION,)

#: Every option this writer reads (one row each in the format table).
OPTIONS: tuple[WriterOption, ...] = (*DRAWING_OPTIONS, *FORMAT_OPTIONS, *LAYOUT_OPTIONS)

#: Lottie's line cap and join codes: butt cap, miter join (what the PNG export draws).
_BUTT_CAP, _MITER_JOIN = 1, 1
#: Lottie's fill rules.
_FILL_RULE = {"nonzero": 1, "evenodd": 2}


def _num(value: float) -> float | int:
    """A whole number as an int (``12``, not ``12.0``: shorter JSON)."""
    value = float(value)
    return int(value) if value.is_integer() else value


def _static(value: Any) -> dict[str, Any]:
    return {"a": 0, "k": value}


def _colour(rgba: tuple[int, int, int, int]) -> tuple[list[float], float]:
    """Lottie colour (0-1 RGBA, alpha kept 1) and opacity (0-100)."""
    rgb = [_num(round(c / 255, 4)) for c in rgba[:3]]
    return [*rgb, 1], _num(round(rgba[3] / 255 * 100, 2))


def _shape_transform() -> dict[str, Any]:
    return {"ty": "tr", "nm": "Transform", "p": _static([0, 0]), "a": _static([0, 0]),
            "s": _static([100, 100]), "r": _static(0), "o": _static(100),
            "sk": _static(0), "sa": _static(0)}


def _layer_transform() -> dict[str, Any]:
    return {"o": _static(100), "r": _static(0), "p": _static([0, 0, 0]),
            "a": _static([0, 0, 0]), "s": _static([100, 100, 100])}


def _layer(index: int, name: str, frames: int, shapes: list[dict[str, Any]]) -> dict[str, Any]:
    return {"ddd": 0, "ind": index, "ty": 4, "nm": name, "sr": 1, "ks": _layer_transform(),
            "ao": 0, "ip": 0, "op": frames, "st": 0, "bm": 0, "shapes": shapes}


def _numbers(pts: np.ndarray, decimals: int) -> list[list[float | int]]:
    """Pixel points rounded to ``decimals``, whole values as ints (shorter JSON)."""
    out = []
    for x, y in np.round(np.asarray(pts, dtype=float), decimals).tolist():
        out.append([int(x) if x.is_integer() else x, int(y) if y.is_integer() else y])
    return out


def _bezier(pts: np.ndarray, decimals: int) -> dict[str, Any]:
    zeros = [[0, 0]] * len(pts)
    return {"c": True, "v": _numbers(pts, decimals), "i": zeros, "o": zeros}


def _paints(style) -> list[dict[str, Any]]:
    """The stroke (drawn above) and the fill of a group, as the style asks."""
    items: list[dict[str, Any]] = []
    stroke = style.rgba("stroke")
    if stroke is not None and style.stroke_width > 0:
        c, o = _colour(stroke)
        items.append({"ty": "st", "nm": "Stroke", "c": _static(c), "o": _static(o),
                      "w": _static(_num(style.stroke_width)), "lc": _BUTT_CAP,
                      "lj": _MITER_JOIN, "ml": 4})
    fill = style.rgba("fill")
    if fill is not None:
        c, o = _colour(fill)
        items.append({"ty": "fl", "nm": "Fill", "c": _static(c), "o": _static(o),
                      "r": _FILL_RULE[style.fill_rule]})
    return items


def build_lottie(frames: np.ndarray, options: Mapping[str, Any] | None = None) -> dict[str, Any]:
    """The Lottie animation of complex (Q+1, N) frames with the writer's options, as a dict.

    Raises
    ------
    ExportError for frames or options that cannot be drawn.
    """
    from .anim_common import prepare

    return _animation(prepare(frames, options))


def _animation(prep) -> dict[str, Any]:
    st = prep.style
    count = prep.frames.shape[0]
    pixels = [prep.pixels(k) for k in range(count)]
    groups = []
    for g, group in enumerate(prep.groups):
        items: list[dict[str, Any]] = []
        for j, (a, b) in enumerate(group):
            if count == 1:
                ks: dict[str, Any] = _static(_bezier(pixels[0][a:b], prep.decimals))
            else:
                ks = {"a": 1, "k": [{"t": k, "s": [_bezier(pixels[k][a:b], prep.decimals)],
                                     "h": 1} for k in range(count)]}
            items.append({"ty": "sh", "nm": "hole" if j else "outline", "ks": ks})
        items += _paints(st)
        items.append(_shape_transform())
        groups.append({"ty": "gr", "nm": f"contour group {g}", "it": items})
    layers = [_layer(1, "FD Studio frames", count, groups)]
    bg = st.rgba("background")
    if bg is not None:
        c, o = _colour(bg)
        rect = {"ty": "rc", "nm": "Background", "d": 1,
                "p": _static([_num(st.width / 2), _num(st.height / 2)]),
                "s": _static([st.width, st.height]),
                "r": _static(0)}
        fill = {"ty": "fl", "nm": "Fill", "c": _static(c), "o": _static(o), "r": 1}
        layers.append(_layer(2, "background", count,
                             [{"ty": "gr", "nm": "background", "it": [rect, fill,
                                                                     _shape_transform()]}]))
    return {"v": LOTTIE_VERSION, "nm": "FD Studio", "fr": _num(prep.fps), "ip": 0,
            "op": count, "w": st.width, "h": st.height, "ddd": 0, "assets": [],
            "layers": layers}


def _text(doc: dict[str, Any]) -> str:
    return json.dumps(doc, separators=(",", ":"), allow_nan=False)


def lottie_text(frames: np.ndarray, options: Mapping[str, Any] | None = None) -> str:
    """:func:`build_lottie` as compact JSON text."""
    return _text(build_lottie(frames, options))


def write_lottie(path: str | os.PathLike[str], frames: np.ndarray, descriptors=None,
                 options: Mapping[str, Any] | None = None) -> None:
    """Write ``OUT.lottie.json`` (see the module doc); ``descriptors`` is not used."""
    from .atomic import atomic_write

    atomic_write(path, lottie_text(frames, options).encode("utf-8"))


def write_job(job) -> None:
    """The writer for the format table's export driver: ``job.paths[0]`` (a staged name
    the driver puts in place), options from ``job.options`` (``precision`` in ``extra``)."""
    from pathlib import Path

    from .anim_common import prepare_job

    prep = prepare_job(job)
    Path(job.paths[0]).write_bytes(_text(_animation(prep)).encode("utf-8"))
    job.tick(len(prep.indices))
