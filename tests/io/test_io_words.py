"""Words that say what happened (issue 24 §8, §9): hand-made points files whose contours
are too short are refused naming the contour; a shape too small to compute with is
refused naming the file; every system error is said in words naming the file it is
about (one table, :mod:`fdstudio.io.reporting`); a missing ffmpeg is said to be missing;
a GIF faster than a browser plays is refused, saying why."""

from __future__ import annotations

import errno
import json
import os
import stat
from pathlib import Path

import numpy as np
import pytest

from fdstudio import core
from fdstudio.io import export as ex
from fdstudio.io import ffmpeg, write_frames
from fdstudio.io.points import InputError
from fdstudio.io.project import ProjectError, load_project, read_project, save_project
from fdstudio.io.reading import ReadError, read_file
from fdstudio.io.reporting import os_message, os_problem, shown_path, write_problem
from fdstudio.io.shapes import load_compound, load_shape

ROOT = Path(__file__).resolve().parents[2]
EXAMPLES = ROOT / "resources" / "examples"
SHORT = "a closed curve needs at least 3 distinct vertices, got"


def circle(n: int, r: float = 1.0, c: complex = 0) -> np.ndarray:
    return c + r * np.exp(2j * np.pi * np.arange(n) / n)


# -- §8: a contour of fewer than 3 vertices, in every points reader ---------------------


def npz(path, row, offsets, holes=None):
    arrays = {"frames": np.asarray(row, dtype=complex)[None, :], "offsets": np.array(offsets)}
    if holes is not None:
        arrays["holes"] = np.array(holes)
    np.savez(path, **arrays)
    return path


def test_npz_of_one_vertex_contours_is_refused_naming_the_first(tmp_path):
    # the issue's file: two 1-vertex holes before a 261-vertex outer
    row = np.concatenate([[0.1 + 0.1j, 0.2 - 0.1j], circle(261)])
    p = npz(tmp_path / "one.npz", row, [0, 1, 2, 263], [True, True, False])
    want = f"{p}: contour 0: {SHORT} 1"
    for load in (load_shape, load_compound):
        with pytest.raises(InputError) as info:
            load(str(p))
        assert str(info.value) == want


@pytest.mark.parametrize(("offsets", "j", "got"), [
    ([0, 40, 42], 1, 2), ([0, 2, 42], 0, 2), ([0, 20, 21, 42], 1, 1),
])
def test_npz_names_the_short_contour(tmp_path, offsets, j, got):
    p = npz(tmp_path / "s.npz", circle(42), offsets)
    with pytest.raises(InputError) as info:
        load_compound(str(p))
    assert str(info.value) == f"{p}: contour {j}: {SHORT} {got}"


def test_npz_frame_of_collapsed_contour_is_still_left_out_with_a_note(tmp_path):
    # an export's contour shrunk to a point keeps its vertices (3 or more, all at one
    # place): left out with a note, not refused
    row = np.concatenate([circle(16, 5), np.full(8, 2 + 0j)])
    p = npz(tmp_path / "e.npz", row, [0, 16, 24], [False, False])
    notes: list[str] = []
    s = load_compound(str(p), notes=notes)
    assert len(s) == 1
    assert notes == [f"{p}: contour 1 is a single point in this frame; left out"]


def test_json_frames_with_offsets(tmp_path):
    pts = [[float(z.real), float(z.imag)] for z in circle(12)]
    p = tmp_path / "f.json"
    p.write_text(json.dumps({"frames": [pts], "offsets": [0, 10, 12], "holes": [False, True]}))
    for load in (load_shape, load_compound):
        with pytest.raises(InputError) as info:
            load(str(p))
        assert str(info.value) == f"{p}: contour 1: {SHORT} 2"


def test_json_list_of_contours(tmp_path):
    outer = [[float(z.real), float(z.imag)] for z in circle(12, 4)]
    p = tmp_path / "c.json"
    p.write_text(json.dumps({"contours": [outer, [[0.5, 0.5]]], "holes": [False, True]}))
    with pytest.raises(InputError) as info:
        load_compound(str(p))
    assert str(info.value) == f"{p}: contour 1: {SHORT} 1"


def test_csv_names_the_contour_by_its_number_in_the_file(tmp_path):
    lines = ["contour,vertex,x,y"]
    lines += [f"3,{v},{float(z.real)!r},{float(z.imag)!r}" for v, z in enumerate(circle(10, 4))]
    lines += ["7,0,0.5,0.5", "7,1,0.6,0.5"]
    p = tmp_path / "c.csv"
    p.write_text("\n".join(lines) + "\n")
    for load in (load_shape, load_compound):
        with pytest.raises(InputError) as info:
            load(str(p))
        assert str(info.value) == f"{p}: contour 7: {SHORT} 2"


