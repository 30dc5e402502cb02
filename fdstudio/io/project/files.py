"""Project files on disk: an atomic save (:func:`save_project`) and a checked read
(:func:`read_project`, :func:`load_project`).
"""

from __future__ import annotations

import hashlib
import os
from collections.abc import Mapping
from pathlib import Path
from typing import Any, BinaryIO

from ..atomic import atomic_write
from ..reading import FileSignature, ReadError, read_file_signed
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

    Raises
    ------
    ProjectError
        The state cannot be saved, or the file cannot be written (the message says why;
        an existing file is then untouched).
    """
    path = os.fspath(path)
    name = Path(path).name
    chunks = json_chunks(DocumentState.from_dict(state))
    first = next(chunks)  # validates the state before any file is touched
    # a link is saved through (the file it names is replaced, the link stays); a file
    # the user may not write is refused, not replaced behind its permissions' back
    target = os.path.realpath(path) if os.path.islink(path) else path
    if os.path.isdir(target):
        raise ProjectError(f"cannot write {name}: it is a folder")
    if os.path.exists(target) and not os.access(target, os.W_OK):
        raise ProjectError(f"cannot write {name}: the file is read-only")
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
        raise ProjectError(f"cannot write {name}: {exc.strerror or exc}") from None
    try:
        st = os.stat(target)
    except OSError as exc:
        raise ProjectError(f"cannot read {name} back: {exc.strerror}") from None
    return FileSignature(st.st_size, st.st_mtime_ns, digest.hexdigest())


def _write(out: BinaryIO, text: str, path: str, digest: Any) -> None:
    data = text.encode("utf-8")
    digest.update(data)
    if data and out.write(data) != len(data):
        raise ProjectError(f"cannot write {Path(path).name}: the data was not all written")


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
    try:
        data, signature = read_file_signed(p, MAX_PROJECT_BYTES)
    except ReadError as exc:
        if exc.kind == "folder":
            raise ProjectError(f"{p.name} is a folder, not a project file") from None
        if exc.kind == "too-large":
            raise ProjectError(f"{p.name}: {exc.problem}; projects are at most "
                               f"{MAX_PROJECT_BYTES // 2**20} MiB") from None
        raise ProjectError(f"cannot read {p.name}: {exc.problem}") from None
    try:
        return state_from_json(data), signature
    except ProjectError as exc:
        raise ProjectError(f"{p.name}: {exc}") from None
