"""File ▸ Export…: the dialog writes through the io exporter, asks before replacing files,
and a cancel leaves nothing behind."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from PIL import Image
from PySide6.QtWidgets import QDialog, QMessageBox, QProgressDialog

from fdstudio.io.formats import FORMATS
from fdstudio.io.points import read_frames
from fdstudio.ui import export_dialog
from fdstudio.ui.export_dialog import ExportDialog, run_export


@pytest.fixture
def answer(monkeypatch):
    """Drive the dialog: ``answer(fmt, path, **fields)`` sets what exec() 'chose'."""
    export_dialog._last.clear()
    chosen = {}

    def fake_exec(self):
        fmt, path, fields = chosen["fmt"], chosen["path"], chosen["fields"]
        self.format.setCurrentIndex(self.format.findData(fmt))
        self.path.setText(str(path))
        for name, value in fields.items():
            w = getattr(self, name)
            if hasattr(w, "setChecked") and isinstance(value, bool):
                w.setChecked(value)
            else:
                w.setValue(value)
        return QDialog.DialogCode.Accepted

    monkeypatch.setattr(ExportDialog, "exec", fake_exec)

    def set_answer(fmt, path, **fields):
        chosen.update(fmt=fmt, path=path, fields=fields)

    return set_answer


@pytest.fixture
def questions(monkeypatch):
    asked = []

    def ask(reply):
        def question(*args, **kwargs):
            asked.append(args[2] if len(args) > 2 else "")
            return reply
        monkeypatch.setattr(QMessageBox, "question", staticmethod(question))
    monkeypatch.setattr(QMessageBox, "warning", staticmethod(
        lambda *a, **k: asked.append("warning: " + str(a[2]))))
    ask(QMessageBox.StandardButton.No)
    return ask, asked


def test_png_sequence(document, answer, questions, tmp_path):
    answer("png", tmp_path / "out" / "frame.png", width_=120, height_=90)
    assert run_export(None, document)
    names = sorted(p.name for p in (tmp_path / "out").iterdir())
    assert names == [f"frame_{q:04d}.png" for q in range(20)]
    assert Image.open(tmp_path / "out" / "frame_0007.png").size == (120, 90)


def test_gif_transparent_and_range(document, answer, questions, tmp_path):
    answer("gif", tmp_path / "a.gif", width_=100, height_=100, transparent=True, first=2,
           last=9)
    assert run_export(None, document)
    img = Image.open(tmp_path / "a.gif")
    assert img.n_frames == 8 and img.size == (100, 100)
    assert img.convert("RGBA").getpixel((0, 0))[3] == 0


def test_contact_sheet_from_the_timeline_menu(document, answer, questions, tmp_path, qtbot):
    from fdstudio.ui.timeline import TimelinePane

    pane = TimelinePane(document)
    qtbot.addWidget(pane)
    answer("sheet-png", tmp_path / "s.sheet.png", width_=500)
    pane.export_sheet_action.trigger()
    assert Image.open(tmp_path / "s.sheet.png").size[0] == 500


def test_matched_pair_and_vertex_data(document, answer, questions, tmp_path):
    answer("pair-npz", tmp_path / "p.pair.npz")
    assert run_export(None, document)
    np.testing.assert_allclose(read_frames(tmp_path / "p.pair.npz"),
                               np.stack(document.matched_pair()))
    answer("csv", tmp_path / "d.csv")
    assert run_export(None, document)
    np.testing.assert_allclose(read_frames(tmp_path / "d.csv"), document.sequence())


@pytest.fixture
def replies(monkeypatch):
    """What the replace question answers, in turn; the questions asked are recorded."""
    queue: list[str] = []
    asked: list[str] = []

    def ask(parent, what, count):
        asked.append(what)
        return queue.pop(0)

    monkeypatch.setattr(export_dialog, "ask_replace", ask)
    return queue, asked


def _execs(monkeypatch, steps):
    """exec() plays ``steps``: each a (fmt, path) to accept with, or None to close."""
    seen: list[str] = []

    def fake_exec(self):
        step = steps.pop(0)
        seen.append(self.path.text())
        if step is None:
            return QDialog.DialogCode.Rejected
        fmt, path = step
        self.format.setCurrentIndex(self.format.findData(fmt))
        if path is not None:
            self.path.setText(str(path))
        return QDialog.DialogCode.Accepted

    monkeypatch.setattr(ExportDialog, "exec", fake_exec)
    return seen


def test_replace_writes_over(document, replies, questions, tmp_path, monkeypatch):
    queue, asked = replies
    keep = tmp_path / "a.gif"
    keep.write_bytes(b"old")
    _execs(monkeypatch, [("gif", keep)])
    queue.append(export_dialog.REPLACE)
    assert run_export(None, document)
    assert asked == ["a.gif already exists."]
    assert Image.open(keep).n_frames == 20


def test_choose_another_name_keeps_the_dialog_on_a_free_name(document, replies, questions,
                                                              tmp_path, monkeypatch):
    queue, asked = replies
    keep = tmp_path / "a.gif"
    keep.write_bytes(b"precious")
    seen = _execs(monkeypatch, [("gif", keep), ("gif", None)])
    queue.append(export_dialog.RENAME)
    assert run_export(None, document)
    assert keep.read_bytes() == b"precious"
    assert seen[1] == str(tmp_path / "a-2.gif")  # the dialog came back, on a free name
    assert Image.open(tmp_path / "a-2.gif").n_frames == 20


def test_cancel_at_the_question_keeps_the_dialog(document, replies, questions, tmp_path,
                                                  monkeypatch):
    queue, asked = replies
    keep = tmp_path / "a.gif"
    keep.write_bytes(b"precious")
    seen = _execs(monkeypatch, [("gif", keep), None])
    queue.append(export_dialog.CANCEL)
    assert not run_export(None, document)  # closed at the second showing
    assert len(seen) == 2 and seen[1] == str(keep)
    assert keep.read_bytes() == b"precious"


def test_export_says_what_it_wrote_with_open_folder(document, answer, questions, tmp_path,
                                                    monkeypatch, qtbot):
    opened = []
    monkeypatch.setattr(export_dialog, "open_folder", lambda folder: opened.append(folder))
    answer("png", tmp_path / "out" / "frame.png", width_=120, height_=90)
    assert run_export(None, document)
    box = export_dialog.last_notice()
    assert box is not None and box.isVisible() and not box.isModal()
    assert box.text().startswith("Wrote 20 files, frame_0000.png … frame_0019.png")
    assert str(tmp_path / "out") in box.text()
    button = next(b for b in box.buttons() if b.text() == "Open Folder")
    button.click()
    assert opened == [tmp_path / "out"]
    answer("gif", tmp_path / "m.gif", width_=100, height_=100)
    assert run_export(None, document)
    assert export_dialog.last_notice().text().startswith("Wrote m.gif (")


def test_cancel_leaves_no_files(document, answer, questions, tmp_path, monkeypatch):
    monkeypatch.setattr(QProgressDialog, "wasCanceled", lambda self: True)
    answer("png", tmp_path / "out" / "frame.png")
    assert not run_export(None, document)
    assert not (tmp_path / "out").exists()  # the folder it made is gone too
    answer("sheet-pdf", tmp_path / "s.pdf")
    assert not run_export(None, document)
    assert list(tmp_path.iterdir()) == []


def test_dialog_rejected(document, monkeypatch):
    monkeypatch.setattr(ExportDialog, "exec", lambda self: QDialog.DialogCode.Rejected)
    assert not run_export(None, document)


def test_dialog_fields_follow_the_format(document, qtbot):
    export_dialog._last.clear()
    dlg = ExportDialog(document)
    qtbot.addWidget(dlg)
    dlg.format.setCurrentIndex(dlg.format.findData("gif"))
    assert dlg.fps.isEnabled() and not dlg.columns.isEnabled()
    assert dlg.path.text().endswith(".gif")
    dlg.format.setCurrentIndex(dlg.format.findData("sheet-pdf"))
    assert dlg.columns.isEnabled() and not dlg.fps.isEnabled()
    assert dlg.path.text().endswith(".pdf")
    dlg.format.setCurrentIndex(dlg.format.findData("npz"))
    assert not dlg.width_.isEnabled()
    assert dlg.last.value() == document.settings.frames
    mp4 = dlg.format.findData("mp4")
    from fdstudio.io.export import video_available

    assert dlg.format.model().item(mp4).isEnabled() == video_available()


# -- the file name and the format combo stay in sync both ways ---------------------------


@pytest.mark.parametrize("fmt, name, want", [
    ("gif", "frame.png", "png"), ("png", "anim.gif", "gif"), ("png", "s.sheet.png", "sheet-png"),
    ("sheet-png", "f.png", "png"), ("gif", "page.pdf", "sheet-pdf"), ("npz", "v.MP4", "mp4"),
    ("png", "d.pair.json", "pair-json"), ("gif", "data.csv", "csv"),
])
def test_typing_a_suffix_picks_its_format(document, qtbot, fmt, name, want):
    export_dialog._last.clear()
    dlg = ExportDialog(document, fmt=fmt)
    qtbot.addWidget(dlg)
    dlg.path.clear()
    qtbot.keyClicks(dlg.path, name)
    assert dlg.fmt() == want
    assert dlg.path.text() == name  # the name typed is kept as typed
    assert dlg.checked_path() == name


@pytest.mark.parametrize("key", [k for k in FORMATS])
def test_picking_a_format_gives_the_name_its_suffix(document, qtbot, key):
    export_dialog._last.clear()
    dlg = ExportDialog(document, fmt="png")
    qtbot.addWidget(dlg)
    dlg.path.setText("/tmp/out/frame.png")
    dlg.format.setCurrentIndex(dlg.format.findData(key))
    assert dlg.path.text() == "/tmp/out/frame" + FORMATS[key].suffix
    assert dlg.fmt() == key
    assert ex_detect(dlg.path.text()) == key


def ex_detect(path: str) -> str:
    from fdstudio.io.formats import detect_format

    return detect_format(path).key


def test_gif_chosen_then_png_name_never_writes_gif_bytes_into_png(document, answer,
                                                                   questions, tmp_path):
    # the reported case: Format = GIF, then the file named frame.png
    answer("gif", tmp_path / "frame.png")
    assert run_export(None, document)
    written = sorted(tmp_path.iterdir())
    assert written and all(p.suffix == ".png" for p in written)
    for p in written:
        assert p.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"  # PNG bytes, never GIF89a


def test_name_without_suffix_gets_the_formats(document, qtbot):
    export_dialog._last.clear()
    dlg = ExportDialog(document, fmt="gif")
    qtbot.addWidget(dlg)
    dlg.path.setText("/tmp/anim")
    assert dlg.fmt() == "gif" and dlg.checked_path() == "/tmp/anim.gif"


def test_browse_adds_the_formats_suffix(document, qtbot, monkeypatch):
    from PySide6.QtWidgets import QFileDialog

    export_dialog._last.clear()
    dlg = ExportDialog(document, fmt="gif")
    qtbot.addWidget(dlg)
    monkeypatch.setattr(QFileDialog, "getSaveFileName",
                        staticmethod(lambda *a, **k: ("/tmp/picked", "")))
    dlg._browse()
    assert dlg.path.text() == "/tmp/picked.gif" and dlg.fmt() == "gif"


# -- exports never default into FD Studio's install ----------------------------------------


def test_export_of_a_bundled_example_defaults_to_the_documents_folder(document, qtbot):
    from PySide6.QtCore import QStandardPaths

    from fdstudio.resources import resource_path

    export_dialog._last.clear()
    example = next(resource_path("examples").glob("*.fdstudio"))
    document.set_path(str(example))
    dlg = ExportDialog(document, fmt="gif")
    qtbot.addWidget(dlg)
    docs = QStandardPaths.writableLocation(QStandardPaths.StandardLocation.DocumentsLocation)
    assert Path(dlg.path.text()).parent == Path(docs)
    assert Path(dlg.path.text()).name == example.stem + ".gif"


def test_export_defaults_to_the_projects_folder_then_the_last_used(document, qtbot, tmp_path):
    export_dialog._last.clear()
    (tmp_path / "proj").mkdir()
    (tmp_path / "elsewhere").mkdir()
    document.set_path(str(tmp_path / "proj" / "p.fdstudio"))
    dlg = ExportDialog(document, fmt="gif")
    qtbot.addWidget(dlg)
    assert Path(dlg.path.text()) == tmp_path / "proj" / "p.gif"
    dlg.path.setText(str(tmp_path / "elsewhere" / "x.gif"))
    dlg.remember()
    other = ExportDialog(document, fmt="npz")
    qtbot.addWidget(other)
    assert Path(other.path.text()).parent == tmp_path / "elsewhere"


def test_export_of_a_compound_animation_keeps_its_layout(qapp, qtbot, tmp_path):
    """The dialog passes the layout, so the data keeps the contours and images the holes."""
    from fdstudio.io import export as ex
    from fdstudio.io.project import load_project
    from fdstudio.model import Document
    from fdstudio.resources import resource_path

    doc = Document()
    doc.load_state(load_project(resource_path("examples") / "compound-B-to-8.fdstudio"))
    dlg = ExportDialog(doc, fmt="npz")
    qtbot.addWidget(dlg)
    _, _, opts = dlg.request()
    assert len(opts.meta["offsets"]) == 4 and opts.meta["holes"].count(True) == 2
    ex.export_frames(doc.sequence(), tmp_path / "b.npz", options=opts)
    with np.load(tmp_path / "b.npz") as z:
        np.testing.assert_array_equal(z["offsets"], opts.meta["offsets"])
        np.testing.assert_array_equal(z["holes"], opts.meta["holes"])
