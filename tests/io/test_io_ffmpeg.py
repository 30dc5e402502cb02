"""Which ffmpeg writes MP4: imageio-ffmpeg's, else the one on PATH, else a refusal naming
both ways to get one; the written file is read back by the same ffmpeg."""

from __future__ import annotations

import subprocess
import sys

import numpy as np
import pytest

from fdstudio import core
from fdstudio.cli import run_cli
from fdstudio.io import export as ex
from fdstudio.io import ffmpeg
from fdstudio.io.formats import FORMATS
from fdstudio.io.frame_render import Style

imageio_ffmpeg = pytest.importorskip("imageio_ffmpeg")  # the real binary the tests run


def frames(q: int = 5) -> np.ndarray:
    a, b = core.match_pair(core.preset("star:5", 128), core.preset("heart", 128))
    return core.interpolate(a, b, q, "linear")


def opts(**kw) -> ex.ExportOptions:
    return ex.ExportOptions(style=Style(width=96, height=64, margin=4), **kw)


@pytest.fixture
def no_imageio(monkeypatch):
    """imageio-ffmpeg cannot be imported (as when the `video` extra is not installed)."""
    monkeypatch.setitem(sys.modules, "imageio_ffmpeg", None)


@pytest.fixture
def path_ffmpeg(tmp_path, monkeypatch, no_imageio):
    """PATH holds only an ``ffmpeg``: a link to imageio-ffmpeg's real binary."""
    folder = tmp_path / "bin"
    folder.mkdir()
    (folder / "ffmpeg").symlink_to(imageio_ffmpeg.get_ffmpeg_exe())
    monkeypatch.setenv("PATH", str(folder))
    return folder / "ffmpeg"


@pytest.fixture
def launched(monkeypatch):
    """The programs started through subprocess (the encoder and the read-back)."""
    seen: list[str] = []
    real = subprocess.Popen

    class Recording(real):
        def __init__(self, args, *a, **k):
            seen.append(str(args[0]))
            super().__init__(args, *a, **k)

    monkeypatch.setattr(subprocess, "Popen", Recording)
    return seen


def test_imageio_ffmpeg_comes_first(tmp_path, monkeypatch):
    other = tmp_path / "ffmpeg"
    other.write_text("#!/bin/sh\nexit 1\n")
    other.chmod(0o755)
    monkeypatch.setenv("PATH", str(tmp_path))
    assert ffmpeg.find_ffmpeg() == imageio_ffmpeg.get_ffmpeg_exe()
    # installed but without a binary it can find: the PATH one
    def none():
        raise RuntimeError("No ffmpeg exe could be found")

    monkeypatch.setattr(imageio_ffmpeg, "get_ffmpeg_exe", none)
    assert ffmpeg.find_ffmpeg() == str(other)


def test_path_ffmpeg_writes_and_checks_the_mp4(tmp_path, path_ffmpeg, launched):
    assert ffmpeg.find_ffmpeg() == str(path_ffmpeg)
    assert ex.video_available() and FORMATS["mp4"].available() is None
    out = ex.export_frames(frames(5), tmp_path / "v.mp4", options=opts(fps=12))
    assert out == [tmp_path / "v.mp4"]
    assert launched == [str(path_ffmpeg), str(path_ffmpeg)]  # encoder, then the read-back
    assert sorted(p.name for p in tmp_path.iterdir()) == ["bin", "v.mp4"]
    assert ffmpeg.count_frames(str(path_ffmpeg), out[0]) == 6
    reader = imageio_ffmpeg.read_frames(str(out[0]))  # an independent reader
    assert tuple(next(reader)["size"]) == (96, 64)
    assert sum(1 for _ in reader) == 6


def test_path_ffmpeg_short_file_is_refused(tmp_path, path_ffmpeg, monkeypatch):
    # the encoder "succeeds" but the file lacks frames: the read-back catches it
    monkeypatch.setattr(ffmpeg, "count_frames", lambda exe, path: 3)
    with pytest.raises(OSError, match="has 3 frames instead of 6"):
        ex.export_frames(frames(5), tmp_path / "v.mp4", options=opts())
    assert [p.name for p in tmp_path.iterdir()] == ["bin"]


def test_count_frames_of_a_damaged_file(tmp_path, path_ffmpeg):
    good = ex.export_frames(frames(29), tmp_path / "v.mp4", options=opts())[0]
    exe = str(path_ffmpeg)
    assert ffmpeg.count_frames(exe, good) == 30
    data = good.read_bytes()
    cut = tmp_path / "cut.mp4"
    cut.write_bytes(data[: len(data) // 2])
    try:
        assert ffmpeg.count_frames(exe, cut) < 30
    except RuntimeError:
        pass  # or ffmpeg refuses it outright
    junk = tmp_path / "junk.mp4"
    junk.write_bytes(b"not a video")
    with pytest.raises(RuntimeError, match="ffmpeg failed with exit status"):
        ffmpeg.count_frames(exe, junk)


def test_neither_is_refused_before_any_work(tmp_path, monkeypatch, no_imageio, capsys):
    monkeypatch.setenv("PATH", str(tmp_path))  # no ffmpeg there
    assert ffmpeg.find_ffmpeg() is None and not ex.video_available()
    why = FORMATS["mp4"].available()
    assert why == ffmpeg.NOT_FOUND and "\n" not in why
    assert "pip install fdstudio[video]" in why and "ffmpeg on PATH" in why
    with pytest.raises(ex.ExportError, match=r"needs ffmpeg and none was found"):
        ex.export_frames(frames(5), tmp_path / "v.mp4", options=opts())
    code = run_cli(["export", "--start", "star:5", "--end", "heart", "--mode", "linear",
                    "--frames", "5", "-o", str(tmp_path / "v.mp4")])
    out, err = capsys.readouterr()
    assert (code, out) == (2, "")
    assert err == f"fdstudio: error: {ffmpeg.NOT_FOUND}\n"
    assert list(tmp_path.iterdir()) == []
