"""Which ffmpeg writes MP4 videos, and the frame count of a finished one (no Qt).

The ffmpeg bundled by the optional ``imageio-ffmpeg`` (``pip install fdstudio[video]``)
when that is installed — as before, it also honours ``IMAGEIO_FFMPEG_EXE`` — else the
``ffmpeg`` on ``PATH``; the same program encodes (:mod:`fdstudio.io.animation`) and
reads the file back (:func:`count_frames`).
"""

from __future__ import annotations

import os
import shutil
import subprocess

__all__ = ["NOT_FOUND", "find_ffmpeg", "missing", "cannot_run", "count_frames"]

#: Why MP4 cannot be written here: one line, naming both ways to get an ffmpeg.
NOT_FOUND = ("MP4 export needs ffmpeg and none was found: install the optional extra with "
             "`pip install fdstudio[video]` (imageio-ffmpeg, which bundles one) or put an "
             "ffmpeg on PATH (e.g. `apt install ffmpeg`); or export a GIF or a PNG sequence")


#: Where imageio-ffmpeg is told which ffmpeg to use (it returns it unchecked).
ENV = "IMAGEIO_FFMPEG_EXE"


def _runnable(exe: str) -> str | None:
    """``exe`` if it names an executable file (a bare name is looked up on PATH)."""
    return shutil.which(exe)


def _configured() -> str | None:
    """What imageio-ffmpeg would run (its own binary, or ``$IMAGEIO_FFMPEG_EXE``), or None
    when it is not installed or knows of none."""
    try:
        import imageio_ffmpeg
    except ImportError:
        return None
    try:
        return imageio_ffmpeg.get_ffmpeg_exe()
    except RuntimeError:  # no binary for this platform and none it knows of
        return None


def find_ffmpeg() -> str | None:
    """The ffmpeg program to use: imageio-ffmpeg's if it is installed, else ``ffmpeg`` on
    ``PATH``; None when there is neither — or when the one named (``$IMAGEIO_FFMPEG_EXE``,
    which imageio-ffmpeg does not check) is not an executable file, which :func:`missing`
    then says. Only a program that exists is returned: starting it cannot fail with a
    bare "No such file or directory"."""
    exe = _configured()
    if exe is not None:
        return _runnable(exe)
    return shutil.which("ffmpeg")


def missing() -> str | None:
    """None when MP4 can be written here, else why not, in one line (the ``mp4`` row's
    needs): :data:`NOT_FOUND`, or that the ffmpeg named by ``$IMAGEIO_FFMPEG_EXE`` is not
    a program."""
    if find_ffmpeg() is not None:
        return None
    exe = _configured()
    if exe is not None:
        return cannot_run(exe)
    return NOT_FOUND


def cannot_run(exe: str, exc: OSError | None = None) -> str:
    """Why the ffmpeg ``exe`` cannot be started, and what to install: one line for an
    ffmpeg that is missing, not executable or gone since it was found (``exc``: the
    error starting it)."""
    why = "is not an executable program"
    if isinstance(exc, FileNotFoundError) or (exc is None and not os.path.lexists(exe)):
        why = "does not exist"
    elif isinstance(exc, PermissionError):
        why = "may not be run (permission denied)"
    elif exc is not None:
        why = f"cannot be started ({exc.strerror or exc})"
    named = f" (named by ${ENV})" if os.environ.get(ENV) == exe else ""
    return (f"MP4 export needs ffmpeg, and the ffmpeg {exe}{named} {why}: install the "
            f"optional extra with `pip install fdstudio[video]` (imageio-ffmpeg, which "
            f"bundles one) or put an ffmpeg on PATH (e.g. `apt install ffmpeg`)"
            + (f", and fix or unset ${ENV}" if named else "")
            + "; or export a GIF or a PNG sequence")


def count_frames(exe: str, path: str | os.PathLike[str]) -> int:
    """The number of frames of the first video stream of ``path``, as ``exe`` decodes it.

    Every frame is decoded (into ffmpeg's null muxer), so a file cut short or damaged
    counts fewer frames or fails.

    Raises
    ------
    RuntimeError
        ffmpeg fails on the file, reports no frame count, or cannot be started.
    """
    cmd = [exe, "-nostdin", "-hide_banner", "-loglevel", "error", "-i", os.fspath(path),
           "-map", "0:v:0", "-f", "null", "-nostats", "-progress", "pipe:1", "-"]
    try:
        proc = subprocess.run(cmd, stdin=subprocess.DEVNULL, capture_output=True, text=True,
                              errors="replace")
    except OSError as exc:  # the program is gone, or not executable
        raise RuntimeError(cannot_run(exe, exc)) from None
    if proc.returncode != 0:
        last = (proc.stderr.strip().splitlines() or ["no message"])[-1]
        raise RuntimeError(f"ffmpeg failed with exit status {proc.returncode}: {last}")
    counts = [line[len("frame="):].strip() for line in proc.stdout.splitlines()
              if line.startswith("frame=")]
    if not counts or not counts[-1].isdigit():
        raise RuntimeError("ffmpeg reported no frame count")
    return int(counts[-1])