def test_npy_of_two_vertices(tmp_path):
    p = tmp_path / "two.npy"
    np.save(p, np.array([0, 1 + 1j]))
    with pytest.raises(InputError) as info:
        load_shape(str(p))
    assert str(info.value) == f"{p}: {SHORT} 2"


def test_project_contour_of_one_vertex(tmp_path):
    doc = json.loads((EXAMPLES / "compound-ring-to-disc.fdstudio").read_text())
    doc["keys"][0]["contours"][1] = doc["keys"][0]["contours"][1][:1]
    p = tmp_path / "bad.fdstudio"
    p.write_text(json.dumps(doc))
    with pytest.raises(ProjectError) as info:
        load_project(p)
    assert str(info.value) == f"bad.fdstudio: the keys[0].contours[1] shape: {SHORT} 1"


# -- §9: a shape too small to compute with ------------------------------------------------

TINY = "across, too small to compute with (its area underflows to 0); scale it to at " \
       "least 1e-150 across"


def test_tiny_points_files_are_refused_naming_file_and_cause(tmp_path):
    z = 1e-300 * circle(20)
    csv = tmp_path / "t.csv"
    csv.write_text("".join(f"{float(v.real)!r},{float(v.imag)!r}\n" for v in z))
    npy = tmp_path / "t.npy"
    np.save(npy, z)
    js = tmp_path / "t.json"
    js.write_text(json.dumps({"contours": [[[float(v.real), float(v.imag)] for v in z],
                                           [[float(v.real), float(v.imag)] for v in 0.5 * z]]}))
    for p, load in ((csv, load_shape), (npy, load_shape), (js, load_compound)):
        with pytest.raises(InputError) as info:
            load(str(p))
        assert str(info.value) == f"{p}: the shape is 2e-300 {TINY}"


def test_small_but_computable_shapes_still_load(tmp_path):
    p = tmp_path / "s.npy"
    z = 1e-140 * circle(20)
    np.save(p, z)
    np.testing.assert_array_equal(load_shape(str(p)), z)
    a, b = core.match_pair(load_shape(str(p)), 1e-140 * core.preset("heart", 20))
    assert np.isfinite(core.interpolate(a, b, 4, "hfs")).all()


def test_tiny_project_is_refused_naming_the_key(tmp_path):
    doc = json.loads((EXAMPLES / "fig1a.fdstudio").read_text())
    doc["shapes"]["end"] = [[x * 1e-300, y * 1e-300] for x, y in doc["shapes"]["end"]]
    p = tmp_path / "tiny.fdstudio"
    p.write_text(json.dumps(doc))
    with pytest.raises(ProjectError) as info:
        read_project(p)
    assert str(info.value).startswith("tiny.fdstudio: key 1: the shape is ")
    assert str(info.value).endswith(TINY)


# -- §9: system errors in words -------------------------------------------------------------


@pytest.mark.parametrize(("code", "reading", "writing"), [
    # the system's words mislead or say nothing: said otherwise
    (errno.ENOENT, "no such file", "its folder does not exist"),
    (errno.EISDIR, "it is a folder, not a file", None),
    (errno.ENOTDIR, "a part of its path is not a folder", None),
    (errno.ENXIO, "it is a FIFO (named pipe) or a device with nothing at the other end, not "
                  "a regular file", None),
    (errno.ELOOP, "too many levels of symbolic links (a link that points to itself?)", None),
    (errno.EXDEV, "it is on another file system", None),
    (errno.EINVAL, "the name is not valid here", None),
    # they say it: kept
    (errno.EACCES, "Permission denied", None),
    (errno.ENOSPC, "No space left on device", None),
    (errno.EDQUOT, "Disk quota exceeded", None),
    (errno.EROFS, "Read-only file system", None),
])
def test_each_errno_in_words(code, reading, writing):
    exc = OSError(code, os.strerror(code), "/some/where/f.png")
    assert os_problem(exc) == reading
    assert os_problem(exc, writing=True) == (writing or reading)
    assert os_message(exc) == f"/some/where/f.png: {reading}"
    assert "Errno" not in os_message(exc)


def test_an_errno_not_in_the_table_is_the_systems_words():
    exc = OSError(errno.ECONNRESET, os.strerror(errno.ECONNRESET))
    assert os_problem(exc) == "Connection reset by peer"
    assert os_problem(OSError("the GIF written is not whole")) == "the GIF written is not whole"


def test_a_name_too_long_is_measured_and_shortened(tmp_path):
    name = "a" * 300 + ".csv"
    with pytest.raises(ReadError) as info:
        read_file(tmp_path / name, 100)
    assert info.value.problem == ("cannot read it: the file name is 304 bytes long (at most "
                                  "255 here)")
    with pytest.raises(InputError) as got:
        load_shape(str(tmp_path / name))
    assert str(got.value) == (f"{tmp_path}/{'a' * 40}…{'a' * 8}.csv: cannot read it: the file "
                              "name is 304 bytes long (at most 255 here)")
    deep = str(tmp_path) + "/b" * 2100
    exc = OSError(errno.ENAMETOOLONG, "File name too long", deep)
    assert os_problem(exc) == f"the path is {len(deep):,} bytes long (at most 4,096)"


