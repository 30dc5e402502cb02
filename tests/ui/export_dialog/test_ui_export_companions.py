"""File ▸ Export… and companion files (issue 24, items 1 and 6): the replace question names
every file the export would replace — the sprite atlas too — and the earlier frames of a
sequence that Replace removes; nothing is written before the answer, and Choose Another
Name picks a name none of whose files exist."""

from __future__ import annotations

import dataclasses
import json

import pytest
from PIL import Image
from PySide6.QtWidgets import QMessageBox

from fdstudio.io import export as ex
from fdstudio.io.frame_style import Style
from fdstudio.ui import export_dialog
from fdstudio.ui.export_dialog import ExportDialog, perform_export

OPTIONS = ex.ExportOptions(style=Style(width=40, height=40, margin=2))


@pytest.fixture
def replies(monkeypatch):
    """What the replace question answers, in turn; the questions asked are recorded."""
    queue: list[str] = []
    asked: list[str] = []

    def ask(parent, what, count):
        asked.append(what)
        return queue.pop(0)

    monkeypatch.setattr(export_dialog, "ask_replace", ask)
    monkeypatch.setattr(QMessageBox, "warning", staticmethod(
        lambda *a, **k: asked.append("warning: " + str(a[2]))))
    return queue, asked


def names(folder):
    return sorted(p.name for p in folder.iterdir())


def test_an_existing_atlas_alone_is_asked_about(document, replies, tmp_path):
    queue, asked = replies
    atlas = tmp_path / "o.sprites.json"
    atlas.write_text("theirs")
    queue.append(export_dialog.CANCEL)
    assert not perform_export(None, document, "sprites", str(tmp_path / "o.sprites.png"),
                              OPTIONS)
    assert asked == ["o.sprites.json already exists."]
    assert names(tmp_path) == ["o.sprites.json"] and atlas.read_text() == "theirs"


def test_sheet_and_atlas_are_both_named_and_replaced_together(document, replies, tmp_path):
    queue, asked = replies
    sheet, atlas = tmp_path / "o.sprites.png", tmp_path / "o.sprites.json"
    sheet.write_bytes(b"old")
    atlas.write_text("old")
    queue.append(export_dialog.REPLACE)
    assert perform_export(None, document, "sprites", str(sheet), OPTIONS)
    assert asked == ["o.sprites.png and o.sprites.json already exist."]
    doc = json.loads(atlas.read_text())
    assert Image.open(sheet).size == (doc["meta"]["size"]["w"], doc["meta"]["size"]["h"])
    assert export_dialog.last_notice().text().startswith(
        "Wrote 2 files, o.sprites.png … o.sprites.json")


def test_a_dangling_symlink_at_the_atlas_is_asked_about(document, replies, tmp_path):
    queue, asked = replies
    atlas = tmp_path / "o.sprites.json"
    atlas.symlink_to(tmp_path / "nowhere")
    queue.append(export_dialog.CANCEL)
    assert not perform_export(None, document, "sprites", str(tmp_path / "o.sprites.png"),
                              OPTIONS)
    assert asked == ["o.sprites.json already exists."] and atlas.is_symlink()


def test_replace_says_which_earlier_frames_go_and_removes_them(document, replies, tmp_path):
    queue, asked = replies
    out = tmp_path / "frame.png"
    ex.export_frames(document.sequence(), out, "png", OPTIONS)
    assert len(names(tmp_path)) == 20
    queue.append(export_dialog.REPLACE)
    assert perform_export(None, document, "png", str(out),
                          dataclasses.replace(OPTIONS, last=4))
    assert asked == ["5 of the files (such as frame_0000.png) already exist. Replacing also "
                     "removes the earlier 15 frames of this sequence that this export does "
                     "not write (frame_0005.png … frame_0019.png)."]
    assert names(tmp_path) == [f"frame_{q:04d}.png" for q in range(5)]


def test_earlier_frames_alone_are_asked_about(document, replies, tmp_path):
    queue, asked = replies
    (tmp_path / "frame_0030.png").write_bytes(b"old")
    (tmp_path / "frame_0031.png").write_bytes(b"old")
    queue.append(export_dialog.CANCEL)
    assert not perform_export(None, document, "png", str(tmp_path / "frame.png"), OPTIONS)
    assert asked == ["Replacing also removes the earlier 2 frames of this sequence that this "
                     "export does not write (frame_0030.png and frame_0031.png)."]
    assert names(tmp_path) == ["frame_0030.png", "frame_0031.png"]


def test_choose_another_name_skips_a_name_whose_atlas_exists(document, qtbot, tmp_path):
    (tmp_path / "o.sprites.png").write_bytes(b"mine")
    (tmp_path / "o-2.sprites.json").write_text("mine")  # o-2's sheet is free, its atlas not
    dlg = ExportDialog(document, None, "sprites")
    qtbot.addWidget(dlg)
    dlg.path.setText(str(tmp_path / "o.sprites.png"))
    dlg.choose_another_name()
    assert dlg.path.text() == str(tmp_path / "o-3.sprites.png")
