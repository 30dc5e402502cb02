"""Animated GIF and MP4 video (the ``gif`` and ``mp4`` rows of
:data:`fdstudio.io.formats.FORMATS`), both streamed: one frame in memory at a time.

GIF
---
Pillow encodes every frame (its palette quantisation and LZW), but its multi-frame
writer keeps all frames until the end (it compares each with the previous one to merge
and crop them): 601 frames of 2048² held 3.1 GB. Here each frame is saved by Pillow as a
one-frame GIF in memory and its blocks are copied into the output as they come — the
GIF format is a header followed by self-contained frames (GIF89a, sections 18–23: a
graphic control extension for the delay, an image descriptor, the frame's colour table
and its LZW data). A frame identical to the previous one is merged into it (its delay
added), as Pillow does, so memory holds the frame being drawn and the one before.

MP4
---
H.264 by the ffmpeg that the optional ``imageio-ffmpeg`` bundles, else the ``ffmpeg`` on
``PATH`` (:func:`fdstudio.io.ffmpeg.find_ffmpeg`), fed raw RGB frames on its standard
input. Its exit status is checked, its messages are kept out of the terminal (the last
one is put in the error), and :func:`verify_mp4` counts the frames of the finished file
with the same ffmpeg, so a full disk or a killed encoder is an error, never a corrupt
video with exit status 0.
"""

from __future__ import annotations

import contextlib
import errno
import hashlib
import io
import os
import struct
import subprocess
import tempfile
from collections.abc import Iterator
from fractions import Fraction
from pathlib import Path
from typing import IO, BinaryIO, cast

import numpy as np

from . import ffmpeg

__all__ = ["write_gif", "verify_gif", "write_mp4", "verify_mp4", "gif_frame_blocks",
           "gif_frame_count"]


# -- GIF -------------------------------------------------------------------------------


def _sub_blocks(data: bytes, pos: int) -> int:
    """The position just after the data sub-blocks starting at ``pos``."""
    while True:
        n = data[pos]
        pos += 1
        if n == 0:
            return pos
        pos += n


def gif_frame_blocks(one_frame_gif: bytes) -> tuple[bytes, bytes, int | None, bool]:
    """(colour table, image data, transparent index, interlaced) of a one-frame GIF.

    The colour table is the frame's own or the global one; the image data is the LZW
    minimum code size and the data sub-blocks, as stored (rows interlaced or not, as
    the flag says).

    Raises
    ------
    ValueError
        Not a GIF, or no image in it.
    """
    data = one_frame_gif
    if data[:6] not in (b"GIF87a", b"GIF89a"):
        raise ValueError("not a GIF")
    flags = data[10]
    pos = 13
    table = b""
    if flags & 0x80:
        size = 3 * (2 << (flags & 7))
        table = data[pos : pos + size]
        pos += size
    transparent: int | None = None
    while pos < len(data):
        block = data[pos]
        if block == 0x21:  # an extension: keep only what the graphic control one says
            label = data[pos + 1]
            start = pos + 2
            pos = _sub_blocks(data, start)
            if label == 0xF9 and data[start] >= 4 and data[start + 1] & 1:
                transparent = data[start + 4]
        elif block == 0x2C:  # the image
            iflags = data[pos + 9]
            pos += 10
            if iflags & 0x80:
                size = 3 * (2 << (iflags & 7))
                table = data[pos : pos + size]
                pos += size
            end = _sub_blocks(data, pos + 1)
            return table, data[pos:end], transparent, bool(iflags & 0x40)
        else:
            break
    raise ValueError("no image in the GIF")


