"""Atomic outputs: the one mechanism every file FD Studio writes goes through.

Every output is first written under a temporary name in the destination's folder and
put in place only after it was written completely (and, for encoders, checked):

- :func:`atomic_write` — one file from bytes or a ``write(file)`` callable;
- :func:`staged_outputs` — several files (a PNG sequence) or one file that an external
  encoder writes by name (ffmpeg): a private staging folder in the destination folder,
  whose files are moved into place together at the end.

Guarantees, the same for both:

- **nothing half-written**: a write that fails, is cancelled or is interrupted
  (``KeyboardInterrupt``; the CLI turns SIGTERM and SIGHUP into the same) removes its
  temporary file or folder and leaves any old file untouched;
- **no overwrite without asking**: with ``overwrite=False`` the check holds at the moment
  the file is put in place — :func:`os.link` of the finished file to the destination
  fails if a file appeared there meanwhile (an ``O_EXCL`` reservation where the file
  system has no hard links) — not only before the work starts;
- **permissions**: a new file gets ``0o666 & ~umask``; a replaced file keeps its
  permission bits but never the setuid, setgid or sticky bit;
- **leftovers are recognisable**: temporary names are ``.fdstudio-tmp-PID-…`` (files) and
  ``.fdstudio-export-PID-…`` (folders). A process killed with SIGKILL cannot clean up;
  the next write into that folder removes every such leftover whose process is gone
  (:func:`sweep_leftovers`), never one of a process still running.
"""

from __future__ import annotations

import contextlib
import errno
import os
import re
import shutil
import tempfile
from collections.abc import Callable, Iterator, Sequence
from pathlib import Path
from typing import BinaryIO

__all__ = [
    "OutputExists",
    "atomic_write",
    "check_output",
    "staged_outputs",
    "sweep_leftovers",
    "TMP_PREFIX",
    "STAGE_PREFIX",
]

#: Start of a temporary file's name; the PID of the writing process follows.
TMP_PREFIX = ".fdstudio-tmp-"
#: Start of a staging folder's name; the PID of the writing process follows.
STAGE_PREFIX = ".fdstudio-export-"

_LEFTOVER = re.compile(r"^\.fdstudio-(?:tmp|export)-(\d+)-")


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


def _new_mode(dest: Path) -> int:
    """Permission bits for a file written at ``dest``.

    An existing file's read/write/execute bits are kept, its setuid, setgid and sticky
    bits dropped (new content must not inherit privileges); a new file gets the umask.
    """
    try:
        return dest.stat().st_mode & 0o777
    except OSError:
        return 0o666 & ~_umask()


