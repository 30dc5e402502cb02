"""Outputs never lose work: every format on a full disk, a file appearing during the
export, signals, SIGKILL leftovers, setuid targets, a closed or full stdout, and one
stderr line for one error.

Each class of case is parametrised over every format (and more cases than the issue
listed). The full-disk cases need root to mount a small tmpfs; they are skipped
otherwise.
"""

from __future__ import annotations

import dataclasses
import os
import shutil
import signal
import stat
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

from fdstudio import core
from fdstudio.io import atomic
from fdstudio.io import export as ex
from fdstudio.io.frame_render import Style
from fdstudio.io.points import read_frames

ROOT = Path(__file__).resolve().parents[2]

#: one name of every single-file format, and the PNG/SVG sequences
SINGLE = ["a.gif", "a.mp4", "s.pdf", "s.sheet.png", "s.sheet.svg", "d.npz", "d.csv",
          "d.json"]
SEQUENCES = ["f.png", "f.svg"]
ALL = SINGLE + SEQUENCES


def frames(q: int = 8, n: int = 128) -> np.ndarray:
    a, b = core.match_pair(core.preset("star:5", n), core.preset("heart", n))
    return core.interpolate(a, b, q, "hfs")


def opts(**kw) -> ex.ExportOptions:
    return ex.ExportOptions(style=Style(width=96, height=96, margin=4), **kw)


def need(name: str) -> None:
    if name.endswith(".mp4") and not ex.video_available():
        pytest.skip("imageio-ffmpeg not installed")


def listing(folder: Path) -> list[str]:
    return sorted(p.name for p in folder.iterdir())


def cli(*args, cwd=None, stdin=None, shell_redirect: str = "", timeout=120):
    env = dict(os.environ, PYTHONPATH=str(ROOT), QT_QPA_PLATFORM="offscreen")
    cmd = [sys.executable, "-m", "fdstudio", *map(str, args)]
    if shell_redirect:
        line = " ".join(f"'{c}'" for c in cmd) + " " + shell_redirect
        return subprocess.run(["sh", "-c", line], capture_output=False, text=True, env=env,
                              cwd=cwd, timeout=timeout, stderr=subprocess.PIPE)
    return subprocess.run(cmd, capture_output=True, text=True, env=env, cwd=cwd,
                          timeout=timeout)


EXPORT = ["export", "--start", "star:5", "--end", "heart", "--mode", "hfs"]


# -- a file that appears while the export runs is never overwritten ------------------


