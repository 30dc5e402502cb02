"""Readers and writers: projects, points, SVG, images, glyphs and frame exports.

Three extension points keep the CLI and the GUI free of per-format code:

- **shape loaders** — :func:`register_loader` (by file extension) and
  :func:`register_scheme` (``glyph:A``-style specs), used by :func:`load_shape`;
- **output formats** — one table, :data:`fdstudio.io.formats.FORMATS` (key, label,
  suffixes, kind, writer, options with their types and ranges), read by the CLI, the
  export dialog and :func:`fdstudio.io.export.export_frames`; :func:`write_frames` is
  the short way to use it. Its module docstring has the "add a format" checklist;
- **progress** — a writer with a long loop calls ``with progress(total, label) as bar:
  … bar.update()``. Nothing is shown unless a front end installed a display: the CLI
  does with :func:`terminal_progress` when stderr is a terminal; a dialog can install
  its own with :func:`set_progress_factory`.

Errors: :class:`InputError` (a ``ValueError``) for anything wrong with what the user
gave, with a one-line message naming the file; :class:`OutputExists` for an output
that exists when overwriting was not asked for.
"""

from __future__ import annotations

import os
from collections.abc import Mapping
from pathlib import Path
from typing import Any

import numpy as np

from .atomic import OutputExists, atomic_write, check_output
from .formats import FORMATS
from .points import InputError, read_frames, read_points
from .reporting import (  # re-exported: fdstudio.io.progress is the writers' entry
    Progress,
    ProgressFactory,  # noqa: F401 (re-exported)
    TerminalProgress,
    progress,
    set_progress_factory,
    terminal_progress,
)
from .shapes import (
    load_shape,
    loader_extensions,
    register_loader,
    register_scheme,
    scheme_names,
    spec_kind,
)

__all__ = [
    "InputError",
    "OutputExists",
    "atomic_write",
    "check_output",
    "read_points",
    "read_frames",
    "load_shape",
    "spec_kind",
    "register_loader",
    "register_scheme",
    "loader_extensions",
    "scheme_names",
    "FORMATS",
    "write_frames",
    "Progress",
    "TerminalProgress",
    "progress",
    "set_progress_factory",
    "terminal_progress",
]

# -- frame writers -----------------------------------------------------------------


def write_frames(
    path: str | os.PathLike[str],
    frames: np.ndarray,
    descriptors: np.ndarray | None = None,
    options: Mapping[str, Any] | None = None,
    *,
    overwrite: bool = False,
    meta: Mapping[str, Any] | None = None,
) -> list[Path]:
    """Write a frame sequence in the format its file name asks for (:data:`FORMATS`).

    Parameters
    ----------
    path : destination; its suffix picks the format (``.png`` a sequence
        ``stem_0000.png`` …, ``.sheet.png`` a contact sheet, ``.gif``, ``.npz`` …).
    frames : complex (Q+1, N).
    descriptors : complex (Q+1, N) in FFT order, stored by the vertex-data formats;
        ``fft(frames)/N`` when None.
    options : the format's options by name (``{"width": 320, "fps": 24}``), checked
        against its table.
    overwrite : replace existing files.
    meta : how the frames were made, stored where the format can hold it.

    Returns
    -------
    list of Path
        The files written.

    Raises
    ------
    InputError
        An unknown suffix or option, a value out of range (one line).
    OutputExists
        A file exists and ``overwrite`` is false.
    """
    from .export import export_frames, options_from
    from .formats import detect_format

    row = detect_format(path)
    opts = options_from(row, options or {}, overwrite=overwrite, meta=dict(meta or {}))
    return export_frames(frames, path, row.key, opts, descriptors=descriptors)


def _register_builtins() -> None:
    try:
        from . import importers
    except ModuleNotFoundError as exc:  # pragma: no cover - a build without the importers
        if exc.name != f"{__name__}.importers":
            raise
    else:
        importers.register_all()  # .svg, raster images and glyph:TEXT, imported lazily


_register_builtins()
