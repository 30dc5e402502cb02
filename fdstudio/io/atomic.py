"""Atomic outputs: the one mechanism every file FD Studio writes goes through.

Every output is first written under a temporary name in the destination's folder and
put in place only after it was written completely (and, for encoders, checked):

- :func:`atomic_write` — one file from bytes or a ``write(file)`` callable;
- :func:`staged_outputs` — the set of files of one output (a PNG sequence; a sprite
  sheet and its atlas; one file that an external encoder writes by name, ffmpeg): a
  private staging folder in the destination folder, whose files are put in place
  together at the end, or none of them.

The set rule (issue 24): **every file of an output obeys the consent rule of its main
file, and the set is committed whole or not at all.** A format's writer declares the
files it writes beside its main one in one place (:func:`with_companions`); the export
driver (:func:`fdstudio.io.export.planned_outputs`) adds them to the set, so they are
checked (:func:`check_outputs`), staged and committed (:func:`staged_outputs`) with it.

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
- **a set is whole or absent**: every target is checked again, under an exclusive
  lock on the destination folder (``flock``, where the system has it), before the
  first is put in place: a folder in the place of one, or (without ``overwrite``) an
  existing one, fails the commit before anything moves. A failure or an interrupt in
  the middle of the moves takes back the ones already moved and puts the replaced old
  files back (hard links made before the moves). Two concurrent commits into one
  folder take turns, so the set in place is always one run's;
- **symlinks**: a symlink in the place of a target counts as an existing file (refused
  without ``overwrite``) and is replaced itself, never followed (its target is left
  as it was), whichever file of the set it stands for;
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
from collections.abc import Callable, Iterable, Iterator, Sequence
from pathlib import Path
from typing import Any, BinaryIO, TypeVar

__all__ = [
    "OutputExists",
    "atomic_write",
    "check_output",
    "check_outputs",
    "existing",
    "staged_outputs",
    "with_companions",
    "companions_of",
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


def existing(path: str | os.PathLike[str]) -> bool:
    """Whether there is something at ``path``: a file, a folder, or a symlink (dangling
    ones too, which :meth:`pathlib.Path.exists` does not see)."""
    p = Path(path)
    return p.is_symlink() or p.exists()


def check_output(
    path: str | os.PathLike[str], force: bool = False, hint: str = "use --force to overwrite"
) -> Path:
    """Refuse an output path that cannot or should not be written, before any work is done.

    This is the early, friendly check; the binding one is made again when the file is
    put in place (see the module docstring). It is :func:`check_outputs` of one file.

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
    return check_outputs([path], force, hint)[0]


def check_outputs(
    paths: Sequence[str | os.PathLike[str]], force: bool = False,
    hint: str = "use --force to overwrite",
) -> list[Path]:
    """Refuse a set of output files (an output and its companions) before any work.

    The same rule for every file of the set, in this order: a folder in the place of
    any of them is refused (with or without ``force``: replacing it is not a file
    write); then, without ``force``, any that exists — a file, or a symlink, dangling
    or not — is refused with one line, ``X already exists (HINT)`` (``X and N more
    files already exist (HINT)`` for several); then the folders they go in must exist.

    Returns
    -------
    list of Path
        ``paths`` as :class:`~pathlib.Path`.

    Raises
    ------
    IsADirectoryError, OutputExists, FileNotFoundError
        As :func:`check_output`, naming the first file concerned.
    """
    ps = [Path(p) for p in paths]
    for p in ps:
        if p.is_dir():
            raise IsADirectoryError(f"{p} is a folder, not a file")
    there = [p for p in ps if existing(p)]
    if there and not force:
        what = (f"{there[0]} and {len(there) - 1} more files already exist"
                if len(there) > 1 else f"{there[0]} already exists")
        raise OutputExists(f"{what} ({hint})", there[0])
    for p in ps:
        parent = p.parent if str(p.parent) else Path(".")
        if not parent.is_dir():
            raise FileNotFoundError(f"cannot write {p}: the folder {parent} does not exist")
    return ps


