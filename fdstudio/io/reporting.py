"""Progress reporting for long writers: ``with progress(total, label) as bar: … bar.update()``.

Nothing is shown unless a front end installed a display: the CLI does with
:func:`terminal_progress` when stderr is a terminal; a dialog can install its own with
:func:`set_progress_factory`. Re-exported by :mod:`fdstudio.io`; a module of its own so
the writers that report (``vertex_data``) import it without importing the package.
"""

from __future__ import annotations

import contextlib
import sys
import time
from collections.abc import Callable, Iterator
from typing import TextIO

__all__ = ["Progress", "TerminalProgress", "ProgressFactory", "progress",
           "set_progress_factory", "terminal_progress"]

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
