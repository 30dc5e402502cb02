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
    assert list(ex.frame_indices(55, opts)) == list(range(55))


def test_data_export_keeps_every_key_and_segment(qtbot, tmp_path):
    """The .npz of a cycle says where its keys are and how each segment was made."""
    import json

    import numpy as np

    from fdstudio.io.vertex_data import read_layout
    from fdstudio.ui.export_dialog import _frames

    doc = Document()
    doc.load_state(load_project(resource_path("examples") / "cycle-circle-star-heart.fdstudio"))
    dlg = ExportDialog(doc, fmt="npz")
    qtbot.addWidget(dlg)
    path = tmp_path / "cycle.npz"
    dlg.path.setText(str(path))
    fmt, out, opts = dlg.request()
    ex.export_frames(_frames(doc), out, fmt, opts)
    back = read_layout(path)
    np.testing.assert_array_equal(back.keys, doc.key_frames())
    meta = json.loads(str(np.load(path)["meta"]))
    assert [s["mode"] for s in meta["segments"]] == ["hfs", "linear", "cast"]  # the example's
    assert meta["segment_frames"] == [16, 19, 19] and meta["loop"] is True
