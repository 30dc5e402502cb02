"""Issue 24, items 1 and 6, through the command line: a companion file (the sprite atlas)
is refused without ``--force`` with the main file's one line and exit status 2, a folder
in its place is named, a signal never reports "nothing was written" after anything was,
two concurrent exports never leave an atlas of the other run's sheet, and a ``--force``
sequence is the new run alone.
"""

from __future__ import annotations

import json
import os
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest
from PIL import Image

from fdstudio.io import atomic, formats, sprites
from fdstudio.io import export as ex

ROOT = Path(__file__).resolve().parents[2]
EXPORT = ["export", "--start", "star:5", "--end", "heart", "--mode", "hfs"]
KEYS = [k for k in formats.FORMATS]


def listing(folder: Path) -> list[str]:
    return sorted(p.name for p in folder.iterdir())


def command(key: str, out: Path, *more: str, frames: int = 4) -> list[str]:
    row = formats.FORMATS[key]
    if row.pair:
        return ["pair", "--start", "star:5", "--end", "heart", "-o", str(out), *more]
    size = ["-O", "size=40"] if row.option("size") else []
    return [*EXPORT, "--frames", str(frames), *size, "-o", str(out), *more]


def planned(key: str, out: Path, frames: int = 4) -> list[Path]:
    return ex.planned_outputs(out, key, range(2 if formats.FORMATS[key].pair else frames + 1))


def one_line(capsys, code: int, expected: str) -> None:
    out, err = capsys.readouterr()
    assert code == 2 and out == "", err
    assert err == f"fdstudio: error: {expected}\n"


def atlas_matches_sheet(sheet: Path, atlas: Path) -> tuple[int, int]:
    """The atlas describes this sheet: its size, and every frame inside it. Returns the
    (cell width, frame count) of the run that wrote it."""
    doc = json.loads(atlas.read_text())
    w, h = Image.open(sheet).size
    assert (doc["meta"]["size"]["w"], doc["meta"]["size"]["h"]) == (w, h)
    cells = {(f["frame"]["w"], f["frame"]["h"]) for f in doc["frames"].values()}
    assert len(cells) == 1
    cw, chh = cells.pop()
    for f in doc["frames"].values():
        assert f["frame"]["x"] + cw <= w and f["frame"]["y"] + chh <= h
    return cw, len(doc["frames"])


@pytest.mark.parametrize("key", KEYS)
def test_the_last_file_of_every_set_is_refused_with_the_main_files_line(tmp_path, capsys,
                                                                       run, key):
    if formats.FORMATS[key].available() is not None:
        pytest.skip(formats.FORMATS[key].available())
    out = tmp_path / f"o{formats.FORMATS[key].suffix}"
    victim = planned(key, out)[-1]  # the atlas; the last frame; the file itself
    victim.write_bytes(b"theirs")
    code, out_text, err = run(capsys, *command(key, out))
    assert code == 2 and out_text == ""
    assert err == f"fdstudio: error: {victim} already exists (use --force to overwrite)\n"
    assert victim.read_bytes() == b"theirs" and listing(tmp_path) == [victim.name]


@pytest.mark.parametrize("existing", [["json"], ["png"], ["png", "json"]])
def test_the_sprite_atlas_refusal_is_one_stderr_line(tmp_path, capsys, existing):
    from fdstudio.cli import run_cli

    out = tmp_path / "sd.sprites.png"
    files = {"png": out, "json": tmp_path / "sd.sprites.json"}
    for k in existing:
        files[k].write_bytes(b"theirs " + k.encode())
    code = run_cli(command("sprites", out))
    # the main file is checked first, then the rest of the set: the same line either way
    one_line(capsys, code, f"{files[existing[0]]} already exists (use --force to overwrite)")
    assert listing(tmp_path) == sorted(files[k].name for k in existing)
    for k in existing:
        assert files[k].read_bytes() == b"theirs " + k.encode()
    # and --force replaces both, the atlas describing the sheet beside it
    assert run_cli(command("sprites", out, "--force")) == 0
    assert atlas_matches_sheet(out, files["json"]) == (40, 5)
    assert listing(tmp_path) == ["sd.sprites.json", "sd.sprites.png"]


