"""Issue 24, items 1 and 6: every file of an output obeys the main file's consent rule and
the set is committed whole or not at all; a ``--force`` sequence is the new run alone.

The cases iterate over the format table (:data:`fdstudio.io.formats.FORMATS`), so a format
added later — with its companion files declared by its writer
(:func:`fdstudio.io.atomic.with_companions`) — is held to the same rule: it writes exactly
its planned set, each file of which is refused when present, replaced only with
``overwrite``, a symlink there treated as the main file's, and nothing of it is left when
the commit fails.
"""

from __future__ import annotations

import dataclasses
import errno
import json
import os
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from fdstudio import core
from fdstudio.io import atomic, formats, sprites
from fdstudio.io import export as ex
from fdstudio.io.frame_style import Style

KEYS = list(formats.FORMATS)


def frames(q: int = 6, n: int = 64) -> np.ndarray:
    a, b = core.match_pair(core.preset("star:5", n), core.preset("heart", n))
    return core.interpolate(a, b, q, "hfs")


def row_of(key: str) -> formats.Format:
    row = formats.FORMATS[key]
    why = row.available()
    if why is not None:
        pytest.skip(why)
    return row


def sample(key: str) -> np.ndarray:
    return frames(1) if formats.FORMATS[key].pair else frames()


def opts(**kw) -> ex.ExportOptions:
    return ex.ExportOptions(style=Style(width=48, height=48, margin=3), **kw)


def out_path(folder: Path, key: str) -> Path:
    return folder / f"o{formats.FORMATS[key].suffix}"


def plan(folder: Path, key: str) -> list[Path]:
    return ex.planned_outputs(out_path(folder, key), key, range(sample(key).shape[0]))


def export(folder: Path, key: str, **kw) -> list[Path]:
    return ex.export_frames(sample(key), out_path(folder, key), key, opts(**kw))


def listing(folder: Path) -> list[str]:
    return sorted(p.name for p in folder.iterdir())


def positions(files: list[Path], key: str) -> list[int]:
    """The files of a set to try one at a time: the first, the last frame of a
    sequence, and every companion."""
    mains = len(files) - len(ex._companions(formats.FORMATS[key], files[0], [0], None))
    return sorted({0, mains - 1, *range(mains, len(files))})


def test_the_sprite_atlas_is_declared_and_planned(tmp_path):
    # the example of the issue, through the format table
    assert ex.planned_outputs(tmp_path / "a.sprites.png", "sprites", range(4)) == [
        tmp_path / "a.sprites.png", tmp_path / "a.sprites.json"]
    assert atomic.companions_of(formats.resolve(formats.FORMATS["sprites"].writer)) \
        is sprites.companions


@pytest.mark.parametrize("key", KEYS)
def test_every_format_writes_exactly_its_planned_set(tmp_path, key):
    """A writer that wrote a file it did not declare (beside the target, by itself)
    would show up here: the folder holds the planned set and nothing else."""
    row_of(key)
    planned = plan(tmp_path, key)
    assert len({p.name for p in planned}) == len(planned)
    assert all(p.parent == tmp_path for p in planned)
    assert export(tmp_path, key) == planned
    assert listing(tmp_path) == sorted(p.name for p in planned)


@pytest.mark.parametrize("key", KEYS)
def test_every_file_of_the_set_is_refused_without_force(tmp_path, key):
    row_of(key)
    for i in positions(plan(tmp_path, key), key):
        folder = tmp_path / f"case{i}"
        folder.mkdir()
        victim = plan(folder, key)[i]
        victim.write_bytes(b"theirs")
        with pytest.raises(ex.OutputExists) as info:
            export(folder, key)
        msg = str(info.value)
        assert "\n" not in msg and msg.startswith(f"{victim} already exists ("), msg
        assert victim.read_bytes() == b"theirs"
        assert listing(folder) == [victim.name]  # nothing else written, nothing left


