"""Points from an ``.npz`` frames file (one frame, ``#INDEX``, default 0).

The archive's members are counted and its unpacked size summed before anything is
unpacked (:data:`MAX_NPZ_MEMBERS`, :data:`MAX_NPZ_UNPACKED`); no pickles are read.
"""

from __future__ import annotations

import io
import zipfile

import numpy as np

from fdstudio.core import MAX_POINTS

from .points_common import InputError, PathLike, _fail, _frame_index, _read_bytes
from .points_layout import Contours, _check_layout, _largest, _one_contour, _split_contours
from .points_npy import _array_points

__all__ = ["MAX_NPZ_UNPACKED", "MAX_NPZ_MEMBERS", "read_npz_points"]

#: Largest total size the arrays of an ``.npz`` may unpack to (a compressed archive
#: under 64 MiB could otherwise expand to gigabytes).
MAX_NPZ_UNPACKED = 256 * 1024 * 1024

#: Most members an ``.npz`` may have (ours have frames, descriptors, k and meta).
MAX_NPZ_MEMBERS = 64


def _load_npz(path: PathLike) -> dict[str, np.ndarray]:
    data = _read_bytes(path)
    # an FD Studio .npz has four members; zipfile would build an object for each of a
    # hostile archive's hundreds of thousands (200,000 empty members: 300 MB, 3.5 s)
    members = data.count(b"PK\x01\x02")  # central-directory entries, counted in C
    if members > MAX_NPZ_MEMBERS:
        raise _fail(path, f"is an archive of {members:,} members; an .npz frames file has "
                          f"at most {MAX_NPZ_MEMBERS}")
    try:
        with zipfile.ZipFile(io.BytesIO(data)) as zf:
            unpacked = sum(info.file_size for info in zf.infolist())
    except (zipfile.BadZipFile, OSError, EOFError) as exc:
        raise _fail(path, f"is not a valid .npz file ({exc})") from None
    if unpacked > MAX_NPZ_UNPACKED:
        raise _fail(
            path,
            f"unpacks to {unpacked / 2**20:.0f} MiB; the limit is "
            f"{MAX_NPZ_UNPACKED / 2**20:.0f} MiB",
        )
    try:
        with np.load(io.BytesIO(data), allow_pickle=False) as z:
            if not hasattr(z, "files"):
                raise _fail(path, "is a .npy array, not an .npz archive")
            if "frames" not in z.files:
                raise _fail(path, "has no 'frames' array (not an FD Studio export)")
            out = {"frames": z["frames"]}
            for extra in ("descriptors", "offsets", "holes"):
                if extra in z.files:
                    out[extra] = z[extra]
            return out
    except InputError:
        raise
    except ValueError as exc:
        if "pickle" in str(exc).lower() or "object" in str(exc).lower():
            raise _fail(
                path, "holds Python objects, which are refused (plain numbers only)"
            ) from None
        raise _fail(path, f"is not a valid .npz file ({exc})") from None
    except Exception as exc:  # zipfile.BadZipFile, EOFError, OSError, KeyError …
        raise _fail(path, f"is not a valid .npz file ({type(exc).__name__}: {exc})") from None


def read_npz_points(
    path: PathLike, fragment: str | None = None, n: int | None = None
) -> np.ndarray:
    """One frame (``#INDEX``, default 0) of an ``.npz`` frames file.

    ``fragment`` is the frame number; ``n`` is unused (loader interface).

    Raises
    ------
    InputError
    """
    arrays = _load_npz(path)
    if np.size(arrays.get("offsets", ())) > 2:  # a compound export: its largest contour
        return _largest(path, _npz_compound(path, fragment, None))
    return _array_points(path, _npz_frame(path, fragment, arrays))


def _npz_frame(path: PathLike, fragment: str | None, arrays) -> np.ndarray:
    """The frame ``fragment`` picks (FILE.npz#FRAME) of an export's (Q+1, N) complex
    ``frames``."""
    frames = arrays["frames"]
    if frames.ndim != 2 or frames.shape[0] < 1:
        raise _fail(path, f"'frames' must have shape (Q+1, N), got {frames.shape}")
    row = frames[_frame_index(path, fragment, frames.shape[0])]
    if not np.iscomplexobj(row):
        raise _fail(path, "'frames' must be complex")
    return row


def _npz_compound(path: PathLike, fragment: str | None, notes: list[str] | None) -> Contours:
    arrays = _load_npz(path)
    row = _npz_frame(path, fragment, arrays)
    if "offsets" not in arrays:
        return _one_contour(path, _array_points(path, row))
    if row.size > MAX_POINTS:
        raise _fail(path, f"too many points: {row.size:,} (the limit is {MAX_POINTS:,})")
    o, h = _check_layout(path, row.size, arrays["offsets"], arrays.get("holes"))
    return _split_contours(path, row, o, h, notes)