def test_render_refuses_the_atlas_too(tmp_path, capsys):
    from fdstudio.cli import run_cli

    out = tmp_path / "r.sprites.png"
    atlas = tmp_path / "r.sprites.json"
    atlas.write_text("{}")
    code = run_cli(["render", "example:fig3-casting", "-O", "size=32", "-O", "step=20",
                    "-o", str(out)])
    one_line(capsys, code, f"{atlas} already exists (use --force to overwrite)")
    assert atlas.read_text() == "{}" and listing(tmp_path) == [atlas.name]


@pytest.mark.parametrize("force", [[], ["--force"]])
@pytest.mark.parametrize("which", ["png", "json"])
def test_a_folder_in_place_of_sheet_or_atlas_is_named(tmp_path, capsys, force, which):
    from fdstudio.cli import run_cli

    out = tmp_path / "sd.sprites.png"
    other = {"png": tmp_path / "sd.sprites.json", "json": out}[which]
    folder = {"png": out, "json": tmp_path / "sd.sprites.json"}[which]
    folder.mkdir()
    other.write_bytes(b"old")
    code = run_cli(command("sprites", out, *force))
    if which == "json" and not force:  # the sheet, checked first, is already refused
        one_line(capsys, code, f"{out} already exists (use --force to overwrite)")
    else:
        one_line(capsys, code, f"{folder} is a folder, not a file")
    assert other.read_bytes() == b"old" and folder.is_dir()
    assert listing(tmp_path) == ["sd.sprites.json", "sd.sprites.png"]


def test_a_folder_appearing_at_the_atlas_is_the_atlas_named(tmp_path, capsys, monkeypatch):
    from fdstudio.cli import run_cli

    out = tmp_path / "sd.sprites.png"
    atlas = tmp_path / "sd.sprites.json"
    out.write_bytes(b"old sheet")
    real = sprites._atlas_bytes

    def then_a_folder(doc):  # after the early check, while the work runs
        atlas.mkdir()
        return real(doc)
    monkeypatch.setattr(sprites, "_atlas_bytes", then_a_folder)
    code = run_cli(command("sprites", out, "--force"))
    one_line(capsys, code, f"cannot write {atlas}: it is a folder, not a file")
    assert out.read_bytes() == b"old sheet" and atlas.is_dir()
    assert listing(tmp_path) == [atlas.name, out.name]


# -- signals --------------------------------------------------------------------------


def _old_pair(tmp_path: Path) -> tuple[Path, Path]:
    out, atlas = tmp_path / "s.sprites.png", tmp_path / "s.sprites.json"
    out.write_bytes(b"old sheet")
    atlas.write_bytes(b"old atlas")
    return out, atlas


def test_sighup_before_the_commit_writes_nothing(tmp_path, capsys, monkeypatch):
    from fdstudio.cli import run_cli

    out, atlas = _old_pair(tmp_path)
    real = sprites.write_job

    @atomic.with_companions(sprites.companions)
    def write_then_hangup(job):
        real(job)  # both files written, staged
        os.kill(os.getpid(), signal.SIGHUP)  # noted; acted on before anything moves
    monkeypatch.setattr(sprites, "write_job", write_then_hangup)
    code = run_cli(command("sprites", out, "--force"))
    assert code == 128 + signal.SIGHUP
    assert capsys.readouterr().err == "fdstudio: error: stopped by SIGHUP; nothing was written\n"
    assert out.read_bytes() == b"old sheet" and atlas.read_bytes() == b"old atlas"
    assert listing(tmp_path) == [atlas.name, out.name]


def test_sighup_during_the_commit_says_the_files_were_written(tmp_path, capsys,
                                                              monkeypatch):
    from fdstudio.cli import run_cli

    out, atlas = _old_pair(tmp_path)
    real = atomic._commit_set

    def hangup_then_commit(*args):
        os.kill(os.getpid(), signal.SIGHUP)  # held while the set goes in place
        real(*args)
    monkeypatch.setattr(atomic, "_commit_set", hangup_then_commit)
    code = run_cli(command("sprites", out, "--force"))
    assert code == 128 + signal.SIGHUP
    assert capsys.readouterr().err == (f"fdstudio: error: stopped by SIGHUP after {out} was "
                                       "written\n")
    assert atlas_matches_sheet(out, atlas) == (40, 5)


def _env() -> dict[str, str]:
    return dict(os.environ, PYTHONPATH=str(ROOT), QT_QPA_PLATFORM="offscreen")