@pytest.mark.parametrize("key", KEYS)
def test_force_replaces_the_whole_set_keeping_each_files_permissions(tmp_path, key):
    row_of(key)
    planned = plan(tmp_path, key)
    for k, p in enumerate(planned):
        p.write_bytes(b"old")
        os.chmod(p, 0o640 if k % 2 else 0o604)
    export(tmp_path, key, overwrite=True)
    assert listing(tmp_path) == sorted(p.name for p in planned)
    for k, p in enumerate(planned):
        assert p.read_bytes() != b"old", p.name
        assert p.stat().st_mode & 0o777 == (0o640 if k % 2 else 0o604), p.name


@pytest.mark.parametrize("key", KEYS)
@pytest.mark.parametrize("dangling", [False, True])
def test_a_symlink_anywhere_in_the_set_is_treated_as_the_main_files(tmp_path, key,
                                                                    dangling):
    row_of(key)
    outside = tmp_path / "outside"
    outside.mkdir()
    results = {}
    for i in positions(plan(tmp_path, key), key):
        folder = tmp_path / f"case{i}"
        folder.mkdir()
        link = plan(folder, key)[i]
        target = outside / f"target{i}"
        if not dangling:
            target.write_bytes(b"the link's target")
        link.symlink_to(target)
        with pytest.raises(ex.OutputExists, match="already exist"):
            export(folder, key)
        assert link.is_symlink() and os.readlink(link) == str(target)
        assert listing(folder) == [link.name]
        export(folder, key, overwrite=True)
        # replaced itself, never followed: the link's target is as it was
        results[i] = (link.is_symlink(), link.is_file())
        assert target.exists() == (not dangling)
        if not dangling:
            assert target.read_bytes() == b"the link's target"
        assert listing(folder) == sorted(p.name for p in plan(folder, key))
    assert set(results.values()) == {(False, True)}  # the same for main file and companions


@pytest.mark.parametrize("key", KEYS)
@pytest.mark.parametrize("force", [False, True])
def test_a_folder_in_place_of_any_file_refuses_the_set_naming_it(tmp_path, key, force):
    row_of(key)
    for i in positions(plan(tmp_path, key), key):
        folder = tmp_path / f"case{i}"
        folder.mkdir()
        files = plan(folder, key)
        for p in files:
            p.write_bytes(b"old")
        files[i].unlink()
        files[i].mkdir()
        with pytest.raises(IsADirectoryError) as info:
            export(folder, key, overwrite=force)
        assert str(info.value) == f"{files[i]} is a folder, not a file"
        assert all(p.read_bytes() == b"old" for k, p in enumerate(files) if k != i)
        assert listing(folder) == sorted(p.name for p in files)


# -- the binding checks and the commit: all or nothing --------------------------------


def _fail_at(monkeypatch, which: int, exc: BaseException):
    """Make the ``which``-th placement of a file (0-based, -1: the last) raise ``exc``."""
    real = atomic._commit
    calls: list[Path] = []

    def commit(tmp, dest, overwrite):
        calls.append(dest)
        if len(calls) - 1 == which:
            raise exc
        real(tmp, dest, overwrite)
    monkeypatch.setattr(atomic, "_commit", commit)
    return calls


@pytest.mark.parametrize("key", KEYS)
@pytest.mark.parametrize("exc", [OSError(errno.EROFS, "Read-only file system"),
                                 KeyboardInterrupt()], ids=["EROFS", "interrupt"])
@pytest.mark.parametrize("at", ["main", "last"])
def test_a_failure_in_the_middle_of_the_commit_puts_every_old_file_back(
        tmp_path, monkeypatch, key, exc, at):
    row_of(key)
    planned = plan(tmp_path, key)
    for k, p in enumerate(planned):
        p.write_bytes(f"old {k}".encode())
    which = 0 if at == "main" else len(planned) - 1
    calls = _fail_at(monkeypatch, which, exc)
    with pytest.raises(type(exc)):
        export(tmp_path, key, overwrite=True)
    assert len(calls) == which + 1  # the ones before it had been put in place
    assert listing(tmp_path) == sorted(p.name for p in planned)  # and no temporaries
    for k, p in enumerate(planned):
        assert p.read_bytes() == f"old {k}".encode(), p.name


