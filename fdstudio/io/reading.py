"""The one way FD Studio reads an input file: regular files only, never past a cap.

Every reader (points, frames, SVG, raster images, projects, autosave recovery) takes its
bytes from :func:`read_file`, so the rules hold for all of them at once:

- **Regular files only, refused before opening.** ``open()`` on a FIFO blocks until a
  writer appears, a character device (``/dev/zero``, a tty) never ends, a socket cannot
  be opened at all: ``mkfifo p.csv; fdstudio info p.csv`` used to hang forever. The
  path is ``os.stat``-ed first and anything but ``S_ISREG`` is refused with a message
  naming its kind.
- **No race.** The path could be swapped for a FIFO between the check and the open, so
  the file is opened with ``O_NONBLOCK`` (an open that cannot block, even on a FIFO)
  and checked again with ``os.fstat`` on the descriptor actually read.
- **The size cap is enforced twice**: on the size ``fstat`` reports, before a byte is
  read, and on the bytes read (at most ``limit + 1``), should the file grow meanwhile.

Problems are raised as :class:`ReadError`, whose ``problem`` is a short phrase without
the file name; each reader wraps it in its own error type (InputError, SvgError,
ProjectError …) with the name shown the way that reader names files.
"""

from __future__ import annotations

import hashlib
import os
import stat
from dataclasses import dataclass

__all__ = ["ReadError", "FileSignature", "HugeInt", "MAX_JSON_INT_DIGITS", "file_kind",
           "read_file", "read_file_signed", "signature_of", "json_int", "find_huge_int"]

#: Longest whole number a JSON reader converts. Longer ones become :class:`HugeInt`
#: markers, so the reader can name the field instead of Python's digit-limit error
#: ("use sys.set_int_max_str_digits()"); no value FD Studio reads needs more than 20.
MAX_JSON_INT_DIGITS = 40

_OPEN_FLAGS = (os.O_RDONLY | getattr(os, "O_NONBLOCK", 0) | getattr(os, "O_CLOEXEC", 0)
               | getattr(os, "O_NOCTTY", 0) | getattr(os, "O_BINARY", 0))
_CHUNK = 1 << 20


class ReadError(OSError):
    """A file that is not read; ``problem`` says why in a few words (no file name).

    ``kind`` is a short tag tests and callers can switch on: ``"missing"``, ``"folder"``,
    ``"special"``, ``"too-large"``, ``"permission"``, ``"empty"`` or ``"os"``.
    """

    def __init__(self, problem: str, kind: str = "os") -> None:
        super().__init__(problem)
        self.problem = problem
        self.kind = kind

    def __str__(self) -> str:
        return self.problem


@dataclass(frozen=True)
class FileSignature:
    """What a file was when it was read or written: size, mtime (ns) and SHA-256.

    Used to notice that a project changed on disk behind the window's back (another
    window, another program): size and mtime are the cheap test, the hash settles it
    when only the mtime moved (a ``touch``, a copy that preserved the bytes).
    """

    size: int
    mtime_ns: int
    sha256: str


def file_kind(mode: int) -> str:
    """A human name for the file type in ``st_mode`` ("a FIFO (named pipe)", …)."""
    if stat.S_ISDIR(mode):
        return "a folder"
    if stat.S_ISFIFO(mode):
        return "a FIFO (named pipe)"
    if stat.S_ISSOCK(mode):
        return "a socket"
    if stat.S_ISCHR(mode):
        return "a character device"
    if stat.S_ISBLK(mode):
        return "a block device"
    if stat.S_ISREG(mode):
        return "a regular file"
    return "a special file"


def _not_regular(mode: int) -> ReadError:
    if stat.S_ISDIR(mode):
        return ReadError("is a folder, not a file", "folder")
    return ReadError(f"is {file_kind(mode)}, not a regular file (refused: reading it could "
                     "block forever)", "special")


def _too_large(size: int | None, limit: int) -> ReadError:
    cap = _human(limit)
    if size is None:
        return ReadError(f"file too large (the limit is {cap})", "too-large")
    return ReadError(f"file too large ({size:,} bytes; the limit is {cap})", "too-large")


def _human(n: int) -> str:
    if n >= 2**20:
        return f"{n / 2**20:.1f} MiB".replace(".0 MiB", " MiB")
    return f"{n:,} bytes"


