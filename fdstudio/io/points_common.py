"""What every points reader shares: the file cap, the error, reading and the frame number.

The readers of :mod:`fdstudio.io.points` (``points_csv``, ``points_npy``, ``points_json``,
``points_npz``, the compound layout ``points_layout``) read a file through
:func:`_read_bytes` / :func:`_read_text` (capped at :data:`MAX_FILE_BYTES`), report every
problem as one :class:`InputError` naming the file (:func:`_fail`), and clean the points
they give with :func:`_finish`.
"""

from __future__ import annotations

import os
from collections.abc import Iterator
from contextlib import contextmanager
from contextvars import ContextVar
from typing import Any

import numpy as np

from fdstudio.core import CurveError, clean

__all__ = ["MAX_FILE_BYTES", "MIN_EXTENT", "InputError", "PathLike"]

#: Largest points or frames file read (bytes): 64 MiB. A CSV of MAX_POINTS vertices
#: with full-precision coordinates is about 11 MiB.
MAX_FILE_BYTES = 64 * 1024 * 1024

PathLike = str | os.PathLike[str]


class InputError(ValueError):
    """A file or shape spec that cannot be used; ``str(error)`` is one line for the user."""

    def __init__(self, message: str) -> None:
        super().__init__(" ".join(str(message).split()))


def _fail(path: PathLike, problem: str) -> InputError:
    from .reporting import shown_path  # a 300-character name cut to a readable line

    return InputError(f"{shown_path(path)}: {problem}")


#: The bytes of the file a :class:`~fdstudio.io.registry.ShapeSource` read once, while
#: one of its views parses them (:func:`read_once`).
_READ: ContextVar[tuple[str, bytes] | None] = ContextVar("fdstudio_points_read", default=None)


@contextmanager
def read_once(path: PathLike, data: bytes) -> Iterator[None]:
    """While inside, :func:`_read_bytes` of ``path`` gives ``data`` (read before) instead
    of reading the file again: a points source's two views parse one read."""
    token = _READ.set((os.fspath(path), data))
    try:
        yield
    finally:
        _READ.reset(token)


def _read_bytes(path: PathLike, limit: int | None = None) -> bytes:
    """The file's bytes through the one capped reader (regular files only, see
    :mod:`fdstudio.io.reading`): a FIFO or a device is refused before it is opened."""
    from .reading import ReadError, read_file

    held = _READ.get()
    if held is not None and held[0] == os.fspath(path) and limit is None:
        return held[1]

    try:
        return read_file(path, MAX_FILE_BYTES if limit is None else limit)
    except ReadError as exc:
        raise _fail(path, exc.problem) from None


def _read_text(path: PathLike) -> str:
    data = _read_bytes(path)
    try:
        return data.decode("utf-8-sig")
    except UnicodeDecodeError as exc:
        raise _fail(path, f"is not UTF-8 text (invalid byte at offset {exc.start})") from None


#: The smallest extent (the larger side of the bounding box, in the file's units) of a
#: shape read from a points file: below it the squares the engine forms (areas, squared
#: distances) underflow to 0, and the morph fails deep inside with words of no use
#: ("matrix contains invalid numeric entries").
MIN_EXTENT = 1e-150


def too_small(z: np.ndarray) -> str | None:
    """Why the vertices ``z`` are too small to compute with (:data:`MIN_EXTENT`), or
    None: the words every reader (points files, projects) gives."""
    extent = max(float(np.ptp(z.real)), float(np.ptp(z.imag))) if z.size else 0.0
    if extent >= MIN_EXTENT:
        return None
    return (f"the shape is {extent:.3g} across, too small to compute with (its area "
            f"underflows to 0); scale it to at least {MIN_EXTENT:g} across")


def _check_extent(path: PathLike, z: np.ndarray) -> None:
    """Refuse a shape too small to compute with (:func:`too_small`), naming the file."""
    why = too_small(z)
    if why is not None:
        raise _fail(path, why)


def _finish(path: PathLike, points: Any) -> np.ndarray:
    try:
        z = clean(points)
    except CurveError as exc:
        raise _fail(path, str(exc)) from None
    _check_extent(path, z)
    return z


def _no_fragment(path: PathLike, fragment: str | None) -> None:
    if fragment is not None:
        raise _fail(path, f"this kind of file holds one shape; '#{fragment}' is not understood")


def _frame_index(path: PathLike, fragment: str | None, count: int) -> int:
    if fragment is None or fragment == "":
        return 0
    try:
        q = int(fragment)
    except ValueError:
        raise _fail(path, f"'#{fragment}' is not a frame number") from None
    if not -count <= q < count:
        raise _fail(path, f"frame {q} does not exist (the file has frames 0 to {count - 1})")
    return q % count
