"""The timeline's "holes ride" check box (docs/math.md §14): one undo step that lets the
holes of a compound animation ride with their outer, the frames the engine's, undo
restoring them bit for bit; a shape without holes keeps its frames."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

from fdstudio.io.project import load_project, read_animation
from fdstudio.model.frames import frame_store
from fdstudio.resources import resource_path


def _frames(document) -> np.ndarray:
    store = frame_store(document)
    assert store.wait()
    return np.array(store.frames())


@pytest.fixture
def b_to_8(document):
    document.load_state(load_project(resource_path("examples") / "compound-B-to-8.fdstudio"))
    document.undo_stack.clear()
    return document


def test_the_check_box_says_what_it_does(make_pane, b_to_8):
    pane = make_pane(b_to_8)
    box = pane.controls.holes
    assert box.text() == "holes ride" and not box.isChecked()
    assert box.isVisibleTo(pane) and box.isEnabled()
    for words in ("fixed on the page", "ride with outer", "stays inside", "stay the keys"):
        assert words in box.toolTip(), words
    assert "No key" not in box.toolTip()


def test_the_check_box_is_enabled_only_where_a_key_has_a_hole(make_pane, document):
    pane = make_pane(document)  # two outlines: no hole
    box = pane.controls.holes
    assert not box.isEnabled() and "No key of this animation has a hole" in box.toolTip()
    document.load_state(load_project(resource_path("examples") / "compound-B-to-8.fdstudio"))
    assert box.isEnabled() and "No key" not in box.toolTip()


def test_riding_holes_change_the_frames_and_undo_restores_them(make_pane, b_to_8):
    doc = b_to_8
    pane = make_pane(doc)
    before = _frames(doc)
    pane.controls.holes.setChecked(True)
    assert doc.settings.holes == "relative"
    assert doc.undo_stack.count() == 1
    assert doc.undo_stack.undoText() == "Holes: Ride with outer"
    after = _frames(doc)
    assert after[0].tobytes() == before[0].tobytes()
    assert after[-1].tobytes() == before[-1].tobytes()
    assert not np.allclose(after[1:-1], before[1:-1])
    # what the timeline shows is the engine's frames with the holes riding
    an = read_animation(resource_path("examples") / "compound-B-to-8.fdstudio")
    riding = replace(an, segments=tuple(s.replace(holes="relative") for s in an.segments))
    assert riding.frames().frames.tobytes() == after.tobytes()
    assert an.frames().frames.tobytes() == before.tobytes()
    doc.undo_stack.undo()
    assert doc.settings.holes == "page" and not pane.controls.holes.isChecked()
    assert _frames(doc).tobytes() == before.tobytes()
    doc.undo_stack.redo()
    assert pane.controls.holes.isChecked()
    assert _frames(doc).tobytes() == after.tobytes()


def test_a_shape_without_holes_keeps_its_frames(make_pane, document):
    pane = make_pane(document)
    before = _frames(document)
    pane.controls.holes.setChecked(True)
    assert document.settings.holes == "relative"
    assert _frames(document).tobytes() == before.tobytes()
