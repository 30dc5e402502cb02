"""Reporting to the user: progress of long writers, and what a system error means.

- **Progress**: ``with progress(total, label) as bar: … bar.update()``. Nothing is shown
  unless a front end installed a display: the CLI does with :func:`terminal_progress`
  when stderr is a terminal; a dialog can install its own with
  :func:`set_progress_factory`. Re-exported by :mod:`fdstudio.io`; a module of its own
  so the writers that report (``vertex_data``) import it without importing the package.
- **System errors in words** (:func:`os_problem`, :func:`write_problem`,
  :func:`os_message`, :func:`shown_path`): the one table from an ``OSError``'s errno to a
  phrase a user can act on — "it is a folder, not a file", "the file name is 304 bytes
  long (at most 255 here)" — used by the CLI, the window and the API alike, naming the file
  the error is about (the companion an export wrote, not its main file; never a
  temporary name) and shortening a name too long to read.
"""

from __future__ import annotations

import contextlib
import errno
import os
import sys
import time
from collections.abc import Callable, Iterator
from pathlib import Path
from typing import TextIO

__all__ = ["Progress", "TerminalProgress", "ProgressFactory", "progress",
           "set_progress_factory", "terminal_progress", "os_problem", "write_problem",
           "os_message", "shown_path", "NAME_MAX"]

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


# -- system errors in words -------------------------------------------------------------

#: Longest file name (one path component, in bytes) most file systems allow, when the
#: system cannot say.
NAME_MAX = 255
#: Longest path most systems accept, when the system cannot say.
_PATH_MAX = 4096

#: errno → what it means for a file, without the file's name, where the system's own
#: words mislead or say nothing ("Is a directory" of the wrong file, "No such device or
#: address" for a FIFO, "File name too long" without how long); the others — "No space
#: left on device", "Read-only file system", "Permission denied", "Disk quota exceeded"
#: — say it already and are kept (:func:`os_problem`).
_WORDS: dict[int, str] = {
    errno.ENOENT: "no such file",
    errno.ENOTDIR: "a part of its path is not a folder",
    errno.EISDIR: "it is a folder, not a file",
    errno.ENXIO: "it is a FIFO (named pipe) or a device with nothing at the other end, "
                 "not a regular file",
    errno.ELOOP: "too many levels of symbolic links (a link that points to itself?)",
    errno.EXDEV: "it is on another file system",
    errno.EINVAL: "the name is not valid here",
}
#: ... and where writing gives them another meaning.
_WRITING: dict[int, str] = {
    errno.ENOENT: "its folder does not exist",
}


def _name_max(path: str) -> int:
    folder = os.path.dirname(path) or "."
    try:
        return int(os.pathconf(folder, "PC_NAME_MAX"))
    except (OSError, ValueError, AttributeError):
        return NAME_MAX


def _too_long(path: str | None) -> str:
    """ENAMETOOLONG in words: which part is too long, by how much."""
    if not path:
        return "the file name is too long"
    longest = max(Path(path).parts or (path,), key=lambda p: len(os.fsencode(p)))
    size = len(os.fsencode(longest))
    limit = _name_max(path)
    if size > limit:
        return f"the file name is {size:,} bytes long (at most {limit} here)"
    return f"the path is {len(os.fsencode(path)):,} bytes long (at most {_PATH_MAX:,})"


def os_problem(exc: OSError, writing: bool = False) -> str:
    """What ``exc`` means, in words and without the file's name: "a part of its path is
    not a folder", "the file name is 304 bytes long (at most 255 here)", "No space left on
    device" (the system's words where they are clear). An error without an errno (an
    ``OSError("message")`` a writer raised on purpose) is its own message."""
    code = exc.errno
    if code is None:
        return " ".join(str(exc).split()) or type(exc).__name__
    if code == errno.ENAMETOOLONG:
        return _too_long(None if exc.filename is None else os.fsdecode(exc.filename))
    words = (_WRITING if writing else {}).get(code) or _WORDS.get(code)
    if words is not None:
        return words
    return exc.strerror or os.strerror(code)


#: A part of a path longer than this is cut in its middle in messages.
LONG_NAME = 80


def shown_path(path: str | os.PathLike[str]) -> str:
    """A path as a message shows it: every part of it longer than :data:`LONG_NAME`
    characters cut in its middle, its suffix kept (``aaaa…aaaa.csv``: 40 characters
    before the cut, 8 after, then the suffix — the dotted end within the last 16), so a
    name of 300 characters is still recognisable on one line; any other path as it is."""
    text = os.fspath(path)
    if len(text) <= LONG_NAME:
        return text
    parts = []
    for part in text.split(os.sep):
        if len(part) > LONG_NAME:
            cut = part.find(".", len(part) - 16)  # the suffix, ".sprites.png" too
            stem, suffix = (part, "") if cut < 1 else (part[:cut], part[cut:])
            part = f"{stem[:40]}…{stem[-8:]}{suffix}"
        parts.append(part)
    return os.sep.join(parts)


def _concerned(exc: OSError, target: Path) -> Path:
    """The file ``exc`` is about, as the user knows it: the destination of a rename (an
    export's companion file: ``OUT.sprites.json``, not ``OUT.sprites.png``), else the file
    named; a temporary or staged file of :mod:`fdstudio.io.atomic` stands for the target
    of that name, next to ``target``."""
    from .atomic import STAGE_PREFIX, TMP_PREFIX

    for name in (exc.filename2, exc.filename):
        if name is None or isinstance(name, int):
            continue
        p = Path(os.fsdecode(name))
        if p.parent.name.startswith(STAGE_PREFIX):
            return target.parent / p.name
        if p.name.startswith(TMP_PREFIX):
            inner = p.name[len(TMP_PREFIX):].split(".", 1)[-1]
            inner = inner[: -len(".tmp")] if inner.endswith(".tmp") else inner
            return p.parent / inner if inner else target
        return p
    return target


def write_problem(exc: OSError, target: str | os.PathLike[str]) -> str:
    """"cannot write NAME: what went wrong" for an error writing ``target`` (or one of the
    files written with it): the file concerned named (see :func:`os_problem`), its name
    shortened when long (:func:`shown_path`)."""
    t = Path(target)
    if exc.errno is None:  # a writer's own sentence, about the target
        return f"cannot write {shown_path(t)}: {os_problem(exc)}"
    path = _concerned(exc, t)
    return f"cannot write {shown_path(path)}: {os_problem(exc, writing=True)}"


def os_message(exc: OSError) -> str:
    """One line for a system error that reached the top without a message of its own:
    "NAME: what went wrong" (no ``[Errno 36]``, the name shortened)."""
    if exc.errno is None:
        return os_problem(exc)
    name = exc.filename2 if exc.filename2 is not None else exc.filename
    if name is None or isinstance(name, int):
        return os_problem(exc)
    return f"{shown_path(os.fsdecode(name))}: {os_problem(exc)}"
