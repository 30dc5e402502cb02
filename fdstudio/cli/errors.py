"""Reporting: the one ``fdstudio: error:`` line (exit status 2) and what goes to stdout."""

from __future__ import annotations

import contextlib
import os
import sys

PROG = "fdstudio"


class CliError(Exception):
    """A problem to report as one ``fdstudio: error:`` line (exit status 2)."""


def shown(text: str, limit: int = 40) -> str:
    """A value as quoted in a message: repr, cut to ``limit`` characters."""
    r = repr(text)
    return r if len(r) <= limit else r[: limit - 1] + "…"


def one_line(text: object) -> str:
    # one line, and a readable one: a pasted 5,000-digit value is not echoed whole
    line = " ".join(str(text).split()) or "unknown error"
    return line if len(line) <= 400 else line[:399] + "…"


def error(message: object) -> None:
    """Write the one ``fdstudio: error:`` line. A system error that reached the top
    without words of its own is put in words (:func:`fdstudio.io.reporting.os_message`:
    "NAME: the file name is 304 bytes long (at most 255 here)", never "[Errno 36]")."""
    if isinstance(message, OSError) and message.errno is not None:
        from fdstudio.io.reporting import os_message

        message = os_message(message)
    sys.stderr.write(f"{PROG}: error: {one_line(message)}\n")
    sys.stderr.flush()


def say(text: str) -> None:
    """Print to stdout, replacing what its encoding cannot show instead of failing.

    A closed stdout (``>&-``), a full one (``>/dev/full``) or a closed pipe does not make
    a command that did its work fail: the report is dropped (see :func:`quiet_stdout`).
    """
    out = sys.stdout
    if out is None:  # started with stdout closed
        return
    try:
        try:
            out.write(text + "\n")
        except UnicodeEncodeError:
            enc = getattr(out, "encoding", None) or "ascii"
            out.write(text.encode(enc, "replace").decode(enc) + "\n")
        out.flush()
    except (OSError, ValueError):
        quiet_stdout()


def quiet_stdout() -> None:
    """Point stdout at /dev/null, so what is still buffered cannot fail at exit."""
    try:
        fd = os.open(os.devnull, os.O_WRONLY)
        os.dup2(fd, 1)
        os.close(fd)
    except OSError:
        pass
    with contextlib.suppress(Exception):
        sys.stdout = open(os.devnull, "w")  # for the life of the process
