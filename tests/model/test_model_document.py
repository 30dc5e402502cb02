"""The Document without any widget: reading, changing, signals, state round trip."""

from __future__ import annotations

import numpy as np
import pytest

from fdstudio import core
from fdstudio.core import MorphSettings
from fdstudio.model import SHAPES, Document


def names(log):
    return [n for n, _ in log]


def test_defaults(document):
    assert document.active == "start"
    assert document.n() == document.n("end") == 64
    assert document.settings == MorphSettings()
    assert document.frame == 0
    assert document.undo_stack.count() == 0 and document.undo_stack.isClean()
    np.testing.assert_array_equal(document.shape("start"), core.preset("star:5"))


def test_shape_is_read_only(document):
    z = document.shape()
    with pytest.raises(ValueError):
        z[0] = 5
    assert document.descriptors().flags.writeable is False


def test_apply_shape_emits_once_and_only_on_change(document, signal_log):
    z = core.preset("circle")
    document.apply_shape("end", z)
    assert names(signal_log) == ["shape_changed", "sequence_changed"]
    assert signal_log[0][1] == ("end",)
    signal_log.clear()
    document.apply_shape("end", z.copy())
    assert signal_log == []


@pytest.mark.parametrize("bad", [np.array([0, 1]), np.zeros((3, 2), complex)])
def test_apply_shape_refuses_non_curves(document, bad):
    with pytest.raises(core.CurveError):
        document.apply_shape("start", bad)


def test_apply_shape_refuses_unknown_shape(document):
    with pytest.raises(ValueError):
        document.apply_shape("middle", core.preset("circle"))


def test_preview_does_not_touch_the_stack(document, signal_log):
    document.preview_shape("start", document.shape() * 2)
    assert document.undo_stack.count() == 0
    assert "shape_changed" in names(signal_log)


def test_descriptors_cache_follows_the_shape(document):
    c = document.descriptors("start")
    assert document.descriptors("start") is c
    document.apply_shape("start", document.shape() + 1)
    c2 = document.descriptors("start")
    assert c2 is not c
    assert c2[0] == pytest.approx(c[0] + 1)


def test_sequence_cached_and_invalidated(document):
    seq = document.sequence()
    assert seq.shape == (document.settings.frames + 1, 64)
    assert document.sequence() is seq
    document.apply_settings(document.settings.replace(frames=5))
    assert document.sequence().shape == (6, 64)
    document.apply_shape("end", core.preset("circle"))
    np.testing.assert_allclose(document.sequence()[-1], document.matched_pair()[1])


def test_view_choices_emit_only_on_change(document, signal_log):
    document.set_active("end")
    document.set_active("end")
    document.set_frame(4)
    document.set_frame(4)
    document.set_frame(10_000)  # clamped to Q
    document.set_selected_k(5)
    document.set_selected_k(5)
    document.set_view(grid=True)
    document.set_view(grid=True)
    document.set_path("/tmp/x.fdstudio")
    document.set_path("/tmp/x.fdstudio")
    assert names(signal_log) == ["active_changed", "frame_changed", "frame_changed",
                                 "selected_k_changed", "view_changed", "path_changed"]
    assert document.frame == document.settings.frames
    assert document.view.grid is True


def test_set_active_refuses_unknown(document):
    with pytest.raises(ValueError):
        document.set_active("middle")


def test_selected_k_is_clamped_to_the_spectrum(document):
    document.set_selected_k(10_000)
    assert document.selected_k == 32
    document.set_selected_k(-10_000)
    assert document.selected_k == -31


def test_settings_change_clamps_frame(document, signal_log):
    document.set_frame(19)
    signal_log.clear()
    document.apply_settings(document.settings.replace(frames=7))
    assert names(signal_log) == ["frame_changed", "settings_changed", "sequence_changed"]
    assert document.frame == 7
    signal_log.clear()
    document.apply_settings(document.settings)
    assert signal_log == []


def test_state_round_trip_and_reset(document, signal_log):
    document.apply_shape("end", core.preset("circle@32"))
    document.set_view(ghost=False)
    document.undo_stack.push(_Nothing())
    state = document.state()
    other = Document()
    other.load_state(state, "/tmp/p.fdstudio")
    for w in SHAPES:
        np.testing.assert_array_equal(other.shape(w), document.shape(w))
    assert other.view.ghost is False
    assert other.path == "/tmp/p.fdstudio"
    assert other.undo_stack.count() == 0 and other.undo_stack.isClean()
    signal_log.clear()
    document.load_state(Document().state())
    assert names(signal_log)[0] == "document_reset"
    assert {"shape_changed", "settings_changed", "sequence_changed"} <= set(names(signal_log))
    assert document.undo_stack.count() == 0


def test_load_state_marks_reference(document):
    state = document.state()
    state = state.with_pair(start=core.preset("circle"))
    document.load_state(state)
    np.testing.assert_allclose(document.reference_descriptors("start"),
                               core.descriptors(core.preset("circle")))


def test_distance_between_shapes(document):
    a, b = document.matched_pair()
    assert document.distance_between_shapes() == pytest.approx(
        core.distance(core.descriptors(a), core.descriptors(b)))
    document.apply_shape("end", document.shape("start"))
    assert document.distance_between_shapes() == pytest.approx(0, abs=1e-20)


class _Nothing:
    """Stand-in so the stack is not clean (QUndoCommand subclass built lazily)."""

    def __new__(cls):
        from PySide6.QtGui import QUndoCommand

        return QUndoCommand("nothing")


def test_preview_brackets_are_signalled_once(document, signal_log):
    seen = []
    document.preview_started.connect(lambda w: seen.append(("started", w)))
    document.preview_ended.connect(lambda w: seen.append(("ended", w)))
    assert not document.previewing
    document.end_preview("start")  # no drag under way: nothing to say
    document.begin_preview("end")
    document.begin_preview("end")
    assert document.previewing
    document.end_preview("end")
    document.end_preview("end")
    assert seen == [("started", "end"), ("ended", "end")] and not document.previewing
    assert signal_log == []  # a drag's brackets change nothing else
    with pytest.raises(ValueError):
        document.begin_preview("middle")
