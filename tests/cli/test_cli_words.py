"""The CLI's words (issue 24 §8, §9): each refusal one line that names the file it is
about and says what is wrong in words — no ``[Errno N]``, no "No such file or directory"
for a missing program, no "Is a directory" of the wrong file, no name 300 characters
long — and ``info`` says a contour's direction as read and as used."""

from __future__ import annotations

import errno
import json
import os
import sys
from pathlib import Path

import numpy as np
import pytest

from fdstudio import core

ROOT = Path(__file__).resolve().parents[2]
EXAMPLES = ROOT / "resources" / "examples"
EXPORT = ["export", "--start", "circle", "--end", "heart", "--mode", "linear", "--frames", 3]
LONG = "a" * 300
CUT = "a" * 40 + "…" + "a" * 8


def say(capsys, run, *args) -> str:
    """The one error line of ``fdstudio ARGS`` (exit status 2, nothing on stdout)."""
    code, out, err = run(capsys, *args)
    assert (code, out) == (2, ""), err
    lines = err.splitlines()
    assert len(lines) == 1 and lines[0].startswith("fdstudio: error: "), err
    return lines[0][len("fdstudio: error: "):]


# -- info: the direction as read and as used -----------------------------------------------


def info_lines(capsys, run, *args) -> list[str]:
    code, out, err = run(capsys, "info", *args)
    assert (code, err) == (0, "")
    return out.splitlines()


def test_info_of_a_clockwise_outline_says_read_and_used(tmp_path, capsys, run):
    p = tmp_path / "cw.csv"
    p.write_text("0,0\n0,1\n1,1\n1,0\n")
    lines = info_lines(capsys, run, p)
    assert lines[3] == "  contour 0   N 4       signed area +1  outer (read CW, reversed)"
    assert lines[5] == ("measured     the outline as read (CW: a morph of two outlines keeps "
                        "it; as a contour, above, it is reversed)")
    assert lines[8:10] == ["signed area  -1", "orientation  CW"]
    code, out, _ = run(capsys, "info", p, "--json")
    doc = json.loads(out)
    assert doc["measured"] == "the outline as read"
    assert doc["contour_list"] == [{"N": 4, "signed_area": 1.0, "hole": False, "read": "CW"}]
    assert (doc["signed_area"], doc["orientation"]) == (-1.0, "CW")


def test_info_of_a_counter_clockwise_outline_has_nothing_to_reconcile(capsys, run):
    lines = info_lines(capsys, run, "circle")
    assert lines[3].endswith("  outer")
    assert lines[5] == "measured     the outline as read (CCW)"
    assert lines[9] == "orientation  CCW"


def test_info_of_a_clockwise_svg(tmp_path, capsys, run):
    p = tmp_path / "cw.svg"
    p.write_text('<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 10 10">'
                 '<path d="M1,1 L9,1 L9,9 L1,9 Z"/></svg>')
    lines = info_lines(capsys, run, p)
    assert lines[3].endswith("  outer (read CW, reversed)")
    assert float(lines[3].split()[6]) > 0
    assert lines[9] == "orientation  CW" and float(lines[8].split()[2]) < 0


def test_info_of_a_compound_says_each_reversed_contour(tmp_path, capsys, run):
    outer = core.preset("circle", 16) * 4
    hole = core.preset("circle", 8)  # counter-clockwise as written: a hole runs clockwise
    np.savez(tmp_path / "r.npz", frames=np.concatenate([outer, hole])[None],
             offsets=np.array([0, 16, 24]), holes=np.array([False, True]))
    lines = info_lines(capsys, run, tmp_path / "r.npz")
    assert lines[3].endswith("  outer")
    assert lines[4].endswith("  hole (read CCW, reversed)") and float(lines[4].split()[6]) < 0
    assert lines[6] == "measured     contour 0 as used"


# -- §8: short contours -----------------------------------------------------------------------


