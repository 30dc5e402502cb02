"""Suggest in an animation of several keys says which segment it suggests for, and names
the current mode as the mode list does ("HFS", not the API's "hfs")."""

from __future__ import annotations

from fdstudio.core import MorphSettings
from fdstudio.io.project import load_project
from fdstudio.model import Document
from fdstudio.resources import resource_path
from fdstudio.ui.timeline import TimelinePane


def _run(qtbot, pane):
    with qtbot.waitSignal(pane.suggest.dialog_shown, timeout=30_000) as blocker:
        pane.suggest.button.click()
    dlg = blocker.args[0]
    qtbot.addWidget(dlg)
    return dlg


def test_the_dialog_names_the_segment_and_the_mode(qtbot):
    doc = Document()
    doc.load_state(load_project(resource_path("examples") / "cycle-circle-star-heart.fdstudio"))
    pane = TimelinePane(doc)
    qtbot.addWidget(pane)
    doc.set_frame(doc.key_frames()[2] + 3)  # in the third segment: Key 3 → Key 1
    pane.keys.follower.flush()  # the playhead at rest: its segment is current
    assert doc.current_segment == 2 and doc.settings.mode == "cast"
    dlg = _run(qtbot, pane)
    assert dlg.windowTitle() == "Suggested settings for Key 3 → Key 1"
    assert dlg.head.text().startswith("Key 3 → Key 1 now (casting): ")


def test_two_keys_name_no_segment(qtbot, document):
    document.apply_settings(MorphSettings(mode="polar"))
    pane = TimelinePane(document)
    qtbot.addWidget(pane)
    dlg = _run(qtbot, pane)
    assert dlg.windowTitle() == "Suggested settings"
    assert dlg.head.text().startswith("Now (polar): ")


def test_compound_keys_say_the_mode_only(qtbot):
    doc = Document()
    doc.load_state(load_project(resource_path("examples") / "compound-B-to-8.fdstudio"))
    pane = TimelinePane(doc)
    qtbot.addWidget(pane)
    dlg = _run(qtbot, pane)
    assert dlg.head.text() == "Now: HFS"
    # the candidate says how it is scored
    assert "scored on the whole shape" in dlg.buttons[0].text()