@pytest.mark.parametrize("key", ["sprites", "png", "svg", "gif"])
def test_a_failure_in_the_middle_of_a_new_set_leaves_nothing(tmp_path, monkeypatch, key):
    row_of(key)
    # the second file of a set (its only one for the GIF) fails to go in place
    _fail_at(monkeypatch, 0 if key == "gif" else 1, OSError(errno.ENOSPC, "No space"))
    with pytest.raises(OSError) as info:
        export(tmp_path, key)
    assert info.value.filename is not None and ".fdstudio" not in info.value.filename
    assert listing(tmp_path) == []


def test_the_failing_file_is_named_not_its_staging_name(tmp_path, monkeypatch):
    sheet = tmp_path / "sd.sprites.png"
    atlas = tmp_path / "sd.sprites.json"
    sheet.write_bytes(b"old sheet")
    atlas.write_bytes(b"old atlas")
    real = sprites._atlas_bytes

    def atlas_then_a_folder(data):  # the .json becomes a folder after the early check
        atlas.unlink()
        atlas.mkdir()
        return real(data)
    monkeypatch.setattr(sprites, "_atlas_bytes", atlas_then_a_folder)
    with pytest.raises(IsADirectoryError) as info:
        ex.export_frames(frames(), sheet, "sprites", opts(overwrite=True))
    assert info.value.filename == str(atlas)
    assert sheet.read_bytes() == b"old sheet" and atlas.is_dir()
    assert listing(tmp_path) == ["sd.sprites.json", "sd.sprites.png"]


@pytest.mark.parametrize("key", ["sprites", "png", "npz"])
def test_a_companion_appearing_during_the_export_is_kept(tmp_path, key):
    planned = plan(tmp_path, key)
    victim = planned[-1]

    def progress(done, total):
        if done >= 1 and not victim.exists():
            victim.write_bytes(b"theirs")
        return True

    with pytest.raises(ex.OutputExists):
        ex.export_frames(sample(key), out_path(tmp_path, key), key, opts(),
                         progress=progress)
    assert victim.read_bytes() == b"theirs" and listing(tmp_path) == [victim.name]


@pytest.mark.parametrize("stop", [KeyboardInterrupt, ex.ExportCancelled])
def test_stopped_between_staging_and_commit_nothing_moves(tmp_path, stop):
    sheet, atlas = plan(tmp_path, "sprites")
    sheet.write_bytes(b"old sheet")
    atlas.write_bytes(b"old atlas")
    seen = []

    def before_commit():
        stage = [p for p in tmp_path.iterdir() if p.name.startswith(atomic.STAGE_PREFIX)]
        seen.append(sorted(p.name for p in stage[0].iterdir()))  # both written, staged
        raise stop("stop") if stop is ex.ExportCancelled else stop()

    with pytest.raises(stop):
        ex.export_frames(frames(), sheet, "sprites", opts(overwrite=True),
                         before_commit=before_commit)
    assert seen == [[atlas.name, sheet.name]]
    assert sheet.read_bytes() == b"old sheet" and atlas.read_bytes() == b"old atlas"
    assert listing(tmp_path) == [atlas.name, sheet.name]


# -- the Python writer and a format added later -----------------------------------------


