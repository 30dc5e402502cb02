"""Whole-key edits of compound keys (issue 12 §3): the contour helpers of
:mod:`fdstudio.model.curve_commands` and :class:`SetKeyCommand`, one undo step each,
undone bit for bit; refusals leave the document as it was."""

from __future__ import annotations

import numpy as np
import pytest

from fdstudio import core
from fdstudio.model import Document
from fdstudio.model import curve_commands as cc
from fdstudio.model.key_commands import KeyCommandError, SetKeyCommand
from fdstudio.model.keyframes import Key


def ring(n_out: int = 24, n_in: int = 16) -> core.Shape:
    t = np.linspace(0, 2 * np.pi, n_out, endpoint=False)
    u = np.linspace(0, 2 * np.pi, n_in, endpoint=False)
    return core.Shape([np.exp(1j * t), 0.45 * np.exp(-1j * u)], [False, True])


def blob(centre: complex, r: float = 0.1, n: int = 20) -> np.ndarray:
    return centre + r * np.exp(2j * np.pi * np.arange(n) / n)


def key_bytes(key: Key) -> tuple:
    return key.points.tobytes(), key.offsets, key.holes


def doc_bytes(doc: Document) -> tuple:
    kf = doc.keyframes
    return (tuple(key_bytes(k) for k in kf.keys), kf.segments, kf.loop)


def signs(key: Key) -> list[int]:
    return [int(np.sign(core.signed_area(c))) for c in key.contours()]


@pytest.fixture
def ring_doc(document):
    document.apply_key(0, Key.from_shape(ring()))
    document.undo_stack.clear()
    return document


def push_and_check(doc: Document, i: int, key: Key, text: str) -> None:
    """Push, then undo and redo: the keyframes before and after come back bit for bit."""
    before = doc_bytes(doc)
    doc.undo_stack.push(SetKeyCommand(doc, i, key, text))
    after = doc_bytes(doc)
    assert key_bytes(doc.key(i)) == key_bytes(key)
    assert doc.undo_stack.count() == 1 and doc.undo_stack.undoText() == text
    doc.undo_stack.undo()
    assert doc_bytes(doc) == before
    doc.undo_stack.redo()
    assert doc_bytes(doc) == after


# -- helpers: result values ----------------------------------------------------------
def test_insert_delete_resample_act_on_one_contour_only():
    key = Key.from_shape(ring())
    outer, hole = key.contours()
    k = cc.contour_inserted(key, 1, 3, 0.5 * (hole[2] + hole[3]))
    assert k.offsets == (0, 24, 41) and k.holes == (False, True)
    assert np.array_equal(k.contours()[0], outer)
    assert np.array_equal(np.delete(k.contours()[1], 3), hole)
    k = cc.contour_deleted(key, 1, [0, 5, 9])
    assert k.offsets == (0, 24, 37)
    assert np.array_equal(k.contours()[1], np.delete(hole, [0, 5, 9]))
    k = cc.contour_resampled(key, 0, 40)
    assert k.offsets == (0, 40, 56)
    assert np.array_equal(k.contours()[1], hole)
    assert signs(k) == [1, -1]
    k = cc.contour_resampled(key, 1, 30, "pseudo")
    assert k.offsets == (0, 24, 54) and signs(k) == [1, -1]


def test_a_contour_handed_in_the_wrong_way_is_oriented_by_its_role():
    key = Key.from_shape(ring())
    ccw = blob(0, 0.3)
    k = cc.with_contour(key, 1, ccw)  # a hole given counter-clockwise
    assert signs(k) == [1, -1]
    assert k.contours()[1][0] == ccw[0]  # vertex 0 kept
    assert np.array_equal(k.contours()[1], core.reverse(ccw))


def test_delete_below_three_vertices_is_refused():
    key = Key.from_shape(ring(24, 4))
    with pytest.raises(KeyCommandError, match="contour 2.*at least 3"):
        cc.contour_deleted(key, 1, [0, 1])


def test_add_contour_is_an_outer_circle_after_the_others():
    key = Key.from_shape(ring())
    z = cc.circle_contour(2 + 1j, 0.25)
    assert z.size == cc.ADDED_CONTOUR_POINTS
    k = cc.with_added_contour(key, z)
    assert k.offsets == (0, 24, 40, 72) and k.holes == (False, True, False)
    assert signs(k) == [1, -1, 1]
    assert np.allclose(np.abs(k.contours()[2] - (2 + 1j)), 0.25)
    # to a single-contour key: it becomes compound
    single = Key.single(blob(0, 1.0, 30))
    k = cc.with_added_contour(single, z)
    assert k.compound and k.holes == (False, False) and k.offsets == (0, 30, 62)
    # as a hole inside the disc
    k = cc.with_added_contour(single, blob(0.2, 0.3), hole=True)
    assert k.holes == (False, True) and signs(k) == [1, -1]


