"""Issue 24: the timeline's Q spin box takes its range from fdstudio.io.limits, and auto's
own budget is checked before a setting changes."""

from __future__ import annotations

from fdstudio.io import limits


def test_q_spin_box_stops_at_the_one_frames_limit(make_pane, document):
    pane = make_pane(document, show=False)
    assert pane.controls.frames.maximum() == limits.MAX_FRAMES


def test_auto_past_its_budget_is_refused_by_the_controls(make_pane, document):
    from fdstudio.core import preset
    from fdstudio.model import SetSettingsCommand, SetShapeCommand

    document.undo_stack.push(SetShapeCommand(document, "start", preset("circle", 4096), "big"))
    document.undo_stack.push(SetSettingsCommand(document, document.settings.replace(
        mode="auto", frames=10)))
    pane = make_pane(document, show=False)
    before = document.settings
    pane.controls.frames.setValue(100)  # 101 × 4,096 = 413,696 > 2**18
    assert document.settings == before
    text = pane.controls.message.text()
    assert f"auto's budget of {limits.AUTO_MAX_SAMPLES:,}" in text
    assert f"at most Q = {limits.largest_frames(4096, auto=True):,} fits" in text
    pane.controls.frames.setValue(limits.largest_frames(4096, auto=True))
    assert document.settings.frames == 63
