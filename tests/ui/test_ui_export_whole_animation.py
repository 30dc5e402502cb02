"""The export dialog offers the whole animation of several keys, not the current
segment's Q frames (a 54-frame cycle exported frames 0–19 by default)."""

from __future__ import annotations

from fdstudio.io import export as ex
from fdstudio.io.project import load_project
from fdstudio.model import Document
from fdstudio.resources import resource_path
from fdstudio.ui.export_dialog import ExportDialog


def test_frames_default_to_the_whole_animation(qtbot, tmp_path):
    doc = Document()
    doc.load_state(load_project(resource_path("examples") / "cycle-circle-star-heart.fdstudio"))
    doc.set_current_key(1)  # editing the second segment, whose Q is 19
    assert doc.settings.frames == 19 and doc.total_frames() == 54
    dlg = ExportDialog(doc, fmt="svg")
    qtbot.addWidget(dlg)
    dlg.path.setText(str(tmp_path / "cycle.svg"))
    _, _, opts = dlg.request()
    assert (opts.first, opts.last, opts.step) == (0, 54, 1)
    assert dlg.last.maximum() == 54 and dlg.first.maximum() == 54
    assert ex.frame_indices(55, opts) == list(range(55))
