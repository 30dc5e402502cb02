"""Frames out: the vertex-data writers (.npz, .csv, .json) of a frame sequence.

Frame sequences (Q + 1 frames of N vertices) are written through
:func:`fdstudio.io.atomic.atomic_write`, so a failed write leaves no partial file:

- ``.npz``: arrays ``frames`` complex (Q+1, N), ``descriptors`` complex (Q+1, N) in
  FFT order, ``k`` = :func:`fdstudio.core.frequencies` (N), and ``meta``, a JSON string
  of the options that made them;
- ``.csv``: header ``frame,vertex,x,y``, one row per vertex per frame;
- ``.json``: ``{"k": [...], "frames": [[[x, y], ...], ...], "descriptors":
  [[[re, im], ...], ...], ...}``.

Floats are written with Python's shortest round-trip representation, so reading a
file back (:func:`fdstudio.io.points.read_frames`) gives the very same numbers.
"""

from __future__ import annotations

import json
import os
import zipfile
from collections.abc import Mapping
from pathlib import Path
from typing import Any, BinaryIO

import numpy as np

from fdstudio.core import frequencies

from .atomic import atomic_write

__all__ = ["write_frames_npz", "write_frames_csv", "write_frames_json", "write_npz", "write_csv",
           "write_json"]

_CHUNK_BYTES = 8 * 1024 * 1024

PathLike = str | os.PathLike[str]


def _check_frames(frames: np.ndarray, descriptors: np.ndarray | None) -> tuple[np.ndarray, ...]:
    f = np.asarray(frames, dtype=complex)
    if f.ndim != 2 or f.shape[1] < 1:
        raise ValueError(f"frames must have shape (Q+1, N), got {f.shape}")
    if descriptors is None:
        d = np.fft.fft(f, axis=-1) / f.shape[1]
    else:
        d = np.asarray(descriptors, dtype=complex)
        if d.shape != f.shape:
            raise ValueError(f"descriptors {d.shape} and frames {f.shape} differ in shape")
    return f, d


def _meta(options: Mapping[str, Any] | None) -> str:
    return json.dumps(dict(options or {}), default=str, sort_keys=True)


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
    descriptors : complex (Q+1, N), FFT order; computed from ``frames`` when None.
    options : how the frames were made (stored as the JSON string ``meta``).
    """
    from . import progress

    f, d = _check_frames(frames, descriptors)
    arrays = {
        "frames": f,
        "descriptors": d,
        "k": frequencies(f.shape[1]),
        "meta": np.array(_meta(options)),
    }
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
    """Write a ``frame,vertex,x,y`` table, one row per vertex per frame, atomically.

    ``descriptors`` and ``options`` are accepted for the writer interface and not stored.
    """
    from . import progress

    f, _ = _check_frames(frames, descriptors)
    n = f.shape[1]
    vertex = [str(i) for i in range(n)]

    def write(fh: BinaryIO) -> None:
        fh.write(b"frame,vertex,x,y\n")
        with progress(f.shape[0], f"writing {Path(path).name}") as bar:
            for q, row in enumerate(f):
                xs, ys = row.real.tolist(), row.imag.tolist()
                lines = [f"{q},{v},{x!r},{y!r}\n" for v, x, y in zip(vertex, xs, ys, strict=True)]
                fh.write("".join(lines).encode("ascii"))
                bar.update()

    atomic_write(path, write)


def write_frames_json(
    path: PathLike,
    frames: np.ndarray,
    descriptors: np.ndarray | None = None,
    options: Mapping[str, Any] | None = None,
) -> None:
    """Write ``{"k", "frames", "descriptors", "options", …}`` as JSON, atomically.

    Frames are ``[[x, y], …]`` per frame; descriptors ``[[re, im], …]`` per frame, in
    FFT order, so ``descriptors[q][j]`` is c(k[j]) of frame q.
    """
    from . import progress

    f, d = _check_frames(frames, descriptors)
    if not (np.all(np.isfinite(f)) and np.all(np.isfinite(d))):
        raise ValueError("frames or descriptors are not finite; JSON cannot hold them")
    q_total, n = f.shape[0] - 1, f.shape[1]

    def pairs(row: np.ndarray) -> str:
        return json.dumps(np.stack((row.real, row.imag), axis=1).tolist())

    def write(fh: BinaryIO) -> None:
        head = {
            "format": "fdstudio-frames",
            "version": 1,
            "N": n,
            "Q": q_total,
            "options": json.loads(_meta(options)),
            "k": frequencies(n).tolist(),
        }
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
    write_frames_json(job.paths[0], *_job_data(job))
    job.tick(len(job.indices))