def test_delete_contour_takes_the_holes_inside_it():
    key = Key.from_shape(core.Shape([blob(0, 1.0, 30), blob(0, 0.4), blob(3, 0.5)],
                                    [False, True, False]))
    k, gone = cc.without_contour(key, 0)
    assert gone == [0, 1]
    assert k.holes == (False,) and not k.compound and k.offsets == (0, 20)
    assert np.allclose(k.points, key.contours()[2])
    k, gone = cc.without_contour(key, 1)  # a hole alone
    assert gone == [1] and k.holes == (False, False) and k.offsets == (0, 30, 50)
    with pytest.raises(KeyCommandError, match="at least one contour"):
        cc.without_contour(Key.single(blob(0, 1.0)), 0)
    ring_key = Key.from_shape(ring())
    with pytest.raises(KeyCommandError, match="at least one contour"):
        cc.without_contour(ring_key, 0)  # the outer takes its hole: nothing left


def test_make_hole_and_make_outer_flip_the_orientation():
    two = Key.from_shape(core.Shape([blob(0, 1.0, 30), blob(0.1, 0.3)], [False, False]))
    assert signs(two) == [1, 1]
    k = cc.with_role(two, 1, True)
    assert k.holes == (False, True) and signs(k) == [1, -1]
    assert k.contours()[1][0] == two.contours()[1][0]
    assert k.shape().filled_area == pytest.approx(two.shape().areas[0] - two.shape().areas[1])
    back = cc.with_role(k, 1, False)
    assert back.holes == (False, False) and signs(back) == [1, 1]
    assert np.array_equal(back.points, two.points)
    # reverse = the role flipped on a compound key
    assert key_bytes(cc.reversed_contour(two, 1)) == key_bytes(k)
    # a single-contour key is reversed as drawn
    single = Key.single(blob(0, 1.0))
    r = cc.reversed_contour(single, 0)
    assert np.array_equal(r.points, core.reverse(single.points)) and signs(r) == [-1]


def test_make_hole_refusals():
    apart = Key.from_shape(core.Shape([blob(0, 1.0), blob(5, 1.0)], [False, False]))
    with pytest.raises(KeyCommandError, match="inside no other contour"):
        cc.with_role(apart, 1, True)
    nested = Key.from_shape(core.Shape([blob(0, 1.0, 40), blob(0, 0.6, 30), blob(0, 0.2)],
                                       [False, True, False]))
    with pytest.raises(KeyCommandError, match="contour 2, around it, is a hole itself"):
        cc.with_role(nested, 2, True)
    with pytest.raises(KeyCommandError, match="already a hole"):
        cc.with_role(nested, 1, True)
    ring3 = Key.from_shape(core.Shape([blob(0, 1.0, 40), blob(0, 0.6, 30), blob(0, 0.2)],
                                      [False, False, True]))
    with pytest.raises(KeyCommandError, match="holds contour 3"):
        cc.with_role(ring3, 1, True)
    with pytest.raises(KeyCommandError, match="inside no other contour"):
        cc.with_role(Key.single(blob(0, 1.0)), 0, True)


def test_aligned_contour_only_moves_its_start_vertex():
    key = Key.from_shape(ring())
    hole = key.contours()[1]
    ref = np.roll(hole, -5) * 1.05
    k = cc.contour_aligned(key, 1, ref)
    assert k.offsets == key.offsets and signs(k) == [1, -1]
    assert np.array_equal(k.contours()[1], np.roll(hole, -5))


# -- the command ----------------------------------------------------------------------
def test_every_contour_edit_is_one_bit_exact_undo_step(ring_doc):
    key = ring_doc.key(0)
    edits = [
        (cc.contour_inserted(key, 1, 2, 0.5 * (key.points[25] + key.points[26])),
         "Insert vertex"),
        (cc.contour_deleted(key, 0, [1, 2]), "Delete 2 vertices"),
        (cc.contour_resampled(key, 1, 33), "Resample contour 2 to 33"),
        (cc.with_added_contour(key, cc.circle_contour(3, 0.2)), "Add contour"),
        (cc.without_contour(key, 1)[0], "Delete contour 2"),
        (cc.with_role(key, 1, False), "Make contour 2 an outer"),
    ]
    for new, text in edits:
        ring_doc.undo_stack.clear()
        push_and_check(ring_doc, 0, new, text)
        ring_doc.undo_stack.undo()
        assert ring_doc.key(0).same(key)


