"""Frames out: the vertex-data writers (.npz, .csv, .json) of a frame sequence.

Frame sequences (Q + 1 frames of N vertices) are written through
:func:`fdstudio.io.atomic.atomic_write`, so a failed write leaves no partial file:

- ``.npz``: arrays ``frames`` complex (Q+1, N), ``descriptors`` complex (Q+1, N) in
  FFT order, ``k`` (N: the frequency of each column, :func:`fdstudio.core.frequencies` of
  its contour's vertex count), the contour layout ``offsets`` (C + 1 ints: contour j is
  ``frames[:, offsets[j]:offsets[j+1]]``, and its descriptors the same columns of
  ``descriptors``) and ``holes`` (C bools) — ``[0, N]`` and ``[False]`` for one contour —,
  ``meta``, a JSON string of the options that made them, and when known ``keys`` (the
  frame index of each key) and ``settings`` (a JSON string: what ``--mode auto`` chose);
- ``.csv``: header ``frame,contour,vertex,x,y``, one row per vertex per frame (``vertex``
  counts within its contour);
- ``.json``: ``{"k": [...], "frames": [[[x, y], ...], ...], "descriptors":
  [[[re, im], ...], ...], "offsets": [...], "holes": [...], "contours": [{"offset": [a,
  b], "hole": false, "N": n}, ...], ...}`` — a frame row holds every contour one after
  the other, as in the ``.npz``.

:func:`read_layout` reads an ``.npz`` back with its layout, so a compound export is a
compound shape again (``fdstudio export --start run.npz#0``).

Floats are written with Python's shortest round-trip representation, so reading a
file back (:func:`fdstudio.io.points.read_frames`) gives the very same numbers.
"""

from __future__ import annotations

import json
import os
import zipfile
from collections.abc import Mapping
from pathlib import Path
from typing import Any, BinaryIO, NamedTuple

import numpy as np

from fdstudio.core import frequencies

from .atomic import atomic_write

__all__ = ["Layout", "read_layout", "layout_from", "write_frames_npz", "write_frames_csv",
           "write_frames_json", "write_npz", "write_csv", "write_json"]

_CHUNK_BYTES = 8 * 1024 * 1024

PathLike = str | os.PathLike[str]


def layout_descriptors(frames: np.ndarray, offsets=None) -> np.ndarray:
    """Each contour's Fourier descriptors in its own columns (FFT order, ``fft / N_j``)."""
    f = np.asarray(frames, dtype=complex)
    o, _ = layout_from(f.shape[-1], offsets)
    out = np.empty_like(f)
    for a, b in zip(o, o[1:], strict=False):
        out[..., a:b] = np.fft.fft(f[..., a:b], axis=-1) / (b - a)
    return out


def _check_frames(frames: np.ndarray, descriptors: np.ndarray | None,
                  options: Mapping[str, Any] | None = None) -> tuple[np.ndarray, ...]:
    f = np.asarray(frames, dtype=complex)
    if f.ndim != 2 or f.shape[1] < 1:
        raise ValueError(f"frames must have shape (Q+1, N), got {f.shape}")
    if descriptors is None:
        d = layout_descriptors(f, (options or {}).get("offsets"))
    else:
        d = np.asarray(descriptors, dtype=complex)
        if d.shape != f.shape:
            raise ValueError(f"descriptors {d.shape} and frames {f.shape} differ in shape")
    return f, d


def _meta(options: Mapping[str, Any] | None) -> str:
    return json.dumps(dict(options or {}), default=str, sort_keys=True)


class Layout(NamedTuple):
    """Frames with their contour layout, as :func:`read_layout` returns them."""

    frames: np.ndarray  # complex (F, N)
    offsets: np.ndarray  # C + 1 ints
    holes: tuple[bool, ...]
    keys: np.ndarray | None  # the frame index of each key, when stored


def layout_from(n: int, offsets=None, holes=None) -> tuple[np.ndarray, np.ndarray]:
    """The layout of ``n`` columns checked: (offsets int64 (C + 1), holes bool (C)).

    None is one contour, ``[0, n]`` and ``[False]``.

    Raises
    ------
    ValueError for offsets that do not rise from 0 to ``n`` or hole flags of another count.
    """
    o = np.array([0, n] if offsets is None else offsets)
    if o.ndim != 1 or o.size < 2 or not np.issubdtype(o.dtype, np.number) \
            or np.any(o != np.round(o)):
        raise ValueError(f"offsets must be C + 1 whole numbers, got {o.tolist()!r}"[:200])
    o = o.astype(np.int64)
    if o[0] != 0 or o[-1] != n or np.any(np.diff(o) < 1):
        raise ValueError(f"offsets must rise from 0 to N = {n}, got {o.tolist()}"[:200])
    h = np.zeros(o.size - 1, dtype=bool) if holes is None else np.asarray(holes)
    if h.shape != (o.size - 1,) or h.dtype != bool and not np.isin(h, (0, 1)).all():
        raise ValueError(f"holes must be {o.size - 1} true/false values"[:200])
    return o, h.astype(bool)


