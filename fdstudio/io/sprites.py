"""Sprite sheet: ``OUT.sprites.png`` and ``OUT.sprites.json``, for game engines.

The PNG holds every exported frame in a grid (``columns`` across, ``padding`` pixels
between frames and around the sheet, transparent); each frame's pixels are exactly those
of the PNG export's ``frames_q.png`` (the same :class:`~fdstudio.io.render.FrameRenderer`,
style and fixed view). The JSON is a TexturePacker "JSON (Hash)" atlas, the layout
Phaser (``load.atlas``), PixiJS (``Spritesheet``) and Godot's TexturePacker importers
read::

    {"frames": {"OUT_0000": {"frame": {"x": 2, "y": 2, "w": 256, "h": 256},
                             "rotated": false, "trimmed": false,
                             "spriteSourceSize": {"x": 0, "y": 0, "w": 256, "h": 256},
                             "sourceSize": {"w": 256, "h": 256}, "duration": 83}, …},
     "animations": {"OUT": ["OUT_0000", …]},
     "meta": {"app": "FD Studio", "version": "…", "image": "OUT.sprites.png",
              "format": "RGBA8888", "size": {"w": …, "h": …}, "scale": "1", "fps": 12}}

Frames are in order (a JSON object keeps its order, and the names sort in it too);
``duration`` (ms) is Aseprite's per-frame field; ``animations`` is PixiJS's list of a
named animation's frames.

The atlas is the sheet's companion file (:func:`companions`, declared on the writer with
:func:`fdstudio.io.atomic.with_companions`): it is refused without ``--force`` as the
sheet is, and the two are staged and committed together or not at all, so an atlas
always describes the sheet beside it.
"""

from __future__ import annotations

import json
import math
import os
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import numpy as np

from . import limits
from .anim_common import DRAWING_OPTIONS, LAYOUT_OPTIONS, WriterOption
from .atomic import staged_outputs, with_companions

__all__ = ["OPTIONS", "FORMAT_OPTIONS", "ENDING", "MAX_SHEET", "sheet_grid", "atlas_path",
           "companions", "build_sheet", "write_sprites", "write_job"]

#: The file name ending this writer is for (the atlas is ``…sprites.json`` beside it).
ENDING = ".sprites.png"

#: The largest sheet side written (GPU texture limits are 8192-16384 px): the one image
#: side, :data:`fdstudio.io.limits.MAX_SIDE` (a 16384² sheet peaks at 1.3 GB).
MAX_SHEET = limits.MAX_SIDE

#: This format's own options (beyond the drawing options and the layout).
FORMAT_OPTIONS: tuple[WriterOption, ...] = (
    WriterOption("columns", "int", 1, 1000, None,
                 "frames across the sheet (default: a near-square grid)"),
    WriterOption("padding", "int", 0, 256, 2,
                 "transparent pixels between frames and around the sheet"),
)

#: Every option this writer reads (one row each in the format table).
OPTIONS: tuple[WriterOption, ...] = (*DRAWING_OPTIONS, *FORMAT_OPTIONS, *LAYOUT_OPTIONS)


