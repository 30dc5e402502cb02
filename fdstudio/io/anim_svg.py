"""Animated SVG: ``OUT.anim.svg``, one file that plays in a browser with no script.

Each contour group (an outer contour with its holes) is one ``<path>`` whose ``d`` is
animated with SMIL::

    <animate attributeName="d" dur="…s" repeatCount="indefinite" calcMode="discrete"
             keyTimes="0;0.0769;…" values="M…Z;M…Z;…"/>

``calcMode="discrete"`` (the default) shows each frame for 1/fps, exactly as drawn; the
option ``calc=linear`` morphs between frames, which is valid SMIL because every frame's
``d`` has the same commands (one ``M``, N − 1 implicit line-tos and ``Z`` per contour).
The static ``d`` is frame 0, so viewers without SMIL show the first frame.

Geometry and paint are those of the PNG export (:mod:`fdstudio.io.frame_style`): the same
size, margin, fixed view over the exported frames, fill, stroke (mitred joins, SVG's
miter limit), background and fill rule, so frame q at t = q/fps looks like
``frames_q.png``. Coordinates are pixels with ``precision`` decimals (default 1: exact to
a tenth of a pixel).

Nothing here needs Qt. The text builders (:func:`path_data`, :func:`anim_svg_text`) need
only numpy: the notebook helpers (:mod:`fdstudio.notebook`) build their inline
animations with them.
"""

from __future__ import annotations

import os
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import numpy as np

from .anim_common import DRAWING_OPTIONS, LAYOUT_OPTIONS, PRECISION_OPTION, WriterOption

__all__ = ["OPTIONS", "FORMAT_OPTIONS", "ENDING", "path_data", "anim_svg_text", "build_anim_svg",
           "write_anim_svg", "write_job"]

#: The file name ending this writer is for.
ENDING = ".anim.svg"

#: This format's own options (beyond the drawing options and the layout).
FORMAT_OPTIONS: tuple[WriterOption, ...] = (
    PRECISION_OPTION,
    WriterOption("calc", "choice", default="discrete", choices=("discrete", "linear"),
                 help="discrete: each frame held 1/fps; linear: morph between frames"),
    WriterOption("loop", "bool", default=True, help="repeat forever (else stop on the last)"),
)

#: Every option this writer reads (one row each in the format table).
OPTIONS: tuple[WriterOption, ...] = (*DRAWING_OPTIONS, *FORMAT_OPTIONS, *LAYOUT_OPTIONS)


def _coords(pts: np.ndarray, decimals: int) -> list[str]:
    fmt = f"{{:.{decimals}f}}"
    out = []
    for v in np.asarray(pts, dtype=float).ravel().tolist():
        s = fmt.format(v)
        if decimals:
            s = s.rstrip("0").rstrip(".")
        out.append("0" if s == "-0" else s)
    return out


def path_data(contours: Sequence[np.ndarray], decimals: int = 1) -> str:
    """``M x,y x,y … Z`` for each (n, 2) pixel contour, joined (one compound path).

    Line-tos are implicit after the ``M`` (shorter; SVG reads the pairs as ``L``), so
    every frame of one layout has the same commands and SMIL can interpolate them.
    """
    parts = []
    for pts in contours:
        c = _coords(pts, decimals)
        pairs = [f"{c[i]},{c[i + 1]}" for i in range(0, len(c), 2)]
        parts.append("M" + " ".join(pairs) + "Z")
    return "".join(parts)


def _key_times(count: int, linear: bool) -> str:
    if count == 1:
        return "0"
    denom = count - 1 if linear else count
    return ";".join(f"{k / denom:.6g}" for k in range(count))