def test_export_from_an_npz_of_one_vertex_contours(tmp_path, capsys, run):
    row = np.concatenate([[0.1 + 0.1j, 0.2 - 0.1j], core.preset("circle", 261)])
    p = tmp_path / "one.npz"
    np.savez(p, frames=row[None], offsets=np.array([0, 1, 2, 263]),
             holes=np.array([True, True, False]))
    want = f"{p}: contour 0: a closed curve needs at least 3 distinct vertices, got 1"
    assert say(capsys, run, "export", "--start", p, "--end", "circle", "--mode", "linear",
               "--frames", 2, "-o", tmp_path / "o.npz") == want
    assert say(capsys, run, "info", p) == want
    assert sorted(os.listdir(tmp_path)) == ["one.npz"]


# -- §9: a shape too small to compute with --------------------------------------------------


def test_a_tiny_shape_names_file_and_cause(tmp_path, capsys, run):
    p = tmp_path / "tiny.csv"
    z = 1e-300 * core.preset("circle", 20)
    p.write_text("".join(f"{float(v.real)!r},{float(v.imag)!r}\n" for v in z))
    want = (f"{p}: the shape is 2e-300 across, too small to compute with (its area "
            "underflows to 0); scale it to at least 1e-150 across")
    assert say(capsys, run, "export", "--key", p, "--key", "heart", "--key", "circle",
               "--mode", "linear", "--frames", 3, "-o", tmp_path / "t.npz") == want
    assert say(capsys, run, "info", p) == want


# -- §9: GIF speed -----------------------------------------------------------------------------


@pytest.mark.parametrize("cmd", ["export", "render"])
def test_a_gif_above_50_fps_is_refused_saying_why(tmp_path, capsys, run, cmd):
    out = tmp_path / "g.gif"
    args = [*EXPORT, "-o", out] if cmd == "export" else ["render", "example:fig1a", "-o", out]
    assert say(capsys, run, *args, "-O", "fps=240") == (
        "a GIF plays at most 50 frames per second, not 240: its frame delays are whole "
        "hundredths of a second, and browsers show delays under 20 ms at 100 ms; use fps=50 "
        "or less, or write an MP4 or an animated SVG")
    assert os.listdir(tmp_path) == []


# -- §9: ffmpeg missing ------------------------------------------------------------------------


def test_a_missing_ffmpeg_is_said_missing(tmp_path, capsys, run, monkeypatch):
    pytest.importorskip("imageio_ffmpeg")
    gone = tmp_path / "nowhere" / "ffmpeg"
    monkeypatch.setenv("IMAGEIO_FFMPEG_EXE", str(gone))
    line = say(capsys, run, *EXPORT, "-o", tmp_path / "nf.mp4")
    assert line == (f"MP4 export needs ffmpeg, and the ffmpeg {gone} (named by "
                    "$IMAGEIO_FFMPEG_EXE) does not exist: install the optional extra with "
                    "`pip install fdstudio[video]` (imageio-ffmpeg, which bundles one) or put "
                    "an ffmpeg on PATH (e.g. `apt install ffmpeg`), and fix or unset "
                    "$IMAGEIO_FFMPEG_EXE; or export a GIF or a PNG sequence")
    assert "No such file or directory" not in line
    assert os.listdir(tmp_path) == []


# -- §9: the file concerned named, in words ------------------------------------------------------


def test_the_atlas_that_is_a_folder_is_named(tmp_path, capsys, run):
    # found before any work (the consent rule's check); one that appears while the work
    # runs is named the same by the commit (test_cli_companions.py)
    (tmp_path / "sd.sprites.json").mkdir()
    line = say(capsys, run, *EXPORT, "-o", tmp_path / "sd.sprites.png", "--force")
    assert line == f"{tmp_path}/sd.sprites.json is a folder, not a file"
    assert sorted(os.listdir(tmp_path)) == ["sd.sprites.json"]