def _os_problem(exc: OSError) -> ReadError:
    if isinstance(exc, FileNotFoundError):
        return ReadError("no such file", "missing")
    if isinstance(exc, PermissionError):
        return ReadError("permission denied", "permission")
    if isinstance(exc, NotADirectoryError):
        return ReadError("no such file (a part of the path is not a folder)", "missing")
    if isinstance(exc, IsADirectoryError):
        return ReadError("is a folder, not a file", "folder")
    from .reporting import os_problem  # the one errno → words table

    return ReadError(f"cannot read it: {os_problem(exc)}", "os")


def read_file_signed(path: str | os.PathLike[str], limit: int, *, allow_empty: bool = True
                     ) -> tuple[bytes, FileSignature]:
    """:func:`read_file`, with the :class:`FileSignature` of what was read."""
    data, st = _read(path, limit, allow_empty)
    return data, FileSignature(st.st_size, st.st_mtime_ns, hashlib.sha256(data).hexdigest())


def read_file(path: str | os.PathLike[str], limit: int, *, allow_empty: bool = True) -> bytes:
    """The bytes of the regular file ``path``, at most ``limit`` of them.

    Parameters
    ----------
    path : the file (symbolic links are followed; the target must be a regular file).
    limit : the largest size accepted, in bytes.
    allow_empty : False refuses an empty file (``kind = "empty"``).

    Raises
    ------
    ReadError
        Missing, a folder, a FIFO/device/socket (refused before opening, so nothing
        blocks), unreadable, larger than ``limit``, or empty when not allowed.
    """
    return _read(path, limit, allow_empty)[0]


def _read(path: str | os.PathLike[str], limit: int, allow_empty: bool
          ) -> tuple[bytes, os.stat_result]:
    try:
        st = os.stat(path)
    except (OSError, ValueError) as exc:  # ValueError: a NUL byte in the path
        if isinstance(exc, ValueError):
            raise ReadError("the file name is not valid", "missing") from None
        raise _os_problem(exc) from None
    if not stat.S_ISREG(st.st_mode):
        raise _not_regular(st.st_mode)
    if st.st_size > limit:
        raise _too_large(st.st_size, limit)
    try:
        fd = os.open(path, _OPEN_FLAGS)
    except OSError as exc:
        raise _os_problem(exc) from None
    try:
        st = os.fstat(fd)  # the file actually opened: it may have been swapped meanwhile
        if not stat.S_ISREG(st.st_mode):
            raise _not_regular(st.st_mode)
        if st.st_size > limit:
            raise _too_large(st.st_size, limit)
        parts: list[bytes] = []
        got = 0
        while got <= limit:
            piece = os.read(fd, min(_CHUNK, limit + 1 - got))
            if not piece:
                break
            parts.append(piece)
            got += len(piece)
    except OSError as exc:
        if isinstance(exc, ReadError):
            raise
        raise _os_problem(exc) from None
    finally:
        os.close(fd)
    if got > limit:  # it grew while we read
        raise _too_large(None, limit)
    data = b"".join(parts)
    if not data and not allow_empty:
        raise ReadError("the file is empty", "empty")
    return data, st


def signature_of(path: str | os.PathLike[str], limit: int) -> FileSignature | None:
    """The signature of ``path`` now, or None when it is gone or cannot be read."""
    try:
        return read_file_signed(path, limit)[1]
    except ReadError:
        return None


class HugeInt:
    """A JSON whole number too long to convert; ``digits`` is its length."""

    __slots__ = ("digits",)

    def __init__(self, digits: int) -> None:
        self.digits = digits

    def __repr__(self) -> str:
        return f"<a whole number of {self.digits:,} digits>"


def json_int(text: str) -> int | HugeInt:
    """``parse_int`` for :func:`json.loads`: an int, or a :class:`HugeInt` marker."""
    digits = len(text.lstrip("-"))
    if digits > MAX_JSON_INT_DIGITS:
        return HugeInt(digits)
    return int(text)


def find_huge_int(value: object, where: str = "") -> tuple[str, HugeInt] | None:
    """The first :class:`HugeInt` in a parsed JSON value, with its path (``settings.nu``,
    ``shapes.start[3][0]``), or None."""
    stack: list[tuple[str, object]] = [(where, value)]
    while stack:
        path, v = stack.pop()
        if isinstance(v, HugeInt):
            return path or "the value", v
        if isinstance(v, dict):
            stack.extend((f"{path}.{k}" if path else str(k), x)
                         for k, x in reversed(list(v.items())))
        elif isinstance(v, list):
            stack.extend((f"{path}[{i}]", x) for i, x in reversed(list(enumerate(v))))
    return None
