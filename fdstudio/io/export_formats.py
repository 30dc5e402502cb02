"""The image and animation exporters, plugged into the writer registry of ``fdstudio.io``.

Importing this module registers (``fdstudio export -o OUT.ext`` then knows them):

- ``.png`` — a PNG sequence ``OUT_0000.png`` … (``OUT.sheet.png``: a contact sheet);
- ``.svg`` — an SVG sequence ``OUT_0000.svg`` … (``OUT.sheet.svg``: a contact sheet);
- ``.gif`` — an animated GIF; ``.mp4`` — a video (needs the ``video`` extra);
- ``.pdf`` — a contact sheet.

It is light to import (Qt and Pillow load on first use). Every writer is
``fn(path, frames, descriptors, options)`` and goes through
:func:`fdstudio.io.export.export_frames`, the same code path as File ▸ Export….
``options`` may carry drawing choices — ``width``, ``height``, ``margin``,
``stroke``, ``stroke_width``, ``fill``, ``background`` (``"none"`` = transparent),
``fill_rule``, ``fps``, ``first``, ``last``, ``step``, ``fixed_view``, ``columns``,
``labels``, ``loop`` — and ``force`` (replace existing numbered frame files; the CLI has
already refused an existing single OUT file unless ``--force``). Other keys (how the
frames were made) are ignored.
"""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path
from typing import Any

import numpy as np

from . import progress as _progress
from . import register_writer

__all__ = ["write_png", "write_svg", "write_gif", "write_mp4", "write_pdf", "options_from"]

_STYLE_KEYS = ("width", "height", "margin", "stroke", "stroke_width", "fill", "background",
               "fill_rule", "antialias")
_EXPORT_KEYS = ("first", "last", "step", "fps", "fixed_view", "columns", "labels", "loop")


def options_from(options: Mapping[str, Any] | None, single_file: bool):
    """:class:`fdstudio.io.export.ExportOptions` from a writer's ``options`` dict."""
    from .export import ExportOptions
    from .render import Style

    opts = dict(options or {})
    opts.update(opts.pop("writer_options", None) or {})  # the CLI's -O KEY=VALUE settings
    if "size" in opts:  # -O size=512: a square image
        opts.setdefault("width", opts["size"])
        opts.setdefault("height", opts["size"])
    kw_style = {k: opts[k] for k in _STYLE_KEYS if k in opts}
    if "margin" not in kw_style:  # 3 % of the smaller side (24 px at the default 800)
        side = min(int(kw_style.get("width", 800)), int(kw_style.get("height", 800)))
        kw_style["margin"] = max(1.0, round(0.03 * side))
    style = Style(**kw_style)
    kw = {k: opts[k] for k in _EXPORT_KEYS if k in opts}
    # a single OUT was checked by the caller (``check_output(out, force)``) before any
    # work; numbered sequence files are checked here and kept unless forced
    overwrite = True if single_file else bool(opts.get("force", False))
    return ExportOptions(style=style, overwrite=overwrite, **kw)


def _run(path: Path, frames: np.ndarray, options: Mapping[str, Any] | None, fmt: str,
         single_file: bool) -> None:
    from .export import export_frames

    opts = options_from(options, single_file)
    with _progress(int(np.shape(frames)[0]), f"writing {Path(path).name}") as bar:
        def tick(done: int, total: int) -> bool:
            bar.update(done - bar.done)
            return True

        export_frames(frames, path, fmt, opts, tick)


def _sheet_or(path: Path, ending: str) -> bool:
    return Path(path).name.lower().endswith(ending)


def write_png(path, frames, descriptors=None, options=None) -> None:
    """PNG sequence ``stem_0000.png`` …, or a contact sheet for ``*.sheet.png``."""
    if _sheet_or(path, ".sheet.png"):
        _run(path, frames, options, "sheet-png", True)
    else:
        _run(path, frames, options, "png", False)


def write_svg(path, frames, descriptors=None, options=None) -> None:
    """SVG sequence ``stem_0000.svg`` …, or a contact sheet for ``*.sheet.svg``."""
    if _sheet_or(path, ".sheet.svg"):
        _run(path, frames, options, "sheet-svg", True)
    else:
        _run(path, frames, options, "svg", False)


def write_gif(path, frames, descriptors=None, options=None) -> None:
    """Animated GIF (Pillow), looping, at ``fps`` (default 12)."""
    _run(path, frames, options, "gif", True)


def write_mp4(path, frames, descriptors=None, options=None) -> None:
    """H.264 MP4 through imageio-ffmpeg (the optional ``video`` extra)."""
    _run(path, frames, options, "mp4", True)


def write_pdf(path, frames, descriptors=None, options=None) -> None:
    """A contact sheet of all frames as one vector PDF page."""
    _run(path, frames, options, "sheet-pdf", True)


register_writer(".png", write_png, "PNG sequence OUT_0000.png … (OUT.sheet.png: contact sheet)")
register_writer(".svg", write_svg, "SVG sequence OUT_0000.svg … (OUT.sheet.svg: contact sheet)")
register_writer(".gif", write_gif, "animated GIF")
register_writer(".mp4", write_mp4, "MP4 video (needs the video extra: imageio-ffmpeg)")
register_writer(".pdf", write_pdf, "contact sheet of all frames, vector PDF")