def test_write_sprites_commits_sheet_and_atlas_together(tmp_path):
    sheet, atlas = tmp_path / "w.sprites.png", tmp_path / "w.sprites.json"
    atlas.write_bytes(b"theirs")
    with pytest.raises(atomic.OutputExists):
        sprites.write_sprites(sheet, frames(), None, {"size": 32}, overwrite=False)
    assert listing(tmp_path) == [atlas.name] and atlas.read_bytes() == b"theirs"
    sprites.write_sprites(sheet, frames(), None, {"size": 32})
    doc = json.loads(atlas.read_text())
    assert Image.open(sheet).size == (doc["meta"]["size"]["w"], doc["meta"]["size"]["h"])
    assert listing(tmp_path) == [atlas.name, sheet.name]


def _meta_companions(target, indices, options):
    return [Path(target).with_suffix(".meta.txt"), Path(target).with_suffix(".count.txt")]


@atomic.with_companions(_meta_companions)
def _demo_writer(job):
    job.paths[0].write_text("main")
    first, second = _meta_companions(job.targets[0], job.indices, job.options)
    job.path_of(first).write_text(f"{len(job.indices)} frames")
    job.path_of(second).write_text(str(len(job.indices)))
    job.tick(len(job.indices))


@pytest.fixture
def demo_format():
    row = formats.Format("demo", "demo with two companions", (".demo",), "data",
                         _demo_writer, formats.RANGE)
    saved = dict(formats.FORMATS)
    formats.register_format(row)
    yield row
    formats.FORMATS.clear()
    formats.FORMATS.update(saved)


def test_a_format_added_later_gets_the_rule_from_its_declaration(tmp_path, demo_format):
    out = tmp_path / "x.demo"
    names = ["x.count.txt", "x.demo", "x.meta.txt"]
    assert sorted(p.name for p in ex.planned_outputs(out, "demo", range(7))) == names
    (tmp_path / "x.count.txt").write_text("theirs")
    with pytest.raises(ex.OutputExists, match="x.count.txt already exists"):
        ex.export_frames(frames(), out, options=opts())
    assert listing(tmp_path) == ["x.count.txt"]
    ex.export_frames(frames(), out, options=opts(overwrite=True))
    assert listing(tmp_path) == names
    assert (tmp_path / "x.count.txt").read_text() == "7"


def test_a_declared_companion_in_another_folder_is_refused(tmp_path, demo_format):
    @atomic.with_companions(lambda t, i, o: [Path(t).parent / "sub" / "x.meta"])
    def elsewhere(job):  # pragma: no cover - refused before it runs
        raise AssertionError("not reached")

    (tmp_path / "sub").mkdir()
    formats.register_format(dataclasses.replace(demo_format, writer=elsewhere))
    with pytest.raises(ValueError, match="one folder"):
        ex.export_frames(frames(), tmp_path / "x.demo", options=opts())
    assert listing(tmp_path) == ["sub"] and listing(tmp_path / "sub") == []


# -- item 6: a --force sequence is the new run alone ----------------------------------


def seq(folder: Path, key: str, **kw) -> list[Path]:
    return ex.export_frames(frames(9), folder / f"f{formats.FORMATS[key].suffix}", key,
                            opts(**kw))


@pytest.mark.parametrize("key", ["png", "svg"])
@pytest.mark.parametrize("new", [dict(last=2), dict(first=4, last=6), dict(step=4),
                                 dict(first=9)], ids=["0-2", "4-6", "step4", "9"])
def test_a_forced_shorter_sequence_leaves_only_its_frames(tmp_path, key, new):
    row_of(key)
    old = seq(tmp_path, key)
    assert len(old) == 10
    before = {p.name: p.read_bytes() for p in old}
    written = seq(tmp_path, key, overwrite=True, fixed_view=False, **new)
    assert listing(tmp_path) == sorted(p.name for p in written)
    q = ex.frame_indices(10, opts(**new))
    assert [p.name for p in written] == [f"f_{i:04d}{formats.FORMATS[key].suffix}" for i in q]
    assert any(before[p.name] != p.read_bytes() for p in written)  # the new run's frames


