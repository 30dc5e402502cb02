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

__all__ = ["NOT_FOUND", "find_ffmpeg", "missing", "count_frames"]

#: Why MP4 cannot be written here: one line, naming both ways to get an ffmpeg.
NOT_FOUND = ("MP4 export needs ffmpeg and none was found: install the optional extra with "
             "`pip install fdstudio[video]` (imageio-ffmpeg, which bundles one) or put an "
             "ffmpeg on PATH (e.g. `apt install ffmpeg`); or export a GIF or a PNG sequence")


def find_ffmpeg() -> str | None:
    """The ffmpeg program to use: imageio-ffmpeg's if it is installed, else ``ffmpeg`` on
    ``PATH``; None when there is neither."""
    try:
        import imageio_ffmpeg
    except ImportError:
        pass
    else:
        try:
            return imageio_ffmpeg.get_ffmpeg_exe()
        except RuntimeError:  # no binary for this platform and none it knows of
            pass
    return shutil.which("ffmpeg")


def missing() -> str | None:
    """None when MP4 can be written here, else :data:`NOT_FOUND` (the ``mp4`` row's needs)."""
    return None if find_ffmpeg() is not None else NOT_FOUND


def count_frames(exe: str, path: str | os.PathLike[str]) -> int:
    """The number of frames of the first video stream of ``path``, as ``exe`` decodes it.

    Every frame is decoded (into ffmpeg's null muxer), so a file cut short or damaged
    counts fewer frames or fails.

    Raises
    ------
    RuntimeError
        ffmpeg fails on the file, or reports no frame count.
    """
    cmd = [exe, "-nostdin", "-hide_banner", "-loglevel", "error", "-i", os.fspath(path),
           "-map", "0:v:0", "-f", "null", "-nostats", "-progress", "pipe:1", "-"]
    proc = subprocess.run(cmd, stdin=subprocess.DEVNULL, capture_output=True, text=True,
                          errors="replace")
    if proc.returncode != 0:
        last = (proc.stderr.strip().splitlines() or ["no message"])[-1]
        raise RuntimeError(f"ffmpeg failed with exit status {proc.returncode}: {last}")
    counts = [line[len("frame="):].strip() for line in proc.stdout.splitlines()
              if line.startswith("frame=")]
    if not counts or not counts[-1].isdigit():
        raise RuntimeError("ffmpeg reported no frame count")
    return int(counts[-1])
