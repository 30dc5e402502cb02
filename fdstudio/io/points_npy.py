"""Points from a ``.npy`` array: complex (N,) or real (N, 2), read without pickles.

The header is read first, so an array past the point cap is refused before its data is
read or allocated; :func:`_array_points` checks an array of either reader (``.npy``, a
frame of an ``.npz``).
"""

from __future__ import annotations

import io
import math

import numpy as np

from fdstudio.core import MAX_POINTS

from .points_common import InputError, PathLike, _fail, _finish, _no_fragment, _read_bytes

__all__ = ["read_npy_points"]

def _array_points(path: PathLike, arr: np.ndarray) -> np.ndarray:
    if arr.dtype.fields is not None or arr.dtype.kind not in "iufc":
        raise _fail(path, f"holds {arr.dtype} values, not numbers")
    if arr.dtype.kind == "c":
        if arr.ndim != 1:
            raise _fail(path, f"a complex array must have shape (N,), got {arr.shape}")
    elif arr.ndim != 2 or arr.shape[1] != 2:
        raise _fail(path, f"expected a complex (N,) or real (N, 2) array, got shape {arr.shape}")
    if arr.shape[0] > MAX_POINTS:
        raise _fail(path, f"too many points: {arr.shape[0]:,} (the limit is {MAX_POINTS:,})")
    return _finish(path, arr)


def _npy_header(path: PathLike, data: bytes) -> tuple[tuple[int, ...], np.dtype]:
    """Shape and dtype from an .npy header, without allocating the data."""
    fmt = np.lib.format
    try:
        with io.BytesIO(data) as fh:
            magic = fh.read(6)
            if magic.startswith(b"PK"):
                raise _fail(path, "is an .npz archive, not a .npy array")
            if magic != b"\x93NUMPY":
                raise _fail(path, "is not a valid .npy file (no NumPy header)")
            fh.seek(0)
            version = fmt.read_magic(fh)
            if version == (1, 0):
                shape, _, dtype = fmt.read_array_header_1_0(fh)
            elif version == (2, 0):
                shape, _, dtype = fmt.read_array_header_2_0(fh)
            else:
                raise _fail(path, f"is a .npy file of version {version}, not 1.0 or 2.0")
    except InputError:
        raise
    except OSError as exc:
        from .reporting import os_problem

        raise _fail(path, f"cannot read it: {os_problem(exc)}") from None
    except Exception as exc:  # a damaged header: ValueError, SyntaxError, TokenError …
        raise _fail(path, f"is not a valid .npy file ({type(exc).__name__}: {exc})") from None
    return tuple(int(d) for d in shape), np.dtype(dtype)


def read_npy_points(
    path: PathLike, fragment: str | None = None, n: int | None = None
) -> np.ndarray:
    """One polygon from a ``.npy`` array: complex (N,) or real (N, 2), no pickles.

    ``fragment`` must be None (one shape a file); ``n`` is unused (loader interface).

    Raises
    ------
    InputError
    """
    _no_fragment(path, fragment)
    data = _read_bytes(path)
    shape, dtype = _npy_header(path, data)
    if dtype.hasobject:
        raise _fail(path, "holds Python objects, which are refused (plain numbers only)")
    if dtype.fields is not None or dtype.kind not in "iufc":
        raise _fail(path, f"holds {dtype} values, not numbers")
    count = math.prod(shape)
    if count > 2 * MAX_POINTS:  # refused before any data is read or allocated
        raise _fail(path, f"too many values: shape {shape} (the limit is {MAX_POINTS:,} points)")
    try:
        arr = np.load(io.BytesIO(data), allow_pickle=False)
    except Exception as exc:  # ValueError, EOFError, OSError, SyntaxError from the header …
        raise _fail(path, f"is not a valid .npy file ({type(exc).__name__}: {exc})") from None
    if not isinstance(arr, np.ndarray):  # an .npz archive under a .npy name
        arr.close()
        raise _fail(path, "is an .npz archive, not a .npy array")
    return _array_points(path, arr)