def test_a_folder_at_the_atlas_while_writing_is_named(tmp_path, capsys, run, monkeypatch):
    from fdstudio.io import sprites

    atlas = tmp_path / "sd.sprites.json"
    real = sprites._atlas_bytes

    def then_a_folder(doc):
        atlas.mkdir()
        return real(doc)

    monkeypatch.setattr(sprites, "_atlas_bytes", then_a_folder)
    line = say(capsys, run, *EXPORT, "-o", tmp_path / "sd.sprites.png")
    assert line == f"cannot write {atlas}: it is a folder, not a file"
    assert sorted(os.listdir(tmp_path)) == ["sd.sprites.json"]


@pytest.mark.skipif(sys.platform == "win32", reason="FIFOs are POSIX")
@pytest.mark.parametrize("cmd", ["render", "info"])
def test_a_fifo_or_a_folder_as_a_project(tmp_path, capsys, run, cmd, monkeypatch):
    monkeypatch.chdir(tmp_path)
    os.mkfifo("pipe.fdstudio")
    os.mkdir("dir.fdstudio")
    extra = ["-o", "x.png"] if cmd == "render" else []
    assert say(capsys, run, cmd, "pipe.fdstudio", *extra) == (
        "pipe.fdstudio: is a FIFO (named pipe), not a regular file (a project is a file)")
    assert say(capsys, run, cmd, "dir.fdstudio", *extra) == (
        "dir.fdstudio: is a folder, not a regular file (a project is a file)")
    assert say(capsys, run, cmd, "none.fdstudio", *extra) == "none.fdstudio: no such project file"
    os.symlink("loop.fdstudio", "loop.fdstudio")
    assert say(capsys, run, cmd, "loop.fdstudio", *extra) == (
        "loop.fdstudio: too many levels of symbolic links (a link that points to itself?)")
    assert sorted(os.listdir(".")) == ["dir.fdstudio", "loop.fdstudio", "pipe.fdstudio"]


def test_names_too_long_are_said_in_words_and_shortened(tmp_path, capsys, run, monkeypatch):
    monkeypatch.chdir(tmp_path)
    too_long = "the file name is {} bytes long (at most 255 here)"
    assert say(capsys, run, "render", f"{LONG}.fdstudio", "-o", "x.png") == (
        f"{CUT}.fdstudio: {too_long.format(309)}")
    assert say(capsys, run, "info", f"{LONG}.csv") == (
        f"{CUT}.csv: cannot read it: {too_long.format(304)}")
    assert say(capsys, run, "info", f"{LONG}.svg") == (
        f"{CUT}.svg: cannot read it: {too_long.format(304)}")
    assert say(capsys, run, *EXPORT, "-o", f"{LONG}.npz") == f"{CUT}.npz: " \
        f"{too_long.format(304)}"
    assert say(capsys, run, *EXPORT, "-o", f"{LONG}.png") == f"{CUT}.png: " \
        f"{too_long.format(304)}"
    assert os.listdir(".") == []


@pytest.mark.parametrize(("code", "words"), [
    (errno.EROFS, "Read-only file system"), (errno.ENOSPC, "No space left on device"),
    (errno.EACCES, "Permission denied"), (errno.ENAMETOOLONG, None),
    (errno.ENXIO, "it is a FIFO (named pipe) or a device with nothing at the other end, not "
                  "a regular file"),
])
def test_a_raw_system_error_reaching_the_top_is_put_in_words(tmp_path, capsys, run,
                                                             monkeypatch, code, words):
    from fdstudio.cli import export as export_cmd

    where = str(tmp_path / ("n" * 300 if code == errno.ENAMETOOLONG else "f.npz"))

    def fail(*args, **kwargs):
        raise OSError(code, os.strerror(code), where)

    monkeypatch.setattr(export_cmd, "write", fail)
    line = say(capsys, run, *EXPORT, "-o", tmp_path / "f.npz")
    if words is None:
        assert line == f"{tmp_path}/{'n' * 40}…{'n' * 8}: the file name is 300 bytes long " \
                       "(at most 255 here)"
    else:
        assert line == f"{where}: {words}"
    assert "Errno" not in line
