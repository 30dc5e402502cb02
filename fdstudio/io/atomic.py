"""Atomic file writes: the one code path every writer in FD Studio goes through.

CLI exports, the image/animation exporters and project saves outside Qt all call
:func:`atomic_write`. The data goes to a temporary file in the destination's folder,
is flushed and fsync'ed, and only then renamed over the destination with
:func:`os.replace` (atomic on POSIX and on Windows for files on one volume). A write
that fails or is interrupted removes its temporary file and leaves any old file
untouched, so a reader never sees half a file.
"""

from __future__ import annotations

import contextlib
import os
import tempfile
from collections.abc import Callable
from pathlib import Path
from typing import BinaryIO

__all__ = ["OutputExists", "atomic_write", "check_output"]


class OutputExists(FileExistsError):
    """The output file exists and overwriting was not asked for.

    The message is meant for the user; ``path`` is the file concerned.
    """

    def __init__(self, message: str, path: str | os.PathLike[str] | None = None) -> None:
        super().__init__(message)
        self.path = None if path is None else Path(path)

    def __str__(self) -> str:
        return str(self.args[0])


def _umask() -> int:
    """The process umask, read without changing it where the system allows."""
    try:
        with open("/proc/self/status", encoding="ascii") as fh:
            for line in fh:
                if line.startswith("Umask:"):
                    return int(line.split()[1], 8)
    except (OSError, ValueError):
        pass
    mask = os.umask(0o022)  # no way to read it otherwise; restored at once
    os.umask(mask)
    return mask


def check_output(
    path: str | os.PathLike[str], force: bool = False, hint: str = "use --force to overwrite"
) -> Path:
    """Refuse an output path that cannot or should not be written, before any work is done.

    Parameters
    ----------
    path : the file about to be written.
    force : allow replacing an existing file.
    hint : what the message tells the user to do about an existing file.

    Returns
    -------
    Path
        ``path`` as a :class:`~pathlib.Path`.

    Raises
    ------
    OutputExists
        ``path`` exists and ``force`` is false.
    IsADirectoryError
        ``path`` is a folder.
    FileNotFoundError
        The folder ``path`` would go in does not exist.
    """
    p = Path(path)
    if p.is_dir():
        raise IsADirectoryError(f"{p} is a folder, not a file")
    if p.exists() or p.is_symlink():
        if not force:
            raise OutputExists(f"{p} already exists ({hint})", p)
    parent = p.parent if str(p.parent) else Path(".")
    if not parent.is_dir():
        raise FileNotFoundError(f"cannot write {p}: the folder {parent} does not exist")
    return p


def atomic_write(
    path: str | os.PathLike[str],
    data: bytes | bytearray | memoryview | Callable[[BinaryIO], object],
    *,
    overwrite: bool = True,
) -> Path:
    """Write a file all at once or not at all.

    Parameters
    ----------
    path : the destination file.
    data : the bytes to write, or a callable ``write(file)`` that writes into the binary
        file object it is given (for writers such as :func:`numpy.savez` or Pillow's
        ``Image.save`` that want a file). Whatever the callable returns is ignored.
    overwrite : replace an existing file (the default). When false, an existing file is
        refused with :class:`OutputExists` — checked once more at the last moment, so a
        file that appeared while the data was being produced is not clobbered.

    Returns
    -------
    Path
        The path written.

    Raises
    ------
    OutputExists
        ``overwrite`` is false and ``path`` exists.
    OSError
        The folder is missing or not writable, the disk is full, …; the destination is
        then untouched and no temporary file is left behind.
    Exception
        Anything the ``data`` callable raises, with the same guarantees.
    """
    dest = Path(path)
    folder = dest.parent if str(dest.parent) else Path(".")
    if not overwrite and (dest.exists() or dest.is_symlink()):
        raise OutputExists(f"{dest} already exists", dest)
    try:
        mode = dest.stat().st_mode & 0o7777  # keep an existing file's permissions
    except OSError:
        mode = 0o666 & ~_umask()
    fd, tmp_name = tempfile.mkstemp(prefix=f".{dest.name}.", suffix=".tmp", dir=folder)
    tmp = Path(tmp_name)
    try:
        with os.fdopen(fd, "wb") as fh:
            if callable(data):
                data(fh)
            else:
                fh.write(data)
            fh.flush()
            os.fsync(fh.fileno())
        os.chmod(tmp, mode)
        if not overwrite and (dest.exists() or dest.is_symlink()):
            raise OutputExists(f"{dest} already exists", dest)
        os.replace(tmp, dest)
    except BaseException:
        with contextlib.suppress(OSError):
            tmp.unlink()
        raise
    _fsync_folder(folder)
    return dest


def _fsync_folder(folder: Path) -> None:
    """Make the rename itself durable (POSIX); a no-op where folders cannot be opened."""
    if os.name != "posix":
        return
    try:
        fd = os.open(folder, os.O_RDONLY)
    except OSError:
        return
    try:
        os.fsync(fd)
    except OSError:
        pass
    finally:
        os.close(fd)