def _frequencies(offsets: np.ndarray) -> np.ndarray:
    return np.concatenate([frequencies(int(b - a)) for a, b in zip(offsets, offsets[1:],
                                                                    strict=False)])


def read_layout(path: PathLike) -> Layout | None:
    """The frames of an ``.npz`` frames file with their contour layout.

    Parameters
    ----------
    path : an ``.npz`` written by :func:`write_frames_npz` (or any with ``frames``
        complex (F, N), ``offsets`` and ``holes``).

    Returns
    -------
    :class:`Layout`, or None when the file has ``frames`` but no ``offsets`` (an older
    single-contour export: read it as one outline).

    Raises
    ------
    ValueError : not an ``.npz`` of frames, or a layout that does not fit the frames.
    """
    try:
        with np.load(path, allow_pickle=False) as z:
            if "frames" not in z.files:
                raise ValueError(f"{Path(path).name}: no 'frames' array in it")
            if "offsets" not in z.files:
                return None
            frames = np.asarray(z["frames"])
            offsets = np.asarray(z["offsets"])
            holes = np.asarray(z["holes"]) if "holes" in z.files else None
            keys = np.asarray(z["keys"]) if "keys" in z.files else None
    except (OSError, zipfile.BadZipFile, EOFError) as exc:
        raise ValueError(f"cannot read {Path(path).name}: {exc}") from None
    if frames.ndim == 1:
        frames = frames[None, :]
    if frames.ndim != 2 or not np.issubdtype(frames.dtype, np.number):
        raise ValueError(f"{Path(path).name}: 'frames' must be (F, N) numbers, got "
                         f"{frames.shape}")
    try:
        o, h = layout_from(frames.shape[1], offsets, holes)
    except ValueError as exc:
        raise ValueError(f"{Path(path).name}: {exc}") from None
    return Layout(frames.astype(complex), o, tuple(bool(x) for x in h),
                  None if keys is None else keys.astype(np.int64))


def _layout_meta(meta: Mapping[str, Any] | None, n: int) -> tuple[np.ndarray, np.ndarray]:
    meta = meta or {}
    return layout_from(n, meta.get("offsets"), meta.get("holes"))


