"""The document's commands (fdstudio.model.commands): apply, undo, redo, merge, signals."""

from __future__ import annotations

import numpy as np
import pytest

from fdstudio import core
from fdstudio.model import (
    SetCoefficientCommand,
    SetSettingsCommand,
    SetShapeCommand,
    SwapShapesCommand,
)


def test_set_shape_apply_undo_redo(document, signal_log):
    old = np.array(document.shape("start"))
    new = core.preset("circle")
    stack = document.undo_stack
    stack.push(SetShapeCommand(document, "start", new, "Replace shape"))
    np.testing.assert_array_equal(document.shape("start"), new)
    assert stack.undoText() == "Replace shape"
    assert ("shape_changed", ("start",)) in signal_log
    stack.undo()
    np.testing.assert_array_equal(document.shape("start"), old)
    stack.redo()
    np.testing.assert_array_equal(document.shape("start"), new)
    assert not stack.isClean()


def test_set_shape_with_old_after_preview(document):
    start = np.array(document.shape())
    document.preview_shape("start", start + 1)
    document.undo_stack.push(SetShapeCommand(document, "start", start + 2, "Drag", old=start))
    document.undo_stack.undo()
    np.testing.assert_array_equal(document.shape(), start)


def test_set_shape_merges_with_key(document):
    stack = document.undo_stack
    z = np.array(document.shape())
    for i in range(1, 4):
        stack.push(SetShapeCommand(document, "start", z + i, "Nudge", merge_key="nudge"))
    assert stack.count() == 1
    np.testing.assert_array_equal(document.shape(), z + 3)
    stack.undo()
    np.testing.assert_array_equal(document.shape(), z)


def test_set_shape_no_merge_without_key_or_other_shape(document):
    stack = document.undo_stack
    z = np.array(document.shape())
    stack.push(SetShapeCommand(document, "start", z + 1, "a"))
    stack.push(SetShapeCommand(document, "start", z + 2, "b"))
    stack.push(SetShapeCommand(document, "end", z + 2, "c", merge_key="k"))
    stack.push(SetShapeCommand(document, "start", z + 3, "d", merge_key="k"))
    assert stack.count() == 4


def test_set_coefficient_sets_exactly_ck(document):
    document.undo_stack.push(SetCoefficientCommand(document, "start", 5, 0.25 + 0.1j))
    c = core.descriptors(document.shape())
    assert c[5] == pytest.approx(0.25 + 0.1j)
    assert document.undo_stack.undoText() == "Edit c(5)"


def test_set_coefficient_merges_stream_on_same_k_only(document):
    stack = document.undo_stack
    start = np.array(document.shape())
    for v in (0.1, 0.2, 0.3):
        stack.push(SetCoefficientCommand(document, "start", 3, v, merge=True))
    assert stack.count() == 1
    stack.push(SetCoefficientCommand(document, "start", 4, 0.1, merge=True))
    assert stack.count() == 2
    stack.undo()
    stack.undo()
    np.testing.assert_allclose(document.shape(), start, atol=1e-12)


def test_set_settings_text_merge_and_signals(document, signal_log):
    stack = document.undo_stack
    s = document.settings
    stack.push(SetSettingsCommand(document, s.replace(frames=20)))
    stack.push(SetSettingsCommand(document, s.replace(frames=21)))
    assert stack.count() == 1
    assert stack.undoText() == "Set Q to 21"
    assert ("settings_changed", ()) in signal_log
    stack.push(SetSettingsCommand(document, document.settings.replace(mode="cast")))
    assert stack.count() == 2
    assert stack.undoText() == "Set mode to cast"
    stack.undo()
    stack.undo()
    assert document.settings == s


def test_swap_shapes(document):
    a, b = np.array(document.shape("start")), np.array(document.shape("end"))
    document.undo_stack.push(SwapShapesCommand(document))
    np.testing.assert_array_equal(document.shape("start"), b)
    np.testing.assert_array_equal(document.shape("end"), a)
    assert document.undo_stack.undoText() == "Swap start and end"
    document.undo_stack.undo()
    np.testing.assert_array_equal(document.shape("start"), a)


def test_clean_state_follows_undo(document, qtbot):
    stack = document.undo_stack
    with qtbot.waitSignal(stack.cleanChanged) as blocker:
        stack.push(SwapShapesCommand(document))
    assert blocker.args == [False]
    with qtbot.waitSignal(stack.cleanChanged) as blocker:
        stack.undo()
    assert blocker.args == [True]
