"""Saves from the window, autosave and the API keep permissions as the CLI's writer does
(issue 24 §7): one writer (:mod:`fdstudio.io.atomic`), one behaviour — a replaced file
keeps its permission bits (a 0444 project stays 0444) and loses setuid, setgid and
sticky; a new one gets the umask. A read-only file is replaced only once the user says
so (the window's ``--force``)."""

from __future__ import annotations

import os
import shutil
import stat
from pathlib import Path

import numpy as np
import pytest
from PySide6.QtWidgets import QMessageBox

from fdstudio.cli import run_cli
from fdstudio.io.project import load_project, save_project
from fdstudio.model.autosave import Autosaver
from fdstudio.model.curve_commands import MoveVerticesCommand

ROOT = Path(__file__).resolve().parents[3]
EXAMPLE = ROOT / "resources" / "examples" / "fig1a.fdstudio"
Btn = QMessageBox.StandardButton
READ_ONLY = ("question", "Replace read-only file?",
             "“p.fdstudio” is read-only. Replace it anyway? It keeps its permissions (it stays "
             "read-only).")


def mode(path: Path) -> int:
    return stat.S_IMODE(path.stat().st_mode)


@pytest.fixture
def window(make_main_window, tmp_path):
    return make_main_window(show=False, autosave_path=tmp_path / "app" / "autosave.fdstudio")


def opened(window, tmp_path, bits: int) -> Path:
    """``p.fdstudio`` (the example) with ``bits``, open in the window and edited."""
    p = tmp_path / "p.fdstudio"
    shutil.copy(EXAMPLE, p)
    os.chmod(p, bits)
    assert window.files.open_path(str(p), ask=False)
    doc = window.document
    doc.undo_stack.push(MoveVerticesCommand(doc, doc.active, [3], 0.25 + 0.5j))
    return p


def test_a_read_only_project_is_not_replaced_without_asking(window, dialogs, tmp_path):
    p = opened(window, tmp_path, 0o444)
    before = p.read_bytes()
    dialogs.answer = Btn.Cancel
    assert not window.files.save()
    assert dialogs.calls == [READ_ONLY]
    assert p.read_bytes() == before and mode(p) == 0o444
    assert window.files.is_modified()
    assert sorted(os.listdir(tmp_path)) == ["app", "p.fdstudio", "settings.ini"]


def test_a_read_only_project_replaced_stays_read_only(window, dialogs, tmp_path):
    p = opened(window, tmp_path, 0o444)
    dialogs.answer = Btn.Yes
    assert window.files.save()
    assert dialogs.calls == [READ_ONLY]
    assert mode(p) == 0o444
    saved = load_project(p)
    np.testing.assert_array_equal(saved["start"], window.document.state()["start"])
    assert not window.files.is_modified()


@pytest.mark.parametrize(("bits", "kept"), [(0o640, 0o640), (0o600, 0o600), (0o664, 0o664),
                                            (0o4750, 0o750), (0o2755, 0o755)])
def test_a_writable_project_keeps_its_bits_without_a_question(window, dialogs, tmp_path,
                                                              bits, kept):
    p = opened(window, tmp_path, bits)
    assert window.files.save()
    assert dialogs.calls == []
    assert mode(p) == kept


def test_save_as_a_new_file_gets_the_umask(window, dialogs, tmp_path):
    old = os.umask(0o027)
    try:
        assert window.files.save_as(str(tmp_path / "new.fdstudio"))
    finally:
        os.umask(old)
    assert mode(tmp_path / "new.fdstudio") == 0o640


@pytest.mark.parametrize(("bits", "kept"), [(0o444, 0o444), (0o640, 0o640), (0o4750, 0o750),
                                            (0o1644, 0o644)])
def test_the_window_the_api_and_the_cli_give_the_same_mode(window, dialogs, tmp_path, bits,
                                                           kept, capsys):
    # the same file replaced by each writer: the same permission bits after
    dialogs.answer = Btn.Yes
    p = opened(window, tmp_path, bits)
    assert window.files.save()
    api = tmp_path / "api.fdstudio"
    shutil.copy(EXAMPLE, api)
    os.chmod(api, bits)
    save_project(api, load_project(EXAMPLE))
    cli = tmp_path / "cli.npz"
    cli.write_bytes(b"old")
    os.chmod(cli, bits)
    assert run_cli(["export", "--start", "circle", "--end", "heart", "--mode", "linear",
                    "--frames", "2", "-o", str(cli), "--force", "--quiet"]) == 0
    assert (mode(p), mode(api), mode(cli)) == (kept, kept, kept)


def test_autosave_is_written_by_the_same_writer(qapp, tmp_path, document):
    old = os.umask(0o077)
    try:
        saver = Autosaver(document, tmp_path / "app" / "a.fdstudio", is_modified=lambda: True)
        assert saver.write_now()
        path = Path(saver.path)
        assert mode(path) == 0o600
        os.chmod(path, 0o640)
        assert saver.write_now()
        assert mode(path) == 0o640
    finally:
        os.umask(old)
        saver.shutdown()


def test_autosave_failure_is_said_in_words(qapp, tmp_path, document):
    (tmp_path / "app").write_text("a file where the folder should be")
    saver = Autosaver(document, tmp_path / "app" / "a.fdstudio", is_modified=lambda: True)
    said: list[str] = []
    saver.failed.connect(said.append)
    try:
        assert not saver.write_now()
    finally:
        saver.shutdown()
    assert said == [f"Autosave failed: cannot make the folder {tmp_path / 'app'}: File exists"]