@pytest.mark.parametrize("name", ALL)
def test_file_appearing_during_the_export_is_kept(tmp_path, name):
    need(name)
    targets = ex.planned_outputs(tmp_path / name, ex.detect_format(name), range(9))
    victim = targets[len(targets) // 2]

    def progress(done, total):
        if done >= 1 and not victim.exists():  # the work has started: someone writes
            victim.write_bytes(b"theirs")
        return True

    with pytest.raises(ex.OutputExists):
        ex.export_frames(frames(), tmp_path / name, options=opts(), progress=progress)
    assert victim.read_bytes() == b"theirs"
    assert listing(tmp_path) == [victim.name]  # nothing else: no temporaries, no half set


def test_commit_takes_back_what_it_placed(tmp_path):
    # the race at the very end: a sequence whose last file appears between the moves
    targets = [tmp_path / f"x_{i}.txt" for i in range(4)]
    with pytest.raises(atomic.OutputExists):
        with atomic.staged_outputs(targets) as paths:
            for p in paths:
                p.write_text("ours")
            targets[3].write_text("theirs")
    assert listing(tmp_path) == ["x_3.txt"] and targets[3].read_text() == "theirs"


def test_atomic_write_refuses_at_the_rename(tmp_path):
    dest = tmp_path / "late.bin"

    def sneaky(fh):
        dest.write_bytes(b"theirs")
        fh.write(b"ours")

    with pytest.raises(atomic.OutputExists):
        atomic.atomic_write(dest, sneaky, overwrite=False)
    assert dest.read_bytes() == b"theirs" and listing(tmp_path) == ["late.bin"]


def test_cli_no_force_holds_at_the_rename(tmp_path, monkeypatch, capsys):
    from fdstudio import cli
    from fdstudio.io import vertex_data

    out = tmp_path / "o.npz"
    real = vertex_data.write_frames_npz

    def slow_then_race(path, *a, **k):
        out.write_bytes(b"appeared")  # a concurrent export finished first
        real(path, *a, **k)

    monkeypatch.setattr(vertex_data, "write_frames_npz", slow_then_race)
    code = cli.run_cli(EXPORT + ["--frames", "4", "-o", str(out)])
    err = capsys.readouterr().err
    assert code == 2 and err.count("\n") == 1 and "already exists" in err
    assert out.read_bytes() == b"appeared" and listing(tmp_path) == ["o.npz"]


# -- permissions ---------------------------------------------------------------------


@pytest.mark.parametrize("name", ["a.gif", "d.npz", "s.pdf", "f.png"])
@pytest.mark.parametrize("bits", [stat.S_ISUID, stat.S_ISGID, stat.S_ISUID | stat.S_ISGID,
                                  stat.S_ISVTX])
def test_replacing_a_setuid_file_drops_the_bit(tmp_path, name, bits):
    target = ex.planned_outputs(tmp_path / name, ex.detect_format(name), range(9))[0]
    target.write_bytes(b"#!/bin/sh\n")
    os.chmod(target, 0o750 | bits)
    assert os.stat(target).st_mode & bits  # the file system kept it (root may set it)
    ex.export_frames(frames(), tmp_path / name, options=opts(overwrite=True))
    mode = stat.S_IMODE(os.stat(target).st_mode)
    assert mode == 0o750  # the permissions stay, the privilege bits go


def test_new_files_get_the_umask(tmp_path):
    old = os.umask(0o027)
    try:
        out = ex.export_frames(frames(), tmp_path / "f.png", options=opts())
    finally:
        os.umask(old)
    assert {stat.S_IMODE(p.stat().st_mode) for p in out} == {0o640}


# -- full disk: every encoder's result is checked --------------------------------------


@pytest.fixture
def small_disk(tmp_path):
    """A 200 KiB tmpfs (root only), unmounted afterwards."""
    if os.geteuid() != 0 or shutil.which("mount") is None:
        pytest.skip("mounting a small tmpfs needs root")
    m = tmp_path / "m"
    m.mkdir()
    r = subprocess.run(["mount", "-t", "tmpfs", "-o", "size=200k", "tmpfs", str(m)],
                       capture_output=True, text=True)
    if r.returncode != 0:
        pytest.skip(f"cannot mount a tmpfs here: {r.stderr.strip()}")
    try:
        yield m
    finally:
        subprocess.run(["umount", "-l", str(m)], check=False)


def fill(folder: Path, leave: int) -> None:
    """Fill the file system of ``folder`` until ``leave`` bytes are free."""
    st = os.statvfs(folder)
    free = st.f_bavail * st.f_frsize
    with open(folder / "filler", "wb") as fh:
        try:
            fh.write(b"\0" * max(0, free - leave))
        except OSError:
            pass


@pytest.mark.parametrize("name", ALL)
@pytest.mark.parametrize("force", [False, True])
def test_full_disk_is_an_error_and_keeps_the_old_file(small_disk, name, force):
    need(name)
    m = small_disk
    target = ex.planned_outputs(m / name, ex.detect_format(name), range(121))[0]
    if force:
        target.write_bytes(b"the good export")
    fill(m, 4096)
    args = [*EXPORT, "--frames", "120", "-n", "256", "-o", m / name]
    if not name.startswith("d."):
        args += ["-O", "size=400"]
    r = cli(*args, *(["--force"] if force else []))
    assert r.returncode == 2, r.stderr
    lines = r.stderr.splitlines()
    assert len(lines) == 1 and lines[0].startswith("fdstudio: error: cannot write"), r.stderr
    assert "No space left on device" in lines[0]
    expected = ["filler"] + ([target.name] if force else [])
    assert listing(m) == sorted(expected)  # no partial file, no temporary, no folder
    if force:
        assert target.read_bytes() == b"the good export"


# -- signals ----------------------------------------------------------------------------


def start_slow_export(folder: Path, name: str = "f.png") -> subprocess.Popen:
    env = dict(os.environ, PYTHONPATH=str(ROOT), QT_QPA_PLATFORM="offscreen")
    return subprocess.Popen(
        [sys.executable, "-m", "fdstudio", *EXPORT, "--frames", "4000", "-n", "2048",
         "-O", "size=1024", "-o", str(folder / name)],
        env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)


def wait_for_staging(folder: Path, proc: subprocess.Popen, timeout: float = 60) -> None:
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        stage = [p for p in folder.iterdir() if p.name.startswith(atomic.STAGE_PREFIX)]
        if stage and any(stage[0].iterdir()):
            return
        if proc.poll() is not None:
            raise AssertionError(f"the export ended early: {proc.stderr.read()}")
        time.sleep(0.05)
    raise AssertionError("the export never started writing")


@pytest.mark.slow
@pytest.mark.parametrize("sig", [signal.SIGTERM, signal.SIGHUP, signal.SIGINT])
def test_signals_clean_up(tmp_path, sig):
    proc = start_slow_export(tmp_path)
    try:
        wait_for_staging(tmp_path, proc)
        proc.send_signal(sig)
        _, err = proc.communicate(timeout=60)
    finally:
        if proc.poll() is None:
            proc.kill()
    assert proc.returncode == (130 if sig == signal.SIGINT else 128 + sig)
    assert err.count("\n") == 1 and err.startswith("fdstudio: error:")
    assert listing(tmp_path) == []


@pytest.mark.slow
def test_sigkill_leftovers_are_swept_by_the_next_run(tmp_path):
    proc = start_slow_export(tmp_path)
    try:
        wait_for_staging(tmp_path, proc)
        proc.kill()
        proc.wait(timeout=30)
    finally:
        if proc.poll() is None:
            proc.kill()
    left = listing(tmp_path)
    assert left and all(n.startswith(f"{atomic.STAGE_PREFIX}{proc.pid}-") for n in left)
    # a live process's temporaries (this test's own PID) are not touched
    live = tmp_path / f"{atomic.TMP_PREFIX}{os.getpid()}-abc.x.npz.tmp"
    live.write_bytes(b"busy")
    dead_file = tmp_path / f"{atomic.TMP_PREFIX}{proc.pid}-xyz.d.npz.tmp"
    dead_file.write_bytes(b"junk")
    r = cli(*EXPORT, "--frames", "3", "-o", tmp_path / "next.npz")
    assert r.returncode == 0, r.stderr
    assert listing(tmp_path) == sorted(["next.npz", live.name])


def test_sweep_keeps_what_is_not_a_leftover(tmp_path):
    keep = [".fdstudio-tmp-x-1", ".fdstudio-export-", "fdstudio-tmp-1-a", ".other.tmp",
            f".fdstudio-tmp-{os.getpid()}-a"]
    for n in keep:
        (tmp_path / n).write_bytes(b"")
    assert atomic.sweep_leftovers(tmp_path) == []
    assert listing(tmp_path) == sorted(keep)


# -- stdout and stderr -------------------------------------------------------------------


@pytest.mark.parametrize("redirect", [">&-", ">/dev/full", "| true"])
def test_closed_or_full_stdout_does_not_fail_a_written_file(tmp_path, redirect):
    out = tmp_path / "o.npz"
    r = cli(*EXPORT, "--frames", "4", "-o", out, shell_redirect=redirect)
    if redirect == "| true":  # the shell reports the last command of a pipe: check the file
        assert r.stderr == ""
    else:
        assert r.returncode == 0 and r.stderr == ""
    assert read_frames(out).shape == (5, 64)


@pytest.mark.parametrize("redirect", [">&-", ">/dev/full"])
def test_info_on_a_closed_stdout_is_quiet(redirect):
    r = cli("info", "star:5", shell_redirect=redirect)
    assert r.returncode == 0 and r.stderr == ""


@pytest.mark.parametrize("args", [
    ["-O", "fps=abc"], ["-O", "margin=NaN"], ["-O", "size=0"], ["--frames", "3", "-O",
                                                                  "first=9"],
    ["-O", "fps=" + "9" * 5000],
])
def test_one_stderr_line_per_error(tmp_path, args):
    base = [*EXPORT, "--frames", "4", "-o", tmp_path / "a.gif"]
    if "--frames" in args:
        base = [*EXPORT, "-o", tmp_path / "a.gif"]
    r = cli(*base, *args)
    assert r.returncode == 2
    assert r.stderr.count("\n") == 1 and r.stderr.startswith("fdstudio: error: ")
    assert r.stdout == "" and listing(tmp_path) == []


def test_mp4_encoder_failure_is_one_line(tmp_path, monkeypatch):
    pytest.importorskip("imageio_ffmpeg")
    from fdstudio.io import animation

    monkeypatch.setattr(animation, "_ffmpeg", lambda: "false")  # exits 1 at once
    with pytest.raises(OSError, match="exit status 1"):
        ex.export_frames(frames(), tmp_path / "v.mp4", options=opts())
    assert listing(tmp_path) == []


def test_mp4_short_file_is_refused(tmp_path, monkeypatch):
    pytest.importorskip("imageio_ffmpeg")
    from fdstudio.io import ffmpeg

    # the encoder "succeeds" but the file lacks frames: the check of its result catches it
    monkeypatch.setattr(ffmpeg, "count_frames", lambda exe, path: 3)
    with pytest.raises(OSError, match="has 3 frames instead of 9"):
        ex.export_frames(frames(), tmp_path / "v.mp4", options=opts())
    assert listing(tmp_path) == []


@pytest.mark.parametrize("name, broken", [("a.gif", b"GIF89a\x10\x00"),
                                          ("s.pdf", b"%PDF-1.4\n"),
                                          ("s.sheet.png", b"\x89PNG\r\n\x1a\nshort")])
def test_truncated_encoder_output_is_refused(tmp_path, monkeypatch, name, broken):
    from fdstudio.io import formats

    row = formats.FORMATS[ex.detect_format(name)]
    real = formats.resolve(row.writer)

    def truncating(job):
        real(job)
        job.paths[0].write_bytes(broken)

    monkeypatch.setitem(formats.FORMATS, row.key,
                        dataclasses.replace(row, writer=truncating))
    with pytest.raises(OSError):
        ex.export_frames(frames(), tmp_path / name, options=opts())
    assert listing(tmp_path) == []


# -- bounded memory and size ---------------------------------------------------------


def test_gif_is_streamed(tmp_path):
    # the file grows while frames are still being drawn: frames go out as they come
    sizes = []

    def progress(done, total):
        stage = [p for p in tmp_path.iterdir() if p.name.startswith(atomic.STAGE_PREFIX)]
        if stage and done:
            sizes.append(sum(f.stat().st_size for f in stage[0].iterdir()))
        return True

    z = np.stack([r * core.star(7, 256, 0.5) for r in np.linspace(0.5, 1.0, 24)])
    big = ex.ExportOptions(style=Style(width=256, height=256, margin=4))
    ex.export_frames(z, tmp_path / "a.gif", options=big, progress=progress)
    assert len(sizes) == 24
    assert sizes == sorted(sizes)
    assert 0 < sizes[11] < sizes[-1]  # half-way, half the file is already out


@pytest.mark.parametrize("name", ["x.sheet.svg", "x.sheet.png", "x.pdf"])
def test_contact_sheet_cells_are_capped(tmp_path, name):
    z = np.repeat(core.circle(8)[None], 2000, axis=0)
    with pytest.raises(ex.ExportError, match="at most 1,024 frames"):
        ex.export_frames(z, tmp_path / name, options=opts())
    ex.export_frames(z, tmp_path / name, options=opts(step=2, last=1951))  # 976 cells
    assert listing(tmp_path) == [name]


def test_contact_sheet_page_is_capped_before_work(tmp_path):
    z = np.repeat(core.circle(8)[None], 1024, axis=0)
    big = ex.ExportOptions(style=Style(width=16384, height=64, margin=4))
    with pytest.raises(ex.ExportError, match="too large"):
        ex.export_frames(z, tmp_path / "s.sheet.png", options=big)
    assert listing(tmp_path) == []


def test_cli_million_frame_sheet_is_refused_at_once(tmp_path):
    t0 = time.perf_counter()
    # --frames past 100,000 (limits.MAX_FRAMES, issue 24) is refused by the parser; the
    # sheet's own cap still comes before the interpolation
    r = cli(*EXPORT, "--frames", "100000", "-o", tmp_path / "x.sheet.svg")
    assert time.perf_counter() - t0 < 30
    assert r.returncode == 2 and r.stderr.count("\n") == 1
    assert "at most 1,024 frames" in r.stderr and "100,001" in r.stderr
    assert listing(tmp_path) == []


# -- a typo'd subcommand -----------------------------------------------------------------


@pytest.mark.parametrize("word, hint", [("exprot", "export"), ("expor", "export"),
                                        ("EXPORT", "export"), ("pari", "pair"),
                                        ("inf", "info"), ("infos", "info"),
                                        ("zzz", None), ("missing.fdstudio", None)])
def test_typo_subcommand_is_an_error_with_a_hint(tmp_path, monkeypatch, capsys, word, hint):
    import fdstudio.__main__ as entry
    import fdstudio.launch

    def no_gui(args):
        raise AssertionError("the GUI must not open")

    monkeypatch.setattr(fdstudio.launch, "launch_gui", no_gui)
    monkeypatch.chdir(tmp_path)
    assert entry.main([word, "--start", "star:5"]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and err.startswith("fdstudio: error:")
    if hint:
        assert f"did you mean {hint}?" in err
    else:
        assert "did you mean" not in err


def test_existing_file_argument_still_opens_the_gui(tmp_path, monkeypatch):
    import fdstudio.__main__ as entry
    import fdstudio.launch

    opened = []
    monkeypatch.setattr(fdstudio.launch, "launch_gui", lambda args: opened.append(args) or 0)
    p = tmp_path / "p.fdstudio"
    p.write_text("{}")
    assert entry.main([str(p)]) == 0 and opened == [[str(p)]]
    assert entry.main([]) == 0 and opened[-1] == []


# -- issue 24: every file of an output's set, for every format of the table ------------


@pytest.mark.parametrize("key", list(ex.FORMATS))
def test_any_file_of_the_set_appearing_during_the_export_is_kept(tmp_path, key):
    row = ex.FORMATS[key]
    if row.available() is not None:
        pytest.skip(row.available())
    z = frames(1) if row.pair else frames()
    out = tmp_path / f"o{row.suffix}"
    targets = ex.planned_outputs(out, key, range(z.shape[0]))
    victim = targets[-1]  # a companion (the sprite atlas), the last frame, or the file

    def progress(done, total):
        if done >= 1 and not victim.exists():
            victim.write_bytes(b"theirs")
        return True

    with pytest.raises(ex.OutputExists):
        ex.export_frames(z, out, key, opts(), progress=progress)
    assert victim.read_bytes() == b"theirs"
    assert listing(tmp_path) == [victim.name]


@pytest.mark.parametrize("force", [False, True])
def test_full_disk_keeps_the_sprite_sheet_and_its_atlas(small_disk, force):
    m = small_disk
    sheet, atlas = m / "s.sprites.png", m / "s.sprites.json"
    if force:
        sheet.write_bytes(b"the good sheet")
        atlas.write_bytes(b"the good atlas")
    fill(m, 4096)
    r = cli(*EXPORT, "--frames", "60", "-O", "size=200", "-o", sheet,
            *(["--force"] if force else []))
    assert r.returncode == 2, r.stderr
    lines = r.stderr.splitlines()
    assert len(lines) == 1 and "No space left on device" in lines[0], r.stderr
    assert listing(m) == sorted(["filler"] + ([atlas.name, sheet.name] if force else []))
    if force:
        assert sheet.read_bytes() == b"the good sheet"
        assert atlas.read_bytes() == b"the good atlas"


def test_replacing_the_atlas_keeps_its_permissions_and_drops_setuid(tmp_path):
    sheet, atlas = tmp_path / "p.sprites.png", tmp_path / "p.sprites.json"
    sheet.write_bytes(b"old")
    atlas.write_bytes(b"old")
    os.chmod(sheet, 0o640 | stat.S_ISUID)
    os.chmod(atlas, 0o604 | stat.S_ISGID)
    ex.export_frames(frames(), sheet, "sprites", opts(overwrite=True))
    assert stat.S_IMODE(os.stat(sheet).st_mode) == 0o640
    assert stat.S_IMODE(os.stat(atlas).st_mode) == 0o604
