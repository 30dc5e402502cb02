"""Importing into an animation of several keys names the keys the choice replaces."""

from __future__ import annotations

import numpy as np

from fdstudio import core
from fdstudio.io.outline import Outline
from fdstudio.io.project import load_project
from fdstudio.resources import resource_path
from fdstudio.ui.import_dialog import ImportDialog


def _outline():
    t = np.linspace(0, 2 * np.pi, 200, endpoint=False)
    return Outline(np.exp(1j * t) * (1 + 0.2 * np.cos(5 * t)), "path #flower")


def test_targets_are_named_by_key(qtbot):
    from fdstudio.model import Document

    doc = Document()
    doc.load_state(load_project(resource_path("examples") / "cycle-circle-star-heart.fdstudio"))
    doc.set_current_key(1)  # the segment Key 2 → Key 3
    dlg = ImportDialog(doc, "flower.svg", [_outline()])
    qtbot.addWidget(dlg)
    assert dlg.to_start.text() == "Key 2 (start)" and dlg.to_end.text() == "Key 3 (end)"
    assert dlg.to_start.isChecked()  # the key being edited


def test_two_shapes_keep_start_and_end(qtbot):
    from fdstudio.model import Document

    doc = Document(core.preset("circle"), core.preset("heart"))
    dlg = ImportDialog(doc, "flower.svg", [_outline()])
    qtbot.addWidget(dlg)
    assert dlg.to_start.text() == "Start shape" and dlg.to_end.text() == "End shape"
