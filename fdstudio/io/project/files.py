"""Project files on disk: an atomic save (:func:`save_project`) and a checked read
(:func:`read_project`, :func:`load_project`).
"""

from __future__ import annotations

import hashlib
import os
import stat
from collections.abc import Mapping
from pathlib import Path
from typing import Any, BinaryIO

import numpy as np

from ..atomic import atomic_write
from ..points_common import too_small
from ..reading import FileSignature, ReadError, read_file_signed
from ..reporting import os_problem, shown_path
from .schema import _CHUNK, MAX_PROJECT_BYTES, ProjectError
from .state import DocumentState
from .text import state_from_json
from .version2 import json_chunks


def save_project(path: str | os.PathLike[str],
                 state: DocumentState | Mapping[str, Any]) -> FileSignature:
    """Write a project atomically: the old file is replaced only once all is written.

    Returns
    -------
    FileSignature
        Size, mtime and SHA-256 of the file just written (to notice, at the next save,
        that someone else wrote it meanwhile).

    The one writer of every output (:func:`fdstudio.io.atomic.atomic_write`, as the
    CLI's exports), so the same permissions: a file replaced keeps its permission bits —
    a ``0444`` project stays ``0444`` — but never a setuid, setgid or sticky bit; a new
    one gets ``0o666 & ~umask``. A read-only file is replaced like any other, as
    ``fdstudio export --force`` replaces one (what may be replaced is the folder's
    permission); the window asks first (:func:`read_only`).

    Raises
    ------
    ProjectError
        The state cannot be saved, or the file cannot be written (the message says why;
        an existing file is then untouched).
    """
    path = os.fspath(path)
    name = shown_path(Path(path).name)
    chunks = json_chunks(DocumentState.from_dict(state))
    first = next(chunks)  # validates the state before any file is touched
    # a link is saved through (the file it names is replaced, the link stays)
    target = os.path.realpath(path) if os.path.islink(path) else path
    if os.path.isdir(target):
        raise ProjectError(f"cannot write {name}: it is a folder")
    digest = hashlib.sha256()

    def stream(out: BinaryIO) -> None:
        pending = [first]
        size = len(first)
        for piece in chunks:
            pending.append(piece)
            size += len(piece)
            if size >= _CHUNK:
                _write(out, "".join(pending), path, digest)
                pending, size = [], 0
        _write(out, "".join(pending), path, digest)

    try:
        atomic_write(target, stream)
    except OSError as exc:
        raise ProjectError(f"cannot write {name}: {os_problem(exc, writing=True)}") from None
    try:
        st = os.stat(target)
    except OSError as exc:
        raise ProjectError(f"cannot read {name} back: {os_problem(exc)}") from None
    return FileSignature(st.st_size, st.st_mtime_ns, digest.hexdigest())


def read_only(path: str | os.PathLike[str]) -> bool:
    """Whether ``path`` is an existing file marked read-only (no owner write bit) or one
    this user may not write: what a save would replace against the file's own word (the
    window asks first; :func:`save_project` replaces it, keeping its permissions)."""
    try:
        st = os.stat(path)
    except (OSError, ValueError):
        return False
    return not st.st_mode & stat.S_IWUSR or not os.access(path, os.W_OK)


def _write(out: BinaryIO, text: str, path: str, digest: Any) -> None:
    data = text.encode("utf-8")
    digest.update(data)
    if data and out.write(data) != len(data):
        raise ProjectError(f"cannot write {shown_path(Path(path).name)}: the data was not "
                           "all written")


def load_project(path: str | os.PathLike[str]) -> DocumentState:
    """Read and validate a project file (see :func:`state_from_json`).

    Raises
    ------
    ProjectError
        The file cannot be read or is not a valid project.
    """
    return read_project(path)[0]


def read_project(path: str | os.PathLike[str]) -> tuple[DocumentState, FileSignature]:
    """:func:`load_project`, with the :class:`~fdstudio.io.reading.FileSignature` of the
    bytes read (the window compares it before saving, to notice a lost update).

    The file goes through :func:`fdstudio.io.reading.read_file`: a FIFO, a device or a
    socket is refused before it is opened (nothing blocks), and so is a file past
    :data:`MAX_PROJECT_BYTES`.

    Raises
    ------
    ProjectError
    """
    p = Path(path)
    name = shown_path(p.name)
    try:
        data, signature = read_file_signed(p, MAX_PROJECT_BYTES)
    except ReadError as exc:
        if exc.kind == "folder":
            raise ProjectError(f"{name} is a folder, not a project file") from None
        if exc.kind == "too-large":
            raise ProjectError(f"{name}: {exc.problem}; projects are at most "
                               f"{MAX_PROJECT_BYTES // 2**20} MiB") from None
        why = exc.problem.removeprefix("cannot read it: ")  # said once, with the name
        raise ProjectError(f"cannot read {name}: {why}") from None
    try:
        state = state_from_json(data)
    except ProjectError as exc:
        raise ProjectError(f"{name}: {exc}") from None
    for i, key in enumerate(state.keyframes.keys):
        small = too_small(np.asarray(key.points))
        if small is not None:
            raise ProjectError(f"{name}: key {i}: {small}")
    return state, signature