def anim_svg_text(
    paths: Sequence[Sequence[str]],
    width: float,
    height: float,
    *,
    fps: float = 12.0,
    calc: str = "discrete",
    loop: bool = True,
    paint: str = 'fill="none" stroke="#1b1b1b" stroke-width="2"',
    background: str | None = None,
    title: str = "",
) -> str:
    """An animated SVG document from path data.

    Parameters
    ----------
    paths : ``paths[g][k]``, the ``d`` of group g at frame k (every group the same
        number of frames).
    width, height : the image size in pixels.
    fps : frames per second; discrete frames last 1/fps each (the animation lasts
        frames/fps, like the GIF), linear ones reach frame k at k/fps.
    calc : ``"discrete"`` or ``"linear"``.
    loop : repeat forever; otherwise play once and hold the last frame.
    paint : the fill/stroke attributes of every path.
    background : the attributes of a full-size background ``<rect>`` (None: transparent).
    title : an optional ``<title>``.

    Returns
    -------
    The SVG document text.
    """
    if calc not in ("discrete", "linear"):
        raise ValueError(f"calc must be discrete or linear, got {calc!r}")
    if not 0 < fps <= 240:
        raise ValueError("fps must be between 0 and 240")
    counts = {len(p) for p in paths}
    if len(counts) != 1 or 0 in counts:
        raise ValueError("every path needs the same, non-zero number of frames")
    count = counts.pop()
    linear = calc == "linear" and count > 1
    dur = (count - 1 if linear else count) / fps
    lines = [
        '<?xml version="1.0" encoding="UTF-8"?>',
        f'<svg xmlns="http://www.w3.org/2000/svg" width="{width:g}" height="{height:g}" '
        f'viewBox="0 0 {width:g} {height:g}">',
    ]
    if title:
        lines.append(f"<title>{_escape(title)}</title>")
    if background is not None:
        lines.append(f'<rect width="100%" height="100%" {background}/>')
    repeat = 'repeatCount="indefinite"' if loop else 'repeatCount="1" fill="freeze"'
    times = _key_times(count, linear)
    for frames in paths:
        if count == 1:
            lines.append(f'<path d="{frames[0]}" {paint}/>')
            continue
        lines.append(f'<path d="{frames[0]}" {paint}>')
        lines.append(
            f'<animate attributeName="d" dur="{dur:.6g}s" {repeat} '
            f'calcMode="{"linear" if linear else "discrete"}" keyTimes="{times}" '
            f'values="{";".join(frames)}"/>'
        )
        lines.append("</path>")
    lines.append("</svg>")
    return "\n".join(lines) + "\n"


def _escape(text: str) -> str:
    return text.replace("&", "&amp;").replace("<", "&lt;").replace(">", "&gt;")


def _document(prep) -> str:
    from . import frame_style as render
    from .export import ExportError

    calc = prep.opts.get("calc", "discrete")
    if calc not in ("discrete", "linear"):
        raise ExportError(f"calc must be discrete or linear, got {calc!r}")
    st = prep.style
    paths: list[list[str]] = [[] for _ in prep.groups]
    for k in range(prep.frames.shape[0]):
        pts = prep.pixels(k)
        for g, group in enumerate(prep.groups):
            paths[g].append(path_data([pts[a:b] for a, b in group], prep.decimals))
    bg = st.rgba("background")
    background = None if bg is None else render._svg_paint(bg, "fill")
    return anim_svg_text(paths, st.width, st.height, fps=prep.fps, calc=calc, loop=prep.loop,
                         paint=render.svg_style_attrs(st), background=background)


def build_anim_svg(frames: np.ndarray, options: Mapping[str, Any] | None = None) -> str:
    """The animated SVG of complex (Q+1, N) frames with the writer's options, as text.

    Raises
    ------
    ExportError for frames or options that cannot be drawn.
    """
    from .anim_common import prepare

    return _document(prepare(frames, options))


def write_anim_svg(path: str | os.PathLike[str], frames: np.ndarray, descriptors=None,
                   options: Mapping[str, Any] | None = None) -> None:
    """Write ``OUT.anim.svg``: every frame in one SMIL-animated SVG (see the module doc).

    ``descriptors`` is not used (the frames are drawn as they are).
    """
    from .atomic import atomic_write

    text = build_anim_svg(frames, options)
    atomic_write(path, text.encode("utf-8"))


def write_job(job) -> None:
    """The writer for the format table's export driver: ``job.paths[0]`` (a staged name
    the driver puts in place), options from ``job.options`` (``calc``, ``precision`` in
    ``extra``)."""
    from .anim_common import prepare_job

    prep = prepare_job(job)
    Path(job.paths[0]).write_bytes(_document(prep).encode("utf-8"))
    job.tick(len(prep.indices))