def write_frames_npz(
    path: PathLike,
    frames: np.ndarray,
    descriptors: np.ndarray | None = None,
    options: Mapping[str, Any] | None = None,
) -> None:
    """Write ``frames``, ``descriptors``, ``k`` and ``meta`` (JSON) to an ``.npz``, atomically.

    Parameters
    ----------
    path : destination.
    frames : complex (Q+1, N), the vertices of each frame.
    descriptors : complex (Q+1, N), FFT order (each contour's own spectrum, in its
        columns); computed from ``frames`` when None.
    options : how the frames were made (stored as the JSON string ``meta``). Its
        ``offsets`` and ``holes`` (the contour layout; default one contour) are stored as
        arrays, and so are ``keys`` (the frame index of each key) and ``settings`` (a JSON
        string) when present.
    """
    from .reporting import progress

    f, d = _check_frames(frames, descriptors, options)
    offsets, holes = _layout_meta(options, f.shape[1])
    arrays = {
        "frames": f,
        "descriptors": d,
        "k": _frequencies(offsets),
        "offsets": offsets,
        "holes": holes,
        "meta": np.array(_meta(options)),
    }
    if options and options.get("keys") is not None:
        arrays["keys"] = np.asarray(options["keys"], dtype=np.int64)
    if options and options.get("settings") is not None:
        value = options["settings"]
        arrays["settings"] = np.array(value if isinstance(value, str)
                                      else json.dumps(value, sort_keys=True))
    rows = max(1, _CHUNK_BYTES // (16 * f.shape[1]))

    def write(fh: BinaryIO) -> None:
        # np.savez's layout (a stored zip of .npy members), written in chunks of rows
        # so that a long export can report progress
        with (
            progress(2 * f.shape[0], f"writing {Path(path).name}") as bar,
            zipfile.ZipFile(fh, "w", zipfile.ZIP_STORED, allowZip64=True) as zf,
        ):
            for name, arr in arrays.items():
                with zf.open(name + ".npy", "w", force_zip64=True) as out:
                    if arr.ndim != 2:
                        np.lib.format.write_array(out, arr, allow_pickle=False)
                        continue
                    header = np.lib.format.header_data_from_array_1_0(arr)
                    np.lib.format.write_array_header_2_0(out, header)
                    for a in range(0, arr.shape[0], rows):
                        out.write(np.ascontiguousarray(arr[a : a + rows]).tobytes())
                        bar.update(min(rows, arr.shape[0] - a))

    atomic_write(path, write)


def write_frames_csv(
    path: PathLike,
    frames: np.ndarray,
    descriptors: np.ndarray | None = None,
    options: Mapping[str, Any] | None = None,
) -> None:
    """Write a ``frame,contour,vertex,x,y`` table, one row per vertex per frame, atomically.

    ``contour`` is the contour's index in the layout (``options["offsets"]``; one contour
    by default) and ``vertex`` counts within it. ``descriptors`` and the other options are
    accepted for the writer interface and not stored.
    """
    from .reporting import progress

    f, _ = _check_frames(frames, descriptors, options)
    offsets, _ = _layout_meta(options, f.shape[1])
    cv = [f"{j},{v}" for j, (a, b) in enumerate(zip(offsets, offsets[1:], strict=False))
          for v in range(int(b - a))]

    def write(fh: BinaryIO) -> None:
        fh.write(b"frame,contour,vertex,x,y\n")
        with progress(f.shape[0], f"writing {Path(path).name}") as bar:
            for q, row in enumerate(f):
                xs, ys = row.real.tolist(), row.imag.tolist()
                lines = [f"{q},{v},{x!r},{y!r}\n" for v, x, y in zip(cv, xs, ys, strict=True)]
                fh.write("".join(lines).encode("ascii"))
                bar.update()

    atomic_write(path, write)


def write_frames_json(
    path: PathLike,
    frames: np.ndarray,
    descriptors: np.ndarray | None = None,
    options: Mapping[str, Any] | None = None,
    precision: int | None = None,
) -> None:
    """Write ``{"k", "frames", "descriptors", "options", …}`` as JSON, atomically.

    Frames are ``[[x, y], …]`` per frame; descriptors ``[[re, im], …]`` per frame, in
    FFT order, so ``descriptors[q][j]`` is c(k[j]) of frame q. ``precision`` None writes
    every digit (the shortest text that reads back exactly); an int rounds to that many
    digits after the point, for compact files.
    """
    from .reporting import progress

    f, d = _check_frames(frames, descriptors, options)
    if not (np.all(np.isfinite(f)) and np.all(np.isfinite(d))):
        raise ValueError("frames or descriptors are not finite; JSON cannot hold them")
    q_total, n = f.shape[0] - 1, f.shape[1]
    offsets, holes = _layout_meta(options, n)

    def pairs(row: np.ndarray) -> str:
        xy = np.stack((row.real, row.imag), axis=1)
        if precision is not None:
            xy = np.round(xy, precision) + 0.0  # + 0.0: no "-0.0"
        return json.dumps(xy.tolist())

    def write(fh: BinaryIO) -> None:
        head = {
            "format": "fdstudio-frames",
            "version": 1,
            "N": n,
            "Q": q_total,
            "options": json.loads(_meta(options)),
            "k": _frequencies(offsets).tolist(),
            "offsets": offsets.tolist(),
            "holes": holes.tolist(),
            "contours": [{"offset": [int(a), int(b)], "hole": bool(h), "N": int(b - a)}
                         for a, b, h in zip(offsets, offsets[1:], holes, strict=False)],
        }
        if options and options.get("keys") is not None:
            head["keys"] = [int(x) for x in options["keys"]]
        fh.write(json.dumps(head)[:-1].encode())
        with progress(2 * (q_total + 1), f"writing {Path(path).name}") as bar:
            for name, arr in (("frames", f), ("descriptors", d)):
                fh.write(f', "{name}": ['.encode())
                for q, row in enumerate(arr):
                    fh.write(((", " if q else "") + pairs(row)).encode())
                    bar.update()
                fh.write(b"]")
        fh.write(b"}\n")

    atomic_write(path, write)


# -- the rows of fdstudio.io.formats ---------------------------------------------------


def _job_data(job) -> tuple[np.ndarray, np.ndarray | None, dict[str, Any]]:
    idx = list(job.indices)
    frames = np.asarray(job.frames)[idx]
    descs = None if job.descriptors is None else np.asarray(job.descriptors)[idx]
    meta = dict(job.options.meta or {})
    if not job.format.pair:
        meta["frames_exported"] = [int(q) for q in idx]
    return frames, descs, meta


def write_npz(job) -> None:
    """The ``npz`` (and ``pair-npz``) row: :func:`write_frames_npz` of the job's frames."""
    write_frames_npz(job.paths[0], *_job_data(job))
    job.tick(len(job.indices))


def write_csv(job) -> None:
    """The ``csv`` row: :func:`write_frames_csv` of the job's frames."""
    write_frames_csv(job.paths[0], *_job_data(job))
    job.tick(len(job.indices))


def write_json(job) -> None:
    """The ``json`` (and ``pair-json``) row: :func:`write_frames_json` of the job's frames."""
    write_frames_json(job.paths[0], *_job_data(job), precision=job.options.extra.get("precision"))
    job.tick(len(job.indices))
