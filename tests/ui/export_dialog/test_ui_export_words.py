"""The window's export says a system error in words (issue 24 §9), naming the file it is
about, as the CLI does (one table: :mod:`fdstudio.io.reporting`)."""

from __future__ import annotations

import errno
import os

from fdstudio.io import export as ex
from fdstudio.io.frame_render import Style
from fdstudio.ui import export_dialog
from fdstudio.ui.export_dialog import perform_export


def test_an_atlas_that_is_a_folder_is_named(document, dialogs, tmp_path, monkeypatch):
    (tmp_path / "sd.sprites.json").mkdir()
    (tmp_path / "sd.sprites.png").write_bytes(b"old sheet")
    asked: list[str] = []

    def replace(parent, what, count):
        asked.append(what)
        return export_dialog.REPLACE

    monkeypatch.setattr(export_dialog, "ask_replace", replace)
    opts = ex.ExportOptions(style=Style(width=64, height=64, margin=2), overwrite=True)
    assert not perform_export(None, document, "sprites", str(tmp_path / "sd.sprites.png"), opts)
    assert dialogs.of("warning") == [("warning", "Export failed",
                                      f"{tmp_path}/sd.sprites.json is a folder, not a file")]
    assert (tmp_path / "sd.sprites.png").read_bytes() == b"old sheet"
    assert len(asked) == 1  # replacing was asked about (which files: the consent rule's)


def test_a_full_disk_in_words(document, dialogs, tmp_path, monkeypatch):
    def full(*args, **kwargs):
        raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC),
                      str(tmp_path / ".fdstudio-export-1-ab" / "f.gif"))

    monkeypatch.setattr(ex, "export_frames", full)
    opts = ex.ExportOptions(style=Style(width=64, height=64, margin=2))
    assert not perform_export(None, document, "gif", str(tmp_path / "f.gif"), opts)
    assert dialogs.of("warning") == [("warning", "Export failed",
                                      f"cannot write {tmp_path}/f.gif: No space left on device")]
    assert "Errno" not in dialogs.of("warning")[0][2]
