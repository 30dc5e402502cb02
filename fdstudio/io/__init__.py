"""Readers and writers: projects, points, SVG, images, glyphs and frame exports.

Three extension points keep the CLI and the GUI free of per-format code:

- **shape loaders** — :func:`register_loader` (by file extension) and
  :func:`register_scheme` (``glyph:A``-style specs), used by :func:`load_shape`;
- **frame writers** — :func:`register_writer`, used by :func:`write_frames` and so by
  ``fdstudio export -o OUT.ext``. A writer is ``fn(path, frames, descriptors,
  options)``: ``frames`` and ``descriptors`` are complex (Q+1, N) arrays (descriptors in
  FFT order), ``options`` a JSON-able dict of how they were made (the CLI's
  ``-O KEY=VALUE`` settings arrive as ``options["writer_options"]``). It must write through
  :func:`atomic_write` (or, for a folder of files, write each file that way);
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
import importlib
import os
import sys
import time
from collections.abc import Callable, Iterator, Mapping
from pathlib import Path
from typing import Any, TextIO

import numpy as np

from .atomic import OutputExists, atomic_write, check_output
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
    "Writer",
    "register_writer",
    "writer_extensions",
    "writer_description",
    "get_writer",
    "writer_for",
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

#: ``fn(path, frames, descriptors, options) -> None``.
Writer = Callable[[Path, np.ndarray, np.ndarray, Mapping[str, Any]], None]

_WRITERS: dict[str, tuple[Writer | str, str]] = {}


def _norm_ext(ext: str) -> str:
    ext = ext.strip().lower()
    if not ext:
        raise ValueError("an extension is needed, e.g. '.png'")
    return ext if ext.startswith(".") else "." + ext


def register_writer(ext: str, fn: Writer | str, description: str = "") -> None:
    """Write frame sequences to files ending in ``ext`` with ``fn``.

    Parameters
    ----------
    ext : the ending, with or without the dot, any case (``".gif"``); several parts are
        allowed (``".sheet.png"``) and the longest registered ending of a name wins. A
        later registration for the same ending replaces the earlier one.
    fn : ``fn(path, frames, descriptors, options)``, or ``"package.module:function"`` to
        import it on first use (keeps Pillow or imageio out of start-up).
    description : one line for ``--help`` and file dialogs ("animated GIF").
    """
    _WRITERS[_norm_ext(ext)] = (fn, description)


def writer_extensions() -> tuple[str, ...]:
    """The output extensions :func:`write_frames` knows, sorted."""
    return tuple(sorted(_WRITERS))


def writer_description(ext: str) -> str:
    """The one-line description registered with a writer ("" if none)."""
    return _WRITERS.get(_norm_ext(ext), (None, ""))[1]


def _resolve_writer(key: str) -> Writer:
    fn, _ = _WRITERS[key]
    if callable(fn):
        return fn
    module, _, attr = fn.partition(":")
    try:
        return getattr(importlib.import_module(module), attr)
    except (ImportError, AttributeError) as exc:
        raise InputError(f"the {key} writer is not available ({exc})") from None


def get_writer(ext: str) -> Writer:
    """The writer registered for exactly the ending ``ext``, importing a lazy one.

    Raises
    ------
    InputError
        No writer for ``ext``, or its module cannot be imported.
    """
    key = _norm_ext(ext)
    if key not in _WRITERS:
        known = ", ".join(writer_extensions())
        raise InputError(f"cannot write {key} files (known: {known})")
    return _resolve_writer(key)


def writer_for(path: str | os.PathLike[str]) -> tuple[str, Writer]:
    """The writer for a file name, by its longest registered ending.

    ``frames.sheet.png`` picks ``.sheet.png`` when one is registered, else ``.png``.

    Returns
    -------
    (ending, writer)

    Raises
    ------
    InputError
        The name has no ending any writer is registered for.
    """
    name = Path(path).name.lower()
    hits = [e for e in _WRITERS if name.endswith(e) and len(name) > len(e)]
    if not hits:
        known = ", ".join(writer_extensions())
        ext = Path(name).suffix
        what = f"{ext} files" if ext else "a file without an extension"
        raise InputError(f"{Path(path)}: cannot write {what} (known: {known})")
    key = max(hits, key=len)
    return key, _resolve_writer(key)


def write_frames(
    path: str | os.PathLike[str],
    frames: np.ndarray,
    descriptors: np.ndarray | None = None,
    options: Mapping[str, Any] | None = None,
) -> Path:
    """Write a frame sequence with the writer registered for ``path``'s extension.

    Parameters
    ----------
    path : destination; its extension picks the writer.
    frames : complex (Q+1, N).
    descriptors : complex (Q+1, N) in FFT order; ``fft(frames)/N`` when None.
    options : JSON-able description of how the frames were made (stored where the
        format can hold it).

    Returns
    -------
    Path
        The path written.
    """
    p = Path(path)
    _, writer = writer_for(p)
    f = np.asarray(frames, dtype=complex)
    d = np.fft.fft(f, axis=-1) / f.shape[-1] if descriptors is None else descriptors
    writer(p, f, np.asarray(d, dtype=complex), dict(options or {}))
    return p


def _register_builtins() -> None:
    from . import vertex_data as points

    register_writer(".npz", points.write_frames_npz, "NumPy archive: frames, descriptors, k")
    register_writer(".csv", points.write_frames_csv, "table frame,vertex,x,y")
    register_writer(".json", points.write_frames_json, "JSON: k, frames, descriptors")
    try:
        from . import importers
    except ModuleNotFoundError as exc:  # pragma: no cover - a build without the importers
        if exc.name != f"{__name__}.importers":
            raise
    else:
        importers.register_all()  # .svg, raster images and glyph:TEXT, imported lazily
    from . import export_formats  # noqa: F401  .png/.svg/.gif/.mp4/.pdf (Qt loads on use)


_register_builtins()