#: Where :func:`with_companions` keeps a writer's declaration.
_COMPANIONS_ATTR = "fdstudio_companions"

#: ``companions(target, indices, options)``: the files a writer writes beside ``target``.
Companions = Callable[[Path, Sequence[int], Any], Sequence[Path]]

_W = TypeVar("_W", bound=Callable[..., Any])


def with_companions(companions: Companions) -> Callable[[_W], _W]:
    """Declare the files a format's writer writes beside its main file (a decorator).

    ``companions(target, indices, options)`` returns them — e.g. the sprite sheet's
    atlas ``OUT.sprites.json`` for ``OUT.sprites.png`` — in the target's folder, in a
    fixed order. This is the one place a new output names its other files: the export
    driver adds them to the output's set (:func:`fdstudio.io.export.planned_outputs`),
    so each is refused without ``--force`` as the main file is, staged, and committed
    with it or not at all; the writer writes them at ``job.path_of(companion)``.
    """
    def mark(writer: _W) -> _W:
        setattr(writer, _COMPANIONS_ATTR, companions)
        return writer
    return mark


def companions_of(writer: Callable[..., Any]) -> Companions | None:
    """The companions a writer declared with :func:`with_companions` (None: none)."""
    found = getattr(writer, _COMPANIONS_ATTR, None)
    return found if callable(found) else None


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
    targets: Sequence[str | os.PathLike[str]], *, overwrite: bool = False,
    stale: Callable[[], Iterable[Path]] | None = None,
) -> Iterator[list[Path]]:
    """Write the set of files of one output in a staging folder; commit them together.

    Use as ``with staged_outputs(targets) as paths: …write paths[i]…``. The paths are
    in a private folder (``.fdstudio-export-PID-…``) inside the targets' folder, so the
    final moves are renames. When the block ends normally every file is given its
    permissions and the set is committed (:func:`_commit_set`): under a lock on the
    folder, every target is checked before the first moves (a folder in its place is
    refused; without ``overwrite`` so is an existing one, or a file of ``stale``); the
    replaced files are kept aside as hard links until the last move succeeded, so a
    failure or an interrupt in the middle puts them back and takes ours out. When the
    block raises, nothing is moved. Either way the staging folder is removed.

    Parameters
    ----------
    targets : the final files, all in one folder, with distinct names (main file first,
        then its companions; or a sequence's frames).
    overwrite : replace existing targets (``--force``).
    stale : the files of an earlier run of this output that the new set does not hold
        (a longer sequence's frames), looked up when the set is committed. Without
        ``overwrite`` any of them makes the commit fail with :class:`OutputExists`;
        with it they are removed right after the new set is in place — so the output is
        the new run alone. A crash between the two leaves the new set whole beside
        some old files, which the next ``overwrite`` write of the output removes.

    Yields
    ------
    list of Path
        Where to write each target, in order.

    Raises
    ------
    OutputExists, IsADirectoryError, OSError
        An error while writing or committing names the target concerned (never the
        staging name), and leaves every old file as it was.
    """
    dests = [Path(t) for t in targets]
    if not dests:
        yield []
        return
    folder = dests[0].parent if str(dests[0].parent) else Path(".")
    if any(d.parent != dests[0].parent for d in dests):
        raise ValueError("staged outputs must all go in one folder")
    if len({d.name for d in dests}) != len(dests):
        raise ValueError("staged outputs must have distinct names")
    sweep_leftovers(folder)
    try:
        stage = Path(tempfile.mkdtemp(prefix=STAGE_PREFIX + _tag(), dir=folder))
    except OSError as exc:
        raise _naming(exc, dests[0]) from None
    try:
        staged = [stage / d.name for d in dests]
        try:
            yield staged
            modes = [_new_mode(d) for d in dests]
            for p, mode in zip(staged, modes, strict=True):
                if not p.is_file():
                    raise OSError(f"the writer did not produce {p.name}")
                os.chmod(p, mode)
            if len(staged) <= 16:  # one output's files; a long sequence is not fsynced
                for p in staged:
                    _fsync_file(p)
        except OSError as exc:
            named = {str(p): d for p, d in zip(staged, dests, strict=True)}
            if exc.filename is not None and str(exc.filename) in named:
                raise _naming(exc, named[str(exc.filename)]) from exc
            raise
        with _folder_lock(folder):
            _commit_set(staged, dests, overwrite, stale, stage)
        _fsync_folder(folder)
    finally:
        shutil.rmtree(stage, ignore_errors=True)