def test_a_project_name_too_long(tmp_path):
    with pytest.raises(ProjectError) as info:
        read_project(tmp_path / ("p" * 300 + ".fdstudio"))
    assert str(info.value) == (f"cannot read {'p' * 40}…{'p' * 8}.fdstudio: the file name is "
                               "309 bytes long (at most 255 here)")


def test_shown_path_keeps_short_paths_and_cuts_long_parts():
    assert shown_path("/tmp/x/shape.csv") == "/tmp/x/shape.csv"
    long = "/tmp/" + "n" * 81 + "/" + "m" * 100
    assert shown_path(long) == f"/tmp/{'n' * 40}…{'n' * 8}/{'m' * 40}…{'m' * 8}"
    assert shown_path("q" * 200 + ".sprites.png") == f"{'q' * 40}…{'q' * 8}.sprites.png"


def test_write_problem_names_the_companion_not_the_main_file(tmp_path):
    target = tmp_path / "sd.sprites.png"
    # a rename of the atlas onto a folder: Python names the temporary and the destination
    exc = IsADirectoryError(errno.EISDIR, "Is a directory",
                            str(tmp_path / ".fdstudio-tmp-123-ab.sd.sprites.json.tmp"),
                            None, str(tmp_path / "sd.sprites.json"))
    assert write_problem(exc, target) == (f"cannot write {tmp_path}/sd.sprites.json: it is a "
                                          "folder, not a file")
    # a file written in the staging folder stands for its target
    staged = OSError(errno.ENOSPC, "No space left on device",
                     str(tmp_path / ".fdstudio-export-123-xy" / "sd.sprites.json"))
    assert write_problem(staged, target) == (f"cannot write {tmp_path}/sd.sprites.json: No "
                                             "space left on device")
    # a temporary file alone stands for the file of its name
    tmp = OSError(errno.EROFS, "Read-only file system",
                  str(tmp_path / ".fdstudio-tmp-9-zz.p.fdstudio.tmp"))
    assert write_problem(tmp, target) == (f"cannot write {tmp_path}/p.fdstudio: Read-only "
                                          "file system")
    assert write_problem(OSError("the encoder stopped"), target) == (
        f"cannot write {target}: the encoder stopped")


def test_the_sprite_atlas_that_is_a_folder_is_named(tmp_path, qapp, monkeypatch):
    from fdstudio.io import sprites

    atlas = tmp_path / "sd.sprites.json"
    real = sprites._atlas_bytes

    def then_a_folder(doc):  # after the checks, while the work runs: the commit fails
        atlas.mkdir()
        return real(doc)

    monkeypatch.setattr(sprites, "_atlas_bytes", then_a_folder)
    z = np.stack([circle(12)] * 3)
    with pytest.raises(OSError) as info:
        write_frames(tmp_path / "sd.sprites.png", z, overwrite=True)
    assert write_problem(info.value, tmp_path / "sd.sprites.png") == (
        f"cannot write {atlas}: it is a folder, not a file")


def test_a_full_disk_while_saving_a_project(tmp_path, monkeypatch):
    from fdstudio.io.project import files

    def full(*args, **kwargs):
        raise OSError(errno.ENOSPC, "No space left on device", str(tmp_path / "x"))

    monkeypatch.setattr(files, "atomic_write", full)
    state = load_project(EXAMPLES / "fig1a.fdstudio")
    with pytest.raises(ProjectError) as info:
        save_project(tmp_path / "p.fdstudio", state)
    assert str(info.value) == "cannot write p.fdstudio: No space left on device"


@pytest.mark.skipif(os.name != "posix", reason="FIFOs are POSIX")
def test_a_fifo_as_a_project(tmp_path):
    p = tmp_path / "f.fdstudio"
    os.mkfifo(p)
    with pytest.raises(ProjectError) as info:
        read_project(p)
    assert str(info.value) == ("cannot read f.fdstudio: is a FIFO (named pipe), not a regular "
                               "file (refused: reading it could block forever)")


def test_a_link_loop(tmp_path):
    (tmp_path / "a.csv").symlink_to("b.csv")
    (tmp_path / "b.csv").symlink_to("a.csv")
    with pytest.raises(InputError) as info:
        load_shape(str(tmp_path / "a.csv"))
    assert str(info.value) == (f"{tmp_path}/a.csv: cannot read it: too many levels of "
                               "symbolic links (a link that points to itself?)")