def sheet_grid(count: int, width: int, height: int, columns: int | None,
               padding: int) -> tuple[int, int, list[tuple[int, int]]]:
    """Sheet size and each frame's top-left corner: ``(sheet_w, sheet_h, [(x, y), …])``."""
    cols = columns or max(1, math.ceil(math.sqrt(count)))
    cols = min(cols, count)
    rows = math.ceil(count / cols)
    corners = [(padding + (k % cols) * (width + padding),
                padding + (k // cols) * (height + padding)) for k in range(count)]
    return (padding + cols * (width + padding), padding + rows * (height + padding), corners)


def atlas_path(path: str | os.PathLike[str]) -> Path:
    """The atlas written beside the sheet: ``OUT.sprites.png`` → ``OUT.sprites.json``."""
    p = Path(path)
    return p.with_name(_stem(p) + ".sprites.json")


def companions(target: str | os.PathLike[str], indices: Sequence[int] = (),
               options: object = None) -> list[Path]:
    """The files written beside the sheet ``target``: its atlas."""
    return [atlas_path(target)]


def _stem(path: Path) -> str:
    name = path.name
    return name[: -len(ENDING)] if name.lower().endswith(ENDING) else Path(name).stem


def _frame_pixels(prep, k: int) -> np.ndarray:
    """(h, w, 4) RGBA of exported frame k, drawn as the PNG export draws it."""
    from PySide6.QtGui import QPainter, QPainterPath

    from .anim_common import render_module

    render = render_module()
    polygon_from_points, thin_points = render.polygon_from_points, render.thin_points
    qimage_to_array = render.qimage_to_array

    renderer = prep.renderer
    z = prep.frames[k]
    if len(prep.groups) == 1 and len(prep.groups[0]) == 1:
        img = renderer.render(z)  # one contour: the very call of the PNG export
    else:
        img = renderer.new_image()
        painter = QPainter(img)
        if renderer.style.antialias:
            painter.setRenderHint(QPainter.RenderHint.Antialiasing)
        pts = renderer.mapping(z).points(z)
        painter.setPen(renderer._pen)
        painter.setBrush(renderer._brush)
        for group in prep.groups:
            qpath = QPainterPath()
            qpath.setFillRule(renderer._rule)
            for a, b in group:
                qpath.addPolygon(polygon_from_points(thin_points(pts[a:b])))
                qpath.closeSubpath()
            painter.drawPath(qpath)
        painter.end()
    return qimage_to_array(img, alpha=True)


def build_sheet(prep, image_name: str, stem: str) -> tuple[np.ndarray, dict[str, Any]]:
    """The sheet's RGBA pixels and its atlas, for sheet file ``image_name``."""
    from fdstudio import __version__

    from .export import ExportError

    padding = prep.opts.get("padding", 2)
    if isinstance(padding, bool) or not isinstance(padding, int) or not 0 <= padding <= 256:
        raise ExportError(f"padding must be a whole number of pixels 0-256, got {padding!r}")
    st = prep.style
    count = prep.frames.shape[0]
    sheet_w, sheet_h, corners = sheet_grid(count, st.width, st.height, prep.columns, padding)
    if max(sheet_w, sheet_h) > MAX_SHEET:
        raise ExportError(
            f"the sprite sheet would be {sheet_w}×{sheet_h} px, above {MAX_SHEET} px a side; "
            "use a smaller size, fewer frames (step) or other columns")
    sheet = np.zeros((sheet_h, sheet_w, 4), np.uint8)  # transparent padding
    for k, (x, y) in enumerate(corners):
        sheet[y : y + st.height, x : x + st.width] = _frame_pixels(prep, k)
    digits = max(4, len(str(max(prep.indices))))
    names = [f"{stem}_{q:0{digits}d}" for q in prep.indices]
    duration = int(round(1000 / prep.fps))
    atlas = {
        "frames": {
            name: {"frame": {"x": x, "y": y, "w": st.width, "h": st.height},
                   "rotated": False, "trimmed": False,
                   "spriteSourceSize": {"x": 0, "y": 0, "w": st.width, "h": st.height},
                   "sourceSize": {"w": st.width, "h": st.height}, "duration": duration}
            for name, (x, y) in zip(names, corners, strict=True)
        },
        "animations": {stem: names},
        "meta": {"app": "FD Studio", "version": __version__, "image": image_name,
                 "format": "RGBA8888", "size": {"w": sheet_w, "h": sheet_h}, "scale": "1",
                 "fps": prep.fps, "frameIndices": list(prep.indices)},
    }
    return sheet, atlas


def _atlas_bytes(atlas: dict[str, Any]) -> bytes:
    return (json.dumps(atlas, indent=1) + "\n").encode("utf-8")


def write_sprites(path: str | os.PathLike[str], frames: np.ndarray, descriptors=None,
                  options: Mapping[str, Any] | None = None, *, overwrite: bool = True) -> None:
    """Write ``OUT.sprites.png`` and its atlas ``OUT.sprites.json`` (see the module doc).

    ``descriptors`` is not used. The two files are one output: both are staged, then
    committed together (:func:`fdstudio.io.atomic.staged_outputs`), so an atlas never
    describes another sheet; with ``overwrite`` false an existing sheet *or* atlas is
    refused (:class:`~fdstudio.io.atomic.OutputExists`) and nothing is written.

    Raises
    ------
    ExportError for frames or options that cannot be drawn, or a sheet above
    :data:`MAX_SHEET` pixels a side.
    """
    from PIL import Image

    from .anim_common import prepare

    target = Path(path)
    sheet, atlas = build_sheet(prepare(frames, options), target.name, _stem(target))
    image = Image.fromarray(sheet, "RGBA")
    with staged_outputs([target, *companions(target)], overwrite=overwrite) as (png, js):
        image.save(png, format="PNG", compress_level=6)
        js.write_bytes(_atlas_bytes(atlas))


@with_companions(companions)
def write_job(job) -> None:
    """The writer for the format table's export driver: the sheet into ``job.paths[0]``,
    the atlas into its staged name (``job.path_of``); the driver commits both together."""
    from PIL import Image

    from .anim_common import prepare_job

    target = Path(job.targets[0])
    prep = prepare_job(job)
    sheet, atlas = build_sheet(prep, target.name, _stem(target))
    Image.fromarray(sheet, "RGBA").save(job.paths[0], format="PNG", compress_level=6)
    job.path_of(atlas_path(target)).write_bytes(_atlas_bytes(atlas))
    job.tick(len(prep.indices))