def _table_bits(table: bytes) -> int:
    """The size field of a colour table of len(table) // 3 entries (2**(bits+1))."""
    entries = max(len(table) // 3, 2)
    bits = max(entries.bit_length() - 2, 0)
    return min(bits, 7)


class _GifStream:
    """Writes a looping GIF frame by frame; identical consecutive frames are merged."""

    def __init__(self, fh: BinaryIO, size: tuple[int, int], loop: bool) -> None:
        self.fh = fh
        self.size = size
        self.loop = loop
        self._pending: tuple[bytes, int, bytes] | None = None  # key, delay, encoded
        self._started = False

    def _header(self, table: bytes, bits: int) -> None:
        # the logical screen takes the first frame's colour table as the global one (as
        # Pillow writes it; readers treat a first frame with only a local table unevenly)
        w, h = self.size
        self.fh.write(b"GIF89a" + struct.pack("<HHBBB", w, h, 0x80 | bits, 0, 0) + table)
        if self.loop:  # the NETSCAPE2.0 application extension: repeat forever
            self.fh.write(b"\x21\xff\x0bNETSCAPE2.0\x03\x01\x00\x00\x00")
        self._started = True

    def add(self, pixels: np.ndarray, delay_cs: int) -> None:
        key = hashlib.blake2b(pixels.tobytes(), digest_size=16).digest()
        if self._pending is not None and self._pending[0] == key:
            k, d, enc = self._pending
            self._pending = (k, d + delay_cs, enc)
            return
        self._flush()
        from PIL import Image

        buf = io.BytesIO()
        Image.fromarray(pixels).save(buf, format="GIF", interlace=False)
        self._pending = (key, delay_cs, buf.getvalue())

    def _flush(self) -> None:
        if self._pending is None:
            return
        _, delay, encoded = self._pending
        table, image, transparent, interlaced = gif_frame_blocks(encoded)
        bits = _table_bits(table)
        table = table.ljust(3 * (2 << bits), b"\0")
        first = not self._started
        if first:
            self._header(table, bits)
        packed = (2 << 2) | (1 if transparent is not None else 0)  # disposal 2: background
        delay = max(0, min(int(delay), 0xFFFF))
        w, h = self.size
        self.fh.write(struct.pack("<BBBBHBB", 0x21, 0xF9, 4, packed, delay,
                                  transparent or 0, 0))
        # later frames bring their own (local) colour table
        flags = (0 if first else 0x80 | bits) | (0x40 if interlaced else 0)
        self.fh.write(struct.pack("<BHHHHB", 0x2C, 0, 0, w, h, flags))
        if not first:
            self.fh.write(table)
        self.fh.write(image)
        self._pending = None

    def close(self) -> None:
        self._flush()
        if not self._started:
            raise ValueError("a GIF needs at least one frame")
        self.fh.write(b";")


#: The fastest GIF: its frame delays are whole hundredths of a second, and browsers play a
#: delay under 2 (20 ms: above 50 fps) at 10 (100 ms), five to ten times too slow.
MAX_GIF_FPS = 50.0


def check_gif(indices, options) -> None:
    """Refuse, before any work, a GIF faster than :data:`MAX_GIF_FPS` (ValueError)."""
    fps = options.fps
    if fps > MAX_GIF_FPS:
        raise ValueError(
            f"a GIF plays at most {MAX_GIF_FPS:g} frames per second, not {fps:g}: its frame "
            f"delays are whole hundredths of a second, and browsers show delays under "
            f"20 ms at 100 ms; use fps={MAX_GIF_FPS:g} or less, or write an MP4 or an "
            f"animated SVG")


def _delay_cs(fps: float) -> int:
    # GIF delays are in hundredths of a second
    return max(1, int(round(100 / fps)))


def write_gif(job) -> None:
    """An animated GIF of the job's frames at ``fps``, looping unless ``loop`` is off."""
    renderer = job.renderer()
    st = renderer.style
    delay = _delay_cs(job.options.fps)
    with open(job.paths[0], "wb") as fh:
        gif = _GifStream(fh, (st.width, st.height), job.options.loop)
        for q in job.indices:
            gif.add(renderer.render_array(job.frames[q]), delay)
            job.tick(1)
        gif.close()


def gif_frame_count(path: Path) -> int:
    """The frames of a GIF file, counted from its block structure (nothing decoded).

    Raises
    ------
    ValueError
        The file is not a whole GIF: a bad header, a block cut short, no trailer.
    """
    with open(path, "rb") as fh:
        data = fh.read()
    if data[:6] not in (b"GIF87a", b"GIF89a") or len(data) < 14:
        raise ValueError("no GIF header")
    pos = 13
    if data[10] & 0x80:
        pos += 3 * (2 << (data[10] & 7))
    frames = 0
    try:
        while True:
            block = data[pos]
            if block == 0x3B:  # the trailer: the file is whole
                return frames
            if block == 0x21:
                pos = _sub_blocks(data, pos + 2)
            elif block == 0x2C:
                flags = data[pos + 9]
                pos += 10
                if flags & 0x80:
                    pos += 3 * (2 << (flags & 7))
                pos = _sub_blocks(data, pos + 1)
                frames += 1
            else:
                raise ValueError(f"unknown block 0x{block:02x} at byte {pos}")
    except IndexError:
        raise ValueError(f"cut short at byte {len(data):,}") from None


def verify_gif(path: Path, job) -> None:
    """The finished GIF is whole, with at least one frame (an encoder's result is checked)."""
    try:
        frames = gif_frame_count(path)
    except ValueError as exc:
        raise OSError(f"the GIF written is not whole ({exc})") from None
    if not 1 <= frames <= len(job.indices):
        raise OSError(f"the GIF written has {frames} frames for {len(job.indices)}")


# -- MP4 -------------------------------------------------------------------------------


def _ffmpeg() -> str:
    exe = ffmpeg.find_ffmpeg()
    if exe is None:  # it was there when the export was checked, and is gone
        raise OSError(ffmpeg.missing() or ffmpeg.NOT_FOUND)
    return exe


def _last_message(log: BinaryIO) -> str:
    """ffmpeg's message to quote: the one naming a system error, else its last line."""
    log.seek(0)
    lines = [ln.strip() for ln in log.read()[-8192:].decode("utf-8", "replace").splitlines()]
    lines = [ln for ln in lines if ln]
    for cause in (errno.ENOSPC, errno.EDQUOT, errno.EACCES, errno.EROFS, errno.EIO):
        text = os.strerror(cause)
        if any(text in ln for ln in lines):
            return text
    return lines[-1] if lines else "no message"


@contextlib.contextmanager
def _encoder(path: Path, size: tuple[int, int], fps: float) -> Iterator[subprocess.Popen]:
    """ffmpeg reading raw RGB frames from its stdin, writing H.264 to ``path``.

    Its messages go to a temporary file, not to the terminal. On any exception the
    encoder is killed and waited for, so no process outlives the export.
    """
    w, h = size
    rate = str(Fraction(fps).limit_denominator(1001))
    exe = _ffmpeg()
    cmd = [exe, "-nostdin", "-hide_banner", "-loglevel", "error", "-y",
           "-f", "rawvideo", "-pix_fmt", "rgb24", "-s", f"{w}x{h}", "-r", rate, "-i", "-",
           "-an", "-c:v", "libx264", "-pix_fmt", "yuv420p", "-crf", "15",
           "-movflags", "+faststart", "-f", "mp4", str(path)]
    with tempfile.TemporaryFile() as log:
        # its own session: a Ctrl-C in the terminal reaches us, and we stop it cleanly
        try:
            p = subprocess.Popen(cmd, stdin=subprocess.PIPE, stdout=subprocess.DEVNULL,
                                 stderr=log, start_new_session=True)
        except OSError as exc:  # gone (or no longer executable) since it was found
            raise OSError(ffmpeg.cannot_run(exe, exc)) from None
        stdin = cast(IO[bytes], p.stdin)  # stdin=PIPE: a pipe, never None
        try:
            yield p
            with contextlib.suppress(BrokenPipeError):
                stdin.close()  # end of input; a stopped encoder's exit status says why
            code = p.wait()
        except BaseException:
            p.kill()
            with contextlib.suppress(OSError, ValueError):
                stdin.close()
            p.wait()
            raise
        if code != 0:
            raise OSError(f"the MP4 encoder (ffmpeg) failed with exit status {code}: "
                          f"{_last_message(log)}")


def write_mp4(job) -> None:
    """An H.264 MP4 of the job's frames at ``fps`` (needs an ffmpeg, see :mod:`.ffmpeg`)."""
    from .frame_render import qimage_to_array

    renderer = job.renderer()
    st = renderer.style
    with _encoder(job.paths[0], (st.width, st.height), job.options.fps) as p:
        stdin = cast(IO[bytes], p.stdin)  # _encoder opens it with stdin=PIPE
        for q in job.indices:
            rgb = qimage_to_array(renderer.render(job.frames[q]), alpha=False)
            try:
                stdin.write(np.ascontiguousarray(rgb).data)
            except BrokenPipeError:
                break  # the encoder stopped: its exit status says why
            job.tick(1)


def verify_mp4(path: Path, job) -> None:
    """The finished video has every frame (ffmpeg reads it back)."""
    try:
        frames = ffmpeg.count_frames(_ffmpeg(), path)
    except (RuntimeError, OSError, ValueError) as exc:
        raise OSError(f"the MP4 written cannot be read back ({_one(exc)})") from None
    if frames != len(job.indices):
        raise OSError(f"the MP4 written has {frames} frames instead of {len(job.indices)}")


def _one(exc: BaseException) -> str:
    text = " ".join(str(exc).split())
    return text if len(text) <= 200 else text[:200] + "…"