# -- §9: ffmpeg missing is said to be missing -------------------------------------------------


INSTALL = ("install the optional extra with `pip install fdstudio[video]` (imageio-ffmpeg, "
           "which bundles one) or put an ffmpeg on PATH (e.g. `apt install ffmpeg`)")


def test_an_ffmpeg_named_but_missing(tmp_path, monkeypatch):
    pytest.importorskip("imageio_ffmpeg")
    gone = str(tmp_path / "ffmpeg")
    monkeypatch.setenv("IMAGEIO_FFMPEG_EXE", gone)
    assert ffmpeg.find_ffmpeg() is None
    why = (f"MP4 export needs ffmpeg, and the ffmpeg {gone} (named by $IMAGEIO_FFMPEG_EXE) "
           f"does not exist: {INSTALL}, and fix or unset $IMAGEIO_FFMPEG_EXE; or export a "
           "GIF or a PNG sequence")
    assert ffmpeg.missing() == why
    with pytest.raises(ex.ExportError) as info:
        write_frames(tmp_path / "v.mp4", np.stack([circle(12)] * 2))
    assert str(info.value) == why
    assert sorted(os.listdir(tmp_path)) == []
    # a file that is not a program
    Path(gone).write_text("not a program")
    assert ffmpeg.find_ffmpeg() is None
    assert "is not an executable program" in ffmpeg.missing()


def test_an_ffmpeg_gone_between_the_check_and_the_run(tmp_path, monkeypatch, qapp):
    from fdstudio.io import animation

    gone = str(tmp_path / "bin" / "ffmpeg")
    monkeypatch.setattr(ffmpeg, "find_ffmpeg", lambda: gone)
    monkeypatch.setattr(ffmpeg, "missing", lambda: None)
    out = tmp_path / "v.mp4"
    with pytest.raises(OSError) as info:
        write_frames(out, np.stack([circle(12)] * 2), options={"size": 32})
    assert str(info.value) == (f"MP4 export needs ffmpeg, and the ffmpeg {gone} does not "
                               f"exist: {INSTALL}; or export a GIF or a PNG sequence")
    assert write_problem(info.value, out) == f"cannot write {out}: {info.value}"
    assert os.listdir(tmp_path) == []
    with pytest.raises(RuntimeError) as read_back:
        ffmpeg.count_frames(gone, out)
    assert str(read_back.value) == str(info.value)
    assert animation.MAX_GIF_FPS == 50


def test_an_ffmpeg_that_may_not_be_run(tmp_path):
    exe = tmp_path / "ffmpeg"
    exe.write_text("#!/bin/sh\n")
    exe.chmod(0o644)
    assert ffmpeg.cannot_run(str(exe), PermissionError(errno.EACCES, "Permission denied")) \
        .startswith(f"MP4 export needs ffmpeg, and the ffmpeg {exe} may not be run "
                    "(permission denied): ")
    assert stat.S_IMODE(exe.stat().st_mode) == 0o644


# -- §9: a GIF no faster than a browser plays -------------------------------------------------

GIF_FAST = ("a GIF plays at most 50 frames per second, not {}: its frame delays are whole "
            "hundredths of a second, and browsers show delays under 20 ms at 100 ms; use "
            "fps=50 or less, or write an MP4 or an animated SVG")


@pytest.mark.parametrize("fps", [50.5, 51, 60, 100, 240])
def test_gif_above_50_fps_is_refused_before_any_work(tmp_path, fps):
    z = np.stack([circle(12)] * 3)
    with pytest.raises(ex.ExportError) as info:
        write_frames(tmp_path / "g.gif", z, options={"fps": fps})
    assert str(info.value) == GIF_FAST.format(f"{fps:g}")
    assert os.listdir(tmp_path) == []


@pytest.mark.parametrize(("fps", "delay"), [(50, 2), (25, 4), (12, 8), (0.5, 200)])
def test_gif_at_or_under_50_fps_gets_its_delay(tmp_path, qapp, fps, delay):
    from PIL import Image

    z = np.stack([circle(12), circle(12, 2), circle(12, 3)])
    (g,) = write_frames(tmp_path / "g.gif", z, options={"fps": fps, "size": 32})
    with Image.open(g) as im:
        assert im.info["duration"] == delay * 10


@pytest.mark.parametrize("suffix", [".mp4", ".anim.svg", ".lottie.json", ".sprites.png"])
def test_other_animations_keep_their_fps_range(tmp_path, qapp, suffix):
    if suffix == ".mp4" and ffmpeg.find_ffmpeg() is None:
        pytest.skip("no ffmpeg")
    z = np.stack([circle(12), circle(12, 2)])
    out = write_frames(tmp_path / f"a{suffix}", z, options={"fps": 120, "size": 32})
    assert out[0].is_file()
