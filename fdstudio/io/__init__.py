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

import contextlib
import os
import sys
import time
from collections.abc import Callable, Iterator, Mapping
from pathlib import Path
from typing import Any, TextIO

import numpy as np

from .atomic import OutputExists, atomic_write, check_output
from .formats import FORMATS
from .points import InputError, read_frames, read_points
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

# -- progress ----------------------------------------------------------------------


class Progress:
    """A progress reporter that shows nothing; the interface every reporter has.

    Use as a context manager; call :meth:`update` as work gets done.
    """

    def __init__(self, total: int, label: str = "") -> None:
        self.total = max(0, int(total))
        self.label = label
        self.done = 0

    def update(self, n: int = 1) -> None:
        """Record ``n`` more units of work done."""
        self.done += int(n)

    def close(self) -> None:
        """The work is over (or abandoned): remove whatever was shown."""

    def __enter__(self) -> Progress:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


class TerminalProgress(Progress):
    """A one-line text bar, redrawn in place with ``\\r`` and erased when closed.

    Nothing is drawn for work that ends within ``delay`` seconds, and redraws are at
    most every ``interval`` seconds, so short exports stay silent and long ones cost
    nothing measurable.
    """

    def __init__(
        self,
        total: int,
        label: str = "",
        stream: TextIO | None = None,
        delay: float = 0.3,
        interval: float = 0.1,
        width: int = 28,
    ) -> None:
        super().__init__(total, label)
        self.stream = sys.stderr if stream is None else stream
        self.delay = delay
        self.interval = interval
        self.width = width
        self._start = time.monotonic()
        self._last = -1e9
        self._shown = 0

    def update(self, n: int = 1) -> None:
        super().update(n)
        now = time.monotonic()
        if now - self._start < self.delay:
            return
        if now - self._last < self.interval and self.done < self.total:
            return
        self._last = now
        self._draw()

    def _draw(self) -> None:
        frac = min(1.0, self.done / self.total) if self.total else 1.0
        fill = int(round(frac * self.width))
        bar = "#" * fill + "-" * (self.width - fill)
        text = f"{self.label} [{bar}] {100 * frac:3.0f}% {self.done}/{self.total}"
        pad = max(0, self._shown - len(text))
        self.stream.write("\r" + text + " " * pad)
        self.stream.flush()
        self._shown = len(text)

    def close(self) -> None:
        if self._shown:
            self.stream.write("\r" + " " * self._shown + "\r")
            self.stream.flush()
            self._shown = 0


ProgressFactory = Callable[[int, str], Progress]
_progress_factory: ProgressFactory = Progress


def progress(total: int, label: str = "") -> Progress:
    """A reporter for ``total`` units of work, from the installed factory (silent by default).

    Examples
    --------
    >>> with progress(len(frames), "writing PNG") as bar:  # doctest: +SKIP
    ...     for frame in frames:
    ...         ...
    ...         bar.update()
    """
    return _progress_factory(total, label)


def set_progress_factory(factory: ProgressFactory | None) -> ProgressFactory:
    """Install ``factory(total, label) -> Progress`` (None: silent); return the previous one."""
    global _progress_factory
    previous = _progress_factory
    _progress_factory = Progress if factory is None else factory
    return previous


@contextlib.contextmanager
def terminal_progress(stream: TextIO | None = None) -> Iterator[bool]:
    """Show :class:`TerminalProgress` bars on ``stream`` (stderr) while inside, if it is a TTY.

    Yields whether bars are shown; when piped or redirected nothing is printed.
    """
    out = sys.stderr if stream is None else stream
    try:
        tty = bool(out.isatty())
    except (AttributeError, ValueError, OSError):
        tty = False
    if not tty:
        yield False
        return
    previous = set_progress_factory(lambda total, label: TerminalProgress(total, label, out))
    try:
        yield True
    finally:
        set_progress_factory(previous)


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
