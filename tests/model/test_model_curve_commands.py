"""The curve editor's commands, without widgets: values, undo/redo, texts, refusals."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from fdstudio import core
from fdstudio.model.curve_commands import (
    AlignToOtherCommand,
    DeleteVerticesCommand,
    InsertVertexCommand,
    MoveShapeCommand,
    MoveVerticesCommand,
    PresetShapeCommand,
    ResampleCommand,
    ReverseDirectionCommand,
    RotateShapeCommand,
    ScaleShapeCommand,
    SetStartVertexCommand,
    SketchShapeCommand,
    aligned_to,
    deleted,
    inserted,
    moved,
    similarity,
    with_start,
)


def push_and_check(document, cmd, text):
    """Push ``cmd``; check its text, then undo → old value and redo → new value."""
    stack = document.undo_stack
    which = cmd.which
    before = np.array(document.shape(which))
    stack.push(cmd)
    after = np.array(document.shape(which))
    assert stack.undoText() == text
    stack.undo()
    np.testing.assert_array_equal(document.shape(which), before)
    stack.redo()
    np.testing.assert_array_equal(document.shape(which), after)
    return before, after


def test_move_one_vertex(document, signal_log):
    before, after = push_and_check(
        document, MoveVerticesCommand(document, "start", [5], 0.1 - 0.2j), "Move vertex")
    assert after[5] == before[5] + (0.1 - 0.2j)
    np.testing.assert_array_equal(np.delete(after, 5), np.delete(before, 5))
    assert ("shape_changed", ("start",)) in signal_log


def test_move_several_vertices(document):
    _, after = push_and_check(
        document, MoveVerticesCommand(document, "start", [1, 3, 3, 7], 1j), "Move 3 vertices")
    assert document.undo_stack.count() == 1


def test_move_after_preview_undoes_to_drag_start(document):
    start = np.array(document.shape())
    document.preview_shape("start", moved(start, [2], 0.5))
    document.undo_stack.push(MoveVerticesCommand(document, "start", [2], 0.7, old=start))
    assert document.shape()[2] == start[2] + 0.7
    document.undo_stack.undo()
    np.testing.assert_array_equal(document.shape(), start)


def test_move_refuses_bad_index(document):
    with pytest.raises(core.CurveError):
        MoveVerticesCommand(document, "start", [64], 1)


def test_move_rotate_scale_shape(document):
    z = np.array(document.shape())
    c = z.mean()
    _, after = push_and_check(document, MoveShapeCommand(document, "start", 2 + 1j),
                              "Move shape")
    np.testing.assert_allclose(after, z + 2 + 1j)
    document.undo_stack.undo()
    _, after = push_and_check(document, RotateShapeCommand(document, "start", 90),
                              "Rotate shape by 90°")
    np.testing.assert_allclose(after - c, 1j * (z - c), atol=1e-12)
    document.undo_stack.undo()
    _, after = push_and_check(document, ScaleShapeCommand(document, "start", 1.5),
                              "Scale shape by 1.5×")
    assert core.signed_area(after) == pytest.approx(2.25 * core.signed_area(z))


@pytest.mark.parametrize("factor", [0, -1, math.inf, math.nan])
def test_scale_refuses_bad_factor(document, factor):
    with pytest.raises(core.CurveError):
        ScaleShapeCommand(document, "start", factor)


def test_insert_vertex(document):
    z = np.array(document.shape())
    mid = 0.5 * (z[3] + z[4])
    _, after = push_and_check(document, InsertVertexCommand(document, "start", 4, mid),
                              "Insert vertex")
    assert after.size == 65 and after[4] == mid
    np.testing.assert_array_equal(np.delete(after, 4), z)


def test_insert_on_the_closing_edge(document):
    z = np.array(document.shape())
    after = inserted(z, z.size, 0)
    assert after[-1] == 0 and after.size == z.size + 1
    with pytest.raises(core.CurveError):
        inserted(z, 0, 0)


def test_delete_vertices(document):
    _, after = push_and_check(document, DeleteVerticesCommand(document, "start", [0, 10]),
                              "Delete 2 vertices")
    assert after.size == 62


def test_delete_refused_below_three(document):
    tri = np.array([0, 1, 1j])
    document.apply_shape("end", tri)
    with pytest.raises(core.CurveError, match="at least 3"):
        DeleteVerticesCommand(document, "end", [1])
    with pytest.raises(core.CurveError, match="at least 3"):
        deleted(core.preset("circle@8"), range(6))
    assert document.undo_stack.count() == 0


def test_sketch_closes_and_resamples(document):
    t = np.linspace(0, 2 * np.pi, 300)[:-20]  # an open stroke: the end is closed for it
    stroke = 2 * np.exp(1j * t)
    _, after = push_and_check(document, SketchShapeCommand(document, "start", stroke, n=64),
                              "Sketch shape")
    assert after.size == 64
    assert after[0] == stroke[0]
    step = np.abs(np.diff(np.append(after, after[0])))
    assert step.std() / step.mean() < 0.01  # equal arc-length steps (chords ≈ arcs)


def test_sketch_refuses_degenerate_stroke(document):
    with pytest.raises(core.CurveError):
        SketchShapeCommand(document, "start", [0, 1, 0, 1])


def test_reverse_direction(document):
    z = np.array(document.shape())
    _, after = push_and_check(document, ReverseDirectionCommand(document, "start"),
                              "Reverse direction")
    assert after[0] == z[0]
    assert core.orientation(after) == -core.orientation(z)


def test_set_start_vertex(document):
    z = np.array(document.shape())
    _, after = push_and_check(document, SetStartVertexCommand(document, "start", 10),
                              "Set start vertex")
    assert after[0] == z[10]
    np.testing.assert_array_equal(with_start(after, -10), z)


@pytest.mark.parametrize(("n", "method", "text"), [
    (128, "arclength", "Resample to 128"),
    (128, "pseudo", "Resample to 128 (pseudo-vertices)"),
    (20, "pseudo", "Resample to 20"),
    (20, "arclength", "Resample to 20"),
])
def test_resample(document, n, method, text):
    z = np.array(document.shape())
    _, after = push_and_check(document, ResampleCommand(document, "start", n, method), text)
    assert after.size == n
    if method == "pseudo" and n > z.size:
        assert np.isin(z, after).all()  # every original vertex kept


def test_align_to_other_finds_the_shift_and_direction(document):
    end = np.array(document.shape("end"))
    scrambled = core.reverse(np.roll(end, 17)) * 1.0 + 0.3
    document.apply_shape("start", scrambled)
    _, after = push_and_check(document, AlignToOtherCommand(document, "start"),
                              "Align to end shape")
    np.testing.assert_allclose(after, end + 0.3, atol=1e-12)


def test_align_with_different_vertex_counts(document):
    end = core.preset("heart@128")
    document.apply_shape("end", end)
    start = np.roll(core.preset("heart@64"), 9)
    out = aligned_to(start, end)
    assert out.size == 64
    assert abs(out[0] - end[0]) < abs(start[0] - end[0])


@pytest.mark.parametrize("spec", ["circle", "polygon:6", "star:5", "heart", "fig1a", "fig1e"])
def test_preset(document, spec):
    cmd = PresetShapeCommand(document, "end", spec)
    _, after = push_and_check(document, cmd, cmd.text())
    np.testing.assert_allclose(after, core.preset(spec, 64))


def test_preset_text(document):
    assert PresetShapeCommand(document, "start", "star:5").text() == "New Star shape"
    assert PresetShapeCommand(document, "start", "fig1c").text() == "New Fig. 1(c) shape"


# -- properties of the geometry helpers ----------------------------------------------------
finite = st.floats(-100, 100, allow_nan=False)
points = st.lists(st.tuples(finite, finite), min_size=3, max_size=40).map(
    lambda p: np.array([complex(x, y) for x, y in p]))


@settings(max_examples=50, deadline=None)
@given(points, st.floats(-180, 180), st.floats(0.1, 10))
def test_similarity_scales_area_and_keeps_centroid(z, degrees, s):
    f = s * np.exp(1j * np.radians(degrees))
    out = similarity(z, f)
    assert np.mean(out) == pytest.approx(np.mean(z), abs=1e-9 * (1 + np.abs(z).max()))
    assert core.signed_area(out) == pytest.approx(s * s * core.signed_area(z),
                                                  rel=1e-9, abs=1e-6)


@settings(max_examples=50, deadline=None)
@given(points, st.integers(-100, 100))
def test_with_start_is_a_rotation_of_the_indices(z, k):
    out = with_start(z, k)
    np.testing.assert_array_equal(with_start(out, -k), z)
    assert out[0] == z[k % z.size]