def test_compound_example_edits_undo_bit_exactly(b_doc):
    # B → 8: the B has an outer and two holes
    kb = b_doc.key(0)
    assert kb.holes.count(True) == 2
    k, _ = cc.without_contour(kb, kb.holes.index(True))
    push_and_check(b_doc, 0, k, "Delete contour")
    assert len(b_doc.key(0).holes) == len(kb.holes) - 1
    # the animation still runs: frames with the new layout
    offsets, holes = b_doc.sequence_layout()
    assert np.asarray(b_doc.sequence()).shape[1] == offsets[-1]


def test_a_change_of_roles_drops_the_pairs_of_the_key_s_segments(b_doc):
    from dataclasses import replace

    seg = b_doc.segment(0)
    b_doc.apply_keyframes(b_doc.keyframes.__class__(
        b_doc.keyframes.keys, (replace(seg, pairs=((0, 0),)),) + b_doc.keyframes.segments[1:],
        b_doc.keyframes.loop))
    b_doc.undo_stack.clear()
    kb = b_doc.key(0)
    moved = kb.with_points(kb.points + 0.01)
    b_doc.undo_stack.push(SetKeyCommand(b_doc, 0, moved, "Move"))
    assert b_doc.segment(0).pairs == ((0, 0),)  # the same roles: pairs kept
    b_doc.undo_stack.undo()
    k, _ = cc.without_contour(kb, kb.holes.index(True))
    b_doc.undo_stack.push(SetKeyCommand(b_doc, 0, k, "Delete contour"))
    assert b_doc.segment(0).pairs == ()
    b_doc.undo_stack.undo()
    assert b_doc.segment(0).pairs == ((0, 0),)


def test_refused_commands_leave_the_document(ring_doc):
    before = doc_bytes(ring_doc)
    with pytest.raises(KeyCommandError, match="nothing would change"):
        SetKeyCommand(ring_doc, 0, ring_doc.key(0), "Same")
    with pytest.raises(KeyCommandError, match="there is no key 9"):
        SetKeyCommand(ring_doc, 8, ring_doc.key(0), "Nowhere")
    with pytest.raises(KeyCommandError, match="no contour 5"):
        cc.with_role(ring_doc.key(0), 4, True)
    assert doc_bytes(ring_doc) == before and ring_doc.undo_stack.count() == 0


def test_redo_shows_the_key_that_changes(qapp):
    doc = Document()
    from fdstudio.model.key_commands import AddKeyCommand

    doc.undo_stack.push(AddKeyCommand(doc, Key.from_shape(ring())))
    assert doc.key_count() == 3
    k2 = doc.key(2)
    new = cc.with_role(k2, 1, False)
    doc.undo_stack.push(SetKeyCommand(doc, 2, new, "Make contour 2 an outer"))
    doc.set_current_key(0)
    doc.undo_stack.undo()
    assert doc.key(2).same(k2) and doc.current_key in (1, 2)
    doc.set_current_key(0)
    doc.undo_stack.redo()
    assert doc.key(2).same(new) and 2 in (doc.key_index("start"), doc.key_index("end"))


def test_in_a_loop_the_closing_segment_into_key_0_loses_its_pairs_too(qapp):
    from dataclasses import replace

    from fdstudio.model.key_commands import AddKeyCommand, SetLoopCommand, _touching

    doc = Document()
    doc.undo_stack.push(AddKeyCommand(doc, Key.from_shape(ring())))
    doc.undo_stack.push(SetLoopCommand(doc, True))
    kf = doc.keyframes
    assert _touching(kf, 0) == [0, 2] and _touching(kf, 2) == [1, 2]
    doc.apply_keyframes(kf.replace_segment(1, replace(kf.segments[1], pairs=((0, 0),))))
    doc.undo_stack.clear()
    before = doc_bytes(doc)
    new = cc.with_role(doc.key(2), 1, False)
    push_and_check(doc, 2, new, "Make contour 2 an outer")
    assert doc.segment(1).pairs == ()
    doc.undo_stack.undo()
    assert doc_bytes(doc) == before and doc.segment(1).pairs == ((0, 0),)