def _naming(exc: OSError, dest: Path) -> OSError:
    """``exc`` about ``dest`` (a staged or temporary name replaced by the target's)."""
    if isinstance(exc, OutputExists) or exc.errno is None:
        return exc
    return OSError(exc.errno, exc.strerror or os.strerror(exc.errno), str(dest))


@contextlib.contextmanager
def _folder_lock(folder: Path) -> Iterator[None]:
    """An exclusive ``flock`` on ``folder`` while a set is committed (none where the
    system or the file system has no such lock: the commit then runs unlocked)."""
    try:
        import fcntl
    except ImportError:  # pragma: no cover - not POSIX
        yield
        return
    try:
        fd = os.open(folder, os.O_RDONLY | getattr(os, "O_DIRECTORY", 0))
    except OSError:
        yield
        return
    try:
        try:
            fcntl.flock(fd, fcntl.LOCK_EX)
        except OSError:
            pass  # no locks here (some network file systems)
        yield
    finally:
        os.close(fd)  # releases the lock


def _is_folder(path: Path) -> bool:
    return path.is_dir() and not path.is_symlink()


def _commit_set(staged: Sequence[Path], dests: Sequence[Path], overwrite: bool,
                stale: Callable[[], Iterable[Path]] | None, stage: Path) -> None:
    """Put every staged file at its target, or none (see :func:`staged_outputs`)."""
    wanted = set(dests)
    old = [Path(p) for p in (stale() if stale is not None else ())]
    old = [p for p in old if p not in wanted and not _is_folder(p)]
    # the binding checks, before anything moves
    for d in dests:
        if _is_folder(d):
            raise _naming(IsADirectoryError(errno.EISDIR, os.strerror(errno.EISDIR)), d)
    if not overwrite:
        there = [p for p in (*dests, *old) if existing(p)]
        if there:
            raise OutputExists(f"{there[0]} already exists", there[0])
    # the files replaced, kept aside until the whole set is in place
    backups: dict[Path, Path] = {}
    if overwrite:
        keep = Path(tempfile.mkdtemp(prefix="old-", dir=stage))
        for i, d in enumerate(dests):
            if existing(d):
                try:
                    os.link(d, keep / str(i), follow_symlinks=False)
                except OSError:
                    continue  # no hard links here: this one cannot be put back
                backups[d] = keep / str(i)
    placed: list[Path] = []
    try:
        for p, d in zip(staged, dests, strict=True):
            try:
                _commit(p, d, overwrite)
            except OutputExists:
                raise
            except OSError as exc:
                raise _naming(exc, d) from exc
            placed.append(d)
    except BaseException:
        for d in reversed(placed):  # ours: put the old file back, or take ours out
            with contextlib.suppress(OSError):
                if d in backups:
                    os.replace(backups[d], d)
                else:
                    d.unlink()
        raise
    _remove_stale(old)


def _remove_stale(old: Sequence[Path]) -> None:
    """Remove the files of an earlier run that the new set does not hold (after the
    new set is in place); a failure is reported, the new set stays."""
    failed: list[tuple[Path, OSError]] = []
    for p in old:
        try:
            p.unlink()
        except FileNotFoundError:
            continue
        except OSError as exc:
            failed.append((p, exc))
    if failed:
        first, why = failed[0]
        more = f" (and {len(failed) - 1} more)" if len(failed) > 1 else ""
        raise OSError(f"{first.name}{more}, from an earlier export of this name, could not "
                      f"be removed ({why.strerror or why}); the new files are in place")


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