_HANGUP_EXPORT = [*EXPORT, "--frames", "80", "-O", "size=160"]


@pytest.fixture(scope="module")
def export_seconds(tmp_path_factory):
    """How long the export hung up below takes here, start to end (one run)."""
    folder = tmp_path_factory.mktemp("timing")
    t0 = time.monotonic()
    subprocess.run([sys.executable, "-m", "fdstudio", *_HANGUP_EXPORT, "-o",
                    str(folder / "t.sprites.png")], env=_env(), check=True,
                   capture_output=True)
    return time.monotonic() - t0


@pytest.mark.slow
@pytest.mark.parametrize("at", [0.0, 0.4, 0.6, 0.75, 0.85, 0.9, 0.95, 1.0, 1.05])
def test_sighup_at_any_moment_never_lies_about_the_atlas(tmp_path, export_seconds, at):
    """A real process hung up at a moment of the export (a fraction of its run time):
    either it says nothing was written and both old files are there, or both files are
    the new, matching set and it says so."""
    out, atlas = _old_pair(tmp_path)
    proc = subprocess.Popen(
        [sys.executable, "-m", "fdstudio", *_HANGUP_EXPORT, "-o", str(out), "--force"],
        env=_env(), stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        time.sleep(at * export_seconds)
        proc.send_signal(signal.SIGHUP)
        _, err = proc.communicate(timeout=120)
    finally:
        if proc.poll() is None:
            proc.kill()
    assert listing(tmp_path) == [atlas.name, out.name]  # no temporaries either
    if proc.returncode == -signal.SIGHUP:  # before Python set its handlers or after the
        # command put them back (it said nothing): the old pair, or the new matching pair
        if out.read_bytes() != b"old sheet":
            assert atlas_matches_sheet(out, atlas) == (160, 81)
        else:
            assert atlas.read_bytes() == b"old atlas"
    elif err == "fdstudio: error: stopped by SIGHUP; nothing was written\n":
        assert proc.returncode == 129
        assert out.read_bytes() == b"old sheet" and atlas.read_bytes() == b"old atlas"
    else:
        assert proc.returncode in (0, 129), err
        assert err in ("", f"fdstudio: error: stopped by SIGHUP after {out} was written\n")
        assert atlas_matches_sheet(out, atlas) == (160, 81)


# -- two exports at once --------------------------------------------------------------

#: a child export whose file moves are slowed at random, so the two runs' commits overlap
_RACER = """
import os, random, sys, time
from fdstudio.io import atomic
real = atomic._commit
def slow(tmp, dest, overwrite):
    time.sleep(random.uniform(0, 0.15))
    real(tmp, dest, overwrite)
atomic._commit = slow
from fdstudio.cli import run_cli
go = sys.argv[1]
while not os.path.exists(go):
    time.sleep(0.002)
sys.exit(run_cli(sys.argv[2:]))
"""


def _race(tmp_path: Path, rounds: int, argv_a: list[str], argv_b: list[str], check) -> None:
    for r in range(rounds):
        go = tmp_path / f"go{r}"
        procs = [subprocess.Popen([sys.executable, "-c", _RACER, str(go), *argv],
                                  env=_env(), stdout=subprocess.PIPE,
                                  stderr=subprocess.PIPE, text=True)
                 for argv in (argv_a, argv_b)]
        try:
            time.sleep(1.0)  # both imported and waiting
            go.write_text("")
            results = [p.communicate(timeout=120) for p in procs]
        finally:
            for p in procs:
                if p.poll() is None:
                    p.kill()
        assert [p.returncode for p in procs] == [0, 0], results
        go.unlink()
        check(r)


@pytest.mark.slow
def test_two_concurrent_sprite_exports_leave_one_runs_sheet_and_atlas(tmp_path):
    out_dir = tmp_path / "out"
    out_dir.mkdir()
    out = out_dir / "race.sprites.png"
    runs = {(40, 6): "a", (56, 9): "b"}
    seen = []

    def check(r):
        assert listing(out_dir) == ["race.sprites.json", "race.sprites.png"]
        seen.append(runs[atlas_matches_sheet(out, out_dir / "race.sprites.json")])

    _race(tmp_path, 6,
          [*EXPORT, "--frames", "5", "-O", "size=40", "-o", str(out), "--force"],
          [*EXPORT, "--frames", "8", "-O", "size=56", "-o", str(out), "--force"], check)
    assert len(seen) == 6


@pytest.mark.slow
def test_two_concurrent_sequence_exports_leave_one_runs_frames(tmp_path):
    out_dir = tmp_path / "out"
    out_dir.mkdir()
    out = out_dir / "f.png"

    def check(r):
        names = listing(out_dir)
        sizes = {Image.open(out_dir / n).size for n in names}
        assert (names, sizes) in (([f"f_{q:04d}.png" for q in range(10)], {(40, 40)}),
                                  ([f"f_{q:04d}.png" for q in range(4)], {(56, 56)}))

    _race(tmp_path, 5,
          [*EXPORT, "--frames", "9", "-O", "size=40", "-o", str(out), "--force"],
          [*EXPORT, "--frames", "3", "-O", "size=56", "-o", str(out), "--force"], check)


# -- a read-only folder ---------------------------------------------------------------


@pytest.fixture
def read_only_mount(tmp_path):
    """A tmpfs holding an old sheet and atlas, remounted read-only (root only)."""
    if os.geteuid() != 0 or shutil.which("mount") is None:
        pytest.skip("mounting a tmpfs needs root")
    m = tmp_path / "m"
    m.mkdir()
    r = subprocess.run(["mount", "-t", "tmpfs", "-o", "size=1m", "tmpfs", str(m)],
                       capture_output=True, text=True)
    if r.returncode != 0:
        pytest.skip(f"cannot mount a tmpfs here: {r.stderr.strip()}")
    try:
        (m / "ro.sprites.png").write_bytes(b"old sheet")
        (m / "ro.sprites.json").write_bytes(b"old atlas")
        subprocess.run(["mount", "-o", "remount,ro", str(m)], check=True)
        yield m
    finally:
        subprocess.run(["umount", "-l", str(m)], check=False)


@pytest.mark.parametrize("force", [[], ["--force"]])
def test_a_read_only_folder_keeps_sheet_and_atlas(read_only_mount, capsys, force):
    from fdstudio.cli import run_cli

    m = read_only_mount
    out = m / "ro.sprites.png"
    code = run_cli(command("sprites", out, *force))
    if force:
        one_line(capsys, code, f"cannot write {out}: Read-only file system")
    else:
        one_line(capsys, code, f"{out} already exists (use --force to overwrite)")
    assert (m / "ro.sprites.png").read_bytes() == b"old sheet"
    assert (m / "ro.sprites.json").read_bytes() == b"old atlas"
    assert listing(m) == ["ro.sprites.json", "ro.sprites.png"]


# -- item 6: --force leaves no stale frame --------------------------------------------


@pytest.mark.parametrize("suffix", [".png", ".svg"])
@pytest.mark.parametrize("old, new", [(9, 2), (12, 1), (3, 2)])
def test_a_forced_shorter_sequence_is_the_new_run_alone(tmp_path, capsys, suffix, old,
                                                        new):
    from fdstudio.cli import run_cli

    out = tmp_path / f"f{suffix}"
    assert run_cli([*EXPORT, "--frames", str(old), "-O", "size=32", "-o", str(out)]) == 0
    assert len(listing(tmp_path)) == old + 1
    capsys.readouterr()
    code = run_cli([*EXPORT, "--frames", str(new), "-O", "size=32", "-o", str(out)])
    one_line(capsys, code, f"{tmp_path / ('f_0000' + suffix)} and {old} more files already "
                           "exist (use --force to overwrite)")
    assert run_cli([*EXPORT, "--frames", str(new), "-O", "size=32", "-o", str(out),
                    "--force"]) == 0
    assert listing(tmp_path) == [f"f_{q:04d}{suffix}" for q in range(new + 1)]


def test_an_earlier_frame_alone_refuses_a_sequence_without_force(tmp_path, capsys):
    from fdstudio.cli import run_cli

    stale = tmp_path / "f_0007.png"
    stale.write_bytes(b"an earlier run's frame")
    code = run_cli([*EXPORT, "--frames", "2", "-O", "size=32", "-o", str(tmp_path / "f.png")])
    one_line(capsys, code, f"{stale} already exists (use --force to overwrite)")
    assert listing(tmp_path) == ["f_0007.png"]