@pytest.mark.parametrize("key", ["png", "svg"])
def test_without_force_an_earlier_frame_of_the_name_refuses(tmp_path, key):
    row_of(key)
    seq(tmp_path, key, first=5)
    before = {n: (tmp_path / n).read_bytes() for n in listing(tmp_path)}
    with pytest.raises(ex.OutputExists) as info:
        seq(tmp_path, key, last=2)  # no name in common, but the sequence f exists
    suffix = formats.FORMATS[key].suffix
    assert str(info.value).startswith(f"{tmp_path / ('f_0005' + suffix)} and 4 more files "
                                      "already exist")
    assert {n: (tmp_path / n).read_bytes() for n in listing(tmp_path)} == before


def test_only_the_frames_of_that_name_go(tmp_path):
    outside = tmp_path.parent / f"{tmp_path.name}-outside.png"
    outside.write_bytes(b"linked")
    keep = ["f_0001.svg", "g_0001.png", "f_0001.png.bak", "f_001.png", "f-0001.png",
            "f_0001_0000.png", "F_0001.png", "f_00a1.png", "notes.txt"]
    for n in keep:
        (tmp_path / n).write_bytes(b"keep")
    (tmp_path / "f_0009.png").mkdir()  # a folder of that name is not a frame
    gone = ["f_0005.png", "f_10000.png", "f_123456.png"]
    for n in gone:
        (tmp_path / n).write_bytes(b"old frame")
    (tmp_path / "f_0008.png").symlink_to(outside)
    assert [p.name for p in ex.old_frames(tmp_path / "f.png", "png", range(3))] == sorted(
        [*gone, "f_0008.png"])
    seq(tmp_path, "png", last=2, overwrite=True)
    assert listing(tmp_path) == sorted([*keep, "f_0009.png", "f_0000.png", "f_0001.png",
                                        "f_0002.png"])
    assert outside.read_bytes() == b"linked"  # the link went, not what it pointed to
    outside.unlink()


def test_a_folder_target_sequence_replaces_its_own_frames(tmp_path):
    (tmp_path / "frame_0007.png").write_bytes(b"old")
    (tmp_path / "other_0007.png").write_bytes(b"keep")
    ex.export_frames(frames(9), tmp_path, "png", opts(last=1, overwrite=True))
    assert listing(tmp_path) == ["frame_0000.png", "frame_0001.png", "other_0007.png"]


def test_a_crash_between_commit_and_removal_is_finished_by_the_next_force(tmp_path,
                                                                          monkeypatch):
    seq(tmp_path, "png")

    def crash(old):
        raise KeyboardInterrupt
    monkeypatch.setattr(atomic, "_remove_stale", crash)
    with pytest.raises(KeyboardInterrupt):
        seq(tmp_path, "png", last=2, overwrite=True, fixed_view=False)
    # the documented state: the new frames whole, the old ones not yet removed
    assert len(listing(tmp_path)) == 10 and not any(
        n.startswith(".fdstudio") for n in listing(tmp_path))
    monkeypatch.undo()
    seq(tmp_path, "png", last=2, overwrite=True)
    assert listing(tmp_path) == ["f_0000.png", "f_0001.png", "f_0002.png"]


def test_an_old_frame_that_cannot_be_removed_is_reported(tmp_path, monkeypatch):
    seq(tmp_path, "png", last=4)
    real = Path.unlink

    def unlink(self, missing_ok=False):
        if self.name == "f_0004.png":
            raise PermissionError(errno.EACCES, "Permission denied", str(self))
        real(self, missing_ok)
    monkeypatch.setattr(Path, "unlink", unlink)
    with pytest.raises(OSError) as info:
        seq(tmp_path, "png", last=1, overwrite=True)
    msg = str(info.value)
    assert "f_0004.png" in msg and "could not be removed" in msg and "\n" not in msg
    assert "the new files are in place" in msg
    assert listing(tmp_path) == ["f_0000.png", "f_0001.png", "f_0004.png"]