def check_output(
    path: str | os.PathLike[str], force: bool = False, hint: str = "use --force to overwrite"
) -> Path:
    """Refuse an output path that cannot or should not be written, before any work is done.

    This is the early, friendly check; the binding one is made again when the file is
    put in place (see the module docstring).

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


def _pid_alive(pid: int) -> bool:
    if pid <= 0:
        return True  # not ours to judge
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except (PermissionError, OSError):
        return True  # exists (another user's), or cannot tell: keep it
    return True


def sweep_leftovers(folder: str | os.PathLike[str]) -> list[Path]:
    """Remove the temporary files and staging folders of dead FD Studio processes.

    Only names starting with :data:`TMP_PREFIX` or :data:`STAGE_PREFIX` followed by a
    PID are considered, and only those whose process no longer exists are removed, so a
    concurrent export or save into the same folder is never disturbed.

    Returns
    -------
    list of Path
        What was removed.
    """
    removed: list[Path] = []
    try:
        entries = list(os.scandir(folder))
    except OSError:
        return removed
    me = os.getpid()
    for entry in entries:
        m = _LEFTOVER.match(entry.name)
        if m is None:
            continue
        pid = int(m.group(1))
        if pid == me or _pid_alive(pid):
            continue
        path = Path(entry.path)
        try:
            if entry.is_dir(follow_symlinks=False):
                shutil.rmtree(path)
            else:
                path.unlink()
        except OSError:
            continue
        removed.append(path)
    return removed


def _tag() -> str:
    return f"{os.getpid()}-"


def _short(name: str) -> str:
    # temporary names must stay under NAME_MAX (255) with the prefix and random part
    return name if len(name) <= 120 else name[:120]


def _commit(tmp: Path, dest: Path, overwrite: bool) -> None:
    """Put the finished ``tmp`` at ``dest`` (same folder); see the module docstring."""
    if overwrite:
        os.replace(tmp, dest)
        return
    try:
        os.link(tmp, dest, follow_symlinks=False)
    except FileExistsError:
        raise OutputExists(f"{dest} already exists", dest) from None
    except OSError as exc:
        if exc.errno not in (errno.EPERM, errno.ENOTSUP, errno.EOPNOTSUPP, errno.EMLINK,
                             errno.ENOSYS, errno.EACCES):
            raise
        # no hard links here (FAT, some network file systems): reserve the name with
        # O_EXCL, then replace the reservation, which is ours, with the data
        try:
            fd = os.open(dest, os.O_WRONLY | os.O_CREAT | os.O_EXCL, 0o600)
        except FileExistsError:
            raise OutputExists(f"{dest} already exists", dest) from None
        os.close(fd)
        os.replace(tmp, dest)
        return
    with contextlib.suppress(OSError):
        tmp.unlink()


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
        refused with :class:`OutputExists` — checked when the file is put in place, so
        a file that appeared while the data was being produced is not clobbered.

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
    mode = _new_mode(dest)
    sweep_leftovers(folder)
    fd, tmp_name = tempfile.mkstemp(prefix=TMP_PREFIX + _tag(),
                                    suffix=f".{_short(dest.name)}.tmp", dir=folder)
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
        _commit(tmp, dest, overwrite)
    except BaseException:
        with contextlib.suppress(OSError):
            tmp.unlink()
        raise
    _fsync_folder(folder)
    return dest


@contextlib.contextmanager
def staged_outputs(
    targets: Sequence[str | os.PathLike[str]], *, overwrite: bool = False
) -> Iterator[list[Path]]:
    """Write several files (or one, by name) in a staging folder; put them in place at the end.

    Use as ``with staged_outputs(targets) as paths: …write paths[i]…``. The paths are
    in a private folder (``.fdstudio-export-PID-…``) inside the targets' folder, so the
    final moves are renames. When the block ends normally every file is given its
    permissions and moved to its target; when it raises, nothing is moved and the
    staging folder is removed. With ``overwrite`` false, a target that exists when its
    file is moved makes the whole commit fail with :class:`OutputExists` and the files
    already moved by this commit are taken back out, so no target is clobbered and the
    set is not left half-written.

    Parameters
    ----------
    targets : the final files, all in one folder, with distinct names.
    overwrite : replace existing targets.

    Yields
    ------
    list of Path
        Where to write each target, in order.
    """
    dests = [Path(t) for t in targets]
    if not dests:
        yield []
        return
    folder = dests[0].parent if str(dests[0].parent) else Path(".")
    if any(d.parent != dests[0].parent for d in dests):
        raise ValueError("staged outputs must all go in one folder")
    sweep_leftovers(folder)
    stage = Path(tempfile.mkdtemp(prefix=STAGE_PREFIX + _tag(), dir=folder))
    try:
        staged = [stage / d.name for d in dests]
        yield staged
        modes = [_new_mode(d) for d in dests]
        for p, mode in zip(staged, modes, strict=True):
            if not p.is_file():
                raise OSError(f"the writer did not produce {p.name}")
            os.chmod(p, mode)
        if len(staged) == 1:
            _fsync_file(staged[0])
        placed: list[Path] = []
        try:
            for p, d in zip(staged, dests, strict=True):
                _commit(p, d, overwrite)
                placed.append(d)
        except OutputExists:
            for d in placed:  # ours (hard links of our files): take them back
                with contextlib.suppress(OSError):
                    d.unlink()
            raise
        _fsync_folder(folder)
    finally:
        shutil.rmtree(stage, ignore_errors=True)


def _fsync_file(path: Path) -> None:
    try:
        fd = os.open(path, os.O_RDONLY)
    except OSError:
        return
    try:
        os.fsync(fd)
    finally:
        os.close(fd)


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
